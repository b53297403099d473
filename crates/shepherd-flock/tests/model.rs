//! Hand-checked behaviour of the simulation step: sheep forces, grazing, the dog's step and the
//! stop rule, obstacles, RNG streams and degenerate states.

use rand::RngExt;
use shepherd_flock::{
    ChaCha8Rng, Circle, DogCommand, DogMode, Field, Goal, HerdingPolicy, ModelParams, Setup,
    Simulation, SuccessCriterion, Trajectory, UnswdstPolicy, Vec2, WorldView,
};

/// A policy that heads for a fixed point (or stays), optionally burning random numbers.
struct Fixed {
    target: Option<Vec2>,
    burn: usize,
}

impl Fixed {
    fn stay() -> Self {
        Self {
            target: None,
            burn: 0,
        }
    }

    fn towards(target: Vec2) -> Self {
        Self {
            target: Some(target),
            burn: 0,
        }
    }
}

impl HerdingPolicy for Fixed {
    fn decide(&mut self, _w: &WorldView<'_>, _dog: usize, rng: &mut ChaCha8Rng) -> DogCommand {
        for _ in 0..self.burn {
            let _: u64 = rng.random();
        }
        DogCommand {
            target: self.target,
            mode: DogMode::Other(7),
            step: None,
            ignore_stop_rule: false,
        }
    }
    fn name(&self) -> &str {
        "fixed"
    }
}

fn setup(params: ModelParams, sheep: Vec<Vec2>, dog: Vec2, obstacles: Vec<Circle>) -> Setup {
    Setup {
        params,
        sheep,
        dogs: vec![dog],
        obstacles,
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::new(-500.0, 0.0), 10.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 100,
        },
    }
}

fn close(a: Vec2, b: Vec2, tol: f64) -> bool {
    (a - b).length() < tol
}

/// Counts steps in which a lone, undisturbed sheep moves; each move must be one step long.
fn grazing_moves(p: f64, steps: usize) -> usize {
    let params = ModelParams {
        graze_probability: p,
        ..Default::default()
    };
    let far_dog = Vec2::new(1000.0, 0.0);
    let mut sim = Simulation::new(setup(params, vec![Vec2::ZERO], far_dog, vec![]), 11).unwrap();
    let mut stay = Fixed::stay();
    let mut moves = 0;
    for _ in 0..steps {
        let before = sim.sheep()[0];
        sim.step(&mut stay);
        let d = sim.sheep()[0].distance(before);
        if d > 0.0 {
            assert!(
                (d - 1.0).abs() < 1e-12,
                "a grazing step has length δ, got {d}"
            );
            moves += 1;
        }
    }
    moves
}

#[test]
fn grazing_probability_matches_p() {
    // Binomial(20000, p): mean 20000p, sd √(20000p(1−p)); accept ±5 sd.
    for p in [0.05, 0.2] {
        let n = 20_000.0;
        let moves = grazing_moves(p, 20_000) as f64;
        let sd = (n * p * (1.0 - p)).sqrt();
        assert!((moves - n * p).abs() < 5.0 * sd, "p = {p}: {moves} moves");
    }
    assert_eq!(grazing_moves(0.0, 2000), 0);
}

#[test]
fn a_lone_sheep_flees_the_dog_in_a_straight_line() {
    // No inertia, no noise, N = 1 (no LCM): the heading is exactly away from the dog.
    let params = ModelParams {
        inertia_weight: 0.0,
        sheep_noise_weight: 0.0,
        ..Default::default()
    };
    let mut sim = Simulation::new(
        setup(params, vec![Vec2::new(3.0, 4.0)], Vec2::ZERO, vec![]),
        1,
    )
    .unwrap();
    sim.step(&mut Fixed::stay());
    assert!(close(sim.sheep()[0], Vec2::new(3.6, 4.8), 1e-12));
    assert!(close(sim.sheep_headings()[0], Vec2::new(0.6, 0.8), 1e-12));
    assert_eq!(
        sim.dogs()[0],
        Vec2::ZERO,
        "a dog told to stay does not move"
    );
}

#[test]
fn sheep_attraction_and_repulsion_terms() {
    // Two sheep 1 apart (< r_a = 2) on the x axis, a dog far below (disturbing, r_s = 65).
    // Weights: only ρ_a (2) and c (1.05) and ρ_s (1) active. For the left sheep:
    // repulsion (−1, 0)·2, attraction to the other (+1, 0)·1.05, dog (0, 1)·1 (dog at (−0.5, −60)
    // is not exactly below, so compute it).
    let params = ModelParams {
        inertia_weight: 0.0,
        sheep_noise_weight: 0.0,
        obstacle_sheep_weight: 0.0,
        ..Default::default()
    };
    let a = Vec2::new(0.0, 0.0);
    let b = Vec2::new(1.0, 0.0);
    let dog = Vec2::new(0.5, -60.0);
    let mut sim = Simulation::new(setup(params, vec![a, b], dog, vec![]), 1).unwrap();
    sim.step(&mut Fixed::stay());
    let dog_term = (a - dog).normalize();
    let expect = (Vec2::new(-2.0, 0.0) + Vec2::new(1.05, 0.0) + dog_term).normalize();
    assert!(
        close(sim.sheep()[0], a + expect, 1e-12),
        "{:?} vs {:?}",
        sim.sheep()[0],
        a + expect
    );
}

