//! Energy tanks: the energy function `T(x_t)` and the two ways of updating it.

use crate::choice::Choice;
use crate::elementary;
// sqrt: std's when the `std` feature links it (the same bits as before), else libm's
#[cfg_attr(feature = "std", allow(unused_imports))]
use nalgebra::ComplexField;

/// The tank's energy as a function of its state, `T(x_t)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum TankFunction {
    /// The earlier tank, `T = x_t^2 / 2` (eqs. 36-37).
    Quadratic,
    /// The paper's new tank, `T = exp(x_t)` (eqs. 6, 25).
    Exponential,
}

impl TankFunction {
    /// `T(x_t)`: eq. (6) or `x_t^2 / 2`.
    pub fn energy(self, x_t: f64) -> f64 {
        match self {
            TankFunction::Quadratic => 0.5 * x_t * x_t,
            TankFunction::Exponential => elementary::exp(x_t),
        }
    }

    /// The tank state holding energy `t`. The exact update keeps `T` itself; this
    /// is only the coordinate reported as `x_t`. A (bounded) undershoot below zero
    /// is reported as the state of zero energy: `0` for the quadratic tank, and
    /// `ln(MIN_POSITIVE)` = -708.4 for the exponential one, whose `T` can never be 0.
    pub fn state(self, t: f64) -> f64 {
        match self {
            TankFunction::Quadratic => (2.0 * t.max(0.0)).sqrt(),
            TankFunction::Exponential => elementary::ln(t.max(f64::MIN_POSITIVE)),
        }
    }

    /// The paper's initial state for `T_0`, taken literally: `ln(0) = -inf` for
    /// the exponential tank, which is the point of the paper-mode experiment.
    pub fn paper_initial_state(self, t0: f64) -> f64 {
        match self {
            TankFunction::Quadratic => (2.0 * t0).sqrt(),
            TankFunction::Exponential => elementary::ln(t0),
        }
    }

    /// The tank's port output `y_t = dT/dx_t` (eq. 5): `exp(x_t)` or `x_t`.
    pub fn port_gain(self, x_t: f64) -> f64 {
        match self {
            TankFunction::Quadratic => x_t,
            TankFunction::Exponential => elementary::exp(x_t),
        }
    }

    /// The paper's tank ODE, eq. (25) for the exponential tank and eq. (36) for
    /// the quadratic one, both routing the same power:
    /// `x_t' = sigma / y_t * (e'^T D_c e') - omega^T e'` with `omega = F_w / y_t`,
    /// where `F_w` is the force the tank pays for and `y_t = dT/dx_t`.
    /// Written literally: `1/y_t` is the singularity the paper is about.
    pub fn paper_rate(self, x_t: f64, sigma: f64, dissipated_power: f64, port_power: f64) -> f64 {
        let y = self.port_gain(x_t);
        sigma / y * dissipated_power - port_power / y
    }

    pub fn name(self) -> &'static str {
        match self {
            TankFunction::Quadratic => "quadratic",
            TankFunction::Exponential => "exponential",
        }
    }
}

/// How the tank is updated between two samples.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum TankUpdate {
    /// Discrete-time energy bookkeeping: the tank receives exactly the energy
    /// that left the impedance's energy over the step and was not supplied
    /// through the interaction port. Passive by construction at any step size.
    #[default]
    Exact,
    /// The paper's ODE integrated explicitly (forward Euler) from the sampled
    /// values, with the paper's gates (8)/(26): kept to test the paper's claims.
    Paper,
}

impl Choice for TankUpdate {
    const SET_NAME: &'static str = "TankUpdate";
    const SET_DESCRIPTION: &'static str = "How the tank is updated between communication points";
    const CHOICES: &'static [Self] = &[TankUpdate::Exact, TankUpdate::Paper];

    fn name(self) -> &'static str {
        match self {
            TankUpdate::Exact => "exact",
            TankUpdate::Paper => "paper",
        }
    }

    fn description(self) -> &'static str {
        match self {
            TankUpdate::Exact => "Discrete-time energy bookkeeping: passive at any step size",
            TankUpdate::Paper => {
                "The paper's ODE (25)/(36), forward Euler: for testing the paper's claims"
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::prelude::rust_2021::*;

    #[test]
    fn state_inverts_energy() {
        for s in [TankFunction::Quadratic, TankFunction::Exponential] {
            for t in [1e-6, 0.1, 1.0, 20.0] {
                let x = s.state(t);
                assert!((s.energy(x) - t).abs() <= 1e-14 * t.max(1.0), "{s:?} {t}");
            }
        }
    }

    #[test]
    fn paper_rate_is_power_over_port_gain() {
        // exponential tank at x_t = ln 2 (T = 2): y_t = 2
        let r = TankFunction::Exponential.paper_rate(2f64.ln(), 1.0, 3.0, 1.0);
        assert!((r - 1.0).abs() < 1e-15);
        // quadratic tank at x_t = 2 (T = 2): y_t = 2; sigma = 0 stores nothing
        assert_eq!(TankFunction::Quadratic.paper_rate(2.0, 0.0, 3.0, 1.0), -0.5);
    }

    #[test]
    fn empty_tanks_are_singular_in_the_paper_update() {
        assert!(!TankFunction::Quadratic
            .paper_rate(0.0, 1.0, 1.0, 0.0)
            .is_finite());
        // T_0 = 0 is x_t = -inf: not a state the exponential tank can be in
        assert_eq!(
            TankFunction::Exponential.paper_initial_state(0.0),
            f64::NEG_INFINITY
        );
        // and T_0 = 1e-300 is a state whose 1/y_t overflows
        let x0 = TankFunction::Exponential.paper_initial_state(1e-300);
        assert!(!TankFunction::Exponential
            .paper_rate(x0, 1.0, 1e10, 0.0)
            .is_finite());
    }
}
