//! The `unswdst1` team strategy (issue 13 §3): a team of one is the paper's policy bit for
//! bit; the drivers' slots behind the flock path's sub-goal; a collector's DE path round the
//! sheep's circles and the obstacles; replanning when the roles change; same seed, same run.

use rand::SeedableRng;
use shepherd_flock::*;
use shepherd_planning::{FieldBounds, Unswdst1Config, Unswdst1Policy};
use shepherd_team::{collector_circles, CollectorScene, StrategyKind, TeamConfig, TeamPolicy};

fn bounds() -> FieldBounds {
    FieldBounds::square(200.0)
}

fn team(m: usize) -> TeamPolicy {
    TeamPolicy::with_planner(
        TeamConfig::new(StrategyKind::Unswdst1, m),
        Unswdst1Config::default(),
        bounds(),
    )
    .expect("valid")
}

/// A team without its stage 1: stage 2 from the first step.
fn driving_team(m: usize) -> TeamPolicy {
    let mut c = TeamConfig::new(StrategyKind::Unswdst1, m);
    c.stage1 = false;
    TeamPolicy::with_planner(c, Unswdst1Config::default(), bounds()).expect("valid")
}

/// Table 2's scene: 20 sheep in [60, 100]², the goal at the origin, one obstacle in the way.
fn table2(m: usize, seed: u64) -> Setup {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let obstacles = vec![Circle::new(Vec2::new(40.0, 40.0), 10.0)];
    let sheep = spawn_uniform(
        20,
        Vec2::splat(60.0),
        Vec2::splat(100.0),
        &obstacles,
        &mut rng,
    )
    .expect("spawn");
    Setup {
        params: ModelParams::default(),
        sheep,
        dogs: (0..m).map(|k| Vec2::new(10.0 * k as f64, 0.0)).collect(),
        obstacles,
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::ZERO, 15.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 1030,
        },
    }
}

fn bits(t: &Trajectory) -> Vec<u64> {
    t.frames
        .iter()
        .flat_map(|f| f.sheep.iter().chain(&f.dogs))
        .flat_map(|p| [p.x.to_bits(), p.y.to_bits()])
        .collect()
}

#[test]
fn a_team_of_one_is_the_papers_policy_bit_for_bit() {
    for seed in [1, 2] {
        let mut single = Unswdst1Policy::new(Unswdst1Config::default(), bounds()).expect("valid");
        let mut one = team(1);
        let (mut a, mut b) = (Trajectory::default(), Trajectory::default());
        let out_a = Simulation::new(table2(1, seed), seed)
            .expect("valid")
            .run(&mut single, &mut a);
        let out_b = Simulation::new(table2(1, seed), seed)
            .expect("valid")
            .run(&mut one, &mut b);
        assert!(out_a.success, "{out_a:?}");
        assert_eq!(out_a, out_b);
        assert_eq!(bits(&a), bits(&b));
        assert_eq!(
            one.unswdst1_policy().expect("unswdst1").stats(),
            single.stats()
        );
        assert!(single.stats().stage1_plans > 0 && single.stats().stage2_plans > 0);
        // The team records dog 0's role and target every step.
        assert!(b.frames[1..].iter().all(|f| f.dog_records.len() == 1
            && f.dog_records[0].role != DogRole::Idle
            && f.dog_records[0].target.is_some_and(|t| t.is_finite())));
    }
}

#[test]
fn the_same_seed_gives_the_same_team_run_bit_for_bit() {
    let run = |seed: u64| {
        let mut t = team(3);
        let mut traj = Trajectory::default();
        let mut setup = table2(3, seed);
        // Two strays far from the flock, so the collectors plan.
        setup.sheep[0] = Vec2::new(150.0, 180.0);
        setup.sheep[1] = Vec2::new(180.0, 30.0);
        let out = Simulation::new(setup, seed)
            .expect("valid")
            .run(&mut t, &mut traj);
        let stats = *t.unswdst1_stats().expect("unswdst1");
        (out, traj, stats)
    };
    let (out, a, stats) = run(4);
    let (out2, b, stats2) = run(4);
    assert_eq!(out, out2);
    assert_eq!(a, b);
    assert_eq!(stats, stats2);
    assert!(
        stats.stage2_plans > 0 && stats.collector_plans > 0,
        "{stats:?}"
    );
    assert!(a.frames[1..]
        .iter()
        .any(|f| f.dog_records.iter().any(|r| r.role == DogRole::Collect)));
    // Another seed: another run.
    assert_ne!(bits(&a), bits(&run(5).1));
}

