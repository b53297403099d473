//! Statistics for comparing simulation runs: Wilson intervals, descriptives, seeded bootstrap
//! CIs, Mann–Whitney U, Vargha–Delaney A12 and Holm's correction.
//!
//! Pure functions over `&[f64]` and small result structs; no I/O, no global state. Bad input
//! (an empty sample, a NaN, `n = 0`) is a [`StatsError`], never a NaN or a panic.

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
