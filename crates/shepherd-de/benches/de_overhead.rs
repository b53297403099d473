//! The optimiser's own cost per trial: one whole run (D = 6, population 30, 150 generations) on a
//! trivial problem. Criterion's throughput is in trials; ns per trial = run time / 4500.

#![allow(missing_docs)] // criterion_group! generates an undocumented function

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};

mod support;

fn overhead(c: &mut Criterion) {
    let de = support::paper_de();
    let trials = de.population() * de.max_generations().expect("a generation limit");
    let mut group = c.benchmark_group("de");
    group.throughput(Throughput::Elements(trials as u64));
    let mut seed = 0u64;
    group.bench_function("overhead_d6_pop30_gen150", |b| {
        b.iter(|| {
            seed = seed.wrapping_add(1);
            black_box(
                de.solve(black_box(&support::SumOfX), seed)
                    .expect("infallible"),
            )
        })
    });
    group.finish();
}

criterion_group!(benches, overhead);
criterion_main!(benches);
