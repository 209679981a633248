//! SSP's name resolution of a parameter binding: every name of the values gets the
//! binding's prefix, then the mapping renames it (and may give a transformation); a
//! name the mapping has no entry for is used as it is.

use super::{LinearTransformation, ParameterMapping, ParameterSet};
use crate::contract::Start;
use crate::model::{close_names, did_you_mean};

/// A parameter of the values under the name it is bound to.
#[derive(Clone, Debug, PartialEq)]
pub struct MappedParameter {
    /// The name in the values (with the prefix), for messages.
    pub source: String,
    /// The name of the variable it sets.
    pub target: String,
    pub value: Start,
    pub unit: Option<String>,
    pub transformation: Option<LinearTransformation>,
    pub suppress_unit_conversion: bool,
}

/// The parameters of `set` under their bound names; `at` names the binding in errors.
/// Every mapping entry must name a parameter of the set.
pub fn map_parameters(
    set: &ParameterSet,
    prefix: &str,
    mapping: Option<&ParameterMapping>,
    at: &str,
) -> Result<Vec<MappedParameter>, String> {
    let names: Vec<String> = set
        .parameters
        .iter()
        .map(|p| format!("{prefix}{}", p.name))
        .collect();
    if let Some(mapping) = mapping {
        for entry in &mapping.entries {
            if !names.contains(&entry.source) {
                return Err(format!(
                    "{at}: the mapping entry for '{}' (-> '{}') names no parameter of the values{}",
                    entry.source,
                    entry.target,
                    did_you_mean(&close_names(&entry.source, names.iter().map(String::as_str)))
                ));
            }
        }
    }
    set.parameters
        .iter()
        .zip(names)
        .map(|(p, name)| {
            let entry = mapping.and_then(|m| m.entries.iter().find(|e| e.source == name));
            let transformation = entry.and_then(|e| e.transformation);
            if transformation.is_some() && matches!(p.value, Start::Boolean(_)) {
                return Err(format!(
                    "{at}: parameter '{name}' is Boolean; a LinearTransformation applies to numbers only"
                ));
            }
            Ok(MappedParameter {
                target: entry.map_or_else(|| name.clone(), |e| e.target.clone()),
                source: name,
                value: p.value,
                unit: p.unit.clone(),
                transformation,
                suppress_unit_conversion: entry.is_some_and(|e| e.suppress_unit_conversion),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ssp::{MappingEntry, Parameter};

    fn set(names: &[&str]) -> ParameterSet {
        ParameterSet {
            name: "values".into(),
            parameters: names
                .iter()
                .map(|&name| Parameter {
                    name: name.into(),
                    value: Start::Real(1.0),
                    unit: None,
                })
                .collect(),
            units: Vec::new(),
        }
    }

    fn entry(source: &str, target: &str) -> MappingEntry {
        MappingEntry {
            source: source.into(),
            target: target.into(),
            transformation: None,
            suppress_unit_conversion: false,
        }
    }

    #[test]
    fn the_prefix_comes_before_the_mapping_and_unmapped_names_stay() {
        let mapping = ParameterMapping {
            entries: vec![entry("arm.gain", "K[1]")],
        };
        let mapped = map_parameters(&set(&["gain", "damping"]), "arm.", Some(&mapping), "b").unwrap();
        let names: Vec<(&str, &str)> = mapped
            .iter()
            .map(|p| (p.source.as_str(), p.target.as_str()))
            .collect();
        assert_eq!(names, [("arm.gain", "K[1]"), ("arm.damping", "arm.damping")]);
        let unprefixed = ParameterMapping {
            entries: vec![entry("gain", "K[1]")],
        };
        assert_eq!(
            map_parameters(&set(&["gain"]), "arm.", Some(&unprefixed), "b").unwrap_err(),
            "b: the mapping entry for 'gain' (-> 'K[1]') names no parameter of the values"
        );
    }
}
