//! One FMU instance, whichever FMI version drives it: the state machine, the
//! values, logging, and the rules of which variable may be set or read when.
//! The front ends ([`crate::fmi2`], [`crate::fmi3`]) translate arguments and
//! statuses; every rule lives here, once.

use crate::model::{Described, Model, ModelError, Notice, Values};
use crate::numbers::Human;
use crate::status::{Failure, Logger, Outcome, Status};
use crate::table::{Causality, Kind, Table, VarSpec, Variability};
use crate::LOG_CATEGORIES;

/// The co-simulation states this implementation has. FMI 2.0 and 3.0 name
/// them differently (FMI 3.0's Step Mode is FMI 2.0's stepComplete); the
/// FMUs declare no event mode, no structural parameters and no clocks, so
/// no other FMI 3.0 state is ever entered.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Phase {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

/// Which FMI version an instance serves: it names the functions in messages
/// and tags FMU states, which are not exchangeable between versions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Interface {
    Fmi2,
    Fmi3,
}

/// Every call that the state machine governs, with the states it is allowed
/// in. FMI 2.0 section 4.2.4 and FMI 3.0 section 4.2 (co-simulation) give
/// the same answer for the states these FMUs have; `SetupExperiment` and
/// `GetStatus` exist in FMI 2.0 only (FMI 3.0's `fmi3EnterInitializationMode`
/// takes the experiment).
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

/// Which integer-valued variables a getter or setter accepts: FMI 2.0's
/// `fmi2GetInteger` serves Integer and Enumeration variables alike; FMI 3.0
/// has `fmi3GetInt32` for Int32 and `fmi3GetInt64` for Enumeration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Integers {
    IntegerOrEnumeration,
    Integer,
    Enumeration,
}

impl Integers {
    fn accepts(self, kind: &Kind) -> bool {
        matches!(
            (self, kind),
            (
                Integers::IntegerOrEnumeration | Integers::Integer,
                Kind::Integer { .. }
            ) | (
                Integers::IntegerOrEnumeration | Integers::Enumeration,
                Kind::Enumeration { .. }
            )
        )
    }

    fn name(self) -> &'static str {
        match self {
            Integers::IntegerOrEnumeration => "an Integer or Enumeration",
            Integers::Integer => "an integer",
            Integers::Enumeration => "an Enumeration",
        }
    }
}

pub const MAGIC: u64 = 0x7461_6e6b_696d_7032; // "tankimp2"

pub struct Instance {
    pub magic: u64,
    pub interface: Interface,
    logger: Box<dyn Logger>,
    logging_on: bool,
    enabled: Vec<bool>,
    pub table: &'static Table,
    /// The model's GUID (FMI 2.0) or instantiation token (FMI 3.0).
    pub token: &'static str,
    pub model: Box<dyn Model>,
    pub values: Values,
    pub phase: Phase,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    outputs_stale: bool,
    /// The master read an output since the inputs last changed.
    outputs_read: bool,
}

impl Instance {
    pub fn new(
        interface: Interface,
        logger: Box<dyn Logger>,
        logging_on: bool,
        described: &'static Described,
    ) -> Self {
        Self {
            magic: MAGIC,
            interface,
            logger,
            logging_on,
            enabled: vec![true; LOG_CATEGORIES.len()],
            token: match interface {
                Interface::Fmi2 => &described.guid,
                Interface::Fmi3 => &described.token,
            },
            table: &described.table,
            model: (described.create)(),
            values: Values::start(&described.table),
            phase: Phase::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs_stale: true,
            outputs_read: false,
        }
    }

