//! A pose impedance with the tank, joint torques out (docs/controller.md
//! §19): the flange's pose follows `Lambda_d(t) dv' + D_d(t) dv + g(xi;
//! K_d(t)) = F_ext` on SE(3) ([`crate::pose`]), from what a
//! torque-controlled arm gives a 1 kHz loop (`q`, `q'`, the flange's pose
//! and Jacobian, `M`, `C q'`, `g`, a sensed wrench). The controller
//! computes the operational space itself; the redundant joints get a
//! posture spring-damper and a joint-limit spring through the dynamically
//! consistent null-space projector; the torque is clamped to the arm's
//! bounds and rate.
//!
//! The tank books `V_c = 1/2 dv^T Lambda_c dv + 1/2 xi^T K_c xi` from the
//! measured states (§5), and the valve lets through as much of the
//! time-varying part as the tank can pay (§6). Without a tank (the
//! conventional controller) the desired impedance is applied as it is, and
//! its storage `1/2 dv^T Lambda_d dv + 1/2 xi^T K_d xi` is what the margin
//! measures.

use crate::config::{ConfigError, TankParams};
use crate::elementary;
use crate::limits::{JointLimitSpring, TorqueLimits};
use crate::message;
use crate::pose::{Pose, PoseError};
use crate::{Matrix, Vector};
use nalgebra::{
    Cholesky, Matrix6, Quaternion, SMatrix, SymmetricEigen, UnitQuaternion, Vector3, Vector6,
};

/// What the controller is told at one sample: the arm's state and model,
/// the sensed wrench, and the reference with its impedance.
#[derive(Clone, Copy, Debug)]
pub struct PoseSample<const J: usize> {
    pub t: f64,
    pub q: Vector<J>,
    pub dq: Vector<J>,
    /// The flange's pose in the base frame.
    pub pose: Pose,
    /// The flange's Jacobian (6 x J): linear rows, then angular.
    pub jacobian: SMatrix<f64, 6, J>,
    /// `M(q)`, `C(q, q') q'`, `g(q)`.
    pub mass: Matrix<J>,
    pub coriolis: Vector<J>,
    pub gravity: Vector<J>,
    /// The external wrench on the flange, `[force; torque]`, base frame.
    pub wrench: Vector6<f64>,
    /// The goal pose, its twist and twist rate (base frame).
    pub goal: Pose,
    pub goal_twist: Vector6<f64>,
    pub goal_accel: Vector6<f64>,
    /// The whole desired impedance at `t`: `Lambda_d`, `D_d`, `K_d` (6 x 6).
    pub lambda_d: Matrix6<f64>,
    pub d_d: Matrix6<f64>,
    pub k_d: Matrix6<f64>,
    /// The null space's posture.
    pub posture: Vector<J>,
    /// `J' q'`, where the arm's model gives it (libfranka does not): else
    /// it is estimated from the Jacobian's change since the last sample.
    pub jacobian_rate_dq: Option<Vector6<f64>>,
}

/// The controller's parameters.
#[derive(Clone, Copy, Debug)]
pub struct PoseConfig<const J: usize> {
    /// The constant impedance the tank books (eq. 22): `Lambda_c`, `D_c`, `K_c`.
    pub lambda_c: Matrix6<f64>,
    pub d_c: Matrix6<f64>,
    pub k_c: Matrix6<f64>,
    /// `None`: the conventional controller, no tank.
    pub tank: Option<TankParams>,
    /// The posture's joint stiffness and damping in the null space.
    pub k_ns: f64,
    pub d_ns: f64,
    /// The smallest realised eigenvalue of `Lambda_d`, as a fraction of
    /// `Lambda_c`'s smallest.
    pub inertia_floor: f64,
    pub torque: Option<TorqueLimits<J>>,
    pub joint_limits: Option<JointLimitSpring<J>>,
    /// Reference shaping, as Mayr's and franka_ros's controllers filter
    /// their goal and stiffness (§19); 0 turns each off.
    /// `goal_filter` (rad/s): the goal used is a critically damped
    /// second-order follower of the given one, with the given twist and
    /// twist rate fed forward, so a smooth goal passes unchanged and a jump
    /// (a new goal) is approached smoothly, without a jump of the twist.
    pub goal_filter: f64,
    /// `impedance_filter` (s): `K_d` and `D_d` through a first-order
    /// filter with this time constant.
    pub impedance_filter: f64,
    /// The model-error observer's gain (§13 on SE(3); 0: off, 0.5 with a
    /// robot in the loop): the flange's twist rate is measured against what
    /// the arm's model predicted under the applied torque, and the estimate
    /// is cancelled in the next wrench.
    pub model_error_gain: f64,
}

/// Why a sample gets no torque.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PoseFailure {
    /// `M` is not positive definite, or `J M^-1 J^T` is singular.
    Singular { t: f64 },
    /// An input is not finite.
    NotFinite { t: f64 },
}

