//! The 34 FMI 2.0 common and co-simulation functions, as `extern "C"`: a
//! thin front end that translates arguments and statuses for [`Instance`].
//!
//! Every function is checked at compile time against its `fmi2XxxTYPE`
//! typedef from `fmi-sys` (bindgen of the standard's headers) and runs
//! through [`guard::with`] (null and foreign pointers, panics, the error
//! state). `fmi2Instantiate` finds its models in the registry that the
//! library's model crate fills with [`models!`](crate::models).
#![allow(non_snake_case, clippy::missing_safety_doc)]

pub use crate::front::{not_provided, status, with};
use crate::guard::{self, c_str, c_string, slice, slice_mut};
use crate::instance::{Call, Instance, Integers, Interface, Phase};
use crate::model::Described;
use crate::state;
use crate::status::{Logger, Outcome, Status};
use fmi_sys::fmi2::*;
use std::ffi::c_char;
use std::ffi::CString;

#[doc(hidden)]
pub const OK: fmi2Status = fmi2Status_fmi2OK;
#[doc(hidden)]
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The importer's variadic logger and the instance's name.
#[doc(hidden)]
pub struct Fmi2Logger {
    callbacks: fmi2CallbackFunctions,
    name: CString,
}

impl Logger for Fmi2Logger {
    fn log(&self, s: Status, category: &str, message: &str) {
        send_log(&self.callbacks, &self.name, status(s), category, message);
    }
}

/// Sends one message through an importer's logger, as data behind "%s".
#[doc(hidden)]
pub fn send_log(
    callbacks: &fmi2CallbackFunctions,
    name: &CString,
    status: fmi2Status,
    category: &str,
    message: &str,
) {
    let Some(logger) = callbacks.logger else {
        return;
    };
    let (category, message) = (c_string(category), c_string(message));
    // SAFETY: the importer guarantees the logger and environment it passed to
    // fmi2Instantiate stay valid for the instance's lifetime; every pointer
    // passed is a NUL-terminated string alive for the call.
    unsafe {
        logger(
            callbacks.componentEnvironment,
            name.as_ptr(),
            status,
            category.as_ptr(),
            c"%s".as_ptr(),
            message.as_ptr(),
        );
    }
}

/// `fmi2Instantiate` over `models` (called by the export `fmi2Instantiate`, with the registry's models).
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    models: &'static [Described],
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut(); // no logger to tell
        }
        // SAFETY: non-null, and the standard says it points to the callbacks
        let callbacks = unsafe { *functions };
        let name = unsafe { c_str(instance_name) }.unwrap_or("").to_string();
        let cname = CString::new(name.clone()).unwrap_or_default();
        let refuse = |msg: String| {
            send_log(
                &callbacks,
                &cname,
                ERROR,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return refuse(format!(
                "fmuType = {fmu_type}: only fmi2CoSimulation is supported"
            ));
        }
        let Some(guid) = (unsafe { c_str(guid) }) else {
            return refuse("fmuGUID is null".into());
        };
        let Some(m) = models.iter().find(|m| m.guid == guid) else {
            return refuse(format!("fmuGUID {guid} matches no model in this binary (the modelDescription.xml and the binary do not belong together)"));
        };
        let logger = Box::new(Fmi2Logger {
            callbacks,
            name: cname.clone(),
        });
        let inst = Box::new(Instance::new(Interface::Fmi2, logger, logging_on != 0, m));
        inst.log(
            Status::Ok,
            "logEvents",
            &format!("instantiated {} as '{name}'", inst.table.model_identifier),
        );
        Box::into_raw(inst) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// The value references and values of a get or set; an error if either
/// array is null with nvr > 0.
#[doc(hidden)]
pub unsafe fn arrays<'a, T>(
    i: &Instance,
    function: &str,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
) -> Outcome<(&'a [fmi2ValueReference], &'a [T])> {
    match unsafe { (slice(vr, n), slice(value, n)) } {
        (Some(vrs), Some(values)) => Ok((vrs, values)),
        _ => Err(i.fail(function, format!("null vr or value array with nvr = {n}"))),
    }
}

