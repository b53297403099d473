//! The `shepherd` command-line tool: run, validate and reproduce the paper's experiments.
//!
//! A thin layer over `shepherd-experiments`: argument parsing, progress bars, file writing and
//! one-line error messages.

use anyhow::{bail, Context as _, Result};
use clap::{Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use shepherd_experiments::builtin::PaperModel;
use shepherd_experiments::{
    plan_initial, planner_quality, prepare_output_dir, report_markdown, run_seed, run_tables,
    run_with_seed, table1_plan, table1_plan_for, table2_other_pace_plan, table2_paced_plan,
    table2_plan, table2_plan_for, trajectory_csv, trajectory_svg, write_atomic, write_figures,
    Scenario, TablePlan, Timings,
};
use shepherd_flock::Trajectory;
use shepherd_planning::PlanStage;
use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "shepherd",
    version,
    about = "Sheepdog herding simulation with differential-evolution path planning"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario once; write summary.json, trajectory.csv and field.svg.
    Run {
        /// The scenario file (TOML).
        config: PathBuf,
        /// The run's seed (default: derived from the file's base seed, run 0).
        #[arg(long)]
        seed: Option<u64>,
        /// Output directory.
        #[arg(long, default_value = "out/run")]
        out: PathBuf,
    },
    /// Check a scenario file and explain what is wrong with it.
    Validate {
        /// The scenario file (TOML).
        config: PathBuf,
    },
    /// The planner alone on a scenario's initial state; prints length, violation, the exact
    /// optimum and their ratio, and writes plan.svg.
    Plan {
        /// The scenario file (TOML).
        config: PathBuf,
        /// Stage 1 (the dog's path to the driving point) or 2 (the flock's path to the goal).
        #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u8).range(1..=2))]
        stage: u8,
        /// The run's seed (spawn and DE; default: derived from the file's base seed, run 0).
        #[arg(long)]
        seed: Option<u64>,
        /// Output directory.
        #[arg(long, default_value = "out/plan")]
        out: PathBuf,
    },
    /// Reproduce the paper's tables; with no table named, both, plus figures and report.md.
    Reproduce {
        /// Which table.
        table: Option<TableArg>,
        /// Runs per cell (default: the paper's).
        #[arg(long)]
        runs: Option<usize>,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Also run Table 2's UNSWDST1 column with the other stage-1 pace of each model
        /// (`table2-paced`, `authors-table2-dog-step`; with no table named).
        #[arg(long)]
        variants: bool,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum TableArg {
    /// Table 1: Strömbom vs UNSWDST, no obstacles.
    Table1,
    /// Table 2: UNSWDST vs UNSWDST1 among obstacles.
    Table2,
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    match dispatch(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            // One line: the outermost context and its causes, joined.
            let mut msg = e.to_string();
            for cause in e.chain().skip(1) {
                let c = cause.to_string();
                if !msg.contains(&c) {
                    msg.push_str(": ");
                    msg.push_str(&c);
                }
            }
            eprintln!("error: {}", msg.replace('\n', " "));
            std::process::ExitCode::FAILURE
        }
    }
}

fn dispatch(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Run { config, seed, out } => cmd_run(&config, seed, &out),
        Command::Validate { config } => cmd_validate(&config),
        Command::Plan {
            config,
            stage,
            seed,
            out,
        } => cmd_plan(&config, stage, seed, &out),
        Command::Reproduce {
            table,
            runs,
            out,
            variants,
        } => cmd_reproduce(table, runs, variants, &out),
    }
}

fn load(config: &Path) -> Result<Scenario> {
    Ok(Scenario::load(config)?)
}

fn write(path: &Path, contents: impl AsRef<[u8]>) -> Result<()> {
    Ok(write_atomic(path, contents.as_ref())?)
}

