//! Packaging: builds the shared library for every platform, writes every
//! model's modelDescription.xml from its variable table, and zips
//! `dist/<id>.fmu` (FMI 2.0) and `dist/fmi3/<id>.fmu` (FMI 3.0), and packs the
//! paper experiment as `dist/PaperExperiment.ssp` (SSP 1.0). One library
//! serves both versions: it exports the fmi2 and the fmi3 functions.
//!
//! `cargo run -p fmu-build --release -- --out dist` (every platform)
//! `cargo run -p fmu-build --release -- --out dist --platforms linux64,win64`
//! `cargo run -p fmu-build --release -- --out dist-arm --aarch64-in-linux64`
//! `cargo run -p fmu-build --release -- --out dist --cross-check dist/cross-check`
//! `cargo run -p fmu-build --release -- --out dist --fmi-versions 3` (FMI 3.0 only)
//! `cargo run -p fmu-build -- --xml-only modelDescription` (regenerate the committed XML)

mod cross_check;
mod documentation;
mod exports;
mod icon;
mod macos_sdk;
mod package;
mod platforms;
mod ssp;

use clap::Parser;
use package::FmiVersion;
use platforms::{by_folder, Builder, Platform, PLATFORMS};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use tank_impedance_fmus::FACTORIES;

#[derive(Parser)]
#[command(about = "Build the tank-impedance FMUs")]
struct Args {
    /// Where the .fmu files go.
    #[arg(long, default_value = "dist")]
    out: PathBuf,
    /// The binaries/<platform> folders to build, comma-separated: linux64,
    /// win64, aarch64-linux, darwin64 (universal x86_64 + arm64),
    /// aarch64-darwin. Every one by default.
    #[arg(long, value_delimiter = ',', conflicts_with = "aarch64_in_linux64")]
    platforms: Vec<String>,
    /// FMUs for aarch64 Linux only, with the aarch64 library in
    /// binaries/linux64 (and in binaries/aarch64-linux): for importers that
    /// look only in linux64 on aarch64 (fmpy 0.3.x, rust-fmi).
    #[arg(long)]
    aarch64_in_linux64: bool,
    /// The FMI versions to write, comma-separated: 2 (dist/<id>.fmu), 3
    /// (dist/fmi3/<id>.fmu). Both by default.
    #[arg(long, value_delimiter = ',', default_values = ["2", "3"])]
    fmi_versions: Vec<FmiVersion>,
    /// Only write <id>.xml (FMI 2.0) and fmi3/<id>.xml (FMI 3.0) for every
    /// model into this folder, and docs/variables.md (no build, no zip).
    #[arg(long)]
    xml_only: Option<PathBuf>,
    /// Also write an FMI Cross-Check submission into this folder (for
    /// example dist/cross-check): the FMUs with reference results and inputs.
    #[arg(long)]
    cross_check: Option<PathBuf>,
    /// Use the already-built libraries instead of running cargo build.
    #[arg(long)]
    no_build: bool,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives in the workspace")
        .to_path_buf()
}

/// Which platform's library goes into which `binaries/` folder.
fn placement(args: &Args) -> Result<Vec<(&'static Platform, &'static str)>, String> {
    if args.aarch64_in_linux64 {
        let arm = by_folder("aarch64-linux")?;
        return Ok(vec![(arm, "linux64"), (arm, "aarch64-linux")]);
    }
    if args.platforms.is_empty() {
        return Ok(PLATFORMS.iter().map(|p| (p, p.folder)).collect());
    }
    let mut placed: Vec<(&'static Platform, &'static str)> = Vec::new();
    for name in &args.platforms {
        let p = by_folder(name.trim())?;
        if !placed.iter().any(|(q, _)| q.folder == p.folder) {
            placed.push((p, p.folder));
        }
    }
    // the order of the zip entries is the table's, whatever order was asked
    placed.sort_by_key(|(p, _)| PLATFORMS.iter().position(|q| q.folder == p.folder));
    Ok(placed)
}

/// Where one version's files go: FMI 2.0 in `dir` itself (as before FMI 3.0
/// existed), FMI 3.0 in `dir/fmi3`.
fn version_dir(dir: &Path, version: FmiVersion) -> PathBuf {
    match version {
        FmiVersion::Fmi2 => dir.to_path_buf(),
        FmiVersion::Fmi3 => dir.join("fmi3"),
    }
}

fn run(args: Args) -> Result<(), String> {
    if let Some(dir) = &args.xml_only {
        for &version in &args.fmi_versions {
            let dir = version_dir(dir, version);
            std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            for f in FACTORIES {
                let t = (f.table)();
                let path = dir.join(format!("{}.xml", t.model_identifier));
                std::fs::write(&path, version.model_description(&t, None))
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                println!("wrote {}", path.display());
            }
        }
        // the same tables as a page for people (committed, like the XML)
        let page = workspace_root().join("docs/variables.md");
        std::fs::write(&page, tank_impedance_fmus::variables::page())
            .map_err(|e| format!("{}: {e}", page.display()))?;
        println!("wrote {}", page.display());
        return Ok(());
    }
    let root = workspace_root();
    let placed = placement(&args)?;
    let builder = Builder {
        root: root.clone(),
        no_build: args.no_build,
    };
    let binaries = builder.binaries(&placed)?;
    let generated = package::source_time(&root)?;
    let icon = icon::icon();
    for &version in &args.fmi_versions {
        let out = version_dir(&args.out, version);
        std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        let shared = package::Shared {
            version,
            binaries: match version {
                FmiVersion::Fmi2 => &binaries.fmi2,
                FmiVersion::Fmi3 => &binaries.fmi3,
            },
            icon: &icon,
            generated: generated.as_deref(),
        };
        for f in FACTORIES {
            let t = (f.table)();
            let path = package::write_fmu(&out, &t, &shared)?;
            println!("wrote {}", path.display());
        }
    }
    // the SSP packages (the paper's, the Panda's) of the FMI 2.0 FMUs just written
    if args.fmi_versions.contains(&FmiVersion::Fmi2) {
        for path in ssp::write(&args.out)? {
            println!("wrote {}", path.display());
        }
    }
    if let Some(root) = &args.cross_check {
        if !args.fmi_versions.contains(&FmiVersion::Fmi2) {
            return Err("--cross-check packs the FMI 2.0 FMUs: keep 2 in --fmi-versions".into());
        }
        for dir in cross_check::write_tree(root, &args.out)? {
            println!("wrote {}", dir.display());
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    // rustc runs fmu-build as the linker of every platform's library (exports.rs)
    if let Some(real) = std::env::var_os(exports::REAL_LINKER) {
        return exports::link(real);
    }
    match run(Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
