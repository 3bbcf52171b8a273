//! `TankImpedanceController`: the controller core as an FMU.

use crate::adapter::{
    axis, choice_code, choose, entry, enum_type, identifier, input, output, param, restore_state,
    save_state, Adapter,
};
use crate::units::units;
use fmi_layer::{
    Causality, MatVar, Model, ModelError, Notice, Table, Values, Var, VarSpec, VecVar,
};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use tank_impedance_core::numbers::Human;
use tank_impedance_core::{
    build_controller, AnyController, ControllerConfig, ControllerKind, ControllerState,
    ForceSensing, Matrix, RobotModel, RobotModelSource, Sample, Step, TankLow, TankParams,
    TankUpdate, MAX_ACTUATION_DELAY,
};

/// Value references of the controller FMU.
#[derive(Clone, Copy, Debug)]
pub(super) struct Vars<const N: usize> {
    controller: Var,
    tank_update: Var,
    lambda_c: MatVar<N>,
    d_c: MatVar<N>,
    k_c: MatVar<N>,
    t_max: Var,
    t_min: Var,
    t_0: Var,
    lambda: MatVar<N>,
    mu: MatVar<N>,
    f_max: Var,
    inertia_floor: Var,
    step_size_hint: Var,
    x: VecVar<N>,
    v: VecVar<N>,
    f_ext: VecVar<N>,
    x_d: VecVar<N>,
    v_d: VecVar<N>,
    a_d: VecVar<N>,
    lambda_v: MatVar<N>,
    d_v: MatVar<N>,
    k_v: MatVar<N>,
    f_g: VecVar<N>,
    f_tau: VecVar<N>,
    e: VecVar<N>,
    tank: Var,
    x_t: Var,
    sigma: Var,
    valve: Var,
    p_tank: Var,
    margin: Var,
    h_max: Var,
    model_error_gain: Var,
    model_error_energy: Var,
    model_error_force: VecVar<N>,
    force_sensing: Var,
    controller_code: Var,
    tank_update_code: Var,
    force_sensing_code: Var,
    reference_energy: Var,
    robot_model: Var,
    robot_model_code: Var,
    lambda_m: MatVar<N>,
    mu_m: MatVar<N>,
    actuation_delay: Var,
}

