//! The joint-space experiment on the Franka Emika Panda (eq. 11 with a
//! configuration-dependent model): each joint tracks a sinusoid about the
//! ready pose under the paper's time-varying impedance scaled to a joint,
//! the controller told the arm's `M(q)`, `C(q, q')` every step (or a model
//! frozen at the start pose), the arm possibly carrying a payload the model
//! does not know.

use crate::arm_plant::ArmPlant;
use crate::runner::{Actuation, RunResult, DIVERGENCE_LIMIT};
use crate::scenario::{Axes, Schedule, Trajectory};
use crate::ConfigError;
use crate::RobotModelSource;
use tank_impedance_arm::{panda, Chain, JointVector};
use tank_impedance_core::{
    build_controller, AnyController, ControllerConfig, ControllerKind, Matrix, RobotModel, Sample,
    Step, TankParams, Vector,
};

const N: usize = panda::DOF;

/// The experiment, as data: what the native runner, the FMUs' wiring and
/// the docs share.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointExperiment {
    pub t_end: f64,
    pub dt: f64,
    /// `q_d,i = q_ready,i + amplitude sin(omega_i t)`, `omega_i = omega +
    /// omega_step i` (rad, rad/s).
    pub amplitude: f64,
    pub omega: f64,
    pub omega_step: f64,
    /// The paper's schedules (eq. 22), scaled to a joint: inertia 1 kg m^2,
    /// stiffness 120 N m/rad (natural frequency 11 rad/s), damping 10 N m s/rad.
    pub lambda: Schedule,
    pub damping: Schedule,
    pub stiffness: Schedule,
    pub tank: TankParams,
    /// An external torque on every joint from `disturbance_time` on, N m
    /// (the paper's step force, scaled): sensed, and held over each step.
    pub disturbance: f64,
    pub disturbance_time: f64,
    /// A point mass at the flange the model does not know, kg.
    pub payload: f64,
    /// Where the controller's model comes from: the arm's `M`, `C` at every
    /// step (`inputs`), or `M(q0)` and `C = 0` (`parameters`: frozen).
    pub model: RobotModelSource,
}

impl Default for JointExperiment {
    fn default() -> Self {
        Self {
            t_end: 10.0,
            dt: 1e-3,
            amplitude: 0.2,
            omega: 1.0,
            omega_step: 0.15,
            // the paper's 10 + 10 sin(0.1 t), 1 + 0.6 sin t, 12 + 10 sin t:
            // the same relative amplitudes and frequencies
            lambda: Schedule {
                constant: 1.0,
                amplitude: 1.0,
                omega: 0.1,
            },
            damping: Schedule {
                constant: 10.0,
                amplitude: 6.0,
                omega: 1.0,
            },
            stiffness: Schedule {
                constant: 120.0,
                amplitude: 100.0,
                omega: 1.0,
            },
            tank: TankParams {
                t_max: 20.0,
                t_min: 0.1,
                t_0: 1.0,
            },
            disturbance: 5.0,
            disturbance_time: 2.0,
            payload: 0.0,
            model: RobotModelSource::Inputs,
        }
    }
}

impl JointExperiment {
    /// The reference as the scenario FMU shapes it: the amplitude and base
    /// frequency, and per joint the ready pose as offset and the frequency
    /// step.
    pub fn trajectory(&self) -> (Trajectory, Axes<N>) {
        (
            Trajectory {
                amplitude: self.amplitude,
                omega: self.omega,
                goal_offset: 0.0,
                goal_time: 0.0,
            },
            Axes {
                offset: panda::READY,
                omega_step: self.omega_step,
                ..Default::default()
            },
        )
    }

    /// The reference at `t`: position, velocity, acceleration of every joint.
    pub fn reference(&self, t: f64) -> (JointVector<N>, JointVector<N>, JointVector<N>) {
        let (trajectory, axes) = self.trajectory();
        trajectory.axes_at(&axes, t)
    }

    /// The external joint torque at `t`.
    pub fn tau_ext(&self, t: f64) -> JointVector<N> {
        JointVector::repeat(if t >= self.disturbance_time {
            self.disturbance
        } else {
            0.0
        })
    }

