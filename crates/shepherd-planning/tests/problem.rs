//! The path problem: layout, objective, violation (against a brute-force evaluation), errors.

use proptest::prelude::*;
use shepherd_de::{feasibility_cmp, Evaluation, Problem};
use shepherd_geom::math::Vec2;
use shepherd_geom::{polyline_length, Circle};
use shepherd_planning::{
    ClearanceCheck, FieldBounds, InitialPaths, PathConfig, PathProblem, ProblemError,
};
use std::cmp::Ordering;

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

const FIELD: FieldBounds = FieldBounds::square(100.0);

/// The formula of the documentation, with no grid and no floor: each sample's terms weighted by
/// half the polyline segments beside it.
fn brute_violation(samples: &[Vec2], circles: &[Circle], offset: f64) -> f64 {
    let n = samples.len();
    samples
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let before = if i > 0 {
                p.distance(samples[i - 1])
            } else {
                0.0
            };
            let after = if i + 1 < n {
                p.distance(samples[i + 1])
            } else {
                0.0
            };
            let terms: f64 = circles
                .iter()
                .map(|c| (1.0 - (p.distance(c.center) - offset) / c.radius).max(0.0))
                .sum();
            terms * 0.5 * (before + after)
        })
        .sum()
}

fn clears_all(samples: &[Vec2], circles: &[Circle], offset: f64) -> bool {
    samples.iter().all(|p| {
        circles
            .iter()
            .all(|c| p.distance_squared(c.center) >= (c.radius + offset) * (c.radius + offset))
    })
}

#[test]
fn layout_and_bounds() {
    let field = FieldBounds::new(v(-10.0, 5.0), v(30.0, 50.0));
    let p = PathProblem::new(
        v(0.0, 10.0),
        v(20.0, 40.0),
        &[],
        0.0,
        field,
        PathConfig::default(),
    )
    .unwrap();
    assert_eq!(p.dimension(), 6);
    for j in 0..6 {
        let expected = if j % 2 == 0 {
            (-10.0, 30.0)
        } else {
            (5.0, 50.0)
        };
        assert_eq!(p.bounds(j), expected);
    }
}

#[test]
fn collinear_waypoints_give_the_straight_length() {
    let p = PathProblem::new(
        v(10.0, 10.0),
        v(70.0, 90.0),
        &[],
        0.0,
        FIELD,
        PathConfig::default(),
    )
    .unwrap();
    // Equally spaced on the segment: the splines are linear.
    let x = [25.0, 30.0, 40.0, 50.0, 55.0, 70.0];
    let e = p.evaluate(&x).unwrap();
    assert!((e.objective - 100.0).abs() < 1e-9, "{}", e.objective);
    assert_eq!(e.violation.to_bits(), 0f64.to_bits());
}

#[test]
fn stage1_and_stage2_violation_by_hand() {
    // Straight path along y = 50 through x = 0..100 (P = 101 samples at x = 0, 1, …, 100).
    let cfg = PathConfig {
        waypoints: 3,
        samples: 101,
        ..PathConfig::default()
    };
    let x = [25.0, 50.0, 50.0, 50.0, 75.0, 50.0];
    let c = Circle::new(v(50.0, 53.0), 5.0);
    // Stage 1: samples within 5 of (50, 53): |x − 50| < 4, each contributes 1 − d/5.
    let p1 = PathProblem::new(v(0.0, 50.0), v(100.0, 50.0), &[c], 0.0, FIELD, cfg).unwrap();
    let expected: f64 = (-3..=3)
        .map(|k: i32| 1.0 - ((k * k + 9) as f64).sqrt() / 5.0)
        .sum();
    assert!((p1.evaluate(&x).unwrap().violation - expected).abs() < 1e-12);
    // Stage 2 with R = 4: positive for d < 9, also where the sample is outside the obstacle.
    let p2 = PathProblem::stage2(v(0.0, 50.0), v(100.0, 50.0), &[c], 4.0, FIELD, cfg).unwrap();
    let expected: f64 = (-8..=8)
        .map(|k: i32| (1.0 - (((k * k + 9) as f64).sqrt() - 4.0) / 5.0).max(0.0))
        .sum();
    let got = p2.evaluate(&x).unwrap().violation;
    assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
    // Far enough (d ≥ r + R everywhere): exactly 0.
    let far = Circle::new(v(50.0, 60.0), 5.0);
    let p3 = PathProblem::stage2(v(0.0, 50.0), v(100.0, 50.0), &[far], 5.0, FIELD, cfg).unwrap();
    assert_eq!(p3.evaluate(&x).unwrap().violation.to_bits(), 0f64.to_bits());
    let p4 = PathProblem::stage2(v(0.0, 50.0), v(100.0, 50.0), &[far], 5.01, FIELD, cfg).unwrap();
    assert!(p4.evaluate(&x).unwrap().violation > 0.0);
}

