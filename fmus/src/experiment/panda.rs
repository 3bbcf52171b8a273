//! The Panda experiments as systems of three FMUs: a scenario FMU (the
//! reference shaped per axis, the impedance schedules, the external force),
//! a controller FMU with `robot_model = inputs` (or `parameters`: frozen),
//! and the arm FMU, wired as docs/panda.md says. A master that follows them
//! in the native runner's order reproduces `sim::panda::run_joints` and
//! `sim::panda_cartesian::run_cartesian` bit for bit.

use super::{Experiment, Value, Values, Wiring, CONTROLLER, PLANT, REFERENCE, SCENARIO};
use crate::adapter::table_of;
use crate::{ControllerFmu, PandaCartesianFmu, PandaJointsFmu, ScenarioFmu};
use tank_impedance_arm::panda;
use tank_impedance_core::{Choice, ControllerConfig, Matrix, TankUpdate};
use tank_impedance_sim::panda::{model, ArmRun, JointExperiment};
use tank_impedance_sim::panda_cartesian::CartesianExperiment;
use tank_impedance_sim::scenario::{Axes, ForceKind, Schedule, Trajectory};
use tank_impedance_sim::ConfigError;
use tank_impedance_sim::RobotModelSource;

use Value::{Integer, Real};

/// The scenario FMU's values for `trajectory`, `axes`, the schedules of
/// `Lambda_d`, `D_d`, `K_d` and a
/// step of `force` from `force_time` (none at 0).
fn scenario<const N: usize>(
    trajectory: &Trajectory,
    axes: &Axes<N>,
    [lambda, damping, stiffness]: [Schedule; 3],
    force: f64,
    force_time: f64,
) -> Result<Values, ConfigError> {
    let mut s = Values::new(table_of::<ScenarioFmu<N>>(), SCENARIO);
    s.set("trajectory.amplitude", Real(trajectory.amplitude))?;
    s.set("trajectory.omega", Real(trajectory.omega))?;
    s.set("trajectory.goal_offset", Real(trajectory.goal_offset))?;
    s.set("trajectory.goal_time", Real(trajectory.goal_time))?;
    s.set_each("trajectory.offset", &axes.offset)?;
    s.set_each("trajectory.scale", &axes.scale)?;
    s.set_each("trajectory.phase", &axes.phase)?;
    s.set("trajectory.omega_step", Real(axes.omega_step))?;
    s.set_each("trajectory.shift", &axes.shift)?;
    s.set("trajectory.shift_time", Real(axes.shift_time))?;
    s.set("trajectory.shift_duration", Real(axes.shift_duration))?;
    for (key, sched) in [("Lambda", lambda), ("D", damping), ("K", stiffness)] {
        s.set(&format!("impedance.{key}.constant"), Real(sched.constant))?;
        s.set(&format!("impedance.{key}.amplitude"), Real(sched.amplitude))?;
        s.set(&format!("impedance.{key}.omega"), Real(sched.omega))?;
    }
    let kind = if force != 0.0 {
        ForceKind::Step
    } else {
        ForceKind::None
    };
    s.set("force.kind_code", Integer(kind.code()))?;
    s.set("force.magnitude", Real(force))?;
    s.set("force.time", Real(force_time))?;
    Ok(s)
}

/// The controller FMU's values for `cfg` (its robot model is the frozen
/// one), `run` and the model's source.
fn controller<const N: usize>(
    cfg: &ControllerConfig<N>,
    run: ArmRun,
    model: RobotModelSource,
    dt: f64,
) -> Result<Values, ConfigError> {
    let mut c = Values::new(table_of::<ControllerFmu<N>>(), CONTROLLER);
    let row_major = |m: &Matrix<N>| -> Vec<f64> {
        (0..N)
            .flat_map(|i| (0..N).map(move |j| m[(i, j)]))
            .collect()
    };
    c.set("controller_code", Integer(run.kind.code()))?;
    c.set("tank_update_code", Integer(TankUpdate::Exact.code()))?;
    c.set_each("Lambda_c", &row_major(&cfg.lambda_c))?;
    c.set_each("D_c", &row_major(&cfg.d_c))?;
    c.set_each("K_c", &row_major(&cfg.k_c))?;
    c.set("T_max", Real(cfg.tank.t_max))?;
    c.set("T_min", Real(cfg.tank.t_min))?;
    c.set("T_0", Real(cfg.tank.t_0))?;
    c.set_each("Lambda", &row_major(&cfg.robot.lambda))?;
    c.set_each("mu", &row_major(&cfg.robot.mu))?;
    c.set("inertia_floor", Real(cfg.inertia_floor))?;
    c.set("step_size_hint", Real(dt))?;
    c.set("h_max", Real(cfg.h_max))?;
    c.set("model_error_gain", Real(run.model_error_gain))?;
    c.set("force_sensing_code", Integer(cfg.force_sensing.code()))?;
    c.set("robot_model_code", Integer(model.code()))?;
    Ok(c)
}

