//! The tank controllers: the constant impedance (22) is always realised; the
//! tank pays for the time-varying part through the valve, eqs. (25)-(29) with
//! the sign of (26) corrected (docs/controller.md §1-§6).

use super::delay::{self, InFlight};
use super::interface::{Controller, ControllerKind};
use super::kept::Kept;
use super::law::{Booked, Parts, TankLaw};
use super::plan::Plan;
use super::sampled::{carried, check_inputs, feedforward, planned_step};
use super::step::{ControllerState, Memory, StateError, Step, TankLow, TankMemory, TankReading};
use crate::config::{ConfigError, ControllerConfig, ForceSensing, TankParams};
use crate::error::ControlError;
use crate::finite;
use crate::impedance::{impedance_rhs, ConstantImpedance, InertiaFloor, Newmark};
use crate::model_error::{self, ModelErrorCompensation, Observation};
use crate::reference::{self, Followed};
use crate::robot::{Inverted, RobotDynamics};
use crate::sample::Sample;
use crate::tank::TankFunction;
use crate::Vector;

/// A time-varying impedance controller with an energy tank. How the tank is
/// booked and when the valve opens is its [`TankLaw`]: the exact bookkeeping
/// or the paper's own ODE.
#[derive(Clone, Debug)]
pub struct TankController<const N: usize, L> {
    eval: Evaluator<N, L>,
    kept: Kept<N>,
}

/// What evaluates a step: the configuration, the observer, and the closed
/// valve's factor for the step length last committed.
#[derive(Clone, Debug)]
struct Evaluator<const N: usize, L> {
    imp: ConstantImpedance<N>,
    floor: InertiaFloor<N>,
    robot: Inverted<N>,
    /// The actuator limit per component, N (infinite: none).
    f_max: f64,
    tank: TankParams,
    tank_fn: TankFunction,
    /// The longest step the master may take: the force is planned for it.
    h_max: f64,
    sensing: ForceSensing,
    /// The model-error observer, reserve and recovery (§13).
    model_error: ModelErrorCompensation,
    /// The closed valve's factor for the step length last committed.
    newmark: Option<Newmark<N>>,
    /// Samples by which the plant holds each force late (§16).
    delay: usize,
    law: core::marker::PhantomData<L>,
}

/// The commanded error acceleration for valve `v`: the constant impedance plus
/// the fraction `v` of the tank force `F_w = Lambda_c (e''_open - e''_closed)`.
/// `v = 1` gives `e''_open` bit for bit, i.e. exactly (18).
fn blend<const N: usize>(closed: &Vector<N>, open: &Vector<N>, v: f64) -> Vector<N> {
    closed * (1.0 - v) + open * v
}

/// What the model-error observer needs of the previous sample.
fn observer_before<'a, const N: usize>(
    (m, tank): (&'a Memory<N>, &'a TankMemory<N>),
) -> model_error::Before<'a, N> {
    model_error::Before {
        v: &m.v,
        f_ext: &m.f_ext,
        predicted: tank.predicted,
        memory: &tank.model_error,
    }
}

/// What acts over the next step (§16): the force the plant holds, the tank
/// it is predicted to leave at the next sample, the forces in flight before
/// this step's, and how many of them act before it.
struct Acting<'a, const N: usize> {
    force: Vector<N>,
    predicted: f64,
    in_flight: Option<&'a InFlight<N>>,
    delay: usize,
}

/// The sample as measured, and its error and storage (23).
struct Actual<'a, const N: usize> {
    s: &'a Sample<N>,
    e: Vector<N>,
    e_dot: Vector<N>,
    v_c: f64,
}

/// The error of a robot at `(x, v)` a step `h` after `s`, against the
/// reference extrapolated with its jerk (as the valve's prediction assumes).
fn error_at<const N: usize>(
    s: &Sample<N>,
    jerk: &Vector<N>,
    h: f64,
    x: &Vector<N>,
    v: &Vector<N>,
) -> (Vector<N>, Vector<N>) {
    let (x_d, v_d) = reference::Reference::of(s).continued(jerk, h);
    (x - x_d, v - v_d)
}

/// What step 2 chose: the force, the valve, the tank it predicts for the
/// next sample, and the recovery damping (0 when none was needed).
struct Force<const N: usize> {
    f_tau: Vector<N>,
    valve: f64,
    predicted: f64,
    recovery: f64,
}

