//! DE quality on the policy's first stage-1 problem of each Table-2-like run (open 13-obstacle
//! layout): DE length / exact optimum over 20 DE seeds, for a search box grown by `K`:
//! `cargo run --release -p shepherd-planning --example stage1_quality -- N RUNS K [population generations] [uniform]`
//! (`uniform`: the DE's initial population all uniform, `InitialPaths::Uniform`).

#[path = "../tests/common/layouts.rs"]
mod layouts;
#[path = "../tests/common/table2.rs"]
mod table2;

use shepherd_flock::{Circle, Simulation, Vec2};
use shepherd_planning::{
    exact_shortest_path, FieldBounds, InitialPaths, PlannerConfig, Stage1Scene, Unswdst1Config,
    Unswdst1Policy,
};

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let n = a.first().copied().unwrap_or(20.0) as usize;
    let runs = a.get(1).copied().unwrap_or(10.0) as u64;
    let grow = a.get(2).copied().unwrap_or(0.0);
    let mut config = PlannerConfig::default();
    if std::env::args().any(|a| a == "uniform") {
        config.path.initial = InitialPaths::Uniform;
    }
    if let (Some(&p), Some(&g)) = (a.get(3), a.get(4)) {
        config.population = p as usize;
        config.generations = g as usize;
    }
    let field = FieldBounds::new(
        layouts::FIELD.min - Vec2::splat(grow),
        layouts::FIELD.max + Vec2::splat(grow),
    );
    let mut all = Vec::new();
    for seed in 0..runs {
        let setup = table2::table2_setup(n, layouts::obstacles_13_open(), 2000, seed);
        let mut sim = Simulation::new(setup, seed).unwrap();
        let mut policy = Unswdst1Policy::new(Unswdst1Config::default(), field).unwrap();
        sim.step(&mut policy);
        let p = policy.last_stage1_plan().unwrap().clone();
        let mut circles: Vec<Circle> = p.sheep.iter().map(|&q| Circle::new(q, p.radius)).collect();
        circles.extend(p.obstacles.iter().copied());
        let exact = exact_shortest_path(p.start, p.target, &circles, 0.0)
            .unwrap()
            .length;
        let bounds = FieldBounds::new(field.min.min(p.target), field.max.max(p.target));
        let mut r: Vec<f64> = (0..20)
            .map(|s| {
                let rep = Stage1Scene {
                    dog: p.start,
                    driving_point: p.target,
                    sheep: &p.sheep,
                    safety_radius: p.radius,
                    obstacles: &p.obstacles,
                    bounds,
                }
                .plan(&config, s)
                .unwrap();
                if rep.is_feasible() {
                    rep.length / exact
                } else {
                    f64::NAN
                }
            })
            .collect();
        r.sort_by(f64::total_cmp);
        println!(
            "run {seed}: exact {exact:.1}, DE/exact min {:.3} median {:.3} max {:.3}",
            r[0], r[10], r[19]
        );
        all.extend(r);
    }
    all.sort_by(f64::total_cmp);
    println!(
        "all: median {:.3}, mean {:.3}",
        all[all.len() / 2],
        all.iter().sum::<f64>() / all.len() as f64
    );
}
