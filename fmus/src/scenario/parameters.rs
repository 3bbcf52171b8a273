//! The scenario FMU's parameters: one per scenario key (from sim's key
//! table), and the reference's per-axis shape.

use crate::adapter::param;
use crate::units::{units, Units};
use fmi_layer::{Table, Values, Var, VecVar};
use tank_impedance_sim::scenario::keys::{Key, Quantity};
use tank_impedance_sim::scenario::{Axes, Scenario};

/// The parameters of consecutive scenario keys.
#[derive(Clone, Copy, Debug)]
pub(crate) struct KeyVars {
    first: u32,
    keys: &'static [Key],
}

impl KeyVars {
    /// One parameter per key: its name, meaning, unit (of these axes),
    /// lower bound, and its value in `start` as the start value.
    pub fn declare(t: &mut Table, u: Units, start: &Scenario, keys: &'static [Key]) -> Self {
        let first = t.variables.len() as u32;
        for k in keys {
            let unit = match k.quantity {
                Quantity::Position => Some(u.position),
                Quantity::Force => Some(u.force),
                Quantity::Inertia => Some(u.inertia),
                Quantity::Damping => Some(u.damping),
                Quantity::Stiffness => Some(u.stiffness),
                q => q.unit(),
            };
            let spec = param(unit, (k.get)(start).unwrap_or(0.0), k.description);
            t.scalar(
                k.name,
                match k.range.min() {
                    Some(min) => spec.min(min),
                    None => spec,
                },
            );
        }
        Self { first, keys }
    }

    /// Sets every key in `s` to its parameter's value.
    pub fn read(&self, v: &Values, s: &mut Scenario) {
        for (i, k) in self.keys.iter().enumerate() {
            (k.set)(s, v.real(Var(self.first + i as u32)));
        }
    }
}

fmi_layer::variables! {
    /// The reference's per-axis shape ([`Axes`]): appended after every
    /// earlier variable, its defaults giving the earlier bits.
    pub(crate) struct AxesVars<const N: usize> in t {
        let u = units(N);
        let d = Axes::<N>::default();
        offset: VecVar<N> = t.vector_from("trajectory.offset", param(Some(u.position), 0.0,
            "Centre of axis i's sinusoid (a joint's pose, a circle's centre)"), |i| Some(d.offset[i]));
        scale: VecVar<N> = t.vector_from("trajectory.scale", param(None, 0.0,
            "Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid)"), |i| Some(d.scale[i]));
        phase: VecVar<N> = t.vector_from("trajectory.phase", param(Some("rad"), 0.0,
            "Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i)"), |i| Some(d.phase[i]));
        omega_step: Var = t.scalar("trajectory.omega_step", param(Some("rad/s"), d.omega_step,
            "Axis i (from 0) runs at omega_i = trajectory.omega + i trajectory.omega_step"));
        shift: VecVar<N> = t.vector_from("trajectory.shift", param(Some(u.position), 0.0,
            "A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump)"),
            |i| Some(d.shift[i]));
        shift_time: Var = t.scalar("trajectory.shift_time", param(Some("s"), d.shift_time,
            "When the move by trajectory.shift starts").min(0.0));
        shift_duration: Var = t.scalar("trajectory.shift_duration", param(Some("s"), d.shift_duration,
            "How long the move by trajectory.shift takes").min(1e-6));
    }
}

impl<const N: usize> AxesVars<N> {
    pub fn read(&self, v: &Values) -> Axes<N> {
        let array = |var: VecVar<N>| -> [f64; N] { v.vector(var).into() };
        Axes {
            offset: array(self.offset),
            scale: array(self.scale),
            phase: array(self.phase),
            omega_step: v.real(self.omega_step),
            shift: array(self.shift),
            shift_time: v.real(self.shift_time),
            shift_duration: v.real(self.shift_duration),
        }
    }
}
