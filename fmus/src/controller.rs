//! `TankImpedanceController`: the controller core as an FMU. Its variables
//! are declared in [`variables`], the words it tells its importer in
//! [`notices`]; this file maps the variables onto the core and back.

mod notices;
mod variables;

use crate::adapter::{choose, restore_state, save_state, Adapter};
use fmi_layer::{Model, ModelError, Notice, Table, Values};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use tank_impedance_core::{
    build_controller, AnyController, ControllerConfig, ControllerKind, ControllerState,
    ForceSensing, RobotModel, Sample, Step, TankParams, TankUpdate, MAX_ACTUATION_DELAY,
};
use tank_impedance_sim::RobotModelSource;
pub use variables::NO_FORCE_LIMIT;
use variables::{table, Vars};

/// The controller FMU's model.
pub struct ControllerFmu<const N: usize> {
    vars: Vars<N>,
    controller: Option<AnyController<N>>,
    /// Where the robot model comes from (read at initialization).
    model_source: RobotModelSource,
    hint: f64,
    last_step: Option<f64>,
    pending: Option<Step<N>>,
    notices: VecDeque<Notice>,
    /// The master was seen reading the outputs after a step before it set
    /// new inputs (a Jacobi master): the plant then holds a force computed
    /// from the previous step's states, which a warning names.
    late_reads: bool,
    /// The parameter `actuation_delay`.
    declared_delay: usize,
    /// The master did not read the outputs of the inputs it set before this
    /// step: the plant holds a force one more sample late.
    late: bool,
    /// No robot model has arrived yet (`Lambda_m` all zero): the output
    /// holds `F_g` and nothing is committed.
    holding: bool,
    /// Told the importer of the hold / of the delay (once each).
    told_hold: bool,
    told_delay: bool,
}

/// The core's actuator limit for the parameter `F_max`: unlimited (infinite)
/// from [`NO_FORCE_LIMIT`] up, so that the default clamps nothing, bit for bit.
fn force_limit(f_max: f64) -> f64 {
    if f_max >= NO_FORCE_LIMIT {
        f64::INFINITY
    } else {
        f_max
    }
}

/// What an initialized controller remembers beyond its parameters.
#[derive(Serialize, Deserialize)]
struct Saved<const N: usize> {
    memory: ControllerState<N>,
    last_step: Option<f64>,
    late_reads: bool,
}

impl<const N: usize> Adapter for ControllerFmu<N> {
    type Vars = Vars<N>;
    fn describe() -> (Table, Vars<N>) {
        table::<N>()
    }
    fn fresh(vars: Vars<N>) -> Self {
        Self {
            vars,
            controller: None,
            model_source: RobotModelSource::Parameters,
            hint: 1e-3,
            last_step: None,
            pending: None,
            notices: VecDeque::new(),
            late_reads: false,
            declared_delay: 0,
            late: false,
            holding: false,
            told_hold: false,
            told_delay: false,
        }
    }
}

impl<const N: usize> ControllerFmu<N> {
    fn config(&self, v: &Values) -> Result<(ControllerKind, ControllerConfig<N>), ModelError> {
        let w = &self.vars;
        let kind = choose::<ControllerKind>(v, w.controller, w.controller_code, "controller")?;
        let cfg = ControllerConfig {
            lambda_c: v.matrix(w.lambda_c),
            d_c: v.matrix(w.d_c),
            k_c: v.matrix(w.k_c),
            robot: RobotModel {
                lambda: v.matrix(w.lambda),
                mu: v.matrix(w.mu),
            },
            tank: TankParams {
                t_max: v.real(w.t_max),
                t_min: v.real(w.t_min),
                t_0: v.real(w.t_0),
            },
            update: choose::<TankUpdate>(v, w.tank_update, w.tank_update_code, "tank_update")?,
            f_max: force_limit(v.real(w.f_max)),
            inertia_floor: v.real(w.inertia_floor),
            h_max: v.real(w.h_max),
            model_error_gain: v.real(w.model_error_gain),
            overdraw_recovery: true,
            force_sensing: choose::<ForceSensing>(
                v,
                w.force_sensing,
                w.force_sensing_code,
                "force_sensing",
            )?,
            actuation_delay: v.int(w.actuation_delay).max(0) as usize,
        };
        Ok((kind, cfg))
    }

    fn sample(&self, v: &Values, t: f64) -> Sample<N> {
        let w = &self.vars;
        Sample {
            t,
            x: v.vector(w.x),
            v: v.vector(w.v),
            f_ext: v.vector(w.f_ext),
            x_d: v.vector(w.x_d),
            v_d: v.vector(w.v_d),
            a_d: v.vector(w.a_d),
            // (22): the constant parts plus the variable parts
            lambda_d: v.matrix(w.lambda_c) + v.matrix(w.lambda_v),
            d_d: v.matrix(w.d_c) + v.matrix(w.d_v),
            k_d: v.matrix(w.k_c) + v.matrix(w.k_v),
            f_g: v.vector(w.f_g),
            robot: match self.model_source {
                RobotModelSource::Parameters => None,
                RobotModelSource::Inputs => Some(RobotModel {
                    lambda: v.matrix(w.lambda_m),
                    mu: v.matrix(w.mu_m),
                }),
            },
        }
    }
}

