//! Errors: opaque structs with a private kind (as rayon's `ThreadPoolBuildError`).

use std::fmt;

/// An invalid setting, found by [`DeBuilder::build`](crate::DeBuilder::build) or, for settings
/// that depend on the problem (dimension, bounds), when a run starts.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError {
    kind: ConfigErrorKind,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum ConfigErrorKind {
    Population(usize),
    ZeroGenerations,
    TooFewEvaluations { max: usize, population: usize },
    ZeroStagnation,
    NoBudget,
    NanTarget,
    PFraction(f64),
    F(f64),
    Cr(f64),
    MemorySize,
    Dimension,
    Bounds { j: usize, lo: f64, hi: f64 },
}

impl ConfigError {
    pub(crate) fn new(kind: ConfigErrorKind) -> Self {
        Self { kind }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ConfigErrorKind as K;
        match &self.kind {
            K::Population(n) => write!(f, "population must be at least 4, got {n}"),
            K::ZeroGenerations => write!(f, "the maximum number of generations must be at least 1"),
            K::TooFewEvaluations { max, population } => write!(
                f,
                "the maximum number of evaluations ({max}) must be at least the population ({population})"
            ),
            K::ZeroStagnation => write!(f, "the stagnation limit must be at least 1 generation"),
            K::NoBudget => write!(f, "set a maximum number of generations or of evaluations"),
            K::NanTarget => write!(f, "the target objective is NaN"),
            K::PFraction(p) => write!(f, "the p-best fraction must be in (0, 1], got {p}"),
            K::F(v) => write!(f, "F must be in (0, 2], got {v}"),
            K::Cr(v) => write!(f, "Cr must be in [0, 1], got {v}"),
            K::MemorySize => write!(f, "the memory size H must be at least 1"),
            K::Dimension => write!(f, "the problem dimension is 0"),
            K::Bounds { j, lo, hi } => write!(
                f,
                "bounds of variable {j} are invalid: [{lo}, {hi}] (need finite lo ≤ hi)"
            ),
        }
    }
}

impl std::error::Error for ConfigError {}

/// Why a run failed: an invalid setting or problem, or an evaluation error of the problem.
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

impl<E: fmt::Display> fmt::Display for SolveError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            SolveErrorKind::Config(c) => write!(f, "invalid setting: {c}"),
            SolveErrorKind::Evaluation(e) => write!(f, "evaluation failed: {e}"),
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
