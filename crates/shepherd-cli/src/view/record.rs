//! Recording a run for the viewer: the run re-simulated with a policy wrapper that keeps each
//! dog's decision (target, mode, the sheep it collects) and UNSWDST1's plans, and a recorder
//! that keeps the frames the page shows (every K-th and the last) and the per-step events.
//!
//! The wrapper only forwards to the policy and reads what it returned (and UNSWDST1's public
//! accessors), so the run is the run `shepherd run` makes, bit for bit (tested:
//! `the_recorded_run_is_the_plain_run`).

use anyhow::{Context as _, Result};
use shepherd_experiments::{initial_setup, make_policy, BoxedPolicy, PolicyKind, Scenario};
use shepherd_flock::{
    unswdst_collect_target, ChaCha8Rng, DogCommand, DogMode, Frame, HerdingPolicy, PlanCounters,
    Recorder, RunOutcome, Simulation, Vec2, WorldView,
};
use shepherd_planning::{PlanStage, PolicyPlan, Unswdst1Policy};

/// One dog's decision at one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Decision {
    pub(crate) target: Option<Vec2>,
    pub(crate) mode: DogMode,
    /// The sheep the dog was collecting (by the policy's rule), if it was.
    pub(crate) sheep: Option<usize>,
    /// UNSWDST1's stage-2 sub-goal this step, if any.
    pub(crate) sub_goal: Option<Vec2>,
}

/// A plan as the page draws it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PlanRecord {
    pub(crate) step: u64,
    pub(crate) dog: usize,
    pub(crate) stage: u8,
    pub(crate) start: Vec2,
    pub(crate) target: Vec2,
    pub(crate) radius: f64,
    pub(crate) waypoints: Vec<Vec2>,
    pub(crate) samples: Vec<Vec2>,
    pub(crate) feasible: bool,
    pub(crate) followed_exact: bool,
}

impl PlanRecord {
    fn of(p: &PolicyPlan, dog: usize) -> Self {
        Self {
            step: p.step,
            dog,
            stage: match p.stage {
                PlanStage::Stage1 => 1,
                PlanStage::Stage2 => 2,
            },
            start: p.start,
            target: p.target,
            radius: p.radius,
            waypoints: p.waypoints().to_vec(),
            samples: p.samples().to_vec(),
            feasible: p.is_feasible(),
            followed_exact: p.followed_exact,
        }
    }
}

/// The policy under observation: UNSWDST1 held by type (its plans are read through its public
/// accessors), any other as `make_policy` builds it.
enum Inner {
    Planned(Box<Unswdst1Policy>),
    Other(BoxedPolicy),
}

/// A [`HerdingPolicy`] that forwards to the scenario's policy and keeps what it decided.
pub(crate) struct Watched {
    inner: Inner,
    /// The rule the policy collects by: Strömbom's or UNSWDST's (all others).
    strombom_rule: bool,
    /// Decisions of the current step, one per dog (`decisions[step]`).
    pub(crate) decisions: Vec<Vec<Decision>>,
    pub(crate) plans: Vec<PlanRecord>,
    /// The step of the last plan kept, per stage (UNSWDST1 keeps only its last plan).
    seen: [Option<u64>; 2],
}

impl Watched {
    pub(crate) fn new(scenario: &Scenario) -> Result<Self> {
        let inner = match scenario.policy {
            // As `make_policy` builds it (the same three settings), held by type. A team
            // under UNSWDST1 (strategy `unswdst1`) is `make_policy`'s team policy.
            PolicyKind::Unswdst1 if scenario.team.is_none() => {
                let mut config = scenario.planner.clone();
                config.navigation = scenario.navigation_config();
                Inner::Planned(Box::new(
                    Unswdst1Policy::new(config, scenario.planning_bounds())
                        .context("cannot build the UNSWDST1 policy")?,
                ))
            }
            _ => Inner::Other(make_policy(scenario)?),
        };
        Ok(Self {
            inner,
            strombom_rule: scenario.policy == PolicyKind::Strombom,
            decisions: Vec::new(),
            plans: Vec::new(),
            seen: [None, None],
        })
    }

    fn policy(&mut self) -> &mut dyn HerdingPolicy {
        match &mut self.inner {
            Inner::Planned(p) => &mut **p,
            Inner::Other(p) => &mut **p,
        }
    }
}

