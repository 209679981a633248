//! The lines of a stream, each of at most a stated length: a line is read only up to
//! one byte past the limit, so a stream without line breaks (a wrong file, /dev/zero)
//! is refused after that much, not read to its end.

use std::io::{BufRead, Read};

/// The longest line of a `--batch` runs file (bytes): a run's settings, far below it.
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// The next line of `input` without its line break, `None` at the end; an error says
/// what is wrong with it (`number` names it, from 1).
pub fn next_line(input: &mut dyn BufRead, number: usize) -> Result<Option<String>, String> {
    let mut bytes = Vec::new();
    Read::take(&mut *input, MAX_LINE_BYTES as u64 + 1)
        .read_until(b'\n', &mut bytes)
        .map_err(|e| format!("line {number}: {e}"))?;
    if bytes.is_empty() {
        return Ok(None);
    }
    if bytes.last() == Some(&b'\n') {
        bytes.pop();
        if bytes.last() == Some(&b'\r') {
            bytes.pop();
        }
    }
    if bytes.len() > MAX_LINE_BYTES {
        return Err(format!(
            "line {number} is longer than {MAX_LINE_BYTES} bytes (1 MiB); a run's line is at most that"
        ));
    }
    String::from_utf8(bytes)
        .map(Some)
        .map_err(|e| format!("line {number} is not UTF-8 text: {e}"))
}
