//! The spring of a pose impedance (docs/controller.md §17): the error of a
//! pose from its goal on SE(3), and a potential of that error known in
//! closed form, so that a tank can book its exact change.
//!
//! The position error is `e_p = p - p_d` in the base frame's axes. The
//! orientation error is the unit quaternion `Q_e = Q_d^* Q = (eta, eps)`,
//! the rotation from the goal to the flange seen from the goal frame
//! (`R_e = R_d^T R`). The spring's coordinates are
//!
//! ```text
//! xi = [e_p; 2 eps]        V(xi) = 1/2 xi^T K xi        (K: 6x6, symmetric)
//! ```
//!
//! (the quaternion spring of Caccavale, Natale, Siciliano and Villani). For
//! a small rotation by `theta` about `a`, `2 eps = 2 sin(theta/2) a ~ theta
//! a`, so `K`'s rotational block is a stiffness in N m/rad. The potential
//! and the spring's wrench are even in the quaternion's sign: `(eta, eps)`
//! and `(-eta, -eps)` are one rotation and give the same numbers, so the
//! hemisphere a sensor reports does not matter. The rotational potential is
//! bounded (`2 lambda_max(K_oo)` at half a turn, where the spring's torque
//! vanishes for an isotropic `K_oo`) and smooth everywhere, unlike the
//! angle-axis spring's, whose log map is singular at `pi`.
//!
//! Its rate: with the twist error `dv = [p' - p_d'; omega - omega_d]` in the
//! base frame, `eps' = 1/2 E R_d^T (omega - omega_d)` with `E = eta I -
//! S(eps)`, so `xi' = B dv`, `B = diag(I, E R_d^T)`, and
//!
//! ```text
//! V' = g . dv + 1/2 xi^T K' xi,        g = B^T K xi
//! ```
//!
//! `-g` is the spring's wrench on the flange ([force; torque], base frame).

use nalgebra::{Matrix3, Matrix6, UnitQuaternion, Vector3, Vector6};

/// A pose in the base frame: a position and an orientation.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Pose {
    pub position: Vector3<f64>,
    pub orientation: UnitQuaternion<f64>,
}

impl Pose {
    /// A pose from a position and a rotation matrix (assumed a rotation: an
    /// arm's `R`). Every path from a matrix to the controller's quaternion
    /// goes through here, so that every caller gets the same bits.
    pub fn from_matrix(position: Vector3<f64>, r: &Matrix3<f64>) -> Self {
        Self {
            position,
            orientation: UnitQuaternion::from_rotation_matrix(
                &nalgebra::Rotation3::from_matrix_unchecked(*r),
            ),
        }
    }
}

/// The error of a pose from its goal, and what the spring needs of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseError {
    /// `e_p = p - p_d`, base frame.
    pub position: Vector3<f64>,
    /// The scalar part `eta` of `Q_d^* Q`.
    pub eta: f64,
    /// The vector part `eps` of `Q_d^* Q`, in the goal frame's axes.
    pub epsilon: Vector3<f64>,
    /// `R_d`, the goal's orientation as a matrix.
    goal: Matrix3<f64>,
}

