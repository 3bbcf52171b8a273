//! The robot model given with each sample (`Sample::robot`, the FMUs'
//! `robot_model = inputs`): eq. (11) with a configuration-dependent
//! `Lambda(x)`, `mu(x, x')`.

use crate::common::Loop;
use tank_impedance_core::{
    build_controller, ControlError, ControllerConfig, ControllerKind, Matrix, ModelProblem,
    RobotModel, Sample, TankParams, Vector,
};

const KINDS: [ControllerKind; 3] = [
    ControllerKind::Conventional,
    ControllerKind::Quadratic,
    ControllerKind::Exponential,
];

/// Each output and the scale its rounding is judged against: a force's
/// magnitude (plus 1 N), an error's (plus 1 mm), 1 for the valve and `T_min`
/// for the energies.
fn outputs<const N: usize>(s: &tank_impedance_core::Step<N>, t_min: f64) -> Vec<(f64, f64)> {
    let scaled = |v: &Vector<N>, floor: f64| -> Vec<(f64, f64)> {
        v.iter().map(|x| (*x, floor + x.abs())).collect()
    };
    let mut all = scaled(s.f_tau(), 1.0);
    all.extend(scaled(s.e(), 1e-3));
    all.extend(scaled(s.model_error_force(), 1.0));
    all.push((s.valve(), 1.0));
    all.extend(
        [
            s.tank_energy().unwrap_or(0.0),
            s.passivity_margin(),
            s.model_error_energy(),
            s.p_tank(),
            s.reference_energy(),
        ]
        .map(|x| (x, t_min)),
    );
    all
}

/// Every use of the model goes through the step's model: handing the
/// controller its own constant model as an input changes the outputs by
/// rounding only. The constant model is inverted once; the sample's is
/// factored and solved with (docs/performance.md), so the model's expected
/// acceleration differs in its last bits, and the observer carries that
/// from step to step: over 3000 steps of a wrong model with the observer on,
/// the outputs stay within 1.1e-12 of their scale (asserted 1e-10). The
/// conventional controller, which keeps no acceleration, is bit-identical.
#[test]
fn a_model_input_equal_to_the_parameters_changes_the_outputs_by_rounding() {
    let tank = TankParams {
        t_max: 20.0,
        t_min: 0.1,
        t_0: 1.0,
    };
    let mut lp = Loop::<3>::paper_like(7, tank);
    // a robot the model does not know (so the observer and the reserve work)
    lp.plant.lambda *= 1.3;
    lp.cfg.model_error_gain = 0.5;
    lp.steps = 3000;
    for kind in KINDS {
        let mut given = build_controller(kind, &lp.cfg).unwrap();
        let mut own = build_controller(kind, &lp.cfg).unwrap();
        let mut plant = tank_impedance_core::Plant::new(lp.plant, lp.x0, lp.v0).unwrap();
        let mut worst = 0.0_f64;
        for k in 0..=lp.steps {
            let s = lp.sample(k as f64 * lp.dt, plant.x, plant.v);
            let with_model = Sample {
                robot: Some(lp.cfg.robot),
                ..s
            };
            let a = own.evaluate(&s, lp.dt).unwrap();
            let b = given.evaluate(&with_model, lp.dt).unwrap();
            let (a_out, b_out) = (outputs(&a, tank.t_min), outputs(&b, tank.t_min));
            for (i, ((x, scale), (y, _))) in a_out.into_iter().zip(b_out).enumerate() {
                let off = (x - y).abs() / scale;
                assert!(off <= 1e-10, "{kind:?} step {k}, output {i}: {x} vs {y}");
                worst = worst.max(off);
            }
            plant.step(a.f_tau(), &s.f_ext, lp.dt);
            own.commit(&a);
            given.commit(&b);
        }
        assert!(own.state().is_some());
        println!("{kind:?}: at most {worst:.1e} apart");
    }
}

/// A planar two-link arm (the textbook 2R manipulator, horizontal: no
/// gravity): `M(q) = [[a + 2b cos q2, d + b cos q2], [d + b cos q2, d]]`,
/// `C(q, q') = b sin q2 [[-q2', -(q1' + q2')], [q1', 0]]`, for which
/// `M' - 2C` is skew-symmetric.
struct TwoLink {
    a: f64,
    b: f64,
    d: f64,
}

impl TwoLink {
    const ARM: TwoLink = TwoLink {
        a: 8.0,
        b: 1.5,
        d: 2.0,
    };

    fn inertia(&self, q: &Vector<2>) -> Matrix<2> {
        let c = q[1].cos();
        Matrix::<2>::new(
            self.a + 2.0 * self.b * c,
            self.d + self.b * c,
            self.d + self.b * c,
            self.d,
        )
    }

