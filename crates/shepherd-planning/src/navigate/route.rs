//! One move through the field: head straight for the target if nothing is in the way, else
//! along the shortest path round the obstacles grown by a clearance.

use crate::exact::{exact_shortest_path, MAX_EXACT_CIRCLES};
use shepherd_flock::{resolve_position, Field};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// How a move from the dog to its target goes (see [`route_step`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RouteStep {
    /// Nothing is in the way: head straight for the target.
    Direct,
    /// Head for `next`, a point of the shortest path round the grown obstacles; `length` is
    /// that path's length and `clearance` the growth it kept (the wanted one, or 0 if only the
    /// plain obstacles leave a way).
    Around {
        /// Where to head this step.
        next: Vec2,
        /// Length of the whole route.
        length: f64,
        /// The clearance the route keeps from the obstacles.
        clearance: f64,
    },
    /// No way round even the plain obstacles (the target is enclosed), or more obstacles than
    /// the exact planner takes ([`MAX_EXACT_CIRCLES`]): head straight, as without routing.
    Blocked,
}

/// What the straight segment of a [`route_step`] is: free, impossible, or in need of a detour
/// to the target `to` (projected out of the obstacles) with the sanitised `clearance`.
enum Straight {
    Direct,
    Blocked,
    Detour { to: Vec2, clearance: f64 },
}

/// The straight-line test of [`route_step`], without planning the way round.
fn straight(from: Vec2, to: Vec2, obstacles: &[Circle], clearance: f64) -> Straight {
    if obstacles.is_empty() || !from.is_finite() || !to.is_finite() {
        return Straight::Direct;
    }
    let Some(to) = outside_obstacles(to, obstacles) else {
        return Straight::Blocked;
    };
    let clearance = if clearance.is_finite() {
        clearance.max(0.0)
    } else {
        0.0
    };
    if grown_iter(obstacles, clearance, from, to).any(|c| c.intersects_segment(from, to)) {
        Straight::Detour { to, clearance }
    } else {
        Straight::Direct
    }
}

/// Whether [`route_step`] with these arguments would go straight ([`RouteStep::Direct`]),
/// decided without computing the route round the obstacles.
pub(crate) fn is_direct(from: Vec2, to: Vec2, obstacles: &[Circle], clearance: f64) -> bool {
    matches!(straight(from, to, obstacles, clearance), Straight::Direct)
}

/// The point `p` pushed radially out of every obstacle that contains it (the model's no-entry
/// rule, [`resolve_position`] of a step from `p` to itself); `None` if it is still inside one.
pub(crate) fn outside_obstacles(p: Vec2, obstacles: &[Circle]) -> Option<Vec2> {
    let q = resolve_position(p, p, obstacles, &Field::Open);
    (!obstacles.iter().any(|o| o.contains(q))).then_some(q)
}

/// The obstacles grown by `clearance`, each growth cut back so that neither `from` nor `to`
/// is inside (a dog already within the clearance of an obstacle, or a target close to one,
/// still gets a route: the cut circle passes just inside the end point).
pub(crate) fn grown(obstacles: &[Circle], clearance: f64, from: Vec2, to: Vec2) -> Vec<Circle> {
    grown_iter(obstacles, clearance, from, to).collect()
}

/// [`grown`] without collecting (the straight-line test of every step allocates nothing).
fn grown_iter(
    obstacles: &[Circle],
    clearance: f64,
    from: Vec2,
    to: Vec2,
) -> impl Iterator<Item = Circle> + '_ {
    obstacles.iter().filter(|o| o.radius > 0.0).map(move |o| {
        let mut r = o.radius + clearance;
        for p in [from, to] {
            let d = p.distance(o.center);
            if d < r {
                r = (d * (1.0 - 1e-9)).max(o.radius);
            }
        }
        Circle::new(o.center, r)
    })
}

