//! Whole-process throughput of the exact step: `throughput N STEPS [SEED]` spawns `N` sheep
//! uniform in a square of side `2·√N` (the benchmarks' scene, `n = ⌈0.6·N⌉` neighbours, one
//! UNSWDST dog 10 beyond the flock's edge, goal 150 away, no obstacles), runs `STEPS` steps
//! (no success check ends it) and prints `N`, steps, seconds, sheep-steps per second and the
//! final centre of mass (shortest round-trip digits: equal bits print equal). The
//! peer comparison (`benches/peers/run.sh`) runs it beside the other simulators.
//!
//! `cargo run --release -p shepherd-flock --example throughput -- 100 20000`

use rand::SeedableRng;
use shepherd_flock::{
    spawn_uniform, ChaCha8Rng, Circle, Field, Goal, ModelParams, Setup, Simulation,
    SuccessCriterion, UnswdstPolicy, Vec2,
};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, default: u64| -> u64 {
        args.get(i)
            .map(|a| a.parse().expect("N, STEPS and SEED are integers"))
            .unwrap_or(default)
    };
    let (n, steps, seed) = (arg(0, 100) as usize, arg(1, 10_000), arg(2, 1));
    let side = 2.0 * (n as f64).sqrt();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let half = Vec2::splat(side / 2.0);
    let sheep = spawn_uniform(n, -half, half, &[], &mut rng).expect("an open square has room");
    let setup = Setup {
        params: ModelParams::default(),
        sheep,
        dogs: vec![Vec2::new(side / 2.0 + 10.0, 0.0)],
        obstacles: Vec::new(),
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::new(-150.0, 0.0), 10.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: u64::MAX,
        },
    };
    let mut sim = Simulation::new(setup, seed).expect("a valid setup");
    let mut policy = UnswdstPolicy;
    let start = Instant::now();
    for _ in 0..steps {
        sim.step(&mut policy);
    }
    let secs = start.elapsed().as_secs_f64();
    let gcm = sim.sheep().iter().copied().sum::<Vec2>() / n as f64;
    println!(
        "N={n} steps={steps} seconds={secs:.4} sheep_steps_per_s={:.0} gcm=({:?},{:?})",
        (n as u64 * steps) as f64 / secs,
        gcm.x,
        gcm.y
    );
}
