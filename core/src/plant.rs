//! The robot of eq. (11) with constant coefficients,
//! `Lambda x'' + mu x' + F_g = F_tau + F_ext`, integrated exactly over a step
//! during which the forces are held; optionally with Coulomb friction and a
//! wall (an [`Environment`]), then integrated by fine RK4 sub-steps.

use crate::config::{ConfigError, RobotModel};
use crate::message;
use crate::{Matrix, Vector};
use nalgebra::{Cholesky, ComplexField, DMatrix};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantParams<const N: usize> {
    /// Inertia `Lambda`, SPD, kg.
    pub lambda: Matrix<N>,
    /// Damping / Coriolis matrix `mu`, N s/m.
    pub mu: Matrix<N>,
    /// Gravity force `F_g`, N.
    pub f_g: Vector<N>,
}

impl<const N: usize> From<&RobotModel<N>> for PlantParams<N> {
    /// The robot a controller's model describes, without gravity.
    fn from(model: &RobotModel<N>) -> Self {
        Self {
            lambda: model.lambda,
            mu: model.mu,
            f_g: Vector::<N>::zeros(),
        }
    }
}

/// What the robot meets besides its linear dynamics, the same on every axis.
/// With no friction and no wall the plant stays linear and is integrated
/// exactly (bit for bit as before these existed).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Environment {
    /// Coulomb friction `F_c tanh(v / v_s)` per axis, N (0: none). Smooth, so
    /// that a fixed-step integrator resolves the sign change.
    pub coulomb: f64,
    /// Velocity below which the friction is smoothed, m/s (> 0 when `coulomb > 0`).
    pub v_s: f64,
    pub wall: Option<Wall>,
}

/// A one-sided wall on every axis at `x`: in contact while `x_i > x`, it
/// pushes back with `max(0, K (x_i - x) + D v_i)` and never pulls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wall {
    pub x: f64,
    /// Stiffness, N/m.
    pub k: f64,
    /// Damping, N s/m.
    pub d: f64,
}

/// Longest RK4 sub-step of a plant with an [`Environment`], s. A 1e4 N/m wall
/// on 7 kg is resolved at 0.4 % of its period; `v_s = 1e-3` m/s friction on
/// 7 kg at 3 % of its time constant.
pub const MAX_SUBSTEP: f64 = 1e-4;

/// Most RK4 sub-steps one [`Plant::step`] takes with an [`Environment`]: a
/// step of 100 s. A longer one leaves the state NaN (a caller's step of
/// 1e300 s would otherwise loop for ever), which the caller sees as a
/// non-finite state.
pub const MAX_SUBSTEPS: f64 = 1e6;

/// The largest one-norm of `h [[-A, I, 0], [0, 0, I], [0, 0, 0]]` whose
/// exponential is taken. Its Pade scaling raises the norm to the 10th power;
/// beyond about 1e30 that overflows and the squaring count becomes
/// `u64::MAX` (nalgebra's `exp` never returns). Beyond this bound the exact
/// step leaves the state NaN.
const MAX_EXPONENT_NORM: f64 = 1e20;

impl Environment {
    pub fn is_none(&self) -> bool {
        self.coulomb == 0.0 && self.wall.is_none()
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        if !(self.coulomb.is_finite() && self.coulomb >= 0.0) {
            return Err(ConfigError::new(
                "F_c",
                message!("must be >= 0 N, got {}", self.coulomb),
            ));
        }
        if self.coulomb > 0.0 && !(self.v_s.is_finite() && self.v_s > 0.0) {
            return Err(ConfigError::new(
                "v_s",
                message!("must be > 0 m/s, got {}", self.v_s),
            ));
        }
        if let Some(w) = self.wall {
            if !w.x.is_finite() {
                return Err(ConfigError::new(
                    "wall.x",
                    message!("must be finite, got {}", w.x),
                ));
            }
            if !(w.k.is_finite() && w.k > 0.0) {
                return Err(ConfigError::new(
                    "wall.K",
                    message!("must be > 0 N/m, got {}", w.k),
                ));
            }
            if !(w.d.is_finite() && w.d >= 0.0) {
                return Err(ConfigError::new(
                    "wall.D",
                    message!("must be >= 0 N s/m, got {}", w.d),
                ));
            }
        }
        Ok(())
    }