    /// The controller's configuration: the schedules' constant parts, the
    /// paper's tank, and the model of the start pose (what a constant model
    /// would be).
    pub fn controller_config(&self, model: &Chain<N>) -> ControllerConfig<N> {
        let eye = Matrix::<N>::identity();
        let k = model.kinematics(&panda::ready());
        ControllerConfig::<N> {
            lambda_c: eye * self.lambda.constant,
            d_c: eye * self.damping.constant,
            k_c: eye * self.stiffness.constant,
            tank: self.tank,
            robot: RobotModel {
                lambda: model.mass_matrix(&k),
                mu: Matrix::<N>::zeros(),
            },
            ..Default::default()
        }
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        check_run(self.dt, self.t_end, self.payload)
    }
}

/// What to run on an arm experiment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmRun {
    pub kind: ControllerKind,
    pub model_error_gain: f64,
    /// How late the arm holds each force (docs/controller.md §16).
    pub actuation: Actuation,
    /// The arm's longest RK4 sub-step, s ([`crate::DEFAULT_SUBSTEP`], or
    /// [`crate::REFERENCE_SUBSTEP`] for the reference integrator).
    pub substep: f64,
}

impl ArmRun {
    /// `kind` without a model-error observer, its forces held as the master
    /// orders them, the arm at the default sub-step.
    pub fn new(kind: ControllerKind) -> Self {
        Self {
            kind,
            model_error_gain: 0.0,
            actuation: Actuation::default(),
            substep: crate::DEFAULT_SUBSTEP,
        }
    }
}

/// One parameter set of both Panda experiments: where the controller's
/// model comes from and the payload it does not know. The SSP packages'
/// sets, the native runs of `./run-paper.sh` and docs/panda.md's tables are
/// these (`tank-impedance sets` prints them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmSet {
    /// The set's name in the SSP packages (`inputs-payload1`).
    pub name: &'static str,
    pub model: RobotModelSource,
    /// kg at the flange.
    pub payload: f64,
}

impl ArmSet {
    /// The model's name in file names and tables: `inputs` or `frozen`.
    pub fn model_name(&self) -> &'static str {
        match self.model {
            RobotModelSource::Inputs => "inputs",
            RobotModelSource::Parameters => "frozen",
        }
    }
}

/// The Panda's four parameter sets, `inputs` first (the one the SSP packages
/// bind).
pub const SETS: [ArmSet; 4] = [
    ArmSet {
        name: "inputs",
        model: RobotModelSource::Inputs,
        payload: 0.0,
    },
    ArmSet {
        name: "frozen",
        model: RobotModelSource::Parameters,
        payload: 0.0,
    },
    ArmSet {
        name: "inputs-payload1",
        model: RobotModelSource::Inputs,
        payload: 1.0,
    },
    ArmSet {
        name: "frozen-payload1",
        model: RobotModelSource::Parameters,
        payload: 1.0,
    },
];

/// Runs the joint-space experiment: at each sample the controller is told
/// the arm's state, the reference, the impedance, `g(q)` and (with
/// `model = inputs`) `M(q)`, `C(q, q')` of the arm without its payload; its
/// torque is held over the step while the arm (with its payload) is
/// integrated. `observe` sees every sample and step.
pub fn run_joints(
    ex: &JointExperiment,
    run: ArmRun,
    observe: impl FnMut(&Sample<N>, &Step<N>),
) -> Result<RunResult, ConfigError> {
    ex.validate()?;
    let model = model()?;
    let mut cfg = ex.controller_config(&model);
    cfg.model_error_gain = run.model_error_gain;
    cfg.actuation_delay = run.actuation.told();
    let mut controller = build_controller(run.kind, &cfg)?;
    let mut arm = at_rest(&model, ex.payload, run.substep)?;
    let eye = Matrix::<N>::identity();
    let scenario = scenario_name("panda-joints", ex.model);
    let mut result = RunResult::new(run.kind, &scenario, ex.dt, ex.t_end);
    drive(
        &mut arm,
        &mut controller,
        &mut result,
        run.actuation,
        |t, arm| {
            let (q, dq) = (arm.state.q, arm.state.dq);
            let kin = model.kinematics(&q);
            let (x_d, v_d, a_d) = ex.reference(t);
            let tau_ext = ex.tau_ext(t);
            let sample = Sample {
                x: q,
                f_ext: tau_ext,
                v: dq,
                x_d,
                v_d,
                a_d,
                lambda_d: eye * ex.lambda.at(t),
                d_d: eye * ex.damping.at(t),
                k_d: eye * ex.stiffness.at(t),
                f_g: model.gravity_torque(&kin),
                robot: match ex.model {
                    RobotModelSource::Inputs => Some(RobotModel {
                        lambda: model.mass_matrix(&kin),
                        mu: model.coriolis_matrix(&kin, &dq),
                    }),
                    RobotModelSource::Parameters => None,
                },
                ..Sample::new(t, &cfg, q, dq)
            };
            Ok((sample, tau_ext))
        },
        |tau_ext, f_tau| f_tau + tau_ext,
        observe,
    );
    Ok(result.finish())
}

