//! Section fit and resampling on the peer comparison's cases (`cargo bench --bench spline`).

use criterion::{Criterion, criterion_group, criterion_main};
use hullfit::shapes::peer_cases;
use hullfit::spline::fit::{ControlPoints, FitSettings, fit_section};
use std::hint::black_box;

fn fits(c: &mut Criterion) {
    let mut group = c.benchmark_group("fit");
    for case in peer_cases() {
        let defaults = FitSettings::default();
        group.bench_function(format!("default/{}", case.name), |b| {
            b.iter(|| fit_section(black_box(&case.points), &case.knuckles, &defaults).unwrap())
        });
        let interp = FitSettings {
            control_points: ControlPoints::Count(case.points.len()),
            smoothing: 0.0,
            ..FitSettings::default()
        };
        group.bench_function(format!("interp/{}", case.name), |b| {
            b.iter(|| fit_section(black_box(&case.points), &case.knuckles, &interp).unwrap())
        });
    }
    group.finish();
}

fn resample(c: &mut Criterion) {
    let mut group = c.benchmark_group("resample1000");
    for case in peer_cases() {
        let fit = fit_section(&case.points, &case.knuckles, &FitSettings::default()).unwrap();
        let mut out = Vec::with_capacity(1001);
        group.bench_function(case.name, |b| {
            b.iter(|| fit.section.resample_into(black_box(1000), &mut out))
        });
    }
    group.finish();
}

criterion_group!(benches, fits, resample);
criterion_main!(benches);
