//! Every fuzzer input is a call sequence: the bytes choose the calls and their
//! arguments through the same driver and reference model as the seeded test
//! (fmu-harness/tests/integration/hostile.rs), so any disagreement with the standard, any
//! panic across the ABI and any crash is a finding.
#![no_main]

use fmu_harness::oracle::{Driver, Source};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let calls = data.len() / 8;
    let mut d = Driver::from_source(Source::Bytes(data.to_vec(), 0), 3);
    for _ in 0..calls.min(4096) {
        d.step();
    }
});
