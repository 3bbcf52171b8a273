//! The three controllers behind one interface. Each turns a [`Sample`] into the
//! robot force `F_tau` (eqs. 13/29) and books the energy of the step that ended
//! at the sample.
//!
//! The interface separates a pure [`Controller::evaluate`] (what the force and
//! every output are, given the inputs at t_k) from [`Controller::commit`] (the
//! force is now held over the next step). An importer may evaluate many times
//! for the same t_k; only a commit changes the controller.
//!
//! - [`step`](self::step): what an evaluation reports ([`Step`]) and what a
//!   commit keeps ([`Memory`]);
//! - [`conventional`]: (18) applied directly;
//! - [`with_tank`]: the tank controllers, eqs. (22)-(29), generic over their
//!   [`law`] (the exact bookkeeping or the paper's ODE).

mod conventional;
mod delay;
mod law;
mod step;
mod with_tank;

pub use conventional::Conventional;
#[cfg(test)]
pub(crate) use delay::InFlight;
pub use law::{ExactBookkeeping, PaperOde, TankLaw, BOOKING_RANGE};
pub use step::{ControllerState, Memory, StateError, Step, TankLow};
pub(crate) use step::{StoredTank, TankMemory};
pub use with_tank::TankController;

use crate::choice::Choice;
use crate::config::{ConfigError, ControllerConfig, ForceSensing, RobotModel};
use crate::numbers::Human;
use crate::robot::{ModelProblem, MODEL_SYMMETRY_TOLERANCE};
use crate::tank::{TankFunction, TankUpdate};
use crate::{Matrix, Vector};
use core::fmt;

/// Which controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum ControllerKind {
    /// The desired impedance (18) applied directly: the unprotected baseline.
    Conventional,
    /// Tank with `T = x_t^2/2` (eqs. 36-37), paying for the same parts as the new one.
    Quadratic,
    /// The paper's tank `T = exp(x_t)` (eqs. 25-29).
    Exponential,
}

impl ControllerKind {
    pub const ALL: [ControllerKind; 3] = [
        ControllerKind::Conventional,
        ControllerKind::Quadratic,
        ControllerKind::Exponential,
    ];

    /// The tank's energy function `T(x_t)`, `None` for the conventional controller.
    pub fn tank_function(self) -> Option<TankFunction> {
        match self {
            ControllerKind::Conventional => None,
            ControllerKind::Quadratic => Some(TankFunction::Quadratic),
            ControllerKind::Exponential => Some(TankFunction::Exponential),
        }
    }
}

impl Choice for ControllerKind {
    const SET_NAME: &'static str = "ControllerKind";
    const SET_DESCRIPTION: &'static str = "Which controller computes F_tau";
    const CHOICES: &'static [Self] = &Self::ALL;

    fn name(self) -> &'static str {
        match self {
            ControllerKind::Conventional => "conventional",
            ControllerKind::Quadratic => "quadratic",
            ControllerKind::Exponential => "exponential",
        }
    }

    fn description(self) -> &'static str {
        match self {
            ControllerKind::Conventional => {
                "The desired impedance (18) applied directly, no tank (unprotected baseline)"
            }
            ControllerKind::Quadratic => "Energy tank with T = x_t^2/2 (eqs. 36-37)",
            ControllerKind::Exponential => "Energy tank with T = exp(x_t) (eqs. 25-29)",
        }
    }
}

/// Everything the controller measures or is told at one sample time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<const N: usize> {
    /// Sample time t_k, s.
    pub t: f64,
    /// Measured robot position and velocity.
    pub x: Vector<N>,
    pub v: Vector<N>,
    /// Measured external force, held by the plant until the next sample.
    pub f_ext: Vector<N>,
    /// Desired trajectory.
    pub x_d: Vector<N>,
    pub v_d: Vector<N>,
    pub a_d: Vector<N>,
    /// Desired time-varying impedance `Lambda_d(t), D_d(t), K_d(t)` of (18).
    pub lambda_d: Matrix<N>,
    pub d_d: Matrix<N>,
    pub k_d: Matrix<N>,
    /// Gravity compensation force `F_g` of (11).
    pub f_g: Vector<N>,
    /// The robot's model at this sample, `Lambda(x)` and `mu(x, x')` of
    /// (11), for a robot whose dynamics change with its configuration: every
    /// use of the model in this step (the force (29), the valve's prediction,
    /// the model-error measurement and its reserve) takes it. `None`: the
    /// configuration's constant [`ControllerConfig::robot`].
    pub robot: Option<RobotModel<N>>,
}

