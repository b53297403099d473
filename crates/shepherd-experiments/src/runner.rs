//! Running scenarios: one run from its seed, and many runs in parallel over the cores with
//! results that are identical, bit for bit, whatever the number of threads.

use crate::stats::StepStats;
use rand::SeedableRng;
use rayon::prelude::*;
use serde::Serialize;
use shepherd_flock::{
    spawn_clusters, spawn_line, spawn_uniform, ChaCha8Rng, Goal, HerdingPolicy, NoRecorder,
    Recorder, RunOutcome, Setup, Simulation, StrombomPolicy, Trajectory, UnswdstPolicy,
};
use shepherd_planning::{Navigated, Unswdst1Policy};
use shepherd_scenario::{PolicyKind, Scenario, SpawnPattern};
use shepherd_team::{StrategyKind, TeamPolicy};

/// RNG stream used to spawn the flock (the simulation's own streams are the others of
/// [`shepherd_flock::streams`]).
const STREAM_SPAWN: u64 = shepherd_flock::streams::SPAWN;

/// The seed of run `index` of a scenario whose base seed is `base`: SplitMix64 of the
/// `index + 1`-th step of a Weyl sequence started at `base`, so neighbouring runs (and
/// neighbouring base seeds) get unrelated seeds.
pub fn run_seed(base: u64, index: usize) -> u64 {
    let mut z = base.wrapping_add(
        (index as u64)
            .wrapping_add(1)
            .wrapping_mul(0x9E37_79B9_7F4A_7C15),
    );
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A run could not be started (or diverged). When a lower crate's error is the cause (the
/// policy's settings, the spawner, the initial state), it is the `source()`.
#[derive(Debug, thiserror::Error)]
#[error("{scenario}: run {index}: {message}")]
pub struct RunError {
    scenario: String,
    index: usize,
    message: String,
    #[source]
    source: Option<Box<dyn std::error::Error + Send + Sync>>,
}

impl RunError {
    fn new(scenario: &Scenario, index: usize, message: impl Into<String>) -> Self {
        Self {
            scenario: scenario.name.clone(),
            index,
            message: message.into(),
            source: None,
        }
    }

    /// `message` says what failed at this layer; `source` is why.
    fn caused(
        scenario: &Scenario,
        index: usize,
        message: &str,
        source: impl std::error::Error + Send + Sync + 'static,
    ) -> Self {
        Self {
            source: Some(Box::new(source)),
            ..Self::new(scenario, index, message)
        }
    }

    /// The run's index.
    pub fn index(&self) -> usize {
        self.index
    }
}

/// A boxed policy that can be sent to a worker thread.
pub type BoxedPolicy = Box<dyn HerdingPolicy + Send>;

/// A fresh policy of the scenario's kind, with its settings.
///
/// UNSWDST1 is shepherd-planning's [`Unswdst1Policy`] with the scenario's `[planner]`
/// settings, planning inside the field's extent. A scenario with a team gets shepherd-team's
/// [`TeamPolicy`] for its strategy, whatever its `policy` (which then only names the rule for
/// strays); strategy `unswdst1` (with `policy = "unswdst1"`) gets the `[planner]` settings and
/// the scenario's navigation, as the single-dog UNSWDST1 does.
///
/// Public for callers that step a [`Simulation`] themselves (the Python bindings,
/// `shepherd-py`), so that their runs are the runner's, bit for bit.
///
/// ```
/// use shepherd_experiments::{initial_setup, make_policy, run_seed, scenario::builtin};
/// use shepherd_flock::Simulation;
///
/// let s = builtin::table1()?.with_n(5);
/// let seed = run_seed(s.seed, 0);
/// let mut sim = Simulation::new(initial_setup(&s, seed)?, seed)?;
/// let mut policy = make_policy(&s)?;
/// sim.step(&mut policy);
/// assert_eq!(sim.steps(), 1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// Invalid planner settings (caught earlier by [`Scenario::validate`]).
pub fn make_policy(scenario: &Scenario) -> Result<BoxedPolicy, RunError> {
    // A reactive policy is wrapped only when the scenario asks for navigation, so that its
    // published behaviour is the plain policy's, bit for bit.
    let steered = |p: BoxedPolicy| match &scenario.navigation {
        Some(nav) => Box::new(Navigated::new(p, nav.clone())) as BoxedPolicy,
        None => p,
    };
    if let Some(team) = &scenario.team {
        // A team (issue 13): one policy for every dog, shepherd-team's strategy. The paper's
        // planner for a team (`unswdst1`) takes the `[planner]` settings and steers each dog
        // through its own navigator (the scenario's navigation), so it is not wrapped again.
        if team.config.strategy == StrategyKind::Unswdst1 {
            let mut config = scenario.planner.clone();
            config.navigation = scenario.navigation_config();
            return TeamPolicy::with_planner(
                team.config.clone(),
                config,
                scenario.planning_bounds(),
            )
            .map(|p| Box::new(p) as BoxedPolicy)
            .map_err(|e| RunError::caused(scenario, 0, "cannot build the team", e));
        }
        return TeamPolicy::new(team.config.clone())
            .map(|p| steered(Box::new(p)))
            .map_err(|e| RunError::caused(scenario, 0, "cannot build the team", e));
    }
    match scenario.policy {
        PolicyKind::Strombom => Ok(steered(Box::new(StrombomPolicy))),
        PolicyKind::Unswdst => Ok(steered(Box::new(UnswdstPolicy))),
        PolicyKind::Unswdst1 => {
            let mut config = scenario.planner.clone();
            config.navigation = scenario.navigation_config();
            Unswdst1Policy::new(config, scenario.planning_bounds())
                .map(|p| Box::new(p) as BoxedPolicy)
                .map_err(|e| RunError::caused(scenario, 0, "cannot build the UNSWDST1 policy", e))
        }
    }
}

/// The initial state of a run with `seed`: the flock spawned by the scenario's spawn pattern
/// (`[flock] spawn`; by default uniformly in its spawn rectangle), avoiding obstacles, from
/// stream 3 of `seed`.
///
/// # Errors
/// The flock cannot be spawned (the rectangle is covered by obstacles).
pub fn initial_setup(scenario: &Scenario, seed: u64) -> Result<Setup, RunError> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(STREAM_SPAWN);
    let f = &scenario.flock;
    let obstacles = &scenario.obstacles;
    let field = (scenario.field.min, scenario.field.max);
    let sheep = match f.spawn {
        SpawnPattern::Uniform => spawn_uniform(f.n, f.spawn_min, f.spawn_max, obstacles, &mut rng),
        SpawnPattern::Clusters { count, radius } => spawn_clusters(
            f.n,
            count,
            radius,
            (f.spawn_min, f.spawn_max),
            field,
            obstacles,
            &mut rng,
        ),
        SpawnPattern::Field => spawn_uniform(f.n, field.0, field.1, obstacles, &mut rng),
        SpawnPattern::Line { from, to, jitter } => {
            spawn_line(f.n, (from, to), jitter, field, obstacles, &mut rng)
        }
    }
    .map_err(|e| RunError::caused(scenario, 0, "cannot spawn the flock", e))?;
    Ok(Setup {
        params: scenario.model.clone(),
        dogs: scenario.dog_starts_for(&sheep),
        sheep,
        obstacles: scenario.obstacles.clone(),
        field: scenario.field.to_field(),
        goal: Goal {
            region: scenario.goal.region(),
            criterion: scenario.goal.criterion,
            max_steps: scenario.step_cap(),
        },
    })
}

