//! A real arm's limits, as a controller keeps them (docs/controller.md §18):
//! a repulsive spring near each joint's position limits whose potential is
//! known in closed form, so that a tank can book it like any other spring,
//! and the clamp of a commanded torque to its bounds and its rate of change.
//! A tank books what its robot actually did, so a clamped torque is booked
//! as the torque that was applied.

use crate::Vector;

/// A one-sided spring on each joint within `margin` of a position limit:
/// `V(q) = sum_i k/2 d_i^2`, `d_i` how far `q_i` is inside the margin
/// (`lower_i + margin - q_i` or `q_i - upper_i + margin`, 0 elsewhere). `V`
/// and its gradient are continuous; the spring is 0 in the free range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimitSpring<const N: usize> {
    pub lower: Vector<N>,
    pub upper: Vector<N>,
    /// How far from a limit the spring starts, rad.
    pub margin: f64,
    /// N m/rad.
    pub stiffness: f64,
}

impl<const N: usize> JointLimitSpring<N> {
    /// How far each joint is inside its margin: `> 0` near the upper
    /// limit, `< 0` near the lower, 0 in the free range.
    fn penetration(&self, q: &Vector<N>) -> Vector<N> {
        Vector::<N>::from_fn(|i, _| {
            let below = self.lower[i] + self.margin - q[i];
            let above = q[i] - (self.upper[i] - self.margin);
            if below > 0.0 {
                -below
            } else if above > 0.0 {
                above
            } else {
                0.0
            }
        })
    }

    /// `V(q)`, J.
    pub fn potential(&self, q: &Vector<N>) -> f64 {
        0.5 * self.stiffness * self.penetration(q).norm_squared()
    }

    /// `dV/dq`; the spring's torque on the joints is its negative.
    pub fn gradient(&self, q: &Vector<N>) -> Vector<N> {
        self.penetration(q) * self.stiffness
    }
}

/// Bounds on a commanded joint torque and on its rate of change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorqueLimits<const N: usize> {
    /// `|tau_i| <= max_i`, N m.
    pub max: Vector<N>,
    /// `|tau_i(k) - tau_i(k-1)| <= rate h`, N m/s.
    pub rate: f64,
}

impl<const N: usize> TorqueLimits<N> {
    /// `commanded` within `rate h` of the torque applied over the previous
    /// step (`None`: the first), then within the bounds, which win where
    /// the two disagree.
    pub fn clamp(&self, previous: Option<&Vector<N>>, commanded: &Vector<N>, h: f64) -> Vector<N> {
        Vector::<N>::from_fn(|i, _| {
            let mut tau = commanded[i];
            if let Some(p) = previous {
                let step = self.rate * h;
                tau = tau.clamp(p[i] - step, p[i] + step);
            }
            tau.clamp(-self.max[i], self.max[i])
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spring() -> JointLimitSpring<3> {
        JointLimitSpring {
            lower: Vector::<3>::new(-1.0, -2.0, 0.0),
            upper: Vector::<3>::new(1.0, 2.0, 3.0),
            margin: 0.2,
            stiffness: 50.0,
        }
    }

    #[test]
    fn the_limit_spring_is_zero_inside_and_its_gradient_is_its_rate() {
        let s = spring();
        assert_eq!(s.potential(&Vector::<3>::new(0.0, 0.5, 1.5)), 0.0);
        assert_eq!(
            s.gradient(&Vector::<3>::new(0.79, -1.79, 2.79)),
            Vector::<3>::zeros()
        );
        for q in [
            Vector::<3>::new(0.9, -1.95, 0.1),
            Vector::<3>::new(-0.95, 1.85, 2.95),
            Vector::<3>::new(1.3, -2.5, -0.4),
        ] {
            let g = s.gradient(&q);
            for i in 0..3 {
                let mut dq = Vector::<3>::zeros();
                dq[i] = 1e-6;
                let numeric = (s.potential(&(q + dq)) - s.potential(&(q - dq))) / 2e-6;
                assert!((numeric - g[i]).abs() < 1e-6, "{numeric} vs {}", g[i]);
            }
            // its torque -g pushes away from the limit the joint is near
            for i in 0..3 {
                if q[i] > s.upper[i] - s.margin {
                    assert!(g[i] > 0.0);
                } else if q[i] < s.lower[i] + s.margin {
                    assert!(g[i] < 0.0);
                } else {
                    assert_eq!(g[i], 0.0);
                }
            }
        }
        // continuous at the margin's edge
        let edge = s.upper[0] - s.margin;
        let v = |x: f64| s.potential(&Vector::<3>::new(x, 0.0, 1.0));
        assert!(v(edge + 1e-9) < 1e-15 && v(edge) == 0.0);
    }

    #[test]
    fn a_clamped_torque_keeps_its_bounds_and_its_rate() {
        let limits = TorqueLimits {
            max: Vector::<3>::new(87.0, 87.0, 12.0),
            rate: 1000.0,
        };
        let h = 1e-3;
        let mut previous: Option<Vector<3>> = None;
        let mut x: u64 = 7;
        for _ in 0..2000 {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let r = (x >> 11) as f64 / (1u64 << 53) as f64;
            let commanded = Vector::<3>::new(200.0 * r - 100.0, 5.0 * r, -30.0 * r);
            let tau = limits.clamp(previous.as_ref(), &commanded, h);
            for i in 0..3 {
                assert!(tau[i].abs() <= limits.max[i]);
                if let Some(p) = previous {
                    assert!((tau[i] - p[i]).abs() <= limits.rate * h * (1.0 + 1e-12));
                }
            }
            previous = Some(tau);
        }
        // within both, the torque is the command, bit for bit
        let within = Vector::<3>::new(10.0, -3.0, 1.0);
        assert_eq!(
            limits.clamp(Some(&within), &(within * 1.0001), h),
            within * 1.0001
        );
    }
}
