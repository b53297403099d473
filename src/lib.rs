//! shepherd: a sheepdog herding a flock through a cluttered field, and a self-adaptive
//! differential evolution that plans the dog's path.
//!
//! This crate is a thin facade: it re-exports the workspace's crates under short names, so one
//! dependency gives you all of them. Each of them can also be used on its own (the optimiser
//! in [`de`] depends on no other shepherd crate).
//!
//! ```
//! use shepherd::flock::{
//!     spawn_uniform, ChaCha8Rng, Circle, Field, Goal, ModelParams, NoRecorder, Setup,
//!     Simulation, SuccessCriterion, UnswdstPolicy, Vec2,
//! };
//! use shepherd::planning::{Stage2Scene, FieldBounds, PlannerConfig};
//! use rand::SeedableRng;
//!
//! // Herd 10 sheep past an obstacle with the paper's UNSWDST dog.
//! let obstacles = vec![Circle::new(Vec2::new(60.0, 60.0), 8.0)];
//! let mut rng = ChaCha8Rng::seed_from_u64(1);
//! let sheep = spawn_uniform(10, Vec2::splat(90.0), Vec2::splat(110.0), &obstacles, &mut rng)?;
//! let setup = Setup {
//!     params: ModelParams::default(),
//!     sheep,
//!     dogs: vec![Vec2::splat(130.0)],
//!     obstacles: obstacles.clone(),
//!     field: Field::Open,
//!     goal: Goal {
//!         region: Circle::new(Vec2::splat(20.0), 15.0),
//!         criterion: SuccessCriterion::Gcm,
//!         max_steps: 2_000,
//!     },
//! };
//! let mut sim = Simulation::new(setup, 7)?;
//! let outcome = sim.run(&mut UnswdstPolicy, &mut NoRecorder);
//! println!("success: {}, steps: {}", outcome.success, outcome.steps);
//!
//! // Plan the flock's path (stage 2 of UNSWDST1) from the flock's centre to the goal.
//! let stage2 = Stage2Scene {
//!     gcm: Vec2::splat(100.0),
//!     goal: Vec2::splat(20.0),
//!     obstacles: &obstacles,
//!     flock_radius: 5.0,
//!     bounds: FieldBounds::square(200.0),
//! };
//! let plan = stage2.plan(&PlannerConfig::default(), 42)?;
//! assert!(plan.is_feasible());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! | module | crate | what it gives you |
//! |---|---|---|
//! | [`geom`] | `shepherd-geom` | `Vec2`, circles, MATLAB-compatible splines, sampled way-point paths |
//! | [`de`] | `shepherd-de` | self-adaptive DE for bounded, constrained problems |
//! | [`flock`] | `shepherd-flock` | the Strömbom model, obstacles, Strömbom and UNSWDST policies |
//! | [`planning`] | `shepherd-planning` | path problems, exact reference, the UNSWDST1 policy |
//! | [`scenario`] | `shepherd-scenario` | scenario files: schema, validation, one-line errors |
//! | [`experiments`] | `shepherd-experiments` | runner, the paper's tables, robustness suite, report |
//! | [`sweep`] | `shepherd-sweep` | parameter sweeps, Slurm shards, resumable rows, merge |
//! | [`stats`] | `shepherd-stats` | Wilson, bootstrap CI, Mann–Whitney U, A12, Holm |

pub use shepherd_de as de;
pub use shepherd_experiments as experiments;
pub use shepherd_flock as flock;
pub use shepherd_geom as geom;
pub use shepherd_planning as planning;
pub use shepherd_scenario as scenario;
pub use shepherd_stats as stats;
pub use shepherd_sweep as sweep;

/// The README's Rust examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
