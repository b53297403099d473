//! Wall-clock benchmarks of the path sampler (criterion).
//!
//! `cargo bench -p shepherd-geom --bench sample_path -- --warm-up-time 1 --measurement-time 3`

// criterion's `criterion_group!` generates an undocumented `pub fn benches`.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use shepherd_geom::{CubicSpline, PathSampler, Vec2};
use std::hint::black_box;

mod support;

fn bench(c: &mut Criterion) {
    let mut path = support::PaperPath::new().unwrap();
    c.bench_function("sample_path_d3_p100", |b| b.iter(|| path.sample().unwrap()));
    c.bench_function("path_length_d3_p100", |b| b.iter(|| path.length().unwrap()));
    // For comparison: the general route (build two splines, evaluate 100 points each).
    let sampler = &path.sampler;
    let knots = sampler.knots().to_vec();
    let (xs, ys) = path.coordinates();
    let mut out = vec![Vec2::ZERO; sampler.samples()];
    c.bench_function("general_spline_d3_p100", |b| {
        b.iter(|| {
            let sx = CubicSpline::new(&knots, black_box(&xs)).unwrap();
            let sy = CubicSpline::new(&knots, black_box(&ys)).unwrap();
            for (o, &t) in out.iter_mut().zip(sampler.params()) {
                *o = Vec2::new(sx.value(t), sy.value(t));
            }
            black_box(&out);
        })
    });
    c.bench_function("sampler_new_d3_p100", |b| {
        b.iter(|| PathSampler::new(black_box(3)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
