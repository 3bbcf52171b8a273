//! One controller step (evaluate + commit; the step returned, built in the
//! caller's slot, and kept in the controller's) and one plant step, N = 1,
//! 3, 7,
//! one 1 ms step of the Panda as a plant (10 RK4 sub-steps), and one step of
//! the pose controller on the Panda.
//! `cargo bench --bench step`; docs/performance.md quotes the medians.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use tank_impedance_core::Choice;
use tank_impedance_core::{build_controller, ControllerKind, Plant, Vector};
use tank_impedance_sim::scenario::{ForceProfile, Preset};

fn controller_step<const N: usize>(c: &mut Criterion) {
    controller_step_with::<N>(c, false, Path::Returned);
    controller_step_with::<N>(c, false, Path::InPlace);
    controller_step_with::<N>(c, false, Path::Kept);
}

/// How the caller takes the step: returned (`evaluate`, the `Result` moved
/// into the caller's variable), built where it keeps it (`evaluate_into`
/// its slot, as the FMU does), or kept in the controller's own slot and
/// committed there (`evaluate_kept`, `commit_kept`: no copy of the memory).
#[derive(Clone, Copy, PartialEq)]
enum Path {
    Returned,
    InPlace,
    Kept,
}

/// `model_inputs`: the sample carries the robot model (`robot_model =
/// inputs`), here the configuration's own, so the step does the same work
/// plus checking and factoring the model.
fn controller_step_with<const N: usize>(c: &mut Criterion, model_inputs: bool, path: Path) {
    let sc = Preset::Step.scenario();
    let force = ForceProfile::new(&sc.force, N);
    let name = match (model_inputs, path) {
        (false, Path::Returned) => format!("controller_step/N={N}"),
        (false, Path::InPlace) => format!("controller_step_in_place/N={N}"),
        (false, Path::Kept) => format!("controller_step_kept/N={N}"),
        (true, Path::Kept) => format!("controller_step_model_inputs_kept/N={N}"),
        (true, Path::Returned) => format!("controller_step_model_inputs/N={N}"),
        (true, Path::InPlace) => format!("controller_step_model_inputs_in_place/N={N}"),
    };
    let mut group = c.benchmark_group(name);
    for kind in ControllerKind::ALL {
        let mut ctrl = build_controller(kind, &sc.controller_config::<N>()).unwrap();
        let mut plant =
            Plant::new(sc.plant_params::<N>(), Vector::zeros(), Vector::zeros()).unwrap();
        // a realistic state: 10 s into the step scenario
        for k in 0..=10_000 {
            let s = sc.sample::<N>(k as f64 * sc.dt, plant.x, plant.v, &force);
            let step = ctrl.evaluate(&s, sc.dt).unwrap();
            plant.step(step.f_tau(), &s.f_ext, sc.dt);
            ctrl.commit(&step);
        }
        // the bench's step: the next sample, from the state after 10 s (a
        // step of dt, not a master's re-read of the same sample)
        let state = ctrl.state();
        let mut s = sc.sample::<N>(10_001.0 * sc.dt, plant.x, plant.v, &force);
        if model_inputs {
            s.robot = Some(sc.controller_config::<N>().robot);
        }
        let mut slot = None;
        group.bench_function(BenchmarkId::from_parameter(kind.name()), |b| match path {
            Path::Returned => b.iter(|| {
                ctrl.set_state(state).unwrap();
                let step = ctrl.evaluate(black_box(&s), sc.dt).unwrap();
                ctrl.commit(&step);
                black_box(*step.f_tau())
            }),
            Path::InPlace => b.iter(|| {
                ctrl.set_state(state).unwrap();
                ctrl.evaluate_into(black_box(&s), sc.dt, &mut slot).unwrap();
                let step = slot.as_ref().unwrap();
                ctrl.commit(step);
                black_box(*step.f_tau())
            }),
            Path::Kept => b.iter(|| {
                ctrl.set_state(state).unwrap();
                let f = *ctrl.evaluate_kept(black_box(&s), sc.dt).unwrap().f_tau();
                ctrl.commit_kept();
                black_box(f)
            }),
        });
    }
    group.finish();
}

