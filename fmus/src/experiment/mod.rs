//! The paper's experiment as a system of three FMUs: which FMU each component
//! is, how they are wired, and what a scenario and a [`RunSpec`] set in each.
//! fmu-build writes it into the SSP package (one parameter set per preset),
//! `tank-impedance plan` prints it (with every run of a study) for the study client, and an FMU
//! master that follows it reproduces the native runner (`sim::run`).

pub mod packages;
mod panda;
mod pose;
mod setting;

use setting::{int, Values, Wiring};

use crate::{ControllerFmu, PlantFmu, ScenarioFmu};
use serde::Serialize;
use tank_impedance_core::Choice;
use tank_impedance_sim::scenario::{keys, Scenario};
use tank_impedance_sim::ConfigError;
use tank_impedance_sim::RunSpec;

/// The components' names in the system (and in SSP parameter names).
pub const SCENARIO: &str = "scenario";
pub const CONTROLLER: &str = "controller";
pub const PLANT: &str = "plant";

/// A parameter's (or a constant input's) value.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Value {
    Real(f64),
    Integer(i32),
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Parameter {
    /// The FMU's variable name (`T_max`, `x[2]`, `Lambda_c[1,1]`).
    pub name: String,
    pub value: Value,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Component {
    pub name: &'static str,
    /// The FMU: `dist/<model_identifier>.fmu`.
    pub model_identifier: String,
    /// Values set before initialization, in the FMU's table order.
    pub parameters: Vec<Parameter>,
}

/// `from` (an output) drives `to` (an input): (component, variable).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Connection {
    pub from: (&'static str, String),
    pub to: (&'static str, String),
}

/// Everything a master needs to run one experiment with the FMUs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Experiment {
    pub t_end: f64,
    pub dt: f64,
    pub dof: usize,
    /// Scenario, controller, plant: the order in which a master that
    /// reproduces the native runner sets inputs (the controller's before the
    /// plant's, since the plant's force is the controller's output).
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
}

/// The signals from the scenario to the controller (eq. 22 and the reference).
const REFERENCE: [&str; 6] = ["x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v"];

impl Experiment {
    /// The experiment `spec` runs on `scenario` with `dof` axes (FMUs exist
    /// for 1 and 3). Refuses what the FMUs cannot do (varying steps, the
    /// controller that assumes an exact model) and values outside a variable's declared range,
    /// naming the variable.
    pub fn new(scenario: &Scenario, spec: RunSpec, dof: usize) -> Result<Self, ConfigError> {
        scenario.validate()?;
        match dof {
            1 => Self::build::<1>(scenario, spec),
            3 => Self::build::<3>(scenario, spec),
            n => Err(ConfigError::new(
                "dof",
                format!("{n}: the FMUs exist for 1 and 3 degrees of freedom"),
            )),
        }
    }

    fn build<const N: usize>(sc: &Scenario, spec: RunSpec) -> Result<Self, ConfigError> {
        if sc.dt_max.is_some() {
            return Err(ConfigError::new(
                "dt_max",
                "varying steps are drawn by the native runner; an FMU master takes fixed steps",
            ));
        }
        if !spec.recovery {
            return Err(ConfigError::new(
                "assume_exact_model",
                "the FMU controller always handles model error and recovers an overdrawn tank; the controller that assumes an exact model is native only",
            ));
        }
        let cfg = sc.controller_config::<N>();
        let sensing = spec.sensing.unwrap_or(cfg.force_sensing);
        // no wall: wall_K = 0 (and the FMU's other start values)
        let wall = sc.wall.unwrap_or(tank_impedance_sim::scenario::WallSpec {
            x: 0.0,
            k: 0.0,
            d: 0.0,
        });
        let imp = &sc.impedance;
        let model = sc.robot_model();
        use Value::{Integer, Real};
        let mut s = Values::new(crate::adapter::table_of::<ScenarioFmu<N>>(), SCENARIO);
        // every key of the source; a new goal only when there is one
        let goal = sc.trajectory.goal_offset != 0.0;
        for key in keys::source_keys() {
            if goal || !keys::GOAL_KEYS.iter().any(|k| k.name == key.name) {
                s.set(
                    key.name,
                    Real((key.get)(sc).expect("the source's keys are not optional")),
                )?;
            }
        }
        s.set("force.kind_code", Integer(sc.force.kind.code()))?;
        s.set("force.seed", Integer(int("force.seed", sc.force.seed)?))?;
        s.set(
            "force.components",
            Integer(int("force.components", sc.force.components)?),
        )?;

        let mut c = Values::new(crate::adapter::table_of::<ControllerFmu<N>>(), CONTROLLER);
        c.set("controller_code", Integer(spec.kind.code()))?;
        c.set("tank_update_code", Integer(spec.update.code()))?;
        c.set("Lambda_c", Real(imp.lambda.constant))?;
        c.set("D_c", Real(imp.damping.constant))?;
        c.set("K_c", Real(imp.stiffness.constant))?;
        c.set("T_max", Real(sc.tank.t_max))?;
        c.set("T_min", Real(sc.tank.t_min))?;
        c.set("T_0", Real(sc.tank.t_0))?;
        c.set("Lambda", Real(model.lambda))?;
        c.set("mu", Real(model.mu))?;
        // unlimited is F_max's start value (NO_FORCE_LIMIT): set only a limit
        if spec.f_max.is_finite() {
            c.set("F_max", Real(spec.f_max))?;
        }
        c.set("inertia_floor", Real(imp.inertia_floor))?;
        c.set("step_size_hint", Real(sc.dt))?;
        c.set("h_max", Real(spec.h_max.unwrap_or(cfg.h_max)))?;
        c.set("model_error_gain", Real(spec.model_error_gain))?;
        c.set("force_sensing_code", Integer(sensing.code()))?;
        c.set("F_g", Real(sc.plant.f_g))?;

        let mut p = Values::new(crate::adapter::table_of::<PlantFmu<N>>(), PLANT);
        p.set("Lambda", Real(sc.plant.lambda))?;
        p.set("mu", Real(sc.plant.mu))?;
        p.set("x0", Real(sc.plant.x0))?;
        p.set("v0", Real(sc.plant.v0))?;
        p.set("F_c", Real(sc.plant.f_c))?;
        p.set("v_s", Real(sc.plant.v_s))?;
        p.set("wall_x", Real(wall.x))?;
        p.set("wall_K", Real(wall.k))?;
        p.set("wall_D", Real(wall.d))?;
        p.set("F_g", Real(sc.plant.f_g))?;

        let mut wiring = Wiring::new([&s, &c, &p]);
        let mut wire = |from, out: &str, to, input: &str| wiring.wire(from, out, to, input);
        for signal in REFERENCE {
            wire(SCENARIO, signal, CONTROLLER, signal);
        }
        // with a wall the controller senses the plant's contact force too
        match sc.wall {
            Some(_) => wire(PLANT, "F_sensed", CONTROLLER, "F_ext"),
            None => wire(SCENARIO, "F_ext", CONTROLLER, "F_ext"),
        }
        wire(PLANT, "x", CONTROLLER, "x");
        wire(PLANT, "v", CONTROLLER, "v");
        wire(CONTROLLER, "F_tau", PLANT, "F_tau");
        wire(SCENARIO, "F_ext", PLANT, "F_ext");
        Ok(Self {
            t_end: sc.t_end,
            dt: sc.dt,
            dof: N,
            connections: wiring.wires,
            components: vec![s.done(), c.done(), p.done()],
        })
    }
}

#[cfg(test)]
mod tests;
