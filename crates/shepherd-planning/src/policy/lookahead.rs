//! The lookahead ([`Unswdst1Config::stuck_lookahead`]): where the sheep being collected makes
//! no progress, the dog picks its position by predicting the flock's response with the model
//! itself.
//!
//! Why: under Strömbom's weights a disturbed sheep's attraction to its local centre of mass
//! (`c = 1.05`) outweighs the dog's push (`ρ_s = 1`), so no push turns a sheep more than
//! `asin(ρ_s / c)` ≈ 72° away from the direction of its LCM. A sheep pinned beyond a barrier of
//! close obstacles, whose way back first leads away from the flock, is held by every
//! collecting point the model's rule (or the routed one) gives: pushed straight at the flock it
//! presses into the barrier; pushed along its way out it slides back into the nearest
//! obstacle's range. The forces that can free them are the ones the rules leave out — a push
//! from farther away (the push is a unit vector whatever the distance within `r_s`), from a
//! side the rules never choose, the obstacles' own repulsion — and the simplest way to use
//! them all is to try candidate dog positions in a copy of the world and keep the one after
//! which the way round the obstacles is shortest.
//!
//! The rules (each a constant below):
//! - **Stuck**: the policy collects the same sheep for [`STUCK_STEPS`] steps without it
//!   coming [`PROGRESS`] closer to the GCM (straight-line distance). The lookahead then stays
//!   on until another sheep is collected or the policy drives, a decision finds the policy's
//!   own point scoring within [`HYSTERESIS`] of the best, or the straight line from the sheep
//!   to the GCM is clear of the obstacles grown by their repulsion range.
//! - **Candidates**: offsets from the sheep: the policy's own point's, and the points at
//!   [`stop_disc`] and [`FAR_DISTANCES`] in [`DIRECTIONS`] directions, less those within 1 of an obstacle or
//!   outside the policy's field.
//! - **Prediction**: each candidate is simulated for [`HORIZON`] steps from the current
//!   positions with the run's model parameters, noise and grazing off, headings zero (the
//!   view does not give the model's inertia state in the form the simulation is built from),
//!   the dog heading for the sheep + offset round the sheep's stop disc ([`approach`])
//!   through a [`Navigator`] like the real one, and standing still once within a step of it.
//! - **Score**: the sheep's shortest way to the predicted GCM round the obstacles grown by
//!   their repulsion range (0 once within `f(N)` of the GCM), plus half the summed distances beyond `f(N)` of the other sheep (a candidate that frees
//!   one sheep by scattering the rest scores worse). Lowest wins; ties go to the earlier
//!   candidate; a kept offset stays unless another scores [`HYSTERESIS`] lower.
//! - **Commitment**: the chosen offset is kept for [`COMMIT_STEPS`] steps, then chosen again.
//!
//! No random numbers are drawn, so turning it on does not shift the policy's stream. The same
//! rule for a flock pinned while driving (candidates round the GCM, the GCM's way to the goal
//! as the score) was measured and not kept (planning README, "Lookahead when stuck").

use crate::bounds::FieldBounds;
use crate::exact::exact_shortest_path;
use crate::navigate::{grown, is_direct, route_step, NavigationConfig, Navigator, RouteStep};
use shepherd_flock::{
    ChaCha8Rng, DogCommand, DogMode, Goal, HerdingPolicy, ModelParams, Setup, Simulation, WorldView,
};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// Steps without progress before the lookahead takes over.
pub(crate) const STUCK_STEPS: u64 = 40;
/// Progress (closer to the GCM) that resets the stuck count.
pub(crate) const PROGRESS: f64 = 1.0;
/// Steps each candidate is simulated for.
pub(crate) const HORIZON: u64 = 60;
/// Steps a chosen offset is kept.
pub(crate) const COMMIT_STEPS: u64 = 20;
/// A new choice replaces the kept one only if it scores this much lower (so that the dog does
/// not walk back and forth between candidates whose predictions differ by noise); the
/// policy's own point ends the lookahead if it scores within this of the best.
pub(crate) const HYSTERESIS: f64 = 1.0;
/// Directions round the sheep.
pub(crate) const DIRECTIONS: usize = 16;
/// Candidate distances from the sheep beyond the first, which is the radius of its stop disc
/// ([`stop_disc`]: just outside where the stop rule freezes the dog). The push is a unit
/// vector anywhere within `r_s` (65), so points up to just inside it push as hard: 50 and 62
/// were added on 2026-12-22 (a sheep at the end of a bay on 44-mixed N = 20 is freed from
/// 50–62 away, where no nearer point frees it; the suite 493 → 494 of 500). 24 directions
/// instead of 16 did worse (493).
pub(crate) const FAR_DISTANCES: [f64; 5] = [12.0, 20.0, 35.0, 50.0, 62.0];

