//! The chain's kinetic and potential energies.

use crate::data::{Joints, Kinematics};
use crate::model::{axis, Chain, JointVector};
use crate::spatial::Vector6;
use nalgebra::Vector3;

impl<const N: usize> Chain<N> {
    /// Kinetic energy `1/2 sum v_i^T I_i v_i`, J.
    pub fn kinetic_energy(&self, k: &impl AsRef<Joints<N>>, dq: &JointVector<N>) -> f64 {
        let k = k.as_ref();
        let mut v = Vector6::zeros();
        let mut e = 0.0;
        for i in 0..N {
            v = k.x[i].motion(&v) + axis(dq[i]);
            e += 0.5 * v.dot(&(self.inertia[i] * v));
        }
        e
    }

    /// Potential energy of gravity, `-sum m_i g . c_i`, J (0 with every
    /// centre of mass at the base origin).
    pub fn potential_energy(&self, k: &Kinematics<N>) -> f64 {
        (0..N)
            .map(|i| {
                let m = self.inertia[i][(5, 5)];
                if m == 0.0 {
                    return 0.0;
                }
                // m c~ is the upper right block: c from it
                let h = self.inertia[i].fixed_view::<3, 3>(0, 3);
                let c = Vector3::new(h[(2, 1)], h[(0, 2)], h[(1, 0)]) / m;
                -m * self.gravity.dot(&(k.origin[i] + k.rotation[i] * c))
            })
            .sum()
    }
}
