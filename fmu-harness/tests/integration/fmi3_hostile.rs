//! The FMI 3.0 ABI under hostile calls: seeded random calls in every state,
//! with good and bad arguments, each checked against a reference model of the
//! FMI 3.0 co-simulation state machine written here from the standard
//! (section 4.2, with no event mode, configuration mode or clocks, as the
//! XML declares); FMU-state round trips that must continue bit for bit; every
//! error logged; all thirteen FMUs at once, one thread each.

use fmi_sys::fmi3::*;
use fmu_harness::fmi3::{all_ids, fmu3, Fmu3, Instance3, Type, Var};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    Error,
}

/// The instance under test and what the reference model says it is in.
struct Subject {
    fmu: &'static Fmu3,
    i: Instance3,
    state: State,
    time: f64,
    rng: ChaCha8Rng,
    calls: usize,
    name: String,
    /// This call is one the standard allows now, with good arguments.
    polite: bool,
    /// The model's inputs must be a real arm's (a positive definite `M`, a
    /// rotation matrix): it may refuse arbitrary values when it computes.
    constrained: bool,
    /// Arbitrary values were set on an input since the last reset.
    arbitrary_inputs: bool,
}

/// Models whose inputs have to describe a real arm and pose, so that a step
/// on arbitrary input values is refused (fmi3Error, with a message naming
/// the input) rather than computed.
const CONSTRAINED_INPUTS: &[&str] = &["TankImpedancePose"];

fn by(fmu: &Fmu3, causality: &str, ty: Type) -> Vec<Var> {
    fmu.vars
        .iter()
        .filter(|v| v.causality == causality && v.ty == ty)
        .cloned()
        .collect()
}

impl Subject {
    fn new(id: &str, seed: u64) -> Self {
        let fmu = fmu3(id);
        let name = format!("hostile3-{id}-{seed}");
        let constrained = CONSTRAINED_INPUTS.contains(&id);
        Self {
            constrained,
            arbitrary_inputs: false,
            fmu,
            i: Instance3::new(fmu, &name),
            state: State::Instantiated,
            time: 0.0,
            rng: ChaCha8Rng::seed_from_u64(seed),
            calls: 0,
            name,
            polite: false,
        }
    }

