//! Every experiment in the native order, under a Jacobi master and with the
//! plant holding each force 1 and 2 samples late (docs/controller.md §16):
//! the paper's presets at N = 1 and 3, the Panda in joint and task space
//! with the model from the inputs and frozen, no payload and 1 kg,
//! `model_error_gain` 0 and 0.5. The controller is told the delay, as the
//! FMU detects a Jacobi master. And with delays of 1 to 3 samples the tank
//! controllers are at least as stable as the conventional one.

use tank_impedance_core::{Choice, ControllerKind};
use tank_impedance_sim::panda::{run_joints, ArmRun, JointExperiment};
use tank_impedance_sim::panda_cartesian::{run_cartesian, CartesianExperiment};
use tank_impedance_sim::runner::Actuation;
use tank_impedance_sim::RobotModelSource;
use tank_impedance_sim::{Preset, RunSpec, Summary};

/// The orders: native, Jacobi, and a robot's cycle of 1 and 2 samples.
const ORDERS: [(&str, Actuation); 4] = [
    (
        "native",
        Actuation {
            delay: 0,
            jacobi: false,
            told: None,
        },
    ),
    (
        "jacobi",
        Actuation {
            delay: 0,
            jacobi: true,
            told: None,
        },
    ),
    (
        "delay 1",
        Actuation {
            delay: 1,
            jacobi: false,
            told: None,
        },
    ),
    (
        "delay 2",
        Actuation {
            delay: 2,
            jacobi: false,
            told: None,
        },
    ),
];

fn paper(preset: Preset, dof: usize, kind: ControllerKind, actuation: Actuation) -> Summary {
    let spec = RunSpec {
        actuation,
        ..RunSpec::new(kind)
    };
    let s = preset.scenario();
    let r = match dof {
        1 => tank_impedance_sim::run::<1>(&s, preset.name(), spec, |_, _| {}),
        _ => tank_impedance_sim::run::<3>(&s, preset.name(), spec, |_, _| {}),
    };
    r.unwrap().summary
}

/// (joints?, model, payload, gain) as the experiments' parameter sets.
fn arm(
    joints: bool,
    model: RobotModelSource,
    payload: f64,
    gain: f64,
    kind: ControllerKind,
    actuation: Actuation,
) -> Summary {
    let run = ArmRun {
        model_error_gain: gain,
        actuation,
        ..ArmRun::new(kind)
    };
    // long enough for their events: the 5 N m step at 2 s; the table from
    // 3.25 s and the new goal at 7 s
    let r = if joints {
        let ex = JointExperiment {
            model,
            payload,
            t_end: 3.0,
            ..Default::default()
        };
        run_joints(&ex, run, |_, _| {})
    } else {
        let ex = CartesianExperiment {
            model,
            payload,
            t_end: 8.0,
            ..Default::default()
        };
        run_cartesian(&ex, run, |_, _| {})
    };
    r.unwrap().summary
}

/// What every run must show: no divergence, `T >= 0`, the native order's
/// tracking within 1.5 times, and (where passivity is kept) the margin.
fn check(what: &str, native: &Summary, s: &Summary, margin_floor: f64) {
    assert!(!s.diverged, "{what}: {s:?}");
    assert!(s.tank_energy_min.unwrap() >= 0.0, "{what}: {s:?}");
    assert!(
        s.rms_error <= 1.5 * native.rms_error,
        "{what}: rms {} against {} native",
        s.rms_error,
        native.rms_error
    );
    assert!(
        s.passivity_margin_min >= margin_floor,
        "{what}: margin {} < {margin_floor}",
        s.passivity_margin_min
    );
}

#[test]
fn the_paper_presets_stay_passive_in_every_order() {
    for preset in Preset::ALL {
        for dof in [1, 3] {
            for kind in [ControllerKind::Quadratic, ControllerKind::Exponential] {
                let native = paper(preset, dof, kind, ORDERS[0].1);
                for (name, order) in ORDERS {
                    let s = paper(preset, dof, kind, order);
                    let what = format!("{} N={dof} {} {name}", preset.name(), kind.name());
                    check(&what, &native, &s, -1e-9);
                    // the valve still plans to keep T_min, to the same
                    // undershoot as the native order's (1e-11 J)
                    assert!(s.tank_energy_min.unwrap() >= 0.1 - 1e-9, "{what}: {s:?}");
                }
            }
        }
    }
}

