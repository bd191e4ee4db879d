//! OSMesa: off-screen contexts that render into a buffer the program owns. softgl renders
//! into its own framebuffer, at the precision of the buffer's type as Mesa does
//! (`framebuffer::Precision`), and, at glFlush / glFinish (Mesa's flush points too),
//! writes it into the program's buffer in the context's format, bottom row first
//! unless OSMESA_Y_UP is 0, with OSMESA_ROW_LENGTH as the row pitch.
//! The behaviour follows Mesa's gallium OSMesa front end (src/gallium/frontends/osmesa).

use super::ContextHandle;
use crate::enums::*;
use crate::framebuffer::{Framebuffer, Precision, Presenter};
use crate::state::{Context, Visual};
use crate::types::*;
use std::sync::{Arc, Mutex};

pub const OSMESA_COLOR_INDEX: GLenum = GL_COLOR_INDEX;
pub const OSMESA_RGBA: GLenum = GL_RGBA;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = GL_RGB;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: GLint = 0x30;
pub const OSMESA_STENCIL_BITS: GLint = 0x31;
pub const OSMESA_ACCUM_BITS: GLint = 0x32;
pub const OSMESA_PROFILE: GLint = 0x33;
pub const OSMESA_CORE_PROFILE: GLint = 0x34;
pub const OSMESA_COMPAT_PROFILE: GLint = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: GLint = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: GLint = 0x37;

/// The largest buffer side OSMesaMakeCurrent accepts (OSMESA_MAX_WIDTH / HEIGHT).
pub const MAX_SIZE: i32 = 16384;
/// The GL version softgl's contexts provide; OSMesaCreateContextAttribs refuses more.
pub const MAX_VERSION: (i32, i32) = (1, 5);

/// The program's buffer a context is bound to, and how to lay pixels out in it.
#[derive(Clone, Copy, Debug)]
pub struct Binding {
    /// Address of the program's buffer (0 when unbound).
    pub address: usize,
    pub ty: GLenum,
    pub width: i32,
    pub height: i32,
    pub row_length: i32,
    pub y_up: bool,
}

/// One OSMesa context: its colour format, the GL context, and its buffer binding (shared
/// with the presenter that writes into the buffer).
pub struct OsMesaContext {
    pub format: GLenum,
    pub context: ContextHandle,
    pub binding: Arc<Mutex<Binding>>,
    /// Copy of the depth buffer handed out by OSMesaGetDepthBuffer (as Mesa does).
    pub depth_copy: Mutex<Vec<u8>>,
}

/// Parsed OSMesaCreateContextAttribs list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContextAttribs {
    pub format: GLenum,
    pub depth_bits: i32,
    pub stencil_bits: i32,
    pub accum_bits: i32,
    pub core_profile: bool,
    pub version: (i32, i32),
}

impl Default for ContextAttribs {
    fn default() -> Self {
        ContextAttribs {
            format: OSMESA_RGBA,
            depth_bits: 0,
            stencil_bits: 0,
            accum_bits: 0,
            core_profile: false,
            version: (1, 0),
        }
    }
}

/// The formats OSMesaCreateContext* take (Mesa's list; OSMESA_COLOR_INDEX makes a
/// context that no OSMesaMakeCurrent takes, as Mesa's).
const FORMATS: [GLenum; 7] = [
    OSMESA_COLOR_INDEX,
    OSMESA_RGBA,
    OSMESA_BGRA,
    OSMESA_ARGB,
    OSMESA_RGB,
    OSMESA_BGR,
    OSMESA_RGB_565,
];

impl ContextAttribs {
    /// Parses (name, value) pairs up to the terminating 0, refusing what Mesa's
    /// OSMesaCreateContextAttribs refuses (an unknown attribute or format, a negative
    /// size, an unknown profile, a major version below 1, a negative minor one); the
    /// error says why, for SOFTGL_DEBUG.
    pub fn parse(pairs: impl IntoIterator<Item = (GLint, GLint)>) -> Result<Self, String> {
        let mut a = ContextAttribs::default();
        for (name, value) in pairs {
            let size = |what: &str| match value {
                0.. => Ok(value),
                _ => Err(format!("{what} {value} is negative")),
            };
            match name {
                OSMESA_FORMAT if FORMATS.contains(&(value as GLenum)) => a.format = value as GLenum,
                OSMESA_FORMAT => return Err(format!("OSMESA_FORMAT 0x{value:X} is not a format")),
                OSMESA_DEPTH_BITS => a.depth_bits = size("OSMESA_DEPTH_BITS")?,
                OSMESA_STENCIL_BITS => a.stencil_bits = size("OSMESA_STENCIL_BITS")?,
                OSMESA_ACCUM_BITS => a.accum_bits = size("OSMESA_ACCUM_BITS")?,
                OSMESA_PROFILE if value == OSMESA_CORE_PROFILE => a.core_profile = true,
                OSMESA_PROFILE if value == OSMESA_COMPAT_PROFILE => a.core_profile = false,
                OSMESA_PROFILE => {
                    return Err(format!("OSMESA_PROFILE 0x{value:X} is not a profile"))
                }
                OSMESA_CONTEXT_MAJOR_VERSION if value >= 1 => a.version.0 = value,
                OSMESA_CONTEXT_MINOR_VERSION => a.version.1 = size("OSMESA_CONTEXT_MINOR_VERSION")?,
                OSMESA_CONTEXT_MAJOR_VERSION => {
                    return Err(format!("OSMESA_CONTEXT_MAJOR_VERSION {value} is below 1"))
                }
                _ => return Err(format!("attribute 0x{name:X} is not an OSMesa attribute")),
            }
        }
        Ok(a)
    }

