//! The UNSWDST1 policy's settings (the `[planner]` section of a scenario) and their validation.

use crate::error::{PolicyError, PolicyErrorKind};
use crate::initial::InitialPaths;
use crate::navigate::NavigationConfig;
use crate::optimizer::Optimizer;
use crate::planner::PlannerConfig;
use crate::problem::{ClearanceCheck, PathConfig, MAX_SAMPLES};
use serde::{Deserialize, Serialize};
use shepherd_flock::ModelParams;

/// How the dog moves along its stage-1 path.
///
/// The paper says only that "the shepherd then traverses the way-points generated" (the 100
/// interpolated samples). Two readings:
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage1Pace {
    /// At the model's dog speed `δ_s`, by pure pursuit along the samples (default: a dog
    /// cannot outrun its own speed limit).
    #[default]
    DogStep,
    /// One sample per simulation step, whatever the distance between samples: the literal
    /// loop "for each interpolated point, move the dog there". Stage 1 then takes `P − 1`
    /// steps (99 by default) whatever the path's length, i.e. the dog runs faster than `δ_s`
    /// on a long path. Offered to test that reading against the paper's step counts.
    OneSamplePerStep,
}

/// Which way the stage-1 driving point faces the flock: the ray it lies on ends at this point
/// and passes through the GCM.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage1Aim {
    /// The goal's centre: the paper's driving point, behind the flock as seen from the goal.
    Goal,
    /// The flock's first sub-goal on the exact shortest flock path to the goal (the point
    /// `r_a·√N + lookahead_extra` along it, or the goal if the path is shorter; the goal if
    /// no such path is found): the dog arrives behind the flock for the way stage 2 will
    /// drive it, instead of walking round the flock first (planning README, "The stage-1
    /// aim"). Where nothing blocks the straight line it is the goal's ray, as the paper's.
    #[default]
    FlockPath,
}

