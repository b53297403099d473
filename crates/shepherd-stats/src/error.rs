//! The crate's error: an opaque struct with a private kind (the workspace's style, after
//! regex-automata's `BuildError`). `Display` says what this crate rejected; there is no lower
//! layer, so there is never a `source()`.

/// Why a statistic could not be computed from its input.
///
/// Opaque on purpose: callers only need to know that the input was rejected and to show why
/// (`Display`); the kinds can grow without breaking anyone. Every function of the crate
/// returns it instead of a NaN or a panic.
///
/// ```
/// let e = shepherd_stats::wilson_95(3, 0).unwrap_err();
/// assert_eq!(e.to_string(), "a proportion needs at least one trial, got n = 0");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(transparent)]
pub struct StatsError {
    kind: StatsErrorKind,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum StatsErrorKind {
    #[error("a proportion needs at least one trial, got n = 0")]
    NoTrials,
    #[error("{successes} successes out of {n} trials: successes cannot exceed trials")]
    TooManySuccesses { successes: u64, n: u64 },
    #[error("confidence level {0} is not strictly between 0 and 1")]
    Confidence(f64),
    #[error("the {0} is empty")]
    Empty(&'static str),
    #[error("value {index} of the {what} is not finite")]
    NonFinite { what: &'static str, index: usize },
    #[error("quantile probability {0} is not in [0, 1]")]
    Probability(f64),
    #[error("p-value {index} ({value}) is not in [0, 1]")]
    PValue { index: usize, value: f64 },
    #[error("a bootstrap needs at least one resample, got 0")]
    NoResamples,
}

impl StatsError {
    pub(crate) fn new(kind: StatsErrorKind) -> Self {
        Self { kind }
    }
}

/// Checks that `data` is non-empty and finite; `what` names it in the error ("sample", "first
/// sample", ...).
pub(crate) fn check_sample(data: &[f64], what: &'static str) -> Result<(), StatsError> {
    if data.is_empty() {
        return Err(StatsError::new(StatsErrorKind::Empty(what)));
    }
    match data.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(StatsError::new(StatsErrorKind::NonFinite { what, index })),
        None => Ok(()),
    }
}

/// Checks that a confidence level is finite and strictly between 0 and 1.
pub(crate) fn check_confidence(confidence: f64) -> Result<(), StatsError> {
    if confidence > 0.0 && confidence < 1.0 {
        Ok(())
    } else {
        Err(StatsError::new(StatsErrorKind::Confidence(confidence)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;

    #[test]
    fn messages_name_the_input_and_there_is_no_source() {
        let e = check_sample(&[1.0, f64::NAN], "first sample").unwrap_err();
        assert_eq!(e.to_string(), "value 1 of the first sample is not finite");
        assert!(e.source().is_none());
        let e = check_sample(&[], "sample").unwrap_err();
        assert_eq!(e.to_string(), "the sample is empty");
        assert!(check_sample(&[0.0, -1.0], "sample").is_ok());
    }

    #[test]
    fn confidence_must_be_strictly_inside_the_unit_interval() {
        for bad in [0.0, 1.0, -0.5, 1.5, f64::NAN, f64::INFINITY] {
            let e = check_confidence(bad).unwrap_err();
            assert!(e.to_string().starts_with("confidence level"), "{e}");
        }
        assert!(check_confidence(0.95).is_ok());
        assert!(check_confidence(1e-9).is_ok());
    }
}
