//! What the Panda FMUs share: the arm's parameters, its energy books as
//! outputs, and its saved state.

use crate::adapter::{output, param, restore_state, save_state};
use fmi_layer::{ModelError, Values, Var, VecVar};
use serde::{Deserialize, Serialize};
use tank_impedance_arm::nalgebra::Vector3;
use tank_impedance_arm::{panda, Chain, JointVector};
use tank_impedance_sim::{
    contact, ArmPlant, ArmState, DEFAULT_SUBSTEP, REFERENCE_SUBSTEP, SUBSTEP_RANGE,
};

pub(crate) const N: usize = panda::DOF;

fmi_layer::variables! {
    /// The arm's parameters: initial state, friction, gravity, payload.
    pub(crate) struct ArmParams in t(model_outputs: &str) {
        q0: VecVar<N> = t.vector_from("q0", param(Some("rad"), 0.0,
            "Initial joint angle (default: the ready pose)"), |i| Some(panda::READY[i]));
        dq0: VecVar<N> = t.vector_of("dq0", param(Some("rad/s"), 0.0, "Initial joint velocity"));
        friction: VecVar<N> = t.vector_of("friction", param(Some("N.m.s/rad"), 0.0,
            &format!("Viscous joint friction: a torque -friction q' that {model_outputs} do not know")).min(0.0));
        gravity: VecVar<3> = t.vector_from("gravity", param(Some("m/s2"), 0.0, "Gravity in the base frame"),
            |i| Some(panda::GRAVITY[i]));
        payload: Var = t.scalar("payload", param(Some("kg"), 0.0,
            &format!("A point mass at the flange that {model_outputs} do not know: it changes the arm, not what a controller is told")).min(0.0));
    }
}

/// The stiffest table the arm integrates with a wide margin, N/m (its RK4
/// sub-steps shorten with the table's stiffness: `ArmPlant::step`).
pub(crate) const MAX_TABLE_STIFFNESS: f64 = 1e6;

fmi_layer::variables! {
    /// The arm's integrator.
    pub(crate) struct Integrator in t {
        substep: Var = t.scalar("substep", param(Some("s"), DEFAULT_SUBSTEP,
            &format!("Longest RK4 sub-step of the arm's integration: each step is cut into equal sub-steps of at most this, shorter near a stiff table ({REFERENCE_SUBSTEP} s: the reference integrator; docs/panda.md gives the error per sub-step)"))
            .min(SUBSTEP_RANGE.0).max(SUBSTEP_RANGE.1));
    }
}

impl Integrator {
    pub fn apply(&self, v: &Values, arm: &mut Arm) -> Result<(), ModelError> {
        arm.plant
            .set_substep(v.real(self.substep))
            .map_err(|e| ModelError(format!("substep: {e}")))
    }
}

/// A Panda FMU's arm from its parameters: the arm, its table (none at zero
/// stiffness) and its integrator's sub-step (both FMUs, at initialization
/// and at a restore).
pub(crate) fn build(
    v: &Values,
    arm: &ArmParams,
    table: &TableParams,
    integrator: &Integrator,
) -> Result<Arm, ModelError> {
    let mut built = arm.build(v)?;
    table.apply(v, &mut built)?;
    integrator.apply(v, &mut built)?;
    Ok(built)
}

fmi_layer::variables! {
    /// A frictionless table under the flange (the Panda FMUs' contact).
    pub(crate) struct TableParams in t {
        height: Var = t.scalar("table.height", param(Some("m"), 0.0,
            "Height of a frictionless table under the flange, base frame: it pushes the flange up with table.stiffness (table.height - p[3]) while p[3] < table.height"));
        stiffness: Var = t.scalar("table.stiffness", param(Some("N/m"), 0.0,
            "Stiffness of the table's contact (0: no table; a table under a compliant tool is 1e3-1e4 N/m, at most 1e6). Its force acts inside every RK4 sub-step")
            .min(0.0).max(MAX_TABLE_STIFFNESS));
    }
}

impl TableParams {
    /// Puts the table under `arm`'s flange (none at zero stiffness).
    pub fn apply(&self, v: &Values, arm: &mut Arm) -> Result<(), ModelError> {
        let (height, stiffness) = (v.real(self.height), v.real(self.stiffness));
        if !(0.0..=MAX_TABLE_STIFFNESS).contains(&stiffness) {
            return Err(ModelError(format!(
                "table.stiffness = {stiffness} N/m is out of range: 0 (no table) to {MAX_TABLE_STIFFNESS} N/m"
            )));
        }
        if stiffness > 0.0 {
            arm.plant.table = Some(contact::Table { height, stiffness });
        }
        Ok(())
    }
}

