//! Each controller against hand-derived numbers, the never-empty tank against
//! the conventional controller, the zero crossing of Lambda_d, the paper's
//! tank ODE, and N = 1, 3, 7.

use crate::common::Loop;
use tank_impedance_core::{
    build_controller, ControlError, ControllerConfig, ControllerKind, Matrix, Sample, TankFunction,
    TankParams, TankUpdate, Vector,
};
use tank_impedance_sim::scenario::Preset;
use tank_impedance_sim::{self as sim, RunSpec};

const TANKS: [ControllerKind; 2] = [ControllerKind::Quadratic, ControllerKind::Exponential];

fn config(t_min: f64, t_max: f64, t_0: f64) -> ControllerConfig<1> {
    ControllerConfig::scalar(
        10.0,
        1.0,
        12.0,
        10.0,
        0.05,
        TankParams { t_max, t_min, t_0 },
    )
}

/// e = 0.2, e' = 0.2, F_ext = 3; Lambda_d = 5, D_d = 2, K_d = 4; F_g = 2.
fn hand_sample(t: f64) -> Sample<1> {
    let s = |v: f64| Vector::<1>::new(v);
    let m = |v: f64| Matrix::<1>::new(v);
    Sample {
        t,
        x: s(1.0),
        v: s(0.5),
        f_ext: s(3.0),
        x_d: s(0.8),
        v_d: s(0.3),
        a_d: s(0.1),
        lambda_d: m(5.0),
        d_d: m(2.0),
        k_d: m(4.0),
        f_g: s(2.0),
        robot: None,
    }
}

