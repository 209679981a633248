//! `robofmu fmu-host`: the process one isolated FMU runs in (`isolated` starts it). It
//! limits its own address space, loads the FMU and instantiates it with the master's
//! in-process code (`Component`), then makes each call read from its standard input and
//! writes the answer to its standard output (`host_protocol`), until that input ends. The
//! FMU's log messages, and whatever it prints on either output, go to standard error,
//! which the master reads as the component's log lines.

use super::call_result::{CallResult, Returned};
use super::component::{Component, Fmu};
use super::host_protocol::{Answer, Call, FailedCall, read_frame, write_frame};
use super::log_capture;
use std::fs::File;
use std::io::{BufReader, BufWriter};
use std::os::fd::FromRawFd;
use std::sync::Arc;

/// Serves the master's calls until its input ends; an error if the host could not start
/// or the pipes broke.
pub fn serve_fmu(memory_limit_mb: u64) -> Result<(), String> {
    let answers = answers_apart_from_prints()?;
    limit_address_space(memory_limit_mb)?;
    log_capture::install_forwarding();
    let mut input = BufReader::new(std::io::stdin().lock());
    let mut output = BufWriter::new(answers);
    let mut buffer = Vec::new();
    let mut outgoing = Vec::new();
    let broken = |e: std::io::Error| format!("fmu-host: the pipe to the master broke: {e}");
    let mut component: Option<(Component, Arc<Fmu>)> = None;
    while read_frame(&mut input, &mut buffer).map_err(broken)?.is_some() {
        let call: Call = postcard::from_bytes(&buffer).map_err(|e| format!("fmu-host: not a call: {e}"))?;
        let answer = match (&mut component, call) {
            (None, Call::Instantiate { fmu, shown, name }) => {
                let loaded = Fmu::load(&name, &fmu, &shown)
                    .map(Arc::new)
                    .and_then(|fmu| Ok((Component::instantiate(&fmu, &name, None)?, fmu)));
                match loaded {
                    Ok(loaded) => {
                        component = Some(loaded);
                        Answer::Instantiated(Ok(()))
                    }
                    Err(message) => Answer::Instantiated(Err(message)),
                }
            }
            (None, other) => return Err(format!("fmu-host: {other:?} before the FMU was instantiated")),
            (Some(_), Call::Instantiate { .. }) => {
                Answer::Instantiated(Err("fmu-host serves one instance, made already".into()))
            }
            (Some((component, _)), call) => answer(component, call),
        };
        write_frame(&mut output, &answer, &mut outgoing).map_err(broken)?;
    }
    Ok(())
}

fn returned(result: CallResult) -> Answer {
    Answer::Returned(result.map_err(FailedCall::from))
}

/// Makes `call` on the instance.
fn answer(component: &mut Component, call: Call) -> Answer {
    match call {
        Call::Instantiate { .. } => unreachable!("answered by `serve_fmu`"),
        Call::Setup { start, stop } => returned(component.setup(start, stop)),
        Call::ExitInitialization => returned(component.exit_initialization()),
        Call::GetReal { vrs } => {
            let mut values = vec![0.0; vrs.len()];
            let result = component.get_real(&vrs, &mut values);
            Answer::Reals(result.map_err(FailedCall::from), values)
        }
        Call::SetReal { vrs, values } => returned(component.set_real(&vrs, &values)),
        Call::SetInteger { vrs, values } => returned(component.set_integer(&vrs, &values)),
        Call::SetBoolean { vrs, values } => returned(component.set_boolean(&vrs, &values)),
        Call::DoStep { t, h } => returned(component.do_step(t, h)),
        Call::SaveState => returned(component.save_state()),
        Call::RestoreState => returned(component.restore_state()),
        Call::Reset => returned(component.reset()),
        Call::Terminate => {
            component.terminate();
            Answer::Returned(Ok(Returned::Ok))
        }
    }
}

/// The answers' own descriptor: a copy of standard output, which then becomes a copy of
/// standard error, so that an FMU's printf cannot garble an answer.
fn answers_apart_from_prints() -> Result<File, String> {
    // SAFETY: dup and dup2 on the standard descriptors, which this process owns; the copy
    // is owned by the File alone.
    unsafe {
        let answers = libc::dup(libc::STDOUT_FILENO);
        if answers < 0 || libc::dup2(libc::STDERR_FILENO, libc::STDOUT_FILENO) < 0 {
            return Err(format!(
                "fmu-host: cannot set its standard output apart: {}",
                std::io::Error::last_os_error()
            ));
        }
        Ok(File::from_raw_fd(answers))
    }
}

/// RLIMIT_AS: allocations past `megabytes` of address space fail.
fn limit_address_space(megabytes: u64) -> Result<(), String> {
    let bytes = megabytes.saturating_mul(1 << 20) as libc::rlim_t;
    let limit = libc::rlimit {
        rlim_cur: bytes,
        rlim_max: bytes,
    };
    // SAFETY: a valid rlimit, read by the call.
    if unsafe { libc::setrlimit(libc::RLIMIT_AS, &limit) } != 0 {
        return Err(format!(
            "fmu-host: cannot limit its memory to {megabytes} MB: {}",
            std::io::Error::last_os_error()
        ));
    }
    Ok(())
}
