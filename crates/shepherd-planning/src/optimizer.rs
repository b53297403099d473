//! Which optimiser plans a path: the paper's DE (default), two other DE variants of
//! shepherd-de, and two non-DE optimisers of argmin (particle swarm, Nelder–Mead) behind the
//! same [`PathProblem`] through a small adapter — issue 10 §4's comparative study.
//!
//! Every optimiser gets the same budget, [`Optimizer::budget`] = `population × (generations +
//! 1)` evaluations (the DE's count: its initial population plus `generations` generations), and
//! the same initial paths ([`PathProblem`]'s `initial_guess`: the straight line and four bends
//! by default). The DE variants use Deb's feasibility rules on `(objective, violation)`; the
//! argmin optimisers minimise one number, the lexicographic penalty [`penalised`]: an
//! infeasible point costs `BIG + violation` with `BIG` = 1000 field diagonals, more than any
//! path in the field is long, so it ranks after every feasible one. Whatever the optimiser
//! ranks by, the adapter returns the best point it *evaluated* under the feasibility rules, and
//! the report's violation says honestly whether that is feasible.

use crate::error::{PlanError, PlanErrorKind};
use crate::problem::PathProblem;
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use rand_chacha_09::rand_core::{RngCore, SeedableRng};
use rand_chacha_09::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use shepherd_de::{feasibility_cmp, De, Evaluation, ParameterControl, Problem, Strategy, Weights};
use shepherd_geom::PathError;
use std::cell::RefCell;
use std::cmp::Ordering;

/// The optimiser behind every plan (scenario key `planner.optimizer`). The default is the
/// paper's; the others exist to measure how much the choice matters (the paper's future work:
/// "a comparative study with other evolutionary algorithms"; `docs/studies-optimizers.md`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Optimizer {
    /// `"de"`: the paper's DE — current-to-pbest/1/bin (p = 0.1), success-history F/Cr memory
    /// (H = 5, constraint-aware weights), Deb's feasibility rules (shepherd-de's defaults).
    #[default]
    De,
    /// `"de-rand1"`: classic DE/rand/1/bin with fixed F = 0.5, Cr = 0.9 (Storn & Price's
    /// usual setting), feasibility rules.
    DeRand1,
    /// `"shade"`: SHADE (Tanabe & Fukunaga 2013, "Success-history based parameter adaptation
    /// for differential evolution", CEC 2013): current-to-pbest/1/bin with the archive of
    /// replaced parents, memory size H = NP as in that paper, weights |Δf|; p fixed at 0.1
    /// (SHADE draws it per individual from [2/NP, 0.2]), feasibility rules.
    Shade,
    /// `"pso"`: argmin 0.11's particle swarm (its default weights: inertia 1/(2 ln 2),
    /// cognitive and social 0.5 + ln 2), one particle per population member, `generations`
    /// iterations, on the penalty [`penalised`]; positions clamped to the field (argmin's rule).
    #[serde(rename = "pso")]
    ParticleSwarm,
    /// `"nelder-mead"`: argmin 0.11's Nelder–Mead simplex from the first initial path (the
    /// straight line), simplex steps of 10 % of the start–target distance with random signs,
    /// restarted from the best point whenever it converges (cost std < 10⁻⁶) until the budget
    /// is spent, on the penalty [`penalised`]. It has no bounds: a vertex outside the field is
    /// evaluated at its projection onto the field.
    NelderMead,
}

impl Optimizer {
    /// Every optimiser, the default first.
    pub const ALL: [Optimizer; 5] = [
        Self::De,
        Self::DeRand1,
        Self::Shade,
        Self::ParticleSwarm,
        Self::NelderMead,
    ];

