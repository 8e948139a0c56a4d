//! Gives the shared library its soname, so that programs linked against
//! `liboxvdb.so` load `liboxvdb.so.0` (the name `make install` puts it under).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        let major = std::env::var("CARGO_PKG_VERSION_MAJOR").unwrap_or_else(|_| "0".into());
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,liboxvdb.so.{major}");
    }
}
