//! The FMUs under test, as an importer gets them: `.fmu` archives, unpacked,
//! their `modelDescription.xml` read, their `binaries/linux64/<id>.so` loaded.
//!
//! The archives are built from the current sources the first time a test
//! process asks for one (`cargo run -p fmu-build --release -- --platforms
//! linux64` into `target/fmu-harness/dist`), so a test can never run against a stale
//! library: cargo rebuilds whatever changed and does nothing otherwise.
//! `FMU_HARNESS_DIST=<dir>` tests prebuilt FMUs instead (e.g. under valgrind,
//! where run-tests.sh has just built them).

use crate::description::ModelDescription;
use fmi_sys::fmi2::Fmi2Binding;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// One unpacked FMU with its library loaded.
pub struct Fmu {
    pub id: String,
    pub dir: PathBuf,
    pub md: ModelDescription,
    pub lib: Fmi2Binding,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-harness lives in the workspace")
        .to_path_buf()
}

/// Where the harness keeps what it builds and unpacks: `<target>/fmu-harness`.
pub fn work_dir() -> PathBuf {
    target_dir().join("fmu-harness")
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"))
}

/// Where the `.fmu` files are: built now from the sources, or `$FMU_HARNESS_DIST`.
pub fn dist() -> &'static Path {
    static DIST: OnceLock<PathBuf> = OnceLock::new();
    DIST.get_or_init(|| {
        if let Some(d) = std::env::var_os("FMU_HARNESS_DIST") {
            return PathBuf::from(d);
        }
        let out = target_dir().join("fmu-harness").join("dist");
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let status = Command::new(cargo)
            .args([
                "run",
                "--quiet",
                "--release",
                "--locked",
                "-p",
                "fmu-build",
                "--",
                // the harness loads linux64; the other platforms are tested
                // against the full build (tests/integration/platforms.rs)
                "--platforms",
                "linux64",
                "--out",
            ])
            .arg(&out)
            .current_dir(workspace_root())
            .status()
            .expect("cargo runs");
        assert!(status.success(), "building the FMUs failed ({status})");
        out
    })
}

/// Unpacks `<dist>/<id>.fmu` into a folder of this process and loads it.
fn open(id: &str) -> Fmu {
    let archive = dist().join(format!("{id}.fmu"));
    let file =
        std::fs::File::open(&archive).unwrap_or_else(|e| panic!("{}: {e}", archive.display()));
    let mut zip =
        zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{}: {e}", archive.display()));
    let dir = target_dir()
        .join("fmu-harness")
        .join("unpacked")
        .join(format!("{id}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    zip.extract(&dir)
        .unwrap_or_else(|e| panic!("unpacking {}: {e}", archive.display()));
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
        .expect("the FMU has a modelDescription.xml");
    let md = ModelDescription::parse(&xml).unwrap_or_else(|e| panic!("{id}: {e}"));
    let identifier = md.co_simulation.model_identifier.clone();
    assert_eq!(identifier, id, "the archive's name is its model identifier");
    let so = dir
        .join("binaries")
        .join("linux64")
        .join(format!("{identifier}.so"));
    // SAFETY: loading a shared library runs its initialisers; this is the FMU under test
    let lib = unsafe { Fmi2Binding::new(&so) }.unwrap_or_else(|e| panic!("{}: {e}", so.display()));
    Fmu {
        id: id.to_string(),
        dir,
        md,
        lib,
    }
}

/// The FMU with model identifier `id`, unpacked and loaded once per process.
pub fn fmu(id: &str) -> &'static Fmu {
    static ALL: OnceLock<std::sync::Mutex<Vec<&'static Fmu>>> = OnceLock::new();
    let all = ALL.get_or_init(Default::default);
    let mut all = all.lock().unwrap();
    if let Some(f) = all.iter().find(|f| f.id == id) {
        return f;
    }
    let f: &'static Fmu = Box::leak(Box::new(open(id)));
    all.push(f);
    f
}

/// The model identifiers of every `.fmu` in [`dist`].
pub fn all_ids() -> Vec<String> {
    ids_in(dist())
}

/// The model identifiers of every `.fmu` in `dir`, sorted.
pub fn ids_in(dir: &Path) -> Vec<String> {
    let mut ids: Vec<String> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            e.file_name()
                .to_str()
                .and_then(|n| n.strip_suffix(".fmu"))
                .map(String::from)
        })
        .collect();
    ids.sort();
    ids
}
