//! `glReadPixels` packing: framebuffer values to client memory (GL 1.5 §4.3.2).
//!
//! The plan is Mesa's "validate, then pick a specialised path": [`packed_size`] checks the
//! arguments and lays the image out; [`pack`] clips the region to the framebuffer (the
//! pixels outside it are not written, their bytes keep what they held, as in Mesa) and
//! writes row by row. `GL_RGBA`/`GL_UNSIGNED_BYTE` rows are a plain copy and
//! `GL_BGRA`/`GL_UNSIGNED_BYTE` a byte shuffle (twice the generic writer's speed); every
//! other pair goes through one generic writer: a per-component conversion (trait `Value`)
//! feeding an element writer (trait `Elem`) that stores native-endian bytes, reversed
//! when `swap_bytes`. Packed types look their fields up in per-call tables.
//!
//! The conversions are the ones Mesa 22.3 applies (each checked against it, see
//! `tests.rs`), which are not always GL 1.x table 2.9:
//!
//! - Colour to a component of `n` bits (unsigned types and packed fields; signed types
//!   use `n - 1` bits and never go negative) rescales the 8-bit value exactly in
//!   integers: `(c * (2^n-1) + 127) / 255` when narrowing, bit replication when widening
//!   (`c * 257` for 16 bits, `c * 0x01010101` for 32). `GL_BYTE` is thus `c >> 1`, not
//!   the GL 1.x `(255c - 1) / 2`. `GL_FLOAT` is `c * (1.0f / 255)`.
//! - `GL_LUMINANCE` is `L = min(R + G + B, 1)` in float (`GL_LUMINANCE_ALPHA` takes A
//!   through the same float path), then round-to-nearest-even to the type. Mesa's
//!   32-bit results wrap: a full-intensity L reads as 0 for `GL_UNSIGNED_INT` and as
//!   `i32::MIN` for `GL_INT`; softgl reproduces that.
//! - Depth is `z / (2^bits - 1)` as a float (computed in double for more than 16 bits),
//!   then Mesa's `_mesa_pack_depth_span`: truncation for `GL_UNSIGNED_BYTE`, `GL_BYTE`
//!   (`(trunc(255 d) - 1) / 2`), `GL_SHORT` (the same with 65535) and `GL_INT`,
//!   round-to-nearest-even for `GL_UNSIGNED_SHORT`. `GL_UNSIGNED_INT` replicates the
//!   stored bits (24-bit `z` reads `(z << 8) | (z >> 16)`) unless `swap_bytes` is set,
//!   when Mesa takes the float path (`trunc(d * (2^32 - 1))`).
//! - Stencil indices are copied; `GL_BYTE` keeps the low 7 bits (`s & 0x7f`) as Mesa does;
//!   `GL_BITMAP` writes bit `s != 0`.
//!
//! `GL_BITMAP` cannot be compared with Mesa 22.3, whose `glReadPixels(GL_STENCIL_INDEX,
//! GL_BITMAP)` never returns. softgl follows the spec: bit `skip_pixels mod 8` of byte
//! `skip_pixels / 8` is the first pixel, and only the bits of read pixels change.

use super::format::{self, Basic, Format, Packed, Type};
use super::layout::{Layout, PixelSize};
use super::{gl, PackError, PixelStore, ReadSource};

/// A validated `glReadPixels` call: what to write and where.
struct Plan {
    format: Format,
    ty: Type,
    layout: Layout,
}

fn plan(
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    store: &PixelStore,
    src: &ReadSource,
) -> Result<Plan, PackError> {
    let (Ok(w), Ok(h)) = (usize::try_from(width), usize::try_from(height)) else {
        return Err(PackError::InvalidValue(
            "width and height must not be negative",
        ));
    };
    // Mesa looks for the buffer before it looks at the type.
    if format == gl::DEPTH_COMPONENT && src.depth.is_none() {
        return Err(PackError::InvalidOperation(
            "there is no depth buffer to read",
        ));
    }
    if format == gl::STENCIL_INDEX && src.stencil.is_none() {
        return Err(PackError::InvalidOperation(
            "there is no stencil buffer to read",
        ));
    }
    if format == gl::DEPTH_STENCIL && (src.depth.is_none() || src.stencil.is_none()) {
        return Err(PackError::InvalidOperation(
            "GL_DEPTH_STENCIL reads a depth and a stencil buffer",
        ));
    }
    let (format, ty) = format::parse(format, ty)?;
    let pixel = format::pixel_bytes(format, ty).map_or(PixelSize::Bit, PixelSize::Bytes);
    let layout = Layout::new(store, w, h, pixel)?;
    Ok(Plan { format, ty, layout })
}

