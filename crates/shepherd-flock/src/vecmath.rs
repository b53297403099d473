//! Small vector helpers shared by the force terms.

use rand::{Rng, RngExt};
use shepherd_geom::math::Vec2;
use std::f64::consts::TAU;

/// `v / |v|`, or the zero vector when `|v|` is zero or not finite.
///
/// This is the model's convention for every degenerate direction (coincident sheep, a sheep
/// exactly at the goal, a dog on top of a sheep, the GCM on the goal): a term whose direction is
/// undefined contributes nothing, so no NaN can appear.
#[inline]
pub fn unit(v: Vec2) -> Vec2 {
    let len2 = v.length_squared();
    if len2 > 0.0 && len2.is_finite() {
        v / len2.sqrt()
    } else {
        Vec2::ZERO
    }
}

/// A uniformly random unit vector (angle uniform in `[0, 2π)`).
#[inline]
pub fn random_unit<R: Rng + ?Sized>(rng: &mut R) -> Vec2 {
    unit_at(rng.random::<f64>())
}

/// The unit vector at angle `u·2π`: [`random_unit`] with its uniform draw `u ∈ [0, 1)` taken
/// separately, so that a caller can draw `u` (keeping its RNG stream aligned) and skip the
/// trigonometry when the vector is not needed.
#[inline]
pub(crate) fn unit_at(u: f64) -> Vec2 {
    let (s, c) = (u * TAU).sin_cos();
    Vec2::new(c, s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn unit_of_zero_is_zero() {
        assert_eq!(unit(Vec2::ZERO), Vec2::ZERO);
        assert_eq!(unit(Vec2::new(f64::NAN, 0.0)), Vec2::ZERO);
        assert!((unit(Vec2::new(3.0, 4.0)) - Vec2::new(0.6, 0.8)).length() < 1e-15);
    }

    #[test]
    fn random_unit_has_length_one() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        for _ in 0..100 {
            assert!((random_unit(&mut rng).length() - 1.0).abs() < 1e-12);
        }
    }
}
