//! A variable of a unit's interface as a constant ([`Signal`]: name, description,
//! causality, variability, elements and unit), and the [`TableBuilder`] that declares
//! signals into a unit's [`VariableTable`], sized, named and given units for its robot
//! and task.

use super::physical_units::{Gain, Quantity, joint_gain_unit, joint_inertia_unit, joint_unit, task_unit};
use super::variables::{Causality, Group, Start, Variability, Variable, VariableTable};
use crate::kinematics::TaskSpace;
use crate::model::Robot;
use std::ops::Range;

/// A scalar or the elements `name[1]..name[k]` of an array variable.
#[derive(Clone, Copy, Debug)]
pub struct Signal {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub elements: Elements,
    pub unit: Measure,
}

/// How many elements a signal has, and what each element's description adds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Elements {
    Scalar,
    /// One per joint, base to tip, each described with its joint's name.
    Joints,
    /// One per joint, all described alike.
    UnnamedJoints,
    /// One per task coordinate, each described with its coordinate's name (x, .., yaw).
    TaskCoordinates,
    /// One per named component (the axes of a vector, the entries of an inertia).
    Components(&'static [&'static str]),
}

/// The unit of a Real's elements.
#[derive(Clone, Copy, Debug)]
pub enum Measure {
    /// A ratio, an Integer or a Boolean.
    NoUnit,
    /// The same unit for every element.
    Si(&'static str),
    /// A joint's quantity: rad-based for revolute joints, m-based for prismatic ones.
    Joint(Quantity),
    JointGain(Gain),
    JointInertia,
    /// A task coordinate's quantity: rad-based for the pose task's angles.
    Task(Quantity),
}

/// A signal: what the table in [`super::signals`] is made of.
pub const fn signal(
    name: &'static str,
    causality: Causality,
    variability: Variability,
    elements: Elements,
    unit: Measure,
    description: &'static str,
) -> Signal {
    Signal {
        name,
        description,
        causality,
        variability,
        elements,
        unit,
    }
}

impl Signal {
    /// The signal as the unit that takes it in declares it.
    pub const fn input(self) -> Signal {
        Signal {
            causality: Causality::Input,
            ..self
        }
    }

    /// The signal with what it does in one unit as its description.
    pub const fn described(self, description: &'static str) -> Signal {
        Signal { description, ..self }
    }
}

/// A unit's variable table in the making: each declared signal's elements follow the
/// ones before, value references counting per value type.
pub struct TableBuilder<'a> {
    table: VariableTable,
    robot: Option<&'a Robot>,
    task: Option<TaskSpace>,
}

impl<'a> TableBuilder<'a> {
    /// For a unit of `robot`'s joints, or `task`'s coordinates, or both.
    pub fn new(robot: Option<&'a Robot>, task: Option<TaskSpace>) -> Self {
        TableBuilder {
            table: VariableTable::default(),
            robot,
            task,
        }
    }

    pub fn robot(&self) -> &'a Robot {
        self.robot
            .expect("a unit with joint signals is built for a robot")
    }

    fn task(&self) -> TaskSpace {
        self.task.expect("a unit with task signals is built for a task")
    }

    /// Declares `signal` with start value `start(i)` for element i; returns the value
    /// references of its elements.
    pub fn declare(&mut self, signal: &Signal, start: impl Fn(usize) -> Start) -> Range<usize> {
        let len = match signal.elements {
            Elements::Scalar => 1,
            Elements::Joints | Elements::UnnamedJoints => self.robot().dof(),
            Elements::TaskCoordinates => self.task().dim(),
            Elements::Components(names) => names.len(),
        };
        let first = self.table.count(start(0).value_type());
        let variables = self.table.variables.len()..self.table.variables.len() + len;
        self.table.groups.push(Group {
            name: signal.name,
            description: signal.description,
            array: signal.elements != Elements::Scalar,
            variables,
        });
        for i in 0..len {
            let name = if signal.elements == Elements::Scalar {
                signal.name.to_owned()
            } else {
                format!("{}[{}]", signal.name, i + 1)
            };
            let description = match self.element_name(signal.elements, i) {
                Some(element) => format!("{}, {element}", signal.description),
                None => signal.description.to_owned(),
            };
            self.table.push(Variable {
                name,
                description,
                causality: signal.causality,
                variability: signal.variability,
                start: start(i),
                unit: self.unit(signal.unit, i),
                vr: 0,
                dependencies: Vec::new(),
                infinity_allowed: false,
            });
        }
        first..first + len
    }

    fn element_name(&self, elements: Elements, i: usize) -> Option<&'a str> {
        match elements {
            Elements::Scalar | Elements::UnnamedJoints => None,
            Elements::Joints => Some(&self.robot().joints[i].name),
            Elements::TaskCoordinates => Some(self.task().coordinate_name(i)),
            Elements::Components(names) => Some(names[i]),
        }
    }

    fn unit(&self, measure: Measure, i: usize) -> Option<&'static str> {
        match measure {
            Measure::NoUnit => None,
            Measure::Si(unit) => Some(unit),
            Measure::Joint(quantity) => Some(joint_unit(self.robot(), i, quantity)),
            Measure::JointGain(gain) => Some(joint_gain_unit(self.robot(), i, gain)),
            Measure::JointInertia => Some(joint_inertia_unit(self.robot(), i)),
            Measure::Task(quantity) => Some(task_unit(self.task(), i, quantity)),
        }
    }

    /// A Real signal starting at `start(i)`.
    pub fn reals(&mut self, signal: &Signal, start: impl Fn(usize) -> f64) -> Range<usize> {
        self.declare(signal, |i| Start::Real(start(i)))
    }

    /// A Real signal starting at 0.
    pub fn zeros(&mut self, signal: &Signal) -> Range<usize> {
        self.reals(signal, |_| 0.0)
    }

    pub fn real(&mut self, signal: &Signal, start: f64) -> usize {
        self.reals(signal, |_| start).start
    }

    pub fn integer(&mut self, signal: &Signal, start: i32) -> usize {
        self.declare(signal, |_| Start::Integer(start)).start
    }

    pub fn boolean(&mut self, signal: &Signal, start: bool) -> usize {
        self.booleans(signal, start).start
    }

    /// A Boolean signal with every element starting at `start`.
    pub fn booleans(&mut self, signal: &Signal, start: bool) -> Range<usize> {
        self.declare(signal, |_| Start::Boolean(start))
    }

    /// See [`VariableTable::allow_infinity`].
    pub fn allow_infinity(&mut self, vrs: &Range<usize>) {
        self.table.allow_infinity(vrs);
    }

    /// See [`VariableTable::depends`].
    pub fn depends(&mut self, outputs: &Range<usize>, inputs: &[&Range<usize>]) {
        self.table.depends(outputs, inputs);
    }

    pub fn finish(self) -> VariableTable {
        self.table
    }
}
