//! What the two C front ends share. FMI 2.0 and 3.0 number the five
//! statuses alike (both `c_uint`: OK 0 … Fatal 4) and both pass an instance
//! as `*mut c_void`, so running a call, converting its status and refusing a
//! capability the XML declares false are written once, here.

use crate::guard;
use crate::instance::Instance;
use crate::status::{Outcome, Status};
use fmi_sys::fmi2::{
    fmi2Status, fmi2Status_fmi2Discard, fmi2Status_fmi2Error, fmi2Status_fmi2Fatal,
    fmi2Status_fmi2OK, fmi2Status_fmi2Warning,
};
use fmi_sys::fmi3::{
    fmi3Status, fmi3Status_fmi3Discard, fmi3Status_fmi3Error, fmi3Status_fmi3Fatal,
    fmi3Status_fmi3OK, fmi3Status_fmi3Warning,
};
use std::ffi::c_void;

// the two versions' codes are the same numbers of the same type
const _: () = assert!(
    fmi2Status_fmi2OK == fmi3Status_fmi3OK
        && fmi2Status_fmi2Warning == fmi3Status_fmi3Warning
        && fmi2Status_fmi2Discard == fmi3Status_fmi3Discard
        && fmi2Status_fmi2Error == fmi3Status_fmi3Error
        && fmi2Status_fmi2Fatal == fmi3Status_fmi3Fatal
);
const _: fn(fmi2Status) -> fmi3Status = |s| s;

/// The status code of `s`, for either version.
#[doc(hidden)]
pub fn status(s: Status) -> fmi3Status {
    match s {
        Status::Ok => fmi3Status_fmi3OK,
        Status::Warning => fmi3Status_fmi3Warning,
        Status::Discard => fmi3Status_fmi3Discard,
        Status::Error => fmi3Status_fmi3Error,
        Status::Fatal => fmi3Status_fmi3Fatal,
    }
}

/// Runs `f` on the instance `c` (see [`guard::with`]) and returns its status.
///
/// # Safety
/// `c` is null or an instance this library made.
#[doc(hidden)]
pub unsafe fn with(c: *mut c_void, f: impl FnOnce(&mut Instance) -> Outcome) -> fmi3Status {
    // SAFETY: as the caller promises
    status(unsafe { guard::with_ok(c, f) })
}

/// A capability the XML declares false: always an error, with why.
///
/// # Safety
/// `c` is null or an instance this library made (see [`guard::with`]).
#[doc(hidden)]
pub unsafe fn not_provided(
    c: *mut c_void,
    function: &'static str,
    why: &'static str,
) -> fmi3Status {
    // SAFETY: as the caller promises
    unsafe { with(c, |i| Err(i.fail(function, why))) }
}
