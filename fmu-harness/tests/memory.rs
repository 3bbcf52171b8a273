//! Memory across many lifecycles (alone in its binary, so that no other test
//! allocates while the heap is measured).

use fmi_sys::fmi2::*;
use fmu_harness::{heap_in_use, load, ready};

#[test]
fn ten_thousand_lifecycles_do_not_grow_the_heap() {
    let lib = load();
    let cycle = |k: usize| unsafe {
        let c = ready("TankImpedanceController", "cycle");
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        for i in 0..10 {
            assert_eq!(lib.fmi2DoStep(c.0, i as f64 * 1e-3, 1e-3, 0), 0);
        }
        if k.is_multiple_of(2) {
            assert_eq!(lib.fmi2GetFMUstate(c.0, &mut s), 0);
            assert_eq!(lib.fmi2FreeFMUstate(c.0, &mut s), 0);
        }
        lib.fmi2FreeInstance(c.0);
    };
    for k in 0..200 {
        cycle(k); // warm-up: allocator caches, logger buffers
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
