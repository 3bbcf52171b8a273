//! The control core's integration tests, one module per claim, in one test
//! binary (one link of the dependency graph instead of one per file):
//! `cargo test -p tank-impedance-core`, or one module with
//! `cargo test -p tank-impedance-core --test integration passivity::`.

mod common;
mod controllers;
mod late_forces;
mod layout;
mod model_error;
mod no_alloc;
mod passivity;
mod pose_spring;
mod reference_jumps;
mod robot_model_inputs;