/// The radius round a sheep within which the dog's way to a candidate point does not go, and
/// the nearest candidate distance: the stop rule's `dog_stop_factor·r_a` plus a quarter `r_a`
/// (3.25·r_a with the default factor 3).
pub(crate) fn stop_disc(params: &ModelParams) -> f64 {
    (params.dog_stop_factor + 0.25) * params.sheep_sheep_range
}

/// The lookahead's state through a run.
#[derive(Debug, Clone, Default)]
pub(crate) struct Lookahead {
    /// The sheep being collected, its best distance to the GCM and when it was reached.
    tracked: Option<(usize, f64, u64)>,
    /// Whether the lookahead is on for the tracked sheep.
    active: bool,
    /// The chosen offset of the dog from the sheep and the step it was chosen at.
    choice: Option<(Vec2, u64)>,
    /// Decisions made (candidate sets simulated).
    pub(crate) decisions: u64,
}

impl Lookahead {
    /// Forgets the tracked sheep (the policy drives).
    pub(crate) fn clear(&mut self) {
        self.tracked = None;
        self.active = false;
        self.choice = None;
    }

    /// The dog's point while collecting sheep `k` (the policy's own point is `default`), or
    /// `None` to use the default.
    pub(crate) fn target(
        &mut self,
        w: &WorldView<'_>,
        k: usize,
        default: Vec2,
        nav: &NavigationConfig,
        bounds: FieldBounds,
    ) -> Option<Vec2> {
        let d = w.sheep[k].distance(w.gcm);
        let since = match self.tracked {
            Some((j, best, since)) if j == k && d >= best - PROGRESS => since,
            Some((j, ..)) if j == k => {
                self.tracked = Some((k, d, w.step));
                w.step
            }
            _ => {
                self.clear();
                self.tracked = Some((k, d, w.step));
                w.step
            }
        };
        if !self.active && w.step - since >= STUCK_STEPS {
            self.active = true;
        }
        if !self.active {
            return None;
        }
        if is_direct(w.sheep[k], w.gcm, w.obstacles, w.params.obstacle_range) {
            // The straight way is open: the model's push works again.
            self.resume(k, d, w.step);
            return None;
        }
        let s = w.sheep[k];
        if let Some((offset, at)) = self.choice {
            if w.step - at < COMMIT_STEPS {
                return Some(approach(w, k, s + offset));
            }
        }
        self.decisions += 1;
        let kept = self.choice.map(|(offset, _)| offset);
        match best_candidate(w, k, default - s, kept, nav, bounds) {
            Some(offset) => {
                self.choice = Some((offset, w.step));
                Some(approach(w, k, s + offset))
            }
            None => {
                self.resume(k, d, w.step);
                None
            }
        }
    }

    /// Back to the policy's own point, the stuck count restarted.
    fn resume(&mut self, k: usize, d: f64, step: u64) {
        self.active = false;
        self.choice = None;
        self.tracked = Some((k, d, step));
    }
}

/// The candidate offsets from sheep `k` (the default's first).
pub(crate) fn candidates(
    w: &WorldView<'_>,
    k: usize,
    default: Vec2,
    bounds: FieldBounds,
) -> Vec<Vec2> {
    let s = w.sheep[k];
    let mut out = vec![default];
    for len in std::iter::once(stop_disc(w.params)).chain(FAR_DISTANCES) {
        for i in 0..DIRECTIONS {
            let angle = std::f64::consts::TAU * i as f64 / DIRECTIONS as f64;
            let offset = len * Vec2::new(angle.cos(), angle.sin());
            let p = s + offset;
            let inside_field = p.x >= bounds.min.x
                && p.y >= bounds.min.y
                && p.x <= bounds.max.x
                && p.y <= bounds.max.y;
            let clear = w.obstacles.iter().all(|o| o.signed_distance(p) > 1.0);
            if inside_field && clear {
                out.push(offset);
            }
        }
    }
    out
}

