//! Spawners beyond [`spawn_uniform`]'s rectangle, for dispersed flocks: clusters and a line.
//! Each keeps every sheep inside a bounding rectangle (the field's extent) and outside the
//! obstacles, and is deterministic for a given RNG state.

use crate::error::{SpawnError, SpawnErrorKind};
use crate::scene::spawn_uniform;
use rand::{Rng, RngExt};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// A point uniform in the disc of `radius` round `centre`: a point of the square
/// `[-1, 1]²`, redrawn until it lies in the unit disc (no trigonometry, so the same draws
/// give the same point on every platform). `None` if 64 draws all missed (probability
/// `0.215^64`).
fn in_disc<R: Rng + ?Sized>(centre: Vec2, radius: f64, rng: &mut R) -> Option<Vec2> {
    for _ in 0..64 {
        let u = Vec2::new(rng.random::<f64>(), rng.random::<f64>()) * 2.0 - Vec2::ONE;
        if u.length_squared() <= 1.0 {
            return Some(centre + radius * u);
        }
    }
    None
}

/// Whether `p` is a place a sheep may start: in `[min, max]` and outside every obstacle.
fn free(p: Vec2, (min, max): (Vec2, Vec2), obstacles: &[Circle]) -> bool {
    p.cmpge(min).all() && p.cmple(max).all() && !obstacles.iter().any(|o| o.contains(p))
}

/// `n` sheep in `k` clusters. The centres are [`spawn_uniform`] in `centres` (a rectangle
/// `(min, max)`, outside the obstacles), drawn first; sheep `i` belongs to cluster `i mod k`
/// and is uniform in the disc of `radius` round its centre, redrawn while it falls outside
/// `bounds` or inside an obstacle (at most `1000·(n + 1)` draws for the sheep).
///
/// # Errors
/// `k = 0`, a radius that is not finite and positive, an invalid rectangle, or too many draws
/// rejected.
pub fn spawn_clusters<R: Rng + ?Sized>(
    n: usize,
    k: usize,
    radius: f64,
    centres: (Vec2, Vec2),
    bounds: (Vec2, Vec2),
    obstacles: &[Circle],
    rng: &mut R,
) -> Result<Vec<Vec2>, SpawnError> {
    if k == 0 {
        return Err(SpawnError::new(SpawnErrorKind::InvalidPattern(
            "no clusters",
        )));
    }
    if !(radius.is_finite() && radius > 0.0) {
        return Err(SpawnError::new(SpawnErrorKind::InvalidPattern(
            "the cluster radius must be finite and positive",
        )));
    }
    check_bounds(bounds)?;
    let centres = spawn_uniform(k, centres.0, centres.1, obstacles, rng)?;
    let budget = 1000 * (n as u64 + 1);
    let mut attempts = 0;
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        if attempts >= budget {
            return Err(rejected(out.len(), attempts));
        }
        attempts += 1;
        let centre = centres[out.len() % k];
        if let Some(p) = in_disc(centre, radius, rng).filter(|&p| free(p, bounds, obstacles)) {
            out.push(p);
        }
    }
    Ok(out)
}

/// `n` sheep along the segment `from → to`: sheep `i` at the fraction `(i + ½)/n` of it
/// (evenly spaced, none on the ends), moved by a point uniform in the disc of `jitter` (none
/// when `jitter = 0`), redrawn while it falls outside `bounds` or inside an obstacle (at most
/// 1000 draws per sheep).
///
/// # Errors
/// A non-finite end or a jitter that is negative or not finite, an invalid rectangle, or a
/// sheep that cannot be placed (with `jitter = 0`: its place on the line is not free).
pub fn spawn_line<R: Rng + ?Sized>(
    n: usize,
    (from, to): (Vec2, Vec2),
    jitter: f64,
    bounds: (Vec2, Vec2),
    obstacles: &[Circle],
    rng: &mut R,
) -> Result<Vec<Vec2>, SpawnError> {
    if !(from.is_finite() && to.is_finite() && jitter.is_finite() && jitter >= 0.0) {
        return Err(SpawnError::new(SpawnErrorKind::InvalidPattern(
            "the line's ends must be finite and its jitter finite and non-negative",
        )));
    }
    check_bounds(bounds)?;
    let mut out = Vec::with_capacity(n);
    let mut attempts = 0;
    for i in 0..n {
        let on_line = from + (to - from) * ((i as f64 + 0.5) / n as f64);
        if jitter == 0.0 {
            if !free(on_line, bounds, obstacles) {
                return Err(rejected(i, attempts));
            }
            out.push(on_line);
            continue;
        }
        let mut placed = None;
        for _ in 0..1000 {
            attempts += 1;
            placed = in_disc(on_line, jitter, rng).filter(|&p| free(p, bounds, obstacles));
            if placed.is_some() {
                break;
            }
        }
        out.push(placed.ok_or_else(|| rejected(i, attempts))?);
    }
    Ok(out)
}

