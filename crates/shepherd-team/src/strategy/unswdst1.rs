//! **UNSWDST1 for a team** (issue 13 §3): the paper's two-stage DE planner with `M` dogs.
//!
//! One dog (`M = 1`) is the paper's policy, [`Unswdst1Policy`], unchanged: the team asks it
//! for dog 0's command, so a team of one is the single-dog run bit for bit (tested; a dog's
//! `speed`, if set, is its step length wherever the policy leaves the step to the model).
//!
//! With two dogs or more, every step (from the start-of-step world):
//! 0. **The team's stage 1** (`TeamConfig::stage1`, on by default), before anything else:
//!    `M` slots evenly on an arc about the GCM at the single-dog driving point's distance,
//!    `R_flock + safety_radius + driving_margin`, centred on the ray from the goal through the
//!    GCM, its chord the flock's width plus `2·r_a`; dogs and slots paired once, in angle
//!    order, at the first step. Every dog walks a DE path to its slot by the collector rule
//!    below with no stray (so the sheep's circles have the full `safety_radius` unless a dog
//!    starts closer); a dog at the end of its path waits (no step, no noise) while the slots
//!    follow the flock (a slot that moved more than `off_path_distance` from the path's end is
//!    replanned). Nobody collects. Stage 1 ends when every dog is within `arrival_tolerance`
//!    of its path's end, or after `stage1_timeout_factor` × the longest first path's steps
//!    at `δ_s` + 20 steps; stage 2 starts on that step and the team never returns to stage 1.
//! 1. **The flock path (stage 2).** One DE path from the GCM to the goal, planned by the
//!    single-dog policy's own stage-2 planner ([`Unswdst1Policy::plan`] with
//!    [`PlanStage::Stage2`]: its flock radius, its exact fallback). Replanned when there is no
//!    path, and at most every `stage2_replan_interval` steps on a subset of the single-dog
//!    triggers: the GCM farther than `max(R, stray_min)` from its nearest sample, a sample
//!    ahead within `r + R` of an obstacle for the radius wanted now, or the wanted radius
//!    below `stage2_shrink_replan` of the planned one; and at the next step after a driver's
//!    navigator saw a stall (whatever the interval). The path followed is the plan's samples,
//!    or the exact path's polyline when the plan says it follows the exact one.
//! 2. **The sub-goal**: the point `r_a·√N + lookahead_extra` (arc length) beyond the sample
//!    nearest to the GCM, the goal's centre past the end (the single-dog rule).
//! 3. **Roles and slots**: the matching-and-arc rule (`matching_arc`) with the goal replaced by
//!    the sub-goal: UNSWDST's strays toward the sub-goal, collectors matched to the farthest
//!    strays by minimum total distance (Hungarian), at least one driver, drivers on the arc
//!    about the GCM through the driving point toward the sub-goal, paired in angle order.
//!    The drivers head for their slots (mode `DrivingPath`): they follow the flock path
//!    together, the arc turning with the sub-goal.
//! 4. **Collectors (stage 1)**: each collector walks a DE path to its stray's collecting
//!    point ([`collector_circles`] says what it avoids), planned when it becomes a collector
//!    or its stray changes (at once), and at most every `stage1_replan_interval` steps when
//!    the collecting point has moved more than `off_path_distance` from the path's end, the
//!    dog is farther than that from its nearest sample, or its navigator saw a stall. It
//!    follows the path by pure pursuit (the first sample at least `δ_s` beyond the nearest one
//!    not yet passed, mode `FollowingPath`) and, within `arrival_tolerance` of its end, heads
//!    straight for the current collecting point (mode `Collecting`). An infeasible path is
//!    retried once with the plain obstacles and no other paths; infeasible again (or a plan
//!    error), the dog heads straight for the collecting point until the next retry.
//! 5. Every command is steered by the dog's own [`Navigator`] (the scenario's navigation,
//!    UNSWDST1's robust one by default): routed round obstacles, escapes from the stop rule.
//!
//! Not carried over from the single-dog policy: "going round" the flock (tried for the
//! drivers, not kept: see the crate README's measurement), its stage-2 collect factor,
//! stage-1 restarts (one DE run per path), `stage1_after_collecting` and the stage-1 exit
//! angle. Every DE seed is
//! drawn from the policy stream passed to `decide` (`rng.random::<u64>()`), in a fixed order:
//! the flock path first, then the collectors in dog order.

