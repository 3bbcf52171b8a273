//! Time-varying impedance control with energy tanks.
//!
//! * [`control`] is the science: desired impedance, tanks, the three controllers
//!   and the robot plant. Pure safe Rust, no I/O, no FMI.
//! * [`scenario`] is the TOML scenario of the paper's section 5.
//! * [`sim`] is the sampled-data loop shared by the CLI and the tests.
//!
//! The paper's equation numbers, e.g. "(29)", refer to
//! `shared/paper/time-varying-impedance-energy-tank.md`; `docs/controller.md`
//! records every place where this code departs from it and why.

pub mod control;
pub mod scenario;
pub mod sim;

pub use control::{
    build_controller, ConfigError, ControlError, Controller, ControllerConfig, ControllerKind,
    Matrix, Output, Plant, PlantParams, Sample, Storage, TankParams, TankUpdate, Vector,
};
