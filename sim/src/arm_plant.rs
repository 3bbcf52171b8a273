//! An arm as a plant: `M(q) q'' + C(q, q') q' + g(q) = tau + tau_ext - B q'
//! + J^T F_table` integrated over a held step, with its own energy books.

use crate::contact::Table;
use nalgebra::Vector3;
use tank_impedance_arm::{Chain, JointVector};

/// The reference integrator's sub-step, s: classical RK4 at 0.1 ms, what
/// every arm run used before the default became [`DEFAULT_SUBSTEP`]
/// (docs/panda.md, "The arm's integrator").
pub const REFERENCE_SUBSTEP: f64 = 1e-4;

/// The longest integration sub-step by default, s: a communication step is
/// cut into equal RK4 sub-steps of at most this, two per 1 ms sample (a
/// quarter of the reference's work). From every sample of the 10 s joint
/// and pose experiments, one 1 ms step is off RK4 at 10 µs by at most
/// 5.3e-15 rad in free motion and 4e-10 rad where the table's force kinks
/// (9.3e-10 rad summed over the pose experiment), its books by 8.6e-12 J;
/// the conventional joint-space loop's trajectory, by 3.1e-13 rad
/// (`sim/tests/integration/arm_plant.rs`, docs/panda.md).
pub const DEFAULT_SUBSTEP: f64 = 5e-4;

/// The range a sub-step may be set in, s: from RK4 at 10 µs (the
/// integration error's reference) to one sub-step per 1 ms sample.
pub const SUBSTEP_RANGE: (f64, f64) = (1e-5, 1e-3);

/// The longest step [`ArmPlant::step`] takes at once, s (200 sub-steps by
/// default, 10 000 at the shortest sub-step: about 35 ms of work): a
/// longer one is refused, so that no call of an FMU
/// takes long (the fuzzer's 10 s budget per input holds many calls). A
/// master steps an arm at a few ms.
pub const MAX_STEP: f64 = 0.1;

/// A step [`ArmPlant::step`] refuses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepTooLong {
    pub h: f64,
}

impl core::fmt::Display for StepTooLong {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "a step of {} s is longer than the {MAX_STEP} s the arm integrates at once: take shorter steps",
            self.h
        )
    }
}

impl std::error::Error for StepTooLong {}

/// A sub-step [`ArmPlant::set_substep`] refuses: outside [`SUBSTEP_RANGE`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SubstepOutOfRange {
    pub substep: f64,
}

impl core::fmt::Display for SubstepOutOfRange {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let (lo, hi) = SUBSTEP_RANGE;
        write!(
            f,
            "an integration sub-step of {} s is outside [{lo}, {hi}] s",
            self.substep
        )
    }
}

impl std::error::Error for SubstepOutOfRange {}

/// The arm's state and its energy books since the start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmState<const N: usize> {
    pub q: JointVector<N>,
    pub dq: JointVector<N>,
    /// Work of `tau + tau_ext` and of the table's force on the joints, J.
    pub port_work: f64,
    /// Energy the viscous friction took, J.
    pub dissipated: f64,
}

/// The arm the plant integrates: its chain (which may differ from the model
/// a controller is given, e.g. by an unmodelled payload) and its friction.
#[derive(Clone, Debug)]
pub struct ArmPlant<const N: usize> {
    pub chain: Chain<N>,
    /// Viscous friction per joint, N m s/rad.
    pub friction: JointVector<N>,
    /// A table the flange may touch: its force acts inside every
    /// integration stage (a contact is stiff; holding it over a step would
    /// be wrong by the step's motion times the stiffness).
    pub table: Option<Table>,
    pub state: ArmState<N>,
    /// Kinetic plus potential energy at the start, J.
    start_energy: f64,
    /// The longest RK4 sub-step, s.
    substep: f64,
}

/// The state's derivative: (q', q'', the port's power, the friction's).
type Rate<const N: usize> = (JointVector<N>, JointVector<N>, f64, f64);

impl<const N: usize> ArmPlant<N> {
    pub fn new(
        chain: Chain<N>,
        friction: JointVector<N>,
        q0: JointVector<N>,
        dq0: JointVector<N>,
    ) -> Self {
        let state = ArmState {
            q: q0,
            dq: dq0,
            port_work: 0.0,
            dissipated: 0.0,
        };
        let mut plant = Self {
            chain,
            friction,
            table: None,
            state,
            start_energy: 0.0,
            substep: DEFAULT_SUBSTEP,
        };
        plant.start_energy = plant.energy();
        plant
    }

    /// The arm with `table` under its flange.
    pub fn with_table(mut self, table: Table) -> Self {
        self.table = Some(table);
        self
    }

