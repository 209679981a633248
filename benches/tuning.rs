//! Criterion benches of the tuning on 6-DoF tasks: the region bounds alone, and the
//! whole `tune` (bounds, gain search, self-consistency loop) as `robofmu tune --search`
//! runs it. Target: under 2 s per run in release.

use criterion::{Criterion, criterion_group, criterion_main};
use robofmu::Robot;
use robofmu::control::trajectory::Trajectory;
use robofmu::kinematics::TaskSpace;
use robofmu::progress::Silent;
use robofmu::tuning::{GainChoice, Sampling, TuneProblem, region_bounds, tune};
use std::hint::black_box;
use std::time::Duration;

struct Task {
    name: &'static str,
    robot: Robot,
    space: TaskSpace,
    trajectory: Trajectory,
    q0: Vec<f64>,
    z0: f64,
}

fn task(name: &'static str, urdf: &str, space: &str, spec: &str, q0: &[f64], z0: f64) -> Task {
    let robot = Robot::from_urdf_file(format!("{}/{urdf}", env!("CARGO_MANIFEST_DIR")), None).unwrap();
    let space: TaskSpace = space.parse().unwrap();
    Task {
        name,
        trajectory: Trajectory::parse(spec, space.dim()).unwrap(),
        robot,
        space,
        q0: q0.to_vec(),
        z0,
    }
}

const TUBE: f64 = 0.05;

fn tuning(c: &mut Criterion) {
    let tasks = [
        task(
            "puma560_position",
            "robots/puma560.urdf",
            "position",
            "shape=circle;x0=0.5,-0.15,0.5;radius=0.05;period=4;axes=1,2",
            &[0.0, 0.3, -0.5, 0.0, 0.5, 0.0],
            1e-4,
        ),
        task(
            "ur5_pose",
            "robots/ur5.urdf",
            "pose",
            "shape=circle;x0=0.6,0.1,0.3,-3.1,0,-1.57;radius=0.05;period=4;axes=1,2",
            &[0.0, -1.2, 1.5, -1.9, -1.57, 0.0],
            1e-3,
        ),
    ];
    let mut group = c.benchmark_group("tuning");
    group.sample_size(10).measurement_time(Duration::from_secs(5));
    for t in &tasks {
        group.bench_function(format!("bounds/{}", t.name), |b| {
            b.iter(|| {
                region_bounds(
                    &t.robot,
                    t.space,
                    &t.trajectory,
                    TUBE,
                    &t.q0,
                    &Sampling::default(),
                    &mut Silent,
                )
                .unwrap()
            })
        });
        let problem = TuneProblem {
            robot: &t.robot,
            space: t.space,
            trajectory: &t.trajectory,
            q0: t.q0.clone(),
            z0: t.z0,
            tube_radius: TUBE,
            sampling: Sampling::default(),
            gains: GainChoice::Search,
        };
        group.bench_function(format!("tune_search/{}", t.name), |b| {
            b.iter(|| tune(black_box(&problem), &mut Silent).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, tuning);
criterion_main!(benches);