/// The paper's section 5 values are the start values.
fn table<const N: usize>() -> (Table, Vars<N>) {
    let u = units(N);
    let mut t = Table::new(
        &identifier("TankImpedanceController", N),
        &identifier("TankImpedanceController", N),
        &format!(
            "Time-varying impedance controller with an energy tank ({N} DOF): computes the robot force F_tau that makes \
             the robot behave like Lambda_d(t) e'' + D_d(t) e' + K_d(t) e = F_ext while the tank keeps the loop passive"
        ),
    );
    t.default_experiment = (0.0, 100.0, 1e-3);
    let kinds = t.enum_type(enum_type::<ControllerKind>());
    let updates = t.enum_type(enum_type::<TankUpdate>());
    let controller = t.scalar(
        "controller",
        VarSpec::enumeration(
            kinds,
            3,
            "Controller: conventional, quadratic or exponential tank",
        ),
    );
    let tank_update = t.scalar(
        "tank_update",
        VarSpec::enumeration(
            updates,
            1,
            "Tank update: exact bookkeeping or the paper's ODE",
        ),
    );
    // the start values are the core's defaults
    let d = ControllerConfig::<N>::default();
    let mat = |t: &mut Table, name: &str, unit, m: &Matrix<N>, desc: &str| {
        t.matrix::<N>(name, |i, j| param(unit, m[(i, j)], &entry(desc, N, i, j)))
    };
    let lambda_c = mat(
        &mut t,
        "Lambda_c",
        Some(u.inertia),
        &d.lambda_c,
        "Constant part of the desired inertia (eq. 22), SPD",
    );
    let d_c = mat(
        &mut t,
        "D_c",
        Some(u.damping),
        &d.d_c,
        "Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank",
    );
    let k_c = mat(
        &mut t,
        "K_c",
        Some(u.stiffness),
        &d.k_c,
        "Constant part of the desired stiffness (eq. 22), PSD",
    );
    let t_max = t.scalar(
        "T_max",
        param(
            Some("J"),
            d.tank.t_max,
            "Tank capacity: energy beyond it is dissipated (eq. 8)",
        )
        .min(0.0),
    );
    let t_min = t.scalar(
        "T_min",
        param(
            Some("J"),
            d.tank.t_min,
            "Tank reserve (eq. 26): the valve plans each step to keep T >= T_min; with an exact robot model T undershoots it by at most 25 % of T_min (docs/controller.md 6), and under model error or actuator saturation T can go lower, even negative",
        )
        .min(0.0),
    );
    let t_0 = t.scalar(
        "T_0",
        param(
            Some("J"),
            d.tank.t_0,
            "Initial tank energy, in [0, T_max]; below T_min the valve stays closed until the damper has refilled the tank",
        )
        .min(0.0),
    );
    let lambda = mat(
        &mut t,
        "Lambda",
        Some(u.inertia),
        &d.robot.lambda,
        "Robot inertia used for compensation (eq. 29), SPD",
    );
    let mu = mat(
        &mut t,
        "mu",
        Some(u.damping),
        &d.robot.mu,
        "Robot damping/Coriolis matrix used for compensation (eq. 29)",
    );
    let f_max = t.scalar(
        "F_max",
        param(
            Some(u.force),
            NO_FORCE_LIMIT,
            "Actuator limit per component of F_tau (1e300 or more, the default, or INF: unlimited)",
        )
        .min(0.0)
        .allow_infinite(),
    );
    let inertia_floor = t.scalar(
        "inertia_floor",
        param(None, d.inertia_floor, "Smallest realised desired inertia, as a fraction of the smallest eigenvalue of Lambda_c (tank controllers)").min(0.0).max(1.0),
    );
    let step_size_hint = t.scalar(
        "step_size_hint",
        param(Some("s"), 1e-3, "Communication step the tank plans its first step for; later steps plan for the previous step's size").min(0.0),
    );
    let vec_in = |t: &mut Table, name: &str, unit, desc: &str| {
        t.vector::<N>(name, |i| input(unit, 0.0, &axis(desc, N, i)))
    };
    let x = vec_in(&mut t, "x", Some(u.position), "Measured robot position");
    let v = vec_in(&mut t, "v", Some(u.velocity), "Measured robot velocity");
    let f_ext = vec_in(&mut t, "F_ext", Some(u.force), "Measured external force");
    let x_d = vec_in(&mut t, "x_d", Some(u.position), "Desired position");
    let v_d = vec_in(&mut t, "v_d", Some(u.velocity), "Desired velocity");
    let a_d = vec_in(&mut t, "a_d", Some(u.acceleration), "Desired acceleration");
    // The time-varying parts of (22): zero when unconnected, so an importer
    // that leaves them at their start values or grounds them to 0 gets the
    // constant impedance Lambda_c, D_c, K_c the parameters say.
    let mat_in = |t: &mut Table, name: &str, unit, desc: &str| {
        t.matrix::<N>(name, |i, j| input(unit, 0.0, &entry(desc, N, i, j)))
    };
    let lambda_v = mat_in(
        &mut t,
        "Lambda_v",
        Some(u.inertia),
        "Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t)",
    );
    let d_v = mat_in(
        &mut t,
        "D_v",
        Some(u.damping),
        "Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t)",
    );
    let k_v = mat_in(
        &mut t,
        "K_v",
        Some(u.stiffness),
        "Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t)",
    );
    let f_g = vec_in(&mut t, "F_g", Some(u.force), "Gravity compensation force");
    let inputs: Vec<u32> = [x, v, f_ext, x_d, v_d, a_d, f_g]
        .iter()
        .flat_map(|w| w.vrs())
        .chain([lambda_v, d_v, k_v].iter().flat_map(|m| m.vrs()))
        .collect();
    // what booking the step that ended reads: the states and the reference
    // (a jump of it is told from x_d, v_d and a_d), the sensed force (booked
    // by the trapezoid when continuous) and, in the conventional
    // controller's storage (19), Lambda_v and K_v
    let booked: Vec<u32> = [x, v, x_d, v_d, a_d, f_ext]
        .iter()
        .flat_map(|w| w.vrs())
        .chain([lambda_v, k_v].iter().flat_map(|m| m.vrs()))
        .collect();
    let f_tau = t.vector::<N>("F_tau", |i| {
        output(
            Some(u.force),
            &axis("Control force, held over the next step", N, i),
        )
        .depends_on(inputs.clone())
    });
    let e = t.vector::<N>("e", |i| {
        output(Some(u.position), &axis("Tracking error x - x_d", N, i))
            .depends_on(x.vrs().chain(x_d.vrs()))
    });
    let out = |t: &mut Table, name: &str, unit, desc: &str, deps: &[u32]| {
        t.scalar(name, output(unit, desc).depends_on(deps.to_vec()))
    };
    let tank = out(
        &mut t,
        "T",
        Some("J"),
        "Tank energy at this communication point (0 without a tank)",
        &booked,
    );
    let x_t = out(
        &mut t,
        "x_t",
        None,
        "Tank state: ln T or sqrt(2 T) (0 without a tank)",
        &booked,
    );
    let sigma = out(&mut t, "sigma", None, "1 if the step that ended stored all its energy, 0 if the full tank refused some (paper update: eq. 8)", &booked);
    let valve = out(
        &mut t,
        "valve",
        None,
        "Fraction of the time-varying impedance the tank lets through, in [0, 1]",
        &inputs,
    );
    let p_tank = out(
        &mut t,
        "P_tank",
        Some("W"),
        "Power drawn from the tank over the step that ended",
        &booked,
    );
    let margin = out(
        &mut t,
        "passivity_margin",
        Some("J"),
        "Integral of e'.F_ext minus the storage increase W(t) - W(0); >= 0 while passive",
        &booked,
    );
    // appended, so that the value references above stay what they were
    let h_max = t.scalar(
        "h_max",
        param(Some("s"), d.h_max, "Longest communication step the master will take (tank controllers): each step is planned for max(previous step, h_max). A master that varies its step must set it; 0 plans for the previous step, exact only for constant steps").min(0.0),
    );
    let model_error_gain = t.scalar(
        "model_error_gain",
        param(None, d.model_error_gain, "Rate at which the tank controllers' estimate of the robot-model error follows each step's measurement; the estimate is cancelled over the next step. 0 (default) trusts the model, as the paper does; 0.5 is recommended when a robot (real or simulated) is in the loop, never when x and v are signals the force does not move (the estimate would wind up)").min(0.0).max(1.0),
    );
    let model_error_energy = out(
        &mut t,
        "model_error_energy",
        Some("J"),
        "Tank energy the plant took (< 0) or gave beyond what the valve predicted, summed since the start: the cost of model error and of steps longer than planned (about 1e-12 J with an exact model)",
        &booked,
    );
    let model_error_force = t.vector::<N>("F_model_error", |i| {
        output(
            Some(u.force),
            &axis("Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6", N, i),
        )
        .depends_on(booked.clone())
    });
    let sensings = t.enum_type(enum_type::<ForceSensing>());
    let force_sensing = t.scalar(
        "force_sensing",
        VarSpec::enumeration(
            sensings,
            1,
            "F_ext: held by the plant over each step (the paper's experiment), or a contact force sampled while it changes (its work booked by the trapezoid)",
        ),
    );
    let controller_code = choice_code::<ControllerKind>(&mut t, "controller");
    let tank_update_code = choice_code::<TankUpdate>(&mut t, "tank_update");
    let force_sensing_code = choice_code::<ForceSensing>(&mut t, "force_sensing");
    let reference_energy = out(
        &mut t,
        "reference_energy",
        Some("J"),
        "Energy the reference's jumps added to the error's storage (< 0: took), summed since the start: a new goal, a jump of v_d or a master's first step. Booked here, not charged to the tank; passivity_margin counts it as supplied (docs/controller.md 14)",
        &booked,
    );
    // appended: a robot whose model changes with its configuration (eq. 11)
    let sources = t.enum_type(enum_type::<RobotModelSource>());
    let robot_model = t.scalar(
        "robot_model",
        VarSpec::enumeration(
            sources,
            1,
            "Robot model used for compensation: the constant parameters Lambda and mu, or the inputs Lambda_m and mu_m read every step (a robot whose dynamics change with its configuration, eq. 11)",
        ),
    );
    let robot_model_code = choice_code::<RobotModelSource>(&mut t, "robot_model");
    // start values: the default parameters, so an unconnected model input
    // is the default constant model
    let model_in = |t: &mut Table, name: &str, unit, m: &Matrix<N>, desc: &str| {
        t.matrix::<N>(name, |i, j| input(unit, m[(i, j)], &entry(desc, N, i, j)))
    };
    let lambda_m = model_in(
        &mut t,
        "Lambda_m",
        Some(u.inertia),
        &d.robot.lambda,
        "Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite",
    );
    let mu_m = model_in(
        &mut t,
        "mu_m",
        Some(u.damping),
        &d.robot.mu,
        "Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11)",
    );
    let model: Vec<u32> = lambda_m.vrs().chain(mu_m.vrs()).collect();
    t.add_dependencies(
        f_tau.vrs().chain([valve.0]).chain(model_error_force.vrs()),
        &model,
    );
    // appended: a plant that holds F_tau late (docs/controller.md 16)
    let actuation_delay = t.scalar(
        "actuation_delay",
        VarSpec::integer(
            Causality::Parameter,
            0,
            Some(0),
            &format!(
                "Samples by which the plant holds F_tau late beyond the master's call order (a robot's cycle between reading the state and applying the torque): the tank controllers plan each force for the state at which it acts. A master that passes F_tau on from before it set the inputs (a Jacobi master: fmpy's SSP loop, libcosim) is detected and adds 1. At most {MAX_ACTUATION_DELAY} in all"
            ),
        )
        .max_integer(MAX_ACTUATION_DELAY as i32 - 1),
    );
    let vars = Vars {
        actuation_delay,
        controller,
        tank_update,
        lambda_c,
        d_c,
        k_c,
        t_max,
        t_min,
        t_0,
        lambda,
        mu,
        f_max,
        inertia_floor,
        step_size_hint,
        x,
        v,
        f_ext,
        x_d,
        v_d,
        a_d,
        lambda_v,
        d_v,
        k_v,
        f_g,
        f_tau,
        e,
        tank,
        x_t,
        sigma,
        valve,
        p_tank,
        margin,
        h_max,
        model_error_gain,
        model_error_energy,
        model_error_force,
        force_sensing,
        controller_code,
        tank_update_code,
        force_sensing_code,
        reference_energy,
        robot_model,
        robot_model_code,
        lambda_m,
        mu_m,
    };
    (t, vars)
}

