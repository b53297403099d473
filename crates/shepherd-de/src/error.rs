//! Errors: opaque structs with a private kind (as rayon's `ThreadPoolBuildError` or
//! regex-automata's `BuildError`, the workspace's style). `Display` says only what this layer
//! rejected; a [`SolveError`]'s cause (the [`ConfigError`] or the problem's evaluation error) is
//! its `source()`, so a reporter walking the chain prints each message once.
//!
//! Written by hand rather than with `thiserror`: the crate depends on nothing but `rand` (and
//! optionally `rayon`), and the two `Display`/`Error` impls are all `thiserror` would generate.

use std::fmt;

use crate::{De, ParameterControl};

/// An invalid setting, found by [`DeBuilder::build`](crate::DeBuilder::build) or, for settings
/// that depend on the problem (dimension, bounds, population × dimension), when a run starts.
///
/// [`ConfigError::field`] names the setting; the message also gives the value and its range.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError {
    kind: ConfigErrorKind,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum ConfigErrorKind {
    Population(usize),
    ZeroGenerations,
    TooFewEvaluations {
        max: usize,
        population: usize,
    },
    EvaluationOverflow {
        generations: usize,
        population: usize,
    },
    ZeroStagnation,
    NoBudget,
    NanTarget,
    PFraction(f64),
    F(f64),
    Cr(f64),
    MemorySize(usize),
    Dimension,
    TooLarge {
        population: usize,
        dimension: usize,
    },
    Bounds {
        j: usize,
        lo: f64,
        hi: f64,
    },
    Kind {
        j: usize,
        step: f64,
    },
    VariantNeedsEvaluations,
    Epsilon(&'static str, f64),
    Repair(&'static str, f64),
}

impl ConfigError {
    pub(crate) fn new(kind: ConfigErrorKind) -> Self {
        Self { kind }
    }

    /// The setting at fault, as the builder (or [`Problem`](crate::Problem)) names it:
    /// `"population"`, `"max_generations"`, `"max_evaluations"`, `"stagnation"`, `"target"`,
    /// `"p"` (the strategy's p-best fraction), `"f"`, `"cr"`, `"memory_size"` (the control's),
    /// `"dimension"`, `"bounds"`, `"kind"` (a variable's [`VariableKind`](crate::VariableKind)),
    /// `"theta"`, `"cp"`, `"tc"` (the ε-constrained method's), `"rate"`, `"iterations"` (the
    /// gradient repair's).
    ///
    /// L-SHADE and jSO without `max_evaluations` (their schedules need it) are
    /// `"max_evaluations"`.
    ///
    /// A missing budget (`unlimited_generations()` without `max_evaluations`) is
    /// `"max_evaluations"`; an evaluation count `population × (max_generations + 1)` that
    /// overflows is `"max_generations"`; `population × dimension` above
    /// [`De::MAX_POPULATION_X_DIMENSION`] is `"population"` (the setting of the two).
    pub fn field(&self) -> &'static str {
        use ConfigErrorKind as K;
        match self.kind {
            K::Population(_) | K::TooLarge { .. } => "population",
            K::ZeroGenerations | K::EvaluationOverflow { .. } => "max_generations",
            K::TooFewEvaluations { .. } | K::NoBudget => "max_evaluations",
            K::ZeroStagnation => "stagnation",
            K::NanTarget => "target",
            K::PFraction(_) => "p",
            K::F(_) => "f",
            K::Cr(_) => "cr",
            K::MemorySize(_) => "memory_size",
            K::Dimension => "dimension",
            K::Bounds { .. } => "bounds",
            K::Kind { .. } => "kind",
            K::VariantNeedsEvaluations => "max_evaluations",
            K::Epsilon(name, _) | K::Repair(name, _) => name,
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ConfigErrorKind as K;
        write!(f, "{}: ", self.field())?;
        match &self.kind {
            K::Population(n) => write!(
                f,
                "the population must be in 4..={}, got {n}",
                De::MAX_POPULATION
            ),
            K::ZeroGenerations => write!(f, "the maximum number of generations must be at least 1"),
            K::TooFewEvaluations { max, population } => write!(
                f,
                "the maximum number of evaluations ({max}) must be at least the population ({population})"
            ),
            K::EvaluationOverflow {
                generations,
                population,
            } => write!(
                f,
                "{generations} generations of population {population} (population × \
                 (generations + 1) evaluations) overflow usize; set max_evaluations instead"
            ),
            K::ZeroStagnation => write!(f, "the stagnation limit must be at least 1 generation"),
            K::NoBudget => write!(
                f,
                "unlimited generations need a maximum number of evaluations (a run must be bounded)"
            ),
            K::NanTarget => write!(f, "the target objective is NaN"),
            K::PFraction(p) => write!(f, "the p-best fraction must be in (0, 1], got {p}"),
            K::F(v) => write!(f, "F must be in (0, 2], got {v}"),
            K::Cr(v) => write!(f, "Cr must be in [0, 1], got {v}"),
            K::MemorySize(h) => write!(
                f,
                "the memory size H must be in 1..={}, got {h}",
                ParameterControl::MAX_MEMORY_SIZE
            ),
            K::Dimension => write!(f, "the problem dimension is 0"),
            K::TooLarge {
                population,
                dimension,
            } => write!(
                f,
                "population ({population}) × dimension ({dimension}) exceeds the limit of {} \
                 values (De::MAX_POPULATION_X_DIMENSION)",
                De::MAX_POPULATION_X_DIMENSION
            ),
            K::Bounds { j, lo, hi } => write!(
                f,
                "bounds of variable {j} are invalid: [{lo}, {hi}] (need finite lo ≤ hi)"
            ),
            K::Kind { j, step } => write!(
                f,
                "variable {j}: the step {step} must be finite and > 0 and its grid must have a \
                 point within the bounds"
            ),
            K::VariantNeedsEvaluations => write!(
                f,
                "L-SHADE and jSO need a maximum number of evaluations (their population size and \
                 parameter schedules are fractions of it)"
            ),
            K::Epsilon(name, v) => write!(
                f,
                "the ε-constrained setting {name} is out of range, got {v} (theta ∈ [0, 1], \
                 cp > 0 finite, tc ∈ (0, 1])"
            ),
            K::Repair(name, v) => write!(
                f,
                "the gradient repair's {name} is out of range, got {v} (rate ∈ (0, 1], \
                 iterations ∈ 1..={})",
                crate::GradientRepair::MAX_ITERATIONS
            ),
        }
    }
}

impl std::error::Error for ConfigError {}

/// Why a run failed: an invalid setting or problem, or an evaluation error of the problem.
///
/// `Display` names which of the two (`"invalid DE setting"`, `"the problem's evaluation
/// failed"`); the cause itself is `source()` (when `E: Error`), [`config_error`](Self::config_error)
/// or [`evaluation_error`](Self::evaluation_error).
#[derive(Debug)]
pub struct SolveError<E> {
    kind: SolveErrorKind<E>,
}

#[derive(Debug)]
enum SolveErrorKind<E> {
    Config(ConfigError),
    Evaluation(E),
}

impl<E> SolveError<E> {
    pub(crate) fn config(kind: ConfigErrorKind) -> Self {
        ConfigError::new(kind).into()
    }

    pub(crate) fn evaluation(e: E) -> Self {
        Self {
            kind: SolveErrorKind::Evaluation(e),
        }
    }

    /// The problem's evaluation error, if that is what aborted the run.
    pub fn evaluation_error(&self) -> Option<&E> {
        match &self.kind {
            SolveErrorKind::Evaluation(e) => Some(e),
            SolveErrorKind::Config(_) => None,
        }
    }

    /// Takes the problem's evaluation error out, if that is what aborted the run.
    pub fn into_evaluation_error(self) -> Option<E> {
        match self.kind {
            SolveErrorKind::Evaluation(e) => Some(e),
            SolveErrorKind::Config(_) => None,
        }
    }

    /// The invalid setting, if that is what stopped the run from starting.
    pub fn config_error(&self) -> Option<&ConfigError> {
        match &self.kind {
            SolveErrorKind::Config(c) => Some(c),
            SolveErrorKind::Evaluation(_) => None,
        }
    }
}

impl<E> fmt::Display for SolveError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Its own layer only: the cause is `source()`.
        match &self.kind {
            SolveErrorKind::Config(_) => write!(f, "invalid DE setting"),
            SolveErrorKind::Evaluation(_) => write!(f, "the problem's evaluation failed"),
        }
    }
}

