//! The named studies of docs/results.md. The model-error cases of docs/controller.md
//! §13: the `step` preset with a plant that is not the controller's model,
//! friction, a wall and varying steps (`cargo run --release --example
//! model_error` prints their table). A new goal at runtime (§14, `--example
//! goal_change`). sim/tests/integration/published_results.rs checks both tables against
//! docs/results.md.

use crate::scenario::{ForceKind, ModelSpec, Preset, Scenario, Schedule, WallSpec};

/// One named case: a change to the `step` preset.
pub struct Case {
    pub name: &'static str,
    pub apply: fn(&mut Scenario),
}

impl Case {
    /// The `step` preset with this case applied.
    pub fn scenario(&self) -> Scenario {
        let mut s = Preset::Step.scenario();
        (self.apply)(&mut s);
        s
    }
}

/// The cases, in the order of docs/results.md.
pub fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "exact model, 1 ms",
            apply: |_| {},
        },
        Case {
            name: "plant Lambda 12 kg",
            apply: |s| set_plant(s, 12.0, None),
        },
        Case {
            name: "plant Lambda 8 kg",
            apply: |s| set_plant(s, 8.0, None),
        },
        Case {
            name: "plant Lambda 15 kg",
            apply: |s| set_plant(s, 15.0, None),
        },
        Case {
            name: "plant Lambda 13 kg (1.3x)",
            apply: |s| set_plant(s, 13.0, None),
        },
        Case {
            name: "plant Lambda 7 kg (0.7x)",
            apply: |s| set_plant(s, 7.0, None),
        },
        Case {
            name: "plant mu 3.0",
            apply: |s| set_plant(s, 10.0, Some(3.0)),
        },
        Case {
            name: "plant mu 1.0 (20x)",
            apply: |s| set_plant(s, 10.0, Some(1.0)),
        },
        Case {
            name: "plant mu 0.005 (0.1x)",
            apply: |s| set_plant(s, 10.0, Some(0.005)),
        },
        Case {
            name: "Coulomb 2 N",
            apply: |s| s.plant.f_c = 2.0,
        },
        Case {
            name: "wall x=5, K=1e2",
            apply: |s| wall(s, 1e2),
        },
        Case {
            name: "wall x=5, K=1e4",
            apply: |s| wall(s, 1e4),
        },
        Case {
            name: "exact, dt 20 ms",
            apply: |s| s.dt = 0.02,
        },
        Case {
            name: "wall 1e4, 20 ms",
            apply: |s| {
                wall(s, 1e4);
                s.dt = 0.02;
            },
        },
        Case {
            name: "wall 1e3, 20 ms",
            apply: |s| {
                wall(s, 1e3);
                s.dt = 0.02;
            },
        },
        Case {
            name: "13 kg, 20 ms",
            apply: |s| {
                set_plant(s, 13.0, None);
                s.dt = 0.02;
            },
        },
        Case {
            name: "7 kg, 20 ms",
            apply: |s| {
                set_plant(s, 7.0, None);
                s.dt = 0.02;
            },
        },
        Case {
            name: "2 N, 20 ms",
            apply: |s| {
                s.plant.f_c = 2.0;
                s.dt = 0.02;
            },
        },
        Case {
            name: "mu 1, 20 ms",
            apply: |s| {
                set_plant(s, 10.0, Some(1.0));
                s.dt = 0.02;
            },
        },
        Case {
            name: "exact, dt 0.1-20 ms",
            apply: |s| vary(s, 1),
        },
        Case {
            name: "exact, dt 1-20 ms",
            apply: |s| {
                vary(s, 2);
                s.dt = 0.001;
            },
        },
        Case {
            name: "all: 13 kg, mu 1, 2 N, wall 1e4, 20 ms",
            apply: |s| {
                set_plant(s, 13.0, Some(1.0));
                s.plant.f_c = 2.0;
                wall(s, 1e4);
                s.dt = 0.02;
            },
        },
        Case {
            name: "all: 7 kg, mu 1, 2 N, wall 1e4, 1-20 ms",
            apply: |s| {
                set_plant(s, 7.0, Some(1.0));
                s.plant.f_c = 2.0;
                wall(s, 1e4);
                vary(s, 3);
                s.dt = 0.001;
            },
        },
    ]
}

/// The plant's inertia (and damping) change; the controller's model stays the paper's.
fn set_plant(s: &mut Scenario, lambda: f64, mu: Option<f64>) {
    s.model = Some(ModelSpec {
        lambda: s.plant.lambda,
        mu: s.plant.mu,
    });
    s.plant.lambda = lambda;
    if let Some(mu) = mu {
        s.plant.mu = mu;
    }
}

fn wall(s: &mut Scenario, k: f64) {
    s.wall = Some(WallSpec { x: 5.0, k, d: 0.0 });
}

fn vary(s: &mut Scenario, seed: u64) {
    s.dt = 1e-4;
    s.dt_max = Some(0.02);
    s.dt_seed = seed;
}

/// A new goal at runtime (docs/controller.md §14), as issue 19 measured it:
/// the paper's constant impedance (no time-varying part) on the paper's
/// robot, `T_0` = 1 J, no external force; `x_d` held at 0 and changed to
/// `goal` at t = 1 s; 5 s.
pub fn goal_change(goal: f64) -> Scenario {
    let mut s = Preset::Free.scenario();
    s.t_end = 5.0;
    s.trajectory.amplitude = 0.0;
    s.trajectory.goal_offset = goal;
    s.trajectory.goal_time = 1.0;
    let constant = |s: Schedule| Schedule {
        amplitude: 0.0,
        ..s
    };
    s.impedance.lambda = constant(s.impedance.lambda);
    s.impedance.damping = constant(s.impedance.damping);
    s.impedance.stiffness = constant(s.impedance.stiffness);
    s.force.kind = ForceKind::None;
    s
}
