//! `shepherd sweep`: run a parameter sweep (or one shard of it), merge shards, or print a
//! Slurm job-array script. A thin layer over `shepherd-sweep`.

use crate::{command_line, global, say};
use anyhow::{Context as _, Result};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use shepherd_experiments::{write_manifest, MANIFEST};
use shepherd_sweep::{
    merge, report, slurm_script, Shard, ShardRun, SlurmOptions, SummaryReport, Sweep, RUNS_CSV,
};
use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// `shepherd sweep FILE [--out DIR] [--resume] [--shard I/N]`, `shepherd sweep FILE --slurm
/// ...`, `shepherd sweep FILE --check`, `shepherd sweep merge DIR [--partial]`, or `shepherd
/// sweep report DIR`.
#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub(crate) struct SweepArgs {
    #[command(subcommand)]
    action: Option<SweepAction>,
    /// The sweep file (TOML; format: the shepherd-sweep README).
    #[arg(required = true)]
    file: Option<PathBuf>,
    /// Output directory: the shard's rows go to DIR/shard-I-of-N.csv; an unsharded sweep also
    /// writes DIR/runs.csv (sorted by cell and run) and DIR/manifest.json when done.
    #[arg(long, default_value = "out/sweep")]
    out: PathBuf,
    /// Continue DIR's shard file: skip the runs it holds, drop a torn last line; refuse a file
    /// of a different sweep.
    #[arg(long)]
    resume: bool,
    /// Run only part I of N (1-based; round-robin over the runs). Default: the Slurm array
    /// task's (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT), else
    /// the whole sweep.
    #[arg(long, value_name = "I/N")]
    shard: Option<Shard>,
    /// Check the sweep file and every cell's scenario, print the cells, run nothing.
    #[arg(long, conflicts_with_all = ["resume", "shard", "slurm"])]
    check: bool,
    /// Print an sbatch job-array script that runs the sweep (one shard per task) instead of
    /// running it.
    #[arg(long)]
    slurm: bool,
    /// With --slurm: the #SBATCH --partition.
    #[arg(long, requires = "slurm")]
    partition: Option<String>,
    /// With --slurm: the #SBATCH --time of one task (e.g. 01:00:00).
    #[arg(long, requires = "slurm")]
    time: Option<String>,
    /// With --slurm: the #SBATCH --mem of one task (e.g. 2G).
    #[arg(long, requires = "slurm")]
    mem: Option<String>,
    /// With --slurm: tasks of the array, one shard each (default: 10, at most the runs).
    #[arg(long, requires = "slurm", value_name = "N")]
    array_tasks: Option<usize>,
    /// With --slurm: CPUs per task (each task runs that many threads).
    #[arg(long, requires = "slurm", default_value_t = 1, value_name = "C")]
    cpus_per_task: usize,
}

#[derive(clap::Subcommand)]
enum SweepAction {
    /// Merge the shard files of DIR into DIR/runs.csv (sorted by cell and run), write the
    /// summaries beside it (summary.md/.json/.csv, comparisons.csv, chart-*.svg) and
    /// DIR/manifest.json; fails (exit 1) when runs are missing, unless --partial.
    Merge {
        /// The directory the shards wrote (their --out).
        dir: PathBuf,
        /// Write runs.csv even with runs missing (its last line then says how many).
        #[arg(long)]
        partial: bool,
    },
    /// Write the summaries of DIR/runs.csv again (summary.md/.json/.csv, comparisons.csv,
    /// chart-*.svg) and DIR/manifest.json.
    Report {
        /// The directory holding runs.csv.
        dir: PathBuf,
    },
}

pub(crate) fn cmd_sweep(args: SweepArgs) -> Result<()> {
    match args.action {
        Some(SweepAction::Merge { dir, partial }) => return cmd_merge(&dir, partial),
        Some(SweepAction::Report { dir }) => return cmd_report(&dir),
        None => {}
    }
    let Some(file) = args.file else {
        anyhow::bail!("give a sweep file, or `merge DIR`");
    };
    let sweep = Sweep::load(&file)?;
    if args.check {
        return check(&file, &sweep);
    }
    if args.slurm {
        let absolute = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
        let exe = std::env::current_exe().context("cannot find the shepherd binary")?;
        let options = SlurmOptions {
            array_tasks: args
                .array_tasks
                .unwrap_or_else(|| sweep.job_count().clamp(1, 10)),
            cpus_per_task: args.cpus_per_task,
            partition: args.partition,
            time: args.time,
            mem: args.mem,
        };
        let script = slurm_script(
            &sweep,
            &exe,
            &absolute(&file),
            &absolute(&args.out),
            &options,
        )?;
        return global::emit(script.as_bytes());
    }
    let shard = match args.shard {
        Some(s) => s,
        None => Shard::from_slurm(|k| std::env::var(k).ok())
            .context("reading the Slurm array's variables")?
            .unwrap_or(Shard::WHOLE),
    };
    let out = &args.out;
    let start = Instant::now();
    let run = ShardRun::open(&sweep, shard, out, args.resume)?;
    // The set is incomplete until the merge writes a new manifest.
    match std::fs::remove_file(out.join(MANIFEST)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            return Err(anyhow::Error::new(e)
                .context(format!("cannot remove {}", out.join(MANIFEST).display())))
        }
        _ => {}
    }
    let bar = progress_bar(run.finished() + run.pending(), run.finished());
    let report = run.run(&|| bar.inc(1))?;
    bar.finish_and_clear();
    let runs_s = start.elapsed().as_secs_f64();
    let threads = rayon::current_num_threads();
    let done = format!(
        "shard {shard}: {} runs in {runs_s:.1} s on {threads} threads ({} already done); wrote {}",
        report.ran,
        report.skipped,
        report.path.display()
    );
    if shard.count() > 1 {
        return say(format_args!(
            "{done}\nwhen all {} shards are done: shepherd sweep merge {}",
            shard.count(),
            out.display()
        ));
    }
    let merged = merge(out, false)?;
    write_set_manifest(
        out,
        &merged.shards,
        &merged.summary,
        Some(sweep.seed()),
        &[("runs", runs_s)],
    )?;
    say(format_args!(
        "{done}; {} rows in {}; {}, manifest.json",
        merged.rows,
        merged.path.display(),
        summary_line(&merged.summary)
    ))
}