impl<const N: usize> Sample<N> {
    /// The robot at `(x, v)` at time `t`; the reference at rest at the
    /// origin, no external force, no gravity, and the desired impedance the
    /// configuration's constant part (no time-varying part). Set the other
    /// fields from there.
    pub fn new(t: f64, cfg: &ControllerConfig<N>, x: Vector<N>, v: Vector<N>) -> Self {
        Self {
            t,
            x,
            v,
            f_ext: Vector::<N>::zeros(),
            x_d: Vector::<N>::zeros(),
            v_d: Vector::<N>::zeros(),
            a_d: Vector::<N>::zeros(),
            lambda_d: cfg.lambda_c,
            d_d: cfg.d_c,
            k_d: cfg.k_c,
            f_g: Vector::<N>::zeros(),
            robot: None,
        }
    }

    /// The first input that is NaN or infinite, by its user-facing name.
    pub fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        // fast path: every input finite (the common case). `x - x` is 0 for
        // a finite x and NaN otherwise, so the sum over all inputs is 0
        // exactly when each is finite: no branch per element
        #[inline(always)]
        #[allow(clippy::eq_op)] // x - x is the point: 0 or NaN
        fn residue(s: &[f64]) -> f64 {
            s.iter().fold(0.0, |sum, x| sum + (x - x))
        }
        #[allow(clippy::eq_op)]
        let all = (self.t - self.t)
            + residue(self.x.as_slice())
            + residue(self.v.as_slice())
            + residue(self.f_ext.as_slice())
            + residue(self.x_d.as_slice())
            + residue(self.v_d.as_slice())
            + residue(self.a_d.as_slice())
            + residue(self.f_g.as_slice())
            + residue(self.lambda_d.as_slice())
            + residue(self.d_d.as_slice())
            + residue(self.k_d.as_slice())
            + self.robot.as_ref().map_or(0.0, |m| {
                residue(m.lambda.as_slice()) + residue(m.mu.as_slice())
            });
        if all == 0.0 {
            return None;
        }
        let vectors = [
            ("x", &self.x),
            ("v", &self.v),
            ("F_ext", &self.f_ext),
            ("x_d", &self.x_d),
            ("v_d", &self.v_d),
            ("a_d", &self.a_d),
            ("F_g", &self.f_g),
        ];
        let none = Matrix::<N>::zeros();
        let model = self.robot.as_ref();
        let matrices = [
            ("Lambda_d", &self.lambda_d),
            ("D_d", &self.d_d),
            ("K_d", &self.k_d),
            ("Lambda_m", model.map_or(&none, |m| &m.lambda)),
            ("mu_m", model.map_or(&none, |m| &m.mu)),
        ];
        if !self.t.is_finite() {
            return Some(("time", self.t));
        }
        for (name, v) in vectors {
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return Some((name, *x));
            }
        }
        for (name, m) in matrices {
            if let Some(x) = m.iter().find(|x| !x.is_finite()) {
                return Some((name, *x));
            }
        }
        None
    }
}

/// Why a controller cannot give a force for a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ControlError {
    /// An input is NaN or infinite (named as users name it).
    NonFiniteInput { name: &'static str, value: f64 },
    /// The tank cannot be updated (the paper's ODE diverged, or the storage
    /// is too large to book).
    Tank { t: f64, reason: TankFailure },
    /// The force overflowed.
    NonFiniteForce { t: f64 },
    /// A jump of the reference whose storage overflows.
    AbsurdReference { t: f64 },
    /// The robot model given with the sample ([`Sample::robot`]) cannot be
    /// used (named as users name it).
    BadModel {
        name: &'static str,
        problem: ModelProblem,
    },
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteInput { name, value } => {
                write!(f, "input {name} is not finite ({value})")
            }
            Self::Tank { t, reason } => write!(f, "tank update failed at t = {t} s: {reason}"),
            Self::NonFiniteForce { t } => {
                write!(f, "the control force is not finite at t = {t} s")
            }
            Self::AbsurdReference { t } => write!(
                f,
                "at t = {t} s the reference jumped so far that the error's storage is not finite \
                 (x_d, v_d and a_d as the step assumed them overflow): refused"
            ),
            Self::BadModel { name, problem } => match problem {
                ModelProblem::Asymmetric { asymmetry } => write!(
                    f,
                    "input {name} must be symmetric: it is asymmetric by {asymmetry:.3e} of its \
                     largest entry (tolerance {MODEL_SYMMETRY_TOLERANCE:e})"
                ),
                ModelProblem::NotPositiveDefinite {
                    smallest_eigenvalue,
                } => write!(
                    f,
                    "input {name} must be positive definite: its smallest eigenvalue is \
                     {smallest_eigenvalue:.4e}"
                ),
            },
        }
    }
}

impl core::error::Error for ControlError {}