#[test]
fn the_panda_stays_passive_in_every_order() {
    use RobotModelSource::{Inputs, Parameters};
    for joints in [true, false] {
        for model in [Inputs, Parameters] {
            for payload in [0.0, 1.0] {
                for gain in [0.0, 0.5] {
                    let kind = ControllerKind::Exponential;
                    let native = arm(joints, model, payload, gain, kind, ORDERS[0].1);
                    for (name, order) in ORDERS {
                        let s = arm(joints, model, payload, gain, kind, order);
                        let what = format!(
                            "{} {model:?} payload {payload} gain {gain} {name}",
                            if joints { "joints" } else { "cartesian" }
                        );
                        // passive wherever the controller can know what acts:
                        // one sample late, and in task space. Two samples
                        // late, the joints' 5 N m step acts unannounced on the
                        // light wrist for two steps; that debt (at most 0.3 J,
                        // docs/controller.md §16) is in the margin, and the
                        // conventional controller loses 1.3 J there
                        let floor = if joints && order.samples() == 2 {
                            let conventional = arm(
                                joints,
                                model,
                                payload,
                                gain,
                                ControllerKind::Conventional,
                                order,
                            );
                            assert!(!conventional.diverged);
                            assert!(
                                s.passivity_margin_min >= conventional.passivity_margin_min,
                                "{what}: the tank's debt beyond the conventional one's"
                            );
                            -0.3
                        } else {
                            -1e-9
                        };
                        check(&what, &native, &s, floor);
                    }
                }
            }
        }
    }
}

#[test]
fn with_a_delay_the_tanks_are_at_least_as_stable_as_the_conventional_controller() {
    // the arm (joint space, its model from the inputs) and the point mass
    // (the step preset at N = 3, 40 s: before the paper's Lambda_d crosses 0
    // at 47 s, where the conventional controller diverges anyway)
    for delay in 1..=3 {
        let order = Actuation {
            delay,
            ..Actuation::default()
        };
        let run_arm = |kind| arm(true, RobotModelSource::Inputs, 0.0, 0.5, kind, order);
        let conventional = run_arm(ControllerKind::Conventional);
        let tank = run_arm(ControllerKind::Exponential);
        assert!(!conventional.diverged, "delay {delay}: {conventional:?}");
        assert!(!tank.diverged, "delay {delay}: {tank:?}");
        assert!(
            tank.max_abs_error <= conventional.max_abs_error,
            "arm, delay {delay}: {} against {}",
            tank.max_abs_error,
            conventional.max_abs_error
        );
        assert!(tank.tank_energy_min.unwrap() >= 0.0);

        let mut s = Preset::Step.scenario();
        s.t_end = 40.0;
        let mass = |kind| {
            let spec = RunSpec {
                actuation: order,
                ..RunSpec::new(kind)
            };
            tank_impedance_sim::run::<3>(&s, "step", spec, |_, _| {})
                .unwrap()
                .summary
        };
        let (conventional, tank) = (
            mass(ControllerKind::Conventional),
            mass(ControllerKind::Exponential),
        );
        assert!(!conventional.diverged && !tank.diverged, "delay {delay}");
        // the tank's error is bounded by the conventional one's (it realises
        // the same impedance while it can pay) and it stays passive
        assert!(
            tank.max_abs_error <= 1.01 * conventional.max_abs_error,
            "mass, delay {delay}"
        );
        assert!(
            tank.passivity_margin_min >= -1e-9,
            "mass, delay {delay}: {tank:?}"
        );
    }
}

#[test]
fn a_controller_not_told_of_the_delay_is_what_the_issue_saw() {
    // one sample late and not told (the FMU before it detected a Jacobi
    // master): the joints diverge after the 5 N m step, the drain hidden
    // from nothing now: T stops at 0 and the margin shows the energy
    let order = Actuation {
        delay: 1,
        jacobi: false,
        told: Some(0),
    };
    let s = arm(
        true,
        RobotModelSource::Inputs,
        0.0,
        0.5,
        ControllerKind::Exponential,
        order,
    );
    assert!(s.diverged, "{s:?}");
    assert_eq!(s.tank_energy_min, Some(0.0));
    assert!(s.passivity_margin_min < -1.0, "{s:?}");
}
