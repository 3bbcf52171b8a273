//! The Panda under the pose impedance (docs/controller.md §19), natively:
//! the flange follows a circle while its orientation swings about a tilted
//! vertical axis, the translational and rotational stiffness rise and fall
//! while it moves (the conventional controller then generates energy), a
//! sensed wrench pushes it, it presses on a table, the null space's
//! posture moves joint 1, and the goal jumps up at runtime.
//! The controller is told what a torque-controlled arm gives (`q`, `q'`,
//! the flange's pose and Jacobian, `M`, `C q'`, `g`, the wrench) and outputs
//! joint torques within the Panda's bounds and rate.

#[cfg(feature = "files")]
mod rows_csv;
mod summary;
#[cfg(feature = "files")]
pub use rows_csv::write_rows;
pub use summary::{runs, table, PoseSummary};

use crate::arm_plant::ArmPlant;
use crate::contact::Table;
use crate::scenario::signals::quintic_blend as blend;
use crate::scenario::Schedule;
use nalgebra::{Matrix6, UnitQuaternion, Vector3, Vector6};
use tank_impedance_arm::{panda, JointVector};
use tank_impedance_core::limits::{JointLimitSpring, TorqueLimits};
use tank_impedance_core::pose::Pose;
use tank_impedance_core::pose_control::{
    PoseConfig, PoseController, PoseFailure, PoseSample, PoseStep,
};
use tank_impedance_core::TankParams;

const N: usize = panda::DOF;

/// The null space's joint damping, N m s/rad.
pub const POSTURE_DAMPING: f64 = 2.0;

/// The experiment's parameters.
#[derive(Clone, Copy, Debug)]
pub struct PoseExperiment {
    pub t_end: f64,
    pub dt: f64,
    /// The circle's radius (m) and angular frequency (rad/s), reached over
    /// `ramp` s from rest.
    pub radius: f64,
    pub omega: f64,
    pub ramp: f64,
    /// The orientation's swing: amplitude (rad), angular frequency (rad/s).
    pub swing: f64,
    pub swing_omega: f64,
    /// Translational (N/m) and rotational (N m/rad) stiffness, every
    /// diagonal entry: constant + amplitude sin(omega t).
    pub stiffness: Schedule,
    pub rotational_stiffness: Schedule,
    /// The inertias the tank books: kg and kg m^2; the desired ones are
    /// these times `1 + inertia_swing sin(inertia_omega t)`.
    pub mass: f64,
    pub rotational_inertia: f64,
    pub inertia_swing: f64,
    pub inertia_omega: f64,
    /// Damping ratio of the constant impedance.
    pub damping_ratio: f64,
    /// A push: this force along x from `push_time` for `push_duration` s.
    pub push: f64,
    pub push_time: f64,
    pub push_duration: f64,
    /// The table: this far below the flange's start, m, with this contact
    /// stiffness, N/m. From `press_time` the goal is lowered by `press_depth`
    /// (m, deeper than the table, so the flange presses on it) over
    /// `press_ramp` s, held, and raised again over `press_ramp` s from
    /// `press_time + press_hold`. The table's force is sensed (at the
    /// sample) with the push.
    pub table_depth: f64,
    pub table_stiffness: f64,
    pub press_time: f64,
    pub press_ramp: f64,
    pub press_hold: f64,
    pub press_depth: f64,
    /// A new goal at runtime: from `goal_time` on, the goal is `goal_offset`
    /// (m) higher (a jump of the reference).
    pub goal_offset: f64,
    pub goal_time: f64,
    /// The controller's reference shaping (§19): the goal follower's
    /// frequency, rad/s, and the stiffness and damping filter's time
    /// constant, s (0: off).
    pub goal_filter: f64,
    pub impedance_filter: f64,
    /// Joint 1's posture moves by this (rad), smoothly over 1 s from `posture_time`.
    pub posture_shift: f64,
    pub posture_time: f64,
    pub tank: TankParams,
    pub payload: f64,
    /// Whether the controller is given `J' q'` from the model (else it
    /// estimates it, as from a real arm).
    pub exact_jacobian_rate: bool,
    /// The null space's posture stiffness, N m/rad.
    pub posture_stiffness: f64,
    /// The Panda's torque bounds and rate on the output (off: unlimited).
    pub torque_limits: bool,
}

