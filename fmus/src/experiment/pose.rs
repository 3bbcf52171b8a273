//! The Panda's pose experiment as a system of three FMUs: `PoseScenario`
//! (the reference, the push, the wrist sensor's sum), `TankImpedancePose`
//! and `PandaJoints` with its table. A master that sets the inputs in the
//! components' order (the scenario's from the arm, the controller's, then
//! the arm's) reproduces `sim::panda_pose::PoseExperiment::run` bit for bit.

use super::{Experiment, Value, Values, Wiring, CONTROLLER, PLANT, SCENARIO};
use crate::adapter::table_of;
use crate::{PandaJointsFmu, PoseFmu, PoseScenarioFmu};
use tank_impedance_arm::panda;
use tank_impedance_core::{Choice, ControllerKind};
use tank_impedance_sim::panda::model;
use tank_impedance_sim::panda_pose::{PoseExperiment, Start};
use tank_impedance_sim::ConfigError;

use Value::{Integer, Real};

fn row_major<const R: usize, const C: usize>(
    m: &tank_impedance_arm::nalgebra::SMatrix<f64, R, C>,
) -> Vec<f64> {
    (0..R)
        .flat_map(|i| (0..C).map(move |j| m[(i, j)]))
        .collect()
}

impl Experiment {
    /// The pose experiment `ex` with the controller `kind` (quadratic and
    /// exponential are the same controller under exact books).
    pub fn panda_pose(ex: &PoseExperiment, kind: ControllerKind) -> Result<Self, ConfigError> {
        const N: usize = panda::DOF;
        let start = Start::ready(&model()?);
        let mut s = Values::new(table_of::<PoseScenarioFmu>(), SCENARIO);
        for (name, value) in [
            ("circle.radius", ex.radius),
            ("circle.omega", ex.omega),
            ("circle.ramp", ex.ramp),
            ("swing.amplitude", ex.swing),
            ("swing.omega", ex.swing_omega),
            ("K_v.translation.amplitude", ex.stiffness.amplitude),
            ("K_v.translation.omega", ex.stiffness.omega),
            ("K_v.rotation.amplitude", ex.rotational_stiffness.amplitude),
            ("K_v.rotation.omega", ex.rotational_stiffness.omega),
            ("inertia.mass", ex.mass),
            ("inertia.rotational", ex.rotational_inertia),
            ("inertia.swing", ex.inertia_swing),
            ("inertia.omega", ex.inertia_omega),
            ("push.force", ex.push),
            ("push.time", ex.push_time),
            ("push.duration", ex.push_duration),
            ("press.time", ex.press_time),
            ("press.ramp", ex.press_ramp),
            ("press.hold", ex.press_hold),
            ("press.depth", ex.press_depth),
            ("goal.offset", ex.goal_offset),
            ("goal.time", ex.goal_time),
            ("posture.shift", ex.posture_shift),
            ("posture.time", ex.posture_time),
        ] {
            s.set(name, Real(value))?;
        }
        s.set_each("p0", start.p0.as_slice())?;
        s.set_each("R0", &row_major(&start.r0))?;
        s.set_each("q0", start.q0.as_slice())?;

        let cfg = ex.config(kind != ControllerKind::Conventional);
        let mut c = Values::new(table_of::<PoseFmu>(), CONTROLLER);
        c.set("controller_code", Integer(kind.code()))?;
        c.set_each("Lambda_c", &row_major(&cfg.lambda_c))?;
        c.set_each("D_c", &row_major(&cfg.d_c))?;
        c.set_each("K_c", &row_major(&cfg.k_c))?;
        c.set("T_max", Real(ex.tank.t_max))?;
        c.set("T_min", Real(ex.tank.t_min))?;
        c.set("T_0", Real(ex.tank.t_0))?;
        c.set("K_ns", Real(cfg.k_ns))?;
        c.set("D_ns", Real(cfg.d_ns))?;
        c.set("inertia_floor", Real(cfg.inertia_floor))?;
        let torque = cfg.torque.ok_or_else(|| {
            ConfigError::new(
                "torque_limits",
                "the FMU always clamps to its bounds and rate",
            )
        })?;
        c.set_each("tau_max", torque.max.as_slice())?;
        c.set("tau_rate", Real(torque.rate))?;
        match cfg.joint_limits {
            Some(l) => {
                c.set_each("q_min", l.lower.as_slice())?;
                c.set_each("q_max", l.upper.as_slice())?;
                c.set("limit_margin", Real(l.margin))?;
                c.set("limit_stiffness", Real(l.stiffness))?;
            }
            None => c.set("limit_stiffness", Real(0.0))?,
        }
        c.set("step_size_hint", Real(ex.dt))?;
        c.set("goal_filter", Real(cfg.goal_filter))?;
        c.set("impedance_filter", Real(cfg.impedance_filter))?;
        c.set("model_error_gain", Real(cfg.model_error_gain))?;
        if ex.exact_jacobian_rate {
            return Err(ConfigError::new(
                "exact_jacobian_rate",
                "the pose FMU estimates J' q' from the Jacobian's change, as from a real arm",
            ));
        }

        let mut p = Values::new(table_of::<PandaJointsFmu>(), PLANT);
        p.set("payload", Real(ex.payload))?;
        let table = ex.table(&start.p0);
        p.set("table.height", Real(table.height))?;
        p.set("table.stiffness", Real(table.stiffness))?;

        let mut wiring = Wiring::new([&s, &c, &p]);
        // the wrist sensor: the push and the table's force
        wiring.wire(PLANT, "F_contact", SCENARIO, "F_contact");
        for signal in [
            "p_d", "R_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "q_ns", "F_ext",
        ] {
            wiring.wire(SCENARIO, signal, CONTROLLER, signal);
        }
        for signal in ["q", "dq", "p", "R", "J", "M", "C", "g"] {
            wiring.wire(PLANT, signal, CONTROLLER, signal);
        }
        wiring.wire(CONTROLLER, "tau", PLANT, "tau");
        wiring.wire(SCENARIO, "F_push", PLANT, "F_flange");
        Ok(Self {
            t_end: ex.t_end,
            dt: ex.dt,
            dof: N,
            connections: wiring.wires,
            components: vec![s.done(), c.done(), p.done()],
        })
    }
}
