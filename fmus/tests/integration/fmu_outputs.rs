//! Every output of every model, read through the FMI functions by the name the
//! committed modelDescription.xml gives it, equals what the model computes
//! natively. The three FMUs run in process (their `extern "C"` functions are
//! ordinary Rust functions here), coupled as a master couples them, beside
//! the native runner on the same scenario: a value reference that points at
//! the wrong quantity (say `T` and `x_t` swapped) fails `cargo test`, with no
//! built `.so` needed.

use fmi_layer::fmi2 as abi;
use fmi_layer::fmi_sys::fmi2::*;
use fmu_harness::ModelDescription;
use std::ffi::CString;
use tank_impedance_core::{ControllerKind, Plant, Sample, Step};
// the models the FMI layer's functions instantiate
use tank_impedance_fmus as _;
use tank_impedance_sim::scenario::Preset;
use tank_impedance_sim::{self as sim, RunSpec};

/// One model, instantiated in process from its committed XML.
struct Fmu {
    md: ModelDescription,
    c: fmi2Component,
}

impl Fmu {
    fn new(id: &str) -> Self {
        let path = format!(
            "{}/../modelDescription/{id}.xml",
            env!("CARGO_MANIFEST_DIR")
        );
        let md =
            ModelDescription::parse(&std::fs::read_to_string(&path).expect("the committed XML"))
                .unwrap();
        let cb = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let (name, guid) = (
            CString::new(id).unwrap(),
            CString::new(md.guid.clone()).unwrap(),
        );
        let c = unsafe {
            fmi_layer::fmi2::fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{id}");
        unsafe {
            assert_eq!(abi::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(abi::fmi2EnterInitializationMode(c), 0);
        }
        Fmu { md, c }
    }

    fn init(&self) {
        assert_eq!(unsafe { abi::fmi2ExitInitializationMode(self.c) }, 0);
    }

    /// The value references of a vector (`x` or `x[1]..x[N]`) or a matrix
    /// (`K` or `K[1,1]..K[N,N]`, row-major), found by name.
    fn vrs(&self, name: &str, n: usize, matrix: bool) -> Vec<u32> {
        if n == 1 {
            return vec![self.md.vr(name)];
        }
        if matrix {
            (1..=n)
                .flat_map(|i| (1..=n).map(move |j| (i, j)))
                .map(|(i, j)| self.md.vr(&format!("{name}[{i},{j}]")))
                .collect()
        } else {
            (1..=n)
                .map(|i| self.md.vr(&format!("{name}[{i}]")))
                .collect()
        }
    }

    fn set(&self, name: &str, n: usize, matrix: bool, values: &[f64]) {
        let vrs = self.vrs(name, n, matrix);
        assert_eq!(vrs.len(), values.len(), "{name}");
        assert_eq!(
            unsafe { abi::fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
            0,
            "{name}"
        );
    }

    fn get(&self, name: &str, n: usize, matrix: bool) -> Vec<f64> {
        let vrs = self.vrs(name, n, matrix);
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(
            unsafe { abi::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            0,
            "{name}"
        );
        out
    }

    fn step(&self, t: f64, h: f64) {
        assert_eq!(unsafe { abi::fmi2DoStep(self.c, t, h, 0) }, 0);
    }

    /// Every output the XML declares, so that none is left unchecked.
    fn output_names(&self) -> Vec<String> {
        self.md
            .variables()
            .iter()
            .filter(|v| v.causality == "output")
            .map(|v| v.name.clone())
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { abi::fmi2FreeInstance(self.c) }
    }
}

fn row_major<const N: usize>(m: &tank_impedance_core::Matrix<N>) -> Vec<f64> {
    (0..N)
        .flat_map(|i| (0..N).map(move |j| m[(i, j)]))
        .collect()
}

#[track_caller]
fn same(what: &str, k: usize, fmu: &[f64], native: &[f64]) {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        bits(fmu),
        bits(native),
        "{what} at step {k}: the FMU reads {fmu:?}, the model computes {native:?}"
    );
}

/// The step preset up to `t_end`, with a new goal `goal = (offset, time)`
/// if given.
fn closed_loop<const N: usize>(
    suffix: &str,
    kind: ControllerKind,
    t_end: f64,
    goal: Option<(f64, f64)>,
) {
    let mut sc = Preset::Step.scenario();
    sc.t_end = t_end;
    if let Some((offset, time)) = goal {
        sc.trajectory.goal_offset = offset;
        sc.trajectory.goal_time = time;
    }
    let mut native: Vec<(Sample<N>, Step<N>)> = Vec::new();
    let r = sim::run::<N>(&sc, "step", RunSpec::new(kind), |s, o| {
        native.push((*s, *o))
    })
    .unwrap();
    assert!(!r.summary.diverged);

    let scen = Fmu::new(&format!("ImpedanceScenario{suffix}"));
    let ctrl = Fmu::new(&format!("TankImpedanceController{suffix}"));
    let plant = Fmu::new(&format!("ImpedancePlant{suffix}"));
    if let Some((offset, time)) = goal {
        for (name, value) in [
            ("trajectory.goal_offset", offset),
            ("trajectory.goal_time", time),
        ] {
            let vr = scen.md.vr(name);
            assert_eq!(unsafe { abi::fmi2SetReal(scen.c, &vr, 1, &value) }, 0);
        }
    }
    let code = ControllerKind::ALL.iter().position(|&k| k == kind).unwrap() as i32 + 1;
    assert_eq!(
        unsafe { abi::fmi2SetInteger(ctrl.c, &ctrl.md.vr("controller"), 1, &code) },
        0
    );
    for f in [&scen, &ctrl, &plant] {
        f.init();
    }
    let mut t = 0.0;
    let mut closed = 0;
    for (k, (s, o)) in native.iter().enumerate() {
        // the scenario: every output against the native sample
        for (name, matrix, want) in [
            ("x_d", false, s.x_d.as_slice().to_vec()),
            ("v_d", false, s.v_d.as_slice().to_vec()),
            ("a_d", false, s.a_d.as_slice().to_vec()),
            ("Lambda_d", true, row_major(&s.lambda_d)),
            ("D_d", true, row_major(&s.d_d)),
            ("K_d", true, row_major(&s.k_d)),
            ("F_ext", false, s.f_ext.as_slice().to_vec()),
            ("Lambda_v", true, row_major(&sc.variable_parts::<N>(s.t).0)),
            ("D_v", true, row_major(&sc.variable_parts::<N>(s.t).1)),
            ("K_v", true, row_major(&sc.variable_parts::<N>(s.t).2)),
        ] {
            same(
                &format!("ImpedanceScenario.{name}"),
                k,
                &scen.get(name, N, matrix),
                &want,
            );
        }
        // the plant's state
        same(
            "ImpedancePlant.x",
            k,
            &plant.get("x", N, false),
            s.x.as_slice(),
        );
        same(
            "ImpedancePlant.v",
            k,
            &plant.get("v", N, false),
            s.v.as_slice(),
        );
        // the controller, fed what the master reads
        for (name, matrix) in [
            ("x_d", false),
            ("v_d", false),
            ("a_d", false),
            ("Lambda_v", true),
            ("D_v", true),
            ("K_v", true),
            ("F_ext", false),
        ] {
            ctrl.set(name, N, matrix, &scen.get(name, N, matrix));
        }
        ctrl.set("x", N, false, &plant.get("x", N, false));
        ctrl.set("v", N, false, &plant.get("v", N, false));
        same(
            "F_tau",
            k,
            &ctrl.get("F_tau", N, false),
            o.f_tau().as_slice(),
        );
        same("e", k, &ctrl.get("e", N, false), o.e().as_slice());
        for (name, want) in [
            ("T", o.tank_energy().unwrap_or(0.0)),
            ("x_t", o.x_t().unwrap_or(0.0)),
            ("sigma", o.sigma().unwrap_or(0.0)),
            ("valve", o.valve()),
            ("P_tank", o.p_tank()),
            ("passivity_margin", o.passivity_margin()),
        ] {
            same(name, k, &ctrl.get(name, 1, false), &[want]);
        }
        same(
            "model_error_energy",
            k,
            &ctrl.get("model_error_energy", 1, false),
            &[o.model_error_energy()],
        );
        same(
            "F_model_error",
            k,
            &ctrl.get("F_model_error", N, false),
            o.model_error_force().as_slice(),
        );
        same(
            "reference_energy",
            k,
            &ctrl.get("reference_energy", 1, false),
            &[o.reference_energy()],
        );
        closed += (o.valve() < 1.0) as usize;
        // the plant's acceleration under the force it is given
        let (f_tau, f_ext) = (ctrl.get("F_tau", N, false), scen.get("F_ext", N, false));
        plant.set("F_tau", N, false, &f_tau);
        plant.set("F_ext", N, false, &f_ext);
        let native_plant = Plant::new(sc.plant_params::<N>(), s.x, s.v).unwrap();
        let a = native_plant.acceleration(&s_vec(&f_tau), &s_vec(&f_ext));
        same(
            "ImpedancePlant.a",
            k,
            &plant.get("a", N, false),
            a.as_slice(),
        );
        // no wall here: nothing touches the robot, the sensor reads F_ext
        same(
            "ImpedancePlant.F_env",
            k,
            &plant.get("F_env", N, false),
            &vec![0.0; N],
        );
        same(
            "ImpedancePlant.F_sensed",
            k,
            &plant.get("F_sensed", N, false),
            &f_ext,
        );
        if k + 1 == native.len() {
            break;
        }
        for f in [&scen, &ctrl, &plant] {
            f.step(t, sc.dt);
        }
        t += sc.dt;
    }
    if kind != ControllerKind::Conventional {
        assert!(
            closed > 0,
            "the valve closed at some point, so valve = 1 everywhere cannot pass"
        );
    }
    let jumped = native.last().unwrap().1.reference_energy();
    assert_eq!(
        jumped != 0.0,
        goal.is_some(),
        "reference_energy {jumped} J is compared above"
    );
    // every output of each XML was compared above
    for (f, names) in [
        (
            &scen,
            vec![
                "x_d", "v_d", "a_d", "Lambda_d", "D_d", "K_d", "F_ext", "Lambda_v", "D_v", "K_v",
            ],
        ),
        (&plant, vec!["x", "v", "a", "F_env", "F_sensed"]),
    ] {
        assert_eq!(
            strip(f.output_names()),
            names.iter().map(|s| s.to_string()).collect::<Vec<_>>()
        );
    }
    assert_eq!(
        strip(ctrl.output_names()),
        [
            "F_tau",
            "e",
            "T",
            "x_t",
            "sigma",
            "valve",
            "P_tank",
            "passivity_margin",
            "model_error_energy",
            "F_model_error",
            "reference_energy"
        ]
    );
}

fn s_vec<const N: usize>(v: &[f64]) -> tank_impedance_core::Vector<N> {
    tank_impedance_core::Vector::<N>::from_column_slice(v)
}

/// Output names with their `[i]` / `[i,j]` suffixes removed, in order, once each.
fn strip(names: Vec<String>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for n in names {
        let base = n.split('[').next().unwrap().to_string();
        if out.last() != Some(&base) {
            out.push(base);
        }
    }
    out
}

#[test]
fn every_output_of_the_three_fmus_is_what_the_model_computes_n1() {
    closed_loop::<1>("", ControllerKind::Exponential, 100.0, None);
    closed_loop::<1>("", ControllerKind::Quadratic, 100.0, Some((2.0, 30.0)));
    closed_loop::<1>("", ControllerKind::Conventional, 30.0, Some((-1.0, 10.0)));
}

#[test]
fn every_output_of_the_three_fmus_is_what_the_model_computes_n3() {
    closed_loop::<3>("3", ControllerKind::Exponential, 100.0, Some((2.0, 30.0)));
}

/// One rule for T_0: the CLI's path (ControllerConfig::validate, via the
/// scenario) and the FMU's fmi2ExitInitializationMode accept and refuse the
/// same values, with the exact and with the paper update.
#[test]
fn the_cli_and_the_fmu_agree_on_t_0() {
    use tank_impedance_core::TankUpdate;
    for update in [TankUpdate::Exact, TankUpdate::Paper] {
        for t_0 in [0.0, 0.05, 0.1, 1.0, 20.0, 25.0, -1.0] {
            let mut sc = Preset::Step.scenario();
            sc.tank.t_0 = t_0;
            sc.t_end = 0.01;
            let spec = RunSpec {
                update,
                ..RunSpec::new(ControllerKind::Exponential)
            };
            // accepted: validated and running past t = 0 (the paper's tanks cannot
            // start empty: the CLI reports a divergence at t = 0, the FMU refuses
            // to initialize)
            let cli_accepts = sim::run::<1>(&sc, "step", spec, |_, _| {})
                .is_ok_and(|r| r.summary.t_diverged != Some(0.0));
            let fmu = Fmu::new("TankImpedanceController");
            let code = if update == TankUpdate::Exact { 1 } else { 2 };
            let accepted = unsafe {
                abi::fmi2SetInteger(fmu.c, &fmu.md.vr("tank_update"), 1, &code) == 0
                    && abi::fmi2SetReal(fmu.c, &fmu.md.vr("T_0"), 1, &t_0) == 0
                    && abi::fmi2ExitInitializationMode(fmu.c) == 0
            };
            assert_eq!(
                cli_accepts, accepted,
                "T_0 = {t_0} with the {update:?} update"
            );
        }
    }
}
