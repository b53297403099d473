//! The summary's files: `summary.csv` (one row per cell), `comparisons.csv` (one row per
//! comparison), `summary.json` (both) and `summary.md` (both, for people). An undefined
//! statistic is an empty field in CSV, `null` in JSON and `–` in Markdown.

use super::compute::{CellStats, Comparison, Stats};
use super::read::RunsTable;
use crate::rows::record_bytes;
use serde::ser::{Serialize, SerializeMap, Serializer};
use serde::Serialize as DeriveSerialize;
use std::fmt::Write as _;

/// A float in CSV: Rust's shortest round-trip form; empty when undefined.
fn num(v: Option<f64>) -> String {
    v.map_or_else(String::new, |v| v.to_string())
}

/// The header of `summary.csv` after `cell` and the axes.
pub(crate) const CELL_COLUMNS: &[&str] = &[
    "n",
    "successes",
    "success_rate",
    "success_ci_low",
    "success_ci_high",
    "steps_n",
    "steps_mean",
    "steps_std",
    "steps_median",
    "steps_q1",
    "steps_q3",
    "steps_iqr",
    "steps_mean_ci_low",
    "steps_mean_ci_high",
    "bootstrap_seed",
    "all_steps_mean",
    "all_steps_std",
    "all_steps_median",
    "all_steps_iqr",
];

/// The header of `comparisons.csv` after `group` and the other axes.
pub(crate) const COMPARISON_COLUMNS: &[&str] = &[
    "a",
    "b",
    "cell_a",
    "cell_b",
    "n_a",
    "n_b",
    "u",
    "p",
    "method",
    "p_holm",
    "a12",
    "magnitude",
];

fn cell_fields(c: &CellStats) -> Vec<String> {
    let s = c.steps.as_ref();
    let a = c.all_steps.as_ref();
    vec![
        c.n.to_string(),
        c.successes.to_string(),
        num(c.success.map(|s| s.0)),
        num(c.success.map(|s| s.1.lower)),
        num(c.success.map(|s| s.1.upper)),
        c.successes.to_string(),
        num(s.map(|d| d.mean)),
        num(s.and_then(|d| d.std)),
        num(s.map(|d| d.median)),
        num(s.map(|d| d.q1)),
        num(s.map(|d| d.q3)),
        num(s.map(|d| d.iqr())),
        num(c.steps_ci.map(|i| i.lower)),
        num(c.steps_ci.map(|i| i.upper)),
        c.bootstrap_seed.to_string(),
        num(a.map(|d| d.mean)),
        num(a.and_then(|d| d.std)),
        num(a.map(|d| d.median)),
        num(a.map(|d| d.iqr())),
    ]
}

/// The values of every axis but the comparison's (a comparison's fixed values).
fn others(t: &RunsTable, st: &Stats, cell: usize) -> Vec<String> {
    let values = t.cells[cell].values.clone().unwrap_or_default();
    values
        .into_iter()
        .enumerate()
        .filter(|&(i, _)| Some(i) != st.comparison)
        .map(|(_, v)| v)
        .collect()
}

fn other_axes<'a>(t: &'a RunsTable, st: &Stats) -> Vec<&'a str> {
    t.axes
        .iter()
        .enumerate()
        .filter(|&(i, _)| Some(i) != st.comparison)
        .map(|(_, a)| a.as_str())
        .collect()
}

/// The comparison value of `cell`.
fn compared(t: &RunsTable, st: &Stats, cell: usize) -> String {
    let values = t.cells[cell].values.as_ref();
    st.comparison
        .and_then(|k| values.and_then(|v| v.get(k)))
        .cloned()
        .unwrap_or_default()
}

fn comparison_fields(t: &RunsTable, st: &Stats, c: &Comparison) -> Vec<String> {
    vec![
        compared(t, st, c.a),
        compared(t, st, c.b),
        c.a.to_string(),
        c.b.to_string(),
        c.n_a.to_string(),
        c.n_b.to_string(),
        num(c.test.map(|m| m.u)),
        num(c.test.map(|m| m.p_value)),
        c.test.map_or("", |m| method(&m)).to_string(),
        num(c.p_holm),
        num(c.a12.map(|a| a.value)),
        c.a12.map_or("", |a| a.magnitude.label()).to_string(),
    ]
}

