//! The FMI 3.0 ABI in-process, over a toy model (tests/common): the state
//! machine against a reference written from the standard, arrays, FMU
//! states across versions and models, and the capabilities declared false.
//! The `extern "C"` functions are ordinary Rust functions here; no `.so`.

mod common;

use fmi_layer::fmi_sys::fmi2::{fmi2CallbackFunctions, fmi2Type_fmi2CoSimulation};
use fmi_layer::fmi_sys::fmi3::*;
use fmi_layer::{xml, Table};
use proptest::prelude::*;
use std::ffi::{c_char, CStr, CString};

fmi_layer::models!(common::FACTORIES);
use fmi_layer::fmi3::*;

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

// per thread: the FMU logs on the caller's thread, and the tests run in
// parallel (a shared list let one test read another's message)
thread_local! {
    static MESSAGES: std::cell::RefCell<Vec<String>> = const { std::cell::RefCell::new(Vec::new()) };
}

unsafe extern "C" fn log_message(
    _env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    let m = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    MESSAGES.with(|ms| ms.borrow_mut().push(m));
}

fn last_message() -> String {
    MESSAGES.with(|ms| ms.borrow().last().cloned().unwrap_or_default())
}

fn token() -> CString {
    CString::new(xml::fmi3::instantiation_token(&common::describe().0)).unwrap()
}

fn instantiate() -> fmi3Instance {
    let name = c"toy";
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token().as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(log_message),
            None,
        )
    };
    assert!(!c.is_null(), "{}", last_message());
    c
}

/// FMI 3.0 value references of the toy: time 0, gain 1, u 2, y 3, s 4.
fn vr(name: &str) -> fmi3ValueReference {
    let t = common::describe().0;
    let k = t.groups.iter().position(|g| g.name == name).unwrap();
    Table::group_reference(k)
}

fn set(c: fmi3Instance, name: &str, values: &[f64]) -> fmi3Status {
    unsafe { fmi3SetFloat64(c, &vr(name), 1, values.as_ptr(), values.len()) }
}

fn get(c: fmi3Instance, name: &str, n: usize) -> (fmi3Status, Vec<f64>) {
    let mut out = vec![f64::NAN; n];
    let s = unsafe { fmi3GetFloat64(c, &vr(name), 1, out.as_mut_ptr(), n) };
    (s, out)
}

fn step(c: fmi3Instance, t: f64, h: f64) -> fmi3Status {
    let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
    let s = unsafe {
        fmi3DoStep(
            c,
            t,
            h,
            false,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
    };
    if s == OK {
        assert!(!event && !terminate && !early);
        assert_eq!(last, t + h);
    }
    s
}

#[test]
fn arrays_flow_through_a_whole_run() {
    let c = instantiate();
    assert_eq!(set(c, "gain", &[3.0]), OK);
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.5, true, 10.0) },
        OK
    );
    assert_eq!(set(c, "u", &[1.0, 2.0, 3.0]), OK);
    assert_eq!(get(c, "y", 3), (OK, vec![3.0, 6.0, 9.0]));
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, OK);
    assert_eq!(step(c, 0.5, 0.25), OK);
    assert_eq!(get(c, "s", 3), (OK, vec![0.25, 0.5, 0.75]));
    let mut time = [0.0];
    assert_eq!(
        unsafe { fmi3GetFloat64(c, &0, 1, time.as_mut_ptr(), 1) },
        OK
    );
    assert_eq!(time, [0.75]);
    // several references in one call: values concatenated in order
    let refs = [vr("gain"), 0, vr("y")];
    let mut all = [0.0; 5];
    assert_eq!(
        unsafe { fmi3GetFloat64(c, refs.as_ptr(), 3, all.as_mut_ptr(), 5) },
        OK
    );
    assert_eq!(all, [3.0, 0.75, 3.0, 6.0, 9.0]);
    assert_eq!(unsafe { fmi3Terminate(c) }, OK);
    unsafe { fmi3FreeInstance(c) };
}

