//! The benchmark scene shared by the criterion and the instruction-count benches.
#![allow(dead_code)]

use rand::SeedableRng;
use shepherd_flock::{
    spawn_uniform, ChaCha8Rng, Circle, Field, Goal, ModelParams, Setup, Simulation,
    SuccessCriterion, Vec2,
};

/// A flock of `n` sheep uniform in a square of side `2·√N` (one sheep per `r_a²`, the spacing
/// the repulsion keeps) centred on the origin, two obstacles nearby and one dog: `outside`
/// puts it 10 beyond the flock's edge (at N = 1000 the flock is wider than r_s = 65, so only
/// part of it reacts), otherwise at the centre so that every sheep reacts and computes its LCM
/// (the worst case; the stop rule then holds the dog).
pub(crate) fn simulation(n: usize, outside: bool) -> Simulation {
    simulation_with(ModelParams::default(), n, outside)
}

/// [`simulation`] with other model parameters (e.g. `ModelParams::authors()`).
pub(crate) fn simulation_with(params: ModelParams, n: usize, outside: bool) -> Simulation {
    let side = 2.0 * (n as f64).sqrt();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let obstacles = vec![
        Circle::new(Vec2::new(0.0, -side / 2.0 - 15.0), 10.0),
        Circle::new(Vec2::new(-side / 2.0 - 10.0, 0.0), 5.0),
    ];
    let half = Vec2::splat(side / 2.0);
    let sheep = spawn_uniform(n, -half, half, &obstacles, &mut rng).unwrap();
    let dog = if outside {
        Vec2::new(side / 2.0 + 10.0, 0.0)
    } else {
        Vec2::new(0.01, 0.0)
    };
    let setup = Setup {
        params,
        sheep,
        dogs: vec![dog],
        obstacles,
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::new(-150.0, 0.0), 10.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: u64::MAX,
        },
    };
    Simulation::new(setup, 1).unwrap()
}