    /// The force the table pushes the flange with now (what a wrist sensor
    /// measures), N; zero without a table or contact.
    pub fn contact_force(&self) -> Vector3<f64> {
        match self.table {
            Some(t) => t.force(&self.chain.kinematics(&self.state.q).tip_origin),
            None => Vector3::zeros(),
        }
    }

    /// The longest RK4 sub-step, s.
    pub fn substep(&self) -> f64 {
        self.substep
    }

    /// Integrates in RK4 sub-steps of at most `substep` s, within
    /// [`SUBSTEP_RANGE`] ([`REFERENCE_SUBSTEP`] for the reference).
    pub fn set_substep(&mut self, substep: f64) -> Result<(), SubstepOutOfRange> {
        let (lo, hi) = SUBSTEP_RANGE;
        if !(lo..=hi).contains(&substep) {
            return Err(SubstepOutOfRange { substep });
        }
        self.substep = substep;
        Ok(())
    }

    /// Continues from `state` (a restored one), keeping the start energy.
    pub fn restore(&mut self, state: ArmState<N>, start_energy: f64) {
        self.state = state;
        self.start_energy = start_energy;
    }

    pub fn start_energy(&self) -> f64 {
        self.start_energy
    }

    /// Kinetic plus potential energy now, J.
    pub fn energy(&self) -> f64 {
        let k = self.chain.kinematics(&self.state.q);
        self.chain.kinetic_energy(&k, &self.state.dq) + self.chain.potential_energy(&k)
    }

    /// How far the books are from balancing: `E - E_0 - W + D`, J (0 up to
    /// the integration error).
    pub fn energy_residual(&self) -> f64 {
        self.energy() - self.start_energy - self.state.port_work + self.state.dissipated
    }

    fn rate(&self, q: &JointVector<N>, dq: &JointVector<N>, applied: &JointVector<N>) -> Rate<N> {
        let (k, contact) = match self.table {
            None => (self.chain.joints(q), None),
            Some(t) => {
                let k = self.chain.kinematics(q);
                let f = t.force(&k.tip_origin);
                let on_joints = (f != Vector3::zeros())
                    .then(|| self.chain.tip_jacobian(&k).fixed_rows::<3>(0).transpose() * f);
                (k.joints, on_joints)
            }
        };
        let applied = &match contact {
            Some(tau) => applied + tau,
            None => *applied,
        };
        let friction = self.friction.component_mul(dq);
        let ddq = self.chain.forward_dynamics(&k, dq, &(applied - friction));
        (*dq, ddq, applied.dot(dq), friction.dot(dq))
    }

    /// `q''` now under `applied = tau + tau_ext`.
    pub fn acceleration(&self, applied: &JointVector<N>) -> JointVector<N> {
        self.rate(&self.state.q, &self.state.dq, applied).1
    }

    /// Holds `applied = tau + tau_ext` for `h` seconds: classical RK4 in
    /// equal sub-steps of at most [`Self::substep`], the energy books
    /// integrated with the state. A step beyond [`MAX_STEP`] (or not a
    /// number) is refused, and nothing moves; `h <= 0` does nothing.
    pub fn step(&mut self, applied: &JointVector<N>, h: f64) -> Result<(), StepTooLong> {
        if h.is_nan() || h > MAX_STEP {
            return Err(StepTooLong { h });
        }
        if h <= 0.0 {
            return Ok(());
        }
        // a table's contact is a spring on the flange: keep its frequency
        // times the sub-step at 0.1 or less, for an effective mass down to
        // 0.5 kg (no shorter than the default below 5e3 N/m)
        let substep = match self.table {
            Some(t) if t.stiffness > 0.0 => self.substep.min(0.1 * (0.5 / t.stiffness).sqrt()),
            _ => self.substep,
        };
        let n = (h / substep).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        for _ in 0..n {
            let s = self.state;
            let k1 = self.rate(&s.q, &s.dq, applied);
            let k2 = self.rate(
                &(s.q + k1.0 * (dt / 2.0)),
                &(s.dq + k1.1 * (dt / 2.0)),
                applied,
            );
            let k3 = self.rate(
                &(s.q + k2.0 * (dt / 2.0)),
                &(s.dq + k2.1 * (dt / 2.0)),
                applied,
            );
            let k4 = self.rate(&(s.q + k3.0 * dt), &(s.dq + k3.1 * dt), applied);
            let w = dt / 6.0;
            self.state = ArmState {
                q: s.q + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * w,
                dq: s.dq + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * w,
                port_work: s.port_work + (k1.2 + 2.0 * k2.2 + 2.0 * k3.2 + k4.2) * w,
                dissipated: s.dissipated + (k1.3 + 2.0 * k2.3 + 2.0 * k3.3 + k4.3) * w,
            };
        }
        Ok(())
    }
}
