//! The FMI layer: FMI 2.0 and FMI 3.0 co-simulation served from one variable
//! table per model.
//!
//! It knows instances, states, value references, logging and XML, and
//! nothing about what a model computes: a model is anything that implements
//! [`Model`] over a [`Table`] of variables. Being its own crate, it cannot
//! see the models' science, and they cannot see which FMI version serves them.
//!
//! * [`table`] - the variables: written once, read by both XML writers and both ABIs;
//!   [`variables!`] declares a model's variables in one line each.
//! * [`instance`] - the version-neutral instance and its state machine
//!   ([`Status`], [`Outcome`]: every rule returns `Result` and uses `?`).
//! * [`fmi2`], [`fmi3`] - the two C ABIs, thin front ends over [`Instance`].
//! * [`xml`] - `modelDescription.xml` for each version.
//! * [`state`] - FMU-state snapshots and their serialization.
//!
//! A crate with models registers them with [`models!`]; the shared library
//! exports exactly [`exported_functions`] (fmu-build's export lists).

#![deny(unsafe_code)] // only the ABIs, the guard, the registry and FMU-state pointers use it

pub mod declare;
#[allow(unsafe_code)]
pub mod fmi2;
#[allow(unsafe_code)]
pub mod fmi3;
#[allow(unsafe_code)]
mod front;
#[allow(unsafe_code)]
pub mod guard;
pub mod instance;
pub mod listing;
pub mod model;
pub mod numbers;
#[allow(unsafe_code)]
pub mod registry;
#[allow(unsafe_code)]
pub mod state;
pub mod status;
pub mod table;
pub mod xml;

pub use fmi_sys;
pub use instance::{Call, Instance, Integers, Interface, Phase};
pub use model::{Described, Model, ModelError, ModelFactory, Notice, Values};
pub use status::{Failure, Logger, Outcome, Status};
pub use table::{
    axis, entry, Causality, EnumType, Group, Kind, MatVar, Product, RectVar, Table, Var, VarSpec,
    Variability, VecVar, MAGNITUDE_LIMIT, TIME_REFERENCE,
};

/// Log categories every model declares, in both versions; `SetDebugLogging`
/// accepts exactly these. `{fmi}` is `fmi2` or `fmi3` in each version's XML.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Calls that return {fmi}Error or {fmi}Fatal, and why",
    ),
    (
        "logStatusWarning",
        "Calls that return {fmi}Warning or {fmi}Discard, and why",
    ),
    (
        "logEvents",
        "Lifecycle: instantiation, initialization, reset, state save and restore",
    ),
];

/// Registers the shared library's models: `models!(FACTORIES)` in the crate
/// that holds them (`FACTORIES: &[ModelFactory]`), once per library. Every
/// function of both ABIs is an ordinary function of this crate;
/// `fmi2Instantiate` and `fmi3InstantiateCoSimulation` find the models
/// through [`registry::described`].
#[macro_export]
macro_rules! models {
    ($factories:expr) => {
        /// The library's models, for the FMI layer's instantiation functions.
        #[unsafe(no_mangle)]
        fn fmi_layer_registered_models() -> &'static [$crate::ModelFactory] {
            $factories
        }
    };
}

/// Checks each ABI function against its fmi-sys typedef at compile time, and
/// lists their names: what the shared library exports, nothing else.
#[doc(hidden)]
#[macro_export]
macro_rules! checked_exports {
    ($(#[$doc:meta])* $list:ident: $($f:ident: $t:ident),* $(,)?) => {
        $(const _: $t = Some($f);)*
        $(#[$doc])*
        pub const $list: &[&str] = &[$(stringify!($f)),*];
    };
}

/// Every function name the shared library exports: the 34 of FMI 2.0 and the
/// 75 of FMI 3.0. fmu-build writes each platform's export list from these.
pub fn exported_functions() -> impl Iterator<Item = &'static str> {
    fmi2::FUNCTIONS
        .iter()
        .chain(fmi3::FUNCTIONS.iter())
        .copied()
}
