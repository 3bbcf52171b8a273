//! The Panda's rigid-body quantities agree with each other: the ABA with the
//! RNEA and the CRBA, `g` with the potential energy, the Jacobian with the
//! flange's motion, `M' - 2C` skew-symmetric. (Against Pinocchio:
//! tests/python/test_panda_dynamics.py.)

use tank_impedance_arm::{nalgebra, panda, Chain, JointVector};

/// Deterministic pseudo-random states within the joint limits.
fn states(count: usize) -> Vec<(JointVector<7>, JointVector<7>, JointVector<7>)> {
    let limits = panda::limits();
    let mut s: u64 = 0x2026_1217;
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..count)
        .map(|_| {
            let q = JointVector::<7>::from_fn(|i, _| {
                let (lo, hi) = (limits[i].lower, limits[i].upper);
                lo + (hi - lo) * next()
            });
            let dq = JointVector::<7>::from_fn(|_, _| 4.0 * next() - 2.0);
            let tau = JointVector::<7>::from_fn(|_, _| 60.0 * next() - 30.0);
            (q, dq, tau)
        })
        .collect()
}

fn arm() -> Chain<7> {
    panda::panda(panda::GRAVITY.into()).unwrap()
}

#[test]
fn the_forward_dynamics_inverts_the_inverse_dynamics() {
    let arm = arm();
    for (q, dq, tau) in states(200) {
        let k = arm.kinematics(&q);
        let ddq = arm.forward_dynamics(&k, &dq, &tau);
        let back = arm.inverse_dynamics(&k, &dq, &ddq, true);
        assert!((back - tau).amax() < 1e-9 * tau.amax(), "{back} {tau}");
        // M q'' + C q' + g = tau
        let m = arm.mass_matrix(&k);
        let c = arm.coriolis_matrix(&k, &dq);
        let g = arm.gravity_torque(&k);
        let sum = m * ddq + c * dq + g;
        assert!((sum - tau).amax() < 1e-9 * tau.amax());
        assert_eq!(m, m.transpose());
        assert!(m.cholesky().is_some());
        assert!((0.5 * dq.dot(&(m * dq)) - arm.kinetic_energy(&k, &dq)).abs() < 1e-12);
    }
}

#[test]
fn m_dot_minus_2c_is_skew_symmetric() {
    let arm = arm();
    let eps = 1e-6;
    for (q, dq, _) in states(200) {
        let m = |q: JointVector<7>| arm.mass_matrix(&arm.kinematics(&q));
        let m_dot = (m(q + dq * eps) - m(q - dq * eps)) / (2.0 * eps);
        let n = m_dot - arm.coriolis_matrix(&arm.kinematics(&q), &dq) * 2.0;
        assert!(
            (n + n.transpose()).amax() < 1e-7,
            "{}",
            (n + n.transpose()).amax()
        );
    }
}

#[test]
fn gravity_is_the_gradient_of_the_potential_and_the_jacobian_moves_the_flange() {
    let arm = arm();
    let eps = 1e-6;
    for (q, dq, _) in states(50) {
        let k = arm.kinematics(&q);
        let g = arm.gravity_torque(&k);
        let jac = arm.tip_jacobian(&k);
        for i in 0..7 {
            let mut d = JointVector::<7>::zeros();
            d[i] = eps;
            let (kp, km) = (arm.kinematics(&(q + d)), arm.kinematics(&(q - d)));
            let grad = (arm.potential_energy(&kp) - arm.potential_energy(&km)) / (2.0 * eps);
            assert!((grad - g[i]).abs() < 1e-6, "{i}: {grad} {}", g[i]);
            let moved = (kp.tip_origin - km.tip_origin) / (2.0 * eps);
            assert!((moved - jac.fixed_view::<3, 1>(0, i)).amax() < 1e-8);
        }
        let v = jac * dq;
        assert!(v.amax() < 100.0);
    }
}

#[test]
fn a_payload_adds_its_mass_at_the_flange() {
    let arm = arm();
    let loaded = arm.with_tip_mass(1.0);
    assert!((loaded.mass() - arm.mass() - 1.0).abs() < 1e-12);
    let q = panda::ready();
    let (k, kl) = (arm.kinematics(&q), loaded.kinematics(&q));
    // the extra weight at the flange: J^T (0, 0, 9.81)
    let jac = arm.tip_jacobian(&k);
    let extra = jac.fixed_rows::<3>(0).transpose() * nalgebra::Vector3::new(0.0, 0.0, 9.81);
    let diff = loaded.gravity_torque(&kl) - arm.gravity_torque(&k);
    assert!((diff - extra).amax() < 1e-12, "{diff} {extra}");
}