fn cmd_validate(config: &Path) -> Result<()> {
    let s = load(config)?;
    println!(
        "ok: {} — {} policy, N = {}, {} obstacle(s), {} field {}×{}, goal ({}, {}) r = {} ({}), step cap {}, {} run(s), seed {}",
        config.display(),
        s.policy,
        s.flock.n,
        s.obstacles.len(),
        match s.field.kind {
            shepherd_experiments::FieldKind::Open => "open",
            shepherd_experiments::FieldKind::Paddock => "paddock",
        },
        s.field.max.x - s.field.min.x,
        s.field.max.y - s.field.min.y,
        s.goal.center.x,
        s.goal.center.y,
        s.goal.radius,
        criterion_name(&s),
        s.step_cap(),
        s.runs,
        s.seed
    );
    Ok(())
}

fn criterion_name(s: &Scenario) -> &'static str {
    match s.goal.criterion {
        shepherd_flock::SuccessCriterion::AllSheep => "all sheep",
        shepherd_flock::SuccessCriterion::Gcm => "GCM",
    }
}

fn cmd_run(config: &Path, seed: Option<u64>, out: &Path) -> Result<()> {
    let scenario = load(config)?;
    prepare_output_dir(out)?;
    let seed = seed.unwrap_or_else(|| run_seed(scenario.seed, 0));
    let mut trajectory = Trajectory::default();
    let t = Instant::now();
    let result = run_with_seed(&scenario, 0, seed, &mut trajectory)?;
    let elapsed = t.elapsed().as_secs_f64();
    let o = &result.outcome;
    let summary = serde_json::json!({
        "scenario": scenario.name,
        "config": config.display().to_string(),
        "policy": scenario.policy.as_str(),
        "n": scenario.flock.n,
        "seed": seed,
        "success": o.success,
        "steps": o.steps,
        "step_cap": scenario.step_cap(),
        "criterion": criterion_name(&scenario),
        "goal": { "center": [scenario.goal.center.x, scenario.goal.center.y], "radius": scenario.goal.radius },
        "final_spread": o.final_spread,
        "final_gcm": [o.final_gcm.x, o.final_gcm.y],
        "final_gcm_to_goal": o.final_gcm_to_goal,
        "sheep_in_goal": o.sheep_in_goal,
        "modes": o.modes,
        "elapsed_s": elapsed,
    });
    write(
        &out.join("summary.json"),
        serde_json::to_string_pretty(&summary)? + "\n",
    )?;
    write(&out.join("trajectory.csv"), trajectory_csv(&trajectory))?;
    let title = format!(
        "{} — {} N = {}, seed {seed}: {} in {} steps",
        scenario.name,
        scenario.policy.display_name(),
        scenario.flock.n,
        if o.success { "success" } else { "failure" },
        o.steps
    );
    write(
        &out.join("field.svg"),
        trajectory_svg(&scenario, &trajectory, &title),
    )?;
    println!(
        "{} ({}, N = {}, seed {seed}): {} in {} steps (cap {}, {} criterion; {}/{} sheep in goal, final spread {:.1}); wrote {}/{{summary.json,trajectory.csv,field.svg}}",
        scenario.name,
        scenario.policy,
        scenario.flock.n,
        if o.success { "success" } else { "FAILED" },
        o.steps,
        scenario.step_cap(),
        criterion_name(&scenario),
        o.sheep_in_goal,
        scenario.flock.n,
        o.final_spread,
        out.display()
    );
    Ok(())
}

fn cmd_plan(config: &Path, stage: u8, seed: Option<u64>, out: &Path) -> Result<()> {
    let scenario = load(config)?;
    prepare_output_dir(out)?;
    let seed = seed.unwrap_or_else(|| run_seed(scenario.seed, 0));
    let which = if stage == 1 {
        PlanStage::Stage1
    } else {
        PlanStage::Stage2
    };
    let t = Instant::now();
    let plan = plan_initial(&scenario, which, seed)?;
    let elapsed = t.elapsed().as_secs_f64();
    let r = &plan.report;
    let exact = match &plan.exact {
        Ok(e) => format!(
            "exact optimum {:.3}, ratio {:.4}",
            e.length,
            r.length / e.length
        ),
        Err(e) => format!("no exact optimum ({e})"),
    };
    let title = format!(
        "{}: stage {stage}, seed {seed}: DE {:.1} (violation {:.3}), {exact}",
        scenario.name, r.length, r.violation
    );
    write(&out.join("plan.svg"), plan.to_svg(&scenario, &title))?;
    println!(
        "{} stage {stage} (seed {seed}): from ({:.1}, {:.1}) to ({:.1}, {:.1}); DE length {:.3}, violation {:.3} ({}), {exact}; {} evaluations in {:.2} s; wrote {}",
        scenario.name,
        plan.start.x,
        plan.start.y,
        plan.target.x,
        plan.target.y,
        r.length,
        r.violation,
        if r.is_feasible() { "feasible" } else { "infeasible" },
        r.evaluations,
        elapsed,
        out.join("plan.svg").display()
    );
    Ok(())
}

