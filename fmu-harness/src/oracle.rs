//! A reference model of the FMI 2.0 co-simulation rules this library follows,
//! and a driver that makes random calls (valid and invalid) and checks each
//! returned status against it, plus that every error reached the logger.

use crate::{error_count, instantiate, load, model, Handle};
use fmi_sys::fmi2::*;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::ffi::CString;
use tank_impedance::fmi::{Causality, Kind, Table, Variability};

/// The phases the reference model distinguishes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    Error,
}

use Phase::*;

const GET: &[Phase] = &[Initialization, StepComplete, Terminated, Error];
const SET: &[Phase] = &[Instantiated, Initialization, StepComplete];
const ANY: &[Phase] = &[Instantiated, Initialization, StepComplete, Terminated, Error];
const STATUS: &[Phase] = &[StepComplete, Terminated, Error];

#[derive(Clone, Copy, Debug, PartialEq)]
struct Clock {
    phase: Phase,
    time: f64,
    stop: Option<f64>,
}

/// One live instance and what the reference model knows of it.
struct Slot {
    handle: Handle,
    name: String,
    clock: Clock,
    /// FMU states taken from this instance, with the clock they hold.
    states: Vec<(fmi2FMUstate, Clock)>,
    /// Serialized states, with the clock they hold.
    blobs: Vec<(Vec<u8>, Clock)>,
}

/// Counts per call and phase: what the random sequence covered.
#[derive(Default, Debug)]
pub struct Coverage {
    pub calls: usize,
    pub ok: usize,
    pub errors: usize,
    pub by_call: BTreeMap<(&'static str, Phase), (usize, usize)>,
}

/// Where the driver's choices come from: a seeded stream (tests) or the bytes
/// of a fuzzer's input (`fuzz/`), which end in zeros.
pub enum Source {
    Seeded(ChaCha8Rng),
    Bytes(Vec<u8>, usize),
}

impl Source {
    fn next_u64(&mut self) -> u64 {
        match self {
            Source::Seeded(r) => r.next_u64(),
            Source::Bytes(b, at) => {
                let mut w = [0u8; 8];
                for x in w.iter_mut() {
                    *x = b.get(*at).copied().unwrap_or(0);
                    *at += 1;
                }
                u64::from_le_bytes(w)
            }
        }
    }
}

pub struct Driver {
    rng: Source,
    table: Table,
    guid: String,
    slots: Vec<Slot>,
    /// A state of another model (the plant): must be refused.
    foreign: fmi2FMUstate,
    /// The plant instance that state came from.
    foreign_owner: Handle,
    serial: usize,
    pub coverage: Coverage,
}

fn ok(s: fmi2Status) -> bool {
    s == fmi2Status_fmi2OK
}

impl Driver {
    pub const MODEL: &'static str = "TankImpedanceController";

    pub fn new(seed: u64, slots: usize) -> Self {
        Self::from_source(Source::Seeded(ChaCha8Rng::seed_from_u64(seed)), slots)
    }

    pub fn from_source(source: Source, slots: usize) -> Self {
        let (guid, table) = model(Self::MODEL);
        let lib = load();
        // a state of the plant, to offer to the controller
        let plant = crate::ready("ImpedancePlant", "foreign-plant");
        let mut foreign: fmi2FMUstate = std::ptr::null_mut();
        assert!(ok(unsafe { lib.fmi2GetFMUstate(plant.0, &mut foreign) }));
        let mut d = Driver {
            rng: source,
            table,
            guid,
            slots: Vec::new(),
            foreign,
            foreign_owner: plant,
            serial: 0,
            coverage: Coverage::default(),
        };
        for _ in 0..slots {
            let s = d.fresh_slot();
            d.slots.push(s);
        }
        d
    }

    fn fresh_slot(&mut self) -> Slot {
        self.serial += 1;
        // names with '%' and format directives: must reach the logger as data
        let name = format!("hostile-{}-%s%d%n", self.serial);
        Slot { handle: instantiate(Self::MODEL, &name, true), name, clock: Clock { phase: Instantiated, time: 0.0, stop: None }, states: Vec::new(), blobs: Vec::new() }
    }

    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[(self.rng.next_u64() % xs.len() as u64) as usize]
    }