    /// The context these attributes describe, or why softgl cannot provide it: a core
    /// profile, or a version above 1.5 (Mesa would make those; NULL lets the caller
    /// fall back).
    pub fn create(&self) -> Result<OsMesaContext, String> {
        if self.core_profile {
            return Err("a core profile: softgl's contexts are GL 1.5 compatibility".into());
        }
        if self.version > MAX_VERSION {
            let (major, minor) = self.version;
            return Err(format!(
                "GL {major}.{minor}: softgl's contexts are GL {}.{}",
                MAX_VERSION.0, MAX_VERSION.1
            ));
        }
        // Mesa's choice of depth/stencil formats: Z24S8 when both are asked for, S8 alone,
        // Z24X8 for >= 24 bits, Z16 for >= 16 bits, none below.
        let depth_bits = match (self.depth_bits, self.stencil_bits) {
            (d, s) if d > 0 && s > 0 => 24,
            (_, s) if s > 0 => 0,
            (d, _) if d >= 24 => 24,
            (d, _) if d >= 16 => 16,
            _ => 0,
        };
        let visual = Visual {
            depth_bits,
            stencil_bits: if self.stencil_bits > 0 { 8 } else { 0 },
            accum_bits: if self.accum_bits > 0 { 64 } else { 0 },
            double_buffered: false,
            // Mesa's RGB formats have no alpha channel: GL_ALPHA_BITS 0, alpha reads 1.
            no_alpha: matches!(self.format, OSMESA_RGB | OSMESA_BGR | OSMESA_RGB_565),
            back_is_front: false,
            samples: 0,
        };
        let binding = Arc::new(Mutex::new(Binding {
            address: 0,
            ty: GL_UNSIGNED_BYTE,
            width: 0,
            height: 0,
            row_length: 0,
            y_up: true,
        }));
        let mut context = Context::new(visual);
        context.presenter = Some(Box::new(BufferPresenter {
            format: self.format,
            binding: binding.clone(),
        }));
        Ok(OsMesaContext {
            format: self.format,
            context: Arc::new(Mutex::new(context)),
            binding,
            depth_copy: Mutex::new(Vec::new()),
        })
    }
}

/// Bytes per pixel of a format/type pair OSMesaMakeCurrent accepts; None otherwise.
///
/// GL_UNSIGNED_SHORT and GL_FLOAT buffers hold 16-bit and float channels in R, G, B(, A)
/// order whatever the format says, as Mesa's (`osmesa_choose_format`: R16G16B16A16 and
/// R32G32B32A32 for RGBA, BGRA and ARGB, no alpha for RGB).
pub fn bytes_per_pixel(format: GLenum, ty: GLenum) -> Option<usize> {
    match (format, ty) {
        (OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB, GL_UNSIGNED_BYTE) => Some(4),
        (OSMESA_RGB | OSMESA_BGR, GL_UNSIGNED_BYTE) => Some(3),
        (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5) => Some(2),
        (OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB, GL_UNSIGNED_SHORT) => Some(8),
        (OSMESA_RGB, GL_UNSIGNED_SHORT) => Some(6),
        (OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB, GL_FLOAT) => Some(16),
        (OSMESA_RGB, GL_FLOAT) => Some(12),
        _ => None,
    }
}

/// The precision Mesa's colour buffer has for a buffer of type `ty`: llvmpipe renders
/// at it, and so does softgl (`framebuffer::precision`).
pub fn precision(ty: GLenum) -> Precision {
    match ty {
        GL_UNSIGNED_SHORT_5_6_5 => Precision::Rgb565,
        GL_UNSIGNED_SHORT => Precision::Unorm16,
        GL_FLOAT => Precision::Float,
        _ => Precision::Unorm8,
    }
}

