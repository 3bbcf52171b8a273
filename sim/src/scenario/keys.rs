//! Every scalar key of a scenario, written once: its name as users write
//! it (in a scenario file, and as the scenario FMU's parameter), what it
//! means, what it measures and the range its value must be in.
//! [`Scenario::validate`] checks each key against its range, then what joins
//! two keys (`dt <= t_end`, `T_min < T_max`, ...); the scenario FMU declares a
//! parameter for each of [`source_keys`], with this meaning, unit and
//! lower bound.

use super::{Axes, Scenario};
use crate::ConfigError;
use tank_impedance_core::numbers::Human;

/// What a key measures. Its unit in a scenario file is the point mass's
/// ([`Quantity::unit`]); an N-axis FMU gives it the unit of its axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Position,
    Velocity,
    Force,
    Inertia,
    Damping,
    Stiffness,
    Time,
    Frequency,
    AngularFrequency,
    Energy,
    Ratio,
}

impl Quantity {
    /// The unit in the point-mass scenario, as FMI writes it (`N.s/m`).
    pub fn unit(self) -> Option<&'static str> {
        Some(match self {
            Quantity::Position => "m",
            Quantity::Velocity => "m/s",
            Quantity::Force => "N",
            Quantity::Inertia => "kg",
            Quantity::Damping => "N.s/m",
            Quantity::Stiffness => "N/m",
            Quantity::Time => "s",
            Quantity::Frequency => "Hz",
            Quantity::AngularFrequency => "rad/s",
            Quantity::Energy => "J",
            Quantity::Ratio => return None,
        })
    }
}

/// The values a key accepts; every one of them is finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Range {
    Finite,
    AtLeast(f64),
    Above(f64),
    /// In (0, 1].
    Fraction,
}

impl Range {
    pub fn contains(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Range::Finite => true,
                Range::AtLeast(x) => v >= x,
                Range::Above(x) => v > x,
                Range::Fraction => v > 0.0 && v <= 1.0,
            }
    }

    /// The lower bound an importer can be told (FMI's `min` is inclusive;
    /// a strict bound is checked at initialization).
    pub fn min(self) -> Option<f64> {
        match self {
            Range::AtLeast(x) => Some(x),
            _ => None,
        }
    }

    /// The range in words, for a message: `> 0 kg`, `>= 0 N s/m`, `finite`.
    fn says(self, q: Quantity) -> String {
        let unit = q.unit().map(|u| u.replace('.', " ")).unwrap_or_default();
        match self {
            Range::Finite => "finite".into(),
            Range::AtLeast(x) => format!(">= {x} {unit}"),
            Range::Above(x) => format!("> {x} {unit}"),
            Range::Fraction => "in (0, 1]".into(),
        }
    }
}

/// One key of a scenario file.
#[derive(Clone, Copy, Debug)]
pub struct Key {
    /// As users write it: `impedance.K.constant`.
    pub name: &'static str,
    pub quantity: Quantity,
    pub range: Range,
    /// What it means (the scenario FMU's description of its parameter).
    pub description: &'static str,
    /// Its value; `None` where its optional table is absent.
    pub get: fn(&Scenario) -> Option<f64>,
    /// Sets it (nothing where its optional table is absent).
    pub set: fn(&mut Scenario, f64),
}

impl Key {
    /// The key's value, refused by name when it is out of range.
    pub fn check(&self, s: &Scenario) -> Result<(), ConfigError> {
        match (self.get)(s) {
            Some(v) if !self.range.contains(v) => {
                check(self.name, false, v, &self.range.says(self.quantity))
            }
            _ => Ok(()),
        }
    }
}

/// The key called `name` (of [`KEYS`]).
pub fn key(name: &str) -> Option<&'static Key> {
    KEYS.iter().find(|k| k.name == name)
}

macro_rules! keys {
    ($($name:expr, $q:ident, $range:expr, $desc:expr, |$s:ident| $place:expr;)*) => {
        &[$(Key {
            name: $name,
            quantity: Quantity::$q,
            range: $range,
            description: $desc,
            get: |$s| Some($place),
            set: |$s, v| $place = v,
        },)*]
    };
}

macro_rules! schedule_keys {
    ($key:literal, $field:ident, $q:ident, $constant:expr) => {
        keys! {
            concat!("impedance.", $key, ".constant"), $q, $constant,
                concat!($key, "_d(t) = constant + amplitude sin(omega t), every diagonal entry: constant part (eq. 22)"),
                |s| s.impedance.$field.constant;
            concat!("impedance.", $key, ".amplitude"), $q, Range::Finite,
                concat!($key, "_d(t) = constant + amplitude sin(omega t), every diagonal entry: amplitude"),
                |s| s.impedance.$field.amplitude;
            concat!("impedance.", $key, ".omega"), AngularFrequency, Range::Finite,
                concat!($key, "_d(t) = constant + amplitude sin(omega t), every diagonal entry: angular frequency"),
                |s| s.impedance.$field.omega;
        }
    };
}

