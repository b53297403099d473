//! Prints the scenario of one robustness-suite layout as a TOML file, and the seeds its runs
//! use, so that a run the suite reports can be replayed with `shepherd run FILE --seed S` or
//! the `trace_run` example (a diagnostic, not part of the API):
//!
//! ```sh
//! cargo run -p shepherd-experiments --example robustness_layout -- INDEX [N] [POLICY] [BASE_SEED] [MODEL] > layout.toml
//! ```
//!
//! Defaults: N = 20, POLICY = unswdst1, BASE_SEED = the suite's default (16), MODEL = strombom.

use shepherd_experiments::robustness::{
    base_scenario, layout_scenario, random_layout, suite_run_seed, SuiteEntry, DEFAULT_BASE_SEED,
};
use shepherd_experiments::PolicyKind;
use shepherd_flock::ModelKind;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: robustness_layout INDEX [N] [POLICY] [BASE_SEED] [strombom|authors]";
    let index: usize = args.first().ok_or(usage)?.parse()?;
    let n: usize = args.get(1).map_or(Ok(20), |a| a.parse())?;
    let policy = match args.get(2).map_or("unswdst1", String::as_str) {
        "strombom" => PolicyKind::Strombom,
        "unswdst" => PolicyKind::Unswdst,
        "unswdst1" => PolicyKind::Unswdst1,
        other => return Err(format!("unknown policy {other}; {usage}").into()),
    };
    let base_seed: u64 = args.get(3).map_or(Ok(DEFAULT_BASE_SEED), |a| a.parse())?;
    let layout = random_layout(base_seed, index);
    let model = match args.get(4).map_or("strombom", String::as_str) {
        "strombom" => ModelKind::Strombom,
        "authors" => ModelKind::Authors,
        other => return Err(format!("unknown model {other}; {usage}").into()),
    };
    let base = base_scenario(model)?;
    let scenario = layout_scenario(&base, &layout, n, &SuiteEntry::policy(policy), 5)?;
    let seeds: Vec<String> = (0..5)
        .map(|s| suite_run_seed(base_seed, index, n, s).to_string())
        .collect();
    println!(
        "# robustness layout {} (base seed {base_seed}, {} of {} obstacles placed)\n# run seeds (seed index 0..5): {}",
        layout.name,
        layout.obstacles.len(),
        layout.wanted,
        seeds.join(" ")
    );
    print!("{}", scenario.to_toml_string());
    Ok(())
}
