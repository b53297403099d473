//! The two central strategies: a roster of collectors and drivers chosen each step by one
//! planner that sees every dog and sheep.

use crate::assign::bounded_assignment;
use crate::config::{PinnedRole, TeamConfig};
use crate::geometry::{
    arc_slots, drive_frame, lateral_width, line_slots, pair_in_angle_order, strays,
};
use crate::strategy::State;
use shepherd_flock::{DogRecord, DogRole, Vec2, WorldView};

/// Where the drivers stand.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Formation {
    /// **Central roster** (El-Fiqi, Campbell, Elsayed, Perry & Abbass 2020, "The limits of
    /// reactive shepherding approaches for swarm guidance", IEEE Access 8:214658; their C++
    /// library's multi-dog mode) with the defects the issue lists fixed:
    /// - collectors are matched to the strays by minimum total distance (Hungarian), not taken
    ///   in dog-index order; a dog that drove in the last step costs `f(N)` more as a
    ///   collector, so the matching does not swap roles for a small gain;
    /// - the drivers' slots come from the slot geometry of this step (a line across the drive
    ///   direction through the driving point, `2·f(N)/D` apart for `D` drivers, so the line
    ///   spans the herd zone), not from a reference dog's current position, and every driver
    ///   has its own slot, paired in angle order about the GCM, whatever the parity;
    /// - hysteresis: the number of collectors changes only after the new number has been
    ///   wanted `hysteresis_steps` steps in a row (at once when fewer strays are left);
    /// - π is `std::f64::consts::PI`; with no sheep the dogs are idle (no NaN).
    Line,
    /// **Matching + driving arc** (the HerdSim-style controller): collectors to the
    /// farthest strays by optimal assignment (Hungarian, no switching cost, no hysteresis);
    /// drivers evenly on the arc about the GCM through the driving point, centred behind the
    /// flock and wide enough that its chord spans the flock's width across the drive direction
    /// plus `2·r_a` (at most a half circle), paired with the slots in angle order about the
    /// GCM so their paths never cross.
    Arc,
}

/// Collectors, drivers and slots for every dog.
///
/// The number of collectors wanted is the number of strays (UNSWDST's or Strömbom's rule),
/// at most the dogs that may collect, and with two or more dogs at least one dog is left to
/// drive unless every dog is pinned to collect. Pinned collectors are matched first (their
/// cost is lowered by a constant larger than any distance); a pinned collector left without
/// a stray is idle; pinned drivers always drive.
pub(crate) fn plan(
    w: &WorldView<'_>,
    config: &TeamConfig,
    state: &mut State,
    formation: Formation,
    out: &mut [DogRecord],
) {
    let m = w.dogs.len();
    let pinned = |d: usize| config.dogs.get(d).and_then(|p| p.role);
    let may_collect: Vec<usize> = (0..m)
        .filter(|&d| pinned(d) != Some(PinnedRole::Drive))
        .collect();
    let pinned_collectors = (0..m)
        .filter(|&d| pinned(d) == Some(PinnedRole::Collect))
        .count();
    let free = may_collect.len() - pinned_collectors;
    let stray_list = strays(w, config.base);
    // Keep a driver when there are two dogs or more and one of them is free to drive.
    let keep_driver = m >= 2 && free > 0 && pinned_collectors + free == m;
    let capacity = may_collect.len() - usize::from(keep_driver);
    let wanted = stray_list.len().min(capacity);
    let k = match formation {
        Formation::Arc => wanted,
        Formation::Line => roster_count(state, wanted, stray_list.len(), config.hysteresis_steps),
    };
    let f = w.herd_radius();
    // Rows: the k farthest strays; columns: the dogs that may collect.
    let costs: Vec<Vec<f64>> = stray_list[..k]
        .iter()
        .map(|&i| {
            let p = w.collecting_point(i);
            may_collect
                .iter()
                .map(|&d| {
                    let mut c = w.dogs[d].distance(p);
                    if pinned(d) == Some(PinnedRole::Collect) {
                        c -= PINNED_BONUS;
                    }
                    let drove = state.previous_roles.get(d) == Some(&DogRole::Drive);
                    if formation == Formation::Line && drove {
                        c += f;
                    }
                    c
                })
                .collect()
        })
        .collect();
    let columns = bounded_assignment(&costs).unwrap_or_default();
    let mut collector_of = vec![None; m];
    for (row, &col) in columns.iter().enumerate() {
        let i = stray_list[row];
        collector_of[may_collect[col]] = Some(i);
    }
    let mut drivers = Vec::new();
    for d in 0..m {
        out[d] = match (collector_of[d], pinned(d)) {
            (Some(i), _) => DogRecord {
                role: DogRole::Collect,
                sheep: Some(i),
                target: Some(w.collecting_point(i)),
                ..DogRecord::default()
            },
            (None, Some(PinnedRole::Collect)) => DogRecord::default(),
            (None, _) => {
                drivers.push(d);
                DogRecord::default()
            }
        };
    }
    place_drivers(w, formation, &drivers, out);
}

/// Lowers a pinned collector's cost so the matching takes it first.
const PINNED_BONUS: f64 = 1e8;

/// The roster's collector count with hysteresis.
fn roster_count(state: &mut State, wanted: usize, available: usize, steps: u32) -> usize {
    let current = match state.roster_collectors {
        None => wanted,
        Some(c) => c.min(available),
    };
    let next = if wanted == current {
        state.roster_pending = 0;
        current
    } else {
        state.roster_pending += 1;
        if state.roster_pending >= steps {
            state.roster_pending = 0;
            wanted
        } else {
            current
        }
    };
    state.roster_collectors = Some(next);
    next
}

/// Slots for `drivers` and their records.
fn place_drivers(
    w: &WorldView<'_>,
    formation: Formation,
    drivers: &[usize],
    out: &mut [DogRecord],
) {
    if drivers.is_empty() {
        return;
    }
    let frame = drive_frame(w);
    let count = drivers.len();
    let pd = w.driving_point();
    let slots: Vec<Vec2> = match formation {
        Formation::Line => {
            let spacing = 2.0 * w.herd_radius() / count as f64;
            line_slots(pd, frame, count, spacing)
        }
        Formation::Arc => {
            let radius = pd.distance(w.gcm).max(w.params.sheep_sheep_range);
            let half = (lateral_width(w, frame) / 2.0 + w.params.sheep_sheep_range) / radius;
            let width = 2.0 * half.min(1.0).asin();
            arc_slots(w.gcm, frame, count, radius, width)
        }
    };
    let positions: Vec<Vec2> = drivers.iter().map(|&d| w.dogs[d]).collect();
    let pairing = pair_in_angle_order(&positions, &slots, w.gcm, frame);
    for (&d, &slot) in drivers.iter().zip(&pairing) {
        out[d] = DogRecord {
            role: DogRole::Drive,
            target: Some(slots[slot]),
            slot: Some(slot),
            ..DogRecord::default()
        };
    }
}
