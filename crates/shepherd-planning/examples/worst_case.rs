//! Wall-clock cost of the largest inputs the limits accept (crate README, "Limits"):
//! `cargo run --release -p shepherd-planning --example worst_case`.
//!
//! - stage 1 (80 sheep, 13 obstacles) and stage 2 at the largest DE work
//!   (population 1 000, 1 000 generations, P = 100: 10⁸ sampled points, twice
//!   `Unswdst1Config::MAX_WORK`);
//! - stage 2 among `MAX_CIRCLES` scattered obstacles at the paper's budget and at the largest work;
//! - the exact reference among `MAX_EXACT_CIRCLES` circles, scattered and in convex position
//!   (a ring of small circles: every bitangent free, the most graph nodes).

#[path = "../tests/common/layouts.rs"]
mod layouts;

use layouts::*;
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;
use shepherd_planning::{
    exact_shortest_path, plan, PathConfig, PathProblem, PlannerConfig, MAX_CIRCLES,
    MAX_EXACT_CIRCLES,
};
use std::time::Instant;

fn scatter(n: usize) -> Vec<Circle> {
    (0..n)
        .map(|k| {
            let t = k as f64;
            Circle::new(
                Vec2::new(
                    (t * 37.77).rem_euclid(200.0),
                    10.0 + (t * 91.13).rem_euclid(190.0),
                ),
                1.0 + (t * 0.61).rem_euclid(4.0),
            )
        })
        .collect()
}

fn time<T>(label: &str, f: impl FnOnce() -> T) -> T {
    let t = Instant::now();
    let out = f();
    println!("{label}: {:.3} s", t.elapsed().as_secs_f64());
    out
}

fn main() {
    let big = PlannerConfig {
        population: 1_000,
        generations: 1_000,
        ..PlannerConfig::default()
    };
    let paper = PlannerConfig::default();
    let sheep = sheep(80, 7);
    let pd = driving_point(&sheep);
    let s1 = PathProblem::stage1(
        Vec2::ZERO,
        pd,
        &sheep,
        SAFETY_RADIUS,
        &obstacles_13(),
        FIELD,
        PathConfig::default(),
    )
    .unwrap();
    time("stage 1, 80 sheep + 13 obstacles, work 1e8", || {
        plan(&s1, &big, 1).unwrap()
    });
    let (gcm, r) = STAGE2_SCENES[0];
    let s2 =
        PathProblem::stage2(gcm, GOAL, &obstacles_13(), r, FIELD, PathConfig::default()).unwrap();
    time("stage 2, 13 obstacles, work 1e8", || {
        plan(&s2, &big, 1).unwrap()
    });
    let many = scatter(MAX_CIRCLES);
    let s2 = time("stage 2 problem, 2000 obstacles (grid)", || {
        PathProblem::stage2(
            Vec2::new(100.0, 5.0),
            Vec2::new(5.0, 5.0),
            &many,
            r,
            FIELD,
            PathConfig::default(),
        )
        .unwrap()
    });
    time("stage 2, 2000 obstacles, paper budget", || {
        plan(&s2, &paper, 1).unwrap()
    });
    time("stage 2, 2000 obstacles, work 1e8", || {
        plan(&s2, &big, 1).unwrap()
    });
    let scattered = scatter(MAX_EXACT_CIRCLES);
    let p = time("exact, 300 scattered circles", || {
        exact_shortest_path(
            Vec2::new(100.0, 0.0),
            Vec2::new(100.0, 205.0),
            &scattered,
            0.0,
        )
    });
    println!("  (length {:?})", p.map(|p| p.length));
    let ring: Vec<Circle> = (0..MAX_EXACT_CIRCLES)
        .map(|k| {
            let a = k as f64 / MAX_EXACT_CIRCLES as f64 * std::f64::consts::TAU;
            Circle::new(Vec2::new(100.0, 100.0) + Vec2::from_angle(a) * 90.0, 0.5)
        })
        .collect();
    let p = time("exact, 300 circles in convex position", || {
        exact_shortest_path(Vec2::new(100.0, 100.0), Vec2::new(300.0, 100.0), &ring, 0.0)
    });
    println!("  (length {:?})", p.map(|p| p.length));
}