#[test]
fn stage1_counts_sheep_and_obstacles() {
    let sheep = [v(50.0, 40.0), v(50.0, 60.0)];
    let obstacles = [Circle::new(v(20.0, 50.0), 2.0)];
    let p = PathProblem::stage1(
        v(0.0, 50.0),
        v(100.0, 50.0),
        &sheep,
        15.0,
        &obstacles,
        FIELD,
        PathConfig::default(),
    )
    .unwrap();
    assert_eq!(p.circles().len(), 3);
    assert_eq!(p.circles()[0], Circle::new(v(50.0, 40.0), 15.0));
    assert_eq!(p.offset().to_bits(), 0f64.to_bits());
    let x = [25.0, 50.0, 50.0, 50.0, 75.0, 50.0];
    let s = p.sample(&x).unwrap();
    let e = p.evaluate(&x).unwrap();
    assert!((e.violation - brute_violation(&s, p.circles(), 0.0)).abs() < 1e-9);
    assert!(e.violation > 0.0);
}

#[test]
fn construction_errors() {
    let ok = PathConfig::default();
    let shape = |waypoints, samples| PathConfig {
        waypoints,
        samples,
        ..ok
    };
    let s = v(1.0, 1.0);
    let t = v(90.0, 90.0);
    let bad_bounds = FieldBounds::new(v(0.0, 0.0), v(0.0, 10.0));
    let message = |r: Result<PathProblem, ProblemError>| r.unwrap_err().to_string();
    assert_eq!(
        message(PathProblem::new(s, t, &[], 0.0, bad_bounds, ok)),
        "the field bounds must be finite with min < max"
    );
    let e = PathProblem::new(v(f64::NAN, 1.0), t, &[], 0.0, FIELD, ok).unwrap_err();
    assert_eq!(e.endpoint(), Some("start"));
    assert_eq!(
        e.to_string(),
        "the start must be finite and inside the field"
    );
    let e = PathProblem::new(s, v(101.0, 5.0), &[], 0.0, FIELD, ok).unwrap_err();
    assert_eq!(e.endpoint(), Some("target"));
    assert_eq!(
        message(PathProblem::new(s, t, &[], 0.0, FIELD, shape(0, 100))),
        "at least one way-point is needed"
    );
    let e = PathProblem::new(s, t, &[], 0.0, FIELD, shape(3, 1)).unwrap_err();
    assert_eq!(e.samples(), Some(1));
    let e = PathProblem::new(s, t, &[], 0.0, FIELD, shape(3, 100_000)).unwrap_err();
    assert_eq!(e.samples(), Some(100_000));
    let zero = Circle::new(v(5.0, 5.0), 0.0);
    let nan = Circle::new(v(f64::NAN, 5.0), 1.0);
    let e =
        PathProblem::new(s, t, &[Circle::new(v(5.0, 5.0), 1.0), zero], 0.0, FIELD, ok).unwrap_err();
    assert_eq!(e.circle(), Some(1));
    assert_eq!(
        e.to_string(),
        "circle 1 must have a finite centre and a finite positive radius"
    );
    let e = PathProblem::new(s, t, &[nan], 0.0, FIELD, ok).unwrap_err();
    assert_eq!(e.circle(), Some(0));
    for r in [-1.0, f64::NAN] {
        assert_eq!(
            message(PathProblem::stage2(s, t, &[], r, FIELD, ok)),
            "the flock radius must be finite and >= 0"
        );
    }
    // Evaluation errors: wrong length, NaN.
    let p = PathProblem::new(s, t, &[], 0.0, FIELD, ok).unwrap();
    assert!(p.evaluate(&[1.0; 5]).is_err());
    assert!(p.evaluate(&[1.0, 2.0, 3.0, f64::NAN, 5.0, 6.0]).is_err());
}

#[test]
fn problem_is_sync() {
    fn assert_sync<T: Sync + Send>() {}
    assert_sync::<PathProblem>();
}

