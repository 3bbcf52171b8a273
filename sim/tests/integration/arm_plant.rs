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
/// work, and the books still balance to 1e-6 J over 3 s (4.4e-8 J at the
/// default sub-step, 6e-11 J at the reference's 0.1 ms).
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

/// The arm's integration error per sub-step (docs/panda.md, "The arm's
/// integrator"). Locally: from every sample of the 10 s joint experiment
/// (exponential tank, no payload and 1 kg) and the pose experiment (with its
/// table), the step the controller held, integrated by RK4 at each sub-step
/// against RK4 at 10 µs. In the closed loop of the conventional controller
/// (no valve, so a difference of rounding stays one): the 10 s joint
/// experiment's trajectory at the default sub-step against 10 µs.
#[test]
fn the_integration_error_per_sub_step() {
    use tank_impedance_core::ControllerKind;
    use tank_impedance_sim::panda::{run_joints, ArmRun, JointExperiment};
    use tank_impedance_sim::panda_pose::{PoseExperiment, Start};
    use tank_impedance_sim::{ArmState, DEFAULT_SUBSTEP, REFERENCE_SUBSTEP};

    /// The arm, and every sample's state and held torque, of one run, and
    /// whether the table pushed at the sample.
    struct Held {
        name: &'static str,
        plant: ArmPlant<7>,
        steps: Vec<(JointVector<7>, JointVector<7>, JointVector<7>)>,
        touching: Vec<bool>,
    }
    let model = arm();
    let at_rest = |payload: f64| {
        ArmPlant::new(
            model.with_tip_mass(payload),
            JointVector::zeros(),
            panda::ready(),
            JointVector::zeros(),
        )
    };
    let mut runs = Vec::new();
    for payload in [0.0, 1.0] {
        let ex = JointExperiment {
            payload,
            ..Default::default()
        };
        let mut steps = Vec::new();
        run_joints(&ex, ArmRun::new(ControllerKind::Exponential), |s, step| {
            steps.push((s.x, s.v, step.f_tau() + s.f_ext))
        })
        .unwrap();
        runs.push(Held {
            name: if payload > 0.0 {
                "joints, 1 kg"
            } else {
                "joints"
            },
            plant: at_rest(payload),
            touching: vec![false; steps.len()],
            steps,
        });
    }
    let ex = PoseExperiment::default();
    let start = Start::ready(&model);
    let rows = ex.run(true).unwrap();
    runs.push(Held {
        name: "pose, table",
        plant: at_rest(ex.payload).with_table(ex.table(&start.p0)),
        steps: rows.iter().map(|r| (r.q, r.dq, r.applied)).collect(),
        touching: rows.iter().map(|r| r.contact.norm() > 0.0).collect(),
    });

    // one held step of 1 ms from (q, q') at `substep`: the end state and
    // the books' residual over the step
    let one_step = |plant: &mut ArmPlant<7>,
                    (q, dq, tau): &(JointVector<7>, JointVector<7>, JointVector<7>),
                    substep: f64| {
        let state = ArmState {
            q: *q,
            dq: *dq,
            port_work: 0.0,
            dissipated: 0.0,
        };
        plant.state = state;
        let e0 = plant.energy();
        plant.restore(state, e0);
        plant.set_substep(substep).unwrap();
        plant.step(tau, 1e-3).unwrap();
        (plant.state, plant.energy_residual())
    };
    for held in &mut runs {
        // the largest and the summed error of one step's q, and the books'
        let (mut worst, mut sum, mut books) = ([0.0f64; 4], [0.0f64; 4], [0.0f64; 4]);
        let substeps = [REFERENCE_SUBSTEP, 2.5e-4, 5e-4, 1e-3];
        // every third sample, and every step that starts or ends in contact
        // (where the force's kink costs RK4 its order)
        let last = held.steps.len() - 1;
        for (k, step) in held.steps[..last].iter().enumerate() {
            let touching = held.touching[k] || held.touching[k + 1];
            if k % 3 != 0 && !touching {
                continue;
            }
            let (exact, _) = one_step(&mut held.plant, step, 1e-5);
            for (i, &substep) in substeps.iter().enumerate() {
                let (end, residual) = one_step(&mut held.plant, step, substep);
                let off = (end.q - exact.q).amax();
                worst[i] = worst[i].max(off);
                sum[i] += off;
                books[i] = books[i].max(residual.abs());
            }
        }
        for (i, &substep) in substeps.iter().enumerate() {
            eprintln!(
                "{}: one 1 ms step at RK4 {:.2} ms: q off RK4 at 10 µs by up to {:.1e} rad (summed {:.1e}), the books by {:.1e} J",
                held.name,
                substep * 1e3,
                worst[i],
                sum[i],
                books[i]
            );
            if substep <= DEFAULT_SUBSTEP {
                assert!(sum[i] < 1e-7, "{}: {substep}: {} rad", held.name, sum[i]);
                assert!(books[i] < 1e-10, "{}: {substep}: {} J", held.name, books[i]);
            }
        }
    }

    // the closed loop without a valve, with the payload the model lacks
    let payload = 1.0;
    let ex = JointExperiment {
        payload,
        ..Default::default()
    };
    let path = |substep: f64| {
        let mut qs = Vec::new();
        let run = ArmRun {
            substep,
            ..ArmRun::new(ControllerKind::Conventional)
        };
        run_joints(&ex, run, |s, _| qs.push(s.x)).unwrap();
        qs
    };
    let (reference, default) = (path(1e-5), path(DEFAULT_SUBSTEP));
    let off = reference
        .iter()
        .zip(&default)
        .map(|(a, b)| (a - b).amax())
        .fold(0.0, f64::max);
    eprintln!("joints, {payload} kg, conventional, closed loop: {off:.1e} rad off RK4 at 10 µs");
    assert!(off < 1e-6, "{off}");
}
