//! The UNSWDST1 herding policy: the paper's two-stage DE framework as a
//! [`shepherd_flock::HerdingPolicy`].

mod around;
mod config;
mod driving;
mod flock_path;
mod lookahead;

pub use config::{ResolvedSettings, Stage1Aim, Stage1Pace, Unswdst1Config};
pub use driving::{place_driving_point, DrivingPointRule};

use crate::bounds::FieldBounds;
use crate::error::{PolicyError, PolicyErrorKind};
use crate::navigate::{routed_collecting_point, NavigationStats, Navigator};
use crate::planner::{PlanReport, PlannerConfig, Stage1Scene, Stage2Scene};
use flock_path::exact_flock_path;
use rand::RngExt;
use shepherd_de::{feasibility_cmp, Evaluation};
use shepherd_flock::{
    flock_spread, unswdst_collect_target, ChaCha8Rng, DogCommand, DogMode, Field, HerdingPolicy,
    PlanCounters, WorldView,
};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// The two stages of the framework (and where the policy is).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PlanStage {
    /// Stage 1: the dog's path to the driving point, around the sheep's safety circles.
    Stage1,
    /// Stage 2: the flock's path from its GCM to the goal, followed as sub-goals.
    Stage2,
}

/// One DE plan made by the policy, with what a report needs to draw it.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyPlan {
    /// Which stage.
    pub stage: PlanStage,
    /// The simulation step at which it was made.
    pub step: u64,
    /// Start of the path (stage 1: the dog; stage 2: the GCM).
    pub start: Vec2,
    /// End of the path (stage 1: the driving point; stage 2: the goal's centre).
    pub target: Vec2,
    /// Stage 1: the sheep's safety radius; stage 2: the flock radius `R` kept clear of the
    /// obstacles.
    pub radius: f64,
    /// The obstacles as the DE saw them (stage 1: inflated by the clearance, or plain on the
    /// retry; stage 2: plain).
    pub obstacles: Vec<Circle>,
    /// The sheep at planning time.
    pub sheep: Vec<Vec2>,
    /// The DE seed (drawn from the policy's RNG stream).
    pub seed: u64,
    /// The DE's result: way-points, sampled path, length, violation.
    pub report: PlanReport,
    /// The policy follows the exact shortest path instead of the DE's, which was infeasible
    /// or longer than [`Unswdst1Config::stage2_exact_fallback`] (stage 2) or
    /// [`Unswdst1Config::stage1_exact_fallback`] (stage 1) times it.
    pub followed_exact: bool,
}

impl PolicyPlan {
    /// The sampled path (start to target).
    pub fn samples(&self) -> &[Vec2] {
        &self.report.samples
    }

    /// The DE way-points.
    pub fn waypoints(&self) -> &[Vec2] {
        &self.report.waypoints
    }

    /// Length of the sampled path.
    pub fn length(&self) -> f64 {
        self.report.length
    }

    /// Whether the path is feasible (violation 0).
    pub fn is_feasible(&self) -> bool {
        self.report.is_feasible()
    }

    /// The circles and clearance of the exact reference among what the DE saw: stage 1, a
    /// circle of `radius` round each sheep and the obstacles, clearance 0; stage 2, the
    /// obstacles with clearance `radius`.
    pub fn exact_circles(&self) -> (Vec<Circle>, f64) {
        match self.stage {
            PlanStage::Stage1 => (
                self.sheep
                    .iter()
                    .map(|&s| Circle::new(s, self.radius))
                    .chain(self.obstacles.iter().copied())
                    .collect(),
                0.0,
            ),
            PlanStage::Stage2 => (self.obstacles.clone(), self.radius),
        }
    }

    /// The exact shortest path from `start` to `target` among
    /// [`exact_circles`](Self::exact_circles) (as `shepherd plan` reports it).
    ///
    /// # Errors
    /// [`ExactError`](crate::ExactError) when it does not exist (an end inside a circle, too
    /// many circles).
    pub fn exact(&self) -> Result<crate::ExactPath, crate::ExactError> {
        let (circles, offset) = self.exact_circles();
        crate::exact_shortest_path(self.start, self.target, &circles, offset)
    }
}

/// Counters of one run (cleared by [`HerdingPolicy::reset`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Unswdst1Stats {
    /// Stage-1 DE runs (each of `stage1_restarts`, and a retry with the plain obstacles, counts).
    pub stage1_plans: u64,
    /// Stage-2 DE runs.
    pub stage2_plans: u64,
    /// Objective evaluations of every optimiser run (both stages; [`PlanReport::evaluations`]
    /// summed). The exact fallback's paths evaluate nothing.
    pub planner_evaluations: u64,
    /// Stage-1 DE runs whose best path was infeasible.
    pub stage1_infeasible: u64,
    /// Stage-2 DE runs whose best path was infeasible (the policy follows it anyway, unless
    /// the exact fallback has a path: it is the least-violation path the DE found).
    pub stage2_infeasible: u64,
    /// Stage-2 plans where the policy followed the exact shortest path instead of the DE's
    /// ([`Unswdst1Config::stage2_exact_fallback`]).
    pub stage2_exact_paths: u64,
    /// Stage-1 plans where the policy followed the exact shortest path instead of the DE's
    /// ([`Unswdst1Config::stage1_exact_fallback`]).
    pub stage1_exact_paths: u64,
    /// Stage-1 replans because some sheep came within the safety radius of the path's end.
    pub replan_end_invalid: u64,
    /// Stage-1 replans because some sheep came within `safety_radius − path_slack` of the
    /// path still ahead.
    pub replan_path_intruded: u64,
    /// Stage-1 replans because the dog was farther than `off_path_distance` from the path.
    pub replan_off_path: u64,
    /// Stage-2 replans because the GCM strayed from the path.
    pub replan_stray: u64,
    /// Stage-2 replans because the path ahead was infeasible for the current flock radius.
    pub replan_infeasible: u64,
    /// Stage-2 replans because the flock radius shrank below `stage2_shrink_replan` of the
    /// radius the path was planned with.
    pub replan_shrunk: u64,
    /// Replans (either stage) because the navigator saw the dog stall.
    pub replan_stalled: u64,
    /// Stage-1 attempts given up because the dog was inside a sheep's safety circle.
    pub dog_in_safety_circle: u64,
    /// Stage-1 attempts given up because no driving point fitted.
    pub no_driving_point: u64,
    /// Whether stage 1 ran out of time ([`Unswdst1Config::stage1_timeout_factor`]) and
    /// stage 2 started without the dog at the driving point.
    pub stage1_timed_out: bool,
    /// Plans that returned an error (not expected; the policy then falls back to UNSWDST).
    pub plan_errors: u64,
    /// Steps decided by the UNSWDST fallback.
    pub fallback_steps: u64,
    /// The step at which stage 2 began, if it did.
    pub stage2_started_at: Option<u64>,
    /// The first step at which the goal was the sub-goal, if it was.
    pub final_approach_at: Option<u64>,
}

