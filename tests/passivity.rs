//! Passivity as a property: for random schedules, forces, tanks and step sizes
//! from 0.1 ms to 50 ms, the sampled closed loop keeps (34) to rounding and the
//! tank never goes negative.

use proptest::prelude::*;
use tank_impedance::control::ControllerKind;
use tank_impedance::scenario::{
    Force, ForceKind, Impedance, Plant, Scenario, Schedule, Tank, Trajectory,
};
use tank_impedance::sim::{self, RunSpec};

#[derive(Debug, Clone)]
struct Case {
    scenario: Scenario,
    kind: ControllerKind,
}

fn case() -> impl Strategy<Value = Case> {
    let timing = (1e-4..0.05f64, 1.0..8.0f64);
    // amplitudes as fractions of the constant part: Lambda up to 1.5 (crosses zero)
    let lambda = (1.0..20.0f64, 0.0..1.5f64, 0.05..2.0f64);
    let damping = (0.5..10.0f64, 0.0..1.0f64, 0.05..3.0f64);
    let stiffness = (0.0..1.0f64, 0.0..2.0f64, 0.05..3.0f64);
    let force = (0..3u8, 0.0..20.0f64, 0.0..5.0f64, 0.1..3.0f64, any::<u64>());
    let tank = (0.01..1.0f64, 1.5..100.0f64, 0.0..1.0f64, any::<bool>());
    let motion = (0.0..5.0f64, 0.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64);
    (timing, lambda, damping, stiffness, force, tank, motion).prop_map(
        |(
            (dt, t_end),
            (lc, la, lw),
            (dc, da, dw),
            (kf, ka, kw),
            (fk, fm, ft, fb, seed),
            (tmin, tmax_f, t0_f, quad),
            (amp, w, x0, v0),
        )| {
            let kc = kf * 50.0;
            let t_max = tmin * tmax_f;
            let scenario = Scenario {
                t_end: t_end.min(2000.0 * dt),
                dt,
                trajectory: Trajectory {
                    amplitude: amp,
                    omega: w,
                },
                impedance: Impedance {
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
                plant: Plant {
                    lambda: lc * 0.8,
                    mu: 0.05,
                    f_g: 1.0,
                    x0,
                    v0,
                },
                force: Force {
                    kind: [ForceKind::None, ForceKind::Step, ForceKind::Random][fk as usize],
                    magnitude: fm,
                    time: ft,
                    bandwidth: fb,
                    seed,
                    components: 16,
                },
                tank: Tank {
                    t_max,
                    t_min: tmin,
                    t_0: tmin + t0_f * (t_max - tmin),
                },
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

fn check<const N: usize>(c: &Case) -> Result<(), TestCaseError> {
    let mut worst_margin = f64::INFINITY;
    let mut lowest_tank = f64::INFINITY;
    let r = sim::run::<N>(&c.scenario, "random", RunSpec::new(c.kind), |_, o| {
        worst_margin = worst_margin.min(o.passivity_margin);
        lowest_tank = lowest_tank.min(o.tank_energy.unwrap());
    })
    .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert!(!r.summary.diverged, "{:?}", r.message);
    prop_assert!(worst_margin >= -1e-9, "passivity margin {worst_margin}");
    prop_assert!(lowest_tank >= 0.0, "tank {lowest_tank}");
    prop_assert!(r.max_abs_force.is_finite());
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
    fn sampled_tanks_are_passive_3dof(c in case()) {
        check::<3>(&c)?;
    }
}
