//! Criterion benches of the tuning on 6-DoF tasks: the region bounds alone, and the
//! whole `tune` (bounds, gain search, self-consistency loop) as `robofmu tune --search`
//! runs it. Target: under 2 s per run in release.

#[path = "../tests/tuning_cases/mod.rs"]
mod tuning_cases;

use criterion::{Criterion, criterion_group, criterion_main};
use robofmu::progress::Silent;
use robofmu::tuning::{GainChoice, Sampling, TuneProblem, tune};
use std::hint::black_box;
use std::time::Duration;
use tuning_cases::{puma, ur5};

fn tuning(c: &mut Criterion) {
    // Each task with the z0 it is tuned for.
    let tasks = [("puma560_position", puma(), 1e-4), ("ur5_pose", ur5(), 1e-3)];
    let mut group = c.benchmark_group("tuning");
    group.sample_size(10).measurement_time(Duration::from_secs(5));
    for (name, case, z0) in &tasks {
        group.bench_function(format!("bounds/{name}"), |b| b.iter(|| case.bounds()));
        let problem = TuneProblem {
            robot: &case.robot,
            space: case.space,
            trajectory: &case.trajectory,
            q0: case.q0.clone(),
            z0: *z0,
            tube_radius: case.tube,
            sampling: Sampling::default(),
            gains: GainChoice::Search { c_target: None },
            first_bounds: None,
        };
        group.bench_function(format!("tune_search/{name}"), |b| {
            b.iter(|| tune(black_box(&problem), &mut Silent).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, tuning);
criterion_main!(benches);
