//! The exact visibility-graph reference against hand-computed cases, and its properties.

use proptest::prelude::*;
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;
use shepherd_planning::{exact_shortest_path, ExactPath, PathPiece};
use std::f64::consts::PI;

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

fn c(x: f64, y: f64, r: f64) -> Circle {
    Circle::new(v(x, y), r)
}

/// The pieces join up, run from `start` to `target`, and their lengths add up to `length`.
fn assert_consistent(p: &ExactPath, start: Vec2, target: Vec2) {
    let first = p.pieces.first().map_or(start, PathPiece::start);
    let last = p.pieces.last().map_or(target, PathPiece::end);
    assert!(first.distance(start) < 1e-9, "starts at {first}");
    assert!(last.distance(target) < 1e-9, "ends at {last}");
    for w in p.pieces.windows(2) {
        assert!(
            w[0].end().distance(w[1].start()) < 1e-7,
            "gap between {:?} and {:?}",
            w[0],
            w[1]
        );
    }
    let sum: f64 = p.pieces.iter().map(PathPiece::length).sum();
    assert!((sum - p.length).abs() < 1e-9 * p.length.max(1.0));
}

/// Smallest `distance − radius` over points spaced along the true path and every circle.
fn min_clearance(p: &ExactPath, circles: &[Circle], clearance: f64) -> f64 {
    let mut worst = f64::INFINITY;
    for piece in &p.pieces {
        for k in 0..=200 {
            let q = piece.point_at(k as f64 / 200.0);
            for ci in circles {
                worst = worst.min(q.distance(ci.center) - ci.radius - clearance);
            }
        }
    }
    worst
}

#[test]
fn no_obstacle_is_the_straight_line() {
    let (s, t) = (v(1.0, 2.0), v(7.0, -6.0));
    let p = exact_shortest_path(s, t, &[], 0.0).unwrap();
    assert!((p.length - 10.0).abs() < 1e-12);
    assert_eq!(p.pieces.len(), 1);
    assert_consistent(&p, s, t);
}

#[test]
fn circle_touching_nothing_leaves_the_straight_line() {
    let (s, t) = (v(0.0, 0.0), v(10.0, 0.0));
    let p = exact_shortest_path(s, t, &[c(5.0, 8.0, 3.0)], 0.0).unwrap();
    assert!((p.length - 10.0).abs() < 1e-12);
    // Tangent to the segment (distance = radius): touching is not entering.
    let p = exact_shortest_path(s, t, &[c(5.0, 3.0, 3.0)], 0.0).unwrap();
    assert!((p.length - 10.0).abs() < 1e-12);
    // Clearance makes the same circle block.
    let p = exact_shortest_path(s, t, &[c(5.0, 3.0, 3.0)], 0.5).unwrap();
    assert!(p.length > 10.0 + 1e-6);
}

/// One circle (centre `C`, radius `r`) on the segment, endpoints at distances `d₁`, `d₂` from
/// `C` on opposite sides. Each tangent has length `√(dᵢ² − rᵢ²)` (right angle at the tangent
/// point). Seen from `C`, the tangent point is `αᵢ = acos(r/dᵢ)` away from the direction of its
/// endpoint; the two endpoint directions are `π` apart, so the arc between the tangent points
/// spans `π − α₁ − α₂`. Length = `√(d₁² − r²) + √(d₂² − r²) + r(π − α₁ − α₂)`.
#[test]
fn one_circle_on_the_segment_is_two_tangents_and_an_arc() {
    for (d1, d2, r) in [(10.0, 10.0, 5.0), (6.0, 15.0, 4.0), (3.0, 3.0, 2.999)] {
        let (s, t) = (v(-d1, 0.0), v(d2, 0.0));
        let expected = (d1 * d1 - r * r).sqrt()
            + (d2 * d2 - r * r).sqrt()
            + r * (PI - (r / d1).acos() - (r / d2).acos());
        let p = exact_shortest_path(s, t, &[c(0.0, 0.0, r)], 0.0).unwrap();
        assert!(
            (p.length - expected).abs() < 1e-9,
            "{} vs {expected}",
            p.length
        );
        assert_eq!(p.pieces.len(), 3);
        assert!(matches!(p.pieces[1], PathPiece::Arc { .. }));
        assert_consistent(&p, s, t);
    }
    // With clearance 1, the same as radius r + 1.
    let p = exact_shortest_path(v(-10.0, 0.0), v(10.0, 0.0), &[c(0.0, 0.0, 4.0)], 1.0).unwrap();
    let expected = 2.0 * 75f64.sqrt() + 5.0 * PI / 3.0;
    assert!((p.length - expected).abs() < 1e-9);
}

