//! The robot as the algorithms may use it: the URDF read by [`crate::model`], then the
//! check that needs the dynamics, a mass matrix that is positive definite.

use super::aba;
use crate::bounded_file::read_text;
use crate::model::input_limits::{MAX_INPUT_FILE_BYTES, MAX_URDF_BYTES};
use crate::model::{LoadError, ModelError, Robot, drive_file_beside};
use crate::workspace::Workspace;
use std::path::Path;

impl Robot {
    /// Loads the chain from the root link to `tip` (default: the only leaf).
    /// Mesh references are never opened.
    pub fn from_urdf_file(path: impl AsRef<Path>, tip: Option<&str>) -> Result<Robot, LoadError> {
        let path = path.as_ref();
        let text = read_text(path, MAX_URDF_BYTES)?;
        Robot::from_urdf_str(&text, tip).map_err(|source| LoadError::Model {
            path: path.to_owned(),
            source,
        })
    }

    /// Loads the chain as [`Robot::from_urdf_file`] does, with the drive trains of the
    /// drive file beside the URDF (`<stem>.drives.toml`) when there is one.
    pub fn load(path: impl AsRef<Path>, tip: Option<&str>) -> Result<Robot, LoadError> {
        let path = path.as_ref();
        let mut robot = Robot::from_urdf_file(path, tip)?;
        let drives = drive_file_beside(path);
        if drives.exists() {
            let text = read_text(&drives, MAX_INPUT_FILE_BYTES)?;
            robot
                .apply_drive_file(&text)
                .map_err(|source| LoadError::Drives { path: drives, source })?;
        }
        Ok(robot)
    }

    /// The chain of the URDF `text` ([`Robot::read_urdf_str`]), with a positive definite
    /// mass matrix.
    pub fn from_urdf_str(text: &str, tip: Option<&str>) -> Result<Robot, ModelError> {
        let robot = Robot::read_urdf_str(text, tip)?;
        check_mass_matrix(&robot)?;
        Ok(robot)
    }
}

/// The mass matrix must be positive definite at q = 0. It is iff every pivot
/// D_i = S_i . I^A_i S_i of the articulated-body algorithm is > 0 (they are the pivots
/// of a factorization of M, tip first), which takes O(n); the joint whose pivot
/// vanishes moves no inertia about its axis that its outer joints could not take up.
fn check_mass_matrix(robot: &Robot) -> Result<(), ModelError> {
    let n = robot.dof();
    let mut ws = Workspace::for_recursions(robot);
    let zeros = vec![0.0; n];
    aba(robot, &mut ws, &zeros, &zeros, &zeros);
    let pivots = ws.articulated_pivots();
    // From the tip, where the recursion starts: a zero pivot poisons those inside it.
    // Each is judged against the largest outside it.
    let mut scale = 0.0f64;
    for i in (0..n).rev() {
        let d = pivots[i];
        let name = || robot.joints[i].name.clone();
        // Beyond 1e100 the products in the dynamics overflow long before any motion.
        if !d.is_finite() || d > 1e100 {
            return Err(ModelError::MassMatrixNotFinite(name()));
        }
        scale = scale.max(d);
        if d <= 1e-12 * scale {
            return Err(ModelError::SingularMassMatrix(name()));
        }
    }
    Ok(())
}
