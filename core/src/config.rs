//! Controller parameters and their validation. Parameter names in messages are
//! the names users see (`T_min`, `K_c`, ...).

use crate::impedance::{min_eigenvalue, ConstantImpedance};
use crate::message;
use crate::numbers::{Human, Message};
use crate::{Matrix, TankUpdate};
use core::fmt;
use nalgebra::Cholesky;

/// A parameter that is not what the controller needs, and why.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConfigError {
    /// The parameter, as users name it (`K_c`, `T_min`, `F_max`, ...).
    pub name: &'static str,
    /// What is wrong with it ("must be > 0 J, got -1").
    pub reason: Message,
}

impl ConfigError {
    /// `name` is wrong because of `reason` ([`message!`](crate::message)).
    pub fn new(name: &'static str, reason: Message) -> Self {
        Self { name, reason }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.name, self.reason)
    }
}

impl core::error::Error for ConfigError {}

/// The robot model the controller compensates with (eq. 29): `Lambda`, `mu`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotModel<const N: usize> {
    pub lambda: Matrix<N>,
    pub mu: Matrix<N>,
}

/// Tank bounds and initial energy, in J.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TankParams {
    /// `T_max` (the upper bound of eq. 8).
    pub t_max: f64,
    /// `T_min` (the lower bound of eq. 26).
    pub t_min: f64,
    /// `T_0`, the initial energy.
    pub t_0: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerConfig<const N: usize> {
    pub lambda_c: Matrix<N>,
    pub d_c: Matrix<N>,
    pub k_c: Matrix<N>,
    pub robot: RobotModel<N>,
    pub tank: TankParams,
    pub update: TankUpdate,
    /// Actuator limit, applied per component: `|F_tau_i| <= F_max`.
    pub f_max: f64,
    /// Smallest realised desired inertia as a fraction of the smallest
    /// eigenvalue of `Lambda_c` (tank controllers only; see docs/controller.md).
    pub inertia_floor: f64,
    /// Longest communication step the master will take, s (tank controllers
    /// only). The tank plans each step for `max(previous step, h_max)`; 0
    /// plans for the previous step, which is exact only for constant steps.
    pub h_max: f64,
    /// Fraction of the measured model error the tank controllers cancel, in
    /// [0, 1] (docs/controller.md, "Model error"). 0: the robot model is
    /// trusted as in the paper.
    pub model_error_gain: f64,
    /// Inject damping when the plant overdrew the tank below `T_min`
    /// (docs/controller.md, "Model error"). Off: the valve only closes.
    pub overdraw_recovery: bool,

    /// Whether `F_ext` is held by the plant over each step or a contact force
    /// that changes within it (docs/controller.md, "Model error").
    pub force_sensing: ForceSensing,
    /// Samples by which the plant holds each force late: the force computed
    /// at `t_k` acts over `[t_k+d, t_k+d+1)` (a Jacobi master: 1; a robot's
    /// cycle: its delay). The tank controllers plan for the state at which
    /// their force will act and book the force that did act
    /// (docs/controller.md §16). At most [`MAX_ACTUATION_DELAY`].
    pub actuation_delay: usize,
}

/// The longest actuation delay a controller compensates, in samples: a
/// Jacobi master's one and a robot's cycle of up to 3.
pub const MAX_ACTUATION_DELAY: usize = 4;

/// What the measured external force is over a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum ForceSensing {
    /// Sampled and held by the plant over the step, as in the paper's
    /// experiment: its work is exactly `F_ext,k . de`.
    #[default]
    Held,
    /// A contact force a sensor samples while it changes (a wall): its work
    /// is booked by the trapezoid `(F_ext,k + F_ext,k+1)/2 . de`, exact for a
    /// linear spring, and its change is not mistaken for model error.
    Continuous,
}

impl crate::choice::Choice for ForceSensing {
    const SET_NAME: &'static str = "ForceSensing";
    const SET_DESCRIPTION: &'static str = "What the measured external force does within a step";
    const CHOICES: &'static [Self] = &[ForceSensing::Held, ForceSensing::Continuous];

    fn name(self) -> &'static str {
        match self {
            ForceSensing::Held => "held",
            ForceSensing::Continuous => "continuous",
        }
    }

    fn description(self) -> &'static str {
        match self {
            ForceSensing::Held => "F_ext is held by the plant over each step (the paper's experiment)",
            ForceSensing::Continuous => {
                "F_ext is a contact force sampled while it changes: its work is booked by the trapezoid"
            }
        }
    }
}