/// Settings of the UNSWDST1 policy. `Default` gives the paper's DE budget (population 30,
/// 150 generations, `D = 3`, `P = 100`) and the decisions documented on each field.
///
/// Deserialises with `deny_unknown_fields`; every field is optional (its default). Fields that
/// default to a model parameter are `Option`s: `None` means "take it from the
/// [`ModelParams`] of the run" (resolved at every decision, see
/// [`resolved`](Self::resolved)).
///
/// Every numeric field has a documented range, checked by [`validate`](Self::validate) (and so
/// by [`Unswdst1Policy::new`](crate::Unswdst1Policy::new)); with them, each plan's work and
/// memory are bounded (see [`MAX_WORK`](Self::MAX_WORK)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Unswdst1Config {
    /// The optimiser of every plan: `"de"` (default, the paper's), `"de-rand1"`, `"shade"`,
    /// `"pso"` or `"nelder-mead"`, each with `population × (generations + 1)` evaluations
    /// ([`Optimizer`]). For comparing optimisers (the paper's future work); not written back
    /// when it is the default.
    #[serde(skip_serializing_if = "Optimizer::is_default")]
    pub optimizer: Optimizer,
    /// DE population size (30). Range `4..=10_000` ([`MAX_POPULATION`](Self::MAX_POPULATION));
    /// see also [`MAX_WORK`](Self::MAX_WORK).
    pub population: usize,
    /// DE generations (150). Range `1..=100_000` ([`MAX_GENERATIONS`](Self::MAX_GENERATIONS));
    /// see also [`MAX_WORK`](Self::MAX_WORK).
    pub generations: usize,
    /// Way-points `D` of every path (3). Range `1..=64` ([`MAX_WAYPOINTS`](Self::MAX_WAYPOINTS)).
    pub waypoints: usize,
    /// Samples `P` along every spline (100). Range `2..=512` ([`MAX_SAMPLES`]); see also
    /// [`MAX_WORK`](Self::MAX_WORK).
    pub samples: usize,
    /// The paths every plan's DE population starts from: `straight_and_bends` (default: the
    /// straight line and four bends of it, the rest uniform), `uniform` (the paper) or
    /// `routed` (also a grid route and paths round each side of the blocking circles). See
    /// [`InitialPaths`].
    pub initial_paths: InitialPaths,
    /// Where every plan's clearance is checked: `samples` (default, the paper) or `segments`
    /// (the polyline between the samples too, so a feasible plan is feasible everywhere; see
    /// [`ClearanceCheck`](crate::ClearanceCheck)).
    pub clearance_check: ClearanceCheck,
    /// Stage 1: independent DE runs per plan, the best (feasibility order) followed (1: the
    /// paper's one run). More runs pick the shorter way round the flock more often where
    /// obstacles ring it (README, "Stage-1 restarts"). Range `1..=64`
    /// ([`MAX_STAGE1_RESTARTS`](Self::MAX_STAGE1_RESTARTS)); see also [`MAX_WORK`](Self::MAX_WORK).
    pub stage1_restarts: usize,
    /// Stage 1: the radius of every sheep's safety circle. `None`: the model's `r_s`
    /// (`sheep_dog_range`, 65), so a dog outside every circle disturbs no sheep. (The paper's
    /// figure says 60.) Range `(0, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub safety_radius: Option<f64>,
    /// Stage 1: extra distance between the driving point and the nearest safety circle (5). The
    /// driving point is `R_flock + safety_radius + driving_margin` from the GCM. Range `[0, 1e6]`.
    pub driving_margin: f64,
    /// Stage 1: when the driving point is outside the field or an obstacle, the ray from the
    /// goal through the GCM is turned by `±k·rotation_step_deg` (10°), `k = 1, 2, …`, …
    /// Range `[0.1, 180]` ([`MIN_ROTATION_STEP_DEG`](Self::MIN_ROTATION_STEP_DEG)): at most
    /// 1 800 turns either way.
    pub rotation_step_deg: f64,
    /// … up to this many degrees either way (180: every direction is tried). Range `[0, 180]`.
    pub max_rotation_deg: f64,
    /// Stage 1: obstacles are inflated by this clearance (and the driving point must be outside
    /// the inflated obstacles). `None`: the model's obstacle range plus one dog step
    /// (`obstacle_range + dog_step` = 6.5), so a dog on its path is not pushed off it by the
    /// obstacles' repulsion. A plan that is infeasible with the inflated obstacles is retried
    /// once with the plain ones. Range `[0, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub obstacle_clearance: Option<f64>,
    /// Stage 1: the dog has arrived when it is this close to the path's end. `None`: `2·δ_s`.
    /// Range `(0, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub arrival_tolerance: Option<f64>,
    /// Stage 1: replan when some sheep comes closer than `safety_radius − path_slack` to a
    /// sample of the path still ahead (1). A slack > 0 stops every grazing step against a path
    /// that hugs a circle from forcing a new plan. Range `[0, 1e6]`.
    pub path_slack: f64,
    /// Stage 1: replan when the dog is farther than this from the path's sample nearest to it.
    /// `None`: `4·δ_s`. Range `(0, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub off_path_distance: Option<f64>,
    /// Stage 1: at least this many steps between two plans (5); also the retry interval of the
    /// UNSWDST fallback. Range `1..=1_000_000` ([`MAX_INTERVAL`](Self::MAX_INTERVAL)).
    pub stage1_replan_interval: u64,
    /// Stage 1: the DE's search box is the policy's field grown by this margin on every side
    /// (and by whatever it takes to contain the dog and the driving point). `None`: in an
    /// open field ([`Field::Open`](shepherd_flock::Field::Open)), `safety_radius +
    /// obstacle_clearance` — the shortest path hugs the safety circles of sheep that are inside
    /// the field, so it lies within the field grown by that much, and a box that cuts it off
    /// forces a detour the dog (free to walk there) does not need; in a paddock, 0 (the dog
    /// cannot leave it). `Some(0.0)`: the field itself (the behaviour before this setting).
    /// Range `[0, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage1_search_margin: Option<f64>,
    /// Stage 1: wait until the flock is gathered (every sheep within `f(N)` of the GCM) before
    /// planning; until then the dog collects as UNSWDST (false: plan from the first step, as
    /// the paper's framework does).
    pub stage1_after_collecting: bool,
    /// Stage 2: where the sheep being collected makes no progress for a while, choose the
    /// dog's point by simulating candidate points with the model (true, the default; planning
    /// README, "Lookahead when stuck", has the rules). False: the model's collecting point
    /// (routed with navigation on) throughout, the behaviour before issue 16's lookahead.
    pub stuck_lookahead: bool,
    /// Stage 1: also end stage 1 once the dog is behind the flock, i.e. the angle at the GCM
    /// between the dog and the ray from the goal through the GCM is at most this (degrees).
    /// `None` (default): stage 1 ends at the driving point only, as in the paper. Range
    /// `[0, 180]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage1_exit_angle_deg: Option<f64>,
    /// Stage 1: how fast the dog moves along its planned path (see [`Stage1Pace`]).
    pub stage1_pace: Stage1Pace,
    /// Stage 1: which way the driving point faces the flock (see [`Stage1Aim`]).
    pub stage1_aim: Stage1Aim,
    /// Stage 1: give up and start stage 2 once stage 1 has lasted this many times the steps
    /// its first feasible plan needs at `δ_s` (plus 20), so that replans among dense
    /// obstacles, each round a different side, cannot keep the dog away from the flock while
    /// it disperses (2; `0` = never). Range `[0, 1e6]`.
    pub stage1_timeout_factor: f64,
    /// Stage 2: cap the flock radius at the herd radius `f(N) = r_a·N^(2/3)` (true): sheep
    /// farther than `f(N)` are collected anyway, so the flock being driven is at most that wide.
    pub cap_flock_radius: bool,
    /// Stage 2: added to the flock radius. `None`: the model's obstacle range (5): sheep are
    /// repelled by an obstacle within that distance of its boundary, so a flock squeezed into
    /// a gap narrower than its width plus twice that range is pinned there (and the stop rule
    /// then holds the dog for good). Range `[0, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flock_radius_pad: Option<f64>,
    /// Stage 2: the sub-goal is this far beyond `r_a·√N` (the driving distance) ahead of the
    /// path's sample nearest to the GCM (5). Range `[0, 1e6]`.
    pub lookahead_extra: f64,
    /// Stage 2: replan when the GCM is farther than `max(R_flock, stray_min)` from the path's
    /// sample nearest to it (10). Range `[0, 1e6]`.
    pub stray_min: f64,
    /// Stage 2: at least this many steps between two plans (20). Range `1..=1_000_000`
    /// ([`MAX_INTERVAL`](Self::MAX_INTERVAL)).
    pub stage2_replan_interval: u64,
    /// Stage 2: when the dog's driving or collecting point is more than 90° round the flock
    /// from the dog (seen from the GCM), the dog walks round the flock, on a circle of radius
    /// `min(R_flock, f(N)) + 3·r_a`, instead of straight through it (true). `false`: straight,
    /// as Strömbom's dog.
    pub stage2_go_around: bool,
    /// Stage 2: replan (at the replan interval) when the wanted flock radius has shrunk below
    /// this fraction of the radius the path was planned with (0.75): a flock that drew together
    /// while driven may fit through gaps its first plan went round. `0` = never. Range `[0, 1)`.
    pub stage2_shrink_replan: f64,
    /// Stage 2: a sheep is collected only when it is farther than this many `f(N)` from the
    /// GCM (1: UNSWDST's own rule). The paper's framework drives along the sub-goals ("drive
    /// the flock to p_i with fixed speed"); a larger factor keeps the dog driving while a
    /// cohesive flock breathes around `f(N)` (measured on the authors' model, whose `f(N)` is
    /// about the flock's own size; see the README, "Stage-2 collecting"). Range `[1, 1e6]`.
    pub stage2_collect_factor: f64,
    /// Stage 2: follow the exact shortest path for the flock (radius halved up to twice where
    /// no way is wide enough) instead of the DE's when the DE's is infeasible or longer than
    /// this many times it (1.2). `None` (in Rust; a scenario cannot write it, a very large
    /// factor such as `1e6` has the same effect for feasible plans): the DE's path, as the
    /// paper. On the paper's layouts the DE is within 3 % of the exact path, so 1.2 rarely
    /// fires; among dense obstacles its three way-points find no way, or a long one. Range
    /// `[1, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage2_exact_fallback: Option<f64>,
    /// Stage 1: follow the exact shortest path for the dog (round the sheep's safety circles
    /// and the obstacles as the DE saw them, resampled to the plan's `P` samples at equal arc
    /// length) instead of the DE's when the DE's is infeasible or longer than this many times
    /// it (1.2); only with at most 128 sheep and obstacles together (the exact path's cost
    /// grows as their cube). `None` (in Rust; a scenario writes a large factor such as `1e6` for the same
    /// effect on feasible plans): the DE's path, as the paper. Range `[1, 1e6]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage1_exact_fallback: Option<f64>,
    /// How every move goes through the field (the `[planner.navigation]` table): routed round
    /// the obstacles, with a stall detector that triggers a replan and an escape from the stop
    /// rule (default: [`NavigationConfig::robust`]; [`NavigationConfig::published`] turns
    /// routing and the escape off). See [`Navigator`](crate::Navigator). Not part of the
    /// serialised `[planner]` section: a scenario sets it from its own `[navigation]` section,
    /// shared by every policy.
    #[serde(skip)]
    pub navigation: NavigationConfig,
}

