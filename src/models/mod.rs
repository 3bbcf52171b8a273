//! One adapter per FMU: each maps a core type onto its variable table. These
//! are the only files that know both the science and the FMI layer's
//! [`Model`](crate::fmi::Model) trait.

mod controller;
mod null;
mod plant;
mod scenario;

use crate::choice::Choice;
use crate::fmi::{Causality, EnumType, ModelError, ModelFactory, VarSpec};

pub use controller::ControllerFmu;
pub use null::NullFmu;
pub use plant::PlantFmu;
pub use scenario::ScenarioFmu;

/// Every model in the shared library; `fmi2Instantiate` picks one by GUID.
pub const FACTORIES: &[ModelFactory] = &[
    ControllerFmu::<1>::FACTORY,
    PlantFmu::<1>::FACTORY,
    ScenarioFmu::<1>::FACTORY,
    ControllerFmu::<3>::FACTORY,
    PlantFmu::<3>::FACTORY,
    ScenarioFmu::<3>::FACTORY,
    NullFmu::FACTORY,
];

/// `TankImpedanceController` for N = 1, `TankImpedanceController3` for N = 3.
fn identifier(base: &str, n: usize) -> String {
    if n == 1 {
        base.to_string()
    } else {
        format!("{base}{n}")
    }
}

fn axis(desc: &str, n: usize, i: usize) -> String {
    if n == 1 {
        desc.to_string()
    } else {
        format!("{desc} (axis {})", i + 1)
    }
}

fn entry(desc: &str, n: usize, i: usize, j: usize) -> String {
    if n == 1 {
        desc.to_string()
    } else {
        format!("{desc} (row {}, column {})", i + 1, j + 1)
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