    /// Friction force on one axis (opposes `v`).
    fn friction(&self, v: f64) -> f64 {
        if self.coulomb == 0.0 {
            0.0
        } else {
            self.coulomb * (v / self.v_s).tanh()
        }
    }

    /// The wall's force on one axis (pushes towards `-x`, never pulls).
    fn wall_force(&self, x: f64, v: f64) -> f64 {
        match self.wall {
            Some(w) if x > w.x => -(w.k * (x - w.x) + w.d * v).max(0.0),
            _ => 0.0,
        }
    }

    /// The environment's force `F_env` on the robot at `(x, v)`: the wall's
    /// contact force, what a force sensor at the contact measures.
    pub fn contact_force<const N: usize>(&self, x: &Vector<N>, v: &Vector<N>) -> Vector<N> {
        Vector::<N>::from_fn(|i, _| self.wall_force(x[i], v[i]))
    }

    /// Energy in the wall's spring, J.
    pub fn wall_energy<const N: usize>(&self, x: &Vector<N>) -> f64 {
        match self.wall {
            Some(w) => x
                .iter()
                .map(|&xi| 0.5 * w.k * (xi - w.x).max(0.0).powi(2))
                .sum(),
            None => 0.0,
        }
    }
}

/// Energy since the start, J, from the plant's own states: the work done on
/// the robot by the actuator, by the external force and by the wall's
/// contact force, and what viscous and Coulomb friction and the wall's damper
/// dissipated. The robot and the wall balance it exactly:
/// `d(kinetic + wall spring) = actuator + external - gravity - dissipated`,
/// and the port a force sensor sees did `external + contact`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Work<const N: usize> {
    pub actuator: f64,
    pub external: f64,
    pub contact: f64,
    pub dissipated: f64,
    /// `integral of F_env dt` over the last step, N s: with the reference
    /// velocity it turns the wall's work into the error frame.
    pub contact_impulse: Vector<N>,
}

impl<const N: usize> Default for Work<N> {
    fn default() -> Self {
        Self {
            actuator: 0.0,
            external: 0.0,
            contact: 0.0,
            dissipated: 0.0,
            contact_impulse: Vector::<N>::zeros(),
        }
    }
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
        // (entrywise, an upper bound of the one-norm; a NaN fails it too)
        let computable = m.lp_norm(1) <= MAX_EXPONENT_NORM;
        if !computable {
            let nan = Matrix::<N>::repeat(f64::NAN);
            return Self {
                h,
                phi0: nan,
                phi1: nan,
                phi2: nan,
            };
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
    env: Environment,
    /// Energy bookkeeping from the plant's own states.
    pub work: Work<N>,
}

impl<const N: usize> Plant<N> {
    pub fn new(params: PlantParams<N>, x0: Vector<N>, v0: Vector<N>) -> Result<Self, ConfigError> {
        let finite = |m: &[f64]| m.iter().all(|v| v.is_finite());
        if !finite(params.mu.as_slice()) {
            return Err(ConfigError::new("mu", message!("must be finite")));
        }
        if !finite(params.f_g.as_slice()) {
            return Err(ConfigError::new("F_g", message!("must be finite")));
        }
        if !finite(x0.as_slice()) {
            return Err(ConfigError::new("x0", message!("must be finite")));
        }
        if !finite(v0.as_slice()) {
            return Err(ConfigError::new("v0", message!("must be finite")));
        }
        let sym = (params.lambda - params.lambda.transpose()).amax()
            <= 1e-12 * params.lambda.amax().max(1.0);
        let chol = Cholesky::new(params.lambda)
            .filter(|_| sym && finite(params.lambda.as_slice()))
            .ok_or_else(|| {
                ConfigError::new("Lambda", message!("must be symmetric positive definite"))
            })?;
        let lambda_inv = chol.inverse();
        Ok(Self {
            params,
            lambda_inv,
            a: lambda_inv * params.mu,
            x: x0,
            v: v0,
            cache: None,
            env: Environment::default(),
            work: Work::default(),
        })
    }

