//! The `format` and `type` arguments of the pixel commands: what each pair means and
//! which GL error a bad pair raises.
//!
//! The error rules are Mesa's `_mesa_error_check_format_and_type` (measured on Mesa 22.3,
//! see `testdata/mesa_readpixels.txt`): a packed type is checked against the format
//! first, so `GL_UNSIGNED_SHORT_5_6_5` with anything but `GL_RGB` is
//! `GL_INVALID_OPERATION` even when the format itself is unknown; then an unknown format
//! or a type the format does not take is `GL_INVALID_ENUM`; and `GL_COLOR_INDEX` is
//! `GL_INVALID_OPERATION` because softgl only has RGBA visuals.

use super::{gl, PackError};

/// A client-memory pixel format (GL 1.5 table 3.6, less `GL_COLOR_INDEX`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Rgba,
    Rgb,
    Bgra,
    Bgr,
    Red,
    Green,
    Blue,
    Alpha,
    Luminance,
    LuminanceAlpha,
    DepthComponent,
    StencilIndex,
    /// EXT_packed_depth_stencil's GL_DEPTH_STENCIL: depth and stencil in one
    /// GL_UNSIGNED_INT_24_8 per pixel.
    DepthStencil,
}

impl Format {
    fn from_gl(format: u32) -> Option<Format> {
        Some(match format {
            gl::RGBA => Format::Rgba,
            gl::RGB => Format::Rgb,
            gl::BGRA => Format::Bgra,
            gl::BGR => Format::Bgr,
            gl::RED => Format::Red,
            gl::GREEN => Format::Green,
            gl::BLUE => Format::Blue,
            gl::ALPHA => Format::Alpha,
            gl::LUMINANCE => Format::Luminance,
            gl::LUMINANCE_ALPHA => Format::LuminanceAlpha,
            gl::DEPTH_COMPONENT => Format::DepthComponent,
            gl::STENCIL_INDEX => Format::StencilIndex,
            gl::DEPTH_STENCIL => Format::DepthStencil,
            _ => return None,
        })
    }

    /// For formats whose components are framebuffer colour channels, the channel
    /// (0 = R, 1 = G, 2 = B, 3 = A) of each component in memory order.
    pub fn channels(self) -> Option<&'static [usize]> {
        Some(match self {
            Format::Rgba => &[0, 1, 2, 3],
            Format::Rgb => &[0, 1, 2],
            Format::Bgra => &[2, 1, 0, 3],
            Format::Bgr => &[2, 1, 0],
            Format::Red => &[0],
            Format::Green => &[1],
            Format::Blue => &[2],
            Format::Alpha => &[3],
            Format::Luminance
            | Format::LuminanceAlpha
            | Format::DepthComponent
            | Format::StencilIndex
            | Format::DepthStencil => return None,
        })
    }

    /// Components per pixel.
    pub fn components(self) -> usize {
        match self {
            Format::Luminance
            | Format::DepthComponent
            | Format::StencilIndex
            | Format::DepthStencil => 1,
            Format::LuminanceAlpha => 2,
            colour => colour.channels().map_or(1, <[usize]>::len),
        }
    }
}

/// One of the seven unpacked component types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Basic {
    UnsignedByte,
    Byte,
    UnsignedShort,
    Short,
    UnsignedInt,
    Int,
    Float,
}

impl Basic {
    fn from_gl(ty: u32) -> Option<Basic> {
        Some(match ty {
            gl::UNSIGNED_BYTE => Basic::UnsignedByte,
            gl::BYTE => Basic::Byte,
            gl::UNSIGNED_SHORT => Basic::UnsignedShort,
            gl::SHORT => Basic::Short,
            gl::UNSIGNED_INT => Basic::UnsignedInt,
            gl::INT => Basic::Int,
            gl::FLOAT => Basic::Float,
            _ => return None,
        })
    }

    /// Bytes per component.
    pub fn size(self) -> usize {
        match self {
            Basic::UnsignedByte | Basic::Byte => 1,
            Basic::UnsignedShort | Basic::Short => 2,
            Basic::UnsignedInt | Basic::Int | Basic::Float => 4,
        }
    }
}

/// A GL 1.2 packed type: a whole pixel in one 1-, 2- or 4-byte unsigned integer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packed {
    /// Size of the integer in bytes.
    pub bytes: usize,
    /// Bit width of each component, in the format's component order.
    pub bits: &'static [u32],
    /// `_REV` types put the first component in the least significant bits; the others
    /// put it in the most significant bits.
    pub reversed: bool,
}

