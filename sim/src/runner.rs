//! The sampled-data closed loop, exactly as a co-simulation runs it: at each
//! communication point t_k the controller is evaluated once, its force is held
//! over [t_k, t_k+1), and the plant integrates exactly under it. The external
//! force is sampled and held the same way.

use crate::scenario::{ForceProfile, Scenario};
use crate::ConfigError;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use tank_impedance_core::{
    build_controller, AnyController, Choice, ControllerConfig, ControllerKind, ForceSensing, Plant,
    Sample, Step, TankUpdate, Vector,
};

/// `|e|` beyond this (m) counts as diverged.
pub const DIVERGENCE_LIMIT: f64 = 1000.0;

/// The `--json` summary: exactly these keys.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub controller: String,
    pub scenario: String,
    pub dt: f64,
    pub t_end: f64,
    pub diverged: bool,
    pub t_diverged: Option<f64>,
    pub rms_error: f64,
    pub max_abs_error: f64,
    pub tank_energy_min: Option<f64>,
    pub tank_energy_max: Option<f64>,
    pub tank_energy_final: Option<f64>,
    pub passivity_margin_min: f64,
    /// Why the run diverged (null when it did not).
    pub reason: Option<String>,
    /// Tank energy the plant took beyond what the valve predicted, J, at the end.
    pub model_error_energy: Option<f64>,
    /// Times `T` fell below `T_min` (each one warned once by the FMU).
    pub tank_low_episodes: Option<u64>,
    /// The smallest tank a perfect observer of the port would have booked:
    /// `T` with the port's work taken from the plant's own continuous states
    /// instead of the sampled, held force (they differ only when a wall
    /// changes the force within a step), J.
    pub true_tank_min: Option<f64>,
    /// Energy the reference's jumps added to the error's storage, J, at the
    /// end (docs/controller.md §14).
    pub reference_energy: f64,
    /// Discontinuities of the reference (each told once by the FMU).
    pub reference_jumps: u64,
}

/// A run's summary (with why it stopped early, if it did: `summary.reason`),
/// and diagnostics that are not part of the summary's fixed schema.
#[derive(Clone, Debug, PartialEq)]
pub struct RunResult {
    pub summary: Summary,
    pub samples: usize,
    /// Smallest valve opening seen.
    pub valve_min: f64,
    /// Samples at which the desired inertia was raised to the floor.
    pub inertia_limited: usize,
    /// Largest `|F_tau|` component, N.
    pub max_abs_force: f64,
    /// The sum of `|e|^2` over the samples so far (for the rms).
    sum_sq: f64,
}

impl RunResult {
    /// A run of `kind` on `scenario` (its name) at `dt` until `t_end`,
    /// before its first sample.
    pub fn new(kind: ControllerKind, scenario: &str, dt: f64, t_end: f64) -> Self {
        let has_tank = kind.tank_function().is_some();
        Self {
            summary: Summary {
                controller: kind.name().into(),
                scenario: scenario.into(),
                dt,
                t_end,
                diverged: false,
                t_diverged: None,
                rms_error: 0.0,
                max_abs_error: 0.0,
                tank_energy_min: None,
                tank_energy_max: None,
                tank_energy_final: None,
                passivity_margin_min: f64::INFINITY,
                reason: None,
                model_error_energy: None,
                tank_low_episodes: has_tank.then_some(0),
                true_tank_min: None,
                reference_energy: 0.0,
                reference_jumps: 0,
            },
            samples: 0,
            valve_min: 1.0,
            inertia_limited: 0,
            max_abs_force: 0.0,
            sum_sq: 0.0,
        }
    }

