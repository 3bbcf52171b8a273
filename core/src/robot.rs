//! The controllers' model of the robot (11), `Lambda x'' + mu x' + F_g =
//! F_tau + F_ext`: the force that gives a commanded acceleration, eq. (13)/(29),
//! and the acceleration the model expects under a held force.
//!
//! The configuration's constant model is inverted once ([`Inverted`]). A
//! model given with each sample (`Sample::robot`) is factored once per step
//! (Cholesky) and solved with, never inverted, and is read where the sample
//! holds it: no copy of it but the symmetric `Lambda` the factor is made of.

use crate::config::RobotModel;
use crate::error::{ControlError, ModelProblem};
use crate::impedance::min_eigenvalue;
use crate::sample::Sample;
use crate::structured::Structured;
use crate::tuning::MODEL_SYMMETRY_TOLERANCE;
use crate::{Matrix, Vector};
use nalgebra::{Cholesky, Const};

/// The configuration's [`RobotModel`] with `Lambda^{-1}` and `Lambda^{-1} mu`
/// computed once, each kept with its structure (a diagonal one multiplies
/// entry by entry).
#[derive(Clone, Debug)]
pub(crate) struct Inverted<const N: usize> {
    lambda: Structured<N>,
    mu: Structured<N>,
    lambda_inv: Structured<N>,
    /// `Lambda^{-1} mu`: how fast the acceleration drifts as the velocity
    /// changes.
    drift: Structured<N>,
}

impl<const N: usize> Inverted<N> {
    /// `model.lambda` must be symmetric positive definite (validated by
    /// `ControllerConfig::validate`).
    pub fn new(model: RobotModel<N>) -> Self {
        let lambda_inv = Cholesky::new(model.lambda)
            .expect("validated: Lambda is SPD")
            .inverse();
        Self {
            lambda: Structured::new(model.lambda),
            mu: Structured::new(model.mu),
            lambda_inv: Structured::new(lambda_inv),
            drift: Structured::new(lambda_inv * model.mu),
        }
    }
}

/// The model of one step: the configuration's, inverted, or the sample's,
/// factored.
#[derive(Clone, Debug)]
enum Model<'a, const N: usize> {
    Inverted(&'a Inverted<N>),
    Factored {
        /// `(Lambda + Lambda^T)/2`: `Lambda` bit for bit when it is exactly
        /// symmetric.
        lambda: Matrix<N>,
        mu: &'a Matrix<N>,
        chol: Cholesky<f64, Const<N>>,
    },
}

/// The robot model a step uses (the sample's or the configuration's), with
/// the controller's actuator limit.
#[derive(Clone, Debug)]
pub(crate) struct RobotDynamics<'a, const N: usize> {
    model: Model<'a, N>,
    /// Actuator limit per component, N (infinite: none).
    pub f_max: f64,
}

impl<'a, const N: usize> RobotDynamics<'a, N> {
    /// The configuration's model.
    pub fn inverted(model: &'a Inverted<N>, f_max: f64) -> Self {
        Self {
            model: Model::Inverted(model),
            f_max,
        }
    }

    /// The dynamics of a model given with a sample (eq. 11 with a
    /// configuration-dependent `Lambda(x)`, `mu(x, x')`), with the actuator
    /// limit `f_max`. `Lambda` is checked (finite entries are checked with
    /// the other inputs), then used as `(Lambda + Lambda^T)/2`, and factored.
    pub fn at_sample(model: &'a RobotModel<N>, f_max: f64) -> Result<Self, ControlError> {
        let lambda = &model.lambda;
        // the largest entry and the largest |Lambda_ij - Lambda_ji|, in one
        // pass over the entries and without temporaries
        let (mut scale, mut asymmetry) = (0.0_f64, 0.0_f64);
        for j in 0..N {
            for i in 0..N {
                scale = scale.max(lambda[(i, j)].abs());
                if i > j {
                    asymmetry = asymmetry.max((lambda[(i, j)] - lambda[(j, i)]).abs());
                }
            }
        }
        let asymmetry = asymmetry / scale;
        if asymmetry > MODEL_SYMMETRY_TOLERANCE {
            return Err(ControlError::BadModel {
                name: "Lambda_m",
                problem: ModelProblem::Asymmetric { asymmetry },
            });
        }
        let lambda = (lambda + lambda.transpose()) * 0.5;
        let Some(chol) = Cholesky::new(lambda) else {
            return Err(ControlError::BadModel {
                name: "Lambda_m",
                problem: ModelProblem::NotPositiveDefinite {
                    smallest_eigenvalue: min_eigenvalue(&lambda),
                },
            });
        };
        Ok(Self {
            model: Model::Factored {
                lambda,
                mu: &model.mu,
                chol,
            },
            f_max,
        })
    }

    /// `Lambda x`.
    pub fn lambda(&self, x: &Vector<N>) -> Vector<N> {
        match &self.model {
            Model::Inverted(m) => m.lambda.mul(x),
            Model::Factored { lambda, .. } => lambda * x,
        }
    }

    /// `mu x`.
    pub fn mu(&self, x: &Vector<N>) -> Vector<N> {
        match &self.model {
            Model::Inverted(m) => m.mu.mul(x),
            Model::Factored { mu, .. } => *mu * x,
        }
    }

    /// `Lambda^{-1} f`.
    pub fn solve(&self, f: &Vector<N>) -> Vector<N> {
        match &self.model {
            Model::Inverted(m) => m.lambda_inv.mul(f),
            Model::Factored { chol, .. } => chol.solve(f),
        }
    }

    /// `Lambda^{-1} mu a`: how fast the acceleration `a` drifts as the
    /// velocity changes under it.
    pub fn drift(&self, a: &Vector<N>) -> Vector<N> {
        match &self.model {
            Model::Inverted(m) => m.drift.mul(a),
            Model::Factored { mu, chol, .. } => chol.solve(&(*mu * a)),
        }
    }

    /// Force of (13)/(29): the robot model accelerated to `a + e''`, with its
    /// damping, gravity and the measured external force compensated.
    pub fn unlimited_force(&self, s: &Sample<N>, a: &Vector<N>, e_dd: &Vector<N>) -> Vector<N> {
        self.lambda(&(a + e_dd)) + self.mu(&s.v) + s.f_g - s.f_ext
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
        self.solve(&(f_tau - self.mu(v) - s.f_g + s.f_ext))
    }
}