/// How the dog at `from` moves toward `to` this step without walking into the obstacles'
/// repulsion range, heading `lookahead` along its route.
///
/// The obstacles are grown by `clearance` (the policy passes the model's obstacle range plus a
/// margin, so a dog on the route is outside every obstacle's repulsion), each growth cut back
/// so that neither end is inside. If the straight segment misses every grown obstacle, the move
/// is [`RouteStep::Direct`]. Otherwise the dog heads for the point `lookahead` along the
/// shortest path round them ([`exact_shortest_path`], tangent visibility graph); if the grown
/// obstacles close every way (gaps narrower than twice the clearance), the plain ones are
/// tried. A target inside an obstacle is replaced by its radial projection out of it.
///
/// Why: the model moves the dog along `unit(target − dog) + 2·repulsion`; between two
/// obstacles closer than twice the repulsion range, or in front of one with the target behind
/// it, that sum has equilibria where the dog stays for hundreds of steps (issue 16's wedged
/// UNSWDST1 runs). A route outside the range has none.
///
/// ```
/// use shepherd_geom::{Circle, Vec2};
/// use shepherd_planning::{route_step, RouteStep};
///
/// let wall = [Circle::new(Vec2::new(10.0, 0.0), 3.0)];
/// // Nothing in the way of a target to the north: straight.
/// assert_eq!(route_step(Vec2::ZERO, Vec2::new(0.0, 20.0), &wall, 5.0, 1.5), RouteStep::Direct);
/// // A target behind the obstacle: round it, 5 clear of its edge.
/// match route_step(Vec2::ZERO, Vec2::new(20.0, 0.0), &wall, 5.0, 1.5) {
///     RouteStep::Around { next, length, clearance } => {
///         assert!((next.length() - 1.5).abs() < 1e-9 && next.y.abs() > 0.5);
///         assert!(length > 20.0 && clearance == 5.0);
///     }
///     other => panic!("{other:?}"),
/// }
/// ```
pub fn route_step(
    from: Vec2,
    to: Vec2,
    obstacles: &[Circle],
    clearance: f64,
    lookahead: f64,
) -> RouteStep {
    route_step_with(from, to, obstacles, clearance, &[0.0], lookahead)
}

