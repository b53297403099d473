//! The crate's errors: opaque structs with a private kind (the workspace's style, after
//! regex-automata's `BuildError`). `Display` says what this layer rejected; a [`SetupError`]
//! caused by an invalid parameter has the [`ParamsError`] as its `source()`.

use crate::scene::AgentKind;

/// A parameter that failed [`ModelParams::validate`](crate::ModelParams::validate).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid model parameter `{field}` = {value}: {reason}")]
pub struct ParamsError {
    pub(crate) field: &'static str,
    pub(crate) value: f64,
    pub(crate) reason: &'static str,
}

impl ParamsError {
    pub(crate) fn new(field: &'static str, value: f64, reason: &'static str) -> Self {
        Self {
            field,
            value,
            reason,
        }
    }

    /// The field's name, as in [`ModelParams`](crate::ModelParams) and its serialised form.
    pub fn field(&self) -> &'static str {
        self.field
    }

    /// The offending value (for `neighbours`, the fraction or the count).
    pub fn value(&self) -> f64 {
        self.value
    }

    /// What is wrong with it, e.g. `"must be positive"`.
    pub fn reason(&self) -> &'static str {
        self.reason
    }
}

/// Why a [`Setup`](crate::Setup) was rejected.
///
/// [`params_error`](Self::params_error) (and `source()`) give the invalid parameter;
/// [`agent`](Self::agent) and [`obstacle`](Self::obstacle) the agent and obstacle at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(transparent)]
pub struct SetupError {
    kind: SetupErrorKind,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum SetupErrorKind {
    #[error("the model parameters are invalid")]
    Params(#[source] ParamsError),
    #[error("the flock is empty (N must be at least 1)")]
    NoSheep,
    #[error("there is no dog")]
    NoDog,
    #[error("{kind:?} {index} has a non-finite position")]
    NonFiniteAgent { kind: AgentKind, index: usize },
    #[error("{kind:?} {index} starts inside obstacle {obstacle}")]
    AgentInsideObstacle {
        kind: AgentKind,
        index: usize,
        obstacle: usize,
    },
    #[error("{kind:?} {index} starts outside the paddock")]
    AgentOutsideField { kind: AgentKind, index: usize },
    #[error("obstacle {0} is invalid (non-finite centre, or radius not finite and ≥ 0)")]
    InvalidObstacle(usize),
    #[error("the goal is invalid (non-finite centre, or radius not finite and ≥ 0)")]
    InvalidGoal,
    #[error("the goal's centre is inside obstacle {0}")]
    GoalInsideObstacle(usize),
    #[error("the paddock is invalid (corners not finite, or min > max)")]
    InvalidField,
}

impl SetupError {
    pub(crate) fn new(kind: SetupErrorKind) -> Self {
        Self { kind }
    }

    /// The invalid model parameter, if that is what was wrong.
    pub fn params_error(&self) -> Option<&ParamsError> {
        match &self.kind {
            SetupErrorKind::Params(e) => Some(e),
            _ => None,
        }
    }

    /// The agent at fault (its kind and index): a non-finite position, or a start outside the
    /// paddock or inside an obstacle.
    pub fn agent(&self) -> Option<(AgentKind, usize)> {
        use SetupErrorKind as K;
        match self.kind {
            K::NonFiniteAgent { kind, index }
            | K::AgentOutsideField { kind, index }
            | K::AgentInsideObstacle { kind, index, .. } => Some((kind, index)),
            _ => None,
        }
    }

    /// The obstacle at fault: invalid itself, or containing an agent's start or the goal's
    /// centre.
    pub fn obstacle(&self) -> Option<usize> {
        use SetupErrorKind as K;
        match self.kind {
            K::AgentInsideObstacle { obstacle, .. }
            | K::InvalidObstacle(obstacle)
            | K::GoalInsideObstacle(obstacle) => Some(obstacle),
            _ => None,
        }
    }
}

impl From<ParamsError> for SetupError {
    fn from(e: ParamsError) -> Self {
        Self::new(SetupErrorKind::Params(e))
    }
}

/// Why a spawner ([`spawn_uniform`](crate::spawn_uniform), [`spawn_clusters`](crate::spawn_clusters),
/// [`spawn_line`](crate::spawn_line)) failed: an invalid rectangle or pattern, or too many draws
/// inside obstacles ([`placed`](Self::placed) says how far it got).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(transparent)]
pub struct SpawnError {
    kind: SpawnErrorKind,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum SpawnErrorKind {
    #[error("the spawn rectangle is invalid")]
    InvalidRectangle,
    #[error("the spawn pattern is invalid: {0}")]
    InvalidPattern(&'static str),
    #[error("could not place sheep {placed} outside the obstacles after {attempts} draws")]
    TooManyRejections { placed: usize, attempts: u64 },
}

impl SpawnError {
    pub(crate) fn new(kind: SpawnErrorKind) -> Self {
        Self { kind }
    }

    /// Sheep placed before giving up, if too many draws fell inside obstacles (the rectangle is
    /// (nearly) covered by them); `None` for an invalid rectangle or pattern.
    pub fn placed(&self) -> Option<usize> {
        match self.kind {
            SpawnErrorKind::TooManyRejections { placed, .. } => Some(placed),
            SpawnErrorKind::InvalidRectangle | SpawnErrorKind::InvalidPattern(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;

    #[test]
    fn params_error_accessors_and_message() {
        let e = ParamsError::new("sheep_step", -1.0, "must not be negative");
        assert_eq!(
            (e.field(), e.value(), e.reason()),
            ("sheep_step", -1.0, "must not be negative")
        );
        assert_eq!(
            e.to_string(),
            "invalid model parameter `sheep_step` = -1: must not be negative"
        );
        assert!(e.source().is_none());
    }

    #[test]
    fn setup_error_keeps_the_params_error_as_source() {
        let cause = ParamsError::new("dog_step", 0.0, "must be positive");
        let e = SetupError::from(cause.clone());
        // Its own layer only: the parameter's message is the source's.
        assert_eq!(e.to_string(), "the model parameters are invalid");
        assert_eq!(e.params_error(), Some(&cause));
        assert_eq!(
            e.source().and_then(|s| s.downcast_ref::<ParamsError>()),
            Some(&cause)
        );
        assert_eq!((e.agent(), e.obstacle()), (None, None));
    }

    #[test]
    fn setup_error_accessors_and_messages() {
        let e = SetupError::new(SetupErrorKind::AgentInsideObstacle {
            kind: AgentKind::Dog,
            index: 0,
            obstacle: 2,
        });
        assert_eq!(e.to_string(), "Dog 0 starts inside obstacle 2");
        assert_eq!(e.agent(), Some((AgentKind::Dog, 0)));
        assert_eq!(e.obstacle(), Some(2));
        assert!(e.source().is_none() && e.params_error().is_none());
        let e = SetupError::new(SetupErrorKind::GoalInsideObstacle(1));
        assert_eq!(e.to_string(), "the goal's centre is inside obstacle 1");
        assert_eq!((e.agent(), e.obstacle()), (None, Some(1)));
        let e = SetupError::new(SetupErrorKind::AgentOutsideField {
            kind: AgentKind::Sheep,
            index: 3,
        });
        assert_eq!(e.to_string(), "Sheep 3 starts outside the paddock");
        assert_eq!(
            (e.agent(), e.obstacle()),
            (Some((AgentKind::Sheep, 3)), None)
        );
        let e = SetupError::new(SetupErrorKind::NoSheep);
        assert_eq!(e.to_string(), "the flock is empty (N must be at least 1)");
        assert_eq!((e.agent(), e.obstacle()), (None, None));
    }

    #[test]
    fn spawn_error_accessors_and_messages() {
        let e = SpawnError::new(SpawnErrorKind::TooManyRejections {
            placed: 4,
            attempts: 6000,
        });
        assert_eq!(
            e.to_string(),
            "could not place sheep 4 outside the obstacles after 6000 draws"
        );
        assert_eq!(e.placed(), Some(4));
        assert!(e.source().is_none());
        let e = SpawnError::new(SpawnErrorKind::InvalidRectangle);
        assert_eq!(e.to_string(), "the spawn rectangle is invalid");
        assert_eq!(e.placed(), None);
    }
}
