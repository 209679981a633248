//! The model of an FMI 3.0 description: every variable of a type this master moves
//! (Float64, Int32, Boolean) laid out element by element in one flat list per type, so
//! that the master addresses an array's element as it addresses an FMI 2.0 scalar. A
//! variable's `vr` in the [`Model`] is its element's place in that list; the
//! [`Layout`] maps it back to the array's value reference.

use super::model::{Model, ValueType, Variable};
use crate::xml_tree::Element;
use std::collections::HashMap;
use std::ops::Range;

/// One FMI 3.0 variable (scalar or array) in the flat list of its type.
#[derive(Clone, Debug)]
pub struct Array {
    pub vr: u32,
    /// Its elements' places in the flat list.
    pub elements: Range<usize>,
}

/// The variables of one type, and their start values (element by element).
#[derive(Clone, Debug, Default)]
pub struct Flat<T> {
    pub arrays: Vec<Array>,
    pub start: Vec<T>,
    /// Per element, its array (an index into `arrays`).
    pub array_of: Vec<usize>,
}

impl<T: Clone> Flat<T> {
    fn push(&mut self, vr: u32, start: Vec<T>) -> Range<usize> {
        let elements = self.start.len()..self.start.len() + start.len();
        self.array_of
            .extend(std::iter::repeat_n(self.arrays.len(), start.len()));
        self.arrays.push(Array {
            vr,
            elements: elements.clone(),
        });
        self.start.extend(start);
        elements
    }
}

/// Where each element of the model's variables is in the FMU's arrays.
#[derive(Clone, Debug, Default)]
pub struct Layout {
    pub float64: Flat<f64>,
    pub int32: Flat<i32>,
    pub boolean: Flat<bool>,
}

/// The variable elements FMI 3.0 declares for the types a master moves.
const TYPES: [(&str, ValueType); 3] = [
    ("Float64", ValueType::Real),
    ("Int32", ValueType::Integer),
    ("Boolean", ValueType::Boolean),
];

/// The model and layout of an FMI 3.0 description (`at` names the component in messages).
pub fn parse_fmi3(root: &Element, at: &str) -> Result<(Model, Layout), String> {
    if root.child("CoSimulation").is_none() {
        return Err(format!("{at}: the FMU has no CoSimulation interface"));
    }
    let declared: Vec<&Element> = root
        .child("ModelVariables")
        .map(|m| m.children.iter().collect())
        .unwrap_or_default();
    let vr_of = |v: &Element| -> Result<u32, String> {
        v.attribute("valueReference")
            .and_then(|r| r.parse().ok())
            .ok_or_else(|| {
                let name = v.attribute("name").unwrap_or_default();
                format!("{at}: variable '{name}' has no valid valueReference")
            })
    };
    let by_vr: HashMap<u32, &Element> = declared
        .iter()
        .filter_map(|v| vr_of(v).ok().map(|vr| (vr, *v)))
        .collect();
    let mut variables = Vec::new();
    let mut layout = Layout::default();
    // Per value reference, the model's variables (elements) it holds.
    let mut elements_of: HashMap<u32, Range<usize>> = HashMap::new();
    for v in &declared {
        let causality = v.attribute("causality").unwrap_or("local");
        let Some(&(_, value_type)) = TYPES.iter().find(|(t, _)| *t == v.name) else {
            continue;
        };
        if causality == "independent" {
            continue;
        }
        let name = v.attribute("name").unwrap_or_default().to_owned();
        let vr = vr_of(v)?;
        let shape = shape(v, &by_vr, &name, at)?;
        let size: usize = shape.iter().product();
        let starts: Vec<&str> = v
            .attribute("start")
            .map(|s| s.split_whitespace().collect())
            .unwrap_or_default();
        if !starts.is_empty() && starts.len() != size {
            return Err(format!(
                "{at}: variable '{name}' has {} start values for its {size} elements",
                starts.len()
            ));
        }
        let bad_start = |text: String| {
            format!(
                "{at}: variable '{name}' has a start value '{text}' that is not a {}",
                v.name
            )
        };
        let places = match value_type {
            ValueType::Real => {
                let start = parsed(&starts, size, f64::NAN, parse_float).map_err(bad_start)?;
                layout.float64.push(vr, start)
            }
            ValueType::Integer => {
                let start = parsed(&starts, size, 0, |s| s.parse().ok()).map_err(bad_start)?;
                layout.int32.push(vr, start)
            }
            _ => {
                let start = parsed(&starts, size, false, parse_boolean).map_err(bad_start)?;
                layout.boolean.push(vr, start)
            }
        };
        let first = variables.len();
        for (k, place) in places.enumerate() {
            variables.push(Variable {
                name: if shape.is_empty() {
                    name.clone()
                } else {
                    format!("{name}[{}]", index_text(k, &shape))
                },
                vr: place as u32,
                value_type,
                causality: causality.to_owned(),
                unit: v.attribute("unit").map(str::to_owned),
                dependencies: None,
            });
        }
        elements_of.insert(vr, first..variables.len());
    }
    for output in root
        .child("ModelStructure")
        .iter()
        .flat_map(|s| s.children_named("Output"))
    {
        let vr = vr_of(output)?;
        let Some(outputs) = elements_of.get(&vr).cloned() else {
            continue;
        };
        let dependencies = output.attribute("dependencies").map(|d| {
            d.split_whitespace()
                .filter_map(|r| r.parse::<u32>().ok())
                .filter_map(|r| elements_of.get(&r).cloned())
                .flatten()
                .collect::<Vec<usize>>()
        });
        for k in outputs {
            variables[k].dependencies = dependencies.clone();
        }
    }
    Ok((Model::new(variables, root, at)?, layout))
}

