//! Integer and discrete variables: the grid of each non-continuous dimension and the rounding
//! onto it.
//!
//! Decisions:
//! - A component is rounded (half away from zero) to the nearest grid point `k·s` and then
//!   moved to the nearest grid point within the bounds; the grid's first and last points within
//!   `[lo, hi]` are computed once per run, so every rounded value lies within the bounds.
//! - Rounding is applied to each initial member (after the uniform draw, guesses included) and to
//!   each trial after mutation, crossover and the bound rule, i.e. before evaluation: the vector
//!   evaluated is the vector stored (population, archive, best). Continuous dimensions are never
//!   touched, so a problem with no discrete variable runs exactly as before, bit for bit.

use crate::error::ConfigErrorKind;
use crate::VariableKind;

/// The grid of one non-continuous dimension.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Grid {
    j: usize,
    step: f64,
    first: f64,
    last: f64,
}

/// The grids of every non-continuous dimension (empty when all are continuous).
pub(crate) fn grids(
    kinds: impl Iterator<Item = VariableKind>,
    lower: &[f64],
    upper: &[f64],
) -> Result<Vec<Grid>, ConfigErrorKind> {
    let mut out = Vec::new();
    for (j, kind) in kinds.enumerate() {
        let step = match kind {
            VariableKind::Continuous => continue,
            VariableKind::Integer => 1.0,
            VariableKind::Step(s) => s,
        };
        let bad = || ConfigErrorKind::Kind { j, step };
        if !(step.is_finite() && step > 0.0) {
            return Err(bad());
        }
        let (lo, hi) = (lower[j], upper[j]);
        let mut first = (lo / step).ceil();
        if first * step < lo {
            first += 1.0;
        }
        let mut last = (hi / step).floor();
        if last * step > hi {
            last -= 1.0;
        }
        // Beyond 2⁵² the multiples are no longer consecutive floats.
        if !(first <= last && first.abs() < 4.5e15 && last.abs() < 4.5e15) {
            return Err(bad());
        }
        out.push(Grid {
            j,
            step,
            first,
            last,
        });
    }
    Ok(out)
}

impl Grid {
    /// The dimension this grid belongs to.
    pub(crate) fn index(&self) -> usize {
        self.j
    }
}

/// Rounds every non-continuous component of `x` onto its grid.
#[inline]
pub(crate) fn snap(x: &mut [f64], grids: &[Grid]) {
    for g in grids {
        let v = x[g.j];
        let k = (v / g.step).round();
        // NaN (cannot happen after the bound rule, but stay safe) goes to the first point.
        let k = if k.is_nan() {
            g.first
        } else {
            k.clamp(g.first, g.last)
        };
        x[g.j] = k * g.step;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same(a: f64, b: f64) {
        assert_eq!(a.to_bits(), b.to_bits(), "{a} vs {b}");
    }

    #[test]
    fn integer_and_step_grids_round_within_the_bounds() {
        let kinds = [
            VariableKind::Integer,
            VariableKind::Continuous,
            VariableKind::Step(0.0625),
            VariableKind::Step(0.1),
        ];
        let lower = [-2.5, 0.0, 0.01, 0.05];
        let upper = [2.5, 1.0, 0.99, 0.95];
        let g = grids(kinds.into_iter(), &lower, &upper).unwrap();
        assert_eq!(g.len(), 3);
        let mut x = [2.49, 0.123, 0.0, 0.96];
        snap(&mut x, &g);
        same(x[0], 2.0);
        same(x[1], 0.123);
        same(x[2], 0.0625); // 0 is below the bound: the first point within
        assert!(x[3] <= 0.95 && (x[3] - 0.9).abs() < 1e-12);
        let mut x = [-2.5, 0.5, 0.5, 0.05];
        snap(&mut x, &g);
        same(x[0], -2.0); // −2.5 rounds to −3, outside: the first point −2
        same(x[2], 0.5);
        assert!(x[3] >= 0.05);
    }

    #[test]
    fn invalid_steps_and_empty_grids_are_errors() {
        for (kind, lo, hi) in [
            (VariableKind::Step(0.0), 0.0, 1.0),
            (VariableKind::Step(-1.0), 0.0, 1.0),
            (VariableKind::Step(f64::NAN), 0.0, 1.0),
            (VariableKind::Integer, 0.2, 0.8),
            (VariableKind::Step(0.5), 0.6, 0.9),
        ] {
            assert!(grids([kind].into_iter(), &[lo], &[hi]).is_err(), "{kind:?}");
        }
        assert!(grids([VariableKind::Integer].into_iter(), &[3.0], &[3.0]).is_ok());
    }
}