impl ForceSensing {
    /// The force whose work over the step from `f_k` to `f_next` is booked.
    pub fn mean<const N: usize>(
        self,
        f_k: &super::Vector<N>,
        f_next: &super::Vector<N>,
    ) -> super::Vector<N> {
        match self {
            ForceSensing::Held => *f_k,
            ForceSensing::Continuous => (f_k + f_next) * 0.5,
        }
    }
}

impl<const N: usize> ControllerConfig<N> {
    pub const DEFAULT_INERTIA_FLOOR: f64 = 0.1;
    /// Off: cancelling needs a robot in the loop (docs/controller.md §13).
    pub const DEFAULT_MODEL_ERROR_GAIN: f64 = 0.0;
    /// What a loop with a real or simulated robot should use.
    pub const RECOMMENDED_MODEL_ERROR_GAIN: f64 = 0.5;

    /// The paper's section 5 controller for constant parts `lambda_c, d_c, k_c`
    /// and a robot model `lambda, mu`, all scalar (times identity).
    pub fn scalar(
        lambda_c: f64,
        d_c: f64,
        k_c: f64,
        lambda: f64,
        mu: f64,
        tank: TankParams,
    ) -> Self {
        let i = Matrix::<N>::identity();
        Self {
            lambda_c: i * lambda_c,
            d_c: i * d_c,
            k_c: i * k_c,
            robot: RobotModel {
                lambda: i * lambda,
                mu: i * mu,
            },
            tank,
            update: TankUpdate::Exact,
            f_max: f64::INFINITY,
            inertia_floor: Self::DEFAULT_INERTIA_FLOOR,
            h_max: 0.0,
            model_error_gain: Self::DEFAULT_MODEL_ERROR_GAIN,
            overdraw_recovery: true,
            force_sensing: ForceSensing::Held,
            actuation_delay: 0,
        }
    }

    /// Checks every parameter; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ConfigError> {
        spd("Lambda_c", &self.lambda_c)?;
        psd("D_c", &self.d_c)?;
        psd("K_c", &self.k_c)?;
        spd("Lambda", &self.robot.lambda)?;
        finite_matrix("mu", &self.robot.mu)?;
        let TankParams { t_max, t_min, t_0 } = self.tank;
        for (name, v) in [("T_max", t_max), ("T_min", t_min), ("T_0", t_0)] {
            if !v.is_finite() {
                return Err(ConfigError::new(
                    name,
                    message!("must be finite, got {}", Human(v)),
                ));
            }
        }
        if t_min <= 0.0 {
            return Err(ConfigError::new(
                "T_min",
                message!("must be > 0 J, got {}", Human(t_min)),
            ));
        }
        if t_max <= t_min {
            return Err(ConfigError::new(
                "T_max",
                message!("must be > T_min = {} J, got {}", Human(t_min), Human(t_max)),
            ));
        }
        // One rule for every entry point (CLI, scenario file, co-simulation). A tank may
        // start below T_min, even empty: the valve then stays closed until the
        // damper has refilled it to T_min, which is passive.
        if !(0.0..=t_max).contains(&t_0) {
            return Err(ConfigError::new(
                "T_0",
                message!(
                    "must be in [0, T_max = {}] J, got {}",
                    Human(t_max),
                    Human(t_0)
                ),
            ));
        }
        if self.f_max.is_nan() || self.f_max <= 0.0 {
            return Err(ConfigError::new(
                "F_max",
                message!(
                    "must be > 0 N (inf for unlimited), got {}",
                    Human(self.f_max)
                ),
            ));
        }
        if !(self.inertia_floor > 0.0 && self.inertia_floor <= 1.0) {
            return Err(ConfigError::new(
                "inertia_floor",
                message!(
                    "must be in (0, 1] (a fraction of Lambda_c), got {}",
                    Human(self.inertia_floor)
                ),
            ));
        }
        if !(self.h_max.is_finite() && self.h_max >= 0.0) {
            return Err(ConfigError::new(
                "h_max",
                message!(
                    "must be >= 0 s (0: constant steps), got {}",
                    Human(self.h_max)
                ),
            ));
        }
        if !(0.0..=1.0).contains(&self.model_error_gain) {
            return Err(ConfigError::new(
                "model_error_gain",
                message!("must be in [0, 1], got {}", Human(self.model_error_gain)),
            ));
        }
        if self.actuation_delay > MAX_ACTUATION_DELAY {
            return Err(ConfigError::new(
                "actuation_delay",
                message!(
                    "must be at most {MAX_ACTUATION_DELAY} samples, got {}",
                    self.actuation_delay
                ),
            ));
        }
        Ok(())
    }

    pub(crate) fn constant_impedance(&self) -> ConstantImpedance<N> {
        ConstantImpedance::new(self.lambda_c, self.d_c, self.k_c)
            .expect("validated: Lambda_c is SPD")
    }
}