/// One wire: (from, its output, to, its input).
type Wire = (&'static str, &'static str, &'static str, &'static str);

/// An arm experiment of `(t_end, dt)`: the scenario's reference into the
/// controller, then `wires` in order.
fn assemble(
    n: usize,
    (t_end, dt): (f64, f64),
    [s, c, p]: [Values; 3],
    wires: &[Wire],
) -> Experiment {
    let mut wiring = Wiring::new([&s, &c, &p]);
    for signal in REFERENCE {
        wiring.wire(SCENARIO, signal, CONTROLLER, signal);
    }
    for &(from, out, to, input) in wires {
        wiring.wire(from, out, to, input);
    }
    Experiment {
        t_end,
        dt,
        dof: n,
        connections: wiring.wires,
        components: vec![s.done(), c.done(), p.done()],
    }
}

impl Experiment {
    /// The joint-space experiment: `ImpedanceScenario7`,
    /// `TankImpedanceController7`, `PandaJoints`.
    pub fn panda_joints(ex: &JointExperiment, run: ArmRun) -> Result<Self, ConfigError> {
        ex.validate()?;
        const N: usize = panda::DOF;
        let mut cfg = ex.controller_config(&model()?);
        cfg.model_error_gain = run.model_error_gain;
        let (trajectory, axes) = ex.trajectory();
        let schedules = [ex.lambda, ex.damping, ex.stiffness];
        let s = scenario::<N>(
            &trajectory,
            &axes,
            schedules,
            ex.disturbance,
            ex.disturbance_time,
        )?;
        let c = controller::<N>(&cfg, run, ex.model, ex.dt)?;
        let mut p = Values::new(table_of::<PandaJointsFmu>(), PLANT);
        p.set("payload", Real(ex.payload))?;
        // the sensed external torque goes to both
        Ok(assemble(
            N,
            (ex.t_end, ex.dt),
            [s, c, p],
            &[
                (SCENARIO, "F_ext", CONTROLLER, "F_ext"),
                (PLANT, "q", CONTROLLER, "x"),
                (PLANT, "dq", CONTROLLER, "v"),
                (PLANT, "M", CONTROLLER, "Lambda_m"),
                (PLANT, "C", CONTROLLER, "mu_m"),
                (PLANT, "g", CONTROLLER, "F_g"),
                (CONTROLLER, "F_tau", PLANT, "tau"),
                (SCENARIO, "F_ext", PLANT, "tau_ext"),
            ],
        ))
    }

    /// The task-space experiment: `ImpedanceScenario3`,
    /// `TankImpedanceController3`, `PandaCartesian` with its table.
    pub fn panda_cartesian(ex: &CartesianExperiment, run: ArmRun) -> Result<Self, ConfigError> {
        ex.validate()?;
        const N: usize = 3;
        let arm = model()?;
        let mut cfg = ex.controller_config(&arm)?;
        cfg.model_error_gain = run.model_error_gain;
        let p_0 = arm.kinematics(&panda::ready()).tip_origin;
        let (trajectory, axes) = ex.trajectory(&p_0);
        let schedules = [ex.lambda, ex.damping, ex.stiffness];
        let s = scenario::<N>(&trajectory, &axes, schedules, 0.0, 0.0)?;
        let c = controller::<N>(&cfg, run, ex.model, ex.dt)?;
        let mut p = Values::new(table_of::<PandaCartesianFmu>(), PLANT);
        p.set("payload", Real(ex.payload))?;
        p.set("D_ns", Real(ex.d_ns))?;
        let table = ex.table(&p_0);
        p.set("table.height", Real(table.height))?;
        p.set("table.stiffness", Real(table.stiffness))?;
        Ok(assemble(
            N,
            (ex.t_end, ex.dt),
            [s, c, p],
            &[
                (PLANT, "p", CONTROLLER, "x"),
                (PLANT, "dp", CONTROLLER, "v"),
                (PLANT, "Lambda_p", CONTROLLER, "Lambda_m"),
                (PLANT, "mu_p", CONTROLLER, "mu_m"),
                (PLANT, "F_g_p", CONTROLLER, "F_g"),
                (PLANT, "F_contact", CONTROLLER, "F_ext"),
                (CONTROLLER, "F_tau", PLANT, "F"),
            ],
        ))
    }
}
