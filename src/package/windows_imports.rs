//! Which DLLs a Windows FMU library may import without shipping them: those of Windows
//! itself. Any other (MinGW's libgcc_s_seh-1.dll, libwinpthread-1.dll, a vcruntime) is
//! missing on the user's machine unless the FMU carries it beside the library.

/// The DLLs of every Windows since 7 that Rust's std and the C runtime import.
const SYSTEM_DLLS: [&str; 17] = [
    "kernel32.dll",
    "kernelbase.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "ucrtbase.dll",
    "advapi32.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
    "ws2_32.dll",
    "user32.dll",
    "shell32.dll",
    "ole32.dll",
    "oleaut32.dll",
    "secur32.dll",
    "crypt32.dll",
    "dbghelp.dll",
];

/// Whether `dll` (as a PE import names it, in any case) comes with Windows: one of
/// [`SYSTEM_DLLS`] or an API set (api-ms-win-*, the Universal CRT's and the core's).
pub fn is_system_dll(dll: &str) -> bool {
    let dll = dll.to_ascii_lowercase();
    dll.starts_with("api-ms-win-") || SYSTEM_DLLS.contains(&dll.as_str())
}

#[cfg(test)]
mod tests {
    use super::is_system_dll;

    #[test]
    fn windows_own_dlls_are_system_ones_and_mingws_runtime_is_not() {
        for dll in [
            "KERNEL32.dll",
            "api-ms-win-crt-math-l1-1-0.dll",
            "bcryptprimitives.dll",
        ] {
            assert!(is_system_dll(dll), "{dll}");
        }
        for dll in ["libgcc_s_seh-1.dll", "libwinpthread-1.dll", "VCRUNTIME140.dll"] {
            assert!(!is_system_dll(dll), "{dll}");
        }
    }
}
