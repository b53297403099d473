//! The generation loop.
//!
//! Each generation: (1) find the p-best set, (2) draw F/Cr and build every trial serially from one
//! RNG, (3) evaluate the trials (serially or in parallel), (4) select serially, in population
//! order, updating the archive, the success sets and the best, then (5) update the memory. With
//! the gradient repair on, (3b) repairs infeasible trials serially between (3) and (4). Because
//! the RNG is used only in (2), (3b) and (4), parallel evaluation is bit-identical to serial
//! evaluation.
//! All buffers are allocated once per run.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::{ConfigErrorKind, SolveError};
use crate::eval::{evaluate_batch, evaluate_trials, MaybeSync};
use crate::kind;
use crate::memory::{finish_xi, normalise, shade_delta, xi_terms, Memory};
use crate::repair;
use crate::rng;
use crate::selection::{epsilon_key, rank_key, select, Outcome};
use crate::strategy::{
    best_k, clamp, make_trial, make_trial_w, pbest_count, pbest_count_shade, Parents,
};
use crate::{
    ConstraintHandling, De, Evaluation, NoopObserver, Observer, Problem, Progress, Solution,
    StopReason, Variant, Weights,
};

impl De {
    /// Minimises `problem` with a [`ChaCha8Rng`] seeded from `seed`.
    ///
    /// The same configuration, problem and seed give a bit-identical [`Solution`].
    pub fn solve<P: Problem + MaybeSync + ?Sized>(
        &self,
        problem: &P,
        seed: u64,
    ) -> Result<Solution, SolveError<P::Error>> {
        self.solve_with_observer(problem, seed, &mut NoopObserver)
    }

