//! Numbers in messages, written as a person writes them: `-1`, `20`, `0.25`,
//! `1e15`, `2.5e-7`, `NaN`, `inf`; never `-1e0` or `1000000000000000`.

use std::fmt;

/// Formats an `f64` for a message: plain between 1e-4 and 1e6, scientific
/// outside, always the shortest form that reads back as the same number.
#[derive(Clone, Copy, Debug)]
pub struct Human(pub f64);

impl fmt::Display for Human {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        if !x.is_finite() || x == 0.0 || (1e-4..1e6).contains(&a) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Human;

    #[test]
    fn as_a_person_writes_them() {
        let cases = [
            (-1.0, "-1"),
            (20.0, "20"),
            (0.25, "0.25"),
            (1e15, "1e15"),
            (-1e308, "-1e308"),
            (2.5e-7, "2.5e-7"),
            (0.0, "0"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
            (1.5345718125308178e15, "1.5345718125308178e15"),
            (123456.5, "123456.5"),
        ];
        for (x, want) in cases {
            assert_eq!(Human(x).to_string(), want);
        }
    }
}
