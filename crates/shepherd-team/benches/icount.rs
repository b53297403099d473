//! Instruction-count benchmarks (see docs/CONTRIBUTING.md): `icount --list`, `icount NAME ITERS`.
//! One iteration is one team plan (`TeamPolicy::plan`) of `team/plan_<strategy>_m<M>_n<N>`:
//! the scene of `benches/team_step.rs` (N sheep uniform in [20, 180]², M dogs on a circle of
//! radius 120 about the field's centre, goal at the origin).

use rand::SeedableRng;
use shepherd_flock::*;
use shepherd_team::{StrategyKind, TeamConfig, TeamPolicy};
use std::hint::black_box;

/// Every reactive strategy (`unswdst1` needs a planner and its DE runs; its work per step is
/// bounded by the planner's settings, team README "Cost per step").
const STRATEGIES: [StrategyKind; 10] = [
    StrategyKind::Independent,
    StrategyKind::Farthest,
    StrategyKind::Roster,
    StrategyKind::MatchingArc,
    StrategyKind::SectorsStatic,
    StrategyKind::SectorsLeader,
    StrategyKind::SectorsPeer,
    StrategyKind::SectorsGlobal,
    StrategyKind::LocalExclusion,
    StrategyKind::Arc,
];
const SIZES: [(usize, usize); 4] = [(16, 1000), (64, 1000), (16, 250), (64, 250)];

fn name(kind: StrategyKind, (m, n): (usize, usize)) -> String {
    format!("team/plan_{}_m{m}_n{n}", kind.as_str())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [flag] if flag == "--list" => {
            for kind in STRATEGIES {
                for size in SIZES {
                    println!("{}", name(kind, size));
                }
            }
        }
        [bench, iters] => {
            let iters: u64 = iters.parse().expect("ITERS must be an integer");
            let (kind, (m, n)) = STRATEGIES
                .iter()
                .flat_map(|&k| SIZES.iter().map(move |&s| (k, s)))
                .find(|&(k, s)| name(k, s) == *bench)
                .expect("a benchmark of --list");
            let mut rng = ChaCha8Rng::seed_from_u64(1);
            let sheep = spawn_uniform(n, Vec2::splat(20.0), Vec2::splat(180.0), &[], &mut rng)
                .expect("spawn");
            let dogs: Vec<Vec2> = (0..m)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / m as f64;
                    Vec2::new(100.0 + 120.0 * a.cos(), 100.0 + 120.0 * a.sin())
                })
                .collect();
            let goal = Goal {
                region: Circle::new(Vec2::ZERO, 15.0),
                criterion: SuccessCriterion::AllSheep,
                max_steps: 1,
            };
            let params = ModelParams::default();
            let w = WorldView {
                sheep: &sheep,
                sheep_headings: &[],
                dogs: &dogs,
                goal: &goal,
                obstacles: &[],
                field: &Field::Open,
                params: &params,
                step: 0,
                gcm: gcm(&sheep),
            };
            let mut team = TeamPolicy::new(TeamConfig::new(kind, m)).expect("valid");
            for _ in 0..iters {
                black_box(team.plan(black_box(&w)).len());
            }
        }
        // `cargo bench` runs every bench target with `--bench`: do nothing then.
        _ => {}
    }
}
