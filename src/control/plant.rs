//! The robot of eq. (11) with constant coefficients,
//! `Lambda x'' + mu x' + F_g = F_tau + F_ext`, integrated exactly over a step
//! during which the forces are held.

use super::config::ConfigError;
use super::{Matrix, Vector};
use nalgebra::{Cholesky, DMatrix};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantParams<const N: usize> {
    /// Inertia `Lambda`, SPD, kg.
    pub lambda: Matrix<N>,
    /// Damping / Coriolis matrix `mu`, N s/m.
    pub mu: Matrix<N>,
    /// Gravity force `F_g`, N.
    pub f_g: Vector<N>,
}

/// Exact discretisation for one step size `h`: with `A = Lambda^{-1} mu` and
/// `b = Lambda^{-1} (F_tau + F_ext - F_g)` constant over the step,
/// `v(h) = Phi0 v + Phi1 b` and `x(h) = x + Phi1 v + Phi2 b`, where
/// `exp(h [[-A, I, 0], [0, 0, I], [0, 0, 0]]) = [[Phi0, Phi1, Phi2], ...]`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Discretisation<const N: usize> {
    h: f64,
    phi0: Matrix<N>,
    phi1: Matrix<N>,
    phi2: Matrix<N>,
}

impl<const N: usize> Discretisation<N> {
    fn new(a: &Matrix<N>, h: f64) -> Self {
        let mut m = DMatrix::<f64>::zeros(3 * N, 3 * N);
        for i in 0..N {
            for j in 0..N {
                m[(i, j)] = -a[(i, j)] * h;
            }
            m[(i, N + i)] = h;
            m[(N + i, 2 * N + i)] = h;
        }
        let e = m.exp();
        let block = |c: usize| Matrix::<N>::from_fn(|i, j| e[(i, c * N + j)]);
        Self {
            h,
            phi0: block(0),
            phi1: block(1),
            phi2: block(2),
        }
    }
}

/// The robot: parameters, state and the cached discretisation.
#[derive(Clone, Debug)]
pub struct Plant<const N: usize> {
    params: PlantParams<N>,
    lambda_inv: Matrix<N>,
    a: Matrix<N>,
    /// Position and velocity.
    pub x: Vector<N>,
    pub v: Vector<N>,
    cache: Option<Discretisation<N>>,
}

impl<const N: usize> Plant<N> {
    pub fn new(params: PlantParams<N>, x0: Vector<N>, v0: Vector<N>) -> Result<Self, ConfigError> {
        let finite = |m: &[f64]| m.iter().all(|v| v.is_finite());
        if !finite(params.mu.as_slice()) {
            return Err(ConfigError::new("mu", "must be finite"));
        }
        if !finite(params.f_g.as_slice()) {
            return Err(ConfigError::new("F_g", "must be finite"));
        }
        if !finite(x0.as_slice()) {
            return Err(ConfigError::new("x0", "must be finite"));
        }
        if !finite(v0.as_slice()) {
            return Err(ConfigError::new("v0", "must be finite"));
        }
        let sym = (params.lambda - params.lambda.transpose()).amax()
            <= 1e-12 * params.lambda.amax().max(1.0);
        let chol = Cholesky::new(params.lambda)
            .filter(|_| sym && finite(params.lambda.as_slice()))
            .ok_or_else(|| ConfigError::new("Lambda", "must be symmetric positive definite"))?;
        let lambda_inv = chol.inverse();
        Ok(Self {
            params,
            lambda_inv,
            a: lambda_inv * params.mu,
            x: x0,
            v: v0,
            cache: None,
        })
    }

    pub fn params(&self) -> &PlantParams<N> {
        &self.params
    }

    /// Changes the gravity force `F_g` (an input of the plant FMU).
    pub fn set_gravity(&mut self, f_g: Vector<N>) {
        self.params.f_g = f_g;
    }

