//! Every FMI 3.0 function, as `extern "C"`: a thin front end over [`Instance`].
//!
//! Co-simulation and the common functions work. What the XML declares false
//! (model exchange, scheduled execution, event mode, clocks, configuration
//! mode, directional and adjoint derivatives, per-element dependencies,
//! output derivatives) returns `fmi3Error` with a message that says which
//! capability is missing, and leaves the instance in the error state as
//! every error does. Value references are the table's groups
//! ([`Table::group_by_reference`]): an N-vector is one reference with N
//! values, row-major; 0 is the independent variable `time`.
//!
//! Every function is checked at compile time against its `fmi3XxxTYPE`
//! typedef from `fmi-sys`. `fmi3InstantiateCoSimulation` finds its models in
//! the registry that the library's model crate fills with
//! [`models!`](crate::models).
#![allow(non_snake_case, clippy::missing_safety_doc)]

pub use crate::front::{not_provided, status, with};
use crate::guard::{self, c_str, c_string, slice, slice_mut};
use crate::instance::{Call, Instance, Integers, Interface};
use crate::model::Described;
use crate::state;
use crate::status::{Logger, Outcome, Status};
use crate::table::{Table, TIME_REFERENCE};
use fmi_sys::fmi3::*;
use std::ffi::c_char;
use std::ops::Range;

mod refused;
pub use refused::*;

/// The importer's `logMessage` and its environment.
#[doc(hidden)]
pub struct Fmi3Logger {
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
}

impl Logger for Fmi3Logger {
    fn log(&self, s: Status, category: &str, message: &str) {
        send_log(
            self.environment,
            self.log_message,
            status(s),
            category,
            message,
        );
    }
}

fn send_log(
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    status: fmi3Status,
    category: &str,
    message: &str,
) {
    let Some(log) = log_message else {
        return;
    };
    let (category, message) = (c_string(category), c_string(message));
    // SAFETY: the importer guarantees the callback and environment it passed
    // at instantiation stay valid for the instance's lifetime; both strings
    // are NUL-terminated and alive for the call.
    unsafe { log(environment, status, category.as_ptr(), message.as_ptr()) };
}

#[doc(hidden)]
pub const NO_MODEL_EXCHANGE: &str =
    "model exchange is not provided (the modelDescription.xml has no <ModelExchange>)";
#[doc(hidden)]
pub const NO_EVENT_MODE: &str = "this FMU has no event mode (hasEventMode = false)";
#[doc(hidden)]
pub const NO_CLOCKS: &str = "this FMU has no clocks";
#[doc(hidden)]
pub const NO_CONFIGURATION: &str =
    "this FMU has no structural parameters, so no configuration mode";

/// The arguments of `fmi3InstantiateCoSimulation`, named.
pub struct CoSimulationRequest {
    pub instance_name: fmi3String,
    pub token: fmi3String,
    pub resource_path: fmi3String,
    pub visible: fmi3Boolean,
    pub logging_on: fmi3Boolean,
    pub event_mode_used: fmi3Boolean,
    pub early_return_allowed: fmi3Boolean,
    pub required_intermediate: *const fmi3ValueReference,
    pub n_required_intermediate: usize,
    pub environment: fmi3InstanceEnvironment,
    pub log_message: fmi3LogMessageCallback,
    pub intermediate_update: fmi3IntermediateUpdateCallback,
}

