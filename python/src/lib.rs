//! robofmu._robofmu, the native half of the Python package: each function converts its
//! arguments, releases the GIL while the library works, and hands back plain values (paths,
//! the record's bytes, JSON text) that `robofmu/__init__.py` turns into what Python users
//! expect. Bad input raises ValueError, a failure RuntimeError, with the library's message.

mod export;
mod inspect;
mod simulate;

use pyo3::prelude::*;

// The master reports the heap allocations of its loop, counted by this allocator (the
// CLI installs the same one).
#[global_allocator]
static ALLOCATOR: robofmu::master::allocation_count::CountingAllocator =
    robofmu::master::allocation_count::CountingAllocator;

#[pymodule]
fn _robofmu(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_function(wrap_pyfunction!(export::export, module)?)?;
    module.add_function(wrap_pyfunction!(simulate::simulate, module)?)?;
    module.add_function(wrap_pyfunction!(inspect::inspect, module)?)?;
    Ok(())
}