/// Validates format/type (`GL_INVALID_ENUM` for unknown ones, `GL_INVALID_OPERATION` for
/// `GL_DEPTH_COMPONENT` without a depth buffer, `GL_STENCIL_INDEX` without a stencil
/// buffer, `GL_COLOR_INDEX`, or a packed type whose component count does not fit the
/// format) and width/height (negative: `GL_INVALID_VALUE`), and returns the number of
/// bytes the destination must have from its start to the last byte written (0 when
/// width or height is 0). An image too large for `usize` is `GL_INVALID_VALUE`.
pub fn packed_size(
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    store: &PixelStore,
    src: &ReadSource,
) -> Result<usize, PackError> {
    Ok(plan(width, height, format, ty, store, src)?.layout.size)
}

/// Packs the window `region` (x, y, width, height) of `format_type` (glReadPixels'
/// format and type) into `dst`, which must hold at least
/// [`packed_size`] bytes (else `GL_INVALID_OPERATION`, as `glReadnPixels` does). Pixels
/// of the region outside the source (negative x/y or beyond width/height) are not
/// written: their bytes in `dst` stay as they were (as Mesa does). A source whose
/// buffers are shorter than `width * height` is `GL_INVALID_OPERATION`.
pub fn pack(
    region: [i32; 4],
    format_type: (u32, u32),
    store: &PixelStore,
    src: &ReadSource,
    dst: &mut [u8],
) -> Result<(), PackError> {
    pack_with(region, format_type, store, src, None, dst)
}

/// [`pack`] with the colour given as floats (`colors`, one per pixel of `src`, not
/// clamped), as glReadPixels has it after the pixel transfer operations: each client
/// type converts the float (Mesa's `_mesa_float_to_unorm` / `_mesa_float_to_snorm`;
/// GL_FLOAT keeps it). Packed types take the float rounded to 8 bits first.
pub fn pack_float_color(
    region: [i32; 4],
    format_type: (u32, u32),
    store: &PixelStore,
    src: &ReadSource,
    colors: &[[f32; 4]],
    dst: &mut [u8],
) -> Result<(), PackError> {
    if colors.len() < src.color.len() {
        return Err(PackError::InvalidOperation(
            "the read buffer is smaller than its size",
        ));
    }
    pack_with(region, format_type, store, src, Some(colors), dst)
}

fn pack_with(
    [x, y, width, height]: [i32; 4],
    (format, ty): (u32, u32),
    store: &PixelStore,
    src: &ReadSource,
    colors: Option<&[[f32; 4]]>,
    dst: &mut [u8],
) -> Result<(), PackError> {
    let plan = plan(width, height, format, ty, store, src)?;
    if dst.len() < plan.layout.size {
        return Err(PackError::InvalidOperation(
            "the destination is smaller than the image",
        ));
    }
    let pixels = src.width.checked_mul(src.height);
    let holds = |len: usize| pixels.is_some_and(|n| len >= n);
    let source_ok = match plan.format {
        Format::DepthComponent => src
            .depth
            .is_some_and(|(z, bits)| holds(z.len()) && valid_depth_bits(bits)),
        Format::StencilIndex => src.stencil.is_some_and(|s| holds(s.len())),
        Format::DepthStencil => {
            src.depth
                .is_some_and(|(z, bits)| holds(z.len()) && valid_depth_bits(bits))
                && src.stencil.is_some_and(|s| holds(s.len()))
        }
        _ => holds(src.color.len()),
    };
    if !source_ok {
        return Err(PackError::InvalidOperation(
            "the read buffer is smaller than its size",
        ));
    }

    let (Some((dx, x0, n)), Some((dy, y0, rows))) =
        (clip(x, width, src.width), clip(y, height, src.height))
    else {
        return Ok(());
    };
    let rows_writer = Rows::new(plan.format, plan.ty, store.swap_bytes, colors.is_some());
    for r in 0..rows {
        let first = (y0 + r) * src.width + x0;
        let range = first..first + n;
        let row_start = plan.layout.row_start(dy + r);
        let skip = plan.layout.skip_pixels + dx;
        match plan.layout.pixel {
            PixelSize::Bytes(bpp) => {
                let start = row_start + skip * bpp;
                rows_writer.write(&mut dst[start..start + n * bpp], src, colors, range);
            }
            PixelSize::Bit => {
                let stencil = src.stencil.unwrap_or_default();
                write_bits(
                    &mut dst[row_start..],
                    skip,
                    store.lsb_first,
                    &stencil[range],
                );
            }
        }
    }
    Ok(())
}

