//! Each strategy's rule against targets, slots and sectors computed by hand on small scenes.

use shepherd_flock::*;
use shepherd_team::{BaseRule, DogProfile, StrategyKind, TeamConfig, TeamPolicy};

struct Scene {
    sheep: Vec<Vec2>,
    dogs: Vec<Vec2>,
    goal: Goal,
    params: ModelParams,
}

impl Scene {
    fn new(sheep: Vec<Vec2>, dogs: Vec<Vec2>, goal_radius: f64) -> Self {
        Self {
            sheep,
            dogs,
            goal: Goal {
                region: Circle::new(Vec2::ZERO, goal_radius),
                criterion: SuccessCriterion::AllSheep,
                max_steps: 100,
            },
            params: ModelParams::default(),
        }
    }

    fn plan(&self, config: TeamConfig) -> Vec<DogRecord> {
        let view = WorldView {
            sheep: &self.sheep,
            sheep_headings: &[],
            dogs: &self.dogs,
            goal: &self.goal,
            obstacles: &[],
            field: &Field::Open,
            params: &self.params,
            step: 0,
            gcm: gcm(&self.sheep),
        };
        let mut team = TeamPolicy::new(config).expect("valid");
        team.plan(&view).to_vec()
    }
}

fn close(a: Option<Vec2>, b: Vec2) -> bool {
    a.is_some_and(|a| a.distance(b) < 1e-9)
}

fn polar(deg: f64, r: f64) -> Vec2 {
    let a = deg.to_radians();
    Vec2::new(a.cos(), a.sin()) * r
}

/// A 3 × 3 grid of sheep, 1 apart, centred on (100, 0): GCM (100, 0), width 2 across the
/// drive direction, `f(9) = 2·9^(2/3) ≈ 8.65` (no strays); `P_d = (100 + 2·√9, 0) = (106, 0)`.
fn grid() -> Vec<Vec2> {
    (0..9)
        .map(|i| Vec2::new(99.0 + f64::from(i % 3), -1.0 + f64::from(i / 3)))
        .collect()
}

#[test]
fn independent_dogs_all_take_the_single_dog_rule_and_a_blind_dog_idles() {
    let mut sheep = grid();
    sheep.push(Vec2::new(100.0, 40.0)); // a stray above the flock
    let s = Scene::new(
        sheep,
        vec![Vec2::new(150.0, 0.0), Vec2::new(-300.0, 0.0)],
        15.0,
    );
    let mut c = TeamConfig::new(StrategyKind::Independent, 2);
    c.base = BaseRule::Strombom;
    let r = s.plan(c.clone());
    // Both collect the stray (sheep 9), heading r_a = 2 behind it on the ray from the GCM
    // (100, 4): (100, 42).
    for rec in &r {
        assert_eq!((rec.role, rec.sheep), (DogRole::Collect, Some(9)));
        assert!(close(rec.target, Vec2::new(100.0, 42.0)), "{rec:?}");
    }
    // Dog 1 sees only 50 around it: nothing, so it is idle.
    c.dogs[1].sensing_radius = Some(50.0);
    let r = s.plan(c);
    assert_eq!(r[1].role, DogRole::Idle);
    assert_eq!(r[1].target, None);
}

#[test]
fn farthest_baseline_collapses_every_dog_onto_one_sheep() {
    let sheep = vec![
        Vec2::new(10.0, 0.0),
        Vec2::new(30.0, 0.0),
        Vec2::new(0.0, 50.0),
    ];
    let dogs = vec![
        Vec2::new(40.0, 0.0),
        Vec2::new(0.0, 80.0),
        Vec2::new(-20.0, -20.0),
    ];
    let r = Scene::new(sheep, dogs, 5.0).plan(TeamConfig::new(StrategyKind::Farthest, 3));
    for rec in &r {
        // (0, 50) is farthest from the goal; the push point is r_a = 2 beyond it: (0, 52).
        assert_eq!(rec.sheep, Some(2));
        assert!(close(rec.target, Vec2::new(0.0, 52.0)));
    }
}

