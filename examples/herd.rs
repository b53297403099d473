//! Herd a flock with each reactive policy on the same start and compare the steps.
//!
//! `cargo run --release --example herd -- [N] [SEED]`

use rand::SeedableRng;
use shepherd::flock::{
    default_step_cap, spawn_uniform, ChaCha8Rng, Circle, Field, Goal, HerdingPolicy, ModelParams,
    NoRecorder, Setup, Simulation, StrombomPolicy, SuccessCriterion, UnswdstPolicy, Vec2,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(30);
    let seed: u64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(1);

    let obstacles = vec![
        Circle::new(Vec2::new(120.0, 110.0), 10.0),
        Circle::new(Vec2::new(80.0, 140.0), 10.0),
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let sheep = spawn_uniform(
        n,
        Vec2::splat(160.0),
        Vec2::splat(200.0),
        &obstacles,
        &mut rng,
    )?;
    let setup = Setup {
        params: ModelParams::default(),
        sheep,
        dogs: vec![Vec2::splat(230.0)],
        obstacles,
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::splat(40.0), 15.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: default_step_cap(n),
        },
    };
    let policies: [&mut dyn HerdingPolicy; 2] = [&mut StrombomPolicy, &mut UnswdstPolicy];
    for policy in policies {
        let mut sim = Simulation::new(setup.clone(), seed)?;
        let outcome = sim.run(policy, &mut NoRecorder);
        println!(
            "{:>9}: success {}, {} steps, final spread {:.1}",
            policy.name(),
            outcome.success,
            outcome.steps,
            outcome.final_spread
        );
    }
    Ok(())
}
