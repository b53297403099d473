//! The UNSWDST1 policy: driving-point feasibility, stage-1 safety, fallbacks, replanning
//! triggers, determinism, settings.

#[path = "common/layouts.rs"]
mod layouts;
#[path = "common/table2.rs"]
mod table2;

use proptest::prelude::*;
use rand::SeedableRng;
use shepherd_flock::{
    gcm, ChaCha8Rng, Circle, DogCommand, DogMode, Field, Goal, HerdingPolicy, ModelParams,
    NoRecorder, Simulation, SuccessCriterion, Vec2, WorldView,
};
use shepherd_planning::{
    exact_shortest_path, place_driving_point, DrivingPointRule, FieldBounds, InitialPaths,
    NavigationConfig, PathPiece, PlanStage, Stage1Aim, Stage1Pace, Unswdst1Config, Unswdst1Policy,
};

const FIELD: FieldBounds = layouts::FIELD;

/// A few obstacles, outside the spawn box `[60, 100]²` and clear of the goal.
fn few_obstacles() -> Vec<Circle> {
    vec![
        Circle::new(Vec2::new(45.0, 45.0), 10.0),
        Circle::new(Vec2::new(140.0, 40.0), 10.0),
        Circle::new(Vec2::new(40.0, 140.0), 10.0),
        Circle::new(Vec2::new(175.0, 80.0), 10.0),
    ]
}

/// An owned world that lends a [`WorldView`].
struct World {
    sheep: Vec<Vec2>,
    headings: Vec<Vec2>,
    dogs: Vec<Vec2>,
    goal: Goal,
    obstacles: Vec<Circle>,
    field: Field,
    params: ModelParams,
    step: u64,
}

impl World {
    fn new(sheep: Vec<Vec2>, dog: Vec2, obstacles: Vec<Circle>) -> Self {
        Self {
            headings: vec![Vec2::ZERO; sheep.len()],
            sheep,
            dogs: vec![dog],
            goal: Goal {
                region: Circle::new(Vec2::ZERO, 15.0),
                criterion: SuccessCriterion::AllSheep,
                max_steps: 2000,
            },
            obstacles,
            field: Field::Open,
            params: ModelParams::default(),
            step: 0,
        }
    }

    fn view(&self) -> WorldView<'_> {
        WorldView {
            sheep: &self.sheep,
            sheep_headings: &self.headings,
            dogs: &self.dogs,
            goal: &self.goal,
            obstacles: &self.obstacles,
            field: &self.field,
            params: &self.params,
            step: self.step,
            gcm: gcm(&self.sheep),
        }
    }
}

fn policy() -> Unswdst1Policy {
    Unswdst1Policy::new(Unswdst1Config::default(), FIELD).unwrap()
}

/// A gathered flock of 9 sheep on a 3 × 3 grid of spacing 3 around `c`.
fn gathered(c: Vec2) -> Vec<Vec2> {
    (0..9)
        .map(|k| c + Vec2::new((k % 3) as f64 - 1.0, (k / 3) as f64 - 1.0) * 3.0)
        .collect()
}

const RULE: DrivingPointRule = DrivingPointRule {
    safety_radius: 65.0,
    margin: 5.0,
    rotation_step_deg: 10.0,
    max_rotation_deg: 180.0,
};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// For random flocks, goals and obstacles, the driving point (when one is found) is at
    /// least `safety_radius + margin` from every sheep, inside the field and outside every
    /// obstacle; and when none is found, none of the candidate directions was acceptable.
    #[test]
    fn driving_point_is_feasible(
        sheep in prop::collection::vec((20.0..180.0f64, 20.0..180.0f64), 1..40),
        goal in (0.0..200.0f64, 0.0..200.0f64),
        obstacles in prop::collection::vec((0.0..200.0f64, 0.0..200.0f64, 1.0..30.0f64), 0..14),
        safety in 10.0..80.0f64,
        margin in 0.0..10.0f64,
    ) {
        let sheep: Vec<Vec2> = sheep.into_iter().map(|(x, y)| Vec2::new(x, y)).collect();
        let obstacles: Vec<Circle> =
            obstacles.into_iter().map(|(x, y, r)| Circle::new(Vec2::new(x, y), r)).collect();
        let rule = DrivingPointRule { safety_radius: safety, margin, ..RULE };
        let goal = Vec2::new(goal.0, goal.1);
        match place_driving_point(&rule, &sheep, goal, &obstacles, FIELD, Vec2::X) {
            Some(p) => {
                prop_assert!(FIELD.contains(p));
                for o in &obstacles {
                    prop_assert!(!o.contains(p), "{p} inside {o:?}");
                }
                for s in &sheep {
                    prop_assert!(s.distance(p) >= safety + margin - 1e-9, "{} < {}", s.distance(p), safety + margin);
                }
            }
            None => {
                // Every candidate direction (the ray from the goal through the GCM turned by
                // 0, ±10°, …, 180°) is outside the field or inside an obstacle.
                let g = gcm(&sheep);
                let d = shepherd_flock::flock_spread(&sheep, g) + safety + margin;
                let u = shepherd_flock::unit(g - goal);
                let u = if u == Vec2::ZERO { Vec2::X } else { u };
                for k in 0..36 {
                    let p = g + Vec2::from_angle((k as f64 * 10.0).to_radians()).rotate(u) * d;
                    prop_assert!(!FIELD.contains(p) || obstacles.iter().any(|o| o.contains(p)));
                }
            }
        }
    }
}

/// Tolerance of the stage-1 safety check: the path's samples are at least `r_s` from every
/// sheep (the plan is feasible) and the chords between samples ~3 apart dip into a circle of
/// radius 65 by < 0.02; what is left is (a) the dog's noise: it heads for the next sample with
/// `unit(dir + 0.3·ε)`, up to `0.3·δ_s = 0.45` sideways per step before pure pursuit corrects
/// it, and (b) the sheep: a grazing sheep steps `δ = 1` in a random direction, and a replan
/// for a sheep closer than `r_s − path_slack` (1) waits up to 5 steps. 2.0 covers one step of
/// each with room; the measured worst case is printed.
const SAFETY_TOLERANCE: f64 = 2.0;

