//! The FMUs' log messages, which the `fmi` crate hands to the `log` crate: the last
//! lines of every instance are kept, to be shown when a call fails. FMI 2.0's carry the
//! instance name as target; FMI 3.0's do not (the crate passes no instance environment),
//! so they go to the instance the calling thread last named with [`calling`]. An isolated
//! FMU's process forwards its messages over standard error instead ([`install_forwarding`]),
//! and the master keeps them as they arrive ([`record`]).

use std::cell::Cell;
use std::collections::VecDeque;
use std::io::Write;
use std::sync::Mutex;

/// Lines kept per instance.
const KEPT: usize = 8;

/// (instance name, its last lines), one entry per instance: a system has few.
struct Capture {
    lines: Mutex<Vec<(String, VecDeque<String>)>>,
}

static CAPTURE: Capture = Capture {
    lines: Mutex::new(Vec::new()),
};

thread_local! {
    /// The slot of the FMI 3.0 instance this thread is calling.
    static CALLING: Cell<usize> = const { Cell::new(usize::MAX) };
}

/// The slot of instance `name` (one per name).
fn position(lines: &mut Vec<(String, VecDeque<String>)>, name: &str) -> usize {
    match lines.iter().position(|(n, _)| n == name) {
        Some(k) => k,
        None => {
            lines.push((name.to_owned(), VecDeque::new()));
            lines.len() - 1
        }
    }
}

/// The slot whose lines instance `name` logs to, for [`calling`].
pub fn slot(name: &str) -> usize {
    position(&mut CAPTURE.lines.lock().unwrap_or_else(|e| e.into_inner()), name)
}

/// Names the instance (by its [`slot`]) whose FMI 3.0 calls this thread makes next.
#[inline]
pub fn calling(slot: usize) {
    CALLING.with(|c| c.set(slot));
}

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }

    fn log(&self, record: &log::Record) {
        let Some((fmi3, line)) = fmu_line(record) else {
            return;
        };
        let mut lines = self.lines.lock().unwrap_or_else(|e| e.into_inner());
        let k = if fmi3 {
            CALLING.with(Cell::get)
        } else {
            position(&mut lines, record.target())
        };
        keep(&mut lines, k, line);
    }

    fn flush(&self) {}
}

/// An FMU's message as a line, and whether it is FMI 3.0's; None for other messages.
fn fmu_line(record: &log::Record) -> Option<(bool, String)> {
    // Only the FMUs' messages (the fmi crate's own tracing is not the FMU's): FMI 2.0's
    // from its module `logger`, FMI 3.0's from `fmu`, with the category as target.
    let fmi3 = match record.module_path() {
        Some("logger") => false,
        Some("fmu") => true,
        _ => return None,
    };
    Some((fmi3, format!("[{}] {}", record.level(), record.args())))
}

/// Keeps `line` as the newest of slot `k`'s (if there is such a slot).
fn keep(lines: &mut [(String, VecDeque<String>)], k: usize, line: String) {
    let Some((_, kept)) = lines.get_mut(k) else {
        return;
    };
    if kept.len() == KEPT {
        kept.pop_front();
    }
    kept.push_back(line);
}

/// Keeps `line` as instance `slot`'s newest: a line an isolated FMU's process sent.
pub fn record(slot: usize, line: String) {
    keep(
        &mut CAPTURE.lines.lock().unwrap_or_else(|e| e.into_inner()),
        slot,
        line,
    );
}

/// An isolated FMU's process (`fmu_host`) hosts one instance: its messages go to
/// standard error as they come, which the master reads into its capture (`record`),
/// and are kept as the master keeps them.
struct Forwarding;

static FORWARDING: Forwarding = Forwarding;

impl log::Log for Forwarding {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }

    fn log(&self, record: &log::Record) {
        if let Some((_, line)) = fmu_line(record) {
            // One write per line, so that a crash right after loses none of it.
            let mut stderr = std::io::stderr().lock();
            for part in line.lines() {
                let _ = writeln!(stderr, "{part}");
            }
        }
        // Kept here too, for the host's own messages (a failed instantiation's).
        CAPTURE.log(record);
    }

    fn flush(&self) {}
}

/// Routes FMU log messages to standard error (in an isolated FMU's process).
pub fn install_forwarding() {
    if log::set_logger(&FORWARDING).is_ok() {
        log::set_max_level(log::LevelFilter::Info);
    }
}

/// Routes FMU log messages here (once per process).
pub fn install() {
    if log::set_logger(&CAPTURE).is_ok() {
        log::set_max_level(log::LevelFilter::Info);
    }
}

/// The last lines instance `name` logged, oldest first.
pub fn last_lines(name: &str) -> Vec<String> {
    let lines = CAPTURE.lines.lock().unwrap_or_else(|e| e.into_inner());
    lines
        .iter()
        .find(|(n, _)| n == name)
        .map(|(_, l)| l.iter().cloned().collect())
        .unwrap_or_default()
}
