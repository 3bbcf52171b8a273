//! Khatib's operational space of the flange's whole pose, translation and
//! rotation: `Lambda x'' + bias + F_g = F`, with `x'' = J q'' + J' q'` the
//! rate of the flange's twist `[p'; omega]` (base frame, at the flange) and
//! `F` a wrench `[force; torque]` there. The redundant joints move in the
//! null space of `J`, projected dynamically consistently.

use crate::data::Kinematics;
use crate::model::{Chain, JointMatrix, JointVector};
use nalgebra::{Matrix6, SMatrix, UnitQuaternion, Vector3, Vector6};

/// The flange's pose and its operational-space quantities at `(q, q')`.
#[derive(Clone, Copy, Debug)]
pub struct PoseSpace<const N: usize> {
    /// The flange's origin and orientation in the base frame.
    pub position: Vector3<f64>,
    pub orientation: UnitQuaternion<f64>,
    /// `J` (6 x N): linear rows, then angular.
    pub jacobian: SMatrix<f64, 6, N>,
    /// `J' q'`: the flange's twist rate at `q'' = 0`.
    pub jacobian_rate_dq: Vector6<f64>,
    /// `Lambda = (J M^-1 J^T)^-1`.
    pub lambda: Matrix6<f64>,
    /// `J_bar = M^-1 J^T Lambda`, the dynamically consistent inverse.
    pub j_bar: SMatrix<f64, N, 6>,
    /// `Lambda (J M^-1 C q' - J' q')`: the velocity wrench for the whole `q'`.
    pub bias: Vector6<f64>,
    /// `J_bar^T g`.
    pub gravity: Vector6<f64>,
    /// `I - J^T J_bar^T`: torques through it change no flange acceleration.
    pub null_space: JointMatrix<N>,
}

impl<const N: usize> Chain<N> {
    /// The flange's pose space at `(q, q')`, or `None` where `J` loses rank
    /// (a singular `J M^-1 J^T`).
    pub fn pose_space(&self, k: &Kinematics<N>, dq: &JointVector<N>) -> Option<PoseSpace<N>> {
        let m_inv = self.mass_matrix(k).cholesky()?.inverse();
        let jacobian = self.tip_jacobian(k);
        let lambda = (jacobian * m_inv * jacobian.transpose()).try_inverse()?;
        let lambda = (lambda + lambda.transpose()) * 0.5;
        let j_bar = m_inv * jacobian.transpose() * lambda;
        let jacobian_rate_dq = self.tip_jacobian_rate(k, dq) * dq;
        let c_dq = self.coriolis_matrix(k, dq) * dq;
        let bias = lambda * (jacobian * m_inv * c_dq - jacobian_rate_dq);
        Some(PoseSpace {
            position: k.tip_origin,
            orientation: k.tip_orientation(),
            jacobian,
            jacobian_rate_dq,
            lambda,
            j_bar,
            bias,
            gravity: j_bar.transpose() * self.gravity_torque(k),
            null_space: JointMatrix::<N>::identity() - jacobian.transpose() * j_bar.transpose(),
        })
    }
}
