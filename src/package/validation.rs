//! Structural checks of an FMI 2.0 Co-Simulation FMU (`robofmu validate`): the
//! archive layout, modelDescription.xml against the standard's rules, and, for FMUs
//! robofmu exported, that the description is what the resources regenerate.

use super::fmu_reader::FmuArchive;
use super::platform_binary::{PLATFORMS, PlatformBinary, read_platform_binary};
use crate::contract::{SETTINGS_FILE, URDF_FILE};
use crate::fmus::load;
use crate::xml_tree::Element;
use std::collections::HashSet;
use std::path::Path;

/// Child elements of fmiModelDescription in the order the XSD requires.
const ELEMENT_ORDER: [&str; 8] = [
    "ModelExchange",
    "CoSimulation",
    "UnitDefinitions",
    "TypeDefinitions",
    "LogCategories",
    "DefaultExperiment",
    "VendorAnnotations",
    "ModelVariables",
];

/// What `validate` found: every problem, each naming the element at fault (none when the
/// FMU is sound), and what each platform binary is.
#[derive(Debug, Default)]
pub struct Validation {
    pub problems: Vec<String>,
    /// (archive path, what it is) of every binaries/<platform>/<modelIdentifier> library.
    pub binaries: Vec<(String, PlatformBinary)>,
}

pub fn validate(path: &Path) -> Validation {
    let failed = |e| Validation {
        problems: vec![e],
        binaries: Vec::new(),
    };
    let archive = match FmuArchive::open(path) {
        Ok(archive) => archive,
        Err(e) => return failed(e),
    };
    let root = match archive.model_description() {
        Ok(root) => root,
        Err(e) => return failed(e),
    };
    let mut validation = Validation::default();
    check_description(&root, &mut validation.problems);
    check_archive(&archive, &root, &mut validation);
    validation
}

fn check_description(root: &Element, problems: &mut Vec<String>) {
    let mut report = |p: String| problems.push(p);
    if root.name != "fmiModelDescription" {
        report(format!(
            "the root element is <{}>, not <fmiModelDescription>",
            root.name
        ));
        return;
    }
    if root.attribute("fmiVersion") != Some("2.0") {
        report(format!(
            "fmiVersion is {:?}, not \"2.0\"",
            root.attribute("fmiVersion")
        ));
    }
    for attribute in ["modelName", "guid"] {
        if root.attribute(attribute).is_none_or(str::is_empty) {
            report(format!("fmiModelDescription has no {attribute}"));
        }
    }
    let order: Vec<usize> = root
        .children
        .iter()
        .map(|c| match ELEMENT_ORDER.iter().position(|n| *n == c.name) {
            Some(k) => k,
            None if c.name == "ModelStructure" => ELEMENT_ORDER.len(),
            None => {
                report(format!("unknown element <{}> in fmiModelDescription", c.name));
                usize::MAX
            }
        })
        .collect();
    if order.windows(2).any(|w| w[0] >= w[1] && w[0] != usize::MAX) {
        report("the elements of fmiModelDescription are not in the XSD order (or repeat)".into());
    }
    match root.child("CoSimulation") {
        Some(cs) if cs.attribute("modelIdentifier").is_some_and(|id| !id.is_empty()) => {}
        _ => report("there is no <CoSimulation modelIdentifier=...>".into()),
    }

    let declared_units: HashSet<&str> = root
        .child("UnitDefinitions")
        .map(|u| {
            u.children_named("Unit")
                .filter_map(|u| u.attribute("name"))
                .collect()
        })
        .unwrap_or_default();
    let Some(variables) = root.child("ModelVariables") else {
        report("there is no <ModelVariables>".into());
        return;
    };
    let variables: Vec<&Element> = variables.children_named("ScalarVariable").collect();
    let mut names = HashSet::new();
    let mut references = HashSet::new();
    let mut outputs = Vec::new();
    for (k, v) in variables.iter().enumerate() {
        let name = v.attribute("name").unwrap_or("");
        let at = format!("variable {} '{name}'", k + 1);
        if !names.insert(name) {
            report(format!("{at}: the name is used twice"));
        }
        let Some(value) = v.children.first() else {
            report(format!(
                "{at}: has no type element (Real, Integer, Boolean, String)"
            ));
            continue;
        };
        if !references.insert((value.name.clone(), v.attribute("valueReference"))) {
            report(format!(
                "{at}: {} value reference {:?} is used twice",
                value.name,
                v.attribute("valueReference")
            ));
        }
        let causality = v.attribute("causality").unwrap_or("local");
        let variability = v.attribute("variability").unwrap_or("continuous");
        let initial = v.attribute("initial");
        let has_start = value.attribute("start").is_some();
        match causality {
            "input" if !has_start => report(format!("{at}: an input needs a start value")),
            "input" if initial.is_some() => report(format!("{at}: an input has no initial attribute")),
            "parameter" if !matches!(variability, "fixed" | "tunable") => report(format!(
                "{at}: a parameter is fixed or tunable, not {variability}"
            )),
            "parameter" if !has_start || initial.is_some_and(|i| i != "exact") => report(format!(
                "{at}: a parameter needs initial=\"exact\" and a start value"
            )),
            "output" | "local" if initial == Some("calculated") && has_start => report(format!(
                "{at}: a calculated {causality} must not have a start value"
            )),
            "output" => outputs.push(k + 1),
            _ => {}
        }
        if let Some(start) = value.attribute("start")
            && let Some(problem) = start_problem(&value.name, start)
        {
            report(format!("{at}: start=\"{start}\" {problem}"));
        }
        if variability == "continuous" && value.name != "Real" {
            report(format!("{at}: only Real variables can be continuous"));
        }
        if let Some(unit) = value.attribute("unit")
            && !declared_units.contains(unit)
        {
            report(format!(
                "{at}: unit '{unit}' is not declared in <UnitDefinitions>"
            ));
        }
    }

    let Some(structure) = root.child("ModelStructure") else {
        report("there is no <ModelStructure>".into());
        return;
    };
    let listed = |list: &str| -> Vec<&Element> {
        structure
            .child(list)
            .map(|l| l.children_named("Unknown").collect())
            .unwrap_or_default()
    };
    let indices = |list: &str| -> Vec<usize> {
        listed(list)
            .iter()
            .filter_map(|u| u.attribute("index")?.parse().ok())
            .collect()
    };
    for list in ["Outputs", "InitialUnknowns"] {
        if structure.child(list).is_some_and(|l| l.children.is_empty()) {
            report(format!("<{list}> is empty; an empty list must be left out"));
        }
    }
    let output_indices = indices("Outputs");
    if output_indices != outputs {
        report(format!(
            "ModelStructure/Outputs lists {output_indices:?}; the outputs are {outputs:?}"
        ));
    }
    for unknown in listed("Outputs") {
        for d in unknown.attribute("dependencies").unwrap_or("").split_whitespace() {
            let input = d
                .parse::<usize>()
                .ok()
                .and_then(|i| variables.get(i.wrapping_sub(1)));
            if input.is_none_or(|v| v.attribute("causality") != Some("input")) {
                report(format!(
                    "output {:?} depends on {d}, which is not an input",
                    unknown.attribute("index")
                ));
            }
        }
    }
    let calculated: Vec<usize> = outputs
        .iter()
        .copied()
        .filter(|&k| {
            matches!(
                variables[k - 1].attribute("initial"),
                None | Some("calculated" | "approx")
            )
        })
        .collect();
    let initial = indices("InitialUnknowns");
    if initial != calculated {
        report(format!(
            "ModelStructure/InitialUnknowns lists {initial:?}; the calculated and approximate outputs are {calculated:?}"
        ));
    }
}