/// The reference's keys (without its new goal, [`GOAL_KEYS`]).
pub const TRAJECTORY_KEYS: &[Key] = keys! {
    "trajectory.amplitude", Position, Range::Finite, "x_d = amplitude sin(omega t)",
        |s| s.trajectory.amplitude;
    "trajectory.omega", AngularFrequency, Range::Finite, "x_d = amplitude sin(omega t)",
        |s| s.trajectory.omega;
};

/// A new goal at runtime.
pub const GOAL_KEYS: &[Key] = keys! {
    "trajectory.goal_offset", Position, Range::Finite,
        "A new goal at runtime: from trajectory.goal_time on, x_d is offset by this (a jump of the reference)",
        |s| s.trajectory.goal_offset;
    "trajectory.goal_time", Time, Range::AtLeast(0.0), "When x_d jumps by trajectory.goal_offset",
        |s| s.trajectory.goal_time;
};

/// The three schedules of eq. (22), three keys each.
pub const IMPEDANCE_KEYS: [&[Key]; 3] = [
    schedule_keys!("Lambda", lambda, Inertia, Range::Above(0.0)),
    schedule_keys!("D", damping, Damping, Range::AtLeast(0.0)),
    schedule_keys!("K", stiffness, Stiffness, Range::AtLeast(0.0)),
];

/// The external force's real keys (`force.kind`, `force.seed` and
/// `force.components` are a choice and integers).
pub const FORCE_KEYS: &[Key] = keys! {
    "force.magnitude", Force, Range::AtLeast(0.0), "Step height, or RMS of the random force",
        |s| s.force.magnitude;
    "force.time", Time, Range::AtLeast(0.0), "Step time", |s| s.force.time;
    "force.bandwidth", Frequency, Range::Above(0.0), "Upper band edge of the random force",
        |s| s.force.bandwidth;
};

/// The keys of the source, what a scenario FMU is parameterized by, in
/// the FMU's order.
pub fn source_keys() -> impl Iterator<Item = &'static Key> {
    TRAJECTORY_KEYS
        .iter()
        .chain(IMPEDANCE_KEYS.iter().flat_map(|k| k.iter()))
        .chain(FORCE_KEYS)
        .chain(GOAL_KEYS)
}

/// Keys of an optional table: `None` without it, and setting one without
/// it does nothing.
macro_rules! optional_keys {
    ($($name:expr, $q:ident, $range:expr, $desc:expr, |$s:ident| $table:ident, |$m:ident| $place:expr;)*) => {
        &[$(Key {
            name: $name,
            quantity: Quantity::$q,
            range: $range,
            description: $desc,
            get: |$s| $s.$table.as_ref().map(|$m| $place),
            set: |$s, v| {
                if let Some($m) = $s.$table.as_mut() {
                    $place = v
                }
            },
        },)*]
    };
}

/// The run's and the tank's keys.
const RUN_KEYS: &[Key] = keys! {
    "t_end", Time, Range::Above(0.0), "Length of the run", |s| s.t_end;
    "dt", Time, Range::Above(0.0), "Communication step (the shortest, with dt_max)", |s| s.dt;
    "impedance.inertia_floor", Ratio, Range::Fraction,
        "Smallest realised desired inertia, as a fraction of impedance.Lambda.constant",
        |s| s.impedance.inertia_floor;
    "tank.T_max", Energy, Range::Finite, "Tank capacity (above tank.T_min)", |s| s.tank.t_max;
    "tank.T_min", Energy, Range::Above(0.0), "Tank reserve", |s| s.tank.t_min;
    "tank.T_0", Energy, Range::Finite, "Initial tank energy, in [0, tank.T_max]", |s| s.tank.t_0;
};

/// The optional tables' keys.
const OPTIONAL_KEYS: &[Key] = optional_keys! {
    "dt_max", Time, Range::Above(0.0), "Optional: steps uniform in [dt, dt_max]", |s| dt_max, |m| *m;
    "model.Lambda", Inertia, Range::Above(0.0),
        "Optional: the controller's robot inertia, when it is not the plant's", |s| model, |m| m.lambda;
    "model.mu", Damping, Range::Finite,
        "Optional: the controller's robot damping, when it is not the plant's", |s| model, |m| m.mu;
    "wall.x", Position, Range::Finite, "Optional: a one-sided wall, in contact while x > wall.x",
        |s| wall, |m| m.x;
    "wall.K", Stiffness, Range::Above(0.0), "The wall's stiffness", |s| wall, |m| m.k;
    "wall.D", Damping, Range::AtLeast(0.0), "The wall's damping", |s| wall, |m| m.d;
};

