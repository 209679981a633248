//! Call-sequence fuzzing of the FMI 2.0 C API. Random sequences of calls (with
//! extreme values, unknown references, bad steps and states of other instances) run
//! against every unit of the PUMA 560, side by side with a model of the FMI 2.0
//! Co-Simulation state machine written from the standard's tables. After each call:
//! never fmi2Fatal; a call the standard does not allow in the model's state returns
//! fmi2Error; a call that must fail (a NaN input, an unknown reference, a step <= 0)
//! returns fmi2Error; an fmi2Error puts the model in the Error state, where the next
//! step is refused; every value read with fmi2OK is finite (torque limits may be INF).
//!
//! The regression corpus tests/fuzz/calls/*.seq replays first. Sequences per unit:
//! ROBOFMU_FUZZ_SEQUENCES (default 1000); seed: ROBOFMU_FUZZ_SEED.

mod common;

use common::fmu::{Slave, Unpacked, log_of};
use common::fuzz_settings;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use robofmu::contract::UnitKind;
use robofmu::fmi2::types::{FmuState, Status};
use robofmu::fmi2::*;

/// The FMI 2.0 Co-Simulation states (section 4.2.4).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Model {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    Error,
}

#[derive(Clone, Debug)]
enum Call {
    Setup { start: f64 },
    Enter,
    Exit,
    Terminate,
    Reset,
    SetReal { name: String, value: f64 },
    SetUnknown,
    GetAll,
    Step { h: f64, at_wrong_time: bool },
    SaveState,
    RestoreState,
    SerializeRoundTrip { flip: Option<usize> },
}

impl Call {
    /// The states the standard allows the call in.
    fn allowed(&self, m: Model) -> bool {
        use Model::*;
        match self {
            Call::Setup { .. } | Call::Enter => m == Instantiated,
            Call::Exit => m == Initialization,
            Call::Terminate | Call::Step { .. } => m == StepComplete,
            Call::Reset | Call::SaveState | Call::RestoreState | Call::SerializeRoundTrip { .. } => true,
            Call::SetReal { .. } | Call::SetUnknown => {
                matches!(m, Instantiated | Initialization | StepComplete)
            }
            Call::GetAll => matches!(m, Initialization | StepComplete | Terminated | Error),
        }
    }
}

const VALUES: [f64; 12] = [
    0.0,
    0.1,
    -1.0,
    3.0,
    1e308,
    -1e308,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    5e-324,
    1e-300,
    1e6,
];
const STEPS: [f64; 8] = [1e-3, 1e-2, 0.1, 0.0, -1e-3, 1e308, f64::NAN, 1e6];

struct Harness {
    unit: UnitKind,
    fmu: Unpacked,
    slave: Slave,
    model: Model,
    time: f64,
    saved: Option<(FmuState, Model, f64)>,
    /// (name, vr, value type is Real, settable)
    reals: Vec<(String, u32)>,
}

impl Harness {
    fn new(unit: UnitKind, fmu: Unpacked, tag: &str) -> Self {
        let slave = fmu.instantiate(tag);
        let description = std::fs::read_to_string(fmu.dir.join("modelDescription.xml")).unwrap();
        let reals = fmu
            .variables
            .iter()
            .filter(|(name, _)| {
                let at = description.find(&format!("name=\"{name}\"")).unwrap();
                let end = at + description[at..].find("</ScalarVariable>").unwrap();
                description[at..end].contains("<Real")
            })
            .cloned()
            .collect();
        Harness {
            unit,
            fmu,
            slave,
            model: Model::Instantiated,
            time: 0.0,
            saved: None,
            reals,
        }
    }

    fn random_call(&self, rng: &mut StdRng) -> Call {
        match rng.random_range(0..100) {
            0..4 => Call::Setup {
                start: [0.0, 0.5, f64::NAN][rng.random_range(0..3)],
            },
            4..10 => Call::Enter,
            10..16 => Call::Exit,
            16..18 => Call::Terminate,
            18..22 => Call::Reset,
            22..40 => {
                let (name, _) = &self.reals[rng.random_range(0..self.reals.len())];
                let value = if rng.random_range(0..3) == 0 {
                    VALUES[rng.random_range(0..VALUES.len())]
                } else {
                    rng.random_range(-2.0..2.0)
                };
                Call::SetReal {
                    name: name.clone(),
                    value,
                }
            }
            40..43 => Call::SetUnknown,
            43..55 => Call::GetAll,
            55..85 => Call::Step {
                h: if rng.random_range(0..4) == 0 {
                    STEPS[rng.random_range(0..STEPS.len())]
                } else {
                    1e-3
                },
                at_wrong_time: rng.random_range(0..20) == 0,
            },
            85..90 => Call::SaveState,
            90..95 => Call::RestoreState,
            _ => Call::SerializeRoundTrip {
                flip: (rng.random_range(0..2) == 0).then(|| rng.random_range(0..4000)),
            },
        }
    }

