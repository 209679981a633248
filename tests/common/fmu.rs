//! In-process FMI 2.0 harness: exports a robot's FMUs, unpacks them and drives an
//! instance through robofmu's own C API, collecting log lines; beside it the same
//! unit's FMI 3.0 folder and an in-process fmi3 instance.

#![allow(dead_code)]

use robofmu::Robot;
use robofmu::contract::{
    Description, ExportSettings, Group, LoopParameters, SETTINGS_FILE, URDF_FILE, UnitKind, ValueType,
    identifier,
};
use robofmu::defaults::loop_defaults;
use robofmu::fmi2::types::{CallbackFunctions, Component, ComponentEnvironment, FmiString, FmuState, Status};
use robofmu::fmi2::*;
use robofmu::fmi3;
use robofmu::kinematics::TaskSpace;
use robofmu::package::{FmuArchive, Platform, PlatformLibrary, export_fmu};
use std::ffi::{CStr, CString, c_int};
use std::path::PathBuf;
use std::sync::Mutex;

/// Log lines of every instance, tagged with the instance name.
pub static LOG: Mutex<Vec<(String, Status, String)>> = Mutex::new(Vec::new());

/// Takes the fixed arguments of the FMU's `logger(env, name, status, category, "%s", message)`
/// call: on x86-64 System V the first variadic arguments travel like fixed ones.
extern "C" fn record(
    _env: ComponentEnvironment,
    name: FmiString,
    status: c_int,
    _category: FmiString,
    _format: FmiString,
    message: FmiString,
) {
    // SAFETY: the FMU passes valid C strings.
    let (name, message) = unsafe { (CStr::from_ptr(name), CStr::from_ptr(message)) };
    let status = [
        Status::Ok,
        Status::Warning,
        Status::Discard,
        Status::Error,
        Status::Fatal,
    ][status as usize];
    LOG.lock().unwrap().push((
        name.to_string_lossy().into(),
        status,
        message.to_string_lossy().into(),
    ));
}

