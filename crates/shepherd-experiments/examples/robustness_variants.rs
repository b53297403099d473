//! Compares variants of UNSWDST1 with the default on a robustness suite, and prints the report
//! (a diagnostic, not part of the API):
//!
//! ```sh
//! cargo run --release -p shepherd-experiments --example robustness_variants -- \
//!     [LAYOUTS] [SEEDS] [NS] [strombom|authors] [VARIANTS]
//! ```
//!
//! Defaults: 5 layouts, 2 seeds, `NS = 20` (comma-separated, e.g. `20,80`), Strömbom's model,
//! `VARIANTS = unswdst1,restarts3` (comma-separated names of the table below; `unswdst` is
//! the reactive baseline).
//!
//! Any change to a scenario can be an entry: `SuiteEntry::variant(label, policy, patch)`
//! applies `patch` to each scenario of that entry after the suite set its obstacles, `N`,
//! policy and model; every entry meets the same flocks (the same run seeds).

use shepherd_experiments::robustness::{run_suite, suite_markdown, SuiteEntry, SuiteSpec};
use shepherd_experiments::PolicyKind;
use shepherd_flock::ModelKind;

/// The named entries.
fn entry(name: &str) -> Option<SuiteEntry> {
    Some(match name {
        "unswdst1" => SuiteEntry::policy(PolicyKind::Unswdst1),
        "unswdst" => SuiteEntry::policy(PolicyKind::Unswdst),
        "strombom" => SuiteEntry::policy(PolicyKind::Strombom),
        "restarts3" => SuiteEntry::variant("unswdst1-restarts3", PolicyKind::Unswdst1, |s| {
            s.planner.stage1_restarts = 3;
        }),
        "collect-first" => {
            SuiteEntry::variant("unswdst1-collect-first", PolicyKind::Unswdst1, |s| {
                s.planner.stage1_after_collecting = true;
            })
        }
        "no-lookahead" => SuiteEntry::variant("unswdst1-no-lookahead", PolicyKind::Unswdst1, |s| {
            s.planner.stuck_lookahead = false;
        }),
        _ => return None,
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let layouts = args.next().map(|a| a.parse()).transpose()?.unwrap_or(5);
    let seeds = args.next().map(|a| a.parse()).transpose()?.unwrap_or(2);
    let ns = match args.next() {
        Some(a) => a
            .split(',')
            .map(str::parse)
            .collect::<Result<Vec<usize>, _>>()?,
        None => vec![20],
    };
    let model = match args.next().as_deref() {
        None | Some("strombom") => ModelKind::Strombom,
        Some("authors") => ModelKind::Authors,
        Some(other) => return Err(format!("unknown model {other}").into()),
    };
    let names = args.next().unwrap_or_else(|| "unswdst1,restarts3".into());
    let entries = names
        .split(',')
        .map(|n| entry(n).ok_or_else(|| format!("unknown variant {n}")))
        .collect::<Result<Vec<_>, _>>()?;
    let spec = SuiteSpec {
        layouts,
        seeds,
        ns,
        entries,
        model,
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
