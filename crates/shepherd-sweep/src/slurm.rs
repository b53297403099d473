//! `shepherd sweep FILE --slurm`: an `sbatch` job-array script whose tasks each run one shard.

use crate::{Shard, Sweep, SweepError, MAX_SHARDS};
use std::path::Path;

/// The `#SBATCH` settings of [`slurm_script`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SlurmOptions {
    /// Tasks of the array, each one shard (`--array=0-(N-1)`).
    pub array_tasks: usize,
    /// CPUs per task (`--cpus-per-task`; the task runs that many threads).
    pub cpus_per_task: usize,
    /// `--partition`, if given.
    pub partition: Option<String>,
    /// `--time` (e.g. `01:00:00`), if given.
    pub time: Option<String>,
    /// `--mem` (e.g. `2G`), if given.
    pub mem: Option<String>,
}

/// `s` in single quotes for a POSIX shell.
fn quoted(s: &str) -> String {
    format!("'{}'", s.replace('\'', "'\\''"))
}

/// Checks a value that goes on an `#SBATCH` line (no spaces, quotes or control characters).
fn directive(name: &str, value: &str) -> Result<(), SweepError> {
    let ok = !value.is_empty()
        && value
            .chars()
            .all(|c| !c.is_whitespace() && !c.is_control() && !"'\"\\$`".contains(c));
    if ok {
        Ok(())
    } else {
        Err(SweepError::invalid(
            "--slurm",
            None,
            name,
            format!("{value:?} cannot go on an #SBATCH line"),
            "give a value without spaces or quotes, e.g. --time 01:00:00 --mem 2G",
        ))
    }
}

/// The `sbatch` script that runs `sweep` (the file at `sweep_file`) as a job array of
/// `options.array_tasks` tasks: task `k` runs `exe --threads C sweep FILE --out OUT --resume`,
/// which takes shard `k+1/N` from Slurm's variables ([`Shard::from_slurm`]) and writes
/// `OUT/shard-(k+1)-of-N.csv`; a requeued task resumes its shard. Paths are used as given: pass
/// absolute ones when the job runs elsewhere.
///
/// # Errors
/// `array_tasks` or `cpus_per_task` out of range, or a setting that cannot go on an `#SBATCH`
/// line.
pub fn slurm_script(
    sweep: &Sweep,
    exe: &Path,
    sweep_file: &Path,
    out: &Path,
    options: &SlurmOptions,
) -> Result<String, SweepError> {
    let n = options.array_tasks;
    Shard::new(0, n).map_err(|e| {
        SweepError::invalid(
            "--slurm",
            None,
            "array-tasks",
            e.to_string(),
            format!("use 1..={MAX_SHARDS} tasks"),
        )
    })?;
    if !(1..=1024).contains(&options.cpus_per_task) {
        return Err(SweepError::invalid(
            "--slurm",
            None,
            "cpus-per-task",
            format!("must be in 1..=1024, got {}", options.cpus_per_task),
            "use e.g. --cpus-per-task 4",
        ));
    }
    let mut lines = vec![
        "#!/bin/bash".to_string(),
        "#SBATCH --job-name=shepherd-sweep".to_string(),
        format!("#SBATCH --array=0-{}", n - 1),
        format!("#SBATCH --cpus-per-task={}", options.cpus_per_task),
    ];
    for (name, value) in [
        ("partition", &options.partition),
        ("time", &options.time),
        ("mem", &options.mem),
    ] {
        if let Some(v) = value {
            directive(name, v)?;
            lines.push(format!("#SBATCH --{name}={v}"));
        }
    }
    let out_text = out.display().to_string();
    if directive("out", &out_text).is_ok() {
        lines.push(format!("#SBATCH --output={out_text}/slurm-%A_%a.out"));
    }
    let exe = quoted(&exe.display().to_string());
    let out_q = quoted(&out_text);
    let per_task = sweep.job_count().div_ceil(n);
    lines.extend([
        String::new(),
        format!(
            "# The sweep {} ({} cells x {} runs = {} runs, hash {}…) in {n} tasks of at most {per_task} runs.",
            sweep.origin(),
            sweep.cells().len(),
            sweep.runs(),
            sweep.job_count(),
            &sweep.hash()[..12]
        ),
        "# Task k runs shard k+1 of N (from SLURM_ARRAY_TASK_ID/COUNT/MIN) into".to_string(),
        format!("# {out_text}/shard-(k+1)-of-{n}.csv; a requeued or re-submitted task resumes its shard."),
        format!("# Create the output directory before sbatch (Slurm does not): mkdir -p {out_q}"),
        "# When every task has finished, merge the shards into runs.csv:".to_string(),
        format!("#   {exe} sweep merge {out_q}"),
        "set -euo pipefail".to_string(),
        format!(
            "exec {exe} --quiet --threads \"${{SLURM_CPUS_PER_TASK:-1}}\" sweep {} --out {out_q} --resume",
            quoted(&sweep_file.display().to_string())
        ),
    ]);
    Ok(lines.join("\n") + "\n")
}
