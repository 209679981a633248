//! Values set before initialization: the components' parameter bindings (in the
//! variables' units), a design's sections (for robofmu's units, checked against what
//! the design was made for) and `--set COMPONENT.VARIABLE=VALUE`, in that order.

use super::component::{CallError, Component, ValueType};
use super::system::BoundValues;
use crate::contract::Start;
use crate::contract::{DesignFile, DesignTarget};
use crate::model::{close_names, did_you_mean};
use crate::ssp::{MappedParameter, UnitDefinition, find_unit, unit_conversion};

/// Variable `variable` of component `component` gets `value`.
pub struct Assignment {
    pub component: usize,
    pub variable: usize,
    pub value: Start,
    /// Where the value comes from, for messages.
    pub source: String,
}

/// The index of variable `name` of component c.
fn variable(components: &[Component], c: usize, name: &str, source: &str) -> Result<usize, String> {
    let model = &components[c].model;
    model.index(name).ok_or_else(|| {
        format!(
            "{source}: component '{}' has no variable '{name}'{}",
            components[c].name,
            did_you_mean(&close_names(
                name,
                model.variables.iter().map(|v| v.name.as_str())
            ))
        )
    })
}

/// Assignment of `value` to variable k of component c, checked against its type.
fn assignment(
    components: &[Component],
    c: usize,
    variable: usize,
    value: Start,
    source: String,
) -> Result<Assignment, String> {
    let component = &components[c];
    let declared = &component.model.variables[variable];
    let value = match (declared.value_type, value) {
        (ValueType::Real, Start::Real(x)) => Start::Real(x),
        (ValueType::Real, Start::Integer(k)) => Start::Real(k as f64),
        (ValueType::Integer, Start::Integer(k)) => Start::Integer(k),
        (ValueType::Integer, Start::Real(x)) if x.fract() == 0.0 && x.abs() <= i32::MAX as f64 => {
            Start::Integer(x as i32)
        }
        (ValueType::Boolean, Start::Boolean(b)) => Start::Boolean(b),
        (value_type, value) => {
            return Err(format!(
                "{source}: '{}.{}' is {value_type:?}; {value:?} does not fit",
                component.name, declared.name
            ));
        }
    };
    Ok(Assignment {
        component: c,
        variable,
        value,
        source,
    })
}

/// The value of `p` for variable k of component c: through its mapping's
/// transformation, or converted from its unit to the variable's. A unit is looked up
/// in the values' definitions, then the SSD's, then the FMU's.
fn bound_value(
    component: &Component,
    k: usize,
    p: &MappedParameter,
    units: [&[UnitDefinition]; 2],
    at: &str,
) -> Result<Start, String> {
    let [values_units, system_units] = units;
    let model = &component.model;
    let name = &model.variables[k].name;
    let conversion = match (&p.unit, &model.variables[k].unit) {
        (Some(from), Some(to)) if from != to && !p.suppress_unit_conversion => {
            let undefined = |unit: &str| {
                format!(
                    "{at}: the value is in '{from}' and '{}.{}' in '{to}'; unit '{unit}' is not defined (in the values' or the SSD's Units or the FMU's UnitDefinitions), so it cannot be converted",
                    component.name, name
                )
            };
            let from_unit = find_unit(from, &[values_units, system_units, &model.units])
                .ok_or_else(|| undefined(from))?;
            let to_unit =
                find_unit(to, &[&model.units, system_units, values_units]).ok_or_else(|| undefined(to))?;
            Some(
                unit_conversion(from_unit, to_unit)
                    .map_err(|e| format!("{at}: {e} (the unit of '{}.{name}')", component.name))?,
            )
        }
        _ => None,
    };
    let transformation = match (p.transformation, conversion) {
        (Some(_), Some(_)) => {
            return Err(format!(
                "{at}: both a LinearTransformation and a unit conversion ('{}' -> '{}') would apply; give the mapping entry suppressUnitConversion=\"true\" for the transformation alone, or drop the transformation",
                p.unit.as_deref().unwrap_or_default(),
                model.variables[k].unit.as_deref().unwrap_or_default()
            ));
        }
        (one, other) => one.or(other),
    };
    Ok(match (transformation, p.value) {
        (None, value) => value,
        (Some(t), Start::Real(x)) => Start::Real(t.apply(x)),
        (Some(t), Start::Integer(n)) => Start::Real(t.apply(n as f64)),
        (Some(_), Start::Boolean(_)) => {
            return Err(format!(
                "{at}: a Boolean value is neither transformed nor converted"
            ));
        }
    })
}

