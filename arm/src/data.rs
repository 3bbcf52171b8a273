//! What changes with the configuration: the joint transforms
//! ([`Joints`]), all the dynamics algorithms need, and every body's pose
//! ([`Kinematics`]), which the Jacobians and the potential energy need too.

use crate::model::{Chain, JointVector};
use crate::spatial::Transform;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// The joint transforms of one configuration, `^iX_{i-1}` (from the base
/// for `i = 0`): all that the dynamics algorithms need.
#[derive(Clone, Copy, Debug)]
pub struct Joints<const N: usize> {
    pub x: [Transform; N],
}

/// Where every body is, for one configuration.
#[derive(Clone, Debug)]
pub struct Kinematics<const N: usize> {
    pub joints: Joints<N>,
    /// Each body's orientation and origin in the base frame.
    pub rotation: [Matrix3<f64>; N],
    pub origin: [Vector3<f64>; N],
    /// The tip frame's orientation and origin in the base frame.
    pub tip_rotation: Matrix3<f64>,
    pub tip_origin: Vector3<f64>,
}

impl<const N: usize> Kinematics<N> {
    /// The tip frame's orientation as a unit quaternion.
    pub fn tip_orientation(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(self.tip_rotation))
    }
}

/// The algorithms that need only the joint transforms take either.
impl<const N: usize> AsRef<Joints<N>> for Joints<N> {
    fn as_ref(&self) -> &Joints<N> {
        self
    }
}

impl<const N: usize> AsRef<Joints<N>> for Kinematics<N> {
    fn as_ref(&self) -> &Joints<N> {
        &self.joints
    }
}

impl<const N: usize> Chain<N> {
    /// The joint transforms at `q`.
    pub fn joints(&self, q: &JointVector<N>) -> Joints<N> {
        let mut x = [Transform::identity(); N];
        for i in 0..N {
            x[i] = Transform::rot_z_after(q[i], &self.tree[i]);
        }
        Joints { x }
    }

    /// The joint transforms and every body's pose in the base frame at `q`.
    pub fn kinematics(&self, q: &JointVector<N>) -> Kinematics<N> {
        let joints = self.joints(q);
        let mut rotation = [Matrix3::identity(); N];
        let mut origin = [Vector3::zeros(); N];
        joints.each_placement(|i, r, o| (rotation[i], origin[i]) = (*r, *o));
        // the last body's frame (the base's for N = 0), for the tip
        let (r, o) = match (rotation.last(), origin.last()) {
            (Some(r), Some(o)) => (*r, *o),
            _ => (Matrix3::identity(), Vector3::zeros()),
        };
        Kinematics {
            joints,
            rotation,
            origin,
            tip_rotation: r * self.tip.e.transpose(),
            tip_origin: o + r * self.tip.r,
        }
    }
}

impl<const N: usize> Joints<N> {
    /// Calls `f(i, R_i, o_i)` with every body's orientation and origin in
    /// the base frame, base to tip, as they are computed (nothing stored or
    /// copied out): a frame B reached from A by `(e, r)` is at `R_B = R_A
    /// e^T`, `o_B = o_A + R_A r`.
    #[inline(always)]
    pub fn each_placement(&self, mut f: impl FnMut(usize, &Matrix3<f64>, &Vector3<f64>)) {
        let (mut r, mut o) = (Matrix3::identity(), Vector3::zeros());
        for (i, x) in self.x.iter().enumerate() {
            o += r * x.r;
            r *= x.e.transpose();
            f(i, &r, &o);
        }
    }
}
