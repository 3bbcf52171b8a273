//! Memory across many lifecycles (alone in its binary, so that no other test
//! allocates while the heap is measured). run-tests.sh also runs this binary
//! under valgrind's memcheck with fewer cycles.

use fmi_sys::fmi2::*;
use fmu_harness::{heap_in_use, ready, retain_messages};

#[test]
fn ten_thousand_lifecycles_do_not_grow_the_heap() {
    retain_messages(false);
    let cycle = |k: usize| unsafe {
        let c = ready("TankImpedanceController", "cycle");
        let lib = c.lib();
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        for i in 0..10 {
            assert_eq!(lib.fmi2DoStep(c.c, i as f64 * 1e-3, 1e-3, 0), 0);
        }
        if k.is_multiple_of(2) {
            assert_eq!(lib.fmi2GetFMUstate(c.c, &mut s), 0);
            assert_eq!(lib.fmi2FreeFMUstate(c.c, &mut s), 0);
        }
        if k.is_multiple_of(3) {
            // an error and a reset in the middle of a life
            assert_eq!(lib.fmi2SetReal(c.c, &c.vr("x"), 1, &f64::NAN), 3);
            assert_eq!(lib.fmi2Reset(c.c), 0);
        }
        c.free();
    };
    let warm_up: usize = std::env::var("WARM_UP")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200);
    for k in 0..warm_up {
        cycle(k); // allocator caches, logger buffers
    }
    let n: usize = std::env::var("LIFECYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000);
    let before = heap_in_use();
    for k in 0..n {
        cycle(k);
    }
    let after = heap_in_use();
    println!("heap in use: {before} bytes before, {after} after {n} lifecycles");
    assert!(
        after <= before + 64 * 1024,
        "heap grew by {} bytes",
        after as i64 - before as i64
    );
}
