//! The `robofmu` command line run as scripts run it.

#![allow(dead_code)]

use std::process::{Command, Output};

pub fn robofmu(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_robofmu"))
        .args(args)
        .output()
        .unwrap()
}

/// `robofmu` run with `command_line`, split at its spaces as a shell would.
pub fn robofmu_line(command_line: &str) -> Output {
    robofmu(&command_line.split(' ').collect::<Vec<_>>())
}

/// The standard error of a run that must exit with `code`.
#[track_caller]
pub fn stderr_of_exit(out: Output, code: i32) -> String {
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(code), "{stderr}");
    stderr
}

/// Asserts that `text` (a run's output) contains every one of `parts`.
#[track_caller]
pub fn assert_contains_all(text: &str, parts: &[&str]) {
    for part in parts {
        assert!(text.contains(part), "{part:?} is missing from:\n{text}");
    }
}
