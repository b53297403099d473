//! The Vargha–Delaney A12 effect size and its conventional magnitude.

use crate::error::{check_sample, StatsError};
use crate::rank::rank_sum;
use std::fmt;

/// The magnitude of an A12 effect, by Vargha & Delaney's thresholds (see [`a12`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Magnitude {
    /// max(A, 1 − A) < 0.56.
    Negligible,
    /// 0.56 ≤ max(A, 1 − A) < 0.64.
    Small,
    /// 0.64 ≤ max(A, 1 − A) < 0.71.
    Medium,
    /// max(A, 1 − A) ≥ 0.71.
    Large,
}

impl Magnitude {
    /// The label: `"negligible"`, `"small"`, `"medium"` or `"large"`.
    ///
    /// ```
    /// assert_eq!(shepherd_stats::Magnitude::Medium.label(), "medium");
    /// ```
    pub fn label(self) -> &'static str {
        match self {
            Self::Negligible => "negligible",
            Self::Small => "small",
            Self::Medium => "medium",
            Self::Large => "large",
        }
    }
}

impl fmt::Display for Magnitude {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

/// The result of [`a12`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct A12 {
    /// A12 = P(X > Y) + ½·P(X = Y) over all pairs, in [0, 1]; ½ is no effect.
    pub value: f64,
    /// Its conventional magnitude, the same for `a12(x, y)` and `a12(y, x)`.
    pub magnitude: Magnitude,
}