/// [`route_step`] with the clearances tried after `clearance`, in order, where it closes every
/// way (those not below `clearance`, and negative ones, are passed over).
pub(crate) fn route_step_with(
    from: Vec2,
    to: Vec2,
    obstacles: &[Circle],
    clearance: f64,
    fallbacks: &[f64],
    lookahead: f64,
) -> RouteStep {
    let (to, clearance) = match straight(from, to, obstacles, clearance) {
        Straight::Direct => return RouteStep::Direct,
        Straight::Blocked => return RouteStep::Blocked,
        Straight::Detour { to, clearance } => (to, clearance),
    };
    let wanted = grown(obstacles, clearance, from, to);
    if wanted.len() > MAX_EXACT_CIRCLES {
        return RouteStep::Blocked;
    }
    let mut tries = vec![(clearance, wanted)];
    for &level in fallbacks {
        if level < clearance && level >= 0.0 {
            tries.push((level, grown(obstacles, level, from, to)));
        }
    }
    for (kept, circles) in tries {
        if let Ok(path) = exact_shortest_path(from, to, &circles, 0.0) {
            return RouteStep::Around {
                next: path.point_at_arc(lookahead.max(0.0)).unwrap_or(Vec2::ZERO),
                length: path.length,
                clearance: kept,
            };
        }
    }
    RouteStep::Blocked
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn a_gap_narrower_than_twice_the_clearance_is_avoided() {
        // Two obstacles 7 apart edge to edge (issue 16's wedge): with clearance 5.5 the gap is
        // closed and the route goes round the pair; with clearance 3 it goes through.
        let pair = [
            Circle::new(Vec2::new(-13.5, 0.0), 10.0),
            Circle::new(Vec2::new(13.5, 0.0), 10.0),
        ];
        let (from, to) = (Vec2::new(0.0, 30.0), Vec2::new(0.0, -30.0));
        let RouteStep::Around { length, .. } = route_step(from, to, &pair, 5.5, 1.5) else {
            panic!("expected a detour");
        };
        assert!(length > 70.0, "{length}");
        assert_eq!(route_step(from, to, &pair, 3.0, 1.5), RouteStep::Direct);
    }

    /// Circles of radius 5 on a ring of radius 30 round the origin, `gap` apart edge to edge
    /// but for one opening `open` wide facing −y.
    fn ring_with_opening(gap: f64, open: f64) -> Vec<Circle> {
        let angle = |g: f64| 2.0 * ((10.0 + g) / 60.0).asin();
        let rest = std::f64::consts::TAU - angle(open);
        let n = (rest / angle(gap)).ceil() as usize + 1;
        let spacing = rest / (n - 1) as f64;
        (0..n)
            .map(|k| {
                let a = -std::f64::consts::FRAC_PI_2 + angle(open) / 2.0 + k as f64 * spacing;
                Circle::new(Vec2::new(a.cos(), a.sin()) * 30.0, 5.0)
            })
            .collect()
    }

    #[test]
    fn fallback_levels_are_tried_in_order_and_negative_ones_passed_over() {
        let (from, to) = (Vec2::new(0.0, 60.0), Vec2::ZERO);
        // Gaps 2 wide, one opening 10.6 wide on the far side: closed at 5.75, open at 5.
        let ring = ring_with_opening(2.0, 10.6);
        let kept = |levels: &[f64]| match route_step_with(from, to, &ring, 5.75, levels, 1.5) {
            RouteStep::Around { clearance, .. } => clearance,
            other => panic!("{levels:?}: {other:?}"),
        };
        assert_eq!(kept(&[5.0, 0.0]).to_bits(), 5f64.to_bits());
        assert_eq!(kept(&[0.0]).to_bits(), 0f64.to_bits());
        // Levels not below the clearance are passed over.
        assert_eq!(kept(&[6.0, 0.0]).to_bits(), 0f64.to_bits());
        // A ring of touching circles (gaps 0, the opening 0.5): closed plain. A negative level
        // is not tried (shrunk obstacles would open it).
        let closed = ring_with_opening(0.0, 0.5);
        assert_eq!(
            route_step_with(from, to, &closed, 5.75, &[-1.0], 1.5),
            RouteStep::Blocked
        );
        assert!(matches!(
            route_step_with(
                from,
                to,
                &closed
                    .iter()
                    .map(|c| Circle::new(c.center, 4.0))
                    .collect::<Vec<_>>(),
                5.75,
                &[0.0],
                1.5
            ),
            RouteStep::Around { .. }
        ));
    }

    #[test]
    fn ends_within_the_clearance_still_get_a_route() {
        // The dog 2 from the obstacle's edge (inside its 5.5 clearance), the target behind it.
        let o = [Circle::new(Vec2::ZERO, 10.0)];
        let from = Vec2::new(-12.0, 0.0);
        match route_step(from, Vec2::new(30.0, 0.0), &o, 5.5, 1.5) {
            RouteStep::Around {
                next, clearance, ..
            } => {
                assert!((clearance - 5.5).abs() < 1e-15);
                // 1.5 along an arc of the cut circle through the dog: a chord just under 1.5.
                let chord = next.distance(from);
                assert!(chord <= 1.5 + 1e-9 && chord > 1.45, "{next:?}");
                assert!(next.length() >= 12.0 - 1e-6);
            }
            other => panic!("{other:?}"),
        }
        // A target inside the obstacle: projected out, then reached round it.
        assert!(matches!(
            route_step(from, Vec2::new(5.0, 0.0), &o, 5.5, 1.5),
            RouteStep::Around { .. }
        ));
    }

    #[test]
    fn an_enclosed_target_is_blocked_and_a_closed_gap_falls_back_to_the_plain_obstacles() {
        // A ring of 12 overlapping obstacles round the origin.
        let ring: Vec<Circle> = (0..12)
            .map(|k| {
                let a = f64::from(k) * std::f64::consts::TAU / 12.0;
                Circle::new(20.0 * Vec2::new(a.cos(), a.sin()), 6.0)
            })
            .collect();
        assert_eq!(
            route_step(Vec2::new(50.0, 0.0), Vec2::ZERO, &ring, 3.0, 1.5),
            RouteStep::Blocked
        );
        // A ring with gaps of ≈ 4.35 (radius 4): closed at clearance 3, open with the plain
        // obstacles.
        let open: Vec<Circle> = ring.iter().map(|c| Circle::new(c.center, 4.0)).collect();
        match route_step(Vec2::new(50.0, 0.0), Vec2::ZERO, &open, 3.0, 1.5) {
            RouteStep::Around { clearance, .. } => assert!(clearance.abs() < 1e-15),
            other => panic!("{other:?}"),
        }
    }

    proptest! {
        /// The heading point is `lookahead` from the dog (or the route's end), and outside
        /// every plain obstacle.
        #[test]
        fn the_next_point_is_one_lookahead_along_and_outside_the_obstacles(
            cx in 10.0..40.0f64, cy in -10.0..10.0f64, r in 1.0..8.0f64,
            tx in 45.0..90.0f64, ty in -20.0..20.0f64, c in 0.0..6.0f64,
        ) {
            let o = [Circle::new(Vec2::new(cx, cy), r)];
            let to = Vec2::new(tx, ty);
            match route_step(Vec2::ZERO, to, &o, c, 1.5) {
                RouteStep::Direct => prop_assert!(!o[0].intersects_segment(Vec2::ZERO, to)),
                RouteStep::Around { next, length, .. } => {
                    prop_assert!(length >= to.length() - 1e-9);
                    // 1.5 of arc: a chord of at most 1.5 (an arc when the dog is on a cut circle).
                    prop_assert!(next.length() <= 1.5 + 1e-6 && next.length() > 1.0);
                    prop_assert!(!o[0].contains(next));
                }
                RouteStep::Blocked => prop_assert!(false, "one obstacle never blocks"),
            }
        }
    }
}