/// A sampled path being followed: the samples, their cumulative arc length and how far along
/// the follower is (the index of the sample nearest to it, never decreasing).
#[derive(Debug, Clone, PartialEq)]
struct Tracked {
    samples: Vec<Vec2>,
    cum: Vec<f64>,
    progress: usize,
    /// The next sample to step onto under [`Stage1Pace::OneSamplePerStep`].
    paced: usize,
    /// Under [`Stage1Pace::OneSamplePerStep`] after a replan: the arc length stepped per step
    /// (the first plan's mean sample spacing), and how far along the dog is.
    arc_pace: Option<(f64, f64)>,
}

impl Tracked {
    fn new(samples: Vec<Vec2>) -> Self {
        let mut cum = Vec::with_capacity(samples.len());
        let mut s = 0.0;
        cum.push(0.0);
        for w in samples.windows(2) {
            s += w[0].distance(w[1]);
            cum.push(s);
        }
        Self {
            samples,
            cum,
            progress: 0,
            paced: 1,
            arc_pace: None,
        }
    }

    /// The next sample of the one-sample-per-step pace (the end once there), and moves on.
    fn next_paced(&mut self) -> Vec2 {
        if let Some((step, at)) = self.arc_pace {
            let at = at + step;
            self.arc_pace = Some((step, at));
            return self.point_at_arc(at).unwrap_or_else(|| self.end());
        }
        let k = self.paced.min(self.samples.len() - 1);
        self.paced = k + 1;
        self.samples[k]
    }

    fn end(&self) -> Vec2 {
        self.samples[self.samples.len() - 1]
    }

    /// The sample nearest to `p` among those from the current progress on (first on ties);
    /// becomes the new progress.
    fn advance(&mut self, p: Vec2) -> usize {
        let mut best = (self.progress, f64::INFINITY);
        for (j, q) in self.samples.iter().enumerate().skip(self.progress) {
            let d2 = q.distance_squared(p);
            if d2 < best.1 {
                best = (j, d2);
            }
        }
        self.progress = best.0;
        best.0
    }

    /// Pure pursuit: the first sample after `i` at least `ahead` from sample `i`, else the end.
    fn pursuit_target(&self, i: usize, ahead: f64) -> Vec2 {
        let from = self.samples[i];
        self.samples[i + 1..]
            .iter()
            .copied()
            .find(|q| q.distance(from) >= ahead)
            .unwrap_or_else(|| self.end())
    }

    /// The point at arc length `s` from the start, or `None` if `s` is at or past the end.
    fn point_at_arc(&self, s: f64) -> Option<Vec2> {
        let total = self.cum[self.cum.len() - 1];
        if s >= total {
            return None;
        }
        let j = self.cum.partition_point(|&c| c < s);
        if j == 0 {
            return Some(self.samples[0]);
        }
        let (c0, c1) = (self.cum[j - 1], self.cum[j]);
        let t = if c1 > c0 { (s - c0) / (c1 - c0) } else { 0.0 };
        Some(self.samples[j - 1].lerp(self.samples[j], t))
    }
}

/// A plan's result as the DE's evaluation, for the feasibility order.
fn evaluation(report: &PlanReport) -> Evaluation {
    Evaluation {
        objective: report.length,
        violation: report.violation,
    }
}

/// Why a path is to be replanned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Trigger {
    EndInvalid,
    PathIntruded,
    OffPath,
    Stray,
    Infeasible,
    Shrunk,
    Stalled,
}

