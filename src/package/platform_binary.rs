//! What an FMU's platform binary is (ELF, PE or Mach-O, read with goblin): whether it is
//! a 64-bit x86 library of its platform folder, which FMI 2.0 Co-Simulation functions
//! it lacks, and, for ELF, the newest glibc symbol version it needs (the oldest Linux it
//! loads on).

use goblin::Object;

/// The FMI 2.0 platforms an FMU can carry: folder and library extension.
pub const PLATFORMS: [(&str, &str); 3] = [("linux64", "so"), ("win64", "dll"), ("darwin64", "dylib")];

/// The FMI 3.0 folder (`<arch>-<os>`) of each FMI 2.0 platform: the same library serves both.
pub fn fmi3_platform(fmi2_platform: &str) -> Option<&'static str> {
    match fmi2_platform {
        "linux64" => Some("x86_64-linux"),
        "win64" => Some("x86_64-windows"),
        "darwin64" => Some("x86_64-darwin"),
        _ => None,
    }
}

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

/// What a platform binary is.
#[derive(Clone, Debug, PartialEq)]
pub struct PlatformBinary {
    /// "ELF x86-64", "PE x86-64", "Mach-O x86-64", ...
    pub format: String,
    /// The FMI 2.0 Co-Simulation functions it does not export.
    pub missing: Vec<String>,
    /// The newest GLIBC_x.y version its symbols need (ELF only; None: no glibc symbols).
    pub glibc: Option<String>,
}

/// Reads the library `bytes` found in the platform folder `platform`; Err names what it is
/// when it is not a 64-bit x86 library of that platform.
pub fn read_platform_binary(platform: &str, bytes: &[u8]) -> Result<PlatformBinary, String> {
    let object = Object::parse(bytes).map_err(|e| format!("not a library goblin can read: {e}"))?;
    let (format, exported, glibc): (String, Vec<String>, Option<String>) = match (&object, platform) {
        (Object::Elf(elf), "linux64") => {
            if elf.header.e_machine != goblin::elf::header::EM_X86_64 {
                return Err(format!(
                    "an ELF for machine {} is not an x86-64 (linux64) library",
                    elf.header.e_machine
                ));
            }
            let exported = elf
                .dynsyms
                .iter()
                .filter(|s| !s.is_import() && s.is_function())
                .filter_map(|s| elf.dynstrtab.get_at(s.st_name).map(str::to_owned))
                .collect();
            ("ELF x86-64".into(), exported, newest_glibc(elf))
        }
        (Object::PE(pe), "win64") => {
            if !pe.is_64 || pe.header.coff_header.machine != goblin::pe::header::COFF_MACHINE_X86_64 {
                return Err("a PE that is not an x86-64 (win64) DLL".into());
            }
            let exported = pe
                .exports
                .iter()
                .filter_map(|e| e.name.map(str::to_owned))
                .collect();
            ("PE x86-64".into(), exported, None)
        }
        (Object::Mach(goblin::mach::Mach::Binary(macho)), "darwin64") => {
            if macho.header.cputype != goblin::mach::cputype::CPU_TYPE_X86_64 {
                return Err(format!(
                    "a Mach-O for CPU type {}, not x86-64: FMI 2.0's darwin64 folder holds x86-64 libraries",
                    macho.header.cputype
                ));
            }
            let exported = macho
                .exports()
                .map_err(|e| format!("cannot read the Mach-O exports: {e}"))?
                .into_iter()
                .map(|e| e.name.trim_start_matches('_').to_owned())
                .collect();
            ("Mach-O x86-64".into(), exported, None)
        }
        (Object::Mach(goblin::mach::Mach::Fat(_)), "darwin64") => {
            return Err("a universal (fat) Mach-O; FMI 2.0's darwin64 is one x86-64 library".into());
        }
        (object, platform) => {
            return Err(format!(
                "{} file in binaries/{platform}/, which needs {}",
                kind(object),
                expected(platform)
            ));
        }
    };
    let missing = FMI2_CS_FUNCTIONS
        .iter()
        .filter(|f| !exported.iter().any(|e| e == *f))
        .map(|f| f.to_string())
        .collect();
    Ok(PlatformBinary {
        format,
        missing,
        glibc,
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

fn expected(platform: &str) -> &'static str {
    match platform {
        "linux64" => "an x86-64 ELF shared object",
        "win64" => "an x86-64 PE DLL",
        _ => "an x86-64 Mach-O dylib",
    }
}
