//! The desired impedance (18), its constant part (22)-(23), and the exact solve
//! of the algebraic loop hidden in the `Lambda'(t) e''` term.

use crate::structured::{is_diagonal, Factor, Structured};
use crate::{Matrix, Vector};
use nalgebra::{Cholesky, ComplexField};

/// The constant parts `Lambda_c, D_c, K_c` of eq. (22), with the Cholesky
/// factor of `Lambda_c` kept so that the hot path never inverts a matrix,
/// and each kept with its structure (a diagonal one multiplies entry by
/// entry).
#[derive(Clone, Debug)]
pub struct ConstantImpedance<const N: usize> {
    pub(crate) lambda: Structured<N>,
    pub(crate) damping: Structured<N>,
    pub(crate) stiffness: Structured<N>,
    lambda_chol: Factor<N>,
}

/// The factor of the closed valve's matrix `Lambda_c + h/2 D_c + h^2/4 K_c`
/// for one step length `h` ([`ConstantImpedance::newmark`]): steps rarely
/// change length, so a controller keeps the last one.
#[derive(Clone, Copy, Debug)]
pub struct Newmark<const N: usize> {
    h: f64,
    chol: Factor<N>,
}

impl<const N: usize> Newmark<N> {
    /// The step length it was factored for.
    pub fn h(&self) -> f64 {
        self.h
    }
}

impl<const N: usize> ConstantImpedance<N> {
    /// `None` when `lambda` is not symmetric positive definite.
    pub fn new(lambda: Matrix<N>, damping: Matrix<N>, stiffness: Matrix<N>) -> Option<Self> {
        let lambda_chol = Factor::new(lambda)?;
        Some(Self {
            lambda: Structured::new(lambda),
            damping: Structured::new(damping),
            stiffness: Structured::new(stiffness),
            lambda_chol,
        })
    }

    /// The closed valve's factor for steps of `h` (`None` for `h = 0`, or an
    /// absurd `h` whose matrix overflows).
    pub fn newmark(&self, h: f64) -> Option<Newmark<N>> {
        if h == 0.0 {
            return None;
        }
        Factor::new(self.midpoint_matrix(self.damping.matrix(), h)).map(|chol| Newmark { h, chol })
    }

    /// Energy of the constant impedance, eq. (23) with `p = Lambda_c e'`:
    /// `V = 1/2 e'^T Lambda_c e' + 1/2 e^T K_c e`.
    pub fn energy(&self, e: &Vector<N>, e_dot: &Vector<N>) -> f64 {
        0.5 * e_dot.dot(&self.lambda.mul(e_dot)) + 0.5 * e.dot(&self.stiffness.mul(e))
    }

    /// Error acceleration of the constant impedance alone (eq. 28 with a closed
    /// tank port) for a force held over a step of `h` seconds, discretised at
    /// the step's midpoint (Newmark's average acceleration):
    /// `Lambda_c e'' = F_ext - D_c e'_mid - K_c e_mid` with
    /// `e'_mid = e' + h/2 e''` and `e_mid = e + h/2 e' + h^2/4 e''`, i.e.
    /// `(Lambda_c + h/2 D_c + h^2/4 K_c) e'' = F_ext - D_c e' - K_c (e + h/2 e')`.
    ///
    /// Over the step this gives exactly
    /// `V_c(k+1) - V_c(k) = F_ext . de - h e'_mid^T D_c e'_mid`: a closed valve
    /// is passive at every step size, where evaluating (28) at the sample
    /// (`h = 0`, the continuous-time law) generates `1/2 de^T K_c de` per step
    /// and lets the held damper push when the velocity reverses within a step.
    ///
    /// `kept` is a factor from [`Self::newmark`]: used when it is for this
    /// `h`, else the matrix is factored here.
    #[inline(always)]
    pub fn acceleration(
        &self,
        e: &Vector<N>,
        e_dot: &Vector<N>,
        f_ext: &Vector<N>,
        h: f64,
        kept: Option<&Newmark<N>>,
    ) -> Vector<N> {
        // (the common case, a kept factor for this h, inlined; the rest not)
        match kept {
            Some(n) if n.h == h && h != 0.0 => {
                let a = n
                    .chol
                    .solve(&self.midpoint_rhs(&self.damping, e, e_dot, f_ext, h));
                if a.iter().all(|v| v.is_finite()) {
                    a
                } else {
                    self.acceleration_refactored(e, e_dot, f_ext, 0.0)
                }
            }
            _ => self.acceleration_refactored(e, e_dot, f_ext, h),
        }
    }