/// The plant's keys.
const PLANT_KEYS: &[Key] = keys! {
    "plant.Lambda", Inertia, Range::Above(0.0), "The robot's inertia", |s| s.plant.lambda;
    "plant.mu", Damping, Range::Finite, "The robot's damping", |s| s.plant.mu;
    "plant.F_g", Force, Range::Finite, "The gravity force on the robot", |s| s.plant.f_g;
    "plant.x0", Position, Range::Finite, "Initial position", |s| s.plant.x0;
    "plant.v0", Velocity, Range::Finite, "Initial velocity", |s| s.plant.v0;
    "plant.F_c", Force, Range::AtLeast(0.0), "Coulomb friction F_c tanh(v / v_s)", |s| s.plant.f_c;
    "plant.v_s", Velocity, Range::Above(0.0), "Velocity below which the Coulomb friction is smoothed",
        |s| s.plant.v_s;
};

/// Every scalar real key of a scenario file.
pub static KEYS: std::sync::LazyLock<Vec<Key>> = std::sync::LazyLock::new(|| {
    source_keys()
        .chain(PLANT_KEYS)
        .chain(RUN_KEYS)
        .chain(OPTIONAL_KEYS)
        .copied()
        .collect()
});

pub(super) fn check(name: &str, ok: bool, v: f64, what: &str) -> Result<(), ConfigError> {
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
    /// Every value in range; the error names the key. The run's length and
    /// step, each key's own range ([`KEYS`]), then what joins two keys.
    pub fn validate(&self) -> Result<(), ConfigError> {
        // the step first, in words that name its upper bound too
        key("t_end").expect("a key").check(self)?;
        check(
            "dt",
            self.dt > 0.0 && self.dt <= self.t_end,
            self.dt,
            "in (0, t_end] s",
        )?;
        for k in KEYS.iter() {
            k.check(self)?;
        }
        if let Some(dt_max) = self.dt_max {
            check(
                "dt_max",
                dt_max >= self.dt && dt_max <= self.t_end,
                dt_max,
                &format!("in [dt = {}, t_end] s", Human(self.dt)),
            )?;
        }
        if self.force.components == 0 {
            return Err(ConfigError::new("force.components", "must be >= 1, got 0"));
        }
        let t = &self.tank;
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
        )
    }
}

impl<const N: usize> Axes<N> {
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

#[cfg(all(test, feature = "files"))]
mod tests {
    use super::*;
    use crate::scenario::{ModelSpec, Preset, WallSpec};

    /// A scenario with every optional table, so that every key has a value.
    fn full() -> Scenario {
        let mut s = Preset::Step.scenario();
        s.model = Some(ModelSpec {
            lambda: 9.0,
            mu: 0.1,
        });
        s.wall = Some(WallSpec {
            x: 5.0,
            k: 1e3,
            d: 1.0,
        });
        s.dt_max = Some(2e-3);
        s
    }

    /// Each key's name is where its value is in a scenario file: a value set
    /// through the key is found under its dotted name in the TOML.
    #[test]
    fn every_key_names_its_place_in_the_file() {
        for (i, k) in KEYS.iter().enumerate() {
            let mut s = full();
            let value = 0.5 + i as f64 / 64.0; // exact in binary and in TOML
            (k.set)(&mut s, value);
            assert_eq!((k.get)(&s), Some(value), "{}", k.name);
            let file: toml::Table = toml::from_str(&s.to_toml()).unwrap();
            let mut at = &toml::Value::Table(file);
            for part in k.name.split('.') {
                at = at
                    .get(part)
                    .unwrap_or_else(|| panic!("{} not in the file", k.name));
            }
            assert_eq!(at.as_float(), Some(value), "{}", k.name);
        }
        let names: std::collections::HashSet<_> = KEYS.iter().map(|k| k.name).collect();
        assert_eq!(names.len(), KEYS.len(), "a key is listed twice");
    }

    /// A value outside a key's range is refused under the key's name, with
    /// the range in words.
    #[test]
    fn every_range_is_checked_under_its_key() {
        for k in KEYS.iter() {
            let bad = match k.range {
                Range::Finite => f64::NAN,
                Range::AtLeast(x) | Range::Above(x) => x - 1.0,
                Range::Fraction => 1.5,
            };
            let mut s = full();
            (k.set)(&mut s, bad);
            let err = s.validate().unwrap_err();
            assert_eq!(err.name, k.name, "{err}");
            assert!(err.reason.starts_with("must be "), "{err}");
        }
        assert_eq!(full().validate(), Ok(()));
    }
}
