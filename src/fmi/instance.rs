//! One FMU instance: the state machine, the values, logging through the
//! importer's callback, and the rules of which variable may be set when.

use super::abi::send_log;
use super::model::{Described, Model, ModelError, Values};
use super::table::{Causality, Kind, Table, VarSpec, Variability};
use super::xml::LOG_CATEGORIES;
use crate::numbers::Human;
use fmi_sys::fmi2::*;
use std::ffi::CString;

/// The FMI 2.0 co-simulation states this implementation has.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

/// Every call that the state machine governs, with the states it is allowed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    SetDebugLogging,
    Get,
    Set,
    GetState,
    SetState,
    DoStep,
    GetStatus,
}

impl Call {
    pub fn allowed(self) -> &'static [Phase] {
        use Phase::*;
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
            Call::ExitInitializationMode => &[Initialization],
            Call::Terminate | Call::DoStep => &[StepComplete],
            Call::Reset | Call::SetDebugLogging => &[
                Instantiated,
                Initialization,
                StepComplete,
                Terminated,
                Error,
            ],
            Call::Get => &[Initialization, StepComplete, Terminated, Error],
            Call::Set => &[Instantiated, Initialization, StepComplete],
            Call::GetState | Call::SetState => &[
                Instantiated,
                Initialization,
                StepComplete,
                Terminated,
                Error,
            ],
            // FMI 2.0 4.2.4: not in error (stepInProgress, stepFailed and
            // stepCanceled never occur: steps are synchronous and never discarded)
            Call::GetStatus => &[StepComplete, Terminated],
        }
    }
}

pub const MAGIC: u64 = 0x7461_6e6b_696d_7032; // "tankimp2"

pub struct Instance {
    pub magic: u64,
    name: CString,
    callbacks: fmi2CallbackFunctions,
    logging_on: bool,
    enabled: Vec<bool>,
    pub table: &'static Table,
    pub guid: &'static str,
    pub model: Box<dyn Model>,
    pub values: Values,
    pub phase: Phase,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    outputs_stale: bool,
}

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;
pub const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

