//! cargo-fuzz target: bytes decoded into GL calls through the C entry points
//! (see `fuzz/common/gl_calls.rs` for the decoder and the invariants).
//!
//! Run: `cargo +nightly fuzz run gl_calls fuzz/corpus/gl_calls -- -max_total_time=60`
//! from the repository root. libFuzzer's panic hook aborts on any panic, also
//! one the library would catch at its C boundary, so such panics are found too.

#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../common/gl_calls.rs"]
mod gl_calls;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = gl_calls::run(data) {
        panic!("invariant violated: {e}");
    }
});
