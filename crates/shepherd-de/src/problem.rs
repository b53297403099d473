/// The value of one candidate: its objective (minimised) and its total constraint violation.
///
/// # Several constraints in one `violation`
///
/// The DE sees a single violation, so a problem with constraints gᵢ(x) ≤ 0 (i = 1…m) and
/// hⱼ(x) = 0 combines them into the **sum of each constraint's positive violation**:
///
/// `violation = Σᵢ max(0, gᵢ(x)) / sᵢ + Σⱼ max(0, |hⱼ(x)| − ε) / sⱼ`
///
/// with optional per-constraint scales `s > 0` (1 if the constraints share a unit; otherwise a
/// typical magnitude of each, so that metres do not drown radians) and a tolerance `ε ≥ 0` for
/// equalities. Why this form keeps the feasibility rules correct: every term is ≥ 0 and is 0
/// exactly when its constraint holds, and a sum of non-negative terms is 0 exactly when every term
/// is, so **`violation == 0` iff all constraints hold**: [`Evaluation::is_feasible`] and "a
/// feasible candidate beats an infeasible one" mean what they should, and between two infeasible
/// candidates the one closer to the feasible region (in every constraint together) wins. A
/// positive scale changes how infeasible candidates are ranked, never which are feasible.
///
/// Avoid a signed sum `Σ gᵢ(x)` or `max(0, Σ gᵢ(x))`: a constraint satisfied with slack (gᵢ < 0)
/// would cancel another's violation and an infeasible point could report 0. The maximum of the
/// positive parts is also 0 iff all hold, but it ignores every constraint but the worst, so the
/// sum gives selection more to work with. This is the usual form: Deb (2000), "An efficient
/// constraint handling method for genetic algorithms" (sum of the bracket operators of normalised
/// constraints); the CEC 2006 benchmark (Liang et al. 2006) averages the same terms, with
/// ε = 10⁻⁴.
///
/// A NaN or negative violation is *invalid* (worse than every valid evaluation, see
/// [`feasibility_cmp`](crate::feasibility_cmp)); `+∞` is allowed.
///
/// ```
/// use shepherd_de::Evaluation;
///
/// /// x₀ + x₁ ≤ 1 (unit 1) and x₀ ≥ 0.2 (unit 0.1, so a scale of 0.1): each term ≥ 0.
/// fn evaluation(x: &[f64]) -> Evaluation {
///     let g = [(x[0] + x[1] - 1.0, 1.0), (0.2 - x[0], 0.1)];
///     Evaluation {
///         objective: -x[0] - 2.0 * x[1],
///         violation: g.iter().map(|&(g, s)| g.max(0.0) / s).sum(),
///     }
/// }
/// assert!(evaluation(&[0.5, 0.5]).is_feasible()); // both hold (the first with equality)
/// assert!(evaluation(&[0.3, 0.2]).is_feasible()); // slack in both
/// // The first's slack does not hide the second's violation: a signed sum would give
/// // −0.85 + 0.5 < 0, i.e. "feasible"; the sum of positive parts gives 0.5.
/// assert!(!evaluation(&[0.15, 0.0]).is_feasible());
/// assert!((evaluation(&[0.15, 0.0]).violation - 0.5).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Objective value, minimised.
    pub objective: f64,
    /// Total constraint violation, ≥ 0; exactly 0 means feasible. With several constraints, the
    /// sum of each one's positive violation (see [`Evaluation`]).
    pub violation: f64,
}

impl Evaluation {
    /// An unconstrained (always feasible) evaluation.
    pub const fn feasible(objective: f64) -> Self {
        Self {
            objective,
            violation: 0.0,
        }
    }

    /// Whether the candidate satisfies every constraint.
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }
}

/// The individual constraint values of one candidate, for the gradient-based repair
/// ([`Problem::constraint_values`], [`GradientRepair`](crate::GradientRepair)).
///
/// `inequalities` holds each gᵢ(x) (the constraint is gᵢ(x) ≤ 0), `equalities` each hⱼ(x) (the
/// constraint is hⱼ(x) = 0, held within `equality_tolerance`), signed and unscaled as the
/// problem defines them. The repair clears both vectors before each call and keeps their
/// allocation, so a problem only pushes; it reads `equality_tolerance` after the call (the
/// problem sets it; it starts at 0).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ConstraintValues {
    /// gᵢ(x), i = 1…m: the constraint holds when gᵢ(x) ≤ 0.
    pub inequalities: Vec<f64>,
    /// hⱼ(x), j = 1…p: the constraint holds when |hⱼ(x)| ≤ `equality_tolerance`.
    pub equalities: Vec<f64>,
    /// The tolerance of the equalities (≥ 0; e.g. 10⁻⁴ on CEC 2006).
    pub equality_tolerance: f64,
}

