//! The constants of `<GL/glx.h>` (GLX 1.0 to 1.4), with the values and spelling of the
//! GLX 1.4 specification and Mesa's header. Extension constants (`GLX_CONTEXT_*_ARB`,
//! `GLX_SWAP_INTERVAL_EXT`) are crate-private here: programs take them from the system's
//! `<GL/glxext.h>`, which softgl's `glx.h` includes as Mesa's does.
use std::ffi::{c_int, c_uint};

pub const GLX_USE_GL: c_int = 1;
pub const GLX_BUFFER_SIZE: c_int = 2;
pub const GLX_LEVEL: c_int = 3;
pub const GLX_RGBA: c_int = 4;
pub const GLX_DOUBLEBUFFER: c_int = 5;
pub const GLX_STEREO: c_int = 6;
pub const GLX_AUX_BUFFERS: c_int = 7;
pub const GLX_RED_SIZE: c_int = 8;
pub const GLX_GREEN_SIZE: c_int = 9;
pub const GLX_BLUE_SIZE: c_int = 10;
pub const GLX_ALPHA_SIZE: c_int = 11;
pub const GLX_DEPTH_SIZE: c_int = 12;
pub const GLX_STENCIL_SIZE: c_int = 13;
pub const GLX_ACCUM_RED_SIZE: c_int = 14;
pub const GLX_ACCUM_GREEN_SIZE: c_int = 15;
pub const GLX_ACCUM_BLUE_SIZE: c_int = 16;
pub const GLX_ACCUM_ALPHA_SIZE: c_int = 17;

pub const GLX_BAD_SCREEN: c_int = 1;
pub const GLX_BAD_ATTRIBUTE: c_int = 2;
pub const GLX_NO_EXTENSION: c_int = 3;
pub const GLX_BAD_VISUAL: c_int = 4;
pub const GLX_BAD_CONTEXT: c_int = 5;
pub const GLX_BAD_VALUE: c_int = 6;
pub const GLX_BAD_ENUM: c_int = 7;

pub const GLX_VENDOR: c_int = 1;
pub const GLX_VERSION: c_int = 2;
pub const GLX_EXTENSIONS: c_int = 3;