/// A 3 × 3 grid of sheep, 1 apart, centred on (100, 0); the goal at the origin.
fn grid() -> Vec<Vec2> {
    (0..9)
        .map(|i| Vec2::new(99.0 + f64::from(i % 3), -1.0 + f64::from(i / 3)))
        .collect()
}

struct Scene {
    sheep: Vec<Vec2>,
    dogs: Vec<Vec2>,
    obstacles: Vec<Circle>,
    goal: Goal,
    params: ModelParams,
}

impl Scene {
    fn new(sheep: Vec<Vec2>, dogs: Vec<Vec2>, obstacles: Vec<Circle>) -> Self {
        Self {
            sheep,
            dogs,
            obstacles,
            goal: Goal {
                region: Circle::new(Vec2::ZERO, 15.0),
                criterion: SuccessCriterion::AllSheep,
                max_steps: 100,
            },
            params: ModelParams::default(),
        }
    }

    fn view(&self, step: u64) -> WorldView<'_> {
        WorldView {
            sheep: &self.sheep,
            sheep_headings: &[],
            dogs: &self.dogs,
            goal: &self.goal,
            obstacles: &self.obstacles,
            field: &Field::Open,
            params: &self.params,
            step,
            gcm: gcm(&self.sheep),
        }
    }
}

#[test]
fn drivers_take_the_arc_slots_behind_the_gcm_from_the_paths_sub_goal() {
    // No strays: all three drive. The flock path runs straight from the GCM (100, 0) to the
    // goal, so the sub-goal is r_a·√9 + 5 = 11 ahead, (89, 0), and the arc is about the GCM
    // through P_d = (106, 0): radius 6, its chord the flock's width 2 + 2·r_a = 6, i.e. 60°
    // wide; slots at −30°, 0°, +30°, paired in angle order.
    let dogs = vec![
        Vec2::new(150.0, -40.0),
        Vec2::new(150.0, 40.0),
        Vec2::new(160.0, 0.0),
    ];
    let scene = Scene::new(grid(), dogs, vec![]);
    let mut t = driving_team(3);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let recs = t.plan_with_rng(&scene.view(0), &mut rng).to_vec();
    let path = t.flock_path().expect("a flock path");
    assert!(path[0].distance(Vec2::new(100.0, 0.0)) < 1e-9);
    assert!(path.last().expect("samples").distance(Vec2::ZERO) < 1e-9);
    assert!(recs.iter().all(|r| r.role == DogRole::Drive));
    assert_eq!(
        recs.iter().map(|r| r.slot).collect::<Vec<_>>(),
        [Some(0), Some(2), Some(1)]
    );
    let at = |deg: f64| {
        Vec2::new(100.0, 0.0) + Vec2::new(deg.to_radians().cos(), deg.to_radians().sin()) * 6.0
    };
    for (r, want) in recs.iter().zip([at(-30.0), at(30.0), at(0.0)]) {
        let got = r.target.expect("a slot");
        // The DE's path is straight up to its own tolerance: the slots within 0.05.
        assert!(got.distance(want) < 0.05, "{got} vs {want}");
    }
    let stats = t.unswdst1_stats().expect("unswdst1");
    assert_eq!((stats.stage2_plans, stats.collector_plans), (1, 0));
}

/// The grid plus a stray at (100, 60), an obstacle between it and dog 0 at (100, 140).
fn stray_scene() -> Scene {
    let mut sheep = grid();
    sheep.push(Vec2::new(100.0, 60.0));
    let dogs = vec![
        Vec2::new(100.0, 140.0),
        Vec2::new(150.0, -40.0),
        Vec2::new(160.0, 0.0),
    ];
    Scene::new(
        sheep,
        dogs,
        vec![Circle::new(Vec2::new(100.0, 100.0), 10.0)],
    )
}

