//! The paper's planner for a team (`[team] strategy = "unswdst1"`) against the reactive team
//! strategies on Table 2 layouts (issue 13 §3): success and steps per layout, team size and
//! strategy over a few seeds.
//!
//! ```text
//! cargo run -p shepherd-experiments --example team_unswdst1 -- [SEEDS] [N]
//! ```
//!
//! Every scenario is the layout's file with `[dog]` turned into a row of `M` dogs 10 apart
//! (`Scenario::with_team`); the reactive strategies run under `policy = "unswdst"` (UNSWDST's
//! strays), `unswdst1` under the file's `policy = "unswdst1"` and `[planner]` defaults, with
//! and without the team's stage 1 (`[team] stage1`). Run
//! `k` of a row uses the runner's seed `k` of the file, so every strategy meets the same flocks.

use shepherd_experiments::{run_one, PolicyKind, Scenario};
use shepherd_flock::NoRecorder;
use shepherd_team::StrategyKind;
use std::path::Path;

const LAYOUTS: [&str; 3] = ["table2-6-small", "table2-6-large", "table2-13-large"];
const STRATEGIES: [StrategyKind; 4] = [
    StrategyKind::Unswdst1,
    StrategyKind::MatchingArc,
    StrategyKind::Roster,
    StrategyKind::Independent,
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let seeds: usize = args.next().map_or(Ok(5), |a| a.parse())?;
    let n: Option<usize> = args.next().map(|a| a.parse()).transpose()?;
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs");
    println!("| layout | N | M | strategy | success | mean steps (successes) | max steps |");
    println!("|---|---|---|---|---|---|---|");
    for layout in LAYOUTS {
        let base = Scenario::load(&root.join(format!("{layout}.toml")))?;
        let base = match n {
            Some(n) => base.with_n(n),
            None => base,
        };
        for m in [1, 2, 4] {
            let rows = STRATEGIES
                .iter()
                .map(|&k| (k, true))
                .chain((m > 1).then_some((StrategyKind::Unswdst1, false)));
            for (kind, stage1) in rows {
                let policy = match kind {
                    StrategyKind::Unswdst1 => PolicyKind::Unswdst1,
                    _ => PolicyKind::Unswdst,
                };
                let mut s = base.with_policy(policy).with_team(kind, m);
                if let Some(t) = s.team.as_mut() {
                    t.config.stage1 = stage1;
                }
                let label = if stage1 {
                    kind.to_string()
                } else {
                    format!("{kind}, stage1 = false")
                };
                s.validate()?;
                let mut ok = Vec::new();
                let mut worst = 0;
                for k in 0..seeds {
                    let r = run_one(&s, k, &mut NoRecorder)?;
                    worst = worst.max(r.outcome.steps);
                    if r.outcome.success {
                        ok.push(r.outcome.steps as f64);
                    }
                }
                let mean = if ok.is_empty() {
                    "–".to_string()
                } else {
                    format!("{:.0}", ok.iter().sum::<f64>() / ok.len() as f64)
                };
                println!(
                    "| {layout} | {} | {m} | {label} | {}/{seeds} | {mean} | {worst} |",
                    s.flock.n,
                    ok.len()
                );
            }
        }
    }
    Ok(())
}
