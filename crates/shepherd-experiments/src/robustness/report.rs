//! The suite's report: every run, one row per (layout, N, entry), totals per (entry, N), and
//! the acceptance checks. Serialisable (JSON); [`suite_markdown`](super::suite_markdown)
//! renders it.

use super::layouts::{LayoutClass, RandomLayout};
use super::stall::StallReport;
use super::suite::{SuiteSpec, STALL_LIMIT};
use crate::{PolicyKind, RunResult};
use serde::{Deserialize, Serialize};
use shepherd_flock::{ModelKind, Vec2};

/// The entry the acceptance checks are about.
pub(crate) const ACCEPTANCE_ENTRY: &str = "unswdst1";
/// The entry it must do at least as well as on every layout.
pub(crate) const ACCEPTANCE_BASELINE: &str = "unswdst";
/// Its required overall success rate, in %.
pub(crate) const ACCEPTANCE_SUCCESS_PCT: f64 = 99.0;

/// One run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// The layout's index.
    pub layout: usize,
    /// Number of sheep.
    pub n: usize,
    /// The entry's label.
    pub entry: String,
    /// Index of the seed (0..seeds).
    pub seed_index: usize,
    /// The run's seed ([`suite_run_seed`](super::suite_run_seed)).
    pub seed: u64,
    /// Whether every sheep reached the goal within the step cap.
    pub success: bool,
    /// Steps taken.
    pub steps: u64,
    /// Sheep within the goal at the end.
    pub sheep_in_goal: usize,
    /// The dog's longest stall, in steps ([`super::StallMeter`]).
    pub longest_stall: u64,
    /// The step at which it began.
    pub stall_start: u64,
    /// Where the dog was when it began.
    pub stall_at: Vec2,
    /// The longest run of frames in which the stop rule held the dog.
    pub longest_stop_hold: u64,
}

impl RunRecord {
    /// The record of `result` with its stall `report`.
    pub fn new(
        layout: usize,
        n: usize,
        entry: &str,
        seed_index: usize,
        result: &RunResult,
        report: StallReport,
    ) -> Self {
        Self {
            layout,
            n,
            entry: entry.into(),
            seed_index,
            seed: result.seed,
            success: result.outcome.success,
            steps: result.outcome.steps,
            sheep_in_goal: result.outcome.sheep_in_goal,
            longest_stall: report.longest_stall,
            stall_start: report.stall_start,
            stall_at: report.stall_at,
            longest_stop_hold: report.longest_stop_hold,
        }
    }

    /// Whether the run stalled longer than [`STALL_LIMIT`].
    pub fn stalled(&self) -> bool {
        self.longest_stall > STALL_LIMIT
    }
}

/// Aggregates of some runs.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Aggregate {
    /// Number of runs.
    pub runs: usize,
    /// Successful runs.
    pub successes: usize,
    /// Mean steps of the successful runs.
    pub mean_steps: Option<f64>,
    /// Most steps of any run (a failed run counts the steps it took, the step cap).
    pub max_steps: u64,
    /// The longest stall of any run.
    pub longest_stall: u64,
    /// Runs whose longest stall is longer than [`STALL_LIMIT`].
    pub stalled_runs: usize,
    /// The longest stop-rule hold of any run.
    pub longest_stop_hold: u64,
}

impl Aggregate {
    /// The aggregate of `runs`.
    pub fn of<'a>(runs: impl IntoIterator<Item = &'a RunRecord>) -> Self {
        let mut a = Self::default();
        let mut sum = 0u64;
        for r in runs {
            a.runs += 1;
            if r.success {
                a.successes += 1;
                sum += r.steps;
            }
            a.max_steps = a.max_steps.max(r.steps);
            a.longest_stall = a.longest_stall.max(r.longest_stall);
            a.stalled_runs += usize::from(r.stalled());
            a.longest_stop_hold = a.longest_stop_hold.max(r.longest_stop_hold);
        }
        a.mean_steps = (a.successes > 0).then(|| sum as f64 / a.successes as f64);
        a
    }

    /// Success rate in % (0 with no runs).
    pub fn success_pct(&self) -> f64 {
        if self.runs == 0 {
            0.0
        } else {
            100.0 * self.successes as f64 / self.runs as f64
        }
    }
}

/// The runs of one entry with one `N` on one layout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LayoutRow {
    /// The layout's index.
    pub layout: usize,
    /// Its name.
    pub name: String,
    /// Its class.
    pub class: LayoutClass,
    /// Its number of obstacles.
    pub obstacles: usize,
    /// Number of sheep.
    pub n: usize,
    /// The entry's label.
    pub entry: String,
    /// The runs' aggregate.
    #[serde(flatten)]
    pub stats: Aggregate,
}

/// Every run of one entry with one `N`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Total {
    /// The entry's label.
    pub entry: String,
    /// Number of sheep.
    pub n: usize,
    /// Success rate in %.
    pub success_pct: f64,
    /// The runs' aggregate.
    #[serde(flatten)]
    pub stats: Aggregate,
}

/// A (layout, N) where the acceptance entry succeeded less often than its baseline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Shortfall {
    /// The layout's name.
    pub layout: String,
    /// Number of sheep.
    pub n: usize,
    /// The acceptance entry's successes.
    pub successes: usize,
    /// The baseline's successes.
    pub baseline_successes: usize,
}

