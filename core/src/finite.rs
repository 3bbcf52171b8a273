//! A branch-free test that many numbers are all finite, for the checks each
//! step makes of its inputs and of what it extrapolates.
//!
//! `x - x` is 0 for a finite `x` and NaN otherwise, so the sum over all of
//! them is 0 exactly when each is finite, in any order of summation. They are
//! summed in two independent lanes, which the compiler packs two to a
//! register, with one branch at the end.

/// The two lanes' sums with the numbers `s` added.
#[inline(always)]
#[allow(clippy::eq_op)] // x - x is the point: 0 or NaN
pub(crate) fn residue(mut sum: [f64; 2], s: &[f64]) -> [f64; 2] {
    let pairs = s.chunks_exact(2);
    if let [x] = pairs.remainder() {
        sum[0] += x - x;
    }
    for p in pairs {
        sum[0] += p[0] - p[0];
        sum[1] += p[1] - p[1];
    }
    sum
}

/// Every number summed into `sum` ([`residue`]) is finite.
#[inline(always)]
pub(crate) fn is_zero(sum: [f64; 2]) -> bool {
    sum[0] + sum[1] == 0.0
}

/// Every number in `slices` is finite.
#[inline(always)]
pub(crate) fn all_finite<const K: usize>(slices: [&[f64]; K]) -> bool {
    let mut sum = [0.0; 2];
    for s in slices {
        sum = residue(sum, s);
    }
    is_zero(sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_number_that_is_not_finite_anywhere_is_found() {
        let mut a = [1.0, -2.0, 3.5, f64::MAX, f64::MIN_POSITIVE];
        let b = [0.0, -0.0, 7.0];
        assert!(all_finite([&a, &b, &[]]));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..a.len() {
                let kept = a[i];
                a[i] = bad;
                assert!(!all_finite([&a, &b]), "{bad} at {i}");
                assert!(!all_finite([&b, &a[i..=i]]), "{bad} alone");
                a[i] = kept;
            }
        }
        // opposite infinities do not cancel
        assert!(!all_finite([&[f64::INFINITY], &[f64::NEG_INFINITY]]));
    }
}
