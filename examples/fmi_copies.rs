//! The bytes an FMU copies per communication step through its C ABI:
//! `fmi2SetReal` of every input, `fmi2DoStep`, `fmi2GetReal` of every
//! output, `cycles` times. Run by `benchmarks/copies.sh` under an
//! LD_PRELOAD shim that counts what memcpy and memmove move; the script
//! subtracts a run of no cycles and divides.
//!
//!     cargo run --release --example fmi_copies -- TankImpedanceController7 10000
use fmi_layer::fmi2::{fmi2DoStep, fmi2GetReal, fmi2SetReal};
use std::hint::black_box;

#[path = "../benches/support/instance.rs"]
mod instance;
use instance::Instance;

fn main() {
    let mut args = std::env::args().skip(1);
    let id = args.next().expect("an FMU's model identifier");
    let cycles: usize = args.next().map_or(10_000, |v| v.parse().expect("cycles"));
    let fmu = Instance::new(&id);
    let (inputs, outputs) = (fmu.inputs(), fmu.outputs());
    let mut values = fmu.starts(&inputs);
    let mut out = vec![0.0; outputs.len()];
    let (mut t, h) = (0.0, 1e-3);
    for k in 0..cycles {
        // move the first input a little, so that the step has work to do
        if let Some(first) = values.first_mut() {
            *first += 1e-6 * (k as f64 * 0.01).sin();
        }
        unsafe {
            assert_eq!(
                fmi2SetReal(fmu.comp, inputs.as_ptr(), inputs.len(), values.as_ptr()),
                0
            );
            assert_eq!(fmi2DoStep(fmu.comp, t, h, 1), 0, "{id} at t = {t}");
            assert_eq!(
                fmi2GetReal(fmu.comp, outputs.as_ptr(), outputs.len(), out.as_mut_ptr()),
                0
            );
        }
        t += h;
        black_box(&out);
    }
}
