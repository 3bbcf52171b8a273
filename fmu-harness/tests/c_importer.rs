//! The three FMUs driven by an importer written in C (`c/closed_loop.c`): the
//! standard's `fmi2Functions.h` types (from the headers fmi-sys ships), dlopen,
//! a variadic logger, allocation callbacks. On linux64 its outputs must equal,
//! bit for bit, the same loop driven from Rust; the same program is meant to
//! run the other platforms' binaries (under Wine and qemu) against this run.

use fmu_harness::{fmu, paper_run, PaperRun};
use std::path::PathBuf;
use std::process::Command;

/// fmi-sys's copy of the FMI 2.0 headers, found through `cargo metadata`.
fn fmi2_headers() -> PathBuf {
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
    // the manifest path of the fmi-sys package
    let at = text
        .find("\"name\":\"fmi-sys\"")
        .expect("fmi-sys in the metadata");
    let key = "\"manifest_path\":\"";
    let start = text[at..]
        .find(key)
        .map(|i| at + i + key.len())
        .expect("its manifest path");
    let end = start + text[start..].find('"').unwrap();
    let manifest = PathBuf::from(&text[start..end]);
    let headers = manifest
        .parent()
        .unwrap()
        .join("fmi-standard2")
        .join("headers");
    assert!(
        headers.join("fmi2Functions.h").is_file(),
        "{}",
        headers.display()
    );
    headers
}

fn compile() -> PathBuf {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("c")
        .join("closed_loop.c");
    let dir = fmu_harness::fmu::work_dir();
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join("closed_loop");
    let status = Command::new("cc")
        .args([
            "-std=c99",
            "-D_POSIX_C_SOURCE=200809L",
            "-O2",
            "-Wall",
            "-Werror",
            "-I",
        ])
        .arg(fmi2_headers())
        .arg("-o")
        .arg(&exe)
        .arg(&src)
        .arg("-ldl")
        .status()
        .expect("a C compiler (cc)");
    assert!(status.success(), "compiling {}", src.display());
    exe
}

#[test]
fn a_c_importer_gets_exactly_what_the_rust_importer_gets() {
    let exe = compile();
    let (s, c, p) = (
        fmu("ImpedanceScenario"),
        fmu("TankImpedanceController"),
        fmu("ImpedancePlant"),
    );
    let so = |f: &fmu_harness::Fmu| {
        f.dir
            .join("binaries")
            .join("linux64")
            .join(format!("{}.so", f.id))
    };
    let list = |f: &fmu_harness::Fmu, names: &[&str]| {
        names
            .iter()
            .map(|n| f.md.vr(n).to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let signals = ["x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext"];
    let steps = 5000;
    let t_0 = 0.1; // = T_min: the valve has to work from the start
    let config = format!(
        "steps {steps}\nscenario.so {}\nscenario.guid {}\ncontroller.so {}\ncontroller.guid {}\nplant.so {}\nplant.guid {}\n\
         controller.params {}\ncontroller.values {t_0}\nscenario.out {}\ncontroller.in {} {}\nplant.out {}\nplant.in {}\ncontroller.out {}\n",
        so(s).display(),
        s.md.guid,
        so(c).display(),
        c.md.guid,
        so(p).display(),
        p.md.guid,
        c.md.vr("T_0"),
        list(s, &signals),
        list(c, &signals),
        list(c, &["x", "v"]),
        list(p, &["x", "v"]),
        list(p, &["F_tau", "F_ext"]),
        list(c, &["F_tau", "e", "T", "passivity_margin", "valve"]),
    );
    let cfg = exe.with_extension("cfg");
    std::fs::write(&cfg, config).unwrap();
    let out = Command::new(&exe)
        .arg(&cfg)
        .output()
        .expect("the C importer runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<Vec<u64>> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            l.split(' ')
                .map(|h| u64::from_str_radix(h, 16).unwrap())
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), steps);

    let rust = paper_run(
        "c-compare",
        PaperRun {
            t_0,
            ..PaperRun::new("exponential", "exact", steps)
        },
    );
    assert_eq!(rust.failed, None);
    for (k, row) in rows.iter().enumerate() {
        let want = [rust.f_tau[k], rust.e[k], rust.tank[k], rust.margin[k]].map(f64::to_bits);
        assert_eq!(&row[..4], &want, "step {k}: C and Rust importers differ");
    }
    let valve_min = rows
        .iter()
        .map(|r| f64::from_bits(r[4]))
        .fold(1.0, f64::min);
    assert!(
        valve_min < 1.0,
        "the valve closed at some point (min {valve_min})"
    );
}