/// Why a tank could not be updated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TankFailure {
    /// The exact bookkeeping subtracts energies of the size of the error's
    /// storage `storage` (J); beyond [`BOOKING_RANGE`](crate::BOOKING_RANGE)
    /// `T_min` it cannot resolve `T_min` and refuses.
    StorageOutOfRange { storage: f64, t_min: f64 },
    /// The paper's ODE left the finite numbers (`T_0` in J).
    StateNotFinite {
        function: &'static str,
        x_t: f64,
        t_0: f64,
    },
    /// `T(x_t)` overflows.
    EnergyOverflow { x_t: f64 },
    /// `x_t' = rate` is not finite: `1/y_t` with `y_t = port_gain` is
    /// singular.
    SingularRate { rate: f64, x_t: f64, port_gain: f64 },
}

impl fmt::Display for TankFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::StorageOutOfRange { storage, t_min } => write!(
                f,
                "the tracking error's storage ({storage:.3e} J) is too large to book the tank to \
                 T_min = {} J (a rounding unit of it is {:.1e} J): is the reference absurd?",
                Human(t_min),
                storage * f64::EPSILON
            ),
            Self::StateNotFinite { function, x_t, t_0 } => write!(
                f,
                "the {function} tank's state x_t = {x_t} is not finite (T_0 = {t_0} J)"
            ),
            Self::EnergyOverflow { x_t } => write!(f, "T(x_t = {x_t}) overflows"),
            Self::SingularRate {
                rate,
                x_t,
                port_gain,
            } => write!(
                f,
                "x_t' = {rate} at x_t = {x_t}: 1/y_t with y_t = {port_gain} is singular"
            ),
        }
    }
}

/// One interface for the three controllers. `Send` and `Sync`: a controller
/// holds no interior mutability, and an evaluation is a pure function of it
/// and the sample.
pub trait Controller<const N: usize>: Send + Sync {
    fn kind(&self) -> ControllerKind;

    /// Outputs at the sample `s`, given that the force computed now will be held
    /// for about `horizon` seconds (the tank plans its spending over it).
    /// Pure: calling it twice gives the same answer.
    fn evaluate(&self, s: &Sample<N>, horizon: f64) -> Result<Step<N>, ControlError>;

    /// Accept an evaluation of this controller: its force is held from now
    /// on. (A step of another kind of controller restarts a tank controller,
    /// as [`Controller::reset`] does.)
    fn commit(&mut self, step: &Step<N>);

    /// What the controller remembers: `None` before the first commit.
    fn state(&self) -> ControllerState<N>;

    /// Restore a state that [`Controller::state`] of the same kind of
    /// controller returned; another kind's is refused.
    fn set_state(&mut self, state: ControllerState<N>) -> Result<(), StateError>;

    /// Back to before the first sample.
    fn reset(&mut self);
}

/// Validates `cfg` and builds the controller of `kind` (and of `cfg.update`,
/// for the tank controllers).
pub fn build_controller<const N: usize>(
    kind: ControllerKind,
    cfg: &ControllerConfig<N>,
) -> Result<AnyController<N>, ConfigError> {
    Ok(match kind.tank_function() {
        None => AnyController::Conventional(Conventional::new(cfg)?),
        Some(tank_fn) => match cfg.update {
            TankUpdate::Exact => AnyController::Exact(TankController::new(cfg, tank_fn)?),
            TankUpdate::Paper => AnyController::Paper(TankController::new(cfg, tank_fn)?),
        },
    })
}

/// Any of the three controllers, chosen at run time by [`build_controller`]:
/// no heap, `Send` and `Sync`.
#[derive(Clone, Debug)]
pub enum AnyController<const N: usize> {
    /// The desired impedance (18) applied directly.
    Conventional(Conventional<N>),
    /// A tank controller with the exact bookkeeping (the default).
    Exact(TankController<N, ExactBookkeeping>),
    /// A tank controller with the paper's ODE update.
    Paper(TankController<N, PaperOde>),
}

macro_rules! each {
    ($self:expr, $c:ident => $e:expr) => {
        match $self {
            AnyController::Conventional($c) => $e,
            AnyController::Exact($c) => $e,
            AnyController::Paper($c) => $e,
        }
    };
}