/// [`hand_sample`]'s reference continued consistently to `t` (`a_d` stays
/// 0.1), with the robot at the error `e`, `e_dot` from it.
fn hand_sample_at(t: f64, e: f64, e_dot: f64) -> Sample<1> {
    let mut s = hand_sample(t);
    s.x_d[0] = 0.8 + 0.3 * t + 0.05 * t * t;
    s.v_d[0] = 0.3 + 0.1 * t;
    s.x[0] = s.x_d[0] + e;
    s.v[0] = s.v_d[0] + e_dot;
    s
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

#[test]
fn conventional_realises_the_desired_impedance_by_hand() {
    // e'' = (3 - 2*0.2 - 4*0.2)/5 = 0.36; F = 10 (0.1 + 0.36) + 0.05*0.5 + 2 - 3 = 3.625
    let c = build_controller(ControllerKind::Conventional, &config(0.1, 20.0, 1.0)).unwrap();
    let out = c.evaluate(&hand_sample(0.0), 1e-3).unwrap();
    assert!(close(out.f_tau()[0], 3.625), "{}", out.f_tau()[0]);
    assert!(close(out.e()[0], 0.2) && close(out.e_dot()[0], 0.2));
    // (19): 1/2 5 0.04 + 1/2 4 0.04
    assert!(close(out.storage(), 0.18));
    assert_eq!(out.tank_energy(), None);
}

#[test]
fn full_tank_realises_the_desired_impedance_by_hand() {
    for kind in TANKS {
        let c = build_controller(kind, &config(0.1, 1e6, 1e6)).unwrap();
        let out = c.evaluate(&hand_sample(0.0), 1e-3).unwrap();
        assert_eq!(out.valve(), 1.0, "{kind:?}");
        assert!(close(out.f_tau()[0], 3.625), "{kind:?}: {}", out.f_tau()[0]);
        // (27): V_c = 1/2 10 0.04 + 1/2 12 0.04 = 0.44, plus T
        assert!(close(out.storage(), 0.44 + 1e6));
    }
}

#[test]
fn empty_tank_realises_the_constant_impedance_by_hand() {
    // valve closed, h = 0 (continuous law): e'' = (3 - 1*0.2 - 12*0.2)/10 = 0.04;
    // F = 10*0.14 + 0.025 - 1 = 0.425.
    // h = 0.1 (midpoint): (10 + 0.05*1 + 0.0025*12) e'' = 3 - 0.2 - 12 (0.2 + 0.01),
    // e'' = 0.28 / 10.08; F = 10 (0.1 + 0.28/10.08) + 0.025 - 1
    for kind in TANKS {
        let c = build_controller(kind, &config(0.5, 20.0, 0.2)).unwrap();
        for (h, f) in [(0.0, 0.425), (0.1, 10.0 * (0.1 + 0.28 / 10.08) - 0.975)] {
            let out = c.evaluate(&hand_sample(0.0), h).unwrap();
            assert_eq!(out.valve(), 0.0, "{kind:?}");
            assert!(
                close(out.f_tau()[0], f),
                "{kind:?} h={h}: {} vs {f}",
                out.f_tau()[0]
            );
        }
    }
}

#[test]
fn closed_valve_is_passive_over_one_step_by_hand() {
    // the midpoint constant impedance over one exactly integrated step:
    // V_c(k+1) - V_c(k) - F_ext de = -h e'_mid D_c e'_mid <= 0, where a
    // velocity reversal within the step makes the sample-time law push energy in
    use tank_impedance_core::{Plant, PlantParams};
    let cfg = config(0.5, 20.0, 0.2);
    let c = build_controller(ControllerKind::Exponential, &cfg).unwrap();
    let mut s = hand_sample(0.0);
    s.v[0] = 0.31; // e' = 0.01, and a force that reverses it within the step
    s.f_ext[0] = -30.0;
    s.a_d[0] = 0.0;
    let h = 0.05;
    let out = c.evaluate(&s, h).unwrap();
    let params = PlantParams {
        lambda: cfg.robot.lambda,
        mu: Matrix::<1>::zeros(),
        f_g: s.f_g,
    };
    let mut plant = Plant::new(params, s.x, s.v).unwrap();
    // a plant without mu, so the controller's mu v compensation is taken back out
    plant.step(&(out.f_tau() - cfg.robot.mu * s.v), &s.f_ext, h);
    // the reference moves with v_d and a_d = 0
    let e1 = plant.x[0] - (s.x_d[0] + s.v_d[0] * h);
    let ed1 = plant.v[0] - s.v_d[0];
    let v = |e: f64, ed: f64| 0.5 * 10.0 * ed * ed + 0.5 * 12.0 * e * e;
    let (e0, ed0) = (out.e()[0], out.e_dot()[0]);
    assert!(ed0 * ed1 < 0.0, "the velocity reverses within the step");
    let cost = v(e1, ed1) - v(e0, ed0) - s.f_ext[0] * (e1 - e0);
    let ed_mid = (e1 - e0) / h;
    assert!(close(cost, -h * 1.0 * ed_mid * ed_mid), "{cost}");
    assert!(cost <= 0.0);
}

#[test]
fn exact_booking_by_hand() {
    // step from (e, e') = (0.2, 0.2) to (0.2002, 0.19) with F_ext = 3 held:
    // port work 3 * 0.0002 = 0.0006; V_c 0.44 -> 0.42098024;
    // T = 1 + 0.0006 - (0.42098024 - 0.44) = 1.01961976
    for kind in TANKS {
        let mut c = build_controller(kind, &config(0.1, 20.0, 1.0)).unwrap();
        let first = c.evaluate(&hand_sample(0.0), 1e-3).unwrap();
        assert_eq!(first.tank_energy(), Some(1.0));
        c.commit(&first);
        let out = c
            .evaluate(&hand_sample_at(1e-3, 0.2002, 0.19), 1e-3)
            .unwrap();
        assert_eq!(out.reference_jump(), None);
        let t = out.tank_energy().unwrap();
        assert!(close(t, 1.01961976), "{kind:?}: {t}");
        assert!(
            close(out.p_tank(), (1.0 - 1.01961976) / 1e-3),
            "{}",
            out.p_tank()
        );
        assert!(
            out.passivity_margin().abs() < 1e-15,
            "{}",
            out.passivity_margin()
        );
        assert_eq!(out.sigma(), Some(1.0));
        let storage = kind.tank_function().unwrap();
        assert!(close(out.x_t().unwrap(), storage.state(t)));
    }
}

#[test]
fn a_goal_change_is_booked_as_reference_energy_by_hand() {
    // the step of exact_booking_by_hand, but the goal moves 0.1 m ahead at
    // the sample, so e = 0.1002 instead of 0.2002: the tank books the step as
    // if the reference had continued (T = 1.01961976), and the storage's jump
    // 1/2 12 (0.1002^2 - 0.2002^2) = -0.18024 J is the reference's
    for kind in ControllerKind::ALL {
        let mut c = build_controller(kind, &config(0.1, 20.0, 1.0)).unwrap();
        let first = c.evaluate(&hand_sample(0.0), 1e-3).unwrap();
        c.commit(&first);
        let mut s = hand_sample_at(1e-3, 0.2002, 0.19);
        let without = c.evaluate(&s, 1e-3).unwrap();
        s.x_d[0] += 0.1;
        let out = c.evaluate(&s, 1e-3).unwrap();
        let jump = match kind {
            // the conventional controller's storage is V_d (19): K_d = 4
            ControllerKind::Conventional => 0.5 * 4.0 * (0.1002f64.powi(2) - 0.2002f64.powi(2)),
            _ => 0.5 * 12.0 * (0.1002f64.powi(2) - 0.2002f64.powi(2)),
        };
        assert!(
            close(out.reference_jump().unwrap().energy, jump),
            "{kind:?}: {out:?}"
        );
        assert!(close(out.reference_energy(), jump), "{kind:?}");
        assert!(out.reference_jump_started());
        if kind != ControllerKind::Conventional {
            assert!(close(out.tank_energy().unwrap(), 1.01961976), "{kind:?}");
        }
        // booked piecewise, the loop is as passive as without the jump
        assert!(
            (out.passivity_margin() - without.passivity_margin()).abs() < 1e-15,
            "{kind:?}: {out:?}"
        );
    }
}

#[test]
fn a_full_tank_refuses_energy() {
    // the same step into a tank already at T_max: the 0.0196 J is dissipated
    let mut c = build_controller(ControllerKind::Exponential, &config(0.1, 20.0, 20.0)).unwrap();
    let first = c.evaluate(&hand_sample(0.0), 1e-3).unwrap();
    c.commit(&first);
    let out = c
        .evaluate(&hand_sample_at(1e-3, 0.2002, 0.19), 1e-3)
        .unwrap();
    assert_eq!(out.tank_energy(), Some(20.0));
    assert_eq!(out.sigma(), Some(0.0));
    assert!(
        close(out.passivity_margin(), 0.01961976),
        "{}",
        out.passivity_margin()
    );
}

#[test]
fn paper_update_by_hand() {
    // (25) at x_t = 0 (T = 1): x_t' = 1 * 0.2 * 1 * 0.2 - F_w 0.2 with
    // F_w = Lambda_c (0.36 - 0.04) = 3.2, so x_t' = -0.6
    // (36) at T = 2 (x_t = 2): x_t' = (0.04 - 0.64) / 2 = -0.3
    for (kind, t0, x_next) in [
        (ControllerKind::Exponential, 1.0, -0.6e-3),
        (ControllerKind::Quadratic, 2.0, 2.0 - 0.3e-3),
    ] {
        let mut cfg = config(0.1, 20.0, t0);
        cfg.update = TankUpdate::Paper;
        let mut c = build_controller(kind, &cfg).unwrap();
        // horizon 0: the closed-valve acceleration of the continuous law, as in the paper
        let first = c.evaluate(&hand_sample(0.0), 0.0).unwrap();
        assert_eq!(first.valve(), 1.0);
        assert!(close(first.f_tau()[0], 3.625));
        c.commit(&first);
        let out = c.evaluate(&hand_sample(1e-3), 1e-3).unwrap();
        assert!(
            close(out.x_t().unwrap(), x_next),
            "{kind:?}: {:?}",
            out.x_t()
        );
    }
}

#[test]
fn evaluate_is_pure_and_commit_advances() {
    let mut c = build_controller(ControllerKind::Exponential, &config(0.1, 20.0, 1.0)).unwrap();
    let a = c.evaluate(&hand_sample(0.0), 1e-3).unwrap();
    let b = c.evaluate(&hand_sample(0.0), 1e-3).unwrap();
    assert_eq!(a, b);
    assert_eq!(c.state(), None);
    c.commit(&a);
    assert!(c.state().is_some());
    c.reset();
    assert_eq!(c.state(), None);
}

/// The hand sample at sample `k` of 1 ms, the robot drifting off it.
fn moving_sample(k: usize) -> Sample<1> {
    let mut s = hand_sample(k as f64 * 1e-3);
    s.x[0] += 1e-4 * k as f64;
    s.v[0] -= 2e-3 * k as f64;
    s
}

/// `evaluate_into` is `evaluate` built in the caller's slot: the same step,
/// bit for bit (compared by their `Debug`, which NaN outputs do not defeat),
/// along a run of committed steps; on an error the slot keeps what it held.
#[test]
fn evaluate_into_builds_the_same_step_in_place() {
    for kind in ControllerKind::ALL {
        let mut c = build_controller(kind, &config(0.1, 20.0, 1.0)).unwrap();
        let mut slot = None;
        for k in 0..50 {
            let s = moving_sample(k);
            let returned = c.evaluate(&s, 1e-3).unwrap();
            c.evaluate_into(&s, 1e-3, &mut slot).unwrap();
            let built = slot.as_ref().unwrap();
            assert_eq!(
                format!("{returned:?}"),
                format!("{built:?}"),
                "{kind:?} at {k}"
            );
            c.commit(built);
        }
        let kept = format!("{slot:?}");
        let mut bad = hand_sample(1.0);
        bad.x[0] = f64::INFINITY;
        assert!(c.evaluate_into(&bad, 1e-3, &mut slot).is_err());
        assert_eq!(format!("{slot:?}"), kept, "{kind:?}");
    }
}

/// `evaluate_kept` + `commit_kept` are `evaluate` + `commit` with the step
/// in the controller's own slots: the same steps and states, bit for bit,
/// for each controller and both tank laws, along a run that also
/// evaluates twice before committing, commits a step the caller holds,
/// restores a state and resets. After an error, or with nothing evaluated,
/// there is nothing to commit.
#[test]
fn evaluate_kept_and_commit_kept_are_evaluate_and_commit() {
    let mut paper = config(0.1, 20.0, 1.0);
    paper.update = TankUpdate::Paper;
    let configs = [config(0.1, 20.0, 1.0), paper];
    for (cfg, kind) in configs
        .iter()
        .flat_map(|c| ControllerKind::ALL.map(|k| (c, k)))
    {
        let mut by_copy = build_controller(kind, cfg).unwrap();
        let mut kept = build_controller(kind, cfg).unwrap();
        assert!(!kept.commit_kept(), "{kind:?}: nothing evaluated yet");
        let mut saved = None;
        for k in 0..60 {
            let s = moving_sample(k);
            let step = by_copy.evaluate(&s, 1e-3).unwrap();
            by_copy.commit(&step);
            if k % 7 == 3 {
                // an evaluation of another sample, replaced before the commit
                let mut other = s;
                other.v[0] += 0.5;
                kept.evaluate_kept(&other, 1e-3).unwrap();
            }
            let built = format!("{:?}", kept.evaluate_kept(&s, 1e-3).unwrap());
            assert_eq!(format!("{step:?}"), built, "{kind:?} at {k}");
            match k {
                // the caller's copy committed, as commit does
                20 => kept.commit(&step),
                _ => assert!(kept.commit_kept(), "{kind:?} at {k}"),
            }
            assert!(!kept.commit_kept(), "{kind:?} at {k}: committed once");
            // (by `Debug`: the paper's law predicts NaN)
            let state = |c: &tank_impedance_core::AnyController<1>| format!("{:?}", c.state());
            assert_eq!(state(&kept), state(&by_copy), "{kind:?} at {k}");
            if k == 30 {
                saved = kept.state();
            }
            if k == 40 {
                // a restore: the next step books from the state restored
                by_copy.set_state(saved).unwrap();
                kept.set_state(saved).unwrap();
            }
        }
        let mut bad = hand_sample(1.0);
        bad.x[0] = f64::INFINITY;
        let before = format!("{:?}", kept.state());
        kept.evaluate_kept(&hand_sample(0.061), 1e-3).unwrap();
        assert!(kept.evaluate_kept(&bad, 1e-3).is_err());
        assert!(!kept.commit_kept(), "{kind:?}: nothing kept after an error");
        assert_eq!(format!("{:?}", kept.state()), before, "{kind:?}");
        kept.evaluate_kept(&hand_sample(0.061), 1e-3).unwrap();
        kept.reset();
        by_copy.reset();
        assert!(!kept.commit_kept(), "{kind:?}: a reset drops the step kept");
        let s = hand_sample(0.0);
        let fresh = format!("{:?}", by_copy.evaluate(&s, 1e-3).unwrap());
        assert_eq!(
            format!("{:?}", kept.evaluate_kept(&s, 1e-3).unwrap()),
            fresh
        );
    }
}

#[test]
fn non_finite_inputs_are_errors_not_forces() {
    for kind in ControllerKind::ALL {
        let c = build_controller(kind, &config(0.1, 20.0, 1.0)).unwrap();
        let mut s = hand_sample(0.0);
        s.k_d[0] = f64::NAN;
        match c.evaluate(&s, 1e-3) {
            Err(ControlError::NonFiniteInput { name: "K_d", .. }) => {}
            other => panic!("{kind:?}: {other:?}"),
        }
    }
}

/// With a tank that never runs dry the closed loop is the desired impedance
/// (18): the same trajectory as the conventional controller, bit for bit.
fn never_empty_equals_conventional<const N: usize>(seed: u64) {
    let tank = TankParams {
        t_max: 1e12,
        t_min: 0.1,
        t_0: 1e12,
    };
    let mut lp = Loop::<N>::paper_like(seed, tank);
    lp.steps = 20_000;
    let reference = lp.run(ControllerKind::Conventional);
    assert!(reference.error.is_none() && reference.outputs.len() == lp.steps + 1);
    for kind in TANKS {
        let trace = lp.run(kind);
        assert_eq!(
            trace.outputs.len(),
            reference.outputs.len(),
            "N={N} {kind:?}"
        );
        for (k, (a, b)) in trace.outputs.iter().zip(&reference.outputs).enumerate() {
            assert_eq!(a.valve(), 1.0, "N={N} {kind:?} k={k}");
            assert_eq!(a.f_tau(), b.f_tau(), "N={N} {kind:?} k={k}");
            assert_eq!(trace.x[k], reference.x[k], "N={N} {kind:?} k={k}");
        }
    }
}

#[test]
fn never_empty_tank_equals_conventional_n1() {
    never_empty_equals_conventional::<1>(1);
}
#[test]
fn never_empty_tank_equals_conventional_n3() {
    never_empty_equals_conventional::<3>(3);
}
#[test]
fn never_empty_tank_equals_conventional_n7() {
    never_empty_equals_conventional::<7>(7);
}

/// The paper's tank bounds on coupled N-DOF matrices: bounded, passive, the
/// tank never below zero.
fn coupled_tanks_are_passive<const N: usize>(seed: u64) {
    let lp = Loop::<N>::paper_like(
        seed,
        TankParams {
            t_max: 20.0,
            t_min: 0.1,
            t_0: 1.0,
        },
    );
    for kind in TANKS {
        let trace = lp.run(kind);
        assert!(trace.error.is_none(), "{:?}", trace.error);
        assert_eq!(trace.outputs.len(), lp.steps + 1);
        for o in &trace.outputs {
            assert!(
                o.passivity_margin() >= -1e-9,
                "N={N}: {}",
                o.passivity_margin()
            );
            assert!(o.tank_energy().unwrap() >= 0.0);
            assert!(o.e().amax() < 5.0);
        }
    }
}

#[test]
fn coupled_tanks_are_passive_n1() {
    coupled_tanks_are_passive::<1>(11);
}
#[test]
fn coupled_tanks_are_passive_n3() {
    coupled_tanks_are_passive::<3>(13);
}
#[test]
fn coupled_tanks_are_passive_n7() {
    coupled_tanks_are_passive::<7>(17);
}

/// Lambda_d = 10 + 10 sin(0.1 t) is zero at t = 15 pi: the tank controllers
/// raise it to the floor and ride through at every step size.
#[test]
fn tanks_ride_through_the_zero_crossing_of_lambda_d() {
    for dt in [1e-4, 1e-3, 1e-2, 5e-2] {
        let mut sc = Preset::Step.scenario();
        sc.dt = dt;
        sc.t_end = 60.0;
        for kind in TANKS {
            let mut t_min_seen = f64::INFINITY;
            let r = sim::run::<1>(&sc, "step", RunSpec::new(kind), |s, o| {
                assert!(
                    o.f_tau().iter().all(|f| f.is_finite() && f.abs() < 500.0),
                    "t={} F={}",
                    s.t,
                    o.f_tau()
                );
                if (s.t - 15.0 * std::f64::consts::PI).abs() < 0.5 * dt {
                    assert!(o.inertia_limited(), "floor active at the crossing");
                }
                t_min_seen = t_min_seen.min(o.tank_energy().unwrap());
            })
            .unwrap();
            assert!(
                !r.summary.diverged,
                "dt={dt} {kind:?}: {:?}",
                r.summary.reason
            );
            assert!(r.inertia_limited > 0);
            assert!(r.summary.passivity_margin_min >= -1e-9, "dt={dt}");
            assert!(
                t_min_seen >= 0.0 && t_min_seen >= sc.tank.t_min - 1e-3,
                "dt={dt} {kind:?}: {t_min_seen}"
            );
        }
    }
}

#[test]
fn conventional_blows_up_at_the_zero_crossing() {
    let r = sim::run::<1>(
        &Preset::Free.scenario(),
        "free",
        RunSpec::new(ControllerKind::Conventional),
        |_, _| {},
    )
    .unwrap();
    assert!(r.summary.diverged);
    let t = r.summary.t_diverged.unwrap();
    assert!((46.0..48.5).contains(&t), "{t}");
}

#[test]
fn paper_update_with_an_empty_tank_ends_as_diverged() {
    for kind in TANKS {
        let mut sc = Preset::Step.scenario();
        sc.tank.t_0 = 0.0;
        let spec = RunSpec {
            update: TankUpdate::Paper,
            ..RunSpec::new(kind)
        };
        let r = sim::run::<1>(&sc, "step", spec, |_, _| {}).unwrap();
        assert!(r.summary.diverged, "{kind:?}");
        assert!(
            r.summary.reason.as_deref().unwrap().contains("tank"),
            "{:?}",
            r.summary.reason
        );
    }
}

#[test]
fn paper_update_of_the_exponential_tank_overflows_from_a_tiny_tank() {
    let mut sc = Preset::Step.scenario();
    sc.tank.t_0 = 1e-6;
    let spec = RunSpec {
        update: TankUpdate::Paper,
        ..RunSpec::new(ControllerKind::Exponential)
    };
    let r = sim::run::<1>(&sc, "step", spec, |_, _| {}).unwrap();
    assert!(r.summary.diverged);
    assert!(r.summary.reason.unwrap().contains("overflows"));
    // while the exact update of the same tank starts from 1e-6 J and is fine
    let r = sim::run::<1>(
        &sc,
        "step",
        RunSpec::new(ControllerKind::Exponential),
        |_, _| {},
    )
    .unwrap();
    assert!(!r.summary.diverged && r.summary.passivity_margin_min >= -1e-9);
}

#[test]
fn exact_tanks_differ_only_in_the_reported_state() {
    let sc = Preset::Random.scenario();
    let mut quad = Vec::new();
    sim::run::<1>(
        &sc,
        "random",
        RunSpec::new(ControllerKind::Quadratic),
        |_, o| quad.push(*o),
    )
    .unwrap();
    let mut k = 0;
    sim::run::<1>(
        &sc,
        "random",
        RunSpec::new(ControllerKind::Exponential),
        |_, o| {
            assert_eq!(o.f_tau(), quad[k].f_tau());
            assert_eq!(o.tank_energy(), quad[k].tank_energy());
            let t = o.tank_energy().unwrap();
            assert!(close(o.x_t().unwrap(), TankFunction::Exponential.state(t)));
            assert!(close(
                quad[k].x_t().unwrap(),
                TankFunction::Quadratic.state(t)
            ));
            k += 1;
        },
    )
    .unwrap();
    assert_eq!(k, quad.len());
}

#[test]
fn presets_run_on_3_and_7_axes() {
    for p in Preset::ALL {
        let sc = p.scenario();
        let r1 = sim::run::<1>(
            &sc,
            p.name(),
            RunSpec::new(ControllerKind::Exponential),
            |_, _| {},
        )
        .unwrap();
        let r3 = sim::run::<3>(
            &sc,
            p.name(),
            RunSpec::new(ControllerKind::Exponential),
            |_, _| {},
        )
        .unwrap();
        let r7 = sim::run::<7>(
            &sc,
            p.name(),
            RunSpec::new(ControllerKind::Exponential),
            |_, _| {},
        )
        .unwrap();
        for r in [&r1, &r3, &r7] {
            assert!(!r.summary.diverged);
            assert!(r.summary.max_abs_error < 5.0);
            assert!(r.summary.passivity_margin_min >= -1e-9);
        }
    }
}

#[test]
fn force_limit_is_respected_and_booked() {
    // 20 N binds at thousands of samples of the step preset (unlimited: 35 N)
    let sc = Preset::Step.scenario();
    let spec = RunSpec {
        f_max: 20.0,
        ..RunSpec::new(ControllerKind::Exponential)
    };
    let mut saturated = 0;
    let r = sim::run::<1>(&sc, "step", spec, |_, o| {
        assert!(o.f_tau()[0].abs() <= 20.0);
        saturated += (o.f_tau()[0].abs() == 20.0) as usize;
    })
    .unwrap();
    assert!(saturated > 1000, "{saturated}");
    assert!(!r.summary.diverged);
    assert!(r.summary.passivity_margin_min >= -1e-9);
    assert!(r.summary.tank_energy_min.unwrap() >= sc.tank.t_min - 1e-3);
}

#[test]
fn a_limit_too_tight_to_track_puts_the_tank_in_debt_honestly() {
    // At 8 N the robot cannot follow x_d; the energy the runaway reference
    // pumps into V_c is booked against the tank like all non-port energy. The
    // bookkeeping stays exact and the outputs finite; T stops at 0 and the
    // passivity margin reports the debt instead of hiding it, as the books
    // do (docs/controller.md, "Actuator limit", §16).
    let mut sc = Preset::Step.scenario();
    sc.t_end = 60.0;
    let spec = RunSpec {
        f_max: 8.0,
        ..RunSpec::new(ControllerKind::Exponential)
    };
    let mut books = f64::INFINITY;
    let r = sim::run::<1>(&sc, "step", spec, |_, o| {
        assert!(o.f_tau()[0].abs() <= 8.0);
        assert!(o.x_t().unwrap().is_finite());
        let (t, b) = (o.tank_energy().unwrap(), o.tank_books().unwrap());
        assert_eq!(t, b.max(0.0));
        // the margin is the debt, to rounding
        assert!((o.passivity_margin() - b.min(0.0)).abs() < 1e-9);
        books = books.min(b);
    })
    .unwrap();
    assert!(!r.summary.diverged);
    assert!(books < 0.0);
    assert_eq!(r.summary.tank_energy_min, Some(0.0));
    assert!((r.summary.passivity_margin_min - books).abs() < 1e-9);
    assert_eq!(r.valve_min, 0.0);
}
