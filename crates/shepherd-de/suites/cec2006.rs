//! The CEC 2006 constrained problems g01–g24, written from their definitions in J. J. Liang,
//! T. P. Runarsson, E. Mezura-Montes, M. Clerc, P. N. Suganthan, C. A. Coello Coello and K. Deb,
//! "Problem definitions and evaluation criteria for the CEC 2006 special session on constrained
//! real-parameter optimization", Technical Report, Nanyang Technological University, 2006
//! (checked against the competition's C code as shipped in pagmo2's `cec2006.cpp`).
//!
//! The violation is the sum of `max(0, gᵢ)` and `max(0, |hⱼ| − 10⁻⁴)` (the report's tolerance
//! for equalities), so `violation == 0` is the report's feasibility. Shared by the example
//! `cec`, the tests and the benches (`#[path]` modules).
// `0.5236` (g17) is the report's bound, not π/6; float equality tests exact sentinels.
#![allow(
    dead_code,
    unreachable_pub,
    clippy::excessive_precision,
    clippy::too_many_lines,
    clippy::approx_constant,
    clippy::float_cmp,
    clippy::type_complexity
)]

use std::convert::Infallible;
use std::f64::consts::PI;

use shepherd_de::{ConstraintValues, Evaluation, Problem};

/// The report's optima f(x*) of g01 … g24 (its Table, updated values).
pub const OPTIMA: [f64; 24] = [
    -15.000_000_000_0,
    -0.803_619_104_2,
    -1.000_500_100_0,
    -30_665.538_671_783_4,
    5_126.496_714_007_1,
    -6_961.813_875_580_2,
    24.306_209_068_1,
    -0.095_825_041_5,
    680.630_057_374_5,
    7_049.248_020_528_6,
    0.749_900_000_0,
    -1.000_000_000_0,
    0.053_941_514_0,
    -47.764_888_459_5,
    961.715_022_289_9,
    -1.905_155_258_6,
    8_853.539_674_806_4,
    -0.866_025_403_8,
    32.655_592_950_2,
    0.204_979_400_2,
    193.724_510_070_0,
    236.430_975_504_0,
    -400.055_100_000_0,
    -5.508_013_271_6,
];

/// The dimension of each problem.
pub const DIMENSIONS: [usize; 24] = [
    13, 20, 10, 5, 4, 2, 10, 2, 7, 8, 2, 3, 5, 10, 3, 5, 6, 9, 15, 24, 7, 22, 9, 2,
];

/// Equality tolerance of the report.
pub const DELTA: f64 = 1e-4;

/// Accumulates the violation and, when asked, records each constraint's value.
#[derive(Default)]
struct V<'a>(f64, Option<&'a mut ConstraintValues>);

impl V<'_> {
    /// An inequality g ≤ 0.
    fn g(&mut self, g: f64) {
        if let Some(c) = self.1.as_mut() {
            c.inequalities.push(g);
        }
        self.add(g);
    }
    fn add(&mut self, g: f64) {
        // NaN stays NaN: an invalid evaluation.
        if g.is_nan() {
            self.0 = f64::NAN;
        } else if g > 0.0 {
            self.0 += g;
        }
    }
    /// An equality h = 0 with the report's tolerance.
    fn h(&mut self, h: f64) {
        if let Some(c) = self.1.as_mut() {
            c.equalities.push(h);
        }
        self.add(h.abs() - DELTA);
    }
}

/// Problem g`id` (1 ≤ id ≤ 24).
#[derive(Debug, Clone, Copy)]
pub struct G(pub usize);

impl G {
    /// The report's optimum.
    pub fn optimum(self) -> f64 {
        OPTIMA[self.0 - 1]
    }
}

