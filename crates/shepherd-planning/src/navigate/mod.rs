//! Moving the dog through a cluttered field without wedging or deadlocking: every move routed
//! round the obstacles, a stall detector, and an escape from the stop rule.
//!
//! A policy decides *where* the dog should go (a collecting point, a driving point, a sample of
//! a planned path); [`Navigator::steer`] turns that into *how* it gets there this step. The
//! model then adds the noise, the obstacles' repulsion and the stop rule as before.

mod route;

pub(crate) use route::{grown, is_direct};
pub use route::{route_step, RouteStep};

use serde::{Deserialize, Serialize};
use shepherd_flock::{ChaCha8Rng, DogCommand, HerdingPolicy, ModelParams, PlanCounters, WorldView};
use shepherd_geom::math::Vec2;

/// Settings of a [`Navigator`]: the `navigation` table of a scenario (`[planner.navigation]`
/// for UNSWDST1, `[navigation]` for the reactive policies). Every field is optional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NavigationConfig {
    /// Route every move round the obstacles grown by `clearance` ([`route_step`]) instead of
    /// heading straight for the target. Where those close every way, the route keeps the
    /// model's obstacle range clear (the gaps the dog can pass: within range of two obstacles
    /// their repulsion, weight 2, outweighs the pull of the target), and only where that
    /// closes every way too, none (the plain obstacles, as `route_step` alone does).
    pub route: bool,
    /// The clearance a route keeps from the obstacles. `None`: the model's obstacle range plus
    /// half a dog step (5.75 by default), so a dog on its route is outside every obstacle's
    /// repulsion. Range `[0, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub clearance: Option<f64>,
    /// Escape the stop rule: after it has held the dog for `escape_after` consecutive steps
    /// while the policy wanted to move, the dog backs off for `escape_steps` steps, away from
    /// the sheep that hold it ([`WorldView::away_from_close_sheep`]), ignoring the rule.
    pub escape: bool,
    /// Consecutive held steps before an escape (10). Range `1..=1_000_000`.
    pub escape_after: u64,
    /// Steps an escape lasts (4: 6 units at the default `δ_s`, beyond the 3·r_a = 6 stop
    /// distance from a sheep the dog touched). Range `1..=1_000_000`.
    pub escape_steps: u64,
    /// After an escape, for this many steps (40) the route also goes round every nearby
    /// sheep's stop disc (radius: the stop distance + `δ_s/2`), and a target inside one is
    /// moved to its edge: the dog walks round the sheep that pinned it to their far side
    /// instead of straight back into them. `0`: no detour. Range `0..=1_000_000`.
    pub detour_steps: u64,
    /// A stall is `stall_steps` consecutive steps (25) in which the dog, told to move, stays
    /// within `2·δ_s` of one point; the navigator counts it and its policy may replan
    /// ([`Navigator::take_stall`]). Range `1..=1_000_000`.
    pub stall_steps: u64,
}

impl Default for NavigationConfig {
    fn default() -> Self {
        Self::robust()
    }
}

impl NavigationConfig {
    /// Largest value of the step counts.
    pub const MAX_STEPS: u64 = 1_000_000;
    /// Largest clearance.
    pub const MAX_CLEARANCE: f64 = 1e6;

    /// Routing and escape on (UNSWDST1's default).
    pub fn robust() -> Self {
        Self {
            route: true,
            clearance: None,
            escape: true,
            escape_after: 10,
            escape_steps: 4,
            detour_steps: 40,
            stall_steps: 25,
        }
    }

    /// Routing and escape off: the published reactive behaviour (the reactive policies'
    /// default); the stall detector still counts.
    pub fn published() -> Self {
        Self {
            route: false,
            escape: false,
            ..Self::robust()
        }
    }

    /// The clearance for `params`.
    pub fn clearance_for(&self, params: &ModelParams) -> f64 {
        self.clearance
            .unwrap_or(params.obstacle_range + 0.5 * params.dog_step)
    }

    /// Checks the ranges; `Err((field, reason))` names the first bad one.
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        if let Some(c) = self.clearance {
            if !(c.is_finite() && (0.0..=Self::MAX_CLEARANCE).contains(&c)) {
                return Err(("clearance", format!("must be in [0, 1e6], got {c}")));
            }
        }
        for (field, v) in [
            ("escape_after", self.escape_after),
            ("escape_steps", self.escape_steps),
            ("stall_steps", self.stall_steps),
        ] {
            if !(1..=Self::MAX_STEPS).contains(&v) {
                return Err((field, format!("must be in 1..=1000000, got {v}")));
            }
        }
        if self.detour_steps > Self::MAX_STEPS {
            let v = self.detour_steps;
            return Err(("detour_steps", format!("must be in 0..=1000000, got {v}")));
        }
        Ok(())
    }
}