/// The Panda as the controller is told it is: its URDF, gravity along -z.
pub fn model() -> Result<Chain<N>, ConfigError> {
    panda::panda(panda::GRAVITY.into()).map_err(|e| ConfigError::new("urdf", e.to_string()))
}

/// The arm of both experiments: the model with `payload` kg at the flange,
/// no friction, at rest in the ready pose, integrated in sub-steps of at
/// most `substep` s.
pub(crate) fn at_rest(
    model: &Chain<N>,
    payload: f64,
    substep: f64,
) -> Result<ArmPlant<N>, ConfigError> {
    let mut arm = ArmPlant::new(
        model.with_tip_mass(payload),
        JointVector::zeros(),
        panda::ready(),
        JointVector::zeros(),
    );
    arm.set_substep(substep)
        .map_err(|e| ConfigError::new("substep", e.to_string()))?;
    Ok(arm)
}

/// What both arm experiments check of a run: positive `dt` and `t_end`, a
/// payload of at least 0 kg.
pub(crate) fn check_run(dt: f64, t_end: f64, payload: f64) -> Result<(), ConfigError> {
    positive("dt", dt)?;
    positive("t_end", t_end)?;
    if !(payload.is_finite() && payload >= 0.0) {
        return Err(ConfigError::new("payload", "must be >= 0 kg"));
    }
    Ok(())
}

pub(crate) fn positive(name: &str, v: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(ConfigError::new(name, format!("must be positive, got {v}")))
    }
}

/// The scenario name of an arm experiment's summary: `base`, or
/// `base-frozen` with the model frozen at the start pose.
pub(crate) fn scenario_name(base: &str, model: RobotModelSource) -> String {
    match model {
        RobotModelSource::Inputs => base.to_string(),
        RobotModelSource::Parameters => format!("{base}-frozen"),
    }
}

/// The loop both arm experiments share, as a co-simulation master runs it
/// (at the result's `dt` until its `t_end`):
/// at each sample `sense` tells the controller the arm's state (and keeps
/// what `actuate` needs), the controller's step is observed and recorded,
/// and `actuate`'s joint torques are held over the step while the arm is
/// integrated. Time is the running sum of the steps. A controller error, a
/// loop that leaves the finite numbers or `|e| > DIVERGENCE_LIMIT`, and a
/// state `sense` cannot describe stop the run.
#[allow(clippy::too_many_arguments)]
pub(crate) fn drive<const M: usize, C>(
    arm: &mut ArmPlant<N>,
    controller: &mut AnyController<M>,
    result: &mut RunResult,
    actuation: Actuation,
    mut sense: impl FnMut(f64, &ArmPlant<N>) -> Result<(Sample<M>, C), String>,
    mut actuate: impl FnMut(C, &Vector<M>) -> JointVector<N>,
    mut observe: impl FnMut(&Sample<M>, &Step<M>),
) {
    let dt = result.summary.dt;
    let steps = (result.summary.t_end / dt).round() as usize;
    let mut t = 0.0;
    let mut actuator = actuation.actuator::<M>();
    for k in 0..=steps {
        let (sample, kept) = match sense(t, arm) {
            Ok(s) => s,
            Err(why) => {
                result.stop(Some(t), why);
                break;
            }
        };
        let step = match controller.evaluate(&sample, dt) {
            Ok(step) => step,
            Err(err) => {
                result.stop(Some(t), err.to_string());
                break;
            }
        };
        observe(&sample, &step);
        result.record(&step);
        let finite = step
            .e()
            .iter()
            .chain(step.f_tau().iter())
            .all(|v| v.is_finite());
        if !finite || step.e().amax() > DIVERGENCE_LIMIT {
            result.stop(
                Some(t),
                format!("the arm left the finite numbers or |e| > {DIVERGENCE_LIMIT} at t = {t} s"),
            );
            break;
        }
        if k == steps {
            break;
        }
        if let Err(e) = arm.step(&actuate(kept, &actuator.hold(step.f_tau())), dt) {
            result.stop(None, e.to_string());
            break;
        }
        controller.commit(&step);
        t += dt;
    }
}
