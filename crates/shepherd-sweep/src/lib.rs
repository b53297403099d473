#![doc = include_str!("../README.md")]

mod error;
mod expand;
mod file;
mod merge;
mod rows;
mod run;
mod shard;
mod slurm;
mod summary;
mod sweep;

pub use error::SweepError;
pub use file::{builtin_names, MAX_AXIS_VALUES, MAX_SWEEP_FILE_BYTES};
pub use merge::{merge, MergeReport, RUNS_CSV};
pub use rows::OUTCOME_COLUMNS;
pub use run::{ShardReport, ShardRun};
pub use shard::{Shard, ShardError, MAX_SHARDS};
pub use slurm::{slurm_script, SlurmOptions};
pub use summary::{report, SummaryReport, MAX_FACETS, SUMMARY_FILES, SUMMARY_FORMAT};
pub use sweep::{Cell, Sweep, MAX_CELLS, MAX_JOBS};
