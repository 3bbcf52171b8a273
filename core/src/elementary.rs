//! The elementary functions the models use, from the `libm` crate (a Rust
//! port of musl's libm) instead of the platform's C library. Rust's `f64::sin`
//! and `f64::exp` call the C library, and glibc, Windows' CRT and Apple's libm
//! round some results differently in the last bit (measured: the scenario's
//! `D_v` differed by one ulp under Wine at t = 0.151 s). With these, every
//! platform computes the same bits (the workspace's platform tests check the
//! shipped libraries).

pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin x, cos x)`.
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// `exp(x) - 1`, accurate near 0.
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

/// The square root (correctly rounded, as IEEE 754 requires everywhere).
pub fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

/// The angle of `(x, y)`: `atan2(y, x)`.
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}
