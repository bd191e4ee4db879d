//! `libGL.so.1`: every GL entry point of softgl (the `extern "C"` functions live in
//! `softgl::abi`; linking the crate in is what exports them).
#![allow(non_snake_case)]
pub use softgl::abi;
