//! Stopping criteria, observer, errors.

mod common;

use std::fmt;
use std::ops::ControlFlow;

use common::{Sphere, G06};
use shepherd_de::{De, Evaluation, Problem, Progress, StopReason};

#[test]
fn max_generations_and_history_length() {
    let s = De::builder()
        .max_generations(7)
        .build()
        .unwrap()
        .solve(&Sphere(3), 1)
        .unwrap();
    assert_eq!(s.generations, 7);
    assert_eq!(s.evaluations, 30 * 8);
    assert_eq!(s.history.len(), 8);
    assert_eq!(s.stop_reason, StopReason::MaxGenerations);
    let last = s.history.last().unwrap();
    assert_eq!(last.objective.to_bits(), s.objective.to_bits());
}

#[test]
fn max_evaluations_is_never_exceeded() {
    let s = De::builder()
        .unlimited_generations()
        .max_evaluations(100)
        .build()
        .unwrap()
        .solve(&Sphere(3), 1)
        .unwrap();
    assert_eq!(s.evaluations, 100);
    assert_eq!(s.generations, 3); // 30 + 30 + 30 + 10
    assert_eq!(s.stop_reason, StopReason::MaxEvaluations);
}

#[test]
fn target_is_reached_only_by_a_feasible_best() {
    let s = De::builder()
        .max_generations(1000)
        .target(-6000.0)
        .build()
        .unwrap()
        .solve(&G06, 3)
        .unwrap();
    assert_eq!(s.stop_reason, StopReason::TargetReached);
    assert!(s.is_feasible() && s.objective <= -6000.0);
    assert!(s.generations < 1000);
}

/// A problem whose objective never changes: the best cannot improve.
struct Flat;
impl Problem for Flat {
    type Error = std::convert::Infallible;
    fn dimension(&self) -> usize {
        2
    }
    fn bounds(&self, _: usize) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn evaluate(&self, _: &[f64]) -> Result<Evaluation, Self::Error> {
        Ok(Evaluation::feasible(1.0))
    }
}

#[test]
fn stagnation_stops_after_k_generations_without_improvement() {
    let s = De::builder()
        .max_generations(100)
        .stagnation(5)
        .build()
        .unwrap()
        .solve(&Flat, 0)
        .unwrap();
    assert_eq!(s.stop_reason, StopReason::Stagnation);
    assert_eq!(s.generations, 5);
}

#[test]
fn observer_sees_every_generation_and_can_stop() {
    let mut seen = Vec::new();
    let mut observer = |p: &Progress<'_>| {
        let stats = p.stats();
        assert!((0.0..=1.0).contains(&stats.feasible_fraction));
        assert!(stats.min_objective <= stats.mean_objective + 1e-9);
        assert_eq!(p.memory_f().len(), 5);
        assert_eq!(p.memory_cr().len(), 5);
        assert_eq!(p.population().len(), 30);
        assert_eq!(p.best().len(), 2);
        seen.push((p.generation(), p.evaluations(), p.best_evaluation()));
        if p.generation() == 4 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    };
    let s = De::builder()
        .build()
        .unwrap()
        .solve_with_observer(&G06, 2, &mut observer)
        .unwrap();
    assert_eq!(s.stop_reason, StopReason::Observer);
    assert_eq!(s.generations, 4);
    let gens: Vec<usize> = seen.iter().map(|x| x.0).collect();
    assert_eq!(gens, [0, 1, 2, 3, 4]);
    assert_eq!(seen[4].1, 150);
    for (g, (_, _, e)) in seen.iter().enumerate() {
        assert_eq!(e.objective.to_bits(), s.history[g].objective.to_bits());
    }
}

#[test]
fn memory_moves_away_from_its_initial_value() {
    let mut last_f = Vec::new();
    let mut observer = |p: &Progress<'_>| {
        last_f = p.memory_f().to_vec();
        ControlFlow::Continue(())
    };
    De::builder()
        .max_generations(50)
        .build()
        .unwrap()
        .solve_with_observer(&Sphere(5), 1, &mut observer)
        .unwrap();
    assert!(last_f.iter().any(|f| (f - 0.5).abs() > 1e-6), "{last_f:?}");
    assert!(last_f.iter().all(|f| *f > 0.0 && *f <= 1.0));
}

#[derive(Debug)]
struct Boom(usize);
impl fmt::Display for Boom {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "boom after {}", self.0)
    }
}
impl std::error::Error for Boom {}

/// Fails at its `fail_at`-th evaluation.
struct Failing {
    count: std::sync::atomic::AtomicUsize,
    fail_at: usize,
}
impl Problem for Failing {
    type Error = Boom;
    fn dimension(&self) -> usize {
        2
    }
    fn bounds(&self, _: usize) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Boom> {
        let n = self
            .count
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        if n >= self.fail_at {
            Err(Boom(n))
        } else {
            Ok(Evaluation::feasible(x[0]))
        }
    }
}

#[test]
fn an_evaluation_error_aborts_the_run() {
    let p = Failing {
        count: 0.into(),
        fail_at: 75,
    };
    let err = De::builder().build().unwrap().solve(&p, 0).unwrap_err();
    assert_eq!(err.evaluation_error().unwrap().0, 75);
    assert!(err.config_error().is_none());
    // Its own layer in `Display`, the problem's error as the source.
    assert_eq!(err.to_string(), "the problem's evaluation failed");
    let source = std::error::Error::source(&err).expect("a source");
    assert_eq!(source.downcast_ref::<Boom>().map(|b| b.0), Some(75));
    assert_eq!(source.to_string(), "boom after 75");
}

