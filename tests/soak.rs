//! Soak: each shipped system of the default export (the PUMA 560's System and
//! DrivenSystem, FMI 2.0) runs STEPS steps of 1 ms twice side by side, in-process through
//! the library's fmi2 C API: one run takes every unit's state through a round trip every
//! ROUND_TRIP_EVERY steps (fmi2GetFMUstate, serialize, fmi2FreeFMUstate, deserialize,
//! fmi2SetFMUstate, fmi2FreeFMUstate), the other never does. Every output is the same bit
//! for bit after every step, and the process's resident memory (/proc/self/statm, sampled
//! every 10,000 steps) grows less than MEMORY_TOLERANCE after the first WARM_UP steps.
//! Each system's wiring and parameters come from its SSD and .ssv files; the units step in
//! a Gauss-Seidel sweep of the SSD's order. 10^6 steps of both systems, twice, take about 25 s
//! in `cargo test --release` on the 2-core machine this was written on.

mod common;

use common::fmu::{Slave, Unpacked, log_of};
use common::{export_closed_loop, library_of_this_build};
use robofmu::contract::Start;
use robofmu::fmi2::types::{FmuState, Status};
use robofmu::fmi2::{fmi2FreeFMUstate, fmi2SetBoolean, fmi2SetInteger};
use robofmu::kinematics::TaskSpace;
use robofmu::package::FmiVersion;
use robofmu::ssp::{ParameterValues, read_parameter_set, read_system};
use robofmu::xml_tree::parse_xml;
use std::path::Path;

const STEPS: usize = 1_000_000;
const STEP: f64 = 1e-3;
const ROUND_TRIP_EVERY: usize = 1000;
const WARM_UP: usize = 100_000;
const MEMORY_TOLERANCE: usize = 1 << 20;
const SAMPLE_EVERY: usize = 10_000;

/// The resident set of this process, in bytes.
fn resident_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: usize = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY: sysconf has no preconditions.
    pages * unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as usize
}

/// A variable of a unit's modelDescription.xml.
struct Variable {
    name: String,
    vr: u32,
    /// "Real", "Integer" or "Boolean".
    type_name: String,
    causality: String,
}

/// One component of a system: its two instances and what the sweep moves.
struct Unit {
    with_round_trips: Slave,
    without: Slave,
    output_vrs: Vec<u32>,
    /// Per connected input: its reference, the source's (unit, output slot), factor, offset.
    inputs: Vec<(u32, (usize, usize), f64, f64)>,
}

/// One instance's values of a run: each unit's outputs and inputs.
struct RunValues {
    outputs: Vec<Vec<f64>>,
    inputs: Vec<Vec<f64>>,
}

fn unzip(archive: &Path, into: &Path) {
    zip::ZipArchive::new(std::fs::File::open(archive).unwrap())
        .unwrap()
        .extract(into)
        .unwrap();
}

/// The GUID and variables of the FMU unpacked in `dir`.
fn description(dir: &Path) -> (String, Vec<Variable>) {
    let text = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
    let root = parse_xml(&text, "modelDescription.xml").unwrap();
    let variables = root
        .child("ModelVariables")
        .unwrap()
        .children_named("ScalarVariable")
        .map(|v| Variable {
            name: v.attribute("name").unwrap().to_owned(),
            vr: v.attribute("valueReference").unwrap().parse().unwrap(),
            type_name: v.children[0].name.clone(),
            causality: v.attribute("causality").unwrap_or("local").to_owned(),
        })
        .collect();
    (root.attribute("guid").unwrap().to_owned(), variables)
}

