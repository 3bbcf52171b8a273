//! Two builds of the same sources, every platform's library compiled and
//! linked again in between (the library crate, fmus/binary, is touched: it
//! holds only the link, so this costs one link per platform, not a compile
//! of every model), give byte-identical `.fmu` files: fixed zip order
//! and timestamps, no link time in any binary, and a `generationDateAndTime`
//! taken from `SOURCE_DATE_EPOCH` (or the commit), never from the wall clock.
//! (Two cold builds in different clones were compared by hand: see
//! docs/platforms.md for the one difference, the DLL's import order.)

use std::path::{Path, PathBuf};
use std::process::Command;

/// `fmu-build --out OUT`, dated by `epoch`; `--no-build` where only the
/// packaging is compared. (SOURCE_DATE_EPOCH is an input of fmi-sys's C
/// build, which the cc crate tracks: a build with another epoch would
/// compile fmi-sys and everything above it again for every platform.)
fn build(out: &PathBuf, epoch: Option<&str>, no_build: bool) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_fmu-build"));
    cmd.arg("--out").arg(out);
    if no_build {
        cmd.arg("--no-build");
    }
    match epoch {
        Some(e) => cmd.env("SOURCE_DATE_EPOCH", e),
        None => cmd.env_remove("SOURCE_DATE_EPOCH"),
    };
    let run = cmd.output().expect("fmu-build runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
}

fn xml_of(fmu: &PathBuf) -> String {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut xml)
        .unwrap();
    xml
}

#[test]
fn two_builds_are_byte_identical_and_dated_by_the_source() {
    let base = std::env::temp_dir().join(format!("fmu-build-repro-{}", std::process::id()));
    let (a, b, c) = (base.join("a"), base.join("b"), base.join("c"));
    // as a user builds: no SOURCE_DATE_EPOCH (the XML is dated by the commit),
    // so that nothing in the environment hides a linker's own time stamp
    build(&a, None, false);
    std::thread::sleep(std::time::Duration::from_millis(1100)); // a wall clock would now differ
                                                                // the library's source is touched (its time only), so that cargo compiles
                                                                // and links every platform's library again: a linker that stamps the time
                                                                // (MinGW's ld does by default) would change the bytes
    let lib_rs = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmus/binary/src/lib.rs");
    std::fs::File::options()
        .append(true)
        .open(&lib_rs)
        .and_then(|f| f.set_modified(std::time::SystemTime::now()))
        .unwrap_or_else(|e| panic!("{}: {e}", lib_rs.display()));
    build(&b, None, false);
    let fmus = |dir: &Path| -> Vec<std::path::PathBuf> {
        let mut all = Vec::new();
        for sub in [dir.to_path_buf(), dir.join("fmi3")] {
            for e in std::fs::read_dir(&sub).unwrap() {
                let path = e.unwrap().path();
                if path.is_file() {
                    all.push(path.strip_prefix(dir).unwrap().to_path_buf());
                }
            }
        }
        all.sort();
        all
    };
    let names = fmus(&a);
    let fmus_per_version = tank_impedance_fmus::FACTORIES.len();
    let n_packages = tank_impedance_fmus::experiment::packages::packages().len();
    let packages = names
        .iter()
        .filter(|n| n.extension() == Some("ssp".as_ref()));
    assert_eq!(
        packages.count(),
        n_packages,
        "every SSP package fmu-build declares"
    );
    assert_eq!(
        names.len(),
        2 * fmus_per_version + n_packages,
        "every FMU in FMI 2.0 and 3.0 and the SSP packages: {names:?}"
    );
    assert_eq!(fmus(&b), names);
    for name in &names {
        let (x, y) = (
            std::fs::read(a.join(name)).unwrap(),
            std::fs::read(b.join(name)).unwrap(),
        );
        assert!(x == y, "{name:?} differs between two builds");
    }
    // the date: packaging alone, from the libraries just built
    build(&c, Some("1765692000"), true);
    let xml = xml_of(&c.join("TankImpedanceController.fmu"));
    assert!(
        xml.contains(r#"generationDateAndTime="2025-12-14T06:00:00Z""#),
        "{}",
        &xml[..600]
    );
    for attribute in [
        "author=",
        "version=\"0.1.0\"",
        "copyright=",
        "license=\"MIT OR Apache-2.0\"",
    ] {
        assert!(xml.contains(attribute), "{attribute}");
    }
    // the same build dated otherwise differs only in that attribute, and keeps its GUID
    build(&c, Some("0"), true);
    let other = xml_of(&c.join("TankImpedanceController.fmu"));
    assert_eq!(
        other.replace(r#"generationDateAndTime="1970-01-01T00:00:00Z""#, ""),
        xml.replace(r#"generationDateAndTime="2025-12-14T06:00:00Z""#, "")
    );
    let _ = std::fs::remove_dir_all(&base);
}
