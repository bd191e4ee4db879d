//! Pixel transfer between the framebuffer and client memory: `glReadPixels` packing
//! (OpenGL 1.5 §4.3.2, with the client-memory layout of §3.6.4 and the
//! `glPixelStore` parameters of §3.6.1).
//!
//! The module is self-contained (no other softgl module is used), so it can be tested on
//! its own:
//!
//! - [`format`](mod@format): which `format`/`type` pairs exist and which GL error a bad
//!   pair raises;
//! - [`layout`](mod@layout): where each row and pixel goes in client memory (row length,
//!   alignment, skips), computed with checked arithmetic;
//! - [`pack`](mod@pack): the conversions from framebuffer values to each client type, and
//!   the row writers (one generic writer for every element type; a row `memcpy` for
//!   `GL_RGBA`/`GL_UNSIGNED_BYTE`).
//! - [`unpack`](mod@unpack): `glDrawPixels` / `glBitmap` images to fragment values, with
//!   the conversions Mesa 22.3 llvmpipe applies.
//!
//! Why the numbers are Mesa's: softgl is diffed against Mesa 22.3's OSMesa (see DESIGN.md).
//! Mesa's `glReadPixels` does not use the GL 1.x table 2.9 formulas everywhere: colour goes
//! through exact integer rescaling, luminance and depth through float with Mesa's own
//! rounding. Every rule in [`pack`](mod@pack) was checked against the real library, byte
//! for byte, over the cases in `testdata/mesa_readpixels.txt` (how that file was made is
//! written at its top); `tests.rs` replays them.

pub mod format;
pub mod layout;
pub mod pack;
pub mod transfer;
pub mod unpack;

#[cfg(test)]
mod tests;

pub use pack::{pack, packed_size};

/// GL enum values this module needs, from the Khronos registry (`gl.xml`).
// The lead will switch these to the crate's generated enums module.
pub(crate) mod gl {
    pub const COLOR_INDEX: u32 = 0x1900;
    pub const STENCIL_INDEX: u32 = 0x1901;
    pub const DEPTH_COMPONENT: u32 = 0x1902;
    pub const RED: u32 = 0x1903;
    pub const GREEN: u32 = 0x1904;
    pub const BLUE: u32 = 0x1905;
    pub const ALPHA: u32 = 0x1906;
    pub const RGB: u32 = 0x1907;
    pub const RGBA: u32 = 0x1908;
    pub const LUMINANCE: u32 = 0x1909;
    pub const LUMINANCE_ALPHA: u32 = 0x190A;
    pub const BGR: u32 = 0x80E0;
    pub const BGRA: u32 = 0x80E1;
    pub const DEPTH_STENCIL: u32 = 0x84F9;

    pub const BYTE: u32 = 0x1400;
    pub const UNSIGNED_BYTE: u32 = 0x1401;
    pub const SHORT: u32 = 0x1402;
    pub const UNSIGNED_SHORT: u32 = 0x1403;
    pub const INT: u32 = 0x1404;
    pub const UNSIGNED_INT: u32 = 0x1405;
    pub const FLOAT: u32 = 0x1406;
    pub const BITMAP: u32 = 0x1A00;
    pub const UNSIGNED_BYTE_3_3_2: u32 = 0x8032;
    pub const UNSIGNED_BYTE_2_3_3_REV: u32 = 0x8362;
    pub const UNSIGNED_SHORT_5_6_5: u32 = 0x8363;
    pub const UNSIGNED_SHORT_5_6_5_REV: u32 = 0x8364;
    pub const UNSIGNED_SHORT_4_4_4_4: u32 = 0x8033;
    pub const UNSIGNED_SHORT_4_4_4_4_REV: u32 = 0x8365;
    pub const UNSIGNED_SHORT_5_5_5_1: u32 = 0x8034;
    pub const UNSIGNED_SHORT_1_5_5_5_REV: u32 = 0x8366;
    pub const UNSIGNED_INT_8_8_8_8: u32 = 0x8035;
    pub const UNSIGNED_INT_8_8_8_8_REV: u32 = 0x8367;
    pub const UNSIGNED_INT_10_10_10_2: u32 = 0x8036;
    pub const UNSIGNED_INT_2_10_10_10_REV: u32 = 0x8368;
    pub const UNSIGNED_INT_24_8: u32 = 0x84FA;
    pub const FLOAT_32_UNSIGNED_INT_24_8_REV: u32 = 0x8DAD;

    pub const INVALID_ENUM: u32 = 0x0500;
    pub const INVALID_VALUE: u32 = 0x0501;
    pub const INVALID_OPERATION: u32 = 0x0502;
}

/// Pixel-store PACK (or UNPACK) parameters, as set by `glPixelStore`.
///
/// `glPixelStore` is expected to have rejected negative values and alignments other
/// than 1, 2, 4 and 8; this module reports such a store as `GL_INVALID_VALUE` rather
/// than guessing. `image_height` and `skip_images` only matter to 3D images and are
/// ignored by `glReadPixels`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelStore {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub alignment: i32,
    pub image_height: i32,
    pub skip_images: i32,
}

impl Default for PixelStore {
    /// The initial GL state: alignment 4, everything else 0 / false.
    fn default() -> Self {
        PixelStore {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            alignment: 4,
            image_height: 0,
            skip_images: 0,
        }
    }
}

/// Where read pixels come from: the framebuffer, bottom row first.
///
/// Every buffer holds `width * height` values, row-major, row 0 at the bottom. A buffer
/// shorter than that makes [`pack()`] fail with `GL_INVALID_OPERATION` (it never panics).
pub struct ReadSource<'a> {
    pub width: usize,
    pub height: usize,
    /// RGBA8 colour.
    pub color: &'a [[u8; 4]],
    /// Depth values and their bit count (16, 24 or 32; 1..=32 works): the stored value
    /// is `round(z * (2^bits - 1))`. Larger values read as `2^bits - 1`.
    pub depth: Option<(&'a [u32], u32)>,
    /// 8-bit stencil indices.
    pub stencil: Option<&'a [u8]>,
    /// The depth values are a depth texture's (glGetTexImage): GL_UNSIGNED_INT is
    /// converted from the float as the other types are (Mesa's `get_tex_depth`), not
    /// the stored bits replicated.
    pub texture_depth: bool,
}

/// Why a pixel transfer was refused: the GL error to record and a reason for
/// `SOFTGL_DEBUG`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PackError {
    InvalidEnum(&'static str),
    InvalidValue(&'static str),
    InvalidOperation(&'static str),
}

impl PackError {
    /// The GL error code (`GL_INVALID_ENUM`, `GL_INVALID_VALUE`, `GL_INVALID_OPERATION`).
    pub fn code(&self) -> u32 {
        match self {
            PackError::InvalidEnum(_) => gl::INVALID_ENUM,
            PackError::InvalidValue(_) => gl::INVALID_VALUE,
            PackError::InvalidOperation(_) => gl::INVALID_OPERATION,
        }
    }

    /// The reason, e.g. "type GL_BITMAP needs format GL_STENCIL_INDEX".
    pub fn reason(&self) -> &'static str {
        match self {
            PackError::InvalidEnum(why)
            | PackError::InvalidValue(why)
            | PackError::InvalidOperation(why) => why,
        }
    }
}
