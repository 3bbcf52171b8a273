//! Both C ABIs in-process: the library's own `extern "C"` functions
//! (`fmi_layer::fmi2`, `fmi_layer::fmi3`) are ordinary Rust functions here,
//! so the fuzzer's coverage feedback and AddressSanitizer see the FMI layer
//! and the models themselves, not a driver around a dlopen'ed `.so`.
//!
//! The bytes pick an FMI version, a model, and a call sequence with fuzzed
//! value references, values (any f64 bits), counts and null pointers. The
//! caller never lies about buffer sizes (that would be the caller's undefined
//! behaviour, not the FMU's). A finding is a crash, a sanitizer report, or a
//! fatal status: the layer returns fatal only for a caught panic, i.e. a bug.
#![no_main]

use fmi_layer::fmi_sys::{fmi2, fmi3};
use libfuzzer_sys::fuzz_target;
use std::ffi::{c_char, CString};
use tank_impedance_fmus::FACTORIES;
use fmi_layer::{fmi2 as f2, fmi3 as f3};

/// The fuzzer's bytes, read as arguments.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        let (first, rest) = self.0.split_first().unwrap_or((&0, &[]));
        self.0 = rest;
        *first
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    fn f64(&mut self) -> f64 {
        match self.u8() % 4 {
            0 => 0.1 * f64::from(self.u8() as i8), // small, plausible values
            1 => f64::from_bits(u64::from(self.u32()) << 32 | u64::from(self.u32())),
            2 => [f64::NAN, f64::INFINITY, -1e308, 1e15, -0.0][self.u8() as usize % 5],
            _ => 1e-3,
        }
    }
    /// A value reference: mostly a real one, sometimes anything.
    fn vr(&mut self, count: u32) -> u32 {
        if self.u8() < 230 {
            u32::from(self.u8()) % count.max(1)
        } else {
            self.u32()
        }
    }
    fn done(&self) -> bool {
        self.0.is_empty()
    }
}

unsafe extern "C" fn log3(
    _env: fmi3::fmi3InstanceEnvironment,
    _status: fmi3::fmi3Status,
    category: fmi3::fmi3String,
    message: fmi3::fmi3String,
) {
    // read what the FMU passed, so that the sanitizer checks it
    let _ = unsafe { std::ffi::CStr::from_ptr(category) }
        .to_bytes()
        .len();
    let _ = unsafe { std::ffi::CStr::from_ptr(message) }
        .to_bytes()
        .len();
}

fn assert_not_fatal(status: u32, call: &str) {
    assert_ne!(status, 4, "{call} returned fatal: a panic inside the FMU");
}

/// Every model's table, GUID and token, computed once (not per input).
fn described() -> &'static [fmi_layer::Described] {
    static ALL: std::sync::OnceLock<Vec<fmi_layer::Described>> = std::sync::OnceLock::new();
    ALL.get_or_init(|| fmi_layer::Described::all(FACTORIES))
}

