//! Subcommands and what they share: loading the robot, reading vectors, failing.

pub mod animate;
pub mod bounded_lines;
pub mod bounds;
pub mod certificate;
pub mod export;
pub mod fmu_host;
pub mod info;
pub mod inspect;
pub mod progress_bar;
pub mod simulate;
pub mod stage_log;
pub mod tune;
pub mod validate;

use robofmu::design::{AUTO_DRIVES, InputError, LoadedRobot, RobotSource};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Bad command-line input (wrong length, unparsable number): exit code 2, as clap uses.
pub const USAGE_ERROR: u8 = 2;

/// Which robot to load; shared by every subcommand.
#[derive(clap::Args, Debug)]
pub struct RobotArgs {
    /// URDF file of the robot [default: the embedded PUMA 560].
    #[arg(long, value_name = "FILE")]
    pub robot: Option<PathBuf>,
    /// Tip link of the chain [default: the only leaf link of the tree].
    #[arg(long, value_name = "LINK")]
    pub tip: Option<String>,
    /// Drive file (TOML, one table per joint: gear ratio, rotor inertia, friction,
    /// torque limit) [default: <URDF stem>.drives.toml beside the URDF if there is
    /// one, else the URDF's <dynamics> friction; the embedded PUMA 560's own].
    /// `auto`: the drive file shipped with robofmu for the URDF's robot name whose
    /// joint tables name exactly the chain's joints (PUMA 560, UR5, UR10, Franka
    /// Panda, Kinova j2s6s200, UFactory xArm7; robots/README.md gives the sources),
    /// else the URDF alone; which one, and why, is printed. `none`: rigid joints
    /// without motor or friction (the paper's plant), torque limits from the URDF.
    #[arg(long, value_name = "FILE|auto|none")]
    pub drives: Option<PathBuf>,
}

impl RobotArgs {
    /// Whether `--drives auto` was given: commands that do not print the drive trains
    /// then say on stderr which file it chose.
    pub fn drives_auto(&self) -> bool {
        self.drives.as_deref() == Some(Path::new(AUTO_DRIVES))
    }

    /// Loads the robot for a command that computes drive gains, saying on stderr what the
    /// user should know about its chain, its default gains and what the loader mended or
    /// ignored in its URDF.
    pub fn load(&self) -> Result<LoadedRobot, String> {
        let loaded = self.load_for_inspection()?;
        for note in &loaded.gain_notes {
            eprintln!("robofmu: note: {note}");
        }
        Ok(loaded)
    }

    /// Loads the robot as `load` does, without the notes on default gains.
    pub fn load_for_inspection(&self) -> Result<LoadedRobot, String> {
        let loaded = RobotSource {
            urdf: self.robot.clone(),
            tip: self.tip.clone(),
            drives: self.drives.clone(),
        }
        .load()?;
        for note in &loaded.notes {
            eprintln!("robofmu: note: {note}");
        }
        let urdf = match &self.robot {
            Some(path) => path.display().to_string(),
            None => "embedded PUMA 560".into(),
        };
        for warning in &loaded.robot.warnings {
            eprintln!("robofmu: warning: {urdf}: {warning}");
        }
        Ok(loaded)
    }
}

/// A vector given on the command line.
#[derive(Clone, Debug)]
pub struct Numbers(pub Vec<f64>);

/// A comma-separated list of finite numbers, e.g. `0.1,-2,3e-3`.
pub fn parse_vector(text: &str) -> Result<Numbers, String> {
    text.split(',')
        .map(|item| {
            let item = item.trim();
            match item.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(format!("'{item}' is not a finite number")),
                Err(_) => Err(format!("'{item}' is not a number")),
            }
        })
        .collect::<Result<_, _>>()
        .map(Numbers)
}

/// Err unless the value of `--flag` is a finite number > 0: "--flag V must be[ kind] >
/// 0[ unit]".
pub fn positive(flag: &str, value: f64, kind: &str, unit: &str) -> Result<(), String> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(format!("--{flag} {value} must be{kind} > 0{unit}"))
    }
}

/// Prints a one-line error and returns the exit code.
pub fn fail(message: impl std::fmt::Display, code: u8) -> ExitCode {
    eprintln!("robofmu: error: {message}");
    ExitCode::from(code)
}

/// Fails with the usage error's exit code for input that must change, 1 otherwise.
pub fn refuse(error: InputError) -> ExitCode {
    let code = match error {
        InputError::Invalid(_) => USAGE_ERROR,
        InputError::Failed(_) => 1,
    };
    fail(error, code)
}
