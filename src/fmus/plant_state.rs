//! The variables and bookkeeping every plant unit shares: joint positions and
//! velocities as outputs, their initial values, gravity, the drive trains
//! (armature, friction, torque limit), the internal step, and a once-per-excursion
//! report when a joint leaves its URDF limits.

use super::Log;
use super::torque_limit::TorqueLimit;
use crate::contract::signals::{
    ARMATURE, COULOMB, COULOMB_WIDTH, GRAVITY, OUTSIDE_LIMITS, PAYLOAD_COM, PAYLOAD_INERTIA, PAYLOAD_MASS, Q,
    Q0, QD, QD0, VISCOUS,
};
use crate::contract::{LoopParameters, Signal, TableBuilder, Values};
use crate::decompositions::symmetric_eigenvalues;
use crate::model::Robot;
use crate::spatial::Inertia;
use nalgebra::{Matrix3, Vector3};
use std::ops::Range;

/// The most internal steps one fmi2DoStep takes (at most about a second of work).
pub const MAX_SUBSTEPS: usize = 100_000;

pub struct PlantState {
    pub q: Range<usize>,
    pub qd: Range<usize>,
    q0: Range<usize>,
    qd0: Range<usize>,
    gravity: Range<usize>,
    armature: Range<usize>,
    viscous: Range<usize>,
    coulomb: Range<usize>,
    coulomb_width: Range<usize>,
    /// A payload at the tip: mass, centre of mass and inertia about it in the tip frame.
    payload_mass: usize,
    payload_com: Range<usize>,
    payload_inertia: Range<usize>,
    /// The tip body as the URDF gives it, before a payload.
    tip_body: Inertia,
    pub limit: TorqueLimit,
    pub max_step: usize,
    outside_limits: Range<usize>,
}

impl PlantState {
    /// `switch` is the unit's `limit_torque`, `max_step` its largest internal step
    /// (starting at `max_step_start`), each described for the unit.
    pub fn declare(
        t: &mut TableBuilder,
        defaults: &LoopParameters,
        switch: &Signal,
        max_step: &Signal,
        max_step_start: f64,
    ) -> Self {
        let robot = t.robot();
        let drive = |i: usize| &robot.joints[i].drive;
        let q = t.reals(&Q, |i| defaults.q0[i]);
        let qd = t.reals(&QD, |i| defaults.qd0[i]);
        let q0 = t.reals(&Q0, |i| defaults.q0[i]);
        let qd0 = t.reals(&QD0, |i| defaults.qd0[i]);
        let gravity = t.reals(&GRAVITY, |k| robot.gravity[k]);
        let armature = t.reals(&ARMATURE, |i| drive(i).armature);
        let viscous = t.reals(&VISCOUS, |i| drive(i).viscous);
        let coulomb = t.reals(&COULOMB, |i| drive(i).coulomb);
        let coulomb_width = t.reals(&COULOMB_WIDTH, |i| drive(i).coulomb_width);
        let payload_mass = t.real(&PAYLOAD_MASS, 0.0);
        let payload_com = t.zeros(&PAYLOAD_COM);
        let payload_inertia = t.zeros(&PAYLOAD_INERTIA);
        let limit = TorqueLimit::declare(t, switch);
        let max_step = t.real(max_step, max_step_start);
        let outside_limits = t.booleans(&OUTSIDE_LIMITS, false);
        t.depends(&q, &[]);
        t.depends(&qd, &[]);
        PlantState {
            q,
            qd,
            q0,
            qd0,
            gravity,
            armature,
            viscous,
            coulomb,
            coulomb_width,
            payload_mass,
            payload_com,
            payload_inertia,
            tip_body: robot.bodies[robot.dof() - 1],
            limit,
            max_step,
            outside_limits,
        }
    }

    pub fn check(&self, v: &Values) -> Result<(), String> {
        let max_step = v.reals[self.max_step];
        if max_step.is_nan() || max_step <= 0.0 {
            return Err(format!("max_step = {max_step} s must be > 0"));
        }
        for (name, range, positive) in [
            (ARMATURE.name, &self.armature, false),
            (VISCOUS.name, &self.viscous, false),
            (COULOMB.name, &self.coulomb, false),
            (COULOMB_WIDTH.name, &self.coulomb_width, true),
        ] {
            for (i, vr) in range.clone().enumerate() {
                let x = v.reals[vr];
                let bad = !x.is_finite() || x < 0.0 || (positive && x == 0.0);
                if bad {
                    let rule = if positive { "> 0" } else { ">= 0" };
                    return Err(format!("{name}[{}] = {x} must be finite and {rule}", i + 1));
                }
            }
        }
        self.payload(v)?;
        self.limit.check(v)
    }

