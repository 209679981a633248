//! An FMU instance in a process of its own (`simulate --isolate`): the `robofmu` program
//! run as `robofmu fmu-host` (`fmu_host`) loads the FMU with the master's own code and
//! makes the calls this side sends over its standard input, answering on its standard
//! output (`host_protocol`). A segfault, an abort, an endless loop or a runaway allocation
//! in the FMU then ends that process, not the master: every answer is awaited at most
//! `--call-timeout` (then the process is killed), the process's address space is limited
//! (`--memory-limit`), and how it ended becomes the failed call's message. The FMU's log
//! messages and anything it prints come over the child's standard error, line by line,
//! into the master's log capture under the component's name: read while an answer is
//! awaited, so that a call's lines (written before its answer) are kept before it returns.

use super::call_result::{CallError, CallResult, Returned};
use super::host_protocol::{Answer, Call, frame, payload_length};
use super::isolation::{HOST_COMMAND, Isolation, NotStarted};
use super::log_capture;
use std::borrow::Cow;
use std::io::{Read, Write};
use std::os::fd::{AsRawFd, RawFd};
use std::path::Path;
use std::process::{ChildStderr, ChildStdin, ChildStdout, Command, Stdio};
use std::time::{Duration, Instant};

/// How long the last log lines of an ended process are awaited (a grandchild it started
/// may hold its standard error open).
const LAST_LINES_WAIT: Duration = Duration::from_secs(1);

/// Why no answer came.
enum Ending {
    TimedOut,
    /// The pipe closed: the process ended.
    Closed,
    /// The answer was not one: the process is stopped.
    Garbled(String),
}

pub struct Isolated {
    pid: libc::pid_t,
    fmi3: bool,
    /// Closed when dropped: the host then frees its instance and exits.
    to_host: Option<ChildStdin>,
    from_host: ChildStdout,
    timeout: Duration,
    memory_limit_mb: u64,
    outgoing: Vec<u8>,
    incoming: Vec<u8>,
    /// The child's standard error (None once it closed), and the line it is writing.
    log: Option<ChildStderr>,
    log_line: Vec<u8>,
    log_slot: usize,
    /// How its process ended, once it has.
    ended: Option<String>,
    /// A step was started and its answer not yet read.
    stepping: bool,
}

