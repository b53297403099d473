//! The crate's errors: opaque structs with a private kind (the workspace's style, after
//! regex-automata's `BuildError`), with accessors for what callers branch on. `Display` says
//! only what this layer rejected; a lower crate's error stays the typed `source()` (a
//! [`PlanError`] from a failed DE run has the `shepherd_de::SolveError` as its source, a
//! [`ProblemError`] from the sampler the `shepherd_geom::PathError`, a [`PolicyError`] from the
//! DE's own check of the population or generations the `shepherd_de::ConfigError`).

use shepherd_de::{ConfigError, SolveError};
use shepherd_geom::PathError;
use thiserror::Error;

/// Why the exact reference could not be computed: invalid input, a circle that is not finite
/// and positive, an end point inside a circle, too many circles, or no path at all.
#[derive(Debug, Clone, PartialEq, Error)]
#[error(transparent)]
pub struct ExactError {
    kind: ExactErrorKind,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub(crate) enum ExactErrorKind {
    #[error("invalid input: {0}")]
    InvalidInput(&'static str),
    #[error("circle {index} has a non-finite centre or a non-positive radius")]
    InvalidCircle { index: usize },
    #[error("the {which} lies inside circle {index}")]
    EndpointInside { which: &'static str, index: usize },
    #[error("the exact reference takes at most {max} circles, got {got}")]
    TooManyCircles { got: usize, max: usize },
    #[error("no collision-free path from start to target")]
    Unreachable,
}

impl ExactError {
    pub(crate) fn new(kind: ExactErrorKind) -> Self {
        Self { kind }
    }

    /// Whether the circles separate the start from the target (the input itself was valid).
    pub fn is_unreachable(&self) -> bool {
        self.kind == ExactErrorKind::Unreachable
    }

    /// The circle at fault: not finite and positive, or containing the start or the target.
    pub fn circle(&self) -> Option<usize> {
        match self.kind {
            ExactErrorKind::InvalidCircle { index }
            | ExactErrorKind::EndpointInside { index, .. } => Some(index),
            _ => None,
        }
    }

    /// `"start"` or `"target"`, if that end point lies inside [`circle`](Self::circle).
    pub fn endpoint(&self) -> Option<&'static str> {
        match self.kind {
            ExactErrorKind::EndpointInside { which, .. } => Some(which),
            _ => None,
        }
    }

    /// The number of circles given, if it exceeds
    /// [`MAX_EXACT_CIRCLES`](crate::MAX_EXACT_CIRCLES) (the visibility graph costs O(n³) time
    /// and O(n²) memory).
    pub fn circle_count(&self) -> Option<usize> {
        match self.kind {
            ExactErrorKind::TooManyCircles { got, .. } => Some(got),
            _ => None,
        }
    }
}

/// Why a [`PathProblem`](crate::PathProblem) could not be built.
///
/// Accessors name the part at fault; when the way-point sampler could not be built,
/// [`path_error`](Self::path_error) (and `source()`) give the `shepherd_geom::PathError`.
#[derive(Debug, Clone, PartialEq, Error)]
#[error(transparent)]
pub struct ProblemError {
    kind: ProblemErrorKind,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub(crate) enum ProblemErrorKind {
    #[error("the field bounds must be finite with min < max")]
    InvalidBounds,
    #[error("the {0} must be finite and inside the field")]
    EndpointOutside(&'static str),
    #[error("at least one way-point is needed")]
    NoWaypoints,
    #[error("the sample count must be in 2..={max}, got {got}")]
    Samples { got: usize, max: usize },
    #[error("circle {index} must have a finite centre and a finite positive radius")]
    InvalidCircle { index: usize },
    #[error("at most {max} circles (sheep + obstacles) per problem, got {got}")]
    TooManyCircles { got: usize, max: usize },
    #[error("the flock radius must be finite and >= 0")]
    InvalidFlockRadius,
    #[error("the way-point sampler could not be built")]
    Sampler(#[source] PathError),
}

impl ProblemError {
    pub(crate) fn new(kind: ProblemErrorKind) -> Self {
        Self { kind }
    }

    /// `"start"` or `"target"`, if that end point is not finite or lies outside the field.
    pub fn endpoint(&self) -> Option<&'static str> {
        match self.kind {
            ProblemErrorKind::EndpointOutside(which) => Some(which),
            _ => None,
        }
    }

    /// The circle with a non-finite centre or a radius that is not finite and positive (sheep
    /// first, then obstacles, in stage 1).
    pub fn circle(&self) -> Option<usize> {
        match self.kind {
            ProblemErrorKind::InvalidCircle { index } => Some(index),
            _ => None,
        }
    }

    /// The number of circles given (stage 1: sheep + obstacles), if it exceeds
    /// [`MAX_CIRCLES`](crate::MAX_CIRCLES).
    pub fn circle_count(&self) -> Option<usize> {
        match self.kind {
            ProblemErrorKind::TooManyCircles { got, .. } => Some(got),
            _ => None,
        }
    }

    /// The requested sample count, if it is below 2 or above
    /// [`MAX_SAMPLES`](crate::MAX_SAMPLES).
    pub fn samples(&self) -> Option<usize> {
        match self.kind {
            ProblemErrorKind::Samples { got, .. } => Some(got),
            _ => None,
        }
    }

    /// The sampler's error, if the way-point sampler could not be built.
    pub fn path_error(&self) -> Option<&PathError> {
        match &self.kind {
            ProblemErrorKind::Sampler(e) => Some(e),
            _ => None,
        }
    }
}

impl From<PathError> for ProblemError {
    fn from(e: PathError) -> Self {
        Self::new(ProblemErrorKind::Sampler(e))
    }
}

/// Why a plan failed: the problem could not be built, the DE settings are invalid, or the DE
/// run failed (a sampler error on a malformed vector; not expected), or, for the argmin
/// optimisers ([`Optimizer`](crate::Optimizer)), an evaluation or argmin itself failed. The
/// cause is `source()` and, typed, [`problem_error`](Self::problem_error),
/// [`config_error`](Self::config_error) or [`solve_error`](Self::solve_error).
#[derive(Debug, Error)]
#[error(transparent)]
pub struct PlanError {
    kind: PlanErrorKind,
}

#[derive(Debug, Error)]
pub(crate) enum PlanErrorKind {
    #[error("invalid planning problem")]
    Problem(#[source] ProblemError),
    #[error("invalid DE settings")]
    Config(#[source] ConfigError),
    #[error("the DE run failed")]
    Solve(#[source] SolveError<PathError>),
    #[error("the best path could not be sampled")]
    Sample(#[source] PathError),
    #[error("an evaluation of the optimiser failed")]
    Evaluate(#[source] PathError),
    #[error("the {name} run failed")]
    Optimizer {
        name: &'static str,
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    #[error("the evaluation budget population x (generations + 1) overflows")]
    Budget,
}

impl PlanError {
    pub(crate) fn new(kind: PlanErrorKind) -> Self {
        Self { kind }
    }

    /// The problem's error, if the problem could not be built.
    pub fn problem_error(&self) -> Option<&ProblemError> {
        match &self.kind {
            PlanErrorKind::Problem(e) => Some(e),
            _ => None,
        }
    }

    /// The DE's error, if the DE settings are invalid.
    pub fn config_error(&self) -> Option<&ConfigError> {
        match &self.kind {
            PlanErrorKind::Config(e) => Some(e),
            _ => None,
        }
    }

    /// The DE run's error, if the run failed.
    pub fn solve_error(&self) -> Option<&SolveError<PathError>> {
        match &self.kind {
            PlanErrorKind::Solve(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ProblemError> for PlanError {
    fn from(e: ProblemError) -> Self {
        Self::new(PlanErrorKind::Problem(e))
    }
}

impl From<ConfigError> for PlanError {
    fn from(e: ConfigError) -> Self {
        Self::new(PlanErrorKind::Config(e))
    }
}

/// Why an [`Unswdst1Policy`](crate::Unswdst1Policy) could not be built: a setting out of range
/// ([`field`](Self::field) names it, [`reason`](Self::reason) says why), or field bounds (the
/// planner's search box) that are not finite or empty (`field()` is `None`).
///
/// When the DE's own check rejected the population or the generations, the
/// `shepherd_de::ConfigError` is the `source()`.
#[derive(Debug, Clone, PartialEq, Error)]
#[error(transparent)]
pub struct PolicyError {
    kind: PolicyErrorKind,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub(crate) enum PolicyErrorKind {
    #[error("invalid UNSWDST1 setting `{field}`: {reason}")]
    Setting { field: &'static str, reason: String },
    #[error("invalid UNSWDST1 setting `{field}`")]
    De {
        field: &'static str,
        #[source]
        cause: ConfigError,
    },
    #[error("the field bounds must be finite with min < max")]
    InvalidBounds,
}

impl PolicyError {
    pub(crate) fn new(kind: PolicyErrorKind) -> Self {
        Self { kind }
    }

    /// A setting out of range (`field` as named in [`Unswdst1Config`](crate::Unswdst1Config)
    /// and its serialised form).
    pub(crate) fn setting(field: &'static str, reason: impl Into<String>) -> Self {
        Self::new(PolicyErrorKind::Setting {
            field,
            reason: reason.into(),
        })
    }

    /// The setting at fault, as named in [`Unswdst1Config`](crate::Unswdst1Config) and its
    /// serialised form; `None` when the field bounds are.
    pub fn field(&self) -> Option<&'static str> {
        match self.kind {
            PolicyErrorKind::Setting { field, .. } | PolicyErrorKind::De { field, .. } => {
                Some(field)
            }
            PolicyErrorKind::InvalidBounds => None,
        }
    }

    /// What is wrong with [`field`](Self::field), stating its range (when the DE rejected it,
    /// the DE's message, which is also the `source()`); `None` when the field bounds are at
    /// fault.
    pub fn reason(&self) -> Option<String> {
        match &self.kind {
            PolicyErrorKind::Setting { reason, .. } => Some(reason.clone()),
            PolicyErrorKind::De { cause, .. } => Some(cause.to_string()),
            PolicyErrorKind::InvalidBounds => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;

    /// A problem whose every evaluation fails with a spline error.
    struct Failing;
    impl shepherd_de::Problem for Failing {
        type Error = PathError;
        fn dimension(&self) -> usize {
            1
        }
        fn bounds(&self, _: usize) -> (f64, f64) {
            (0.0, 1.0)
        }
        fn evaluate(&self, _: &[f64]) -> Result<shepherd_de::Evaluation, PathError> {
            Err(shepherd_geom::CubicSpline::new(&[0.0], &[0.0])
                .unwrap_err()
                .into())
        }
    }

    fn de_config_error() -> ConfigError {
        shepherd_de::De::builder()
            .population(2)
            .build()
            .unwrap_err()
    }

    #[test]
    fn exact_error_accessors_and_messages() {
        let e = ExactError::new(ExactErrorKind::EndpointInside {
            which: "target",
            index: 3,
        });
        assert_eq!(e.to_string(), "the target lies inside circle 3");
        assert_eq!((e.endpoint(), e.circle()), (Some("target"), Some(3)));
        assert!(!e.is_unreachable() && e.circle_count().is_none() && e.source().is_none());
        let e = ExactError::new(ExactErrorKind::TooManyCircles { got: 9, max: 8 });
        assert_eq!(
            e.to_string(),
            "the exact reference takes at most 8 circles, got 9"
        );
        assert_eq!((e.circle_count(), e.circle()), (Some(9), None));
        let e = ExactError::new(ExactErrorKind::Unreachable);
        assert!(e.is_unreachable());
        assert_eq!(e.to_string(), "no collision-free path from start to target");
    }

    #[test]
    fn problem_error_keeps_the_path_error_as_source() {
        let cause = shepherd_geom::PathSampler::with_samples(3, 1).unwrap_err();
        let e = ProblemError::from(cause.clone());
        assert_eq!(e.to_string(), "the way-point sampler could not be built");
        assert_eq!(e.path_error(), Some(&cause));
        assert_eq!(
            e.source().and_then(|s| s.downcast_ref::<PathError>()),
            Some(&cause)
        );
        let e = ProblemError::new(ProblemErrorKind::Samples { got: 1, max: 10 });
        assert_eq!(e.to_string(), "the sample count must be in 2..=10, got 1");
        assert_eq!((e.samples(), e.circle_count()), (Some(1), None));
        assert!(e.source().is_none() && e.path_error().is_none());
    }

    #[test]
    fn plan_error_keeps_its_typed_cause_as_source() {
        let problem = ProblemError::new(ProblemErrorKind::NoWaypoints);
        let e = PlanError::from(problem.clone());
        // Its own layer only: the problem's message is the source's.
        assert_eq!(e.to_string(), "invalid planning problem");
        assert_eq!(e.problem_error(), Some(&problem));
        assert_eq!(
            e.source().and_then(|s| s.downcast_ref::<ProblemError>()),
            Some(&problem)
        );
        let e = PlanError::from(de_config_error());
        assert_eq!(e.to_string(), "invalid DE settings");
        assert_eq!(e.config_error().map(ConfigError::field), Some("population"));
        assert!(e.source().unwrap().downcast_ref::<ConfigError>().is_some());
        let solve = shepherd_de::De::builder()
            .build()
            .unwrap()
            .solve(&Failing, 0)
            .unwrap_err();
        let e = PlanError::new(PlanErrorKind::Solve(solve));
        assert_eq!(e.to_string(), "the DE run failed");
        assert!(e.solve_error().is_some() && e.problem_error().is_none());
        // The whole chain, each layer once.
        let chain: Vec<String> = std::iter::successors(Some(&e as &dyn Error), |e| (*e).source())
            .map(ToString::to_string)
            .collect();
        assert_eq!(
            chain,
            [
                "the DE run failed",
                "the problem's evaluation failed",
                "the path's coordinate spline could not be built",
                "a spline needs at least 2 knots, got 1"
            ]
        );
    }

    #[test]
    fn policy_error_accessors_and_source() {
        let e = PolicyError::setting("samples", "must be in 2..=10");
        assert_eq!(
            e.to_string(),
            "invalid UNSWDST1 setting `samples`: must be in 2..=10"
        );
        assert_eq!(e.field(), Some("samples"));
        assert_eq!(e.reason().as_deref(), Some("must be in 2..=10"));
        assert!(e.source().is_none());
        let cause = de_config_error();
        let e = PolicyError::new(PolicyErrorKind::De {
            field: "population",
            cause: cause.clone(),
        });
        assert_eq!(e.to_string(), "invalid UNSWDST1 setting `population`");
        assert_eq!(e.reason(), Some(cause.to_string()));
        assert_eq!(
            e.source().and_then(|s| s.downcast_ref::<ConfigError>()),
            Some(&cause)
        );
        let e = PolicyError::new(PolicyErrorKind::InvalidBounds);
        assert_eq!((e.field(), e.reason()), (None, None));
        assert_eq!(
            e.to_string(),
            "the field bounds must be finite with min < max"
        );
    }
}