impl Packed {
    fn from_gl(ty: u32) -> Option<Packed> {
        let (bytes, bits, reversed): (usize, &'static [u32], bool) = match ty {
            gl::UNSIGNED_BYTE_3_3_2 => (1, &[3, 3, 2], false),
            gl::UNSIGNED_BYTE_2_3_3_REV => (1, &[3, 3, 2], true),
            gl::UNSIGNED_SHORT_5_6_5 => (2, &[5, 6, 5], false),
            gl::UNSIGNED_SHORT_5_6_5_REV => (2, &[5, 6, 5], true),
            gl::UNSIGNED_SHORT_4_4_4_4 => (2, &[4, 4, 4, 4], false),
            gl::UNSIGNED_SHORT_4_4_4_4_REV => (2, &[4, 4, 4, 4], true),
            gl::UNSIGNED_SHORT_5_5_5_1 => (2, &[5, 5, 5, 1], false),
            gl::UNSIGNED_SHORT_1_5_5_5_REV => (2, &[5, 5, 5, 1], true),
            gl::UNSIGNED_INT_8_8_8_8 => (4, &[8, 8, 8, 8], false),
            gl::UNSIGNED_INT_8_8_8_8_REV => (4, &[8, 8, 8, 8], true),
            gl::UNSIGNED_INT_10_10_10_2 => (4, &[10, 10, 10, 2], false),
            gl::UNSIGNED_INT_2_10_10_10_REV => (4, &[10, 10, 10, 2], true),
            _ => return None,
        };
        Some(Packed {
            bytes,
            bits,
            reversed,
        })
    }
}

/// A client-memory component type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Basic(Basic),
    Packed(Packed),
    /// One bit per pixel, `GL_STENCIL_INDEX` only.
    Bitmap,
    /// GL_UNSIGNED_INT_24_8, `GL_DEPTH_STENCIL` only: the depth in the top 24 bits of
    /// a 32-bit unsigned integer, the stencil index in the low 8.
    DepthStencil24_8,
    /// GL_FLOAT_32_UNSIGNED_INT_24_8_REV, `GL_DEPTH_STENCIL` only (ARB_depth_buffer_float):
    /// a float depth then a 32-bit word with the stencil index in its low 8 bits.
    DepthStencil32F,
}

/// Bytes per pixel of a valid pair, or `None` for `GL_BITMAP` (one bit per pixel).
pub fn pixel_bytes(format: Format, ty: Type) -> Option<usize> {
    match ty {
        Type::Basic(b) => Some(b.size() * format.components()),
        Type::Packed(p) => Some(p.bytes),
        Type::DepthStencil24_8 => Some(4),
        Type::DepthStencil32F => Some(8),
        Type::Bitmap => None,
    }
}

