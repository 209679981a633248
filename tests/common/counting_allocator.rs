//! A global allocator that counts allocations and the bytes held, for the
//! zero-allocation and memory tests: `#[global_allocator] static GLOBAL: Counting =
//! Counting;` in the test binary.

#![allow(dead_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

pub struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
static HELD: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

/// Allocations (and reallocations) so far in this process.
pub fn allocations() -> usize {
    ALLOCATIONS.load(Ordering::SeqCst)
}

/// The heap bytes held now.
pub fn held_bytes() -> usize {
    HELD.load(Ordering::SeqCst)
}

/// Starts a new peak: from now on, [`peak_bytes`] is the most held at once.
pub fn reset_peak() {
    PEAK.store(HELD.load(Ordering::SeqCst), Ordering::SeqCst);
}

/// The most heap bytes held at once since [`reset_peak`].
pub fn peak_bytes() -> usize {
    PEAK.load(Ordering::SeqCst)
}

fn hold(bytes: usize) {
    let held = HELD.fetch_add(bytes, Ordering::SeqCst) + bytes;
    PEAK.fetch_max(held, Ordering::SeqCst);
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        hold(layout.size());
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        HELD.fetch_sub(layout.size(), Ordering::SeqCst);
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        HELD.fetch_sub(layout.size(), Ordering::SeqCst);
        hold(size);
        unsafe { System.realloc(ptr, layout, size) }
    }
}
