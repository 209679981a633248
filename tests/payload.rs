//! A payload given to the plant as parameters (mass, centre of mass and inertia in the
//! tip frame) moves the arm exactly as the same body written into the URDF as a link
//! fixed to the tip does, in both plants.

mod common;

use common::fmu::{Unpacked, assert_logged, log_of, vrs};
use robofmu::Robot;
use robofmu::contract::UnitKind;
use robofmu::fmi2::types::Status;
use robofmu::kinematics::TaskSpace;

const MASS: f64 = 2.5;
const COM: [f64; 3] = [0.02, -0.01, 0.08];
/// ixx, iyy, izz, ixy, ixz, iyz about the centre of mass.
const INERTIA: [f64; 6] = [0.011, 0.013, 0.006, 0.001, -0.0005, 0.0008];

fn with_payload_link(urdf: &str) -> String {
    let [ixx, iyy, izz, ixy, ixz, iyz] = INERTIA;
    let [x, y, z] = COM;
    let link = format!(
        r#"<link name="payload"><inertial><origin xyz="{x} {y} {z}"/><mass value="{MASS}"/><inertia ixx="{ixx}" ixy="{ixy}" ixz="{ixz}" iyy="{iyy}" iyz="{iyz}" izz="{izz}"/></inertial></link>
  <joint name="payload_joint" type="fixed"><parent link="tool0"/><child link="payload"/></joint>
</robot>"#
    );
    urdf.replace("</robot>", &link)
}

#[test]
fn a_payload_parameter_is_a_link_fixed_to_the_tip() {
    let urdf = robofmu::model::DEFAULT_ROBOT_URDF;
    let loaded = with_payload_link(urdf);
    let mut carrying = Robot::from_urdf_str(&loaded, Some("tool0")).unwrap();
    carrying
        .apply_drive_file(robofmu::model::DEFAULT_ROBOT_DRIVES)
        .unwrap();
    for unit in [UnitKind::Manipulator, UnitKind::DrivenManipulator] {
        let plain = Unpacked::export(
            &Robot::default_robot(),
            urdf,
            unit,
            TaskSpace::Pose,
            &format!("payload-param-{unit}"),
        );
        let written = Unpacked::export(
            &carrying,
            &loaded,
            unit,
            TaskSpace::Pose,
            &format!("payload-link-{unit}"),
        );
        let (a, b) = (
            plain.instantiate(&format!("param-{unit}")),
            written.instantiate(&format!("link-{unit}")),
        );
        let q0 = [0.2, 0.7, -2.6, 0.3, -0.8, 0.4];
        let mut names = vec![plain.vr("payload_mass")];
        let mut values = vec![MASS];
        names.extend(vrs(&plain, "payload_com", 3));
        values.extend(COM);
        names.extend(vrs(&plain, "payload_inertia", 6));
        values.extend(INERTIA);
        assert_eq!(
            a.set(&names, &values),
            Status::Ok,
            "{:?}",
            log_of(&format!("param-{unit}"))
        );
        for (slave, fmu) in [(&a, &plain), (&b, &written)] {
            assert_eq!(slave.set(&vrs(fmu, "q0", 6), &q0), Status::Ok);
            // The exports chose their drive gains for their own robots: give both the same.
            if unit == UnitKind::DrivenManipulator {
                assert_eq!(
                    common::fmu::set_scalar_gains(slave, fmu, 6, [50.0, 100.0, 0.0]),
                    Status::Ok
                );
                assert_eq!(slave.set(&vrs(fmu, "xi0", 6), &[0.0; 6]), Status::Ok);
            }
            slave.initialize(0.0);
        }
        let q = vrs(&plain, "q", 6);
        for k in 0..300 {
            assert_eq!(a.step(k as f64 * 1e-3, 1e-3), Status::Ok);
            assert_eq!(b.step(k as f64 * 1e-3, 1e-3), Status::Ok);
        }
        let (qa, qb) = (a.get_vec(&q), b.get_vec(&vrs(&written, "q", 6)));
        let moved = qa.iter().zip(&q0).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        // The DrivenManipulator's drive holds it against the payload: it moves less.
        assert!(moved > 1e-5, "{unit}: the payload should move the arm ({moved})");
        for (x, y) in qa.iter().zip(&qb) {
            assert!((x - y).abs() < 1e-12, "{unit}: {qa:?} vs {qb:?}");
        }
    }
}

#[test]
fn a_payload_that_is_no_rigid_body_is_refused() {
    let plain = Unpacked::export_default_robot(UnitKind::Manipulator, "payload-bad");
    let slave = plain.instantiate("payload-bad");
    let inertia = vrs(&plain, "payload_inertia", 6);
    assert_eq!(
        slave.set(&inertia, &[0.01, 0.01, 0.05, 0.0, 0.0, 0.0]),
        Status::Ok
    );
    robofmu::fmi2::fmi2SetupExperiment(slave.c, 0, 0.0, 0.0, 0, 0.0);
    robofmu::fmi2::fmi2EnterInitializationMode(slave.c);
    assert_eq!(robofmu::fmi2::fmi2ExitInitializationMode(slave.c), Status::Error);
    assert_logged("payload-bad", "payload_inertia");
}
