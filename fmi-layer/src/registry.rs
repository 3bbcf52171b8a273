//! The models of the shared library. The crate that holds them defines
//! `fmi_layer_registered_models` with [`models!`](crate::models); the FMI
//! layer's instantiation functions read it here. Their tables, GUIDs and
//! tokens are built once, on the first instantiation.

use crate::model::{Described, ModelFactory};
use std::sync::OnceLock;

unsafe extern "Rust" {
    /// Defined once per library by [`models!`](crate::models).
    safe fn fmi_layer_registered_models() -> &'static [ModelFactory];
}

/// Every registered model's table, GUID and token.
pub fn described() -> &'static [Described] {
    static MODELS: OnceLock<Vec<Described>> = OnceLock::new();
    MODELS.get_or_init(|| Described::all(fmi_layer_registered_models()))
}
