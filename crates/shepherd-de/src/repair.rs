//! The gradient-based repair ("gradient-based mutation") of Takahama & Sakai's εDEg.
//!
//! T. Takahama and S. Sakai, "Constrained optimization by the ε constrained differential
//! evolution with gradient-based mutation and feasible elites", IEEE CEC 2006, pp. 1–8 (the
//! winner of the CEC 2006 special session on constrained real-parameter optimization). An
//! infeasible trial is moved towards the feasible region by Newton steps on its violated
//! constraints, `x ← x − ∇C(x)⁺ ΔC(x)`, with `C` the vector of constraint values, `ΔC` their
//! violations and `∇C⁺` the Moore–Penrose pseudo-inverse of the Jacobian, which is
//! approximated by forward differences.
//!
//! The decisions are documented on [`GradientRepair`].

use crate::kind::Grid;
use crate::selection::rank_key;
use crate::strategy::clamp;
use crate::{ConstraintValues, Evaluation, Problem};

/// The gradient-based repair of εDEg (Takahama & Sakai, CEC 2006), opt-in with
/// [`DeBuilder::gradient_repair`](crate::DeBuilder::gradient_repair).
///
/// Each generation, after its trials are evaluated, every infeasible trial is repaired with
/// probability `rate`: up to `iterations` Newton steps `x ← x − ∇C(x)⁺ ΔC(x)` on its violated
/// constraints, the Jacobian by forward differences of [`Problem::constraint_values`]; the
/// repaired point replaces the trial if it is at least as good under the feasibility rules.
/// Every call of the problem counts against the budget: `d + 1` evaluations per step plus one
/// for the repaired point. A problem that does not implement
/// [`Problem::constraint_values`] is unaffected (the run is bit-identical to one without the
/// repair).
///
/// # What the paper leaves open (decided here)
/// - **When.** After a generation's trials are evaluated, every valid infeasible trial
///   (violation > 0) is repaired with probability `rate` (one uniform draw per such trial,
///   serially in population order, so parallel evaluation stays bit-identical), under Deb's
///   rules as under ε ([`ConstraintHandling`](crate::ConstraintHandling)). With the repair on,
///   trials are evaluated in full ([`Problem::evaluate_against`] is bypassed: the repair needs
///   the true violation). One call of [`Problem::constraint_values`] at the first initial member
///   (counted) tells whether the problem provides the values.
/// - **Rate and iterations.** [`GradientRepair::standard`] (rate 0.2, 3 steps) is this crate's
///   choice, measured with the jSO preset on CEC 2006 (README "Benchmarks"); the paper's own
///   settings were not available to the implementer and are not claimed. The paper's *feasible
///   elites* (an archive of the most feasible points) are not implemented.
/// - **Which constraints.** The rows of `C` are the violated inequalities (gᵢ > 0, with
///   ΔC = gᵢ) and *every* equality (ΔC = hⱼ, so that a step aims at hⱼ = 0 and does not
///   push an equality that holds out of its tolerance). Satisfied inequalities are left out; a
///   step that violates one is corrected by the next iteration.
/// - **Pseudo-inverse.** Each row of the Jacobian (and its ΔC) is divided by the row's norm
///   (rows with a zero or non-finite gradient are dropped: no step can fix them); then, with
///   `m` rows and `d` variables, `∇C⁺ΔC = Jᵀ(JJᵀ + λI)⁻¹ΔC` when `m ≤ d` (the minimum-norm
///   step) and `(JᵀJ + λI)⁻¹JᵀΔC` otherwise (least squares), λ = 10⁻¹², solved by Gaussian
///   elimination with partial pivoting. The scaling makes every constraint count alike
///   whatever its unit; the tiny λ keeps rank-deficient systems solvable.
/// - **Finite differences.** Forward differences with step `√ε_mach · max(|xⱼ|, 1)`, backward
///   when the forward point would leave the bounds (then the bound farther from `xⱼ` if neither
///   fits). Variables with equal bounds or a discrete [`VariableKind`](crate::VariableKind) are
///   not differentiated and not moved (no evaluation is spent on them).
/// - **Budget.** Every call of [`Problem::constraint_values`] counts as one evaluation (the
///   point itself, then one per differentiated variable: `d + 1` per iteration) and the
///   repaired point's final [`Problem::evaluate`] (called per point, not through the batch
///   hook) counts as one. An iteration starts only if
///   its `d + 1` calls and the final evaluation fit in what is left of the budget, so a run
///   never exceeds its evaluation limit.
/// - **Iterations.** At most `iterations` Newton steps; the repair stops earlier when the
///   constraint values say the point is feasible, when a value or a step is not finite, or when
///   no row is left. Each step's point is clamped to the bounds.
/// - **The result.** The repaired point replaces the trial only if it is at least as good
///   under the feasibility rules ([`feasibility_cmp`](crate::feasibility_cmp)); otherwise the
///   trial is kept as it was (the paper replaces it unconditionally; a Newton step can
///   overshoot).
///
/// ```
/// use shepherd_de::{ConstraintValues, De, Evaluation, GradientRepair, Problem};
///
/// /// Minimise x₀² + x₁² subject to x₀ + x₁ = 1 (held within 1e-4): optimum 0.5 at (½, ½).
/// struct Line;
///
/// impl Problem for Line {
///     type Error = std::convert::Infallible;
///     fn dimension(&self) -> usize { 2 }
///     fn bounds(&self, _j: usize) -> (f64, f64) { (-5.0, 5.0) }
///     fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
///         let h = x[0] + x[1] - 1.0;
///         Ok(Evaluation { objective: x[0] * x[0] + x[1] * x[1], violation: (h.abs() - 1e-4).max(0.0) })
///     }
///     fn constraint_values(&self, x: &[f64], out: &mut ConstraintValues)
///         -> Option<Result<(), Self::Error>> {
///         out.equalities.push(x[0] + x[1] - 1.0);
///         out.equality_tolerance = 1e-4;
///         Some(Ok(()))
///     }
/// }
///
/// let de = De::builder()
///     .max_evaluations(20_000)
///     .gradient_repair(GradientRepair::standard())
///     .build()?;
/// let s = de.solve(&Line, 1)?;
/// assert!(s.is_feasible() && (s.objective - 0.5).abs() < 1e-3, "{s:?}");
/// assert!(s.evaluations <= 20_000);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GradientRepair {
    /// Probability that an infeasible trial is repaired, in (0, 1].
    pub rate: f64,
    /// The most Newton steps per repair, in `1..=`[`GradientRepair::MAX_ITERATIONS`].
    pub iterations: usize,
}