use crate::config::TeamConfig;
use crate::geometry::{arc_slots, drive_frame, lateral_width, pair_in_angle_order};
use crate::strategy::central::{self, Formation};
use crate::strategy::State;
use rand::RngExt;
use shepherd_flock::{
    ChaCha8Rng, Circle, DogCommand, DogMode, DogRecord, DogRole, Field, Goal, HerdingPolicy,
    PlanCounters, Vec2, WorldView,
};
use shepherd_planning::{
    exact_shortest_path, plan as de_plan, FieldBounds, Navigator, PathProblem, PlanStage,
    PlannerConfig, PolicyError, ResolvedSettings, Unswdst1Config, Unswdst1Policy,
};

/// How many circles a collector's path puts along each other collector's path (its samples
/// still ahead, evenly thinned to about this many).
pub const PATH_CIRCLES: usize = 10;

/// The assignment key of stage-1 slot `k` is `STAGE1_KEY + k` (strays are their index).
const STAGE1_KEY: usize = usize::MAX / 2;

/// What a team run under `unswdst1` did (with `M ≥ 2`; a team of one counts in its
/// single-dog policy's [`Unswdst1Policy::stats`]). Collector counters include the team's
/// stage-1 paths (the same planner, with no stray).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Unswdst1TeamStats {
    /// Stage-2 (flock path) plans.
    pub stage2_plans: u64,
    /// Stage-2 replans: the GCM strayed from the path.
    pub replan_stray: u64,
    /// Stage-2 replans: a sample ahead is too close to an obstacle for the flock now.
    pub replan_blocked: u64,
    /// Stage-2 replans: the flock drew together.
    pub replan_shrunk: u64,
    /// Stage-2 replans: a driver stalled.
    pub replan_stalled: u64,
    /// Collector and team stage-1 DE runs, retries included.
    pub collector_plans: u64,
    /// Collector plans made because the dog became a collector or its stray changed.
    pub replan_assignment: u64,
    /// Collector plans made because the path no longer led to the collecting point (moved
    /// end, dog off the path, stall).
    pub replan_drift: u64,
    /// Collector plans left infeasible after the retry (the dog then heads straight).
    pub collector_infeasible: u64,
    /// The team's stage 1 gave up (`stage1_timeout_factor`) before every dog reached its slot.
    pub stage1_timed_out: bool,
    /// The step at which the team's stage 1 ended (every dog at its slot, or the timeout).
    pub stage1_ended_at: Option<u64>,
    /// Plans that failed (an error, e.g. more than `MAX_CIRCLES` circles).
    pub plan_errors: u64,
    /// Objective evaluations of every DE run.
    pub planner_evaluations: u64,
}

/// The flock path being followed.
#[derive(Debug, Clone)]
struct FlockPath {
    points: Vec<Vec2>,
    /// Arc length from the start to each point.
    along: Vec<f64>,
    /// The flock radius it was planned with.
    radius: f64,
}

impl FlockPath {
    fn new(points: Vec<Vec2>, radius: f64) -> Self {
        let mut along = Vec::with_capacity(points.len());
        let mut s = 0.0;
        for (k, &p) in points.iter().enumerate() {
            if k > 0 {
                s += p.distance(points[k - 1]);
            }
            along.push(s);
        }
        Self {
            points,
            along,
            radius,
        }
    }

