//! FMI 3.0 value access: a value reference names a whole array (or a scalar, or
//! `time`), and the values of all references given travel in one flat C array. Each
//! is checked here, then read or written through the instance's per-element get and
//! set, so that the checks of FMI 2.0 (causality, domain, all or nothing) hold alike.

use super::Instance;
use crate::contract::{Group, TIME_REFERENCE, ValueType, Values};
use crate::fmi_core::{CallResult, Failure, Status};

fn type_name(value_type: ValueType) -> &'static str {
    match value_type {
        ValueType::Real => "Float64",
        ValueType::Integer => "Int32",
        ValueType::Boolean => "Boolean",
    }
}

/// How many values `vr` holds; `with_time` when `time` may be read.
fn count(inst: &Instance, value_type: ValueType, vr: u32, with_time: bool) -> Result<usize, Failure> {
    let table = inst.table();
    if vr == TIME_REFERENCE {
        return match with_time {
            true => Ok(1),
            false => Err(Failure::error(format!(
                "value reference {vr} is 'time', a Float64 variable, not {}",
                type_name(value_type)
            ))),
        };
    }
    let Some(group) = table.group(vr) else {
        return Err(Failure::error(format!(
            "unknown value reference {vr}: the valid ones are {TIME_REFERENCE} to {}",
            Group::reference(table.groups.len().saturating_sub(1))
        )));
    };
    let (group_type, elements) = table.group_values(group);
    if group_type != value_type {
        return Err(Failure::error(format!(
            "value reference {vr} is '{}', a {} variable, not {}",
            group.name,
            type_name(group_type),
            type_name(value_type)
        )));
    }
    Ok(elements.len())
}

/// Checks every reference and that `n_values` is the number of their values.
fn check(
    inst: &Instance,
    value_type: ValueType,
    vrs: &[u32],
    n_values: usize,
    with_time: bool,
) -> Result<(), Failure> {
    let mut total = 0;
    for &vr in vrs {
        total += count(inst, value_type, vr, with_time)?;
    }
    if total != n_values {
        return Err(Failure::error(format!(
            "nValues is {n_values}, but the value references given hold {total} values"
        )));
    }
    Ok(())
}

/// Reads the values of `vrs` into `out`, array after array; `from_time` converts the
/// time for the type that has it.
pub fn get<T>(
    inst: &mut Instance,
    value_type: ValueType,
    vrs: &[u32],
    out: &mut [T],
    read: fn(&Values, usize) -> T,
    from_time: Option<fn(f64) -> T>,
) -> CallResult {
    check(inst, value_type, vrs, out.len(), from_time.is_some())?;
    let arrays = inst.arrays();
    let mut at = 0;
    for &vr in vrs {
        if vr == TIME_REFERENCE
            && let Some(from_time) = from_time
        {
            out[at] = from_time(inst.time());
            at += 1;
            continue;
        }
        let elements = arrays[vr as usize - 1].1.clone();
        let n = elements.len();
        inst.get(value_type, elements.map(|i| i as u32), &mut out[at..at + n], read)?;
        at += n;
    }
    Ok(Status::Ok)
}

/// Sets the values of `vrs` from `new`, all or none (see [`Instance::set`]).
pub fn set<T: Copy + std::fmt::Debug>(
    inst: &mut Instance,
    value_type: ValueType,
    vrs: &[u32],
    new: &[T],
    write: fn(&mut Values, usize, T) -> bool,
    acceptable: fn(&crate::contract::Access, T) -> bool,
) -> CallResult {
    if vrs.contains(&TIME_REFERENCE) {
        return Err(Failure::error(
            "cannot set 'time' (value reference 0): the independent variable is the FMU's own",
        ));
    }
    check(inst, value_type, vrs, new.len(), false)?;
    let arrays = inst.arrays();
    let elements = vrs
        .iter()
        .flat_map(|&vr| arrays[vr as usize - 1].1.clone())
        .map(|i| i as u32);
    inst.set(value_type, elements, new, write, acceptable)
}
