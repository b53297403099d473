//! A whole herding run, end to end through the facade: the number a user feels.
//!
//! `cargo bench --bench herding_run`

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use rand::SeedableRng;
use shepherd::flock::{
    default_step_cap, spawn_uniform, ChaCha8Rng, Circle, Field, Goal, ModelParams, NoRecorder,
    Setup, Simulation, SuccessCriterion, UnswdstPolicy, Vec2,
};

fn setup(n: usize) -> Setup {
    let obstacles = vec![
        Circle::new(Vec2::new(40.0, 40.0), 10.0),
        Circle::new(Vec2::new(20.0, 70.0), 10.0),
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let sheep = spawn_uniform(
        n,
        Vec2::splat(60.0),
        Vec2::splat(100.0),
        &obstacles,
        &mut rng,
    )
    .expect("spawn box is clear of the obstacles");
    Setup {
        params: ModelParams::default(),
        sheep,
        dogs: vec![Vec2::ZERO],
        obstacles,
        field: Field::Paddock {
            min: Vec2::ZERO,
            max: Vec2::splat(200.0),
        },
        goal: Goal {
            region: Circle::new(Vec2::ZERO, 15.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: default_step_cap(n),
        },
    }
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("herding_run");
    group.sample_size(10);
    for n in [20, 80] {
        let s = setup(n);
        group.bench_function(format!("unswdst_n{n}"), |b| {
            b.iter(|| {
                let mut sim = Simulation::new(s.clone(), 1).expect("valid setup");
                sim.run(&mut UnswdstPolicy, &mut NoRecorder)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
