//! `tank-impedance`: the native scenario runner (a thin shell over `sim`).

use clap::{Parser, Subcommand, ValueEnum};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use tank_impedance_core::{Choice, ControllerKind, Sample, Step, TankUpdate};
use tank_impedance_sim::scenario::{Preset, Scenario};
use tank_impedance_sim::RobotModelSource;
use tank_impedance_sim::{self as sim, CsvSink, RunResult, RunSpec};

mod arm;
mod study;

#[derive(Parser)]
#[command(
    version,
    about = "Time-varying impedance control with energy tanks: the paper's scenarios, sampled as in a co-simulation"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum PresetArg {
    Free,
    Step,
    Random,
    /// The Franka Emika Panda in joint space (N = 7): each joint tracks a
    /// sinusoid about the ready pose (docs/panda.md).
    PandaJoints,
    /// The Panda in task space (N = 3): the flange tracks a circle, presses
    /// on a table and gets a new goal (docs/panda.md).
    PandaCartesian,
}

#[derive(Clone, Copy, ValueEnum)]
enum EngineArg {
    Fmu,
    Native,
}

#[derive(Clone, Copy, ValueEnum)]
enum MasterArg {
    Native,
    Jacobi,
}

#[derive(Clone, Copy, ValueEnum)]
enum Dof {
    #[value(name = "1")]
    One,
    #[value(name = "3")]
    Three,
    #[value(name = "7")]
    Seven,
}

/// `simulate`'s options.
#[derive(clap::Args)]
struct SimulateArgs {
    #[arg(long, value_parser = choice::<ControllerKind>())]
    controller: ControllerKind,
    /// A built-in preset of the paper's section 5.
    #[arg(
        long,
        value_enum,
        conflicts_with = "scenario_file",
        required_unless_present = "scenario_file"
    )]
    scenario: Option<PresetArg>,
    /// A TOML scenario file (see `scenario --print`).
    #[arg(long)]
    scenario_file: Option<PathBuf>,
    /// Communication step, s (overrides the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    dt: Option<f64>,
    /// End time, s (overrides the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
    /// Initial tank energy, J (overrides tank.T_0).
    #[arg(long, allow_negative_numbers = true)]
    t0: Option<f64>,
    /// exact: discrete energy bookkeeping; paper: the paper's ODE, explicitly.
    #[arg(long, value_parser = choice::<TankUpdate>(), default_value = "exact")]
    tank_update: TankUpdate,
    /// Actuator limit per component, N.
    #[arg(long, allow_negative_numbers = true)]
    f_max: Option<f64>,
    /// Rate at which the tank controllers' model-error estimate follows each
    /// step's measurement (docs/controller.md §13); 0 trusts the robot model.
    #[arg(long)]
    model_error_gain: Option<f64>,
    /// The controller without its model-error handling (for comparisons):
    /// it assumes its robot model is exact, plans for the previous step,
    /// books the force as held and injects no recovery damping.
    #[arg(long, alias = "trusting")]
    assume_exact_model: bool,
    /// Degrees of freedom (every scalar of the scenario on every axis; the
    /// Panda's presets are N = 7 by nature).
    #[arg(long, value_enum, default_value = "1")]
    dof: Dof,
    /// The Panda presets: where the controller's model comes from, the arm's
    /// M(q), C(q, q') every step (inputs) or the start pose's (parameters).
    #[arg(long, value_parser = choice::<RobotModelSource>(), default_value = "inputs")]
    robot_model: RobotModelSource,
    /// The Panda presets: a point mass at the flange the model does not
    /// know, kg.
    #[arg(long)]
    payload: Option<f64>,
    /// panda-cartesian: the table's contact stiffness, N/m (0: no table).
    #[arg(long)]
    table_stiffness: Option<f64>,
    /// How the master orders its calls: native (the controller's inputs set,
    /// its force read, then the plant stepped with it) or jacobi (every FMU
    /// stepped, then every output passed on: the plant holds the force of
    /// the previous sample).
    #[arg(long, value_enum, default_value = "native")]
    master: MasterArg,
    /// Samples by which the plant holds each force late, beyond the
    /// master's order (a robot's cycle); the controller is told the total
    /// (docs/controller.md §16).
    #[arg(long, default_value_t = 0)]
    actuation_delay: usize,
    /// The delay the controller is told, when it should not know the true
    /// one (for comparisons).
    #[arg(long)]
    told_delay: Option<usize>,
    /// Write one row per step.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Write the summary.
    #[arg(long)]
    json: Option<PathBuf>,
}

