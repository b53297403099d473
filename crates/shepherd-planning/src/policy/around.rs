//! Stage 2: the dog walks round the flock, not through it, to a target on the far side.

use shepherd_geom::math::Vec2;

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

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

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
