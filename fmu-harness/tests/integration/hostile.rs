//! 100 000 seeded random calls through the real C ABI, each checked against the
//! reference model of the standard; meanwhile a witness instance runs the
//! paper's scenario and must produce exactly the forces of an undisturbed run.

use fmu_harness::oracle::Driver;
use fmu_harness::{ready, Handle};

/// Steps a controller with deterministic inputs; returns F_tau.
struct Witness {
    c: Handle,
    inputs: Vec<u32>,
    f_tau: u32,
    k: usize,
}

impl Witness {
    fn new(name: &str) -> Self {
        let c = ready("TankImpedanceController", name);
        let inputs = ["x", "v", "x_d", "v_d", "a_d", "F_ext", "K_v"]
            .iter()
            .map(|n| c.vr(n))
            .collect();
        Witness {
            c,
            inputs,
            f_tau: c.vr("F_tau"),
            k: 0,
        }
    }

    fn step(&mut self) -> f64 {
        let lib = self.c.lib();
        let t = self.k as f64 * 1e-3;
        let vals = [
            0.3 * t.sin(),
            0.3 * t.cos(),
            (0.1 * t).sin(),
            0.1 * (0.1 * t).cos(),
            -0.01 * (0.1 * t).sin(),
            if t > 20.0 { 5.0 } else { 0.0 },
            10.0 * t.sin(),
        ];
        let mut f = 0.0;
        unsafe {
            assert_eq!(
                lib.fmi2SetReal(
                    self.c.c,
                    self.inputs.as_ptr(),
                    self.inputs.len(),
                    vals.as_ptr()
                ),
                0
            );
            assert_eq!(lib.fmi2GetReal(self.c.c, &self.f_tau, 1, &mut f), 0);
            assert_eq!(lib.fmi2DoStep(self.c.c, t, 1e-3, 0), 0);
        }
        self.k += 1;
        f
    }
}

impl Drop for Witness {
    fn drop(&mut self) {
        self.c.free();
    }
}

/// Call/state pairs the default seeded run covers (printed by the test; the
/// count is in docs/robustness.md). A change that makes the driver reach fewer
/// pairs fails here.
const PAIRS_COVERED: usize = 140;

#[test]
fn hundred_thousand_random_calls_do_what_the_standard_says() {
    let calls: usize = std::env::var("HOSTILE_CALLS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(100_000);
    let seed: u64 = std::env::var("HOSTILE_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20261217);
    // the undisturbed reference
    let mut reference = Witness::new("reference");
    let expected: Vec<f64> = (0..calls).map(|_| reference.step()).collect();
    let mut witness = Witness::new("witness");
    let mut driver = Driver::new(seed, 4);
    for (k, want) in expected.iter().enumerate() {
        driver.step();
        assert_eq!(
            witness.step().to_bits(),
            want.to_bits(),
            "the witness was disturbed at call {k}"
        );
    }
    let cov = &driver.coverage;
    println!(
        "calls: {} (ok {}, errors {}, of which model failures {}), call/state pairs covered: {}",
        cov.calls,
        cov.ok,
        cov.errors,
        cov.model_failures,
        cov.by_call.len()
    );
    for ((call, state), (ok, err)) in &cov.by_call {
        println!("  {call:32} {state:?}: {ok} ok, {err} errors");
    }
    assert_eq!(cov.calls, calls);
    let states: std::collections::BTreeSet<_> = cov.by_call.keys().map(|(_, s)| *s).collect();
    assert_eq!(states.len(), 5, "instantiated, initialization, stepComplete, terminated and error are all reached: {states:?}");
    if calls == 100_000 && seed == 20261217 {
        // (shorter runs, e.g. memcheck's 20 000 calls, may not reach a model failure)
        assert!(
            cov.model_failures > 0,
            "the risky configurations made the model fail at least once"
        );
        assert_eq!(
            cov.by_call.len(),
            PAIRS_COVERED,
            "the default run covers the documented call/state pairs"
        );
    }
    assert!(
        cov.ok > calls / 5 && cov.errors > calls / 5,
        "both outcomes are exercised"
    );
}
