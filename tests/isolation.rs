//! `simulate --isolate`: a third party's FMU that crashes, aborts, hangs, returns NaN
//! under fmi2OK or allocates without bound ends its own process, not the master's. Each
//! fault is a C FMU built here (tests/harness/faulty_fmu.c, one -DFAULT each) in a small
//! system beside a robofmu unit (the CICESE arm's Trajectory, which stays in the master's
//! process: --isolate isolates only FMUs that robofmu did not generate). Every run exits
//! with code 1, names the component, the call, the time, how the process ended and the
//! FMU's last log line, and writes what it computed up to the fault. The System of
//! robofmu's units, isolated whole, computes what it computes in the master's process.

mod common;

use common::cli::assert_contains_all;
use common::{export_closed_loop, library_of_this_build, recording_request, repo_path};
use robofmu::master::{Isolation, Report, Request};
use robofmu::package::FmiVersion;
use robofmu::progress::Silent;
use std::io::{Read, Write};
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The faults of tests/harness/faulty_fmu.c, by its FAULT numbers.
#[derive(Clone, Copy)]
enum Fault {
    Segfault = 1,
    Abort,
    Hang,
    NanOutput,
    Allocate,
}
const SIGSEGV: i32 = 11;
/// The faulty FMU's FAULT_TIME: the step from here fails; h = 1 ms.
const FAULT_TIME: f64 = 0.05;

/// The CICESE arm's exported System, and its Trajectory FMU and parameter file, made once
/// for every test.
struct Exported {
    _folder: tempfile::TempDir,
    system: PathBuf,
    trajectory: PathBuf,
    values: PathBuf,
}

fn exported() -> &'static Exported {
    static EXPORTED: OnceLock<Exported> = OnceLock::new();
    EXPORTED.get_or_init(|| {
        let out = tempfile::tempdir().unwrap();
        let name = export_closed_loop(
            Some("robots/cicese_2dof.urdf"),
            "planar-xz".parse().unwrap(),
            &library_of_this_build(),
            out.path(),
            &[FmiVersion::Fmi2],
        );
        let system = out.path().join(format!("{name}_System.ssp"));
        let mut archive = zip::ZipArchive::new(std::fs::File::open(&system).unwrap()).unwrap();
        let mut extracted = |member: &str, file: &str| {
            let mut bytes = Vec::new();
            archive.by_name(member).unwrap().read_to_end(&mut bytes).unwrap();
            let path = out.path().join(file);
            std::fs::write(&path, bytes).unwrap();
            path
        };
        let trajectory = extracted(&format!("resources/{name}_Trajectory.fmu"), "Trajectory.fmu");
        let values = extracted("resources/Trajectory.ssv", "Trajectory.ssv");
        Exported {
            _folder: out,
            system,
            trajectory,
            values,
        }
    })
}

const MODEL_DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="faulty" guid="{faulty}" generationTool="tests/isolation.rs" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="faulty" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies=""/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

/// The Trajectory's xd[1] into the faulty Plant's u; 0.1 s of 1 ms steps.
const SYSTEM: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="faulty_system">
  <ssd:System name="faulty_system">
    <ssd:Elements>
      <ssd:Component name="Trajectory" source="resources/Trajectory.fmu">
        <ssd:Connectors><ssd:Connector name="xd[1]" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding source="resources/Trajectory.ssv"/></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="Plant" source="resources/faulty.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="Trajectory" startConnector="xd[1]" endElement="Plant" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="0.1">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.001"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#;

