//! The Panda's rigid-body quantities: `cargo bench -p tank-impedance-arm`
//! (the arm as a plant: `cargo bench --bench step`, `panda plant step`).
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tank_impedance_arm::{panda, JointVector};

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
}

criterion_group!(benches, arm);
criterion_main!(benches);