fn bounds(id: usize, j: usize) -> (f64, f64) {
    match id {
        1 => {
            if (9..12).contains(&j) {
                (0.0, 100.0)
            } else {
                (0.0, 1.0)
            }
        }
        2 => (0.0, 10.0),
        3 => (0.0, 1.0),
        4 => [
            (78.0, 102.0),
            (33.0, 45.0),
            (27.0, 45.0),
            (27.0, 45.0),
            (27.0, 45.0),
        ][j],
        5 => [(0.0, 1200.0), (0.0, 1200.0), (-0.55, 0.55), (-0.55, 0.55)][j],
        6 => [(13.0, 100.0), (0.0, 100.0)][j],
        7 => (-10.0, 10.0),
        8 => (0.0, 10.0),
        9 => (-10.0, 10.0),
        10 => match j {
            0 => (100.0, 10_000.0),
            1 | 2 => (1000.0, 10_000.0),
            _ => (10.0, 1000.0),
        },
        11 => (-1.0, 1.0),
        12 => (0.0, 10.0),
        13 => {
            if j < 2 {
                (-2.3, 2.3)
            } else {
                (-3.2, 3.2)
            }
        }
        14 => (0.0, 10.0),
        15 => (0.0, 10.0),
        16 => [
            (704.4148, 906.3855),
            (68.6, 288.88),
            (0.0, 134.75),
            (193.0, 287.0966),
            (25.0, 84.1988),
        ][j],
        17 => [
            (0.0, 400.0),
            (0.0, 1000.0),
            (340.0, 420.0),
            (340.0, 420.0),
            (-1000.0, 1000.0),
            (0.0, 0.5236),
        ][j],
        18 => {
            if j == 8 {
                (0.0, 20.0)
            } else {
                (-10.0, 10.0)
            }
        }
        19 => (0.0, 10.0),
        20 => (0.0, 10.0),
        21 => [
            (0.0, 1000.0),
            (0.0, 40.0),
            (0.0, 40.0),
            (100.0, 300.0),
            (6.3, 6.7),
            (5.9, 6.4),
            (4.5, 6.25),
        ][j],
        22 => {
            const LO: [f64; 22] = [
                0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 100.0, 100.0, 100.01, 100.0, 100.0, 0.0, 0.0,
                0.0, 0.01, 0.01, -4.7, -4.7, -4.7, -4.7, -4.7,
            ];
            const HI: [f64; 22] = [
                20_000.0, 1e6, 1e6, 1e6, 4e7, 4e7, 4e7, 299.99, 399.99, 300.0, 400.0, 600.0, 500.0,
                500.0, 500.0, 300.0, 400.0, 6.25, 6.25, 6.25, 6.25, 6.25,
            ];
            (LO[j], HI[j])
        }
        23 => [
            (0.0, 300.0),
            (0.0, 300.0),
            (0.0, 100.0),
            (0.0, 200.0),
            (0.0, 100.0),
            (0.0, 300.0),
            (0.0, 100.0),
            (0.0, 200.0),
            (0.01, 0.03),
        ][j],
        24 => [(0.0, 3.0), (0.0, 4.0)][j],
        _ => unreachable!("problem ids are 1..=24"),
    }
}

/// (objective, violation) of problem `id` at `x`.
pub fn evaluate(id: usize, x: &[f64]) -> (f64, f64) {
    evaluate_with(id, x, V::default())
}

/// Each constraint's value of problem `id` at `x` (gᵢ ≤ 0, hⱼ = 0 within [`DELTA`]), in the
/// order of the report, pushed into `out`.
pub fn constraint_values(id: usize, x: &[f64], out: &mut ConstraintValues) {
    out.equality_tolerance = DELTA;
    evaluate_with(id, x, V(0.0, Some(out)));
}

