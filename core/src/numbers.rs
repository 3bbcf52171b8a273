//! Numbers and messages without an allocator: [`Human`] writes an `f64` as a
//! person writes it, and [`Message`] holds a formatted explanation in a fixed
//! buffer, so that errors can say what went wrong in `no_std`.

use core::fmt;

/// Formats an `f64` for a message: plain between 1e-4 and 1e6, scientific
/// outside, always the shortest form that reads back as the same number
/// (`-1`, `20`, `0.25`, `1e15`, `2.5e-7`, `NaN`, `inf`).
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

/// A formatted message of at most [`Message::CAPACITY`] bytes; a longer one
/// is cut at a character boundary and ends with `…`.
#[derive(Clone, Copy)]
pub struct Message {
    buf: [u8; Message::CAPACITY],
    len: usize,
}

impl Message {
    /// Bytes a message holds.
    pub const CAPACITY: usize = 240;

    /// The message `args` formats (`format_args!`).
    pub fn new(args: fmt::Arguments<'_>) -> Self {
        let mut m = Self {
            buf: [0; Self::CAPACITY],
            len: 0,
        };
        if fmt::write(&mut m, args).is_err() {
            // cut: make room for the ellipsis at a character boundary
            let ellipsis = "…".as_bytes();
            let mut end = m.len.min(Self::CAPACITY - ellipsis.len());
            while end > 0 && !m.as_str_up_to(end) {
                end -= 1;
            }
            m.buf[end..end + ellipsis.len()].copy_from_slice(ellipsis);
            m.len = end + ellipsis.len();
        }
        m
    }

    /// The text.
    pub fn as_str(&self) -> &str {
        core::str::from_utf8(&self.buf[..self.len]).unwrap_or("")
    }

    fn as_str_up_to(&self, end: usize) -> bool {
        core::str::from_utf8(&self.buf[..end]).is_ok()
    }
}

impl fmt::Write for Message {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let room = Self::CAPACITY - self.len;
        if s.len() > room {
            let mut take = room;
            while take > 0 && !s.is_char_boundary(take) {
                take -= 1;
            }
            self.buf[self.len..self.len + take].copy_from_slice(&s.as_bytes()[..take]);
            self.len += take;
            return Err(fmt::Error);
        }
        self.buf[self.len..self.len + s.len()].copy_from_slice(s.as_bytes());
        self.len += s.len();
        Ok(())
    }
}

impl fmt::Display for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl fmt::Debug for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

impl PartialEq for Message {
    fn eq(&self, other: &Self) -> bool {
        self.as_str() == other.as_str()
    }
}

/// A [`Message`] from `format!`-style arguments.
#[macro_export]
macro_rules! message {
    ($($arg:tt)*) => {
        $crate::numbers::Message::new(core::format_args!($($arg)*))
    };
}

#[cfg(test)]
mod tests {
    use super::{Human, Message};
    use std::prelude::rust_2021::*;
    use std::string::ToString;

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

    #[test]
    fn a_message_holds_its_text_and_cuts_a_long_one_at_a_character() {
        let m = crate::message!("T_0: must be in [0, {}] J", Human(20.0));
        assert_eq!(m.as_str(), "T_0: must be in [0, 20] J");
        let long = "é".repeat(200);
        let m = crate::message!("{long}");
        assert!(m.as_str().ends_with('…') && m.as_str().len() <= Message::CAPACITY);
        assert!(m.as_str().starts_with("ééé"));
    }
}
