//! Fuzz test (hardening issue): a seeded mutation generator over the real `configs/*.toml`
//! files. Every mutated file is fed to the parser (`Scenario::from_toml_str`, or
//! `Scenario::load` for bytes that are not UTF-8) and, if accepted, run in-process once with a
//! small step cap. Asserted for every file:
//!
//! * no panic (parsing, validating, serialising, running, drawing);
//! * a rejection is one line that starts with the file's name, and names a line (within the
//!   file) and a field, except the documented file-level errors that have no field (see
//!   [`field_is_optional`]);
//! * an accepted file serialises (`to_toml_string`) to text that parses back to an equal
//!   scenario, and its run starts, takes at most [`RUN_LIMIT`] of wall time, does not diverge,
//!   and has no non-finite number in its outcome, its trajectory CSV or its SVG figures.
//!
//! Reproducible: the cases are fixed by `SHEPHERD_FUZZ_SEED` (default [`DEFAULT_SEED`]) and
//! their count by `SHEPHERD_FUZZ_CASES` (default [`DEFAULT_CASES`]); `SHEPHERD_FUZZ_CASE=k`
//! runs only case `k` and prints its file; `SHEPHERD_FUZZ_FILE=path` checks that file alone;
//! `SHEPHERD_FUZZ_VERBOSE=1` prints every rejection allowed to name no field. A failure prints
//! each finding's case number, the file it was made from and a line-minimised input.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use shepherd_experiments::{
    run_with_seed, scenario_svg, trajectory_csv, trajectory_svg, PolicyKind, Scenario,
    ScenarioError,
};
use shepherd_flock::Trajectory;
use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Files per test run unless `SHEPHERD_FUZZ_CASES` says otherwise.
const DEFAULT_CASES: u64 = 5_000;
/// The base seed of the generator unless `SHEPHERD_FUZZ_SEED` says otherwise.
const DEFAULT_SEED: u64 = 0x5EED_F022_2024;
/// The step cap every accepted file is run with (a smaller cap in the file is kept).
const STEP_CAP: u64 = 50;
/// Flocks larger than this are cut to it before the run (the parse is what is tested).
const MAX_RUN_SHEEP: usize = 200;
/// UNSWDST1's DE budget is cut to this population and generation count before the run.
const MAX_RUN_POPULATION: usize = 30;
const MAX_RUN_GENERATIONS: usize = 20;
const MAX_RUN_RESTARTS: usize = 2;
/// The most wall time one run may take (the 2 s, at a step cap of [`STEP_CAP`]).
const RUN_LIMIT: Duration = Duration::from_secs(2);

// ---- Known library defects -------------------------------------------------------------------
//
// Each switch below covers one narrow class of input on which the library, when this test was
// written, broke a rule the hardening issue sets. With its switch off, such a case is still
// found, counted and printed (tagged "[known defect, switch … is off]") but does not fail the
// test; every other case of the same rule does. Turn a switch on once the library is fixed.

/// More than `MAX_OBSTACLES` obstacles: the error names the field `obstacles` but no line
/// (`lookup_span` has no span for `obstacles` itself, only for `obstacles[i]`).
const REQUIRE_LINE_FOR_OBSTACLE_COUNT: bool = true;
/// A duplicate top-level key (`seed = 1` twice): a line but no field, though the key applies.
const REQUIRE_FIELD_FOR_DUPLICATE_KEY: bool = true;
/// An `obstacles = [` array left open (the next line is `key = ...`): a line, no field.
const REQUIRE_FIELD_FOR_UNCLOSED_ARRAY: bool = true;
/// A control character between a key and its `=` (`description \u{b}= "..."`: "expected `.`,
/// `=`"), or U+0085 before a key (`\u{85}name = "x"`: "invalid key"): a line but no field,
/// though the key is on that line.
const REQUIRE_FIELD_FOR_BAD_KEY_SYNTAX: bool = true;
/// A dotted or quoted key at the top level (`name.x = "a"`, `start.x = [0.0, 0.0]`,
/// `"radius" = 10`): a line but no field, though the key is on that line.
const REQUIRE_FIELD_FOR_DOTTED_OR_QUOTED_KEY: bool = true;
/// A control character in a table header (`[f\rlock]`): the field echoes it raw
/// (`f\rlock: invalid table header`), so the message is not one line.
const REQUIRE_ONE_LINE_FOR_CONTROL_CHARS_IN_HEADERS: bool = true;
/// A top-level key or table missing (an empty file, no `policy = `): "missing key `policy`"
/// at line 1 with no field, though the missing key is the field.
const REQUIRE_FIELD_FOR_MISSING_TOP_LEVEL_KEY: bool = true;
/// A multi-line string as a `[model]` value (`kind = """a\nb"""`, `neighbours = """a\nb"""`):
/// the error echoes it with its newlines, so the message is not one line.
const REQUIRE_ONE_LINE_FOR_MODEL_VALUES: bool = true;
/// `[model] neighbours = { count = 5 }` is accepted, but `to_toml_string` writes it as a
/// `[model.neighbours]` table, which `from_toml_str` rejects ("expected a borrowed string").
const REQUIRE_NEIGHBOURS_ROUND_TRIP: bool = true;
/// With `[dog] offset_from_flock`, `validate` checks only the nominal start
/// (`spawn_max + offset`) against the obstacles; the real start (largest sheep coordinates +
/// offset) can lie inside one, and the accepted file's run fails to start.
const REQUIRE_RUN_STARTS_WITH_DOG_OFFSET: bool = true;

/// The finding `$what`, tagged as a known defect (not failing the test) while `$flag` is off.
macro_rules! known {
    ($flag:ident, $what:literal) => {
        if $flag {
            $what
        } else {
            concat!(
                $what,
                " [known defect, switch ",
                stringify!($flag),
                " is off]"
            )
        }
    };
}

/// What one file is made from.
struct Config {
    name: String,
    text: String,
    scenario: Scenario,
}

/// The real scenario files: `configs/*.toml` and `configs/authors/*.toml`, sorted.
fn configs() -> Vec<Config> {
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../configs"));
    let mut paths: Vec<PathBuf> = Vec::new();
    for dir in [root.to_path_buf(), root.join("authors")] {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let p = entry.unwrap().path();
            if p.extension().is_some_and(|e| e == "toml") {
                paths.push(p);
            }
        }
    }
    paths.sort();
    assert!(paths.len() >= 8, "expected the paper's configs in {root:?}");
    paths
        .into_iter()
        .map(|p| {
            let name = p
                .strip_prefix(root)
                .unwrap()
                .display()
                .to_string()
                .replace('/', "-");
            let text = std::fs::read_to_string(&p).unwrap();
            let scenario = Scenario::from_toml_str(&text, &name)
                .unwrap_or_else(|e| panic!("the unmutated config must parse: {e}"));
            Config {
                name,
                text,
                scenario,
            }
        })
        .collect()
}

