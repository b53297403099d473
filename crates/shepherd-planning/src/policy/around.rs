//! Stage 2: the dog walks round the flock, not through it, to a target on the far side.

use crate::navigate::{route_step, RouteStep};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// Whether `target` is more than 90° round the flock from `dog`, seen from `gcm` (the test of
/// [`around_flock`]); `false` for a dog or target on the GCM.
pub(crate) fn beyond_flock(dog: Vec2, target: Vec2, gcm: Vec2) -> bool {
    let from = dog - gcm;
    let to = target - gcm;
    if from.length_squared() == 0.0 || to.length_squared() == 0.0 {
        return false;
    }
    from.perp_dot(to).atan2(from.dot(to)).abs() > std::f64::consts::FRAC_PI_2
}

/// Where the dog heads this step for `target` (its driving or collecting point) without
/// walking through the flock: `target` itself when the dog's bearing from the GCM is within
/// 90° of the target's; otherwise the point of the circle of radius `radius` round the GCM
/// `turn` radians on from the dog's bearing, on the side with the shorter way round
/// (counter-clockwise on a tie). Degenerate input (dog or target on the GCM, `radius` not
/// positive or NaN) gives `target`.
///
/// Why: Strömbom's dog heads straight for its point. When that point is on the far side of
/// the flock (after an overshoot past a sub-goal, a split, or a collection on the other side),
/// the straight walk runs through the flock and drives it the wrong way — the longest UNSWDST1
/// runs of Table 2 were of that kind (crate README, "Going round"). Repulsion from the dog is
/// a unit vector within `r_s` whatever the distance, so a close circle (the herd radius plus a
/// margin) disturbs the flock no more than a wide one, and is shorter.
pub(crate) fn around_flock(dog: Vec2, target: Vec2, gcm: Vec2, radius: f64, turn: f64) -> Vec2 {
    if !(radius > 0.0 && beyond_flock(dog, target, gcm)) {
        return target;
    }
    let from = dog - gcm;
    let to = target - gcm;
    // Signed angle from the dog's bearing to the target's, in (−π, π].
    let gap = from.perp_dot(to).atan2(from.dot(to));
    let sign = if gap >= 0.0 { 1.0 } else { -1.0 };
    let a = from.y.atan2(from.x) + sign * turn;
    gcm + Vec2::new(a.cos(), a.sin()) * radius
}

