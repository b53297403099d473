//! Bounded settings and inputs (hardening issue 9): every `Unswdst1Config` field out of its
//! documented range is a typed error naming it; too many circles are a typed error; the
//! stage-2 start is feasible with the capped flock radius. No wall-clock assertions: the
//! bounds are on the work, and the tests only check that the errors are returned (before
//! anything is allocated or run).

use proptest::prelude::*;
use shepherd_flock::{gcm, Circle, Field, Goal, ModelParams, SuccessCriterion, Vec2, WorldView};
use shepherd_planning::{
    exact_shortest_path, place_driving_point, DrivingPointRule, FieldBounds, PathProblem,
    PlannerConfig, ProblemError, Stage2Scene, Unswdst1Config, Unswdst1Policy, MAX_CIRCLES,
    MAX_EXACT_CIRCLES,
};

const FIELD: FieldBounds = FieldBounds::square(200.0);

fn d() -> Unswdst1Config {
    Unswdst1Config::default()
}

/// The field named by the error, and its reason.
fn rejected(c: Unswdst1Config) -> (&'static str, String) {
    let e = c.validate().unwrap_err();
    // The policy refuses it the same way.
    assert_eq!(Unswdst1Policy::new(c, FIELD).unwrap_err(), e);
    match (e.field(), e.reason()) {
        (Some(field), Some(reason)) => (field, reason),
        other => panic!("{other:?}"),
    }
}

#[test]
fn defaults_and_the_largest_accepted_settings_validate() {
    d().validate().unwrap();
    // The paper's configs (configs/authors/table2-*.toml) set only these two keys.
    let authors: Unswdst1Config =
        toml::from_str("stage1_pace = \"one_sample_per_step\"\nstage2_collect_factor = 2.0\n")
            .unwrap();
    authors.validate().unwrap();
    // Each count at its maximum, the others lowered to stay within MAX_WORK.
    let edges = [
        Unswdst1Config {
            population: Unswdst1Config::MAX_POPULATION,
            generations: 50,
            ..d()
        },
        Unswdst1Config {
            population: 4,
            generations: Unswdst1Config::MAX_GENERATIONS,
            samples: 100,
            ..d()
        },
        Unswdst1Config {
            waypoints: Unswdst1Config::MAX_WAYPOINTS,
            samples: shepherd_planning::MAX_SAMPLES,
            ..d()
        },
        Unswdst1Config {
            stage1_restarts: Unswdst1Config::MAX_STAGE1_RESTARTS,
            ..d()
        },
        Unswdst1Config {
            rotation_step_deg: 0.1,
            safety_radius: Some(1e6),
            driving_margin: 1e6,
            stage1_replan_interval: 1_000_000,
            stage2_replan_interval: 1_000_000,
            stage2_collect_factor: 1e6,
            ..d()
        },
    ];
    for c in edges {
        c.validate().unwrap_or_else(|e| panic!("{c:?}: {e}"));
    }
}

/// The cases: 2^63 − 1 passed `validate` and then panicked ("capacity overflow"),
/// 10^9 aborted on a 48 GB allocation, 10^5–10^6 hung.
#[test]
fn huge_counts_are_typed_errors_naming_the_field() {
    let huge = [
        i64::MAX as usize,
        usize::MAX,
        1_000_000_000,
        1_000_000,
        100_001,
    ];
    for n in huge {
        let (f, reason) = rejected(Unswdst1Config {
            population: n,
            ..d()
        });
        assert_eq!((f, reason.as_str()), ("population", "must be in 4..=10000"));
        let (f, reason) = rejected(Unswdst1Config {
            generations: n,
            ..d()
        });
        assert_eq!(
            (f, reason.as_str()),
            ("generations", "must be in 1..=100000")
        );
        let (f, reason) = rejected(Unswdst1Config {
            waypoints: n,
            ..d()
        });
        assert_eq!((f, reason.as_str()), ("waypoints", "must be in 1..=64"));
        let (f, reason) = rejected(Unswdst1Config {
            stage1_restarts: n,
            ..d()
        });
        assert_eq!(
            (f, reason.as_str()),
            ("stage1_restarts", "must be in 1..=64")
        );
        let (f, reason) = rejected(Unswdst1Config { samples: n, ..d() });
        assert_eq!((f, reason.as_str()), ("samples", "must be in 2..=512"));
    }
    assert_eq!(
        rejected(Unswdst1Config {
            waypoints: 65,
            ..d()
        })
        .0,
        "waypoints"
    );
    assert_eq!(
        rejected(Unswdst1Config {
            stage1_restarts: 0,
            ..d()
        })
        .0,
        "stage1_restarts"
    );
}