#[test]
fn a_collector_walks_a_de_path_round_the_obstacle_outside_the_sheeps_circles() {
    let scene = stray_scene();
    let w = scene.view(0);
    let mut t = driving_team(3);
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let recs = t.plan_with_rng(&w, &mut rng).to_vec();
    // Dog 0 is nearest to the stray's collecting point: it collects, the others drive.
    assert_eq!(recs[0].role, DogRole::Collect);
    assert_eq!(recs[0].sheep, Some(9));
    assert!(recs[1..].iter().all(|r| r.role == DogRole::Drive));
    let target = w.collecting_point(9);
    let path = t.collector_path(0).expect("a feasible path").to_vec();
    assert!(path[0].distance(scene.dogs[0]) < 1e-9);
    assert!(path.last().expect("samples").distance(target) < 1e-9);
    // Round the obstacle grown by the planner's clearance (5 + 1.5 = 6.5), not through it.
    let length: f64 = path.windows(2).map(|p| p[0].distance(p[1])).sum();
    assert!(length > scene.dogs[0].distance(target) + 1.0, "{length}");
    assert!(path
        .iter()
        .all(|p| p.distance(Vec2::new(100.0, 100.0)) >= 16.5 - 1e-9));
    // Outside every circle of the rule (the other sheep's circles shrunk to 0.9 × the
    // distance from the collecting point to the flock, its stray's circle).
    let circles = collector_circles(&CollectorScene {
        dog: scene.dogs[0],
        target,
        stray: 9,
        sheep: &scene.sheep,
        safety_radius: 65.0,
        obstacles: &scene.obstacles,
        obstacle_clearance: 6.5,
        other_paths: &[],
        path_radius: 3.0,
    });
    assert_eq!(circles.len(), 9 + 1 + 1);
    let r = circles[0].radius;
    assert!(r > 50.0 && r < 56.0, "{r}");
    for p in &path {
        for c in &circles {
            assert!(p.distance(c.center) >= c.radius - 1e-9, "{p} in {c:?}");
        }
    }
    // The record's target is the path's next point, not the collecting point.
    assert!(path.iter().any(|&p| Some(p) == recs[0].target));
}

#[test]
fn a_new_stray_replans_and_a_steady_one_does_not() {
    let mut scene = stray_scene();
    let mut t = driving_team(3);
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    t.plan_with_rng(&scene.view(0), &mut rng);
    let first = *t.unswdst1_stats().expect("unswdst1");
    assert_eq!(first.replan_assignment, 1);
    // The same world a step later: nothing to replan.
    t.plan_with_rng(&scene.view(1), &mut rng);
    assert_eq!(*t.unswdst1_stats().expect("unswdst1"), first);
    // The stray rejoins the flock and sheep 0 strays to the other side: dog 1 is nearest to
    // its collecting point now. Dog 0 drives (its path dropped), dog 1 plans at once.
    scene.sheep[9] = Vec2::new(100.0, 1.5);
    scene.sheep[0] = Vec2::new(110.0, -60.0);
    let w = scene.view(2);
    let recs = t.plan_with_rng(&w, &mut rng).to_vec();
    let stats = *t.unswdst1_stats().expect("unswdst1");
    assert_eq!(recs[1].role, DogRole::Collect);
    assert_eq!(recs[1].sheep, Some(0));
    assert_eq!(recs[0].role, DogRole::Drive);
    assert!(t.collector_path(0).is_none());
    assert_eq!(stats.replan_assignment, 2);
    assert!(stats.collector_plans > first.collector_plans);
    let path = t.collector_path(1).expect("a path");
    assert!(
        path.last()
            .expect("samples")
            .distance(w.collecting_point(0))
            < 1e-9
    );
}

