//! Model error, friction, a wall and varying steps: the tank controllers
//! before (assuming an exact robot model, planning for the previous step) and after
//! (measuring and cancelling the model error, planning for `h_max`), and the
//! conventional controller. `cargo run --release --example model_error`
//! prints the table of docs/results.md; `-- --all` every preset and controller.

use tank_impedance_core::Choice;
use tank_impedance_core::ControllerKind;
use tank_impedance_sim::scenario::Preset;
use tank_impedance_sim::studies::cases;
use tank_impedance_sim::{run, RunResult, RunSpec};

fn main() {
    let all = std::env::args().any(|a| a == "--all");
    let presets: &[Preset] = if all { &Preset::ALL } else { &[Preset::Step] };
    let kinds: &[ControllerKind] = if all {
        &ControllerKind::ALL
    } else {
        &[ControllerKind::Conventional, ControllerKind::Exponential]
    };
    println!("| preset | case | controller | min T before (J) | min T after (J) | true min T after (J) | max abs(e) before (m) | max abs(e) after (m) | model_error_energy after (J) |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for &preset in presets {
        for case in cases() {
            let mut sc = case.scenario();
            if preset != Preset::Step {
                sc.force = preset.scenario().force;
            }
            for &kind in kinds {
                let after = run::<1>(&sc, preset.name(), RunSpec::new(kind), |_, _| {}).unwrap();
                // min T before is the books': T itself stops at 0 and the
                // debt shows in the margin (docs/controller.md §16)
                let mut books: Option<f64> = None;
                let before = run::<1>(
                    &sc,
                    preset.name(),
                    RunSpec::new(kind).assuming_exact_model(),
                    |_, o| {
                        if let Some(b) = o.tank_books() {
                            books = Some(books.map_or(b, |m| m.min(b)));
                        }
                    },
                )
                .unwrap();
                let f = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.4}"));
                let e = |r: &RunResult| {
                    if r.summary.diverged {
                        format!(
                            "diverged at {:.2} s",
                            r.summary.t_diverged.unwrap_or(f64::NAN)
                        )
                    } else {
                        format!("{:.3}", r.summary.max_abs_error)
                    }
                };
                println!(
                    "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                    preset.name(),
                    case.name,
                    kind.name(),
                    f(books),
                    f(after.summary.tank_energy_min),
                    f(after.summary.true_tank_min),
                    e(&before),
                    e(&after),
                    f(after.summary.model_error_energy),
                );
            }
        }
    }
}
