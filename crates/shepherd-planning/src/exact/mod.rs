//! The exact reference: the shortest collision-free path among circles, from the tangent
//! visibility graph (bitangents between circles, tangents from start and target, arcs along
//! the circles between tangent points) searched with Dijkstra.

mod graph;
mod path;
mod tangent;

pub use path::{ExactPath, PathPiece};

use crate::error::{ExactError, ExactErrorKind};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// The largest number of circles [`exact_shortest_path`] accepts. The tangent visibility
/// graph tests each of the ≤ 4·n² bitangents against every circle (O(n³) time) and may keep
/// O(n²) nodes: at this count a plan takes well under a few seconds and < 100 MB in the worst
/// arrangement.
pub const MAX_EXACT_CIRCLES: usize = 300;

/// The shortest path from `start` to `target` that does not enter any circle of `circles`
/// inflated by `clearance` (radius + clearance).
///
/// Touching a circle is allowed (the path runs along its boundary). Overlapping circles are
/// handled: tangent points inside another circle are discarded and an arc is an edge only if
/// it does not run into another circle.
///
/// # Errors
/// An [`ExactError`]: non-finite input, a negative clearance or a non-positive inflated radius
/// ([`ExactError::circle`] names the circle); start or target strictly inside an inflated
/// circle ([`ExactError::endpoint`]; on the boundary up to the relative tolerance 1e-9 is not
/// inside); more than [`MAX_EXACT_CIRCLES`] circles ([`ExactError::circle_count`]); no path,
/// e.g. target enclosed by circles ([`ExactError::is_unreachable`]).
pub fn exact_shortest_path(
    start: Vec2,
    target: Vec2,
    circles: &[Circle],
    clearance: f64,
) -> Result<ExactPath, ExactError> {
    if !start.is_finite() || !target.is_finite() {
        return Err(ExactError::new(ExactErrorKind::InvalidInput(
            "start and target must be finite",
        )));
    }
    if !(clearance.is_finite() && clearance >= 0.0) {
        return Err(ExactError::new(ExactErrorKind::InvalidInput(
            "clearance must be finite and >= 0",
        )));
    }
    if circles.len() > MAX_EXACT_CIRCLES {
        return Err(ExactError::new(ExactErrorKind::TooManyCircles {
            got: circles.len(),
            max: MAX_EXACT_CIRCLES,
        }));
    }
    let inflated: Vec<Circle> = circles
        .iter()
        .map(|c| Circle::new(c.center, c.radius + clearance))
        .collect();
    for (index, c) in inflated.iter().enumerate() {
        if !(c.center.is_finite() && c.radius.is_finite() && c.radius > 0.0) {
            return Err(ExactError::new(ExactErrorKind::InvalidCircle { index }));
        }
        for (which, p) in [("start", start), ("target", target)] {
            // The graph's own test, with its touching tolerance (relative 1e-9): an endpoint
            // on the boundary up to rounding is not inside.
            if graph::strictly_inside(p, c) {
                return Err(ExactError::new(ExactErrorKind::EndpointInside {
                    which,
                    index,
                }));
            }
        }
    }
    graph::Graph::build(start, target, &inflated)
        .shortest()
        .ok_or(ExactError::new(ExactErrorKind::Unreachable))
}