/// The controller FMU's model.
pub struct ControllerFmu<const N: usize> {
    vars: Vars<N>,
    controller: Option<AnyController<N>>,
    /// Where the robot model comes from (read at initialization).
    model_source: RobotModelSource,
    hint: f64,
    last_step: Option<f64>,
    pending: Option<Step<N>>,
    notices: VecDeque<Notice>,
    /// The master was seen reading the outputs after a step before it set
    /// new inputs (a Jacobi master): the plant then holds a force computed
    /// from the previous step's states, which a warning names.
    late_reads: bool,
    /// The parameter `actuation_delay`.
    declared_delay: usize,
    /// The master did not read the outputs of the inputs it set before this
    /// step: the plant holds a force one more sample late.
    late: bool,
    /// No robot model has arrived yet (`Lambda_m` all zero): the output
    /// holds `F_g` and nothing is committed.
    holding: bool,
    /// Told the importer of the hold / of the delay (once each).
    told_hold: bool,
    told_delay: bool,
}

/// `F_max` at or above this means no actuator limit. It is the parameter's
/// start value: no variable may start non-finite (OMSimulator logs
/// `getReal returned +/-inf` for `INF`, and not every SSP reader parses it).
/// `INF` is still accepted where an importer can set it.
pub const NO_FORCE_LIMIT: f64 = 1e300;

