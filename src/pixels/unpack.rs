//! `glDrawPixels` and `glBitmap` unpacking: client memory to the values fragments carry
//! (GL 1.5 §3.6.4, with the `glPixelStore` UNPACK parameters of §3.6.1).
//!
//! Layout (row length, alignment, skips, `GL_BITMAP` bit order) is [`layout`](mod@super::layout)'s,
//! shared with packing. The conversions are not GL 1.x table 2.9 but what Mesa 22.3
//! llvmpipe does, whose `glDrawPixels` stores the image in a temporary texture (chosen by
//! `st_choose_matching_format`, else `_mesa_texstore` into RGBA8 or Z24) and draws a
//! textured quad. Each rule was measured on Mesa with every value of the narrow types and
//! 65536 values of the wide ones (probe programs reading the framebuffer back):
//!
//! - Colour: every integer component ends as 8 bits by Mesa's integer rescaling
//!   (`_mesa_unorm_to_unorm`): rounding when narrowing, `(x * 255 + 2^(n-1) - 1) /
//!   (2^n - 1)`, bit replication when widening (a 5-bit 3 is 24, not 25). Signed types
//!   are clamped at 0 and rescaled from `n - 1` bits (`GL_BYTE` 64 is 129), except
//!   `GL_INT`, which Mesa first narrows to 16 bits by a shift (`v >> 16`). `GL_FLOAT` is
//!   clamped to [0, 1] and left to the framebuffer's rounding. Missing components are 0,
//!   alpha 1; luminance fills R, G and B.
//! - Depth (`GL_DEPTH_COMPONENT`): `GL_FLOAT` as given, `GL_UNSIGNED_SHORT` as
//!   `v * (1.0f / 65535)`, `GL_UNSIGNED_INT` through llvmpipe's 32-bit unorm fetch
//!   (`(v >> 9) * 2^-23 * (1 + 2^-23)`); the other types go through a Z24 texture:
//!   Mesa's float (`b / 255`, `(2s + 1) / (2^n - 1)` for the signed types, 0 for
//!   `s <= 0`) times 2^24 - 1, truncated, then read back as `z24 * (1.0f / (2^24 - 1))`.
//!   The result is the fragment's window z, which the depth buffer rounds as usual.
//! - Stencil indices: the integer's low 8 bits (floats truncated toward zero first);
//!   `GL_BITMAP` gives 0 or 1.
//! - `GL_COLOR_INDEX` images are accepted (Mesa has size-1 pixel maps of zeros), and
//!   every index maps to colour (0, 0, 0, 0).

use super::format::{self, Basic, Format, Packed, Type};
use super::layout::{Layout, PixelSize};
use super::{gl, PackError, PixelStore};

/// What the pixels of a `glDrawPixels` image are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Colour components in this format.
    Color(Format),
    /// Colour indices (drawn as colour through the pixel maps).
    ColorIndex,
    /// Depth values, drawn with the current raster colour.
    Depth,
    /// Stencil indices, written to the stencil buffer.
    Stencil,
    /// Depth and stencil in one GL_UNSIGNED_INT_24_8 word (EXT_packed_depth_stencil).
    DepthStencil,
}

/// Validates `glDrawPixels`' `format`/`type` pair with Mesa's errors: those of
/// `glReadPixels` (see [`format::parse`]), except that `GL_COLOR_INDEX` is allowed with
/// the types `GL_STENCIL_INDEX` takes.
pub fn parse(format: u32, ty: u32) -> Result<(Kind, Type), PackError> {
    if format == gl::COLOR_INDEX {
        let (_, ty) = format::parse(gl::STENCIL_INDEX, ty)?;
        return Ok((Kind::ColorIndex, ty));
    }
    let (f, ty) = format::parse(format, ty)?;
    let kind = match f {
        Format::DepthComponent => Kind::Depth,
        Format::StencilIndex => Kind::Stencil,
        Format::DepthStencil => Kind::DepthStencil,
        colour => Kind::Color(colour),
    };
    Ok((kind, ty))
}

/// Bytes per pixel in memory, or `PixelSize::Bit` for `GL_BITMAP`.
fn pixel_size(kind: Kind, ty: Type) -> PixelSize {
    let format = match kind {
        Kind::Color(f) => f,
        Kind::Depth => Format::DepthComponent,
        Kind::ColorIndex | Kind::Stencil => Format::StencilIndex,
        Kind::DepthStencil => Format::DepthStencil,
    };
    format::pixel_bytes(format, ty).map_or(PixelSize::Bit, PixelSize::Bytes)
}