impl<const N: usize, L: TankLaw> Evaluator<N, L> {
    /// Step 2's plan: the constant impedance (22) and the desired one (18),
    /// each as the error acceleration it commands, planned for the longest
    /// step `h` the master may take, and the feedforward. Also whether the
    /// inertia floor limited `Lambda_d`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn plan<'a>(
        &self,
        s: &'a Sample<N>,
        robot: &'a RobotDynamics<'a, N>,
        e: Vector<N>,
        e_dot: Vector<N>,
        v_c: f64,
        tank: f64,
        h: f64,
        reference: &Followed<N>,
        observed: &Observation<N>,
    ) -> (Plan<'a, N>, bool) {
        let e_dd_closed = self
            .imp
            .acceleration(&e, &e_dot, &s.f_ext, h, self.newmark.as_ref());
        let rhs = impedance_rhs(&s.d_d, &s.k_d, &e, &e_dot, &s.f_ext);
        let (e_dd_open, inertia_limited) = self.floor.solve(&s.lambda_d, &rhs);
        let a_ff = feedforward(s, &reference.jerk, h);
        let plan = Plan {
            s,
            robot,
            e,
            e_dot,
            v_c,
            tank,
            h,
            jerk: reference.jerk,
            a_ff,
            a_cmd: a_ff - observed.disturbance,
            e_dd_closed,
            e_dd_open,
        };
        (plan, inertia_limited)
    }

    /// Step 2's choice: the valve the law opens for `plan`, keeping what
    /// model error may take (§13); a closed valve that cannot keep it injects
    /// damping that refills the tank. The force (29) through the robot model.
    #[inline(always)]
    fn force(
        &self,
        plan: &Plan<N>,
        booked: &Booked,
        observed: &Observation<N>,
    ) -> Result<Force<N>, ControlError> {
        let (s, e, e_dot, h) = (plan.s, &plan.e, &plan.e_dot, plan.h);
        let kept = observed.kept(h, &self.imp.lambda, e_dot);
        let (valve, predicted) = L::valve(self, plan, booked, kept);
        let e_dd = blend(&plan.e_dd_closed, &plan.e_dd_open, valve);
        let (recovery, e_dd, predicted) = observed
            .recover(kept, valve, predicted, self.tank.t_min + kept, h, |b| {
                let damped = self
                    .imp
                    .acceleration_damped(e, e_dot, &s.f_ext, h, 2.0 * b / h);
                (damped, self.predict(plan, damped))
            })
            .unwrap_or((0.0, e_dd, predicted));
        let f_tau = plan.robot.force(s, &plan.a_cmd, &e_dd);
        if f_tau.iter().any(|f| !f.is_finite()) {
            return Err(ControlError::NonFiniteForce { t: s.t });
        }
        Ok(Force {
            f_tau,
            valve,
            predicted,
            recovery,
        })
    }

    /// Step 3: the step's report, and the memory the next sample books from:
    /// the law's tank, the storage (27), the port's work, the reference and
    /// the model error, all at the sample (`actual`; the plan may be for a
    /// later state, §16), and the forces in flight with the new one.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn record(
        &self,
        plan: &Plan<N>,
        actual: Actual<'_, N>,
        prev: Option<(&Memory<N>, &TankMemory<N>)>,
        reference: Followed<N>,
        booked: Booked,
        observed: Observation<N>,
        force: Force<N>,
        acting: Acting<'_, N>,
        inertia_limited: bool,
    ) -> Result<Step<N>, ControlError> {
        let Actual { s, e, e_dot, v_c } = actual;
        let tank = booked.tank;
        let Force {
            f_tau,
            valve,
            predicted: _,
            recovery,
        } = force;
        let Acting {
            force: acts,
            predicted,
            in_flight,
            delay,
        } = acting;
        let before = prev.map(|(_, t)| t.stored.energy(self.tank_fn));
        let tank_low_started = self.why_low(prev, before, tank, observed.unplanned);
        let stored = L::remember(self, plan, &booked, valve)?;
        let w = v_c + tank; // (27)
        let (port_work, w0) = carried(
            prev.map(|p| p.0),
            self.sensing,
            s,
            &reference.departure.e,
            w,
            booked.port,
        );
        let dt = prev.map_or(0.0, |(m, _)| s.t - m.t);
        let p_tank = match before {
            Some(before) if dt > 0.0 => (before - tank) / dt,
            _ => 0.0,
        };
        Ok(Step {
            memory: Memory {
                t: s.t,
                e,
                e_dot,
                v: s.v,
                f_ext: s.f_ext,
                impedance_energy: v_c,
                port_work,
                w0,
                reference: reference.remember(s),
                tank: Some(TankMemory {
                    stored,
                    predicted,
                    model_error: observed.remember(plan.robot.acceleration(&acts, s)),
                    in_flight: in_flight
                        .map_or_else(|| InFlight::empty().pushed(f_tau), |f| f.pushed(f_tau)),
                }),
            },
            f_tau,
            tank: Some(TankReading {
                // an energy: the books' debt shows in the margin (§16)
                energy: tank.max(0.0),
                books: tank,
                sigma: booked.sigma,
                function: self.tank_fn,
            }),
            valve,
            p_tank,
            recovery,
            model_error_force: observed.force(plan.robot),
            reference_jump: reference.departure.jump,
            tank_low_started,
            inertia_limited,
            reference_jump_started: reference.started,
            repeated_sample: reference.departure.repeated,
            horizon: plan.h,
            delay,
        })
    }

    /// `T` booked (§5) at a later state of the error, `e_a` with the storage
    /// `v_c_a`, from the sample's (`e`, `v_c`, `tank`) under the sample's
    /// held `F_ext`; capped at `T_max` as the books cap it.
    #[inline(always)]
    fn booked_ahead(
        &self,
        s: &Sample<N>,
        e: &Vector<N>,
        v_c: f64,
        tank: f64,
        e_a: &Vector<N>,
        v_c_a: f64,
    ) -> f64 {
        (tank + s.f_ext.dot(&(e_a - e)) - (v_c_a - v_c)).min(self.tank.t_max)
    }

    /// The evaluation at `s` after `memory`, handed to `put` where it is
    /// built (so that [`Controller::evaluate_into`] and
    /// [`Controller::evaluate_kept`] write it in place).
    #[inline(always)]
    fn evaluate_then<R>(
        &self,
        memory: Option<&Memory<N>>,
        s: &Sample<N>,
        horizon: f64,
        put: impl FnOnce(Step<N>) -> R,
    ) -> Result<R, ControlError> {
        check_inputs(s)?;
        // (a memory without a tank, another controller's, counts as none)
        let prev = memory.and_then(|m| Some((m, m.tank.as_ref()?)));
        let e = s.x - s.x_d;
        let e_dot = s.v - s.v_d;
        let v_c = self.imp.energy(&e, &e_dot); // (23)
        let robot = match &s.robot {
            None => RobotDynamics::inverted(&self.robot, self.f_max),
            Some(model) => RobotDynamics::at_sample(model, self.f_max)?,
        };
        let robot = &robot;

        // 1. Book the step that just ended (§5), as if the reference had done
        // what the step assumed: a jump of it is not the controller's
        // spending (§14); and what the step says about the robot model (§13).
        let storage = |e: &Vector<N>, e_dot: &Vector<N>| self.imp.energy(e, e_dot);
        let reference = reference::follow(
            prev.map(|p| p.0.before()),
            s,
            &e,
            &e_dot,
            v_c,
            storage,
            self.tank.t_min,
        )?;
        let booked = L::book(
            self,
            prev,
            s,
            &reference.departure.e,
            reference.departure.storage,
        )?;
        let dt = prev.map_or(0.0, |(m, _)| s.t - m.t);
        let tank_low = booked.tank < self.tank.t_min * (1.0 - 1e-6);
        let observed = self.model_error.observe(
            robot,
            prev.map(observer_before),
            s,
            dt,
            booked.uncapped,
            tank_low,
        );

        // 2. The force for the next step: the valve (26) opened as far as the
        // tank can pay, through the robot model (29), for the state at which
        // it will act (§16).
        let h = planned_step(horizon, self.h_max);
        let in_flight = prev.map(|(_, t)| &t.in_flight);
        let acting = in_flight.map_or(&[][..], |f| f.last(self.delay));
        let predicted_ahead = (!acting.is_empty()).then(|| {
            delay::ahead(
                s,
                robot,
                acting,
                &observed.disturbance,
                &reference.jerk.0,
                h,
            )
        });
        // (by reference: the prediction holds a whole sample)
        let ahead = predicted_ahead
            .as_ref()
            // an absurd horizon predicts nothing: plan at the sample
            .filter(|a| {
                let s = &a.sample;
                finite::all_finite([
                    s.x.as_slice(),
                    s.v.as_slice(),
                    s.x_d.as_slice(),
                    s.v_d.as_slice(),
                    s.a_d.as_slice(),
                ])
            });
        let (at, e_at, e_dot_at, v_c_at, tank_at) = match ahead {
            None => (s, e, e_dot, v_c, booked.tank),
            Some(a) => {
                let (e_a, e_dot_a) = (a.sample.x - a.sample.x_d, a.sample.v - a.sample.v_d);
                let v_c_a = self.imp.energy(&e_a, &e_dot_a);
                let tank_a = self.booked_ahead(s, &e, v_c, booked.tank, &e_a, v_c_a);
                (&a.sample, e_a, e_dot_a, v_c_a, tank_a)
            }
        };
        let (plan, inertia_limited) = self.plan(
            at, robot, e_at, e_dot_at, v_c_at, tank_at, h, &reference, &observed,
        );
        let mut force = self.force(&plan, &booked, &observed)?;
        // a master reading the outputs again before it set new inputs gets
        // the force it read before: that is the one its plant holds
        if reference.departure.repeated {
            if let Some(f) = in_flight.and_then(InFlight::newest) {
                force.f_tau = f;
            }
        }
        // what the plant holds over the next step, and the tank it leaves
        let (acts, predicted_next) = match (ahead, acting.first()) {
            (Some(a), Some(f)) => {
                let (x, v) = a.next;
                let (e1, e_dot1) = error_at(s, &reference.jerk.0, h, &x, &v);
                let v_c1 = self.imp.energy(&e1, &e_dot1);
                (*f, self.booked_ahead(s, &e, v_c, booked.tank, &e1, v_c1))
            }
            _ => (force.f_tau, force.predicted),
        };

        // 3. What the next sample books from.
        Ok(put(self.record(
            &plan,
            Actual { s, e, e_dot, v_c },
            prev,
            reference,
            booked,
            observed,
            force,
            Acting {
                force: acts,
                predicted: predicted_next,
                in_flight,
                delay: acting.len(),
            },
            inertia_limited,
        )?))
    }

    /// The closed valve's factor for a step of `h`, kept (the next step is
    /// likely as long).
    fn keep_factor(&mut self, h: f64) {
        if self.newmark.is_none_or(|n| n.h() != h) {
            self.newmark = self.imp.newmark(h);
        }
    }

    /// Tank energy predicted at the end of the next step for a commanded
    /// error acceleration `e_dd`: the same bookkeeping as
    /// [`Controller::evaluate`] applies afterwards, on the predicted error.
    /// With the robot model exact, the plant follows `x'' = a_ff + e''_cmd`
    /// up to the drift of `mu v`, while the reference accelerates as `a_d +
    /// jerk tau`, so over the step `e''(tau) = e''_cmd + jerk (h/2 - tau) - m
    /// tau`, `m = Lambda^{-1} mu x''`. What this leaves out (the reference's
    /// snap, model errors) is the undershoot bound of docs/controller.md.
    fn predict(&self, p: &Plan<N>, mut e_dd: Vector<N>) -> f64 {
        if p.robot.f_max.is_finite() {
            let commanded = p.robot.unlimited_force(p.s, &p.a_cmd, &e_dd);
            let limited = p.robot.limit(commanded);
            e_dd += p.robot.solve(&(limited - commanded));
        }
        let m = p.robot.drift(&(p.a_ff + e_dd));
        let h = p.h;
        let (h2, h3) = (h * h, h * h * h);
        let de = p.e_dot * h + e_dd * (0.5 * h2) + p.jerk.0 * (h3 / 12.0) - m * (h3 / 6.0);
        let e_dot_next = p.e_dot + e_dd * h - m * (0.5 * h2);
        let dv = self.imp.energy(&(p.e + de), &e_dot_next) - p.v_c;
        p.tank + p.s.f_ext.dot(&de) - dv
    }

    /// The largest valve in [0, 1] that keeps the predicted tank at or above
    /// `need` (0 when even a closed valve cannot), and the prediction for it
    /// (§6).
    pub(crate) fn choose_valve(&self, p: &Plan<N>, need: f64) -> (f64, f64) {
        let at = |v: f64| self.predict(p, blend(&p.e_dd_closed, &p.e_dd_open, v));
        let open = at(1.0);
        if open >= need {
            return (1.0, open);
        }
        // closed when even a closed valve cannot keep T_min, and when the
        // prediction is not a number (an absurd horizon)
        let closed = at(0.0);
        match closed.partial_cmp(&need) {
            Some(core::cmp::Ordering::Less) | None => return (0.0, closed),
            _ => {}
        }
        let (mut lo, mut hi, mut at_lo) = (0.0, 1.0, closed);
        for _ in 0..48 {
            let mid = 0.5 * (lo + hi);
            let t = at(mid);
            if t >= need {
                (lo, at_lo) = (mid, t);
            } else {
                hi = mid;
            }
        }
        (lo, at_lo)
    }

    /// Why `T` (`tank`, booked at `s`) fell below `T_min` here, if it did and
    /// was not below it at the previous sample (where it was `before`).
    #[inline(always)]
    fn why_low(
        &self,
        prev: Option<(&Memory<N>, &TankMemory<N>)>,
        before: Option<f64>,
        tank: f64,
        unplanned: f64,
    ) -> Option<TankLow> {
        let low = |t: f64| t < self.tank.t_min * (1.0 - 1e-6);
        if !low(tank) || before.is_some_and(low) {
            return None;
        }
        Some(match prev {
            None => TankLow::StartsBelow,
            Some((_, t)) if t.predicted.is_nan() => TankLow::PaperGate,
            Some((_, t)) if low(t.predicted) => TankLow::Unavoidable {
                predicted: t.predicted,
            },
            Some(_) => TankLow::Unplanned { taken: -unplanned },
        })
    }
}

