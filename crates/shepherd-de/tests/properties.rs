//! Property tests: bounds, monotone best, determinism, serial == parallel.

mod common;

use std::cmp::Ordering;
use std::convert::Infallible;

use common::Recording;
use proptest::prelude::*;
use shepherd_de::{feasibility_cmp, De, Evaluation, ParameterControl, Problem, Solution, Weights};

/// Σ (x_j − a_j)² subject to Σ x_j ≥ b, on per-variable bounds.
#[derive(Debug, Clone)]
struct Constrained {
    lower: Vec<f64>,
    upper: Vec<f64>,
    a: Vec<f64>,
    b: f64,
}

impl Problem for Constrained {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        self.lower.len()
    }
    fn bounds(&self, j: usize) -> (f64, f64) {
        (self.lower[j], self.upper[j])
    }
    fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Infallible> {
        let f = x.iter().zip(&self.a).map(|(x, a)| (x - a) * (x - a)).sum();
        let s: f64 = x.iter().sum();
        Ok(Evaluation {
            objective: f,
            violation: (self.b - s).max(0.0),
        })
    }
}

/// [`Constrained`] answering a trial that loses to its incumbent with a deliberately wrong (but
/// still losing) evaluation, as `Problem::evaluate_against` allows.
struct Lazy(Constrained);

impl Problem for Lazy {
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
    fn evaluate_against(
        &self,
        x: &[f64],
        incumbent: &Evaluation,
    ) -> Result<Evaluation, Infallible> {
        let e = self.0.evaluate(x)?;
        Ok(if feasibility_cmp(&e, incumbent) == Ordering::Greater {
            Evaluation {
                objective: -1e300,
                violation: f64::INFINITY,
            }
        } else {
            e
        })
    }
}

fn problem() -> impl Strategy<Value = Constrained> {
    (1usize..6)
        .prop_flat_map(|d| {
            (
                prop::collection::vec((-100.0f64..100.0, 0.0f64..50.0), d),
                prop::collection::vec(-200.0f64..200.0, d),
                -50.0f64..150.0,
            )
        })
        .prop_map(|(lw, a, b)| Constrained {
            lower: lw.iter().map(|(l, _)| *l).collect(),
            upper: lw.iter().map(|(l, w)| l + w).collect(),
            a,
            b,
        })
}

fn config() -> impl Strategy<Value = De> {
    let strategy = prop_oneof![
        Just(shepherd_de::Strategy::paper()),
        (0.05f64..1.0).prop_map(|p| shepherd_de::Strategy::CurrentToPBestArchive { p }),
        Just(shepherd_de::Strategy::Rand1),
    ];
    let control = prop_oneof![
        Just(ParameterControl::paper()),
        (1usize..8).prop_map(|memory_size| ParameterControl::SuccessHistory {
            memory_size,
            weights: Weights::FitnessImprovement
        }),
        (0.01f64..2.0, 0.0f64..=1.0).prop_map(|(f, cr)| ParameterControl::Fixed { f, cr }),
    ];
    (4usize..24, 1usize..30, strategy, control).prop_map(|(np, gens, s, c)| {
        De::builder()
            .population(np)
            .max_generations(gens)
            .strategy(s)
            .control(c)
            .build()
            .unwrap()
    })
}

