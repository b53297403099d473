//! `[flock] spawn`: the patterns, their defaults, their round trip and their rejections.

use shepherd_flock::Vec2;
use shepherd_scenario::{
    builtin, Scenario, SpawnPattern, DEFAULT_CLUSTERS, DEFAULT_CLUSTER_RADIUS,
};

/// Table 2's "6 small" file with `extra` lines added to its `[flock]` section.
fn with_flock_keys(extra: &str) -> String {
    let text = builtin::BUILTIN_CONFIGS
        .iter()
        .find(|(n, _)| *n == "table2-6-small.toml")
        .unwrap()
        .1;
    text.replace(
        "spawn_max = [100.0, 100.0]\n",
        &format!("spawn_max = [100.0, 100.0]\n{extra}"),
    )
}

fn read(extra: &str) -> Result<Scenario, shepherd_scenario::ScenarioError> {
    Scenario::from_toml_str(&with_flock_keys(extra), "s.toml")
}

#[test]
fn the_default_is_uniform_and_writes_no_spawn_key() {
    let s = builtin::table2("6 small").unwrap();
    assert_eq!(s.flock.spawn, SpawnPattern::Uniform);
    assert!(!s.to_toml_string().contains("spawn ="));
    assert_eq!(read("spawn = \"uniform\"\n").unwrap(), s);
}

#[test]
fn patterns_take_their_defaults_and_round_trip() {
    let cases = [
        (
            "spawn = \"clusters\"\n",
            SpawnPattern::Clusters {
                count: DEFAULT_CLUSTERS,
                radius: DEFAULT_CLUSTER_RADIUS,
            },
        ),
        (
            "spawn = \"clusters\"\nclusters = 3\ncluster_radius = 12.5\n",
            SpawnPattern::Clusters {
                count: 3,
                radius: 12.5,
            },
        ),
        ("spawn = \"field\"\n", SpawnPattern::Field),
        (
            "spawn = \"line\"\n",
            SpawnPattern::Line {
                from: Vec2::new(60.0, 100.0),
                to: Vec2::new(100.0, 60.0),
                jitter: 0.0,
            },
        ),
        (
            "spawn = \"line\"\nline_from = [20.0, 180.0]\nline_to = [180.0, 150.0]\nline_jitter = 3.0\n",
            SpawnPattern::Line {
                from: Vec2::new(20.0, 180.0),
                to: Vec2::new(180.0, 150.0),
                jitter: 3.0,
            },
        ),
    ];
    for (keys, want) in cases {
        let s = read(keys).unwrap_or_else(|e| panic!("{keys}: {e}"));
        assert_eq!(s.flock.spawn, want, "{keys}");
        let back = Scenario::from_toml_str(&s.to_toml_string(), "back.toml").unwrap();
        assert_eq!(back, s, "{keys}");
    }
}

#[test]
fn bad_pattern_keys_are_rejected_at_their_line() {
    // The [flock] section's `spawn_max` line; the extra keys follow it.
    let base = with_flock_keys("");
    let at = 1 + base
        .lines()
        .position(|l| l.starts_with("spawn_max"))
        .unwrap();
    let cases: &[(&str, usize, &str, &str)] = &[
        (
            "clusters = 3\n",
            1,
            "flock.clusters",
            "`clusters` is read only by spawn = \"clusters\"",
        ),
        (
            "spawn = \"field\"\nline_to = [1.0, 1.0]\n",
            2,
            "flock.line_to",
            "read only by spawn = \"line\"",
        ),
        ("spawn = \"ring\"\n", 1, "flock.spawn", "ring"),
        ("clustrs = 3\n", 1, "flock.clustrs", "clustrs"),
        (
            "spawn = \"clusters\"\nclusters = 0\n",
            2,
            "flock.clusters",
            "must be in 1..=",
        ),
        (
            "spawn = \"clusters\"\ncluster_radius = -1.0\n",
            2,
            "flock.cluster_radius",
            "must be positive",
        ),
        (
            "spawn = \"line\"\nline_to = [250.0, 0.0]\n",
            2,
            "flock.line_to",
            "is not a point of the field",
        ),
        // Through obstacle 3, centre (80, 119), radius 5.
        (
            "spawn = \"line\"\nline_from = [80.0, 110.0]\nline_to = [80.0, 130.0]\n",
            2,
            "flock.line_from",
            "inside obstacles[3]",
        ),
        (
            "spawn = \"line\"\nline_jitter = -2.0\n",
            2,
            "flock.line_jitter",
            "must be in 0..=",
        ),
    ];
    for (keys, offset, field, message) in cases {
        let e = read(keys).unwrap_err();
        let shown = e.to_string();
        assert_eq!(e.field(), *field, "{keys}: {shown}");
        assert_eq!(e.line(), Some(at + offset), "{keys}: {shown}");
        assert!(shown.contains(message), "{keys}: {shown}");
        assert!(!shown.contains('\n'), "{shown}");
    }
}

#[test]
fn the_extent_holds_every_place_a_pattern_can_put_a_sheep() {
    let s = read("spawn = \"clusters\"\ncluster_radius = 10.0\n").unwrap();
    assert_eq!(
        s.flock.spawn_extent(&s.field),
        (Vec2::splat(50.0), Vec2::splat(110.0))
    );
    let s = read("spawn = \"field\"\n").unwrap();
    assert_eq!(
        s.flock.spawn_extent(&s.field),
        (Vec2::ZERO, Vec2::splat(200.0))
    );
    let s = read(
        "spawn = \"line\"\nline_from = [30.0, 120.0]\nline_to = [60.0, 190.0]\nline_jitter = 2.0\n",
    )
    .unwrap();
    assert_eq!(
        s.flock.spawn_extent(&s.field),
        (Vec2::new(28.0, 118.0), Vec2::new(62.0, 192.0))
    );
}
