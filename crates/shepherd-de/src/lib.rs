//! Self-adaptive differential evolution (DE) for bounded, constrained, single-objective
//! minimisation.
//!
//! ```
//! use shepherd_de::{De, Evaluation, Problem};
//!
//! /// Minimise Σ x² on [−5, 5]³ subject to x₀ ≥ 1.
//! struct Shifted;
//!
//! impl Problem for Shifted {
//!     type Error = std::convert::Infallible;
//!     fn dimension(&self) -> usize { 3 }
//!     fn bounds(&self, _j: usize) -> (f64, f64) { (-5.0, 5.0) }
//!     fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
//!         Ok(Evaluation {
//!             objective: x.iter().map(|v| v * v).sum(),
//!             violation: (1.0 - x[0]).max(0.0),
//!         })
//!     }
//! }
//!
//! let de = De::builder().population(30).max_generations(300).build()?;
//! let solution = de.solve(&Shifted, 42)?;
//! assert!(solution.is_feasible());
//! assert!((solution.objective - 1.0).abs() < 1e-6);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The algorithm is the paper's: current-to-pbest/1/bin (x_φ from the best 10 %), bound
//! violations clamped to the bound, selection by the feasibility rules, and F/Cr drawn from a
//! success-history memory updated with constraint-aware weights. Alternatives: [`Strategy::Rand1`],
//! SHADE's archive ([`Strategy::CurrentToPBestArchive`]), fixed parameters and SHADE's weights
//! ([`ParameterControl`], [`Weights`]).
//!
//! - Configure with [`De::builder`]; invalid settings are [`ConfigError`]s naming the setting
//!   ([`ConfigError::field`]), never panics; every numeric setting has a checked range ([`De`]).
//! - Budget: the default of 150 generations applies only while no budget is set, so
//!   `max_evaluations(n)` alone runs `n` evaluations; with both limits the first reached stops.
//! - Several constraints: make `violation` the sum of each constraint's positive violation (0
//!   iff all hold; see [`Evaluation`]).
//! - Run with [`De::solve`] (a `u64` seed for a [`rand_chacha::ChaCha8Rng`]; same seed, same
//!   result, bit for bit), [`De::solve_with_observer`] or [`De::solve_with_rng`].
//! - An evaluation error aborts the run: [`SolveError::evaluation_error`].
//! - Feature `rayon`: `DeBuilder::parallel(true)` evaluates each generation's trials in parallel, with
//!   results bit-identical to the serial run; the problem must then be `Sync` ([`MaybeSync`]).
//!
//! - Presets: [`DeBuilder::lshade`] (L-SHADE, Tanabe & Fukunaga 2014) and [`DeBuilder::jso`]
//!   (jSO, Brest, Maučec & Bošković 2017), see [`Variant`]; they need `max_evaluations`.
//! - Integer and discrete variables: [`Problem::kind`] / [`VariableKind`]; the vector evaluated
//!   is the vector stored.
//! - Constraints: Deb's feasibility rules (default) or the ε-constrained method
//!   ([`ConstraintHandling`]).
//! - Equality-heavy problems: the opt-in gradient-based repair of infeasible trials
//!   ([`GradientRepair`], Takahama & Sakai 2006) for problems that expose their individual
//!   constraint values ([`Problem::constraint_values`], [`ConstraintValues`]); its evaluations
//!   count against the budget.
//! - Without `population(n)` the population scales with the dimension
//!   ([`De::default_population`]).
//!
//! The decisions the paper leaves open are documented where they are made: [`Strategy`] (p-best
//! set size), [`ParameterControl`] and [`Weights`] (memory size, success, ξ edge cases),
//! [`feasibility_cmp`] (NaN), [`StopReason`] (order of the criteria).

mod config;
mod error;
mod eval;
mod kind;
mod memory;
mod observer;
mod problem;
mod repair;
mod result;
mod rng;
mod selection;
mod solver;
mod strategy;
mod variant;

pub use config::{De, DeBuilder};
pub use error::{ConfigError, SolveError};
pub use eval::MaybeSync;
pub use memory::{weighted_arithmetic_mean, weighted_lehmer_mean, ParameterControl, Weights};
pub use observer::{NoopObserver, Observer, PopulationStats, Progress};
pub use problem::{ConstraintValues, Evaluation, Problem, VariableKind};
pub use repair::GradientRepair;
pub use result::{Solution, StopReason};
pub use selection::feasibility_cmp;
pub use strategy::Strategy;
pub use variant::{ConstraintHandling, Variant};

/// The README's example is compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
