//! Descriptive statistics: mean, sample standard deviation, quantiles (numpy's default rule).

use crate::error::{check_sample, StatsError, StatsErrorKind};

/// The usual summary of a sample: [`describe`]'s result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Descriptives {
    /// The number of values.
    pub n: usize,
    /// The arithmetic mean.
    pub mean: f64,
    /// The sample standard deviation (divisor n − 1, numpy's `std(ddof=1)`); `None` for a
    /// single value, where it is undefined.
    pub std: Option<f64>,
    /// The smallest value.
    pub min: f64,
    /// The first quartile, [`quantile`]`(data, 0.25)`.
    pub q1: f64,
    /// The median, [`quantile`]`(data, 0.5)`.
    pub median: f64,
    /// The third quartile, [`quantile`]`(data, 0.75)`.
    pub q3: f64,
    /// The largest value.
    pub max: f64,
}

impl Descriptives {
    /// The interquartile range `q3 − q1`.
    pub fn iqr(&self) -> f64 {
        self.q3 - self.q1
    }
}

/// Summarises a sample: n, mean, sample standard deviation, min, quartiles, median, max.
///
/// Quartiles and median use [`quantile`]'s rule (numpy's default, "linear", Hyndman & Fan
/// type 7). The mean is the plain left-to-right sum divided by n; the standard deviation is
/// computed in two passes (squared deviations from the mean).
///
/// # Errors
/// An empty sample or a non-finite value.
///
/// ```
/// let d = shepherd_stats::describe(&[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0])?;
/// assert_eq!((d.n, d.mean, d.median), (8, 3.875, 3.5));
/// assert_eq!((d.q1, d.q3, d.iqr()), (1.75, 5.25, 3.5));
/// assert!((d.std.unwrap() - 2.7484).abs() < 1e-4);
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
pub fn describe(data: &[f64]) -> Result<Descriptives, StatsError> {
    check_sample(data, "sample")?;
    let sorted = sorted(data);
    let n = data.len();
    let mean = mean_of(data);
    let std = (n > 1).then(|| {
        let ss: f64 = data.iter().map(|v| (v - mean) * (v - mean)).sum();
        (ss / (n - 1) as f64).sqrt()
    });
    Ok(Descriptives {
        n,
        mean,
        std,
        min: sorted[0],
        q1: quantile_sorted(&sorted, 0.25),
        median: quantile_sorted(&sorted, 0.5),
        q3: quantile_sorted(&sorted, 0.75),
        max: sorted[n - 1],
    })
}

/// The `p`-quantile of a sample, by numpy's default rule (`numpy.quantile(data, p)`,
/// `method='linear'`; Hyndman & Fan 1996 type 7, also R's default): with the values sorted
/// `x[0] ≤ … ≤ x[n−1]` and `h = (n − 1)·p`, the result is `x[⌊h⌋]` interpolated linearly
/// toward `x[⌊h⌋+1]` by `h − ⌊h⌋`, written as numpy writes it (from the upper value when the
/// fraction is ≥ ½), so `p = 0` and `p = 1` give the minimum and maximum exactly.
///
/// # Errors
/// An empty sample, a non-finite value, or `p` outside [0, 1].
///
/// ```
/// let q = shepherd_stats::quantile(&[10.0, 20.0, 30.0, 40.0], 0.5)?;
/// assert_eq!(q, 25.0);
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
pub fn quantile(data: &[f64], p: f64) -> Result<f64, StatsError> {
    check_sample(data, "sample")?;
    if !(0.0..=1.0).contains(&p) {
        return Err(StatsError::new(StatsErrorKind::Probability(p)));
    }
    Ok(quantile_sorted(&sorted(data), p))
}

/// The mean of a non-empty slice, summed left to right.
pub(crate) fn mean_of(data: &[f64]) -> f64 {
    data.iter().sum::<f64>() / data.len() as f64
}

fn sorted(data: &[f64]) -> Vec<f64> {
    let mut v = data.to_vec();
    v.sort_unstable_by(f64::total_cmp);
    v
}