    /// The name a scenario writes (`"de"`, `"de-rand1"`, `"shade"`, `"pso"`, `"nelder-mead"`).
    pub const fn name(self) -> &'static str {
        match self {
            Self::De => "de",
            Self::DeRand1 => "de-rand1",
            Self::Shade => "shade",
            Self::ParticleSwarm => "pso",
            Self::NelderMead => "nelder-mead",
        }
    }

    /// Whether this is the default (the paper's DE), so a scenario that never set it is
    /// written back without it.
    pub fn is_default(&self) -> bool {
        *self == Self::De
    }

    /// The evaluations every optimiser gets: `population × (generations + 1)`, the paper's
    /// DE's count (initial population + `generations` generations; 4 530 at 30 × 150).
    /// `None` on overflow (ruled out by the ranges [`plan`](crate::plan) checks).
    pub fn budget(population: usize, generations: usize) -> Option<usize> {
        population.checked_mul(generations.checked_add(1)?)
    }
}

/// What an optimiser found: the best vector, its exact evaluation, and the work done.
pub(crate) struct Outcome {
    pub(crate) best: Vec<f64>,
    pub(crate) evaluation: Evaluation,
    pub(crate) evaluations: usize,
    pub(crate) generations: usize,
}

/// Runs `optimizer` on `problem` with `population` and `generations` (checked by the DE's
/// builder for every optimiser, so all accept the same ranges) and `seed`.
pub(crate) fn optimise(
    optimizer: Optimizer,
    problem: &PathProblem,
    population: usize,
    generations: usize,
    seed: u64,
) -> Result<Outcome, PlanError> {
    let builder = De::builder()
        .population(population)
        .max_generations(generations);
    let builder = match optimizer {
        Optimizer::De => builder,
        Optimizer::DeRand1 => builder
            .strategy(Strategy::Rand1)
            .control(ParameterControl::Fixed { f: 0.5, cr: 0.9 }),
        Optimizer::Shade => builder
            .strategy(Strategy::CurrentToPBestArchive { p: 0.1 })
            .control(ParameterControl::SuccessHistory {
                memory_size: population,
                weights: Weights::FitnessImprovement,
            }),
        Optimizer::ParticleSwarm | Optimizer::NelderMead => {
            builder.build()?; // the same ranges for every optimiser
            let budget = Optimizer::budget(population, generations)
                .ok_or_else(|| PlanError::new(PlanErrorKind::Budget))?;
            let f = Budgeted::new(problem, budget);
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            if optimizer == Optimizer::ParticleSwarm {
                particle_swarm(&f, population, generations, rng)?;
            } else {
                nelder_mead(&f, &mut rng)?;
            }
            let t = f.tally.into_inner();
            if let Some(e) = t.error {
                return Err(PlanError::new(PlanErrorKind::Evaluate(e)));
            }
            let (best, evaluation) = t
                .best
                .ok_or_else(|| PlanError::new(PlanErrorKind::Budget))?;
            return Ok(Outcome {
                best,
                evaluation,
                evaluations: t.evaluations,
                // PSO: its iterations; Nelder–Mead: a DE's generations at the same count.
                generations: (t.evaluations / population).saturating_sub(1),
            });
        }
    };
    let solution = builder
        .build()?
        .solve(problem, seed)
        .map_err(|e| PlanError::new(PlanErrorKind::Solve(e)))?;
    Ok(Outcome {
        evaluation: Evaluation {
            objective: solution.objective,
            violation: solution.violation,
        },
        best: solution.best,
        evaluations: solution.evaluations,
        generations: solution.generations,
    })
}

/// The single number the argmin optimisers minimise: the length of a feasible path; `big +
/// violation` for an infeasible one, `big` larger than any path in the field (so every
/// infeasible point ranks after every feasible one, and infeasible points by their
/// violation); `f64::MAX` for an invalid evaluation (NaN, negative violation), so no solver
/// compares a NaN.
pub fn penalised(e: &Evaluation, big: f64) -> f64 {
    let v = if e.objective.is_nan() || e.violation.is_nan() || e.violation < 0.0 {
        f64::MAX
    } else if e.violation > 0.0 {
        big + e.violation
    } else {
        e.objective
    };
    v.min(f64::MAX)
}

