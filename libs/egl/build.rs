//! Gives the vendor library its soname, and binds its own functions to themselves:
//! libEGL dlopens it beside libOpenGL / libGL, which export the same GL names, and a
//! call inside softgl must not go out through their dispatch and back.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libEGL_softgl.so.0");
    println!("cargo:rustc-cdylib-link-arg=-Wl,-Bsymbolic-functions");
}
