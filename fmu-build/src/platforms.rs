//! The platforms an FMU carries binaries for, and how each library is built.
//!
//! `linux64` is built by the cargo that runs fmu-build (rustup's, for the host).
//! Every other target has no rustup standard library on these machines, so it
//! is built by Debian's `rustc-web`/`cargo-web`, which compiles std from
//! `rust-web-src` (`-Zbuild-std`, allowed on a stable compiler by
//! `RUSTC_BOOTSTRAP=1`), into its own target directory so that the two
//! toolchains never overwrite each other's artifacts. Linkers and C compilers
//! are Debian's cross gcc for Windows and aarch64 Linux; for macOS, zig
//! (through cargo-zigbuild, both from PyPI) compiles the C and LLVM's ld64.lld
//! links, and `llvm-lipo` merges the two macOS libraries into one universal
//! file. `scripts/setup.sh` installs all of them.

use crate::{exports, macos_sdk};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The FMU library's crate name (fmus/binary, a cdylib): its file is
/// `lib<name>.so`, `<name>.dll` or `lib<name>.dylib`.
pub const LIBRARY: &str = "tank_impedance_fmu";

/// The package that builds it.
const LIBRARY_PACKAGE: &str = "tank-impedance-fmu-binary";

/// One `binaries/<folder>` of an FMU.
pub struct Platform {
    /// The folder name (FMI 2.0's, or the FMI 3 platform tuple where FMI 2.0 has none).
    pub folder: &'static str,
    /// The Rust targets whose libraries make the binary: two make a universal Mach-O.
    pub targets: &'static [Target],
    /// `so`, `dll`, `dylib`.
    pub extension: &'static str,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Target {
    X86_64Linux,
    Aarch64Linux,
    X86_64Windows,
    X86_64Darwin,
    Aarch64Darwin,
}

impl Target {
    pub fn triple(self) -> &'static str {
        match self {
            Target::X86_64Linux => "x86_64-unknown-linux-gnu",
            Target::Aarch64Linux => "aarch64-unknown-linux-gnu",
            Target::X86_64Windows => "x86_64-pc-windows-gnu",
            Target::X86_64Darwin => "x86_64-apple-darwin",
            Target::Aarch64Darwin => "aarch64-apple-darwin",
        }
    }

    /// The FMI 3.0 platform tuple (`binaries/<tuple>/`): one architecture
    /// per folder, so a universal macOS library is not used there.
    pub fn fmi3_tuple(self) -> &'static str {
        match self {
            Target::X86_64Linux => "x86_64-linux",
            Target::Aarch64Linux => "aarch64-linux",
            Target::X86_64Windows => "x86_64-windows",
            Target::X86_64Darwin => "x86_64-darwin",
            Target::Aarch64Darwin => "aarch64-darwin",
        }
    }

    fn extension(self) -> &'static str {
        match self {
            Target::X86_64Linux | Target::Aarch64Linux => "so",
            Target::X86_64Windows => "dll",
            Target::X86_64Darwin | Target::Aarch64Darwin => "dylib",
        }
    }

    fn file_name(self) -> String {
        match self {
            Target::X86_64Windows => format!("{LIBRARY}.dll"),
            _ => format!("lib{LIBRARY}.{}", self.extension()),
        }
    }

    fn is_apple(self) -> bool {
        matches!(self, Target::X86_64Darwin | Target::Aarch64Darwin)
    }

    /// Debian's cross gcc for the targets it links (macOS is linked by ld64.lld).
    fn gcc_prefix(self) -> Option<&'static str> {
        match self {
            Target::Aarch64Linux => Some("aarch64-linux-gnu"),
            Target::X86_64Windows => Some("x86_64-w64-mingw32"),
            _ => None,
        }
    }
}

pub const PLATFORMS: &[Platform] = &[
    Platform {
        folder: "linux64",
        targets: &[Target::X86_64Linux],
        extension: "so",
    },
    Platform {
        folder: "win64",
        targets: &[Target::X86_64Windows],
        extension: "dll",
    },
    Platform {
        folder: "aarch64-linux",
        targets: &[Target::Aarch64Linux],
        extension: "so",
    },
    Platform {
        folder: "darwin64",
        targets: &[Target::X86_64Darwin, Target::Aarch64Darwin],
        extension: "dylib",
    },
    Platform {
        folder: "aarch64-darwin",
        targets: &[Target::Aarch64Darwin],
        extension: "dylib",
    },
];

