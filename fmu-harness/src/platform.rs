//! The other platforms' binaries, as their importers get them: read as PE,
//! ELF and Mach-O files (exports, architectures, minimum OS), and run by the
//! C importer (`c/closed_loop.c`) compiled for each platform that can run
//! here: natively, under Wine, under qemu.

use crate::description::ModelDescription;
use crate::Fmu;
use object::read::macho::{FatArch, MachHeader};
use object::{Object, ObjectSymbol};
use std::path::{Path, PathBuf};
use std::process::Command;

/// One `binaries/<folder>` an FMU carries.
pub struct Platform {
    pub folder: &'static str,
    pub extension: &'static str,
    /// How the C importer runs it here; `None`: built, checked, not run.
    pub runs: Option<Runner>,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Runner {
    Native,
    Wine,
    Qemu,
}

pub const PLATFORMS: &[Platform] = &[
    Platform {
        folder: "linux64",
        extension: "so",
        runs: Some(Runner::Native),
    },
    Platform {
        folder: "win64",
        extension: "dll",
        runs: Some(Runner::Wine),
    },
    Platform {
        folder: "aarch64-linux",
        extension: "so",
        runs: Some(Runner::Qemu),
    },
    Platform {
        folder: "darwin64",
        extension: "dylib",
        runs: None,
    },
    Platform {
        folder: "aarch64-darwin",
        extension: "dylib",
        runs: None,
    },
];

pub fn platform(folder: &str) -> &'static Platform {
    PLATFORMS
        .iter()
        .find(|p| p.folder == folder)
        .unwrap_or_else(|| panic!("no platform {folder}"))
}

/// `<fmu>/binaries/<folder>/<id>.<extension>`.
pub fn binary(f: &Fmu, p: &Platform) -> PathBuf {
    f.dir
        .join("binaries")
        .join(p.folder)
        .join(format!("{}.{}", f.id, p.extension))
}

/// The names a binary exports (the PE export table, the ELF dynamic symbols,
/// the Mach-O external symbols), sorted; for a universal Mach-O, each
/// architecture's with its name.
pub fn exports(path: &Path) -> Vec<(String, Vec<String>)> {
    let data = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let of = |bytes: &[u8]| -> Vec<String> {
        let file = object::File::parse(bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut names: Vec<String> = file
            .exports()
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .iter()
            .map(|e| String::from_utf8_lossy(e.name()).into_owned())
            .collect();
        // ELF: only what the dynamic symbol table defines (object lists it all)
        if let object::File::Elf64(elf) = &file {
            let defined: Vec<String> = elf
                .dynamic_symbols()
                .filter(|s| s.is_definition() && s.is_global())
                .filter_map(|s| s.name().ok().map(String::from))
                .collect();
            names.retain(|n| defined.contains(n));
        }
        names.sort();
        names
    };
    match fat_arches(&data) {
        Some(arches) => arches
            .into_iter()
            .map(|(arch, range)| (arch, of(&data[range])))
            .collect(),
        None => vec![(String::new(), of(&data))],
    }
}

/// A universal Mach-O's architectures and where each one's file is.
pub fn fat_arches(data: &[u8]) -> Option<Vec<(String, std::ops::Range<usize>)>> {
    let fat = object::read::macho::MachOFatFile32::parse(data).ok()?;
    Some(
        fat.arches()
            .iter()
            .map(|a| {
                let name = match a.architecture() {
                    object::Architecture::X86_64 => "x86_64".to_string(),
                    object::Architecture::Aarch64 => "arm64".to_string(),
                    other => format!("{other:?}"),
                };
                let (off, size) = a.file_range();
                (name, off as usize..(off + size) as usize)
            })
            .collect(),
    )
}

/// A thin Mach-O's architecture and `LC_BUILD_VERSION` minimum macOS, as
/// `(arch, "major.minor")`.
pub fn mach_o_build(data: &[u8]) -> (String, Option<String>) {
    let header =
        object::macho::MachHeader64::<object::Endianness>::parse(data, 0).expect("a 64-bit Mach-O");
    let endian = header.endian().expect("its endianness");
    let arch = match header.cputype(endian) {
        object::macho::CPU_TYPE_X86_64 => "x86_64",
        object::macho::CPU_TYPE_ARM64 => "arm64",
        _ => "other",
    };
    let mut minos = None;
    let mut commands = header
        .load_commands(endian, data, 0)
        .expect("load commands");
    while let Some(c) = commands.next().expect("a load command") {
        if let Ok(object::read::macho::LoadCommandVariant::BuildVersion(v)) = c.variant() {
            if v.platform.get(endian) == object::macho::PLATFORM_MACOS {
                let m = v.minos.get(endian);
                minos = Some(format!("{}.{}", m >> 16, (m >> 8) & 0xff));
            }
        }
    }
    (arch.to_string(), minos)
}

/// fmi-sys's copy of the FMI 2.0 headers.
pub fn fmi2_headers() -> PathBuf {
    let headers = fmi_sys_dir().join("fmi-standard2").join("headers");
    assert!(
        headers.join("fmi2Functions.h").is_file(),
        "{}",
        headers.display()
    );
    headers
}

/// The 75 FMI 3.0 functions, as the standard's `fmi3FunctionTypes.h` (fmi-sys's
/// copy) declares them: one `fmi3XxxTYPE` typedef each.
pub fn fmi3_functions() -> Vec<String> {
    let path = fmi_sys_dir()
        .join("fmi-standard3")
        .join("headers")
        .join("fmi3FunctionTypes.h");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut names: Vec<String> = text
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter_map(|w| w.strip_suffix("TYPE"))
        .filter(|w| w.starts_with("fmi3"))
        .map(String::from)
        .collect();
    names.sort();
    names.dedup();
    names
}

/// What every binary exports: the 34 FMI 2.0 functions of the harness's
/// table and the 75 FMI 3.0 functions of the standard's header, sorted.
pub fn exported_functions() -> Vec<String> {
    let mut all: Vec<String> = crate::standard::TABLE
        .iter()
        .map(|(f, _)| f.to_string())
        .chain(fmi3_functions())
        .collect();
    all.sort();
    all
}

/// Where fmi-sys's sources are, found through `cargo metadata`.
fn fmi_sys_dir() -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--locked"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    // the manifest path of the fmi-sys package (a package has a version
    // next to its name; a dependency on fmi-sys has a source there)
    let at = text
        .find("\"name\":\"fmi-sys\",\"version\"")
        .expect("fmi-sys in the metadata");
    let key = "\"manifest_path\":\"";
    let start = text[at..]
        .find(key)
        .map(|i| at + i + key.len())
        .expect("its manifest path");
    let end = start + text[start..].find('"').unwrap();
    let manifest = PathBuf::from(&text[start..end]);
    manifest.parent().unwrap().to_path_buf()
}

