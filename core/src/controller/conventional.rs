//! The desired impedance (18) applied directly, no tank: the unprotected
//! baseline.

use super::interface::{Controller, ControllerKind};
use super::kept::Kept;
use super::sampled::{carried, check_inputs, feedforward, planned_step};
use super::step::{ControllerState, Keeper, Memory, StateError, Step};
use crate::config::{ConfigError, ControllerConfig, ForceSensing};
use crate::error::ControlError;
use crate::impedance::{impedance_rhs, solve_unprotected};
use crate::reference;
use crate::robot::{Inverted, RobotDynamics};
use crate::sample::Sample;
use crate::Vector;

/// The desired impedance (18) applied directly, no tank.
#[derive(Clone, Debug)]
pub struct Conventional<const N: usize> {
    eval: Evaluator<N>,
    kept: Kept<N>,
}

/// What evaluates a step: the configuration.
#[derive(Clone, Debug)]
struct Evaluator<const N: usize> {
    robot: Inverted<N>,
    f_max: f64,
    sensing: ForceSensing,
    /// The energy scale of a reference discontinuity (§14).
    t_min: f64,
}

impl<const N: usize> Conventional<N> {
    pub fn new(cfg: &ControllerConfig<N>) -> Result<Self, ConfigError> {
        cfg.validate()?;
        Ok(Self {
            eval: Evaluator {
                robot: Inverted::new(cfg.robot),
                f_max: cfg.f_max,
                sensing: cfg.force_sensing,
                t_min: cfg.tank.t_min,
            },
            kept: Kept::new(),
        })
    }
}

impl<const N: usize> Evaluator<N> {
    /// The evaluation at `s` after `prev`, handed to `put` where it is built
    /// (so that [`Controller::evaluate_into`] and
    /// [`Controller::evaluate_kept`] write it in place).
    #[inline(always)]
    fn evaluate_then<R>(
        &self,
        prev: Option<&Memory<N>>,
        s: &Sample<N>,
        horizon: f64,
        put: impl FnOnce(Step<N>) -> R,
    ) -> Result<R, ControlError> {
        check_inputs(s)?;
        let e = s.x - s.x_d;
        let e_dot = s.v - s.v_d;
        // (19)
        let storage = |e: &Vector<N>, e_dot: &Vector<N>| {
            0.5 * e_dot.dot(&(s.lambda_d * e_dot)) + 0.5 * e.dot(&(s.k_d * e))
        };
        let w = storage(&e, &e_dot);
        let reference = reference::follow(
            prev.map(Memory::before),
            s,
            &e,
            &e_dot,
            w,
            storage,
            self.t_min,
        )?;
        // (18) solved for e'', Lambda_d(t) used as given.
        let e_dd = solve_unprotected(
            &s.lambda_d,
            &impedance_rhs(&s.d_d, &s.k_d, &e, &e_dot, &s.f_ext),
        );
        let h = planned_step(horizon, 0.0);
        let a_ff = feedforward(s, &reference.jerk, h);
        let f_tau = match &s.robot {
            None => RobotDynamics::inverted(&self.robot, self.f_max).force(s, &a_ff, &e_dd),
            Some(model) => RobotDynamics::at_sample(model, self.f_max)?.force(s, &a_ff, &e_dd),
        };
        if f_tau.iter().any(|f| !f.is_finite()) {
            return Err(ControlError::NonFiniteForce { t: s.t });
        }
        let (port_work, w0) = carried(prev, self.sensing, s, &reference.departure.e, w, None);
        Ok(put(Step {
            memory: Memory {
                t: s.t,
                e,
                e_dot,
                v: s.v,
                f_ext: s.f_ext,
                impedance_energy: w,
                port_work,
                w0,
                reference: reference.remember(s),
                tank: None,
            },
            f_tau,
            tank: None,
            valve: 1.0,
            p_tank: 0.0,
            recovery: 0.0,
            model_error_force: Vector::<N>::zeros(),
            reference_jump: reference.departure.jump,
            tank_low_started: None,
            inertia_limited: false,
            reference_jump_started: reference.started,
            repeated_sample: reference.departure.repeated,
            horizon: h,
            delay: 0,
        }))
    }
}

impl<const N: usize> Controller<N> for Conventional<N> {
    fn kind(&self) -> ControllerKind {
        ControllerKind::Conventional
    }

    fn evaluate(&self, s: &Sample<N>, horizon: f64) -> Result<Step<N>, ControlError> {
        self.eval
            .evaluate_then(self.kept.memory(), s, horizon, |step| step)
    }

    fn evaluate_into(
        &self,
        s: &Sample<N>,
        horizon: f64,
        out: &mut Option<Step<N>>,
    ) -> Result<(), ControlError> {
        self.eval
            .evaluate_then(self.kept.memory(), s, horizon, |step| *out = Some(step))
    }

    fn evaluate_kept(&mut self, s: &Sample<N>, horizon: f64) -> Result<&Step<N>, ControlError> {
        let (memory, slot) = self.kept.memory_and_slot();
        self.eval
            .evaluate_then(memory, s, horizon, |step| slot.put(step))
    }

    fn commit(&mut self, step: &Step<N>) {
        self.kept.set(Some(step.memory));
    }

    fn commit_kept(&mut self) -> bool {
        self.kept.commit_evaluated().is_some()
    }

    fn state(&self) -> ControllerState<N> {
        self.kept.state()
    }

    fn set_state(&mut self, state: ControllerState<N>) -> Result<(), StateError> {
        StateError::check(&state, Keeper::Conventional)?;
        self.kept.set(state);
        Ok(())
    }

    fn reset(&mut self) {
        self.kept.set(None);
    }
}