/// The oldest macOS the libraries load on (`LC_BUILD_VERSION minos`).
pub const MACOS_DEPLOYMENT_TARGET: &str = "11.0";

pub fn by_folder(folder: &str) -> Result<&'static Platform, String> {
    PLATFORMS
        .iter()
        .find(|p| p.folder == folder)
        .ok_or_else(|| {
            let known: Vec<_> = PLATFORMS.iter().map(|p| p.folder).collect();
            format!(
                "unknown platform {folder:?}: choose from {}",
                known.join(", ")
            )
        })
}

/// One binary of one platform, ready to be zipped.
pub struct Binary {
    /// The path inside the FMU without the model identifier: `binaries/win64/`, `dll`.
    pub folder: &'static str,
    pub extension: &'static str,
    pub bytes: Vec<u8>,
}

/// The binaries of one build: the same libraries, in FMI 2.0's folders (a
/// universal library in `darwin64`) and in FMI 3.0's (one per target).
pub struct Binaries {
    pub fmi2: Vec<Binary>,
    pub fmi3: Vec<Binary>,
}

/// Every target the placed platforms need, each once, in table order.
fn targets(placed: &[(&'static Platform, &'static str)]) -> Vec<Target> {
    let mut targets: Vec<Target> = Vec::new();
    for (p, _) in placed {
        for t in p.targets {
            if !targets.contains(t) {
                targets.push(*t);
            }
        }
    }
    targets
}

/// Where built libraries are, and how to build them.
pub struct Builder {
    pub root: PathBuf,
    /// Reuse what is already built instead of running cargo.
    pub no_build: bool,
}