#[derive(Subcommand)]
enum Command {
    /// Run one closed-loop simulation.
    Simulate(SimulateArgs),
    /// Print a built-in scenario as a TOML file.
    Scenario {
        #[arg(long, value_enum)]
        print: PresetArg,
    },
    /// The Panda experiments' parameter sets, one per line: the set's name,
    /// `--robot-model`, `--payload`, and the model's name in file names
    /// (`inputs` or `frozen`). The SSP packages, ./run-paper.sh and
    /// scripts/panda_table.py read the runs from here.
    Sets,
    /// Expand a parameter study file into its runs, each checked, as JSON
    /// (what `tank-impedance-study` distributes; see src/study.rs).
    Plan {
        study: PathBuf,
        /// fmu: every run also as the FMUs' parameters and wiring.
        #[arg(long, value_enum, default_value = "fmu")]
        engine: EngineArg,
    },
    /// Run the paper's nine scenarios and the paper-mode tank runs; print the tables.
    Paper {
        /// Where CSV and JSON files go.
        #[arg(long, default_value = "dist/paper")]
        out: PathBuf,
        /// Keep every K-th row of each CSV (and the last); 1 keeps all 100 001.
        #[arg(long, default_value_t = 10)]
        csv_every: usize,
        /// Simulated seconds of each run (the paper's 100; `./run-paper.sh
        /// --smoke` runs a few).
        #[arg(long, default_value_t = 100.0)]
        t_end: f64,
    },
    /// The Panda's pose experiment (docs/results.md, "The pose impedance on
    /// the Panda"): the tank and the conventional controller, no payload
    /// and an unknown 1 kg one; every row as CSV and a JSON summary per run;
    /// prints the table.
    Pose {
        #[arg(long, default_value = "dist/panda-pose")]
        out: PathBuf,
    },
    /// The Panda model's rigid-body quantities (M, C, g, the flange's
    /// Jacobian, the forward dynamics) for each JSON line of stdin
    /// (`{"q": [7], "dq": [7], "tau": [7]}`), one JSON line each on stdout.
    Arm,
}

/// A clap parser for a [`Choice`]: its names are the possible values.
fn choice<C: Choice + Send + Sync + Clone>() -> impl clap::builder::TypedValueParser<Value = C> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(C::names())
        .map(|s: String| C::from_name(&s).expect("a possible value"))
}

fn preset(p: PresetArg) -> Result<Preset, Failure> {
    match p {
        PresetArg::Free => Ok(Preset::Free),
        PresetArg::Step => Ok(Preset::Step),
        PresetArg::Random => Ok(Preset::Random),
        PresetArg::PandaJoints | PresetArg::PandaCartesian => Err(
            "the panda presets are experiments on the Panda arm, not point-mass scenario files \
             (their settings: docs/panda.md)"
                .into(),
        ),
    }
}

type Failure = String;

fn run_to_files<const N: usize>(
    scenario: &Scenario,
    name: &str,
    spec: RunSpec,
    csv: Option<&Path>,
    json: Option<&Path>,
    every: usize,
) -> Result<RunResult, Failure> {
    to_files::<N>(csv, json, every, |observe| {
        sim::run::<N>(scenario, name, spec, observe)
    })
}

/// Runs `run` with a CSV row per sample into `csv` (every `every`-th) and
/// the summary into `json`, each if asked for.
fn to_files<const N: usize>(
    csv: Option<&Path>,
    json: Option<&Path>,
    every: usize,
    run: impl FnOnce(&mut dyn FnMut(&Sample<N>, &Step<N>)) -> Result<RunResult, sim::ConfigError>,
) -> Result<RunResult, Failure> {
    let mut sink = match csv {
        Some(p) => Some(
            CsvSink::new(create(p)?, N)
                .map_err(|e| e.to_string())?
                .every(every),
        ),
        None => None,
    };
    let mut io_error = None;
    let result = run(&mut |s, o| {
        if let Some(sink) = sink.as_mut() {
            if let Err(e) = sink.row(s, o) {
                io_error.get_or_insert(e.to_string());
            }
        }
    })
    .map_err(|e| e.to_string())?;
    if let Some(e) = io_error {
        return Err(e);
    }
    if let Some(sink) = sink {
        sink.finish().map_err(|e| e.to_string())?;
    }
    if let Some(p) = json {
        let text = serde_json::to_string_pretty(&result.summary).expect("summary serializes");
        std::fs::write(p, text + "\n").map_err(|e| format!("{}: {e}", p.display()))?;
    }
    Ok(result)
}