#[test]
fn stage1_keeps_the_dog_out_of_every_safety_circle() {
    let r_s = ModelParams::default().sheep_dog_range;
    let mut following_steps = 0;
    for seed in 0..4 {
        let setup = table2::table2_setup(20, few_obstacles(), 2000, seed);
        let mut sim = Simulation::new(setup, seed).unwrap();
        let mut p = policy();
        p.reset();
        let mut worst = f64::INFINITY;
        while sim.steps() < 1000 && p.stage() == PlanStage::Stage1 {
            sim.step(&mut p);
            if sim.dog_modes()[0] == DogMode::FollowingPath {
                following_steps += 1;
                let dog = sim.dogs()[0];
                let d = sim
                    .sheep()
                    .iter()
                    .map(|s| s.distance(dog))
                    .fold(f64::INFINITY, f64::min);
                worst = worst.min(d - r_s);
                assert!(
                    d >= r_s - SAFETY_TOLERANCE,
                    "seed {seed} step {}: dog {d} from a sheep",
                    sim.steps()
                );
            }
        }
        eprintln!(
            "seed {seed}: worst margin {worst:.3}, stats {:?}",
            p.stats()
        );
        assert_eq!(
            p.stage(),
            PlanStage::Stage2,
            "seed {seed}: stage 1 never ended"
        );
        let plan = p.last_stage1_plan().unwrap();
        assert!(plan.is_feasible());
        assert_eq!(plan.samples().len(), 100);
        assert_eq!(plan.waypoints().len(), 3);
    }
    assert!(following_steps > 400, "{following_steps}");
}

#[test]
fn dog_in_contact_with_a_gathered_flock_starts_stage2() {
    // The dog 20 from a gathered flock: inside the safety circles, UNSWDST would drive.
    let w = World::new(
        gathered(Vec2::new(80.0, 80.0)),
        Vec2::new(100.0, 100.0),
        vec![],
    );
    let mut p = policy();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::DrivingPath);
    assert_eq!(p.stage(), PlanStage::Stage2);
    let s = p.stats();
    assert_eq!(s.dog_in_safety_circle, 1);
    assert_eq!(s.stage1_plans, 0);
    assert_eq!(s.stage2_plans, 1);
    assert_eq!(s.stage2_started_at, Some(0));
    assert!(p.last_stage1_plan().is_none());
    let plan = p.last_stage2_plan().unwrap();
    assert_eq!(plan.start, gcm(&w.sheep));
    assert_eq!(plan.target, Vec2::ZERO);
    // The sub-goal the dog drove toward: on the plan's path (or the goal), and gone on reset.
    let sub = p
        .current_sub_goal()
        .expect("a stage-2 decision has a sub-goal");
    assert!(
        sub == Vec2::ZERO
            || plan
                .samples()
                .windows(2)
                .any(|s| shepherd_geom::point_segment_distance(sub, s[0], s[1]) < 1e-9),
        "{sub}"
    );
    p.reset();
    assert_eq!(p.current_sub_goal(), None);
}

#[test]
fn dog_in_contact_with_a_split_flock_collects_as_unswdst() {
    // A stray sheep far behind the flock (outside the UNSWDST band): UNSWDST collects it; the
    // policy does the same, stays in stage 1 and counts a fallback step.
    let mut sheep = gathered(Vec2::new(80.0, 80.0));
    sheep.push(Vec2::new(120.0, 120.0));
    let w = World::new(sheep, Vec2::new(110.0, 140.0), vec![]);
    let mut p = policy();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let cmd = p.decide(&w.view(), 0, &mut rng);
    let expected = shepherd_flock::UnswdstPolicy.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd, expected);
    assert_eq!(cmd.mode, DogMode::Collecting);
    assert_eq!(p.stage(), PlanStage::Stage1);
    assert_eq!(p.stats().fallback_steps, 1);
    assert_eq!(p.stats().dog_in_safety_circle, 1);
}

#[test]
fn no_driving_point_falls_back_and_retries_after_the_interval() {
    // A field too small for any driving point (the flock's 65 + 5 + spread circle leaves it).
    let small = FieldBounds::new(Vec2::splat(40.0), Vec2::splat(120.0));
    let mut p = Unswdst1Policy::new(Unswdst1Config::default(), small).unwrap();
    let mut w = World::new(gathered(Vec2::new(80.0, 80.0)), Vec2::new(0.0, 0.0), vec![]);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::Driving);
    assert_eq!(cmd.target, Some(w.view().driving_point()));
    assert_eq!(p.stats().no_driving_point, 1);
    for step in 1..5 {
        w.step = step;
        p.decide(&w.view(), 0, &mut rng);
        assert_eq!(p.stats().no_driving_point, 1, "retried at step {step}");
    }
    w.step = 5;
    p.decide(&w.view(), 0, &mut rng);
    assert_eq!(p.stats().no_driving_point, 2);
    assert_eq!(p.stats().fallback_steps, 6);
    assert_eq!(p.stats().stage1_plans, 0);
}

#[test]
fn dog_enclosed_by_obstacles_falls_back() {
    // The dog in a ring of 16 overlapping obstacles (radius 20, centres 30 from the dog; the
    // ring is at least 38 thick, more than a sample spacing can jump: only samples are
    // checked, and with a thinner ring the DE finds paths whose samples hop over it): no
    // feasible stage-1 path, with the inflated or the plain obstacles.
    let centre = Vec2::new(50.0, 50.0);
    let ring: Vec<Circle> = (0..16)
        .map(|k| {
            let a = (k as f64 * 22.5).to_radians();
            Circle::new(centre + Vec2::new(a.cos(), a.sin()) * 30.0, 20.0)
        })
        .collect();
    let w = World::new(gathered(Vec2::new(150.0, 150.0)), centre, ring);
    let cfg = Unswdst1Config {
        generations: 30,
        ..Unswdst1Config::default()
    };
    let mut p = Unswdst1Policy::new(cfg, FIELD).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::Driving);
    let s = p.stats();
    assert_eq!((s.stage1_plans, s.stage1_infeasible), (2, 2));
    assert_eq!(s.fallback_steps, 1);
    assert!(!p.last_stage1_plan().unwrap().is_feasible());
}

/// A policy that has planned stage 1 in a world with a gathered flock at (80, 80) and the
/// dog at (0, 0).
fn planned_stage1() -> (Unswdst1Policy, World, ChaCha8Rng) {
    let w = World::new(gathered(Vec2::new(80.0, 80.0)), Vec2::ZERO, few_obstacles());
    let mut p = policy();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::FollowingPath);
    assert_eq!(p.stats().stage1_plans, 1);
    assert!(p.last_stage1_plan().unwrap().is_feasible());
    (p, w, rng)
}

#[test]
fn stage1_restarts_follow_the_best_of_several_de_runs() {
    let (one, w, _) = planned_stage1();
    let config = Unswdst1Config {
        stage1_restarts: 4,
        ..Unswdst1Config::default()
    };
    let mut p = Unswdst1Policy::new(config, FIELD).unwrap();
    p.decide(&w.view(), 0, &mut ChaCha8Rng::seed_from_u64(5));
    assert_eq!(p.stats().stage1_plans, 4);
    let (a, b) = (
        one.last_stage1_plan().unwrap(),
        p.last_stage1_plan().unwrap(),
    );
    // The first of the four seeds is the single run's seed (the same stream), so the best of
    // four is at least as short.
    assert!(b.is_feasible());
    assert!(b.length() <= a.length(), "{} > {}", b.length(), a.length());
    let bad = Unswdst1Config {
        stage1_restarts: 0,
        ..Unswdst1Config::default()
    };
    assert!(bad.validate().is_err());
}