    fn coriolis(&self, q: &Vector<2>, dq: &Vector<2>) -> Matrix<2> {
        let s = self.b * q[1].sin();
        Matrix::<2>::new(-s * dq[1], -s * (dq[0] + dq[1]), s * dq[0], 0.0)
    }

    fn model(&self, q: &Vector<2>, dq: &Vector<2>) -> RobotModel<2> {
        RobotModel {
            lambda: self.inertia(q),
            mu: self.coriolis(q, dq),
        }
    }

    fn kinetic(&self, q: &Vector<2>, dq: &Vector<2>) -> f64 {
        0.5 * dq.dot(&(self.inertia(q) * dq))
    }

    /// One step of `h` under the held force `f`, by RK4 in sub-steps of
    /// 0.1 ms.
    fn step(&self, q: &mut Vector<2>, dq: &mut Vector<2>, f: &Vector<2>, h: f64) {
        let n = (h / 1e-4).ceil() as usize;
        let dt = h / n as f64;
        let acc = |q: &Vector<2>, dq: &Vector<2>| {
            self.inertia(q)
                .cholesky()
                .unwrap()
                .solve(&(f - self.coriolis(q, dq) * dq))
        };
        for _ in 0..n {
            let (k1q, k1v) = (*dq, acc(q, dq));
            let (q2, v2) = (*q + k1q * (dt / 2.0), *dq + k1v * (dt / 2.0));
            let (k2q, k2v) = (v2, acc(&q2, &v2));
            let (q3, v3) = (*q + k2q * (dt / 2.0), *dq + k2v * (dt / 2.0));
            let (k3q, k3v) = (v3, acc(&q3, &v3));
            let (q4, v4) = (*q + k3q * dt, *dq + k3v * dt);
            let (k4q, k4v) = (v4, acc(&q4, &v4));
            *q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (dt / 6.0);
            *dq += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (dt / 6.0);
        }
    }
}

#[test]
fn the_two_link_arm_is_a_lagrangian_system() {
    let arm = TwoLink::ARM;
    let (q, dq) = (Vector::<2>::new(0.3, 1.1), Vector::<2>::new(-0.7, 0.9));
    // M' along dq, by central differences, against C + C^T
    let eps = 1e-6;
    let m_dot = (arm.inertia(&(q + dq * eps)) - arm.inertia(&(q - dq * eps))) / (2.0 * eps);
    let skew = m_dot - arm.coriolis(&q, &dq) * 2.0;
    assert!((skew + skew.transpose()).amax() < 1e-8, "{skew}");
    // unforced, the kinetic energy is kept
    let (mut q1, mut dq1) = (q, dq);
    let before = arm.kinetic(&q1, &dq1);
    for _ in 0..1000 {
        arm.step(&mut q1, &mut dq1, &Vector::<2>::zeros(), 1e-3);
    }
    let after = arm.kinetic(&q1, &dq1);
    assert!((after - before).abs() < 1e-9 * before, "{before} {after}");
}

struct ArmRun {
    t_min_after_10ms: f64,
    margin_min: f64,
    model_error_energy: f64,
    error_max: f64,
}

/// The arm tracks `q_d = q0 + 0.4 sin(w t)` per joint under the paper's
/// time-varying impedance, with the model from the inputs (`exact`) or the
/// constant model of the start pose.
fn arm_run(kind: ControllerKind, exact: bool) -> ArmRun {
    let arm = TwoLink::ARM;
    let q0 = Vector::<2>::new(0.2, 1.0);
    let tank = TankParams {
        t_max: 20.0,
        t_min: 0.1,
        t_0: 0.12,
    };
    // the paper's impedance scaled to a joint: 7 rad/s, lightly damped
    let mut cfg = ControllerConfig::<2>::scalar(2.0, 2.0, 100.0, 10.0, 0.0, tank);
    cfg.robot = arm.model(&q0, &Vector::zeros());
    let eye = Matrix::<2>::identity();
    let (mut q, mut dq) = (q0, Vector::<2>::zeros());
    let mut c = build_controller(kind, &cfg).unwrap();
    let dt = 1e-3;
    let mut run = ArmRun {
        t_min_after_10ms: f64::INFINITY,
        margin_min: f64::INFINITY,
        model_error_energy: 0.0,
        error_max: 0.0,
    };
    for k in 0..=10_000 {
        let t = k as f64 * dt;
        let w = Vector::<2>::new(1.3, 2.1);
        let s = Sample {
            x: q,
            v: dq,
            x_d: q0 + w.map(|w| 0.4 * (w * t).sin()),
            v_d: w.map(|w| 0.4 * w * (w * t).cos()),
            a_d: w.map(|w| -0.4 * w * w * (w * t).sin()),
            lambda_d: eye * (2.0 + 1.0 * (0.3 * t).sin()),
            d_d: eye * (2.0 + 1.5 * t.sin()),
            k_d: eye * (100.0 + 80.0 * t.sin()),
            robot: exact.then(|| arm.model(&q, &dq)),
            ..Sample::new(t, &cfg, q, dq)
        };
        let step = c.evaluate(&s, dt).unwrap();
        if t >= 0.01 {
            if let Some(tank) = step.tank_energy() {
                run.t_min_after_10ms = run.t_min_after_10ms.min(tank);
            }
        }
        run.margin_min = run.margin_min.min(step.passivity_margin());
        run.model_error_energy = step.model_error_energy();
        run.error_max = run.error_max.max(step.e().amax());
        arm.step(&mut q, &mut dq, step.f_tau(), dt);
        c.commit(&step);
    }
    run
}

