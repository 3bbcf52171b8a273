//! The composite-rigid-body algorithm (CRBA): the joint-space inertia
//! `M(q)` (Featherstone 2008, §6.2).

use crate::data::Joints;
use crate::model::{Chain, JointMatrix, AXIS};
use crate::spatial::{inertia_back, Vector6};

impl<const N: usize> Chain<N> {
    /// CRBA: the joint-space inertia `M(q)`, symmetric by construction.
    pub fn mass_matrix(&self, k: &impl AsRef<Joints<N>>) -> JointMatrix<N> {
        let k = k.as_ref();
        let mut ic = self.inertia;
        for i in (1..N).rev() {
            let back = inertia_back(&k.x[i], &ic[i]);
            ic[i - 1] += back;
        }
        let mut m = JointMatrix::<N>::zeros();
        for i in 0..N {
            let mut f: Vector6 = ic[i].column(AXIS).into_owned();
            m[(i, i)] = f[AXIS];
            for j in (0..i).rev() {
                f = k.x[j + 1].force_back(&f);
                m[(i, j)] = f[AXIS];
                m[(j, i)] = f[AXIS];
            }
        }
        m
    }
}
