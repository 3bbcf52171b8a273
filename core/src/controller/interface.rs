//! Which controller, and the one interface the three share: a pure
//! [`Controller::evaluate`] (the force and every output for the inputs at
//! t_k) and [`Controller::commit`] (the force is now held over the next
//! step). A caller may evaluate many times for the same t_k; only a commit
//! changes the controller.

use super::step::{ControllerState, StateError, Step};
use crate::choice::Choice;
use crate::error::ControlError;
use crate::sample::Sample;
use crate::tank::TankFunction;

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

/// One interface for the three controllers. `Send` and `Sync`: a controller
/// holds no interior mutability, and an evaluation is a pure function of it
/// and the sample.
pub trait Controller<const N: usize>: Send + Sync {
    fn kind(&self) -> ControllerKind;

    /// Outputs at the sample `s`, given that the force computed now will be held
    /// for about `horizon` seconds (the tank plans its spending over it).
    /// Pure: calling it twice gives the same answer.
    fn evaluate(&self, s: &Sample<N>, horizon: f64) -> Result<Step<N>, ControlError>;

    /// [`Controller::evaluate`], written into `out` where the caller keeps
    /// the step it will commit (a co-simulation wrapper's pending step, a
    /// control loop's own slot): the step (0.4 kB at N = 1, 1.2 kB at N = 7)
    /// is built there, not returned and then moved. On an error `out` is
    /// left as it was.
    fn evaluate_into(
        &self,
        s: &Sample<N>,
        horizon: f64,
        out: &mut Option<Step<N>>,
    ) -> Result<(), ControlError> {
        *out = Some(self.evaluate(s, horizon)?);
        Ok(())
    }

    /// [`Controller::evaluate`] into the controller's own slot, for a loop
    /// that commits what it evaluates (a robot's cycle): the same step, bit
    /// for bit, built where [`Controller::commit_kept`] makes its memory the
    /// controller's without a copy. The memory is not changed: evaluating
    /// again replaces the step, and after an error none is kept.
    fn evaluate_kept(&mut self, s: &Sample<N>, horizon: f64) -> Result<&Step<N>, ControlError>;

    /// Commit the step [`Controller::evaluate_kept`] returned, as
    /// [`Controller::commit`] would, without copying it. `false`, and
    /// nothing changes, when no step was kept since the last commit,
    /// restore or reset.
    fn commit_kept(&mut self) -> bool;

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
