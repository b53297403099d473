//! The summaries of a hand-made runs.csv against values computed independently
//! (`reference/summary_ref.py`: scipy, numpy, shepherd-stats' Python bootstrap), undefined
//! statistics, Holm across cells, determinism, the charts, and malformed files.

use shepherd_sweep::{report, SUMMARY_FILES};
use std::path::PathBuf;

/// The runs of `reference/summary_ref.py`: (policy, flock.n, steps, successes); cell 5
/// (unswdst1, 20) has no row, as after `merge --partial`.
const CELLS: [(&str, u32, [u64; 6], [bool; 6]); 5] = {
    const T: bool = true;
    const F: bool = false;
    [
        (
            "strombom",
            10,
            [310, 295, 402, 288, 350, 500],
            [T, T, T, T, T, F],
        ),
        ("strombom", 20, [330, 341, 298, 315, 322, 360], [T; 6]),
        ("unswdst", 10, [281, 290, 276, 301, 284, 279], [T; 6]),
        ("unswdst", 20, [500; 6], [F; 6]),
        (
            "unswdst1",
            10,
            [240, 251, 238, 290, 245, 500],
            [T, T, T, T, T, F],
        ),
    ]
};

const HEADER: &str = "cell,run,seed,policy,flock.n,steps,success,final_gcm_to_goal,sheep_in_goal,final_spread,final_gcm_x,final_gcm_y,collecting,driving,following_path,driving_path,idle,other,stopped,disturbed,disturbed_following_path,stage2_start_step,stage1_plans,stage2_plans,planner_evaluations";

fn runs_csv(comparison: bool) -> String {
    let mut s = format!(
        "# shepherd-sweep/3 sweep=feedc0de cells=6 runs=6 seed=7{}\n{HEADER}\n",
        if comparison { " comparison=policy" } else { "" }
    );
    for (cell, (policy, n, steps, ok)) in CELLS.iter().enumerate() {
        for run in 0..6 {
            s += &format!(
                "{cell},{run},{},{policy},{n},{},{},1.5,{n},2.5,3,4,1,2,0,0,0,0,0,0,0,,0,0,0\n",
                1000 + run,
                steps[run],
                ok[run]
            );
        }
    }
    s + "# partial: 6 of 36 runs missing\n"
}

fn scratch(name: &str, csv: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sweep-summary-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("runs.csv"), csv).unwrap();
    dir
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

