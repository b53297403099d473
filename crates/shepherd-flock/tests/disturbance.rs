//! `RunOutcome::disturbed`: the sheep-steps with a dog within `r_s`, by the dog's mode, on a
//! hand-built scene where the count is known.

use rand_chacha::ChaCha8Rng;
use shepherd_flock::{
    Circle, DogCommand, DogMode, Field, Goal, HerdingPolicy, ModeCounts, ModelParams, NoRecorder,
    Setup, Simulation, SuccessCriterion, Vec2, WorldView,
};

/// Keeps the dog where it is; reports `FollowingPath` on the first step, `Driving` after.
struct Stay {
    calls: u64,
}

impl HerdingPolicy for Stay {
    fn decide(&mut self, _: &WorldView<'_>, _: usize, _: &mut ChaCha8Rng) -> DogCommand {
        self.calls += 1;
        let mode = if self.calls == 1 {
            DogMode::FollowingPath
        } else {
            DogMode::Driving
        };
        DogCommand::stay(mode)
    }

    fn reset(&mut self) {
        self.calls = 0;
    }

    fn name(&self) -> &str {
        "stay"
    }
}

fn setup(sheep: Vec<Vec2>, max_steps: u64) -> Setup {
    Setup {
        params: ModelParams::default(), // r_s = 65, stop rule within 3 r_a = 6, δ = 1
        sheep,
        dogs: vec![Vec2::ZERO],
        obstacles: Vec::new(),
        field: Field::Open,
        goal: Goal {
            region: Circle::new(Vec2::new(-500.0, 0.0), 1.0),
            criterion: SuccessCriterion::AllSheep,
            max_steps,
        },
    }
}

#[test]
fn sheep_within_reach_are_counted_per_step_under_the_dogs_mode() {
    // Sheep at 10, 30 (within r_s = 65), 100 and 200 (beyond): a sheep moves at most δ = 1 per
    // step, so over 3 steps the first two stay within reach and the others beyond it.
    let sheep = [10.0, 30.0, 100.0, 200.0]
        .map(|x| Vec2::new(x, 0.0))
        .to_vec();
    let mut sim = Simulation::new(setup(sheep, 3), 1).unwrap();
    let out = sim.run(&mut Stay { calls: 0 }, &mut NoRecorder);
    assert_eq!(out.steps, 3);
    let want = ModeCounts {
        following_path: 2,
        driving: 4,
        ..ModeCounts::default()
    };
    assert_eq!(out.disturbed, want);
    assert_eq!(out.disturbed.total(), 6);
    assert_eq!(out.modes.following_path + out.modes.driving, 3);

    // A sheep at 4 holds the dog (stop rule, < 6) for both steps of a 2-step run: its sheep-steps
    // count under `stopped` too. Sheep at 4 and 40 within reach, 70 beyond.
    let sheep = [4.0, 40.0, 70.0].map(|x| Vec2::new(0.0, x)).to_vec();
    let mut sim = Simulation::new(setup(sheep, 2), 1).unwrap();
    let out = sim.run(&mut Stay { calls: 0 }, &mut NoRecorder);
    let want = ModeCounts {
        following_path: 2,
        driving: 2,
        stopped: 4,
        ..ModeCounts::default()
    };
    assert_eq!(out.disturbed, want);
    assert_eq!(out.modes.stopped, 2);
}

#[test]
fn the_count_is_strict_at_r_s_and_follows_the_model_parameter() {
    // Exactly at r_s: not within reach (the model's test is strict); just inside: counted.
    let mut s = setup(vec![Vec2::new(65.0, 0.0), Vec2::new(0.0, 64.5)], 1);
    s.params.graze_probability = 0.0;
    let out = Simulation::new(s.clone(), 1)
        .unwrap()
        .run(&mut Stay { calls: 0 }, &mut NoRecorder);
    assert_eq!(out.disturbed.following_path, 1);
    // A shorter r_s reaches neither.
    s.params.sheep_dog_range = 30.0;
    let out = Simulation::new(s, 1)
        .unwrap()
        .run(&mut Stay { calls: 0 }, &mut NoRecorder);
    assert_eq!(out.disturbed.total(), 0);
}
