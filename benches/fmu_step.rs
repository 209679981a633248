//! ns per communication step of each FMU, driven in-process through the FMI 2.0 C
//! API at a 1 ms step: set the inputs, fmi2DoStep, get the outputs. The first input
//! changes every step (by 1e-6), as in a closed loop, so that nothing a unit caches
//! for unchanged inputs is timed.
//!
//! ROBOFMU_BENCH_CHAINS="2,6,..." adds the Manipulator and Rmrc of the seeded chains of
//! tests/common/random_chain.rs (position task; planar-xy for fewer than 3 joints) as
//! `chain<n>_fmu`, and writes the heap every unit's instance holds after initialization
//! to target/bench/instance_bytes.txt (`chain<n>/<unit> <bytes>` per line).

mod common;
#[path = "../tests/common/counting_allocator.rs"]
mod counting_allocator;
#[path = "../tests/common/fmu.rs"]
mod fmu;
#[path = "../tests/common/random_chain.rs"]
mod random_chain;

use counting_allocator::{Counting, held_bytes};
use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, criterion_group, criterion_main};
use fmu::{Slave, Unpacked, hot_path};
use robofmu::Robot;
use robofmu::contract::UnitKind;
use robofmu::defaults::loop_defaults;
use robofmu::kinematics::TaskSpace;
use std::fmt::Write;
use std::hint::black_box;

// Counts the heap an instance holds; the timed steps allocate nothing (tests/fmi2_no_allocation.rs).
#[global_allocator]
static GLOBAL: Counting = Counting;

/// Times set inputs, fmi2DoStep, get outputs of `slave` at the hot path's inputs for `q`.
fn bench_step(
    group: &mut BenchmarkGroup<'_, WallTime>,
    fmu: &Unpacked,
    slave: &Slave,
    unit: UnitKind,
    m: usize,
    q: &[f64],
) {
    let (inputs, mut values, outputs) = hot_path(fmu, unit, q.len(), m, q);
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
        let mut group = c.benchmark_group(format!("{name}_fmu"));
        for unit in UnitKind::ALL {
            let fmu = Unpacked::export(&robot, &text, unit, task, "bench");
            let slave = fmu.instantiate(&format!("bench-{name}-{unit}"));
            slave.initialize(0.0);
            bench_step(&mut group, &fmu, &slave, unit, task.dim(), &q);
        }
        group.finish();
    }
    chains(c);
}

/// An initialized instance of `fmu` and the heap it holds, less its log lines (which
/// this harness keeps, not the instance).
fn initialized_instance(fmu: &Unpacked, name: &str) -> (Slave, usize) {
    let lines = {
        let mut log = fmu::LOG.lock().unwrap();
        log.reserve(16);
        log.len()
    };
    let before = held_bytes();
    let slave = fmu.instantiate(name);
    slave.initialize(0.0);
    let held = held_bytes() - before;
    let logged: usize = fmu::LOG.lock().unwrap()[lines..]
        .iter()
        .map(|(name, _, message)| name.capacity() + message.capacity())
        .sum();
    (slave, held - logged)
}

fn chains(c: &mut Criterion) {
    let sizes = common::chain_sizes();
    if sizes.is_empty() {
        return;
    }
    let mut memory = String::new();
    for joints in sizes {
        let name = format!("chain{joints}");
        let text = random_chain::random_chain(joints, joints as u64);
        let robot = Robot::from_urdf_str(&text, None).unwrap();
        let task = if joints >= 3 {
            TaskSpace::Position
        } else {
            TaskSpace::Planar([0, 1])
        };
        // The export's start, away from singularities, for Rmrc's q.
        let parameters = loop_defaults(&robot, task, None, 1e-3).unwrap().parameters;
        let mut group = c.benchmark_group(format!("{name}_fmu"));
        for unit in UnitKind::ALL {
            let fmu = Unpacked::export_with(&robot, &text, unit, task, parameters.clone(), &name);
            // A first instance sets up whatever a process does once.
            drop(fmu.instantiate(&format!("bench-{name}-{unit}-first")));
            let (slave, bytes) = initialized_instance(&fmu, &format!("bench-{name}-{unit}"));
            let _ = writeln!(memory, "{name}/{unit} {bytes}");
            if matches!(unit, UnitKind::Manipulator | UnitKind::Rmrc) {
                bench_step(&mut group, &fmu, &slave, unit, task.dim(), &parameters.q0);
            }
        }
        group.finish();
    }
    std::fs::write(common::output_dir().join("instance_bytes.txt"), memory).unwrap();
}

criterion_group!(benches, steps);
criterion_main!(benches);