fn cmd_merge(dir: &Path, partial: bool) -> Result<()> {
    let start = Instant::now();
    let _ = std::fs::remove_file(dir.join(MANIFEST));
    let merged = merge(dir, partial)?;
    write_set_manifest(
        dir,
        &merged.shards,
        &merged.summary,
        None,
        &[("merge", start.elapsed().as_secs_f64())],
    )?;
    let missing = if merged.missing > 0 {
        format!(" ({} runs missing: partial)", merged.missing)
    } else {
        String::new()
    };
    say(format_args!(
        "merged {} shard file(s): {} rows{missing} in {}; {}, manifest.json",
        merged.shards.len(),
        merged.rows,
        merged.path.display(),
        summary_line(&merged.summary)
    ))
}

fn cmd_report(dir: &Path) -> Result<()> {
    let start = Instant::now();
    let _ = std::fs::remove_file(dir.join(MANIFEST));
    let summary = report(dir)?;
    // The shard logs stay listed in the manifest when they are still there.
    let shards: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|entries| {
            let mut v: Vec<PathBuf> = entries
                .flatten()
                .map(|e| e.path())
                .filter(|p| {
                    p.file_name()
                        .map(|n| n.to_string_lossy())
                        .is_some_and(|n| n.starts_with("shard-") && n.ends_with(".csv"))
                })
                .collect();
            v.sort();
            v
        })
        .unwrap_or_default();
    write_set_manifest(
        dir,
        &shards,
        &summary,
        None,
        &[("report", start.elapsed().as_secs_f64())],
    )?;
    say(format_args!("{}, manifest.json", summary_line(&summary)))
}

/// `wrote summary.md, ... in DIR (C cells, K comparisons)`.
fn summary_line(s: &SummaryReport) -> String {
    let names: Vec<String> = s
        .files
        .iter()
        .filter_map(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .collect();
    format!(
        "summaries of {} cells and {} comparisons: {}",
        s.cells,
        s.comparisons,
        names.join(", ")
    )
}

/// `manifest.json` of the set: runs.csv, its summaries and the shard logs it was merged from.
fn write_set_manifest(
    dir: &Path,
    shards: &[PathBuf],
    summary: &SummaryReport,
    seed: Option<u64>,
    timings: &[(&str, f64)],
) -> Result<()> {
    let mut files = vec![RUNS_CSV.to_string()];
    files.extend(
        summary
            .files
            .iter()
            .chain(shards)
            .filter_map(|p| p.file_name())
            .map(|n| n.to_string_lossy().into_owned()),
    );
    write_manifest(dir, &command_line(), seed, timings, &files)?;
    Ok(())
}

fn check(file: &Path, sweep: &Sweep) -> Result<()> {
    say(format_args!(
        "ok: {} — {} cells × {} runs = {} runs, seed {}, axes: {}{}; hash {}",
        file.display(),
        sweep.cells().len(),
        sweep.runs(),
        sweep.job_count(),
        sweep.seed(),
        if sweep.axes().is_empty() {
            "none".to_string()
        } else {
            sweep.axes().join(", ")
        },
        sweep
            .comparison()
            .map(|c| format!(" (comparison: {c})"))
            .unwrap_or_default(),
        sweep.hash()
    ))?;
    for (i, cell) in sweep.cells().iter().enumerate() {
        let values: Vec<String> = sweep
            .axes()
            .iter()
            .zip(cell.values())
            .map(|(k, v)| format!("{k} = {v}"))
            .collect();
        say(format_args!("cell {i}: {}", values.join(", ")))?;
    }
    Ok(())
}

/// A bar with the ETA on a terminal's stderr; hidden when stderr is not a terminal or with
/// `--quiet`.
fn progress_bar(total: usize, done: usize) -> ProgressBar {
    let bar = ProgressBar::new(total as u64);
    if global::progress() && std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} runs, ETA {eta} {msg}",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar.set_position(done as u64);
    bar.reset_eta();
    bar
}
