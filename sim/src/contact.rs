//! A table under the flange: a horizontal one-sided spring on the flange's
//! height, the contact of the task-space experiment (docs/panda.md).

use nalgebra::Vector3;

/// A frictionless horizontal surface at `height` (base frame, m) that
/// pushes the flange up with `stiffness (height - z)` while the flange is
/// below it, and not at all above it. It is conservative: the work it does
/// on the arm is returned when the flange leaves it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Table {
    pub height: f64,
    /// N/m; a real table under a compliant end effector is 1e3-1e4 N/m.
    pub stiffness: f64,
}

impl Table {
    /// The force on the flange at `p`, N.
    pub fn force(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let depth = self.height - p.z;
        if depth > 0.0 {
            Vector3::new(0.0, 0.0, self.stiffness * depth)
        } else {
            Vector3::zeros()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_pushes_up_only_from_below() {
        let t = Table {
            height: 0.2,
            stiffness: 5e3,
        };
        assert_eq!(t.force(&Vector3::new(1.0, 2.0, 0.3)), Vector3::zeros());
        assert_eq!(t.force(&Vector3::new(1.0, 2.0, 0.2)), Vector3::zeros());
        let f = t.force(&Vector3::new(0.0, 0.0, 0.19));
        assert_eq!((f.x, f.y), (0.0, 0.0));
        assert!((f.z - 50.0).abs() < 1e-9);
    }
}
