//! What the FMI 2.0 and 3.0 schemas alike ask of a description's text: the children of
//! an `xs:sequence` in its order, and values in the lexical space of their simple type.

use crate::xml_tree::Element;

/// The XSD type of a start value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Double,
    Float,
    /// An integer type, with its range (xs:byte .. xs:unsignedLong).
    Integer {
        min: i128,
        max: i128,
    },
    Boolean,
    HexBinary,
}

impl ValueType {
    pub const fn integer(min: i128, max: i128) -> ValueType {
        ValueType::Integer { min, max }
    }
}

/// Reports each child of `parent` that breaks the sequence `order`: one named nowhere in
/// it, one out of order, and, unless `repeats`, one that comes twice.
pub fn check_order(parent: &Element, order: &[&str], repeats: bool, problems: &mut Vec<String>) {
    let mut report = |p: String| problems.push(p);
    let sequence = order.join(", ");
    let mut last: Option<(usize, &str)> = None;
    for child in &parent.children {
        let Some(k) = order.iter().position(|n| *n == child.name) else {
            report(format!(
                "<{}> is no child of <{}>; its children are {sequence}",
                child.name, parent.name
            ));
            continue;
        };
        match last {
            Some((before, name)) if before > k => report(format!(
                "<{}> comes after <{name}> in <{}>; the XSD order is {sequence}",
                child.name, parent.name
            )),
            Some((before, _)) if before == k && !repeats => {
                report(format!("<{}> appears twice in <{}>", child.name, parent.name))
            }
            _ => last = Some((k, &child.name)),
        }
    }
}

/// What is wrong with `text` as a value of `value_type` (None: nothing). Floating-point
/// starts must be numbers (infinities are INF and -INF, as the XSD spells them).
pub fn value_problem(value_type: ValueType, text: &str) -> Option<String> {
    match value_type {
        ValueType::Double | ValueType::Float => {
            let (name, finite) = match value_type {
                ValueType::Float => ("xs:float", text.parse::<f32>().is_ok_and(f32::is_finite)),
                _ => ("xs:double", text.parse::<f64>().is_ok_and(f64::is_finite)),
            };
            let numeric = text
                .chars()
                .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'));
            match text {
                "INF" | "-INF" | "+INF" => None,
                "NaN" => Some("is not a number a simulation can start from".into()),
                _ if numeric && finite => None,
                _ => Some(format!("is not an {name} (numbers, INF or -INF)")),
            }
        }
        ValueType::Integer { min, max } => match text.parse::<i128>() {
            Ok(x) if (min..=max).contains(&x) => None,
            _ => Some(format!("is not an integer from {min} to {max}")),
        },
        ValueType::Boolean => {
            (!matches!(text, "true" | "false" | "1" | "0")).then(|| "is not an xs:boolean".into())
        }
        ValueType::HexBinary => (text.len() % 2 == 1 || !text.chars().all(|c| c.is_ascii_hexdigit()))
            .then(|| "is not an xs:hexBinary (pairs of hexadecimal digits)".into()),
    }
}
