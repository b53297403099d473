//! `shepherd.Simulation`: one run of a scenario, stepped by its policy or by the caller.

use crate::convert::{array3, point_array, points_array};
use crate::plan::{plan_from_policy, Plan};
use crate::scenario::Scenario;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use shepherd_experiments::{initial_setup, make_policy, BoxedPolicy};
use shepherd_flock::{
    ChaCha8Rng, DogCommand, DogMode, Frame, HerdingPolicy, NoRecorder, Recorder, Vec2, WorldView,
};
use std::sync::Mutex;

/// Length of the feature vector [`features`] writes (the environments' observation).
pub(crate) const N_FEATURES: usize = 16;

/// Every feature is clipped to `[-OBS_BOUND, OBS_BOUND]` (ten field sides: a sheep that far
/// off is lost anyway), so that the observation space is bounded.
pub(crate) const OBS_BOUND: f64 = 10.0;

/// The caller's targets for this step, one per dog (NaN: stay), each dog moving at its own
/// speed (a `[[dogs]]` entry's `speed`; `None`: the model's `δ_s`).
pub(crate) struct Targets<'a> {
    pub(crate) targets: &'a [Vec2],
    pub(crate) speeds: &'a [Option<f64>],
}

impl HerdingPolicy for Targets<'_> {
    fn decide(&mut self, _w: &WorldView<'_>, dog: usize, _rng: &mut ChaCha8Rng) -> DogCommand {
        match self.targets.get(dog) {
            Some(t) if t.is_finite() => {
                let cmd = DogCommand::go(*t, DogMode::Other(0));
                match self.speeds.get(dog).copied().flatten() {
                    Some(speed) => cmd.with_step(speed),
                    None => cmd,
                }
            }
            _ => DogCommand::stay(DogMode::Idle),
        }
    }
    fn name(&self) -> &str {
        "external"
    }
}

/// How the environments' actions become dog targets (`action_type`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum ActionKind {
    /// `(x, y)` in [-1, 1]²: the direction of the dog's step; the zero vector: stay.
    Heading,
    /// `(x, y)` in [-1, 1]²: a point of the field (-1: `field.min`, 1: `field.max`).
    Target,
    /// 0..=7: heading `k·45°` (0 = +x, counter-clockwise); 8: stay.
    Discrete,
}

impl ActionKind {
    pub(crate) fn parse(s: &str) -> PyResult<Self> {
        match s {
            "heading" => Ok(Self::Heading),
            "target" => Ok(Self::Target),
            "discrete" => Ok(Self::Discrete),
            _ => Err(PyValueError::new_err(format!(
                "action_type: \"heading\", \"target\" or \"discrete\", got {s:?}"
            ))),
        }
    }

    /// The number of values one action has (1 for discrete).
    pub(crate) fn width(self) -> usize {
        if self == Self::Discrete {
            1
        } else {
            2
        }
    }

    /// The target of one action (`a`: `width()` values, already checked finite) for a dog at
    /// `dog` in a field `lo..hi`; NaN: stay.
    ///
    /// # Errors
    /// A discrete action that is not an integer in 0..=8.
    pub(crate) fn target(self, a: &[f64], dog: Vec2, lo: Vec2, hi: Vec2) -> Result<Vec2, String> {
        let reach = 1e3 * (hi - lo).max_element().max(1.0);
        let toward = |u: Vec2| {
            let norm = u.length();
            if norm > 1e-12 {
                dog + u / norm * reach
            } else {
                Vec2::NAN
            }
        };
        let clip = |x: f64| x.clamp(-1.0, 1.0);
        match self {
            Self::Target => {
                let u = Vec2::new(clip(a[0]), clip(a[1]));
                Ok(lo + (u + 1.0) * 0.5 * (hi - lo))
            }
            Self::Heading => Ok(toward(Vec2::new(clip(a[0]), clip(a[1])))),
            Self::Discrete => {
                let x = a[0];
                // `as` saturates; the round trip holds only for the integers 0..=8.
                let k = x as u8;
                if k > 8 || f64::from(k).to_bits() != x.to_bits() {
                    return Err(format!("action: an integer in 0..=8, got {x}"));
                }
                if k == 8 {
                    return Ok(Vec2::NAN);
                }
                let angle = f64::from(k) * std::f64::consts::FRAC_PI_4;
                Ok(toward(Vec2::new(angle.cos(), angle.sin())))
            }
        }
    }
}