impl GradientRepair {
    /// The largest accepted number of Newton steps per repair.
    pub const MAX_ITERATIONS: usize = 100;

    /// The crate's setting: `rate` = 0.2, `iterations` = 3 (measured on CEC 2006 with the jSO
    /// preset, README "Benchmarks").
    pub const fn standard() -> Self {
        Self {
            rate: 0.2,
            iterations: 3,
        }
    }
}

/// The buffers of the repair, allocated once per run.
#[derive(Debug, Default)]
pub(crate) struct Workspace {
    pub(crate) cv: ConstraintValues,
    /// ΔC of the selected rows at the current point.
    delta: Vec<f64>,
    /// Indices of the selected rows into `inequalities ++ equalities`.
    rows: Vec<usize>,
    /// The Jacobian of the selected rows, row-major `rows.len() × d`.
    jac: Vec<f64>,
    /// The perturbed point.
    xp: Vec<f64>,
    /// The system matrix and right-hand side (solved in place).
    a: Vec<f64>,
    rhs: Vec<f64>,
    /// Whether each variable is differentiated (continuous, lower < upper).
    movable: Vec<bool>,
    /// The trial before the repair.
    original: Vec<f64>,
}

impl Workspace {
    pub(crate) fn new(lower: &[f64], upper: &[f64], grids: &[Grid]) -> Self {
        let mut movable: Vec<bool> = lower.iter().zip(upper).map(|(l, u)| l < u).collect();
        for g in grids {
            movable[g.index()] = false;
        }
        Self {
            movable,
            ..Self::default()
        }
    }