fn evaluate_with(id: usize, x: &[f64], mut v: V<'_>) -> (f64, f64) {
    let f = match id {
        1 => {
            let f = 5.0 * x[..4].iter().sum::<f64>()
                - 5.0 * x[..4].iter().map(|a| a * a).sum::<f64>()
                - x[4..13].iter().sum::<f64>();
            v.g(2.0 * x[0] + 2.0 * x[1] + x[9] + x[10] - 10.0);
            v.g(2.0 * x[0] + 2.0 * x[2] + x[9] + x[11] - 10.0);
            v.g(2.0 * x[1] + 2.0 * x[2] + x[10] + x[11] - 10.0);
            v.g(-8.0 * x[0] + x[9]);
            v.g(-8.0 * x[1] + x[10]);
            v.g(-8.0 * x[2] + x[11]);
            v.g(-2.0 * x[3] - x[4] + x[9]);
            v.g(-2.0 * x[5] - x[6] + x[10]);
            v.g(-2.0 * x[7] - x[8] + x[11]);
            f
        }
        2 => {
            let n = x.len();
            let (mut s4, mut p2, mut si) = (0.0, 1.0, 0.0);
            let (mut prod, mut sum) = (1.0, 0.0);
            for (i, &a) in x.iter().enumerate() {
                let c = a.cos();
                s4 += c.powi(4);
                p2 *= c * c;
                si += (i + 1) as f64 * a * a;
                prod *= a;
                sum += a;
            }
            v.g(0.75 - prod);
            v.g(sum - 7.5 * n as f64);
            -((s4 - 2.0 * p2) / si.sqrt()).abs()
        }
        3 => {
            let n = x.len() as f64;
            let f = -n.sqrt().powi(x.len() as i32) * x.iter().product::<f64>();
            v.h(x.iter().map(|a| a * a).sum::<f64>() - 1.0);
            f
        }
        4 => {
            let f =
                5.3578547 * x[2] * x[2] + 0.8356891 * x[0] * x[4] + 37.293239 * x[0] - 40792.141;
            let u = 85.334407 + 0.0056858 * x[1] * x[4] + 0.0006262 * x[0] * x[3]
                - 0.0022053 * x[2] * x[4];
            let w = 80.51249
                + 0.0071317 * x[1] * x[4]
                + 0.0029955 * x[0] * x[1]
                + 0.0021813 * x[2] * x[2];
            let y = 9.300961
                + 0.0047026 * x[2] * x[4]
                + 0.0012547 * x[0] * x[2]
                + 0.0019085 * x[2] * x[3];
            v.g(u - 92.0);
            v.g(-u);
            v.g(w - 110.0);
            v.g(-w + 90.0);
            v.g(y - 25.0);
            v.g(-y + 20.0);
            f
        }
        5 => {
            let f =
                3.0 * x[0] + 0.000001 * x[0].powi(3) + 2.0 * x[1] + (0.000002 / 3.0) * x[1].powi(3);
            v.g(-x[3] + x[2] - 0.55);
            v.g(-x[2] + x[3] - 0.55);
            v.h(1000.0 * (-x[2] - 0.25).sin() + 1000.0 * (-x[3] - 0.25).sin() + 894.8 - x[0]);
            v.h(1000.0 * (x[2] - 0.25).sin() + 1000.0 * (x[2] - x[3] - 0.25).sin() + 894.8 - x[1]);
            v.h(1000.0 * (x[3] - 0.25).sin() + 1000.0 * (x[3] - x[2] - 0.25).sin() + 1294.8);
            f
        }
        6 => {
            v.g(-(x[0] - 5.0).powi(2) - (x[1] - 5.0).powi(2) + 100.0);
            v.g((x[0] - 6.0).powi(2) + (x[1] - 5.0).powi(2) - 82.81);
            (x[0] - 10.0).powi(3) + (x[1] - 20.0).powi(3)
        }
        7 => {
            let f = x[0] * x[0] + x[1] * x[1] + x[0] * x[1] - 14.0 * x[0] - 16.0 * x[1]
                + (x[2] - 10.0).powi(2)
                + 4.0 * (x[3] - 5.0).powi(2)
                + (x[4] - 3.0).powi(2)
                + 2.0 * (x[5] - 1.0).powi(2)
                + 5.0 * x[6] * x[6]
                + 7.0 * (x[7] - 11.0).powi(2)
                + 2.0 * (x[8] - 10.0).powi(2)
                + (x[9] - 7.0).powi(2)
                + 45.0;
            v.g(-105.0 + 4.0 * x[0] + 5.0 * x[1] - 3.0 * x[6] + 9.0 * x[7]);
            v.g(10.0 * x[0] - 8.0 * x[1] - 17.0 * x[6] + 2.0 * x[7]);
            v.g(-8.0 * x[0] + 2.0 * x[1] + 5.0 * x[8] - 2.0 * x[9] - 12.0);
            v.g(
                3.0 * (x[0] - 2.0).powi(2) + 4.0 * (x[1] - 3.0).powi(2) + 2.0 * x[2] * x[2]
                    - 7.0 * x[3]
                    - 120.0,
            );
            v.g(5.0 * x[0] * x[0] + 8.0 * x[1] + (x[2] - 6.0).powi(2) - 2.0 * x[3] - 40.0);
            v.g(
                x[0] * x[0] + 2.0 * (x[1] - 2.0).powi(2) - 2.0 * x[0] * x[1] + 14.0 * x[4]
                    - 6.0 * x[5],
            );
            v.g(
                0.5 * (x[0] - 8.0).powi(2) + 2.0 * (x[1] - 4.0).powi(2) + 3.0 * x[4] * x[4]
                    - x[5]
                    - 30.0,
            );
            v.g(-3.0 * x[0] + 6.0 * x[1] + 12.0 * (x[8] - 8.0).powi(2) - 7.0 * x[9]);
            f
        }
        8 => {
            v.g(x[0] * x[0] - x[1] + 1.0);
            v.g(1.0 - x[0] + (x[1] - 4.0).powi(2));
            -(2.0 * PI * x[0]).sin().powi(3) * (2.0 * PI * x[1]).sin()
                / (x[0].powi(3) * (x[0] + x[1]))
        }
        9 => {
            let f = (x[0] - 10.0).powi(2)
                + 5.0 * (x[1] - 12.0).powi(2)
                + x[2].powi(4)
                + 3.0 * (x[3] - 11.0).powi(2)
                + 10.0 * x[4].powi(6)
                + 7.0 * x[5] * x[5]
                + x[6].powi(4)
                - 4.0 * x[5] * x[6]
                - 10.0 * x[5]
                - 8.0 * x[6];
            v.g(-127.0
                + 2.0 * x[0] * x[0]
                + 3.0 * x[1].powi(4)
                + x[2]
                + 4.0 * x[3] * x[3]
                + 5.0 * x[4]);
            v.g(-282.0 + 7.0 * x[0] + 3.0 * x[1] + 10.0 * x[2] * x[2] + x[3] - x[4]);
            v.g(-196.0 + 23.0 * x[0] + x[1] * x[1] + 6.0 * x[5] * x[5] - 8.0 * x[6]);
            v.g(4.0 * x[0] * x[0] + x[1] * x[1] - 3.0 * x[0] * x[1]
                + 2.0 * x[2] * x[2]
                + 5.0 * x[5]
                - 11.0 * x[6]);
            f
        }
        10 => {
            v.g(-1.0 + 0.0025 * (x[3] + x[5]));
            v.g(-1.0 + 0.0025 * (x[4] + x[6] - x[3]));
            v.g(-1.0 + 0.01 * (x[7] - x[4]));
            v.g(-x[0] * x[5] + 833.33252 * x[3] + 100.0 * x[0] - 83333.333);
            v.g(-x[1] * x[6] + 1250.0 * x[4] + x[1] * x[3] - 1250.0 * x[3]);
            v.g(-x[2] * x[7] + 1_250_000.0 + x[2] * x[4] - 2500.0 * x[4]);
            x[0] + x[1] + x[2]
        }
        11 => {
            v.h(x[1] - x[0] * x[0]);
            x[0] * x[0] + (x[1] - 1.0).powi(2)
        }
        12 => {
            // Feasible iff x lies in one of the 9³ spheres: the smallest of the 729 constraints.
            let mut g = f64::INFINITY;
            for p in 1..=9 {
                let a = (x[0] - f64::from(p)).powi(2);
                for q in 1..=9 {
                    let b = (x[1] - f64::from(q)).powi(2);
                    for r in 1..=9 {
                        let c = (x[2] - f64::from(r)).powi(2);
                        g = g.min(a + b + c - 0.0625);
                    }
                }
            }
            v.g(g);
            -(100.0 - (x[0] - 5.0).powi(2) - (x[1] - 5.0).powi(2) - (x[2] - 5.0).powi(2)) / 100.0
        }
        13 => {
            v.h(x.iter().map(|a| a * a).sum::<f64>() - 10.0);
            v.h(x[1] * x[2] - 5.0 * x[3] * x[4]);
            v.h(x[0].powi(3) + x[1].powi(3) + 1.0);
            (x[0] * x[1] * x[2] * x[3] * x[4]).exp()
        }
        14 => {
            const C: [f64; 10] = [
                -6.089, -17.164, -34.054, -5.914, -24.721, -14.986, -24.1, -10.708, -26.662,
                -22.179,
            ];
            let s: f64 = x.iter().sum();
            let f = x.iter().zip(C).map(|(a, c)| a * (c + (a / s).ln())).sum();
            v.h(x[0] + 2.0 * x[1] + 2.0 * x[2] + x[5] + x[9] - 2.0);
            v.h(x[3] + 2.0 * x[4] + x[5] + x[6] - 1.0);
            v.h(x[2] + x[6] + x[7] + 2.0 * x[8] + x[9] - 1.0);
            f
        }
        15 => {
            v.h(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 25.0);
            v.h(8.0 * x[0] + 14.0 * x[1] + 7.0 * x[2] - 56.0);
            1000.0 - x[0] * x[0] - 2.0 * x[1] * x[1] - x[2] * x[2] - x[0] * x[1] - x[0] * x[2]
        }
        16 => g16(x, &mut v),
        17 => {
            let (x1, x2, x3, x4, x5, x6) = (x[0], x[1], x[2], x[3], x[4], x[5]);
            let c = 0.90798 * 1.47588f64.cos();
            let s = 0.90798 * 1.47588f64.sin();
            let aux1 = 300.0 - (x3 * x4 * (1.48477 - x6).cos() - c * x3 * x3) / 131.078;
            let aux2 = -(x3 * x4 * (1.48477 + x6).cos() - c * x4 * x4) / 131.078;
            let aux5 = -(x3 * x4 * (1.48477 + x6).sin() - s * x4 * x4) / 131.078;
            let aux4 = 200.0 - (x3 * x4 * (1.48477 - x6).sin() - s * x3 * x3) / 131.078;
            v.h(aux1 - x1);
            v.h(aux2 - x2);
            v.h(aux5 - x5);
            v.h(aux4);
            let f1 = if x1 < 300.0 { 30.0 * x1 } else { 31.0 * x1 };
            let f2 = if x2 < 100.0 {
                28.0 * x2
            } else if x2 < 200.0 {
                29.0 * x2
            } else {
                30.0 * x2
            };
            f1 + f2
        }
        18 => {
            v.g(-1.0 + x[2] * x[2] + x[3] * x[3]);
            v.g(-1.0 + x[8] * x[8]);
            v.g(-1.0 + x[4] * x[4] + x[5] * x[5]);
            v.g(-1.0 + x[0] * x[0] + (x[1] - x[8]).powi(2));
            v.g(-1.0 + (x[0] - x[4]).powi(2) + (x[1] - x[5]).powi(2));
            v.g(-1.0 + (x[0] - x[6]).powi(2) + (x[1] - x[7]).powi(2));
            v.g(-1.0 + (x[2] - x[4]).powi(2) + (x[3] - x[5]).powi(2));
            v.g(-1.0 + (x[2] - x[6]).powi(2) + (x[3] - x[7]).powi(2));
            v.g(-1.0 + x[6] * x[6] + (x[7] - x[8]).powi(2));
            v.g(-x[0] * x[3] + x[1] * x[2]);
            v.g(-x[2] * x[8]);
            v.g(x[4] * x[8]);
            v.g(-x[4] * x[7] + x[5] * x[6]);
            -0.5 * (x[0] * x[3] - x[1] * x[2] + x[2] * x[8] - x[4] * x[8] + x[4] * x[7]
                - x[5] * x[6])
        }
        19 => {
            const A: [[f64; 5]; 10] = [
                [-16.0, 2.0, 0.0, 1.0, 0.0],
                [0.0, -2.0, 0.0, 0.4, 2.0],
                [-3.5, 0.0, 2.0, 0.0, 0.0],
                [0.0, -2.0, 0.0, -4.0, -1.0],
                [0.0, -9.0, -2.0, 1.0, -2.8],
                [2.0, 0.0, -4.0, 0.0, 0.0],
                [-1.0; 5],
                [-1.0, -2.0, -3.0, -2.0, -1.0],
                [1.0, 2.0, 3.0, 4.0, 5.0],
                [1.0; 5],
            ];
            const B: [f64; 10] = [-40.0, -2.0, -0.25, -4.0, -4.0, -1.0, -40.0, -60.0, 5.0, 1.0];
            const C: [[f64; 5]; 5] = [
                [30.0, -20.0, -10.0, 32.0, -10.0],
                [-20.0, 39.0, -6.0, -31.0, 32.0],
                [-10.0, -6.0, 10.0, -6.0, -10.0],
                [32.0, -31.0, -6.0, 39.0, -20.0],
                [-10.0, 32.0, -10.0, -20.0, 30.0],
            ];
            const D: [f64; 5] = [4.0, 8.0, 10.0, 6.0, 2.0];
            const E: [f64; 5] = [-15.0, -27.0, -36.0, -18.0, -12.0];
            let y = &x[10..15];
            for j in 0..5 {
                let s1: f64 = (0..5).map(|i| C[i][j] * y[i]).sum();
                let s2: f64 = (0..10).map(|i| A[i][j] * x[i]).sum();
                v.g(-2.0 * s1 - 3.0 * D[j] * y[j] * y[j] - E[j] + s2);
            }
            let s1: f64 = (0..10).map(|i| B[i] * x[i]).sum();
            let s2: f64 = (0..5)
                .map(|i| (0..5).map(|j| C[i][j] * y[i] * y[j]).sum::<f64>())
                .sum();
            let s3: f64 = (0..5).map(|i| D[i] * y[i].powi(3)).sum();
            -(s1 - s2 - 2.0 * s3)
        }
        20 => {
            const A: [f64; 12] = [
                0.0693, 0.0577, 0.05, 0.2, 0.26, 0.55, 0.06, 0.1, 0.12, 0.18, 0.1, 0.09,
            ];
            const B: [f64; 12] = [
                44.094, 58.12, 58.12, 137.4, 120.9, 170.9, 62.501, 84.94, 133.425, 82.507, 46.07,
                60.097,
            ];
            const C: [f64; 12] = [
                123.7, 31.7, 45.7, 14.7, 84.7, 27.7, 49.7, 7.1, 2.1, 17.7, 0.85, 0.64,
            ];
            const D: [f64; 12] = [
                31.244, 36.12, 34.784, 92.7, 82.7, 91.6, 56.708, 82.7, 80.8, 64.517, 49.4, 49.1,
            ];
            const E: [f64; 6] = [0.1, 0.3, 0.4, 0.3, 0.6, 0.3];
            let b = |j: usize| B[j % 12];
            let total: f64 = x.iter().sum();
            for j in 0..3 {
                v.g((x[j] + x[j + 12]) / (total + E[j]));
            }
            for j in 3..6 {
                v.g((x[j + 3] + x[j + 15]) / (total + E[j]));
            }
            let s1: f64 = (0..12).map(|j| x[j] / b(j)).sum();
            let s2: f64 = (12..24).map(|j| x[j] / b(j)).sum();
            for i in 0..12 {
                v.h(x[i + 12] / (b(i + 12) * s2) - C[i] * x[i] / (40.0 * b(i) * s1));
            }
            v.h(total - 1.0);
            let s1d: f64 = (0..12).map(|j| x[j] / D[j]).sum();
            v.h(s1d + 0.7302 * 530.0 * (14.7 / 40.0) * s2 - 1.671);
            (0..24).map(|j| A[j % 12] * x[j]).sum()
        }
        21 => {
            v.g(-x[0] + 35.0 * x[1].powf(0.6) + 35.0 * x[2].powf(0.6));
            v.h(
                -300.0 * x[2] + 7500.0 * x[4] - 7500.0 * x[5] - 25.0 * x[3] * x[4]
                    + 25.0 * x[3] * x[5]
                    + x[2] * x[3],
            );
            v.h(100.0 * x[1] + 155.365 * x[3] + 2500.0 * x[6]
                - x[1] * x[3]
                - 25.0 * x[3] * x[6]
                - 15536.5);
            v.h(-x[4] + (-x[3] + 900.0).ln());
            v.h(-x[5] + (x[3] + 300.0).ln());
            v.h(-x[6] + (-2.0 * x[3] + 700.0).ln());
            x[0]
        }
        22 => {
            v.g(-x[0] + x[1].powf(0.6) + x[2].powf(0.6) + x[3].powf(0.6));
            v.h(x[4] - 100_000.0 * x[7] + 1e7);
            v.h(x[5] + 100_000.0 * x[7] - 100_000.0 * x[8]);
            v.h(x[6] + 100_000.0 * x[8] - 5e7);
            v.h(x[4] + 100_000.0 * x[9] - 3.3e7);
            v.h(x[5] + 100_000.0 * x[10] - 4.4e7);
            v.h(x[6] + 100_000.0 * x[11] - 6.6e7);
            v.h(x[4] - 120.0 * x[1] * x[12]);
            v.h(x[5] - 80.0 * x[2] * x[13]);
            v.h(x[6] - 40.0 * x[3] * x[14]);
            v.h(x[7] - x[10] + x[15]);
            v.h(x[8] - x[11] + x[16]);
            v.h(-x[17] + (x[9] - 100.0).ln());
            v.h(-x[18] + (-x[7] + 300.0).ln());
            v.h(-x[19] + x[15].ln());
            v.h(-x[20] + (-x[8] + 400.0).ln());
            v.h(-x[21] + x[16].ln());
            v.h(-x[7] - x[9] + x[12] * x[17] - x[12] * x[18] + 400.0);
            v.h(x[7] - x[8] - x[10] + x[13] * x[19] - x[13] * x[20] + 400.0);
            v.h(x[8] - x[11] - 4.60517 * x[14] + x[14] * x[21] + 100.0);
            x[0]
        }
        23 => {
            v.g(x[8] * x[2] + 0.02 * x[5] - 0.025 * x[4]);
            v.g(x[8] * x[3] + 0.02 * x[6] - 0.015 * x[7]);
            v.h(x[0] + x[1] - x[2] - x[3]);
            v.h(0.03 * x[0] + 0.01 * x[1] - x[8] * (x[2] + x[3]));
            v.h(x[2] + x[5] - x[4]);
            v.h(x[3] + x[6] - x[7]);
            -9.0 * x[4] - 15.0 * x[7] + 6.0 * x[0] + 16.0 * x[1] + 10.0 * (x[5] + x[6])
        }
        24 => {
            v.g(-2.0 * x[0].powi(4) + 8.0 * x[0].powi(3) - 8.0 * x[0] * x[0] + x[1] - 2.0);
            v.g(
                -4.0 * x[0].powi(4) + 32.0 * x[0].powi(3) - 88.0 * x[0] * x[0] + 96.0 * x[0] + x[1]
                    - 36.0,
            );
            -x[0] - x[1]
        }
        _ => unreachable!("problem ids are 1..=24"),
    };
    (f, v.0)
}

