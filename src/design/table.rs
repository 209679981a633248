//! The tables the subcommands print: rows of a name, a value and what it means.

use std::fmt::Write;

/// A number with 6 significant digits, in exponent form when very large or small.
pub fn significant(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() {
        format!("{x}")
    } else if (1e-3..1e6).contains(&magnitude) {
        let decimals = (5 - magnitude.log10().floor() as i32).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.5e}")
    }
}

/// A vector with 4 decimals, e.g. `[0.1000, -2.0000]`.
pub fn vector(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.4}")).collect();
    format!("[{}]", items.join(", "))
}

/// A table row: name, value, and what it means.
pub fn row(out: &mut String, name: &str, value: f64, note: &str) {
    let _ = writeln!(out, "  {name:<22} {:>14}  {note}", significant(value));
}
