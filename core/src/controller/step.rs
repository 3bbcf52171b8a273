//! What an evaluation reports ([`Step`]) and what a commit keeps
//! ([`Memory`]). The memory is the whole state a controller carries from one
//! sample to the next; a step is that memory for the sample just evaluated,
//! and the few outputs that are not in it. Outputs that follow from the
//! memory (the storage, the passivity margin, `x_t`) are computed when read.

use super::delay::InFlight;
use crate::model_error::ModelErrorMemory;
use crate::reference::{Before, ReferenceJump, ReferenceMemory};
use crate::tank::TankFunction;
use crate::Vector;
use core::fmt;

/// What a controller remembers of a sample, for the step from it.
/// Serializable (feature `serde`), so that a caller can save and restore
/// it; opaque otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Memory<const N: usize> {
    pub(crate) t: f64,
    /// Tracking error `e = x - x_d` and its rate.
    pub(crate) e: Vector<N>,
    pub(crate) e_dot: Vector<N>,
    /// Robot velocity and the measured external force.
    pub(crate) v: Vector<N>,
    pub(crate) f_ext: Vector<N>,
    /// Energy of the impedance: `V_c` (23) with a tank, `V_d` (19) without.
    pub(crate) impedance_energy: f64,
    /// `integral of e'^T F_ext` up to t, and `W(0)`.
    pub(crate) port_work: f64,
    pub(crate) w0: f64,
    /// The reference, the jerk assumed of it, its jumps (§14).
    pub(crate) reference: ReferenceMemory<N>,
    /// The tank's part (`None` for the conventional controller).
    pub(crate) tank: Option<TankMemory<N>>,
}

impl<const N: usize> Memory<N> {
    /// What the reference's follower needs of this sample.
    pub(crate) fn before(&self) -> Before<'_, N> {
        Before {
            t: self.t,
            e: &self.e,
            e_dot: &self.e_dot,
            v: &self.v,
            storage: self.impedance_energy,
            reference: &self.reference,
        }
    }
}

/// What a tank controller adds to the memory.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct TankMemory<const N: usize> {
    pub stored: StoredTank,
    /// `T` the valve predicted for the next sample (NaN: the paper's ODE
    /// does not predict).
    pub predicted: f64,
    pub model_error: ModelErrorMemory<N>,
    /// The forces committed last: with an actuation delay they still drive
    /// the plant (§16).
    pub in_flight: InFlight<N>,
}

/// The tank as its law keeps it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) enum StoredTank {
    /// The exact bookkeeping books the energy `T`, J.
    Energy(f64),
    /// The paper's ODE integrates the state `x_t` at the rate `x_t'`
    /// evaluated at the sample.
    State { x_t: f64, rate: f64 },
}

impl StoredTank {
    /// `T`.
    #[inline]
    pub fn energy(self, f: TankFunction) -> f64 {
        match self {
            StoredTank::Energy(t) => t,
            StoredTank::State { x_t, .. } => f.energy(x_t),
        }
    }

    /// `x_t`.
    pub fn state(self, f: TankFunction) -> f64 {
        match self {
            StoredTank::Energy(t) => f.state(t),
            StoredTank::State { x_t, .. } => x_t,
        }
    }
}

/// `None` before the first commit.
pub type ControllerState<const N: usize> = Option<Memory<N>>;

/// A state given to [`super::Controller::set_state`] that another kind of
/// controller saved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateError {
    /// Who saved it, and who was asked to restore it.
    pub saved_by: &'static str,
    pub restored_into: &'static str,
}

/// Which controller keeps a memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Keeper {
    Conventional,
    Exact,
    Paper,
}

impl Keeper {
    fn of<const N: usize>(m: &Memory<N>) -> Self {
        match m.tank.map(|t| t.stored) {
            None => Keeper::Conventional,
            Some(StoredTank::Energy(_)) => Keeper::Exact,
            Some(StoredTank::State { .. }) => Keeper::Paper,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Keeper::Conventional => "the conventional controller",
            Keeper::Exact => "a tank controller with the exact bookkeeping",
            Keeper::Paper => "a tank controller with the paper's ODE",
        }
    }
}

