//! The multi-dog study's tables and its one test (docs/studies.md, "Several dogs"), from the
//! sweep's `runs.csv`:
//!
//! ```sh
//! cargo run -p shepherd-sweep --example multi_dog -- docs/studies/multi-dog/runs.csv
//! ```
//!
//! Prints, as Markdown: per flock (spawn, N), pooled over both layouts, each strategy's
//! success rate and mean steps (a failure counted at the deadline) for each team size; the
//! minimum team size reaching ≥ 75 % success per strategy; and the test of whether the best
//! team (strategy and M ≥ 2, chosen by success rate, then mean steps) beats one dog (one
//! UNSWDST dog: `independent`, M = 1; and one UNSWDST1 dog, `unswdst1`, M = 1, where that
//! cell ran) on dispersed flocks of N ≥ 100: two-sided Mann–Whitney U on the steps (failures
//! at the deadline), Holm-corrected over every row, Vargha–Delaney A12, Wilson 95 % intervals
//! of the success rates. A cell the study did not run (`unswdst1` at N = 400) is "not run".

use shepherd_stats::{a12, holm, mann_whitney_u, wilson_95};
use std::error::Error;

/// One run: the cell's axes that matter here, and its outcome.
struct Run {
    strategy: String,
    n: u32,
    spawn: String,
    size: u32,
    steps: f64,
    success: bool,
}

fn read(path: &str) -> Result<Vec<Run>, Box<dyn Error>> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(path)?;
    let header = reader.headers()?.clone();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("{path}: no column {name}"))
    };
    let (strategy, n, spawn, size, steps, success) = (
        col("team.strategy")?,
        col("flock.n")?,
        col("flock.spawn")?,
        col("team.size")?,
        col("steps")?,
        col("success")?,
    );
    let mut runs = Vec::new();
    for row in reader.records() {
        let row = row?;
        runs.push(Run {
            strategy: row[strategy].to_string(),
            n: row[n].parse()?,
            spawn: row[spawn].to_string(),
            size: row[size].parse()?,
            steps: row[steps].parse()?,
            success: &row[success] == "true",
        });
    }
    Ok(runs)
}

/// Success count, runs and mean steps of `runs`.
fn describe(runs: &[&Run]) -> (u64, u64, f64) {
    let ok = runs.iter().filter(|r| r.success).count() as u64;
    let mean = runs.iter().map(|r| r.steps).sum::<f64>() / runs.len().max(1) as f64;
    (ok, runs.len() as u64, mean)
}

