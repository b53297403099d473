//! The dog's geometry: GCM, herd radius `f(N)`, driving and collecting points, the choice of the
//! sheep to collect (Strömbom and UNSWDST) and the stop rule. Public so that other policies
//! reuse them.

use crate::vecmath::unit;
use shepherd_geom::math::Vec2;

/// The global centre of mass (mean position) of the flock; the origin for an empty slice.
pub fn gcm(sheep: &[Vec2]) -> Vec2 {
    if sheep.is_empty() {
        return Vec2::ZERO;
    }
    sheep.iter().copied().sum::<Vec2>() / sheep.len() as f64
}

/// `f(N) = r_a · N^(2/3)`: a flock whose sheep are all within this distance of the GCM is
/// driven; otherwise the furthest sheep is collected.
pub fn herd_radius(r_a: f64, n_sheep: usize) -> f64 {
    r_a * (n_sheep as f64).powf(2.0 / 3.0)
}

/// The authors' model's herd radius `f(N) = r_a · √(2N)` (MatlabShepherding's
/// `NeighbourhoodRange = CollisionRange * sqrt(2 * NumberOfSheep)`).
pub fn authors_herd_radius(r_a: f64, n_sheep: usize) -> f64 {
    r_a * (2.0 * n_sheep as f64).sqrt()
}

/// The flock's spread: the largest distance from `gcm` to a sheep (0 for an empty flock).
pub fn flock_spread(sheep: &[Vec2], gcm: Vec2) -> f64 {
    sheep
        .iter()
        .map(|s| s.distance_squared(gcm))
        .fold(0.0, f64::max)
        .sqrt()
}

/// The point `distance` beyond `p` on the ray from `from` through `p`; `p` itself when `p` is
/// on `from` (the direction is undefined). Both models' driving and collecting points.
pub(crate) fn point_behind(p: Vec2, from: Vec2, distance: f64) -> Vec2 {
    p + unit(p - from) * distance
}

/// The driving point `P_d`: `r_a·√N` behind the GCM on the ray from the goal through the GCM.
/// When the GCM is on the goal the direction is undefined and `P_d` is the GCM itself.
pub fn driving_point(gcm: Vec2, goal: Vec2, r_a: f64, n_sheep: usize) -> Vec2 {
    point_behind(gcm, goal, r_a * (n_sheep as f64).sqrt())
}

/// The collecting point `P_c`: `r_a` behind `sheep` on the ray from the GCM through it. For a
/// sheep exactly on the GCM the direction is undefined and `P_c` is the sheep itself.
pub fn collecting_point(sheep: Vec2, gcm: Vec2, r_a: f64) -> Vec2 {
    point_behind(sheep, gcm, r_a)
}

/// The sheep furthest from `gcm` and its distance (ties: the lowest index); `None` if empty.
pub fn furthest_sheep(sheep: &[Vec2], gcm: Vec2) -> Option<(usize, f64)> {
    furthest_where(sheep, gcm, |_| true)
}

fn furthest_where(
    sheep: &[Vec2],
    gcm: Vec2,
    mut keep: impl FnMut(Vec2) -> bool,
) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (i, &s) in sheep.iter().enumerate() {
        if !keep(s) {
            continue;
        }
        let d2 = s.distance_squared(gcm);
        if best.is_none_or(|(_, b)| d2 > b) {
            best = Some((i, d2));
        }
    }
    best.map(|(i, d2)| (i, d2.sqrt()))
}

/// Strömbom's choice: the furthest sheep from the GCM if it is farther than `herd_radius`
/// (collect it), else `None` (drive).
pub fn strombom_collect_target(sheep: &[Vec2], gcm: Vec2, herd_radius: f64) -> Option<usize> {
    furthest_sheep(sheep, gcm)
        .filter(|&(_, d)| d > herd_radius)
        .map(|(i, _)| i)
}

/// Whether `p` lies in the UNSWDST band: its projection on `v = goal − gcm` is between those of
/// the GCM and of the goal (inclusive). The band has no lateral limit. When the GCM is on the
/// goal (`v = 0`) the band is empty.
pub fn in_unswdst_band(p: Vec2, gcm: Vec2, goal: Vec2) -> bool {
    let v = goal - gcm;
    let vv = v.length_squared();
    if vv <= 0.0 || !vv.is_finite() {
        return false;
    }
    let t = (p - gcm).dot(v);
    (0.0..=vv).contains(&t)
}

/// The UNSWDST choice (see `docs/model.md`, section *UNSWDST*): sheep in the band between the GCM's and the goal's
/// projections on `goal − gcm` are ignored; among the others, the furthest from the GCM is
/// collected if it is farther than `herd_radius`; `None` means drive.
pub fn unswdst_collect_target(
    sheep: &[Vec2],
    gcm: Vec2,
    goal: Vec2,
    herd_radius: f64,
) -> Option<usize> {
    furthest_where(sheep, gcm, |s| !in_unswdst_band(s, gcm, goal))
        .filter(|&(_, d)| d > herd_radius)
        .map(|(i, _)| i)
}

