//! The paper's section 5 as a TOML scenario (serde): trajectory, impedance
//! schedule, plant, external force, tank. For an N-DOF run every scalar means
//! that value on every axis (or on the diagonal).

use crate::ConfigError;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use tank_impedance_core::elementary;
use tank_impedance_core::numbers::Human;
use tank_impedance_core::{
    Choice, ControllerConfig, Environment, ForceSensing, Matrix, PlantParams, Sample, TankParams,
    Vector, Wall,
};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub t_end: f64,
    pub dt: f64,
    pub trajectory: Trajectory,
    pub impedance: Impedance,
    pub plant: Plant,
    pub force: Force,
    pub tank: Tank,
    /// Optional: steps vary from one to the next, uniform in `[dt, dt_max]`
    /// (a seeded stream, `dt_seed`); the controller is told `h_max = dt_max`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dt_max: Option<f64>,
    #[serde(default, skip_serializing_if = "is_zero_u64")]
    pub dt_seed: u64,
    /// Optional: the controller's robot model, when it is not the plant.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<Model>,
    /// Optional: a wall the robot can touch; its force is sensed as `F_ext`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall: Option<WallSpec>,
}

fn is_zero_u64(v: &u64) -> bool {
    *v == 0
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

fn default_v_s() -> f64 {
    1e-3
}

fn is_default_v_s(v: &f64) -> bool {
    *v == default_v_s()
}

/// The robot model the controller compensates with (eq. 29).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Model {
    #[serde(rename = "Lambda")]
    pub lambda: f64,
    pub mu: f64,
}

/// A one-sided wall at `x` on every axis (contact while `x_i > x`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallSpec {
    pub x: f64,
    #[serde(rename = "K")]
    pub k: f64,
    #[serde(rename = "D", default)]
    pub d: f64,
}

/// `x_d = amplitude sin(omega t)`, plus `goal_offset` from `goal_time` on.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trajectory {
    pub amplitude: f64,
    pub omega: f64,
    /// Optional: a new goal at runtime. From `goal_time` on, `x_d` is offset
    /// by `goal_offset` (a jump of the reference; docs/controller.md §14).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub goal_offset: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    pub goal_time: f64,
}

/// `value(t) = constant + amplitude sin(omega t)`: the split of eq. (22).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Schedule {
    pub constant: f64,
    pub amplitude: f64,
    pub omega: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Impedance {
    #[serde(rename = "Lambda")]
    pub lambda: Schedule,
    #[serde(rename = "D")]
    pub damping: Schedule,
    #[serde(rename = "K")]
    pub stiffness: Schedule,
    /// Optional: smallest realised desired inertia, as a fraction of `Lambda.constant`.
    #[serde(default = "default_inertia_floor")]
    pub inertia_floor: f64,
}