/// The bytes a `width` x `height` image of `format`/`type` covers in client memory under
/// `store` (0 for an empty image), or the error the pair raises.
pub fn image_size(
    width: usize,
    height: usize,
    format: u32,
    ty: u32,
    store: &PixelStore,
) -> Result<usize, PackError> {
    let (kind, ty) = parse(format, ty)?;
    Ok(Layout::new(store, width, height, pixel_size(kind, ty))?.size)
}

/// A 3D image's slices in memory (GL 1.5 §3.8.1): the bytes from one slice's start to
/// the next (GL_*_IMAGE_HEIGHT rows, or `height` when that is 0), and the bytes of the
/// GL_*_SKIP_IMAGES slices skipped before the first.
pub fn slice_offsets(
    width: usize,
    height: usize,
    format: u32,
    ty: u32,
    store: &PixelStore,
) -> Result<(usize, usize), PackError> {
    let (kind, ty) = parse(format, ty)?;
    let layout = Layout::new(store, width, 1, pixel_size(kind, ty))?;
    let rows = match usize::try_from(store.image_height) {
        Ok(0) => height,
        Ok(rows) => rows,
        Err(_) => return Err(PackError::InvalidValue("negative image height")),
    };
    let skip = usize::try_from(store.skip_images)
        .map_err(|_| PackError::InvalidValue("negative image skip"))?;
    let too_big = PackError::InvalidValue("image too large for the address space");
    let stride = layout.row_stride.checked_mul(rows).ok_or(too_big)?;
    Ok((stride, stride.checked_mul(skip).ok_or(too_big)?))
}

/// The bytes a `width` × `height` × `depth` image covers in memory under `store`.
pub fn image_size_3d(
    (width, height, depth): (usize, usize, usize),
    format: u32,
    ty: u32,
    store: &PixelStore,
) -> Result<usize, PackError> {
    let one = image_size(width, height, format, ty, store)?;
    if depth == 0 || one == 0 {
        return Ok(0);
    }
    let (stride, skip) = slice_offsets(width, height, format, ty, store)?;
    (depth - 1)
        .checked_mul(stride)
        .and_then(|n| n.checked_add(skip))
        .and_then(|n| n.checked_add(one))
        .ok_or(PackError::InvalidValue(
            "image too large for the address space",
        ))
}

/// The bytes a `glBitmap` image covers (one bit per pixel).
pub fn bitmap_size(width: usize, height: usize, store: &PixelStore) -> Result<usize, PackError> {
    Ok(Layout::new(store, width, height, PixelSize::Bit)?.size)
}

/// One pixel's RGBA from its components `value(k)` in `format`'s order: luminance fills
/// R, G and B; missing channels are `zero`, a missing alpha `one`.
fn assemble<T: Copy>(format: Format, value: impl Fn(usize) -> T, zero: T, one: T) -> [T; 4] {
    match format {
        Format::Luminance => {
            let l = value(0);
            [l, l, l, one]
        }
        Format::LuminanceAlpha => {
            let l = value(0);
            [l, l, l, value(1)]
        }
        _ => {
            let mut rgba = [zero, zero, zero, one];
            for (k, &ch) in format.channels().unwrap_or(&[]).iter().enumerate() {
                rgba[ch] = value(k);
            }
            rgba
        }
    }
}

/// A validated client image: its layout over the bytes that hold it.
#[derive(Clone, Copy, Debug)]
pub struct Image<'a> {
    pub kind: Kind,
    pub ty: Type,
    pub width: usize,
    pub height: usize,
    layout: Layout,
    swap_bytes: bool,
    lsb_first: bool,
    data: &'a [u8],
}

