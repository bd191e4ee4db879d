//! Gives the vendor library its soname, and binds its own functions to themselves:
//! libGLX dlopens it into a process where glvnd's libGL / libOpenGL / libGLX export the
//! same `gl*` and `glX*` names, and a call inside softgl must not go out through their
//! dispatch and back.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGLX_softgl.so.0");
    println!("cargo:rustc-cdylib-link-arg=-Wl,-Bsymbolic-functions");
}
