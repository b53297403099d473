//! The statistics of a summary, every one from `shepherd-stats`: per cell the success rate
//! with its Wilson interval and the steps' descriptives with a seeded bootstrap CI; between the
//! comparison axis' values in each group of cells, Mann–Whitney U, A12 and Holm's correction.

use super::read::RunsTable;
use shepherd_experiments::run_seed;
use shepherd_stats::{
    a12, bootstrap_mean_ci, describe, holm, mann_whitney_u, wilson_95, Descriptives, Interval,
    MannWhitney, A12,
};

/// One cell's statistics; `None` where a statistic is undefined (no run, no success, one value).
#[derive(Debug, Clone)]
pub(crate) struct CellStats {
    pub(crate) cell: usize,
    /// Axis values; `None` for a cell without a row (a partial merge).
    pub(crate) values: Option<Vec<String>>,
    pub(crate) n: usize,
    pub(crate) successes: usize,
    /// The success rate and its 95 % Wilson interval (`None` when `n = 0`).
    pub(crate) success: Option<(f64, Interval)>,
    /// Steps of the successful runs (`None` without a success).
    pub(crate) steps: Option<Descriptives>,
    /// The 95 % percentile-bootstrap CI of `steps.mean`.
    pub(crate) steps_ci: Option<Interval>,
    /// The seed of that bootstrap.
    pub(crate) bootstrap_seed: u64,
    /// Steps of every run, a failure counted at the steps it ran (the step cap).
    pub(crate) all_steps: Option<Descriptives>,
}

/// One comparison: two values of the comparison axis within a group of cells that agree on
/// every other axis.
#[derive(Debug, Clone)]
pub(crate) struct Comparison {
    /// The group's index (groups in order of their first cell).
    pub(crate) group: usize,
    /// The cells compared: `a` has the earlier comparison value.
    pub(crate) a: usize,
    pub(crate) b: usize,
    /// Steps of every run of each (failures at the cap).
    pub(crate) n_a: usize,
    pub(crate) n_b: usize,
    pub(crate) test: Option<MannWhitney>,
    /// Holm-adjusted over every defined comparison of the summary.
    pub(crate) p_holm: Option<f64>,
    /// A12 of `a` over `b`: P(steps of a > steps of b) + ½ P(equal).
    pub(crate) a12: Option<A12>,
}

/// Everything a summary reports.
#[derive(Debug, Clone)]
pub(crate) struct Stats {
    pub(crate) cells: Vec<CellStats>,
    /// The comparison axis' column among the axes.
    pub(crate) comparison: Option<usize>,
    pub(crate) comparisons: Vec<Comparison>,
}

/// The seed of cell `cell`'s bootstrap: the seed a run numbered `runs` would have
/// (`run_seed(run_seed(seed, cell), runs)`), one past the cell's last run, so no run's seed.
pub(crate) fn bootstrap_seed(seed: u64, cell: usize, runs: usize) -> u64 {
    run_seed(run_seed(seed, cell), runs)
}

pub(crate) fn compute(t: &RunsTable) -> Stats {
    let cells: Vec<CellStats> = t
        .cells
        .iter()
        .enumerate()
        .map(|(cell, c)| {
            let n = c.steps.len();
            let ok: Vec<f64> = c
                .steps
                .iter()
                .zip(&c.success)
                .filter(|(_, &s)| s)
                .map(|(&x, _)| x)
                .collect();
            let seed = bootstrap_seed(t.seed, cell, t.meta.runs);
            let success = wilson_95(ok.len() as u64, n as u64)
                .ok()
                .map(|w| (ok.len() as f64 / n as f64, w));
            CellStats {
                cell,
                values: c.values.clone(),
                n,
                successes: ok.len(),
                success,
                steps: describe(&ok).ok(),
                steps_ci: bootstrap_mean_ci(&ok, seed).ok(),
                bootstrap_seed: seed,
                all_steps: describe(&c.steps).ok(),
            }
        })
        .collect();
    let comparison = t
        .meta
        .comparison
        .as_ref()
        .and_then(|k| t.axes.iter().position(|a| a == k));
    let mut comparisons = Vec::new();
    if let Some(k) = comparison {
        // Groups: the cells' values without the comparison axis, in order of the first cell.
        let mut groups: Vec<(Vec<&str>, Vec<usize>)> = Vec::new();
        for (cell, c) in t.cells.iter().enumerate() {
            let Some(values) = &c.values else { continue };
            let key: Vec<&str> = values
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != k)
                .map(|(_, v)| v.as_str())
                .collect();
            match groups.iter_mut().find(|(g, _)| *g == key) {
                Some((_, members)) => members.push(cell),
                None => groups.push((key, vec![cell])),
            }
        }
        for (group, (_, members)) in groups.iter().enumerate() {
            for (i, &a) in members.iter().enumerate() {
                for &b in &members[i + 1..] {
                    let (x, y) = (&t.cells[a].steps, &t.cells[b].steps);
                    comparisons.push(Comparison {
                        group,
                        a,
                        b,
                        n_a: x.len(),
                        n_b: y.len(),
                        test: mann_whitney_u(x, y).ok(),
                        p_holm: None,
                        a12: a12(x, y).ok(),
                    });
                }
            }
        }
        let defined: Vec<f64> = comparisons
            .iter()
            .filter_map(|c| c.test.map(|t| t.p_value))
            .collect();
        if let Ok(adjusted) = holm(&defined) {
            let mut adjusted = adjusted.into_iter();
            for c in comparisons.iter_mut().filter(|c| c.test.is_some()) {
                c.p_holm = adjusted.next();
            }
        }
    }
    Stats {
        cells,
        comparison,
        comparisons,
    }
}
