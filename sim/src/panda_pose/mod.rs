//! The Panda under the pose impedance (docs/controller.md §19), natively:
//! the flange follows a circle while its orientation swings about a tilted
//! vertical axis, the translational and rotational stiffness rise and fall
//! while it moves (the conventional controller then generates energy), a
//! sensed wrench pushes it, it presses on a table, the null space's
//! posture moves joint 1, and the goal jumps up at runtime.
//! The controller is told what a torque-controlled arm gives (`q`, `q'`,
//! the flange's pose and Jacobian, `M`, `C q'`, `g`, the wrench) and outputs
//! joint torques within the Panda's bounds and rate.

mod reference;
#[cfg(feature = "files")]
mod rows_csv;
mod summary;
pub use reference::{sensed, PoseReference, Start};
#[cfg(feature = "files")]
pub use rows_csv::write_rows;
pub use summary::{runs, table, PoseSummary};

use crate::arm_plant::ArmPlant;
use crate::contact::Table;
use crate::scenario::Schedule;
use nalgebra::{Matrix6, Vector3, Vector6};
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
    /// The model-error observer's gain (0: off).
    pub model_error_gain: f64,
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
    /// The arm's longest RK4 sub-step, s (`crate::DEFAULT_SUBSTEP`).
    pub substep: f64,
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
            model_error_gain: 0.0,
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
            substep: crate::DEFAULT_SUBSTEP,
        }
    }
}

/// One row of a run: the sample's time and what the controller gave.
#[derive(Clone, Copy, Debug)]
pub struct PoseRow {
    pub t: f64,
    /// The arm's state at the sample.
    pub q: JointVector<N>,
    pub dq: JointVector<N>,
    /// What the arm held over the step from the sample: the torque plus
    /// the push through the Jacobian (zero at the last sample).
    pub applied: JointVector<N>,
    /// The table's force on the flange at the sample, N (sensed).
    pub contact: Vector3<f64>,
    /// The posture requested at the sample.
    pub posture: JointVector<N>,
    pub step: PoseStep<N>,
}

impl PoseExperiment {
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
            model_error_gain: self.model_error_gain,
        }
    }

    pub fn controller(&self, tank: bool) -> PoseController<N> {
        PoseController::new(self.config(tank)).expect("the experiment's parameters are valid")
    }

    /// The table under the flange's start position `p0`.
    pub fn table(&self, p0: &Vector3<f64>) -> Table {
        Table {
            height: p0.z - self.table_depth,
            stiffness: self.table_stiffness,
        }
    }

    /// Runs the experiment with the tank or conventionally, as the SSP
    /// package's FMUs run it: the arm's pose read through its rotation
    /// matrix, the reference as the scenario FMU gives it (`R_d`, the
    /// impedance's variable parts), and time as a master adds it up.
    pub fn run(&self, tank: bool) -> Result<Vec<PoseRow>, PoseFailure> {
        let model = panda::panda(panda::GRAVITY.into()).expect("the Panda");
        let start = Start::ready(&model);
        let cfg = self.config(tank);
        let mut controller = self.controller(tank);
        let mut plant = ArmPlant::new(
            model.with_tip_mass(self.payload),
            JointVector::<N>::zeros(),
            start.q0,
            JointVector::<N>::zeros(),
        )
        .with_table(self.table(&start.p0));
        plant
            .set_substep(self.substep)
            .expect("the experiment's sub-step is in range");
        let steps = (self.t_end / self.dt).round() as usize;
        let mut rows = Vec::with_capacity(steps + 1);
        let mut t = 0.0;
        for k in 0..=steps {
            let state = plant.state;
            let kin = model.kinematics(&state.q);
            let jacobian = model.tip_jacobian(&kin);
            let r = self.reference(&start, t);
            let contact = plant.contact_force();
            let sample = PoseSample {
                t,
                q: state.q,
                dq: state.dq,
                pose: Pose::from_matrix(kin.tip_origin, &kin.tip_rotation),
                jacobian,
                mass: model.mass_matrix(&kin),
                coriolis: model.coriolis_matrix(&kin, &state.dq) * state.dq,
                gravity: model.gravity_torque(&kin),
                wrench: sensed(&r.push, &contact),
                goal: Pose::from_matrix(r.p_d, &r.r_d),
                goal_twist: r.v_d,
                goal_accel: r.a_d,
                // (22): the constant parts plus the variable parts
                lambda_d: cfg.lambda_c + r.lambda_v,
                d_d: cfg.d_c + r.d_v,
                k_d: cfg.k_c + r.k_v,
                posture: r.q_ns,
                jacobian_rate_dq: self
                    .exact_jacobian_rate
                    .then(|| model.tip_jacobian_rate(&kin, &state.dq) * state.dq),
            };
            let step = controller.evaluate(&sample, self.dt)?;
            controller.commit(&step);
            // the table acts inside the plant's integration; the push is
            // held, on the joints through the Jacobian at the sample
            let applied = if k == steps {
                JointVector::zeros()
            } else {
                step.tau + jacobian.transpose() * r.push
            };
            rows.push(PoseRow {
                t,
                q: state.q,
                dq: state.dq,
                applied,
                contact,
                posture: r.q_ns,
                step,
            });
            if k == steps {
                break;
            }
            plant
                .step(&applied, self.dt)
                .map_err(|_| PoseFailure::NotFinite { t })?;
            t += self.dt;
        }
        Ok(rows)
    }
}