/// One run: the simulation and the scenario's policy (used when no targets are given).
pub(crate) struct Run {
    pub(crate) sim: shepherd_flock::Simulation,
    /// In a mutex only to be `Sync` (a pyclass must be); always reached through `get_mut`.
    pub(crate) policy: Mutex<BoxedPolicy>,
    /// Each dog's own step length (the team's `[[dogs]] speed`; `None`: `δ_s`), applied to
    /// the caller's targets as the team strategies apply it.
    pub(crate) speeds: Vec<Option<f64>>,
}

impl Run {
    /// Run `seed` of `scenario`, as `shepherd run --seed SEED` starts it.
    pub(crate) fn new(s: &shepherd_scenario::Scenario, seed: u64) -> Result<Self, String> {
        let setup = initial_setup(s, seed).map_err(|e| chain(&e))?;
        let mut policy = make_policy(s).map_err(|e| chain(&e))?;
        policy.reset();
        let sim = shepherd_flock::Simulation::new(setup, seed).map_err(|e| chain(&e))?;
        let speeds = match &s.team {
            Some(t) => t.config.dogs.iter().map(|p| p.speed).collect(),
            None => vec![None; sim.dogs().len()],
        };
        Ok(Self {
            sim,
            policy: Mutex::new(policy),
            speeds,
        })
    }

    /// One step with the policy (`None`) or the given targets. Does nothing once the run is
    /// over (success, step cap or a non-finite state).
    pub(crate) fn step(&mut self, targets: Option<&[Vec2]>) {
        if self.done() {
            return;
        }
        match targets {
            None => {
                let policy = self.policy.get_mut().unwrap_or_else(|e| e.into_inner());
                self.sim.step(policy)
            }
            Some(t) => self.sim.step(&mut Targets {
                targets: t,
                speeds: &self.speeds,
            }),
        }
    }

    /// Success, the step cap reached, or a non-finite state.
    pub(crate) fn done(&self) -> bool {
        self.sim.is_success()
            || self.sim.steps() >= self.sim.goal().max_steps
            || self.sim.diverged().is_some()
    }

    /// Distance from the GCM to the goal's centre.
    pub(crate) fn goal_distance(&self) -> f64 {
        self.sim.gcm().distance(self.sim.goal().region.center)
    }

    /// Sheep within the goal region (boundary included).
    pub(crate) fn sheep_in_goal(&self) -> usize {
        let g = self.sim.goal().region;
        self.sim
            .sheep()
            .iter()
            .filter(|s| s.distance(g.center) <= g.radius)
            .count()
    }
}

/// An error and its sources on one line (`a: b: c`), as the CLI prints them.
pub(crate) fn chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cur = e.source();
    while let Some(c) = cur {
        s.push_str(": ");
        s.push_str(&c.to_string());
        cur = c.source();
    }
    s
}

/// The length scale of the features: the field's larger side.
pub(crate) fn scale(s: &shepherd_scenario::Scenario) -> f64 {
    let d = s.field.max - s.field.min;
    d.x.max(d.y).max(1e-9)
}

/// The environments' observation of dog 0 (documented in `shepherd.env`): 16 numbers, lengths
/// divided by the field's larger side `L`; with `raw`, then every sheep's position relative to
/// the goal centre, divided by `L` (2N more).
pub(crate) fn features(run: &Run, scale: f64, raw: bool, out: &mut Vec<f32>) {
    dog_features(run, 0, scale, raw, false, out);
}

/// The observation of dog `d` (documented in `shepherd.pettingzoo`): the 16 numbers of
/// [`features`] seen from dog `d`; with `others`, then every other dog's position relative to
/// dog `d` in dog order (2(M − 1) more); with `raw`, then the sheep as in [`features`].
pub(crate) fn dog_features(
    run: &Run,
    d: usize,
    scale: f64,
    raw: bool,
    others: bool,
    out: &mut Vec<f32>,
) {
    let sim = &run.sim;
    let goal = sim.goal().region;
    let g = sim.gcm();
    let dog = sim.dogs().get(d).copied().unwrap_or(g);
    let sheep = sim.sheep();
    let far = sheep
        .iter()
        .copied()
        .max_by(|a, b| a.distance_squared(g).total_cmp(&b.distance_squared(g)))
        .unwrap_or(g);
    let n = sheep.len().max(1) as f64;
    let near = sim.obstacles().iter().min_by(|a, b| {
        (a.center.distance(dog) - a.radius).total_cmp(&(b.center.distance(dog) - b.radius))
    });
    let (orel, ogap) = match near {
        Some(o) => (o.center - dog, o.center.distance(dog) - o.radius),
        None => (Vec2::ZERO, scale),
    };
    let cap = sim.goal().max_steps.max(1) as f64;
    let stopped = sim.dogs_stopped().get(d).copied().unwrap_or(false);
    let v = [
        (g.x - goal.center.x) / scale,
        (g.y - goal.center.y) / scale,
        (dog.x - g.x) / scale,
        (dog.y - g.y) / scale,
        (dog.x - goal.center.x) / scale,
        (dog.y - goal.center.y) / scale,
        sim.spread() / scale,
        (far.x - g.x) / scale,
        (far.y - g.y) / scale,
        run.sheep_in_goal() as f64 / n,
        goal.radius / scale,
        orel.x / scale,
        orel.y / scale,
        ogap / scale,
        sim.steps() as f64 / cap,
        if stopped { 1.0 } else { 0.0 },
    ];
    let clip = |x: f64| x.clamp(-OBS_BOUND, OBS_BOUND) as f32;
    out.extend(v.iter().map(|&x| clip(x)));
    if others {
        for (k, o) in sim.dogs().iter().enumerate() {
            if k != d {
                out.push(clip((o.x - dog.x) / scale));
                out.push(clip((o.y - dog.y) / scale));
            }
        }
    }
    if raw {
        for s in sheep {
            out.push(clip((s.x - goal.center.x) / scale));
            out.push(clip((s.y - goal.center.y) / scale));
        }
    }
}