fn default_inertia_floor() -> f64 {
    ControllerConfig::<1>::DEFAULT_INERTIA_FLOOR
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plant {
    #[serde(rename = "Lambda")]
    pub lambda: f64,
    pub mu: f64,
    #[serde(rename = "F_g")]
    pub f_g: f64,
    /// Optional initial position and velocity (default: at rest at the origin).
    #[serde(default)]
    pub x0: f64,
    #[serde(default)]
    pub v0: f64,
    /// Optional Coulomb friction `F_c tanh(v / v_s)`, N.
    #[serde(rename = "F_c", default, skip_serializing_if = "is_zero")]
    pub f_c: f64,
    #[serde(default = "default_v_s", skip_serializing_if = "is_default_v_s")]
    pub v_s: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ForceKind {
    None,
    Step,
    Random,
}

impl Choice for ForceKind {
    const SET_NAME: &'static str = "ForceKind";
    const SET_DESCRIPTION: &'static str = "External force profile";
    const CHOICES: &'static [Self] = &[ForceKind::None, ForceKind::Step, ForceKind::Random];

    fn name(self) -> &'static str {
        match self {
            ForceKind::None => "none",
            ForceKind::Step => "step",
            ForceKind::Random => "random",
        }
    }

    fn description(self) -> &'static str {
        match self {
            ForceKind::None => "No external force (free motion)",
            ForceKind::Step => "force.magnitude from force.time on",
            ForceKind::Random => {
                "Band-limited random force, RMS force.magnitude, up to force.bandwidth"
            }
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Force {
    pub kind: ForceKind,
    /// Step height, or RMS of the random force, N.
    #[serde(default)]
    pub magnitude: f64,
    /// Step time, s.
    #[serde(default)]
    pub time: f64,
    /// Upper band edge of the random force, Hz.
    #[serde(default = "default_bandwidth")]
    pub bandwidth: f64,
    #[serde(default)]
    pub seed: u64,
    /// Optional: number of sinusoids the random force is made of.
    #[serde(default = "default_components")]
    pub components: u32,
}

fn default_bandwidth() -> f64 {
    1.0
}
fn default_components() -> u32 {
    64
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tank {
    #[serde(rename = "T_max")]
    pub t_max: f64,
    #[serde(rename = "T_min")]
    pub t_min: f64,
    #[serde(rename = "T_0")]
    pub t_0: f64,
}

/// The built-in presets of the paper's section 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// Free motion, `F_ext = 0` (Figs. 3-9).
    Free,
    /// A 5 N step at t = 20 s (Figs. 10-12).
    Step,
    /// Band-limited random force, 5 N RMS up to 1 Hz (Figs. 13-15).
    Random,
}

impl Preset {
    pub const ALL: [Preset; 3] = [Preset::Free, Preset::Step, Preset::Random];

    pub fn name(self) -> &'static str {
        match self {
            Preset::Free => "free",
            Preset::Step => "step",
            Preset::Random => "random",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    pub fn scenario(self) -> Scenario {
        let sched = |constant, amplitude, omega| Schedule {
            constant,
            amplitude,
            omega,
        };
        let kind = match self {
            Preset::Free => ForceKind::None,
            Preset::Step => ForceKind::Step,
            Preset::Random => ForceKind::Random,
        };
        Scenario {
            t_end: 100.0,
            dt: 0.001,
            trajectory: Trajectory {
                amplitude: 10.0,
                omega: 0.1,
                goal_offset: 0.0,
                goal_time: 0.0,
            },
            impedance: Impedance {
                lambda: sched(10.0, 10.0, 0.1),
                damping: sched(1.0, 0.6, 1.0),
                stiffness: sched(12.0, 10.0, 1.0),
                inertia_floor: default_inertia_floor(),
            },
            plant: Plant {
                lambda: 10.0,
                mu: 0.05,
                f_g: 0.0,
                x0: 0.0,
                v0: 0.0,
                f_c: 0.0,
                v_s: default_v_s(),
            },
            force: Force {
                kind,
                magnitude: if kind == ForceKind::None { 0.0 } else { 5.0 },
                time: if kind == ForceKind::Step { 20.0 } else { 0.0 },
                bandwidth: 1.0,
                seed: 0,
                components: default_components(),
            },
            tank: Tank {
                t_max: 20.0,
                t_min: 0.1,
                t_0: 1.0,
            },
            dt_max: None,
            dt_seed: 0,
            model: None,
            wall: None,
        }
    }
}

impl Schedule {
    /// The value at t, eq. (22): the constant part plus [`Schedule::variable`].
    pub fn at(&self, t: f64) -> f64 {
        self.constant + self.variable(t)
    }

    /// The time-varying part at t (the primed matrices of eq. 22).
    pub fn variable(&self, t: f64) -> f64 {
        self.amplitude * elementary::sin(self.omega * t)
    }
}

impl Trajectory {
    /// `(x_d, v_d, a_d)` at t.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let (s, c) = elementary::sin_cos(self.omega * t);
        let (a, w) = (self.amplitude, self.omega);
        let x_d = if self.goal_offset != 0.0 && t >= self.goal_time {
            a * s + self.goal_offset
        } else {
            a * s
        };
        (x_d, a * w * c, -a * w * w * s)
    }
}

/// The reference axis by axis, for the arm experiments and the scenario
/// FMUs: axis `i` follows `offset_i + scale_i A sin(w_i t + phase_i)` with
/// `w_i = omega + i omega_step` (`i` from 0), plus `shift_i b(t)` where `b`
/// is a quintic blend from 0 to 1 over `[shift_time, shift_time +
/// shift_duration]` (zero velocity and acceleration at both ends: a smooth
/// move, no jump), plus the trajectory's `goal_offset` from `goal_time` on (a
/// jump). The default is [`Trajectory::at`] on every axis, bit for bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axes<const N: usize> {
    pub offset: [f64; N],
    pub scale: [f64; N],
    pub phase: [f64; N],
    pub omega_step: f64,
    pub shift: [f64; N],
    pub shift_time: f64,
    pub shift_duration: f64,
}

impl<const N: usize> Default for Axes<N> {
    fn default() -> Self {
        Self {
            offset: [0.0; N],
            scale: [1.0; N],
            phase: [0.0; N],
            omega_step: 0.0,
            shift: [0.0; N],
            shift_time: 0.0,
            shift_duration: 1.0,
        }
    }
}

impl<const N: usize> Axes<N> {
    /// `(b, b', b'')` of the quintic blend at `t`.
    fn blend(&self, t: f64) -> (f64, f64, f64) {
        let d = self.shift_duration;
        if t < self.shift_time {
            (0.0, 0.0, 0.0)
        } else if t >= self.shift_time + d {
            (1.0, 0.0, 0.0)
        } else {
            let u = (t - self.shift_time) / d;
            let u2 = u * u;
            (
                u2 * u * (10.0 - 15.0 * u + 6.0 * u2),
                30.0 * u2 * (1.0 - 2.0 * u + u2) / d,
                60.0 * u * (1.0 - 3.0 * u + 2.0 * u2) / (d * d),
            )
        }
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        let finite = |name: &str, v: &[f64]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(ConfigError::new(name, "must be finite"))
            }
        };
        finite("trajectory.offset", &self.offset)?;
        finite("trajectory.scale", &self.scale)?;
        finite("trajectory.phase", &self.phase)?;
        finite("trajectory.shift", &self.shift)?;
        check(
            "trajectory.omega_step",
            true,
            self.omega_step,
            "a finite number",
        )?;
        check(
            "trajectory.shift_time",
            self.shift_time >= 0.0,
            self.shift_time,
            ">= 0 s",
        )?;
        check(
            "trajectory.shift_duration",
            self.shift_duration > 0.0,
            self.shift_duration,
            "> 0 s",
        )
    }
}

