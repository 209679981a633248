//! The FMU-state functions of both FMI versions, over the raw `FMUstate` pointers the
//! importer holds: each points to a [`Snapshot`] this library allocated.

use super::c_args::{null_argument, slice, slice_mut};
use super::instance::{CallResult, Failure, Instance};
use super::logger::Importer;
use super::snapshot::Snapshot;
use super::status::Status;
use std::ffi::c_void;

/// # Safety
/// A non-null `state` is a writable slot holding null or a state this library made.
pub unsafe fn get_fmu_state<I: Importer>(inst: &mut Instance<I>, state: *mut *mut c_void) -> CallResult {
    if state.is_null() {
        return null_argument("FMUstate");
    }
    // SAFETY: a writable FMUstate slot; non-null contents are a snapshot we made.
    unsafe {
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(inst.snapshot())) as *mut c_void;
        } else {
            inst.snapshot_into(&mut *(*state as *mut Snapshot));
        }
    }
    Ok(Status::Ok)
}

/// # Safety
/// A non-null `state` is a state this library made.
pub unsafe fn set_fmu_state<I: Importer>(inst: &mut Instance<I>, state: *mut c_void) -> CallResult {
    if state.is_null() {
        return null_argument("FMUstate");
    }
    // SAFETY: an FMUstate made by GetFMUstate or DeSerializeFMUstate.
    inst.restore(unsafe { &*(state as *const Snapshot) })
}

/// # Safety
/// A non-null `state` is a slot holding null or a state this library made.
pub unsafe fn free_fmu_state(state: *mut *mut c_void) -> CallResult {
    // SAFETY: a slot holding null or a snapshot this library allocated.
    unsafe {
        if !state.is_null() && !(*state).is_null() {
            drop(Box::from_raw(*state as *mut Snapshot));
            *state = std::ptr::null_mut();
        }
    }
    Ok(Status::Ok)
}

/// # Safety
/// A non-null `state` is a state this library made; a non-null `size` is writable.
pub unsafe fn serialized_fmu_state_size(state: *mut c_void, size: *mut usize) -> CallResult {
    if state.is_null() || size.is_null() {
        return null_argument("FMUstate or size");
    }
    // SAFETY: a snapshot this library made, and a writable size.
    unsafe { *size = (*(state as *const Snapshot)).serialized_size() };
    Ok(Status::Ok)
}

/// # Safety
/// A non-null `state` is a state this library made; a non-null `bytes` holds `size`
/// writable bytes.
pub unsafe fn serialize_fmu_state(state: *mut c_void, bytes: *mut u8, size: usize) -> CallResult {
    if state.is_null() {
        return null_argument("FMUstate");
    }
    // SAFETY: size writable bytes, and a snapshot this library made.
    let Some(out) = (unsafe { slice_mut(bytes, size) }) else {
        return null_argument("serializedState");
    };
    unsafe { &*(state as *const Snapshot) }
        .serialize(out)
        .map(|()| Status::Ok)
        .map_err(Failure::error)
}

/// # Safety
/// A non-null `bytes` holds `size` bytes; a non-null `state` is a writable slot holding
/// null or a state this library made.
pub unsafe fn deserialize_fmu_state<I: Importer>(
    inst: &mut Instance<I>,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> CallResult {
    // SAFETY: size readable bytes.
    let Some(input) = (unsafe { slice(bytes, size) }) else {
        return null_argument("serializedState");
    };
    if state.is_null() {
        return null_argument("FMUstate");
    }
    let mut snapshot = inst.blank_snapshot();
    snapshot.deserialize(input).map_err(Failure::error)?;
    inst.check_snapshot(&snapshot)?;
    // SAFETY: a writable FMUstate slot; a non-null one holds a snapshot we made.
    unsafe {
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(snapshot)) as *mut c_void;
        } else {
            *(*state as *mut Snapshot) = snapshot;
        }
    }
    Ok(Status::Ok)
}

/// The six FMU-state functions of one FMI version, each a delegation to the function
/// of this module of the same purpose; `$byte` is the version's byte type.
macro_rules! fmu_state_functions {
    ($importer:ty, $byte:ty, $get:ident, $set:ident, $free:ident, $size:ident, $serialize:ident, $deserialize:ident) => {
        /// # Safety
        /// The FMI calling conventions.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: *mut std::ffi::c_void,
            state: *mut *mut std::ffi::c_void,
        ) -> $crate::fmi_core::Status {
            use $crate::fmi_core::{Call, get_fmu_state, with_instance};
            // SAFETY: as the importer promises.
            with_instance::<$importer>(c, stringify!($get), Call::FmuState, |inst| unsafe {
                get_fmu_state(inst, state)
            })
        }

        /// # Safety
        /// The FMI calling conventions.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: *mut std::ffi::c_void,
            state: *mut std::ffi::c_void,
        ) -> $crate::fmi_core::Status {
            use $crate::fmi_core::{Call, set_fmu_state, with_instance};
            // SAFETY: as the importer promises.
            with_instance::<$importer>(c, stringify!($set), Call::FmuState, |inst| unsafe {
                set_fmu_state(inst, state)
            })
        }

        /// # Safety
        /// The FMI calling conventions.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $free(
            c: *mut std::ffi::c_void,
            state: *mut *mut std::ffi::c_void,
        ) -> $crate::fmi_core::Status {
            use $crate::fmi_core::{Call, free_fmu_state, with_instance};
            // SAFETY: as the importer promises.
            with_instance::<$importer>(c, stringify!($free), Call::FmuState, |_| unsafe {
                free_fmu_state(state)
            })
        }

        /// # Safety
        /// The FMI calling conventions.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $size(
            c: *mut std::ffi::c_void,
            state: *mut std::ffi::c_void,
            size: *mut usize,
        ) -> $crate::fmi_core::Status {
            use $crate::fmi_core::{Call, serialized_fmu_state_size, with_instance};
            // SAFETY: as the importer promises.
            with_instance::<$importer>(c, stringify!($size), Call::FmuState, |_| unsafe {
                serialized_fmu_state_size(state, size)
            })
        }

        /// # Safety
        /// The FMI calling conventions.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $serialize(
            c: *mut std::ffi::c_void,
            state: *mut std::ffi::c_void,
            bytes: *mut $byte,
            size: usize,
        ) -> $crate::fmi_core::Status {
            use $crate::fmi_core::{Call, serialize_fmu_state, with_instance};
            // SAFETY: as the importer promises.
            with_instance::<$importer>(c, stringify!($serialize), Call::FmuState, |_| unsafe {
                serialize_fmu_state(state, bytes as *mut u8, size)
            })
        }

        /// # Safety
        /// The FMI calling conventions.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $deserialize(
            c: *mut std::ffi::c_void,
            bytes: *const $byte,
            size: usize,
            state: *mut *mut std::ffi::c_void,
        ) -> $crate::fmi_core::Status {
            use $crate::fmi_core::{Call, deserialize_fmu_state, with_instance};
            // SAFETY: as the importer promises.
            with_instance::<$importer>(c, stringify!($deserialize), Call::FmuState, |inst| unsafe {
                deserialize_fmu_state(inst, bytes as *const u8, size, state)
            })
        }
    };
}

pub(crate) use fmu_state_functions;
