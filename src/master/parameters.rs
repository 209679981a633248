//! Values set before initialization: the components' .ssv files, a design's
//! sections (for robofmu's units, checked against what the design was made for) and
//! `--set COMPONENT.VARIABLE=VALUE`, in that order.

use super::component::{CallError, Component, ValueType};
use crate::contract::Start;
use crate::contract::{DesignFile, DesignTarget};
use crate::ssp::Parameter;

/// Variable `variable` of component `component` gets `value`.
pub struct Assignment {
    pub component: usize,
    pub variable: usize,
    pub value: Start,
    /// Where the value comes from, for messages.
    pub source: String,
}

/// Assignment of `value` to `name` of component c, checked against the variable's type.
fn assignment(
    components: &[Component],
    c: usize,
    name: &str,
    value: Start,
    source: String,
) -> Result<Assignment, String> {
    let component = &components[c];
    let variable = component.model.index(name).ok_or_else(|| {
        format!(
            "{source}: component '{}' has no variable '{name}'",
            component.name
        )
    })?;
    let value_type = component.model.variables[variable].value_type;
    let value = match (value_type, value) {
        (ValueType::Real, Start::Real(x)) => Start::Real(x),
        (ValueType::Real, Start::Integer(k)) => Start::Real(k as f64),
        (ValueType::Integer, Start::Integer(k)) => Start::Integer(k),
        (ValueType::Integer, Start::Real(x)) if x.fract() == 0.0 && x.abs() <= i32::MAX as f64 => {
            Start::Integer(x as i32)
        }
        (ValueType::Boolean, Start::Boolean(b)) => Start::Boolean(b),
        (value_type, value) => {
            return Err(format!(
                "{source}: '{}.{name}' is {value_type:?}; {value:?} does not fit",
                component.name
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

/// The .ssv parameters of every component.
pub fn from_parameter_files(
    components: &[Component],
    files: &[Vec<Parameter>],
) -> Result<Vec<Assignment>, String> {
    let mut out = Vec::new();
    for (c, parameters) in files.iter().enumerate() {
        for p in parameters {
            let source = format!("the parameter file of component '{}'", components[c].name);
            out.push(assignment(components, c, &p.name, p.value, source)?);
        }
    }
    Ok(out)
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
            out.push(assignment(
                components,
                c,
                &name,
                value,
                format!("the design's {} section", settings.unit),
            )?);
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
    let (component, variable) = target.split_once('.').ok_or_else(usage)?;
    let c = components
        .iter()
        .position(|k| k.name == component.trim())
        .ok_or_else(|| {
            let names: Vec<&str> = components.iter().map(|k| k.name.as_str()).collect();
            format!(
                "--set {text}: there is no component '{component}'; the components are {}",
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
    assignment(components, c, variable.trim(), parsed, format!("--set {text}"))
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