    /// The same robot meeting friction and a wall.
    pub fn with_environment(mut self, env: Environment) -> Result<Self, ConfigError> {
        env.validate()?;
        self.env = env;
        Ok(self)
    }

    pub fn environment(&self) -> &Environment {
        &self.env
    }

    /// The environment's force on the robot now (`F_env`).
    pub fn contact_force(&self) -> Vector<N> {
        self.env.contact_force(&self.x, &self.v)
    }

    /// Kinetic energy of the robot plus the wall's spring energy, J.
    pub fn mechanical_energy(&self) -> f64 {
        0.5 * self.v.dot(&(self.params.lambda * self.v)) + self.env.wall_energy(&self.x)
    }

    pub fn params(&self) -> &PlantParams<N> {
        &self.params
    }

    /// Changes the gravity force `F_g` (an input that may vary from step to step).
    pub fn set_gravity(&mut self, f_g: Vector<N>) {
        self.params.f_g = f_g;
    }

    /// Acceleration `x''` under the forces `f_tau`, `f_ext`, eq. (11).
    pub fn acceleration(&self, f_tau: &Vector<N>, f_ext: &Vector<N>) -> Vector<N> {
        self.accel_at(&(f_tau + f_ext - self.params.f_g), &self.x, &self.v)
    }

    /// `x''` with the held force `f` (actuator + external - gravity) at `(x, v)`.
    fn accel_at(&self, f: &Vector<N>, x: &Vector<N>, v: &Vector<N>) -> Vector<N> {
        let mut force = f - self.params.mu * v;
        if !self.env.is_none() {
            for i in 0..N {
                force[i] += self.env.wall_force(x[i], v[i]) - self.env.friction(v[i]);
            }
        }
        self.lambda_inv * force
    }

    /// Power dissipated at `(x, v)`, W, and the wall's force `F_env`.
    fn dissipation(&self, x: &Vector<N>, v: &Vector<N>) -> (f64, Vector<N>) {
        let mut p = v.dot(&(self.params.mu * v));
        let mut contact = Vector::<N>::zeros();
        for i in 0..N {
            let wall = self.env.wall_force(x[i], v[i]);
            contact[i] = wall;
            p += self.env.friction(v[i]) * v[i];
            if let Some(w) = self.env.wall {
                // what the wall's force takes beyond what its spring stores
                p += -wall * v[i] - w.k * (x[i] - w.x).max(0.0) * v[i];
            }
        }
        (p, contact)
    }

    /// Advances by `h > 0` seconds with `f_tau` and `f_ext` held. Exact for any
    /// `h` whose discretisation `f64` can hold; allocates only when `h`
    /// differs from the previous call's. A step beyond what can be computed
    /// (more than [`MAX_SUBSTEPS`] sub-steps, or an exponent beyond 1e20)
    /// leaves the state NaN: callers check the state for finiteness.
    pub fn step(&mut self, f_tau: &Vector<N>, f_ext: &Vector<N>, h: f64) {
        debug_assert!(h > 0.0 && h.is_finite());
        if !self.env.is_none() {
            return self.substep(f_tau, f_ext, h);
        }
        let (x0, e0) = (self.x, self.mechanical_energy());
        self.step_exact(f_tau, f_ext, h);
        // held forces: their work is exact; what the robot did not keep was
        // dissipated by mu
        let dx = self.x - x0;
        self.work.actuator += f_tau.dot(&dx);
        self.work.external += f_ext.dot(&dx);
        self.work.dissipated += f_tau.dot(&dx) + f_ext.dot(&dx)
            - self.params.f_g.dot(&dx)
            - (self.mechanical_energy() - e0);
    }