fn assert_bit_identical(a: &Solution, b: &Solution) {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.best), bits(&b.best));
    assert_eq!(a.objective.to_bits(), b.objective.to_bits());
    assert_eq!(a.violation.to_bits(), b.violation.to_bits());
    assert_eq!(
        (a.evaluations, a.generations, a.stop_reason),
        (b.evaluations, b.generations, b.stop_reason)
    );
    let h = |s: &Solution| {
        s.history
            .iter()
            .map(|e| (e.objective.to_bits(), e.violation.to_bits()))
            .collect::<Vec<_>>()
    };
    assert_eq!(h(a), h(b));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn every_evaluated_vector_lies_within_the_bounds(p in problem(), de in config(), seed: u64) {
        let rec = Recording::new(p.clone());
        let s = de.solve(&rec, seed).unwrap();
        let seen = rec.seen.lock().unwrap();
        prop_assert_eq!(seen.len(), s.evaluations);
        for x in seen.iter() {
            for (j, v) in x.iter().enumerate() {
                prop_assert!(p.lower[j] <= *v && *v <= p.upper[j], "x[{}] = {} not in [{}, {}]", j, v, p.lower[j], p.upper[j]);
            }
        }
        // The reported best is one of the evaluated vectors, with its evaluation.
        let e = p.evaluate(&s.best).unwrap();
        prop_assert_eq!(e.objective.to_bits(), s.objective.to_bits());
        prop_assert!(seen.iter().any(|x| x == &s.best));
    }

    #[test]
    fn best_so_far_never_gets_worse(p in problem(), de in config(), seed: u64) {
        let s = de.solve(&p, seed).unwrap();
        for w in s.history.windows(2) {
            prop_assert_ne!(feasibility_cmp(&w[1], &w[0]), Ordering::Greater, "{:?}", w);
            // A feasible best is never replaced by an infeasible one.
            if w[0].is_feasible() {
                prop_assert!(w[1].is_feasible());
            }
        }
        let last = s.history.last().unwrap();
        prop_assert_eq!(last.objective.to_bits(), s.objective.to_bits());
        prop_assert_eq!(last.violation.to_bits(), s.violation.to_bits());
    }

    /// The DE only uses a trial's evaluation when the trial does not lose to its incumbent,
    /// so answering losers with any losing evaluation changes nothing.
    #[test]
    fn losing_trials_may_be_answered_lazily(p in problem(), de in config(), seed: u64) {
        let exact = de.solve(&p, seed).unwrap();
        let lazy = de.solve(&Lazy(p), seed).unwrap();
        assert_bit_identical(&exact, &lazy);
    }

    #[test]
    fn same_seed_same_result_bit_for_bit(p in problem(), de in config(), seed: u64) {
        let a = de.solve(&p, seed).unwrap();
        let b = de.solve(&p, seed).unwrap();
        assert_bit_identical(&a, &b);
    }
}

#[test]
fn different_seeds_give_different_runs() {
    let p = Constrained {
        lower: vec![-10.0; 4],
        upper: vec![10.0; 4],
        a: vec![1.0, 2.0, 3.0, 4.0],
        b: 12.0,
    };
    let de = De::builder().max_generations(5).build().unwrap();
    let a = de.solve(&p, 1).unwrap();
    let b = de.solve(&p, 2).unwrap();
    assert_ne!(a.objective.to_bits(), b.objective.to_bits());
}

#[cfg(feature = "rayon")]
proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn serial_equals_parallel_bit_for_bit(p in problem(), de in config(), seed: u64) {
        let serial = de.solve(&p, seed).unwrap();
        let twin = De::builder()
            .population(de.population())
            .max_generations(de.max_generations().unwrap())
            .strategy(de.strategy())
            .control(de.control())
            .parallel(true)
            .build()
            .unwrap();
        assert_bit_identical(&serial, &twin.solve(&p, seed).unwrap());
        assert_bit_identical(&serial, &twin.solve(&Lazy(p), seed).unwrap());
    }
}

/// Without the `rayon` feature a problem need not be `Sync` (this one caches in a `RefCell`).
#[cfg(not(feature = "rayon"))]
#[test]
fn serial_build_accepts_a_problem_that_is_not_sync() {
    use std::cell::RefCell;
    struct Counting(RefCell<usize>);
    impl Problem for Counting {
        type Error = Infallible;
        fn dimension(&self) -> usize {
            2
        }
        fn bounds(&self, _: usize) -> (f64, f64) {
            (-1.0, 1.0)
        }
        fn evaluate(&self, x: &[f64]) -> Result<Evaluation, Infallible> {
            *self.0.borrow_mut() += 1;
            Ok(Evaluation::feasible(x[0] * x[0] + x[1] * x[1]))
        }
    }
    let p = Counting(RefCell::new(0));
    let s = De::builder()
        .max_generations(10)
        .build()
        .unwrap()
        .solve(&p, 1)
        .unwrap();
    assert_eq!(*p.0.borrow(), s.evaluations);
}
