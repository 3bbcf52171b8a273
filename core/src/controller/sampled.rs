//! What both kinds of controller compute of a sampled step: the inputs'
//! check, the feedforward over the step, the horizon, and the port's work
//! carried from the previous sample.

use super::step::Memory;
use crate::config::ForceSensing;
use crate::error::ControlError;
use crate::sample::Sample;
use crate::Vector;

/// Feedforward acceleration held over the next step of length `h`: the
/// reference's mean acceleration over the step, `a_d + jerk h / 2`, not its
/// value at the step's start. Holding `a_d(t_k)` lets the sampled reference
/// pump `Lambda_c e' jerk h^2 / 2` per step into the error (docs/controller.md,
/// "Sampled reference"); the mean leaves O(h^3). The jerk is extrapolated no
/// further than the interval it was measured over.
pub(super) fn feedforward<const N: usize>(
    s: &Sample<N>,
    jerk: &(Vector<N>, f64),
    h: f64,
) -> Vector<N> {
    s.a_d + jerk.0 * (0.5 * h.min(jerk.1))
}

/// The step a controller plans for: the master's `horizon`, at least `h_max`
/// (a number >= 0, not -0; the conventional controller's is 0), and `h_max`
/// for a horizon that is not a positive finite number. In two comparisons.
#[inline(always)]
pub(super) fn planned_step(horizon: f64, h_max: f64) -> f64 {
    if horizon > h_max && horizon < f64::INFINITY {
        horizon
    } else {
        h_max
    }
}

#[inline(always)]
pub(super) fn check_inputs<const N: usize>(s: &Sample<N>) -> Result<(), ControlError> {
    match s.first_non_finite() {
        Some((name, value)) => Err(ControlError::NonFiniteInput { name, value }),
        None => Ok(()),
    }
}

/// Port work and `W(0)` carried from the previous sample; `port` the step's
/// work where it was computed already.
#[inline(always)]
pub(super) fn carried<const N: usize>(
    prev: Option<&Memory<N>>,
    sensing: ForceSensing,
    s: &Sample<N>,
    e: &Vector<N>,
    w_now: f64,
    port: Option<f64>,
) -> (f64, f64) {
    match prev {
        None => (0.0, w_now),
        Some(m) => (
            m.port_work + port.unwrap_or_else(|| port_work(sensing, m, s, e)),
            m.w0,
        ),
    }
}

/// Work of the external force over the step from `m` to `s`.
pub(super) fn port_work<const N: usize>(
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

    /// The horizon if it is a positive finite number, else 0, and at
    /// least `h_max`: the two steps `planned_step` does in one.
    fn horizon_or_zero(h: f64) -> f64 {
        if h.is_finite() && h > 0.0 {
            h
        } else {
            0.0
        }
    }

    #[test]
    fn the_planned_step_is_the_horizon_or_zero_at_least_h_max() {
        let horizons = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -1.0,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            5e-4,
            1e-3,
            2e-3,
            f64::MAX,
        ];
        for h_max in [0.0, 5e-4, 1e-3] {
            for h in horizons {
                let expected = horizon_or_zero(h).max(h_max);
                assert_eq!(
                    planned_step(h, h_max).to_bits(),
                    expected.to_bits(),
                    "{h} {h_max}"
                );
            }
        }
    }
}
