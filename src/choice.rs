//! A closed set of named choices, declared once. The scenario file's strings,
//! the CLI's values, the FMUs' enumeration items and integer codes (1, 2, ...
//! in declaration order) all come from one [`Choice`] implementation, and an
//! unknown name or code is an error everywhere, never a default.

/// Implemented by `ControllerKind`, `TankUpdate` and `ForceKind`.
pub trait Choice: Copy + PartialEq + Sized + 'static {
    /// The set's name (an FMU's enumeration type is called this).
    const SET_NAME: &'static str;
    /// What the set chooses.
    const SET_DESCRIPTION: &'static str;
    /// Every choice, in the order of their codes.
    const CHOICES: &'static [Self];

    /// The name users write (scenario files, CLI, enumeration items).
    fn name(self) -> &'static str;
    /// One line on what this choice does.
    fn description(self) -> &'static str;

    /// The integer code, 1-based in declaration order (FMI enumerations).
    fn code(self) -> i32 {
        Self::CHOICES
            .iter()
            .position(|&c| c == self)
            .expect("every choice is listed") as i32
            + 1
    }

    fn from_code(code: i32) -> Option<Self> {
        usize::try_from(code - 1)
            .ok()
            .and_then(|i| Self::CHOICES.get(i))
            .copied()
    }

    fn from_name(name: &str) -> Option<Self> {
        Self::CHOICES.iter().copied().find(|c| c.name() == name)
    }

    fn names() -> Vec<&'static str> {
        Self::CHOICES.iter().map(|c| c.name()).collect()
    }

    /// "1 = conventional, 2 = quadratic, ..." for messages.
    fn listing() -> String {
        Self::CHOICES
            .iter()
            .map(|c| format!("{} = {}", c.code(), c.name()))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::Choice;
    use crate::control::{ControllerKind, TankUpdate};
    use crate::scenario::ForceKind;

    fn round_trips<C: Choice + std::fmt::Debug>() {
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
        round_trips::<ForceKind>();
        assert_eq!(
            ControllerKind::listing(),
            "1 = conventional, 2 = quadratic, 3 = exponential"
        );
    }
}
