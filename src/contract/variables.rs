//! The variable table of an FMU: the one list that drives both modelDescription.xml
//! and the runtime get/set dispatch. Value references index the FMU's value stores.
//! Units fill it from their signals (see [`super::TableBuilder`]).

use std::ops::Range;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Start {
    pub fn value_type(self) -> ValueType {
        match self {
            Start::Real(_) => ValueType::Real,
            Start::Integer(_) => ValueType::Integer,
            Start::Boolean(_) => ValueType::Boolean,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// Start value; outputs and locals computed by the FMU also carry the value they
    /// hold before initialization, but declare it only where FMI allows (`has_start`).
    pub start: Start,
    pub unit: Option<&'static str>,
    /// Value reference: index into the store of its type.
    pub vr: u32,
    /// For outputs: the inputs (indices into the table) it depends on directly.
    pub dependencies: Vec<usize>,
    /// A Real that may be +infinity ("none", e.g. no torque limit); every other Real
    /// value must be finite.
    pub infinity_allowed: bool,
}

impl Variable {
    pub fn value_type(&self) -> ValueType {
        self.start.value_type()
    }

    /// Inputs and parameters have a start value; computed outputs and locals do not
    /// (initial = "calculated").
    pub fn has_start(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }

    /// Whether `x` is a value this Real may hold.
    pub fn accepts(&self, x: f64) -> bool {
        real_accepts(x, self.infinity_allowed)
    }
}

fn real_accepts(x: f64, infinity_allowed: bool) -> bool {
    x.is_finite() || (infinity_allowed && x == f64::INFINITY)
}

/// When fmi2Set* may change a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Settable {
    /// Inputs and tunable parameters.
    Always,
    /// Fixed parameters: until initialization ends.
    BeforeStepping,
    /// Outputs and locals.
    Never,
}

/// What fmi2Set* and fmi2Get* check of one variable, in a few bytes: the compact
/// copy of its causality, variability and domain that the hot path reads.
#[derive(Clone, Copy, Debug)]
pub struct Access {
    pub settable: Settable,
    pub parameter: bool,
    infinity_allowed: bool,
}

impl Access {
    pub fn of(v: &Variable) -> Access {
        let settable = match (v.causality, v.variability) {
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => Settable::Always,
            (Causality::Parameter, _) => Settable::BeforeStepping,
            _ => Settable::Never,
        };
        Access {
            settable,
            parameter: v.causality == Causality::Parameter,
            infinity_allowed: v.infinity_allowed,
        }
    }

    /// [`Variable::accepts`].
    pub fn accepts(&self, x: f64) -> bool {
        real_accepts(x, self.infinity_allowed)
    }
}

/// One declared signal: a scalar, or the elements `name[1]..name[k]` of a vector,
/// which FMI 2.0 lists one by one and FMI 3.0 as one array variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    pub name: &'static str,
    pub description: &'static str,
    pub array: bool,
    /// The table indices of its elements, in order.
    pub variables: Range<usize>,
}

impl Group {
    /// Its FMI 3.0 value reference, given its place `k` among the table's groups: they
    /// count from 1 (0 is left for the independent variable `time`).
    pub fn reference(k: usize) -> u32 {
        k as u32 + 1
    }
}

#[derive(Clone, Debug, Default)]
pub struct VariableTable {
    pub variables: Vec<Variable>,
    /// The declared signals, in table order; together they cover `variables`.
    pub groups: Vec<Group>,
    /// Per value type, the table index of each value reference.
    index: [Vec<usize>; 3],
}

impl VariableTable {
    /// Appends `variable` with the next value reference of its type (its `vr` is set here).
    pub fn push(&mut self, mut variable: Variable) {
        let references = &mut self.index[variable.value_type() as usize];
        variable.vr = references.len() as u32;
        references.push(self.variables.len());
        self.variables.push(variable);
    }

    /// Lets the Reals `vrs` be +infinity.
    pub fn allow_infinity(&mut self, vrs: &Range<usize>) {
        for vr in vrs.clone() {
            let k = self.index[ValueType::Real as usize][vr];
            self.variables[k].infinity_allowed = true;
        }
    }

    /// Declares that the real outputs `outputs` depend directly on the real inputs `inputs`.
    pub fn depends(&mut self, outputs: &Range<usize>, inputs: &[&Range<usize>]) {
        let reals = &self.index[ValueType::Real as usize];
        let inputs: Vec<usize> = inputs
            .iter()
            .flat_map(|r| (*r).clone())
            .map(|vr| reals[vr])
            .collect();
        for vr in outputs.clone() {
            self.variables[reals[vr]].dependencies = inputs.clone();
        }
    }

    pub fn count(&self, value_type: ValueType) -> usize {
        self.index[value_type as usize].len()
    }

    /// The [`Access`] of every variable of this type, indexed by value reference.
    pub fn accesses(&self, value_type: ValueType) -> Vec<Access> {
        self.index[value_type as usize]
            .iter()
            .map(|&k| Access::of(&self.variables[k]))
            .collect()
    }

    /// The variable of this type with value reference `vr`.
    pub fn find(&self, value_type: ValueType, vr: u32) -> Option<&Variable> {
        let k = *self.index[value_type as usize].get(vr as usize)?;
        Some(&self.variables[k])
    }

    /// The group with FMI 3.0 value reference `vr` (see [`Group::reference`]).
    pub fn group(&self, vr: u32) -> Option<&Group> {
        self.groups.get((vr as usize).checked_sub(1)?)
    }

    /// The value type of `group` and the store indices of its elements (their FMI 2.0
    /// value references, consecutive).
    pub fn group_values(&self, group: &Group) -> (ValueType, Range<usize>) {
        let first = &self.variables[group.variables.start];
        let start = first.vr as usize;
        (first.value_type(), start..start + group.variables.len())
    }

    /// Fresh value stores holding every start value.
    pub fn start_values(&self) -> Values {
        let mut values = Values {
            reals: vec![0.0; self.count(ValueType::Real)],
            integers: vec![0; self.count(ValueType::Integer)],
            booleans: vec![false; self.count(ValueType::Boolean)],
        };
        for v in &self.variables {
            match v.start {
                Start::Real(x) => values.reals[v.vr as usize] = x,
                Start::Integer(x) => values.integers[v.vr as usize] = x,
                Start::Boolean(x) => values.booleans[v.vr as usize] = x,
            }
        }
        values
    }
}

/// Every value of an FMU instance, indexed by value reference. All of an FMU's
/// state lives here, so a copy of it is an FMU state.
#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
}
