//! The flock's exact way to the goal, the fallback and aim of both stages.

use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// The shortest path for the flock from `gcm` to `goal` round `obstacles`
/// ([`exact_shortest_path`](crate::exact_shortest_path)), keeping the wanted flock radius
/// `wanted` clear of every obstacle except where an end is closer (that growth is cut back to
/// just inside the end, so a flock pinned in a gap is led out of it the short way); if no way
/// is that wide, with the capped radius `r` the DE plans with; if neither has a way and `r`
/// is larger than the obstacles' repulsion range `range`, the widest way left: keeping
/// `r/2`, `r/4`, … clear of every obstacle while that is more than `range`, then `range`
/// (the gaps at least twice `range` wide). `None` if none has a way.
///
/// Why `range` is the narrowest: a sheep within `range` of two obstacles is pushed along the
/// gap's axis, away from its narrowest line, with the obstacle weight (3), more than the
/// dog's push, the attraction, the inertia and the noise together (2.85), so a gap narrower
/// than `2·range` is a wall to a sheep and squeezing the flock into one pins it there
/// (measured); a gap that wide is passable down its middle. Before the `range` way was
/// tried, a flock with no way `r` wide was driven along the DE's infeasible path (issue 16:
/// 41-dense, N = 80, 4 of 5 runs failed; with it 1 of 5). The halving keeps a large flock
/// out of a narrow gap where a wider one is open (Table 2, 13 large N = 60: UNSWDST1's mean
/// 466 steps with `range` at once, 415 with the halving).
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
    // The clearances after the wanted one: r, then r/2, r/4, … while above `range`, then
    // `range` (a way open at `range ≥ r` would have been open at `r`).
    let halved = std::iter::successors(Some(0.5 * r), |c| Some(0.5 * c)).take_while(|&c| c > range);
    let narrowest = (range < r).then_some(range);
    crate::exact_shortest_path(gcm, goal, &circles, 0.0)
        .ok()
        .or_else(|| {
            std::iter::once(r)
                .chain(halved)
                .chain(narrowest)
                .find_map(|c| crate::exact_shortest_path(gcm, goal, obstacles, c).ok())
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Circles of radius 5 on a ring of radius 40 round `c`, at most 2 apart edge to edge,
    /// but for a gap `near` wide facing +x and, if given, one `far` wide facing −x.
    fn ring(c: Vec2, near: f64, far: Option<f64>) -> Vec<Circle> {
        let (rho, r) = (40.0, 5.0);
        // The angle between the centres of two circles `gap` apart edge to edge.
        let step = |gap: f64| 2.0 * ((2.0 * r + gap) / (2.0 * rho)).asin();
        let half_near = step(near) / 2.0;
        let half_far = far.map_or(0.0, |g| step(g) / 2.0);
        // Each half ring, from the near gap to the far one (or to −x, where the halves meet).
        let span = std::f64::consts::PI - half_near - half_far;
        let n = (span / step(2.0)).ceil() as usize + 1;
        let spacing = span / (n - 1) as f64;
        let mut out = Vec::new();
        for side in [1.0, -1.0] {
            // Without a far gap the halves share their last circle.
            let last = if far.is_some() {
                n
            } else {
                n - 1 + (side > 0.0) as usize
            };
            for k in 0..last {
                let a = side * (half_near + k as f64 * spacing);
                out.push(Circle::new(c + Vec2::new(a.cos(), a.sin()) * rho, r));
            }
        }
        out
    }

    #[test]
    fn with_no_way_r_wide_the_flock_goes_through_a_gap_twice_the_range() {
        let goal = Vec2::new(100.0, 0.0);
        let gcm = Vec2::new(200.0, 0.0);
        // A gap 12 wide faces the GCM: closed to a flock of radius 15 or 20, open at 5.
        let obstacles = ring(goal, 12.0, None);
        let path = exact_flock_path(gcm, goal, &obstacles, 20.0, 15.0, 5.0).expect("a way");
        // Straight in through the gap: the straight line's length.
        assert!((path.length - 100.0).abs() < 1e-6, "{}", path.length);
        // A gap 9 wide is a wall to a sheep: no way.
        let closed = ring(goal, 9.0, None);
        assert!(exact_flock_path(gcm, goal, &closed, 20.0, 15.0, 5.0).is_none());
        // A gap 32 wide is open to the capped radius 15 (not to 20): that way, the same line.
        let wide = ring(goal, 32.0, None);
        let path = exact_flock_path(gcm, goal, &wide, 20.0, 15.0, 5.0).expect("a way");
        assert!((path.length - 100.0).abs() < 1e-6, "{}", path.length);
        // A gap 12 wide in front and one 15.2 wide behind: the wider one (open at r/2 = 7.5,
        // where the near one is closed), round the ring, though the near one is open at 5.
        let two = ring(goal, 12.0, Some(15.2));
        let path = exact_flock_path(gcm, goal, &two, 20.0, 15.0, 5.0).expect("a way");
        assert!(path.length > 180.0, "{}", path.length);
        let clear = (0..200)
            .filter_map(|i| path.point_at_arc(path.length * f64::from(i) / 200.0))
            .flat_map(|p| two.iter().map(move |o| o.signed_distance(p)))
            .fold(f64::INFINITY, f64::min);
        assert!(clear > 7.5 - 1e-6, "{clear}");
    }
}
