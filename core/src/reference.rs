//! What the controller assumes of the reference `x_d, v_d, a_d` over a step,
//! and what it does when the reference departs from that: a discontinuity
//! (docs/controller.md §14).
//!
//! Over the step from `t_k`, every controller assumes that the reference
//! continues with the jerk it extrapolated at `t_k` (the feedforward of §8 and
//! the valve's prediction both do). At `t_k+1` the reference has either done
//! that, to the sampling residue of a smooth signal, or it has jumped: a new
//! goal, a master's garbage first step, an absurd input. A jump is not the
//! controller's spending: the passivity argument (17) holds between
//! discontinuities, and a discontinuity resets the error state. So the step is
//! booked as if the reference had continued as assumed, and the storage's jump
//! is reported on its own, as the energy the reference change added.

use crate::error::ControlError;
use crate::sample::Sample;
use crate::tuning::{JUMP_TOLERANCE, SURPRISE_TOLERANCE};
use crate::Vector;

/// Both tolerances also allow this fraction of the storage itself: the
/// rounding of a difference of two large storages (a diverging conventional
/// loop holds 3e8 J).
pub const ROUNDING: f64 = 1e-12;

/// The reference at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct Reference<const N: usize> {
    pub x_d: Vector<N>,
    pub v_d: Vector<N>,
    pub a_d: Vector<N>,
}

impl<const N: usize> Reference<N> {
    /// The sample's reference.
    pub fn of(s: &Sample<N>) -> Self {
        Self {
            x_d: s.x_d,
            v_d: s.v_d,
            a_d: s.a_d,
        }
    }

    /// Position and velocity after `h` as the step assumed them: `x_d, v_d,
    /// a_d` continued with the extrapolated `jerk`.
    pub fn continued(&self, jerk: &Vector<N>, h: f64) -> (Vector<N>, Vector<N>) {
        let (h2, h3) = (h * h, h * h * h);
        (
            self.x_d + self.v_d * h + self.a_d * (0.5 * h2) + jerk * (h3 / 6.0),
            self.v_d + self.a_d * h + jerk * (0.5 * h2),
        )
    }

    /// Position and velocity at `next`, `h` later, as the derivatives of both
    /// samples explain them (the corrected trapezoid and the trapezoid):
    /// exact for a quintic `x_d`, whatever its jerk.
    pub fn explained(&self, next: &Reference<N>, h: f64) -> (Vector<N>, Vector<N>) {
        (
            self.x_d + (self.v_d + next.v_d) * (0.5 * h) - (next.a_d - self.a_d) * (h * h / 12.0),
            self.v_d + (self.a_d + next.a_d) * (0.5 * h),
        )
    }
}

/// A discontinuity of the reference at a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceJump {
    /// The storage's jump, `V(e_k, e'_k) - V(e, e')` with `(e, e')` the error
    /// had the reference continued as the step assumed, J.
    pub energy: f64,
    /// How far `x_d` (m) and `v_d` (m/s) are from what the step assumed, on
    /// the axis where they are farthest.
    pub position: f64,
    pub velocity: f64,
    /// The measured robot state jumped, not the reference: its position
    /// moved in a way its own velocities cannot explain (a master's first
    /// samples, which start at 0). `position` is then how far, on the axis
    /// where it is farthest.
    pub measured: bool,
}

/// What the reference did over the step that ended at a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Departure<const N: usize> {
    /// The error and its rate had the reference continued as assumed: what
    /// the step is booked with.
    pub e: Vector<N>,
    pub e_dot: Vector<N>,
    /// The storage at `(e, e_dot)`.
    pub storage: f64,
    /// The jump, when the reference jumped; `None` when it continued as
    /// assumed.
    pub jump: Option<ReferenceJump>,
    /// The sample is the previous one again, only later (see
    /// [`Departure::repeated`]).
    pub repeated: bool,
}

impl<const N: usize> Departure<N> {
    /// No departure: the sample's own error is booked.
    pub fn none(e: &Vector<N>, e_dot: &Vector<N>, storage: f64) -> Self {
        Self {
            e: *e,
            e_dot: *e_dot,
            storage,
            jump: None,
            repeated: false,
        }
    }

    /// The robot and the reference exactly where they were at the previous
    /// sample, only later: a master reading the outputs again before it set
    /// new inputs (a Jacobi master after a step). Not a jump of the
    /// reference, though it did not move as its `v_d` says.
    pub fn repeated(e: &Vector<N>, e_dot: &Vector<N>, storage: f64) -> Self {
        Self {
            repeated: true,
            ..Self::none(e, e_dot, storage)
        }
    }
}