/// The Vargha–Delaney A12 effect size of `x` over `y`: the probability that a value drawn from
/// `x` is larger than one drawn from `y`, ties counting half (`A12 = U₁ / (n₁n₂)`, U₁ of
/// [`mann_whitney_u`](crate::mann_whitney_u)), so `a12(x, y) = 1 − a12(y, x)`.
///
/// The magnitude uses the thresholds of A. Vargha and H. D. Delaney, "A Critique and
/// Improvement of the CL Common Language Effect Size Statistics of McGraw and Wong", *Journal
/// of Educational and Behavioral Statistics* 25(2), 101–132 (2000): 0.56, 0.64 and 0.71 (the
/// A values of Cohen's small, medium and large d = 0.2, 0.5, 0.8), applied to max(A, 1 − A),
/// so the direction does not change the label. "Larger" means larger values: for step counts,
/// where smaller is better, `a12(ours, theirs) < 0.5` says ours tend to be better.
///
/// # Errors
/// An empty sample or a non-finite value.
///
/// ```
/// use shepherd_stats::{a12, Magnitude};
///
/// let e = a12(&[5.0, 6.0, 7.0, 8.0], &[1.0, 2.0, 3.0, 6.0])?;
/// assert_eq!(e.value, 14.5 / 16.0); // 14 pairs larger, one equal
/// assert_eq!(e.magnitude, Magnitude::Large);
/// assert_eq!(a12(&[1.0, 2.0], &[2.0, 1.0])?.magnitude, Magnitude::Negligible);
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
pub fn a12(x: &[f64], y: &[f64]) -> Result<A12, StatsError> {
    check_sample(x, "first sample")?;
    check_sample(y, "second sample")?;
    let total = 2 * x.len() as u128 * y.len() as u128;
    let wins = rank_sum(x, y).u1_twice;
    // max(A, 1 − A) from the integer counts, so both orders give the same bits.
    let dominant = wins.max(total - wins) as f64 / total as f64;
    let magnitude = if dominant < 0.56 {
        Magnitude::Negligible
    } else if dominant < 0.64 {
        Magnitude::Small
    } else if dominant < 0.71 {
        Magnitude::Medium
    } else {
        Magnitude::Large
    };
    Ok(A12 {
        value: wins as f64 / total as f64,
        magnitude,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn matches_pair_counting() {
        // reference/scipy_ref.py: (count(x > y) + 0.5·count(x = y)) / (n1·n2), by brute force
        // (the same as scipy 1.17.1 mannwhitneyu(x, y).statistic / (n1·n2)).
        let y20: Vec<f64> = (1..21).map(f64::from).collect();
        let cases: [(&[f64], &[f64], f64, Magnitude); 5] = [
            (
                &[19.0, 22.0, 16.0, 29.0, 24.0],
                &[20.0, 11.0, 17.0, 12.0],
                0.85,
                Magnitude::Large,
            ),
            (
                &[3.5, 8.25, 12.5],
                &y20,
                0.38333333333333336,
                Magnitude::Small,
            ),
            (
                &[1.0, 2.0, 2.0, 3.0, 5.0],
                &[2.0, 4.0, 5.0, 6.0],
                0.225,
                Magnitude::Large,
            ),
            (
                &[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0, 3.0, 5.0, 8.0],
                &[9.0, 7.0, 9.0, 3.0, 2.0, 3.0, 8.0, 4.0, 6.0],
                0.3611111111111111,
                Magnitude::Small, // 1 − A = 0.6389 < 0.64
            ),
            (&[4.0, 4.0, 4.0], &[4.0, 4.0], 0.5, Magnitude::Negligible),
        ];
        for (x, y, want, magnitude) in cases {
            let e = a12(x, y).unwrap();
            assert!(
                (e.value - want).abs() < 1e-15,
                "{x:?} vs {y:?}: {}",
                e.value
            );
            assert_eq!(e.magnitude, magnitude, "{x:?} vs {y:?}");
        }
    }

    #[test]
    fn thresholds_are_inclusive_from_below() {
        // y = 0, 1, …, 9 and ten x values, each beating some of them: A = wins / 100 hits
        // every threshold exactly (k/100 is the double nearest 0.k, as the literal is).
        let y: Vec<f64> = (0..10).map(f64::from).collect();
        let label = |wins: u32| {
            let mut left = wins;
            let x: Vec<f64> = (0..10)
                .map(|_| {
                    let w = left.min(10);
                    left -= w;
                    f64::from(w) - 0.5
                })
                .collect();
            let e = a12(&x, &y).unwrap();
            assert_eq!(e.value.to_bits(), (f64::from(wins) / 100.0).to_bits());
            e.magnitude
        };
        let want = [
            (55, Magnitude::Negligible),
            (56, Magnitude::Small),
            (63, Magnitude::Small),
            (64, Magnitude::Medium),
            (70, Magnitude::Medium),
            (71, Magnitude::Large),
            (100, Magnitude::Large),
            (45, Magnitude::Negligible),
            (44, Magnitude::Small), // 1 − A = 0.56
            (29, Magnitude::Large),
            (50, Magnitude::Negligible),
        ];
        for (wins, magnitude) in want {
            assert_eq!(label(wins), magnitude, "A = {wins}/100");
        }
    }

    #[test]
    fn labels() {
        let all = [
            Magnitude::Negligible,
            Magnitude::Small,
            Magnitude::Medium,
            Magnitude::Large,
        ];
        let shown: Vec<String> = all.iter().map(ToString::to_string).collect();
        assert_eq!(shown, ["negligible", "small", "medium", "large"]);
        assert!(all.iter().all(|m| m.label() == m.to_string()));
    }

    proptest! {
        #[test]
        fn swapping_the_samples_mirrors_a12(
            x in prop::collection::vec(0u8..10, 1..12), y in prop::collection::vec(0u8..10, 1..12),
        ) {
            let x: Vec<f64> = x.iter().map(|&v| f64::from(v)).collect();
            let y: Vec<f64> = y.iter().map(|&v| f64::from(v)).collect();
            let (a, b) = (a12(&x, &y).unwrap(), a12(&y, &x).unwrap());
            prop_assert!((a.value - (1.0 - b.value)).abs() < 1e-15);
            prop_assert_eq!(a.magnitude, b.magnitude);
            prop_assert!((0.0..=1.0).contains(&a.value));
            let gt = x.iter().flat_map(|p| y.iter().map(move |q| p > q)).filter(|&t| t).count();
            let eq = x.iter().flat_map(|p| y.iter().map(move |q| p.total_cmp(q).is_eq())).filter(|&t| t).count();
            let want = (gt as f64 + 0.5 * eq as f64) / (x.len() * y.len()) as f64;
            prop_assert!((a.value - want).abs() < 1e-15);
        }
    }
}