/// `S(v)`, the cross-product matrix: `S(v) w = v x w`.
fn cross_matrix(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

impl PoseError {
    /// The error of `pose` from `goal`.
    pub fn new(pose: &Pose, goal: &Pose) -> Self {
        let q = goal.orientation.inverse() * pose.orientation;
        Self {
            position: pose.position - goal.position,
            eta: q.w,
            epsilon: q.imag(),
            goal: goal.orientation.to_rotation_matrix().into_inner(),
        }
    }

    /// The spring's coordinates `xi = [e_p; 2 eps]`.
    pub fn coordinates(&self) -> Vector6<f64> {
        let e = 2.0 * self.epsilon;
        Vector6::new(
            self.position.x,
            self.position.y,
            self.position.z,
            e.x,
            e.y,
            e.z,
        )
    }

    /// `V = 1/2 xi^T K xi`, J. `stiffness` is used as `(K + K^T)/2`.
    pub fn potential(&self, stiffness: &Matrix6<f64>) -> f64 {
        let xi = self.coordinates();
        0.5 * xi.dot(&(stiffness * xi))
    }

    /// `B = diag(I, E R_d^T)`: `xi' = B dv` for the twist error `dv`.
    pub fn rate_map(&self) -> Matrix6<f64> {
        let e = Matrix3::identity() * self.eta - cross_matrix(&self.epsilon);
        let mut b = Matrix6::identity();
        b.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(e * self.goal.transpose()));
        b
    }

    /// `g = B^T K xi`, paired with the twist error: `V' = g . dv` while `K`
    /// is constant. The spring's wrench on the flange is `-g`.
    pub fn gradient(&self, stiffness: &Matrix6<f64>) -> Vector6<f64> {
        let k = (stiffness + stiffness.transpose()) * 0.5;
        self.rate_map().transpose() * (k * self.coordinates())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;
    use nalgebra::{Matrix3, Unit};

    fn pose(p: [f64; 3], axis: [f64; 3], angle: f64) -> Pose {
        Pose {
            position: Vector3::from(p),
            orientation: UnitQuaternion::from_axis_angle(
                &Unit::new_normalize(Vector3::from(axis)),
                angle,
            ),
        }
    }

    /// A symmetric positive definite stiffness with coupled translation and
    /// rotation.
    fn stiffness() -> Matrix6<f64> {
        let a = Matrix6::from_fn(|i, j| ((i * 7 + j * 3) % 5) as f64 * 0.3 - 0.5);
        a * a.transpose() + Matrix6::identity() * 2.0
    }

    #[test]
    fn the_rotational_potential_is_its_closed_form_and_even_in_the_quaternion_s_sign() {
        let k = 40.0;
        let mut kk = Matrix6::zeros();
        kk.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(Matrix3::identity() * k));
        let goal = pose([0.0; 3], [0.3, -0.2, 0.9], 0.7);
        for angle in [0.0, 1e-9, 0.3, 1.0, 2.0, 3.0, PI - 1e-6, PI, PI + 1e-6, 5.0] {
            for axis in [[1.0, 0.0, 0.0], [0.2, 0.5, -0.8]] {
                let mut p = pose([0.0; 3], axis, angle);
                p.orientation = goal.orientation * p.orientation;
                let e = PoseError::new(&p, &goal);
                // k (1 - cos theta), whichever way round theta is measured
                let closed = k * (1.0 - angle.cos());
                assert!((e.potential(&kk) - closed).abs() < 1e-12 * k, "{angle}");
                // the other hemisphere: the same rotation, the same numbers
                let mut flipped = p;
                flipped.orientation = UnitQuaternion::new_unchecked(-p.orientation.into_inner());
                let f = PoseError::new(&flipped, &goal);
                assert!((f.potential(&kk) - e.potential(&kk)).abs() < 1e-12);
                assert!((f.gradient(&kk) - e.gradient(&kk)).norm() < 1e-12);
            }
        }
        // half a turn: the isotropic spring's torque vanishes, its potential is at its top
        let p = pose([0.0; 3], [0.0, 0.0, 1.0], PI);
        let e = PoseError::new(&p, &pose([0.0; 3], [1.0, 0.0, 0.0], 0.0));
        assert!(e.gradient(&kk).norm() < 1e-12);
        assert!((e.potential(&kk) - 2.0 * k).abs() < 1e-12);
    }

    /// `g . dv` is the potential's rate along any twist: central
    /// differences of `V` along `exp(dv h)` agree.
    #[test]
    fn the_gradient_is_the_potential_s_rate_along_a_twist() {
        let k = stiffness();
        let goal = pose([0.1, -0.2, 0.3], [0.5, 0.1, -0.3], 1.1);
        for (p, dv) in [
            (
                pose([0.3, 0.0, 0.1], [0.0, 1.0, 0.2], 0.4),
                [0.1, -0.3, 0.2, 0.5, -0.2, 0.7],
            ),
            (
                pose([-0.2, 0.4, 0.0], [1.0, -1.0, 0.3], 3.1),
                [0.0, 0.0, 0.0, -0.9, 0.1, 0.4],
            ),
        ] {
            let at = |h: f64| {
                let dv = Vector6::from(dv);
                let mut moved = p;
                moved.position += dv.fixed_rows::<3>(0) * h;
                // the twist's angular part in the base frame: R' = S(omega) R
                let w: Vector3<f64> = dv.fixed_rows::<3>(3).into_owned() * h;
                moved.orientation = UnitQuaternion::from_scaled_axis(w) * p.orientation;
                PoseError::new(&moved, &goal).potential(&k)
            };
            let h = 1e-6;
            let numeric = (at(h) - at(-h)) / (2.0 * h);
            let g = PoseError::new(&p, &goal).gradient(&k);
            assert!(
                (numeric - g.dot(&Vector6::from(dv))).abs() < 1e-7,
                "{numeric}"
            );
        }
    }
}
