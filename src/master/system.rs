//! Opening a system: an .ssp archive (unpacked once per content, `unpacked`), a folder
//! holding SystemStructure.ssd, or the .ssd itself; its components loaded and
//! instantiated, the values of their parameter bindings (.ssv files or inline) read
//! and named through their prefixes and mappings (.ssm files or inline).

use super::SimulateError;
use super::component::{Component, Fmu};
use super::isolation::Isolation;
use super::unpacked::{Unpacked, unpack};
use crate::bounded_file::read_text;
use crate::model::input_limits::MAX_INPUT_FILE_BYTES;
use crate::ssp::{
    MappedParameter, MappingSource, ParameterBinding, ParameterValues, SSD_FILE, SystemDescription,
    UnitDefinition, map_parameters, read_parameter_mapping, read_parameter_set, read_system,
};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One binding's parameters under the names they set.
pub struct BoundValues {
    /// The binding, for messages.
    pub source: String,
    pub parameters: Vec<MappedParameter>,
    /// The unit definitions of the values' parameter set.
    pub units: Vec<UnitDefinition>,
}

pub struct LoadedSystem {
    pub description: SystemDescription,
    /// Each component's FMU, imported once: every run instantiates them afresh.
    fmus: Vec<Arc<Fmu>>,
    /// Per component, its bindings in order.
    pub parameters: Vec<Vec<BoundValues>>,
    /// The bindings of the system itself (names `component.variable`).
    pub system_parameters: Vec<BoundValues>,
    /// The unpacked archive, kept until the system is dropped (after the FMUs).
    _unpacked: Option<Unpacked>,
}

impl LoadedSystem {
    /// A fresh instance of every component, in the system's order, those `isolation`
    /// isolates each in a process of its own.
    pub fn instantiate(&self, isolation: Option<&Isolation>) -> Result<Vec<Component>, String> {
        self.description
            .components
            .iter()
            .zip(&self.fmus)
            .map(|(c, fmu)| Component::instantiate(fmu, &c.name, isolation))
            .collect()
    }
}

/// Where the system's files are, and how to name one of them in messages.
struct Location {
    unpacked: Option<Unpacked>,
    /// The folder the .ssd's relative paths start from.
    base: PathBuf,
    ssd: PathBuf,
    /// The .ssp for an archive (its members are named inside it), else None.
    archive: Option<String>,
}

impl Location {
    /// `relative` (a path in the .ssd) as the user can find it.
    fn name(&self, relative: &str) -> String {
        match &self.archive {
            Some(ssp) => format!("{ssp}: {relative}"),
            None => self.base.join(relative).display().to_string(),
        }
    }

    /// The text of `relative`, or why it cannot be read.
    fn read(&self, relative: &str, what: &str) -> Result<String, String> {
        let path = self.base.join(relative);
        if !path.is_file() {
            return Err(match &self.archive {
                Some(ssp) => format!("{ssp} does not hold {relative}, the {what}"),
                None => format!("{} does not exist, the {what}", path.display()),
            });
        }
        read_text(&path, MAX_INPUT_FILE_BYTES)
            .map_err(|e| format!("{}: cannot read the {what}: {e}", self.name(relative)))
    }
}

fn locate(path: &Path) -> Result<Location, SimulateError> {
    let shown = path.display().to_string();
    if path.is_dir() {
        return Ok(Location {
            unpacked: None,
            base: path.to_owned(),
            ssd: path.join(SSD_FILE),
            archive: None,
        });
    }
    if path.extension().is_some_and(|e| e == "ssd") {
        let base = path.parent().map_or_else(|| PathBuf::from("."), Path::to_owned);
        return Ok(Location {
            unpacked: None,
            base,
            ssd: path.to_owned(),
            archive: None,
        });
    }
    let file = std::fs::File::open(path).map_err(|e| format!("{shown}: cannot open: {e}"))?;
    let archive = zip::ZipArchive::new(file).map_err(|e| {
        SimulateError::Usage(format!(
            "{shown}: not an .ssp (zip) archive, an .ssd or a folder: {e}"
        ))
    })?;
    let holds = |name: &str| archive.index_for_name(name).is_some();
    if !holds(SSD_FILE) {
        return Err(SimulateError::Usage(if holds("modelDescription.xml") {
            format!(
                "{shown} is an FMU; simulate runs an SSP system of FMUs: give the .ssp that `robofmu export` wrote beside it ({}), or wrap the FMU in an .ssp whose {SSD_FILE} names it as a component",
                systems_beside(path)
            )
        } else {
            format!("{shown} holds no {SSD_FILE} at its root: it is not an SSP system")
        }));
    }
    drop(archive);
    let unpacked = unpack(path, &shown)?;
    Ok(Location {
        base: unpacked.path().to_owned(),
        ssd: unpacked.path().join(SSD_FILE),
        unpacked: Some(unpacked),
        archive: Some(shown),
    })
}

