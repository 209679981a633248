//! ns per communication step of each FMU, driven in-process through the FMI 2.0 C
//! API at a 1 ms step: set the inputs, fmi2DoStep, get the outputs. The first input
//! changes every step (by 1e-6), as in a closed loop, so that nothing a unit caches
//! for unchanged inputs is timed.

#[path = "../tests/common/fmu.rs"]
mod fmu;

use criterion::{Criterion, criterion_group, criterion_main};
use fmu::{Unpacked, hot_path};
use robofmu::Robot;
use robofmu::contract::UnitKind;
use robofmu::kinematics::TaskSpace;
use std::hint::black_box;

fn steps(c: &mut Criterion) {
    let read = |file: &str| {
        std::fs::read_to_string(format!("{}/robots/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap()
    };
    let robots = [
        (
            "puma560",
            read("puma560.urdf"),
            TaskSpace::Pose,
            vec![0.1, 0.6, -2.0, 0.3, 0.5, -0.2],
        ),
        (
            "ur5",
            read("ur5.urdf"),
            TaskSpace::Pose,
            vec![0.1, -1.0, 1.2, -0.4, 1.1, 0.3],
        ),
        (
            "cicese_2dof",
            read("cicese_2dof.urdf"),
            TaskSpace::Planar([0, 2]),
            vec![0.4, 0.6],
        ),
    ];
    for (name, text, task, q) in robots {
        let robot = Robot::from_urdf_str(&text, None).unwrap();
        let (n, m) = (robot.dof(), task.dim());
        let mut group = c.benchmark_group(format!("{name}_fmu"));
        for unit in UnitKind::ALL {
            let fmu = Unpacked::export(&robot, &text, unit, task, "bench");
            let slave = fmu.instantiate(&format!("bench-{name}-{unit}"));
            slave.initialize(0.0);
            let (inputs, mut values, outputs) = hot_path(&fmu, unit, n, m, &q);
            let mut out = vec![0.0; outputs.len()];
            let mut k = 0u64;
            let first = values.first().copied().unwrap_or_default();
            group.bench_function(unit.to_string(), |b| {
                b.iter(|| {
                    if let Some(v) = values.first_mut() {
                        *v = first + 1e-6 * (k % 2) as f64;
                    }
                    slave.set(&inputs, black_box(&values));
                    slave.step(k as f64 * 1e-3, 1e-3);
                    slave.get(&outputs, &mut out);
                    k += 1;
                    black_box(&out);
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, steps);
criterion_main!(benches);
