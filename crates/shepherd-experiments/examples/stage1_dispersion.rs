//! How much the flock disperses while UNSWDST1's dog walks its stage-1 path (issue 16, "a
//! flock that waits for nobody"), and whether collecting first or replanning stage 1
//! differently pays. Over the robustness suite's layouts × seeds × N = 20 and 80, for both
//! herding models, each UNSWDST1 run is stepped by hand and measured; then the variants meet
//! the same flocks (the suite's run seeds) and are compared. Prints Markdown tables:
//!
//! ```sh
//! cargo run --release -p shepherd-experiments --example stage1_dispersion [LAYOUTS] [SEEDS]
//! ```
//!
//! Defaults: the full suite's 50 layouts × 5 seeds (4 000 runs: 4 variants × 2 models × 2 N ×
//! 250). The wall time of each variant's runs goes to standard error. The output is the same
//! on every run and for any number of threads (results are collected in input order).

use rayon::prelude::*;
use shepherd_experiments::robustness::{
    base_scenario, layout_scenario, random_layouts, suite_run_seed, StallMeter, SuiteEntry,
    DEFAULT_BASE_SEED, STALL_LIMIT,
};
use shepherd_experiments::{initial_setup, PolicyKind, Scenario};
use shepherd_flock::{flock_spread, HerdingPolicy, ModelKind, Recorder, Simulation, Vec2};
use shepherd_planning::Unswdst1Policy;
use std::time::Instant;

const NS: [usize; 2] = [20, 80];
const MODELS: [(ModelKind, &str); 2] = [
    (ModelKind::Strombom, "Strömbom"),
    (ModelKind::Authors, "authors'"),
];

/// The variants compared (the first is the default).
fn variants() -> Vec<SuiteEntry> {
    vec![
        SuiteEntry::policy(PolicyKind::Unswdst1),
        SuiteEntry::variant("after-collecting", PolicyKind::Unswdst1, |s| {
            s.planner.stage1_after_collecting = true;
        }),
        SuiteEntry::variant("timeout-1.25", PolicyKind::Unswdst1, |s| {
            s.planner.stage1_timeout_factor = 1.25;
        }),
        SuiteEntry::variant("replan-interval-1", PolicyKind::Unswdst1, |s| {
            s.planner.stage1_replan_interval = 1;
        }),
    ]
}

/// What one run measured.
#[derive(Debug, Clone, Copy)]
struct Run {
    success: bool,
    steps: u64,
    longest_stall: u64,
    /// The step at which stage 2 began (`None`: it never did).
    stage2_at: Option<u64>,
    timed_out: bool,
    spread0: f64,
    outside0: usize,
    /// Spread and sheep outside `f(N)` at the step stage 2 began.
    spread2: f64,
    outside2: usize,
}

impl Run {
    fn growth(&self) -> Option<f64> {
        self.stage2_at.map(|_| self.spread2 / self.spread0)
    }
}

fn outside(sheep: &[Vec2], g: Vec2, radius: f64) -> usize {
    sheep.iter().filter(|s| s.distance(g) > radius).count()
}

/// One UNSWDST1 run of `scenario` with `seed`, as `run_with_seed` runs it (reset, record the
/// first frame, step until success or the step cap) but by hand, to read the policy's stats
/// and the flock between steps.
fn run(scenario: &Scenario, seed: u64) -> Run {
    let setup = initial_setup(scenario, seed).expect("the suite's flocks spawn");
    let mut config = scenario.planner.clone();
    config.navigation = scenario.navigation_config();
    let mut policy =
        Unswdst1Policy::new(config, scenario.planning_bounds()).expect("valid UNSWDST1 settings");
    let mut sim = Simulation::new(setup, seed).expect("a valid setup");
    let f_n = scenario.model.herd_radius(scenario.flock.n);
    let mut meter = StallMeter::for_model(&scenario.model);
    policy.reset();
    meter.record(&sim.frame());
    let g0 = sim.gcm();
    let spread0 = flock_spread(sim.sheep(), g0);
    let outside0 = outside(sim.sheep(), g0, f_n);
    let (mut spread2, mut outside2) = (f64::NAN, 0);
    let success = loop {
        if sim.is_success() {
            break true;
        }
        if sim.steps() >= sim.goal().max_steps || sim.diverged().is_some() {
            break false;
        }
        // The policy decides on this state; if it starts stage 2 now, this is the flock it
        // starts stage 2 with (`stage2_started_at` is this step).
        let before = policy.stats().stage2_started_at;
        let g = sim.gcm();
        let (spread, out) = (flock_spread(sim.sheep(), g), outside(sim.sheep(), g, f_n));
        sim.step(&mut policy);
        if before.is_none() && policy.stats().stage2_started_at.is_some() {
            (spread2, outside2) = (spread, out);
        }
        meter.record(&sim.frame());
    };
    assert!(sim.diverged().is_none(), "a run diverged (seed {seed})");
    let stats = policy.stats();
    Run {
        success,
        steps: sim.steps(),
        longest_stall: meter.report().longest_stall,
        stage2_at: stats.stage2_started_at,
        timed_out: stats.stage1_timed_out,
        spread0,
        outside0,
        spread2,
        outside2,
    }
}