    /// [`Self::acceleration`] without a kept factor.
    #[inline(never)]
    fn acceleration_refactored(
        &self,
        e: &Vector<N>,
        e_dot: &Vector<N>,
        f_ext: &Vector<N>,
        h: f64,
    ) -> Vector<N> {
        let rhs = self.midpoint_rhs(&self.damping, e, e_dot, f_ext, h);
        if h == 0.0 {
            return self.lambda_chol.solve(&rhs);
        }
        // D_c, K_c are validated PSD, so the matrix is SPD; an absurd h
        // (overflow) falls back to the continuous-time law rather than to a
        // non-finite force
        match self.newmark(h).map(|n| n.chol.solve(&rhs)) {
            Some(a) if a.iter().all(|v| v.is_finite()) => a,
            _ => self.acceleration_refactored(e, e_dot, f_ext, 0.0),
        }
    }

    /// [`Self::acceleration`] with the extra damping `beta Lambda_c` (`beta` in
    /// 1/s) that a tank in deficit injects: the step then dissipates
    /// `h e'_mid^T (D_c + beta Lambda_c) e'_mid`. Over one step of `h` that is
    /// largest at `beta = 2/h`, where it removes about the error's whole
    /// kinetic energy.
    pub fn acceleration_damped(
        &self,
        e: &Vector<N>,
        e_dot: &Vector<N>,
        f_ext: &Vector<N>,
        h: f64,
        beta: f64,
    ) -> Vector<N> {
        let damping = Structured::new(self.damping.matrix() + self.lambda.matrix() * beta);
        let rhs = self.midpoint_rhs(&damping, e, e_dot, f_ext, h);
        match Cholesky::new(self.midpoint_matrix(damping.matrix(), h)).map(|chol| chol.solve(&rhs))
        {
            Some(a) if a.iter().all(|v| v.is_finite()) => a,
            _ => self.acceleration(e, e_dot, f_ext, h, None),
        }
    }

    /// The midpoint law's right-hand side for a damping `damping`:
    /// `F_ext - D e' - K_c (e + h/2 e')`.
    fn midpoint_rhs(
        &self,
        damping: &Structured<N>,
        e: &Vector<N>,
        e_dot: &Vector<N>,
        f_ext: &Vector<N>,
        h: f64,
    ) -> Vector<N> {
        f_ext - damping.mul(e_dot) - self.stiffness.mul(&(e + e_dot * (0.5 * h)))
    }

    /// The midpoint law's matrix `Lambda_c + h/2 D + h^2/4 K_c`.
    fn midpoint_matrix(&self, damping: &Matrix<N>, h: f64) -> Matrix<N> {
        self.lambda.matrix() + damping * (0.5 * h) + self.stiffness.matrix() * (0.25 * h * h)
    }

    /// The virtual force that accelerates the constant inertia by `e_dd`.
    pub fn inertia_force(&self, e_dd: &Vector<N>) -> Vector<N> {
        self.lambda.mul(e_dd)
    }

    /// Smallest eigenvalue of `Lambda_c` (the reference for [`InertiaFloor`]).
    pub fn min_inertia(&self) -> f64 {
        min_eigenvalue(self.lambda.matrix())
    }
}

/// Right-hand side of the desired impedance (18) solved for the error
/// acceleration: `F_ext - D_d e' - K_d e`.
pub fn impedance_rhs<const N: usize>(
    damping_d: &Matrix<N>,
    stiffness_d: &Matrix<N>,
    e: &Vector<N>,
    e_dot: &Vector<N>,
    f_ext: &Vector<N>,
) -> Vector<N> {
    f_ext - damping_d * e_dot - stiffness_d * e
}

/// The algebraic loop. Eq. (28) with the tank paying for all of `Lambda' e''`
/// reads `Lambda_c e'' + Lambda'(t) e'' = ...`: the acceleration being
/// commanded appears on both sides. It is linear, so it is solved exactly:
/// `e'' = Lambda_d(t)^{-1} (F_ext - D_d e' - K_d e)`, never with a one-step-old
/// acceleration.
///
/// The tank controllers cannot solve with a desired inertia that is not
/// positive definite (the paper's own `Lambda_d = 10 + 10 sin(0.1 t)` is zero at
/// t = 15 pi). [`InertiaFloor`] bounds it from below; see `docs/controller.md`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InertiaFloor<const N: usize> {
    /// Smallest eigenvalue allowed for the realised desired inertia, in kg.
    pub floor: f64,
}

