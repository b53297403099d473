//! A cubic interpolating spline with MATLAB `spline(x, y)` semantics.
//!
//! The paper's authors built their paths with MATLAB's `spline`; the reproduction must agree with
//! it to rounding error, so this module follows MATLAB's `spline.m` step by step rather than a
//! textbook formulation (the result is the same function, but the same sequence of operations
//! keeps the rounding close as well):
//!
//! * 2 knots: the straight line (one linear piece);
//! * 3 knots: the single parabola through the three points, stored as **one** piece on
//!   `[t_0, t_2]` (MATLAB's special case: with three points the not-a-knot conditions make the
//!   two pieces one polynomial, and that polynomial is the parabola);
//! * 4 or more knots: not-a-knot end conditions: the slopes come from the tridiagonal system of
//!   `spline.m`, solved with the partial-pivoting elimination of LAPACK `dgtsv` (what MATLAB's
//!   sparse solver uses for a tridiagonal matrix), and the pieces from the cubic Hermite form of
//!   `pwch.m`.
//!
//! Evaluation follows `ppval`: the first piece also serves every `t` below the second break, the
//! last piece every `t` at or above the second-to-last break (so outside `[t_0, t_n]` the end
//! pieces extrapolate), and each piece is evaluated by Horner's rule in the local variable
//! `s = t - break_i`.

use crate::error::{SplineError, SplineErrorKind};
use crate::math::Real;

/// A piecewise cubic in MATLAB's pp-form (`unmkpp`): breaks `b_0 < … < b_m` and, for piece `i`,
/// coefficients `[c3, c2, c1, c0]` (highest power first, as MATLAB stores them) of
/// `c3·s³ + c2·s² + c1·s + c0` with `s = t − b_i`.
///
/// Lower-order pieces (the line for 2 knots, the parabola for 3) carry leading zeros: Horner's
/// rule then performs exactly MATLAB's operations, because `0·s + c = c` exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    breaks: Vec<Real>,
    coefs: Vec<[Real; 4]>,
}

impl CubicSpline {
    /// The not-a-knot cubic spline through `(knots[i], values[i])`, as MATLAB's
    /// `pp = spline(knots, values)`.
    ///
    /// # Errors
    /// Fewer than 2 knots, `knots.len() != values.len()`, a non-finite knot or value, knots not
    /// strictly increasing, or coefficients that overflow to infinity.
    pub fn new(knots: &[Real], values: &[Real]) -> Result<Self, SplineError> {
        validate(knots, values)?;
        let n = knots.len();
        let spline = match n {
            2 => {
                let slope = (values[1] - values[0]) / (knots[1] - knots[0]);
                Self {
                    breaks: knots.to_vec(),
                    coefs: vec![[0.0, 0.0, slope, values[0]]],
                }
            }
            3 => {
                // spline.m: y(:,3) = diff(divdif)/(x(3)-x(1)); y(:,2) = divdif(1) - y(:,3)*dx(1);
                // pp = mkpp(x([1 3]), y(:,[3 2 1])).
                let dx0 = knots[1] - knots[0];
                let dx1 = knots[2] - knots[1];
                let dd0 = (values[1] - values[0]) / dx0;
                let dd1 = (values[2] - values[1]) / dx1;
                let c2 = (dd1 - dd0) / (knots[2] - knots[0]);
                let c1 = dd0 - c2 * dx0;
                Self {
                    breaks: vec![knots[0], knots[2]],
                    coefs: vec![[0.0, c2, c1, values[0]]],
                }
            }
            _ => not_a_knot(knots, values)?,
        };
        if spline.coefs.iter().flatten().all(|c| c.is_finite()) {
            Ok(spline)
        } else {
            Err(SplineError::new(SplineErrorKind::Overflow))
        }
    }

    /// The breaks of the pp-form. Equal to the knots, except for 3 knots where MATLAB makes one
    /// parabola piece and the breaks are `[t_0, t_2]`.
    pub fn breaks(&self) -> &[Real] {
        &self.breaks
    }

    /// The pp-form coefficients, one `[c3, c2, c1, c0]` per piece (see the type's docs); what
    /// MATLAB's `unmkpp` returns, padded to order 4.
    pub fn coefs(&self) -> &[[Real; 4]] {
        &self.coefs
    }

    /// The piece that `ppval` uses for `t`, and `s = t − break`. NaN `t` gives piece 0 and NaN `s`
    /// (so NaN results, like MATLAB).
    #[inline]
    fn locate(&self, t: Real) -> (&[Real; 4], Real) {
        let m = self.coefs.len();
        // Interior breaks b_1..b_{m-1}: the piece index is how many of them are <= t.
        let i = self.breaks[1..m].partition_point(|&b| b <= t);
        (&self.coefs[i], t - self.breaks[i])
    }

    /// The spline's value at `t` (`ppval(pp, t)`); outside `[t_0, t_n]` the end pieces
    /// extrapolate.
    #[inline]
    pub fn value(&self, t: Real) -> Real {
        let (c, s) = self.locate(t);
        ((c[0] * s + c[1]) * s + c[2]) * s + c[3]
    }

    /// The first derivative at `t` (of the piece that [`value`](Self::value) uses).
    pub fn first_derivative(&self, t: Real) -> Real {
        let (c, s) = self.locate(t);
        (3.0 * c[0] * s + 2.0 * c[1]) * s + c[2]
    }

    /// The second derivative at `t` (of the piece that [`value`](Self::value) uses).
    pub fn second_derivative(&self, t: Real) -> Real {
        let (c, s) = self.locate(t);
        6.0 * c[0] * s + 2.0 * c[1]
    }

