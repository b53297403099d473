//! Settings and their builder.

use crate::error::{ConfigError, ConfigErrorKind as K};
use crate::{ConstraintHandling, GradientRepair, ParameterControl, Strategy, Variant};

/// A validated differential-evolution configuration; run it with [`De::solve`].
///
/// Build it with [`De::builder`]. Defaults are the paper's: population 30, 150 generations
/// (dropped when only an evaluation limit is set, see below), [`Strategy::paper`]
/// (current-to-pbest/1, p = 0.1), [`ParameterControl::paper`] (success history, H = 5,
/// constraint-aware weights), no evaluation limit, no target, no stagnation limit.
///
/// # Stopping rules and the default generation cap
///
/// A run stops at the first of: target, observer, stagnation, evaluation limit, generation limit
/// (order of [`StopReason`](crate::StopReason)). The generation limit has a default,
/// [`De::DEFAULT_GENERATIONS`] = 150 (the paper's budget), which applies **only while the user
/// has set no budget**, i.e. called neither [`DeBuilder::max_generations`],
/// [`DeBuilder::unlimited_generations`] nor [`DeBuilder::max_evaluations`]:
///
/// | user sets | generation limit | evaluation limit |
/// |---|---|---|
/// | nothing (or only target / stagnation / an observer at solve time) | 150 (default) | none |
/// | `max_generations(g)` | `g` | none |
/// | `max_evaluations(e)` | **none** | `e` |
/// | both | `g` | `e` (whichever is reached first stops) |
/// | `unlimited_generations()` + `max_evaluations(e)` | none | `e` |
/// | `unlimited_generations()` alone | — `build()` fails: no budget | — |
///
/// A target, a stagnation limit or an observer may never trigger (an unreachable target, a
/// problem that keeps improving by tiny steps, an observer that never breaks), so they do not
/// replace a budget: with only those set, the 150-generation default still bounds the run.
///
/// # Ranges
///
/// Every numeric setting is checked by [`DeBuilder::build`] (or, for what depends on the problem,
/// when a run starts) and a value outside its range is a [`ConfigError`] naming the setting
/// ([`ConfigError::field`]), never a panic, an unbounded allocation or an arithmetic overflow:
///
/// | setting ([`ConfigError::field`]) | range |
/// |---|---|
/// | `population` | `4..=`[`De::MAX_POPULATION`] (100 000) |
/// | `population` × the problem's dimension (at solve time, before anything of that size is allocated) | `≤` [`De::MAX_POPULATION_X_DIMENSION`] (2²⁴ ≈ 16.8 M values, 128 MiB per population-sized matrix; a run holds at most three: population, trials, archive) |
/// | `max_generations` | `≥ 1`; without an evaluation limit also `population × (max_generations + 1) ≤ usize::MAX`, so the evaluation count cannot overflow |
/// | `max_evaluations` | `population..=usize::MAX` |
/// | `stagnation` | `≥ 1` |
/// | `target` | any `f64` but NaN |
/// | `p`, the strategy's p-best fraction | `(0, 1]` |
/// | `f`, `cr` of [`ParameterControl::Fixed`] | `(0, 2]`, `[0, 1]` |
/// | `memory_size` H of [`ParameterControl::SuccessHistory`] | `1..=`[`ParameterControl::MAX_MEMORY_SIZE`] (100 000) |
///
/// The only memory that grows with the run's length is [`Solution::history`](crate::Solution),
/// one [`Evaluation`](crate::Evaluation) (16 bytes) per generation.
///
/// # Examples
///
/// ```
/// use shepherd_de::{De, Evaluation, Problem, StopReason};
///
/// /// Minimise (x − 1)² + (y − 2)² on [−5, 5]².
/// struct Bowl;
///
/// impl Problem for Bowl {
///     type Error = std::convert::Infallible;
///     fn dimension(&self) -> usize { 2 }
///     fn bounds(&self, _j: usize) -> (f64, f64) { (-5.0, 5.0) }
///     fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
///         Ok(Evaluation::feasible((x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2)))
///     }
/// }
///
/// let de = De::builder().population(20).max_generations(200).build()?;
/// let a = de.solve(&Bowl, 1)?;
/// assert!((a.best[0] - 1.0).abs() < 1e-4 && (a.best[1] - 2.0).abs() < 1e-4, "{:?}", a.best);
/// assert_eq!(a.stop_reason, StopReason::MaxGenerations);
/// assert_eq!(a.evaluations, 20 * (200 + 1)); // the initial population counts
///
/// // Same seed, same result, bit for bit; a bad setting is an error, not a panic.
/// assert_eq!(de.solve(&Bowl, 1)?.best, a.best);
/// assert!(De::builder().population(2).build().is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct De {
    pub(crate) population: usize,
    /// Whether the user set the population; if not, it scales with the dimension at solve time.
    pub(crate) population_set: bool,
    pub(crate) variant: Variant,
    pub(crate) constraints: ConstraintHandling,
    pub(crate) repair: Option<GradientRepair>,
    pub(crate) max_generations: Option<usize>,
    pub(crate) max_evaluations: Option<usize>,
    pub(crate) target: Option<f64>,
    pub(crate) stagnation: Option<usize>,
    pub(crate) strategy: Strategy,
    pub(crate) control: ParameterControl,
    #[cfg(feature = "rayon")]
    pub(crate) parallel: bool,
}

