//! The FMUs' log messages, which the `fmi` crate hands to the `log` crate: the last
//! lines of every instance are kept, to be shown when a call fails. FMI 2.0's carry the
//! instance name as target; FMI 3.0's do not (the crate passes no instance environment),
//! so they go to the instance the calling thread last named with [`calling`].

use std::cell::Cell;
use std::collections::VecDeque;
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
        // Only the FMUs' messages (the fmi crate's own tracing is not the FMU's): FMI 2.0's
        // from its module `logger`, FMI 3.0's from `fmu`, with the category as target.
        let fmi3 = match record.module_path() {
            Some("logger") => false,
            Some("fmu") => true,
            _ => return,
        };
        let line = format!("[{}] {}", record.level(), record.args());
        let mut lines = self.lines.lock().unwrap_or_else(|e| e.into_inner());
        let k = if fmi3 {
            CALLING.with(Cell::get)
        } else {
            position(&mut lines, record.target())
        };
        if k >= lines.len() {
            return;
        }
        let kept = &mut lines[k].1;
        if kept.len() == KEPT {
            kept.pop_front();
        }
        kept.push_back(line);
    }

    fn flush(&self) {}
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