fn simulate(args: SimulateArgs) -> Result<(), Failure> {
    let SimulateArgs {
        controller,
        scenario,
        scenario_file,
        dt,
        t_end,
        t0,
        tank_update,
        f_max,
        model_error_gain,
        assume_exact_model,
        dof,
        robot_model,
        payload,
        table_stiffness,
        master,
        actuation_delay,
        told_delay,
        csv,
        json,
    } = args;
    let actuation = sim::runner::Actuation {
        delay: actuation_delay,
        jacobi: matches!(master, MasterArg::Jacobi),
        told: told_delay,
    };
    if actuation.told() > tank_impedance_core::MAX_ACTUATION_DELAY {
        return Err(format!(
            "the controller compensates at most {} samples of actuation delay, got {}",
            tank_impedance_core::MAX_ACTUATION_DELAY,
            actuation.told()
        ));
    }
    let gain = model_error_gain.unwrap_or(0.0);
    if let Some(arm @ (PresetArg::PandaJoints | PresetArg::PandaCartesian)) = scenario {
        let run = sim::panda::ArmRun {
            model_error_gain: gain,
            actuation,
            ..sim::panda::ArmRun::new(controller)
        };
        let set = |target: &mut f64, value: Option<f64>| {
            if let Some(v) = value {
                *target = v;
            }
        };
        let (csv, json) = (csv.as_deref(), json.as_deref());
        let r = if matches!(arm, PresetArg::PandaJoints) {
            let mut ex = sim::panda::JointExperiment {
                model: robot_model,
                ..Default::default()
            };
            set(&mut ex.dt, dt);
            set(&mut ex.t_end, t_end);
            set(&mut ex.tank.t_0, t0);
            set(&mut ex.payload, payload);
            to_files::<7>(csv, json, 1, |observe| {
                sim::panda::run_joints(&ex, run, observe)
            })?
        } else {
            let mut ex = sim::panda_cartesian::CartesianExperiment {
                model: robot_model,
                ..Default::default()
            };
            set(&mut ex.dt, dt);
            set(&mut ex.t_end, t_end);
            set(&mut ex.tank.t_0, t0);
            set(&mut ex.payload, payload);
            set(&mut ex.table_stiffness, table_stiffness);
            to_files::<3>(csv, json, 1, |observe| {
                sim::panda_cartesian::run_cartesian(&ex, run, observe)
            })?
        };
        report(&r);
        return Ok(());
    }
    let (mut sc, name) = match (scenario, scenario_file) {
        (Some(p), _) => (preset(p)?.scenario(), preset(p)?.name().to_string()),
        (None, Some(path)) => {
            let text =
                std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            let sc = Scenario::from_toml(&text).map_err(|e| format!("{}: {e}", path.display()))?;
            (
                sc,
                path.file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default(),
            )
        }
        (None, None) => unreachable!("clap requires one of them"),
    };
    if let Some(dt) = dt {
        sc.dt = dt;
    }
    if let Some(t) = t_end {
        sc.t_end = t;
    }
    if let Some(t0) = t0 {
        sc.tank.t_0 = t0;
    }
    sc.validate().map_err(|e| e.to_string())?;
    let mut spec = RunSpec::new(controller);
    spec.update = tank_update;
    if let Some(f) = f_max {
        spec.f_max = f;
    }
    if assume_exact_model {
        spec = spec.assuming_exact_model();
    }
    if let Some(g) = model_error_gain {
        spec.model_error_gain = g;
    }
    spec.actuation = actuation;
    let (csv, json) = (csv.as_deref(), json.as_deref());
    let r = match dof {
        Dof::One => run_to_files::<1>(&sc, &name, spec, csv, json, 1),
        Dof::Three => run_to_files::<3>(&sc, &name, spec, csv, json, 1),
        Dof::Seven => run_to_files::<7>(&sc, &name, spec, csv, json, 1),
    }?;
    report(&r);
    Ok(())
}

fn report(r: &RunResult) {
    let s = &r.summary;
    eprintln!(
        "{} on {}: rms error {:.6}, max error {:.6}, passivity margin min {:.3e} J{}",
        s.controller,
        s.scenario,
        s.rms_error,
        s.max_abs_error,
        s.passivity_margin_min,
        r.summary
            .reason
            .as_deref()
            .map(|m| format!("; diverged: {m}"))
            .unwrap_or_default()
    );
}

/// Creates `p` (and its directory) for writing.
fn create(p: &Path) -> Result<BufWriter<File>, Failure> {
    if let Some(dir) = p.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    File::create(p)
        .map(BufWriter::new)
        .map_err(|e| format!("{}: {e}", p.display()))
}

fn opt(v: Option<f64>, prec: usize) -> String {
    v.map_or("-".into(), |v| format!("{v:.prec$}"))
}