#[test]
fn stage1_replans_when_the_end_is_no_longer_valid() {
    let (mut p, mut w, mut rng) = planned_stage1();
    let end = p.last_stage1_plan().unwrap().target;
    // A sheep wanders to 60 from the driving point.
    let g = gcm(&w.sheep);
    w.sheep[0] = end + (g - end).normalize() * 60.0;
    for step in 1..5 {
        w.step = step;
        p.decide(&w.view(), 0, &mut rng);
    }
    assert_eq!(p.stats().stage1_plans, 1, "rate limit");
    w.step = 5;
    p.decide(&w.view(), 0, &mut rng);
    let s = p.stats();
    assert_eq!((s.stage1_plans, s.replan_end_invalid), (2, 1));
    let plan = p.last_stage1_plan().unwrap();
    assert_eq!(plan.step, 5);
    assert!(w.sheep.iter().all(|s| s.distance(plan.target) >= 65.0));
}

#[test]
fn stage1_replans_when_a_sheep_nears_the_path_or_the_dog_strays() {
    let (mut p, mut w, mut rng) = planned_stage1();
    // The sheep nearest to the path moved toward its nearest sample until it is 63 from it
    // (< 65 − 1): every sample is then ≥ 63 from it, and it is 63 from one.
    let moved = |p: &Unswdst1Policy, w: &mut World, to: f64| {
        let samples = p.last_stage1_plan().unwrap().samples().to_vec();
        let (k, j, d) = (0..w.sheep.len())
            .flat_map(|k| (0..samples.len()).map(move |j| (k, j)))
            .map(|(k, j)| (k, j, w.sheep[k].distance(samples[j])))
            .min_by(|a, b| a.2.total_cmp(&b.2))
            .unwrap();
        assert!(d >= 65.0);
        let q = w.sheep[k];
        w.sheep[k] = q + (samples[j] - q).normalize() * (d - to);
    };
    moved(&p, &mut w, 63.0);
    w.step = 5;
    p.decide(&w.view(), 0, &mut rng);
    assert_eq!(p.stats().replan_path_intruded, 1);
    assert_eq!(p.stats().stage1_plans, 2);
    // Slack: 64.5 from the path does not trigger a replan.
    let (mut p, mut w, mut rng) = planned_stage1();
    moved(&p, &mut w, 64.5);
    w.step = 5;
    p.decide(&w.view(), 0, &mut rng);
    assert_eq!(p.stats().stage1_plans, 1);
    // The dog pushed 10 away from its path (> 4·δ_s = 6).
    let (mut p, mut w, mut rng) = planned_stage1();
    w.dogs[0] = Vec2::new(-10.0, 0.0);
    w.step = 5;
    p.decide(&w.view(), 0, &mut rng);
    assert_eq!(p.stats().replan_off_path, 1);
    assert_eq!(p.last_stage1_plan().unwrap().start, Vec2::new(-10.0, 0.0));
}

/// A policy in stage 2: the dog is put at the driving point, so it arrives at once.
fn in_stage2() -> (Unswdst1Policy, World, ChaCha8Rng) {
    in_stage2_with(Unswdst1Config::default())
}

/// [`in_stage2`] with the policy's settings `config`, stage 1 aimed at the goal (the dog is put
/// at the paper's driving point; with the default aim the obstacle at (45, 45) would turn the
/// driving point away from it).
fn in_stage2_with(config: Unswdst1Config) -> (Unswdst1Policy, World, ChaCha8Rng) {
    let config = Unswdst1Config {
        stage1_aim: Stage1Aim::Goal,
        ..config
    };
    let mut w = World::new(gathered(Vec2::new(80.0, 80.0)), Vec2::ZERO, few_obstacles());
    let inflated: Vec<Circle> = w
        .obstacles
        .iter()
        .map(|o| Circle::new(o.center, o.radius + 6.5))
        .collect();
    let pd = place_driving_point(&RULE, &w.sheep, Vec2::ZERO, &inflated, FIELD, Vec2::X).unwrap();
    w.dogs[0] = pd + Vec2::new(0.5, 0.0);
    let mut p = Unswdst1Policy::new(config, FIELD).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    p.decide(&w.view(), 0, &mut rng);
    assert_eq!(p.stage(), PlanStage::Stage1);
    w.step = 1;
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(p.stage(), PlanStage::Stage2);
    assert_eq!(p.stats().stage2_started_at, Some(1));
    assert_eq!(cmd.mode, DogMode::DrivingPath);
    assert_eq!(p.stats().stage2_plans, 1);
    (p, w, rng)
}

#[test]
fn stage2_drives_toward_the_sub_goal_ahead_on_the_path() {
    let (p, w, _) = in_stage2();
    let plan = p.last_stage2_plan().unwrap();
    assert!(plan.is_feasible());
    // R = min(spread, f(9)) + obstacle range = spread + 5 (spread 4.24 < f(9) = 8.65).
    let spread = shepherd_flock::flock_spread(&w.sheep, gcm(&w.sheep));
    assert!(
        (plan.radius - (spread + 5.0)).abs() < 1e-9,
        "{}",
        plan.radius
    );
    // The dog heads for the Strömbom driving point toward the point 2·√9 + 5 = 11 along the
    // path: recompute it from the plan.
    let s = plan.samples();
    let mut acc = 0.0;
    let mut sub = None;
    for k in 1..s.len() {
        let d = s[k - 1].distance(s[k]);
        if acc + d >= 11.0 {
            sub = Some(s[k - 1].lerp(s[k], (11.0 - acc) / d));
            break;
        }
        acc += d;
    }
    let sub = sub.unwrap();
    let mut p = p;
    let mut w = w;
    w.step = 2;
    let cmd = p.decide(&w.view(), 0, &mut ChaCha8Rng::seed_from_u64(0));
    let expected = shepherd_flock::driving_point(gcm(&w.sheep), sub, 2.0, 9);
    assert_eq!(cmd.mode, DogMode::DrivingPath);
    assert!(cmd.target.unwrap().distance(expected) < 1e-9);
}

/// Two stage-2 decisions after `in_stage2`: at step 10 (within the 20-step replan interval, so
/// no replan yet, checked) and at step 21.
fn decide_at_10_then_21(p: &mut Unswdst1Policy, w: &mut World, rng: &mut ChaCha8Rng) {
    w.step = 10;
    p.decide(&w.view(), 0, rng);
    assert_eq!(p.stats().stage2_plans, 1, "rate limit (20 steps)");
    w.step = 21;
    p.decide(&w.view(), 0, rng);
}