impl Isolated {
    /// Starts the host for the FMU `fmu` (`shown` names it in messages), FMI 3.0 when
    /// `fmi3`, and instantiates it as `name`; its log lines go to log slot `slot`.
    pub fn start(
        isolation: &Isolation,
        fmu: &Path,
        shown: &str,
        name: &str,
        fmi3: bool,
        slot: usize,
    ) -> Result<Isolated, NotStarted> {
        let mut child = Command::new(&isolation.host)
            .arg(HOST_COMMAND)
            .arg("--memory-limit")
            .arg(isolation.memory_limit_mb.to_string())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| {
                NotStarted::NoHost(format!(
                    "cannot run {} {HOST_COMMAND}: {e} (--isolate runs each FMU in a process of the robofmu program)",
                    isolation.host.display()
                ))
            })?;
        let mut isolated = Isolated {
            pid: child.id() as libc::pid_t,
            fmi3,
            to_host: child.stdin.take(),
            from_host: child.stdout.take().expect("piped"),
            timeout: isolation.call_timeout,
            memory_limit_mb: isolation.memory_limit_mb,
            outgoing: Vec::new(),
            incoming: Vec::new(),
            log: child.stderr.take(),
            log_line: Vec::new(),
            log_slot: slot,
            ended: None,
            stepping: false,
        };
        let call = Call::Instantiate {
            fmu: fmu.to_owned(),
            shown: shown.to_owned(),
            name: name.to_owned(),
        };
        let instantiate = isolated.name(&call);
        let answer = isolated.exchange(call);
        let ended = |isolated: &Isolated| NotStarted::Ended {
            call: instantiate,
            how: isolated.ended.clone().unwrap_or_default(),
        };
        match answer {
            Ok(Answer::Instantiated(Ok(()))) => Ok(isolated),
            Ok(Answer::Instantiated(Err(message))) => Err(NotStarted::Refused(message)),
            Ok(other) => {
                isolated.garbled(instantiate, &other);
                Err(ended(&isolated))
            }
            Err(_) => Err(ended(&isolated)),
        }
    }

    /// How its process ended, once it has: the message of the call that found it so.
    pub fn ended(&self) -> Option<&str> {
        self.ended.as_deref()
    }

    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        self.returned(Call::Setup { start, stop })
    }

    pub fn exit_initialization(&mut self) -> CallResult {
        self.returned(Call::ExitInitialization)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        let call = Call::GetReal {
            vrs: Cow::Borrowed(vrs),
        };
        let name = self.name(&call);
        match self.exchange(call)? {
            Answer::Reals(Ok(returned), got) if got.len() == values.len() => {
                values.copy_from_slice(&got);
                Ok(returned)
            }
            Answer::Reals(Err(failed), _) => Err(failed.into()),
            other => Err(self.garbled(name, &other)),
        }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.returned(Call::SetReal {
            vrs: Cow::Borrowed(vrs),
            values: Cow::Borrowed(values),
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.returned(Call::SetInteger {
            vrs: Cow::Borrowed(vrs),
            values: Cow::Borrowed(values),
        })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.returned(Call::SetBoolean {
            vrs: Cow::Borrowed(vrs),
            values: Cow::Borrowed(values),
        })
    }

    /// Starts a step, whose status `finish_step` awaits: the master starts every
    /// isolated component's step before it awaits any, so that their processes step
    /// side by side.
    pub fn start_step(&mut self, t: f64, h: f64) -> CallResult {
        let call = Call::DoStep { t, h };
        let name = self.name(&call);
        self.send(&call, name)?;
        self.stepping = true;
        Ok(Returned::Ok)
    }

    /// The status of the step `start_step` started.
    pub fn finish_step(&mut self) -> CallResult {
        let name = self.name(&Call::DoStep { t: 0.0, h: 0.0 });
        if !std::mem::take(&mut self.stepping) {
            return Ok(Returned::Ok);
        }
        let answer = self.await_answer(name)?;
        self.status_of(name, answer)
    }

    pub fn save_state(&mut self) -> CallResult {
        self.returned(Call::SaveState)
    }

    pub fn restore_state(&mut self) -> CallResult {
        self.returned(Call::RestoreState)
    }

    pub fn reset(&mut self) -> CallResult {
        self.returned(Call::Reset)
    }

    pub fn terminate(&mut self) {
        let _ = self.returned(Call::Terminate);
    }

    /// The FMI call(s) the host makes for `call`, for messages.
    fn name(&self, call: &Call) -> &'static str {
        let (fmi2, fmi3) = match call {
            Call::Instantiate { .. } => ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
            Call::Setup { .. } => (
                "fmi2SetupExperiment or fmi2EnterInitializationMode",
                "fmi3EnterInitializationMode",
            ),
            Call::ExitInitialization => ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
            Call::GetReal { .. } => ("fmi2GetReal", "fmi3GetFloat64"),
            Call::SetReal { .. } => ("fmi2SetReal", "fmi3SetFloat64"),
            Call::SetInteger { .. } => ("fmi2SetInteger", "fmi3SetInt32"),
            Call::SetBoolean { .. } => ("fmi2SetBoolean", "fmi3SetBoolean"),
            Call::DoStep { .. } => ("fmi2DoStep", "fmi3DoStep"),
            Call::SaveState => ("fmi2GetFMUstate", "fmi3GetFMUState"),
            Call::RestoreState => ("fmi2SetFMUstate", "fmi3SetFMUState"),
            Call::Reset => ("fmi2Reset", "fmi3Reset"),
            Call::Terminate => ("fmi2Terminate", "fmi3Terminate"),
        };
        if self.fmi3 { fmi3 } else { fmi2 }
    }

    /// A call whose answer is its status.
    fn returned(&mut self, call: Call) -> CallResult {
        let name = self.name(&call);
        let answer = self.exchange(call)?;
        self.status_of(name, answer)
    }

    fn status_of(&mut self, name: &'static str, answer: Answer) -> CallResult {
        match answer {
            Answer::Returned(result) => result.map_err(CallError::from),
            other => Err(self.garbled(name, &other)),
        }
    }

    /// Sends `call` and awaits its answer (a step started before is finished first).
    fn exchange(&mut self, call: Call) -> Result<Answer, CallError> {
        self.finish_step()?;
        let name = self.name(&call);
        self.send(&call, name)?;
        self.await_answer(name)
    }

    /// Sends `call` (`name` for messages); if it cannot be, the process has ended.
    fn send(&mut self, call: &Call, name: &'static str) -> Result<(), CallError> {
        if self.ended.is_some() {
            return Err(lost(name));
        }
        frame(call, &mut self.outgoing).expect("a call always encodes");
        let sent = match &mut self.to_host {
            Some(to_host) => to_host.write_all(&self.outgoing).and_then(|()| to_host.flush()),
            None => Err(std::io::ErrorKind::BrokenPipe.into()),
        };
        if sent.is_err() {
            self.end(Ending::Closed);
            return Err(lost(name));
        }
        Ok(())
    }

    /// The answer to the call sent last; if none comes, the process is ended and the call
    /// fails (`ended` says how).
    fn await_answer(&mut self, name: &'static str) -> Result<Answer, CallError> {
        match self.receive() {
            Ok(answer) => Ok(answer),
            Err(ending) => {
                self.end(ending);
                Err(lost(name))
            }
        }
    }

    /// One answer, awaited until the call timeout.
    fn receive(&mut self) -> Result<Answer, Ending> {
        let deadline = Instant::now() + self.timeout;
        self.incoming.clear();
        let mut needed = 4;
        let mut chunk = [0u8; 4096];
        loop {
            while self.incoming.len() < needed {
                let log = self.log.as_ref().map(AsRawFd::as_raw_fd);
                let ready = ready_before(self.from_host.as_raw_fd(), log, deadline);
                let (answer, log) = ready.map_err(|e| Ending::Garbled(e.to_string()))?;
                if log {
                    self.read_log();
                }
                if !answer {
                    if log {
                        continue;
                    }
                    return Err(Ending::TimedOut);
                }
                let read = match self.from_host.read(&mut chunk) {
                    Ok(0) => return Err(Ending::Closed),
                    Ok(read) => read,
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                    Err(e) => return Err(Ending::Garbled(e.to_string())),
                };
                self.incoming.extend_from_slice(&chunk[..read]);
            }
            if needed > 4 {
                break;
            }
            let header: [u8; 4] = self.incoming[..4].try_into().expect("four bytes");
            needed = 4 + payload_length(header)
                .ok_or_else(|| Ending::Garbled(format!("a frame of {} bytes", u32::from_le_bytes(header))))?;
        }
        postcard::from_bytes(&self.incoming[4..needed]).map_err(|e| Ending::Garbled(e.to_string()))
    }

    /// A call answered with an answer of another call: the host is not to be trusted on.
    fn garbled(&mut self, name: &'static str, answer: &Answer) -> CallError {
        self.end(Ending::Garbled(format!("{name} was answered with {answer:?}")));
        lost(name)
    }

    /// Ends the process (for `why`) and says how it ended.
    fn end(&mut self, why: Ending) {
        if !matches!(why, Ending::Closed) {
            self.kill();
        }
        let (status, peak_kb) = self.reap();
        self.read_last_lines();
        let pid = self.pid;
        let mut how = match &why {
            Ending::TimedOut => format!(
                "no answer within {} s (--call-timeout), so its process (pid {pid}) was killed",
                self.timeout.as_secs_f64()
            ),
            Ending::Garbled(what) => {
                format!("its process (pid {pid}) answered garbage ({what}) and was killed")
            }
            Ending::Closed => format!("its process (pid {pid}) {}", exit_of(status)),
        };
        let peak_mb = peak_kb / 1024;
        if peak_mb * 2 >= self.memory_limit_mb as i64 {
            how += &format!(
                "; it had used {peak_mb} MB of memory at its peak, of the {} MB it may (--memory-limit): the limit was likely reached",
                self.memory_limit_mb
            );
        }
        self.ended = Some(how);
    }

    fn kill(&self) {
        // SAFETY: kill has no memory effects; the pid is our child's, not yet reaped
        // (`reap` is the one wait, after which `ended` is set and nothing kills again).
        unsafe {
            libc::kill(self.pid, libc::SIGKILL);
        }
    }

    /// Waits for the process to end (at most the call timeout, then kills it); its wait
    /// status and its peak resident memory in kB.
    fn reap(&mut self) -> (libc::c_int, i64) {
        let deadline = Instant::now() + self.timeout;
        let mut killed = false;
        loop {
            let mut status = 0;
            // SAFETY: rusage is plain data, zeroed is a valid value; wait4 writes it and status.
            let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
            let flags = if killed { 0 } else { libc::WNOHANG };
            // SAFETY: pointers to locals, valid for the call.
            let waited = unsafe { libc::wait4(self.pid, &mut status, flags, &mut usage) };
            if waited == self.pid {
                return (status, usage.ru_maxrss);
            }
            if waited < 0 && std::io::Error::last_os_error().kind() != std::io::ErrorKind::Interrupted {
                return (0, 0);
            }
            if !killed && Instant::now() >= deadline {
                self.kill();
                killed = true;
            } else if !killed {
                std::thread::sleep(Duration::from_millis(1));
            }
        }
    }

    /// Keeps what the child wrote to standard error, a log line for each line.
    fn read_log(&mut self) {
        let Some(log) = &mut self.log else {
            return;
        };
        let mut chunk = [0u8; 4096];
        let read = match log.read(&mut chunk) {
            Ok(0) | Err(_) => {
                self.log = None;
                0
            }
            Ok(read) => read,
        };
        self.log_line.extend_from_slice(&chunk[..read]);
        while let Some(end) = self.log_line.iter().position(|&b| b == b'\n') {
            let line: Vec<u8> = self.log_line.drain(..=end).collect();
            log_capture::record(
                self.log_slot,
                String::from_utf8_lossy(&line).trim_end().to_owned(),
            );
        }
        if self.log.is_none() && !self.log_line.is_empty() {
            let line = std::mem::take(&mut self.log_line);
            log_capture::record(
                self.log_slot,
                String::from_utf8_lossy(&line).trim_end().to_owned(),
            );
        }
    }

    /// Keeps the log lines of an ended process, awaited a moment.
    fn read_last_lines(&mut self) {
        let deadline = Instant::now() + LAST_LINES_WAIT;
        while let Some(log) = &self.log {
            match ready_before(log.as_raw_fd(), None, deadline) {
                Ok((true, _)) => self.read_log(),
                _ => break,
            }
        }
    }
}