    /// As [`De::solve`], calling `observer` after every generation.
    pub fn solve_with_observer<P: Problem + MaybeSync + ?Sized, O: Observer + ?Sized>(
        &self,
        problem: &P,
        seed: u64,
        observer: &mut O,
    ) -> Result<Solution, SolveError<P::Error>> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        self.solve_with_rng(problem, &mut rng, observer)
    }

    /// As [`De::solve_with_observer`], drawing from the caller's `rng`.
    pub fn solve_with_rng<P: Problem + MaybeSync + ?Sized, O: Observer + ?Sized>(
        &self,
        problem: &P,
        rng: &mut ChaCha8Rng,
        observer: &mut O,
    ) -> Result<Solution, SolveError<P::Error>> {
        let d = problem.dimension();
        if d == 0 {
            return Err(SolveError::config(ConfigErrorKind::Dimension));
        }
        let np0 = self.population_for(d);
        // Checked before anything of size d is allocated: the run's memory is bounded by
        // De::MAX_POPULATION_X_DIMENSION, whatever dimension the problem reports.
        if np0
            .checked_mul(d)
            .is_none_or(|n| n > De::MAX_POPULATION_X_DIMENSION)
        {
            return Err(SolveError::config(ConfigErrorKind::TooLarge {
                population: np0,
                dimension: d,
            }));
        }
        if let Some(max) = self.max_evaluations {
            if max < np0 {
                return Err(SolveError::config(ConfigErrorKind::TooFewEvaluations {
                    max,
                    population: np0,
                }));
            }
        }
        // The total budget in evaluations (schedules of L-SHADE, jSO and ε are fractions of it).
        let budget = match (self.max_evaluations, self.max_generations) {
            (Some(m), _) => m,
            (None, Some(g)) => match g.checked_add(1).and_then(|g1| g1.checked_mul(np0)) {
                Some(b) => b,
                None => {
                    return Err(SolveError::config(ConfigErrorKind::EvaluationOverflow {
                        generations: g,
                        population: np0,
                    }))
                }
            },
            (None, None) => unreachable!("build() rejects a run without a budget"),
        };
        let mut lower = Vec::with_capacity(d);
        let mut upper = Vec::with_capacity(d);
        for j in 0..d {
            let (lo, hi) = problem.bounds(j);
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(SolveError::config(ConfigErrorKind::Bounds { j, lo, hi }));
            }
            lower.push(lo);
            upper.push(hi);
        }
        let grids = kind::grids((0..d).map(|j| problem.kind(j)), &lower, &upper)
            .map_err(SolveError::config)?;
        #[cfg(feature = "rayon")]
        let parallel = self.parallel;
        #[cfg(not(feature = "rayon"))]
        let parallel = false;

        let variant = self.variant;
        let standard = variant == Variant::Standard;
        let epsilon = match self.constraints {
            ConstraintHandling::FeasibilityRules => None,
            ConstraintHandling::Epsilon { theta, cp, tc } => Some((theta, cp, tc)),
        };
        let mut np = np0;
        let strategy = self.strategy;
        let mut k = if standard {
            strategy.p().map_or(0, |p| pbest_count(p, np))
        } else {
            0
        };
        // Archive capacity: NP (SHADE), round(rate·NP) for L-SHADE (2.6) and jSO (1).
        let archive_rate = match variant {
            Variant::Standard => f64::from(u8::from(strategy.uses_archive())),
            Variant::LShade => 2.6,
            Variant::Jso => 1.0,
        };
        let archive_capacity = |np: usize| (archive_rate * np as f64).round() as usize;
        let mut archive_cap = archive_capacity(np);
        let mut memory = match variant {
            Variant::Standard => Memory::new(self.control),
            Variant::LShade => Memory::lshade(),
            Variant::Jso => Memory::jso(),
        };
        let weights = memory.weights();

        // Initialisation: x = lo + rand·(hi − lo), rand ∈ [0, 1).
        let mut pop = vec![0.0; np * d];
        for row in pop.chunks_exact_mut(d) {
            for (j, v) in row.iter_mut().enumerate() {
                let u: f64 = rng.random();
                *v = (lower[j] + u * (upper[j] - lower[j])).min(upper[j]);
            }
        }
        // The problem's guesses overwrite the first rows after the draws, so that they do not
        // shift the random stream; a scratch row keeps a half-written `false` guess out.
        let mut guess = vec![0.0; d];
        for (k, row) in pop.chunks_exact_mut(d).enumerate() {
            if !problem.initial_guess(k, &mut guess) {
                break;
            }
            for ((v, &g), (&lo, &hi)) in row.iter_mut().zip(&guess).zip(lower.iter().zip(&upper)) {
                *v = clamp(g, lo, hi);
            }
        }
        if !grids.is_empty() {
            pop.chunks_exact_mut(d)
                .for_each(|row| kind::snap(row, &grids));
        }
        let mut evals = vec![Evaluation::feasible(0.0); np];
        evaluate_batch(problem, &pop, &mut evals, parallel).map_err(SolveError::evaluation)?;
        let mut evaluations = np;

        // The gradient repair: on only if the problem provides its constraint values, which one
        // call at the first member tells (counted; with `None` nothing is spent or drawn, so the
        // run is bit-identical to one without the repair).
        let mut repair_ws = None;
        if let Some(r) = self.repair {
            if self.max_evaluations.is_none_or(|m| m > evaluations) {
                let mut ws = repair::Workspace::new(&lower, &upper, &grids);
                if let Some(res) = problem.constraint_values(&pop[..d], &mut ws.cv) {
                    res.map_err(SolveError::evaluation)?;
                    evaluations += 1;
                    repair_ws = Some((r, ws));
                }
            }
        }

        // ε(0): the violation of the ⌊θ·NP⌋-th least violating initial member.
        let eps0 = epsilon.map(|(theta, _, _)| {
            let mut v: Vec<f64> = evals
                .iter()
                .map(|e| {
                    if e.violation >= 0.0 && e.violation.is_finite() {
                        e.violation
                    } else {
                        f64::INFINITY
                    }
                })
                .collect();
            v.sort_by(f64::total_cmp);
            let i = ((theta * np as f64).floor() as usize).min(np - 1);
            let e = v[i];
            if e.is_finite() {
                e
            } else {
                v.iter()
                    .rev()
                    .copied()
                    .find(|x| x.is_finite())
                    .unwrap_or(0.0)
            }
        });
        let eps_at = |evaluations: usize| -> f64 {
            match (epsilon, eps0) {
                (Some((_, cp, tc)), Some(e0)) => {
                    let t = evaluations as f64 / budget as f64;
                    if t < tc {
                        e0 * (1.0 - t / tc).powf(cp)
                    } else {
                        0.0
                    }
                }
                _ => 0.0,
            }
        };
        let mut eps = eps_at(evaluations);
        // The key selection compares: the feasibility rules, or ε.
        let key = |e: &Evaluation, eps: f64| -> u128 {
            if epsilon.is_some() {
                epsilon_key(e, eps)
            } else {
                rank_key(e)
            }
        };

        let mut keys: Vec<u128> = evals.iter().map(|e| key(e, eps)).collect();
        // The best under the feasibility rules, whatever selection uses.
        let mut best_i = 0;
        let mut best_key = rank_key(&evals[0]);
        for (i, e) in evals.iter().enumerate().skip(1) {
            let r = rank_key(e);
            if r < best_key {
                best_i = i;
                best_key = r;
            }
        }
        let mut best = pop[best_i * d..(best_i + 1) * d].to_vec();
        let mut best_eval = evals[best_i];

        let mut trials = vec![0.0; np * d];
        let mut trial_evals = vec![Evaluation::feasible(0.0); np];
        let mut f_i = vec![0.0; np];
        let mut cr_i = vec![0.0; np];
        let mut order: Vec<usize> = (0..np).collect();
        let mut archive = vec![0.0; archive_cap * d];
        let mut archive_len = 0usize;
        let mut s_f = Vec::with_capacity(np);
        let mut s_cr = Vec::with_capacity(np);
        let mut s_w = Vec::with_capacity(np);
        let mut s_case = Vec::with_capacity(np);
        // At most this many generations run: the generation limit, or the evaluation limit's
        // (NP trials per generation, the last one partial). Only the capacity depends on it.
        let by_evaluations = self.max_evaluations.map(|m| (m - np).div_ceil(np));
        let generation_bound = match (self.max_generations, by_evaluations) {
            (Some(g), Some(e)) => g.min(e),
            (Some(g), None) | (None, Some(g)) => g,
            (None, None) => 1024,
        };
        let mut history = Vec::with_capacity(generation_bound.min(1 << 16) + 1);
        history.push(best_eval);

        let mut generation = 0usize;
        let mut since_improvement = 0usize;
        loop {
            let progress = Progress {
                generation,
                evaluations,
                best: &best,
                best_evaluation: best_eval,
                population: &evals[..np],
                memory_f: &memory.m_f,
                memory_cr: &memory.m_cr,
            };
            let observer_stop = observer.observe(&progress).is_break();
            let reason = if self
                .target
                .is_some_and(|t| best_eval.is_feasible() && best_eval.objective <= t)
            {
                Some(StopReason::TargetReached)
            } else if observer_stop {
                Some(StopReason::Observer)
            } else if self.stagnation.is_some_and(|s| since_improvement >= s) {
                Some(StopReason::Stagnation)
            } else if self.max_evaluations.is_some_and(|m| evaluations >= m) {
                Some(StopReason::MaxEvaluations)
            } else if self.max_generations.is_some_and(|m| generation >= m) {
                Some(StopReason::MaxGenerations)
            } else {
                None
            };
            if let Some(stop_reason) = reason {
                return Ok(Solution {
                    objective: best_eval.objective,
                    violation: best_eval.violation,
                    best,
                    evaluations,
                    generations: generation,
                    stop_reason,
                    history,
                });
            }

            // The fraction of the budget used (L-SHADE's and jSO's schedules).
            let frac = evaluations as f64 / budget as f64;
            if epsilon.is_some() {
                eps = eps_at(evaluations);
                for (kk, e) in keys.iter_mut().zip(&evals[..np]) {
                    *kk = epsilon_key(e, eps);
                }
            }
            // (1) p-best set: the k best indices end up in order[..k].
            if !standard {
                let p = match variant {
                    Variant::Jso => 0.125 + 0.125 * frac,
                    _ => 0.11,
                };
                k = pbest_count_shade(p, np);
                order.truncate(np);
                order.iter_mut().enumerate().for_each(|(i, o)| *o = i);
            }
            if k > 0 {
                best_k(&keys[..np], &mut order[..np], k);
            }
            // (2) trials.
            {
                let parents = Parents {
                    population: &pop[..np * d],
                    archive: &archive[..archive_len * d],
                    pbest: &order[..k],
                    lower: &lower,
                    upper: &upper,
                };
                let fw_scale = match variant {
                    Variant::Jso if frac < 0.2 => 0.7,
                    Variant::Jso if frac < 0.4 => 0.8,
                    Variant::Jso => 1.2,
                    _ => 1.0,
                };
                // One loop per variant, so that the paper's loop stays as tight as before.
                if standard {
                    for (z, trial) in trials[..np * d].chunks_exact_mut(d).enumerate() {
                        let (f, cr) = memory.sample(rng);
                        f_i[z] = f;
                        cr_i[z] = cr;
                        make_trial(strategy, &parents, z, f, cr, rng, trial);
                    }
                } else {
                    for (z, trial) in trials[..np * d].chunks_exact_mut(d).enumerate() {
                        let (f, cr) = memory.sample_shade(rng, frac);
                        f_i[z] = f;
                        cr_i[z] = cr;
                        make_trial_w(&parents, np, z, f, fw_scale * f, cr, rng, trial);
                    }
                }
                if !grids.is_empty() {
                    for trial in trials[..np * d].chunks_exact_mut(d) {
                        kind::snap(trial, &grids);
                    }
                }
            }
            // (3) evaluation, within the budget.
            let n = self
                .max_evaluations
                .map_or(np, |m| (m - evaluations).min(np));
            if epsilon.is_some() || repair_ws.is_some() {
                // The early-rejection contract is the feasibility rules', and the repair needs
                // the true violation: evaluate in full.
                evaluate_batch(problem, &trials[..n * d], &mut trial_evals[..n], parallel)
            } else {
                evaluate_trials(
                    problem,
                    &trials[..n * d],
                    &evals[..n],
                    &mut trial_evals[..n],
                    parallel,
                )
            }
            .map_err(SolveError::evaluation)?;
            evaluations += n;

            // (3b) the gradient repair of infeasible trials, serially in population order.
            if let Some((r, ws)) = repair_ws.as_mut() {
                for i in 0..n {
                    let u = trial_evals[i];
                    // Valid and infeasible (a NaN violation is invalid, not repaired).
                    let infeasible = u.violation > 0.0 && !u.objective.is_nan();
                    if !infeasible {
                        continue;
                    }
                    if rng.random::<f64>() >= r.rate {
                        continue;
                    }
                    let avail = self.max_evaluations.map_or(usize::MAX, |m| m - evaluations);
                    let (used, e) = repair::repair(
                        problem,
                        &mut trials[i * d..(i + 1) * d],
                        &u,
                        &lower,
                        &upper,
                        r.iterations,
                        avail,
                        ws,
                    )
                    .map_err(SolveError::evaluation)?;
                    evaluations += used;
                    if let Some(e) = e {
                        trial_evals[i] = e;
                    }
                }
            }

            // (4) selection.
            let mut improved = false;
            for i in 0..n {
                let (u, x) = (trial_evals[i], evals[i]);
                let u_key = key(&u, eps);
                let trial = &trials[i * d..(i + 1) * d];
                if epsilon.is_some() {
                    // Under ε a rejected trial may still be the best under the feasibility rules.
                    let r = rank_key(&u);
                    if r < best_key {
                        best.copy_from_slice(trial);
                        best_eval = u;
                        best_key = r;
                        improved = true;
                    }
                }
                let outcome = select(u_key, keys[i]);
                if outcome == Outcome::Rejected {
                    continue;
                }
                let row = i * d..(i + 1) * d;
                // A success is a strict improvement (ties survive but are not recorded).
                let success = outcome == Outcome::Success;
                if success {
                    if let Some(w) = weights {
                        s_f.push(f_i[i]);
                        s_cr.push(cr_i[i]);
                        match w {
                            Weights::ConstraintAware => {
                                let (case, xi) = xi_terms(&x, &u);
                                s_case.push(case);
                                s_w.push(xi);
                            }
                            Weights::FitnessImprovement => s_w.push(shade_delta(&x, &u)),
                        }
                    }
                    if archive_cap > 0 {
                        let slot = if archive_len < archive_cap {
                            archive_len += 1;
                            archive_len - 1
                        } else {
                            rng::index(rng, archive_cap)
                        };
                        archive[slot * d..(slot + 1) * d].copy_from_slice(&pop[row.clone()]);
                    }
                }
                pop[row].copy_from_slice(trial);
                evals[i] = u;
                keys[i] = u_key;
                // The parent is never better than the best, so only a success can beat it.
                if epsilon.is_none() && success && u_key < best_key {
                    best.copy_from_slice(trial);
                    best_eval = u;
                    best_key = u_key;
                    improved = true;
                }
            }
            // (5) memory.
            if !s_f.is_empty() {
                if weights == Some(Weights::ConstraintAware) {
                    finish_xi(&s_case, &mut s_w);
                }
                normalise(&mut s_w);
                if standard {
                    memory.update(&s_f, &s_cr, &s_w);
                } else {
                    memory.update_shade(&s_f, &s_cr, &s_w);
                }
                s_f.clear();
                s_cr.clear();
                s_w.clear();
                s_case.clear();
            }
            // (6) linear population size reduction (L-SHADE, jSO).
            if !standard {
                let planned = ((4.0 - np0 as f64) / budget as f64 * evaluations as f64 + np0 as f64)
                    .round()
                    .max(4.0) as usize;
                while np > planned {
                    // The worst (first among equals), removed keeping the others' order.
                    let mut worst = 0;
                    for i in 1..np {
                        if keys[i] > keys[worst] {
                            worst = i;
                        }
                    }
                    pop.copy_within((worst + 1) * d..np * d, worst * d);
                    evals.copy_within(worst + 1..np, worst);
                    keys.copy_within(worst + 1..np, worst);
                    np -= 1;
                }
                archive_cap = archive_capacity(np);
                while archive_len > archive_cap {
                    let slot = rng::index(rng, archive_len);
                    archive_len -= 1;
                    archive.copy_within(archive_len * d..(archive_len + 1) * d, slot * d);
                }
            }

            generation += 1;
            since_improvement = if improved { 0 } else { since_improvement + 1 };
            history.push(best_eval);
        }
    }
}
