//! `tank-impedance arm`: what the Panda model computes, for checking it
//! against another rigid-body library (tests/python/test_panda_dynamics.py
//! compares it with Pinocchio).

use serde::{Deserialize, Serialize};
use std::io::{BufRead, Write};
use tank_impedance_arm::nalgebra;
use tank_impedance_arm::panda;
use tank_impedance_arm::JointVector;

#[derive(Deserialize)]
struct Query {
    q: [f64; panda::DOF],
    #[serde(default)]
    dq: [f64; panda::DOF],
    #[serde(default)]
    tau: [f64; panda::DOF],
}

/// Matrices as lists of rows.
#[derive(Serialize)]
struct Answer {
    /// Joint-space inertia M(q).
    m: Vec<Vec<f64>>,
    /// Coriolis matrix C(q, dq).
    c: Vec<Vec<f64>>,
    /// C(q, dq) dq by the RNEA.
    c_dq: Vec<f64>,
    /// Gravity torques g(q).
    g: Vec<f64>,
    /// The flange's (panda_link8) origin in the base frame, and its Jacobian
    /// there in the base's axes: linear rows, then angular.
    p: Vec<f64>,
    jacobian: Vec<Vec<f64>>,
    /// q'' under tau (ABA).
    ddq: Vec<f64>,
    /// (J M^-1 J^T)^-1 of the flange's translation.
    lambda_p: Vec<Vec<f64>>,
    /// The flange's orientation (w, x, y, z), `J' q'` (its twist rate at
    /// q'' = 0), the pose's `(J M^-1 J^T)^-1` (6 x 6) and the null-space
    /// projector `I - J^T J_bar^T`.
    quaternion: [f64; 4],
    jacobian_rate_dq: Vec<f64>,
    lambda: Vec<Vec<f64>>,
    null_space: Vec<Vec<f64>>,
    kinetic_energy: f64,
    potential_energy: f64,
}

fn rows<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// Answers every JSON line of stdin with one of stdout.
pub fn run() -> Result<(), String> {
    let arm = panda::panda(panda::GRAVITY.into()).map_err(|e| e.to_string())?;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    for line in std::io::stdin().lock().lines() {
        let line = line.map_err(|e| e.to_string())?;
        if line.trim().is_empty() {
            continue;
        }
        let query: Query = serde_json::from_str(&line).map_err(|e| format!("{e}: {line}"))?;
        let (q, dq, tau) = (
            JointVector::from(query.q),
            JointVector::from(query.dq),
            JointVector::from(query.tau),
        );
        let k = arm.kinematics(&q);
        let m = arm.mass_matrix(&k);
        let jac = arm.tip_jacobian(&k);
        let lin = jac.fixed_rows::<3>(0).into_owned();
        let m_inv = m
            .cholesky()
            .ok_or("M(q) is not positive definite")?
            .inverse();
        let lambda_p = (lin * m_inv * lin.transpose())
            .try_inverse()
            .ok_or("J M^-1 J^T is singular")?;
        let pose = arm
            .pose_space(&k, &dq)
            .ok_or("the flange's Jacobian is singular")?;
        let quaternion = pose.orientation.into_inner();
        let answer = Answer {
            m: rows(&m),
            c: rows(&arm.coriolis_matrix(&k, &dq)),
            c_dq: arm
                .inverse_dynamics(&k, &dq, &JointVector::zeros(), false)
                .iter()
                .copied()
                .collect(),
            g: arm.gravity_torque(&k).iter().copied().collect(),
            p: k.tip_origin.iter().copied().collect(),
            jacobian: rows(&jac),
            ddq: arm
                .forward_dynamics(&k, &dq, &tau)
                .iter()
                .copied()
                .collect(),
            lambda_p: rows(&lambda_p),
            quaternion: [quaternion.w, quaternion.i, quaternion.j, quaternion.k],
            jacobian_rate_dq: pose.jacobian_rate_dq.iter().copied().collect(),
            lambda: rows(&pose.lambda),
            null_space: rows(&pose.null_space),
            kinetic_energy: arm.kinetic_energy(&k, &dq),
            potential_energy: arm.potential_energy(&k),
        };
        serde_json::to_writer(&mut out, &answer).map_err(|e| e.to_string())?;
        writeln!(out).map_err(|e| e.to_string())?;
    }
    out.flush().map_err(|e| e.to_string())
}