impl<'a> Image<'a> {
    /// Validates the arguments and checks that `data` holds the whole image (else
    /// `GL_INVALID_OPERATION`; the C boundary always passes enough).
    pub fn new(
        width: usize,
        height: usize,
        format: u32,
        ty: u32,
        store: &PixelStore,
        data: &'a [u8],
    ) -> Result<Image<'a>, PackError> {
        let (kind, ty) = parse(format, ty)?;
        Self::with(kind, ty, width, height, store, data)
    }

    /// A `glBitmap` image: one bit per pixel, read as stencil-like indices 0 and 1.
    pub fn bitmap(
        width: usize,
        height: usize,
        store: &PixelStore,
        data: &'a [u8],
    ) -> Result<Image<'a>, PackError> {
        Self::with(Kind::Stencil, Type::Bitmap, width, height, store, data)
    }

    fn with(
        kind: Kind,
        ty: Type,
        width: usize,
        height: usize,
        store: &PixelStore,
        data: &'a [u8],
    ) -> Result<Image<'a>, PackError> {
        let layout = Layout::new(store, width, height, pixel_size(kind, ty))?;
        if data.len() < layout.size {
            return Err(PackError::InvalidOperation(
                "the image is larger than the memory given",
            ));
        }
        Ok(Image {
            kind,
            ty,
            width,
            height,
            layout,
            swap_bytes: store.swap_bytes,
            lsb_first: store.lsb_first,
            data,
        })
    }

    /// The bytes of row `row` (0 = bottom), from its first pixel on. Empty for a
    /// `GL_BITMAP` image (see [`Image::bit`]).
    fn row_bytes(&self, row: usize) -> &'a [u8] {
        match self.layout.pixel {
            PixelSize::Bytes(bpp) => {
                let start = self.layout.row_start(row) + self.layout.skip_pixels * bpp;
                &self.data[start..start + self.width * bpp]
            }
            PixelSize::Bit => &[],
        }
    }

    /// Bit `(i, j)` of a `GL_BITMAP` image (false for other types).
    #[inline]
    pub fn bit(&self, i: usize, j: usize) -> bool {
        if self.layout.pixel != PixelSize::Bit {
            return false;
        }
        let bit = self.layout.skip_pixels + i;
        let mask = if self.lsb_first {
            1u8 << (bit % 8)
        } else {
            0x80u8 >> (bit % 8)
        };
        self.data[self.layout.row_start(j) + bit / 8] & mask != 0
    }

    /// Colours of row `row` into `out` (`width` long): RGBA in [0, 1], ready for the
    /// fragment pipeline.
    pub fn color_row(&self, row: usize, out: &mut [[f32; 4]]) {
        let bytes = self.row_bytes(row);
        match (self.kind, self.ty) {
            (Kind::Color(f), Type::Basic(b)) => {
                let comps = f.components();
                let size = b.size();
                for (px, c) in bytes.chunks_exact(comps * size).zip(out.iter_mut()) {
                    let value =
                        |k: usize| component(b, &px[k * size..(k + 1) * size], self.swap_bytes);
                    *c = assemble(f, value, 0.0, 1.0);
                }
            }
            (Kind::Color(f), Type::Packed(p)) => {
                let channels = f.channels().unwrap_or(&[0, 1, 2, 3]);
                for (px, c) in bytes.chunks_exact(p.bytes).zip(out.iter_mut()) {
                    *c = packed_color(p, channels, read_uint(px, self.swap_bytes));
                }
            }
            // Colour indices, and what cannot be a colour image: Mesa's default pixel
            // maps send every index to (0, 0, 0, 0).
            _ => out.fill([0.0; 4]),
        }
    }

    /// [`Image::color_row`] as 8-bit RGBA, for images whose components are integers
    /// (then exactly the bytes the fragment pipeline's rounding gives). Returns false,
    /// leaving `out` alone, for `GL_FLOAT` colour.
    pub fn color_row_unorm8(&self, row: usize, out: &mut [[u8; 4]]) -> bool {
        let bytes = self.row_bytes(row);
        match (self.kind, self.ty) {
            (Kind::Color(_), Type::Basic(Basic::Float)) => return false,
            (Kind::Color(Format::Rgba), Type::Basic(Basic::UnsignedByte)) => {
                for (px, c) in bytes.chunks_exact(4).zip(out.iter_mut()) {
                    *c = [px[0], px[1], px[2], px[3]];
                }
            }
            (Kind::Color(Format::Bgra), Type::Basic(Basic::UnsignedByte)) => {
                for (px, c) in bytes.chunks_exact(4).zip(out.iter_mut()) {
                    *c = [px[2], px[1], px[0], px[3]];
                }
            }
            (Kind::Color(f), Type::Basic(b)) => {
                let comps = f.components();
                let size = b.size();
                for (px, c) in bytes.chunks_exact(comps * size).zip(out.iter_mut()) {
                    let value =
                        |k: usize| component8(b, &px[k * size..(k + 1) * size], self.swap_bytes);
                    *c = assemble(f, value, 0, 255);
                }
            }
            (Kind::Color(f), Type::Packed(p)) => {
                let channels = f.channels().unwrap_or(&[0, 1, 2, 3]);
                for (px, c) in bytes.chunks_exact(p.bytes).zip(out.iter_mut()) {
                    *c = packed_color8(p, channels, read_uint(px, self.swap_bytes));
                }
            }
            _ => out.fill([0; 4]),
        }
        true
    }

    /// Depth values of row `row` into `out`, as the fragments' window z (a
    /// GL_UNSIGNED_INT_24_8 depth as its Z24S8 texel samples: `z24 / (2^24 − 1)`).
    pub fn depth_row(&self, row: usize, out: &mut [f32]) {
        let bytes = self.row_bytes(row);
        if self.ty == Type::DepthStencil24_8 {
            for (v, d) in bytes.chunks_exact(4).zip(out.iter_mut()) {
                *d = (read_uint(v, self.swap_bytes) >> 8) as f32 * (1.0 / 16777215.0);
            }
            return;
        }
        if self.ty == Type::DepthStencil32F {
            // The float of each pair as it is (the callers clamp it, as Mesa's
            // `_mesa_unpack_depth_span`).
            for (v, d) in bytes.chunks_exact(8).zip(out.iter_mut()) {
                *d = f32::from_bits(read_uint(&v[..4], self.swap_bytes));
            }
            return;
        }
        let Type::Basic(b) = self.ty else {
            return out.fill(0.0);
        };
        let size = b.size();
        for (v, d) in bytes.chunks_exact(size).zip(out.iter_mut()) {
            *d = depth(b, read_uint(v, self.swap_bytes));
        }
    }

    /// The raw depth values of row `row` into `out` (each the bits of one element of
    /// the image's type), and that type; None for a type that is no basic one.
    pub fn depth_row_raw(&self, row: usize, out: &mut [u32]) -> Option<Basic> {
        let Type::Basic(b) = self.ty else {
            return None;
        };
        let bytes = self.row_bytes(row);
        for (v, d) in bytes.chunks_exact(b.size()).zip(out.iter_mut()) {
            *d = read_uint(v, self.swap_bytes);
        }
        Some(b)
    }

    /// The GL_UNSIGNED_INT_24_8 words of row `row` into `out` (depth in the top 24
    /// bits, stencil in the low 8); false for an image of another type.
    pub fn depth_stencil_row(&self, row: usize, out: &mut [u32]) -> bool {
        if self.ty != Type::DepthStencil24_8 {
            return false;
        }
        let bytes = self.row_bytes(row);
        for (v, d) in bytes.chunks_exact(4).zip(out.iter_mut()) {
            *d = read_uint(v, self.swap_bytes);
        }
        true
    }

    /// Stencil (or colour) indices of row `row` into `out`, as 8-bit values.
    pub fn index_row(&self, row: usize, out: &mut [u8]) {
        match self.ty {
            Type::Basic(b) => {
                let size = b.size();
                let bytes = self.row_bytes(row);
                for (v, s) in bytes.chunks_exact(size).zip(out.iter_mut()) {
                    *s = index(b, read_uint(v, self.swap_bytes));
                }
            }
            Type::Bitmap => {
                for (i, s) in out.iter_mut().enumerate().take(self.width) {
                    *s = u8::from(self.bit(i, row));
                }
            }
            Type::DepthStencil24_8 => {
                let bytes = self.row_bytes(row);
                for (v, s) in bytes.chunks_exact(4).zip(out.iter_mut()) {
                    *s = read_uint(v, self.swap_bytes) as u8;
                }
            }
            Type::DepthStencil32F => {
                let bytes = self.row_bytes(row);
                for (v, s) in bytes.chunks_exact(8).zip(out.iter_mut()) {
                    *s = read_uint(&v[4..], self.swap_bytes) as u8;
                }
            }
            Type::Packed(_) => out.fill(0),
        }
    }
}