impl StateError {
    /// `Ok` when `state` is `keeper`'s (or empty).
    pub(crate) fn check<const N: usize>(
        state: &ControllerState<N>,
        keeper: Keeper,
    ) -> Result<(), StateError> {
        match state.as_ref().map(Keeper::of) {
            Some(saver) if saver != keeper => Err(StateError {
                saved_by: saver.name(),
                restored_into: keeper.name(),
            }),
            _ => Ok(()),
        }
    }
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the state was saved by {} and cannot be restored into {}",
            self.saved_by, self.restored_into
        )
    }
}

impl core::error::Error for StateError {}

/// Why `T` fell below `T_min` at a sample: the start of a tank-low episode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TankLow {
    /// `T_0 < T_min`: the tank starts below it, and the damper refills it.
    StartsBelow,
    /// The robot did not move over the step as the controller's model
    /// predicted (model error, friction, contact, a step longer than
    /// planned): the plant took `taken` J more than the valve planned.
    Unplanned { taken: f64 },
    /// The step was planned to end below `T_min` (`predicted`, J): even a
    /// closed valve could not keep it, as when the actuator limit binds.
    Unavoidable { predicted: f64 },
    /// The paper's update: its on/off gate (26) let the tank's ODE pass
    /// `T_min` within a step.
    PaperGate,
}

/// The tank at the sample, as reported.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TankReading {
    /// `T`, J: an energy, never below 0.
    pub energy: f64,
    /// `T` as booked (§5): below 0 when the loop took more than the tank
    /// held, by the energy the loop generated (§16).
    pub books: f64,
    pub sigma: f64,
    pub function: TankFunction,
}

/// The result of an evaluation at a sample t_k: the force to hold over the
/// next step and every output, and the memory a commit keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step<const N: usize> {
    pub(crate) memory: Memory<N>,
    pub(crate) f_tau: Vector<N>,
    pub(crate) tank: Option<TankReading>,
    pub(crate) valve: f64,
    pub(crate) p_tank: f64,
    pub(crate) recovery: f64,
    pub(crate) model_error_force: Vector<N>,
    pub(crate) reference_jump: Option<ReferenceJump>,
    pub(crate) tank_low_started: Option<TankLow>,
    pub(crate) inertia_limited: bool,
    pub(crate) reference_jump_started: bool,
    pub(crate) repeated_sample: bool,
    /// The step length the force was planned for.
    pub(crate) horizon: f64,
    /// The actuation delay the force was planned for, samples.
    pub(crate) delay: usize,
}

impl<const N: usize> Step<N> {
    /// The sample time t_k, s.
    pub fn t(&self) -> f64 {
        self.memory.t
    }

    /// The force `F_tau` (13)/(29) to hold over the next step, N.
    pub fn f_tau(&self) -> &Vector<N> {
        &self.f_tau
    }

    /// Tracking error `e = x - x_d`, m.
    pub fn e(&self) -> &Vector<N> {
        &self.memory.e
    }

    /// Its rate `e' = x' - x_d'`, m/s.
    pub fn e_dot(&self) -> &Vector<N> {
        &self.memory.e_dot
    }

    /// Tank energy `T`, J (`None` without a tank): never below 0. When the
    /// loop took more than the tank held, `T` is 0 and the shortfall shows
    /// in the passivity margin ([`Step::tank_books`] has it, §16).
    pub fn tank_energy(&self) -> Option<f64> {
        self.tank.map(|t| t.energy)
    }

    /// `T` as the books have it (§5), J: below 0 by the energy the loop
    /// generated when it took more than the tank held; the controller plans
    /// from it, so that it pays the debt back before it spends again.
    pub fn tank_books(&self) -> Option<f64> {
        self.tank.map(|t| t.books)
    }

