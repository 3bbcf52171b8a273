//! The pose spring's books (docs/controller.md §17): a rigid body on the
//! spring and a damper, integrated finely for 10 s. Its energy, kinetic
//! plus the closed-form potential, falls by exactly what the damper took.

use nalgebra::{Matrix3, Matrix6, Quaternion, UnitQuaternion, Vector3, Vector6};
use tank_impedance_core::pose::{Pose, PoseError};

/// Position, orientation (as a 4-vector: w, i, j, k), velocity, body-frame
/// angular velocity, and the energy the damper took.
#[derive(Clone, Copy)]
struct State {
    p: Vector3<f64>,
    q: Quaternion<f64>,
    v: Vector3<f64>,
    w: Vector3<f64>,
    dissipated: f64,
}

struct Body {
    mass: f64,
    inertia: Matrix3<f64>,
    stiffness: Matrix6<f64>,
    damping: Matrix6<f64>,
    goal: Pose,
}

impl Body {
    fn pose(s: &State) -> Pose {
        Pose {
            position: s.p,
            orientation: UnitQuaternion::new_normalize(s.q),
        }
    }

    fn twist(s: &State) -> Vector6<f64> {
        let omega = UnitQuaternion::new_normalize(s.q) * s.w;
        Vector6::new(s.v.x, s.v.y, s.v.z, omega.x, omega.y, omega.z)
    }

    fn rate(&self, s: &State) -> State {
        let error = PoseError::new(&Self::pose(s), &self.goal);
        let dv = Self::twist(s);
        let wrench = -error.gradient(&self.stiffness) - self.damping * dv;
        let r = UnitQuaternion::new_normalize(s.q);
        let torque_body = r.inverse() * Vector3::new(wrench[3], wrench[4], wrench[5]);
        let w_dot =
            self.inertia.try_inverse().unwrap() * (torque_body - s.w.cross(&(self.inertia * s.w)));
        State {
            p: s.v,
            q: s.q * Quaternion::new(0.0, s.w.x, s.w.y, s.w.z) * 0.5,
            v: Vector3::new(wrench[0], wrench[1], wrench[2]) / self.mass,
            w: w_dot,
            dissipated: dv.dot(&(self.damping * dv)),
        }
    }

    fn energy(&self, s: &State) -> f64 {
        0.5 * self.mass * s.v.norm_squared()
            + 0.5 * s.w.dot(&(self.inertia * s.w))
            + PoseError::new(&Self::pose(s), &self.goal).potential(&self.stiffness)
    }
}

fn add(s: &State, d: &State, h: f64) -> State {
    State {
        p: s.p + d.p * h,
        q: s.q + d.q * h,
        v: s.v + d.v * h,
        w: s.w + d.w * h,
        dissipated: s.dissipated + d.dissipated * h,
    }
}

fn rk4(b: &Body, s: &State, h: f64) -> State {
    let k1 = b.rate(s);
    let k2 = b.rate(&add(s, &k1, h / 2.0));
    let k3 = b.rate(&add(s, &k2, h / 2.0));
    let k4 = b.rate(&add(s, &k3, h));
    let mut next = *s;
    for (k, c) in [(k1, 1.0), (k2, 2.0), (k3, 2.0), (k4, 1.0)] {
        next = add(&next, &k, h * c / 6.0);
    }
    next.q = next.q.normalize();
    next
}

#[test]
fn a_body_on_the_pose_spring_keeps_its_energy_books_for_10_s() {
    // coupled translation and rotation, anisotropic, symmetric positive definite
    let a = Matrix6::from_fn(|i, j| ((i * 5 + j * 2) % 7) as f64 * 0.4 - 1.0);
    let stiffness = a * a.transpose() + Matrix6::identity() * 5.0;
    let damping = Matrix6::from_diagonal(&Vector6::new(0.4, 0.2, 0.3, 0.05, 0.08, 0.02));
    let body = Body {
        mass: 2.0,
        inertia: Matrix3::new(0.3, 0.01, 0.0, 0.01, 0.2, 0.02, 0.0, 0.02, 0.25),
        stiffness,
        damping,
        goal: Pose {
            position: Vector3::new(0.4, 0.0, 0.5),
            orientation: UnitQuaternion::from_euler_angles(0.2, -0.4, 1.0),
        },
    };
    // far from the goal: most of half a turn, and spinning through it
    let start = UnitQuaternion::from_euler_angles(2.5, 0.3, -1.9);
    let mut s = State {
        p: Vector3::new(0.0, 0.3, 0.2),
        q: start.into_inner(),
        v: Vector3::new(0.1, 0.0, -0.2),
        w: Vector3::new(12.0, -4.0, 8.0),
        dissipated: 0.0,
    };
    let e0 = body.energy(&s);
    let h = 1e-4;
    let mut worst: f64 = 0.0;
    let mut beyond_half_turn = false;
    for _ in 0..100_000 {
        s = rk4(&body, &s, h);
        let error = PoseError::new(&Body::pose(&s), &body.goal);
        beyond_half_turn |= error.eta < 0.0;
        // what the spring and the mass hold now, and what the damper took
        worst = worst.max((body.energy(&s) + s.dissipated - e0).abs());
    }
    eprintln!("pose spring: books within {worst:e} J of {e0} J over 10 s");
    assert!(worst < 1e-9, "the books are off by {worst} J");
    assert!(
        beyond_half_turn,
        "the run crossed the quaternion's other hemisphere"
    );
    assert!(
        s.dissipated > 0.1 * e0,
        "the damper worked: {} of {e0} J",
        s.dissipated
    );
}

proptest::proptest! {
    /// At random rotations, near half a turn too, the potential is
    /// `2 sin^2(theta/2) a^T K a` for a rotation by `theta` about `a` from
    /// the goal, in either of the quaternion's hemispheres.
    #[test]
    fn the_potential_is_its_closed_form_at_random_rotations(
        axis in proptest::array::uniform3(-1.0f64..1.0),
        angle in proptest::prop_oneof![0.0f64..(2.0 * std::f64::consts::PI),
                                       (std::f64::consts::PI - 1e-7)..(std::f64::consts::PI + 1e-7)],
        goal_angles in proptest::array::uniform3(-3.0f64..3.0),
        k in proptest::array::uniform6(0.1f64..50.0),
        flip in proptest::bool::ANY,
    ) {
        let axis = Vector3::from(axis);
        proptest::prop_assume!(axis.norm() > 1e-3);
        let a = axis.normalize();
        let b = Matrix3::from_fn(|i, j| k[(i * 2 + j) % 6] * if i == j { 1.0 } else { 0.1 });
        let k_oo = b * b.transpose();
        let mut stiffness = Matrix6::zeros();
        stiffness.fixed_view_mut::<3, 3>(3, 3).copy_from(&k_oo);
        let goal = Pose {
            position: Vector3::zeros(),
            orientation: UnitQuaternion::from_euler_angles(goal_angles[0], goal_angles[1], goal_angles[2]),
        };
        let mut q = goal.orientation.into_inner()
            * UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(a), angle).into_inner();
        if flip {
            q = -q;
        }
        let pose = Pose { position: Vector3::zeros(), orientation: UnitQuaternion::new_unchecked(q) };
        let v = PoseError::new(&pose, &goal).potential(&stiffness);
        let closed = 2.0 * (angle / 2.0).sin().powi(2) * a.dot(&(k_oo * a));
        proptest::prop_assert!((v - closed).abs() <= 1e-12 * (1.0 + closed), "{v} vs {closed}");
    }
}
