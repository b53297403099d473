//! The standard normal distribution's upper tail and its inverse, on `libm::erfc` (a port of
//! musl's / FreeBSD's fdlibm `erfc`, under 1 ulp of error).

use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// P(Z ≥ z) for a standard normal Z (scipy's `norm.sf(z)`, `ndtr(-z)`); `±∞` give 0 and 1.
pub(crate) fn sf(z: f64) -> f64 {
    0.5 * libm::erfc(z * FRAC_1_SQRT_2)
}

/// The standard normal density.
fn pdf(z: f64) -> f64 {
    (-0.5 * z * z).exp() / (2.0 * PI).sqrt()
}

/// The two-sided critical value `z` with P(|Z| ≤ z) = `confidence` (1.959963984540054 for
/// 0.95); `confidence` must lie strictly between 0 and 1.
///
/// The root of `erf(z/√2) = confidence` (for a confidence below ½, where that is accurate) or
/// of `erfc(z/√2) = 1 − confidence` (above, where `1 − confidence` is exact): Abramowitz &
/// Stegun 26.2.23 (error < 4.5·10⁻⁴) as the start, then Halley's iteration (cubic convergence:
/// two or three steps reach full precision; it stops when a step no longer changes `z`, after
/// at most 8).
pub(crate) fn two_sided_z(confidence: f64) -> f64 {
    let q = (1.0 - confidence) / 2.0;
    let t = (-2.0 * q.ln()).sqrt();
    let mut z = t
        - (2.515517 + 0.802853 * t + 0.010328 * t * t)
            / (1.0 + 1.432788 * t + 0.189269 * t * t + 0.001308 * t * t * t);
    for _ in 0..8 {
        let x = z * FRAC_1_SQRT_2;
        // The Newton step of either equation: its residual over its derivative ±2φ(z).
        let d = if confidence < 0.5 {
            (libm::erf(x) - confidence) / (2.0 * pdf(z))
        } else {
            (1.0 - confidence - libm::erfc(x)) / (2.0 * pdf(z))
        };
        let next = z - d / (1.0 + z * d / 2.0);
        if next.to_bits() == z.to_bits() {
            break;
        }
        z = next;
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sf_matches_scipy() {
        // scipy 1.17.1: scipy.stats.norm.sf(z). Within 1e-15·(1 + z²) relative: the rounding
        // of z/√2 is amplified by erfc's condition number, which grows like z².
        let cases = [
            (0.0, 0.5),
            (1.5, 0.06680720126885807),
            (-2.0, 0.9772498680518208),
            (5.0, 2.866515718791933e-07),
            (10.0, 7.61985302416047e-24),
            (-0.3, 0.6179114221889526),
        ];
        for (z, want) in cases {
            let got = sf(z);
            let tol = 1e-15 * (1.0 + z * z);
            assert!(
                (got - want).abs() <= tol * want,
                "sf({z}) = {got}, want {want}"
            );
        }
        assert_eq!(sf(f64::INFINITY).to_bits(), 0.0f64.to_bits());
        assert_eq!(sf(f64::NEG_INFINITY).to_bits(), 1.0f64.to_bits());
    }

    #[test]
    fn z_matches_scipy() {
        // scipy 1.17.1: np.sqrt(2) * scipy.special.erfinv(c). (scipy.stats.norm.isf((1 - c) / 2)
        // agrees within 1 ulp, except at c = 1e-6, where forming (1 − c)/2 first costs it
        // 3·10⁻¹¹ relative: 1.2533141373518684e-06.)
        for (c, want) in [
            (0.95, 1.9599639845400538),
            (0.99, 2.575829303548901),
            (0.5, 0.6744897501960818),
            (0.9, 1.644853626951473),
            (1e-6, 1.2533141373158282e-06),
            (0.999999999, 6.10941020938345),
        ] {
            let got = two_sided_z(c);
            assert!(
                (got - want).abs() <= 4e-16 * want,
                "z({c}) = {got}, want {want}"
            );
        }
    }
}
