//! Time-varying impedance control with energy tanks.
//!
//! * [`control`] is the science: desired impedance, tanks, the three controllers
//!   and the robot plant. Pure safe Rust, no I/O, no FMI.
//! * [`scenario`] is the TOML scenario of the paper's section 5.
//! * [`sim`] is the sampled-data loop shared by the CLI and the tests.
//! * [`models`] adapts the core to the FMI layer (the `fmi-layer` crate,
//!   which serves FMI 2.0 and FMI 3.0 and knows no tanks): one FMU per model.
//!
//! The paper's equation numbers, e.g. "(29)", refer to
//! `shared/paper/time-varying-impedance-energy-tank.md`; `docs/controller.md`
//! records every place where this code departs from it and why.

#![deny(unsafe_code)] // the C ABI lives in fmi-layer; only export_models! expands here

pub mod choice;
pub mod control;
pub mod elementary;
pub mod models;
pub mod scenario;
pub mod sim;
pub mod studies;
pub mod study;

fmi_layer::export_models!(models::FACTORIES);

/// Messages' number format (shared with the FMI layer).
pub use fmi_layer::numbers;

pub use control::{
    build_controller, ConfigError, ControlError, Controller, ControllerConfig, ControllerKind,
    Matrix, Output, Plant, PlantParams, Sample, TankFunction, TankParams, TankUpdate, Vector,
};