/// The paper's UNSWDST1: UNSWDST with the two-stage DE path planner (paper, "Two-Phase
/// Framework"; the gaps it leaves are in `docs/model.md`, section *UNSWDST1, the two-stage
/// planner*, and the decisions in the crate README's "Decisions").
///
/// **Stage 1** (mode [`DogMode::FollowingPath`]). The driving point is placed by
/// [`place_driving_point`] (on the ray from the goal through the GCM, `R_flock + r_safety +
/// margin` from the GCM, turned by ±k·10° if outside the field or an inflated obstacle), so the
/// end of the stage-1 problem is ≥ `r_safety + margin` from every sheep. The dog's path to it is
/// planned by [`Stage1Scene`] among every sheep's safety circle (radius
/// [`Unswdst1Config::safety_radius`], default `r_s`) and the obstacles inflated by
/// [`Unswdst1Config::obstacle_clearance`], way-points searched in the field grown by
/// [`Unswdst1Config::stage1_search_margin`] (open field: `safety_radius + clearance`, which
/// contains the shortest path; a paddock: the field); an infeasible plan is retried once with the plain
/// obstacles, and an infeasible retry counts as "no stage-1 path". The dog follows the sampled
/// path by pure pursuit: each step it heads for the first sample at least `δ_s` beyond the
/// sample nearest to it (nearest among the samples not yet passed); the model adds the noise.
/// It has arrived when it is within `arrival_tolerance` (`2·δ_s`) of the path's end; stage 2
/// starts on that step. Replan (at most every `stage1_replan_interval` steps) when some sheep is
/// within `r_safety` of the path's end, within `r_safety − path_slack` of a sample still ahead,
/// or when the dog is farther than `off_path_distance` from its nearest sample.
///
/// **Fallback** (modes of UNSWDST: [`DogMode::Collecting`] / [`DogMode::Driving`]). When the
/// dog is inside a sheep's safety circle (no stage-1 path can be feasible), when no driving point
/// fits, or when no feasible stage-1 path is found, the dog does what [`UnswdstPolicy`]
/// would (collect or drive toward the goal). It retries stage 1 every `stage1_replan_interval`
/// steps; and when it is inside a safety circle (in contact with the flock, so stage 1 has
/// nothing left to protect) and UNSWDST would drive, stage 2 starts.
///
/// **Stage 2** (mode [`DogMode::DrivingPath`], or [`DogMode::Collecting`]). The flock's path
/// from the GCM to the goal is planned by [`Stage2Scene`] with the flock radius
/// `R = min(R_flock, f(N)) + pad`, further capped by the clearance of the GCM and of the goal
/// from the obstacles (so both ends are feasible). The sub-goal is the point of the sampled path
/// `r_a·√N + lookahead_extra` (arc length) beyond the sample nearest to the GCM; once that is
/// past the end, the sub-goal is the goal. If UNSWDST, computed toward the sub-goal, says a
/// sheep must be collected, the dog heads for its collecting point; else for the Strömbom
/// driving point toward the sub-goal; when that point is more than 90° round the flock from the
/// dog, the dog walks round the flock instead of through it
/// ([`Unswdst1Config::stage2_go_around`]). Replan (at most every `stage2_replan_interval` steps)
/// when the GCM is farther than `max(R, stray_min)` from its nearest sample, when a sample still
/// ahead is within `r + R` of an obstacle for the current `R`, or when the wanted radius has
/// shrunk below [`Unswdst1Config::stage2_shrink_replan`] of the planned one. The policy never
/// returns to stage 1.
///
/// Every DE seed is drawn from the policy RNG stream the model passes in (`rng.random::<u64>()`),
/// so a run seed fixes the trajectory; [`reset`](HerdingPolicy::reset) clears every state and
/// counter. The policy plans for dog 0; further dogs (not in the paper) act as UNSWDST.
///
/// [`UnswdstPolicy`]: shepherd_flock::UnswdstPolicy
#[derive(Debug, Clone)]
pub struct Unswdst1Policy {
    config: Unswdst1Config,
    planner: PlannerConfig,
    bounds: FieldBounds,
    stage: PlanStage,
    stage1_path: Option<Tracked>,
    last_stage1_attempt: Option<u64>,
    stage2_path: Option<Tracked>,
    /// The flock radius the current stage-2 path was planned with.
    stage2_radius: f64,
    last_stage2_attempt: Option<u64>,
    last_stage1: Option<PolicyPlan>,
    last_stage2: Option<PolicyPlan>,
    stats: Unswdst1Stats,
    navigator: Navigator,
    /// The navigator saw a stall: replan the current stage at the next decision.
    stalled: bool,
    /// The step at which stage 1 gives up ([`Unswdst1Config::stage1_timeout_factor`]), set
    /// by its first feasible plan.
    stage1_deadline: Option<u64>,
    /// The first feasible stage-1 plan's mean sample spacing: the pace of later plans under
    /// [`Stage1Pace::OneSamplePerStep`].
    stage1_spacing: Option<f64>,
    /// The sub-goal of the last stage-2 decision (what the GCM was steered toward), kept for
    /// viewers only: nothing reads it back.
    sub_goal: Option<Vec2>,
    /// The lookahead's state ([`Unswdst1Config::stuck_lookahead`]).
    lookahead: lookahead::Lookahead,
    /// Until this step a walk round the flock routes round its floor (the plain obstacles, or
    /// those grown by their range while `around_floor_until` holds) without trying the grown
    /// ones first ([`AROUND_PLAIN_STEPS`]).
    around_floor_only_until: u64,
    /// Until this step a walk round the flock falls back to the obstacles grown by their
    /// repulsion range, not the plain ones (the dog stalled on the plain route).
    around_floor_until: u64,
}

/// Steps a walk round the flock keeps to the plain obstacles once the grown ones closed every
/// way. Without it the dog chattered: a step along the plain route (the short way round) took
/// it where the grown obstacles left a way open — the long way round, the other direction —
/// and a step along that brought it back (measured: 06-dense N = 80 under Strömbom's
/// parameters, the dog within 3 of one point for 1 400 steps, the flock never driven).
const AROUND_PLAIN_STEPS: u64 = 20;

/// The most circles (sheep plus obstacles) for which stage 1 computes the exact path of its
/// fallback ([`Unswdst1Config::stage1_exact_fallback`]); beyond it the DE's path is followed.
/// The tangent graph is O(n³) and stage 1 may replan every 5 steps: 128 random circles took
/// 8.6 ms (93, Table 2's N = 80 with 13 obstacles, 4.7 ms), while a fuzzed scene with about
/// 220 made 50 steps take 3 s.
const STAGE1_EXACT_MAX_CIRCLES: usize = 128;

/// The box `b` grown to contain `p`.
fn including(b: FieldBounds, p: Vec2) -> FieldBounds {
    FieldBounds::new(b.min.min(p), b.max.max(p))
}

/// The obstacles grown by `clearance` (0: as they are), less those left without area (a path
/// problem rejects them, and they exclude nothing).
fn inflate(obstacles: &[Circle], clearance: f64) -> Vec<Circle> {
    obstacles
        .iter()
        .filter(|o| o.radius + clearance > 0.0)
        .map(|o| Circle::new(o.center, o.radius + clearance))
        .collect()
}

/// Whether some sheep is strictly within `r` of `p`.
fn sheep_within(sheep: &[Vec2], p: Vec2, r: f64) -> bool {
    let r2 = r * r;
    sheep.iter().any(|q| q.distance_squared(p) < r2)
}

/// Distance from `p` to the nearest obstacle boundary (negative inside; +∞ without obstacles).
fn clearance(p: Vec2, obstacles: &[Circle]) -> f64 {
    obstacles
        .iter()
        .map(|o| o.signed_distance(p))
        .fold(f64::INFINITY, f64::min)
}