/// A mode's name: "collecting", "driving", "following_path", "driving_path", "idle",
/// "external" (the caller's targets) or "other:K".
pub(crate) fn mode_name(m: DogMode) -> String {
    match m {
        DogMode::Collecting => "collecting".into(),
        DogMode::Driving => "driving".into(),
        DogMode::FollowingPath => "following_path".into(),
        DogMode::DrivingPath => "driving_path".into(),
        DogMode::Idle => "idle".into(),
        DogMode::Other(0) => "external".into(),
        DogMode::Other(k) => format!("other:{k}"),
    }
}

/// Records every frame's positions (sheep then dogs).
struct Positions {
    flat: Vec<f64>,
    frames: usize,
    agents: usize,
}

impl Recorder for Positions {
    fn record(&mut self, f: &Frame<'_>) {
        self.agents = f.sheep.len() + f.dogs.len();
        self.frames += 1;
        for p in f.sheep.iter().chain(f.dogs) {
            self.flat.push(p.x);
            self.flat.push(p.y);
        }
    }
}

/// A simulation of a scenario (`shepherd.Simulation(scenario, seed=None)`): `seed=None` is
/// run 0's seed, `run_seed(scenario.seed, 0)`, what `shepherd run` uses. The same scenario and
/// seed give the CLI's trajectory, bit for bit.
#[pyclass(module = "shepherd._shepherd")]
pub(crate) struct Simulation {
    run: Run,
    scenario: shepherd_scenario::Scenario,
    seed: u64,
}

#[pymethods]
impl Simulation {
    #[new]
    #[pyo3(signature = (scenario, seed=None))]
    fn new(scenario: &Scenario, seed: Option<u64>) -> PyResult<Self> {
        let s = scenario.inner.clone();
        let seed = seed.unwrap_or_else(|| shepherd_experiments::run_seed(s.seed, 0));
        let run = Run::new(&s, seed).map_err(PyValueError::new_err)?;
        Ok(Self {
            run,
            scenario: s,
            seed,
        })
    }

    /// One step. `targets=None`: the scenario's policy decides; otherwise the dogs head for
    /// `targets` (shape `(M, 2)`, or `(2,)` for one dog; a NaN row: that dog stays). Returns
    /// whether the run is over (success, step cap, or a non-finite state). A run that is over
    /// is not stepped again.
    #[pyo3(signature = (targets=None))]
    fn step(&mut self, targets: Option<&Bound<'_, PyAny>>) -> PyResult<bool> {
        match targets {
            None => self.run.step(None),
            Some(t) => {
                let t = crate::convert::targets(t, self.run.sim.dogs().len(), "targets")?;
                self.run.step(Some(&t));
            }
        }
        Ok(self.run.done())
    }