    /// RK4 over sub-steps of at most [`MAX_SUBSTEP`], with the dissipated
    /// power and the wall's work and impulse integrated alongside.
    fn substep(&mut self, f_tau: &Vector<N>, f_ext: &Vector<N>, h: f64) {
        let n = (h / MAX_SUBSTEP).ceil().max(1.0);
        let computable = n <= MAX_SUBSTEPS;
        if !computable {
            self.x = Vector::<N>::repeat(f64::NAN);
            self.v = Vector::<N>::repeat(f64::NAN);
            return;
        }
        let dt = h / n;
        let f = f_tau + f_ext - self.params.f_g;
        let (x0, mut impulse) = (self.x, Vector::<N>::zeros());
        for _ in 0..n as usize {
            let (x, v) = (self.x, self.v);
            let rate = |x: &Vector<N>, v: &Vector<N>| {
                let (p, contact) = self.dissipation(x, v);
                (self.accel_at(&f, x, v), p, contact.dot(v), contact)
            };
            let k1 = rate(&x, &v);
            let (x2, v2) = (x + v * (0.5 * dt), v + k1.0 * (0.5 * dt));
            let k2 = rate(&x2, &v2);
            let (x3, v3) = (x + v2 * (0.5 * dt), v + k2.0 * (0.5 * dt));
            let k3 = rate(&x3, &v3);
            let (x4, v4) = (x + v3 * dt, v + k3.0 * dt);
            let k4 = rate(&x4, &v4);
            let w = dt / 6.0;
            self.x = x + (v + v2 * 2.0 + v3 * 2.0 + v4) * w;
            self.v = v + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * w;
            self.work.dissipated += (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1) * w;
            self.work.contact += (k1.2 + 2.0 * k2.2 + 2.0 * k3.2 + k4.2) * w;
            impulse += (k1.3 + k2.3 * 2.0 + k3.3 * 2.0 + k4.3) * w;
        }
        // held forces: their work is exact
        self.work.actuator += f_tau.dot(&(self.x - x0));
        self.work.external += f_ext.dot(&(self.x - x0));
        self.work.contact_impulse = impulse;
    }