#[test]
fn stage2_replans_when_the_flock_strays_and_when_the_path_is_blocked() {
    // Stray: the flock moved 30 sideways.
    let (mut p, mut w, mut rng) = in_stage2();
    for s in &mut w.sheep {
        *s += Vec2::new(30.0, -30.0);
    }
    decide_at_10_then_21(&mut p, &mut w, &mut rng);
    assert_eq!((p.stats().stage2_plans, p.stats().replan_stray), (2, 1));
    assert_eq!(p.last_stage2_plan().unwrap().start, gcm(&w.sheep));
    // Blocked: an obstacle appears on the path ahead.
    let (mut p, mut w, mut rng) = in_stage2();
    let on_path = p.last_stage2_plan().unwrap().samples()[60];
    w.obstacles.push(Circle::new(on_path, 5.0));
    w.step = 21;
    p.decide(&w.view(), 0, &mut rng);
    assert_eq!(
        (p.stats().stage2_plans, p.stats().replan_infeasible),
        (2, 1)
    );
    // The new plan avoids it.
    let plan = p.last_stage2_plan().unwrap();
    assert!(plan.is_feasible());
    assert!(plan
        .samples()
        .iter()
        .all(|q| q.distance(on_path) >= 5.0 + plan.radius));
}

#[test]
fn stage2_collects_a_stray_sheep() {
    let (mut p, mut w, mut rng) = in_stage2();
    // A sheep 40 behind the flock: outside the band toward any sub-goal, beyond f(N).
    let g = gcm(&w.sheep);
    w.sheep[8] = g + Vec2::new(40.0, 0.0);
    w.step = 2;
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::Collecting);
    let g = gcm(&w.sheep);
    let expected = shepherd_flock::collecting_point(w.sheep[8], g, 2.0);
    assert!(cmd.target.unwrap().distance(expected) < 1e-9);
}

/// Asserts that `t` is on the circle of radius min(spread, f(9)) + 3·r_a round the GCM of
/// `w`'s flock, 2·δ_s/radius round from the dog's bearing; returns the radius.
fn assert_one_step_round_the_flocks_circle(w: &World, t: Vec2) -> f64 {
    let g = gcm(&w.sheep);
    let radius = shepherd_flock::flock_spread(&w.sheep, g) + 6.0;
    assert!((t.distance(g) - radius).abs() < 1e-9, "{}", t.distance(g));
    let from = w.dogs[0] - g;
    let turned = from.perp_dot(t - g).atan2(from.dot(t - g)).abs();
    assert!((turned - 3.0 / radius).abs() < 1e-9, "{turned}");
    radius
}

#[test]
fn stage2_goes_round_a_flock_it_is_in_front_of() {
    // Without routing (the navigation as published): on the circle round the GCM.
    let (mut p, mut w, mut rng) = in_stage2_with(Unswdst1Config {
        navigation: NavigationConfig::published(),
        ..Unswdst1Config::default()
    });
    // Put the dog between the flock and the goal: its driving point is on the far side.
    let g = gcm(&w.sheep);
    w.dogs[0] = g - Vec2::new(20.0, 15.0);
    w.step = 2;
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::DrivingPath);
    let radius = assert_one_step_round_the_flocks_circle(&w, cmd.target.unwrap());
    // With routing (the default): δ_s along the shortest way round that circle, i.e. along
    // its tangent from the dog (25 from the GCM), never into it.
    let (mut r, mut w3, mut rng3) = in_stage2();
    w3.dogs[0] = g - Vec2::new(20.0, 15.0);
    w3.step = 2;
    let t = r.decide(&w3.view(), 0, &mut rng3).target.unwrap();
    assert!((t.distance(w3.dogs[0]) - 1.5).abs() < 1e-9, "{t:?}");
    let tangent = (25.0f64.powi(2) - radius * radius).sqrt();
    let along = (t - w3.dogs[0]).normalize();
    let to_g = g - w3.dogs[0];
    // The angle between the move and the line to the GCM is the tangent's, asin(radius/25).
    let angle = along.perp_dot(to_g).atan2(along.dot(to_g)).abs();
    assert!(
        (angle - (radius / 25.0).asin()).abs() < 1e-6,
        "{angle} vs tangent {tangent}"
    );
    // Straight through with the option off.
    let (mut q, mut w2, mut rng2) = in_stage2_with(Unswdst1Config {
        stage2_go_around: false,
        ..Unswdst1Config::default()
    });
    w2.dogs[0] = g - Vec2::new(20.0, 15.0);
    w2.step = 2;
    let straight = q.decide(&w2.view(), 0, &mut rng2).target.unwrap();
    assert!(
        straight.distance(g) < radius,
        "the driving point is r_a·√N = 6 behind the GCM"
    );
}

#[test]
fn stage2_from_inside_the_flocks_circle_walks_out_round_it_not_through_the_flock() {
    // With routing (the default), the dog 8 from the GCM (inside the circle of radius
    // spread + 3·r_a = 10.24), between the flock and the goal: its driving point is on the
    // far side. It heads for the circle, 2·δ_s/radius round from its bearing, as without
    // routing, instead of straight for the driving point through the flock.
    let (mut p, mut w, mut rng) = in_stage2();
    let g = gcm(&w.sheep);
    w.dogs[0] = g - Vec2::new(6.4, 4.8);
    w.step = 2;
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::DrivingPath);
    assert_one_step_round_the_flocks_circle(&w, cmd.target.unwrap());
}

/// Twelve circles of radius 1.5 round `c`, 2 apart edge to edge (centres 9.66 from `c`, at
/// 15° + k·30°), less those at the given indices: grown by the navigation's clearance (5.75)
/// they close every way out, plain they leave 2-wide gaps.
fn fence(c: Vec2, missing: &[usize]) -> Vec<Circle> {
    let rho = 2.5 / 15f64.to_radians().sin();
    (0..12)
        .filter(|k| !missing.contains(k))
        .map(|k| {
            let a = (15.0 + 30.0 * k as f64).to_radians();
            Circle::new(c + Vec2::new(a.cos(), a.sin()) * rho, 1.5)
        })
        .collect()
}

/// In stage 2 with the dog 25 from the GCM between the flock and the goal (its driving point
/// on the far side): the policy, the world, the RNG, the dog's position and the GCM.
fn dog_before_the_flock() -> (Unswdst1Policy, World, ChaCha8Rng, Vec2, Vec2) {
    let (p, mut w, rng) = in_stage2();
    let g = gcm(&w.sheep);
    let dog = g - Vec2::new(20.0, 15.0);
    w.dogs[0] = dog;
    (p, w, rng, dog, g)
}

/// The policy's command at `w`, and the unit direction from `dog` to its target.
fn command_from(
    p: &mut Unswdst1Policy,
    w: &World,
    rng: &mut ChaCha8Rng,
    dog: Vec2,
) -> (DogCommand, Vec2) {
    let cmd = p.decide(&w.view(), 0, rng);
    (cmd, (cmd.target.unwrap() - dog).normalize())
}