impl Instance {
    pub fn new(
        name: CString,
        callbacks: fmi2CallbackFunctions,
        logging_on: bool,
        described: &'static Described,
    ) -> Self {
        Self {
            magic: MAGIC,
            name,
            callbacks,
            logging_on,
            enabled: vec![true; LOG_CATEGORIES.len()],
            guid: &described.guid,
            table: &described.table,
            model: (described.create)(),
            values: Values::start(&described.table),
            phase: Phase::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs_stale: true,
        }
    }

    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        let always = status != OK; // errors and warnings always reach the importer
        let enabled = self.logging_on
            && LOG_CATEGORIES
                .iter()
                .position(|(c, _)| *c == category)
                .is_some_and(|i| self.enabled[i]);
        if always || enabled {
            send_log(&self.callbacks, &self.name, status, category, message);
        }
    }

    /// Logs an error and returns `fmi2Error`. The instance then enters the
    /// error state: `abi::with` makes that transition for every call that
    /// returns `fmi2Error`, refused or failed alike (FMI 2.0, 2.1.3).
    pub fn error(&self, function: &str, message: impl AsRef<str>) -> fmi2Status {
        self.log(
            ERROR,
            "logStatusError",
            &format!("{function}: {}", message.as_ref()),
        );
        ERROR
    }

    /// `Err(status)` (already logged) when `call` is not allowed now.
    pub fn check_phase(&self, function: &str, call: Call) -> Result<(), fmi2Status> {
        if self.phase == Phase::Fatal {
            return Err(self.error(
                function,
                "the instance is in the fatal state; only fmi2FreeInstance is allowed",
            ));
        }
        if !call.allowed().contains(&self.phase) {
            let hint = if self.phase == Phase::Error {
                "; an earlier call returned fmi2Error: fmi2Reset or fmi2SetFMUstate leaves the error state"
            } else {
                ""
            };
            return Err(self.error(
                function,
                format!(
                    "not allowed in state {:?} (allowed in {:?}){hint}",
                    self.phase,
                    call.allowed()
                ),
            ));
        }
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        if let Some(bad) = categories
            .iter()
            .find(|c| !LOG_CATEGORIES.iter().any(|(k, _)| k == c))
        {
            let known: Vec<_> = LOG_CATEGORIES.iter().map(|(k, _)| *k).collect();
            return self.error(
                "fmi2SetDebugLogging",
                format!("unknown log category '{bad}' (known: {known:?})"),
            );
        }
        self.logging_on = on;
        for (i, (k, _)) in LOG_CATEGORIES.iter().enumerate() {
            if categories.is_empty() || categories.iter().any(|c| c == k) {
                self.enabled[i] = on;
            }
        }
        OK
    }

    fn spec(&self, function: &str, vr: fmi2ValueReference) -> Result<&VarSpec, fmi2Status> {
        self.table.get(vr).ok_or_else(|| {
            self.error(
                function,
                format!(
                    "unknown value reference {vr} (this model has 0..{})",
                    self.table.variables.len()
                ),
            )
        })
    }

    /// May `spec` be set now?
    fn settable(&self, function: &str, spec: &VarSpec) -> Result<(), fmi2Status> {
        let now = self.phase;
        let ok = match (spec.causality, spec.variability) {
            (Causality::Output, _) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, _) => matches!(now, Phase::Instantiated | Phase::Initialization),
        };
        if ok {
            Ok(())
        } else {
            let what = match spec.causality {
                Causality::Output => "an output cannot be set".to_string(),
                _ => format!(
                    "the fixed parameter cannot be set after initialization (state {now:?})"
                ),
            };
            Err(self.error(function, format!("{}: {what}", spec.name)))
        }
    }

    /// Brings the outputs up to date with the current inputs.
    pub fn refresh(&mut self, function: &str) -> Result<(), fmi2Status> {
        if !self.outputs_stale {
            return Ok(());
        }
        let result = match self.phase {
            // initial unknowns: the model is (re)built from the current parameters
            Phase::Initialization => self
                .model
                .initialize(&self.values, self.start_time)
                .and_then(|_| self.model.update_outputs(&mut self.values, self.start_time)),
            Phase::StepComplete => self.model.update_outputs(&mut self.values, self.time),
            // terminated / error: the last computed outputs stay readable
            _ => Ok(()),
        };
        match result {
            Ok(()) => {
                self.outputs_stale = false;
                Ok(())
            }
            Err(ModelError(m)) => Err(self.error(function, m)),
        }
    }

    /// May `vrs` be read now, all being Reals (`real`) or all not?
    fn check_gettable(
        &self,
        function: &str,
        vrs: &[fmi2ValueReference],
        real: bool,
    ) -> Result<(), fmi2Status> {
        self.check_phase(function, Call::Get)?;
        for &vr in vrs {
            let spec = self.spec(function, vr)?;
            if spec.is_real() != real {
                let what = if real { "is not a Real" } else { "is a Real" };
                return Err(self.error(
                    function,
                    format!("{} (value reference {vr}) {what}", spec.name),
                ));
            }
        }
        Ok(())
    }

    pub fn get_reals(&mut self, vrs: &[fmi2ValueReference], out: &mut [f64]) -> fmi2Status {
        const F: &str = "fmi2GetReal";
        if let Err(s) = self.check_gettable(F, vrs, true) {
            return s;
        }
        if let Err(s) = self.refresh(F) {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.reals[vr as usize];
        }
        OK
    }

    pub fn get_ints(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        out: &mut [i32],
    ) -> fmi2Status {
        if let Err(s) = self.check_gettable(function, vrs, false) {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.ints[vr as usize];
        }
        OK
    }

    pub fn set_reals(&mut self, vrs: &[fmi2ValueReference], vals: &[f64]) -> fmi2Status {
        const F: &str = "fmi2SetReal";
        if let Err(s) = self.check_phase(F, Call::Set) {
            return s;
        }
        // check everything first: a rejected call changes nothing
        for (&vr, &x) in vrs.iter().zip(vals) {
            let spec = match self.spec(F, vr) {
                Ok(s) => s,
                Err(st) => return st,
            };
            let Kind::Real { allow_infinite, .. } = spec.kind else {
                return self.error(
                    F,
                    format!("{} (value reference {vr}) is not a Real", spec.name),
                );
            };
            if let Err(st) = self.settable(F, spec) {
                return st;
            }
            if !(x.is_finite() || (allow_infinite && !x.is_nan())) {
                return self.error(
                    F,
                    format!("{} = {x} rejected: the value must be finite", spec.name),
                );
            }
            if let Some((lo, hi)) = spec.bounds() {
                if !(lo..=hi).contains(&x) {
                    return self.error(
                        F,
                        format!(
                            "{} = {} rejected: outside [{}, {}]",
                            spec.name,
                            Human(x),
                            Human(lo),
                            Human(hi)
                        ),
                    );
                }
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.reals[vr as usize] = x;
        }
        self.mark_outputs_stale();
        OK
    }

    pub fn set_ints(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        vals: &[i32],
    ) -> fmi2Status {
        if let Err(s) = self.check_phase(function, Call::Set) {
            return s;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            let spec = match self.spec(function, vr) {
                Ok(s) => s,
                Err(st) => return st,
            };
            let range = match &spec.kind {
                Kind::Real { .. } => {
                    return self.error(
                        function,
                        format!("{} (value reference {vr}) is a Real", spec.name),
                    )
                }
                Kind::Integer { min, max, .. } => {
                    (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX))
                }
                Kind::Enumeration { type_index, .. } => {
                    (1, self.table.enums[*type_index].items.len() as i32)
                }
            };
            if let Err(st) = self.settable(function, spec) {
                return st;
            }
            if !(range.0..=range.1).contains(&x) {
                let extra = match &spec.kind {
                    Kind::Enumeration { type_index, .. } => {
                        let e = &self.table.enums[*type_index];
                        let items: Vec<String> = e
                            .items
                            .iter()
                            .enumerate()
                            .map(|(i, (n, _))| format!("{}={n}", i + 1))
                            .collect();
                        format!(" ({}: {})", e.name, items.join(", "))
                    }
                    _ => String::new(),
                };
                return self.error(
                    function,
                    format!(
                        "{} = {x} rejected: outside [{}, {}]{extra}",
                        spec.name, range.0, range.1
                    ),
                );
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.ints[vr as usize] = x;
        }
        self.mark_outputs_stale();
        OK
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = self.check_phase(F, Call::SetupExperiment) {
            return s;
        }
        if !start.is_finite() {
            return self.error(F, format!("startTime = {start} must be finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.error(
                    F,
                    format!("stopTime = {stop} must be finite and >= startTime = {start}"),
                );
            }
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        OK
    }

    pub fn enter_initialization(&mut self) -> fmi2Status {
        if let Err(s) =
            self.check_phase("fmi2EnterInitializationMode", Call::EnterInitializationMode)
        {
            return s;
        }
        self.phase = Phase::Initialization;
        self.mark_outputs_stale();
        OK
    }

    pub fn exit_initialization(&mut self) -> fmi2Status {
        const F: &str = "fmi2ExitInitializationMode";
        if let Err(s) = self.check_phase(F, Call::ExitInitializationMode) {
            return s;
        }
        if let Err(ModelError(m)) = self.model.initialize(&self.values, self.start_time) {
            return self.error(F, m);
        }
        self.phase = Phase::StepComplete;
        self.time = self.start_time;
        self.mark_outputs_stale();
        if let Err(s) = self.refresh(F) {
            return s;
        }
        self.log(
            OK,
            "logEvents",
            &format!("initialized at t = {}", self.time),
        );
        OK
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        const F: &str = "fmi2DoStep";
        if let Err(s) = self.check_phase(F, Call::DoStep) {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.error(
                F,
                format!("communicationStepSize = {h} must be finite and > 0"),
            );
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return self.error(
                F,
                format!(
                    "currentCommunicationPoint = {t} differs from the FMU's time {}",
                    self.time
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return self.error(F, format!("the step to {} passes stopTime = {stop}", t + h));
            }
        }
        // the outputs of t are what the master read; commit exactly those
        if let Err(s) = self.refresh(F) {
            return s;
        }
        self.time = t;
        if let Err(ModelError(m)) = self.model.do_step(&mut self.values, t, h) {
            return self.error(F, m);
        }
        self.time = t + h;
        self.mark_outputs_stale();
        OK
    }

    pub fn terminate(&mut self) -> fmi2Status {
        if let Err(s) = self.check_phase("fmi2Terminate", Call::Terminate) {
            return s;
        }
        if let Err(s) = self.refresh("fmi2Terminate") {
            return s;
        }
        self.phase = Phase::Terminated;
        OK
    }

    pub fn reset(&mut self) -> fmi2Status {
        if let Err(s) = self.check_phase("fmi2Reset", Call::Reset) {
            return s;
        }
        self.model.reset();
        self.values = Values::start(self.table);
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.mark_outputs_stale();
        self.log(OK, "logEvents", "reset to the instantiated state");
        OK
    }

    /// Inputs, parameters or the state changed: outputs are recomputed before
    /// they are next read or committed.
    pub fn mark_outputs_stale(&mut self) {
        self.outputs_stale = true;
    }
}