/// What a commit keeps for the next sample's books (serializable with the
/// feature `serde`, to save and restore a controller).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PoseMemory<const J: usize> {
    t: f64,
    e_p: Vector3<f64>,
    dv: Vector6<f64>,
    wrench: Vector6<f64>,
    storage: f64,
    tank: f64,
    jacobian: SMatrix<f64, 6, J>,
    tau: Vector<J>,
    port_work: f64,
    w0: f64,
    /// The goal, to tell a jump of it from its motion.
    goal: Pose,
    goal_twist: Vector6<f64>,
    goal_accel: Vector6<f64>,
    reference_energy: f64,
    /// The posture the null space pulled toward (its anchor), and what its
    /// moves cost since the start.
    anchor: Vector<J>,
    posture_energy: f64,
    /// The stiffness and damping the impedance filter passed.
    k_d: Matrix6<f64>,
    d_d: Matrix6<f64>,
    /// The measured twist, the twist rate the model predicted under the
    /// applied torque, and the model error's estimate (with the observer).
    twist: Vector6<f64>,
    expected: Vector6<f64>,
    model_error: Vector6<f64>,
}

/// The goal and the impedance a step uses, after the reference shaping.
struct Shaped {
    goal: Pose,
    goal_twist: Vector6<f64>,
    goal_accel: Vector6<f64>,
    k_d: Matrix6<f64>,
    d_d: Matrix6<f64>,
}

/// A goal farther than this (m, or rad) from where its twist and twist rate
/// took it since the last sample has jumped (§19): a new goal at runtime.
const GOAL_JUMP: f64 = 1e-6;

/// One evaluation: the torque, the wrench it applies, and the books.
#[derive(Clone, Copy, Debug)]
pub struct PoseStep<const J: usize> {
    pub tau: Vector<J>,
    /// The task wrench `F` before the null space and the clamps.
    pub wrench: Vector6<f64>,
    /// The spring's coordinates `xi = [e_p; 2 eps]`.
    pub error: Vector6<f64>,
    /// `T` (0 without a tank), the valve (1 without), the recovery damping.
    pub tank: f64,
    pub valve: f64,
    pub recovery: f64,
    /// The tank the plan predicts for the next sample (0 without a tank).
    pub predicted: f64,
    /// The port's work and the goal's jumps less the storage's increase
    /// since the start.
    pub passivity_margin: f64,
    /// What the goal's jumps added to the storage since the start (< 0:
    /// took), and whether it jumped at this sample.
    pub reference_energy: f64,
    pub goal_jumped: bool,
    /// The posture the null space pulls toward now: the requested one, or
    /// as far toward it as the tank could pay (§19).
    pub posture: Vector<J>,
    /// What moving the posture put into its spring since the start (paid
    /// by the tank; < 0: returned to it).
    pub posture_energy: f64,
    /// Whether a torque bound or the rate clamped the torque.
    pub clamped: bool,
    /// The model error's estimate: the flange's twist rate beyond what the
    /// model predicted (0 without the observer).
    pub model_error: Vector6<f64>,
    memory: PoseMemory<J>,
}

impl<const J: usize> PoseStep<J> {
    /// The goal the controller used (after the reference shaping).
    pub fn goal(&self) -> Pose {
        self.memory.goal
    }

    /// The stiffness `K_d` the controller used (after the impedance filter).
    pub fn k_d(&self) -> Matrix6<f64> {
        self.memory.k_d
    }
}

/// A pose impedance controller, with a tank or without.
#[derive(Clone, Debug)]
pub struct PoseController<const J: usize> {
    cfg: PoseConfig<J>,
    lambda_c: Cholesky<f64, nalgebra::Const<6>>,
    floor: f64,
    memory: Option<PoseMemory<J>>,
}

/// The largest recovery damping, as a fraction of the error velocity taken
/// out per step (`1/2`: half of it).
const RECOVERY_MAX: f64 = 0.5;

/// `exp(w)`: the rotation by `|w|` about `w`.
/// (With the elementary functions, not nalgebra's, which call the
/// platform's C library: the same bits on every platform.)
fn rotation(w: &Vector3<f64>) -> UnitQuaternion<f64> {
    let angle = elementary::sqrt(w.norm_squared());
    if angle == 0.0 {
        return UnitQuaternion::identity();
    }
    let (s, c) = elementary::sin_cos(0.5 * angle);
    let v = w * (s / angle);
    UnitQuaternion::new_unchecked(Quaternion::new(c, v.x, v.y, v.z))
}

/// `log(q)`: the rotation vector of the shorter of `q`'s two rotations.
fn rotation_vector(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (w, v) = if q.w < 0.0 {
        (-q.w, -q.imag())
    } else {
        (q.w, q.imag())
    };
    let n = elementary::sqrt(v.norm_squared());
    if n == 0.0 {
        return Vector3::zeros();
    }
    v * (2.0 * elementary::atan2(n, w) / n)
}

/// Where the arm and the goal are predicted a step `h` on: each twist rate
/// held (the arm's `a`, the goal's `a_d`), rotations by their mean angular
/// velocity.
fn ahead(pose: &Pose, twist: &Vector6<f64>, accel: &Vector6<f64>, h: f64) -> Pose {
    let lin = |v: &Vector6<f64>| Vector3::new(v[0], v[1], v[2]);
    let ang = |v: &Vector6<f64>| Vector3::new(v[3], v[4], v[5]);
    Pose {
        position: pose.position + lin(twist) * h + lin(accel) * (0.5 * h * h),
        orientation: rotation(&(ang(twist) * h + ang(accel) * (0.5 * h * h))) * pose.orientation,
    }
}

