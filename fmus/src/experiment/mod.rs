//! The paper's experiment as a system of three FMUs: which FMU each component
//! is, how they are wired, and what a scenario and a [`RunSpec`] set in each.
//! fmu-build writes it into the SSP package (one parameter set per preset),
//! `tank-impedance plan` prints it (with every run of a study) for the study client, and an FMU
//! master that follows it reproduces the native runner (`sim::run`).

mod panda;

use crate::{ControllerFmu, PlantFmu, ScenarioFmu};
use fmi_layer::{Causality, Kind, Table};
use serde::Serialize;
use tank_impedance_core::Choice;
use tank_impedance_sim::scenario::Scenario;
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
        let model = sc.model.unwrap_or(tank_impedance_sim::scenario::Model {
            lambda: sc.plant.lambda,
            mu: sc.plant.mu,
        });
        use Value::{Integer, Real};
        let mut s = Values::new(crate::adapter::table_of::<ScenarioFmu<N>>(), SCENARIO, N);
        s.set("trajectory.amplitude", Real(sc.trajectory.amplitude))?;
        s.set("trajectory.omega", Real(sc.trajectory.omega))?;
        if sc.trajectory.goal_offset != 0.0 {
            s.set("trajectory.goal_offset", Real(sc.trajectory.goal_offset))?;
            s.set("trajectory.goal_time", Real(sc.trajectory.goal_time))?;
        }
        for (key, sched) in [
            ("Lambda", imp.lambda),
            ("D", imp.damping),
            ("K", imp.stiffness),
        ] {
            s.set(&format!("impedance.{key}.constant"), Real(sched.constant))?;
            s.set(&format!("impedance.{key}.amplitude"), Real(sched.amplitude))?;
            s.set(&format!("impedance.{key}.omega"), Real(sched.omega))?;
        }
        s.set("force.kind_code", Integer(sc.force.kind.code()))?;
        s.set("force.magnitude", Real(sc.force.magnitude))?;
        s.set("force.time", Real(sc.force.time))?;
        s.set("force.bandwidth", Real(sc.force.bandwidth))?;
        s.set("force.seed", Integer(int("force.seed", sc.force.seed)?))?;
        s.set(
            "force.components",
            Integer(int("force.components", sc.force.components)?),
        )?;

        let mut c = Values::new(
            crate::adapter::table_of::<ControllerFmu<N>>(),
            CONTROLLER,
            N,
        );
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

        let mut p = Values::new(crate::adapter::table_of::<PlantFmu<N>>(), PLANT, N);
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

        let mut wiring = Wiring::new(N, [&s, &c, &p]);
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

/// The connections of an experiment, each entry of a vector or matrix
/// signal wired to the same entry of the input.
struct Wiring<'a> {
    n: usize,
    values: [&'a Values; 3],
    wires: Vec<Connection>,
}

impl<'a> Wiring<'a> {
    fn new(n: usize, values: [&'a Values; 3]) -> Self {
        Self {
            n,
            values,
            wires: Vec::new(),
        }
    }

    fn table(&self, component: &str) -> &Table {
        let v = self.values.iter().find(|v| v.component == component);
        &v.expect("one of the experiment's components").table
    }

    fn wire(&mut self, from: &'static str, out: &str, to: &'static str, input: &str) {
        let outs = names(self.table(from), out, self.n);
        let ins = names(self.table(to), input, self.n);
        assert_eq!(outs.len(), ins.len(), "{from}.{out} -> {to}.{input}");
        for (a, b) in outs.into_iter().zip(ins) {
            self.wires.push(Connection {
                from: (from, a),
                to: (to, b),
            });
        }
    }
}

fn int(key: &str, v: impl TryInto<i32> + Copy + std::fmt::Display) -> Result<i32, ConfigError> {
    v.try_into()
        .map_err(|_| ConfigError::new(key, format!("{v} does not fit an FMU Integer")))
}

/// The scalar variables of `base` in `table`: `base` itself, or
/// `base[1]`..`base[N]`, or `base[1,1]`..`base[N,N]` row by row.
fn names(table: &Table, base: &str, n: usize) -> Vec<String> {
    let has = |name: &str| table.variables.iter().any(|v| v.name == name);
    if has(base) {
        vec![base.to_string()]
    } else if has(&format!("{base}[1]")) {
        (1..=n).map(|i| format!("{base}[{i}]")).collect()
    } else if has(&format!("{base}[1,1]")) {
        (1..=n)
            .flat_map(|i| (1..=n).map(move |j| format!("{base}[{i},{j}]")))
            .collect()
    } else {
        vec![base.to_string()] // not a variable: the caller's check names it
    }
}

/// A component's values as they are set, checked against its table.
struct Values {
    table: Table,
    component: &'static str,
    n: usize,
    set: Vec<Parameter>,
}

impl Values {
    fn new(table: Table, component: &'static str, n: usize) -> Self {
        Self {
            table,
            component,
            n,
            set: Vec::new(),
        }
    }

    /// Sets `base` on every axis: a vector's every entry, a matrix's
    /// diagonal (its other entries 0).
    fn set(&mut self, base: &str, value: Value) -> Result<(), ConfigError> {
        for name in names(&self.table, base, self.n) {
            let off_diagonal = name
                .rsplit_once('[')
                .and_then(|(_, idx)| idx.trim_end_matches(']').split_once(','))
                .is_some_and(|(i, j)| i != j);
            let v = match (value, off_diagonal) {
                (Value::Real(_), true) => Value::Real(0.0),
                _ => value,
            };
            self.push(name, v)?;
        }
        Ok(())
    }

