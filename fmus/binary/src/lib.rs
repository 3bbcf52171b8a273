//! The FMU binary: `tank-impedance-fmus` linked as the shared library that
//! fmu-build puts into every FMU's `binaries/<platform>/` folder. The FMI 2.0
//! and 3.0 functions (`fmi-layer`) and the model registry
//! (`fmi_layer::models!` in `tank-impedance-fmus`) are `#[no_mangle]` items of
//! those crates; rustc exports them from this cdylib, and fmu-build's linker
//! step cuts the export list to the standard's names (fmu-build/src/exports.rs).

extern crate tank_impedance_fmus as _;