/// `offset` is written in one line of the toy's `variables!` block and
/// nowhere else: that line alone puts it in both XMLs (value reference,
/// unit, start, range), in the listing, under the bounds check with its
/// message, and into the model through its handle.
#[test]
fn a_variable_declared_in_one_line_reaches_xml_listing_dispatch_and_model() {
    let (table, vars) = common::describe();
    // the last scalar, FMI 2.0 value reference 10 (gain 0, u 1-3, y 4-6, s 7-9)
    assert_eq!(vars.offset.0, 10);
    let fmi2 = xml::fmi2::model_description(&table);
    assert!(
        fmi2.contains(r#"name="offset" valueReference="10""#),
        "{fmi2}"
    );
    let fmi3 = xml::fmi3::model_description(&table);
    let line = fmi3
        .lines()
        .find(|l| l.contains(r#"name="offset""#))
        .expect("offset in the FMI 3.0 XML");
    for attribute in [
        r#"valueReference="5""#,
        r#"causality="parameter""#,
        r#"declaredType="Position""#,
        r#"min="-1.0""#,
        r#"max="1.0""#,
        r#"start="0.0""#,
    ] {
        assert!(line.contains(attribute), "{attribute} missing: {line}");
    }
    let listing = fmi_layer::listing::markdown(&table);
    let row = listing
        .lines()
        .find(|l| l.starts_with("| `offset`"))
        .expect("offset in the listing");
    assert!(
        row.contains("| 10 | 5 | parameter") && row.contains("Added to y"),
        "{row}"
    );

    let c = instantiate();
    // the declared range is enforced, with the variable's name in the message
    assert_eq!(set(c, "offset", &[2.0]), ERROR);
    assert!(last_message().contains("offset"), "{}", last_message());
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(set(c, "offset", &[0.5]), OK);
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.5, true, 10.0) },
        OK
    );
    assert_eq!(set(c, "u", &[1.0, 2.0, 3.0]), OK);
    assert_eq!(get(c, "y", 3), (OK, vec![2.5, 4.5, 6.5]));
    assert_eq!(get(c, "offset", 1), (OK, vec![0.5]));
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn bad_values_are_refused_and_change_nothing() {
    let c = instantiate();
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) },
        OK
    );
    // nValues must be what the references hold
    assert_eq!(
        unsafe { fmi3SetFloat64(c, &vr("u"), 1, [1.0, 2.0].as_ptr(), 2) },
        ERROR
    );
    assert!(last_message().contains("nValues = 2"), "{}", last_message());
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) },
        OK
    );
    for (name, bad) in [
        ("u", [f64::NAN, 0.0, 0.0]),
        ("u", [0.0, f64::INFINITY, 0.0]),
        ("u", [0.0, 0.0, 2e15]),
    ] {
        assert_eq!(set(c, name, &bad), ERROR, "{bad:?}");
        assert_eq!(unsafe { fmi3Reset(c) }, OK);
        assert_eq!(
            unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) },
            OK
        );
        assert_eq!(get(c, "y", 3), (OK, vec![0.0; 3]));
    }
    assert_eq!(set(c, "gain", &[11.0]), ERROR); // max = 10
    assert!(
        last_message().contains("outside [-10, 10]"),
        "{}",
        last_message()
    );
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    // outputs, time and unknown references cannot be set
    assert_eq!(set(c, "y", &[0.0; 3]), ERROR);
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(
        unsafe { fmi3SetFloat64(c, &0, 1, [1.0].as_ptr(), 1) },
        ERROR
    );
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(
        unsafe { fmi3SetFloat64(c, &99, 1, [1.0].as_ptr(), 1) },
        ERROR
    );
    assert!(last_message().contains("unknown value reference 99"));
    // types the model has none of: fine when empty, an error otherwise
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(
        unsafe { fmi3SetBoolean(c, std::ptr::null(), 0, std::ptr::null(), 0) },
        OK
    );
    assert_eq!(
        unsafe { fmi3SetInt32(c, &vr("u"), 1, [1].as_ptr(), 1) },
        ERROR
    );
    // null pointers
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(
        unsafe { fmi3SetFloat64(c, std::ptr::null(), 1, [1.0].as_ptr(), 1) },
        ERROR
    );
    assert_eq!(unsafe { fmi3Reset(std::ptr::null_mut()) }, ERROR);
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn instantiation_refuses_what_the_fmu_does_not_offer() {
    let refuse = |name: &CStr, token: &CStr, event_mode: bool, n_intermediate: usize| unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            event_mode,
            false,
            [1u32].as_ptr(),
            n_intermediate,
            std::ptr::null_mut(),
            Some(log_message),
            None,
        )
    };
    let t = token();
    assert!(refuse(c"x", c"{not-a-token}", false, 0).is_null());
    assert!(last_message().contains("matches no model"));
    assert!(refuse(c" ", &t, false, 0).is_null());
    assert!(refuse(c"x", &t, true, 0).is_null());
    assert!(last_message().contains("hasEventMode = false"));
    assert!(refuse(c"x", &t, false, 1).is_null());
    // the FMI 2.0 GUID is not an FMI 3.0 token
    let guid = CString::new(xml::fmi2::guid(&common::describe().0)).unwrap();
    assert!(refuse(c"x", &guid, false, 0).is_null());
    let me = unsafe {
        fmi3InstantiateModelExchange(
            c"x".as_ptr(),
            t.as_ptr(),
            std::ptr::null(),
            false,
            false,
            std::ptr::null_mut(),
            Some(log_message),
        )
    };
    assert!(me.is_null());
    assert!(last_message().contains("model exchange is not provided"));
}