// ---- The generator ---------------------------------------------------------------------------

/// Extreme or odd values a number is replaced with.
const ODD_NUMBERS: &[&str] = &[
    "0",
    "-0",
    "-0.0",
    "-1",
    "1",
    "2",
    "1e-9",
    "5e-324",
    "1e308",
    "-1e308",
    "1.79e308",
    "1.7976931348623157e308",
    "nan",
    "+nan",
    "-nan",
    "inf",
    "+inf",
    "-inf",
    "9223372036854775807",
    "-9223372036854775808",
    "9223372036854775808",
    "18446744073709551616",
    "340282366920938463463374607431768211456",
    "1000001",
    "1e6",
    "1000000.5",
    "-1000001",
    "1000000000",
    "10001",
    "10000",
    "100001",
    "4294967296",
    "0x10",
    "0o17",
    "0b101",
    "1_000",
    "3.",
    ".5",
    "1e",
    "007",
    "1e400",
    "-1e-400",
];

/// Values of another type a value is replaced with.
const OTHER_TYPES: &[&str] = &[
    "\"text\"",
    "\"\"",
    "\"nan\"",
    "\"round_sqrt_n\"",
    "'literal'",
    "\"\"\"multi\nline\"\"\"",
    "true",
    "false",
    "[1.0, 2.0]",
    "[]",
    "[[1, 2], [3, 4]]",
    "{ x = 1 }",
    "{}",
    "1979-05-27T07:32:00Z",
    "07:32:00",
    "1979-05-27",
    "[\"a\", 1]",
];

/// Keys of the format, used to misplace a key into another table.
const KEYS: &[&str] = &[
    "name",
    "description",
    "runs",
    "seed",
    "policy",
    "kind",
    "min",
    "max",
    "center",
    "radius",
    "criterion",
    "max_steps",
    "n",
    "spawn_min",
    "spawn_max",
    "start",
    "offset_from_flock",
    "obstacles",
    "population",
    "sheep_step",
];

/// `[planner]` keys with values, most of them out of range or of the wrong type.
const PLANNER_ENTRIES: &[(&str, &[&str])] = &[
    (
        "population",
        &["0", "3", "4", "30", "10001", "-1", "\"x\"", "1e3", "1.5"],
    ),
    ("generations", &["0", "1", "100001", "-5", "nan"]),
    ("waypoints", &["0", "1", "3", "65", "1000000"]),
    ("samples", &["0", "1", "2", "513", "64"]),
    ("stage1_restarts", &["0", "1", "2", "1000000"]),
    ("initial_paths", &["\"bogus\"", "\"uniform\"", "1"]),
    ("safety_radius", &["0", "-1", "1e7", "nan", "65.0", "inf"]),
    ("driving_margin", &["-1", "1e7", "0", "nan"]),
    ("rotation_step_deg", &["0.05", "181", "10", "0"]),
    ("max_rotation_deg", &["-1", "181", "0", "90"]),
    ("obstacle_clearance", &["-1", "0", "1e308"]),
    ("arrival_tolerance", &["0", "1e-9", "-inf"]),
    ("path_slack", &["-0.5", "1e9", "0"]),
    ("off_path_distance", &["0", "1e6", "1000001"]),
    ("stage1_replan_interval", &["0", "1", "1000001", "-1"]),
    ("stage1_search_margin", &["-1", "0", "1e6"]),
    ("stage1_after_collecting", &["true", "\"yes\"", "1"]),
    ("stage1_exit_angle_deg", &["-1", "181", "45"]),
    (
        "stage1_pace",
        &[
            "\"bogus\"",
            "\"one_sample_per_step\"",
            "\"dog_step\"",
            "\"\"\"one\nline\"\"\"",
        ],
    ),
    (
        "stage1_aim",
        &["\"goal\"", "\"flock_path\"", "\"sideways\"", "0"],
    ),
    ("cap_flock_radius", &["false", "0"]),
    ("flock_radius_pad", &["-1", "1e6", "2"]),
    ("lookahead_extra", &["-1", "nan", "5"]),
    ("stray_min", &["-1", "1e7", "0"]),
    ("stage2_replan_interval", &["0", "1", "1000001"]),
    ("stage2_go_around", &["false", "\"no\""]),
    ("stage2_shrink_replan", &["1.0", "-0.1", "0.5", "0.99"]),
    ("stage2_collect_factor", &["0.5", "1e7", "2", "1"]),
    ("stage1_exact_fallback", &["0.5", "1e7", "1.2", "nan"]),
    ("populaton", &["30"]),
    ("kind", &["\"de\""]),
];

/// `[model]` keys with values, most of them out of range or of the wrong type.
const MODEL_ENTRIES: &[(&str, &[&str])] = &[
    (
        "kind",
        &[
            "\"authors\"",
            "\"strombom\"",
            "\"vicsek\"",
            "1",
            "\"\"\"multi\nline\"\"\"",
        ],
    ),
    ("sheep_dog_range", &["0", "-1", "1e308", "1000001", "65"]),
    ("sheep_sheep_range", &["0", "nan", "0.4"]),
    ("sheep_repulsion_weight", &["-1", "1e308", "2"]),
    ("attraction_weight", &["-0.0", "1e12", "1.05"]),
    ("dog_repulsion_weight", &["inf", "1"]),
    ("inertia_weight", &["-inf", "0", "0.5", "1e300"]),
    ("sheep_noise_weight", &["-0.3", "0"]),
    ("dog_noise_weight", &["1e9", "0.3"]),
    ("sheep_step", &["0", "1e6", "1000001", "1"]),
    ("dog_step", &["0", "1e-9", "1.5", "1e308"]),
    ("dog_stop_factor", &["-1", "0", "3"]),
    ("obstacle_range", &["0", "1e6", "5"]),
    ("obstacle_sheep_weight", &["-3", "3"]),
    ("obstacle_dog_weight", &["nan", "2"]),
    ("graze_probability", &["1.5", "-0.1", "0", "1"]),
    (
        "neighbours",
        &[
            "\"bogus\"",
            "\"all_others\"",
            "{ count = 5 }",
            "{ fraction = 2.0 }",
            "7",
            "'''a\nb'''",
        ],
    ),
    ("cohesion_range", &["0", "30", "-1"]),
    ("point_offset", &["1", "-1", "nan"]),
    (
        "initial_velocity",
        &["[0.5, 1.0]", "[1.0]", "\"x\"", "[nan, 1]", "[2, 1]"],
    ),
    ("sheep_speed", &["1"]),
];

