//! Typed errors of the crate.

use thiserror::Error;

/// Why the exact reference could not be computed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ExactError {
    /// A non-finite start/target or an invalid clearance.
    #[error("invalid input: {0}")]
    InvalidInput(&'static str),
    /// A circle with a non-finite centre or a non-positive (inflated) radius.
    #[error("circle {index} has a non-finite centre or a non-positive radius")]
    InvalidCircle {
        /// Index of the circle.
        index: usize,
    },
    /// The start or the target lies strictly inside an (inflated) circle.
    #[error("the {which} lies inside circle {index}")]
    EndpointInside {
        /// `"start"` or `"target"`.
        which: &'static str,
        /// Index of the circle.
        index: usize,
    },
    /// More circles than [`MAX_EXACT_CIRCLES`](crate::MAX_EXACT_CIRCLES) (the visibility
    /// graph costs O(n³) time and O(n²) memory).
    #[error("the exact reference takes at most {max} circles, got {got}")]
    TooManyCircles {
        /// The number of circles given.
        got: usize,
        /// The largest supported number.
        max: usize,
    },
    /// The circles separate the start from the target.
    #[error("no collision-free path from start to target")]
    Unreachable,
}

/// Why a [`PathProblem`](crate::PathProblem) could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProblemError {
    /// The field bounds are not finite or empty (`min < max` needed on both axes).
    #[error("the field bounds must be finite with min < max")]
    InvalidBounds,
    /// The start or the target is not finite or lies outside the field.
    #[error("the {0} must be finite and inside the field")]
    EndpointOutside(&'static str),
    /// `D = 0` way-points: there is nothing to optimise.
    #[error("at least one way-point is needed")]
    NoWaypoints,
    /// The sample count is below 2 or above [`MAX_SAMPLES`](crate::MAX_SAMPLES).
    #[error("the sample count must be in 2..={max}, got {got}")]
    Samples {
        /// The requested count.
        got: usize,
        /// The largest supported count.
        max: usize,
    },
    /// A circle (or sheep position) with a non-finite centre, or a radius that is not finite
    /// and positive.
    #[error("circle {index} must have a finite centre and a finite positive radius")]
    InvalidCircle {
        /// Index of the circle (sheep first, then obstacles, in stage 1).
        index: usize,
    },
    /// More circles (stage 1: sheep + obstacles) than [`MAX_CIRCLES`](crate::MAX_CIRCLES).
    #[error("at most {max} circles (sheep + obstacles) per problem, got {got}")]
    TooManyCircles {
        /// The number of circles given.
        got: usize,
        /// The largest supported number.
        max: usize,
    },
    /// The flock radius is not finite and ≥ 0.
    #[error("the flock radius must be finite and >= 0")]
    InvalidFlockRadius,
    /// The way-point sampler could not be built.
    #[error(transparent)]
    Sampler(#[from] shepherd_geom::PathError),
}

/// Why a plan failed.
#[derive(Debug, Error)]
pub enum PlanError {
    /// The problem could not be built.
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// The DE settings are invalid.
    #[error("invalid DE settings: {0}")]
    Config(#[from] shepherd_de::ConfigError),
    /// The DE run failed (a sampler error on a malformed vector; not expected).
    #[error("the DE run failed: {0}")]
    Solve(String),
}