    /// The payload as a body in the last joint's frame, if its parameters describe one.
    fn payload(&self, v: &Values) -> Result<Inertia, String> {
        let mass = v.reals[self.payload_mass];
        if mass < 0.0 {
            return Err(format!("payload_mass = {mass} kg must be >= 0"));
        }
        let c = &v.reals[self.payload_com.clone()];
        let i = &v.reals[self.payload_inertia.clone()];
        let tensor = Matrix3::new(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]);
        let moments = symmetric_eigenvalues(&tensor).map_err(|error| {
            format!(
                "payload_inertia (ixx, iyy, izz, ixy, ixz, iyz) = {i:?} has no principal moments: {error}"
            )
        })?;
        let (smallest, largest) = (moments.min(), moments.max());
        let slack = 1e-12 * moments.iter().map(|m| m.abs()).sum::<f64>();
        if smallest < -slack || largest > moments.sum() - largest + slack {
            return Err(format!(
                "payload_inertia (ixx, iyy, izz, ixy, ixz, iyz) = {i:?} is not a rigid body's: its principal moments {:?} must be >= 0 and each at most the sum of the other two",
                moments.as_slice()
            ));
        }
        Ok(Inertia::from_com(mass, Vector3::new(c[0], c[1], c[2]), tensor))
    }

    /// Applies gravity and the drive trains, and sets q, qd to their initial values.
    pub fn initialize(&self, robot: &mut Robot, v: &mut Values, time: f64, log: &mut dyn Log) {
        self.apply(robot, v);
        v.reals.copy_within(self.q0.clone(), self.q.start);
        v.reals.copy_within(self.qd0.clone(), self.qd.start);
        self.watch_limits(robot, v, time, log);
    }

    /// Applies gravity and the drive trains from the parameters to the model.
    pub fn apply(&self, robot: &mut Robot, v: &Values) {
        let g = &v.reals[self.gravity.clone()];
        robot.gravity = Vector3::new(g[0], g[1], g[2]);
        for (i, joint) in robot.joints.iter_mut().enumerate() {
            let d = &mut joint.drive;
            d.armature = v.reals[self.armature.start + i];
            d.viscous = v.reals[self.viscous.start + i];
            d.coulomb = v.reals[self.coulomb.start + i];
            d.coulomb_width = v.reals[self.coulomb_width.start + i];
        }
        let payload = self.payload(v).expect("check_parameters accepted the payload");
        let n = robot.dof();
        robot.bodies[n - 1] = self.tip_body + payload.transformed(&robot.tip_placement);
    }

    /// Substeps of at most max_step (and at most `limit`) that make up a step of `h`;
    /// a step that would take more than [`MAX_SUBSTEPS`] is refused, so that every
    /// fmi2DoStep returns in bounded time.
    pub fn substeps(&self, v: &Values, h: f64, limit: f64) -> Result<(usize, f64), String> {
        let max_step = v.reals[self.max_step];
        let substep = max_step.min(limit);
        let count = (h / substep - 1e-9).ceil().max(1.0);
        if count.is_nan() || count > MAX_SUBSTEPS as f64 {
            let why = if limit < max_step {
                "the joints' friction needs internal steps this short for stability: use a shorter communication step, or the DrivenManipulator, which takes friction implicitly"
            } else {
                "use a shorter communication step or a larger max_step"
            };
            return Err(format!(
                "a step of {h} s would take {count:e} internal steps of {substep:e} s (at most {MAX_SUBSTEPS} are taken per fmi2DoStep); {why}"
            ));
        }
        let count = count as usize;
        Ok((count, h / count as f64))
    }

    /// After a step: refuses a state that is no longer finite, reports joints that
    /// left their limits.
    pub fn finish_step(
        &self,
        robot: &Robot,
        v: &mut Values,
        time: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        let n = robot.dof();
        if let Some(i) = (0..n)
            .find(|&i| !(v.reals[self.q.start + i].is_finite() && v.reals[self.qd.start + i].is_finite()))
        {
            return Err(format!(
                "the motion diverged: q[{0}] = {1}, qd[{0}] = {2} after the step from t = {time} (h = {h}); \
                 either tau is not physical or the loop around the plant is unstable at this step \
                 (drive gains past the co-simulation step limit h < 2 / lambda_max(M^-1 Kp))",
                i + 1,
                v.reals[self.q.start + i],
                v.reals[self.qd.start + i]
            ));
        }
        self.watch_limits(robot, v, time + h, log);
        Ok(())
    }

    /// Reports each joint once when it leaves its position limits (re-armed when it returns).
    fn watch_limits(&self, robot: &Robot, v: &mut Values, time: f64, log: &mut dyn Log) {
        for (i, joint) in robot.joints.iter().enumerate() {
            let l = &joint.limits;
            if !l.has_position_limits() {
                continue;
            }
            let q = v.reals[self.q.start + i];
            let outside = q < l.lower || q > l.upper;
            let flag = &mut v.booleans[self.outside_limits.start + i];
            if outside && !*flag {
                log.warning(format_args!(
                    "joint '{}' (q[{}] = {q}) left its limits [{}, {}] at t = {time}",
                    joint.name,
                    i + 1,
                    l.lower,
                    l.upper
                ));
            }
            *flag = outside;
        }
    }
}