/// A dog at (−20, 0) without noise or obstacle repulsion, headed for (20, 0) straight across
/// `obstacle`; the only sheep is far away, so the stop rule never holds it.
fn dog_driven_across(obstacle: Circle) -> (Simulation, Fixed) {
    let params = ModelParams {
        dog_noise_weight: 0.0,
        obstacle_dog_weight: 0.0,
        ..Default::default()
    };
    let sim = Simulation::new(
        setup(
            params,
            vec![Vec2::new(500.0, 0.0)],
            Vec2::new(-20.0, 0.0),
            vec![obstacle],
        ),
        1,
    )
    .unwrap();
    (sim, Fixed::towards(Vec2::new(20.0, 0.0)))
}

#[test]
fn obstacle_repels_an_undisturbed_sheep_and_is_never_entered() {
    // Sheep 3 from the boundary of an obstacle (within range 5), no grazing, dog far:
    // it walks straight away from the centre, one step per step, until out of range.
    let params = ModelParams {
        graze_probability: 0.0,
        ..Default::default()
    };
    let obs = Circle::new(Vec2::ZERO, 10.0);
    let start = Vec2::new(13.0 * 0.6, 13.0 * 0.8);
    let mut sim = Simulation::new(
        setup(params, vec![start], Vec2::new(1000.0, 0.0), vec![obs]),
        1,
    )
    .unwrap();
    let mut stay = Fixed::stay();
    sim.step(&mut stay);
    assert!(close(
        sim.sheep()[0],
        Vec2::new(14.0 * 0.6, 14.0 * 0.8),
        1e-12
    ));
    for _ in 0..5 {
        sim.step(&mut stay);
    }
    // 13 → 14 → 15 (out of range: distance to boundary 5 is not < 5): stays at 15.
    assert!(
        (sim.sheep()[0].length() - 15.0).abs() < 1e-9,
        "{}",
        sim.sheep()[0].length()
    );

    // A dog driven straight into the obstacle stops at its boundary, never inside.
    let (mut sim, mut into) = dog_driven_across(obs);
    for _ in 0..30 {
        sim.step(&mut into);
        assert!(!obs.contains(sim.dogs()[0]));
    }
    assert!(
        sim.dogs()[0].x < -9.99 && sim.dogs()[0].x > -10.5,
        "{:?}",
        sim.dogs()[0]
    );
}

#[test]
fn a_dog_cannot_step_over_a_small_obstacle() {
    // Radius 0.5 < δ_s = 1.5: with end positions only, the dog (steps at x = −20 + 1.5·t)
    // would jump from x = −0.5 to x = 1 across it. It stops where it first meets it instead.
    let obs = Circle::new(Vec2::ZERO, 0.5);
    let (mut sim, mut into) = dog_driven_across(obs);
    for _ in 0..30 {
        sim.step(&mut into);
        assert!(!obs.contains(sim.dogs()[0]));
        assert!(sim.dogs()[0].x < 0.0, "{:?}", sim.dogs()[0]);
    }
    assert!((sim.dogs()[0].x + 0.5).abs() < 1e-6, "{:?}", sim.dogs()[0]);
}

#[test]
fn dog_steps_towards_its_target_and_obeys_the_stop_rule() {
    let params = ModelParams {
        dog_noise_weight: 0.0,
        ..Default::default()
    };
    // Sheep 10 away from the dog: the dog moves δ_s = 1.5 towards (0, 100).
    let mut sim = Simulation::new(
        setup(
            params.clone(),
            vec![Vec2::new(10.0, 0.0)],
            Vec2::ZERO,
            vec![],
        ),
        1,
    )
    .unwrap();
    let mut up = Fixed::towards(Vec2::new(0.0, 100.0));
    sim.step(&mut up);
    assert!(close(sim.dogs()[0], Vec2::new(0.0, 1.5), 1e-12));
    assert_eq!(sim.dog_modes()[0], DogMode::Other(7));
    assert!(!sim.dogs_stopped()[0]);
    // Sheep 5.9 < 3·r_a = 6 away: the dog does not move.
    let mut sim = Simulation::new(
        setup(params, vec![Vec2::new(5.9, 0.0)], Vec2::ZERO, vec![]),
        1,
    )
    .unwrap();
    sim.step(&mut up);
    assert_eq!(sim.dogs()[0], Vec2::ZERO);
    assert!(sim.dogs_stopped()[0]);
}

