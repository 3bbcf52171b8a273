//! What the tank controllers do when the robot does not move as their model
//! says (docs/controller.md §13). Not in the paper, which assumes the model
//! (11) exact; with a wrong model the plant takes from the tank more than the
//! valve planned, and the tank can be overdrawn.
//!
//! Three mechanisms, each off while the model is exact:
//! - an **observer**: the robot's mean acceleration over each step, from the
//!   measured velocities, against the one the model expected; the force law
//!   cancels `model_error_gain` of the difference over the next step;
//! - a **reserve**: the valve keeps, above `T_min`, a multiple of the largest
//!   recent overdraw and of what the largest jump of the error seen so far
//!   would cost over one step;
//! - **recovery damping**: when even a closed valve cannot keep that, the
//!   least damping `beta Lambda_c e'` that refills the tank in one step.
//!
//! The controller calls [`ModelErrorCompensation::observe`] once per sample,
//! after booking the tank, and asks the resulting [`Observation`] what to
//! keep, whether to damp, and what to remember.

use crate::config::ForceSensing;
use crate::robot::RobotDynamics;
use crate::sample::Sample;
use crate::structured::Structured;
use crate::tuning::{JUMP_FACTOR, RECOVERY_B_MAX, RESERVE_FACTOR, RESERVE_MEMORY};
use crate::Vector;
// the reserve's decay: std's exp with the `std` feature (as before the
// crate split), libm's without
use nalgebra::ComplexField;

/// A model error (as a force, relative to `1 + |Lambda x''|`) or an overdraw
/// (relative to `T_min`) below this is rounding and the neglected
/// higher-order terms of an exact model.
const NOISE: f64 = 1e-6;

/// The observer, the reserve and the recovery damping, configured.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ModelErrorCompensation {
    /// `model_error_gain`: the rate at which the estimate follows each
    /// step's measurement (0: the model is trusted).
    base_gain: f64,
    /// The rate used: `base_gain / (1 + d)` with an actuation delay of `d`
    /// samples (§16).
    gain: f64,
    /// `overdraw_recovery`: the reserve and the recovery damping.
    recovery: bool,
    sensing: ForceSensing,
    t_min: f64,
}

/// What the compensation remembers between samples.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct ModelErrorMemory<const N: usize> {
    /// The robot's acceleration at the sample that the model expects under
    /// the held force.
    accel: Vector<N>,
    /// The model error cancelled over the step from the sample (`x''` units).
    disturbance: Vector<N>,
    /// [`Observation::error_energy`] at the sample.
    error_energy: f64,
    /// `T` is below `T_min` because the plant took more than planned: the
    /// tank is recovering with injected damping.
    recovering: bool,
    /// Energy the valve keeps above `T_min` for what the plant may take
    /// beyond the prediction over the next step, J.
    reserve: f64,
    /// The model error measured over the step that ended at the sample
    /// (`x''` units, zero while the model was exact), and the largest change
    /// of it from one step to the next seen so far.
    measured: Vector<N>,
    jump: f64,
}

/// What the observer needs of the previous sample.
#[derive(Clone, Copy)]
pub(crate) struct Before<'a, const N: usize> {
    /// The robot's velocity and the sensed external force there.
    pub v: &'a Vector<N>,
    pub f_ext: &'a Vector<N>,
    /// `T` the valve predicted for this sample (NaN: not predicted).
    pub predicted: f64,
    pub memory: &'a ModelErrorMemory<N>,
}

/// What the step that ended at a sample says about the robot model.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Observation<const N: usize> {
    /// The model error measured over the step (`x''` units), `None` while the
    /// model was exact to [`NOISE`] of the force.
    pub measured: Option<Vector<N>>,
    /// The estimate the force law cancels over the next step.
    pub disturbance: Vector<N>,
    /// Tank energy the plant gave (> 0) or took (< 0) beyond the valve's
    /// prediction over the step, J.
    pub unplanned: f64,
    /// `unplanned` summed since the start, J.
    pub error_energy: f64,
    /// The reserve for the next step, before the jump's share, J.
    pub reserve: f64,
    /// The largest change of the measured error from one step to the next.
    pub jump: f64,
    /// The tank is below `T_min` though the last step planned to keep it.
    pub recovering: bool,
    /// The recovery mechanisms are on.
    enabled: bool,
}

