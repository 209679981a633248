//! The C arguments of FMI calls: arrays, strings and null pointers.

use super::instance::{CallResult, Failure, Instance};
use super::logger::Importer;
use crate::model::input_limits::MAX_NAME_BYTES;
use std::ffi::{CStr, c_char};

/// A slice from a C array, `None` when the pointer is null but elements are promised.
///
/// # Safety
/// A non-null `ptr` points to `n` elements.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller promises n elements.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// # Safety
/// A non-null `ptr` points to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller promises n writable elements.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

pub fn null_argument(what: &str) -> CallResult {
    Err(Failure::error(format!("{what} is a null pointer")))
}

/// # Safety
/// A non-null `s` is a NUL-terminated string.
pub unsafe fn string(s: *const c_char) -> Option<String> {
    // SAFETY: as promised by the caller.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}

/// An instance name the logger may repeat in every message: at most
/// [`MAX_NAME_BYTES`], else the message that refuses it.
pub fn instance_name_error(name: &str) -> Option<String> {
    (name.len() > MAX_NAME_BYTES).then(|| {
        format!(
            "instanceName is {} bytes long; an instance name may have at most {MAX_NAME_BYTES} bytes",
            name.len()
        )
    })
}

/// `name` cut to at most [`MAX_NAME_BYTES`], at a character boundary.
pub fn shortened(name: &str) -> &str {
    let mut end = name.len().min(MAX_NAME_BYTES);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    &name[..end]
}

/// The category names of a SetDebugLogging call, to hand to [`Instance::set_debug_logging`].
///
/// # Safety
/// A non-null `categories` holds `n` C strings.
pub unsafe fn set_debug_logging<I: Importer>(
    inst: &mut Instance<I>,
    logging_on: bool,
    n: usize,
    categories: *const *const c_char,
) -> CallResult {
    // SAFETY: n category strings.
    let Some(list) = (unsafe { slice(categories, n) }) else {
        return null_argument("categories");
    };
    // SAFETY: each a C string.
    let names: Option<Vec<String>> = list.iter().map(|&s| unsafe { string(s) }).collect();
    let Some(names) = names else {
        return null_argument("a category name");
    };
    inst.set_debug_logging(logging_on, &names)
}