/// A policy that backs away from the close sheep, ignoring the stop rule.
struct Escape;

impl HerdingPolicy for Escape {
    fn decide(&mut self, w: &WorldView<'_>, dog: usize, _rng: &mut ChaCha8Rng) -> DogCommand {
        let away = w.away_from_close_sheep(dog);
        DogCommand::go(w.dogs[dog] + 10.0 * away, DogMode::Other(9)).ignoring_stop_rule()
    }
    fn name(&self) -> &str {
        "escape"
    }
}

#[test]
fn a_command_ignoring_the_stop_rule_moves_the_dog_away_from_the_close_sheep() {
    let params = ModelParams {
        dog_noise_weight: 0.0,
        ..Default::default()
    };
    // Sheep at (5.9, 0) and (0, 5.9): both within 3·r_a = 6 of the dog at the origin, so the
    // stop rule would hold it; the escape direction is −(1, 1)/√2, one step δ_s = 1.5 long.
    let sheep = vec![Vec2::new(5.9, 0.0), Vec2::new(0.0, 5.9)];
    let mut sim = Simulation::new(setup(params.clone(), sheep, Vec2::ZERO, vec![]), 1).unwrap();
    let away = sim.view().away_from_close_sheep(0);
    assert!(close(away, Vec2::splat(-0.5f64.sqrt()), 1e-12), "{away:?}");
    sim.step(&mut Escape);
    assert!(close(
        sim.dogs()[0],
        Vec2::splat(-1.5 * 0.5f64.sqrt()),
        1e-12
    ));
    assert!(!sim.dogs_stopped()[0]);
    assert_eq!(sim.dog_modes()[0], DogMode::Other(9));
    // No sheep within the stop distance: away from the GCM ((20, 0) → −x).
    let sim = Simulation::new(
        setup(
            params.clone(),
            vec![Vec2::new(20.0, 0.0)],
            Vec2::ZERO,
            vec![],
        ),
        1,
    )
    .unwrap();
    assert!(close(sim.view().away_from_close_sheep(0), -Vec2::X, 1e-12));
    // Two close sheep exactly opposite: their pushes cancel, so away from the GCM
    // ((0, 14) with a third sheep far up → −y).
    let sheep = vec![
        Vec2::new(3.0, 1.0),
        Vec2::new(-3.0, 1.0),
        Vec2::new(0.0, 40.0),
    ];
    let sim =
        Simulation::new(setup(params.clone(), sheep, Vec2::new(0.0, 1.0), vec![]), 1).unwrap();
    assert!(close(sim.view().away_from_close_sheep(0), -Vec2::Y, 1e-12));
    // Dog on the GCM with no close sheep: zero.
    let sheep = vec![Vec2::new(30.0, 0.0), Vec2::new(-30.0, 0.0)];
    let sim = Simulation::new(setup(params, sheep, Vec2::ZERO, vec![]), 1).unwrap();
    assert_eq!(sim.view().away_from_close_sheep(0), Vec2::ZERO);
}

#[test]
fn the_policy_stream_does_not_shift_the_noise() {
    let mk = || {
        let sheep = (0..20)
            .map(|i| Vec2::new((i % 5) as f64 * 3.0, (i / 5) as f64 * 3.0))
            .collect();
        Simulation::new(
            setup(ModelParams::default(), sheep, Vec2::new(-30.0, 0.0), vec![]),
            9,
        )
        .unwrap()
    };
    let (mut a, mut b) = (mk(), mk());
    let mut pa = Fixed::towards(Vec2::new(50.0, 50.0));
    let mut pb = Fixed {
        target: Some(Vec2::new(50.0, 50.0)),
        burn: 13,
    };
    for _ in 0..50 {
        a.step(&mut pa);
        b.step(&mut pb);
    }
    let bits = |s: &Simulation| {
        s.sheep()
            .iter()
            .chain(s.dogs())
            .flat_map(|p| [p.x.to_bits(), p.y.to_bits()])
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&a), bits(&b));
    // ... while a different seed does change them.
    let from_a = |seed| {
        Simulation::new(
            setup(
                ModelParams::default(),
                a.sheep().to_vec(),
                a.dogs()[0],
                vec![],
            ),
            seed,
        )
        .unwrap()
    };
    let (mut c, mut d) = (from_a(10), from_a(11));
    c.step(&mut pa);
    d.step(&mut pa);
    assert_ne!(bits(&c), bits(&d));
}

fn all_finite(s: &Simulation) -> bool {
    s.sheep()
        .iter()
        .chain(s.dogs())
        .chain(s.sheep_headings())
        .all(|p| p.is_finite())
}

