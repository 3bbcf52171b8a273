//! Only the FMI functions leave the library: the 34 + 75 names of the
//! standards (`fmi_layer::exported_functions`), on every platform, by one
//! mechanism. rustc exports every `#[no_mangle]` function of every crate a
//! cdylib links: the FMI layer's functions, but also fmi-sys's `callback_log`
//! (the Rust half of its importer-side logger) and the registry hook of
//! `fmi_layer::models!`. Each linker exports what the list rustc writes for
//! it names: a version script for GNU ld (Linux), a `.def` file for MinGW's
//! ld (Windows), an `-exported_symbols_list` for ld64.lld (macOS). So
//! fmu-build puts itself between rustc and the linker: it replaces that list
//! with the standard's names ([`link`]) and runs the real linker with the
//! same arguments. (zig's Mach-O linker ignores export lists, which is why
//! macOS is not linked by zig.)

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// Set by the [`linker`] script: the linker to run after filtering.
pub const REAL_LINKER: &str = "FMU_BUILD_REAL_LINKER";

/// The linker rustc is given for one target: a script in `dir` that runs
/// fmu-build as the linker, with `real` (that target's own linker) to run
/// after filtering. One script per target, because a cargo build of several
/// targets shares one environment.
pub fn linker(dir: &Path, real: &Path) -> Result<PathBuf, String> {
    let me = std::env::current_exe().map_err(|e| format!("where is fmu-build itself? {e}"))?;
    let name = real
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "linker".into());
    let script = dir.join(format!("link-through-fmu-build-{name}"));
    let quote = |p: &Path| format!("'{}'", p.display().to_string().replace('\'', r"'\''"));
    let text = format!(
        "#!/bin/sh\n# written by fmu-build (exports.rs): links with {name}, exporting only the FMI functions\n{REAL_LINKER}={} exec {} \"$@\"\n",
        quote(real),
        quote(&me)
    );
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    // rewritten only when it changes, so that cargo sees the same linker
    if std::fs::read_to_string(&script).ok().as_deref() != Some(text.as_str()) {
        std::fs::write(&script, &text).map_err(|e| format!("{}: {e}", script.display()))?;
    }
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&script, std::fs::Permissions::from_mode(0o755))
        .map_err(|e| format!("{}: {e}", script.display()))?;
    Ok(script)
}

/// fmu-build running as the linker: filter the export list, run `real`.
pub fn link(real: OsString) -> ExitCode {
    let args: Vec<OsString> = std::env::args_os().skip(1).collect();
    // on linux64 the host's build scripts and proc macros come through here
    // too (cargo applies a target's linker to the host when the two triples
    // are the same): they link unchanged
    let filtered = match links_the_library(&args) {
        true => filter_export_lists(&args),
        false => Ok(usize::MAX),
    };
    match filtered {
        Ok(0) => {
            eprintln!(
                "fmu-build (as linker): rustc passed no export list (version script, .def, -exported_symbols_list)"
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

/// Whether this link writes the FMU library (`-o …/libtank_impedance_fmu.so`,
/// `.dylib`, or `tank_impedance_fmu.dll`: the cdylib of fmus/binary).
fn links_the_library(args: &[OsString]) -> bool {
    let is_library = |out: &str| {
        let name = Path::new(out)
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let stem = name.strip_prefix("lib").unwrap_or(&name);
        stem.split('.').next() == Some(crate::platforms::LIBRARY)
    };
    args.windows(2)
        .any(|w| w[0] == "-o" && is_library(&w[1].to_string_lossy()))
        || args.iter().any(|a| {
            let a = a.to_string_lossy();
            a.strip_prefix("-o")
                .is_some_and(|out| !out.is_empty() && is_library(out))
        })
}

/// Rewrites each export list among `args` in place; returns how many it
/// found. rustc hands GNU ld `-Wl,--version-script=<file>`, MinGW's ld the
/// `.def` file itself (`-Wl,<dir>/list.def`), and ld64.lld an
/// `-exported_symbols_list <file>`.
fn filter_export_lists(args: &[OsString]) -> Result<usize, String> {
    let mut found = 0;
    let mut after_flag = false;
    for arg in args {
        let arg = arg.to_string_lossy();
        let path = arg.strip_prefix("-Wl,").unwrap_or(&arg);
        let (path, kind) = if let Some(script) = path.strip_prefix("--version-script=") {
            (script, List::VersionScript)
        } else if after_flag {
            (path, List::MachO)
        } else if path.ends_with(".def") && Path::new(path).is_file() {
            (path, List::Def)
        } else {
            after_flag = arg == "-exported_symbols_list";
            continue;
        };
        after_flag = false;
        let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
        let list = standard_list(kind, &text).map_err(|e| format!("{path}: {e}"))?;
        std::fs::write(path, list).map_err(|e| format!("{path}: {e}"))?;
        found += 1;
    }
    Ok(found)
}

/// The export list formats rustc writes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum List {
    VersionScript,
    Def,
    MachO,
}

/// The list, in `kind`'s format, of exactly the standard's functions. `rustc`
/// is the list rustc wrote: each of them must be in it (else the library
/// lacks a function, and the link fails here, naming it).
fn standard_list(kind: List, rustc: &str) -> Result<String, String> {
    let names: Vec<&str> = fmi_layer::exported_functions().collect();
    let listed = |name: &str| {
        rustc
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .any(|w| w == name || (kind == List::MachO && w.strip_prefix('_') == Some(name)))
    };
    if let Some(missing) = names.iter().find(|n| !listed(n)) {
        return Err(format!(
            "rustc's export list lacks {missing}: the library does not define it"
        ));
    }
    let mut out = String::new();
    match kind {
        List::VersionScript => {
            out.push_str("{\n  global:\n");
            for n in &names {
                out.push_str(&format!("    {n};\n"));
            }
            out.push_str("  local:\n    *;\n};\n");
        }
        List::Def => {
            out.push_str("EXPORTS\n");
            for n in &names {
                out.push_str(&format!("  {n}\n"));
            }
        }
        List::MachO => {
            for n in &names {
                out.push_str(&format!("_{n}\n"));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rustc_list(kind: List, extra: &str) -> String {
        let names = fmi_layer::exported_functions();
        match kind {
            List::VersionScript => format!(
                "{{\n  global:\n    {extra};\n{}  local:\n    *;\n}};\n",
                names.map(|n| format!("    {n};\n")).collect::<String>()
            ),
            List::Def => format!(
                "EXPORTS\n  \"{extra}\"\n{}",
                names.map(|n| format!("  \"{n}\"\n")).collect::<String>()
            ),
            List::MachO => format!(
                "_{extra}\n{}",
                names.map(|n| format!("_{n}\n")).collect::<String>()
            ),
        }
    }

    #[test]
    fn every_list_names_the_standards_functions_and_nothing_else() {
        for kind in [List::VersionScript, List::Def, List::MachO] {
            let list = standard_list(kind, &rustc_list(kind, "callback_log")).unwrap();
            assert!(!list.contains("callback_log"), "{kind:?}: {list}");
            for n in fmi_layer::exported_functions() {
                assert!(list.contains(n), "{kind:?}: {n}");
            }
            let count = list.lines().filter(|l| l.contains("fmi")).count();
            assert_eq!(count, 34 + 75, "{kind:?}");
        }
    }

    #[test]
    fn a_function_rustc_did_not_export_fails_the_link() {
        let list = rustc_list(List::Def, "x").replace("fmi2DoStep", "fmi2DoSteps");
        let err = standard_list(List::Def, &list).unwrap_err();
        assert!(err.contains("fmi2DoStep"), "{err}");
    }
}