impl Default for Unswdst1Config {
    fn default() -> Self {
        let planner = PlannerConfig::default();
        Self {
            optimizer: planner.optimizer,
            population: planner.population,
            generations: planner.generations,
            waypoints: planner.path.waypoints,
            samples: planner.path.samples,
            initial_paths: planner.path.initial,
            clearance_check: planner.path.check,
            stage1_restarts: 1,
            safety_radius: None,
            driving_margin: 5.0,
            rotation_step_deg: 10.0,
            max_rotation_deg: 180.0,
            obstacle_clearance: None,
            arrival_tolerance: None,
            path_slack: 1.0,
            off_path_distance: None,
            stage1_replan_interval: 5,
            stage1_search_margin: None,
            stage1_after_collecting: false,
            stuck_lookahead: true,
            stage1_exit_angle_deg: None,
            stage1_pace: Stage1Pace::DogStep,
            stage1_aim: Stage1Aim::FlockPath,
            stage1_timeout_factor: 2.0,
            cap_flock_radius: true,
            flock_radius_pad: None,
            lookahead_extra: 5.0,
            stray_min: 10.0,
            stage2_replan_interval: 20,
            stage2_go_around: true,
            stage2_shrink_replan: 0.75,
            stage2_collect_factor: 1.0,
            stage2_exact_fallback: Some(1.2),
            stage1_exact_fallback: Some(1.2),
            navigation: NavigationConfig::robust(),
        }
    }
}

