//! Passivity as a property: for random schedules, forces, tanks and step sizes
//! from 0.1 ms to 50 ms, the sampled closed loop keeps (34) to rounding, the
//! tank never goes negative, and it goes below `T_min` by at most the
//! documented undershoot bound (docs/controller.md §6).
//!
//! - `sampled_tanks_are_passive_1dof`: the scenario file's scalar loop; one
//!   case in eight runs the paper's full 100 s (at dt >= 1 ms).
//! - `coupled_tanks_are_passive_{3,7}dof`: random symmetric positive definite,
//!   non-diagonal `Lambda_c, D_c, K_c` and robot inertia, and symmetric (not
//!   necessarily definite) time-varying parts, so `Lambda_d` can lose
//!   definiteness in some directions only; forces and references differ per
//!   axis. One case in eight runs 100 s.
//!
//! CI budget: 64 cases per test, under 10 s for the three tests in the test
//! profile on the 2-core machine (measured 3.7 s). PROPTEST_CASES and
//! PROPTEST_RNG_SEED widen the search; PASSIVITY_REPORT=1 (with --nocapture)
//! prints one line per case for statistics.

use crate::common::Loop;
use proptest::prelude::*;
use tank_impedance_core::{
    ControllerConfig, ControllerKind, Matrix, PlantParams, TankParams, Vector,
};
use tank_impedance_sim::scenario::{
    ForceKind, ForceSpec, ImpedanceSpec, PlantSpec, Scenario, Schedule, TankSpec, Trajectory,
};
use tank_impedance_sim::{self as sim, RunSpec};

/// How far below `T_min` the tank may go, as a fraction of `T_min`
/// (docs/controller.md §6: the worst of 40 012 random cases was 25 %).
const UNDERSHOOT_BOUND: f64 = 0.25;

#[derive(Debug, Clone)]
struct Case {
    scenario: Scenario,
    kind: ControllerKind,
}

fn case() -> impl Strategy<Value = Case> {
    let timing = (1e-4..0.05f64, 1.0..8.0f64, prop::bool::weighted(0.125));
    // amplitudes as fractions of the constant part: Lambda up to 1.5 (crosses zero)
    let lambda = (1.0..20.0f64, 0.0..1.5f64, 0.05..2.0f64);
    let damping = (0.5..10.0f64, 0.0..1.0f64, 0.05..3.0f64);
    let stiffness = (0.0..1.0f64, 0.0..2.0f64, 0.05..3.0f64);
    let force = (0..3u8, 0.0..20.0f64, 0.0..5.0f64, 0.1..3.0f64, any::<u64>());
    let tank = (0.01..1.0f64, 1.5..100.0f64, 0.0..1.0f64, any::<bool>());
    let motion = (
        0.0..5.0f64,
        0.0..1.0f64,
        -1.0..1.0f64,
        -1.0..1.0f64,
        // in half the cases a new goal at runtime: x_d jumps by up to 5 m
        prop::option::weighted(0.5, (-5.0..5.0f64, 0.0..1.0f64)),
    );
    (timing, lambda, damping, stiffness, force, tank, motion).prop_map(
        |(
            (dt, t_end, long),
            (lc, la, lw),
            (dc, da, dw),
            (kf, ka, kw),
            (fk, fm, ft, fb, seed),
            (tmin, tmax_f, t0_f, quad),
            (amp, w, x0, v0, goal),
        )| {
            let kc = kf * 50.0;
            let t_max = tmin * tmax_f;
            // the paper's horizon for a share of the cases
            let (dt, t_end) = if long {
                (dt.max(1e-3), 100.0)
            } else {
                (dt, t_end.min(2000.0 * dt))
            };
            let scenario = Scenario {
                t_end,
                dt,
                trajectory: Trajectory {
                    amplitude: amp,
                    omega: w,
                    goal_offset: goal.map_or(0.0, |g| g.0),
                    goal_time: goal.map_or(0.0, |g| g.1 * t_end),
                },
                impedance: ImpedanceSpec {
                    lambda: Schedule {
                        constant: lc,
                        amplitude: la * lc,
                        omega: lw,
                    },
                    damping: Schedule {
                        constant: dc,
                        amplitude: da * dc,
                        omega: dw,
                    },
                    stiffness: Schedule {
                        constant: kc,
                        amplitude: ka * kc,
                        omega: kw,
                    },
                    inertia_floor: 0.1,
                },
                plant: PlantSpec {
                    lambda: lc * 0.8,
                    mu: 0.05,
                    f_g: 1.0,
                    x0,
                    v0,
                    f_c: 0.0,
                    v_s: 1e-3,
                },
                force: ForceSpec {
                    kind: [ForceKind::None, ForceKind::Step, ForceKind::Random][fk as usize],
                    magnitude: fm,
                    time: ft,
                    bandwidth: fb,
                    seed,
                    components: 16,
                },
                tank: TankSpec {
                    t_max,
                    t_min: tmin,
                    t_0: tmin + t0_f * (t_max - tmin),
                },
                dt_max: None,
                dt_seed: 0,
                model: None,
                wall: None,
            };
            let kind = if quad {
                ControllerKind::Quadratic
            } else {
                ControllerKind::Exponential
            };
            Case { scenario, kind }
        },
    )
}