/// Validates a `format`/`type` pair, with Mesa's choice of error for each bad pair.
pub fn parse(format: u32, ty: u32) -> Result<(Format, Type), PackError> {
    // Mesa checks GL_UNSIGNED_INT_24_8 against its one format first, as the packed
    // types; GL_DEPTH_STENCIL takes no other type (GL_INVALID_ENUM, below).
    if ty == gl::UNSIGNED_INT_24_8 {
        return match format {
            gl::DEPTH_STENCIL => Ok((Format::DepthStencil, Type::DepthStencil24_8)),
            _ => Err(PackError::InvalidOperation(
                "GL_UNSIGNED_INT_24_8 needs format GL_DEPTH_STENCIL",
            )),
        };
    }
    if ty == gl::FLOAT_32_UNSIGNED_INT_24_8_REV {
        return match format {
            gl::DEPTH_STENCIL => Ok((Format::DepthStencil, Type::DepthStencil32F)),
            _ => Err(PackError::InvalidOperation(
                "GL_FLOAT_32_UNSIGNED_INT_24_8_REV needs format GL_DEPTH_STENCIL",
            )),
        };
    }
    if let Some(packed) = Packed::from_gl(ty) {
        let fits = match packed.bits.len() {
            3 => format == gl::RGB,
            _ => format == gl::RGBA || format == gl::BGRA,
        };
        return match Format::from_gl(format) {
            Some(f) if fits => Ok((f, Type::Packed(packed))),
            _ if packed.bits.len() == 3 => Err(PackError::InvalidOperation(
                "a 3-component packed type needs format GL_RGB",
            )),
            _ => Err(PackError::InvalidOperation(
                "a 4-component packed type needs format GL_RGBA or GL_BGRA",
            )),
        };
    }
    let ty = match (Basic::from_gl(ty), ty) {
        (Some(basic), _) => Type::Basic(basic),
        (None, gl::BITMAP) => Type::Bitmap,
        (None, _) => {
            let known = format == gl::COLOR_INDEX || Format::from_gl(format).is_some();
            let why = if known {
                "unknown type"
            } else {
                "unknown format"
            };
            return Err(PackError::InvalidEnum(why));
        }
    };
    let is_index = format == gl::COLOR_INDEX || format == gl::STENCIL_INDEX;
    if ty == Type::Bitmap && !is_index {
        return Err(PackError::InvalidEnum(
            "type GL_BITMAP needs format GL_STENCIL_INDEX",
        ));
    }
    if format == gl::COLOR_INDEX {
        return Err(PackError::InvalidOperation(
            "GL_COLOR_INDEX: there is no colour-index buffer in an RGBA context",
        ));
    }
    match Format::from_gl(format) {
        Some(Format::DepthStencil) => Err(PackError::InvalidEnum(
            "GL_DEPTH_STENCIL needs type GL_UNSIGNED_INT_24_8 or GL_FLOAT_32_UNSIGNED_INT_24_8_REV",
        )),
        Some(f) => Ok((f, ty)),
        None => Err(PackError::InvalidEnum("unknown format")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_types_check_the_format_first() {
        let e = parse(0x1234, gl::UNSIGNED_SHORT_5_6_5).unwrap_err();
        assert_eq!(e.code(), gl::INVALID_OPERATION);
        let e = parse(gl::RGBA, gl::UNSIGNED_SHORT_5_6_5).unwrap_err();
        assert_eq!(e.code(), gl::INVALID_OPERATION);
        let e = parse(gl::RGB, gl::UNSIGNED_INT_8_8_8_8).unwrap_err();
        assert_eq!(e.code(), gl::INVALID_OPERATION);
        assert!(parse(gl::BGRA, gl::UNSIGNED_SHORT_1_5_5_5_REV).is_ok());
        assert!(parse(gl::RGB, gl::UNSIGNED_BYTE_2_3_3_REV).is_ok());
    }

    #[test]
    fn bad_enums() {
        assert_eq!(
            parse(gl::RGBA, gl::BITMAP).unwrap_err().code(),
            gl::INVALID_ENUM
        );
        assert_eq!(
            parse(gl::RGBA, 0x4321).unwrap_err().code(),
            gl::INVALID_ENUM
        );
        assert_eq!(
            parse(0x1234, gl::FLOAT).unwrap_err().code(),
            gl::INVALID_ENUM
        );
        assert_eq!(
            parse(gl::COLOR_INDEX, gl::BITMAP).unwrap_err().code(),
            gl::INVALID_OPERATION
        );
        assert_eq!(
            parse(gl::COLOR_INDEX, 0x4321).unwrap_err().code(),
            gl::INVALID_ENUM
        );
        assert_eq!(
            parse(gl::STENCIL_INDEX, gl::BITMAP),
            Ok((Format::StencilIndex, Type::Bitmap))
        );
    }

    #[test]
    fn depth_stencil_takes_its_two_types() {
        assert_eq!(
            parse(gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8),
            Ok((Format::DepthStencil, Type::DepthStencil24_8))
        );
        assert_eq!(
            parse(gl::DEPTH_STENCIL, gl::FLOAT_32_UNSIGNED_INT_24_8_REV),
            Ok((Format::DepthStencil, Type::DepthStencil32F))
        );
        for format in [gl::DEPTH_COMPONENT, gl::RGBA, 0x1234] {
            let e = parse(format, gl::FLOAT_32_UNSIGNED_INT_24_8_REV).unwrap_err();
            assert_eq!(e.code(), gl::INVALID_OPERATION);
        }
        let e = parse(gl::DEPTH_COMPONENT, gl::UNSIGNED_INT_24_8).unwrap_err();
        assert_eq!(e.code(), gl::INVALID_OPERATION);
        let e = parse(gl::DEPTH_STENCIL, gl::UNSIGNED_INT).unwrap_err();
        assert_eq!(e.code(), gl::INVALID_ENUM);
        let e = parse(gl::DEPTH_STENCIL, gl::BITMAP).unwrap_err();
        assert_eq!(e.code(), gl::INVALID_ENUM);
    }

    #[test]
    fn sizes() {
        let (f, t) = parse(gl::LUMINANCE_ALPHA, gl::FLOAT).unwrap();
        assert_eq!(pixel_bytes(f, t), Some(8));
        let (f, t) = parse(gl::BGR, gl::UNSIGNED_SHORT).unwrap();
        assert_eq!(pixel_bytes(f, t), Some(6));
        let (f, t) = parse(gl::BGRA, gl::UNSIGNED_INT_2_10_10_10_REV).unwrap();
        assert_eq!(pixel_bytes(f, t), Some(4));
        let (f, t) = parse(gl::STENCIL_INDEX, gl::BITMAP).unwrap();
        assert_eq!(pixel_bytes(f, t), None);
    }
}
