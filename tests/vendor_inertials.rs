//! Vendor URDFs load as Pinocchio loads them: an inertial no moving chain joint carries
//! is named but not refused, a principal moment that is unphysical only at rounding level
//! is mended, and a real violation is refused, naming the link.

mod common;

use common::cli::{robofmu, stderr_of_exit};
use common::{library_of_this_build, repo_path};
use nalgebra::{DMatrix, Matrix3, Rotation3};
use robofmu::dynamics::crba;
use robofmu::model::{ModelError, ModelWarning};
use robofmu::{Robot, Workspace};

const ARM: &str = include_str!("data/vendor_inertials.urdf");
const TIP: Option<&str> = Some("tcp");

const ANTENNA: &str = r#"<inertia ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849"/>"#;
const MOUNT: &str = r#"<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/>"#;
const FOREARM: &str = r#"<inertia ixx="-1e-12" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>"#;
const CAMERA: &str = r#"<inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>"#;

fn edited(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "test edits what is there: {from}");
    text.replacen(from, to, 1)
}

fn load(text: &str) -> Result<Robot, ModelError> {
    Robot::from_urdf_str(text, TIP)
}

fn mass_matrices(robot: &Robot) -> Vec<DMatrix<f64>> {
    let mut ws = Workspace::new(robot);
    [[0.0, 0.0, 0.0], [0.7, -1.2, 2.1], [-2.0, 0.4, -0.9]]
        .iter()
        .map(|q| crba(robot, &mut ws, q).clone())
        .collect()
}

fn ignored(robot: &Robot) -> Vec<&str> {
    let names = robot.warnings.iter().filter_map(|w| match w {
        ModelWarning::InertialIgnored { link, .. } => Some(link.as_str()),
        ModelWarning::InertiaRounded { .. } => None,
    });
    names.collect()
}

