//! The budget a user sets is the budget a run uses (issue 9, item 10), and settings out of range
//! are typed errors, never panics or unbounded allocations.

mod common;

use std::ops::ControlFlow;

use common::{Rosenbrock, Sphere};
use shepherd_de::{De, Evaluation, Problem, Progress, StopReason};

/// `max_evaluations` alone used to stop at the default 150 generations: with population 50 that
/// is 50 × 151 = 7 550 evaluations. Now the run uses the whole budget it was given.
#[test]
fn max_evaluations_alone_is_not_capped_by_the_default_generations() {
    let de = De::builder()
        .population(50)
        .max_evaluations(240_000)
        .build()
        .unwrap();
    assert_eq!(de.max_generations(), None);
    // Rosenbrock D = 10 is far from solved after 7 550 evaluations, so the run keeps improving.
    let s = de.solve(&Rosenbrock(10), 0).unwrap();
    assert_eq!(s.stop_reason, StopReason::MaxEvaluations);
    assert_eq!(s.evaluations, 240_000);
    assert_eq!(s.generations, (240_000 - 50) / 50); // 4 799 full generations
    assert_eq!(s.history.len(), s.generations + 1);
    // The best after the old cap (generation 150) is improved on later.
    let at_old_cap = s.history[150];
    assert!(
        s.objective < at_old_cap.objective,
        "{} vs {}",
        s.objective,
        at_old_cap.objective
    );
}

/// With both limits, whichever is reached first stops the run, in either order of the calls.
#[test]
fn with_both_limits_the_first_reached_stops() {
    let gens_first = De::builder()
        .max_generations(10)
        .max_evaluations(10_000)
        .build()
        .unwrap()
        .solve(&Sphere(3), 1)
        .unwrap();
    assert_eq!(gens_first.stop_reason, StopReason::MaxGenerations);
    assert_eq!(gens_first.generations, 10);
    assert_eq!(gens_first.evaluations, 30 * 11);

    for de in [
        De::builder().max_generations(1000).max_evaluations(1000),
        De::builder().max_evaluations(1000).max_generations(1000),
    ] {
        let s = de.build().unwrap().solve(&Sphere(3), 1).unwrap();
        assert_eq!(s.stop_reason, StopReason::MaxEvaluations);
        assert_eq!(s.evaluations, 1000);
        assert_eq!(s.generations, 33); // 30 + 32 × 30 + 10
    }

    // An explicit 150 with an evaluation limit is kept (it was set by the user).
    let s = De::builder()
        .max_generations(150)
        .max_evaluations(100_000)
        .build()
        .unwrap()
        .solve(&Sphere(3), 1)
        .unwrap();
    assert_eq!(s.stop_reason, StopReason::MaxGenerations);
    assert_eq!(s.evaluations, 30 * 151);
}

/// Setting nothing keeps the paper's budget: 150 generations, bit for bit the explicit
/// `population(30).max_generations(150)` run.
#[test]
fn setting_nothing_keeps_the_150_generation_default() {
    let default = De::builder().build().unwrap().solve(&Sphere(4), 3).unwrap();
    let explicit = De::builder()
        .population(30)
        .max_generations(150)
        .build()
        .unwrap()
        .solve(&Sphere(4), 3)
        .unwrap();
    assert_eq!(default.stop_reason, StopReason::MaxGenerations);
    assert_eq!(default.generations, 150);
    assert_eq!(default.evaluations, 4530);
    assert_eq!(default, explicit);
    assert!(default
        .best
        .iter()
        .zip(&explicit.best)
        .all(|(a, b)| a.to_bits() == b.to_bits()));
}

/// A target, a stagnation limit or an observer is not a budget: alone they keep the default cap,
/// so a run that never meets them still ends.
#[test]
fn target_stagnation_or_observer_alone_keep_the_default_cap() {
    for de in [
        De::builder().target(f64::NEG_INFINITY),
        De::builder().stagnation(usize::MAX),
        De::builder().target(-1.0).stagnation(1_000_000),
    ] {
        let s = de.build().unwrap().solve(&Sphere(3), 2).unwrap();
        assert_eq!(s.stop_reason, StopReason::MaxGenerations);
        assert_eq!(s.generations, De::DEFAULT_GENERATIONS);
    }
    let mut never = |_: &Progress<'_>| ControlFlow::Continue(());
    let s = De::builder()
        .build()
        .unwrap()
        .solve_with_observer(&Sphere(3), 2, &mut never)
        .unwrap();
    assert_eq!(s.stop_reason, StopReason::MaxGenerations);
    assert_eq!(s.generations, De::DEFAULT_GENERATIONS);
    // With an evaluation limit, the observer (or target) may stop a long run early.
    let mut at_400 = |p: &Progress<'_>| {
        if p.generation() == 400 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    };
    let s = De::builder()
        .max_evaluations(usize::MAX)
        .build()
        .unwrap()
        .solve_with_observer(&Sphere(3), 2, &mut at_400)
        .unwrap();
    assert_eq!(s.stop_reason, StopReason::Observer);
    assert_eq!(s.evaluations, 30 * 401);
}

#[test]
fn a_population_too_large_is_a_typed_error_naming_the_field() {
    for n in [De::MAX_POPULATION + 1, usize::MAX / 2, usize::MAX] {
        let e = De::builder().population(n).build().unwrap_err();
        assert_eq!(e.field(), "population");
        assert!(e.to_string().contains("population"), "{e}");
        assert!(e.to_string().contains(&n.to_string()), "{e}");
    }
}

/// A problem of any dimension whose bounds must never be asked for.
struct Huge(usize);
impl Problem for Huge {
    type Error = std::convert::Infallible;
    fn dimension(&self) -> usize {
        self.0
    }
    fn bounds(&self, _: usize) -> (f64, f64) {
        panic!("the size is checked before the bounds are read")
    }
    fn evaluate(&self, _: &[f64]) -> Result<Evaluation, Self::Error> {
        unreachable!()
    }
}

/// population × dimension above the limit is refused before anything of that size is allocated.
#[test]
fn population_times_dimension_is_bounded_before_allocation() {
    let de = De::builder().build().unwrap(); // population 30
    let limit = De::MAX_POPULATION_X_DIMENSION;
    for d in [limit / 30 + 1, limit, usize::MAX / 30 + 1, usize::MAX] {
        let e = de.solve(&Huge(d), 0).unwrap_err();
        let c = e.config_error().expect("a configuration error");
        assert_eq!(c.field(), "population");
        assert!(c.to_string().contains(&d.to_string()), "{c}");
    }
    // The largest population starts fine (stopped by its evaluation budget right after the
    // initial population; a run at the product limit itself would allocate 2 × 128 MiB).
    let np = De::MAX_POPULATION;
    let s = De::builder()
        .population(np)
        .max_evaluations(np)
        .build()
        .unwrap()
        .solve(&Sphere(2), 0)
        .unwrap();
    assert_eq!(s.evaluations, np);
    assert_eq!(s.generations, 0);
}