#[test]
fn stage2_go_round_keeps_to_the_plain_obstacles_for_20_steps() {
    // The dog between the flock and the goal (its driving point on the far side), fenced in.
    let (mut p, mut w, mut rng, dog, g) = dog_before_the_flock();
    let base = w.obstacles.clone();
    let heading = |p: &mut Unswdst1Policy, w: &World, rng: &mut ChaCha8Rng| {
        let (cmd, h) = command_from(p, w, rng, dog);
        assert_eq!(cmd.mode, DogMode::DrivingPath);
        let t = cmd.target.unwrap();
        assert!((t.distance(dog) - 1.5).abs() < 1e-6, "{t}");
        h
    };
    // Step 2: every way out closed by the grown obstacles, so through a plain gap.
    w.obstacles = [base.clone(), fence(dog, &[])].concat();
    w.step = 2;
    let plain = heading(&mut p, &w, &mut rng);
    assert!(
        plain.dot((g - dog).normalize()) > 0.0,
        "toward the flock's side: {plain}"
    );
    // Three fence posts on the far side (at 195°, 225° and 255°) gone: the grown obstacles
    // now leave a way out there (13.7 wide plain, 2.2 grown), the long way round. For 20
    // steps the dog keeps to the plain route.
    w.obstacles = [base.clone(), fence(dog, &[6, 7, 8])].concat();
    for step in [3, 12, 21] {
        w.step = step;
        let kept = heading(&mut p, &w, &mut rng);
        assert!(kept.dot(plain) > 0.9, "step {step}: {kept} vs {plain}");
    }
    // From step 2 + 20 the grown obstacles are tried first again: out through the hole.
    w.step = 22;
    let grown = heading(&mut p, &w, &mut rng);
    let hole = Vec2::from_angle(225f64.to_radians());
    assert!(grown.dot(hole) > 0.5, "{grown}");
}

#[test]
fn stage2_go_round_stalled_on_the_plain_route_takes_a_gap_the_dog_can_pass() {
    let (mut p, mut w, mut rng, dog, _) = dog_before_the_flock();
    // Posts 6 and 7 (195°, 225°) gone: a hole 10.66 wide edge to edge, closed at the
    // clearance 5.75, open at the repulsion range 5; the other gaps 2 wide.
    w.obstacles = [w.obstacles.clone(), fence(dog, &[6, 7])].concat();
    let hole = Vec2::from_angle(210f64.to_radians());
    let heading =
        |p: &mut Unswdst1Policy, w: &World, rng: &mut ChaCha8Rng| command_from(p, w, rng, dog).1;
    w.step = 2;
    let plain = heading(&mut p, &w, &mut rng);
    assert!(
        plain.dot(hole) < 0.0,
        "the plain route, toward the flock: {plain}"
    );
    // The dog does not move: the navigator counts a stall at step 2 + 25.
    for step in 3..=27 {
        w.step = step;
        let h = heading(&mut p, &w, &mut rng);
        assert!(h.dot(hole) < 0.0, "step {step}: still the plain route: {h}");
    }
    assert_eq!(p.navigation_stats().stalls, 1);
    // From the next step the walk falls back to the gaps the dog can pass: the hole, for the
    // 20 steps from 28 to 47.
    for step in [28, 40, 47] {
        w.step = step;
        let h = heading(&mut p, &w, &mut rng);
        assert!(h.dot(hole) > 0.5, "step {step}: {h}");
    }
    // Then the plain obstacles again (no stall since: the next is due at step 52).
    w.step = 48;
    let h = heading(&mut p, &w, &mut rng);
    assert!(h.dot(hole) < 0.0, "step 48: the plain route again: {h}");
    assert_eq!(p.navigation_stats().stalls, 1);
}

#[test]
fn stage2_replans_when_the_flock_draws_together() {
    let (mut p, mut w, mut rng) = in_stage2();
    let planned = p.last_stage2_plan().unwrap().radius; // spread 4.24 + 5
    let g = gcm(&w.sheep);
    for s in &mut w.sheep {
        *s = g + (*s - g) * 0.3; // spread 1.27: wanted 6.27 < 0.75 × 9.24
    }
    decide_at_10_then_21(&mut p, &mut w, &mut rng);
    assert_eq!((p.stats().stage2_plans, p.stats().replan_shrunk), (2, 1));
    assert!(p.last_stage2_plan().unwrap().radius < 0.75 * planned);
    // Off (0): the same shrink does not replan.
    let (mut p, mut w, mut rng) = in_stage2_with(Unswdst1Config {
        stage2_shrink_replan: 0.0,
        ..Unswdst1Config::default()
    });
    for s in &mut w.sheep {
        *s = g + (*s - g) * 0.3;
    }
    decide_at_10_then_21(&mut p, &mut w, &mut rng);
    assert_eq!((p.stats().stage2_plans, p.stats().replan_shrunk), (1, 0));
    for bad in [1.0, -0.1, f64::NAN] {
        let c = Unswdst1Config {
            stage2_shrink_replan: bad,
            ..Unswdst1Config::default()
        };
        assert!(c.validate().is_err(), "{bad}");
    }
}

#[test]
fn goal_as_sub_goal_drives_straight_to_it() {
    // The flock 8 from the goal: the look-ahead (11) is past the path's end.
    let w = World::new(gathered(Vec2::new(6.0, 5.0)), Vec2::new(30.0, 30.0), vec![]);
    let mut p = policy();
    let cmd = p.decide(&w.view(), 0, &mut ChaCha8Rng::seed_from_u64(0));
    assert_eq!(p.stage(), PlanStage::Stage2);
    assert_eq!(p.stats().final_approach_at, Some(0));
    let expected = shepherd_flock::driving_point(gcm(&w.sheep), Vec2::ZERO, 2.0, 9);
    assert!(cmd.target.unwrap().distance(expected) < 1e-9);
}

fn run_once(p: &mut Unswdst1Policy, seed: u64) -> (shepherd_flock::RunOutcome, Vec<u64>) {
    let setup = table2::table2_setup(20, few_obstacles(), 600, seed);
    let mut sim = Simulation::new(setup, seed).unwrap();
    let out = sim.run(p, &mut NoRecorder);
    let mut bits: Vec<u64> = sim
        .sheep()
        .iter()
        .flat_map(|s| [s.x.to_bits(), s.y.to_bits()])
        .collect();
    bits.extend(
        sim.dogs()
            .iter()
            .flat_map(|d| [d.x.to_bits(), d.y.to_bits()]),
    );
    (out, bits)
}