impl<const N: usize> ModelErrorMemory<N> {
    /// [`Observation::error_energy`] at the sample, J.
    pub fn error_energy(&self) -> f64 {
        self.error_energy
    }
}

impl ModelErrorCompensation {
    pub fn new(gain: f64, recovery: bool, sensing: ForceSensing, t_min: f64) -> Self {
        Self {
            base_gain: gain,
            gain,
            recovery,
            sensing,
            t_min,
        }
    }

    /// For a plant that holds each force `delay` samples late: the estimate
    /// then reaches the force `delay` steps after it was measured, and a
    /// loop through a wrong model with that delay is stable only at a lower
    /// gain. `gain / (1 + delay)` keeps the frozen-model Panda stable at
    /// delays up to 3 samples, where 0.5 diverges at 2 (docs/controller.md
    /// §16). The gain actually used is [`Self::gain`].
    pub fn for_delay(self, delay: usize) -> Self {
        Self {
            gain: self.base_gain / (1.0 + delay as f64),
            ..self
        }
    }

    /// The rate at which the estimate follows each measurement.
    pub fn gain(&self) -> f64 {
        self.gain
    }

    /// At sample `s`, `dt` after the previous one (`prev`, with the valve's
    /// prediction `predicted` of `T`): the step's model error, the estimate
    /// to cancel next, and what the plant took beyond the prediction, given
    /// the tank as booked (`uncapped`, before a full tank's cap) and whether
    /// it is below `T_min` (`tank_low`).
    #[inline(always)]
    pub fn observe<const N: usize>(
        &self,
        robot: &RobotDynamics<'_, N>,
        prev: Option<Before<'_, N>>,
        s: &Sample<N>,
        dt: f64,
        uncapped: f64,
        tank_low: bool,
    ) -> Observation<N> {
        let mine = prev.map(|b| b.memory);
        let measured = prev.and_then(|b| self.measure(robot, *b.v, *b.f_ext, b.memory, s, dt));
        // the estimate follows the measurement at the rate `gain`: with a
        // plant ρ times lighter than the model the estimate converges by
        // 1 - gain ρ per step, without alternating for gain ρ < 1
        let disturbance = match (mine, measured) {
            (_, _) if self.gain == 0.0 => Vector::<N>::zeros(),
            (Some(me), Some(d)) => me.disturbance + (d - me.disturbance) * self.gain,
            (Some(me), None) => me.disturbance * (1.0 - self.gain),
            (None, _) => Vector::<N>::zeros(),
        };
        let unplanned = match prev {
            Some(b) if b.predicted.is_finite() && dt > 0.0 => uncapped - b.predicted,
            _ => 0.0,
        };
        let jump = match (mine, measured) {
            (Some(me), Some(d)) => me.jump.max((d - me.measured).norm()),
            (Some(me), None) => me.jump,
            (None, _) => 0.0,
        };
        Observation {
            measured,
            disturbance,
            unplanned,
            error_energy: mine.map_or(0.0, |me| me.error_energy) + unplanned,
            reserve: self.reserve(mine, unplanned, dt),
            jump,
            // below T_min though the last step planned to stay above it: the
            // plant overdrew the tank (a tank that starts low is not
            // recovering)
            recovering: tank_low
                && prev.is_some_and(|b| b.memory.recovering || b.predicted >= self.t_min),
            enabled: self.recovery,
        }
    }

    /// The model error measured over the step of `dt` that ended at `s`,
    /// from the robot's velocity `v` and the force `f_ext` at its start: the
    /// robot's mean acceleration (from the measured velocities) less the one
    /// the model expected. `None` while it is within [`NOISE`] of the force.
    #[inline(always)]
    fn measure<const N: usize>(
        &self,
        robot: &RobotDynamics<'_, N>,
        v: Vector<N>,
        f_ext: Vector<N>,
        me: &ModelErrorMemory<N>,
        s: &Sample<N>,
        dt: f64,
    ) -> Option<Vector<N>> {
        if dt <= 0.0 {
            return None;
        }
        // the model's x'' drifts at Lambda^{-1} mu x'' as the velocity changes
        let mut expected = me.accel - robot.drift(&me.accel) * (0.5 * dt);
        if self.sensing == ForceSensing::Continuous {
            // the force changed within the step: that is not model error
            expected += robot.solve(&((s.f_ext - f_ext) * 0.5));
        }
        let error = (s.v - v) / dt - expected;
        let force = robot.lambda(&error);
        // the scale is at least 1: a force within NOISE of 0 is rounding
        // whatever it is, and the model's force need not be computed (as
        // with an exact model, at every step)
        let size = force.amax();
        if size.is_nan() || size <= NOISE {
            return None;
        }
        let scale = 1.0 + robot.lambda(&me.accel).amax();
        (size > NOISE * scale && force.iter().all(|f| f.is_finite())).then_some(error)
    }

