//! URDF -> [`Robot`]: the chain from the root link to the tip link, fixed joints
//! merged, off-chain movable joints locked at 0 and their subtrees carried as payload of
//! the chain joint above them; what stays with the base enters no dynamics.

use super::close_names::close_names;
use super::inertial_check::{check_inertial, check_origin};
use super::input_limits::{AXIS, DAMPING, EFFORT, FRICTION, JOINT_POSITION, JOINT_VELOCITY, check_range};
use super::transmissions::mechanical_reductions;
use super::urdf_elements::UrdfElements;
use super::{
    DEFAULT_GRAVITY, Joint, JointKind, JointLimits, LinkFrame, ModelError, ModelWarning, Robot, UrdfDrive,
};
use crate::spatial::{Inertia, Transform};
use nalgebra::{Matrix3, Rotation3, Vector3};
use std::collections::HashMap;
use urdf_rs::JointType;

impl Robot {
    /// Reads the chain from the root link to `tip` (default: the only leaf) with the
    /// checks the URDF alone allows; [`Robot::from_urdf_str`] adds those that need the
    /// dynamics. Mesh references are never opened.
    pub fn read_urdf_str(text: &str, tip: Option<&str>) -> Result<Robot, ModelError> {
        let elements = UrdfElements::split(text)?;
        let urdf = elements.read()?;
        let reductions = mechanical_reductions(&elements.wrap(&elements.transmissions))?;
        build(&urdf, &reductions, tip)
    }
}

/// The longest chain handled: its mass matrix and Coriolis matrix are n x n (8 MB each
/// at n = 1000).
pub const MAX_CHAIN_JOINTS: usize = 1000;

fn build(
    urdf: &urdf_rs::Robot,
    reductions: &HashMap<String, f64>,
    tip: Option<&str>,
) -> Result<Robot, ModelError> {
    let tree = Tree::new(urdf)?;
    for joint in &urdf.joints {
        check_joint_numbers(joint)?;
    }
    let tip = tree.tip(urdf, tip)?;
    let chain = tree.path_from_root(tip);

    // Index in the chain of each moving chain joint.
    let mut chain_index = HashMap::new();
    for &j in &chain {
        let joint = &urdf.joints[j];
        if joint.joint_type == JointType::Fixed {
            continue;
        }
        if !matches!(
            joint.joint_type,
            JointType::Revolute | JointType::Continuous | JointType::Prismatic
        ) {
            return Err(ModelError::UnsupportedJoint {
                joint: joint.name.clone(),
                kind: format!("{:?}", joint.joint_type).to_lowercase(),
            });
        }
        if let Some(mimic) = &joint.mimic {
            return Err(ModelError::MimicJoint {
                joint: joint.name.clone(),
                mimics: mimic.joint.clone(),
            });
        }
        chain_index.insert(j, chain_index.len());
    }
    if chain_index.len() > MAX_CHAIN_JOINTS {
        return Err(ModelError::ChainTooLong {
            tip: urdf.links[tip].name.clone(),
            joints: chain_index.len(),
            max: MAX_CHAIN_JOINTS,
        });
    }
    if chain_index.is_empty() {
        return Err(ModelError::NoMovingJoint {
            root: urdf.links[tree.root].name.clone(),
            tip: urdf.links[tip].name.clone(),
        });
    }

    // Walk the tree from the root: every link lands on the body of the last
    // moving chain joint above it, at a fixed placement in that joint's frame.
    let mut frames: Vec<Option<(Option<usize>, Transform)>> = vec![None; urdf.links.len()];
    frames[tree.root] = Some((None, Transform::IDENTITY));
    let mut joints: Vec<Option<Joint>> = vec![None; chain_index.len()];
    let mut locked = Vec::new();
    let mut stack = vec![tree.root];
    while let Some(parent) = stack.pop() {
        let (body, placement) = frames[parent].expect("parents are placed first");
        for &j in &tree.children[parent] {
            let joint = &urdf.joints[j];
            let child = tree.link_index[joint.child.link.as_str()];
            let origin = Transform::from_xyz_rpy(joint.origin.xyz.0, joint.origin.rpy.0);
            frames[child] = Some(match chain_index.get(&j) {
                Some(&k) => {
                    joints[k] = Some(chain_joint(
                        joint,
                        reductions.get(&joint.name),
                        placement * origin,
                    ));
                    (Some(k), Transform::IDENTITY)
                }
                None => {
                    if joint.joint_type != JointType::Fixed {
                        locked.push(j);
                    }
                    (body, placement * origin)
                }
            });
            stack.push(child);
        }
    }

    // Only the links a moving chain joint carries enter the dynamics; those that stay with
    // the base are not refused for their inertial, only named.
    let mut bodies = vec![Inertia::ZERO; chain_index.len()];
    let mut links = Vec::with_capacity(urdf.links.len());
    let mut warnings = Vec::new();
    for (l, link) in urdf.links.iter().enumerate() {
        let (body, placement) = frames[l].expect("every link is reachable from the root");
        match body {
            Some(b) => {
                let (tensor, mended) = check_inertial(&link.name, &link.inertial)?;
                warnings.extend(mended);
                bodies[b] += link_inertia(&link.inertial, &tensor).transformed(&placement);
            }
            None => {
                if let Err(reason) = check_inertial(&link.name, &link.inertial) {
                    warnings.push(ModelWarning::InertialIgnored {
                        link: link.name.clone(),
                        reason,
                    });
                }
            }
        }
        links.push(LinkFrame {
            name: link.name.clone(),
            joint: body,
            placement,
        });
    }
    locked.sort_unstable();

    let joints: Vec<Joint> = joints
        .into_iter()
        .map(|j| j.expect("every chain joint is visited"))
        .collect();
    // What each joint carries, summed from the tip in one pass.
    let mut carried = Inertia::ZERO;
    for k in (0..joints.len()).rev() {
        carried += bodies[k];
        if carried.mass == 0.0 && carried.rotational == Matrix3::zeros() {
            return Err(ModelError::MasslessJoint(joints[k].name.clone()));
        }
    }
    Ok(Robot {
        name: urdf.name.clone(),
        root_link: urdf.links[tree.root].name.clone(),
        tip_link: urdf.links[tip].name.clone(),
        tip_placement: links[tip].placement,
        joints,
        bodies,
        links,
        locked_joints: locked.into_iter().map(|j| urdf.joints[j].name.clone()).collect(),
        gravity: DEFAULT_GRAVITY,
        warnings,
    })
}

