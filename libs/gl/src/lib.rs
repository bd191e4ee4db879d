//! `libGL.so.1`: every GL entry point of softgl (the `extern "C"` functions live in
//! `softgl::abi`; linking the crate in is what exports them), plus GLX 1.4 over Xlib
//! ([`glx`]), so windowed programs (GLUT, glxgears-style Xlib programs) run on softgl.
#![allow(non_snake_case)]
pub use softgl::abi;

pub mod glx;
