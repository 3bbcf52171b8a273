//! The tank's guarantee under a robot model that is not exact, friction,
//! contact and varying steps (docs/controller.md §13), as a property over the
//! family of issue 11:
//!
//! - the three paper presets, N = 1 and 3;
//! - steps fixed in [1, 20] ms, or varying from step to step in [1 ms, h_max]
//!   with `h_max` in [1, 20] ms declared to the controller;
//! - plant inertia 0.7 to 1.3 times the model's, plant viscous friction 0.1
//!   to 20 times the model's, Coulomb friction up to 2 N;
//! - half the cases with a wall at 2 to 8 m (the reference swings over
//!   ±10 m), 1e2 to 1e4 N/m, 0 to 20 N s/m, its force sensed as `F_ext`.
//!
//! The controller runs as a loop with a robot should configure it
//! (`model_error_gain` 0.5; MODEL_ERROR_GAIN=0 measures the default).
//! Each case checks, at every sample: the passivity margin (34) to 1e-9 J,
//! `T >= 0`, and `T >= 0.65 T_min` (the exact-model undershoot bound of 25 %
//! plus 10 %; measured in docs/controller.md §13), and the run does not
//! diverge. Named cases in `model_error_cases` pin the issue's own table.
//!
//! CI: 48 cases of 40 s (one in eight of 100 s); MODEL_ERROR_CASES widens the
//! search and MODEL_ERROR_REPORT=1 (with --nocapture) prints one line per case.

use proptest::prelude::*;
use tank_impedance_core::Choice;
use tank_impedance_core::{ControllerConfig, ControllerKind, ForceSensing, Vector};
use tank_impedance_sim::scenario::{ModelSpec, Preset, Scenario, WallSpec};
use tank_impedance_sim::{self as sim, RunSpec};

#[derive(Debug, Clone)]
struct Case {
    scenario: Scenario,
    kind: ControllerKind,
    n: usize,
}

fn case() -> impl Strategy<Value = Case> {
    let timing = (
        0..3usize,
        1e-3..0.02f64,
        any::<bool>(),
        any::<u64>(),
        prop::bool::weighted(0.125),
    );
    let plant = (0.7..1.3f64, -1.0..1.30103f64, 0.0..2.0f64);
    let wall = (any::<bool>(), 2.0..8.0f64, 2.0..4.0f64, 0.0..20.0f64);
    let who = (any::<bool>(), any::<bool>());
    (timing, plant, wall, who).prop_map(
        |(
            (preset, dt, varying, seed, long),
            (inertia, mu_log, f_c),
            (has_wall, x, k_log, d),
            (quad, three),
        )| {
            let mut s = Preset::ALL[preset].scenario();
            s.t_end = if long { 100.0 } else { 40.0 };
            if varying {
                s.dt = 1e-3;
                s.dt_max = Some(dt.max(1e-3));
                s.dt_seed = seed;
            } else {
                s.dt = dt;
            }
            s.model = Some(ModelSpec {
                lambda: s.plant.lambda,
                mu: s.plant.mu,
            });
            s.plant.lambda *= inertia;
            s.plant.mu *= 10f64.powf(mu_log);
            s.plant.f_c = f_c;
            if has_wall {
                s.wall = Some(WallSpec {
                    x,
                    k: 10f64.powf(k_log),
                    d,
                });
            }
            Case {
                scenario: s,
                kind: if quad {
                    ControllerKind::Quadratic
                } else {
                    ControllerKind::Exponential
                },
                n: if three { 3 } else { 1 },
            }
        },
    )
}

/// How far below `T_min` the tank may go, as a fraction of `T_min`: the
/// exact-model bound of docs/controller.md §6 (25 %) plus the 10 % the issue
/// allows for model error. Measured over 1 000 cases: docs/controller.md §13.
const BOUND: f64 = 0.35;

struct Seen {
    t_min: f64,
    margin: f64,
}

fn run_case<const N: usize>(c: &Case, spec: RunSpec) -> (sim::RunResult, Seen) {
    let mut seen = Seen {
        t_min: f64::INFINITY,
        margin: f64::INFINITY,
    };
    let r = sim::run::<N>(&c.scenario, "family", spec, |_, o| {
        let t = o.tank_energy().unwrap();
        seen.t_min = seen.t_min.min(t);
        seen.margin = seen.margin.min(o.passivity_margin());
    })
    .unwrap();
    (r, seen)
}

