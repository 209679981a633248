//! What the master and an isolated FMU's process (`robofmu fmu-host`, `fmu_host`) say to
//! each other over the child's standard input and output: one call, then its answer, each
//! a frame of its length (4 bytes, little-endian) and its postcard encoding. The calls are
//! those of `Component`, which the host makes on its in-process instance.

use super::call_result::{CallError, Returned};
use serde::{Deserialize, Serialize};
use std::borrow::Cow;
use std::io::{Read, Write};
use std::path::PathBuf;
use std::sync::Mutex;

/// The longest frame either side accepts: far beyond any call's values, short of what a
/// garbled length would make the reader wait for.
pub const MAX_FRAME_BYTES: usize = 64 << 20;

/// A call to the host: the first is `Instantiate`, then any of the others.
#[derive(Serialize, Deserialize, Debug)]
pub enum Call<'a> {
    /// Loads the FMU (as `Fmu::load`: `shown` names it in messages) and instantiates it as `name`.
    Instantiate {
        fmu: PathBuf,
        shown: String,
        name: String,
    },
    Setup {
        start: f64,
        stop: Option<f64>,
    },
    ExitInitialization,
    GetReal {
        vrs: Cow<'a, [u32]>,
    },
    SetReal {
        vrs: Cow<'a, [u32]>,
        values: Cow<'a, [f64]>,
    },
    SetInteger {
        vrs: Cow<'a, [u32]>,
        values: Cow<'a, [i32]>,
    },
    SetBoolean {
        vrs: Cow<'a, [u32]>,
        values: Cow<'a, [i32]>,
    },
    DoStep {
        t: f64,
        h: f64,
    },
    SaveState,
    RestoreState,
    Reset,
    Terminate,
}

/// A failed call as it crosses the pipe (`CallError`'s names are static in-process).
#[derive(Serialize, Deserialize, Debug)]
pub struct FailedCall {
    pub call: String,
    pub status: String,
    pub recoverable: bool,
}

/// The host's answer to one call.
#[derive(Serialize, Deserialize, Debug)]
pub enum Answer {
    /// Instantiated, or why the FMU could not be loaded or instantiated.
    Instantiated(Result<(), String>),
    Returned(Result<Returned, FailedCall>),
    /// `GetReal`'s status and, when it did not fail, the values.
    Reals(Result<Returned, FailedCall>, Vec<f64>),
}

impl From<CallError> for FailedCall {
    fn from(e: CallError) -> FailedCall {
        FailedCall {
            call: e.call.to_owned(),
            status: e.status.to_owned(),
            recoverable: e.recoverable,
        }
    }
}

/// The names received, each kept once for the process: a master's calls and statuses are
/// a few dozen names.
static NAMES: Mutex<Vec<&'static str>> = Mutex::new(Vec::new());

fn interned(name: String) -> &'static str {
    let mut names = NAMES.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(&known) = names.iter().find(|&&known| known == name) {
        return known;
    }
    let kept: &'static str = Box::leak(name.into_boxed_str());
    names.push(kept);
    kept
}

impl From<FailedCall> for CallError {
    fn from(e: FailedCall) -> CallError {
        CallError {
            call: interned(e.call),
            status: interned(e.status),
            recoverable: e.recoverable,
        }
    }
}

/// `message` as a frame in `buffer` (cleared first).
pub fn frame<T: Serialize>(message: &T, buffer: &mut Vec<u8>) -> Result<(), postcard::Error> {
    buffer.clear();
    buffer.extend_from_slice(&[0; 4]);
    *buffer = postcard::to_extend(message, std::mem::take(buffer))?;
    let length = (buffer.len() - 4) as u32;
    buffer[..4].copy_from_slice(&length.to_le_bytes());
    Ok(())
}

/// The payload's length of a frame that starts with `header`, if it is not too long.
pub fn payload_length(header: [u8; 4]) -> Option<usize> {
    Some(u32::from_le_bytes(header) as usize).filter(|&n| n <= MAX_FRAME_BYTES)
}

/// Reads one frame's payload into `buffer`, waiting as long as it takes (the host's side:
/// the master times its own reads). None at the end of the input.
pub fn read_frame(input: &mut impl Read, buffer: &mut Vec<u8>) -> std::io::Result<Option<()>> {
    let mut header = [0; 4];
    match input.read_exact(&mut header) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => return Ok(None),
        Err(e) => return Err(e),
    }
    let length = payload_length(header).ok_or_else(|| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "a frame of {} bytes, more than {MAX_FRAME_BYTES}",
                u32::from_le_bytes(header)
            ),
        )
    })?;
    buffer.resize(length, 0);
    input.read_exact(buffer)?;
    Ok(Some(()))
}

/// Writes `message` as one frame.
pub fn write_frame<T: Serialize>(
    output: &mut impl Write,
    message: &T,
    buffer: &mut Vec<u8>,
) -> std::io::Result<()> {
    frame(message, buffer).map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidData, e))?;
    output.write_all(buffer)?;
    output.flush()
}