    /// `fmi2` or `fmi3`, for messages that name a function.
    pub fn prefix(&self) -> &'static str {
        match self.interface {
            Interface::Fmi2 => "fmi2",
            Interface::Fmi3 => "fmi3",
        }
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        let always = status != Status::Ok; // errors and warnings always reach the importer
        let enabled = self.logging_on
            && LOG_CATEGORIES
                .iter()
                .position(|(c, _)| *c == category)
                .is_some_and(|i| self.enabled[i]);
        if always || enabled {
            self.logger.log(status, category, message);
        }
    }

    /// Logs an error and returns it. The instance then enters the error
    /// state: the front end makes that transition for every call that
    /// returns an error, refused or failed alike (FMI 2.0 2.1.3, FMI 3.0 2.2.3).
    pub fn fail(&self, function: &str, message: impl AsRef<str>) -> Failure {
        self.log(
            Status::Error,
            "logStatusError",
            &format!("{function}: {}", message.as_ref()),
        );
        Failure(Status::Error)
    }

    /// An error when `call` is not allowed now.
    pub fn check_phase(&self, function: &str, call: Call) -> Outcome {
        let p = self.prefix();
        if self.phase == Phase::Fatal {
            return Err(self.fail(
                function,
                format!("the instance is in the fatal state; only {p}FreeInstance is allowed"),
            ));
        }
        if !call.allowed().contains(&self.phase) {
            let hint = if self.phase == Phase::Error {
                match self.interface {
                    Interface::Fmi2 => "; an earlier call returned fmi2Error: fmi2Reset or fmi2SetFMUstate leaves the error state",
                    Interface::Fmi3 => "; an earlier call returned fmi3Error: fmi3Reset or fmi3SetFMUState leaves the error state",
                }
            } else {
                ""
            };
            return Err(self.fail(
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

    pub fn set_debug_logging(
        &mut self,
        function: &str,
        on: bool,
        categories: &[String],
    ) -> Outcome {
        self.check_phase(function, Call::SetDebugLogging)?;
        if let Some(bad) = categories
            .iter()
            .find(|c| !LOG_CATEGORIES.iter().any(|(k, _)| k == c))
        {
            let known: Vec<_> = LOG_CATEGORIES.iter().map(|(k, _)| *k).collect();
            return Err(self.fail(
                function,
                format!("unknown log category '{bad}' (known: {known:?})"),
            ));
        }
        self.logging_on = on;
        for (i, (k, _)) in LOG_CATEGORIES.iter().enumerate() {
            if categories.is_empty() || categories.iter().any(|c| c == k) {
                self.enabled[i] = on;
            }
        }
        Ok(())
    }

    fn spec(&self, function: &str, vr: u32) -> Outcome<&'static VarSpec> {
        self.table.get(vr).ok_or_else(|| {
            self.fail(
                function,
                format!(
                    "unknown value reference {vr} (this model has 0..{})",
                    self.table.variables.len()
                ),
            )
        })
    }

    /// May `spec` be set now?
    fn settable(&self, function: &str, spec: &VarSpec) -> Outcome {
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
            Err(self.fail(function, format!("{}: {what}", spec.name)))
        }
    }

    /// Brings the outputs up to date with the current inputs.
    pub fn refresh(&mut self, function: &str) -> Outcome {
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
            Err(ModelError(m)) => Err(self.fail(function, m)),
        }
    }

    /// An error unless scalar `vr` exists and is a Real.
    pub fn real_to_get(&self, function: &str, vr: u32) -> Outcome {
        let spec = self.spec(function, vr)?;
        if !spec.is_real() {
            let what = match self.interface {
                Interface::Fmi2 => "is not a Real",
                Interface::Fmi3 => "is not a Float64",
            };
            return Err(self.fail(
                function,
                format!("{} (value reference {vr}) {what}", spec.name),
            ));
        }
        Ok(())
    }

    /// An error unless scalar `vr` exists and is one of `which`.
    pub fn int_to_get(&self, function: &str, vr: u32, which: Integers) -> Outcome {
        let spec = self.spec(function, vr)?;
        if !which.accepts(&spec.kind) {
            return Err(self.fail(
                function,
                format!(
                    "{} (value reference {vr}) is not {}",
                    spec.name,
                    which.name()
                ),
            ));
        }
        Ok(())
    }

    /// An error unless `x` may be set on scalar `vr` now: a Real, settable in
    /// this state, finite (or an allowed infinity) and within its bounds.
    pub fn real_to_set(&self, function: &str, vr: u32, x: f64) -> Outcome {
        let spec = self.spec(function, vr)?;
        let Kind::Real { allow_infinite, .. } = spec.kind else {
            self.real_to_get(function, vr)?; // names the type
            unreachable!("real_to_get refuses a non-Real");
        };
        self.settable(function, spec)?;
        if !(x.is_finite() || (allow_infinite && !x.is_nan())) {
            return Err(self.fail(
                function,
                format!("{} = {x} rejected: the value must be finite", spec.name),
            ));
        }
        if let Some((lo, hi)) = spec.bounds() {
            if !(lo..=hi).contains(&x) {
                return Err(self.fail(
                    function,
                    format!(
                        "{} = {} rejected: outside [{}, {}]",
                        spec.name,
                        Human(x),
                        Human(lo),
                        Human(hi)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// As [`Instance::real_to_set`] for an integer-valued variable.
    pub fn int_to_set(&self, function: &str, vr: u32, x: i64, which: Integers) -> Outcome {
        self.int_to_get(function, vr, which)?;
        let spec = self.spec(function, vr)?;
        let range = match &spec.kind {
            Kind::Integer { min, max, .. } => (
                i64::from(min.unwrap_or(i32::MIN)),
                i64::from(max.unwrap_or(i32::MAX)),
            ),
            Kind::Enumeration { type_index, .. } => {
                (1, self.table.enums[*type_index].items.len() as i64)
            }
            Kind::Real { .. } => unreachable!("int_to_get refuses a Real"),
        };
        self.settable(function, spec)?;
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
            return Err(self.fail(
                function,
                format!(
                    "{} = {x} rejected: outside [{}, {}]{extra}",
                    spec.name, range.0, range.1
                ),
            ));
        }
        Ok(())
    }

    /// Reads Reals: all checked first, outputs brought up to date, then copied.
    pub fn get_reals<I>(&mut self, function: &str, vrs: I, out: &mut [f64]) -> Outcome
    where
        I: Iterator<Item = u32> + Clone,
    {
        self.check_phase(function, Call::Get)?;
        for vr in vrs.clone() {
            self.real_to_get(function, vr)?;
        }
        self.refresh(function)?;
        for (o, vr) in out.iter_mut().zip(vrs) {
            *o = self.values.reals[vr as usize];
            let output = self
                .table
                .get(vr)
                .is_some_and(|spec| spec.causality == Causality::Output);
            self.outputs_read |= output;
        }
        Ok(())
    }

    /// Reads integers or enumerations (never stale: no output is an integer).
    pub fn get_ints<I, T>(
        &mut self,
        function: &str,
        vrs: I,
        which: Integers,
        out: &mut [T],
    ) -> Outcome
    where
        I: Iterator<Item = u32> + Clone,
        T: From<i32>,
    {
        self.check_phase(function, Call::Get)?;
        for vr in vrs.clone() {
            self.int_to_get(function, vr, which)?;
        }
        for (o, vr) in out.iter_mut().zip(vrs) {
            *o = T::from(self.values.ints[vr as usize]);
        }
        Ok(())
    }

    /// Sets Reals: a rejected call changes nothing.
    pub fn set_reals<I>(&mut self, function: &str, vrs: I, vals: &[f64]) -> Outcome
    where
        I: Iterator<Item = u32> + Clone,
    {
        self.check_phase(function, Call::Set)?;
        for (vr, &x) in vrs.clone().zip(vals) {
            self.real_to_set(function, vr, x)?;
        }
        for (vr, &x) in vrs.zip(vals) {
            self.values.reals[vr as usize] = x;
        }
        self.mark_outputs_stale();
        Ok(())
    }

    /// Sets integers or enumerations: a rejected call changes nothing.
    pub fn set_ints<I, T>(&mut self, function: &str, vrs: I, which: Integers, vals: &[T]) -> Outcome
    where
        I: Iterator<Item = u32> + Clone,
        T: Copy + Into<i64>,
    {
        self.check_phase(function, Call::Set)?;
        for (vr, &x) in vrs.clone().zip(vals) {
            self.int_to_set(function, vr, x.into(), which)?;
        }
        for (vr, &x) in vrs.zip(vals) {
            self.values.ints[vr as usize] = x.into() as i32; // in range: checked above
        }
        self.mark_outputs_stale();
        Ok(())
    }

    /// An error unless a call asking `count` values of a type this model has
    /// none of is empty; `Call::Get` or `Call::Set` decides the states.
    pub fn no_such_type(&self, function: &str, call: Call, count: usize) -> Outcome {
        self.check_phase(function, call)?;
        if count == 0 {
            Ok(())
        } else {
            Err(self.fail(function, "this model has no variables of this type"))
        }
    }

    /// The experiment: start time and optional stop time.
    pub fn setup_experiment(&mut self, function: &str, start: f64, stop: Option<f64>) -> Outcome {
        if !start.is_finite() {
            return Err(self.fail(function, format!("startTime = {start} must be finite")));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(self.fail(
                    function,
                    format!("stopTime = {stop} must be finite and >= startTime = {start}"),
                ));
            }
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        Ok(())
    }

    pub fn enter_initialization(&mut self, function: &str) -> Outcome {
        self.check_phase(function, Call::EnterInitializationMode)?;
        self.phase = Phase::Initialization;
        self.mark_outputs_stale();
        Ok(())
    }

    pub fn exit_initialization(&mut self, function: &str) -> Outcome {
        self.check_phase(function, Call::ExitInitializationMode)?;
        if let Err(ModelError(m)) = self.model.initialize(&self.values, self.start_time) {
            return Err(self.fail(function, m));
        }
        self.phase = Phase::StepComplete;
        self.time = self.start_time;
        self.mark_outputs_stale();
        self.refresh(function)?;
        self.log(
            Status::Ok,
            "logEvents",
            &format!("initialized at t = {}", self.time),
        );
        Ok(())
    }

    pub fn do_step(&mut self, function: &str, t: f64, h: f64) -> Outcome {
        self.check_phase(function, Call::DoStep)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(self.fail(
                function,
                format!("communicationStepSize = {h} must be finite and > 0"),
            ));
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return Err(self.fail(
                function,
                format!(
                    "currentCommunicationPoint = {t} differs from the FMU's time {}",
                    self.time
                ),
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(self.fail(
                    function,
                    format!("the step to {} passes stopTime = {stop}", t + h),
                ));
            }
        }
        // whether the master read the outputs of the inputs it set last: if
        // not, it acts on outputs it read earlier (a Jacobi master)
        let read = !self.outputs_stale && self.outputs_read;
        self.model.before_step(read);
        // the outputs of t are what the master read; commit exactly those
        self.refresh(function)?;
        self.time = t;
        if let Err(ModelError(m)) = self.model.do_step(&mut self.values, t, h) {
            return Err(self.fail(function, m));
        }
        while let Some(notice) = self.model.take_notice() {
            let (status, category, text) = match notice {
                Notice::Info(text) => (Status::Ok, "logEvents", text),
                Notice::Warning(text) => (Status::Warning, "logStatusWarning", text),
            };
            self.log(status, category, &format!("{function}: {text}"));
        }
        self.time = t + h;
        self.mark_outputs_stale();
        Ok(())
    }

    pub fn terminate(&mut self, function: &str) -> Outcome {
        self.check_phase(function, Call::Terminate)?;
        self.refresh(function)?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    pub fn reset(&mut self, function: &str) -> Outcome {
        self.check_phase(function, Call::Reset)?;
        self.model.reset();
        self.values = Values::start(self.table);
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.mark_outputs_stale();
        self.log(Status::Ok, "logEvents", "reset to the instantiated state");
        Ok(())
    }

    /// Inputs, parameters or the state changed: outputs are recomputed before
    /// they are next read or committed.
    pub fn mark_outputs_stale(&mut self) {
        self.outputs_stale = true;
        self.outputs_read = false;
    }
}