/// With PASSIVITY_REPORT set, one line per case (for the statistics in
/// docs/controller.md §6): steps, dt, undershoot as a fraction of T_min, margin.
fn report(what: &str, steps: usize, dt: f64, undershoot: f64, margin: f64) {
    if std::env::var_os("PASSIVITY_REPORT").is_some() {
        eprintln!(
            "case {what} steps {steps} dt {dt:e} undershoot {undershoot:e} margin {margin:e}"
        );
    }
}

fn check<const N: usize>(c: &Case) -> Result<(), TestCaseError> {
    let mut worst_margin = f64::INFINITY;
    let mut lowest_tank = f64::INFINITY;
    let r = sim::run::<N>(&c.scenario, "random", RunSpec::new(c.kind), |_, o| {
        worst_margin = worst_margin.min(o.passivity_margin());
        lowest_tank = lowest_tank.min(o.tank_energy().unwrap());
    })
    .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert!(!r.summary.diverged, "{:?}", r.summary.reason);
    prop_assert!(worst_margin >= -1e-9, "passivity margin {worst_margin}");
    prop_assert!(lowest_tank >= 0.0, "tank {lowest_tank}");
    let t_min = c.scenario.tank.t_min;
    report(
        "1dof",
        r.samples,
        c.scenario.dt,
        (t_min - lowest_tank) / t_min,
        worst_margin,
    );
    prop_assert!(
        lowest_tank >= t_min * (1.0 - UNDERSHOOT_BOUND),
        "T = {lowest_tank} J below T_min = {t_min} J by more than the bound"
    );
    prop_assert!(r.max_abs_force.is_finite());
    Ok(())
}

/// A random symmetric positive definite matrix with eigenvalues in about
/// `scale * [0.1, 1.1]`: `B B^T / N + 0.1 I` for B with entries in [-1, 1].
fn spd<const N: usize>(scale: f64, entries: &[f64]) -> Matrix<N> {
    let b = Matrix::<N>::from_fn(|i, j| entries[(i * N + j) % entries.len()]);
    (b * b.transpose() / N as f64 + Matrix::<N>::identity() * 0.1) * scale
}

/// A random symmetric matrix of spectral size about `scale`.
fn sym<const N: usize>(scale: f64, entries: &[f64]) -> Matrix<N> {
    let b = Matrix::<N>::from_fn(|i, j| entries[(i * N + j + 7) % entries.len()]);
    (b + b.transpose()) * (0.5 * scale)
}

#[derive(Debug, Clone)]
struct CoupledCase {
    entries: Vec<f64>,
    scales: (f64, f64, f64, f64),
    variation: (f64, f64, f64),
    omega: (f64, f64, f64, f64),
    force: (f64, f64, f64),
    tank: (f64, f64, f64),
    dt: f64,
    long: bool,
    quad: bool,
}

fn coupled_case() -> impl Strategy<Value = CoupledCase> {
    (
        prop::collection::vec(-1.0..1.0f64, 49..50),
        (1.0..20.0f64, 0.5..10.0f64, 0.0..50.0f64, 1.0..20.0f64),
        (0.0..1.5f64, 0.0..1.0f64, 0.0..2.0f64),
        (0.05..2.0f64, 0.05..3.0f64, 0.05..3.0f64, 0.05..1.0f64),
        (0.0..20.0f64, 0.0..5.0f64, 0.1..3.0f64),
        (0.01..1.0f64, 1.5..100.0f64, 0.0..1.0f64),
        (1e-4..0.05f64, prop::bool::weighted(0.125), any::<bool>()),
    )
        .prop_map(
            |(entries, scales, variation, omega, force, tank, (dt, long, quad))| CoupledCase {
                entries,
                scales,
                variation,
                omega,
                force,
                tank,
                dt,
                long,
                quad,
            },
        )
}