    fn pick<'a, T>(&mut self, xs: &'a [T]) -> Option<&'a T> {
        if xs.is_empty() {
            None
        } else {
            Some(&xs[self.rng.next_u64() as usize % xs.len()])
        }
    }

    fn coin(&mut self, p: f64) -> bool {
        (self.rng.next_u64() as f64 / u64::MAX as f64) < p
    }

    /// A bad argument, `p` of the time, never in a polite call.
    fn bad(&mut self, p: f64) -> bool {
        !self.polite && self.coin(p)
    }

    /// Half the calls are any call with any arguments; the other half are
    /// calls the current state allows, with good arguments, so that every
    /// state is reached and lived in.
    fn choose(&mut self) -> u64 {
        use State::*;
        self.polite = self.coin(0.5);
        if !self.polite {
            return self.rng.next_u64() % 16;
        }
        let allowed: &[u64] = match self.state {
            Instantiated => &[0, 9, 11, 12, 14],
            Initialization => &[1, 7, 9, 11, 12],
            Step => &[2, 3, 4, 5, 7, 9, 14],
            Terminated => &[6, 7, 14],
            Error => &[6, 7, 14],
        };
        *self.pick(allowed).unwrap()
    }

    /// Checks one call's status against the reference: `next` is the state the
    /// standard leads to when the call is allowed with these arguments, `None`
    /// when it is not (then fmi3Error, a logged message, and the error state).
    fn expect(&mut self, what: &str, status: fmi3Status, next: Option<State>) {
        self.calls += 1;
        let before = self.i.errors_logged();
        match next {
            Some(s) => {
                assert_eq!(
                    status,
                    OK,
                    "{}: {what} in {:?} should succeed: {}",
                    self.name,
                    self.state,
                    self.i.last_message()
                );
                self.state = s;
            }
            None => {
                assert_eq!(
                    status, ERROR,
                    "{}: {what} in {:?} should be refused",
                    self.name, self.state
                );
                assert!(
                    before > 0 || self.i.errors_logged() > 0,
                    "{what}: no message"
                );
                self.state = State::Error;
            }
        }
    }

    /// As [`Self::expect`], but a constrained model may refuse to compute
    /// on the arbitrary inputs it was given (cleanly: a logged message).
    fn expect_computed(&mut self, what: &str, status: fmi3Status, next: Option<State>) {
        if next.is_some() && status == ERROR && self.constrained && self.arbitrary_inputs {
            return self.expect(what, status, None);
        }
        self.expect(what, status, next)
    }

    fn outputs(&self) -> Vec<Var> {
        by(self.fmu, "output", Type::Float64)
    }

    /// Every output's values (and time), read in one call.
    fn read_outputs(&self) -> (fmi3Status, Vec<f64>) {
        let outs = self.outputs();
        let mut vrs: Vec<u32> = vec![0]; // time
        vrs.extend(outs.iter().map(|v| v.vr));
        let n = 1 + outs.iter().map(|v| v.len.max(1)).sum::<usize>();
        let mut values = vec![f64::NAN; n];
        let s = unsafe {
            self.fmu
                .lib
                .fmi3GetFloat64(self.i.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), n)
        };
        (s, values)
    }

    fn step(&mut self, t: f64, h: f64) -> fmi3Status {
        let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
        unsafe {
            self.fmu.lib.fmi3DoStep(
                self.i.c, t, h, false, &mut e, &mut term, &mut early, &mut last,
            )
        }
    }

    fn set_floats(&self, v: &Var, values: &[f64]) -> fmi3Status {
        unsafe {
            self.fmu
                .lib
                .fmi3SetFloat64(self.i.c, &v.vr, 1, values.as_ptr(), values.len())
        }
    }

    fn one(&mut self) {
        use State::*;
        let s = self.state;
        let lib = &self.fmu.lib;
        let c = self.i.c;
        match self.choose() {
            0 => {
                let start = if self.bad(0.1) { f64::NAN } else { 0.0 };
                let st =
                    unsafe { lib.fmi3EnterInitializationMode(c, false, 0.0, start, false, 0.0) };
                let ok = s == Instantiated && start.is_finite();
                self.expect("EnterInitializationMode", st, ok.then_some(Initialization));
                if ok {
                    self.time = start;
                }
            }
            1 => {
                let st = unsafe { lib.fmi3ExitInitializationMode(c) };
                self.expect_computed(
                    "ExitInitializationMode",
                    st,
                    (s == Initialization).then_some(Step),
                );
            }
            2..=4 => {
                let (t, h) = match if self.polite {
                    7
                } else {
                    self.rng.next_u64() % 8
                } {
                    0 => (self.time + 1.0, 1e-3),
                    1 => (self.time, 0.0),
                    2 => (self.time, f64::NAN),
                    _ => (self.time, 1e-3),
                };
                let st = self.step(t, h);
                let ok = s == Step && t == self.time && h > 0.0;
                self.expect_computed("DoStep", st, ok.then_some(Step));
                if ok {
                    self.time += h;
                }
            }
            5 => {
                let st = unsafe { lib.fmi3Terminate(c) };
                self.expect("Terminate", st, (s == Step).then_some(Terminated));
            }
            6 => {
                // out of the error state often enough that every state is lived in
                if self.polite || self.coin(0.3) {
                    let st = unsafe { lib.fmi3Reset(c) };
                    self.expect("Reset", st, Some(Instantiated));
                    self.time = 0.0;
                    self.arbitrary_inputs = false;
                }
            }
            7 | 8 => {
                let bad = self.bad(0.1);
                let (st, _) = if bad {
                    // one value too few
                    let outs = self.outputs();
                    let n: usize = outs.iter().map(|v| v.len.max(1)).sum();
                    let vrs: Vec<u32> = outs.iter().map(|v| v.vr).collect();
                    let mut values = vec![0.0; n];
                    let st = unsafe {
                        lib.fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), n - 1)
                    };
                    (st, values)
                } else {
                    self.read_outputs()
                };
                let ok = matches!(s, Initialization | Step | Terminated | Error) && !bad;
                self.expect_computed("GetFloat64", st, ok.then_some(s));
            }
            9 | 10 => {
                let inputs = by(self.fmu, "input", Type::Float64);
                let Some(v) = self.pick(&inputs).cloned() else {
                    return;
                };
                let n = v.len.max(1);
                let mut values: Vec<f64> = (0..n)
                    .map(|_| (self.rng.next_u64() as f64 / u64::MAX as f64) * 0.2 - 0.1)
                    .collect();
                let bad = match if self.polite {
                    9
                } else {
                    self.rng.next_u64() % 10
                } {
                    0 => {
                        values[0] = f64::NAN;
                        true
                    }
                    1 => {
                        values[n - 1] = v.max.unwrap_or(1e15) * 10.0;
                        true
                    }
                    _ => false,
                };
                let st = self.set_floats(&v, &values);
                let ok = matches!(s, Instantiated | Initialization | Step) && !bad;
                self.expect("SetFloat64 input", st, ok.then_some(s));
                self.arbitrary_inputs |= ok;
            }
            11 => {
                // a fixed parameter: its start values are valid before initialization ends
                let params = by(self.fmu, "parameter", Type::Float64);
                let Some(v) = self.pick(&params).cloned() else {
                    return;
                };
                let bad = self.bad(0.3);
                let mut values = v.start.clone();
                if bad {
                    values[0] = f64::NAN;
                }
                let st = self.set_floats(&v, &values);
                let ok = matches!(s, Instantiated | Initialization) && !bad;
                self.expect("SetFloat64 parameter", st, ok.then_some(s));
            }
            12 => {
                let enums = by(self.fmu, "parameter", Type::Enumeration);
                let Some(v) = self.pick(&enums).cloned() else {
                    return;
                };
                let bad = self.bad(0.3);
                let code: i64 = if bad { 0 } else { v.start[0] as i64 };
                let st = unsafe { lib.fmi3SetInt64(c, &v.vr, 1, &code, 1) };
                let ok = matches!(s, Instantiated | Initialization) && !bad;
                self.expect("SetInt64 enumeration", st, ok.then_some(s));
            }
            13 => {
                // never allowed: outputs, time, and what the XML declares false
                let st = match self.rng.next_u64() % 6 {
                    0 => {
                        let outs = self.outputs();
                        let v = self.pick(&outs).unwrap().clone();
                        self.set_floats(&v, &vec![0.0; v.len.max(1)])
                    }
                    1 => unsafe { lib.fmi3SetFloat64(c, &0, 1, &1.0, 1) },
                    2 => unsafe { lib.fmi3EnterEventMode(c) },
                    3 => unsafe { lib.fmi3EnterConfigurationMode(c) },
                    4 => unsafe { lib.fmi3GetFloat64(c, &u32::MAX, 1, &mut 0.0, 1) },
                    _ => unsafe { lib.fmi3SetTime(c, 1.0) },
                };
                self.expect("a call that is never allowed", st, None);
            }
            14 => self.state_round_trip(),
            _ => {
                if self.coin(0.05) {
                    let old = std::mem::replace(&mut self.i, Instance3::new(self.fmu, &self.name));
                    old.free();
                    self.state = Instantiated;
                    self.time = 0.0;
                }
            }
        }
    }

    /// Saves the state (through serialization), runs ahead with inputs, goes
    /// back, runs again with the same inputs: the outputs must be the same
    /// bits. In other states only the round trip itself is checked.
    fn state_round_trip(&mut self) {
        let lib = &self.fmu.lib;
        let c = self.i.c;
        let mut state: fmi3FMUState = std::ptr::null_mut();
        let st = unsafe { lib.fmi3GetFMUState(c, &mut state) };
        self.expect("GetFMUState", st, Some(self.state));
        let mut size = 0;
        let st = unsafe { lib.fmi3SerializedFMUStateSize(c, state, &mut size) };
        self.expect("SerializedFMUStateSize", st, Some(self.state));
        let mut bytes = vec![0u8; size];
        let st = unsafe { lib.fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size) };
        self.expect("SerializeFMUState", st, Some(self.state));
        unsafe { lib.fmi3FreeFMUState(c, &mut state) };
        let mut copy: fmi3FMUState = std::ptr::null_mut();
        let st = unsafe { lib.fmi3DeserializeFMUState(c, bytes.as_ptr(), size, &mut copy) };
        self.expect("DeserializeFMUState", st, Some(self.state));
        let (saved_state, saved_time) = (self.state, self.time);
        let inputs = by(self.fmu, "input", Type::Float64);
        let run = |me: &mut Subject| -> Vec<u64> {
            let mut out = Vec::new();
            for k in 0..5 {
                for v in &inputs {
                    // a constrained model continues from its start values
                    // (an arm's model and pose), the others from any
                    let vals: Vec<f64> = match me.constrained {
                        true => v.start.clone(),
                        false => (0..v.len.max(1)).map(|j| 0.01 * (k + j) as f64).collect(),
                    };
                    assert_eq!(me.set_floats(v, &vals), OK);
                }
                assert_eq!(me.step(me.time, 1e-3), OK, "{}", me.i.last_message());
                me.time += 1e-3;
                let (st, values) = me.read_outputs();
                assert_eq!(st, OK);
                out.extend(values.iter().map(|x| x.to_bits()));
            }
            out
        };
        if saved_state == State::Step {
            let first = run(self);
            let st = unsafe { lib.fmi3SetFMUState(c, copy) };
            self.expect("SetFMUState", st, Some(State::Step));
            self.time = saved_time;
            let second = run(self);
            assert_eq!(
                first, second,
                "{}: the restored state continues differently",
                self.name
            );
            self.calls += 10;
        }
        let st = unsafe { lib.fmi3SetFMUState(c, copy) };
        self.expect("SetFMUState", st, Some(saved_state));
        self.time = saved_time;
        unsafe { lib.fmi3FreeFMUState(c, &mut copy) };
    }
}

