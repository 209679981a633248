use super::{Log, Unit};
use crate::contract::signals::{
    DAMPING, NEAR_SINGULARITY, NULL_SPACE_GAIN, Q, REST_POSITION, TASK_GAIN, VD, X, X_ERR, XD, XD_DOT,
};
use crate::contract::{LoopParameters, TableBuilder, Values, VariableTable};
use crate::kinematics::{TaskKinematics, TaskSpace, wrap_angle};
use crate::model::{JointKind, Robot};
use crate::workspace::Workspace;
use nalgebra::{Cholesky, DMatrix, DVector, Matrix6, U6, Vector6};
use std::ops::Range;

/// Below this ratio det(J J^T) / prod(diag(J J^T)) (1 for orthogonal rows) the arm
/// is treated as singular and the pseudoinverse is damped.
const SINGULAR_RATIO: f64 = 1e-10;
/// Damping used near a singularity, relative to the mean of diag(J J^T).
const SINGULAR_DAMPING: f64 = 1e-4;

/// The resolved motion rate controller (the paper's eq. 15) with a null-space term:
/// vd = J(q)^+ (xd_dot + K x~) + (I - J^+ J) k0 (q_rest - q), x~ = xd - x, with J the
/// analytic task Jacobian and J^+ = J^T (J J^T + damping^2 I)^-1 (damping = 0: the
/// exact right pseudoinverse). The null-space term moves a redundant arm (n > m)
/// towards q_rest without moving the task (J (I - J^+ J) = 0), which stops the drift
/// the pseudoinverse alone leaves; it is computed as p + J^+ (command - J p) with
/// p = k0 (q_rest - q), one solve. Near a kinematic or roll-pitch-yaw singularity the
/// inverse is damped, so vd stays bounded, and says so once.
pub struct Rmrc {
    table: VariableTable,
    robot: Robot,
    ws: Workspace,
    task: TaskKinematics,
    /// p = k0 (q_rest - q).
    rest_motion: DVector<f64>,
    linearization: Linearization,
    q: Range<usize>,
    xd: Range<usize>,
    xd_dot: Range<usize>,
    vd: Range<usize>,
    x: Range<usize>,
    x_err: Range<usize>,
    gain: Range<usize>,
    null_space_gain: usize,
    q_rest: Range<usize>,
    damping: usize,
    singular: usize,
}

impl Rmrc {
    pub fn new(robot: Robot, space: TaskSpace, defaults: &LoopParameters) -> Self {
        let n = robot.dof();
        let mut t = TableBuilder::new(Some(&robot), Some(space));
        // Inputs start where the loop starts, so that the first outputs are those of t0.
        let q = t.reals(&Q.input(), |i| defaults.q0[i]);
        let xd = t.reals(&XD.input(), |j| defaults.trajectory.x0[j]);
        let xd_dot = t.zeros(&XD_DOT.input());
        let vd = t.zeros(&VD);
        let x = t.zeros(&X);
        let x_err = t.zeros(&X_ERR);
        let gain = t.reals(&TASK_GAIN, |j| defaults.task_gain[j]);
        let null_space_gain = t.real(&NULL_SPACE_GAIN, defaults.null_space_gain);
        let q_rest = t.reals(&REST_POSITION, |i| defaults.q_rest[i]);
        let damping = t.real(&DAMPING, 0.0);
        let singular = t.boolean(&NEAR_SINGULARITY, false);
        t.depends(&vd, &[&q, &xd, &xd_dot]);
        t.depends(&x, &[&q]);
        t.depends(&x_err, &[&q, &xd]);
        let table = t.finish();
        let ws = Workspace::new(&robot);
        let task = TaskKinematics::new(space, &robot);
        Rmrc {
            table,
            rest_motion: DVector::zeros(n),
            linearization: Linearization::new(n),
            robot,
            ws,
            task,
            q,
            xd,
            xd_dot,
            vd,
            x,
            x_err,
            gain,
            null_space_gain,
            q_rest,
            damping,
            singular,
        }
    }