/// What a [`Navigator`] did in one run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct NavigationStats {
    /// Steps on which the move was routed round an obstacle.
    pub routed_steps: u64,
    /// Steps on which even the plain obstacles left no way (the dog headed straight).
    pub blocked_steps: u64,
    /// Escapes from the stop rule started.
    pub escapes: u64,
    /// Stalls detected.
    pub stalls: u64,
    /// The longest time (steps) the dog, told to move, stayed within `2·δ_s` of one point.
    pub longest_stall: u64,
}

/// The per-dog state of navigation: a policy decides *where* the dog should go, and
/// [`steer`](Self::steer) turns that into this step's move (routed round the obstacles, or an
/// escape from the stop rule). Settings: [`NavigationConfig`].
#[derive(Debug, Clone)]
pub struct Navigator {
    config: NavigationConfig,
    held: u64,
    escape_left: u64,
    detour_left: u64,
    anchor: Option<(Vec2, u64)>,
    stall_pending: bool,
    stats: NavigationStats,
}

impl Navigator {
    /// A navigator with `config` (checked by [`NavigationConfig::validate`] by its owner).
    pub fn new(config: NavigationConfig) -> Self {
        Self {
            config,
            held: 0,
            escape_left: 0,
            detour_left: 0,
            anchor: None,
            stall_pending: false,
            stats: NavigationStats::default(),
        }
    }

    /// The settings.
    pub fn config(&self) -> &NavigationConfig {
        &self.config
    }

    /// What it did since the last [`reset`](Self::reset).
    pub fn stats(&self) -> &NavigationStats {
        &self.stats
    }

    /// Forget the run.
    pub fn reset(&mut self) {
        *self = Self::new(self.config.clone());
    }

    /// Whether a stall was detected since the last call (then cleared): the owner's cue to
    /// replan.
    pub fn take_stall(&mut self) -> bool {
        std::mem::take(&mut self.stall_pending)
    }

    /// This step's command for dog `dog`, given the policy's `cmd`: an escape if the stop rule
    /// has held the dog too long, else `cmd` with its target replaced by the next point of its
    /// route round the obstacles. A command to stay is returned as it is.
    pub fn steer(&mut self, w: &WorldView<'_>, dog: usize, cmd: DogCommand) -> DogCommand {
        let pos = w.dogs[dog];
        let Some(target) = cmd.target else {
            self.held = 0;
            self.anchor = None;
            return cmd;
        };
        self.watch_stall(w, pos);
        if self.config.escape {
            if self.escape_left > 0 {
                self.escape_left -= 1;
                return self.escape(w, dog, cmd);
            }
            if w.dog_must_stop(dog) {
                self.held += 1;
                if self.held >= self.config.escape_after {
                    self.held = 0;
                    self.stats.escapes += 1;
                    self.escape_left = self.config.escape_steps - 1;
                    self.detour_left = self.config.detour_steps;
                    return self.escape(w, dog, cmd);
                }
            } else {
                self.held = 0;
            }
        }
        if !self.config.route {
            return cmd;
        }
        let clearance = self.config.clearance_for(w.params);
        let step = if self.detour_left > 0 {
            self.detour_left -= 1;
            let circles = detour_circles(w, pos, target, clearance);
            route_step(pos, target, &circles, 0.0, w.params.dog_step)
        } else {
            // Where the grown obstacles close every way, the gaps the dog can pass (at least
            // twice the repulsion range: the repulsion's weight 2 outweighs the pull of the
            // target, 1, within range of two obstacles), then the plain obstacles.
            let levels = [w.params.obstacle_range, 0.0];
            route::route_step_with(
                pos,
                target,
                w.obstacles,
                clearance,
                &levels,
                w.params.dog_step,
            )
        };
        match step {
            RouteStep::Direct => cmd,
            RouteStep::Around { next, .. } => {
                self.stats.routed_steps += 1;
                DogCommand {
                    target: Some(next),
                    ..cmd
                }
            }
            RouteStep::Blocked => {
                self.stats.blocked_steps += 1;
                cmd
            }
        }
    }

    /// Whether the dog is walking round the sheep after an escape.
    pub fn is_detouring(&self) -> bool {
        self.detour_left > 0
    }

