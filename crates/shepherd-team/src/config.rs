//! A team's settings: the strategy, the rule for strays, and each dog's profile.

use crate::error::{TeamError, TeamErrorKind};
use serde::{Deserialize, Serialize};
use std::fmt;

/// The most dogs a team may have (the acceptance tests run 64).
pub const MAX_DOGS: usize = 256;

/// The largest speed, sensing or exclusion radius a setting may have (`shepherd_flock`'s
/// `MAX_LENGTH`).
pub const MAX_LENGTH: f64 = shepherd_flock::MAX_LENGTH;

/// The longest role hysteresis, in steps.
pub const MAX_HYSTERESIS_STEPS: u32 = 1_000_000;

/// Which team strategy drives the dogs (`[team] strategy` in a scenario file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StrategyKind {
    /// Every dog runs the single-dog rule ([`BaseRule`]) on its own.
    Independent,
    /// Every dog chases the sheep farthest from the goal (a baseline: the dogs collapse onto
    /// the same sheep).
    Farthest,
    /// El-Fiqi et al.'s central roster with its defects fixed: collectors matched to strays
    /// by minimum total distance, drivers on unique slots of a line behind the flock,
    /// hysteresis on role changes.
    Roster,
    /// Collectors matched to the farthest strays (Hungarian), drivers on an arc behind the
    /// flock spanning its width, paired in angle order.
    MatchingArc,
    /// Auletta et al.: static angular sectors about the goal, fixed at the first step.
    SectorsStatic,
    /// Auletta et al.: equal sectors placed from the leader's (dog 0's) angle.
    SectorsLeader,
    /// Auletta et al.: peer-to-peer angular Voronoi sectors between neighbouring dogs.
    SectorsPeer,
    /// Auletta et al.: global target selection (no sectors; no two dogs chase one sheep).
    SectorsGlobal,
    /// Lama & di Bernardo: ignore sheep a nearby dog is closer to; chase the farthest left.
    LocalExclusion,
    /// Pierson & Schwager: the dogs evenly on an arc of width Δ opposite the goal.
    Arc,
    /// The paper's two-stage DE planner for a team (issue 13 §3): the drivers follow one DE
    /// flock path from their arc slots, each collector walks its own DE path to its stray
    /// (`TeamPolicy::with_planner` gives the planner's settings). One dog: the paper's
    /// UNSWDST1 policy.
    Unswdst1,
}

impl StrategyKind {
    /// Every strategy, in the order of the documentation.
    pub const ALL: [StrategyKind; 11] = [
        StrategyKind::Independent,
        StrategyKind::Farthest,
        StrategyKind::Roster,
        StrategyKind::MatchingArc,
        StrategyKind::SectorsStatic,
        StrategyKind::SectorsLeader,
        StrategyKind::SectorsPeer,
        StrategyKind::SectorsGlobal,
        StrategyKind::LocalExclusion,
        StrategyKind::Arc,
        StrategyKind::Unswdst1,
    ];

    /// The name used in files.
    pub fn as_str(&self) -> &'static str {
        match self {
            StrategyKind::Independent => "independent",
            StrategyKind::Farthest => "farthest",
            StrategyKind::Roster => "roster",
            StrategyKind::MatchingArc => "matching_arc",
            StrategyKind::SectorsStatic => "sectors_static",
            StrategyKind::SectorsLeader => "sectors_leader",
            StrategyKind::SectorsPeer => "sectors_peer",
            StrategyKind::SectorsGlobal => "sectors_global",
            StrategyKind::LocalExclusion => "local_exclusion",
            StrategyKind::Arc => "arc",
            StrategyKind::Unswdst1 => "unswdst1",
        }
    }

    /// Whether dogs may have a pinned role under this strategy (the two with collectors and
    /// drivers chosen centrally).
    pub fn takes_pinned_roles(&self) -> bool {
        matches!(self, StrategyKind::Roster | StrategyKind::MatchingArc)
    }
}

impl fmt::Display for StrategyKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Which sheep count as strays to collect, as in the single-dog policies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BaseRule {
    /// Strömbom: every sheep farther than `f(N)` from the GCM.
    Strombom,
    /// UNSWDST: as Strömbom, but sheep in the band between the GCM and the goal are ignored.
    #[default]
    Unswdst,
}

/// A role a dog keeps whatever the strategy would choose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PinnedRole {
    /// Always a collector (idle when there is no stray left for it).
    Collect,
    /// Always a driver.
    Drive,
}