/// Khatib's task-space model is exact for the tip: with `q' = J_bar x'`
/// and `tau = J^T F + N g`, `F = Lambda_p a + mu_p x' + F_g_p` accelerates
/// the tip at exactly `a`. And `J'` is the rate of `J`.
#[test]
fn the_operational_space_model_accelerates_the_flange_as_asked() {
    let arm = arm();
    let eps = 1e-6;
    for (q, dq, tau) in states(100) {
        let k = arm.kinematics(&q);
        let Some(os) = arm.operational_space(&k, &dq) else {
            continue;
        };
        // J' by central differences along q'
        let jac = |q: JointVector<7>| {
            arm.tip_jacobian(&arm.kinematics(&q))
                .fixed_rows::<3>(0)
                .into_owned()
        };
        let fd = (jac(q + dq * eps) - jac(q - dq * eps)) / (2.0 * eps);
        assert!((fd - arm.tip_jacobian_rate(&k, &dq).fixed_rows::<3>(0)).amax() < 1e-6);
        let m = arm.mass_matrix(&k);
        let lam_check =
            os.lambda * os.jacobian * m.cholesky().unwrap().inverse() * os.jacobian.transpose();
        assert!((lam_check - nalgebra::Matrix3::identity()).amax() < 1e-9);
        // a task-space velocity, and a wanted acceleration
        let x_dot = os.jacobian * dq;
        let q_dot = os.j_bar * x_dot;
        // mu_p for that velocity
        let os = arm.operational_space(&k, &q_dot).unwrap();
        let a = nalgebra::Vector3::new(tau[0], tau[1], tau[2]) * 0.1;
        let f = os.lambda * a + os.mu * x_dot + os.gravity;
        let torque = os.jacobian.transpose() * f + os.null_space * arm.gravity_torque(&k);
        let ddq = arm.forward_dynamics(&k, &q_dot, &torque);
        let x_dd = os.jacobian * ddq + arm.tip_jacobian_rate(&k, &q_dot).fixed_rows::<3>(0) * q_dot;
        assert!((x_dd - a).amax() < 1e-7 * (1.0 + a.amax()), "{x_dd} {a}");
        assert!((os.mu * x_dot - os.bias).amax() < 1e-9 * (1.0 + os.bias.amax()));
        // with null-space motion (the state's own q'), mu_p x' is not the
        // velocity force, but the bias is: F = Lambda_p a + bias + F_g_p
        let os = arm.operational_space(&k, &dq).unwrap();
        let f = os.lambda * a + os.bias + os.gravity;
        let torque = os.jacobian.transpose() * f + os.null_space * arm.gravity_torque(&k);
        let ddq = arm.forward_dynamics(&k, &dq, &torque);
        let x_dd = os.jacobian * ddq + arm.tip_jacobian_rate(&k, &dq).fixed_rows::<3>(0) * dq;
        assert!((x_dd - a).amax() < 1e-7 * (1.0 + a.amax()), "{x_dd} {a}");
    }
}

/// The pose space: `J'` is the rate of the whole 6 x N `J`; `Lambda` inverts
/// `J M^-1 J^T`; a wrench `F = Lambda a + bias + F_g` (with gravity
/// compensated in the null space) accelerates the flange's twist at exactly
/// `a`; and torques through the null-space projector move no flange.
#[test]
fn the_pose_space_accelerates_the_flange_s_twist_as_asked() {
    let arm = arm();
    let eps = 1e-6;
    let mut tested = 0;
    for (q, dq, tau) in states(100) {
        let k = arm.kinematics(&q);
        let Some(ps) = arm.pose_space(&k, &dq) else {
            continue;
        };
        tested += 1;
        let jac = |q: JointVector<7>| arm.tip_jacobian(&arm.kinematics(&q));
        let fd = (jac(q + dq * eps) - jac(q - dq * eps)) / (2.0 * eps);
        assert!((fd * dq - ps.jacobian_rate_dq).amax() < 1e-6);
        let m = arm.mass_matrix(&k);
        let m_inv = m.cholesky().unwrap().inverse();
        let check = ps.lambda * ps.jacobian * m_inv * ps.jacobian.transpose();
        assert!((check - nalgebra::Matrix6::identity()).amax() < 1e-8);
        let a = nalgebra::Vector6::from_fn(|i, _| tau[i] * 0.1);
        let f = ps.lambda * a + ps.bias + ps.gravity;
        let torque = ps.jacobian.transpose() * f + ps.null_space * arm.gravity_torque(&k);
        let ddq = arm.forward_dynamics(&k, &dq, &torque);
        let x_dd = ps.jacobian * ddq + ps.jacobian_rate_dq;
        assert!((x_dd - a).amax() < 1e-6 * (1.0 + a.amax()), "{x_dd} {a}");
        // a null-space torque changes no flange acceleration
        let extra = ps.null_space * tau;
        let moved = arm.forward_dynamics(&k, &dq, &(torque + extra));
        let x_dd2 = ps.jacobian * moved + ps.jacobian_rate_dq;
        assert!((x_dd2 - x_dd).amax() < 1e-8 * (1.0 + tau.amax()));
        // the orientation is the tip's rotation
        let r = ps.orientation.to_rotation_matrix().into_inner();
        assert!((r - k.tip_rotation).amax() < 1e-14);
    }
    assert!(tested > 90, "{tested} regular configurations");
}