    /// Books one sample's step into the summary and the diagnostics; the
    /// tank energy, when the controller has a tank.
    pub fn record<const N: usize>(&mut self, out: &Step<N>) -> Option<f64> {
        let summary = &mut self.summary;
        self.samples += 1;
        self.sum_sq += out.e().norm_squared();
        summary.max_abs_error = summary.max_abs_error.max(out.e().amax());
        summary.passivity_margin_min = summary.passivity_margin_min.min(out.passivity_margin());
        self.valve_min = self.valve_min.min(out.valve());
        self.inertia_limited += out.inertia_limited() as usize;
        self.max_abs_force = self.max_abs_force.max(out.f_tau().amax());
        summary.reference_energy = out.reference_energy();
        summary.reference_jumps += out.reference_jump_started() as u64;
        // (a controller without a tank counts its episodes as None)
        let tank = out
            .tank_energy()
            .filter(|_| summary.tank_low_episodes.is_some())?;
        summary.tank_energy_min = Some(summary.tank_energy_min.map_or(tank, |m| m.min(tank)));
        summary.tank_energy_max = Some(summary.tank_energy_max.map_or(tank, |m| m.max(tank)));
        summary.tank_energy_final = Some(tank);
        summary.model_error_energy = Some(out.model_error_energy());
        if out.tank_low_started().is_some() {
            *summary.tank_low_episodes.get_or_insert(0) += 1;
        }
        Some(tank)
    }

    /// The run stopped early at `t`, for `reason`.
    pub fn stop(&mut self, t: Option<f64>, reason: String) {
        self.summary.diverged = true;
        self.summary.t_diverged = t;
        self.summary.reason = Some(reason);
    }

    /// The summary's last fields, once the run has ended.
    pub fn finish(mut self) -> Self {
        self.summary.rms_error = (self.sum_sq / self.samples.max(1) as f64).sqrt();
        if !self.summary.passivity_margin_min.is_finite() {
            self.summary.passivity_margin_min = 0.0;
        }
        self
    }
}

/// What to run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSpec {
    pub kind: ControllerKind,
    pub update: TankUpdate,
    pub f_max: f64,
    /// The controllers' `model_error_gain` (1: cancel the measured model error).
    pub model_error_gain: f64,
    /// Override of the `h_max` the controller is told (default: the
    /// scenario's `dt_max`, else 0).
    pub h_max: Option<f64>,
    /// The controllers' `overdraw_recovery`.
    pub recovery: bool,
    /// Override of the scenario's force sensing (held; continuous with a wall).
    pub sensing: Option<ForceSensing>,
    /// How late the plant holds each force, and what the controller is told.
    pub actuation: Actuation,
}

/// How late the plant holds each force: the master's call order and the
/// robot's cycle (docs/controller.md §16).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Actuation {
    /// Samples the plant holds each force late beyond the master's order.
    pub delay: usize,
    /// A Jacobi master (fmpy's SSP loop, libcosim): the plant holds the
    /// force computed from the previous sample, one more sample late.
    pub jacobi: bool,
    /// The delay the controller is told, when not the true one (to measure
    /// a controller that does not know).
    pub told: Option<usize>,
}

impl Actuation {
    /// Samples between the sample a force is computed from and the step it
    /// acts over.
    pub fn samples(&self) -> usize {
        self.delay + usize::from(self.jacobi)
    }

    /// What the controller plans for.
    pub fn told(&self) -> usize {
        self.told.unwrap_or_else(|| self.samples())
    }

    /// The plant's actuator for this timing.
    pub fn actuator<const N: usize>(&self) -> Actuator<N> {
        Actuator {
            queue: std::collections::VecDeque::new(),
            delay: self.samples(),
        }
    }
}

/// The forces on their way to the plant: each is held `delay` steps after
/// the sample it was computed at; before the first arrives the plant holds
/// 0, as a Jacobi master's connectors start.
#[derive(Clone, Debug)]
pub struct Actuator<const N: usize> {
    queue: std::collections::VecDeque<Vector<N>>,
    delay: usize,
}

impl<const N: usize> Actuator<N> {
    /// The controller computed `f` at this sample: the force the plant holds
    /// over the step from it.
    pub fn hold(&mut self, f: &Vector<N>) -> Vector<N> {
        self.queue.push_back(*f);
        if self.queue.len() > self.delay {
            self.queue.pop_front().expect("not empty")
        } else {
            Vector::<N>::zeros()
        }
    }
}

impl RunSpec {
    pub fn new(kind: ControllerKind) -> Self {
        Self {
            kind,
            update: TankUpdate::Exact,
            f_max: f64::INFINITY,
            model_error_gain: ControllerConfig::<1>::DEFAULT_MODEL_ERROR_GAIN,
            h_max: None,
            recovery: true,
            sensing: None,
            actuation: Actuation::default(),
        }
    }