/// `r`, lowered if need be so that no obstacle's stage-2 violation disc contains any of
/// `points`: the stage-2 problem counts `p` as violating obstacle `o` iff
/// `|p − c|² < (r_o + r)²` (the same operations here), and a radius capped at the clearance
/// `|p − c| − r_o` can put `p` inside by rounding. `r` is returned unchanged unless it would;
/// otherwise it is lowered by `1e-12·max(1, r)`, doubled until the points clear (0 if
/// they never do: a point inside an obstacle).
fn clear_of(r: f64, points: &[Vec2], obstacles: &[Circle]) -> f64 {
    let violates = |r: f64| {
        obstacles.iter().filter(|o| o.radius > 0.0).any(|o| {
            let reach = o.radius + r;
            let reach2 = reach * reach;
            points.iter().any(|p| p.distance_squared(o.center) < reach2)
        })
    };
    if !violates(r) {
        return r;
    }
    let mut delta = 1e-12 * r.max(1.0);
    while delta < r {
        let lower = r - delta;
        if !violates(lower) {
            return lower;
        }
        delta *= 2.0;
    }
    0.0
}

impl Unswdst1Policy {
    /// A policy with `config`, planning inside `field` (the DE's search box for every way-point,
    /// and where the driving point must lie; a plan's box is grown to contain its start and
    /// target if they are outside it, as can happen in an open field).
    ///
    /// # Errors
    /// [`PolicyError`]: an invalid setting or invalid bounds.
    pub fn new(config: Unswdst1Config, field: FieldBounds) -> Result<Self, PolicyError> {
        config.validate()?;
        if !field.is_valid() {
            return Err(PolicyError::new(PolicyErrorKind::InvalidBounds));
        }
        Ok(Self::fresh(config, field))
    }

    /// A policy that has not decided yet, with checked settings.
    fn fresh(config: Unswdst1Config, field: FieldBounds) -> Self {
        Self {
            planner: config.planner(),
            navigator: Navigator::new(config.navigation.clone()),
            config,
            bounds: field,
            stage: PlanStage::Stage1,
            stage1_path: None,
            last_stage1_attempt: None,
            stage2_path: None,
            stage2_radius: 0.0,
            last_stage2_attempt: None,
            last_stage1: None,
            last_stage2: None,
            stats: Unswdst1Stats::default(),
            stalled: false,
            stage1_deadline: None,
            stage1_spacing: None,
            sub_goal: None,
            lookahead: lookahead::Lookahead::default(),
            around_floor_only_until: 0,
            around_floor_until: 0,
        }
    }

    /// The settings.
    pub fn config(&self) -> &Unswdst1Config {
        &self.config
    }

    /// The field (the planner's search box).
    pub fn field(&self) -> FieldBounds {
        self.bounds
    }

    /// The stage the policy is in.
    pub fn stage(&self) -> PlanStage {
        self.stage
    }

    /// The last stage-1 plan of this run (the retry, if the first was infeasible).
    pub fn last_stage1_plan(&self) -> Option<&PolicyPlan> {
        self.last_stage1.as_ref()
    }

    /// The last stage-2 plan of this run.
    pub fn last_stage2_plan(&self) -> Option<&PolicyPlan> {
        self.last_stage2.as_ref()
    }

    /// The sub-goal of the last stage-2 decision: the point on the stage-2 path (or the goal,
    /// on the final approach) the dog drove the flock toward; `None` before stage 2 or when the
    /// last decision was the UNSWDST fallback. For viewers (`shepherd view`); reading it does
    /// not change the run.
    pub fn current_sub_goal(&self) -> Option<Vec2> {
        self.sub_goal
    }

    /// The counters of this run.
    pub fn stats(&self) -> &Unswdst1Stats {
        &self.stats
    }

    /// What the navigator did this run (routed steps, escapes, stalls).
    pub fn navigation_stats(&self) -> &NavigationStats {
        self.navigator.stats()
    }

    /// The stage-2 flock radii now: `(wanted, planned)`. Wanted: `min(R_flock, f(N)) + pad`
    /// (no cap if `cap_flock_radius` is off). Planned: the wanted radius capped by the clearance
    /// of the GCM and of the goal from the obstacles (≥ 0), so that both ends of the stage-2
    /// problem are feasible (for an infeasible start the DE's feasibility rules would compare
    /// violations only and ignore the length); where rounding would still leave an end inside
    /// an obstacle's violation disc, lowered by a few ulps until it is not (unchanged
    /// otherwise). An end inside an obstacle (clearance ≤ 0) stays infeasible.
    pub fn stage2_flock_radii(&self, w: &WorldView<'_>) -> (f64, f64) {
        let mut r = flock_spread(w.sheep, w.gcm);
        if self.config.cap_flock_radius {
            r = r.min(w.herd_radius());
        }
        r += self.config.resolved(w.params).flock_radius_pad;
        let goal = w.goal.region.center;
        let planned = r
            .min(clearance(w.gcm, w.obstacles))
            .min(clearance(goal, w.obstacles))
            .max(0.0);
        // The capped radius, lowered (only) where rounding would leave an end infeasible.
        (r, clear_of(planned, &[w.gcm, goal], w.obstacles))
    }