impl Builder {
    fn host_target_dir(&self) -> PathBuf {
        std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| self.root.join("target"))
    }

    /// The linux64 library's own target directory. With `--target` equal to
    /// the host, cargo applies the target's linker (fmu-build) to build
    /// scripts and proc macros too; in the host's directory they would
    /// flip-flop between that and the plain linker of every other build,
    /// and each would rebuild all of them (measured: 70 crates, about a
    /// minute, for every FMU build the harness makes).
    fn linux64_target_dir(&self) -> PathBuf {
        self.host_target_dir().join("linux64")
    }

    /// The cross builds' own target directory, beside the host's.
    fn cross_target_dir(&self) -> PathBuf {
        self.host_target_dir().join("cross")
    }

    /// Where the linker scripts live (exports.rs).
    fn linker_dir(&self) -> PathBuf {
        self.host_target_dir().join("fmu-build-linkers")
    }

    fn library(&self, t: Target) -> PathBuf {
        match t {
            Target::X86_64Linux => self
                .linux64_target_dir()
                .join(t.triple())
                .join("release")
                .join(t.file_name()),
            _ => self
                .cross_target_dir()
                .join(t.triple())
                .join("release")
                .join(t.file_name()),
        }
    }

    /// Builds every target the platforms need, then reads (and for a universal
    /// binary, merges) their libraries. `placed` says which folder each
    /// platform's binary goes in: its own, or another (the aarch64 library in
    /// `linux64`, for importers that only look there).
    pub fn binaries(
        &self,
        placed: &[(&'static Platform, &'static str)],
    ) -> Result<Binaries, String> {
        let targets = targets(placed);
        if !self.no_build {
            self.build(&targets)?;
        }
        // FMI 3.0: one folder per target, named by its platform tuple
        let fmi3 = targets
            .iter()
            .map(|&t| {
                Ok(Binary {
                    folder: t.fmi3_tuple(),
                    extension: t.extension(),
                    bytes: read(&self.library(t))?,
                })
            })
            .collect::<Result<_, String>>()?;
        let mut out = Vec::new();
        for (p, folder) in placed {
            let bytes = match p.targets {
                [one] => read(&self.library(*one))?,
                several => self.universal(p.folder, several)?,
            };
            out.push(Binary {
                folder,
                extension: p.extension,
                bytes,
            });
        }
        Ok(Binaries { fmi2: out, fmi3 })
    }

    fn build(&self, targets: &[Target]) -> Result<(), String> {
        if targets.contains(&Target::X86_64Linux) {
            if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
                return Err("linux64 is built by the host's cargo: run fmu-build on x86_64 Linux, or leave linux64 out of --platforms".into());
            }
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            // the native runner, which run-paper.sh and the Python tests use
            run(Command::new(&cargo)
                .args(["build", "--release", "--locked", "-p", "tank-impedance"])
                .current_dir(&self.root))?;
            // the library, linked through fmu-build for its export list, in
            // a target directory of its own (see linux64_target_dir)
            let var = Target::X86_64Linux
                .triple()
                .replace('-', "_")
                .to_uppercase();
            run(Command::new(&cargo)
                .args([
                    "build",
                    "--release",
                    "--locked",
                    "-p",
                    LIBRARY_PACKAGE,
                    "--lib",
                ])
                .args(["--target", Target::X86_64Linux.triple()])
                .arg("--target-dir")
                .arg(self.linux64_target_dir())
                .env(
                    format!("CARGO_TARGET_{var}_LINKER"),
                    exports::linker(&self.linker_dir(), Path::new("cc"))?,
                )
                .current_dir(&self.root))?;
        }
        let gcc: Vec<Target> = targets
            .iter()
            .copied()
            .filter(|t| t.gcc_prefix().is_some())
            .collect();
        let apple: Vec<Target> = targets.iter().copied().filter(|t| t.is_apple()).collect();
        if gcc.is_empty() && apple.is_empty() {
            return Ok(());
        }
        let toolchain = Toolchain::find()?;
        if !gcc.is_empty() {
            let mut cmd = toolchain.command(&toolchain.cargo, &self.root, &self.cross_target_dir());
            for t in &gcc {
                let prefix = t.gcc_prefix().expect("filtered");
                let var = t.triple().replace('-', "_");
                let tool = |name: &str| format!("{prefix}-{name}");
                need(&tool("gcc"), "its gcc cross compiler")?;
                let linker_var = format!("CARGO_TARGET_{}_LINKER", var.to_uppercase());
                // the linker exports what rustc's export list (a version
                // script, a .def file) names: fmu-build writes it
                let real = PathBuf::from(tool("gcc"));
                cmd.env(&linker_var, exports::linker(&self.linker_dir(), &real)?);
                cmd.env(
                    format!("CARGO_TARGET_{}_RUSTFLAGS", var.to_uppercase()),
                    remap_paths(&self.cross_target_dir()),
                )
                .env(format!("CC_{var}"), tool("gcc"))
                .env(format!("AR_{var}"), tool("ar"))
                .env(
                    format!("BINDGEN_EXTRA_CLANG_ARGS_{var}"),
                    format!(
                        "-isystem {} -isystem /usr/{prefix}/include",
                        toolchain.clang_include.display()
                    ),
                );
            }
            cross_build(cmd, &gcc)?;
        }
        if !apple.is_empty() {
            let zigbuild = zigbuild(&self.root)?;
            // cargo-zigbuild runs `$CARGO build` with zig as the C compiler
            // (fmi-sys's logger.c); the linker is LLVM's ld64.lld, see below
            let mut zig = toolchain.command(&zigbuild, &self.root, &self.cross_target_dir());
            // cargo-zigbuild finds zig (python-zig, from the ziglang package) beside itself
            let dir = zigbuild.parent().map(Path::to_path_buf).unwrap_or_default();
            let path = std::env::var_os("PATH").unwrap_or_default();
            let paths = std::iter::once(dir).chain(std::env::split_paths(&path));
            zig.env(
                "PATH",
                std::env::join_paths(paths).map_err(|e| e.to_string())?,
            );
            let zig_lib = zig_lib(&zigbuild)?;
            // zig's Mach-O linker ignores export lists: link with ld64.lld
            // against a libSystem stub made from zig's (macos_sdk.rs), through
            // fmu-build, which cuts rustc's export list to the FMI functions
            let sdk = macos_sdk::write(&self.cross_target_dir().join("macos-sdk"), &zig_lib)?;
            let lld = llvm_tool("ld64.lld")?;
            zig.env("CARGO", &toolchain.cargo)
                .env("MACOSX_DEPLOYMENT_TARGET", MACOS_DEPLOYMENT_TARGET)
                .env("SDKROOT", &sdk)
                // rustc strips Apple binaries with rust-objcopy, which Debian lacks
                .env("CARGO_PROFILE_RELEASE_STRIP", "false");
            let headers = format!(
                "-isystem {} -isystem {}",
                zig_lib.join("include").display(),
                zig_lib.join("libc/include/any-darwin-any").display()
            );
            let linker = exports::linker(&self.linker_dir(), &lld)?;
            for t in &apple {
                let var = t.triple().replace('-', "_").to_uppercase();
                // bindgen parses fmi2Functions.h (stdlib.h, stddef.h) for the
                // target with zig's macOS headers. bindgen reads the dashed
                // name first, and cargo-zigbuild sets that one itself unless it
                // is set, with results that vary with its environment.
                zig.env(format!("BINDGEN_EXTRA_CLANG_ARGS_{}", t.triple()), &headers)
                    // after cargo-zigbuild's own -C linker, so these win
                    .env(
                        format!("CARGO_TARGET_{var}_RUSTFLAGS"),
                        format!(
                            "-Clinker={} -Clinker-flavor=ld64.lld {}",
                            linker.display(),
                            remap_paths(&self.cross_target_dir())
                        ),
                    );
            }
            cross_build(zig, &apple)?;
        }
        Ok(())
    }

    /// One Mach-O holding every target's library (`llvm-lipo -create`).
    fn universal(&self, folder: &str, targets: &[Target]) -> Result<Vec<u8>, String> {
        let out = self
            .cross_target_dir()
            .join(format!("universal-{folder}"))
            .join(format!("lib{LIBRARY}.dylib"));
        std::fs::create_dir_all(out.parent().expect("a parent"))
            .map_err(|e| format!("{}: {e}", out.display()))?;
        let lipo = llvm_tool("llvm-lipo")?;
        let mut cmd = Command::new(lipo);
        cmd.arg("-create").arg("-output").arg(&out);
        for t in targets {
            cmd.arg(self.library(*t));
        }
        run(&mut cmd)?;
        read(&out)
    }
}

