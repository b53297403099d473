//! Instruction-count benchmarks (see docs/CONTRIBUTING.md): `icount --list` prints the names,
//! `icount NAME ITERS` sets NAME up once and runs its body ITERS times. A body is one plan at
//! the paper's budget with a fixed seed, or (`*_problem_*`) the construction of the problem,
//! whose violation grid is built once per plan.

use shepherd_planning::{plan, PathProblem, PlannerConfig};
use std::hint::black_box;

#[path = "common/scenes.rs"]
mod scenes;

const NAMES: &[&str] = &[
    "planning/stage2_13obs",
    "planning/stage1_80sheep_13obs",
    "planning/stage1_problem_80sheep_13obs",
];

fn run(name: &str, iters: u64) -> Result<(), String> {
    if name == "planning/stage1_problem_80sheep_13obs" {
        for _ in 0..iters {
            black_box(scenes::stage1_80sheep_13obs());
        }
        return Ok(());
    }
    let problem: PathProblem = match name {
        "planning/stage2_13obs" => scenes::stage2_13obs(),
        "planning/stage1_80sheep_13obs" => scenes::stage1_80sheep_13obs(),
        _ => return Err(format!("unknown benchmark {name:?}; try --list")),
    };
    let config = PlannerConfig::default();
    for _ in 0..iters {
        let report = plan(black_box(&problem), &config, black_box(1)).map_err(|e| e.to_string())?;
        black_box(report);
    }
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.as_slice() {
        [flag] if flag == "--list" => {
            NAMES.iter().for_each(|n| println!("{n}"));
            Ok(())
        }
        [name, iters] => iters
            .parse()
            .map_err(|e| format!("bad ITERS: {e}"))
            .and_then(|n| run(name, n)),
        _ => Err("usage: icount --list | icount NAME ITERS".to_string()),
    };
    if let Err(e) = result {
        eprintln!("icount: {e}");
        std::process::exit(2);
    }
}
