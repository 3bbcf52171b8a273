//! `PandaJoints`: the Franka Emika Panda in joint space as an FMU,
//! `M(q) q'' + C(q, q') q' + g(q) = tau + tau_ext - B q'`, with the model
//! quantities a controller compensates with as outputs.

use crate::adapter::{axis, entry, input, output, param, restore_state, save_state, Adapter};
use fmi_layer::{MatVar, Model, ModelError, Table, Values, Var, VecVar};
use serde::{Deserialize, Serialize};
use tank_impedance_arm::nalgebra::Vector3;
use tank_impedance_arm::{panda, ArmPlant, ArmState, Chain, JointVector};

const N: usize = panda::DOF;

#[derive(Clone, Copy, Debug)]
pub(super) struct Vars {
    q0: VecVar<N>,
    dq0: VecVar<N>,
    friction: VecVar<N>,
    gravity: VecVar<3>,
    payload: Var,
    tau: VecVar<N>,
    tau_ext: VecVar<N>,
    q: VecVar<N>,
    dq: VecVar<N>,
    m: MatVar<N>,
    c: MatVar<N>,
    g: VecVar<N>,
    p: VecVar<3>,
    dp: VecVar<3>,
    energy: Var,
    port_work: Var,
    dissipated: Var,
    energy_residual: Var,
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
    let q0 = t.vector::<N>("q0", |i| {
        param(
            Some("rad"),
            panda::READY[i],
            &axis("Initial joint angle (default: the ready pose)", N, i),
        )
    });
    let dq0 = t.vector::<N>("dq0", |i| {
        param(Some("rad/s"), 0.0, &axis("Initial joint velocity", N, i))
    });
    let friction = t.vector::<N>("friction", |i| {
        param(
            Some("N.m.s/rad"),
            0.0,
            &axis(
                "Viscous joint friction: a torque -friction q' the model outputs do not know",
                N,
                i,
            ),
        )
        .min(0.0)
    });
    let gravity = t.vector::<3>("gravity", |i| {
        param(
            Some("m/s2"),
            panda::GRAVITY[i],
            &axis("Gravity in the base frame", 3, i),
        )
    });
    let payload = t.scalar(
        "payload",
        param(
            Some("kg"),
            0.0,
            "A point mass at the flange the model outputs (M, C, g) do not know: it changes the arm, not what a controller is told",
        )
        .min(0.0),
    );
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
    let energy = t.scalar(
        "E",
        output(
            Some("J"),
            "Kinetic plus potential energy of the arm (with its payload)",
        ),
    );
    let port_work = t.scalar(
        "W_port",
        output(
            Some("J"),
            "Work of tau + tau_ext on the joints since the start",
        ),
    );
    let dissipated = t.scalar(
        "E_friction",
        output(Some("J"), "Energy the joint friction took since the start"),
    );
    let energy_residual = t.scalar(
        "energy_residual",
        output(
            Some("J"),
            "E - E(0) - W_port + E_friction: the integration's energy error (about 1e-10 J over 10 s)",
        ),
    );
    (
        t,
        Vars {
            q0,
            dq0,
            friction,
            gravity,
            payload,
            tau,
            tau_ext,
            q,
            dq,
            m,
            c,
            g,
            p,
            dp,
            energy,
            port_work,
            dissipated,
            energy_residual,
        },
    )
}

/// The arm as it moves (with its payload) and as a controller is told it is.
struct Arm {
    plant: ArmPlant<N>,
    model: Chain<N>,
}

pub struct PandaJointsFmu {
    vars: Vars,
    arm: Option<Arm>,
}

/// What an initialized arm remembers beyond its parameters.
#[derive(Serialize, Deserialize)]
struct Saved {
    q: [f64; N],
    dq: [f64; N],
    port_work: f64,
    dissipated: f64,
    start_energy: f64,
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

impl PandaJointsFmu {
    fn arm(&self) -> Result<&Arm, ModelError> {
        self.arm
            .as_ref()
            .ok_or_else(|| ModelError("not initialized".into()))
    }
}

impl Model for PandaJointsFmu {
    fn initialize(&mut self, v: &Values, _start_time: f64) -> Result<(), ModelError> {
        let w = &self.vars;
        let gravity: Vector3<f64> = v.vector(w.gravity);
        let model = panda::panda(gravity)?;
        let chain = model.with_tip_mass(v.real(w.payload));
        let plant = ArmPlant::new(chain, v.vector(w.friction), v.vector(w.q0), v.vector(w.dq0));
        self.arm = Some(Arm { plant, model });
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _t: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let arm = self.arm()?;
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
        let energy = arm.plant.energy();
        v.set_real(w.energy, energy);
        v.set_real(w.port_work, s.port_work);
        v.set_real(w.dissipated, s.dissipated);
        v.set_real(
            w.energy_residual,
            energy - arm.plant.start_energy() - s.port_work + s.dissipated,
        );
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let applied: JointVector<N> = v.vector(w.tau) + v.vector(w.tau_ext);
        let arm = self
            .arm
            .as_mut()
            .ok_or_else(|| ModelError("not initialized".into()))?;
        let before = arm.plant.state;
        arm.plant.step(&applied, h)?;
        let s = arm.plant.state;
        if s.q.iter().chain(s.dq.iter()).any(|x| !x.is_finite()) {
            arm.plant.restore(before, arm.plant.start_energy());
            return Err(ModelError(format!(
                "the arm's state became non-finite over a step of {h} s (joint torques too large?)"
            )));
        }
        Ok(())
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.vars);
    }

    fn save(&self) -> Vec<u8> {
        save_state(self.arm.as_ref().map(|a| {
            let s = a.plant.state;
            Saved {
                q: s.q.into(),
                dq: s.dq.into(),
                port_work: s.port_work,
                dissipated: s.dissipated,
                start_energy: a.plant.start_energy(),
            }
        }))
    }

    fn restore(
        &mut self,
        values: &Values,
        start_time: f64,
        bytes: &[u8],
    ) -> Result<(), ModelError> {
        match restore_state::<Saved>("PandaJoints", bytes)? {
            Some(saved) => {
                self.initialize(values, start_time)?;
                let arm = self.arm.as_mut().expect("just built");
                arm.plant.restore(
                    ArmState {
                        q: saved.q.into(),
                        dq: saved.dq.into(),
                        port_work: saved.port_work,
                        dissipated: saved.dissipated,
                    },
                    saved.start_energy,
                );
            }
            None => self.reset(),
        }
        Ok(())
    }
}
