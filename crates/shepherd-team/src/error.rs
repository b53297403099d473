//! The crate's error: an opaque struct with a private kind (the workspace's style, after
//! regex-automata's `BuildError`). `Display` says what this crate rejected; the one lower
//! layer is the planner's settings (`unswdst1`), whose `PolicyError` is then the `source()`.

/// A team's settings were rejected ([`crate::TeamConfig::validate`], or the `unswdst1`
/// strategy's planner settings, [`crate::TeamPolicy::with_planner`]).
///
/// ```
/// use shepherd_team::{DogProfile, StrategyKind, TeamConfig};
///
/// let mut c = TeamConfig::new(StrategyKind::Roster, 2);
/// c.dogs[1] = DogProfile { speed: Some(-1.0), ..DogProfile::default() };
/// let e = c.validate().unwrap_err();
/// assert_eq!(e.field(), "speed");
/// assert_eq!(e.dog(), Some(1));
/// assert_eq!(e.to_string(), "dog 1: speed must be finite and in (0, 1000000], got -1");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(transparent)]
pub struct TeamError {
    kind: TeamErrorKind,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum TeamErrorKind {
    #[error("a team needs at least one dog")]
    NoDogs,
    #[error("{count} dogs are more than a team may have ({max})")]
    TooManyDogs { count: usize, max: usize },
    #[error("dog {dog}: {field} must be finite and in (0, {max}], got {value}")]
    DogValue {
        dog: usize,
        field: &'static str,
        value: f64,
        max: f64,
    },
    #[error("dog {dog}: a pinned role needs strategy \"roster\" or \"matching_arc\", not \"{strategy}\"")]
    PinnedRole { dog: usize, strategy: &'static str },
    #[error("the unswdst1 strategy's planner settings were rejected")]
    Planner(#[source] shepherd_planning::PolicyError),
    #[error("{field} must be finite and in ({min}, {max}], got {value}")]
    Setting {
        field: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
}

impl TeamError {
    pub(crate) fn new(kind: TeamErrorKind) -> Self {
        Self { kind }
    }

    /// The setting that was rejected, as named in a scenario file (`speed`,
    /// `sensing_radius`, `role`, `hysteresis_steps`, `exclusion_radius`, `arc_degrees`,
    /// `herd_speed_fraction`; `dogs` for the team's size; for the `unswdst1` strategy's
    /// planner settings, the [`PolicyError`](shepherd_planning::PolicyError)'s field, or
    /// `planner` when it names none).
    pub fn field(&self) -> &'static str {
        match &self.kind {
            TeamErrorKind::Planner(e) => e.field().unwrap_or("planner"),
            TeamErrorKind::NoDogs | TeamErrorKind::TooManyDogs { .. } => "dogs",
            TeamErrorKind::DogValue { field, .. } | TeamErrorKind::Setting { field, .. } => field,
            TeamErrorKind::PinnedRole { .. } => "role",
        }
    }

    /// The dog whose setting was rejected, if it was one dog's.
    pub fn dog(&self) -> Option<usize> {
        match &self.kind {
            TeamErrorKind::DogValue { dog, .. } | TeamErrorKind::PinnedRole { dog, .. } => {
                Some(*dog)
            }
            _ => None,
        }
    }
}