/// The unsigned integer of 1, 2 or 4 native-endian bytes (reversed for `swap_bytes`).
#[inline]
fn read_uint(bytes: &[u8], swap: bool) -> u32 {
    match *bytes {
        [a] => a.into(),
        [a, b] => {
            let v = u16::from_ne_bytes([a, b]);
            if swap { v.swap_bytes() } else { v }.into()
        }
        [a, b, c, d] => {
            let v = u32::from_ne_bytes([a, b, c, d]);
            if swap {
                v.swap_bytes()
            } else {
                v
            }
        }
        _ => 0,
    }
}

/// `x` of `bits` bits (1..=32) as an 8-bit unorm, as Mesa's `_mesa_unorm_to_unorm`:
/// rounded when narrowing, by bit replication (`EXTEND_NORMALIZED_INT`) when widening.
pub fn unorm_to_unorm8(x: u32, bits: u32) -> u8 {
    let x = u64::from(x);
    match bits {
        0 => 0,
        1..=7 => {
            let ratio = 255 / ((1u64 << bits) - 1);
            let rest = 8 % bits;
            let extra = if rest == 0 { 0 } else { x >> (bits - rest) };
            (x * ratio + extra) as u8
        }
        8 => x as u8,
        _ => {
            let max = (1u64 << bits) - 1;
            let half = (1u64 << (bits - 1)) - 1;
            ((x * 255 + half) / max) as u8
        }
    }
}