fn g16(x: &[f64], v: &mut V<'_>) -> f64 {
    let (x1, x2, x3, x4, x5) = (x[0], x[1], x[2], x[3], x[4]);
    let mut y = [0.0; 17];
    let mut c = [0.0; 17];
    y[0] = x2 + x3 + 41.6;
    c[0] = 0.024 * x4 - 4.62;
    y[1] = 12.5 / c[0] + 12.0;
    c[1] = 0.0003535 * x1 * x1 + 0.5311 * x1 + 0.08705 * y[1] * x1;
    c[2] = 0.052 * x1 + 78.0 + 0.002377 * y[1] * x1;
    y[2] = c[1] / c[2];
    y[3] = 19.0 * y[2];
    c[3] = 0.04782 * (x1 - y[2]) + 0.1956 * (x1 - y[2]).powi(2) / x2 + 0.6376 * y[3] + 1.594 * y[2];
    c[4] = 100.0 * x2;
    c[5] = x1 - y[2] - y[3];
    c[6] = 0.950 - c[3] / c[4];
    y[4] = c[5] * c[6];
    y[5] = x1 - y[4] - y[3] - y[2];
    c[7] = (y[4] + y[3]) * 0.995;
    y[6] = c[7] / y[0];
    y[7] = c[7] / 3798.0;
    c[8] = y[6] - 0.0663 * y[6] / y[7] - 0.3153;
    y[8] = 96.82 / c[8] + 0.321 * y[0];
    y[9] = 1.29 * y[4] + 1.258 * y[3] + 2.29 * y[2] + 1.71 * y[5];
    y[10] = 1.71 * x1 - 0.452 * y[3] + 0.580 * y[2];
    c[9] = 12.3 / 752.3;
    c[10] = 1.75 * y[1] * 0.995 * x1;
    c[11] = 0.995 * y[9] + 1998.0;
    y[11] = c[9] * x1 + c[10] / c[11];
    y[12] = c[11] - 1.75 * y[1];
    y[13] = 3623.0 + 64.4 * x2 + 58.4 * x3 + 146_312.0 / (y[8] + x5);
    c[12] = 0.995 * y[9] + 60.8 * x2 + 48.0 * x4 - 0.1121 * y[13] - 5095.0;
    y[14] = y[12] / c[12];
    y[15] = 148_000.0 - 331_000.0 * y[14] + 40.0 * y[12] - 61.0 * y[14] * y[12];
    c[13] = 2324.0 * y[9] - 28_740_000.0 * y[1];
    y[16] = 14_130_000.0 - 1328.0 * y[9] - 531.0 * y[10] + c[13] / c[11];
    c[14] = y[12] / y[14] - y[12] / 0.52;
    c[15] = 1.104 - 0.72 * y[14];
    c[16] = y[8] + x5;
    v.g(0.28 / 0.72 * y[4] - y[3]);
    v.g(x3 - 1.5 * x2);
    v.g(3496.0 * y[1] / c[11] - 21.0);
    v.g(110.6 + y[0] - 62_212.0 / c[16]);
    const LIMITS: [(f64, f64); 17] = [
        (213.1, 405.23),
        (17.505, 1053.6667),
        (11.275, 35.03),
        (214.228, 665.585),
        (7.458, 584.463),
        (0.961, 265.916),
        (1.612, 7.046),
        (0.146, 0.222),
        (107.99, 273.366),
        (922.693, 1286.105),
        (926.832, 1444.046),
        (18.766, 537.141),
        (1072.163, 3247.039),
        (8961.448, 26844.086),
        (0.063, 0.386),
        (71084.33, 140_000.0),
        (2_802_713.0, 12_146_108.0),
    ];
    for (yi, (lo, hi)) in y.iter().zip(LIMITS) {
        v.g(lo - yi);
        v.g(yi - hi);
    }
    -(0.000_000_584_3 * y[16]
        - 0.000_117 * y[13]
        - 0.1365
        - 0.000_023_58 * y[12]
        - 0.000_001_502 * y[15]
        - 0.0321 * y[11]
        - 0.004_324 * y[4]
        - 0.0001 * c[14] / c[15]
        - 37.48 * y[1] / c[11])
}

impl Problem for G {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        DIMENSIONS[self.0 - 1]
    }
    fn bounds(&self, j: usize) -> (f64, f64) {
        bounds(self.0, j)
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Infallible> {
        let (objective, violation) = evaluate(self.0, x);
        Ok(Evaluation {
            objective,
            violation,
        })
    }
    fn constraint_values(
        &self,
        x: &[f64],
        out: &mut ConstraintValues,
    ) -> Option<Result<(), Infallible>> {
        constraint_values(self.0, x, out);
        Some(Ok(()))
    }
}

/// Problem g`id` without [`Problem::constraint_values`] (so without the gradient repair).
#[derive(Debug, Clone, Copy)]
pub struct Opaque(pub G);

impl Problem for Opaque {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        self.0.dimension()
    }
    fn bounds(&self, j: usize) -> (f64, f64) {
        self.0.bounds(j)
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Infallible> {
        self.0.evaluate(x)
    }
}