    fn unit(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A value reference: usually a real variable of the table, sometimes not.
    fn any_vr(&mut self) -> u32 {
        let n = self.table.variables.len() as u32;
        match self.rng.next_u64() % 20 {
            0 => n + (self.rng.next_u64() % 1000) as u32, // unknown
            1 => u32::MAX,
            _ => (self.rng.next_u64() % n as u64) as u32,
        }
    }

    /// A value for a real variable: mostly acceptable, sometimes hostile.
    fn value_for(&mut self, vr: u32) -> f64 {
        if self.rng.next_u64() % 8 == 0 {
            return self.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e308, -1e308, 2e15]);
        }
        let Some(spec) = self.table.variables.get(vr as usize) else { return 1.0 };
        // parameters: values that keep every combination valid
        let choices: &[f64] = match spec.name.as_str() {
            "Lambda_c" | "Lambda" => &[5.0, 10.0],
            "D_c" => &[0.5, 1.0],
            "K_c" => &[5.0, 12.0],
            "T_max" => &[20.0, 30.0],
            "T_min" => &[0.05, 0.1],
            "T_0" => &[0.5, 1.0],
            "mu" => &[0.0, 0.05],
            "F_max" => &[50.0, f64::INFINITY],
            "inertia_floor" => &[0.1, 0.5],
            "step_size_hint" => &[1e-3, 2e-3],
            "Lambda_d" => &[0.0, 3.0, 10.0, -1.0],
            _ => &[],
        };
        if !choices.is_empty() {
            return self.pick(choices);
        }
        10.0 * (self.unit() - 0.5)
    }

    /// Would the library accept setting `vr` to `x` now?
    fn set_real_ok(&self, phase: Phase, vr: u32, x: f64) -> bool {
        let Some(spec) = self.table.variables.get(vr as usize) else { return false };
        let Kind::Real { allow_infinite, .. } = spec.kind else { return false };
        let settable = match (spec.causality, spec.variability) {
            (Causality::Output, _) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, _) => matches!(phase, Instantiated | Initialization),
        };
        let finite = x.is_finite() || (allow_infinite && !x.is_nan());
        let (lo, hi) = spec.bounds().unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        settable && finite && (lo..=hi).contains(&x)
    }

    fn is_real(&self, vr: u32) -> bool {
        self.table.variables.get(vr as usize).is_some_and(|v| v.is_real())
    }

    fn is_int(&self, vr: u32) -> bool {
        self.table.variables.get(vr as usize).is_some_and(|v| !v.is_real())
    }

    fn enum_range(&self, vr: u32) -> Option<(i32, i32)> {
        match &self.table.variables.get(vr as usize)?.kind {
            Kind::Enumeration { type_index, .. } => Some((1, self.table.enums[*type_index].items.len() as i32)),
            Kind::Integer { min, max, .. } => Some((min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX))),
            Kind::Real { .. } => None,
        }
    }

    /// Makes one random call and checks it. Panics (with the call and the
    /// reason) when the library does not do what the reference model says.
    pub fn step(&mut self) {
        let lib = load();
        let i = (self.rng.next_u64() % self.slots.len() as u64) as usize;
        let phase = self.slots[i].clock.phase;
        let c = self.slots[i].handle.0;
        let errors_before = error_count(&self.slots[i].name);
        let op = self.rng.next_u64() % 32;
        let (call, expected, status): (&'static str, bool, fmi2Status) = unsafe {
            match op {
                0 => {
                    let start = self.pick(&[0.0, 0.0, 1.5, f64::NAN]);
                    let stop = self.pick(&[None, Some(50.0), Some(-1.0), Some(f64::NAN)]);
                    let want = phase == Instantiated && start.is_finite() && stop.is_none_or(|s| s.is_finite() && s >= start);
                    let st = lib.fmi2SetupExperiment(c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0));
                    if ok(st) {
                        self.slots[i].clock.time = start;
                        self.slots[i].clock.stop = stop;
                    }
                    ("fmi2SetupExperiment", want, st)
                }
                1 | 2 => {
                    let st = lib.fmi2EnterInitializationMode(c);
                    if ok(st) {
                        self.slots[i].clock.phase = Initialization;
                    }
                    ("fmi2EnterInitializationMode", phase == Instantiated, st)
                }
                3 | 4 => {
                    let st = lib.fmi2ExitInitializationMode(c);
                    if ok(st) {
                        self.slots[i].clock.phase = StepComplete;
                    }
                    ("fmi2ExitInitializationMode", phase == Initialization, st)
                }
                5 => {
                    let st = lib.fmi2Terminate(c);
                    if ok(st) {
                        self.slots[i].clock.phase = Terminated;
                    }
                    ("fmi2Terminate", phase == StepComplete, st)
                }
                6 => {
                    let st = lib.fmi2Reset(c);
                    if ok(st) {
                        self.slots[i].clock = Clock { phase: Instantiated, time: 0.0, stop: None };
                    }
                    ("fmi2Reset", ANY.contains(&phase), st)
                }
                7..=10 => {
                    let n = (self.rng.next_u64() % 4) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| self.any_vr()).collect();
                    let vals: Vec<f64> = vrs.iter().map(|&v| self.value_for(v)).collect();
                    let null = n > 0 && self.rng.next_u64() % 16 == 0;
                    let want = SET.contains(&phase) && !null && vrs.iter().zip(&vals).all(|(&v, &x)| self.set_real_ok(phase, v, x));
                    let st = lib.fmi2SetReal(c, vrs.as_ptr(), n, if null { std::ptr::null() } else { vals.as_ptr() });
                    ("fmi2SetReal", want, st)
                }
                11..=13 => {
                    let n = (self.rng.next_u64() % 4) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| self.any_vr()).collect();
                    let mut out = vec![0.0; n];
                    let null = n > 0 && self.rng.next_u64() % 16 == 0;
                    let want = GET.contains(&phase) && !null && vrs.iter().all(|&v| self.is_real(v));
                    let st = lib.fmi2GetReal(c, vrs.as_ptr(), n, if null { std::ptr::null_mut() } else { out.as_mut_ptr() });
                    if ok(st) {
                        assert!(out.iter().all(|v| !v.is_nan()), "fmi2GetReal returned NaN: {vrs:?} -> {out:?}");
                    }
                    ("fmi2GetReal", want, st)
                }
                14 => {
                    let vr = self.any_vr();
                    let mut out = 0;
                    let want = GET.contains(&phase) && self.is_int(vr);
                    ("fmi2GetInteger", want, lib.fmi2GetInteger(c, &vr, 1, &mut out))
                }
                15 => {
                    let vr = self.any_vr();
                    let x = self.pick(&[0, 1, 3, 4, -7]); // never 2: paper mode overflows by design (tested elsewhere)
                    let spec_ok = self.enum_range(vr).is_some_and(|(lo, hi)| (lo..=hi).contains(&x));
                    let fixed_ok = matches!(phase, Instantiated | Initialization);
                    let want = SET.contains(&phase) && spec_ok && fixed_ok;
                    ("fmi2SetInteger", want, lib.fmi2SetInteger(c, &vr, 1, &x))
                }
                16..=19 => {
                    let clock = self.slots[i].clock;
                    let t = self.pick(&[clock.time, clock.time, clock.time, clock.time + 1.0, f64::NAN]);
                    let h = self.pick(&[1e-3, 1e-3, 1e-3, 0.5, 0.0, -1e-3, f64::NAN, f64::INFINITY, 1e300]);
                    let tol = 1e-9 * clock.time.abs().max(1.0);
                    let within_stop = clock.stop.is_none_or(|s| t + h <= s + 1e-9 * s.abs().max(1.0));
                    let want = phase == StepComplete && h.is_finite() && h > 0.0 && t.is_finite() && (t - clock.time).abs() <= tol && within_stop;
                    let st = lib.fmi2DoStep(c, t, h, 0);
                    if ok(st) {
                        self.slots[i].clock.time = t + h;
                    }
                    ("fmi2DoStep", want, st)
                }
                20 => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let null = self.rng.next_u64() % 8 == 0;
                    let st = lib.fmi2GetFMUstate(c, if null { std::ptr::null_mut() } else { &mut s });
                    if ok(st) {
                        let clock = self.slots[i].clock;
                        self.slots[i].states.push((s, clock));
                    }
                    ("fmi2GetFMUstate", ANY.contains(&phase) && !null, st)
                }
                21 => {
                    // own state, another instance's state of the same model, the plant's, or null
                    let choice = self.rng.next_u64() % 4;
                    let other = (self.rng.next_u64() % self.slots.len() as u64) as usize;
                    let (ptr, clock) = match choice {
                        0 if !self.slots[i].states.is_empty() => {
                            let k = (self.rng.next_u64() % self.slots[i].states.len() as u64) as usize;
                            (self.slots[i].states[k].0, Some(self.slots[i].states[k].1))
                        }
                        1 if !self.slots[other].states.is_empty() => (self.slots[other].states[0].0, Some(self.slots[other].states[0].1)),
                        2 => (self.foreign, None),
                        _ => (std::ptr::null_mut(), None),
                    };
                    let st = lib.fmi2SetFMUstate(c, ptr);
                    if ok(st) {
                        self.slots[i].clock = clock.expect("a valid state");
                    }
                    ("fmi2SetFMUstate", clock.is_some(), st)
                }
                22 => {
                    if let Some((s, _)) = self.slots[i].states.pop() {
                        let mut s = s;
                        let st = lib.fmi2FreeFMUstate(c, &mut s);
                        assert!(s.is_null(), "fmi2FreeFMUstate must null the pointer");
                        ("fmi2FreeFMUstate", true, st)
                    } else {
                        let mut s: fmi2FMUstate = std::ptr::null_mut();
                        ("fmi2FreeFMUstate", true, lib.fmi2FreeFMUstate(c, &mut s))
                    }
                }
                23 => {
                    if let Some(&(s, clock)) = self.slots[i].states.last() {
                        let mut size = 0usize;
                        assert!(ok(lib.fmi2SerializedFMUstateSize(c, s, &mut size)));
                        let mut buf = vec![0u8; size];
                        let short = self.rng.next_u64() % 8 == 0;
                        let st = lib.fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut fmi2Byte, if short { size / 2 } else { size });
                        if ok(st) {
                            self.slots[i].blobs.push((buf, clock));
                        }
                        ("fmi2SerializeFMUstate", !short, st)
                    } else {
                        let mut size = 0usize;
                        ("fmi2SerializedFMUstateSize", false, lib.fmi2SerializedFMUstateSize(c, std::ptr::null_mut(), &mut size))
                    }
                }
                24 => {
                    let other = (self.rng.next_u64() % self.slots.len() as u64) as usize;
                    if let Some((blob, clock)) = self.slots[other].blobs.last().cloned() {
                        // intact, truncated, or with one byte flipped
                        let mut bytes = blob;
                        let damage = self.rng.next_u64() % 3;
                        match damage {
                            1 => bytes.truncate((self.rng.next_u64() % bytes.len() as u64) as usize),
                            2 => {
                                let k = (self.rng.next_u64() % bytes.len() as u64) as usize;
                                bytes[k] ^= 1 << (self.rng.next_u64() % 8);
                            }
                            _ => {}
                        }
                        let mut s: fmi2FMUstate = std::ptr::null_mut();
                        let st = lib.fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s);
                        if ok(st) {
                            self.slots[i].states.push((s, clock));
                        }
                        ("fmi2DeSerializeFMUstate", damage == 0, st)
                    } else {
                        let mut s: fmi2FMUstate = std::ptr::null_mut();
                        let junk = [0u8; 3];
                        ("fmi2DeSerializeFMUstate", false, lib.fmi2DeSerializeFMUstate(c, junk.as_ptr() as *const fmi2Byte, 3, &mut s))
                    }
                }
                25 => {
                    let cats = [c"logStatusError", c"logEvents", c"logStatusWarning", c"logEverything"];
                    let n = (self.rng.next_u64() % 3) as usize;
                    let chosen: Vec<&std::ffi::CStr> = (0..n).map(|_| self.pick(&cats)).collect();
                    let ptrs: Vec<fmi2String> = chosen.iter().map(|s| s.as_ptr()).collect();
                    let null = n > 0 && self.rng.next_u64() % 8 == 0;
                    let want = ANY.contains(&phase) && !null && chosen.iter().all(|s| s.to_bytes() != b"logEverything");
                    let st = lib.fmi2SetDebugLogging(c, 1, n, if null { std::ptr::null() } else { ptrs.as_ptr() });
                    ("fmi2SetDebugLogging", want, st)
                }
                26 => {
                    let kind = self.pick(&[fmi2StatusKind_fmi2DoStepStatus, fmi2StatusKind_fmi2PendingStatus, 17]);
                    let mut s = 0;
                    ("fmi2GetStatus", STATUS.contains(&phase) && kind == fmi2StatusKind_fmi2DoStepStatus, lib.fmi2GetStatus(c, kind, &mut s))
                }
                27 => {
                    let mut r = 0.0;
                    let kind = self.pick(&[fmi2StatusKind_fmi2LastSuccessfulTime, fmi2StatusKind_fmi2DoStepStatus]);
                    let want = STATUS.contains(&phase) && kind == fmi2StatusKind_fmi2LastSuccessfulTime;
                    ("fmi2GetRealStatus", want, lib.fmi2GetRealStatus(c, kind, &mut r))
                }
                28 => {
                    let mut b = 0;
                    let want = STATUS.contains(&phase);
                    ("fmi2GetBooleanStatus", want, lib.fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut b))
                }
                29 => {
                    let which = self.rng.next_u64() % 6;
                    let vr = 0u32;
                    let mut r = 0.0;
                    let order = 1;
                    let st = match which {
                        0 => lib.fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, &r, &mut r),
                        1 => lib.fmi2SetRealInputDerivatives(c, &vr, 1, &order, &r),
                        2 => lib.fmi2GetRealOutputDerivatives(c, &vr, 1, &order, &mut r),
                        3 => lib.fmi2CancelStep(c),
                        4 => {
                            let mut b = 0;
                            lib.fmi2GetBoolean(c, &vr, 1, &mut b)
                        }
                        _ => {
                            let mut i_ = 0;
                            lib.fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut i_)
                        }
                    };
                    ("unsupported", false, st)
                }
                30 => {
                    // every function with a null instance: an error, never a crash
                    let st = match self.rng.next_u64() % 5 {
                        0 => lib.fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0),
                        1 => lib.fmi2SetReal(std::ptr::null_mut(), &0, 1, &0.0),
                        2 => lib.fmi2EnterInitializationMode(std::ptr::null_mut()),
                        3 => lib.fmi2Reset(std::ptr::null_mut()),
                        _ => {
                            lib.fmi2FreeInstance(std::ptr::null_mut());
                            fmi2Status_fmi2Error
                        }
                    };
                    self.record("null instance", phase, false, st, false);
                    return;
                }
                _ => {
                    // free this instance (and its states) and put a new one in its place;
                    // the other instances must not notice
                    let fresh = self.fresh_slot();
                    let slot = std::mem::replace(&mut self.slots[i], fresh);
                    for (mut s, _) in slot.states {
                        assert!(ok(lib.fmi2FreeFMUstate(slot.handle.0, &mut s)));
                    }
                    lib.fmi2FreeInstance(slot.handle.0);
                    self.record("fmi2FreeInstance", phase, true, fmi2Status_fmi2OK, false);
                    return;
                }
            }
        };
        self.record(call, phase, expected, status, true);
        let logged = error_count(&self.slots[i].name) > errors_before;
        if expected {
            assert!(!logged, "{call} in {phase:?} succeeded but logged an error");
        } else {
            assert!(logged, "{call} in {phase:?} returned {status} without logging why");
        }
    }

    fn record(&mut self, call: &'static str, phase: Phase, expected: bool, status: fmi2Status, check: bool) {
        assert_ne!(status, fmi2Status_fmi2Fatal, "{call} in {phase:?} returned fmi2Fatal (an internal error)");
        if check {
            let want = if expected { fmi2Status_fmi2OK } else { fmi2Status_fmi2Error };
            assert_eq!(status, want, "{call} in {phase:?}: expected {want}, got {status} (call {})", self.coverage.calls);
        }
        self.coverage.calls += 1;
        let e = self.coverage.by_call.entry((call, phase)).or_default();
        if ok(status) {
            self.coverage.ok += 1;
            e.0 += 1;
        } else {
            self.coverage.errors += 1;
            e.1 += 1;
        }
    }

    /// The GUID of the model under test.
    pub fn guid(&self) -> CString {
        CString::new(self.guid.clone()).unwrap()
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let lib = load();
        unsafe {
            lib.fmi2FreeFMUstate(self.foreign_owner.0, &mut self.foreign);
            lib.fmi2FreeInstance(self.foreign_owner.0);
        }
        for slot in self.slots.drain(..) {
            for (mut s, _) in slot.states {
                unsafe { lib.fmi2FreeFMUstate(slot.handle.0, &mut s) };
            }
            unsafe { lib.fmi2FreeInstance(slot.handle.0) };
        }
    }
}
