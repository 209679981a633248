//! `robofmu fmu-host` (hidden): the process `simulate --isolate` runs one FMU in.

use super::fail;
use robofmu::master::serve_fmu;
use std::process::ExitCode;

#[derive(clap::Args, Debug)]
pub struct FmuHostArgs {
    /// The address space this process may use (RLIMIT_AS), in MB.
    #[arg(long, value_name = "MB")]
    memory_limit: u64,
}

pub fn run(args: &FmuHostArgs) -> ExitCode {
    match serve_fmu(args.memory_limit) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => fail(message, 1),
    }
}
