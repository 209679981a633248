//! The FMI 3.0 side of the shared library: the 3.0 modelDescription.xml of every
//! unit (arrays, structure, capability flags; FMPy's validator and simulator,
//! independent oracles, on hand-packed FMUs), and the fmi3 C API of the built
//! librobofmu.so, loaded as an importer loads it, against the FMI 2.0 API of the same
//! unit.

mod common;

use common::fmu::{Fmi3Folder, Unpacked, hot_path, with_fmi3};
use common::repo_path;
use robofmu::Robot;
use robofmu::contract::{Causality, Group, UnitKind, ValueType, VariableTable};
use robofmu::fmi2::types::Status;
use robofmu::kinematics::TaskSpace;
use robofmu::xml_tree::Element;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::Path;
use std::sync::Mutex;

/// `unit` of the planar two-link arm.
fn export(unit: UnitKind, tag: &str) -> Fmi3Folder {
    let text = std::fs::read_to_string(repo_path("robots/cicese_2dof.urdf")).unwrap();
    let robot = Robot::from_urdf_str(&text, None).unwrap();
    with_fmi3(Unpacked::export(
        &robot,
        &text,
        unit,
        TaskSpace::Planar([0, 2]),
        tag,
    ))
}

fn parse(xml: &str) -> Element {
    robofmu::xml_tree::parse_xml(xml, "modelDescription.xml").unwrap()
}

#[test]
fn every_vector_is_one_array_variable_with_its_dimension() {
    for unit in UnitKind::ALL {
        let fmu = export(unit, "md3");
        let root = parse(&fmu.description.xml_fmi3);
        assert_eq!(root.attribute("fmiVersion"), Some("3.0"));
        assert_eq!(root.attribute("instantiationToken"), Some(fmu.fmu2.guid.as_str()));
        let cs = root.child("CoSimulation").unwrap();
        for (flag, value) in [
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
            ("providesIntermediateUpdate", "false"),
            ("hasEventMode", "false"),
        ] {
            assert_eq!(cs.attribute(flag), Some(value), "{unit}: {flag}");
        }
        let variables: Vec<&Element> = root.child("ModelVariables").unwrap().children.iter().collect();
        let (time, variables) = variables.split_first().unwrap();
        assert_eq!(time.attribute("causality"), Some("independent"));
        assert_eq!(time.attribute("valueReference"), Some("0"));
        let table = &fmu.description.table;
        assert_eq!(variables.len(), table.groups.len(), "{unit}");
        let mut elements = 0;
        for (k, (v, group)) in variables.iter().zip(&table.groups).enumerate() {
            assert_eq!(v.attribute("name"), Some(group.name));
            assert_eq!(v.attribute("valueReference"), Some((k + 1).to_string().as_str()));
            let dimension = v.child("Dimension").and_then(|d| d.attribute("start"));
            let n = group.variables.len();
            if group.array {
                assert_eq!(dimension, Some(n.to_string().as_str()), "{unit}: {}", group.name);
            } else {
                assert_eq!(dimension, None, "{unit}: {}", group.name);
            }
            let first = &table.variables[group.variables.start];
            if let Some(start) = v.attribute("start") {
                assert_eq!(start.split_whitespace().count(), n, "{unit}: {}", group.name);
            } else {
                assert!(!first.has_start(), "{unit}: {} has no start", group.name);
            }
            assert_eq!(v.attribute("unit"), first.unit, "{unit}: {}", group.name);
            elements += n;
        }
        assert_eq!(elements, table.variables.len());
        let structure = root.child("ModelStructure").unwrap();
        let outputs = structure.children_named("Output").count();
        assert!(outputs > 0, "{unit}");
        assert_eq!(structure.children_named("InitialUnknown").count(), outputs);
    }
}

/// The unit's FMU packed as FMI 3.0 with this build's shared library.
fn pack(fmu: &Fmi3Folder, path: &Path) {
    let root = parse(&fmu.description.xml_fmi3);
    let id = root
        .child("CoSimulation")
        .unwrap()
        .attribute("modelIdentifier")
        .unwrap();
    let library = std::fs::read(common::library_of_this_build()).unwrap();
    let file = std::fs::File::create(path).unwrap();
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    std::io::Write::write_all(&mut zip, fmu.description.xml_fmi3.as_bytes()).unwrap();
    zip.start_file(format!("binaries/x86_64-linux/{id}.so"), options)
        .unwrap();
    std::io::Write::write_all(&mut zip, &library).unwrap();
    for entry in std::fs::read_dir(fmu.dir.join("resources")).unwrap() {
        let entry = entry.unwrap();
        zip.start_file(
            format!("resources/{}", entry.file_name().to_string_lossy()),
            options,
        )
        .unwrap();
        std::io::Write::write_all(&mut zip, &std::fs::read(entry.path()).unwrap()).unwrap();
    }
    zip.finish().unwrap();
}

