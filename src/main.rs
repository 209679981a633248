//! The `robofmu` command line.

mod cli;

use clap::error::ErrorKind;
use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[global_allocator]
static ALLOCATOR: robofmu::master::allocation_count::CountingAllocator =
    robofmu::master::allocation_count::CountingAllocator;

/// Operational-space control of industrial robots as FMI 2.0 and 3.0 Co-Simulation units,
/// built from the robot's URDF.
#[derive(Parser)]
#[command(name = "robofmu", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    Inspect(cli::inspect::InspectArgs),
    Export(cli::export::ExportArgs),
    Info(cli::info::InfoArgs),
    Validate(cli::validate::ValidateArgs),
    Bounds(cli::bounds::BoundsArgs),
    Tune(cli::tune::TuneArgs),
    Certificate(cli::certificate::CertificateArgs),
    Simulate(cli::simulate::SimulateArgs),
    Animate(cli::animate::AnimateArgs),
    /// Serves one isolated FMU's calls for `simulate --isolate` (not for users).
    #[command(name = "fmu-host", hide = true)]
    FmuHost(cli::fmu_host::FmuHostArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() || e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            e.exit()
        }
        Err(e) => {
            let message = e.render().to_string();
            let hint = negative_number_hint(&e).unwrap_or_default();
            return cli::fail(
                format!("{}{hint}", message.trim_end().trim_start_matches("error: ")),
                cli::USAGE_ERROR,
            );
        }
    };
    run(cli.command)
}

/// clap reads `--kp -1` as the option `-1`: say how to pass a negative number.
fn negative_number_hint(error: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue};
    if error.kind() != ErrorKind::UnknownArgument {
        return None;
    }
    let Some(ContextValue::String(argument)) = error.get(ContextKind::InvalidArg) else {
        return None;
    };
    if !argument.split(',').all(|v| v.trim().parse::<f64>().is_ok()) {
        return None;
    }
    let arguments: Vec<String> = std::env::args().collect();
    let option = arguments
        .iter()
        .position(|a| a == argument)
        .and_then(|i| arguments.get(i.checked_sub(1)?))
        .filter(|a| a.starts_with("--"))
        .map_or("--OPTION", |a| a.as_str());
    Some(format!(
        "\n\nhint: '{argument}' starts with '-', so it is read as an option; give a negative \
         value with '=': {option}={argument}"
    ))
}

fn run(command: Command) -> ExitCode {
    match command {
        Command::Inspect(args) => cli::inspect::run(&args),
        Command::Export(args) => cli::export::run(&args),
        Command::Info(args) => cli::info::run(&args),
        Command::Validate(args) => cli::validate::run(&args),
        Command::Bounds(args) => cli::bounds::run(&args),
        Command::Tune(args) => cli::tune::run(&args),
        Command::Certificate(args) => cli::certificate::run(&args),
        Command::Simulate(args) => cli::simulate::run(&args),
        Command::Animate(args) => cli::animate::run(&args),
        Command::FmuHost(args) => cli::fmu_host::run(&args),
    }
}