impl Default for PoseExperiment {
    fn default() -> Self {
        Self {
            t_end: 10.0,
            dt: 1e-3,
            radius: 0.1,
            omega: 2.0,
            ramp: 1.0,
            swing: 0.3,
            swing_omega: 1.5,
            stiffness: Schedule {
                constant: 600.0,
                amplitude: 500.0,
                omega: 5.0,
            },
            rotational_stiffness: Schedule {
                constant: 30.0,
                amplitude: 25.0,
                omega: 5.0,
            },
            mass: 2.0,
            rotational_inertia: 0.05,
            inertia_swing: 0.5,
            inertia_omega: 0.5,
            damping_ratio: 0.3,
            push: 10.0,
            // from the stiffness' lowest to its highest: a constant force on a
            // stiffening spring (the conventional controller's storage grows
            // by F^2/2 (1/K_0 - 1/K) more than the port supplies)
            push_time: 4.7,
            push_duration: 3.2,
            table_depth: 0.01,
            table_stiffness: 5e3,
            // pressed while the stiffness rises (its lowest at 2.2 s, its
            // highest at 2.83 s): the stiffening spring, held stretched by
            // the table, stores energy no port supplied
            press_time: 1.95,
            press_ramp: 0.5,
            press_hold: 0.88,
            press_depth: 0.04,
            goal_offset: 0.05,
            goal_time: 8.5,
            goal_filter: 10.0,
            impedance_filter: 0.02,
            posture_shift: 0.3,
            posture_time: 5.0,
            tank: TankParams {
                t_max: 20.0,
                t_min: 0.1,
                t_0: 1.0,
            },
            payload: 0.0,
            exact_jacobian_rate: false,
            posture_stiffness: 10.0,
            torque_limits: true,
        }
    }
}

/// One row of a run: the sample's time and what the controller gave.
#[derive(Clone, Copy, Debug)]
pub struct PoseRow {
    pub t: f64,
    /// The table's force on the flange at the sample, N (sensed).
    pub contact: Vector3<f64>,
    /// The posture requested at the sample.
    pub posture: JointVector<N>,
    pub step: PoseStep<N>,
}

impl PoseExperiment {
    /// The goal at t: pose, twist, twist rate, from the flange's start pose.
    fn goal(&self, start: &Pose, t: f64) -> (Pose, Vector6<f64>, Vector6<f64>) {
        let (b, b1, b2) = blend(t, 0.0, self.ramp);
        let (s, c) = (self.omega * t).sin_cos();
        let w = self.omega;
        // r b(t) [sin wt, 1 - cos wt, 0] and its derivatives
        let g = Vector3::new(s, 1.0 - c, 0.0);
        let g1 = Vector3::new(w * c, w * s, 0.0);
        let g2 = Vector3::new(-w * w * s, w * w * c, 0.0);
        let r = self.radius;
        let mut p = start.position + (g * b) * r;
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
        let (ss, cs) = (ws * t).sin_cos();
        let theta = self.swing * b * ss;
        let theta1 = self.swing * (b1 * ss + b * ws * cs);
        let theta2 = self.swing * (b2 * ss + 2.0 * b1 * ws * cs - b * ws * ws * ss);
        let orientation = UnitQuaternion::from_scaled_axis(axis * theta) * start.orientation;
        let twist = Vector6::new(
            v.x,
            v.y,
            v.z,
            axis.x * theta1,
            axis.y * theta1,
            axis.z * theta1,
        );
        let accel = Vector6::new(
            a.x,
            a.y,
            a.z,
            axis.x * theta2,
            axis.y * theta2,
            axis.z * theta2,
        );
        (
            Pose {
                position: p,
                orientation,
            },
            twist,
            accel,
        )
    }

    /// The desired impedance at t: `Lambda_d` swinging about `Lambda_c`,
    /// `K_d` the schedules, `D_d = D_c` (the constant impedance's damping).
    fn impedance(&self, t: f64) -> (Matrix6<f64>, Matrix6<f64>, Matrix6<f64>) {
        let lambda = self.lambda_c() * (1.0 + self.inertia_swing * (self.inertia_omega * t).sin());
        let k = Matrix6::from_diagonal(&Vector6::new(
            self.stiffness.at(t),
            self.stiffness.at(t),
            self.stiffness.at(t),
            self.rotational_stiffness.at(t),
            self.rotational_stiffness.at(t),
            self.rotational_stiffness.at(t),
        ));
        (lambda, self.d_c(), k)
    }

    /// `Lambda_c`: `mass` on the translation, `rotational_inertia` on the rotation.
    pub fn lambda_c(&self) -> Matrix6<f64> {
        let (m, i) = (self.mass, self.rotational_inertia);
        Matrix6::from_diagonal(&Vector6::new(m, m, m, i, i, i))
    }

    /// `K_c`: the stiffness schedules' constant parts.
    pub fn k_c(&self) -> Matrix6<f64> {
        let (k, r) = (self.stiffness.constant, self.rotational_stiffness.constant);
        Matrix6::from_diagonal(&Vector6::new(k, k, k, r, r, r))
    }