fn arb_circles() -> impl Strategy<Value = Vec<Circle>> {
    prop::collection::vec((-10.0..110.0f64, -10.0..110.0f64, 0.5..40.0f64), 0..30).prop_map(|v| {
        v.into_iter()
            .map(|(x, y, r)| Circle::new(Vec2::new(x, y), r))
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// ψ equals the brute-force formula (the grid culls nothing that matters); ψ = 0 exactly
    /// when every sample clears every circle by the offset; length = polyline length ≥ straight.
    #[test]
    fn violation_and_length_match_brute_force(
        circles in arb_circles(),
        offset in prop_oneof![Just(0.0), 0.0..20.0f64],
        s in (0.0..100.0f64, 0.0..100.0f64),
        t in (0.0..100.0f64, 0.0..100.0f64),
        x in prop::collection::vec(0.0..100.0f64, 6),
        samples in prop_oneof![Just(100usize), 2usize..300],
    ) {
        let (s, t) = (v(s.0, s.1), v(t.0, t.1));
        let p = PathProblem::new(s, t, &circles, offset, FIELD, PathConfig { waypoints: 3, samples, ..PathConfig::default() }).unwrap();
        let e = p.evaluate(&x).unwrap();
        let pts = p.sample(&x).unwrap();
        let brute = brute_violation(&pts, &circles, offset);
        prop_assert!((e.violation - brute).abs() <= 1e-9 * brute.max(1.0), "{} vs {}", e.violation, brute);
        prop_assert_eq!(e.violation == 0.0, clears_all(&pts, &circles, offset));
        prop_assert_eq!(e.objective.to_bits(), polyline_length(&pts).to_bits());
        prop_assert!(e.objective >= s.distance(t) - 1e-9);
    }

    /// `evaluate_against` is exact, or answers a trial that loses to the incumbent with an
    /// evaluation that loses too (the contract of `shepherd_de::Problem::evaluate_against`).
    #[test]
    fn evaluate_against_is_exact_unless_the_trial_loses(
        circles in arb_circles(),
        offset in prop_oneof![Just(0.0), 0.0..20.0f64],
        x in prop::collection::vec(0.0..100.0f64, 6),
        objective in prop_oneof![Just(f64::NAN), 50.0..400.0f64],
        violation in prop_oneof![Just(0.0), Just(-1.0), Just(f64::NAN), 0.0..5.0f64, 0.0..1e-3f64],
    ) {
        let p = PathProblem::new(v(5.0, 5.0), v(95.0, 90.0), &circles, offset, FIELD, PathConfig::default()).unwrap();
        let incumbent = Evaluation { objective, violation };
        let exact = p.evaluate(&x).unwrap();
        let answer = p.evaluate_against(&x, &incumbent).unwrap();
        let same = answer.objective.to_bits() == exact.objective.to_bits()
            && answer.violation.to_bits() == exact.violation.to_bits();
        if !same {
            prop_assert_eq!(feasibility_cmp(&exact, &incumbent), Ordering::Greater);
            prop_assert_eq!(feasibility_cmp(&answer, &incumbent), Ordering::Greater);
        }
    }

    /// Against a feasible incumbent whose length is the trial's own or within a few ulp of it
    /// (where the coarse and partial-length cuts must not misjudge), and against stage-1 /
    /// stage-2 sized scenes, under both clearance checks: exact, or a loser answered by a
    /// loser.
    #[test]
    fn evaluate_against_a_feasible_incumbent_of_about_the_same_length(
        circles in arb_circles(),
        offset in prop_oneof![Just(0.0), 0.0..20.0f64],
        x in prop::collection::vec(0.0..100.0f64, 6),
        ulps in -4i64..=4,
        samples in prop_oneof![Just(100usize), 2usize..300, 2usize..8],
        check in prop_oneof![Just(ClearanceCheck::Samples), Just(ClearanceCheck::Segments)],
    ) {
        // With few samples, a path clear at its samples often cuts a circle between them: the
        // segments check must then not take the samples-only cuts.
        let config = PathConfig { waypoints: 3, samples, check, ..PathConfig::default() };
        let p = PathProblem::new(v(5.0, 5.0), v(95.0, 90.0), &circles, offset, FIELD, config).unwrap();
        let exact = p.evaluate(&x).unwrap();
        let objective = f64::from_bits((exact.objective.to_bits() as i64 + ulps) as u64);
        let incumbent = Evaluation { objective, violation: 0.0 };
        let answer = p.evaluate_against(&x, &incumbent).unwrap();
        let wins = feasibility_cmp(&exact, &incumbent) != Ordering::Greater;
        prop_assert_eq!(wins, exact.violation == 0.0 && ulps >= 0);
        if wins {
            prop_assert_eq!(answer.objective.to_bits(), exact.objective.to_bits());
            prop_assert_eq!(answer.violation.to_bits(), exact.violation.to_bits());
        } else {
            prop_assert_eq!(feasibility_cmp(&answer, &incumbent), Ordering::Greater);
        }
    }

    /// Samples right on, just inside and just outside a circle's reach.
    #[test]
    fn violation_zero_iff_clear_at_the_boundary(
        cx in 20.0..80.0f64, r in 1.0..10.0f64, offset in 0.0..10.0f64, eps in -1e-6..1e-6f64,
    ) {
        // Straight path y = 50 from x = 0 to 100; the circle's reach ends at y = 50 + eps.
        let reach = r + offset;
        let c = Circle::new(v(cx, 50.0 + eps - reach), r);
        let p = PathProblem::new(v(0.0, 50.0), v(100.0, 50.0), &[c], offset, FIELD, PathConfig::default()).unwrap();
        let x = [25.0, 50.0, 50.0, 50.0, 75.0, 50.0];
        let e = p.evaluate(&x).unwrap();
        let pts = p.sample(&x).unwrap();
        prop_assert_eq!(e.violation == 0.0, clears_all(&pts, &[c], offset));
    }
}

#[test]
fn initial_paths_reach_the_de_as_guesses() {
    let (s, t) = (v(10.0, 10.0), v(90.0, 70.0));
    let uniform = PathConfig {
        initial: InitialPaths::Uniform,
        ..PathConfig::default()
    };
    let p = PathProblem::new(s, t, &[], 0.0, FIELD, uniform).unwrap();
    assert!(!p.initial_guess(0, &mut [0.0; 6]));
    let p = PathProblem::new(s, t, &[], 0.0, FIELD, PathConfig::default()).unwrap();
    let mut x = [0.0; 6];
    assert!(p.initial_guess(0, &mut x));
    // Exact: the way-points are start + (target − start)·i/4 in binary-exact arithmetic.
    assert_eq!(x.to_vec(), vec![30.0, 25.0, 50.0, 40.0, 70.0, 55.0]);
    assert!(p.initial_guess(4, &mut x));
    assert!(!p.initial_guess(5, &mut x));
}

proptest! {
    /// The straight guess is the straight segment (length = distance), and every bend is a
    /// longer path, whatever the endpoints and `D`.
    #[test]
    fn straight_guess_has_the_straight_length_and_bends_are_longer(
        sx in 0.0..100.0f64, sy in 0.0..100.0f64, tx in 0.0..100.0f64, ty in 0.0..100.0f64,
        d in 1usize..6,
    ) {
        let (s, t) = (v(sx, sy), v(tx, ty));
        prop_assume!(s.distance(t) > 1.0);
        let cfg = PathConfig { waypoints: d, ..PathConfig::default() };
        let p = PathProblem::new(s, t, &[], 0.0, FieldBounds::square(1000.0), cfg).unwrap();
        let mut x = vec![0.0; 2 * d];
        prop_assert!(p.initial_guess(0, &mut x));
        let straight = p.evaluate(&x).unwrap().objective;
        prop_assert!((straight - s.distance(t)).abs() <= 1e-9 * s.distance(t));
        for k in 1..5 {
            prop_assert!(p.initial_guess(k, &mut x));
            prop_assert!(p.evaluate(&x).unwrap().objective > straight);
        }
    }
}

/// A straight path along y = 50 from x = 0 to 100 sampled every 10 (P = 11).
fn coarse_line(check: ClearanceCheck, circles: &[Circle], offset: f64) -> (PathProblem, [f64; 6]) {
    let cfg = PathConfig {
        waypoints: 3,
        samples: 11,
        check,
        ..PathConfig::default()
    };
    let p = PathProblem::new(v(0.0, 50.0), v(100.0, 50.0), circles, offset, FIELD, cfg).unwrap();
    (p, [25.0, 50.0, 50.0, 50.0, 75.0, 50.0])
}

#[test]
fn the_segment_check_finds_a_circle_cut_between_two_samples() {
    // A circle of radius 1 centred 0.4 above the line half-way between the samples at x = 50
    // and 60: both samples are ≈ 5 away, the segment between them passes 0.4 from the centre.
    let c = [Circle::new(v(55.0, 50.4), 1.0)];
    let (samples, x) = coarse_line(ClearanceCheck::Samples, &c, 0.0);
    assert_eq!(
        samples.evaluate(&x).unwrap().violation.to_bits(),
        0f64.to_bits()
    );
    let (segments, x) = coarse_line(ClearanceCheck::Segments, &c, 0.0);
    // One segment of length 10 with the term (r − d)/r = 0.6.
    let got = segments.evaluate(&x).unwrap().violation;
    assert!((got - 6.0).abs() < 1e-9, "{got}");
    assert!((segments.violation_of(&segments.sample(&x).unwrap()) - 6.0).abs() < 1e-9);
    // With the flock radius as offset (stage 2): the reach is r + R.
    let (stage2, x) = coarse_line(
        ClearanceCheck::Segments,
        &[Circle::new(v(55.0, 52.0), 1.0)],
        2.5,
    );
    let got = stage2.evaluate(&x).unwrap().violation;
    assert!((got - 10.0 * 1.5).abs() < 1e-9, "{got}");
    // Clear of the segments: exactly 0.
    let (clear, x) = coarse_line(
        ClearanceCheck::Segments,
        &[Circle::new(v(55.0, 52.0), 1.0)],
        1.0,
    );
    assert_eq!(
        clear.evaluate(&x).unwrap().violation.to_bits(),
        0f64.to_bits()
    );
}

proptest! {
    #[test]
    fn a_path_feasible_along_its_segments_is_feasible_at_its_samples(
        x in prop::collection::vec(0.0f64..100.0, 6),
        circles in prop::collection::vec((5.0f64..95.0, 5.0f64..95.0, 0.5f64..15.0), 1..8),
        offset in 0.0f64..5.0,
    ) {
        let circles: Vec<Circle> = circles.into_iter().map(|(a, b, r)| Circle::new(v(a, b), r)).collect();
        let cfg = |check| PathConfig { check, ..PathConfig::default() };
        let (s, t) = (v(1.0, 1.0), v(99.0, 99.0));
        let seg = PathProblem::new(s, t, &circles, offset, FIELD, cfg(ClearanceCheck::Segments)).unwrap();
        let smp = PathProblem::new(s, t, &circles, offset, FIELD, cfg(ClearanceCheck::Samples)).unwrap();
        let (a, b) = (seg.evaluate(&x).unwrap(), smp.evaluate(&x).unwrap());
        prop_assert_eq!(a.objective.to_bits(), b.objective.to_bits());
        prop_assert!(a.violation >= 0.0);
        if a.violation == 0.0 {
            prop_assert_eq!(b.violation.to_bits(), 0f64.to_bits());
        }
        if b.violation > 0.0 {
            prop_assert!(a.violation > 0.0);
        }
        // Every segment kept its clearance, exactly as the documentation says.
        let pts = seg.sample(&x).unwrap();
        let clear = pts.windows(2).all(|w| circles.iter().all(|c| {
            shepherd_geom::point_segment_distance(c.center, w[0], w[1]) >= c.radius + offset
        }));
        prop_assert_eq!(clear, a.violation == 0.0);
    }
}

/// Two samples (the start and the target) clear of a circle on the straight line between them:
/// against a feasible incumbent, the segments check still finds the intrusion (the cuts that
/// test samples only are for `ClearanceCheck::Samples`).
#[test]
fn a_feasible_incumbent_does_not_hide_an_intrusion_between_samples() {
    let circle = Circle::new(v(50.0, 47.5), 5.0);
    let incumbent = Evaluation {
        objective: 1000.0,
        violation: 0.0,
    };
    let x = [30.0, 30.0, 50.0, 50.0, 70.0, 70.0];
    for (check, intrudes) in [
        (ClearanceCheck::Samples, false),
        (ClearanceCheck::Segments, true),
    ] {
        let config = PathConfig {
            waypoints: 3,
            samples: 2,
            check,
            ..PathConfig::default()
        };
        let p =
            PathProblem::new(v(5.0, 5.0), v(95.0, 90.0), &[circle], 0.0, FIELD, config).unwrap();
        let exact = p.evaluate(&x).unwrap();
        let answer = p.evaluate_against(&x, &incumbent).unwrap();
        assert_eq!(exact.violation > 0.0, intrudes, "{check:?}");
        let order = if intrudes {
            Ordering::Greater
        } else {
            Ordering::Less
        };
        assert_eq!(
            feasibility_cmp(&answer, &incumbent),
            order,
            "{check:?}: {answer:?}"
        );
    }
}