#[test]
fn same_seed_same_run_and_reset_replays_it() {
    let mut a = policy();
    let mut b = policy();
    let (oa, ba) = run_once(&mut a, 3);
    let (ob, bb) = run_once(&mut b, 3);
    assert_eq!(oa, ob);
    assert_eq!(ba, bb);
    assert_eq!(a.stats(), b.stats());
    assert_eq!(a.last_stage1_plan(), b.last_stage1_plan());
    assert_eq!(a.last_stage2_plan(), b.last_stage2_plan());
    assert!(a.stats().stage1_plans >= 1 && a.stats().stage2_plans >= 1);
    // `run` resets the policy: the same policy replays the run bit for bit.
    let stats = *a.stats();
    let plan1 = a.last_stage1_plan().cloned();
    let (oc, bc) = run_once(&mut a, 3);
    assert_eq!(oa, oc);
    assert_eq!(ba, bc);
    assert_eq!(*a.stats(), stats);
    assert_eq!(a.last_stage1_plan().cloned(), plan1);
    // Another seed, another run.
    let (od, _) = run_once(&mut a, 4);
    assert_ne!(oa.final_gcm, od.final_gcm);
    // reset() clears everything.
    a.reset();
    assert_eq!(*a.stats(), Default::default());
    assert!(a.last_stage1_plan().is_none() && a.last_stage2_plan().is_none());
    assert_eq!(a.stage(), PlanStage::Stage1);
}

#[test]
fn config_from_toml_and_validation() {
    let c: Unswdst1Config = toml::from_str("population = 20\nsafety_radius = 60.0\n").unwrap();
    assert_eq!(c.population, 20);
    assert_eq!(c.safety_radius, Some(60.0));
    assert_eq!(c.generations, 150);
    assert_eq!(c.planner().path.waypoints, 3);
    let empty: Unswdst1Config = toml::from_str("").unwrap();
    assert_eq!(empty, Unswdst1Config::default());
    let new_keys: Unswdst1Config = toml::from_str(
        "initial_paths = \"uniform\"\nstage2_go_around = false\nstage2_shrink_replan = 0.5\n",
    )
    .unwrap();
    assert_eq!(new_keys.planner().path.initial, InitialPaths::Uniform);
    assert!(!new_keys.stage2_go_around);
    assert_eq!(new_keys.stage2_shrink_replan.to_bits(), 0.5f64.to_bits());
    assert_eq!(empty.initial_paths, InitialPaths::StraightAndBends);
    assert!(empty.stage2_go_around);
    assert!(toml::from_str::<Unswdst1Config>("populaton = 20\n").is_err());
    // Round trip (the `None`s are left out).
    let text = toml::to_string(&c).unwrap();
    assert!(!text.contains("obstacle_clearance"));
    assert_eq!(toml::from_str::<Unswdst1Config>(&text).unwrap(), c);
    let r = Unswdst1Config::default().resolved(&ModelParams::default());
    assert_eq!(r.safety_radius.to_bits(), 65f64.to_bits());
    assert_eq!(r.obstacle_clearance.to_bits(), 6.5f64.to_bits());
    assert_eq!(r.arrival_tolerance.to_bits(), 3f64.to_bits());
    let bad = |c: Unswdst1Config| match Unswdst1Policy::new(c, FIELD) {
        Err(e) => e.field().expect("a setting"),
        other => panic!("{other:?}"),
    };
    let d = Unswdst1Config::default;
    assert_eq!(
        bad(Unswdst1Config {
            population: 2,
            ..d()
        }),
        "population"
    );
    assert_eq!(
        bad(Unswdst1Config {
            generations: 0,
            ..d()
        }),
        "generations"
    );
    assert_eq!(bad(Unswdst1Config { samples: 1, ..d() }), "samples");
    assert_eq!(
        bad(Unswdst1Config {
            safety_radius: Some(-1.0),
            ..d()
        }),
        "safety_radius"
    );
    assert_eq!(
        bad(Unswdst1Config {
            driving_margin: f64::NAN,
            ..d()
        }),
        "driving_margin"
    );
    assert_eq!(
        bad(Unswdst1Config {
            rotation_step_deg: 0.0,
            ..d()
        }),
        "rotation_step_deg"
    );
    assert_eq!(
        bad(Unswdst1Config {
            stage2_replan_interval: 0,
            ..d()
        }),
        "stage2_replan_interval"
    );
    let e =
        Unswdst1Policy::new(d(), FieldBounds::new(Vec2::ZERO, Vec2::new(0.0, 5.0))).unwrap_err();
    assert_eq!(e.field(), None);
    assert_eq!(
        e.to_string(),
        "the field bounds must be finite with min < max"
    );
    assert_eq!(policy().name(), "unswdst1");
}

/// A column of sheep at x = 100 whose safety circles (r 65) span y ∈ [−25, 225]: inside the
/// 200 × 200 field no route leads from the dog on the left to the driving point on the right.
fn wall_world() -> World {
    let sheep = (1..=4).map(|k| Vec2::new(100.0, 40.0 * k as f64)).collect();
    World::new(sheep, Vec2::new(10.0, 100.0), vec![])
}

#[test]
fn open_field_stage1_searches_beyond_the_field() {
    // Default (open field): the search box is the field grown by r_s + clearance, so the DE
    // finds the route around the wall of safety circles, outside the field.
    let w = wall_world();
    let mut p = policy();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::FollowingPath);
    assert_eq!(p.stats().stage1_infeasible, 0);
    let plan = p.last_stage1_plan().unwrap();
    assert!(plan.is_feasible());
    assert!(plan.samples().iter().any(|q| !FIELD.contains(*q)));
    for q in plan.samples() {
        for s in &w.sheep {
            assert!(q.distance(*s) >= 65.0, "{q} within r_s of {s}");
        }
    }
    // The DE clamps way-points to its box: with the default they may leave the field (the
    // route round the wall needs y < −25 or y > 225).
    assert!(plan.waypoints().iter().any(|q| !FIELD.contains(*q)));
    // The old behaviour (`Some(0.0)`: the field itself as the box), and a paddock (the dog
    // cannot leave it, so no margin): every way-point inside the field.
    let old = Unswdst1Config {
        stage1_search_margin: Some(0.0),
        ..Unswdst1Config::default()
    };
    let mut paddock = wall_world();
    paddock.field = Field::Paddock {
        min: Vec2::ZERO,
        max: Vec2::splat(200.0),
    };
    for (config, world) in [(old, wall_world()), (Unswdst1Config::default(), paddock)] {
        let mut p = Unswdst1Policy::new(config, FIELD).unwrap();
        p.decide(&world.view(), 0, &mut rng);
        let plan = p.last_stage1_plan().unwrap();
        assert!(plan.waypoints().iter().all(|q| FIELD.contains(*q)));
    }
}

/// A flock at (80, 80) and, between it and the goal at the origin, a wall of eleven
/// overlapping obstacles along x + y = 100 from (0, 100) to (100, 0): the flock's way to the
/// goal first heads for one end of the wall, about 60° off the straight line.
fn walled_off_goal() -> World {
    let wall = (-5..=5)
        .map(|t| {
            Circle::new(
                Vec2::new(50.0 + 10.0 * t as f64, 50.0 - 10.0 * t as f64),
                8.0,
            )
        })
        .collect();
    World::new(
        gathered(Vec2::new(80.0, 80.0)),
        Vec2::new(190.0, 10.0),
        wall,
    )
}