#[test]
fn fmpy_validates_every_unit_packed_as_fmi3() {
    // The planar arm (one unit per array) and the PUMA 560's pose task (x in m and rad).
    let planar = UnitKind::ALL.map(|unit| export(unit, "fmpy3"));
    let pose = UnitKind::ALL.map(|unit| with_fmi3(Unpacked::export_default_robot(unit, "fmpy3-pose")));
    for fmu in planar.iter().chain(&pose) {
        let unit = fmu
            .fmu2
            .dir
            .parent()
            .unwrap()
            .file_name()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        let path = fmu.dir.with_file_name("fmi3.fmu");
        pack(fmu, &path);
        let output = std::process::Command::new(repo_path(".venv/bin/python"))
            .args([
                "-c",
                "import sys; from fmpy.validation import validate_fmu; p = validate_fmu(sys.argv[1]); print('\\n'.join(p)); sys.exit(len(p) > 0)",
            ])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            output.status.success(),
            "{unit}: {}{}",
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        );
    }
}

/// The fmi3 functions of the built shared library, loaded as an importer loads them.
struct Fmi3 {
    _library: libloading::Library,
    instantiate: unsafe extern "C" fn(
        FmiString,
        FmiString,
        FmiString,
        bool,
        bool,
        bool,
        bool,
        *const u32,
        usize,
        *mut c_void,
        Option<unsafe extern "C" fn(*mut c_void, c_int, FmiString, FmiString)>,
        *const c_void,
    ) -> *mut c_void,
    free: unsafe extern "C" fn(*mut c_void),
    enter_initialization: unsafe extern "C" fn(*mut c_void, bool, f64, f64, bool, f64) -> c_int,
    exit_initialization: unsafe extern "C" fn(*mut c_void) -> c_int,
    get_float64: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut f64, usize) -> c_int,
    set_float64: unsafe extern "C" fn(*mut c_void, *const u32, usize, *const f64, usize) -> c_int,
    get_boolean: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut bool, usize) -> c_int,
    get_int32: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut i32, usize) -> c_int,
    do_step:
        unsafe extern "C" fn(*mut c_void, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> c_int,
    get_state: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> c_int,
    set_state: unsafe extern "C" fn(*mut c_void, *mut c_void) -> c_int,
    free_state: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> c_int,
    serialized_size: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut usize) -> c_int,
    serialize: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut u8, usize) -> c_int,
    deserialize: unsafe extern "C" fn(*mut c_void, *const u8, usize, *mut *mut c_void) -> c_int,
    reset: unsafe extern "C" fn(*mut c_void) -> c_int,
    terminate: unsafe extern "C" fn(*mut c_void) -> c_int,
}

type FmiString = *const c_char;