    /// The index of the point nearest to `p` (the lower index on ties).
    fn nearest(&self, p: Vec2) -> usize {
        nearest_index(&self.points, p)
    }

    /// The point `ahead` (arc length) beyond the point nearest to `p`; `None` past the end.
    fn sub_goal(&self, p: Vec2, ahead: f64) -> Option<Vec2> {
        let k = self.nearest(p);
        let want = self.along[k] + ahead;
        (k..self.points.len())
            .find(|&j| self.along[j] >= want)
            .map(|j| self.points[j])
    }
}

/// The index of the point of `points` nearest to `p` (0 for an empty slice).
fn nearest_index(points: &[Vec2], p: Vec2) -> usize {
    let mut best = (0, f64::INFINITY);
    for (k, q) in points.iter().enumerate() {
        let d = q.distance_squared(p);
        if d < best.1 {
            best = (k, d);
        }
    }
    best.0
}

/// A collector's planned path.
#[derive(Debug, Clone)]
struct CollectorPath {
    /// The sample nearest to the dog among those not yet passed.
    progress: usize,
    samples: Vec<Vec2>,
}

/// One dog's collector state.
#[derive(Debug, Clone, Default)]
struct Collector {
    /// What it was last planned for (its stray; in stage 1, [`STAGE1_KEY`] + its slot), and
    /// when.
    attempt: Option<(usize, u64)>,
    path: Option<CollectorPath>,
}

/// The team's stage 1.
#[derive(Debug, Clone, Default)]
struct Stage1 {
    done: bool,
    /// Each dog's slot index, paired at the first step.
    slots: Vec<usize>,
    deadline: Option<u64>,
}

/// The team planner (the `unswdst1` strategy's state).
#[derive(Debug, Clone)]
pub(crate) struct Unswdst1Team {
    config: Unswdst1Config,
    planner: PlannerConfig,
    bounds: FieldBounds,
    /// The paper's policy: the whole decision for a team of one, the stage-2 planner for more.
    single: Unswdst1Policy,
    flock: Option<FlockPath>,
    last_stage2_attempt: Option<u64>,
    stage2_started_at: Option<u64>,
    /// The team's stage 1: each dog's slot (fixed at its first step), until it ends.
    stage1: Stage1,
    driver_stalled: bool,
    collectors: Vec<Collector>,
    navigators: Vec<Navigator>,
    stalled: Vec<bool>,
    central: State,
    stats: Unswdst1TeamStats,
}

impl Unswdst1Team {
    /// A planner with checked settings.
    pub(crate) fn new(config: Unswdst1Config, bounds: FieldBounds) -> Result<Self, PolicyError> {
        let single = Unswdst1Policy::new(config.clone(), bounds)?;
        Ok(Self {
            planner: config.planner(),
            config,
            bounds,
            single,
            flock: None,
            last_stage2_attempt: None,
            stage2_started_at: None,
            stage1: Stage1::default(),
            driver_stalled: false,
            collectors: Vec::new(),
            navigators: Vec::new(),
            stalled: Vec::new(),
            central: State::default(),
            stats: Unswdst1TeamStats::default(),
        })
    }

    /// Back to the state before the first step.
    pub(crate) fn reset(&mut self) {
        self.single.reset();
        self.flock = None;
        self.last_stage2_attempt = None;
        self.stage2_started_at = None;
        self.stage1 = Stage1::default();
        self.driver_stalled = false;
        self.collectors.clear();
        self.navigators.clear();
        self.stalled.clear();
        self.central = State::default();
        self.stats = Unswdst1TeamStats::default();
    }

    pub(crate) fn stats(&self) -> &Unswdst1TeamStats {
        &self.stats
    }

    pub(crate) fn single(&self) -> &Unswdst1Policy {
        &self.single
    }