fn fmi2_run(b: &mut Bytes, model: usize) {
    let d = &described()[model];
    let table = &d.table;
    let n = table.variables.len() as u32;
    let guid = CString::new(d.guid.as_str()).unwrap();
    let callbacks = fmi2::fmi2CallbackFunctions {
        logger: Some(fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let c = unsafe {
        fmi_layer::fmi2::fmi2Instantiate(
            c"fuzz".as_ptr(),
            fmi2::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            1,
        )
    };
    assert!(!c.is_null());
    let mut t = 0.0;
    let mut states: Vec<fmi2::fmi2FMUstate> = Vec::new();
    while !b.done() {
        let (name, s) = unsafe {
            match b.u8() % 14 {
                0 => (
                    "SetupExperiment",
                    f2::fmi2SetupExperiment(c, 0, 0.0, b.f64(), b.u8() as i32 % 2, b.f64()),
                ),
                1 => (
                    "EnterInitializationMode",
                    f2::fmi2EnterInitializationMode(c),
                ),
                2 => ("ExitInitializationMode", f2::fmi2ExitInitializationMode(c)),
                3 | 4 => {
                    let h = b.f64();
                    let s = f2::fmi2DoStep(c, t, h, 0);
                    if s == 0 {
                        t += h;
                    }
                    ("DoStep", s)
                }
                5 => {
                    let k = (b.u8() % 8) as usize;
                    let vrs: Vec<u32> = (0..k).map(|_| b.vr(n)).collect();
                    let vals: Vec<f64> = (0..k).map(|_| b.f64()).collect();
                    (
                        "SetReal",
                        f2::fmi2SetReal(c, vrs.as_ptr(), k, vals.as_ptr()),
                    )
                }
                6 => {
                    let k = (b.u8() % 8) as usize;
                    let vrs: Vec<u32> = (0..k).map(|_| b.vr(n)).collect();
                    let mut out = vec![0.0; k];
                    (
                        "GetReal",
                        f2::fmi2GetReal(c, vrs.as_ptr(), k, out.as_mut_ptr()),
                    )
                }
                7 => {
                    let (vr, x) = (b.vr(n), b.u32() as i32 % 5);
                    ("SetInteger", f2::fmi2SetInteger(c, &vr, 1, &x))
                }
                8 => ("Terminate", f2::fmi2Terminate(c)),
                9 => {
                    t = 0.0;
                    ("Reset", f2::fmi2Reset(c))
                }
                10 => {
                    let mut s = std::ptr::null_mut();
                    let st = f2::fmi2GetFMUstate(c, &mut s);
                    if !s.is_null() {
                        states.push(s);
                    }
                    ("GetFMUstate", st)
                }
                11 => match states.last() {
                    Some(&s) => {
                        let st = f2::fmi2SetFMUstate(c, s);
                        let mut r = 0.0;
                        f2::fmi2GetRealStatus(
                            c,
                            fmi2::fmi2StatusKind_fmi2LastSuccessfulTime,
                            &mut r,
                        );
                        t = r;
                        ("SetFMUstate", st)
                    }
                    None => (
                        "SetFMUstate(null)",
                        f2::fmi2SetFMUstate(c, std::ptr::null_mut()),
                    ),
                },
                12 => match states.last() {
                    Some(&s) => {
                        let mut size = 0;
                        f2::fmi2SerializedFMUstateSize(c, s, &mut size);
                        let mut bytes = vec![0 as c_char; size];
                        f2::fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size);
                        // flip a byte now and then: a corrupt blob must be refused, never read
                        if size > 0 && b.u8() < 64 {
                            let at = b.u32() as usize % size;
                            bytes[at] ^= 1 << (b.u8() % 8);
                        }
                        let mut back = std::ptr::null_mut();
                        let st = f2::fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut back);
                        if !back.is_null() {
                            states.push(back);
                        }
                        ("DeSerializeFMUstate", st)
                    }
                    None => ("", 0),
                },
                _ => {
                    let mut v = 0;
                    ("GetStatus", f2::fmi2GetStatus(c, b.u8() as u32 % 5, &mut v))
                }
            }
        };
        assert_not_fatal(s as u32, name);
    }
    for mut s in states {
        unsafe { f2::fmi2FreeFMUstate(c, &mut s) };
    }
    unsafe { f2::fmi2FreeInstance(c) };
}

