//! A new goal at runtime, a jump of the reference's velocity or acceleration,
//! a master's garbage first step and absurd references (docs/controller.md
//! §14): the tank never goes negative, the robot reaches the goal as the
//! conventional controller does, and the passivity margin, booked piecewise,
//! stays at rounding.

use proptest::prelude::*;
use tank_impedance_core::{
    build_controller, ControlError, ControllerConfig, ControllerKind, Matrix, Plant, PlantParams,
    Sample, Step, TankFailure, TankParams, TankUpdate, Vector,
};
use tank_impedance_sim::scenario::Preset;
use tank_impedance_sim::{self as sim, RunSpec};

const TANKS: [ControllerKind; 2] = [ControllerKind::Quadratic, ControllerKind::Exponential];
const T_MIN: f64 = 0.1;
const DT: f64 = 1e-3;

/// The reference at t: `(x_d, v_d, a_d)` on every axis, scaled per axis.
type Reference = dyn Fn(f64) -> (f64, f64, f64);

/// The paper's constant impedance (`Lambda_c` = 10 kg, `K_c` = 12 N/m) with
/// damping `d_c`, no time-varying part, on a robot the model knows.
fn config<const N: usize>(d_c: f64, t_0: f64, update: TankUpdate) -> ControllerConfig<N> {
    let tank = TankParams {
        t_max: 20.0,
        t_min: T_MIN,
        t_0,
    };
    let mut c = ControllerConfig::<N>::scalar(10.0, d_c, 12.0, 10.0, 0.05, tank);
    c.update = update;
    c
}

/// `D_c = 2 sqrt(K_c Lambda_c)`.
fn critical() -> f64 {
    2.0 * (12.0f64 * 10.0).sqrt()
}

struct Run<const N: usize> {
    outputs: Vec<Step<N>>,
    x: Vec<Vector<N>>,
}

/// `steps` steps of `DT` against the exact plant, axis `i` following the
/// reference scaled by `1 - 0.4 i`. With `garbage_first`, the first sample's
/// reference is zero, as in fmpy's SSP loop.
fn run<const N: usize>(
    kind: ControllerKind,
    cfg: &ControllerConfig<N>,
    reference: &Reference,
    steps: usize,
    garbage_first: bool,
) -> Run<N> {
    let mut c = build_controller(kind, cfg).unwrap();
    let params = PlantParams {
        lambda: cfg.robot.lambda,
        mu: cfg.robot.mu,
        f_g: Vector::<N>::zeros(),
    };
    let mut plant = Plant::new(params, Vector::<N>::zeros(), Vector::<N>::zeros()).unwrap();
    let mut out = Run {
        outputs: Vec::new(),
        x: Vec::new(),
    };
    for k in 0..=steps {
        let t = k as f64 * DT;
        let (x_d, v_d, a_d) = if garbage_first && k == 0 {
            (0.0, 0.0, 0.0)
        } else {
            reference(t)
        };
        let axis = |v: f64| Vector::<N>::from_fn(|i, _| v * (1.0 - 0.4 * i as f64));
        let s = Sample {
            t,
            x: plant.x,
            v: plant.v,
            f_ext: Vector::<N>::zeros(),
            x_d: axis(x_d),
            v_d: axis(v_d),
            a_d: axis(a_d),
            lambda_d: cfg.lambda_c,
            d_d: cfg.d_c,
            k_d: cfg.k_c,
            f_g: Vector::<N>::zeros(),
            robot: None,
        };
        let step = c.evaluate(&s, DT).unwrap();
        out.outputs.push(step);
        out.x.push(plant.x);
        plant.step(step.f_tau(), &s.f_ext, DT);
        c.commit(&step);
    }
    out
}

/// The goal moves from 0 to `jump` at t = 1 s, and is held.
fn goal(jump: f64) -> impl Fn(f64) -> (f64, f64, f64) {
    move |t| (if t >= 1.0 - 1e-9 { jump } else { 0.0 }, 0.0, 0.0)
}

