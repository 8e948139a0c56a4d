//! Fuzzes the `.vdb` reader: any input must give grids or an error, never a panic,
//! a hang or a huge allocation. Seeds: `fuzz/corpus/reader` (OpenVDB- and oxvdb-written
//! files); crash inputs, once fixed, go to `fuzz/regressions/reader`. Both are replayed
//! by the stable `cargo test --test fuzz_corpus`. Run from the repository root with
//! `make fuzz FUZZ_SECONDS=60` (stable Rust; see mk/fuzz.mk and the README's Fuzzing
//! section).
#![no_main]

use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Write;

use libfuzzer_sys::fuzz_target;

/// The most one allocation may ask for. Inputs are tens of kilobytes, so a request
/// beyond this comes from a size read out of the file and not checked against it.
/// libFuzzer's `-rss_limit_mb` alone would miss it: an untouched allocation costs
/// address space, not resident memory.
const MAX_ALLOCATION: usize = 256 << 20;

/// The system allocator, aborting (a crash libFuzzer records) on a request over
/// [`MAX_ALLOCATION`].
struct Bounded;

impl Bounded {
    fn check(size: usize) {
        if size > MAX_ALLOCATION {
            // Stderr is unbuffered: this writes without allocating.
            let _ = std::io::stderr().write_all(b"fuzz: allocation over MAX_ALLOCATION\n");
            std::process::abort();
        }
    }
}

// SAFETY: every call is passed unchanged to `System`, which upholds `GlobalAlloc`'s
// contract; `check` only reads the size and may abort, it never unwinds.
unsafe impl GlobalAlloc for Bounded {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        Self::check(layout.size());
        // SAFETY: the caller's `layout` contract is `System::alloc`'s.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        Self::check(layout.size());
        // SAFETY: as for `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        Self::check(new_size);
        // SAFETY: the caller's `ptr`, `layout` and `new_size` contract is `System::realloc`'s.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System` through this allocator with `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Bounded = Bounded;

fuzz_target!(|data: &[u8]| {
    let _ = oxvdb::io::validate(data);
});
