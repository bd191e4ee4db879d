//! The C types of `<GL/glx.h>`. The Xlib ones (`Display`, `XVisualInfo`, `XID`, `Bool`,
//! `Window`, `Pixmap`, `Font`) come from `<X11/Xlib.h>` in C and are not redeclared by
//! softgl's header; the GLX ones are declared as Mesa's `glx.h` declares them.
#![allow(non_camel_case_types)]

use std::ffi::{c_int, c_ulong};

pub use x11_dl::xlib::{Display, XVisualInfo};

/// Xlib's `Bool` (an `int`).
pub type Bool = c_int;
pub type XID = c_ulong;
pub type Window = XID;
pub type Pixmap = XID;
pub type Font = XID;

pub type GLXPixmap = XID;
pub type GLXDrawable = XID;
pub type GLXFBConfigID = XID;
pub type GLXContextID = XID;
pub type GLXWindow = XID;
pub type GLXPbuffer = XID;

/// A GLX context as C sees it: an opaque pointer (see `context::GlxContext`).
pub type GLXContext = *mut __GLXcontextRec;
/// A frame-buffer configuration as C sees it: an opaque pointer (see `config::Config`).
pub type GLXFBConfig = *mut __GLXFBConfigRec;

/// What glXGetProcAddress returns.
pub type __GLXextFuncPtr = Option<unsafe extern "C" fn()>;

pub use super::config::__GLXFBConfigRec;
pub use super::context::__GLXcontextRec;