impl ConstraintValues {
    /// Empties both vectors (keeping their allocation) and resets the tolerance to 0.
    pub fn clear(&mut self) {
        self.inequalities.clear();
        self.equalities.clear();
        self.equality_tolerance = 0.0;
    }
}

/// The kind of one decision variable ([`Problem::kind`]).
///
/// ```
/// use shepherd_de::{De, Evaluation, Problem, VariableKind};
///
/// /// Minimise (x₀ − 0.3)² + (x₁ − 2.6)² with x₀ a multiple of 0.0625 and x₁ an integer.
/// struct Grid;
///
/// impl Problem for Grid {
///     type Error = std::convert::Infallible;
///     fn dimension(&self) -> usize { 2 }
///     fn bounds(&self, _j: usize) -> (f64, f64) { (-5.0, 5.0) }
///     fn kind(&self, j: usize) -> VariableKind {
///         if j == 0 { VariableKind::Step(0.0625) } else { VariableKind::Integer }
///     }
///     fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
///         Ok(Evaluation::feasible((x[0] - 0.3).powi(2) + (x[1] - 2.6).powi(2)))
///     }
/// }
///
/// let s = De::builder().max_generations(100).build()?.solve(&Grid, 1)?;
/// assert_eq!(s.best, [0.3125, 3.0]); // the grid points nearest the optimum, evaluated as such
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum VariableKind {
    /// Any value within the bounds.
    Continuous,
    /// Integers within the bounds (the same as `Step(1.0)`).
    Integer,
    /// Integer multiples `k·s` of the step `s` (finite, > 0) within the bounds, e.g. plate
    /// thicknesses in multiples of 0.0625.
    Step(f64),
}