fn method(m: &shepherd_stats::MannWhitney) -> &'static str {
    match m.method {
        shepherd_stats::UMethod::Exact => "exact",
        _ => "normal",
    }
}

/// `summary.csv`: `cell`, the axes, [`CELL_COLUMNS`]; a cell without a row has empty axes.
pub(crate) fn summary_csv(t: &RunsTable, st: &Stats) -> Vec<u8> {
    let mut out = record_bytes(
        ["cell"]
            .into_iter()
            .chain(t.axes.iter().map(String::as_str))
            .chain(CELL_COLUMNS.iter().copied()),
    );
    for c in &st.cells {
        let values = c
            .values
            .clone()
            .unwrap_or_else(|| vec![String::new(); t.axes.len()]);
        let fields = std::iter::once(c.cell.to_string())
            .chain(values)
            .chain(cell_fields(c));
        out.extend(record_bytes(fields));
    }
    out
}

/// `comparisons.csv`: `group`, the other axes, [`COMPARISON_COLUMNS`].
pub(crate) fn comparisons_csv(t: &RunsTable, st: &Stats) -> Vec<u8> {
    let mut out = record_bytes(
        ["group"]
            .into_iter()
            .chain(other_axes(t, st))
            .chain(COMPARISON_COLUMNS.iter().copied()),
    );
    for c in &st.comparisons {
        let fields = std::iter::once(c.group.to_string())
            .chain(others(t, st, c.a))
            .chain(comparison_fields(t, st, c));
        out.extend(record_bytes(fields));
    }
    out
}

/// A map of axis → value in the axes' order (serde_json would sort a map's keys).
struct Ordered<'a>(Vec<(&'a str, &'a str)>);

impl Serialize for Ordered<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

#[derive(DeriveSerialize)]
struct JsonSteps {
    n: usize,
    mean: f64,
    std: Option<f64>,
    median: f64,
    q1: f64,
    q3: f64,
    iqr: f64,
    min: f64,
    max: f64,
}

fn steps_json(d: Option<&shepherd_stats::Descriptives>) -> Option<JsonSteps> {
    d.map(|d| JsonSteps {
        n: d.n,
        mean: d.mean,
        std: d.std,
        median: d.median,
        q1: d.q1,
        q3: d.q3,
        iqr: d.iqr(),
        min: d.min,
        max: d.max,
    })
}

#[derive(DeriveSerialize)]
struct JsonCell<'a> {
    cell: usize,
    values: Option<Ordered<'a>>,
    n: usize,
    successes: usize,
    success_rate: Option<f64>,
    success_ci: Option<[f64; 2]>,
    steps: Option<JsonSteps>,
    steps_mean_ci: Option<[f64; 2]>,
    bootstrap_seed: u64,
    all_steps: Option<JsonSteps>,
}

#[derive(DeriveSerialize)]
struct JsonComparison<'a> {
    group: usize,
    fixed: Ordered<'a>,
    a: String,
    b: String,
    cell_a: usize,
    cell_b: usize,
    n_a: usize,
    n_b: usize,
    u: Option<f64>,
    p: Option<f64>,
    method: Option<&'static str>,
    p_holm: Option<f64>,
    a12: Option<f64>,
    magnitude: Option<&'static str>,
}

#[derive(DeriveSerialize)]
struct JsonSummary<'a> {
    format: &'static str,
    sweep: &'a str,
    seed: u64,
    cells: usize,
    runs_per_cell: usize,
    axes: &'a [String],
    comparison: Option<&'a str>,
    definitions: [(&'static str, &'static str); 4],
    cell_stats: Vec<JsonCell<'a>>,
    comparisons: Vec<JsonComparison<'a>>,
}