/// Log lines of the fmi3 instances: (instance environment tag, status, message).
static LOG3: Mutex<Vec<(usize, c_int, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn record(env: *mut c_void, status: c_int, _category: FmiString, message: FmiString) {
    // SAFETY: the FMU passes a valid C string.
    let message = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    LOG3.lock().unwrap().push((env as usize, status, message));
}

fn log3(tag: usize) -> Vec<String> {
    LOG3.lock()
        .unwrap()
        .iter()
        .filter(|(t, ..)| *t == tag)
        .map(|(_, s, m)| format!("[{s}] {m}"))
        .collect()
}

impl Fmi3 {
    fn load() -> Fmi3 {
        // SAFETY: robofmu's own library, whose initializers are plain Rust.
        let library = unsafe { libloading::Library::new(common::library_of_this_build()) }.unwrap();
        // SAFETY: each symbol has the signature of fmi3FunctionTypes.h.
        unsafe {
            macro_rules! sym {
                ($name:literal) => {
                    *library.get($name).unwrap()
                };
            }
            Fmi3 {
                instantiate: sym!(b"fmi3InstantiateCoSimulation"),
                free: sym!(b"fmi3FreeInstance"),
                enter_initialization: sym!(b"fmi3EnterInitializationMode"),
                exit_initialization: sym!(b"fmi3ExitInitializationMode"),
                get_float64: sym!(b"fmi3GetFloat64"),
                set_float64: sym!(b"fmi3SetFloat64"),
                get_boolean: sym!(b"fmi3GetBoolean"),
                get_int32: sym!(b"fmi3GetInt32"),
                do_step: sym!(b"fmi3DoStep"),
                get_state: sym!(b"fmi3GetFMUState"),
                set_state: sym!(b"fmi3SetFMUState"),
                free_state: sym!(b"fmi3FreeFMUState"),
                serialized_size: sym!(b"fmi3SerializedFMUStateSize"),
                serialize: sym!(b"fmi3SerializeFMUState"),
                deserialize: sym!(b"fmi3DeserializeFMUState"),
                reset: sym!(b"fmi3Reset"),
                terminate: sym!(b"fmi3Terminate"),
                _library: library,
            }
        }
    }
}

/// fmi3InstantiateCoSimulation of `fmu` with early returns allowed, logging on; `tag`
/// is the instance environment.
fn instantiate(api: &Fmi3, fmu: &Fmi3Folder, tag: usize, event_mode_used: bool) -> *mut c_void {
    let name = CString::new(format!("fmi3-{tag}")).unwrap();
    let token = CString::new(fmu.fmu2.guid.clone()).unwrap();
    let path = CString::new(format!("{}/", fmu.dir.join("resources").display())).unwrap();
    // SAFETY: valid C strings and callback.
    unsafe {
        (api.instantiate)(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            false,
            true,
            event_mode_used,
            true,
            std::ptr::null(),
            0,
            tag as *mut c_void,
            Some(record),
            std::ptr::null(),
        )
    }
}

/// One fmi3 instance; `tag` is its instance environment, which tells its log lines apart.
struct Slave3<'a> {
    api: &'a Fmi3,
    c: *mut c_void,
    tag: usize,
}

