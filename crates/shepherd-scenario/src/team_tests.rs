//! Teams in scenario files: `[[dogs]]`, `[dog]` + `[team] size`, the errors, the round trip.

use crate::tests::GOOD;
use crate::*;
use shepherd_flock::{DogPush, Vec2};
use shepherd_team::{PinnedRole, StrategyKind};

fn team_file(dogs: usize) -> String {
    let mut text = GOOD.replace("[dog]\nstart = [150.0, 150.0]\n", "");
    text.push_str("\n[team]\nstrategy = \"matching_arc\"\nhysteresis_steps = 4\n");
    for k in 0..dogs {
        let y = 100.0 + k as f64;
        text.push_str(&format!("\n[[dogs]]\nstart = [190.0, {y:.1}]\n"));
    }
    text
}

#[test]
fn dogs_list_reads_every_dog_and_round_trips_up_to_64() {
    for m in [1, 2, 64] {
        let s = Scenario::from_toml_str(&team_file(m), "t.toml").expect("valid");
        let team = s.team.as_ref().expect("a team");
        assert_eq!((team.size(), s.dog_count()), (m, m));
        assert_eq!(team.config.strategy, StrategyKind::MatchingArc);
        assert_eq!(team.config.hysteresis_steps, 4);
        let starts = s.dog_starts_for(&[]);
        assert_eq!(starts[m - 1], Vec2::new(190.0, 100.0 + (m - 1) as f64));
        assert_eq!(s.dog_start, Vec2::new(190.0, 100.0));
        let back = Scenario::from_toml_str(&s.to_toml_string(), "back.toml").expect("reads");
        assert_eq!(back, s);
    }
}

#[test]
fn per_dog_speed_sensing_and_role_are_read_and_written() {
    let text = team_file(2).replace(
        "start = [190.0, 101.0]\n",
        "start = [190.0, 101.0]\nspeed = 2.5\nsensing_radius = 80.0\nrole = \"drive\"\n",
    );
    let s = Scenario::from_toml_str(&text, "t.toml").expect("valid");
    let d = s.team.as_ref().expect("team").config.dogs[1];
    assert_eq!(
        (d.speed, d.sensing_radius, d.role),
        (Some(2.5), Some(80.0), Some(PinnedRole::Drive))
    );
    assert_eq!(
        Scenario::from_toml_str(&s.to_toml_string(), "b.toml").expect("reads"),
        s
    );
}

#[test]
fn dog_and_dogs_together_is_one_error_at_the_dogs_line() {
    let text = team_file(2).replace("[team]", "[dog]\nstart = [150.0, 150.0]\n\n[team]");
    let e = Scenario::from_toml_str(&text, "both.toml").unwrap_err();
    assert_eq!(e.field(), "dogs");
    let line = text
        .lines()
        .position(|l| l == "[[dogs]]")
        .expect("a [[dogs]] line")
        + 1;
    assert_eq!(e.line(), Some(line));
    let msg = e.to_string();
    assert!(msg.starts_with(&format!("both.toml:{line}:")), "{msg}");
    assert!(
        msg.contains("either [dog] (one dog) or [[dogs]] (a team), not both"),
        "{msg}"
    );
    assert!(msg.contains("remove the [dog] table"), "{msg}");
}

#[test]
fn bad_team_values_name_their_field_and_line() {
    let text = team_file(2).replace(
        "start = [190.0, 101.0]\n",
        "start = [190.0, 101.0]\nspeed = -1.0\n",
    );
    let e = Scenario::from_toml_str(&text, "t.toml").unwrap_err();
    assert_eq!(e.field(), "dogs[1].speed");
    let line = text
        .lines()
        .position(|l| l == "speed = -1.0")
        .expect("line")
        + 1;
    assert_eq!(e.line(), Some(line));
    // A pinned role under a strategy without roles.
    let text = team_file(2).replace("matching_arc", "arc").replace(
        "start = [190.0, 101.0]\n",
        "start = [190.0, 101.0]\nrole = \"collect\"\n",
    );
    assert_eq!(
        Scenario::from_toml_str(&text, "t.toml")
            .unwrap_err()
            .field(),
        "dogs[1].role"
    );
    // A dog outside the field, an unknown strategy, a team of UNSWDST1 dogs, size with a list.
    let text = team_file(2).replace("[190.0, 101.0]", "[290.0, 101.0]");
    assert_eq!(
        Scenario::from_toml_str(&text, "t.toml")
            .unwrap_err()
            .field(),
        "dogs[1].start"
    );
    let text = team_file(2).replace("matching_arc", "telepathy");
    assert!(Scenario::from_toml_str(&text, "t.toml")
        .unwrap_err()
        .field()
        .starts_with("team"));
    // A reactive strategy under policy = "unswdst1", and strategy "unswdst1" under a
    // reactive policy: each names the key to change.
    let text = team_file(2).replace("policy = \"unswdst\"", "policy = \"unswdst1\"");
    let e = Scenario::from_toml_str(&text, "t.toml").unwrap_err();
    assert_eq!(e.field(), "team.strategy");
    assert!(e.to_string().contains("strategy \"unswdst1\""), "{e}");
    let text = team_file(2).replace("matching_arc", "unswdst1");
    let e = Scenario::from_toml_str(&text, "t.toml").unwrap_err();
    assert_eq!(e.field(), "policy");
    assert!(e.to_string().contains("policy = \"unswdst1\""), "{e}");
    let text = team_file(2).replace("hysteresis_steps = 4", "size = 3");
    assert_eq!(
        Scenario::from_toml_str(&text, "t.toml")
            .unwrap_err()
            .field(),
        "team.size"
    );
}

