//! The pose experiment's reference as signals, what the `PoseScenario`
//! FMU outputs: the goal's pose (its orientation a rotation matrix), twist
//! and twist rate, the impedance's time-varying parts, the posture and the
//! push; and what the wrist's sensor reads of the push and the table.

use super::{PoseExperiment, N};
use crate::scenario::signals::quintic_blend as blend;
use nalgebra::{Matrix3, Matrix6, Quaternion, UnitQuaternion, Vector3, Vector6};
use tank_impedance_arm::{panda, Chain, JointVector};
use tank_impedance_core::elementary;
use tank_impedance_core::pose::Pose;

/// Where the flange and the posture start: the reference is relative to it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    /// The flange's position and orientation (a rotation matrix).
    pub p0: Vector3<f64>,
    pub r0: Matrix3<f64>,
    /// The joints' start, and the posture before it moves.
    pub q0: JointVector<N>,
}

impl Start {
    /// The Panda's ready pose.
    pub fn ready(model: &Chain<N>) -> Self {
        let q0 = panda::ready();
        let k = model.kinematics(&q0);
        Self {
            p0: k.tip_origin,
            r0: k.tip_rotation,
            q0,
        }
    }
}

/// The reference at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseReference {
    pub p_d: Vector3<f64>,
    pub r_d: Matrix3<f64>,
    /// Twist and twist rate (base frame): linear, then angular.
    pub v_d: Vector6<f64>,
    pub a_d: Vector6<f64>,
    /// The impedance's time-varying parts: `Lambda_d = Lambda_c + Lambda_v` (eq. 22).
    pub lambda_v: Matrix6<f64>,
    pub d_v: Matrix6<f64>,
    pub k_v: Matrix6<f64>,
    pub q_ns: JointVector<N>,
    /// The push on the flange, `[force; torque]`, base frame.
    pub push: Vector6<f64>,
}

/// What a wrist force sensor reads: the push and the table's force.
pub fn sensed(push: &Vector6<f64>, contact: &Vector3<f64>) -> Vector6<f64> {
    push + Vector6::new(contact.x, contact.y, contact.z, 0.0, 0.0, 0.0)
}

impl PoseExperiment {
    /// The reference at `t` from `start`:
    /// - the goal: a circle of `radius` reached over `ramp` s, the press's
    ///   dip, the new goal's jump; its orientation swinging about a tilted
    ///   vertical axis;
    /// - `Lambda_v` swinging `Lambda_c` by `inertia_swing`, `K_v` the
    ///   stiffness schedules' variable parts, `D_v = 0`;
    /// - joint 1's posture moving over 1 s from `posture_time`;
    /// - the push along x.
    pub fn reference(&self, start: &Start, t: f64) -> PoseReference {
        let (b, b1, b2) = blend(t, 0.0, self.ramp);
        let (s, c) = elementary::sin_cos(self.omega * t);
        let w = self.omega;
        // r b(t) [sin wt, 1 - cos wt, 0] and its derivatives
        let g = Vector3::new(s, 1.0 - c, 0.0);
        let g1 = Vector3::new(w * c, w * s, 0.0);
        let g2 = Vector3::new(-w * w * s, w * w * c, 0.0);
        let r = self.radius;
        let mut p = start.p0 + (g * b) * r;
        if t >= self.goal_time {
            p.z += self.goal_offset;
        }
        let mut v = (g1 * b + g * b1) * r;
        let mut a = (g2 * b + g1 * (2.0 * b1) + g * b2) * r;
        // the press: down, held, up
        let (d0, d1, d2) = blend(t, self.press_time, self.press_ramp);
        let (u0, u1, u2) = blend(t, self.press_time + self.press_hold, self.press_ramp);
        p.z -= self.press_depth * (d0 - u0);
        v.z -= self.press_depth * (d1 - u1);
        a.z -= self.press_depth * (d2 - u2);
        // theta(t) = swing b(t) sin(w_s t) about a tilted vertical axis
        let axis = Vector3::new(0.3, 0.0, 1.0).normalize();
        let ws = self.swing_omega;
        let (ss, cs) = elementary::sin_cos(ws * t);
        let theta = self.swing * b * ss;
        let theta1 = self.swing * (b1 * ss + b * ws * cs);
        let theta2 = self.swing * (b2 * ss + 2.0 * b1 * ws * cs - b * ws * ws * ss);
        let start_orientation = Pose::from_matrix(start.p0, &start.r0).orientation;
        // exp(theta axis) with the elementary functions, the same bits on every platform
        let (sh, ch) = elementary::sin_cos(0.5 * theta);
        let swung = UnitQuaternion::new_unchecked(Quaternion::new(
            ch,
            axis.x * sh,
            axis.y * sh,
            axis.z * sh,
        ));
        let orientation = swung * start_orientation;
        let joined = |l: Vector3<f64>, k: f64| {
            Vector6::new(l.x, l.y, l.z, axis.x * k, axis.y * k, axis.z * k)
        };
        let (kt, kr) = (
            self.stiffness.variable(t),
            self.rotational_stiffness.variable(t),
        );
        let mut q_ns = start.q0;
        q_ns[0] += self.posture_shift * blend(t, self.posture_time, 1.0).0;
        let pushing = t >= self.push_time && t < self.push_time + self.push_duration;
        PoseReference {
            p_d: p,
            r_d: orientation.to_rotation_matrix().into_inner(),
            v_d: joined(v, theta1),
            a_d: joined(a, theta2),
            lambda_v: self.lambda_c()
                * (self.inertia_swing * elementary::sin(self.inertia_omega * t)),
            d_v: Matrix6::zeros(),
            k_v: Matrix6::from_diagonal(&Vector6::new(kt, kt, kt, kr, kr, kr)),
            q_ns,
            push: Vector6::new(
                if pushing { self.push } else { 0.0 },
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
            ),
        }
    }
}
