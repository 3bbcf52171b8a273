//! One `fmi2SetReal` + `fmi2DoStep` + `fmi2GetReal` cycle through the C ABI of
//! the controller FMU (N = 1 and N = 3), the order the issue names, plus the
//! order a master actually uses (set, get, step). `cargo bench --bench fmi_cycle`.

use criterion::{criterion_group, criterion_main, Criterion};
use fmi_layer::fmi2::{fmi2DoStep, fmi2GetReal, fmi2SetReal};
use std::hint::black_box;

#[path = "support/instance.rs"]
mod instance;
use instance::Instance;

fn cycle(c: &mut Criterion) {
    for id in ["TankImpedanceController", "TankImpedanceController3"] {
        let fmu = Instance::new(id);
        let comp = fmu.comp;
        let inputs = fmu.inputs();
        let mut values = fmu.starts(&inputs);
        let f_tau = fmu.refs(|v| v.name.starts_with("F_tau"));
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
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = cycle
}
criterion_main!(benches);
