//! Only the FMI functions leave the library. rustc exports every `#[no_mangle]`
//! function of every crate a cdylib links, and fmi-sys has one that the FMU
//! does not use (`callback_log`, the Rust half of its importer-side logger).
//! - Linux: `build.rs` hides the dependencies' symbols with GNU ld's
//!   `--exclude-libs ALL`.
//! - Windows and macOS: MinGW's ld and ld64.lld export exactly what the list
//!   rustc writes names (a `.def` file, an `-exported_symbols_list`), so
//!   fmu-build puts itself between rustc and the linker: it cuts every name
//!   that is not an `fmi2*`/`fmi3*` function out of that list, then runs the
//!   real linker with the same arguments ([`link`]). (zig's Mach-O linker
//!   ignores export lists, which is why macOS is not linked by zig.)

use std::ffi::OsString;
use std::path::Path;
use std::process::{Command, ExitCode};

/// Set on the cross builds' linker calls: the linker to run after filtering.
pub const REAL_LINKER: &str = "FMU_BUILD_REAL_LINKER";

/// The path rustc is given as the linker.
pub fn this_program() -> Result<std::path::PathBuf, String> {
    std::env::current_exe().map_err(|e| format!("where is fmu-build itself? {e}"))
}

/// A name an FMU exports: Mach-O lists carry a leading underscore.
pub fn is_fmi_function(name: &str) -> bool {
    let name = name.strip_prefix('_').unwrap_or(name);
    name.starts_with("fmi2") || name.starts_with("fmi3")
}

/// fmu-build running as the linker: filter the export list, run `real`.
pub fn link(real: OsString) -> ExitCode {
    let args: Vec<OsString> = std::env::args_os().skip(1).collect();
    match filter_export_lists(&args) {
        Ok(0) => {
            eprintln!(
                "fmu-build (as linker): rustc passed no export list (.def, -exported_symbols_list)"
            );
            return ExitCode::FAILURE;
        }
        Ok(_) => {}
        Err(e) => {
            eprintln!("fmu-build (as linker): {e}");
            return ExitCode::FAILURE;
        }
    }
    match Command::new(&real).args(&args).status() {
        Ok(s) if s.success() => ExitCode::SUCCESS,
        Ok(s) => {
            eprintln!("fmu-build (as linker): {real:?} failed ({s})");
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("fmu-build (as linker): cannot run {real:?}: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Rewrites each export list among `args` in place; returns how many it
/// found. rustc hands MinGW's ld the `.def` file itself (`-Wl,<dir>/list.def`)
/// and ld64.lld an `-exported_symbols_list <file>`.
fn filter_export_lists(args: &[OsString]) -> Result<usize, String> {
    let mut found = 0;
    let mut after_flag = false;
    for arg in args {
        let arg = arg.to_string_lossy();
        let path = arg.strip_prefix("-Wl,").unwrap_or(&arg);
        if after_flag || (path.ends_with(".def") && Path::new(path).is_file()) {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
            std::fs::write(path, keep_fmi_functions(&text)).map_err(|e| format!("{path}: {e}"))?;
            found += 1;
        }
        after_flag = arg == "-exported_symbols_list";
    }
    Ok(found)
}

/// The list without the lines naming other symbols. A `.def` file starts
/// with `EXPORTS` and has one (quoted) name per line, maybe followed by a
/// keyword such as `DATA`; a Mach-O list has one `_name` per line.
fn keep_fmi_functions(list: &str) -> String {
    let mut out = String::new();
    for line in list.lines() {
        let name = line
            .split_whitespace()
            .next()
            .unwrap_or("")
            .trim_matches('"');
        if name.is_empty() || name == "EXPORTS" || is_fmi_function(name) {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_def_file_keeps_its_header_and_the_fmi_functions() {
        let def = "EXPORTS\n  \"callback_log\"\n  \"fmi2DoStep\"\n  \"fmi2GetReal\"\n";
        assert_eq!(
            keep_fmi_functions(def),
            "EXPORTS\n  \"fmi2DoStep\"\n  \"fmi2GetReal\"\n"
        );
    }

    #[test]
    fn a_mach_o_list_keeps_the_underscored_fmi_functions() {
        let list = "_callback_log\n_fmi2DoStep\n_fmi3DoStep\n";
        assert_eq!(keep_fmi_functions(list), "_fmi2DoStep\n_fmi3DoStep\n");
    }
}
