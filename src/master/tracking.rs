//! What a run is judged by, from the system's closed-loop annotation: the task error
//! (position and orientation apart, each in its own unit), the drive's peak torque per
//! joint and, when the drive's integral and velocity error are named too,
//! |z| = |(x~, xi, v~)| of the guarantee.

use super::component::Component;
use super::exchange::Exchange;
use crate::contract::Guarantee;
use crate::kinematics::TaskSpace;
use crate::ssp::{ClosedLoop, Role};

/// Where a recorded value is read: an output slot or an extra slot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Probe {
    Output(usize),
    Extra(usize),
}

impl Probe {
    #[inline]
    pub fn read(self, exchange: &Exchange) -> f64 {
        match self {
            Probe::Output(s) => exchange.outputs[s],
            Probe::Extra(s) => exchange.extras[s],
        }
    }
}

/// The signal of `role` resolved to (component, variable) pairs.
pub fn role_variables(
    loop_: &ClosedLoop,
    role: Role,
    components: &[Component],
) -> Result<Option<Vec<(usize, usize)>>, String> {
    let Some(signal) = loop_.signal(role) else {
        return Ok(None);
    };
    let c = components
        .iter()
        .position(|k| k.name == signal.component)
        .ok_or_else(|| {
            format!(
                "the closed-loop annotation's {} names component '{}', which the system does not have",
                role.name(),
                signal.component
            )
        })?;
    signal
        .variables
        .iter()
        .map(|name| {
            components[c].model.index(name).map(|k| (c, k)).ok_or_else(|| {
                format!(
                    "the closed-loop annotation's {} names '{}.{name}', which the FMU does not have",
                    role.name(),
                    signal.component
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// Largest and last value of a norm, and the largest from a time on.
#[derive(Clone, Copy, Debug)]
pub struct Extremes {
    pub last: f64,
    pub max: f64,
    /// Largest at or after `settled_after`; NaN (null in JSON) while the run has not got there.
    pub max_settled: f64,
}

impl Default for Extremes {
    fn default() -> Self {
        Self {
            last: 0.0,
            max: 0.0,
            max_settled: f64::NAN,
        }
    }
}

impl Extremes {
    fn add(&mut self, value: f64, settled: bool) {
        self.last = value;
        self.max = self.max.max(value);
        if settled {
            // NaN.max(value) is value: the first settled sample starts the maximum.
            self.max_settled = self.max_settled.max(value);
        }
    }
}

pub struct Tracking {
    error: Vec<(Probe, bool)>,
    state: Option<(Vec<Probe>, Vec<Probe>)>,
    /// Where the tracking error is judged from (default: the last quarter of the run).
    pub settled_after: f64,
    pub guarantee: Option<Guarantee>,
    pub position: Extremes,
    pub orientation: Option<Extremes>,
    pub z: Option<Extremes>,
    torque: Option<Vec<Probe>>,
    /// max |tau_i| per joint.
    pub torque_peak: Option<Vec<f64>>,
    /// max |z| after the guarantee's settling time T_sublevel (None: not reached).
    pub z_after_settling: Option<f64>,
    start: f64,
}

impl Tracking {
    /// `probe(c, k)` finds where variable k of component c is read.
    pub fn new(
        loop_: &ClosedLoop,
        components: &[Component],
        probe: &dyn Fn(usize, usize) -> Probe,
        start: f64,
        stop: f64,
        settle: Option<f64>,
        guarantee: Option<Guarantee>,
    ) -> Result<Option<Tracking>, String> {
        let Some(error) = role_variables(loop_, Role::TaskError, components)? else {
            return Ok(None);
        };
        let task: Option<TaskSpace> = loop_.target.task.parse().ok();
        let error: Vec<(Probe, bool)> = error
            .iter()
            .enumerate()
            .map(|(j, &(c, k))| (probe(c, k), task.is_some_and(|t| t.is_angle(j))))
            .collect();
        let resolve = |role| -> Result<Option<Vec<Probe>>, String> {
            Ok(role_variables(loop_, role, components)?
                .map(|v| v.iter().map(|&(c, k)| probe(c, k)).collect()))
        };
        let state = match (resolve(Role::DriveIntegral)?, resolve(Role::VelocityError)?) {
            (Some(xi), Some(v)) => Some((xi, v)),
            _ => None,
        };
        let has_angles = error.iter().any(|&(_, angle)| angle);
        let torque = resolve(Role::JointTorque)?;
        Ok(Some(Tracking {
            torque_peak: torque.as_ref().map(|t| vec![0.0; t.len()]),
            torque,
            z: state.as_ref().map(|_| Extremes::default()),
            state,
            error,
            settled_after: settle.unwrap_or(start + 0.75 * (stop - start)),
            guarantee,
            position: Extremes::default(),
            orientation: has_angles.then(Extremes::default),
            z_after_settling: None,
            start,
        }))
    }

    pub fn observe(&mut self, t: f64, exchange: &Exchange) {
        let settled = t >= self.settled_after;
        let (mut position, mut orientation) = (0.0, 0.0);
        for &(probe, angle) in &self.error {
            let e = probe.read(exchange);
            if angle {
                orientation += e * e;
            } else {
                position += e * e;
            }
        }
        self.position.add(position.sqrt(), settled);
        if let (Some(torque), Some(peak)) = (&self.torque, &mut self.torque_peak) {
            for (p, probe) in peak.iter_mut().zip(torque) {
                *p = p.max(probe.read(exchange).abs());
            }
        }
        if let Some(o) = &mut self.orientation {
            o.add(orientation.sqrt(), settled);
        }
        if let (Some((xi, v)), Some(z)) = (&self.state, &mut self.z) {
            let squares: f64 = xi.iter().chain(v).map(|p| p.read(exchange).powi(2)).sum();
            let norm = (position + orientation + squares).sqrt();
            z.add(norm, settled);
            if let Some(g) = &self.guarantee
                && t >= self.start + g.settling_time_sublevel
            {
                self.z_after_settling = Some(self.z_after_settling.unwrap_or(0.0).max(norm));
            }
        }
    }
}
