//! Tangent constructions between points and circles.
//!
//! Notation: `u(θ) = (cos θ, sin θ)`.
//!
//! * From a point `P` at distance `d ≥ r` from the centre `C` of a circle of radius `r`, the two
//!   tangent points are `C + r·u(φ ± α)` with `φ` the polar angle of `P − C` and `cos α = r/d`
//!   (the radius to the tangent point is perpendicular to the tangent, so the triangle
//!   `C`–tangent point–`P` has a right angle at the tangent point). The tangent length is
//!   `√(d² − r²)`.
//! * Between circles `(C₁, r₁)` and `(C₂, r₂)` with `d = |C₂ − C₁|` and `θ` the polar angle of
//!   `C₂ − C₁`: with a unit normal `n = u(θ ± β)`, the outer tangents touch at `C₁ + r₁n` and
//!   `C₂ + r₂n`; the segment between them is perpendicular to `n` iff `d·cos β = r₁ − r₂`
//!   (exists iff `d > |r₁ − r₂|`). The inner tangents touch at `C₁ + r₁n` and `C₂ − r₂n`, with
//!   `d·cos β = r₁ + r₂` (exists iff `d > r₁ + r₂`).

use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// A point on a circle: its position and polar angle around the centre.
#[derive(Debug, Clone, Copy)]
pub(crate) struct OnCircle {
    pub(crate) pos: Vec2,
    pub(crate) angle: f64,
}

fn on(c: &Circle, angle: f64) -> OnCircle {
    OnCircle {
        pos: c.center + c.radius * Vec2::from_angle(angle),
        angle,
    }
}

/// The two tangent points on `c` seen from `p` (coincident if `p` is on the circle, or inside
/// it by at most `tol`: then both are `p`'s projection on the circle), or `None` if `p` is
/// inside by more than `tol`.
pub(crate) fn point_tangents(p: Vec2, c: &Circle, tol: f64) -> Option<[OnCircle; 2]> {
    let v = p - c.center;
    let d = v.length();
    if d < c.radius - tol {
        return None;
    }
    let phi = v.y.atan2(v.x);
    let alpha = (c.radius / d).clamp(-1.0, 1.0).acos();
    Some([on(c, phi + alpha), on(c, phi - alpha)])
}

/// The bitangent segments between `a` and `b`: up to two outer and two inner ones, as pairs
/// (point on `a`, point on `b`).
pub(crate) fn bitangents(a: &Circle, b: &Circle) -> impl Iterator<Item = (OnCircle, OnCircle)> {
    let v = b.center - a.center;
    let d = v.length();
    let theta = v.y.atan2(v.x);
    let mut out = [None; 4];
    if d > (a.radius - b.radius).abs() {
        let beta = ((a.radius - b.radius) / d).clamp(-1.0, 1.0).acos();
        out[0] = Some((on(a, theta + beta), on(b, theta + beta)));
        out[1] = Some((on(a, theta - beta), on(b, theta - beta)));
    }
    if d > a.radius + b.radius {
        let beta = ((a.radius + b.radius) / d).clamp(-1.0, 1.0).acos();
        let pi = std::f64::consts::PI;
        out[2] = Some((on(a, theta + beta), on(b, theta + beta + pi)));
        out[3] = Some((on(a, theta - beta), on(b, theta - beta + pi)));
    }
    out.into_iter().flatten()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle(x: f64, y: f64, r: f64) -> Circle {
        Circle::new(Vec2::new(x, y), r)
    }

    #[test]
    fn point_tangents_are_perpendicular_to_radius() {
        let c = circle(1.0, 2.0, 3.0);
        let p = Vec2::new(9.0, -1.0);
        for t in point_tangents(p, &c, 0.0).unwrap() {
            assert!(((t.pos - c.center).length() - 3.0).abs() < 1e-12);
            assert!((t.pos - c.center).dot(p - t.pos).abs() < 1e-9);
        }
        assert!(point_tangents(Vec2::new(1.5, 2.0), &c, 0.0).is_none());
        // Inside by less than the tolerance: both tangent points are the projection.
        let q = Vec2::new(1.0, 2.0 + 3.0 - 1e-12);
        let [a, b] = point_tangents(q, &c, 1e-9).unwrap();
        assert!(a.pos.distance(Vec2::new(1.0, 5.0)) < 1e-12);
        assert!(b.pos.distance(a.pos) < 1e-12);
        assert!(point_tangents(q, &c, 0.0).is_none());
    }

    #[test]
    fn bitangents_touch_both_circles_perpendicularly() {
        let a = circle(0.0, 0.0, 2.0);
        let b = circle(10.0, 3.0, 1.0);
        let all: Vec<_> = bitangents(&a, &b).collect();
        assert_eq!(all.len(), 4);
        for (p, q) in all {
            let dir = q.pos - p.pos;
            assert!((p.pos - a.center).dot(dir).abs() < 1e-9);
            assert!((q.pos - b.center).dot(dir).abs() < 1e-9);
            assert!((p.pos.distance(a.center) - 2.0).abs() < 1e-12);
            assert!((q.pos.distance(b.center) - 1.0).abs() < 1e-12);
        }
        // Overlapping circles: outer tangents only.
        assert_eq!(bitangents(&a, &circle(2.5, 0.0, 1.0)).count(), 2);
        // Nested circles: none.
        assert_eq!(bitangents(&a, &circle(0.5, 0.0, 1.0)).count(), 0);
    }

    /// The segment distance the visibility graph tests its segments with.
    #[test]
    fn segment_distance_cases() {
        let segment_distance = |a, b, c| shepherd_geom::point_segment_distance(c, a, b);
        let a = Vec2::ZERO;
        let b = Vec2::new(10.0, 0.0);
        assert!((segment_distance(a, b, Vec2::new(5.0, 3.0)) - 3.0).abs() < 1e-12);
        assert!((segment_distance(a, b, Vec2::new(-4.0, 3.0)) - 5.0).abs() < 1e-12);
        assert!((segment_distance(a, a, Vec2::new(3.0, 4.0)) - 5.0).abs() < 1e-12);
    }
}
