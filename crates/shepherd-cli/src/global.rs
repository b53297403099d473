//! The options every subcommand takes (`--quiet`, `--threads`) and the output mode they set.
//!
//! The mode is set once, before the subcommand runs, and read by the printing helpers: a
//! process runs one command, so a process-wide setting is simpler than threading it through
//! every command.

use anyhow::{bail, Context as _, Result};
use std::io::Write as _;
use std::sync::atomic::{AtomicBool, Ordering};

/// The most `--threads` accepts: far more than any machine this runs on has cores, and few
/// enough that the pool can always be started.
pub(crate) const MAX_THREADS: usize = 1024;

/// `shepherd [--quiet] [--threads N] COMMAND`: options of every subcommand.
#[derive(clap::Args, Debug, Clone, Copy)]
pub(crate) struct GlobalArgs {
    /// No progress bar and no summary lines (errors still go to stderr; `--json` documents
    /// and `completions` are still printed).
    #[arg(long, short, global = true)]
    pub(crate) quiet: bool,
    /// Worker threads of the parallel runs (default: `RAYON_NUM_THREADS`, else one per core;
    /// results are the same for any N).
    #[arg(long, global = true, value_name = "N")]
    pub(crate) threads: Option<usize>,
}

impl GlobalArgs {
    /// Checks `--threads` and sizes rayon's global pool with it.
    ///
    /// # Errors
    /// `--threads` out of `1..=MAX_THREADS`, or a pool that cannot be started.
    pub(crate) fn apply(&self) -> Result<()> {
        let Some(n) = self.threads else {
            return Ok(());
        };
        if n == 0 {
            bail!("--threads must be at least 1, got 0");
        }
        if n > MAX_THREADS {
            bail!("--threads must be at most {MAX_THREADS}, got {n}");
        }
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .with_context(|| format!("cannot start {n} worker threads"))
    }
}

/// Whether human summary lines go to stdout (neither `--quiet` nor `--json`).
static HUMAN: AtomicBool = AtomicBool::new(true);
/// Whether a progress bar may be drawn on stderr (not `--quiet`).
static PROGRESS: AtomicBool = AtomicBool::new(true);
/// Whether the command prints a JSON document on stdout (`--json`).
static JSON: AtomicBool = AtomicBool::new(false);

/// Sets the output mode of this process.
pub(crate) fn set_mode(quiet: bool, json: bool) {
    HUMAN.store(!quiet && !json, Ordering::Relaxed);
    PROGRESS.store(!quiet, Ordering::Relaxed);
    JSON.store(json, Ordering::Relaxed);
}

/// Whether human summary lines are printed.
pub(crate) fn human() -> bool {
    HUMAN.load(Ordering::Relaxed)
}

/// Whether a progress bar may be drawn.
pub(crate) fn progress() -> bool {
    PROGRESS.load(Ordering::Relaxed)
}

/// Whether the command prints a JSON document.
pub(crate) fn json() -> bool {
    JSON.load(Ordering::Relaxed)
}

/// Writes `bytes` on stdout whatever the mode; a closed pipe is [`crate::ClosedPipe`], any
/// other failure an error.
pub(crate) fn emit(bytes: &[u8]) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(crate::ClosedPipe.into()),
        Err(e) => Err(anyhow::Error::new(e).context("cannot write to stdout")),
    }
}
