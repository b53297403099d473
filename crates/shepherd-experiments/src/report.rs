//! The report of `shepherd reproduce`: figures (SVG, one GIF) and `report.md`.

use crate::figures::{scenario_svg, trajectory_points, trajectory_svg, view_box};
use crate::output::{prepare_output_dir, write_atomic};
use crate::planning::{plan_initial, PlannerQuality};
use crate::render::{Animation, AnimationFrame, BarChart, BarGroup, BarValue};
use crate::runner::{initial_setup, run_recorded, run_seed};
use crate::tables::{ExperimentError, ReproTable};
use shepherd_flock::{RunOutcome, Simulation, Trajectory};
use shepherd_planning::{PlanStage, Unswdst1Policy};
use shepherd_scenario::builtin;
use shepherd_scenario::{PolicyKind, Scenario};
use std::fmt::Write as _;
use std::path::Path;

/// A figure written into the output directory.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Figure {
    /// Path relative to the output directory (`figures/….svg`).
    pub file: String,
    /// What it shows.
    pub caption: String,
}

fn put(
    out: &Path,
    figures: &mut Vec<Figure>,
    file: &str,
    caption: &str,
    data: &[u8],
) -> Result<(), ExperimentError> {
    write_atomic(&out.join(file), data)?;
    figures.push(Figure {
        file: file.into(),
        caption: caption.into(),
    });
    Ok(())
}

/// The chart of one table: mean steps with ± std bars per row, ours beside the paper's for
/// each policy.
pub(crate) fn table_chart(table: &ReproTable) -> BarChart {
    let series = table
        .policies
        .iter()
        .flat_map(|p| {
            [
                format!("{} (ours)", p.display_name()),
                format!("{} (paper)", p.display_name()),
            ]
        })
        .collect();
    let groups = table
        .rows
        .iter()
        .map(|row| BarGroup {
            label: row.labels.join(" · "),
            values: row
                .cells
                .iter()
                .flat_map(|c| {
                    let ours = c.ours.mean.map(|mean| BarValue {
                        mean,
                        std: c.ours.std.unwrap_or(0.0),
                    });
                    let paper = c.paper.map(|p| BarValue {
                        mean: p.mean,
                        std: p.std,
                    });
                    [ours, paper]
                })
                .collect(),
        })
        .collect();
    BarChart {
        title: format!(
            "{}: mean steps ± std",
            table.title.split(':').next().unwrap_or("")
        ),
        x_label: table.label_headers.join(" · "),
        y_label: "steps to success".into(),
        series,
        groups,
    }
}

/// A UNSWDST1 run recorded with its policy (for the plans it made).
fn unswdst1_run(
    scenario: &Scenario,
    index: usize,
) -> Result<(Trajectory, Unswdst1Policy, RunOutcome), ExperimentError> {
    let seed = run_seed(scenario.seed, index);
    let setup = initial_setup(scenario, seed)?;
    let mut policy = Unswdst1Policy::new(scenario.planner.clone(), scenario.planning_bounds())
        .map_err(ExperimentError::Policy)?;
    let mut sim = Simulation::new(setup, seed).map_err(ExperimentError::Setup)?;
    let mut traj = Trajectory::default();
    let outcome = sim.run(&mut policy, &mut traj);
    Ok((traj, policy, outcome))
}

/// The caption and the picture of one recorded run: `caption` and `title` name the run, its
/// outcome is appended to both.
fn trajectory_figure(
    scenario: &Scenario,
    traj: &Trajectory,
    outcome: &RunOutcome,
    caption: &str,
    title: &str,
) -> (String, String) {
    let result = if outcome.success {
        "success"
    } else {
        "failure"
    };
    let steps = outcome.steps;
    (
        format!("{caption}: {result} in {steps} steps"),
        trajectory_svg(scenario, traj, &format!("{title} — {steps} steps")),
    )
}

