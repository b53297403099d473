//! Where the steps go: UNSWDST1 vs UNSWDST on the same Table-2-like runs, per mode and phase.
//!
//! `cargo run --release -p shepherd-planning --example breakdown -- N SEEDS LAYOUT [key=value ...]`
//! (`LAYOUT`: `open13` (13 × r 10, default), `small6` (6 × r 5 between the flock and the goal),
//! `maze`, `none`; `key=value`: any `Unswdst1Config` setting, in TOML syntax; `quiet`: summary
//! only; `nobase`: skip UNSWDST).
//!
//! Per UNSWDST1 run: steps in stage 1 (split into path following and UNSWDST fallback) and in
//! stage 2 (driving along the path, collecting, fallback), steps the stop rule held the dog, the
//! first stage-1 plan's length against the straight line from the dog to the driving point,
//! what the dog actually walked in stage 1, the first stage-2 plan's length against the
//! straight line from the GCM to the goal, the steps from the start of stage 2 until the flock
//! moves (GCM 2 away from where it was) and until the GCM is within the goal radius, the tail
//! from there to success, and the plans and replans. Per UNSWDST run: steps collecting,
//! driving, stopped, the first driving step, the step the GCM enters the goal radius.
//! Instrumentation only: it steps the simulation and reads the policy's public state.

#[path = "../tests/common/layouts.rs"]
mod layouts;
#[path = "../tests/common/table2.rs"]
mod table2;

use shepherd_flock::{DogMode, Simulation, UnswdstPolicy, Vec2};
use shepherd_planning::{exact_shortest_path, PlanStage, Unswdst1Config, Unswdst1Policy};

const CAP: u64 = 2000;

#[derive(Debug, Default, Clone, Copy)]
struct Run1 {
    steps: u64,
    success: bool,
    s1: u64,
    s1_follow: u64,
    s1_fallback: u64,
    s2: u64,
    s2_path: u64,
    s2_collect: u64,
    s2_other: u64,
    stopped: u64,
    l1_plan: f64,
    l1_line: f64,
    l1_walked: f64,
    l1_exact: f64,
    l2_plan: f64,
    l2_line: f64,
    s2_lag: u64,
    s2_to_goal: u64,
    tail: u64,
    plans1: u64,
    plans2: u64,
    replans1: u64,
    replans2: u64,
    cohesive_at: u64,
}

#[derive(Debug, Default, Clone, Copy)]
struct Run0 {
    steps: u64,
    success: bool,
    collect: u64,
    drive: u64,
    stopped: u64,
    first_drive: u64,
    to_goal: u64,
    tail: u64,
    cohesive_at: u64,
}

fn run1(
    policy: &mut Unswdst1Policy,
    n: usize,
    obstacles: &[shepherd_flock::Circle],
    seed: u64,
) -> Run1 {
    let setup = table2::table2_setup(n, obstacles.to_vec(), CAP, seed);
    let radius = setup.goal.region.radius;
    let mut sim = Simulation::new(setup, seed).unwrap();
    shepherd_flock::HerdingPolicy::reset(policy);
    let f_n = sim.params().herd_radius(n);
    let mut r = Run1 {
        cohesive_at: u64::MAX,
        ..Run1::default()
    };
    let mut s2_start_gcm: Option<Vec2> = None;
    let mut in_goal_at: Option<u64> = None;
    let mut first1_seen = false;
    let mut first2_seen = false;
    while !sim.is_success() && sim.steps() < CAP {
        let stage_before = policy.stage();
        let dog_before = sim.dogs()[0];
        sim.step(policy);
        let mode = sim.dog_modes()[0];
        r.stopped += u64::from(sim.dogs_stopped()[0]);
        // The stage in which this step's decision was made (the switch happens inside decide).
        let stage = policy.stage();
        if stage_before == PlanStage::Stage1 && stage == PlanStage::Stage1 {
            r.s1 += 1;
            r.l1_walked += dog_before.distance(sim.dogs()[0]);
            match mode {
                DogMode::FollowingPath => r.s1_follow += 1,
                _ => r.s1_fallback += 1,
            }
        } else {
            r.s2 += 1;
            match mode {
                DogMode::DrivingPath => r.s2_path += 1,
                DogMode::Collecting => r.s2_collect += 1,
                _ => r.s2_other += 1,
            }
            let g0 = *s2_start_gcm.get_or_insert(sim.gcm());
            if r.s2_lag == 0 && sim.gcm().distance(g0) >= 2.0 {
                r.s2_lag = r.s2;
            }
        }
        if !first1_seen {
            if let Some(p) = policy.last_stage1_plan() {
                first1_seen = true;
                r.l1_plan = p.length();
                r.l1_line = p.start.distance(p.target);
                let mut circles: Vec<shepherd_flock::Circle> = p
                    .sheep
                    .iter()
                    .map(|&q| shepherd_flock::Circle::new(q, p.radius))
                    .collect();
                circles.extend(p.obstacles.iter().copied());
                r.l1_exact = exact_shortest_path(p.start, p.target, &circles, 0.0)
                    .map_or(f64::NAN, |e| e.length);
            }
        }
        if !first2_seen {
            if let Some(p) = policy.last_stage2_plan() {
                first2_seen = true;
                r.l2_plan = p.length();
                r.l2_line = p.start.distance(p.target);
            }
        }
        if r.cohesive_at == u64::MAX && sim.spread() <= f_n {
            r.cohesive_at = sim.steps();
        }
        if in_goal_at.is_none() && sim.gcm().length() <= radius {
            in_goal_at = Some(sim.steps());
            if s2_start_gcm.is_some() {
                r.s2_to_goal = r.s2;
            }
        }
    }
    r.steps = sim.steps();
    r.success = sim.is_success();
    r.tail = in_goal_at.map_or(0, |t| r.steps - t);
    let s = policy.stats();
    r.plans1 = s.stage1_plans;
    r.plans2 = s.stage2_plans;
    r.replans1 = s.replan_end_invalid + s.replan_path_intruded + s.replan_off_path;
    r.replans2 = s.replan_stray + s.replan_infeasible;
    r
}

