//! Threads, the logger, and instantiation's refusals.

use fmi_sys::fmi2::*;
use fmu_harness::{
    callbacks, fmu, instantiate, last_message, messages_for, paper_run, ready, PaperRun,
};

#[test]
fn eight_threads_give_the_same_outputs_as_one_after_another() {
    let runs: Vec<PaperRun> = (0..8)
        .map(|k| PaperRun {
            force_magnitude: 2.0 + k as f64,
            ..PaperRun::new(
                ["conventional", "quadratic", "exponential"][k % 3],
                "exact",
                20_000,
            )
        })
        .collect();
    let sequential: Vec<Vec<f64>> = runs
        .iter()
        .enumerate()
        .map(|(k, &r)| paper_run(&format!("seq{k}"), r).f_tau)
        .collect();
    let threads: Vec<_> = runs
        .iter()
        .enumerate()
        .map(|(k, &r)| std::thread::spawn(move || paper_run(&format!("par{k}"), r).f_tau))
        .collect();
    for (k, t) in threads.into_iter().enumerate() {
        let parallel = t.join().expect("no panic");
        assert_eq!(parallel.len(), 20_000);
        assert!(
            parallel
                .iter()
                .zip(&sequential[k])
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "thread {k} differs"
        );
    }
}

#[test]
fn percent_signs_reach_the_logger_intact_and_categories_are_checked() {
    let name = "100% %s %d %n %%";
    let c = instantiate("TankImpedanceController", name, true);
    let lib = c.lib();
    let got = messages_for(name);
    assert!(
        got.iter()
            .any(|m| m.text == format!("instantiated TankImpedanceController as '{name}'")),
        "{got:?}"
    );
    unsafe {
        // every category the XML declares is accepted
        let declared: Vec<std::ffi::CString> = c
            .md()
            .log_categories
            .categories
            .iter()
            .map(|k| std::ffi::CString::new(k.name.clone()).unwrap())
            .collect();
        let ptrs: Vec<fmi2String> = declared.iter().map(|s| s.as_ptr()).collect();
        assert_eq!(
            lib.fmi2SetDebugLogging(c.c, 1, ptrs.len(), ptrs.as_ptr()),
            fmi2Status_fmi2OK
        );
        assert_eq!(
            lib.fmi2SetDebugLogging(c.c, 0, 0, std::ptr::null()),
            fmi2Status_fmi2OK
        );
        // one it does not declare is an error, named
        let bad = [c"logStatusError".as_ptr(), c"logNonsense".as_ptr()];
        assert_eq!(
            lib.fmi2SetDebugLogging(c.c, 1, 2, bad.as_ptr()),
            fmi2Status_fmi2Error
        );
        assert!(last_message(name).contains("logNonsense"));
    }
    c.free();
}

#[test]
fn instantiate_refuses_a_wrong_guid_type_or_callbacks() {
    use std::ffi::c_char;
    let plant = fmu("ImpedancePlant");
    let cb = callbacks();
    let (name, wrong_guid) = (
        c"refuse".as_ptr(),
        c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
    );
    let guid = std::ffi::CString::new(plant.md.guid.clone()).unwrap();
    let guid = guid.as_ptr();
    let instantiate =
        |name: *const c_char, kind, guid: *const c_char, cb: *const fmi2CallbackFunctions| unsafe {
            plant
                .lib
                .fmi2Instantiate(name, kind, guid, std::ptr::null(), cb, 0, 0)
        };
    assert!(instantiate(name, fmi2Type_fmi2CoSimulation, wrong_guid, &cb).is_null());
    assert!(last_message("refuse").contains("GUID"));
    assert!(instantiate(name, fmi2Type_fmi2ModelExchange, guid, &cb).is_null());
    assert!(instantiate(name, fmi2Type_fmi2CoSimulation, guid, std::ptr::null()).is_null());
    assert!(instantiate(std::ptr::null(), fmi2Type_fmi2CoSimulation, guid, &cb).is_null());
    assert!(instantiate(name, fmi2Type_fmi2CoSimulation, std::ptr::null(), &cb).is_null());
    // and the GUID it declares works
    let ok = instantiate(name, fmi2Type_fmi2CoSimulation, guid, &cb);
    assert!(!ok.is_null());
    unsafe { plant.lib.fmi2FreeInstance(ok) };
}

#[test]
fn foreign_memory_passed_as_an_instance_or_state_is_refused() {
    // readable memory that is not ours: a zeroed buffer and a real instance of
    // this library misused as a state
    let c = ready("TankImpedanceController", "foreign-state");
    let lib = c.lib();
    let fake = vec![0u64; 512];
    let p = fake.as_ptr() as fmi2Component;
    unsafe {
        assert_eq!(lib.fmi2DoStep(p, 0.0, 1e-3, 0), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2Reset(p), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2SetReal(p, &0, 1, &1.0), fmi2Status_fmi2Error);
        lib.fmi2FreeInstance(p); // ignored, not freed
        assert_eq!(
            lib.fmi2SetFMUstate(c.c, p as fmi2FMUstate),
            fmi2Status_fmi2Error
        );
        assert_eq!(
            lib.fmi2SetFMUstate(c.c, c.c as fmi2FMUstate),
            fmi2Status_fmi2Error
        );
        let mut not_a_state = p as fmi2FMUstate;
        assert_eq!(
            lib.fmi2FreeFMUstate(c.c, &mut not_a_state),
            fmi2Status_fmi2Error
        );
        // the refusals left the instance in the error state (FMI 2.0, 2.1.3) ...
        assert_eq!(lib.fmi2DoStep(c.c, 0.0, 1e-3, 0), fmi2Status_fmi2Error);
        // ... and a reset makes it usable again
        assert_eq!(lib.fmi2Reset(c.c), fmi2Status_fmi2OK);
        assert_eq!(
            lib.fmi2SetupExperiment(c.c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status_fmi2OK
        );
        assert_eq!(lib.fmi2EnterInitializationMode(c.c), fmi2Status_fmi2OK);
        assert_eq!(lib.fmi2ExitInitializationMode(c.c), fmi2Status_fmi2OK);
        assert_eq!(
            lib.fmi2DoStep(c.c, 0.0, 1e-3, 0),
            fmi2Status_fmi2OK,
            "usable after the reset"
        );
    }
    c.free();
    assert!(
        fake.iter().all(|&w| w == 0),
        "the foreign memory was not written"
    );
}

/// Each FMU's linux64 binary exports the 34 FMI 2.0 functions of the
/// standard's table and the 75 FMI 3.0 functions (one library serves both
/// versions), and nothing else (its ELF dynamic symbols, read as
/// platforms.rs reads every platform's binary).
#[test]
fn the_binary_exports_exactly_the_fmi2_and_fmi3_functions() {
    let expected = fmu_harness::platform::exported_functions();
    assert_eq!(expected.len(), 34 + 75);
    let linux64 = fmu_harness::platform::platform("linux64");
    for id in fmu_harness::fmu::all_ids() {
        let so = fmu_harness::platform::binary(fmu(&id), linux64);
        let exported = fmu_harness::platform::exports(&so);
        assert_eq!(exported, [(String::new(), expected.clone())], "{id}");
    }
}
