//! The suite's report as Markdown: the summary table first (what the README quotes), the
//! acceptance checks, success by layout class, the runs that failed or stalled, and the
//! per-layout table.

use super::layouts::LayoutClass;
use super::report::{
    Aggregate, RunRecord, SuiteReport, ACCEPTANCE_BASELINE, ACCEPTANCE_SUCCESS_PCT,
};
use std::fmt::Write as _;

/// At most this many failed or stalled runs are listed per entry (the JSON has every run).
pub(crate) const LISTED_RUNS: usize = 30;

fn mean(m: Option<f64>) -> String {
    m.map_or_else(|| "–".into(), |m| format!("{m:.1}"))
}

fn pct(a: &Aggregate) -> String {
    format!("{:.1} % ({}/{})", a.success_pct(), a.successes, a.runs)
}

/// The summary table alone: one row per (entry, N) with success, mean steps of the successful
/// runs, the longest stall, the runs stalled longer than the limit and the longest stop-rule
/// hold.
pub fn summary_markdown(report: &SuiteReport) -> String {
    let limit = report.spec.stall_limit;
    let mut s = format!(
        "| policy | N | success | mean steps | longest stall | runs stalled > {limit} steps | stop hold max |\n|---|---|---|---|---|---|---|\n"
    );
    for t in &report.totals {
        let a = &t.stats;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            t.entry,
            t.n,
            pct(a),
            mean(a.mean_steps),
            a.longest_stall,
            a.stalled_runs,
            a.longest_stop_hold
        );
    }
    s
}

/// The acceptance checks as a list (empty without an acceptance entry).
pub fn acceptance_markdown(report: &SuiteReport) -> String {
    let Some(a) = &report.acceptance else {
        return String::new();
    };
    let mark = |ok: bool| if ok { "pass" } else { "FAIL" };
    let mut s = String::new();
    let _ = writeln!(
        s,
        "- {} success over every run: {:.1} % (≥ {ACCEPTANCE_SUCCESS_PCT} %): {}",
        a.entry,
        a.success_pct,
        mark(a.success_ok)
    );
    match &a.baseline {
        Some(b) if a.below_baseline.is_empty() => {
            let _ = writeln!(
                s,
                "- layouts where {} succeeds less often than {b}: none: pass",
                a.entry
            );
        }
        Some(b) => {
            let list: Vec<String> = a
                .below_baseline
                .iter()
                .map(|x| {
                    format!(
                        "{} N = {} ({} vs {})",
                        x.layout, x.n, x.successes, x.baseline_successes
                    )
                })
                .collect();
            let _ = writeln!(
                s,
                "- layouts where {} succeeds less often than {b}: {}: FAIL",
                a.entry,
                list.join(", ")
            );
        }
        None => {
            let _ = writeln!(s, "- no {ACCEPTANCE_BASELINE} baseline in this suite");
        }
    }
    let _ = writeln!(
        s,
        "- {} runs with a stall > {} steps: {} (longest {}): {}",
        a.entry,
        report.spec.stall_limit,
        a.stalled_runs,
        a.longest_stall,
        mark(a.stalled_runs == 0)
    );
    s
}

/// The whole report: a header saying what was run, the summary table, the acceptance checks,
/// success by class, how the runs failed, the failed or stalled runs (at most `LISTED_RUNS`
/// per entry) and one row per (layout, N, entry).
pub fn suite_markdown(report: &SuiteReport) -> String {
    let sp = &report.spec;
    let labels: Vec<&str> = sp.entries.iter().map(|e| e.label.as_str()).collect();
    let ns: Vec<String> = sp.ns.iter().map(usize::to_string).collect();
    let mut s = String::from("# Robustness suite\n\n");
    let _ = writeln!(
        s,
        "{} random layouts (base seed {}) × {} seed(s) × N ∈ {{{}}} × {{{}}}, {} model: {} runs. \
         Table 2's scene (goal (0, 0) radius {}, success = every sheep in it, step cap \
         630 + 20 N, dog from (0, 0), flock spawned in [60, 100]²) with the obstacles of \
         `shepherd_experiments::robustness::random_layout`. Stall: the longest run of \
         consecutive steps in which the dog stayed within 5·δ_s of where it was; stop hold: \
         the longest run of steps in which the stop rule held it.\n",
        sp.layouts,
        sp.base_seed,
        sp.seeds,
        ns.join(", "),
        labels.join(", "),
        sp.model.as_str(),
        report.runs.len(),
        match sp.model {
            shepherd_flock::ModelKind::Strombom => "15",
            shepherd_flock::ModelKind::Authors => "round(√N)",
        }
    );
    s.push_str("## Summary\n\n");
    s.push_str(&summary_markdown(report));
    if report.acceptance.is_some() {
        s.push_str("\n## Acceptance\n\n");
        s.push_str(&acceptance_markdown(report));
    }
    s.push_str("\n## Success by layout class\n\n");
    s.push_str(&class_markdown(report));
    s.push_str(&problem_runs_markdown(report));
    s.push_str("\n## Per layout\n\n");
    let _ = writeln!(
        s,
        "| layout | class | obstacles | N | policy | success | mean steps | max steps | longest stall | stop hold |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for r in &report.rows {
        let a = &r.stats;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {}/{} | {} | {} | {} | {} |",
            r.name,
            r.class,
            r.obstacles,
            r.n,
            r.entry,
            a.successes,
            a.runs,
            mean(a.mean_steps),
            a.max_steps,
            a.longest_stall,
            a.longest_stop_hold
        );
    }
    s
}

