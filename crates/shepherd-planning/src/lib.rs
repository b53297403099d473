//! Path planning for shepherding (the paper's two stages) with a self-adaptive differential
//! evolution, and an exact reference to measure it against.
//!
//! ```
//! use shepherd_geom::{Circle, Vec2};
//! use shepherd_planning::{exact_shortest_path, Stage2Scene, FieldBounds, PlannerConfig};
//!
//! // Stage 2: the flock (centre (80, 80), radius 5) to the goal (0, 0) past one obstacle.
//! let obstacles = [Circle::new(Vec2::new(40.0, 40.0), 10.0)];
//! let field = FieldBounds::square(200.0);
//! let config = PlannerConfig { exact: true, ..PlannerConfig::default() }; // paper's budget
//! let stage2 = Stage2Scene {
//!     gcm: Vec2::new(80.0, 80.0),
//!     goal: Vec2::ZERO,
//!     obstacles: &obstacles,
//!     flock_radius: 5.0,
//!     bounds: field,
//! };
//! let report = stage2.plan(&config, 42)?;
//! assert!(report.is_feasible());
//! assert_eq!(report.samples.len(), 100);
//! let exact = report.exact.unwrap()?;
//! assert!(exact.ratio > 0.99 && exact.ratio < 1.03, "DE/exact = {}", exact.ratio);
//!
//! // The exact reference on its own: the obstacle inflated by the flock radius.
//! let direct = exact_shortest_path(Vec2::new(80.0, 80.0), Vec2::ZERO, &obstacles, 5.0)?;
//! assert!((direct.length - exact.path.length).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! - [`PathProblem`]: the paper's path problem ("Evaluation") as a [`shepherd_de::Problem`]:
//!   stage 1 ([`PathProblem::stage1`], sheep safety circles + obstacles) and stage 2
//!   ([`PathProblem::stage2`], obstacles kept clear of the flock circle).
//! - [`plan`], and [`Stage1Scene`] / [`Stage2Scene`] (a stage's scene as named fields, built
//!   once; `.plan(&config, seed)`): run the DE (population 30, 150 generations,
//!   `D = 3` by default) and report the path, optionally with the exact optimum.
//! - [`Optimizer`] (`PlannerConfig::optimizer`, scenario key `planner.optimizer`): the paper's
//!   DE by default, or DE/rand/1, SHADE, or argmin's particle swarm or Nelder–Mead at the same
//!   evaluation budget, for comparing optimisers (the paper's future work).
//! - [`exact_shortest_path`]: the shortest collision-free path among circles (tangent
//!   visibility graph + Dijkstra).
//! - [`Unswdst1Policy`] (settings [`Unswdst1Config`]): the paper's two-stage framework,
//!   UNSWDST1, as a [`shepherd_flock::HerdingPolicy`]; [`place_driving_point`] places the
//!   stage-1 driving point so that stage 1 is feasible at its end.
//!
//! Everything is re-exported at the crate root; the modules only organise the source.

mod bounds;
mod error;
mod exact;
mod grid;
mod homotopy;
mod initial;
mod navigate;
mod optimizer;
mod planner;
mod policy;
mod problem;
mod scenes;
#[cfg(test)]
mod test_world;

pub use bounds::FieldBounds;
pub use error::{ExactError, PlanError, PolicyError, ProblemError};
pub use exact::{exact_shortest_path, ExactPath, PathPiece, MAX_EXACT_CIRCLES};
pub use homotopy::other_side;
pub use initial::InitialPaths;
pub use navigate::{
    route_step, routed_collecting_point, Navigated, NavigationConfig, NavigationStats, Navigator,
    RouteStep,
};
pub use optimizer::{penalised, Optimizer};
pub use planner::{plan, ExactComparison, PlanReport, PlannerConfig, Stage1Scene, Stage2Scene};
pub use policy::{
    place_driving_point, DrivingPointRule, PlanStage, PolicyPlan, ResolvedSettings, Stage1Aim,
    Stage1Pace, Unswdst1Config, Unswdst1Policy, Unswdst1Stats,
};
pub use problem::{ClearanceCheck, PathConfig, PathProblem, MAX_CIRCLES, MAX_SAMPLES};
pub use scenes::{random_scene, RandomScene};

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
