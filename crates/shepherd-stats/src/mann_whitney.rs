//! The two-sided Mann–Whitney U test, as scipy's `mannwhitneyu(x, y)` computes it.

use crate::error::{check_sample, StatsError};
use crate::exact_u::upper_tail;
use crate::normal;
use crate::rank::rank_sum;

/// The largest sample size for which an exact p-value is computed (scipy's rule: exact when
/// *either* sample has at most this many values and there are no ties).
const EXACT_MAX: usize = 8;

/// How [`mann_whitney_u`] computed its p-value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UMethod {
    /// From U's exact null distribution (no ties, a sample of at most 8 values).
    Exact,
    /// From the normal approximation with tie and continuity corrections.
    Normal,
}

/// The result of [`mann_whitney_u`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MannWhitney {
    /// U of the first sample (scipy's `statistic`): the number of pairs (x, y) with x > y plus
    /// half the pairs with x = y. U of the second sample is `n1·n2 − u`.
    pub u: f64,
    /// The two-sided p-value, in [0, 1].
    pub p_value: f64,
    /// Which computation gave `p_value`.
    pub method: UMethod,
}

/// The two-sided Mann–Whitney U test of `x` against `y`: scipy 1.17's
/// `scipy.stats.mannwhitneyu(x, y, alternative='two-sided')` with its defaults
/// (`method='auto'`, `use_continuity=True`).
///
/// - Ranks: the pooled values are ranked, ties sharing their mean rank; `u` is U₁ = R₁ −
///   n₁(n₁+1)/2 of the first sample.
/// - **Exact** (scipy's `'auto'` rule, `_mwu_choose_method`: not both samples larger than 8,
///   and no ties; its docs: "exact when the size of one of the samples is less than or equal to
///   8 and there are no ties"): p = 2·P(U ≥ max(U₁, U₂)) from U's exact null distribution,
///   capped at 1. (If the counts overflow 128 bits — 8 values against more than ≈ 2·10⁵ — the
///   normal approximation is used instead.)
/// - **Normal** otherwise: z = (max(U₁, U₂) − n₁n₂/2 − ½) / σ with σ² = n₁n₂/12 · ((n + 1) −
///   Σ(t³ − t) / (n(n − 1))), n = n₁ + n₂ and t the sizes of the tie groups; p = 2·P(Z ≥ z),
///   capped at 1. When every value is equal, σ = 0 and p = 1 (scipy: z = −∞), never a NaN.
///
/// # Errors
/// An empty sample or a non-finite value.
///
/// ```
/// use shepherd_stats::{mann_whitney_u, UMethod};
///
/// let unswdst = [296.0, 281.0, 310.0, 288.0, 301.0];
/// let unswdst1 = [233.0, 240.0, 229.0, 251.0];
/// let r = mann_whitney_u(&unswdst, &unswdst1)?;
/// assert_eq!((r.u, r.method), (20.0, UMethod::Exact)); // every pair favours the first
/// assert!((r.p_value - 2.0 / 126.0).abs() < 1e-15);    // 2 / C(9, 4)
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
pub fn mann_whitney_u(x: &[f64], y: &[f64]) -> Result<MannWhitney, StatsError> {
    check_sample(x, "first sample")?;
    check_sample(y, "second sample")?;
    let ranks = rank_sum(x, y);
    let (n1, n2) = (x.len(), y.len());
    let pairs_twice = 2 * n1 as u128 * n2 as u128;
    let u_max_twice = ranks.u1_twice.max(pairs_twice - ranks.u1_twice);
    let u = ranks.u1_twice as f64 / 2.0;
    let exact = if (n1 <= EXACT_MAX || n2 <= EXACT_MAX) && !ranks.ties {
        // No ties: U is an integer.
        upper_tail(n1, n2, u_max_twice / 2)
    } else {
        None
    };
    let (p, method) = match exact {
        Some(tail) => (2.0 * tail, UMethod::Exact),
        None => {
            let (a, b) = (n1 as f64, n2 as f64);
            let n = a + b;
            let var = a * b / 12.0 * ((n + 1.0) - ranks.tie_term / (n * (n - 1.0)));
            let p = if var > 0.0 {
                let z = (u_max_twice as f64 / 2.0 - a * b / 2.0 - 0.5) / var.sqrt();
                2.0 * normal::sf(z)
            } else {
                1.0
            };
            (p, UMethod::Normal)
        }
    };
    Ok(MannWhitney {
        u,
        p_value: p.min(1.0),
        method,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// x, y, U, p and the method.
    type Case<'a> = (&'a [f64], &'a [f64], f64, f64, UMethod);

    fn range(from: u32, to: u32) -> Vec<f64> {
        (from..to).map(f64::from).collect()
    }

    #[test]
    fn matches_scipy() {
        // scipy 1.17.1: scipy.stats.mannwhitneyu(x, y, alternative='two-sided')
        // (reference/scipy_ref.py); 'asymptotic' gives the second p-value where it differs.
        let y_3x20 = range(1, 21);
        let y_8x30 = range(0, 30);
        let cases: [Case; 11] = [
            // -> 17.0, 0.1111111111111111 (asymptotic 0.11134688653314041)
            (
                &[19.0, 22.0, 16.0, 29.0, 24.0],
                &[20.0, 11.0, 17.0, 12.0],
                17.0,
                0.1111111111111111,
                UMethod::Exact,
            ),
            // -> 23.0, 0.5725578769057029 (asymptotic 0.5529361682498)
            (
                &[3.5, 8.25, 12.5],
                &y_3x20,
                23.0,
                0.5725578769057029,
                UMethod::Exact,
            ),
            // U at the centre: 2·P(U ≥ 2) > 1, capped.
            (&[1.0, 4.0], &[2.0, 3.0], 2.0, 1.0, UMethod::Exact),
            (&[2.0], &[1.0], 1.0, 1.0, UMethod::Exact),
            // -> 159.0, 0.17135680208685303 (asymptotic 0.16804244784359135)
            (
                &[5.5, 9.5, 14.5, 20.5, 21.5, 25.5, 28.5, 29.5],
                &y_8x30,
                159.0,
                0.17135680208685303,
                UMethod::Exact,
            ),
            // -> 240.0, 4.089687501252467e-08 (asymptotic 1.8791510848481403e-05)
            (
                &range(100, 108),
                &y_8x30,
                240.0,
                4.089687501252467e-08,
                UMethod::Exact,
            ),
            // Both samples have 9 values: normal, without ties.
            (
                &[1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5],
                &[3.0, 5.0, 7.0, 9.0, 11.0, 13.0, 15.0, 17.0, 19.0],
                16.0,
                0.034069195144143936,
                UMethod::Normal,
            ),
            (
                &[0.8, 2.3, 4.1, 5.0, 5.9, 7.7, 8.2, 9.6, 10.4, 12.9],
                &[
                    1.1, 3.3, 6.2, 6.8, 11.1, 11.7, 13.2, 13.9, 14.5, 15.8, 16.3, 17.0,
                ],
                29.0,
                0.04431379228316605,
                UMethod::Normal,
            ),
            // Small but tied: normal with the tie correction.
            (
                &[1.0, 2.0, 2.0, 3.0, 5.0],
                &[2.0, 4.0, 5.0, 6.0],
                4.5,
                0.21090292605661043,
                UMethod::Normal,
            ),
            (
                &[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0, 3.0, 5.0, 8.0],
                &[9.0, 7.0, 9.0, 3.0, 2.0, 3.0, 8.0, 4.0, 6.0],
                39.0,
                0.29915252581424845,
                UMethod::Normal,
            ),
            // Every value equal: σ = 0, p = 1.
            (&[4.0, 4.0, 4.0], &[4.0, 4.0], 3.0, 1.0, UMethod::Normal),
        ];
        for (x, y, u, p, method) in cases {
            let r = mann_whitney_u(x, y).unwrap();
            assert_eq!((r.u, r.method), (u, method), "{x:?} vs {y:?}");
            assert!(
                (r.p_value - p).abs() <= 1e-13 * p,
                "{x:?} vs {y:?}: p {}, want {p}",
                r.p_value
            );
        }
    }

    #[test]
    fn rejects_empty_and_non_finite_samples() {
        assert_eq!(
            mann_whitney_u(&[], &[1.0]).unwrap_err().to_string(),
            "the first sample is empty"
        );
        assert_eq!(
            mann_whitney_u(&[1.0], &[2.0, f64::NAN])
                .unwrap_err()
                .to_string(),
            "value 1 of the second sample is not finite"
        );
    }

    proptest! {
        #[test]
        fn u1_plus_u2_is_n1_n2_and_p_is_symmetric(
            x in prop::collection::vec(0u8..20, 1..15), y in prop::collection::vec(0u8..20, 1..15),
        ) {
            let x: Vec<f64> = x.iter().map(|&v| f64::from(v)).collect();
            let y: Vec<f64> = y.iter().map(|&v| f64::from(v)).collect();
            let a = mann_whitney_u(&x, &y).unwrap();
            let b = mann_whitney_u(&y, &x).unwrap();
            prop_assert_eq!((a.u + b.u).to_bits(), ((x.len() * y.len()) as f64).to_bits());
            prop_assert_eq!(a.p_value.to_bits(), b.p_value.to_bits());
            prop_assert_eq!(a.method, b.method);
            prop_assert!((0.0..=1.0).contains(&a.p_value));
        }

        #[test]
        fn exact_p_values_are_those_of_counting_arrangements(
            x in prop::collection::vec(-1e3f64..1e3, 1..5), y in prop::collection::vec(-1e3f64..1e3, 1..6),
        ) {
            let r = mann_whitney_u(&x, &y).unwrap();
            prop_assume!(r.method == UMethod::Exact);
            // Every way of giving n1 of the pooled ranks 1..=n to x: p = 2·P(U₁ ≥ max(U₁, U₂)
            // observed), capped at 1.
            let (n1, n) = (x.len(), x.len() + y.len());
            let u_max = r.u.max((x.len() * y.len()) as f64 - r.u);
            let (mut extreme, mut total) = (0u32, 0u32);
            for mask in 0u32..(1 << n) {
                if mask.count_ones() as usize != n1 {
                    continue;
                }
                let r1: usize = (0..n).filter(|i| mask >> i & 1 == 1).map(|i| i + 1).sum();
                let u1 = (r1 - n1 * (n1 + 1) / 2) as f64;
                total += 1;
                extreme += u32::from(u1 >= u_max);
            }
            let want = (2.0 * f64::from(extreme) / f64::from(total)).min(1.0);
            prop_assert!((r.p_value - want).abs() < 1e-14, "{} vs {}", r.p_value, want);
        }
    }
}
