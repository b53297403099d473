//! Recording trajectories: a [`Recorder`] observer, a no-op one and an in-memory [`Trajectory`].

use crate::policy::DogMode;
use crate::scene::AgentKind;
use serde::{Deserialize, Serialize};
use shepherd_geom::math::Vec2;

/// The state after one step (or the initial state, step 0), lent to a [`Recorder`].
#[derive(Debug, Clone, Copy)]
pub struct Frame<'a> {
    /// Steps taken so far (0 for the initial state).
    pub step: u64,
    /// Sheep positions.
    pub sheep: &'a [Vec2],
    /// Dog positions.
    pub dogs: &'a [Vec2],
    /// Each dog's mode during the step that led here ([`DogMode::Idle`] at step 0).
    pub modes: &'a [DogMode],
    /// Whether each dog was held by the stop rule during that step.
    pub stopped: &'a [bool],
}

/// Observes a run, one call per frame.
pub trait Recorder {
    /// Called with the initial state and after every step.
    fn record(&mut self, frame: &Frame<'_>);
}

/// Records nothing; compiles to nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoRecorder;

impl Recorder for NoRecorder {
    #[inline(always)]
    fn record(&mut self, _frame: &Frame<'_>) {}
}

impl<R: Recorder + ?Sized> Recorder for &mut R {
    fn record(&mut self, frame: &Frame<'_>) {
        (**self).record(frame)
    }
}

/// One agent's state in a recorded frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AgentRecord {
    /// Sheep or dog.
    pub kind: AgentKind,
    /// Index among agents of its kind.
    pub index: usize,
    /// Position.
    pub position: Vec2,
}

/// An owned copy of a [`Frame`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryFrame {
    /// Steps taken so far.
    pub step: u64,
    /// Sheep positions.
    pub sheep: Vec<Vec2>,
    /// Dog positions.
    pub dogs: Vec<Vec2>,
    /// Each dog's mode.
    pub modes: Vec<DogMode>,
    /// Whether each dog was held by the stop rule.
    pub stopped: Vec<bool>,
}

impl TrajectoryFrame {
    /// Every agent in the frame, sheep first, then dogs.
    pub fn agents(&self) -> impl Iterator<Item = AgentRecord> + '_ {
        agent_records(&self.sheep, &self.dogs)
    }
}

/// Every agent, sheep first, then dogs.
pub(crate) fn agent_records<'a>(
    sheep: &'a [Vec2],
    dogs: &'a [Vec2],
) -> impl Iterator<Item = AgentRecord> + 'a {
    let of_kind = |kind, positions: &'a [Vec2]| {
        positions
            .iter()
            .enumerate()
            .map(move |(index, &position)| AgentRecord {
                kind,
                index,
                position,
            })
    };
    of_kind(AgentKind::Sheep, sheep).chain(of_kind(AgentKind::Dog, dogs))
}

/// A whole run in memory, one [`TrajectoryFrame`] per recorded frame.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// The frames, in order.
    pub frames: Vec<TrajectoryFrame>,
}

impl Recorder for Trajectory {
    fn record(&mut self, frame: &Frame<'_>) {
        self.frames.push(TrajectoryFrame {
            step: frame.step,
            sheep: frame.sheep.to_vec(),
            dogs: frame.dogs.to_vec(),
            modes: frame.modes.to_vec(),
            stopped: frame.stopped.to_vec(),
        });
    }
}
