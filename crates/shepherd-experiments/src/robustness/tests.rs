//! The suite's tests: the generator's rules and determinism (also over random base seeds),
//! thread-count independence, and the report's shape and sums on small suites (the CI size
//! among them).

use super::*;
use crate::PolicyKind;

#[test]
fn robustness_generator_rules_hold_for_the_first_60_layouts() {
    let layouts = random_layouts(DEFAULT_BASE_SEED, 60);
    let mut dropped = 0;
    for l in &layouts {
        check_random_layout(l).unwrap();
        assert_eq!(l.name, format!("{:02}-{}", l.index, l.class));
        dropped += l.wanted - l.obstacles.len();
        // Few obstacles are dropped: each class has roughly the count it drew.
        assert!(
            l.obstacles.len() * 10 >= l.wanted * 7,
            "{}: {} of {}",
            l.name,
            l.obstacles.len(),
            l.wanted
        );
        match l.class {
            LayoutClass::NearGoal => assert!(l.near_goal() >= 2, "{}", l.name),
            LayoutClass::Dense => {
                // Gaps down to the dog's body: some pair is within 3.
                let tight = l.obstacles.iter().enumerate().any(|(i, a)| {
                    l.obstacles[..i]
                        .iter()
                        .any(|b| a.center.distance(b.center) - a.radius - b.radius < 3.0)
                });
                assert!(tight, "{}", l.name);
            }
            _ => {}
        }
    }
    for class in LayoutClass::ALL {
        assert_eq!(layouts.iter().filter(|l| l.class == class).count(), 12);
    }
    eprintln!("60 layouts, {dropped} obstacles dropped");
}

#[test]
fn robustness_layouts_are_deterministic() {
    for i in [0, 1, 7, 33] {
        assert_eq!(random_layout(5, i), random_layout(5, i));
    }
    assert_ne!(random_layout(5, 0).obstacles, random_layout(6, 0).obstacles);
    assert_ne!(random_layout(5, 0).obstacles, random_layout(5, 5).obstacles);
    assert_eq!(random_layouts(5, 3)[2], random_layout(5, 2));
}

mod props {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]
        #[test]
        fn robustness_generator_invariants_hold_for_any_seed(
            base in any::<u64>(),
            index in 0usize..200,
        ) {
            let l = random_layout(base, index);
            prop_assert!(check_random_layout(&l).is_ok(), "{:?}", check_random_layout(&l));
            prop_assert_eq!(l.class, LayoutClass::of_index(index));
            prop_assert!(!l.obstacles.is_empty());
            prop_assert_eq!(&random_layout(base, index), &l);
        }
    }
}

fn tiny(entries: Vec<SuiteEntry>) -> SuiteSpec {
    SuiteSpec {
        layouts: 2,
        seeds: 1,
        ns: vec![20],
        entries,
        ..SuiteSpec::full()
    }
}

#[test]
fn robustness_report_is_identical_for_1_and_2_threads() {
    let spec = tiny(SuiteSpec::all_policies());
    let in_pool = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| run_suite(&spec, |_, _| {}).unwrap())
    };
    let one = in_pool(1);
    let two = in_pool(2);
    assert_eq!(one, two);
    assert_eq!(one.to_json(), two.to_json());
    assert_eq!(suite_markdown(&one), suite_markdown(&two));
}

#[test]
fn robustness_entries_meet_the_same_flocks() {
    let spec = tiny(vec![
        SuiteEntry::policy(PolicyKind::Unswdst),
        SuiteEntry::policy(PolicyKind::Strombom),
    ]);
    let r = run_suite(&spec, |_, _| {}).unwrap();
    assert_eq!(r.runs.len(), 4);
    for pair in r.runs.chunks(2) {
        assert_eq!(pair[0].seed, pair[1].seed);
        assert_eq!(
            pair[0].seed,
            suite_run_seed(spec.base_seed, pair[0].layout, 20, 0)
        );
        assert_ne!(pair[0].entry, pair[1].entry);
    }
    assert_ne!(r.runs[0].seed, r.runs[2].seed);
}

/// Every total is the sum (or max, or success-weighted mean) of its per-layout rows.
fn assert_totals_are_the_rows_sums(r: &SuiteReport) {
    for t in &r.totals {
        let rows: Vec<&LayoutRow> = r
            .rows
            .iter()
            .filter(|x| x.n == t.n && x.entry == t.entry)
            .collect();
        assert_eq!(rows.len(), r.spec.layouts);
        let sum = |f: fn(&Aggregate) -> usize| rows.iter().map(|x| f(&x.stats)).sum::<usize>();
        let max = |f: fn(&Aggregate) -> u64| rows.iter().map(|x| f(&x.stats)).max().unwrap();
        let a = &t.stats;
        assert_eq!(a.runs, sum(|s| s.runs));
        assert_eq!(a.runs, r.spec.layouts * r.spec.seeds);
        assert_eq!(a.successes, sum(|s| s.successes));
        assert_eq!(a.stalled_runs, sum(|s| s.stalled_runs));
        assert_eq!(a.longest_stall, max(|s| s.longest_stall));
        assert_eq!(a.max_steps, max(|s| s.max_steps));
        assert_eq!(a.longest_stop_hold, max(|s| s.longest_stop_hold));
        let weighted: f64 = rows
            .iter()
            .filter_map(|x| x.stats.mean_steps.map(|m| m * x.stats.successes as f64))
            .sum();
        match a.mean_steps {
            Some(m) => assert!((m - weighted / a.successes as f64).abs() < 1e-9),
            None => assert_eq!(a.successes, 0),
        }
        assert!((t.success_pct - a.success_pct()).abs() < 1e-12);
    }
}

