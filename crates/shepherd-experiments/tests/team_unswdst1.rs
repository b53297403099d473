//! The paper's planner for a team (issue 13 §3) on the Table 2 layouts, through the runner:
//! a scenario file with `[team] strategy = "unswdst1"` runs with `M = 2` and `4` dogs, finishes
//! without NaN, and records every dog's role and target.

use shepherd_experiments::{make_policy, run_one, PolicyKind, Scenario};
use shepherd_flock::{DogRole, HerdingPolicy, Trajectory};
use shepherd_team::StrategyKind;
use std::path::Path;

fn layout(name: &str) -> Scenario {
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../configs"));
    Scenario::load(&root.join(format!("{name}.toml"))).expect("a layout")
}

#[test]
fn teams_of_two_and_four_herd_a_table2_flock_past_the_obstacles() {
    for (name, m) in [("table2-6-small", 2), ("table2-13-large", 4)] {
        let s = layout(name).with_team(StrategyKind::Unswdst1, m);
        assert_eq!(s.policy, PolicyKind::Unswdst1);
        s.validate().expect("valid");
        let mut policy = make_policy(&s).expect("a team");
        assert_eq!(policy.name(), "unswdst1");
        let mut traj = Trajectory::default();
        let r = run_one(&s, 0, &mut traj).expect("runs");
        assert!(r.outcome.success, "{name}, M = {m}: {:?}", r.outcome);
        assert_eq!(r.outcome.diverged, None);
        for f in &traj.frames {
            assert!(f.sheep.iter().chain(&f.dogs).all(|p| p.is_finite()));
        }
        for f in &traj.frames[1..] {
            assert_eq!(f.dog_records.len(), m);
            assert!(f
                .dog_records
                .iter()
                .all(|r| r.role != DogRole::Idle && r.target.is_some_and(|t| t.is_finite())));
        }
        // Drivers in every step; the planner's counters reach the outcome.
        assert!(traj.frames[1..]
            .iter()
            .all(|f| f.dog_records.iter().any(|r| r.role == DogRole::Drive)));
        assert!(r.outcome.plans.stage2_plans > 0, "{:?}", r.outcome.plans);
        policy.reset();
    }
}

#[test]
fn a_team_of_one_runs_as_the_single_dog_unswdst1() {
    let single = layout("table2-6-large");
    let team = single.with_team(StrategyKind::Unswdst1, 1);
    let (mut a, mut b) = (Trajectory::default(), Trajectory::default());
    let ra = run_one(&single, 3, &mut a).expect("runs");
    let rb = run_one(&team, 3, &mut b).expect("runs");
    assert_eq!(ra.outcome, rb.outcome);
    assert_eq!(a.frames.len(), b.frames.len());
    for (fa, fb) in a.frames.iter().zip(&b.frames) {
        assert_eq!(
            (fa.sheep.as_slice(), fa.dogs.as_slice()),
            (fb.sheep.as_slice(), fb.dogs.as_slice())
        );
    }
}
