//! Seeded serial chains of revolute joints with random axes, offsets and inertias, for
//! the identity tests and for the benches of cost against chain size (scripts/bench
//! --scaling, which has robofmu and Pinocchio read the same URDF).

#![allow(dead_code)]

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;
use std::fmt::Write;

/// The URDF of a chain `base`, `link1` .. `link<joints>`, `tool` on revolute joints
/// `joint1` .. `joint<joints>` (limits +-2.5 rad) and a fixed one to the massless `tool`,
/// whose origin is off the last axis (as an arm's flange is), so that every joint moves
/// it. Each joint sits at a random offset (every coordinate in [-0.1, 0.1] m, plus 0.1 m
/// along z, and a random rpy) turning about a random unit axis; each link has a mass in
/// [0.5, 2] kg, its centre of mass within 0.1 m, and principal moments in [0.01, 0.02)
/// kg m^2 (so the triangle inequality holds) about randomly turned axes. The same
/// `joints` and `seed` give the same file.
pub fn random_chain(joints: usize, seed: u64) -> String {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut uniform = |lo: f64, hi: f64| rng.random_range(lo..hi);
    let offset = |uniform: &mut dyn FnMut(f64, f64) -> f64| {
        [uniform(-0.1, 0.1), uniform(-0.1, 0.1), 0.1 + uniform(-0.1, 0.1)]
    };
    let mut urdf = format!("<robot name=\"chain{joints}\">\n  <link name=\"base\"/>\n");
    for i in 1..=joints {
        let xyz = offset(&mut uniform);
        let rpy = [uniform(-PI, PI), uniform(-PI, PI), uniform(-PI, PI)];
        // A point of the cube kept only inside the unit ball: a uniform direction.
        let axis = loop {
            let a = [uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0)];
            let norm = a.iter().map(|x| x * x).sum::<f64>().sqrt();
            if (0.1..=1.0).contains(&norm) {
                break a.map(|x| x / norm);
            }
        };
        let mass = uniform(0.5, 2.0);
        let com = [uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.1, 0.1)];
        let turn = [uniform(-PI, PI), uniform(-PI, PI), uniform(-PI, PI)];
        let moments = [uniform(0.01, 0.02), uniform(0.01, 0.02), uniform(0.01, 0.02)];
        let parent = if i == 1 {
            "base".to_owned()
        } else {
            format!("link{}", i - 1)
        };
        let _ = write!(
            urdf,
            "  <joint name=\"joint{i}\" type=\"revolute\">\n    <parent link=\"{parent}\"/>\n    \
             <child link=\"link{i}\"/>\n    <origin xyz=\"{}\" rpy=\"{}\"/>\n    <axis xyz=\"{}\"/>\n    \
             <limit lower=\"-2.5\" upper=\"2.5\" effort=\"1000\" velocity=\"3\"/>\n  </joint>\n  \
             <link name=\"link{i}\">\n    <inertial>\n      <origin xyz=\"{}\" rpy=\"{}\"/>\n      \
             <mass value=\"{mass:e}\"/>\n      <inertia ixx=\"{:e}\" ixy=\"0\" ixz=\"0\" iyy=\"{:e}\" \
             iyz=\"0\" izz=\"{:e}\"/>\n    </inertial>\n  </link>\n",
            triple(xyz),
            triple(rpy),
            triple(axis),
            triple(com),
            triple(turn),
            moments[0],
            moments[1],
            moments[2],
        );
    }
    let _ = write!(
        urdf,
        "  <joint name=\"tool_joint\" type=\"fixed\">\n    <parent link=\"link{joints}\"/>\n    \
         <child link=\"tool\"/>\n    <origin xyz=\"{}\"/>\n  </joint>\n  <link name=\"tool\"/>\n",
        triple(offset(&mut uniform))
    );
    urdf + "</robot>\n"
}

/// Three numbers as URDF writes them, each exact (Rust's shortest round trip).
fn triple(v: [f64; 3]) -> String {
    format!("{:e} {:e} {:e}", v[0], v[1], v[2])
}
