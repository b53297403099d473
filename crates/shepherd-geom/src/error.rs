//! The crate's errors: opaque structs with a private kind (the workspace's style, after
//! regex-automata's `BuildError`): `Display` says what this layer rejected, `source()` gives
//! the typed cause (a [`PathError`] whose spline failed has the [`SplineError`] as its source).

/// Why a [`CubicSpline`](crate::CubicSpline) could not be built.
///
/// Opaque on purpose: callers only need to know that the input was rejected and to show why
/// (`Display`); the kinds can grow without breaking anyone.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(transparent)]
pub struct SplineError {
    kind: SplineErrorKind,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum SplineErrorKind {
    #[error("a spline needs at least 2 knots, got {0}")]
    TooFewKnots(usize),
    #[error("{knots} knots but {values} values: they must be as many")]
    LengthMismatch { knots: usize, values: usize },
    #[error("knot {0} is not finite")]
    NonFiniteKnot(usize),
    #[error("value {0} is not finite")]
    NonFiniteValue(usize),
    #[error("knots must be strictly increasing, but knot {0} is not greater than the one before")]
    NotIncreasing(usize),
    #[error("the spline's coefficients are not finite (knots too close or values too large)")]
    Overflow,
}

impl SplineError {
    pub(crate) fn new(kind: SplineErrorKind) -> Self {
        Self { kind }
    }
}

/// Why a [`PathSampler`](crate::PathSampler) could not be built or could not sample.
///
/// Opaque like [`SplineError`]: the message says what was wrong; when a coordinate spline
/// could not be built, [`spline_error`](Self::spline_error) (and `source()`) give its
/// [`SplineError`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(transparent)]
pub struct PathError {
    kind: PathErrorKind,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum PathErrorKind {
    #[error("a sampled path needs at least 2 samples, got {0}")]
    TooFewSamples(usize),
    #[error("{waypoints} way-points × {samples} samples is too large a path")]
    TooLarge { waypoints: usize, samples: usize },
    #[error("expected {expected} way-points, got {got}")]
    WaypointCount { expected: usize, got: usize },
    #[error("expected a flat way-point vector of {expected} numbers, got {got}")]
    FlatLength { expected: usize, got: usize },
    #[error("the output buffer holds {got} points, the sampler makes {expected}")]
    OutputLength { expected: usize, got: usize },
    #[error("the start, a way-point or the target is not finite")]
    NonFinite,
    #[error("the path's coordinate spline could not be built")]
    Spline(#[source] SplineError),
}

impl PathError {
    pub(crate) fn new(kind: PathErrorKind) -> Self {
        Self { kind }
    }

    /// The spline's error, if the path failed because a coordinate spline could not be built.
    pub fn spline_error(&self) -> Option<&SplineError> {
        match &self.kind {
            PathErrorKind::Spline(e) => Some(e),
            _ => None,
        }
    }
}

impl From<SplineError> for PathError {
    fn from(e: SplineError) -> Self {
        Self::new(PathErrorKind::Spline(e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;

    #[test]
    fn spline_error_says_why_and_has_no_source() {
        let e = SplineError::new(SplineErrorKind::LengthMismatch {
            knots: 3,
            values: 2,
        });
        assert_eq!(e.to_string(), "3 knots but 2 values: they must be as many");
        assert!(e.source().is_none());
        assert_eq!(
            crate::CubicSpline::new(&[0.0, 0.0], &[1.0, 2.0])
                .unwrap_err()
                .to_string(),
            "knots must be strictly increasing, but knot 1 is not greater than the one before"
        );
    }

    #[test]
    fn path_error_keeps_its_spline_error_as_source() {
        let cause = SplineError::new(SplineErrorKind::Overflow);
        let e = PathError::from(cause.clone());
        // Its own layer only: the spline's message is the source's.
        assert_eq!(
            e.to_string(),
            "the path's coordinate spline could not be built"
        );
        assert_eq!(e.spline_error(), Some(&cause));
        let source = e.source().expect("a source");
        assert_eq!(source.downcast_ref::<SplineError>(), Some(&cause));
        assert!(source.to_string().contains("coefficients are not finite"));
    }

    #[test]
    fn path_errors_of_its_own_have_no_source() {
        let e = crate::PathSampler::with_samples(3, 1).unwrap_err();
        assert_eq!(
            e.to_string(),
            "a sampled path needs at least 2 samples, got 1"
        );
        assert!(e.source().is_none());
        assert!(e.spline_error().is_none());
    }
}
