//! A `base` axis: each cell's base scenario picked by name, with the other axes applied to it.

use shepherd_sweep::Sweep;
use std::path::Path;

fn err(text: &str) -> shepherd_sweep::SweepError {
    Sweep::from_toml_str(text, Path::new("bad.toml")).unwrap_err()
}

#[test]
fn a_base_axis_picks_each_cells_base_and_the_other_axes_apply_to_it() {
    let s = Sweep::from_toml_str(
        r#"
runs = 2
seed = 3
[axes]
base = ["table2-6-small", "authors/table2-13-large"]
"flock.n" = [20, 40]
"#,
        Path::new("b.toml"),
    )
    .unwrap();
    assert_eq!(s.axes(), ["base", "flock.n"]);
    assert_eq!((s.cells().len(), s.runs(), s.seed()), (4, 2, 3));
    let names: Vec<(&str, usize)> = s
        .cells()
        .iter()
        .map(|c| (c.scenario().name.as_str(), c.scenario().flock.n))
        .collect();
    assert_eq!(
        names,
        [
            ("table2-6-small", 20),
            ("table2-6-small", 40),
            ("authors-table2-13-large", 20),
            ("authors-table2-13-large", 40),
        ]
    );
    // The base's own settings come with it: the authors' model and its goal rule (round √40).
    let authors = s.cells()[3].scenario();
    assert_eq!(authors.model.kind, shepherd_flock::ModelKind::Authors);
    assert_eq!(authors.goal.radius.to_bits(), 6.0f64.to_bits());
    assert_eq!(authors.obstacles.len(), 13);
    assert_eq!(s.cells()[0].scenario().obstacles.len(), 6);
    assert_eq!(
        s.cells()[2].values()[0].as_str(),
        Some("authors/table2-13-large")
    );
}

#[test]
fn runs_and_seed_default_to_the_first_base_and_a_zipped_base_works() {
    let s = Sweep::from_toml_str(
        "[[zip]]\nbase = [\"table1\", \"table2-6-large\"]\n\"flock.n\" = [5, 20]\n",
        Path::new("z.toml"),
    )
    .unwrap();
    let t1 = shepherd_scenario::builtin::table1().unwrap();
    assert_eq!((s.runs(), s.seed()), (t1.runs, t1.seed));
    assert_eq!(s.cells().len(), 2);
    assert_eq!(s.cells()[1].scenario().name, "table2-6-large");
    assert_eq!(s.cells()[1].scenario().flock.n, 20);
}

#[test]
fn bad_base_axes_are_rejected_at_their_line() {
    let cases: &[(&str, usize, &str, &str)] = &[
        (
            "[axes]\n\"flock.n\" = [5]\nbase = [\"table1\", \"nope\"]\n",
            3,
            "base",
            "no built-in scenario `nope`",
        ),
        (
            "[axes]\nbase = [1]\n",
            2,
            "base",
            "a base must be a name",
        ),
        (
            "base = \"table1\"\n[axes]\nbase = [\"table1\"]\n",
            3,
            "base",
            "is an axis and a key of the file",
        ),
        ("runs = 3\n", 1, "", "missing key `base`"),
        (
            "[axes]\nbase = [\"table1\", \"table2-6-small\"]\n\"flock.spawn_max\" = [[220.0, 220.0]]\n",
            3,
            "flock.spawn_max",
            "cell 1",
        ),
    ];
    for (text, line, field, message) in cases {
        let e = err(text);
        let shown = e.to_string();
        assert_eq!(
            (e.line(), e.field()),
            (Some(*line), *field),
            "{text}: {shown}"
        );
        assert!(shown.contains(message), "{text}: {shown}");
        assert!(!shown.contains('\n'), "{shown}");
    }
}