#[test]
fn collector_circles_drop_what_would_contain_an_end_and_thin_other_paths() {
    let sheep = [Vec2::new(50.0, 0.0), Vec2::new(50.0, 20.0)];
    // An obstacle whose grown disc (radius 6 + 6.5) contains the start: kept as it is.
    let obstacles = [
        Circle::new(Vec2::new(10.0, 0.0), 6.0),
        Circle::new(Vec2::new(30.0, 40.0), 5.0),
    ];
    // Another collector's path: 100 samples along the x axis from the start, x = 0 to 99.
    let other: Vec<Vec2> = (0..100).map(|k| Vec2::new(f64::from(k), 0.0)).collect();
    let paths = [other.as_slice()];
    let scene = CollectorScene {
        dog: Vec2::ZERO,
        target: Vec2::new(52.0, 0.0),
        stray: 0,
        sheep: &sheep,
        safety_radius: 65.0,
        obstacles: &obstacles,
        obstacle_clearance: 6.5,
        other_paths: &paths,
        path_radius: 3.0,
    };
    let c = collector_circles(&scene);
    assert_eq!(c[2], Circle::new(Vec2::new(10.0, 0.0), 6.0));
    assert_eq!(c[3], Circle::new(Vec2::new(30.0, 40.0), 11.5));
    let along: Vec<Vec2> = c[4..].iter().map(|c| c.center).collect();
    // Every 10th sample: x = 0, 10, …, 90, less x = 0 (contains the start) and x = 50 (within
    // 3 of the end (52, 0)).
    let want: Vec<Vec2> = [10, 20, 30, 40, 60, 70, 80, 90]
        .iter()
        .map(|&x| Vec2::new(f64::from(x), 0.0))
        .collect();
    assert_eq!(along, want);
    assert!(c[4..].iter().all(|c| c.radius.to_bits() == 3f64.to_bits()));
    // A sheep on an end: no sheep circles at all (the stray's own circle remains).
    let on_end = [Vec2::new(50.0, 0.0), Vec2::new(52.0, 0.0)];
    let c = collector_circles(&CollectorScene {
        sheep: &on_end,
        other_paths: &[],
        ..scene
    });
    assert_eq!(c[0], Circle::new(Vec2::new(50.0, 0.0), 1.0));
    assert_eq!(c.len(), 3);
}

#[test]
fn bad_planner_settings_are_an_error_naming_the_setting() {
    let bad = Unswdst1Config {
        generations: 0,
        ..Unswdst1Config::default()
    };
    let e = TeamPolicy::with_planner(TeamConfig::new(StrategyKind::Unswdst1, 2), bad, bounds())
        .unwrap_err();
    assert_eq!(e.field(), "generations");
    // The work bound of every plan (restarts × population × generations × samples).
    let dear = Unswdst1Config {
        population: 10_000,
        generations: 10_000,
        ..Unswdst1Config::default()
    };
    assert!(
        TeamPolicy::with_planner(TeamConfig::new(StrategyKind::Unswdst1, 2), dear, bounds())
            .is_err()
    );
    let empty = FieldBounds::new(Vec2::splat(1.0), Vec2::splat(0.0));
    let e = TeamPolicy::with_planner(
        TeamConfig::new(StrategyKind::Unswdst1, 2),
        Unswdst1Config::default(),
        empty,
    )
    .unwrap_err();
    assert_eq!(e.field(), "planner");
    // Other strategies ignore the planner.
    assert!(
        TeamPolicy::with_planner(TeamConfig::new(StrategyKind::Arc, 2), bad_clone(), empty).is_ok()
    );
}

fn bad_clone() -> Unswdst1Config {
    Unswdst1Config {
        generations: 0,
        ..Unswdst1Config::default()
    }
}

#[test]
fn sixty_four_dogs_plan_for_a_thousand_sheep_with_strays_and_stay_finite() {
    // 1,000 sheep gathered in [60, 140]² (f(1000) = 200 covers them) plus 20 of them moved
    // 250 out on a ring: 20 strays, so 20 collectors plan among ~1,000 circles each.
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let mut sheep =
        spawn_uniform(1000, Vec2::splat(60.0), Vec2::splat(140.0), &[], &mut rng).expect("spawn");
    for (k, s) in sheep.iter_mut().take(20).enumerate() {
        let a = std::f64::consts::TAU * k as f64 / 20.0;
        *s = Vec2::new(100.0, 100.0) + Vec2::new(a.cos(), a.sin()) * 250.0;
    }
    let setup = Setup {
        params: ModelParams::default(),
        sheep,
        dogs: (0..64)
            .map(|k| Vec2::new(190.0, 10.0 + 180.0 * k as f64 / 64.0))
            .collect(),
        obstacles: vec![Circle::new(Vec2::new(30.0, 30.0), 8.0)],
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::ZERO, 15.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 6,
        },
    };
    let mut t = driving_team(64);
    let mut traj = Trajectory::default();
    let out = Simulation::new(setup, 2)
        .expect("valid")
        .run(&mut t, &mut traj);
    assert_eq!((out.diverged, out.steps), (None, 6));
    let stats = t.unswdst1_stats().expect("unswdst1");
    // At least one plan per stray (more when the matching swaps strays between collectors as
    // they move: matching_arc's assignment has no hysteresis).
    assert!(stats.replan_assignment >= 20, "{stats:?}");
    assert_eq!(
        stats.plan_errors + stats.collector_infeasible,
        0,
        "{stats:?}"
    );
    for f in &traj.frames[1..] {
        assert_eq!(f.dog_records.len(), 64);
        // Every stray has its own collector, but the ring sheep on the goal's side of the
        // flock may lie in UNSWDST's band (ignored) as the sub-goal moves.
        let collectors = f
            .dog_records
            .iter()
            .filter(|r| r.role == DogRole::Collect)
            .count();
        assert!((19..=20).contains(&collectors), "{collectors}");
        assert!(f.sheep.iter().chain(&f.dogs).all(|p| p.is_finite()));
        assert!(f
            .dog_records
            .iter()
            .filter_map(|r| r.target)
            .all(|p| p.is_finite()));
    }
}

