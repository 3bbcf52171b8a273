//! A Coriolis/centrifugal matrix `C(q, q')` with `M' - 2C` skew-symmetric.

use crate::data::Joints;
use crate::model::{axis, Chain, JointMatrix, JointVector};
use crate::spatial::{cross_motion, force_cross_bar, Vector6};
use nalgebra::SMatrix;

impl<const N: usize> Chain<N> {
    /// A Coriolis/centrifugal matrix `C(q, q')` with `C q'` the velocity
    /// terms of the RNEA and `M' - 2C` skew-symmetric. With each body's
    /// Jacobian `J_i` (body coordinates, `v_i = J_i q'`) and its rate:
    /// `C = sum_i J_i^T (I_i J_i' + (I_i v_i)x̄* J_i)`, where `(f)x̄*` is the
    /// skew-symmetric matrix of `v -> v x* f`. Then `M = sum J_i^T I_i J_i`
    /// gives `M' - 2C = sum (J_i'^T I_i J_i - J_i^T I_i J_i') - 2 sum J_i^T
    /// (I_i v_i)x̄* J_i`, both skew-symmetric.
    pub fn coriolis_matrix(
        &self,
        k: &impl AsRef<Joints<N>>,
        dq: &JointVector<N>,
    ) -> JointMatrix<N> {
        let k = k.as_ref();
        let mut j = SMatrix::<f64, 6, N>::zeros();
        let mut j_dot = SMatrix::<f64, 6, N>::zeros();
        let mut v = Vector6::zeros();
        let mut c = JointMatrix::<N>::zeros();
        for i in 0..N {
            let s_dq = axis(dq[i]);
            // J_i = X_i J_{i-1} + S e_i^T; J_i' = X_i J_{i-1}' - (S q_i') x X_i J_{i-1}
            for col in 0..i {
                let moved = k.x[i].motion(&j.column(col).into_owned());
                let rate =
                    k.x[i].motion(&j_dot.column(col).into_owned()) - cross_motion(&s_dq, &moved);
                j.set_column(col, &moved);
                j_dot.set_column(col, &rate);
            }
            j.set_column(i, &axis(1.0));
            j_dot.set_column(i, &Vector6::zeros());
            v = k.x[i].motion(&v) + s_dq;
            let inertia = &self.inertia[i];
            let b = force_cross_bar(&(inertia * v));
            c += j.transpose() * (inertia * j_dot + b * j);
        }
        c
    }
}
