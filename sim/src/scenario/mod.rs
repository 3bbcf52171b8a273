//! The paper's section 5 as a TOML scenario (serde): trajectory, impedance
//! schedule, plant, external force, tank. For an N-DOF run every scalar means
//! that value on every axis (or on the diagonal).
//!
//! * this file: the schema, one struct per table of the file (`[plant]` is
//!   [`PlantSpec`], ...), and reading and writing it;
//! * [`presets`]: the paper's three experiments, `free`, `step`, `random`;
//! * [`keys`]: every key's name, quantity, range and meaning, written once:
//!   [`Scenario::validate`] checks them and the scenario FMU declares its
//!   parameters from them;
//! * [`signals`]: the trajectory, the schedules of eq. (22) and the external
//!   force as functions of time;
//! * [`to_core`]: the controller, plant and samples a scenario stands for.

pub mod keys;
pub mod presets;
pub mod signals;
pub mod to_core;

pub use presets::Preset;
pub use signals::{Axes, ForceProfile};

#[cfg(feature = "files")]
use crate::ConfigError;
use serde::{Deserialize, Serialize};
use tank_impedance_core::{Choice, ControllerConfig};

/// A scenario file: the run's length and step, and one table per part of
/// the experiment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub t_end: f64,
    pub dt: f64,
    pub trajectory: Trajectory,
    pub impedance: ImpedanceSpec,
    pub plant: PlantSpec,
    pub force: ForceSpec,
    pub tank: TankSpec,
    /// Optional: steps vary from one to the next, uniform in `[dt, dt_max]`
    /// (a seeded stream, `dt_seed`); the controller is told `h_max = dt_max`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dt_max: Option<f64>,
    #[serde(default, skip_serializing_if = "is_zero_u64")]
    pub dt_seed: u64,
    /// Optional: the controller's robot model, when it is not the plant.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<ModelSpec>,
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

pub(super) fn default_v_s() -> f64 {
    1e-3
}

fn is_default_v_s(v: &f64) -> bool {
    *v == default_v_s()
}

/// `[model]`: the robot model the controller compensates with (eq. 29).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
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

/// `[impedance]`: the desired impedance's schedules (eq. 22).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImpedanceSpec {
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

pub(super) fn default_inertia_floor() -> f64 {
    ControllerConfig::<1>::DEFAULT_INERTIA_FLOOR
}

/// `[plant]`: the point-mass robot of eq. (11).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantSpec {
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

/// `[force]`: the external force's profile.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceSpec {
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

pub(super) fn default_bandwidth() -> f64 {
    1.0
}
pub(super) fn default_components() -> u32 {
    64
}

/// `[tank]`: the energy tank's capacity, reserve and start.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TankSpec {
    #[serde(rename = "T_max")]
    pub t_max: f64,
    #[serde(rename = "T_min")]
    pub t_min: f64,
    #[serde(rename = "T_0")]
    pub t_0: f64,
}

#[cfg(feature = "files")]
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
}

#[cfg(all(test, feature = "files"))]
mod tests {
    use super::*;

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
}
