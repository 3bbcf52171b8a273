//! The FMI 2.0 co-simulation layer. It knows instances, states, value
//! references, logging and XML. It knows nothing about impedances or tanks:
//! a model is anything that implements [`Model`] over a [`Table`] of variables.

pub mod abi;
mod instance;
mod model;
mod state;
mod table;
mod xml;

pub use model::{Described, Model, ModelError, ModelFactory, Values};
pub use table::{
    Causality, EnumType, Kind, MatVar, Table, Var, VarSpec, Variability, VecVar, MAGNITUDE_LIMIT,
};
pub use xml::{guid, model_description, model_description_generated_at};
