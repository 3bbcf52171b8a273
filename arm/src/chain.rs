//! A fixed-base serial chain of `N` revolute joints and its rigid-body
//! quantities, in body coordinates (Featherstone, "Rigid Body Dynamics
//! Algorithms", 2008): the recursive Newton-Euler algorithm (RNEA) for
//! `C(q, q') q'` and `g(q)`, the composite-rigid-body algorithm (CRBA) for
//! `M(q)`, the articulated-body algorithm (ABA) for the forward dynamics, and
//! a Coriolis matrix with `M' - 2C` skew-symmetric.

use crate::spatial::{
    cross_force, cross_motion, force_cross_bar, inertia_back, Matrix6, Transform, Vector6,
};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Joint-space vectors and matrices of the chain.
pub type JointVector<const N: usize> = SVector<f64, N>;
pub type JointMatrix<const N: usize> = SMatrix<f64, N, N>;

/// A revolute joint's motion subspace in its own frame: about z.
const AXIS: usize = 2;

/// A fixed-base serial chain. Body `i` moves with joint `i` about the z axis
/// of its frame; fixed links are merged into the body they hang from.
#[derive(Clone, Debug)]
pub struct Chain<const N: usize> {
    /// Joint names, base to tip.
    pub joints: [String; N],
    /// `X_T(i)`: from body `i - 1`'s frame (the base's for `i = 0`) to joint
    /// `i`'s frame at `q_i = 0`.
    tree: [Transform; N],
    /// Each body's spatial inertia in its frame.
    inertia: [Matrix6; N],
    /// From the last body's frame to the tip frame (the flange).
    tip: Transform,
    /// Gravity in the base frame, m/s^2.
    pub gravity: Vector3<f64>,
}

/// The joint transforms of one configuration, `^iX_{i-1}` (from the base
/// for `i = 0`): all that the dynamics algorithms need.
#[derive(Clone, Copy, Debug)]
pub struct Joints<const N: usize> {
    pub x: [Transform; N],
}

/// Where every body is, for one configuration.
#[derive(Clone, Debug)]
pub struct Kinematics<const N: usize> {
    pub joints: Joints<N>,
    /// Each body's orientation and origin in the base frame.
    pub rotation: [Matrix3<f64>; N],
    pub origin: [Vector3<f64>; N],
    /// The tip frame's orientation and origin in the base frame.
    pub tip_rotation: Matrix3<f64>,
    pub tip_origin: Vector3<f64>,
}

/// A [`Kinematics`] serves wherever its joint transforms do.
impl<const N: usize> core::ops::Deref for Kinematics<N> {
    type Target = Joints<N>;
    fn deref(&self) -> &Joints<N> {
        &self.joints
    }
}

impl<const N: usize> Chain<N> {
    pub fn new(
        joints: [String; N],
        tree: [Transform; N],
        inertia: [Matrix6; N],
        tip: Transform,
        gravity: Vector3<f64>,
    ) -> Self {
        Self {
            joints,
            tree,
            inertia,
            tip,
            gravity,
        }
    }

    /// The same chain with a point mass `m` at the tip frame's origin, rigidly
    /// attached to the last body.
    pub fn with_tip_mass(&self, m: f64) -> Self {
        let mut out = self.clone();
        let point = crate::spatial::inertia(m, Vector3::zeros(), Matrix3::zeros());
        out.inertia[N - 1] += inertia_back(&self.tip, &point);
        out
    }

    /// The total mass of the moving bodies, kg.
    pub fn mass(&self) -> f64 {
        self.inertia.iter().map(|i| i[(5, 5)]).sum()
    }

    /// The joint transforms at `q`.
    pub fn joints(&self, q: &JointVector<N>) -> Joints<N> {
        let mut x = [Transform::identity(); N];
        for i in 0..N {
            x[i] = Transform::rot_z_after(q[i], &self.tree[i]);
        }
        Joints { x }
    }

    /// The joint transforms and every body's pose in the base frame at `q`.
    pub fn kinematics(&self, q: &JointVector<N>) -> Kinematics<N> {
        let joints = self.joints(q);
        let mut rotation = [Matrix3::identity(); N];
        let mut origin = [Vector3::zeros(); N];
        let (mut r, mut o) = (Matrix3::identity(), Vector3::zeros());
        for i in 0..N {
            let x = &joints.x[i];
            // a frame B reached from A by (e, r): R_B = R_A e^T, o_B = o_A + R_A r
            o += r * x.r;
            r *= x.e.transpose();
            rotation[i] = r;
            origin[i] = o;
        }
        Kinematics {
            joints,
            rotation,
            origin,
            tip_rotation: r * self.tip.e.transpose(),
            tip_origin: o + r * self.tip.r,
        }
    }