    fn movable_count(&self) -> usize {
        self.movable.iter().filter(|&&m| m).count()
    }
}

/// The value of constraint `r` of `inequalities ++ equalities`.
fn value(cv: &ConstraintValues, r: usize) -> f64 {
    let m = cv.inequalities.len();
    if r < m {
        cv.inequalities[r]
    } else {
        cv.equalities[r - m]
    }
}

/// Repairs trial `x` (evaluated as `trial`) in place with at most `iterations` Newton steps and
/// at most `avail` evaluations. Returns the evaluations used and the trial's new evaluation
/// (`None`: `x` and its evaluation are unchanged).
#[allow(clippy::too_many_arguments)]
pub(crate) fn repair<P: Problem + ?Sized>(
    problem: &P,
    x: &mut [f64],
    trial: &Evaluation,
    lower: &[f64],
    upper: &[f64],
    iterations: usize,
    avail: usize,
    ws: &mut Workspace,
) -> Result<(usize, Option<Evaluation>), P::Error> {
    let d = x.len();
    let per_step = ws.movable_count() + 1;
    let mut used = 0usize;
    let mut moved = false;
    ws.original.clear();
    ws.original.extend_from_slice(x);
    for _ in 0..iterations {
        // This step's calls and the final evaluation must fit.
        if avail.saturating_sub(used) < per_step + 1 {
            break;
        }
        ws.cv.clear();
        match problem.constraint_values(x, &mut ws.cv) {
            None => break,
            Some(r) => r?,
        }
        used += 1;
        let (m, p) = (ws.cv.inequalities.len(), ws.cv.equalities.len());
        let tol = ws.cv.equality_tolerance;
        ws.rows.clear();
        ws.delta.clear();
        let mut violated = false;
        let mut finite = true;
        for r in 0..m + p {
            let c = value(&ws.cv, r);
            finite &= c.is_finite();
            if r < m {
                if c > 0.0 {
                    violated = true;
                    ws.rows.push(r);
                    ws.delta.push(c);
                }
            } else {
                violated |= c.abs() > tol;
                ws.rows.push(r);
                ws.delta.push(c);
            }
        }
        if !finite || !violated {
            break;
        }
        // The Jacobian of the selected rows by finite differences.
        let k = ws.rows.len();
        ws.jac.clear();
        ws.jac.resize(k * d, 0.0);
        ws.xp.clear();
        ws.xp.extend_from_slice(x);
        for j in 0..d {
            if !ws.movable[j] {
                continue;
            }
            let xj = x[j];
            let h = f64::EPSILON.sqrt() * xj.abs().max(1.0);
            let xp = if xj + h <= upper[j] {
                xj + h
            } else if xj - h >= lower[j] {
                xj - h
            } else if upper[j] - xj >= xj - lower[j] {
                upper[j]
            } else {
                lower[j]
            };
            let dx = xp - xj;
            ws.xp[j] = xp;
            let mut cv = std::mem::take(&mut ws.cv);
            cv.clear();
            let res = problem.constraint_values(&ws.xp, &mut cv);
            ws.xp[j] = xj;
            let consistent = match res {
                None => false,
                Some(r) => {
                    r?;
                    used += 1;
                    cv.inequalities.len() == m && cv.equalities.len() == p
                }
            };
            if !consistent {
                ws.cv = cv;
                return finish(problem, x, trial, moved, used, ws);
            }
            if dx != 0.0 {
                for (row, &r) in ws.rows.iter().enumerate() {
                    // The base values are recomputed from ΔC (the selected rows' values).
                    ws.jac[row * d + j] = (value(&cv, r) - ws.delta[row]) / dx;
                }
            }
            ws.cv = cv;
        }
        if !newton_step(ws, d) {
            break;
        }
        // ws.rhs holds the step.
        let mut ok = true;
        for (xj, s) in x.iter().zip(&ws.rhs) {
            ok &= (xj - s).is_finite();
        }
        if !ok {
            break;
        }
        for (j, xj) in x.iter_mut().enumerate() {
            *xj = clamp(*xj - ws.rhs[j], lower[j], upper[j]);
        }
        moved = true;
    }
    finish(problem, x, trial, moved, used, ws)
}