fn run0(n: usize, obstacles: &[shepherd_flock::Circle], seed: u64) -> Run0 {
    let setup = table2::table2_setup(n, obstacles.to_vec(), CAP, seed);
    let radius = setup.goal.region.radius;
    let mut sim = Simulation::new(setup, seed).unwrap();
    let f_n = sim.params().herd_radius(n);
    let mut policy = UnswdstPolicy;
    let mut r = Run0 {
        cohesive_at: u64::MAX,
        first_drive: u64::MAX,
        ..Run0::default()
    };
    let mut in_goal_at = None;
    while !sim.is_success() && sim.steps() < CAP {
        sim.step(&mut policy);
        r.stopped += u64::from(sim.dogs_stopped()[0]);
        match sim.dog_modes()[0] {
            DogMode::Collecting => r.collect += 1,
            DogMode::Driving => {
                r.drive += 1;
                r.first_drive = r.first_drive.min(sim.steps());
            }
            _ => {}
        }
        if r.cohesive_at == u64::MAX && sim.spread() <= f_n {
            r.cohesive_at = sim.steps();
        }
        if in_goal_at.is_none() && sim.gcm().length() <= radius {
            in_goal_at = Some(sim.steps());
            r.to_goal = sim.steps();
        }
    }
    r.steps = sim.steps();
    r.success = sim.is_success();
    r.tail = in_goal_at.map_or(0, |t| r.steps - t);
    r
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = v.collect();
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

fn std(v: &[f64]) -> f64 {
    let m = mean(v.iter().copied());
    (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len() as f64 - 1.0).max(1.0)).sqrt()
}

/// The steps of the successful runs among `(success, steps)`: how many, best, mean, std.
fn successes(runs: impl Iterator<Item = (bool, u64)>) -> (usize, f64, f64, f64) {
    let ok: Vec<f64> = runs.filter(|r| r.0).map(|r| r.1 as f64).collect();
    let best = ok.iter().copied().fold(f64::INFINITY, f64::min);
    (ok.len(), best, mean(ok.iter().copied()), std(&ok))
}

/// A step for printing, -1 for "never" (`u64::MAX`).
fn step_or_never(step: u64) -> i64 {
    if step == u64::MAX {
        -1
    } else {
        step as i64
    }
}

