//! The articulated-body algorithm (ABA): the forward dynamics `q''` under
//! joint torques (Featherstone 2008, §7.3).

use crate::data::Joints;
use crate::model::{axis, Chain, JointVector, AXIS};
use crate::spatial::{cross_force, cross_motion, inertia_back, Vector6};

impl<const N: usize> Chain<N> {
    /// ABA: `q''` under joint torques `tau` at `(q, q')`, with gravity.
    pub fn forward_dynamics(
        &self,
        k: &impl AsRef<Joints<N>>,
        dq: &JointVector<N>,
        tau: &JointVector<N>,
    ) -> JointVector<N> {
        let k = k.as_ref();
        let mut v_prev = Vector6::zeros();
        let mut c = [Vector6::zeros(); N];
        let mut pa = [Vector6::zeros(); N];
        for i in 0..N {
            let s_dq = axis(dq[i]);
            let v = k.x[i].motion(&v_prev) + s_dq;
            c[i] = cross_motion(&v, &s_dq);
            pa[i] = cross_force(&v, &(self.inertia[i] * v));
            v_prev = v;
        }
        let mut u = [Vector6::zeros(); N];
        let mut d = [0.0; N];
        let mut torque = [0.0; N];
        // what body i + 1 passes back into body i's articulated inertia: each
        // body has one child, so I^A_i is I_i plus that (not an array of
        // copies of the bodies' inertias)
        let mut from_child = None;
        for i in (0..N).rev() {
            let ia = match from_child.take() {
                Some(back) => self.inertia[i] + back,
                None => self.inertia[i],
            };
            u[i] = ia.column(AXIS).into_owned();
            d[i] = u[i][AXIS];
            torque[i] = tau[i] - pa[i][AXIS];
            if i > 0 {
                // I^A - U U^T / D, one division per entry of U
                let articulated = ia - u[i] * (u[i] / d[i]).transpose();
                let bias = pa[i] + articulated * c[i] + u[i] * (torque[i] / d[i]);
                from_child = Some(inertia_back(&k.x[i], &articulated));
                let back_p = k.x[i].force_back(&bias);
                pa[i - 1] += back_p;
            }
        }
        let mut ddq = JointVector::<N>::zeros();
        let mut a_prev = self.base_acceleration(true);
        for i in 0..N {
            let a = k.x[i].motion(&a_prev) + c[i];
            ddq[i] = (torque[i] - u[i].dot(&a)) / d[i];
            a_prev = a + axis(ddq[i]);
        }
        ddq
    }
}
