//! What every FMI call does around its work, whichever version: a null or
//! foreign instance pointer is an error, a panic becomes a fatal status
//! (never an unwind into the host), and an error leaves the instance in the
//! error state (FMI 2.0 2.1.3, FMI 3.0 2.2.3: only a reset or restoring an
//! FMU state leads out).

use crate::instance::{Instance, Phase, MAGIC};
use crate::status::{Failure, Outcome, Status};
use std::ffi::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Reads the magic number of the instance `c` points to, through the raw
/// pointer: no reference to it exists before it is known to be ours.
///
/// # Safety
/// `c` is non-null and points to readable memory at least as large as an
/// [`Instance`]'s header (an instance this library made, alive or freed while
/// the allocator keeps the memory).
unsafe fn magic(c: *mut Instance) -> u64 {
    // SAFETY: as the caller promises; `addr_of!` forms no reference
    unsafe { std::ptr::addr_of!((*c).magic).read() }
}

/// Runs `f` on the instance behind `c`: a null or foreign pointer is an
/// error, a panic is fatal, and a failure puts the instance in the error
/// state.
///
/// # Safety
/// `c` is null or a pointer this library's instantiate returned (the magic
/// number then tells a freed or foreign one, while its memory is readable);
/// nothing else uses the instance during the call.
pub unsafe fn with(c: *mut c_void, f: impl FnOnce(&mut Instance) -> Outcome<Status>) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let c = c as *mut Instance;
    // SAFETY: non-null, and readable as the caller promises
    if unsafe { magic(c) } != MAGIC {
        return Status::Error;
    }
    // SAFETY: one of ours, alive (the magic number is cleared on free), and
    // used by nothing else during the call
    let inst = unsafe { &mut *c };
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(Ok(s)) => s,
        Ok(Err(Failure(s))) => {
            if s == Status::Error && inst.phase != Phase::Fatal {
                inst.phase = Phase::Error;
            }
            if s == Status::Fatal {
                inst.phase = Phase::Fatal;
            }
            s
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            inst.phase = Phase::Fatal;
            inst.log(
                Status::Fatal,
                "logStatusError",
                &format!("internal error (this is a bug): {what}"),
            );
            Status::Fatal
        }
    }
}

/// As [`with`], for calls whose success is plain OK.
///
/// # Safety
/// As [`with`].
pub unsafe fn with_ok(c: *mut c_void, f: impl FnOnce(&mut Instance) -> Outcome) -> Status {
    // SAFETY: as the caller promises
    unsafe { with(c, |i| f(i).map(|()| Status::Ok)) }
}

/// Frees what `instantiate` boxed; a null, foreign or already freed pointer
/// is ignored, and a panic in a drop is contained.
///
/// # Safety
/// As [`with`]; after the call `c` is dangling.
pub unsafe fn free(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let c = c as *mut Instance;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: non-null and readable, as the caller promises
        if unsafe { magic(c) } != MAGIC {
            return;
        }
        // SAFETY: one of ours (checked by the magic number), boxed by instantiate
        unsafe {
            // a second free, or use after free, is then refused (while the memory lasts)
            std::ptr::addr_of_mut!((*c).magic).write(0);
            drop(Box::from_raw(c));
        }
    }));
}

/// The `n` elements behind `p`, an empty slice for `n == 0`; `None` when `p`
/// is null with `n > 0`.
///
/// # Safety
/// A non-null `p` points to `n` valid elements for the call's duration.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as the caller promises
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// As [`slice`], writable.
///
/// # Safety
/// A non-null `p` points to `n` valid, writable elements, aliased by nothing else.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as the caller promises
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// The string behind `p`, `None` for null or non-UTF-8.
///
/// # Safety
/// A non-null `p` is NUL-terminated.
pub unsafe fn c_str<'a>(p: *const std::ffi::c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the standards require NUL-terminated strings
        unsafe { std::ffi::CStr::from_ptr(p) }.to_str().ok()
    }
}

/// A message as a C string, NULs replaced (a message is data, never truncated).
pub fn c_string(s: &str) -> std::ffi::CString {
    std::ffi::CString::new(s.replace('\0', "\u{FFFD}")).expect("NULs replaced")
}

/// The `n` category names behind `categories` (FMI 2.0 and 3.0 alike).
///
/// # Safety
/// A non-null `categories` points to `n` pointers, each null or NUL-terminated.
pub unsafe fn category_names(
    i: &Instance,
    function: &str,
    n: usize,
    categories: *const *const c_char,
) -> Outcome<Vec<String>> {
    let Some(pointers) = (unsafe { slice(categories, n) }) else {
        return Err(i.fail(
            function,
            format!("categories is null with nCategories = {n}"),
        ));
    };
    pointers
        .iter()
        .enumerate()
        .map(|(k, &p)| {
            unsafe { c_str(p) }
                .map(str::to_string)
                .ok_or_else(|| i.fail(function, format!("category {k} is null or not UTF-8")))
        })
        .collect()
}
