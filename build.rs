//! Link settings of the FMU library per target.
//!
//! Only the FMI functions may be exported. rustc exports every `#[no_mangle]`
//! function of every crate it links, and fmi-sys has one (`callback_log`, the
//! Rust side of its C logger, which importers use and the FMU does not). On
//! Linux, GNU ld's `--exclude-libs ALL` hides the symbols of the linked
//! archives (the dependencies' rlibs), leaving this crate's own. Windows and
//! macOS builds are handled by fmu-build (fmu-build/src/exports.rs).
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    match std::env::var("CARGO_CFG_TARGET_OS").as_deref() {
        Ok("linux") => println!("cargo:rustc-cdylib-link-arg=-Wl,--exclude-libs,ALL"),
        // a dylib names itself by its install name: not the build folder's path
        Ok("macos") => {
            println!("cargo:rustc-cdylib-link-arg=-Wl,-install_name,@rpath/libtank_impedance.dylib")
        }
        _ => {}
    }
}
