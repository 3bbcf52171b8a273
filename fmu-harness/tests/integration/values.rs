//! Bad values are refused with fmi2Error and a message that names the
//! variable and the value; a diverging loop ends in a clean error.

use fmi_sys::fmi2::*;
use fmu_harness::{
    fmu::all_ids, instantiate, last_message, messages_for, paper_run, ready, Handle, PaperRun,
};

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Takes the instance out of the error state a refusal left it in.
fn restore(c: Handle, state: fmi2FMUstate) {
    assert_eq!(unsafe { c.lib().fmi2SetFMUstate(c.c, state) }, OK);
}

#[test]
fn non_finite_and_absurd_inputs_are_refused_by_name() {
    for id in [
        "TankImpedanceController",
        "ImpedancePlant",
        "TankImpedanceController3",
        "ImpedancePlant3",
    ] {
        let name = format!("values-{id}");
        let c = ready(id, &name);
        let mut good: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { c.lib().fmi2GetFMUstate(c.c, &mut good) }, OK);
        let inputs: Vec<_> = c
            .md()
            .variables()
            .iter()
            .filter(|v| v.causality == "input")
            .collect();
        assert!(!inputs.is_empty());
        for v in inputs {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e308, -1e308] {
                let r = v.value_reference;
                assert_eq!(
                    unsafe { c.lib().fmi2SetReal(c.c, &r, 1, &bad) },
                    ERROR,
                    "{id}.{} = {bad}",
                    v.name
                );
                let msg = last_message(&name);
                assert!(msg.contains(&v.name), "{msg}");
                // as a person writes it: "1e308", "-1e308", "NaN", "inf"
                let shown = if bad.is_finite() {
                    format!("{bad:e}")
                } else {
                    format!("{bad}")
                };
                assert!(msg.contains(&shown), "{msg} should show {shown}");
                restore(c, good);
            }
        }
        unsafe { c.lib().fmi2FreeFMUstate(c.c, &mut good) };
        c.free();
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
    let name = format!("init-{id}-{culprit}");
    let c = instantiate(id, &name, false);
    let lib = c.lib();
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(c.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(lib.fmi2EnterInitializationMode(c.c), OK);
        for (n, v) in reals {
            assert_eq!(
                lib.fmi2SetReal(c.c, &c.vr(n), 1, v),
                OK,
                "{n} = {v} is accepted alone"
            );
        }
        for (n, v) in ints {
            assert_eq!(lib.fmi2SetInteger(c.c, &c.vr(n), 1, v), OK);
        }
        assert_eq!(lib.fmi2ExitInitializationMode(c.c), ERROR, "{culprit}");
        let msg = last_message(&name);
        assert!(
            msg.contains(culprit) && msg.contains(shown),
            "{msg} should name {culprit} and show {shown}"
        );
        // and the instance can be reset and used
        assert_eq!(lib.fmi2Reset(c.c), OK);
        assert_eq!(lib.fmi2SetupExperiment(c.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(lib.fmi2EnterInitializationMode(c.c), OK);
        assert_eq!(lib.fmi2ExitInitializationMode(c.c), OK);
    }
    c.free();
}

#[test]
fn bad_parameters_are_refused_at_initialization_by_name() {
    let ctrl = "TankImpedanceController";
    refused_at_init(ctrl, &[("T_min", 5.0), ("T_max", 2.0)], &[], "T_max", "2");
    refused_at_init(ctrl, &[("T_0", 25.0)], &[], "T_0", "25");
    refused_at_init(ctrl, &[("T_max", 5.0), ("T_0", 6.0)], &[], "T_0", "6");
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
fn enumeration_values_outside_the_declared_items_are_refused_by_name() {
    let c = instantiate("TankImpedanceController", "enum", false);
    let var = c.md().by_name("controller").unwrap();
    let items = c.md().items(var);
    assert_eq!(
        items
            .iter()
            .map(|i| (i.value, i.name.as_str()))
            .collect::<Vec<_>>(),
        [(1, "conventional"), (2, "quadratic"), (3, "exponential")]
    );
    for bad in [0, 4, -1, i32::MAX] {
        assert_eq!(
            unsafe { c.lib().fmi2SetInteger(c.c, &var.value_reference, 1, &bad) },
            ERROR
        );
        let msg = last_message("enum");
        assert!(
            msg.contains("controller")
                && msg.contains(&bad.to_string())
                && msg.contains("exponential"),
            "{msg}"
        );
        assert_eq!(
            unsafe { c.lib().fmi2Reset(c.c) },
            OK,
            "out of the error state"
        );
    }
    for item in items {
        assert_eq!(
            unsafe {
                c.lib()
                    .fmi2SetInteger(c.c, &var.value_reference, 1, &item.value)
            },
            OK,
            "{}",
            item.name
        );
    }
    c.free();
}

#[test]
fn a_diverging_loop_ends_in_a_clean_error_never_nan() {
    // the conventional controller on the paper's schedule: run past the zero
    // of Lambda_d at 47.12 s until some FMU refuses; every value read is a
    // number (paper_run asserts it)
    let trace = paper_run("div", PaperRun::new("conventional", "exact", 60_000));
    let (t, status) = trace
        .failed
        .expect("the conventional controller diverges on the paper's schedule");
    assert_eq!(status, ERROR);
    assert!((46.5..50.0).contains(&t), "failed cleanly at t = {t}");
    let why: Vec<String> = ["div-s", "div-c", "div-p"]
        .iter()
        .flat_map(|n| messages_for(n))
        .map(|m| m.text)
        .collect();
    assert!(!why.is_empty(), "the refusal was logged");
    println!("refused at t = {t}: {why:?}");
}

#[test]
fn absurd_steps_end_cleanly_on_every_model() {
    let ids = all_ids();
    assert_eq!(ids.len(), 13, "{ids:?}");
    for id in ids {
        for h in [1e300, 0.0, -1.0, f64::NAN, f64::INFINITY] {
            let name = format!("steps-{id}-{h}");
            let c = ready(&id, &name);
            let outputs: Vec<u32> = c
                .md()
                .variables()
                .iter()
                .filter(|v| v.causality == "output" && v.real.is_some())
                .map(|v| v.value_reference)
                .collect();
            let st = unsafe { c.lib().fmi2DoStep(c.c, 0.0, h, 0) };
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
            // reading is allowed in the error state too (values for debugging)
            let mut out = vec![0.0; outputs.len()];
            let got = unsafe {
                c.lib()
                    .fmi2GetReal(c.c, outputs.as_ptr(), outputs.len(), out.as_mut_ptr())
            };
            assert_eq!(got, OK, "{id} h={h}");
            assert!(
                out.iter().all(|v| !v.is_nan()),
                "{id} h={h}: NaN output {out:?}"
            );
            c.free();
        }
    }
}

/// `robot_model = inputs`: the controller's model is `Lambda_m`, `mu_m`,
/// read every step. A bad one is refused by name at the step, nothing is
/// committed, and fmi2Reset recovers.
#[test]
fn the_robot_model_from_the_inputs_is_used_and_a_bad_one_refused_by_name() {
    let id = "TankImpedanceController3";
    let start = |name: &str, reals: &[(&str, f64)], code: i32| {
        let c = instantiate(id, name, false);
        let lib = c.lib();
        unsafe {
            assert_eq!(lib.fmi2SetupExperiment(c.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(lib.fmi2EnterInitializationMode(c.c), OK);
            assert_eq!(
                lib.fmi2SetInteger(c.c, &c.vr("robot_model_code"), 1, &code),
                OK
            );
            for (n, v) in reals {
                assert_eq!(lib.fmi2SetReal(c.c, &c.vr(n), 1, v), OK, "{n}");
            }
            assert_eq!(lib.fmi2ExitInitializationMode(c.c), OK);
        }
        c
    };
    let f_tau = |c: Handle| -> Vec<f64> {
        let vrs: Vec<u32> = (1..=3).map(|i| c.vr(&format!("F_tau[{i}]"))).collect();
        let mut out = vec![0.0; 3];
        assert_eq!(
            unsafe { c.lib().fmi2GetReal(c.c, vrs.as_ptr(), 3, out.as_mut_ptr()) },
            OK
        );
        out
    };
    // a run: x moves away from x_d = 0, the robot model 2.5 times heavier
    // than the default on one axis
    let run = |c: Handle, model_input: bool| -> Vec<u64> {
        let mut bits = vec![];
        for k in 0..200 {
            let t = k as f64 * 1e-3;
            let x = 0.1 * (3.0 * t).sin();
            let v = 0.3 * (3.0 * t).cos();
            for (n, val) in [("x[1]", x), ("v[1]", v), ("x[2]", -x), ("v[2]", -v)] {
                assert_eq!(unsafe { c.lib().fmi2SetReal(c.c, &c.vr(n), 1, &val) }, OK);
            }
            if model_input {
                let m = 25.0 + x; // configuration-dependent
                assert_eq!(
                    unsafe { c.lib().fmi2SetReal(c.c, &c.vr("Lambda_m[2,2]"), 1, &m) },
                    OK
                );
            }
            bits.extend(f_tau(c).iter().map(|f| f.to_bits()));
            assert_eq!(unsafe { c.lib().fmi2DoStep(c.c, t, 1e-3, 1) }, OK);
        }
        bits
    };
    // the inputs' model is the one used: parameters mode with the same
    // model as a constant differs, the inputs mode follows Lambda_m
    let once = |name: &str, reals: &[(&str, f64)], code: i32, model_input: bool| {
        let c = start(name, reals, code);
        let bits = run(c, model_input);
        c.free();
        bits
    };
    let inputs = once("model-inputs", &[], 2, true);
    let constant = once("model-constant", &[("Lambda[2,2]", 25.0)], 1, false);
    assert_ne!(inputs, constant);
    let still = once("model-inputs-still", &[("Lambda_m[2,2]", 25.0)], 2, false);
    assert_eq!(
        still, constant,
        "a constant model input is the parameter, bit for bit"
    );

    // bad models: each refused at the step, by name, with why
    let name = "model-bad";
    let c = start(name, &[], 2);
    let lib = c.lib();
    let fresh = f_tau(c);
    // fmi2Reset, then initialized again with robot_model = inputs
    let reset_with_model_inputs = || unsafe {
        assert_eq!(lib.fmi2Reset(c.c), OK);
        assert_eq!(lib.fmi2SetupExperiment(c.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(lib.fmi2EnterInitializationMode(c.c), OK);
        assert_eq!(
            lib.fmi2SetInteger(c.c, &c.vr("robot_model_code"), 1, &2),
            OK
        );
        assert_eq!(lib.fmi2ExitInitializationMode(c.c), OK);
    };
    for (set, why) in [
        (vec![("Lambda_m[1,2]", 1e-6)], "symmetric"),
        (
            vec![("Lambda_m[1,2]", 30.0), ("Lambda_m[2,1]", 30.0)],
            "smallest eigenvalue is -2.0000e1",
        ),
        (vec![("Lambda_m[3,3]", 0.0)], "positive definite"),
    ] {
        unsafe {
            for (n, v) in &set {
                assert_eq!(lib.fmi2SetReal(c.c, &c.vr(n), 1, v), OK, "{n}");
            }
            assert_eq!(lib.fmi2DoStep(c.c, 0.0, 1e-3, 1), ERROR, "{set:?}");
        }
        let msg = last_message(name);
        assert!(msg.contains("Lambda_m") && msg.contains(why), "{msg}");
        // out of the error state: reset, and the instance starts afresh
        reset_with_model_inputs();
        assert_eq!(f_tau(c), fresh);
        assert_eq!(unsafe { lib.fmi2DoStep(c.c, 0.0, 1e-3, 1) }, OK);
        reset_with_model_inputs();
    }
    c.free();
}