    /// What the valve keeps above `T_min` for the next step: the largest
    /// overdraw of the recent steps (`unplanned < 0`), decaying with a time
    /// constant of [`RESERVE_MEMORY`] s. Zero while the plant takes no more
    /// than [`NOISE`] `T_min` beyond the prediction, as with an exact model.
    #[inline(always)]
    fn reserve<const N: usize>(
        &self,
        prev: Option<&ModelErrorMemory<N>>,
        unplanned: f64,
        dt: f64,
    ) -> f64 {
        if !self.recovery {
            return 0.0;
        }
        let kept = match prev {
            Some(me) if me.reserve > 0.0 => me.reserve * (-dt / RESERVE_MEMORY).exp(),
            _ => 0.0,
        };
        let overdraw = -unplanned;
        if overdraw > NOISE * self.t_min {
            kept.max(RESERVE_FACTOR * overdraw)
        } else {
            kept
        }
    }
}

impl<const N: usize> Observation<N> {
    /// The energy to keep above `T_min` over a step of `h` from an error rate
    /// `e_dot`, with the constant inertia `lambda_c`: the reserve, or, once
    /// the model error has been seen to jump, a multiple of what such a jump
    /// costs before it can be measured, `h e'^T Lambda_c jump`.
    #[inline(always)]
    pub fn kept(&self, h: f64, lambda_c: &Structured<N>, e_dot: &Vector<N>) -> f64 {
        if self.jump > 0.0 && self.enabled {
            self.reserve
                .max(JUMP_FACTOR * h * lambda_c.mul(e_dot).norm() * self.jump)
        } else {
            self.reserve
        }
    }