impl<const N: usize, L: TankLaw> TankController<N, L> {
    pub fn new(cfg: &ControllerConfig<N>, tank_fn: TankFunction) -> Result<Self, ConfigError> {
        cfg.validate()?;
        let imp = cfg.constant_impedance();
        let floor = InertiaFloor {
            floor: cfg.inertia_floor * imp.min_inertia(),
        };
        let eval = Evaluator {
            imp,
            floor,
            robot: Inverted::new(cfg.robot),
            f_max: cfg.f_max,
            tank: cfg.tank,
            tank_fn,
            // (validated finite and >= 0; a -0 is 0)
            h_max: if cfg.h_max == 0.0 { 0.0 } else { cfg.h_max },
            sensing: cfg.force_sensing,
            model_error: ModelErrorCompensation::new(
                cfg.model_error_gain,
                cfg.overdraw_recovery,
                cfg.force_sensing,
                cfg.tank.t_min,
            )
            .for_delay(cfg.actuation_delay),
            newmark: None,
            delay: cfg.actuation_delay,
            law: core::marker::PhantomData,
        };
        Ok(Self {
            eval,
            kept: Kept::new(),
        })
    }

    /// From now on the plant holds each force `delay` samples late (at most
    /// [`crate::MAX_ACTUATION_DELAY`]; more is that). A master that changes
    /// its call order, or a robot whose cycle changes, says so here.
    pub fn set_actuation_delay(&mut self, delay: usize) {
        let e = &mut self.eval;
        e.delay = delay.min(crate::config::MAX_ACTUATION_DELAY);
        e.model_error = e.model_error.for_delay(e.delay);
    }