/// Writes one RGBA8 pixel in `format` (a GL_UNSIGNED_BYTE buffer's) into `out` (its
/// bytes-per-pixel long).
#[inline]
pub fn encode_pixel(format: GLenum, rgba: [u8; 4], out: &mut [u8]) {
    let [r, g, b, a] = rgba;
    match format {
        OSMESA_RGBA => out.copy_from_slice(&[r, g, b, a]),
        OSMESA_BGRA => out.copy_from_slice(&[b, g, r, a]),
        OSMESA_ARGB => out.copy_from_slice(&[a, r, g, b]),
        OSMESA_RGB => out.copy_from_slice(&[r, g, b]),
        _ => out.copy_from_slice(&[b, g, r]),
    }
}

/// Converts the framebuffer into rows of the program's buffer. `row(y)` gives the
/// destination row for framebuffer row y (bottom = 0). A buffer of another precision
/// than 8 bits is written from the framebuffer's values at that precision.
pub fn convert_rows<'a>(
    fb: &Framebuffer,
    (format, ty): (GLenum, GLenum),
    bpp: usize,
    mut row: impl FnMut(usize) -> Option<&'a mut [u8]>,
) {
    let wanted = precision(ty);
    let channels = match (wanted, format) {
        (Precision::Rgb565, _) => 1,
        (_, OSMESA_RGB | OSMESA_BGR) => 3,
        _ => 4,
    };
    for y in 0..fb.height {
        let Some(dst) = row(y) else { continue };
        let pixels = y * fb.width..(y + 1) * fb.width;
        let src = &fb.front()[pixels.clone()];
        if wanted.is_wide() {
            let out = dst.chunks_exact_mut(bpp);
            if fb.precision == wanted {
                for (out, v) in out.zip(&fb.wide[pixels]) {
                    wanted.encode(v, channels, out);
                }
            } else {
                // Not rendered at the buffer's precision (never after a make-current):
                // its 8-bit values, converted.
                for (out, px) in out.zip(src) {
                    wanted.encode(
                        &wanted.pack(&px.map(|c| f32::from(c) / 255.0)),
                        channels,
                        out,
                    );
                }
            }
        } else if format == OSMESA_RGBA {
            // The framebuffer's own layout: one copy per row.
            let bytes = src.as_flattened();
            let n = dst.len().min(bytes.len());
            dst[..n].copy_from_slice(&bytes[..n]);
        } else {
            for (out, px) in dst.chunks_exact_mut(bpp).zip(src) {
                encode_pixel(format, *px, out);
            }
        }
    }
}

/// Presents a context's framebuffer into its bound program buffer.
struct BufferPresenter {
    format: GLenum,
    binding: Arc<Mutex<Binding>>,
}

impl Presenter for BufferPresenter {
    fn present(&mut self, fb: &Framebuffer) {
        let b = *self.binding.lock().unwrap_or_else(|p| p.into_inner());
        let Some(bpp) = bytes_per_pixel(self.format, b.ty) else {
            return;
        };
        if b.address == 0 || fb.width != b.width as usize || fb.height != b.height as usize {
            return;
        }
        let pitch = bpp
            * if b.row_length > 0 {
                b.row_length as usize
            } else {
                fb.width
            };
        let row_bytes = bpp * fb.width;
        let height = fb.height;
        convert_rows(fb, (self.format, b.ty), bpp, |y| {
            let dst_row = if b.y_up { y } else { height - 1 - y };
            let start = b.address + dst_row * pitch;
            // SAFETY: OSMesaMakeCurrent's contract: the program's buffer holds `height`
            // rows of `pitch` bytes (pitch from OSMESA_ROW_LENGTH or the width), and it
            // stays valid while bound. Each row is a distinct, non-overlapping range
            // whenever pitch >= row_bytes, which OSMesa requires of ROW_LENGTH.
            Some(unsafe { std::slice::from_raw_parts_mut(start as *mut u8, row_bytes) })
        });
    }
}

// SAFETY: the presenter holds only an address and a mutex-protected binding; the program
// owns the buffer and OSMesa's contract makes it usable from the thread the context is
// current on, which is the only thread that presents.
unsafe impl Send for BufferPresenter {}

impl OsMesaContext {
    /// Binds the context to the program's buffer and resizes its framebuffer to match.
    /// Refuses (saying why) a type the format does not take or an unusable size.
    pub fn bind(&self, address: usize, ty: GLenum, width: i32, height: i32) -> Result<(), String> {
        if address == 0 {
            return Err("the buffer is NULL".into());
        }
        if !(1..=MAX_SIZE).contains(&width) || !(1..=MAX_SIZE).contains(&height) {
            return Err(format!(
                "size {width}x{height} is not within 1..={MAX_SIZE}"
            ));
        }
        if bytes_per_pixel(self.format, ty).is_none() {
            return Err(format!(
                "format 0x{:X} does not take type 0x{ty:X}",
                self.format
            ));
        }
        let resized = super::with_context(&self.context, |ctx| {
            ctx.resize_at(width as usize, height as usize, precision(ty))
        });
        match resized {
            Some(true) => {}
            Some(false) => return Err("not enough memory for the buffers".into()),
            None => return Err("the context is current on another thread".into()),
        }
        let mut b = self.binding.lock().unwrap_or_else(|p| p.into_inner());
        b.address = address;
        b.ty = ty;
        b.width = width;
        b.height = height;
        Ok(())
    }

