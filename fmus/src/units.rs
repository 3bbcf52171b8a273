//! The units of a controller's or a scenario's `N` axes. For N = 1 and 3 the
//! axes are a point mass's or a flange's translation, in m and N; for N = 7
//! they are the Panda's joints, in rad and N m, so that every connection of
//! the joint-space package joins equal units (OMSimulator refuses a
//! connection `rad -> m`). The models compute the same numbers either way;
//! only the declarations differ (docs/fmus.md, "Units").

/// The unit of each quantity an axis carries.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Units {
    pub position: &'static str,
    pub velocity: &'static str,
    pub acceleration: &'static str,
    pub force: &'static str,
    pub inertia: &'static str,
    pub damping: &'static str,
    pub stiffness: &'static str,
}

const TRANSLATION: Units = Units {
    position: "m",
    velocity: "m/s",
    acceleration: "m/s2",
    force: "N",
    inertia: "kg",
    damping: "N.s/m",
    stiffness: "N/m",
};

const JOINTS: Units = Units {
    position: "rad",
    velocity: "rad/s",
    acceleration: "rad/s2",
    force: "N.m",
    inertia: "kg.m2",
    damping: "N.m.s/rad",
    stiffness: "N.m/rad",
};

/// The Panda has 7 joints; no other model of this library has 7 axes.
pub(crate) const JOINT_AXES: usize = 7;

/// The units of `n` axes.
pub(crate) fn units(n: usize) -> Units {
    if n == JOINT_AXES {
        JOINTS
    } else {
        TRANSLATION
    }
}
