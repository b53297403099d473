//! Representative scenes shared by the tests and the benchmarks (the paper does not publish its
//! obstacle positions; these are hand-placed outside the spawn box `[60, 100]²` and clear of
//! the goal `(0, 0)`).
#![allow(dead_code, unreachable_pub)]

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;
use shepherd_planning::FieldBounds;

/// The 200 × 200 field of Table 2.
pub const FIELD: FieldBounds = FieldBounds::square(200.0);

/// The goal of Table 2.
pub const GOAL: Vec2 = Vec2::ZERO;

/// Strömbom's r_s, the stage-1 safety radius around each sheep.
pub const SAFETY_RADIUS: f64 = 65.0;

const LARGE_13: [(f64, f64); 13] = [
    (30.0, 45.0),
    (45.0, 25.0),
    (60.0, 45.0),
    (20.0, 80.0),
    (80.0, 20.0),
    (40.0, 70.0),
    (70.0, 55.0),
    (110.0, 40.0),
    (40.0, 110.0),
    (130.0, 120.0),
    (150.0, 90.0),
    (20.0, 25.0),
    (100.0, 130.0),
];

/// 13 obstacles of radius 10.
pub fn obstacles_13() -> Vec<Circle> {
    LARGE_13
        .iter()
        .map(|&(x, y)| Circle::new(Vec2::new(x, y), 10.0))
        .collect()
}

/// Stage-2 scenes: (GCM, flock radius).
pub const STAGE2_SCENES: [(Vec2, f64); 3] = [
    (Vec2::new(80.0, 80.0), 10.0),
    (Vec2::new(90.0, 70.0), 5.0),
    (Vec2::new(70.0, 90.0), 14.0),
];

/// `n` sheep uniform in `[60, 100]²`.
pub fn sheep(n: usize, seed: u64) -> Vec<Vec2> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| Vec2::new(rng.random_range(60.0..100.0), rng.random_range(60.0..100.0)))
        .collect()
}

/// The driving point: on the ray from the goal through the GCM, the first point (in steps of
/// 1) at least `SAFETY_RADIUS + 1` from every sheep — so stage 1 is feasible at its end.
pub fn driving_point(sheep: &[Vec2]) -> Vec2 {
    let gcm = sheep.iter().copied().sum::<Vec2>() / sheep.len() as f64;
    let u = (gcm - GOAL).normalize();
    (0..)
        .map(|t| gcm + t as f64 * u)
        .find(|p| sheep.iter().all(|s| s.distance(*p) >= SAFETY_RADIUS + 1.0))
        .unwrap()
}

const OPEN_13: [(f64, f64); 13] = [
    (45.0, 45.0),
    (10.0, 100.0),
    (100.0, 10.0),
    (40.0, 140.0),
    (140.0, 40.0),
    (80.0, 175.0),
    (175.0, 80.0),
    (135.0, 135.0),
    (170.0, 170.0),
    (120.0, 190.0),
    (190.0, 120.0),
    (25.0, 190.0),
    (190.0, 25.0),
];

/// 13 obstacles of radius 10 for herding runs: one on the direct route from the spawn box to
/// the goal, the others spread over the field, every passage between two of them at least
/// 22 wide. (`obstacles_13` is a maze of 5-unit gaps in front of the goal, good for the
/// planner but not for a flock: the flock model pins sheep in those gaps.)
pub fn obstacles_13_open() -> Vec<Circle> {
    OPEN_13
        .iter()
        .map(|&(x, y)| Circle::new(Vec2::new(x, y), 10.0))
        .collect()
}

const SMALL_6_BETWEEN: [(f64, f64); 6] = [
    (55.0, 55.0),
    (30.0, 30.0),
    (60.0, 25.0),
    (25.0, 60.0),
    (85.0, 40.0),
    (40.0, 85.0),
];

/// 6 obstacles of radius 5 between the spawn box and the goal: two on the straight route from
/// the flock to the goal, four flanking it (centres ≥ 29 apart, so every passage is ≥ 19 wide).
pub fn obstacles_6_small_between() -> Vec<Circle> {
    SMALL_6_BETWEEN
        .iter()
        .map(|&(x, y)| Circle::new(Vec2::new(x, y), 5.0))
        .collect()
}
