//! One adapter per FMU: each maps a core type onto its variable table. These
//! are the only files that know both the science and the FMI layer's
//! [`Model`](fmi_layer::Model) trait.

mod controller;
pub mod experiment;
mod null;
mod plant;
mod scenario;

use crate::choice::Choice;
pub(crate) use fmi_layer::{axis, entry};
use fmi_layer::{Causality, EnumType, Model, ModelError, ModelFactory, Product, Table, VarSpec};
use serde::{de::DeserializeOwned, Serialize};

/// What every adapter has: a variable table with the typed handles its
/// builder returned, and a fresh (uninitialized) model over those handles.
/// [`factory`] turns it into the library's [`ModelFactory`].
trait Adapter: Model + Sized + 'static {
    /// The typed value references (`Var`, `VecVar<N>`, `MatVar<N>`).
    type Vars: Copy;
    /// The table, and the handles into it.
    fn describe() -> (Table, Self::Vars);
    /// The model before initialization.
    fn fresh(vars: Self::Vars) -> Self;
}

/// Who makes the FMUs, from this crate's Cargo metadata.
const PRODUCT: Product = Product {
    name: env!("CARGO_PKG_NAME"),
    version: env!("CARGO_PKG_VERSION"),
    authors: env!("CARGO_PKG_AUTHORS"),
    license: env!("CARGO_PKG_LICENSE"),
    year: 2026,
};

fn table_of<A: Adapter>() -> Table {
    let mut table = A::describe().0;
    table.product = PRODUCT;
    table
}

fn create<A: Adapter>() -> Box<dyn Model> {
    Box::new(A::fresh(A::describe().1))
}

/// The factory of an adapter: one line per model in [`FACTORIES`].
const fn factory<A: Adapter>() -> ModelFactory {
    ModelFactory {
        table: table_of::<A>,
        create: create::<A>,
    }
}

/// A model's own memory as FMU-state bytes (postcard), `None` before
/// initialization; the FMI layer wraps them with its header and checksum.
fn save_state<S: Serialize>(state: Option<S>) -> Vec<u8> {
    postcard::to_stdvec(&state).expect("a model state serializes")
}

/// The memory [`save_state`] wrote; an error names the model.
fn restore_state<S: DeserializeOwned>(model: &str, bytes: &[u8]) -> Result<Option<S>, ModelError> {
    postcard::from_bytes(bytes).map_err(|e| ModelError(format!("{model} state is corrupt ({e})")))
}

pub use controller::ControllerFmu;
pub use null::NullFmu;
pub use plant::PlantFmu;
pub use scenario::ScenarioFmu;

/// Every model in the shared library; `fmi2Instantiate` picks one by GUID.
pub const FACTORIES: &[ModelFactory] = &[
    factory::<ControllerFmu<1>>(),
    factory::<PlantFmu<1>>(),
    factory::<ScenarioFmu<1>>(),
    factory::<ControllerFmu<3>>(),
    factory::<PlantFmu<3>>(),
    factory::<ScenarioFmu<3>>(),
    factory::<NullFmu>(),
];

/// `TankImpedanceController` for N = 1, `TankImpedanceController3` for N = 3.
fn identifier(base: &str, n: usize) -> String {
    if n == 1 {
        base.to_string()
    } else {
        format!("{base}{n}")
    }
}

/// A real parameter.
fn param(unit: Option<&'static str>, start: f64, desc: &str) -> VarSpec {
    VarSpec::real(Causality::Parameter, unit, start, desc)
}

/// A real input.
fn input(unit: Option<&'static str>, start: f64, desc: &str) -> VarSpec {
    VarSpec::real(Causality::Input, unit, start, desc)
}

/// A real output.
fn output(unit: Option<&'static str>, desc: &str) -> VarSpec {
    VarSpec::real(Causality::Output, unit, 0.0, desc)
}

fn diagonal(i: usize, j: usize, v: f64) -> f64 {
    if i == j {
        v
    } else {
        0.0
    }
}

/// The FMI enumeration type of a [`Choice`]: its items are the choices' names
/// and descriptions, their values the choices' codes.
fn enum_type<C: Choice>() -> EnumType {
    EnumType {
        name: C::SET_NAME,
        description: C::SET_DESCRIPTION,
        items: C::CHOICES
            .iter()
            .map(|c| (c.name(), c.description()))
            .collect(),
    }
}

/// The Integer twin `<name>_code` of a choice's enumeration variable `name`,
/// for importers that drop Enumerations (libcosim does in FMI 2.0) and for
/// SSP parameter sets: 0, its start value, defers to the enumeration; 1..n
/// choose as the enumeration's codes do, whatever the enumeration says.
fn choice_code<C: Choice>(t: &mut Table, name: &str) -> fmi_layer::Var {
    t.scalar(
        &format!("{name}_code"),
        VarSpec::integer(
            Causality::Parameter,
            0,
            Some(0),
            &format!(
                "{} as an Integer, for importers without Enumerations: {}; 0 uses {name}",
                C::SET_DESCRIPTION,
                C::listing()
            ),
        )
        .max_integer(C::CHOICES.len() as i32),
    )
}

/// The choice of an enumeration variable and its [`choice_code`] twin: the
/// twin when it is set (not 0), else the enumeration.
fn choose<C: Choice>(
    v: &fmi_layer::Values,
    enumeration: fmi_layer::Var,
    code: fmi_layer::Var,
    name: &str,
) -> Result<C, ModelError> {
    match v.int(code) {
        0 => decode::<C>(v.int(enumeration), name),
        c => decode::<C>(c, &format!("{name}_code")),
    }
}

/// The choice an enumeration variable's code stands for; an unknown code is
/// an error, never a default.
fn decode<C: Choice>(code: i32, variable: &str) -> Result<C, ModelError> {
    C::from_code(code).ok_or_else(|| {
        ModelError(format!(
            "{variable} = {code} is not one of {}",
            C::listing()
        ))
    })
}