/// An 8-bit value as the float the fragment pipeline rounds back to it.
#[inline]
fn unorm8(c: u8) -> f32 {
    f32::from(c) / 255.0
}

/// One integer colour component of type `ty` in `bytes` as 8 bits (GL_FLOAT: 0).
#[inline]
fn component8(ty: Basic, bytes: &[u8], swap: bool) -> u8 {
    let v = read_uint(bytes, swap);
    match ty {
        Basic::UnsignedByte => v as u8,
        Basic::Byte => unorm_to_unorm8(((v as u8 as i8).max(0)) as u32, 7),
        Basic::UnsignedShort => unorm_to_unorm8(v, 16),
        Basic::Short => unorm_to_unorm8(((v as u16 as i16).max(0)) as u32, 15),
        Basic::UnsignedInt => unorm_to_unorm8(v, 32),
        // Mesa narrows GL_INT to a 16-bit snorm texture by a shift first.
        Basic::Int => unorm_to_unorm8((((v as i32) >> 16).max(0)) as u32, 15),
        Basic::Float => 0,
    }
}

/// One colour component of type `ty` in `bytes`, as a fragment colour in [0, 1].
#[inline]
fn component(ty: Basic, bytes: &[u8], swap: bool) -> f32 {
    if ty != Basic::Float {
        return unorm8(component8(ty, bytes, swap));
    }
    let f = f32::from_bits(read_uint(bytes, swap));
    if f > 0.0 {
        f.min(1.0)
    } else {
        0.0
    }
}

/// A packed pixel `v` of type `p` as 8-bit RGBA, the fields going to `channels` in
/// order.
fn packed_color8(p: Packed, channels: &[usize], v: u32) -> [u8; 4] {
    let total: u32 = p.bits.iter().sum();
    let mut rgba = [0, 0, 0, 255];
    let mut used = 0;
    for (&bits, &ch) in p.bits.iter().zip(channels) {
        let shift = if p.reversed {
            used
        } else {
            total - used - bits
        };
        used += bits;
        let field = (v >> shift) & ((1u32 << bits) - 1);
        rgba[ch] = unorm_to_unorm8(field, bits);
    }
    rgba
}

/// [`packed_color8`] as a fragment colour.
fn packed_color(p: Packed, channels: &[usize], v: u32) -> [f32; 4] {
    packed_color8(p, channels, v).map(unorm8)
}

/// A Z24 texel as llvmpipe samples it: `z * (1.0f / (2^24 - 1))`.
fn z24_texel(z: u32) -> f32 {
    z as f32 * (1.0f32 / 16_777_215.0)
}

/// Mesa's `_mesa_unpack_depth_span` into a Z24 texture: a float in [0, 1] times
/// 2^24 - 1 in f32, truncated.
fn z24_store(d: f32) -> u32 {
    (d.clamp(0.0, 1.0) * 16_777_215.0) as u32
}

/// The float Mesa's `_mesa_unpack_depth_span` makes of a depth value `v` (the raw
/// bits of type `ty`), before depth scale, bias and clamping: `b / 255`, `v / (2^16 -
/// 1)`, `v / (2^32 - 1)` (in double), floats as given; the signed types `(2s + 1) /
/// (2^n - 1)`, and 0 for `s <= 0` (measured).
pub fn mesa_depth_float(ty: Basic, v: u32) -> f32 {
    match ty {
        Basic::Float => f32::from_bits(v),
        Basic::UnsignedShort => v as f32 * (1.0f32 / 65535.0),
        Basic::UnsignedInt => (f64::from(v) * (1.0 / 4_294_967_295.0)) as f32,
        Basic::UnsignedByte => f32::from(v as u8) / 255.0,
        Basic::Byte => match v as u8 as i8 {
            b if b <= 0 => 0.0,
            b => (2.0 * f32::from(b) + 1.0) * (1.0f32 / 255.0),
        },
        Basic::Short => match v as u16 as i16 {
            s if s <= 0 => 0.0,
            s => (2.0 * f32::from(s) + 1.0) * (1.0f32 / 65535.0),
        },
        // Mesa's INT_TO_FLOAT: 2i + 1 in f32, scaled in double.
        Basic::Int => match v as i32 {
            i if i <= 0 => 0.0,
            i => (f64::from(2.0 * i as f32 + 1.0) * (1.0 / 4_294_967_294.0)) as f32,
        },
    }
}