impl Default for TankParams {
    /// The paper's section 5 tank as this implementation chose it
    /// (docs/controller.md §12): `T_max` = 20 J, `T_min` = 0.1 J, `T_0` = 1 J.
    fn default() -> Self {
        Self {
            t_max: 20.0,
            t_min: 0.1,
            t_0: 1.0,
        }
    }
}

impl<const N: usize> Default for ControllerConfig<N> {
    /// The paper's section 5 controller on every axis: `Lambda_c` = 10 kg,
    /// `D_c` = 1 N s/m, `K_c` = 12 N/m, a robot model of 10 kg and 0.05 N s/m,
    /// the default tank, exact bookkeeping, no actuator limit.
    fn default() -> Self {
        Self::scalar(10.0, 1.0, 12.0, 10.0, 0.05, TankParams::default())
    }
}

fn finite_matrix<const N: usize>(name: &'static str, m: &Matrix<N>) -> Result<(), ConfigError> {
    if let Some(v) = m.iter().find(|v| !v.is_finite()) {
        return Err(ConfigError::new(
            name,
            message!("must be finite, got {}", Human(*v)),
        ));
    }
    Ok(())
}

fn symmetric<const N: usize>(name: &'static str, m: &Matrix<N>) -> Result<(), ConfigError> {
    finite_matrix(name, m)?;
    let asym = (m - m.transpose()).amax();
    if asym > 1e-12 * m.amax().max(1.0) {
        return Err(ConfigError::new(
            name,
            message!("must be symmetric (asymmetry {asym:e})"),
        ));
    }
    Ok(())
}

fn spd<const N: usize>(name: &'static str, m: &Matrix<N>) -> Result<(), ConfigError> {
    symmetric(name, m)?;
    if Cholesky::new(*m).is_none() {
        let min = min_eigenvalue(m);
        return Err(ConfigError::new(
            name,
            message!("must be positive definite (smallest eigenvalue {min})"),
        ));
    }
    Ok(())
}

fn psd<const N: usize>(name: &'static str, m: &Matrix<N>) -> Result<(), ConfigError> {
    symmetric(name, m)?;
    let min = min_eigenvalue(m);
    if min < -1e-12 * m.amax().max(1.0) {
        return Err(ConfigError::new(
            name,
            message!("must be positive semidefinite (smallest eigenvalue {min})"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::prelude::rust_2021::*;

    fn ok() -> ControllerConfig<1> {
        ControllerConfig::scalar(
            10.0,
            1.0,
            12.0,
            10.0,
            0.05,
            TankParams {
                t_max: 20.0,
                t_min: 0.1,
                t_0: 1.0,
            },
        )
    }

    #[test]
    fn paper_values_are_valid() {
        ok().validate().unwrap();
    }

    #[test]
    fn each_bad_parameter_is_named() {
        type Breaker = Box<dyn Fn(&mut ControllerConfig<1>)>;
        let cases: Vec<(&str, Breaker)> = vec![
            ("Lambda_c", Box::new(|c| c.lambda_c[0] = 0.0)),
            ("D_c", Box::new(|c| c.d_c[0] = -1.0)),
            ("K_c", Box::new(|c| c.k_c[0] = f64::NAN)),
            ("Lambda", Box::new(|c| c.robot.lambda[0] = -10.0)),
            ("mu", Box::new(|c| c.robot.mu[0] = f64::INFINITY)),
            ("T_min", Box::new(|c| c.tank.t_min = 0.0)),
            ("T_max", Box::new(|c| c.tank.t_max = 0.05)),
            ("T_0", Box::new(|c| c.tank.t_0 = 25.0)),
            ("T_0", Box::new(|c| c.tank.t_0 = -1.0)),
            ("F_max", Box::new(|c| c.f_max = 0.0)),
            ("inertia_floor", Box::new(|c| c.inertia_floor = 0.0)),
        ];
        for (name, break_it) in cases {
            let mut c = ok();
            break_it(&mut c);
            let err = c.validate().unwrap_err();
            assert_eq!(err.name, name, "{err}");
        }
    }

    #[test]
    fn asymmetric_matrix_is_rejected() {
        let mut c = ControllerConfig::<2>::scalar(10.0, 1.0, 12.0, 10.0, 0.05, ok().tank);
        c.k_c[(0, 1)] = 1.0;
        assert_eq!(c.validate().unwrap_err().name, "K_c");
    }
}