impl<const J: usize> PoseController<J> {
    pub fn new(cfg: PoseConfig<J>) -> Result<Self, ConfigError> {
        let lambda_c = Cholesky::new(cfg.lambda_c).ok_or_else(|| {
            ConfigError::new("Lambda_c", message!("must be symmetric positive definite"))
        })?;
        for (name, m) in [("D_c", &cfg.d_c), ("K_c", &cfg.k_c)] {
            if SymmetricEigen::new((m + m.transpose()) * 0.5)
                .eigenvalues
                .min()
                < -1e-12
            {
                return Err(ConfigError::new(
                    name,
                    message!("must be positive semi-definite"),
                ));
            }
        }
        if let Some(t) = cfg.tank {
            if !(t.t_min > 0.0 && t.t_max > t.t_min && (0.0..=t.t_max).contains(&t.t_0)) {
                return Err(ConfigError::new(
                    "T_min",
                    message!("needs 0 < T_min < T_max and T_0 in [0, T_max]"),
                ));
            }
        }
        if !(0.0..=1.0).contains(&cfg.model_error_gain) {
            return Err(ConfigError::new(
                "model_error_gain",
                message!("must be in [0, 1] (0: off; 0.5 with a robot in the loop)"),
            ));
        }
        for (name, v) in [
            ("goal_filter", cfg.goal_filter),
            ("impedance_filter", cfg.impedance_filter),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ConfigError::new(
                    name,
                    message!("must be finite and >= 0 (0: off)"),
                ));
            }
        }
        let floor = cfg.inertia_floor * SymmetricEigen::new(cfg.lambda_c).eigenvalues.min();
        Ok(Self {
            cfg,
            lambda_c,
            floor,
            memory: None,
        })
    }

    /// `Lambda_d` with no eigenvalue below the floor (§4).
    /// (Where every eigenvalue is above the floor, which a Cholesky factor
    /// of `Lambda_d - floor I` shows at a fraction of an eigensolver's
    /// cost, that is `Lambda_d`'s symmetric part itself.)
    fn floored(&self, lambda_d: &Matrix6<f64>) -> Matrix6<f64> {
        let sym = (lambda_d + lambda_d.transpose()) * 0.5;
        if Cholesky::new(sym - Matrix6::identity() * self.floor).is_some() {
            return sym;
        }
        let mut eig = SymmetricEigen::new(sym);
        eig.eigenvalues.apply(|l| *l = l.max(self.floor));
        eig.recompose()
    }

    /// The storage of a pose error and twist error under `(lambda, k)`.
    fn storage(
        lambda: &Matrix6<f64>,
        k: &Matrix6<f64>,
        error: &PoseError,
        dv: &Vector6<f64>,
    ) -> f64 {
        0.5 * dv.dot(&(lambda * dv)) + error.potential(k)
    }

    /// The port's work over a step from `(e_p, dv)` to `(e_p1, dv1)` under a
    /// held `wrench`: exact for the translation, the trapezoid for the
    /// rotation (§18).
    fn port(
        wrench: &Vector6<f64>,
        e_p: &Vector3<f64>,
        dv: &Vector6<f64>,
        e_p1: &Vector3<f64>,
        dv1: &Vector6<f64>,
        h: f64,
    ) -> f64 {
        let de = e_p1 - e_p;
        let rotated = (dv.fixed_rows::<3>(3) + dv1.fixed_rows::<3>(3)) * (0.5 * h);
        wrench.fixed_rows::<3>(0).dot(&de) + wrench.fixed_rows::<3>(3).dot(&rotated)
    }

    /// The goal and the impedance shaped (§19): the goal used follows the
    /// given one as `a = a_g + 2 w (v_g - v) + w^2 (x_g - x)`, held over
    /// each step as the books assume, so the goal used never jumps; `K_d`,
    /// `D_d` move toward the given ones by `1 - exp(-dt/tau)` of the way at
    /// each sample.
    fn shaped(&self, s: &PoseSample<J>) -> Shaped {
        let mut out = Shaped {
            goal: s.goal,
            goal_twist: s.goal_twist,
            goal_accel: s.goal_accel,
            k_d: s.k_d,
            d_d: s.d_d,
        };
        let Some(m) = self.memory.as_ref() else {
            return out;
        };
        let dt = s.t - m.t;
        let w = self.cfg.goal_filter;
        if w > 0.0 {
            let goal = ahead(&m.goal, &m.goal_twist, &m.goal_accel, dt);
            let twist = m.goal_twist + m.goal_accel * dt;
            let off_p = s.goal.position - goal.position;
            let off_r = rotation_vector(&(s.goal.orientation * goal.orientation.inverse()));
            let off = Vector6::new(off_p.x, off_p.y, off_p.z, off_r.x, off_r.y, off_r.z);
            out.goal = goal;
            out.goal_twist = twist;
            out.goal_accel = s.goal_accel + (s.goal_twist - twist) * (2.0 * w) + off * (w * w);
        }
        let tau = self.cfg.impedance_filter;
        if tau > 0.0 {
            let a = -elementary::exp_m1(-dt / tau);
            out.k_d = m.k_d + (s.k_d - m.k_d) * a;
            out.d_d = m.d_d + (s.d_d - m.d_d) * a;
        }
        out
    }

    /// The torque for the next step of (at most) `h`, and the books of the
    /// step that ended at `s`.
    pub fn evaluate(&self, s: &PoseSample<J>, h: f64) -> Result<PoseStep<J>, PoseFailure> {
        let finite =
            s.q.iter()
                .chain(s.dq.iter())
                .chain(s.jacobian.iter())
                .chain(s.mass.iter())
                .chain(s.coriolis.iter())
                .chain(s.gravity.iter())
                .chain(s.wrench.iter())
                .chain(s.goal_twist.iter())
                .chain(s.goal_accel.iter())
                .chain(s.lambda_d.iter())
                .chain(s.d_d.iter())
                .chain(s.k_d.iter())
                .chain(s.posture.iter())
                .chain(s.pose.position.iter())
                .chain(s.goal.position.iter())
                .all(|x| x.is_finite());
        if !(finite && h >= 0.0 && h.is_finite()) {
            return Err(PoseFailure::NotFinite { t: s.t });
        }
        let r = self.shaped(s);
        let singular = PoseFailure::Singular { t: s.t };
        // the operational space, from the arm's model
        let m_inv = Cholesky::new(s.mass).ok_or(singular)?.inverse();
        let lambda = Cholesky::new(s.jacobian * m_inv * s.jacobian.transpose())
            .ok_or(singular)?
            .inverse();
        let j_bar = m_inv * s.jacobian.transpose() * lambda;
        let prev = self.memory.as_ref();
        let dt = prev.map_or(0.0, |m| s.t - m.t);
        let jdot_dq = match (s.jacobian_rate_dq, prev) {
            (Some(given), _) => given,
            (None, Some(m)) if dt > 0.0 => (s.jacobian - m.jacobian) * s.dq / dt,
            _ => Vector6::zeros(),
        };
        let bias = lambda * (s.jacobian * m_inv * s.coriolis - jdot_dq);
        let task_gravity = j_bar.transpose() * s.gravity;
        let null_space = Matrix::<J>::identity() - s.jacobian.transpose() * j_bar.transpose();

        // the error and the storage
        let twist = s.jacobian * s.dq;
        // the model error (§13): the twist's mean rate over the step that
        // ended against the model's prediction; below rounding it is none
        let gain = self.cfg.model_error_gain;
        let model_error = match prev {
            Some(m) if gain > 0.0 && dt > 0.0 => {
                let mut d = (twist - m.twist) / dt - m.expected;
                if d.amax() <= 1e-6 * (1.0 + m.expected.amax()) {
                    d = Vector6::zeros();
                }
                m.model_error + (d - m.model_error) * gain
            }
            Some(m) => m.model_error,
            None => Vector6::zeros(),
        };
        let observed = gain > 0.0;
        let dv = twist - r.goal_twist;
        let error = PoseError::new(&s.pose, &r.goal);
        let e_p = error.position;
        let tank_on = self.cfg.tank.is_some();
        // the desired inertia as realised (§4), for the storage without a
        // tank and for the open valve's acceleration
        let lambda_d = self.floored(&s.lambda_d);
        let (lam, k) = if tank_on {
            (self.cfg.lambda_c, self.cfg.k_c)
        } else {
            (lambda_d, r.k_d)
        };
        let storage = Self::storage(&lam, &k, &error, &dv);

        // 1. the books of the step that ended here, as if the goal had moved
        // as its twist said: a jump of it (a new goal) changes the storage
        // at once, which is booked as reference_energy, not charged to the
        // tank (§14 on SE(3))
        let (tank, port_work, w0, reference_energy, goal_jumped) = match (prev, self.cfg.tank) {
            (None, t) => {
                let t0 = t.map_or(0.0, |t| t.t_0);
                (t0, 0.0, storage + t0, 0.0, false)
            }
            (Some(m), t) => {
                let assumed = ahead(&m.goal, &m.goal_twist, &m.goal_accel, dt);
                let jumped = (assumed.position - r.goal.position).norm() > GOAL_JUMP
                    || rotation_vector(&(assumed.orientation.inverse() * r.goal.orientation))
                        .norm()
                        > GOAL_JUMP;
                let (e_p_booked, dv_booked, storage_booked) = if jumped {
                    let error = PoseError::new(&s.pose, &assumed);
                    let dv = twist - (m.goal_twist + m.goal_accel * dt);
                    (error.position, dv, Self::storage(&lam, &k, &error, &dv))
                } else {
                    (e_p, dv, storage)
                };
                let port = Self::port(&m.wrench, &m.e_p, &m.dv, &e_p_booked, &dv_booked, dt);
                let tank = t.map_or(0.0, |t| {
                    (m.tank + port - (storage_booked - m.storage)).min(t.t_max)
                });
                let jump = storage - storage_booked;
                (
                    tank,
                    m.port_work + port,
                    m.w0,
                    m.reference_energy + jump,
                    jumped,
                )
            }
        };

        // the posture's spring 1/2 k_ns |q - a|^2 stores what a move of its
        // anchor a puts in at the sample: the tank pays it, and the anchor
        // moves toward the requested posture as far as the tank can pay
        let (anchor, posture_cost) = self.posture(s, prev.map(|m| &m.anchor), tank);
        let tank = match self.cfg.tank {
            Some(t) => (tank - posture_cost).min(t.t_max),
            None => tank,
        };
        let posture_energy = prev.map_or(0.0, |m| m.posture_energy) + posture_cost;

        // 2. the error accelerations of the constant and the desired impedance
        let closed = self
            .lambda_c
            .solve(&(s.wrench - self.cfg.d_c * dv - error.gradient(&self.cfg.k_c)));
        let open = Cholesky::new(lambda_d)
            .ok_or(singular)?
            .solve(&(s.wrench - r.d_d * dv - error.gradient(&r.k_d)));
        // what the arm is told besides the error acceleration: the null
        // space's torque (gravity, posture, joint limits)
        let mut null_torque = s.gravity - (s.q - anchor) * self.cfg.k_ns - s.dq * self.cfg.d_ns;
        if let Some(spring) = &self.cfg.joint_limits {
            null_torque -= spring.gradient(&s.q);
        }
        let null_part = null_space * null_torque;
        // with the observer the model is asked for the acceleration less the
        // model error it will add
        let wrench_for = |e_dd: &Vector6<f64>| {
            let asked = if observed {
                r.goal_accel + e_dd - model_error
            } else {
                r.goal_accel + e_dd
            };
            lambda * asked + bias + task_gravity - s.wrench
        };
        // the twist rate the model predicts under a torque
        let model_accel = |tau: &Vector<J>| {
            s.jacobian * m_inv * (tau + s.jacobian.transpose() * s.wrench - s.coriolis - s.gravity)
                + jdot_dq
        };
        let clamp = |commanded: Vector<J>| match &self.cfg.torque {
            None => commanded,
            Some(l) => l.clamp(prev.map(|m| &m.tau), &commanded, dt),
        };
        // the error acceleration the arm will have under the clamped torque
        // (with the model as told): the valve plans for what is applied
        let realised = |e_dd: &Vector6<f64>| {
            let tau = clamp(s.jacobian.transpose() * wrench_for(e_dd) + null_part);
            if self.cfg.torque.is_none() {
                return *e_dd;
            }
            if observed {
                model_accel(&tau) + model_error - r.goal_accel
            } else {
                model_accel(&tau) - r.goal_accel
            }
        };
        let predict = |commanded: &Vector6<f64>| {
            let e_dd = realised(commanded);
            let accel = r.goal_accel + e_dd;
            let pose1 = ahead(&s.pose, &twist, &accel, h);
            let goal1 = ahead(&r.goal, &r.goal_twist, &r.goal_accel, h);
            let dv1 = dv + e_dd * h;
            let error1 = PoseError::new(&pose1, &goal1);
            let storage1 = Self::storage(&self.cfg.lambda_c, &self.cfg.k_c, &error1, &dv1);
            tank + Self::port(&s.wrench, &e_p, &dv, &error1.position, &dv1, h)
                - (storage1 - storage)
        };
        let blend = |v: f64| closed * (1.0 - v) + open * v;
        // the valve, the recovery damping, the error acceleration they
        // command and the tank predicted for it (the search's last value)
        let (valve, recovery, e_dd, predicted) = match self.cfg.tank {
            None => (1.0, 0.0, open, 0.0),
            Some(t) => {
                // with a rate limit the torque cannot leave the open valve's
                // at once: keep what the tank force may draw meanwhile
                // (its power times the slew's duration)
                let reserve = match &self.cfg.torque {
                    Some(l) if l.rate > 0.0 => {
                        let f_w = self.cfg.lambda_c * (open - closed);
                        let slew =
                            (s.jacobian.transpose() * (lambda * (open - closed))).amax() / l.rate;
                        f_w.dot(&dv).max(0.0) * slew
                    }
                    _ => 0.0,
                };
                let need = t.t_min + reserve;
                let at_open = predict(&open);
                if at_open >= need || h == 0.0 {
                    (1.0, 0.0, open, at_open)
                } else if predict(&closed) >= need {
                    let (mut lo, mut hi, mut at_lo) = (0.0, 1.0, None);
                    for _ in 0..40 {
                        let mid = 0.5 * (lo + hi);
                        let at = predict(&blend(mid));
                        if at >= need {
                            (lo, at_lo) = (mid, Some(at));
                        } else {
                            hi = mid;
                        }
                    }
                    let e_dd = blend(lo);
                    (lo, 0.0, e_dd, at_lo.unwrap_or_else(|| predict(&e_dd)))
                } else {
                    // even a closed valve overdraws: damp the error's motion
                    // until it does not (§13), at most by RECOVERY_MAX
                    let damped = |b: f64| closed - dv * (2.0 * b / h);
                    let (mut lo, mut hi) = (0.0, RECOVERY_MAX);
                    let mut at_hi = predict(&damped(hi));
                    if at_hi >= need {
                        for _ in 0..40 {
                            let mid = 0.5 * (lo + hi);
                            let at = predict(&damped(mid));
                            if at >= need {
                                (hi, at_hi) = (mid, at);
                            } else {
                                lo = mid;
                            }
                        }
                    }
                    (0.0, hi, damped(hi), at_hi)
                }
            }
        };

        // 3. the wrench, the joint torques with the null space, the clamps
        let wrench = wrench_for(&e_dd);
        let commanded = s.jacobian.transpose() * wrench + null_part;
        let tau = clamp(commanded);
        if tau.iter().any(|x| !x.is_finite()) {
            return Err(PoseFailure::NotFinite { t: s.t });
        }
        let clamped = tau != commanded;
        let w = storage + tank;
        Ok(PoseStep {
            tau,
            wrench,
            error: error.coordinates(),
            tank,
            valve,
            recovery,
            predicted,
            passivity_margin: port_work + reference_energy - (w - w0) - posture_energy,
            reference_energy,
            goal_jumped,
            posture: anchor,
            posture_energy,
            model_error,
            clamped,
            memory: PoseMemory {
                t: s.t,
                e_p,
                dv,
                wrench: s.wrench,
                storage,
                tank,
                jacobian: s.jacobian,
                tau,
                port_work,
                w0,
                goal: r.goal,
                goal_twist: r.goal_twist,
                goal_accel: r.goal_accel,
                reference_energy,
                anchor,
                posture_energy,
                k_d: r.k_d,
                d_d: r.d_d,
                twist,
                expected: if observed {
                    model_accel(&tau)
                } else {
                    Vector6::zeros()
                },
                model_error,
            },
        })
    }

    /// The posture's anchor for this sample and what moving it there costs:
    /// `1/2 k_ns (|q - a'|^2 - |q - a|^2)` at the measured `q`. With a tank,
    /// `a' = a + beta (q_ns - a)` with the largest `beta` in [0, 1] that
    /// leaves the tank at `T_min` or above (or takes nothing from it, when it
    /// is below); without one, the requested posture.
    fn posture(
        &self,
        s: &PoseSample<J>,
        anchor: Option<&Vector<J>>,
        tank: f64,
    ) -> (Vector<J>, f64) {
        let Some(a) = anchor else {
            return (s.posture, 0.0);
        };
        let k = self.cfg.k_ns;
        let d = s.posture - a;
        let (dd, pull) = (d.norm_squared(), (s.q - a).dot(&d));
        // cost(beta) = k (beta^2 |d|^2 / 2 - beta (q - a).d)
        let cost = |beta: f64| k * (0.5 * beta * beta * dd - beta * pull);
        let beta = match self.cfg.tank {
            Some(t) if k > 0.0 && dd > 0.0 && cost(1.0) > (tank - t.t_min).max(0.0) => {
                let budget = (tank - t.t_min).max(0.0);
                // the larger root of cost(beta) = budget
                ((k * pull + elementary::sqrt(k * k * pull * pull + 2.0 * k * dd * budget))
                    / (k * dd))
                    .clamp(0.0, 1.0)
            }
            _ => 1.0,
        };
        (a + d * beta, cost(beta))
    }

    /// Accept an evaluation: its torque is now held.
    pub fn commit(&mut self, step: &PoseStep<J>) {
        self.memory = Some(step.memory);
    }

    /// Accept an evaluation whose torque the arm does not get: it holds
    /// `applied` over the next step instead (a loop that passes the torque
    /// on a step late, as a Jacobi co-simulation master does). The books
    /// are the evaluation's; the next torque's rate is limited from
    /// `applied`, the torque the arm holds.
    pub fn commit_applied(&mut self, step: &PoseStep<J>, applied: &Vector<J>) {
        let mut memory = step.memory;
        memory.tau = *applied;
        self.memory = Some(memory);
    }

    /// What the controller remembers (`None` before its first commit).
    pub fn state(&self) -> Option<PoseMemory<J>> {
        self.memory
    }

    /// Restores what [`Self::state`] returned.
    pub fn set_state(&mut self, state: Option<PoseMemory<J>>) {
        self.memory = state;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Unit;
    use std::vec::Vec;

    const J: usize = 7;

    fn config(tank: bool) -> PoseConfig<J> {
        let lambda_c = Matrix6::from_diagonal(&Vector6::new(2.0, 2.0, 2.0, 0.05, 0.05, 0.05));
        PoseConfig {
            lambda_c,
            d_c: lambda_c * 10.0,
            k_c: lambda_c * 300.0,
            tank: tank.then_some(TankParams {
                t_max: 20.0,
                t_min: 0.1,
                t_0: 1.0,
            }),
            k_ns: 10.0,
            d_ns: 2.0,
            inertia_floor: 0.1,
            torque: None,
            joint_limits: None,
            goal_filter: 0.0,
            impedance_filter: 0.0,
            model_error_gain: 0.0,
        }
    }

    fn sample(cfg: &PoseConfig<J>, offset: f64) -> PoseSample<J> {
        let jacobian = SMatrix::<f64, 6, J>::from_fn(|i, j| {
            ((i * 3 + j * 5) % 7) as f64 * 0.1 - 0.2 + if i == j { 1.0 } else { 0.0 }
        });
        let a = Matrix::<J>::from_fn(|i, j| ((i + 2 * j) % 5) as f64 * 0.05);
        let pose = Pose {
            position: Vector3::new(0.4, 0.1, 0.5),
            orientation: UnitQuaternion::from_axis_angle(
                &Unit::new_normalize(Vector3::new(0.2, 1.0, 0.1)),
                0.8,
            ),
        };
        let mut goal = pose;
        goal.position.x += offset;
        PoseSample {
            t: 0.0,
            q: Vector::<J>::from_fn(|i, _| 0.1 * i as f64),
            dq: Vector::<J>::zeros(),
            pose,
            jacobian,
            mass: a * a.transpose() + Matrix::<J>::identity(),
            coriolis: Vector::<J>::zeros(),
            gravity: Vector::<J>::from_fn(|i, _| 3.0 - i as f64),
            wrench: Vector6::zeros(),
            goal,
            goal_twist: Vector6::zeros(),
            goal_accel: Vector6::zeros(),
            lambda_d: cfg.lambda_c,
            d_d: cfg.d_c,
            k_d: cfg.k_c,
            posture: Vector::<J>::from_fn(|i, _| 0.1 * i as f64),
            jacobian_rate_dq: None,
        }
    }

    /// At rest at its goal, in its posture, the arm is held against gravity
    /// and nothing else; the tank keeps `T_0`.
    #[test]
    fn at_rest_at_the_goal_it_holds_gravity() {
        let cfg = config(true);
        let c = PoseController::new(cfg).unwrap();
        let s = sample(&cfg, 0.0);
        let step = c.evaluate(&s, 1e-3).unwrap();
        assert!(
            (step.tau - s.gravity).amax() < 1e-9,
            "{}",
            step.tau - s.gravity
        );
        assert_eq!((step.tank, step.valve), (1.0, 1.0));
    }

    /// A move of the posture is paid by the tank: what its spring gains at
    /// the sample leaves the tank, and with too little in the tank the
    /// anchor moves only as far as the tank can pay, never below `T_min`.
    #[test]
    fn the_tank_pays_for_moving_the_posture() {
        let mut cfg = config(true);
        let t_min = 0.1;
        cfg.tank = Some(TankParams {
            t_max: 20.0,
            t_min,
            t_0: t_min + 0.01,
        });
        let mut c = PoseController::new(cfg).unwrap();
        let mut s = sample(&cfg, 0.0);
        let first = c.evaluate(&s, 1e-3).unwrap();
        c.commit(&first);
        assert_eq!((first.posture, first.posture_energy), (s.posture, 0.0));
        // a new posture 0.1 rad away on every joint: 1/2 k 7 (0.1)^2 = 0.35 J
        // asked, 0.01 J in the tank above T_min
        s.t = 1e-3;
        s.posture.add_scalar_mut(0.1);
        let step = c.evaluate(&s, 1e-3).unwrap();
        let beta = (step.posture[0] - first.posture[0]) / 0.1;
        let expected = (2.0 * 0.01 / (cfg.k_ns * 7.0 * 0.01)).sqrt();
        assert!((beta - expected).abs() < 1e-9, "{beta} {expected}");
        assert!((step.posture_energy - 0.01).abs() < 1e-12);
        assert!((step.tank - t_min).abs() < 1e-12, "{}", step.tank);
        assert!(step.passivity_margin.abs() < 1e-12);
        // without a tank the posture moves at once; its spring's gain is
        // counted as generated
        let mut conventional = PoseController::new(config(false)).unwrap();
        let mut s0 = sample(&cfg, 0.0);
        let first = conventional.evaluate(&s0, 1e-3).unwrap();
        conventional.commit(&first);
        s0.t = 1e-3;
        s0.posture.add_scalar_mut(0.1);
        let step = conventional.evaluate(&s0, 1e-3).unwrap();
        assert_eq!(step.posture, s0.posture);
        assert!((step.posture_energy - 0.35).abs() < 1e-12);
        assert!((step.passivity_margin + 0.35).abs() < 1e-12);
    }

    /// Runs samples of `sample(cfg, 0)` every ms with the goal and `K_d`
    /// `given` at each time; the arm is held where it is.
    fn shaped_run(
        cfg: PoseConfig<J>,
        n: usize,
        given: impl Fn(f64, &mut PoseSample<J>),
    ) -> Vec<PoseStep<J>> {
        let mut c = PoseController::new(cfg).unwrap();
        (0..n)
            .map(|k| {
                let mut s = sample(&cfg, 0.0);
                s.t = k as f64 * 1e-3;
                given(s.t, &mut s);
                let step = c.evaluate(&s, 1e-3).unwrap();
                c.commit(&step);
                step
            })
            .collect()
    }

    /// Without the goal filter a new goal is a jump: detected once, and the
    /// storage it adds (`1/2 k (5 cm)^2`) is booked as reference energy.
    #[test]
    fn an_unfiltered_new_goal_is_booked_as_a_jump() {
        let cfg = config(true);
        let steps = shaped_run(cfg, 50, |t, s| {
            if t >= 0.02 {
                s.goal.position.x += 0.05;
            }
        });
        assert_eq!(steps.iter().filter(|s| s.goal_jumped).count(), 1);
        let expected = 0.5 * cfg.k_c[(0, 0)] * 0.05 * 0.05;
        let booked = steps.last().unwrap().reference_energy;
        assert!((booked - expected).abs() < 1e-12, "{booked}");
    }

    /// With it the goal used moves smoothly to the new one (no jump of its
    /// pose or twist, nothing booked as a jump), and a goal that moves
    /// smoothly with its twist given passes unchanged.
    #[test]
    fn the_goal_filter_approaches_a_new_goal_and_passes_a_smooth_one() {
        let mut cfg = config(true);
        cfg.goal_filter = 10.0;
        let axis = Unit::new_normalize(Vector3::new(0.0, 0.0, 1.0));
        let new = |s: &mut PoseSample<J>| {
            s.goal.position.x += 0.05;
            s.goal.orientation = UnitQuaternion::from_axis_angle(&axis, 0.4) * s.goal.orientation;
        };
        let steps = shaped_run(cfg, 2000, |t, s| {
            if t >= 0.02 {
                new(s)
            }
        });
        let mut target = sample(&cfg, 0.0);
        new(&mut target);
        assert!(steps
            .iter()
            .all(|s| !s.goal_jumped && s.reference_energy == 0.0));
        let largest_move = steps
            .windows(2)
            .map(|w| (w[1].goal().position - w[0].goal().position).norm())
            .fold(0.0, f64::max);
        // a critically damped follower at 10 rad/s: at most w/e of the way per s
        assert!(
            largest_move < 0.05 * 10.0 / core::f64::consts::E * 1e-3 * 1.01,
            "{largest_move}"
        );
        let last = steps.last().unwrap().goal();
        assert!((last.position - target.goal.position).norm() < 1e-5);
        assert!(last.orientation.angle_to(&target.goal.orientation) < 1e-5);
        // a goal moving at 0.1 m/s and 0.5 rad/s, its twist given
        let moving = shaped_run(cfg, 300, |t, s| {
            s.goal.position.y += 0.1 * t;
            s.goal.orientation =
                UnitQuaternion::from_axis_angle(&axis, 0.5 * t) * s.goal.orientation;
            s.goal_twist = Vector6::new(0.0, 0.1, 0.0, 0.0, 0.0, 0.5);
        });
        for (k, step) in moving.iter().enumerate() {
            let mut s = sample(&cfg, 0.0);
            let t = k as f64 * 1e-3;
            s.goal.position.y += 0.1 * t;
            let r = UnitQuaternion::from_axis_angle(&axis, 0.5 * t) * s.goal.orientation;
            assert!((step.goal().position - s.goal.position).norm() < 1e-12);
            assert!(step.goal().orientation.angle_to(&r) < 1e-9);
        }
    }

    /// The impedance filter moves `K_d` toward a new one by `1 - exp(-t/tau)`.
    #[test]
    fn the_impedance_filter_is_first_order() {
        let mut cfg = config(true);
        cfg.impedance_filter = 0.02;
        let k0 = cfg.k_c;
        let steps = shaped_run(cfg, 60, |t, s| {
            if t >= 0.01 {
                s.k_d = k0 * 2.0;
            }
        });
        for (k, step) in steps.iter().enumerate() {
            let t = k as f64 * 1e-3;
            let passed = if t >= 0.01 {
                1.0 - (-(t - 0.01 + 1e-3) / 0.02).exp()
            } else {
                0.0
            };
            let expected = k0 * (1.0 + passed);
            assert!(
                (step.k_d() - expected).amax() < 1e-9,
                "t {t}: {}",
                step.k_d()[(0, 0)]
            );
        }
    }

    /// A torque the arm holds instead of the evaluated one (a Jacobi
    /// master's) is where the next torque's rate limit starts from.
    #[test]
    fn the_rate_limit_starts_from_the_torque_the_arm_held() {
        let mut cfg = config(true);
        cfg.torque = Some(TorqueLimits {
            max: Vector::<J>::repeat(100.0),
            rate: 1000.0,
        });
        let mut c = PoseController::new(cfg).unwrap();
        let mut s = sample(&cfg, 0.0);
        let first = c.evaluate(&s, 1e-3).unwrap();
        let held = first.tau + Vector::<J>::repeat(0.5);
        c.commit_applied(&first, &held);
        s.t = 1e-3;
        let next = c.evaluate(&s, 1e-3).unwrap();
        // at rest at the goal it wants gravity again: 0.5 N m away, 1 N m/ms allowed
        assert!((next.tau - first.tau).amax() < 1e-9);
        // had it held 5 N m more, the limit would leave it 1 N m from there
        let mut c = PoseController::new(cfg).unwrap();
        let mut s = sample(&cfg, 0.0);
        let first = c.evaluate(&s, 1e-3).unwrap();
        c.commit_applied(&first, &(first.tau + Vector::<J>::repeat(5.0)));
        s.t = 1e-3;
        let next = c.evaluate(&s, 1e-3).unwrap();
        assert!((next.tau - (first.tau + Vector::<J>::repeat(4.0))).amax() < 1e-9);
    }

    /// With the desired impedance constant and equal to the constant one,
    /// the tank controller applies what the conventional one does, and the
    /// valve is open.
    #[test]
    fn with_a_constant_impedance_the_tank_changes_nothing() {
        let (with, without) = (config(true), config(false));
        let s = sample(&with, 0.03);
        let a = PoseController::new(with)
            .unwrap()
            .evaluate(&s, 1e-3)
            .unwrap();
        let b = PoseController::new(without)
            .unwrap()
            .evaluate(&s, 1e-3)
            .unwrap();
        assert_eq!(a.valve, 1.0);
        assert!((a.tau - b.tau).amax() < 1e-12);
        // the spring pulls the flange toward the goal (+x)
        assert!(a.wrench[0] > 0.0);
    }
}