impl ArmParams {
    pub fn build(&self, v: &Values) -> Result<Arm, ModelError> {
        let gravity: Vector3<f64> = v.vector(self.gravity);
        // bounds a physical arm keeps, so that every output stays finite
        let refuse = |name: &str, value: f64, bound: &str| {
            Err(ModelError(format!(
                "{name} = {value} is out of range: {bound}"
            )))
        };
        if gravity.norm() > 100.0 {
            return refuse(
                "gravity",
                gravity.norm(),
                "|gravity| must be at most 100 m/s2",
            );
        }
        let payload = v.real(self.payload);
        if payload > 1000.0 {
            return refuse("payload", payload, "at most 1000 kg");
        }
        let dq0: JointVector<N> = v.vector(self.dq0);
        if dq0.amax() > 1000.0 {
            return refuse("dq0", dq0.amax(), "each at most 1000 rad/s");
        }
        let model = panda::panda(gravity)?;
        let chain = model.with_tip_mass(payload);
        let plant = ArmPlant::new(chain, v.vector(self.friction), v.vector(self.q0), dq0);
        Ok(Arm { plant, model })
    }
}

/// The arm's energy books at a communication point.
pub(crate) struct Ledger {
    energy: f64,
    port_work: f64,
    dissipated: f64,
    residual: f64,
}

impl Ledger {
    pub fn of(arm: &Arm) -> Self {
        let s = arm.plant.state;
        let energy = arm.plant.energy();
        Self {
            energy,
            port_work: s.port_work,
            dissipated: s.dissipated,
            residual: energy - arm.plant.start_energy() - s.port_work + s.dissipated,
        }
    }
}

fmi_layer::variables! {
    /// The arm's energy books as outputs.
    pub(crate) struct Books in t(port: &str), writes o: &Ledger {
        energy: Var = t.scalar("E", output(Some("J"), "Kinetic plus potential energy of the arm (with its payload)"))
            => o.energy;
        port_work: Var = t.scalar("W_port", output(Some("J"), port)) => o.port_work;
        dissipated: Var = t.scalar("E_friction", output(Some("J"), "Energy the joint friction took since the start"))
            => o.dissipated;
        residual: Var = t.scalar("energy_residual", output(Some("J"),
            "E - E(0) - W_port + E_friction: the integration's energy error (under 1e-6 J over 10 s at the default substep; docs/panda.md)")) => o.residual;
    }
}

/// The arm as it moves (with its payload) and as a controller is told it is.
pub(crate) struct Arm {
    pub plant: ArmPlant<N>,
    pub model: Chain<N>,
}

impl Arm {
    /// Holds the joint torques `applied` for `h`; a state that leaves the
    /// finite numbers is refused and the step undone.
    pub fn step(&mut self, applied: &JointVector<N>, h: f64) -> Result<(), ModelError> {
        let before = self.plant.state;
        self.plant.step(applied, h)?;
        let s = self.plant.state;
        if s.q.iter().chain(s.dq.iter()).any(|x| !x.is_finite()) {
            self.plant.restore(before, self.plant.start_energy());
            return Err(ModelError(format!(
                "the arm's state became non-finite over a step of {h} s (torques too large?)"
            )));
        }
        Ok(())
    }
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

pub(crate) fn save(arm: Option<&Arm>) -> Vec<u8> {
    save_state(arm.map(|a| {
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

/// Restores what [`save`] wrote into `arm` (built from the snapshot's
/// values); `Ok(false)`: the snapshot was of an uninitialized instance.
pub(crate) fn restore(
    model: &str,
    bytes: &[u8],
    arm: impl FnOnce() -> Result<Arm, ModelError>,
) -> Result<Option<Arm>, ModelError> {
    match restore_state::<Saved>(model, bytes)? {
        Some(saved) => {
            let mut arm = arm()?;
            arm.plant.restore(
                ArmState {
                    q: saved.q.into(),
                    dq: saved.dq.into(),
                    port_work: saved.port_work,
                    dissipated: saved.dissipated,
                },
                saved.start_energy,
            );
            Ok(Some(arm))
        }
        None => Ok(None),
    }
}