/// The result of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunResult {
    /// Index of the run within its scenario.
    pub index: usize,
    /// The run's seed ([`run_seed`] of the scenario's base seed and the index).
    pub seed: u64,
    /// The policy.
    pub policy: PolicyKind,
    /// Number of sheep.
    pub n: usize,
    /// What happened.
    pub outcome: RunOutcome,
}

/// Runs run `index` of `scenario`, recording into `recorder`.
///
/// # Errors
/// As `initial_setup` and `make_policy`, or an invalid setup.
pub fn run_one<R: Recorder + ?Sized>(
    scenario: &Scenario,
    index: usize,
    recorder: &mut R,
) -> Result<RunResult, RunError> {
    let seed = run_seed(scenario.seed, index);
    run_with_seed(scenario, index, seed, recorder)
}

/// Runs `scenario` once with an explicit `seed` (labelled as run `index`).
///
/// # Errors
/// As [`run_one`]; also a run whose state went non-finite
/// ([`shepherd_flock::RunOutcome::diverged`], never with validated inputs).
pub fn run_with_seed<R: Recorder + ?Sized>(
    scenario: &Scenario,
    index: usize,
    seed: u64,
    recorder: &mut R,
) -> Result<RunResult, RunError> {
    let with_index = |mut e: RunError| {
        e.index = index;
        e
    };
    let setup = initial_setup(scenario, seed).map_err(with_index)?;
    let mut policy = make_policy(scenario).map_err(with_index)?;
    let mut sim = Simulation::new(setup, seed)
        .map_err(|e| RunError::caused(scenario, index, "invalid initial state", e))?;
    let outcome = sim.run(&mut policy, recorder);
    if let Some(d) = outcome.diverged {
        // Never a result with non-finite numbers in it: an error naming the step and agent.
        return Err(RunError::new(scenario, index, format!("seed {seed}: {d}")));
    }
    Ok(RunResult {
        index,
        seed,
        policy: scenario.policy,
        n: scenario.flock.n,
        outcome,
    })
}

