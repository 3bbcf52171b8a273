//! Time-varying impedance control with an energy tank, after *"Time-Varying
//! Impedance Control of Port Hamiltonian System with a New Energy-Storing
//! Tank"* (Complexity, vol. 2018, article 8134230,
//! [doi:10.1155/2018/8134230](https://doi.org/10.1155/2018/8134230)).
//!
//! A robot `Lambda x'' + mu x' + F_g = F_tau + F_ext` (eq. 11) is made to
//! behave like the desired impedance `Lambda_d(t) e'' + D_d(t) e' + K_d(t) e =
//! F_ext` (eq. 18, `e = x - x_d`). With time-varying gains that loop can
//! generate energy; the tank stores what the constant damper `D_c` dissipates
//! and pays for the time-varying part, so the sampled loop stays passive.
//!
//! Three controllers share the [`Controller`] interface:
//! [`ControllerKind::Conventional`] applies (18) directly,
//! [`ControllerKind::Exponential`] is the paper's tank `T = exp(x_t)`, and
//! [`ControllerKind::Quadratic`] the earlier `T = x_t^2/2`. Every place where
//! the implementation departs from, or has to complete, the paper is in
//! `docs/controller.md` of the repository, by section (§1-§14 below).
//!
//! # In a loop
//!
//! Build a controller from a configuration, then, every sample: tell it what
//! it measures ([`Sample`]), hold the force it returns over the step, and
//! commit the step. Here the robot is the crate's own point-mass [`Plant`]:
//!
//! ```
//! use tank_impedance_core::{
//!     build_controller, Controller, ControllerConfig, ControllerKind, Plant, PlantParams,
//!     Sample, Vector,
//! };
//!
//! // the paper's constant impedance and tank, one axis
//! let cfg = ControllerConfig::<1>::default();
//! let mut controller = build_controller(ControllerKind::Exponential, &cfg)?;
//! let mut robot = Plant::new(PlantParams::from(&cfg.robot), Vector::zeros(), Vector::zeros())?;
//! let dt = 1e-3;
//! for k in 0..2000 {
//!     let t = k as f64 * dt;
//!     // a goal at 0.5 m, and a stiffness that varies (eq. 22)
//!     let mut s = Sample::new(t, &cfg, robot.x, robot.v);
//!     s.x_d = Vector::<1>::new(0.5);
//!     s.k_d += cfg.k_c * (0.5 * t.sin());
//!     let step = controller.evaluate(&s, dt)?;
//!     robot.step(step.f_tau(), &s.f_ext, dt); // the force is held over the step
//!     controller.commit(&step);
//! }
//! let now = controller.evaluate(&Sample::new(2.0, &cfg, robot.x, robot.v), dt)?;
//! assert!(now.tank_energy().unwrap() > 0.0);
//! assert!(now.passivity_margin() > -1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # What the crate is
//!
//! `#![no_std]`, no `unsafe`, and no allocation in a step; nalgebra and libm
//! only. The controllers need neither std nor an allocator (the crate builds
//! for `thumbv7em-none-eabihf` without default features). The `std` feature
//! (default) adds the [`Plant`], whose exact discretisation is nalgebra's
//! matrix exponential, computed once per step length; `serde` derives
//! `Serialize`/`Deserialize` for the controllers' memory.

#![no_std]
#![forbid(unsafe_code)]

// the unit tests run on the host, with std's prelude and macros
#[cfg(test)]
#[macro_use]
extern crate std;

pub mod choice;
mod config;
mod controller;
pub mod elementary;
mod error;
mod finite;
mod impedance;
pub mod limits;
mod model_error;
pub mod numbers;
#[cfg(feature = "std")]
mod plant;
pub mod pose;
pub mod pose_control;
mod reference;
mod robot;
mod sample;
mod structured;
mod tank;
pub mod tuning;

pub use choice::Choice;
pub use config::{
    ConfigError, ControllerConfig, ForceSensing, RobotModel, TankParams, MAX_ACTUATION_DELAY,
};
pub use controller::{
    build_controller, AnyController, Controller, ControllerKind, ControllerState, Conventional,
    ExactUpdate, Memory, PaperUpdate, StateError, Step, TankController, TankLaw, TankLow,
};
pub use error::{ControlError, ModelProblem, TankFailure};
#[cfg(feature = "std")]
pub use plant::{Environment, Plant, PlantParams, Wall, Work, MAX_SUBSTEP, MAX_SUBSTEPS};
pub use reference::ReferenceJump;
pub use sample::Sample;
pub use tank::{TankFunction, TankUpdate};

/// An `N`-vector of `f64` (positions, velocities, forces).
pub type Vector<const N: usize> = nalgebra::SVector<f64, N>;
/// An `N x N` matrix of `f64` (inertias, dampings, stiffnesses).
pub type Matrix<const N: usize> = nalgebra::SMatrix<f64, N, N>;

// the crate's README is tested as a doc test too
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