    /// The base's acceleration that stands for gravity (Featherstone's
    /// trick: the base accelerates at `-g`).
    fn base_acceleration(&self, with_gravity: bool) -> Vector6 {
        let g = if with_gravity {
            -self.gravity
        } else {
            Vector3::zeros()
        };
        Vector6::new(0.0, 0.0, 0.0, g.x, g.y, g.z)
    }

    /// RNEA: the joint torques for `q''` at `(q, q')`, with or without
    /// gravity, `M q'' + C q' (+ g)`.
    pub fn inverse_dynamics(
        &self,
        k: &Joints<N>,
        dq: &JointVector<N>,
        ddq: &JointVector<N>,
        with_gravity: bool,
    ) -> JointVector<N> {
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

    /// Gravity torques `g(q)`.
    pub fn gravity_torque(&self, k: &Joints<N>) -> JointVector<N> {
        let zero = JointVector::<N>::zeros();
        self.inverse_dynamics(k, &zero, &zero, true)
    }

    /// CRBA: the joint-space inertia `M(q)`, symmetric by construction.
    pub fn mass_matrix(&self, k: &Joints<N>) -> JointMatrix<N> {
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

    /// A Coriolis/centrifugal matrix `C(q, q')` with `C q'` the velocity
    /// terms of the RNEA and `M' - 2C` skew-symmetric. With each body's
    /// Jacobian `J_i` (body coordinates, `v_i = J_i q'`) and its rate:
    /// `C = sum_i J_i^T (I_i J_i' + (I_i v_i)x̄* J_i)`, where `(f)x̄*` is the
    /// skew-symmetric matrix of `v -> v x* f`. Then `M = sum J_i^T I_i J_i`
    /// gives `M' - 2C = sum (J_i'^T I_i J_i - J_i^T I_i J_i') - 2 sum J_i^T
    /// (I_i v_i)x̄* J_i`, both skew-symmetric.
    pub fn coriolis_matrix(&self, k: &Joints<N>, dq: &JointVector<N>) -> JointMatrix<N> {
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

    /// ABA: `q''` under joint torques `tau` at `(q, q')`, with gravity.
    pub fn forward_dynamics(
        &self,
        k: &Joints<N>,
        dq: &JointVector<N>,
        tau: &JointVector<N>,
    ) -> JointVector<N> {
        let mut v_prev = Vector6::zeros();
        let mut c = [Vector6::zeros(); N];
        let mut ia = self.inertia;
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
        for i in (0..N).rev() {
            u[i] = ia[i].column(AXIS).into_owned();
            d[i] = u[i][AXIS];
            torque[i] = tau[i] - pa[i][AXIS];
            if i > 0 {
                // I^A - U U^T / D, one division per entry of U
                let articulated = ia[i] - u[i] * (u[i] / d[i]).transpose();
                let bias = pa[i] + articulated * c[i] + u[i] * (torque[i] / d[i]);
                let back_i = inertia_back(&k.x[i], &articulated);
                ia[i - 1] += back_i;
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

    /// Kinetic energy `1/2 sum v_i^T I_i v_i`, J.
    pub fn kinetic_energy(&self, k: &Joints<N>, dq: &JointVector<N>) -> f64 {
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

/// `S q'` of a revolute joint about z.
fn axis(rate: f64) -> Vector6 {
    let mut s = Vector6::zeros();
    s[AXIS] = rate;
    s
}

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
    /// `J'`, the rate of the tip's translational Jacobian at `(q, q')`:
    /// column `i` is `z_i' x (p - o_i) + z_i x (p' - o_i')`.
    pub fn tip_jacobian_rate(&self, k: &Kinematics<N>, dq: &JointVector<N>) -> SMatrix<f64, 3, N> {
        let z: [Vector3<f64>; N] = core::array::from_fn(|i| k.rotation[i].column(2).into_owned());
        let mut rate = SMatrix::<f64, 3, N>::zeros();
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
            rate.set_column(i, &column);
        }
        rate
    }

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
        let j_dot = self.tip_jacobian_rate(k, dq);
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