/// The animation of a trajectory, one frame every `every` steps (and the last).
pub(crate) fn animation(
    scenario: &Scenario,
    traj: &Trajectory,
    path: Vec<shepherd_flock::Vec2>,
    every: usize,
    title: &str,
) -> Animation {
    let every = every.max(1);
    let n = traj.frames.len();
    let frames = traj
        .frames
        .iter()
        .enumerate()
        .filter(|(i, _)| i % every == 0 || *i + 1 == n)
        .map(|(_, f)| AnimationFrame {
            step: f.step,
            sheep: f.sheep.clone(),
            dogs: f.dogs.clone(),
        })
        .collect();
    let (min, max) = view_box(
        scenario,
        trajectory_points(traj).chain(path.iter().copied()),
    );
    Animation {
        title: title.into(),
        last_step: traj.frames.last().map_or(0, |f| f.step),
        min,
        max,
        width_px: 640,
        obstacles: scenario.obstacles.clone(),
        goal: Some(scenario.goal.region()),
        path,
        frames,
        delay_cs: 4,
    }
}

/// Writes every figure of the report into `out/figures/` and returns them in order.
///
/// # Errors
/// A scenario, a run, a plan, the GIF or a file failed.
pub fn write_figures(out: &Path, tables: &[ReproTable]) -> Result<Vec<Figure>, ExperimentError> {
    prepare_output_dir(&out.join("figures"))?;
    let mut figs = Vec::new();
    // The paper's scenario figure: the three layouts.
    for (layout, file) in builtin::TABLE2_LAYOUTS {
        let s = builtin::table2(layout)?;
        let stem = file.trim_start_matches("table2-").trim_end_matches(".toml");
        put(
            out,
            &mut figs,
            &format!("figures/layout-{stem}.svg"),
            &format!("Table 2 layout: {layout} obstacles (r = {}), spawn box [60, 100]², goal and dog start at (0, 0)", s.obstacles[0].radius),
            scenario_svg(&s, &format!("Table 2 layout: {layout}"), 360.0).as_bytes(),
        )?;
    }
    // One stage-1 and one stage-2 plan, with the exact optimum.
    let s13 = builtin::table2("13 large")?;
    let seed = run_seed(s13.seed, 0);
    for (stage, k) in [(PlanStage::Stage1, 1), (PlanStage::Stage2, 2)] {
        let plan = plan_initial(&s13, stage, seed)?;
        let ratio = plan.ratio().map_or_else(
            || "no exact optimum".into(),
            |r| format!("DE/exact = {r:.4}"),
        );
        let title = format!(
            "Stage {k} on the initial state, 13 large obstacles, N = {}: DE {:.1}, {ratio}",
            s13.flock.n, plan.report.length
        );
        let caption = if k == 1 {
            format!("Stage 1: the dog's path from (0, 0) to the driving point around the sheep's safety circles and the (inflated) obstacles; DE length {:.1}, violation {}, {ratio}", plan.report.length, plan.report.violation)
        } else {
            format!("Stage 2: the flock's path from its GCM to the goal, obstacles kept {:.1} (flock radius) away; DE length {:.1}, violation {}, {ratio}", plan.offset, plan.report.length, plan.report.violation)
        };
        put(
            out,
            &mut figs,
            &format!("figures/plan-stage{k}.svg"),
            &caption,
            plan.to_svg(&s13, &title).as_bytes(),
        )?;
    }
    // An example trajectory of each model.
    let t1 = builtin::table1()?;
    for p in [PolicyKind::Strombom, PolicyKind::Unswdst] {
        let s = t1.with_n(10).with_policy(p);
        let (r, traj) = run_recorded(&s, 0)?;
        let name = p.display_name();
        let (caption, svg) = trajectory_figure(
            &s,
            &traj,
            &r.outcome,
            &format!("{name} on Table 1's field, N = 10, run 0"),
            &format!("{name}: Table 1, N = 10, run 0"),
        );
        let file = format!("figures/trajectory-table1-{}.svg", p.as_str());
        put(out, &mut figs, &file, &caption, svg.as_bytes())?;
    }
    let n = s13.flock.n;
    let s13u = s13.with_policy(PolicyKind::Unswdst);
    let (r, traj) = run_recorded(&s13u, 0)?;
    let (caption, svg) = trajectory_figure(
        &s13u,
        &traj,
        &r.outcome,
        &format!("UNSWDST among 13 large obstacles, N = {n}, run 0"),
        &format!("UNSWDST, 13 large, N = {n}, run 0"),
    );
    let file = "figures/trajectory-13-large-unswdst.svg";
    put(out, &mut figs, file, &caption, svg.as_bytes())?;
    let s13p = s13.with_policy(PolicyKind::Unswdst1);
    let (traj, policy, outcome) = unswdst1_run(&s13p, 0)?;
    let (caption, svg) = trajectory_figure(
        &s13p,
        &traj,
        &outcome,
        &format!("UNSWDST1 among 13 large obstacles, N = {n}, run 0"),
        &format!("UNSWDST1, 13 large, N = {n}, run 0"),
    );
    let file = "figures/trajectory-13-large-unswdst1.svg";
    put(out, &mut figs, file, &caption, svg.as_bytes())?;
    // Charts.
    for t in tables {
        put(
            out,
            &mut figs,
            &format!("figures/chart-{}.svg", t.id),
            &format!(
                "{}: mean steps with ± std bars, ours beside the paper's",
                t.title
            ),
            table_chart(t).to_svg().as_bytes(),
        )?;
    }
    // The animation: the same UNSWDST1 run, with its last stage-1 and stage-2 paths.
    let mut path = Vec::new();
    if let Some(p) = policy.last_stage1_plan() {
        path.extend_from_slice(p.samples());
    }
    if let Some(p) = policy.last_stage2_plan() {
        path.extend_from_slice(p.samples());
    }
    let gif = animation(
        &s13p,
        &traj,
        path,
        4,
        &format!("UNSWDST1, 13 large, N = {n}, run 0"),
    )
    .encode()
    .map_err(ExperimentError::Animation)?;
    put(
        out,
        &mut figs,
        "figures/unswdst1-13-large.gif",
        &format!("Animation of the UNSWDST1 run among 13 large obstacles (N = {n}, run 0, every 4th step), with its last stage-1 and stage-2 paths"),
        &gif,
    )?;
    Ok(figs)
}