/// What `steps`, `all_steps`, the comparisons and A12 are, written into the JSON itself.
pub(crate) const DEFINITIONS: [(&str, &str); 4] = [
    ("steps", "steps of the successful runs only"),
    (
        "all_steps",
        "steps of every run, a failed run counted at the steps it ran (the step cap)",
    ),
    (
        "comparisons",
        "every pair of comparison values within a group of cells that agree on every other axis; two-sided Mann-Whitney U on all_steps; Holm over every comparison of the summary",
    ),
    (
        "a12",
        "P(all_steps of a > all_steps of b) + P(equal)/2: above 0.5, a needs more steps",
    ),
];

/// `summary.json`, pretty-printed, ending in a newline.
pub(crate) fn summary_json(t: &RunsTable, st: &Stats) -> Vec<u8> {
    let other = other_axes(t, st);
    let doc = JsonSummary {
        format: super::SUMMARY_FORMAT,
        sweep: &t.meta.hash,
        seed: t.seed,
        cells: t.meta.cells,
        runs_per_cell: t.meta.runs,
        axes: &t.axes,
        comparison: t.meta.comparison.as_deref(),
        definitions: DEFINITIONS,
        cell_stats: st
            .cells
            .iter()
            .map(|c| JsonCell {
                cell: c.cell,
                values: c.values.as_ref().map(|v| {
                    Ordered(
                        t.axes
                            .iter()
                            .map(String::as_str)
                            .zip(v.iter().map(String::as_str))
                            .collect(),
                    )
                }),
                n: c.n,
                successes: c.successes,
                success_rate: c.success.map(|s| s.0),
                success_ci: c.success.map(|s| [s.1.lower, s.1.upper]),
                steps: steps_json(c.steps.as_ref()),
                steps_mean_ci: c.steps_ci.map(|i| [i.lower, i.upper]),
                bootstrap_seed: c.bootstrap_seed,
                all_steps: steps_json(c.all_steps.as_ref()),
            })
            .collect(),
        comparisons: st
            .comparisons
            .iter()
            .map(|c| {
                let fixed = t.cells[c.a].values.as_deref().unwrap_or_default();
                let fixed = fixed
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| Some(i) != st.comparison)
                    .map(|(_, v)| v.as_str());
                JsonComparison {
                    group: c.group,
                    fixed: Ordered(other.iter().copied().zip(fixed).collect()),
                    a: compared(t, st, c.a),
                    b: compared(t, st, c.b),
                    cell_a: c.a,
                    cell_b: c.b,
                    n_a: c.n_a,
                    n_b: c.n_b,
                    u: c.test.map(|m| m.u),
                    p: c.test.map(|m| m.p_value),
                    method: c.test.map(|m| method(&m)),
                    p_holm: c.p_holm,
                    a12: c.a12.map(|a| a.value),
                    magnitude: c.a12.map(|a| a.magnitude.label()),
                }
            })
            .collect(),
    };
    let mut text = serde_json::to_string_pretty(&doc).unwrap_or_default();
    text.push('\n');
    text.into_bytes()
}

/// A p-value for people: three decimals, or two significant digits below 0.001.
pub(crate) fn fmt_p(p: Option<f64>) -> String {
    match p {
        None => "–".into(),
        Some(p) if p >= 0.001 => format!("{p:.3}"),
        Some(p) => format!("{p:.1e}"),
    }
}

fn fmt(v: Option<f64>, decimals: usize) -> String {
    v.map_or_else(|| "–".into(), |v| format!("{v:.decimals$}"))
}

fn md_escape(s: &str) -> String {
    s.replace('|', "\\|")
}

