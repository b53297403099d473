//! Reading `runs.csv` back for the summaries: the metadata (with the seed), the axes from the
//! header, and each cell's axis values, steps and successes, every field checked.

use crate::rows::{read_rows, Meta, OUTCOME_COLUMNS};
use crate::SweepError;
use std::path::Path;

/// `runs.csv`, read back.
#[derive(Debug)]
pub(crate) struct RunsTable {
    pub(crate) meta: Meta,
    /// The sweep's seed (from the first line).
    pub(crate) seed: u64,
    /// The axes' dotted keys, in column order.
    pub(crate) axes: Vec<String>,
    /// One entry per cell of the sweep (`meta.cells`), in cell order.
    pub(crate) cells: Vec<CellRuns>,
}

/// The runs of one cell found in the file, in run order.
#[derive(Debug, Clone, Default)]
pub(crate) struct CellRuns {
    /// The axis values (as written in the rows); `None` when the cell has no row.
    pub(crate) values: Option<Vec<String>>,
    /// Steps of every run.
    pub(crate) steps: Vec<f64>,
    /// Whether each run succeeded.
    pub(crate) success: Vec<bool>,
}

const HINT: &str = "runs.csv is written by `shepherd sweep merge DIR`: merge again";

/// Reads and checks `path` (a merged `runs.csv`).
pub(crate) fn read_runs(path: &Path) -> Result<RunsTable, SweepError> {
    let bytes = std::fs::read(path).map_err(|e| SweepError::io(path, "cannot read the file", e))?;
    let Some(file) = read_rows(path, &bytes)? else {
        return Err(SweepError::output(
            path,
            None,
            "holds no header (an empty or torn file)",
            HINT,
        ));
    };
    let Some(seed) = file.meta.seed else {
        return Err(SweepError::row_field(
            path,
            1,
            "seed",
            "the first line has no seed=S (written by an older shepherd)",
            "run the sweep again with this version",
        ));
    };
    let header: Vec<&str> = file.header.iter().collect();
    let outcome_at = header.len().checked_sub(OUTCOME_COLUMNS.len());
    let well_formed = outcome_at.is_some_and(|k| {
        k >= 3 && header[..3] == ["cell", "run", "seed"] && header[k..] == *OUTCOME_COLUMNS
    });
    let (true, Some(outcome_at)) = (well_formed, outcome_at) else {
        return Err(SweepError::row_field(
            path,
            2,
            "header",
            format!(
                "is not cell,run,seed, the axes, then {}",
                OUTCOME_COLUMNS.join(",")
            ),
            HINT,
        ));
    };
    let axes: Vec<String> = header[3..outcome_at]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let (steps_at, success_at) = (outcome_at, outcome_at + 1);
    let mut cells = vec![CellRuns::default(); file.meta.cells];
    let mut seen = std::collections::HashSet::new();
    for ((cell, run, record), &line) in file.rows.iter().zip(&file.lines) {
        if !seen.insert((*cell, *run)) {
            return Err(SweepError::row_field(
                path,
                line,
                "run",
                format!("cell {cell} run {run} appears twice"),
                HINT,
            ));
        }
        let field = |i: usize| record.get(i).unwrap_or("");
        let steps = field(steps_at);
        let Ok(steps) = steps.parse::<u64>() else {
            return Err(SweepError::row_field(
                path,
                line,
                "steps",
                format!("`{steps}` is not a whole number of steps"),
                HINT,
            ));
        };
        let success = match field(success_at) {
            "true" => true,
            "false" => false,
            other => {
                return Err(SweepError::row_field(
                    path,
                    line,
                    "success",
                    format!("`{other}` is not true or false"),
                    HINT,
                ))
            }
        };
        let values: Vec<String> = (3..outcome_at).map(|i| field(i).to_string()).collect();
        let c = &mut cells[*cell];
        match &c.values {
            None => c.values = Some(values),
            Some(first) => {
                if let Some(k) = (0..values.len()).find(|&k| values[k] != first[k]) {
                    return Err(SweepError::row_field(
                        path,
                        line,
                        &axes[k],
                        format!(
                            "cell {cell} has `{}` here and `{}` in its first row",
                            values[k], first[k]
                        ),
                        HINT,
                    ));
                }
            }
        }
        c.steps.push(steps as f64);
        c.success.push(success);
    }
    Ok(RunsTable {
        meta: file.meta,
        seed,
        axes,
        cells,
    })
}