    /// The third derivative at `t`: constant on each piece; at a break, the right-hand piece's.
    pub fn third_derivative(&self, t: Real) -> Real {
        let (c, _) = self.locate(t);
        6.0 * c[0]
    }
}

fn validate(knots: &[Real], values: &[Real]) -> Result<(), SplineError> {
    use SplineErrorKind as K;
    let n = knots.len();
    if n != values.len() {
        return Err(SplineError::new(K::LengthMismatch {
            knots: n,
            values: values.len(),
        }));
    }
    if n < 2 {
        return Err(SplineError::new(K::TooFewKnots(n)));
    }
    if let Some(i) = knots.iter().position(|t| !t.is_finite()) {
        return Err(SplineError::new(K::NonFiniteKnot(i)));
    }
    if let Some(i) = values.iter().position(|y| !y.is_finite()) {
        return Err(SplineError::new(K::NonFiniteValue(i)));
    }
    if let Some(i) = (1..n).find(|&i| knots[i] <= knots[i - 1]) {
        return Err(SplineError::new(K::NotIncreasing(i)));
    }
    Ok(())
}

/// `spline.m` for n ≥ 4 with not-a-knot ends, then `pwch.m`.
fn not_a_knot(x: &[Real], y: &[Real]) -> Result<CubicSpline, SplineError> {
    let n = x.len();
    let dx: Vec<Real> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let divdif: Vec<Real> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / dx[i]).collect();

    // Right-hand side b (0-based translation of spline.m).
    let x31 = x[2] - x[0];
    let xn = x[n - 1] - x[n - 3];
    let mut b = vec![0.0; n];
    for i in 1..n - 1 {
        b[i] = 3.0 * (dx[i] * divdif[i - 1] + dx[i - 1] * divdif[i]);
    }
    b[0] = ((dx[0] + 2.0 * x31) * dx[1] * divdif[0] + dx[0] * dx[0] * divdif[1]) / x31;
    b[n - 1] = (dx[n - 2] * dx[n - 2] * divdif[n - 3]
        + (2.0 * xn + dx[n - 2]) * dx[n - 3] * divdif[n - 2])
        / xn;

    // spline.m solves s = b/c, i.e. c' s' = b'. Rows of c' (sub, diag, super):
    //   row 0:      [  -  , dx1            , x31    ]
    //   row i:      [ dx_i, 2(dx_{i-1}+dx_i), dx_{i-1} ]
    //   row n-1:    [ xn  , dx_{n-3}        ,   -    ]
    let mut sub = vec![0.0; n - 1];
    let mut diag = vec![0.0; n];
    let mut sup = vec![0.0; n - 1];
    diag[0] = dx[1];
    sup[0] = x31;
    for i in 1..n - 1 {
        sub[i - 1] = dx[i];
        diag[i] = 2.0 * (dx[i - 1] + dx[i]);
        sup[i] = dx[i - 1];
    }
    sub[n - 2] = xn;
    diag[n - 1] = dx[n - 3];
    solve_tridiagonal(&mut sub, &mut diag, &mut sup, &mut b)?;
    let s = b;

    // pwch.m: the cubic Hermite pieces.
    let coefs = (0..n - 1)
        .map(|i| {
            let dzzdx = (divdif[i] - s[i]) / dx[i];
            let dzdxdx = (s[i + 1] - divdif[i]) / dx[i];
            [(dzdxdx - dzzdx) / dx[i], 2.0 * dzzdx - dzdxdx, s[i], y[i]]
        })
        .collect();
    Ok(CubicSpline {
        breaks: x.to_vec(),
        coefs,
    })
}

/// Solves a tridiagonal system in place (the solution replaces `b`) by Gaussian elimination with
/// partial pivoting, transcribed from LAPACK `dgtsv`. The not-a-knot system's first and last rows
/// are not diagonally dominant, which is why a pivoting solver is used rather than the Thomas
/// algorithm. `sub` is overwritten with the fill-in of the second super-diagonal.
fn solve_tridiagonal(
    sub: &mut [Real],
    diag: &mut [Real],
    sup: &mut [Real],
    b: &mut [Real],
) -> Result<(), SplineError> {
    let n = diag.len();
    let singular = || SplineError::new(SplineErrorKind::Overflow);
    for i in 0..n - 1 {
        if diag[i].abs() >= sub[i].abs() {
            if diag[i] == 0.0 {
                return Err(singular());
            }
            let fact = sub[i] / diag[i];
            diag[i + 1] -= fact * sup[i];
            b[i + 1] -= fact * b[i];
            sub[i] = 0.0;
        } else {
            let fact = diag[i] / sub[i];
            diag[i] = sub[i];
            let temp = diag[i + 1];
            diag[i + 1] = sup[i] - fact * temp;
            if i + 2 < n {
                sub[i] = sup[i + 1];
                sup[i + 1] = -fact * sub[i];
            } else {
                sub[i] = 0.0;
            }
            sup[i] = temp;
            let temp = b[i];
            b[i] = b[i + 1];
            b[i + 1] = temp - fact * b[i + 1];
        }
    }
    if diag[n - 1] == 0.0 {
        return Err(singular());
    }
    b[n - 1] /= diag[n - 1];
    if n > 1 {
        b[n - 2] = (b[n - 2] - sup[n - 2] * b[n - 1]) / diag[n - 2];
    }
    for i in (0..n.saturating_sub(2)).rev() {
        b[i] = (b[i] - sup[i] * b[i + 1] - sub[i] * b[i + 2]) / diag[i];
    }
    Ok(())
}