/// The counted evaluations of one run, and the best point evaluated.
#[derive(Default)]
struct Tally {
    evaluations: usize,
    best: Option<(Vec<f64>, Evaluation)>,
    error: Option<PathError>,
    /// Calls that must not fail (Nelder–Mead evaluates its first simplex with `unwrap`).
    grace: usize,
}

/// The problem as argmin's cost function: clamps a point to the field, counts the evaluation,
/// refuses past the budget (an error that ends argmin's run; [`BudgetSpent`]) and keeps the
/// best point under the feasibility rules.
struct Budgeted<'a> {
    problem: &'a PathProblem,
    lo: Vec<f64>,
    hi: Vec<f64>,
    budget: usize,
    big: f64,
    tally: RefCell<Tally>,
}

/// The budget is spent (or an evaluation failed): argmin's run ends here.
#[derive(Debug)]
struct BudgetSpent;

impl std::fmt::Display for BudgetSpent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("the evaluation budget is spent")
    }
}

impl std::error::Error for BudgetSpent {}

impl<'a> Budgeted<'a> {
    fn new(problem: &'a PathProblem, budget: usize) -> Self {
        let (lo, hi) = (0..problem.dimension()).map(|j| problem.bounds(j)).unzip();
        let field = problem.field();
        Self {
            problem,
            lo,
            hi,
            budget,
            big: 1e3 * field.min.distance(field.max).max(1.0),
            tally: RefCell::new(Tally::default()),
        }
    }

    fn remaining(&self) -> usize {
        let t = self.tally.borrow();
        if t.error.is_some() {
            0
        } else {
            self.budget - t.evaluations
        }
    }

    fn best(&self) -> Option<Vec<f64>> {
        self.tally.borrow().best.as_ref().map(|b| b.0.clone())
    }

    /// Evaluates `x` clamped to the field (NaN → lower bound), or `None` when the budget is
    /// spent or an evaluation has failed.
    fn evaluate(&self, x: &[f64]) -> Option<f64> {
        let mut t = self.tally.borrow_mut();
        if t.error.is_some() || t.evaluations >= self.budget {
            return None;
        }
        let x: Vec<f64> = x
            .iter()
            .zip(self.lo.iter().zip(&self.hi))
            .map(|(&v, (&lo, &hi))| if v.is_nan() { lo } else { v.clamp(lo, hi) })
            .collect();
        t.evaluations += 1;
        match self.problem.evaluate(&x) {
            Ok(e) => {
                let better = t
                    .best
                    .as_ref()
                    .is_none_or(|b| feasibility_cmp(&e, &b.1) == Ordering::Less);
                let cost = penalised(&e, self.big);
                if better {
                    t.best = Some((x, e));
                }
                Some(cost)
            }
            Err(e) => {
                t.error = Some(e);
                None
            }
        }
    }
}

/// argmin's view of a [`Budgeted`] (by reference, so the tally outlives argmin's run).
struct Cost<'b, 'a>(&'b Budgeted<'a>);

impl CostFunction for Cost<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        let graced = {
            let mut t = self.0.tally.borrow_mut();
            let g = t.grace > 0;
            t.grace = t.grace.saturating_sub(1);
            g
        };
        match self.0.evaluate(x) {
            Some(c) => Ok(c),
            None if graced => Ok(f64::MAX),
            None => Err(BudgetSpent.into()),
        }
    }
}

/// A uniform draw in `[0, 1)` (53 bits).
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A run's end: the budget spent is a normal end, any other argmin error is the optimiser's.
fn ended<T>(
    f: &Budgeted<'_>,
    name: &'static str,
    run: Result<T, argmin::core::Error>,
) -> Result<bool, PlanError> {
    match run {
        Ok(_) => Ok(false),
        Err(e) if e.downcast_ref::<BudgetSpent>().is_some() || f.remaining() == 0 => Ok(true),
        Err(e) => Err(PlanError::new(PlanErrorKind::Optimizer {
            name,
            source: e.into(),
        })),
    }
}