impl De {
    /// The paper's population size NP, the smallest default (see [`De::default_population`]).
    pub const DEFAULT_POPULATION: usize = 30;

    /// The population used when the user sets none, for a problem of dimension `d`:
    /// `max(30, 5·d)` (clamped to [`De::MAX_POPULATION`]).
    ///
    /// Decision: the paper's 30 up to d = 6 (its own problems have d ≤ 6; the planner sets
    /// 30 explicitly anyway), then 5 per dimension, so that d = 30 gets 150: a population of 30
    /// stalls on Rosenbrock-30 and on the discrete pressure vessel (issue 15), 100 fixes most
    /// of it. L-SHADE and jSO have their own rules ([`Variant::initial_population`]).
    pub fn default_population(d: usize) -> usize {
        d.saturating_mul(5)
            .clamp(Self::DEFAULT_POPULATION, Self::MAX_POPULATION)
    }

    /// The population a run on a problem of dimension `d` starts with: the one set on the
    /// builder, else the variant's rule ([`Variant::initial_population`]).
    pub fn population_for(&self, d: usize) -> usize {
        if self.population_set {
            self.population
        } else {
            self.variant.initial_population(d)
        }
    }

    /// The default generation limit (the paper's), applied only when the user sets no budget
    /// (neither a generation nor an evaluation limit).
    pub const DEFAULT_GENERATIONS: usize = 150;

    /// The largest accepted population size NP.
    pub const MAX_POPULATION: usize = 100_000;

    /// The largest accepted `population × dimension`: 2²⁴ values, 128 MiB per population-sized
    /// matrix (a run holds the population, the trials and, with the archive, the archive).
    pub const MAX_POPULATION_X_DIMENSION: usize = 1 << 24;

    /// A builder with the paper's defaults.
    pub fn builder() -> DeBuilder {
        DeBuilder {
            generations_set: false,
            config: De {
                population: Self::DEFAULT_POPULATION,
                population_set: false,
                variant: Variant::Standard,
                constraints: ConstraintHandling::FeasibilityRules,
                repair: None,
                max_generations: Some(Self::DEFAULT_GENERATIONS),
                max_evaluations: None,
                target: None,
                stagnation: None,
                strategy: Strategy::paper(),
                control: ParameterControl::paper(),
                #[cfg(feature = "rayon")]
                parallel: false,
            },
        }
    }

    /// Population size NP as set, or [`De::DEFAULT_POPULATION`] when none was set (a run then
    /// uses [`De::population_for`] its problem's dimension).
    pub fn population(&self) -> usize {
        self.population
    }

    /// Which algorithm runs.
    pub fn variant(&self) -> Variant {
        self.variant
    }

    /// How constraints take part in selection.
    pub fn constraint_handling(&self) -> ConstraintHandling {
        self.constraints
    }

    /// The gradient-based repair of infeasible trials, if on.
    pub fn gradient_repair(&self) -> Option<GradientRepair> {
        self.repair
    }