/// What a controller remembers of the reference at a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct ReferenceMemory<const N: usize> {
    pub reference: Reference<N>,
    /// The jerk the step from this sample assumes the reference continues
    /// with (zero at the first sample and after a jump).
    pub jerk: Vector<N>,
    /// The storage's jumps at reference discontinuities up to this sample, J.
    pub energy: f64,
    /// The reference jumped at this sample.
    pub jumped: bool,
}

/// The reference at a sample, judged against what the step that ended there
/// assumed of it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Followed<const N: usize> {
    pub departure: Departure<N>,
    /// The storage's jumps up to this sample, J ([`ReferenceMemory::energy`]).
    pub energy: f64,
    /// A jump starts here (the previous sample had none).
    pub started: bool,
    /// The reference's jerk, extrapolated from the previous sample, and the
    /// interval it was measured over (zero at the first sample and across a
    /// jump).
    pub jerk: (Vector<N>, f64),
}

impl<const N: usize> Followed<N> {
    pub fn remember(&self, s: &Sample<N>) -> ReferenceMemory<N> {
        ReferenceMemory {
            reference: Reference::of(s),
            jerk: self.jerk.0,
            energy: self.energy,
            jumped: self.departure.jump.is_some(),
        }
    }
}

/// What [`follow`] needs of the previous sample: its time, the error, its
/// rate and the storage there, the robot's velocity, and the reference's
/// own memory.
#[derive(Clone, Copy)]
pub(crate) struct Before<'a, const N: usize> {
    pub t: f64,
    pub e: &'a Vector<N>,
    pub e_dot: &'a Vector<N>,
    pub v: &'a Vector<N>,
    pub storage: f64,
    pub reference: &'a ReferenceMemory<N>,
}

/// What the reference did over the step from `prev` that ended at `s`.
/// `e`, `e_dot` are the sample's error and `storage` the storage function
/// `energy` there; `t_min` sets the tolerances' energy scale.
#[inline(always)]
pub(crate) fn follow<const N: usize>(
    prev: Option<Before<'_, N>>,
    s: &Sample<N>,
    e: &Vector<N>,
    e_dot: &Vector<N>,
    storage: f64,
    energy: impl Fn(&Vector<N>, &Vector<N>) -> f64,
    t_min: f64,
) -> Result<Followed<N>, ControlError> {
    let departure = match prev {
        None => Departure::none(e, e_dot, storage),
        Some(m) if repeated(&m, s, e) => Departure::repeated(e, e_dot, storage),
        Some(m) if let Some(moved) = teleported(&m, s) => Departure {
            e: *m.e,
            e_dot: *m.e_dot,
            storage: m.storage,
            jump: Some(ReferenceJump {
                energy: storage - m.storage,
                position: moved,
                velocity: (s.v - m.v).amax(),
                measured: true,
            }),
            repeated: false,
        },
        Some(m) => departure(
            &m.reference.reference,
            &m.reference.jerk,
            &Reference::of(s),
            s.t - m.t,
            e,
            e_dot,
            storage,
            energy,
            t_min,
        ),
    };
    let before = prev.map_or(0.0, |m| m.reference.energy);
    // a jump whose storage overflows cannot be booked, by the tank or as
    // reference energy
    if let Some(j) = departure.jump {
        if !(departure.storage + j.energy + before).is_finite() {
            return Err(ControlError::AbsurdReference { t: s.t });
        }
    }
    let jerk = match prev {
        Some(m) if s.t > m.t && departure.jump.is_none() => {
            let a_d = m.reference.reference.a_d;
            ((s.a_d - a_d) / (s.t - m.t), s.t - m.t)
        }
        _ => (Vector::<N>::zeros(), 0.0),
    };
    Ok(Followed {
        energy: before + departure.jump.map_or(0.0, |j| j.energy),
        started: departure.jump.is_some() && !prev.is_some_and(|m| m.reference.jumped),
        departure,
        jerk,
    })
}

/// The robot's measured position moved from `m` to `s` by more than its
/// measured velocities can explain: `|x_k+1 - x_k - h/2 (v_k + v_k+1)|`
/// beyond `h (|v_k| + |v_k+1|)` (any motion whose acceleration keeps its
/// sign within the step stays within half of that) plus 1e-9 of the
/// position. Not a robot but a master's first samples, which start at 0, or
/// a sensor that was re-zeroed: the step books nothing, and the storage's
/// change is counted as a jump (§14). How far, when it did.
#[inline(always)]
fn teleported<const N: usize>(m: &Before<'_, N>, s: &Sample<N>) -> Option<f64> {
    let h = s.t - m.t;
    if h.is_nan() || h <= 0.0 {
        return None;
    }
    let x_before = m.e + m.reference.reference.x_d;
    let dx = s.x - x_before;
    let unexplained = (dx - (m.v + s.v) * (0.5 * h)).abs();
    let allowed = (m.v.abs() + s.v.abs()) * h + (s.x.abs() + x_before.abs()).add_scalar(1.0) * 1e-9;
    // (the inputs are finite: checked before)
    if (unexplained - allowed).max() <= 0.0 {
        return None;
    }
    Some(dx.amax())
}

