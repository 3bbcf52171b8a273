//! The Panda's joint-space experiment in the native runner
//! (`tank-impedance simulate --scenario panda-joints`): with the model from
//! the inputs the tank controllers keep T >= 0.65 T_min after 10 ms and the
//! loop passive; an unknown 1 kg payload with model_error_gain 0.5 keeps
//! T >= 0; a model frozen at the start pose costs the tank far more.

use tank_impedance_core::ControllerKind;
use tank_impedance_sim::panda::{run_joints, ArmRun, JointExperiment};
use tank_impedance_sim::RobotModelSource;

fn run(
    kind: ControllerKind,
    model: RobotModelSource,
    payload: f64,
    gain: f64,
) -> (tank_impedance_sim::Summary, f64) {
    let ex = JointExperiment {
        model,
        payload,
        ..Default::default()
    };
    let mut t_after = f64::INFINITY;
    let r = run_joints(
        &ex,
        ArmRun {
            model_error_gain: gain,
            ..ArmRun::new(kind)
        },
        |s, o| {
            if s.t >= 0.01 {
                t_after = t_after.min(o.tank_energy().unwrap_or(f64::INFINITY));
            }
        },
    )
    .unwrap();
    (r.summary, t_after)
}

#[test]
fn the_tank_controllers_keep_the_arm_passive_with_its_model_from_the_inputs() {
    let t_min = JointExperiment::default().tank.t_min;
    for kind in [ControllerKind::Quadratic, ControllerKind::Exponential] {
        let (exact, t_after) = run(kind, RobotModelSource::Inputs, 0.0, 0.0);
        assert!(!exact.diverged, "{kind:?}: {:?}", exact.reason);
        assert!(exact.tank_energy_min.unwrap() >= 0.0);
        assert!(t_after >= 0.65 * t_min, "{kind:?}: {t_after}");
        assert!(exact.passivity_margin_min >= -1e-9, "{kind:?}");
        assert!(
            exact.max_abs_error < 0.2,
            "{kind:?}: {}",
            exact.max_abs_error
        );
        // the tank is used: it reaches T_min
        assert!(exact.tank_energy_min.unwrap() < 1.01 * t_min);

        let (frozen, _) = run(kind, RobotModelSource::Parameters, 0.0, 0.0);
        let (me_exact, me_frozen) = (
            exact.model_error_energy.unwrap().abs(),
            frozen.model_error_energy.unwrap().abs(),
        );
        // measured: 0.16 J frozen, 2.6e-3 J from the inputs (the model's change
        // within each step, docs/controller.md §15)
        assert!(me_frozen > 30.0 * me_exact, "{me_frozen} {me_exact}");

        let (loaded, _) = run(kind, RobotModelSource::Inputs, 1.0, 0.5);
        assert!(!loaded.diverged);
        assert!(loaded.tank_energy_min.unwrap() >= 0.0, "{kind:?}");
    }
}

#[test]
fn the_conventional_controller_is_not_passive_with_a_payload() {
    let (loaded, _) = run(
        ControllerKind::Conventional,
        RobotModelSource::Inputs,
        1.0,
        0.5,
    );
    assert!(!loaded.diverged);
    assert!(
        loaded.passivity_margin_min < -0.1,
        "{}",
        loaded.passivity_margin_min
    );
}
