//! The composite-rigid-body algorithm (CRBA): the joint-space inertia
//! `M(q)` (Featherstone 2008, §6.2), in the base frame, as Pinocchio's
//! `crba` works in the world frame.
//!
//! In one frame for every body a composite inertia is the sum of its
//! subtree's inertias (`base_frame`): ten numbers added per body, no
//! transform. Then `M_ji = S_j . (I^C_i S_i)` with each joint's axis `S_i`
//! in base coordinates: a dot product per entry, where the body-frame CRBA
//! it replaced moved a force back through every joint between `i` and `j`
//! (1.84x Pinocchio's time; docs/performance.md).

use crate::base_frame::{joint_axis, BaseInertia};
use crate::data::Joints;
use crate::model::{Chain, JointMatrix};
use nalgebra::Vector3;

impl<const N: usize> Chain<N> {
    /// CRBA: the joint-space inertia `M(q)`, symmetric by construction.
    pub fn mass_matrix(&self, k: &impl AsRef<Joints<N>>) -> JointMatrix<N> {
        let mut composite = [BaseInertia::zero(); N];
        let mut axis = [(Vector3::zeros(), Vector3::zeros()); N];
        k.as_ref().each_placement(|i, r, o| {
            composite[i] = self.base_inertia(i, r, o);
            axis[i] = joint_axis(r, o);
        });
        for i in (1..N).rev() {
            let child = composite[i];
            composite[i - 1].add(&child);
        }
        let mut out = JointMatrix::<N>::zeros();
        for i in 0..N {
            let BaseInertia { m, h, i_o } = &composite[i];
            let (w, v) = &axis[i];
            // the force I^C_i S_i = [I_O w + h x v; m v - h x w]
            let n = i_o * w + h.cross(v);
            let f = v * *m - h.cross(w);
            for j in 0..=i {
                let (wj, vj) = &axis[j];
                let entry = wj.dot(&n) + vj.dot(&f);
                out[(j, i)] = entry;
                out[(i, j)] = entry;
            }
        }
        out
    }
}
