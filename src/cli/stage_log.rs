//! One line per stage of a long computation on stderr, for logs and scripts (where a
//! progress bar would be noise): `robofmu: certificate: <stage> ... done in 3.2 s`.

use robofmu::progress::Progress;
use std::io::Write;
use std::time::Instant;

pub struct StageLog {
    command: &'static str,
    /// The stage under way and when it began.
    current: Option<Instant>,
}

impl StageLog {
    pub fn new(command: &'static str) -> Self {
        StageLog {
            command,
            current: None,
        }
    }

    /// Ends the stage under way, if any: " done in .. s" or, when the computation
    /// failed there, " failed after .. s".
    pub fn finish(&mut self, succeeded: bool) {
        if let Some(started) = self.current.take() {
            let verdict = if succeeded { "done in" } else { "failed after" };
            eprintln!(" {verdict} {:.1} s", started.elapsed().as_secs_f64());
        }
    }
}

impl Progress for StageLog {
    fn begin(&mut self, stage: &str, _total: u64) {
        self.finish(true);
        // The line stays open until the stage ends, so a log shows what is running.
        let mut stderr = std::io::stderr().lock();
        let _ = write!(stderr, "robofmu: {}: {stage} ...", self.command);
        let _ = stderr.flush();
        self.current = Some(Instant::now());
    }

    fn advance(&mut self, _steps: u64) {}
}