/// `report.md`: both tables beside the paper's, the comparison in numbers, the planner-quality
/// tables given (stage 1, stage 2), the decisions that matter, and the figures. No timings
/// (they go to the set's manifest), so two identical reproductions write the same report.
pub fn report_markdown(
    tables: &[ReproTable],
    quality: &[PlannerQuality],
    figures: &[Figure],
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# shepherd: reproduction of the paper's Tables 1 and 2\n"
    );
    let runs: usize = tables
        .iter()
        .flat_map(|t| &t.rows)
        .flat_map(|r| &r.cells)
        .map(|c| c.runs.results.len())
        .sum();
    let _ = writeln!(
        s,
        "Generated by `shepherd reproduce`: {runs} runs. Timings are in `manifest.json`.\n"
    );
    let _ = writeln!(s, "## Decisions that matter\n");
    for t in tables {
        for n in &t.notes {
            let _ = writeln!(s, "- {}: {n}", t.id);
        }
    }
    let _ = writeln!(s, "- **Models**: the tables without a prefix run `shepherd_flock::ModelParams::strombom()` (Strömbom's published values; LCM of ⌈0.6 N⌉ neighbours); the `authors-` tables run `ModelParams::authors()` (the paper's authors' MATLAB model). Both: obstacles repel within 5 with weights 3 (sheep) / 2 (dog).");
    let _ = writeln!(s, "- **Seeds**: run i of a scenario uses SplitMix64(base seed, i); results are identical whatever the number of threads.\n");
    which_model_section(&mut s, tables);
    let _ = writeln!(s, "## Results\n");
    for t in tables {
        s.push_str(&t.to_markdown());
        s.push('\n');
        let _ = writeln!(
            s,
            "Mean steps, second policy relative to the first (ours vs the paper's):\n"
        );
        for row in &t.rows {
            if let [a, b] = row.cells.as_slice() {
                let ours = match (a.ours.mean, b.ours.mean) {
                    (Some(x), Some(y)) => format!("{:+.1} %", 100.0 * (y / x - 1.0)),
                    _ => "n/a".into(),
                };
                let paper = match (a.paper, b.paper) {
                    (Some(x), Some(y)) => format!("{:+.1} %", 100.0 * (y.mean / x.mean - 1.0)),
                    _ => "n/a".into(),
                };
                let _ = writeln!(
                    s,
                    "- {}: {} vs {}: ours {ours}, paper {paper}",
                    row.labels.join(", N = "),
                    b.policy.display_name(),
                    a.policy.display_name()
                );
            }
        }
        s.push('\n');
    }
    for q in quality {
        let _ = writeln!(s, "## {}\n", q.title());
        s.push_str(&q.to_markdown());
        s.push('\n');
    }
    let _ = writeln!(s, "## Figures\n");
    for f in figures {
        let _ = writeln!(s, "- [{}]({}): {}", f.file, f.file, f.caption);
    }
    s.push('\n');
    for f in figures {
        let _ = writeln!(s, "![{}]({})\n", f.caption, f.file);
    }
    s
}

