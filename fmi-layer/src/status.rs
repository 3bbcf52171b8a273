//! What a call returns, whichever FMI version serves it. The front ends
//! turn [`Status`] into `fmi2Status` / `fmi3Status`; everything behind them
//! returns [`Outcome`] and uses `?`.

/// A call's result, the five values FMI 2.0 and 3.0 share.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// A call that failed. It has been logged through the importer's logger
/// already (so the front end only converts it), and its status is
/// [`Status::Error`] or [`Status::Fatal`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Failure(pub Status);

/// `Ok(value)`, or a logged [`Failure`].
pub type Outcome<T = ()> = Result<T, Failure>;

/// Where an instance's messages go: the importer's callback, wrapped by the
/// front end that instantiated it.
pub trait Logger {
    /// One message; `category` is one of [`crate::LOG_CATEGORIES`].
    fn log(&self, status: Status, category: &str, message: &str);
}
