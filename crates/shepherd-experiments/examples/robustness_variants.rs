//! Compares a variant of UNSWDST1 (three stage-1 DE restarts per plan instead of one) with
//! the default on a small robustness suite, and prints the report:
//!
//! ```sh
//! cargo run --release -p shepherd-experiments --example robustness_variants [LAYOUTS] [SEEDS]
//! ```
//!
//! Any change to a scenario can be an entry: `SuiteEntry::variant(label, policy, patch)`
//! applies `patch` to each scenario of that entry after the suite set its obstacles, `N`,
//! policy and model; every entry meets the same flocks (the same run seeds).

use shepherd_experiments::robustness::{run_suite, suite_markdown, SuiteEntry, SuiteSpec};
use shepherd_experiments::PolicyKind;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let layouts = args.next().map(|a| a.parse()).transpose()?.unwrap_or(5);
    let seeds = args.next().map(|a| a.parse()).transpose()?.unwrap_or(2);
    let spec = SuiteSpec {
        layouts,
        seeds,
        ns: vec![20],
        entries: vec![
            SuiteEntry::policy(PolicyKind::Unswdst1),
            SuiteEntry::variant("unswdst1-restarts3", PolicyKind::Unswdst1, |s| {
                s.planner.stage1_restarts = 3;
            }),
        ],
        ..SuiteSpec::ci()
    };
    let t = std::time::Instant::now();
    let report = run_suite(&spec, |_, _| {})?;
    eprintln!(
        "{} runs in {:.1} s",
        report.runs.len(),
        t.elapsed().as_secs_f64()
    );
    println!("{}", suite_markdown(&report));
    Ok(())
}
