//! The FMUs through their C ABI, in-process, in one test binary: every output
//! against the native model, and the committed XML and docs/variables.md.

mod fmu_outputs;
mod model_description;
