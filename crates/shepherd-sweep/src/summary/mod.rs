//! The statistics of a merged sweep, written beside `runs.csv`: `summary.md`, `summary.json`,
//! `summary.csv`, `comparisons.csv` and `chart-<axis>-<metric>.svg`, all atomically and
//! all the same bytes for the same `runs.csv`.

mod charts;
mod compute;
mod read;
mod write;

pub use charts::MAX_FACETS;

use crate::merge::write_atomic;
use crate::{SweepError, RUNS_CSV};
use std::path::{Path, PathBuf};

/// The version of the summary files' format (`summary.json`'s `format`).
pub const SUMMARY_FORMAT: &str = "shepherd-sweep-summary/1";

/// The summary files every report writes, in order (charts follow).
pub const SUMMARY_FILES: [&str; 4] = [
    "summary.md",
    "summary.json",
    "summary.csv",
    "comparisons.csv",
];

/// What [`report`] wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SummaryReport {
    /// Every file written, [`SUMMARY_FILES`] then the charts, in `dir`.
    pub files: Vec<PathBuf>,
    /// Cells summarised (every cell of the sweep, those without a row included).
    pub cells: usize,
    /// Comparisons made (pairs of comparison values within a group).
    pub comparisons: usize,
}

/// Reads `dir/runs.csv` and writes its summaries beside it: per cell the success rate with a
/// 95 % Wilson interval and the steps' descriptives with a seeded 95 % bootstrap CI of the
/// mean; between the values of the sweep's comparison axis, Mann–Whitney U, A12 and Holm's
/// correction; a line chart per numeric axis and metric. The crate README has the formats.
/// Chart files of an earlier report that this one does not write are left as they are.
///
/// # Errors
/// `runs.csv` is missing or unreadable, or malformed (one line naming the file, the line and
/// the field); a file cannot be written.
pub fn report(dir: &Path) -> Result<SummaryReport, SweepError> {
    let table = read::read_runs(&dir.join(RUNS_CSV))?;
    let stats = compute::compute(&table);
    let (charts, skipped) = charts::charts(&table, &stats);
    let names: Vec<(String, String)> = charts
        .iter()
        .map(|c| (c.name.clone(), c.part.clone()))
        .collect();
    let contents = [
        write::summary_md(&table, &stats, &names, &skipped),
        write::summary_json(&table, &stats),
        write::summary_csv(&table, &stats),
        write::comparisons_csv(&table, &stats),
    ];
    let mut files = Vec::new();
    for (name, bytes) in SUMMARY_FILES.iter().zip(&contents) {
        let path = dir.join(name);
        write_atomic(&path, bytes)?;
        files.push(path);
    }
    for c in &charts {
        let path = dir.join(&c.name);
        write_atomic(&path, c.svg.as_bytes())?;
        files.push(path);
    }
    Ok(SummaryReport {
        files,
        cells: stats.cells.len(),
        comparisons: stats.comparisons.len(),
    })
}