fn fmi3_run(b: &mut Bytes, model: usize) {
    let d = &described()[model];
    let table = &d.table;
    let groups = table.groups.len() as u32 + 1; // and time
    let size = |vr: u32| -> usize { table.group_by_reference(vr).map_or(1, |g| g.len()) };
    let token = CString::new(d.token.as_str()).unwrap();
    let c = unsafe {
        fmi_layer::fmi3::fmi3InstantiateCoSimulation(
            c"fuzz".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(log3),
            None,
        )
    };
    assert!(!c.is_null());
    let mut t = 0.0;
    let mut states: Vec<fmi3::fmi3FMUState> = Vec::new();
    while !b.done() {
        let (name, s) = unsafe {
            match b.u8() % 14 {
                0 => {
                    t = b.f64();
                    (
                        "EnterInitializationMode",
                        f3::fmi3EnterInitializationMode(c, false, 0.0, t, b.u8() % 2 == 0, b.f64()),
                    )
                }
                1 => ("ExitInitializationMode", f3::fmi3ExitInitializationMode(c)),
                2 | 3 => {
                    let h = b.f64();
                    let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
                    let s =
                        f3::fmi3DoStep(c, t, h, false, &mut e, &mut term, &mut early, &mut last);
                    if s == 0 {
                        t = last;
                    }
                    ("DoStep", s)
                }
                4 | 5 => {
                    let k = (b.u8() % 4) as usize;
                    let vrs: Vec<u32> = (0..k).map(|_| b.vr(groups)).collect();
                    let held: usize = vrs.iter().map(|&v| size(v)).sum();
                    // nValues as held, or off by up to two (the buffer holds the larger)
                    let n_values = (held + (b.u8() % 5) as usize).saturating_sub(2);
                    let vals: Vec<f64> = (0..held.max(n_values)).map(|_| b.f64()).collect();
                    (
                        "SetFloat64",
                        f3::fmi3SetFloat64(c, vrs.as_ptr(), k, vals.as_ptr(), n_values),
                    )
                }
                6 => {
                    let k = (b.u8() % 4) as usize;
                    let vrs: Vec<u32> = (0..k).map(|_| b.vr(groups)).collect();
                    let held: usize = vrs.iter().map(|&v| size(v)).sum();
                    let n_values = (held + (b.u8() % 5) as usize).saturating_sub(2);
                    let mut out = vec![0.0; held.max(n_values)];
                    (
                        "GetFloat64",
                        f3::fmi3GetFloat64(c, vrs.as_ptr(), k, out.as_mut_ptr(), n_values),
                    )
                }
                7 => {
                    let (vr, x) = (b.vr(groups), i64::from(b.u32() as i32 % 5));
                    ("SetInt64", f3::fmi3SetInt64(c, &vr, 1, &x, 1))
                }
                8 => ("Terminate", f3::fmi3Terminate(c)),
                9 => {
                    t = 0.0;
                    ("Reset", f3::fmi3Reset(c))
                }
                10 => {
                    let mut s = std::ptr::null_mut();
                    let st = f3::fmi3GetFMUState(c, &mut s);
                    if !s.is_null() {
                        states.push(s);
                    }
                    ("GetFMUState", st)
                }
                11 => match states.last() {
                    Some(&s) => {
                        let st = f3::fmi3SetFMUState(c, s);
                        let mut now = [0.0];
                        f3::fmi3GetFloat64(c, &0, 1, now.as_mut_ptr(), 1);
                        t = now[0];
                        ("SetFMUState", st)
                    }
                    None => (
                        "SetFMUState(null)",
                        f3::fmi3SetFMUState(c, std::ptr::null_mut()),
                    ),
                },
                12 => match states.last() {
                    Some(&s) => {
                        let mut size = 0;
                        f3::fmi3SerializedFMUStateSize(c, s, &mut size);
                        let mut bytes = vec![0u8; size];
                        f3::fmi3SerializeFMUState(c, s, bytes.as_mut_ptr(), size);
                        if size > 0 && b.u8() < 64 {
                            let at = b.u32() as usize % size;
                            bytes[at] ^= 1 << (b.u8() % 8);
                        }
                        let mut back = std::ptr::null_mut();
                        let st = f3::fmi3DeserializeFMUState(c, bytes.as_ptr(), size, &mut back);
                        if !back.is_null() {
                            states.push(back);
                        }
                        ("DeserializeFMUState", st)
                    }
                    None => ("", 0),
                },
                _ => match b.u8() % 4 {
                    0 => ("EnterEventMode", f3::fmi3EnterEventMode(c)),
                    1 => ("EnterConfigurationMode", f3::fmi3EnterConfigurationMode(c)),
                    2 => ("SetTime", f3::fmi3SetTime(c, b.f64())),
                    _ => ("EnterStepMode", f3::fmi3EnterStepMode(c)),
                },
            }
        };
        assert_not_fatal(s, name);
    }
    for mut s in states {
        unsafe { f3::fmi3FreeFMUState(c, &mut s) };
    }
    unsafe { f3::fmi3FreeInstance(c) };
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let version = b.u8();
    let model = b.u8() as usize % FACTORIES.len();
    if version % 2 == 0 {
        fmi2_run(&mut b, model);
    } else {
        fmi3_run(&mut b, model);
    }
});
