//! The navigator on scenes built to trap the dog: a gap narrower than twice the obstacles'
//! repulsion range (issue 16's wedge) and a sheep pinned between the dog and an obstacle (the
//! stop-rule deadlock).

use shepherd_flock::{
    ChaCha8Rng, DogCommand, DogMode, Field, Goal, HerdingPolicy, ModelParams, Setup, Simulation,
    SuccessCriterion, WorldView,
};
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;
use shepherd_planning::{Navigated, NavigationConfig};

/// Heads for one point, always.
struct Go(Vec2);

impl HerdingPolicy for Go {
    fn decide(&mut self, _w: &WorldView<'_>, _dog: usize, _rng: &mut ChaCha8Rng) -> DogCommand {
        DogCommand::go(self.0, DogMode::Collecting)
    }
    fn name(&self) -> &str {
        "go"
    }
}

fn sim(sheep: Vec<Vec2>, dog: Vec2, obstacles: Vec<Circle>, seed: u64) -> Simulation {
    let setup = Setup {
        params: ModelParams::default(),
        sheep,
        dogs: vec![dog],
        obstacles,
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::new(1000.0, 1000.0), 1.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 100_000,
        },
    };
    Simulation::new(setup, seed).unwrap()
}

/// Two obstacles 7 apart edge to edge, the dog north of the gap and its target south of it; a
/// sheep far away so that nothing else happens. Returns the steps until the dog is within 2 of
/// the target (or `None` after `cap` steps) and the navigator's longest stall.
fn through_the_gap(config: NavigationConfig, seed: u64, cap: u64) -> (Option<u64>, u64, u64) {
    let pair = vec![
        Circle::new(Vec2::new(-13.5, 0.0), 10.0),
        Circle::new(Vec2::new(13.5, 0.0), 10.0),
    ];
    let target = Vec2::new(0.0, -40.0);
    let mut s = sim(
        vec![Vec2::new(500.0, 500.0)],
        Vec2::new(2.0, 30.0),
        pair,
        seed,
    );
    let mut policy = Navigated::new(Go(target), config);
    let mut reached = None;
    for _ in 0..cap {
        s.step(&mut policy);
        if s.dogs()[0].distance(target) < 2.0 {
            reached = Some(s.steps());
            break;
        }
    }
    let stats = policy.navigator(0).unwrap().stats();
    (reached, stats.longest_stall, stats.stalls)
}

#[test]
fn the_published_dog_wedges_in_a_narrow_gap_and_the_routed_dog_goes_round() {
    for seed in 0..5 {
        let (reached, stall, stalls) = through_the_gap(NavigationConfig::published(), seed, 400);
        assert_eq!(
            reached, None,
            "seed {seed}: the straight-line dog got through"
        );
        assert!(stall > 100, "seed {seed}: longest stall {stall}");
        // One stall counted per 25 steps of it.
        assert!(stalls >= stall / 25, "seed {seed}: {stalls} stalls");
        let (reached, stall, stalls) = through_the_gap(NavigationConfig::robust(), seed, 400);
        assert_eq!(stalls, 0);
        // Round one obstacle at 5.75 clearance: ≈ 90 of path at 1.5 per step.
        let steps = reached.unwrap_or_else(|| panic!("seed {seed}: the routed dog never arrived"));
        assert!(steps < 90, "seed {seed}: {steps} steps");
        assert!(stall < 5, "seed {seed}: longest stall {stall}");
    }
}

/// Circles of radius 5 on a ring of radius 30 round the origin, at most 2 apart edge to edge
/// but for two openings: `north` wide facing +y and `south` wide facing −y.
fn ring_with_openings(north: f64, south: f64) -> Vec<Circle> {
    let (rho, r) = (30.0, 5.0);
    let angle = |gap: f64| 2.0 * ((2.0 * r + gap) / (2.0 * rho)).asin();
    let half_n = angle(north) / 2.0;
    let half_s = angle(south) / 2.0;
    // Each side, from the north opening to the south one.
    let span = std::f64::consts::PI - half_n - half_s;
    let n = (span / angle(2.0)).ceil() as usize + 1;
    let spacing = span / (n - 1) as f64;
    let mut out = Vec::new();
    for side in [1.0, -1.0] {
        for k in 0..n {
            let a = std::f64::consts::FRAC_PI_2 - side * (half_n + k as f64 * spacing);
            out.push(Circle::new(Vec2::new(a.cos(), a.sin()) * rho, r));
        }
    }
    out
}

