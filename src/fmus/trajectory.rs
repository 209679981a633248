use super::{Log, Unit};
use crate::contract::signals::{
    CIRCLE, CIRCLE_AXIS1, CIRCLE_AXIS2, CONSTANT, DURATION, PERIOD, QUINTIC, RADIUS, RAMP, SHAPE, T_START,
    TABLE, X0, X1, XD, XD_DDOT, XD_DOT,
};
use crate::contract::{TableBuilder, Values, VariableTable};
use crate::control::trajectory::{Shape, Trajectory as Motion, evaluate};
use crate::kinematics::TaskSpace;
use std::ops::Range;

/// The desired task trajectory and its exact derivatives as an FMU; the shapes are
/// those of [`crate::control::trajectory`].
pub struct Trajectory {
    table: VariableTable,
    /// The table shape the unit was exported with (its spline built once, here).
    samples: Option<Shape>,
    m: usize,
    /// xd, then xd_dot and xd_ddot right after it.
    xd: Range<usize>,
    x0: Range<usize>,
    x1: Range<usize>,
    radius: usize,
    period: usize,
    ramp: usize,
    t_start: usize,
    duration: usize,
    shape: usize,
    axis1: usize,
    axis2: usize,
}

impl Trajectory {
    /// The unit with `motion` as its start values.
    pub fn new(task: TaskSpace, motion: &Motion) -> Self {
        let m = task.dim();
        // What the motion's shape does not use keeps a plain default.
        let (shape_code, radius, period, [axis1, axis2], ramp, duration) = match motion.shape {
            Shape::Constant => (CONSTANT, 0.05, 4.0, [0, 1.min(m - 1)], 0.0, 2.0),
            Shape::Circle {
                radius,
                period,
                axes,
                ramp,
            } => (CIRCLE, radius, period, axes, ramp, 2.0),
            Shape::Quintic { duration } => (QUINTIC, 0.05, 4.0, [0, 1.min(m - 1)], 0.0, duration),
            Shape::Table(_) => (TABLE, 0.05, 4.0, [0, 1.min(m - 1)], 0.0, 2.0),
        };
        let samples = matches!(motion.shape, Shape::Table(_)).then(|| motion.shape.clone());
        let mut t = TableBuilder::new(None, Some(task));
        let xd = t.zeros(&XD);
        let xd_dot = t.zeros(&XD_DOT);
        let xd_ddot = t.zeros(&XD_DDOT);
        let shape = t.integer(&SHAPE, shape_code);
        let x0 = t.reals(&X0, |j| motion.x0[j]);
        let x1 = t.reals(&X1, |j| motion.x1[j]);
        let radius = t.real(&RADIUS, radius);
        let period = t.real(&PERIOD, period);
        let ramp = t.real(&RAMP, ramp);
        let axis1 = t.integer(&CIRCLE_AXIS1, axis1 as i32 + 1);
        let axis2 = t.integer(&CIRCLE_AXIS2, axis2 as i32 + 1);
        let t_start = t.real(&T_START, motion.t_start);
        let duration = t.real(&DURATION, duration);
        debug_assert!(xd_dot.start == xd.end && xd_ddot.start == xd_dot.end && x0.start == xd_ddot.end);
        Trajectory {
            table: t.finish(),
            samples,
            m,
            xd,
            x0,
            x1,
            radius,
            period,
            ramp,
            t_start,
            duration,
            shape,
            axis1,
            axis2,
        }
    }
}

impl Unit for Trajectory {
    fn table(&self) -> &VariableTable {
        &self.table
    }

    fn check_parameters(&self, v: &Values) -> Result<(), String> {
        let m = self.m as i32;
        match v.integers[self.shape] {
            CONSTANT => Ok(()),
            CIRCLE => {
                let (a, b) = (v.integers[self.axis1], v.integers[self.axis2]);
                if !(1..=m).contains(&a) || !(1..=m).contains(&b) || a == b {
                    return Err(format!(
                        "circle_axis1 = {a} and circle_axis2 = {b} must be two different task coordinates in 1..={m}"
                    ));
                }
                let (period, ramp) = (v.reals[self.period], v.reals[self.ramp]);
                if period.is_nan() || period <= 0.0 {
                    return Err(format!("period = {period} s must be > 0"));
                }
                if ramp.is_nan() || ramp < 0.0 {
                    return Err(format!("ramp = {ramp} s must be >= 0"));
                }
                Ok(())
            }
            QUINTIC if v.reals[self.duration] > 0.0 => Ok(()),
            QUINTIC => Err(format!("duration = {} s must be > 0", v.reals[self.duration])),
            TABLE if self.samples.is_some() => Ok(()),
            TABLE => Err(format!(
                "shape = {TABLE} (table), but this FMU was exported without a table; export it with --trajectory-table FILE, or choose 0 (constant), 1 (circle) or 2 (quintic)"
            )),
            other => Err(format!(
                "shape = {other} is not 0 (constant), 1 (circle), 2 (quintic) or 3 (table)"
            )),
        }
    }

    fn initialize(&mut self, values: &mut Values, time: f64, log: &mut dyn Log) -> Result<(), String> {
        self.update_outputs(values, time, log);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, time: f64, _log: &mut dyn Log) {
        let other;
        let shape = match (v.integers[self.shape], &self.samples) {
            (TABLE, Some(samples)) => samples,
            (code, _) => {
                other = shape_of(code, v, self);
                &other
            }
        };
        let t_start = v.reals[self.t_start];
        // The table lists the outputs xd, xd_dot, xd_ddot before the parameters x0, x1.
        let (outputs, parameters) = v.reals.split_at_mut(self.x0.start);
        let (xd, rest) = outputs[self.xd.start..].split_at_mut(self.m);
        let (xd_dot, xd_ddot) = rest.split_at_mut(self.m);
        let x0 = &parameters[..self.m];
        let x1 = &parameters[self.x1.start - self.x0.start..][..self.m];
        evaluate(shape, t_start, x0, x1, time, xd, xd_dot, &mut xd_ddot[..self.m]);
    }

    fn do_step(&mut self, values: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), String> {
        self.update_outputs(values, time + h, log);
        Ok(())
    }
}

/// The shape of code `code` (not a table) from the unit's parameters.
fn shape_of(code: i32, v: &Values, unit: &Trajectory) -> Shape {
    match code {
        CIRCLE => Shape::Circle {
            radius: v.reals[unit.radius],
            period: v.reals[unit.period],
            axes: [
                (v.integers[unit.axis1] - 1) as usize,
                (v.integers[unit.axis2] - 1) as usize,
            ],
            ramp: v.reals[unit.ramp],
        },
        QUINTIC => Shape::Quintic {
            duration: v.reals[unit.duration],
        },
        _ => Shape::Constant,
    }
}