/// The [`Controller`] interface as inherent methods, so that using an
/// `AnyController` needs no trait in scope.
impl<const N: usize> AnyController<N> {
    /// Which controller this is.
    pub fn kind(&self) -> ControllerKind {
        each!(self, c => c.kind())
    }
    /// See [`Controller::evaluate`].
    pub fn evaluate(&self, s: &Sample<N>, horizon: f64) -> Result<Step<N>, ControlError> {
        each!(self, c => c.evaluate(s, horizon))
    }
    /// See [`Controller::commit`].
    pub fn commit(&mut self, step: &Step<N>) {
        each!(self, c => c.commit(step))
    }
    /// See [`Controller::state`].
    pub fn state(&self) -> ControllerState<N> {
        each!(self, c => c.state())
    }
    /// See [`Controller::set_state`].
    pub fn set_state(&mut self, state: ControllerState<N>) -> Result<(), StateError> {
        each!(self, c => c.set_state(state))
    }
    /// See [`Controller::reset`].
    pub fn reset(&mut self) {
        each!(self, c => c.reset())
    }
    /// The plant holds each force `delay` samples late from now on
    /// ([`TankController::set_actuation_delay`]; the conventional controller
    /// applies (18) as it is, the unprotected baseline).
    pub fn set_actuation_delay(&mut self, delay: usize) {
        match self {
            AnyController::Conventional(_) => {}
            AnyController::Exact(c) => c.set_actuation_delay(delay),
            AnyController::Paper(c) => c.set_actuation_delay(delay),
        }
    }
}

impl<const N: usize> Controller<N> for AnyController<N> {
    fn kind(&self) -> ControllerKind {
        AnyController::kind(self)
    }
    fn evaluate(&self, s: &Sample<N>, horizon: f64) -> Result<Step<N>, ControlError> {
        AnyController::evaluate(self, s, horizon)
    }
    fn commit(&mut self, step: &Step<N>) {
        AnyController::commit(self, step)
    }
    fn state(&self) -> ControllerState<N> {
        AnyController::state(self)
    }
    fn set_state(&mut self, state: ControllerState<N>) -> Result<(), StateError> {
        AnyController::set_state(self, state)
    }
    fn reset(&mut self) {
        AnyController::reset(self)
    }
}

/// Feedforward acceleration held over the next step of length `h`: the
/// reference's mean acceleration over the step, `a_d + jerk h / 2`, not its
/// value at the step's start. Holding `a_d(t_k)` lets the sampled reference
/// pump `Lambda_c e' jerk h^2 / 2` per step into the error (docs/controller.md,
/// "Sampled reference"); the mean leaves O(h^3). The jerk is extrapolated no
/// further than the interval it was measured over.
fn feedforward<const N: usize>(s: &Sample<N>, jerk: &(Vector<N>, f64), h: f64) -> Vector<N> {
    s.a_d + jerk.0 * (0.5 * h.min(jerk.1))
}

fn horizon_or_zero(h: f64) -> f64 {
    if h.is_finite() && h > 0.0 {
        h
    } else {
        0.0
    }
}

fn check_inputs<const N: usize>(s: &Sample<N>) -> Result<(), ControlError> {
    match s.first_non_finite() {
        Some((name, value)) => Err(ControlError::NonFiniteInput { name, value }),
        None => Ok(()),
    }
}

/// Port work and `W(0)` carried from the previous sample.
fn carried<const N: usize>(
    prev: Option<&Memory<N>>,
    sensing: ForceSensing,
    s: &Sample<N>,
    e: &Vector<N>,
    w_now: f64,
) -> (f64, f64) {
    match prev {
        None => (0.0, w_now),
        Some(m) => (m.port_work + port_work(sensing, m, s, e), m.w0),
    }
}

/// Work of the external force over the step from `m` to `s`.
fn port_work<const N: usize>(
    sensing: ForceSensing,
    m: &Memory<N>,
    s: &Sample<N>,
    e: &Vector<N>,
) -> f64 {
    sensing.mean(&m.f_ext, &s.f_ext).dot(&(e - m.e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send_sync<T: Send + Sync>() {}

    #[test]
    fn controllers_are_send_and_sync() {
        assert_send_sync::<AnyController<1>>();
        assert_send_sync::<AnyController<7>>();
        assert_send_sync::<TankController<3, PaperOde>>();
        assert_send_sync::<Step<7>>();
    }

    #[test]
    fn a_non_finite_input_is_named() {
        let cfg = ControllerConfig::<2>::default();
        let ok = Sample::new(0.0, &cfg, Vector::zeros(), Vector::zeros());
        assert_eq!(ok.first_non_finite(), None);
        let mut s = ok;
        s.k_d[(1, 0)] = f64::NAN;
        assert_eq!(s.first_non_finite().map(|x| x.0), Some("K_d"));
        let mut s = ok;
        s.v[1] = f64::NEG_INFINITY;
        assert_eq!(s.first_non_finite(), Some(("v", f64::NEG_INFINITY)));
        let mut s = ok;
        s.t = f64::INFINITY;
        assert_eq!(s.first_non_finite(), Some(("time", f64::INFINITY)));
    }
}