/// Clips `len` pixels from `start` to `0..limit`: (destination pixels skipped, first
/// source pixel, count), or `None` when nothing is left. In i64, so `start + len`
/// cannot overflow.
fn clip(start: i32, len: i32, limit: usize) -> Option<(usize, usize, usize)> {
    let limit = i64::try_from(limit).unwrap_or(i64::MAX);
    let (start, len) = (i64::from(start), i64::from(len));
    let lo = start.max(0);
    let hi = (start + len).min(limit);
    (lo < hi).then(|| ((lo - start) as usize, lo as usize, (hi - lo) as usize))
}

/// The row writer for one call's format and type, picked once before the rows. The
/// `bool`s are `swap_bytes`.
enum Rows {
    /// `GL_RGBA`/`GL_UNSIGNED_BYTE`: the framebuffer's own bytes.
    Rgba8,
    /// `GL_BGRA`/`GL_UNSIGNED_BYTE`: a byte shuffle (twice the generic writer's speed:
    /// 1024x1024 in 0.8 ms instead of 1.4 ms).
    Bgra8,
    /// Colour channels, in the format's order.
    Channels(Basic, &'static [usize], bool),
    /// `GL_LUMINANCE` (1 component) or `GL_LUMINANCE_ALPHA` (2).
    Luminance(Basic, usize, bool),
    Packed(PackedFields, bool),
    Depth(Basic, bool),
    Stencil(Basic, bool),
    /// `GL_DEPTH_STENCIL` / `GL_UNSIGNED_INT_24_8`.
    DepthStencil(bool),
    /// `GL_DEPTH_STENCIL` / `GL_FLOAT_32_UNSIGNED_INT_24_8_REV`.
    DepthStencil32F(bool),
    /// `GL_BITMAP` rows are written by `write_bits`.
    Bits,
}

impl Rows {
    /// `float`: the colour comes as floats (no byte-copy shortcuts).
    fn new(format: Format, ty: Type, swap: bool, float: bool) -> Rows {
        match (format, ty, format.channels()) {
            (_, Type::Bitmap, _) => Rows::Bits,
            (_, Type::DepthStencil24_8, _) => Rows::DepthStencil(swap),
            (_, Type::DepthStencil32F, _) => Rows::DepthStencil32F(swap),
            (Format::DepthComponent, Type::Basic(b), _) => Rows::Depth(b, swap),
            (Format::StencilIndex, Type::Basic(b), _) => Rows::Stencil(b, swap),
            (Format::Rgba, Type::Basic(Basic::UnsignedByte), _) if !float => Rows::Rgba8,
            (Format::Bgra, Type::Basic(Basic::UnsignedByte), _) if !float => Rows::Bgra8,
            (_, Type::Basic(b), Some(channels)) => Rows::Channels(b, channels, swap),
            (_, Type::Basic(b), None) => Rows::Luminance(b, format.components(), swap),
            (_, Type::Packed(p), channels) => {
                // `format::parse` gives packed types GL_RGB, GL_RGBA or GL_BGRA only.
                let channels = channels.unwrap_or(&[0, 1, 2, 3]);
                Rows::Packed(PackedFields::new(p, channels), swap)
            }
        }
    }

