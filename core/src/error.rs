//! Why a controller cannot give a force for a sample: the errors of
//! [`Controller::evaluate`](crate::Controller::evaluate), by what the user
//! gave (an input, a robot model) or what the tank could not do.

use crate::numbers::Human;
use crate::tuning::MODEL_SYMMETRY_TOLERANCE;
use core::fmt;

/// Why a robot model given with a sample ([`Sample::robot`](crate::Sample::robot)) is refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelProblem {
    /// `Lambda` is asymmetric by `asymmetry` (the largest `|Lambda -
    /// Lambda^T|`, relative to the largest `|Lambda|`), beyond
    /// [`MODEL_SYMMETRY_TOLERANCE`](crate::tuning::MODEL_SYMMETRY_TOLERANCE).
    Asymmetric { asymmetry: f64 },
    /// `Lambda` is not positive definite: its smallest eigenvalue.
    NotPositiveDefinite { smallest_eigenvalue: f64 },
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
    /// The robot model given with the sample ([`Sample::robot`](crate::Sample::robot)) cannot be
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
    /// storage `storage` (J); beyond [`BOOKING_RANGE`](crate::tuning::BOOKING_RANGE)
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