fn goal_jumps<const N: usize>() {
    for jump in [0.01, 0.1, 0.5, 1.0, 10.0] {
        for (gains, d_c) in [("critical", critical()), ("default", 1.0)] {
            let reference = goal(jump);
            let conventional = run::<N>(
                ControllerKind::Conventional,
                &config(d_c, 1.0, TankUpdate::Exact),
                &reference,
                11_000,
                false,
            );
            for t_0 in [T_MIN, 1.0, 10.0] {
                for update in [TankUpdate::Exact, TankUpdate::Paper] {
                    for kind in TANKS {
                        let what = format!(
                            "N = {N}, jump {jump} m, {gains}, T_0 {t_0}, {kind:?} {update:?}"
                        );
                        let r =
                            run::<N>(kind, &config(d_c, t_0, update), &reference, 11_000, false);
                        let tank = |o: &Step<N>| o.tank_energy().unwrap();
                        let lowest = r.outputs.iter().map(tank).fold(f64::INFINITY, f64::min);
                        assert!(lowest >= 0.0, "{what}: T = {lowest}");
                        // the goal change takes nothing from the tank
                        assert!(
                            lowest >= t_0.min(T_MIN) * (1.0 - 1e-6),
                            "{what}: T = {lowest}"
                        );
                        assert!(
                            r.outputs.iter().all(|o| o.tank_low_started().is_none()),
                            "{what}"
                        );
                        let jumped: Vec<_> = r
                            .outputs
                            .iter()
                            .filter_map(|o| o.reference_jump())
                            .collect();
                        assert_eq!(jumped.len(), 1, "{what}: one discontinuity");
                        if update == TankUpdate::Exact {
                            let margin = r
                                .outputs
                                .iter()
                                .map(|o| o.passivity_margin())
                                .fold(f64::INFINITY, f64::min);
                            assert!(margin >= -1e-9, "{what}: margin {margin}");
                        }
                        // the goal is reached
                        let goal_of = |i: usize| jump * (1.0 - 0.4 * i as f64);
                        if gains == "critical" {
                            let last = r.x.last().unwrap();
                            for i in 0..N {
                                let e = (last[i] - goal_of(i)).abs();
                                assert!(
                                    e < 0.01 * jump,
                                    "{what}: axis {i} is {e} m off the goal 10 s after"
                                );
                            }
                        } else {
                            // lightly damped: the response is the conventional controller's
                            let worst =
                                r.x.iter()
                                    .zip(&conventional.x)
                                    .map(|(a, b)| (a - b).amax())
                                    .fold(0.0, f64::max);
                            assert!(
                                worst <= 0.01 * jump,
                                "{what}: {worst} m from the conventional response"
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn a_new_goal_is_reached_without_drawing_on_the_tank_n1() {
    goal_jumps::<1>();
}

#[test]
fn a_new_goal_is_reached_without_drawing_on_the_tank_n3() {
    goal_jumps::<3>();
}

/// With constant gains and the valve open, the tank controllers are the
/// conventional controller: through a goal change too, bit for bit.
#[test]
fn through_a_goal_change_the_tank_controllers_are_the_conventional_one() {
    let reference = goal(0.5);
    let cfg = config::<3>(1.0, 1.0, TankUpdate::Exact);
    let conventional = run(ControllerKind::Conventional, &cfg, &reference, 5_000, false);
    for kind in TANKS {
        let r = run(kind, &cfg, &reference, 5_000, false);
        assert!(r.x == conventional.x, "{kind:?}: the trajectories differ");
        let forces = |r: &Run<3>| r.outputs.iter().map(|o| *o.f_tau()).collect::<Vec<_>>();
        assert!(
            forces(&r) == forces(&conventional),
            "{kind:?}: the forces differ"
        );
    }
}

/// fmpy's SSP loop starts every input at 0: at 1 ms the reference velocity
/// jumps from 0 to the paper's 1 m/s (and the time-varying parts from 0 to
/// theirs). The tank is never charged for it, and no warning starts.
#[test]
fn a_garbage_first_step_costs_the_tank_nothing() {
    let paper = Preset::Step.scenario().trajectory;
    let reference = move |t: f64| paper.at(t);
    for kind in TANKS {
        for t_0 in [T_MIN, 1.0] {
            let cfg = config::<1>(1.0, t_0, TankUpdate::Exact);
            let r = run(kind, &cfg, &reference, 2_000, true);
            let jump = r.outputs[1]
                .reference_jump()
                .expect("a jump at 1 ms")
                .energy;
            // e' goes from 0 to -1 m/s: 1/2 10 1^2
            assert!((jump - 5.0).abs() < 1e-3, "{kind:?}: {jump}");
            for o in &r.outputs {
                assert!(
                    o.tank_energy().unwrap() >= t_0.min(T_MIN) * (1.0 - 1e-6),
                    "{kind:?}: {o:?}"
                );
                assert!(o.tank_low_started().is_none(), "{kind:?}: {o:?}");
                assert!(o.passivity_margin() >= -1e-9, "{kind:?}: {o:?}");
            }
            assert_eq!(
                r.outputs
                    .iter()
                    .filter(|o| o.reference_jump_started())
                    .count(),
                1
            );
        }
    }
}

/// A velocity jump mid-run (a ramp starts at 1 m/s) and an acceleration jump
/// (the reference starts to accelerate at 2 m/s^2): reached as the
/// conventional controller reaches them, at no cost to the tank.
#[test]
fn velocity_and_acceleration_jumps_cost_the_tank_nothing() {
    let ramp = |t: f64| {
        if t >= 1.0 {
            (t - 1.0, 1.0, 0.0)
        } else {
            (0.0, 0.0, 0.0)
        }
    };
    let accel = |t: f64| {
        if t >= 1.0 {
            (0.5 * 2.0 * (t - 1.0).powi(2), 2.0 * (t - 1.0), 2.0)
        } else {
            (0.0, 0.0, 0.0)
        }
    };
    let cases: [(&str, &Reference); 2] = [("ramp", &ramp), ("acceleration", &accel)];
    for (name, reference) in cases {
        let cfg = config::<3>(critical(), T_MIN, TankUpdate::Exact);
        let conventional = run(ControllerKind::Conventional, &cfg, reference, 11_000, false);
        for kind in TANKS {
            let r = run(kind, &cfg, reference, 11_000, false);
            assert_eq!(
                r.outputs
                    .iter()
                    .filter(|o| o.reference_jump_started())
                    .count(),
                1,
                "{name}"
            );
            for o in &r.outputs {
                assert!(
                    o.tank_energy().unwrap() >= T_MIN * (1.0 - 1e-6),
                    "{name} {kind:?}: {o:?}"
                );
                assert!(o.passivity_margin() >= -1e-9, "{name} {kind:?}: {o:?}");
            }
            // the constant impedance, as the conventional controller realises it
            // (the valve closes slightly where the sampled open law would take
            // T below T_min, which starts at it)
            let worst =
                r.x.iter()
                    .zip(&conventional.x)
                    .map(|(a, b)| (a - b).amax())
                    .fold(0.0, f64::max);
            assert!(
                worst < 1e-6,
                "{name} {kind:?}: {worst} m from the conventional run"
            );
            // 10 s later the robot follows the new reference to 1 cm
            let e = r.outputs.last().unwrap().e().amax();
            assert!(e < 1e-2, "{name}: |e| = {e} m 10 s later");
        }
    }
}

/// The paper's `step` preset (K, D, Lambda varying) with a new goal 5 m away
/// at 30 s: the tank stays solvent and the robot reaches the goal. With the
/// paper's lightly damped D_c the error's deviation from the run without the
/// jump decays at the constant impedance's rate; critically damped, within
/// 10 s to 1e-3 of the jump.
#[test]
fn a_new_goal_while_the_gains_vary_is_reached() {
    for (d_c, within, by) in [(1.0, 0.05, 100.0), (critical(), 1e-3, 40.0)] {
        let mut sc = Preset::Step.scenario();
        sc.impedance.damping.constant = d_c;
        let mut jumped = sc.clone();
        jumped.trajectory.goal_offset = 5.0;
        jumped.trajectory.goal_time = 30.0;
        for kind in TANKS {
            let trace = |sc: &tank_impedance_sim::scenario::Scenario| {
                let mut out = Vec::new();
                let r = sim::run::<3>(sc, "step", RunSpec::new(kind), |s, o| {
                    out.push((s.t, *o.e(), o.tank_energy().unwrap(), o.passivity_margin()))
                })
                .unwrap();
                assert!(!r.summary.diverged, "{:?}", r.summary.reason);
                out
            };
            let (with, without) = (trace(&jumped), trace(&sc));
            let what = format!("D_c {d_c}, {kind:?}");
            for &(t, _, tank, margin) in &with {
                assert!(tank >= 0.75 * T_MIN, "{what}: T = {tank} at {t}");
                assert!(margin >= -1e-9, "{what}: margin {margin} at {t}");
            }
            let deviation = with
                .iter()
                .zip(&without)
                .filter(|(a, _)| a.0 >= by - 1e-9)
                .map(|(a, b)| (a.1 - b.1).amax())
                .fold(0.0, f64::max);
            assert!(
                deviation <= within * 5.0,
                "{what}: {deviation} m from the run without the jump after {by} s"
            );
        }
    }
}

/// Absurd references: every input jumps at random to values up to 1e6, on
/// constant or varying gains, at N = 1. The tank never goes negative, nor
/// more than §6's bound below T_min; a state whose storage the bookkeeping
/// cannot resolve is refused with an error, never booked to rounding.
#[derive(Debug, Clone)]
struct Garbage {
    magnitude: f64,
    rate: f64,
    seed: u64,
    varying: bool,
    t_0: f64,
    quad: bool,
}

fn garbage() -> impl Strategy<Value = Garbage> {
    (
        -6.0..6.0f64,
        0.0..1.0f64,
        any::<u64>(),
        any::<bool>(),
        prop::sample::select(vec![T_MIN, 1.0, 10.0]),
        any::<bool>(),
    )
        .prop_map(|(m, rate, seed, varying, t_0, quad)| Garbage {
            magnitude: 10f64.powf(m),
            rate,
            seed,
            varying,
            t_0,
            quad,
        })
}

fn absurd(g: &Garbage) -> Result<(), TestCaseError> {
    let mut state = g.seed | 1;
    let mut rnd = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let kind = if g.quad { TANKS[0] } else { TANKS[1] };
    let cfg = config::<1>(1.0, g.t_0, TankUpdate::Exact);
    let mut c = build_controller(kind, &cfg).unwrap();
    let params = PlantParams {
        lambda: cfg.robot.lambda,
        mu: cfg.robot.mu,
        f_g: Vector::<1>::zeros(),
    };
    let mut plant = Plant::new(params, Vector::<1>::zeros(), Vector::<1>::zeros()).unwrap();
    let (mut x_d, mut v_d, mut a_d) = (0.0, 0.0, 0.0);
    let mut largest = 0.0f64;
    for k in 0..2_000 {
        let t = k as f64 * DT;
        if rnd().abs() < 0.2 * g.rate {
            match (rnd().abs() * 2.99) as u8 {
                0 => x_d = rnd() * g.magnitude,
                1 => v_d = rnd() * g.magnitude,
                _ => a_d = rnd() * g.magnitude,
            }
        } else {
            x_d += v_d * DT + 0.5 * a_d * DT * DT;
            v_d += a_d * DT;
        }
        let (k_v, lambda_v) = if g.varying {
            (10.0 * (5.0 * t).sin(), 10.0 * (0.3 * t).sin())
        } else {
            (0.0, 0.0)
        };
        let s = Sample {
            t,
            x: plant.x,
            v: plant.v,
            f_ext: Vector::<1>::zeros(),
            x_d: Vector::<1>::new(x_d),
            v_d: Vector::<1>::new(v_d),
            a_d: Vector::<1>::new(a_d),
            lambda_d: cfg.lambda_c + Matrix::<1>::new(lambda_v),
            d_d: cfg.d_c,
            k_d: cfg.k_c + Matrix::<1>::new(k_v),
            f_g: Vector::<1>::zeros(),
            robot: None,
        };
        let step = match c.evaluate(&s, DT) {
            Ok(step) => step,
            Err(ControlError::Tank {
                reason: TankFailure::StorageOutOfRange { .. },
                ..
            }) => return Ok(()),
            Err(e) => return Err(TestCaseError::fail(format!("at t = {t}: {e}"))),
        };
        let o = &step;
        let tank = o.tank_energy().unwrap();
        prop_assert!(tank >= 0.0, "T = {tank} at {t}");
        prop_assert!(tank >= 0.75 * g.t_0.min(T_MIN), "T = {tank} at {t}");
        largest = largest
            .max(o.storage().abs())
            .max(o.reference_energy().abs());
        // rounding of the storages the loop went through
        let rounding = 1e-9 + 1e-14 * largest;
        prop_assert!(
            o.passivity_margin() >= -rounding,
            "margin {} at {t}",
            o.passivity_margin()
        );
        plant.step(o.f_tau(), &s.f_ext, DT);
        c.commit(&step);
    }
    Ok(())
}

proptest! {
    // a fixed seed, so that CI runs the same cases every time; PROPTEST_RNG_SEED
    // and PROPTEST_CASES override it for a longer search
    #![proptest_config(ProptestConfig {
        cases: 48,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x19),
        ..ProptestConfig::default()
    })]
    #[test]
    fn absurd_references_never_overdraw_the_tank(g in garbage()) {
        absurd(&g)?;
    }
}

/// A Jacobi master (fmpy's SSP loop, libcosim) reads the outputs after each
/// step before it sets new inputs: the controller then sees the sample it
/// committed again, at the later time. That is not a jump of the reference
/// (which would have moved by `v_d h`): the tank books nothing, as before
/// jumps were told apart.
#[test]
fn a_sample_read_again_after_a_step_is_not_a_jump() {
    let paper = Preset::Step.scenario().trajectory;
    for kind in ControllerKind::ALL {
        let cfg = config::<1>(1.0, 1.0, TankUpdate::Exact);
        let mut c = build_controller(kind, &cfg).unwrap();
        let (x_d, v_d, a_d) = paper.at(0.3);
        let s = Sample {
            t: 0.3,
            x: Vector::<1>::new(x_d + 0.1),
            v: Vector::<1>::new(v_d - 0.2),
            f_ext: Vector::<1>::zeros(),
            x_d: Vector::<1>::new(x_d),
            v_d: Vector::<1>::new(v_d),
            a_d: Vector::<1>::new(a_d),
            lambda_d: cfg.lambda_c,
            d_d: cfg.d_c,
            k_d: cfg.k_c,
            f_g: Vector::<1>::zeros(),
            robot: None,
        };
        let first = c.evaluate(&s, DT).unwrap();
        c.commit(&first);
        let again = c.evaluate(&Sample { t: 0.3 + DT, ..s }, DT).unwrap();
        assert_eq!(again.reference_jump(), None, "{kind:?}");
        assert_eq!(again.tank_energy(), first.tank_energy(), "{kind:?}");
        assert_eq!(again.reference_energy(), 0.0, "{kind:?}");
        assert!(again.repeated_sample(), "{kind:?}");
        // the same reference a step later, with the robot moved: a jump
        let moved = Sample {
            t: 0.3 + DT,
            x: Vector::<1>::new(x_d + 0.1 + (v_d - 0.2) * DT),
            ..s
        };
        assert!(
            c.evaluate(&moved, DT).unwrap().reference_jump().is_some(),
            "{kind:?}"
        );
        // a robot at rest on a goal at rest repeats its samples honestly
        let mut c = build_controller(kind, &cfg).unwrap();
        let rest = Sample {
            v: Vector::<1>::zeros(),
            v_d: Vector::<1>::zeros(),
            a_d: Vector::<1>::zeros(),
            ..s
        };
        let first = c.evaluate(&rest, DT).unwrap();
        c.commit(&first);
        let again = c
            .evaluate(
                &Sample {
                    t: 0.3 + DT,
                    ..rest
                },
                DT,
            )
            .unwrap();
        assert!(
            !again.repeated_sample() && again.reference_jump().is_none(),
            "{kind:?}"
        );
    }
}
