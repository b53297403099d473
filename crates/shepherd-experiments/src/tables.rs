//! The paper's tables: which scenarios they run, and their rendering (text in the paper's
//! layout with the paper's values beside ours, Markdown, JSON, and every run as CSV).

use crate::compare::{compare_rows, comparisons_markdown, RowComparison};
use crate::paper::{self, PaperCell};
use crate::runner::{run_all, RunError, RunSet};
use crate::stats::StepStats;
use serde::Serialize;
use shepherd_flock::SuccessCriterion;
use shepherd_planning::Stage1Pace;
use shepherd_scenario::builtin::{self, PaperModel};
use shepherd_scenario::{PolicyKind, Scenario, ScenarioError};
use std::fmt::Write as _;

/// Why an experiment failed.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// A scenario did not load.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A run could not be started.
    #[error(transparent)]
    Run(#[from] RunError),
    /// A file could not be written.
    #[error(transparent)]
    Output(#[from] crate::output::OutputError),
    /// The UNSWDST1 policy could not be built (its settings or bounds; the cause is the
    /// source).
    #[error("cannot build the UNSWDST1 policy")]
    Policy(#[source] shepherd_planning::PolicyError),
    /// The initial state was rejected (the cause is the source).
    #[error("invalid initial state")]
    Setup(#[source] shepherd_flock::SetupError),
    /// A planner call failed (the cause is the source).
    #[error("planning failed")]
    Plan(#[source] shepherd_planning::PlanError),
    /// `plan` found no plan for the stage (why, and the fix).
    #[error("planning failed: {0}")]
    NoPlan(&'static str),
    /// An animation could not be encoded (the cause is the source).
    #[error("cannot encode the animation")]
    Animation(#[source] gif::EncodingError),
}

/// One cell group of a table: one policy on one row, ours beside the paper's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableCell {
    /// The policy.
    pub policy: PolicyKind,
    /// The scenario the cell ran (its name).
    pub scenario: String,
    /// Our statistics.
    pub ours: StepStats,
    /// The paper's best / mean / std.
    pub paper: Option<PaperCell>,
    /// The paper's success rate (Table 1 reports 100 %; Table 2 reports none).
    pub paper_success: Option<f64>,
    /// Every run.
    #[serde(skip)]
    pub runs: RunSet,
}

/// One row of a table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableRow {
    /// The row's labels, one per label column (e.g. `["6 (small)", "20"]`).
    pub labels: Vec<String>,
    /// Number of sheep.
    pub n: usize,
    /// One cell per policy, in the table's column order.
    pub cells: Vec<TableCell>,
}

/// A reproduced table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReproTable {
    /// `table1` or `table2`.
    pub id: String,
    /// Caption.
    pub title: String,
    /// Headers of the label columns.
    pub label_headers: Vec<String>,
    /// The compared policies, in column order.
    pub policies: Vec<PolicyKind>,
    /// The rows.
    pub rows: Vec<TableRow>,
    /// Decisions that matter for reading the table (criterion, cap, spawn, ...).
    pub notes: Vec<String>,
    /// Each row's comparison of the two policies (Mann–Whitney U, Holm, A12); empty for a
    /// table of one policy.
    pub comparisons: Vec<RowComparison>,
    /// Wall-clock seconds spent running its runs. Not serialised: timings go to the set's
    /// manifest, so two identical reproductions write identical result files.
    #[serde(skip)]
    pub elapsed_s: f64,
}

/// A table before it is run: its scenarios, one per (row, policy).
#[derive(Debug, Clone)]
pub struct TablePlan {
    table: ReproTable,
    rows: Vec<RowPlan>,
}

#[derive(Debug, Clone)]
struct RowPlan {
    labels: Vec<String>,
    scenarios: Vec<Scenario>,
    paper: Vec<Option<PaperCell>>,
    paper_success: Option<f64>,
}

impl TablePlan {
    /// Every scenario, row by row, policy by policy.
    pub fn scenarios(&self) -> Vec<Scenario> {
        self.rows
            .iter()
            .flat_map(|r| r.scenarios.iter().cloned())
            .collect()
    }

    /// Total number of runs.
    pub fn total_runs(&self) -> usize {
        self.rows
            .iter()
            .flat_map(|r| &r.scenarios)
            .map(|s| s.runs)
            .sum()
    }

    /// The table's id (`table1`, `table2`).
    pub fn id(&self) -> &str {
        &self.table.id
    }

    /// Fills the table with `sets`, one per scenario in [`TablePlan::scenarios`] order.
    pub fn assemble(self, sets: Vec<RunSet>, elapsed_s: f64) -> ReproTable {
        let mut table = self.table;
        let mut sets = sets.into_iter();
        for row in self.rows {
            let mut cells = Vec::new();
            let mut n = 0;
            for (sc, paper) in row.scenarios.iter().zip(row.paper) {
                let Some(runs) = sets.next() else { break };
                n = sc.flock.n;
                cells.push(TableCell {
                    policy: sc.policy,
                    scenario: sc.name.clone(),
                    ours: runs.stats,
                    paper,
                    paper_success: row.paper_success,
                    runs,
                });
            }
            table.rows.push(TableRow {
                labels: row.labels,
                n,
                cells,
            });
        }
        table.comparisons = compare_rows(&table.rows);
        table.elapsed_s = elapsed_s;
        table
    }
}

fn criterion_text(s: &Scenario) -> String {
    match s.goal.criterion {
        SuccessCriterion::AllSheep => format!("every sheep within {} of the goal", s.goal.radius),
        SuccessCriterion::Gcm => format!("the flock's GCM within {} of the goal", s.goal.radius),
    }
}

fn dog_text(s: &Scenario) -> String {
    match s.dog_offset_from_flock {
        None => format!("dog starts at ({}, {})", s.dog_start.x, s.dog_start.y),
        Some(o) => format!(
            "dog starts ({}, {}) beyond the flock's largest x and y (the authors' rule)",
            o.x, o.y
        ),
    }
}

fn field_text(s: &Scenario) -> &'static str {
    match s.field.kind {
        shepherd_scenario::FieldKind::Open => "open, nominal",
        shepherd_scenario::FieldKind::Paddock => "bounded (a paddock)",
    }
}

fn model_note(model: PaperModel) -> String {
    match model {
        PaperModel::Strombom => "Model: Strömbom's published parameters (`shepherd_flock::ModelParams::strombom()`).".into(),
        PaperModel::Authors => "Model: the paper's authors' MATLAB model (`shepherd_flock::ModelParams::authors()`; configs/authors/).".into(),
    }
}

fn cap_text(s: &Scenario) -> String {
    match s.goal.max_steps {
        Some(m) => format!("{m} steps"),
        None => "630 + 20 N steps (shepherd_flock::default_step_cap)".into(),
    }
}

/// Table 1: Strömbom vs UNSWDST, obstacle-free, N = 10, 50, 100, with `runs` runs per cell
/// (default: the file's, the paper's 10), under `model` (`configs/table1.toml` or
/// `configs/authors/table1.toml`); the ids of the authors' tables start with `authors-`.
///
/// # Errors
/// The embedded scenario does not load.
pub fn table1_plan(model: PaperModel, runs: Option<usize>) -> Result<TablePlan, ExperimentError> {
    let base = builtin::table1_for(model)?;
    let prefix = model.id_prefix();
    let runs = runs.unwrap_or(base.runs);
    let policies = [PolicyKind::Unswdst, PolicyKind::Strombom];
    let rows = paper::TABLE1
        .iter()
        .map(|&(n, unswdst, strombom)| RowPlan {
            labels: vec![n.to_string()],
            scenarios: policies
                .iter()
                .map(|&p| {
                    let mut s = base.with_n(n).with_policy(p).with_runs(runs);
                    s.name = format!("{prefix}table1-n{n}-{}", p.as_str());
                    s
                })
                .collect(),
            paper: vec![Some(unswdst), Some(strombom)],
            paper_success: Some(1.0),
        })
        .collect();
    let notes = vec![
        model_note(model),
        format!("Success: {}.", criterion_text(&base)),
        format!("Step cap: {}.", cap_text(&base)),
        format!(
            "Field: {} {}×{}; goal ({}, {}); flock spawned uniformly in [{}, {}]×[{}, {}]; {} (configs/{}table1.toml says why).",
            field_text(&base),
            base.field.max.x - base.field.min.x,
            base.field.max.y - base.field.min.y,
            base.goal.center.x,
            base.goal.center.y,
            base.flock.spawn_min.x,
            base.flock.spawn_max.x,
            base.flock.spawn_min.y,
            base.flock.spawn_max.y,
            dog_text(&base),
            model.dir()
        ),
        format!(
            "{runs} runs per cell; base seed {}, run i uses SplitMix64(seed, i); best/mean/std over successful runs (std: sample, n − 1).",
            base.seed
        ),
    ];
    Ok(TablePlan {
        table: ReproTable {
            id: format!("{prefix}table1"),
            title: format!(
                "Table 1{}: Strömbom et al. vs UNSWDST in an obstacle-free environment",
                model.title_suffix()
            ),
            label_headers: vec!["No. of sheep".into()],
            policies: policies.to_vec(),
            rows: Vec::new(),
            notes,
            comparisons: Vec::new(),
            elapsed_s: 0.0,
        },
        rows,
    })
}

/// Table 2 (the three obstacle layouts, N = 20, the three policies) under `model`, with the
/// UNSWDST1 settings of its config files (for the authors' model: the one-sample-per-step
/// stage-1 pace; see `configs/authors/`), with `runs` runs per cell (default: the files', the
/// paper's 20).
///
/// # Errors
/// An embedded scenario does not load.
pub fn table2_plan(model: PaperModel, runs: Option<usize>) -> Result<TablePlan, ExperimentError> {
    table2_variant(model, runs, false)
}

/// Table 2's UNSWDST1 column under `model` again with the other stage-1 pace than its config
/// files': for Strömbom's parameters its dog stepping onto one of the stage-1 path's samples
/// per simulation step (`[planner] stage1_pace = "one_sample_per_step"`, the literal reading of
/// the paper's "the shepherd traverses the way-points generated"; see shepherd-planning's
/// README; not the paper's table: printed beside it because the paper's best UNSWDST1 step
/// counts match this reading); for the authors' model the dog walking its stage-1 path at its
/// speed (`stage1_pace = "dog_step"`, id `authors-table2-dog-step`).
///
/// # Errors
/// As [`table2_plan`].
pub fn table2_other_pace_plan(
    model: PaperModel,
    runs: Option<usize>,
) -> Result<TablePlan, ExperimentError> {
    table2_variant(model, runs, true)
}

/// `variant`: UNSWDST1 alone, with the stage-1 pace flipped from the config files'.
fn table2_variant(
    model: PaperModel,
    runs: Option<usize>,
    variant: bool,
) -> Result<TablePlan, ExperimentError> {
    let prefix = model.id_prefix();
    let mut variant_pace = None;
    let policies: &[PolicyKind] = if variant {
        &[PolicyKind::Unswdst1]
    } else {
        &[PolicyKind::Unswdst, PolicyKind::Unswdst1]
    };
    let mut rows = Vec::new();
    let mut first: Option<Scenario> = None;
    for &(layout, n, unswdst, unswdst1) in &paper::TABLE2 {
        let base = builtin::table2_for(model, layout)?;
        let runs = runs.unwrap_or(base.runs);
        let (count, size) = layout.split_once(' ').unwrap_or((layout, ""));
        rows.push(RowPlan {
            labels: vec![format!("{count} ({size})"), n.to_string()],
            scenarios: policies
                .iter()
                .map(|&p| {
                    let mut s = base.with_n(n).with_policy(p).with_runs(runs);
                    s.name = format!("{}-n{n}-{}", base.name, p.as_str());
                    if variant {
                        let pace = match s.planner.stage1_pace {
                            Stage1Pace::DogStep => Stage1Pace::OneSamplePerStep,
                            Stage1Pace::OneSamplePerStep => Stage1Pace::DogStep,
                        };
                        s.planner.stage1_pace = pace;
                        variant_pace = Some(pace);
                        s.name.push_str(pace_suffix(pace));
                    }
                    s
                })
                .collect(),
            paper: if variant {
                vec![Some(unswdst1)]
            } else {
                vec![Some(unswdst), Some(unswdst1)]
            },
            paper_success: None,
        });
        first.get_or_insert(base);
    }
    let Some(base) = first else {
        unreachable!("paper::TABLE2 has rows")
    };
    let runs = runs.unwrap_or(base.runs);
    let mut notes = vec![
        model_note(model),
        format!("Success: {}.", criterion_text(&base)),
        format!("Step cap: {}.", cap_text(&base)),
        format!("Field: {} 200×200 (the planner's search box); goal (0, 0); dog starts at (0, 0); flock spawned uniformly in [60, 100]²; obstacle layouts generated once and committed (configs/{}table2-*.toml).", field_text(&base), model.dir()),
        "The paper reports no success rate for Table 2 (–); N = 60 in the last block is as printed (the text says 80).".into(),
        format!(
            "{runs} runs per cell; run i uses SplitMix64(seed, i) with each layout file's seed; best/mean/std over successful runs (std: sample, n − 1)."
        ),
        unswdst1_note(&base, model),
    ];
    match variant_pace {
        Some(Stage1Pace::OneSamplePerStep) => notes.push("Variant, not the paper's table: in stage 1 the dog steps onto the next of the path's 100 samples each step (stage1_pace = \"one_sample_per_step\"), so stage 1 takes ≈ 99 steps whatever the path's length and the dog may run faster than δ_s; same runs (seeds) as Table 2.".into()),
        Some(Stage1Pace::DogStep) => notes.push("Variant, not the paper's table: in stage 1 the dog walks its path at its own speed (stage1_pace = \"dog_step\"); same runs (seeds) as Table 2.".into()),
        None => {}
    }
    Ok(TablePlan {
        table: ReproTable {
            id: format!("{prefix}table2{}", variant_pace.map_or("", pace_suffix)),
            title: {
                let under = model.title_suffix();
                match variant_pace {
                    Some(Stage1Pace::OneSamplePerStep) => format!("Table 2{under}, variant: UNSWDST1 with the dog stepping one path sample per step in stage 1"),
                    Some(Stage1Pace::DogStep) => format!("Table 2{under}, variant: UNSWDST1 with the dog walking its stage-1 path at its speed"),
                    None => format!("Table 2{under}: UNSWDST vs UNSWDST1 (two-stage DE path planning) among obstacles"),
                }
            },
            label_headers: vec!["No. of obstacles".into(), "No. of sheep".into()],
            policies: policies.to_vec(),
            rows: Vec::new(),
            notes,
            comparisons: Vec::new(),
            elapsed_s: 0.0,
        },
        rows,
    })
}

/// The UNSWDST1 settings a Table 2 file runs with (its `[planner]` section resolved against its
/// model), so the note says what ran.
fn unswdst1_note(s: &Scenario, model: PaperModel) -> String {
    let p = &s.planner;
    let pace = match p.stage1_pace {
        Stage1Pace::DogStep => "dog_step",
        Stage1Pace::OneSamplePerStep => "one_sample_per_step",
    };
    format!(
        "UNSWDST1: shepherd-planning's Unswdst1Policy (DE population {}, {} generations, D = {}, P = {}; stage-1 safety radius {}, dog speed {}; stage1_pace = \"{pace}\", stage2_collect_factor = {}; configs/{}table2-*.toml).",
        p.population,
        p.generations,
        p.waypoints,
        p.samples,
        p.resolved(&s.model).safety_radius,
        s.model.dog_step,
        p.stage2_collect_factor,
        model.dir(),
    )
}

/// The suffix of a pace variant's ids and scenario names.
fn pace_suffix(pace: Stage1Pace) -> &'static str {
    match pace {
        Stage1Pace::OneSamplePerStep => "-paced",
        Stage1Pace::DogStep => "-dog-step",
    }
}

/// Runs the plans' scenarios together (one parallel batch, so the cores stay busy across
/// tables) and assembles the tables. `progress` is called once per finished run.
///
/// # Errors
/// A run could not be started.
pub fn run_tables(
    plans: Vec<TablePlan>,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<ReproTable>, ExperimentError> {
    let start = std::time::Instant::now();
    let scenarios: Vec<Scenario> = plans.iter().flat_map(|p| p.scenarios()).collect();
    let mut sets = run_all(&scenarios, progress)?.into_iter();
    let elapsed = start.elapsed().as_secs_f64();
    Ok(plans
        .into_iter()
        .map(|p| {
            let k = p.rows.iter().map(|r| r.scenarios.len()).sum();
            let mine: Vec<RunSet> = sets.by_ref().take(k).collect();
            p.assemble(mine, elapsed)
        })
        .collect())
}

/// The width in characters of each column of `lines` (which may be of different lengths).
pub(crate) fn column_widths<S: AsRef<str>>(lines: &[Vec<S>]) -> Vec<usize> {
    let cols = lines.iter().map(Vec::len).max().unwrap_or(0);
    (0..cols)
        .map(|c| {
            lines
                .iter()
                .filter_map(|l| l.get(c))
                .map(|s| s.as_ref().chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect()
}

/// One line of a plain-text table: `cells` padded to `widths`, two spaces apart, with no
/// trailing blanks.
pub(crate) fn aligned<S: AsRef<str>>(cells: &[S], widths: &[usize]) -> String {
    let padded: Vec<String> = cells
        .iter()
        .zip(widths)
        .map(|(s, &w)| {
            let s = s.as_ref();
            format!("{s}{}", " ".repeat(w.saturating_sub(s.chars().count())))
        })
        .collect();
    padded.join("  ").trim_end().to_string()
}

fn fmt_rate(r: f64) -> String {
    format!("{:.0} %", 100.0 * r)
}

fn fmt_opt(v: Option<f64>, decimals: usize) -> String {
    v.map_or_else(|| "–".into(), |v| format!("{v:.decimals$}"))
}

/// The four lines (success, best, mean, std) of one row: the row's labels on the first, the
/// metric's name, then ours and the paper's for each policy.
fn metric_lines(row: &TableRow) -> Vec<Vec<String>> {
    let values: Vec<_> = row.cells.iter().map(metric_values).collect();
    (0..4)
        .map(|m| {
            let mut line: Vec<String> = if m == 0 {
                row.labels.clone()
            } else {
                vec![String::new(); row.labels.len()]
            };
            line.push(values.first().map_or("", |v| v[m].0).to_string());
            for v in &values {
                line.push(v[m].1.clone());
                line.push(v[m].2.clone());
            }
            line
        })
        .collect()
}

/// `text` with the ratio ours ÷ paper appended (`"331 (×0.81)"`) when both exist.
fn with_ratio(text: String, ours: Option<f64>, paper: Option<f64>) -> String {
    match (ours, paper) {
        (Some(o), Some(p)) if p > 0.0 => format!("{text} (×{:.2})", o / p),
        _ => text,
    }
}

/// The metric lines of one cell: `(ours, paper)` per metric.
fn metric_values(cell: &TableCell) -> [(&'static str, String, String); 4] {
    let o = &cell.ours;
    let p = cell.paper;
    [
        (
            "success",
            format!(
                "{} ({}/{})",
                fmt_rate(o.success_rate()),
                o.successes,
                o.runs
            ),
            cell.paper_success.map_or_else(|| "–".into(), fmt_rate),
        ),
        (
            "best",
            with_ratio(
                o.best.map_or_else(|| "–".into(), |b| b.to_string()),
                o.best.map(|b| b as f64),
                p.map(|c| c.best),
            ),
            fmt_opt(p.map(|c| c.best), 0),
        ),
        (
            "mean",
            with_ratio(fmt_opt(o.mean, 2), o.mean, p.map(|c| c.mean)),
            fmt_opt(p.map(|c| c.mean), 2),
        ),
        ("std", fmt_opt(o.std, 2), fmt_opt(p.map(|c| c.std), 2)),
    ]
}

impl ReproTable {
    /// The table as plain text in the paper's layout (label columns, metric, then per policy
    /// "ours" beside "paper"), with the notes below.
    pub fn to_text(&self) -> String {
        let mut header1: Vec<String> = self.label_headers.clone();
        header1.push("Metric".into());
        let mut header2: Vec<String> = vec![String::new(); self.label_headers.len() + 1];
        for p in &self.policies {
            header1.push(format!("{} model", p.display_name()));
            header1.push(String::new());
            header2.push("ours".into());
            header2.push("paper".into());
        }
        let mut lines: Vec<Vec<String>> = vec![header1, header2];
        let mut separators = vec![2];
        for row in &self.rows {
            lines.extend(metric_lines(row));
            separators.push(lines.len());
        }
        let widths = column_widths(&lines);
        let total: usize = widths.iter().sum::<usize>() + 2 * widths.len().saturating_sub(1);
        let mut out = String::new();
        let _ = writeln!(out, "{}", self.title);
        let _ = writeln!(out, "{}", "=".repeat(total));
        for (i, line) in lines.iter().enumerate() {
            if separators.contains(&i) {
                let _ = writeln!(out, "{}", "-".repeat(total));
            }
            let _ = writeln!(out, "{}", aligned(line, &widths));
        }
        let _ = writeln!(out, "{}", "=".repeat(total));
        for n in &self.notes {
            let _ = writeln!(out, "{n}");
        }
        out
    }

    /// The table as Markdown (one row per metric, ours beside the paper's), with the notes.
    pub fn to_markdown(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "### {}\n", self.title);
        let mut head = self.label_headers.clone();
        head.push("Metric".into());
        for p in &self.policies {
            head.push(format!("{} (ours)", p.display_name()));
            head.push(format!("{} (paper)", p.display_name()));
        }
        let _ = writeln!(out, "| {} |", head.join(" | "));
        let _ = writeln!(out, "|{}", "---|".repeat(head.len()));
        for row in &self.rows {
            for line in metric_lines(row) {
                let _ = writeln!(out, "| {} |", line.join(" | "));
            }
        }
        out.push('\n');
        for n in &self.notes {
            let _ = writeln!(out, "- {n}");
        }
        out.push_str(&comparisons_markdown(
            &self.label_headers,
            &self.comparisons,
        ));
        out
    }

    /// The table as pretty JSON (statistics, the paper's values and the notes; no per-run data).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// Every run of the table as CSV, one line per run.
    pub fn runs_csv(&self) -> String {
        let mut out = String::from(
            "table,row,scenario,policy,n,run,seed,success,steps,final_spread,final_gcm_to_goal,sheep_in_goal,collecting,driving,following_path,driving_path,stopped\n",
        );
        for row in &self.rows {
            let label = row.labels.join(" / ");
            for cell in &row.cells {
                for r in &cell.runs.results {
                    let o = &r.outcome;
                    let _ = writeln!(
                        out,
                        "{},\"{}\",{},{},{},{},{},{},{},{:.6},{:.6},{},{},{},{},{},{}",
                        self.id,
                        label,
                        cell.runs.scenario,
                        cell.policy,
                        r.n,
                        r.index,
                        r.seed,
                        o.success,
                        o.steps,
                        o.final_spread,
                        o.final_gcm_to_goal,
                        o.sheep_in_goal,
                        o.modes.collecting,
                        o.modes.driving,
                        o.modes.following_path,
                        o.modes.driving_path,
                        o.modes.stopped
                    );
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small_table1() -> ReproTable {
        let plan = table1_plan(PaperModel::Strombom, Some(2)).unwrap();
        assert_eq!(plan.total_runs(), 3 * 2 * 2);
        run_tables(vec![plan], &|| {}).unwrap().remove(0)
    }

    #[test]
    fn table1_has_the_papers_rows_and_renders() {
        let t = small_table1();
        assert_eq!(t.rows.len(), 3);
        assert_eq!(t.rows[0].labels, vec!["10".to_string()]);
        assert_eq!(
            t.rows.iter().map(|r| r.n).collect::<Vec<_>>(),
            vec![10, 50, 100]
        );
        for row in &t.rows {
            assert_eq!(row.cells.len(), 2);
            assert_eq!(row.cells[0].policy, PolicyKind::Unswdst);
            assert_eq!(row.cells[1].policy, PolicyKind::Strombom);
            assert_eq!(row.cells[0].runs.results.len(), 2);
            assert_eq!(row.cells[0].runs.n, row.n);
        }
        let text = t.to_text();
        assert!(
            text.contains("UNSWDST model") && text.contains("Strömbom model"),
            "{text}"
        );
        // The paper's N = 10 values appear beside ours.
        assert!(text.contains("410.40") && text.contains("732.50"), "{text}");
        assert!(text.contains("Success: every sheep within 15"), "{text}");
        let md = t.to_markdown();
        assert_eq!(md.lines().filter(|l| l.contains("| best |")).count(), 3);
        let json: serde_json::Value = serde_json::from_str(&t.to_json()).unwrap();
        assert_eq!(json["rows"].as_array().unwrap().len(), 3);
        assert!(
            (json["rows"][0]["cells"][0]["paper"]["mean"]
                .as_f64()
                .unwrap()
                - 410.4)
                .abs()
                < 1e-9
        );
        let csv = t.runs_csv();
        assert_eq!(csv.lines().count(), 1 + 12);
        assert!(csv
            .lines()
            .nth(1)
            .unwrap()
            .starts_with("table1,\"10\",table1-n10-unswdst,unswdst,10,0,"));
    }

    #[test]
    fn table2_plan_has_the_papers_nine_rows_and_both_policies() {
        let plan = table2_plan(PaperModel::Strombom, None).unwrap();
        assert_eq!(plan.id(), "table2");
        let scenarios = plan.scenarios();
        assert_eq!(scenarios.len(), 9 * 2);
        assert_eq!(plan.total_runs(), 9 * 2 * 20);
        let ns: Vec<usize> = scenarios.iter().step_by(2).map(|s| s.flock.n).collect();
        assert_eq!(ns, vec![20, 40, 80, 20, 40, 80, 20, 40, 60]);
        for pair in scenarios.chunks(2) {
            assert_eq!(pair[0].policy, PolicyKind::Unswdst);
            assert_eq!(pair[1].policy, PolicyKind::Unswdst1);
            assert_eq!(pair[0].obstacles, pair[1].obstacles);
        }
        assert_eq!(scenarios[0].obstacles.len(), 6);
        assert_eq!(scenarios[17].obstacles.len(), 13);
        assert!(scenarios[17]
            .obstacles
            .iter()
            .all(|o| (o.radius - 10.0).abs() < 1e-12));
        assert_eq!(
            table2_plan(PaperModel::Strombom, Some(3))
                .unwrap()
                .total_runs(),
            9 * 2 * 3
        );
    }

    #[test]
    fn paced_variant_runs_unswdst1_alone_with_the_pace_on_the_same_seeds() {
        let plain = table2_plan(PaperModel::Strombom, None).unwrap();
        let paced = table2_other_pace_plan(PaperModel::Strombom, None).unwrap();
        assert_eq!(paced.table.id, "table2-paced");
        assert_eq!(paced.table.policies, vec![PolicyKind::Unswdst1]);
        assert_eq!(paced.rows.len(), 9);
        for (p, q) in paced.rows.iter().zip(&plain.rows) {
            assert_eq!(p.labels, q.labels);
            assert_eq!(p.scenarios.len(), 1);
            let s = &p.scenarios[0];
            assert_eq!(s.planner.stage1_pace, Stage1Pace::OneSamplePerStep);
            // Same flock, same seeds as the plain table's UNSWDST1 column.
            assert_eq!(s.seed, q.scenarios[1].seed);
            assert_eq!(s.flock.n, q.scenarios[1].flock.n);
            assert_eq!(q.scenarios[1].planner.stage1_pace, Stage1Pace::DogStep);
        }
    }
}