fn c_source(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("c")
        .join(name)
}

fn run_ok(cmd: &mut Command, what: &str) {
    let status = cmd
        .status()
        .unwrap_or_else(|e| panic!("{what}: cannot run {:?}: {e}", cmd.get_program()));
    assert!(status.success(), "{what} failed ({status})");
}

/// `closed_loop.c` compiled for a platform, in a folder of its own, once
/// per test process (tests running in parallel share it).
pub fn compile_closed_loop(p: &'static Platform) -> PathBuf {
    static BUILT: std::sync::Mutex<Vec<(&'static str, PathBuf)>> =
        std::sync::Mutex::new(Vec::new());
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, exe)) = built.iter().find(|(f, _)| *f == p.folder) {
        return exe.clone();
    }
    let exe = compile_closed_loop_now(p);
    built.push((p.folder, exe.clone()));
    exe
}

fn compile_closed_loop_now(p: &Platform) -> PathBuf {
    let dir = crate::fmu::work_dir()
        .join("c")
        .join(format!("{}-{}", p.folder, std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let src = c_source("closed_loop.c");
    let (cc, exe, libs): (&str, PathBuf, &[&str]) = match p.runs {
        Some(Runner::Native) => ("cc", dir.join("closed_loop"), &["-ldl"]),
        Some(Runner::Qemu) => ("aarch64-linux-gnu-gcc", dir.join("closed_loop"), &["-ldl"]),
        Some(Runner::Wine) => ("x86_64-w64-mingw32-gcc", dir.join("closed_loop.exe"), &[]),
        None => panic!("{} is not run here", p.folder),
    };
    let mut cmd = Command::new(cc);
    cmd.args(["-std=c99", "-O2", "-Wall", "-Werror", "-I"])
        .arg(fmi2_headers());
    if p.runs != Some(Runner::Wine) {
        cmd.arg("-D_POSIX_C_SOURCE=200809L");
    }
    cmd.arg("-o").arg(&exe).arg(&src).args(libs);
    run_ok(&mut cmd, &format!("compiling closed_loop.c with {cc}"));
    if p.runs == Some(Runner::Wine) {
        // Wine 8 lacks bcryptprimitives.dll (Windows 10+ has it), which Rust's
        // std imports for ProcessPrng: a stand-in beside the test program,
        // never inside an FMU
        let mut stub = Command::new(cc);
        stub.args(["-shared", "-O2", "-Wall", "-Werror", "-o"])
            .arg(dir.join("bcryptprimitives.dll"))
            .arg(c_source("bcryptprimitives_stub.c"))
            .arg("-ladvapi32");
        run_ok(&mut stub, "compiling the bcryptprimitives stand-in");
    }
    exe
}

/// A path as the program on that platform opens it (Wine maps `/` to `Z:`).
fn native_path(p: &Platform, path: &Path) -> String {
    match p.runs {
        Some(Runner::Wine) => format!("Z:{}", path.display()).replace('/', "\\"),
        _ => path.display().to_string(),
    }
}

/// The Real outputs of an FMU, in value-reference order.
pub fn real_outputs(md: &ModelDescription) -> Vec<String> {
    md.model_variables
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.real.is_some())
        .map(|v| v.name.clone())
        .collect()
}

/// What one run of the C importer printed: the bits of every output of the
/// controller, then the scenario, then the plant, at each communication
/// point; and the columns' names.
pub struct Trace {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<u64>>,
}

/// Runs the closed loop of the three FMUs' binaries for platform `p` with
/// the C importer: `steps` steps of 1 ms, the controller's tank starting at `t_0`.
pub fn closed_loop(
    p: &'static Platform,
    scenario: &Fmu,
    controller: &Fmu,
    plant: &Fmu,
    steps: usize,
    t_0: f64,
) -> Trace {
    let exe = compile_closed_loop(p);
    let list = |f: &Fmu, names: &[String]| {
        names
            .iter()
            .map(|n| f.md.vr(n).to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let names = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let signals = names(&["x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext"]);
    let (c_all, s_all, p_all) = (
        real_outputs(&controller.md),
        real_outputs(&scenario.md),
        real_outputs(&plant.md),
    );
    let lib = |f: &Fmu| native_path(p, &binary(f, p));
    let config = format!(
        "steps {steps}\nscenario.so {}\nscenario.guid {}\ncontroller.so {}\ncontroller.guid {}\nplant.so {}\nplant.guid {}\n\
         controller.params {}\ncontroller.values {t_0}\nscenario.out {}\ncontroller.in {} {}\nplant.out {}\nplant.in {}\ncontroller.out {}\n\
         controller.all {}\nscenario.all {}\nplant.all {}\n",
        lib(scenario),
        scenario.md.guid,
        lib(controller),
        controller.md.guid,
        lib(plant),
        plant.md.guid,
        controller.md.vr("T_0"),
        list(scenario, &signals),
        list(controller, &signals),
        list(controller, &names(&["x", "v"])),
        list(plant, &names(&["x", "v"])),
        list(plant, &names(&["F_tau", "F_ext"])),
        list(controller, &names(&["F_tau"])),
        list(controller, &c_all),
        list(scenario, &s_all),
        list(plant, &p_all),
    );
    // one configuration per run: tests in parallel use the same program
    static RUNS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = RUNS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let cfg = exe.with_file_name(format!("closed_loop-{n}.cfg"));
    std::fs::write(&cfg, config).unwrap();
    let mut cmd = match p.runs {
        Some(Runner::Native) => Command::new(&exe),
        Some(Runner::Qemu) => {
            let mut c = Command::new("qemu-aarch64");
            c.args(["-L", "/usr/aarch64-linux-gnu"]).arg(&exe);
            c
        }
        Some(Runner::Wine) => {
            let mut c = Command::new("wine");
            c.arg(&exe)
                .env("WINEPREFIX", crate::fmu::work_dir().join("wine-prefix"))
                .env("WINEDEBUG", "-all")
                // no Mono or Gecko installer dialogs on the first start
                .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
            c
        }
        None => panic!("{} is not run here", p.folder),
    };
    cmd.arg(native_path(p, &cfg));
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("running the {} closed loop: {e}", p.folder));
    assert!(
        out.status.success(),
        "the {} closed loop failed ({}): {}",
        p.folder,
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<Vec<u64>> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            l.split(' ')
                .map(|h| u64::from_str_radix(h, 16).unwrap_or_else(|e| panic!("{h:?}: {e}")))
                .collect()
        })
        .collect();
    let columns = c_all
        .iter()
        .map(|n| format!("{}.{n}", controller.id))
        .chain(s_all.iter().map(|n| format!("{}.{n}", scenario.id)))
        .chain(p_all.iter().map(|n| format!("{}.{n}", plant.id)))
        .collect();
    Trace { columns, rows }
}