/// `fmi3InstantiateCoSimulation` over `models` (called by the export of that name, with the registry's models).
pub unsafe fn instantiate_co_simulation(
    models: &'static [Described],
    r: CoSimulationRequest,
) -> fmi3Instance {
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let refuse = |msg: String| {
            send_log(
                r.environment,
                r.log_message,
                fmi3Status_fmi3Error,
                "logStatusError",
                &format!("fmi3InstantiateCoSimulation: {msg}"),
            );
            std::ptr::null_mut()
        };
        let name = unsafe { c_str(r.instance_name) }.unwrap_or("");
        if name.trim().is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        let Some(token) = (unsafe { c_str(r.token) }) else {
            return refuse("instantiationToken is null".into());
        };
        let Some(m) = models.iter().find(|m| m.token == token) else {
            return refuse(format!("instantiationToken {token} matches no model in this binary (the modelDescription.xml and the binary do not belong together)"));
        };
        if r.event_mode_used {
            return refuse(format!("eventModeUsed = true, but {NO_EVENT_MODE}"));
        }
        if r.n_required_intermediate > 0 {
            return refuse(format!(
                "{} requiredIntermediateVariables, but no variable has intermediateUpdate = true (providesIntermediateUpdate = false)",
                r.n_required_intermediate
            ));
        }
        let logger = Box::new(Fmi3Logger {
            environment: r.environment,
            log_message: r.log_message,
        });
        let inst = Box::new(Instance::new(Interface::Fmi3, logger, r.logging_on, m));
        inst.log(
            Status::Ok,
            "logEvents",
            &format!("instantiated {} as '{name}'", inst.table.model_identifier),
        );
        Box::into_raw(inst) as fmi3Instance
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// Refuses another interface type's instantiation through its logger.
#[doc(hidden)]
pub fn refuse_instantiation(
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    function: &str,
    why: &str,
) -> fmi3Instance {
    let _ = std::panic::catch_unwind(|| {
        send_log(
            environment,
            log_message,
            fmi3Status_fmi3Error,
            "logStatusError",
            &format!("{function}: {why}"),
        )
    });
    std::ptr::null_mut()
}

/// What an FMI 3.0 value reference stands for.
#[doc(hidden)]
pub enum Target {
    /// The independent variable.
    Time,
    /// Scalars of the table.
    Scalars(Range<u32>),
}

impl Target {
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn len(&self) -> usize {
        match self {
            Target::Time => 1,
            Target::Scalars(r) => r.len(),
        }
    }
}

#[doc(hidden)]
pub fn target(i: &Instance, function: &str, vr: fmi3ValueReference) -> Outcome<Target> {
    if vr == TIME_REFERENCE {
        return Ok(Target::Time);
    }
    match i.table.group_by_reference(vr) {
        Some(g) => Ok(Target::Scalars(g.scalars())),
        None => Err(i.fail(
            function,
            format!(
                "unknown value reference {vr} (this model has 0..={})",
                Table::group_reference(i.table.groups.len() - 1)
            ),
        )),
    }
}

/// The value references of a get or set, each with what it stands for, after
/// checking that they exist and that `n_values` is the number of values
/// they hold.
#[doc(hidden)]
pub fn targets(
    i: &Instance,
    function: &str,
    vrs: &[fmi3ValueReference],
    n_values: usize,
) -> Outcome<Vec<Target>> {
    let targets = vrs
        .iter()
        .map(|&vr| target(i, function, vr))
        .collect::<Outcome<Vec<_>>>()?;
    let held: usize = targets.iter().map(Target::len).sum();
    if held != n_values {
        return Err(i.fail(
            function,
            format!(
                "nValues = {n_values}, but the {} value references hold {held} values",
                vrs.len()
            ),
        ));
    }
    Ok(targets)
}

/// The value references and values of a get; an error if an array is null
/// with a nonzero count.
#[doc(hidden)]
pub unsafe fn arrays_mut<'a, T>(
    i: &Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> Outcome<(&'a [fmi3ValueReference], &'a mut [T])> {
    match unsafe { (slice(vr, nvr), slice_mut(values, n_values)) } {
        (Some(vrs), Some(values)) => Ok((vrs, values)),
        _ => Err(i.fail(
            function,
            format!("null valueReferences or values with nValueReferences = {nvr}, nValues = {n_values}"),
        )),
    }
}

/// As [`arrays_mut`], for a set.
#[doc(hidden)]
pub unsafe fn arrays<'a, T>(
    i: &Instance,
    function: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
) -> Outcome<(&'a [fmi3ValueReference], &'a [T])> {
    match unsafe { (slice(vr, nvr), slice(values, n_values)) } {
        (Some(vrs), Some(values)) => Ok((vrs, values)),
        _ => Err(i.fail(
            function,
            format!("null valueReferences or values with nValueReferences = {nvr}, nValues = {n_values}"),
        )),
    }
}