/// Evaluates the repaired point (if it moved) and keeps it if it is at least as good as the
/// trial under the feasibility rules; otherwise restores the trial.
fn finish<P: Problem + ?Sized>(
    problem: &P,
    x: &mut [f64],
    trial: &Evaluation,
    moved: bool,
    used: usize,
    ws: &Workspace,
) -> Result<(usize, Option<Evaluation>), P::Error> {
    if !moved {
        x.copy_from_slice(&ws.original);
        return Ok((used, None));
    }
    let e = problem.evaluate(x)?;
    if rank_key(&e) <= rank_key(trial) {
        Ok((used + 1, Some(e)))
    } else {
        x.copy_from_slice(&ws.original);
        Ok((used + 1, None))
    }
}

/// Solves for the Newton step `∇C⁺ΔC` of the workspace's Jacobian and ΔC into `ws.rhs`
/// (length `d`); `false` when there is no usable row or the system is singular.
fn newton_step(ws: &mut Workspace, d: usize) -> bool {
    const LAMBDA: f64 = 1e-12;
    // Normalise the rows, dropping those with a zero or non-finite gradient (in place).
    let mut kept = 0;
    for row in 0..ws.rows.len() {
        let r = &ws.jac[row * d..(row + 1) * d];
        let norm = r.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            continue;
        }
        for j in 0..d {
            ws.jac[kept * d + j] = ws.jac[row * d + j] / norm;
        }
        ws.delta[kept] = ws.delta[row] / norm;
        kept += 1;
    }
    if kept == 0 {
        return false;
    }
    let (jac, delta) = (&ws.jac[..kept * d], &ws.delta[..kept]);
    if kept <= d {
        // y = (JJᵀ + λI)⁻¹ ΔC, step = Jᵀ y.
        let n = kept;
        ws.a.clear();
        ws.a.resize(n * n, 0.0);
        for i in 0..n {
            for k in 0..=i {
                let v: f64 = (0..d).map(|j| jac[i * d + j] * jac[k * d + j]).sum();
                ws.a[i * n + k] = v;
                ws.a[k * n + i] = v;
            }
            ws.a[i * n + i] += LAMBDA;
        }
        let mut y = delta.to_vec();
        if !solve(&mut ws.a, &mut y, n) {
            return false;
        }
        ws.rhs.clear();
        ws.rhs
            .extend((0..d).map(|j| (0..n).map(|i| jac[i * d + j] * y[i]).sum::<f64>()));
    } else {
        // step = (JᵀJ + λI)⁻¹ Jᵀ ΔC.
        ws.a.clear();
        ws.a.resize(d * d, 0.0);
        for a in 0..d {
            for b in 0..=a {
                let v: f64 = (0..kept).map(|i| jac[i * d + a] * jac[i * d + b]).sum();
                ws.a[a * d + b] = v;
                ws.a[b * d + a] = v;
            }
            ws.a[a * d + a] += LAMBDA;
        }
        ws.rhs.clear();
        ws.rhs
            .extend((0..d).map(|j| (0..kept).map(|i| jac[i * d + j] * delta[i]).sum::<f64>()));
        let mut rhs = std::mem::take(&mut ws.rhs);
        let ok = solve(&mut ws.a, &mut rhs, d);
        ws.rhs = rhs;
        if !ok {
            return false;
        }
    }
    true
}