    /// Damping to inject when a closed valve (`valve == 0`) cannot keep
    /// `need` (its prediction is `predicted`): the tank was overdrawn, or the
    /// model is measured wrong and the reserve for it (`kept`) is short. Only
    /// where the valve predicts (not the paper's ODE, whose gates stay the
    /// paper's; not an absurd horizon `h`). `at(b)` is the commanded error
    /// acceleration and the predicted `T` with the damping `b = beta h / 2`.
    /// Returns the least `b` (at most [`RECOVERY_B_MAX`]) that keeps `need`,
    /// with its acceleration and prediction; `None` when none is injected.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn recover(
        &self,
        kept: f64,
        valve: f64,
        predicted: f64,
        need: f64,
        h: f64,
        at: impl Fn(f64) -> (Vector<N>, f64),
    ) -> Option<(f64, Vector<N>, f64)> {
        let applies = self.enabled
            && (self.recovering || kept > 0.0)
            && valve == 0.0
            && predicted < need
            && h > 0.0;
        if !applies {
            return None;
        }
        let (e_dd, t) = at(RECOVERY_B_MAX);
        if t < need || t.is_nan() {
            return Some((RECOVERY_B_MAX, e_dd, t));
        }
        let (mut lo, mut hi, mut best) = (0.0, RECOVERY_B_MAX, (e_dd, t));
        for _ in 0..30 {
            let mid = 0.5 * (lo + hi);
            let (e_dd, t) = at(mid);
            if t >= need {
                (hi, best) = (mid, (e_dd, t));
            } else {
                lo = mid;
            }
        }
        Some((hi, best.0, best.1))
    }

    /// What the next sample observes from: this observation, and the
    /// acceleration `accel` the model expects under the force now held.
    #[inline(always)]
    pub fn remember(&self, accel: Vector<N>) -> ModelErrorMemory<N> {
        ModelErrorMemory {
            accel,
            disturbance: self.disturbance,
            error_energy: self.error_energy,
            recovering: self.recovering,
            reserve: self.reserve,
            measured: self.measured.unwrap_or_else(Vector::<N>::zeros),
            jump: self.jump,
        }
    }

    /// The measured model error as a force, `Lambda (x''_measured -
    /// x''_model)`, N (zero while the model is exact).
    pub fn force(&self, robot: &RobotDynamics<'_, N>) -> Vector<N> {
        self.measured
            .map_or(Vector::<N>::zeros(), |d| robot.lambda(&d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::RobotModel;
    use crate::robot::Inverted;
    use crate::Matrix;
    extern crate std;
    use std::boxed::Box;

    type V = Vector<1>;
    const T_MIN: f64 = 0.1;
    const DT: f64 = 1e-3;

    /// A 2 kg mass (leaked: a test's model lives as long as the test).
    fn robot() -> RobotDynamics<'static, 1> {
        let model = Inverted::new(RobotModel {
            lambda: Matrix::<1>::new(2.0),
            mu: Matrix::<1>::new(0.0),
        });
        RobotDynamics::inverted(Box::leak(Box::new(model)), f64::INFINITY)
    }

    fn compensation(gain: f64) -> ModelErrorCompensation {
        ModelErrorCompensation::new(gain, true, ForceSensing::Held, T_MIN)
    }

    /// The previous sample: the robot at rest, the model expecting `accel`,
    /// the valve having predicted `predicted` J.
    fn previous(
        accel: f64,
        predicted: f64,
        me: Option<ModelErrorMemory<1>>,
    ) -> (ModelErrorMemory<1>, f64) {
        let zero = V::zeros();
        let me = me.unwrap_or(ModelErrorMemory {
            accel: V::new(accel),
            disturbance: zero,
            error_energy: 0.0,
            recovering: false,
            reserve: 0.0,
            measured: zero,
            jump: 0.0,
        });
        (me, predicted)
    }

    const ZERO: V = V::new(0.0);

    fn before(prev: &(ModelErrorMemory<1>, f64)) -> Before<'_, 1> {
        Before {
            v: &ZERO,
            f_ext: &ZERO,
            predicted: prev.1,
            memory: &prev.0,
        }
    }

    /// The sample `DT` later with the robot at velocity `v`.
    fn sample(v: f64) -> Sample<1> {
        let cfg = crate::ControllerConfig::<1>::default();
        Sample::new(DT, &cfg, V::zeros(), V::new(v))
    }

    fn observe(
        c: &ModelErrorCompensation,
        prev: &(ModelErrorMemory<1>, f64),
        v: f64,
        uncapped: f64,
    ) -> Observation<1> {
        c.observe(
            &robot(),
            Some(before(prev)),
            &sample(v),
            DT,
            uncapped,
            uncapped < T_MIN,
        )
    }

    #[test]
    fn an_exact_model_measures_nothing_and_keeps_nothing() {
        // expected 1 m/s^2, and the robot reached 1 mm/s in 1 ms
        let prev = previous(1.0, 1.0, None);
        let o = observe(&compensation(0.5), &prev, 1e-3, 1.0);
        assert_eq!(o.measured, None);
        assert_eq!(o.disturbance, V::zeros());
        assert_eq!((o.unplanned, o.reserve, o.jump), (0.0, 0.0, 0.0));
        assert!(!o.recovering);
        assert_eq!(
            o.kept(DT, &Structured::new(Matrix::<1>::new(10.0)), &V::new(1.0)),
            0.0
        );
        assert_eq!(o.force(&robot()), V::zeros());
    }

    #[test]
    fn a_lighter_robot_is_measured_and_half_of_it_cancelled() {
        // the robot accelerated at 3 m/s^2 where the model expected 1
        let prev = previous(1.0, 1.0, None);
        let o = observe(&compensation(0.5), &prev, 3e-3, 1.0);
        let d = o.measured.unwrap()[0];
        assert!((d - 2.0).abs() < 1e-9, "{d}");
        assert!((o.disturbance[0] - 1.0).abs() < 1e-9, "{o:?}");
        // as a force: Lambda = 2 kg times 2 m/s^2
        assert!((o.force(&robot())[0] - 4.0).abs() < 1e-9);
        // a gain of 0 trusts the model: measured, reported, not cancelled
        let trusted = observe(&compensation(0.0), &prev, 3e-3, 1.0);
        assert!(trusted.measured.is_some());
        assert_eq!(trusted.disturbance, V::zeros());
    }

    #[test]
    fn an_overdraw_is_kept_in_reserve_and_forgotten_slowly() {
        // the valve predicted 0.5 J and the plant left 0.4 J: 0.1 J overdrawn
        let prev = previous(0.0, 0.5, None);
        let o = observe(&compensation(0.5), &prev, 0.0, 0.4);
        assert!((o.unplanned + 0.1).abs() < 1e-15);
        assert!((o.error_energy + 0.1).abs() < 1e-15);
        assert!((o.reserve - RESERVE_FACTOR * 0.1).abs() < 1e-15, "{o:?}");
        // one second later with nothing unplanned, the reserve has decayed by
        // exp(-1 / RESERVE_MEMORY)
        let later = previous(0.0, 0.4, Some(o.remember(V::zeros())));
        let c = compensation(0.5);
        let o2 = c.observe(
            &robot(),
            Some(before(&later)),
            &Sample {
                t: 1.0,
                ..sample(0.0)
            },
            1.0,
            0.4,
            false,
        );
        let expected = 0.15 * (-1.0f64 / RESERVE_MEMORY).exp();
        assert!((o2.reserve - expected).abs() < 1e-15, "{o2:?}");
        // without recovery there is no reserve
        let off = ModelErrorCompensation::new(0.5, false, ForceSensing::Held, T_MIN);
        assert_eq!(observe(&off, &prev, 0.0, 0.4).reserve, 0.0);
    }

    #[test]
    fn a_tank_below_t_min_after_a_plan_to_keep_it_is_recovering() {
        // planned to stay at 0.2 J, ended at 0.05 J: overdrawn by the plant
        let planned = previous(0.0, 0.2, None);
        assert!(observe(&compensation(0.5), &planned, 0.0, 0.05).recovering);
        // planned to end below T_min (an actuator limit binds): not recovering
        let unavoidable = previous(0.0, 0.05, None);
        assert!(!observe(&compensation(0.5), &unavoidable, 0.0, 0.05).recovering);
    }

    #[test]
    fn recovery_injects_the_least_damping_that_refills_the_tank() {
        let prev = previous(0.0, 0.2, None);
        let o = observe(&compensation(0.5), &prev, 0.0, 0.05);
        // a tank that refills linearly with the damping: 0.05 + b J
        let at = |b: f64| (V::new(-b), 0.05 + b);
        let (b, e_dd, t) = o.recover(0.0, 0.0, 0.05, T_MIN, DT, at).unwrap();
        assert!((b - 0.05).abs() < 1e-9 && t >= T_MIN, "{b} {t}");
        assert_eq!(e_dd[0], -b);
        // more than one step can refill: the most one step may inject
        let weak = |b: f64| (V::new(-b), 0.05 + 0.01 * b);
        let (b, _, _) = o.recover(0.0, 0.0, 0.05, T_MIN, DT, weak).unwrap();
        assert_eq!(b, RECOVERY_B_MAX);
        // an open valve, a tank predicted to keep T_min, or no horizon: none
        assert!(o.recover(0.0, 0.5, 0.05, T_MIN, DT, at).is_none());
        assert!(o.recover(0.0, 0.0, T_MIN, T_MIN, DT, at).is_none());
        assert!(o.recover(0.0, 0.0, 0.05, T_MIN, 0.0, at).is_none());
    }

    #[test]
    fn a_jumping_model_error_raises_what_the_valve_keeps() {
        // a first step measures 2 m/s^2 of error, the next 0: the jump is 2
        let prev = previous(1.0, 1.0, None);
        let c = compensation(0.5);
        let o = observe(&c, &prev, 3e-3, 1.0);
        let next = previous(0.0, 1.0, Some(o.remember(V::new(1.0))));
        let o2 = observe(&c, &next, 1e-3, 1.0);
        assert_eq!(o2.measured, None);
        assert!((o2.jump - 2.0).abs() < 1e-9, "{o2:?}");
        // 3 h |Lambda_c e'| jump at e' = 1 m/s, Lambda_c = 10 kg
        let kept = o2.kept(DT, &Structured::new(Matrix::<1>::new(10.0)), &V::new(1.0));
        assert!(
            (kept - JUMP_FACTOR * DT * 10.0 * 2.0).abs() < 1e-9,
            "{kept}"
        );
    }
}