/// The acceptance checks on the entry labelled `ACCEPTANCE_ENTRY`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Acceptance {
    /// The entry's label.
    pub entry: String,
    /// Its success rate over every run, in %.
    pub success_pct: f64,
    /// Whether it is at least `ACCEPTANCE_SUCCESS_PCT`.
    pub success_ok: bool,
    /// The baseline's label, if the suite ran it.
    pub baseline: Option<String>,
    /// Every (layout, N) where it succeeded less often than the baseline.
    pub below_baseline: Vec<Shortfall>,
    /// Its runs with a stall longer than [`STALL_LIMIT`].
    pub stalled_runs: usize,
    /// Its longest stall.
    pub longest_stall: u64,
    /// All three hold (the second vacuously without a baseline).
    pub passed: bool,
}

/// One entry as the report names it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EntryInfo {
    /// Its label.
    pub label: String,
    /// Its policy.
    pub policy: PolicyKind,
    /// Whether its scenario was patched.
    pub patched: bool,
}

/// What was run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpecInfo {
    /// Number of layouts.
    pub layouts: usize,
    /// Seeds per (layout, N, entry).
    pub seeds: usize,
    /// Flock sizes.
    pub ns: Vec<usize>,
    /// The entries, in column order.
    pub entries: Vec<EntryInfo>,
    /// The herding model.
    pub model: ModelKind,
    /// The base seed.
    pub base_seed: u64,
    /// Stalls longer than this count as stalled runs.
    pub stall_limit: u64,
}

/// The whole suite's results. Holds no timings: two runs of the same spec give equal reports.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuiteReport {
    /// What was run.
    pub spec: SpecInfo,
    /// The layouts, by index.
    pub layouts: Vec<RandomLayout>,
    /// One row per (layout, N, entry), in that order.
    pub rows: Vec<LayoutRow>,
    /// One per (entry, N), entry-major.
    pub totals: Vec<Total>,
    /// The acceptance checks, if the suite has an entry labelled `ACCEPTANCE_ENTRY`.
    pub acceptance: Option<Acceptance>,
    /// Every run, in (layout, N, entry, seed) order.
    pub runs: Vec<RunRecord>,
}

impl SuiteReport {
    /// The report of `runs` (in (layout, N, entry, seed) order) of `spec` on `layouts`.
    pub fn new(spec: &SuiteSpec, layouts: Vec<RandomLayout>, runs: Vec<RunRecord>) -> Self {
        let mut rows = Vec::new();
        let mut chunks = runs.chunks(spec.seeds.max(1));
        for l in &layouts {
            for &n in &spec.ns {
                for e in &spec.entries {
                    let chunk = chunks.next().unwrap_or(&[]);
                    debug_assert!(chunk
                        .iter()
                        .all(|r| r.layout == l.index && r.n == n && r.entry == e.label));
                    rows.push(LayoutRow {
                        layout: l.index,
                        name: l.name.clone(),
                        class: l.class,
                        obstacles: l.obstacles.len(),
                        n,
                        entry: e.label.clone(),
                        stats: Aggregate::of(chunk),
                    });
                }
            }
        }
        let mut totals = Vec::new();
        for e in &spec.entries {
            for &n in &spec.ns {
                let stats = Aggregate::of(runs.iter().filter(|r| r.n == n && r.entry == e.label));
                totals.push(Total {
                    entry: e.label.clone(),
                    n,
                    success_pct: stats.success_pct(),
                    stats,
                });
            }
        }
        let acceptance = acceptance(spec, &rows, &runs);
        Self {
            spec: SpecInfo {
                layouts: spec.layouts,
                seeds: spec.seeds,
                ns: spec.ns.clone(),
                entries: spec
                    .entries
                    .iter()
                    .map(|e| EntryInfo {
                        label: e.label.clone(),
                        policy: e.policy,
                        patched: e.patch.is_some(),
                    })
                    .collect(),
                model: spec.model,
                base_seed: spec.base_seed,
                stall_limit: STALL_LIMIT,
            },
            layouts,
            rows,
            totals,
            acceptance,
            runs,
        }
    }

    /// The report as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The row of (`layout`, `n`, `entry`), if the suite has it.
    pub fn row(&self, layout: usize, n: usize, entry: &str) -> Option<&LayoutRow> {
        self.rows
            .iter()
            .find(|r| r.layout == layout && r.n == n && r.entry == entry)
    }
}

fn acceptance(spec: &SuiteSpec, rows: &[LayoutRow], runs: &[RunRecord]) -> Option<Acceptance> {
    let entry = spec.entries.iter().find(|e| e.label == ACCEPTANCE_ENTRY)?;
    let ours = Aggregate::of(runs.iter().filter(|r| r.entry == entry.label));
    let baseline = spec
        .entries
        .iter()
        .find(|e| e.label == ACCEPTANCE_BASELINE)
        .map(|e| e.label.clone());
    let mut below = Vec::new();
    if let Some(b) = &baseline {
        for r in rows.iter().filter(|r| r.entry == entry.label) {
            let base = rows
                .iter()
                .find(|o| o.layout == r.layout && o.n == r.n && &o.entry == b);
            if let Some(base) = base.filter(|o| o.stats.successes > r.stats.successes) {
                below.push(Shortfall {
                    layout: r.name.clone(),
                    n: r.n,
                    successes: r.stats.successes,
                    baseline_successes: base.stats.successes,
                });
            }
        }
    }
    let success_pct = ours.success_pct();
    let success_ok = success_pct >= ACCEPTANCE_SUCCESS_PCT;
    Some(Acceptance {
        entry: entry.label.clone(),
        success_pct,
        success_ok,
        baseline,
        passed: success_ok && below.is_empty() && ours.stalled_runs == 0,
        below_baseline: below,
        stalled_runs: ours.stalled_runs,
        longest_stall: ours.longest_stall,
    })
}