/// A system folder in `folder` whose Plant fails with `fault`.
fn faulty_system(folder: &Path, fault: Fault) -> PathBuf {
    let resources = folder.join("resources");
    std::fs::create_dir_all(&resources).unwrap();
    let library = folder.join("faulty.so");
    let compiled = Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", "-Wall", "-Werror"])
        .arg(format!("-DFAULT={}", fault as u32))
        .arg("-o")
        .arg(&library)
        .arg(repo_path("tests/harness/faulty_fmu.c"))
        .arg("-lm")
        .status()
        .expect("cc compiles the faulty FMU");
    assert!(compiled.success());
    let mut fmu = zip::ZipWriter::new(std::fs::File::create(resources.join("faulty.fmu")).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    fmu.start_file("modelDescription.xml", options).unwrap();
    fmu.write_all(MODEL_DESCRIPTION.as_bytes()).unwrap();
    fmu.start_file("binaries/linux64/faulty.so", options).unwrap();
    fmu.write_all(&std::fs::read(&library).unwrap()).unwrap();
    fmu.finish().unwrap();
    let exported = exported();
    std::fs::copy(&exported.trajectory, resources.join("Trajectory.fmu")).unwrap();
    std::fs::copy(&exported.values, resources.join("Trajectory.ssv")).unwrap();
    std::fs::write(folder.join("SystemStructure.ssd"), SYSTEM).unwrap();
    folder.to_owned()
}

/// `robofmu simulate SYSTEM --csv run.csv --json ARGS` in `folder`, unpacking privately.
fn simulate(folder: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_robofmu"))
        .arg("simulate")
        .arg(folder)
        .arg("--csv")
        .arg(folder.join("run.csv"))
        .arg("--json")
        .args(args)
        .env("ROBOFMU_CACHE", "off")
        .output()
        .unwrap()
}

/// The standard error of a run that exited with code 1, and its --json failure.
#[track_caller]
fn failed(out: &Output) -> (String, serde_json::Value) {
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    let summary: serde_json::Value = match serde_json::from_slice(&out.stdout) {
        Ok(summary) => summary,
        Err(_) => serde_json::Value::Null,
    };
    (stderr, summary["failure"].clone())
}

/// The times of the CSV's rows: every communication point up to the fault.
#[track_caller]
fn assert_recorded_up_to_the_fault(folder: &Path) {
    let text =
        std::fs::read_to_string(folder.join("run.csv")).expect("the record up to the fault is written");
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("time,"), "{text}");
    let times: Vec<f64> = lines
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(times.len(), 51, "the points 0 to {FAULT_TIME} s: {times:?}");
    assert!((times[50] - FAULT_TIME).abs() < 1e-12, "{times:?}");
}

/// Runs the system whose Plant fails with `fault` with `args`: it must exit with code 1,
/// its message hold every one of `parts`, its --json failure name the Plant and `call` at
/// `time`, and its CSV hold every point up to the fault.
#[track_caller]
fn assert_survived_and_reported(fault: Fault, args: &[&str], parts: &[&str], (call, time): (&str, f64)) {
    let folder = tempfile::tempdir().unwrap();
    let system = faulty_system(folder.path(), fault);
    let (stderr, failure) = failed(&simulate(&system, args));
    assert_contains_all(&stderr, parts);
    assert_eq!(failure["component"], "Plant", "{failure}");
    assert_eq!(failure["call"], call, "{failure}");
    assert!(
        (failure["time"].as_f64().unwrap() - time).abs() < 1e-12,
        "{failure}"
    );
    assert_recorded_up_to_the_fault(&system);
}

#[test]
fn a_segfault_in_do_step_ends_the_fmus_process_not_the_run() {
    // In the master's process, the segfault ends the master and everything it computed.
    let folder = tempfile::tempdir().unwrap();
    let system = faulty_system(folder.path(), Fault::Segfault);
    let unisolated = simulate(&system, &[]);
    assert_eq!(unisolated.status.signal(), Some(SIGSEGV), "{unisolated:?}");
    assert!(!system.join("run.csv").exists());
    assert_survived_and_reported(
        Fault::Segfault,
        &["--isolate"],
        &[
            "component 'Plant': fmi2DoStep at t = 0.05 s",
            "was killed by signal 11 (SIGSEGV",
            "fmi2DoStep: following a stale pointer",
        ],
        ("fmi2DoStep", FAULT_TIME),
    );
}

#[test]
fn an_abort_in_instantiate_is_reported_with_the_fmus_last_words() {
    let folder = tempfile::tempdir().unwrap();
    let system = faulty_system(folder.path(), Fault::Abort);
    let (stderr, _) = failed(&simulate(&system, &["--isolate"]));
    assert_contains_all(
        &stderr,
        &[
            "component 'Plant'",
            "fmi2Instantiate failed",
            "was killed by signal 6 (SIGABRT",
            "the licence server cannot be reached",
        ],
    );
}