#[test]
fn farthest_takes_the_first_of_equally_far_sheep_outside_the_goal_that_it_senses() {
    // Sheep 0 (0, 50) and 2 (50, 0) are equally far from the goal (0, 0) and farthest; sheep 1
    // is nearer and comes after the first; sheep 3 is inside the goal circle (radius 5).
    let sheep = vec![
        Vec2::new(0.0, 50.0),
        Vec2::new(10.0, 0.0),
        Vec2::new(50.0, 0.0),
        Vec2::new(1.0, 1.0),
    ];
    let dogs = vec![Vec2::new(-20.0, -20.0), Vec2::new(60.0, 0.0)];
    let mut c = TeamConfig::new(StrategyKind::Farthest, 2);
    // Dog 1 senses 15 around it: only sheep 2 (10 away).
    c.dogs[1].sensing_radius = Some(15.0);
    let r = Scene::new(sheep, dogs.clone(), 5.0).plan(c.clone());
    assert_eq!(r[0].sheep, Some(0), "the tie goes to the lower index");
    assert_eq!(r[1].sheep, Some(2), "a sheep out of sight is not chased");
    // Every sheep in the goal: nothing to chase.
    let r = Scene::new(vec![Vec2::new(1.0, 1.0)], dogs, 5.0).plan(c);
    assert!(r
        .iter()
        .all(|rec| rec.role == DogRole::Idle && rec.sheep.is_none()));
}

/// Eight sheep round (99.75, 0), stray A (100, 50) and stray B (170, 0): GCM (106.8, 5),
/// f(10) ≈ 9.28; B (63.4 from the GCM) is farther than A (45.5). Dog 0 waits near A, dog 1
/// near B, dog 2 far away.
fn two_strays() -> Scene {
    let mut sheep: Vec<Vec2> = (0..8)
        .map(|i| Vec2::new(99.0 + f64::from(i % 4) * 0.5, -0.5 + f64::from(i / 4)))
        .collect();
    sheep.push(Vec2::new(100.0, 50.0));
    sheep.push(Vec2::new(170.0, 0.0));
    let dogs = vec![
        Vec2::new(100.0, 70.0),
        Vec2::new(190.0, 0.0),
        Vec2::new(300.0, 300.0),
    ];
    Scene::new(sheep, dogs, 15.0)
}

#[test]
fn roster_matches_collectors_by_total_distance_not_dog_index() {
    let s = two_strays();
    let g = gcm(&s.sheep);
    assert!((g - Vec2::new(106.8, 5.0)).length() < 1e-9);
    for kind in [StrategyKind::Roster, StrategyKind::MatchingArc] {
        let mut c = TeamConfig::new(kind, 3);
        c.base = BaseRule::Strombom;
        let r = s.plan(c);
        // Index order would send dog 0 to the farthest stray, B; the matching sends dog 0 to
        // A (sheep 8) and dog 1 to B (sheep 9); dog 2 drives on the single slot, P_d.
        assert_eq!(
            (r[0].role, r[0].sheep),
            (DogRole::Collect, Some(8)),
            "{kind}"
        );
        assert_eq!(
            (r[1].role, r[1].sheep),
            (DogRole::Collect, Some(9)),
            "{kind}"
        );
        assert_eq!((r[2].role, r[2].slot), (DogRole::Drive, Some(0)), "{kind}");
        let pd = s.params.driving_point(g, Vec2::ZERO, 10);
        assert!(close(r[2].target, pd), "{kind}");
        assert!(close(r[0].target, s.params.collecting_point(s.sheep[8], g)));
    }
}

#[test]
fn roster_keeps_a_driver_and_honours_pinned_roles() {
    let s = two_strays();
    // Two dogs, two strays: one collects (B, the farther, nearest to dog 1), one drives.
    let mut c = TeamConfig::new(StrategyKind::Roster, 2);
    c.base = BaseRule::Strombom;
    let two = Scene {
        dogs: s.dogs[..2].to_vec(),
        ..two_strays()
    };
    let r = two.plan(c.clone());
    assert_eq!((r[1].role, r[1].sheep), (DogRole::Collect, Some(9)));
    assert_eq!(r[0].role, DogRole::Drive);
    // Dog 1 pinned to drive: dog 0 collects B instead.
    c.dogs[1] = DogProfile {
        role: Some(shepherd_team::PinnedRole::Drive),
        ..DogProfile::default()
    };
    let r = two.plan(c);
    assert_eq!((r[0].role, r[0].sheep), (DogRole::Collect, Some(9)));
    assert_eq!(r[1].role, DogRole::Drive);
}