/// The .ssp files in the folder of `path`, or export's names for them.
fn systems_beside(path: &Path) -> String {
    let folder = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut found: Vec<String> = std::fs::read_dir(folder)
        .into_iter()
        .flatten()
        .flatten()
        .map(|entry| entry.path())
        .filter(|p| p.extension().is_some_and(|e| e == "ssp"))
        .map(|p| p.display().to_string())
        .collect();
    found.sort();
    if found.is_empty() {
        "<name>_System.ssp or <name>_DrivenSystem.ssp".into()
    } else {
        found.join(", ")
    }
}

/// The values of `binding` (of `owner`, for messages) under the names they set.
fn bound_values(location: &Location, binding: &ParameterBinding, owner: &str) -> Result<BoundValues, String> {
    let (set, source) = match &binding.values {
        ParameterValues::File(file) => {
            let text = location.read(file, &format!("parameter file of {owner}"))?;
            (
                read_parameter_set(&text, &location.name(file))?,
                location.name(file),
            )
        }
        ParameterValues::Inline(set) => (set.clone(), format!("the inline parameter values of {owner}")),
    };
    let mapping = match &binding.mapping {
        None => None,
        Some(MappingSource::Inline(mapping)) => Some(mapping.clone()),
        Some(MappingSource::File(file)) => {
            let text = location.read(file, &format!("parameter mapping of {owner}"))?;
            Some(read_parameter_mapping(&text, &location.name(file))?)
        }
    };
    Ok(BoundValues {
        parameters: map_parameters(&set, &binding.prefix, mapping.as_ref(), &source)?,
        source,
        units: set.units,
    })
}

pub fn load_system(path: &Path) -> Result<LoadedSystem, SimulateError> {
    let location = locate(path)?;
    let at = path.display().to_string();
    let text = read_text(&location.ssd, MAX_INPUT_FILE_BYTES)
        .map_err(|e| format!("{at}: cannot read {SSD_FILE}: {e}"))?;
    let description = read_system(&text, &format!("{at}: {SSD_FILE}"))?;
    if description.components.is_empty() {
        return Err(format!("{at}: the system has no components").into());
    }
    let mut fmus = Vec::new();
    let mut parameters = Vec::new();
    for c in &description.components {
        let fmu = location.base.join(&c.source);
        if !fmu.is_file() {
            return Err(match &location.archive {
                Some(ssp) => format!(
                    "{ssp}: component '{}' is {}, which the archive does not hold",
                    c.name, c.source
                ),
                None => format!("component '{}': {} does not exist", c.name, fmu.display()),
            }
            .into());
        }
        fmus.push(Arc::new(Fmu::load(&c.name, &fmu, &location.name(&c.source))?));
        let bindings = c
            .parameter_bindings
            .iter()
            .map(|b| bound_values(&location, b, &format!("component '{}'", c.name)))
            .collect::<Result<_, _>>()?;
        parameters.push(bindings);
    }
    let system_parameters = description
        .parameter_bindings
        .iter()
        .map(|b| bound_values(&location, b, "the system"))
        .collect::<Result<_, _>>()?;
    Ok(LoadedSystem {
        description,
        fmus,
        parameters,
        system_parameters,
        _unpacked: location.unpacked,
    })
}