#[test]
fn where_the_grown_obstacles_close_every_way_the_dog_takes_a_gap_it_can_pass() {
    // The target inside a ring: the opening facing the dog is 8 wide (the dog, pushed with
    // weight 2 by both obstacles within 5 of it, cannot pass: the plain obstacles' shortest
    // way), the one on the far side 10.6 (passable, closed at the clearance 5.75).
    let target = Vec2::ZERO;
    for seed in 0..3 {
        let mut s = sim(
            vec![Vec2::new(500.0, 500.0)],
            Vec2::new(0.0, 60.0),
            ring_with_openings(8.0, 10.6),
            seed,
        );
        let mut policy = Navigated::new(Go(target), NavigationConfig::robust());
        let reached = (0..400).find(|_| {
            s.step(&mut policy);
            s.dogs()[0].distance(target) < 2.0
        });
        // Round the ring (≈ 60 + π·35 ≈ 170) at 1.5 per step: ≈ 115 steps.
        let steps = reached.unwrap_or_else(|| panic!("seed {seed}: the dog never arrived"));
        assert!(steps < 150, "seed {seed}: {steps} steps");
        let stall = policy.navigator(0).unwrap().stats().longest_stall;
        assert!(stall < 5, "seed {seed}: longest stall {stall}");
    }
}

/// A sheep in the notch between two obstacles 1 apart, the dog above it and its target below
/// it: the dog pushes the sheep into the notch, the obstacles push it back up at the dog, and
/// the stop rule holds the dog. Returns the longest run of steps the stop rule held the dog,
/// and the escapes started.
fn pinned(config: NavigationConfig, steps: u64) -> (u64, u64) {
    let notch = vec![
        Circle::new(Vec2::new(-10.5, 0.0), 10.0),
        Circle::new(Vec2::new(10.5, 0.0), 10.0),
    ];
    let mut s = sim(vec![Vec2::new(0.0, 12.0)], Vec2::new(0.0, 40.0), notch, 3);
    let mut policy = Navigated::new(Go(Vec2::new(0.0, 9.0)), config);
    let (mut held, mut longest) = (0, 0);
    for _ in 0..steps {
        s.step(&mut policy);
        held = if s.dogs_stopped()[0] { held + 1 } else { 0 };
        longest = longest.max(held);
    }
    (longest, policy.navigator(0).unwrap().stats().escapes)
}

#[test]
fn the_stop_rule_holds_the_published_dog_for_good_and_the_escape_releases_it() {
    let (longest, escapes) = pinned(NavigationConfig::published(), 300);
    assert!(longest > 250, "published: held {longest} steps");
    assert_eq!(escapes, 0);
    let robust = NavigationConfig::robust();
    let (longest, escapes) = pinned(robust.clone(), 300);
    assert!(
        longest <= robust.escape_after,
        "robust: held {longest} steps"
    );
    assert!(escapes >= 1, "robust: {escapes} escapes");
    // Without the detour the dog walks straight back into the sheep and escapes again and
    // again.
    let no_detour = NavigationConfig {
        detour_steps: 0,
        ..robust
    };
    let (longest, again) = pinned(no_detour.clone(), 300);
    assert!(
        longest <= no_detour.escape_after,
        "no detour: held {longest}"
    );
    assert!(again > 5 && again > escapes, "no detour: {again} escapes");
}

#[test]
fn navigation_is_deterministic_and_a_published_navigator_changes_nothing() {
    let run = |nav: Option<NavigationConfig>| {
        let rock = vec![Circle::new(Vec2::new(30.0, 30.0), 8.0)];
        let sheep = (0..10)
            .map(|i| Vec2::new(50.0 + f64::from(i % 3) * 2.0, 50.0 + f64::from(i / 3) * 2.0))
            .collect();
        let mut s = sim(sheep, Vec2::ZERO, rock, 9);
        let mut plain = shepherd_flock::UnswdstPolicy;
        let mut steered = nav.map(|c| Navigated::new(shepherd_flock::UnswdstPolicy, c));
        for _ in 0..500 {
            match steered.as_mut() {
                None => s.step(&mut plain),
                Some(p) => s.step(p),
            }
        }
        (s.sheep().to_vec(), s.dogs().to_vec())
    };
    let plain = run(None);
    assert_eq!(plain, run(Some(NavigationConfig::published())));
    assert_eq!(
        run(Some(NavigationConfig::robust())),
        run(Some(NavigationConfig::robust()))
    );
}
