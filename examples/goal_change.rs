//! A new goal at runtime (docs/controller.md §14): the table of docs/results.md, and the
//! measurement behind the choice of re-basing over a tank-limited goal.
//!
//! `cargo run --release --example goal_change` prints:
//! 1. the table of docs/results.md ([`goal_change`]): the controller and the plant at
//!    their defaults (the paper's `Lambda_c`, `D_c`, `K_c`, a robot of 10 kg,
//!    `T_0` = 1 J), constant impedance, `x_d` held at 0 and changed to `A` at
//!    t = 1 s, read 4 s later;
//! 2. a prototype of the rejected alternative, a *tank-limited goal*: the
//!    effective goal moves toward `A` only by steps whose storage jump the
//!    tank can pay above `T_min`. It is not part of the library; it drives
//!    the shipped controller from outside and books each step of the goal
//!    against the tank.

use tank_impedance_core::{
    build_controller, Controller, ControllerConfig, ControllerKind, Matrix, Plant, PlantParams,
    Sample, TankParams, Vector,
};
use tank_impedance_sim::studies::goal_change;
use tank_impedance_sim::{self as sim, RunSpec};

const DT: f64 = 1e-3;
const K_C: f64 = 12.0;

fn config(d_c: f64, t_0: f64) -> ControllerConfig<1> {
    let tank = TankParams {
        t_max: 20.0,
        t_min: 0.1,
        t_0,
    };
    ControllerConfig::scalar(10.0, d_c, K_C, 10.0, 0.05, tank)
}

fn plant() -> Plant<1> {
    let params = PlantParams {
        lambda: Matrix::<1>::new(10.0),
        mu: Matrix::<1>::new(0.05),
        f_g: Vector::<1>::zeros(),
    };
    Plant::new(params, Vector::<1>::zeros(), Vector::<1>::zeros()).unwrap()
}

fn sample(cfg: &ControllerConfig<1>, t: f64, p: &Plant<1>, x_d: f64) -> Sample<1> {
    Sample {
        t,
        x: p.x,
        v: p.v,
        f_ext: Vector::<1>::zeros(),
        x_d: Vector::<1>::new(x_d),
        v_d: Vector::<1>::zeros(),
        a_d: Vector::<1>::zeros(),
        lambda_d: cfg.lambda_c,
        d_d: cfg.d_c,
        k_d: cfg.k_c,
        f_g: Vector::<1>::zeros(),
        robot: None,
    }
}

/// One step: evaluate, hold the force over `DT`, commit.
fn step(c: &mut dyn Controller<1>, p: &mut Plant<1>, s: &Sample<1>) -> (f64, f64) {
    let step = c.evaluate(s, DT).unwrap();
    let o = step;
    p.step(o.f_tau(), &s.f_ext, DT);
    c.commit(&step);
    (o.tank_energy().unwrap(), o.reference_energy())
}

fn readme_table() {
    println!("| new goal A | min T after the jump (J) | final T (J) | final x (m) | reference_energy (J) |");
    println!("|---|---|---|---|---|");
    for a in [0.2, 0.5, 1.0] {
        let mut x = 0.0;
        let spec = RunSpec::new(ControllerKind::Exponential);
        let r = sim::run::<1>(&goal_change(a), "goal", spec, |s, _| x = s.x[0]).unwrap();
        let f = |v: Option<f64>| format!("{:.2}", v.unwrap());
        println!(
            "| {a} m | {} | {} | {x:.3} (moving) | {:.2} |",
            f(r.summary.tank_energy_min),
            f(r.summary.tank_energy_final),
            r.summary.reference_energy
        );
    }
}

/// The prototype: returns when the robot was within 1 % of the goal with
/// the goal released in full (s after the jump), where the effective goal
/// got to in 200 s, and the lowest `T`.
fn tank_limited(a: f64, t_0: f64, d_c: f64) -> (Option<f64>, f64, f64) {
    let cfg = config(d_c, t_0);
    let mut c = build_controller(ControllerKind::Exponential, &cfg).unwrap();
    let mut p = plant();
    let (mut goal, mut tank, mut lowest, mut arrived) = (0.0f64, t_0, f64::INFINITY, None);
    for k in 0..=201_000 {
        let t = k as f64 * DT;
        if k >= 1000 {
            // the largest move of the goal whose storage jump the tank can
            // pay above T_min (1 % kept for the step's own rounding)
            let e = p.x[0] - goal;
            let cost = |d: f64| 0.5 * K_C * ((e - d).powi(2) - e * e);
            let available = 0.99 * (tank - cfg.tank.t_min);
            let want = a - goal;
            let (mut lo, mut hi) = (0.0, 1.0);
            if cost(want) <= available {
                lo = 1.0;
            } else {
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if cost(mid * want) <= available {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
            }
            goal += lo * want;
        }
        let s = sample(&cfg, t, &p, goal);
        let (rebased, reference) = step(&mut c, &mut p, &s);
        // the tank-limited goal charges each of its jumps to the tank
        tank = rebased - reference;
        lowest = lowest.min(tank);
        if arrived.is_none() && goal == a && (p.x[0] - a).abs() < 0.01 * a {
            arrived = Some(t - 1.0);
        }
    }
    (arrived, goal, lowest)
}

fn main() {
    readme_table();
    println!();
    println!("A tank-limited goal (prototype, rejected): 200 s after the jump");
    println!("| A (m) | T_0 (J) | D_c (N s/m) | within 1 % after (s) | goal reached in 200 s (m) | min T (J) |");
    println!("|---|---|---|---|---|---|");
    let critical = 2.0 * (K_C * 10.0).sqrt();
    for (a, t_0, d_c) in [
        (0.5, 0.1, critical),
        (0.5, 1.0, critical),
        (1.0, 1.0, critical),
        (10.0, 1.0, critical),
        (10.0, 10.0, critical),
        (0.5, 1.0, 1.0),
        (10.0, 1.0, 1.0),
    ] {
        let (arrived, goal, lowest) = tank_limited(a, t_0, d_c);
        let arrived = arrived.map_or("never".into(), |t| format!("{t:.1}"));
        println!("| {a} | {t_0} | {d_c:.1} | {arrived} | {goal:.2} | {lowest:.3} |");
    }
}
