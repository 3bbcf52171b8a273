//! Our side of `benchmarks/pinocchio.py`: the Panda's rigid-body algorithms
//! and the arm's 1 ms step, each from `q` as Pinocchio's functions are (the
//! joint transforms computed inside the timed call), timed exactly as
//! `benchmarks/pinocchio/timing.cpp` times Pinocchio's: `rounds` batches of
//! `batch` calls, the median per call. Prints `name median_ns` lines.
//! `step_1ms` is the reference integrator's (10 RK4 sub-steps, as Pinocchio's
//! side does), `step_1ms_default` the arm's default ([`DEFAULT_SUBSTEP`]).
//! `--only NAME --calls K` runs one of them K times, untimed, for callgrind.
use clap::Parser;
use std::hint::black_box;
use std::time::Instant;
use tank_impedance_arm::{panda, JointVector};
use tank_impedance_sim::{ArmPlant, DEFAULT_SUBSTEP, REFERENCE_SUBSTEP};

#[derive(Parser)]
struct Args {
    #[arg(long, default_value_t = 31)]
    rounds: usize,
    #[arg(long, default_value_t = 2000)]
    batch: usize,
    /// Run only this one, `calls` times, and print nothing (for callgrind).
    #[arg(long)]
    only: Option<String>,
    #[arg(long, default_value_t = 10_000)]
    calls: usize,
}

/// A named call to time.
type Case<'a> = (&'static str, Box<dyn FnMut() + 'a>);

fn median_ns(rounds: usize, batch: usize, mut call: impl FnMut()) -> f64 {
    for _ in 0..batch {
        call();
    }
    let mut per_call: Vec<f64> = (0..rounds)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..batch {
                call();
            }
            start.elapsed().as_nanos() as f64 / batch as f64
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    per_call[per_call.len() / 2]
}

fn main() {
    let args = Args::parse();
    let chain = panda::panda(panda::GRAVITY.into()).expect("the committed URDF");
    // the state of timing.cpp and arm/benches/arm.rs
    let q = panda::ready() + JointVector::<7>::repeat(0.1);
    let dq = JointVector::<7>::from_fn(|i, _| 0.3 - 0.1 * i as f64);
    let tau = JointVector::<7>::repeat(1.0);
    let ddq = JointVector::<7>::from_fn(|i, _| 0.2 * i as f64 - 0.5);
    // the reference integrator (10 RK4 sub-steps per 1 ms, as timing.cpp
    // does), and the arm's default
    let mut plant = ArmPlant::new(chain.clone(), JointVector::zeros(), q, dq);
    plant.set_substep(REFERENCE_SUBSTEP).expect("in range");
    let mut fast = ArmPlant::new(chain.clone(), JointVector::zeros(), q, dq);
    fast.set_substep(DEFAULT_SUBSTEP).expect("in range");
    let start = plant.state;
    let mut cases: Vec<Case> = vec![
        (
            "kinematics",
            Box::new(|| {
                black_box(chain.kinematics(black_box(&q)));
            }),
        ),
        (
            "aba",
            Box::new(|| {
                let k = chain.joints(black_box(&q));
                black_box(chain.forward_dynamics(&k, black_box(&dq), black_box(&tau)));
            }),
        ),
        (
            "crba",
            Box::new(|| {
                black_box(chain.mass_matrix(&chain.joints(black_box(&q))));
            }),
        ),
        (
            "rnea",
            Box::new(|| {
                let k = chain.joints(black_box(&q));
                black_box(chain.inverse_dynamics(&k, black_box(&dq), black_box(&ddq), true));
            }),
        ),
        (
            "coriolis",
            Box::new(|| {
                black_box(chain.coriolis_matrix(&chain.joints(black_box(&q)), black_box(&dq)));
            }),
        ),
        (
            "gravity",
            Box::new(|| {
                black_box(chain.gravity_torque(&chain.joints(black_box(&q))));
            }),
        ),
        (
            "step_1ms",
            Box::new(move || {
                plant.state = start;
                plant.step(black_box(&tau), 1e-3).expect("1 ms");
                black_box(plant.state);
            }),
        ),
        (
            "step_1ms_default",
            Box::new(move || {
                fast.state = start;
                fast.step(black_box(&tau), 1e-3).expect("1 ms");
                black_box(fast.state);
            }),
        ),
    ];
    match &args.only {
        Some(name) => {
            let (_, call) = cases
                .iter_mut()
                .find(|(n, _)| n == name)
                .unwrap_or_else(|| panic!("no case {name}"));
            for _ in 0..args.calls {
                call();
            }
        }
        None => {
            for (name, call) in cases.iter_mut() {
                println!("{name} {:.1}", median_ns(args.rounds, args.batch, call));
            }
            let mut check = ArmPlant::new(chain.clone(), JointVector::zeros(), q, dq);
            check.set_substep(REFERENCE_SUBSTEP).expect("in range");
            check.step(&tau, 1e-3).expect("1 ms");
            println!("check_q1 {:.17}", check.state.q[0]);
            println!(
                "check_M00 {:.17}",
                chain.mass_matrix(&chain.joints(&q))[(0, 0)]
            );
        }
    }
}