/// `summary.md`: the cells, the comparisons, the definitions, and the charts written (name,
/// and for a chart split into parts, what its part holds).
pub(crate) fn summary_md(
    t: &RunsTable,
    st: &Stats,
    charts: &[(String, String)],
    skipped: &[String],
) -> Vec<u8> {
    let mut s = String::new();
    let _ = writeln!(s, "# Sweep summary\n");
    let _ = writeln!(
        s,
        "Sweep `{}`: {} cells × {} runs, seed {}{}. Generated from `runs.csv` by shepherd-sweep.\n",
        t.meta.hash,
        t.meta.cells,
        t.meta.runs,
        t.seed,
        t.meta
            .comparison
            .as_ref()
            .map(|c| format!(", comparison axis `{c}`"))
            .unwrap_or_default()
    );
    let _ = writeln!(s, "## Cells\n");
    let _ = writeln!(s, "Steps: mean (95 % bootstrap CI), std, median and IQR of the successful runs; all runs: the mean with a failure counted at the step cap. – = undefined (no run, no success, or one value for std).\n");
    let mut head: Vec<String> = vec!["cell".into()];
    head.extend(t.axes.iter().map(|a| format!("`{}`", md_escape(a))));
    head.extend(
        [
            "n",
            "success (95 % CI)",
            "steps mean (95 % CI)",
            "std",
            "median",
            "IQR",
            "all runs mean",
        ]
        .map(String::from),
    );
    let _ = writeln!(s, "| {} |", head.join(" | "));
    let _ = writeln!(s, "|{}", "---|".repeat(head.len()));
    for c in &st.cells {
        let mut row = vec![c.cell.to_string()];
        match &c.values {
            Some(v) => row.extend(v.iter().map(|x| md_escape(x))),
            None => row.extend(std::iter::repeat_n("–".to_string(), t.axes.len())),
        }
        let success = c.success.map_or_else(
            || "–".into(),
            |(r, w)| {
                format!(
                    "{:.0} % ({:.0}–{:.0} %)",
                    100.0 * r,
                    100.0 * w.lower,
                    100.0 * w.upper
                )
            },
        );
        let mean = match (c.steps.as_ref(), c.steps_ci) {
            (Some(d), Some(ci)) => format!("{:.2} ({:.2}–{:.2})", d.mean, ci.lower, ci.upper),
            _ => "–".into(),
        };
        let d = c.steps.as_ref();
        row.extend([
            c.n.to_string(),
            success,
            mean,
            fmt(d.and_then(|d| d.std), 2),
            fmt(d.map(|d| d.median), 1),
            fmt(d.map(|d| d.iqr()), 1),
            fmt(c.all_steps.as_ref().map(|d| d.mean), 2),
        ]);
        let _ = writeln!(s, "| {} |", row.join(" | "));
    }
    if let Some(k) = st.comparison {
        let _ = writeln!(s, "\n## Comparisons along `{}`\n", md_escape(&t.axes[k]));
        let _ = writeln!(s, "Every pair of values within each group of cells that agree on every other axis, on the steps of all runs (a failure counted at the step cap): two-sided Mann–Whitney U, Holm-adjusted over all {} comparisons; A12 = P(steps of a > steps of b) + ½ P(equal), above 0.5 a needs more steps.\n", st.comparisons.len());
        let mut head: Vec<String> = other_axes(t, st)
            .iter()
            .map(|a| format!("`{}`", md_escape(a)))
            .collect();
        head.extend(["a", "b", "n", "U", "p", "p (Holm)", "A12", "magnitude"].map(String::from));
        let _ = writeln!(s, "| {} |", head.join(" | "));
        let _ = writeln!(s, "|{}", "---|".repeat(head.len()));
        for c in &st.comparisons {
            let mut row: Vec<String> = others(t, st, c.a).iter().map(|v| md_escape(v)).collect();
            row.extend([
                md_escape(&compared(t, st, c.a)),
                md_escape(&compared(t, st, c.b)),
                format!("{} / {}", c.n_a, c.n_b),
                fmt(c.test.map(|m| m.u), 1),
                fmt_p(c.test.map(|m| m.p_value)),
                fmt_p(c.p_holm),
                fmt(c.a12.map(|a| a.value), 3),
                c.a12.map_or("–", |a| a.magnitude.label()).to_string(),
            ]);
            let _ = writeln!(s, "| {} |", row.join(" | "));
        }
    }
    if !charts.is_empty() || !skipped.is_empty() {
        let _ = writeln!(s, "\n## Charts\n");
        for (c, part) in charts {
            if part.is_empty() {
                let _ = writeln!(s, "![{c}]({c})\n");
            } else {
                let _ = writeln!(s, "{part}:\n\n![{c}: {part}]({c})\n");
            }
        }
        for c in skipped {
            let _ = writeln!(s, "- {c}");
        }
    }
    s.into_bytes()
}
