/// The value of one candidate: its objective (minimised) and its total constraint violation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Objective value, minimised.
    pub objective: f64,
    /// Total constraint violation, ≥ 0; exactly 0 means feasible.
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

/// A bounded, constrained, single-objective minimisation problem.
///
/// Only [`Problem::dimension`], [`Problem::bounds`] and [`Problem::evaluate`] are required;
/// [`Problem::evaluate_population`] may be overridden to evaluate a whole population at once.
pub trait Problem {
    /// The error an evaluation can fail with.
    type Error: std::error::Error + Send + Sync + 'static;

    /// Number of decision variables (> 0).
    fn dimension(&self) -> usize;

    /// `(lower, upper)` bounds of decision variable `j` (`j < dimension()`).
    fn bounds(&self, j: usize) -> (f64, f64);

    /// Evaluates one candidate `x` (`x.len() == dimension()`).
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error>;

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
