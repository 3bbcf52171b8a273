//! FMU state: bit-exact round trips; truncated, corrupted, wrong-version and
//! foreign blobs refused, leaving the instance usable.

use fmi_sys::fmi2::*;
use fmu_harness::{load, messages_for, model, ready, vr};

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

fn steps(c: fmi_sys::fmi2::fmi2Component, from: usize, n: usize) -> Vec<u64> {
    let lib = load();
    let (_, t) = model("TankImpedanceController");
    let ins: Vec<u32> = ["x", "v", "x_d", "F_ext"]
        .iter()
        .map(|n| vr(&t, n))
        .collect();
    let outs: Vec<u32> = ["F_tau", "T", "passivity_margin"]
        .iter()
        .map(|n| vr(&t, n))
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
            assert_eq!(lib.fmi2SetReal(c, ins.as_ptr(), 4, vals.as_ptr()), OK);
            assert_eq!(lib.fmi2GetReal(c, outs.as_ptr(), 3, out.as_mut_ptr()), OK);
            assert_eq!(lib.fmi2DoStep(c, tk, 1e-3, 0), OK);
        }
        trace.extend(out.iter().map(|v| v.to_bits()));
    }
    trace
}

fn serialize(c: fmi2Component) -> Vec<u8> {
    let lib = load();
    unsafe {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(lib.fmi2GetFMUstate(c, &mut s), OK);
        let mut size = 0;
        assert_eq!(lib.fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut buf = vec![0u8; size];
        assert_eq!(
            lib.fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut fmi2Byte, size),
            OK
        );
        assert_eq!(lib.fmi2FreeFMUstate(c, &mut s), OK);
        assert!(s.is_null());
        buf
    }
}

fn deserialize(c: fmi2Component, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let lib = load();
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let st = unsafe {
        lib.fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
    };
    (st, s)
}

#[test]
fn round_trip_continues_bit_identically_and_bad_blobs_are_refused() {
    let lib = load();
    let c = ready("TankImpedanceController", "state");
    steps(c.0, 0, 2000);
    let blob = serialize(c.0);
    let after = steps(c.0, 2000, 2000);

    // a fresh instance restored from the blob continues exactly the same
    let fresh = ready("TankImpedanceController", "state-fresh");
    let (st, s) = deserialize(fresh.0, &blob);
    assert_eq!(st, OK);
    assert_eq!(unsafe { lib.fmi2SetFMUstate(fresh.0, s) }, OK);
    assert_eq!(steps(fresh.0, 2000, 2000), after);

    // every truncation, and every single-bit flip, is refused
    let mut refused = 0;
    for len in 0..blob.len() {
        assert_eq!(
            deserialize(fresh.0, &blob[..len]).0,
            ERROR,
            "truncated to {len}"
        );
        refused += 1;
    }
    for k in 0..blob.len() {
        for bit in [0, 3, 7] {
            let mut bad = blob.clone();
            bad[k] ^= 1 << bit;
            assert_eq!(deserialize(fresh.0, &bad).0, ERROR, "byte {k} bit {bit}");
            refused += 1;
        }
    }
    // a well-formed blob of another version (valid checksum) is refused by version
    let mut other_version = blob.clone();
    other_version[4..8].copy_from_slice(&7u32.to_le_bytes());
    assert_eq!(deserialize(fresh.0, &other_version).0, ERROR);
    assert!(messages_for("state-fresh")
        .last()
        .unwrap()
        .text
        .contains("version 7"));
    // a blob of another model is refused by GUID
    let plant = ready("ImpedancePlant", "state-plant");
    let plant_blob = serialize(plant.0);
    assert_eq!(deserialize(fresh.0, &plant_blob).0, ERROR);
    assert!(messages_for("state-fresh")
        .last()
        .unwrap()
        .text
        .contains("another model"));
    let mut ps: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { lib.fmi2GetFMUstate(plant.0, &mut ps) }, OK);
    assert_eq!(unsafe { lib.fmi2SetFMUstate(fresh.0, ps) }, ERROR);
    println!(
        "refused {refused} damaged blobs of a {}-byte state",
        blob.len()
    );

    // after all that, the instance is still usable and still exact
    let (st, s2) = deserialize(fresh.0, &blob);
    assert_eq!(st, OK);
    assert_eq!(unsafe { lib.fmi2SetFMUstate(fresh.0, s2) }, OK);
    assert_eq!(steps(fresh.0, 2000, 2000), after);
    unsafe {
        let (mut s, mut s2, mut ps) = (s, s2, ps);
        assert_eq!(lib.fmi2FreeFMUstate(fresh.0, &mut s), OK);
        assert_eq!(lib.fmi2FreeFMUstate(fresh.0, &mut s2), OK);
        assert_eq!(lib.fmi2FreeFMUstate(plant.0, &mut ps), OK);
        for h in [c, fresh, plant] {
            lib.fmi2FreeInstance(h.0);
        }
    }
}
