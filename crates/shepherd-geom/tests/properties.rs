//! Property tests: the spline's defining invariants and the path sampler's guarantees.

use proptest::prelude::*;
use shepherd_geom::{Circle, CubicSpline, PathSampler, Vec2};

/// Strictly increasing knots: a start and positive gaps whose ratios span up to 100:1.
fn knots(n: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Vec<f64>> {
    (-10.0..10.0f64, prop::collection::vec(0.05..5.0f64, n)).prop_map(|(t0, gaps)| {
        let mut t = vec![t0];
        for g in gaps {
            let last = *t.last().unwrap();
            t.push(last + g);
        }
        t
    })
}

/// Knots (n in `sizes`, counting all of them) with values in [-100, 100].
fn data(sizes: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    let gaps = (*sizes.start() - 1)..=(*sizes.end() - 1);
    knots(gaps).prop_flat_map(|t| {
        let n = t.len();
        (Just(t), prop::collection::vec(-100.0..100.0f64, n))
    })
}

/// The left-hand limit at the end of piece `i` of the derivative of order `k`.
fn left_limit(s: &CubicSpline, i: usize, k: usize) -> f64 {
    let c = s.coefs()[i];
    let h = s.breaks()[i + 1] - s.breaks()[i];
    match k {
        0 => ((c[0] * h + c[1]) * h + c[2]) * h + c[3],
        1 => (3.0 * c[0] * h + 2.0 * c[1]) * h + c[2],
        2 => 6.0 * c[0] * h + 2.0 * c[1],
        _ => 6.0 * c[0],
    }
}

/// The right-hand value at the start of piece `i` (s = 0).
fn right_value(s: &CubicSpline, i: usize, k: usize) -> f64 {
    let c = s.coefs()[i];
    match k {
        0 => c[3],
        1 => c[2],
        2 => 2.0 * c[1],
        _ => 6.0 * c[0],
    }
}

fn scale(v: &[f64]) -> f64 {
    v.iter().fold(1.0f64, |m, x| m.max(x.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn passes_through_every_knot((t, y) in data(2..=12)) {
        let s = CubicSpline::new(&t, &y).unwrap();
        let tol = 1e-11 * scale(&y);
        for (&ti, &yi) in t.iter().zip(&y) {
            prop_assert!((s.value(ti) - yi).abs() <= tol, "s({ti}) = {} vs {yi}", s.value(ti));
        }
    }

    #[test]
    fn is_c2_at_interior_knots((t, y) in data(4..=12)) {
        let s = CubicSpline::new(&t, &y).unwrap();
        prop_assert_eq!(s.breaks(), &t[..]);
        let h_min = t.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        for i in 1..t.len() - 1 {
            for k in 0..=2 {
                let (l, r) = (left_limit(&s, i - 1, k), right_value(&s, i, k));
                // Derivative k scales like |y| / h^k; the tolerance follows.
                let tol = 1e-10 * scale(&y) / h_min.powi(k as i32);
                prop_assert!((l - r).abs() <= tol, "knot {i}, order {k}: {l} vs {r}");
            }
        }
    }

    #[test]
    fn not_a_knot_third_derivative_continuous((t, y) in data(4..=12)) {
        let s = CubicSpline::new(&t, &y).unwrap();
        let n = t.len();
        let h_min = t.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        let tol = 1e-9 * scale(&y) / h_min.powi(3);
        for i in [1, n - 2] {
            // The third derivative is constant on each piece: compare mid-piece values.
            let left = s.third_derivative(0.5 * (t[i - 1] + t[i]));
            let right = s.third_derivative(0.5 * (t[i] + t[i + 1]));
            prop_assert!((left - right).abs() <= tol, "knot {i}: {left} vs {right}");
        }
    }

    #[test]
    fn reproduces_cubics(
        t in knots(3..=11),
        c in prop::array::uniform4(-10.0..10.0f64),
        u in prop::collection::vec(-0.2..1.2f64, 8),
    ) {
        let p = |x: f64| ((c[3] * x + c[2]) * x + c[1]) * x + c[0];
        let y: Vec<f64> = t.iter().map(|&x| p(x)).collect();
        let s = CubicSpline::new(&t, &y).unwrap();
        let (a, b) = (t[0], t[t.len() - 1]);
        let mag = 10.0 * (1.0 + a.abs().max(b.abs()) + (b - a)).powi(3);
        for ui in u {
            let x = a + ui * (b - a); // includes some extrapolation
            prop_assert!((s.value(x) - p(x)).abs() <= 1e-11 * mag, "x = {x}");
        }
    }

    #[test]
    fn three_knots_reproduce_parabolas(
        t in knots(2..=2),
        c in prop::array::uniform3(-10.0..10.0f64),
        u in prop::collection::vec(-0.2..1.2f64, 8),
    ) {
        let p = |x: f64| (c[2] * x + c[1]) * x + c[0];
        let y: Vec<f64> = t.iter().map(|&x| p(x)).collect();
        let s = CubicSpline::new(&t, &y).unwrap();
        prop_assert_eq!(s.coefs().len(), 1);
        let (a, b) = (t[0], t[2]);
        let mag = 10.0 * (1.0 + a.abs().max(b.abs()) + (b - a)).powi(2);
        for ui in u {
            let x = a + ui * (b - a);
            prop_assert!((s.value(x) - p(x)).abs() <= 1e-11 * mag, "x = {x}");
        }
    }

    #[test]
    fn two_knots_reproduce_lines(t in knots(1..=1), c in prop::array::uniform2(-10.0..10.0f64), x in -30.0..30.0f64) {
        let y = [c[0] + c[1] * t[0], c[0] + c[1] * t[1]];
        let s = CubicSpline::new(&t, &y).unwrap();
        let mag = 10.0 * (1.0 + t[1].abs().max(x.abs()));
        prop_assert!((s.value(x) - (c[0] + c[1] * x)).abs() <= 1e-12 * mag);
    }

    #[test]
    fn arbitrary_input_is_an_error_not_a_panic(
        t in prop::collection::vec(prop::num::f64::ANY, 0..8),
        y in prop::collection::vec(prop::num::f64::ANY, 0..8),
        x in prop::num::f64::ANY,
    ) {
        let valid = t.len() == y.len()
            && t.len() >= 2
            && t.iter().chain(&y).all(|v| v.is_finite())
            && t.windows(2).all(|w| w[0] < w[1]);
        match CubicSpline::new(&t, &y) {
            Ok(s) => {
                prop_assert!(valid);
                // Evaluating anywhere, NaN included, must not panic.
                let _ = (s.value(x), s.first_derivative(x), s.second_derivative(x), s.third_derivative(x));
                prop_assert!(s.coefs().iter().flatten().all(|c| c.is_finite()));
            }
            Err(e) => {
                // Invalid input is always rejected; valid input only when the coefficients
                // overflow (huge values over tiny gaps).
                prop_assert!(!valid || e.to_string().contains("not finite"), "{e}");
            }
        }
    }

    #[test]
    fn unsorted_knots_are_rejected((t, y) in data(2..=8), i in any::<prop::sample::Index>()) {
        let mut t = t;
        let k = i.index(t.len() - 1);
        t.swap(k, k + 1);
        prop_assert!(CubicSpline::new(&t, &y).is_err());
        t[k + 1] = t[k];
        prop_assert!(CubicSpline::new(&t, &y).is_err());
    }

    #[test]
    fn path_ends_are_exact(
        d in 0usize..8,
        p in 2usize..150,
        pts in prop::collection::vec((-1e3..1e3f64, -1e3..1e3f64), 10),
        neg_zero in any::<bool>(),
    ) {
        let sampler = PathSampler::with_samples(d, p).unwrap();
        let mut start = Vec2::new(pts[8].0, pts[8].1);
        if neg_zero {
            start = Vec2::new(-0.0, -0.0);
        }
        let target = Vec2::new(pts[9].0, pts[9].1);
        let w: Vec<Vec2> = pts[..d].iter().map(|&(x, y)| Vec2::new(x, y)).collect();
        let flat: Vec<f64> = pts[..d].iter().flat_map(|&(x, y)| [x, y]).collect();
        let mut a = vec![Vec2::ZERO; p];
        let mut b = vec![Vec2::ZERO; p];
        sampler.sample_into(start, &w, target, &mut a).unwrap();
        sampler.sample_flat_into(start, &flat, target, &mut b).unwrap();
        for out in [&a, &b] {
            prop_assert_eq!(out[0].x.to_bits(), start.x.to_bits());
            prop_assert_eq!(out[0].y.to_bits(), start.y.to_bits());
            prop_assert_eq!(out[p - 1].x.to_bits(), target.x.to_bits());
            prop_assert_eq!(out[p - 1].y.to_bits(), target.y.to_bits());
        }
        // The two input layouts give the same path, bit for bit.
        for (u, v) in a.iter().zip(&b) {
            prop_assert_eq!((u.x.to_bits(), u.y.to_bits()), (v.x.to_bits(), v.y.to_bits()));
        }
    }

    /// A strided sampler's samples are the full path's samples at those indices, bit for bit
    /// (what lets a planner reject a trial from a subset), ends included (−0.0 too), for the
    /// unrolled (`D + 2 ≤ 12`) and the generic row lengths.
    #[test]
    fn strided_samples_are_the_full_samples_bit_for_bit(
        d in 0usize..14,
        p in 2usize..150,
        stride in 0usize..40,
        pts in prop::collection::vec((-1e3..1e3f64, -1e3..1e3f64), 16),
        neg_zero in any::<bool>(),
    ) {
        let sampler = PathSampler::with_samples(d, p).unwrap();
        let mut start = Vec2::new(pts[14].0, pts[14].1);
        if neg_zero {
            start = Vec2::new(-0.0, -0.0);
        }
        let target = Vec2::new(pts[15].0, pts[15].1);
        let flat: Vec<f64> = pts[..d].iter().flat_map(|&(x, y)| [x, y]).collect();
        let mut full = vec![Vec2::ZERO; p];
        sampler.sample_flat_into(start, &flat, target, &mut full).unwrap();
        let coarse = sampler.strided(stride);
        let mut idx: Vec<usize> = (0..p).step_by(stride.max(1)).collect();
        if *idx.last().unwrap() != p - 1 {
            idx.push(p - 1);
        }
        prop_assert_eq!(coarse.samples(), idx.len());
        prop_assert_eq!(coarse.waypoints(), d);
        let mut sub = vec![Vec2::ZERO; idx.len()];
        coarse.sample_flat_into(start, &flat, target, &mut sub).unwrap();
        for (k, &i) in idx.iter().enumerate() {
            prop_assert_eq!(coarse.params()[k].to_bits(), sampler.params()[i].to_bits());
            prop_assert_eq!(
                (sub[k].x.to_bits(), sub[k].y.to_bits()),
                (full[i].x.to_bits(), full[i].y.to_bits()),
                "sample {}", i
            );
        }
    }

    #[test]
    fn weight_matrix_equals_general_spline(
        d in 0usize..12,
        p in 2usize..200,
        pts in prop::collection::vec((-1e3..1e3f64, -1e3..1e3f64), 14),
    ) {
        let sampler = PathSampler::with_samples(d, p).unwrap();
        let start = Vec2::new(pts[12].0, pts[12].1);
        let target = Vec2::new(pts[13].0, pts[13].1);
        let w: Vec<Vec2> = pts[..d].iter().map(|&(x, y)| Vec2::new(x, y)).collect();
        let fast = sampler.sample(start, &w, target).unwrap();
        let slow = sampler.sample_reference(start, &w, target).unwrap();
        let mag = pts.iter().fold(1.0f64, |m, &(x, y)| m.max(x.abs()).max(y.abs()));
        for (k, (f, s)) in fast.iter().zip(&slow).enumerate() {
            prop_assert!((f.x - s.x).abs() <= 1e-12 * mag, "x[{k}]: {} vs {}", f.x, s.x);
            prop_assert!((f.y - s.y).abs() <= 1e-12 * mag, "y[{k}]: {} vs {}", f.y, s.y);
        }
    }

    #[test]
    fn sampler_rejects_bad_input_without_panicking(
        d in 0usize..6,
        p in 0usize..8,
        wlen in 0usize..8,
        olen in 0usize..10,
        vals in prop::collection::vec(prop::num::f64::ANY, 20),
    ) {
        let Ok(sampler) = PathSampler::with_samples(d, p) else {
            prop_assert!(p < 2);
            return Ok(());
        };
        let start = Vec2::new(vals[0], vals[1]);
        let target = Vec2::new(vals[2], vals[3]);
        let flat = &vals[4..4 + wlen.min(16)];
        let w: Vec<Vec2> = flat.chunks_exact(2).map(|c| Vec2::new(c[0], c[1])).collect();
        let mut out = vec![Vec2::ZERO; olen];
        let finite = vals[..4].iter().chain(flat).all(|v| v.is_finite());
        let r = sampler.sample_flat_into(start, flat, target, &mut out);
        prop_assert_eq!(r.is_ok(), flat.len() == 2 * d && olen == p && finite);
        let finite_w = vals[..4].iter().all(|v| v.is_finite()) && w.iter().all(|v| v.is_finite());
        let r = sampler.sample_into(start, &w, target, &mut out);
        prop_assert_eq!(r.is_ok(), w.len() == d && olen == p && finite_w);
    }

    #[test]
    fn first_hit_agrees_with_intersects(
        c in (-5.0..5.0f64, -5.0..5.0f64, 0.1..3.0f64),
        a in (-10.0..10.0f64, -10.0..10.0f64),
        b in (-10.0..10.0f64, -10.0..10.0f64),
    ) {
        let circle = Circle::new(Vec2::new(c.0, c.1), c.2);
        let (a, b) = (Vec2::new(a.0, a.1), Vec2::new(b.0, b.1));
        let dist = shepherd_geom::point_segment_distance(circle.center, a, b);
        prop_assume!((dist - circle.radius).abs() > 1e-9);
        prop_assert_eq!(circle.intersects_segment(a, b), circle.first_hit(a, b).is_some());
        if let Some(u) = circle.first_hit(a, b) {
            prop_assert!((0.0..=1.0).contains(&u));
            let p = a + u * (b - a);
            if u > 0.0 {
                // Entry point: on the boundary, and nothing earlier is inside.
                prop_assert!(circle.signed_distance(p).abs() <= 1e-9);
                let before = a + (u * 0.999) * (b - a);
                prop_assert!(circle.signed_distance(before) > -1e-9);
            } else {
                prop_assert!(circle.signed_distance(a) <= 0.0);
            }
        }
    }
}

#[test]
fn absurd_sampler_sizes_are_errors() {
    assert!(PathSampler::with_samples(usize::MAX, 100).is_err());
    assert!(PathSampler::with_samples(usize::MAX - 1, 100).is_err());
    assert!(PathSampler::with_samples(3, usize::MAX).is_err());
    assert!(PathSampler::with_samples(3, 1).is_err());
    assert!(PathSampler::with_samples(3, 0).is_err());
    assert!(PathSampler::with_samples(0, 2).is_ok());
}
