//! The authors' model (`ModelKind::Authors`): a step worked out by hand from the equations of
//! MatlabShepherding (`sheepflocking.m`, `FlockingStatistics.m`, `sheepvehiclemodel.m`,
//! `StrombomTracking.m`), the speed caps, the kick, the field's edges, no stop rule, and a
//! proptest that positions stay finite, in the paddock and outside obstacles.

use proptest::prelude::*;
use shepherd_flock::{
    ChaCha8Rng, Circle, DogCommand, DogMode, Field, Goal, HerdingPolicy, ModelKind, ModelParams,
    Setup, Simulation, SuccessCriterion, UnswdstPolicy, Vec2, WorldView,
};

/// Heads for a fixed point.
struct Towards(Vec2);

impl HerdingPolicy for Towards {
    fn decide(&mut self, _w: &WorldView<'_>, _dog: usize, _rng: &mut ChaCha8Rng) -> DogCommand {
        DogCommand::go(self.0, DogMode::Other(1))
    }
    fn name(&self) -> &str {
        "towards"
    }
}

/// The authors' parameters with a fixed initial velocity `(v0, v0)`.
fn params(v0: f64) -> ModelParams {
    ModelParams {
        initial_velocity: [v0, v0],
        ..ModelParams::authors()
    }
}