    /// Generation limit, if any.
    pub fn max_generations(&self) -> Option<usize> {
        self.max_generations
    }

    /// Evaluation limit, if any.
    pub fn max_evaluations(&self) -> Option<usize> {
        self.max_evaluations
    }

    /// Target objective, if any.
    pub fn target(&self) -> Option<f64> {
        self.target
    }

    /// Stagnation limit in generations, if any.
    pub fn stagnation(&self) -> Option<usize> {
        self.stagnation
    }

    /// The mutation strategy.
    pub fn strategy(&self) -> Strategy {
        self.strategy
    }

    /// The parameter control.
    pub fn control(&self) -> ParameterControl {
        self.control
    }
}

/// Builder of [`De`]; [`DeBuilder::build`] validates every setting.
#[derive(Debug, Clone)]
#[must_use]
pub struct DeBuilder {
    config: De,
    /// Whether the user called `max_generations` or `unlimited_generations`; until then
    /// `config.max_generations` holds the default, which `build` drops when an evaluation limit
    /// is set.
    generations_set: bool,
}

impl DeBuilder {
    /// Population size NP, in `4..=`[`De::MAX_POPULATION`] (default 30). At solve time
    /// `NP × dimension` must also be at most [`De::MAX_POPULATION_X_DIMENSION`].
    ///
    /// Not calling it lets the population scale with the dimension: [`De::default_population`]
    /// (`max(30, 5·d)`), or the initial population of L-SHADE / jSO ([`Variant`]). For L-SHADE
    /// and jSO a population set here is the initial one, reduced linearly to 4.
    pub fn population(mut self, n: usize) -> Self {
        self.config.population = n;
        self.config.population_set = true;
        self
    }

    /// The algorithm (default [`Variant::Standard`]); [`DeBuilder::lshade`] and
    /// [`DeBuilder::jso`] are shorthands. L-SHADE and jSO need [`DeBuilder::max_evaluations`]
    /// (CEC's budget is 10 000·D) and ignore [`DeBuilder::strategy`] and [`DeBuilder::control`].
    pub fn variant(mut self, variant: Variant) -> Self {
        self.config.variant = variant;
        self
    }

    /// L-SHADE (Tanabe & Fukunaga, CEC 2014): `variant(Variant::LShade)`.
    pub fn lshade(self) -> Self {
        self.variant(Variant::LShade)
    }

    /// jSO (Brest, Maučec & Bošković, CEC 2017): `variant(Variant::Jso)`.
    pub fn jso(self) -> Self {
        self.variant(Variant::Jso)
    }

    /// How constraint violations take part in selection (default: Deb's feasibility rules;
    /// [`ConstraintHandling::epsilon`] for Takahama & Sakai's ε-constrained method).
    pub fn constraint_handling(mut self, handling: ConstraintHandling) -> Self {
        self.config.constraints = handling;
        self
    }

    /// Repairs infeasible trials by Newton steps on their violated constraints (Takahama &
    /// Sakai's gradient-based mutation, [`GradientRepair`]; default: off). Needs a problem that
    /// implements [`Problem::constraint_values`](crate::Problem::constraint_values); on any
    /// other the run is unchanged. Its evaluations count against the budget. `rate` must be in
    /// (0, 1] and `iterations` in `1..=`[`GradientRepair::MAX_ITERATIONS`].
    pub fn gradient_repair(mut self, repair: GradientRepair) -> Self {
        self.config.repair = Some(repair);
        self
    }

    /// Stops after `n` generations (≥ 1). Without [`DeBuilder::max_evaluations`] the evaluation
    /// count `population × (n + 1)` must fit in a `usize`. With it, whichever limit is reached
    /// first stops the run.
    ///
    /// Not calling it leaves the default of [`De::DEFAULT_GENERATIONS`] = 150 generations, but
    /// only as long as no evaluation limit is set either: `max_evaluations` alone is not capped by
    /// the default.
    pub fn max_generations(mut self, n: usize) -> Self {
        self.config.max_generations = Some(n);
        self.generations_set = true;
        self
    }

