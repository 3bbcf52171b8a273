//! The chain itself: its bodies' spatial inertias, its joints' placements,
//! the flange and gravity (the model; what changes with the configuration
//! is in [`data`](crate::data), the algorithms have a file each).

use crate::spatial::{inertia_back, Matrix6, Transform, Vector6};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Joint-space vectors and matrices of the chain.
pub type JointVector<const N: usize> = SVector<f64, N>;
pub type JointMatrix<const N: usize> = SMatrix<f64, N, N>;

/// A revolute joint's motion subspace in its own frame: about z.
pub(crate) const AXIS: usize = 2;

/// A fixed-base serial chain. Body `i` moves with joint `i` about the z axis
/// of its frame; fixed links are merged into the body they hang from.
#[derive(Clone, Debug)]
pub struct Chain<const N: usize> {
    /// Joint names, base to tip.
    pub joints: [String; N],
    /// `X_T(i)`: from body `i - 1`'s frame (the base's for `i = 0`) to joint
    /// `i`'s frame at `q_i = 0`.
    pub(crate) tree: [Transform; N],
    /// Each body's spatial inertia in its frame.
    pub(crate) inertia: [Matrix6; N],
    /// From the last body's frame to the tip frame (the flange).
    pub(crate) tip: Transform,
    /// Gravity in the base frame, m/s^2.
    pub gravity: Vector3<f64>,
}

impl<const N: usize> Chain<N> {
    pub fn new(
        joints: [String; N],
        tree: [Transform; N],
        inertia: [Matrix6; N],
        tip: Transform,
        gravity: Vector3<f64>,
    ) -> Self {
        Self {
            joints,
            tree,
            inertia,
            tip,
            gravity,
        }
    }

    /// The same chain with a point mass `m` at the tip frame's origin, rigidly
    /// attached to the last body.
    pub fn with_tip_mass(&self, m: f64) -> Self {
        let mut out = self.clone();
        let point = crate::spatial::inertia(m, Vector3::zeros(), Matrix3::zeros());
        out.inertia[N - 1] += inertia_back(&self.tip, &point);
        out
    }

    /// The total mass of the moving bodies, kg.
    pub fn mass(&self) -> f64 {
        self.inertia.iter().map(|i| i[(5, 5)]).sum()
    }

    /// The base's acceleration that stands for gravity (Featherstone's
    /// trick: the base accelerates at `-g`).
    pub(crate) fn base_acceleration(&self, with_gravity: bool) -> Vector6 {
        let g = if with_gravity {
            -self.gravity
        } else {
            Vector3::zeros()
        };
        Vector6::new(0.0, 0.0, 0.0, g.x, g.y, g.z)
    }
}

/// `S q'` of a revolute joint about z.
pub(crate) fn axis(rate: f64) -> Vector6 {
    let mut s = Vector6::zeros();
    s[AXIS] = rate;
    s
}