#[test]
fn roster_changes_its_collector_count_only_after_the_hysteresis() {
    // Start gathered (no strays, both drive), then a stray appears: the roster waits
    // `hysteresis_steps` = 3 steps before a dog collects; matching collects at once.
    let far = Vec2::new(100.0, 60.0);
    let mut c = TeamConfig::new(StrategyKind::Roster, 2);
    c.hysteresis_steps = 3;
    c.base = BaseRule::Strombom;
    let mut roster = TeamPolicy::new(c.clone()).expect("valid");
    let mut matching = TeamPolicy::new(TeamConfig {
        strategy: StrategyKind::MatchingArc,
        ..c
    })
    .expect("valid");
    let goal = Goal {
        region: Circle::new(Vec2::ZERO, 15.0),
        criterion: SuccessCriterion::AllSheep,
        max_steps: 100,
    };
    let params = ModelParams::default();
    let dogs = [Vec2::new(150.0, 10.0), Vec2::new(150.0, -10.0)];
    let mut with_stray = grid();
    with_stray.push(far);
    let scenes = [
        grid(),
        with_stray.clone(),
        with_stray.clone(),
        with_stray.clone(),
        with_stray,
    ];
    let mut collectors = Vec::new();
    for (step, sheep) in scenes.iter().enumerate() {
        let w = WorldView {
            sheep,
            sheep_headings: &[],
            dogs: &dogs,
            goal: &goal,
            obstacles: &[],
            field: &Field::Open,
            params: &params,
            step: step as u64,
            gcm: gcm(sheep),
        };
        let count = |r: &[DogRecord]| r.iter().filter(|r| r.role == DogRole::Collect).count();
        collectors.push((count(roster.plan(&w)), count(matching.plan(&w))));
    }
    assert_eq!(collectors, [(0, 0), (0, 1), (0, 1), (1, 1), (1, 1)]);
}

#[test]
fn driver_slots_are_unique_and_paired_in_angle_order() {
    // Dogs at −45°, +50° and 0° about the GCM (100, 0); no strays, so all three drive.
    let g = Vec2::new(100.0, 0.0);
    let dogs = vec![
        g + polar(-45.0, 70.0),
        g + polar(50.0, 70.0),
        g + polar(0.0, 100.0),
    ];
    let s = Scene::new(grid(), dogs, 15.0);
    // Arc: radius |P_d − GCM| = 6, half-width asin((2/2 + r_a)/6) = 30°: slots at −30°, 0°,
    // +30° about the GCM; the dog at −45° takes slot 0, at +50° slot 2, at 0° slot 1.
    let r = s.plan(TeamConfig::new(StrategyKind::MatchingArc, 3));
    assert_eq!(
        r.iter().map(|r| r.slot).collect::<Vec<_>>(),
        [Some(0), Some(2), Some(1)]
    );
    assert!(close(r[0].target, g + polar(-30.0, 6.0)));
    assert!(close(r[1].target, g + polar(30.0, 6.0)));
    assert!(close(r[2].target, Vec2::new(106.0, 0.0)));
    // Roster line through P_d across the drive direction, 2·f(9)/3 apart.
    let spacing = 2.0 * 2.0 * 9f64.powf(2.0 / 3.0) / 3.0;
    let r = s.plan(TeamConfig::new(StrategyKind::Roster, 3));
    assert_eq!(
        r.iter().map(|r| r.slot).collect::<Vec<_>>(),
        [Some(0), Some(2), Some(1)]
    );
    assert!(close(r[0].target, Vec2::new(106.0, -spacing)));
    assert!(close(r[1].target, Vec2::new(106.0, spacing)));
}

/// Sheep at 10°, 30° and 80° about the goal (distances 20, 50, 40); dogs at 0° and 90°.
fn fan() -> Scene {
    let sheep = vec![polar(10.0, 20.0), polar(30.0, 50.0), polar(80.0, 40.0)];
    Scene::new(sheep, vec![polar(0.0, 100.0), polar(90.0, 100.0)], 5.0)
}

fn sector_deg(r: &DogRecord) -> [f64; 2] {
    let [a, b] = r.sector.expect("a sector");
    [a.to_degrees(), b.to_degrees()]
}