fn progress_bar(total: usize) -> ProgressBar {
    let bar = ProgressBar::new(total as u64);
    if std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
        if let Ok(style) =
            ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} runs {msg}")
        {
            bar.set_style(style.progress_chars("=> "));
        }
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar
}

/// Seeds per layout of the planner-quality tables (both stages).
const QUALITY_SEEDS: usize = 20;

fn cmd_reproduce(
    table: Option<TableArg>,
    runs: Option<usize>,
    variants: bool,
    out: &Path,
) -> Result<()> {
    if runs == Some(0) {
        bail!("--runs must be at least 1");
    }
    prepare_output_dir(out)?;
    let plans: Vec<TablePlan> = match table {
        Some(TableArg::Table1) => vec![
            table1_plan(runs)?,
            table1_plan_for(PaperModel::Authors, runs)?,
        ],
        Some(TableArg::Table2) => vec![
            table2_plan(runs)?,
            table2_plan_for(PaperModel::Authors, runs)?,
        ],
        None => {
            let mut plans = vec![
                table1_plan_for(PaperModel::Authors, runs)?,
                table2_plan_for(PaperModel::Authors, runs)?,
                table1_plan(runs)?,
                table2_plan(runs)?,
            ];
            if variants {
                plans.push(table2_other_pace_plan(PaperModel::Authors, runs)?);
                plans.push(table2_paced_plan(runs)?);
            }
            plans
        }
    };
    let total: usize = plans.iter().map(TablePlan::total_runs).sum();
    let bar = progress_bar(total);
    let start = Instant::now();
    let tables = run_tables(plans, &|| bar.inc(1)).context("running the tables")?;
    bar.finish_and_clear();
    let runs_s = start.elapsed().as_secs_f64();
    let threads = rayon::current_num_threads();
    let mut written = Vec::new();
    for table in &tables {
        println!("{}", table.to_text());
        for (file, contents) in [
            (format!("{}.md", table.id), table.to_markdown()),
            (format!("{}.json", table.id), table.to_json() + "\n"),
            (format!("{}_runs.csv", table.id), table.runs_csv()),
        ] {
            write(&out.join(&file), contents)?;
            written.push(file);
        }
    }
    println!("{total} runs in {runs_s:.1} s on {threads} threads");
    let mut quality = Vec::new();
    if matches!(table, Some(TableArg::Table2) | None) {
        for (stage, file) in [
            (PlanStage::Stage1, "stage1_quality.md"),
            (PlanStage::Stage2, "stage2_quality.md"),
        ] {
            let t = Instant::now();
            let q = planner_quality(stage, QUALITY_SEEDS)
                .with_context(|| format!("{} table", file.trim_end_matches(".md")))?;
            println!("{}({:.1} s)\n", q.to_text(), t.elapsed().as_secs_f64());
            write(&out.join(file), q.to_markdown())?;
            written.push(file.into());
            quality.push(q);
        }
    }
    if table.is_none() {
        let t = Instant::now();
        let figures = write_figures(out, &tables)?;
        let figures_s = t.elapsed().as_secs_f64();
        let timings = Timings {
            runs_s,
            figures_s,
            runs: total,
            threads,
        };
        write(
            &out.join("report.md"),
            report_markdown(&tables, &quality, &figures, &timings),
        )?;
        written.push("report.md".into());
        written.extend(figures.iter().map(|f| f.file.clone()));
        println!("figures in {figures_s:.1} s");
    }
    println!(
        "took {:.1} s; wrote in {}: {}",
        start.elapsed().as_secs_f64(),
        out.display(),
        written.join(", ")
    );
    Ok(())
}
