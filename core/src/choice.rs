//! A closed set of named choices, declared once. The names users write
//! (in files, on command lines) and the integer codes (1, 2, ... in
//! declaration order) all come from one [`Choice`] implementation, and an
//! unknown name or code is an error everywhere, never a default.

/// Implemented by `ControllerKind`, `TankUpdate`, `ForceSensing`, and by the
/// simulation tools' `ForceKind`.
pub trait Choice: Copy + PartialEq + Sized + 'static {
    /// The set's name (an enumeration type of the choices is called this).
    const SET_NAME: &'static str;
    /// What the set chooses.
    const SET_DESCRIPTION: &'static str;
    /// Every choice, in the order of their codes.
    const CHOICES: &'static [Self];

    /// The name users write (scenario files, CLI, enumeration items).
    fn name(self) -> &'static str;
    /// One line on what this choice does.
    fn description(self) -> &'static str;

    /// The integer code, 1-based in declaration order.
    fn code(self) -> i32 {
        Self::CHOICES
            .iter()
            .position(|&c| c == self)
            .expect("every choice is listed") as i32
            + 1
    }

    fn from_code(code: i32) -> Option<Self> {
        code.checked_sub(1)
            .and_then(|i| usize::try_from(i).ok())
            .and_then(|i| Self::CHOICES.get(i))
            .copied()
    }

    fn from_name(name: &str) -> Option<Self> {
        Self::CHOICES.iter().copied().find(|c| c.name() == name)
    }

    /// Every choice's name, in code order.
    fn names() -> impl Iterator<Item = &'static str> {
        Self::CHOICES.iter().map(|c| c.name())
    }

    /// "1 = conventional, 2 = quadratic, ..." for messages.
    fn listing() -> Listing<Self> {
        Listing(core::marker::PhantomData)
    }
}

/// [`Choice::listing`]: every code and name, written on demand.
pub struct Listing<C>(core::marker::PhantomData<C>);

impl<C: Choice> core::fmt::Display for Listing<C> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        for (i, c) in C::CHOICES.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{} = {}", c.code(), c.name())?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::Choice;
    use crate::{ControllerKind, ForceSensing, TankUpdate};
    use std::prelude::rust_2021::*;
    use std::string::ToString;

    fn round_trips<C: Choice + core::fmt::Debug>() {
        for &c in C::CHOICES {
            assert_eq!(C::from_code(c.code()), Some(c));
            assert_eq!(C::from_name(c.name()), Some(c));
            assert!(!c.description().is_empty());
        }
        for bad in [0, -1, C::CHOICES.len() as i32 + 1, i32::MIN, i32::MAX] {
            assert_eq!(C::from_code(bad), None, "{bad}");
        }
        assert_eq!(C::from_name("nonsense"), None);
    }

    #[test]
    fn every_choice_round_trips_and_nothing_else_is_accepted() {
        round_trips::<ControllerKind>();
        round_trips::<TankUpdate>();
        round_trips::<ForceSensing>();
        assert_eq!(
            ControllerKind::listing().to_string(),
            "1 = conventional, 2 = quadratic, 3 = exponential"
        );
    }
}
