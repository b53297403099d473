//! Placing the stage-1 driving point so that the stage-1 problem is feasible at its end.

use crate::bounds::FieldBounds;
use shepherd_flock::{flock_spread, gcm, unit};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// How the stage-1 driving point is placed (see [`place_driving_point`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrivingPointRule {
    /// The radius of every sheep's safety circle.
    pub safety_radius: f64,
    /// Extra distance between the driving point and the nearest safety circle.
    pub margin: f64,
    /// Rotation step of the ray, in degrees.
    pub rotation_step_deg: f64,
    /// Largest rotation of the ray either way, in degrees.
    pub max_rotation_deg: f64,
}

/// The stage-1 driving point, placed so that the stage-1 problem is feasible at its end
/// (the paper's `P_d = GCM + r_a` can lie inside the sheep's safety circles; see
/// `docs/model.md`, section *Stage 1: the driving point*).
///
/// The point is on the ray from `goal` through the GCM of `sheep`, at distance
/// `R_flock + safety_radius + margin` from the GCM (`R_flock` = [`flock_spread`]); by the
/// triangle inequality every sheep is then at least `safety_radius + margin` from it, whatever
/// the direction. If that point is outside `field` or strictly inside one of `obstacles` (pass
/// them already inflated by the wanted clearance), the ray is turned by `+k·step`, then
/// `−k·step`, for `k = 1, 2, …` while `k·step ≤ max_rotation_deg`; the first acceptable point is
/// returned. `None` if no direction works (the caller falls back to UNSWDST).
///
/// When the GCM is on the goal the ray is undefined; `fallback_dir` is used instead (the policy
/// passes `dog − GCM`), and `+x` if that is zero too.
pub fn place_driving_point(
    rule: &DrivingPointRule,
    sheep: &[Vec2],
    goal: Vec2,
    obstacles: &[Circle],
    field: FieldBounds,
    fallback_dir: Vec2,
) -> Option<Vec2> {
    let g = gcm(sheep);
    let distance = flock_spread(sheep, g) + rule.safety_radius + rule.margin;
    let mut u = unit(g - goal);
    if u == Vec2::ZERO {
        u = unit(fallback_dir);
    }
    if u == Vec2::ZERO {
        u = Vec2::X;
    }
    let acceptable = |p: Vec2| field.contains(p) && !obstacles.iter().any(|o| o.contains(p));
    let at = |deg: f64| g + Vec2::from_angle(deg.to_radians()).rotate(u) * distance;
    let first = at(0.0);
    if acceptable(first) {
        return Some(first);
    }
    let mut k = 1u32;
    loop {
        let deg = f64::from(k) * rule.rotation_step_deg;
        if deg > rule.max_rotation_deg + 1e-9 {
            return None;
        }
        let plus = at(deg);
        if acceptable(plus) {
            return Some(plus);
        }
        // −180° is +180°: test it once.
        if deg < 180.0 - 1e-9 {
            let minus = at(-deg);
            if acceptable(minus) {
                return Some(minus);
            }
        }
        k += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RULE: DrivingPointRule = DrivingPointRule {
        safety_radius: 65.0,
        margin: 5.0,
        rotation_step_deg: 10.0,
        max_rotation_deg: 180.0,
    };

    #[test]
    fn on_the_ray_behind_the_flock() {
        let sheep = [Vec2::new(70.0, 80.0), Vec2::new(90.0, 80.0)];
        let p = place_driving_point(
            &RULE,
            &sheep,
            Vec2::ZERO,
            &[],
            FieldBounds::square(200.0),
            Vec2::ZERO,
        )
        .unwrap();
        // GCM (80, 80), spread 10, distance 80 along (1, 1)/√2.
        let expected = Vec2::splat(80.0) + Vec2::splat(80.0 / 2f64.sqrt());
        assert!(p.distance(expected) < 1e-9, "{p}");
    }

    #[test]
    fn rotates_out_of_an_obstacle_and_the_field() {
        let sheep = [Vec2::new(70.0, 80.0), Vec2::new(90.0, 80.0)];
        let on_ray = Vec2::splat(80.0) + Vec2::splat(80.0 / 2f64.sqrt());
        let rock = [Circle::new(on_ray, 3.0)];
        let field = FieldBounds::square(200.0);
        let p = place_driving_point(&RULE, &sheep, Vec2::ZERO, &rock, field, Vec2::ZERO).unwrap();
        // 80 · 2 sin(5°) ≈ 13.9 > 3: the first rotation (+10°) already clears the rock.
        let g = Vec2::splat(80.0);
        let angle = (on_ray - g).angle_to(p - g).to_degrees();
        assert!((angle - 10.0).abs() < 1e-9, "{angle}");
        assert!((p.distance(g) - 80.0).abs() < 1e-9);
        // A field that the ray leaves unless it is turned by more than 96.3° (x ≤ 130 needs
        // θ ≥ 51.3°, y ≤ 130 needs θ ≥ 141.3° from the x axis): the first fit is +100°.
        let small = FieldBounds::new(Vec2::splat(-200.0), Vec2::splat(130.0));
        let p = place_driving_point(&RULE, &sheep, Vec2::ZERO, &[], small, Vec2::ZERO).unwrap();
        let angle = (on_ray - g).angle_to(p - g).to_degrees();
        assert!((angle - 100.0).abs() < 1e-9, "{angle}");
        // No direction fits: None.
        let tiny = FieldBounds::new(Vec2::splat(40.0), Vec2::splat(120.0));
        assert_eq!(
            place_driving_point(&RULE, &sheep, Vec2::ZERO, &[], tiny, Vec2::ZERO),
            None
        );
        // Limited rotation: x ≤ 130 only; +10° fits, the unturned ray does not.
        let narrow = FieldBounds::new(Vec2::splat(-200.0), Vec2::new(130.0, 400.0));
        let limited = DrivingPointRule {
            max_rotation_deg: 10.0,
            ..RULE
        };
        assert!(
            place_driving_point(&limited, &sheep, Vec2::ZERO, &[], narrow, Vec2::ZERO).is_some()
        );
        let none = DrivingPointRule {
            max_rotation_deg: 0.0,
            ..RULE
        };
        assert_eq!(
            place_driving_point(&none, &sheep, Vec2::ZERO, &[], narrow, Vec2::ZERO),
            None
        );
    }

    #[test]
    fn gcm_on_the_goal_uses_the_fallback_direction() {
        let sheep = [Vec2::new(-1.0, 0.0), Vec2::new(1.0, 0.0)];
        let field = FieldBounds::new(Vec2::splat(-500.0), Vec2::splat(500.0));
        let p = place_driving_point(&RULE, &sheep, Vec2::ZERO, &[], field, Vec2::new(0.0, -3.0))
            .unwrap();
        assert!(p.distance(Vec2::new(0.0, -71.0)) < 1e-9, "{p}");
        let p = place_driving_point(&RULE, &sheep, Vec2::ZERO, &[], field, Vec2::ZERO).unwrap();
        assert!(p.distance(Vec2::new(71.0, 0.0)) < 1e-9, "{p}");
    }
}