    /// A step away from the sheep that hold the dog, ignoring the stop rule.
    fn escape(&self, w: &WorldView<'_>, dog: usize, cmd: DogCommand) -> DogCommand {
        let away = w.away_from_close_sheep(dog);
        DogCommand {
            target: Some(w.dogs[dog] + away * (2.0 * w.params.dog_step).max(1.0)),
            ..cmd
        }
        .ignoring_stop_rule()
    }

    /// The stall detector: an anchor point and the step it was set; a dog more than `2·δ_s`
    /// from the anchor moves it.
    fn watch_stall(&mut self, w: &WorldView<'_>, pos: Vec2) {
        let radius = 2.0 * w.params.dog_step;
        let (anchor, since) = match self.anchor {
            Some((a, t)) if a.distance(pos) <= radius => (a, t),
            _ => (pos, w.step),
        };
        self.anchor = Some((anchor, since));
        let stalled_for = w.step - since;
        self.stats.longest_stall = self.stats.longest_stall.max(stalled_for);
        if stalled_for > 0 && stalled_for.is_multiple_of(self.config.stall_steps) {
            self.stats.stalls += 1;
            self.stall_pending = true;
        }
    }
}

/// The most sheep a detour goes round (the nearest to the dog).
const MAX_DETOUR_SHEEP: usize = 64;

/// The circles a detour goes round: the obstacles grown by `clearance`, and the stop discs
/// (stop distance + `δ_s/2`) of the sheep within `|target − dog| + stop distance` of the dog
/// (the nearest [`MAX_DETOUR_SHEEP`]).
fn detour_circles(
    w: &WorldView<'_>,
    dog: Vec2,
    target: Vec2,
    clearance: f64,
) -> Vec<shepherd_geom::Circle> {
    use shepherd_geom::Circle;
    let disc = w.params.stop_distance() + 0.5 * w.params.dog_step;
    let reach = dog.distance(target) + disc;
    let mut near: Vec<(f64, Vec2)> = w
        .sheep
        .iter()
        .map(|&s| (s.distance_squared(dog), s))
        .filter(|&(d2, _)| d2 < reach * reach)
        .collect();
    // Total order on the distances (all finite), ties by position order of the slice: the
    // sort is stable.
    near.sort_by(|a, b| a.0.total_cmp(&b.0));
    near.truncate(MAX_DETOUR_SHEEP);
    w.obstacles
        .iter()
        .filter(|o| o.radius > 0.0)
        .map(|o| Circle::new(o.center, o.radius + clearance))
        .chain(near.into_iter().map(|(_, s)| Circle::new(s, disc)))
        .collect()
}

/// Any policy with its moves steered by a [`Navigator`] per dog: how the reactive policies
/// (Strömbom's, UNSWDST) get routing and the stop-rule escape as an option (a scenario's
/// `[navigation]` section), their published behaviour staying the default.
///
/// ```
/// use shepherd_flock::UnswdstPolicy;
/// use shepherd_planning::{Navigated, NavigationConfig};
///
/// let policy = Navigated::new(UnswdstPolicy, NavigationConfig::robust());
/// assert_eq!(shepherd_flock::HerdingPolicy::name(&policy), "unswdst");
/// ```
#[derive(Debug, Clone)]
pub struct Navigated<P> {
    inner: P,
    config: NavigationConfig,
    navigators: Vec<Navigator>,
}

impl<P> Navigated<P> {
    /// `inner`, steered with `config` (check it with [`NavigationConfig::validate`]).
    pub fn new(inner: P, config: NavigationConfig) -> Self {
        Self {
            inner,
            config,
            navigators: Vec::new(),
        }
    }

    /// The wrapped policy.
    pub fn inner(&self) -> &P {
        &self.inner
    }

    /// The navigator of dog `dog`, once it has decided.
    pub fn navigator(&self, dog: usize) -> Option<&Navigator> {
        self.navigators.get(dog)
    }
}

impl<P: HerdingPolicy> HerdingPolicy for Navigated<P> {
    fn decide(&mut self, w: &WorldView<'_>, dog: usize, rng: &mut ChaCha8Rng) -> DogCommand {
        let cmd = self.inner.decide(w, dog, rng);
        while self.navigators.len() <= dog {
            self.navigators.push(Navigator::new(self.config.clone()));
        }
        let nav = &mut self.navigators[dog];
        let cmd = nav.steer(w, dog, cmd);
        nav.take_stall();
        cmd
    }

