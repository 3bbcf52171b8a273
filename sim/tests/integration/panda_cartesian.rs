//! The Panda's task-space experiment in the native runner
//! (`tank-impedance simulate --scenario panda-cartesian`): the flange tracks
//! a circle, presses on a table while the stiffness varies, and reaches a
//! new goal given at runtime; with the model from the inputs the tank
//! controllers keep the loop passive and T >= 0.65 T_min after 10 ms, at
//! table stiffnesses 1e3-1e4 N/m; an unknown 1 kg payload with
//! model_error_gain 0.5 keeps T >= 0.

use tank_impedance_core::ControllerKind;
use tank_impedance_sim::panda::ArmRun;
use tank_impedance_sim::panda_cartesian::{run_cartesian, CartesianExperiment};
use tank_impedance_sim::RobotModelSource;
use tank_impedance_sim::Summary;

/// What a run showed beyond its summary.
struct Seen {
    summary: Summary,
    /// min T after the first 10 ms
    t_after: f64,
    /// largest sensed table force, N
    contact_max: f64,
    /// mean |e_z| while pressing (the reference is below the table)
    press_error: f64,
    /// |e| at the end (the new goal)
    final_error: f64,
}

fn run(ex: CartesianExperiment, kind: ControllerKind, gain: f64) -> Seen {
    let (mut t_after, mut contact_max, mut final_error) = (f64::INFINITY, 0.0f64, f64::NAN);
    let (mut press_sum, mut pressing) = (0.0, 0usize);
    let r = run_cartesian(
        &ex,
        ArmRun {
            model_error_gain: gain,
            ..ArmRun::new(kind)
        },
        |s, o| {
            if s.t >= 0.01 {
                t_after = t_after.min(o.tank_energy().unwrap_or(f64::INFINITY));
            }
            contact_max = contact_max.max(s.f_ext.z);
            if s.t >= ex.press_time + ex.press_duration + 0.5 && s.t < ex.goal_time {
                press_sum += o.e().z.abs();
                pressing += 1;
            }
            final_error = o.e().norm();
        },
    )
    .unwrap();
    Seen {
        summary: r.summary,
        t_after,
        contact_max,
        press_error: press_sum / pressing as f64,
        final_error,
    }
}

#[test]
fn the_flange_circles_presses_on_the_table_and_reaches_a_new_goal_passively() {
    let ex = CartesianExperiment::default();
    let t_min = ex.tank.t_min;
    for kind in [ControllerKind::Quadratic, ControllerKind::Exponential] {
        let s = run(ex, kind, 0.0);
        let m = &s.summary;
        assert!(!m.diverged, "{kind:?}: {:?}", m.reason);
        assert!(m.tank_energy_min.unwrap() >= 0.0);
        assert!(s.t_after >= 0.65 * t_min, "{kind:?}: {}", s.t_after);
        assert!(m.passivity_margin_min >= -1e-9, "{kind:?}");
        // the table holds the flange: the reference is 5 cm below it, the
        // table gives way by F / 5e3 N/m (measured 4.7 cm, peak 39 N)
        assert!(s.contact_max > 20.0, "{kind:?}: {}", s.contact_max);
        assert!(
            (0.035..0.05).contains(&s.press_error),
            "{kind:?}: {}",
            s.press_error
        );
        // the circle about the new centre is tracked within 1 mm at the end
        assert!(s.final_error < 1e-3, "{kind:?}: {}", s.final_error);
        assert_eq!(m.reference_jumps, 1, "the goal change is the one jump");
        // without the table, the model from the inputs leaves far less for
        // the tank to pay than a model frozen at the start pose (measured
        // 8.6e-4 J vs 0.23 J, exponential). With the table the sampled
        // contact force adds to it (3.2e-3 J at 5e3 N/m); docs/panda.md.
        let free = CartesianExperiment {
            table_stiffness: 0.0,
            ..ex
        };
        let exact = run(free, kind, 0.0);
        let frozen = run(
            CartesianExperiment {
                model: RobotModelSource::Parameters,
                ..free
            },
            kind,
            0.0,
        );
        assert!(!exact.summary.diverged && !frozen.summary.diverged);
        let (me_exact, me_frozen) = (
            exact.summary.model_error_energy.unwrap().abs(),
            frozen.summary.model_error_energy.unwrap().abs(),
        );
        assert!(me_frozen > 30.0 * me_exact, "{me_frozen} {me_exact}");
    }
}

#[test]
fn tables_of_1e3_to_1e4_n_per_m_keep_the_loop_passive() {
    for stiffness in [1e3, 1e4] {
        let ex = CartesianExperiment {
            table_stiffness: stiffness,
            ..Default::default()
        };
        let s = run(ex, ControllerKind::Exponential, 0.0);
        let m = &s.summary;
        assert!(!m.diverged, "{stiffness}: {:?}", m.reason);
        assert!(s.t_after >= 0.65 * ex.tank.t_min, "{stiffness}");
        assert!(m.passivity_margin_min >= -1e-9, "{stiffness}");
        assert!(s.contact_max > 10.0, "{stiffness}: {}", s.contact_max);
        assert!(s.final_error < 1e-3, "{stiffness}: {}", s.final_error);
    }
}

#[test]
fn an_unknown_payload_keeps_the_tank_non_negative() {
    let ex = CartesianExperiment {
        payload: 1.0,
        ..Default::default()
    };
    for kind in [ControllerKind::Quadratic, ControllerKind::Exponential] {
        let s = run(ex, kind, 0.5);
        assert!(!s.summary.diverged, "{kind:?}: {:?}", s.summary.reason);
        assert!(s.summary.tank_energy_min.unwrap() >= 0.0, "{kind:?}");
    }
}