/// The settings with every model-dependent default resolved against a run's [`ModelParams`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResolvedSettings {
    /// Stage-1 safety radius.
    pub safety_radius: f64,
    /// Stage-1 obstacle clearance.
    pub obstacle_clearance: f64,
    /// Stage-1 arrival tolerance.
    pub arrival_tolerance: f64,
    /// Stage-1 off-path distance.
    pub off_path_distance: f64,
    /// Stage-2 flock radius pad.
    pub flock_radius_pad: f64,
}

fn invalid(field: &'static str, reason: &str) -> PolicyError {
    PolicyError::setting(field, reason)
}

impl Unswdst1Config {
    /// The DE settings of every plan (no exact reference).
    pub fn planner(&self) -> PlannerConfig {
        PlannerConfig {
            population: self.population,
            generations: self.generations,
            path: PathConfig {
                waypoints: self.waypoints,
                samples: self.samples,
                initial: self.initial_paths,
                check: self.clearance_check,
            },
            exact: false,
            optimizer: self.optimizer,
        }
    }

    /// The model-dependent settings for a run with `params`.
    pub fn resolved(&self, params: &ModelParams) -> ResolvedSettings {
        ResolvedSettings {
            safety_radius: self.safety_radius.unwrap_or(params.sheep_dog_range),
            obstacle_clearance: self
                .obstacle_clearance
                .unwrap_or(params.obstacle_range + params.dog_step),
            arrival_tolerance: self.arrival_tolerance.unwrap_or(2.0 * params.dog_step),
            off_path_distance: self.off_path_distance.unwrap_or(4.0 * params.dog_step),
            flock_radius_pad: self.flock_radius_pad.unwrap_or(params.obstacle_range),
        }
    }