/// One dog's own settings.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DogProfile {
    /// Its step length instead of the model's `δ_s` (`None`: `δ_s`).
    pub speed: Option<f64>,
    /// It sees only the sheep closer than this (`None`: every sheep). Read by the strategies
    /// in which a dog decides alone: independent, farthest, local exclusion.
    pub sensing_radius: Option<f64>,
    /// A role it keeps (roster and matching only).
    pub role: Option<PinnedRole>,
}

/// A team: the strategy, its settings and one profile per dog.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TeamConfig {
    /// The strategy.
    pub strategy: StrategyKind,
    /// Which sheep are strays (and the independent dogs' rule).
    pub base: BaseRule,
    /// One profile per dog, in dog order.
    pub dogs: Vec<DogProfile>,
    /// Roster: a change of the number of collectors waits until the new number has been
    /// wanted this many steps in a row (10).
    pub hysteresis_steps: u32,
    /// Local exclusion: ξ, the distance within which a dog knows another dog (`None`: the
    /// model's `r_s`).
    pub exclusion_radius: Option<f64>,
    /// Arc encirclement: the arc's width Δ in degrees (`None`: from `herd_speed_fraction`).
    pub arc_degrees: Option<f64>,
    /// Arc encirclement: the push of the arc as a fraction of the push of the dogs all on
    /// the drive line (0.5); Δ is the widest arc that keeps it ([`crate::arc_width`]).
    pub herd_speed_fraction: f64,
    /// `unswdst1` with two dogs or more: the team's stage 1 first (every dog walks a DE path
    /// round the sheep's safety circles to its slot behind the flock before the drive
    /// starts; `true`), or straight to stage 2 (`false`).
    #[serde(default = "yes")]
    pub stage1: bool,
}

fn yes() -> bool {
    true
}

impl TeamConfig {
    /// `m` dogs with default profiles under `strategy`, strays by UNSWDST's rule.
    pub fn new(strategy: StrategyKind, m: usize) -> Self {
        Self {
            strategy,
            base: BaseRule::default(),
            dogs: vec![DogProfile::default(); m],
            hysteresis_steps: 10,
            exclusion_radius: None,
            arc_degrees: None,
            herd_speed_fraction: 0.5,
            stage1: true,
        }
    }

    /// Checks every setting: 1 to [`MAX_DOGS`] dogs, speeds and radii finite, positive and at
    /// most [`MAX_LENGTH`], pinned roles only under roster or matching, the arc's width in
    /// (0, 360] degrees, the herd speed fraction in (0, 1].
    pub fn validate(&self) -> Result<(), TeamError> {
        let m = self.dogs.len();
        if m == 0 {
            return Err(TeamError::new(TeamErrorKind::NoDogs));
        }
        if m > MAX_DOGS {
            return Err(TeamError::new(TeamErrorKind::TooManyDogs {
                count: m,
                max: MAX_DOGS,
            }));
        }
        let positive = |v: f64, max: f64| v.is_finite() && v > 0.0 && v <= max;
        for (dog, p) in self.dogs.iter().enumerate() {
            for (field, value) in [("speed", p.speed), ("sensing_radius", p.sensing_radius)] {
                if let Some(value) = value.filter(|&v| !positive(v, MAX_LENGTH)) {
                    return Err(TeamError::new(TeamErrorKind::DogValue {
                        dog,
                        field,
                        value,
                        max: MAX_LENGTH,
                    }));
                }
            }
            if p.role.is_some() && !self.strategy.takes_pinned_roles() {
                return Err(TeamError::new(TeamErrorKind::PinnedRole {
                    dog,
                    strategy: self.strategy.as_str(),
                }));
            }
        }
        let setting = |field, value: f64, min: f64, max: f64| {
            if value.is_finite() && value > min && value <= max {
                Ok(())
            } else {
                Err(TeamError::new(TeamErrorKind::Setting {
                    field,
                    value,
                    min,
                    max,
                }))
            }
        };
        setting(
            "hysteresis_steps",
            f64::from(self.hysteresis_steps),
            -1.0,
            f64::from(MAX_HYSTERESIS_STEPS),
        )?;
        if let Some(xi) = self.exclusion_radius {
            setting("exclusion_radius", xi, 0.0, MAX_LENGTH)?;
        }
        if let Some(deg) = self.arc_degrees {
            setting("arc_degrees", deg, 0.0, 360.0)?;
        }
        setting("herd_speed_fraction", self.herd_speed_fraction, 0.0, 1.0)
    }
}