#[test]
fn inertials_no_chain_joint_carries_are_named_and_enter_no_dynamics() {
    let robot = load(ARM).unwrap();
    assert_eq!(robot.dof(), 3);
    assert_eq!(robot.locked_joints, ["wheel_joint"]);
    assert_eq!(ignored(&robot), ["mount", "antenna"]);
    let antenna = robot
        .warnings
        .iter()
        .find(|w| w.to_string().contains("'antenna'"))
        .unwrap();
    let ModelWarning::InertialIgnored { reason, .. } = antenna else {
        panic!("{antenna}")
    };
    assert!(
        matches!(reason, ModelError::InertiaNotPositive { moments, .. } if (moments[0] + 3.5e-8).abs() < 1e-9)
    );

    // The same robot without the antenna, and with a physical mount.
    let antenna_link = format!(
        "  <link name=\"antenna\">\n    <inertial><mass value=\"0.000001\"/>{ANTENNA}</inertial>\n  </link>\n"
    );
    let antenna_joint = r#"  <joint name="antenna_fixed" type="fixed">
    <parent link="wheel"/><child link="antenna"/><origin xyz="0 0.05 0.02"/>
  </joint>
"#;
    let without_antenna = edited(&edited(ARM, &antenna_link, ""), antenna_joint, "");
    assert!(!without_antenna.contains(r#""antenna""#), "{without_antenna}");
    let physical = edited(
        &without_antenna,
        MOUNT,
        r#"<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/>"#,
    );
    let reference = load(&physical).unwrap();
    assert!(ignored(&reference).is_empty());
    assert_eq!(mass_matrices(&robot), mass_matrices(&reference));
    assert_eq!(robot.total_mass(), reference.total_mass());
}

#[test]
fn a_non_finite_inertial_no_chain_joint_carries_is_named_one_that_is_carried_refused() {
    let on_base = edited(ARM, r#"<mass value="0.000001"/>"#, r#"<mass value="nan"/>"#);
    let robot = load(&on_base).unwrap();
    assert!(
        robot.warnings.iter().any(|w| matches!(
            w,
            ModelWarning::InertialIgnored { link, reason: ModelError::NotFinite { .. } } if link == "antenna"
        )),
        "{:?}",
        robot.warnings
    );
    let carried = edited(ARM, r#"<mass value="0.3"/>"#, r#"<mass value="nan"/>"#);
    match load(&carried) {
        Err(ModelError::NotFinite { element, .. }) => assert_eq!(element, "link 'camera' inertial mass"),
        other => panic!("expected NotFinite, got {other:?}"),
    }
}

#[test]
fn a_moment_negative_at_rounding_level_is_taken_as_zero_with_a_warning() {
    let robot = load(ARM).unwrap();
    let mended: Vec<&ModelWarning> = robot
        .warnings
        .iter()
        .filter(|w| matches!(w, ModelWarning::InertiaRounded { .. }))
        .collect();
    let [ModelWarning::InertiaRounded { link, written, used }] = mended[..] else {
        panic!("one mended inertia: {:?}", robot.warnings)
    };
    assert_eq!(link, "forearm");
    assert_eq!(*written, [-1e-12, 0.02, 0.02]);
    assert_eq!(*used, [0.0, 0.02, 0.02]);
    let message = mended[0].to_string();
    assert!(
        message.contains("'forearm'") && message.contains("-1e-12"),
        "{message}"
    );

    let zero = load(&edited(ARM, FOREARM, &FOREARM.replace("-1e-12", "0"))).unwrap();
    assert_eq!(robot.bodies, zero.bodies);
}

/// The inertia tensor R diag(moments) R^T written as a URDF `<inertia>`.
fn rotated_inertia(moments: [f64; 3]) -> String {
    let r = Rotation3::from_euler_angles(0.3, -0.7, 1.1).into_inner();
    let i = r * Matrix3::from_diagonal(&moments.into()) * r.transpose();
    format!(
        r#"<inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/>"#,
        i[(0, 0)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 1)],
        i[(1, 2)],
        i[(2, 2)]
    )
}

#[test]
fn a_mended_tensor_keeps_its_principal_axes() {
    let rounding = load(&edited(ARM, FOREARM, &rotated_inertia([-1e-12, 0.012, 0.012]))).unwrap();
    let physical = load(&edited(ARM, FOREARM, &rotated_inertia([0.0, 0.012, 0.012]))).unwrap();
    assert_eq!(rounding.warnings.len(), physical.warnings.len() + 1);
    for (mended, written) in rounding.bodies.iter().zip(&physical.bodies) {
        assert!((mended.rotational - written.rotational).amax() < 1e-16);
    }

    // The triangle inequality broken at rounding level: the largest moment is the sum.
    let triangle = load(&edited(
        ARM,
        FOREARM,
        &rotated_inertia([0.01, 0.015, 0.025 + 1e-10]),
    ))
    .unwrap();
    let sum = load(&edited(ARM, FOREARM, &rotated_inertia([0.01, 0.015, 0.025]))).unwrap();
    let Some(ModelWarning::InertiaRounded { used, .. }) = triangle.warnings.last() else {
        panic!("{:?}", triangle.warnings)
    };
    assert!((used[2] - 0.025).abs() < 1e-16, "{used:?}");
    for (mended, written) in triangle.bodies.iter().zip(&sum.bodies) {
        assert!((mended.rotational - written.rotational).amax() < 1e-16);
    }
}

#[test]
fn real_violations_on_a_carried_link_are_refused_naming_it() {
    let negative = edited(ARM, FOREARM, &FOREARM.replace("-1e-12", "-1e-3"));
    assert!(matches!(load(&negative), Err(ModelError::InertiaNotPositive { link, .. }) if link == "forearm"));
    let message = load(&negative).unwrap_err().to_string();
    assert!(
        message.starts_with("link 'forearm' has an inertia that is not positive semi-definite"),
        "{message}"
    );

    // 10 % past the sum of the other two, on a link fixed to a chain link (carried).
    let triangle = edited(
        ARM,
        CAMERA,
        &CAMERA.replace(r#"izz="0.0002""#, r#"izz="0.00044""#),
    );
    assert!(matches!(load(&triangle), Err(ModelError::InertiaTriangle { link, .. }) if link == "camera"));
    let message = load(&triangle).unwrap_err().to_string();
    assert!(message.contains("violate the triangle inequality"), "{message}");
}

#[test]
fn the_embedded_and_shipped_robots_load_without_warnings() {
    assert!(Robot::default_robot().warnings.is_empty());
    for urdf in ["cicese_2dof", "puma560", "ur5"] {
        let path = format!("{}/robots/{urdf}.urdf", env!("CARGO_MANIFEST_DIR"));
        assert!(Robot::load(&path, None).unwrap().warnings.is_empty(), "{urdf}");
    }
}

#[test]
fn every_command_that_loads_the_robot_says_each_warning_once_and_the_fmus_run() {
    let urdf = repo_path("tests/data/vendor_inertials.urdf");
    let library = library_of_this_build().display().to_string();
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().display().to_string();
    let robot = ["--robot", &urdf, "--tip", "tcp"];
    let export = [
        "export",
        "--task",
        "position",
        "--out",
        &out,
        "--library",
        &library,
    ];
    for args in [
        [&["inspect"], &robot[..]].concat(),
        [&["inspect"], &robot[..], &["--q=0.1,0.2,0.3"]].concat(),
        [&export[..], &robot[..]].concat(),
    ] {
        let stderr = stderr_of_exit(robofmu(&args), 0);
        for link in ["mount", "antenna", "forearm"] {
            let said = stderr
                .lines()
                .filter(|line| {
                    line.starts_with("robofmu: warning: ") && line.contains(&format!(": link '{link}'"))
                })
                .count();
            assert_eq!(said, 1, "{args:?}, link '{link}':\n{stderr}");
        }
    }
    // The units read the same URDF from their resources; what export said is no error there.
    let system = format!("{out}/vendor_inertials_position_System.ssp");
    let stderr = stderr_of_exit(robofmu(&["simulate", "--stop", "0.1", &system]), 0);
    assert!(!stderr.contains("link '"), "{stderr}");
}