    /// Stage 1 for this step: `Some(command)`, or `None` when stage 2 is to start.
    fn approach(
        &mut self,
        w: &WorldView<'_>,
        s: &ResolvedSettings,
        rng: &mut ChaCha8Rng,
    ) -> Option<DogCommand> {
        let dog = w.dogs[0];
        if self.config.stage1_after_collecting && flock_spread(w.sheep, w.gcm) > w.herd_radius() {
            self.stats.fallback_steps += 1;
            return Some(self.unswdst_command(w));
        }
        if let Some(limit) = self.config.stage1_exit_angle_deg {
            let back = w.gcm - w.goal.region.center;
            let to_dog = dog - w.gcm;
            if back != Vec2::ZERO
                && to_dog != Vec2::ZERO
                && back.angle_to(to_dog).abs().to_degrees() <= limit
            {
                return None;
            }
        }
        if self.stage1_deadline.is_some_and(|t| w.step >= t) {
            self.stats.stage1_timed_out = true;
            return None;
        }
        let mut path = self.stage1_path.take();
        let mut trigger = None;
        if let Some(p) = path.as_mut() {
            let i = p.advance(dog);
            if dog.distance(p.end()) <= s.arrival_tolerance {
                return None;
            }
            trigger = self.stage1_trigger(w, s, p, i);
            if trigger.is_none() && std::mem::take(&mut self.stalled) {
                trigger = Some(Trigger::Stalled);
            }
        }
        let allowed = self
            .last_stage1_attempt
            .is_none_or(|t| w.step - t >= self.config.stage1_replan_interval);
        if (path.is_none() || trigger.is_some()) && allowed {
            match trigger {
                Some(Trigger::EndInvalid) => self.stats.replan_end_invalid += 1,
                Some(Trigger::PathIntruded) => self.stats.replan_path_intruded += 1,
                Some(Trigger::OffPath) => self.stats.replan_off_path += 1,
                Some(Trigger::Stalled) => self.stats.replan_stalled += 1,
                _ => {}
            }
            self.last_stage1_attempt = Some(w.step);
            path = self.make_stage1(w, s, rng);
        }
        if let Some(mut p) = path {
            let i = p.advance(dog);
            let cmd = match self.config.stage1_pace {
                Stage1Pace::DogStep => DogCommand::go(
                    p.pursuit_target(i, w.params.dog_step),
                    DogMode::FollowingPath,
                ),
                Stage1Pace::OneSamplePerStep => {
                    let target = p.next_paced();
                    DogCommand::go(target, DogMode::FollowingPath).with_step(dog.distance(target))
                }
            };
            self.stage1_path = Some(p);
            return Some(cmd);
        }
        let cmd = self.unswdst_command(w);
        if cmd.mode == DogMode::Driving && sheep_within(w.sheep, dog, s.safety_radius) {
            return None;
        }
        self.stats.fallback_steps += 1;
        Some(cmd)
    }

    fn stage1_trigger(
        &self,
        w: &WorldView<'_>,
        s: &ResolvedSettings,
        p: &Tracked,
        i: usize,
    ) -> Option<Trigger> {
        if sheep_within(w.sheep, p.end(), s.safety_radius) {
            return Some(Trigger::EndInvalid);
        }
        let inner = (s.safety_radius - self.config.path_slack).max(0.0);
        let inner2 = inner * inner;
        let ahead = &p.samples[i..];
        if w.sheep
            .iter()
            .any(|q| ahead.iter().any(|a| a.distance_squared(*q) < inner2))
        {
            return Some(Trigger::PathIntruded);
        }
        if w.dogs[0].distance(p.samples[i]) > s.off_path_distance {
            return Some(Trigger::OffPath);
        }
        None
    }

    /// The point the stage-1 driving point faces the flock from ([`Stage1Aim`]): the goal, or
    /// the first sub-goal of the exact flock path at the wanted flock radius (as a stalled
    /// stage 2 would plan it), `r_a·√N + lookahead_extra` along it.
    fn stage1_aim(&self, w: &WorldView<'_>) -> Vec2 {
        let goal = w.goal.region.center;
        if self.config.stage1_aim == Stage1Aim::Goal {
            return goal;
        }
        let (wanted, r) = self.stage2_flock_radii(w);
        let Some(exact) =
            exact_flock_path(w.gcm, goal, w.obstacles, wanted, r, w.params.obstacle_range)
        else {
            return goal;
        };
        let lookahead = self.sub_goal_distance(w);
        if exact.length <= lookahead {
            return goal;
        }
        exact.point_at_arc(lookahead).unwrap_or(goal)
    }

    /// How far along the flock's path its sub-goal lies ahead of the GCM: the driving distance
    /// `r_a·√N` plus [`Unswdst1Config::lookahead_extra`].
    fn sub_goal_distance(&self, w: &WorldView<'_>) -> f64 {
        w.params.sheep_sheep_range * (w.sheep.len() as f64).sqrt() + self.config.lookahead_extra
    }