/// The core's actuator limit for the parameter `F_max`: unlimited (infinite)
/// from [`NO_FORCE_LIMIT`] up, so that the default clamps nothing, bit for bit.
fn force_limit(f_max: f64) -> f64 {
    if f_max >= NO_FORCE_LIMIT {
        f64::INFINITY
    } else {
        f_max
    }
}

/// What an initialized controller remembers beyond its parameters.
#[derive(Serialize, Deserialize)]
struct Saved<const N: usize> {
    memory: ControllerState<N>,
    last_step: Option<f64>,
    late_reads: bool,
}

impl<const N: usize> Adapter for ControllerFmu<N> {
    type Vars = Vars<N>;
    fn describe() -> (Table, Vars<N>) {
        table::<N>()
    }
    fn fresh(vars: Vars<N>) -> Self {
        Self {
            vars,
            controller: None,
            model_source: RobotModelSource::Parameters,
            hint: 1e-3,
            last_step: None,
            pending: None,
            notices: VecDeque::new(),
            late_reads: false,
            declared_delay: 0,
            late: false,
            holding: false,
            told_hold: false,
            told_delay: false,
        }
    }
}

impl<const N: usize> ControllerFmu<N> {
    fn config(&self, v: &Values) -> Result<(ControllerKind, ControllerConfig<N>), ModelError> {
        let w = &self.vars;
        let kind = choose::<ControllerKind>(v, w.controller, w.controller_code, "controller")?;
        let cfg = ControllerConfig {
            lambda_c: v.matrix(w.lambda_c),
            d_c: v.matrix(w.d_c),
            k_c: v.matrix(w.k_c),
            robot: RobotModel {
                lambda: v.matrix(w.lambda),
                mu: v.matrix(w.mu),
            },
            tank: TankParams {
                t_max: v.real(w.t_max),
                t_min: v.real(w.t_min),
                t_0: v.real(w.t_0),
            },
            update: choose::<TankUpdate>(v, w.tank_update, w.tank_update_code, "tank_update")?,
            f_max: force_limit(v.real(w.f_max)),
            inertia_floor: v.real(w.inertia_floor),
            h_max: v.real(w.h_max),
            model_error_gain: v.real(w.model_error_gain),
            overdraw_recovery: true,
            force_sensing: choose::<ForceSensing>(
                v,
                w.force_sensing,
                w.force_sensing_code,
                "force_sensing",
            )?,
            actuation_delay: v.int(w.actuation_delay).max(0) as usize,
        };
        Ok((kind, cfg))
    }