#[test]
fn stage1_aim_puts_the_dog_behind_the_flock_for_its_way_to_the_goal() {
    let w = walled_off_goal();
    let view = w.view();
    let g = view.gcm;
    let angle = |a: Vec2, b: Vec2| a.angle_to(b).abs().to_degrees();
    let driving_point = |aim: Stage1Aim| {
        let config = Unswdst1Config {
            stage1_aim: aim,
            ..Unswdst1Config::default()
        };
        let mut p = Unswdst1Policy::new(config, FIELD).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        assert_eq!(p.decide(&view, 0, &mut rng).mode, DogMode::FollowingPath);
        p.last_stage1_plan().unwrap().target
    };
    // The paper's: on the ray from the goal through the GCM.
    let paper = driving_point(Stage1Aim::Goal);
    assert!(angle(paper - g, g - Vec2::ZERO) < 1e-9);
    // The default: opposite the first leg of the flock's shortest way to the goal (the flock
    // radius 9.2 is the spread 4.2 plus the obstacle range 5), far off the goal's ray.
    assert_eq!(Unswdst1Config::default().stage1_aim, Stage1Aim::FlockPath);
    let aimed = driving_point(Stage1Aim::FlockPath);
    let way = exact_shortest_path(g, Vec2::ZERO, &w.obstacles, 9.2).unwrap();
    let PathPiece::Segment { from, to } = way.pieces[0] else {
        panic!("the way starts with a segment: {:?}", way.pieces[0]);
    };
    assert!(from.distance(g) < 1e-9);
    assert!(angle(g - aimed, to - g) < 5.0, "{aimed}");
    assert!(angle(aimed - g, g - Vec2::ZERO) > 30.0, "{aimed}");
    // Both at the same distance from the GCM: the spread plus r_s plus the margin.
    assert!((aimed.distance(g) - paper.distance(g)).abs() < 1e-9);
    // Nothing in the way: the straight line to the goal, as the paper's.
    let open = World::new(
        gathered(Vec2::new(80.0, 80.0)),
        Vec2::new(190.0, 10.0),
        vec![],
    );
    let mut p = policy();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    p.decide(&open.view(), 0, &mut rng);
    let target = p.last_stage1_plan().unwrap().target;
    assert!(angle(target - g, g - Vec2::ZERO) < 1e-9, "{target}");
}

#[test]
fn stage1_aim_is_the_point_r_a_sqrt_n_plus_the_extra_along_the_way() {
    // An obstacle just off the flock's straight line to the goal: its way bends round the
    // obstacle within the first few units, so the aim's direction depends on how far along
    // the way it is taken: r_a·√N + lookahead_extra = 2·3 + 5 = 11 for N = 9.
    let rock = vec![Circle::new(Vec2::new(68.0, 69.4), 6.0)];
    let w = World::new(
        gathered(Vec2::new(80.0, 80.0)),
        Vec2::new(190.0, 10.0),
        rock,
    );
    let view = w.view();
    let g = view.gcm;
    let mut p = policy();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    p.decide(&view, 0, &mut rng);
    let aimed = p.last_stage1_plan().unwrap().target;
    // The wanted flock radius: the spread 3·√2 plus the obstacle range 5; the GCM is clear.
    let wanted = 3.0 * 2f64.sqrt() + 5.0;
    assert!(g.distance(w.obstacles[0].center) > 6.0 + wanted);
    let way = exact_shortest_path(g, Vec2::ZERO, &w.obstacles, wanted).unwrap();
    let direction = |p: Vec2| (g - p).normalize();
    let at = |s: f64| way.point_at_arc(s).unwrap();
    let along = (aimed - g).normalize();
    assert!(along.distance(direction(at(11.0))) < 1e-6, "{aimed}");
    // Other distances along the way give other directions (the test can tell them apart).
    for s in [3.0, 8.0, 14.0, 30.0] {
        assert!(along.distance(direction(at(s))) > 1e-3, "{s}");
    }
}

#[test]
fn stage1_after_collecting_waits_for_a_gathered_flock() {
    let config = Unswdst1Config {
        stage1_after_collecting: true,
        ..Unswdst1Config::default()
    };
    let mut p = Unswdst1Policy::new(config, FIELD).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    // A stray sheep 40 from the others: spread > f(10) ≈ 9.3, UNSWDST collects; no plan.
    let mut sheep = gathered(Vec2::new(80.0, 80.0));
    sheep.push(Vec2::new(120.0, 120.0));
    let w = World::new(sheep, Vec2::ZERO, vec![]);
    let cmd = p.decide(&w.view(), 0, &mut rng);
    let expected = shepherd_flock::UnswdstPolicy.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd, expected);
    assert_eq!(p.stats().stage1_plans, 0);
    assert_eq!(p.stats().fallback_steps, 1);
    // Gathered: stage 1 is planned.
    let w = World::new(gathered(Vec2::new(80.0, 80.0)), Vec2::ZERO, vec![]);
    let cmd = p.decide(&w.view(), 0, &mut rng);
    assert_eq!(cmd.mode, DogMode::FollowingPath);
    assert_eq!(p.stats().stage1_plans, 1);
}

#[test]
fn stage1_exit_angle_starts_stage2_behind_the_flock() {
    // The dog 100 from the GCM, 20° off the ray from the goal through it: outside every safety
    // circle, not at the driving point.
    let c = Vec2::new(80.0, 80.0);
    let back = Vec2::new(1.0, 1.0).normalize();
    let dog = c + Vec2::from_angle(20f64.to_radians()).rotate(back) * 100.0;
    let w = World::new(gathered(c), dog, vec![]);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut p = policy();
    assert_eq!(
        p.decide(&w.view(), 0, &mut rng).mode,
        DogMode::FollowingPath
    );
    let config = |deg| Unswdst1Config {
        stage1_exit_angle_deg: Some(deg),
        ..Unswdst1Config::default()
    };
    let mut p = Unswdst1Policy::new(config(10.0), FIELD).unwrap();
    assert_eq!(
        p.decide(&w.view(), 0, &mut rng).mode,
        DogMode::FollowingPath
    );
    let mut p = Unswdst1Policy::new(config(30.0), FIELD).unwrap();
    assert_eq!(p.decide(&w.view(), 0, &mut rng).mode, DogMode::DrivingPath);
    assert_eq!(p.stage(), PlanStage::Stage2);
    assert_eq!(p.stats().stage1_plans, 0);
    assert_eq!(
        Unswdst1Policy::new(config(200.0), FIELD)
            .err()
            .and_then(|e| e.field()),
        Some("stage1_exit_angle_deg")
    );
    assert!(matches!(
        Unswdst1Policy::new(
            Unswdst1Config {
                stage1_search_margin: Some(-1.0),
                ..Unswdst1Config::default()
            },
            FIELD
        ),
        Err(e) if e.field() == Some("stage1_search_margin")
    ));
}

