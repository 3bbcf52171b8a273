//! The paper's own tank update (`tank_update` = 2) driven through the C ABI of
//! the three FMUs, against the table of it in docs/results.md: the runs that survive
//! reproduce its rms, max error and passivity margin at the printed
//! precision, and the singular ones end in fmi2Error at the printed time.

use fmu_harness::published::{like, table};
use fmu_harness::{paper_run, PaperRun};

#[test]
fn the_paper_update_through_the_c_abi_reproduces_the_readme() {
    let rows = table("| tank | T_0 (J) | result |");
    assert_eq!(rows.len(), 6);
    for row in rows {
        let [tank, t0, result, rms, max, margin] = row.as_slice() else {
            panic!("{row:?}")
        };
        let run = PaperRun {
            t_0: t0.parse().unwrap(),
            ..PaperRun::new(tank, "paper", 100_001)
        };
        let trace = paper_run(&format!("paper-{tank}-{t0}"), run);
        if result == "runs" {
            assert_eq!(trace.failed, None, "{tank} T_0 = {t0}");
            let n = trace.e.len() as f64;
            let rms_e = (trace.e.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
            let max_e = trace.e.iter().fold(0.0f64, |m, e| m.max(e.abs()));
            let margin_min = trace.margin.iter().copied().fold(f64::INFINITY, f64::min);
            assert_eq!(like(rms, rms_e), *rms, "{tank} T_0 = {t0}: rms");
            assert_eq!(like(max, max_e), *max, "{tank} T_0 = {t0}: max error");
            assert_eq!(
                like(margin, margin_min),
                *margin,
                "{tank} T_0 = {t0}: passivity margin"
            );
        } else {
            let (t, status) = trace
                .failed
                .unwrap_or_else(|| panic!("{tank} T_0 = {t0} must fail"));
            assert_eq!(status, fmi_sys::fmi2::fmi2Status_fmi2Error);
            let when = if result.starts_with("diverged at t = 1 ms") {
                1e-3
            } else {
                0.0
            };
            assert!(
                (t - when).abs() < 1e-12,
                "{tank} T_0 = {t0}: failed at {t}, docs/results.md says {result}"
            );
        }
    }
}