fn main() -> Result<(), Box<dyn Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/studies/multi-dog/runs.csv".into());
    let runs = read(&path)?;
    let mut strategies: Vec<String> = Vec::new();
    for r in &runs {
        if !strategies.contains(&r.strategy) {
            strategies.push(r.strategy.clone());
        }
    }
    let mut sizes: Vec<u32> = runs.iter().map(|r| r.size).collect();
    sizes.sort_unstable();
    sizes.dedup();
    let mut flocks: Vec<(String, u32)> = runs.iter().map(|r| (r.spawn.clone(), r.n)).collect();
    flocks.sort();
    flocks.dedup();
    let cell = |s: &str, spawn: &str, n: u32, m: u32| -> Vec<&Run> {
        runs.iter()
            .filter(|r| r.strategy == s && r.spawn == spawn && r.n == n && r.size == m)
            .collect()
    };

    for (spawn, n) in &flocks {
        println!("\n**{spawn}, N = {n}** (success %, mean steps; both layouts pooled)\n");
        print!("| strategy |");
        for m in &sizes {
            print!(" M = {m} |");
        }
        println!("\n|---|{}", "---|".repeat(sizes.len()));
        for s in &strategies {
            print!("| `{s}` |");
            for &m in &sizes {
                let (ok, total, mean) = describe(&cell(s, spawn, *n, m));
                if total == 0 {
                    print!(" not run |");
                } else {
                    print!(" {:.0} %, {mean:.0} |", 100.0 * ok as f64 / total as f64);
                }
            }
            println!();
        }
    }

    println!("\n**Minimum dogs for the deadline** (smallest M with ≥ 75 % success, both layouts pooled; – none)\n");
    print!("| strategy |");
    for (spawn, n) in &flocks {
        print!(" {spawn} {n} |");
    }
    println!("\n|---|{}", "---|".repeat(flocks.len()));
    for s in &strategies {
        print!("| `{s}` |");
        for (spawn, n) in &flocks {
            let min = sizes.iter().find(|&&m| {
                let (ok, total, _) = describe(&cell(s, spawn, *n, m));
                total > 0 && ok as f64 >= 0.75 * total as f64
            });
            let run = sizes.iter().any(|&m| !cell(s, spawn, *n, m).is_empty());
            match min {
                Some(m) => print!(" {m} |"),
                None if run => print!(" – |"),
                None => print!(" not run |"),
            }
        }
        println!();
    }

    println!("\n**Best team against one dog, dispersed flocks (spawn = field), N ≥ 100**\n");
    println!("| N | one dog | its success (95 % CI), mean steps | best team | its success (95 % CI), mean steps | U | p | p (Holm) | A12 (one dog > team) |");
    println!("|---|---|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    // One dog: one UNSWDST dog (`independent`, M = 1) and, where it ran, one UNSWDST1 dog
    // (`unswdst1`, M = 1: the paper's planner); Holm over every row.
    let baselines = flocks
        .iter()
        .filter(|(s, n)| s == "field" && *n >= 100)
        .flat_map(|f| [(f, "independent"), (f, "unswdst1")])
        .filter(|((spawn, n), one)| !cell(one, spawn, *n, 1).is_empty());
    for ((spawn, n), one_dog) in baselines {
        let one = cell(one_dog, spawn, *n, 1);
        let best = strategies
            .iter()
            .flat_map(|s| sizes.iter().filter(|&&m| m >= 2).map(move |&m| (s, m)))
            .map(|(s, m)| {
                let (ok, total, mean) = describe(&cell(s, spawn, *n, m));
                ((ok, total, mean), s.clone(), m)
            })
            .filter(|((_, total, _), _, _)| *total > 0)
            .max_by(|a, b| {
                let ra = a.0 .0 as f64 / a.0 .1 as f64;
                let rb = b.0 .0 as f64 / b.0 .1 as f64;
                ra.total_cmp(&rb).then(b.0 .2.total_cmp(&a.0 .2))
            })
            .ok_or("no team cells")?;
        let team = cell(&best.1, spawn, *n, best.2);
        let x: Vec<f64> = one.iter().map(|r| r.steps).collect();
        let y: Vec<f64> = team.iter().map(|r| r.steps).collect();
        let test = mann_whitney_u(&x, &y)?;
        let effect = a12(&x, &y)?;
        rows.push((
            *n,
            one_dog,
            describe(&one),
            best,
            describe(&team),
            test,
            effect,
        ));
    }
    let adjusted = holm(&rows.iter().map(|r| r.5.p_value).collect::<Vec<_>>())?;
    for ((n, one_dog, one, best, team, test, effect), p_holm) in rows.iter().zip(adjusted) {
        let ci = |(ok, total, _): (u64, u64, f64)| -> Result<String, Box<dyn Error>> {
            let w = wilson_95(ok, total)?;
            Ok(format!(
                "{ok}/{total} ({:.0}–{:.0} %)",
                100.0 * w.lower,
                100.0 * w.upper
            ))
        };
        let who = if *one_dog == "unswdst1" {
            "UNSWDST1 (`unswdst1`, M = 1)"
        } else {
            "UNSWDST (`independent`, M = 1)"
        };
        // With no team cell succeeding, every one ties at the deadline: the pick is arbitrary.
        let tie = if team.0 == 0 {
            " (a tie: no team cell succeeded)"
        } else {
            ""
        };
        println!(
            "| {n} | {who} | {}, {:.0} | `{}`, M = {}{tie} | {}, {:.0} | {} | {:.2e} | {:.2e} | {:.2} |",
            ci(*one)?,
            one.2,
            best.1,
            best.2,
            ci(*team)?,
            team.2,
            test.u,
            test.p_value,
            p_holm,
            effect.value
        );
    }
    Ok(())
}
