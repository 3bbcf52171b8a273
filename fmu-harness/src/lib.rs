//! An importer of our own, for hostile testing: loads the built shared library
//! with libloading (as fmpy or libcosim do), logs through a real variadic C
//! logger (fmi-sys's `callback_logger_handler`, which formats with vsnprintf),
//! and keeps a reference model of what the FMI 2.0 standard says each call
//! must return, so that a random call sequence can be checked call by call.
#![allow(clippy::missing_safety_doc, clippy::manual_is_multiple_of, clippy::large_enum_variant)]

pub mod oracle;

use fmi_sys::fmi2::*;
use std::ffi::CString;
use std::path::PathBuf;
use std::collections::BTreeMap;
use std::sync::{Mutex, Once};

/// The library under test: `$FMU_LIBRARY`, else `target/release/libtank_impedance.so`.
pub fn library_path() -> PathBuf {
    if let Some(p) = std::env::var_os("FMU_LIBRARY") {
        return PathBuf::from(p);
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let lib = target.join("release").join("libtank_impedance.so");
    assert!(lib.is_file(), "{} not found: build it with `cargo build --release -p tank-impedance`", lib.display());
    lib
}

/// The loaded library. Kept loaded for the life of the test process.
pub fn load() -> &'static Fmi2Binding {
    static LIB: std::sync::OnceLock<Fmi2Binding> = std::sync::OnceLock::new();
    LIB.get_or_init(|| unsafe { Fmi2Binding::new(library_path()) }.expect("the FMU library loads"))
}

/// One message that reached the logger.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Message {
    pub instance: String,
    pub level: log::Level,
    pub text: String,
}

static MESSAGES: Mutex<Vec<Message>> = Mutex::new(Vec::new());
static ERRORS: Mutex<BTreeMap<String, usize>> = Mutex::new(BTreeMap::new());
/// Keep at most this many messages (the hostile run logs hundreds of thousands).
const KEEP: usize = 10_000;

struct Collector;

impl log::Log for Collector {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.level() == log::Level::Error {
            *ERRORS.lock().unwrap().entry(record.target().to_string()).or_default() += 1;
        }
        let mut all = MESSAGES.lock().unwrap();
        if all.len() >= KEEP {
            all.drain(..KEEP / 2);
        }
        all.push(Message { instance: record.target().to_string(), level: record.level(), text: record.args().to_string() });
    }
    fn flush(&self) {}
}