    fn reset(&mut self) {
        self.inner.reset();
        self.navigators.clear();
    }

    fn name(&self) -> &str {
        self.inner.name()
    }

    fn plan_counters(&self) -> PlanCounters {
        self.inner.plan_counters()
    }

    /// The inner policy's records (a team's targets before the navigator steered them).
    fn dog_records(&self) -> &[shepherd_flock::DogRecord] {
        self.inner.dog_records()
    }
}

/// The collecting point behind sheep `k` for a push along the sheep's own way back to the
/// flock: `r_a` behind the sheep on the line from the point `2·r_a` along the sheep's route to
/// the GCM round the obstacles grown by `clearance` ([`route_step`]), instead of the straight
/// line from the GCM ([`ModelParams::collecting_point`] with that point for the GCM). With
/// nothing in the way it is the model's collecting point.
///
/// Why: a sheep cannot be pushed through a gap narrower than twice the obstacles' repulsion
/// range (the obstacles push it back harder than the dog pushes it on), so a sheep in a pocket
/// between two close obstacles, collected straight toward the GCM beyond the gap, is pushed
/// into the pocket's end for good (issue 16's dense layouts).
pub fn routed_collecting_point(w: &WorldView<'_>, k: usize, clearance: f64) -> Vec2 {
    let sheep = w.sheep[k];
    let r_a = w.params.sheep_sheep_range;
    match route_step(sheep, w.gcm, w.obstacles, clearance, 2.0 * r_a) {
        RouteStep::Around { next, .. } => w.params.collecting_point(sheep, next),
        RouteStep::Direct | RouteStep::Blocked => w.collecting_point(k),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_world::view;
    use shepherd_flock::{Goal, SuccessCriterion};
    use shepherd_geom::Circle;

    /// A goal far from everything (the navigator never looks at it).
    fn far_goal() -> Goal {
        Goal {
            region: Circle::new(Vec2::new(1000.0, 1000.0), 1.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 10,
        }
    }

    #[test]
    fn a_sheep_behind_a_narrow_gap_is_collected_round_the_obstacles() {
        // Two obstacles 4 apart edge to edge between the sheep (south) and the flock (north).
        let obstacles = [
            Circle::new(Vec2::new(-12.0, 0.0), 10.0),
            Circle::new(Vec2::new(12.0, 0.0), 10.0),
        ];
        let mut sheep = vec![Vec2::new(0.0, -12.0)];
        sheep.extend((0..9).map(|i| Vec2::new(f64::from(i % 3), 60.0 + f64::from(i / 3))));
        let (params, goal) = (ModelParams::default(), far_goal());
        let dog = [Vec2::new(0.0, -40.0)];
        let w = view(&sheep, &dog, &obstacles, &params, &goal, 0);
        let straight = w.collecting_point(0);
        // Straight: r_a = 2 below the sheep, pushing it north into the gap.
        assert!(
            straight.distance(Vec2::new(0.0, -14.0)) < 0.1,
            "{straight:?}"
        );
        let routed = routed_collecting_point(&w, 0, 5.5);
        // Routed: the push goes along the sheep's way round one obstacle, so it is r_a from
        // the sheep and has turned sideways.
        assert!((routed.distance(sheep[0]) - 2.0).abs() < 1e-9);
        let push = sheep[0] - routed;
        assert!(push.x.abs() > push.y.abs(), "{push:?}");
        // No obstacle in the way: the model's point.
        let clear: [Circle; 0] = [];
        let w = WorldView {
            obstacles: &clear,
            ..w
        };
        assert_eq!(routed_collecting_point(&w, 0, 5.5), w.collecting_point(0));
    }

    #[test]
    fn settings_out_of_range_are_named() {
        assert!(NavigationConfig::robust().validate().is_ok());
        let bad = |c: NavigationConfig| c.validate().unwrap_err().0;
        let r = NavigationConfig::robust;
        assert_eq!(
            bad(NavigationConfig {
                clearance: Some(-1.0),
                ..r()
            }),
            "clearance"
        );
        assert_eq!(
            bad(NavigationConfig {
                clearance: Some(f64::NAN),
                ..r()
            }),
            "clearance"
        );
        assert_eq!(
            bad(NavigationConfig {
                escape_after: 0,
                ..r()
            }),
            "escape_after"
        );
        assert_eq!(
            bad(NavigationConfig {
                escape_steps: 0,
                ..r()
            }),
            "escape_steps"
        );
        assert_eq!(
            bad(NavigationConfig {
                stall_steps: 2_000_000,
                ..r()
            }),
            "stall_steps"
        );
        let p = ModelParams::default();
        assert!((r().clearance_for(&p) - 5.75).abs() < 1e-12);
        let c = NavigationConfig {
            clearance: Some(2.0),
            ..r()
        };
        assert!((c.clearance_for(&p) - 2.0).abs() < 1e-12);
        let published = NavigationConfig::published();
        assert!(!published.route && !published.escape);
        // detour_steps may be 0 (no detour) and up to MAX_STEPS.
        let max = NavigationConfig::MAX_STEPS;
        assert!(NavigationConfig {
            detour_steps: 0,
            ..r()
        }
        .validate()
        .is_ok());
        assert!(NavigationConfig {
            detour_steps: max,
            ..r()
        }
        .validate()
        .is_ok());
        assert_eq!(
            bad(NavigationConfig {
                detour_steps: max + 1,
                ..r()
            }),
            "detour_steps"
        );
    }

    #[test]
    fn a_navigator_keeps_its_settings_and_reset_forgets_the_run() {
        let config = NavigationConfig {
            escape_after: 3,
            ..NavigationConfig::robust()
        };
        let mut nav = Navigator::new(config.clone());
        assert_eq!(nav.config(), &config);
        // A dog held by the stop rule (a sheep 1 away) that wants to move: an escape on the
        // third held step, then the detour.
        let sheep = [Vec2::new(1.0, 0.0)];
        let (params, goal) = (ModelParams::default(), far_goal());
        let w = view(&sheep, &[Vec2::ZERO], &[], &params, &goal, 0);
        let go = DogCommand::go(Vec2::new(10.0, 0.0), shepherd_flock::DogMode::Collecting);
        for step in 0..3 {
            let cmd = nav.steer(&WorldView { step, ..w }, 0, go);
            assert_eq!(cmd.ignore_stop_rule, step == 2, "step {step}");
        }
        assert_eq!(nav.stats().escapes, 1);
        assert!(nav.is_detouring());
        // The escape lasts escape_steps (4) steps in all, held or not.
        for step in 3..6 {
            assert!(nav.steer(&WorldView { step, ..w }, 0, go).ignore_stop_rule);
        }
        // Then the stop rule counts again from zero: held on step 6, no escape.
        assert!(
            !nav.steer(&WorldView { step: 6, ..w }, 0, go)
                .ignore_stop_rule
        );
        // Away from the sheep the detour runs out after detour_steps (40) decisions in all
        // (one was spent on step 6).
        let free = [Vec2::new(0.0, 50.0)];
        for step in 7..46 {
            assert!(nav.is_detouring(), "step {step}");
            let _ = nav.steer(
                &WorldView {
                    step,
                    dogs: &free,
                    ..w
                },
                0,
                go,
            );
        }
        assert!(!nav.is_detouring());
        // The dog has not moved since step 7 while told to: a stall every stall_steps (25),
        // on steps 32 and 57, each reported once.
        assert_eq!(nav.stats().stalls, 1);
        assert!(nav.take_stall());
        assert!(!nav.take_stall());
        for step in 46..=57 {
            let _ = nav.steer(
                &WorldView {
                    step,
                    dogs: &free,
                    ..w
                },
                0,
                go,
            );
        }
        assert_eq!(nav.stats().stalls, 2);
        assert_eq!(nav.stats().longest_stall, 50);
        assert!(nav.take_stall());
        nav.reset();
        assert_eq!(nav.stats(), &NavigationStats::default());
        assert!(!nav.is_detouring() && !nav.take_stall());
        assert_eq!(nav.config(), &config);
    }

    /// A policy that reports plans, for the wrapper's forwarding.
    struct Planner;
    impl HerdingPolicy for Planner {
        fn decide(&mut self, w: &WorldView<'_>, _: usize, _: &mut ChaCha8Rng) -> DogCommand {
            w.unswdst_command()
        }
        fn name(&self) -> &str {
            "planner"
        }
        fn plan_counters(&self) -> PlanCounters {
            PlanCounters {
                stage2_started_at: Some(3),
                stage1_plans: 2,
                stage2_plans: 5,
                planner_evaluations: 70,
            }
        }
    }

    #[test]
    fn the_wrapper_reports_the_inner_policy_plan_counters() {
        let nav = Navigated::new(Planner, NavigationConfig::default());
        assert_eq!(nav.plan_counters(), Planner.plan_counters());
        assert_eq!(nav.name(), "planner");
    }
}