    /// Largest [`population`](Self::population).
    pub const MAX_POPULATION: usize = 10_000;
    /// Largest [`generations`](Self::generations).
    pub const MAX_GENERATIONS: usize = 100_000;
    /// Largest [`waypoints`](Self::waypoints) (`D`; the decision vector has `2·D` entries).
    pub const MAX_WAYPOINTS: usize = 64;
    /// Largest [`stage1_restarts`](Self::stage1_restarts).
    pub const MAX_STAGE1_RESTARTS: usize = 64;
    /// Largest `stage1_restarts × population × generations × samples`: the sampled points a
    /// stage-1 plan's DE runs evaluate at most (a stage-2 plan, one run, evaluates
    /// `population × generations × samples`). 5 · 10⁷ is 111 × the paper's budget (30 · 150 ·
    /// 100 = 4.5 · 10⁵, ≈ 3–4 ms per plan on the benchmark scenes): measured (2 loaded cores,
    /// `examples/worst_case.rs` at 10⁸, halved) ≈ 0.9 s per DE run on the stage-1 benchmark
    /// scene (80 sheep), ≈ 0.75 s on stage 2's, ≈ 3.5 s among [`MAX_CIRCLES`](crate::MAX_CIRCLES)
    /// obstacles (the plain-obstacle retry of stage 1 can double a stage-1 plan); memory is a
    /// few `population × 2·waypoints` arrays (≤ 41 MB at the largest population and `D`).
    pub const MAX_WORK: u128 = 50_000_000;
    /// Smallest [`rotation_step_deg`](Self::rotation_step_deg): at most 1 800 turns either way.
    pub const MIN_ROTATION_STEP_DEG: f64 = 0.1;
    /// Largest radius, distance, margin or factor (every `f64` setting but the angles and
    /// `stage2_shrink_replan`).
    pub const MAX_LENGTH: f64 = 1e6;
    /// Largest replan interval (steps).
    pub const MAX_INTERVAL: u64 = 1_000_000;