/// Circles A = ((0, 3), 5) and B = ((0, −3), 5) overlap (centres 6 apart), so nothing passes
/// between them; by symmetry the path goes over A (or under B), never through the lens.
/// Over A: from A's centre the endpoints are at distance `d = √109`, in directions
/// `(∓10, −3)`, which are `2·atan(10/3)` apart through the bottom, so `2π − 2·atan(10/3)`
/// through the top; the arc spans that minus `2·acos(5/d)`.
#[test]
fn two_overlapping_circles_block_together() {
    let (s, t) = (v(-10.0, 0.0), v(10.0, 0.0));
    let circles = [c(0.0, 3.0, 5.0), c(0.0, -3.0, 5.0)];
    let d = 109f64.sqrt();
    let arc = 2.0 * PI - 2.0 * (10.0f64 / 3.0).atan() - 2.0 * (5.0 / d).acos();
    let expected = 2.0 * (d * d - 25.0).sqrt() + 5.0 * arc;
    let p = exact_shortest_path(s, t, &circles, 0.0).unwrap();
    assert!(
        (p.length - expected).abs() < 1e-9,
        "{} vs {expected}",
        p.length
    );
    assert_consistent(&p, s, t);
    assert!(min_clearance(&p, &circles, 0.0) > -1e-9);
}

/// A ring of overlapping circles around the target: no way in.
#[test]
fn enclosed_target_is_unreachable() {
    let ring: Vec<Circle> = (0..8)
        .map(|k| {
            let a = k as f64 * PI / 4.0;
            c(5.0 * a.cos(), 5.0 * a.sin(), 3.0)
        })
        .collect();
    let e = exact_shortest_path(v(20.0, 1.0), v(0.0, 0.0), &ring, 0.0).unwrap_err();
    assert!(e.is_unreachable(), "{e}");
    // Shrink them so that they no longer overlap: the target becomes reachable.
    let small: Vec<Circle> = ring.iter().map(|ci| Circle::new(ci.center, 1.5)).collect();
    let p = exact_shortest_path(v(20.0, 1.0), v(0.0, 0.0), &small, 0.0).unwrap();
    assert!(min_clearance(&p, &small, 0.0) > -1e-9);
}

#[test]
fn endpoint_inside_is_an_error() {
    let circles = [c(0.0, 0.0, 5.0)];
    let e = exact_shortest_path(v(1.0, 1.0), v(10.0, 0.0), &circles, 0.0).unwrap_err();
    assert_eq!((e.endpoint(), e.circle()), (Some("start"), Some(0)));
    assert_eq!(e.to_string(), "the start lies inside circle 0");
    let e = exact_shortest_path(v(10.0, 0.0), v(5.5, 0.0), &circles, 1.0).unwrap_err();
    assert_eq!((e.endpoint(), e.circle()), (Some("target"), Some(0)));
    let e = exact_shortest_path(v(f64::NAN, 0.0), v(1.0, 0.0), &[], 0.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid input: start and target must be finite"
    );
    let e = exact_shortest_path(v(10.0, 0.0), v(20.0, 0.0), &[c(0.0, 0.0, 0.0)], 0.0).unwrap_err();
    assert_eq!((e.endpoint(), e.circle()), (None, Some(0)));
    assert!(!e.is_unreachable());
}

