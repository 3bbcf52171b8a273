//! What this FMU does not provide, written once each: the functions of the
//! capabilities its XML declares false (model exchange, event mode, clocks,
//! configuration mode, derivatives, per-element dependencies), which always
//! return `fmi3Error` with why, and the getters and setters of the types no
//! model here has, which accept only an empty call. Each is checked against
//! its fmi-sys typedef with the rest (`FUNCTIONS` in the parent module).

use super::{not_provided, with, NO_CLOCKS, NO_CONFIGURATION, NO_EVENT_MODE, NO_MODEL_EXCHANGE};
use crate::instance::Call;
use fmi_sys::fmi3::*;

/// `name(arguments after the instance) => why;`: an export that refuses.
macro_rules! refused {
    ($($name:ident($($arg:ident: $ty:ty),*) => $why:expr;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: not provided by this FMU; always `fmi3Error`, with why.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            not_provided(c, stringify!($name), $why)
        }
    )*};
}

/// `getter, setter: type;`: no model here has variables of `type`. An empty
/// call is fine (in a state that allows it), any value is an error.
macro_rules! no_such_type {
    ($($get:ident, $set:ident: $t:ty;)*) => {$(
        #[doc = concat!("`", stringify!($get), "`: no model here has `", stringify!($t), "` variables; only an empty call succeeds.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            _valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $t,
            _nValues: usize,
        ) -> fmi3Status {
            with(c, |i| i.no_such_type(stringify!($get), Call::Get, nValueReferences))
        }

        #[doc = concat!("`", stringify!($set), "`: as `", stringify!($get), "`.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            _valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $t,
            _nValues: usize,
        ) -> fmi3Status {
            with(c, |i| i.no_such_type(stringify!($set), Call::Set, nValueReferences))
        }
    )*};
}

refused! {
    fmi3EnterEventMode() => NO_EVENT_MODE;
    fmi3GetClock(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _values: *mut fmi3Clock) => NO_CLOCKS;
    fmi3SetClock(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _values: *const fmi3Clock) => NO_CLOCKS;
    fmi3GetNumberOfVariableDependencies(_valueReference: fmi3ValueReference, _nDependencies: *mut usize) => "not provided (providesPerElementDependencies = false; the dependencies are in the modelDescription.xml)";
    fmi3GetVariableDependencies(_dependent: fmi3ValueReference, _elementIndicesOfDependent: *mut usize, _independents: *mut fmi3ValueReference, _elementIndicesOfIndependents: *mut usize, _dependencyKinds: *mut fmi3DependencyKind, _nDependencies: usize) => "not provided (providesPerElementDependencies = false; the dependencies are in the modelDescription.xml)";
    fmi3GetDirectionalDerivative(_unknowns: *const fmi3ValueReference, _nUnknowns: usize, _knowns: *const fmi3ValueReference, _nKnowns: usize, _seed: *const fmi3Float64, _nSeed: usize, _sensitivity: *mut fmi3Float64, _nSensitivity: usize) => "not provided (providesDirectionalDerivatives = false)";
    fmi3GetAdjointDerivative(_unknowns: *const fmi3ValueReference, _nUnknowns: usize, _knowns: *const fmi3ValueReference, _nKnowns: usize, _seed: *const fmi3Float64, _nSeed: usize, _sensitivity: *mut fmi3Float64, _nSensitivity: usize) => "not provided (providesAdjointDerivatives = false)";
    fmi3EnterConfigurationMode() => NO_CONFIGURATION;
    fmi3ExitConfigurationMode() => NO_CONFIGURATION;
    fmi3GetIntervalDecimal(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier) => NO_CLOCKS;
    fmi3GetIntervalFraction(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier) => NO_CLOCKS;
    fmi3GetShiftDecimal(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *mut fmi3Float64) => NO_CLOCKS;
    fmi3GetShiftFraction(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64) => NO_CLOCKS;
    fmi3SetIntervalDecimal(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *const fmi3Float64) => NO_CLOCKS;
    fmi3SetIntervalFraction(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) => NO_CLOCKS;
    fmi3SetShiftDecimal(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *const fmi3Float64) => NO_CLOCKS;
    fmi3SetShiftFraction(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) => NO_CLOCKS;
    fmi3EvaluateDiscreteStates() => "not provided (providesEvaluateDiscreteStates = false)";
    fmi3UpdateDiscreteStates(_discreteStatesNeedUpdate: *mut fmi3Boolean, _terminateSimulation: *mut fmi3Boolean, _nominalsOfContinuousStatesChanged: *mut fmi3Boolean, _valuesOfContinuousStatesChanged: *mut fmi3Boolean, _nextEventTimeDefined: *mut fmi3Boolean, _nextEventTime: *mut fmi3Float64) => NO_EVENT_MODE;
    fmi3EnterContinuousTimeMode() => NO_MODEL_EXCHANGE;
    fmi3CompletedIntegratorStep(_noSetFMUStatePriorToCurrentPoint: fmi3Boolean, _enterEventMode: *mut fmi3Boolean, _terminateSimulation: *mut fmi3Boolean) => NO_MODEL_EXCHANGE;
    fmi3SetTime(_time: fmi3Float64) => NO_MODEL_EXCHANGE;
    fmi3SetContinuousStates(_continuousStates: *const fmi3Float64, _nContinuousStates: usize) => NO_MODEL_EXCHANGE;
    fmi3GetContinuousStateDerivatives(_derivatives: *mut fmi3Float64, _nContinuousStates: usize) => NO_MODEL_EXCHANGE;
    fmi3GetEventIndicators(_eventIndicators: *mut fmi3Float64, _nEventIndicators: usize) => NO_MODEL_EXCHANGE;
    fmi3GetContinuousStates(_continuousStates: *mut fmi3Float64, _nContinuousStates: usize) => NO_MODEL_EXCHANGE;
    fmi3GetNominalsOfContinuousStates(_nominals: *mut fmi3Float64, _nContinuousStates: usize) => NO_MODEL_EXCHANGE;
    fmi3GetNumberOfEventIndicators(_nEventIndicators: *mut usize) => NO_MODEL_EXCHANGE;
    fmi3GetNumberOfContinuousStates(_nContinuousStates: *mut usize) => NO_MODEL_EXCHANGE;
    fmi3EnterStepMode() => "this FMU has no event mode (hasEventMode = false): it is in step mode from fmi3ExitInitializationMode on";
    fmi3GetOutputDerivatives(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64, _nValues: usize) => "no output derivatives (maxOutputDerivativeOrder = 0)";
    fmi3ActivateModelPartition(_clockReference: fmi3ValueReference, _activationTime: fmi3Float64) => "scheduled execution is not provided (this FMU has no clocks)";
}

no_such_type! {
    fmi3GetFloat32, fmi3SetFloat32: fmi3Float32;
    fmi3GetInt8, fmi3SetInt8: fmi3Int8;
    fmi3GetUInt8, fmi3SetUInt8: fmi3UInt8;
    fmi3GetInt16, fmi3SetInt16: fmi3Int16;
    fmi3GetUInt16, fmi3SetUInt16: fmi3UInt16;
    fmi3GetUInt32, fmi3SetUInt32: fmi3UInt32;
    fmi3GetUInt64, fmi3SetUInt64: fmi3UInt64;
    fmi3GetBoolean, fmi3SetBoolean: fmi3Boolean;
    fmi3GetString, fmi3SetString: fmi3String;
}
