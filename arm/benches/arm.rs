//! The Panda's rigid-body quantities and one 1 ms plant step (10 RK4
//! sub-steps): `cargo bench -p tank-impedance-arm`.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tank_impedance_arm::{panda, ArmPlant, JointVector};

fn arm(c: &mut Criterion) {
    let chain = panda::panda(panda::GRAVITY.into()).unwrap();
    let q = panda::ready() + JointVector::<7>::repeat(0.1);
    let dq = JointVector::<7>::from_fn(|i, _| 0.3 - 0.1 * i as f64);
    let tau = JointVector::<7>::repeat(1.0);
    let k = chain.kinematics(&q);
    c.bench_function("panda kinematics", |b| {
        b.iter(|| chain.kinematics(black_box(&q)))
    });
    c.bench_function("panda M (CRBA)", |b| {
        b.iter(|| chain.mass_matrix(black_box(&k)))
    });
    c.bench_function("panda C", |b| {
        b.iter(|| chain.coriolis_matrix(black_box(&k), black_box(&dq)))
    });
    c.bench_function("panda g (RNEA)", |b| {
        b.iter(|| chain.gravity_torque(black_box(&k)))
    });
    c.bench_function("panda ABA", |b| {
        b.iter(|| chain.forward_dynamics(black_box(&k), black_box(&dq), black_box(&tau)))
    });
    let mut plant = ArmPlant::new(chain.clone(), JointVector::zeros(), q, dq);
    let start = plant.state;
    c.bench_function("panda plant step 1 ms", |b| {
        b.iter(|| {
            plant.state = start;
            plant.step(black_box(&tau), 1e-3).unwrap();
        })
    });
}

criterion_group!(benches, arm);
criterion_main!(benches);