    fn sample(&self, v: &Values, t: f64) -> Sample<N> {
        let w = &self.vars;
        Sample {
            t,
            x: v.vector(w.x),
            v: v.vector(w.v),
            f_ext: v.vector(w.f_ext),
            x_d: v.vector(w.x_d),
            v_d: v.vector(w.v_d),
            a_d: v.vector(w.a_d),
            // (22): the constant parts plus the variable parts
            lambda_d: v.matrix(w.lambda_c) + v.matrix(w.lambda_v),
            d_d: v.matrix(w.d_c) + v.matrix(w.d_v),
            k_d: v.matrix(w.k_c) + v.matrix(w.k_v),
            f_g: v.vector(w.f_g),
            robot: match self.model_source {
                RobotModelSource::Parameters => None,
                RobotModelSource::Inputs => Some(RobotModel {
                    lambda: v.matrix(w.lambda_m),
                    mu: v.matrix(w.mu_m),
                }),
            },
        }
    }
}

impl<const N: usize> ControllerFmu<N> {
    /// What the importer is told of the step from `t`, once per event: a
    /// jump of the reference (info), and the tank falling below `T_min`, with
    /// why (warning).
    fn tell(&mut self, values: &Values, t: f64, o: &Step<N>) {
        if let (Some(jump), true) = (o.reference_jump(), o.reference_jump_started()) {
            if jump.measured {
                self.notices.push_back(Notice::Info(format!(
                    "at t = {t} s the measured robot state jumped: x moved by {} where its velocities explain \
                     no such move (a master whose connectors start at 0 passing the robot's state on only now, \
                     or a re-zeroed sensor). Nothing is booked for that step; the storage's change, {} J, is \
                     booked as reference_energy ({} J so far), not charged to the tank. Told once until the \
                     inputs are continuous again",
                    Human(jump.position),
                    Human(jump.energy),
                    Human(o.reference_energy()),
                )));
                return self.tell_low(values, t, o);
            }
            self.notices.push_back(Notice::Info(format!(
                "at t = {t} s the reference jumped: x_d and v_d are {} m and {} m/s from where the step \
                 assumed them. The error's storage changed by {} J at once; that is booked as \
                 reference_energy ({} J so far), not charged to the tank, and the passivity margin counts it \
                 as supplied (a new goal, or a master's first step). Told once until the reference is \
                 continuous again",
                Human(jump.position),
                Human(jump.velocity),
                Human(jump.energy),
                Human(o.reference_energy()),
            )));
        }
        self.tell_low(values, t, o)
    }