    /// The controller without its model-error handling: assumes its robot
    /// model is exact, plans each step for the previous one, books the force
    /// as held and only closes the valve when the tank is overdrawn (what the
    /// controller was before docs/controller.md §13; for comparisons).
    pub fn assuming_exact_model(self) -> Self {
        Self {
            model_error_gain: 0.0,
            h_max: Some(0.0),
            recovery: false,
            sensing: Some(ForceSensing::Held),
            ..self
        }
    }
}

/// Step lengths of a run: `dt` (the last one shortened to end at `t_end`),
/// or, with `dt_max`, uniform in `[dt, dt_max]` from a seeded stream.
struct Steps {
    dt: f64,
    dt_max: Option<f64>,
    rng: ChaCha8Rng,
    t_end: f64,
    steps: usize,
}

impl Steps {
    fn new(scenario: &Scenario) -> Self {
        Self {
            dt: scenario.dt,
            dt_max: scenario.dt_max.filter(|&m| m > scenario.dt),
            rng: ChaCha8Rng::seed_from_u64(scenario.dt_seed),
            t_end: scenario.t_end,
            steps: step_count(scenario.t_end, scenario.dt),
        }
    }

    /// Length of step `k` starting at `t`, or `None` when the run is over.
    fn next(&mut self, k: usize, t: f64) -> Option<f64> {
        match self.dt_max {
            None => (k < self.steps).then(|| step_length(k, self.steps, self.t_end, self.dt)),
            Some(max) => {
                let left = self.t_end - t;
                if left <= 1e-9 * self.dt {
                    return None;
                }
                let unit = (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
                let h = self.dt + (max - self.dt) * unit;
                Some(if h >= left * (1.0 - 1e-9) { left } else { h })
            }
        }
    }
}

/// Number of communication steps from 0 to `t_end` with step `dt` (the last
/// one shortened when `t_end` is not a multiple of `dt`).
pub fn step_count(t_end: f64, dt: f64) -> usize {
    ((t_end / dt) * (1.0 - 1e-12)).ceil() as usize
}

/// Length of step `k` (0-based) of `steps`: `dt`, except a shorter last step
/// that ends the run at `t_end`. Masters that want to reproduce a native run
/// bit for bit use the same rule (`tank_impedance_study.master`).
pub fn step_length(k: usize, steps: usize, t_end: f64, dt: f64) -> f64 {
    if k + 1 < steps {
        return dt;
    }
    let last = t_end - (steps - 1) as f64 * dt;
    if (last - dt).abs() <= 1e-9 * dt {
        dt
    } else {
        last
    }
}

fn finite<const N: usize>(v: &Vector<N>) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The controller's configuration, the controller and the plant of a run:
/// every check a run makes before its first step.
fn configure<const N: usize>(
    scenario: &Scenario,
    spec: RunSpec,
) -> Result<(ControllerConfig<N>, AnyController<N>, Plant<N>), ConfigError> {
    scenario.validate()?;
    let mut cfg = scenario.controller_config::<N>();
    cfg.update = spec.update;
    cfg.f_max = spec.f_max;
    cfg.model_error_gain = spec.model_error_gain;
    cfg.overdraw_recovery = spec.recovery;
    if let Some(sensing) = spec.sensing {
        cfg.force_sensing = sensing;
    }
    if let Some(h_max) = spec.h_max {
        cfg.h_max = h_max;
    }
    cfg.actuation_delay = spec.actuation.told();
    let controller = build_controller(spec.kind, &cfg)?;
    let plant = Plant::new(
        scenario.plant_params::<N>(),
        Vector::<N>::repeat(scenario.plant.x0),
        Vector::<N>::repeat(scenario.plant.v0),
    )?
    .with_environment(scenario.environment())?;
    Ok((cfg, controller, plant))
}

/// Whether [`run`] would start: the scenario and `spec` pass every check,
/// with `N` axes (the error names the key).
pub fn check<const N: usize>(scenario: &Scenario, spec: RunSpec) -> Result<(), ConfigError> {
    configure::<N>(scenario, spec).map(|_| ())
}

/// Runs `scenario` with `spec` on `N` identical axes; `observe` sees every
/// sample and the controller's output for it.
pub fn run<const N: usize>(
    scenario: &Scenario,
    scenario_name: &str,
    spec: RunSpec,
    mut observe: impl FnMut(&Sample<N>, &Step<N>),
) -> Result<RunResult, ConfigError> {
    let (cfg, mut controller, mut plant) = configure::<N>(scenario, spec)?;
    let sensed_contact = scenario.wall.is_some();
    let force = ForceProfile::new(&scenario.force, N);
    let (dt, t_end) = (scenario.dt, scenario.t_end);
    let mut steps = Steps::new(scenario);

    let has_tank = spec.kind.tank_function().is_some();
    let mut result = RunResult::new(spec.kind, scenario_name, dt, t_end);
    // time is the running sum of the steps, as in a co-simulation master
    let mut t = 0.0;
    // what the port did according to the plant's states, less what the
    // controller booked from the held force (the true tank's correction)
    let mut port_correction = 0.0;
    // the port's true work over the step that ended, and the sensed force and
    // error at its start
    let mut last_step: Option<(f64, Vector<N>, Vector<N>)> = None;
    let sensing = cfg.force_sensing;
    let mut previous_step = dt;
    let mut actuator = spec.actuation.actuator::<N>();
    for k in 0.. {
        let h = steps.next(k, t);
        let mut sample = scenario.sample::<N>(t, plant.x, plant.v, &force);
        let applied = sample.f_ext;
        if sensed_contact {
            sample.f_ext += plant.contact_force();
        }
        // a master that varies its steps cannot tell the FMU the next one:
        // the controller plans for the previous step (and h_max)
        let horizon = if scenario.dt_max.is_some() {
            previous_step
        } else {
            h.unwrap_or(previous_step)
        };
        let step = match controller.evaluate(&sample, horizon) {
            Ok(step) => step,
            Err(err) => {
                result.stop(Some(t), err.to_string());
                break;
            }
        };
        let out = &step;
        if let Some((true_port, f_before, e_before)) = last_step.take() {
            let booked = sensing
                .mean(&f_before, &sample.f_ext)
                .dot(&(out.e() - e_before));
            port_correction += true_port - booked;
        }
        observe(&sample, &step);
        if let Some(tank) = result.record(out) {
            let true_tank = tank + port_correction;
            let min = &mut result.summary.true_tank_min;
            *min = Some(min.map_or(true_tank, |m| m.min(true_tank)));
        }
        let all_finite = finite(out.e())
            && finite(out.f_tau())
            && finite(&sample.x)
            && finite(&sample.v)
            && out.passivity_margin().is_finite()
            && out.tank_energy().is_none_or(f64::is_finite);
        if !all_finite || out.e().amax() > DIVERGENCE_LIMIT {
            let reason = if all_finite {
                format!(
                    "|e| = {:.4e} m exceeds {DIVERGENCE_LIMIT} m at t = {t} s",
                    out.e().amax()
                )
            } else {
                format!("a state or output became non-finite at t = {t} s")
            };
            result.stop(Some(t), reason);
            break;
        }
        let Some(h) = h else { break };
        let port_before = plant.work.external + plant.work.contact;
        let (xd_before, vd_before, _) = scenario.trajectory.at(t);
        plant.step(&actuator.hold(out.f_tau()), &applied, h);
        controller.commit(&step);
        if has_tank {
            let (xd_after, vd_after, _) = scenario.trajectory.at(t + h);
            let dx_d = Vector::<N>::repeat(xd_after - xd_before);
            let v_d_mean = Vector::<N>::repeat(0.5 * (vd_before + vd_after));
            let true_port = plant.work.external + plant.work.contact
                - port_before
                - applied.dot(&dx_d)
                - plant.work.contact_impulse.dot(&v_d_mean);
            last_step = Some((true_port, sample.f_ext, *out.e()));
        }
        previous_step = h;
        t += h;
    }
    Ok(result.finish())
}
