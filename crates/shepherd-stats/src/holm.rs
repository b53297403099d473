//! Holm's step-down correction for multiple comparisons.

use crate::error::{StatsError, StatsErrorKind};

/// Holm's step-down adjusted p-values (S. Holm, "A Simple Sequentially Rejective Multiple Test
/// Procedure", *Scandinavian Journal of Statistics* 6(2), 65–70, 1979), in the input order:
/// with the m raw p-values sorted ascending, p₍₁₎ ≤ … ≤ p₍ₘ₎, the adjusted value of p₍ᵢ₎ is
/// `min(1, max_{j ≤ i} (m − j + 1)·p₍ⱼ₎)`. The same as statsmodels'
/// `multipletests(p, method='holm')[1]`. Rejecting every hypothesis whose adjusted p-value is
/// at most α controls the family-wise error rate at α.
///
/// An empty list gives an empty list.
///
/// # Errors
/// A p-value that is NaN or outside [0, 1].
///
/// ```
/// let adjusted = shepherd_stats::holm(&[0.01, 0.04, 0.03, 0.005])?;
/// let want = [0.03, 0.06, 0.06, 0.02];
/// assert!(adjusted.iter().zip(want).all(|(a, w)| (a - w).abs() < 1e-15));
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
pub fn holm(p_values: &[f64]) -> Result<Vec<f64>, StatsError> {
    if let Some(index) = p_values.iter().position(|p| !(0.0..=1.0).contains(p)) {
        return Err(StatsError::new(StatsErrorKind::PValue {
            index,
            value: p_values[index],
        }));
    }
    let m = p_values.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p_values[a].total_cmp(&p_values[b]));
    let mut adjusted = vec![0.0; m];
    let mut running = 0.0f64;
    for (rank, &i) in order.iter().enumerate() {
        running = running.max((m - rank) as f64 * p_values[i]);
        adjusted[i] = running.min(1.0);
    }
    Ok(adjusted)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn matches_statsmodels() {
        // statsmodels 0.15.0: statsmodels.stats.multitest.multipletests(p, method='holm')[1]
        let cases: [(&[f64], &[f64]); 4] = [
            (&[0.01, 0.04, 0.03, 0.005], &[0.03, 0.06, 0.06, 0.02]),
            (
                &[0.2, 0.5, 0.01, 0.01, 0.9, 0.04],
                &[0.6000000000000001, 1.0, 0.06, 0.06, 1.0, 0.16],
            ),
            (&[0.03], &[0.03]),
            (&[0.5, 0.6, 0.7], &[1.0, 1.0, 1.0]),
        ];
        for (raw, want) in cases {
            let got = holm(raw).unwrap();
            assert_eq!(got.len(), want.len());
            for (g, w) in got.iter().zip(want) {
                assert!((g - w).abs() < 1e-15, "{raw:?}: {got:?}");
            }
        }
        assert_eq!(holm(&[]).unwrap(), Vec::<f64>::new());
    }

    #[test]
    fn rejects_what_is_not_a_p_value() {
        assert_eq!(
            holm(&[0.1, 1.5]).unwrap_err().to_string(),
            "p-value 1 (1.5) is not in [0, 1]"
        );
        assert!(holm(&[f64::NAN]).is_err());
        assert!(holm(&[-0.01]).is_err());
        assert_eq!(holm(&[0.0, 1.0]).unwrap(), [0.0, 1.0]);
    }

    proptest! {
        #[test]
        fn adjusted_values_are_at_least_raw_at_most_one_and_keep_the_order(
            raw in prop::collection::vec(0.0f64..=1.0, 0..30),
        ) {
            let adj = holm(&raw).unwrap();
            prop_assert_eq!(adj.len(), raw.len());
            for (i, (&a, &p)) in adj.iter().zip(&raw).enumerate() {
                prop_assert!(p <= a && a <= 1.0, "{i}: {p} -> {a}");
                for (&b, &q) in adj.iter().zip(&raw) {
                    if p <= q {
                        prop_assert!(a <= b, "{p} <= {q} but {a} > {b}");
                    }
                }
            }
            // The smallest p-value is multiplied by m (capped at 1).
            if let Some(i) = (0..raw.len()).min_by(|&a, &b| raw[a].total_cmp(&raw[b])) {
                prop_assert_eq!(adj[i].to_bits(), (raw.len() as f64 * raw[i]).min(1.0).to_bits());
            }
        }
    }
}