/// Sets one parameter of the .ssv files on `slave`.
fn set_parameter(slave: &Slave, variable: &Variable, value: Start) {
    let vr = [variable.vr];
    let status = match value {
        Start::Real(x) => slave.set(&vr, &[x]),
        // SAFETY: one reference, one value.
        Start::Integer(i) => unsafe { fmi2SetInteger(slave.c, vr.as_ptr(), 1, [i].as_ptr()) },
        Start::Boolean(b) => unsafe { fmi2SetBoolean(slave.c, vr.as_ptr(), 1, [b as i32].as_ptr()) },
    };
    assert_eq!(status, Status::Ok, "{}: {:?}", variable.name, log_of(&slave.name));
}

/// The components of the system `ssp`, unpacked into `folder`, instantiated twice with
/// their parameters and initialized at t = 0, and wired as its SSD says.
fn load(ssp: &Path, folder: &Path) -> Vec<Unit> {
    unzip(ssp, folder);
    let ssd = std::fs::read_to_string(folder.join("SystemStructure.ssd")).unwrap();
    let system = read_system(&ssd, "SystemStructure.ssd").unwrap();
    let mut units = Vec::new();
    let mut variables = Vec::new();
    for component in &system.components {
        let dir = folder.join(&component.name);
        unzip(&folder.join(&component.source), &dir);
        let (guid, declared) = description(&dir);
        let fmu = Unpacked {
            dir,
            guid,
            variables: declared.iter().map(|v| (v.name.clone(), v.vr)).collect(),
        };
        let with_round_trips = fmu.instantiate(&format!("{}-round-trips", component.name));
        let without = fmu.instantiate(&format!("{}-plain", component.name));
        for binding in &component.parameter_bindings {
            assert!(binding.prefix.is_empty() && binding.mapping.is_none());
            let ParameterValues::File(file) = &binding.values else {
                panic!("{}: inline parameter values", component.name);
            };
            let text = std::fs::read_to_string(folder.join(file)).unwrap();
            for parameter in read_parameter_set(&text, file).unwrap().parameters {
                let variable = declared.iter().find(|v| v.name == parameter.name).unwrap();
                set_parameter(&with_round_trips, variable, parameter.value);
                set_parameter(&without, variable, parameter.value);
            }
        }
        with_round_trips.initialize(0.0);
        without.initialize(0.0);
        let outputs: Vec<&Variable> = declared
            .iter()
            .filter(|v| v.causality == "output" && v.type_name == "Real")
            .collect();
        units.push(Unit {
            with_round_trips,
            without,
            output_vrs: outputs.iter().map(|v| v.vr).collect(),
            inputs: Vec::new(),
        });
        variables.push(declared);
    }
    let index = |name: &str| system.components.iter().position(|c| c.name == name).unwrap();
    for connection in &system.connections {
        let (from, to) = (index(&connection.start_element), index(&connection.end_element));
        let vr_of = |unit: usize, name: &str| variables[unit].iter().find(|v| v.name == name).unwrap().vr;
        let source_vr = vr_of(from, &connection.start_connector);
        let slot = units[from]
            .output_vrs
            .iter()
            .position(|&vr| vr == source_vr)
            .unwrap();
        let transformation = connection
            .transformation
            .unwrap_or(robofmu::ssp::LinearTransformation::IDENTITY);
        let input = (
            vr_of(to, &connection.end_connector),
            (from, slot),
            transformation.factor,
            transformation.offset,
        );
        units[to].inputs.push(input);
    }
    units
}

impl RunValues {
    fn new(units: &[Unit]) -> RunValues {
        RunValues {
            outputs: units.iter().map(|u| vec![0.0; u.output_vrs.len()]).collect(),
            inputs: units.iter().map(|u| vec![0.0; u.inputs.len()]).collect(),
        }
    }

    fn read(&mut self, units: &[Unit], slave: fn(&Unit) -> &Slave, u: usize) {
        let status = slave(&units[u]).get(&units[u].output_vrs, &mut self.outputs[u]);
        assert_eq!(status, Status::Ok, "{:?}", log_of(&slave(&units[u]).name));
    }

