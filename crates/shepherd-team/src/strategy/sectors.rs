//! Angular sectors about the goal (Auletta, Fiore, Richardson & di Bernardo, "Herding
//! stochastic autonomous agents via local control rules and online target selection
//! strategies", arXiv 2010.00386; Autonomous Robots 46, 2022): the plane is cut into angular
//! sectors about the goal, one per herder, and each herder chases the target (sheep outside
//! the goal region) of its sector farthest from the goal. Four target-selection rules.
//!
//! Decisions where the rule leaves a choice (ours): a herder with no target in its sector is
//! idle (stays); a sheep's sector is by its angle about the goal; the push point is the
//! model's collecting point behind the sheep on the ray from the goal.

use crate::geometry::{angle_about, farthest_first, wrap_angle};
use crate::strategy::{chase, State};
use shepherd_flock::{DogRecord, WorldView};
use std::f64::consts::{PI, TAU};

/// Static sectors: the flock's angular extent about the goal at the first step, cut into `M`
/// equal sectors; sector `k` belongs to the `k`-th dog in angle order at that step.
#[derive(Debug, Clone)]
pub(crate) struct StaticSectors {
    /// The extent's first edge (absolute angle about the goal).
    from: f64,
    /// Each sector's width (radians, > 0).
    width: f64,
    /// The sector of each dog.
    sector_of_dog: Vec<usize>,
}

/// **Static arena partitioning**: the sectors are fixed at the first step (see
/// [`StaticSectors`]); a sheep that later leaves the extent belongs to the nearer edge
/// sector.
pub(crate) fn plan_static(w: &WorldView<'_>, state: &mut State, out: &mut [DogRecord]) {
    let goal = w.goal.region.center;
    let m = w.dogs.len();
    let sectors = state.static_sectors.get_or_insert_with(|| {
        let base = angle_about(w.gcm, goal);
        let rel = |p| wrap_angle(angle_about(p, goal) - base);
        let (lo, hi) = w.sheep.iter().fold((0.0f64, 0.0f64), |(lo, hi), &s| {
            (lo.min(rel(s)), hi.max(rel(s)))
        });
        let width = ((hi - lo) / m as f64).max(1e-9);
        let mut order: Vec<(usize, f64)> = w.dogs.iter().map(|&d| rel(d)).enumerate().collect();
        order.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
        let mut sector_of_dog = vec![0; m];
        for (k, (d, _)) in order.into_iter().enumerate() {
            sector_of_dog[d] = k;
        }
        StaticSectors {
            from: base + lo,
            width,
            sector_of_dog,
        }
    });
    let span = sectors.width * m as f64;
    let sector_of = |s| {
        // t in [0, 2π) anticlockwise from the first edge; a sheep beyond the extent belongs
        // to the nearer edge sector.
        let t = (angle_about(s, goal) - sectors.from).rem_euclid(TAU);
        if t < span {
            ((t / sectors.width) as usize).min(m - 1)
        } else if t - span < TAU - t {
            m - 1
        } else {
            0
        }
    };
    let mut best: Vec<Option<(usize, f64)>> = vec![None; m];
    for (i, &s) in w.sheep.iter().enumerate() {
        if w.goal.within(s) {
            continue;
        }
        let k = sector_of(s);
        let d2 = s.distance_squared(goal);
        if best[k].is_none_or(|(_, b)| d2 > b) {
            best[k] = Some((i, d2));
        }
    }
    for (d, rec) in out.iter_mut().enumerate() {
        let k = sectors.sector_of_dog[d];
        let from = sectors.from + sectors.width * k as f64;
        *rec = best[k].map_or_else(DogRecord::default, |(i, _)| chase(w, i));
        rec.sector = Some([from, from + sectors.width]);
    }
}