/// The sizes of an array's dimensions (none for a scalar): each `<Dimension>`'s start, or
/// the start of the structural parameter it names.
fn shape(v: &Element, by_vr: &HashMap<u32, &Element>, name: &str, at: &str) -> Result<Vec<usize>, String> {
    v.children_named("Dimension")
        .map(|d| {
            let size = match (d.attribute("start"), d.attribute("valueReference")) {
                (Some(start), _) => start.parse().ok(),
                (None, Some(r)) => r
                    .parse::<u32>()
                    .ok()
                    .and_then(|r| by_vr.get(&r))
                    .and_then(|p| p.attribute("start"))
                    .and_then(|s| s.trim().parse().ok()),
                (None, None) => None,
            };
            size.ok_or_else(|| format!("{at}: variable '{name}' has a Dimension without a valid size"))
        })
        .collect()
}

/// The start values of `size` elements (`missing` when none is given).
fn parsed<T: Clone>(
    texts: &[&str],
    size: usize,
    missing: T,
    parse: impl Fn(&str) -> Option<T>,
) -> Result<Vec<T>, String> {
    if texts.is_empty() {
        return Ok(vec![missing; size]);
    }
    texts
        .iter()
        .map(|t| parse(t).ok_or_else(|| t.to_string()))
        .collect()
}

/// An xs:double, with FMI's INF and -INF.
fn parse_float(text: &str) -> Option<f64> {
    match text {
        "INF" => Some(f64::INFINITY),
        "-INF" => Some(f64::NEG_INFINITY),
        _ => text.parse().ok(),
    }
}

fn parse_boolean(text: &str) -> Option<bool> {
    match text {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

/// The 1-based indices of flat element `k` of an array of `shape` (row major, as FMI 3.0
/// orders them): `3` or `2,1`.
fn index_text(k: usize, shape: &[usize]) -> String {
    let mut rest = k;
    let mut indices = vec![0; shape.len()];
    for (d, &size) in shape.iter().enumerate().rev() {
        indices[d] = rest % size + 1;
        rest /= size;
    }
    indices.iter().map(usize::to_string).collect::<Vec<_>>().join(",")
}