    /// Removes the generation limit, the default included (then set
    /// [`DeBuilder::max_evaluations`], or `build` fails: a run must be bounded).
    pub fn unlimited_generations(mut self) -> Self {
        self.config.max_generations = None;
        self.generations_set = true;
        self
    }

    /// Stops when `n` evaluations are used (`population..=usize::MAX`; the initial population
    /// included). The last generation evaluates only as many trials as the budget allows, so the
    /// run never exceeds `n`.
    ///
    /// Without an explicit [`DeBuilder::max_generations`] this is the only budget: the default
    /// 150-generation cap no longer applies. With both set, whichever is reached first stops.
    pub fn max_evaluations(mut self, n: usize) -> Self {
        self.config.max_evaluations = Some(n);
        self
    }

    /// Stops when the best is feasible with objective ≤ `target` (any value but NaN). A target
    /// is not a budget: it may never be reached, so the default generation cap stays unless a
    /// budget is set.
    pub fn target(mut self, target: f64) -> Self {
        self.config.target = Some(target);
        self
    }

    /// Stops when the best has not strictly improved for `generations` generations (≥ 1). Not a
    /// budget (a problem may keep improving by tiny steps): the default generation cap stays
    /// unless a budget is set.
    pub fn stagnation(mut self, generations: usize) -> Self {
        self.config.stagnation = Some(generations);
        self
    }

    /// The mutation strategy; its p-best fraction `p` (if any) must be in `(0, 1]`.
    pub fn strategy(mut self, strategy: Strategy) -> Self {
        self.config.strategy = strategy;
        self
    }

    /// The F/Cr control: fixed `F ∈ (0, 2]`, `Cr ∈ [0, 1]`, or a memory of
    /// `1..=`[`ParameterControl::MAX_MEMORY_SIZE`] cells.
    pub fn control(mut self, control: ParameterControl) -> Self {
        self.config.control = control;
        self
    }

    /// Evaluates each generation's trials in parallel on the rayon pool (default `false`).
    /// Results are bit-identical to the serial run.
    #[cfg(feature = "rayon")]
    pub fn parallel(mut self, parallel: bool) -> Self {
        self.config.parallel = parallel;
        self
    }

