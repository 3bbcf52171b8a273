//! One `fmi2SetReal` + `fmi2DoStep` + `fmi2GetReal` cycle through the C ABI of
//! the controller FMU (N = 1 and N = 3), the order the issue names, plus the
//! order a master actually uses (set, get, step). `cargo bench --bench fmi_cycle`.

use criterion::{criterion_group, criterion_main, Criterion};
use fmi_layer::fmi2::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance,
    fmi2GetReal, fmi2SetReal, fmi2SetupExperiment,
};
use fmi_layer::fmi_sys::fmi2::*;
use std::ffi::CString;
use std::hint::black_box;
use tank_impedance_fmus::FACTORIES;

fn instantiate(id: &str) -> (fmi2Component, Vec<u32>, Vec<f64>, Vec<u32>) {
    let f = FACTORIES
        .iter()
        .find(|f| (f.table)().model_identifier == id)
        .unwrap();
    let table = (f.table)();
    let guid = CString::new(fmi_layer::xml::fmi2::guid(&table)).unwrap();
    let name = CString::new("bench").unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let c = unsafe {
        fmi_layer::fmi2::fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
    }
    let inputs: Vec<u32> = table
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == fmi_layer::Causality::Input)
        .map(|(i, _)| i as u32)
        .collect();
    let start: Vec<f64> = inputs
        .iter()
        .map(|&vr| match table.variables[vr as usize].kind {
            fmi_layer::Kind::Real { start, .. } => start,
            _ => 0.0,
        })
        .collect();
    let f_tau: Vec<u32> = table
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.name.starts_with("F_tau"))
        .map(|(i, _)| i as u32)
        .collect();
    (c, inputs, start, f_tau)
}

fn cycle(c: &mut Criterion) {
    for id in ["TankImpedanceController", "TankImpedanceController3"] {
        let (comp, inputs, mut values, f_tau) = instantiate(id);
        let x_index = 0; // the first input is x[1]: move it so the force changes
        let mut out = vec![0.0; f_tau.len()];
        let mut t = 0.0;
        let h = 1e-3;
        c.bench_function(&format!("fmi_cycle/{id}/set_step_get"), |b| {
            b.iter(|| unsafe {
                values[x_index] = (t * 0.1f64).sin();
                fmi2SetReal(comp, inputs.as_ptr(), inputs.len(), values.as_ptr());
                fmi2DoStep(comp, t, h, 0);
                t += h;
                fmi2GetReal(comp, f_tau.as_ptr(), f_tau.len(), out.as_mut_ptr());
                black_box(out[0])
            })
        });
        c.bench_function(&format!("fmi_cycle/{id}/set_get_step"), |b| {
            b.iter(|| unsafe {
                values[x_index] = (t * 0.1f64).sin();
                fmi2SetReal(comp, inputs.as_ptr(), inputs.len(), values.as_ptr());
                fmi2GetReal(comp, f_tau.as_ptr(), f_tau.len(), out.as_mut_ptr());
                fmi2DoStep(comp, t, h, 0);
                t += h;
                black_box(out[0])
            })
        });
        unsafe { fmi2FreeInstance(comp) };
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = cycle
}
criterion_main!(benches);
