//! Shared geometry of the strategies: angles, strays, the push point behind a sheep, the
//! sheep a dog senses, driver slots and the angle-order pairing of dogs and slots.

use crate::config::BaseRule;
use shepherd_flock::{in_unswdst_band, unit, Vec2, WorldView};
use std::f64::consts::{PI, TAU};

/// `a` wrapped into `(−π, π]`.
pub fn wrap_angle(a: f64) -> f64 {
    let r = a.rem_euclid(TAU);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// The angle of `p` about `center` (`atan2`, in `(−π, π]`; 0 when they coincide).
pub fn angle_about(p: Vec2, center: Vec2) -> f64 {
    let d = p - center;
    d.y.atan2(d.x)
}

/// The point a dog heads for to push `sheep` towards `goal`: the model's collecting point
/// behind the sheep, on the ray from the goal through it (`r_a` behind it in Strömbom's
/// model, `1 + r_a` in the authors'). The sheep itself if it is on the goal.
pub fn push_point(w: &WorldView<'_>, sheep: Vec2) -> Vec2 {
    w.params.collecting_point(sheep, w.goal.region.center)
}

/// The strays under `base`: sheep farther than `f(N)` from the GCM (outside UNSWDST's band
/// for [`BaseRule::Unswdst`]), farthest first (ties: lower index first).
pub fn strays(w: &WorldView<'_>, base: BaseRule) -> Vec<usize> {
    let f = w.herd_radius();
    let goal = w.goal.region.center;
    let mut out: Vec<(usize, f64)> = w
        .sheep
        .iter()
        .enumerate()
        .filter(|&(_, &s)| {
            s.distance(w.gcm) > f
                && (base == BaseRule::Strombom || !in_unswdst_band(s, w.gcm, goal))
        })
        .map(|(i, &s)| (i, s.distance_squared(w.gcm)))
        .collect();
    out.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    out.into_iter().map(|(i, _)| i).collect()
}

/// Whether dog `dog` senses sheep `s` (always without a sensing radius).
pub fn senses(w: &WorldView<'_>, dog: usize, radius: Option<f64>, s: Vec2) -> bool {
    radius.is_none_or(|r| s.distance_squared(w.dogs[dog]) < r * r)
}

/// The sheep outside the goal region as `(index, squared distance from the goal's centre)`,
/// farthest first and, among equal distances, lower index first (the order in which
/// [`farthest_from_goal`] prefers them), at most `at_most` of them: with fewer than all, they
/// are selected in `O(N)` before the few are sorted.
pub fn farthest_first(w: &WorldView<'_>, at_most: usize) -> Vec<(usize, f64)> {
    let goal = w.goal.region.center;
    let mut order: Vec<(usize, f64)> = w
        .sheep
        .iter()
        .enumerate()
        .filter(|&(_, &s)| !w.goal.within(s))
        .map(|(i, &s)| (i, s.distance_squared(goal)))
        .collect();
    let cmp = |a: &(usize, f64), b: &(usize, f64)| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0));
    if at_most == 0 {
        order.clear();
    } else if order.len() > at_most {
        order.select_nth_unstable_by(at_most - 1, cmp);
        order.truncate(at_most);
    }
    order.sort_unstable_by(cmp);
    order
}

/// The sheep farthest from the goal (ties: the lower index) among those `keep` accepts that
/// are outside the goal region, with `None` when there is none. `keep` is asked only about a
/// sheep farther from the goal than the best kept so far (so a costly `keep` runs on few).
pub fn farthest_from_goal(
    w: &WorldView<'_>,
    mut keep: impl FnMut(usize, Vec2) -> bool,
) -> Option<usize> {
    let goal = w.goal.region.center;
    let mut best: Option<(usize, f64)> = None;
    for (i, &s) in w.sheep.iter().enumerate() {
        let d2 = s.distance_squared(goal);
        if !best.is_none_or(|(_, b)| d2 > b) || w.goal.within(s) || !keep(i, s) {
            continue;
        }
        best = Some((i, d2));
    }
    best.map(|(i, _)| i)
}

/// The drive frame: `u`, the unit direction from the goal through the GCM (the way the
/// flock's back faces), and `v`, `u` turned a quarter anticlockwise. With the GCM on the goal,
/// `u` points from the GCM to the dogs' mean (or along x).
pub fn drive_frame(w: &WorldView<'_>) -> (Vec2, Vec2) {
    let mut u = unit(w.gcm - w.goal.region.center);
    if u == Vec2::ZERO {
        let mean = w.dogs.iter().copied().sum::<Vec2>() / w.dogs.len().max(1) as f64;
        u = unit(mean - w.gcm);
    }
    if u == Vec2::ZERO {
        u = Vec2::X;
    }
    (u, Vec2::new(-u.y, u.x))
}

