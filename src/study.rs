//! A parameter study file, expanded into runs: a base scenario, overrides as
//! the runner's flags, and axes whose every combination is one run. Every run
//! is checked here, before any starts, and an error names the key; the study
//! client (`python/tank_impedance_study`) only distributes what this plans.
//!
//! ```toml
//! base = "step"                # a preset name, or a scenario file (relative to this one)
//! t_end = 50.0                 # the runner's flags: t_end, dt, t0, controller,
//!                              # tank_update, f_max, model_error_gain, dof, assume_exact_model
//! [axes]                       # any scenario key in dotted form, or a flag
//! controller = ["conventional", "exponential"]
//! "tank.T_max" = [5.0, 20.0]
//! dt = [0.001, 0.01]
//! ```

use serde::Serialize;
use std::path::Path;
use tank_impedance_core::{Choice, ControllerKind, TankUpdate};
use tank_impedance_fmus::experiment::Experiment;
use tank_impedance_sim::scenario::{Preset, Scenario};
use tank_impedance_sim::{self as sim, ConfigError, RunSpec};
use toml::{Table, Value};

/// The flags a study may set (at the top or as an axis), as the runner names them.
const FLAGS: [&str; 9] = [
    "t_end",
    "dt",
    "t0",
    "controller",
    "tank_update",
    "f_max",
    "model_error_gain",
    "dof",
    "assume_exact_model",
];

/// Which runs a study's runs are for: the FMUs need an [`Experiment`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Engine {
    Fmu,
    Native,
}

/// One run of a study.
#[derive(Clone, Debug, Serialize)]
pub struct Run {
    /// Position in the study's order (axes varied last-fastest).
    pub index: usize,
    /// Every axis's value in this run, in the study's axis order.
    pub axes: serde_json::Map<String, serde_json::Value>,
    /// The run's whole scenario file.
    pub scenario: String,
    /// `tank-impedance simulate` flags beside `--scenario-file` (native engine).
    pub args: Vec<String>,
    /// The FMUs' parameters and wiring (fmu engine).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub experiment: Option<Experiment>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Plan {
    /// The base's name (a preset, or the scenario file's stem): the
    /// summaries' `scenario`.
    pub name: String,
    pub axes: Vec<String>,
    pub runs: Vec<Run>,
}

fn err(key: impl Into<String>, reason: impl Into<String>) -> ConfigError {
    ConfigError::new(key, reason)
}

/// What the flags say, before they become a [`RunSpec`].
#[derive(Clone, Debug)]
struct Flags {
    controller: Option<ControllerKind>,
    update: TankUpdate,
    f_max: Option<f64>,
    model_error_gain: Option<f64>,
    dof: usize,
    assume_exact_model: bool,
}

impl Flags {
    fn spec(&self) -> Result<RunSpec, ConfigError> {
        let kind = self.controller.ok_or_else(|| {
            err(
                "controller",
                "not given: set it at the top of the study or make it an axis",
            )
        })?;
        let mut spec = RunSpec::new(kind);
        spec.update = self.update;
        if let Some(f) = self.f_max {
            spec.f_max = f;
        }
        if self.assume_exact_model {
            spec = spec.assuming_exact_model();
        }
        if let Some(g) = self.model_error_gain {
            spec.model_error_gain = g;
        }
        Ok(spec)
    }

    fn args(&self, spec: &RunSpec) -> Vec<String> {
        let mut a = vec![
            "--controller".into(),
            spec.kind.name().into(),
            "--tank-update".into(),
            spec.update.name().into(),
            "--dof".into(),
            self.dof.to_string(),
        ];
        if let Some(f) = self.f_max {
            a.extend(["--f-max".into(), f.to_string()]);
        }
        if self.assume_exact_model {
            a.push("--assume-exact-model".into());
        }
        if let Some(g) = self.model_error_gain {
            a.extend(["--model-error-gain".into(), g.to_string()]);
        }
        a
    }
}

fn number(key: &str, v: &Value) -> Result<f64, ConfigError> {
    match v {
        Value::Float(x) => Ok(*x),
        Value::Integer(i) => Ok(*i as f64),
        _ => Err(err(key, format!("{v} is not a number"))),
    }
}

fn choice<C: Choice>(key: &str, v: &Value) -> Result<C, ConfigError> {
    v.as_str().and_then(C::from_name).ok_or_else(|| {
        err(
            key,
            format!(
                "{v} is not one of {}",
                C::names().collect::<Vec<_>>().join(", ")
            ),
        )
    })
}