fn mean(v: impl IntoIterator<Item = f64>) -> f64 {
    let (s, k) = v
        .into_iter()
        .fold((0.0, 0usize), |(s, k), x| (s + x, k + 1));
    if k == 0 {
        f64::NAN
    } else {
        s / k as f64
    }
}

/// The nearest-rank percentile `p` (0–100) of `v`.
fn percentile(mut v: Vec<f64>, p: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let rank = ((p / 100.0) * v.len() as f64).ceil() as usize;
    v[rank.clamp(1, v.len()) - 1]
}

fn pct(k: usize, n: usize) -> String {
    format!("{:.1} % ({k}/{n})", 100.0 * k as f64 / n.max(1) as f64)
}

/// One (model, N, variant) cell's runs.
struct Cell<'a> {
    model: &'a str,
    n: usize,
    variant: &'a str,
    runs: &'a [Run],
}

impl Cell<'_> {
    fn successes(&self) -> usize {
        self.runs.iter().filter(|r| r.success).count()
    }
    fn mean_success_steps(&self) -> f64 {
        mean(
            self.runs
                .iter()
                .filter(|r| r.success)
                .map(|r| r.steps as f64),
        )
    }
    fn stalled(&self) -> usize {
        self.runs
            .iter()
            .filter(|r| r.longest_stall > STALL_LIMIT)
            .count()
    }
    fn reached(&self) -> Vec<&Run> {
        self.runs.iter().filter(|r| r.stage2_at.is_some()).collect()
    }
}

