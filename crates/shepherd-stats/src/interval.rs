//! A closed interval of real numbers: the result of every confidence-interval function.

/// A closed interval `[lower, upper]` with `lower ≤ upper`, both finite.
///
/// ```
/// let ci = shepherd_stats::wilson_95(3, 10)?;
/// assert!(ci.contains(0.3));
/// assert!(ci.width() > 0.0);
/// # Ok::<(), shepherd_stats::StatsError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// The lower bound.
    pub lower: f64,
    /// The upper bound.
    pub upper: f64,
}

impl Interval {
    /// Whether `x` lies in the closed interval.
    pub fn contains(&self, x: f64) -> bool {
        self.lower <= x && x <= self.upper
    }

    /// `upper − lower`.
    pub fn width(&self) -> f64 {
        self.upper - self.lower
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contains_is_closed_and_width_is_the_difference() {
        let i = Interval {
            lower: 1.0,
            upper: 3.5,
        };
        assert!(i.contains(1.0) && i.contains(3.5) && i.contains(2.0));
        assert!(!i.contains(0.999) && !i.contains(3.501) && !i.contains(f64::NAN));
        assert_eq!(i.width().to_bits(), 2.5f64.to_bits());
    }
}
