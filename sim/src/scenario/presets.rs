//! The paper's section 5 experiments as scenarios.

use super::{
    default_components, default_inertia_floor, default_v_s, ForceKind, ForceSpec, ImpedanceSpec,
    PlantSpec, Scenario, Schedule, TankSpec, Trajectory,
};

/// The built-in presets of the paper's section 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// Free motion, `F_ext = 0` (Figs. 3-9).
    Free,
    /// A 5 N step at t = 20 s (Figs. 10-12).
    Step,
    /// Band-limited random force, 5 N RMS up to 1 Hz (Figs. 13-15).
    Random,
}

impl Preset {
    pub const ALL: [Preset; 3] = [Preset::Free, Preset::Step, Preset::Random];

    pub fn name(self) -> &'static str {
        match self {
            Preset::Free => "free",
            Preset::Step => "step",
            Preset::Random => "random",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    pub fn scenario(self) -> Scenario {
        let sched = |constant, amplitude, omega| Schedule {
            constant,
            amplitude,
            omega,
        };
        let kind = match self {
            Preset::Free => ForceKind::None,
            Preset::Step => ForceKind::Step,
            Preset::Random => ForceKind::Random,
        };
        Scenario {
            t_end: 100.0,
            dt: 0.001,
            trajectory: Trajectory {
                amplitude: 10.0,
                omega: 0.1,
                goal_offset: 0.0,
                goal_time: 0.0,
            },
            impedance: ImpedanceSpec {
                lambda: sched(10.0, 10.0, 0.1),
                damping: sched(1.0, 0.6, 1.0),
                stiffness: sched(12.0, 10.0, 1.0),
                inertia_floor: default_inertia_floor(),
            },
            plant: PlantSpec {
                lambda: 10.0,
                mu: 0.05,
                f_g: 0.0,
                x0: 0.0,
                v0: 0.0,
                f_c: 0.0,
                v_s: default_v_s(),
            },
            force: ForceSpec {
                kind,
                magnitude: if kind == ForceKind::None { 0.0 } else { 5.0 },
                time: if kind == ForceKind::Step { 20.0 } else { 0.0 },
                bandwidth: 1.0,
                seed: 0,
                components: default_components(),
            },
            tank: TankSpec {
                t_max: 20.0,
                t_min: 0.1,
                t_0: 1.0,
            },
            dt_max: None,
            dt_seed: 0,
            model: None,
            wall: None,
        }
    }
}