#[test]
fn the_arm_with_its_model_from_the_inputs_stays_passive_and_tracks() {
    for kind in [ControllerKind::Quadratic, ControllerKind::Exponential] {
        let exact = arm_run(kind, true);
        let frozen = arm_run(kind, false);
        println!(
            "{kind:?}: exact T_min {:.4} margin {:.2e} model error {:.3e} J max e {:.4}; \
             frozen T_min {:.4} margin {:.2e} model error {:.3e} J max e {:.4}",
            exact.t_min_after_10ms,
            exact.margin_min,
            exact.model_error_energy,
            exact.error_max,
            frozen.t_min_after_10ms,
            frozen.margin_min,
            frozen.model_error_energy,
            frozen.error_max,
        );
        assert!(exact.t_min_after_10ms >= 0.65 * 0.1, "{kind:?}");
        assert!(exact.margin_min >= -1e-9, "{kind:?}");
        assert!(exact.error_max < 0.15, "{kind:?}");
        // the model of the start pose is wrong as soon as the arm moves: the
        // tank pays for it
        assert!(
            frozen.model_error_energy.abs() > 100.0 * exact.model_error_energy.abs(),
            "{kind:?}"
        );
    }
}

#[test]
fn bad_model_inputs_are_refused_with_the_variable_named() {
    let cfg = ControllerConfig::<3>::default();
    let s = Sample::new(0.0, &cfg, Vector::zeros(), Vector::zeros());
    let with = |lambda: Matrix<3>, mu: Matrix<3>| Sample {
        robot: Some(RobotModel { lambda, mu }),
        ..s
    };
    let good = Matrix::<3>::identity() * 10.0;
    let mut asym = good;
    asym[(0, 1)] = 1e-7; // 1e-8 of the largest entry: beyond 1e-9
    let mut slightly = good;
    slightly[(0, 1)] = 1e-9; // 1e-10: within
    let mut indefinite = good;
    indefinite[(2, 2)] = -0.5;
    let mut nan = Matrix::<3>::zeros();
    nan[(1, 2)] = f64::NAN;
    let mut inf = good;
    inf[(0, 0)] = f64::INFINITY;
    for kind in KINDS {
        let c = build_controller(kind, &cfg).unwrap();
        let err = |s: &Sample<3>| c.evaluate(s, 1e-3).unwrap_err();
        match err(&with(asym, Matrix::zeros())) {
            e @ ControlError::BadModel {
                name: "Lambda_m",
                problem: ModelProblem::Asymmetric { asymmetry },
            } => {
                assert!((asymmetry - 1e-8).abs() < 1e-20, "{asymmetry}");
                assert!(e.to_string().contains("Lambda_m must be symmetric"), "{e}");
            }
            e => panic!("{kind:?}: {e:?}"),
        }
        assert!(c.evaluate(&with(slightly, Matrix::zeros()), 1e-3).is_ok());
        match err(&with(indefinite, Matrix::zeros())) {
            e @ ControlError::BadModel {
                name: "Lambda_m",
                problem:
                    ModelProblem::NotPositiveDefinite {
                        smallest_eigenvalue,
                    },
            } => {
                assert!(
                    (smallest_eigenvalue + 0.5).abs() < 1e-9,
                    "{smallest_eigenvalue}"
                );
                let text = e.to_string();
                assert!(
                    text.contains("Lambda_m must be positive definite"),
                    "{text}"
                );
                assert!(text.contains("is -5.0000e-1"), "{text}");
            }
            e => panic!("{kind:?}: {e:?}"),
        }
        match err(&with(good, nan)) {
            ControlError::NonFiniteInput {
                name: "mu_m",
                value,
            } => assert!(value.is_nan()),
            e => panic!("{kind:?}: {e:?}"),
        }
        match err(&with(inf, Matrix::zeros())) {
            ControlError::NonFiniteInput {
                name: "Lambda_m", ..
            } => {}
            e => panic!("{kind:?}: {e:?}"),
        }
        // a refused sample leaves nothing behind: the controller still has
        // no memory, and the next good sample is its first
        assert!(c.state().is_none());
        assert!(c.evaluate(&with(good, Matrix::zeros()), 1e-3).is_ok());
    }
}