fn chain_joint(joint: &urdf_rs::Joint, reduction: Option<&f64>, placement: Transform) -> Joint {
    let kind = match joint.joint_type {
        JointType::Prismatic => JointKind::Prismatic,
        JointType::Continuous => JointKind::Continuous,
        _ => JointKind::Revolute,
    };
    let limits = JointLimits {
        lower: joint.limit.lower,
        upper: joint.limit.upper,
        effort: joint.limit.effort,
        velocity: joint.limit.velocity,
    };
    let effort = joint.limit.effort;
    let urdf_drive = UrdfDrive {
        damping: joint.dynamics.as_ref().map(|d| d.damping),
        friction: joint.dynamics.as_ref().map(|d| d.friction),
        reduction: reduction.copied(),
        effort: (effort.is_finite() && effort > 0.0).then_some(effort),
    };
    let axis = Vector3::from(joint.axis.xyz.0).normalize();
    Joint::new(joint.name.clone(), kind, axis, placement, limits, urdf_drive)
}

/// The spatial inertia of a link's `<inertial>` with the rotational inertia `tensor` (the
/// URDF's, checked and perhaps mended), in the link frame.
fn link_inertia(inertial: &urdf_rs::Inertial, tensor: &Matrix3<f64>) -> Inertia {
    let [r, p, y] = inertial.origin.rpy.0;
    let rotation = Rotation3::from_euler_angles(r, p, y).into_inner();
    Inertia::from_com(
        inertial.mass.value,
        Vector3::from(inertial.origin.xyz.0),
        rotation * tensor * rotation.transpose(),
    )
}

fn check_joint_numbers(joint: &urdf_rs::Joint) -> Result<(), ModelError> {
    let name = &joint.name;
    check_origin(|| format!("joint '{name}' origin"), &joint.origin)?;
    if joint.joint_type == JointType::Fixed {
        return Ok(());
    }
    for (k, value) in joint.axis.xyz.0.iter().enumerate() {
        check_range(
            || format!("joint '{name}' axis {}", ["x", "y", "z"][k]),
            *value,
            AXIS,
            false,
        )?;
    }
    if Vector3::from(joint.axis.xyz.0).norm() == 0.0 {
        return Err(ModelError::ZeroAxis(name.clone()));
    }
    let limit = &joint.limit;
    for (what, value, range) in [
        ("lower", limit.lower, JOINT_POSITION),
        ("upper", limit.upper, JOINT_POSITION),
        ("effort", limit.effort, EFFORT),
        ("velocity", limit.velocity, JOINT_VELOCITY),
    ] {
        // URDF 1.2 writes an absent limit as infinity.
        check_range(|| format!("joint '{name}' limit {what}"), value, range, true)?;
    }
    if let Some(dynamics) = &joint.dynamics {
        for (what, value, range) in [
            ("damping", dynamics.damping, DAMPING),
            ("friction", dynamics.friction, FRICTION),
        ] {
            let element = || format!("joint '{name}' <dynamics {what}> (it must be finite and >= 0)");
            if value < 0.0 {
                return Err(ModelError::NotFinite {
                    element: element(),
                    value,
                });
            }
            check_range(element, value, range, false)?;
        }
    }
    Ok(())
}

