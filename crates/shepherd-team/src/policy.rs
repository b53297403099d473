//! [`TeamPolicy`]: a strategy as a [`HerdingPolicy`].

use crate::config::StrategyKind;
use crate::config::TeamConfig;
use crate::error::TeamError;
use crate::error::TeamErrorKind;
use crate::strategy::unswdst1::Unswdst1Team;
use crate::strategy::{plan, State, Unswdst1TeamStats};
use rand::SeedableRng;
use shepherd_flock::{
    ChaCha8Rng, DogCommand, DogMode, DogRecord, DogRole, HerdingPolicy, PlanCounters, Vec2,
    WorldView,
};
use shepherd_planning::{FieldBounds, Unswdst1Config, Unswdst1Policy};

/// A team of dogs under one strategy. The simulation asks it once per dog per step; it plans
/// the whole team at the first question of a step (from the start-of-step world, which every
/// dog's question shares) and answers the others from that plan, so a step costs one plan.
///
/// The commands: a dog with a target heads for it (mode `Collecting` or `Driving` by its
/// role) at its profile's speed (`DogCommand::with_step`), else the model's `δ_s`; an idle
/// dog stays (no step, no noise). Its [`dog_records`](HerdingPolicy::dog_records) are the
/// last step's plan.
///
/// ```
/// use shepherd_flock::*;
/// use shepherd_team::{StrategyKind, TeamConfig, TeamPolicy};
///
/// let setup = Setup {
///     params: ModelParams::default(),
///     sheep: (0..20).map(|i| Vec2::new(90.0 + f64::from(i % 5), 90.0 + f64::from(i / 5))).collect(),
///     dogs: vec![Vec2::new(140.0, 140.0), Vec2::new(150.0, 120.0)],
///     obstacles: vec![],
///     field: Field::Open,
///     goal: Goal { region: Circle::new(Vec2::ZERO, 15.0), criterion: SuccessCriterion::AllSheep,
///                  max_steps: 3000 },
/// };
/// let mut team = TeamPolicy::new(TeamConfig::new(StrategyKind::MatchingArc, 2))?;
/// let mut traj = Trajectory::default();
/// let out = Simulation::new(setup, 1)?.run(&mut team, &mut traj);
/// assert!(out.success, "{out:?}");
/// // Every step after the first records both dogs' roles and targets.
/// assert!(traj.frames[1..].iter().all(|f| f.dog_records.len() == 2));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct TeamPolicy {
    config: TeamConfig,
    state: State,
    planned_at: Option<u64>,
    records: Vec<DogRecord>,
    /// `unswdst1`: the planner, and the commands of the last plan.
    planner: Option<Box<Unswdst1Team>>,
    commands: Vec<DogCommand>,
}

/// The field [`TeamPolicy::new`] plans in under `unswdst1`: Table 2's 200 × 200.
pub const DEFAULT_PLANNING_FIELD: f64 = 200.0;

impl TeamPolicy {
    /// A team with `config`, checked ([`TeamConfig::validate`]). Under
    /// [`StrategyKind::Unswdst1`] the planner has its default settings and plans in the
    /// square `[0, 200]²` ([`DEFAULT_PLANNING_FIELD`]); [`with_planner`](Self::with_planner)
    /// sets both.
    pub fn new(config: TeamConfig) -> Result<Self, TeamError> {
        Self::with_planner(
            config,
            Unswdst1Config::default(),
            FieldBounds::square(DEFAULT_PLANNING_FIELD),
        )
    }

    /// A team with `config` whose `unswdst1` strategy plans with `planner` (the scenario's
    /// `[planner]` section; its `navigation` steers every dog) inside `field` (the DE's search
    /// box); the other strategies ignore both.
    ///
    /// # Errors
    /// [`TeamConfig::validate`]'s, and under `unswdst1` the planner's
    /// ([`Unswdst1Policy::new`]: a setting out of range, which also bounds every plan's work,
    /// or invalid bounds), with the planner's error as the `source()`.
    ///
    /// ```
    /// use shepherd_planning::{FieldBounds, Unswdst1Config};
    /// use shepherd_team::{StrategyKind, TeamConfig, TeamPolicy};
    ///
    /// let planner = Unswdst1Config { population: 1_000_000, ..Unswdst1Config::default() };
    /// let e = TeamPolicy::with_planner(
    ///     TeamConfig::new(StrategyKind::Unswdst1, 3), planner, FieldBounds::square(200.0),
    /// ).unwrap_err();
    /// assert_eq!(e.field(), "population");
    /// assert!(std::error::Error::source(&e).is_some());
    /// ```
    pub fn with_planner(
        config: TeamConfig,
        planner: Unswdst1Config,
        field: FieldBounds,
    ) -> Result<Self, TeamError> {
        config.validate()?;
        let planner = match config.strategy {
            StrategyKind::Unswdst1 => Some(Box::new(
                Unswdst1Team::new(planner, field)
                    .map_err(|e| TeamError::new(TeamErrorKind::Planner(e)))?,
            )),
            _ => None,
        };
        Ok(Self {
            config,
            state: State::default(),
            planned_at: None,
            records: Vec::new(),
            planner,
            commands: Vec::new(),
        })
    }

