//! Gives the shared library the soname programs link against. (`rustc-link-arg`, not
//! `rustc-cdylib-link-arg`: Cargo passes a dependency's cdylib link arguments on to the
//! cdylibs that depend on it, and libs/glx links this crate's rlib; the only other
//! target linked here is the unit-test binary, which takes the soname harmlessly.)
fn main() {
    println!("cargo:rustc-link-arg=-Wl,-soname,libGL.so.1");
}
