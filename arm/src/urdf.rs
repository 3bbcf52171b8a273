//! A serial [`Chain`] from a URDF description (parsed by `urdf-rs`).

use crate::model::Chain;
use crate::spatial::{inertia, inertia_back, rpy, Matrix6, Transform};
use nalgebra::{Matrix3, Vector3};
use std::fmt;

/// Why a URDF does not give the chain asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfError(pub String);

impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "URDF: {}", self.0)
    }
}

impl std::error::Error for UrdfError {}

fn pose(o: &urdf_rs::Pose) -> Transform {
    Transform::to_frame(rpy(o.rpy[0], o.rpy[1], o.rpy[2]), Vector3::from(o.xyz.0))
}

fn link_inertia(link: &urdf_rs::Link) -> Matrix6 {
    let i = &link.inertial;
    let r = rpy(i.origin.rpy[0], i.origin.rpy[1], i.origin.rpy[2]);
    let t = &i.inertia;
    let about_com = Matrix3::new(
        t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz,
    );
    inertia(
        i.mass.value,
        Vector3::from(i.origin.xyz.0),
        r * about_com * r.transpose(),
    )
}

struct Description<'a> {
    robot: &'a urdf_rs::Robot,
    held: &'a [&'a str],
    tip: &'a str,
}

impl Description<'_> {
    fn link(&self, name: &str) -> Result<&urdf_rs::Link, UrdfError> {
        self.robot
            .links
            .iter()
            .find(|l| l.name == name)
            .ok_or_else(|| UrdfError(format!("no link {name}")))
    }

    fn children<'b>(&'b self, name: &'b str) -> impl Iterator<Item = &'b urdf_rs::Joint> {
        self.robot
            .joints
            .iter()
            .filter(move |j| j.parent.link == name)
    }

    fn rigid(&self, j: &urdf_rs::Joint) -> bool {
        matches!(j.joint_type, urdf_rs::JointType::Fixed) || self.held.contains(&j.name.as_str())
    }

    /// The inertia of `name` and of everything rigidly below it, in `name`'s
    /// frame; and the transform to the tip's frame, if the tip is there.
    fn rigid_body(&self, name: &str) -> Result<(Matrix6, Option<Transform>), UrdfError> {
        let mut total = link_inertia(self.link(name)?);
        let mut found = (name == self.tip).then(Transform::identity);
        for j in self.children(name).filter(|j| self.rigid(j)) {
            let x = pose(&j.origin);
            let (below, tip_below) = self.rigid_body(&j.child.link)?;
            total += inertia_back(&x, &below);
            if let Some(t) = tip_below {
                found = Some(t.after(&x));
            }
        }
        Ok((total, found))
    }
}

/// The chain from `base` to `tip` (link names): `N` revolute joints about
/// their z axes. Every other joint hanging from a link of the chain, fixed,
/// or named in `held` (held at 0: a gripper's fingers), is rigid: the links
/// below it are merged into that link's body. `tip` is a link rigidly
/// attached to the last body (its frame is the chain's tip frame).
pub fn chain<const N: usize>(
    text: &str,
    base: &str,
    tip: &str,
    held: &[&str],
    gravity: Vector3<f64>,
) -> Result<Chain<N>, UrdfError> {
    let robot = urdf_rs::read_from_string(text).map_err(|e| UrdfError(e.to_string()))?;
    let d = Description {
        robot: &robot,
        held,
        tip,
    };
    let mut joints: Vec<String> = Vec::new();
    let mut tree = Vec::new();
    let mut inertias = Vec::new();
    let mut current = base.to_string();
    let mut tip_frame = None;
    loop {
        let moving: Vec<_> = d.children(&current).filter(|j| !d.rigid(j)).collect();
        match moving.as_slice() {
            [] => break,
            [j] => {
                if !matches!(
                    j.joint_type,
                    urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous
                ) {
                    return Err(UrdfError(format!(
                        "joint {} is {:?}: only revolute joints move (hold it: name it in held)",
                        j.name, j.joint_type
                    )));
                }
                if j.axis.xyz.0 != [0.0, 0.0, 1.0] {
                    return Err(UrdfError(format!(
                        "joint {} turns about {:?}: only joints about their z axis are supported",
                        j.name, j.axis.xyz.0
                    )));
                }
                joints.push(j.name.clone());
                tree.push(pose(&j.origin));
                let (body, t) = d.rigid_body(&j.child.link)?;
                inertias.push(body);
                tip_frame = t;
                current = j.child.link.clone();
            }
            many => {
                return Err(UrdfError(format!(
                    "link {current} has {} moving joints: not a serial chain",
                    many.len()
                )))
            }
        }
    }
    if joints.len() != N {
        return Err(UrdfError(format!(
            "{} moving joints from {base}, {N} expected",
            joints.len()
        )));
    }
    let tip_frame = tip_frame.ok_or_else(|| {
        UrdfError(format!(
            "link {tip} is not rigidly attached to the last body"
        ))
    })?;
    Ok(Chain::new(
        joints.try_into().expect("N checked"),
        core::array::from_fn(|i| tree[i]),
        core::array::from_fn(|i| inertias[i]),
        tip_frame,
        gravity,
    ))
}

/// A joint's limits, as its URDF `<limit>` states them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimit {
    /// Position range, rad.
    pub lower: f64,
    pub upper: f64,
    /// Largest torque, N m.
    pub effort: f64,
    /// Largest speed, rad/s.
    pub velocity: f64,
}

/// The limits of the named joints, in their order, from the URDF `text`.
pub fn joint_limits<const N: usize>(
    text: &str,
    joints: &[String; N],
) -> Result<[JointLimit; N], UrdfError> {
    let robot = urdf_rs::read_from_string(text).map_err(|e| UrdfError(e.to_string()))?;
    let mut out = [JointLimit {
        lower: 0.0,
        upper: 0.0,
        effort: 0.0,
        velocity: 0.0,
    }; N];
    for (limit, name) in out.iter_mut().zip(joints) {
        let j = robot
            .joints
            .iter()
            .find(|j| &j.name == name)
            .ok_or_else(|| UrdfError(format!("no joint {name}")))?;
        *limit = JointLimit {
            lower: j.limit.lower,
            upper: j.limit.upper,
            effort: j.limit.effort,
            velocity: j.limit.velocity,
        };
    }
    Ok(out)
}