#[test]
fn dog_with_team_size_is_a_row_starting_at_the_dog() {
    let text = format!("{GOOD}\n[team]\nstrategy = \"roster\"\nsize = 3\nspacing = 5.0\n");
    let s = Scenario::from_toml_str(&text, "row.toml").expect("valid");
    let starts = s.dog_starts_for(&[]);
    assert_eq!(starts.len(), 3);
    assert_eq!(starts[0], Vec2::new(150.0, 150.0));
    // The goal (10, 10) is down-left of the dog: the row runs to its right, (−1, 1)/√2.
    let step = Vec2::new(-1.0, 1.0) / 2f64.sqrt() * 5.0;
    assert!((starts[2] - (starts[0] + 2.0 * step)).length() < 1e-9);
    assert_eq!(
        Scenario::from_toml_str(&s.to_toml_string(), "b.toml").expect("reads"),
        s
    );
    // The plain [dog] scenario has no team and one dog.
    let one = Scenario::from_toml_str(GOOD, "one.toml").expect("valid");
    assert_eq!((one.team.as_ref(), one.dog_count()), (None, 1));
    assert_eq!(one.dog_starts_for(&[]), [Vec2::new(150.0, 150.0)]);
    // with_team gives the same team as the file.
    let built = one.with_team(StrategyKind::Roster, 3);
    assert_eq!(built.dog_count(), 3);
    assert_eq!(built.dog_starts_for(&[])[1], starts[0] + step * 2.0);
}

#[test]
fn model_dog_push_is_read_checked_and_written_only_when_set() {
    let s = Scenario::from_toml_str(GOOD, "g.toml").expect("valid");
    assert_eq!(s.model.dog_push, None);
    assert!(!s.to_toml_string().contains("dog_push"));
    let text = GOOD.replace("[model]\n", "[model]\ndog_push = \"sum\"\n");
    let s = Scenario::from_toml_str(&text, "g.toml").expect("valid");
    assert_eq!(s.model.dog_push, Some(DogPush::Sum));
    assert_eq!(
        Scenario::from_toml_str(&s.to_toml_string(), "b.toml").expect("reads"),
        s
    );
    let text = GOOD.replace("[model]\n", "[model]\ndog_push = \"sideways\"\n");
    let e = Scenario::from_toml_str(&text, "g.toml").unwrap_err();
    assert_eq!(e.field(), "model.dog_push");
    assert!(
        e.to_string()
            .contains("use dog_push = \"normalised\" or dog_push = \"sum\""),
        "{e}"
    );
}

#[test]
fn a_team_under_policy_unswdst1_is_the_planners_team() {
    // Without a strategy, a team under policy = "unswdst1" gets strategy "unswdst1", reads
    // its [planner] section, and round-trips.
    let text = team_file(3)
        .replace("policy = \"unswdst\"", "policy = \"unswdst1\"")
        .replace("strategy = \"matching_arc\"\n", "")
        + "\n[planner]\ngenerations = 40\n";
    let s = Scenario::from_toml_str(&text, "t.toml").expect("valid");
    let team = s.team.as_ref().expect("a team");
    assert_eq!(team.config.strategy, StrategyKind::Unswdst1);
    assert_eq!(team.size(), 3);
    assert_eq!(s.planner.generations, 40);
    assert_eq!(
        Scenario::from_toml_str(&s.to_toml_string(), "b.toml").expect("reads"),
        s
    );
    // Written out, the strategy is explicit; given explicitly, the same scenario.
    let explicit = text.replace("[team]\n", "[team]\nstrategy = \"unswdst1\"\n");
    assert_eq!(
        Scenario::from_toml_str(&explicit, "t.toml").expect("valid"),
        s
    );
    // A planner setting out of range is still the planner's error.
    // The team's stage 1 can be switched off, and that round-trips too.
    let off = text.replace("[team]\n", "[team]\nstage1 = false\n");
    let s_off = Scenario::from_toml_str(&off, "t.toml").expect("valid");
    assert!(s.team.as_ref().expect("team").config.stage1);
    assert!(!s_off.team.as_ref().expect("team").config.stage1);
    assert_eq!(
        Scenario::from_toml_str(&s_off.to_toml_string(), "b.toml").expect("reads"),
        s_off
    );
    let bad = text.replace("generations = 40", "generations = 0");
    assert!(Scenario::from_toml_str(&bad, "t.toml")
        .unwrap_err()
        .field()
        .starts_with("planner"));
    // A single-dog UNSWDST1 scenario becomes a team with with_team.
    let one = Scenario::from_toml_str(
        &GOOD.replace("policy = \"unswdst\"", "policy = \"unswdst1\""),
        "one.toml",
    )
    .expect("valid");
    let built = one.with_team(StrategyKind::Unswdst1, 2);
    assert_eq!(built.validate(), Ok(()));
    assert_eq!(built.dog_count(), 2);
}