    /// The model-error observer's gain in use: `model_error_gain / (1 +
    /// delay)` (§16).
    pub fn model_error_gain(&self) -> f64 {
        self.eval.model_error.gain()
    }

    /// The actuation delay the controller plans for, samples.
    pub fn actuation_delay(&self) -> usize {
        self.eval.delay
    }
}

/// What the tank's law reads of its controller.
impl<const N: usize, L: TankLaw> Parts<N> for Evaluator<N, L> {
    fn tank_params(&self) -> &TankParams {
        &self.tank
    }
    fn tank_function(&self) -> TankFunction {
        self.tank_fn
    }
    fn sensing(&self) -> ForceSensing {
        self.sensing
    }
    fn impedance(&self) -> &ConstantImpedance<N> {
        &self.imp
    }
    fn choose_valve(&self, p: &Plan<N>, need: f64) -> (f64, f64) {
        Evaluator::choose_valve(self, p, need)
    }
}

impl<const N: usize, L: TankLaw> Controller<N> for TankController<N, L> {
    fn kind(&self) -> ControllerKind {
        match self.eval.tank_fn {
            TankFunction::Quadratic => ControllerKind::Quadratic,
            TankFunction::Exponential => ControllerKind::Exponential,
        }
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

    /// Accept an evaluation, and keep the closed valve's factor for its step
    /// length (the next step is likely as long).
    fn commit(&mut self, step: &Step<N>) {
        self.kept.set(Some(step.memory));
        self.eval.keep_factor(step.horizon);
    }

    fn commit_kept(&mut self) -> bool {
        let Some(step) = self.kept.commit_evaluated() else {
            return false;
        };
        self.eval.keep_factor(step.horizon);
        true
    }

    fn state(&self) -> ControllerState<N> {
        self.kept.state()
    }

    fn set_state(&mut self, state: ControllerState<N>) -> Result<(), StateError> {
        StateError::check(&state, L::KEEPER)?;
        self.kept.set(state);
        Ok(())
    }

    fn reset(&mut self) {
        self.kept.set(None);
    }
}
