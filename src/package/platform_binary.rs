//! What an FMU's platform binary is (ELF, PE or Mach-O, read with goblin): whether it is
//! a library of its platform folder's system and architecture, which functions of its FMI
//! version it lacks, for ELF the newest glibc symbol version it needs (the oldest Linux it
//! loads on), and for PE the DLLs it imports that Windows does not have.

use super::fmi_version::FmiVersion;
use super::windows_imports::is_system_dll;
use goblin::Object;
use std::fmt;

/// An instruction set a platform folder names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arch {
    X86,
    X86_64,
    Aarch32,
    Aarch64,
}

impl fmt::Display for Arch {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            Arch::X86 => "x86",
            Arch::X86_64 => "x86-64",
            Arch::Aarch32 => "AArch32",
            Arch::Aarch64 => "AArch64",
        })
    }
}

impl Arch {
    /// Its numbers in the headers: ELF's e_machine, PE's COFF machine, Mach-O's cputype.
    fn machines(self) -> (u16, u16, goblin::mach::cputype::CpuType) {
        use goblin::{elf::header as elf, mach::cputype as mach, pe::header as pe};
        match self {
            Arch::X86 => (elf::EM_386, pe::COFF_MACHINE_X86, mach::CPU_TYPE_X86),
            Arch::X86_64 => (elf::EM_X86_64, pe::COFF_MACHINE_X86_64, mach::CPU_TYPE_X86_64),
            Arch::Aarch32 => (elf::EM_ARM, pe::COFF_MACHINE_ARMNT, mach::CPU_TYPE_ARM),
            Arch::Aarch64 => (elf::EM_AARCH64, pe::COFF_MACHINE_ARM64, mach::CPU_TYPE_ARM64),
        }
    }
}

/// An operating system a platform folder names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum System {
    Linux,
    Windows,
    Darwin,
}

impl fmt::Display for System {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            System::Linux => "Linux",
            System::Windows => "Windows",
            System::Darwin => "macOS",
        })
    }
}

/// A binaries/ folder of shared libraries: FMI 2.0's name for it (FMI 2.0 names x86
/// platforms only) and FMI 3.0's platform tuple `<arch>-<sys>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Platform {
    pub fmi2: Option<&'static str>,
    pub fmi3: &'static str,
    pub arch: Arch,
    pub system: System,
}

impl Platform {
    /// linux64 (x86_64-linux), the platform robofmu's own build is for.
    pub const LINUX64: Platform = PLATFORMS[0];

    /// The folder's name in an FMU of `version` (None: that version has none).
    pub fn folder(&self, version: FmiVersion) -> Option<&'static str> {
        match version {
            FmiVersion::Fmi2 => self.fmi2,
            FmiVersion::Fmi3 => Some(self.fmi3),
        }
    }

    /// The extension of the library `<modelIdentifier>.<extension>` in the folder.
    pub fn extension(&self) -> &'static str {
        match self.system {
            System::Linux => "so",
            System::Windows => "dll",
            System::Darwin => "dylib",
        }
    }

    /// Its name as users give it: FMI 2.0's folder where there is one (win64), else FMI
    /// 3.0's (aarch64-darwin).
    pub fn name(&self) -> &'static str {
        self.fmi2.unwrap_or(self.fmi3)
    }

    /// The platform whose folder in an FMU of `version` is `folder`.
    pub fn of_folder(version: FmiVersion, folder: &str) -> Option<Platform> {
        PLATFORMS.into_iter().find(|p| p.folder(version) == Some(folder))
    }

    /// What a library of this platform is, e.g. "an x86-64 PE DLL".
    fn expected(&self) -> String {
        let format = match self.system {
            System::Linux => "ELF shared object",
            System::Windows => "PE DLL",
            System::Darwin => "Mach-O dylib",
        };
        format!("an {} {format}", self.arch)
    }
}

const fn platform(fmi2: Option<&'static str>, fmi3: &'static str, arch: Arch, system: System) -> Platform {
    Platform {
        fmi2,
        fmi3,
        arch,
        system,
    }
}

/// The platforms of FMI 2.0 (section 2.3) and FMI 3.0's common tuples (section 2.5.1.4).
pub const PLATFORMS: [Platform; 10] = [
    platform(Some("linux64"), "x86_64-linux", Arch::X86_64, System::Linux),
    platform(Some("win64"), "x86_64-windows", Arch::X86_64, System::Windows),
    platform(Some("darwin64"), "x86_64-darwin", Arch::X86_64, System::Darwin),
    platform(Some("linux32"), "x86-linux", Arch::X86, System::Linux),
    platform(Some("win32"), "x86-windows", Arch::X86, System::Windows),
    platform(Some("darwin32"), "x86-darwin", Arch::X86, System::Darwin),
    platform(None, "aarch64-linux", Arch::Aarch64, System::Linux),
    platform(None, "aarch64-windows", Arch::Aarch64, System::Windows),
    platform(None, "aarch64-darwin", Arch::Aarch64, System::Darwin),
    platform(None, "aarch32-linux", Arch::Aarch32, System::Linux),
];