impl HerdingPolicy for Watched {
    fn decide(&mut self, w: &WorldView<'_>, dog: usize, rng: &mut ChaCha8Rng) -> DogCommand {
        let cmd = self.policy().decide(w, dog, rng);
        let mut sub_goal = None;
        if let Inner::Planned(p) = &self.inner {
            for (k, plan) in [p.last_stage1_plan(), p.last_stage2_plan()]
                .into_iter()
                .enumerate()
            {
                if let Some(plan) = plan.filter(|plan| self.seen[k] != Some(plan.step)) {
                    self.seen[k] = Some(plan.step);
                    self.plans.push(PlanRecord::of(plan, 0));
                }
            }
            if dog == 0 {
                sub_goal = p.current_sub_goal();
            }
        }
        // The sheep a collecting dog is after, by the rule its policy chose it with: UNSWDST1
        // in stage 2 collects by UNSWDST's rule toward the sub-goal within
        // `stage2_collect_factor · f(N)`; its fallback, UNSWDST and every other dog of a
        // UNSWDST1 team by UNSWDST's rule toward the goal; Strömbom by its own.
        let sheep = (cmd.mode == DogMode::Collecting)
            .then(|| match (&self.inner, sub_goal) {
                (Inner::Planned(p), Some(g)) => unswdst_collect_target(
                    w.sheep,
                    w.gcm,
                    g,
                    p.config().stage2_collect_factor * w.herd_radius(),
                ),
                _ if self.strombom_rule => w.strombom_collect_target(),
                _ => w.unswdst_collect_target(),
            })
            .flatten();
        let step = w.step as usize;
        if self.decisions.len() <= step {
            self.decisions.resize(step + 1, Vec::new());
        }
        let row = &mut self.decisions[step];
        if row.len() <= dog {
            row.resize(
                dog + 1,
                Decision {
                    target: None,
                    mode: DogMode::Idle,
                    sheep: None,
                    sub_goal: None,
                },
            );
        }
        row[dog] = Decision {
            target: cmd.target,
            mode: cmd.mode,
            sheep,
            sub_goal,
        };
        cmd
    }

    fn reset(&mut self) {
        self.policy().reset();
        self.decisions.clear();
        self.plans.clear();
        self.seen = [None, None];
    }

    fn name(&self) -> &str {
        match &self.inner {
            Inner::Planned(p) => p.name(),
            Inner::Other(p) => p.name(),
        }
    }

    fn plan_counters(&self) -> PlanCounters {
        match &self.inner {
            Inner::Planned(p) => p.plan_counters(),
            Inner::Other(p) => p.plan_counters(),
        }
    }

    fn dog_records(&self) -> &[shepherd_flock::DogRecord] {
        match &self.inner {
            Inner::Planned(p) => p.dog_records(),
            Inner::Other(p) => p.dog_records(),
        }
    }
}

/// One kept frame: positions after `step` steps, each dog's mode and stop flag.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct KeptFrame {
    pub(crate) step: u64,
    pub(crate) sheep: Vec<Vec2>,
    pub(crate) dogs: Vec<Vec2>,
    pub(crate) modes: Vec<DogMode>,
    pub(crate) stopped: Vec<bool>,
    /// Each dog's role, sheep, target, slot and sector as a team strategy reported them
    /// (empty for a single-dog policy and at step 0).
    pub(crate) records: Vec<shepherd_flock::DogRecord>,
}

/// An event the page can jump to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Event {
    /// Dog `dog` changed mode to `mode` at `step`.
    Mode {
        step: u64,
        dog: usize,
        mode: DogMode,
    },
    /// Sheep `sheep` entered the goal (was outside it the frame before).
    EnteredGoal { step: u64, sheep: usize },
}

/// Keeps every `every`-th frame and the last, and the events of every step.
pub(crate) struct Keeper<R: Recorder> {
    every: u64,
    goal: shepherd_flock::Circle,
    pub(crate) frames: Vec<KeptFrame>,
    pub(crate) events: Vec<Event>,
    inside: Vec<bool>,
    modes: Vec<DogMode>,
    /// The last frame, if it was not kept (kept when the run ends).
    pending: Option<KeptFrame>,
    /// Another recorder fed the same frames (`shepherd run --html`: the CSV writer).
    also: R,
}

impl<R: Recorder> Keeper<R> {
    pub(crate) fn new(every: u64, goal: shepherd_flock::Circle, also: R) -> Self {
        Self {
            every: every.max(1),
            goal,
            frames: Vec::new(),
            events: Vec::new(),
            inside: Vec::new(),
            modes: Vec::new(),
            pending: None,
            also,
        }
    }

    /// The kept frames, the last frame included.
    pub(crate) fn finish(mut self) -> (Vec<KeptFrame>, Vec<Event>) {
        if let Some(f) = self.pending.take() {
            self.frames.push(f);
        }
        (self.frames, self.events)
    }
}

impl<R: Recorder> Recorder for Keeper<R> {
    fn record(&mut self, frame: &Frame<'_>) {
        self.also.record(frame);
        let inside: Vec<bool> = frame.sheep.iter().map(|&s| self.goal.contains(s)).collect();
        if frame.step > 0 {
            for (i, (&now, &before)) in inside.iter().zip(&self.inside).enumerate() {
                if now && !before {
                    self.events.push(Event::EnteredGoal {
                        step: frame.step,
                        sheep: i,
                    });
                }
            }
            for (d, (&now, &before)) in frame.modes.iter().zip(&self.modes).enumerate() {
                if now != before {
                    self.events.push(Event::Mode {
                        step: frame.step,
                        dog: d,
                        mode: now,
                    });
                }
            }
        }
        self.inside = inside;
        self.modes = frame.modes.to_vec();
        let kept = KeptFrame {
            step: frame.step,
            sheep: frame.sheep.to_vec(),
            dogs: frame.dogs.to_vec(),
            modes: frame.modes.to_vec(),
            stopped: frame.stopped.to_vec(),
            records: frame.dog_records.to_vec(),
        };
        if frame.step.is_multiple_of(self.every) {
            self.pending = None;
            self.frames.push(kept);
        } else {
            self.pending = Some(kept);
        }
    }
}

