//! What the FMI 2.0 standard allows, transcribed from the standard itself and
//! not from the library: the table "allowed function calls in the respective
//! states" of section 4.2.4 (State Machine of Calling Sequence from Master to
//! Slave, FMI 2.0.x co-simulation), its footnotes 1-8, and the meaning of the
//! status codes in section 2.1.3.
//!
//! Readings taken where the standard leaves room (docs/robustness.md, "The
//! oracle's readings"):
//! - **Every `fmi2Error` enters `error`.** 2.1.3: "fmi2Error – the FMU
//!   encountered an error. The simulation cannot be continued with this FMU
//!   instance", and the state machine's figure leaves every state on fmi2Error.
//!   So after any call that returned `fmi2Error` (a refused argument or call
//!   order as much as a failed computation) only the `error` column holds,
//!   until `fmi2Reset` or `fmi2SetFMUstate`.
//! - **`fmi2Fatal` enters `fatal`**, where the column is empty: "It is not
//!   possible to call any other function for any of the FMU instances".
//!   `fmi2FreeInstance` returns nothing, so the oracle cannot check it there.
//! - A call the table does not allow, or a value outside the variable's
//!   declared `min`/`max`, an unknown value reference, a variable of another
//!   base type (2.1.7: "the function has to return with an error"), a null
//!   pointer where a value is needed: `fmi2Error`.
//! - Two extensions beyond the table, each needed by an importer in the
//!   tests: inputs may be set in `instantiated` (fmpy's
//!   `settable_in_instantiated` does so, though the text of *instantiated*
//!   excludes inputs), and every variable may be read in Initialization Mode
//!   (libcosim reads every variable it exposes there; footnote 2 names only
//!   outputs and InitialUnknowns). Both are listed in [`EXTENSIONS`].
//! - `stepInProgress`, `stepFailed` and `stepCanceled` are reachable only
//!   through `fmi2Pending` or `fmi2Discard` from `fmi2DoStep`, which an FMU
//!   with `canRunAsynchronuously = false` and no early return does not give;
//!   the oracle keeps their columns and treats `fmi2Discard` from `fmi2DoStep`
//!   as entering `stepFailed`.

/// The states of the co-simulation state machine (the table's columns).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum State {
    StartEnd,
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

use State::*;

/// The columns in the order the standard prints them.
pub const COLUMNS: [State; 10] = [
    StartEnd,
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
];

/// A cell of the table: not allowed, allowed, or allowed under a footnote.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cell {
    No,
    Yes,
    /// The footnote's number (1, 2, 3, 6, 7, 8).
    Note(u8),
}

/// One row per function, cells in [`COLUMNS`] order, exactly as printed.
pub const TABLE: &[(&str, &str)] = &[
    //                                 s/e  inst init  cmpl prog fail canc term err fatal
    (
        "fmi2GetTypesPlatform",
        "x    x    x    x    x    x    x    x    x    -",
    ),
    (
        "fmi2GetVersion",
        "x    x    x    x    x    x    x    x    x    -",
    ),
    (
        "fmi2SetDebugLogging",
        "-    x    x    x    x    x    x    x    x    -",
    ),
    (
        "fmi2Instantiate",
        "x    -    -    -    -    -    -    -    -    -",
    ),
    (
        "fmi2FreeInstance",
        "-    x    x    x    -    x    x    x    x    -",
    ),
    (
        "fmi2SetupExperiment",
        "-    x    -    -    -    -    -    -    -    -",
    ),
    (
        "fmi2EnterInitializationMode",
        "-    x    -    -    -    -    -    -    -    -",
    ),
    (
        "fmi2ExitInitializationMode",
        "-    -    x    -    -    -    -    -    -    -",
    ),
    (
        "fmi2Terminate",
        "-    -    -    x    -    x    -    -    -    -",
    ),
    (
        "fmi2Reset",
        "-    x    x    x    -    x    x    x    x    -",
    ),
    (
        "fmi2GetReal",
        "-    -    2    x    -    8    7    x    7    -",
    ),
    (
        "fmi2GetInteger",
        "-    -    2    x    -    8    7    x    7    -",
    ),
    (
        "fmi2GetBoolean",
        "-    -    2    x    -    8    7    x    7    -",
    ),
    (
        "fmi2GetString",
        "-    -    2    x    -    8    7    x    7    -",
    ),
    (
        "fmi2SetReal",
        "-    1    3    6    -    -    -    -    -    -",
    ),
    (
        "fmi2SetInteger",
        "-    1    3    6    -    -    -    -    -    -",
    ),
    (
        "fmi2SetBoolean",
        "-    1    3    6    -    -    -    -    -    -",
    ),
    (
        "fmi2SetString",
        "-    1    3    6    -    -    -    -    -    -",
    ),
    (
        "fmi2GetFMUstate",
        "-    x    x    x    -    8    7    x    7    -",
    ),
    (
        "fmi2SetFMUstate",
        "-    x    x    x    -    x    x    x    x    -",
    ),
    (
        "fmi2FreeFMUstate",
        "-    x    x    x    -    x    x    x    x    -",
    ),
    (
        "fmi2SerializedFMUstateSize",
        "-    x    x    x    -    x    x    x    x    -",
    ),
    (
        "fmi2SerializeFMUstate",
        "-    x    x    x    -    x    x    x    x    -",
    ),
    (
        "fmi2DeSerializeFMUstate",
        "-    x    x    x    -    x    x    x    x    -",
    ),
    (
        "fmi2GetDirectionalDerivative",
        "-    -    x    x    -    8    7    x    7    -",
    ),
    (
        "fmi2SetRealInputDerivatives",
        "-    x    x    x    -    -    -    -    -    -",
    ),
    (
        "fmi2GetRealOutputDerivatives",
        "-    -    -    x    -    8    x    x    7    -",
    ),
    (
        "fmi2DoStep",
        "-    -    -    x    -    -    -    -    -    -",
    ),
    (
        "fmi2CancelStep",
        "-    -    -    -    x    -    -    -    -    -",
    ),
    (
        "fmi2GetStatus",
        "-    -    -    x    x    x    -    x    -    -",
    ),
    (
        "fmi2GetRealStatus",
        "-    -    -    x    x    x    -    x    -    -",
    ),
    (
        "fmi2GetIntegerStatus",
        "-    -    -    x    x    x    -    x    -    -",
    ),
    (
        "fmi2GetBooleanStatus",
        "-    -    -    x    x    x    -    x    -    -",
    ),
    (
        "fmi2GetStringStatus",
        "-    -    -    x    x    x    -    x    -    -",
    ),
];

