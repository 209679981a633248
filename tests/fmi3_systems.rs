//! The FMI 3.0 systems of the shipped robots run in the library's master as the FMI 2.0
//! ones do: the same q(t) to 1e-12 rad at every step (the same library under both ABIs),
//! also when the versions are mixed in one system (an FMI 2.0 plant with FMI 3.0
//! controllers, and the other way round), and their loops allocate nothing.

mod common;

use common::{export_closed_loop, library_of_this_build, recording_request};
use robofmu::kinematics::TaskSpace;
use robofmu::master::allocation_count::CountingAllocator;
use robofmu::master::{Recorder, simulate};
use robofmu::package::FmiVersion;
use robofmu::progress::Silent;
use std::path::Path;

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

const STOP: f64 = 1.0;
const TOLERANCE: f64 = 1e-12;

/// The record of every step of `system` (an .ssp or a folder).
fn run(system: &Path) -> Recorder {
    run_with(system, &[])
}

/// The record of every step of `system` with `settings`.
fn run_with(system: &Path, settings: &[String]) -> Recorder {
    let report = simulate(&recording_request(system, STOP, settings), &mut Silent).unwrap();
    assert!(
        report.failure.is_none(),
        "{}: {:?}",
        system.display(),
        report.failure.map(|f| f.to_string())
    );
    assert_eq!(
        report.statistics.allocations,
        0,
        "{}: the loop allocated",
        system.display()
    );
    report.recorder.expect("a record")
}

/// Every joint position of `actual` within TOLERANCE of `expected`'s, at every step.
fn assert_same_q(expected: &Recorder, actual: &Recorder, what: &str, plant: &str) {
    assert_eq!(expected.columns, actual.columns, "{what}: the recorded columns");
    let width = expected.columns.len();
    let q_columns: Vec<usize> = (0..width)
        .filter(|&k| expected.columns[k].starts_with(&format!("{plant}.q[")))
        .collect();
    assert!(
        !q_columns.is_empty(),
        "{what}: no {plant}.q column in {:?}",
        expected.columns
    );
    assert_eq!(
        expected.values.len(),
        actual.values.len(),
        "{what}: the recorded points"
    );
    let mut worst: f64 = 0.0;
    for (e, a) in expected.values.chunks(width).zip(actual.values.chunks(width)) {
        for &k in &q_columns {
            worst = worst.max((e[k] - a[k]).abs());
        }
    }
    assert!(worst <= TOLERANCE, "{what}: q differs by {worst:e} rad");
}

/// `system_fmi3` extracted into `folder` with the FMUs of `units` replaced by the FMI 2.0
/// ones of the same export (in `out`): the SSP connects both by the same element names.
fn mixed(system_fmi3: &Path, units: &[String], out: &Path, folder: &Path) -> std::path::PathBuf {
    let file = std::fs::File::open(system_fmi3).unwrap();
    zip::ZipArchive::new(file).unwrap().extract(folder).unwrap();
    let ssd = folder.join("SystemStructure.ssd");
    let mut text = std::fs::read_to_string(&ssd).unwrap();
    for fmu in units {
        let fmi3_fmu = fmu.replace(".fmu", "_fmi3.fmu");
        assert!(
            text.contains(&fmi3_fmu),
            "{} does not name {fmi3_fmu}",
            ssd.display()
        );
        text = text.replace(&fmi3_fmu, fmu);
        std::fs::copy(out.join(fmu), folder.join("resources").join(fmu)).unwrap();
    }
    std::fs::write(&ssd, text).unwrap();
    ssd
}

// One test: the allocation count is the process's, and a test beside it would add to it.
#[test]
fn fmi3_and_mixed_systems_give_the_fmi2_joint_positions() {
    let library = library_of_this_build();
    let exported = tempfile::tempdir().unwrap();
    let out = exported.path();
    let exports = [
        (None, TaskSpace::Pose),
        (Some("robots/cicese_2dof.urdf"), "planar-xz".parse().unwrap()),
        (Some("robots/ur5.urdf"), TaskSpace::Pose),
    ];
    for (urdf, task) in exports {
        let name = export_closed_loop(urdf, task, &library, out, &FmiVersion::ALL);
        for (system, plant, controllers) in [
            ("System", "Manipulator", ["Rmrc", "PiDrive"]),
            ("DrivenSystem", "DrivenManipulator", ["Trajectory", "Rmrc"]),
        ] {
            let fmi2 = run(&out.join(format!("{name}_{system}.ssp")));
            let fmi3_system = out.join(format!("{name}_{system}_fmi3.ssp"));
            assert_same_q(&fmi2, &run(&fmi3_system), &format!("{name}_{system}_fmi3"), plant);
            for fmi2_units in [vec![plant], controllers.to_vec()] {
                let folder = tempfile::tempdir().unwrap();
                let fmus: Vec<String> = fmi2_units.iter().map(|u| format!("{name}_{u}.fmu")).collect();
                let what = format!("{name}_{system}_fmi3 with the FMI 2.0 {}", fmi2_units.join(", "));
                assert_same_q(
                    &fmi2,
                    &run(&mixed(&fmi3_system, &fmus, out, folder.path())),
                    &what,
                    plant,
                );
            }
        }
    }
}
