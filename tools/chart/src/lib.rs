//! Speed against accuracy of gl_lite's lighting methods (issue 7): renders a fixed set of lit
//! scenes (C programs in `scenes/`) with every `GL_LITE_LIGHTING` method and with Mesa's
//! llvmpipe and softpipe, times them, and measures two errors: the conformance error against
//! llvmpipe's image of the same program, and the physical error against an analytic f64 ground
//! truth ([`truth`]) over the pixels both cover, with the silhouette (coverage) mismatch reported
//! beside it ([`metrics::physical`]). `cargo run --release -p chart` writes
//! `target/chart/speed_vs_accuracy.png` and `.csv`; see `README.md` beside this crate.

pub mod harness;
pub mod metrics;
pub mod params;
pub mod plot;
pub mod ppm;
pub mod run;
pub mod scenes;
pub mod truth;

/// The conformance harness's compile-and-run helpers, shared rather than copied.
#[path = "../../../tests/conformance/process.rs"]
#[allow(dead_code)]
pub mod process;
