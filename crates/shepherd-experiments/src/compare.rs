//! The comparisons a reproduced table makes (Table 1: UNSWDST vs Strömbom per N; Table 2:
//! UNSWDST vs UNSWDST1 per layout and N): Mann–Whitney U, Holm's correction over the table's
//! rows, and Vargha–Delaney A12, all from `shepherd-stats`.

use crate::tables::TableRow;
use serde::Serialize;
use shepherd_scenario::PolicyKind;
use std::fmt::Write as _;

/// One row's comparison of the table's two policies, on the steps of every run (a failed run
/// counted at the steps it ran: the step cap). `None` where undefined (a policy without runs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RowComparison {
    /// The row's labels (as the table's).
    pub labels: Vec<String>,
    /// The first policy (the table's first column).
    pub a: PolicyKind,
    /// The second policy.
    pub b: PolicyKind,
    /// Runs of each.
    pub n: [usize; 2],
    /// Mann–Whitney's U of `a`'s steps.
    pub u: Option<f64>,
    /// The two-sided p-value.
    pub p: Option<f64>,
    /// `p` Holm-adjusted over the table's comparisons.
    pub p_holm: Option<f64>,
    /// A12 = P(steps of `a` > steps of `b`) + ½ P(equal): above 0.5, `a` needs more steps.
    pub a12: Option<f64>,
    /// A12's magnitude (Vargha & Delaney: negligible, small, medium, large).
    pub magnitude: Option<&'static str>,
}

/// The comparisons of `rows` whose two cells are the two compared policies (none for a table
/// of one policy), Holm-adjusted together.
pub(crate) fn compare_rows(rows: &[TableRow]) -> Vec<RowComparison> {
    let mut out: Vec<RowComparison> = rows
        .iter()
        .filter_map(|row| {
            let [a, b] = row.cells.as_slice() else {
                return None;
            };
            let steps = |c: &crate::TableCell| -> Vec<f64> {
                c.runs
                    .results
                    .iter()
                    .map(|r| r.outcome.steps as f64)
                    .collect()
            };
            let (x, y) = (steps(a), steps(b));
            let test = shepherd_stats::mann_whitney_u(&x, &y).ok();
            let effect = shepherd_stats::a12(&x, &y).ok();
            Some(RowComparison {
                labels: row.labels.clone(),
                a: a.policy,
                b: b.policy,
                n: [x.len(), y.len()],
                u: test.map(|t| t.u),
                p: test.map(|t| t.p_value),
                p_holm: None,
                a12: effect.map(|e| e.value),
                magnitude: effect.map(|e| e.magnitude.label()),
            })
        })
        .collect();
    let defined: Vec<f64> = out.iter().filter_map(|c| c.p).collect();
    if let Ok(adjusted) = shepherd_stats::holm(&defined) {
        let mut adjusted = adjusted.into_iter();
        for c in out.iter_mut().filter(|c| c.p.is_some()) {
            c.p_holm = adjusted.next();
        }
    }
    out
}

/// A p-value for people: three decimals, or two significant digits below 0.001.
fn fmt_p(p: Option<f64>) -> String {
    match p {
        None => "–".into(),
        Some(p) if p >= 0.001 => format!("{p:.3}"),
        Some(p) => format!("{p:.1e}"),
    }
}

