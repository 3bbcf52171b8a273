//! The bodies' inertias moved to the base frame, where composites are
//! plain sums: what the CRBA and the gravity torque add up (as Pinocchio's
//! `crba` and `computeGeneralizedGravity` work in the world frame).

use crate::model::Chain;
use nalgebra::{Matrix3, Vector3};

/// A rigid body's (or a subtree's) inertia in base coordinates about the
/// base's origin: its mass, first moment `m c` and rotational inertia
/// `I_O`. A subtree's is the sum of its bodies'.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BaseInertia {
    pub m: f64,
    pub h: Vector3<f64>,
    pub i_o: Matrix3<f64>,
}

impl BaseInertia {
    #[inline]
    pub fn zero() -> Self {
        Self {
            m: 0.0,
            h: Vector3::zeros(),
            i_o: Matrix3::zeros(),
        }
    }

    #[inline]
    pub fn add(&mut self, other: &Self) {
        self.m += other.m;
        self.h += other.h;
        self.i_o += other.i_o;
    }
}

/// Joint `i`'s motion subspace in base coordinates about the base's origin:
/// a turn about the axis `z` of its frame through its origin `o` is the
/// motion `[z; o x z]`.
#[inline]
pub(crate) fn joint_axis(
    rotation: &Matrix3<f64>,
    origin: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let z: Vector3<f64> = rotation.column(2).into_owned();
    (z, origin.cross(&z))
}

impl<const N: usize> Chain<N> {
    /// Body `i`'s mass and first moment about the base's origin, its frame
    /// at `(rotation, origin)`: `(m, m o + R h)` with `h = m c` in its frame.
    #[inline]
    pub(crate) fn base_moment(
        &self,
        i: usize,
        rotation: &Matrix3<f64>,
        origin: &Vector3<f64>,
    ) -> (f64, Vector3<f64>, Vector3<f64>) {
        // the body's spatial inertia by blocks: [[I_O, m c~], [m c~^T, m 1]]
        let body = &self.inertia[i];
        let m = body[(5, 5)];
        let h = rotation * Vector3::new(-body[(1, 5)], body[(0, 5)], -body[(0, 4)]);
        (m, origin * m + h, h)
    }

    /// Body `i`'s inertia about the base's origin, its frame at `(rotation,
    /// origin)`. With `s = R h` its first moment about its own origin `o`:
    /// `I_0 = R I_o R^T + m (|o|^2 1 - o o^T) + 2 (o . s) 1 - o s^T - s o^T`
    /// (the parallel-axis shift, with no division by the mass, so that a
    /// massless body is no special case).
    #[inline]
    pub(crate) fn base_inertia(
        &self,
        i: usize,
        rotation: &Matrix3<f64>,
        origin: &Vector3<f64>,
    ) -> BaseInertia {
        let (m, h, s) = self.base_moment(i, rotation, origin);
        let i_own: Matrix3<f64> = self.inertia[i].fixed_view::<3, 3>(0, 0).into_owned();
        let o = origin;
        let shift = Matrix3::identity() * (m * o.norm_squared() + 2.0 * o.dot(&s))
            - o * (o * m + s).transpose()
            - s * o.transpose();
        BaseInertia {
            m,
            h,
            i_o: rotation * i_own * rotation.transpose() + shift,
        }
    }
}