    /// The tank falling below `T_min`, with why (a warning, once per episode).
    fn tell_low(&mut self, values: &Values, t: f64, o: &Step<N>) {
        let Some(low) = o.tank_low_started() else {
            return;
        };
        let t_min = values.real(self.vars.t_min);
        let tank = o.tank_energy().unwrap_or(f64::NAN);
        let why = match low {
            TankLow::StartsBelow => {
                "it starts there (T_0 < T_min), and the valve stays closed until the damper has refilled it"
                    .to_string()
            }
            TankLow::Unplanned { taken } if self.late_reads => format!(
                "the robot did not move over the step as the controller planned, and that took {} J more than \
                 the valve planned (model_error_energy = {} J so far). This master reads F_tau after each step \
                 before it sets the new inputs (a Jacobi master, as fmpy's SSP loop and libcosim are), so the \
                 plant holds each force a step late; the plan is for the state at which it acts, predicted \
                 with the robot model (docs/controller.md 16), and what it could not predict (the model's \
                 error, a force that changed within the delay) took this",
                Human(taken),
                Human(o.model_error_energy())
            ),
            TankLow::Unplanned { taken } => format!(
                "the robot did not move over the step as the controller's model (Lambda, mu) predicted (model \
                 error, friction, a contact force, or a step longer than planned: set h_max), and that took {} J \
                 more than the valve planned. model_error_energy = {} J so far; the loop may no longer be passive",
                Human(taken),
                Human(o.model_error_energy())
            ),
            TankLow::Unavoidable { predicted } => format!(
                "even a closed valve could not keep it (planned: {} J), as when the actuator limit F_max binds \
                 and the robot cannot follow the reference",
                Human(predicted)
            ),
            TankLow::PaperGate => {
                "the paper's on/off gate (26) let its ODE pass T_min within a step (tank_update = paper)"
                    .to_string()
            }
        };
        self.notices.push_back(Notice::Warning(format!(
            "at t = {t} s the tank is below T_min = {} J (T = {} J): {why}. Warned once until T is back at T_min",
            Human(t_min),
            Human(tank),
        )));
    }
}

