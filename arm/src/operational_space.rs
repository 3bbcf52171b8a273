//! Khatib's operational space of the flange's translation:
//! `Lambda_p x'' + mu_p x' + F_g_p = F`.

use crate::data::Kinematics;
use crate::model::{Chain, JointMatrix, JointVector};
use nalgebra::{Matrix3, SMatrix, Vector3};

/// Khatib's operational-space quantities of the tip's translation, for
/// `Lambda_p x'' + mu_p x' + F_g_p = F` with `x` the tip's position.
#[derive(Clone, Copy, Debug)]
pub struct OperationalSpace<const N: usize> {
    /// `J`, the tip's translational Jacobian (3 x N).
    pub jacobian: SMatrix<f64, 3, N>,
    /// `Lambda_p = (J M^-1 J^T)^-1`.
    pub lambda: Matrix3<f64>,
    /// `J_bar = M^-1 J^T Lambda_p`, the dynamically consistent inverse.
    pub j_bar: SMatrix<f64, N, 3>,
    /// `mu_p = J_bar^T C J_bar - Lambda_p J' J_bar`: with `q' = J_bar x'`
    /// (no null-space motion), `mu_p x'` is the task-space velocity force.
    pub mu: Matrix3<f64>,
    /// `F_g_p = J_bar^T g`.
    pub gravity: Vector3<f64>,
    /// The task-space velocity force for the whole `q'`, `Lambda_p (J M^-1 C
    /// q' - J' q')`: `Lambda_p x'' + bias + F_g_p = F` holds for any `q'`,
    /// where `mu_p x'` equals it only without null-space motion.
    pub bias: Vector3<f64>,
    /// The null-space projector of torques, `I - J^T J_bar^T`.
    pub null_space: JointMatrix<N>,
}

impl<const N: usize> OperationalSpace<N> {
    /// The joint torques that apply `force` at the flange and, in the null
    /// space of the flange's translation, `gravity - d_ns q'`: `J^T force +
    /// (I - J^T J_bar^T)(g - d_ns q')`. The null-space part changes no
    /// flange acceleration, so the redundant joints are held against
    /// gravity and damped without a force at the flange.
    pub fn joint_torque(
        &self,
        force: &Vector3<f64>,
        gravity: &JointVector<N>,
        dq: &JointVector<N>,
        d_ns: f64,
    ) -> JointVector<N> {
        let task = self.jacobian.transpose() * force;
        let null = self.null_space * (gravity - dq * d_ns);
        task + null
    }
}

impl<const N: usize> Chain<N> {
    /// The operational-space quantities at `(q, q')`, or `None` where the
    /// translational Jacobian loses rank (a singular `J M^-1 J^T`).
    pub fn operational_space(
        &self,
        k: &Kinematics<N>,
        dq: &JointVector<N>,
    ) -> Option<OperationalSpace<N>> {
        let m_inv = self.mass_matrix(k).cholesky()?.inverse();
        let jacobian: SMatrix<f64, 3, N> = self.tip_jacobian(k).fixed_rows::<3>(0).into_owned();
        let lambda = (jacobian * m_inv * jacobian.transpose()).try_inverse()?;
        let lambda = (lambda + lambda.transpose()) * 0.5;
        let j_bar = m_inv * jacobian.transpose() * lambda;
        let c = self.coriolis_matrix(k, dq);
        let j_dot: SMatrix<f64, 3, N> = self
            .tip_jacobian_rate(k, dq)
            .fixed_rows::<3>(0)
            .into_owned();
        let mu = j_bar.transpose() * c * j_bar - lambda * j_dot * j_bar;
        let gravity = j_bar.transpose() * self.gravity_torque(k);
        let bias = lambda * (jacobian * m_inv * (c * dq) - j_dot * dq);
        let null_space = JointMatrix::<N>::identity() - jacobian.transpose() * j_bar.transpose();
        Some(OperationalSpace {
            jacobian,
            lambda,
            j_bar,
            mu,
            gravity,
            bias,
            null_space,
        })
    }
}