/// As [`arrays`], the values writable.
#[doc(hidden)]
pub unsafe fn arrays_mut<'a, T>(
    i: &Instance,
    function: &str,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
) -> Outcome<(&'a [fmi2ValueReference], &'a mut [T])> {
    match unsafe { (slice(vr, n), slice_mut(value, n)) } {
        (Some(vrs), Some(values)) => Ok((vrs, values)),
        _ => Err(i.fail(function, format!("null vr or value array with nvr = {n}"))),
    }
}

/// # Safety
/// `c` is null or an instance this library made (see [`guard::with`]).
#[doc(hidden)]
pub unsafe fn no_such_type(c: fmi2Component, function: &str, call: Call, nvr: usize) -> fmi2Status {
    with(c, |i| i.no_such_type(function, call, nvr))
}

/// A status query: allowed after a step only; `f` answers or refuses, and an
/// unanswerable kind is fmi2Discard.
///
///
/// # Safety
/// `c` is null or an instance this library made (see [`guard::with`]).
#[doc(hidden)]
pub unsafe fn status_query(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&Instance) -> Outcome<Option<()>>,
) -> fmi2Status {
    // SAFETY: as the caller promises
    status(unsafe {
        guard::with(c, |i| {
            i.check_phase(function, Call::GetStatus)?;
            Ok(match f(i)? {
                Some(()) => Status::Ok,
                None => Status::Discard,
            })
        })
    })
}

/// Writes `x` to a status query's `value`, an error when it is null.
#[doc(hidden)]
pub unsafe fn answer<T>(i: &Instance, function: &str, value: *mut T, x: T) -> Outcome<Option<()>> {
    if value.is_null() {
        return Err(i.fail(function, "value is null"));
    }
    unsafe { *value = x };
    Ok(Some(()))
}

// ---------------------------------------------------------------- the functions
//
// Ordinary `extern "C"` functions of this crate, exported from the shared
// library under the standard's names; fmu-build's export list keeps them and
// nothing else (`fmi2::FUNCTIONS`). Every one runs through [`with`] or
// [`guard::free`]: a null or foreign instance is an error, a panic is
// fmi2Fatal, an error leaves the instance in the error state.
//
// # Safety (every function)
// The arguments are what the FMI 2.0 standard says they are: an instance is
// null or one this library's fmi2Instantiate returned and fmi2FreeInstance
// has not freed; arrays hold their stated number of elements; strings are
// NUL-terminated or null.