    /// `unswdst1`: what the team's planner did this run (`None` under another strategy).
    pub fn unswdst1_stats(&self) -> Option<&Unswdst1TeamStats> {
        self.planner.as_deref().map(Unswdst1Team::stats)
    }

    /// `unswdst1`: the paper's single-dog policy inside the team (it decides for a team of
    /// one and plans the flock path for more; `None` under another strategy).
    pub fn unswdst1_policy(&self) -> Option<&Unswdst1Policy> {
        self.planner.as_deref().map(Unswdst1Team::single)
    }

    /// `unswdst1` with two dogs or more: the flock path the drivers follow (its samples).
    pub fn flock_path(&self) -> Option<&[Vec2]> {
        self.planner.as_deref().and_then(Unswdst1Team::flock_path)
    }

    /// `unswdst1` with two dogs or more: dog `dog`'s current collector path (its samples).
    pub fn collector_path(&self, dog: usize) -> Option<&[Vec2]> {
        self.planner.as_deref().and_then(|p| p.collector_path(dog))
    }

    /// Plans the whole team for `w` now with the policy stream `rng` (what the first
    /// `decide` of a step does) and returns the records, one per dog of `w`. Only
    /// `unswdst1` draws from `rng` (its DE seeds); the other strategies are as
    /// [`plan`](Self::plan).
    pub fn plan_with_rng(&mut self, w: &WorldView<'_>, rng: &mut ChaCha8Rng) -> &[DogRecord] {
        match self.planner.as_deref_mut() {
            Some(p) => p.plan(w, &self.config, rng, &mut self.records, &mut self.commands),
            None => plan(w, &self.config, &mut self.state, &mut self.records),
        }
        self.planned_at = Some(w.step);
        &self.records
    }

    /// The settings.
    pub fn config(&self) -> &TeamConfig {
        &self.config
    }

    /// Plans the whole team for the world `w` now (what the first `decide` of a step does)
    /// and returns the records, one per dog of `w`. `unswdst1` needs a random stream for its
    /// DE seeds: here one seeded with the step number (the simulation's `decide` passes the
    /// policy stream instead; [`plan_with_rng`](Self::plan_with_rng)).
    pub fn plan(&mut self, w: &WorldView<'_>) -> &[DogRecord] {
        let mut rng = ChaCha8Rng::seed_from_u64(w.step);
        self.plan_with_rng(w, &mut rng)
    }
}

impl HerdingPolicy for TeamPolicy {
    fn decide(&mut self, w: &WorldView<'_>, dog: usize, rng: &mut ChaCha8Rng) -> DogCommand {
        if self.planned_at != Some(w.step) || self.records.len() != w.dogs.len() {
            self.plan_with_rng(w, rng);
        }
        if self.planner.is_some() {
            return self
                .commands
                .get(dog)
                .copied()
                .unwrap_or(DogCommand::stay(DogMode::Idle));
        }
        let Some(rec) = self.records.get(dog) else {
            return DogCommand::stay(DogMode::Idle);
        };
        let mode = match rec.role {
            DogRole::Collect => DogMode::Collecting,
            DogRole::Drive => DogMode::Driving,
            DogRole::Idle => DogMode::Idle,
        };
        match rec.target {
            Some(t) if rec.role != DogRole::Idle => {
                let cmd = DogCommand::go(t, mode);
                match self.config.dogs.get(dog).and_then(|p| p.speed) {
                    Some(speed) => cmd.with_step(speed),
                    None => cmd,
                }
            }
            _ => DogCommand::stay(mode),
        }
    }

    fn reset(&mut self) {
        self.state = State::default();
        self.planned_at = None;
        self.records.clear();
        self.commands.clear();
        if let Some(p) = self.planner.as_deref_mut() {
            p.reset();
        }
    }

    fn name(&self) -> &str {
        self.config.strategy.as_str()
    }

    fn dog_records(&self) -> &[DogRecord] {
        &self.records
    }

    fn plan_counters(&self) -> PlanCounters {
        self.planner
            .as_deref()
            .map_or_else(PlanCounters::default, |p| {
                p.plan_counters(self.records.len())
            })
    }
}