/// The link tree: children per link, the root, and name lookup.
struct Tree<'a> {
    link_index: HashMap<&'a str, usize>,
    /// Joints whose parent is this link, in document order.
    children: Vec<Vec<usize>>,
    /// The joint whose child is this link.
    parent_joint: Vec<Option<usize>>,
    /// The parent link of each joint.
    joint_parent: Vec<usize>,
    root: usize,
}

impl<'a> Tree<'a> {
    fn new(urdf: &'a urdf_rs::Robot) -> Result<Self, ModelError> {
        let mut link_index = HashMap::new();
        for (l, link) in urdf.links.iter().enumerate() {
            if link_index.insert(link.name.as_str(), l).is_some() {
                return Err(ModelError::DuplicateLink(link.name.clone()));
            }
        }
        let mut joint_names = HashMap::new();
        let mut children = vec![Vec::new(); urdf.links.len()];
        let mut parent_joint: Vec<Option<usize>> = vec![None; urdf.links.len()];
        let mut joint_parent = Vec::with_capacity(urdf.joints.len());
        for (j, joint) in urdf.joints.iter().enumerate() {
            if joint_names.insert(joint.name.as_str(), j).is_some() {
                return Err(ModelError::DuplicateJoint(joint.name.clone()));
            }
            let lookup = |link: &str| {
                link_index
                    .get(link)
                    .copied()
                    .ok_or_else(|| ModelError::UnknownLink {
                        joint: joint.name.clone(),
                        link: link.into(),
                    })
            };
            let parent = lookup(&joint.parent.link)?;
            let child = lookup(&joint.child.link)?;
            if let Some(first) = parent_joint[child] {
                return Err(ModelError::TwoParents {
                    link: joint.child.link.clone(),
                    first: urdf.joints[first].name.clone(),
                    second: joint.name.clone(),
                });
            }
            parent_joint[child] = Some(j);
            children[parent].push(j);
            joint_parent.push(parent);
        }
        let roots: Vec<usize> = (0..urdf.links.len())
            .filter(|&l| parent_joint[l].is_none())
            .collect();
        let names = |ls: &[usize]| ls.iter().map(|&l| urdf.links[l].name.clone()).collect();
        let [root] = roots[..] else {
            return Err(ModelError::RootCount(names(&roots)));
        };
        // One root and one parent per other link: only a cycle leaves links unreachable.
        {
            let mut seen = vec![false; urdf.links.len()];
            let mut stack = vec![root];
            while let Some(l) = stack.pop() {
                seen[l] = true;
                stack.extend(
                    children[l]
                        .iter()
                        .map(|&j| link_index[urdf.joints[j].child.link.as_str()]),
                );
            }
            let cut_off: Vec<usize> = (0..urdf.links.len()).filter(|&l| !seen[l]).collect();
            if !cut_off.is_empty() {
                return Err(ModelError::Cycle {
                    root: urdf.links[root].name.clone(),
                    links: names(&cut_off),
                });
            }
        }
        Ok(Tree {
            link_index,
            children,
            parent_joint,
            joint_parent,
            root,
        })
    }

    fn leaves(&self, urdf: &urdf_rs::Robot) -> Vec<String> {
        (0..self.children.len())
            .filter(|&l| self.children[l].is_empty())
            .map(|l| urdf.links[l].name.clone())
            .collect()
    }

    fn tip(&self, urdf: &urdf_rs::Robot, tip: Option<&str>) -> Result<usize, ModelError> {
        match tip {
            Some(name) => self
                .link_index
                .get(name)
                .copied()
                .ok_or_else(|| ModelError::UnknownTip {
                    tip: name.into(),
                    close: close_names(name, urdf.links.iter().map(|l| l.name.as_str())),
                    leaves: self.leaves(urdf),
                }),
            None => {
                let leaves: Vec<usize> = (0..self.children.len())
                    .filter(|&l| self.children[l].is_empty())
                    .collect();
                match leaves[..] {
                    [leaf] => Ok(leaf),
                    _ => Err(ModelError::AmbiguousTip(self.leaves(urdf))),
                }
            }
        }
    }

    /// The joints from the root link down to `link`, in order.
    fn path_from_root(&self, link: usize) -> Vec<usize> {
        let mut path = Vec::new();
        let mut l = link;
        while let Some(j) = self.parent_joint[l] {
            path.push(j);
            l = self.joint_parent[j];
        }
        path.reverse();
        path
    }
}