fn plant_step<const N: usize>(c: &mut Criterion) {
    let sc = Preset::Step.scenario();
    let mut plant =
        Plant::new(sc.plant_params::<N>(), Vector::zeros(), Vector::repeat(1.0)).unwrap();
    let f = Vector::<N>::repeat(0.5);
    plant.step(&f, &f, sc.dt);
    c.bench_function(&format!("plant_step/N={N}"), |b| {
        b.iter(|| {
            plant.step(black_box(&f), black_box(&f), sc.dt);
            black_box(plant.x)
        })
    });
}

/// The Panda as the plant of its experiments: one 1 ms step at its default
/// integrator (2 RK4 sub-steps, 8 ABA) from a moving state.
fn panda_plant_step(c: &mut Criterion) {
    use tank_impedance_arm::{panda, JointVector};
    let chain = panda::panda(panda::GRAVITY.into()).unwrap();
    let q = panda::ready() + JointVector::<7>::repeat(0.1);
    let dq = JointVector::<7>::from_fn(|i, _| 0.3 - 0.1 * i as f64);
    let tau = JointVector::<7>::repeat(1.0);
    let mut plant = tank_impedance_sim::ArmPlant::new(chain, JointVector::zeros(), q, dq);
    let start = plant.state;
    c.bench_function("panda plant step 1 ms", |b| {
        b.iter(|| {
            plant.state = start;
            plant.step(black_box(&tau), 1e-3).unwrap();
        })
    });
}

/// One step (evaluate + commit) of the pose controller on the Panda at a
/// moving state, with the null space, the joint-limit spring and the
/// clamps, and a desired stiffness the tank pays for (docs/controller.md §19).
fn pose_controller_step(c: &mut Criterion) {
    use tank_impedance_arm::nalgebra::Vector6;
    use tank_impedance_arm::{panda, JointVector};
    use tank_impedance_core::pose::Pose;
    use tank_impedance_core::pose_control::PoseSample;
    use tank_impedance_sim::panda_pose::PoseExperiment;
    let ex = PoseExperiment::default();
    let model = panda::panda(panda::GRAVITY.into()).unwrap();
    let q = panda::ready() + JointVector::<7>::repeat(0.1);
    let dq = JointVector::<7>::from_fn(|i, _| 0.3 - 0.1 * i as f64);
    let k = model.kinematics(&q);
    let pose = Pose {
        position: k.tip_origin,
        orientation: k.tip_orientation(),
    };
    let mut goal = pose;
    goal.position.x += 0.01;
    let mut sample = PoseSample {
        t: 0.0,
        q,
        dq,
        pose,
        jacobian: model.tip_jacobian(&k),
        mass: model.mass_matrix(&k),
        coriolis: model.coriolis_matrix(&k, &dq) * dq,
        gravity: model.gravity_torque(&k),
        wrench: Vector6::new(20.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        goal,
        goal_twist: Vector6::zeros(),
        goal_accel: Vector6::zeros(),
        // less inertia and damping than the constant impedance, more
        // stiffness: the time-varying part the tank pays for
        lambda_d: ex.lambda_c() * 0.3,
        d_d: ex.d_c() * 0.0,
        k_d: ex.k_c() * 3.0,
        posture: panda::ready(),
        jacobian_rate_dq: None,
    };
    // the valve open, and searched (a tank at T_min that the stiffness
    // would overdraw)
    for (name, t_0) in [
        ("valve open", ex.tank.t_0),
        ("valve searched", ex.tank.t_min),
    ] {
        let mut controller = PoseExperiment {
            tank: tank_impedance_core::TankParams { t_0, ..ex.tank },
            ..ex
        }
        .controller(true);
        let start = sample;
        let first = controller.evaluate(&sample, 1e-3).unwrap();
        controller.commit(&first);
        let valve = first.valve;
        c.bench_function(
            &format!("pose controller step (7 joints, {name}: {valve:.2})"),
            |b| {
                b.iter(|| {
                    sample.t += 1e-3;
                    let step = controller.evaluate(black_box(&sample), 1e-3).unwrap();
                    black_box(step.valve);
                })
            },
        );
        sample = start;
    }
}

fn all(c: &mut Criterion) {
    controller_step::<1>(c);
    controller_step::<3>(c);
    controller_step::<7>(c);
    controller_step_with::<7>(c, true, Path::Returned);
    controller_step_with::<7>(c, true, Path::InPlace);
    controller_step_with::<7>(c, true, Path::Kept);
    plant_step::<1>(c);
    plant_step::<3>(c);
    plant_step::<7>(c);
    panda_plant_step(c);
    pose_controller_step(c);
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = all
}
criterion_main!(benches);
