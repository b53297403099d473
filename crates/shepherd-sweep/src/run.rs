//! Running a shard: its append log (`shard-I-of-N.csv`), one row appended and flushed as each
//! run ends, runs in parallel over rayon's current pool; `resume` skips the rows already there.

use crate::rows::{header, read_rows, record_bytes, run_fields, Meta, COMPLETE};
use crate::{Shard, Sweep, SweepError};
use rayon::prelude::*;
use shepherd_flock::NoRecorder;
use std::collections::HashSet;
use std::fs::{File, OpenOptions};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// A shard ready to run: its log opened (begun, or read back with `resume`), and the runs it
/// still has to do.
#[derive(Debug)]
pub struct ShardRun<'a> {
    sweep: &'a Sweep,
    path: PathBuf,
    file: File,
    pending: Vec<usize>,
    finished: usize,
    was_complete: bool,
}

/// What [`ShardRun::run`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShardReport {
    /// The shard's log.
    pub path: PathBuf,
    /// Runs run now.
    pub ran: usize,
    /// Runs found done in the log (with `resume`).
    pub skipped: usize,
}

impl<'a> ShardRun<'a> {
    /// Opens `dir/shard-I-of-N.csv` for `shard` of `sweep`. Without `resume` the file must not
    /// exist. With `resume` an existing file is read back: a torn last line (a row cut by a
    /// kill) is cut off, its rows are skipped, and a file of another sweep is refused.
    ///
    /// # Errors
    /// The directory or file cannot be written; the file exists without `resume`; it was
    /// written by a different sweep ([`SweepError::is_mismatch`]), for another shard, or holds
    /// rows that are not this shard's.
    pub fn open(
        sweep: &'a Sweep,
        shard: Shard,
        dir: &Path,
        resume: bool,
    ) -> Result<Self, SweepError> {
        std::fs::create_dir_all(dir)
            .map_err(|e| SweepError::io(dir, "cannot create the directory", e))?;
        let path = dir.join(shard.file_name());
        let meta = Meta::of(sweep, Some(shard));
        let mut done = HashSet::new();
        let mut was_complete = false;
        let existing = match std::fs::read(&path) {
            Ok(bytes) => Some(bytes),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
            Err(e) => return Err(SweepError::io(&path, "cannot read the file", e)),
        };
        let file = match existing {
            Some(_) if !resume => {
                return Err(SweepError::output(
                    &path,
                    None,
                    "exists",
                    "pass --resume to continue it, or remove it to start again",
                ))
            }
            Some(bytes) => match read_rows(&path, &bytes)? {
                None => begin(&path, &meta, sweep)?,
                Some(log) => {
                    if log.meta.hash != meta.hash {
                        return Err(SweepError::mismatch(
                            &path,
                            format!(
                                "was written by a different sweep (hash {}…, this sweep's is {}…)",
                                &log.meta.hash[..log.meta.hash.len().min(12)],
                                &meta.hash[..12]
                            ),
                        ));
                    }
                    if log.meta != meta || log.header.iter().ne(header(sweep).iter()) {
                        return Err(SweepError::output(
                            &path,
                            Some(1),
                            "has another shard's or another format's header",
                            "remove it to start again",
                        ));
                    }
                    for (cell, run, _) in &log.rows {
                        let job = cell * sweep.runs() + run;
                        if !shard.owns(job) {
                            return Err(SweepError::output(
                                &path,
                                None,
                                format!("holds cell {cell} run {run}, not a run of shard {shard}"),
                                "remove it to start again",
                            ));
                        }
                        done.insert(job);
                    }
                    was_complete = log.complete;
                    let file = OpenOptions::new()
                        .append(true)
                        .open(&path)
                        .map_err(|e| SweepError::io(&path, "cannot open the file", e))?;
                    // Drop a torn last line: the run it was cut from runs again.
                    file.set_len(log.whole_len as u64)
                        .map_err(|e| SweepError::io(&path, "cannot cut the torn last line", e))?;
                    file
                }
            },
            None => begin(&path, &meta, sweep)?,
        };
        let pending: Vec<usize> = shard
            .jobs(sweep.job_count())
            .filter(|j| !done.contains(j))
            .collect();
        Ok(Self {
            sweep,
            path,
            file,
            pending,
            finished: done.len(),
            was_complete,
        })
    }

    /// The shard's log file.
    pub fn path(&self) -> &Path {
        &self.path
    }
    /// Runs still to run.
    pub fn pending(&self) -> usize {
        self.pending.len()
    }
    /// Runs found done in the log.
    pub fn finished(&self) -> usize {
        self.finished
    }

    /// Runs the pending runs in parallel (rayon's current pool), appending each row and
    /// flushing it as the run ends (in completion order), then `# complete`. `progress` is
    /// called once per finished run, from worker threads.
    ///
    /// # Errors
    /// A run that cannot be run (the rows already written stay; the runs in flight finish
    /// first), or the log cannot be written.
    pub fn run(self, progress: &(dyn Fn() + Sync)) -> Result<ShardReport, SweepError> {
        let sweep = self.sweep;
        let runs = sweep.runs();
        let path = &self.path;
        let file = Mutex::new(self.file);
        self.pending
            .par_iter()
            .with_max_len(1)
            .try_for_each(|&job| {
                let (cell, run) = (job / runs, job % runs);
                let seed = sweep.seed_of(cell, run);
                let scenario = sweep.cells()[cell].scenario();
                let result =
                    shepherd_experiments::run_with_seed(scenario, run, seed, &mut NoRecorder)
                        .map_err(|e| {
                            SweepError::run(
                                sweep.origin(),
                                format!("cell {cell} run {run} (seed {seed}) failed"),
                                e,
                            )
                        })?;
                let row = record_bytes(run_fields(sweep, cell, run, seed, &result.outcome));
                let mut f = file.lock().unwrap_or_else(|p| p.into_inner());
                f.write_all(&row)
                    .and_then(|()| f.flush())
                    .map_err(|e| SweepError::io(path, "cannot append a row", e))?;
                drop(f);
                progress();
                Ok(())
            })?;
        let mut f = file.into_inner().unwrap_or_else(|p| p.into_inner());
        if !self.was_complete {
            f.write_all(format!("{COMPLETE}\n").as_bytes())
                .and_then(|()| f.flush())
                .map_err(|e| SweepError::io(path, "cannot mark the file complete", e))?;
        }
        Ok(ShardReport {
            path: self.path.clone(),
            ran: self.pending.len(),
            skipped: self.finished,
        })
    }
}

/// A new log: the metadata and header lines, written whole (a temporary file renamed).
fn begin(path: &Path, meta: &Meta, sweep: &Sweep) -> Result<File, SweepError> {
    let mut text = meta.line().into_bytes();
    text.push(b'\n');
    text.extend(record_bytes(header(sweep)));
    crate::merge::write_atomic(path, &text)?;
    OpenOptions::new()
        .append(true)
        .open(path)
        .map_err(|e| SweepError::io(path, "cannot open the file", e))
}