fn check_archive(archive: &FmuArchive, root: &Element, validation: &mut Validation) {
    let Some(id) = root
        .child("CoSimulation")
        .and_then(|cs| cs.attribute("modelIdentifier"))
    else {
        return;
    };
    let problems = &mut validation.problems;
    let libraries: Vec<String> = PLATFORMS
        .iter()
        .map(|(platform, extension)| format!("binaries/{platform}/{id}.{extension}"))
        .collect();
    for ((platform, _), library) in PLATFORMS.iter().zip(&libraries) {
        let Some(bytes) = archive.files.get(library) else {
            continue;
        };
        match read_platform_binary(platform, bytes) {
            Ok(binary) => {
                if !binary.missing.is_empty() {
                    problems.push(format!("{library} does not export {}", binary.missing.join(", ")));
                }
                validation.binaries.push((library.clone(), binary));
            }
            Err(e) => problems.push(format!("{library}: {e}")),
        }
    }
    if !libraries.iter().any(|l| archive.files.contains_key(l)) {
        problems.push(format!(
            "the archive has no binary for modelIdentifier {id}: none of {}",
            libraries.join(", ")
        ));
    }
    // FMUs from other tools carry no robofmu settings: nothing more to compare.
    let settings_name = format!("resources/{SETTINGS_FILE}");
    if !archive.files.contains_key(&settings_name) {
        return;
    }
    let guid = root.attribute("guid").unwrap_or_default();
    let checked = archive.text(&settings_name).and_then(|settings| {
        let urdf = archive.text(&format!("resources/{URDF_FILE}"))?;
        load(settings, urdf, guid)
    });
    match checked {
        Ok(loaded) if archive.text("modelDescription.xml").ok() == Some(loaded.description.xml.as_str()) => {}
        Ok(_) => problems.push(format!(
            "modelDescription.xml differs from the one robofmu {} generates from the resources",
            env!("CARGO_PKG_VERSION")
        )),
        Err(e) => problems.push(e),
    }
}

/// What is wrong with a start value's text for its type (None: nothing). Real starts
/// are xs:double (infinities are INF and -INF, as the XSD spells them) and must be
/// numbers; Integers are xs:int; Booleans true, false, 1 or 0.
fn start_problem(type_name: &str, text: &str) -> Option<String> {
    match type_name {
        "Real" => {
            let special = matches!(text, "INF" | "-INF" | "+INF");
            let numeric = text
                .chars()
                .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'))
                && text.parse::<f64>().is_ok();
            match (special, numeric) {
                (true, _) => None,
                (false, true) if text.parse::<f64>().is_ok_and(f64::is_finite) => None,
                _ if text == "NaN" => Some("is not a number a simulation can start from".into()),
                _ => Some("is not an xs:double (numbers, INF or -INF)".into()),
            }
        }
        "Integer" => text.parse::<i32>().is_err().then(|| "is not an xs:int".into()),
        "Boolean" => (!matches!(text, "true" | "false" | "1" | "0")).then(|| "is not an xs:boolean".into()),
        _ => None,
    }
}
