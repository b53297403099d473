//! Statistics for comparing simulation runs: Wilson intervals, descriptives, seeded bootstrap
//! CIs, Mann–Whitney U, Vargha–Delaney A12 and Holm's correction.
//!
//! Pure functions over `&[f64]` and small result structs; no I/O, no global state. Bad input
//! (an empty sample, a NaN, `n = 0`) is a [`StatsError`], never a NaN or a panic.
//!
//! ```
//! use shepherd_stats::{a12, describe, mann_whitney_u, wilson_95, Magnitude, UMethod};
//!
//! let ours = [233.0, 240.0, 229.0, 251.0];
//! let theirs = [296.0, 281.0, 310.0, 288.0, 301.0];
//! let d = describe(&ours)?;
//! assert_eq!((d.n, d.median), (4, 236.5));
//! let t = mann_whitney_u(&ours, &theirs)?;
//! assert_eq!((t.u, t.method), (0.0, UMethod::Exact)); // exact: a sample of ≤ 8, no ties
//! assert!(t.p_value < 0.02);
//! assert_eq!(a12(&ours, &theirs)?.magnitude, Magnitude::Large);
//! assert!(wilson_95(4, 4)?.lower > 0.5);
//! # Ok::<(), shepherd_stats::StatsError>(())
//! ```
//!
//! Everything is re-exported at the crate root; the modules only organise the source. The
//! crate README's Decisions table says which definition each statistic follows and where its
//! reference values came from.

mod bootstrap;
mod descriptive;
mod effect_size;
mod error;
mod exact_u;
mod holm;
mod interval;
mod mann_whitney;
mod normal;
mod rank;
mod rng;
mod wilson;

pub use bootstrap::{bootstrap_mean_ci, bootstrap_mean_ci_with, DEFAULT_RESAMPLES};
pub use descriptive::{describe, quantile, Descriptives};
pub use effect_size::{a12, Magnitude, A12};
pub use error::StatsError;
pub use holm::holm;
pub use interval::Interval;
pub use mann_whitney::{mann_whitney_u, MannWhitney, UMethod};
pub use wilson::{wilson, wilson_95};

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
