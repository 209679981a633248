//! Criterion benches of every dynamics and kinematics algorithm, cycling over 64
//! seeded states per robot. The states are written to target/bench/states_<name>.txt
//! ($CARGO_TARGET_DIR/bench when it is set)
//! so that scripts/bench times Pinocchio on exactly the same inputs.
//!
//! ROBOFMU_BENCH_ROBOTS="name=urdf@tip;..." picks the robots
//! (default: ur5=robots/ur5.urdf@tool0). ROBOFMU_BENCH_CHAINS="2,6,..." adds the seeded
//! chains of tests/common/random_chain.rs with those numbers of joints, as robots
//! `chain<n>`, their URDFs written beside the states (chain<n>.urdf).

mod common;
#[path = "../tests/common/random_chain.rs"]
mod random_chain;

use criterion::{Criterion, criterion_group, criterion_main};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use robofmu::dynamics::{aba, coriolis_matrix, crba, gravity, rnea};
use robofmu::kinematics::{forward_kinematics, jacobian};
use robofmu::{Robot, Workspace};
use std::fmt::Write;
use std::hint::black_box;
use std::path::{Path, PathBuf};

const STATES: usize = 64;

struct State {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    tau: Vec<f64>,
}

fn states(robot: &Robot) -> Vec<State> {
    let mut rng = StdRng::seed_from_u64(2026);
    let mut uniform = |lo: f64, hi: f64| rng.random_range(lo..hi);
    (0..STATES)
        .map(|_| {
            let q = robot
                .joints
                .iter()
                .map(|j| {
                    let l = &j.limits;
                    if l.has_position_limits() {
                        uniform(l.lower, l.upper)
                    } else {
                        uniform(-std::f64::consts::PI, std::f64::consts::PI)
                    }
                })
                .collect();
            let n = robot.dof();
            State {
                q,
                qd: (0..n).map(|_| uniform(-2.0, 2.0)).collect(),
                qdd: (0..n).map(|_| uniform(-5.0, 5.0)).collect(),
                tau: (0..n).map(|_| uniform(-20.0, 20.0)).collect(),
            }
        })
        .collect()
}

fn write_states(name: &str, urdf: &Path, robot: &Robot, states: &[State]) {
    let mut text = String::new();
    let _ = writeln!(
        text,
        "urdf {}",
        urdf.canonicalize().expect("the URDF exists").display()
    );
    let _ = writeln!(text, "tip {}", robot.tip_link);
    let joints: Vec<&str> = robot.joints.iter().map(|j| j.name.as_str()).collect();
    let _ = writeln!(text, "joints {}", joints.join(" "));
    for s in states {
        let values: Vec<String> = [&s.q, &s.qd, &s.qdd, &s.tau]
            .iter()
            .flat_map(|v| v.iter())
            .map(|v| format!("{v:e}"))
            .collect();
        let _ = writeln!(text, "state {}", values.join(" "));
    }
    // Where scripts/bench's Pinocchio side reads them.
    std::fs::write(common::output_dir().join(format!("states_{name}.txt")), text).unwrap();
}

fn robots() -> Vec<(String, PathBuf, String)> {
    let spec = std::env::var("ROBOFMU_BENCH_ROBOTS").unwrap_or_else(|_| "ur5=robots/ur5.urdf@tool0".into());
    let chains = common::chain_sizes().into_iter().map(|joints| {
        let urdf = common::output_dir().join(format!("chain{joints}.urdf"));
        std::fs::write(&urdf, random_chain::random_chain(joints, joints as u64)).unwrap();
        (format!("chain{joints}"), urdf, "tool".to_owned())
    });
    spec.split(';')
        .filter(|entry| !entry.trim().is_empty())
        .map(|entry| {
            let (name, rest) = entry
                .split_once('=')
                .expect("ROBOFMU_BENCH_ROBOTS entries are name=urdf@tip");
            let (urdf, tip) = rest
                .split_once('@')
                .expect("ROBOFMU_BENCH_ROBOTS entries are name=urdf@tip");
            (
                name.trim().to_owned(),
                Path::new(env!("CARGO_MANIFEST_DIR")).join(urdf.trim()),
                tip.trim().to_owned(),
            )
        })
        .chain(chains)
        .collect()
}

/// Times `f` on the next state at every iteration.
fn bench_cycling(
    c: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: &str,
    states: &[State],
    mut f: impl FnMut(&State),
) {
    let mut k = 0;
    c.bench_function(id, |b| {
        b.iter(|| {
            k = (k + 1) % STATES;
            f(black_box(&states[k]));
        })
    });
}

fn algorithms(c: &mut Criterion) {
    for (name, urdf, tip) in robots() {
        let robot = Robot::from_urdf_file(&urdf, Some(&tip)).unwrap_or_else(|e| panic!("{e}"));
        let states = states(&robot);
        write_states(&name, &urdf, &robot, &states);
        let mut ws = Workspace::new(&robot);
        let mut group = c.benchmark_group(&name);
        let r = &robot;
        bench_cycling(&mut group, "rnea", &states, |s| {
            black_box(rnea(r, &mut ws, &s.q, &s.qd, &s.qdd));
        });
        bench_cycling(&mut group, "crba", &states, |s| {
            black_box(crba(r, &mut ws, &s.q));
        });
        bench_cycling(&mut group, "coriolis", &states, |s| {
            black_box(coriolis_matrix(r, &mut ws, &s.q, &s.qd));
        });
        bench_cycling(&mut group, "gravity", &states, |s| {
            black_box(gravity(r, &mut ws, &s.q));
        });
        bench_cycling(&mut group, "aba", &states, |s| {
            black_box(aba(r, &mut ws, &s.q, &s.qd, &s.tau));
        });
        bench_cycling(&mut group, "fk", &states, |s| {
            forward_kinematics(r, &mut ws, &s.q);
            black_box(&ws.tip_placement);
        });
        bench_cycling(&mut group, "jacobian", &states, |s| {
            black_box(jacobian(r, &mut ws, &s.q));
        });
        group.finish();
    }
}

criterion_group!(benches, algorithms);
criterion_main!(benches);