    /// `D_c`: `2 zeta sqrt(k m)` on each axis, for the constant parts.
    pub fn d_c(&self) -> Matrix6<f64> {
        let d = |k: f64, m: f64| 2.0 * self.damping_ratio * (k * m).sqrt();
        let (t, r) = (
            d(self.stiffness.constant, self.mass),
            d(self.rotational_stiffness.constant, self.rotational_inertia),
        );
        Matrix6::from_diagonal(&Vector6::new(t, t, t, r, r, r))
    }

    /// The controller's parameters: with the tank, or conventional (`tank =
    /// false`), with the Panda's torque bounds and rate (unless
    /// `torque_limits` is off) and a joint-limit spring 0.1 rad inside the
    /// URDF's limits.
    pub fn config(&self, tank: bool) -> PoseConfig<N> {
        let limits = panda::limits();
        PoseConfig {
            lambda_c: self.lambda_c(),
            d_c: self.d_c(),
            k_c: self.k_c(),
            tank: tank.then_some(self.tank),
            k_ns: self.posture_stiffness,
            d_ns: POSTURE_DAMPING,
            inertia_floor: 0.1,
            torque: self.torque_limits.then_some(TorqueLimits {
                max: JointVector::<N>::from_fn(|i, _| limits[i].effort),
                rate: panda::MAX_TORQUE_RATE,
            }),
            joint_limits: Some(JointLimitSpring {
                lower: JointVector::<N>::from_fn(|i, _| limits[i].lower),
                upper: JointVector::<N>::from_fn(|i, _| limits[i].upper),
                margin: 0.1,
                stiffness: 20.0,
            }),
            goal_filter: self.goal_filter,
            impedance_filter: self.impedance_filter,
        }
    }

    pub fn controller(&self, tank: bool) -> PoseController<N> {
        PoseController::new(self.config(tank)).expect("the experiment's parameters are valid")
    }

    /// The table under the flange's start position.
    pub fn table(&self, start: &Pose) -> Table {
        Table {
            height: start.position.z - self.table_depth,
            stiffness: self.table_stiffness,
        }
    }

    /// Runs the experiment with the tank or conventionally.
    pub fn run(&self, tank: bool) -> Result<Vec<PoseRow>, PoseFailure> {
        let model = panda::panda(panda::GRAVITY.into()).expect("the Panda");
        let q0 = panda::ready();
        let mut controller = self.controller(tank);
        let flange = |q: &JointVector<N>| {
            let k = model.kinematics(q);
            let orientation = k.tip_orientation();
            (
                Pose {
                    position: k.tip_origin,
                    orientation,
                },
                k,
            )
        };
        let start = flange(&q0).0;
        let mut plant = ArmPlant::new(
            model.with_tip_mass(self.payload),
            JointVector::<N>::zeros(),
            q0,
            JointVector::<N>::zeros(),
        )
        .with_table(self.table(&start));
        let steps = (self.t_end / self.dt).round() as usize;
        let mut rows = Vec::with_capacity(steps + 1);
        for k in 0..=steps {
            let t = k as f64 * self.dt;
            let state = plant.state;
            let (pose, kin) = flange(&state.q);
            let jacobian = model.tip_jacobian(&kin);
            let (goal, goal_twist, goal_accel) = self.goal(&start, t);
            let (lambda_d, d_d, k_d) = self.impedance(t);
            let pushing = t >= self.push_time && t < self.push_time + self.push_duration;
            let push = Vector6::new(
                if pushing { self.push } else { 0.0 },
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
            );
            let contact = plant.contact_force();
            let wrench = push + Vector6::new(contact.x, contact.y, contact.z, 0.0, 0.0, 0.0);
            let mut posture = q0;
            posture[0] += self.posture_shift * blend(t, self.posture_time, 1.0).0;
            let sample = PoseSample {
                t,
                q: state.q,
                dq: state.dq,
                pose,
                jacobian,
                mass: model.mass_matrix(&kin),
                coriolis: model.coriolis_matrix(&kin, &state.dq) * state.dq,
                gravity: model.gravity_torque(&kin),
                wrench,
                goal,
                goal_twist,
                goal_accel,
                lambda_d,
                d_d,
                k_d,
                posture,
                jacobian_rate_dq: self
                    .exact_jacobian_rate
                    .then(|| model.tip_jacobian_rate(&kin, &state.dq) * state.dq),
            };
            let step = controller.evaluate(&sample, self.dt)?;
            controller.commit(&step);
            rows.push(PoseRow {
                t,
                contact,
                posture,
                step,
            });
            if k == steps {
                break;
            }
            // the table acts inside the plant's integration; the push is held
            let applied = step.tau + jacobian.transpose() * push;
            plant
                .step(&applied, self.dt)
                .map_err(|_| PoseFailure::NotFinite { t })?;
        }
        Ok(rows)
    }
}