    /// Tank state `x_t`, whose energy `T(x_t)` is (`None` without a tank).
    pub fn x_t(&self) -> Option<f64> {
        let (reading, memory) = (self.tank?, self.memory.tank?);
        Some(memory.stored.state(reading.function))
    }

    /// Exact update: 1 if the step that ended stored all the energy it
    /// brought, 0 if the full tank refused some. Paper update: eq. (8) at
    /// `T(t_k)`. `None` without a tank.
    pub fn sigma(&self) -> Option<f64> {
        self.tank.map(|t| t.sigma)
    }

    /// Fraction of the time-varying part the tank lets through, in [0, 1]
    /// (1 without a tank).
    pub fn valve(&self) -> f64 {
        self.valve
    }

    /// Power drawn from the tank over the step that ended, W.
    pub fn p_tank(&self) -> f64 {
        self.p_tank
    }

    /// The storage function `W` of the whole loop: eq. (27) with a tank, eq.
    /// (19) without. "Storage" means this W everywhere in the code.
    pub fn storage(&self) -> f64 {
        match self.tank {
            Some(t) => self.memory.impedance_energy + t.energy, // (27)
            None => self.memory.impedance_energy,
        }
    }

    /// `integral of e'^T F_ext dt + reference energy - (W(t) - W(0))`, J:
    /// >= 0 while (34) holds.
    pub fn passivity_margin(&self) -> f64 {
        let m = &self.memory;
        (m.port_work + m.reference.energy) - (self.storage() - m.w0)
    }

    /// The desired inertia was raised to the floor at this sample.
    pub fn inertia_limited(&self) -> bool {
        self.inertia_limited
    }

    /// Tank energy the plant took (< 0) or gave (> 0) beyond what the valve
    /// predicted, summed since the start, J: the cost of model error (and of
    /// steps longer than planned). About 1e-12 J with an exact model.
    pub fn model_error_energy(&self) -> f64 {
        self.memory
            .tank
            .map_or(0.0, |t| t.model_error.error_energy())
    }

    /// The force by which the robot model was measured wrong over the step
    /// that ended, `Lambda (x''_measured - x''_model)`, N; the tank
    /// controllers cancel `model_error_gain` of it over the next step. Zero
    /// while the model is exact to 1e-6 of the force.
    pub fn model_error_force(&self) -> &Vector<N> {
        &self.model_error_force
    }

    /// `T` fell below `T_min` at this sample, after being at or above it (or
    /// starts below it): a new episode to warn of once, and
    /// why.
    pub fn tank_low_started(&self) -> Option<TankLow> {
        self.tank_low_started
    }

    /// Damping injected to refill a tank the plant overdrew, as the fraction
    /// `b` of the most one step can dissipate (`beta = 2 b / h`), in [0, 1].
    pub fn recovery(&self) -> f64 {
        self.recovery
    }

    /// The storage's jumps at reference discontinuities, summed since the
    /// start, J: the energy the reference changes added (< 0: took). Booked
    /// here, not in the tank (docs/controller.md §14).
    pub fn reference_energy(&self) -> f64 {
        self.memory.reference.energy
    }

    /// The reference's jump at this sample, when it jumped here.
    pub fn reference_jump(&self) -> Option<ReferenceJump> {
        self.reference_jump
    }

    /// The reference jumped at this sample and had not at the previous one:
    /// a new discontinuity to tell of once.
    pub fn reference_jump_started(&self) -> bool {
        self.reference_jump_started
    }

    /// The sample holds the previous one's inputs bit for bit, only later: a
    /// master reading the outputs again after a step, before it set new
    /// inputs (a Jacobi master). The force read then is computed from the
    /// previous step's states.
    pub fn repeated_sample(&self) -> bool {
        self.repeated_sample
    }

    /// The step length the force was planned for, s.
    pub fn horizon(&self) -> f64 {
        self.horizon
    }

    /// The actuation delay the force was planned for, in samples: it acts
    /// that many steps after the sample (§16).
    pub fn actuation_delay(&self) -> usize {
        self.delay
    }
}
