//! The arm as a plant (RK4 over a held step, `tank_impedance_sim::ArmPlant`)
//! keeps its energy books: kinetic plus potential energy change by the
//! port's work less the friction's, with a payload and with the table.

use tank_impedance_arm::{panda, Chain, JointVector};
use tank_impedance_sim::{ArmPlant, Table};

fn arm() -> Chain<7> {
    panda::panda(panda::GRAVITY.into()).unwrap()
}

/// 10 s under gravity compensation plus torques that change every 1 ms,
/// with friction and a payload: kinetic plus potential energy change equals
/// the port's work less the friction's, to 1e-6 J.
#[test]
fn the_arm_books_balance_over_ten_seconds() {
    let model = arm();
    let chain = model.with_tip_mass(1.0);
    let friction = JointVector::<7>::repeat(0.5);
    let mut plant = ArmPlant::new(chain, friction, panda::ready(), JointVector::zeros());
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for k in 0..10_000 {
        let t = k as f64 * h;
        let kin = model.kinematics(&plant.state.q);
        let tau = model.gravity_torque(&kin)
            + JointVector::<7>::from_fn(|i, _| 3.0 * (t * (1.0 + i as f64)).sin());
        plant.step(&tau, h).unwrap();
        worst = worst.max(plant.energy_residual().abs());
    }
    println!(
        "residual {worst:.2e} J, work {:.3} J, dissipated {:.3} J",
        plant.state.port_work, plant.state.dissipated
    );
    assert!(plant.state.dissipated > 0.1 && plant.state.port_work.abs() > 0.1);
    assert!(worst < 1e-6, "{worst}");
}

/// The arm falls (no torques, friction 0.5) onto a 1e4 N/m table 2 cm under
/// its flange (measured: up to 742 N of contact): the table's work is port
/// work, and the books still balance to 1e-6 J over 3 s (6e-11 J).
#[test]
fn the_books_balance_with_the_table_in_every_stage() {
    let model = arm();
    let p_0 = model.kinematics(&panda::ready()).tip_origin;
    let table = Table {
        height: p_0.z - 0.02,
        stiffness: 1e4,
    };
    let mut plant = ArmPlant::new(
        model.clone(),
        JointVector::<7>::repeat(0.5),
        panda::ready(),
        JointVector::zeros(),
    )
    .with_table(table);
    let (mut worst, mut pushed): (f64, f64) = (0.0, 0.0);
    for _ in 0..3_000 {
        plant.step(&JointVector::zeros(), 1e-3).unwrap();
        worst = worst.max(plant.energy_residual().abs());
        pushed = pushed.max(plant.contact_force().z);
    }
    println!("residual {worst:.2e} J, largest contact {pushed:.1} N");
    assert!(pushed > 10.0, "the flange reached the table: {pushed} N");
    assert!(worst < 1e-6, "{worst}");
}