fn setup(params: ModelParams, sheep: Vec<Vec2>, dog: Vec2, field: Field) -> Setup {
    Setup {
        params,
        sheep,
        dogs: vec![dog],
        obstacles: Vec::new(),
        field,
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

#[test]
fn authors_defaults_are_the_matlab_values() {
    // Testing.m: CollisionRange 0.4, CohesionRange 30, InfluenceRange 65, WeightCollision 2,
    // WeightCohesion 1.05, InfluenceOfDogWeight 1, WeightOfInertia 0.5, speed limits 1.5 / 2.0,
    // DrivingCollectingPointsSafetyDistance 1; MultiSheepSingleSheepdog.m: 0.5 + rand/2.
    let p = ModelParams::authors();
    p.validate().unwrap();
    assert_eq!(p.kind, ModelKind::Authors);
    let values: [(f64, f64); 13] = [
        (p.sheep_sheep_range, 0.4),
        (p.cohesion_range, 30.0),
        (p.sheep_dog_range, 65.0),
        (p.sheep_repulsion_weight, 2.0),
        (p.attraction_weight, 1.05),
        (p.dog_repulsion_weight, 1.0),
        (p.inertia_weight, 0.5),
        (p.sheep_step, 1.5),
        (p.dog_step, 2.0),
        (p.point_offset, 1.0),
        (p.sheep_noise_weight, 0.0),
        (p.dog_noise_weight, 0.0),
        (p.dog_stop_factor, 0.0),
    ];
    for (got, want) in values {
        assert_eq!(got.to_bits(), want.to_bits(), "{got} vs {want}");
    }
    assert_eq!(
        p.initial_velocity.map(f64::to_bits),
        [0.5f64, 1.0].map(f64::to_bits)
    );
    // f(N) = 0.4·√(2N): N = 50 → 4; driving point 1 + f(N) behind the GCM, collecting point
    // 1 + r_a = 1.4 behind the sheep.
    assert!((p.herd_radius(50) - 4.0).abs() < 1e-12);
    let pd = p.driving_point(Vec2::new(30.0, 40.0), Vec2::ZERO, 50);
    assert!(close(pd, Vec2::new(33.0, 44.0), 1e-12), "{pd:?}");
    let pc = p.collecting_point(Vec2::new(10.0, 0.0), Vec2::ZERO);
    assert!(close(pc, Vec2::new(11.4, 0.0), 1e-12), "{pc:?}");
    // Strömbom's geometry is unchanged: f(8) = 2·8^(2/3) = 8, P_d = r_a·√N behind.
    let s = ModelParams::strombom();
    assert!((s.herd_radius(8) - 8.0).abs() < 1e-12);
    let pd = s.driving_point(Vec2::new(30.0, 40.0), Vec2::ZERO, 9);
    assert!(close(pd, Vec2::new(33.6, 44.8), 1e-12), "{pd:?}");
}

#[test]
fn one_step_worked_by_hand() {
    // Sheep A (0, 0), B (0.3, 0), C (0, 20); dog at (0, −30); every previous velocity
    // v = (0.5, 0.5). All three are within 65 of the dog and within 30 of each other; only A
    // and B are within 0.4 of each other.
    //
    // A: C = mean(B, C) − A = (0.15, 10), |C| = 10.0011249…, soft(C) = C / 10.0111249…;
    //    R = A − B = (−0.3, 0), soft(R) = (−0.3 / 0.31, 0); dog term unit(A − dog) = (0, 1).
    //    u = 0.5 v + 1.05 soft(C) + 2 soft(R) + (0, 1) = (−1.6697514, 2.2988332),
    //    |u| = 2.8412504 > 1.5, so v' = 1.5 u / |u| = (−0.8815228, 1.2136381).
    // B: C = (−0.3, 10), R = (0.3, 0), dog term (0.3, 30) / 30.0015; u = (2.1640290, 2.2984298),
    //    |u| = 3.1568657, v' = (1.0282488, 1.0921100).
    // C: C = (0.15, −20), no repulsion, dog term (0, 1); u = (0.2578708, 0.2005542),
    //    |u| = 0.3266793 < 1.5: not capped.
    // (Computed in double precision from the equations; the MATLAB files are the authority.)
    let sheep = vec![
        Vec2::new(0.0, 0.0),
        Vec2::new(0.3, 0.0),
        Vec2::new(0.0, 20.0),
    ];
    let mut sim = Simulation::new(
        setup(params(0.5), sheep, Vec2::new(0.0, -30.0), Field::Open),
        1,
    )
    .unwrap();
    assert_eq!(sim.sheep_headings(), &[Vec2::splat(0.5); 3]);
    // The dog heads for a point 5 away and steps its cap, 2.
    sim.step(&mut Towards(Vec2::new(0.0, -25.0)));
    let want_v = [
        Vec2::new(-0.881_522_829_082_886_7, 1.213_638_126_381_049_2),
        Vec2::new(1.028_248_832_115_533_2, 1.092_110_039_901_219_1),
        Vec2::new(0.257_870_843_214_040_47, 0.200_554_238_127_936_38),
    ];
    let want_p = [
        want_v[0],
        Vec2::new(0.3, 0.0) + want_v[1],
        Vec2::new(0.0, 20.0) + want_v[2],
    ];
    for i in 0..3 {
        assert!(
            close(sim.sheep_headings()[i], want_v[i], 1e-12),
            "{i}: {:?}",
            sim.sheep_headings()[i]
        );
        assert!(
            close(sim.sheep()[i], want_p[i], 1e-12),
            "{i}: {:?}",
            sim.sheep()[i]
        );
    }
    // The speed cap: A and B move exactly 1.5.
    assert!((sim.sheep_headings()[0].length() - 1.5).abs() < 1e-12);
    assert!((sim.sheep_headings()[1].length() - 1.5).abs() < 1e-12);
    assert!(
        close(sim.dogs()[0], Vec2::new(0.0, -28.0), 1e-12),
        "{:?}",
        sim.dogs()[0]
    );
}

#[test]
fn the_dog_steps_at_most_its_cap_and_never_overshoots_or_stops() {
    // A sheep 0.1 from the dog: Strömbom's stop rule would hold the dog; the authors' has none.
    let sheep = vec![Vec2::new(0.1, 0.0)];
    let mut sim = Simulation::new(setup(params(0.0), sheep, Vec2::ZERO, Field::Open), 2).unwrap();
    sim.step(&mut Towards(Vec2::new(0.0, 1.2)));
    assert!(!sim.dogs_stopped()[0]);
    // 1.2 away: it lands on the target (min(distance, 2)), no overshoot.
    assert!(
        close(sim.dogs()[0], Vec2::new(0.0, 1.2), 1e-12),
        "{:?}",
        sim.dogs()[0]
    );
    sim.step(&mut Towards(Vec2::new(0.0, 1.2)));
    assert!(
        close(sim.dogs()[0], Vec2::new(0.0, 1.2), 1e-12),
        "{:?}",
        sim.dogs()[0]
    );
    sim.step(&mut Towards(Vec2::new(30.0, 1.2)));
    assert!(
        close(sim.dogs()[0], Vec2::new(2.0, 1.2), 1e-12),
        "{:?}",
        sim.dogs()[0]
    );
}

#[test]
fn a_still_lone_sheep_gets_a_small_random_kick() {
    // No neighbour, no dog within 65, zero velocity: |u| = 0 < 0.02, so u = (r₁/2, r₂/2).
    let sheep = vec![Vec2::new(10.0, 10.0)];
    let far = Vec2::new(200.0, 200.0);
    let mut sim = Simulation::new(setup(params(0.0), sheep, far, Field::Open), 3).unwrap();
    let mut kicks = Vec::new();
    for _ in 0..50 {
        let before = sim.sheep()[0];
        sim.step(&mut Towards(far));
        let v = sim.sheep_headings()[0];
        assert!(close(sim.sheep()[0], before + v, 1e-12));
        kicks.push(v);
    }
    // The first step is a kick: components in [0, 0.5).
    assert!((0.0..0.5).contains(&kicks[0].x) && (0.0..0.5).contains(&kicks[0].y));
    // Afterwards inertia halves the velocity until it drops below 0.02 and is kicked again:
    // every velocity lies in the kick square or is half the previous one.
    for w in kicks.windows(2) {
        let halved = close(w[1], 0.5 * w[0], 1e-12);
        let kicked = (0.0..0.5).contains(&w[1].x) && (0.0..0.5).contains(&w[1].y);
        assert!(halved || kicked, "{:?} → {:?}", w[0], w[1]);
        if w[0].length() * 0.5 < 0.02 {
            assert!(!halved || w[1].length() >= 0.02, "{:?} → {:?}", w[0], w[1]);
        }
    }
}

#[test]
fn velocities_reflect_at_the_paddock_and_sheep_come_back_one_inside() {
    let field = Field::Paddock {
        min: Vec2::ZERO,
        max: Vec2::splat(50.0),
    };
    // v = (−1, −1): u = 0.5 v = (−0.5, −0.5) would leave through both edges, so both
    // components are reversed: v' = (0.5, 0.5).
    let far = Vec2::new(50.0, 50.0);
    let mut sim = Simulation::new(
        setup(params(-1.0), vec![Vec2::new(0.3, 0.3)], far, field),
        4,
    )
    .unwrap();
    sim.step(&mut Towards(far));
    assert!(close(sim.sheep_headings()[0], Vec2::splat(0.5), 1e-12));
    assert!(
        close(sim.sheep()[0], Vec2::splat(0.8), 1e-12),
        "{:?}",
        sim.sheep()[0]
    );
    // A sheep driven out of the field by the dog is put back 1 inside (FixBoundaryCondition).
    let mut sim = Simulation::new(
        setup(
            params(0.0),
            vec![Vec2::new(0.5, 25.0)],
            Vec2::new(1.5, 25.0),
            field,
        ),
        5,
    )
    .unwrap();
    sim.step(&mut Towards(Vec2::new(1.5, 25.0)));
    // u = (−1, 0) from the dog; to = (−0.5, 25) leaves, so u.x flips: v = (1, 0), to (1.5, 25).
    assert!(
        close(sim.sheep()[0], Vec2::new(1.5, 25.0), 1e-12),
        "{:?}",
        sim.sheep()[0]
    );
}

#[test]
fn a_scattered_flock_is_gathered_and_driven_to_the_goal() {
    // Table 2's start without obstacles, N = 20: UNSWDST under the authors' model succeeds.
    let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(9);
    let sheep =
        shepherd_flock::spawn_uniform(20, Vec2::splat(60.0), Vec2::splat(100.0), &[], &mut rng)
            .unwrap();
    let mut s = setup(ModelParams::authors(), sheep, Vec2::ZERO, Field::Open);
    s.goal = Goal {
        region: Circle::new(Vec2::ZERO, 4.0),
        criterion: SuccessCriterion::AllSheep,
        max_steps: 1030,
    };
    let mut sim = Simulation::new(s, 9).unwrap();
    let out = sim.run(&mut UnswdstPolicy, &mut shepherd_flock::NoRecorder);
    assert!(out.success, "{out:?}");
    // The driven flock moves at up to 1.5 per step: ≥ (113 − 4) / 1.5 steps, and the run of
    // this seed takes well under the cap.
    assert!(out.steps >= 73 && out.steps < 500, "{out:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    /// Positions stay finite, inside the paddock and outside every obstacle; velocities stay
    /// within the speed cap.
    #[test]
    fn positions_stay_finite_in_the_field_and_out_of_obstacles(
        seed in 0u64..1000,
        n in 1usize..25,
        obstacles in proptest::collection::vec(((5.0f64..45.0, 5.0f64..45.0), 0.5f64..6.0), 0..5),
        dog in (0.0f64..50.0, 0.0f64..50.0),
        target in (-20.0f64..70.0, -20.0f64..70.0),
        paddock in any::<bool>(),
    ) {
        let obstacles: Vec<Circle> =
            obstacles.into_iter().map(|((x, y), r)| Circle::new(Vec2::new(x, y), r)).collect();
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(seed);
        let Ok(sheep) = shepherd_flock::spawn_uniform(n, Vec2::splat(10.0), Vec2::splat(40.0), &obstacles, &mut rng) else {
            return Ok(());
        };
        let dog = Vec2::new(dog.0, dog.1);
        if obstacles.iter().any(|o| o.contains(dog)) {
            return Ok(());
        }
        let field = if paddock {
            Field::Paddock { min: Vec2::ZERO, max: Vec2::splat(50.0) }
        } else {
            Field::Open
        };
        let s = Setup { obstacles: obstacles.clone(), ..setup(ModelParams::authors(), sheep, dog, field) };
        let mut sim = Simulation::new(s, seed).unwrap();
        let mut policy = Towards(Vec2::new(target.0, target.1));
        for _ in 0..60 {
            sim.step(&mut policy);
            for p in sim.sheep().iter().chain(sim.dogs()) {
                prop_assert!(p.is_finite());
                prop_assert!(field.contains(*p), "{:?} outside", p);
                for o in &obstacles {
                    prop_assert!(!o.contains(*p), "{:?} inside {:?}", p, o);
                }
            }
            for v in sim.sheep_headings() {
                prop_assert!(v.is_finite() && v.length() <= 1.5 + 1e-12, "{:?}", v);
            }
        }
    }
}