pub const GLX_CONFIG_CAVEAT: c_int = 0x20;
pub const GLX_DONT_CARE: c_uint = 0xFFFFFFFF;
pub const GLX_X_VISUAL_TYPE: c_int = 0x22;
pub const GLX_TRANSPARENT_TYPE: c_int = 0x23;
pub const GLX_TRANSPARENT_INDEX_VALUE: c_int = 0x24;
pub const GLX_TRANSPARENT_RED_VALUE: c_int = 0x25;
pub const GLX_TRANSPARENT_GREEN_VALUE: c_int = 0x26;
pub const GLX_TRANSPARENT_BLUE_VALUE: c_int = 0x27;
pub const GLX_TRANSPARENT_ALPHA_VALUE: c_int = 0x28;
pub const GLX_WINDOW_BIT: c_int = 0x00000001;
pub const GLX_PIXMAP_BIT: c_int = 0x00000002;
pub const GLX_PBUFFER_BIT: c_int = 0x00000004;
pub const GLX_AUX_BUFFERS_BIT: c_int = 0x00000010;
pub const GLX_FRONT_LEFT_BUFFER_BIT: c_int = 0x00000001;
pub const GLX_FRONT_RIGHT_BUFFER_BIT: c_int = 0x00000002;
pub const GLX_BACK_LEFT_BUFFER_BIT: c_int = 0x00000004;
pub const GLX_BACK_RIGHT_BUFFER_BIT: c_int = 0x00000008;
pub const GLX_DEPTH_BUFFER_BIT: c_int = 0x00000020;
pub const GLX_STENCIL_BUFFER_BIT: c_int = 0x00000040;
pub const GLX_ACCUM_BUFFER_BIT: c_int = 0x00000080;
pub const GLX_NONE: c_int = 0x8000;
pub const GLX_SLOW_CONFIG: c_int = 0x8001;
pub const GLX_TRUE_COLOR: c_int = 0x8002;
pub const GLX_DIRECT_COLOR: c_int = 0x8003;
pub const GLX_PSEUDO_COLOR: c_int = 0x8004;
pub const GLX_STATIC_COLOR: c_int = 0x8005;
pub const GLX_GRAY_SCALE: c_int = 0x8006;
pub const GLX_STATIC_GRAY: c_int = 0x8007;
pub const GLX_TRANSPARENT_RGB: c_int = 0x8008;
pub const GLX_TRANSPARENT_INDEX: c_int = 0x8009;
pub const GLX_VISUAL_ID: c_int = 0x800B;
pub const GLX_SCREEN: c_int = 0x800C;
pub const GLX_NON_CONFORMANT_CONFIG: c_int = 0x800D;
pub const GLX_DRAWABLE_TYPE: c_int = 0x8010;
pub const GLX_RENDER_TYPE: c_int = 0x8011;
pub const GLX_X_RENDERABLE: c_int = 0x8012;
pub const GLX_FBCONFIG_ID: c_int = 0x8013;
pub const GLX_RGBA_TYPE: c_int = 0x8014;
pub const GLX_COLOR_INDEX_TYPE: c_int = 0x8015;
pub const GLX_MAX_PBUFFER_WIDTH: c_int = 0x8016;
pub const GLX_MAX_PBUFFER_HEIGHT: c_int = 0x8017;
pub const GLX_MAX_PBUFFER_PIXELS: c_int = 0x8018;
pub const GLX_PRESERVED_CONTENTS: c_int = 0x801B;
pub const GLX_LARGEST_PBUFFER: c_int = 0x801C;
pub const GLX_WIDTH: c_int = 0x801D;
pub const GLX_HEIGHT: c_int = 0x801E;
pub const GLX_EVENT_MASK: c_int = 0x801F;
pub const GLX_DAMAGED: c_int = 0x8020;
pub const GLX_SAVED: c_int = 0x8021;
pub const GLX_WINDOW: c_int = 0x8022;
pub const GLX_PBUFFER: c_int = 0x8023;
pub const GLX_PBUFFER_HEIGHT: c_int = 0x8040;
pub const GLX_PBUFFER_WIDTH: c_int = 0x8041;
pub const GLX_RGBA_BIT: c_int = 0x00000001;
pub const GLX_COLOR_INDEX_BIT: c_int = 0x00000002;
pub const GLX_PBUFFER_CLOBBER_MASK: c_int = 0x08000000;
pub const GLX_SAMPLE_BUFFERS: c_int = 0x186a0;
pub const GLX_SAMPLES: c_int = 0x186a1;

// GLX_ARB_create_context, GLX_ARB_create_context_profile, GLX_EXT_swap_control.
pub(crate) const GLX_CONTEXT_DEBUG_BIT_ARB: c_int = 0x00000001;
pub(crate) const GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB: c_int = 0x00000002;
pub(crate) const GLX_CONTEXT_MAJOR_VERSION_ARB: c_int = 0x2091;
pub(crate) const GLX_CONTEXT_MINOR_VERSION_ARB: c_int = 0x2092;
pub(crate) const GLX_CONTEXT_FLAGS_ARB: c_int = 0x2094;
pub(crate) const GLX_CONTEXT_CORE_PROFILE_BIT_ARB: c_int = 0x00000001;
pub(crate) const GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB: c_int = 0x00000002;
pub(crate) const GLX_CONTEXT_PROFILE_MASK_ARB: c_int = 0x9126;
pub(crate) const GLX_SWAP_INTERVAL_EXT: c_int = 0x20F1;
pub(crate) const GLX_MAX_SWAP_INTERVAL_EXT: c_int = 0x20F2;
