//! Scenario files as an adversarial user writes them (the hardening issue's cases): each gets a
//! one-line error naming the file, the line and the field, or the documented behaviour.

use shepherd_scenario::{Scenario, ScenarioError, MAX_FILE_BYTES};

const GOOD: &str = r#"
name = "t"
runs = 3
seed = 5
policy = "unswdst1"

[field]
kind = "open"
min = [0.0, 0.0]
max = [200.0, 200.0]

[goal]
center = [10.0, 10.0]
radius = 15.0

[flock]
n = 10
spawn_min = [60.0, 60.0]
spawn_max = [100.0, 100.0]

[dog]
start = [150.0, 150.0]

[[obstacles]]
center = [40.0, 40.0]
radius = 5.0

[planner]
population = 20
generations = 40
"#;

fn err(text: &str) -> ScenarioError {
    Scenario::from_toml_str(text, "x.toml").unwrap_err()
}

/// The 1-based line of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    1 + text[..text.find(needle).unwrap()].matches('\n').count()
}

#[test]
fn the_good_file_parses() {
    Scenario::from_toml_str(GOOD, "x.toml").unwrap();
}

#[test]
fn a_point_must_have_exactly_two_numbers() {
    for bad in ["[1.0, 2.0, 3.0]", "[90, 90, \"x\", true]", "[1.0]", "[]"] {
        let text = GOOD.replace("center = [10.0, 10.0]", &format!("center = {bad}"));
        let e = err(&text);
        assert_eq!(e.field(), "goal.center", "{bad}: {e}");
        assert_eq!(e.line(), Some(line_of(&text, "center = ")), "{bad}: {e}");
        assert!(e.to_string().starts_with("x.toml:"), "{e}");
    }
    let e = err(&GOOD.replace("center = [10.0, 10.0]", "center = [1.0, 2.0, 3.0]"));
    assert!(e.message().contains("exactly two numbers, got 3"), "{e}");
    // Integers are numbers.
    Scenario::from_toml_str(
        &GOOD.replace("center = [10.0, 10.0]", "center = [10, 10]"),
        "x",
    )
    .unwrap();
}

#[test]
fn long_values_are_not_echoed_in_full() {
    let long = "y".repeat(100_000);
    let e = err(&GOOD.replace("kind = \"open\"", &format!("kind = \"{long}\"")));
    let shown = e.to_string();
    assert!(shown.len() < 1_000, "{} characters", shown.len());
    assert!(
        shown.contains("field.kind") || shown.contains("field"),
        "{shown}"
    );
    // A long unknown key too.
    let e = err(&GOOD.replace(
        "radius = 15.0",
        &format!("radius = 15.0\n{} = 1", "k".repeat(5000)),
    ));
    assert!(e.to_string().len() < 1_000);
}

#[test]
fn planner_errors_name_the_keys_line() {
    let text = GOOD.replace("generations = 40", "generations = 40\npopulatoin = 5");
    let e = err(&text);
    assert_eq!(e.field(), "planner.populatoin", "{e}");
    assert_eq!(e.line(), Some(line_of(&text, "populatoin")), "{e}");
    let text = GOOD.replace("generations = 40", "generations = \"many\"");
    let e = err(&text);
    assert_eq!(e.field(), "planner.generations", "{e}");
    assert_eq!(
        e.line(),
        Some(line_of(&text, "generations = \"many\"")),
        "{e}"
    );
    // A value rejected by validation is reported at its line too.
    let text = GOOD.replace("population = 20", "population = 0");
    let e = err(&text);
    assert_eq!(e.field(), "planner.population", "{e}");
    assert_eq!(e.line(), Some(line_of(&text, "population = 0")), "{e}");
}