fn paper(out: &Path, csv_every: usize, t_end: f64) -> Result<(), Failure> {
    if !(t_end > 0.0 && t_end.is_finite()) {
        return Err(format!(
            "--t-end must be a positive number of seconds, got {t_end}"
        ));
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let scenario = |p: Preset| {
        let mut sc = p.scenario();
        sc.t_end = t_end;
        sc
    };
    println!("Native runner, dt = 1 ms, t_end = {t_end} s, exact tank update.\n");
    println!("| scenario | controller | diverged at | rms error (m) | max error (m) | T min (J) | T max (J) | passivity margin min (J) |");
    println!("|---|---|---|---|---|---|---|---|");
    for p in Preset::ALL {
        for k in ControllerKind::ALL {
            let base = out.join(format!("{}-{}", p.name(), k.name()));
            let r = run_to_files::<1>(
                &scenario(p),
                p.name(),
                RunSpec::new(k),
                Some(&base.with_extension("csv")),
                Some(&base.with_extension("json")),
                csv_every,
            )?;
            let s = &r.summary;
            println!(
                "| {} | {} | {} | {:.4} | {:.4} | {} | {} | {:.3e} |",
                p.name(),
                k.name(),
                opt(s.t_diverged, 3),
                s.rms_error,
                s.max_abs_error,
                opt(s.tank_energy_min, 4),
                opt(s.tank_energy_max, 4),
                s.passivity_margin_min
            );
        }
    }
    println!(
        "\nPaper-mode tank update (the paper's ODE, forward Euler), `step` preset, dt = 1 ms.\n"
    );
    println!("| tank | T_0 (J) | diverged at | rms error (m) | max error (m) | T min (J) | T max (J) | passivity margin min (J) | message |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for k in [ControllerKind::Quadratic, ControllerKind::Exponential] {
        for t0 in [1.0, 1e-6, 0.0] {
            let mut sc = scenario(Preset::Step);
            sc.tank.t_0 = t0;
            let spec = RunSpec {
                update: TankUpdate::Paper,
                ..RunSpec::new(k)
            };
            let base = out.join(format!("paper-step-{}-T0_{t0:e}", k.name()));
            let r = run_to_files::<1>(
                &sc,
                "step",
                spec,
                Some(&base.with_extension("csv")),
                Some(&base.with_extension("json")),
                csv_every,
            )?;
            let s = &r.summary;
            println!(
                "| {} | {t0:e} | {} | {:.4} | {:.4} | {} | {} | {:.3e} | {} |",
                k.name(),
                opt(s.t_diverged, 3),
                s.rms_error,
                s.max_abs_error,
                opt(s.tank_energy_min, 6),
                opt(s.tank_energy_max, 4),
                s.passivity_margin_min,
                r.summary.reason.as_deref().unwrap_or("")
            );
        }
    }
    Ok(())
}

fn plan(path: &Path, engine: EngineArg) -> Result<(), Failure> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let engine = match engine {
        EngineArg::Fmu => study::Engine::Fmu,
        EngineArg::Native => study::Engine::Native,
    };
    let plan = study::plan(&text, dir, engine).map_err(|e| format!("{}: {e}", path.display()))?;
    println!(
        "{}",
        serde_json::to_string(&plan).expect("a plan serializes")
    );
    Ok(())
}

fn pose(out: &Path) -> Result<(), Failure> {
    use sim::panda_pose::{runs, table, write_rows, PoseSummary};
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut summaries = Vec::new();
    for (payload, name, ex, tank) in runs() {
        let rows = ex
            .run(tank)
            .map_err(|e| format!("the pose experiment ({name}, payload {payload} kg): {e:?}"))?;
        let base = out.join(format!("{name}-payload{payload}"));
        let csv = base.with_extension("csv");
        let file = std::fs::File::create(&csv).map_err(|e| format!("{}: {e}", csv.display()))?;
        write_rows(std::io::BufWriter::new(file), &rows)
            .map_err(|e| format!("{}: {e}", csv.display()))?;
        let summary = PoseSummary::of(&rows, tank);
        let json = base.with_extension("json");
        std::fs::write(
            &json,
            serde_json::to_string_pretty(&summary).expect("a summary serializes"),
        )
        .map_err(|e| format!("{}: {e}", json.display()))?;
        summaries.push((payload, name, summary));
    }
    print!("{}", table(&summaries));
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(args) => simulate(args),
        Command::Scenario { print } => preset(print).map(|p| print!("{}", p.scenario().to_toml())),
        Command::Sets => {
            for set in sim::panda::SETS {
                println!(
                    "{} {} {} {}",
                    set.name,
                    set.model.name(),
                    set.payload,
                    set.model_name()
                );
            }
            Ok(())
        }
        Command::Plan { study, engine } => plan(&study, engine),
        Command::Paper {
            out,
            csv_every,
            t_end,
        } => paper(&out, csv_every, t_end),
        Command::Pose { out } => pose(&out),
        Command::Arm => arm::run(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tank-impedance: {e}");
            ExitCode::from(2)
        }
    }
}
