//! What a controller is told at one sample time: the robot's state, the
//! reference, the desired impedance, the external force, gravity and
//! (optionally) the robot's model at that configuration.

use crate::config::{ControllerConfig, RobotModel};
use crate::finite;
use crate::{Matrix, Vector};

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

    /// Every input is finite (the common case), with no branch per element
    /// (the sum of `x - x` over them, [`finite::residue`]).
    #[inline(always)]
    pub fn all_finite(&self) -> bool {
        let mut sum = [0.0; 2];
        for s in [
            core::slice::from_ref(&self.t),
            self.x.as_slice(),
            self.v.as_slice(),
            self.f_ext.as_slice(),
            self.x_d.as_slice(),
            self.v_d.as_slice(),
            self.a_d.as_slice(),
            self.f_g.as_slice(),
            self.lambda_d.as_slice(),
            self.d_d.as_slice(),
            self.k_d.as_slice(),
        ] {
            sum = finite::residue(sum, s);
        }
        if let Some(m) = &self.robot {
            sum = finite::residue(finite::residue(sum, m.lambda.as_slice()), m.mu.as_slice());
        }
        finite::is_zero(sum)
    }

    /// The first input that is NaN or infinite, by its user-facing name
    /// (inlined: the common case is the branch-free check alone).
    #[inline(always)]
    pub fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        if self.all_finite() {
            return None;
        }
        self.named_non_finite()
    }

    /// The first input that is not finite, found one by one.
    #[cold]
    fn named_non_finite(&self) -> Option<(&'static str, f64)> {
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

#[cfg(test)]
mod tests {
    use super::*;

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
