//! The controllers' model of the robot (11), `Lambda x'' + mu x' + F_g =
//! F_tau + F_ext`: the force that gives a commanded acceleration, eq. (13)/(29),
//! and the acceleration the model expects under a held force.

use crate::config::RobotModel;
use crate::error::{ControlError, ModelProblem};
use crate::impedance::min_eigenvalue;
use crate::sample::Sample;
use crate::tuning::MODEL_SYMMETRY_TOLERANCE;
use crate::{Matrix, Vector};

/// [`RobotModel`] with `Lambda^{-1}` computed once, and the actuator limit.
#[derive(Clone, Debug)]
pub(crate) struct RobotDynamics<const N: usize> {
    pub model: RobotModel<N>,
    pub lambda_inv: Matrix<N>,
    /// `Lambda^{-1} mu`: how fast the acceleration drifts as the velocity
    /// changes.
    pub drift: Matrix<N>,
    /// Actuator limit per component, N (infinite: none).
    pub f_max: f64,
}

impl<const N: usize> RobotDynamics<N> {
    /// `model.lambda` must be symmetric positive definite (validated by
    /// `ControllerConfig::validate`).
    pub fn new(model: RobotModel<N>, f_max: f64) -> Self {
        let lambda_inv = nalgebra::Cholesky::new(model.lambda)
            .expect("validated: Lambda is SPD")
            .inverse();
        Self {
            model,
            lambda_inv,
            drift: lambda_inv * model.mu,
            f_max,
        }
    }

    /// The dynamics of a model given with a sample (eq. 11 with a
    /// configuration-dependent `Lambda(x)`, `mu(x, x')`), with this
    /// controller's actuator limit. `Lambda` is checked (finite entries are
    /// checked with the other inputs), then used as `(Lambda + Lambda^T)/2`,
    /// which is `Lambda` bit for bit when it is exactly symmetric.
    pub fn at_sample(&self, model: &RobotModel<N>) -> Result<Self, ControlError> {
        let lambda = model.lambda;
        let scale = lambda.amax();
        let asymmetry = (lambda - lambda.transpose()).amax() / scale;
        if asymmetry > MODEL_SYMMETRY_TOLERANCE {
            return Err(ControlError::BadModel {
                name: "Lambda_m",
                problem: ModelProblem::Asymmetric { asymmetry },
            });
        }
        let lambda = (lambda + lambda.transpose()) * 0.5;
        let Some(chol) = nalgebra::Cholesky::new(lambda) else {
            return Err(ControlError::BadModel {
                name: "Lambda_m",
                problem: ModelProblem::NotPositiveDefinite {
                    smallest_eigenvalue: min_eigenvalue(&lambda),
                },
            });
        };
        let lambda_inv = chol.inverse();
        Ok(Self {
            model: RobotModel {
                lambda,
                mu: model.mu,
            },
            lambda_inv,
            drift: lambda_inv * model.mu,
            f_max: self.f_max,
        })
    }

    /// Force of (13)/(29): the robot model accelerated to `a + e''`, with its
    /// damping, gravity and the measured external force compensated.
    pub fn unlimited_force(&self, s: &Sample<N>, a: &Vector<N>, e_dd: &Vector<N>) -> Vector<N> {
        self.model.lambda * (a + e_dd) + self.model.mu * s.v + s.f_g - s.f_ext
    }

    /// [`Self::unlimited_force`], limited to `f_max` per component.
    pub fn force(&self, s: &Sample<N>, a: &Vector<N>, e_dd: &Vector<N>) -> Vector<N> {
        self.limit(self.unlimited_force(s, a, e_dd))
    }

    pub fn limit(&self, f: Vector<N>) -> Vector<N> {
        if self.f_max.is_finite() {
            f.map(|c| c.clamp(-self.f_max, self.f_max))
        } else {
            f
        }
    }

    /// The acceleration the model expects at `s` under the held force
    /// `f_tau`: `Lambda^{-1} (F_tau - mu v - F_g + F_ext)`.
    pub fn acceleration(&self, f_tau: &Vector<N>, s: &Sample<N>) -> Vector<N> {
        self.acceleration_at(f_tau, &s.v, s)
    }

    /// [`Self::acceleration`] at the velocity `v` instead of the sample's
    /// (with the sample's `F_g` and `F_ext`), without a copy of the sample.
    pub fn acceleration_at(&self, f_tau: &Vector<N>, v: &Vector<N>, s: &Sample<N>) -> Vector<N> {
        self.lambda_inv * (f_tau - self.model.mu * v - s.f_g + s.f_ext)
    }
}