/// The controller as a loop with a robot in it should be configured: the
/// measured model error cancelled at the recommended rate.
fn with_robot(kind: ControllerKind) -> RunSpec {
    let mut spec = RunSpec::new(kind);
    spec.model_error_gain = ControllerConfig::<1>::RECOMMENDED_MODEL_ERROR_GAIN;
    spec
}

fn check<const N: usize>(c: &Case) -> Result<(), TestCaseError> {
    let gain = std::env::var("MODEL_ERROR_GAIN")
        .ok()
        .and_then(|v| v.parse().ok());
    let mut spec = with_robot(c.kind);
    spec.model_error_gain = gain.unwrap_or(spec.model_error_gain);
    let (r, seen) = run_case::<N>(c, spec);
    let t_min = c.scenario.tank.t_min;
    let h = c.scenario.dt_max.unwrap_or(c.scenario.dt);
    let undershoot = (t_min - seen.t_min) / t_min;
    if std::env::var_os("MODEL_ERROR_REPORT").is_some() {
        let (before, _) = run_case::<N>(c, RunSpec::new(c.kind).assuming_exact_model());
        println!(
            "case force={:?} t_end={} h={h:.4} varying={} N={N} inertia={:.3} mu={:.3} F_c={:.2} wall={:?} undershoot={undershoot:.4} before={:.4} true={:.4} maxe={:.3} diverged={}",
            c.scenario.force.kind,
            c.scenario.t_end,
            c.scenario.dt_max.is_some(),
            c.scenario.plant.lambda / 10.0,
            c.scenario.plant.mu / 0.05,
            c.scenario.plant.f_c,
            c.scenario.wall.map(|w| (w.x, w.k, w.d)),
            (t_min - before.summary.tank_energy_min.unwrap()) / t_min,
            r.summary.true_tank_min.unwrap(),
            r.summary.max_abs_error,
            r.summary.diverged,
        );
        return Ok(());
    }
    prop_assert!(!r.summary.diverged, "{:?}", r.summary.reason);
    if c.scenario.wall.is_none() {
        // tracking degrades gracefully: the same run with an exact model
        let mut exact = c.scenario.clone();
        let model = exact.model.take().unwrap();
        (exact.plant.lambda, exact.plant.mu, exact.plant.f_c) = (model.lambda, model.mu, 0.0);
        let (reference, _) = run_case::<N>(
            &Case {
                scenario: exact,
                ..c.clone()
            },
            RunSpec::new(c.kind),
        );
        prop_assert!(
            r.summary.rms_error <= 1.2 * reference.summary.rms_error + 0.05,
            "rms error {} m, exact model {} m",
            r.summary.rms_error,
            reference.summary.rms_error
        );
    }
    prop_assert!(seen.margin >= -1e-9, "margin {}", seen.margin);
    prop_assert!(seen.t_min >= 0.0, "T = {} < 0", seen.t_min);
    prop_assert!(
        undershoot <= BOUND,
        "T = {} J: {:.1} % below T_min at h = {h}",
        seen.t_min,
        100.0 * undershoot,
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("MODEL_ERROR_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(48),
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x11),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn the_tank_stays_solvent_over_the_family(c in case()) {
        match c.n {
            1 => check::<1>(&c)?,
            _ => check::<3>(&c)?,
        }
    }
}

/// The issue's own table (step preset, 1 ms, 100 s, model Lambda = 10 kg,
/// mu = 0.05 N s/m): the controller as it was reproduces the issue's numbers,
/// and the controller as it is keeps `T >= 0.65 T_min`.
#[test]
fn the_model_error_table_with_and_without_cancellation() {
    for (lambda, mu, issue) in [
        (12.0, 0.05, -0.53),
        (8.0, 0.05, -0.49),
        (15.0, 0.05, -1.99),
        (10.0, 3.0, -0.19),
    ] {
        let mut s = Preset::Step.scenario();
        s.model = Some(ModelSpec {
            lambda: 10.0,
            mu: 0.05,
        });
        (s.plant.lambda, s.plant.mu) = (lambda, mu);
        let kind = ControllerKind::Exponential;
        // the books: the debt below 0 that T (stopping at 0) does not show
        let mut books = f64::INFINITY;
        let before = sim::run::<1>(
            &s,
            "step",
            RunSpec::new(kind).assuming_exact_model(),
            |_, o| books = books.min(o.tank_books().unwrap()),
        )
        .unwrap();
        let after = sim::run::<1>(&s, "step", RunSpec::new(kind), |_, _| {}).unwrap();
        let (b, a) = (before.summary, after.summary);
        assert!((books - issue).abs() < 0.005, "{lambda} {mu}: {b:?}");
        assert!((b.passivity_margin_min - books.min(0.0)).abs() < 1e-9);
        assert!(
            a.tank_energy_min.unwrap() >= 0.65 * s.tank.t_min,
            "{lambda} {mu}: {a:?}"
        );
        assert!(!a.diverged && a.max_abs_error < 1.7, "{a:?}");
        // cancelling the measured error brings the tracking back to the
        // exact model's (1.495 m)
        let mut cancel = RunSpec::new(kind);
        cancel.model_error_gain = ControllerConfig::<1>::RECOMMENDED_MODEL_ERROR_GAIN;
        let c = sim::run::<1>(&s, "step", cancel, |_, _| {})
            .unwrap()
            .summary;
        assert!(c.tank_energy_min.unwrap() >= 0.65 * s.tank.t_min, "{c:?}");
        assert!((c.max_abs_error - 1.4948).abs() < 2e-3, "{c:?}");
        assert!(
            b.tank_low_episodes.unwrap() > 0,
            "the old controller overdrew it"
        );
        // the cost is reported: the plant's inertia is not the model's
        assert!(a.model_error_energy.unwrap().abs() > 1e-3, "{a:?}");
    }
}

/// Varying steps with an exact model (the issue's four seeds, 0.1 to 20 ms):
/// planning for the declared `h_max` keeps `T_min`; the old plan did not.
#[test]
fn varying_steps_are_planned_for_h_max() {
    for seed in 1..=4 {
        let mut s = Preset::Step.scenario();
        (s.dt, s.dt_max, s.dt_seed) = (1e-4, Some(0.02), seed);
        s.t_end = 50.0;
        let kind = ControllerKind::Exponential;
        let before = sim::run::<1>(
            &s,
            "step",
            RunSpec::new(kind).assuming_exact_model(),
            |_, _| {},
        )
        .unwrap();
        let after = sim::run::<1>(&s, "step", RunSpec::new(kind), |_, _| {}).unwrap();
        assert!(
            before.summary.tank_energy_min.unwrap() < 0.9 * s.tank.t_min,
            "seed {seed}"
        );
        assert!(
            after.summary.tank_energy_min.unwrap() >= 0.99 * s.tank.t_min,
            "seed {seed}"
        );
    }
}

/// With an exact model and the paper's steps nothing the mechanism adds
/// engages: every figure of every run equals the old controller's bit for bit.
#[test]
fn an_exact_model_changes_nothing() {
    for preset in Preset::ALL {
        for kind in [ControllerKind::Quadratic, ControllerKind::Exponential] {
            let s = preset.scenario();
            let mut old = Vec::new();
            let mut new = Vec::new();
            sim::run::<1>(
                &s,
                "paper",
                RunSpec::new(kind).assuming_exact_model(),
                |_, o| old.push(*o),
            )
            .unwrap();
            sim::run::<1>(&s, "paper", RunSpec::new(kind), |_, o| new.push(*o)).unwrap();
            assert_eq!(old.len(), new.len());
            for (a, b) in old.iter().zip(&new) {
                assert_eq!(a.f_tau(), b.f_tau(), "{} {}", preset.name(), kind.name());
                assert_eq!(a.tank_energy(), b.tank_energy());
                assert_eq!(*b.model_error_force(), Vector::<1>::zeros());
                assert_eq!(b.recovery(), 0.0);
                assert!(b.tank_low_started().is_none());
            }
        }
    }
}

/// A wall sensed through a held force books energy that never came: the
/// trapezoid (force_sensing = continuous) books what the plant saw.
#[test]
fn a_stiff_wall_is_booked_by_the_trapezoid() {
    let mut s = Preset::Step.scenario();
    s.wall = Some(WallSpec {
        x: 5.0,
        k: 1e4,
        d: 0.0,
    });
    let kind = ControllerKind::Exponential;
    let mut held = RunSpec::new(kind);
    held.sensing = Some(ForceSensing::Held);
    let held = sim::run::<1>(&s, "wall", held, |_, _| {}).unwrap().summary;
    let trapezoid = sim::run::<1>(&s, "wall", RunSpec::new(kind), |_, _| {})
        .unwrap()
        .summary;
    // held: the booked tank stays up while the plant's port says it is far below zero
    assert!(held.true_tank_min.unwrap() < -5.0, "{held:?}");
    assert!(
        trapezoid.true_tank_min.unwrap() > 0.8 * s.tank.t_min,
        "{trapezoid:?}"
    );
    assert!(trapezoid.tank_energy_min.unwrap() > 0.9 * s.tank.t_min);
}