/// Runs run `index` of `scenario` and keeps its trajectory.
///
/// # Errors
/// As [`run_one`].
pub(crate) fn run_recorded(
    scenario: &Scenario,
    index: usize,
) -> Result<(RunResult, Trajectory), RunError> {
    let mut traj = Trajectory::default();
    let r = run_one(scenario, index, &mut traj)?;
    Ok((r, traj))
}

/// All the runs of one scenario and their statistics.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSet {
    /// The scenario's name.
    pub scenario: String,
    /// The policy.
    pub policy: PolicyKind,
    /// Number of sheep.
    pub n: usize,
    /// The runs, in index order.
    pub results: Vec<RunResult>,
    /// Best / mean / std of the steps of the successful runs, and the success count.
    pub stats: StepStats,
}

impl RunSet {
    fn new(scenario: &Scenario, results: Vec<RunResult>) -> Self {
        let stats =
            StepStats::from_runs(results.iter().map(|r| (r.outcome.success, r.outcome.steps)));
        Self {
            scenario: scenario.name.clone(),
            policy: scenario.policy,
            n: scenario.flock.n,
            results,
            stats,
        }
    }
}

/// Runs every run of every scenario in parallel (one task per run, over rayon's current pool)
/// and returns one [`RunSet`] per scenario, in order. `progress` is called once per finished
/// run (from worker threads).
///
/// The result depends only on the scenarios: each run's seed is [`run_seed`] of its scenario's
/// base seed and its index, and results are collected in order.
///
/// # Errors
/// The first run (in order) that could not be started.
pub fn run_all(
    scenarios: &[Scenario],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<RunSet>, RunError> {
    let jobs: Vec<(usize, usize)> = scenarios
        .iter()
        .enumerate()
        .flat_map(|(s, sc)| (0..sc.runs).map(move |i| (s, i)))
        .collect();
    let results: Vec<Result<RunResult, RunError>> = jobs
        .par_iter()
        .map(|&(s, i)| {
            let r = run_one(&scenarios[s], i, &mut NoRecorder);
            progress();
            r
        })
        .collect();
    let mut per: Vec<Vec<RunResult>> = scenarios
        .iter()
        .map(|s| Vec::with_capacity(s.runs))
        .collect();
    for (&(s, _), r) in jobs.iter().zip(results) {
        per[s].push(r?);
    }
    Ok(scenarios
        .iter()
        .zip(per)
        .map(|(sc, rs)| RunSet::new(sc, rs))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use shepherd_flock::ModeCounts;

    #[test]
    fn seeds_are_distinct_and_deterministic() {
        let seeds: Vec<u64> = (0..1000).map(|i| run_seed(7, i)).collect();
        let mut sorted = seeds.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), seeds.len());
        assert_eq!(run_seed(7, 3), seeds[3]);
        assert_ne!(run_seed(8, 0), run_seed(7, 0));
        // SplitMix64's published first output for state 0 (Vigna's reference code).
        assert_eq!(run_seed(0, 0), 0xE220_A839_7B1D_CDAF);
    }

    type Fingerprint = (usize, u64, bool, u64, u64, u64, u64, usize, ModeCounts);

    fn fingerprint(sets: &[RunSet]) -> Vec<Fingerprint> {
        sets.iter()
            .flat_map(|s| &s.results)
            .map(|r| {
                let o = &r.outcome;
                (
                    r.index,
                    r.seed,
                    o.success,
                    o.steps,
                    o.final_spread.to_bits(),
                    o.final_gcm.x.to_bits(),
                    o.final_gcm.y.to_bits(),
                    o.sheep_in_goal,
                    o.modes,
                )
            })
            .collect()
    }

    #[test]
    fn results_are_identical_whatever_the_number_of_threads() {
        let base = shepherd_scenario::builtin::table1().unwrap();
        let scenarios: Vec<Scenario> = [
            (10, PolicyKind::Strombom),
            (10, PolicyKind::Unswdst),
            (20, PolicyKind::Unswdst),
        ]
        .iter()
        .map(|&(n, p)| base.with_n(n).with_policy(p).with_runs(3))
        .collect();
        let in_pool = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| run_all(&scenarios, &|| {}).unwrap())
        };
        let one = in_pool(1);
        let three = in_pool(3);
        assert_eq!(fingerprint(&one), fingerprint(&three));
        assert_eq!(one.len(), 3);
        assert!(one.iter().all(|s| s.results.len() == 3));
        // In order, with the derived seeds, and not all the same run.
        assert!(one[0]
            .results
            .iter()
            .enumerate()
            .all(|(i, r)| r.index == i && r.seed == run_seed(base.seed, i)));
        assert_ne!(
            one[0].results[0].outcome.final_spread.to_bits(),
            one[0].results[1].outcome.final_spread.to_bits()
        );
        // Statistics follow from the runs.
        assert_eq!(
            one[1].stats,
            StepStats::from_runs(
                one[1]
                    .results
                    .iter()
                    .map(|r| (r.outcome.success, r.outcome.steps))
            )
        );
    }

    #[test]
    fn progress_is_called_once_per_run() {
        let s = shepherd_scenario::builtin::table1()
            .unwrap()
            .with_n(5)
            .with_runs(4);
        let count = std::sync::atomic::AtomicUsize::new(0);
        run_all(&[s.clone(), s], &|| {
            count.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        })
        .unwrap();
        assert_eq!(count.into_inner(), 8);
    }

    #[test]
    fn explicit_seed_overrides_the_derived_one() {
        let s = shepherd_scenario::builtin::table1().unwrap().with_n(5);
        let a = run_with_seed(&s, 0, 99, &mut NoRecorder).unwrap();
        let b = run_with_seed(&s, 0, 99, &mut NoRecorder).unwrap();
        let c = run_one(&s, 0, &mut NoRecorder).unwrap();
        assert_eq!(a.seed, 99);
        assert_eq!(
            a.outcome.final_spread.to_bits(),
            b.outcome.final_spread.to_bits()
        );
        assert_eq!(c.seed, run_seed(s.seed, 0));
    }

    #[test]
    fn every_spawn_pattern_keeps_the_flock_in_the_field_out_of_obstacles_per_seed() {
        let base = shepherd_scenario::builtin::table2("13 large")
            .unwrap()
            .with_n(60);
        let patterns = [
            SpawnPattern::Uniform,
            SpawnPattern::Clusters {
                count: 3,
                radius: 8.0,
            },
            SpawnPattern::Field,
            SpawnPattern::Line {
                from: shepherd_flock::Vec2::new(60.0, 100.0),
                to: shepherd_flock::Vec2::new(100.0, 60.0),
                jitter: 4.0,
            },
        ];
        for spawn in patterns {
            let mut s = base.clone();
            s.flock.spawn = spawn;
            s.validate().unwrap();
            for seed in 0..20 {
                let a = initial_setup(&s, seed).unwrap();
                assert_eq!(a.sheep.len(), 60);
                assert!(a
                    .sheep
                    .iter()
                    .all(|&p| s.field.contains(p) && !s.obstacles.iter().any(|o| o.contains(p))));
                assert_eq!(a, initial_setup(&s, seed).unwrap(), "{spawn:?}");
            }
        }
        // The default is today's spawner, draw for draw.
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        rng.set_stream(STREAM_SPAWN);
        let f = base.flock;
        let want = spawn_uniform(f.n, f.spawn_min, f.spawn_max, &base.obstacles, &mut rng).unwrap();
        assert_eq!(initial_setup(&base, 5).unwrap().sheep, want);
    }

    #[test]
    fn spawn_failure_is_an_error() {
        let mut s = shepherd_scenario::builtin::table1().unwrap();
        // An obstacle covering the spawn square (`run_one` does not re-validate the scenario).
        s.obstacles = vec![shepherd_flock::Circle::new(
            shepherd_flock::Vec2::new(190.0, 190.0),
            43.0,
        )];
        let e = run_one(&s, 1, &mut NoRecorder).unwrap_err();
        assert_eq!(e.index(), 1);
        assert!(e.to_string().contains("run 1"), "{e}");
    }
}
