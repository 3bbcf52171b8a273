//! Forces that act late, as a property (docs/controller.md §16): a coupled
//! 2-DOF robot whose model comes with each sample, a time-varying stiffness
//! the tank pays for, and a plant that holds each force 0, 1 or 2 samples
//! late, the delay switching at random times (the controller is told, as the
//! FMU tells it when it sees a Jacobi master). The run starts with up to
//! three garbage samples (a master whose connectors start at 0 or anywhere),
//! and now and then the model input is not a model (zeros, asymmetric, not
//! positive definite).
//!
//! At every sample: `T >= 0`, and a debt of the books is in the margin. Without garbage samples the books stay where the native
//! order's undershoot allows (`T_min` less 25 %, docs/controller.md §6), so
//! the margin is `>= -1e-9` J. The forces computed from garbage samples do
//! act on the robot later, and the energy they give it is the loop's: told
//! as a debt. Every refused sample names `Lambda_m` and what is wrong, and
//! leaves the controller as it was.
//!
//! CI budget: 48 cases (a fixed seed), about 2 s. PROPTEST_CASES and
//! PROPTEST_RNG_SEED widen the search.

use proptest::prelude::*;
use std::collections::VecDeque;
use tank_impedance_core::{
    build_controller, ControllerConfig, ControllerKind, Matrix, Plant, PlantParams, RobotModel,
    Sample, TankParams, Vector,
};

type V = Vector<2>;
type M = Matrix<2>;

#[derive(Debug, Clone)]
struct Case {
    dt: f64,
    steps: usize,
    /// (from step, delay) in order.
    delays: Vec<(usize, usize)>,
    garbage: Vec<(f64, f64)>,
    /// (step, which non-model).
    bad_models: Vec<(usize, u8)>,
    inertia: (f64, f64, f64),
    stiffness: (f64, f64),
    t_0: f64,
    kind: ControllerKind,
}

fn case() -> impl Strategy<Value = Case> {
    (
        (5e-4..5e-3f64, 500..3000usize),
        prop::collection::vec((1..3000usize, 0..3usize), 1..6),
        prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64), 0..4),
        prop::collection::vec((1..3000usize, 0..3u8), 0..5),
        (0.5..5.0f64, 0.5..5.0f64, -0.4..0.4f64),
        (0.0..2.0f64, 0.2..3.0f64),
        (0.05..2.0f64, any::<bool>()),
    )
        .prop_map(
            |((dt, steps), mut delays, garbage, bad_models, inertia, stiffness, (t_0, quad))| {
                delays.sort();
                delays.insert(0, (0, delays[0].1));
                Case {
                    dt,
                    steps,
                    delays,
                    garbage,
                    bad_models,
                    inertia,
                    stiffness,
                    t_0,
                    kind: if quad {
                        ControllerKind::Quadratic
                    } else {
                        ControllerKind::Exponential
                    },
                }
            },
        )
}

fn run(c: &Case) -> Result<(), TestCaseError> {
    let (a, b, coupling) = c.inertia;
    let off = coupling * (a * b).sqrt();
    let robot = RobotModel {
        lambda: M::new(a, off, off, b),
        mu: M::new(0.1, 0.02, 0.02, 0.05),
    };
    let cfg = ControllerConfig::<2> {
        lambda_c: M::new(2.0, 0.3, 0.3, 1.5),
        d_c: M::new(1.0, 0.1, 0.1, 0.8),
        k_c: M::new(8.0, 1.0, 1.0, 6.0),
        robot,
        tank: TankParams {
            t_max: 20.0,
            t_min: 0.1,
            t_0: c.t_0,
        },
        model_error_gain: 0.5,
        ..ControllerConfig::default()
    };
    let mut ctrl = build_controller(c.kind, &cfg).unwrap();
    let mut plant = Plant::new(PlantParams::from(&robot), V::new(0.2, -0.1), V::zeros()).unwrap();
    let mut in_flight: VecDeque<V> = VecDeque::new();
    let mut delay = c.delays[0].1;
    let (amp, w) = c.stiffness;
    let floor = 0.75 * c.t_0.min(cfg.tank.t_min);
    for k in 0..c.steps {
        if let Some(&(_, d)) = c.delays.iter().rev().find(|(from, _)| *from == k) {
            delay = d;
        }
        ctrl.set_actuation_delay(delay);
        let t = k as f64 * c.dt;
        let (x, v) = match c.garbage.get(k) {
            Some(&(x, v)) => (V::new(x, -x), V::new(v, 0.5 * v)),
            None => (plant.x, plant.v),
        };
        let mut s = Sample::new(t, &cfg, x, v);
        s.x_d = V::new(0.3 * (w * t).sin(), 0.2 * (w * t).cos());
        s.v_d = V::new(0.3 * w * (w * t).cos(), -0.2 * w * (w * t).sin());
        s.a_d = V::new(-0.3 * w * w * (w * t).sin(), -0.2 * w * w * (w * t).cos());
        s.k_d = cfg.k_c * (1.0 + amp * (0.7 * t).sin());
        let mut model = robot;
        if let Some(&(_, which)) = c.bad_models.iter().find(|(at, _)| *at == k) {
            model.lambda = match which {
                0 => M::zeros(),
                1 => M::new(a, off + 1.0, off, b),
                _ => M::new(a, 3.0 * (a * b).sqrt(), 3.0 * (a * b).sqrt(), b),
            };
        }
        s.robot = Some(model);
        if model != robot {
            // refused, by name, and nothing changes; the master then sends
            // the arm's model
            let before = ctrl.state();
            let text = match ctrl.evaluate(&s, c.dt) {
                Err(e) => e.to_string(),
                Ok(_) => return Err(TestCaseError::fail(format!("{model:?} accepted"))),
            };
            prop_assert!(text.contains("Lambda_m"), "{text}");
            prop_assert!(
                text.contains("symmetric") || text.contains("positive definite"),
                "{text}"
            );
            prop_assert_eq!(ctrl.state(), before);
            s.robot = Some(robot);
        }
        let step = ctrl
            .evaluate(&s, c.dt)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let (tank, books) = (step.tank_energy().unwrap(), step.tank_books().unwrap());
        prop_assert!(tank >= 0.0, "T = {tank} at step {k}");
        prop_assert_eq!(tank, books.max(0.0));
        // the debt, if any, is in the margin (with what a full tank refused,
        // which counts for it): told, not hidden
        prop_assert!(
            step.passivity_margin() >= books.min(0.0) - 1e-9 * (1.0 + books.abs()),
            "margin {} with books {books} at step {k}",
            step.passivity_margin()
        );
        if c.garbage.is_empty() {
            prop_assert!(books >= floor, "books {books} at step {k} (delay {delay})");
        }
        ctrl.commit(&step);
        // the plant holds the force of `delay` samples ago (0 before the
        // first arrives)
        in_flight.push_back(*step.f_tau());
        if in_flight.len() > 3 {
            in_flight.pop_front();
        }
        let acting = match in_flight.len().checked_sub(1 + delay) {
            Some(i) => in_flight[i],
            None => V::zeros(),
        };
        plant.step(&acting, &V::zeros(), c.dt);
        prop_assert!(plant.x.iter().all(|x| x.is_finite()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 48,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x1a7e),
        ..ProptestConfig::default()
    })]

    #[test]
    fn late_forces_first_samples_and_non_models_never_empty_the_tank(c in case()) {
        run(&c)?;
    }
}
