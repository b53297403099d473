//! The strategies: each fills one [`DogRecord`] per dog from the start-of-step world.

mod arc;
mod central;
mod exclusion;
mod independent;
mod sectors;
pub(crate) mod unswdst1;

pub use arc::arc_width;
pub use unswdst1::{collector_circles, CollectorScene, Unswdst1TeamStats, PATH_CIRCLES};

use crate::config::{StrategyKind, TeamConfig};
use shepherd_flock::{DogRecord, DogRole, WorldView};

/// What a strategy remembers between steps.
#[derive(Debug, Clone, Default)]
pub(crate) struct State {
    /// Roster: the number of collectors in force, and for how many steps in a row another
    /// number has been wanted.
    pub(crate) roster_collectors: Option<usize>,
    pub(crate) roster_pending: u32,
    /// Every strategy: each dog's role in the last step (the roster's switching cost).
    pub(crate) previous_roles: Vec<DogRole>,
    /// Static sectors: fixed at the first step.
    pub(crate) static_sectors: Option<sectors::StaticSectors>,
}

/// One record per dog of `w` into `out` (cleared first).
pub(crate) fn plan(
    w: &WorldView<'_>,
    config: &TeamConfig,
    state: &mut State,
    out: &mut Vec<DogRecord>,
) {
    out.clear();
    out.resize(w.dogs.len(), DogRecord::default());
    if w.sheep.is_empty() || w.dogs.is_empty() {
        return;
    }
    match config.strategy {
        StrategyKind::Independent => independent::plan(w, config, out),
        StrategyKind::Farthest => independent::plan_farthest(w, config, out),
        StrategyKind::Roster => central::plan(w, config, state, central::Formation::Line, out),
        StrategyKind::MatchingArc => central::plan(w, config, state, central::Formation::Arc, out),
        StrategyKind::SectorsStatic => sectors::plan_static(w, state, out),
        StrategyKind::SectorsLeader => sectors::plan_leader(w, out),
        StrategyKind::SectorsPeer => sectors::plan_peer(w, out),
        StrategyKind::SectorsGlobal => sectors::plan_global(w, out),
        StrategyKind::LocalExclusion => exclusion::plan(w, config, out),
        StrategyKind::Arc => arc::plan(w, config, out),
        // Planned by `TeamPolicy` with the policy stream (`unswdst1::Unswdst1Team`).
        StrategyKind::Unswdst1 => {}
    }
    state.previous_roles.clear();
    state.previous_roles.extend(out.iter().map(|r| r.role));
}

/// A record chasing sheep `i` (role collect, its push point as target).
pub(crate) fn chase(w: &WorldView<'_>, i: usize) -> DogRecord {
    DogRecord {
        role: DogRole::Collect,
        sheep: Some(i),
        target: Some(crate::geometry::push_point(w, w.sheep[i])),
        ..DogRecord::default()
    }
}