/// The line spans (`start..end`, end after the `\n`) of `text`.
fn line_spans(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for l in text.split_inclusive('\n') {
        out.push((start, start + l.len()));
        start += l.len();
    }
    out
}

/// The part of a line before its comment (naive: the configs have no `#` in strings).
fn code_part(line: &str) -> &str {
    line.split('#').next().unwrap_or("")
}

/// Byte ranges of the numbers in `text` (outside comments).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (ls, le) in line_spans(text) {
        let code = code_part(&text[ls..le]);
        let b = code.as_bytes();
        let mut i = 0;
        while i < b.len() {
            let starts = b[i].is_ascii_digit()
                || (matches!(b[i], b'-' | b'+') && b.get(i + 1).is_some_and(u8::is_ascii_digit));
            let prev_ok = i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
            if starts && prev_ok {
                let mut j = i + 1;
                while j < b.len()
                    && (b[j].is_ascii_alphanumeric() || matches!(b[j], b'.' | b'_' | b'+' | b'-'))
                {
                    j += 1;
                }
                out.push((ls + i, ls + j));
                i = j;
            } else {
                i += 1;
            }
        }
    }
    out
}

/// `key = value` lines: (key range, value range) as byte ranges of `text`.
fn entries(text: &str) -> Vec<((usize, usize), (usize, usize))> {
    let mut out = Vec::new();
    for (ls, le) in line_spans(text) {
        let line = &text[ls..le];
        let code = code_part(line).trim_end();
        let indent = code.len() - code.trim_start().len();
        let rest = &code[indent..];
        let klen = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '-'))
            .unwrap_or(rest.len());
        if klen == 0 {
            continue;
        }
        let after = &rest[klen..];
        let Some(eq) = after.find('=') else { continue };
        if !after[..eq].trim().is_empty() {
            continue;
        }
        let vstart = klen + eq + 1;
        let value = &rest[vstart..];
        let vs = vstart + (value.len() - value.trim_start().len());
        if vs >= rest.len() {
            continue;
        }
        let base = ls + indent;
        out.push(((base, base + klen), (base + vs, base + rest.len())));
    }
    out
}

/// Byte ranges of the points `[x, y]` in `text` (outside comments and headers).
fn points(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (ls, le) in line_spans(text) {
        let code = code_part(&text[ls..le]);
        if code.trim_start().starts_with('[') {
            continue;
        }
        let mut from = 0;
        while let Some(open) = code[from..].find('[') {
            let open = from + open;
            let Some(close) = code[open..].find(']') else {
                break;
            };
            let close = open + close;
            let inner = &code[open + 1..close];
            if !inner.contains('[') && inner.split(',').count() == 2 {
                out.push((ls + open, ls + close + 1));
            }
            from = close + 1;
        }
    }
    out
}

fn pick<'a, T>(rng: &mut ChaCha8Rng, items: &'a [T]) -> Option<&'a T> {
    if items.is_empty() {
        None
    } else {
        Some(&items[rng.random_range(0..items.len())])
    }
}

fn splice(text: &mut String, (a, b): (usize, usize), with: &str) {
    text.replace_range(a..b, with);
}