#[test]
fn degenerate_states_produce_no_nan() {
    let goal_at = |g: Vec2, sheep: Vec<Vec2>, dog: Vec2| Setup {
        goal: Goal {
            region: Circle::new(g, 5.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 200,
        },
        ..setup(ModelParams::default(), sheep, dog, vec![])
    };
    let cases = [
        // Coincident sheep, the dog on top of them, GCM and sheep exactly on the goal.
        goal_at(Vec2::ZERO, vec![Vec2::ZERO; 5], Vec2::ZERO),
        // N = 1 with the dog on the sheep.
        goal_at(
            Vec2::new(50.0, 0.0),
            vec![Vec2::new(1.0, 1.0)],
            Vec2::new(1.0, 1.0),
        ),
        // Two coincident sheep far from a goal; the dog on the goal.
        goal_at(
            Vec2::new(-40.0, 0.0),
            vec![Vec2::new(3.0, 3.0); 2],
            Vec2::new(-40.0, 0.0),
        ),
    ];
    for setup in cases {
        let mut sim = Simulation::new(setup, 3).unwrap();
        // Step past the success check: drive the steps by hand.
        let mut p = UnswdstPolicy;
        for _ in 0..200 {
            sim.step(&mut p);
            assert!(all_finite(&sim));
        }
        let mut traj = Trajectory::default();
        let out = sim.run(&mut p, &mut traj);
        assert!(out.final_spread.is_finite() && out.final_gcm.is_finite());
    }
}

#[test]
fn run_stops_at_the_cap_or_on_success() {
    // A dog that stays: the flock never reaches a goal 500 away; the run ends at the cap.
    let mut sim = Simulation::new(
        setup(
            ModelParams::default(),
            vec![Vec2::ZERO; 3],
            Vec2::new(100.0, 0.0),
            vec![],
        ),
        1,
    )
    .unwrap();
    let out = sim.run(&mut Fixed::stay(), &mut shepherd_flock::NoRecorder);
    assert!(!out.success);
    assert_eq!(out.steps, 100);
    assert_eq!(out.modes.other, 100);
    // A flock already in the goal succeeds at step 0.
    let s = Setup {
        goal: Goal {
            region: Circle::new(Vec2::ZERO, 5.0),
            criterion: SuccessCriterion::Gcm,
            max_steps: 100,
        },
        ..setup(
            ModelParams::default(),
            vec![Vec2::new(1.0, 0.0), Vec2::new(-8.0, 0.0)],
            Vec2::new(100.0, 0.0),
            vec![],
        )
    };
    let out = Simulation::new(s, 1)
        .unwrap()
        .run(&mut UnswdstPolicy, &mut shepherd_flock::NoRecorder);
    assert!(out.success);
    assert_eq!(out.steps, 0);
}

#[test]
fn params_deserialise_with_defaults_and_reject_unknown_fields() {
    let p: ModelParams = toml::from_str("dog_step = 2.0\nneighbours = { fraction = 0.7 }").unwrap();
    assert_eq!(p.dog_step.to_bits(), 2.0f64.to_bits());
    assert_eq!(p.neighbours, shepherd_flock::NeighbourRule::Fraction(0.7));
    assert_eq!(p.sheep_dog_range.to_bits(), 65.0f64.to_bits());
    assert!(toml::from_str::<ModelParams>("dog_speed = 2.0").is_err());
    let p: ModelParams = toml::from_str("neighbours = \"all_others\"").unwrap();
    assert_eq!(p.neighbours, shepherd_flock::NeighbourRule::AllOthers);
}

/// A policy that heads for a fixed point with its own step length.
struct Paced {
    target: Vec2,
    step: f64,
}

impl HerdingPolicy for Paced {
    fn decide(&mut self, _w: &WorldView<'_>, _dog: usize, _rng: &mut ChaCha8Rng) -> DogCommand {
        DogCommand::go(self.target, DogMode::FollowingPath).with_step(self.step)
    }
    fn name(&self) -> &str {
        "paced"
    }
}

#[test]
fn a_command_may_set_its_own_step_length_and_bad_lengths_fall_back_to_delta_s() {
    let params = ModelParams {
        dog_noise_weight: 0.0,
        ..Default::default()
    };
    let far_sheep = vec![Vec2::new(200.0, 0.0)];
    for (step, expected) in [(3.25, 3.25), (0.0, 0.0), (f64::NAN, 1.5), (-2.0, 1.5)] {
        let mut sim = Simulation::new(
            setup(params.clone(), far_sheep.clone(), Vec2::ZERO, vec![]),
            1,
        )
        .unwrap();
        let mut policy = Paced {
            target: Vec2::new(0.0, 100.0),
            step,
        };
        sim.step(&mut policy);
        assert!(
            close(sim.dogs()[0], Vec2::new(0.0, expected), 1e-12),
            "step {step}: {:?}",
            sim.dogs()[0]
        );
    }
}
