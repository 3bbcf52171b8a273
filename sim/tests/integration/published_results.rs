//! Every number docs/results.md publishes about the paper's scenarios, checked
//! at the precision it is printed with. The result tables and the paper
//! update's bullets are parsed from docs/results.md itself, so the page and
//! the code cannot drift apart: a change that moves a printed digit fails
//! here, and so does an edit of the page that the code does not reproduce.
//! The prose claims (the "Where the paper's claims hold" table) and the
//! numbers of docs/controller.md are asserted one by one below, each next to
//! the sentence it guards. Timings are printed-only (docs/results.md, "Which numbers
//! are guarded").

use fmu_harness::published::{self, like, table};
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};
use tank_impedance_core::Choice;
use tank_impedance_core::{ControllerKind, TankUpdate};
use tank_impedance_sim::scenario::{ForceKind, Preset};
use tank_impedance_sim::{self as sim, RunResult, RunSpec, DIVERGENCE_LIMIT};

#[track_caller]
fn assert_printed(what: &str, printed: &str, v: f64) {
    let want = printed.trim().replace('\u{2212}', "-");
    assert_eq!(
        like(printed, v),
        want,
        "{what}: computed {v:e}, published {printed}"
    );
}

#[track_caller]
fn assert_printed_opt(what: &str, printed: &str, v: Option<f64>) {
    match v {
        None => assert_eq!(
            printed.trim(),
            "-",
            "{what}: computed nothing, published {printed}"
        ),
        Some(v) => assert_printed(what, printed, v),
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
struct Key {
    preset: &'static str,
    kind: ControllerKind,
    paper: bool,
    t0_bits: u64,
}

/// One native run at dt = 1 ms, 100 s (cached: several tests read the same run).
fn run(preset: Preset, kind: ControllerKind, update: TankUpdate, t_0: Option<f64>) -> RunResult {
    static CACHE: OnceLock<Mutex<HashMap<Key, RunResult>>> = OnceLock::new();
    let mut sc = preset.scenario();
    if let Some(t0) = t_0 {
        sc.tank.t_0 = t0;
    }
    let key = Key {
        preset: preset.name(),
        kind,
        paper: update == TankUpdate::Paper,
        t0_bits: sc.tank.t_0.to_bits(),
    };
    let cache = CACHE.get_or_init(Default::default);
    if let Some(r) = cache.lock().unwrap().get(&key) {
        return r.clone();
    }
    let spec = RunSpec {
        update,
        ..RunSpec::new(kind)
    };
    let r = sim::run::<1>(&sc, preset.name(), spec, |_, _| {}).expect("valid preset");
    cache.lock().unwrap().insert(key, r.clone());
    r
}

fn kind(name: &str) -> ControllerKind {
    ControllerKind::ALL
        .into_iter()
        .find(|k| k.name() == name)
        .unwrap_or_else(|| panic!("no controller {name}"))
}

/// docs/results.md, "The paper's section 5, measured": the nine runs, every cell.
#[test]
fn the_nine_paper_runs_match_the_readme_table_digit_for_digit() {
    let rows = table("| scenario | controller | diverged at (s) |");
    assert_eq!(rows.len(), 9, "nine rows");
    for row in &rows {
        let [scenario, controller, diverged, rms, max, t_lo, t_hi, margin] = row.as_slice() else {
            panic!("row {row:?} has not 8 cells");
        };
        let what = |col: &str| format!("{scenario} {controller} {col}");
        let r = run(
            Preset::from_name(scenario).unwrap(),
            kind(controller),
            TankUpdate::Exact,
            None,
        );
        let s = &r.summary;
        assert_printed_opt(&what("diverged at"), diverged, s.t_diverged);
        assert_printed(&what("rms error"), rms, s.rms_error);
        assert_printed(&what("max error"), max, s.max_abs_error);
        assert_printed_opt(&what("T min"), t_lo, s.tank_energy_min);
        assert_printed_opt(&what("T max"), t_hi, s.tank_energy_max);
        assert_printed(&what("passivity margin"), margin, s.passivity_margin_min);
        if s.diverged {
            assert!(
                r.summary.reason.as_deref().unwrap().contains("exceeds"),
                "{:?}",
                r.summary.reason
            );
        } else {
            assert_eq!(r.samples, 100_001, "{scenario} {controller} ran to the end");
        }
    }
}

/// docs/results.md, the paper's own tank ODE on `step`: every cell, including the two
/// singular runs (when and why they end).
#[test]
fn the_paper_update_matches_the_readme_table() {
    let rows = table("| tank | T_0 (J) | result |");
    assert_eq!(rows.len(), 6);
    for row in &rows {
        let [tank, t0, result, rms, max, margin] = row.as_slice() else {
            panic!("row {row:?}")
        };
        let t_0: f64 = t0.parse().unwrap();
        let what = |col: &str| format!("paper update, {tank}, T_0 = {t0}: {col}");
        let r = run(Preset::Step, kind(tank), TankUpdate::Paper, Some(t_0));
        let s = &r.summary;
        if result == "runs" {
            assert!(!s.diverged, "{}: {:?}", what("runs"), r.summary.reason);
            assert_eq!(r.samples, 100_001);
            assert_printed(&what("rms"), rms, s.rms_error);
            assert_printed(&what("max"), max, s.max_abs_error);
            assert_printed(&what("margin"), margin, s.passivity_margin_min);
        } else {
            // "diverged at t = 0: `message`" or "diverged at t = 1 ms: `message`"
            let rest = result
                .strip_prefix("diverged at t = ")
                .unwrap_or_else(|| panic!("{}: {result}", what("result")));
            let (when, why) = rest.split_once(": ").unwrap();
            let t = match when.strip_suffix(" ms") {
                Some(ms) => ms.parse::<f64>().unwrap() * 1e-3,
                None => when.parse().unwrap(),
            };
            assert!(s.diverged, "{}", what("diverged"));
            assert_eq!(s.t_diverged, Some(t), "{}", what("time"));
            let quoted = why
                .split('`')
                .nth(1)
                .unwrap_or_else(|| panic!("{}: no quoted message", what("why")));
            let message = r.summary.reason.as_deref().unwrap();
            assert!(
                message.contains(quoted),
                "{}: the run says {message:?}, docs/results.md quotes {quoted:?}",
                what("why")
            );
            assert!([rms, max, margin].iter().all(|c| c.as_str() == "-"));
        }
    }
}

/// docs/results.md: "On the other presets with T_0 = 1 J, the paper update's passivity
/// margin is: - free: ... (quadratic) and ... (exponential); - random: ...".
#[test]
fn the_paper_update_margins_on_the_other_presets_match_the_readme() {
    let text = published::text();
    for preset in [Preset::Free, Preset::Random] {
        let prefix = format!("- {}: ", preset.name());
        let line = text
            .lines()
            .find(|l| l.starts_with(&prefix))
            .unwrap_or_else(|| panic!("no line {prefix:?} in docs/results.md"));
        let numbers: Vec<&str> = line
            .split_whitespace()
            .filter(|w| w.starts_with('\u{2212}') || w.starts_with('-') && w.len() > 1)
            .collect();
        assert_eq!(numbers.len(), 2, "{line}");
        for (printed, k) in numbers
            .iter()
            .zip([ControllerKind::Quadratic, ControllerKind::Exponential])
        {
            let r = run(preset, k, TankUpdate::Paper, None);
            assert!(!r.summary.diverged);
            assert_printed(
                &format!("paper update on {}, {}", preset.name(), k.name()),
                printed,
                r.summary.passivity_margin_min,
            );
        }
    }
}

/// docs/results.md, "Where the paper's claims hold and where they do not", row by row.
#[test]
fn the_claims_table_holds() {
    let tanks = [ControllerKind::Quadratic, ControllerKind::Exponential];
    // "In free motion it tracks exactly like the tank controllers (the same
    // 0.94 m maximum error up to t = 45 s; the valve never closes)."
    let sc = Preset::Free.scenario();
    for k in ControllerKind::ALL {
        let mut max_e: f64 = 0.0;
        let mut valve_min: f64 = 1.0;
        sim::run::<1>(&sc, "free", RunSpec::new(k), |s, o| {
            if s.t <= 45.0 {
                max_e = max_e.max(o.e().amax());
                valve_min = valve_min.min(o.valve());
            }
        })
        .unwrap();
        assert_printed(
            &format!("free {} max error up to 45 s", k.name()),
            "0.94",
            max_e,
        );
        assert_eq!(
            valve_min,
            1.0,
            "{}: the valve never closes before 45 s",
            k.name()
        );
    }
    // "It then diverges at t = 47.07 s on every preset, where Lambda_d reaches
    // zero (t = 15π = 47.12 s)."
    assert_printed("15π", "47.12", 15.0 * std::f64::consts::PI);
    for p in Preset::ALL {
        assert!(
            p.scenario()
                .impedance
                .lambda
                .at(15.0 * std::f64::consts::PI)
                .abs()
                < 1e-12
        );
        let r = run(p, ControllerKind::Conventional, TankUpdate::Exact, None);
        assert_printed(
            &format!("{} conventional divergence", p.name()),
            "47.07",
            r.summary.t_diverged.unwrap(),
        );
        assert!(r.summary.max_abs_error > DIVERGENCE_LIMIT);
    }
    // "All six tank runs stay bounded, with max error <= 2.7 m and the
    // passivity margin >= -3e-13 J, i.e. rounding."
    for p in Preset::ALL {
        for k in tanks {
            let s = run(p, k, TankUpdate::Exact, None).summary;
            assert!(
                !s.diverged && s.max_abs_error <= 2.7 && s.passivity_margin_min >= -3e-13,
                "{} {}: {s:?}",
                p.name(),
                k.name()
            );
        }
    }
    // "The paper's ODE, sampled at 1 ms, violates (34) on every preset: by
    // 0.7-1.4 J on `step` and by up to 19 J on `random`."
    let mut step_violation = Vec::new();
    for p in Preset::ALL {
        for k in tanks {
            for t0 in [1.0, 1e-6] {
                let r = run(p, k, TankUpdate::Paper, Some(t0));
                if r.summary.diverged {
                    continue;
                }
                assert!(
                    r.summary.passivity_margin_min < -1e-3,
                    "{} {} T_0 = {t0} violates (34)",
                    p.name(),
                    k.name()
                );
                if p == Preset::Step {
                    step_violation.push(-r.summary.passivity_margin_min);
                }
            }
        }
    }
    assert_eq!(
        step_violation.len(),
        3,
        "three paper runs on step that do not diverge"
    );
    let lo = step_violation.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = step_violation.iter().copied().fold(0.0, f64::max);
    assert_printed("step violation, least", "0.7", lo);
    assert_printed("step violation, most", "1.4", hi);
    let random_worst = tanks
        .map(|k| {
            -run(Preset::Random, k, TankUpdate::Paper, None)
                .summary
                .passivity_margin_min
        })
        .into_iter()
        .fold(0.0, f64::max);
    assert_printed("random violation, most", "19", random_worst);
    // "From T_0 = 1e-6 J the paper's update overflows in one step: x_t jumps to 986."
    let r = run(
        Preset::Step,
        ControllerKind::Exponential,
        TankUpdate::Paper,
        Some(1e-6),
    );
    assert_eq!(r.summary.t_diverged, Some(1e-3));
    assert!(
        r.summary.reason.as_deref().unwrap().contains("x_t = 986."),
        "{:?}",
        r.summary.reason
    );
    // "The old quadratic tank survives T_0 = 1e-6 J, though it creates energy
    // doing so. Integrating T instead of x_t has no singularity for either
    // tank; it runs from T_0 = 1e-6 J."
    let quad = run(
        Preset::Step,
        ControllerKind::Quadratic,
        TankUpdate::Paper,
        Some(1e-6),
    );
    assert!(!quad.summary.diverged && quad.summary.passivity_margin_min < 0.0);
    for k in tanks {
        let mut sc = Preset::Step.scenario();
        sc.tank.t_0 = 1e-6;
        sc.tank.t_min = 1e-7;
        let r = sim::run::<1>(&sc, "step", RunSpec::new(k), |_, _| {}).unwrap();
        assert!(
            !r.summary.diverged && r.summary.passivity_margin_min >= -3e-13,
            "{}: {:?}",
            k.name(),
            r.summary
        );
    }
    // "With the paper's update the quadratic tank is slightly better (rms 0.813
    // vs 0.824 m on `step`)."
    assert_printed(
        "paper quadratic rms",
        "0.813",
        run(
            Preset::Step,
            ControllerKind::Quadratic,
            TankUpdate::Paper,
            Some(1.0),
        )
        .summary
        .rms_error,
    );
    assert_printed(
        "paper exponential rms",
        "0.824",
        run(
            Preset::Step,
            ControllerKind::Exponential,
            TankUpdate::Paper,
            Some(1.0),
        )
        .summary
        .rms_error,
    );
}

/// docs/controller.md §4: the inertia floor "is active while sin(0.1 t) < -0.9,
/// i.e. for t in (42.6 s, 51.6 s)", on every preset and both tanks.
#[test]
fn the_inertia_floor_is_active_exactly_where_the_docs_say() {
    for p in Preset::ALL {
        for k in [ControllerKind::Quadratic, ControllerKind::Exponential] {
            let (mut first, mut last) = (None, None);
            sim::run::<1>(&p.scenario(), p.name(), RunSpec::new(k), |s, o| {
                if o.inertia_limited() {
                    first.get_or_insert(s.t);
                    last = Some(s.t);
                }
            })
            .unwrap();
            assert_printed("floor on", "42.6", first.unwrap());
            assert_printed("floor off", "51.6", last.unwrap());
        }
    }
}

/// docs/controller.md §6: "On the paper's runs at 1 ms the undershoot is at
/// most 1.1e-11 J"; and the results' `T min` column is T_min to its 4 decimals.
#[test]
fn the_undershoot_on_the_paper_runs_is_the_documented_one() {
    let mut worst: f64 = 0.0;
    for p in Preset::ALL {
        for k in [ControllerKind::Quadratic, ControllerKind::Exponential] {
            let r = run(p, k, TankUpdate::Exact, None);
            let under = p.scenario().tank.t_min - r.summary.tank_energy_min.unwrap();
            worst = worst.max(under);
        }
    }
    assert_printed("worst undershoot on the paper runs", "1.1e-11", worst);
}

/// docs/controller.md §8: "On the paper's slow trajectory (jerk 0.01 m/s^3)";
/// §12: the choices section 5 leaves open.
#[test]
fn the_presets_are_the_documented_choices() {
    for p in Preset::ALL {
        let sc = p.scenario();
        assert_printed(
            "jerk amplitude",
            "0.01",
            sc.trajectory.amplitude * sc.trajectory.omega.powi(3),
        );
        assert_eq!((sc.plant.x0, sc.plant.v0), (0.0, 0.0));
        assert_eq!(sc.trajectory.at(0.0).1, 1.0, "v_d(0) = 1 m/s");
        assert_eq!(
            (sc.tank.t_max, sc.tank.t_min, sc.tank.t_0),
            (20.0, 0.1, 1.0)
        );
        assert_eq!((sc.t_end, sc.dt), (100.0, 1e-3));
        assert_eq!(
            (sc.plant.lambda, sc.plant.mu),
            (10.0, 0.05),
            "the robot model equals the plant"
        );
        assert_eq!(sc.impedance.inertia_floor, 0.1);
        match p {
            Preset::Free => assert_eq!(sc.force.kind, ForceKind::None),
            Preset::Step => assert_eq!(
                (sc.force.kind, sc.force.magnitude, sc.force.time),
                (ForceKind::Step, 5.0, 20.0)
            ),
            Preset::Random => {
                assert_eq!(
                    (sc.force.kind, sc.force.magnitude, sc.force.bandwidth),
                    (ForceKind::Random, 5.0, 1.0)
                );
                assert_eq!(sc.force.components, 64);
            }
        }
    }
    assert_eq!(DIVERGENCE_LIMIT, 1000.0);
}

/// docs/controller.md §11: "−6.3 J at F_max = 8 N on the step preset, where
/// 35 N is needed"; "At F_max = 20 N (binding at more than 4 000 samples) the
/// tank holds T_min"; §5: a tank in debt reports x_t = ln(MIN_POSITIVE) = −708.4
/// (exponential) or 0 (quadratic).
#[test]
fn the_actuator_limit_numbers_are_the_documented_ones() {
    let unlimited = run(
        Preset::Step,
        ControllerKind::Exponential,
        TankUpdate::Exact,
        None,
    );
    let mut needed: f64 = 0.0;
    sim::run::<1>(
        &Preset::Step.scenario(),
        "step",
        RunSpec::new(ControllerKind::Exponential),
        |_, o| needed = needed.max(o.f_tau().amax()),
    )
    .unwrap();
    assert_printed("force needed", "35", needed);
    assert!(!unlimited.summary.diverged);

    let limited = |f_max: f64, k: ControllerKind| {
        let mut saturated = 0usize;
        let mut debt_x_t = Vec::new();
        let spec = RunSpec {
            f_max,
            ..RunSpec::new(k)
        };
        let mut books = f64::INFINITY;
        let r = sim::run::<1>(&Preset::Step.scenario(), "step", spec, |_, o| {
            saturated += (o.f_tau().amax() == f_max) as usize;
            let b = o.tank_books().unwrap();
            books = books.min(b);
            if b < 0.0 {
                debt_x_t.push(o.x_t().unwrap());
            }
        })
        .unwrap();
        (r, saturated, debt_x_t, books)
    };
    let (r, saturated, _, _) = limited(20.0, ControllerKind::Exponential);
    assert!(
        saturated > 4000,
        "F_max = 20 N binds at {saturated} samples"
    );
    assert!(r.summary.tank_energy_min.unwrap() >= 0.1 - 5e-12);
    for (k, x_t) in [
        (ControllerKind::Exponential, "-708.4"),
        (ControllerKind::Quadratic, "0.0"),
    ] {
        let (r, _, debt, books) = limited(8.0, k);
        // T stops at 0; the books and the margin carry the debt (§16)
        assert!(!r.summary.diverged && r.summary.tank_energy_min == Some(0.0));
        assert_printed(&format!("{} debt at F_max = 8 N", k.name()), "-6.3", books);
        assert!((r.summary.passivity_margin_min - books).abs() < 1e-9);
        assert!(!debt.is_empty());
        for v in debt {
            assert_printed("x_t in debt", x_t, v);
        }
    }
}

/// The model-error table of docs/results.md (docs/controller.md §13): every named case,
/// the controller as it was (`assuming_exact_model`) and as it is, digit for digit.
#[test]
fn the_model_error_table_matches_the_readme() {
    let rows = table("| case | min T before (J) |");
    let cases = tank_impedance_sim::studies::cases();
    assert_eq!(rows.len(), cases.len(), "one row per named case");
    for (row, case) in rows.iter().zip(&cases) {
        let [name, before_t, after_t, true_t, before_e, after_e, error_energy] = row.as_slice()
        else {
            panic!("row {row:?} has not 7 cells");
        };
        assert_eq!(name, case.name, "rows in the order of studies::cases");
        let s = case.scenario();
        let kind = ControllerKind::Exponential;
        let after = sim::run::<1>(&s, "step", RunSpec::new(kind), |_, _| {}).unwrap();
        // "min T before" is the books' (T itself stops at 0, §16)
        let mut books = f64::INFINITY;
        let before = sim::run::<1>(
            &s,
            "step",
            RunSpec::new(kind).assuming_exact_model(),
            |_, o| books = books.min(o.tank_books().unwrap()),
        )
        .unwrap();
        let what = |col: &str| format!("{name}: {col}");
        assert!(
            !before.summary.diverged && !after.summary.diverged,
            "{name}"
        );
        assert_printed_opt(&what("min T before"), before_t, Some(books));
        assert_printed_opt(&what("min T after"), after_t, after.summary.tank_energy_min);
        assert_printed_opt(&what("true min T"), true_t, after.summary.true_tank_min);
        assert_printed(
            &what("max e before"),
            before_e,
            before.summary.max_abs_error,
        );
        assert_printed(&what("max e after"), after_e, after.summary.max_abs_error);
        assert_printed_opt(
            &what("model error energy"),
            error_energy,
            after.summary.model_error_energy,
        );
        // the conventional controller diverges where docs/results.md says
        let conventional = sim::run::<1>(
            &s,
            "step",
            RunSpec::new(ControllerKind::Conventional),
            |_, _| {},
        )
        .unwrap();
        let t = conventional.summary.t_diverged.expect("diverges");
        assert!(
            (46.9..47.15).contains(&t),
            "{name}: conventional diverged at {t}"
        );
    }
}

/// The goal-change table of docs/results.md (docs/controller.md §14): every cell.
#[test]
fn the_goal_change_table_matches_the_readme() {
    let rows = table("| new goal A | min T after the jump (J) |");
    assert_eq!(rows.len(), 3);
    for row in &rows {
        let [goal, min_t, final_t, final_x, reference] = row.as_slice() else {
            panic!("row {row:?} has not 5 cells");
        };
        let a: f64 = goal.trim_end_matches(" m").parse().unwrap();
        let mut x = 0.0;
        let spec = RunSpec::new(ControllerKind::Exponential);
        let r = sim::run::<1>(
            &tank_impedance_sim::studies::goal_change(a),
            "goal",
            spec,
            |s, _| x = s.x[0],
        )
        .unwrap();
        let what = |col: &str| format!("A = {a} m: {col}");
        assert_printed_opt(&what("min T"), min_t, r.summary.tank_energy_min);
        assert_printed_opt(&what("final T"), final_t, r.summary.tank_energy_final);
        assert_printed(&what("final x"), final_x.trim_end_matches(" (moving)"), x);
        assert_printed(
            &what("reference energy"),
            reference,
            r.summary.reference_energy,
        );
        assert_eq!(r.summary.reference_jumps, 1, "{}", what("jumps"));
        assert_eq!(r.summary.tank_low_episodes, Some(0), "{}", what("warnings"));
    }
}
