//! Plan quality per optimiser (issue 10 §4, `docs/studies-optimizers.md`): on each Table-2
//! layout's initial states (run `i`'s, `i < seeds`), the plan UNSWDST1 makes at the start of
//! the run ([`plan_initial`], as `shepherd reproduce` writes `stage1_quality.md` /
//! `stage2_quality.md`), with `planner.optimizer` set to each optimiser in turn, all at the
//! layout's budget (30 × (150 + 1) evaluations). Prints one Markdown table per stage and model:
//! median, min and max of plan length ÷ exact optimum over the feasible plans, how many are
//! within 3 %, and how many are feasible.
//!
//! `cargo run --release -p shepherd-experiments --example optimizer_quality -- [seeds] [stages]`
//! (defaults: 20 seeds, stages `12`).

use rayon::prelude::*;
use shepherd_experiments::scenario::builtin::{self, PaperModel, TABLE2_LAYOUTS};
use shepherd_experiments::{plan_initial, run_seed};
use shepherd_planning::{Optimizer, PlanStage};
use std::time::Instant;

struct Cell {
    ratios: Vec<f64>,
    feasible: usize,
    evaluations: usize,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let seeds: usize = args.next().map_or(Ok(20), |a| a.parse())?;
    let stages = args.next().unwrap_or_else(|| "12".into());
    let t0 = Instant::now();
    for (stage, label) in [(PlanStage::Stage2, '2'), (PlanStage::Stage1, '1')] {
        if !stages.contains(label) {
            continue;
        }
        for model in [PaperModel::Strombom, PaperModel::Authors] {
            println!(
                "\n### Stage {label}{}: plan length ÷ exact optimum, {seeds} initial states per layout\n",
                model.title_suffix()
            );
            println!("| layout | optimiser | median | min | max | within 3 % | feasible | evaluations per plan |");
            println!("|---|---|---|---|---|---|---|---|");
            for (layout, _) in TABLE2_LAYOUTS {
                for opt in Optimizer::ALL {
                    let mut s = builtin::table2_for(model, layout)?;
                    s.planner.optimizer = opt;
                    let plans = (0..seeds)
                        .into_par_iter()
                        .map(|i| plan_initial(&s, stage, run_seed(s.seed, i)))
                        .collect::<Result<Vec<_>, _>>()?;
                    let mut cell = Cell {
                        ratios: Vec::new(),
                        feasible: 0,
                        evaluations: 0,
                    };
                    for p in &plans {
                        cell.evaluations = cell.evaluations.max(p.report.evaluations);
                        if p.report.is_feasible() {
                            cell.feasible += 1;
                            if let Some(r) = p.ratio() {
                                cell.ratios.push(r);
                            }
                        }
                    }
                    let budget = Optimizer::budget(s.planner.population, s.planner.generations);
                    // Every plan's report is one optimiser run: exactly the budget.
                    assert!(
                        plans.iter().all(|p| Some(p.report.evaluations) == budget),
                        "{layout} {opt:?}: not the budget"
                    );
                    cell.ratios.sort_by(f64::total_cmp);
                    let r = &cell.ratios;
                    let (med, min, max) = if r.is_empty() {
                        ("–".to_string(), "–".to_string(), "–".to_string())
                    } else {
                        let m = if r.len() % 2 == 1 {
                            r[r.len() / 2]
                        } else {
                            0.5 * (r[r.len() / 2 - 1] + r[r.len() / 2])
                        };
                        (
                            format!("{m:.4}"),
                            format!("{:.4}", r[0]),
                            format!("{:.4}", r[r.len() - 1]),
                        )
                    };
                    let within = r.iter().filter(|&&x| x <= 1.03).count();
                    println!(
                        "| {layout} | {} | {med} | {min} | {max} | {within}/{seeds} | {}/{seeds} | {} |",
                        opt.name(),
                        cell.feasible,
                        cell.evaluations
                    );
                }
            }
        }
    }
    eprintln!("took {:.1} s", t0.elapsed().as_secs_f64());
    Ok(())
}