    /// A stage-1 plan from the dog's position, or `None` (fallback).
    fn make_stage1(
        &mut self,
        w: &WorldView<'_>,
        s: &ResolvedSettings,
        rng: &mut ChaCha8Rng,
    ) -> Option<Tracked> {
        let dog = w.dogs[0];
        let r = s.safety_radius;
        if sheep_within(w.sheep, dog, r) {
            self.stats.dog_in_safety_circle += 1;
            return None;
        }
        let c = s.obstacle_clearance;
        let inflated = inflate(w.obstacles, c);
        let rule = DrivingPointRule {
            safety_radius: r,
            margin: self.config.driving_margin,
            rotation_step_deg: self.config.rotation_step_deg,
            max_rotation_deg: self.config.max_rotation_deg,
        };
        let aim = self.stage1_aim(w);
        let Some(pd) =
            place_driving_point(&rule, w.sheep, aim, &inflated, self.bounds, dog - w.gcm)
        else {
            self.stats.no_driving_point += 1;
            return None;
        };
        let margin = self.config.stage1_search_margin.unwrap_or(match w.field {
            Field::Open => r + c.max(0.0),
            Field::Paddock { .. } => 0.0,
        });
        let grown = FieldBounds::new(
            self.bounds.min - Vec2::splat(margin),
            self.bounds.max + Vec2::splat(margin),
        );
        let bounds = including(including(grown, dog), pd);
        let mut attempts = vec![inflated];
        if c > 0.0 {
            attempts.push(inflate(w.obstacles, 0.0));
        }
        for obstacles in attempts {
            // `stage1_restarts` independent DE runs; the best under the feasibility order
            // (feasible first, then shorter, then less violation) is followed.
            let mut best: Option<(u64, PlanReport)> = None;
            for _ in 0..self.config.stage1_restarts {
                let seed = rng.random::<u64>();
                let report = Stage1Scene {
                    dog,
                    driving_point: pd,
                    sheep: w.sheep,
                    safety_radius: r,
                    obstacles: &obstacles,
                    bounds,
                }
                .plan(&self.planner, seed)
                .inspect_err(|_| self.stats.plan_errors += 1)
                .ok()?;
                self.stats.stage1_plans += 1;
                self.stats.planner_evaluations += report.evaluations as u64;
                let better = best.as_ref().is_none_or(|(_, b)| {
                    feasibility_cmp(&evaluation(&report), &evaluation(b)).is_lt()
                });
                if better {
                    best = Some((seed, report));
                }
            }
            let (seed, report) = best?;
            let mut plan = PolicyPlan {
                followed_exact: false,
                stage: PlanStage::Stage1,
                step: w.step,
                start: dog,
                target: pd,
                radius: r,
                obstacles,
                sheep: w.sheep.to_vec(),
                seed,
                report,
            };
            let samples = self.stage1_samples(&mut plan);
            if !plan.is_feasible() {
                self.stats.stage1_infeasible += 1;
            }
            let feasible = plan.followed_exact || plan.is_feasible();
            self.last_stage1 = Some(plan);
            if feasible {
                let mut path = Tracked::new(samples);
                let length = path.cum[path.cum.len() - 1];
                match self.stage1_spacing {
                    // A replan keeps the dog's pace: stepping one of a short path's P samples
                    // per step would crawl (≈ 0.25 per step measured after a replan 25 from
                    // the driving point).
                    Some(spacing) => path.arc_pace = Some((spacing, 0.0)),
                    None => {
                        self.stage1_spacing = Some(length / (path.samples.len() - 1) as f64);
                    }
                }
                let factor = self.config.stage1_timeout_factor;
                if self.stage1_deadline.is_none() && factor > 0.0 {
                    let need = path.cum[path.cum.len() - 1] / w.params.dog_step.max(1e-9);
                    let steps = (factor * need).ceil() as u64; // saturating cast
                    self.stage1_deadline = Some(w.step.saturating_add(steps).saturating_add(20));
                }
                return Some(path);
            }
        }
        None
    }

    /// The samples stage 1 follows for `plan`: the DE's, or the exact path's resampled to as
    /// many samples ([`Unswdst1Config::stage1_exact_fallback`]; marks the plan
    /// `followed_exact`).
    fn stage1_samples(&mut self, plan: &mut PolicyPlan) -> Vec<Vec2> {
        match self.exact_stage1_samples(plan) {
            Some(samples) => {
                plan.followed_exact = true;
                self.stats.stage1_exact_paths += 1;
                samples
            }
            None => plan.report.samples.clone(),
        }
    }

    /// The exact stage-1 path resampled to the plan's `P` samples at equal arc length, where
    /// the fallback applies to `plan` (at most [`STAGE1_EXACT_MAX_CIRCLES`] circles, a DE
    /// path infeasible or longer than the factor times the exact one).
    fn exact_stage1_samples(&self, plan: &PolicyPlan) -> Option<Vec<Vec2>> {
        let ratio = self.config.stage1_exact_fallback?;
        if plan.sheep.len() + plan.obstacles.len() > STAGE1_EXACT_MAX_CIRCLES {
            return None;
        }
        let exact = plan.exact().ok()?;
        let de = &plan.report;
        if de.is_feasible() && de.length <= ratio * exact.length {
            return None;
        }
        let p = de.samples.len().max(2);
        let step = exact.length / (p - 1) as f64;
        (0..p)
            .map(|i| exact.point_at_arc(step * i as f64))
            .collect()
    }

    fn stage2_trigger(
        &self,
        w: &WorldView<'_>,
        (wanted, planned): (f64, f64),
        p: &Tracked,
        i: usize,
    ) -> Option<Trigger> {
        if w.gcm.distance(p.samples[i]) > wanted.max(self.config.stray_min) {
            return Some(Trigger::Stray);
        }
        if wanted < self.config.stage2_shrink_replan * self.stage2_radius {
            return Some(Trigger::Shrunk);
        }
        let ahead = &p.samples[i..];
        let blocked = w.obstacles.iter().filter(|o| o.radius > 0.0).any(|o| {
            let reach = o.radius + planned;
            ahead
                .iter()
                .any(|a| a.distance_squared(o.center) < reach * reach)
        });
        blocked.then_some(Trigger::Infeasible)
    }

    /// A stage-2 plan from the GCM, or `None` on a plan error.
    ///
    /// `(wanted, r)`: the flock radii ([`stage2_flock_radii`](Self::stage2_flock_radii)); the
    /// DE plans with `r`. With [`Unswdst1Config::stage2_exact_fallback`] set, the exact path
    /// (`exact_flock_path`) replaces the DE's when the DE's is infeasible or longer than the
    /// factor times it, and always when `stalled` (a fresh DE plan from a flock pinned in a
    /// gap threads the same gap).
    fn make_stage2(
        &mut self,
        w: &WorldView<'_>,
        (wanted, r): (f64, f64),
        stalled: bool,
        rng: &mut ChaCha8Rng,
    ) -> Option<Tracked> {
        let goal = w.goal.region.center;
        let bounds = including(including(self.bounds, w.gcm), goal);
        let obstacles = inflate(w.obstacles, 0.0);
        let seed = rng.random::<u64>();
        let report = Stage2Scene {
            gcm: w.gcm,
            goal,
            obstacles: &obstacles,
            flock_radius: r,
            bounds,
        }
        .plan(&self.planner, seed)
        .inspect_err(|_| self.stats.plan_errors += 1)
        .ok()?;
        self.stats.stage2_plans += 1;
        self.stats.planner_evaluations += report.evaluations as u64;
        if !report.is_feasible() {
            self.stats.stage2_infeasible += 1;
        }
        let mut samples = report.samples.clone();
        let mut followed_exact = false;
        if let Some(ratio) = self.config.stage2_exact_fallback {
            if let Some(exact) = exact_flock_path(
                w.gcm,
                goal,
                &obstacles,
                if stalled { wanted } else { r },
                r,
                w.params.obstacle_range,
            ) {
                if stalled || !report.is_feasible() || report.length > ratio * exact.length {
                    samples = exact.polyline(w.params.dog_step.max(1e-3));
                    followed_exact = true;
                    self.stats.stage2_exact_paths += 1;
                }
            }
        }
        self.last_stage2 = Some(PolicyPlan {
            followed_exact,
            stage: PlanStage::Stage2,
            step: w.step,
            start: w.gcm,
            target: goal,
            radius: r,
            obstacles,
            sheep: w.sheep.to_vec(),
            seed,
            report,
        });
        Some(Tracked::new(samples))
    }

