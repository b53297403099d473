//! Cheap random draws used in the hot loop (all from the caller's seeded RNG).

use rand::Rng;

/// A uniform index in `0..n` (`n ≥ 1`), unbiased: Lemire's multiply-shift with rejection, one
/// 32-bit draw in almost every call.
#[inline]
pub(crate) fn index<R: Rng + ?Sized>(rng: &mut R, n: usize) -> usize {
    debug_assert!(n >= 1 && n <= u32::MAX as usize);
    let n = n as u32;
    let mut m = u64::from(rng.next_u32()) * u64::from(n);
    if (m as u32) < n {
        let threshold = n.wrapping_neg() % n;
        while (m as u32) < threshold {
            m = u64::from(rng.next_u32()) * u64::from(n);
        }
    }
    (m >> 32) as usize
}

/// A uniform index in `0..n` different from every index in `excluded` (by rejection).
#[inline]
pub(crate) fn distinct<R: Rng + ?Sized>(rng: &mut R, n: usize, excluded: &[usize]) -> usize {
    loop {
        let r = index(rng, n);
        if !excluded.contains(&r) {
            return r;
        }
    }
}

/// 2³², the scale of a 32-bit draw.
pub(crate) const TWO_POW_32: f64 = 4_294_967_296.0;

/// A standard Cauchy variate: the ratio of the coordinates of a point uniform in the unit disk
/// (no `tan`; about 2.5 draws of 32 bits).
#[inline]
pub(crate) fn standard_cauchy<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    loop {
        let w = rng.next_u64();
        // Centred 32-bit halves: odd integers in (−2³², 2³²), never 0, symmetric.
        let x = f64::from(w as u32) * 2.0 - (TWO_POW_32 - 1.0);
        let y = f64::from((w >> 32) as u32) * 2.0 - (TWO_POW_32 - 1.0);
        let r2 = x * x + y * y;
        if r2 <= TWO_POW_32 * TWO_POW_32 {
            return x / y;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn index_is_uniform_and_in_range() {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut counts = [0usize; 7];
        for _ in 0..70_000 {
            counts[index(&mut rng, 7)] += 1;
        }
        // Each count ≈ 10 000 ± 300 (3σ ≈ 280).
        assert!(
            counts.iter().all(|c| (9_600..10_400).contains(c)),
            "{counts:?}"
        );
        assert_eq!(index(&mut rng, 1), 0);
    }

    #[test]
    fn distinct_avoids_excluded() {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for _ in 0..1000 {
            let r = distinct(&mut rng, 4, &[0, 2, 3]);
            assert_eq!(r, 1);
        }
    }

    #[test]
    fn cauchy_quartiles_are_minus_one_and_one() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let n = 40_000;
        let mut below_m1 = 0;
        let mut below_0 = 0;
        let mut below_1 = 0;
        for _ in 0..n {
            let c = standard_cauchy(&mut rng);
            below_m1 += usize::from(c < -1.0);
            below_0 += usize::from(c < 0.0);
            below_1 += usize::from(c < 1.0);
        }
        // Standard Cauchy: P(C < −1) = 0.25, P(C < 0) = 0.5, P(C < 1) = 0.75 (3σ ≈ 0.0065).
        let frac = |k: usize| k as f64 / n as f64;
        assert!((frac(below_m1) - 0.25).abs() < 0.01, "{}", frac(below_m1));
        assert!((frac(below_0) - 0.5).abs() < 0.01, "{}", frac(below_0));
        assert!((frac(below_1) - 0.75).abs() < 0.01, "{}", frac(below_1));
    }
}