    /// Runs one call and checks it against the model: its status, or what is wrong.
    fn run(&mut self, call: &Call) -> Result<Status, String> {
        let allowed = call.allowed(self.model);
        let c = self.slave.c;
        let (status, must_fail) = match call {
            Call::Setup { start } => (fmi2SetupExperiment(c, 0, 0.0, *start, 0, 0.0), start.is_nan()),
            Call::Enter => (fmi2EnterInitializationMode(c), false),
            Call::Exit => (fmi2ExitInitializationMode(c), false),
            Call::Terminate => (fmi2Terminate(c), false),
            Call::Reset => (fmi2Reset(c), false),
            Call::SetReal { name, value } => {
                let vr = self.fmu.vr(name);
                let infinity_ok = may_be_infinite(name) && *value == f64::INFINITY;
                (
                    self.slave.set(&[vr], &[*value]),
                    !value.is_finite() && !infinity_ok,
                )
            }
            Call::SetUnknown => (self.slave.set(&[1_000_000], &[0.0]), true),
            Call::GetAll => {
                let vrs: Vec<u32> = self.reals.iter().map(|(_, vr)| *vr).collect();
                let mut out = vec![0.0; vrs.len()];
                let status = self.slave.get(&vrs, &mut out);
                if status <= Status::Warning {
                    for ((name, _), x) in self.reals.iter().zip(&out) {
                        let infinity_ok = may_be_infinite(name) && *x == f64::INFINITY;
                        if !x.is_finite() && !infinity_ok {
                            return Err(format!("{name} = {x} read with {status:?}"));
                        }
                    }
                }
                (status, false)
            }
            Call::Step { h, at_wrong_time } => {
                let t = if *at_wrong_time {
                    self.time + 0.5
                } else {
                    self.time
                };
                (
                    fmi2DoStep(c, t, *h, 1),
                    !(*h > 0.0 && h.is_finite()) || *at_wrong_time,
                )
            }
            Call::SaveState => {
                let mut state: FmuState = self.saved.as_ref().map_or(std::ptr::null_mut(), |s| s.0);
                // SAFETY: a slot holding null or a state this instance made.
                let status = unsafe { fmi2GetFMUstate(c, &mut state) };
                if status == Status::Ok {
                    self.saved = Some((state, self.model, self.time));
                }
                (status, false)
            }
            Call::RestoreState => match self.saved {
                Some((state, model, time)) => {
                    let status = self.slave.set_state(state);
                    if status == Status::Ok {
                        self.model = model;
                        self.time = time;
                        return Ok(status);
                    }
                    (status, false)
                }
                None => return Ok(Status::Ok),
            },
            Call::SerializeRoundTrip { flip } => {
                let state = self.slave.get_state();
                let mut bytes = self.slave.serialize(state);
                let damaged = flip.is_some_and(|bit| bit / 8 < bytes.len());
                if let Some(bit) = flip.filter(|_| damaged) {
                    bytes[bit / 8] ^= 1 << (bit % 8);
                }
                let read = self.slave.deserialize(&bytes);
                let status = read.map_or_else(|s| s, |_| Status::Ok);
                (status, damaged)
            }
        };
        if status == Status::Fatal {
            return Err(format!("{call:?} returned fmi2Fatal"));
        }
        if (!allowed || must_fail) && status != Status::Error {
            return Err(format!(
                "{call:?} in {:?} returned {status:?}; it must be refused",
                self.model
            ));
        }
        if status == Status::Error {
            self.model = Model::Error;
            return Ok(status);
        }
        match call {
            Call::Enter => self.model = Model::Initialization,
            Call::Exit => self.model = Model::StepComplete,
            Call::Terminate => self.model = Model::Terminated,
            Call::Reset => {
                self.model = Model::Instantiated;
                self.time = 0.0;
            }
            Call::Setup { start } => self.time = *start,
            Call::Step { h, .. } => self.time += h,
            _ => {}
        }
        Ok(status)
    }

