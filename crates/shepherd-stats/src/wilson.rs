//! The Wilson score interval of a binomial proportion.

use crate::error::{check_confidence, StatsError, StatsErrorKind};
use crate::normal::two_sided_z;
use crate::Interval;

/// The Wilson score interval for `successes` out of `n` trials at the given `confidence`
/// (e.g. 0.95): with p̂ = successes / n and z the two-sided normal critical value,
///
/// `(p̂ + z²/2n ± z·√(p̂(1−p̂)/n + z²/4n²)) / (1 + z²/n)`,
///
/// clamped to [0, 1] against rounding (so 0 successes give a lower bound of exactly 0 and n
/// successes an upper bound of exactly 1). The same as statsmodels'
/// `proportion_confint(successes, n, alpha=1-confidence, method='wilson')`.
///
/// # Errors
/// `n = 0` (no proportion to estimate: an error, never a NaN), `successes > n`, or a
/// `confidence` not strictly between 0 and 1.
///
/// ```
/// use shepherd_stats::wilson;
///
/// // 17 successful runs out of 20, 90 % interval.
/// let ci = wilson(17, 20, 0.90)?;
/// assert!(ci.lower > 0.67 && ci.upper < 0.95 && ci.contains(0.85));
/// assert!(wilson(0, 0, 0.90).is_err());
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
pub fn wilson(successes: u64, n: u64, confidence: f64) -> Result<Interval, StatsError> {
    if n == 0 {
        return Err(StatsError::new(StatsErrorKind::NoTrials));
    }
    if successes > n {
        return Err(StatsError::new(StatsErrorKind::TooManySuccesses {
            successes,
            n,
        }));
    }
    check_confidence(confidence)?;
    let z = two_sided_z(confidence);
    let nf = n as f64;
    let p = successes as f64 / nf;
    let z2 = z * z;
    let denom = 1.0 + z2 / nf;
    let center = (p + z2 / (2.0 * nf)) / denom;
    let half = z * (p * (1.0 - p) / nf + z2 / (4.0 * nf * nf)).sqrt() / denom;
    Ok(Interval {
        lower: (center - half).clamp(0.0, 1.0),
        upper: (center + half).clamp(0.0, 1.0),
    })
}

/// [`wilson`] at 95 % confidence.
///
/// ```
/// let ci = shepherd_stats::wilson_95(3, 10)?;
/// assert!((ci.lower - 0.1078).abs() < 1e-4 && (ci.upper - 0.6032).abs() < 1e-4);
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
///
/// # Errors
/// As [`wilson`]: `n = 0` or `successes > n`.
pub fn wilson_95(successes: u64, n: u64) -> Result<Interval, StatsError> {
    wilson(successes, n, 0.95)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn close(got: f64, want: f64) -> bool {
        (got - want).abs() <= 1e-13
    }

    #[test]
    fn matches_statsmodels() {
        // statsmodels 0.15.0 (scipy 1.17.1):
        // statsmodels.stats.proportion.proportion_confint(k, n, alpha=1-c, method='wilson')
        let cases = [
            (0, 10, 0.95, 0.0, 0.27753279986288926),
            (3, 10, 0.95, 0.10779126740630104, 0.6032218525388546),
            (10, 10, 0.95, 0.7224672001371106, 1.0),
            (1, 1, 0.95, 0.2065493143772374, 1.0),
            (17, 50, 0.95, 0.22436949222500085, 0.47846173949767395),
            (7, 20, 0.90, 0.202260040056761, 0.5334873111515284),
            (999, 1000, 0.99, 0.9915394337800183, 0.9998825836463816),
        ];
        for (k, n, c, lo, hi) in cases {
            let ci = wilson(k, n, c).unwrap();
            assert!(
                close(ci.lower, lo) && close(ci.upper, hi),
                "{k}/{n} at {c}: {ci:?}"
            );
        }
    }

    #[test]
    fn the_ends_are_exact() {
        assert_eq!(wilson_95(0, 7).unwrap().lower.to_bits(), 0.0f64.to_bits());
        assert_eq!(wilson_95(7, 7).unwrap().upper.to_bits(), 1.0f64.to_bits());
    }

    #[test]
    fn rejects_what_it_cannot_estimate() {
        assert_eq!(
            wilson_95(0, 0).unwrap_err().to_string(),
            "a proportion needs at least one trial, got n = 0"
        );
        assert_eq!(
            wilson_95(4, 3).unwrap_err().to_string(),
            "4 successes out of 3 trials: successes cannot exceed trials"
        );
        assert!(wilson(1, 3, 1.0).is_err());
        assert!(wilson(1, 3, f64::NAN).is_err());
    }

    #[test]
    fn a_higher_confidence_gives_a_wider_interval() {
        let narrow = wilson(5, 20, 0.8).unwrap();
        let wide = wilson(5, 20, 0.99).unwrap();
        assert!(wide.lower < narrow.lower && wide.upper > narrow.upper);
    }

    proptest! {
        #[test]
        fn contains_the_estimate_and_lies_in_the_unit_interval(
            n in 1u64..100_000, frac in 0.0f64..=1.0, c in 0.5f64..0.999,
        ) {
            let k = ((n as f64) * frac).floor() as u64;
            let ci = wilson(k, n, c).unwrap();
            let p = k as f64 / n as f64;
            prop_assert!(0.0 <= ci.lower && ci.lower <= ci.upper && ci.upper <= 1.0, "{ci:?}");
            prop_assert!(ci.lower <= p + 1e-15 && p <= ci.upper + 1e-15, "{p} {ci:?}");
        }

        #[test]
        fn is_symmetric_under_swapping_successes_and_failures(n in 1u64..10_000, frac in 0.0f64..=1.0) {
            let k = ((n as f64) * frac).floor() as u64;
            let a = wilson_95(k, n).unwrap();
            let b = wilson_95(n - k, n).unwrap();
            prop_assert!((a.lower - (1.0 - b.upper)).abs() < 1e-12);
            prop_assert!((a.upper - (1.0 - b.lower)).abs() < 1e-12);
        }
    }
}
