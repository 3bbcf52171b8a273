//! A pose run's rows as CSV (feature `files`): what the plots of
//! `examples/panda_pose_plots.py` and `scripts/chatter.py` read.

use super::PoseRow;
use std::io::Write;

/// Writes every row: `time`, the error `xi[1..6]` (`p - p_d`, `2 eps`), `T`,
/// `valve`, `recovery`, `passivity_margin`, `reference_energy`,
/// `posture_energy`, `tau[1..7]`, the table's force `F_table`, the
/// stiffness used `K_trans` and `K_rot` (its first diagonal entries), the
/// goal's height `goal_z` and `clamped`; at full round-trip precision.
pub fn write_rows<W: Write>(out: W, rows: &[PoseRow]) -> csv::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    let mut header: Vec<String> = vec!["time".into()];
    header.extend((1..=6).map(|i| format!("xi[{i}]")));
    header.extend(
        [
            "T",
            "valve",
            "recovery",
            "passivity_margin",
            "reference_energy",
            "posture_energy",
        ]
        .map(String::from),
    );
    header.extend((1..=7).map(|i| format!("tau[{i}]")));
    header.extend(["F_table", "K_trans", "K_rot", "goal_z", "clamped"].map(String::from));
    w.write_record(&header)?;
    for r in rows {
        let s = &r.step;
        let mut fields: Vec<f64> = vec![r.t];
        fields.extend(s.error.iter());
        fields.extend([
            s.tank,
            s.valve,
            s.recovery,
            s.passivity_margin,
            s.reference_energy,
            s.posture_energy,
        ]);
        fields.extend(s.tau.iter());
        fields.extend([
            r.contact.z,
            s.k_d()[(0, 0)],
            s.k_d()[(3, 3)],
            s.goal().position.z,
            f64::from(u8::from(s.clamped)),
        ]);
        w.write_record(fields.iter().map(|x| x.to_string()))?;
    }
    w.flush()?;
    Ok(())
}
