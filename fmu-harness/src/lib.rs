//! An importer of our own, for hostile testing. It knows the FMUs only as an
//! importer does: it builds the `.fmu` archives from the current sources,
//! unpacks them, reads each `modelDescription.xml` with its own reader
//! ([`description`]), loads `binaries/linux64/<id>.so` with libloading (as
//! fmpy or libcosim do), logs through a real variadic C logger (fmi-sys's
//! `callback_logger_handler`, which formats with vsnprintf), and checks every
//! call against a reference model written from the FMI 2.0 standard
//! ([`standard`], [`oracle`]). It imports nothing from the library.
#![allow(clippy::missing_safety_doc, clippy::large_enum_variant)]

pub mod description;
pub mod fmi3;
pub mod fmu;
pub mod oracle;
pub mod platform;
pub mod published;
pub mod standard;

pub use description::ModelDescription;
pub use fmu::{fmu, Fmu};

use fmi_sys::fmi2::*;
use std::collections::BTreeMap;
use std::ffi::CString;
use std::sync::{Mutex, Once};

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
static RETAIN: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(true);

/// Whether the logger keeps message texts (it always counts errors). The heap
/// test turns it off, so that only the FMU's own memory is measured.
pub fn retain_messages(on: bool) {
    RETAIN.store(on, std::sync::atomic::Ordering::Relaxed);
}

struct Collector;

impl log::Log for Collector {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.level() == log::Level::Error {
            *ERRORS
                .lock()
                .unwrap()
                .entry(record.target().to_string())
                .or_default() += 1;
        }
        if !RETAIN.load(std::sync::atomic::Ordering::Relaxed) {
            return;
        }
        let mut all = MESSAGES.lock().unwrap();
        if all.len() >= KEEP {
            all.drain(..KEEP / 2);
        }
        all.push(Message {
            instance: record.target().to_string(),
            level: record.level(),
            text: record.args().to_string(),
        });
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
    MESSAGES
        .lock()
        .unwrap()
        .iter()
        .filter(|m| m.instance == instance)
        .cloned()
        .collect()
}

/// The last message logged for `instance` ("" if none).
pub fn last_message(instance: &str) -> String {
    messages_for(instance)
        .last()
        .map(|m| m.text.clone())
        .unwrap_or_default()
}

/// Error messages logged so far for `instance`.
pub fn error_count(instance: &str) -> usize {
    ERRORS.lock().unwrap().get(instance).copied().unwrap_or(0)
}

/// An instance of one FMU. It may cross threads: the FMU's instances are
/// independent, and each is used by one thread at a time.
#[derive(Clone, Copy)]
pub struct Handle {
    pub c: fmi2Component,
    pub fmu: &'static Fmu,
}
unsafe impl Send for Handle {}

impl Handle {
    pub fn lib(&self) -> &'static Fmi2Binding {
        &self.fmu.lib
    }
    pub fn md(&self) -> &'static ModelDescription {
        &self.fmu.md
    }
    pub fn vr(&self, name: &str) -> u32 {
        self.fmu.md.vr(name)
    }
    pub fn free(self) {
        unsafe { self.lib().fmi2FreeInstance(self.c) }
    }
}

/// `fmi2Instantiate` of model `id` with the GUID its XML declares.
pub fn instantiate(id: &str, name: &str, logging: bool) -> Handle {
    let fmu = fmu(id);
    let (name, guid) = (
        CString::new(name).unwrap(),
        CString::new(fmu.md.guid.clone()).unwrap(),
    );
    let location = format!("file://{}/resources", fmu.dir.display());
    let location = CString::new(location).unwrap();
    // the FMU copies the callbacks, so a value on the stack is enough
    let cb = callbacks();
    let c = unsafe {
        fmu.lib.fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            location.as_ptr(),
            &cb,
            0,
            logging as i32,
        )
    };
    assert!(!c.is_null(), "instantiation of {id} failed");
    Handle { c, fmu }
}

/// Instantiate, set up at t = 0, initialize.
pub fn ready(id: &str, name: &str) -> Handle {
    let h = instantiate(id, name, false);
    unsafe {
        assert_eq!(
            h.lib().fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status_fmi2OK
        );
        assert_eq!(h.lib().fmi2EnterInitializationMode(h.c), fmi2Status_fmi2OK);
        assert_eq!(h.lib().fmi2ExitInitializationMode(h.c), fmi2Status_fmi2OK);
    }
    h
}

/// How a paper run through the C ABI is set up.
#[derive(Clone, Copy, Debug)]
pub struct PaperRun {
    /// `controller`: 1 conventional, 2 quadratic, 3 exponential.
    pub controller: i32,
    /// `tank_update`: 1 exact, 2 paper.
    pub tank_update: i32,
    pub t_0: f64,
    pub force_magnitude: f64,
    pub steps: usize,
}

