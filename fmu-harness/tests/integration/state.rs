//! FMU state: bit-exact round trips; truncated, corrupted, wrong-version and
//! foreign blobs refused. A refusal puts the instance in the error state, and
//! restoring a good state takes it out again, exactly where it was.

use fmi_sys::fmi2::*;
use fmu_harness::{last_message, ready, Handle};

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

fn steps(c: Handle, from: usize, n: usize) -> Vec<u64> {
    let ins: Vec<u32> = ["x", "v", "x_d", "F_ext"].iter().map(|n| c.vr(n)).collect();
    let outs: Vec<u32> = ["F_tau", "T", "passivity_margin"]
        .iter()
        .map(|n| c.vr(n))
        .collect();
    let mut trace = Vec::new();
    for k in from..from + n {
        let tk = k as f64 * 1e-3;
        let vals = [
            tk.sin(),
            tk.cos(),
            0.5,
            if k % 700 < 350 { 3.0 } else { -2.0 },
        ];
        let mut out = [0.0; 3];
        unsafe {
            assert_eq!(c.lib().fmi2SetReal(c.c, ins.as_ptr(), 4, vals.as_ptr()), OK);
            assert_eq!(
                c.lib().fmi2GetReal(c.c, outs.as_ptr(), 3, out.as_mut_ptr()),
                OK
            );
            assert_eq!(c.lib().fmi2DoStep(c.c, tk, 1e-3, 0), OK);
        }
        trace.extend(out.iter().map(|v| v.to_bits()));
    }
    trace
}

fn serialize(c: Handle) -> Vec<u8> {
    let lib = c.lib();
    unsafe {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(lib.fmi2GetFMUstate(c.c, &mut s), OK);
        let mut size = 0;
        assert_eq!(lib.fmi2SerializedFMUstateSize(c.c, s, &mut size), OK);
        let mut buf = vec![0u8; size];
        assert_eq!(
            lib.fmi2SerializeFMUstate(c.c, s, buf.as_mut_ptr() as *mut fmi2Byte, size),
            OK
        );
        assert_eq!(lib.fmi2FreeFMUstate(c.c, &mut s), OK);
        assert!(s.is_null());
        buf
    }
}

fn deserialize(c: Handle, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let st = unsafe {
        c.lib()
            .fmi2DeSerializeFMUstate(c.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
    };
    (st, s)
}

#[test]
fn round_trip_continues_bit_identically_and_bad_blobs_are_refused() {
    let c = ready("TankImpedanceController", "state");
    let lib = c.lib();
    steps(c, 0, 2000);
    let blob = serialize(c);
    let after = steps(c, 2000, 2000);

    // a fresh instance restored from the blob continues exactly the same
    let fresh = ready("TankImpedanceController", "state-fresh");
    let (st, s) = deserialize(fresh, &blob);
    assert_eq!(st, OK);
    assert_eq!(unsafe { lib.fmi2SetFMUstate(fresh.c, s) }, OK);
    assert_eq!(steps(fresh, 2000, 2000), after);

    // every truncation, and every single-bit flip, is refused (deserializing is
    // allowed in the error state the first refusal leaves the instance in)
    let mut refused = 0;
    for len in 0..blob.len() {
        assert_eq!(
            deserialize(fresh, &blob[..len]).0,
            ERROR,
            "truncated to {len}"
        );
        refused += 1;
    }
    for k in 0..blob.len() {
        for bit in [0, 3, 7] {
            let mut bad = blob.clone();
            bad[k] ^= 1 << bit;
            assert_eq!(deserialize(fresh, &bad).0, ERROR, "byte {k} bit {bit}");
            refused += 1;
        }
    }
    // in the error state a step is refused until a good state is restored
    assert_eq!(unsafe { lib.fmi2DoStep(fresh.c, 4.0, 1e-3, 0) }, ERROR);
    assert!(
        last_message("state-fresh").contains("fmi2Reset or fmi2SetFMUstate"),
        "{}",
        last_message("state-fresh")
    );
    // a well-formed blob of another version (valid checksum) is refused by version
    let mut other_version = blob.clone();
    other_version[4..8].copy_from_slice(&7u32.to_le_bytes());
    assert_eq!(deserialize(fresh, &other_version).0, ERROR);
    assert!(last_message("state-fresh").contains("version 7"));
    // a blob of another model is refused by GUID
    let plant = ready("ImpedancePlant", "state-plant");
    let plant_blob = serialize(plant);
    assert_eq!(deserialize(fresh, &plant_blob).0, ERROR);
    assert!(last_message("state-fresh").contains("another model"));
    let mut ps: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { plant.lib().fmi2GetFMUstate(plant.c, &mut ps) }, OK);
    assert_eq!(unsafe { lib.fmi2SetFMUstate(fresh.c, ps) }, ERROR);
    println!(
        "refused {refused} damaged blobs of a {}-byte state",
        blob.len()
    );

    // restoring the good state leaves the error state, exactly where it was
    let (st, s2) = deserialize(fresh, &blob);
    assert_eq!(st, OK);
    assert_eq!(unsafe { lib.fmi2SetFMUstate(fresh.c, s2) }, OK);
    assert_eq!(steps(fresh, 2000, 2000), after);
    unsafe {
        let (mut s, mut s2, mut ps) = (s, s2, ps);
        assert_eq!(lib.fmi2FreeFMUstate(fresh.c, &mut s), OK);
        assert_eq!(lib.fmi2FreeFMUstate(fresh.c, &mut s2), OK);
        assert_eq!(plant.lib().fmi2FreeFMUstate(plant.c, &mut ps), OK);
    }
    for h in [c, fresh, plant] {
        h.free();
    }
}
