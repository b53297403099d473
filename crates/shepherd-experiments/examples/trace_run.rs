//! Debugging aid: one UNSWDST1 run of a scenario file, printed every K steps (the policy's stage,
//! the dog's mode and position, the GCM's distance to the goal, the sheep in the goal, the
//! furthest sheep from the GCM, the stage-2 sub-goal, the point the dog was told to head for):
//! `cargo run --release -p shepherd-experiments --example trace_run -- CONFIG SEED [K] [N]`
//! (`N` overrides the flock size).

use shepherd_experiments::{initial_setup, Scenario};
use shepherd_flock::{ChaCha8Rng, DogCommand, HerdingPolicy, Simulation, WorldView};
use shepherd_planning::Unswdst1Policy;
use std::path::Path;

/// The policy, with the last command it gave (printed as the dog's target).
struct Traced {
    policy: Unswdst1Policy,
    last: Option<DogCommand>,
}

impl HerdingPolicy for Traced {
    fn decide(&mut self, world: &WorldView<'_>, dog: usize, rng: &mut ChaCha8Rng) -> DogCommand {
        let cmd = self.policy.decide(world, dog, rng);
        self.last = Some(cmd);
        cmd
    }

    fn name(&self) -> &str {
        self.policy.name()
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: trace_run CONFIG SEED [K] [N]";
    let mut scenario = Scenario::load(Path::new(args.first().ok_or(usage)?))?;
    let seed: u64 = args.get(1).ok_or(usage)?.parse()?;
    let k: u64 = args.get(2).map_or(Ok(25), |a| a.parse())?;
    if let Some(n) = args.get(3) {
        scenario.flock.n = n.parse()?;
    }
    let setup = initial_setup(&scenario, seed)?;
    let goal = setup.goal.region;
    let mut sim = Simulation::new(setup, seed)?;
    let mut config = scenario.planner.clone();
    config.navigation = scenario.navigation_config();
    let mut traced = Traced {
        policy: Unswdst1Policy::new(config, scenario.planning_bounds())?,
        last: None,
    };
    println!("step stage mode dog gcm→goal in_goal max_from_gcm sub_goal dog_target");
    let mut last_plan = None;
    let cap = sim.goal().max_steps;
    while !sim.is_success() && sim.steps() < cap {
        sim.step(&mut traced);
        let policy = &traced.policy;
        let view = sim.view();
        if let Some(p) = policy.last_stage2_plan() {
            if last_plan != Some(p.step) {
                last_plan = Some(p.step);
                let w: Vec<String> = p
                    .waypoints()
                    .iter()
                    .map(|q| format!("({:.0}, {:.0})", q.x, q.y))
                    .collect();
                println!(
                    "  plan@{}: ({:.1}, {:.1}) → goal, R {:.1}, length {:.1}, feasible {}, way-points {}{}",
                    p.step, p.start.x, p.start.y, p.radius, p.length(), p.is_feasible(), w.join(" "),
                    if p.followed_exact { " (followed the exact path instead)" } else { "" }
                );
            }
        }
        if sim.steps() % k == 0 || sim.is_success() {
            let gcm = view.gcm;
            let in_goal = view.sheep.iter().filter(|s| goal.contains(**s)).count();
            let far = view
                .sheep
                .iter()
                .map(|s| s.distance(gcm))
                .fold(0.0, f64::max);
            let sub = policy
                .current_sub_goal()
                .map_or("-".to_string(), |q| format!("({:.1}, {:.1})", q.x, q.y));
            let target = traced
                .last
                .and_then(|c| c.target)
                .map_or("-".to_string(), |q| format!("({:.1}, {:.1})", q.x, q.y));
            println!(
                "{:5} {:?} {:?} ({:.1}, {:.1}) {:.1} {}/{} {:.1} {} {}",
                sim.steps(),
                policy.stage(),
                sim.dog_modes()[0],
                view.dogs[0].x,
                view.dogs[0].y,
                gcm.distance(goal.center),
                in_goal,
                view.sheep.len(),
                far,
                sub,
                target
            );
        }
    }
    println!("{:?}", traced.policy.stats());
    Ok(())
}
