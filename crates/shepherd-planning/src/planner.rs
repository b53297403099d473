//! Running the DE on a path problem, and comparing with the exact optimum.

use crate::bounds::FieldBounds;
use crate::error::{ExactError, PlanError, PlanErrorKind};
use crate::exact::{exact_shortest_path, ExactPath};
use crate::problem::{PathConfig, PathProblem};
use shepherd_de::De;
use shepherd_geom::math::Vec2;
use shepherd_geom::Circle;

/// Settings of a plan: the paper's by default (population 30, 150 generations, `D = 3`,
/// `P = 100`, current-to-pbest/1 with the success-history F/Cr memory — shepherd-de's
/// defaults), no exact reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannerConfig {
    /// DE population size.
    pub population: usize,
    /// DE generations.
    pub generations: usize,
    /// Way-points and samples of the path.
    pub path: PathConfig,
    /// Also compute the exact optimum among the same circles (costs a visibility graph).
    pub exact: bool,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            population: 30,
            generations: 150,
            path: PathConfig::default(),
            exact: false,
        }
    }
}

/// The exact optimum and how the DE path compares with it.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactComparison {
    /// The exact shortest path among the problem's circles inflated by its offset.
    pub path: ExactPath,
    /// DE length / exact length (≥ 1 up to sampling error for a feasible DE path).
    pub ratio: f64,
}

/// The outcome of a plan.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanReport {
    /// The best DE way-points (`D` of them).
    pub waypoints: Vec<Vec2>,
    /// The sampled path (`P` points, start to target).
    pub samples: Vec<Vec2>,
    /// Polyline length of `samples`.
    pub length: f64,
    /// Violation of `samples` (0 when feasible).
    pub violation: f64,
    /// Evaluations the DE used.
    pub evaluations: usize,
    /// Generations the DE ran.
    pub generations: usize,
    /// The exact comparison, when requested (`Err` if the exact reference does not exist,
    /// e.g. the start lies inside a circle).
    pub exact: Option<Result<ExactComparison, ExactError>>,
}

impl PlanReport {
    /// Whether the DE path is feasible.
    pub fn is_feasible(&self) -> bool {
        self.violation <= 0.0
    }
}

/// Runs the DE on `problem` with `seed` (same seed, same report, bit for bit).
///
/// # Errors
/// Invalid DE settings, or a failed run.
pub fn plan(
    problem: &PathProblem,
    config: &PlannerConfig,
    seed: u64,
) -> Result<PlanReport, PlanError> {
    let de = De::builder()
        .population(config.population)
        .max_generations(config.generations)
        .build()?;
    let solution = de
        .solve(problem, seed)
        .map_err(|e| PlanError::new(PlanErrorKind::Solve(e)))?;
    let samples = problem
        .sample(&solution.best)
        .map_err(|e| PlanError::new(PlanErrorKind::Sample(e)))?;
    let waypoints = solution
        .best
        .chunks_exact(2)
        .map(|w| Vec2::new(w[0], w[1]))
        .collect();
    let length = solution.objective;
    let exact = config.exact.then(|| {
        exact_shortest_path(
            problem.start(),
            problem.target(),
            problem.circles(),
            problem.offset(),
        )
        .map(|path| ExactComparison {
            ratio: length / path.length,
            path,
        })
    });
    Ok(PlanReport {
        waypoints,
        samples,
        length,
        violation: solution.violation,
        evaluations: solution.evaluations,
        generations: solution.generations,
        exact,
    })
}

/// Stage 1: plans the dog's path from `dog` to the driving point, every sheep a circle of
/// radius `safety_radius`, avoiding the obstacles.
///
/// # Errors
/// As [`PathProblem::stage1`] and [`plan`].
#[allow(clippy::too_many_arguments)]
pub fn plan_stage1(
    dog: Vec2,
    driving_point: Vec2,
    sheep: &[Vec2],
    safety_radius: f64,
    obstacles: &[Circle],
    bounds: FieldBounds,
    config: &PlannerConfig,
    seed: u64,
) -> Result<PlanReport, PlanError> {
    let problem = PathProblem::stage1(
        dog,
        driving_point,
        sheep,
        safety_radius,
        obstacles,
        bounds,
        config.path,
    )?;
    plan(&problem, config, seed)
}

/// Stage 2: plans the flock's path from its centre of mass to the goal, keeping a circle of
/// radius `flock_radius` clear of the obstacles.
///
/// # Errors
/// As [`PathProblem::stage2`] and [`plan`].
pub fn plan_stage2(
    gcm: Vec2,
    goal: Vec2,
    obstacles: &[Circle],
    flock_radius: f64,
    bounds: FieldBounds,
    config: &PlannerConfig,
    seed: u64,
) -> Result<PlanReport, PlanError> {
    let problem = PathProblem::stage2(gcm, goal, obstacles, flock_radius, bounds, config.path)?;
    plan(&problem, config, seed)
}
