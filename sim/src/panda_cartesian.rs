//! The task-space experiment on the Franka Emika Panda (N = 3, the flange's
//! translation, Khatib's operational space): the flange tracks a horizontal
//! circle, lowers it onto a table (a stiff one-sided contact) and wipes the
//! table while the impedance varies, then its circle gets a new centre above
//! the table at runtime (a jump of the reference, docs/controller.md §14),
//! all in the scenario FMU's terms ([`Axes`]). The sensed
//! contact force is the controller's `F_ext`.

use crate::contact::Table;
use crate::panda::{at_rest, check_run, drive, model, positive, scenario_name, ArmRun};
use crate::runner::RunResult;
use crate::scenario::{Axes, Schedule, Trajectory};
use crate::ConfigError;
use crate::RobotModelSource;
use tank_impedance_arm::nalgebra::Vector3;
use tank_impedance_arm::{panda, Chain, JointVector};
use tank_impedance_core::{
    build_controller, ControllerConfig, Matrix, RobotModel, Sample, Step, TankParams,
};

const N: usize = panda::DOF;

/// The experiment, as data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianExperiment {
    pub t_end: f64,
    pub dt: f64,
    /// The circle: radius (m) and angular rate (rad/s). It starts at the
    /// flange's start position `p_0` (the ready pose) with its centre
    /// `radius` ahead in x: `x_d = p_0 + r (1 - cos wt, sin wt, 0)`.
    pub radius: f64,
    pub omega: f64,
    /// The table: this far below `p_0`, m, with this contact stiffness, N/m.
    pub table_depth: f64,
    pub table_stiffness: f64,
    /// From `press_time` on, the circle is lowered by `press_depth` (m,
    /// deeper than the table, so the flange presses on it) over
    /// `press_duration` (s, a quintic blend).
    pub press_time: f64,
    pub press_duration: f64,
    pub press_depth: f64,
    /// From `goal_time` on, the circle's centre is `goal_offset` further on
    /// every axis: a new goal at runtime, a jump of the reference (up and
    /// off the table).
    pub goal_time: f64,
    pub goal_offset: f64,
    /// The impedance, every diagonal entry (eq. 22): kg, N s/m, N/m.
    pub lambda: Schedule,
    pub damping: Schedule,
    pub stiffness: Schedule,
    pub tank: TankParams,
    /// The null-space joint damping of the torque map, N m s/rad.
    pub d_ns: f64,
    /// A point mass at the flange the model does not know, kg.
    pub payload: f64,
    /// Where the controller's model comes from: the arm's `Lambda_p`, `mu_p`
    /// at every step (`inputs`), or `Lambda_p(q0)` and `mu = 0`
    /// (`parameters`: frozen). `F_g_p` is an input either way.
    pub model: RobotModelSource,
}

impl Default for CartesianExperiment {
    fn default() -> Self {
        Self {
            t_end: 10.0,
            dt: 1e-3,
            radius: 0.1,
            omega: 2.0,
            table_depth: 0.05,
            table_stiffness: 5e3,
            press_time: 3.0,
            press_duration: 0.5,
            press_depth: 0.1,
            goal_time: 7.0,
            goal_offset: 0.1,
            // the paper's relative amplitudes and frequencies (eq. 22) at a
            // flange: 2 kg, 600 N/m (17 rad/s), damping ratio 0.58
            lambda: Schedule {
                constant: 2.0,
                amplitude: 2.0,
                omega: 0.1,
            },
            damping: Schedule {
                constant: 40.0,
                amplitude: 24.0,
                omega: 1.0,
            },
            stiffness: Schedule {
                constant: 600.0,
                amplitude: 500.0,
                omega: 1.0,
            },
            tank: TankParams {
                t_max: 20.0,
                t_min: 0.1,
                t_0: 1.0,
            },
            d_ns: 2.0,
            payload: 0.0,
            model: RobotModelSource::Inputs,
        }
    }
}

impl CartesianExperiment {
    /// The reference as the scenario FMU shapes it, from the flange's start
    /// position `p_0`: the circle's centre as offsets, no sinusoid on z,
    /// x a quarter period behind y, and the lowering as a shift of z.
    pub fn trajectory(&self, p_0: &Vector3<f64>) -> (Trajectory, Axes<3>) {
        (
            Trajectory {
                amplitude: self.radius,
                omega: self.omega,
                goal_offset: self.goal_offset,
                goal_time: self.goal_time,
            },
            Axes {
                offset: [p_0.x + self.radius, p_0.y, p_0.z],
                scale: [1.0, 1.0, 0.0],
                phase: [-core::f64::consts::FRAC_PI_2, 0.0, 0.0],
                omega_step: 0.0,
                shift: [0.0, 0.0, -self.press_depth],
                shift_time: self.press_time,
                shift_duration: self.press_duration,
            },
        )
    }

