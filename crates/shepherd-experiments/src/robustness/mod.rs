//! The robustness suite (issue 16): every policy on many random obstacle layouts, with the
//! success rate, the steps and the dog's longest stall per layout.
//!
//! - `layouts`: the seeded generator of random layouts on Table 2's scene (five classes:
//!   sparse, dense with gaps down to the dog's body, clustered, near the goal, mixed), each
//!   checked solvable by the exact planner;
//! - `stall`: the [`StallMeter`] recorder (how long the dog stays within `5·δ_s` of a
//!   point, and how long the stop rule holds it);
//! - [`run_suite`]: every (layout, N, policy or variant, seed) in parallel, identical for any
//!   number of threads; the [`SuiteReport`] (JSON) and [`suite_markdown`].
//!
//! ```no_run
//! use shepherd_experiments::robustness::{run_suite, suite_markdown, SuiteSpec};
//!
//! let report = run_suite(&SuiteSpec::ci(), |_done, _total| {})?;
//! println!("{}", suite_markdown(&report));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! `shepherd robustness [--size ci|full] …` runs it from the command line and writes
//! `robustness.md` and `robustness.json`.

mod layouts;
mod render;
mod report;
mod stall;
mod suite;
#[cfg(test)]
mod tests;

#[cfg(test)]
use layouts::check_random_layout;
pub use layouts::{random_layout, random_layouts, LayoutClass, RandomLayout};
pub use render::{acceptance_markdown, suite_markdown, summary_markdown};
pub use report::{
    Acceptance, Aggregate, EntryInfo, LayoutRow, RunRecord, Shortfall, SpecInfo, SuiteReport, Total,
};
pub use stall::{StallMeter, StallReport};
pub use suite::{
    base_scenario, layout_scenario, run_suite, suite_run_seed, ScenarioPatch, SuiteEntry,
    SuiteError, SuiteSpec, DEFAULT_BASE_SEED, STALL_LIMIT,
};