/// The values of every component's parameter bindings, then of the system's (which
/// name `component.variable` and so override the components' own); `system_units`
/// are the SSD's.
pub fn from_bindings(
    components: &[Component],
    bindings: &[Vec<BoundValues>],
    system_bindings: &[BoundValues],
    system_units: &[UnitDefinition],
) -> Result<Vec<Assignment>, String> {
    let mut out = Vec::new();
    let owned = bindings
        .iter()
        .enumerate()
        .flat_map(|(c, bindings)| bindings.iter().map(move |b| (Some(c), b)));
    for (owner, binding) in owned.chain(system_bindings.iter().map(|b| (None, b))) {
        for p in &binding.parameters {
            let at = if p.source == p.target {
                format!("{}: parameter '{}'", binding.source, p.source)
            } else {
                format!(
                    "{}: parameter '{}' (mapped to '{}')",
                    binding.source, p.source, p.target
                )
            };
            let (c, name) = match owner {
                Some(c) => (c, p.target.as_str()),
                None => component_of(components, &p.target, &at)?,
            };
            let k = variable(components, c, name, &at)?;
            let value = bound_value(&components[c], k, p, [&binding.units, system_units], &at)?;
            out.push(assignment(components, c, k, value, binding.source.clone())?);
        }
    }
    Ok(out)
}

/// The component a system-level name `component.variable` is for, and the variable.
fn component_of<'a>(components: &[Component], name: &'a str, at: &str) -> Result<(usize, &'a str), String> {
    components
        .iter()
        .enumerate()
        .filter_map(|(c, component)| {
            let variable = name.strip_prefix(component.name.as_str())?.strip_prefix('.')?;
            Some((c, variable))
        })
        .max_by_key(|(c, _)| components[*c].name.len())
        .ok_or_else(|| {
            let names: Vec<&str> = components.iter().map(|k| k.name.as_str()).collect();
            let component = name.split('.').next().unwrap_or_default();
            format!(
                "{at}: a value of the system must be named COMPONENT.VARIABLE; there is no component '{component}'{}; the components are {}",
                did_you_mean(&close_names(component, names.iter().copied())),
                names.join(", ")
            )
        })
}

/// A design's start values for every component that is a robofmu unit of a kind the
/// design has a section for; each must have been exported for what the design was
/// made for.
pub fn from_design(components: &[Component], design: &DesignFile) -> Result<Vec<Assignment>, String> {
    let mut out = Vec::new();
    for (c, component) in components.iter().enumerate() {
        let Some(settings) = &component.model.settings else {
            continue;
        };
        let target = DesignTarget::of_settings(settings);
        design
            .target
            .check_matches(&target, &format!("component '{}'", component.name))?;
        for (name, value) in design.parameters.unit_values(settings.unit) {
            let source = format!("the design's {} section", settings.unit);
            let k = variable(components, c, &name, &source)?;
            out.push(assignment(components, c, k, value, source)?);
        }
    }
    if out.is_empty() {
        return Err(
            "--params: no component of the system is a robofmu unit the design has values for".into(),
        );
    }
    Ok(out)
}

/// `COMPONENT.VARIABLE=VALUE`.
pub fn from_setting(components: &[Component], text: &str) -> Result<Assignment, String> {
    let usage = || format!("--set {text}: expected COMPONENT.VARIABLE=VALUE, e.g. Rmrc.K[1]=5");
    let (target, value) = text.split_once('=').ok_or_else(usage)?;
    let (component, name) = target.split_once('.').ok_or_else(usage)?;
    let c = components
        .iter()
        .position(|k| k.name == component.trim())
        .ok_or_else(|| {
            let names: Vec<&str> = components.iter().map(|k| k.name.as_str()).collect();
            format!(
                "--set {text}: there is no component '{component}'{}; the components are {}",
                did_you_mean(&close_names(component.trim(), names.iter().copied())),
                names.join(", ")
            )
        })?;
    let value = value.trim();
    let parsed =
        match value {
            "true" => Start::Boolean(true),
            "false" => Start::Boolean(false),
            _ => match value.parse::<i32>() {
                Ok(k) => Start::Integer(k),
                Err(_) => Start::Real(value.parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(
                    || format!("--set {text}: '{value}' is not a finite number, an integer or true/false"),
                )?),
            },
        };
    let source = format!("--set {text}");
    let k = variable(components, c, name.trim(), &source)?;
    assignment(components, c, k, parsed, source)
}

/// Sets every assignment, each with its own call so that a refusal names the value.
pub fn apply(components: &mut [Component], assignments: &[Assignment]) -> Result<(), String> {
    for a in assignments {
        let component = &mut components[a.component];
        let vr = [component.model.variables[a.variable].vr];
        let result = match a.value {
            Start::Real(x) => component.set_real(&vr, &[x]),
            Start::Integer(k) => component.set_integer(&vr, &[k]),
            Start::Boolean(b) => component.set_boolean(&vr, &[b as i32]),
        };
        if let Err(CallError { call, .. }) = result {
            let lines = super::log_capture::last_lines(&component.name);
            return Err(format!(
                "{}: component '{}' refused {} = {:?} ({call} failed){}",
                a.source,
                component.name,
                component.model.variables[a.variable].name,
                a.value,
                lines.last().map(|l| format!(": {l}")).unwrap_or_default()
            ));
        }
    }
    Ok(())
}
