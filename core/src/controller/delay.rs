//! Forces that act late (docs/controller.md §16). With an actuation delay of
//! `d` samples the force computed at `t_k` is held over `[t_k+d, t_k+d+1)`:
//! the plant is then driven by the `d` forces committed before it, which the
//! controller knows. It keeps them ([`InFlight`]), predicts with its robot
//! model where they take the robot ([`Ahead`]), and plans its force for that
//! state; its books and its observer use the force that acted.

use crate::config::MAX_ACTUATION_DELAY;
use crate::reference::Reference;
#[cfg(test)]
use crate::robot::Inverted;
use crate::robot::RobotDynamics;
use crate::sample::Sample;
use crate::Vector;

/// The last forces committed, oldest first: with a delay of `d` the last `d`
/// of them drive the plant over the next `d` steps.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct InFlight<const N: usize> {
    forces: [Vector<N>; MAX_ACTUATION_DELAY],
    len: usize,
}

impl<const N: usize> InFlight<N> {
    pub fn empty() -> Self {
        Self {
            forces: [Vector::<N>::zeros(); MAX_ACTUATION_DELAY],
            len: 0,
        }
    }

    /// These forces and then `f`, the oldest dropped when full. Built entry
    /// by entry from `self`: a copy of `self` shifted in place read its
    /// entries back across the stores that had just written them, which the
    /// processor cannot forward (docs/performance.md, "Where the N = 1 step
    /// waits").
    pub fn pushed(&self, f: Vector<N>) -> Self {
        // when full, every force moves down a place
        let (from, len) = if self.len == MAX_ACTUATION_DELAY {
            (1, self.len)
        } else {
            (0, self.len + 1)
        };
        Self {
            forces: core::array::from_fn(|i| {
                if i == len - 1 {
                    f
                } else {
                    self.forces[(i + from).min(MAX_ACTUATION_DELAY - 1)]
                }
            }),
            len,
        }
    }

    /// The last `d` forces (fewer at the start of a run), oldest first: what
    /// drives the plant over the next steps with a delay of `d`.
    pub fn last(&self, d: usize) -> &[Vector<N>] {
        let d = d.min(self.len);
        &self.forces[self.len - d..self.len]
    }

    /// The force committed last.
    pub fn newest(f: &Self) -> Option<Vector<N>> {
        f.len.checked_sub(1).map(|i| f.forces[i])
    }
}

/// The robot and the reference where the forces in flight take them: the
/// sample at which the force computed now starts to act.
pub(crate) struct Ahead<const N: usize> {
    pub sample: Sample<N>,
    /// The robot's state one step ahead, under the force acting now.
    pub next: (Vector<N>, Vector<N>),
}

/// Predicts, with the model `robot` at `s`, the robot driven by `forces`
/// (each held for `h`, oldest first) from its measured state, and the
/// reference extrapolated with its jerk over the same time. The model's
/// acceleration `Lambda^{-1} (F - mu v - F_g + F_ext) + disturbance` (the
/// observer's estimate of the model error) drifts as the velocity changes,
/// `Lambda^{-1} mu x''`, as in the valve's own prediction; `F_ext`, `F_g`
/// and the desired impedance stay the sample's.
#[inline(always)]
pub(crate) fn ahead<const N: usize>(
    s: &Sample<N>,
    robot: &RobotDynamics<'_, N>,
    forces: &[Vector<N>],
    disturbance: &Vector<N>,
    jerk: &Vector<N>,
    h: f64,
) -> Ahead<N> {
    let (mut x, mut v) = (s.x, s.v);
    let mut next = (x, v);
    for (i, f) in forces.iter().enumerate() {
        // at the velocity reached so far (the sample is not copied: a
        // Sample<7> is 2.5 kB)
        let a = robot.acceleration_at(f, &v, s) + disturbance;
        let m = robot.drift(&a);
        x += v * h + a * (0.5 * h * h) - m * (h * h * h / 6.0);
        v += a * h - m * (0.5 * h * h);
        if i == 0 {
            next = (x, v);
        }
    }
    let tau = h * forces.len() as f64;
    let (x_d, v_d) = Reference::of(s).continued(jerk, tau);
    let sample = Sample {
        t: s.t + tau,
        x,
        v,
        x_d,
        v_d,
        a_d: s.a_d + jerk * tau,
        ..*s
    };
    Ahead { sample, next }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::RobotModel;
    use crate::{ControllerConfig, Matrix};

    #[test]
    fn the_last_forces_are_kept_oldest_first() {
        let mut f = InFlight::<1>::empty();
        assert_eq!(InFlight::newest(&f), None);
        assert!(f.last(2).is_empty());
        for i in 0..(MAX_ACTUATION_DELAY + 3) {
            f = f.pushed(Vector::<1>::new(i as f64));
        }
        let top = (MAX_ACTUATION_DELAY + 2) as f64;
        assert_eq!(InFlight::newest(&f), Some(Vector::<1>::new(top)));
        let last = f.last(3);
        assert_eq!(
            [last[0][0], last[1][0], last[2][0]],
            [top - 2.0, top - 1.0, top]
        );
        assert_eq!(f.last(100).len(), MAX_ACTUATION_DELAY);
    }

    /// `pushed` gives the whole array a copy shifted in place gave, the
    /// entries past `len` included (a state compares them).
    #[test]
    fn pushing_keeps_every_entry_as_a_shifted_copy_does() {
        let shifted = |f: &InFlight<2>, x: Vector<2>| {
            let mut next = *f;
            if next.len == MAX_ACTUATION_DELAY {
                next.forces.copy_within(1.., 0);
                next.len -= 1;
            }
            next.forces[next.len] = x;
            next.len += 1;
            next
        };
        for len in 0..=MAX_ACTUATION_DELAY {
            let f = InFlight {
                forces: core::array::from_fn(|i| Vector::<2>::new(i as f64, -(i as f64) - 0.5)),
                len,
            };
            let x = Vector::<2>::new(7.0, -7.0);
            assert_eq!(f.pushed(x), shifted(&f, x), "len {len}");
        }
    }

    #[test]
    fn a_free_mass_is_predicted_exactly() {
        // 2 kg, no damping, no gravity: 4 N for 2 steps of 0.1 s from 1 m/s
        let model = Inverted::new(RobotModel {
            lambda: Matrix::<1>::new(2.0),
            mu: Matrix::<1>::new(0.0),
        });
        let robot = RobotDynamics::inverted(&model, f64::INFINITY);
        let cfg = ControllerConfig::<1>::default();
        let mut s = Sample::new(0.0, &cfg, Vector::<1>::new(0.0), Vector::<1>::new(1.0));
        s.v_d = Vector::<1>::new(0.5);
        let f = [Vector::<1>::new(4.0); 2];
        let zero = Vector::<1>::zeros();
        let a = ahead(&s, &robot, &f, &zero, &zero, 0.1);
        // x = v t + a t^2 / 2 with a = 2 m/s^2, t = 0.2 s
        assert!((a.sample.x[0] - (0.2 + 0.04)).abs() < 1e-15);
        assert!((a.sample.v[0] - 1.4).abs() < 1e-15);
        assert!((a.next.0[0] - 0.11).abs() < 1e-15);
        assert!((a.sample.x_d[0] - 0.1).abs() < 1e-15);
        assert!((a.sample.t - 0.2).abs() < 1e-15);
    }
}