impl Drop for Isolated {
    fn drop(&mut self) {
        if self.ended.is_none() {
            // End of input: the host frees its instance and exits.
            self.to_host = None;
            self.reap();
            self.read_last_lines();
        }
    }
}

/// The failure of a call whose process ended (`Isolated::ended` says how).
fn lost(call: &'static str) -> CallError {
    CallError {
        call,
        status: "no answer: its process ended",
        recoverable: false,
    }
}

/// Whether `answer` and `log` have something to read (or are closed), once either has,
/// or neither by `deadline`.
fn ready_before(answer: RawFd, log: Option<RawFd>, deadline: Instant) -> std::io::Result<(bool, bool)> {
    let watched = |fd| libc::pollfd {
        fd,
        events: libc::POLLIN,
        revents: 0,
    };
    // A negative descriptor is ignored by poll.
    let mut polls = [watched(answer), watched(log.unwrap_or(-1))];
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        let milliseconds = left.as_micros().div_ceil(1000).min(i32::MAX as u128) as libc::c_int;
        // SAFETY: two valid pollfds, for the call.
        let ready = unsafe { libc::poll(polls.as_mut_ptr(), 2, milliseconds) };
        match ready {
            0 if Instant::now() >= deadline => return Ok((false, false)),
            0 => {}
            n if n > 0 => return Ok((polls[0].revents != 0, polls[1].revents != 0)),
            _ => {
                let e = std::io::Error::last_os_error();
                if e.kind() != std::io::ErrorKind::Interrupted {
                    return Err(e);
                }
            }
        }
    }
}

/// A wait status in words: the signal or the exit status.
fn exit_of(status: libc::c_int) -> String {
    if libc::WIFSIGNALED(status) {
        let signal = libc::WTERMSIG(status);
        format!("was killed by signal {signal} ({})", signal_name(signal))
    } else if libc::WIFEXITED(status) {
        format!("exited with status {}", libc::WEXITSTATUS(status))
    } else {
        format!("ended (wait status {status})")
    }
}

fn signal_name(signal: libc::c_int) -> &'static str {
    match signal {
        libc::SIGSEGV => "SIGSEGV, a segmentation fault",
        libc::SIGABRT => "SIGABRT, an abort",
        libc::SIGBUS => "SIGBUS, a bus error",
        libc::SIGFPE => "SIGFPE, an arithmetic fault",
        libc::SIGILL => "SIGILL, an illegal instruction",
        libc::SIGKILL => "SIGKILL",
        libc::SIGTERM => "SIGTERM",
        libc::SIGXCPU => "SIGXCPU, the CPU time limit",
        libc::SIGSYS => "SIGSYS, a bad system call",
        libc::SIGTRAP => "SIGTRAP",
        _ => "a signal",
    }
}
