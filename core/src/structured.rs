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

/// A constant matrix, and its diagonal when no other entry is nonzero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Structured<const N: usize> {
    matrix: Matrix<N>,
    diagonal: Option<Vector<N>>,
}

impl<const N: usize> Structured<N> {
    pub fn new(matrix: Matrix<N>) -> Self {
        let diagonal = (0..N)
            .all(|j| (0..N).all(|i| i == j || matrix[(i, j)] == 0.0))
            .then(|| matrix.diagonal());
        Self { matrix, diagonal }
    }

    /// The matrix itself, for what is not a product with a vector.
    pub fn matrix(&self) -> &Matrix<N> {
        &self.matrix
    }

    /// `M x`.
    #[inline(always)]
    pub fn mul(&self, x: &Vector<N>) -> Vector<N> {
        if N == 1 {
            // (one product either way: no branch)
            return x * self.matrix[(0, 0)];
        }
        match &self.diagonal {
            Some(d) => d.component_mul(x),
            None => self.matrix * x,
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
        assert!(s.diagonal.is_some());
        for k in 0..200 {
            let x = Vector::<7>::from_fn(|i, _| ((k * 7 + i) as f64 * 0.61).sin() * 1e3);
            let (a, b) = (s.mul(&x), d * x);
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{x}");
        }
    }

    #[test]
    fn a_full_matrix_is_multiplied_as_it_is() {
        let mut m = Matrix::<3>::identity();
        m[(0, 2)] = 1e-300;
        let s = Structured::new(m);
        assert!(s.diagonal.is_none());
        let x = Vector::<3>::new(1.0, 2.0, 3e300);
        assert_eq!(s.mul(&x), m * x);
    }
}
