//! The three FMUs driven by an importer written in C (`c/closed_loop.c`): the
//! standard's `fmi2Functions.h` types (from the headers fmi-sys ships), dlopen,
//! a variadic logger, allocation callbacks. On linux64 its outputs must equal,
//! bit for bit, the same loop driven from Rust. `platforms.rs` runs the
//! same program on the other platforms' binaries against this run.

use fmu_harness::platform::{closed_loop, platform};
use fmu_harness::{fmu, paper_run, PaperRun};

#[test]
fn a_c_importer_gets_exactly_what_the_rust_importer_gets() {
    let steps = 5000;
    let t_0 = 0.1; // = T_min: the valve has to work from the start
    let trace = closed_loop(
        platform("linux64"),
        fmu("ImpedanceScenario"),
        fmu("TankImpedanceController"),
        fmu("ImpedancePlant"),
        steps,
        t_0,
    );
    assert_eq!(trace.rows.len(), steps);
    let column = |name: &str| {
        let name = format!("TankImpedanceController.{name}");
        trace
            .columns
            .iter()
            .position(|c| *c == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    let rust = paper_run(
        "c-compare",
        PaperRun {
            t_0,
            ..PaperRun::new("exponential", "exact", steps)
        },
    );
    assert_eq!(rust.failed, None);
    let (f_tau, e, tank, margin, valve) = (
        column("F_tau"),
        column("e"),
        column("T"),
        column("passivity_margin"),
        column("valve"),
    );
    for (k, row) in trace.rows.iter().enumerate() {
        let want = [rust.f_tau[k], rust.e[k], rust.tank[k], rust.margin[k]].map(f64::to_bits);
        assert_eq!(
            [row[f_tau], row[e], row[tank], row[margin]],
            want,
            "step {k}: C and Rust importers differ"
        );
    }
    let valve_min = trace
        .rows
        .iter()
        .map(|r| f64::from_bits(r[valve]))
        .fold(1.0, f64::min);
    assert!(valve_min < 1.0, "the valve never worked (min {valve_min})");
}