    pub(crate) fn plan_counters(&self, m: usize) -> PlanCounters {
        if m <= 1 {
            return self.single.plan_counters();
        }
        PlanCounters {
            stage2_started_at: self.stage2_started_at,
            stage1_plans: self.stats.collector_plans,
            stage2_plans: self.stats.stage2_plans,
            planner_evaluations: self.stats.planner_evaluations,
        }
    }

    /// The flock path being followed (for tests and viewers).
    pub(crate) fn flock_path(&self) -> Option<&[Vec2]> {
        self.flock.as_ref().map(|f| f.points.as_slice())
    }

    /// Dog `dog`'s collector path (for tests and viewers).
    pub(crate) fn collector_path(&self, dog: usize) -> Option<&[Vec2]> {
        self.collectors
            .get(dog)
            .and_then(|c| c.path.as_ref())
            .map(|p| p.samples.as_slice())
    }

    /// Plans every dog of `w`: one record and one command each.
    pub(crate) fn plan(
        &mut self,
        w: &WorldView<'_>,
        team: &TeamConfig,
        rng: &mut ChaCha8Rng,
        records: &mut Vec<DogRecord>,
        commands: &mut Vec<DogCommand>,
    ) {
        let m = w.dogs.len();
        records.clear();
        records.resize(m, DogRecord::default());
        commands.clear();
        commands.resize(m, DogCommand::stay(DogMode::Idle));
        if m == 0 {
            return;
        }
        if m == 1 {
            let cmd = self.single.decide(w, 0, rng);
            // A dog's own speed, where the policy did not set this step's length itself.
            let cmd = match team.dogs.first().and_then(|p| p.speed) {
                Some(speed) if cmd.target.is_some() && cmd.step.is_none() => cmd.with_step(speed),
                _ => cmd,
            };
            commands[0] = cmd;
            records[0] = DogRecord {
                role: match cmd.mode {
                    DogMode::Collecting => DogRole::Collect,
                    DogMode::Idle => DogRole::Idle,
                    _ => DogRole::Drive,
                },
                target: cmd.target,
                ..DogRecord::default()
            };
            return;
        }
        if w.sheep.is_empty() {
            return;
        }
        if self.navigators.len() != m {
            self.navigators = vec![Navigator::new(self.config.navigation.clone()); m];
            self.stalled = vec![false; m];
            self.collectors = vec![Collector::default(); m];
        }
        let s = self.config.resolved(w.params);
        if !team.stage1 {
            self.stage1.done = true;
        }
        if !self.stage1.done && self.approach(w, team, &s, rng, records, commands) {
            return;
        }
        self.update_flock_path(w, rng);
        let ahead = w.params.sheep_sheep_range * (w.sheep.len() as f64).sqrt()
            + self.config.lookahead_extra;
        let sub_goal = self
            .flock
            .as_ref()
            .and_then(|f| f.sub_goal(w.gcm, ahead))
            .unwrap_or(w.goal.region.center);
        let toward = Goal {
            region: Circle::new(sub_goal, w.goal.region.radius),
            ..*w.goal
        };
        let wv = WorldView {
            goal: &toward,
            ..*w
        };
        central::plan(&wv, team, &mut self.central, Formation::Arc, records);
        for (rec, c) in records.iter().zip(&mut self.collectors) {
            if rec.role != DogRole::Collect {
                *c = Collector::default();
            }
        }
        for d in 0..m {
            let rec = records[d];
            let cmd = match (rec.role, rec.sheep, rec.target) {
                (DogRole::Collect, Some(i), Some(target)) => {
                    let (aim, mode) = self.collect(w, &s, d, i, Some(i), target, rng);
                    records[d].target = Some(aim);
                    DogCommand::go(aim, mode)
                }
                (DogRole::Drive, _, Some(slot)) => DogCommand::go(slot, DogMode::DrivingPath),
                _ => DogCommand::stay(DogMode::Idle),
            };
            let cmd = match team.dogs.get(d).and_then(|p| p.speed) {
                Some(speed) if cmd.target.is_some() => cmd.with_step(speed),
                _ => cmd,
            };
            let cmd = self.navigators[d].steer(w, d, cmd);
            if self.navigators[d].take_stall() {
                if rec.role == DogRole::Drive {
                    self.driver_stalled = true;
                } else {
                    self.stalled[d] = true;
                }
            }
            commands[d] = cmd;
        }
    }