impl PaperRun {
    /// `controller` and `tank_update` by item name, coded as the controller's XML says.
    pub fn new(controller: &str, tank_update: &str, steps: usize) -> Self {
        let md = &fmu("TankImpedanceController").md;
        Self {
            controller: md.code("controller", controller),
            tank_update: md.code("tank_update", tank_update),
            t_0: 1.0,
            force_magnitude: 5.0,
            steps,
        }
    }
}

/// What a paper run through the C ABI saw at every communication point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PaperTrace {
    pub f_tau: Vec<f64>,
    pub e: Vec<f64>,
    pub tank: Vec<f64>,
    pub margin: Vec<f64>,
    /// The time of the first call that did not return fmi2OK, and its status.
    pub failed: Option<(f64, fmi2Status)>,
}

/// Couples the three FMUs of the paper's step scenario (N = 1) for
/// `run.steps` communication steps of 1 ms, as a master does.
pub fn paper_run(tag: &str, run: PaperRun) -> PaperTrace {
    let s = instantiate("ImpedanceScenario", &format!("{tag}-s"), false);
    let c = instantiate("TankImpedanceController", &format!("{tag}-c"), false);
    let p = instantiate("ImpedancePlant", &format!("{tag}-p"), false);
    unsafe {
        for h in [s, c, p] {
            assert_eq!(h.lib().fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(h.lib().fmi2EnterInitializationMode(h.c), 0);
        }
        let l = c.lib();
        assert_eq!(
            l.fmi2SetInteger(c.c, &c.vr("controller"), 1, &run.controller),
            0
        );
        assert_eq!(
            l.fmi2SetInteger(c.c, &c.vr("tank_update"), 1, &run.tank_update),
            0
        );
        assert_eq!(l.fmi2SetReal(c.c, &c.vr("T_0"), 1, &run.t_0), 0);
        assert_eq!(
            s.lib()
                .fmi2SetReal(s.c, &s.vr("force.magnitude"), 1, &run.force_magnitude),
            0
        );
    }
    let mut trace = PaperTrace::default();
    for h in [s, c, p] {
        let st = unsafe { h.lib().fmi2ExitInitializationMode(h.c) };
        if st != 0 {
            trace.failed = Some((0.0, st));
        }
    }
    let names = ["x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext"];
    let s_out: Vec<u32> = names.iter().map(|n| s.vr(n)).collect();
    let c_in: Vec<u32> = names
        .iter()
        .map(|n| c.vr(n))
        .chain([c.vr("x"), c.vr("v")])
        .collect();
    let c_out: Vec<u32> = ["F_tau", "e", "T", "passivity_margin"]
        .iter()
        .map(|n| c.vr(n))
        .collect();
    let p_out = [p.vr("x"), p.vr("v")];
    let p_in = [p.vr("F_tau"), p.vr("F_ext")];
    let mut t = 0.0;
    let mut buf = [0.0; 9];
    let mut out = [0.0; 4];
    'run: for _ in 0..run.steps {
        if trace.failed.is_some() {
            break;
        }
        unsafe {
            let statuses = [
                s.lib()
                    .fmi2GetReal(s.c, s_out.as_ptr(), 7, buf.as_mut_ptr()),
                p.lib()
                    .fmi2GetReal(p.c, p_out.as_ptr(), 2, buf[7..].as_mut_ptr()),
                c.lib().fmi2SetReal(c.c, c_in.as_ptr(), 9, buf.as_ptr()),
                c.lib()
                    .fmi2GetReal(c.c, c_out.as_ptr(), 4, out.as_mut_ptr()),
            ];
            if let Some(&st) = statuses.iter().find(|&&st| st != 0) {
                trace.failed = Some((t, st));
                break 'run;
            }
            assert!(
                buf.iter().chain(&out).all(|v| !v.is_nan()),
                "NaN read at t = {t}"
            );
            trace.f_tau.push(out[0]);
            trace.e.push(out[1]);
            trace.tank.push(out[2]);
            trace.margin.push(out[3]);
            let f = [out[0], buf[6]];
            let st = p.lib().fmi2SetReal(p.c, p_in.as_ptr(), 2, f.as_ptr());
            if st != 0 {
                trace.failed = Some((t, st));
                break 'run;
            }
            for h in [s, c, p] {
                let st = h.lib().fmi2DoStep(h.c, t, 1e-3, 0);
                if st != 0 {
                    trace.failed = Some((t, st));
                    break 'run;
                }
            }
        }
        t += 1e-3;
    }
    for h in [s, c, p] {
        h.free();
    }
    trace
}

/// Bytes of heap in use (glibc), for leak checks across many instantiations.
pub fn heap_in_use() -> usize {
    unsafe { libc::mallinfo2() }.uordblks
}
