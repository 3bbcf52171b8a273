//! fmu-build's platform options: `--aarch64-in-linux64` writes aarch64-only
//! FMUs with the aarch64 library in `linux64` (for importers that look only
//! there), and `--platforms` refuses a folder it does not know.

use std::io::Read;
use std::path::Path;
use std::process::Command;

fn fmu_build(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-build"))
        .args(args)
        .output()
        .expect("fmu-build runs")
}

/// The ELF machine of a shared library (183 is aarch64, 62 x86_64).
fn elf_machine(bytes: &[u8]) -> u16 {
    assert_eq!(&bytes[..4], b"\x7fELF");
    u16::from_le_bytes([bytes[18], bytes[19]])
}

#[test]
fn aarch64_in_linux64_puts_the_aarch64_library_where_old_importers_look() {
    let out = std::env::temp_dir().join(format!("fmu-build-arm-{}", std::process::id()));
    let run = fmu_build(&["--aarch64-in-linux64", "--out", out.to_str().unwrap()]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let mut count = 0;
    for entry in std::fs::read_dir(&out).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() || path.extension().is_some_and(|e| e == "ssp") {
            continue; // fmi3/, below; the SSP package holds these FMUs
        }
        let id = path.file_stem().unwrap().to_str().unwrap().to_string();
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let mut binaries: Vec<String> = zip
            .file_names()
            .filter(|n| n.starts_with("binaries/"))
            .map(String::from)
            .collect();
        binaries.sort();
        assert_eq!(
            binaries,
            [
                format!("binaries/aarch64-linux/{id}.so"),
                format!("binaries/linux64/{id}.so")
            ],
            "{}",
            path.display()
        );
        for name in &binaries {
            let mut bytes = Vec::new();
            zip.by_name(name).unwrap().read_to_end(&mut bytes).unwrap();
            assert_eq!(elf_machine(&bytes), 183, "{name} is not aarch64");
        }
        count += 1;
    }
    assert_eq!(count, tank_impedance_fmus::FACTORIES.len());
    // FMI 3.0 names platforms by tuple: the aarch64 library is aarch64-linux only
    for entry in std::fs::read_dir(out.join("fmi3")).unwrap() {
        let path = entry.unwrap().path();
        let id = path.file_stem().unwrap().to_str().unwrap().to_string();
        let zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let binaries: Vec<&str> = zip
            .file_names()
            .filter(|n| n.starts_with("binaries/"))
            .collect();
        assert_eq!(binaries, [format!("binaries/aarch64-linux/{id}.so")]);
        count += 1;
    }
    assert_eq!(count, 2 * tank_impedance_fmus::FACTORIES.len());
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn an_unknown_platform_is_refused_with_the_known_ones() {
    let run = fmu_build(&["--platforms", "linux64,win32", "--out", "/nonexistent"]);
    assert!(!run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("unknown platform \"win32\"") && err.contains("aarch64-darwin"),
        "{err}"
    );
    assert!(!Path::new("/nonexistent").exists());
}
