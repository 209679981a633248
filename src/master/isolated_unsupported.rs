//! `simulate --isolate` off Unix: the process host needs Unix's pipes, poll, wait4 and
//! rlimits. The library's Windows build (the FMUs' DLL, which runs no master) compiles
//! this instead; an isolated instance is never made, so it has no values.

use super::call_result::CallResult;
use super::isolation::{Isolation, NotStarted};
use std::path::Path;

pub enum Isolated {}

impl Isolated {
    pub fn start(
        _isolation: &Isolation,
        _fmu: &Path,
        _shown: &str,
        _name: &str,
        _fmi3: bool,
        _slot: usize,
    ) -> Result<Isolated, NotStarted> {
        Err(NotStarted::NoHost(format!(
            "--isolate needs a Unix host (pipes, poll, wait4, rlimits); this build is for {}",
            std::env::consts::OS
        )))
    }

    pub fn ended(&self) -> Option<&str> {
        match *self {}
    }

    pub fn setup(&mut self, _start: f64, _stop: Option<f64>) -> CallResult {
        match *self {}
    }

    pub fn exit_initialization(&mut self) -> CallResult {
        match *self {}
    }

    pub fn get_real(&mut self, _vrs: &[u32], _values: &mut [f64]) -> CallResult {
        match *self {}
    }

    pub fn set_real(&mut self, _vrs: &[u32], _values: &[f64]) -> CallResult {
        match *self {}
    }

    pub fn set_integer(&mut self, _vrs: &[u32], _values: &[i32]) -> CallResult {
        match *self {}
    }

    pub fn set_boolean(&mut self, _vrs: &[u32], _values: &[i32]) -> CallResult {
        match *self {}
    }

    pub fn start_step(&mut self, _t: f64, _h: f64) -> CallResult {
        match *self {}
    }

    pub fn finish_step(&mut self) -> CallResult {
        match *self {}
    }

    pub fn save_state(&mut self) -> CallResult {
        match *self {}
    }

    pub fn restore_state(&mut self) -> CallResult {
        match *self {}
    }

    pub fn reset(&mut self) -> CallResult {
        match *self {}
    }

    pub fn terminate(&mut self) {
        match *self {}
    }
}

/// `robofmu fmu-host` off Unix.
pub fn serve_fmu(_memory_limit_mb: u64) -> Result<(), String> {
    Err(format!(
        "robofmu fmu-host needs a Unix host (pipes, poll, wait4, rlimits); this build is for {}",
        std::env::consts::OS
    ))
}
