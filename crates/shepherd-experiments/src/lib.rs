//! Experiments for shepherd: scenarios in TOML, a parallel deterministic runner, the paper's
//! tables and figures.
//!
//! ```
//! use shepherd_experiments::{builtin, run_scenario, PolicyKind};
//!
//! let scenario = builtin::table1()?.with_n(10).with_runs(2).with_policy(PolicyKind::Unswdst);
//! let set = run_scenario(&scenario)?;
//! assert_eq!(set.results.len(), 2);
//! println!("success rate {:.0} %", 100.0 * set.stats.success_rate());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod figures;
pub mod layout;
pub mod output;
pub mod paper;
mod planning;
pub mod render;
mod report;
pub mod robustness;
mod runner;
pub mod stats;
mod stream;
mod tables;
pub mod which_model;

pub use figures::{scenario_svg, trajectory_csv, trajectory_svg, view_box};
pub use output::{
    begin_set, prepare_output_dir, write_atomic, write_manifest, AtomicFile, ManifestFile,
    OutputError, MANIFEST,
};
pub use planning::{
    plan_initial, planner_quality, stage2_quality, InitialPlan, PlannerQuality, QualityEntry,
    QualityRow,
};
pub use report::{animation, report_markdown, table_chart, write_figures, Figure};
pub use runner::{
    initial_setup, make_policy, run_all, run_one, run_recorded, run_scenario, run_seed,
    run_with_seed, BoxedPolicy, RunError, RunResult, RunSet,
};
pub use shepherd_scenario::{
    builtin, FieldKind, FieldSpec, FlockSpec, GoalRadiusRule, GoalSpec, Issue, PolicyKind,
    Scenario, ScenarioError, MAX_COORD, MAX_FILE_BYTES, MAX_OBSTACLES, MAX_RUNS, MAX_SEED,
    MAX_SHEEP, MAX_STEPS,
};
pub use stats::StepStats;
pub use stream::{CsvTrajectoryWriter, THINNED_FRAMES, THINNED_POINTS};
pub use tables::{
    run_tables, table1_plan, table1_plan_for, table2_other_pace_plan, table2_paced_plan,
    table2_plan, table2_plan_for, ExperimentError, ReproTable, TableCell, TablePlan, TableRow,
};
