//! Gives the shared library the soname programs link against.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");
}
