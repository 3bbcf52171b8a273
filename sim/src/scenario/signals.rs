//! The scenario as functions of time: the reference (one sinusoid, or one
//! per axis with [`Axes`]), the schedules of eq. (22) and the external force.

use super::{ForceKind, ForceSpec, Schedule, Trajectory};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;
use tank_impedance_core::elementary;
use tank_impedance_core::Vector;

impl Schedule {
    /// The value at t, eq. (22): the constant part plus [`Schedule::variable`].
    pub fn at(&self, t: f64) -> f64 {
        self.constant + self.variable(t)
    }

    /// The time-varying part at t (the primed matrices of eq. 22).
    pub fn variable(&self, t: f64) -> f64 {
        self.amplitude * elementary::sin(self.omega * t)
    }
}

impl Trajectory {
    /// `(x_d, v_d, a_d)` at t.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let (s, c) = elementary::sin_cos(self.omega * t);
        let (a, w) = (self.amplitude, self.omega);
        let x_d = if self.goal_offset != 0.0 && t >= self.goal_time {
            a * s + self.goal_offset
        } else {
            a * s
        };
        (x_d, a * w * c, -a * w * w * s)
    }
}

/// The reference axis by axis, for the arm experiments and the scenario
/// FMUs: axis `i` follows `offset_i + scale_i A sin(w_i t + phase_i)` with
/// `w_i = omega + i omega_step` (`i` from 0), plus `shift_i b(t)` where `b`
/// is a quintic blend from 0 to 1 over `[shift_time, shift_time +
/// shift_duration]` (zero velocity and acceleration at both ends: a smooth
/// move, no jump), plus the trajectory's `goal_offset` from `goal_time` on (a
/// jump). The default is [`Trajectory::at`] on every axis, bit for bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axes<const N: usize> {
    pub offset: [f64; N],
    pub scale: [f64; N],
    pub phase: [f64; N],
    pub omega_step: f64,
    pub shift: [f64; N],
    pub shift_time: f64,
    pub shift_duration: f64,
}

impl<const N: usize> Default for Axes<N> {
    fn default() -> Self {
        Self {
            offset: [0.0; N],
            scale: [1.0; N],
            phase: [0.0; N],
            omega_step: 0.0,
            shift: [0.0; N],
            shift_time: 0.0,
            shift_duration: 1.0,
        }
    }
}

impl<const N: usize> Axes<N> {
    /// `(b, b', b'')` of the quintic blend at `t`.
    fn blend(&self, t: f64) -> (f64, f64, f64) {
        quintic_blend(t, self.shift_time, self.shift_duration)
    }
}

/// `(b, b', b'')` of the quintic blend from 0 to 1 over `[start, start + d]`:
/// zero velocity and acceleration at both ends (a smooth move, no jump).
pub fn quintic_blend(t: f64, start: f64, d: f64) -> (f64, f64, f64) {
    if t < start {
        (0.0, 0.0, 0.0)
    } else if t >= start + d {
        (1.0, 0.0, 0.0)
    } else {
        let u = (t - start) / d;
        let u2 = u * u;
        (
            u2 * u * (10.0 - 15.0 * u + 6.0 * u2),
            30.0 * u2 * (1.0 - 2.0 * u + u2) / d,
            60.0 * u * (1.0 - 3.0 * u + 2.0 * u2) / (d * d),
        )
    }
}

impl Trajectory {
    /// `(x_d, v_d, a_d)` of every axis at t, shaped by `axes`. Each term
    /// `axes` adds is added only where it is not zero, so that the default
    /// gives [`Trajectory::at`]'s bits (a `+ 0.0` would turn a `-0.0` into
    /// `0.0`).
    pub fn axes_at<const N: usize>(
        &self,
        axes: &Axes<N>,
        t: f64,
    ) -> (Vector<N>, Vector<N>, Vector<N>) {
        let (mut x, mut v, mut a) = (
            Vector::<N>::zeros(),
            Vector::<N>::zeros(),
            Vector::<N>::zeros(),
        );
        let blend = axes.blend(t);
        for i in 0..N {
            let w = if axes.omega_step != 0.0 {
                self.omega + axes.omega_step * i as f64
            } else {
                self.omega
            };
            let amp = if axes.scale[i] != 1.0 {
                self.amplitude * axes.scale[i]
            } else {
                self.amplitude
            };
            let arg = if axes.phase[i] != 0.0 {
                w * t + axes.phase[i]
            } else {
                w * t
            };
            let (s, c) = elementary::sin_cos(arg);
            x[i] = if self.goal_offset != 0.0 && t >= self.goal_time {
                amp * s + self.goal_offset
            } else {
                amp * s
            };
            v[i] = amp * w * c;
            a[i] = -amp * w * w * s;
            if axes.offset[i] != 0.0 {
                x[i] += axes.offset[i];
            }
            if axes.shift[i] != 0.0 {
                x[i] += axes.shift[i] * blend.0;
                v[i] += axes.shift[i] * blend.1;
                a[i] += axes.shift[i] * blend.2;
            }
        }
        (x, v, a)
    }
}

/// The external force as a function of time, per axis.
///
/// The random force is a sum of `components` cosines per axis with frequencies
/// uniform in (0, bandwidth] Hz and uniform phases, scaled to the requested RMS
/// (spectral representation of band-limited noise). It is a pure function of
/// `t`, drawn from a seeded ChaCha8 stream: reproducible bit for bit, at any
/// step size, in any importer.
#[derive(Clone, Debug, PartialEq)]
pub enum ForceProfile {
    None,
    Step {
        magnitude: f64,
        time: f64,
    },
    Random {
        scale: f64,
        axes: Vec<Vec<(f64, f64)>>,
    },
}