fn near(a: [f64; 2], b: [f64; 2]) -> bool {
    (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9
}

#[test]
fn peer_to_peer_sectors_are_the_angular_voronoi_cells() {
    let r = fan().plan(TeamConfig::new(StrategyKind::SectorsPeer, 2));
    // Dog 0 (0°): from half-way to dog 1 clockwise (270° away) to half-way anticlockwise
    // (90° away): [−135°, 45°]; it holds the 10° and 30° sheep and chases the farther (1).
    assert!(
        near(sector_deg(&r[0]), [-135.0, 45.0]),
        "{:?}",
        sector_deg(&r[0])
    );
    assert!(
        near(sector_deg(&r[1]), [45.0, 225.0]),
        "{:?}",
        sector_deg(&r[1])
    );
    assert_eq!((r[0].sheep, r[1].sheep), (Some(1), Some(2)));
    assert!(close(r[0].target, polar(30.0, 52.0)));
}

#[test]
fn leader_follower_sectors_start_at_the_leader() {
    let r = fan().plan(TeamConfig::new(StrategyKind::SectorsLeader, 2));
    // Two sectors of 180°, the leader's centred on its 0°: [−90°, 90°] holds all three
    // sheep, so the follower's [90°, 270°] is empty and it idles.
    assert!(near(sector_deg(&r[0]), [-90.0, 90.0]));
    assert!(near(sector_deg(&r[1]), [90.0, 270.0]));
    assert_eq!(r[0].sheep, Some(1));
    assert_eq!((r[1].role, r[1].sheep), (DogRole::Idle, None));
}

#[test]
fn static_sectors_split_the_flocks_first_extent() {
    let r = fan().plan(TeamConfig::new(StrategyKind::SectorsStatic, 2));
    // Extent 10°…80° in two sectors of 35°: [10°, 45°] (10° and 30° sheep) for the dog at 0°,
    // [45°, 80°] (the 80° sheep on its far edge) for the dog at 90°.
    assert!(
        near(sector_deg(&r[0]), [10.0, 45.0]),
        "{:?}",
        sector_deg(&r[0])
    );
    assert!(near(sector_deg(&r[1]), [45.0, 80.0]));
    assert_eq!((r[0].sheep, r[1].sheep), (Some(1), Some(2)));
}

#[test]
fn global_selection_gives_the_farthest_target_to_the_nearest_dog() {
    let r = fan().plan(TeamConfig::new(StrategyKind::SectorsGlobal, 2));
    // The 30° sheep (50 from the goal) first: dog 0 is 62 from it, dog 1 87; then the 80°
    // sheep goes to dog 1. No sectors recorded.
    assert_eq!((r[0].sheep, r[1].sheep), (Some(1), Some(2)));
    assert_eq!(r[0].sector, None);
}

#[test]
fn local_exclusion_ignores_targets_a_nearby_dog_is_closer_to() {
    // A (0, 150) is 150 from the goal, B (20, 120) 121.7. Dog 0 (0, 100) is 50 from A, dog 1
    // (10, 100) 51: dog 1 ignores A and takes B (22.4 from it, 28.3 from dog 0).
    let sheep = vec![Vec2::new(0.0, 150.0), Vec2::new(20.0, 120.0)];
    let s = Scene::new(
        sheep,
        vec![Vec2::new(0.0, 100.0), Vec2::new(10.0, 100.0)],
        5.0,
    );
    let r = s.plan(TeamConfig::new(StrategyKind::LocalExclusion, 2));
    assert_eq!((r[0].sheep, r[1].sheep), (Some(0), Some(1)));
    // With ξ = 5 the dogs do not know each other: both chase A.
    let mut c = TeamConfig::new(StrategyKind::LocalExclusion, 2);
    c.exclusion_radius = Some(5.0);
    let r = s.plan(c);
    assert_eq!((r[0].sheep, r[1].sheep), (Some(0), Some(0)));
}

#[test]
fn arc_encirclement_spaces_the_dogs_over_delta() {
    // Two dogs, herd speed fraction 0.5: Δ = 120°, slots at ±60° about the GCM (100, 0) at
    // the driving distance 6.
    let g = Vec2::new(100.0, 0.0);
    let s = Scene::new(
        grid(),
        vec![g + polar(80.0, 50.0), g + polar(-80.0, 50.0)],
        15.0,
    );
    let r = s.plan(TeamConfig::new(StrategyKind::Arc, 2));
    assert_eq!((r[0].slot, r[1].slot), (Some(1), Some(0)));
    assert!(
        close(r[0].target, g + polar(60.0, 6.0)),
        "{:?}",
        r[0].target
    );
    assert!(close(r[1].target, g + polar(-60.0, 6.0)));
    let mut c = TeamConfig::new(StrategyKind::Arc, 2);
    c.arc_degrees = Some(90.0);
    assert!(close(s.plan(c)[0].target, g + polar(45.0, 6.0)));
}

#[test]
fn a_dog_with_its_own_speed_steps_that_far() {
    let setup = Setup {
        params: ModelParams {
            dog_noise_weight: 0.0,
            ..ModelParams::default()
        },
        sheep: grid(),
        dogs: vec![Vec2::new(200.0, 0.0), Vec2::new(200.0, 50.0)],
        obstacles: vec![],
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::ZERO, 15.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 10,
        },
    };
    let mut c = TeamConfig::new(StrategyKind::Arc, 2);
    c.dogs[1].speed = Some(3.0);
    let mut team = TeamPolicy::new(c).expect("valid");
    let mut sim = Simulation::new(setup, 1).expect("valid");
    let before = sim.dogs().to_vec();
    sim.step(&mut team);
    assert!((sim.dogs()[0].distance(before[0]) - 1.5).abs() < 1e-9);
    assert!((sim.dogs()[1].distance(before[1]) - 3.0).abs() < 1e-9);
}
