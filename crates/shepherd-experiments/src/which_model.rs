//! The evidence for which herding model produced the paper's numbers (the report's section
//! "Which model the paper ran"): how fast each model drives a flock, a lower bound on
//! UNSWDST1's steps from Table 2's start, and how many of our means lie within a tolerance of
//! the paper's.

use crate::tables::ReproTable;
use shepherd_flock::{
    spawn_uniform, ChaCha8Rng, Circle, Field, Goal, ModelParams, Setup, Simulation,
    SuccessCriterion, UnswdstPolicy, Vec2,
};
use std::f64::consts::PI;

/// The mean speed (units per step) of the GCM of a compact flock of 20 driven by UNSWDST in an
/// open field towards a goal 300 away, over steps 50–150 (after the dog has reached the flock,
/// long before the goal). Deterministic (seed 1).
pub(crate) fn driving_speed(params: &ModelParams) -> f64 {
    let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
    let Ok(sheep) = spawn_uniform(20, Vec2::splat(298.0), Vec2::splat(302.0), &[], &mut rng) else {
        return f64::NAN;
    };
    let setup = Setup {
        params: params.clone(),
        sheep,
        dogs: vec![Vec2::splat(310.0)],
        obstacles: Vec::new(),
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::splat(300.0 - 300.0 / 2f64.sqrt()), 1.0),
            criterion: SuccessCriterion::Gcm,
            max_steps: 150,
        },
    };
    let Ok(mut sim) = Simulation::new(setup, 1) else {
        return f64::NAN;
    };
    let mut at50 = None;
    while sim.steps() < 150 {
        if sim.steps() == 50 {
            at50 = Some(sim.gcm());
        }
        sim.step(&mut UnswdstPolicy);
    }
    at50.map_or(f64::NAN, |g| g.distance(sim.gcm()) / 100.0)
}

/// The shortest walk from a point `d` from a circle's centre to the far side of the circle
/// (radius `r < d`), staying outside it: the tangent, then the arc to the diametrically
/// opposite point.
pub(crate) fn walk_round(d: f64, r: f64) -> f64 {
    (d * d - r * r).sqrt() + r * (PI - (r / d).acos())
}

/// A lower bound on the steps of an UNSWDST1 run from Table 2's start (dog and goal at the
/// origin, the flock's centre at (80, 80)): the dog walks round the `r_s` circle of a flock
/// gathered at its centre at `dog_step`, then the flock is driven `|GCM| − goal radius` at
/// `speed`. Returns `(stage 1, stage 2)` steps.
pub(crate) fn unswdst1_lower_bound(
    params: &ModelParams,
    speed: f64,
    goal_radius: f64,
) -> (f64, f64) {
    let d = Vec2::splat(80.0).length();
    let walk = walk_round(d, params.sheep_dog_range);
    (walk / params.dog_step, (d - goal_radius) / speed)
}

/// How many of `table`'s means lie within `tol` (relative) of the paper's, of how many cells
/// have both, and the cells that miss as `"labels policy ratio"`.
pub(crate) fn means_within(table: &ReproTable, tol: f64) -> (usize, usize, Vec<String>) {
    let mut hit = 0;
    let mut all = 0;
    let mut misses = Vec::new();
    for row in &table.rows {
        for c in &row.cells {
            if let (Some(o), Some(p)) = (c.ours.mean, c.paper) {
                all += 1;
                let ratio = o / p.mean;
                if (ratio - 1.0).abs() <= tol {
                    hit += 1;
                } else {
                    misses.push(format!(
                        "{}, {}: ×{ratio:.2}",
                        row.labels.join(" / N = "),
                        c.policy.display_name()
                    ));
                }
            }
        }
    }
    (hit, all, misses)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walk_round_a_circle() {
        // d = 2r: tangent r√3, arc r(π − π/3) = 2πr/3.
        let w = walk_round(2.0, 1.0);
        assert!((w - (3f64.sqrt() + 2.0 * PI / 3.0)).abs() < 1e-12, "{w}");
    }

    #[test]
    fn the_authors_model_drives_faster_than_strombom() {
        let s = driving_speed(&ModelParams::strombom());
        let a = driving_speed(&ModelParams::authors());
        // Measured while writing this: Strömbom 0.65 units per step (an independent simulator
        // found 0.6–0.65), the authors' 0.83 (its sheep are capped at 1.5 but the dog keeps
        // switching to collecting: f(20) = 2.5 is about the flock's own size).
        assert!((s - 0.65).abs() < 0.1, "{s}");
        assert!((a - 0.83).abs() < 0.15 && a <= 1.5, "{a}");
        assert!(a > s * 1.15, "{a} vs {s}");
    }

    #[test]
    fn lower_bound_of_the_papers_start() {
        let p = ModelParams::authors();
        let (s1, s2) = unswdst1_lower_bound(&p, 1.5, 4.0);
        // |(80, 80)| = 113.14; walk = √(113.14² − 65²) + 65 (π − acos(65 / 113.14)) ≈ 234.
        assert!((s1 * 2.0 - 234.0).abs() < 1.5, "{s1}");
        assert!((s2 - (113.137 - 4.0) / 1.5).abs() < 0.01, "{s2}");
    }
}
