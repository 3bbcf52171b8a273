//! `PandaJoints`: the Franka Emika Panda in joint space as an FMU,
//! `M(q) q'' + C(q, q') q' + g(q) = tau + tau_ext - B q'`, with the model
//! quantities a controller compensates with as outputs.

use crate::adapter::{input, output, Adapter};
use crate::arm::{self, Arm, ArmParams, Books, Integrator, Ledger, TableParams, N};
use fmi_layer::{MatVar, Model, ModelError, RectVar, Table, Values, VecVar};
use tank_impedance_arm::nalgebra::Vector6;
use tank_impedance_arm::{JointVector, Kinematics};

/// The arm and its kinematics at a communication point.
struct Now<'a> {
    arm: &'a Arm,
    k: Kinematics<N>,
}

fn table() -> (Table, Vars) {
    let mut t = Table::new(
        "PandaJoints",
        "PandaJoints",
        "The Franka Emika Panda (7 revolute joints; kinematics and inertias of example-robot-data 6.0.0's panda.urdf, \
         the hand and fingers on link 7) in joint space: M(q) q'' + C(q, q') q' + g(q) = tau + tau_ext - friction q'. \
         Inputs held over each communication step, integrated by RK4 in sub-steps of at most `substep` (0.5 ms by default). Outputs: the \
         state, the flange's position and velocity, and M, C, g of the arm without the payload, to connect to a \
         controller's Lambda_m, mu_m and F_g; the flange's pose and Jacobian for a pose controller. Optionally a table \
         under the flange (its force the output F_contact) and a wrench F_flange on it",
    );
    t.default_experiment = (0.0, 10.0, 1e-3);
    let vars = Vars::declare(&mut t);
    (t, vars)
}

fmi_layer::variables! {
    /// Value references of the joint-space Panda FMU.
    pub(crate) struct Vars in t, writes o: &Now<'_> {
        arm: ArmParams = ArmParams::declare(t, "the outputs M, C and g");
        tau: VecVar<N> = t.vector_of("tau", input(Some("N.m"), 0.0, "Joint torque commanded (a controller's F_tau)"));
        tau_ext: VecVar<N> = t.vector_of("tau_ext", input(Some("N.m"), 0.0,
            "External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too)"));
        q: VecVar<N> = t.vector_of("q", output(Some("rad"), "Joint angle")) => &o.arm.plant.state.q;
        dq: VecVar<N> = t.vector_of("dq", output(Some("rad/s"), "Joint velocity")) => &o.arm.plant.state.dq;
        m: MatVar<N> = t.matrix_of("M", output(Some("kg.m2"),
            "Joint-space inertia M(q) (to the controller's Lambda_m)")) => &o.arm.model.mass_matrix(&o.k);
        c: MatVar<N> = t.matrix_of("C", output(Some("N.m.s/rad"),
            "Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m)"))
            => &o.arm.model.coriolis_matrix(&o.k, &o.arm.plant.state.dq);
        g: VecVar<N> = t.vector_of("g", output(Some("N.m"), "Gravity torque g(q) (to the controller's F_g)"))
            => &o.arm.model.gravity_torque(&o.k);
        p: VecVar<3> = t.vector_of("p", output(Some("m"), "Flange (panda_link8) position in the base frame"))
            => &o.k.tip_origin;
        dp: VecVar<3> = t.vector_of("dp", output(Some("m/s"), "Flange velocity in the base frame"))
            => &(o.arm.model.tip_jacobian(&o.k).fixed_rows::<3>(0) * o.arm.plant.state.dq);
        books: Books = Books::declare(t, "Work of tau + tau_ext, J^T F_flange and the table's force on the joints since the start");
        // appended, so that the value references above stay what they were:
        // what a pose controller reads of a torque-controlled arm (libfranka's
        // O_T_EE and zero Jacobian)
        r: MatVar<3> = t.matrix_of("R", output(None,
            "Flange (panda_link8) orientation in the base frame, a rotation matrix (with p, the flange's pose)"))
            => &o.k.tip_rotation;
        jacobian: RectVar<6, N> = t.rect_of("J", output(None,
            "The flange's Jacobian at its origin in the base frame's axes: rows 1-3 its linear velocity, rows 4-6 its angular velocity (Pinocchio's LOCAL_WORLD_ALIGNED)"))
            => &o.arm.model.tip_jacobian(&o.k);
        // appended too: a table to press on, and a wrench on the flange
        table: TableParams = TableParams::declare(t);
        f_flange: VecVar<6> = t.vector_of("F_flange", input(None, 0.0,
            "External wrench on the flange, base frame: force (N), then torque (N.m); it acts on the joints as J^T F_flange, J at the step's start, held over the step"));
        f_contact: VecVar<3> = t.vector_of("F_contact", output(Some("N"),
            "The table's force on the flange, base frame (with F_flange, what a wrist sensor measures)"))
            => &o.arm.plant.contact_force();
        // appended too: the arm's integrator
        integrator: Integrator = Integrator::declare(t);
    }
}

impl Vars {
    /// The arm with its table and integrator.
    fn build(&self, v: &Values) -> Result<Arm, ModelError> {
        arm::build(v, &self.arm, &self.table, &self.integrator)
    }
}

pub struct PandaJointsFmu {
    vars: Vars,
    arm: Option<Arm>,
}

impl Adapter for PandaJointsFmu {
    type Vars = Vars;
    fn describe() -> (Table, Vars) {
        table()
    }
    fn fresh(vars: Vars) -> Self {
        Self { vars, arm: None }
    }
}

fn not_initialized() -> ModelError {
    ModelError("not initialized".into())
}

impl Model for PandaJointsFmu {
    fn initialize(&mut self, v: &Values, _start_time: f64) -> Result<(), ModelError> {
        self.arm = Some(self.vars.build(v)?);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _t: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let arm = self.arm.as_ref().ok_or_else(not_initialized)?;
        let k = arm.model.kinematics(&arm.plant.state.q);
        w.write(v, &Now { arm, k });
        w.books.write(v, &Ledger::of(arm));
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let arm = self.arm.as_mut().ok_or_else(not_initialized)?;
        let mut applied: JointVector<N> = v.vector(w.tau) + v.vector(w.tau_ext);
        let wrench: Vector6<f64> = v.vector(w.f_flange);
        if wrench != Vector6::zeros() {
            let k = arm.model.kinematics(&arm.plant.state.q);
            applied += arm.model.tip_jacobian(&k).transpose() * wrench;
        }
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
        self.arm = arm::restore("PandaJoints", bytes, || self.vars.build(values))?;
        Ok(())
    }
}
