//! What a run of the pose experiment measured, and the table docs/results.md
//! publishes of the four runs (the tank and the conventional controller, no
//! payload and an unknown 1 kg one).

use super::{PoseExperiment, PoseRow};
use serde::Serialize;
use tank_impedance_arm::panda;

/// A run's numbers.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct PoseSummary {
    /// The tank's smallest energy after the first 10 ms (`None` without a tank).
    pub tank_min: Option<f64>,
    pub margin_min: f64,
    /// The position error `|p - p_d|` (against the goal used), m, and the
    /// rotation's `|2 eps|`.
    pub position_rms: f64,
    pub position_max: f64,
    pub rotation_max: f64,
    /// The largest rate of a joint torque between samples, N m/s.
    pub torque_rate_max: f64,
    /// Whether a torque exceeded its bound (never, by construction).
    pub over_bound: bool,
    /// Samples where a bound or the rate clamped the torque.
    pub clamped: usize,
    /// The valve's total variation and its reversals of direction.
    pub valve_variation: f64,
    pub valve_reversals: usize,
    /// The books at the end: what the goal's jumps and the posture's moves put in, J.
    pub reference_energy: f64,
    pub posture_energy: f64,
    /// The largest lag of the posture's anchor behind the requested one, rad.
    pub posture_lag: f64,
    /// The table's largest force on the flange, N.
    pub contact_max: f64,
}

impl PoseSummary {
    pub fn of(rows: &[PoseRow], tank: bool) -> Self {
        let limits = panda::limits();
        let mut s = Self {
            tank_min: tank.then_some(f64::INFINITY),
            margin_min: f64::INFINITY,
            position_rms: 0.0,
            position_max: 0.0,
            rotation_max: 0.0,
            torque_rate_max: 0.0,
            over_bound: false,
            clamped: 0,
            valve_variation: 0.0,
            valve_reversals: 0,
            reference_energy: rows.last().map_or(0.0, |r| r.step.reference_energy),
            posture_energy: rows.last().map_or(0.0, |r| r.step.posture_energy),
            posture_lag: 0.0,
            contact_max: 0.0,
        };
        let mut last_change = 0.0f64;
        for (k, r) in rows.iter().enumerate() {
            if r.t >= 0.01 {
                s.tank_min = s.tank_min.map(|m| m.min(r.step.tank));
            }
            s.margin_min = s.margin_min.min(r.step.passivity_margin);
            let e = r.step.error.fixed_rows::<3>(0).norm();
            s.position_rms += e * e;
            s.position_max = s.position_max.max(e);
            s.rotation_max = s.rotation_max.max(r.step.error.fixed_rows::<3>(3).norm());
            s.over_bound |= (0..panda::DOF).any(|i| r.step.tau[i].abs() > limits[i].effort);
            s.clamped += usize::from(r.step.clamped);
            s.posture_lag = s.posture_lag.max((r.step.posture - r.posture).amax());
            s.contact_max = s.contact_max.max(r.contact.norm());
            if k > 0 {
                let p = &rows[k - 1];
                s.torque_rate_max = s
                    .torque_rate_max
                    .max((r.step.tau - p.step.tau).amax() / (r.t - p.t));
                let change = r.step.valve - p.step.valve;
                s.valve_variation += change.abs();
                if change.abs() > 1e-9 {
                    if change * last_change < 0.0 {
                        s.valve_reversals += 1;
                    }
                    last_change = change;
                }
            }
        }
        s.position_rms = (s.position_rms / rows.len().max(1) as f64).sqrt();
        s
    }
}

/// The published runs: (payload kg, controller name, the experiment, tank).
pub fn runs() -> Vec<(f64, &'static str, PoseExperiment, bool)> {
    [0.0, 1.0]
        .into_iter()
        .flat_map(|payload| {
            let ex = PoseExperiment {
                payload,
                ..Default::default()
            };
            [
                (payload, "conventional", ex, false),
                (payload, "tank", ex, true),
            ]
        })
        .collect()
}

/// The table docs/results.md publishes, from the runs' summaries in
/// [`runs`]' order.
pub fn table(summaries: &[(f64, &str, PoseSummary)]) -> String {
    let mut out = String::from(
        "| payload (unknown to the model) | controller | T min after 10 ms (J) | margin min (J) \
         | rms \\|e_p\\| (m) | max \\|e_p\\| (m) | max \\|2 eps\\| | torque rate max (N m/s) \
         | clamped steps | valve TV | valve reversals | posture energy (J) | table force max (N) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (payload, name, s) in summaries {
        out += &format!(
            "| {} | {name} | {} | {:.3e} | {:.4} | {:.4} | {:.4} | {:.0} | {} | {} | {} | {:.4} | {:.1} |\n",
            if *payload == 0.0 {
                "none".to_string()
            } else {
                format!("{payload} kg")
            },
            s.tank_min.map_or("-".into(), |t| format!("{t:.4}")),
            s.margin_min,
            s.position_rms,
            s.position_max,
            s.rotation_max,
            s.torque_rate_max,
            s.clamped,
            if s.tank_min.is_some() {
                format!("{:.2}", s.valve_variation)
            } else {
                "-".into()
            },
            if s.tank_min.is_some() {
                s.valve_reversals.to_string()
            } else {
                "-".into()
            },
            s.posture_energy,
            s.contact_max,
        );
    }
    out
}
