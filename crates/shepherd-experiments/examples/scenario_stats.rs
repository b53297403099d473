//! Runs a scenario file's runs for several N and policies and prints success, best, mean and
//! std of the steps (a diagnostic for calibrating layouts; not part of the API).
//!
//! `cargo run --release -p shepherd-experiments --example scenario_stats -- CONFIG RUNS POLICY N...`

use shepherd_experiments::{run_all, PolicyKind, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [config, runs, policy, ns @ ..] = args.as_slice() else {
        return Err("usage: scenario_stats CONFIG RUNS POLICY N...".into());
    };
    let base = Scenario::load(std::path::Path::new(config))?;
    let runs: usize = runs.parse()?;
    let policy = match policy.as_str() {
        "strombom" => PolicyKind::Strombom,
        "unswdst" => PolicyKind::Unswdst,
        "unswdst1" => PolicyKind::Unswdst1,
        other => return Err(format!("unknown policy {other}").into()),
    };
    for n in ns {
        let s = base.with_n(n.parse()?).with_policy(policy).with_runs(runs);
        let set = &run_all(std::slice::from_ref(&s), &|| {})?[0];
        let st = &set.stats;
        println!(
            "{} N={n} {policy}: success {:.0} %, best {:?}, mean {:.1?}, std {:.2?}",
            s.name,
            100.0 * st.success_rate(),
            st.best,
            st.mean,
            st.std
        );
        if std::env::var_os("VERBOSE").is_some() {
            for r in &set.results {
                let o = &r.outcome;
                println!(
                    "  run {} seed {}: success {} steps {} in goal {} spread {:.1} gcm-goal {:.1} modes {:?}",
                    r.index, r.seed, o.success, o.steps, o.sheep_in_goal, o.final_spread, o.final_gcm_to_goal, o.modes
                );
            }
        }
    }
    Ok(())
}