    /// Writes pixels `range` of `src` into `out` (exactly their size).
    fn write(
        &self,
        out: &mut [u8],
        src: &ReadSource,
        floats: Option<&[[f32; 4]]>,
        range: std::ops::Range<usize>,
    ) {
        let color = || &src.color[range.clone()];
        match (self, floats) {
            (&Rows::Channels(b, channels, swap), Some(f)) => {
                let value = |c: &[f32; 4], k: usize| ColorF(c[channels[k]]);
                return write_values(b, out, swap, &f[range], channels.len(), value);
            }
            (&Rows::Luminance(b, comps, swap), Some(f)) => {
                let value = |c: &[f32; 4], k: usize| {
                    ColorF(if k == 0 {
                        (c[0] + c[1] + c[2]).clamp(0.0, 1.0)
                    } else {
                        c[3]
                    })
                };
                return write_values(b, out, swap, &f[range], comps, value);
            }
            (Rows::Packed(fields, swap), Some(f)) => {
                let swap = *swap;
                let bytes: Vec<[u8; 4]> = f[range]
                    .iter()
                    .map(|c| c.map(|v| float_to_unorm(v, 8) as u8))
                    .collect();
                let value = |c: &[u8; 4], _| fields.pixel(c);
                match fields.bytes {
                    1 => write_elems(out, swap, &bytes, 1, |c, k| value(c, k) as u8),
                    2 => write_elems(out, swap, &bytes, 1, |c, k| value(c, k) as u16),
                    _ => write_elems(out, swap, &bytes, 1, value),
                }
                return;
            }
            _ => {}
        }
        match *self {
            Rows::Rgba8 => out.copy_from_slice(color().as_flattened()),
            Rows::Bgra8 => {
                for (o, c) in out.chunks_exact_mut(4).zip(color()) {
                    o.copy_from_slice(&[c[2], c[1], c[0], c[3]]);
                }
            }
            Rows::Channels(b, channels, swap) => {
                let value = |c: &[u8; 4], k: usize| Channel(c[channels[k]]);
                write_values(b, out, swap, color(), channels.len(), value);
            }
            Rows::Luminance(b, comps, swap) => {
                write_values(b, out, swap, color(), comps, luminance_alpha);
            }
            Rows::Packed(ref fields, swap) => {
                let value = |c: &[u8; 4], _| fields.pixel(c);
                match fields.bytes {
                    1 => write_elems(out, swap, color(), 1, |c, k| value(c, k) as u8),
                    2 => write_elems(out, swap, color(), 1, |c, k| value(c, k) as u16),
                    _ => write_elems(out, swap, color(), 1, value),
                }
            }
            Rows::Depth(b, swap) => {
                let (z, bits) = src.depth.unwrap_or_default();
                let exact = !swap && !src.texture_depth;
                let value = |&z: &u32, _| Depth::new(z, bits, exact);
                write_values(b, out, swap, &z[range], 1, value);
            }
            Rows::Stencil(b, swap) => {
                let s = src.stencil.unwrap_or_default();
                write_values(b, out, swap, &s[range], 1, |&s, _| Stencil(s));
            }
            Rows::DepthStencil(swap) | Rows::DepthStencil32F(swap) => {
                let (z, bits) = src.depth.unwrap_or_default();
                let s = src.stencil.unwrap_or_default();
                let pairs: Vec<(u32, u8)> = z[range.clone()]
                    .iter()
                    .zip(&s[range])
                    .map(|(&z, &s)| (z, s))
                    .collect();
                if let Rows::DepthStencil32F(_) = self {
                    // The depth's float, then the stencil index in a word of its own
                    // (Mesa's `_mesa_pack_depth_stencil_span`, which swaps the bytes of
                    // as many words as there are pixels: the first half of the row).
                    write_elems(out, false, &pairs, 2, |&(z, s), k| match k {
                        0 => Depth::new(z, bits, false).d.to_bits(),
                        _ => u32::from(s),
                    });
                    if swap {
                        out.chunks_exact_mut(4)
                            .take(pairs.len())
                            .for_each(<[u8]>::reverse);
                    }
                } else {
                    write_elems(out, swap, &pairs, 1, |&(z, s), _| {
                        depth_stencil_word(z, bits, s)
                    });
                }
            }
            Rows::Bits => {}
        }
    }
}

/// Sets bit `bit0 + i` of `out` (MSB first unless `lsb_first`) to `stencil[i] != 0`.
fn write_bits(out: &mut [u8], bit0: usize, lsb_first: bool, stencil: &[u8]) {
    for (i, &s) in stencil.iter().enumerate() {
        let bit = bit0 + i;
        let mask = if lsb_first {
            1u8 << (bit % 8)
        } else {
            0x80u8 >> (bit % 8)
        };
        if let Some(byte) = out.get_mut(bit / 8) {
            if s != 0 {
                *byte |= mask;
            } else {
                *byte &= !mask;
            }
        }
    }
}

/// A client element type: stored as its native-endian bytes, reversed for `swap_bytes`.
trait Elem: Copy {
    const SIZE: usize;
    fn store(self, out: &mut [u8], swap: bool);
}

macro_rules! impl_elem {
    ($($t:ty),*) => {$(
        impl Elem for $t {
            const SIZE: usize = std::mem::size_of::<$t>();
            fn store(self, out: &mut [u8], swap: bool) {
                let mut bytes = self.to_ne_bytes();
                if swap {
                    bytes.reverse();
                }
                out.copy_from_slice(&bytes);
            }
        }
    )*};
}
impl_elem!(u8, i8, u16, i16, u32, i32, f32);

/// Stores `comps` elements per pixel of `px`, component `k` of pixel `p` being
/// `elem(p, k)`, into `out` (exactly that many elements long).
fn write_elems<T: Elem, P>(
    out: &mut [u8],
    swap: bool,
    px: &[P],
    comps: usize,
    elem: impl Fn(&P, usize) -> T,
) {
    for (pixel, p) in out.chunks_exact_mut(T::SIZE * comps).zip(px) {
        for (k, e) in pixel.chunks_exact_mut(T::SIZE).enumerate() {
            elem(p, k).store(e, swap);
        }
    }
}

/// A framebuffer value on its way out: its conversion to each unpacked client type.
trait Value: Copy {
    fn ubyte(self) -> u8;
    fn byte(self) -> i8;
    fn ushort(self) -> u16;
    fn short(self) -> i16;
    fn uint(self) -> u32;
    fn int(self) -> i32;
    fn float(self) -> f32;
}

/// Like [`write_elems`], with the components given as [`Value`]s converted to `ty`.
fn write_values<V: Value, P>(
    ty: Basic,
    out: &mut [u8],
    swap: bool,
    px: &[P],
    comps: usize,
    value: impl Fn(&P, usize) -> V,
) {
    let v = &value;
    match ty {
        Basic::UnsignedByte => write_elems(out, swap, px, comps, |p, k| v(p, k).ubyte()),
        Basic::Byte => write_elems(out, swap, px, comps, |p, k| v(p, k).byte()),
        Basic::UnsignedShort => write_elems(out, swap, px, comps, |p, k| v(p, k).ushort()),
        Basic::Short => write_elems(out, swap, px, comps, |p, k| v(p, k).short()),
        Basic::UnsignedInt => write_elems(out, swap, px, comps, |p, k| v(p, k).uint()),
        Basic::Int => write_elems(out, swap, px, comps, |p, k| v(p, k).int()),
        Basic::Float => write_elems(out, swap, px, comps, |p, k| v(p, k).float()),
    }
}

/// The 8-bit colour channel `c` as an unsigned normalized `bits`-bit integer (1..=32),
/// rescaled as Mesa's `_mesa_unorm_to_unorm` does: rounded when narrowing, by
/// replicating the high bits when widening.
fn unorm8_to_unorm(c: u8, bits: u32) -> u32 {
    let c = u64::from(c);
    let max = (1u64 << bits) - 1;
    let v = match bits {
        0..=7 => (c * max + 127) / 255,
        8 => c,
        _ => {
            let frac = bits % 8;
            c * (max / 255) + if frac == 0 { 0 } else { c >> (8 - frac) }
        }
    };
    v as u32
}

fn unorm8_to_float(c: u8) -> f32 {
    f32::from(c) * (1.0 / 255.0)
}

/// A colour channel read directly (every colour format but the luminance ones).
#[derive(Clone, Copy)]
struct Channel(u8);

impl Value for Channel {
    fn ubyte(self) -> u8 {
        self.0
    }
    fn byte(self) -> i8 {
        unorm8_to_unorm(self.0, 7) as i8
    }
    fn ushort(self) -> u16 {
        unorm8_to_unorm(self.0, 16) as u16
    }
    fn short(self) -> i16 {
        unorm8_to_unorm(self.0, 15) as i16
    }
    fn uint(self) -> u32 {
        unorm8_to_unorm(self.0, 32)
    }
    fn int(self) -> i32 {
        unorm8_to_unorm(self.0, 31) as i32
    }
    fn float(self) -> f32 {
        unorm8_to_float(self.0)
    }
}

/// The fields of a packed type, as lookup tables: for each component, its channel and
/// every 8-bit value already rescaled to the field width and shifted into place (the
/// first component in the high bits, in the low bits for `_REV` types). Built once per
/// call, it makes a pixel a few loads and ORs: 4x faster than converting each field
/// (1024x1024 `GL_RGB`/`GL_UNSIGNED_SHORT_5_6_5`: 6.3 ms before, 1.4 ms).
struct PackedFields {
    /// Size of the packed integer in bytes.
    bytes: usize,
    fields: Vec<(usize, [u32; 256])>,
}

impl PackedFields {
    fn new(p: Packed, channels: &[usize]) -> PackedFields {
        let total: u32 = p.bits.iter().sum();
        let mut used = 0u32;
        let fields = p
            .bits
            .iter()
            .zip(channels)
            .map(|(&bits, &ch)| {
                let shift = if p.reversed {
                    used
                } else {
                    total - used - bits
                };
                used += bits;
                let mut table = [0u32; 256];
                for (c, entry) in (0..=u8::MAX).zip(table.iter_mut()) {
                    *entry = unorm8_to_unorm(c, bits) << shift;
                }
                (ch, table)
            })
            .collect();
        PackedFields {
            bytes: p.bytes,
            fields,
        }
    }