/// The callbacks an importer passes: the variadic C logger of fmi-sys.
pub fn callbacks() -> fmi2CallbackFunctions {
    static INIT: Once = Once::new();
    INIT.call_once(|| {
        log::set_logger(&Collector).expect("one logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
    fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Messages logged so far for `instance`.
pub fn messages_for(instance: &str) -> Vec<Message> {
    MESSAGES.lock().unwrap().iter().filter(|m| m.instance == instance).cloned().collect()
}

/// Error messages logged so far for `instance`.
pub fn error_count(instance: &str) -> usize {
    ERRORS.lock().unwrap().get(instance).copied().unwrap_or(0)
}

/// A model of the library by identifier: its GUID and variable table.
pub fn model(id: &str) -> (String, tank_impedance::fmi::Table) {
    let f = tank_impedance::models::FACTORIES
        .iter()
        .find(|f| (f.table)().model_identifier == id)
        .unwrap_or_else(|| panic!("no model {id}"));
    let t = (f.table)();
    (tank_impedance::fmi::guid(&t), t)
}

/// An instance handle that may cross threads (the library's instances are
/// independent; each is used by one thread at a time).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Handle(pub fmi2Component);
unsafe impl Send for Handle {}

pub fn instantiate(id: &str, name: &str, logging: bool) -> Handle {
    let lib = load();
    let (guid, _) = model(id);
    let (name, guid) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
    // the library copies the callbacks, so a value on the stack is enough
    let cb = callbacks();
    let c = unsafe {
        lib.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), c"file:///tmp".as_ptr(), &cb, 0, logging as i32)
    };
    assert!(!c.is_null(), "instantiation of {id} failed");
    Handle(c)
}

/// Instantiate, set up at t = 0, initialize.
pub fn ready(id: &str, name: &str) -> Handle {
    let lib = load();
    let h = instantiate(id, name, false);
    unsafe {
        assert_eq!(lib.fmi2SetupExperiment(h.0, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
        assert_eq!(lib.fmi2EnterInitializationMode(h.0), fmi2Status_fmi2OK);
        assert_eq!(lib.fmi2ExitInitializationMode(h.0), fmi2Status_fmi2OK);
    }
    h
}

pub fn vr(table: &tank_impedance::fmi::Table, name: &str) -> u32 {
    table.variables.iter().position(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")) as u32
}

/// Runs the three FMUs of the paper's step scenario (N = 1) for `steps`
/// communication steps of 1 ms and returns F_tau at every point.
pub fn paper_run(tag: &str, controller: i32, steps: usize, force_magnitude: f64) -> Vec<f64> {
    let lib = load();
    let (_, ts) = model("ImpedanceScenario");
    let (_, tc) = model("TankImpedanceController");
    let (_, tp) = model("ImpedancePlant");
    let s = instantiate("ImpedanceScenario", &format!("{tag}-s"), false);
    let c = instantiate("TankImpedanceController", &format!("{tag}-c"), false);
    let p = instantiate("ImpedancePlant", &format!("{tag}-p"), false);
    unsafe {
        for h in [s, c, p] {
            assert_eq!(lib.fmi2SetupExperiment(h.0, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(lib.fmi2EnterInitializationMode(h.0), 0);
        }
        assert_eq!(lib.fmi2SetInteger(c.0, &vr(&tc, "controller"), 1, &controller), 0);
        assert_eq!(lib.fmi2SetReal(s.0, &vr(&ts, "force.magnitude"), 1, &force_magnitude), 0);
        for h in [s, c, p] {
            assert_eq!(lib.fmi2ExitInitializationMode(h.0), 0);
        }
    }
    let names = ["x_d", "v_d", "a_d", "Lambda_d", "D_d", "K_d", "F_ext"];
    let s_out: Vec<u32> = names.iter().map(|n| vr(&ts, n)).collect();
    let c_in: Vec<u32> = names.iter().map(|n| vr(&tc, n)).chain([vr(&tc, "x"), vr(&tc, "v")]).collect();
    let p_out = [vr(&tp, "x"), vr(&tp, "v")];
    let p_in = [vr(&tp, "F_tau"), vr(&tp, "F_ext")];
    let f_tau = vr(&tc, "F_tau");
    let mut trace = Vec::with_capacity(steps);
    let mut t = 0.0;
    let mut buf = [0.0; 9];
    for _ in 0..steps {
        unsafe {
            assert_eq!(lib.fmi2GetReal(s.0, s_out.as_ptr(), 7, buf.as_mut_ptr()), 0);
            assert_eq!(lib.fmi2GetReal(p.0, p_out.as_ptr(), 2, buf[7..].as_mut_ptr()), 0);
            assert_eq!(lib.fmi2SetReal(c.0, c_in.as_ptr(), 9, buf.as_ptr()), 0);
            let mut f = [0.0; 2];
            assert_eq!(lib.fmi2GetReal(c.0, &f_tau, 1, f.as_mut_ptr()), 0);
            f[1] = buf[6];
            assert_eq!(lib.fmi2SetReal(p.0, p_in.as_ptr(), 2, f.as_ptr()), 0);
            trace.push(f[0]);
            for h in [s, c, p] {
                assert_eq!(lib.fmi2DoStep(h.0, t, 1e-3, 0), 0);
            }
        }
        t += 1e-3;
    }
    unsafe {
        for h in [s, c, p] {
            lib.fmi2FreeInstance(h.0);
        }
    }
    trace
}

/// Bytes of heap in use (glibc), for leak checks across many instantiations.
pub fn heap_in_use() -> usize {
    unsafe { libc::mallinfo2() }.uordblks
}
