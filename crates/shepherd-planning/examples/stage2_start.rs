//! How often the stage-2 problem's start (the GCM) or target (the goal) is infeasible with the
//! flock radius the policy plans with (`Unswdst1Policy::stage2_flock_radii`), in random scenes
//! where an obstacle lies within the wanted radius of the GCM, so the radius is capped by the
//! GCM's clearance: `cargo run --release -p shepherd-planning --example stage2_start -- [CASES]`.
//!
//! Measured (crate README, "Stage-2 start"), 10 000 cases, 8 853 capped: before the radius was
//! lowered where rounding left an end infeasible, the start was infeasible in 2 161 (24 %) and
//! the goal in 33; after, in 0 and 0.

use rand::{RngExt, SeedableRng};
use shepherd_flock::{
    gcm, ChaCha8Rng, Circle, Field, Goal, ModelParams, SuccessCriterion, Vec2, WorldView,
};
use shepherd_planning::{FieldBounds, PathProblem, Unswdst1Config, Unswdst1Policy};

fn main() {
    let cases: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10_000);
    let field = FieldBounds::square(200.0);
    let policy = Unswdst1Policy::new(Unswdst1Config::default(), field).unwrap();
    let params = ModelParams::default();
    let goal = Goal {
        region: Circle::new(Vec2::ZERO, 15.0),
        criterion: SuccessCriterion::AllSheep,
        max_steps: 2000,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let (mut capped, mut bad_start, mut bad_goal) = (0, 0, 0);
    for _ in 0..cases {
        let c = Vec2::new(rng.random_range(40.0..160.0), rng.random_range(40.0..160.0));
        let n = rng.random_range(5..40);
        let sheep: Vec<Vec2> = (0..n)
            .map(|_| c + Vec2::new(rng.random_range(-25.0..25.0), rng.random_range(-25.0..25.0)))
            .collect();
        let g = gcm(&sheep);
        // One obstacle within 0..20 of the GCM (clearance), a few more anywhere.
        let r0: f64 = rng.random_range(1.0..20.0);
        let gap: f64 = rng.random_range(0.0..20.0);
        let angle: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let mut obstacles = vec![Circle::new(g + Vec2::from_angle(angle) * (r0 + gap), r0)];
        for _ in 0..rng.random_range(0..5) {
            obstacles.push(Circle::new(
                Vec2::new(rng.random_range(0.0..200.0), rng.random_range(0.0..200.0)),
                rng.random_range(1.0..20.0),
            ));
        }
        let inside = |p: Vec2| obstacles.iter().any(|o| o.signed_distance(p) <= 0.0);
        if inside(g) || inside(goal.region.center) {
            continue;
        }
        let headings = vec![Vec2::ZERO; sheep.len()];
        let dogs = [Vec2::new(190.0, 190.0)];
        let w = WorldView {
            sheep: &sheep,
            sheep_headings: &headings,
            dogs: &dogs,
            goal: &goal,
            obstacles: &obstacles,
            field: &Field::Open,
            params: &params,
            step: 0,
            gcm: g,
        };
        let (wanted, planned) = policy.stage2_flock_radii(&w);
        if planned >= wanted {
            continue;
        }
        capped += 1;
        let bounds = FieldBounds::new(field.min.min(g), field.max.max(g));
        let problem = PathProblem::stage2(
            g,
            goal.region.center,
            &obstacles,
            planned,
            bounds,
            Default::default(),
        )
        .unwrap();
        if problem.violation_of(&[g]) > 0.0 {
            bad_start += 1;
        }
        if problem.violation_of(&[goal.region.center]) > 0.0 {
            bad_goal += 1;
        }
    }
    println!(
        "{cases} cases, {capped} with the radius capped by an obstacle: start infeasible in \
         {bad_start}, goal infeasible in {bad_goal}"
    );
}