/// A random float in `[lo, hi)`, written with one decimal.
fn coord(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> String {
    let v = if hi > lo {
        rng.random_range(lo..hi)
    } else {
        lo
    };
    format!("{v:.1}")
}

/// `[x, y]` near `p` (within `spread`).
fn near(rng: &mut ChaCha8Rng, p: [f64; 2], spread: f64) -> String {
    format!(
        "[{}, {}]",
        coord(rng, p[0] - spread, p[0] + spread),
        coord(rng, p[1] - spread, p[1] + spread)
    )
}

/// Appends `[[obstacles]]` tables (or, where the file uses an inline array, extends it).
fn add_obstacles(text: &mut String, list: &[(String, String)], rng: &mut ChaCha8Rng) {
    if let Some(at) = text.find("obstacles = [\n") {
        if rng.random_bool(0.8) {
            let at = at + "obstacles = [\n".len();
            let items: String = list
                .iter()
                .map(|(c, r)| format!("  {{ center = {c}, radius = {r} }},\n"))
                .collect();
            text.insert_str(at, &items);
            return;
        }
    }
    for (c, r) in list {
        text.push_str(&format!("\n[[obstacles]]\ncenter = {c}\nradius = {r}\n"));
    }
}

/// Inserts `key = value` into `[section]`, creating the section at the end if there is none.
fn set_in_section(text: &mut String, section: &str, entry: &str) {
    let header = format!("\n[{section}]\n");
    match text.find(&header) {
        Some(at) => text.insert_str(at + header.len(), &format!("{entry}\n")),
        None => text.push_str(&format!("{header}{entry}\n")),
    }
}

/// The kinds of mutation, with their weights.
#[derive(Debug, Clone, Copy)]
enum Mutation {
    OddNumber,
    NearbyNumber,
    DeleteLine,
    DuplicateLine,
    SwapLines,
    KeyTypo,
    OtherType,
    PointLength,
    RandomBytes,
    ControlChar,
    ManyObstacles,
    ObstacleOverSpawn,
    ObstacleOverDogOrGoal,
    Policy,
    AuthorsModel,
    Planner,
    Model,
    SmallFlock,
    StepCap,
}

const MUTATIONS: &[(Mutation, u32)] = &[
    (Mutation::OddNumber, 14),
    (Mutation::NearbyNumber, 6),
    (Mutation::DeleteLine, 8),
    (Mutation::DuplicateLine, 5),
    (Mutation::SwapLines, 5),
    (Mutation::KeyTypo, 6),
    (Mutation::OtherType, 7),
    (Mutation::PointLength, 5),
    (Mutation::RandomBytes, 4),
    (Mutation::ControlChar, 4),
    (Mutation::ManyObstacles, 5),
    (Mutation::ObstacleOverSpawn, 4),
    (Mutation::ObstacleOverDogOrGoal, 4),
    (Mutation::Policy, 12),
    (Mutation::AuthorsModel, 4),
    (Mutation::Planner, 8),
    (Mutation::Model, 7),
    (Mutation::SmallFlock, 6),
    (Mutation::StepCap, 4),
];

fn choose_mutation(rng: &mut ChaCha8Rng) -> Mutation {
    let total: u32 = MUTATIONS.iter().map(|m| m.1).sum();
    let mut x = rng.random_range(0..total);
    for &(m, w) in MUTATIONS {
        if x < w {
            return m;
        }
        x -= w;
    }
    unreachable!()
}

/// Applies one text mutation (every kind but [`Mutation::RandomBytes`], which works on bytes
/// and is applied last).
fn mutate(text: &mut String, m: Mutation, base: &Scenario, rng: &mut ChaCha8Rng) {
    let lines = line_spans(text);
    match m {
        Mutation::OddNumber => {
            if let Some(&r) = pick(rng, &numbers(text)) {
                let with = if rng.random_bool(0.1) {
                    format!("\"{}\"", "9".repeat(rng.random_range(100..5000)))
                } else {
                    pick(rng, ODD_NUMBERS).unwrap().to_string()
                };
                splice(text, r, &with);
            }
        }
        Mutation::NearbyNumber => {
            if let Some(&(a, b)) = pick(rng, &numbers(text)) {
                let with = match text[a..b].parse::<f64>() {
                    Ok(v) if text[a..b].contains('.') => {
                        format!("{:.2}", v * rng.random_range(0.5..1.5))
                    }
                    Ok(v) => format!("{}", (v * rng.random_range(0.5..1.5)).round()),
                    Err(_) => "1".into(),
                };
                splice(text, (a, b), &with);
            }
        }
        Mutation::DeleteLine => {
            if let Some(&r) = pick(rng, &lines) {
                splice(text, r, "");
            }
        }
        Mutation::DuplicateLine => {
            if let Some(&(a, b)) = pick(rng, &lines) {
                let l = text[a..b].to_string();
                let l = if l.ends_with('\n') { l } else { l + "\n" };
                text.insert_str(a, &l);
            }
        }
        Mutation::SwapLines => {
            if lines.len() >= 2 {
                let i = rng.random_range(0..lines.len());
                let j = rng.random_range(0..lines.len());
                let (i, j) = (i.min(j), i.max(j));
                if i != j {
                    let li = text[lines[i].0..lines[i].1]
                        .trim_end_matches('\n')
                        .to_string();
                    let lj = text[lines[j].0..lines[j].1]
                        .trim_end_matches('\n')
                        .to_string();
                    let end_j = lines[j].0 + lj.len();
                    text.replace_range(lines[j].0..end_j, &li);
                    let end_i = lines[i].0 + li.len();
                    text.replace_range(lines[i].0..end_i, &lj);
                }
            }
        }
        Mutation::KeyTypo => {
            if let Some(&((a, b), _)) = pick(rng, &entries(text)) {
                let key = text[a..b].to_string();
                let chars: Vec<char> = key.chars().collect();
                let with = match rng.random_range(0..7) {
                    0 if chars.len() > 1 => {
                        let i = rng.random_range(0..chars.len());
                        chars
                            .iter()
                            .enumerate()
                            .filter(|&(k, _)| k != i)
                            .map(|(_, c)| c)
                            .collect()
                    }
                    1 => format!("{key}s"),
                    2 => key.to_uppercase(),
                    3 if chars.len() > 1 => {
                        let i = rng.random_range(0..chars.len() - 1);
                        let mut c = chars.clone();
                        c.swap(i, i + 1);
                        c.into_iter().collect()
                    }
                    4 => format!("\"{key}\""),
                    5 => format!("{key}.x"),
                    _ => pick(rng, KEYS).unwrap().to_string(),
                };
                splice(text, (a, b), &with);
            }
        }
        Mutation::OtherType => {
            if let Some(&(_, v)) = pick(rng, &entries(text)) {
                let with = if rng.random_bool(0.1) {
                    format!("\"{}\"", "x".repeat(rng.random_range(100..3000)))
                } else {
                    pick(rng, OTHER_TYPES).unwrap().to_string()
                };
                splice(text, v, &with);
            }
        }
        Mutation::PointLength => {
            if let Some(&(a, b)) = pick(rng, &points(text)) {
                let inner = text[a + 1..b - 1].to_string();
                let (x, y) = inner.split_once(',').unwrap();
                let (x, y) = (x.trim(), y.trim());
                let with = match rng.random_range(0..9) {
                    0 => format!("[{x}, {y}, 1.0]"),
                    1 => format!("[{x}]"),
                    2 => format!("[[{x}, {y}], {y}]"),
                    3 => "[]".to_string(),
                    4 => format!("[{x}, \"{y}\"]"),
                    5 => format!("[{x}, {y},]"),
                    6 => format!("[{x}, [{y}]]"),
                    7 => "[true, false]".to_string(),
                    _ => format!("[{x}, {y}, {x}, {y}]"),
                };
                splice(text, (a, b), &with);
            }
        }
        Mutation::RandomBytes => unreachable!("applied on bytes"),
        Mutation::ControlChar => {
            const CONTROLS: &[char] = &[
                '\0', '\u{1}', '\u{7}', '\u{8}', '\u{b}', '\u{c}', '\u{1b}', '\u{7f}', '\r',
                '\u{85}', '\u{2028}', '\u{feff}',
            ];
            let c = *pick(rng, CONTROLS).unwrap();
            // Inside a value or anywhere.
            let at = match pick(rng, &entries(text)) {
                Some(&(_, (a, b))) if rng.random_bool(0.5) => rng.random_range(a..=b),
                _ => rng.random_range(0..=text.len()),
            };
            if text.is_char_boundary(at) {
                text.insert(at, c);
            }
        }
        Mutation::ManyObstacles => {
            let k = *pick(rng, &[1usize, 3, 20, 200, 998, 1000, 1001, 1500]).unwrap();
            let (lo, hi) = (base.field.min, base.field.max);
            let list: Vec<(String, String)> = (0..k)
                .map(|_| {
                    let c = format!("[{}, {}]", coord(rng, lo.x, hi.x), coord(rng, lo.y, hi.y));
                    (c, coord(rng, 0.1, 3.0))
                })
                .collect();
            add_obstacles(text, &list, rng);
        }
        Mutation::ObstacleOverSpawn => {
            let f = &base.flock;
            let c = (f.spawn_min + f.spawn_max) * 0.5;
            let half = (f.spawn_max - f.spawn_min).length() * 0.5;
            let r = half * rng.random_range(0.6..1.6);
            let list = [(near(rng, [c.x, c.y], 1.0), format!("{r:.3}"))];
            add_obstacles(text, &list, rng);
        }
        Mutation::ObstacleOverDogOrGoal => {
            let p = if rng.random_bool(0.5) {
                base.dog_start
            } else {
                base.goal.center
            };
            let r = rng.random_range(0.5..20.0);
            let list = [(near(rng, [p.x, p.y], r * 0.9), format!("{r:.2}"))];
            add_obstacles(text, &list, rng);
        }
        Mutation::Policy => {
            let with = *pick(
                rng,
                &[
                    "strombom",
                    "unswdst",
                    "unswdst1",
                    "strombom",
                    "unswdst",
                    "unswdst1",
                    "UNSWDST",
                    "",
                    "unswdst2",
                    "Strömbom",
                ],
            )
            .unwrap();
            match text.find("\npolicy = \"") {
                Some(at) => {
                    let v = at + "\npolicy = ".len();
                    let end = v + text[v + 1..].find('"').unwrap() + 2;
                    splice(text, (v, end), &format!("\"{with}\""));
                }
                None => text.insert_str(0, &format!("policy = \"{with}\"\n")),
            }
        }
        Mutation::AuthorsModel => {
            set_in_section(text, "model", "kind = \"authors\"");
        }
        Mutation::Planner => {
            for _ in 0..rng.random_range(1..=3) {
                let (k, vs) = *pick(rng, PLANNER_ENTRIES).unwrap();
                let v = pick(rng, vs).unwrap();
                set_in_section(text, "planner", &format!("{k} = {v}"));
            }
        }
        Mutation::Model => {
            for _ in 0..rng.random_range(1..=2) {
                let (k, vs) = *pick(rng, MODEL_ENTRIES).unwrap();
                let v = pick(rng, vs).unwrap();
                set_in_section(text, "model", &format!("{k} = {v}"));
            }
        }
        Mutation::SmallFlock => {
            if let Some(at) = text.find("\nn = ") {
                let v = at + "\nn = ".len();
                let end = v + text[v..].find('\n').unwrap_or(text.len() - v);
                let n = rng.random_range(1..=60).to_string();
                splice(text, (v, end), &n);
            }
        }
        Mutation::StepCap => {
            let v = *pick(rng, &["1", "2", "10", "0", "-3", "10000001", "40"]).unwrap();
            set_in_section(text, "goal", &format!("max_steps = {v}"));
        }
    }
}

/// Inserts random bytes (often not UTF-8) at a random place.
fn random_bytes(bytes: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    const INVALID: &[&[u8]] = &[
        b"\xff",
        b"\xc3",
        b"\xed\xa0\x80",
        b"\xf8\x88\x80\x80\x80",
        b"\xc0\xaf",
        b"\xe2\x82",
    ];
    let at = rng.random_range(0..=bytes.len());
    let mut ins: Vec<u8> = (0..rng.random_range(1..=8))
        .map(|_| rng.random_range(0..=255u8))
        .collect();
    if rng.random_bool(0.5) {
        ins.extend_from_slice(pick(rng, INVALID).unwrap());
    }
    bytes.splice(at..at, ins);
}

/// Case `case`: which config it starts from, and the mutated file.
fn make_case(seed: u64, case: u64, configs: &[Config]) -> (usize, Vec<u8>, Vec<Mutation>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(case);
    let which = rng.random_range(0..configs.len());
    let base = &configs[which];
    let mut text = base.text.clone();
    let count = rng.random_range(1..=3);
    let chosen: Vec<Mutation> = (0..count).map(|_| choose_mutation(&mut rng)).collect();
    for &m in &chosen {
        if !matches!(m, Mutation::RandomBytes) {
            mutate(&mut text, m, &base.scenario, &mut rng);
        }
    }
    let mut bytes = text.into_bytes();
    for &m in &chosen {
        if matches!(m, Mutation::RandomBytes) {
            random_bytes(&mut bytes, &mut rng);
        }
    }
    (which, bytes, chosen)
}

// ---- The checks ------------------------------------------------------------------------------

/// What happened to one file.
#[derive(Default)]
struct Outcome {
    accepted: bool,
    ran: bool,
    /// Accepted but no longer valid after the run's clamps (not run).
    skipped: bool,
    run_time: Duration,
    /// A rejection without a field that [`field_is_optional`] allows: which kind.
    exempt: Option<&'static str>,
    findings: Vec<(&'static str, String)>,
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(non-string panic)".into())
}

/// Whether a rejection may legitimately have no field: the bytes are not UTF-8 (the file
/// cannot be read as text at all), or an error of the TOML grammar (not a missing, duplicate,
/// unknown or mistyped key) on a line that is before every `[table]` header and defines no key
/// (a stray token at the top of the file, where no key applies).
fn field_is_optional(e: &ScenarioError, text: Option<&str>) -> bool {
    if e.is_syntax() && e.message().starts_with("invalid UTF-8") {
        return true;
    }
    let (Some(text), Some(line)) = (text, e.line()) else {
        return false;
    };
    // A file that does not match the format (a key missing, duplicated, unknown or of the
    // wrong type) always has a key to name, even when the TOML is read fine.
    const ABOUT_A_KEY: &[&str] = &[
        "missing key",
        "duplicate key",
        "unknown key",
        "unknown value",
        "invalid type",
        "invalid value",
        "invalid length",
        "must",
    ];
    if !e.is_syntax() || ABOUT_A_KEY.iter().any(|p| e.message().starts_with(p)) {
        return false;
    }
    let lines: Vec<&str> = text.split('\n').collect();
    let before_header = lines
        .iter()
        .take(line)
        .all(|l| !l.trim_start().starts_with('['));
    let here = lines.get(line - 1).copied().unwrap_or("");
    let defines_key = !entries(&format!("{here}\n")).is_empty();
    before_header && !defines_key
}

/// Whether line `line` of `text` defines a dotted or quoted key (`a.b = ...`, `"a" = ...`).
fn non_bare_key_on_line(text: &str, line: Option<usize>) -> bool {
    let Some(l) = line.and_then(|l| text.split('\n').nth(l.wrapping_sub(1))) else {
        return false;
    };
    let Some((key, _)) = l.split_once('=') else {
        return false;
    };
    let key = key.trim();
    (key.contains('.') || key.contains('"'))
        && key.split('.').all(|k| {
            let k = k.trim().trim_matches('"');
            !k.is_empty()
                && k.chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        })
}

/// Checks a rejection.
fn check_rejection(e: &ScenarioError, origin: &str, text: Option<&str>, out: &mut Outcome) {
    let shown = e.to_string();
    if e.field().is_empty() && field_is_optional(e, text) {
        out.exempt = Some(if e.message().starts_with("invalid UTF-8") {
            "not UTF-8"
        } else {
            "syntax error before any table, on a line with no key"
        });
        if std::env::var_os("SHEPHERD_FUZZ_VERBOSE").is_some() {
            eprintln!("allowed without a field: {e}");
        }
    }
    let mut find = |what: &'static str| out.findings.push((what, shown.clone()));
    if e.origin() != origin || !shown.starts_with(&format!("{origin}:")) {
        find("rejection does not start with the file's name");
    }
    if shown.contains('\n') || shown.contains('\r') {
        find(if e.field().starts_with("model.") {
            known!(
                REQUIRE_ONE_LINE_FOR_MODEL_VALUES,
                "rejection is not one line"
            )
        } else if e.field().contains(['\n', '\r']) {
            known!(
                REQUIRE_ONE_LINE_FOR_CONTROL_CHARS_IN_HEADERS,
                "rejection is not one line"
            )
        } else {
            "rejection is not one line"
        });
    }
    let nlines = text.map_or(usize::MAX, |t| t.split('\n').count());
    match e.line() {
        None if e.field() == "obstacles" && e.message().starts_with("at most") => find(known!(
            REQUIRE_LINE_FOR_OBSTACLE_COUNT,
            "rejection names no line"
        )),
        None => find("rejection names no line"),
        Some(0) => find("rejection names line 0"),
        Some(l) if l > nlines => find("rejection names a line past the end of the file"),
        Some(_) => {}
    }
    if e.field().is_empty() && !field_is_optional(e, text) {
        let m = e.message();
        find(if !e.is_syntax() {
            "validation error names no field"
        } else if m.starts_with("missing key") {
            known!(
                REQUIRE_FIELD_FOR_MISSING_TOP_LEVEL_KEY,
                "syntax error names no field where one applies"
            )
        } else if text.is_some_and(|t| non_bare_key_on_line(t, e.line())) {
            known!(
                REQUIRE_FIELD_FOR_DOTTED_OR_QUOTED_KEY,
                "syntax error names no field where one applies"
            )
        } else if m.starts_with("duplicate key") {
            known!(
                REQUIRE_FIELD_FOR_DUPLICATE_KEY,
                "syntax error names no field where one applies"
            )
        } else if m == "invalid array" {
            known!(
                REQUIRE_FIELD_FOR_UNCLOSED_ARRAY,
                "syntax error names no field where one applies"
            )
        } else if m.starts_with("expected `.`, `=`") || m == "invalid key" {
            known!(
                REQUIRE_FIELD_FOR_BAD_KEY_SYNTAX,
                "syntax error names no field where one applies"
            )
        } else {
            "syntax error names no field where one applies"
        });
    }
    if e.message().is_empty() {
        find("rejection has an empty message");
    }
}

/// Whether every number in `text` (as written by `{}` / `{:.6}`) is finite.
fn non_finite_token(text: &str) -> Option<&str> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '+')))
        .find(|t| {
            let l = t.trim_start_matches(['-', '+']).to_ascii_lowercase();
            l == "nan" || l == "inf" || l == "infinity"
        })
}