    /// Evaluates x(q) and J(q) into `self.task` and factors J J^T + damping^2 I.
    fn linearize(&mut self, q: &[f64], damping: f64) {
        let rpy = self.task.compute_at_rest(&self.robot, &mut self.ws, q);
        if rpy.is_err() {
            // Angular velocity in place of the undefined roll-pitch-yaw rates.
            self.task
                .jacobian
                .rows_mut(3, 3)
                .copy_from(&self.ws.jacobian.fixed_rows::<3>(3));
        }
        self.linearization
            .factor(&self.task.jacobian, q, damping, rpy.is_err());
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Singularity {
    RollPitchYaw,
    Kinematic,
}

/// What the law derives from q and the damping alone, kept while neither changes (a
/// master that sets xd and xd_dot only costs no kinematics): the factors of
/// A = J J^T + damping^2 I, A padded to 6 x 6 with the identity beyond the task's m rows.
struct Linearization {
    /// The columns of J, padded with zeros to 6 rows.
    columns: Vec<Vector6<f64>>,
    /// The q and damping the factors belong to; NaN, which no input can be, before the first.
    q: Vec<f64>,
    damping: f64,
    /// None when even the damped A was not positive definite: vd is then p.
    factors: Option<Cholesky<f64, U6>>,
    singularity: Option<Singularity>,
}

impl Linearization {
    fn new(n: usize) -> Self {
        Linearization {
            columns: vec![Vector6::zeros(); n],
            q: vec![f64::NAN; n],
            damping: f64::NAN,
            factors: None,
            singularity: None,
        }
    }

    /// Bit for bit, as the kinematics tell -0 from +0.
    fn holds_at(&self, q: &[f64], damping: f64) -> bool {
        self.damping.to_bits() == damping.to_bits()
            && self.q.iter().zip(q).all(|(a, b)| a.to_bits() == b.to_bits())
    }

    /// Factors A for the m x n task Jacobian `jacobian` at q. If det(A) < SINGULAR_RATIO
    /// prod(diag(A)) without damping, or A is not positive definite, A is damped by
    /// SINGULAR_DAMPING mean(diag(J J^T)).
    fn factor(&mut self, jacobian: &DMatrix<f64>, q: &[f64], damping: f64, rpy_singular: bool) {
        let m = jacobian.nrows();
        // The sum of the columns' outer products, J being stored by columns.
        let mut a = Matrix6::zeros();
        for (padded, column) in self.columns.iter_mut().zip(jacobian.column_iter()) {
            // Built in registers: reloading a column just stored entry by entry would
            // stall on store forwarding.
            let column = Vector6::from_fn(|r, _| if r < m { column[r] } else { 0.0 });
            a.ger(1.0, &column, &column, 1.0);
            *padded = column;
        }
        for r in m..6 {
            a[(r, r)] = 1.0;
        }
        let diagonal_product: f64 = (0..m).map(|r| a[(r, r)]).product();
        let mean_diagonal = (0..m).map(|r| a[(r, r)]).sum::<f64>() / m as f64;
        let damping2 = damping * damping;
        for r in 0..m {
            a[(r, r)] += damping2;
        }
        // det(A) is the square of the product of the Cholesky diagonal.
        let well_conditioned = |c: &Cholesky<f64, U6>| {
            let det: f64 = c.l_dirty().diagonal().iter().map(|d| d * d).product();
            det > SINGULAR_RATIO * diagonal_product
        };
        self.factors = a.cholesky();
        let kinematic = !matches!(&self.factors, Some(c) if damping2 > 0.0 || well_conditioned(c));
        if kinematic {
            for r in 0..m {
                a[(r, r)] += SINGULAR_DAMPING * mean_diagonal.max(f64::MIN_POSITIVE);
            }
            self.factors = a.cholesky();
        }
        self.singularity = if rpy_singular {
            Some(Singularity::RollPitchYaw)
        } else {
            kinematic.then_some(Singularity::Kinematic)
        };
        self.q.copy_from_slice(q);
        self.damping = damping;
    }

    /// y = A^-1 b (0 without factors).
    fn solve(&self, b: &Vector6<f64>) -> Vector6<f64> {
        self.factors.as_ref().map_or(Vector6::zeros(), |c| c.solve(b))
    }
}

impl Unit for Rmrc {
    fn table(&self) -> &VariableTable {
        &self.table
    }

    fn check_parameters(&self, v: &Values) -> Result<(), String> {
        for (j, vr) in self.gain.clone().enumerate() {
            if v.reals[vr] <= 0.0 {
                return Err(format!("K[{}] = {} must be > 0", j + 1, v.reals[vr]));
            }
        }
        let damping = v.reals[self.damping];
        if damping.is_nan() || damping < 0.0 {
            return Err(format!("damping = {damping} must be >= 0"));
        }
        let k0 = v.reals[self.null_space_gain];
        if !(k0.is_finite() && k0 >= 0.0) {
            return Err(format!("k0 = {k0} must be finite and >= 0"));
        }
        Ok(())
    }

    fn initialize(&mut self, values: &mut Values, time: f64, log: &mut dyn Log) -> Result<(), String> {
        self.update_outputs(values, time, log);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _time: f64, log: &mut dyn Log) {
        let m = self.task.space.dim();
        let damping = v.reals[self.damping];
        if !self.linearization.holds_at(&v.reals[self.q.clone()], damping) {
            self.linearize(&v.reals[self.q.clone()], damping);
        }
        let mut command = Vector6::zeros();
        for j in 0..m {
            let x = self.task.x[j];
            let mut error = v.reals[self.xd.start + j] - x;
            if self.task.space.is_angle(j) {
                error = wrap_angle(error);
            }
            v.reals[self.x.start + j] = x;
            v.reals[self.x_err.start + j] = error;
            command[j] = v.reals[self.xd_dot.start + j] + v.reals[self.gain.start + j] * error;
        }
        // p = k0 (q_rest - q), and command - J p, so that vd = p + J^+ (command - J p).
        let k0 = v.reals[self.null_space_gain];
        let columns = &self.linearization.columns;
        for ((i, joint), column) in self.robot.joints.iter().enumerate().zip(columns) {
            let mut offset = v.reals[self.q_rest.start + i] - v.reals[self.q.start + i];
            if joint.kind == JointKind::Continuous {
                offset = wrap_angle(offset);
            }
            self.rest_motion[i] = k0 * offset;
            command -= column * self.rest_motion[i];
        }
        let y = self.linearization.solve(&command);
        for (i, column) in columns.iter().enumerate() {
            v.reals[self.vd.start + i] = self.rest_motion[i] + column.dot(&y);
        }
        let singular = self.linearization.singularity;
        if singular.is_some() && !v.booleans[self.singular] {
            log.warning(format_args!(
                "near a {} singularity at q = {:?}: vd uses a damped inverse and stays bounded",
                match singular {
                    Some(Singularity::RollPitchYaw) => "roll-pitch-yaw",
                    _ => "kinematic",
                },
                &v.reals[self.q.clone()]
            ));
        }
        v.booleans[self.singular] = singular.is_some();
    }

    /// The law has no state and does not depend on time: the outputs the FMI layer
    /// brought up to date before the step still hold after it.
    fn do_step(
        &mut self,
        _values: &mut Values,
        _time: f64,
        _h: f64,
        _log: &mut dyn Log,
    ) -> Result<(), String> {
        Ok(())
    }
}