/// One step of a routed walk round the flock to `target`: `dog_step` along the shortest way
/// round the flock's circle `flock` and the obstacles grown by `clearance`, or, where those
/// close every way, round the flock and the obstacles grown by `floor` (0: the plain ones);
/// with `floor_only`, those at once. `Some((point, fell))`: where to head (`target` itself
/// when nothing is in the way) and whether the `floor` route gave it while the grown
/// obstacles were tried first and closed every way; `None` when both close every way.
///
/// The caller keeps to the floor for a while once it was needed (`AROUND_PLAIN_STEPS` in the
/// policy): a step along the plain route (the short way round) can take the dog where the
/// grown obstacles leave a way open the other way round, and a step along that brings it
/// back. Where the dog stalls on the plain route, the caller raises the floor to the
/// obstacles' repulsion range for a while (the gaps the dog can pass).
pub(crate) fn around_route(
    dog: Vec2,
    target: Vec2,
    (obstacles, clearance): (&[Circle], f64),
    flock: Circle,
    dog_step: f64,
    (floor, floor_only): (f64, bool),
) -> Option<(Vec2, bool)> {
    let both = [clearance, floor];
    let levels: &[f64] = if floor_only { &both[1..] } else { &both };
    for (level, &c) in levels.iter().enumerate() {
        let mut circles = super::inflate(obstacles, c);
        circles.push(flock);
        match route_step(dog, target, &circles, 0.0, dog_step) {
            RouteStep::Around { next, .. } => return Some((next, level == 1)),
            RouteStep::Direct => return Some((target, false)),
            RouteStep::Blocked => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Twelve circles of radius 6 round the origin, 4 apart edge to edge (centres at
    /// 15° + k·30°, so the gaps face 0°, 30°, …), less those at the given indices. Grown by
    /// more than 2 every gap closes.
    fn ring(missing: &[usize]) -> Vec<Circle> {
        let rho = 8.0 / 15f64.to_radians().sin();
        (0..12)
            .filter(|k| !missing.contains(k))
            .map(|k| {
                let a = (15.0 + 30.0 * k as f64).to_radians();
                Circle::new(Vec2::new(a.cos(), a.sin()) * rho, 6.0)
            })
            .collect()
    }

    /// A flock's circle out of the way of the ring.
    const FAR_FLOCK: Circle = Circle {
        center: Vec2::new(500.0, 500.0),
        radius: 1.0,
    };

    #[test]
    fn around_route_takes_the_plain_obstacles_only_where_the_grown_close_every_way() {
        // Outside the ring, behind the circle at 15°: no straight way.
        let target = Vec2::new(15f64.to_radians().cos(), 15f64.to_radians().sin()) * 60.0;
        let closed = ring(&[]);
        let (next, plain) = around_route(
            Vec2::ZERO,
            target,
            (&closed, 5.75),
            FAR_FLOCK,
            1.5,
            (0.0, false),
        )
        .unwrap();
        assert!(plain);
        assert!((next.length() - 1.5).abs() < 1e-9, "{next}");
        assert!(
            next.x > 0.0,
            "through a gap next to the target's side: {next}"
        );
        // One circle gone at 195° (west): the grown obstacles leave that way open, the long
        // way round, taken unless the plain ones are kept to.
        let open = ring(&[6]);
        let (grown, plain) = around_route(
            Vec2::ZERO,
            target,
            (&open, 5.75),
            FAR_FLOCK,
            1.5,
            (0.0, false),
        )
        .unwrap();
        assert!(!plain);
        assert!(grown.x < 0.0, "west, through the hole: {grown}");
        let (kept, plain) = around_route(
            Vec2::ZERO,
            target,
            (&open, 5.75),
            FAR_FLOCK,
            1.5,
            (0.0, true),
        )
        .unwrap();
        assert!(!plain, "already keeping to the plain obstacles");
        assert!(
            kept.x > 0.0 && kept.distance(next) < 1e-9,
            "{kept} vs {next}"
        );
        // Nothing in the way: the target itself, at either level.
        let clear = Vec2::new(10.0, 0.0);
        for plain_only in [false, true] {
            let got = around_route(
                Vec2::ZERO,
                clear,
                (&closed, 5.75),
                FAR_FLOCK,
                1.5,
                (0.0, plain_only),
            );
            assert_eq!(got, Some((clear, false)));
        }
        // Closed at both levels (the circles overlap): none.
        let sealed: Vec<Circle> = closed.iter().map(|c| Circle::new(c.center, 9.0)).collect();
        assert_eq!(
            around_route(
                Vec2::ZERO,
                target,
                (&sealed, 5.75),
                FAR_FLOCK,
                1.5,
                (0.0, false)
            ),
            None
        );
        // The flock's circle counts at both levels: one round the target's side of the way.
        let flock = Circle::new(Vec2::new(5.0, 0.0), 3.0);
        let (step, _) =
            around_route(Vec2::ZERO, clear, (&closed, 5.75), flock, 1.5, (0.0, true)).unwrap();
        assert!(
            step.y.abs() > 0.1 && (step.length() - 1.5).abs() < 1e-9,
            "{step}"
        );
    }

    #[test]
    fn around_route_has_no_way_from_inside_the_flocks_circle() {
        // Why the policy walks out round the circle first (`around_flock`) from inside it:
        // the circle is not cut back for the dog, so no route leaves it.
        let flock = Circle::new(Vec2::ZERO, 10.0);
        let (dog, target) = (Vec2::new(-7.0, 0.0), Vec2::new(18.0, 0.0));
        assert_eq!(
            around_route(dog, target, (&[], 5.75), flock, 1.5, (0.0, false)),
            None
        );
        // From just outside it, a step along the tangent.
        let outside = Vec2::new(-10.5, 0.0);
        let (next, plain) =
            around_route(outside, target, (&[], 5.75), flock, 1.5, (0.0, false)).unwrap();
        assert!(!plain && next.y.abs() > 1.0, "{next}");
    }

    const GCM: Vec2 = Vec2::new(50.0, 50.0);

    fn bearing(p: Vec2) -> f64 {
        (p - GCM).y.atan2((p - GCM).x)
    }

    #[test]
    fn a_target_on_the_dogs_side_is_approached_straight() {
        let dog = Vec2::new(100.0, 40.0);
        let target = Vec2::new(60.0, 58.0); // 89° round from the dog's bearing (−11°)
        assert_eq!(around_flock(dog, target, GCM, 20.0, 0.2), target);
    }

    #[test]
    fn a_target_beyond_the_flock_is_reached_round_the_short_side() {
        // Dog east of the flock, target west-north-west: counter-clockwise is shorter.
        let dog = Vec2::new(80.0, 50.0);
        let p = around_flock(dog, Vec2::new(20.0, 60.0), GCM, 20.0, 0.2);
        assert!((p.distance(GCM) - 20.0).abs() < 1e-9);
        assert!((bearing(p) - 0.2).abs() < 1e-12, "{}", bearing(p));
        // West-south-west: clockwise.
        let q = around_flock(dog, Vec2::new(20.0, 40.0), GCM, 20.0, 0.2);
        assert!((bearing(q) + 0.2).abs() < 1e-12, "{}", bearing(q));
    }

    #[test]
    fn degenerate_inputs_give_the_target() {
        let target = Vec2::new(0.0, 0.0);
        let dog = Vec2::new(90.0, 50.0);
        assert_eq!(around_flock(GCM, target, GCM, 20.0, 0.2), target);
        assert_eq!(around_flock(dog, GCM, GCM, 20.0, 0.2), GCM);
        assert_eq!(around_flock(dog, target, GCM, 0.0, 0.2), target);
        assert_eq!(around_flock(dog, target, GCM, f64::NAN, 0.2), target);
    }

    proptest! {
        /// The answer is the target, or a point of the circle whose bearing is `turn` closer
        /// to the target's: going round always makes progress.
        #[test]
        fn heads_for_the_target_or_round_the_circle_toward_it(
            dx in -100.0..100.0f64, dy in -100.0..100.0f64,
            tx in -100.0..100.0f64, ty in -100.0..100.0f64,
            r in 1.0..40.0f64, turn in 0.01..0.5f64,
        ) {
            let dog = GCM + Vec2::new(dx, dy);
            let target = GCM + Vec2::new(tx, ty);
            prop_assume!(dog.distance(GCM) > 1e-3 && target.distance(GCM) > 1e-3);
            let p = around_flock(dog, target, GCM, r, turn);
            if p != target {
                prop_assert!((p.distance(GCM) - r).abs() < 1e-9);
                let angle = |u: Vec2, v: Vec2| u.perp_dot(v).atan2(u.dot(v)).abs();
                let before = angle(dog - GCM, target - GCM);
                let after = angle(p - GCM, target - GCM);
                prop_assert!(before > std::f64::consts::FRAC_PI_2);
                prop_assert!((before - after - turn).abs() < 1e-9, "{before} {after}");
            }
        }
    }
}