/// The candidate offset with the lowest [`score`], `None` if the default's is within
/// [`HYSTERESIS`] of it (or nothing can be simulated); the `kept` offset stays unless another
/// scores [`HYSTERESIS`] lower.
fn best_candidate(
    w: &WorldView<'_>,
    k: usize,
    default: Vec2,
    kept: Option<Vec2>,
    nav: &NavigationConfig,
    bounds: FieldBounds,
) -> Option<Vec2> {
    let mut best: Option<(f64, Vec2)> = None;
    let mut default_score = None;
    for (i, p) in candidates(w, k, default, bounds).into_iter().enumerate() {
        if let Some(s) = predict(w, k, p, nav) {
            if i == 0 {
                default_score = Some(s);
            }
            if best.is_none_or(|(b, _)| s < b) {
                best = Some((s, p));
            }
        }
    }
    let (mut best_score, mut best_offset) = best?;
    if let Some(offset) = kept {
        if let Some(s) = predict(w, k, offset, nav) {
            if s <= best_score + HYSTERESIS {
                (best_score, best_offset) = (s, offset);
            }
        }
    }
    if default_score.is_some_and(|d| d <= best_score + HYSTERESIS) {
        return None;
    }
    Some(best_offset)
}

/// The score of holding the dog at `offset` from sheep `k` for [`HORIZON`] steps (`None` if
/// the world cannot be rebuilt, e.g. an agent on an obstacle's boundary that the setup
/// refuses).
pub(crate) fn predict(
    w: &WorldView<'_>,
    k: usize,
    offset: Vec2,
    nav: &NavigationConfig,
) -> Option<f64> {
    let params = ModelParams {
        sheep_noise_weight: 0.0,
        dog_noise_weight: 0.0,
        graze_probability: 0.0,
        ..w.params.clone()
    };
    let setup = Setup {
        params,
        sheep: w.sheep.to_vec(),
        dogs: w.dogs.to_vec(),
        obstacles: w.obstacles.to_vec(),
        field: *w.field,
        goal: Goal {
            max_steps: u64::MAX,
            ..*w.goal
        },
    };
    let mut sim = Simulation::new(setup, 0).ok()?;
    let mut hold = HoldAt {
        sheep: k,
        offset,
        navigator: Navigator::new(nav.clone()),
    };
    for _ in 0..HORIZON {
        sim.step(&mut hold);
    }
    Some(score(&sim.view(), k))
}

/// Sheep `k`'s way to the GCM round the obstacles grown by their range (0 within `f(N)`), plus
/// half the other sheep's summed distances beyond `f(N)`.
pub(crate) fn score(w: &WorldView<'_>, k: usize) -> f64 {
    let f = w.herd_radius();
    let c = w.gcm;
    let s = w.sheep[k];
    let way = if s.distance(c) <= f {
        0.0
    } else {
        let circles = grown(w.obstacles, w.params.obstacle_range, s, c);
        exact_shortest_path(s, c, &circles, 0.0)
            .map(|p| p.length)
            .unwrap_or(s.distance(c) + 1e3)
    };
    let others: f64 = w
        .sheep
        .iter()
        .enumerate()
        .filter(|&(j, _)| j != k)
        .map(|(_, q)| (q.distance(c) - f).max(0.0))
        .sum();
    way + 0.5 * others
}

/// The next point of dog 0's way to `target` round sheep `k`'s stop disc (the stop rule's
/// radius plus a quarter `r_a`) and the obstacles grown by their range: a dog walking straight
/// through the disc would be frozen by the stop rule on the near side of the sheep, pushing
/// from where it stands instead of from the chosen side.
pub(crate) fn approach(w: &WorldView<'_>, k: usize, target: Vec2) -> Vec2 {
    let dog = w.dogs[0];
    let p = w.params;
    let disc = Circle::new(w.sheep[k], stop_disc(p));
    let mut circles = grown(w.obstacles, p.obstacle_range, dog, target);
    circles.extend(grown(&[disc], 0.0, dog, target));
    match route_step(dog, target, &circles, 0.0, p.dog_step) {
        RouteStep::Around { next, .. } => next,
        RouteStep::Direct | RouteStep::Blocked => target,
    }
}

/// The prediction's dog: heads for the point at `offset` from sheep `sheep`, round its stop
/// disc and through a navigator, and stands still within a step of it.
struct HoldAt {
    sheep: usize,
    offset: Vec2,
    navigator: Navigator,
}

impl HerdingPolicy for HoldAt {
    fn decide(&mut self, w: &WorldView<'_>, dog: usize, _rng: &mut ChaCha8Rng) -> DogCommand {
        if dog != 0 {
            return w.unswdst_command();
        }
        let target = w.sheep[self.sheep] + self.offset;
        if w.dogs[dog].distance(target) <= w.params.dog_step {
            return DogCommand::stay(DogMode::Collecting);
        }
        let next = approach(w, self.sheep, target);
        self.navigator
            .steer(w, dog, DogCommand::go(next, DogMode::Collecting))
    }