/// Every capability the XML declares false: fmi3Error with a message, and
/// the instance in the error state (only reset or a saved state lead out).
#[test]
fn declared_false_capabilities_are_errors() {
    let c = instantiate();
    type Call = Box<dyn Fn() -> fmi3Status>;
    let calls: Vec<(&str, Call)> = vec![
        (
            "hasEventMode",
            Box::new(move || unsafe { fmi3EnterEventMode(c) }),
        ),
        (
            "hasEventMode",
            Box::new(move || unsafe { fmi3EnterStepMode(c) }),
        ),
        (
            "structural",
            Box::new(move || unsafe { fmi3EnterConfigurationMode(c) }),
        ),
        (
            "providesDirectionalDerivatives",
            Box::new(move || unsafe {
                fmi3GetDirectionalDerivative(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null_mut(),
                    0,
                )
            }),
        ),
        (
            "providesAdjointDerivatives",
            Box::new(move || unsafe {
                fmi3GetAdjointDerivative(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null_mut(),
                    0,
                )
            }),
        ),
        (
            "clocks",
            Box::new(move || unsafe { fmi3GetClock(c, std::ptr::null(), 0, std::ptr::null_mut()) }),
        ),
        (
            "model exchange",
            Box::new(move || unsafe { fmi3SetTime(c, 1.0) }),
        ),
        (
            "providesPerElementDependencies",
            Box::new(move || unsafe {
                let mut n = 0;
                fmi3GetNumberOfVariableDependencies(c, 3, &mut n)
            }),
        ),
        (
            "maxOutputDerivativeOrder",
            Box::new(move || unsafe {
                fmi3GetOutputDerivatives(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                    0,
                )
            }),
        ),
        (
            "scheduled execution",
            Box::new(move || unsafe { fmi3ActivateModelPartition(c, 1, 0.0) }),
        ),
    ];
    for (why, call) in calls {
        assert_eq!(unsafe { fmi3Reset(c) }, OK);
        assert_eq!(call(), ERROR, "{why}");
        assert!(last_message().contains(why), "{why}: {}", last_message());
        // now in the error state: stepping is refused until a reset
        assert_eq!(
            unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) },
            ERROR
        );
    }
    unsafe { fmi3FreeInstance(c) };
}

