//! The pose impedance on the Panda (docs/controller.md §19), natively: the
//! tank keeps the loop passive where the conventional controller generates
//! energy, the torques stay within the arm's bounds and rate, and the flange
//! follows its pose.

use tank_impedance_arm::panda;
use tank_impedance_sim::panda_pose::{runs, table, PoseExperiment, PoseSummary};

/// The four published runs: the tank keeps the loop passive where the
/// conventional controller generates energy, within the Panda's bounds and
/// rate, and docs/results.md's table is what they measure, cell for cell.
#[test]
fn the_tank_keeps_the_pose_loop_passive_where_the_conventional_one_is_not() {
    let mut summaries = Vec::new();
    for (payload, name, ex, tank) in runs() {
        let rows = ex.run(tank).expect("no failure");
        let s = PoseSummary::of(&rows, tank);
        eprintln!("payload {payload} kg, {name}: {s:?}");
        // the output within the Panda's bounds (every sample: the summary's
        // over_bound) and rate
        assert!(!s.over_bound);
        assert!(
            s.torque_rate_max <= panda::MAX_TORQUE_RATE * (1.0 + 1e-9),
            "{}",
            s.torque_rate_max
        );
        assert!(s.position_max < 0.15 && s.rotation_max < 0.2, "diverged");
        assert!(s.contact_max > 5.0, "it pressed on the table");
        match s.tank_min {
            Some(t) => {
                assert!(t >= 0.65 * ex.tank.t_min, "T {t}");
                assert!(s.margin_min >= -1e-9, "margin {}", s.margin_min);
            }
            // the stiffness rising under a push and a press generates energy
            None => assert!(s.margin_min < -0.1, "{}", s.margin_min),
        }
        summaries.push((payload, name, s));
    }
    let published =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/results.md"))
            .expect("docs/results.md");
    let measured = table(&summaries);
    assert!(
        published.contains(&measured),
        "docs/results.md's pose table is not what the runs measure; they measure:\n{measured}"
    );
}

/// Moving the posture's stiffness moves the redundant joints, not the
/// flange: the null space is dynamically consistent. (Without torque clamps,
/// which couple the two; with the exact model, and `J' q'` estimated from
/// the Jacobian's change over a step, as from a real arm.) The projector is
/// exact at the sample, but the torque is held over 1 ms while `J`, `M` and
/// `C q'` change under it. The model-error observer (§13) sees that leak as
/// what it is, a difference between the predicted and the measured twist
/// rate, and cancels it in the next wrench.
#[test]
fn the_posture_moves_no_flange() {
    let moved = |gain: f64| {
        let run = |k_ns: f64| {
            PoseExperiment {
                posture_stiffness: k_ns,
                torque_limits: false,
                model_error_gain: gain,
                ..Default::default()
            }
            .run(true)
            .expect("no failure")
        };
        let (soft, stiff) = (run(10.0), run(40.0));
        let moved = soft
            .iter()
            .zip(&stiff)
            .map(|(a, b)| {
                (a.step.error.fixed_rows::<3>(0) - b.step.error.fixed_rows::<3>(0)).norm()
            })
            .fold(0.0, f64::max);
        let torques = soft
            .iter()
            .zip(&stiff)
            .map(|(a, b)| (a.step.tau - b.step.tau).amax())
            .fold(0.0, f64::max);
        eprintln!(
            "model_error_gain {gain}: posture stiffness 10 -> 40 N m/rad moved the flange {moved:.2e} m, the torques by up to {torques:.3} N m"
        );
        assert!(torques > 0.1, "the posture did change the torques");
        moved
    };
    // measured: 6.9e-8 m over 10 s with the observer at 0.5
    let observed = moved(0.5);
    assert!(observed < 1e-6, "{observed}");
    // measured: 2.35e-6 m without it (2.31e-6 m with the model's exact
    // J' q', 2.14e-6 m with the projector at a mid-step J; controller.md §19)
    let open = moved(0.0);
    assert!(open < 5e-6, "{open}");
    assert!(observed < open / 10.0, "{observed} vs {open}");
}

/// With the model-error observer (gain 0.5, §13) the loop keeps every
/// guarantee, with no payload and with an unknown 1 kg one, and the
/// observer brings back the tracking the unknown payload took.
#[test]
fn the_model_error_observer_keeps_the_books_and_brings_back_the_tracking() {
    for payload in [0.0, 1.0] {
        let run = |gain: f64, tank: bool| {
            let ex = PoseExperiment {
                payload,
                model_error_gain: gain,
                ..Default::default()
            };
            let rows = ex.run(tank).expect("no failure");
            let summary = PoseSummary::of(&rows, tank);
            // every sample's torque within the Panda's bounds
            assert!(!summary.over_bound);
            (summary, ex)
        };
        let (without, _) = run(0.0, true);
        let (with, ex) = run(0.5, true);
        let (conventional, _) = run(0.5, false);
        eprintln!("payload {payload} kg, gain 0.5: {with:?}\n  gain 0: {without:?}\n  conventional, gain 0.5: {conventional:?}");
        assert!(with.tank_min.unwrap() >= 0.65 * ex.tank.t_min);
        assert!(with.margin_min >= -1e-9, "{}", with.margin_min);
        assert!(with.torque_rate_max <= panda::MAX_TORQUE_RATE * (1.0 + 1e-9));
        assert!(with.position_max < 0.15 && with.rotation_max < 0.2);
        assert!(
            conventional.margin_min < -0.1,
            "{}",
            conventional.margin_min
        );
        if payload > 0.0 {
            // the payload's sag of the orientation, mostly taken back
            assert!(
                with.rotation_max < 0.5 * without.rotation_max,
                "{} vs {}",
                with.rotation_max,
                without.rotation_max
            );
        }
    }
}