    /// The team's stage 1 for this step (see the module's item 0): `true` with every dog's
    /// record and command filled, `false` once it has ended (stage 2 starts on this step).
    fn approach(
        &mut self,
        w: &WorldView<'_>,
        team: &TeamConfig,
        s: &ResolvedSettings,
        rng: &mut ChaCha8Rng,
        records: &mut [DogRecord],
        commands: &mut [DogCommand],
    ) -> bool {
        let m = w.dogs.len();
        if self.stage1.deadline.is_some_and(|t| w.step >= t) {
            self.stats.stage1_timed_out = true;
            return self.end_stage1(w);
        }
        let frame = drive_frame(w);
        let spread = w
            .sheep
            .iter()
            .map(|q| q.distance(w.gcm))
            .fold(0.0, f64::max);
        let radius = spread + s.safety_radius + self.config.driving_margin;
        let half = (lateral_width(w, frame) / 2.0 + w.params.sheep_sheep_range) / radius;
        let width = 2.0 * half.min(1.0).asin();
        let slots = arc_slots(w.gcm, frame, m, radius, width);
        if self.stage1.slots.len() != m {
            self.stage1.slots = pair_in_angle_order(w.dogs, &slots, w.gcm, frame);
        }
        let first = self.stage1.deadline.is_none();
        let mut longest: f64 = 0.0;
        let mut arrived = 0;
        for d in 0..m {
            let k = self.stage1.slots[d];
            let slot = slots[k];
            let (aim, mode) = self.collect(w, s, d, STAGE1_KEY + k, None, slot, rng);
            let path = self.collectors[d].path.as_ref();
            let end = path.and_then(|p| p.samples.last().copied()).unwrap_or(slot);
            longest = longest.max(path.map_or(w.dogs[d].distance(slot), |p| {
                p.samples.windows(2).map(|q| q[0].distance(q[1])).sum()
            }));
            let here = w.dogs[d].distance(end) <= s.arrival_tolerance;
            arrived += usize::from(here);
            records[d] = DogRecord {
                role: DogRole::Drive,
                target: Some(aim),
                slot: Some(k),
                ..DogRecord::default()
            };
            let cmd = if here {
                // At its slot: it waits for the others (no step, no noise).
                DogCommand::stay(DogMode::FollowingPath)
            } else {
                let mode = match mode {
                    DogMode::Collecting => DogMode::Driving,
                    other => other,
                };
                match team.dogs.get(d).and_then(|p| p.speed) {
                    Some(speed) => DogCommand::go(aim, mode).with_step(speed),
                    None => DogCommand::go(aim, mode),
                }
            };
            commands[d] = self.navigators[d].steer(w, d, cmd);
            if self.navigators[d].take_stall() {
                self.stalled[d] = true;
            }
        }
        if arrived == m {
            return self.end_stage1(w);
        }
        if first && self.config.stage1_timeout_factor > 0.0 {
            let steps = self.config.stage1_timeout_factor * longest / w.params.dog_step;
            self.stage1.deadline = Some(w.step + steps.ceil().min(1e15) as u64 + 20);
        }
        true
    }

    /// Ends the team's stage 1: every stage-1 path dropped.
    fn end_stage1(&mut self, w: &WorldView<'_>) -> bool {
        self.stage1.done = true;
        self.stats.stage1_ended_at = Some(w.step);
        for c in &mut self.collectors {
            *c = Collector::default();
        }
        false
    }