/// Sets `key` (a flag or a dotted scenario key) to `v`.
fn apply(key: &str, v: &Value, sc: &mut Table, flags: &mut Flags) -> Result<(), ConfigError> {
    match key {
        "t_end" | "dt" => {
            sc.insert(key.into(), Value::Float(number(key, v)?));
        }
        "t0" => return apply("tank.T_0", &Value::Float(number(key, v)?), sc, flags),
        "controller" => flags.controller = Some(choice(key, v)?),
        "tank_update" => flags.update = choice(key, v)?,
        "f_max" => flags.f_max = Some(number(key, v)?),
        "model_error_gain" => flags.model_error_gain = Some(number(key, v)?),
        "dof" => {
            flags.dof = match v.as_integer() {
                Some(n @ (1 | 3 | 7)) => n as usize,
                _ => return Err(err(key, format!("{v} is not one of 1, 3, 7"))),
            }
        }
        // (`trusting`: its name before)
        "assume_exact_model" | "trusting" => {
            flags.assume_exact_model = v
                .as_bool()
                .ok_or_else(|| err(key, format!("{v} is not true or false")))?
        }
        dotted => {
            let parts: Vec<&str> = dotted.split('.').collect();
            let (last, tables) = parts.split_last().expect("split gives one part at least");
            let mut at = &mut *sc;
            for (depth, part) in tables.iter().enumerate() {
                let entry = at
                    .entry(part.to_string())
                    .or_insert_with(|| Value::Table(Table::new()));
                at = entry.as_table_mut().ok_or_else(|| {
                    err(
                        dotted,
                        format!("{} is a value, not a table", parts[..=depth].join(".")),
                    )
                })?;
            }
            // a float key stays a float when written as an integer (5 for 5.0)
            let v = match (at.get(*last), v) {
                (Some(Value::Float(_)), Value::Integer(i)) => Value::Float(*i as f64),
                _ => v.clone(),
            };
            if v.is_table() || v.is_array() {
                return Err(err(
                    dotted,
                    "an axis value is a number, a string or a boolean",
                ));
            }
            at.insert(last.to_string(), v);
        }
    }
    Ok(())
}

/// A study's file, parsed (axes in their order in the file).
struct Study {
    name: String,
    scenario: Table,
    flags: Flags,
    axes: Vec<(String, Vec<Value>)>,
}

fn parse(text: &str, dir: &Path) -> Result<Study, ConfigError> {
    let doc: Table = text
        .parse()
        .map_err(|e: toml::de::Error| err("study", e.message().to_string()))?;
    let base = doc
        .get("base")
        .ok_or_else(|| err("base", "missing: a preset name or a scenario file"))?;
    let base = base
        .as_str()
        .ok_or_else(|| err("base", format!("{base} is not a string")))?;
    let name = Path::new(base)
        .file_stem()
        .map_or(base.to_string(), |s| s.to_string_lossy().into_owned());
    let scenario = match Preset::from_name(base) {
        Some(p) => p.scenario(),
        None => {
            let path = dir.join(base);
            let text = std::fs::read_to_string(&path).map_err(|e| {
                err(
                    "base",
                    format!(
                        "{base} is neither a preset (free, step, random) nor a readable file: {e}"
                    ),
                )
            })?;
            Scenario::from_toml(&text)
                .map_err(|e| err("base", format!("{}: {e}", path.display())))?
        }
    };
    let mut sc: Table = toml::from_str(&scenario.to_toml()).expect("a scenario is a table");
    let mut flags = Flags {
        controller: None,
        update: TankUpdate::Exact,
        f_max: None,
        model_error_gain: None,
        dof: 1,
        assume_exact_model: false,
    };
    let mut axes = Vec::new();
    for (key, v) in &doc {
        match key.as_str() {
            "base" => {}
            "axes" => {
                let table = v
                    .as_table()
                    .ok_or_else(|| err("axes", "is a table of key = [values]"))?;
                for (k, vs) in table {
                    let name = format!("axes.{k}");
                    let vs = vs
                        .as_array()
                        .ok_or_else(|| err(&name, format!("{vs} is not a list of values")))?;
                    if vs.is_empty() {
                        return Err(err(&name, "is empty: an axis needs one value at least"));
                    }
                    axes.push((k.clone(), vs.clone()));
                }
            }
            k if FLAGS.contains(&k) => apply(k, v, &mut sc, &mut flags)?,
            k => {
                return Err(err(
                    k,
                    format!(
                        "unknown key: a study has base, axes and the runner's flags ({})",
                        FLAGS.join(", ")
                    ),
                ))
            }
        }
    }
    Ok(Study {
        name,
        scenario: sc,
        flags,
        axes,
    })
}

/// Builds one run (from the base and `assignment`), checking it whole.
fn build(
    study: &Study,
    assignment: &[(&str, &Value)],
    engine: Engine,
) -> Result<(String, Vec<String>, Option<Experiment>), ConfigError> {
    let mut sc = study.scenario.clone();
    let mut flags = study.flags.clone();
    for (k, v) in assignment {
        apply(k, v, &mut sc, &mut flags)?;
    }
    let text = toml::to_string(&sc).expect("a table serializes");
    let scenario = Scenario::from_toml(&text)?;
    let spec = flags.spec()?;
    match flags.dof {
        1 => sim::check::<1>(&scenario, spec),
        3 => sim::check::<3>(&scenario, spec),
        _ => sim::check::<7>(&scenario, spec),
    }?;
    let experiment = match engine {
        Engine::Fmu => Some(Experiment::new(&scenario, spec, flags.dof)?),
        Engine::Native => None,
    };
    Ok((scenario.to_toml(), flags.args(&spec), experiment))
}

