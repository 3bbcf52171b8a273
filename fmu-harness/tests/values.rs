//! Bad values are refused with fmi2Error and a message that names the
//! variable and the value; a diverging loop ends in a clean error.

use fmi_sys::fmi2::*;
use fmu_harness::{instantiate, load, messages_for, model, vr};

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

fn last_message(name: &str) -> String {
    messages_for(name)
        .last()
        .map(|m| m.text.clone())
        .unwrap_or_default()
}

#[test]
fn non_finite_and_absurd_inputs_are_refused_by_name() {
    let lib = load();
    for id in [
        "TankImpedanceController",
        "ImpedancePlant",
        "TankImpedanceController3",
    ] {
        let (_, t) = model(id);
        let name = format!("values-{id}");
        let c = fmu_harness::ready(id, &name);
        for (vr_, v) in t
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == tank_impedance::fmi::Causality::Input)
        {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e308, -1e308] {
                let r = vr_ as u32;
                assert_eq!(
                    unsafe { lib.fmi2SetReal(c.0, &r, 1, &bad) },
                    ERROR,
                    "{id}.{} = {bad}",
                    v.name
                );
                let msg = last_message(&name);
                assert!(msg.contains(&v.name), "{msg}");
                let shown = if bad.is_finite() {
                    format!("{bad:e}")
                } else {
                    format!("{bad}")
                };
                assert!(msg.contains(&shown), "{msg} should show {shown}");
            }
        }
        unsafe { lib.fmi2FreeInstance(c.0) };
    }
}

