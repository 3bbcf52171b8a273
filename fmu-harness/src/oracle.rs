//! A reference model of an FMI 2.0 co-simulation slave, built from the
//! standard ([`crate::standard`]) and the FMU's own `modelDescription.xml`
//! ([`crate::description`]), and a driver that makes random calls, valid and
//! invalid, and checks each returned status against it, plus that every
//! error reached the logger and no other.
//!
//! What the oracle predicts for each call:
//! - the state: from the table of section 4.2.4; every `fmi2Error` enters
//!   `error`, `fmi2Reset` returns to `instantiated`, `fmi2SetFMUstate` to the
//!   state the FMU state was taken in;
//! - the variables: value reference, base type, causality, variability,
//!   `initial` and `min`/`max`, all from the XML, and which of them the
//!   table's footnotes 1, 3 and 6 let a master set in each state;
//! - the arguments: null pointers, non-finite or out-of-range values,
//!   `fmi2DoStep` away from the FMU's time or past `stopTime` (2.1.6);
//! - the capabilities the XML declares false: those functions are errors.
//!
//! The one thing it cannot predict is a model that fails while computing.
//! Only configurations the driver made risky on purpose (the `paper` tank
//! update, a tiny initial tank, or an absurd input) may fail, and only in the calls that
//! compute (`fmi2ExitInitializationMode`, `fmi2DoStep`, `fmi2GetReal`,
//! `fmi2Terminate`); the oracle then follows the FMU into `error`.

use crate::description::{BaseType, ModelDescription, ScalarVariable};
use crate::standard::{self, State, State::*};
use crate::{error_count, fmu, instantiate, Fmu, Handle};
use fmi_sys::fmi2::*;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

#[derive(Clone, Copy, Debug, PartialEq)]
struct Clock {
    state: State,
    time: f64,
    stop: Option<f64>,
    /// The slot's parameters make a model failure possible (see the module doc).
    may_fail: bool,
}

impl Clock {
    fn fresh() -> Self {
        Clock {
            state: Instantiated,
            time: 0.0,
            stop: None,
            may_fail: false,
        }
    }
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

/// Counts per call and state: what the random sequence covered.
#[derive(Default, Debug)]
pub struct Coverage {
    pub calls: usize,
    pub ok: usize,
    pub errors: usize,
    /// Calls that the model's computation refused (risky configurations).
    pub model_failures: usize,
    pub by_call: BTreeMap<(&'static str, State), (usize, usize)>,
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
    fmu: &'static Fmu,
    slots: Vec<Slot>,
    /// A state of another model (the plant): must be refused.
    foreign: fmi2FMUstate,
    foreign_owner: Handle,
    serial: usize,
    /// This call is a master's ordinary next call with valid arguments (half
    /// of them are, so that every state is reached and lived in; the other
    /// half is any call with any arguments).
    polite: bool,
    pub coverage: Coverage,
}

fn ok(s: fmi2Status) -> bool {
    s == fmi2Status_fmi2OK
}

/// What the driver sets the controller's parameters to: values that keep
/// every combination valid, plus the risky ones that may make the model fail.
fn parameter_choices(name: &str) -> &'static [f64] {
    match name {
        "Lambda_c" | "Lambda" | "Lambda_m" => &[5.0, 10.0],
        "D_c" => &[0.5, 1.0],
        "K_c" => &[5.0, 12.0],
        "T_max" => &[20.0, 30.0],
        "T_min" => &[0.05, 0.1],
        "T_0" => &[0.5, 1.0, 1e-6, 0.0],
        "mu" | "mu_m" => &[0.0, 0.05],
        "F_max" => &[50.0, f64::INFINITY],
        "inertia_floor" => &[0.1, 0.5],
        "step_size_hint" => &[1e-3, 2e-3],
        // Lambda_d = Lambda_c + Lambda_v: 10, 3, 0 and -1 with the start Lambda_c
        "Lambda_v" => &[0.0, -7.0, -10.0, -11.0],
        _ => &[],
    }
}

/// Parameter and input values after which a model failure is not a bug: a
/// tiny initial tank, the paper update, and an absurd input (a reference or
/// state of 2e15 or 1e308, whose storage the tank's bookkeeping cannot
/// resolve: the controller refuses the step, docs/controller.md §14).
fn risky(v: &ScalarVariable, md: &ModelDescription, real: Option<f64>, int: Option<i32>) -> bool {
    match (real, int) {
        (Some(x), _) => v.name == "T_0" && x < 1e-3 || v.causality == "input" && x.abs() > 1e12,
        // the paper update, through its enumeration or the Integer twin
        // `tank_update_code` (same codes)
        (_, Some(k)) => {
            let choice = v
                .name
                .strip_suffix("_code")
                .and_then(|base| md.by_name(base))
                .unwrap_or(v);
            md.items(choice)
                .iter()
                .any(|i| i.value == k && i.name == "paper")
        }
        _ => false,
    }
}

impl Driver {
    pub const MODEL: &'static str = "TankImpedanceController";