    /// One step with the dog (dog 0) moved by an environment action (`action_type`:
    /// "heading", "target" or "discrete"; see `shepherd.env`): the mapping the environments
    /// use, in Rust. The other dogs stay. Returns whether the run is over.
    #[pyo3(signature = (action, action_type="heading"))]
    fn step_action(&mut self, action: &Bound<'_, PyAny>, action_type: &str) -> PyResult<bool> {
        let kind = ActionKind::parse(action_type)?;
        let a = crate::convert::as_f64(action)?;
        let flat_ok = a.as_array().ndim() <= 1;
        let a: Vec<f64> = a.as_array().iter().copied().collect();
        if !flat_ok || a.len() != kind.width() || a.iter().any(|x| !x.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "action: {} finite number(s) for action_type {action_type:?}, got {a:?}",
                kind.width()
            )));
        }
        let (lo, hi) = (self.scenario.field.min, self.scenario.field.max);
        let dog = self.run.sim.dogs()[0];
        let t = kind
            .target(&a, dog, lo, hi)
            .map_err(PyValueError::new_err)?;
        let mut targets = vec![Vec2::NAN; self.run.sim.dogs().len()];
        targets[0] = t;
        self.run.step(Some(&targets));
        Ok(self.run.done())
    }

    /// One step with every dog moved by its own environment action: `actions` of shape
    /// `(M, 2)` (`"heading"`, `"target"`), or `(M,)` (`"discrete"`), row `k` for dog `k`, each
    /// mapped as `step_action` maps dog 0's. Returns whether the run is over.
    #[pyo3(signature = (actions, action_type="heading"))]
    fn step_actions(&mut self, actions: &Bound<'_, PyAny>, action_type: &str) -> PyResult<bool> {
        let kind = ActionKind::parse(action_type)?;
        let m = self.run.sim.dogs().len();
        let w = kind.width();
        let a = crate::convert::as_f64(actions)?;
        let a = a.as_array();
        let ok = match a.shape() {
            [mm] => *mm == m && w == 1,
            [mm, ww] => *mm == m && *ww == w,
            _ => false,
        };
        if !ok {
            let want = if w == 1 {
                format!("({m},)")
            } else {
                format!("({m}, 2)")
            };
            return Err(PyValueError::new_err(format!(
                "actions: expected shape {want} for action_type {action_type:?}, got {:?}",
                a.shape()
            )));
        }
        let flat: Vec<f64> = a.iter().copied().collect();
        if flat.iter().any(|x| !x.is_finite()) {
            return Err(PyValueError::new_err("actions: every value must be finite"));
        }
        let (lo, hi) = (self.scenario.field.min, self.scenario.field.max);
        let targets = flat
            .chunks_exact(w)
            .zip(self.run.sim.dogs())
            .enumerate()
            .map(|(k, (act, &dog))| {
                kind.target(act, dog, lo, hi)
                    .map_err(|e| PyValueError::new_err(format!("actions[{k}]: {e}")))
            })
            .collect::<PyResult<Vec<_>>>()?;
        self.run.step(Some(&targets));
        Ok(self.run.done())
    }

    /// Runs to the end with the scenario's policy (as `shepherd run`): returns a dict with
    /// `success`, `steps`, `final_spread`, `final_gcm`, `final_gcm_to_goal`, `sheep_in_goal`,
    /// `diverged` and, with `record=True`, `trajectory`: a float64 array `(frames, N + M, 2)`
    /// of every frame from the current one (sheep, then dogs).
    #[pyo3(signature = (record=false))]
    fn run<'py>(&mut self, py: Python<'py>, record: bool) -> PyResult<Bound<'py, PyDict>> {
        let mut rec = Positions {
            flat: Vec::new(),
            frames: 0,
            agents: 0,
        };
        let o = if record {
            {
                let run = &mut self.run;
                let policy = run.policy.get_mut().unwrap_or_else(|e| e.into_inner());
                run.sim.run(policy, &mut rec)
            }
        } else {
            {
                let run = &mut self.run;
                let policy = run.policy.get_mut().unwrap_or_else(|e| e.into_inner());
                run.sim.run(policy, &mut NoRecorder)
            }
        };
        let d = PyDict::new(py);
        d.set_item("success", o.success)?;
        d.set_item("steps", o.steps)?;
        d.set_item("final_spread", o.final_spread)?;
        d.set_item("final_gcm", (o.final_gcm.x, o.final_gcm.y))?;
        d.set_item("final_gcm_to_goal", o.final_gcm_to_goal)?;
        d.set_item("sheep_in_goal", o.sheep_in_goal)?;
        d.set_item("diverged", o.diverged.map(|x| x.to_string()))?;
        if record {
            let shape = (rec.frames, rec.agents, 2);
            d.set_item("trajectory", array3(py, rec.flat, shape)?)?;
        }
        Ok(d)
    }

    /// Plans stage 1 or 2 on the current state as UNSWDST1 would (the scenario's `[planner]`
    /// settings, a fresh policy, DE seed from `seed`), with the exact optimum.
    #[pyo3(signature = (stage, seed=0))]
    fn plan(&self, stage: u8, seed: u64) -> PyResult<Plan> {
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(seed);
        rng.set_stream(shepherd_flock::streams::POLICY);
        plan_from_policy(&self.scenario, &self.run.sim, stage, &mut rng)
    }

    /// The observation vector of the environments (float32, 16 numbers, or 16 + 2N with
    /// `raw=True`; see `shepherd.env`).
    #[pyo3(signature = (raw=false))]
    fn features<'py>(&self, py: Python<'py>, raw: bool) -> Bound<'py, PyArray1<f32>> {
        let mut out = Vec::with_capacity(N_FEATURES);
        features(&self.run, scale(&self.scenario), raw, &mut out);
        PyArray1::from_vec(py, out)
    }

    /// Every dog's observation (see `shepherd.pettingzoo`), float32 `(M, F)`: row `k` is
    /// `features()` seen from dog `k` (16 numbers), then the other dogs' positions relative to
    /// dog `k` in dog order (2(M − 1)), then with `raw=True` every sheep's (2N). With one dog,
    /// row 0 is `features(raw)`.
    #[pyo3(signature = (raw=false))]
    fn agent_features<'py>(
        &self,
        py: Python<'py>,
        raw: bool,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let m = self.run.sim.dogs().len();
        let width = N_FEATURES
            + 2 * m.saturating_sub(1)
            + if raw {
                2 * self.run.sim.sheep().len()
            } else {
                0
            };
        let mut out = Vec::with_capacity(m * width);
        let sc = scale(&self.scenario);
        for d in 0..m {
            dog_features(&self.run, d, sc, raw, true, &mut out);
        }
        crate::convert::array2(py, out, m, width)
    }

    /// Each dog's speed, its step length (a `[[dogs]]` entry's `speed`, else the model's
    /// `δ_s`).
    #[getter]
    fn dog_speeds(&self) -> Vec<f64> {
        let ds = self.scenario.model.dog_step;
        self.run.speeds.iter().map(|s| s.unwrap_or(ds)).collect()
    }

    /// Sheep positions, float64 `(N, 2)` (a copy).
    #[getter]
    fn sheep<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        points_array(py, self.run.sim.sheep())
    }
    /// Sheep headings (Strömbom: unit or zero; authors' model: velocities), `(N, 2)`.
    #[getter]
    fn sheep_headings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        points_array(py, self.run.sim.sheep_headings())
    }
    /// Dog positions, float64 `(M, 2)`.
    #[getter]
    fn dogs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        points_array(py, self.run.sim.dogs())
    }
    /// Each dog's mode at the last step (`"idle"` before the first).
    #[getter]
    fn dog_modes(&self) -> Vec<String> {
        self.run
            .sim
            .dog_modes()
            .iter()
            .map(|&m| mode_name(m))
            .collect()
    }
    /// Whether each dog was held by the stop rule at the last step.
    #[getter]
    fn dogs_stopped(&self) -> Vec<bool> {
        self.run.sim.dogs_stopped().to_vec()
    }
    /// The flock's global centre of mass, float64 `(2,)`.
    #[getter]
    fn gcm<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        point_array(py, self.run.sim.gcm())
    }
    /// Largest sheep distance from the GCM.
    #[getter]
    fn spread(&self) -> f64 {
        self.run.sim.spread()
    }
    /// Distance from the GCM to the goal's centre.
    #[getter]
    fn goal_distance(&self) -> f64 {
        self.run.goal_distance()
    }
    /// Sheep within the goal region.
    #[getter]
    fn sheep_in_goal(&self) -> usize {
        self.run.sheep_in_goal()
    }
    /// Steps taken.
    #[getter]
    fn steps(&self) -> u64 {
        self.run.sim.steps()
    }
    /// The step cap.
    #[getter]
    fn step_cap(&self) -> u64 {
        self.run.sim.goal().max_steps
    }
    /// Whether the goal's success criterion holds.
    #[getter]
    fn success(&self) -> bool {
        self.run.sim.is_success()
    }
    /// Success, step cap or a non-finite state.
    #[getter]
    fn done(&self) -> bool {
        self.run.done()
    }
    /// The run's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.seed
    }
    /// Number of sheep.
    #[getter]
    fn n(&self) -> usize {
        self.run.sim.sheep().len()
    }
    /// `None`, or where the state first went non-finite.
    #[getter]
    fn diverged(&self) -> Option<String> {
        self.run.sim.diverged().map(|d| d.to_string())
    }

    fn __repr__(&self) -> String {
        format!(
            "Simulation(scenario={:?}, seed={}, steps={}, success={})",
            self.scenario.name,
            self.seed,
            self.run.sim.steps(),
            self.run.sim.is_success()
        )
    }
}