#[test]
fn the_work_product_is_bounded() {
    // Every count in range, the product too large: the error names the factor furthest above
    // its default and states the bound.
    let cases = [
        (10_000, 150, 100, 1, "population"),   // 1.5·10^8
        (30, 100_000, 100, 1, "generations"),  // 3·10^8
        (30, 150, 512, 64, "stage1_restarts"), // 1.5·10^8
        (1_000, 1_000, 512, 1, "population"),  // 5.1·10^8 (ratio 33 vs 6.7 vs 5.1)
        (1_000, 1_000, 100, 1, "population"),  // 10^8
    ];
    for (population, generations, samples, stage1_restarts, field) in cases {
        let (f, reason) = rejected(Unswdst1Config {
            population,
            generations,
            samples,
            stage1_restarts,
            ..d()
        });
        assert_eq!(f, field);
        assert!(reason.contains("at most 50000000"), "{reason}");
    }
    // Just within the bound.
    Unswdst1Config {
        population: 500,
        generations: 1_000,
        samples: 100,
        ..d()
    }
    .validate()
    .unwrap();
}

#[test]
fn rotation_step_and_lengths_and_intervals_are_bounded() {
    // 1e-9 tried 180/1e-9 rotations when no driving point fitted.
    for step in [1e-9, 0.0999, 0.0, -1.0, 180.5, f64::NAN, f64::INFINITY] {
        let (f, reason) = rejected(Unswdst1Config {
            rotation_step_deg: step,
            ..d()
        });
        assert_eq!(
            (f, reason.as_str()),
            ("rotation_step_deg", "must be in [0.1, 180]")
        );
    }
    for v in [1.0e6 * (1.0 + 1e-15), 1e300, f64::INFINITY, f64::NAN] {
        let cases: [(&str, Unswdst1Config); 10] = [
            (
                "safety_radius",
                Unswdst1Config {
                    safety_radius: Some(v),
                    ..d()
                },
            ),
            (
                "arrival_tolerance",
                Unswdst1Config {
                    arrival_tolerance: Some(v),
                    ..d()
                },
            ),
            (
                "off_path_distance",
                Unswdst1Config {
                    off_path_distance: Some(v),
                    ..d()
                },
            ),
            (
                "driving_margin",
                Unswdst1Config {
                    driving_margin: v,
                    ..d()
                },
            ),
            (
                "obstacle_clearance",
                Unswdst1Config {
                    obstacle_clearance: Some(v),
                    ..d()
                },
            ),
            (
                "path_slack",
                Unswdst1Config {
                    path_slack: v,
                    ..d()
                },
            ),
            (
                "flock_radius_pad",
                Unswdst1Config {
                    flock_radius_pad: Some(v),
                    ..d()
                },
            ),
            (
                "lookahead_extra",
                Unswdst1Config {
                    lookahead_extra: v,
                    ..d()
                },
            ),
            (
                "stray_min",
                Unswdst1Config {
                    stray_min: v,
                    ..d()
                },
            ),
            (
                "stage1_search_margin",
                Unswdst1Config {
                    stage1_search_margin: Some(v),
                    ..d()
                },
            ),
        ];
        for (field, c) in cases {
            let (f, reason) = rejected(c);
            assert_eq!(f, field);
            assert!(reason.ends_with("1e6]"), "{reason}");
        }
        assert_eq!(
            rejected(Unswdst1Config {
                stage2_collect_factor: v,
                ..d()
            }),
            ("stage2_collect_factor", "must be in [1, 1e6]".to_string())
        );
    }
    for n in [0, 1_000_001, u64::MAX] {
        assert_eq!(
            rejected(Unswdst1Config {
                stage1_replan_interval: n,
                ..d()
            }),
            (
                "stage1_replan_interval",
                "must be in 1..=1000000".to_string()
            )
        );
        assert_eq!(
            rejected(Unswdst1Config {
                stage2_replan_interval: n,
                ..d()
            }),
            (
                "stage2_replan_interval",
                "must be in 1..=1000000".to_string()
            )
        );
    }
    for a in [-0.1, 180.1, f64::NAN] {
        assert_eq!(
            rejected(Unswdst1Config {
                max_rotation_deg: a,
                ..d()
            })
            .0,
            "max_rotation_deg"
        );
        assert_eq!(
            rejected(Unswdst1Config {
                stage1_exit_angle_deg: Some(a),
                ..d()
            })
            .0,
            "stage1_exit_angle_deg"
        );
    }
}