fn check_bounds((min, max): (Vec2, Vec2)) -> Result<(), SpawnError> {
    if min.is_finite() && max.is_finite() && !min.cmpgt(max).any() {
        Ok(())
    } else {
        Err(SpawnError::new(SpawnErrorKind::InvalidRectangle))
    }
}

fn rejected(placed: usize, attempts: u64) -> SpawnError {
    SpawnError::new(SpawnErrorKind::TooManyRejections { placed, attempts })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    const FIELD: (Vec2, Vec2) = (Vec2::ZERO, Vec2::splat(200.0));

    fn obstacles() -> Vec<Circle> {
        vec![
            Circle::new(Vec2::new(80.0, 80.0), 10.0),
            Circle::new(Vec2::new(150.0, 40.0), 25.0),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn clusters_stay_in_the_field_out_of_obstacles_and_repeat_per_seed(
            n in 1usize..120, k in 1usize..8, radius in 0.5f64..60.0, seed in any::<u64>(),
        ) {
            let obs = obstacles();
            let spawn = || spawn_clusters(
                n, k, radius, (Vec2::splat(60.0), Vec2::splat(100.0)), FIELD, &obs,
                &mut ChaCha8Rng::seed_from_u64(seed),
            ).unwrap();
            let a = spawn();
            prop_assert_eq!(a.len(), n);
            prop_assert!(a.iter().all(|&p| free(p, FIELD, &obs)));
            prop_assert_eq!(&a, &spawn());
            // Sheep i is within `radius` of sheep i + k's centre: both are in one cluster.
            for i in 0..n.saturating_sub(k) {
                prop_assert!(a[i].distance(a[i + k]) <= 2.0 * radius + 1e-9);
            }
        }

        #[test]
        fn a_line_stays_in_the_field_out_of_obstacles_and_repeats_per_seed(
            n in 1usize..120, jitter in 0.0f64..20.0, seed in any::<u64>(),
            y in 0.0f64..60.0,
        ) {
            let obs = obstacles();
            let ends = (Vec2::new(0.0, y), Vec2::new(200.0, y + 100.0));
            let spawn = || spawn_line(
                n, ends, jitter, FIELD, &obs, &mut ChaCha8Rng::seed_from_u64(seed),
            );
            match spawn() {
                Ok(a) => {
                    prop_assert_eq!(a.len(), n);
                    prop_assert!(a.iter().all(|&p| free(p, FIELD, &obs)));
                    for (i, p) in a.iter().enumerate() {
                        let on = ends.0 + (ends.1 - ends.0) * ((i as f64 + 0.5) / n as f64);
                        prop_assert!(p.distance(on) <= jitter + 1e-9);
                    }
                    prop_assert_eq!(a, spawn().unwrap());
                }
                // Only a sheep whose place on the line is not free (deep in an obstacle,
                // beyond the jitter's reach) fails.
                Err(e) => {
                    let i = e.placed().unwrap();
                    let on = ends.0 + (ends.1 - ends.0) * ((i as f64 + 0.5) / n as f64);
                    prop_assert!(!free(on, FIELD, &obs), "{on}");
                }
            }
        }
    }

    #[test]
    fn bad_patterns_are_errors() {
        let rng = &mut ChaCha8Rng::seed_from_u64(1);
        let box_ = (Vec2::ZERO, Vec2::ONE);
        assert!(spawn_clusters(5, 0, 1.0, box_, FIELD, &[], rng).is_err());
        assert!(spawn_clusters(5, 2, f64::NAN, box_, FIELD, &[], rng).is_err());
        assert!(spawn_line(5, (Vec2::ZERO, Vec2::NAN), 0.0, FIELD, &[], rng).is_err());
        assert!(spawn_line(5, (Vec2::ZERO, Vec2::ONE), -1.0, FIELD, &[], rng).is_err());
        let e = spawn_line(
            1,
            (Vec2::splat(70.0), Vec2::splat(90.0)),
            0.0,
            FIELD,
            &obstacles(),
            rng,
        )
        .unwrap_err();
        assert_eq!(e.placed(), Some(0), "(80, 80) is the obstacle's centre");
    }
}