    /// Acceleration `x''` under the forces `f_tau`, `f_ext`, eq. (11).
    pub fn acceleration(&self, f_tau: &Vector<N>, f_ext: &Vector<N>) -> Vector<N> {
        self.lambda_inv * (f_tau + f_ext - self.params.f_g - self.params.mu * self.v)
    }

    /// Advances by `h > 0` seconds with `f_tau` and `f_ext` held. Exact for any
    /// `h`; allocates only when `h` differs from the previous call's.
    pub fn step(&mut self, f_tau: &Vector<N>, f_ext: &Vector<N>, h: f64) {
        debug_assert!(h > 0.0 && h.is_finite());
        let d = match self.cache {
            Some(d) if d.h == h => d,
            _ => {
                let d = Discretisation::new(&self.a, h);
                self.cache = Some(d);
                d
            }
        };
        let b = self.lambda_inv * (f_tau + f_ext - self.params.f_g);
        let v = self.v;
        self.x += d.phi1 * v + d.phi2 * b;
        self.v = d.phi0 * v + d.phi1 * b;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plant1(lambda: f64, mu: f64, f_g: f64) -> Plant<1> {
        let p = PlantParams {
            lambda: Matrix::<1>::new(lambda),
            mu: Matrix::<1>::new(mu),
            f_g: Vector::<1>::new(f_g),
        };
        Plant::new(p, Vector::<1>::new(0.5), Vector::<1>::new(-2.0)).unwrap()
    }

    #[test]
    fn undamped_plant_is_constant_acceleration() {
        let mut p = plant1(10.0, 0.0, 3.0);
        let h = 0.05;
        p.step(&Vector::<1>::new(8.0), &Vector::<1>::new(5.0), h);
        let a = (8.0 + 5.0 - 3.0) / 10.0;
        assert!((p.x[0] - (0.5 - 2.0 * h + 0.5 * a * h * h)).abs() < 1e-15);
        assert!((p.v[0] - (-2.0 + a * h)).abs() < 1e-15);
    }

    #[test]
    fn damped_plant_matches_closed_form() {
        // x'' = (F - mu v)/L: v(t) = v_inf + (v0 - v_inf) e^{-ct}, c = mu/L, v_inf = F/mu
        let (l, mu, f) = (10.0, 0.05, 7.0);
        let c = mu / l;
        let v_inf = f / mu;
        for h in [1e-4, 1e-3, 0.05, 1.0, 30.0] {
            let mut p = plant1(l, mu, 0.0);
            p.step(&Vector::<1>::new(f), &Vector::<1>::zeros(), h);
            let v = v_inf + (-2.0 - v_inf) * (-c * h).exp();
            let x = 0.5 + v_inf * h + (-2.0 - v_inf) * (1.0 - (-c * h).exp()) / c;
            assert!(
                (p.v[0] - v).abs() <= 1e-12 * v.abs().max(1.0),
                "h={h}: {} vs {v}",
                p.v[0]
            );
            assert!(
                (p.x[0] - x).abs() <= 1e-11 * x.abs().max(1.0),
                "h={h}: {} vs {x}",
                p.x[0]
            );
        }
    }

    #[test]
    fn steps_compose() {
        // two steps of h equal one of 2h with the same held force
        let mut a = plant1(10.0, 0.8, 1.0);
        let mut b = a.clone();
        let f = Vector::<1>::new(4.0);
        a.step(&f, &f, 0.02);
        a.step(&f, &f, 0.02);
        b.step(&f, &f, 0.04);
        assert!((a.x - b.x).norm() < 1e-14 && (a.v - b.v).norm() < 1e-14);
    }

    #[test]
    fn rejects_bad_inertia() {
        let p = PlantParams {
            lambda: Matrix::<1>::new(-1.0),
            mu: Matrix::<1>::zeros(),
            f_g: Vector::<1>::zeros(),
        };
        assert_eq!(
            Plant::new(p, Vector::zeros(), Vector::zeros())
                .unwrap_err()
                .name,
            "Lambda"
        );
    }
}