/// Type-7 quantile of a non-empty sorted slice, `p` in [0, 1].
pub(crate) fn quantile_sorted(sorted: &[f64], p: f64) -> f64 {
    let last = sorted.len() - 1;
    let h = last as f64 * p;
    let lo = (h.floor() as usize).min(last);
    let hi = (lo + 1).min(last);
    let g = h - lo as f64;
    let (a, b) = (sorted[lo], sorted[hi]);
    // numpy's `_lerp`: from the nearer end, so the result is monotone and exact at the ends.
    if g >= 0.5 {
        b - (b - a) * (1.0 - g)
    } else {
        a + (b - a) * g
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The data, its mean, std and quartiles.
    type Case<'a> = (&'a [f64], f64, Option<f64>, [f64; 3]);

    fn close(got: f64, want: f64) -> bool {
        (got - want).abs() <= 1e-12 * want.abs().max(1.0)
    }

    #[test]
    fn matches_numpy() {
        // numpy 2.4.6: a.mean(), a.std(ddof=1), np.quantile(a, [0.25, 0.5, 0.75])
        let cases: [Case; 5] = [
            (
                &[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0],
                3.875,
                Some(2.748376143938713),
                [1.75, 3.5, 5.25],
            ),
            (&[2.5], 2.5, None, [2.5, 2.5, 2.5]),
            (
                &[10.0, 20.0],
                15.0,
                Some(7.0710678118654755),
                [12.5, 15.0, 17.5],
            ),
            (
                &[0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1],
                0.6,
                Some(0.33166247903554),
                [0.35, 0.6, 0.8500000000000001],
            ),
            (
                &[-5.0, 7.25, 3.5, 3.5, 100.0, -0.125, 42.0],
                21.589285714285715,
                Some(37.866866170458685),
                [1.6875, 3.5, 24.625],
            ),
        ];
        for (data, mean, std, [q1, median, q3]) in cases {
            let d = describe(data).unwrap();
            assert_eq!(d.n, data.len());
            assert!(close(d.mean, mean), "{data:?}: mean {}", d.mean);
            match (d.std, std) {
                (Some(got), Some(want)) => assert!(close(got, want), "{data:?}: std {got}"),
                (None, None) => {}
                other => panic!("{data:?}: std {other:?}"),
            }
            assert!(
                close(d.q1, q1) && close(d.median, median) && close(d.q3, q3),
                "{d:?}"
            );
            assert!(close(d.iqr(), q3 - q1));
        }
        // numpy 2.4.6: np.quantile([3, 1, 4, 1, 5, 9, 2, 6], p) for p = 0, 0.1, 0.33, 0.9, 1
        let a = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0];
        for (p, want) in [
            (0.0, 1.0),
            (0.1, 1.0),
            (0.33, 2.31),
            (0.9, 6.8999999999999995),
            (1.0, 9.0),
        ] {
            let got = quantile(&a, p).unwrap();
            assert!(close(got, want), "p = {p}: {got}");
        }
    }

    #[test]
    fn min_max_and_numpy_rounding_are_exact() {
        let d = describe(&[4.0, -2.0, 8.0]).unwrap();
        assert_eq!((d.min, d.max), (-2.0, 8.0));
        // numpy's lerp from the upper end, bit for bit: numpy 2.4.6 np.quantile(a, p) gives
        // 0.37000000000000005 for p = 0.27 and 0.87 for p = 0.77, where the lower-end form
        // a[lo] + (a[hi] − a[lo])·g gives 0.37 and 0.8700000000000001.
        let a = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1];
        let q = quantile(&a, 0.27).unwrap();
        assert_eq!(q.to_bits(), 0.37000000000000005f64.to_bits());
        let q = quantile(&a, 0.77).unwrap();
        assert_eq!(q.to_bits(), 0.87f64.to_bits());
        let d = describe(&[2.5, 2.5, 2.5]).unwrap();
        assert_eq!(d.std, Some(0.0));
    }

    #[test]
    fn rejects_empty_non_finite_and_bad_probabilities() {
        assert_eq!(
            describe(&[]).unwrap_err().to_string(),
            "the sample is empty"
        );
        assert!(describe(&[1.0, f64::INFINITY]).is_err());
        assert!(quantile(&[1.0], -0.1).is_err());
        assert!(quantile(&[1.0], 1.1).is_err());
        assert_eq!(
            quantile(&[1.0], f64::NAN).unwrap_err().to_string(),
            "quantile probability NaN is not in [0, 1]"
        );
        assert!(quantile(&[], 0.5).is_err());
    }

    proptest! {
        #[test]
        fn quantiles_are_ordered_and_within_the_range(
            data in prop::collection::vec(-1e6f64..1e6, 1..60), p in 0.0f64..=1.0, q in 0.0f64..=1.0,
        ) {
            let d = describe(&data).unwrap();
            prop_assert!(d.min <= d.q1 && d.q1 <= d.median && d.median <= d.q3 && d.q3 <= d.max);
            let (lo, hi) = if p <= q { (p, q) } else { (q, p) };
            let (a, b) = (quantile(&data, lo).unwrap(), quantile(&data, hi).unwrap());
            prop_assert!(d.min <= a && a <= b && b <= d.max);
            prop_assert!(d.min <= d.mean + 1e-9 && d.mean <= d.max + 1e-9);
            prop_assert!(d.std.map_or(data.len() == 1, |s| s >= 0.0));
        }

        #[test]
        fn shifting_the_data_shifts_mean_and_quantiles(
            data in prop::collection::vec(-1e3f64..1e3, 2..40), c in -1e3f64..1e3,
        ) {
            let shifted: Vec<f64> = data.iter().map(|v| v + c).collect();
            let (d, s) = (describe(&data).unwrap(), describe(&shifted).unwrap());
            prop_assert!((s.mean - d.mean - c).abs() < 1e-9);
            prop_assert!((s.median - d.median - c).abs() < 1e-9);
            prop_assert!((s.std.unwrap() - d.std.unwrap()).abs() < 1e-9);
        }
    }
}