    /// A copy of the depth buffer in Mesa's layout: 2 bytes per value for 16-bit depth,
    /// else 4 (24-bit depth in the low bits). Returns (width, height, bytes per value),
    /// or None without a depth buffer or the memory for the copy.
    pub fn copy_depth(&self) -> Option<(i32, i32, i32, *mut u8)> {
        let mut copy = self.depth_copy.lock().unwrap_or_else(|p| p.into_inner());
        let (width, height, bytes) = super::with_context(&self.context, |ctx| {
            let fb = ctx.window_framebuffer();
            let depth = fb.depth.as_ref()?;
            let bytes: i32 = if depth.bits == 16 { 2 } else { 4 };
            copy.clear();
            // Out of memory: OSMesaGetDepthBuffer returns GL_FALSE.
            crate::memory::reserve(&mut copy, depth.values.len() * bytes as usize).ok()?;
            for &z in &depth.values {
                if bytes == 2 {
                    copy.extend_from_slice(&(z as u16).to_ne_bytes());
                } else {
                    copy.extend_from_slice(&z.to_ne_bytes());
                }
            }
            Some((fb.width as i32, fb.height as i32, bytes))
        })??;
        Some((width, height, bytes, copy.as_mut_ptr()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attribs_follow_mesa() {
        let depth = |pairs: &[(GLint, GLint)]| {
            let context = ContextAttribs::parse(pairs.iter().copied())
                .unwrap()
                .create();
            let visual = context.unwrap().context.lock().unwrap().visual;
            (visual.depth_bits, visual.stencil_bits, visual.accum_bits)
        };
        // Measured on Mesa (c_tests/osmesa_attribs.c).
        assert_eq!(depth(&[(OSMESA_DEPTH_BITS, 32)]), (24, 0, 0));
        assert_eq!(depth(&[(OSMESA_DEPTH_BITS, 16)]), (16, 0, 0));
        assert_eq!(depth(&[(OSMESA_DEPTH_BITS, 15)]), (0, 0, 0));
        assert_eq!(
            depth(&[(OSMESA_DEPTH_BITS, 16), (OSMESA_STENCIL_BITS, 1)]),
            (24, 8, 0)
        );
        assert_eq!(depth(&[(OSMESA_ACCUM_BITS, 8)]), (0, 0, 64));
        let refused = |pairs: &[(GLint, GLint)]| {
            let parsed = ContextAttribs::parse(pairs.iter().copied());
            parsed.and_then(|a| a.create().map(|_| ())).unwrap_err()
        };
        assert!(refused(&[(OSMESA_PROFILE, OSMESA_CORE_PROFILE)]).contains("core"));
        assert!(refused(&[(OSMESA_CONTEXT_MAJOR_VERSION, 3)]).contains("GL 3.0"));
        assert!(refused(&[(OSMESA_CONTEXT_MAJOR_VERSION, 0)]).contains("below 1"));
        assert!(refused(&[(OSMESA_DEPTH_BITS, -1)]).contains("negative"));
        assert!(refused(&[(OSMESA_FORMAT, 0x1234)]).contains("not a format"));
        assert!(refused(&[(OSMESA_PROFILE, 0x99)]).contains("not a profile"));
        assert!(refused(&[(0x999, 1)]).contains("not an OSMesa attribute"));
        let index = ContextAttribs::parse([(OSMESA_FORMAT, OSMESA_COLOR_INDEX as GLint)]);
        let index = index.unwrap().create().unwrap();
        let mut buffer = [0u8; 16];
        let refused = index.bind(buffer.as_mut_ptr() as usize, GL_UNSIGNED_BYTE, 2, 2);
        assert!(refused.is_err(), "no type takes a colour-index context");
    }

    #[test]
    fn pixel_encodings() {
        let mut out = [0u8; 4];
        encode_pixel(OSMESA_ARGB, [1, 2, 3, 4], &mut out);
        assert_eq!(out, [4, 1, 2, 3]);
        let mut out = [0u8; 3];
        encode_pixel(OSMESA_BGR, [1, 2, 3, 4], &mut out);
        assert_eq!(out, [3, 2, 1]);
        assert_eq!(precision(GL_FLOAT), Precision::Float);
        assert_eq!(precision(GL_UNSIGNED_SHORT_5_6_5), Precision::Rgb565);
    }
}
