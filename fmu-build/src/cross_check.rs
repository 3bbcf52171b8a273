//! An FMI Cross-Check submission (the rules of modelica/fmi-cross-check):
//! `fmus/2.0/cs/<platform>/tank-impedance/<version>/<Model>/` with the FMU,
//! `<Model>_ref.csv`, `<Model>_in.csv` where the model has inputs,
//! `<Model>_ref.opt`, `<Model>_cc.log` and `ReadMe.txt`.
//!
//! The three models of the paper's loop take part. The controller and the
//! plant need inputs, so the loop scenario → controller → plant is run once
//! (each model driven through the same `Model` calls the FMI layer makes) and
//! what each one received at every communication point is its `_in.csv`.
//! Then every model is simulated alone from its `_in.csv`, the way an
//! importer runs a co-simulation FMU with an input file (inputs of t_k set,
//! a step to t_{k+1}, the outputs read), and that is its `_ref.csv`.
//!
//! The platforms are the ones the cross-check knows and the tests run here:
//! linux64 and win64 (bit-identical, fmu-harness/tests/integration/platforms.rs).

use fmi_layer::{Causality, Kind, Model, Table, Values, Var};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use tank_impedance_fmus::FACTORIES;

pub const PLATFORMS: &[&str] = &["linux64", "win64"];
const MODELS: &[&str] = &[
    "ImpedanceScenario",
    "TankImpedanceController",
    "ImpedancePlant",
];
/// The experiment: 10 s in steps of 10 ms (1001 rows: each CSV stays under
/// the rules' 1 MB), tolerance for tools that want one.
const STOP: f64 = 10.0;
const STEP: f64 = 0.01;
const REL_TOL: f64 = 1e-6;

struct Sim {
    table: Table,
    values: Values,
    model: Box<dyn Model>,
    /// An output was read since the inputs were last set (what the FMI
    /// layer tells the model before each step).
    read: bool,
}

impl Sim {
    /// The model `id`, initialized with every start value.
    fn new(id: &str) -> Result<Sim, String> {
        let (f, table) = FACTORIES
            .iter()
            .map(|f| (f, (f.table)()))
            .find(|(_, t)| t.model_identifier == id)
            .ok_or_else(|| format!("no model {id}"))?;
        let values = Values::start(&table);
        let mut model = (f.create)();
        model
            .initialize(&values, 0.0)
            .map_err(|e| format!("{id}: {}", e.0))?;
        Ok(Sim {
            table,
            values,
            model,
            read: false,
        })
    }

    fn var(&self, name: &str) -> Var {
        Var(self
            .table
            .variables
            .iter()
            .position(|v| v.name == name)
            .unwrap_or_else(|| panic!("{} has no {name}", self.table.model_identifier))
            as u32)
    }

    fn names(&self, causality: Causality) -> Vec<String> {
        self.table
            .variables
            .iter()
            .filter(|v| v.causality == causality && matches!(v.kind, Kind::Real { .. }))
            .map(|v| v.name.clone())
            .collect()
    }

    fn set(&mut self, name: &str, x: f64) {
        let v = self.var(name);
        self.values.set_real(v, x);
        self.read = false;
    }

    fn value(&self, name: &str) -> f64 {
        self.values.real(self.var(name))
    }

    /// The outputs for `t` from the current inputs (what `fmi2GetReal` after
    /// `fmi2SetReal` makes the model do); it does not advance the model.
    /// (every caller reads outputs after it)
    fn update(&mut self, t: f64) -> Result<(), String> {
        self.read = true;
        self.model
            .update_outputs(&mut self.values, t)
            .map_err(|e| e.0)
    }

    /// A step as the FMI layer makes it: the model told whether the
    /// master read its outputs since it set the inputs, the outputs for `t`
    /// brought up to date, the step.
    fn step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.model.before_step(self.read);
        self.model
            .update_outputs(&mut self.values, t)
            .map_err(|e| e.0)?;
        self.model
            .do_step(&mut self.values, t, h)
            .map_err(|e| e.0)?;
        self.read = false;
        Ok(())
    }
}

fn times() -> Vec<f64> {
    let n = (STOP / STEP).round() as usize;
    (0..=n).map(|k| k as f64 * STEP).collect()
}

