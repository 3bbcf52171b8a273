//! Time-varying impedance control with energy tanks.
//!
//! * [`control`] is the science: desired impedance, tanks, the three controllers
//!   and the robot plant. Pure safe Rust, no I/O, no FMI.
//! * [`scenario`] is the TOML scenario of the paper's section 5.
//! * [`sim`] is the sampled-data loop shared by the CLI and the tests.
//! * [`fmi`] is the FMI 2.0 co-simulation layer (knows no tanks) and
//!   [`models`] adapts the core to it: one FMU per model.
//!
//! The paper's equation numbers, e.g. "(29)", refer to
//! `shared/paper/time-varying-impedance-energy-tank.md`; `docs/controller.md`
//! records every place where this code departs from it and why.

#![deny(unsafe_code)] // only the FMI ABI (src/fmi/abi.rs) may use it

pub mod choice;
pub mod control;
pub mod elementary;
pub mod fmi;
pub mod models;
pub mod numbers;
pub mod scenario;
pub mod sim;

export_fmi2_models!(models::FACTORIES);

pub use control::{
    build_controller, ConfigError, ControlError, Controller, ControllerConfig, ControllerKind,
    Matrix, Output, Plant, PlantParams, Sample, TankFunction, TankParams, TankUpdate, Vector,
};