/// Solves `a · x = b` (`n × n`, row-major) in place by Gaussian elimination with partial
/// pivoting; `b` becomes `x`. `false` if a pivot is zero or not finite.
fn solve(a: &mut [f64], b: &mut [f64], n: usize) -> bool {
    for c in 0..n {
        let mut piv = c;
        for r in c + 1..n {
            if a[r * n + c].abs() > a[piv * n + c].abs() {
                piv = r;
            }
        }
        let pv = a[piv * n + c];
        if !(pv.is_finite() && pv != 0.0) {
            return false;
        }
        if piv != c {
            for j in 0..n {
                a.swap(c * n + j, piv * n + j);
            }
            b.swap(c, piv);
        }
        for r in c + 1..n {
            let f = a[r * n + c] / pv;
            if f != 0.0 {
                for j in c..n {
                    a[r * n + j] -= f * a[c * n + j];
                }
                b[r] -= f * b[c];
            }
        }
    }
    for c in (0..n).rev() {
        let mut s = b[c];
        for j in c + 1..n {
            s -= a[c * n + j] * b[j];
        }
        b[c] = s / a[c * n + c];
    }
    b.iter().all(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;
    use std::convert::Infallible;

    /// A linear equality a·x = b and, optionally, a linear inequality; counts its calls.
    struct Linear {
        a: Vec<f64>,
        b: f64,
        ineq: Option<(Vec<f64>, f64)>,
        calls: Cell<usize>,
    }

    impl Problem for Linear {
        type Error = Infallible;
        fn dimension(&self) -> usize {
            self.a.len()
        }
        fn bounds(&self, _j: usize) -> (f64, f64) {
            (-10.0, 10.0)
        }
        fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Infallible> {
            self.calls.set(self.calls.get() + 1);
            let mut cv = ConstraintValues::default();
            self.fill(x, &mut cv);
            let v = cv.inequalities.iter().map(|g| g.max(0.0)).sum::<f64>()
                + cv.equalities
                    .iter()
                    .map(|h| (h.abs() - 1e-4).max(0.0))
                    .sum::<f64>();
            Ok(Evaluation {
                objective: x.iter().sum(),
                violation: v,
            })
        }
        fn constraint_values(
            &self,
            x: &[f64],
            out: &mut ConstraintValues,
        ) -> Option<Result<(), Infallible>> {
            self.calls.set(self.calls.get() + 1);
            self.fill(x, out);
            Some(Ok(()))
        }
    }

    impl Linear {
        fn fill(&self, x: &[f64], out: &mut ConstraintValues) {
            if let Some((c, e)) = &self.ineq {
                out.inequalities
                    .push(c.iter().zip(x).map(|(c, x)| c * x).sum::<f64>() - e);
            }
            out.equalities
                .push(self.a.iter().zip(x).map(|(a, x)| a * x).sum::<f64>() - self.b);
            out.equality_tolerance = 1e-4;
        }
    }

    fn ws(d: usize) -> Workspace {
        Workspace::new(&vec![-10.0; d], &vec![10.0; d], &[])
    }

    #[test]
    fn one_newton_step_satisfies_a_linear_equality() {
        let p = Linear {
            a: vec![1.0, 2.0, -3.0],
            b: 4.0,
            ineq: None,
            calls: Cell::new(0),
        };
        let mut x = vec![0.5, -1.0, 2.0];
        let trial = p.evaluate(&x).unwrap();
        p.calls.set(0);
        assert!(!trial.is_feasible());
        let (lo, hi) = (vec![-10.0; 3], vec![10.0; 3]);
        let mut w = ws(3);
        let (used, e) = repair(&p, &mut x, &trial, &lo, &hi, 1, usize::MAX, &mut w).unwrap();
        let e = e.expect("repaired");
        let h: f64 = p.a.iter().zip(&x).map(|(a, x)| a * x).sum::<f64>() - p.b;
        assert!(h.abs() < 1e-9, "h = {h}");
        assert!(e.is_feasible());
        // One step: the point, 3 differences, the final evaluation; all of them counted.
        assert_eq!(used, 1 + 3 + 1);
        assert_eq!(used, p.calls.get());
        // The minimum-norm step: x moved along a (the equality's normal).
        let moved: Vec<f64> = x.iter().zip([0.5, -1.0, 2.0]).map(|(x, o)| x - o).collect();
        let t = moved[0] / p.a[0];
        for (m, a) in moved.iter().zip(&p.a) {
            assert!((m - t * a).abs() < 1e-6, "{moved:?}");
        }
    }

    #[test]
    fn a_violated_inequality_and_an_equality_are_both_repaired() {
        let p = Linear {
            a: vec![1.0, 1.0],
            b: 1.0,
            ineq: Some((vec![1.0, -1.0], -0.5)), // x₀ − x₁ ≤ −0.5
            calls: Cell::new(0),
        };
        let mut x = vec![3.0, 0.0];
        let trial = p.evaluate(&x).unwrap();
        let (lo, hi) = (vec![-10.0; 2], vec![10.0; 2]);
        let (_, e) = repair(&p, &mut x, &trial, &lo, &hi, 3, usize::MAX, &mut ws(2)).unwrap();
        // The step lands on the inequality's boundary (x = (¼, ¾)), feasible up to rounding.
        let e = e.expect("repaired");
        assert!(e.violation < 1e-12, "{e:?}");
        assert!(
            (x[0] - 0.25).abs() < 1e-12 && (x[1] - 0.75).abs() < 1e-12,
            "{x:?}"
        );
    }

    #[test]
    fn the_budget_is_respected_and_a_feasible_point_is_left_alone() {
        let p = Linear {
            a: vec![1.0, 2.0, -3.0],
            b: 4.0,
            ineq: None,
            calls: Cell::new(0),
        };
        let (lo, hi) = (vec![-10.0; 3], vec![10.0; 3]);
        let x0 = vec![0.5, -1.0, 2.0];
        let trial = p.evaluate(&x0).unwrap();
        // 4 calls per step + 1 final: 4 available is too few, nothing is spent.
        let mut x = x0.clone();
        let (used, e) = repair(&p, &mut x, &trial, &lo, &hi, 3, 4, &mut ws(3)).unwrap();
        assert_eq!((used, e), (0, None));
        assert_eq!(x, x0);
        // 5 is one step.
        let (used, e) = repair(&p, &mut x, &trial, &lo, &hi, 3, 5, &mut ws(3)).unwrap();
        assert_eq!(used, 5);
        assert!(e.is_some());
        // Now feasible: one call to see it, no step, no evaluation.
        let t2 = p.evaluate(&x).unwrap();
        let before = x.clone();
        let (used, e) = repair(&p, &mut x, &t2, &lo, &hi, 3, usize::MAX, &mut ws(3)).unwrap();
        assert_eq!((used, e), (1, None));
        assert_eq!(x, before);
    }

    #[test]
    fn fixed_and_discrete_variables_are_not_moved() {
        let p = Linear {
            a: vec![1.0, 1.0, 1.0],
            b: 1.0,
            ineq: None,
            calls: Cell::new(0),
        };
        let lo = vec![-10.0, 2.0, -10.0];
        let hi = vec![10.0, 2.0, 10.0];
        // x₁ is fixed by its bounds, x₂ is an integer: only x₀ moves.
        let kinds = [
            crate::VariableKind::Continuous,
            crate::VariableKind::Continuous,
            crate::VariableKind::Integer,
        ];
        let grids = crate::kind::grids(kinds.into_iter(), &lo, &hi).unwrap();
        let mut w = Workspace::new(&lo, &hi, &grids);
        let mut x = vec![3.0, 2.0, 3.0];
        let trial = p.evaluate(&x).unwrap();
        let (used, e) = repair(&p, &mut x, &trial, &lo, &hi, 1, usize::MAX, &mut w).unwrap();
        assert!(e.expect("repaired").is_feasible());
        assert_eq!(used, 1 + 1 + 1);
        assert_eq!(x[1].to_bits(), 2.0f64.to_bits());
        assert_eq!(x[2].to_bits(), 3.0f64.to_bits());
        assert!((x[0] + 4.0).abs() < 1e-6, "{x:?}");
    }

    #[test]
    fn solve_handles_pivoting() {
        let mut a = vec![0.0, 1.0, 1.0, 0.0];
        let mut b = vec![2.0, 3.0];
        assert!(solve(&mut a, &mut b, 2));
        assert_eq!(b, [3.0, 2.0]);
        let mut a = vec![0.0; 4];
        assert!(!solve(&mut a, &mut [1.0, 1.0], 2));
    }
}
