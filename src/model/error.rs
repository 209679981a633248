use super::close_names::did_you_mean;
use super::input_limits::{MAX_NAME_BYTES, MAX_URDF_BYTES, PhysicalRange};
use crate::decompositions::NotConverged;
use std::path::PathBuf;
use thiserror::Error;

/// What is wrong with a robot description, naming the element at fault.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ModelError {
    #[error("malformed URDF: {0}")]
    Malformed(String),
    #[error("link '{0}' is declared twice")]
    DuplicateLink(String),
    #[error("joint '{0}' is declared twice")]
    DuplicateJoint(String),
    #[error("joint '{joint}' refers to link '{link}', which is not declared")]
    UnknownLink { joint: String, link: String },
    #[error("link '{link}' is the child of two joints, '{first}' and '{second}'; a URDF is a tree")]
    TwoParents {
        link: String,
        first: String,
        second: String,
    },
    #[error("the URDF needs exactly one root link (a link that is no joint's child); found {}", list(.0))]
    RootCount(Vec<String>),
    #[error("links {} are not connected to root link '{root}': the joints form a cycle", list(.links))]
    Cycle { root: String, links: Vec<String> },
    #[error("tip link '{tip}' does not exist{}; leaf links are: {}", did_you_mean(.close), list(.leaves))]
    UnknownTip {
        tip: String,
        /// Links of the tree whose names are close to `tip`.
        close: Vec<String>,
        leaves: Vec<String>,
    },
    #[error("the tree has several leaves; choose the tip with --tip, one of: {}", list(.0))]
    AmbiguousTip(Vec<String>),
    #[error(
        "joint '{joint}' on the chain is {kind}; only revolute, continuous, prismatic and fixed joints can be on the chain"
    )]
    UnsupportedJoint { joint: String, kind: String },
    #[error(
        "joint '{joint}' on the chain mimics joint '{mimics}'; mimic joints are not supported on the chain"
    )]
    MimicJoint { joint: String, mimics: String },
    #[error(
        "the chain to tip link '{tip}' has {joints} moving joints; robofmu handles chains of at most {max} (its matrices are n x n)"
    )]
    ChainTooLong { tip: String, joints: usize, max: usize },
    #[error("there is no moving joint between root link '{root}' and tip link '{tip}'")]
    NoMovingJoint { root: String, tip: String },
    #[error("link '{link}' has negative mass {mass} kg; a mass must be >= 0")]
    NegativeMass { link: String, mass: f64 },
    #[error(
        "link '{link}' has an inertia that is not positive semi-definite (principal moments {moments:?}); every principal moment must be >= 0"
    )]
    InertiaNotPositive { link: String, moments: [f64; 3] },
    #[error(
        "link '{link}' has principal moments {moments:?} that violate the triangle inequality (each must be <= the sum of the other two)"
    )]
    InertiaTriangle { link: String, moments: [f64; 3] },
    #[error("link '{link}' has an inertia whose principal moments could not be computed: {error}")]
    InertiaNotConverged { link: String, error: NotConverged },
    #[error("{element} = {value:e} is outside the physical range robofmu accepts, {range}")]
    OutOfRange {
        element: String,
        value: f64,
        range: PhysicalRange,
    },
    #[error("the {what} '{start}...' is {bytes} bytes long; a name may have at most {max} bytes", max = MAX_NAME_BYTES)]
    NameTooLong {
        what: String,
        start: String,
        bytes: usize,
    },
    #[error("the URDF is {bytes} bytes long; robofmu reads URDFs of at most {max} bytes", max = MAX_URDF_BYTES)]
    UrdfTooLarge { bytes: usize },
    #[error("{element} holds {value}; it must be a finite number")]
    NotFinite { element: String, value: f64 },
    #[error("joint '{0}' has a zero-length axis; give a non-zero <axis xyz>")]
    ZeroAxis(String),
    #[error(
        "joint '{0}' moves no mass or inertia at all, so the mass matrix is singular; give the links it moves an <inertial>"
    )]
    MasslessJoint(String),
    #[error(
        "the mass matrix is singular at q = 0: joint '{0}' moves no inertia about its axis; give the links it moves an <inertial>"
    )]
    SingularMassMatrix(String),
    #[error(
        "the mass matrix at q = 0 overflows at joint '{0}': the masses or inertias of the links it moves are too large for floating point"
    )]
    MassMatrixNotFinite(String),
    #[error("{input} has {len} entries; the robot has {required} joints")]
    SizeMismatch {
        input: &'static str,
        len: usize,
        required: usize,
    },
}

fn list(names: &[String]) -> String {
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

/// A robot description file that could not be loaded.
#[derive(Debug, Error)]
pub enum LoadError {
    #[error(transparent)]
    Read(#[from] crate::bounded_file::FileError),
    #[error("{path}: {source}")]
    Model { path: PathBuf, source: ModelError },
    #[error("drive file {path}: {source}")]
    Drives {
        path: PathBuf,
        source: super::DriveFileError,
    },
}