impl Trajectory {
    /// `(x_d, v_d, a_d)` of every axis at t, shaped by `axes`. Each term
    /// `axes` adds is added only where it is not zero, so that the default
    /// gives [`Trajectory::at`]'s bits (a `+ 0.0` would turn a `-0.0` into
    /// `0.0`).
    pub fn axes_at<const N: usize>(
        &self,
        axes: &Axes<N>,
        t: f64,
    ) -> (Vector<N>, Vector<N>, Vector<N>) {
        let (mut x, mut v, mut a) = (
            Vector::<N>::zeros(),
            Vector::<N>::zeros(),
            Vector::<N>::zeros(),
        );
        let blend = axes.blend(t);
        for i in 0..N {
            let w = if axes.omega_step != 0.0 {
                self.omega + axes.omega_step * i as f64
            } else {
                self.omega
            };
            let amp = if axes.scale[i] != 1.0 {
                self.amplitude * axes.scale[i]
            } else {
                self.amplitude
            };
            let arg = if axes.phase[i] != 0.0 {
                w * t + axes.phase[i]
            } else {
                w * t
            };
            let (s, c) = elementary::sin_cos(arg);
            x[i] = if self.goal_offset != 0.0 && t >= self.goal_time {
                amp * s + self.goal_offset
            } else {
                amp * s
            };
            v[i] = amp * w * c;
            a[i] = -amp * w * w * s;
            if axes.offset[i] != 0.0 {
                x[i] += axes.offset[i];
            }
            if axes.shift[i] != 0.0 {
                x[i] += axes.shift[i] * blend.0;
                v[i] += axes.shift[i] * blend.1;
                a[i] += axes.shift[i] * blend.2;
            }
        }
        (x, v, a)
    }
}

fn check(name: &str, ok: bool, v: f64, what: &str) -> Result<(), ConfigError> {
    if ok && v.is_finite() {
        Ok(())
    } else {
        Err(ConfigError::new(
            name,
            format!("must be {what}, got {}", Human(v)),
        ))
    }
}