/// `fmi2Instantiate`: picks the model whose GUID is `fmuGUID` among the
/// library's models ([`models!`](crate::models)).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    unsafe {
        instantiate(
            crate::registry::described(),
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            visible,
            loggingOn,
        )
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with(c, |i| {
        const F: &str = "fmi2SetDebugLogging";
        i.check_phase(F, Call::SetDebugLogging)?;
        let names = unsafe { guard::category_names(i, F, nCategories, categories) }?;
        i.set_debug_logging(F, loggingOn != 0, &names)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    guard::free(c)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with(c, |i| {
        const F: &str = "fmi2SetupExperiment";
        i.check_phase(F, Call::SetupExperiment)?;
        i.setup_experiment(F, startTime, (stopTimeDefined != 0).then_some(stopTime))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, |i| i.enter_initialization("fmi2EnterInitializationMode"))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, |i| i.exit_initialization("fmi2ExitInitializationMode"))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with(c, |i| i.terminate("fmi2Terminate"))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with(c, |i| i.reset("fmi2Reset"))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    with(c, |i| {
        const F: &str = "fmi2GetReal";
        let (vrs, out) = unsafe { arrays_mut(i, F, vr, nvr, value) }?;
        i.get_reals(F, vrs.iter().copied(), out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with(c, |i| {
        const F: &str = "fmi2GetInteger";
        let (vrs, out) = unsafe { arrays_mut(i, F, vr, nvr, value) }?;
        i.get_ints(F, vrs.iter().copied(), Integers::IntegerOrEnumeration, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2Boolean,
) -> fmi2Status {
    no_such_type(c, "fmi2GetBoolean", Call::Get, nvr)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    no_such_type(c, "fmi2GetString", Call::Get, nvr)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    with(c, |i| {
        const F: &str = "fmi2SetReal";
        let (vrs, vals) = unsafe { arrays(i, F, vr, nvr, value) }?;
        i.set_reals(F, vrs.iter().copied(), vals)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    with(c, |i| {
        const F: &str = "fmi2SetInteger";
        let (vrs, vals) = unsafe { arrays(i, F, vr, nvr, value) }?;
        i.set_ints(F, vrs.iter().copied(), Integers::IntegerOrEnumeration, vals)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2Boolean,
) -> fmi2Status {
    no_such_type(c, "fmi2SetBoolean", Call::Set, nvr)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    no_such_type(c, "fmi2SetString", Call::Set, nvr)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, |i| unsafe { state::get(i, "fmi2GetFMUstate", FMUstate) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with(c, |i| unsafe { state::set(i, "fmi2SetFMUstate", FMUstate) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, |i| unsafe {
        state::free(i, "fmi2FreeFMUstate", FMUstate)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with(c, |i| unsafe {
        state::serialized_size(i, "fmi2SerializedFMUstateSize", FMUstate, size)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with(c, |i| unsafe {
        state::serialize(
            i,
            "fmi2SerializeFMUstate",
            FMUstate,
            serializedState as *mut u8,
            size,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, |i| unsafe {
        state::deserialize(
            i,
            "fmi2DeSerializeFMUstate",
            serializedState as *const u8,
            size,
            FMUstate,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    not_provided(
        c,
        "fmi2GetDirectionalDerivative",
        "not provided (providesDirectionalDerivative = false)",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    not_provided(
        c,
        "fmi2SetRealInputDerivatives",
        "inputs are not interpolated (canInterpolateInputs = false)",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    not_provided(
        c,
        "fmi2GetRealOutputDerivatives",
        "no output derivatives (maxOutputDerivativeOrder = 0)",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with(c, |i| {
        i.do_step(
            "fmi2DoStep",
            currentCommunicationPoint,
            communicationStepSize,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    not_provided(
        c,
        "fmi2CancelStep",
        "steps are synchronous; there is never a step to cancel",
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: &str = "fmi2GetStatus";
    status_query(c, F, |i| {
        if s == fmi2StatusKind_fmi2DoStepStatus {
            // only reachable after a completed step (not in the error state)
            return unsafe { answer(i, F, value, OK) };
        }
        Err(i.fail(
            F,
            format!("status kind {s} is not available (steps are synchronous)"),
        ))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    status_query(c, F, |i| {
        if s == fmi2StatusKind_fmi2LastSuccessfulTime {
            return unsafe { answer(i, F, value, i.time) };
        }
        Err(i.fail(F, format!("status kind {s} has no Real value")))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    status_query(c, F, |i| {
        Err(i.fail(F, format!("status kind {s} has no Integer value")))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    status_query(c, F, |i| {
        if s == fmi2StatusKind_fmi2Terminated {
            let terminated = (i.phase == Phase::Terminated) as fmi2Boolean;
            return unsafe { answer(i, F, value, terminated) };
        }
        Err(i.fail(F, format!("status kind {s} has no Boolean value")))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    status_query(c, F, |i| {
        Err(i.fail(F, format!("status kind {s} has no String value")))
    })
}

crate::checked_exports! {
    /// The 34 FMI 2.0 functions, as the standard names them: what the shared
    /// library exports, and nothing else. Each is checked against its
    /// fmi-sys typedef at compile time.
    FUNCTIONS:
    fmi2Instantiate: fmi2InstantiateTYPE,
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE,
    fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE,
    fmi2Reset: fmi2ResetTYPE,
    fmi2GetReal: fmi2GetRealTYPE,
    fmi2GetInteger: fmi2GetIntegerTYPE,
    fmi2GetBoolean: fmi2GetBooleanTYPE,
    fmi2GetString: fmi2GetStringTYPE,
    fmi2SetReal: fmi2SetRealTYPE,
    fmi2SetInteger: fmi2SetIntegerTYPE,
    fmi2SetBoolean: fmi2SetBooleanTYPE,
    fmi2SetString: fmi2SetStringTYPE,
    fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE,
    fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE,
    fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}