    /// Stage 2 for this step.
    fn drive(&mut self, w: &WorldView<'_>, rng: &mut ChaCha8Rng) -> DogCommand {
        let radii = self.stage2_flock_radii(w);
        let (wanted, r) = radii;
        let mut path = self.stage2_path.take();
        let mut trigger = path.as_mut().and_then(|p| {
            let i = p.advance(w.gcm);
            self.stage2_trigger(w, radii, p, i)
        });
        let stalled = std::mem::take(&mut self.stalled);
        if path.is_some() && trigger.is_none() && stalled {
            trigger = Some(Trigger::Stalled);
        }
        // Replans wait until the flock is clear of the obstacles by the wanted radius: a plan
        // from a GCM near an obstacle must use a smaller radius, and may thread a gap the
        // flock cannot pass. A stalled dog does not wait: a flock pinned near an obstacle
        // would never be clear of it.
        let allowed = self
            .last_stage2_attempt
            .is_none_or(|t| w.step - t >= self.config.stage2_replan_interval)
            && (path.is_none() || r >= wanted || stalled);
        if (path.is_none() || trigger.is_some()) && allowed {
            match trigger {
                Some(Trigger::Stray) => self.stats.replan_stray += 1,
                Some(Trigger::Infeasible) => self.stats.replan_infeasible += 1,
                Some(Trigger::Shrunk) => self.stats.replan_shrunk += 1,
                Some(Trigger::Stalled) => self.stats.replan_stalled += 1,
                _ => {}
            }
            self.last_stage2_attempt = Some(w.step);
            if let Some(p) = self.make_stage2(w, radii, stalled, rng) {
                path = Some(p);
                self.stage2_radius = r;
            }
        }
        self.sub_goal = None;
        let Some(mut p) = path else {
            self.stats.fallback_steps += 1;
            return self.unswdst_command(w);
        };
        let i = p.advance(w.gcm);
        let n = w.sheep.len();
        let r_a = w.params.sheep_sheep_range;
        let lookahead = self.sub_goal_distance(w);
        let goal = w.goal.region.center;
        let sub_goal = p.point_at_arc(p.cum[i] + lookahead).unwrap_or_else(|| {
            self.stats.final_approach_at.get_or_insert(w.step);
            goal
        });
        self.stage2_path = Some(p);
        self.sub_goal = Some(sub_goal);
        let collect_radius = self.config.stage2_collect_factor * w.herd_radius();
        let (target, mode) = match unswdst_collect_target(w.sheep, w.gcm, sub_goal, collect_radius)
        {
            Some(k) => {
                let default = self.collecting_point(w, k);
                if self.config.stuck_lookahead {
                    let nav = &self.config.navigation;
                    if let Some(p) = self.lookahead.target(w, k, default, nav, self.bounds) {
                        return DogCommand::go(p, DogMode::Collecting);
                    }
                }
                (default, DogMode::Collecting)
            }
            None => {
                self.lookahead.clear();
                (
                    w.params.driving_point(w.gcm, sub_goal, n),
                    DogMode::DrivingPath,
                )
            }
        };
        if !self.config.stage2_go_around {
            return DogCommand::go(target, mode);
        }
        let radius = flock_spread(w.sheep, w.gcm).min(w.herd_radius()) + 3.0 * r_a;
        let dog = w.dogs[0];
        let nav = &self.config.navigation;
        // From inside the flock's circle the routed walk has no way: the circle holds the dog
        // and every route from it fails, and the dog walked straight through the flock
        // (measured: 31-dense, N = 80, 79 of 80 sheep in the goal when the GCM passed the
        // goal's centre, the driving point flipped and the dog drove the flock out the other
        // side). There the unrouted walk round the circle below takes it out first.
        let outside = dog.distance(w.gcm) >= radius;
        if nav.route && outside && around::beyond_flock(dog, target, w.gcm) {
            // Round the flock and the obstacles together: the circle round the flock alone
            // can run into an obstacle, where the dog, stepping a little further round each
            // step, sits in the obstacle's repulsion (measured: 700 steps on a dense layout).
            // Where the flock's circle and the grown obstacles close every way, the floor (the
            // plain obstacles; the gaps the dog can pass after a stall there); where that
            // closes every way too, through the flock (the navigator still routes that move
            // round the obstacles).
            let clearance = nav.clearance_for(w.params);
            let flock = Circle::new(w.gcm, radius);
            if stalled && w.step < self.around_floor_only_until {
                // Stalled on the plain route (a gap narrower than twice the repulsion range
                // holds the dog at its mouth: 43-near_goal N = 20, 550 steps at an 8.2-wide
                // gap): the gaps it can pass, for a while.
                self.around_floor_only_until = 0;
                self.around_floor_until = w.step + AROUND_PLAIN_STEPS;
            }
            let floor = if w.step < self.around_floor_until {
                w.params.obstacle_range
            } else {
                0.0
            };
            let floor_only = w.step < self.around_floor_only_until;
            let grown = (w.obstacles, clearance);
            let levels = (floor, floor_only);
            if let Some((next, fell)) =
                around::around_route(dog, target, grown, flock, w.params.dog_step, levels)
            {
                if fell {
                    // The grown obstacles closed every way: keep to the floor.
                    self.around_floor_only_until = w.step + AROUND_PLAIN_STEPS;
                }
                return DogCommand::go(next, mode);
            }
            return DogCommand::go(target, mode);
        }
        let turn = 2.0 * w.params.dog_step / radius;
        DogCommand::go(around::around_flock(dog, target, w.gcm, radius, turn), mode)
    }
}

