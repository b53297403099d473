//! The flock's exact way to the goal, the fallback and aim of both stages.

use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// The shortest path for the flock from `gcm` to `goal` round `obstacles`
/// ([`exact_shortest_path`](crate::exact_shortest_path)), keeping the wanted flock radius
/// `wanted` clear of every obstacle except where an end is closer (that growth is cut back to
/// just inside the end, so a flock pinned in a gap is led out of it the short way); if no way
/// is that wide, with the capped radius `r` the DE plans with; if neither has a way and `r`
/// is larger than the obstacles' repulsion range `range`, through the gaps at least twice
/// `range` wide (keeping `range` clear of every obstacle). `None` if none has a way.
///
/// Why `range` is the narrowest: a sheep within `range` of two obstacles is pushed along the
/// gap's axis, away from its narrowest line, with the obstacle weight (3), more than the
/// dog's push, the attraction, the inertia and the noise together (2.85), so a gap narrower
/// than `2·range` is a wall to a sheep and squeezing the flock into one pins it there
/// (measured); a gap that wide is passable down its middle. Before the `range` way was
/// tried, a flock with no way `r` wide was driven along the DE's infeasible path (issue 16:
/// 41-dense, N = 80, 4 of 5 runs failed; with it 1 of 5).
pub(super) fn exact_flock_path(
    gcm: Vec2,
    goal: Vec2,
    obstacles: &[Circle],
    wanted: f64,
    r: f64,
    range: f64,
) -> Option<crate::ExactPath> {
    if obstacles.len() > crate::MAX_EXACT_CIRCLES {
        return None;
    }
    let circles = crate::navigate::grown(obstacles, wanted, gcm, goal);
    crate::exact_shortest_path(gcm, goal, &circles, 0.0)
        .or_else(|_| crate::exact_shortest_path(gcm, goal, obstacles, r))
        .ok()
        // (A way open at `range ≥ r` would have been open at `r`.)
        .or_else(|| {
            (range < r)
                .then(|| crate::exact_shortest_path(gcm, goal, obstacles, range).ok())
                .flatten()
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Circles of radius 5 on a ring of radius 40 round `c`, at most 2 apart edge to edge,
    /// but for one gap (facing +x) `wide` apart.
    fn ring(c: Vec2, wide: f64) -> Vec<Circle> {
        let (rho, r) = (40.0, 5.0);
        // The angle between the centres of two circles `gap` apart edge to edge.
        let step = |gap: f64| 2.0 * ((2.0 * r + gap) / (2.0 * rho)).asin();
        let (narrow, open) = (step(2.0), step(wide));
        let rest = std::f64::consts::TAU - open;
        let n = (rest / narrow).ceil() as usize + 1;
        let spacing = rest / (n - 1) as f64;
        (0..n)
            .map(|k| {
                let a = open / 2.0 + k as f64 * spacing;
                Circle::new(c + Vec2::new(a.cos(), a.sin()) * rho, r)
            })
            .collect()
    }

    #[test]
    fn with_no_way_r_wide_the_flock_goes_through_a_gap_twice_the_range() {
        let goal = Vec2::new(100.0, 0.0);
        let gcm = Vec2::new(200.0, 0.0);
        // A gap 12 wide faces the GCM: closed to a flock of radius 15 or 20, open at 5.
        let obstacles = ring(goal, 12.0);
        let path = exact_flock_path(gcm, goal, &obstacles, 20.0, 15.0, 5.0).expect("a way");
        // Straight in through the gap: the straight line's length.
        assert!((path.length - 100.0).abs() < 1e-6, "{}", path.length);
        // A gap 9 wide is a wall to a sheep: no way.
        let closed = ring(goal, 9.0);
        assert!(exact_flock_path(gcm, goal, &closed, 20.0, 15.0, 5.0).is_none());
        // A gap 32 wide is open to the capped radius 15 (not to 20): that way, the same line.
        let wide = ring(goal, 32.0);
        let path = exact_flock_path(gcm, goal, &wide, 20.0, 15.0, 5.0).expect("a way");
        assert!((path.length - 100.0).abs() < 1e-6, "{}", path.length);
    }
}