#[test]
fn one_sample_per_step_pace_walks_the_stage1_path_in_p_minus_1_steps() {
    // The literal reading of "the shepherd traverses the way-points generated": each step the
    // dog steps onto the next of the P = 100 samples, so a single stage-1 plan takes 99 steps
    // however long the path is; at the default pace it takes about length / δ_s steps.
    let config: Unswdst1Config = toml::from_str("stage1_pace = \"one_sample_per_step\"").unwrap();
    assert_eq!(config.stage1_pace, Stage1Pace::OneSamplePerStep);
    // Seeds where neither run replans stage 1 (a replan restarts the pace); the first such
    // seed is checked.
    let single = (0..10).find_map(|seed| {
        let mut paced = Unswdst1Policy::new(config.clone(), layouts::FIELD).unwrap();
        let mut walked = Unswdst1Policy::new(Unswdst1Config::default(), layouts::FIELD).unwrap();
        let setup = table2::table2_setup(20, few_obstacles(), 2000, seed);
        let paced_run = Simulation::new(setup.clone(), seed)
            .unwrap()
            .run(&mut paced, &mut NoRecorder);
        let walked_run = Simulation::new(setup, seed)
            .unwrap()
            .run(&mut walked, &mut NoRecorder);
        (paced.stats().stage1_plans == 1 && walked.stats().stage1_plans == 1)
            .then_some((paced_run, walked_run, walked))
    });
    let (paced_run, walked_run, walked) = single.expect("a seed without stage-1 replans");
    // 99 steps onto the 99 samples after the start, less the last one or few: stage 1 ends
    // as soon as the dog is within the arrival tolerance (2·δ_s = 3) of the path's end, which
    // the last samples of a short path already are. The default pace needs ≈ length / δ_s
    // (≈ 200 here), so this range still tells the two apart.
    let following = paced_run.modes.following_path;
    assert!((95..=99).contains(&following), "{:?}", paced_run.modes);
    let plan = walked.last_stage1_plan().unwrap();
    let expected = plan.length() / 1.5;
    let steps = walked_run.modes.following_path as f64;
    assert!(
        (steps - expected).abs() < 0.2 * expected,
        "default pace: {steps} steps for a {:.1}-long path",
        plan.length()
    );
    assert!(paced_run.success && walked_run.success);
}

#[test]
fn stage1_follows_the_exact_path_where_the_de_is_far_from_it() {
    // DE seed 10 (from the policy's stream) ends its stage-1 plan 1.42 × the exact optimum on
    // this scene; seed 3 within 1.002 × it (measured).
    let w = World::new(gathered(Vec2::new(80.0, 80.0)), Vec2::ZERO, few_obstacles());
    let decide = |config: Unswdst1Config, seed: u64| {
        let mut p = Unswdst1Policy::new(config, FIELD).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let cmd = p.decide(&w.view(), 0, &mut rng);
        assert_eq!(cmd.mode, DogMode::FollowingPath);
        (
            p.last_stage1_plan().unwrap().clone(),
            p.stats().stage1_exact_paths,
            cmd,
        )
    };
    let (plan, exact_paths, cmd) = decide(Unswdst1Config::default(), 10);
    let exact = plan.exact().unwrap();
    assert!(
        plan.length() > 1.2 * exact.length,
        "{}",
        plan.length() / exact.length
    );
    assert!(plan.followed_exact);
    assert_eq!(exact_paths, 1);
    // The exact path resampled to the plan's P = 100 samples at equal arc length: the dog
    // heads for one of them, none of which is on the DE's path.
    let step = exact.length / 99.0;
    let resampled: Vec<Vec2> = (0..100)
        .map(|i| exact.point_at_arc(step * i as f64).unwrap())
        .collect();
    assert!(resampled[0].distance(w.dogs[0]) < 1e-9);
    assert!(resampled[99].distance(plan.target) < 1e-9);
    let target = cmd.target.unwrap();
    assert!(
        resampled.iter().any(|q| q.distance(target) < 1e-9),
        "{target}"
    );
    assert!(plan.samples().iter().all(|q| q.distance(target) > 0.5));
    // Off (Rust `None`): the DE's path, as the paper.
    let off = Unswdst1Config {
        stage1_exact_fallback: None,
        ..Unswdst1Config::default()
    };
    let (plan, exact_paths, cmd) = decide(off, 10);
    assert!(!plan.followed_exact);
    assert_eq!(exact_paths, 0);
    assert!(plan
        .samples()
        .iter()
        .any(|q| q.distance(cmd.target.unwrap()) < 1e-9));
    // Within the factor: the DE's path.
    let (plan, exact_paths, _) = decide(Unswdst1Config::default(), 3);
    assert!(plan.length() < 1.01 * plan.exact().unwrap().length);
    assert!(!plan.followed_exact);
    assert_eq!(exact_paths, 0);
    // A factor just above the DE's own ratio there (1.0011): the exact path.
    let tight = Unswdst1Config {
        stage1_exact_fallback: Some(1.0005),
        ..Unswdst1Config::default()
    };
    let (plan, exact_paths, _) = decide(tight, 3);
    assert!(plan.followed_exact);
    assert_eq!(exact_paths, 1);
    // At most 128 circles (9 sheep and the obstacles): far-off specks, which change neither
    // the DE's run nor the exact path, bring the count to 128 (followed) and 129 (not).
    for (specks, followed) in [(115, true), (116, false)] {
        let mut w = World::new(gathered(Vec2::new(80.0, 80.0)), Vec2::ZERO, few_obstacles());
        w.obstacles.extend(
            (0..specks).map(|k| Circle::new(Vec2::new(2000.0 + 3.0 * k as f64, -2000.0), 0.5)),
        );
        let mut p = policy();
        let mut rng = ChaCha8Rng::seed_from_u64(10);
        p.decide(&w.view(), 0, &mut rng);
        let plan = p.last_stage1_plan().unwrap();
        assert_eq!(w.sheep.len() + w.obstacles.len(), 13 + specks);
        assert!(plan.length() > 1.2 * plan.exact().unwrap().length);
        assert_eq!(plan.followed_exact, followed, "{specks} specks");
    }
    // The factor's range.
    for bad in [0.5, 2e6, f64::NAN] {
        let config = Unswdst1Config {
            stage1_exact_fallback: Some(bad),
            ..Unswdst1Config::default()
        };
        assert_eq!(
            Unswdst1Policy::new(config, FIELD)
                .err()
                .and_then(|e| e.field()),
            Some("stage1_exact_fallback")
        );
    }
}