/// Paths under the target directory (generated sources such as fmi-sys's
/// bindings, named in panic messages) as `/target/...`, so that the library
/// does not depend on where the checkout is.
fn remap_paths(target_dir: &Path) -> String {
    format!("--remap-path-prefix={}=/target", target_dir.display())
}

fn cross_build(mut cmd: Command, targets: &[Target]) -> Result<(), String> {
    cmd.args([
        "build",
        "-Zbuild-std=std,panic_abort",
        "--release",
        "--locked",
        "-p",
        LIBRARY_PACKAGE,
        "--lib",
    ]);
    for t in targets {
        cmd.args(["--target", t.triple()]);
    }
    run(&mut cmd)
}

/// Debian's Rust toolchain, which can build std for any target.
struct Toolchain {
    cargo: PathBuf,
    rustc: PathBuf,
    rustdoc: PathBuf,
    /// clang's builtin headers (stddef.h), which bindgen cannot find for a
    /// foreign target without a clang binary.
    clang_include: PathBuf,
}

impl Toolchain {
    fn find() -> Result<Toolchain, String> {
        let path = |var: &str, default: &str| {
            PathBuf::from(std::env::var(var).unwrap_or_else(|_| default.to_string()))
        };
        let t = Toolchain {
            cargo: path("FMU_BUILD_CROSS_CARGO", "/usr/bin/cargo"),
            rustc: path("FMU_BUILD_CROSS_RUSTC", "/usr/bin/rustc"),
            rustdoc: path("FMU_BUILD_CROSS_RUSTDOC", "/usr/bin/rustdoc"),
            clang_include: clang_include()?,
        };
        for (p, what) in [(&t.cargo, "cargo-web"), (&t.rustc, "rustc-web")] {
            if !p.is_file() {
                return Err(format!(
                    "{} not found: the platforms other than linux64 are built with Debian's {what} and rust-web-src \
                     (scripts/setup.sh installs them), or choose --platforms linux64",
                    p.display()
                ));
            }
        }
        Ok(t)
    }