/// `s` holds the inputs of the sample `m` remembers, bit for bit, only later,
/// although the robot or the reference moves: the master read the outputs
/// again (a robot at rest on a goal at rest repeats its samples honestly).
#[inline(always)]
fn repeated<const N: usize>(m: &Before<'_, N>, s: &Sample<N>, e: &Vector<N>) -> bool {
    let r = &m.reference.reference;
    let moving = s.v.iter().chain(s.v_d.iter()).any(|&v| v != 0.0);
    moving && e == m.e && s.v == *m.v && s.x_d == r.x_d && s.v_d == r.v_d && s.a_d == r.a_d
}

/// Compares the sample's reference `now` with `before`, `h` earlier, from
/// which the step assumed `jerk`. `e`, `e_dot` are the sample's error,
/// `storage` its storage and `energy` the storage function (V_c with a tank,
/// V_d without); `t_min` sets the energy scale of the tolerances.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn departure<const N: usize>(
    before: &Reference<N>,
    jerk: &Vector<N>,
    now: &Reference<N>,
    h: f64,
    e: &Vector<N>,
    e_dot: &Vector<N>,
    storage: f64,
    energy: impl Fn(&Vector<N>, &Vector<N>) -> f64,
    t_min: f64,
) -> Departure<N> {
    // e = x - x_d, so the error under a reference (x, v) is e + (x_d - x)
    let off = |(x, v): (Vector<N>, Vector<N>)| (e + (now.x_d - x), e_dot + (now.v_d - v));
    let (x_hat, v_hat) = before.continued(jerk, h);
    let (x_expl, v_expl) = before.explained(now, h);
    // an absurd step (of 1e308 s) assumes nothing that can be compared, and a
    // loop whose storage overflowed (a conventional controller diverging) is
    // past judging
    let comparable = crate::finite::all_finite([
        core::slice::from_ref(&storage),
        x_hat.as_slice(),
        v_hat.as_slice(),
        x_expl.as_slice(),
        v_expl.as_slice(),
    ]);
    if !comparable {
        return Departure::none(e, e_dot, storage);
    }
    let (e_cont, e_dot_cont) = off((x_hat, v_hat));
    let storage_cont = energy(&e_cont, &e_dot_cont);
    let jump = storage - storage_cont;
    let (e_expl, e_dot_expl) = off((x_expl, v_expl));
    let inconsistency = storage - energy(&e_expl, &e_dot_expl);
    // NaN-free inputs give a finite storage; an infinite one is a jump too
    let rounding = ROUNDING * storage.abs();
    let smooth = inconsistency.abs() <= JUMP_TOLERANCE * t_min + rounding
        && jump.abs() <= SURPRISE_TOLERANCE * t_min + rounding;
    if smooth {
        Departure::none(e, e_dot, storage)
    } else {
        Departure {
            e: e_cont,
            e_dot: e_dot_cont,
            storage: storage_cont,
            jump: Some(ReferenceJump {
                energy: jump,
                position: (now.x_d - x_hat).amax(),
                velocity: (now.v_d - v_hat).amax(),
                measured: false,
            }),
            repeated: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::prelude::rust_2021::*;

    type V1 = Vector<1>;

    fn v(x: f64) -> V1 {
        V1::new(x)
    }

    /// V = 1/2 10 e'^2 + 1/2 12 e^2, the paper's constant impedance.
    fn paper(e: &V1, e_dot: &V1) -> f64 {
        0.5 * 10.0 * e_dot[0] * e_dot[0] + 0.5 * 12.0 * e[0] * e[0]
    }

    /// At t_k the reference was 1 m, 0.5 m/s, 0.1 m/s^2 with a jerk of
    /// 0.2 m/s^3.
    const BEFORE: (f64, f64, f64, f64) = (1.0, 0.5, 0.1, 0.2);
    const H: f64 = 1e-3;

    fn before() -> Reference<1> {
        Reference {
            x_d: v(BEFORE.0),
            v_d: v(BEFORE.1),
            a_d: v(BEFORE.2),
        }
    }

    /// The reference as assumed 1 ms later: `x_d, v_d, a_d`.
    fn assumed() -> (f64, f64, f64) {
        let (x, v_) = before().continued(&v(BEFORE.3), H);
        (x[0], v_[0], BEFORE.2 + BEFORE.3 * H)
    }

    /// The departure at t_k + 1 ms, with T_min = 0.1 J.
    fn check((x_d, v_d, a_d): (f64, f64, f64), e: f64, e_dot: f64) -> Departure<1> {
        let now = Reference {
            x_d: v(x_d),
            v_d: v(v_d),
            a_d: v(a_d),
        };
        let (e, e_dot) = (v(e), v(e_dot));
        departure(
            &before(),
            &v(BEFORE.3),
            &now,
            H,
            &e,
            &e_dot,
            paper(&e, &e_dot),
            paper,
            0.1,
        )
    }

    #[test]
    fn the_assumed_reference_is_the_jerk_continued() {
        let (x, v_, _) = assumed();
        assert!((x - (1.0 + 0.5e-3 + 0.05e-6 + 0.2e-9 / 6.0)).abs() < 1e-15);
        assert!((v_ - (0.5 + 0.1e-3 + 0.1e-6)).abs() < 1e-15);
    }

    #[test]
    fn a_reference_that_continues_as_assumed_is_no_jump() {
        let d = check(assumed(), 0.3, -0.2);
        assert_eq!(
            d,
            Departure::none(&v(0.3), &v(-0.2), paper(&v(0.3), &v(-0.2)))
        );
    }

    #[test]
    fn a_goal_change_is_a_jump_of_the_storage() {
        // the goal moves 0.5 m ahead of a robot at rest on it: e goes 0 -> -0.5
        let (x, v_, a) = assumed();
        let d = check((x + 0.5, v_, a), -0.5, 0.0);
        assert!((d.jump.unwrap().energy - 1.5).abs() < 1e-12, "{d:?}");
        assert!((d.jump.unwrap().position - 0.5).abs() < 1e-12, "{d:?}");
        assert!(d.e[0].abs() < 1e-15 && d.e_dot[0] == 0.0, "{d:?}");
        // a goal change towards the robot takes storage: a negative jump
        let d = check((x + 0.5, v_, a), 0.0, 0.0);
        assert!((d.jump.unwrap().energy + 1.5).abs() < 1e-12, "{d:?}");
    }

    #[test]
    fn a_velocity_jump_is_a_jump() {
        // v_d jumps by 1 m/s: e' goes 0 -> -1, 5 J
        let (x, v_, a) = assumed();
        let d = check((x, v_ + 1.0, a), 0.0, -1.0);
        assert!((d.jump.unwrap().energy - 5.0).abs() < 1e-9, "{d:?}");
        assert!(d.e_dot[0].abs() < 1e-15, "{d:?}");
    }

    #[test]
    fn an_acceleration_jump_is_a_jump_that_moves_no_storage() {
        // a_d steps by 100 m/s^2 at the sample: x_d and v_d did as assumed,
        // but the samples' derivatives no longer explain them (e' = 1 m/s)
        let (x, v_, a) = assumed();
        let d = check((x, v_, a + 100.0), 0.0, 1.0);
        assert_eq!(d.jump.unwrap().energy, 0.0, "{d:?}");
        // by 1e-5 m/s^2: the samples are off by 5e-8 J, within 1e-7 J
        assert!(check((x, v_, a + 1e-5), 0.0, 1.0).jump.is_none());
    }

    #[test]
    fn a_change_of_jerk_is_a_jump_only_when_it_moves_energy() {
        // consistent samples, but the jerk turned from 0.2 to -0.2 m/s^3
        // (the reference a quintic through both): the departure from the
        // assumed continuation is a sampling residue
        let (x, v_) = before().continued(&v(-0.2), H);
        let a = BEFORE.2 - 0.2 * H;
        assert!(check((x[0], v_[0], a), 0.1, 1.0).jump.is_none());
        // a reference at the sampling rate: a_d = +-1e5 m/s^2, v_d = 0, which
        // the samples' trapezoid explains, but a robot that followed the
        // assumed continuation is now 100 m/s ahead of it
        let flat = Reference {
            x_d: v(0.0),
            v_d: v(0.0),
            a_d: v(1e5),
        };
        let now = Reference {
            x_d: v(0.0),
            v_d: v(0.0),
            a_d: v(-1e5),
        };
        let (e, e_dot) = (v(0.05), v(100.0));
        let d = departure(
            &flat,
            &v(0.0),
            &now,
            H,
            &e,
            &e_dot,
            paper(&e, &e_dot),
            paper,
            0.1,
        );
        assert!((d.jump.unwrap().energy - 5e4).abs() < 1.0, "{d:?}");
    }

    #[test]
    fn a_departure_within_the_tolerances_is_booked_as_before() {
        // 5e-8 m off, at e = 0.1 m: 6e-8 J, within 1e-6 T_min = 1e-7 J
        let (x, v_, a) = assumed();
        assert!(check((x + 5e-8, v_, a), 0.1 - 5e-8, 0.0).jump.is_none());
        // 2e-7 m is 2.4e-7 J
        assert!(check((x + 2e-7, v_, a), 0.1 - 2e-7, 0.0).jump.is_some());
    }
}