/// Parses the trajectory CSV and checks its every number is finite.
fn check_csv(csv: &str, n: usize, frames: usize, out: &mut Outcome) {
    let mut lines = csv.lines();
    if lines.next() != Some("step,agent,kind,x,y") {
        out.findings.push((
            "trajectory CSV has a wrong header",
            csv.chars().take(80).collect(),
        ));
        return;
    }
    let mut rows = 0;
    for line in lines {
        rows += 1;
        let f: Vec<&str> = line.split(',').collect();
        let ok = f.len() == 5
            && f[0].parse::<u64>().is_ok()
            && f[1].parse::<usize>().is_ok()
            && matches!(f[2], "sheep" | "dog");
        if !ok {
            out.findings
                .push(("trajectory CSV has a malformed row", line.to_string()));
            return;
        }
        for v in &f[3..] {
            if !v.parse::<f64>().is_ok_and(f64::is_finite) {
                out.findings
                    .push(("non-finite number in the trajectory CSV", line.to_string()));
                return;
            }
        }
    }
    if rows != frames * (n + 1) {
        out.findings.push((
            "trajectory CSV has the wrong number of rows",
            format!("{rows} rows for {frames} frames of {n} sheep and 1 dog"),
        ));
    }
}

/// Runs an accepted scenario once, with the clamps, and checks its outputs.
fn check_run(scenario: &Scenario, seed: u64, out: &mut Outcome) {
    let mut s = scenario.clone();
    if s.flock.n > MAX_RUN_SHEEP {
        s = s.with_n(MAX_RUN_SHEEP);
    }
    s.goal.max_steps = Some(s.goal.max_steps.map_or(STEP_CAP, |m| m.min(STEP_CAP)));
    s.planner.population = s.planner.population.min(MAX_RUN_POPULATION);
    s.planner.generations = s.planner.generations.min(MAX_RUN_GENERATIONS);
    s.planner.stage1_restarts = s.planner.stage1_restarts.min(MAX_RUN_RESTARTS);
    if s.validate().is_err() {
        out.skipped = true;
        return;
    }
    let mut traj = Trajectory::default();
    let t0 = Instant::now();
    let r = catch_unwind(AssertUnwindSafe(|| run_with_seed(&s, 0, seed, &mut traj)));
    out.run_time = t0.elapsed();
    out.ran = true;
    let r = match r {
        Err(p) => {
            out.findings
                .push(("panic in the run", panic_message(p.as_ref())));
            return;
        }
        Ok(Err(e)) => {
            let offset = s.dog_offset_from_flock.is_some();
            // The whole chain: the run's layer, then its cause (the setup's message).
            let chain =
                std::iter::successors(Some(&e as &dyn std::error::Error), |e| (*e).source())
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(": ");
            let what = if offset && chain.contains("starts inside obstacle") {
                known!(
                    REQUIRE_RUN_STARTS_WITH_DOG_OFFSET,
                    "an accepted file's run did not start"
                )
            } else {
                "an accepted file's run did not start"
            };
            out.findings.push((what, chain));
            return;
        }
        Ok(Ok(r)) => r,
    };
    if out.run_time > RUN_LIMIT {
        out.findings.push((
            "a run took longer than 2 s",
            format!("{:?} for {} steps", out.run_time, r.outcome.steps),
        ));
    }
    let o = &r.outcome;
    let numbers = [
        ("final_spread", o.final_spread),
        ("final_gcm.x", o.final_gcm.x),
        ("final_gcm.y", o.final_gcm.y),
        ("final_gcm_to_goal", o.final_gcm_to_goal),
    ];
    for (what, v) in numbers {
        if !v.is_finite() {
            out.findings.push((
                "non-finite number in the run's outcome",
                format!("{what} = {v}"),
            ));
        }
    }
    if let Some(d) = &o.diverged {
        out.findings
            .push(("a validated run diverged", format!("{d:?}")));
    }
    if o.steps > s.step_cap() {
        out.findings.push((
            "a run went past its step cap",
            format!("{} > {}", o.steps, s.step_cap()),
        ));
    }
    if o.sheep_in_goal > s.flock.n {
        out.findings
            .push(("more sheep in the goal than in the flock", format!("{o:?}")));
    }
    let drawn = catch_unwind(AssertUnwindSafe(|| {
        (
            trajectory_csv(&traj),
            trajectory_svg(&s, &traj, "fuzz"),
            scenario_svg(&s, "fuzz", 300.0),
        )
    }));
    match drawn {
        Err(p) => out.findings.push((
            "panic writing the run's CSV or SVG",
            panic_message(p.as_ref()),
        )),
        Ok((csv, svg, scene)) => {
            check_csv(&csv, s.flock.n, traj.frames.len(), out);
            for (what, text) in [("trajectory SVG", svg), ("scenario SVG", scene)] {
                if let Some(t) = non_finite_token(&text) {
                    out.findings
                        .push(("non-finite number in an SVG figure", format!("{what}: {t}")));
                }
            }
        }
    }
}

