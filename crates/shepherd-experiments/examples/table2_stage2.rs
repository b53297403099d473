//! DE length / exact optimum on the stage-2 problems of the three Table-2 layouts, built as
//! `shepherd_experiments::stage2_quality` builds them (the built-in configs, run `i`'s initial
//! state, the GCM → goal, the flock radius UNSWDST1 plans with, DE seed `run_seed(seed, 2)`),
//! but with the DE's settings open to experiment:
//!
//! `cargo run --release -p shepherd-experiments --example table2_stage2 -- [key=value…]`
//!
//! keys: `gens` (150), `pop` (30), `d` (3 way-points), `p` (0.1), `h` (memory size, 5),
//! `restarts` (1: independent DE seeds per problem, the best feasible kept), `trace` (0/1:
//! print the mean feasible fraction every 10 generations), `seeds` (20), `seedoff` (0: added
//! to every DE seed, to check other DE seeds).

use shepherd_de::{De, Observer, ParameterControl, Progress, Strategy, Weights};
use shepherd_experiments::scenario::builtin;
use shepherd_experiments::{initial_setup, run_seed};
use shepherd_flock::{Circle, Simulation};
use shepherd_planning::{exact_shortest_path, PathConfig, PathProblem, Unswdst1Policy};
use std::collections::HashMap;
use std::ops::ControlFlow;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

struct Trace<'a> {
    feasible: &'a mut Vec<f64>,
    best: &'a mut Vec<f64>,
}

impl Observer for Trace<'_> {
    fn observe(&mut self, p: &Progress<'_>) -> ControlFlow<()> {
        let g = p.generation();
        if self.feasible.len() <= g {
            self.feasible.resize(g + 1, 0.0);
            self.best.resize(g + 1, 0.0);
        }
        self.feasible[g] += p.stats().feasible_fraction;
        let b = p.best_evaluation();
        self.best[g] += if b.violation <= 0.0 {
            b.objective
        } else {
            f64::NAN
        };
        ControlFlow::Continue(())
    }
}

fn main() {
    let args: HashMap<String, String> = std::env::args()
        .skip(1)
        .filter_map(|a| {
            a.split_once('=')
                .map(|(k, v)| (k.to_string(), v.to_string()))
        })
        .collect();
    let get = |k: &str, d: &str| args.get(k).cloned().unwrap_or_else(|| d.to_string());
    let gens: usize = get("gens", "150").parse().unwrap();
    let pop: usize = get("pop", "30").parse().unwrap();
    let d: usize = get("d", "3").parse().unwrap();
    let p: f64 = get("p", "0.1").parse().unwrap();
    let h: usize = get("h", "5").parse().unwrap();
    let restarts: u64 = get("restarts", "1").parse().unwrap();
    let trace = get("trace", "0") == "1";
    let seeds: usize = get("seeds", "20").parse().unwrap();
    let seed_offset: u64 = get("seedoff", "0").parse().unwrap();
    let de = De::builder()
        .population(pop)
        .max_generations(gens)
        .strategy(Strategy::CurrentToPBest { p })
        .control(ParameterControl::SuccessHistory {
            memory_size: h,
            weights: Weights::ConstraintAware,
        })
        .build()
        .expect("de");
    let path = PathConfig {
        waypoints: d,
        ..PathConfig::default()
    };
    println!("gens {gens} pop {pop} D {d} p {p} H {h} restarts {restarts}");
    let mut all = Vec::new();
    for (name, _) in builtin::TABLE2_LAYOUTS {
        let scenario = builtin::table2(name).expect("built-in scenario");
        let field = scenario.planning_bounds();
        let obstacles: Vec<Circle> = scenario
            .obstacles
            .iter()
            .copied()
            .filter(|o| o.radius > 0.0)
            .collect();
        let goal = scenario.goal.center;
        let mut ratios = Vec::new();
        let mut feasible = 0;
        let mut fr = Vec::new();
        let mut bs = Vec::new();
        for i in 0..seeds {
            let seed = run_seed(scenario.seed, i);
            let setup = initial_setup(&scenario, seed).expect("initial state");
            let sim = Simulation::new(setup, seed).expect("setup");
            let view = sim.view();
            let policy = Unswdst1Policy::new(scenario.planner.clone(), field).expect("policy");
            let (gcm, radius) = (view.gcm, policy.stage2_flock_radii(&view).1);
            let problem = PathProblem::stage2(gcm, goal, &obstacles, radius, field, path).unwrap();
            let exact = exact_shortest_path(gcm, goal, &obstacles, radius)
                .expect("exact")
                .length;
            let mut best = f64::INFINITY;
            let mut any = false;
            for r in 0..restarts {
                let de_seed = run_seed(seed, 2).wrapping_add(r + seed_offset);
                let mut obs = Trace {
                    feasible: &mut fr,
                    best: &mut bs,
                };
                let s = de.solve_with_observer(&problem, de_seed, &mut obs).unwrap();
                if s.violation <= 0.0 {
                    any = true;
                    best = best.min(s.objective);
                }
            }
            if any {
                feasible += 1;
                ratios.push(best / exact);
            }
        }
        let (lo, hi) = ratios
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &r| (a.min(r), b.max(r)));
        let within = ratios.iter().filter(|&&r| r <= 1.03).count();
        let med = median(&mut ratios);
        all.push(med);
        println!(
            "{name}: DE/exact median {med:.4} min {lo:.4} max {hi:.4}, within 3 % {within}/{seeds}, feasible {feasible}/{seeds}"
        );
        if trace {
            let runs = (seeds as f64) * restarts as f64;
            let line: Vec<String> = (0..fr.len())
                .step_by(10)
                .map(|g| format!("{g}:{:.2}", fr[g] / runs))
                .collect();
            println!("  mean feasible fraction by generation: {}", line.join(" "));
        }
    }
    println!("median of the three medians {:.4}", median(&mut all));
}