impl Scenario {
    /// Parses and validates a scenario file's text.
    pub fn from_toml(text: &str) -> Result<Self, ConfigError> {
        let s: Scenario = toml::from_str(text).map_err(|e| {
            let msg = e.message().to_string();
            // serde names the unknown or missing key; say which table it is in
            // (four tables have an `amplitude`) and on which line
            let Some(span) = e.span() else {
                return ConfigError::new("scenario", msg);
            };
            let before = &text[..span.start];
            let line = before.matches('\n').count() + 1;
            let table = before
                .lines()
                .rev()
                .map(str::trim)
                .find(|l| l.starts_with('[') && !l.starts_with("[["))
                .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string());
            let key = text[span].trim().trim_matches('"').to_string();
            let key = if key.starts_with('[') || key.is_empty() {
                table.unwrap_or_else(|| "scenario".into())
            } else {
                match table {
                    Some(t) => format!("{t}.{key}"),
                    None => key,
                }
            };
            ConfigError::new(key, format!("{msg} (line {line})"))
        })?;
        s.validate()?;
        Ok(s)
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a scenario always serializes")
    }

    /// Every value in range; the error names the key.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check("t_end", self.t_end > 0.0, self.t_end, "> 0 s")?;
        check(
            "dt",
            self.dt > 0.0 && self.dt <= self.t_end,
            self.dt,
            "in (0, t_end] s",
        )?;
        check(
            "trajectory.amplitude",
            true,
            self.trajectory.amplitude,
            "finite",
        )?;
        check("trajectory.omega", true, self.trajectory.omega, "finite")?;
        check(
            "trajectory.goal_offset",
            true,
            self.trajectory.goal_offset,
            "finite",
        )?;
        check(
            "trajectory.goal_time",
            self.trajectory.goal_time >= 0.0,
            self.trajectory.goal_time,
            ">= 0 s",
        )?;
        let imp = &self.impedance;
        for (key, s) in [
            ("Lambda", &imp.lambda),
            ("D", &imp.damping),
            ("K", &imp.stiffness),
        ] {
            check(
                &format!("impedance.{key}.amplitude"),
                true,
                s.amplitude,
                "finite",
            )?;
            check(&format!("impedance.{key}.omega"), true, s.omega, "finite")?;
        }
        check(
            "impedance.Lambda.constant",
            imp.lambda.constant > 0.0,
            imp.lambda.constant,
            "> 0 kg",
        )?;
        check(
            "impedance.D.constant",
            imp.damping.constant >= 0.0,
            imp.damping.constant,
            ">= 0 N s/m",
        )?;
        check(
            "impedance.K.constant",
            imp.stiffness.constant >= 0.0,
            imp.stiffness.constant,
            ">= 0 N/m",
        )?;
        check(
            "impedance.inertia_floor",
            imp.inertia_floor > 0.0 && imp.inertia_floor <= 1.0,
            imp.inertia_floor,
            "in (0, 1]",
        )?;
        let p = &self.plant;
        check("plant.Lambda", p.lambda > 0.0, p.lambda, "> 0 kg")?;
        check("plant.mu", true, p.mu, "finite")?;
        check("plant.F_g", true, p.f_g, "finite")?;
        check("plant.x0", true, p.x0, "finite")?;
        check("plant.v0", true, p.v0, "finite")?;
        check("plant.F_c", p.f_c >= 0.0, p.f_c, ">= 0 N")?;
        check("plant.v_s", p.v_s > 0.0, p.v_s, "> 0 m/s")?;
        if let Some(m) = &self.model {
            check("model.Lambda", m.lambda > 0.0, m.lambda, "> 0 kg")?;
            check("model.mu", true, m.mu, "finite")?;
        }
        if let Some(w) = &self.wall {
            check("wall.x", true, w.x, "finite")?;
            check("wall.K", w.k > 0.0, w.k, "> 0 N/m")?;
            check("wall.D", w.d >= 0.0, w.d, ">= 0 N s/m")?;
        }
        if let Some(dt_max) = self.dt_max {
            check(
                "dt_max",
                dt_max >= self.dt && dt_max <= self.t_end,
                dt_max,
                &format!("in [dt = {}, t_end] s", Human(self.dt)),
            )?;
        }
        let f = &self.force;
        check("force.magnitude", f.magnitude >= 0.0, f.magnitude, ">= 0 N")?;
        check("force.time", f.time >= 0.0, f.time, ">= 0 s")?;
        check("force.bandwidth", f.bandwidth > 0.0, f.bandwidth, "> 0 Hz")?;
        if f.components == 0 {
            return Err(ConfigError::new("force.components", "must be >= 1, got 0"));
        }
        let t = &self.tank;
        check("tank.T_min", t.t_min > 0.0, t.t_min, "> 0 J")?;
        check(
            "tank.T_max",
            t.t_max > t.t_min,
            t.t_max,
            &format!("> tank.T_min = {}", t.t_min),
        )?;
        check(
            "tank.T_0",
            (0.0..=t.t_max).contains(&t.t_0),
            t.t_0,
            &format!("in [0, tank.T_max = {}] J", t.t_max),
        )?;
        Ok(())
    }

    /// The controller of this scenario: constant parts of the schedule, the
    /// robot model (`[model]`, else the plant: a perfect model), the tank.
    /// `storage` and `update` are the defaults.
    pub fn controller_config<const N: usize>(&self) -> ControllerConfig<N> {
        let imp = &self.impedance;
        let model = self.model.unwrap_or(Model {
            lambda: self.plant.lambda,
            mu: self.plant.mu,
        });
        let mut c = ControllerConfig::scalar(
            imp.lambda.constant,
            imp.damping.constant,
            imp.stiffness.constant,
            model.lambda,
            model.mu,
            TankParams {
                t_max: self.tank.t_max,
                t_min: self.tank.t_min,
                t_0: self.tank.t_0,
            },
        );
        c.inertia_floor = imp.inertia_floor;
        c.h_max = self.dt_max.unwrap_or(0.0);
        if self.wall.is_some() {
            // the wall's force changes within a step: the controller is told so
            c.force_sensing = ForceSensing::Continuous;
        }
        c
    }

    /// Friction and the wall the plant meets.
    pub fn environment(&self) -> Environment {
        Environment {
            coulomb: self.plant.f_c,
            v_s: self.plant.v_s,
            wall: self.wall.map(|w| Wall {
                x: w.x,
                k: w.k,
                d: w.d,
            }),
        }
    }

    pub fn plant_params<const N: usize>(&self) -> PlantParams<N> {
        PlantParams {
            lambda: Matrix::<N>::identity() * self.plant.lambda,
            mu: Matrix::<N>::identity() * self.plant.mu,
            f_g: Vector::<N>::repeat(self.plant.f_g),
        }
    }

    /// Everything the controller is told at t, for a robot at `(x, v)`.
    /// The time-varying parts of `Lambda_d`, `D_d`, `K_d` at t (eq. 22).
    pub fn variable_parts<const N: usize>(&self, t: f64) -> (Matrix<N>, Matrix<N>, Matrix<N>) {
        let i = Matrix::<N>::identity();
        let imp = &self.impedance;
        (
            i * imp.lambda.variable(t),
            i * imp.damping.variable(t),
            i * imp.stiffness.variable(t),
        )
    }

    pub fn sample<const N: usize>(
        &self,
        t: f64,
        x: Vector<N>,
        v: Vector<N>,
        f_ext: &ForceProfile,
    ) -> Sample<N> {
        let (x_d, v_d, a_d) = self.trajectory.at(t);
        let i = Matrix::<N>::identity();
        let imp = &self.impedance;
        Sample {
            t,
            x,
            v,
            f_ext: Vector::<N>::from_fn(|axis, _| f_ext.at(t, axis)),
            x_d: Vector::<N>::repeat(x_d),
            v_d: Vector::<N>::repeat(v_d),
            a_d: Vector::<N>::repeat(a_d),
            lambda_d: i * imp.lambda.at(t),
            d_d: i * imp.damping.at(t),
            k_d: i * imp.stiffness.at(t),
            f_g: Vector::<N>::repeat(self.plant.f_g),
            robot: None,
        }
    }
}