fn serialize(c: fmi3Instance, state: fmi3FMUState) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(
        unsafe { fmi3SerializedFMUStateSize(c, state, &mut size) },
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size) },
        OK
    );
    bytes
}

#[test]
fn states_round_trip_bit_exactly_and_stay_in_their_fmi_version() {
    let c = instantiate();
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) },
        OK
    );
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, OK);
    let mut t = 0.0;
    for k in 0..50 {
        assert_eq!(set(c, "u", &[(k as f64).sin(), 0.1, -0.3]), OK);
        assert_eq!(step(c, t, 0.01), OK);
        t += 0.01;
    }
    let mut state: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(c, &mut state) }, OK);
    let bytes = serialize(c, state);
    let run = |t0: f64| {
        let mut t = t0;
        let mut rows = Vec::new();
        for k in 0..50 {
            assert_eq!(set(c, "u", &[(k as f64).cos(), 0.2, 0.3]), OK);
            assert_eq!(step(c, t, 0.01), OK);
            t += 0.01;
            rows.push(get(c, "s", 3).1);
        }
        rows
    };
    let first = run(t);
    let mut restored: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut restored) },
        OK
    );
    assert_eq!(unsafe { fmi3SetFMUState(c, restored) }, OK);
    let second = run(t);
    assert_eq!(
        first
            .iter()
            .flatten()
            .map(|x| x.to_bits())
            .collect::<Vec<_>>(),
        second
            .iter()
            .flatten()
            .map(|x| x.to_bits())
            .collect::<Vec<_>>()
    );
    assert_eq!(
        serialize(c, restored),
        bytes,
        "serialization is deterministic"
    );
    // a corrupted blob is refused
    let mut bad = bytes.clone();
    *bad.last_mut().unwrap() ^= 1;
    let mut slot: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(c, bad.as_ptr(), bad.len(), &mut slot) },
        ERROR
    );
    assert!(last_message().contains("checksum"));
    // an FMI 2.0 state of the same model is refused, naming the versions
    let fmi2_bytes = fmi2_state_of_the_same_model();
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(c, fmi2_bytes.as_ptr(), fmi2_bytes.len(), &mut slot) },
        ERROR
    );
    assert!(
        last_message().contains("do not cross FMI versions"),
        "{}",
        last_message()
    );
    for mut s in [state, restored] {
        assert_eq!(unsafe { fmi3FreeFMUState(c, &mut s) }, OK);
        assert!(s.is_null());
    }
    unsafe { fmi3FreeInstance(c) };
}

fn fmi2_state_of_the_same_model() -> Vec<u8> {
    use fmi_layer::fmi2::*;
    let guid = CString::new(xml::fmi2::guid(&common::describe().0)).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None, // this instance is not expected to say anything
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    unsafe {
        let c = fmi2Instantiate(
            c"toy2".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        let mut s = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), 0);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), 0);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr() as *mut c_char, size),
            0
        );
        assert_eq!(fmi2FreeFMUstate(c, &mut s), 0);
        fmi2FreeInstance(c);
        bytes
    }
}

/// The FMI 3.0 co-simulation state machine as the standard draws it (section
/// 4.2, without event mode, configuration mode or clocks, which these FMUs
/// do not have), written here independently of the layer's table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    Error,
}

#[derive(Clone, Copy, Debug)]
enum Op {
    EnterInit,
    ExitInit,
    DoStep,
    Terminate,
    Reset,
    GetY,
    SetU,
    SetGain,
    GetState,
    SetState,
    EnterEventMode,
    SetDebugLogging,
}

