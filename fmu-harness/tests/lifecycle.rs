//! Threads, the logger, and instantiation's refusals.

use fmi_sys::fmi2::*;
use fmu_harness::{instantiate, load, messages_for, paper_run};

#[test]
fn eight_threads_give_the_same_outputs_as_one_after_another() {
    let configs: Vec<(i32, f64)> = (0..8).map(|k| ([1, 2, 3][k % 3], 2.0 + k as f64)).collect();
    let sequential: Vec<Vec<f64>> = configs
        .iter()
        .enumerate()
        .map(|(k, &(c, f))| paper_run(&format!("seq{k}"), c, 20_000, f))
        .collect();
    let threads: Vec<_> = configs
        .iter()
        .enumerate()
        .map(|(k, &(c, f))| std::thread::spawn(move || paper_run(&format!("par{k}"), c, 20_000, f)))
        .collect();
    for (k, t) in threads.into_iter().enumerate() {
        let parallel = t.join().expect("no panic");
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
    let lib = load();
    let name = "100% %s %d %n %%";
    let c = instantiate("TankImpedanceController", name, true);
    let got = messages_for(name);
    assert!(
        got.iter()
            .any(|m| m.text == format!("instantiated TankImpedanceController as '{name}'")),
        "{got:?}"
    );
    unsafe {
        let bad = [c"logStatusError".as_ptr(), c"logNonsense".as_ptr()];
        assert_eq!(
            lib.fmi2SetDebugLogging(c.0, 1, 2, bad.as_ptr()),
            fmi2Status_fmi2Error
        );
        assert!(messages_for(name)
            .last()
            .unwrap()
            .text
            .contains("logNonsense"));
        let good = [c"logEvents".as_ptr()];
        assert_eq!(
            lib.fmi2SetDebugLogging(c.0, 1, 1, good.as_ptr()),
            fmi2Status_fmi2OK
        );
        assert_eq!(
            lib.fmi2SetDebugLogging(c.0, 0, 0, std::ptr::null()),
            fmi2Status_fmi2OK
        );
        lib.fmi2FreeInstance(c.0);
    }
}

#[test]
fn instantiate_refuses_a_wrong_guid_type_or_callbacks() {
    let lib = load();
    let cb = fmu_harness::callbacks();
    unsafe {
        let name = c"refuse";
        let wrong = lib.fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(wrong.is_null());
        assert!(messages_for("refuse").last().unwrap().text.contains("GUID"));
        let (guid, _) = fmu_harness::model("ImpedancePlant");
        let guid = std::ffi::CString::new(guid).unwrap();
        assert!(lib
            .fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2ModelExchange,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null());
        assert!(lib
            .fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null());
        assert!(lib
            .fmi2Instantiate(
                std::ptr::null(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null());
        assert!(lib
            .fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                std::ptr::null(),
                std::ptr::null(),
                &cb,
                0,
                0
            )
            .is_null());
    }
}

#[test]
fn foreign_memory_passed_as_an_instance_or_state_is_refused() {
    // readable memory that is not ours: a zeroed buffer and a real instance of
    // this library misused as a state
    let lib = load();
    let fake = vec![0u64; 512];
    let p = fake.as_ptr() as fmi2Component;
    unsafe {
        assert_eq!(lib.fmi2DoStep(p, 0.0, 1e-3, 0), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2Reset(p), fmi2Status_fmi2Error);
        assert_eq!(lib.fmi2SetReal(p, &0, 1, &1.0), fmi2Status_fmi2Error);
        lib.fmi2FreeInstance(p); // ignored, not freed
        let c = fmu_harness::ready("TankImpedanceController", "foreign-state");
        assert_eq!(
            lib.fmi2SetFMUstate(c.0, p as fmi2FMUstate),
            fmi2Status_fmi2Error
        );
        assert_eq!(
            lib.fmi2SetFMUstate(c.0, c.0 as fmi2FMUstate),
            fmi2Status_fmi2Error
        );
        let mut not_a_state = p as fmi2FMUstate;
        assert_eq!(
            lib.fmi2FreeFMUstate(c.0, &mut not_a_state),
            fmi2Status_fmi2Error
        );
        assert_eq!(
            lib.fmi2DoStep(c.0, 0.0, 1e-3, 0),
            fmi2Status_fmi2OK,
            "still usable"
        );
        lib.fmi2FreeInstance(c.0);
    }
    assert!(
        fake.iter().all(|&w| w == 0),
        "the foreign memory was not written"
    );
}
