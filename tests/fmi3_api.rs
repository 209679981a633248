//! The FMI 3.0 side of the shared library: the 3.0 modelDescription.xml of every
//! unit (arrays, structure, capability flags; FMPy's validator, an independent
//! oracle, on a hand-packed FMU), and the fmi3 C API driven in-process against the
//! FMI 2.0 API of the same unit.

mod common;

use common::fmu::Unpacked;
use common::repo_path;
use robofmu::Robot;
use robofmu::contract::{Description, SETTINGS_FILE, URDF_FILE, UnitKind};
use robofmu::kinematics::TaskSpace;
use robofmu::xml_tree::Element;
use std::path::{Path, PathBuf};

/// An FMU folder of `unit` with its FMI 3.0 description beside an FMI 2.0 one.
struct Fmi3Folder {
    fmu2: Unpacked,
    dir: PathBuf,
    description: Description,
}

fn export(unit: UnitKind, tag: &str) -> Fmi3Folder {
    let text = std::fs::read_to_string(repo_path("robots/cicese_2dof.urdf")).unwrap();
    let robot = Robot::from_urdf_str(&text, None).unwrap();
    let fmu2 = Unpacked::export(&robot, &text, unit, TaskSpace::Planar([0, 2]), tag);
    let resources = fmu2.dir.join("resources");
    let read = |name: &str| std::fs::read_to_string(resources.join(name)).unwrap();
    let loaded = robofmu::fmus::load(&read(SETTINGS_FILE), &read(URDF_FILE), &fmu2.guid).unwrap();
    let dir = fmu2.dir.with_file_name("unpacked-fmi3");
    copy_dir(&resources, &dir.join("resources"));
    std::fs::write(dir.join("modelDescription.xml"), &loaded.description.xml_fmi3).unwrap();
    Fmi3Folder {
        fmu2,
        dir,
        description: loaded.description,
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        std::fs::copy(entry.path(), to.join(entry.file_name())).unwrap();
    }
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
    let library = std::fs::read(repo_path("target/release/librobofmu.so")).unwrap();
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
    for unit in UnitKind::ALL {
        let fmu = export(unit, "fmpy3");
        let path = fmu.dir.with_file_name(format!("{unit}-fmi3.fmu"));
        pack(&fmu, &path);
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