#[test]
fn unbounded_values_are_rejected_at_their_line() {
    let cases = [
        ("runs = 3", "runs = 1000000000000", "runs"),
        (
            "radius = 15.0",
            "radius = 15.0\nmax_steps = 100000000000",
            "goal.max_steps",
        ),
        ("max = [200.0, 200.0]", "max = [1e300, 200.0]", "field.max"),
        ("radius = 5.0", "radius = 1e300", "obstacles[0].radius"),
        (
            "[planner]",
            "[model]\nsheep_step = 1.79e308\n\n[planner]",
            "model.sheep_step",
        ),
        (
            "[planner]",
            "[model]\ndog_step = 1e300\n\n[planner]",
            "model.dog_step",
        ),
    ];
    for (from, to, field) in cases {
        let e = err(&GOOD.replace(from, to));
        assert_eq!(e.field(), field, "{to}: {e}");
        assert!(e.line().is_some(), "{to}: {e}");
    }
    // 1,001 obstacles.
    let mut text = GOOD.to_string();
    for i in 0..1001 {
        text.push_str(&format!(
            "\n[[obstacles]]\ncenter = [{}.0, 190.0]\nradius = 0.1\n",
            i % 190
        ));
    }
    // (The [[obstacles]] after [planner] is a new table: valid TOML.)
    let e = err(&text);
    assert_eq!(e.field(), "obstacles", "{e}");
}

#[test]
fn a_spawn_region_almost_covered_by_an_obstacle_is_rejected_by_validate() {
    // The spawn square [60, 100]² has half-diagonal 28.28: a disc of radius 28.2 at its centre
    // leaves only slivers at the corners (well under 1 %).
    let text = GOOD.replace(
        "center = [40.0, 40.0]\nradius = 5.0",
        "center = [80.0, 80.0]\nradius = 28.2",
    );
    let e = err(&text);
    assert_eq!(e.field(), "obstacles[0].center", "{e}");
    assert!(e.message().contains("% of the spawn region"), "{e}");
    assert_eq!(
        e.line(),
        Some(line_of(&text, "center = [80.0, 80.0]")),
        "{e}"
    );
    // A disc leaving a quarter free is fine.
    let text = GOOD.replace(
        "center = [40.0, 40.0]\nradius = 5.0",
        "center = [80.0, 80.0]\nradius = 20.0",
    );
    Scenario::from_toml_str(&text, "x.toml").unwrap();
}

#[test]
fn files_that_are_not_scenario_files() {
    let dir = std::env::temp_dir().join(format!("shepherd-hardening-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A directory and a character device are refused before reading.
    let e = Scenario::load(&dir).unwrap_err();
    assert!(
        e.is_io() && e.message().contains("not a regular file"),
        "{e}"
    );
    if std::path::Path::new("/dev/zero").exists() {
        let e = Scenario::load(std::path::Path::new("/dev/zero")).unwrap_err();
        assert!(e.message().contains("not a regular file"), "{e}");
    }
    // Too large.
    let big = dir.join("big.toml");
    std::fs::write(&big, vec![b'#'; MAX_FILE_BYTES as usize + 1]).unwrap();
    let e = Scenario::load(&big).unwrap_err();
    assert!(e.message().contains("bytes"), "{e}");
    // Invalid UTF-8 on line 3, at byte 14.
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, b"a = 1\nb = 2\nc = \"\xff\"\n").unwrap();
    let e = Scenario::load(&bad).unwrap_err();
    assert_eq!(e.line(), Some(3), "{e}");
    assert!(e.message().contains("invalid UTF-8 at byte 17"), "{e}");
    assert!(!e.hint().contains("path"), "{e}");
    // A NUL byte: a message that says so, not an empty one.
    let nul = dir.join("nul.toml");
    std::fs::write(&nul, format!("{}\0\n", GOOD)).unwrap();
    let e = Scenario::load(&nul).unwrap_err();
    assert!(!e.message().is_empty(), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_nested_model_value_round_trips() {
    // Found by the fuzz test: `neighbours = { count = 5 }` was written back as a
    // `[model.neighbours]` sub-table that the reader rejected.
    let text = GOOD.replace(
        "[planner]",
        "[model]\nneighbours = { count = 5 }\n\n[planner]",
    );
    let s = Scenario::from_toml_str(&text, "x.toml").unwrap();
    let back = Scenario::from_toml_str(&s.to_toml_string(), "x.toml").unwrap();
    assert_eq!(back, s);
}
