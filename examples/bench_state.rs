//! Profiling aid: the `step` bench's state (exponential tank), evaluated
//! repeatedly, e.g. `valgrind --tool=callgrind
//! target/release/examples/bench_state 200000 [N] [inputs|model] [KIND]
//! [returned|in-place|kept]`: N = 1 (the default), 3 or 7; `inputs`: the
//! sample carries the robot model, as `controller_step_model_inputs` in
//! `benches/step.rs` (`model`: it does not); KIND the controller,
//! `exponential` by default; `in-place`: the step is built in the loop's slot
//! (`evaluate_into`, as `controller_step_in_place`), not returned; `kept`: in
//! the controller's own slot and committed there (`evaluate_kept`,
//! `commit_kept`, as `controller_step_kept`).
use tank_impedance_core::{build_controller, Choice, ControllerKind, Plant, Vector};

/// How the loop takes the step.
#[derive(Clone, Copy, PartialEq)]
enum Path {
    Returned,
    InPlace,
    Kept,
}
use tank_impedance_sim::scenario::{ForceProfile, Preset};

fn run<const N: usize>(n: usize, model_inputs: bool, kind: ControllerKind, path: Path) {
    let sc = Preset::Step.scenario();
    let force = ForceProfile::new(&sc.force, N);
    let mut ctrl = build_controller(kind, &sc.controller_config::<N>()).unwrap();
    let mut plant = Plant::new(sc.plant_params::<N>(), Vector::zeros(), Vector::zeros()).unwrap();
    for k in 0..=10_000 {
        let s = sc.sample::<N>(k as f64 * sc.dt, plant.x, plant.v, &force);
        let step = ctrl.evaluate(&s, sc.dt).unwrap();
        plant.step(step.f_tau(), &s.f_ext, sc.dt);
        ctrl.commit(&step);
    }
    // the next sample: a step of dt from the state after 10 s
    let mut s = sc.sample::<N>(10_001.0 * sc.dt, plant.x, plant.v, &force);
    if model_inputs {
        s.robot = Some(sc.controller_config::<N>().robot);
    }
    let state = ctrl.state();
    let mut slot = None;
    for _ in 0..n {
        ctrl.set_state(state).unwrap();
        match path {
            Path::InPlace => {
                ctrl.evaluate_into(std::hint::black_box(&s), sc.dt, &mut slot)
                    .unwrap();
                let step = slot.as_ref().unwrap();
                ctrl.commit(step);
                std::hint::black_box(*step.f_tau());
            }
            Path::Returned => {
                let step = ctrl.evaluate(std::hint::black_box(&s), sc.dt).unwrap();
                ctrl.commit(&step);
                std::hint::black_box(*step.f_tau());
            }
            Path::Kept => {
                let f = *ctrl
                    .evaluate_kept(std::hint::black_box(&s), sc.dt)
                    .unwrap()
                    .f_tau();
                ctrl.commit_kept();
                std::hint::black_box(f);
            }
        }
    }
    let step = ctrl.evaluate(&s, sc.dt).unwrap();
    println!("{:?}\n{:?}", step, state);
}

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().map_or(1, |v| v.parse().unwrap());
    let dof: usize = args.next().map_or(1, |v| v.parse().unwrap());
    let inputs = args.next().as_deref() == Some("inputs");
    let kind = args.next().map_or(ControllerKind::Exponential, |k| {
        ControllerKind::from_name(&k).unwrap_or_else(|| panic!("no controller {k}"))
    });
    let path = match args.next().as_deref() {
        None | Some("returned") => Path::Returned,
        Some("in-place") => Path::InPlace,
        Some("kept") => Path::Kept,
        Some(other) => panic!("{other}: returned, in-place or kept"),
    };
    match dof {
        1 => run::<1>(n, inputs, kind, path),
        3 => run::<3>(n, inputs, kind, path),
        7 => run::<7>(n, inputs, kind, path),
        other => panic!("N = {other}: 1, 3 or 7"),
    }
}