impl<const N: usize> InertiaFloor<N> {
    /// Solves `Lambda_eff e'' = rhs`, where `Lambda_eff` is the symmetric part of
    /// `lambda_d`, lifted by `alpha I` when its smallest eigenvalue is below the
    /// floor, with `alpha` just large enough to bring it to the floor. Returns
    /// the acceleration and whether the floor was active.
    ///
    /// The common case costs two Cholesky factorisations; near a crossing the
    /// smallest eigenvalue is found by bisection on Cholesky feasibility. No
    /// path allocates.
    #[inline(always)]
    pub fn solve(&self, lambda_d: &Matrix<N>, rhs: &Vector<N>) -> (Vector<N>, bool) {
        match self.solve_diagonal(lambda_d, rhs) {
            Some(e_dd) => (e_dd, false),
            None => self.solve_factored(lambda_d, rhs),
        }
    }

    /// [`Self::solve`] by Cholesky factorisations.
    #[inline(never)]
    fn solve_factored(&self, lambda_d: &Matrix<N>, rhs: &Vector<N>) -> (Vector<N>, bool) {
        let sym = (lambda_d + lambda_d.transpose()) * 0.5;
        let eye = Matrix::<N>::identity();
        // Gershgorin: a strictly dominant diagonal above the floor proves
        // lambda_min > floor without a second factorisation (exact for the
        // diagonal schedules of the paper)
        let dominant = (0..N).all(|i| {
            let off: f64 = (0..N).filter(|&j| j != i).map(|j| sym[(i, j)].abs()).sum();
            sym[(i, i)] - off > self.floor
        });
        if dominant || Cholesky::new(sym - eye * self.floor).is_some() {
            if let Some(chol) = Cholesky::new(sym) {
                return (chol.solve(rhs), false);
            }
        }
        // lambda_min(sym) >= lower (to rounding), so sym + (floor - lower) I >= floor.
        let lower = min_eigenvalue(&sym);
        let lifted = sym + eye * (self.floor - lower);
        let chol = Cholesky::new(lifted).or_else(|| Cholesky::new(lifted + eye * self.floor));
        match chol {
            Some(chol) => (chol.solve(rhs), true),
            // only reachable for non-finite input, which the controllers reject first
            None => (rhs / self.floor, true),
        }
    }

    /// [`Self::solve`] for a diagonal `lambda_d` above the floor (the
    /// paper's schedules), without a factorisation: what the Cholesky solve
    /// computes there, `rhs_i / l_i / l_i` with `l_i = sqrt(Lambda_ii)`, to
    /// its bits (its off-diagonal terms are exact zeros). `None` otherwise.
    #[inline(always)]
    fn solve_diagonal(&self, lambda_d: &Matrix<N>, rhs: &Vector<N>) -> Option<Vector<N>> {
        if !is_diagonal(lambda_d) {
            return None;
        }
        let mut e_dd = *rhs;
        for i in 0..N {
            let a = lambda_d[(i, i)];
            // the symmetric part's entry, and Gershgorin's test with no
            // off-diagonal mass
            let sym = (a + a) * 0.5;
            if sym.is_nan() || sym <= self.floor {
                return None;
            }
            let l = ComplexField::sqrt(sym);
            e_dd[i] = e_dd[i] / l / l;
        }
        Some(e_dd)
    }
}