/// A run recorded for the page.
pub(crate) struct Recording {
    /// Whether the run succeeded (so far, for a live run).
    pub(crate) success: bool,
    /// Steps taken (so far).
    pub(crate) steps: u64,
    pub(crate) frames: Vec<KeptFrame>,
    pub(crate) events: Vec<Event>,
    /// `decisions[s][d]`: dog `d`'s decision at the start of step `s` (it led to frame `s + 1`).
    pub(crate) decisions: Vec<Vec<Decision>>,
    pub(crate) plans: Vec<PlanRecord>,
}

/// Runs `scenario` with `seed` as `shepherd run` does, recording for the page (every
/// `every`-th frame) and feeding every frame to `also` too.
pub(crate) fn record_run<R: Recorder>(
    scenario: &Scenario,
    seed: u64,
    every: u64,
    also: &mut R,
) -> Result<(RunOutcome, Recording)> {
    let setup = initial_setup(scenario, seed)?;
    record_setup(scenario, setup, seed, every, also)
}

/// [`record_run`] from a given initial state (the scenario gives the policy): a test makes a
/// team by adding dogs to the scenario's setup.
pub(crate) fn record_setup<R: Recorder>(
    scenario: &Scenario,
    setup: shepherd_flock::Setup,
    seed: u64,
    every: u64,
    also: &mut R,
) -> Result<(RunOutcome, Recording)> {
    let goal = setup.goal.region;
    let mut policy = Watched::new(scenario)?;
    let mut sim = Simulation::new(setup, seed)
        .with_context(|| format!("{}: invalid initial state", scenario.name))?;
    let mut keeper = Keeper::new(every, goal, also);
    let outcome = sim.run(&mut policy, &mut keeper);
    let (frames, events) = keeper.finish();
    Ok((
        outcome,
        Recording {
            success: outcome.success,
            steps: outcome.steps,
            frames,
            events,
            decisions: policy.decisions,
            plans: policy.plans,
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use shepherd_experiments::run_with_seed;
    use shepherd_flock::Trajectory;

    fn small(policy: PolicyKind) -> Scenario {
        let mut s = shepherd_scenario::builtin::table2_for(
            shepherd_scenario::builtin::PaperModel::Authors,
            "13 large",
        )
        .expect("a built-in scenario")
        .with_n(12);
        s.policy = policy;
        s
    }

    #[test]
    fn the_recorded_run_is_the_plain_run() {
        for policy in [
            PolicyKind::Unswdst1,
            PolicyKind::Unswdst,
            PolicyKind::Strombom,
        ] {
            let s = small(policy);
            let seed = 11;
            let mut plain = Trajectory::default();
            let expected = run_with_seed(&s, 0, seed, &mut plain).unwrap().outcome;
            let mut seen = Trajectory::default();
            let (outcome, r) = record_run(&s, seed, 7, &mut seen).unwrap();
            assert_eq!(outcome, expected, "{policy:?}");
            assert_eq!(seen, plain, "{policy:?}");
            // Every 7th frame and the last.
            let last = r.frames.last().unwrap().step;
            assert_eq!(last, expected.steps);
            assert!(r.frames.iter().rev().skip(1).all(|f| f.step % 7 == 0));
            assert_eq!(r.decisions.len() as u64, expected.steps);
            // A reactive policy's collecting target is the collecting point of the sheep named.
            if policy != PolicyKind::Unswdst1 {
                let params = &s.model;
                let mut checked = 0;
                for (k, row) in r.decisions.iter().enumerate() {
                    let d = row[0];
                    if d.mode != DogMode::Collecting {
                        continue;
                    }
                    let sheep = &plain.frames[k].sheep;
                    let i = d.sheep.expect("a collecting dog names its sheep");
                    let pc = params.collecting_point(sheep[i], shepherd_flock::gcm(sheep));
                    assert_eq!(d.target, Some(pc), "{policy:?} step {k}");
                    checked += 1;
                }
                assert!(checked > 0, "{policy:?} never collected");
            }
            if policy == PolicyKind::Unswdst1 {
                assert!(r.plans.iter().any(|p| p.stage == 1));
                assert!(r.plans.iter().any(|p| p.stage == 2));
                assert!(r.decisions.iter().any(|d| d[0].sub_goal.is_some()));
            }
        }
    }
}
