//! Every FMU carries a binary for every platform, each exports the FMI
//! functions and nothing else, and the ones this machine can run (win64 under
//! Wine, aarch64-linux under qemu) give the linux64 run's outputs bit for bit.
//!
//! These need the multi-platform FMUs, which take a cross-build of the
//! library per target: run-tests.sh builds them into dist/ and runs
//! `FMU_HARNESS_DIST=dist cargo test -p fmu-harness --test integration -- --ignored platforms::`.

use fmu_harness::fmu;
use fmu_harness::platform::{
    binary, closed_loop, exports, fat_arches, mach_o_build, platform, PLATFORMS,
};

fn ids() -> Vec<String> {
    let ids = fmu_harness::fmu::all_ids();
    assert_eq!(ids.len(), 13, "{ids:?}");
    ids
}

#[test]
#[ignore = "needs the multi-platform FMUs: run-tests.sh runs it with FMU_HARNESS_DIST=dist"]
fn every_fmu_carries_every_platform_and_exports_only_the_fmi_functions() {
    let fmi2 = fmu_harness::platform::exported_functions();
    assert_eq!(fmi2.len(), 34 + 75);
    for id in ids() {
        let f = fmu(&id);
        for p in PLATFORMS {
            let path = binary(f, p);
            assert!(path.is_file(), "{id} lacks {}", path.display());
            for (arch, names) in exports(&path) {
                // Mach-O names carry a leading underscore
                let want: Vec<String> = match p.extension {
                    "dylib" => fmi2.iter().map(|n| format!("_{n}")).collect(),
                    _ => fmi2.clone(),
                };
                assert_eq!(names, want, "{id} {} {arch}", p.folder);
            }
        }
    }
}

#[test]
#[ignore = "needs the multi-platform FMUs: run-tests.sh runs it with FMU_HARNESS_DIST=dist"]
fn the_macos_binaries_have_the_right_architectures_and_minimum_os() {
    for id in ids() {
        let f = fmu(&id);
        let universal = std::fs::read(binary(f, platform("darwin64"))).unwrap();
        let arches = fat_arches(&universal).expect("darwin64 is a universal Mach-O");
        let mut names: Vec<&str> = arches.iter().map(|(a, _)| a.as_str()).collect();
        names.sort();
        assert_eq!(names, ["arm64", "x86_64"], "{id}");
        for (arch, range) in &arches {
            let (a, minos) = mach_o_build(&universal[range.clone()]);
            assert_eq!(&a, arch);
            assert_eq!(minos.as_deref(), Some("11.0"), "{id} darwin64 {arch}");
        }
        let arm = std::fs::read(binary(f, platform("aarch64-darwin"))).unwrap();
        assert!(fat_arches(&arm).is_none(), "aarch64-darwin is thin");
        assert_eq!(mach_o_build(&arm), ("arm64".into(), Some("11.0".into())));
        // the arm64 half of the universal file is the aarch64-darwin library
        let (_, range) = arches.iter().find(|(a, _)| a == "arm64").unwrap();
        assert!(universal[range.clone()] == arm[..], "{id}");
    }
}

/// 5 s: the valve starts to work after 3.3 s.
const STEPS: usize = 5000;

/// The C importer's closed loop with the valve working (T_0 = T_min), on
/// one platform's binaries.
fn run(folder: &str) -> fmu_harness::platform::Trace {
    closed_loop(
        platform(folder),
        fmu("ImpedanceScenario"),
        fmu("TankImpedanceController"),
        fmu("ImpedancePlant"),
        STEPS,
        0.1,
    )
}

fn assert_identical(folder: &str) {
    let (here, there) = (run("linux64"), run(folder));
    assert_eq!(here.columns, there.columns);
    assert_eq!(there.rows.len(), STEPS);
    let valve = here
        .columns
        .iter()
        .position(|c| c == "TankImpedanceController.valve")
        .unwrap();
    assert!(
        here.rows.iter().any(|r| f64::from_bits(r[valve]) < 1.0),
        "the valve never worked"
    );
    for (k, (a, b)) in here.rows.iter().zip(&there.rows).enumerate() {
        for (j, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                x == y,
                "step {k}, {}: linux64 {} ({x:016x}), {folder} {} ({y:016x})",
                here.columns[j],
                f64::from_bits(*x),
                f64::from_bits(*y)
            );
        }
    }
}

#[test]
#[ignore = "needs the multi-platform FMUs: run-tests.sh runs it with FMU_HARNESS_DIST=dist"]
fn win64_under_wine_gives_the_linux64_outputs_bit_for_bit() {
    assert_identical("win64");
}

#[test]
#[ignore = "needs the multi-platform FMUs: run-tests.sh runs it with FMU_HARNESS_DIST=dist"]
fn aarch64_linux_under_qemu_gives_the_linux64_outputs_bit_for_bit() {
    assert_identical("aarch64-linux");
}
