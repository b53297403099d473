//! Several dogs: the published multi-shepherd strategies as one [`HerdingPolicy`]
//! ([`TeamPolicy`]) over `shepherd_flock`'s model, chosen by [`StrategyKind`].
//!
//! Every strategy plans the whole team from the start-of-step world and records, per dog, a
//! [`DogRecord`] (role, assigned sheep, target, slot, sector) that a run's `dogs.csv` holds.
//! The README's Decisions table says where each rule comes from and what was decided where
//! the source leaves a choice.
//!
//! [`HerdingPolicy`]: shepherd_flock::HerdingPolicy
//! [`DogRecord`]: shepherd_flock::DogRecord

mod assign;
mod config;
mod error;
pub mod geometry;
mod policy;
mod strategy;

pub use assign::{bounded_assignment, min_cost_assignment, EXACT_ROWS, MAX_COST};
pub use config::{
    BaseRule, DogProfile, PinnedRole, StrategyKind, TeamConfig, MAX_DOGS, MAX_HYSTERESIS_STEPS,
    MAX_LENGTH,
};
pub use error::TeamError;
pub use policy::{TeamPolicy, DEFAULT_PLANNING_FIELD};
pub use strategy::{arc_width, collector_circles, CollectorScene, Unswdst1TeamStats, PATH_CIRCLES};

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