    /// `program` (this cargo, or cargo-zigbuild, which runs it) with the
    /// toolchain's environment.
    fn command(&self, program: &Path, root: &Path, target_dir: &Path) -> Command {
        let mut cmd = Command::new(program);
        cmd.current_dir(root)
            .env("RUSTC", &self.rustc)
            .env("RUSTDOC", &self.rustdoc)
            .env("RUSTC_BOOTSTRAP", "1")
            .env("CARGO_TARGET_DIR", target_dir)
            // what rustup's cargo set for fmu-build itself must not leak into the other toolchain
            // the macOS build turns stripping off (below); the host's build
            // scripts and proc macros get one setting in both builds, so
            // that the second reuses the first's instead of compiling them
            // all again
            .env("CARGO_PROFILE_RELEASE_BUILD_OVERRIDE_STRIP", "false")
            .env_remove("RUSTUP_TOOLCHAIN")
            .env_remove("RUSTC_WRAPPER")
            .env_remove("CARGO_ENCODED_RUSTFLAGS");
        cmd
    }
}

fn clang_include() -> Result<PathBuf, String> {
    let mut found: Vec<PathBuf> = glob_dirs(Path::new("/usr/lib"), "llvm-")
        .into_iter()
        .flat_map(|llvm| glob_dirs(&llvm.join("lib").join("clang"), ""))
        .map(|v| v.join("include"))
        .filter(|inc| inc.join("stddef.h").is_file())
        .collect();
    found.sort();
    found
        .pop()
        .ok_or_else(|| "clang's builtin headers (/usr/lib/llvm-*/lib/clang/*/include) not found: install libclang-dev".into())
}

fn glob_dirs(dir: &Path, prefix: &str) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter(|e| e.file_name().to_string_lossy().starts_with(prefix))
                .map(|e| e.path())
                .filter(|p| p.is_dir())
                .collect()
        })
        .unwrap_or_default()
}

/// `llvm-lipo` and friends, versioned or not.
pub fn llvm_tool(name: &str) -> Result<PathBuf, String> {
    if let Some(p) = on_path(name) {
        return Ok(p);
    }
    let mut versioned: Vec<PathBuf> = glob_dirs(Path::new("/usr/lib"), "llvm-")
        .into_iter()
        .map(|d| d.join("bin").join(name))
        .filter(|p| p.is_file())
        .collect();
    versioned.sort();
    versioned
        .pop()
        .ok_or_else(|| {
            format!("{name} not found: install llvm (libclang-dev pulls it in) and lld-16 (scripts/setup.sh does)")
        })
}

/// cargo-zigbuild: `$FMU_BUILD_ZIGBUILD`, the repository's `.venv`, or PATH.
fn zigbuild(root: &Path) -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("FMU_BUILD_ZIGBUILD") {
        return Ok(PathBuf::from(p));
    }
    let venv = root.join(".venv").join("bin").join("cargo-zigbuild");
    if venv.is_file() {
        return Ok(venv);
    }
    on_path("cargo-zigbuild").ok_or_else(|| {
        "cargo-zigbuild not found: the macOS libraries are linked by zig through cargo-zigbuild \
         (pip install cargo-zigbuild; scripts/setup.sh puts it in .venv), or leave darwin64 and aarch64-darwin out of --platforms"
            .into()
    })
}

/// zig's own `lib` folder (its clang and macOS libc headers), in the
/// `ziglang` package of the Python environment cargo-zigbuild is in.
fn zig_lib(zigbuild: &Path) -> Result<PathBuf, String> {
    let venv = zigbuild
        .parent()
        .and_then(Path::parent)
        .map(|v| v.join("lib"))
        .unwrap_or_default();
    glob_dirs(&venv, "python")
        .into_iter()
        .map(|py| py.join("site-packages").join("ziglang").join("lib"))
        .find(|lib| lib.join("libc/include/any-darwin-any/stdlib.h").is_file())
        .ok_or_else(|| {
            format!(
                "zig's macOS headers not found beside {} (pip install ziglang into the same environment)",
                zigbuild.display()
            )
        })
}

fn on_path(name: &str) -> Option<PathBuf> {
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join(name))
            .find(|p| p.is_file())
    })
}

fn need(tool: &str, what: &str) -> Result<(), String> {
    if on_path(tool).is_some() {
        Ok(())
    } else {
        Err(format!(
            "{tool} ({what}) not found: scripts/setup.sh installs it"
        ))
    }
}

fn run(cmd: &mut Command) -> Result<(), String> {
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {:?}: {e}", cmd.get_program()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{:?} failed ({status})", cmd.get_program()))
    }
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path)
        .map_err(|e| format!("{}: {e} (build it, or drop --no-build)", path.display()))
}
