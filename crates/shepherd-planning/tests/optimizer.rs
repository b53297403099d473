//! Every optimiser behind the path problem: deterministic per seed, exactly the budget, and
//! feasible and near the exact optimum on an easy stage-2 problem (thresholds from the
//! measurement in `docs/studies-optimizers.md`, with a margin).

#[path = "common/layouts.rs"]
mod layouts;

use layouts::*;
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;
use shepherd_planning::{
    exact_shortest_path, penalised, plan, Optimizer, PathConfig, PathProblem, PlannerConfig,
    Unswdst1Config,
};

/// One obstacle across the straight line from the flock to the goal (the crate's doc example).
fn easy() -> PathProblem {
    PathProblem::stage2(
        Vec2::new(80.0, 80.0),
        GOAL,
        &[Circle::new(Vec2::new(40.0, 40.0), 10.0)],
        5.0,
        FIELD,
        PathConfig::default(),
    )
    .unwrap()
}

/// The 13-obstacle scene of the planner tests (a harder stage-2 problem).
fn cluttered() -> PathProblem {
    let (gcm, r) = STAGE2_SCENES[0];
    PathProblem::stage2(gcm, GOAL, &obstacles_13(), r, FIELD, PathConfig::default()).unwrap()
}

fn config(optimizer: Optimizer) -> PlannerConfig {
    PlannerConfig {
        optimizer,
        ..PlannerConfig::default()
    }
}

fn exact(p: &PathProblem) -> f64 {
    exact_shortest_path(p.start(), p.target(), p.circles(), p.offset())
        .unwrap()
        .length
}

#[test]
fn every_optimiser_is_deterministic_and_uses_exactly_the_budget() {
    let p = cluttered();
    let small = PlannerConfig {
        population: 12,
        generations: 20,
        ..PlannerConfig::default()
    };
    for opt in Optimizer::ALL {
        let cfg = PlannerConfig {
            optimizer: opt,
            ..small
        };
        let budget = Optimizer::budget(12, 20).unwrap();
        assert_eq!(budget, 12 * 21);
        for seed in [0, 1, 77] {
            let a = plan(&p, &cfg, seed).unwrap();
            let b = plan(&p, &cfg, seed).unwrap();
            assert_eq!(a, b, "{opt:?} seed {seed}: same seed, same report");
            assert_eq!(a.length.to_bits(), b.length.to_bits());
            assert_eq!(a.evaluations, budget, "{opt:?} seed {seed}");
            assert_eq!(a.waypoints.len(), 3);
        }
        // The paper's budget too.
        let r = plan(&p, &config(opt), 5).unwrap();
        assert_eq!(r.evaluations, 30 * 151, "{opt:?}");
        if opt == Optimizer::ParticleSwarm {
            assert_eq!(r.generations, 150);
        }
    }
    // The stochastic ones depend on the seed.
    for opt in [Optimizer::De, Optimizer::ParticleSwarm] {
        let a = plan(&p, &config(opt), 1).unwrap();
        let b = plan(&p, &config(opt), 2).unwrap();
        assert_ne!(a.waypoints, b.waypoints, "{opt:?}");
    }
}

#[test]
fn the_default_is_the_papers_de_bit_for_bit() {
    let p = cluttered();
    let default = plan(&p, &PlannerConfig::default(), 3).unwrap();
    let de = plan(&p, &config(Optimizer::De), 3).unwrap();
    assert_eq!(default, de);
    let direct = shepherd_de::De::builder()
        .build()
        .unwrap()
        .solve(&p, 3)
        .unwrap();
    assert_eq!(default.length.to_bits(), direct.objective.to_bits());
    assert_eq!(default.evaluations, direct.evaluations);
    assert_eq!(Optimizer::default(), Optimizer::De);
    assert_eq!(Unswdst1Config::default().planner().optimizer, Optimizer::De);
}

/// Per optimiser: (the largest median ratio to the exact optimum over 10 seeds, the largest
/// single ratio, the fewest feasible of 10) on the easy problem, at the paper's budget.
/// Measured (seeds 0..10): every run of every optimiser feasible, medians 1.0002 (DE, DE/rand/1),
/// 1.0007 (SHADE), 1.0011 (PSO), 1.0001 (Nelder–Mead), worst 1.0027 (PSO); the bounds leave a
/// margin over that.
const EASY_BOUNDS: [(Optimizer, f64, f64, usize); 5] = [
    (Optimizer::De, 1.005, 1.01, 10),
    (Optimizer::DeRand1, 1.005, 1.01, 10),
    (Optimizer::Shade, 1.005, 1.01, 10),
    (Optimizer::ParticleSwarm, 1.005, 1.01, 10),
    (Optimizer::NelderMead, 1.005, 1.01, 10),
];

#[test]
fn every_optimiser_is_feasible_and_near_the_optimum_on_an_easy_problem() {
    let p = easy();
    let best = exact(&p);
    for (opt, median_max, worst_max, feasible_min) in EASY_BOUNDS {
        let mut ratios = Vec::new();
        for seed in 0..10 {
            let r = plan(&p, &config(opt), seed).unwrap();
            if r.is_feasible() {
                ratios.push(r.length / best);
            }
        }
        ratios.sort_by(f64::total_cmp);
        println!("{opt:?}: {ratios:?}");
        assert!(
            ratios.len() >= feasible_min,
            "{opt:?}: {} feasible",
            ratios.len()
        );
        let median = ratios[ratios.len() / 2];
        assert!(
            ratios[0] > 0.995,
            "{opt:?}: shorter than the optimum, {}",
            ratios[0]
        );
        assert!(median <= median_max, "{opt:?}: median {median}");
        let worst = ratios[ratios.len() - 1];
        assert!(worst <= worst_max, "{opt:?}: worst {worst}");
    }
}

#[test]
fn the_penalty_ranks_every_infeasible_point_after_every_feasible_one() {
    use shepherd_de::Evaluation;
    let big = 1e3 * 200.0 * 2f64.sqrt();
    let feasible = Evaluation {
        objective: 1e5,
        violation: 0.0,
    };
    let barely = Evaluation {
        objective: 1.0,
        violation: f64::MIN_POSITIVE,
    };
    let worse = Evaluation {
        objective: 1.0,
        violation: 2.0,
    };
    assert!(penalised(&feasible, big) < penalised(&barely, big));
    assert!(penalised(&barely, big) < penalised(&worse, big));
    let nan = Evaluation {
        objective: f64::NAN,
        violation: 0.0,
    };
    assert_eq!(penalised(&nan, big).to_bits(), f64::MAX.to_bits());
    let negative = Evaluation {
        objective: 1.0,
        violation: -1.0,
    };
    assert_eq!(penalised(&negative, big).to_bits(), f64::MAX.to_bits());
}

#[test]
fn names_round_trip_through_a_planner_section() {
    for opt in Optimizer::ALL {
        let text = format!("optimizer = \"{}\"", opt.name());
        let c: Unswdst1Config = toml::from_str(&text).unwrap();
        assert_eq!(c.optimizer, opt);
        assert_eq!(c.planner().optimizer, opt);
        c.validate().unwrap();
        let back = toml::to_string(&c).unwrap();
        assert_eq!(back.contains("optimizer"), !opt.is_default(), "{back}");
    }
    let e = toml::from_str::<Unswdst1Config>("optimizer = \"cma\"").unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("unknown variant `cma`"), "{msg}");
    for opt in Optimizer::ALL {
        assert!(msg.contains(&format!("`{}`", opt.name())), "{msg}");
    }
}