/// Success % per (class, N) and entry.
fn class_markdown(report: &SuiteReport) -> String {
    let sp = &report.spec;
    let mut s = String::from("| class | N |");
    for e in &sp.entries {
        let _ = write!(s, " {} |", e.label);
    }
    s.push_str("\n|---|---|");
    s.push_str(&"---|".repeat(sp.entries.len()));
    s.push('\n');
    for class in LayoutClass::ALL {
        if !report.layouts.iter().any(|l| l.class == class) {
            continue;
        }
        for &n in &sp.ns {
            let _ = write!(s, "| {class} | {n} |");
            for e in &sp.entries {
                let a = Aggregate::of(report.runs.iter().filter(|r| {
                    r.n == n && r.entry == e.label && report.layouts[r.layout].class == class
                }));
                let _ = write!(s, " {} |", pct(&a));
            }
            s.push('\n');
        }
    }
    s
}

/// How the runs of each entry failed or stalled: a stall is "held" when the stop rule held the
/// dog for at least half as long as the stall (`2·hold ≥ stall`; the two intervals are
/// measured separately, so this is a reading, not a proof), "stuck" otherwise; a failure
/// without a stall longer than the limit ran out of steps while the dog kept moving.
fn modes_markdown(report: &SuiteReport) -> String {
    let limit = report.spec.stall_limit;
    let mut s = format!(
        "| policy | runs | failed | failed, stuck > {limit} | failed, held > {limit} | failed, moving | succeeded after a stall > {limit} |\n|---|---|---|---|---|---|---|\n"
    );
    for e in &report.spec.entries {
        let runs: Vec<_> = report.runs.iter().filter(|r| r.entry == e.label).collect();
        let held = |r: &&RunRecord| 2 * r.longest_stop_hold >= r.longest_stall;
        let failed: Vec<_> = runs.iter().filter(|r| !r.success).copied().collect();
        let stuck = failed.iter().filter(|r| r.stalled() && !held(r)).count();
        let held_n = failed.iter().filter(|r| r.stalled() && held(r)).count();
        let moving = failed.iter().filter(|r| !r.stalled()).count();
        let late = runs.iter().filter(|r| r.success && r.stalled()).count();
        let _ = writeln!(
            s,
            "| {} | {} | {} | {stuck} | {held_n} | {moving} | {late} |",
            e.label,
            runs.len(),
            failed.len()
        );
    }
    s
}

/// Per entry, the runs that failed or stalled longer than the limit, longest stall first (at
/// most [`LISTED_RUNS`] each).
fn problem_runs_markdown(report: &SuiteReport) -> String {
    let limit = report.spec.stall_limit;
    let mut s = format!("\n## Runs that failed or stalled > {limit} steps\n\n");
    s.push_str(&modes_markdown(report));
    for e in &report.spec.entries {
        let mut bad: Vec<_> = report
            .runs
            .iter()
            .filter(|r| r.entry == e.label && (!r.success || r.stalled()))
            .collect();
        if bad.is_empty() {
            continue;
        }
        bad.sort_by(|a, b| {
            b.longest_stall
                .cmp(&a.longest_stall)
                .then((a.layout, a.n, a.seed_index).cmp(&(b.layout, b.n, b.seed_index)))
        });
        let _ = writeln!(
            s,
            "\n### {}: {} run(s){}\n\n| layout | N | seed | result | steps | sheep in goal | longest stall (from step, at) | stop hold |\n|---|---|---|---|---|---|---|---|",
            e.label,
            bad.len(),
            if bad.len() > LISTED_RUNS {
                format!(", the {LISTED_RUNS} with the longest stalls listed")
            } else {
                String::new()
            }
        );
        for r in bad.iter().take(LISTED_RUNS) {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {}/{} | {} (from {}, at ({:.1}, {:.1})) | {} |",
                report.layouts[r.layout].name,
                r.n,
                r.seed,
                if r.success { "success" } else { "failure" },
                r.steps,
                r.sheep_in_goal,
                r.n,
                r.longest_stall,
                r.stall_start,
                r.stall_at.x,
                r.stall_at.y,
                r.longest_stop_hold
            );
        }
    }
    s
}