    pub fn new(seed: u64, slots: usize) -> Self {
        Self::from_source(Source::Seeded(ChaCha8Rng::seed_from_u64(seed)), slots)
    }

    pub fn from_source(source: Source, slots: usize) -> Self {
        let fmu = fmu(Self::MODEL);
        // a state of the plant, to offer to the controller
        let plant = crate::ready("ImpedancePlant", "foreign-plant");
        let mut foreign: fmi2FMUstate = std::ptr::null_mut();
        assert!(ok(unsafe {
            plant.lib().fmi2GetFMUstate(plant.c, &mut foreign)
        }));
        let mut d = Driver {
            rng: source,
            fmu,
            slots: Vec::new(),
            foreign,
            foreign_owner: plant,
            serial: 0,
            polite: false,
            coverage: Coverage::default(),
        };
        for _ in 0..slots {
            let s = d.fresh_slot();
            d.slots.push(s);
        }
        d
    }

    fn md(&self) -> &'static ModelDescription {
        &self.fmu.md
    }

    fn fresh_slot(&mut self) -> Slot {
        self.serial += 1;
        // names with '%' and format directives: must reach the logger as data
        let name = format!("hostile-{}-%s%d%n", self.serial);
        Slot {
            handle: instantiate(Self::MODEL, &name, true),
            name,
            clock: Clock::fresh(),
            states: Vec::new(),
            blobs: Vec::new(),
        }
    }

    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[(self.rng.next_u64() % xs.len() as u64) as usize]
    }

    fn one_in(&mut self, n: u64) -> bool {
        self.rng.next_u64().is_multiple_of(n)
    }

    fn unit(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A value reference: usually one the XML declares, sometimes not.
    fn any_vr(&mut self) -> u32 {
        let vars = self.md().variables();
        if self.polite {
            return vars[(self.rng.next_u64() % vars.len() as u64) as usize].value_reference;
        }
        let top = vars.iter().map(|v| v.value_reference).max().unwrap_or(0);
        match self.rng.next_u64() % 20 {
            0 => top + 1 + (self.rng.next_u64() % 1000) as u32, // unknown
            1 => u32::MAX,
            _ => vars[(self.rng.next_u64() % vars.len() as u64) as usize].value_reference,
        }
    }

    /// A variable of base type `ty` that may be set in `state` (or read, if
    /// `!set`), for a polite call; any value reference if there is none.
    fn polite_vr(&mut self, ty: BaseType, state: State, set: bool) -> u32 {
        let candidates: Vec<u32> = self
            .md()
            .variables()
            .iter()
            .filter(|v| v.base_type() == ty && (!set || Self::settable(v, state)))
            .map(|v| v.value_reference)
            .collect();
        if candidates.is_empty() {
            return self.any_vr();
        }
        self.pick(&candidates)
    }

    /// A value for a Real: mostly acceptable, sometimes hostile.
    fn value_for(&mut self, vr: u32) -> f64 {
        if !self.polite && self.one_in(8) {
            return self.pick(&[
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                1e308,
                -1e308,
                2e15,
            ]);
        }
        let Some(v) = self.md().by_vr(vr, BaseType::Real) else {
            return 1.0;
        };
        let choices = parameter_choices(&v.name);
        if !choices.is_empty() {
            return self.pick(choices);
        }
        10.0 * (self.unit() - 0.5)
    }

    /// Footnotes 1, 3 and 6 of the table (and the inputs extension): may a
    /// master set `v` in `state`?
    fn settable(v: &ScalarVariable, state: State) -> bool {
        let not_constant = v.variability != "constant";
        let input = v.causality == "input";
        match state {
            Instantiated => {
                not_constant && matches!(v.initial(), Some("exact" | "approx")) || input
            }
            InitializationMode => not_constant && v.initial() == Some("exact") || input,
            StepComplete => input || v.causality == "parameter" && v.variability == "tunable",
            _ => false,
        }
    }

    /// Within the declared `[min, max]` (absent bounds are infinite; NaN is in no range).
    fn in_range(v: &ScalarVariable, x: f64) -> bool {
        let r = v.real.as_ref().expect("a Real");
        let (lo, hi) = (
            r.min.unwrap_or(f64::NEG_INFINITY),
            r.max.unwrap_or(f64::INFINITY),
        );
        !x.is_nan() && lo <= x && x <= hi
    }

    fn int_ok(&self, v: &ScalarVariable, x: i32) -> bool {
        if let Some(e) = &v.enumeration {
            let in_items = self.md().items(v).iter().any(|i| i.value == x);
            in_items && e.min.is_none_or(|m| x >= m) && e.max.is_none_or(|m| x <= m)
        } else {
            let i = v.integer.as_ref().expect("an Integer");
            i.min.is_none_or(|m| x >= m) && i.max.is_none_or(|m| x <= m)
        }
    }

    /// Makes one random call and checks it. Panics (with the call and the
    /// reason) when the FMU does not do what the reference model says.
    pub fn step(&mut self) {
        let i = (self.rng.next_u64() % self.slots.len() as u64) as usize;
        let clock = self.slots[i].clock;
        let state = clock.state;
        let c = self.slots[i].handle.c;
        let lib = &self.fmu.lib;
        let errors_before = error_count(&self.slots[i].name);
        let mut op = self.rng.next_u64() % 32;
        self.polite = self.one_in(2);
        if self.polite {
            // what a master does next in this state (the op numbers below)
            let natural: &[u64] = match state {
                Instantiated => &[0, 1, 7, 15, 15],
                InitializationMode => &[3, 3, 7, 11, 15],
                StepComplete => &[16, 16, 16, 16, 7, 7, 11, 11, 20, 23, 27, 5],
                Terminated => &[6, 11, 20],
                _ => &[6, 21], // error: reset, or restore a state
            };
            op = self.pick(natural);
        }
        let polite = self.polite;
        // the state the call leads to if it succeeds, and whether the model may fail in it
        let mut on_success = state;
        let mut computes = false;
        let md = self.md();
        let (call, expected, status): (&'static str, bool, fmi2Status) = unsafe {
            match op {
                0 => {
                    let (start, stop) = if polite {
                        (0.0, self.pick(&[None, None, Some(50.0)]))
                    } else {
                        (
                            self.pick(&[0.0, 0.0, 1.5, f64::NAN]),
                            self.pick(&[None, Some(50.0), Some(-1.0), Some(f64::NAN)]),
                        )
                    };
                    let want = standard::allowed("fmi2SetupExperiment", state)
                        && start.is_finite()
                        && stop.is_none_or(|s| s.is_finite() && s >= start);
                    let st = lib.fmi2SetupExperiment(
                        c,
                        0,
                        0.0,
                        start,
                        stop.is_some() as i32,
                        stop.unwrap_or(0.0),
                    );
                    if ok(st) {
                        self.slots[i].clock.time = start;
                        self.slots[i].clock.stop = stop;
                    }
                    ("fmi2SetupExperiment", want, st)
                }
                1 | 2 => {
                    on_success = InitializationMode;
                    (
                        "fmi2EnterInitializationMode",
                        standard::allowed("fmi2EnterInitializationMode", state),
                        lib.fmi2EnterInitializationMode(c),
                    )
                }
                3 | 4 => {
                    on_success = StepComplete;
                    computes = true;
                    (
                        "fmi2ExitInitializationMode",
                        standard::allowed("fmi2ExitInitializationMode", state),
                        lib.fmi2ExitInitializationMode(c),
                    )
                }
                5 => {
                    on_success = Terminated;
                    computes = true;
                    (
                        "fmi2Terminate",
                        standard::allowed("fmi2Terminate", state),
                        lib.fmi2Terminate(c),
                    )
                }
                6 => {
                    let st = lib.fmi2Reset(c);
                    if ok(st) {
                        self.slots[i].clock = Clock::fresh();
                    }
                    on_success = Instantiated;
                    ("fmi2Reset", standard::allowed("fmi2Reset", state), st)
                }
                7..=10 => {
                    let n = (self.rng.next_u64() % 4) as usize;
                    let vrs: Vec<u32> = (0..n)
                        .map(|_| {
                            if polite {
                                self.polite_vr(BaseType::Real, state, true)
                            } else {
                                self.any_vr()
                            }
                        })
                        .collect();
                    let vals: Vec<f64> = vrs.iter().map(|&v| self.value_for(v)).collect();
                    let null = !polite && n > 0 && self.one_in(16);
                    let vars: Vec<Option<&ScalarVariable>> =
                        vrs.iter().map(|&v| md.by_vr(v, BaseType::Real)).collect();
                    let want = standard::allowed("fmi2SetReal", state)
                        && !null
                        && vars.iter().zip(&vals).all(|(v, &x)| {
                            v.is_some_and(|v| Self::settable(v, state) && Self::in_range(v, x))
                        });
                    let st = lib.fmi2SetReal(
                        c,
                        vrs.as_ptr(),
                        n,
                        if null {
                            std::ptr::null()
                        } else {
                            vals.as_ptr()
                        },
                    );
                    if ok(st)
                        && vars
                            .iter()
                            .zip(&vals)
                            .any(|(v, &x)| v.is_some_and(|v| risky(v, md, Some(x), None)))
                    {
                        self.slots[i].clock.may_fail = true;
                    }
                    ("fmi2SetReal", want, st)
                }
                11..=13 => {
                    let n = (self.rng.next_u64() % 4) as usize;
                    let vrs: Vec<u32> = (0..n)
                        .map(|_| {
                            if polite {
                                self.polite_vr(BaseType::Real, state, false)
                            } else {
                                self.any_vr()
                            }
                        })
                        .collect();
                    let mut out = vec![0.0; n];
                    let null = !polite && n > 0 && self.one_in(16);
                    let want = standard::allowed("fmi2GetReal", state)
                        && !null
                        && vrs.iter().all(|&v| md.by_vr(v, BaseType::Real).is_some());
                    computes = true;
                    let st = lib.fmi2GetReal(
                        c,
                        vrs.as_ptr(),
                        n,
                        if null {
                            std::ptr::null_mut()
                        } else {
                            out.as_mut_ptr()
                        },
                    );
                    if ok(st) {
                        assert!(
                            out.iter().all(|v| !v.is_nan()),
                            "fmi2GetReal returned NaN: {vrs:?} -> {out:?}"
                        );
                    }
                    ("fmi2GetReal", want, st)
                }
                14 => {
                    let vr = self.any_vr();
                    let mut out = 0;
                    let want = standard::allowed("fmi2GetInteger", state)
                        && md.by_vr(vr, BaseType::Integer).is_some();
                    (
                        "fmi2GetInteger",
                        want,
                        lib.fmi2GetInteger(c, &vr, 1, &mut out),
                    )
                }
                15 => {
                    let vr = if polite {
                        self.polite_vr(BaseType::Integer, state, true)
                    } else {
                        self.any_vr()
                    };
                    let var = md.by_vr(vr, BaseType::Integer);
                    let x = match var {
                        Some(v) if polite && v.enumeration.is_some() => {
                            let values: Vec<i32> = md.items(v).iter().map(|i| i.value).collect();
                            self.pick(&values)
                        }
                        // within the declared range (every code of a choice's twin)
                        Some(v) if polite => {
                            let int = v.integer.as_ref();
                            let min = int.and_then(|i| i.min).unwrap_or(0);
                            let span = int.and_then(|i| i.max).map_or(2, |max| max - min + 1);
                            min + (self.rng.next_u64() % span as u64) as i32
                        }
                        _ => self.pick(&[0, 1, 2, 3, 4, -7]),
                    };
                    let want = standard::allowed("fmi2SetInteger", state)
                        && var.is_some_and(|v| Self::settable(v, state) && self.int_ok(v, x));
                    let st = lib.fmi2SetInteger(c, &vr, 1, &x);
                    if ok(st) && var.is_some_and(|v| risky(v, md, None, Some(x))) {
                        self.slots[i].clock.may_fail = true;
                    }
                    ("fmi2SetInteger", want, st)
                }
                16..=19 => {
                    let (t, h) = if polite {
                        (clock.time, self.pick(&[1e-3, 1e-3, 1e-3, 2e-3]))
                    } else {
                        let t = self.pick(&[
                            clock.time,
                            clock.time,
                            clock.time,
                            clock.time + 1.0,
                            f64::NAN,
                        ]);
                        let h = self.pick(&[
                            1e-3,
                            1e-3,
                            1e-3,
                            0.5,
                            0.0,
                            -1e-3,
                            f64::NAN,
                            f64::INFINITY,
                            1e300,
                        ]);
                        (t, h)
                    };
                    let tol = 1e-9 * clock.time.abs().max(1.0);
                    let within_stop = clock
                        .stop
                        .is_none_or(|s| t + h <= s + 1e-9 * s.abs().max(1.0));
                    let want = standard::allowed("fmi2DoStep", state)
                        && h.is_finite()
                        && h > 0.0
                        && t.is_finite()
                        && (t - clock.time).abs() <= tol
                        && within_stop;
                    computes = true;
                    let st = lib.fmi2DoStep(c, t, h, 0);
                    if ok(st) {
                        self.slots[i].clock.time = t + h;
                    }
                    ("fmi2DoStep", want, st)
                }
                20 => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let null = self.one_in(8);
                    let st =
                        lib.fmi2GetFMUstate(c, if null { std::ptr::null_mut() } else { &mut s });
                    if ok(st) {
                        self.slots[i].states.push((s, clock));
                    }
                    (
                        "fmi2GetFMUstate",
                        standard::allowed("fmi2GetFMUstate", state) && !null,
                        st,
                    )
                }
                21 => {
                    // own state, another instance's state of the same model, the plant's, or null
                    let choice = self.rng.next_u64() % 4;
                    let other = (self.rng.next_u64() % self.slots.len() as u64) as usize;
                    let (ptr, saved) = match choice {
                        0 if !self.slots[i].states.is_empty() => {
                            let k =
                                (self.rng.next_u64() % self.slots[i].states.len() as u64) as usize;
                            (self.slots[i].states[k].0, Some(self.slots[i].states[k].1))
                        }
                        1 if !self.slots[other].states.is_empty() => (
                            self.slots[other].states[0].0,
                            Some(self.slots[other].states[0].1),
                        ),
                        2 => (self.foreign, None),
                        _ => (std::ptr::null_mut(), None),
                    };
                    let st = lib.fmi2SetFMUstate(c, ptr);
                    if let Some(saved) = saved {
                        on_success = saved.state;
                        if ok(st) {
                            self.slots[i].clock = saved;
                        }
                    }
                    (
                        "fmi2SetFMUstate",
                        standard::allowed("fmi2SetFMUstate", state) && saved.is_some(),
                        st,
                    )
                }
                22 => {
                    let allowed = standard::allowed("fmi2FreeFMUstate", state);
                    if let Some((s, _)) = self.slots[i].states.last().copied() {
                        let mut s = s;
                        let st = lib.fmi2FreeFMUstate(c, &mut s);
                        if ok(st) {
                            assert!(s.is_null(), "fmi2FreeFMUstate must null the pointer");
                            self.slots[i].states.pop();
                        }
                        ("fmi2FreeFMUstate", allowed, st)
                    } else {
                        let mut s: fmi2FMUstate = std::ptr::null_mut();
                        ("fmi2FreeFMUstate", allowed, lib.fmi2FreeFMUstate(c, &mut s))
                    }
                }
                23 => {
                    if let Some(&(s, saved)) = self.slots[i].states.last() {
                        let mut size = 0usize;
                        let allowed = standard::allowed("fmi2SerializeFMUstate", state);
                        let size_st = lib.fmi2SerializedFMUstateSize(c, s, &mut size);
                        if !allowed {
                            ("fmi2SerializedFMUstateSize", false, size_st)
                        } else {
                            assert!(ok(size_st), "fmi2SerializedFMUstateSize of a valid state in {state:?}: {size_st}");
                            let mut buf = vec![0u8; size];
                            let short = self.one_in(8);
                            let st = lib.fmi2SerializeFMUstate(
                                c,
                                s,
                                buf.as_mut_ptr() as *mut fmi2Byte,
                                if short { size / 2 } else { size },
                            );
                            if ok(st) {
                                self.slots[i].blobs.push((buf, saved));
                            }
                            ("fmi2SerializeFMUstate", !short, st)
                        }
                    } else {
                        let mut size = 0usize;
                        (
                            "fmi2SerializedFMUstateSize",
                            false,
                            lib.fmi2SerializedFMUstateSize(c, std::ptr::null_mut(), &mut size),
                        )
                    }
                }
                24 => {
                    let other = (self.rng.next_u64() % self.slots.len() as u64) as usize;
                    let allowed = standard::allowed("fmi2DeSerializeFMUstate", state);
                    if let Some((blob, saved)) = self.slots[other].blobs.last().cloned() {
                        // intact, truncated, or with one bit flipped
                        let mut bytes = blob;
                        let damage = self.rng.next_u64() % 3;
                        match damage {
                            1 => {
                                bytes.truncate((self.rng.next_u64() % bytes.len() as u64) as usize)
                            }
                            2 => {
                                let k = (self.rng.next_u64() % bytes.len() as u64) as usize;
                                bytes[k] ^= 1 << (self.rng.next_u64() % 8);
                            }
                            _ => {}
                        }
                        let mut s: fmi2FMUstate = std::ptr::null_mut();
                        let st = lib.fmi2DeSerializeFMUstate(
                            c,
                            bytes.as_ptr() as *const fmi2Byte,
                            bytes.len(),
                            &mut s,
                        );
                        if ok(st) {
                            self.slots[i].states.push((s, saved));
                        }
                        ("fmi2DeSerializeFMUstate", allowed && damage == 0, st)
                    } else {
                        let mut s: fmi2FMUstate = std::ptr::null_mut();
                        let junk = [0u8; 3];
                        (
                            "fmi2DeSerializeFMUstate",
                            false,
                            lib.fmi2DeSerializeFMUstate(
                                c,
                                junk.as_ptr() as *const fmi2Byte,
                                3,
                                &mut s,
                            ),
                        )
                    }
                }
                25 => {
                    // the XML's categories, and one it does not declare
                    let mut cats: Vec<std::ffi::CString> = md
                        .log_categories
                        .categories
                        .iter()
                        .map(|k| std::ffi::CString::new(k.name.clone()).unwrap())
                        .collect();
                    cats.push(c"logEverything".into());
                    let n = (self.rng.next_u64() % 3) as usize;
                    let chosen: Vec<usize> = (0..n)
                        .map(|_| (self.rng.next_u64() % cats.len() as u64) as usize)
                        .collect();
                    let ptrs: Vec<fmi2String> = chosen.iter().map(|&k| cats[k].as_ptr()).collect();
                    let null = n > 0 && self.one_in(8);
                    let declared = chosen.iter().all(|&k| k + 1 < cats.len());
                    let want = standard::allowed("fmi2SetDebugLogging", state) && !null && declared;
                    let st = lib.fmi2SetDebugLogging(
                        c,
                        1,
                        n,
                        if null {
                            std::ptr::null()
                        } else {
                            ptrs.as_ptr()
                        },
                    );
                    ("fmi2SetDebugLogging", want, st)
                }
                26 => {
                    // fmi2DoStepStatus is answerable by any slave; fmi2PendingStatus only
                    // by an asynchronous one, which the XML says this is not
                    let kind = self.pick(&[
                        fmi2StatusKind_fmi2DoStepStatus,
                        fmi2StatusKind_fmi2PendingStatus,
                        17,
                    ]);
                    let mut s = 0;
                    let want = standard::allowed("fmi2GetStatus", state)
                        && (kind == fmi2StatusKind_fmi2DoStepStatus
                            || kind == fmi2StatusKind_fmi2PendingStatus
                                && md.co_simulation.can_run_asynchronuously);
                    ("fmi2GetStatus", want, lib.fmi2GetStatus(c, kind, &mut s))
                }
                27 => {
                    let mut r = 0.0;
                    let kind = self.pick(&[
                        fmi2StatusKind_fmi2LastSuccessfulTime,
                        fmi2StatusKind_fmi2DoStepStatus,
                    ]);
                    let want = standard::allowed("fmi2GetRealStatus", state)
                        && kind == fmi2StatusKind_fmi2LastSuccessfulTime;
                    let st = lib.fmi2GetRealStatus(c, kind, &mut r);
                    if ok(st) {
                        assert_eq!(r, clock.time, "fmi2LastSuccessfulTime");
                    }
                    ("fmi2GetRealStatus", want, st)
                }
                28 => {
                    let mut b = 0;
                    let want = standard::allowed("fmi2GetBooleanStatus", state);
                    (
                        "fmi2GetBooleanStatus",
                        want,
                        lib.fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut b),
                    )
                }
                29 => {
                    // capabilities the XML declares absent: calling them is an error
                    let cs = &md.co_simulation;
                    let which = self.rng.next_u64() % 6;
                    let vr = 0u32;
                    let mut r = 0.0;
                    let order = 1;
                    let (name, supported, st) = match which {
                        0 => (
                            "fmi2GetDirectionalDerivative",
                            cs.provides_directional_derivative,
                            lib.fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, &r, &mut r),
                        ),
                        1 => (
                            "fmi2SetRealInputDerivatives",
                            cs.can_interpolate_inputs,
                            lib.fmi2SetRealInputDerivatives(c, &vr, 1, &order, &r),
                        ),
                        2 => (
                            "fmi2GetRealOutputDerivatives",
                            cs.max_output_derivative_order > 0,
                            lib.fmi2GetRealOutputDerivatives(c, &vr, 1, &order, &mut r),
                        ),
                        3 => (
                            "fmi2CancelStep",
                            cs.can_run_asynchronuously,
                            lib.fmi2CancelStep(c),
                        ),
                        4 => {
                            // no Boolean variable has value reference 0 (or any)
                            let mut b = 0;
                            (
                                "fmi2GetBoolean",
                                md.by_vr(vr, BaseType::Boolean).is_some(),
                                lib.fmi2GetBoolean(c, &vr, 1, &mut b),
                            )
                        }
                        _ => {
                            let mut k = 0;
                            (
                                "fmi2GetIntegerStatus",
                                false,
                                lib.fmi2GetIntegerStatus(
                                    c,
                                    fmi2StatusKind_fmi2LastSuccessfulTime,
                                    &mut k,
                                ),
                            )
                        }
                    };
                    assert!(
                        !supported,
                        "{name}: the oracle assumes the capability is absent"
                    );
                    (name, false, st)
                }
                30 => {
                    // a null instance: an error, never a crash (there is no instance to change)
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
                    self.record("null instance", state, false, st);
                    return;
                }
                _ => {
                    // free this instance (and its states) and put a new one in its place;
                    // the other instances must not notice
                    assert!(
                        standard::allowed("fmi2FreeInstance", state),
                        "the oracle never reaches a state without fmi2FreeInstance"
                    );
                    let fresh = self.fresh_slot();
                    let slot = std::mem::replace(&mut self.slots[i], fresh);
                    for (mut s, _) in slot.states {
                        // freeing states is allowed in every state the driver reaches
                        assert!(ok(lib.fmi2FreeFMUstate(slot.handle.c, &mut s)));
                    }
                    lib.fmi2FreeInstance(slot.handle.c);
                    self.record("fmi2FreeInstance", state, true, fmi2Status_fmi2OK);
                    return;
                }
            }
        };
        let logged = error_count(&self.slots[i].name) > errors_before;
        let model_failure =
            expected && computes && clock.may_fail && status == fmi2Status_fmi2Error;
        if model_failure {
            assert!(
                logged,
                "{call} in {state:?}: the model failed without logging why"
            );
            self.coverage.model_failures += 1;
            self.record(call, state, false, status);
        } else {
            self.record(call, state, expected, status);
            if expected {
                assert!(!logged, "{call} in {state:?} succeeded but logged an error");
            } else {
                assert!(
                    logged,
                    "{call} in {state:?} returned {status} without logging why"
                );
            }
        }
        // the state after the call, as section 2.1.3 says
        let after = standard::next_state(state, status, on_success);
        self.slots[i].clock.state = after;
    }

    fn record(&mut self, call: &'static str, state: State, expected: bool, status: fmi2Status) {
        assert_ne!(
            status, fmi2Status_fmi2Fatal,
            "{call} in {state:?} returned fmi2Fatal (an internal error)"
        );
        let want = if expected {
            fmi2Status_fmi2OK
        } else {
            fmi2Status_fmi2Error
        };
        assert_eq!(
            status, want,
            "{call} in {state:?}: expected {want}, got {status} (call {})",
            self.coverage.calls
        );
        self.coverage.calls += 1;
        let e = self.coverage.by_call.entry((call, state)).or_default();
        if ok(status) {
            self.coverage.ok += 1;
            e.0 += 1;
        } else {
            self.coverage.errors += 1;
            e.1 += 1;
        }
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let plant = self.foreign_owner;
        unsafe {
            plant.lib().fmi2FreeFMUstate(plant.c, &mut self.foreign);
            plant.lib().fmi2FreeInstance(plant.c);
        }
        for slot in self.slots.drain(..) {
            for (mut s, _) in slot.states {
                unsafe { slot.handle.lib().fmi2FreeFMUstate(slot.handle.c, &mut s) };
            }
            unsafe { slot.handle.lib().fmi2FreeInstance(slot.handle.c) };
        }
    }
}