/// Where files are written for `Scenario::load`.
fn scratch_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Checks that `Scenario::load` of the file gives what `from_toml_str` of its text gave (up
/// to the origin, which is then the path).
fn check_load_agrees(text: &str, origin: &str, out: &mut Outcome) {
    let path = scratch_dir().join(origin);
    std::fs::write(&path, text).unwrap();
    let loaded = catch_unwind(AssertUnwindSafe(|| Scenario::load(&path)));
    let _ = std::fs::remove_file(&path);
    let parsed = Scenario::from_toml_str(text, origin);
    let agree = match (&loaded, &parsed) {
        (Err(_), _) => {
            out.findings
                .push(("panic in Scenario::load", String::new()));
            return;
        }
        (Ok(Ok(a)), Ok(b)) => a == b,
        (Ok(Err(a)), Err(b)) => {
            (a.line(), a.field(), a.message(), a.hint())
                == (b.line(), b.field(), b.message(), b.hint())
                && a.origin() == path.display().to_string()
        }
        _ => false,
    };
    if !agree {
        out.findings.push((
            "Scenario::load and from_toml_str disagree",
            format!("{:?} vs {:?}", loaded.ok().map(|r| r.err()), parsed.err()),
        ));
    }
}

/// Parses (and, if accepted, runs) one file.
fn check_file(bytes: &[u8], origin: &str, seed: u64, run: bool) -> Outcome {
    let mut out = Outcome::default();
    let text = std::str::from_utf8(bytes).ok();
    if let Some(t) = text {
        // One file in eight also goes through the file system.
        if run && seed.is_multiple_of(8) {
            check_load_agrees(t, origin, &mut out);
        }
    }
    let parsed = catch_unwind(AssertUnwindSafe(|| match text {
        Some(t) => Scenario::from_toml_str(t, origin),
        None => {
            let path = scratch_dir().join(origin);
            std::fs::write(&path, bytes).unwrap();
            let r = Scenario::load(&path);
            let _ = std::fs::remove_file(&path);
            r
        }
    }));
    let origin_shown = match text {
        Some(_) => origin.to_string(),
        None => scratch_dir().join(origin).display().to_string(),
    };
    let scenario = match parsed {
        Err(p) => {
            out.findings
                .push(("panic while parsing", panic_message(p.as_ref())));
            return out;
        }
        Ok(Err(e)) => {
            check_rejection(&e, &origin_shown, text, &mut out);
            return out;
        }
        Ok(Ok(s)) => s,
    };
    out.accepted = true;
    let back = catch_unwind(AssertUnwindSafe(|| {
        let t = scenario.to_toml_string();
        let b = Scenario::from_toml_str(&t, origin);
        (t, b)
    }));
    match back {
        Err(p) => out
            .findings
            .push(("panic in to_toml_string", panic_message(p.as_ref()))),
        Ok((_, Ok(b))) if b == scenario => {}
        Ok((t, Ok(_))) => out
            .findings
            .push(("to_toml_string reads back to another scenario", t)),
        Ok((_, Err(e))) => out.findings.push((
            if e.field() == "model.neighbours" {
                known!(
                    REQUIRE_NEIGHBOURS_ROUND_TRIP,
                    "to_toml_string is rejected when read back"
                )
            } else {
                "to_toml_string is rejected when read back"
            },
            e.to_string(),
        )),
    }
    if run {
        check_run(&scenario, seed, &mut out);
    }
    out
}

/// `bytes` with lines deleted while `keeps(candidate)` holds: a smaller input with the same
/// finding, for the report (within a time budget: the failure itself is already recorded).
fn minimise(bytes: &[u8], keeps: impl Fn(&[u8]) -> bool) -> Vec<u8> {
    let deadline = Instant::now() + Duration::from_secs(3);
    let mut cur: Vec<Vec<u8>> = bytes
        .split_inclusive(|&b| b == b'\n')
        .map(<[u8]>::to_vec)
        .collect();
    // Delete chunks of lines, halving the chunk size down to one line.
    let mut chunk = cur.len().div_ceil(2).max(1);
    loop {
        let mut i = 0;
        while i < cur.len() && Instant::now() < deadline {
            let end = (i + chunk).min(cur.len());
            let cand: Vec<u8> = cur[..i]
                .iter()
                .chain(&cur[end..])
                .flatten()
                .copied()
                .collect();
            if keeps(&cand) {
                cur.drain(i..end);
            } else {
                i += chunk;
            }
        }
        if chunk == 1 || Instant::now() >= deadline {
            break;
        }
        chunk = chunk.div_ceil(2);
    }
    cur.concat()
}

/// The kind of a finding's detail, for grouping: an error's message without its origin and
/// line, cut before its first number, quote or backquote (`duplicate key `, `invalid array`).
fn signature(detail: &str) -> String {
    let rest = match detail.split_once(": ") {
        Some((head, rest)) if head.starts_with("case-") || head.starts_with("min-") => rest,
        _ => detail,
    };
    rest.split(|c: char| c.is_ascii_digit() || matches!(c, '`' | '"' | '(' | '[' | '='))
        .next()
        .unwrap_or("")
        .trim()
        .chars()
        .take(60)
        .collect()
}

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok().map(|v| {
        v.parse()
            .unwrap_or_else(|_| panic!("{name} must be an integer"))
    })
}

