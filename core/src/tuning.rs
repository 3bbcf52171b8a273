//! The controllers' tuning constants, in one place: the tolerances below
//! which a change is rounding, and the factors of the model-error mechanisms.
//! Each says what it is for and where docs/controller.md chose it. Nothing
//! outside the core needs to set them; tests and documents read them here.

/// Samples whose own derivatives do not explain the change between them, by
/// more than this fraction of `T_min` in storage, hold a jump. The samples
/// are compared by the two-sided (Hermite) rule, which is exact for a quintic
/// reference whatever its jerk. It is the level below which the tank's other
/// mechanisms count an energy as rounding (an overdraw, `T` below `T_min`),
/// so a jump too small to be seen cannot start a tank-low episode. On the
/// published runs the largest residue is 3.3e-7 `T_min` (docs/controller.md
/// §14); a goal change of 0.13 mm on the paper's stiffness is 1e-6 `T_min`.
pub const JUMP_TOLERANCE: f64 = 1e-6;

/// A reference whose samples are consistent but that departs from what the
/// controller assumed (its jerk changed: an onset, an oscillation at the
/// sampling rate) by more than this fraction of `T_min` in storage is a
/// discontinuity too. Below it, the departure is the sampling residue §6's
/// undershoot bound covers, booked to the tank as before; on the published
/// runs it is at most 2e-4 `T_min` (the first step at 20 ms, whose
/// extrapolated jerk is zero).
pub const SURPRISE_TOLERANCE: f64 = 1e-2;

/// How long an overdraw is remembered in the valve's reserve, s.
pub const RESERVE_MEMORY: f64 = 2.0;

/// The reserve kept per joule of the largest recent overdraw.
pub const RESERVE_FACTOR: f64 = 1.5;

/// The reserve kept per joule that the largest jump of the model error seen
/// so far would cost over the next step, `h |Lambda_c e'| jump`. Chosen from
/// the family search of docs/controller.md §13: 1 left 1.3 T_min undershoot
/// at 20 ms, 2 left 0.63, 3 left 0.14.
pub const JUMP_FACTOR: f64 = 3.0;

/// The most recovery damping one step injects, as `b = beta h / 2`. With the
/// force applied as computed, the damped midpoint law multiplies `e'` by
/// `(1 - b)/(1 + b)` per step; a master that applies each force one step late
/// (a Jacobi co-simulation master) gives
/// `e'_{k+1} = e'_k - 2b/(1 + b) e'_{k-1}`, which oscillates without decay
/// at `b = 1` and decays by `sqrt(2b/(1 + b))` per step below it: 0.82 at
/// 1/2 (docs/controller.md §13).
pub const RECOVERY_B_MAX: f64 = 0.5;

/// A model input's `Lambda` may be asymmetric by this much, relative to its
/// largest entry (a model computed in floating point is symmetric to
/// rounding, not exactly); beyond it the input is refused.
pub const MODEL_SYMMETRY_TOLERANCE: f64 = 1e-9;

/// The exact bookkeeping subtracts energies of the size of the error's
/// storage; it resolves `T_min` to 1e-4 of itself only while they are below
/// this many `T_min` (4.5e11: at the paper's `K_c` and `T_min`, an error of
/// 9e4 m). Beyond, a step is refused rather than booked to rounding.
pub const BOOKING_RANGE: f64 = 1e-4 / f64::EPSILON;