pub fn callbacks() -> CallbackFunctions {
    CallbackFunctions {
        // SAFETY: see `record`.
        logger: Some(unsafe {
            std::mem::transmute::<
                extern "C" fn(ComponentEnvironment, FmiString, c_int, FmiString, FmiString, FmiString),
                unsafe extern "C" fn(ComponentEnvironment, FmiString, c_int, FmiString, FmiString, ...),
            >(record)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

/// The log lines of instance `name`.
pub fn log_of(name: &str) -> Vec<(Status, String)> {
    LOG.lock()
        .unwrap()
        .iter()
        .filter(|(n, ..)| n == name)
        .map(|(_, s, m)| (*s, m.clone()))
        .collect()
}

/// Asserts that instance `name` logged a line containing `text`; a failure shows the log.
#[track_caller]
pub fn assert_logged(name: &str, text: &str) {
    let log = log_of(name);
    assert!(
        log.iter().any(|(_, m)| m.contains(text)),
        "{name} logged no {text:?}: {log:?}"
    );
}

/// An unpacked FMU: its folder, GUID and the variable names of its description.
pub struct Unpacked {
    pub dir: PathBuf,
    pub guid: String,
    pub variables: Vec<(String, u32)>,
}

impl Unpacked {
    /// `unit` of the default robot (the PUMA 560) for its tool pose; `tag` keeps the
    /// exports of tests running side by side apart.
    pub fn export_default_robot(unit: UnitKind, tag: &str) -> Unpacked {
        Unpacked::export(
            &Robot::default_robot(),
            robofmu::model::DEFAULT_ROBOT_URDF,
            unit,
            TaskSpace::Pose,
            tag,
        )
    }

    pub fn export(robot: &Robot, urdf: &str, unit: UnitKind, task: TaskSpace, tag: &str) -> Unpacked {
        let parameters = loop_defaults(robot, task, None, 1e-3).unwrap().parameters;
        Unpacked::export_with(robot, urdf, unit, task, parameters, tag)
    }

    /// [`Unpacked::export`] with the loop's parameters given.
    pub fn export_with(
        robot: &Robot,
        urdf: &str,
        unit: UnitKind,
        task: TaskSpace,
        parameters: LoopParameters,
        tag: &str,
    ) -> Unpacked {
        let root = std::env::temp_dir().join(format!("robofmu-test-{}-{tag}-{unit}", std::process::id()));
        // These FMUs run in-process through the rlib's C API, so the archived
        // library is a stand-in (`cargo test` does not build the cdylib).
        let settings = ExportSettings::new(unit, &identifier(&robot.name), robot, urdf, task, parameters);
        let library = PlatformLibrary::new(Platform::LINUX64, b"in-process test FMU");
        let fmu = export_fmu(settings, robot, urdf, &[library], &root).unwrap();
        let archive = FmuArchive::open(&fmu.path).unwrap();
        for (name, bytes) in &archive.files {
            let path = root.join("unpacked").join(name);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, bytes).unwrap();
        }
        let description = archive.model_description().unwrap();
        let variables = description
            .child("ModelVariables")
            .unwrap()
            .children_named("ScalarVariable")
            .map(|v| {
                (
                    v.attribute("name").unwrap().to_owned(),
                    v.attribute("valueReference").unwrap().parse().unwrap(),
                )
            })
            .collect();
        Unpacked {
            dir: root.join("unpacked"),
            guid: fmu.guid,
            variables,
        }
    }

    pub fn resource_uri(&self) -> String {
        url::Url::from_directory_path(self.dir.join("resources"))
            .unwrap()
            .to_string()
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.variables
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .1
    }

    pub fn instantiate(&self, name: &str) -> Slave {
        try_instantiate(self, name).unwrap_or_else(|| panic!("instantiate {name}: {:?}", log_of(name)))
    }
}

/// fmi2Instantiate of `fmu` as `name`, with logging on; None when it fails.
pub fn try_instantiate(fmu: &Unpacked, name: &str) -> Option<Slave> {
    let callbacks = callbacks();
    let (name_c, guid, uri) = (
        CString::new(name).unwrap(),
        CString::new(fmu.guid.clone()).unwrap(),
        CString::new(fmu.resource_uri()).unwrap(),
    );
    // SAFETY: valid C strings and callbacks.
    let c = unsafe { fmi2Instantiate(name_c.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), &callbacks, 0, 1) };
    (!c.is_null()).then(|| Slave { c, name: name.into() })
}

pub struct Slave {
    pub c: Component,
    pub name: String,
}

impl Slave {
    pub fn initialize(&self, start: f64) {
        assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(self.c), Status::Ok);
        let status = fmi2ExitInitializationMode(self.c);
        assert!(status <= Status::Warning, "{status:?}: {:?}", log_of(&self.name));
    }

    pub fn set(&self, vrs: &[u32], values: &[f64]) -> Status {
        // SAFETY: equal lengths.
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get(&self, vrs: &[u32], out: &mut [f64]) -> Status {
        // SAFETY: equal lengths.
        unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    pub fn get_vec(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(self.get(vrs, &mut out), Status::Ok, "{:?}", log_of(&self.name));
        out
    }

    pub fn step(&self, t: f64, h: f64) -> Status {
        fmi2DoStep(self.c, t, h, 1)
    }

    pub fn get_state(&self) -> FmuState {
        let mut state: FmuState = std::ptr::null_mut();
        // SAFETY: a valid state slot.
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut state) }, Status::Ok);
        state
    }

    pub fn set_state(&self, state: FmuState) -> Status {
        // SAFETY: a state from get_state or deserialize (of any instance).
        unsafe { fmi2SetFMUstate(self.c, state) }
    }

    pub fn serialize(&self, state: FmuState) -> Vec<u8> {
        let mut size = 0;
        // SAFETY: a state made by this library.
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) },
            Status::Ok
        );
        let mut bytes = vec![0u8; size];
        // SAFETY: a buffer of the reported size.
        assert_eq!(
            unsafe {
                fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut std::ffi::c_char, size)
            },
            Status::Ok
        );
        bytes
    }

    /// The state the bytes describe, or the status of the refusal.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState, Status> {
        let mut state: FmuState = std::ptr::null_mut();
        // SAFETY: the bytes and a fresh slot.
        let status = unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const std::ffi::c_char,
                bytes.len(),
                &mut state,
            )
        };
        if status == Status::Ok {
            Ok(state)
        } else {
            Err(status)
        }
    }

    /// fmi2Reset, then initialization at t = 0 with the start values.
    pub fn reset_and_initialize(&self) {
        assert_eq!(fmi2Reset(self.c), Status::Ok);
        self.initialize(0.0);
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: the instance this slave owns.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Sets every joint's drive gains kp[i], ki[i], gamma[i] to the same [kp, ki, gamma]
/// (the paper's scalar case).
pub fn set_scalar_gains(slave: &Slave, fmu: &Unpacked, n: usize, gains: [f64; 3]) -> Status {
    let vrs = [vrs(fmu, "kp", n), vrs(fmu, "ki", n), vrs(fmu, "gamma", n)].concat();
    let values: Vec<f64> = gains.iter().flat_map(|&g| std::iter::repeat_n(g, n)).collect();
    slave.set(&vrs, &values)
}

/// Value references of `name[1]..name[n]`.
pub fn vrs(fmu: &Unpacked, name: &str, n: usize) -> Vec<u32> {
    (1..=n).map(|i| fmu.vr(&format!("{name}[{i}]"))).collect()
}

/// What a master sets and reads every step: (input references, input values,
/// output references). Rmrc gets the configuration `q` (away from singularities),
/// the other units small inputs so the plants stay inside their joint limits.
pub fn hot_path(
    fmu: &Unpacked,
    unit: UnitKind,
    n: usize,
    m: usize,
    q: &[f64],
) -> (Vec<u32>, Vec<f64>, Vec<u32>) {
    let (inputs, outputs) = match unit {
        UnitKind::Rmrc => (
            [vrs(fmu, "q", n), vrs(fmu, "xd", m), vrs(fmu, "xd_dot", m)].concat(),
            [vrs(fmu, "vd", n), vrs(fmu, "x_err", m)].concat(),
        ),
        UnitKind::PiDrive => (
            [vrs(fmu, "vd", n), vrs(fmu, "qd", n)].concat(),
            vrs(fmu, "tau", n),
        ),
        UnitKind::Manipulator => (vrs(fmu, "tau", n), [vrs(fmu, "q", n), vrs(fmu, "qd", n)].concat()),
        UnitKind::DrivenManipulator => (
            vrs(fmu, "vd", n),
            [vrs(fmu, "q", n), vrs(fmu, "qd", n), vrs(fmu, "tau", n)].concat(),
        ),
        UnitKind::Trajectory => (vec![], [vrs(fmu, "xd", m), vrs(fmu, "xd_dot", m)].concat()),
    };
    let values = match unit {
        UnitKind::Rmrc => (0..inputs.len())
            .map(|k| if k < n { q[k] } else { 0.1 })
            .collect(),
        _ => vec![1e-3; inputs.len()],
    };
    (inputs, values, outputs)
}

/// An FMU folder of a unit with its FMI 3.0 description, beside the FMI 2.0 one.
pub struct Fmi3Folder {
    pub fmu2: Unpacked,
    pub dir: PathBuf,
    pub description: Description,
}

/// The FMI 2.0 FMU `fmu2` beside the same unit's FMI 3.0 folder.
pub fn with_fmi3(fmu2: Unpacked) -> Fmi3Folder {
    let resources = fmu2.dir.join("resources");
    let read = |name: &str| std::fs::read_to_string(resources.join(name)).unwrap();
    let loaded = robofmu::fmus::load(&read(SETTINGS_FILE), &read(URDF_FILE), &fmu2.guid).unwrap();
    let dir = fmu2.dir.with_file_name("unpacked-fmi3");
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    for entry in std::fs::read_dir(&resources).unwrap() {
        let entry = entry.unwrap();
        std::fs::copy(entry.path(), dir.join("resources").join(entry.file_name())).unwrap();
    }
    std::fs::write(dir.join("modelDescription.xml"), &loaded.description.xml_fmi3).unwrap();
    Fmi3Folder {
        fmu2,
        dir,
        description: loaded.description,
    }
}

impl Fmi3Folder {
    /// The FMI 3.0 value references of the whole arrays the FMI 2.0 references `vrs`
    /// (of Reals) list one after the other.
    pub fn arrays_of(&self, vrs: &[u32]) -> Vec<u32> {
        let table = &self.description.table;
        let mut arrays = Vec::new();
        let mut at = 0;
        while at < vrs.len() {
            let k = table
                .groups
                .iter()
                .position(|g| {
                    table.group_values(g)
                        == (
                            ValueType::Real,
                            vrs[at] as usize..vrs[at] as usize + g.variables.len(),
                        )
                })
                .expect("whole arrays");
            arrays.push(Group::reference(k));
            at += table.groups[k].variables.len();
        }
        arrays
    }

    /// An instance through robofmu's own fmi3 functions, initialized at t = 0.
    pub fn instantiate_in_process(&self) -> Instance3 {
        let token = CString::new(self.fmu2.guid.clone()).unwrap();
        let path = CString::new(self.dir.join("resources").display().to_string()).unwrap();
        // SAFETY: valid C strings; no callbacks.
        let c = unsafe {
            fmi3::fmi3InstantiateCoSimulation(
                c"in-process".as_ptr(),
                token.as_ptr(),
                path.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                None,
                None,
            )
        };
        assert!(!c.is_null());
        assert_eq!(
            fmi3::fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            Status::Ok
        );
        assert!(fmi3::fmi3ExitInitializationMode(c) <= Status::Warning);
        Instance3 { c }
    }
}

/// An instance of robofmu's fmi3 functions, freed when dropped.
pub struct Instance3 {
    pub c: *mut std::ffi::c_void,
}

impl Instance3 {
    pub fn set(&self, vrs: &[u32], values: &[f64]) -> Status {
        // SAFETY: the arrays given.
        unsafe { fmi3::fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }

    pub fn get(&self, vrs: &[u32], out: &mut [f64]) -> Status {
        // SAFETY: the buffer given.
        unsafe { fmi3::fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }
    }

    pub fn step(&self, t: f64, h: f64) -> Status {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: writable results.
        unsafe {
            fmi3::fmi3DoStep(
                self.c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        }
    }
}

impl Drop for Instance3 {
    fn drop(&mut self) {
        // SAFETY: the instance this value owns.
        unsafe { fmi3::fmi3FreeInstance(self.c) };
    }
}
