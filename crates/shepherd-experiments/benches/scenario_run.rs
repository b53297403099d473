//! Criterion benches of the experiment layer: parsing and validating a scenario file, and one
//! whole Table 2 run with each policy (what `shepherd reproduce` spends its time on).
//!
//! `cargo bench -p shepherd-experiments --bench scenario_run`

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use shepherd_experiments::scenario::builtin;
use shepherd_experiments::{run_one, PolicyKind, Scenario};
use shepherd_flock::NoRecorder;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let text = include_str!("../../../configs/table2-13-large.toml");
    c.bench_function("experiments/parse_table2_13_large", |b| {
        b.iter(|| Scenario::from_toml_str(black_box(text), "configs/table2-13-large.toml"))
    });

    let mut group = c.benchmark_group("experiments/table2_13_large_n20_run0");
    group.sample_size(10);
    let base = builtin::table2("13 large").expect("built-in scenario");
    for policy in [PolicyKind::Unswdst, PolicyKind::Unswdst1] {
        let scenario = base.clone().with_n(20).with_policy(policy);
        group.bench_function(format!("{policy:?}").to_lowercase(), |b| {
            b.iter(|| run_one(&scenario, 0, &mut NoRecorder).expect("valid scenario"))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