impl ForceProfile {
    pub fn new(f: &ForceSpec, axes: usize) -> Self {
        match f.kind {
            ForceKind::None => ForceProfile::None,
            ForceKind::Step => ForceProfile::Step {
                magnitude: f.magnitude,
                time: f.time,
            },
            ForceKind::Random => {
                let mut rng = ChaCha8Rng::seed_from_u64(f.seed);
                // 53 random bits -> [0, 1)
                let mut unit = || (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
                let axes = (0..axes)
                    .map(|_| {
                        (0..f.components)
                            .map(|_| {
                                let freq = 2.0 * PI * f.bandwidth * (1.0 - unit());
                                let phase = 2.0 * PI * unit();
                                (freq, phase)
                            })
                            .collect()
                    })
                    .collect();
                ForceProfile::Random {
                    scale: f.magnitude * (2.0 / f.components as f64).sqrt(),
                    axes,
                }
            }
        }
    }

    pub fn at(&self, t: f64, axis: usize) -> f64 {
        match self {
            ForceProfile::None => 0.0,
            ForceProfile::Step { magnitude, time } => {
                if t >= *time {
                    *magnitude
                } else {
                    0.0
                }
            }
            ForceProfile::Random { scale, axes } => {
                scale
                    * axes[axis]
                        .iter()
                        .map(|(w, p)| elementary::cos(w * t + p))
                        .sum::<f64>()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Preset;

    #[test]
    fn default_axes_are_the_trajectory_on_every_axis_bit_for_bit() {
        let trajectories = [
            Preset::Step.scenario().trajectory,
            Trajectory {
                amplitude: -0.3,
                omega: -2.0,
                goal_offset: 0.25,
                goal_time: 1.0,
            },
        ];
        for tr in trajectories {
            for k in 0..3000 {
                let t = k as f64 * 1e-3;
                let (x, v, a) = tr.at(t);
                let (xs, vs, as_) = tr.axes_at(&Axes::<3>::default(), t);
                for i in 0..3 {
                    assert_eq!(xs[i].to_bits(), x.to_bits(), "x at {t}");
                    assert_eq!(vs[i].to_bits(), v.to_bits(), "v at {t}");
                    assert_eq!(as_[i].to_bits(), a.to_bits(), "a at {t}");
                }
            }
        }
    }

    #[test]
    fn the_shift_is_a_smooth_move_and_the_axes_their_own_sinusoids() {
        let tr = Trajectory {
            amplitude: 0.1,
            omega: 2.0,
            goal_offset: 0.0,
            goal_time: 0.0,
        };
        let axes = Axes::<2> {
            offset: [1.0, -1.0],
            scale: [1.0, 0.0],
            phase: [0.5, 0.0],
            omega_step: 0.5,
            shift: [0.0, -0.2],
            shift_time: 1.0,
            shift_duration: 0.5,
        };
        let at = |t: f64| tr.axes_at(&axes, t);
        // axis 0: 1 + 0.1 sin(2 t + 0.5); axis 1: -1 moved to -1.2
        let (x, v, _) = at(0.3);
        assert!((x[0] - (1.0 + 0.1 * (0.6f64 + 0.5).sin())).abs() < 1e-15);
        assert!((v[0] - 0.2 * (0.6f64 + 0.5).cos()).abs() < 1e-15);
        assert_eq!((x[1], v[1]), (-1.0, 0.0));
        let (x, v, a) = at(1.25);
        assert!((x[1] + 1.1).abs() < 1e-15, "half way at the middle");
        assert!(v[1] < 0.0 && a[1].abs() < 1e-12);
        // continuous at both ends: position, velocity and acceleration
        for end in [1.0, 1.5] {
            let (before, after) = (at(end - 1e-9), at(end));
            assert!((before.0[1] - after.0[1]).abs() < 1e-9);
            assert!((before.1[1] - after.1[1]).abs() < 1e-6);
            assert!((before.2[1] - after.2[1]).abs() < 1e-5);
        }
        assert_eq!(at(2.0).0[1], -1.2);
        let mut bad = axes;
        bad.shift_duration = 0.0;
        assert_eq!(
            bad.validate().unwrap_err().name,
            "trajectory.shift_duration"
        );
    }

    #[test]
    fn random_force_is_reproducible_and_has_the_requested_rms() {
        let f = Preset::Random.scenario().force;
        let a = ForceProfile::new(&f, 3);
        let b = ForceProfile::new(&f, 3);
        let n = 200_000;
        let mut sq = 0.0;
        for k in 0..n {
            let t = k as f64 * 0.001;
            assert_eq!(a.at(t, 2).to_bits(), b.at(t, 2).to_bits());
            sq += a.at(t, 0).powi(2);
        }
        let rms = (sq / n as f64).sqrt();
        assert!((rms - 5.0).abs() < 1.0, "rms {rms}");
        assert_ne!(a.at(1.0, 0), a.at(1.0, 1), "axes are independent");
        let other = ForceProfile::new(&ForceSpec { seed: 1, ..f }, 1);
        assert_ne!(a.at(1.0, 0), other.at(1.0, 0));
    }

    #[test]
    fn trajectory_derivatives_are_consistent() {
        let tr = Preset::Free.scenario().trajectory;
        let h = 1e-5;
        for t in [0.0, 3.0, 47.0] {
            let (x0, v0, a0) = tr.at(t);
            let (x1, v1, _) = tr.at(t + h);
            assert!(((x1 - x0) / h - v0).abs() < 1e-4);
            assert!(((v1 - v0) / h - a0).abs() < 1e-4);
        }
    }
}
