//! Debugging aid: prints a run's state every K steps:
//! `cargo run --release -p shepherd-planning --example trace -- POLICY(0|1) SEED OBSTACLES(0|13) [K]`.

#[path = "../tests/common/layouts.rs"]
mod layouts;
#[path = "../tests/common/table2.rs"]
mod table2;

use shepherd_flock::{HerdingPolicy, Simulation, UnswdstPolicy};
use shepherd_planning::{Unswdst1Config, Unswdst1Policy};

fn main() {
    let args: Vec<u64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let (which, seed, obs, k) = (
        args[0],
        args[1],
        args[2],
        args.get(3).copied().unwrap_or(50),
    );
    let obstacles = if obs == 13 {
        layouts::obstacles_13_open()
    } else if obs == 14 {
        layouts::obstacles_13()
    } else {
        vec![]
    };
    let setup = table2::table2_setup(20, obstacles, 2000, seed);
    let mut sim = Simulation::new(setup, seed).unwrap();
    let mut p1 = Unswdst1Policy::new(Unswdst1Config::default(), layouts::FIELD).unwrap();
    let policy: &mut dyn HerdingPolicy = if which == 1 {
        &mut p1
    } else {
        &mut UnswdstPolicy
    };
    policy.reset();
    while !sim.is_success() && sim.steps() < 2000 {
        sim.step(policy);
        if sim.steps().is_multiple_of(k) {
            println!(
                "{:5} gcm {:7.2} {:7.2} spread {:6.2} dog {:7.2} {:7.2} {:?} stopped {}",
                sim.steps(),
                sim.gcm().x,
                sim.gcm().y,
                sim.spread(),
                sim.dogs()[0].x,
                sim.dogs()[0].y,
                sim.dog_modes()[0],
                sim.dogs_stopped()[0]
            );
        }
    }
    println!("end {} success {}", sim.steps(), sim.is_success());
}