/// A bounded, constrained, single-objective minimisation problem.
///
/// Only [`Problem::dimension`], [`Problem::bounds`] and [`Problem::evaluate`] are required;
/// [`Problem::evaluate_population`] and [`Problem::evaluate_population_against`] are the batch
/// hook: override them to evaluate many candidates at once (vectorised or remote objectives).
/// The serial DE calls them once per generation (the whole initial population, then all of a
/// generation's trials); with feature `rayon` and `parallel(true)` once per chunk of rows on the
/// rayon pool. Each row's result must depend on that row only; then serial, parallel and
/// per-row evaluation give the same run bit for bit.
///
/// Constraints other than the bounds go into [`Evaluation::violation`]; several constraints are
/// combined into the sum of their positive violations, optionally scaled per constraint, so that
/// the violation is 0 exactly when all of them hold (see [`Evaluation`]).
///
/// `dimension() × population` must be at most
/// [`De::MAX_POPULATION_X_DIMENSION`](crate::De::MAX_POPULATION_X_DIMENSION); a run checks it
/// before reading the bounds or allocating anything of that size.
///
/// # Examples
///
/// ```
/// use shepherd_de::{De, Evaluation, Problem};
///
/// /// Minimise x + y on [0, 10]² subject to x·y ≥ 4 (optimum x = y = 2, objective 4).
/// struct Hyperbola;
///
/// impl Problem for Hyperbola {
///     type Error = std::convert::Infallible;
///     fn dimension(&self) -> usize { 2 }
///     fn bounds(&self, _j: usize) -> (f64, f64) { (0.0, 10.0) }
///     fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
///         Ok(Evaluation {
///             objective: x[0] + x[1],
///             violation: (4.0 - x[0] * x[1]).max(0.0), // 0 exactly when the constraint holds
///         })
///     }
///     // Optional: start one member at a point known to be feasible.
///     fn initial_guess(&self, k: usize, x: &mut [f64]) -> bool {
///         if k > 0 {
///             return false;
///         }
///         x.copy_from_slice(&[4.0, 4.0]);
///         true
///     }
/// }
///
/// assert!(!Hyperbola.evaluate(&[1.0, 1.0])?.is_feasible());
/// let best = De::builder().max_generations(300).build()?.solve(&Hyperbola, 3)?;
/// assert!(best.is_feasible());
/// assert!((best.objective - 4.0).abs() < 1e-3, "{}", best.objective);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait Problem {
    /// The error an evaluation can fail with.
    type Error: std::error::Error + Send + Sync + 'static;

    /// Number of decision variables (> 0; see the size limit above).
    fn dimension(&self) -> usize;

    /// `(lower, upper)` bounds of decision variable `j` (`j < dimension()`).
    fn bounds(&self, j: usize) -> (f64, f64);

    /// Evaluates one candidate `x` (`x.len() == dimension()`).
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error>;

    /// The kind of decision variable `j` (default: [`VariableKind::Continuous`]).
    ///
    /// A variable of kind [`VariableKind::Integer`] or [`VariableKind::Step`] only ever takes
    /// values of its grid: the DE rounds each mutated component (and each initial one) to the
    /// nearest grid point within the bounds *before* the vector is evaluated, so the vector the
    /// problem sees, the population and [`Solution::best`](crate::Solution) are the same vector.
    /// Read once when a run starts; an invalid kind (a step that is not finite and positive, or
    /// a grid with no point within the bounds) is a [`ConfigError`](crate::ConfigError) with
    /// field `"kind"`.
    fn kind(&self, _j: usize) -> VariableKind {
        VariableKind::Continuous
    }

    /// Writes the `k`-th initial guess into `x` and returns `true`, or returns `false` when the
    /// problem has no `k`-th guess (the default: none).
    ///
    /// Guesses `k = 0, 1, …` replace the first members of the uniformly drawn initial
    /// population, until the first `false` or the population is full; they are clamped to the
    /// bounds (NaN → lower bound) and count as ordinary evaluations. The uniform draws are
    /// made first and are the same with or without guesses, so the other members and the
    /// random stream do not depend on them. Use it for what a heuristic knows (a straight
    /// line, the last run's best), not to fix the answer: the DE can still move every member.
    fn initial_guess(&self, _k: usize, _x: &mut [f64]) -> bool {
        false
    }

    /// Writes the individual constraint values of `x` into `out` (already cleared) and returns
    /// `Some(Ok(()))`, or returns `None` when the problem does not expose them (the default).
    ///
    /// Only the opt-in gradient-based repair ([`GradientRepair`](crate::GradientRepair)) calls
    /// it: it takes Newton steps on the violated constraints with a Jacobian by finite
    /// differences. **Each call counts as one evaluation** against the run's budget (the
    /// constraints are usually the expensive part, and CEC 2006 counts any evaluation of the
    /// problem as one). The values must be consistent with [`Problem::evaluate`]'s violation:
    /// `x` is feasible exactly when every gᵢ ≤ 0 and every |hⱼ| ≤ `equality_tolerance`. A run
    /// calls it once at the start to learn whether the problem provides the values; if it
    /// returns `None` the repair is off for the run, which is then bit-identical to a run without
    /// it.
    fn constraint_values(
        &self,
        x: &[f64],
        out: &mut ConstraintValues,
    ) -> Option<Result<(), Self::Error>> {
        let _ = (x, out);
        None
    }

    /// Evaluates trial `x` for its contest against `incumbent`, the member it would replace.
    ///
    /// Returns the true evaluation of `x` — or, **only** when `x` is certainly strictly worse
    /// than `incumbent` under the feasibility rules, any valid evaluation that is also strictly
    /// worse (e.g. its objective with an infinite violation). The DE keeps the incumbent then
    /// and never looks at the trial's evaluation again, so the result of a run is the same bit
    /// for bit; what is saved is the rest of the work (a path problem that already knows its
    /// length exceeds a feasible incumbent's need not compute its violation). The default
    /// evaluates `x` in full.
    fn evaluate_against(
        &self,
        x: &[f64],
        incumbent: &Evaluation,
    ) -> Result<Evaluation, Self::Error> {
        let _ = incumbent;
        self.evaluate(x)
    }

    /// [`Problem::evaluate_against`] for `out.len()` trials stored row-major in `population`
    /// and their incumbents; the serial DE evaluates every generation's trials with it (a
    /// problem that batches [`Problem::evaluate_population`] should batch this one too).
    fn evaluate_population_against(
        &self,
        population: &[f64],
        incumbents: &[Evaluation],
        out: &mut [Evaluation],
    ) -> Result<(), Self::Error> {
        let d = self.dimension();
        for ((x, inc), e) in population
            .chunks_exact(d)
            .zip(incumbents)
            .zip(out.iter_mut())
        {
            *e = self.evaluate_against(x, inc)?;
        }
        Ok(())
    }

    /// Evaluates `out.len()` candidates stored row-major in `population`
    /// (`population.len() == out.len() * dimension()`).
    fn evaluate_population(
        &self,
        population: &[f64],
        out: &mut [Evaluation],
    ) -> Result<(), Self::Error> {
        let d = self.dimension();
        for (x, e) in population.chunks_exact(d).zip(out.iter_mut()) {
            *e = self.evaluate(x)?;
        }
        Ok(())
    }
}
