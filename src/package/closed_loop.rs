//! One export: every unit's FMU and the two closed-loop systems they make, for each FMI
//! version asked for.

use super::archive::{PlatformLibrary, fmu_file_name, write_fmu};
use super::fmi_version::FmiVersion;
use super::fmu_reader::FmuArchive;
use super::system_archive::{PackagedUnit, Plant, SystemSource, export_system};
use crate::Robot;
use crate::contract::ExportSettings;
use crate::contract::LoopParameters;
use crate::contract::UnitKind;
use crate::contract::{DesignTarget, Guarantee};
use crate::fmus::describe;
use crate::kinematics::TaskSpace;
use std::fmt;
use std::path::{Path, PathBuf};

/// A file an export wrote: an FMU with its GUID (FMI 3.0's instantiation token), or a system.
pub struct Written {
    pub path: PathBuf,
    pub guid: Option<String>,
}

/// The line export prints for the file: its path, and an FMU's GUID after two spaces.
impl fmt::Display for Written {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match &self.guid {
            Some(guid) => write!(f, "{}  {guid}", self.path.display()),
            None => write!(f, "{}", self.path.display()),
        }
    }
}

/// One closed loop to write: every unit's FMU and the two systems.
pub struct ClosedLoopExport<'a> {
    pub robot: &'a Robot,
    pub urdf_text: &'a str,
    pub task: TaskSpace,
    pub parameters: &'a LoopParameters,
    pub guarantee: Option<Guarantee>,
    pub name: &'a str,
    pub step: f64,
    pub stop: f64,
    /// Overwrite FMUs of another export with the same names.
    pub force: bool,
    /// The FMI versions to write the units and systems as.
    pub versions: &'a [FmiVersion],
}

impl ClosedLoopExport<'_> {
    /// Writes the FMUs and systems into `out`; returns a line per file written. Unless
    /// `force`, nothing is written when an FMU there holds another export.
    pub fn write(&self, libraries: &[PlatformLibrary], out: &Path) -> Result<Vec<Written>, String> {
        let described = UnitKind::ALL
            .into_iter()
            .map(|unit| {
                let settings = ExportSettings::new(
                    unit,
                    self.name,
                    self.robot,
                    self.urdf_text,
                    self.task,
                    self.parameters.clone(),
                );
                let description = describe(&settings, self.robot, self.urdf_text)?;
                Ok((unit, settings, description))
            })
            .collect::<Result<Vec<_>, String>>()?;
        if !self.force {
            for (_, settings, description) in &described {
                for &version in self.versions {
                    refuse_overwrite(&out.join(fmu_file_name(settings, version)), &description.guid)?;
                }
            }
        }
        let mut written = Vec::new();
        let mut units: Vec<Vec<PackagedUnit>> = self.versions.iter().map(|_| Vec::new()).collect();
        for (unit, settings, description) in described {
            for (k, &version) in self.versions.iter().enumerate() {
                let fmu = write_fmu(
                    settings.clone(),
                    description.clone(),
                    version,
                    self.urdf_text,
                    libraries,
                    out,
                )?;
                written.push(Written {
                    path: fmu.path.clone(),
                    guid: Some(fmu.guid),
                });
                units[k].push(PackagedUnit {
                    unit,
                    path: fmu.path,
                    table: fmu.table,
                });
            }
        }
        for (units, &version) in units.iter().zip(self.versions) {
            let system = SystemSource {
                name: self.name,
                version,
                target: DesignTarget::of(self.robot, self.urdf_text, self.task),
                guarantee: self.guarantee.clone(),
                units,
                step_size: self.step,
                stop_time: self.stop,
            };
            for plant in Plant::ALL {
                written.push(Written {
                    path: export_system(&system, plant, out)?,
                    guid: None,
                });
            }
        }
        Ok(written)
    }
}

/// Err when `path` holds an FMU other than the one with `guid` (a re-export of the same
/// unit has the same GUID, FMI 3.0's instantiation token, and is overwritten).
fn refuse_overwrite(path: &Path, guid: &str) -> Result<(), String> {
    if !path.exists() {
        return Ok(());
    }
    let existing = FmuArchive::open(path)
        .and_then(|fmu| fmu.model_description())
        .map(|description| {
            let token = description
                .attribute("guid")
                .or(description.attribute("instantiationToken"));
            token.unwrap_or_default().to_string()
        });
    match existing {
        Ok(existing) if existing == guid => Ok(()),
        Ok(existing) => Err(format!(
            "{} exists and holds another export (GUID {existing}; this one is {guid}: another robot, chain, task or setting); export under another --name, or give --force to overwrite it",
            path.display()
        )),
        Err(e) => Err(format!(
            "{} exists and is not an FMU ({e}); move it away, or give --force to overwrite it",
            path.display()
        )),
    }
}
