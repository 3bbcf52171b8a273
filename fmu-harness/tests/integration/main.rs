//! The FMUs as an independent importer loads them, in one test binary (the
//! FMUs are built, or read from `$FMU_HARNESS_DIST`, once per process).
//! `tests/memory.rs` stays a binary of its own: it measures the process's heap.
//! The other platforms' binaries (`platforms`, ignored here):
//! `FMU_HARNESS_DIST=$PWD/dist cargo test -p fmu-harness --release --test integration -- --ignored platforms::`.

mod c_importer;
mod fmi3_hostile;
mod hostile;
mod lifecycle;
mod paper_update;
mod platforms;
mod state;
mod values;
