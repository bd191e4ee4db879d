//! GL errors as values. Core methods return [`GlResult`]; the C boundary records the first
//! error of a context until `glGetError` reads it, and prints each one under `SOFTGL_DEBUG=1`.

use crate::enums::*;
use crate::types::GLenum;
use std::borrow::Cow;

/// One GL error: the code the spec names and a sentence saying why, for `SOFTGL_DEBUG`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GlError {
    pub code: GLenum,
    pub reason: Cow<'static, str>,
}

pub type GlResult<T = ()> = Result<T, GlError>;

impl GlError {
    pub fn new(code: GLenum, reason: impl Into<Cow<'static, str>>) -> Self {
        GlError {
            code,
            reason: reason.into(),
        }
    }

    /// The spec's name of the error code.
    pub fn code_name(&self) -> &'static str {
        match self.code {
            GL_INVALID_ENUM => "GL_INVALID_ENUM",
            GL_INVALID_VALUE => "GL_INVALID_VALUE",
            GL_INVALID_OPERATION => "GL_INVALID_OPERATION",
            GL_STACK_OVERFLOW => "GL_STACK_OVERFLOW",
            GL_STACK_UNDERFLOW => "GL_STACK_UNDERFLOW",
            GL_OUT_OF_MEMORY => "GL_OUT_OF_MEMORY",
            _ => "GL error",
        }
    }
}

pub fn invalid_enum(reason: impl Into<Cow<'static, str>>) -> GlError {
    GlError::new(GL_INVALID_ENUM, reason)
}

pub fn invalid_value(reason: impl Into<Cow<'static, str>>) -> GlError {
    GlError::new(GL_INVALID_VALUE, reason)
}

pub fn invalid_operation(reason: impl Into<Cow<'static, str>>) -> GlError {
    GlError::new(GL_INVALID_OPERATION, reason)
}

/// Whether `SOFTGL_DEBUG` asks for each error on stderr.
fn debug_enabled() -> bool {
    static DEBUG: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *DEBUG.get_or_init(|| std::env::var("SOFTGL_DEBUG").is_ok_and(|v| !v.is_empty() && v != "0"))
}

/// Prints `error` of GL function `name` when SOFTGL_DEBUG asks for it. Every error a
/// context records passes here first (the boundary's, and [`super::Context::raise`]).
pub fn report(name: &str, error: &GlError) {
    if debug_enabled() {
        eprintln!("softgl: {name}: {}: {}", error.code_name(), error.reason);
    }
}

/// Prints why window-system function `name` refused a request (OSMesa answering NULL
/// or GL_FALSE), when SOFTGL_DEBUG asks for it.
pub fn note(name: &str, reason: &str) {
    if debug_enabled() {
        eprintln!("softgl: {name}: {reason}");
    }
}

impl From<crate::memory::OutOfMemory> for GlError {
    fn from(_: crate::memory::OutOfMemory) -> Self {
        GlError::new(GL_OUT_OF_MEMORY, "not enough memory for the request")
    }
}

/// `Err(GL_INVALID_ENUM)` naming the argument and its value in hex.
pub fn bad_enum<T>(what: &str, value: GLenum) -> GlResult<T> {
    Err(invalid_enum(format!(
        "{what} 0x{value:04X} is not accepted"
    )))
}
