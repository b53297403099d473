//! The gradient-based repair (`GradientRepair`, Takahama & Sakai's gradient-based mutation):
//! its evaluations count against the budget, a problem without constraint values is unaffected,
//! runs are deterministic (serial and parallel), and on CEC 2006 g22 it reaches the feasibility
//! Deb's rules alone do not.
#![allow(clippy::unreadable_literal)]

#[path = "../suites/cec2006.rs"]
mod cec2006;

use std::convert::Infallible;
use std::sync::atomic::{AtomicUsize, Ordering};

use cec2006::{Opaque, G};
use shepherd_de::{
    ConstraintHandling, ConstraintValues, De, Evaluation, GradientRepair, Problem, Solution,
};

/// A CEC 2006 problem that counts every call of `evaluate` and `constraint_values`.
struct Counted {
    g: G,
    evaluations: AtomicUsize,
    constraint_calls: AtomicUsize,
}

impl Counted {
    fn new(id: usize) -> Self {
        Self {
            g: G(id),
            evaluations: AtomicUsize::new(0),
            constraint_calls: AtomicUsize::new(0),
        }
    }
    fn total(&self) -> usize {
        self.evaluations.load(Ordering::Relaxed) + self.constraint_calls.load(Ordering::Relaxed)
    }
}

impl Problem for Counted {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        self.g.dimension()
    }
    fn bounds(&self, j: usize) -> (f64, f64) {
        self.g.bounds(j)
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Infallible> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        self.g.evaluate(x)
    }
    fn constraint_values(
        &self,
        x: &[f64],
        out: &mut ConstraintValues,
    ) -> Option<Result<(), Infallible>> {
        self.constraint_calls.fetch_add(1, Ordering::Relaxed);
        self.g.constraint_values(x, out)
    }
}

fn jso(evaluations: usize) -> shepherd_de::DeBuilder {
    De::builder().jso().max_evaluations(evaluations)
}

fn same_bits(a: &Solution, b: &Solution) {
    assert_eq!(a.best.len(), b.best.len());
    for (x, y) in a.best.iter().zip(&b.best) {
        assert_eq!(x.to_bits(), y.to_bits());
    }
    assert_eq!(a.objective.to_bits(), b.objective.to_bits());
    assert_eq!(a.violation.to_bits(), b.violation.to_bits());
    assert_eq!(a.evaluations, b.evaluations);
    assert_eq!(a.generations, b.generations);
    assert_eq!(a.history, b.history);
}

#[test]
fn every_call_of_the_problem_counts_against_the_budget() {
    for (id, eps) in [(13, false), (22, false), (5, true)] {
        let p = Counted::new(id);
        let mut b = jso(30_000).gradient_repair(GradientRepair::standard());
        if eps {
            b = b.constraint_handling(ConstraintHandling::epsilon());
        }
        let s = b.build().unwrap().solve(&p, 3).unwrap();
        assert!(
            p.constraint_calls.load(Ordering::Relaxed) > 0,
            "g{id}: the repair ran"
        );
        assert_eq!(s.evaluations, p.total(), "g{id}: reported = made");
        assert!(s.evaluations <= 30_000, "g{id}: {}", s.evaluations);
        // The budget is used up (the last generation takes what is left).
        assert!(s.evaluations >= 30_000 - (p.dimension() + 2), "g{id}");
    }
}

#[test]
fn a_problem_without_constraint_values_is_unaffected() {
    for id in [13, 22] {
        let plain = jso(20_000).build().unwrap();
        let repaired = jso(20_000)
            .gradient_repair(GradientRepair::standard())
            .build()
            .unwrap();
        let p = Opaque(G(id));
        same_bits(
            &plain.solve(&p, 7).unwrap(),
            &repaired.solve(&p, 7).unwrap(),
        );
    }
}

#[test]
fn the_same_seed_gives_the_same_bits() {
    let de = jso(20_000)
        .constraint_handling(ConstraintHandling::epsilon())
        .gradient_repair(GradientRepair::standard())
        .build()
        .unwrap();
    for id in [13, 22] {
        same_bits(&de.solve(&G(id), 5).unwrap(), &de.solve(&G(id), 5).unwrap());
    }
}

#[cfg(feature = "rayon")]
#[test]
fn parallel_evaluation_gives_the_same_bits() {
    let b = jso(20_000).gradient_repair(GradientRepair::standard());
    let serial = b.clone().build().unwrap();
    let parallel = b.parallel(true).build().unwrap();
    for id in [13, 22] {
        same_bits(
            &serial.solve(&G(id), 5).unwrap(),
            &parallel.solve(&G(id), 5).unwrap(),
        );
    }
}

#[test]
fn bad_settings_are_typed_errors() {
    for (r, field) in [
        (
            GradientRepair {
                rate: 0.0,
                iterations: 3,
            },
            "rate",
        ),
        (
            GradientRepair {
                rate: f64::NAN,
                iterations: 3,
            },
            "rate",
        ),
        (
            GradientRepair {
                rate: 1.5,
                iterations: 3,
            },
            "rate",
        ),
        (
            GradientRepair {
                rate: 0.5,
                iterations: 0,
            },
            "iterations",
        ),
        (
            GradientRepair {
                rate: 0.5,
                iterations: GradientRepair::MAX_ITERATIONS + 1,
            },
            "iterations",
        ),
    ] {
        let e = De::builder().gradient_repair(r).build().unwrap_err();
        assert_eq!(e.field(), field, "{e}");
    }
    De::builder()
        .gradient_repair(GradientRepair {
            rate: 1.0,
            iterations: GradientRepair::MAX_ITERATIONS,
        })
        .build()
        .unwrap();
}

/// g22 (22 variables, 19 equalities): jSO with Deb's rules alone finds no feasible point at
/// 500 000 evaluations (README), with the repair every seed tried is feasible at 60 000.
#[test]
fn the_repair_makes_g22_feasible_where_deb_rules_do_not() {
    let plain = jso(60_000).build().unwrap();
    let repaired = jso(60_000)
        .gradient_repair(GradientRepair::standard())
        .build()
        .unwrap();
    for seed in 1..=3 {
        assert!(
            !plain.solve(&G(22), seed).unwrap().is_feasible(),
            "seed {seed}"
        );
        let s = repaired.solve(&G(22), seed).unwrap();
        assert!(s.is_feasible(), "seed {seed}: violation {}", s.violation);
    }
}
