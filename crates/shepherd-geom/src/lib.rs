//! Geometry for shepherd: 2-D vectors, circles, segments, a MATLAB-compatible cubic spline and
//! the paper's sampled way-point paths.
//!
//! ```
//! use shepherd_geom::{polyline_length, Circle, CubicSpline, PathSampler, Vec2};
//!
//! // The paper's path: 3 way-points between a start and a target, sampled at 100 points.
//! let sampler = PathSampler::new(3)?;
//! let start = Vec2::new(0.0, 0.0);
//! let target = Vec2::new(10.0, 0.0);
//! // The optimiser's decision vector: [x1, y1, x2, y2, x3, y3].
//! let decision = [2.5, 1.0, 5.0, 2.0, 7.5, 1.0];
//! let mut path = vec![Vec2::ZERO; sampler.samples()];
//! let length = sampler.flat_length(start, &decision, target, &mut path)?;
//! assert_eq!(path[0], start);
//! assert_eq!(path[99], target);
//! assert!(length > 10.0 && length < 12.0);
//!
//! // Is a sampled point inside an obstacle? Does a segment touch it?
//! let rock = Circle::new(Vec2::new(5.0, -1.0), 1.5);
//! let worst = path.iter().map(|&p| rock.signed_distance(p)).fold(f64::INFINITY, f64::min);
//! assert!(worst > 0.0);
//! assert!(rock.intersects_segment(start, target));
//! assert!(polyline_length(&path) == length);
//!
//! // The spline itself, as MATLAB's `spline(x, y)`; bad input is an error, not a panic.
//! let s = CubicSpline::new(&[0.0, 1.0, 2.0, 3.0], &[0.0, 1.0, 8.0, 27.0])?;
//! assert!((s.value(1.5) - 3.375).abs() < 1e-12); // not-a-knot reproduces t³
//! assert!(CubicSpline::new(&[0.0, 0.0], &[1.0, 2.0]).is_err());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Everything is re-exported at the crate root; the modules only organise the source.

mod circle;
mod error;
pub mod math;
mod path;
mod segment;
mod spline;

pub use circle::Circle;
pub use error::{PathError, SplineError};
pub use math::{Real, Vec2};
pub use path::{PathSampler, DEFAULT_SAMPLES, MAX_WEIGHTS};
pub use segment::{closest_point_on_segment, point_segment_distance, polyline_length};
pub use spline::CubicSpline;

/// The README's example is compiled and run as a doctest, so it cannot go stale.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
