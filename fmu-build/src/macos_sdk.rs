//! A stand-in macOS SDK for linking: `usr/lib/libSystem.tbd` (and `libc`,
//! `libm`, which the real SDK also points at libSystem), made from the stub
//! zig ships.
//!
//! The macOS libraries are linked by LLVM's ld64.lld, because zig's own
//! Mach-O linker ignores export lists (every Rust symbol would leave the
//! library). ld64.lld reads text stubs (`.tbd`) for the system libraries, and
//! zig's stub names its architectures in a way LLVM does not parse
//! (`arm64e.x1-macos`) and lists arm64 only as arm64e. So each target list is
//! rewritten: the unknown names go, `arm64e` becomes `arm64`. The symbols are
//! zig's, untouched.

use std::path::{Path, PathBuf};

/// Writes the SDK under `dir` from zig's `lib` folder; returns its root.
pub fn write(dir: &Path, zig_lib: &Path) -> Result<PathBuf, String> {
    let src = zig_lib.join("libc/darwin/libSystem.tbd");
    let text = std::fs::read_to_string(&src).map_err(|e| format!("{}: {e}", src.display()))?;
    let stub = for_lld(&text);
    let lib = dir.join("usr").join("lib");
    std::fs::create_dir_all(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    for name in ["libSystem.tbd", "libc.tbd", "libm.tbd"] {
        let path = lib.join(name);
        // unchanged bytes keep the file's time, so cargo sees nothing new
        if std::fs::read_to_string(&path).ok().as_deref() != Some(stub.as_str()) {
            std::fs::write(&path, &stub).map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    Ok(dir.to_path_buf())
}

/// The stub with every `[ ... ]` list's architecture names made LLVM's.
fn for_lld(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find('[') {
        let Some(close) = rest[open..].find(']').map(|c| open + c) else {
            break;
        };
        out.push_str(&rest[..=open]);
        let items: Vec<String> = rest[open + 1..close]
            .split(',')
            .map(str::trim)
            .filter(|item| !item.is_empty() && !item.starts_with("arm64e.x1-"))
            .map(|item| match item.strip_prefix("arm64e-") {
                Some(platform) => format!("arm64-{platform}"),
                None => item.to_string(),
            })
            .collect();
        out.push(' ');
        out.push_str(&items.join(", "));
        out.push_str(" ]");
        rest = &rest[close + 1..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_lists_lose_arm64e_x1_and_name_arm64() {
        let tbd = "targets:  [ x86_64-macos, arm64e-macos, \n   arm64e.x1-macos, arm64e.x1-maccatalyst ]\n\
                   symbols: [ _abort, _exit ]\n";
        assert_eq!(
            for_lld(tbd),
            "targets:  [ x86_64-macos, arm64-macos ]\nsymbols: [ _abort, _exit ]\n"
        );
    }
}