/// The functions an FMI 2.0 Co-Simulation binary exports (FMI 2.0.x, sections 2.1 and 4.2).
pub const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The functions an FMI 3.0 Co-Simulation binary exports: every one of fmi3Functions.h,
/// since FMI 3.0 (section 2.5) asks an FMU for all of them, those of the interface types
/// and capabilities it does not have (Model Exchange, Scheduled Execution, clocks) too.
pub const FMI3_CS_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// The functions a binary of an FMU of `version` exports.
pub fn required_functions(version: FmiVersion) -> &'static [&'static str] {
    match version {
        FmiVersion::Fmi2 => &FMI2_CS_FUNCTIONS,
        FmiVersion::Fmi3 => &FMI3_CS_FUNCTIONS,
    }
}

/// What a platform binary is.
#[derive(Clone, Debug, PartialEq)]
pub struct PlatformBinary {
    /// "ELF x86-64", "PE x86-64", "Mach-O AArch64", ...
    pub format: String,
    /// The functions of its FMI version ([`required_functions`]) it does not export.
    pub missing: Vec<String>,
    /// The newest GLIBC_x.y version its symbols need (ELF only; None: no glibc symbols).
    pub glibc: Option<String>,
    /// The DLLs it imports that are no Windows system DLLs (PE only): each must lie beside it.
    pub foreign_dlls: Vec<String>,
}

/// Reads the library `bytes` found in the platform folder binaries/`folder`/ of an FMU of
/// `version`; Err names what it is when it is not a library of that platform.
pub fn read_platform_binary(
    version: FmiVersion,
    folder: &str,
    bytes: &[u8],
) -> Result<PlatformBinary, String> {
    let platform = Platform::of_folder(version, folder)
        .ok_or_else(|| format!("binaries/{folder}/ is no {version} platform folder"))?;
    let object = Object::parse(bytes).map_err(|e| format!("not a library goblin can read: {e}"))?;
    let arch = platform.arch;
    let (elf_machine, pe_machine, mach_cpu) = arch.machines();
    let wrong_arch = |what: String| {
        format!(
            "{what}, not {arch}: binaries/{folder}/ holds {}",
            platform.expected()
        )
    };
    let mut foreign_dlls = Vec::new();
    let (format, exported, glibc): (&str, Vec<String>, _) = match (&object, platform.system) {
        (Object::Elf(elf), System::Linux) => {
            if elf.header.e_machine != elf_machine {
                return Err(wrong_arch(format!("an ELF for machine {}", elf.header.e_machine)));
            }
            let exported = elf
                .dynsyms
                .iter()
                .filter(|s| !s.is_import() && s.is_function())
                .filter_map(|s| elf.dynstrtab.get_at(s.st_name).map(str::to_owned))
                .collect();
            ("ELF", exported, newest_glibc(elf))
        }
        (Object::PE(pe), System::Windows) => {
            if pe.header.coff_header.machine != pe_machine {
                return Err(wrong_arch(format!(
                    "a PE for machine {:#x}",
                    pe.header.coff_header.machine
                )));
            }
            let exported = pe
                .exports
                .iter()
                .filter_map(|e| e.name.map(str::to_owned))
                .collect();
            foreign_dlls = pe
                .libraries
                .iter()
                .filter(|dll| !is_system_dll(dll))
                .map(|dll| dll.to_string())
                .collect();
            ("PE", exported, None)
        }
        (Object::Mach(goblin::mach::Mach::Binary(macho)), System::Darwin) => {
            if macho.header.cputype != mach_cpu {
                return Err(wrong_arch(format!(
                    "a Mach-O for CPU type {}",
                    macho.header.cputype
                )));
            }
            let exported = macho
                .exports()
                .map_err(|e| format!("cannot read the Mach-O exports: {e}"))?
                .into_iter()
                .map(|e| e.name.trim_start_matches('_').to_owned())
                .collect();
            ("Mach-O", exported, None)
        }
        (Object::Mach(goblin::mach::Mach::Fat(_)), System::Darwin) => {
            return Err(format!(
                "a universal (fat) Mach-O; binaries/{folder}/ holds one {arch} library"
            ));
        }
        (object, _) => {
            return Err(format!(
                "{} file in binaries/{folder}/, which needs {}",
                kind(object),
                platform.expected()
            ));
        }
    };
    let missing = required_functions(version)
        .iter()
        .filter(|f| !exported.iter().any(|e| e == *f))
        .map(|f| f.to_string())
        .collect();
    Ok(PlatformBinary {
        format: format!("{format} {arch}"),
        missing,
        glibc,
        foreign_dlls,
    })
}

/// The newest GLIBC_x.y[.z] among the versions the library needs from libc and friends.
fn newest_glibc(elf: &goblin::elf::Elf) -> Option<String> {
    let needs = elf.verneed.as_ref()?;
    let version = |name: &str| -> Option<Vec<u32>> {
        name.strip_prefix("GLIBC_")?
            .split('.')
            .map(|part| part.parse().ok())
            .collect()
    };
    let mut newest: Option<(Vec<u32>, &str)> = None;
    for need in needs.iter() {
        for aux in need.iter() {
            let Some(name) = elf.dynstrtab.get_at(aux.vna_name) else {
                continue;
            };
            if let Some(v) = version(name)
                && newest.as_ref().is_none_or(|(n, _)| v > *n)
            {
                newest = Some((v, name));
            }
        }
    }
    newest.map(|(_, name)| name.to_owned())
}

fn kind(object: &Object) -> &'static str {
    match object {
        Object::Elf(_) => "an ELF",
        Object::PE(_) => "a PE (Windows)",
        Object::Mach(_) => "a Mach-O (macOS)",
        _ => "a non-library",
    }
}