impl<const N: usize> Model for ControllerFmu<N> {
    fn initialize(&mut self, values: &Values, _start_time: f64) -> Result<(), ModelError> {
        let (kind, cfg) = self.config(values)?;
        let w = &self.vars;
        let source =
            choose::<RobotModelSource>(values, w.robot_model, w.robot_model_code, "robot_model")?;
        self.controller = Some(build_controller(kind, &cfg)?);
        self.declared_delay = cfg.actuation_delay;
        self.model_source = source;
        self.hint = values.real(self.vars.step_size_hint);
        self.last_step = None;
        self.pending = None;
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values, t: f64) -> Result<(), ModelError> {
        let c = self
            .controller
            .as_ref()
            .ok_or_else(|| ModelError("not initialized".into()))?;
        let horizon = self.last_step.unwrap_or(self.hint);
        let sample = self.sample(values, t);
        if sample
            .robot
            .is_some_and(|m| m.lambda.iter().all(|x| *x == 0.0))
        {
            // a master that starts its connectors at 0 (fmpy's SSP loop) has
            // not passed the arm's model on yet: hold gravity compensation
            // and book nothing until it does
            values.set_vector(self.vars.f_tau, &sample.f_g);
            self.holding = true;
            self.pending = None;
            return Ok(());
        }
        self.holding = false;
        let step = c.evaluate(&sample, horizon)?;
        let o = &step;
        self.late_reads |= o.repeated_sample();
        let w = &self.vars;
        values.set_vector(w.f_tau, o.f_tau());
        values.set_vector(w.e, o.e());
        values.set_real(w.tank, o.tank_energy().unwrap_or(0.0));
        values.set_real(w.x_t, o.x_t().unwrap_or(0.0));
        values.set_real(w.sigma, o.sigma().unwrap_or(0.0));
        values.set_real(w.valve, o.valve());
        values.set_real(w.p_tank, o.p_tank());
        values.set_real(w.margin, o.passivity_margin());
        values.set_real(w.model_error_energy, o.model_error_energy());
        values.set_vector(w.model_error_force, o.model_error_force());
        values.set_real(w.reference_energy, o.reference_energy());
        self.pending = Some(step);
        Ok(())
    }

    fn before_step(&mut self, outputs_read: bool) {
        self.late = !outputs_read;
        self.late_reads |= self.late;
        let delay = (self.declared_delay + usize::from(self.late)).min(MAX_ACTUATION_DELAY);
        if let Some(c) = self.controller.as_mut() {
            c.set_actuation_delay(delay);
        }
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        if self.pending.is_none() {
            self.update_outputs(values, t)?;
        }
        if self.holding {
            if !self.told_hold {
                self.told_hold = true;
                self.notices.push_back(Notice::Warning(format!(
                    "at t = {t} s Lambda_m is all zeros: no robot model has arrived yet (a master that \
                     starts every connector at 0, as fmpy's SSP loop does). F_tau holds F_g and nothing \
                     is booked until a model arrives; the controller starts there with T = T_0. Told once"
                )));
            }
            self.last_step = Some(h);
            return Ok(());
        }
        let step = self.pending.take().expect("evaluated above");
        if step.actuation_delay() > self.declared_delay && !self.told_delay {
            self.told_delay = true;
            self.notices.push_back(Notice::Info(format!(
                "at t = {t} s: this master passes F_tau on from before it set the inputs (a Jacobi master, \
                 as fmpy's SSP loop and libcosim are), so the plant holds each force {} sample(s) after the \
                 one it was computed from. The controller plans each force for the state at which it will \
                 act, books the force that acted, and its model-error observer follows at \
                 model_error_gain / (1 + delay) (docs/controller.md 16). Told once",
                step.actuation_delay()
            )));
        }
        self.tell(values, t, &step);
        self.controller.as_mut().expect("initialized").commit(&step);
        self.last_step = Some(h);
        Ok(())
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.vars);
    }

    fn take_notice(&mut self) -> Option<Notice> {
        self.notices.pop_front()
    }

    fn save(&self) -> Vec<u8> {
        save_state(self.controller.as_ref().map(|c| Saved::<N> {
            memory: c.state(),
            last_step: self.last_step,
            late_reads: self.late_reads,
        }))
    }

    fn restore(
        &mut self,
        values: &Values,
        start_time: f64,
        bytes: &[u8],
    ) -> Result<(), ModelError> {
        match restore_state::<Saved<N>>("controller", bytes)? {
            Some(saved) => {
                self.initialize(values, start_time)?;
                self.controller
                    .as_mut()
                    .expect("just built")
                    .set_state(saved.memory)
                    .map_err(|e| ModelError(format!("cannot restore the FMU state: {e}")))?;
                self.last_step = saved.last_step;
                self.late_reads = saved.late_reads;
                self.pending = None;
                self.holding = false;
            }
            None => self.reset(),
        }
        Ok(())
    }
}