    /// Checks every setting against its documented range: `population` in `4..=10_000`,
    /// `generations` in `1..=100_000`, `waypoints` in `1..=64`, `samples` in
    /// `2..=MAX_SAMPLES`, `stage1_restarts` in `1..=64` and their product within
    /// [`MAX_WORK`](Self::MAX_WORK); radii and distances finite, in `(0, 1e6]` or `[0, 1e6]`
    /// (positive where zero is meaningless); the rotation step in `[0.1, 180]`, the other
    /// angles in `[0, 180]`; intervals in `1..=1_000_000`; `stage2_shrink_replan` in `[0, 1)`,
    /// `stage2_collect_factor` in `[1, 1e6]`. Any accepted config keeps each plan's work and
    /// memory bounded (see [`MAX_WORK`](Self::MAX_WORK)).
    ///
    /// # Errors
    /// [`PolicyError`] naming the first bad field, its reason stating the
    /// allowed range.
    pub fn validate(&self) -> Result<(), PolicyError> {
        let counts = [
            ("population", self.population, 4, Self::MAX_POPULATION),
            ("generations", self.generations, 1, Self::MAX_GENERATIONS),
            ("waypoints", self.waypoints, 1, Self::MAX_WAYPOINTS),
            ("samples", self.samples, 2, MAX_SAMPLES),
            (
                "stage1_restarts",
                self.stage1_restarts,
                1,
                Self::MAX_STAGE1_RESTARTS,
            ),
        ];
        for (field, v, lo, hi) in counts {
            if !(lo..=hi).contains(&v) {
                return Err(invalid(field, &format!("must be in {lo}..={hi}")));
            }
        }
        // Each factor is now at most 10⁵: the product fits a u128.
        let work = [
            self.stage1_restarts,
            self.population,
            self.generations,
            self.samples,
        ]
        .iter()
        .map(|&n| n as u128)
        .product::<u128>();
        if work > Self::MAX_WORK {
            // Name the factor furthest above its default.
            let d = Self::default();
            let ratio = |v: usize, d: usize| v as f64 / d as f64;
            let field = [
                (
                    "stage1_restarts",
                    ratio(self.stage1_restarts, d.stage1_restarts),
                ),
                ("population", ratio(self.population, d.population)),
                ("generations", ratio(self.generations, d.generations)),
                ("samples", ratio(self.samples, d.samples)),
            ]
            .into_iter()
            .fold(("generations", f64::NEG_INFINITY), |a, b| {
                if b.1 > a.1 {
                    b
                } else {
                    a
                }
            })
            .0;
            return Err(invalid(
                field,
                &format!(
                    "stage1_restarts × population × generations × samples = {work} must be \
                     at most {} (lower any of them)",
                    Self::MAX_WORK
                ),
            ));
        }
        shepherd_de::De::builder()
            .population(self.population)
            .max_generations(self.generations)
            .build()
            .map_err(|cause| {
                PolicyError::new(PolicyErrorKind::De {
                    // The DE's names for the two settings it is given here.
                    field: if cause.field() == "max_generations" {
                        "generations"
                    } else {
                        "population"
                    },
                    cause,
                })
            })?;
        let max = Self::MAX_LENGTH;
        let positive = [
            ("safety_radius", self.safety_radius),
            ("arrival_tolerance", self.arrival_tolerance),
            ("off_path_distance", self.off_path_distance),
        ];
        for (field, v) in positive {
            if let Some(v) = v {
                if !(v > 0.0 && v <= max) {
                    return Err(invalid(field, "must be in (0, 1e6]"));
                }
            }
        }
        let non_negative = [
            ("driving_margin", Some(self.driving_margin)),
            ("obstacle_clearance", self.obstacle_clearance),
            ("path_slack", Some(self.path_slack)),
            ("flock_radius_pad", self.flock_radius_pad),
            ("lookahead_extra", Some(self.lookahead_extra)),
            ("stray_min", Some(self.stray_min)),
            ("stage1_search_margin", self.stage1_search_margin),
            ("stage1_timeout_factor", Some(self.stage1_timeout_factor)),
        ];
        for (field, v) in non_negative {
            if let Some(v) = v {
                if !(0.0..=max).contains(&v) {
                    return Err(invalid(field, "must be in [0, 1e6]"));
                }
            }
        }
        if !(Self::MIN_ROTATION_STEP_DEG..=180.0).contains(&self.rotation_step_deg) {
            return Err(invalid("rotation_step_deg", "must be in [0.1, 180]"));
        }
        if !(0.0..=180.0).contains(&self.max_rotation_deg) {
            return Err(invalid("max_rotation_deg", "must be in [0, 180]"));
        }
        if let Some(a) = self.stage1_exit_angle_deg {
            if !(0.0..=180.0).contains(&a) {
                return Err(invalid("stage1_exit_angle_deg", "must be in [0, 180]"));
            }
        }
        let intervals = [
            ("stage1_replan_interval", self.stage1_replan_interval),
            ("stage2_replan_interval", self.stage2_replan_interval),
        ];
        for (field, v) in intervals {
            if !(1..=Self::MAX_INTERVAL).contains(&v) {
                return Err(invalid(field, "must be in 1..=1000000"));
            }
        }
        if !(0.0..1.0).contains(&self.stage2_shrink_replan) {
            return Err(invalid("stage2_shrink_replan", "must be in [0, 1)"));
        }
        if let Some(f) = self.stage2_exact_fallback {
            if !(1.0..=max).contains(&f) {
                return Err(invalid("stage2_exact_fallback", "must be in [1, 1e6]"));
            }
        }
        if let Some(f) = self.stage1_exact_fallback {
            if !(1.0..=max).contains(&f) {
                return Err(invalid("stage1_exact_fallback", "must be in [1, 1e6]"));
            }
        }
        if !(1.0..=max).contains(&self.stage2_collect_factor) {
            return Err(invalid("stage2_collect_factor", "must be in [1, 1e6]"));
        }
        self.navigation.validate().map_err(|(field, reason)| {
            invalid(
                match field {
                    "clearance" => "navigation.clearance",
                    "escape_after" => "navigation.escape_after",
                    "escape_steps" => "navigation.escape_steps",
                    _ => "navigation.stall_steps",
                },
                &reason,
            )
        })
    }
}
