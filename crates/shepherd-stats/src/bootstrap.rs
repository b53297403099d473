//! Seeded percentile-bootstrap confidence interval of the mean.

use crate::descriptive::quantile_sorted;
use crate::error::{check_confidence, check_sample, StatsError, StatsErrorKind};
use crate::rng::IndexRng;
use crate::Interval;

/// The number of resamples of [`bootstrap_mean_ci`]: 10 000.
pub const DEFAULT_RESAMPLES: usize = 10_000;

/// The 95 % percentile-bootstrap confidence interval of the mean of `data`, from
/// [`DEFAULT_RESAMPLES`] resamples drawn with `seed`: [`bootstrap_mean_ci_with`]`(data,
/// DEFAULT_RESAMPLES, 0.95, seed)`.
///
/// # Errors
/// An empty sample or a non-finite value.
///
/// ```
/// let steps = [412.0, 388.0, 455.0, 401.0, 397.0, 430.0, 418.0, 392.0];
/// let ci = shepherd_stats::bootstrap_mean_ci(&steps, 2024)?;
/// assert!(ci.contains(411.625)); // the sample mean
/// assert!(ci.lower > 390.0 && ci.upper < 435.0);
/// // Same seed, same interval, bit for bit.
/// assert_eq!(ci, shepherd_stats::bootstrap_mean_ci(&steps, 2024)?);
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
pub fn bootstrap_mean_ci(data: &[f64], seed: u64) -> Result<Interval, StatsError> {
    bootstrap_mean_ci_with(data, DEFAULT_RESAMPLES, 0.95, seed)
}

/// The percentile-bootstrap confidence interval of the mean of `data` at `confidence`, from
/// `resamples` resamples drawn with `seed`.
///
/// Each resample draws `data.len()` indices uniformly with replacement and takes the mean of
/// those values (summed in draw order); the interval's ends are the `α/2` and `1 − α/2`
/// quantiles (`α = 1 − confidence`) of the resampled means by [`quantile`](crate::quantile)'s
/// rule (numpy's linear, type 7; the rule `scipy.stats.bootstrap(method='percentile')` uses).
///
/// **Bit-identical for a seed**, whatever the `rand` version: the indices come from
/// `rand_chacha::ChaCha8Rng` keyed by SplitMix64 of `seed`, read only through
/// `Rng::next_u64`, and mapped to `0..n` by Lemire's multiply-shift with rejection (the
/// crate README's Decisions; `reference/bootstrap_ref.py` reimplements it all in Python and
/// gives the same bits). A different number of resamples is a different stream of draws.
///
/// # Errors
/// An empty sample, a non-finite value, `resamples = 0`, or a `confidence` not strictly
/// between 0 and 1.
///
/// ```
/// use shepherd_stats::bootstrap_mean_ci_with;
///
/// let data = [1.0, 2.0, 3.0, 4.0, 5.0];
/// let ci = bootstrap_mean_ci_with(&data, 2_000, 0.90, 7)?;
/// assert!(ci.lower < 3.0 && 3.0 < ci.upper);
/// // Constant data: every resample has the same mean.
/// let flat = bootstrap_mean_ci_with(&[2.5; 6], 100, 0.95, 7)?;
/// assert_eq!((flat.lower, flat.upper), (2.5, 2.5));
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
pub fn bootstrap_mean_ci_with(
    data: &[f64],
    resamples: usize,
    confidence: f64,
    seed: u64,
) -> Result<Interval, StatsError> {
    check_sample(data, "sample")?;
    if resamples == 0 {
        return Err(StatsError::new(StatsErrorKind::NoResamples));
    }
    check_confidence(confidence)?;
    let mut rng = IndexRng::new(seed);
    let n = data.len();
    let mut means: Vec<f64> = (0..resamples)
        .map(|_| {
            let sum: f64 = (0..n).map(|_| data[rng.below(n as u64) as usize]).sum();
            sum / n as f64
        })
        .collect();
    means.sort_unstable_by(f64::total_cmp);
    let alpha = (1.0 - confidence) / 2.0;
    Ok(Interval {
        lower: quantile_sorted(&means, alpha),
        upper: quantile_sorted(&means, 1.0 - alpha),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const DATA: [f64; 8] = [12.0, 15.5, 9.25, 20.0, 11.0, 14.75, 18.0, 10.5];

    #[test]
    fn matches_the_independent_python_implementation_bit_for_bit() {
        // reference/bootstrap_ref.py (Python ChaCha8 + SplitMix64 + Lemire, numpy 2.4.6
        // np.quantile): bootstrap_mean_ci(DATA, resamples, confidence, seed).
        let cases = [
            (1000, 0.95, 1, 0x4026_af99_9999_999a, 0x4030_7866_6666_6666),
            (
                200,
                0.90,
                2024,
                0x4027_8f33_3333_3333,
                0x402f_d0cc_cccc_cccc,
            ),
        ];
        for (b, c, seed, lo, hi) in cases {
            let ci = bootstrap_mean_ci_with(&DATA, b, c, seed).unwrap();
            assert_eq!((ci.lower.to_bits(), ci.upper.to_bits()), (lo, hi), "{ci:?}");
        }
    }

    #[test]
    fn the_default_is_95_percent_and_10_000_resamples() {
        let a = bootstrap_mean_ci(&DATA, 3).unwrap();
        let b = bootstrap_mean_ci_with(&DATA, 10_000, 0.95, 3).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, bootstrap_mean_ci_with(&DATA, 10_000, 0.9, 3).unwrap());
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(
            bootstrap_mean_ci_with(&DATA, 0, 0.95, 1)
                .unwrap_err()
                .to_string(),
            "a bootstrap needs at least one resample, got 0"
        );
        assert!(bootstrap_mean_ci(&[], 1).is_err());
        assert!(bootstrap_mean_ci(&[1.0, f64::NAN], 1).is_err());
        assert!(bootstrap_mean_ci_with(&DATA, 10, 1.0, 1).is_err());
    }

    #[test]
    fn one_value_and_one_resample() {
        let ci = bootstrap_mean_ci_with(&[4.0], 5, 0.95, 9).unwrap();
        assert_eq!((ci.lower, ci.upper), (4.0, 4.0));
        let ci = bootstrap_mean_ci_with(&DATA, 1, 0.95, 9).unwrap();
        assert_eq!(ci.lower.to_bits(), ci.upper.to_bits());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn deterministic_for_a_seed_and_within_the_data(
            data in prop::collection::vec(-1e3f64..1e3, 1..20), seed: u64,
        ) {
            let a = bootstrap_mean_ci_with(&data, 200, 0.95, seed).unwrap();
            let b = bootstrap_mean_ci_with(&data, 200, 0.95, seed).unwrap();
            prop_assert_eq!(a.lower.to_bits(), b.lower.to_bits());
            prop_assert_eq!(a.upper.to_bits(), b.upper.to_bits());
            let min = data.iter().copied().fold(f64::INFINITY, f64::min);
            let max = data.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            prop_assert!(min - 1e-9 <= a.lower && a.lower <= a.upper && a.upper <= max + 1e-9);
        }
    }
}