    /// The table under the flange at its start position `p_0`.
    pub fn table(&self, p_0: &Vector3<f64>) -> Table {
        Table {
            height: p_0.z - self.table_depth,
            stiffness: self.table_stiffness,
        }
    }

    /// The controller's configuration: the schedules' constant parts, the
    /// paper's tank, and the operational-space inertia of the start pose
    /// (what a constant model would be).
    pub fn controller_config(&self, model: &Chain<N>) -> Result<ControllerConfig<3>, ConfigError> {
        let eye = Matrix::<3>::identity();
        let k = model.kinematics(&panda::ready());
        let os = model
            .operational_space(&k, &JointVector::zeros())
            .ok_or_else(|| ConfigError::new("q0", "the start pose is singular"))?;
        Ok(ControllerConfig::<3> {
            lambda_c: eye * self.lambda.constant,
            d_c: eye * self.damping.constant,
            k_c: eye * self.stiffness.constant,
            tank: self.tank,
            robot: RobotModel {
                lambda: os.lambda,
                mu: Matrix::<3>::zeros(),
            },
            // the table's force is sensed at the sample and booked as held
            // (ForceSensing::Held, the default): the trapezoid the point
            // mass's wall uses measured a larger model error here (docs/panda.md)
            ..Default::default()
        })
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        check_run(self.dt, self.t_end, self.payload)?;
        positive("press_duration", self.press_duration)?;
        if !(self.table_stiffness.is_finite() && self.table_stiffness >= 0.0) {
            return Err(ConfigError::new("table_stiffness", "must be >= 0 N/m"));
        }
        Ok(())
    }
}

/// Runs the task-space experiment: at each sample the controller is told
/// the flange's position and velocity, the reference, the impedance, the
/// sensed contact force, `F_g_p` and (with `model = inputs`) `Lambda_p`,
/// `mu_p` of the arm without its payload, exactly as the `PandaCartesian`
/// FMU outputs them; its force is applied as `J^T F` plus null-space
/// gravity and damping, held over the step, while the arm (with its
/// payload) and the table's contact are integrated.
pub fn run_cartesian(
    ex: &CartesianExperiment,
    run: ArmRun,
    observe: impl FnMut(&Sample<3>, &Step<3>),
) -> Result<RunResult, ConfigError> {
    ex.validate()?;
    let model = model()?;
    let mut cfg = ex.controller_config(&model)?;
    cfg.model_error_gain = run.model_error_gain;
    cfg.actuation_delay = run.actuation.told();
    let mut controller = build_controller(run.kind, &cfg)?;
    let p_0 = model.kinematics(&panda::ready()).tip_origin;
    let mut arm = at_rest(&model, ex.payload, run.substep)?;
    if ex.table_stiffness > 0.0 {
        arm = arm.with_table(ex.table(&p_0));
    }
    let (trajectory, axes) = ex.trajectory(&p_0);
    let eye = Matrix::<3>::identity();
    let scenario = scenario_name("panda-cartesian", ex.model);
    let mut result = RunResult::new(run.kind, &scenario, ex.dt, ex.t_end);
    drive(
        &mut arm,
        &mut controller,
        &mut result,
        run.actuation,
        |t, arm| {
            let (q, dq) = (arm.state.q, arm.state.dq);
            let kin = model.kinematics(&q);
            let os = model.operational_space(&kin, &dq).ok_or_else(|| {
                format!("the flange's Jacobian is singular at t = {t} s: no operational space")
            })?;
            let (x, v) = (kin.tip_origin, os.jacobian * dq);
            let (x_d, v_d, a_d) = trajectory.axes_at(&axes, t);
            let f_ext = arm.contact_force();
            let sample = Sample {
                x,
                f_ext,
                v,
                x_d,
                v_d,
                a_d,
                lambda_d: eye * ex.lambda.at(t),
                d_d: eye * ex.damping.at(t),
                k_d: eye * ex.stiffness.at(t),
                // as PandaCartesian's F_g_p: the model is then exact with
                // null-space motion too (docs/panda.md)
                f_g: os.gravity + os.bias - os.mu * v,
                robot: match ex.model {
                    RobotModelSource::Inputs => Some(RobotModel {
                        lambda: os.lambda,
                        mu: os.mu,
                    }),
                    RobotModelSource::Parameters => None,
                },
                ..Sample::new(t, &cfg, x, v)
            };
            let gravity = model.gravity_torque(&kin);
            Ok((sample, (os, gravity, dq)))
        },
        |(os, gravity, dq), f_tau| os.joint_torque(f_tau, &gravity, &dq, ex.d_ns),
        observe,
    );
    Ok(result.finish())
}