/// Sets `params` in initialization mode and expects ExitInitializationMode to
/// refuse, naming `culprit` and showing `shown`.
fn refused_at_init(
    id: &str,
    reals: &[(&str, f64)],
    ints: &[(&str, i32)],
    culprit: &str,
    shown: &str,
) {
    let lib = load();
    let (_, t) = model(id);
    let name = format!("init-{id}-{culprit}");
    let c = instantiate(id, &name, false);
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(c.0, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(lib.fmi2EnterInitializationMode(c.0), OK);
        for (n, v) in reals {
            assert_eq!(
                lib.fmi2SetReal(c.0, &vr(&t, n), 1, v),
                OK,
                "{n} = {v} is accepted alone"
            );
        }
        for (n, v) in ints {
            assert_eq!(lib.fmi2SetInteger(c.0, &vr(&t, n), 1, v), OK);
        }
        assert_eq!(lib.fmi2ExitInitializationMode(c.0), ERROR, "{culprit}");
        let msg = last_message(&name);
        assert!(
            msg.contains(culprit) && msg.contains(shown),
            "{msg} should name {culprit} and show {shown}"
        );
        // and the instance can be reset and used
        assert_eq!(lib.fmi2Reset(c.0), OK);
        assert_eq!(lib.fmi2SetupExperiment(c.0, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(lib.fmi2EnterInitializationMode(c.0), OK);
        assert_eq!(lib.fmi2ExitInitializationMode(c.0), OK);
        lib.fmi2FreeInstance(c.0);
    }
}

#[test]
fn bad_parameters_are_refused_at_initialization_by_name() {
    let ctrl = "TankImpedanceController";
    refused_at_init(ctrl, &[("T_min", 5.0), ("T_max", 2.0)], &[], "T_max", "2");
    refused_at_init(ctrl, &[("T_0", 25.0)], &[], "T_0", "25");
    refused_at_init(ctrl, &[("T_0", 0.01)], &[], "T_0", "0.01"); // below T_min with the exact tank
    refused_at_init(
        ctrl,
        &[("Lambda_c", 0.0)],
        &[],
        "Lambda_c",
        "positive definite",
    );
    refused_at_init(ctrl, &[("K_c", -3.0)], &[], "K_c", "-3");
    refused_at_init(ctrl, &[("D_c", -1.0)], &[], "D_c", "-1");
    refused_at_init(
        ctrl,
        &[("Lambda", -10.0)],
        &[],
        "Lambda",
        "positive definite",
    );
    refused_at_init(ctrl, &[("T_min", 0.0)], &[], "T_min", "0");
    refused_at_init(
        "ImpedancePlant",
        &[("Lambda", -2.0)],
        &[],
        "Lambda",
        "positive definite",
    );
    refused_at_init(
        "ImpedanceScenario",
        &[("force.bandwidth", 0.0)],
        &[],
        "force.bandwidth",
        "0",
    );
    refused_at_init(
        "ImpedanceScenario",
        &[("impedance.Lambda.constant", -1.0)],
        &[],
        "impedance.Lambda.constant",
        "-1",
    );
    // non-SPD matrices of the 3-DOF controller: an off-diagonal entry too large
    refused_at_init(
        "TankImpedanceController3",
        &[("K_c[1,2]", 50.0), ("K_c[2,1]", 50.0)],
        &[],
        "K_c",
        "smallest eigenvalue",
    );
    refused_at_init(
        "TankImpedanceController3",
        &[("Lambda_c[1,2]", 3.0)],
        &[],
        "Lambda_c",
        "symmetric",
    );
}

#[test]
fn unknown_enumeration_values_are_refused_by_name() {
    let lib = load();
    let (_, t) = model("TankImpedanceController");
    let c = instantiate("TankImpedanceController", "enum", false);
    for bad in [0, 4, -1, i32::MAX] {
        assert_eq!(
            unsafe { lib.fmi2SetInteger(c.0, &vr(&t, "controller"), 1, &bad) },
            ERROR
        );
        let msg = last_message("enum");
        assert!(
            msg.contains("controller")
                && msg.contains(&bad.to_string())
                && msg.contains("exponential"),
            "{msg}"
        );
    }
    unsafe { lib.fmi2FreeInstance(c.0) };
}

#[test]
fn a_diverging_loop_ends_in_a_clean_error_never_nan() {
    // the conventional controller on the paper's schedule: run past the zero
    // of Lambda_d at 47.12 s until some FMU refuses; every value read is a number
    let lib = load();
    let (_, ts) = model("ImpedanceScenario");
    let (_, tc) = model("TankImpedanceController");
    let (_, tp) = model("ImpedancePlant");
    let s = fmu_harness::ready("ImpedanceScenario", "div-s");
    let c = instantiate("TankImpedanceController", "div-c", false);
    let p = fmu_harness::ready("ImpedancePlant", "div-p");
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(c.0, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(lib.fmi2EnterInitializationMode(c.0), OK);
        assert_eq!(lib.fmi2SetInteger(c.0, &vr(&tc, "controller"), 1, &1), OK);
        assert_eq!(lib.fmi2ExitInitializationMode(c.0), OK);
    }
    let names = ["x_d", "v_d", "a_d", "Lambda_d", "D_d", "K_d", "F_ext"];
    let s_out: Vec<u32> = names.iter().map(|n| vr(&ts, n)).collect();
    let c_in: Vec<u32> = names
        .iter()
        .map(|n| vr(&tc, n))
        .chain([vr(&tc, "x"), vr(&tc, "v")])
        .collect();
    let c_out: Vec<u32> = ["F_tau", "e", "passivity_margin"]
        .iter()
        .map(|n| vr(&tc, n))
        .collect();
    let (p_out, p_in) = (
        [vr(&tp, "x"), vr(&tp, "v")],
        [vr(&tp, "F_tau"), vr(&tp, "F_ext")],
    );
    let mut t = 0.0;
    let mut failed_at = None;
    'run: for _ in 0..60_000 {
        let mut buf = [0.0; 9];
        let mut out = [0.0; 3];
        unsafe {
            let statuses = [
                lib.fmi2GetReal(s.0, s_out.as_ptr(), 7, buf.as_mut_ptr()),
                lib.fmi2GetReal(p.0, p_out.as_ptr(), 2, buf[7..].as_mut_ptr()),
                lib.fmi2SetReal(c.0, c_in.as_ptr(), 9, buf.as_ptr()),
                lib.fmi2GetReal(c.0, c_out.as_ptr(), 3, out.as_mut_ptr()),
            ];
            assert!(
                buf.iter().chain(&out).all(|v| !v.is_nan()),
                "NaN at t = {t}"
            );
            if statuses.iter().any(|&st| st != OK) {
                assert!(statuses
                    .iter()
                    .all(|&st| st == OK || st == ERROR || st == fmi2Status_fmi2Discard));
                failed_at = Some(t);
                break 'run;
            }
            let f = [out[0], buf[6]];
            for (h, st) in [
                (p, lib.fmi2SetReal(p.0, p_in.as_ptr(), 2, f.as_ptr())),
                (s, OK),
                (c, OK),
            ] {
                let _ = h;
                if st != OK {
                    failed_at = Some(t);
                    break 'run;
                }
            }
            for h in [s, c, p] {
                let st = lib.fmi2DoStep(h.0, t, 1e-3, 0);
                if st != OK {
                    assert!(st == ERROR || st == fmi2Status_fmi2Discard);
                    failed_at = Some(t);
                    break 'run;
                }
            }
        }
        t += 1e-3;
    }
    let t = failed_at.expect("the conventional controller diverges on the paper's schedule");
    assert!((46.5..50.0).contains(&t), "failed cleanly at t = {t}");
    let why: Vec<String> = ["div-s", "div-c", "div-p"]
        .iter()
        .flat_map(|n| messages_for(n))
        .map(|m| m.text)
        .collect();
    assert!(!why.is_empty(), "the refusal was logged");
    println!("refused at t = {t}: {why:?}");
    unsafe {
        for h in [s, c, p] {
            lib.fmi2FreeInstance(h.0);
        }
    }
}

#[test]
fn absurd_steps_end_cleanly_on_every_model() {
    let lib = load();
    for f in tank_impedance::models::FACTORIES {
        let t = (f.table)();
        let id = t.model_identifier.clone();
        for h in [1e300, 0.0, -1.0, f64::NAN, f64::INFINITY] {
            let name = format!("steps-{id}-{h}");
            let c = fmu_harness::ready(&id, &name);
            let outputs: Vec<u32> = (0..t.variables.len() as u32)
                .filter(|&v| {
                    t.variables[v as usize].causality == tank_impedance::fmi::Causality::Output
                })
                .collect();
            let st = unsafe { lib.fmi2DoStep(c.0, 0.0, h, 0) };
            assert!(st == OK || st == ERROR, "{id} h={h}: {st}");
            if !(h.is_finite() && h > 0.0) {
                assert_eq!(st, ERROR, "{id} h={h}");
            }
            if st == ERROR {
                assert!(
                    messages_for(&name)
                        .iter()
                        .any(|m| m.level == log::Level::Error),
                    "{id} h={h}: not logged"
                );
            }
            let mut out = vec![0.0; outputs.len()];
            let got =
                unsafe { lib.fmi2GetReal(c.0, outputs.as_ptr(), outputs.len(), out.as_mut_ptr()) };
            if got == OK {
                assert!(
                    out.iter().all(|v| !v.is_nan()),
                    "{id} h={h}: NaN output {out:?}"
                );
            }
            unsafe { lib.fmi2FreeInstance(c.0) };
        }
    }
}
