//! The exact shortest path: straight segments and circular arcs.

use shepherd_geom::math::Vec2;

/// One piece of an [`ExactPath`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathPiece {
    /// A straight segment.
    Segment {
        /// Where the segment starts.
        from: Vec2,
        /// Where the segment ends.
        to: Vec2,
    },
    /// An arc along a (clearance-inflated) circle.
    Arc {
        /// Centre of the circle.
        center: Vec2,
        /// Radius of the circle (obstacle radius + clearance).
        radius: f64,
        /// Polar angle (radians) of the arc's first point around `center`.
        start_angle: f64,
        /// Signed angle swept (radians, counter-clockwise positive).
        sweep: f64,
    },
}

impl PathPiece {
    /// Length of the piece.
    pub fn length(&self) -> f64 {
        match *self {
            PathPiece::Segment { from, to } => from.distance(to),
            PathPiece::Arc { radius, sweep, .. } => radius * sweep.abs(),
        }
    }

    /// The point at fraction `s ∈ [0, 1]` of the piece (on the true segment or arc).
    pub fn point_at(&self, s: f64) -> Vec2 {
        match *self {
            PathPiece::Segment { from, to } => from.lerp(to, s),
            PathPiece::Arc {
                center,
                radius,
                start_angle,
                sweep,
            } => center + radius * Vec2::from_angle(start_angle + s * sweep),
        }
    }

    /// First point of the piece.
    pub fn start(&self) -> Vec2 {
        match *self {
            PathPiece::Segment { from, .. } => from,
            PathPiece::Arc {
                center,
                radius,
                start_angle,
                ..
            } => center + radius * Vec2::from_angle(start_angle),
        }
    }

    /// Last point of the piece.
    pub fn end(&self) -> Vec2 {
        match *self {
            PathPiece::Segment { to, .. } => to,
            PathPiece::Arc {
                center,
                radius,
                start_angle,
                sweep,
            } => center + radius * Vec2::from_angle(start_angle + sweep),
        }
    }
}

/// The exact shortest collision-free path from start to target.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactPath {
    /// Total length (sum of the pieces' lengths).
    pub length: f64,
    /// Segments and arcs in order from start to target (empty if start == target).
    pub pieces: Vec<PathPiece>,
}

impl ExactPath {
    /// The point at arc length `s` from the start (the start for `s ≤ 0`, the target for
    /// `s ≥ length`; pieces of zero length are passed over); `None` for a path with no pieces
    /// (start = target).
    pub fn point_at_arc(&self, s: f64) -> Option<Vec2> {
        let mut left = s.max(0.0);
        for piece in &self.pieces {
            let l = piece.length();
            if left <= l && l > 0.0 {
                return Some(piece.point_at(left / l));
            }
            left -= l;
        }
        self.pieces.last().map(PathPiece::end)
    }

    /// A polyline through the path: segment end points, and arcs subdivided so that no chord
    /// spans more than `max_step` of arc length (`max_step > 0`). Starts at the start and ends
    /// at the target.
    pub fn polyline(&self, max_step: f64) -> Vec<Vec2> {
        let step = if max_step > 0.0 { max_step } else { 1.0 };
        let mut out = Vec::new();
        for piece in &self.pieces {
            if out.is_empty() {
                out.push(piece.start());
            }
            match *piece {
                PathPiece::Segment { to, .. } => out.push(to),
                PathPiece::Arc {
                    center,
                    radius,
                    start_angle,
                    sweep,
                } => {
                    let n = ((radius * sweep.abs()) / step).ceil().max(1.0) as usize;
                    for k in 1..=n {
                        let a = start_angle + sweep * (k as f64 / n as f64);
                        out.push(center + radius * Vec2::from_angle(a));
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    /// A segment of length 3, a quarter circle of radius 2 (length π), a segment of length 1.
    fn hook() -> ExactPath {
        let pieces = vec![
            PathPiece::Segment {
                from: Vec2::new(-3.0, 0.0),
                to: Vec2::ZERO,
            },
            PathPiece::Arc {
                center: Vec2::new(0.0, 2.0),
                radius: 2.0,
                start_angle: -FRAC_PI_2,
                sweep: FRAC_PI_2,
            },
            PathPiece::Segment {
                from: Vec2::new(2.0, 2.0),
                to: Vec2::new(2.0, 3.0),
            },
        ];
        ExactPath {
            length: 3.0 + std::f64::consts::PI + 1.0,
            pieces,
        }
    }

    #[test]
    fn point_at_arc_walks_the_pieces_in_order() {
        let p = hook();
        let at = |s: f64| p.point_at_arc(s).unwrap();
        assert!(at(-1.0).distance(Vec2::new(-3.0, 0.0)) < 1e-12);
        assert!(at(1.5).distance(Vec2::new(-1.5, 0.0)) < 1e-12);
        assert!(at(3.0).distance(Vec2::ZERO) < 1e-12);
        // Half-way round the arc: 45° from its start, at the centre plus 2·(sin 45°, −cos 45°).
        let half = 3.0 + std::f64::consts::FRAC_PI_2;
        let h = std::f64::consts::FRAC_1_SQRT_2 * 2.0;
        assert!(at(half).distance(Vec2::new(h, 2.0 - h)) < 1e-12);
        assert!(at(p.length - 0.5).distance(Vec2::new(2.0, 2.5)) < 1e-12);
        assert!(at(p.length + 7.0).distance(Vec2::new(2.0, 3.0)) < 1e-12);
        let empty = ExactPath {
            length: 0.0,
            pieces: vec![],
        };
        assert_eq!(empty.point_at_arc(1.0), None);
        // A piece of zero length is passed over: the point is on the next one.
        let p0 = Vec2::new(1.0, 1.0);
        let stub = ExactPath {
            length: 2.0,
            pieces: vec![
                PathPiece::Segment { from: p0, to: p0 },
                PathPiece::Segment {
                    from: p0,
                    to: Vec2::new(3.0, 1.0),
                },
            ],
        };
        assert_eq!(stub.point_at_arc(0.0), Some(p0));
        assert_eq!(stub.point_at_arc(0.5), Some(Vec2::new(1.5, 1.0)));
    }
}