impl CoupledCase {
    fn build<const N: usize>(&self) -> Loop<N> {
        let e = &self.entries;
        let (ls, ds, ks, rs) = self.scales;
        let (lv, dv, kv) = self.variation;
        let (lw, dw, kw, w) = self.omega;
        let (fm, ft, fw) = self.force;
        let (t_min, t_max_f, t0_f) = self.tank;
        let t_max = t_min * t_max_f;
        let tank = TankParams {
            t_max,
            t_min,
            t_0: t_min + t0_f * (t_max - t_min),
        };
        let lambda_c = spd::<N>(ls, e);
        let d_c = spd::<N>(ds, &e[3..]);
        let k_c = spd::<N>(ks, &e[5..]);
        let robot = spd::<N>(rs, &e[11..]);
        let mu = spd::<N>(0.05, &e[13..]);
        let mut cfg = ControllerConfig::<N>::scalar(1.0, 1.0, 1.0, 1.0, 0.05, tank);
        cfg.lambda_c = lambda_c;
        cfg.d_c = d_c;
        cfg.k_c = k_c;
        cfg.robot.lambda = robot;
        cfg.robot.mu = mu;
        // time-varying parts: symmetric, of size up to 1.5x the constant part, so
        // that Lambda_d can lose definiteness along some directions
        let (l_var, d_var, k_var) = (
            sym::<N>(lv * ls, &e[17..]),
            sym::<N>(dv * ds, &e[19..]),
            sym::<N>(kv * ks.max(1.0), &e[23..]),
        );
        let steps = if self.long {
            (100.0 / self.dt.max(1e-3)).round() as usize
        } else {
            2000
        };
        let dt = if self.long {
            self.dt.max(1e-3)
        } else {
            self.dt
        };
        let dir = Vector::<N>::from_fn(|i, _| e[(29 + i) % e.len()]);
        Loop {
            cfg,
            plant: PlantParams {
                lambda: robot,
                mu,
                f_g: Vector::<N>::repeat(1.0),
            },
            lambda_d: Box::new(move |t| lambda_c + l_var * (lw * t).sin()),
            d_d: Box::new(move |t| d_c + d_var * (dw * t).sin()),
            k_d: Box::new(move |t| k_c + k_var * (kw * t).sin()),
            f_ext: Box::new(move |t| {
                if t > ft {
                    dir * (fm * (fw * t).cos())
                } else {
                    Vector::<N>::zeros()
                }
            }),
            amp: 1.0,
            w,
            dt,
            steps,
            x0: Vector::<N>::from_fn(|i, _| 0.1 * e[(37 + i) % e.len()]),
            v0: Vector::<N>::zeros(),
        }
    }
}

fn check_coupled<const N: usize>(c: &CoupledCase) -> Result<(), TestCaseError> {
    let lp = c.build::<N>();
    let kind = if c.quad {
        ControllerKind::Quadratic
    } else {
        ControllerKind::Exponential
    };
    let trace = lp.run(kind);
    prop_assert!(trace.error.is_none(), "{:?}", trace.error);
    prop_assert_eq!(
        trace.outputs.len(),
        lp.steps + 1,
        "bounded: |e| stayed below 1000 m"
    );
    let t_min = lp.cfg.tank.t_min;
    let lowest = trace
        .outputs
        .iter()
        .map(|o| o.tank_energy().unwrap())
        .fold(f64::INFINITY, f64::min);
    let worst = trace
        .outputs
        .iter()
        .map(|o| o.passivity_margin())
        .fold(f64::INFINITY, f64::min);
    report(
        &format!("{N}dof"),
        trace.outputs.len(),
        lp.dt,
        (t_min - lowest) / t_min,
        worst,
    );
    for o in &trace.outputs {
        prop_assert!(
            o.passivity_margin() >= -1e-9,
            "passivity margin {}",
            o.passivity_margin()
        );
        let t = o.tank_energy().unwrap();
        prop_assert!(t >= 0.0, "tank {t}");
        prop_assert!(
            t >= t_min * (1.0 - UNDERSHOOT_BOUND),
            "T = {t} J below T_min = {t_min} J by more than the bound"
        );
        prop_assert!(o.f_tau().iter().all(|f| f.is_finite()));
    }
    Ok(())
}

proptest! {
    // a fixed seed, so that CI runs the same cases every time; PROPTEST_RNG_SEED
    // and PROPTEST_CASES override it for a longer search
    #![proptest_config(ProptestConfig {
        cases: 64,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x7a4c),
        ..ProptestConfig::default()
    })]

    #[test]
    fn sampled_tanks_are_passive_1dof(c in case()) {
        check::<1>(&c)?;
    }

    #[test]
    fn coupled_tanks_are_passive_3dof(c in coupled_case()) {
        check_coupled::<3>(&c)?;
    }

    #[test]
    fn coupled_tanks_are_passive_7dof(c in coupled_case()) {
        check_coupled::<7>(&c)?;
    }
}