/// The angle of `p` about the GCM measured from `u` towards `v` (in `(−π, π]`): the order in
/// which dogs and slots are paired.
pub fn frame_angle(p: Vec2, gcm: Vec2, (u, v): (Vec2, Vec2)) -> f64 {
    let d = p - gcm;
    d.dot(v).atan2(d.dot(u))
}

/// Pairs `dogs` with `slots` in angle order about the GCM: the dog of smallest
/// [`frame_angle`] takes the slot of smallest angle, and so on, so two dogs' straight paths to
/// their slots never cross (for slots on one side of the flock). Returns, for each dog of
/// `dogs` in the given order, its slot index. `dogs.len()` must equal `slots.len()`.
pub fn pair_in_angle_order(
    dogs: &[Vec2],
    slots: &[Vec2],
    gcm: Vec2,
    frame: (Vec2, Vec2),
) -> Vec<usize> {
    let order = |points: &[Vec2]| {
        let mut idx: Vec<(usize, f64)> = points
            .iter()
            .enumerate()
            .map(|(i, &p)| (i, frame_angle(p, gcm, frame)))
            .collect();
        idx.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
        idx
    };
    let (dog_order, slot_order) = (order(dogs), order(slots));
    let mut out = vec![0; dogs.len()];
    for ((d, _), (s, _)) in dog_order.iter().zip(&slot_order) {
        out[*d] = *s;
    }
    out
}

/// `count` driver slots on the line through `centre` across the drive direction, `spacing`
/// apart, centred on it, in order of increasing `v` coordinate.
pub fn line_slots(centre: Vec2, (_, v): (Vec2, Vec2), count: usize, spacing: f64) -> Vec<Vec2> {
    let mid = (count as f64 - 1.0) / 2.0;
    (0..count)
        .map(|j| centre + v * ((j as f64 - mid) * spacing))
        .collect()
}

/// `count` slots on the arc of radius `radius` about `gcm`, centred on `u` and `width`
/// radians wide, evenly spaced (one slot: on `u`), in order of increasing angle.
pub fn arc_slots(
    gcm: Vec2,
    (u, v): (Vec2, Vec2),
    count: usize,
    radius: f64,
    width: f64,
) -> Vec<Vec2> {
    (0..count)
        .map(|j| {
            let phi = if count == 1 {
                0.0
            } else {
                -width / 2.0 + width * j as f64 / (count as f64 - 1.0)
            };
            gcm + (u * phi.cos() + v * phi.sin()) * radius
        })
        .collect()
}

/// The flock's width across the drive direction: the spread of the sheep's `v` coordinates.
pub fn lateral_width(w: &WorldView<'_>, (_, v): (Vec2, Vec2)) -> f64 {
    let (lo, hi) = w.sheep.iter().fold((0.0f64, 0.0f64), |(lo, hi), &s| {
        let t = (s - w.gcm).dot(v);
        (lo.min(t), hi.max(t))
    });
    hi - lo
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_wrap_into_the_half_open_interval() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.5) - 0.5).abs() < 1e-15);
        assert!((angle_about(Vec2::new(0.0, 2.0), Vec2::ZERO) - PI / 2.0).abs() < 1e-15);
    }

    #[test]
    fn pairing_in_angle_order_never_crosses() {
        // Frame: u = +x, v = +y, GCM at the origin. Dogs at angles +60°, −60°, 0°; slots at
        // −30°, 0°, +30° (indices 0, 1, 2).
        let frame = (Vec2::X, Vec2::Y);
        let at = |deg: f64, r: f64| {
            let a = deg.to_radians();
            Vec2::new(a.cos(), a.sin()) * r
        };
        let dogs = [at(60.0, 50.0), at(-60.0, 50.0), at(0.0, 80.0)];
        let slots = [at(-30.0, 20.0), at(0.0, 20.0), at(30.0, 20.0)];
        assert_eq!(
            pair_in_angle_order(&dogs, &slots, Vec2::ZERO, frame),
            [2, 0, 1]
        );
    }

    #[test]
    fn slots_on_a_line_and_an_arc() {
        let frame = (Vec2::X, Vec2::Y);
        let line = line_slots(Vec2::new(10.0, 0.0), frame, 3, 4.0);
        assert_eq!(
            line,
            [
                Vec2::new(10.0, -4.0),
                Vec2::new(10.0, 0.0),
                Vec2::new(10.0, 4.0)
            ]
        );
        // Width 90°, radius 10: slots at −45°, 0°, +45°.
        let arc = arc_slots(Vec2::ZERO, frame, 3, 10.0, PI / 2.0);
        let h = 10.0 / 2f64.sqrt();
        for (got, want) in arc
            .iter()
            .zip([Vec2::new(h, -h), Vec2::new(10.0, 0.0), Vec2::new(h, h)])
        {
            assert!(got.distance(want) < 1e-12, "{got} vs {want}");
        }
        assert_eq!(
            arc_slots(Vec2::ZERO, frame, 1, 10.0, 1.0),
            [Vec2::new(10.0, 0.0)]
        );
    }
}
