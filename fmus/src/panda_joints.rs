//! `PandaJoints`: the Franka Emika Panda in joint space as an FMU,
//! `M(q) q'' + C(q, q') q' + g(q) = tau + tau_ext - B q'`, with the model
//! quantities a controller compensates with as outputs.

use crate::adapter::{axis, entry, input, output, Adapter};
use crate::arm::{self, Arm, ArmParams, Books, N};
use fmi_layer::{MatVar, Model, ModelError, Table, Values, VecVar};
use tank_impedance_arm::JointVector;

#[derive(Clone, Copy, Debug)]
pub(super) struct Vars {
    arm: ArmParams,
    tau: VecVar<N>,
    tau_ext: VecVar<N>,
    q: VecVar<N>,
    dq: VecVar<N>,
    m: MatVar<N>,
    c: MatVar<N>,
    g: VecVar<N>,
    p: VecVar<3>,
    dp: VecVar<3>,
    books: Books,
}

fn table() -> (Table, Vars) {
    let mut t = Table::new(
        "PandaJoints",
        "PandaJoints",
        "The Franka Emika Panda (7 revolute joints; kinematics and inertias of example-robot-data 6.0.0's panda.urdf, \
         the hand and fingers on link 7) in joint space: M(q) q'' + C(q, q') q' + g(q) = tau + tau_ext - friction q'. \
         Inputs held over each communication step, integrated by RK4 in sub-steps of at most 0.1 ms. Outputs: the \
         state, the flange's position and velocity, and M, C, g of the arm without the payload, to connect to a \
         controller's Lambda_m, mu_m and F_g",
    );
    t.default_experiment = (0.0, 10.0, 1e-3);
    let arm = ArmParams::declare(&mut t, "the outputs M, C and g");
    let tau = t.vector::<N>("tau", |i| {
        input(
            Some("N.m"),
            0.0,
            &axis("Joint torque commanded (a controller's F_tau)", N, i),
        )
    });
    let tau_ext = t.vector::<N>("tau_ext", |i| {
        input(
            Some("N.m"),
            0.0,
            &axis("External joint torque (as a joint torque sensor measures it: connect it to the controller's F_ext too)", N, i),
        )
    });
    let q = t.vector::<N>("q", |i| output(Some("rad"), &axis("Joint angle", N, i)));
    let dq = t.vector::<N>("dq", |i| {
        output(Some("rad/s"), &axis("Joint velocity", N, i))
    });
    let m = t.matrix::<N>("M", |i, j| {
        output(
            Some("kg.m2"),
            &entry(
                "Joint-space inertia M(q) (to the controller's Lambda_m)",
                N,
                i,
                j,
            ),
        )
    });
    let c = t.matrix::<N>("C", |i, j| {
        output(
            Some("N.m.s/rad"),
            &entry("Coriolis/centrifugal matrix C(q, q'), M' - 2C skew-symmetric (to the controller's mu_m)", N, i, j),
        )
    });
    let g = t.vector::<N>("g", |i| {
        output(
            Some("N.m"),
            &axis("Gravity torque g(q) (to the controller's F_g)", N, i),
        )
    });
    let p = t.vector::<3>("p", |i| {
        output(
            Some("m"),
            &axis("Flange (panda_link8) position in the base frame", 3, i),
        )
    });
    let dp = t.vector::<3>("dp", |i| {
        output(
            Some("m/s"),
            &axis("Flange velocity in the base frame", 3, i),
        )
    });
    let books = Books::declare(
        &mut t,
        "Work of tau + tau_ext on the joints since the start",
    );
    (
        t,
        Vars {
            arm,
            tau,
            tau_ext,
            q,
            dq,
            m,
            c,
            g,
            p,
            dp,
            books,
        },
    )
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
        self.arm = Some(self.vars.arm.build(v)?);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _t: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let arm = self.arm.as_ref().ok_or_else(not_initialized)?;
        let s = arm.plant.state;
        let k = arm.model.kinematics(&s.q);
        let jac = arm.model.tip_jacobian(&k);
        v.set_vector(w.q, &s.q);
        v.set_vector(w.dq, &s.dq);
        v.set_matrix(w.m, &arm.model.mass_matrix(&k));
        v.set_matrix(w.c, &arm.model.coriolis_matrix(&k, &s.dq));
        v.set_vector(w.g, &arm.model.gravity_torque(&k));
        v.set_vector(w.p, &k.tip_origin);
        v.set_vector(w.dp, &(jac.fixed_rows::<3>(0) * s.dq));
        w.books.write(v, arm);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let applied: JointVector<N> = v.vector(w.tau) + v.vector(w.tau_ext);
        self.arm
            .as_mut()
            .ok_or_else(not_initialized)?
            .step(&applied, h)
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
        self.arm = arm::restore("PandaJoints", bytes, || self.vars.arm.build(values))?;
        Ok(())
    }
}