    /// After an error the next step is refused too (errors stick).
    fn check_sticky(&mut self) -> Result<(), String> {
        if self.model == Model::Error {
            let status = fmi2DoStep(self.slave.c, self.time, 1e-3, 1);
            if status != Status::Error {
                return Err(format!("a step after an error returned {status:?}"));
            }
        }
        Ok(())
    }
}

fn sequences() -> usize {
    fuzz_settings::from_env("ROBOFMU_FUZZ_SEQUENCES", 1000)
}

/// The reals whose infinity means something: no torque limit, no friction to damp.
fn may_be_infinite(name: &str) -> bool {
    name.starts_with("tau_max[") || name == "friction_substep"
}

#[test]
fn random_call_sequences_follow_the_state_machine() {
    let seed = fuzz_settings::seed();
    let mut rng = StdRng::seed_from_u64(seed);
    let mut calls = 0;
    for unit in UnitKind::ALL {
        let fmu = Unpacked::export_default_robot(unit, "fuzz-random");
        for k in 0..sequences() {
            let tag = format!("fuzz-{unit}-{k}");
            let mut h = Harness::new(
                unit,
                Unpacked {
                    ..clone_unpacked(&fmu)
                },
                &tag,
            );
            let length = rng.random_range(5..40);
            let mut trace = Vec::new();
            for _ in 0..length {
                let call = h.random_call(&mut rng);
                trace.push(call.clone());
                calls += 1;
                if let Err(e) = h.run(&call).and_then(|_| h.check_sticky()) {
                    panic!(
                        "{} sequence {k} (seed {seed}): {e}\ncalls: {trace:?}\nlog: {:?}",
                        h.unit,
                        log_of(&tag)
                    );
                }
            }
        }
    }
    eprintln!("{calls} calls in {} sequences checked", 5 * sequences());
}

fn clone_unpacked(fmu: &Unpacked) -> Unpacked {
    Unpacked {
        dir: fmu.dir.clone(),
        guid: fmu.guid.clone(),
        variables: fmu.variables.clone(),
    }
}

/// One line per call: `unit KIND` first, then `setup T`, `enter`, `exit`, `terminate`,
/// `reset`, `set NAME VALUE`, `get`, `step H`, `save`, `restore`, `flip BIT`; a line
/// `expect STATUS` checks the status of the call before it.
#[test]
fn the_regression_corpus_replays() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/calls");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(
        !files.is_empty(),
        "{} holds the regression sequences",
        dir.display()
    );
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let mut lines = text
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
        let unit: UnitKind = lines
            .next()
            .and_then(|l| l.strip_prefix("unit "))
            .expect("the first line is `unit KIND`")
            .parse()
            .unwrap();
        let tag = format!("corpus-{}", file.file_stem().unwrap().to_string_lossy());
        let mut h = Harness::new(unit, Unpacked::export_default_robot(unit, &tag), &tag);
        let mut last = Status::Ok;
        for line in lines {
            let words: Vec<&str> = line.split_whitespace().collect();
            let number = |k: usize| words[k].parse::<f64>().unwrap();
            let call = match words[0] {
                "expect" => {
                    let want = match words[1] {
                        "Ok" => Status::Ok,
                        "Warning" => Status::Warning,
                        "Error" => Status::Error,
                        other => panic!("{}: unknown status {other}", file.display()),
                    };
                    assert_eq!(last, want, "{}: `{line}`; log {:?}", file.display(), log_of(&tag));
                    continue;
                }
                "setup" => Call::Setup { start: number(1) },
                "enter" => Call::Enter,
                "exit" => Call::Exit,
                "terminate" => Call::Terminate,
                "reset" => Call::Reset,
                "set" => Call::SetReal {
                    name: words[1].into(),
                    value: number(2),
                },
                "get" => Call::GetAll,
                "step" => Call::Step {
                    h: number(1),
                    at_wrong_time: false,
                },
                "save" => Call::SaveState,
                "restore" => Call::RestoreState,
                "flip" => Call::SerializeRoundTrip {
                    flip: Some(words[1].parse().unwrap()),
                },
                other => panic!("{}: unknown call {other}", file.display()),
            };
            last = h
                .run(&call)
                .unwrap_or_else(|e| panic!("{}: `{line}`: {e}; log {:?}", file.display(), log_of(&tag)));
        }
    }
}
