//! The recursive Newton-Euler algorithm (RNEA): the joint torques for an
//! acceleration, `M q'' + C q' (+ g)`, and the gravity torques `g(q)`
//! (Featherstone, "Rigid Body Dynamics Algorithms", 2008, §5.3).

use crate::data::Joints;
use crate::model::{axis, Chain, JointVector, AXIS};
use crate::spatial::{cross_force, cross_motion, Vector6};
use nalgebra::Vector3;

impl<const N: usize> Chain<N> {
    /// RNEA: the joint torques for `q''` at `(q, q')`, with or without
    /// gravity, `M q'' + C q' (+ g)`.
    pub fn inverse_dynamics(
        &self,
        k: &impl AsRef<Joints<N>>,
        dq: &JointVector<N>,
        ddq: &JointVector<N>,
        with_gravity: bool,
    ) -> JointVector<N> {
        let k = k.as_ref();
        let mut v = [Vector6::zeros(); N];
        let mut f = [Vector6::zeros(); N];
        let (mut v_prev, mut a_prev) = (Vector6::zeros(), self.base_acceleration(with_gravity));
        for i in 0..N {
            let s_dq = axis(dq[i]);
            v[i] = k.x[i].motion(&v_prev) + s_dq;
            let a = k.x[i].motion(&a_prev) + axis(ddq[i]) + cross_motion(&v[i], &s_dq);
            f[i] = self.inertia[i] * a + cross_force(&v[i], &(self.inertia[i] * v[i]));
            (v_prev, a_prev) = (v[i], a);
        }
        let mut tau = JointVector::<N>::zeros();
        for i in (0..N).rev() {
            tau[i] = f[i][AXIS];
            if i > 0 {
                let back = k.x[i].force_back(&f[i]);
                f[i - 1] += back;
            }
        }
        tau
    }

    /// Gravity torques `g(q) = dV/dq`, in the base frame as Pinocchio's
    /// `computeGeneralizedGravity` is: with `V = -sum m_k g . c_k` and a turn
    /// of joint `i` moving every centre of mass beyond it by `z_i x (c_k -
    /// o_i)`, `g_i = -z_i . ((h_i - m_i o_i) x g)` for the subtree's mass
    /// `m_i` and first moment `h_i` (`base_frame`): no velocities or
    /// accelerations to carry through the joints as the RNEA does (0.44 µs
    /// before, docs/performance.md).
    pub fn gravity_torque(&self, k: &impl AsRef<Joints<N>>) -> JointVector<N> {
        // each body's mass and first moment, its joint's axis and origin,
        // in the base
        let mut body = [(0.0, Vector3::zeros(), Vector3::zeros(), Vector3::zeros()); N];
        k.as_ref().each_placement(|i, r, o| {
            let (m, h, _) = self.base_moment(i, r, o);
            body[i] = (m, h, r.column(2).into_owned(), *o);
        });
        let mut g = JointVector::<N>::zeros();
        let (mut m, mut h) = (0.0, Vector3::zeros());
        for i in (0..N).rev() {
            let (m_i, h_i, z, o) = &body[i];
            m += m_i;
            h += h_i;
            g[i] = -z.dot(&(h - o * m).cross(&self.gravity));
        }
        g
    }
}