fn json(v: &Value) -> serde_json::Value {
    match v {
        Value::Float(x) => serde_json::json!(x),
        Value::Integer(i) => serde_json::json!(i),
        Value::Boolean(b) => serde_json::json!(b),
        other => serde_json::json!(other.as_str().map_or(other.to_string(), str::to_string)),
    }
}

/// Every run of the study in `text` (a file in `dir`), each checked for
/// `engine`. A value that is wrong with the other axes at their first values
/// names its axis; one that is wrong only with others names the run's values.
pub fn plan(text: &str, dir: &Path, engine: Engine) -> Result<Plan, ConfigError> {
    let study = parse(text, dir)?;
    // each axis value with the other axes at their first values
    for (a, (key, values)) in study.axes.iter().enumerate() {
        for v in values {
            let assignment: Vec<(&str, &Value)> = study
                .axes
                .iter()
                .enumerate()
                .map(|(b, (k, vs))| (k.as_str(), if a == b { v } else { &vs[0] }))
                .collect();
            build(&study, &assignment, engine)
                .map_err(|e| err(format!("axes.{key} = {v}"), e.to_string()))?;
        }
    }
    let total: usize = study.axes.iter().map(|(_, v)| v.len()).product();
    let mut runs = Vec::with_capacity(total);
    for index in 0..total {
        // mixed radix, the last axis varying fastest
        let mut rest = index;
        let mut picks = vec![0; study.axes.len()];
        for (slot, (_, values)) in picks.iter_mut().zip(&study.axes).rev() {
            *slot = rest % values.len();
            rest /= values.len();
        }
        let assignment: Vec<(&str, &Value)> = study
            .axes
            .iter()
            .zip(&picks)
            .map(|((k, vs), &i)| (k.as_str(), &vs[i]))
            .collect();
        let (scenario, args, experiment) = build(&study, &assignment, engine).map_err(|e| {
            let which: Vec<String> = assignment
                .iter()
                .map(|(k, v)| format!("{k} = {v}"))
                .collect();
            err(format!("run {index} ({})", which.join(", ")), e.to_string())
        })?;
        runs.push(Run {
            index,
            axes: assignment
                .iter()
                .map(|(k, v)| (k.to_string(), json(v)))
                .collect(),
            scenario,
            args,
            experiment,
        });
    }
    Ok(Plan {
        name: study.name.clone(),
        axes: study.axes.iter().map(|(k, _)| k.clone()).collect(),
        runs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan_of(text: &str, engine: Engine) -> Result<Plan, ConfigError> {
        plan(text, Path::new("."), engine)
    }

    #[test]
    fn every_combination_is_one_run_in_order() {
        let p = plan_of(
            r#"
            base = "step"
            t_end = 5.0
            [axes]
            controller = ["conventional", "exponential"]
            "tank.T_max" = [5, 20.0]
            dt = [0.001, 0.01, 0.02]
            "#,
            Engine::Fmu,
        )
        .unwrap();
        assert_eq!(p.axes, ["controller", "tank.T_max", "dt"]);
        assert_eq!(p.runs.len(), 12);
        let r = &p.runs[5];
        assert_eq!(r.axes["controller"], "conventional");
        assert_eq!(r.axes["tank.T_max"], 20.0);
        assert_eq!(r.axes["dt"], 0.02);
        let sc = Scenario::from_toml(&r.scenario).unwrap();
        assert_eq!((sc.t_end, sc.dt, sc.tank.t_max), (5.0, 0.02, 20.0));
        assert_eq!(&r.args[..2], ["--controller", "conventional"]);
        assert!(r.experiment.is_some());
    }

    #[test]
    fn bad_input_is_refused_naming_the_key() {
        let cases = [
            ("base = \"step\"\ncontroller = \"exponential\"\n[axes]\n\"tank.T_mx\" = [1.0]", "tank.T_mx"),
            ("base = \"step\"\ncontroller = \"exponential\"\n[axes]\n\"tank.T_max\" = []", "axes.tank.T_max"),
            ("base = \"step\"\ncontroller = \"exponential\"\n[axes]\n\"tank.T_min\" = [0.1, -1.0]", "tank.T_min"),
            ("base = \"step\"\ncontroller = \"exponential\"\n[axes]\nmodel_error_gain = [0.5, 3.0]", "model_error_gain"),
            ("base = \"step\"\ncontroler = \"exponential\"", "controler"),
            ("base = \"step\"\n[axes]\ndt = [0.001]", "controller"),
            ("base = \"nowhere.toml\"\ncontroller = \"exponential\"", "base"),
        ];
        for (text, key) in cases {
            let e = plan_of(text, Engine::Fmu).unwrap_err();
            let msg = e.to_string();
            assert!(msg.contains(key), "{text:?}: {msg}");
        }
        // the FMUs take fixed steps: varying ones only natively
        let varying = "base = \"step\"\ncontroller = \"exponential\"\n[axes]\ndt_max = [0.01]";
        assert!(plan_of(varying, Engine::Fmu)
            .unwrap_err()
            .to_string()
            .contains("dt_max"));
        assert_eq!(plan_of(varying, Engine::Native).unwrap().runs.len(), 1);
    }
}