/// An endpoint that exact arithmetic puts outside the circle (by ≈ 1.9e-16: checked with
/// rational arithmetic, `(px − cx)² + (py − cy)² − r²` > 0 over the exact binary values) while
/// the floating-point squared distance is below `r²`. The squared-distance test without
/// tolerance called it inside; it is within the documented touching tolerance (relative 1e-9),
/// so it is accepted as start and as target, and the path goes round the circle from it.
#[test]
fn near_touching_endpoint_is_not_inside() {
    let circle = c(12.345, 67.89, 7.3);
    let p = v(18.079195921209035, 63.37236819371148);
    // The float test that rejected it (`Circle::contains` is `|p − c|² < r²`).
    assert!(circle.contains(p));
    assert!((p.distance(circle.center) - 7.3).abs() < 1e-14);
    // Straight away from the circle.
    let away = circle.center + (p - circle.center) * 3.0;
    let path = exact_shortest_path(p, away, &[circle], 0.0).unwrap();
    assert!((path.length - p.distance(away)).abs() < 1e-9);
    // To the far side: round the circle (tangent from the target, an arc from `p`).
    let far = circle.center - (p - circle.center) * 3.0;
    for (s, t) in [(p, far), (far, p)] {
        let path = exact_shortest_path(s, t, &[circle], 0.0).unwrap();
        assert_consistent(&path, s, t);
        // Exactly: tangent length √(d² − r²) and the arc π − acos(r/d) for d = 3r.
        let (r, d) = (7.3f64, 3.0 * 7.3);
        let expected = (d * d - r * r).sqrt() + r * (PI - (r / d).acos());
        assert!(
            (path.length - expected).abs() < 1e-9,
            "{} vs {expected}",
            path.length
        );
        assert!(min_clearance(&path, &[circle], 0.0) > -1e-9);
    }
    // Inside beyond the tolerance is still an error.
    let deeper = circle.center + (p - circle.center) * (1.0 - 1e-6);
    let e = exact_shortest_path(deeper, far, &[circle], 0.0).unwrap_err();
    assert_eq!((e.endpoint(), e.circle()), (Some("start"), Some(0)));
}

fn segment_free(a: Vec2, b: Vec2, circles: &[Circle], clearance: f64) -> bool {
    (0..=400).all(|k| {
        let q = a.lerp(b, k as f64 / 400.0);
        circles
            .iter()
            .all(|ci| q.distance(ci.center) >= ci.radius + clearance)
    })
}

fn arb_circles() -> impl Strategy<Value = Vec<Circle>> {
    prop::collection::vec((10.0..90.0f64, 10.0..90.0f64, 2.0..15.0f64), 0..8)
        .prop_map(|v| v.into_iter().map(|(x, y, r)| c(x, y, r)).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Exact length ≥ straight distance; the path joins up and clears every circle; and it is
    /// no longer than any feasible polyline through random way-points (found by rejection).
    #[test]
    fn exact_is_feasible_and_shortest(
        circles in arb_circles(),
        clearance in 0.0..3.0f64,
        s in (0.0..100.0f64, 0.0..100.0f64),
        t in (0.0..100.0f64, 0.0..100.0f64),
        via in prop::collection::vec((-20.0..120.0f64, -20.0..120.0f64), 1..4),
    ) {
        let (s, t) = (v(s.0, s.1), v(t.0, t.1));
        let inside = |p: Vec2| circles.iter().any(|ci| p.distance(ci.center) < ci.radius + clearance);
        prop_assume!(!inside(s) && !inside(t));
        match exact_shortest_path(s, t, &circles, clearance) {
            Ok(p) => {
                prop_assert!(p.length >= s.distance(t) - 1e-9);
                assert_consistent(&p, s, t);
                prop_assert!(min_clearance(&p, &circles, clearance) > -1e-7);
                let mut pts = vec![s];
                pts.extend(via.iter().map(|&(x, y)| v(x, y)));
                pts.push(t);
                if pts.windows(2).all(|w| segment_free(w[0], w[1], &circles, clearance)) {
                    let len: f64 = pts.windows(2).map(|w| w[0].distance(w[1])).sum();
                    prop_assert!(p.length <= len + 1e-9, "exact {} > feasible polyline {}", p.length, len);
                }
            }
            Err(e) if e.is_unreachable() => {
                // Then no random polyline may be feasible either.
                let mut pts = vec![s];
                pts.extend(via.iter().map(|&(x, y)| v(x, y)));
                pts.push(t);
                prop_assert!(!pts.windows(2).all(|w| segment_free(w[0], w[1], &circles, clearance)));
            }
            Err(e) => prop_assert!(false, "unexpected error {e}"),
        }
    }
}
