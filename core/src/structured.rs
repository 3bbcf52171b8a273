//! A constant matrix kept with its structure: most impedances and many robot
//! models are diagonal, and a diagonal matrix multiplies a vector entry by
//! entry, `N` products instead of `N^2` multiply-adds.
//!
//! Same bits as nalgebra's product: that sums the row's products in column
//! order, and an off-diagonal product is an exact zero, which leaves a sum
//! that is not zero unchanged. Only the sign of an exact zero may differ
//! (`-0 + 0 = +0`), and an infinite entry of the vector (the product then
//! has NaN where the diagonal one has the infinity): the controllers check
//! their inputs finite, and what they compute from them at any horizon is
//! judged by `is_finite`, which reads both alike.

use crate::{Matrix, Vector};
use nalgebra::{Cholesky, Const};

/// No entry of `m` off its diagonal is nonzero.
pub(crate) fn is_diagonal<const N: usize>(m: &Matrix<N>) -> bool {
    (0..N).all(|j| (0..N).all(|i| i == j || m[(i, j)] == 0.0))
}

/// A constant matrix, and its diagonal when no other entry is nonzero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Structured<const N: usize> {
    matrix: Matrix<N>,
    /// The diagonal, and whether it is all there is (always, for N = 1: the
    /// test then folds away).
    diagonal: Vector<N>,
    is_diagonal: bool,
}

impl<const N: usize> Structured<N> {
    pub fn new(matrix: Matrix<N>) -> Self {
        Self {
            matrix,
            diagonal: matrix.diagonal(),
            is_diagonal: is_diagonal(&matrix),
        }
    }

    /// The matrix itself, for what is not a product with a vector.
    pub fn matrix(&self) -> &Matrix<N> {
        &self.matrix
    }

    /// `M x`.
    #[inline(always)]
    pub fn mul(&self, x: &Vector<N>) -> Vector<N> {
        if N == 1 || self.is_diagonal {
            self.diagonal.component_mul(x)
        } else {
            self.matrix * x
        }
    }
}

/// A Cholesky factor `L L^T`, and `L`'s diagonal when `L` is diagonal (the
/// factor of a diagonal matrix): a solve is then `b_i / l_i / l_i`, what
/// the two triangular solves compute there, to their bits.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Factor<const N: usize> {
    chol: Cholesky<f64, Const<N>>,
    /// `L`'s diagonal, and whether it is all of `L` (always, for N = 1).
    diagonal: Vector<N>,
    is_diagonal: bool,
}

impl<const N: usize> Factor<N> {
    /// `None` when `m` is not positive definite.
    pub fn new(m: Matrix<N>) -> Option<Self> {
        let chol = Cholesky::new(m)?;
        let l = chol.l_dirty();
        let is_diagonal = (0..N).all(|j| (j + 1..N).all(|i| l[(i, j)] == 0.0));
        let diagonal = l.diagonal();
        Some(Self {
            chol,
            diagonal,
            is_diagonal,
        })
    }

    /// `(L L^T)^{-1} b`.
    #[inline(always)]
    pub fn solve(&self, b: &Vector<N>) -> Vector<N> {
        if N == 1 || self.is_diagonal {
            b.zip_map(&self.diagonal, |b, l| b / l / l)
        } else {
            self.chol.solve(b)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_diagonal_matrix_multiplies_to_the_bits_of_the_full_product() {
        let d = Matrix::<7>::from_diagonal(&Vector::<7>::from_fn(|i, _| 0.3 + 1.7 * i as f64));
        let s = Structured::new(d);
        assert!(s.is_diagonal);
        for k in 0..200 {
            let x = Vector::<7>::from_fn(|i, _| ((k * 7 + i) as f64 * 0.61).sin() * 1e3);
            let (a, b) = (s.mul(&x), d * x);
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{x}");
        }
    }

    #[test]
    fn a_diagonal_factor_solves_to_the_bits_of_the_triangular_solves() {
        for k in 0..200 {
            let wave = |i: usize| ((k * 7 + i) as f64 * 0.37).sin();
            let m =
                Matrix::<7>::from_diagonal(&Vector::<7>::from_fn(|i, _| 10f64.powf(3.0 * wave(i))));
            let f = Factor::new(m).unwrap();
            assert!(f.is_diagonal);
            let b = Vector::<7>::from_fn(|i, _| 1e3 * wave(i + 3));
            let full = Cholesky::new(m).unwrap().solve(&b);
            assert_eq!(f.solve(&b).map(f64::to_bits), full.map(f64::to_bits));
        }
        let mut m = Matrix::<3>::identity() * 2.0;
        m[(2, 0)] = 0.5;
        m[(0, 2)] = 0.5;
        let f = Factor::new(m).unwrap();
        assert!(!f.is_diagonal);
        let b = Vector::<3>::new(1.0, -2.0, 3.0);
        assert_eq!(f.solve(&b), Cholesky::new(m).unwrap().solve(&b));
        assert!(Factor::new(-m).is_none());
    }

    #[test]
    fn a_full_matrix_is_multiplied_as_it_is() {
        let mut m = Matrix::<3>::identity();
        m[(0, 2)] = 1e-300;
        let s = Structured::new(m);
        assert!(!s.is_diagonal);
        let x = Vector::<3>::new(1.0, 2.0, 3e300);
        assert_eq!(s.mul(&x), m * x);
    }
}