/// The state after `op` in `s`, or `None` when the standard does not allow
/// it there (then the FMU returns fmi3Error and enters the error state).
fn reference(s: State, op: Op) -> Option<State> {
    use State::*;
    let any = matches!(s, Instantiated | Initialization | Step | Terminated | Error);
    match op {
        Op::EnterInit => (s == Instantiated).then_some(Initialization),
        Op::ExitInit => (s == Initialization).then_some(Step),
        Op::DoStep => (s == Step).then_some(Step),
        Op::Terminate => (s == Step).then_some(Terminated),
        Op::Reset => any.then_some(Instantiated),
        Op::GetY => matches!(s, Initialization | Step | Terminated | Error).then_some(s),
        Op::SetU => matches!(s, Instantiated | Initialization | Step).then_some(s),
        // a fixed parameter: before initialization ends only
        Op::SetGain => matches!(s, Instantiated | Initialization).then_some(s),
        Op::GetState => any.then_some(s),
        // the saved state was taken in step mode
        Op::SetState => any.then_some(Step),
        Op::EnterEventMode => None,
        Op::SetDebugLogging => any.then_some(s),
    }
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        Just(Op::EnterInit),
        Just(Op::ExitInit),
        Just(Op::DoStep),
        Just(Op::Terminate),
        Just(Op::Reset),
        Just(Op::GetY),
        Just(Op::SetU),
        Just(Op::SetGain),
        Just(Op::GetState),
        Just(Op::SetState),
        Just(Op::EnterEventMode),
        Just(Op::SetDebugLogging),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Random call sequences: every status and every state agree with the
    /// reference state machine.
    #[test]
    fn random_calls_follow_the_standards_state_machine(ops in prop::collection::vec(op(), 1..60)) {
        let c = instantiate();
        // a state saved in step mode, for SetFMUState
        let saved = {
            let probe = instantiate();
            unsafe {
                assert_eq!(fmi3EnterInitializationMode(probe, false, 0.0, 0.0, false, 0.0), OK);
                assert_eq!(fmi3ExitInitializationMode(probe), OK);
                let mut s: fmi3FMUState = std::ptr::null_mut();
                assert_eq!(fmi3GetFMUState(probe, &mut s), OK);
                let bytes = serialize(probe, s);
                fmi3FreeFMUState(probe, &mut s);
                fmi3FreeInstance(probe);
                let mut mine: fmi3FMUState = std::ptr::null_mut();
                assert_eq!(fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut mine), OK);
                mine
            }
        };
        let mut state = State::Instantiated;
        let mut time = 0.0;
        let mut taken: Vec<fmi3FMUState> = Vec::new();
        for op in ops {
            let status = unsafe {
                match op {
                    Op::EnterInit => fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                    Op::ExitInit => fmi3ExitInitializationMode(c),
                    Op::DoStep => step(c, time, 0.5),
                    Op::Terminate => fmi3Terminate(c),
                    Op::Reset => fmi3Reset(c),
                    Op::GetY => get(c, "y", 3).0,
                    Op::SetU => set(c, "u", &[1.0, 2.0, 3.0]),
                    Op::SetGain => set(c, "gain", &[4.0]),
                    Op::GetState => {
                        let mut s: fmi3FMUState = std::ptr::null_mut();
                        let st = fmi3GetFMUState(c, &mut s);
                        if !s.is_null() { taken.push(s); }
                        st
                    }
                    Op::SetState => fmi3SetFMUState(c, saved),
                    Op::EnterEventMode => fmi3EnterEventMode(c),
                    Op::SetDebugLogging => fmi3SetDebugLogging(c, true, 0, std::ptr::null()),
                }
            };
            let expected = reference(state, op);
            prop_assert_eq!(status == OK, expected.is_some(), "{:?} in {:?}: {}", op, state, last_message());
            if let Some(next) = expected {
                if matches!(op, Op::DoStep) { time += 0.5; }
                if matches!(op, Op::Reset | Op::EnterInit) { time = 0.0; }
                if matches!(op, Op::SetState) { time = 0.0; }
                state = next;
            } else {
                state = State::Error;
            }
        }
        unsafe {
            for mut s in taken { fmi3FreeFMUState(c, &mut s); }
            let mut s = saved;
            fmi3FreeFMUState(c, &mut s);
            fmi3FreeInstance(c);
        }
    }
}