    /// A Gauss-Seidel sweep at `t`, then a step of every unit to t + h.
    fn step(&mut self, units: &[Unit], slave: fn(&Unit) -> &Slave, t: f64, round_trip: bool) {
        for u in 0..units.len() {
            let unit = &units[u];
            let mut vrs = [0u32; 64];
            for (k, &(vr, (from, slot), factor, offset)) in unit.inputs.iter().enumerate() {
                self.inputs[u][k] = factor * self.outputs[from][slot] + offset;
                vrs[k] = vr;
            }
            assert_eq!(
                slave(unit).set(&vrs[..unit.inputs.len()], &self.inputs[u]),
                Status::Ok
            );
            self.read(units, slave, u);
        }
        for unit in units {
            if round_trip {
                round_trip_state(slave(unit));
            }
            let status = slave(unit).step(t, STEP);
            assert_eq!(status, Status::Ok, "at t = {t}: {:?}", log_of(&slave(unit).name));
        }
        for u in 0..units.len() {
            self.read(units, slave, u);
        }
    }
}

/// Get, serialize, free, deserialize, set and free `slave`'s state.
fn round_trip_state(slave: &Slave) {
    let mut state: FmuState = slave.get_state();
    let bytes = slave.serialize(state);
    // SAFETY: a state of this instance, freed once.
    assert_eq!(unsafe { fmi2FreeFMUstate(slave.c, &mut state) }, Status::Ok);
    let mut restored = slave.deserialize(&bytes).unwrap();
    assert_eq!(slave.set_state(restored), Status::Ok, "{:?}", log_of(&slave.name));
    // SAFETY: as above.
    assert_eq!(unsafe { fmi2FreeFMUstate(slave.c, &mut restored) }, Status::Ok);
}

/// Runs `ssp` both ways; returns the resident memory after warm-up and its peak after.
fn soak(ssp: &Path) -> (usize, usize) {
    let folder = tempfile::tempdir().unwrap();
    let units = load(ssp, folder.path());
    let (mut with, mut without) = (RunValues::new(&units), RunValues::new(&units));
    for u in 0..units.len() {
        with.read(&units, |u| &u.with_round_trips, u);
        without.read(&units, |u| &u.without, u);
    }
    let (mut after_warm_up, mut peak) = (0, 0);
    for k in 0..STEPS {
        let t = k as f64 * STEP;
        with.step(&units, |u| &u.with_round_trips, t, k % ROUND_TRIP_EVERY == 0);
        without.step(&units, |u| &u.without, t, false);
        let same = with.outputs.iter().flatten().map(|x| x.to_bits()).eq(without
            .outputs
            .iter()
            .flatten()
            .map(|x| x.to_bits()));
        assert!(
            same,
            "{}: the outputs differ after the step from t = {t} s",
            ssp.display()
        );
        if (k + 1) % SAMPLE_EVERY == 0 {
            let resident = resident_bytes();
            if k + 1 == WARM_UP {
                after_warm_up = resident;
            }
            peak = peak.max(resident);
        }
    }
    (after_warm_up, peak)
}

#[test]
fn state_round_trips_change_no_output_and_leak_no_memory() {
    let library = library_of_this_build();
    let out = tempfile::tempdir().unwrap();
    let name = export_closed_loop(None, TaskSpace::Pose, &library, out.path(), &[FmiVersion::Fmi2]);
    for system in ["System", "DrivenSystem"] {
        let ssp = out.path().join(format!("{name}_{system}.ssp"));
        let started = std::time::Instant::now();
        let (after_warm_up, peak) = soak(&ssp);
        eprintln!(
            "{name}_{system}: {STEPS} steps twice in {:.1} s, resident {after_warm_up} B after {WARM_UP} steps, peak {peak} B",
            started.elapsed().as_secs_f64()
        );
        assert!(
            peak < after_warm_up + MEMORY_TOLERANCE,
            "{name}_{system}: the resident memory grew from {after_warm_up} B after {WARM_UP} steps to {peak} B"
        );
    }
}
