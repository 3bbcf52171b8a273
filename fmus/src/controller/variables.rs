//! The controller FMU's variables, each declared once: its value reference
//! is its place here (appended ones last, so that earlier references stay),
//! its start value the core's default.

use crate::adapter::{choice_code, enum_type, identifier, input, output, param};
use crate::units::units;
use fmi_layer::{Causality, MatVar, Table, Var, VarSpec, VecVar};
use tank_impedance_core::{
    ControllerConfig, ControllerKind, ForceSensing, Step, TankUpdate, MAX_ACTUATION_DELAY,
};
use tank_impedance_sim::RobotModelSource;

/// `F_max` at or above this means no actuator limit. It is the parameter's
/// start value: no variable may start non-finite (OMSimulator logs
/// `getReal returned +/-inf` for `INF`, and not every SSP reader parses it).
/// `INF` is still accepted where an importer can set it.
pub const NO_FORCE_LIMIT: f64 = 1e300;

/// The table of the controller FMU for N axes, and the handles into it.
pub(super) fn table<const N: usize>() -> (Table, Vars<N>) {
    let mut t = Table::new(
        &identifier("TankImpedanceController", N),
        &identifier("TankImpedanceController", N),
        &format!(
            "Time-varying impedance controller with an energy tank ({N} DOF): computes the robot force F_tau that makes \
             the robot behave like Lambda_d(t) e'' + D_d(t) e' + K_d(t) e = F_ext while the tank keeps the loop passive"
        ),
    );
    t.default_experiment = (0.0, 100.0, 1e-3);
    let vars = Vars::declare(&mut t);
    (t, vars)
}