    /// Sets each entry of the vector `base` (or its every scalar, row by row
    /// for a matrix) to the next of `values`.
    fn set_each(&mut self, base: &str, values: &[f64]) -> Result<(), ConfigError> {
        let names = names(&self.table, base, self.n);
        if names.len() != values.len() {
            return Err(ConfigError::new(
                format!("{}.{base}", self.component),
                format!("{} values for {} entries", values.len(), names.len()),
            ));
        }
        for (name, &x) in names.into_iter().zip(values) {
            self.push(name, Value::Real(x))?;
        }
        Ok(())
    }

    /// Sets the scalar variable `name`, checked against the table.
    fn push(&mut self, name: String, value: Value) -> Result<(), ConfigError> {
        self.check(&name, value)?;
        self.set.push(Parameter { name, value });
        Ok(())
    }

    fn check(&self, name: &str, value: Value) -> Result<(), ConfigError> {
        let full = format!("{}.{name}", self.component);
        let Some(spec) = self.table.variables.iter().find(|v| v.name == name) else {
            return Err(ConfigError::new(full, "no such variable"));
        };
        if !matches!(spec.causality, Causality::Parameter | Causality::Input) {
            return Err(ConfigError::new(full, "not a parameter or an input"));
        }
        match (&spec.kind, value) {
            (Kind::Real { .. }, Value::Real(x)) => {
                let (lo, hi) = spec.bounds().expect("parameters and inputs are bounded");
                if x.is_nan() || x < lo || x > hi {
                    return Err(ConfigError::new(
                        full,
                        format!("{x} is outside the FMU's range [{lo}, {hi}]"),
                    ));
                }
            }
            (Kind::Integer { min, max, .. }, Value::Integer(x)) => {
                let (lo, hi) = (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX));
                if x < lo || x > hi {
                    return Err(ConfigError::new(
                        full,
                        format!("{x} is outside the FMU's range [{lo}, {hi}]"),
                    ));
                }
            }
            _ => return Err(ConfigError::new(full, "a value of the wrong type")),
        }
        Ok(())
    }

    fn done(mut self) -> Component {
        let order = |p: &Parameter| {
            self.table
                .variables
                .iter()
                .position(|v| v.name == p.name)
                .expect("checked")
        };
        let mut set = std::mem::take(&mut self.set);
        set.sort_by_key(order);
        Component {
            name: self.component,
            model_identifier: self.table.model_identifier.clone(),
            parameters: set,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tank_impedance_core::ControllerKind;
    use tank_impedance_sim::scenario::Preset;

    #[test]
    fn the_step_preset_sets_every_fmu_at_its_start_values() {
        // the FMUs' start values are the step preset with the exponential tank
        let e = Experiment::new(
            &Preset::Step.scenario(),
            RunSpec::new(ControllerKind::Exponential),
            1,
        )
        .unwrap();
        let tables = [
            crate::adapter::table_of::<ScenarioFmu<1>>(),
            crate::adapter::table_of::<ControllerFmu<1>>(),
            crate::adapter::table_of::<PlantFmu<1>>(),
        ];
        for (c, t) in e.components.iter().zip(&tables) {
            for p in &c.parameters {
                let spec = t.variables.iter().find(|v| v.name == p.name).unwrap();
                let start = match spec.kind {
                    Kind::Real { start, .. } => Value::Real(start),
                    Kind::Integer { start, .. } => Value::Integer(start),
                    Kind::Enumeration { start, .. } => Value::Integer(start),
                };
                let codes = p.name.ends_with("_code");
                assert!(
                    start == p.value || codes,
                    "{}.{}: {:?} vs start {:?}",
                    c.name,
                    p.name,
                    p.value,
                    start
                );
            }
        }
        // 7 reference signals and F_ext, x, v into the controller; F_tau, F_ext into the plant
        assert_eq!(e.connections.len(), 11);
    }

    #[test]
    fn three_axes_set_diagonals_and_wire_every_entry() {
        let e = Experiment::new(
            &Preset::Random.scenario(),
            RunSpec::new(ControllerKind::Quadratic),
            3,
        )
        .unwrap();
        let c = &e.components[1];
        let get = |n: &str| c.parameters.iter().find(|p| p.name == n).unwrap().value;
        assert_eq!(get("K_c[2,2]"), Value::Real(12.0));
        assert_eq!(get("K_c[1,2]"), Value::Real(0.0));
        assert_eq!(get("controller_code"), Value::Integer(2));
        // x_d, v_d, a_d: 3 each; Lambda_v, D_v, K_v: 9 each; F_ext, x, v, F_tau, F_ext: 3 each
        assert_eq!(e.connections.len(), 9 + 27 + 15);
    }

    #[test]
    fn what_the_fmus_cannot_do_is_refused_by_name() {
        let mut sc = Preset::Step.scenario();
        sc.dt_max = Some(0.01);
        let err = Experiment::new(&sc, RunSpec::new(ControllerKind::Exponential), 1).unwrap_err();
        assert_eq!(err.name, "dt_max");
        let err = Experiment::new(
            &Preset::Step.scenario(),
            RunSpec::new(ControllerKind::Exponential).assuming_exact_model(),
            1,
        )
        .unwrap_err();
        assert_eq!(err.name, "assume_exact_model");
        let mut spec = RunSpec::new(ControllerKind::Exponential);
        spec.model_error_gain = 2.0;
        let err = Experiment::new(&Preset::Step.scenario(), spec, 1).unwrap_err();
        assert_eq!(err.name, "controller.model_error_gain");
        let err = Experiment::new(
            &Preset::Step.scenario(),
            RunSpec::new(ControllerKind::Exponential),
            7,
        )
        .unwrap_err();
        assert_eq!(err.name, "dof");
    }
}