    fn pixel(&self, c: &[u8; 4]) -> u32 {
        self.fields
            .iter()
            .fold(0, |v, (ch, table)| v | table[usize::from(c[*ch])])
    }
}

/// A colour value on Mesa's float path (luminance): rounded to nearest even, with
/// Mesa's wrap-around at 32 bits.
#[derive(Clone, Copy)]
struct ColorF(f32);

/// Mesa's `_mesa_float_to_unorm`: `f` in [0, 1] to `bits` bits.
fn float_to_unorm(f: f32, bits: u32) -> u32 {
    let max = ((1u64 << bits) - 1) as f32;
    if f < 0.0 {
        0
    } else if f > 1.0 {
        max as u32
    } else {
        // Mesa's lrintf result goes through `int`: 2^32 (1.0 at 32 bits) wraps to 0.
        (f * max).round_ties_even() as i64 as u32
    }
}

/// Mesa's `_mesa_float_to_snorm`: `f` in [-1, 1] to `bits` bits.
fn float_to_snorm(f: f32, bits: u32) -> i32 {
    let max = ((1u64 << (bits - 1)) - 1) as f32;
    if f < -1.0 {
        -(max as i32)
    } else if f > 1.0 {
        max as i32
    } else {
        // 2^31 - 1 is 2^31 as a float: 1.0 wraps to i32::MIN, as in Mesa.
        (f * max).round_ties_even() as i64 as i32
    }
}

impl Value for ColorF {
    fn ubyte(self) -> u8 {
        float_to_unorm(self.0, 8) as u8
    }
    fn byte(self) -> i8 {
        float_to_snorm(self.0, 8) as i8
    }
    fn ushort(self) -> u16 {
        float_to_unorm(self.0, 16) as u16
    }
    fn short(self) -> i16 {
        float_to_snorm(self.0, 16) as i16
    }
    fn uint(self) -> u32 {
        float_to_unorm(self.0, 32)
    }
    fn int(self) -> i32 {
        float_to_snorm(self.0, 32)
    }
    fn float(self) -> f32 {
        self.0
    }
}

/// Component `k` of a `GL_LUMINANCE_ALPHA` pixel, as a float: luminance
/// `min(R + G + B, 1)`, then alpha.
fn luminance_alpha(c: &[u8; 4], k: usize) -> ColorF {
    if k == 0 {
        let [r, g, b, _] = c.map(unorm8_to_float);
        ColorF((r + g + b).clamp(0.0, 1.0))
    } else {
        ColorF(unorm8_to_float(c[3]))
    }
}

/// A depth value: its float in [0, 1] and its `GL_UNSIGNED_INT` result.
#[derive(Clone, Copy)]
struct Depth {
    d: f32,
    uint: u32,
}

impl Depth {
    /// `z` of `bits` bits (1..=32). With `exact_uint`, `GL_UNSIGNED_INT` replicates the
    /// stored bits instead of converting the float (Mesa's `read_uint_depth_pixels`).
    fn new(z: u32, bits: u32, exact_uint: bool) -> Depth {
        if bits == crate::numeric::FLOAT_DEPTH {
            // The float as stored (Mesa's `_mesa_unpack_float_z_row` copies it).
            let d = crate::numeric::float_depth(z);
            let uint = (f64::from(d) * 4294967295.0) as u32;
            return Depth { d, uint };
        }
        let max = u32::MAX >> (32 - bits);
        let z = z.min(max);
        let d = if bits <= 16 {
            z as f32 * (1.0 / max as f32)
        } else {
            (f64::from(z) * (1.0 / f64::from(max))) as f32
        };
        let uint = if exact_uint {
            let mut v = z << (32 - bits);
            let mut filled = bits;
            while filled < 32 {
                v |= v >> filled;
                filled *= 2;
            }
            v
        } else {
            (f64::from(d) * 4294967295.0) as u32
        };
        Depth { d, uint }
    }
}

impl Value for Depth {
    fn ubyte(self) -> u8 {
        (self.d * 255.0) as u8
    }
    fn byte(self) -> i8 {
        (((self.d * 255.0) as i32 - 1) / 2) as i8
    }
    fn ushort(self) -> u16 {
        (self.d * 65535.0).round_ties_even() as u16
    }
    fn short(self) -> i16 {
        (((self.d * 65535.0) as i32 - 1) / 2) as i16
    }
    fn uint(self) -> u32 {
        self.uint
    }
    fn int(self) -> i32 {
        (2147483647.0 * f64::from(self.d)) as i32
    }
    fn float(self) -> f32 {
        self.d
    }
}

/// Whether a source's depth `bits` are a depth buffer's (1 to 32, or float).
fn valid_depth_bits(bits: u32) -> bool {
    (1..=32).contains(&bits) || bits == crate::numeric::FLOAT_DEPTH
}

/// A depth `z` of `bits` bits and a stencil index as one GL_UNSIGNED_INT_24_8 word:
/// 24-bit depth copied (Mesa's Z24S8 row copy), other sizes through the float truncated
/// to 24 bits (`_mesa_pack_depth_stencil_span`).
fn depth_stencil_word(z: u32, bits: u32, s: u8) -> u32 {
    let z24 = if bits == 24 {
        z.min(0xff_ffff)
    } else {
        (f64::from(Depth::new(z, bits, false).d) * f64::from(0xff_ffffu32)) as u32
    };
    z24 << 8 | u32::from(s)
}

/// A stencil index.
#[derive(Clone, Copy)]
struct Stencil(u8);

impl Value for Stencil {
    fn ubyte(self) -> u8 {
        self.0
    }
    fn byte(self) -> i8 {
        (self.0 & 0x7f) as i8
    }
    fn ushort(self) -> u16 {
        self.0.into()
    }
    fn short(self) -> i16 {
        self.0.into()
    }
    fn uint(self) -> u32 {
        self.0.into()
    }
    fn int(self) -> i32 {
        self.0.into()
    }
    fn float(self) -> f32 {
        self.0.into()
    }
}