#[test]
fn in_the_teams_stage_1_every_dog_walks_round_the_flock_to_its_slot() {
    // Three dogs at the goal corner, the flock between them and its far side: a straight walk
    // to the slots behind the flock would cross it. Stage 1 keeps every dog out of the
    // sheep's safety circles (r_s = 65, as planned; the sheep move a little while the dogs
    // walk), nobody collects, each dog keeps its own slot, and stage 2 follows.
    let mut t = team(3);
    let mut traj = Trajectory::default();
    let out = Simulation::new(table2(3, 6), 6)
        .expect("valid")
        .run(&mut t, &mut traj);
    let stats = *t.unswdst1_stats().expect("unswdst1");
    let ended = stats.stage1_ended_at.expect("stage 1 ended") as usize;
    assert!(!stats.stage1_timed_out, "{stats:?}");
    assert!(ended > 50 && stats.collector_plans >= 3, "{stats:?}");
    for f in &traj.frames[1..=ended] {
        assert!(f.dog_records.iter().all(|r| r.role == DogRole::Drive));
        let mut slots: Vec<usize> = f.dog_records.iter().filter_map(|r| r.slot).collect();
        slots.sort_unstable();
        assert_eq!(slots, [0, 1, 2]);
        for d in &f.dogs {
            let near = f
                .sheep
                .iter()
                .map(|s| s.distance(*d))
                .fold(f64::INFINITY, f64::min);
            assert!(near > 50.0, "a dog {near} from a sheep at step {}", f.step);
        }
    }
    assert!(stats.stage2_plans > 0);
    assert!(out.success, "{out:?}");
}

#[test]
fn a_collector_heads_beyond_its_nearest_sample_never_back_to_it() {
    // Dog 0 plans at step 0, then stands 1.6 (> δ_s) to the side of its path's first sample:
    // that sample is its nearest, and pure pursuit heads for a later one.
    let mut scene = stray_scene();
    let mut t = driving_team(3);
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    t.plan_with_rng(&scene.view(0), &mut rng);
    let path = t.collector_path(0).expect("a path").to_vec();
    let dir = (path[1] - path[0]) / path[1].distance(path[0]);
    scene.dogs[0] = path[0] + Vec2::new(-dir.y, dir.x) * 1.6;
    let recs = t.plan_with_rng(&scene.view(1), &mut rng).to_vec();
    assert_eq!(t.collector_path(0), Some(path.as_slice()), "no replan");
    let aim = recs[0].target.expect("a target");
    let k = path.iter().position(|&p| p == aim).expect("a sample");
    assert!(k >= 1, "aims at sample {k}");
}

#[test]
fn plan_without_a_stream_seeds_one_from_the_step() {
    // `plan` (no stream) is `plan_with_rng` with a stream seeded by the step number.
    let scene = stray_scene();
    let (mut a, mut b) = (driving_team(3), driving_team(3));
    let by_plan = a.plan(&scene.view(7)).to_vec();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let by_rng = b.plan_with_rng(&scene.view(7), &mut rng).to_vec();
    assert_eq!(by_plan, by_rng);
    assert_eq!(a.collector_path(0), b.collector_path(0));
    assert!(a.collector_path(0).is_some());
}
