//! Preallocated buffers for every algorithm (Pinocchio's Data): built once from a
//! [`Robot`], after which no algorithm allocates.

use crate::model::Robot;
use crate::spatial::{Force, Inertia, Motion, Transform};
use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, Vector6};

/// Per-joint quantities are in the root link frame ("world"), about its origin.
#[derive(Clone, Debug)]
pub struct Workspace {
    /// Joint frames in the world frame.
    pub placements: Vec<Transform>,
    /// The tip link frame in the world frame.
    pub tip_placement: Transform,
    /// Joint motion subspaces S_i.
    pub axes: Vec<Motion>,
    /// Their time derivatives v_i x S_i.
    pub axis_rates: Vec<Motion>,
    /// Body inertias.
    pub inertias: Vec<Inertia>,
    pub velocities: Vec<Motion>,
    pub forces: Vec<Force>,
    pub composites: Vec<Inertia>,
    /// CRBA's columns F_i = I^c_i S_i, in the frame its backward pass has reached.
    pub(crate) composite_forces: Vec<Force>,
    pub(crate) articulated: Vec<Matrix6<f64>>,
    pub(crate) bias_forces: Vec<Vector6<f64>>,
    pub(crate) axis_inertias: Vec<f64>,
    /// ABA's U_i / D_i and u_i / D_i.
    pub(crate) scaled_axes: Vec<Vector6<f64>>,
    pub(crate) scaled_torques: Vec<f64>,
    /// Output of [`crate::dynamics::rnea`].
    pub tau: DVector<f64>,
    /// Output of [`crate::dynamics::aba`].
    pub qdd: DVector<f64>,
    /// Output of [`crate::dynamics::crba`] (full, symmetric).
    pub mass_matrix: DMatrix<f64>,
    /// Output of [`crate::dynamics::coriolis_matrix`].
    pub coriolis: DMatrix<f64>,
    /// Output of [`crate::dynamics::gravity`].
    pub gravity: DVector<f64>,
    /// Output of [`crate::kinematics::jacobian`].
    pub jacobian: Matrix6xX<f64>,
}

impl Workspace {
    /// The pivots D_i of the last [`crate::dynamics::aba`]: S_i . I^A_i S_i plus the armature.
    pub fn articulated_pivots(&self) -> &[f64] {
        &self.axis_inertias
    }

    pub fn new(robot: &Robot) -> Self {
        let n = robot.dof();
        Workspace {
            mass_matrix: DMatrix::zeros(n, n),
            coriolis: DMatrix::zeros(n, n),
            ..Workspace::for_recursions(robot)
        }
    }

    /// The buffers of the recursive algorithms only (kinematics, RNEA, ABA, gravity),
    /// without the n x n matrices of CRBA and the Coriolis matrix: memory O(n), for
    /// checks of long chains.
    pub fn for_recursions(robot: &Robot) -> Self {
        let n = robot.dof();
        Workspace {
            placements: vec![Transform::IDENTITY; n],
            tip_placement: Transform::IDENTITY,
            axes: vec![Motion::ZERO; n],
            axis_rates: vec![Motion::ZERO; n],
            inertias: vec![Inertia::ZERO; n],
            velocities: vec![Motion::ZERO; n],
            forces: vec![Force::ZERO; n],
            composites: vec![Inertia::ZERO; n],
            composite_forces: vec![Force::ZERO; n],
            articulated: vec![Matrix6::zeros(); n],
            bias_forces: vec![Vector6::zeros(); n],
            axis_inertias: vec![0.0; n],
            scaled_axes: vec![Vector6::zeros(); n],
            scaled_torques: vec![0.0; n],
            tau: DVector::zeros(n),
            qdd: DVector::zeros(n),
            mass_matrix: DMatrix::zeros(0, 0),
            coriolis: DMatrix::zeros(0, 0),
            gravity: DVector::zeros(n),
            jacobian: Matrix6xX::zeros(n),
        }
    }
}