    fn step_exact(&mut self, f_tau: &Vector<N>, f_ext: &Vector<N>, h: f64) {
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
    use std::prelude::rust_2021::*;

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

    /// Steps beyond what f64 can compute end as a NaN state at once (the
    /// fuzzer found the exponential's endless squaring), never as a hang.
    #[test]
    fn steps_beyond_f64_leave_the_state_nan_at_once() {
        let f = Vector::<1>::new(1.0);
        let zero = Vector::<1>::zeros();
        // the exact path. mu h = 1e97: A^4 overflows to +-inf without a NaN,
        // so without the bound nalgebra's exp squares u64::MAX times (checked:
        // this case hangs without it); h = 1e300; and h A = 1e25, past the
        // bound though f64 could still hold that step
        for (mu, h) in [(1e100, 1e-3), (1.0, 1e300), (1.0, 1e25)] {
            let mut p = plant1(1.0, mu, 0.0);
            p.step(&f, &zero, h);
            assert!(
                p.x[0].is_nan() && p.v[0].is_nan(),
                "mu={mu} h={h}: {:?}",
                p.x
            );
        }
        // at N = 3 (a 9 x 9 exponent)
        let params = PlantParams {
            lambda: Matrix::<3>::identity(),
            mu: Matrix::<3>::identity() * 1e30,
            f_g: Vector::<3>::zeros(),
        };
        let mut p = Plant::new(params, Vector::<3>::zeros(), Vector::<3>::zeros()).unwrap();
        p.step(&Vector::<3>::zeros(), &Vector::<3>::zeros(), 1.0);
        assert!(p.x.iter().all(|x| x.is_nan()));
        // RK4 sub-steps: friction and a 1e300 s step
        let env = Environment {
            coulomb: 1.0,
            v_s: 1e-3,
            wall: None,
        };
        let mut p = plant1(1.0, 1.0, 0.0).with_environment(env).unwrap();
        p.step(&f, &zero, 1e300);
        assert!(p.x[0].is_nan() && p.v[0].is_nan());
        // a step of 99 s is still integrated (990 000 sub-steps)
        let mut p = plant1(1.0, 1.0, 0.0).with_environment(env).unwrap();
        p.step(&f, &zero, 0.99 * MAX_SUBSTEPS * MAX_SUBSTEP);
        assert!(p.x[0].is_finite() && p.v[0].is_finite());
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

    fn with_env(coulomb: f64, wall: Option<Wall>) -> Plant<1> {
        plant1(10.0, 0.3, 1.0)
            .with_environment(Environment {
                coulomb,
                v_s: 1e-3,
                wall,
            })
            .unwrap()
    }

    #[test]
    fn without_an_environment_the_plant_is_exact_as_before() {
        let mut a = plant1(10.0, 0.8, 1.0);
        let mut b = plant1(10.0, 0.8, 1.0)
            .with_environment(Environment::default())
            .unwrap();
        let f = Vector::<1>::new(4.0);
        for _ in 0..100 {
            a.step(&f, &f, 0.01);
            b.step(&f, &f, 0.01);
        }
        assert_eq!((a.x, a.v), (b.x, b.v));
    }

    #[test]
    fn friction_and_wall_keep_the_energy_balance() {
        // energy in (actuator, external force) = energy kept (kinetic + wall spring) +
        // energy dissipated, to the accuracy of the RK4 sub-steps
        let wall = Wall {
            x: 0.55,
            k: 1e4,
            d: 5.0,
        };
        let mut p = with_env(2.0, Some(wall));
        let e0 = p.mechanical_energy();
        let mut gravity = 0.0;
        for k in 0..2000 {
            let f_tau = Vector::<1>::new(30.0 * (k as f64 * 0.01).sin());
            let f_ext = Vector::<1>::new(3.0);
            let x0 = p.x;
            p.step(&f_tau, &f_ext, 0.01);
            gravity += 1.0 * (p.x - x0)[0];
        }
        let kept = p.mechanical_energy() - e0;
        let balance = p.work.actuator + p.work.external - gravity - kept - p.work.dissipated;
        assert!(p.work.contact < 0.0, "the wall took energy: {:?}", p.work);
        assert!(p.work.dissipated > 1.0, "{:?}", p.work);
        assert!(
            balance.abs() < 1e-6 * p.work.dissipated,
            "{balance} {:?}",
            p.work
        );
    }

    #[test]
    fn the_wall_pushes_and_never_pulls() {
        let w = Environment {
            coulomb: 0.0,
            v_s: 1e-3,
            wall: Some(Wall {
                x: 1.0,
                k: 100.0,
                d: 50.0,
            }),
        };
        let f = |x: f64, v: f64| w.contact_force(&Vector::<1>::new(x), &Vector::<1>::new(v))[0];
        assert_eq!(f(0.9, 5.0), 0.0, "no contact");
        assert!((f(1.1, 0.0) + 10.0).abs() < 1e-12, "spring");
        assert!((f(1.1, 1.0) + 60.0).abs() < 1e-12, "spring and damper");
        assert_eq!(f(1.1, -1.0), 0.0, "leaving faster than the spring: no pull");
    }

    #[test]
    fn coulomb_friction_stops_a_sliding_robot() {
        let mut p = with_env(2.0, None);
        p.v = Vector::<1>::new(1.0);
        // 2 N on 10 kg: stopped after about 5 s, and stays stopped
        for _ in 0..700 {
            p.step(&Vector::<1>::new(1.0), &Vector::<1>::zeros(), 0.01);
        }
        assert!(p.v[0].abs() < 1e-3, "{}", p.v[0]);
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