impl<const N: usize> ControllerFmu<N> {
    /// What the importer is told of the step from `t`, once per event: a
    /// jump of the reference or of the measured state (info), and the tank
    /// falling below `T_min`, with why (warning).
    /// (the instance's fields it needs, not `&mut self`: `o` is read where
    /// the instance keeps it, in its pending slot)
    fn tell(
        notices: &mut VecDeque<Notice>,
        vars: &Vars<N>,
        late_reads: bool,
        values: &Values,
        t: f64,
        o: &Step<N>,
    ) {
        if let (Some(jump), true) = (o.reference_jump(), o.reference_jump_started()) {
            let notice = notices::jump(t, &jump, o.reference_energy());
            notices.push_back(notice);
        }
        if let Some(why) = o.tank_low_started() {
            notices.push_back(notices::low(notices::Low {
                t,
                t_min: values.real(vars.t_min),
                tank: o.tank_energy().unwrap_or(f64::NAN),
                why,
                late_reads,
                model_error_energy: o.model_error_energy(),
            }));
        }
    }
}

impl<const N: usize> Model for ControllerFmu<N> {
    fn initialize(&mut self, values: &Values, _start_time: f64) -> Result<(), ModelError> {
        let (kind, cfg) = self.config(values)?;
        let w = &self.vars;
        let source =
            choose::<RobotModelSource>(values, w.robot_model, w.robot_model_code, "robot_model")?;
        self.controller = Some(build_controller(kind, &cfg)?);
        self.declared_delay = cfg.actuation_delay;
        self.model_source = source;
        self.hint = values.real(self.vars.step_size_hint);
        self.last_step = None;
        self.pending = None;
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values, t: f64) -> Result<(), ModelError> {
        let c = self
            .controller
            .as_ref()
            .ok_or_else(|| ModelError("not initialized".into()))?;
        let horizon = self.last_step.unwrap_or(self.hint);
        let sample = self.sample(values, t);
        if sample
            .robot
            .as_ref()
            .is_some_and(|m| m.lambda.iter().all(|x| *x == 0.0))
        {
            // a master that starts its connectors at 0 (fmpy's SSP loop) has
            // not passed the arm's model on yet: hold gravity compensation
            // and book nothing until it does
            values.set_vector(self.vars.f_tau, &sample.f_g);
            self.holding = true;
            self.pending = None;
            return Ok(());
        }
        self.holding = false;
        // (built in the pending slot: a step is 1.2 kB at N = 7)
        c.evaluate_into(&sample, horizon, &mut self.pending)?;
        let step = self.pending.as_ref().expect("evaluated");
        self.late_reads |= step.repeated_sample();
        self.vars.write(values, step);
        Ok(())
    }

    fn before_step(&mut self, outputs_read: bool) {
        self.late = !outputs_read;
        self.late_reads |= self.late;
        let delay = (self.declared_delay + usize::from(self.late)).min(MAX_ACTUATION_DELAY);
        if let Some(c) = self.controller.as_mut() {
            c.set_actuation_delay(delay);
        }
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        if self.pending.is_none() {
            self.update_outputs(values, t)?;
        }
        if self.holding {
            if !self.told_hold {
                self.told_hold = true;
                self.notices.push_back(notices::holding(t));
            }
            self.last_step = Some(h);
            return Ok(());
        }
        // (read in the pending slot, not moved out of it)
        let step = self.pending.as_ref().expect("evaluated above");
        if step.actuation_delay() > self.declared_delay && !self.told_delay {
            self.told_delay = true;
            let notice = notices::jacobi(t, step.actuation_delay());
            self.notices.push_back(notice);
        }
        Self::tell(
            &mut self.notices,
            &self.vars,
            self.late_reads,
            values,
            t,
            step,
        );
        self.controller.as_mut().expect("initialized").commit(step);
        self.pending = None;
        self.last_step = Some(h);
        Ok(())
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.vars);
    }

    fn take_notice(&mut self) -> Option<Notice> {
        self.notices.pop_front()
    }

    fn save(&self) -> Vec<u8> {
        save_state(self.controller.as_ref().map(|c| Saved::<N> {
            memory: c.state(),
            last_step: self.last_step,
            late_reads: self.late_reads,
        }))
    }

    fn restore(
        &mut self,
        values: &Values,
        start_time: f64,
        bytes: &[u8],
    ) -> Result<(), ModelError> {
        match restore_state::<Saved<N>>("controller", bytes)? {
            Some(saved) => {
                self.initialize(values, start_time)?;
                self.controller
                    .as_mut()
                    .expect("just built")
                    .set_state(saved.memory)
                    .map_err(|e| ModelError(format!("cannot restore the FMU state: {e}")))?;
                self.last_step = saved.last_step;
                self.late_reads = saved.late_reads;
                self.pending = None;
                self.holding = false;
            }
            None => self.reset(),
        }
        Ok(())
    }
}