/// The comparisons as a Markdown section (empty without comparisons).
pub(crate) fn comparisons_markdown(label_headers: &[String], rows: &[RowComparison]) -> String {
    let Some(first) = rows.first() else {
        return String::new();
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\n#### Comparisons: {} vs {}\n",
        first.a.display_name(),
        first.b.display_name()
    );
    let mut head = label_headers.to_vec();
    head.extend(["runs", "U", "p", "p (Holm)", "A12", "magnitude"].map(String::from));
    let _ = writeln!(s, "| {} |", head.join(" | "));
    let _ = writeln!(s, "|{}", "---|".repeat(head.len()));
    for c in rows {
        let mut line = c.labels.clone();
        line.extend([
            format!("{} / {}", c.n[0], c.n[1]),
            c.u.map_or_else(|| "–".into(), |u| format!("{u:.1}")),
            fmt_p(c.p),
            fmt_p(c.p_holm),
            c.a12.map_or_else(|| "–".into(), |a| format!("{a:.3}")),
            c.magnitude.unwrap_or("–").to_string(),
        ]);
        let _ = writeln!(s, "| {} |", line.join(" | "));
    }
    let _ = writeln!(
        s,
        "\n- On the steps of every run (a failed run counted at the step cap); two-sided Mann–Whitney U (exact when a sample has ≤ 8 values and no ties, else normal with tie and continuity corrections); Holm over this table's {} comparisons; A12 = P({} needs more steps than {}) + ½ P(equal), magnitudes after Vargha & Delaney (2000).",
        rows.len(),
        first.a.display_name(),
        first.b.display_name()
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{run_tables, table1_plan};
    use shepherd_scenario::builtin::PaperModel;

    #[test]
    fn table1_gains_one_comparison_per_row_after_its_unchanged_rows() {
        let plan = table1_plan(PaperModel::Strombom, Some(3)).unwrap();
        let mut t = run_tables(vec![plan], &|| {}).unwrap().remove(0);
        assert_eq!(t.comparisons.len(), 3);
        let mut ps = Vec::new();
        for (c, row) in t.comparisons.iter().zip(&t.rows) {
            assert_eq!(c.labels, row.labels);
            assert_eq!((c.a, c.b), (PolicyKind::Unswdst, PolicyKind::Strombom));
            assert_eq!(c.n, [3, 3]);
            let steps = |k: usize| -> Vec<f64> {
                row.cells[k]
                    .runs
                    .results
                    .iter()
                    .map(|r| r.outcome.steps as f64)
                    .collect()
            };
            let test = shepherd_stats::mann_whitney_u(&steps(0), &steps(1)).unwrap();
            let a12 = shepherd_stats::a12(&steps(0), &steps(1)).unwrap();
            assert_eq!(c.p, Some(test.p_value));
            assert_eq!(c.a12, Some(a12.value));
            let (p, holm) = (c.p.unwrap(), c.p_holm.unwrap());
            assert!((0.0..=1.0).contains(&p) && holm >= p && holm <= 1.0);
            ps.push(p);
        }
        let adjusted = shepherd_stats::holm(&ps).unwrap();
        let got: Vec<f64> = t.comparisons.iter().filter_map(|c| c.p_holm).collect();
        assert_eq!(got, adjusted);
        let md = t.to_markdown();
        assert!(md.contains("#### Comparisons: UNSWDST vs Strömbom"), "{md}");
        assert!(md.contains("| No. of sheep | runs | U | p | p (Holm) | A12 | magnitude |"));
        assert_eq!(md.matches("| 3 / 3 |").count(), 3);
        // The table before the section is the table without comparisons, byte for byte.
        let json: serde_json::Value = serde_json::from_str(&t.to_json()).unwrap();
        assert_eq!(json["comparisons"].as_array().unwrap().len(), 3);
        assert!(json["comparisons"][0]["p_holm"].as_f64().is_some());
        t.comparisons.clear();
        let plain = t.to_markdown();
        assert!(md.starts_with(&plain) && md.len() > plain.len());
        assert!(!plain.contains("Comparisons"));
    }

    #[test]
    fn no_comparison_without_two_policies() {
        assert!(compare_rows(&[]).is_empty());
        assert_eq!(comparisons_markdown(&["N".into()], &[]), "");
        assert_eq!(fmt_p(Some(0.0004)), "4.0e-4");
        assert_eq!(fmt_p(Some(0.25)), "0.250");
        assert_eq!(fmt_p(None), "–");
    }
}