/// The window z of a depth value `v` (the raw bits of type `ty`).
fn depth(ty: Basic, v: u32) -> f32 {
    match ty {
        Basic::Float => f32::from_bits(v),
        Basic::UnsignedShort => v as f32 * (1.0f32 / 65535.0),
        // llvmpipe's fetch of a 32-bit unorm: the top 23 bits as a mantissa, rescaled.
        Basic::UnsignedInt => ((v >> 9) as f32 * (1.0 / 8_388_608.0)) * (1.0 + 1.0 / 8_388_608.0),
        // The other types go through a Z24 texture (zero stays zero).
        _ => z24_texel(z24_store(mesa_depth_float(ty, v))),
    }
}

/// A stencil index of type `ty` (raw bits `v`) as 8 bits.
fn index(ty: Basic, v: u32) -> u8 {
    match ty {
        Basic::Float => f32::from_bits(v) as i64 as u8,
        _ => v as u8,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fragment::to_unorm8;
    use crate::framebuffer::quantize_fragment_depth;

    fn store(alignment: i32) -> PixelStore {
        PixelStore {
            alignment,
            ..PixelStore::default()
        }
    }

    fn colors(format: u32, ty: u32, width: usize, data: &[u8]) -> Vec<[u8; 4]> {
        let image = Image::new(width, 1, format, ty, &store(1), data).unwrap();
        let mut row = vec![[0.0; 4]; width];
        image.color_row(0, &mut row);
        row.iter().map(|c| c.map(to_unorm8)).collect()
    }

    #[test]
    fn unorm8_values_survive_the_fragment_rounding() {
        for c in 0..=255u8 {
            assert_eq!(to_unorm8(unorm8(c)), c);
        }
    }

    #[test]
    fn rescaling_matches_mesa() {
        // Measured on Mesa 22.3 (GL_RGB / GL_UNSIGNED_SHORT_5_6_5 and friends).
        assert_eq!(unorm_to_unorm8(3, 5), 24);
        assert_eq!(unorm_to_unorm8(4, 5), 33);
        assert_eq!(unorm_to_unorm8(16, 5), 132);
        assert_eq!(unorm_to_unorm8(16, 6), 65);
        assert_eq!(unorm_to_unorm8(4, 3), 146);
        assert_eq!(unorm_to_unorm8(1, 2), 85);
        assert_eq!(unorm_to_unorm8(1, 1), 255);
        assert_eq!(unorm_to_unorm8(64, 7), 129);
        assert_eq!(unorm_to_unorm8(3, 10), 1);
        assert_eq!(unorm_to_unorm8(63, 10), 16);
        assert_eq!(unorm_to_unorm8(1188, 16), 5);
        assert_eq!(unorm_to_unorm8(u32::MAX, 32), 255);
        for bits in 1..=16 {
            assert_eq!(unorm_to_unorm8((1 << bits) - 1, bits), 255, "{bits}");
        }
    }

    #[test]
    fn formats_place_components() {
        let b = [10u8, 20, 30, 40, 50, 60, 70, 80];
        assert_eq!(
            colors(gl::RGBA, gl::UNSIGNED_BYTE, 2, &b)[1],
            [50, 60, 70, 80]
        );
        assert_eq!(
            colors(gl::BGRA, gl::UNSIGNED_BYTE, 2, &b)[0],
            [30, 20, 10, 40]
        );
        assert_eq!(
            colors(gl::BGR, gl::UNSIGNED_BYTE, 2, &b)[1],
            [60, 50, 40, 255]
        );
        assert_eq!(
            colors(gl::GREEN, gl::UNSIGNED_BYTE, 1, &b)[0],
            [0, 10, 0, 255]
        );
        assert_eq!(
            colors(gl::ALPHA, gl::UNSIGNED_BYTE, 1, &b)[0],
            [0, 0, 0, 10]
        );
        assert_eq!(
            colors(gl::LUMINANCE, gl::UNSIGNED_BYTE, 1, &b)[0],
            [10, 10, 10, 255]
        );
        assert_eq!(
            colors(gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, 1, &b)[0],
            [10, 10, 10, 20]
        );
    }

    #[test]
    fn signed_and_wide_types() {
        let bytes = [0x80u8, 0xFF, 1, 64, 127];
        let got: Vec<u8> = colors(gl::RED, gl::BYTE, 5, &bytes)
            .iter()
            .map(|c| c[0])
            .collect();
        assert_eq!(got, [0, 0, 2, 129, 255]);
        let ints: Vec<u8> = [-5i32, 0x3FFF_FFFF, i32::MAX]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let got: Vec<u8> = colors(gl::RED, gl::INT, 3, &ints)
            .iter()
            .map(|c| c[0])
            .collect();
        assert_eq!(got, [0, 127, 255]);
        let floats: Vec<u8> = [-1.0f32, 0.5, 2.0, f32::NAN]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let got: Vec<u8> = colors(gl::RED, gl::FLOAT, 4, &floats)
            .iter()
            .map(|c| c[0])
            .collect();
        assert_eq!(got, [0, 128, 255, 0]);
    }

    #[test]
    fn packed_types_and_byte_swapping() {
        // GL_UNSIGNED_SHORT_5_6_5: red in the high bits.
        let v: u16 = (3 << 11) | (16 << 5) | 31;
        let c = colors(gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 1, &v.to_ne_bytes());
        assert_eq!(c[0], [24, 65, 255, 255]);
        let c = colors(gl::RGB, gl::UNSIGNED_SHORT_5_6_5_REV, 1, &v.to_ne_bytes());
        assert_eq!(c[0], [255, 65, 24, 255]);
        // GL_UNSIGNED_SHORT_1_5_5_5_REV with GL_BGRA: blue in the low bits.
        let v: u16 = 0x0843;
        let c = colors(
            gl::BGRA,
            gl::UNSIGNED_SHORT_1_5_5_5_REV,
            1,
            &v.to_ne_bytes(),
        );
        assert_eq!(c[0], [16, 16, 24, 0]);
        let swapped = PixelStore {
            swap_bytes: true,
            alignment: 1,
            ..PixelStore::default()
        };
        let data = 0x1234u16.swap_bytes().to_ne_bytes();
        let image = Image::new(1, 1, gl::RED, gl::UNSIGNED_SHORT, &swapped, &data).unwrap();
        let mut row = [[0.0; 4]];
        image.color_row(0, &mut row);
        assert_eq!(to_unorm8(row[0][0]), unorm_to_unorm8(0x1234, 16));
    }

    #[test]
    fn depth_matches_mesa() {
        // z24 values read back from Mesa 22.3 after glDrawPixels(GL_DEPTH_COMPONENT).
        let z24 = |ty: Basic, v: u32| quantize_fragment_depth(depth(ty, v), 24);
        assert_eq!(z24(Basic::UnsignedShort, 32768), 8_388_735);
        assert_eq!(z24(Basic::UnsignedShort, 255), 65281);
        assert_eq!(z24(Basic::UnsignedShort, 65534), 16_776_959);
        assert_eq!(z24(Basic::UnsignedByte, 97), 6_381_922);
        assert_eq!(z24(Basic::Byte, 1), 197_379);
        assert_eq!(z24(Basic::Byte, 96), 12_698_051);
        assert_eq!(z24(Basic::Byte, 0), 0);
        assert_eq!(z24(Basic::Short, 128), 65792);
        assert_eq!(z24(Basic::Int, 0x4000_0000), 8_388_608);
        assert_eq!(z24(Basic::UnsignedInt, 0x8000_0000), 8_388_608);
        assert_eq!(z24(Basic::UnsignedInt, 0x7FFF_FFFF), 8_388_606);
        assert_eq!(z24(Basic::Float, 0.3f32.to_bits()), 5_033_164);
    }

    #[test]
    fn stencil_indices_keep_the_low_byte() {
        let floats: Vec<u8> = [-1.5f32, 2.5, 300.7, 255.9]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let image = Image::new(4, 1, gl::STENCIL_INDEX, gl::FLOAT, &store(1), &floats).unwrap();
        let mut row = [0u8; 4];
        image.index_row(0, &mut row);
        assert_eq!(row, [255, 2, 44, 255]);
        let ints: Vec<u8> = [-1i32, -200, 1000, 1]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let image = Image::new(4, 1, gl::STENCIL_INDEX, gl::INT, &store(1), &ints).unwrap();
        image.index_row(0, &mut row);
        assert_eq!(row, [255, 56, 232, 1]);
    }

    #[test]
    fn bitmaps_follow_the_unpack_store() {
        // Two rows of 10 bits, rows padded to 4 bytes, one pixel skipped.
        let st = PixelStore {
            skip_pixels: 1,
            ..PixelStore::default()
        };
        let data = [
            0b0100_0000,
            0b1100_0000,
            0,
            0,
            0b1000_0000,
            0b0010_0000,
            0,
            0,
        ];
        let image = Image::bitmap(10, 2, &st, &data).unwrap();
        let row0: Vec<bool> = (0..10).map(|i| image.bit(i, 0)).collect();
        assert_eq!(
            row0,
            [true, false, false, false, false, false, false, true, true, false]
        );
        assert!(!image.bit(0, 1) && image.bit(9, 1));
        let lsb = PixelStore {
            lsb_first: true,
            alignment: 1,
            ..PixelStore::default()
        };
        let image = Image::bitmap(9, 1, &lsb, &[0b0000_0101, 1]).unwrap();
        let bits: Vec<bool> = (0..9).map(|i| image.bit(i, 0)).collect();
        assert_eq!(
            bits,
            [true, false, true, false, false, false, false, false, true]
        );
        assert!(Image::bitmap(9, 1, &lsb, &[0]).is_err(), "too few bytes");
    }

    #[test]
    fn errors_are_mesas() {
        assert_eq!(
            parse(gl::COLOR_INDEX, gl::BITMAP),
            Ok((Kind::ColorIndex, Type::Bitmap))
        );
        assert_eq!(
            parse(gl::COLOR_INDEX, gl::FLOAT).map(|k| k.0),
            Ok(Kind::ColorIndex)
        );
        let code = |f, t| parse(f, t).unwrap_err().code();
        assert_eq!(code(gl::RGBA, gl::BITMAP), gl::INVALID_ENUM);
        assert_eq!(code(gl::DEPTH_COMPONENT, gl::BITMAP), gl::INVALID_ENUM);
        assert_eq!(
            code(gl::RGB, gl::UNSIGNED_SHORT_4_4_4_4),
            gl::INVALID_OPERATION
        );
        assert_eq!(code(0x1234, gl::UNSIGNED_BYTE), gl::INVALID_ENUM);
        assert_eq!(
            image_size(3, 2, gl::RGB, gl::UNSIGNED_BYTE, &store(4)),
            Ok(12 + 9)
        );
        assert_eq!(bitmap_size(13, 3, &store(1)), Ok(6));
    }

    #[test]
    fn byte_rows_equal_rounded_float_rows() {
        let data: Vec<u8> = (0..=255u8)
            .cycle()
            .take(8 * 4 * 3)
            .map(|b| b.wrapping_mul(37))
            .collect();
        for &(format, ty, width) in &[
            (gl::RGBA, gl::UNSIGNED_BYTE, 8),
            (gl::BGRA, gl::UNSIGNED_BYTE, 8),
            (gl::RGB, gl::UNSIGNED_SHORT, 4),
            (gl::LUMINANCE_ALPHA, gl::BYTE, 8),
            (gl::ALPHA, gl::INT, 8),
            (gl::BGRA, gl::UNSIGNED_INT_2_10_10_10_REV, 8),
            (gl::RGB, gl::UNSIGNED_BYTE_3_3_2, 8),
            (gl::COLOR_INDEX, gl::UNSIGNED_BYTE, 8),
        ] {
            let image = Image::new(width, 1, format, ty, &store(1), &data).unwrap();
            let mut floats = vec![[0.0; 4]; width];
            let mut bytes = vec![[0u8; 4]; width];
            image.color_row(0, &mut floats);
            assert!(image.color_row_unorm8(0, &mut bytes));
            let rounded: Vec<[u8; 4]> = floats.iter().map(|c| c.map(to_unorm8)).collect();
            assert_eq!(bytes, rounded, "{format:#x} {ty:#x}");
        }
        let image = Image::new(1, 1, gl::RED, gl::FLOAT, &store(1), &data).unwrap();
        assert!(!image.color_row_unorm8(0, &mut [[0; 4]]));
    }

    #[test]
    fn short_memory_is_refused_not_read() {
        let e = Image::new(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &store(4), &[0; 15]);
        assert_eq!(e.unwrap_err().code(), gl::INVALID_OPERATION);
    }
}