/// With the smallest accepted step and no fitting direction, the rule gives up after its
/// 2 · 1 800 − 1 candidates (a count, not a time).
#[test]
fn smallest_rotation_step_gives_up() {
    let rule = DrivingPointRule {
        safety_radius: 65.0,
        margin: 5.0,
        rotation_step_deg: Unswdst1Config::MIN_ROTATION_STEP_DEG,
        max_rotation_deg: 180.0,
    };
    let sheep = [Vec2::new(70.0, 80.0), Vec2::new(90.0, 80.0)];
    let tiny = FieldBounds::new(Vec2::splat(40.0), Vec2::splat(120.0));
    assert_eq!(
        place_driving_point(&rule, &sheep, Vec2::ZERO, &[], tiny, Vec2::ZERO),
        None
    );
}

/// A deterministic scatter of `n` obstacles over the field.
fn scatter(n: usize) -> Vec<Circle> {
    (0..n)
        .map(|k| {
            let t = k as f64;
            Circle::new(
                Vec2::new((t * 37.77).rem_euclid(200.0), (t * 91.13).rem_euclid(200.0)),
                1.0 + (t * 0.61).rem_euclid(9.0),
            )
        })
        .collect()
}

/// 10 000 random obstacles made a stage-2 plan hang; more than `MAX_CIRCLES` circles are now
/// refused before the grid is built.
#[test]
fn too_many_circles_are_typed_errors() {
    let too_many = scatter(10_000);
    let config = PlannerConfig::default();
    let err = Stage2Scene {
        gcm: Vec2::new(100.0, 100.0),
        goal: Vec2::ZERO,
        obstacles: &too_many,
        flock_radius: 10.0,
        bounds: FIELD,
    }
    .plan(&config, 1)
    .unwrap_err();
    assert_eq!(
        err.problem_error().and_then(ProblemError::circle_count),
        Some(10_000),
        "{err:?}"
    );
    assert_eq!(err.to_string(), "invalid planning problem");
    assert_eq!(
        std::error::Error::source(&err).map(ToString::to_string),
        Some(format!(
            "at most {MAX_CIRCLES} circles (sheep + obstacles) per problem, got 10000"
        ))
    );
    let over = scatter(MAX_CIRCLES + 1);
    let start = Vec2::new(0.5, 199.5);
    assert_eq!(
        PathProblem::stage2(start, Vec2::ZERO, &over, 1.0, FIELD, Default::default())
            .unwrap_err()
            .circle_count(),
        Some(MAX_CIRCLES + 1)
    );
    // Stage 1 counts sheep + obstacles.
    let sheep: Vec<Vec2> = over[..MAX_CIRCLES - 4].iter().map(|c| c.center).collect();
    assert_eq!(
        PathProblem::stage1(
            start,
            Vec2::ZERO,
            &sheep,
            5.0,
            &over[..5],
            FIELD,
            Default::default()
        )
        .unwrap_err()
        .circle_count(),
        Some(MAX_CIRCLES + 1)
    );
    // At the limit it is accepted.
    assert!(PathProblem::stage2(
        start,
        Vec2::ZERO,
        &over[..MAX_CIRCLES],
        1.0,
        FIELD,
        Default::default()
    )
    .is_ok());
    // The exact reference: its own (lower) limit.
    let e =
        exact_shortest_path(start, Vec2::ZERO, &over[..MAX_EXACT_CIRCLES + 1], 0.0).unwrap_err();
    assert_eq!(e.circle_count(), Some(MAX_EXACT_CIRCLES + 1));
    assert_eq!(
        e.to_string(),
        format!(
            "the exact reference takes at most {MAX_EXACT_CIRCLES} circles, got {}",
            MAX_EXACT_CIRCLES + 1
        )
    );
    assert!(
        exact_shortest_path(start, Vec2::ZERO, &over[..MAX_EXACT_CIRCLES], 0.0)
            .map_or_else(|e| e.circle_count(), |_| None)
            .is_none()
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// An obstacle within the wanted flock radius of the GCM caps the planned radius at the
    /// GCM's clearance; the stage-2 problem's first sample (the GCM) and its target (the goal)
    /// then have zero violation. Before the cap was lowered where rounding left an end inside,
    /// 2 161 of 8 853 such cases had an infeasible start (`examples/stage2_start.rs`).
    #[test]
    fn stage2_start_is_feasible_after_capping(
        centre in (40.0..160.0f64, 40.0..160.0f64),
        offsets in prop::collection::vec((-25.0..25.0f64, -25.0..25.0f64), 5..40),
        r0 in 1.0..20.0f64,
        gap in 0.0..20.0f64,
        angle in 0.0..std::f64::consts::TAU,
        others in prop::collection::vec((0.0..200.0f64, 0.0..200.0f64, 1.0..20.0f64), 0..5),
    ) {
        let c = Vec2::new(centre.0, centre.1);
        let sheep: Vec<Vec2> = offsets.iter().map(|&(x, y)| c + Vec2::new(x, y)).collect();
        let g = gcm(&sheep);
        let mut obstacles = vec![Circle::new(g + Vec2::from_angle(angle) * (r0 + gap), r0)];
        obstacles.extend(others.iter().map(|&(x, y, r)| Circle::new(Vec2::new(x, y), r)));
        let goal = Goal {
            region: Circle::new(Vec2::ZERO, 15.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps: 2000,
        };
        let inside = |p: Vec2| obstacles.iter().any(|o| o.signed_distance(p) <= 0.0);
        prop_assume!(!inside(g) && !inside(goal.region.center));
        let params = ModelParams::default();
        let headings = vec![Vec2::ZERO; sheep.len()];
        let dogs = [Vec2::new(190.0, 190.0)];
        let w = WorldView {
            sheep: &sheep,
            sheep_headings: &headings,
            dogs: &dogs,
            goal: &goal,
            obstacles: &obstacles,
            field: &Field::Open,
            params: &params,
            step: 0,
            gcm: g,
        };
        let policy = Unswdst1Policy::new(d(), FIELD).unwrap();
        let (wanted, planned) = policy.stage2_flock_radii(&w);
        prop_assert!(planned <= wanted && planned >= 0.0);
        let bounds = FieldBounds::new(FIELD.min.min(g), FIELD.max.max(g));
        let problem = PathProblem::stage2(g, goal.region.center, &obstacles, planned, bounds, Default::default())
            .unwrap();
        let samples = problem.sample(&[100.0; 6]).unwrap();
        prop_assert_eq!(samples[0], g);
        prop_assert_eq!(problem.violation_of(&samples[..1]).to_bits(), 0);
        prop_assert_eq!(problem.violation_of(&[goal.region.center]).to_bits(), 0);
        // The cap is lowered by no more than rounding: within 1e-9 of the clearances.
        let clear = obstacles
            .iter()
            .flat_map(|o| [o.signed_distance(g), o.signed_distance(goal.region.center)])
            .fold(wanted, f64::min);
        prop_assert!(planned >= clear - 1e-9 * clear.max(1.0), "{planned} vs {clear}");
    }
}