/// **Dynamic leader–follower**: `M` equal sectors of `2π/M`, the leader's (dog 0's)
/// centred on its angle about the goal; the followers take the others in anticlockwise
/// order of their angle from the leader's.
pub(crate) fn plan_leader(w: &WorldView<'_>, out: &mut [DogRecord]) {
    let goal = w.goal.region.center;
    let m = w.dogs.len();
    let width = TAU / m as f64;
    let start = angle_about(w.dogs[0], goal) - width / 2.0;
    let offset = |p| (angle_about(p, goal) - start).rem_euclid(TAU);
    let mut followers: Vec<(usize, f64)> = (1..m).map(|d| (d, offset(w.dogs[d]))).collect();
    followers.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
    let mut sector_of_dog = vec![0; m];
    for (k, (d, _)) in followers.into_iter().enumerate() {
        sector_of_dog[d] = k + 1;
    }
    let sector_of = |s| ((offset(s) / width) as usize).min(m - 1);
    chase_in_sectors(
        w,
        &sector_of_dog,
        sector_of,
        |k| {
            let from = start + width * k as f64;
            [from, from + width]
        },
        out,
    );
}

/// **Dynamic peer-to-peer** (angular Voronoi): each herder's sector holds the angles about
/// the goal nearer (angularly) to its own than to any other herder's, so its edges are the
/// bisectors with its angular neighbours. One herder: the whole circle. Herders at the same
/// angle: the lower index takes the sector.
pub(crate) fn plan_peer(w: &WorldView<'_>, out: &mut [DogRecord]) {
    let goal = w.goal.region.center;
    let m = w.dogs.len();
    let angles: Vec<f64> = w.dogs.iter().map(|&d| angle_about(d, goal)).collect();
    let nearest = |a: f64| {
        let mut best = (0, f64::INFINITY);
        for (d, &b) in angles.iter().enumerate() {
            let gap = wrap_angle(a - b).abs();
            if gap < best.1 {
                best = (d, gap);
            }
        }
        best.0
    };
    let sector_of_dog: Vec<usize> = (0..m).collect();
    // Edges: half-way to the angular neighbours on either side.
    let bounds = |d: usize| {
        if m == 1 {
            return [angles[0] - PI, angles[0] + PI];
        }
        let (mut ccw, mut cw) = (TAU, TAU);
        for (e, &b) in angles.iter().enumerate() {
            if e == d {
                continue;
            }
            let up = (b - angles[d]).rem_euclid(TAU);
            let down = (angles[d] - b).rem_euclid(TAU);
            if up > 0.0 {
                ccw = ccw.min(up);
            }
            if down > 0.0 {
                cw = cw.min(down);
            }
        }
        [angles[d] - cw / 2.0, angles[d] + ccw / 2.0]
    };
    chase_in_sectors(
        w,
        &sector_of_dog,
        |s| nearest(angle_about(s, goal)),
        bounds,
        out,
    );
}

/// **Global target selection**: no sectors; the targets are taken farthest from the goal
/// first, each by the nearest herder still free, so no two herders chase one target.
pub(crate) fn plan_global(w: &WorldView<'_>, out: &mut [DogRecord]) {
    let m = w.dogs.len();
    // Only the M farthest matter.
    let targets = farthest_first(w, m);
    let mut free: Vec<bool> = vec![true; m];
    for (i, _) in targets {
        let s = w.sheep[i];
        let dog = (0..m).filter(|&d| free[d]).min_by(|&a, &b| {
            w.dogs[a]
                .distance_squared(s)
                .total_cmp(&w.dogs[b].distance_squared(s))
                .then(a.cmp(&b))
        });
        if let Some(d) = dog {
            free[d] = false;
            out[d] = chase(w, i);
        }
    }
    // Fewer targets than dogs: the others are idle (the default record).
}

/// Each dog chases the farthest target from the goal in its sector.
fn chase_in_sectors(
    w: &WorldView<'_>,
    sector_of_dog: &[usize],
    sector_of: impl Fn(shepherd_flock::Vec2) -> usize,
    bounds: impl Fn(usize) -> [f64; 2],
    out: &mut [DogRecord],
) {
    let m = w.dogs.len();
    let goal = w.goal.region.center;
    let mut best: Vec<Option<(usize, f64)>> = vec![None; m];
    for (i, &s) in w.sheep.iter().enumerate() {
        if w.goal.within(s) {
            continue;
        }
        let k = sector_of(s);
        let d2 = s.distance_squared(goal);
        if best[k].is_none_or(|(_, b)| d2 > b) {
            best[k] = Some((i, d2));
        }
    }
    for (d, rec) in out.iter_mut().enumerate() {
        let k = sector_of_dog[d];
        *rec = best[k].map_or_else(DogRecord::default, |(i, _)| chase(w, i));
        rec.sector = Some(bounds(k));
    }
}