/// A table: the column names after `time`, one row per time.
struct Csv {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Csv {
    fn text(&self, times: &[f64]) -> String {
        let mut s = String::from("time");
        for n in &self.names {
            s.push(',');
            s.push_str(n);
        }
        s.push('\n');
        for (t, row) in times.iter().zip(&self.rows) {
            // shortest round-trip numbers, in exponent form for any magnitude
            write!(s, "{t:e}").unwrap();
            for x in row {
                write!(s, ",{x:e}").unwrap();
            }
            s.push('\n');
        }
        s
    }
}

/// The paper's loop at the experiment's steps: what the controller and the
/// plant received at each communication point.
fn loop_inputs(ts: &[f64]) -> Result<(Csv, Csv), String> {
    let (mut sc, mut ct, mut pl) = (
        Sim::new("ImpedanceScenario")?,
        Sim::new("TankImpedanceController")?,
        Sim::new("ImpedancePlant")?,
    );
    let (c_in, p_in) = (ct.names(Causality::Input), pl.names(Causality::Input));
    let mut c_rows = Vec::new();
    let mut p_rows = Vec::new();
    for (k, &t) in ts.iter().enumerate() {
        sc.update(t)?;
        pl.update(t)?;
        for name in ["x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext"] {
            ct.set(name, sc.value(name));
        }
        for name in ["x", "v"] {
            ct.set(name, pl.value(name));
        }
        ct.update(t)?;
        pl.set("F_tau", ct.value("F_tau"));
        pl.set("F_ext", sc.value("F_ext"));
        c_rows.push(c_in.iter().map(|n| ct.value(n)).collect());
        p_rows.push(p_in.iter().map(|n| pl.value(n)).collect());
        if k + 1 < ts.len() {
            for s in [&mut sc, &mut ct, &mut pl] {
                s.step(t, ts[k + 1] - t)?;
            }
        }
    }
    Ok((
        Csv {
            names: c_in,
            rows: c_rows,
        },
        Csv {
            names: p_in,
            rows: p_rows,
        },
    ))
}

/// One model alone, as an importer runs it from an input table (fmpy's
/// loop, and the cross-check's): the inputs of t_0 set and the outputs read
/// at t_0; then for every step, the inputs of t_k set, a step to t_{k+1},
/// and the outputs read there, before t_{k+1}'s inputs are set. So an output
/// that depends directly on an input (the controller's F_tau) is reported at
/// t_{k+1} from the inputs of t_k, one step behind the closed loop.
fn reference(id: &str, inputs: Option<&Csv>, ts: &[f64], log: &mut String) -> Result<Csv, String> {
    let mut sim = Sim::new(id)?;
    let names = sim.names(Causality::Output);
    let outputs: Vec<Var> = names.iter().map(|n| sim.var(n)).collect();
    let set = |sim: &mut Sim, k: usize| {
        if let Some(inputs) = inputs {
            for (n, x) in inputs.names.iter().zip(&inputs.rows[k]) {
                sim.set(n, *x);
            }
        }
    };
    let read = |sim: &mut Sim, t: f64| -> Result<Vec<f64>, String> {
        sim.update(t)?;
        Ok(outputs.iter().map(|v| sim.values.real(*v)).collect())
    };
    set(&mut sim, 0);
    let mut rows = vec![read(&mut sim, ts[0])?];
    for k in 0..ts.len() - 1 {
        set(&mut sim, k);
        // the step as importers compute it: the next point minus this one
        sim.step(ts[k], ts[k + 1] - ts[k])?;
        rows.push(read(&mut sim, ts[k + 1])?);
    }
    writeln!(
        log,
        "{id}: {} steps of {STEP} s from 0 to {STOP} s, every call returned fmi2OK",
        ts.len() - 1
    )
    .unwrap();
    Ok(Csv { names, rows })
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes the submission under `root` from the `.fmu` files in `dist`.
pub fn write_tree(root: &Path, dist: &Path) -> Result<Vec<PathBuf>, String> {
    let ts = times();
    let (c_in, p_in) = loop_inputs(&ts)?;
    let version = env!("CARGO_PKG_VERSION");
    let mut written = Vec::new();
    for id in MODELS {
        let inputs = match *id {
            "TankImpedanceController" => Some(&c_in),
            "ImpedancePlant" => Some(&p_in),
            _ => None,
        };
        let mut log = format!(
            "tank-impedance {version} (fmu-build): the reference run of {id}, made by driving the model \
             through the calls its FMI 2.0 co-simulation interface makes, from {id}_in.csv where it has inputs.\n"
        );
        let reference = reference(id, inputs, &ts, &mut log)?;
        // the same text for every platform's folder
        let (reference, inputs) = (reference.text(&ts), inputs.map(|i| i.text(&ts)));
        let fmu = std::fs::read(dist.join(format!("{id}.fmu")))
            .map_err(|e| format!("{}/{id}.fmu: {e}", dist.display()))?;
        for platform in PLATFORMS {
            let dir = root
                .join("fmus/2.0/cs")
                .join(platform)
                .join("tank-impedance")
                .join(version)
                .join(id);
            std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            write(&dir.join(format!("{id}.fmu")), &fmu)?;
            write(&dir.join(format!("{id}_ref.csv")), reference.as_bytes())?;
            if let Some(inputs) = &inputs {
                write(&dir.join(format!("{id}_in.csv")), inputs.as_bytes())?;
            }
            write(
                &dir.join(format!("{id}_ref.opt")),
                format!(
                    "StartTime, 0.0\nStopTime, {STOP:?}\nStepSize, {STEP:?}\nRelTol, {REL_TOL:e}\n"
                )
                .as_bytes(),
            )?;
            write(&dir.join(format!("{id}_cc.log")), log.as_bytes())?;
            write(
                &dir.join("ReadMe.txt"),
                readme(id, inputs.is_some()).as_bytes(),
            )?;
            written.push(dir);
        }
    }
    Ok(written)
}

fn readme(id: &str, has_inputs: bool) -> String {
    let inputs = if has_inputs {
        format!(
            "{id}_in.csv holds the inputs this model received in the paper's closed loop \
             (ImpedanceScenario -> TankImpedanceController -> ImpedancePlant, all parameters at their start values); \
             set them at each communication point (they are given at every one).\n"
        )
    } else {
        "The model has no inputs.\n".to_string()
    };
    format!(
        "{id}, from tank-impedance {version}: a time-varying impedance controller with an energy tank,\n\
         its robot plant and its reference scenario, as FMI 2.0 co-simulation FMUs.\n\n\
         Simulate from 0 to {STOP} s with a communication step of {STEP} s and every parameter at its start value.\n\
         {inputs}\
         {id}_ref.csv holds every Real output at every communication point, read right after the step that\n\
         reaches it and before that point's inputs are set (outputs that depend directly on inputs lag them by a step).\n\
         The results are the same bits on linux64 and win64.\n",
        version = env!("CARGO_PKG_VERSION"),
    )
}