/// The stop rule: whether some sheep is closer to `dog` than `stop_distance` (`3·r_a` by
/// default, [`crate::ModelParams::stop_distance`]), in which case the dog does not move.
pub fn dog_must_stop(dog: Vec2, sheep: &[Vec2], stop_distance: f64) -> bool {
    let r2 = stop_distance * stop_distance;
    sheep.iter().any(|s| s.distance_squared(dog) < r2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec2, b: Vec2) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn gcm_and_radius() {
        let s = [
            Vec2::new(0.0, 0.0),
            Vec2::new(2.0, 0.0),
            Vec2::new(1.0, 3.0),
        ];
        assert!(close(gcm(&s), Vec2::new(1.0, 1.0)));
        // 2 · 8^(2/3) = 2 · 4 = 8
        assert!((herd_radius(2.0, 8) - 8.0).abs() < 1e-12);
        // 0.4 · √(2 · 50) = 0.4 · 10 = 4
        assert!((authors_herd_radius(0.4, 50) - 4.0).abs() < 1e-12);
        assert!((flock_spread(&s, Vec2::new(1.0, 1.0)) - 2.0).abs() < 1e-12);
        assert!(close(gcm(&[]), Vec2::ZERO));
    }

    #[test]
    fn driving_point_is_behind_the_gcm() {
        // goal at origin, GCM at (30, 40): 50 away, direction (0.6, 0.8); r_a·√N = 2·√9 = 6.
        let pd = driving_point(Vec2::new(30.0, 40.0), Vec2::ZERO, 2.0, 9);
        assert!(close(pd, Vec2::new(33.6, 44.8)));
        // GCM on the goal: no NaN, P_d = GCM.
        let pd = driving_point(Vec2::new(5.0, 5.0), Vec2::new(5.0, 5.0), 2.0, 9);
        assert!(close(pd, Vec2::new(5.0, 5.0)));
    }

    #[test]
    fn collecting_point_is_behind_the_sheep() {
        let pc = collecting_point(Vec2::new(10.0, 0.0), Vec2::new(0.0, 0.0), 2.0);
        assert!(close(pc, Vec2::new(12.0, 0.0)));
        let pc = collecting_point(Vec2::new(1.0, 1.0), Vec2::new(1.0, 1.0), 2.0);
        assert!(close(pc, Vec2::new(1.0, 1.0)));
    }

    #[test]
    fn collect_or_drive_switch() {
        // Four sheep around the origin at distance 1, one at distance d on the x axis.
        // N = 5, r_a = 2: f(5) = 2 · 5^(2/3) ≈ 5.848.
        let f = herd_radius(2.0, 5);
        let mk = |d: f64| {
            vec![
                Vec2::new(-1.0, 0.0),
                Vec2::new(0.0, 1.0),
                Vec2::new(0.0, -1.0),
                Vec2::new(-1.0, 0.0),
                Vec2::new(d, 0.0),
            ]
        };
        // GCM of mk(d) is ((d − 2)/5, 0); the far sheep is at 4(d+0.5)/5 ... compute directly.
        let near = mk(4.0);
        let g = gcm(&near);
        assert!(near[4].distance(g) < f);
        assert_eq!(strombom_collect_target(&near, g, f), None);
        let far = mk(9.0);
        let g = gcm(&far);
        assert!(far[4].distance(g) > f);
        assert_eq!(strombom_collect_target(&far, g, f), Some(4));
    }

    #[test]
    fn unswdst_band_ignores_sheep_between_the_lines() {
        // GCM at origin, goal at (100, 0): the band is 0 ≤ x ≤ 100, any y.
        let g = Vec2::ZERO;
        let goal = Vec2::new(100.0, 0.0);
        assert!(in_unswdst_band(Vec2::new(50.0, 1000.0), g, goal));
        assert!(in_unswdst_band(Vec2::new(0.0, -30.0), g, goal));
        assert!(!in_unswdst_band(Vec2::new(-0.001, 5.0), g, goal));
        assert!(!in_unswdst_band(Vec2::new(100.001, 5.0), g, goal));
        // F1 at (20, 40) (in the band, distance 44.7) is further than F2 at (-0.5, -30) (just
        // outside, 30.004): Strömbom collects F1, UNSWDST collects F2.
        let sheep = [Vec2::new(20.0, 40.0), Vec2::new(-0.5, -30.0)];
        let f = 10.0;
        assert_eq!(strombom_collect_target(&sheep, g, f), Some(0));
        assert_eq!(unswdst_collect_target(&sheep, g, goal, f), Some(1));
        // Only the in-band sheep outside the herd zone: UNSWDST drives.
        let sheep = [Vec2::new(20.0, 40.0), Vec2::new(-1.0, 0.0)];
        assert_eq!(unswdst_collect_target(&sheep, g, goal, f), None);
        // GCM on the goal: the band is empty, UNSWDST = Strömbom.
        assert_eq!(unswdst_collect_target(&sheep, g, g, f), Some(0));
    }

    #[test]
    fn stop_rule() {
        let sheep = [Vec2::new(10.0, 0.0)];
        assert!(dog_must_stop(Vec2::new(4.5, 0.0), &sheep, 6.0));
        assert!(!dog_must_stop(Vec2::new(3.9, 0.0), &sheep, 6.0));
        assert!(dog_must_stop(Vec2::new(10.0, 0.0), &sheep, 6.0));
        assert!(!dog_must_stop(Vec2::ZERO, &[], 6.0));
    }
}