/// Splits `values` into one chunk per target, in order.
#[doc(hidden)]
pub fn chunks<'v, T>(targets: &[Target], mut values: &'v mut [T]) -> Vec<&'v mut [T]> {
    targets
        .iter()
        .map(|t| {
            let (head, tail) = std::mem::take(&mut values).split_at_mut(t.len());
            values = tail;
            head
        })
        .collect()
}

/// The scalars an integer get or set names, in order; `time` is refused
/// with `why` (it is a Float64).
fn integer_scalars(
    i: &Instance,
    function: &str,
    vrs: &[fmi3ValueReference],
    n_values: usize,
    why: &str,
) -> Outcome<Vec<u32>> {
    let mut scalars = Vec::with_capacity(n_values);
    for t in targets(i, function, vrs, n_values)? {
        match t {
            Target::Time => return Err(i.fail(function, why)),
            Target::Scalars(r) => scalars.extend(r),
        }
    }
    Ok(scalars)
}

/// `fmi3GetInt32` (Int32 variables) and `fmi3GetInt64` (Enumerations).
#[doc(hidden)]
pub unsafe fn get_ints<T: From<i32>>(
    c: fmi3Instance,
    function: &'static str,
    which: Integers,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut T,
    nValues: usize,
) -> fmi3Status {
    with(c, |i| {
        i.check_phase(function, Call::Get)?;
        let (vrs, out) = unsafe {
            arrays_mut(
                i,
                function,
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        let scalars = integer_scalars(
            i,
            function,
            vrs,
            nValues,
            "time (value reference 0) is a Float64",
        )?;
        i.get_ints(function, scalars.into_iter(), which, out)
    })
}

/// `fmi3SetInt32` and `fmi3SetInt64`.
#[doc(hidden)]
pub unsafe fn set_ints<T: Copy + Into<i64>>(
    c: fmi3Instance,
    function: &'static str,
    which: Integers,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const T,
    nValues: usize,
) -> fmi3Status {
    with(c, |i| {
        i.check_phase(function, Call::Set)?;
        let (vrs, vals) = unsafe {
            arrays(
                i,
                function,
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        let scalars = integer_scalars(
            i,
            function,
            vrs,
            nValues,
            "time is the independent variable and cannot be set",
        )?;
        i.set_ints(function, scalars.into_iter(), which, vals)
    })
}

// ---------------------------------------------------------------- the functions
//
// Ordinary `extern "C"` functions of this crate, exported from the shared
// library under the standard's names; fmu-build's export list keeps them and
// nothing else (`fmi3::FUNCTIONS`; the refusals are in `refused`). Every one runs through [`with`] or
// [`guard::free`]: a null or foreign instance is an error, a panic is
// fmi3Fatal, an error leaves the instance in the error state.
//
// # Safety (every function)
// The arguments are what the FMI 3.0 standard says they are: an instance is
// null or one this library's fmi3InstantiateCoSimulation returned and
// fmi3FreeInstance has not freed; arrays hold their stated number of
// elements; strings are NUL-terminated or null.

/// `fmi3InstantiateCoSimulation`: picks the model whose instantiation token
/// is `instantiationToken` among the library's models
/// ([`models!`](crate::models)).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    unsafe {
        instantiate_co_simulation(
            crate::registry::described(),
            CoSimulationRequest {
                instance_name: instanceName,
                token: instantiationToken,
                resource_path: resourcePath,
                visible,
                logging_on: loggingOn,
                event_mode_used: eventModeUsed,
                early_return_allowed: earlyReturnAllowed,
                required_intermediate: requiredIntermediateVariables,
                n_required_intermediate: nRequiredIntermediateVariables,
                environment: instanceEnvironment,
                log_message: logMessage,
                intermediate_update: intermediateUpdate,
            },
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_instantiation(
        instanceEnvironment,
        logMessage,
        "fmi3InstantiateModelExchange",
        NO_MODEL_EXCHANGE,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_instantiation(
        instanceEnvironment,
        logMessage,
        "fmi3InstantiateScheduledExecution",
        "scheduled execution is not provided (the modelDescription.xml has no <ScheduledExecution>)",
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with(c, |i| {
        const F: &str = "fmi3SetDebugLogging";
        i.check_phase(F, Call::SetDebugLogging)?;
        let names = unsafe { crate::guard::category_names(i, F, nCategories, categories) }?;
        i.set_debug_logging(F, loggingOn, &names)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    guard::free(c)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    _toleranceDefined: fmi3Boolean,
    _tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    with(c, |i| {
        const F: &str = "fmi3EnterInitializationMode";
        i.check_phase(F, Call::EnterInitializationMode)?;
        i.setup_experiment(F, startTime, stopTimeDefined.then_some(stopTime))?;
        i.enter_initialization(F)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    with(c, |i| i.exit_initialization("fmi3ExitInitializationMode"))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    with(c, |i| i.terminate("fmi3Terminate"))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    with(c, |i| i.reset("fmi3Reset"))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    with(c, |i| {
        const F: &str = "fmi3GetFloat64";
        i.check_phase(F, Call::Get)?;
        let (vrs, out) =
            unsafe { arrays_mut(i, F, valueReferences, nValueReferences, values, nValues) }?;
        let targets = targets(i, F, vrs, nValues)?;
        for t in &targets {
            if let Target::Scalars(r) = t {
                r.clone().try_for_each(|vr| i.real_to_get(F, vr))?;
            }
        }
        for (t, out) in targets.iter().zip(chunks(&targets, out)) {
            match t {
                Target::Time => out[0] = i.time,
                Target::Scalars(r) => i.get_reals(F, r.clone(), out)?,
            }
        }
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    with(c, |i| {
        const F: &str = "fmi3SetFloat64";
        i.check_phase(F, Call::Set)?;
        let (vrs, vals) =
            unsafe { arrays(i, F, valueReferences, nValueReferences, values, nValues) }?;
        let targets = targets(i, F, vrs, nValues)?;
        // check everything first: a rejected call changes nothing
        let mut at = 0;
        for t in &targets {
            match t {
                Target::Time => {
                    return Err(i.fail(F, "time is the independent variable and cannot be set"))
                }
                Target::Scalars(r) => {
                    for (vr, &x) in r.clone().zip(&vals[at..]) {
                        i.real_to_set(F, vr, x)?;
                    }
                }
            }
            at += t.len();
        }
        let mut at = 0;
        for t in &targets {
            if let Target::Scalars(r) = t {
                i.set_reals(F, r.clone(), &vals[at..at + r.len()])?;
            }
            at += t.len();
        }
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt32(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        get_ints(
            c,
            "fmi3GetInt32",
            Integers::Integer,
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt64(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        get_ints(
            c,
            "fmi3GetInt64",
            Integers::Enumeration,
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt32(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        set_ints(
            c,
            "fmi3SetInt32",
            Integers::Integer,
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt64(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    unsafe {
        set_ints(
            c,
            "fmi3SetInt64",
            Integers::Enumeration,
            valueReferences,
            nValueReferences,
            values,
            nValues,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    with(c, |i| {
        i.no_such_type("fmi3GetBinary", Call::Get, nValueReferences)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    with(c, |i| {
        i.no_such_type("fmi3SetBinary", Call::Set, nValueReferences)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with(c, |i| unsafe { state::get(i, "fmi3GetFMUState", FMUState) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    with(c, |i| unsafe { state::set(i, "fmi3SetFMUState", FMUState) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with(c, |i| unsafe {
        state::free(i, "fmi3FreeFMUState", FMUState)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with(c, |i| unsafe {
        state::serialized_size(i, "fmi3SerializedFMUStateSize", FMUState, size)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    with(c, |i| unsafe {
        state::serialize(i, "fmi3SerializeFMUState", FMUState, serializedState, size)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with(c, |i| unsafe {
        state::deserialize(
            i,
            "fmi3DeserializeFMUState",
            serializedState,
            size,
            FMUState,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentCommunicationPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    with(c, |i| {
        const F: &str = "fmi3DoStep";
        i.check_phase(F, Call::DoStep)?;
        if eventHandlingNeeded.is_null()
            || terminateSimulation.is_null()
            || earlyReturn.is_null()
            || lastSuccessfulTime.is_null()
        {
            return Err(i.fail(
                F,
                "eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime must not be null",
            ));
        }
        let result = i.do_step(F, currentCommunicationPoint, communicationStepSize);
        // SAFETY: checked non-null; the importer passes writable locations
        unsafe {
            *eventHandlingNeeded = false;
            *terminateSimulation = false;
            *earlyReturn = false;
            *lastSuccessfulTime = i.time;
        }
        result
    })
}

crate::checked_exports! {
    /// The 75 FMI 3.0 functions, as the standard names them: what the shared
    /// library exports, and nothing else. Each is checked against its
    /// fmi-sys typedef at compile time.
    FUNCTIONS:
    fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
    fmi3GetVersion: fmi3GetVersionTYPE,
    fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE,
    fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE,
    fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
    fmi3FreeInstance: fmi3FreeInstanceTYPE,
    fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
    fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
    fmi3EnterEventMode: fmi3EnterEventModeTYPE,
    fmi3Terminate: fmi3TerminateTYPE,
    fmi3Reset: fmi3ResetTYPE,
    fmi3GetFloat32: fmi3GetFloat32TYPE,
    fmi3GetFloat64: fmi3GetFloat64TYPE,
    fmi3GetInt8: fmi3GetInt8TYPE,
    fmi3GetUInt8: fmi3GetUInt8TYPE,
    fmi3GetInt16: fmi3GetInt16TYPE,
    fmi3GetUInt16: fmi3GetUInt16TYPE,
    fmi3GetInt32: fmi3GetInt32TYPE,
    fmi3GetUInt32: fmi3GetUInt32TYPE,
    fmi3GetInt64: fmi3GetInt64TYPE,
    fmi3GetUInt64: fmi3GetUInt64TYPE,
    fmi3GetBoolean: fmi3GetBooleanTYPE,
    fmi3GetString: fmi3GetStringTYPE,
    fmi3GetBinary: fmi3GetBinaryTYPE,
    fmi3GetClock: fmi3GetClockTYPE,
    fmi3SetFloat32: fmi3SetFloat32TYPE,
    fmi3SetFloat64: fmi3SetFloat64TYPE,
    fmi3SetInt8: fmi3SetInt8TYPE,
    fmi3SetUInt8: fmi3SetUInt8TYPE,
    fmi3SetInt16: fmi3SetInt16TYPE,
    fmi3SetUInt16: fmi3SetUInt16TYPE,
    fmi3SetInt32: fmi3SetInt32TYPE,
    fmi3SetUInt32: fmi3SetUInt32TYPE,
    fmi3SetInt64: fmi3SetInt64TYPE,
    fmi3SetUInt64: fmi3SetUInt64TYPE,
    fmi3SetBoolean: fmi3SetBooleanTYPE,
    fmi3SetString: fmi3SetStringTYPE,
    fmi3SetBinary: fmi3SetBinaryTYPE,
    fmi3SetClock: fmi3SetClockTYPE,
    fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
    fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
    fmi3GetFMUState: fmi3GetFMUStateTYPE,
    fmi3SetFMUState: fmi3SetFMUStateTYPE,
    fmi3FreeFMUState: fmi3FreeFMUStateTYPE,
    fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
    fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE,
    fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
    fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
    fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
    fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
    fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
    fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
    fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
    fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
    fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
    fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
    fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
    fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
    fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
    fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
    fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
    fmi3SetTime: fmi3SetTimeTYPE,
    fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
    fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
    fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
    fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
    fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
    fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
    fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
    fmi3EnterStepMode: fmi3EnterStepModeTYPE,
    fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
    fmi3DoStep: fmi3DoStepTYPE,
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
}