/// Calls per FMU: 5 000, or `FMI3_HOSTILE_CALLS` (scripts/memcheck.sh asks
/// for fewer under valgrind).
fn calls_per_fmu() -> usize {
    std::env::var("FMI3_HOSTILE_CALLS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5000)
}

#[test]
fn random_calls_in_every_state_on_every_fmi3_fmu_in_parallel() {
    let ids = all_ids();
    assert_eq!(ids.len(), 13, "{ids:?}");
    let threads: Vec<_> = ids
        .into_iter()
        .enumerate()
        .map(|(k, id)| {
            let fmu = fmu3(&id); // loaded before the threads race
            assert!(!fmu.md.co_simulation.has_event_mode);
            std::thread::spawn(move || {
                let mut s = Subject::new(&id, 1000 + k as u64);
                let mut visited = std::collections::BTreeSet::new();
                for _ in 0..calls_per_fmu() {
                    visited.insert(format!("{:?}", s.state));
                    s.one();
                }
                let calls = s.calls;
                s.i.free();
                (id, calls, visited)
            })
        })
        .collect();
    for t in threads {
        let (id, calls, visited) = t.join().expect("no panic");
        assert!(
            calls > calls_per_fmu() * 3 / 5,
            "{id}: {calls} checked calls"
        );
        assert_eq!(visited.len(), 5, "{id} visited only {visited:?}");
    }
}

#[test]
fn a_null_or_freed_instance_is_an_error_not_a_crash() {
    let f = fmu3("TankImpedanceController");
    unsafe {
        assert_eq!(f.lib.fmi3Reset(std::ptr::null_mut()), ERROR);
        assert_eq!(f.lib.fmi3EnterEventMode(std::ptr::null_mut()), ERROR);
        let mut x = 0.0;
        assert_eq!(
            f.lib.fmi3GetFloat64(std::ptr::null_mut(), &0, 1, &mut x, 1),
            ERROR
        );
        f.lib.fmi3FreeInstance(std::ptr::null_mut());
    }
}

#[test]
fn fmi2_states_are_refused_by_fmi3_instances() {
    let f2 = fmu_harness::ready("TankImpedanceController", "cross-version-2");
    let lib2 = f2.lib();
    let mut s = std::ptr::null_mut();
    let mut size = 0;
    let blob = unsafe {
        assert_eq!(lib2.fmi2GetFMUstate(f2.c, &mut s), 0);
        assert_eq!(lib2.fmi2SerializedFMUstateSize(f2.c, s, &mut size), 0);
        let mut b = vec![0u8; size];
        assert_eq!(
            lib2.fmi2SerializeFMUstate(f2.c, s, b.as_mut_ptr() as *mut _, size),
            0
        );
        lib2.fmi2FreeFMUstate(f2.c, &mut s);
        b
    };
    f2.free();
    let i3 = Instance3::new(fmu3("TankImpedanceController"), "cross-version-3");
    let mut slot: fmi3FMUState = std::ptr::null_mut();
    let st = unsafe {
        i3.fmu
            .lib
            .fmi3DeserializeFMUState(i3.c, blob.as_ptr(), blob.len(), &mut slot)
    };
    assert_eq!(st, ERROR);
    assert!(
        i3.last_message().contains("do not cross FMI versions"),
        "{}",
        i3.last_message()
    );
    i3.free();
}