/// "Which model the paper ran": the driving speed of each model, the lower bound on
/// UNSWDST1's steps from Table 2's start, and the means within tolerance of the paper's.
fn which_model_section(s: &mut String, tables: &[ReproTable]) {
    use crate::which_model::{driving_speed, means_within, unswdst1_lower_bound};
    use shepherd_flock::ModelParams;
    let _ = writeln!(s, "## Which model the paper ran\n");
    let _ = writeln!(s, "The paper gives no model parameters. Its authors published their MATLAB model (MatlabShepherding, \"the model used for [this] paper without the path planning optimiser\"); it is not Strömbom's parameter set (crate shepherd-flock's README lists the differences). Measured here:\n");
    let _ = writeln!(s, "| | Strömbom's parameters | the authors' model |");
    let _ = writeln!(s, "|---|---|---|");
    let models = [ModelParams::strombom(), ModelParams::authors()];
    let speeds = models.clone().map(|m| driving_speed(&m));
    let _ = writeln!(
        s,
        "| GCM speed of a driven flock of 20 (units/step, steps 50–150) | {:.2} | {:.2} |",
        speeds[0], speeds[1]
    );
    let bounds: Vec<(f64, f64)> = models
        .iter()
        .zip(speeds)
        .zip([15.0, 4.0])
        .map(|((m, v), r)| unswdst1_lower_bound(m, v, r))
        .collect();
    let _ = writeln!(
        s,
        "| UNSWDST1 from Table 2's start, lower bound: dog round the r_s = 65 circle at δ_s + drive at that speed | {:.0} + {:.0} = {:.0} | {:.0} + {:.0} = {:.0} |",
        bounds[0].0, bounds[0].1, bounds[0].0 + bounds[0].1, bounds[1].0, bounds[1].1, bounds[1].0 + bounds[1].1
    );
    for (id, tol) in [("table1", 0.15), ("table2", 0.25)] {
        let cells: Vec<String> = ["", "authors-"]
            .iter()
            .map(|prefix| {
                tables
                    .iter()
                    .find(|t| t.id == format!("{prefix}{id}"))
                    .map_or_else(
                        || "not run".into(),
                        |t| {
                            let (hit, all, misses) = means_within(t, tol);
                            if misses.is_empty() {
                                format!("{hit} of {all}")
                            } else {
                                format!("{hit} of {all} (misses: {})", misses.join("; "))
                            }
                        },
                    )
            })
            .collect();
        let _ = writeln!(
            s,
            "| {} means within ±{:.0} % of the paper's | {} | {} |",
            if id == "table1" { "Table 1" } else { "Table 2" },
            100.0 * tol,
            cells[0],
            cells[1]
        );
    }
    let _ = writeln!(s, "\nThe paper's best UNSWDST1 runs take 185–200 steps: below the lower bound with Strömbom's parameters, and within reach of the authors' model only when the stage-1 walk is shorter than the dog's speed allows, which is why the authors' Table 2 steps the dog one path sample per step in stage 1 (`shepherd reproduce --variants` writes the other pace, `authors-table2-dog-step`). Both blocks are reported below; the README explains which one the main tables use.\n");
}