    /// Plans or replans the flock path (see the module's rule 1).
    fn update_flock_path(&mut self, w: &WorldView<'_>, rng: &mut ChaCha8Rng) {
        let interval = self.config.stage2_replan_interval;
        let due = self
            .last_stage2_attempt
            .is_none_or(|t| w.step >= t.saturating_add(interval));
        let replan = match &self.flock {
            None => due,
            Some(_) if self.driver_stalled => {
                self.stats.replan_stalled += 1;
                true
            }
            Some(_) if !due => false,
            Some(f) => {
                let (wanted, planning) = self.single.stage2_flock_radii(w);
                let k = f.nearest(w.gcm);
                if w.gcm.distance(f.points[k]) > f.radius.max(self.config.stray_min) {
                    self.stats.replan_stray += 1;
                    true
                } else if f.points[k..].iter().any(|&p| {
                    w.obstacles
                        .iter()
                        .any(|o| p.distance(o.center) < o.radius + planning)
                }) {
                    self.stats.replan_blocked += 1;
                    true
                } else if self.config.stage2_shrink_replan > 0.0
                    && wanted < self.config.stage2_shrink_replan * f.radius
                {
                    self.stats.replan_shrunk += 1;
                    true
                } else {
                    false
                }
            }
        };
        if !replan {
            return;
        }
        self.driver_stalled = false;
        self.last_stage2_attempt = Some(w.step);
        let Some(plan) = self.single.plan(w, PlanStage::Stage2, rng) else {
            self.stats.plan_errors += 1;
            return;
        };
        self.stats.stage2_plans += 1;
        self.stats.planner_evaluations += plan.report.evaluations as u64;
        let points = if plan.followed_exact {
            exact_shortest_path(plan.start, plan.target, &plan.obstacles, plan.radius)
                .map(|p| p.polyline(w.params.dog_step))
                .unwrap_or_else(|_| plan.samples().to_vec())
        } else {
            plan.samples().to_vec()
        };
        if points.is_empty() {
            return;
        }
        self.stage2_started_at.get_or_insert(w.step);
        self.flock = Some(FlockPath::new(points, plan.radius));
    }

    /// Collector `d`'s aim point and mode this step (its stray `i`, collecting point
    /// `target`), planning its path if a rule of the module's item 4 says so.
    #[allow(clippy::too_many_arguments)]
    fn collect(
        &mut self,
        w: &WorldView<'_>,
        s: &ResolvedSettings,
        d: usize,
        key: usize,
        stray: Option<usize>,
        target: Vec2,
        rng: &mut ChaCha8Rng,
    ) -> (Vec2, DogMode) {
        let dog = w.dogs[d];
        let c = &self.collectors[d];
        let assigned = c.attempt.map(|(k, _)| k) == Some(key);
        let due = c
            .attempt
            .is_none_or(|(_, t)| w.step >= t.saturating_add(self.config.stage1_replan_interval));
        let drifted = match &c.path {
            None => true,
            Some(p) => {
                let end = *p.samples.last().unwrap_or(&dog);
                let ahead = &p.samples[p.progress.min(p.samples.len() - 1)..];
                let near = ahead[nearest_index(ahead, dog)];
                end.distance(target) > s.off_path_distance
                    || dog.distance(near) > s.off_path_distance
                    || self.stalled[d]
            }
        };
        if !assigned || (due && drifted) {
            if assigned {
                self.stats.replan_drift += 1;
            } else {
                self.stats.replan_assignment += 1;
            }
            self.stalled[d] = false;
            let path = self.plan_collector(w, s, d, stray, target, rng);
            let c = &mut self.collectors[d];
            c.attempt = Some((key, w.step));
            c.path = path.map(|samples| CollectorPath {
                progress: 0,
                samples,
            });
        }
        let Some(p) = self.collectors[d].path.as_mut() else {
            return (target, DogMode::Collecting);
        };
        let last = p.samples.len() - 1;
        if dog.distance(p.samples[last]) <= s.arrival_tolerance {
            return (target, DogMode::Collecting);
        }
        p.progress += nearest_index(&p.samples[p.progress..], dog);
        // Strictly beyond the nearest sample: never back along the path.
        let aim = p.samples[p.progress + 1..]
            .iter()
            .copied()
            .find(|q| q.distance(dog) >= w.params.dog_step)
            .unwrap_or(target);
        (aim, DogMode::FollowingPath)
    }