#[test]
fn a_do_step_that_never_returns_is_killed_after_the_call_timeout() {
    let started = Instant::now();
    assert_survived_and_reported(
        Fault::Hang,
        &["--isolate", "--call-timeout", "1"],
        &[
            "component 'Plant': fmi2DoStep at t = 0.05 s",
            "no answer within 1 s (--call-timeout), so its process",
            "was killed",
            "waiting for a convergence that never comes",
        ],
        ("fmi2DoStep", FAULT_TIME),
    );
    assert!(
        started.elapsed() < Duration::from_secs(10),
        "{:?}",
        started.elapsed()
    );
}

#[test]
fn a_nan_output_under_ok_stops_the_run_at_the_read_that_shows_it() {
    assert_survived_and_reported(
        Fault::NanOutput,
        &["--isolate"],
        &[
            "component 'Plant': fmi2GetReal at t = 0.051",
            "output 'y' is NaN",
            "fmi2DoStep: the norm is zero; dividing by it",
        ],
        ("fmi2GetReal", FAULT_TIME + 1e-3),
    );
}

#[test]
fn unbounded_allocation_meets_the_memory_limit() {
    assert_survived_and_reported(
        Fault::Allocate,
        &["--isolate", "--memory-limit", "256"],
        &[
            "component 'Plant': fmi2DoStep at t = 0.05 s",
            "was killed by signal 11 (SIGSEGV",
            "of the 256 MB it may (--memory-limit): the limit was likely reached",
            "caching every step, forever",
        ],
        ("fmi2DoStep", FAULT_TIME),
    );
}

/// A run of the CICESE System with every unit isolated (`isolate_all`) or none, to `stop`
/// with `settings`, `retry` halvings of a failed step, every point recorded.
fn cicese_run(isolate_all: bool, stop: f64, settings: &[String], retry: u32) -> Report {
    let isolation = isolate_all.then(|| Isolation {
        host: PathBuf::from(env!("CARGO_BIN_EXE_robofmu")),
        all: true,
        call_timeout: Duration::from_secs(10),
        memory_limit_mb: 4096,
    });
    let request = Request {
        retry,
        isolation,
        ..recording_request(&exported().system, stop, settings)
    };
    let report = robofmu::master::simulate(&request, &mut Silent).unwrap();
    assert!(
        report.failure.is_none(),
        "{:?}",
        report.failure.map(|f| f.to_string())
    );
    report
}

#[track_caller]
fn assert_same_record(isolated: &Report, in_process: &Report) {
    let (a, b) = (
        isolated.recorder.as_ref().unwrap(),
        in_process.recorder.as_ref().unwrap(),
    );
    assert_eq!(a.columns, b.columns);
    let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.values), bits(&b.values));
}

/// Isolation moves the calls, not the numbers: every unit of the System in a process of
/// its own gives what the master's process gives, bit for bit, and so does a run whose
/// steps are retried (the units' FMU states saved and restored in their processes).
#[test]
fn an_isolated_system_computes_what_it_computes_in_process() {
    let isolated = cicese_run(true, 0.2, &[], 0);
    assert_same_record(&isolated, &cicese_run(false, 0.2, &[], 0));
    // The Manipulator refuses a step longer than 75,000 of its max_step: every step of
    // 1 ms is taken as two of 0.5 ms.
    let refusing = [format!("Manipulator.max_step={:e}", 1e-3 / 2.0 / 75_000.0)];
    let retried = cicese_run(true, 2e-3, &refusing, 1);
    assert_eq!(retried.retried.count, 2);
    assert_same_record(&retried, &cicese_run(false, 2e-3, &refusing, 1));
}

#[test]
fn a_limit_that_allows_nothing_is_refused() {
    for (flag, value, message) in [
        (
            "--call-timeout",
            "0",
            "--call-timeout 0 must be a finite number of seconds > 0",
        ),
        ("--memory-limit", "0", "--memory-limit must be at least 1 MB"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_robofmu"))
            .args(["simulate", "system.ssp", "--isolate", flag, value])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(message), "{stderr}");
    }
}