struct BadBounds(f64, f64, usize);
impl Problem for BadBounds {
    type Error = std::convert::Infallible;
    fn dimension(&self) -> usize {
        self.2
    }
    fn bounds(&self, _: usize) -> (f64, f64) {
        (self.0, self.1)
    }
    fn evaluate(&self, _: &[f64]) -> Result<Evaluation, Self::Error> {
        Ok(Evaluation::feasible(0.0))
    }
}

#[test]
fn invalid_problems_are_typed_errors() {
    let de = De::builder().build().unwrap();
    for p in [
        BadBounds(1.0, 0.0, 2),
        BadBounds(f64::NAN, 1.0, 2),
        BadBounds(0.0, f64::NAN, 2),
        BadBounds(0.0, f64::INFINITY, 2),
        BadBounds(0.0, 1.0, 0),
    ] {
        let e = de.solve(&p, 0).unwrap_err();
        assert!(e.config_error().is_some(), "{e}");
    }
    // lo == hi is a valid, fixed variable.
    let s = de.solve(&BadBounds(2.0, 2.0, 3), 0).unwrap();
    assert!(s.best.iter().all(|v| v.to_bits() == 2.0f64.to_bits()));
}

/// NaN objectives in part of the space: the best is never a NaN.
struct NanLeft;
impl Problem for NanLeft {
    type Error = std::convert::Infallible;
    fn dimension(&self) -> usize {
        2
    }
    fn bounds(&self, _: usize) -> (f64, f64) {
        (-1.0, 1.0)
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
        let f = x[0] * x[0] + x[1] * x[1];
        Ok(Evaluation::feasible(if x[0] < 0.2 { f64::NAN } else { f }))
    }
}

#[test]
fn nan_evaluations_are_the_worst() {
    let s = De::builder().build().unwrap().solve(&NanLeft, 5).unwrap();
    assert!(s.history.iter().all(|e| !e.objective.is_nan()));
    assert!((s.objective - 0.04).abs() < 1e-6, "{}", s.objective);
}

/// The sphere on [−5, 5]^3 with `guesses` caller-chosen initial guesses (`f(k)`), where a
/// guess `None` writes garbage and then declines.
struct Guessing<F> {
    guesses: usize,
    f: F,
}

impl<F: Fn(usize) -> Option<[f64; 3]>> Problem for Guessing<F> {
    type Error = std::convert::Infallible;
    fn dimension(&self) -> usize {
        3
    }
    fn bounds(&self, _j: usize) -> (f64, f64) {
        (-5.0, 5.0)
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Self::Error> {
        Sphere(3).evaluate(x)
    }
    fn initial_guess(&self, k: usize, x: &mut [f64]) -> bool {
        if k >= self.guesses {
            return false;
        }
        match (self.f)(k) {
            Some(g) => {
                x.copy_from_slice(&g);
                true
            }
            None => {
                x.fill(1e9);
                false
            }
        }
    }
}

/// A DE of 10 members whose budget ends with the initial population.
fn initial_only() -> De {
    De::builder()
        .population(10)
        .unlimited_generations()
        .max_evaluations(10)
        .build()
        .unwrap()
}

/// The vectors a run that stops after its initial population evaluates.
fn initial_population<P: Problem + shepherd_de::MaybeSync>(problem: P, seed: u64) -> Vec<Vec<f64>> {
    let rec = common::Recording::new(problem);
    initial_only().solve(&rec, seed).unwrap();
    rec.seen.into_inner().unwrap()
}

#[test]
fn initial_guesses_replace_the_first_members_and_leave_the_rest_as_drawn() {
    let plain = initial_population(Sphere(3), 7);
    let guessed = initial_population(
        Guessing {
            guesses: 2,
            f: |k| Some([k as f64, 1.0, -1.0]),
        },
        7,
    );
    assert_eq!(guessed.len(), 10);
    assert_eq!(guessed[0], vec![0.0, 1.0, -1.0]);
    assert_eq!(guessed[1], vec![1.0, 1.0, -1.0]);
    assert_eq!(
        guessed[2..],
        plain[2..],
        "the uniform draws do not depend on the guesses"
    );
    assert_ne!(plain[0], guessed[0]);
}

#[test]
fn initial_guesses_are_clamped_and_a_declined_guess_leaves_no_trace() {
    let plain = initial_population(Sphere(3), 3);
    let guessed = initial_population(
        Guessing {
            guesses: 3,
            f: |k| (k == 0).then_some([9.0, f64::NAN, -7.0]),
        },
        3,
    );
    assert_eq!(
        guessed[0],
        vec![5.0, -5.0, -5.0],
        "clamped; NaN → lower bound"
    );
    assert_eq!(
        guessed[1..],
        plain[1..],
        "guess 1 declined after writing into its buffer"
    );
}

#[test]
fn more_guesses_than_members_fill_the_population_and_a_good_guess_is_the_best() {
    let all = initial_population(
        Guessing {
            guesses: usize::MAX,
            f: |k| Some([0.5 + k as f64 * 0.01, 0.0, 0.0]),
        },
        1,
    );
    assert_eq!(all.len(), 10);
    assert!(all
        .iter()
        .enumerate()
        .all(|(k, x)| x[0].to_bits() == (0.5 + k as f64 * 0.01).to_bits()));
    let s = initial_only()
        .solve(
            &Guessing {
                guesses: 1,
                f: |_| Some([0.0; 3]),
            },
            1,
        )
        .unwrap();
    assert_eq!(s.best, vec![0.0; 3]);
    assert_eq!(s.objective.to_bits(), 0.0f64.to_bits());
}
