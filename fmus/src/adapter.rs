//! What every adapter shares: the [`Adapter`] trait that turns a model into a
//! [`ModelFactory`], the FMU-state helpers, the table builders' shorthands and
//! a [`Choice`] as an FMI enumeration (with its Integer twin). These are the
//! only files that know both the science and the FMI layer's
//! [`Model`](fmi_layer::Model) trait.

use fmi_layer::{Causality, EnumType, Model, ModelError, ModelFactory, Product, Table, VarSpec};
use serde::{de::DeserializeOwned, Serialize};
use tank_impedance_core::Choice;

/// What every adapter has: a variable table with the typed handles its
/// builder returned, and a fresh (uninitialized) model over those handles.
/// [`factory`] turns it into the library's [`ModelFactory`].
pub(crate) trait Adapter: Model + Sized + 'static {
    /// The typed value references (`Var`, `VecVar<N>`, `MatVar<N>`).
    type Vars: Copy;
    /// The table, and the handles into it.
    fn describe() -> (Table, Self::Vars);
    /// The model before initialization.
    fn fresh(vars: Self::Vars) -> Self;
}

/// Who makes the FMUs, from this crate's Cargo metadata.
const PRODUCT: Product = Product {
    // the project, whichever crate of it holds the adapters
    name: "tank-impedance",
    version: env!("CARGO_PKG_VERSION"),
    authors: env!("CARGO_PKG_AUTHORS"),
    license: env!("CARGO_PKG_LICENSE"),
    year: 2026,
};

pub(crate) fn table_of<A: Adapter>() -> Table {
    let mut table = A::describe().0;
    table.product = PRODUCT;
    table
}

fn create<A: Adapter>() -> Box<dyn Model> {
    Box::new(A::fresh(A::describe().1))
}

/// The factory of an adapter: one line per model in [`FACTORIES`].
pub(crate) const fn factory<A: Adapter>() -> ModelFactory {
    ModelFactory {
        table: table_of::<A>,
        create: create::<A>,
    }
}

/// A model's own memory as FMU-state bytes (postcard), `None` before
/// initialization; the FMI layer wraps them with its header and checksum.
pub(crate) fn save_state<S: Serialize>(state: Option<S>) -> Vec<u8> {
    postcard::to_stdvec(&state).expect("a model state serializes")
}

/// The memory [`save_state`] wrote; an error names the model.
pub(crate) fn restore_state<S: DeserializeOwned>(
    model: &str,
    bytes: &[u8],
) -> Result<Option<S>, ModelError> {
    postcard::from_bytes(bytes).map_err(|e| ModelError(format!("{model} state is corrupt ({e})")))
}

/// `TankImpedanceController` for N = 1, `TankImpedanceController3` for N = 3.
pub(crate) fn identifier(base: &str, n: usize) -> String {
    if n == 1 {
        base.to_string()
    } else {
        format!("{base}{n}")
    }
}

/// A real parameter.
pub(crate) fn param(unit: Option<&'static str>, start: f64, desc: &str) -> VarSpec {
    VarSpec::real(Causality::Parameter, unit, start, desc)
}

/// A real input.
pub(crate) fn input(unit: Option<&'static str>, start: f64, desc: &str) -> VarSpec {
    VarSpec::real(Causality::Input, unit, start, desc)
}

/// A real output.
pub(crate) fn output(unit: Option<&'static str>, desc: &str) -> VarSpec {
    VarSpec::real(Causality::Output, unit, 0.0, desc)
}

pub(crate) fn diagonal(i: usize, j: usize, v: f64) -> f64 {
    if i == j {
        v
    } else {
        0.0
    }
}

/// The FMI enumeration type of a [`Choice`]: its items are the choices' names
/// and descriptions, their values the choices' codes.
pub(crate) fn enum_type<C: Choice>() -> EnumType {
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
pub(crate) fn choice_code<C: Choice>(t: &mut Table, name: &str) -> fmi_layer::Var {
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
pub(crate) fn choose<C: Choice>(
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
pub(crate) fn decode<C: Choice>(code: i32, variable: &str) -> Result<C, ModelError> {
    C::from_code(code).ok_or_else(|| {
        ModelError(format!(
            "{variable} = {code} is not one of {}",
            C::listing()
        ))
    })
}
