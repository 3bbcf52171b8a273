//! `PandaCartesian`: the Panda seen from its flange (translation, N = 3),
//! with Khatib's operational-space quantities as outputs, so that the
//! Cartesian controller connects to it as to the point-mass robot.

use crate::adapter::{axis, entry, input, output, param, Adapter};
use crate::arm::{self, Arm, ArmParams, Books, N};
use fmi_layer::{MatVar, Model, ModelError, Table, Values, Var, VecVar};
use tank_impedance_arm::OperationalSpace;
use tank_impedance_sim::contact;

#[derive(Clone, Copy, Debug)]
pub(super) struct Vars {
    arm: ArmParams,
    d_ns: Var,
    f: VecVar<3>,
    f_ext: VecVar<3>,
    p: VecVar<3>,
    dp: VecVar<3>,
    lambda_p: MatVar<3>,
    mu_p: MatVar<3>,
    f_g_p: VecVar<3>,
    q: VecVar<N>,
    dq: VecVar<N>,
    books: Books,
    table_height: Var,
    table_stiffness: Var,
    f_contact: VecVar<3>,
}

/// The stiffest table the 0.1 ms RK4 sub-steps integrate with a wide margin, N/m.
const MAX_TABLE_STIFFNESS: f64 = 1e6;

fn table() -> (Table, Vars) {
    let mut t = Table::new(
        "PandaCartesian",
        "PandaCartesian",
        "The Franka Emika Panda seen from its flange (translation, N = 3): a Cartesian force F at the flange is applied \
         as tau = J^T F plus null-space joint damping and the null-space part of gravity, through the dynamically \
         consistent projector I - J^T J_bar^T. Outputs Khatib's operational-space quantities of the arm without the \
         payload, Lambda_p = (J M^-1 J^T)^-1, mu_p, F_g_p, to connect to a Cartesian controller's Lambda_m, mu_m, F_g. \
         RK4 sub-steps of at most 0.1 ms",
    );
    t.default_experiment = (0.0, 10.0, 1e-3);
    let arm = ArmParams::declare(&mut t, "the outputs Lambda_p, mu_p and F_g_p");
    let d_ns = t.scalar(
        "D_ns",
        param(
            Some("N.m.s/rad"),
            2.0,
            "Null-space joint damping: -D_ns q' projected into the null space of the flange's translation, so that the redundant joints come to rest without a force at the flange",
        )
        .min(0.0),
    );
    let f = t.vector::<3>("F", |i| {
        input(
            Some("N"),
            0.0,
            &axis(
                "Cartesian force at the flange, base frame (a controller's F_tau)",
                3,
                i,
            ),
        )
    });
    let f_ext = t.vector::<3>("F_ext", |i| {
        input(
            Some("N"),
            0.0,
            &axis("External force at the flange, base frame (as a wrist sensor measures it: connect it to the controller's F_ext too)", 3, i),
        )
    });
    let p = t.vector::<3>("p", |i| {
        output(
            Some("m"),
            &axis(
                "Flange (panda_link8) position in the base frame (to the controller's x)",
                3,
                i,
            ),
        )
    });
    let dp = t.vector::<3>("dp", |i| {
        output(
            Some("m/s"),
            &axis("Flange velocity (to the controller's v)", 3, i),
        )
    });
    let lambda_p = t.matrix::<3>("Lambda_p", |i, j| {
        output(
            Some("kg"),
            &entry(
                "Operational-space inertia (J M^-1 J^T)^-1 (to the controller's Lambda_m)",
                3,
                i,
                j,
            ),
        )
    });
    let mu_p = t.matrix::<3>("mu_p", |i, j| {
        output(
            Some("N.s/m"),
            &entry("Operational-space Coriolis matrix J_bar^T C J_bar - Lambda_p J' J_bar (to the controller's mu_m)", 3, i, j),
        )
    });
    let f_g_p = t.vector::<3>("F_g_p", |i| {
        output(
            Some("N"),
            &axis(
                "Operational-space gravity J_bar^T g (to the controller's F_g)",
                3,
                i,
            ),
        )
    });
    let q = t.vector::<N>("q", |i| output(Some("rad"), &axis("Joint angle", N, i)));
    let dq = t.vector::<N>("dq", |i| {
        output(Some("rad/s"), &axis("Joint velocity", N, i))
    });
    let books = Books::declare(
        &mut t,
        "Work of the joint torques (J^T (F + F_ext), the null-space damping and gravity compensation) since the start",
    );
    // appended, so that the value references above stay what they were
    let table_height = t.scalar(
        "table.height",
        param(
            Some("m"),
            0.0,
            "Height of a frictionless table under the flange, base frame: it pushes the flange up with table.stiffness (table.height - p[3]) while p[3] < table.height",
        ),
    );
    let table_stiffness = t.scalar(
        "table.stiffness",
        param(
            Some("N/m"),
            0.0,
            "Stiffness of the table's contact (0: no table; a table under a compliant tool is 1e3-1e4 N/m, at most 1e6). Its force acts inside every RK4 sub-step",
        )
        .min(0.0)
        .max(MAX_TABLE_STIFFNESS),
    );
    let f_contact = t.vector::<3>("F_contact", |i| {
        output(
            Some("N"),
            &axis(
                "The table's force on the flange, base frame (what a wrist sensor measures: connect it to the controller's F_ext)",
                3,
                i,
            ),
        )
    });
    (
        t,
        Vars {
            arm,
            d_ns,
            f,
            f_ext,
            p,
            dp,
            lambda_p,
            mu_p,
            f_g_p,
            q,
            dq,
            books,
            table_height,
            table_stiffness,
            f_contact,
        },
    )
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
fn operational(
    arm: &Arm,
) -> Result<(OperationalSpace<N>, tank_impedance_arm::Kinematics<N>), ModelError> {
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
    /// The arm with its table (none at zero stiffness).
    fn build(&self, v: &Values) -> Result<Arm, ModelError> {
        let mut arm = self.arm.build(v)?;
        let (height, stiffness) = (v.real(self.table_height), v.real(self.table_stiffness));
        if !(0.0..=MAX_TABLE_STIFFNESS).contains(&stiffness) {
            return Err(ModelError(format!(
                "table.stiffness = {stiffness} N/m is out of range: 0 (no table) to {MAX_TABLE_STIFFNESS} N/m"
            )));
        }
        if stiffness > 0.0 {
            arm.plant.table = Some(contact::Table { height, stiffness });
        }
        Ok(arm)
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
        let s = arm.plant.state;
        v.set_vector(w.p, &k.tip_origin);
        v.set_vector(w.dp, &(os.jacobian * s.dq));
        // the controller's model Lambda_p x'' + mu_p x' + F_g_p = F is then
        // exact: mu_p x' + F_g_p = bias + J_bar^T g
        v.set_matrix(w.lambda_p, &os.lambda);
        v.set_matrix(w.mu_p, &os.mu);
        let x_dot = os.jacobian * s.dq;
        v.set_vector(w.f_g_p, &(os.gravity + os.bias - os.mu * x_dot));
        v.set_vector(w.q, &s.q);
        v.set_vector(w.dq, &s.dq);
        w.books.write(v, arm);
        v.set_vector(w.f_contact, &arm.plant.contact_force());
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
