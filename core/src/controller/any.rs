//! Any of the three controllers, chosen at run time ([`build_controller`]):
//! an enum over them, no heap.

use super::conventional::Conventional;
use super::interface::{Controller, ControllerKind};
use super::law::{ExactUpdate, PaperUpdate};
use super::step::{ControllerState, StateError, Step};
use super::with_tank::TankController;
use crate::config::{ConfigError, ControllerConfig};
use crate::error::ControlError;
use crate::sample::Sample;
use crate::tank::TankUpdate;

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
    Exact(TankController<N, ExactUpdate>),
    /// A tank controller with the paper's ODE update.
    Paper(TankController<N, PaperUpdate>),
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
    /// See [`Controller::evaluate_into`].
    pub fn evaluate_into(
        &self,
        s: &Sample<N>,
        horizon: f64,
        out: &mut Option<Step<N>>,
    ) -> Result<(), ControlError> {
        each!(self, c => c.evaluate_into(s, horizon, out))
    }
    /// See [`Controller::evaluate_kept`].
    pub fn evaluate_kept(&mut self, s: &Sample<N>, horizon: f64) -> Result<&Step<N>, ControlError> {
        each!(self, c => c.evaluate_kept(s, horizon))
    }
    /// See [`Controller::commit`].
    pub fn commit(&mut self, step: &Step<N>) {
        each!(self, c => c.commit(step))
    }
    /// See [`Controller::commit_kept`].
    pub fn commit_kept(&mut self) -> bool {
        each!(self, c => c.commit_kept())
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
    fn evaluate_into(
        &self,
        s: &Sample<N>,
        horizon: f64,
        out: &mut Option<Step<N>>,
    ) -> Result<(), ControlError> {
        AnyController::evaluate_into(self, s, horizon, out)
    }
    fn evaluate_kept(&mut self, s: &Sample<N>, horizon: f64) -> Result<&Step<N>, ControlError> {
        AnyController::evaluate_kept(self, s, horizon)
    }
    fn commit(&mut self, step: &Step<N>) {
        AnyController::commit(self, step)
    }
    fn commit_kept(&mut self) -> bool {
        AnyController::commit_kept(self)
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

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send_sync<T: Send + Sync>() {}

    #[test]
    fn controllers_are_send_and_sync() {
        assert_send_sync::<AnyController<1>>();
        assert_send_sync::<AnyController<7>>();
        assert_send_sync::<TankController<3, PaperUpdate>>();
        assert_send_sync::<Step<7>>();
    }
}
