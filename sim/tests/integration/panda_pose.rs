//! The pose impedance on the Panda (docs/controller.md §19), natively: the
//! tank keeps the loop passive where the conventional controller generates
//! energy, the torques stay within the arm's bounds and rate, and the flange
//! follows its pose.

use tank_impedance_arm::panda;
use tank_impedance_sim::panda_pose::{PoseExperiment, PoseRow};

struct Summary {
    min_tank_after_10ms: f64,
    min_margin: f64,
    rms_position: f64,
    max_position: f64,
    max_rotation: f64,
    max_rate: f64,
    over_bound: bool,
    clamped: usize,
    valve_reversals: usize,
    reference_energy: f64,
    posture_energy: f64,
    /// The largest lag of the posture's anchor behind the requested one, rad.
    posture_lag: f64,
}

fn summary(rows: &[PoseRow], dt: f64) -> Summary {
    let limits = panda::limits();
    let mut s = Summary {
        min_tank_after_10ms: f64::INFINITY,
        min_margin: f64::INFINITY,
        rms_position: 0.0,
        max_position: 0.0,
        max_rotation: 0.0,
        max_rate: 0.0,
        over_bound: false,
        clamped: 0,
        valve_reversals: 0,
        reference_energy: rows.last().map_or(0.0, |r| r.step.reference_energy),
        posture_energy: rows.last().map_or(0.0, |r| r.step.posture_energy),
        posture_lag: 0.0,
    };
    let mut last_change = 0.0f64;
    for (k, r) in rows.iter().enumerate() {
        if r.t >= 0.01 {
            s.min_tank_after_10ms = s.min_tank_after_10ms.min(r.step.tank);
        }
        s.min_margin = s.min_margin.min(r.step.passivity_margin);
        let e = r.step.error.fixed_rows::<3>(0).norm();
        s.rms_position += e * e;
        s.max_position = s.max_position.max(e);
        s.max_rotation = s.max_rotation.max(r.step.error.fixed_rows::<3>(3).norm());
        s.over_bound |= (0..7).any(|i| r.step.tau[i].abs() > limits[i].effort);
        s.clamped += usize::from(r.step.clamped);
        s.posture_lag = s.posture_lag.max((r.step.posture - r.posture).amax());
        if k > 0 {
            let p = &rows[k - 1];
            s.max_rate = s.max_rate.max((r.step.tau - p.step.tau).amax() / dt);
            let change = r.step.valve - p.step.valve;
            if change.abs() > 1e-9 {
                if change * last_change < 0.0 {
                    s.valve_reversals += 1;
                }
                last_change = change;
            }
        }
    }
    s.rms_position = (s.rms_position / rows.len() as f64).sqrt();
    s
}

#[test]
fn the_tank_keeps_the_pose_loop_passive_where_the_conventional_one_is_not() {
    let limits = panda::limits();
    for payload in [0.0, 1.0] {
        let ex = PoseExperiment {
            payload,
            ..Default::default()
        };
        let conventional = summary(&ex.run(false).expect("no failure"), ex.dt);
        let rows = ex.run(true).expect("no failure");
        let tank = summary(&rows, ex.dt);
        for (name, s) in [("conventional", &conventional), ("tank", &tank)] {
            eprintln!(
                "payload {payload} kg, {name}: T min {:.4} J, margin min {:.3e} J, |e_p| rms {:.4} max {:.4} m, \
                 |2 eps| max {:.4}, torque rate max {:.0} N m/s, clamped {} steps, valve reversals {}, reference energy {:.4} J, posture energy {:.4} J, posture lag {:.2e} rad",
                s.min_tank_after_10ms, s.min_margin, s.rms_position, s.max_position, s.max_rotation,
                s.max_rate, s.clamped, s.valve_reversals, s.reference_energy, s.posture_energy, s.posture_lag
            );
        }
        // the stiffness rising under a push generates energy without a tank
        assert!(
            conventional.min_margin < -0.1,
            "{}",
            conventional.min_margin
        );
        let t_min = ex.tank.t_min;
        assert!(
            tank.min_tank_after_10ms >= 0.65 * t_min,
            "T {}",
            tank.min_tank_after_10ms
        );
        assert!(tank.min_margin >= -1e-9, "margin {}", tank.min_margin);
        assert!(
            tank.max_position < 0.15 && tank.max_rotation < 0.2,
            "diverged"
        );
        // the output within the Panda's bounds and rate
        assert!(!tank.over_bound && !conventional.over_bound);
        assert!(
            tank.max_rate <= panda::MAX_TORQUE_RATE * (1.0 + 1e-9),
            "{}",
            tank.max_rate
        );
        assert!(rows.iter().all(|r| r
            .step
            .tau
            .iter()
            .zip(&limits)
            .all(|(t, l)| t.abs() <= l.effort)));
    }
}

/// Moving the posture's stiffness moves the redundant joints, not the
/// flange: the null space is dynamically consistent. (Without torque clamps,
/// which couple the two; with the exact model, and `J' q'` estimated from
/// the Jacobian's change over a step, as from a real arm.)
#[test]
fn the_posture_moves_no_flange() {
    let run = |k_ns: f64| {
        PoseExperiment {
            posture_stiffness: k_ns,
            torque_limits: false,
            ..Default::default()
        }
        .run(true)
        .expect("no failure")
    };
    let (soft, stiff) = (run(10.0), run(40.0));
    let moved = soft
        .iter()
        .zip(&stiff)
        .map(|(a, b)| (a.step.error.fixed_rows::<3>(0) - b.step.error.fixed_rows::<3>(0)).norm())
        .fold(0.0, f64::max);
    let torques = soft
        .iter()
        .zip(&stiff)
        .map(|(a, b)| (a.step.tau - b.step.tau).amax())
        .fold(0.0, f64::max);
    eprintln!("posture stiffness 10 -> 40 N m/rad: the flange moved {moved:.2e} m, torques by up to {torques:.3} N m");
    assert!(torques > 0.1, "the posture did change the torques");
    // measured: 1.8e-5 m over 10 s (9.8e-6 m with the model's exact J' q'):
    // the torque is held over 1 ms while J and M change under it
    assert!(moved < 5e-5, "{moved}");
}
