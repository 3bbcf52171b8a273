//! Profiling aid: the `step` bench's state (N = 1, exponential), evaluated
//! repeatedly, e.g. `valgrind --tool=callgrind target/release/examples/bench_state 200000`.
use tank_impedance_core::{build_controller, ControllerKind, Plant, Vector};
use tank_impedance_sim::scenario::{ForceProfile, Preset};

fn main() {
    let sc = Preset::Step.scenario();
    let force = ForceProfile::new(&sc.force, 1);
    let mut ctrl =
        build_controller(ControllerKind::Exponential, &sc.controller_config::<1>()).unwrap();
    let mut plant = Plant::new(sc.plant_params::<1>(), Vector::zeros(), Vector::zeros()).unwrap();
    for k in 0..=10_000 {
        let s = sc.sample::<1>(k as f64 * sc.dt, plant.x, plant.v, &force);
        let step = ctrl.evaluate(&s, sc.dt).unwrap();
        plant.step(step.f_tau(), &s.f_ext, sc.dt);
        ctrl.commit(&step);
    }
    // the next sample: a step of dt from the state after 10 s
    let s = sc.sample::<1>(10_001.0 * sc.dt, plant.x, plant.v, &force);
    let state = ctrl.state();
    let n: usize = std::env::args().nth(1).map_or(1, |v| v.parse().unwrap());
    for _ in 0..n {
        ctrl.set_state(state).unwrap();
        let step = ctrl.evaluate(std::hint::black_box(&s), sc.dt).unwrap();
        ctrl.commit(&step);
        std::hint::black_box(*step.f_tau());
    }
    let step = ctrl.evaluate(&s, sc.dt).unwrap();
    println!("{:?}\n{:?}", step, state);
}