/// The smallest eigenvalue of a symmetric matrix, approached from below (up to
/// the rounding of the Cholesky test): bisection on "is `m - s I` positive
/// definite", started from Gershgorin's disc bound. Allocation-free.
pub(crate) fn min_eigenvalue<const N: usize>(m: &Matrix<N>) -> f64 {
    let bound = (0..N)
        .map(|i| m.row(i).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if !bound.is_finite() {
        return f64::NEG_INFINITY;
    }
    let eye = Matrix::<N>::identity();
    let (mut lo, mut hi) = (-bound - 1.0, bound + 1.0);
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if Cholesky::new(m - eye * mid).is_some() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The conventional controller's solve: `Lambda_d` exactly as given, with only
/// a guard against division by zero (the paper's unprotected baseline).
pub fn solve_unprotected<const N: usize>(lambda_d: &Matrix<N>, rhs: &Vector<N>) -> Vector<N> {
    if let Some(chol) = Cholesky::new(*lambda_d) {
        return chol.solve(rhs);
    }
    // Not positive definite (only the baseline meets this): a general solve.
    if let Some(x) = lu_solve(*lambda_d, *rhs) {
        return x;
    }
    // Singular: regularise by the smallest amount that makes it invertible.
    let scale = lambda_d.amax().max(1.0);
    lu_solve(lambda_d + Matrix::<N>::identity() * (1e-12 * scale), *rhs)
        .unwrap_or_else(Vector::<N>::zeros)
}

/// `m x = b` by Gaussian elimination with partial pivoting, `None` when `m`
/// is singular or the solution is not finite. In place: no allocation.
fn lu_solve<const N: usize>(mut m: Matrix<N>, mut b: Vector<N>) -> Option<Vector<N>> {
    for col in 0..N {
        let pivot = (col..N).max_by(|&i, &j| m[(i, col)].abs().total_cmp(&m[(j, col)].abs()))?;
        if m[(pivot, col)] == 0.0 {
            return None;
        }
        m.swap_rows(col, pivot);
        b.swap_rows(col, pivot);
        for row in col + 1..N {
            let f = m[(row, col)] / m[(col, col)];
            for k in col..N {
                m[(row, k)] -= f * m[(col, k)];
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = Vector::<N>::zeros();
    for row in (0..N).rev() {
        let tail: f64 = (row + 1..N).map(|k| m[(row, k)] * x[k]).sum();
        x[row] = (b[row] - tail) / m[(row, row)];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::prelude::rust_2021::*;

    #[test]
    fn floor_inactive_for_positive_inertia() {
        let f = InertiaFloor::<1> { floor: 1.0 };
        let (a, limited) = f.solve(&Matrix::<1>::new(5.0), &Vector::<1>::new(2.0));
        assert!(!limited);
        assert!((a[0] - 0.4).abs() < 1e-16);
    }

    /// The diagonal path is the factorisation's arithmetic, bit for bit,
    /// and leaves a diagonal below the floor to it.
    #[test]
    fn a_diagonal_inertia_solves_to_the_factorisations_bits() {
        let f = InertiaFloor::<7> { floor: 0.05 };
        for k in 0..500 {
            let wave = |i: usize| ((k * 7 + i) as f64 * 0.37).sin();
            let lambda = Matrix::<7>::from_diagonal(&Vector::<7>::from_fn(|i, _| {
                0.06 + 10f64.powf(3.0 * wave(i))
            }));
            let rhs = Vector::<7>::from_fn(|i, _| 1e3 * wave(i + 3));
            let fast = f.solve_diagonal(&lambda, &rhs).expect("above the floor");
            let (factored, limited) = f.solve_factored(&lambda, &rhs);
            assert!(!limited);
            assert_eq!(
                fast.map(f64::to_bits),
                factored.map(f64::to_bits),
                "{lambda}"
            );
        }
        let low = Matrix::<7>::from_diagonal_element(0.01);
        assert_eq!(f.solve_diagonal(&low, &Vector::zeros()), None);
        let mut full = Matrix::<7>::identity();
        full[(3, 4)] = 1e-9;
        assert_eq!(f.solve_diagonal(&full, &Vector::zeros()), None);
    }

    #[test]
    fn floor_raises_zero_and_negative_inertia() {
        let f = InertiaFloor::<1> { floor: 1.0 };
        for l in [0.0, -3.0, 0.5, f64::MIN_POSITIVE] {
            let (a, limited) = f.solve(&Matrix::<1>::new(l), &Vector::<1>::new(2.0));
            assert!(limited, "{l}");
            assert_eq!(a[0], 2.0, "{l}");
        }
    }

    #[test]
    fn floor_lifts_the_spectrum_to_the_floor() {
        // eigenvalues 4 (along [1,1]) and -2 (along [1,-1]); lifted by 2.5: 6.5 and 0.5
        let m = Matrix::<2>::new(1.0, 3.0, 3.0, 1.0);
        let f = InertiaFloor::<2> { floor: 0.5 };
        let (a, limited) = f.solve(&m, &Vector::<2>::new(6.5, 6.5));
        assert!(limited);
        assert!((a - Vector::<2>::new(1.0, 1.0)).norm() < 1e-12, "{a}");
        let (a, _) = f.solve(&m, &Vector::<2>::new(1.0, -1.0));
        assert!((a - Vector::<2>::new(2.0, -2.0)).norm() < 1e-12, "{a}");
    }

    #[test]
    fn min_eigenvalue_by_bisection() {
        let m = Matrix::<3>::new(4.0, 1.0, 0.0, 1.0, 3.0, 0.5, 0.0, 0.5, -2.0);
        let exact = nalgebra::SymmetricEigen::new(nalgebra::Matrix3::from(m))
            .eigenvalues
            .min();
        let lb = min_eigenvalue(&m);
        assert!((exact - lb).abs() < 1e-12, "{lb} {exact}");
    }

    #[test]
    fn unprotected_solve_survives_singular_inertia() {
        let a = solve_unprotected(&Matrix::<2>::zeros(), &Vector::<2>::new(1.0, 0.0));
        assert!(a.iter().all(|v| v.is_finite()));
        assert!(a[0] > 1e9);
    }
}