/// Beyond the table, what this oracle accepts because an importer in the
/// tests relies on it (see the module documentation).
pub const EXTENSIONS: &[(&str, State, &str)] = &[
    (
        "fmi2SetReal",
        Instantiated,
        "inputs: fmpy sets input start values before initialization",
    ),
    (
        "fmi2SetInteger",
        Instantiated,
        "inputs: fmpy sets input start values before initialization",
    ),
    (
        "fmi2GetReal",
        InitializationMode,
        "any variable: libcosim reads every exposed variable there",
    ),
    (
        "fmi2GetInteger",
        InitializationMode,
        "any variable: libcosim reads every exposed variable there",
    ),
];

/// The cell of `function` in `state`.
pub fn cell(function: &str, state: State) -> Cell {
    let (_, row) = TABLE
        .iter()
        .find(|(f, _)| *f == function)
        .unwrap_or_else(|| panic!("{function} is not in the table"));
    let col = COLUMNS.iter().position(|&s| s == state).expect("a column");
    match row.split_whitespace().nth(col).expect("ten cells") {
        "x" => Cell::Yes,
        "-" => Cell::No,
        n => Cell::Note(n.parse().expect("a footnote number")),
    }
}

/// Whether `function` may be called in `state` at all (footnotes count as
/// allowed; which variables they admit is [`crate::oracle`]'s business).
pub fn allowed(function: &str, state: State) -> bool {
    cell(function, state) != Cell::No
}

/// The state after a call that was made in `state` and returned `status`
/// (section 2.1.3 and the figure of 4.2.4), given the state the call leads
/// to when it succeeds.
pub fn next_state(state: State, status: u32, on_success: State) -> State {
    match status {
        0 | 1 => on_success, // fmi2OK, fmi2Warning
        2 => StepFailed,     // fmi2Discard (only fmi2DoStep may return it here)
        3 => Error,
        4 => Fatal,
        _ => state, // fmi2Pending: never returned by a synchronous FMU
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_has_ten_cells_and_the_34_functions_are_there() {
        assert_eq!(TABLE.len(), 34);
        for (f, row) in TABLE {
            assert_eq!(row.split_whitespace().count(), 10, "{f}");
        }
    }

    #[test]
    fn the_cells_the_library_once_got_wrong() {
        // fmi2GetStatus is not allowed in error (the library allowed it)
        assert!(!allowed("fmi2GetStatus", Error));
        assert!(allowed("fmi2GetStatus", Terminated));
        assert_eq!(cell("fmi2GetReal", Error), Cell::Note(7));
        assert!(!allowed("fmi2FreeInstance", StepInProgress));
        assert!(!allowed("fmi2Terminate", Error));
    }
}
