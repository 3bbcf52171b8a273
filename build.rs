//! Only the 34 `fmi2*` functions may be exported from the FMU library. rustc
//! exports every `#[no_mangle]` function of every crate it links, and fmi-sys
//! has one (`callback_log`, the Rust side of its C logger, which importers use
//! and the FMU does not). GNU ld's `--exclude-libs ALL` hides the symbols of
//! the linked archives (the dependencies' rlibs), leaving this crate's own.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--exclude-libs,ALL");
    }
}