    /// A feasible DE path for collector `d` to `target`, or `None` (see item 4).
    fn plan_collector(
        &mut self,
        w: &WorldView<'_>,
        s: &ResolvedSettings,
        d: usize,
        stray: Option<usize>,
        target: Vec2,
        rng: &mut ChaCha8Rng,
    ) -> Option<Vec<Vec2>> {
        let others: Vec<&[Vec2]> = self
            .collectors
            .iter()
            .enumerate()
            .filter(|&(e, _)| e != d)
            .filter_map(|(_, c)| c.path.as_ref().map(|p| &p.samples[p.progress..]))
            .collect();
        let margin = self.config.stage1_search_margin.unwrap_or(match w.field {
            Field::Open => s.safety_radius + s.obstacle_clearance,
            Field::Paddock { .. } => 0.0,
        });
        let grown = FieldBounds::new(
            (self.bounds.min - Vec2::splat(margin))
                .min(w.dogs[d])
                .min(target),
            (self.bounds.max + Vec2::splat(margin))
                .max(w.dogs[d])
                .max(target),
        );
        for attempt in 0..2 {
            let scene = CollectorScene {
                dog: w.dogs[d],
                target,
                stray: stray.unwrap_or(usize::MAX),
                sheep: w.sheep,
                safety_radius: s.safety_radius,
                obstacles: w.obstacles,
                obstacle_clearance: if attempt == 0 {
                    s.obstacle_clearance
                } else {
                    0.0
                },
                other_paths: if attempt == 0 { &others } else { &[] },
                path_radius: 2.0 * w.params.dog_step,
            };
            let circles = collector_circles(&scene);
            let seed = rng.random::<u64>();
            self.stats.collector_plans += 1;
            let report =
                PathProblem::new(w.dogs[d], target, &circles, 0.0, grown, self.planner.path)
                    .map_err(|_| ())
                    .and_then(|problem| de_plan(&problem, &self.planner, seed).map_err(|_| ()));
            match report {
                Err(()) => {
                    self.stats.plan_errors += 1;
                    return None;
                }
                Ok(r) => {
                    self.stats.planner_evaluations += r.evaluations as u64;
                    if r.is_feasible() && !r.samples.is_empty() {
                        return Some(r.samples);
                    }
                }
            }
        }
        self.stats.collector_infeasible += 1;
        None
    }
}

/// What a collector's stage-1 path avoids ([`collector_circles`]).
#[derive(Debug, Clone, Copy)]
pub struct CollectorScene<'a> {
    /// The collector's position (the path's start).
    pub dog: Vec2,
    /// Its stray's collecting point (the path's end).
    pub target: Vec2,
    /// Its stray (an index into `sheep`).
    pub stray: usize,
    /// Every sheep.
    pub sheep: &'a [Vec2],
    /// The planner's sheep safety radius (`r_s` by default).
    pub safety_radius: f64,
    /// The obstacles.
    pub obstacles: &'a [Circle],
    /// How much the obstacles are grown (the planner's `obstacle_clearance`; 0 on the retry).
    pub obstacle_clearance: f64,
    /// The other collectors' current paths (their samples still ahead).
    pub other_paths: &'a [&'a [Vec2]],
    /// The radius of a circle along another collector's path (`2·δ_s`).
    pub path_radius: f64,
}

