//! Gives the shared object a SONAME (`libgl_lite.so`), so programs linked with
//! `-lgl_lite` record its name and find it through `LD_LIBRARY_PATH`.

fn main() {
    if std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default() == "linux" {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libgl_lite.so");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