fn dispersion_table(cells: &[Cell<'_>]) -> String {
    let mut s = String::from(
        "| model | N | f(N) | stage 2 reached | stage 1 steps: mean / p90 / max | timed out | spread at step 0 | spread at stage 2 | growth ratio: mean / p90 | sheep outside f(N): step 0 → stage 2 | runs with a sheep outside f(N) at stage 2 | success | mean steps (successes) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in cells {
        let r = c.reached();
        let d: Vec<f64> = r
            .iter()
            .filter_map(|r| r.stage2_at)
            .map(|t| t as f64)
            .collect();
        let growth: Vec<f64> = r.iter().filter_map(|r| r.growth()).collect();
        let f_n = herd_radius(c.model, c.n);
        s += &format!(
            "| {} | {} | {:.1} | {} | {:.1} / {:.0} / {:.0} | {} | {:.1} | {:.1} | {:.2} / {:.2} | {:.2} → {:.2} | {} | {} | {:.1} |\n",
            c.model,
            c.n,
            f_n,
            pct(r.len(), c.runs.len()),
            mean(d.iter().copied()),
            percentile(d.clone(), 90.0),
            d.iter().copied().fold(0.0, f64::max),
            r.iter().filter(|r| r.timed_out).count(),
            mean(r.iter().map(|r| r.spread0)),
            mean(r.iter().map(|r| r.spread2)),
            mean(growth.iter().copied()),
            percentile(growth, 90.0),
            mean(r.iter().map(|r| r.outside0 as f64)),
            mean(r.iter().map(|r| r.outside2 as f64)),
            pct(r.iter().filter(|r| r.outside2 > 0).count(), r.len()),
            pct(c.successes(), c.runs.len()),
            c.mean_success_steps(),
        );
    }
    s
}

/// Success split at the medians of the growth ratio and of stage 1's length: does a flock
/// that spread more, or waited longer, cost the run?
fn outcome_by_dispersion(cells: &[Cell<'_>]) -> String {
    let mut s = String::from(
        "| model | N | growth ≤ median | growth > median | stage 1 ≤ median steps | stage 1 > median steps |\n|---|---|---|---|---|---|\n",
    );
    let split = |runs: &[&Run], keep: &dyn Fn(&Run) -> bool| {
        let sel: Vec<&&Run> = runs.iter().filter(|r| keep(r)).collect();
        let ok = sel.iter().filter(|r| r.success).count();
        pct(ok, sel.len())
    };
    for c in cells {
        let r = c.reached();
        let g = |r: &Run| r.growth().unwrap_or(f64::NAN);
        let d = |r: &Run| r.stage2_at.unwrap_or(0) as f64;
        let gm = percentile(r.iter().map(|r| g(r)).collect(), 50.0);
        let dm = percentile(r.iter().map(|r| d(r)).collect(), 50.0);
        s += &format!(
            "| {} | {} | ≤ {gm:.3}: {} | {} | ≤ {dm:.0}: {} | {} |\n",
            c.model,
            c.n,
            split(&r, &|r| g(r) <= gm),
            split(&r, &|r| g(r) > gm),
            split(&r, &|r| d(r) <= dm),
            split(&r, &|r| d(r) > dm),
        );
    }
    s
}

fn variants_table(cells: &[Cell<'_>], defaults: &[Cell<'_>]) -> String {
    let mut s = String::from(
        "| model | N | variant | success | mean steps (successes) | runs stalled > 50 steps | stage 1 steps (mean) | stage 1 timed out | spread at stage 2 (mean) | only this succeeds / only the default |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in cells {
        let base = defaults
            .iter()
            .find(|d| d.model == c.model && d.n == c.n)
            .expect("a default cell");
        let only_this = c
            .runs
            .iter()
            .zip(base.runs)
            .filter(|(a, b)| a.success && !b.success)
            .count();
        let only_default = c
            .runs
            .iter()
            .zip(base.runs)
            .filter(|(a, b)| !a.success && b.success)
            .count();
        let r = c.reached();
        s += &format!(
            "| {} | {} | {} | {} | {:.1} | {} | {:.1} | {} | {:.1} | {} |\n",
            c.model,
            c.n,
            c.variant,
            pct(c.successes(), c.runs.len()),
            c.mean_success_steps(),
            c.stalled(),
            mean(r.iter().filter_map(|r| r.stage2_at).map(|t| t as f64)),
            r.iter().filter(|r| r.timed_out).count(),
            mean(r.iter().map(|r| r.spread2)),
            if c.variant == base.variant {
                "–".to_string()
            } else {
                format!("{only_this} / {only_default}")
            },
        );
    }
    s
}

fn herd_radius(model: &str, n: usize) -> f64 {
    let kind = MODELS
        .iter()
        .find(|(_, name)| *name == model)
        .map(|(k, _)| *k)
        .expect("a known model");
    base_scenario(kind)
        .expect("the built-in scene")
        .model
        .herd_radius(n)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let layouts: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(50);
    let seeds: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(5);
    let base_seed = DEFAULT_BASE_SEED;
    let entries = variants();
    let layout_list = random_layouts(base_seed, layouts);
    let started = Instant::now();

    // results[variant][model][n] = the runs in (layout, seed) order.
    let mut results: Vec<Vec<Vec<Vec<Run>>>> = Vec::new();
    for entry in &entries {
        let t = Instant::now();
        let mut jobs = Vec::new();
        for &(kind, _) in &MODELS {
            let base = base_scenario(kind)?;
            for &n in &NS {
                for (li, layout) in layout_list.iter().enumerate() {
                    let scenario = layout_scenario(&base, layout, n, entry, seeds)?;
                    for si in 0..seeds {
                        jobs.push((scenario.clone(), suite_run_seed(base_seed, li, n, si)));
                    }
                }
            }
        }
        let runs: Vec<Run> = jobs.par_iter().map(|(s, seed)| run(s, *seed)).collect();
        let per = layouts * seeds;
        let by_model = runs
            .chunks(per * NS.len())
            .map(|m| m.chunks(per).map(<[Run]>::to_vec).collect())
            .collect();
        results.push(by_model);
        eprintln!(
            "{}: {} runs in {:.1} s",
            entry.label,
            runs.len(),
            t.elapsed().as_secs_f64()
        );
    }

    let cells_of = |vi: usize| -> Vec<Cell<'_>> {
        let mut v = Vec::new();
        for (mi, &(_, model)) in MODELS.iter().enumerate() {
            for (ni, &n) in NS.iter().enumerate() {
                v.push(Cell {
                    model,
                    n,
                    variant: &entries[vi].label,
                    runs: &results[vi][mi][ni],
                });
            }
        }
        v
    };
    let defaults = cells_of(0);
    println!(
        "Stage 1 of UNSWDST1 (default settings), {layouts} layouts × {seeds} seeds per (model, N); \
         spread = the flock radius (largest sheep–GCM distance), growth ratio = spread at stage-2 \
         start / spread at step 0, over the runs that reached stage 2; p90 = 90th percentile.\n"
    );
    println!("{}", dispersion_table(&defaults));
    println!("Success of the default runs that reached stage 2, split at the median growth ratio and at the median stage-1 length (the first cell of each pair names the median):\n");
    println!("{}", outcome_by_dispersion(&defaults));
    // Grouped by (model, N), variants in order.
    let mut all = Vec::new();
    for cell in 0..defaults.len() {
        for vi in 0..entries.len() {
            all.push(cells_of(vi).swap_remove(cell));
        }
    }
    println!(
        "Variants on the same flocks (stage 1 steps = `stage2_started_at`, collecting included; \
         \"only this / only the default\": runs that one of the two solves and the other does not):\n"
    );
    println!("{}", variants_table(&all, &defaults));
    eprintln!("total {:.1} s", started.elapsed().as_secs_f64());
    Ok(())
}