impl<'a> Slave3<'a> {
    fn instantiate(api: &'a Fmi3, fmu: &Fmi3Folder, tag: usize) -> Slave3<'a> {
        let c = instantiate(api, fmu, tag, false);
        assert!(!c.is_null(), "instantiate: {:?}", log3(tag));
        Slave3 { api, c, tag }
    }

    fn initialize(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                (self.api.enter_initialization)(self.c, false, 0.0, 0.0, false, 0.0),
                0
            );
            let status = (self.api.exit_initialization)(self.c);
            assert!(status <= 1, "{status}: {:?}", log3(self.tag));
        }
    }

    fn get(&self, vrs: &[u32], n: usize) -> Result<Vec<f64>, c_int> {
        let mut out = vec![0.0; n];
        // SAFETY: n values.
        let status = unsafe { (self.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        if status == 0 { Ok(out) } else { Err(status) }
    }

    fn set(&self, vrs: &[u32], values: &[f64]) -> c_int {
        // SAFETY: the values given.
        unsafe { (self.api.set_float64)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }

    /// Steps from `t` by `h`: the status, terminateSimulation and lastSuccessfulTime.
    fn step(&self, t: f64, h: f64) -> (c_int, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: writable results.
        let status = unsafe {
            (self.api.do_step)(
                self.c,
                t,
                h,
                false,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        assert!(!event && !early, "eventHandlingNeeded and earlyReturn are false");
        (status, terminate, last)
    }
}

impl Drop for Slave3<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance this slave owns.
        unsafe { (self.api.free)(self.c) };
    }
}

/// The FMI 3.0 value references and sizes of `table`'s groups of causality `causality`
/// and value type `value_type`, with their FMI 2.0 element references.
fn groups(table: &VariableTable, causality: Causality, value_type: ValueType) -> Vec<(u32, Vec<u32>)> {
    table
        .groups
        .iter()
        .enumerate()
        .filter_map(|(k, g)| {
            let (t, elements) = table.group_values(g);
            (t == value_type && table.variables[g.variables.start].causality == causality)
                .then(|| (Group::reference(k), elements.map(|e| e as u32).collect()))
        })
        .collect()
}

#[test]
fn every_unit_steps_through_fmi3_as_through_fmi2() {
    let api = Fmi3::load();
    let q = [0.1, 0.6, -2.0, 0.3, 0.5, -0.2];
    for (k, unit) in UnitKind::ALL.into_iter().enumerate() {
        let fmu = with_fmi3(Unpacked::export_default_robot(unit, "cmp3"));
        let slave2 = fmu.fmu2.instantiate(&format!("cmp3-{unit}"));
        slave2.initialize(0.0);
        let slave3 = Slave3::instantiate(&api, &fmu, 100 + k);
        slave3.initialize();
        let table = &fmu.description.table;
        let (inputs2, values2, _) = hot_path(&fmu.fmu2, unit, 6, 6, &q);
        assert_eq!(slave2.set(&inputs2, &values2), Status::Ok);
        // The same inputs as whole arrays, all in one call.
        let inputs = groups(table, Causality::Input, ValueType::Real);
        let (vrs3, elements2): (Vec<u32>, Vec<Vec<u32>>) = inputs.into_iter().unzip();
        let values3 = slave2.get_vec(&elements2.concat());
        assert_eq!(slave3.set(&vrs3, &values3), 0, "{unit}: {:?}", log3(slave3.tag));
        let outputs = groups(table, Causality::Output, ValueType::Real);
        let (out3, out2): (Vec<u32>, Vec<Vec<u32>>) = outputs.into_iter().unzip();
        let out2 = out2.concat();
        let booleans = groups(table, Causality::Output, ValueType::Boolean);
        let mut worst: f64 = 0.0;
        let h = 1e-3;
        for step in 0..200 {
            let t = step as f64 * h;
            assert_eq!(slave2.step(t, h), Status::Ok, "{unit}");
            let (status, terminate, last) = slave3.step(t, h);
            assert_eq!((status, terminate), (0, false), "{unit}: {:?}", log3(slave3.tag));
            assert_eq!(last, t + h);
            let a = slave2.get_vec(&out2);
            let b = slave3.get(&out3, out2.len()).unwrap();
            for (x, y) in a.iter().zip(&b) {
                worst = worst.max((x - y).abs());
            }
            for (vr3, elements) in &booleans {
                let mut b2 = vec![0; elements.len()];
                // SAFETY: one value per reference.
                let s2 = unsafe {
                    robofmu::fmi2::fmi2GetBoolean(
                        slave2.c,
                        elements.as_ptr(),
                        elements.len(),
                        b2.as_mut_ptr(),
                    )
                };
                let mut b3 = vec![false; elements.len()];
                // SAFETY: the array's elements.
                let s3 = unsafe { (api.get_boolean)(slave3.c, vr3, 1, b3.as_mut_ptr(), b3.len()) };
                assert_eq!((s2, s3), (Status::Ok, 0));
                assert_eq!(b2.iter().map(|&x| x != 0).collect::<Vec<_>>(), b3, "{unit}");
            }
        }
        // time is value reference 0.
        assert_eq!(slave3.get(&[0], 1).unwrap(), vec![200.0 * h]);
        assert!(
            worst <= 1e-12,
            "{unit}: FMI 3.0 and 2.0 outputs differ by {worst:e}"
        );
        println!(
            "{unit}: {} outputs over 200 steps, largest difference {worst:e}",
            out2.len()
        );
    }
}

/// The FMI 3.0 value reference of the variable `name`.
fn reference(table: &VariableTable, name: &str) -> u32 {
    let k = table.groups.iter().position(|g| g.name == name).unwrap();
    Group::reference(k)
}

#[test]
fn bad_fmi3_calls_are_errors_that_say_why_and_stick_until_reset() {
    let api = Fmi3::load();
    let fmu = export(UnitKind::Manipulator, "bad3");
    let table = &fmu.description.table;
    let (tau, q, q0) = (
        reference(table, "tau"),
        reference(table, "q"),
        reference(table, "q0"),
    );
    let slave = Slave3::instantiate(&api, &fmu, 200);
    let logged = |text: &str| {
        let log = log3(slave.tag);
        assert!(log.iter().any(|m| m.contains(text)), "no {text:?} in {log:?}");
    };
    let reset = || {
        // SAFETY: a live instance.
        assert_eq!(unsafe { (api.reset)(slave.c) }, 0);
        slave.initialize();
    };
    // Stepping before initialization: an illegal call, and the step asks to stop.
    assert_eq!(slave.step(0.0, 1e-3), (3, true, 0.0));
    logged("fmi3DoStep: illegal call sequence: not allowed in state Instantiated");
    // In the Error state the getters still answer; stepping does not.
    assert!(slave.get(&[q], 2).is_ok());
    assert_eq!(slave.step(0.0, 1e-3).0, 3);
    logged("after an error: fmi3Reset, or fmi3SetFMUState");
    reset();
    let bad: [(&str, &dyn Fn() -> c_int); 7] = [
        ("'tau[1]' cannot be set to NaN", &|| {
            slave.set(&[tau], &[f64::NAN, 0.0])
        }),
        ("unknown value reference 999", &|| slave.set(&[999], &[0.0])),
        (
            "nValues is 3, but the value references given hold 2 values",
            &|| slave.set(&[tau], &[0.0; 3]),
        ),
        ("cannot set 'time'", &|| slave.set(&[0], &[1.0])),
        ("cannot set 'q[1]'", &|| slave.set(&[q], &[0.0, 0.0])),
        ("a fixed parameter cannot change after initialization", &|| {
            slave.set(&[q0], &[0.0, 0.0])
        }),
        ("communicationStepSize 0 must be a finite number > 0", &|| {
            let (status, terminate, last) = slave.step(0.0, 0.0);
            assert!(terminate && last == 0.0);
            status
        }),
    ];
    for (message, call) in bad {
        assert_eq!(call(), 3, "{message}");
        logged(message);
        // Sticky: nothing but reset, the FMU-state functions and the getters goes on.
        assert_eq!(slave.step(0.0, 1e-3).0, 3, "{message}");
        reset();
    }
    // Step Mode by its FMI 3.0 name.
    // SAFETY: a live instance.
    assert_eq!(unsafe { (api.exit_initialization)(slave.c) }, 3);
    logged("fmi3ExitInitializationMode: illegal call sequence: not allowed in state Step Mode");
    reset();
    // A Boolean output read as Float64 names its type.
    let outside = reference(table, "outside_limits");
    assert_eq!(slave.get(&[outside], 2), Err(3));
    logged("is 'outside_limits', a Boolean variable, not Float64");
    reset();
}

#[test]
fn fmi3_states_restore_and_serialize_the_simulation_bit_for_bit() {
    let api = Fmi3::load();
    let fmu = export(UnitKind::Manipulator, "state3");
    let table = &fmu.description.table;
    let (tau, q, qd) = (
        reference(table, "tau"),
        reference(table, "q"),
        reference(table, "qd"),
    );
    let slave = Slave3::instantiate(&api, &fmu, 300);
    slave.initialize();
    assert_eq!(slave.set(&[tau], &[0.5, -0.25]), 0);
    for k in 0..50 {
        assert_eq!(slave.step(k as f64 * 1e-3, 1e-3).0, 0);
    }
    let mut state = std::ptr::null_mut();
    // SAFETY: a fresh state slot.
    assert_eq!(unsafe { (api.get_state)(slave.c, &mut state) }, 0);
    let run = |from: usize| {
        for k in from..from + 50 {
            assert_eq!(slave.step(k as f64 * 1e-3, 1e-3).0, 0);
        }
        slave.get(&[q, qd, 0], 5).unwrap()
    };
    let first = run(50);
    // SAFETY: the state taken above.
    assert_eq!(unsafe { (api.set_state)(slave.c, state) }, 0);
    assert_eq!(slave.get(&[0], 1).unwrap(), vec![50e-3]);
    let again = run(50);
    assert_eq!(
        first.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        again.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    // Serialized and read back by another instance, the state goes on alike; a
    // corrupted copy is refused by its checksum.
    let mut size = 0;
    // SAFETY: the state taken above and a buffer of the size reported.
    let bytes = unsafe {
        assert_eq!((api.serialized_size)(slave.c, state, &mut size), 0);
        let mut bytes = vec![0u8; size];
        assert_eq!((api.serialize)(slave.c, state, bytes.as_mut_ptr(), size), 0);
        bytes
    };
    let other = Slave3::instantiate(&api, &fmu, 301);
    let mut copy = std::ptr::null_mut();
    // SAFETY: the bytes and a fresh slot.
    unsafe {
        assert_eq!((api.deserialize)(other.c, bytes.as_ptr(), size, &mut copy), 0);
        assert_eq!((api.set_state)(other.c, copy), 0);
        assert_eq!((api.free_state)(other.c, &mut copy), 0);
    }
    for k in 50..100 {
        assert_eq!(other.step(k as f64 * 1e-3, 1e-3).0, 0);
    }
    let copied = other.get(&[q, qd, 0], 5).unwrap();
    assert_eq!(
        first.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        copied.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    let mut corrupted = bytes.clone();
    corrupted[size / 2] ^= 1;
    // SAFETY: the bytes and a fresh slot.
    assert_eq!(
        unsafe { (api.deserialize)(other.c, corrupted.as_ptr(), size, &mut copy) },
        3
    );
    assert!(
        log3(other.tag)
            .iter()
            .any(|m| m.contains("checksum does not match")),
        "{:?}",
        log3(other.tag)
    );
    // SAFETY: the state taken above, freed once.
    assert_eq!(unsafe { (api.free_state)(slave.c, &mut state) }, 0);
    assert!(state.is_null());
}

#[test]
fn the_trajectory_reports_its_shape_as_int32_and_instantiation_refuses_event_mode() {
    let api = Fmi3::load();
    let fmu = export(UnitKind::Trajectory, "int3");
    let table = &fmu.description.table;
    let shape = reference(table, "shape");
    let slave = Slave3::instantiate(&api, &fmu, 400);
    slave.initialize();
    let mut value = [-1];
    // SAFETY: one value.
    assert_eq!(
        unsafe { (api.get_int32)(slave.c, &shape, 1, value.as_mut_ptr(), 1) },
        0
    );
    let start = table.variables[table
        .groups
        .iter()
        .find(|g| g.name == "shape")
        .unwrap()
        .variables
        .start]
        .start;
    assert_eq!(start, robofmu::contract::Start::Integer(value[0]));
    let c = instantiate(&api, &fmu, 401, true);
    assert!(c.is_null());
    assert!(
        log3(401).iter().any(|m| m.contains("eventModeUsed is true")),
        "{:?}",
        log3(401)
    );
}

#[test]
fn fmpy_simulates_every_unit_as_fmi3_as_robofmu_does_as_fmi2() {
    let script = "import sys, json, fmpy\n\
        r = fmpy.simulate_fmu(sys.argv[1], stop_time=0.05, output_interval=1e-3, step_size=1e-3)\n\
        last = r[-1]\n\
        print(json.dumps({n: getattr(last[n], 'tolist', lambda: last[n])() for n in r.dtype.names}))";
    for unit in UnitKind::ALL {
        let fmu = export(unit, "sim3");
        let path = fmu.dir.with_file_name(format!("{unit}-fmi3.fmu"));
        pack(&fmu, &path);
        let output = std::process::Command::new(repo_path(".venv/bin/python"))
            .args(["-c", script])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            output.status.success(),
            "{unit}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        let recorded: serde_json::Map<String, serde_json::Value> =
            serde_json::from_slice(&output.stdout).unwrap();
        let slave = fmu.fmu2.instantiate(&format!("sim3-{unit}"));
        slave.initialize(0.0);
        for k in 0..50 {
            assert_eq!(slave.step(k as f64 * 1e-3, 1e-3), Status::Ok);
        }
        let table = &fmu.description.table;
        let mut compared = 0;
        for (_, elements) in groups(table, Causality::Output, ValueType::Real) {
            let name = table.find(ValueType::Real, elements[0]).unwrap().name.clone();
            let name = name.split('[').next().unwrap();
            let Some(values) = recorded.get(name) else {
                continue;
            };
            let fmpy: Vec<f64> = match values {
                serde_json::Value::Array(a) => a.iter().map(|x| x.as_f64().unwrap()).collect(),
                x => vec![x.as_f64().unwrap()],
            };
            let ours = slave.get_vec(&elements);
            let worst = fmpy
                .iter()
                .zip(&ours)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(
                worst <= 1e-12,
                "{unit} {name}: FMPy (FMI 3.0) {fmpy:?}, robofmu (FMI 2.0) {ours:?}"
            );
            compared += 1;
        }
        assert!(compared > 0, "{unit}: FMPy recorded {:?}", recorded.keys());
    }
}

/// Where the FMI 3.0 Co-Simulation state machine (without Event Mode) is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    Error,
}

#[test]
fn random_fmi3_call_sequences_follow_the_state_machine() {
    use Mode::*;
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};
    let api = Fmi3::load();
    let mut rng = StdRng::seed_from_u64(3);
    for (k, unit) in [UnitKind::Manipulator, UnitKind::Rmrc, UnitKind::DrivenManipulator]
        .into_iter()
        .enumerate()
    {
        let fmu = export(unit, "seq3");
        let table = &fmu.description.table;
        let inputs = groups(table, Causality::Input, ValueType::Real);
        let outputs = groups(table, Causality::Output, ValueType::Real);
        let (out3, out2): (Vec<u32>, Vec<Vec<u32>>) = outputs.into_iter().unzip();
        let n_out = out2.concat().len();
        let slave = Slave3::instantiate(&api, &fmu, 500 + k);
        let mut mode = Instantiated;
        let mut saved: Option<(*mut c_void, Mode, f64)> = None;
        let mut time = 0.0;
        let (mut steps, mut errors) = (0, 0);
        for call in 0..3000 {
            // Half the calls carry the simulation on, so that every state is reached.
            let choice = if rng.random_range(0..2) == 0 {
                match mode {
                    Instantiated => 0,
                    Initialization => 1,
                    Step => [2, 2, 2, 4, 9][rng.random_range(0..5)],
                    Terminated | Error => 3,
                }
            } else {
                rng.random_range(0..10)
            };
            let allowed = match choice {
                0 => mode == Instantiated,
                1 => mode == Initialization,
                2 | 6 => mode == Step,
                3 | 7 | 8 => true,
                4 => matches!(mode, Instantiated | Initialization | Step),
                _ => matches!(mode, Initialization | Step | Terminated | Error),
            };
            // SAFETY: a live instance; buffers of the sizes passed.
            let status = unsafe {
                match choice {
                    0 => (api.enter_initialization)(slave.c, false, 0.0, 0.0, false, 0.0),
                    1 => (api.exit_initialization)(slave.c),
                    2 => {
                        let h = [1e-3, 1e-3, 2e-3, 0.0, -1e-3, f64::NAN][rng.random_range(0..6)];
                        let (status, terminate, last) = slave.step(time, h);
                        assert_eq!(terminate, status >= 3, "call {call}");
                        if status <= 1 {
                            time += h;
                        }
                        assert_eq!(last, time, "call {call}");
                        status
                    }
                    3 => (api.reset)(slave.c),
                    4 => {
                        let (vr, elements) = &inputs[rng.random_range(0..inputs.len())];
                        let x = [0.1, -0.2, 0.05, f64::NAN, 1e308, f64::INFINITY][rng.random_range(0..6)];
                        slave.set(&[*vr], &vec![x; elements.len()])
                    }
                    6 => (api.terminate)(slave.c),
                    7 => {
                        if let Some((state, ..)) = saved.as_mut() {
                            (api.free_state)(slave.c, state);
                        }
                        let mut state = std::ptr::null_mut();
                        let status = (api.get_state)(slave.c, &mut state);
                        saved = Some((state, mode, time));
                        status
                    }
                    8 => match saved {
                        Some((state, ..)) => (api.set_state)(slave.c, state),
                        None => 0,
                    },
                    _ => match slave.get(&out3, n_out) {
                        Ok(values) => {
                            assert!(values.iter().all(|x| x.is_finite()), "call {call}: {values:?}");
                            0
                        }
                        Err(status) => status,
                    },
                }
            };
            assert!(
                status != 4,
                "{unit}: call {call} was fatal: {:?}",
                log3(slave.tag)
            );
            steps += (choice == 2 && status <= 1) as usize;
            errors += (status == 3) as usize;
            if !allowed {
                assert_eq!(status, 3, "{unit}: call {call} ({choice}) in {mode:?}");
            }
            mode = match (status, choice) {
                (3.., _) => Error,
                (_, 0) => Initialization,
                (_, 1) => Step,
                (_, 3) => {
                    time = 0.0;
                    Instantiated
                }
                (_, 6) => Terminated,
                (_, 8) => match saved {
                    Some((_, saved_mode, saved_time)) => {
                        time = saved_time;
                        saved_mode
                    }
                    None => mode,
                },
                _ => mode,
            };
        }
        println!("{unit}: 3000 calls, {steps} steps taken, {errors} errors");
        assert!(
            steps > 50 && errors > 50,
            "{unit}: {steps} steps, {errors} errors"
        );
        if let Some((mut state, ..)) = saved {
            // SAFETY: the last state taken.
            unsafe { (api.free_state)(slave.c, &mut state) };
        }
    }
}
