//! The experiments' components, values and wiring.

use super::*;
use fmi_layer::Kind;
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
