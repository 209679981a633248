//! The FMI versions an export writes its units as: FMI 2.0 and FMI 3.0, side by side
//! (`<name>_<Unit>.fmu` and `<name>_<Unit>_fmi3.fmu`) over the same shared library.

use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    Fmi2,
    Fmi3,
}

impl FmiVersion {
    pub const ALL: [FmiVersion; 2] = [FmiVersion::Fmi2, FmiVersion::Fmi3];

    /// What the FMUs and systems of this version append to their file names: FMI 2.0's
    /// keep the names they always had.
    pub fn file_suffix(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "",
            FmiVersion::Fmi3 => "_fmi3",
        }
    }

    /// The versions `--fmi` names: `2`, `3` or `both`.
    pub fn parse_selection(text: &str) -> Result<Vec<FmiVersion>, String> {
        match text {
            "2" => Ok(vec![FmiVersion::Fmi2]),
            "3" => Ok(vec![FmiVersion::Fmi3]),
            "both" => Ok(FmiVersion::ALL.to_vec()),
            other => Err(format!("unknown FMI version '{other}': expected 2, 3 or both")),
        }
    }
}

impl fmt::Display for FmiVersion {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            FmiVersion::Fmi2 => "FMI 2.0",
            FmiVersion::Fmi3 => "FMI 3.0",
        })
    }
}
