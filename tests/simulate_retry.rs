//! `simulate --retry N`: a step that a unit refuses is undone (every FMU's state restored)
//! and taken as two of h/2, up to N halvings. The refusal is real: the Manipulator refuses
//! a step that would take more than its 100,000 internal steps of `max_step`, so with
//! max_step = h / 150,000 every step of h fails and every step of h/2 passes. A retried run
//! then gives, bit for bit, at every point of its grid, what a fresh run with the shorter
//! step gives there. Components that cannot restore a state are refused up front.

mod common;

use common::{export_closed_loop, library_of_this_build, recording_request};
use robofmu::master::{Report, Request, SimulateError, simulate};
use robofmu::package::FmiVersion;
use robofmu::progress::Silent;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

const STEP: f64 = 1e-3;
/// Four steps: each takes 2^d * 75,000 internal RK4 steps.
const STOP: f64 = 4e-3;

/// The CICESE arm's System (its 2-joint plant integrates fastest) exported into `out`.
fn cicese_system(out: &Path, versions: &[FmiVersion]) -> PathBuf {
    let library = library_of_this_build();
    let name = export_closed_loop(
        Some("robots/cicese_2dof.urdf"),
        "planar-xz".parse().unwrap(),
        &library,
        out,
        versions,
    );
    out.join(format!("{name}_System.ssp"))
}

/// A Gauss-Seidel run of `system` with step `step` and `settings`, every point recorded.
fn run(system: &Path, step: f64, settings: &[String], retry: u32) -> Result<Report, SimulateError> {
    let request = Request {
        step: Some(step),
        retry,
        ..recording_request(system, STOP, settings)
    };
    simulate(&request, &mut Silent)
}

/// The Manipulator's max_step at which a step of `STEP / 2^halvings` is the longest it takes.
fn refusing_steps_longer_than(halvings: u32) -> Vec<String> {
    let max_step = STEP / f64::from(1u32 << halvings) / 75_000.0;
    vec![format!("Manipulator.max_step={max_step:e}")]
}

/// Every row of `retried` equals, bit for bit, the row of `fresh` at the same time (one in
/// `ratio` of its rows).
fn assert_grid_points_equal(retried: &Report, fresh: &Report, ratio: usize) {
    let (retried, fresh) = (
        retried.recorder.as_ref().unwrap(),
        fresh.recorder.as_ref().unwrap(),
    );
    assert_eq!(retried.columns, fresh.columns);
    let fresh_rows: Vec<&[f64]> = fresh.rows().step_by(ratio).collect();
    let retried_rows: Vec<&[f64]> = retried.rows().collect();
    assert_eq!(retried_rows.len(), fresh_rows.len(), "the recorded points");
    for (k, (r, f)) in retried_rows.iter().zip(&fresh_rows).enumerate() {
        for (column, (a, b)) in retried.columns.iter().zip(r.iter().zip(f.iter())) {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "point {k}, {column}: retried {a:e}, fresh run with the shorter step {b:e}"
            );
        }
    }
}

#[test]
fn a_retried_run_equals_a_fresh_run_with_the_shorter_step() {
    let folder = tempfile::tempdir().unwrap();
    let system = cicese_system(folder.path(), &[FmiVersion::Fmi2]);
    for halvings in [1, 2] {
        let settings = refusing_steps_longer_than(halvings);
        // Without --retry the first step ends the run, as it always did.
        let plain = run(&system, STEP, &settings, 0).unwrap();
        let failure = plain.failure.expect("a step of h is refused");
        assert_eq!(
            (failure.component.as_str(), failure.call, failure.time),
            ("Manipulator", "fmi2DoStep", 0.0)
        );
        assert!(plain.retried.first.is_empty());
        // One halving too few: the failure says how far the step was halved.
        let short = run(&system, STEP, &settings, halvings - 1).unwrap();
        if halvings > 1 {
            let failure = short.failure.expect("too few halvings");
            assert!(
                failure.what.contains("after 1 halving(s) of the step"),
                "{}",
                failure.what
            );
        }
        let retried = run(&system, STEP, &settings, halvings).unwrap();
        assert!(
            retried.failure.is_none(),
            "{:?}",
            retried.failure.map(|f| f.to_string())
        );
        let retries = &retried.retried;
        assert_eq!(retries.count, retried.steps, "every step of h is retried");
        assert!(retries.first.iter().all(|r| r.halvings == halvings));
        let times: Vec<f64> = retries.first.iter().map(|r| r.time).collect();
        assert_eq!(times, [0.0, 1e-3, 2e-3, 3e-3]);
        let ratio = 1 << halvings;
        let fresh = run(&system, STEP / ratio as f64, &settings, 0).unwrap();
        assert!(
            fresh.failure.is_none(),
            "{:?}",
            fresh.failure.map(|f| f.to_string())
        );
        assert_grid_points_equal(&retried, &fresh, ratio);
        let summary = retried.to_json();
        assert_eq!(summary["retried_steps"]["count"], 4);
        assert_eq!(summary["retried_steps"]["first"][1]["time"], 1e-3);
    }
}

/// `fmu` (an FMU archive) rewritten with its modelDescription.xml's
/// canGetAndSetFMUstate="true" made "false".
fn without_state_capability(fmu: &Path) {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut entries = Vec::new();
    for k in 0..archive.len() {
        let mut entry = archive.by_index(k).unwrap();
        let name = entry.name().unwrap().to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let text = String::from_utf8(bytes).unwrap();
            assert!(text.contains(r#"canGetAndSetFMUstate="true""#));
            bytes = text
                .replace(
                    r#"canGetAndSetFMUstate="true""#,
                    r#"canGetAndSetFMUstate="false""#,
                )
                .into_bytes();
        }
        entries.push((name, bytes));
    }
    let mut zip = zip::ZipWriter::new(std::fs::File::create(fmu).unwrap());
    for (name, bytes) in entries {
        zip.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        zip.write_all(&bytes).unwrap();
    }
    zip.finish().unwrap();
}

#[test]
fn retry_is_refused_for_components_that_cannot_restore_a_state() {
    let out = tempfile::tempdir().unwrap();
    let system = cicese_system(out.path(), &FmiVersion::ALL);
    let refusal = |system: &Path| match run(system, STEP, &[], 1) {
        Err(SimulateError::Usage(message)) => message,
        Err(other) => panic!("not a usage error: {other}"),
        Ok(_) => panic!("{} ran with --retry", system.display()),
    };
    let fmi3 = refusal(&system.with_file_name(format!(
        "{}_fmi3.ssp",
        system.file_stem().unwrap().to_string_lossy()
    )));
    assert!(
        fmi3.contains("component 'Trajectory' is an FMI 3.0 FMU") && fmi3.contains("fmi3GetFMUState"),
        "{fmi3}"
    );
    let folder = tempfile::tempdir().unwrap();
    zip::ZipArchive::new(std::fs::File::open(&system).unwrap())
        .unwrap()
        .extract(folder.path())
        .unwrap();
    let plant = std::fs::read_dir(folder.path().join("resources"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.to_string_lossy().ends_with("_Manipulator.fmu"))
        .unwrap();
    without_state_capability(&plant);
    let incapable = refusal(folder.path());
    assert!(
        incapable.contains("component 'Manipulator' does not declare canGetAndSetFMUstate"),
        "{incapable}"
    );
    let too_many = match run(&system, STEP, &[], 31) {
        Err(SimulateError::Usage(message)) => message,
        _ => panic!("--retry 31 ran"),
    };
    assert!(too_many.contains("--retry 31"), "{too_many}");
}