/// PSO: the initial swarm is the DE's initial population (the problem's initial paths, then
/// uniform), velocities uniform in ±(hi − lo) (argmin's own rule), all drawn from `rng`, which
/// argmin then draws its pulls from; `population` evaluations, then `generations` iterations
/// of `population` each.
fn particle_swarm(
    f: &Budgeted<'_>,
    population: usize,
    generations: usize,
    mut rng: ChaCha8Rng,
) -> Result<(), PlanError> {
    let dim = f.lo.len();
    let mut guesses = true;
    let mut particles = Vec::with_capacity(population);
    for k in 0..population {
        let mut x: Vec<f64> = (0..dim)
            .map(|j| f.lo[j] + unit(&mut rng) * (f.hi[j] - f.lo[j]))
            .collect();
        if guesses {
            let mut g = x.clone();
            guesses = f.problem.initial_guess(k, &mut g);
            if guesses {
                x = g;
            }
        }
        let v: Vec<f64> = (0..dim)
            .map(|j| (2.0 * unit(&mut rng) - 1.0) * (f.hi[j] - f.lo[j]))
            .collect();
        let Some(cost) = f.evaluate(&x) else {
            return Ok(()); // an evaluation failed: reported by the caller
        };
        // The evaluated (clamped) point, as the tally holds it.
        let x = x
            .iter()
            .zip(f.lo.iter().zip(&f.hi))
            .map(|(&v, (&lo, &hi))| v.clamp(lo, hi))
            .collect();
        particles.push(Particle::new(x, cost, v));
    }
    let solver =
        ParticleSwarm::new((f.lo.clone(), f.hi.clone()), population).with_rng_generator(rng);
    let run = Executor::new(Cost(f), solver)
        .configure(|s| s.population(particles).max_iters(generations as u64))
        .timer(false)
        .run();
    ended(f, "particle swarm", run).map(|_| ())
}

/// Nelder–Mead from the first initial path (or a uniform point), restarted from the best point
/// with a fresh simplex (random signs from `rng`) whenever it converges, until the budget is
/// spent; the last evaluations, too few for a simplex, go to uniform perturbations of the best
/// within one simplex step.
fn nelder_mead(f: &Budgeted<'_>, rng: &mut ChaCha8Rng) -> Result<(), PlanError> {
    let dim = f.lo.len();
    let mut x0: Vec<f64> = (0..dim)
        .map(|j| f.lo[j] + unit(rng) * (f.hi[j] - f.lo[j]))
        .collect();
    let mut g = x0.clone();
    if f.problem.initial_guess(0, &mut g) {
        x0 = g;
    }
    let (s, t) = (f.problem.start(), f.problem.target());
    let field = f.problem.field();
    let step = (0.1 * s.distance(t)).max(1e-3 * field.min.distance(field.max));
    loop {
        let remaining = f.remaining();
        if remaining == 0 {
            return Ok(());
        }
        if remaining < dim + 2 {
            for _ in 0..remaining {
                let x: Vec<f64> = x0
                    .iter()
                    .map(|&v| v + (2.0 * unit(rng) - 1.0) * step)
                    .collect();
                f.evaluate(&x);
            }
            return Ok(());
        }
        let mut simplex = vec![x0.clone()];
        for i in 0..dim {
            let mut v = x0.clone();
            v[i] += if rng.next_u32() & 1 == 0 { step } else { -step };
            simplex.push(v);
        }
        f.tally.borrow_mut().grace = dim + 1;
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(1e-6)
            .map_err(|e| {
                PlanError::new(PlanErrorKind::Optimizer {
                    name: "Nelder-Mead",
                    source: e.into(),
                })
            })?;
        let run = Executor::new(Cost(f), solver)
            .configure(|s| s.max_iters(f.budget as u64))
            .timer(false)
            .run()
            .map(|r| r.state().get_iter());
        if ended(f, "Nelder-Mead", run)? {
            return Ok(());
        }
        match f.best() {
            Some(b) => x0 = b,
            None => return Ok(()),
        }
    }
}
