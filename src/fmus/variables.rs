//! The variable table of an FMU: the one list that drives both modelDescription.xml
//! and the runtime get/set dispatch. Value references index the FMU's value stores.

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

/// A scalar or the elements `name[1]..name[n]` of an array variable.
pub struct Spec<'a> {
    pub name: &'a str,
    pub description: &'a str,
    pub causality: Causality,
    pub variability: Variability,
}

#[derive(Clone, Debug, Default)]
pub struct VariableTable {
    pub variables: Vec<Variable>,
    /// Per value type, the table index of each value reference.
    index: [Vec<usize>; 3],
}

impl VariableTable {
    /// Adds `n` elements (a scalar when `array` is false), element i with start
    /// `start(i)` and unit `unit(i)`; returns the value references as a range.
    pub fn add(
        &mut self,
        spec: Spec,
        n: usize,
        array: bool,
        start: impl Fn(usize) -> Start,
        unit: impl Fn(usize) -> Option<&'static str>,
    ) -> Range<usize> {
        let value_type = start(0).value_type();
        let first = self.index[value_type as usize].len();
        for i in 0..n {
            let name = if array {
                format!("{}[{}]", spec.name, i + 1)
            } else {
                spec.name.to_owned()
            };
            self.variables.push(Variable {
                name,
                description: spec.description.to_owned(),
                causality: spec.causality,
                variability: spec.variability,
                start: start(i),
                unit: unit(i),
                vr: (first + i) as u32,
                dependencies: Vec::new(),
                infinity_allowed: false,
            });
            self.index[value_type as usize].push(self.variables.len() - 1);
        }
        first..first + n
    }

    pub fn real_scalar(&mut self, spec: Spec, start: f64, unit: Option<&'static str>) -> usize {
        self.add(spec, 1, false, |_| Start::Real(start), |_| unit).start
    }

    pub fn real_vector(
        &mut self,
        spec: Spec,
        n: usize,
        start: impl Fn(usize) -> f64,
        unit: impl Fn(usize) -> Option<&'static str>,
    ) -> Range<usize> {
        self.add(spec, n, true, |i| Start::Real(start(i)), unit)
    }

    pub fn integer_scalar(&mut self, spec: Spec, start: i32) -> usize {
        self.add(spec, 1, false, |_| Start::Integer(start), |_| None)
            .start
    }

    pub fn boolean_scalar(&mut self, spec: Spec, start: bool) -> usize {
        self.add(spec, 1, false, |_| Start::Boolean(start), |_| None)
            .start
    }

    /// Appends what each element of the Reals `vrs` is for (its joint or task coordinate)
    /// to its description.
    pub fn label(&mut self, vrs: &Range<usize>, element: impl Fn(usize) -> String) {
        for (i, vr) in vrs.clone().enumerate() {
            let k = self.index[ValueType::Real as usize][vr];
            let variable = &mut self.variables[k];
            variable.description = format!("{}, {}", variable.description, element(i));
        }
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
