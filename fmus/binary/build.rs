//! Link settings of the FMU library per target.
//!
//! Only the FMI functions may be exported. rustc exports every `#[no_mangle]`
//! function of every crate it links, and fmi-sys has one (`callback_log`, the
//! Rust side of its C logger, which importers use and the FMU does not). On
//! every platform fmu-build links the library through itself and cuts the
//! export list rustc writes to the standard's functions
//! (fmu-build/src/exports.rs); a plain `cargo build` of this crate exports
//! that one extra name too.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    match std::env::var("CARGO_CFG_TARGET_OS").as_deref() {
        // a dylib names itself by its install name: not the build folder's
        // path. fmu-build links macOS with ld64.lld itself, so these are the
        // linker's own arguments, not a compiler driver's -Wl list.
        Ok("macos") => {
            println!("cargo:rustc-cdylib-link-arg=-install_name");
            println!("cargo:rustc-cdylib-link-arg=@rpath/libtank_impedance_fmu.dylib");
            // no local symbols: their names carry cargo's per-checkout hashes
            println!("cargo:rustc-cdylib-link-arg=-x");
        }
        // MinGW's ld keeps the COFF symbol table, whose names carry cargo's
        // per-checkout hashes, and may stamp the link time into the header
        Ok("windows") => {
            println!("cargo:rustc-cdylib-link-arg=-Wl,--strip-all");
            println!("cargo:rustc-cdylib-link-arg=-Wl,--no-insert-timestamp");
        }
        _ => {}
    }
}