impl Unswdst1Policy {
    /// The collecting point behind sheep `k`: with routing on, behind it on its way back to
    /// the flock round the obstacles ([`routed_collecting_point`]); else the model's.
    fn collecting_point(&self, w: &WorldView<'_>, k: usize) -> Vec2 {
        let nav = &self.config.navigation;
        if nav.route {
            routed_collecting_point(w, k, w.params.obstacle_range + 0.5 * w.params.sheep_step)
        } else {
            w.collecting_point(k)
        }
    }

    /// UNSWDST's move (the fallback), with [`collecting_point`](Self::collecting_point).
    fn unswdst_command(&self, w: &WorldView<'_>) -> DogCommand {
        match w.unswdst_collect_target() {
            Some(k) => DogCommand::go(self.collecting_point(w, k), DogMode::Collecting),
            None => DogCommand::go(w.driving_point(), DogMode::Driving),
        }
    }

    /// Where dog 0 should go this step (before the navigator routes it).
    /// The plan the policy makes for `stage` in world `w` — the one entry to UNSWDST1's
    /// planning, used by the policy itself, `shepherd plan` and the planner-quality tables.
    ///
    /// Stage 1: the driving point placed and the dog's path planned among the sheep's safety
    /// circles and the inflated obstacles (retried with the plain obstacles if infeasible);
    /// stage 2: the flock's path from the GCM to the goal with the planned flock radius
    /// ([`stage2_flock_radii`](Self::stage2_flock_radii)), the exact path followed instead
    /// where the DE's is infeasible or too long ([`PolicyPlan::followed_exact`]). Every DE
    /// seed is drawn from `rng`: pass the simulation's policy stream
    /// ([`shepherd_flock::streams::POLICY`]) of a run's seed to get the plan that run makes.
    /// The plan is also kept as the last plan of its stage, and the run's counters count it.
    ///
    /// `None` when no plan can be made: stage 1 with the dog inside a sheep's safety circle or
    /// no driving point fitting ([`Unswdst1Stats::dog_in_safety_circle`],
    /// [`Unswdst1Stats::no_driving_point`] say which), or a planner error
    /// ([`Unswdst1Stats::plan_errors`]).
    ///
    /// ```
    /// use rand::SeedableRng;
    /// use shepherd_flock::{streams, ChaCha8Rng, Field, Goal, ModelParams, Setup, Simulation};
    /// use shepherd_flock::SuccessCriterion;
    /// use shepherd_geom::{Circle, Vec2};
    /// use shepherd_planning::{FieldBounds, PlanStage, Unswdst1Config, Unswdst1Policy};
    ///
    /// let sheep = (0..10).map(|i| Vec2::new(80.0 + f64::from(i % 5), 80.0 + f64::from(i / 5)));
    /// let setup = Setup {
    ///     params: ModelParams::default(),
    ///     sheep: sheep.collect(),
    ///     dogs: vec![Vec2::ZERO],
    ///     obstacles: vec![Circle::new(Vec2::new(40.0, 40.0), 8.0)],
    ///     field: Field::Open,
    ///     goal: Goal {
    ///         region: Circle::new(Vec2::ZERO, 15.0),
    ///         criterion: SuccessCriterion::AllSheep,
    ///         max_steps: 1000,
    ///     },
    /// };
    /// let sim = Simulation::new(setup, 7)?;
    /// let bounds = FieldBounds::new(Vec2::splat(-50.0), Vec2::splat(150.0));
    /// let mut policy = Unswdst1Policy::new(Unswdst1Config::default(), bounds)?;
    /// let mut rng = ChaCha8Rng::seed_from_u64(7);
    /// rng.set_stream(streams::POLICY);
    /// let plan = policy.plan(&sim.view(), PlanStage::Stage2, &mut rng).expect("a plan");
    /// assert!(plan.is_feasible());
    /// assert_eq!(plan.target, Vec2::ZERO);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn plan(
        &mut self,
        w: &WorldView<'_>,
        stage: PlanStage,
        rng: &mut ChaCha8Rng,
    ) -> Option<&PolicyPlan> {
        match stage {
            PlanStage::Stage1 => {
                let s = self.config.resolved(w.params);
                let before = self.stats.stage1_plans;
                self.make_stage1(w, &s, rng);
                // A DE run counted: `last_stage1` is this call's plan (the retry's, if the
                // first was infeasible).
                let planned = self.stats.stage1_plans > before;
                self.last_stage1.as_ref().filter(|_| planned)
            }
            PlanStage::Stage2 => {
                let radii = self.stage2_flock_radii(w);
                self.make_stage2(w, radii, false, rng)?;
                self.last_stage2.as_ref()
            }
        }
    }

    fn plan_and_decide(&mut self, w: &WorldView<'_>, rng: &mut ChaCha8Rng) -> DogCommand {
        let s = self.config.resolved(w.params);
        if self.stage == PlanStage::Stage1 {
            if let Some(cmd) = self.approach(w, &s, rng) {
                return cmd;
            }
            self.stage = PlanStage::Stage2;
            self.stage1_path = None;
            self.stats.stage2_started_at = Some(w.step);
        }
        self.drive(w, rng)
    }
}

impl HerdingPolicy for Unswdst1Policy {
    fn decide(&mut self, w: &WorldView<'_>, dog: usize, rng: &mut ChaCha8Rng) -> DogCommand {
        if dog != 0 {
            return w.unswdst_command();
        }
        let cmd = self.plan_and_decide(w, rng);
        let cmd = self.navigator.steer(w, 0, cmd);
        if self.navigator.take_stall() {
            self.stalled = true;
        }
        cmd
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.config.clone(), self.bounds);
    }

    fn name(&self) -> &str {
        "unswdst1"
    }

    fn plan_counters(&self) -> PlanCounters {
        PlanCounters {
            stage2_started_at: self.stats.stage2_started_at,
            stage1_plans: self.stats.stage1_plans,
            stage2_plans: self.stats.stage2_plans,
            planner_evaluations: self.stats.planner_evaluations,
        }
    }
}