fmi_layer::variables! {
    /// Value references of the controller FMU.
    pub(crate) struct Vars<const N: usize> in t, writes o: &Step<N> {
        let u = units(N);
        let d = ControllerConfig::<N>::default();
        let kinds = t.enum_type(enum_type::<ControllerKind>());
        let updates = t.enum_type(enum_type::<TankUpdate>());
        controller: Var = t.scalar("controller", VarSpec::enumeration(kinds, 3,
            "Controller: conventional, quadratic or exponential tank"));
        tank_update: Var = t.scalar("tank_update", VarSpec::enumeration(updates, 1,
            "Tank update: exact bookkeeping or the paper's ODE"));
        lambda_c: MatVar<N> = t.matrix_from("Lambda_c", param(Some(u.inertia), 0.0,
            "Constant part of the desired inertia (eq. 22), SPD"), |i, j| Some(d.lambda_c[(i, j)]));
        d_c: MatVar<N> = t.matrix_from("D_c", param(Some(u.damping), 0.0,
            "Constant part of the desired damping (eq. 22), PSD; its dissipation fills the tank"),
            |i, j| Some(d.d_c[(i, j)]));
        k_c: MatVar<N> = t.matrix_from("K_c", param(Some(u.stiffness), 0.0,
            "Constant part of the desired stiffness (eq. 22), PSD"), |i, j| Some(d.k_c[(i, j)]));
        t_max: Var = t.scalar("T_max", param(Some("J"), d.tank.t_max,
            "Tank capacity: energy beyond it is dissipated (eq. 8)").min(0.0));
        t_min: Var = t.scalar("T_min", param(Some("J"), d.tank.t_min,
            "Tank reserve (eq. 26): the valve plans each step to keep T >= T_min; with an exact robot model T undershoots it by at most 25 % of T_min (docs/controller.md 6), and under model error or actuator saturation T can go lower, even negative").min(0.0));
        t_0: Var = t.scalar("T_0", param(Some("J"), d.tank.t_0,
            "Initial tank energy, in [0, T_max]; below T_min the valve stays closed until the damper has refilled the tank").min(0.0));
        lambda: MatVar<N> = t.matrix_from("Lambda", param(Some(u.inertia), 0.0,
            "Robot inertia used for compensation (eq. 29), SPD"), |i, j| Some(d.robot.lambda[(i, j)]));
        mu: MatVar<N> = t.matrix_from("mu", param(Some(u.damping), 0.0,
            "Robot damping/Coriolis matrix used for compensation (eq. 29)"), |i, j| Some(d.robot.mu[(i, j)]));
        f_max: Var = t.scalar("F_max", param(Some(u.force), NO_FORCE_LIMIT,
            "Actuator limit per component of F_tau (1e300 or more, the default, or INF: unlimited)")
            .min(0.0).allow_infinite());
        inertia_floor: Var = t.scalar("inertia_floor", param(None, d.inertia_floor,
            "Smallest realised desired inertia, as a fraction of the smallest eigenvalue of Lambda_c (tank controllers)")
            .min(0.0).max(1.0));
        step_size_hint: Var = t.scalar("step_size_hint", param(Some("s"), 1e-3,
            "Communication step the tank plans its first step for; later steps plan for the previous step's size").min(0.0));
        x: VecVar<N> = t.vector_of("x", input(Some(u.position), 0.0, "Measured robot position"));
        v: VecVar<N> = t.vector_of("v", input(Some(u.velocity), 0.0, "Measured robot velocity"));
        f_ext: VecVar<N> = t.vector_of("F_ext", input(Some(u.force), 0.0, "Measured external force"));
        x_d: VecVar<N> = t.vector_of("x_d", input(Some(u.position), 0.0, "Desired position"));
        v_d: VecVar<N> = t.vector_of("v_d", input(Some(u.velocity), 0.0, "Desired velocity"));
        a_d: VecVar<N> = t.vector_of("a_d", input(Some(u.acceleration), 0.0, "Desired acceleration"));
        // The time-varying parts of (22): zero when unconnected, so an importer
        // that leaves them at their start values or grounds them to 0 gets the
        // constant impedance Lambda_c, D_c, K_c the parameters say.
        lambda_v: MatVar<N> = t.matrix_of("Lambda_v", input(Some(u.inertia), 0.0,
            "Time-varying part of the desired inertia (eq. 22): Lambda_d(t) = Lambda_c + Lambda_v(t)"));
        d_v: MatVar<N> = t.matrix_of("D_v", input(Some(u.damping), 0.0,
            "Time-varying part of the desired damping (eq. 22): D_d(t) = D_c + D_v(t)"));
        k_v: MatVar<N> = t.matrix_of("K_v", input(Some(u.stiffness), 0.0,
            "Time-varying part of the desired stiffness (eq. 22): K_d(t) = K_c + K_v(t)"));
        f_g: VecVar<N> = t.vector_of("F_g", input(Some(u.force), 0.0, "Gravity compensation force"));
        let inputs: Vec<u32> = [x, v, f_ext, x_d, v_d, a_d, f_g].iter().flat_map(|w| w.vrs())
            .chain([lambda_v, d_v, k_v].iter().flat_map(|m| m.vrs())).collect();
        // what booking the step that ended reads: the states and the reference
        // (a jump of it is told from x_d, v_d and a_d), the sensed force (booked
        // by the trapezoid when continuous) and, in the conventional
        // controller's storage (19), Lambda_v and K_v
        let booked: Vec<u32> = [x, v, x_d, v_d, a_d, f_ext].iter().flat_map(|w| w.vrs())
            .chain([lambda_v, k_v].iter().flat_map(|m| m.vrs())).collect();
        let out = |desc: &str, unit, deps: &[u32]| output(unit, desc).depends_on(deps.to_vec());
        f_tau: VecVar<N> = t.vector_of("F_tau", out("Control force, held over the next step", Some(u.force), &inputs))
            => o.f_tau();
        e: VecVar<N> = t.vector_of("e", output(Some(u.position), "Tracking error x - x_d")
            .depends_on(x.vrs().chain(x_d.vrs()))) => o.e();
        tank: Var = t.scalar("T", out("Tank energy at this communication point (0 without a tank)", Some("J"), &booked))
            => o.tank_energy().unwrap_or(0.0);
        x_t: Var = t.scalar("x_t", out("Tank state: ln T or sqrt(2 T) (0 without a tank)", None, &booked))
            => o.x_t().unwrap_or(0.0);
        sigma: Var = t.scalar("sigma", out("1 if the step that ended stored all its energy, 0 if the full tank refused some (paper update: eq. 8)", None, &booked))
            => o.sigma().unwrap_or(0.0);
        valve: Var = t.scalar("valve", out("Fraction of the time-varying impedance the tank lets through, in [0, 1]", None, &inputs))
            => o.valve();
        p_tank: Var = t.scalar("P_tank", out("Power drawn from the tank over the step that ended", Some("W"), &booked))
            => o.p_tank();
        margin: Var = t.scalar("passivity_margin", out("Integral of e'.F_ext minus the storage increase W(t) - W(0); >= 0 while passive", Some("J"), &booked))
            => o.passivity_margin();
        // appended, so that the value references above stay what they were
        h_max: Var = t.scalar("h_max", param(Some("s"), d.h_max,
            "Longest communication step the master will take (tank controllers): each step is planned for max(previous step, h_max). A master that varies its step must set it; 0 plans for the previous step, exact only for constant steps").min(0.0));
        model_error_gain: Var = t.scalar("model_error_gain", param(None, d.model_error_gain,
            "Rate at which the tank controllers' estimate of the robot-model error follows each step's measurement; the estimate is cancelled over the next step. 0 (default) trusts the model, as the paper does; 0.5 is recommended when a robot (real or simulated) is in the loop, never when x and v are signals the force does not move (the estimate would wind up)").min(0.0).max(1.0));
        model_error_energy: Var = t.scalar("model_error_energy", out(
            "Tank energy the plant took (< 0) or gave beyond what the valve predicted, summed since the start: the cost of model error and of steps longer than planned (about 1e-12 J with an exact model)", Some("J"), &booked))
            => o.model_error_energy();
        model_error_force: VecVar<N> = t.vector_of("F_model_error", out(
            "Force by which the robot model was wrong over the step that ended, Lambda (x''_measured - x''_model); 0 while exact to 1e-6", Some(u.force), &booked))
            => o.model_error_force();
        let sensings = t.enum_type(enum_type::<ForceSensing>());
        force_sensing: Var = t.scalar("force_sensing", VarSpec::enumeration(sensings, 1,
            "F_ext: held by the plant over each step (the paper's experiment), or a contact force sampled while it changes (its work booked by the trapezoid)"));
        controller_code: Var = choice_code::<ControllerKind>(t, "controller");
        tank_update_code: Var = choice_code::<TankUpdate>(t, "tank_update");
        force_sensing_code: Var = choice_code::<ForceSensing>(t, "force_sensing");
        reference_energy: Var = t.scalar("reference_energy", out(
            "Energy the reference's jumps added to the error's storage (< 0: took), summed since the start: a new goal, a jump of v_d or a master's first step. Booked here, not charged to the tank; passivity_margin counts it as supplied (docs/controller.md 14)", Some("J"), &booked))
            => o.reference_energy();
        // appended: a robot whose model changes with its configuration (eq. 11)
        let sources = t.enum_type(enum_type::<RobotModelSource>());
        robot_model: Var = t.scalar("robot_model", VarSpec::enumeration(sources, 1,
            "Robot model used for compensation: the constant parameters Lambda and mu, or the inputs Lambda_m and mu_m read every step (a robot whose dynamics change with its configuration, eq. 11)"));
        robot_model_code: Var = choice_code::<RobotModelSource>(t, "robot_model");
        // start values: the default parameters, so an unconnected model input
        // is the default constant model
        lambda_m: MatVar<N> = t.matrix_from("Lambda_m", input(Some(u.inertia), 0.0,
            "Robot inertia Lambda(x) at this step, read when robot_model = inputs (eq. 11): symmetric to 1e-9 relative, positive definite"),
            |i, j| Some(d.robot.lambda[(i, j)]));
        mu_m: MatVar<N> = t.matrix_from("mu_m", input(Some(u.damping), 0.0,
            "Robot Coriolis/damping matrix mu(x, x') at this step, read when robot_model = inputs (eq. 11)"),
            |i, j| Some(d.robot.mu[(i, j)]));
        {
            let model: Vec<u32> = lambda_m.vrs().chain(mu_m.vrs()).collect();
            t.add_dependencies(f_tau.vrs().chain([valve.0]).chain(model_error_force.vrs()), &model);
        }
        // appended: a plant that holds F_tau late (docs/controller.md 16)
        actuation_delay: Var = t.scalar("actuation_delay", VarSpec::integer(Causality::Parameter, 0, Some(0),
            &format!("Samples by which the plant holds F_tau late beyond the master's call order (a robot's cycle between reading the state and applying the torque): the tank controllers plan each force for the state at which it acts. A master that passes F_tau on from before it set the inputs (a Jacobi master: fmpy's SSP loop, libcosim) is detected and adds 1. At most {MAX_ACTUATION_DELAY} in all"))
            .max_integer(MAX_ACTUATION_DELAY as i32 - 1));
    }
}
