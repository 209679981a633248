//! Loading and unloading the library leaks nothing: a C host (tests/harness/reload.c)
//! dlopens the cdylib, makes one fmi2Instantiate call through the panic guard and
//! dlcloses it, 20 times, under valgrind memcheck. The guard's panic hook leaked 16 bytes
//! a load while it boxed a closure.

mod common;

use std::process::Command;
use std::time::{Duration, Instant};

#[test]
fn twenty_loads_of_the_library_leak_nothing() {
    let library = common::library_of_this_build();
    let dir = tempfile::tempdir().unwrap();
    let host = dir.path().join("reload");
    let compiled = Command::new("gcc")
        .args(["-O1", "-g", "-Wall", "-o"])
        .arg(&host)
        .arg(common::repo_path("tests/harness/reload.c"))
        .arg("-ldl")
        .status()
        .expect("gcc compiles the reload host");
    assert!(compiled.success());
    let start = Instant::now();
    let run = Command::new("valgrind")
        .args([
            "--quiet",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--show-leak-kinds=definite,indirect",
            "--error-exitcode=1",
        ])
        .arg(&host)
        .arg(&library)
        .arg("20")
        .output()
        .expect("valgrind is installed (scripts/check-memory installs it)");
    assert!(
        start.elapsed() < Duration::from_secs(120),
        "{:?}",
        start.elapsed()
    );
    assert!(
        run.status.success(),
        "valgrind found a leak or an error:\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
}
