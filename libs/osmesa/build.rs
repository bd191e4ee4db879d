//! Gives the shared library the soname programs link against.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libOSMesa.so.8");
}
