//! The paths a plan's DE population starts from.

use serde::{Deserialize, Serialize};
use shepherd_geom::math::Vec2;

/// Which paths the DE's initial population holds besides uniform random way-points.
///
/// The paper initialises the DE uniformly in the field (as every DE does by default). With
/// way-points anywhere in a 200 × 200 field, most initial splines loop through half the field;
/// under feasibility rules the first feasible path found pulls the population to it, and at the
/// paper's budget (30 × 150) a quarter to a half of the stage-2 plans on the Table-2 layouts
/// ended in a loop or a detour 1.2–2.8 × the optimum (the per-run ratios were bimodal). Starting
/// five members on the straight line and four gentle bends of it fixed that on every layout
/// (`shepherd-planning` README, "Initial paths"), without changing the budget or the DE.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialPaths {
    /// Every member uniform in the search box: the paper's DE as written.
    Uniform,
    /// Five members are the straight line from start to target and its bends to either side
    /// by 10 % and 20 % of the start–target distance (way-point `i` of `D` at
    /// `t = i/(D+1)` moved sideways by `a·sin(πt)·|target − start|`, `a = ±0.1, ±0.2`); the
    /// rest uniform (default).
    #[default]
    StraightAndBends,
}

/// Sideways offsets of the [`InitialPaths::StraightAndBends`] members, as fractions of the
/// start–target distance. Measured against 3 and 7 members and amplitudes 0.1–0.35 (README).
const BENDS: [f64; 5] = [0.0, 0.1, -0.1, 0.2, -0.2];

impl InitialPaths {
    /// Writes the way-points `[x₁, y₁, …]` of guess `k` into `x` (as
    /// [`shepherd_de::Problem::initial_guess`]); `false` when there is no guess `k`.
    pub(crate) fn guess(self, k: usize, start: Vec2, target: Vec2, x: &mut [f64]) -> bool {
        let amplitude = match self {
            Self::Uniform => return false,
            Self::StraightAndBends => match BENDS.get(k) {
                Some(&a) => a,
                None => return false,
            },
        };
        let along = target - start;
        let side = along.perp();
        let d = x.len() / 2;
        for (i, w) in x.chunks_exact_mut(2).enumerate() {
            let t = (i + 1) as f64 / (d + 1) as f64;
            let p = start + along * t + side * (amplitude * (std::f64::consts::PI * t).sin());
            w[0] = p.x;
            w[1] = p.y;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use shepherd_geom::{polyline_length, PathSampler};

    const START: Vec2 = Vec2::new(80.0, 60.0);
    const TARGET: Vec2 = Vec2::new(0.0, 0.0);

    fn guess(kind: InitialPaths, k: usize, d: usize) -> Option<Vec<f64>> {
        let mut x = vec![f64::NAN; 2 * d];
        kind.guess(k, START, TARGET, &mut x).then_some(x)
    }

    #[test]
    fn uniform_has_no_guess_and_the_default_has_five() {
        assert_eq!(guess(InitialPaths::Uniform, 0, 3), None);
        assert_eq!(InitialPaths::default(), InitialPaths::StraightAndBends);
        for k in 0..5 {
            assert!(guess(InitialPaths::StraightAndBends, k, 3).is_some(), "{k}");
        }
        assert_eq!(guess(InitialPaths::StraightAndBends, 5, 3), None);
    }

    #[test]
    fn the_first_guess_is_the_straight_line_at_even_spacing() {
        // Collinear, evenly spaced knots: MATLAB's spline is that line, so the path's length
        // is the distance (100 here, a 3-4-5 triangle).
        let x = guess(InitialPaths::StraightAndBends, 0, 3).unwrap();
        assert_eq!(x, vec![60.0, 45.0, 40.0, 30.0, 20.0, 15.0]);
        let sampler = PathSampler::new(3).unwrap();
        let mut out = vec![Vec2::ZERO; sampler.samples()];
        sampler
            .sample_flat_into(START, &x, TARGET, &mut out)
            .unwrap();
        assert!((polyline_length(&out) - 100.0).abs() < 1e-9);
    }

    #[test]
    fn bends_are_mirror_images_with_the_documented_offsets() {
        let straight = guess(InitialPaths::StraightAndBends, 0, 3).unwrap();
        let side = (TARGET - START).perp(); // length 100
        for (k, a) in [(1, 0.1), (3, 0.2)] {
            let left = guess(InitialPaths::StraightAndBends, k, 3).unwrap();
            let right = guess(InitialPaths::StraightAndBends, k + 1, 3).unwrap();
            for i in 0..3 {
                let s = Vec2::new(straight[2 * i], straight[2 * i + 1]);
                let l = Vec2::new(left[2 * i], left[2 * i + 1]);
                let r = Vec2::new(right[2 * i], right[2 * i + 1]);
                let t = (i + 1) as f64 / 4.0;
                let want = side * (a * (std::f64::consts::PI * t).sin());
                assert!((l - s - want).length() < 1e-12, "k {k} i {i}");
                assert!((r - s + want).length() < 1e-12, "k {k} i {i}");
            }
        }
    }

    #[test]
    fn serialises_in_snake_case() {
        #[derive(Serialize, Deserialize)]
        struct W {
            initial: InitialPaths,
        }
        let w: W = toml::from_str("initial = \"uniform\"").unwrap();
        assert_eq!(w.initial, InitialPaths::Uniform);
        let text = toml::to_string(&W {
            initial: InitialPaths::StraightAndBends,
        })
        .unwrap();
        assert_eq!(text.trim(), "initial = \"straight_and_bends\"");
    }
}