    fn name(&self) -> &str {
        "lookahead-hold"
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_world::view;
    use shepherd_flock::SuccessCriterion;
    use shepherd_geom::Circle;

    fn goal() -> Goal {
        Goal {
            region: Circle::new(Vec2::new(0.0, 300.0), 10.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 10_000,
        }
    }

    fn bounds() -> FieldBounds {
        FieldBounds::new(Vec2::splat(-100.0), Vec2::splat(200.0))
    }

    /// Sheep 0 just south of a small obstacle (inside its repulsion range), the other nine 75
    /// north of it, beyond the obstacle; the dog south of sheep 0.
    fn pocket() -> (Vec<Vec2>, Vec<Vec2>, Vec<Circle>) {
        let mut sheep = vec![Vec2::new(0.0, 0.0)];
        sheep.extend((0..9).map(|i| Vec2::new(f64::from(i % 3), 75.0 + f64::from(i / 3))));
        let dogs = vec![Vec2::new(0.0, -5.0)];
        let obstacles = vec![Circle::new(Vec2::new(0.0, 9.4), 4.8)];
        (sheep, dogs, obstacles)
    }

    #[test]
    fn it_takes_over_only_after_the_stuck_steps_and_only_behind_an_obstacle() {
        let (sheep, dogs, obstacles) = pocket();
        let (params, goal) = (ModelParams::default(), goal());
        let nav = NavigationConfig::robust();
        let default = Vec2::new(0.0, -2.0);
        let mut la = Lookahead::default();
        for step in 0..STUCK_STEPS {
            let w = view(&sheep, &dogs, &obstacles, &params, &goal, step);
            assert_eq!(
                la.target(&w, 0, default, &nav, bounds()),
                None,
                "step {step}"
            );
        }
        let w = view(&sheep, &dogs, &obstacles, &params, &goal, STUCK_STEPS);
        let p = la.target(&w, 0, default, &nav, bounds());
        assert!(p.is_some());
        assert_eq!(la.decisions, 1);
        // Kept for COMMIT_STEPS: no new decision.
        let w = view(&sheep, &dogs, &obstacles, &params, &goal, STUCK_STEPS + 1);
        assert!(la.target(&w, 0, default, &nav, bounds()).is_some());
        assert_eq!(la.decisions, 1);
        // Another sheep collected: tracking starts again.
        let w = view(&sheep, &dogs, &obstacles, &params, &goal, STUCK_STEPS + 2);
        assert_eq!(la.target(&w, 1, default, &nav, bounds()), None);
        // Nothing in the way: the model's push works, the lookahead never takes over.
        let clear: [Circle; 0] = [];
        let mut la = Lookahead::default();
        for step in 0..=2 * STUCK_STEPS {
            let w = view(&sheep, &dogs, &clear, &params, &goal, step);
            assert_eq!(
                la.target(&w, 0, default, &nav, bounds()),
                None,
                "step {step}"
            );
        }
        assert_eq!(la.decisions, 0);
    }

    #[test]
    fn progress_resets_the_stuck_count() {
        let (mut sheep, dogs, obstacles) = pocket();
        let (params, goal) = (ModelParams::default(), goal());
        let nav = NavigationConfig::robust();
        let mut la = Lookahead::default();
        for step in 0..2 * STUCK_STEPS {
            // The sheep comes 1.5 closer to the flock every 30 steps (out of the obstacle's way).
            sheep[0] = Vec2::new(20.0, 1.5 * (step / 30) as f64);
            let w = view(&sheep, &dogs, &obstacles, &params, &goal, step);
            let _ = la.target(&w, 0, Vec2::ZERO, &nav, bounds());
        }
        assert_eq!(la.decisions, 0);
    }

    #[test]
    fn candidates_start_with_the_default_and_keep_clear_of_obstacles_and_the_field_edge() {
        let (sheep, dogs, obstacles) = pocket();
        let (params, goal) = (ModelParams::default(), goal());
        let w = view(&sheep, &dogs, &obstacles, &params, &goal, 0);
        let default = Vec2::new(0.0, -2.0);
        let small = FieldBounds::new(Vec2::new(-100.0, -15.0), Vec2::splat(200.0));
        let c = candidates(&w, 0, default, small);
        assert_eq!(c[0], default);
        assert!(c.len() > 1 && c.len() <= 1 + DIRECTIONS * (1 + FAR_DISTANCES.len()));
        for &offset in &c[1..] {
            let p = sheep[0] + offset;
            assert!(obstacles[0].signed_distance(p) > 1.0, "{p:?}");
            assert!(p.y >= -15.0, "{p:?}");
        }
        // The 20 and 35 points straight south are cut by the field's edge; the 12 one stays.
        assert!(c.iter().any(|o| o.distance(Vec2::new(0.0, -12.0)) < 1e-9));
        assert!(!c.iter().any(|o| o.distance(Vec2::new(0.0, -20.0)) < 1e-9));
        // East, every distance up to just inside r_s: 3.25·r_a, 12, 20, 35, 50, 62.
        let east: Vec<f64> = c[1..]
            .iter()
            .filter(|o| o.y.abs() < 1e-9 && o.x > 0.0)
            .map(|o| o.x)
            .collect();
        let expected = [6.5, 12.0, 20.0, 35.0, 50.0, 62.0];
        assert_eq!(east.len(), expected.len(), "{east:?}");
        for (got, want) in east.iter().zip(expected) {
            assert!((got - want).abs() < 1e-9, "{east:?}");
        }
    }

    #[test]
    fn the_score_is_the_way_round_the_obstacles_plus_the_others_beyond_f() {
        let (sheep, dogs, obstacles) = pocket();
        let (params, goal) = (ModelParams::default(), goal());
        let w = view(&sheep, &dogs, &obstacles, &params, &goal, 0);
        let straight = sheep[0].distance(w.gcm);
        let f = w.herd_radius();
        let others: f64 = sheep[1..]
            .iter()
            .map(|q| (q.distance(w.gcm) - f).max(0.0))
            .sum();
        let s = score(&w, 0);
        // The way bends round the obstacle grown by its range: longer than the straight line,
        // by less than the half circle round it.
        let way = s - 0.5 * others;
        assert!(way > straight + 0.1, "{way} vs {straight}");
        assert!(way < straight + std::f64::consts::PI * 9.8, "{way}");
        // Within f(N) of the GCM the way counts 0.
        let near = [Vec2::ZERO, Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0)];
        let w = view(&near, &dogs, &[], &params, &goal, 0);
        assert!(score(&w, 0).abs() < 1e-12, "{}", score(&w, 0));
    }

    #[test]
    fn the_approach_walks_round_the_stop_disc() {
        let (sheep, dogs, obstacles) = pocket();
        let (params, goal) = (ModelParams::default(), goal());
        let below = [Vec2::new(0.0, -10.0)];
        let w = view(&sheep, &below, &[], &params, &goal, 0);
        // To the far side (north-west) of the sheep: round the disc, not through it.
        let next = approach(&w, 0, Vec2::new(-7.0, 3.0));
        let disc = stop_disc(&params);
        assert!(next.distance(sheep[0]) >= disc - 1e-6, "{next:?}");
        assert!((next.distance(w.dogs[0]) - params.dog_step).abs() < 1e-6);
        // A target in the open on the near side: straight there.
        let w = view(&sheep, &dogs, &obstacles, &params, &goal, 0);
        assert_eq!(approach(&w, 0, Vec2::new(8.0, -8.0)), Vec2::new(8.0, -8.0));
    }

    #[test]
    fn the_choice_is_deterministic_and_frees_the_pocketed_sheep_in_the_prediction() {
        let (sheep, dogs, obstacles) = pocket();
        let (params, goal) = (ModelParams::default(), goal());
        let nav = NavigationConfig::robust();
        let w = view(&sheep, &dogs, &obstacles, &params, &goal, 0);
        let default = Vec2::new(0.0, -2.0);
        let a = best_candidate(&w, 0, default, None, &nav, bounds());
        let b = best_candidate(&w, 0, default, None, &nav, bounds());
        assert_eq!(a, b);
        let a = a.expect("a candidate beats the model's point");
        // The model's own push (from straight below) scores worse than the chosen one.
        let chosen = predict(&w, 0, a, &nav).unwrap();
        let model = predict(&w, 0, default, &nav).unwrap();
        assert!(
            chosen < model - 1.0,
            "chosen {chosen} vs the model's {model}"
        );
        // A kept choice stays unless beaten by the hysteresis.
        let kept = best_candidate(&w, 0, default, Some(a), &nav, bounds());
        assert_eq!(kept, Some(a));
    }
}