fn main() {
    let all: Vec<String> = std::env::args().skip(1).collect();
    let nums: Vec<u64> = all.iter().filter_map(|a| a.parse().ok()).collect();
    let n = nums.first().copied().unwrap_or(20) as usize;
    let seeds = nums.get(1).copied().unwrap_or(10);
    let layout = all
        .iter()
        .find(|a| ["open13", "small6", "maze", "none"].contains(&a.as_str()))
        .map_or("open13", String::as_str);
    let quiet = all.iter().any(|a| a == "quiet");
    let nobase = all.iter().any(|a| a == "nobase");
    let overrides: Vec<&str> = all
        .iter()
        .filter(|a| a.contains('='))
        .map(String::as_str)
        .collect();
    let config: Unswdst1Config = toml::from_str(&overrides.join("\n")).expect("settings");
    let obstacles = match layout {
        "small6" => layouts::obstacles_6_small_between(),
        "maze" => layouts::obstacles_13(),
        "none" => vec![],
        _ => layouts::obstacles_13_open(),
    };
    // `grow:K`: the policy's field (search box) grown by K on every side.
    let grow: f64 = all
        .iter()
        .find_map(|a| a.strip_prefix("grow:"))
        .map_or(0.0, |k| k.parse().expect("grow:K"));
    let field = shepherd_planning::FieldBounds::new(
        layouts::FIELD.min - Vec2::splat(grow),
        layouts::FIELD.max + Vec2::splat(grow),
    );
    let mut policy = Unswdst1Policy::new(config, field).unwrap();
    let mut r1s = Vec::new();
    let mut r0s = Vec::new();
    for seed in 0..seeds {
        let a = run1(&mut policy, n, &obstacles, seed);
        if !quiet {
            println!(
                "seed {seed:2} U1 {:4}{} | s1 {:3} (path {:3} fb {:3}) s2 {:3} (path {:3} coll {:3} oth {:3}) stop {:3} | L1 {:5.1}/{:5.1} exact {:5.1} walked {:5.1} | L2 {:5.1}/{:5.1} lag {:3} to-goal {:3} tail {:3} | plans {}+{} replans {}+{} | cohesive@{}",
                a.steps, if a.success { ' ' } else { '!' }, a.s1, a.s1_follow, a.s1_fallback, a.s2, a.s2_path, a.s2_collect,
                a.s2_other, a.stopped, a.l1_plan, a.l1_line, a.l1_exact, a.l1_walked, a.l2_plan, a.l2_line, a.s2_lag,
                a.s2_to_goal, a.tail, a.plans1, a.plans2, a.replans1, a.replans2,
                step_or_never(a.cohesive_at),
            );
        }
        r1s.push(a);
        if !nobase {
            let b = run0(n, &obstacles, seed);
            if !quiet {
                println!(
                    "        U0 {:4}{} | collect {:3} drive {:3} stop {:3} | first drive @{:3} gcm-in-goal @{:3} tail {:3} | cohesive@{}",
                    b.steps, if b.success { ' ' } else { '!' }, b.collect, b.drive, b.stopped,
                    step_or_never(b.first_drive), b.to_goal, b.tail,
                    step_or_never(b.cohesive_at),
                );
            }
            r0s.push(b);
        }
    }
    let m1 = |f: fn(&Run1) -> f64| mean(r1s.iter().map(f));
    let (ok, best, mean1, std1) = successes(r1s.iter().map(|r| (r.success, r.steps)));
    println!(
        "{layout} N={n} seeds={seeds} {overrides:?}\nUNSWDST1: success {}/{seeds}, best {}, mean {:.1}, std {:.1} | stage1 {:.1} (path {:.1}, fallback {:.1}) | stage2 {:.1} (path {:.1}, collect {:.1}, other {:.1}) | stopped {:.1} | L1 plan {:.1} / line {:.1} (x{:.2}) / exact {:.1}, walked {:.1} | L2 plan {:.1} / line {:.1} | lag {:.1}, s2 to goal {:.1}, tail {:.1} | plans {:.1}+{:.1}, replans {:.1}+{:.1}",
        ok,
        best,
        mean1,
        std1,
        m1(|r| r.s1 as f64),
        m1(|r| r.s1_follow as f64),
        m1(|r| r.s1_fallback as f64),
        m1(|r| r.s2 as f64),
        m1(|r| r.s2_path as f64),
        m1(|r| r.s2_collect as f64),
        m1(|r| r.s2_other as f64),
        m1(|r| r.stopped as f64),
        m1(|r| r.l1_plan),
        m1(|r| r.l1_line),
        m1(|r| r.l1_plan) / m1(|r| r.l1_line),
        m1(|r| r.l1_exact),
        m1(|r| r.l1_walked),
        m1(|r| r.l2_plan),
        m1(|r| r.l2_line),
        m1(|r| r.s2_lag as f64),
        m1(|r| r.s2_to_goal as f64),
        m1(|r| r.tail as f64),
        m1(|r| r.plans1 as f64),
        m1(|r| r.plans2 as f64),
        m1(|r| r.replans1 as f64),
        m1(|r| r.replans2 as f64),
    );
    if !nobase {
        let m0 = |f: fn(&Run0) -> f64| mean(r0s.iter().map(f));
        let (ok, best, mean0, std0) = successes(r0s.iter().map(|r| (r.success, r.steps)));
        println!(
            "UNSWDST:  success {}/{seeds}, best {}, mean {:.1}, std {:.1} | collect {:.1}, drive {:.1}, stopped {:.1} | first drive {:.1}, gcm in goal {:.1}, tail {:.1}",
            ok,
            best,
            mean0,
            std0,
            m0(|r| r.collect as f64),
            m0(|r| r.drive as f64),
            m0(|r| r.stopped as f64),
            m0(|r| r.first_drive as f64),
            m0(|r| r.to_goal as f64),
            m0(|r| r.tail as f64),
        );
    }
}