/// The CI size: 5 layouts (every class) × 2 seeds × N = 20 × the five entries (the three
/// policies and the two reactive ones with navigation).
#[test]
fn robustness_ci_suite_has_the_reports_shape() {
    let spec = SuiteSpec::ci();
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let r = run_suite(&spec, |done, total| {
        assert!(done >= 1 && done <= total && total == 50);
        calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(calls.into_inner(), 50);
    assert_eq!(r.runs.len(), 50);
    assert_eq!(r.rows.len(), 5 * 5);
    assert_eq!(r.totals.len(), 5);
    assert_eq!(r.layouts.len(), 5);
    for class in LayoutClass::ALL {
        assert!(r.layouts.iter().any(|l| l.class == class));
    }
    assert_totals_are_the_rows_sums(&r);
    // Rows in (layout, N, entry) order, runs in (layout, N, entry, seed) order.
    for (i, row) in r.rows.iter().enumerate() {
        assert_eq!(row.layout, i / 5);
        assert_eq!(row.entry, spec.entries[i % 5].label);
        let runs = &r.runs[2 * i..2 * i + 2];
        assert!(runs
            .iter()
            .all(|x| x.layout == row.layout && x.entry == row.entry));
        assert_eq!(Aggregate::of(runs), row.stats);
    }
    // Every run measured its stall (the dog moves at first, so no run stalls throughout).
    for run in &r.runs {
        assert!(run.longest_stall < run.steps, "{run:?}");
        assert!(run.steps <= 630 + 20 * 20);
    }
    let a = r.acceptance.as_ref().unwrap();
    assert_eq!(a.entry, "unswdst1");
    assert_eq!(a.baseline.as_deref(), Some("unswdst"));
    let md = suite_markdown(&r);
    let summary = md.find("## Summary").unwrap();
    assert!(summary < md.find("## Per layout").unwrap());
    assert!(md.contains("| unswdst1 | 20 |"), "{md}");
    let per_layout = &md[md.find("## Per layout").unwrap()..];
    assert_eq!(per_layout.matches("| 04-mixed |").count(), 5);
    assert!(md.contains("## Acceptance"));
    // The JSON reads back (floats up to serde_json's parsing, which may differ in the last
    // bit).
    let back: SuiteReport = serde_json::from_str(&r.to_json()).unwrap();
    assert_eq!(
        (&back.spec, &back.rows, &back.totals),
        (&r.spec, &r.rows, &r.totals)
    );
    assert_eq!(back.acceptance, r.acceptance);
    assert_eq!(back.runs.len(), r.runs.len());
}

#[test]
fn robustness_variant_entries_patch_their_scenarios() {
    let base = base_scenario(shepherd_flock::ModelKind::Strombom).unwrap();
    let layout = random_layout(1, 3);
    let v = SuiteEntry::variant("restarts3", PolicyKind::Unswdst1, |s| {
        s.planner.stage1_restarts = 3;
    });
    let s = layout_scenario(&base, &layout, 80, &v, 4).unwrap();
    assert_eq!(s.planner.stage1_restarts, 3);
    assert_eq!((s.flock.n, s.runs, s.policy), (80, 4, PolicyKind::Unswdst1));
    assert_eq!(s.obstacles, layout.obstacles);
    let plain = layout_scenario(
        &base,
        &layout,
        80,
        &SuiteEntry::policy(PolicyKind::Unswdst1),
        4,
    )
    .unwrap();
    assert_eq!(plain.planner, base.planner);
    assert!(format!("{v:?}").contains("restarts3"));
    // A patch that breaks the scenario is an error naming the layout and the entry.
    let broken = SuiteEntry::variant("broken", PolicyKind::Unswdst, |s| s.flock.n = 0);
    let e = layout_scenario(&base, &layout, 20, &broken, 1).unwrap_err();
    assert!(
        e.to_string().contains(&layout.name) && e.to_string().contains("broken"),
        "{e}"
    );
    // The validation issue is the typed source, not a copy in the message.
    let issue = std::error::Error::source(&e)
        .and_then(|c| c.downcast_ref::<shepherd_scenario::Issue>())
        .expect("the issue as source");
    assert_eq!(issue.field, "flock.n");
    assert!(!e.to_string().contains("flock.n"), "{e}");
    // The authors' model's base scene.
    let a = base_scenario(shepherd_flock::ModelKind::Authors).unwrap();
    assert_eq!(a.model.kind, shepherd_flock::ModelKind::Authors);
}

#[test]
fn robustness_bad_specs_are_errors() {
    let ok = tiny(SuiteSpec::all_policies());
    ok.validate().unwrap();
    let cases = [
        SuiteSpec {
            layouts: 0,
            ..ok.clone()
        },
        SuiteSpec {
            seeds: 0,
            ..ok.clone()
        },
        SuiteSpec {
            ns: vec![],
            ..ok.clone()
        },
        SuiteSpec {
            ns: vec![20, 20],
            ..ok.clone()
        },
        SuiteSpec {
            ns: vec![0],
            ..ok.clone()
        },
        SuiteSpec {
            entries: vec![],
            ..ok.clone()
        },
        SuiteSpec {
            entries: vec![
                SuiteEntry::policy(PolicyKind::Unswdst),
                SuiteEntry::policy(PolicyKind::Unswdst),
            ],
            ..ok.clone()
        },
        SuiteSpec {
            layouts: usize::MAX,
            ..ok.clone()
        },
    ];
    for spec in cases {
        let e = run_suite(&spec, |_, _| {}).unwrap_err();
        assert!(matches!(e, SuiteError::Spec(_)), "{e}");
    }
    assert_eq!(SuiteSpec::full().total_runs(), 2500);
}