#[test]
fn mutated_configs_are_rejected_clearly_or_run_cleanly() {
    let configs = configs();
    let seed = env_u64("SHEPHERD_FUZZ_SEED").unwrap_or(DEFAULT_SEED);
    let cases: Vec<u64> = match env_u64("SHEPHERD_FUZZ_CASE") {
        Some(k) => vec![k],
        None => (0..env_u64("SHEPHERD_FUZZ_CASES").unwrap_or(DEFAULT_CASES)).collect(),
    };
    if let Ok(path) = std::env::var("SHEPHERD_FUZZ_FILE") {
        // Check one file (e.g. a reported input) and print what is found.
        let bytes = std::fs::read(&path).unwrap();
        let origin = Path::new(&path).file_name().unwrap().to_string_lossy();
        let out = check_file(&bytes, &origin, seed, true);
        if let Ok(t) = std::str::from_utf8(&bytes) {
            match Scenario::from_toml_str(t, &origin) {
                Ok(s) => eprintln!("accepted; to_toml_string:\n{}", s.to_toml_string()),
                Err(e) => eprintln!("rejected: {e}"),
            }
        }
        eprintln!(
            "{path}: accepted {}, ran {} in {:?}, findings {:#?}",
            out.accepted, out.ran, out.run_time, out.findings
        );
        assert!(
            out.findings.iter().all(|f| f.0.contains("[known defect")),
            "{path}: see the findings above"
        );
        return;
    }
    let started = Instant::now();
    // Panics are caught and reported per case; keep the default hook's output off meanwhile.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));

    let (mut accepted, mut rejected, mut runs, mut skipped, mut non_utf8) = (0, 0, 0, 0, 0);
    let mut slowest = (Duration::ZERO, 0u64);
    let mut policies: BTreeMap<&str, usize> = BTreeMap::new();
    let mut exempt: BTreeMap<&str, usize> = BTreeMap::new();
    let mut per_mutation: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    // finding → (count, first examples: case, config, bytes, detail)
    type Example = (u64, String, Vec<u8>, String);
    let mut findings: BTreeMap<(&'static str, String), (usize, Vec<Example>)> = BTreeMap::new();
    for &case in &cases {
        let (which, bytes, muts) = make_case(seed, case, &configs);
        let origin = format!("case-{case:05}-{}", configs[which].name);
        if cases.len() == 1 {
            eprintln!(
                "case {case} from {} with {muts:?}:\n{}",
                configs[which].name,
                String::from_utf8_lossy(&bytes)
            );
        }
        let run_seed = seed ^ case.wrapping_mul(0x9E37_79B9_7F4A_7C15);
        let out = check_file(&bytes, &origin, run_seed, true);
        if std::str::from_utf8(&bytes).is_err() {
            non_utf8 += 1;
        }
        if out.accepted {
            accepted += 1;
            if let Ok(s) = Scenario::from_toml_str(std::str::from_utf8(&bytes).unwrap(), &origin) {
                *policies.entry(s.policy.as_str()).or_default() += 1;
            }
        } else {
            rejected += 1;
        }
        for m in &muts {
            let e = per_mutation.entry(format!("{m:?}")).or_default();
            e.0 += 1;
            e.1 += usize::from(out.accepted);
        }
        if let Some(x) = out.exempt {
            *exempt.entry(x).or_default() += 1;
        }
        runs += usize::from(out.ran);
        skipped += usize::from(out.skipped);
        if out.run_time > slowest.0 {
            slowest = (out.run_time, case);
        }
        for (what, detail) in out.findings {
            let entry = findings.entry((what, signature(&detail))).or_default();
            entry.0 += 1;
            if entry.1.len() < 3 {
                entry
                    .1
                    .push((case, configs[which].name.clone(), bytes.clone(), detail));
            }
        }
    }

    let loop_time = started.elapsed();
    // Minimise the examples (line deletion keeping the same finding) for the report.
    let mut report = String::new();
    for ((what, sig), (count, examples)) in &findings {
        report.push_str(&format!("\n=== {what} ({sig}…): {count} case(s)\n"));
        for (case, config, bytes, detail) in examples {
            let origin = format!("min-{case:05}.toml");
            let needs_run = what.contains("run") || what.contains("CSV") || what.contains("SVG");
            let keeps = |b: &[u8]| {
                check_file(b, &origin, seed, needs_run)
                    .findings
                    .iter()
                    .any(|f| f.0 == *what && signature(&f.1) == *sig)
            };
            let small = if keeps(bytes) {
                minimise(bytes, keeps)
            } else {
                bytes.clone()
            };
            let text = String::from_utf8_lossy(&small);
            let shown: Vec<String> = text
                .lines()
                .take(40)
                .map(|l| format!("    | {}", l.escape_debug()))
                .collect();
            let more = text.lines().count().saturating_sub(shown.len());
            report.push_str(&format!(
                "--- case {case} (from {config}): {detail}\n    minimised input ({} bytes{}):\n{}\n",
                small.len(),
                if more > 0 { format!(", {more} more lines") } else { String::new() },
                shown.join("\n")
            ));
        }
    }
    std::panic::set_hook(hook);

    let n = cases.len();
    eprintln!(
        "fuzz: {n} files (seed {seed:#x}): {accepted} accepted, {rejected} rejected \
         ({non_utf8} not UTF-8); {runs} runs made ({skipped} accepted files not run after the \
         clamps); slowest run {:?} (case {}); policies of accepted files {policies:?}; \
         {loop_time:?} for the files, {:?} in all",
        slowest.0,
        slowest.1,
        started.elapsed()
    );
    eprintln!("fuzz: mutation → (files, accepted): {per_mutation:?}");
    eprintln!("fuzz: rejections allowed to name no field: {exempt:?}");
    if !report.is_empty() {
        eprintln!("fuzz findings:{report}");
    }
    let switched_off = |what: &str| what.contains("[known defect");
    let failing: Vec<&str> = findings
        .keys()
        .map(|k| k.0)
        .filter(|w| !switched_off(w))
        .collect();
    assert!(
        failing.is_empty(),
        "the fuzz test found {failing:?}; see the findings above"
    );
    if n >= 100 {
        // The generator must keep producing both kinds of file, or the test tests nothing.
        assert!(accepted * 20 > n, "only {accepted} of {n} files accepted");
        assert!(rejected * 20 > n, "only {rejected} of {n} files rejected");
        assert!(runs * 20 > n, "only {runs} of {n} files run");
        assert!(non_utf8 > 0, "no file with invalid UTF-8");
        for p in [
            PolicyKind::Strombom,
            PolicyKind::Unswdst,
            PolicyKind::Unswdst1,
        ] {
            assert!(
                policies.get(p.as_str()).copied().unwrap_or(0) > n / 100,
                "too few accepted files with policy {p}: {policies:?}"
            );
        }
    }
}
