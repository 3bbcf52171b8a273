//! `PandaCartesian`: the Panda seen from its flange (translation, N = 3),
//! with Khatib's operational-space quantities as outputs, so that the
//! Cartesian controller connects to it as to the point-mass robot.

use crate::adapter::{input, output, param, Adapter};
use crate::arm::{self, Arm, ArmParams, Books, Integrator, Ledger, TableParams, N};
use fmi_layer::{MatVar, Model, ModelError, Table, Values, Var, VecVar};
use tank_impedance_arm::{Kinematics, OperationalSpace};
use tank_impedance_sim::panda_cartesian::CartesianExperiment;

/// The arm and its flange's operational space at a communication point.
struct Now<'a> {
    arm: &'a Arm,
    os: OperationalSpace<N>,
    k: Kinematics<N>,
}

fn table() -> (Table, Vars) {
    let mut t = Table::new(
        "PandaCartesian",
        "PandaCartesian",
        "The Franka Emika Panda seen from its flange (translation, N = 3): a Cartesian force F at the flange is applied \
         as tau = J^T F plus null-space joint damping and the null-space part of gravity, through the dynamically \
         consistent projector I - J^T J_bar^T. Outputs Khatib's operational-space quantities of the arm without the \
         payload, Lambda_p = (J M^-1 J^T)^-1, mu_p, F_g_p, to connect to a Cartesian controller's Lambda_m, mu_m, F_g. \
         RK4 sub-steps of at most `substep` (0.5 ms by default)",
    );
    t.default_experiment = (0.0, 10.0, 1e-3);
    let vars = Vars::declare(&mut t);
    (t, vars)
}

fmi_layer::variables! {
    /// Value references of the task-space Panda FMU.
    pub(crate) struct Vars in t, writes o: &Now<'_> {
        arm: ArmParams = ArmParams::declare(t, "the outputs Lambda_p, mu_p and F_g_p");
        d_ns: Var = t.scalar("D_ns", param(Some("N.m.s/rad"), CartesianExperiment::default().d_ns,
            "Null-space joint damping: -D_ns q' projected into the null space of the flange's translation, so that the redundant joints come to rest without a force at the flange").min(0.0));
        f: VecVar<3> = t.vector_of("F", input(Some("N"), 0.0,
            "Cartesian force at the flange, base frame (a controller's F_tau)"));
        f_ext: VecVar<3> = t.vector_of("F_ext", input(Some("N"), 0.0,
            "External force at the flange, base frame (as a wrist sensor measures it: connect it to the controller's F_ext too)"));
        p: VecVar<3> = t.vector_of("p", output(Some("m"),
            "Flange (panda_link8) position in the base frame (to the controller's x)")) => &o.k.tip_origin;
        dp: VecVar<3> = t.vector_of("dp", output(Some("m/s"), "Flange velocity (to the controller's v)"))
            => &(o.os.jacobian * o.arm.plant.state.dq);
        // the controller's model Lambda_p x'' + mu_p x' + F_g_p = F is then
        // exact: mu_p x' + F_g_p = bias + J_bar^T g
        lambda_p: MatVar<3> = t.matrix_of("Lambda_p", output(Some("kg"),
            "Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m)")) => &o.os.lambda;
        mu_p: MatVar<3> = t.matrix_of("mu_p", output(Some("N.s/m"),
            "Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m)")) => &o.os.mu;
        f_g_p: VecVar<3> = t.vector_of("F_g_p", output(Some("N"),
            "Operational-space gravity J_bar^T g (to the controller's F_g)"))
            => &(o.os.gravity + o.os.bias - o.os.mu * (o.os.jacobian * o.arm.plant.state.dq));
        q: VecVar<N> = t.vector_of("q", output(Some("rad"), "Joint angle")) => &o.arm.plant.state.q;
        dq: VecVar<N> = t.vector_of("dq", output(Some("rad/s"), "Joint velocity")) => &o.arm.plant.state.dq;
        books: Books = Books::declare(t,
            "Work of the joint torques (J^T (F + F_ext), the null-space damping and gravity compensation) since the start");
        // appended, so that the value references above stay what they were
        table: TableParams = TableParams::declare(t);
        f_contact: VecVar<3> = t.vector_of("F_contact", output(Some("N"),
            "The table's force on the flange, base frame (what a wrist sensor measures: connect it to the controller's F_ext)"))
            => &o.arm.plant.contact_force();
        // appended too: the arm's integrator
        integrator: Integrator = Integrator::declare(t);
    }
}

pub struct PandaCartesianFmu {
    vars: Vars,
    arm: Option<Arm>,
    d_ns: f64,
}

impl Adapter for PandaCartesianFmu {
    type Vars = Vars;
    fn describe() -> (Table, Vars) {
        table()
    }
    fn fresh(vars: Vars) -> Self {
        Self {
            vars,
            arm: None,
            d_ns: 0.0,
        }
    }
}

fn not_initialized() -> ModelError {
    ModelError("not initialized".into())
}

/// The flange's operational space now, or why there is none.
fn operational(arm: &Arm) -> Result<(OperationalSpace<N>, Kinematics<N>), ModelError> {
    let s = arm.plant.state;
    let k = arm.model.kinematics(&s.q);
    let os = arm.model.operational_space(&k, &s.dq).ok_or_else(|| {
        ModelError(format!(
            "the flange's translational Jacobian is singular at q = {:?} rad: no operational space",
            s.q.as_slice()
        ))
    })?;
    Ok((os, k))
}

impl Vars {
    /// The arm with its table and integrator.
    fn build(&self, v: &Values) -> Result<Arm, ModelError> {
        arm::build(v, &self.arm, &self.table, &self.integrator)
    }
}

impl Model for PandaCartesianFmu {
    fn initialize(&mut self, v: &Values, _start_time: f64) -> Result<(), ModelError> {
        let arm = self.vars.build(v)?;
        operational(&arm)?;
        self.arm = Some(arm);
        self.d_ns = v.real(self.vars.d_ns);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _t: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let arm = self.arm.as_ref().ok_or_else(not_initialized)?;
        let (os, k) = operational(arm)?;
        w.write(v, &Now { arm, os, k });
        w.books.write(v, &Ledger::of(arm));
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let d_ns = self.d_ns;
        let arm = self.arm.as_mut().ok_or_else(not_initialized)?;
        let (os, k) = operational(arm)?;
        let s = arm.plant.state;
        // tau = J^T (F + F_ext) + N (g - D_ns q'): the null space gets the
        // gravity the task-space F_g_p leaves, and damping
        let force = v.vector(w.f) + v.vector(w.f_ext);
        let applied = os.joint_torque(&force, &arm.model.gravity_torque(&k), &s.dq, d_ns);
        arm.step(&applied, h)
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.vars);
    }

    fn save(&self) -> Vec<u8> {
        arm::save(self.arm.as_ref())
    }

    fn restore(
        &mut self,
        values: &Values,
        _start_time: f64,
        bytes: &[u8],
    ) -> Result<(), ModelError> {
        self.arm = arm::restore("PandaCartesian", bytes, || self.vars.build(values))?;
        self.d_ns = values.real(self.vars.d_ns);
        Ok(())
    }
}