    /// Validates the settings (ranges in the [`De`] docs) and resolves the default
    /// generation cap.
    ///
    /// # Errors
    /// A [`ConfigError`] naming the first setting out of range ([`ConfigError::field`]).
    pub fn build(self) -> Result<De, ConfigError> {
        let mut c = self.config;
        if !self.generations_set && c.max_evaluations.is_some() {
            // A budget the user set is not capped by a default the user did not set. Without an
            // evaluation limit the default 150 generations stay: the paper's budget, as before.
            c.max_generations = None;
        }
        let err = |k| Err(ConfigError::new(k));
        if !(4..=De::MAX_POPULATION).contains(&c.population) {
            return err(K::Population(c.population));
        }
        if c.max_generations == Some(0) {
            return err(K::ZeroGenerations);
        }
        if c.variant != Variant::Standard && c.max_evaluations.is_none() {
            return err(K::VariantNeedsEvaluations);
        }
        if let ConstraintHandling::Epsilon { theta, cp, tc } = c.constraints {
            if !(0.0..=1.0).contains(&theta) {
                return err(K::Epsilon("theta", theta));
            }
            if !(cp.is_finite() && cp > 0.0) {
                return err(K::Epsilon("cp", cp));
            }
            if !(tc > 0.0 && tc <= 1.0) {
                return err(K::Epsilon("tc", tc));
            }
        }
        if let Some(r) = c.repair {
            if !(r.rate > 0.0 && r.rate <= 1.0) {
                return err(K::Repair("rate", r.rate));
            }
            if !(1..=GradientRepair::MAX_ITERATIONS).contains(&r.iterations) {
                return err(K::Repair("iterations", r.iterations as f64));
            }
        }
        if let Some(max) = c.max_evaluations {
            if max < c.population {
                return err(K::TooFewEvaluations {
                    max,
                    population: c.population,
                });
            }
        }
        if c.max_generations.is_none() && c.max_evaluations.is_none() {
            return err(K::NoBudget);
        }
        if let (Some(g), None) = (c.max_generations, c.max_evaluations) {
            if g.checked_add(1)
                .and_then(|g1| g1.checked_mul(c.population))
                .is_none()
            {
                return err(K::EvaluationOverflow {
                    generations: g,
                    population: c.population,
                });
            }
        }
        if c.stagnation == Some(0) {
            return err(K::ZeroStagnation);
        }
        if c.target.is_some_and(f64::is_nan) {
            return err(K::NanTarget);
        }
        if let Some(p) = c.strategy.p() {
            if !(p > 0.0 && p <= 1.0) {
                return err(K::PFraction(p));
            }
        }
        match c.control {
            ParameterControl::Fixed { f, cr } => {
                if !(f > 0.0 && f <= 2.0) {
                    return err(K::F(f));
                }
                if !(0.0..=1.0).contains(&cr) {
                    return err(K::Cr(cr));
                }
            }
            ParameterControl::SuccessHistory { memory_size, .. } => {
                if !(1..=ParameterControl::MAX_MEMORY_SIZE).contains(&memory_size) {
                    return err(K::MemorySize(memory_size));
                }
            }
        }
        Ok(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bad(b: DeBuilder, needle: &str) {
        let e = b.build().expect_err("must be rejected");
        assert!(e.to_string().contains(needle), "{e}");
    }

    #[test]
    fn defaults_are_valid() {
        let de = De::builder().build().unwrap();
        assert_eq!(de.population(), 30);
        assert_eq!(de.max_generations(), Some(150));
    }

    #[test]
    fn invalid_settings_are_typed_errors() {
        bad(De::builder().population(3), "population");
        bad(De::builder().max_generations(0), "generations");
        bad(De::builder().max_evaluations(29), "evaluations");
        bad(De::builder().unlimited_generations(), "maximum number");
        bad(De::builder().stagnation(0), "stagnation");
        bad(De::builder().target(f64::NAN), "target");
        bad(
            De::builder().strategy(Strategy::CurrentToPBest { p: 0.0 }),
            "p-best",
        );
        bad(
            De::builder().strategy(Strategy::CurrentToPBestArchive { p: f64::NAN }),
            "p-best",
        );
        bad(
            De::builder().control(ParameterControl::Fixed { f: 0.0, cr: 0.5 }),
            "F ",
        );
        bad(
            De::builder().control(ParameterControl::Fixed { f: 2.5, cr: 0.5 }),
            "F ",
        );
        bad(
            De::builder().control(ParameterControl::Fixed { f: 0.5, cr: 1.1 }),
            "Cr",
        );
        bad(
            De::builder().control(ParameterControl::Fixed {
                f: 0.5,
                cr: f64::NAN,
            }),
            "Cr",
        );
        bad(
            De::builder().control(ParameterControl::SuccessHistory {
                memory_size: 0,
                weights: crate::Weights::ConstraintAware,
            }),
            "memory",
        );
    }

    /// The generation limit each combination of budget settings resolves to (module docs table).
    #[test]
    fn the_default_generation_cap_applies_only_without_a_budget() {
        let limits = |b: DeBuilder| {
            let de = b.build().unwrap();
            (de.max_generations(), de.max_evaluations())
        };
        assert_eq!(limits(De::builder()), (Some(150), None));
        assert_eq!(limits(De::builder().max_generations(7)), (Some(7), None));
        assert_eq!(
            limits(De::builder().max_evaluations(240_000)),
            (None, Some(240_000))
        );
        assert_eq!(
            limits(De::builder().max_generations(7).max_evaluations(500)),
            (Some(7), Some(500))
        );
        // The order of the calls does not matter, nor does setting the default value explicitly.
        assert_eq!(
            limits(De::builder().max_evaluations(500).max_generations(150)),
            (Some(150), Some(500))
        );
        assert_eq!(
            limits(De::builder().unlimited_generations().max_evaluations(500)),
            (None, Some(500))
        );
        assert_eq!(
            limits(De::builder().unlimited_generations().max_generations(9)),
            (Some(9), None)
        );
        // Target and stagnation are not budgets: the default cap stays.
        assert_eq!(limits(De::builder().target(0.0)), (Some(150), None));
        assert_eq!(limits(De::builder().stagnation(10)), (Some(150), None));
        // Setting nothing is the paper's explicit configuration (which other crates use) up to
        // dimension 6; above, the population scales with the dimension (issue 15).
        let (default, explicit) = (
            De::builder().build().unwrap(),
            De::builder()
                .population(30)
                .max_generations(150)
                .build()
                .unwrap(),
        );
        assert_eq!(default.max_generations(), explicit.max_generations());
        for d in 1..=6 {
            assert_eq!(default.population_for(d), explicit.population_for(d));
        }
        assert_eq!(default.population_for(7), 35);
        assert_eq!(default.population_for(30), 150);
        assert_eq!(explicit.population_for(30), 30);
    }

    fn field(b: DeBuilder) -> &'static str {
        b.build().expect_err("must be rejected").field()
    }

    #[test]
    fn every_error_names_its_field_and_ranges_are_inclusive() {
        let shade = |memory_size| ParameterControl::SuccessHistory {
            memory_size,
            weights: crate::Weights::FitnessImprovement,
        };
        let fixed = |f, cr| ParameterControl::Fixed { f, cr };
        for (b, name) in [
            (De::builder().population(3), "population"),
            (
                De::builder().population(De::MAX_POPULATION + 1),
                "population",
            ),
            (De::builder().population(usize::MAX), "population"),
            (De::builder().max_generations(0), "max_generations"),
            (De::builder().max_generations(usize::MAX), "max_generations"),
            (De::builder().max_evaluations(29), "max_evaluations"),
            (De::builder().unlimited_generations(), "max_evaluations"),
            (
                De::builder()
                    .unlimited_generations()
                    .target(0.0)
                    .stagnation(5),
                "max_evaluations",
            ),
            (De::builder().stagnation(0), "stagnation"),
            (De::builder().target(f64::NAN), "target"),
            (
                De::builder().strategy(Strategy::CurrentToPBest { p: 1.5 }),
                "p",
            ),
            (De::builder().control(fixed(f64::INFINITY, 0.5)), "f"),
            (De::builder().control(fixed(0.5, -0.1)), "cr"),
            (De::builder().control(shade(0)), "memory_size"),
            (De::builder().control(shade(usize::MAX)), "memory_size"),
            (
                De::builder().control(shade(ParameterControl::MAX_MEMORY_SIZE + 1)),
                "memory_size",
            ),
        ] {
            let e = b.clone().build().unwrap_err();
            assert_eq!(e.field(), name, "{e}");
            assert_eq!(field(b), name);
            assert!(e.to_string().starts_with(&format!("{name}: ")), "{e}");
        }
        // The limits themselves are accepted.
        for b in [
            De::builder().population(4),
            De::builder().population(De::MAX_POPULATION),
            De::builder().max_generations(1),
            De::builder().max_evaluations(30),
            De::builder().max_evaluations(usize::MAX),
            De::builder().stagnation(usize::MAX),
            De::builder().target(f64::NEG_INFINITY),
            De::builder().strategy(Strategy::CurrentToPBest { p: 1.0 }),
            De::builder().control(fixed(2.0, 0.0)),
            De::builder().control(fixed(1e-300, 1.0)),
            De::builder().control(shade(1)),
            De::builder().control(shade(ParameterControl::MAX_MEMORY_SIZE)),
            // Any generation limit is fine with an evaluation limit (which bounds the count).
            De::builder()
                .max_generations(usize::MAX)
                .max_evaluations(1000),
        ] {
            b.build().unwrap();
        }
    }

    /// The largest generation limit whose evaluation count fits, and one more.
    #[test]
    fn the_evaluation_count_cannot_overflow() {
        let np = De::MAX_POPULATION;
        let g = usize::MAX / np - 1; // np × (g + 1) ≤ usize::MAX
        De::builder()
            .population(np)
            .max_generations(g)
            .build()
            .unwrap();
        let e = De::builder()
            .population(np)
            .max_generations(g + 1)
            .build()
            .unwrap_err();
        assert_eq!(e.field(), "max_generations");
        assert!(e.to_string().contains("overflow"), "{e}");
    }
}