/// The circles a collector's stage-1 DE path keeps out of:
/// - **the other sheep's safety circles**, every sheep but its stray, of radius
///   `min(safety_radius, 0.9·d_start, 0.9·d_end)` with `d_start`, `d_end` the distances from
///   the path's ends to the nearest of those sheep: the collecting point lies `r_a` behind a
///   stray that is near the flock, well inside the full safety circles (a full radius would
///   make every collector's problem infeasible), so the circles shrink until both ends are
///   outside them; none when a sheep sits on an end;
/// - **its stray's circle**, of radius `min(|stray − end|/2, 0.9·|stray − start|)`, so the path
///   does not cross the stray to reach the far side of it;
/// - **the obstacles**, grown by `obstacle_clearance`, except that an obstacle whose grown disc
///   contains an end of the path is kept as it is;
/// - **the other collectors' paths**: each path's samples still ahead, thinned to about
///   [`PATH_CIRCLES`] evenly spaced ones, as circles of `path_radius`; a circle containing
///   an end of this path is dropped.
///
/// Circles without area are left out. The order: sheep, stray, obstacles, paths.
///
/// ```
/// use shepherd_flock::{Circle, Vec2};
/// use shepherd_team::{collector_circles, CollectorScene};
///
/// // A stray at (50, 0), its collecting point (52, 0); another sheep at (50, 20).
/// let sheep = [Vec2::new(50.0, 0.0), Vec2::new(50.0, 20.0)];
/// let scene = CollectorScene {
///     dog: Vec2::ZERO, target: Vec2::new(52.0, 0.0), stray: 0, sheep: &sheep,
///     safety_radius: 65.0, obstacles: &[], obstacle_clearance: 6.5, other_paths: &[],
///     path_radius: 3.0,
/// };
/// let c = collector_circles(&scene);
/// // The other sheep's circle shrank to 0.9 × its distance to the end, √(2² + 20²).
/// assert!((c[0].radius - 0.9 * 404f64.sqrt()).abs() < 1e-12);
/// // The stray's own circle: half the distance to its collecting point.
/// assert_eq!(c[1], Circle::new(Vec2::new(50.0, 0.0), 1.0));
/// ```
pub fn collector_circles(scene: &CollectorScene<'_>) -> Vec<Circle> {
    let ends = [scene.dog, scene.target];
    let contains_end = |c: &Circle| ends.iter().any(|&p| p.distance(c.center) < c.radius);
    let mut out = Vec::new();
    let nearest = |p: Vec2| {
        scene
            .sheep
            .iter()
            .enumerate()
            .filter(|&(k, _)| k != scene.stray)
            .map(|(_, q)| q.distance(p))
            .fold(f64::INFINITY, f64::min)
    };
    let r = scene
        .safety_radius
        .min(0.9 * nearest(scene.dog))
        .min(0.9 * nearest(scene.target));
    if r > 0.0 && r.is_finite() {
        out.extend(
            scene
                .sheep
                .iter()
                .enumerate()
                .filter(|&(k, _)| k != scene.stray)
                .map(|(_, &q)| Circle::new(q, r)),
        );
    }
    if let Some(&stray) = scene.sheep.get(scene.stray) {
        let r = (0.5 * stray.distance(scene.target)).min(0.9 * stray.distance(scene.dog));
        if r > 0.0 {
            out.push(Circle::new(stray, r));
        }
    }
    for o in scene.obstacles {
        let grown = Circle::new(o.center, o.radius + scene.obstacle_clearance);
        let c = if contains_end(&grown) { *o } else { grown };
        if c.radius > 0.0 {
            out.push(c);
        }
    }
    for path in scene.other_paths {
        let stride = path.len().div_ceil(PATH_CIRCLES).max(1);
        out.extend(
            path.iter()
                .step_by(stride)
                .map(|&p| Circle::new(p, scene.path_radius))
                .filter(|c| c.radius > 0.0 && !contains_end(c)),
        );
    }
    out
}