/// The external force as a function of time, per axis.
///
/// The random force is a sum of `components` cosines per axis with frequencies
/// uniform in (0, bandwidth] Hz and uniform phases, scaled to the requested RMS
/// (spectral representation of band-limited noise). It is a pure function of
/// `t`, drawn from a seeded ChaCha8 stream: reproducible bit for bit, at any
/// step size, in any importer.
#[derive(Clone, Debug, PartialEq)]
pub enum ForceProfile {
    None,
    Step {
        magnitude: f64,
        time: f64,
    },
    Random {
        scale: f64,
        axes: Vec<Vec<(f64, f64)>>,
    },
}

impl ForceProfile {
    pub fn new(f: &Force, axes: usize) -> Self {
        match f.kind {
            ForceKind::None => ForceProfile::None,
            ForceKind::Step => ForceProfile::Step {
                magnitude: f.magnitude,
                time: f.time,
            },
            ForceKind::Random => {
                let mut rng = ChaCha8Rng::seed_from_u64(f.seed);
                // 53 random bits -> [0, 1)
                let mut unit = || (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
                let axes = (0..axes)
                    .map(|_| {
                        (0..f.components)
                            .map(|_| {
                                let freq = 2.0 * PI * f.bandwidth * (1.0 - unit());
                                let phase = 2.0 * PI * unit();
                                (freq, phase)
                            })
                            .collect()
                    })
                    .collect();
                ForceProfile::Random {
                    scale: f.magnitude * (2.0 / f.components as f64).sqrt(),
                    axes,
                }
            }
        }
    }

    pub fn at(&self, t: f64, axis: usize) -> f64 {
        match self {
            ForceProfile::None => 0.0,
            ForceProfile::Step { magnitude, time } => {
                if t >= *time {
                    *magnitude
                } else {
                    0.0
                }
            }
            ForceProfile::Random { scale, axes } => {
                scale
                    * axes[axis]
                        .iter()
                        .map(|(w, p)| elementary::cos(w * t + p))
                        .sum::<f64>()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_axes_are_the_trajectory_on_every_axis_bit_for_bit() {
        let trajectories = [
            Preset::Step.scenario().trajectory,
            Trajectory {
                amplitude: -0.3,
                omega: -2.0,
                goal_offset: 0.25,
                goal_time: 1.0,
            },
        ];
        for tr in trajectories {
            for k in 0..3000 {
                let t = k as f64 * 1e-3;
                let (x, v, a) = tr.at(t);
                let (xs, vs, as_) = tr.axes_at(&Axes::<3>::default(), t);
                for i in 0..3 {
                    assert_eq!(xs[i].to_bits(), x.to_bits(), "x at {t}");
                    assert_eq!(vs[i].to_bits(), v.to_bits(), "v at {t}");
                    assert_eq!(as_[i].to_bits(), a.to_bits(), "a at {t}");
                }
            }
        }
    }

    #[test]
    fn the_shift_is_a_smooth_move_and_the_axes_their_own_sinusoids() {
        let tr = Trajectory {
            amplitude: 0.1,
            omega: 2.0,
            goal_offset: 0.0,
            goal_time: 0.0,
        };
        let axes = Axes::<2> {
            offset: [1.0, -1.0],
            scale: [1.0, 0.0],
            phase: [0.5, 0.0],
            omega_step: 0.5,
            shift: [0.0, -0.2],
            shift_time: 1.0,
            shift_duration: 0.5,
        };
        let at = |t: f64| tr.axes_at(&axes, t);
        // axis 0: 1 + 0.1 sin(2 t + 0.5); axis 1: -1 moved to -1.2
        let (x, v, _) = at(0.3);
        assert!((x[0] - (1.0 + 0.1 * (0.6f64 + 0.5).sin())).abs() < 1e-15);
        assert!((v[0] - 0.2 * (0.6f64 + 0.5).cos()).abs() < 1e-15);
        assert_eq!((x[1], v[1]), (-1.0, 0.0));
        let (x, v, a) = at(1.25);
        assert!((x[1] + 1.1).abs() < 1e-15, "half way at the middle");
        assert!(v[1] < 0.0 && a[1].abs() < 1e-12);
        // continuous at both ends: position, velocity and acceleration
        for end in [1.0, 1.5] {
            let (before, after) = (at(end - 1e-9), at(end));
            assert!((before.0[1] - after.0[1]).abs() < 1e-9);
            assert!((before.1[1] - after.1[1]).abs() < 1e-6);
            assert!((before.2[1] - after.2[1]).abs() < 1e-5);
        }
        assert_eq!(at(2.0).0[1], -1.2);
        let mut bad = axes;
        bad.shift_duration = 0.0;
        assert_eq!(
            bad.validate().unwrap_err().name,
            "trajectory.shift_duration"
        );
    }

    const EXAMPLE: &str = r#"
t_end = 100.0
dt = 0.001
[trajectory]            # x_d = amplitude * sin(omega * t)
amplitude = 10.0
omega = 0.1
[impedance]             # value(t) = constant + amplitude * sin(omega * t)
Lambda = { constant = 10.0, amplitude = 10.0, omega = 0.1 }
D      = { constant = 1.0,  amplitude = 0.6,  omega = 1.0 }
K      = { constant = 12.0, amplitude = 10.0, omega = 1.0 }
[plant]
Lambda = 10.0
mu = 0.05
F_g = 0.0
[force]                 # kind = "none" | "step" | "random"
kind = "step"
magnitude = 5.0         # step height, or RMS of the random force
time = 20.0             # step time
bandwidth = 1.0         # Hz, random force
seed = 0
[tank]
T_max = 20.0
T_min = 0.1
T_0 = 1.0
"#;

    #[test]
    fn the_issue_example_is_the_step_preset() {
        assert_eq!(
            Scenario::from_toml(EXAMPLE).unwrap(),
            Preset::Step.scenario()
        );
    }

    #[test]
    fn presets_round_trip_through_toml() {
        for p in Preset::ALL {
            let s = p.scenario();
            assert_eq!(
                Scenario::from_toml(&s.to_toml()).unwrap(),
                s,
                "{}",
                p.name()
            );
        }
    }

    #[test]
    fn unknown_keys_are_rejected_by_name() {
        let text = EXAMPLE.replace("seed = 0", "seed = 0\nsede = 1");
        let err = Scenario::from_toml(&text).unwrap_err();
        assert!(err.to_string().contains("sede"), "{err}");
        let text = EXAMPLE.replace("mu = 0.05", "mu = 0.05\nmass = 3.0");
        assert!(Scenario::from_toml(&text)
            .unwrap_err()
            .to_string()
            .contains("mass"));
    }

    #[test]
    fn out_of_range_values_are_rejected_by_key() {
        for (from, to, key) in [
            ("dt = 0.001", "dt = -0.001", "dt"),
            ("T_min = 0.1", "T_min = 30.0", "tank.T_max"),
            ("T_0 = 1.0", "T_0 = -1.0", "tank.T_0"),
            ("Lambda = 10.0\n", "Lambda = 0.0\n", "plant.Lambda"),
            (
                "constant = 12.0",
                "constant = -12.0",
                "impedance.K.constant",
            ),
            ("bandwidth = 1.0", "bandwidth = 0.0", "force.bandwidth"),
        ] {
            assert!(EXAMPLE.contains(from), "{from}");
            let err = Scenario::from_toml(&EXAMPLE.replacen(from, to, 1)).unwrap_err();
            assert_eq!(err.name, key, "{err}");
        }
    }

    #[test]
    fn random_force_is_reproducible_and_has_the_requested_rms() {
        let f = Preset::Random.scenario().force;
        let a = ForceProfile::new(&f, 3);
        let b = ForceProfile::new(&f, 3);
        let n = 200_000;
        let mut sq = 0.0;
        for k in 0..n {
            let t = k as f64 * 0.001;
            assert_eq!(a.at(t, 2).to_bits(), b.at(t, 2).to_bits());
            sq += a.at(t, 0).powi(2);
        }
        let rms = (sq / n as f64).sqrt();
        assert!((rms - 5.0).abs() < 1.0, "rms {rms}");
        assert_ne!(a.at(1.0, 0), a.at(1.0, 1), "axes are independent");
        let other = ForceProfile::new(&Force { seed: 1, ..f }, 1);
        assert_ne!(a.at(1.0, 0), other.at(1.0, 0));
    }

    #[test]
    fn trajectory_derivatives_are_consistent() {
        let tr = Preset::Free.scenario().trajectory;
        let h = 1e-5;
        for t in [0.0, 3.0, 47.0] {
            let (x0, v0, a0) = tr.at(t);
            let (x1, v1, _) = tr.at(t + h);
            assert!(((x1 - x0) / h - v0).abs() < 1e-4);
            assert!(((v1 - v0) / h - a0).abs() < 1e-4);
        }
    }
}