impl<E: std::error::Error + 'static> std::error::Error for SolveError<E> {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.kind {
            SolveErrorKind::Config(c) => Some(c),
            SolveErrorKind::Evaluation(e) => Some(e),
        }
    }
}

impl<E> From<ConfigError> for SolveError<E> {
    fn from(c: ConfigError) -> Self {
        Self {
            kind: SolveErrorKind::Config(c),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;

    #[derive(Debug, PartialEq)]
    struct Boom;
    impl fmt::Display for Boom {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            write!(f, "boom")
        }
    }
    impl Error for Boom {}

    #[test]
    fn config_error_names_the_field_and_has_no_source() {
        let e = ConfigError::new(ConfigErrorKind::Cr(1.5));
        assert_eq!(e.field(), "cr");
        assert_eq!(e.to_string(), "cr: Cr must be in [0, 1], got 1.5");
        assert!(e.source().is_none());
    }

    #[test]
    fn solve_error_keeps_the_config_error_as_source() {
        let e: SolveError<Boom> = SolveError::config(ConfigErrorKind::Dimension);
        assert_eq!(e.to_string(), "invalid DE setting");
        assert_eq!(e.config_error().map(ConfigError::field), Some("dimension"));
        assert!(e.evaluation_error().is_none());
        let source = e.source().expect("a source");
        let c = source.downcast_ref::<ConfigError>().expect("a ConfigError");
        assert_eq!(c.to_string(), "dimension: the problem dimension is 0");
    }

    #[test]
    fn solve_error_keeps_the_evaluation_error_as_source() {
        let e = SolveError::evaluation(Boom);
        assert_eq!(e.to_string(), "the problem's evaluation failed");
        assert!(e.config_error().is_none());
        assert_eq!(e.evaluation_error(), Some(&Boom));
        assert_eq!(
            e.source().and_then(|s| s.downcast_ref::<Boom>()),
            Some(&Boom)
        );
        assert_eq!(e.into_evaluation_error(), Some(Boom));
    }
}