fn json(dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn cells_match_numpy_scipy_and_the_python_bootstrap() {
    let dir = scratch("reference", &runs_csv(true));
    let r = report(&dir).unwrap();
    assert_eq!((r.cells, r.comparisons), (6, 4));
    let j = json(&dir);
    let cells = j["cell_stats"].as_array().unwrap();
    let f = |c: usize, path: &[&str]| -> f64 {
        let mut v = &cells[c];
        for p in path {
            v = if let Ok(i) = p.parse::<usize>() {
                &v[i]
            } else {
                &v[*p]
            };
        }
        v.as_f64()
            .unwrap_or_else(|| panic!("cell {c} {path:?}: {v}"))
    };
    // reference/summary_ref.py (Wilson by formula with scipy.stats.norm.ppf, numpy 2 quantiles
    // and std(ddof=1), bootstrap_ref.py's bootstrap with seed run_seed(run_seed(7, c), 6)).
    // (cell, rate, wilson low, wilson high, mean, std, median, iqr, ci low, ci high, all mean)
    let want: [(usize, [f64; 10]); 4] = REFERENCE_CELLS;
    for (c, v) in want {
        let got = [
            f(c, &["success_rate"]),
            f(c, &["success_ci", "0"]),
            f(c, &["success_ci", "1"]),
            f(c, &["steps", "mean"]),
            f(c, &["steps", "std"]),
            f(c, &["steps", "median"]),
            f(c, &["steps", "iqr"]),
            f(c, &["steps_mean_ci", "0"]),
            f(c, &["steps_mean_ci", "1"]),
            f(c, &["all_steps", "mean"]),
        ];
        for (k, (g, w)) in got.iter().zip(v).enumerate() {
            assert!(close(*g, w), "cell {c} value {k}: {g} vs {w}");
        }
    }
    assert_eq!(cells[0]["bootstrap_seed"].as_u64(), Some(REFERENCE_SEED_0));
    assert_eq!(cells[0]["values"]["policy"], "strombom");
    assert_eq!(cells[0]["values"]["flock.n"], "10");
    // Comparisons: every pair of policies within each flock.n, in cell order; Holm over all 4.
    let cmp = j["comparisons"].as_array().unwrap();
    let pairs: Vec<(u64, u64)> = cmp
        .iter()
        .map(|c| (c["cell_a"].as_u64().unwrap(), c["cell_b"].as_u64().unwrap()))
        .collect();
    assert_eq!(pairs, [(0, 2), (0, 4), (2, 4), (1, 3)]);
    for (c, (u, p, holm, a12)) in cmp.iter().zip(REFERENCE_COMPARISONS) {
        assert!(close(c["u"].as_f64().unwrap(), u), "{c}");
        assert!(close(c["p"].as_f64().unwrap(), p), "{c}: p {p}");
        assert!(
            close(c["p_holm"].as_f64().unwrap(), holm),
            "{c}: holm {holm}"
        );
        assert!(close(c["a12"].as_f64().unwrap(), a12), "{c}: a12 {a12}");
    }
    assert_eq!(cmp[0]["fixed"]["flock.n"], "10");
    assert_eq!(
        (cmp[0]["a"].as_str(), cmp[0]["b"].as_str()),
        (Some("strombom"), Some("unswdst"))
    );
    assert_eq!(cmp[3]["magnitude"], "large");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn undefined_statistics_are_empty_null_or_a_dash_never_nan() {
    let dir = scratch("undefined", &runs_csv(true));
    report(&dir).unwrap();
    let j = json(&dir);
    let cells = j["cell_stats"].as_array().unwrap();
    // Cell 3: six runs, no success; cell 5: no row at all.
    assert_eq!(cells[3]["n"], 6);
    assert!(cells[3]["steps"].is_null() && cells[3]["steps_mean_ci"].is_null());
    assert_eq!(cells[3]["success_rate"], 0.0);
    assert_eq!(cells[3]["all_steps"]["mean"], 500.0);
    assert_eq!(cells[5]["n"], 0);
    for k in [
        "values",
        "success_rate",
        "success_ci",
        "steps",
        "steps_mean_ci",
        "all_steps",
    ] {
        assert!(cells[5][k].is_null(), "{k}: {}", cells[5][k]);
    }
    let csv = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("cell,policy,flock.n,n,successes,success_rate,"));
    let row3: Vec<&str> = lines[4].split(',').collect();
    assert_eq!(&row3[..6], ["3", "unswdst", "20", "6", "0", "0"]);
    assert_eq!(row3[9..17], ["", "", "", "", "", "", "", ""]);
    let row5: Vec<&str> = lines[6].split(',').collect();
    assert_eq!(&row5[..5], ["5", "", "", "0", "0"]);
    // Empty but for steps_n (0) and bootstrap_seed.
    let filled: Vec<usize> = (5..row5.len()).filter(|&i| !row5[i].is_empty()).collect();
    assert_eq!(filled, [8, 17], "{row5:?}");
    let md = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(
        md.contains("| 5 | – | – | 0 | – | – | – | – | – | – |"),
        "{md}"
    );
    for name in SUMMARY_FILES {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(!text.contains("NaN") && !text.contains("inf"), "{name}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_same_runs_csv_gives_the_same_bytes_and_charts_have_a_line_per_policy() {
    let a = scratch("same-a", &runs_csv(true));
    let b = scratch("same-b", &runs_csv(true));
    let ra = report(&a).unwrap();
    report(&b).unwrap();
    report(&b).unwrap();
    let names: Vec<String> = ra
        .files
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "summary.md",
            "summary.json",
            "summary.csv",
            "comparisons.csv",
            "chart-flock.n-steps.svg",
            "chart-flock.n-success.svg"
        ]
    );
    for n in &names {
        assert_eq!(
            std::fs::read(a.join(n)).unwrap(),
            std::fs::read(b.join(n)).unwrap(),
            "{n}"
        );
    }
    for n in &names[4..] {
        let svg = std::fs::read_to_string(a.join(n)).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_balanced(&svg);
        // One facet (no other axis), one line and band per policy.
        assert_eq!(svg.matches(r#"class="line""#).count(), 3, "{n}");
        assert_eq!(svg.matches(r#"class="band""#).count(), 3, "{n}");
        assert!(svg.contains(">policy = unswdst1<") && !svg.contains("NaN"));
        // Each metric's y axis: its label, and success always on 0–100 %.
        if n.ends_with("-success.svg") {
            assert!(svg.contains(">success rate (%)<") && !svg.contains(">mean steps<"));
            assert!(svg.contains(">0<") && svg.contains(">100<"), "{n}");
        } else {
            assert!(svg.contains(">mean steps<") && !svg.contains(">success rate (%)<"));
            let percent_ticks = [">25<", ">75<"].iter().all(|t| svg.contains(t));
            assert!(!percent_ticks, "{n}: steps are not on the 0–100 % axis");
        }
    }
    // No temporary file is left behind.
    assert!(std::fs::read_dir(&a)
        .unwrap()
        .flatten()
        .all(|e| !e.file_name().to_string_lossy().ends_with(".tmp")));
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

/// Every `<tag ...>` is closed by `</tag>` in order or is self-closing.
fn assert_balanced(svg: &str) {
    let mut stack: Vec<String> = Vec::new();
    for part in svg.split('<').skip(1) {
        let tag = part.split('>').next().unwrap();
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(stack.pop().as_deref(), Some(name), "unbalanced </{name}>");
        } else if !tag.ends_with('/') {
            stack.push(tag.split_whitespace().next().unwrap().to_string());
        }
    }
    assert!(stack.is_empty(), "unclosed {stack:?}");
}

#[test]
fn without_a_comparison_axis_there_are_no_comparisons() {
    let dir = scratch("nocomparison", &runs_csv(false));
    let r = report(&dir).unwrap();
    assert_eq!(r.comparisons, 0);
    let csv = std::fs::read_to_string(dir.join("comparisons.csv")).unwrap();
    assert_eq!(
        csv,
        "group,policy,flock.n,a,b,cell_a,cell_b,n_a,n_b,u,p,method,p_holm,a12,magnitude\n"
    );
    let md = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(!md.contains("## Comparisons"));
    // policy is not numeric, flock.n is: its charts have one facet per policy, one line each.
    let svg = std::fs::read_to_string(dir.join("chart-flock.n-steps.svg")).unwrap();
    assert_eq!(svg.matches(r#"class="line""#).count(), 3);
    assert_eq!(svg.matches(">all cells<").count(), 3);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_malformed_runs_csv_is_one_line_naming_the_file_line_and_field() {
    let good = runs_csv(true);
    let cases = [
        (
            good.replacen(",310,true,", ",31x,true,", 1),
            ":3: steps: `31x` is not a whole number of steps",
        ),
        (
            good.replacen(",295,true,", ",295,yes,", 1),
            ":4: success: `yes` is not true or false",
        ),
        (
            good.replacen("0,1,1001,strombom,10", "0,1,1001,unswdst,10", 1),
            ":4: policy: cell 0 has `unswdst` here and `strombom` in its first row",
        ),
        (
            good.replacen("cell,run,seed,", "cell,run,sead,", 1),
            ":2: header: is not cell,run,seed",
        ),
        (
            good.replacen(" seed=7", "", 1),
            ":1: seed: the first line has no seed=S",
        ),
        (
            good.replacen("0,1,1001,", "0,0,1001,", 1),
            ":4: run: cell 0 run 0 appears twice",
        ),
        (
            good.replacen("feedc0de", "feedc0de extra=1", 1),
            ":1: is not a sweep output file",
        ),
        (String::new(), ": holds no header"),
    ];
    for (i, (text, want)) in cases.iter().enumerate() {
        let dir = scratch(&format!("bad{i}"), text);
        let e = report(&dir).unwrap_err();
        let shown = e.to_string();
        assert!(
            shown.contains(&format!("runs.csv{want}")),
            "{shown}\nwant {want}"
        );
        assert!(!shown.contains('\n'), "{shown}");
        let _ = std::fs::remove_dir_all(&dir);
    }
    let missing = std::env::temp_dir().join(format!("sweep-summary-none-{}", std::process::id()));
    assert!(report(&missing).unwrap_err().is_io());
}

// Printed by `reference/summary_ref.py` (scipy 1.17.1, numpy 2.4.6, Python 3.11):
// (cell, [rate, Wilson low, Wilson high, mean, std, median, IQR, bootstrap low, bootstrap
// high, mean of all runs]) of the cells with a success.
const REFERENCE_CELLS: [(usize, [f64; 10]); 4] = [
    (
        0,
        [
            0.8333333333333334,
            0.43649717781352987,
            0.9699466302516935,
            329.0,
            47.34976240700686,
            310.0,
            55.0,
            295.2,
            370.2,
            357.5,
        ],
    ),
    (
        1,
        [
            1.0,
            0.6096657120978346,
            1.0,
            327.6666666666667,
            21.453826387539046,
            326.0,
            21.5,
            312.3333333333333,
            343.6666666666667,
            327.6666666666667,
        ],
    ),
    (
        2,
        [
            1.0,
            0.6096657120978346,
            1.0,
            285.1666666666667,
            9.108603991099113,
            282.5,
            9.0,
            279.1666666666667,
            292.5,
            285.1666666666667,
        ],
    ),
    (
        4,
        [
            0.8333333333333334,
            0.43649717781352987,
            0.9699466302516935,
            252.8,
            21.39392437118539,
            245.0,
            11.0,
            240.2,
            272.0,
            294.0,
        ],
    ),
];
// run_seed(run_seed(7, 0), 6), SplitMix64 by hand.
const REFERENCE_SEED_0: u64 = 16891268673161875406;
// (U, p, Holm-adjusted p, A12) of cells (0, 2), (0, 4), (2, 4), (1, 3): scipy.stats.mannwhitneyu
// (two-sided, method='auto': exact for the first, normal with ties for the others), A12 by
// pair counts, Holm by statsmodels' rule.
const REFERENCE_COMPARISONS: [(f64, f64, f64, f64); 4] = [
    (
        33.0,
        0.015151515151515152,
        0.045454545454545456,
        0.9166666666666666,
    ),
    (
        29.5,
        0.07764830999279329,
        0.15529661998558658,
        0.8194444444444444,
    ),
    (
        25.5,
        0.26149617619114607,
        0.26149617619114607,
        0.7083333333333334,
    ),
    (0.0, 0.00277843011009903, 0.01111372044039612, 0.0),
];

#[test]
fn a_numeric_comparison_axis_is_charted_with_a_line_per_value_of_the_first_other_axis() {
    let csv = runs_csv(true).replace("comparison=policy", "comparison=flock.n");
    let dir = scratch("numeric-comparison", &csv);
    report(&dir).unwrap();
    for metric in ["steps", "success"] {
        let svg = std::fs::read_to_string(dir.join(format!("chart-flock.n-{metric}.svg"))).unwrap();
        assert_balanced(&svg);
        // One facet (policy makes the lines, no axis is left), a line per policy.
        assert_eq!(svg.matches(r#"class="line""#).count(), 3, "{metric}");
        for p in ["strombom", "unswdst", "unswdst1"] {
            assert!(svg.contains(&format!(">policy = {p}<")), "{metric}: {p}");
        }
        assert!(!svg.contains("flock.n = 10<"), "the x axis is not a line");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A runs.csv with axes `layout` (2 values) × `strategy` (`k` values) × a zip of `flock.n`
/// (10, 20, 30) and `goal.max_steps` (100, 100, 200), two runs a cell.
fn many_facets_csv(k: usize) -> String {
    let header = HEADER.replace("policy,flock.n", "layout,strategy,flock.n,goal.max_steps");
    let cells = 2 * k * 3;
    let mut s =
        format!("# shepherd-sweep/3 sweep=feedc0de cells={cells} runs=2 seed=7\n{header}\n");
    let mut cell = 0;
    for layout in ["open", "obstacles"] {
        for st in 0..k {
            for (n, cap) in [(10, 100), (20, 100), (30, 200)] {
                for run in 0..2 {
                    let steps = 50 + 3 * st + n + 7 * run;
                    s += &format!(
                        "{cell},{run},{},{layout},s{st},{n},{cap},{steps},true,1.5,{n},2.5,3,4,1,2,0,0,0,0,0,0,0,,0,0,0\n",
                        100 + cell * 2 + run
                    );
                }
                cell += 1;
            }
        }
    }
    s + "# complete\n"
}

#[test]
fn more_facets_than_a_file_holds_are_split_by_the_fewest_axes_that_fit() {
    // 2 layouts × 13 strategies = 26 facets against flock.n, more than MAX_FACETS (24): split
    // by layout (2 files of 13), not by strategy (13 files of 2).
    assert_eq!(shepherd_sweep::MAX_FACETS, 24);
    let dir = scratch("split", &many_facets_csv(13));
    let r = report(&dir).unwrap();
    let charts: Vec<String> = r
        .files
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("chart-"))
        .collect();
    assert_eq!(
        charts,
        [
            "chart-flock.n-steps-1.svg",
            "chart-flock.n-steps-2.svg",
            "chart-flock.n-success-1.svg",
            "chart-flock.n-success-2.svg"
        ]
    );
    for (part, layout, other) in [(1, "open", "obstacles"), (2, "obstacles", "open")] {
        let svg =
            std::fs::read_to_string(dir.join(format!("chart-flock.n-steps-{part}.svg"))).unwrap();
        assert_balanced(&svg);
        // 13 facets, one line each (no comparison), each titled with its layout and strategy;
        // goal.max_steps, which changes along flock.n, is not a facet.
        assert_eq!(svg.matches(r#"class="line""#).count(), 13, "part {part}");
        // The titles' words, whatever the lines they wrap onto.
        let words: Vec<&str> = svg
            .split('<')
            .filter_map(|p| p.split_once('>').map(|(_, text)| text))
            .flat_map(str::split_whitespace)
            .collect();
        let text = words.join(" ");
        assert_eq!(
            text.matches(&format!("layout = {layout}, strategy = s"))
                .count(),
            13
        );
        assert!(!text.contains(&format!("layout = {other}")), "part {part}");
        assert!(!svg.contains("goal.max_steps ="), "part {part}");
    }
    let md = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(md.contains("layout = obstacles:\n\n![chart-flock.n-steps-2.svg: layout = obstacles](chart-flock.n-steps-2.svg)"), "{md}");
    // goal.max_steps follows flock.n (a zip): no chart of its own, and the summary says so.
    assert!(
        md.contains("- `goal.max_steps`: its values follow `flock.n`'s"),
        "{md}"
    );
    let _ = std::fs::remove_dir_all(&dir);

    // 2 × 12 = 24 facets fit one file, named as ever.
    let dir = scratch("no-split", &many_facets_csv(12));
    report(&dir).unwrap();
    let svg = std::fs::read_to_string(dir.join("chart-flock.n-success.svg")).unwrap();
    assert_eq!(svg.matches(r#"class="line""#).count(), 24);
    assert!(!dir.join("chart-flock.n-success-1.svg").exists());
    let _ = std::fs::remove_dir_all(&dir);

    // 2 × 30 = 60 facets: by layout, 2 files of 30 do not fit; by strategy, 30 files of 2
    // do, and no split fits in fewer: one file per strategy, both layouts in it.
    let dir = scratch("split-strategy", &many_facets_csv(30));
    report(&dir).unwrap();
    assert!(dir.join("chart-flock.n-steps-30.svg").exists());
    assert!(!dir.join("chart-flock.n-steps-31.svg").exists());
    let svg = std::fs::read_to_string(dir.join("chart-flock.n-steps-1.svg")).unwrap();
    assert_eq!(svg.matches(r#"class="line""#).count(), 2);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_single_valued_axis_is_named_in_every_panel_title() {
    // runs_csv with a `field` axis of one value before `policy`: it is no chart's x axis, but
    // each panel of flock.n's chart says which field it shows.
    let csv = runs_csv(true)
        .replace("policy,flock.n", "field,policy,flock.n")
        .lines()
        .map(|l| {
            let first = l.split(',').next().unwrap_or("");
            if first.parse::<usize>().is_ok() {
                // cell,run,seed,<field>,policy,…
                let mut f: Vec<&str> = l.split(',').collect();
                f.insert(3, "open");
                f.join(",")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n";
    let dir = scratch("single-valued", &csv);
    report(&dir).unwrap();
    for metric in ["steps", "success"] {
        let svg = std::fs::read_to_string(dir.join(format!("chart-flock.n-{metric}.svg"))).unwrap();
        assert!(svg.contains("field = open"), "{metric}: {svg}");
    }
    assert!(
        !dir.join("chart-field-steps.svg").exists(),
        "one value: no chart of its own"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
