//! The flange's Jacobian in the base frame's axes, and its rate.

use crate::data::Kinematics;
use crate::model::{Chain, JointVector};
use nalgebra::{SMatrix, Vector3};

impl<const N: usize> Chain<N> {
    /// The tip frame's Jacobian in the base frame's axes at the tip's origin
    /// (Pinocchio's `LOCAL_WORLD_ALIGNED`): rows 0-2 the linear velocity,
    /// rows 3-5 the angular velocity.
    pub fn tip_jacobian(&self, k: &Kinematics<N>) -> SMatrix<f64, 6, N> {
        let mut jac = SMatrix::<f64, 6, N>::zeros();
        for i in 0..N {
            let z = k.rotation[i].column(2).into_owned();
            let lin = z.cross(&(k.tip_origin - k.origin[i]));
            jac.fixed_view_mut::<3, 1>(0, i).copy_from(&lin);
            jac.fixed_view_mut::<3, 1>(3, i).copy_from(&z);
        }
        jac
    }

    /// `J'`, the rate of the tip's Jacobian at `(q, q')`: column `i` is
    /// `z_i' x (p - o_i) + z_i x (p' - o_i')` (linear) over `z_i'`
    /// (angular), `z_i' = omega_i x z_i`. `J' q'` is the tip's classical
    /// acceleration at `q'' = 0` (Pinocchio's, in `LOCAL_WORLD_ALIGNED`).
    pub fn tip_jacobian_rate(&self, k: &Kinematics<N>, dq: &JointVector<N>) -> SMatrix<f64, 6, N> {
        let z: [Vector3<f64>; N] = core::array::from_fn(|i| k.rotation[i].column(2).into_owned());
        let mut rate = SMatrix::<f64, 6, N>::zeros();
        let mut omega = Vector3::zeros();
        // the tip's and each origin's velocity
        let p_dot: Vector3<f64> = (0..N)
            .map(|j| z[j].cross(&(k.tip_origin - k.origin[j])) * dq[j])
            .sum();
        for i in 0..N {
            omega += z[i] * dq[i];
            let z_dot = omega.cross(&z[i]);
            let o_dot: Vector3<f64> = (0..i)
                .map(|j| z[j].cross(&(k.origin[i] - k.origin[j])) * dq[j])
                .sum();
            let column = z_dot.cross(&(k.tip_origin - k.origin[i])) + z[i].cross(&(p_dot - o_dot));
            rate.fixed_view_mut::<3, 1>(0, i).copy_from(&column);
            rate.fixed_view_mut::<3, 1>(3, i).copy_from(&z_dot);
        }
        rate
    }
}
