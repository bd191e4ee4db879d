//! Texture images as they are stored (GL 1.1 §3.8.1): their targets, internal formats
//! and texels, and the parameters that say how to sample them. The GL state
//! (`state::texture`) makes and keeps them; the sampler (`fragment::texture`) reads them.
//! How Mesa 22.3 stores each format, and so what is kept here, is told in
//! `state::texture`.

pub mod s3tc;

/// Texture units: GL_MAX_TEXTURE_UNITS and GL_MAX_TEXTURE_COORDS, as llvmpipe offers
/// them to the fixed-function pipeline (each vertex carries a coordinate set per unit).
pub const UNITS: usize = 8;

use crate::enums::*;
use crate::pixels::unpack::unorm_to_unorm8;
use crate::types::GLenum;
pub use s3tc::Compression;
use std::sync::Arc;

/// The texture targets: GL 1.1's 1D and 2D, GL 1.2's 3D, GL 1.3's cube map, and
/// ARB_texture_rectangle's rectangle: a 2D image of one level, sampled at unnormalized
/// coordinates (s in [0, w], t in [0, h]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    One = 0,
    Two = 1,
    Three = 2,
    Cube = 3,
    Rect = 4,
}

/// How many targets [`Dim`] has (the length of per-target arrays).
pub const DIMS: usize = 5;

/// GL_MAX_RECTANGLE_TEXTURE_SIZE, as Mesa 22.3 gives llvmpipe (`MAX_TEXTURE_RECT_SIZE`).
pub const MAX_RECTANGLE_TEXTURE_SIZE: i32 = 16384;

/// A cube map's faces, in the order of their targets (+X, −X, +Y, −Y, +Z, −Z).
pub const FACES: usize = 6;

impl Dim {
    pub const ALL: [Dim; DIMS] = [Dim::One, Dim::Two, Dim::Three, Dim::Cube, Dim::Rect];

    /// The target without proxies, as glBindTexture and glTexParameter name it.
    pub fn from_bind_target(target: GLenum) -> Option<Dim> {
        match Dim::from_target(target) {
            _ if target == GL_TEXTURE_CUBE_MAP => Some(Dim::Cube),
            Some((dim, false)) => Some(dim),
            _ => None,
        }
    }

    /// The (non-proxy) target, which is also the capability that enables it.
    pub fn target(self) -> GLenum {
        match self {
            Dim::One => GL_TEXTURE_1D,
            Dim::Two => GL_TEXTURE_2D,
            Dim::Three => GL_TEXTURE_3D,
            Dim::Cube => GL_TEXTURE_CUBE_MAP,
            Dim::Rect => GL_TEXTURE_RECTANGLE,
        }
    }

    /// Whether the target's images have one level only and are sampled at unnormalized
    /// coordinates (ARB_texture_rectangle).
    pub fn is_rect(self) -> bool {
        self == Dim::Rect
    }

    /// The target's dimensionality and whether it is the proxy target, for the targets
    /// that name a whole texture's image (GL_TEXTURE_CUBE_MAP names six: not one).
    pub fn from_target(target: GLenum) -> Option<(Dim, bool)> {
        Some(match target {
            GL_TEXTURE_1D => (Dim::One, false),
            GL_TEXTURE_2D => (Dim::Two, false),
            GL_TEXTURE_3D => (Dim::Three, false),
            GL_TEXTURE_RECTANGLE => (Dim::Rect, false),
            GL_PROXY_TEXTURE_1D => (Dim::One, true),
            GL_PROXY_TEXTURE_2D => (Dim::Two, true),
            GL_PROXY_TEXTURE_3D => (Dim::Three, true),
            GL_PROXY_TEXTURE_CUBE_MAP => (Dim::Cube, true),
            GL_PROXY_TEXTURE_RECTANGLE => (Dim::Rect, true),
            _ => return None,
        })
    }

    /// A target that names one image: [`Dim::from_target`]'s or a cube map face
    /// (GL_TEXTURE_CUBE_MAP_POSITIVE_X ...), with the face (0 for other targets).
    pub fn from_image_target(target: GLenum) -> Option<(Dim, bool, usize)> {
        if (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target) {
            return Some((
                Dim::Cube,
                false,
                (target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize,
            ));
        }
        Dim::from_target(target).map(|(dim, proxy)| (dim, proxy, 0))
    }

    /// The image command's dimensionality the target's images take: a cube map's faces
    /// and a rectangle are glTexImage2D's.
    pub fn image_dims(self) -> Dim {
        match self {
            Dim::Cube | Dim::Rect => Dim::Two,
            d => d,
        }
    }

    /// [`Dim::from_image_target`] for an image command of `dims` (glTexImage2D takes
    /// 2D and cube map targets).
    pub fn for_command(dims: Dim, target: GLenum) -> Option<(Dim, bool, usize)> {
        Dim::from_image_target(target).filter(|&(d, _, _)| d.image_dims() == dims)
    }
}

/// The base internal format: which of R, G, B, A, luminance, intensity a texel has, or
/// a depth texture's one depth value (GL 1.4, ARB_depth_texture).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Base {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    Depth,
}

/// An internal format: its base format and the bits Mesa's chosen format stores per
/// component, in the order R, G, B, A, L, I (4 for S3TC, as Mesa reports them), the
/// S3TC format an image of it is compressed to, and a depth format's depth bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InternalFormat {
    pub base: Base,
    pub bits: [u8; 6],
    pub compression: Option<Compression>,
    /// The depth bits of the gallium format Mesa 22.3's `st_choose_format` picks on
    /// llvmpipe (0 for colour formats): GL_DEPTH_COMPONENT16 is Z16_UNORM,
    /// GL_DEPTH_COMPONENT and GL_DEPTH_COMPONENT24 Z24X8_UNORM (the first of its
    /// default depth formats), GL_DEPTH_COMPONENT32 Z32_UNORM; GL_DEPTH_STENCIL and
    /// GL_DEPTH24_STENCIL8 Z24_UNORM_S8_UINT; GL_DEPTH_COMPONENT32F Z32_FLOAT and
    /// GL_DEPTH32F_STENCIL8 Z32_FLOAT_S8X24_UINT, [`FLOAT_DEPTH`] (32 to the queries).
    pub depth: u8,
    /// The stencil bits of a packed depth-stencil format (EXT_packed_depth_stencil):
    /// 8 for Z24_UNORM_S8_UINT, 0 for every other format.
    pub stencil: u8,
}

impl InternalFormat {
    /// The format for glTexImage's `internalformat`, or None when it is not one. The
    /// generic compressed formats are what Mesa 22.3 picks for a 2D or 3D image:
    /// GL_COMPRESSED_RGB is DXT1, GL_COMPRESSED_RGBA DXT5, alpha and intensity stay
    /// uncompressed (Mesa stores luminance and luminance-alpha as LATC1/LATC2, which
    /// softgl does not have: they stay uncompressed here).
    pub fn from_gl(format: GLenum) -> Option<Self> {
        use Base::*;
        if let Some(c) = Compression::from_gl(format).or(match format {
            GL_COMPRESSED_RGB => Some(Compression::Dxt1Rgb),
            GL_COMPRESSED_RGBA => Some(Compression::Dxt5),
            _ => None,
        }) {
            let (base, alpha) = match c {
                Compression::Dxt1Rgb => (Rgb, 0),
                _ => (Rgba, 4),
            };
            return Some(InternalFormat {
                base,
                bits: [4, 4, 4, alpha, 0, 0],
                compression: Some(c),
                depth: 0,
                stencil: 0,
            });
        }
        let (depth, stencil) = match format {
            GL_DEPTH_COMPONENT16 => (16, 0),
            GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 => (24, 0),
            GL_DEPTH_COMPONENT32 => (32, 0),
            GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => (24, 8),
            GL_DEPTH_COMPONENT32F => (FLOAT_DEPTH, 0),
            GL_DEPTH32F_STENCIL8 => (FLOAT_DEPTH, 8),
            _ => (0, 0),
        };
        if depth != 0 {
            return Some(InternalFormat {
                base: Depth,
                bits: [0; 6],
                compression: None,
                depth,
                stencil,
            });
        }
        let (base, bits) = match format {
            GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_COMPRESSED_ALPHA => (Alpha, [0, 0, 0, 8, 0, 0]),
            GL_ALPHA12 | GL_ALPHA16 => (Alpha, [0, 0, 0, 16, 0, 0]),
            1 | GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 | GL_COMPRESSED_LUMINANCE => {
                (Luminance, [0, 0, 0, 0, 8, 0])
            }
            GL_LUMINANCE12 | GL_LUMINANCE16 => (Luminance, [0, 0, 0, 0, 16, 0]),
            2
            | GL_LUMINANCE_ALPHA
            | GL_LUMINANCE6_ALPHA2
            | GL_LUMINANCE8_ALPHA8
            | GL_COMPRESSED_LUMINANCE_ALPHA => (LuminanceAlpha, [0, 0, 0, 8, 8, 0]),
            GL_LUMINANCE4_ALPHA4 => (LuminanceAlpha, [0, 0, 0, 4, 4, 0]),
            GL_LUMINANCE12_ALPHA4 | GL_LUMINANCE12_ALPHA12 | GL_LUMINANCE16_ALPHA16 => {
                (LuminanceAlpha, [0, 0, 0, 16, 16, 0])
            }
            GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_COMPRESSED_INTENSITY => {
                (Intensity, [0, 0, 0, 0, 0, 8])
            }
            GL_INTENSITY12 | GL_INTENSITY16 => (Intensity, [0, 0, 0, 0, 0, 16]),
            GL_R3_G3_B2 => (Rgb, [3, 3, 2, 0, 0, 0]),
            GL_RGB4 => (Rgb, [4, 4, 4, 0, 0, 0]),
            GL_RGB5 => (Rgb, [5, 5, 5, 0, 0, 0]),
            3 | GL_RGB | GL_RGB8 => (Rgb, [8, 8, 8, 0, 0, 0]),
            GL_RGB10 => (Rgb, [10, 10, 10, 0, 0, 0]),
            GL_RGB12 | GL_RGB16 => (Rgb, [16, 16, 16, 0, 0, 0]),
            GL_RGBA2 | GL_RGBA4 => (Rgba, [4, 4, 4, 4, 0, 0]),
            GL_RGB5_A1 => (Rgba, [5, 5, 5, 1, 0, 0]),
            4 | GL_RGBA | GL_RGBA8 => (Rgba, [8, 8, 8, 8, 0, 0]),
            GL_RGB10_A2 => (Rgba, [10, 10, 10, 2, 0, 0]),
            GL_RGBA12 | GL_RGBA16 => (Rgba, [16, 16, 16, 16, 0, 0]),
            _ => return None,
        };
        Some(InternalFormat {
            base,
            bits,
            compression: None,
            depth: 0,
            stencil: 0,
        })
    }

    /// The format without compression (what Mesa stores a 1D image of a generic
    /// compressed format as: 8 bits a channel).
    pub fn uncompressed(self) -> Self {
        if self.compression.is_none() {
            return self;
        }
        let bits = match self.base {
            Base::Rgb => [8, 8, 8, 0, 0, 0],
            _ => [8, 8, 8, 8, 0, 0],
        };
        InternalFormat {
            base: self.base,
            bits,
            compression: None,
            depth: 0,
            stencil: 0,
        }
    }

    /// Whether images of the format hold depth values (`TexImage::depth_values`).
    pub fn is_depth(&self) -> bool {
        self.base == Base::Depth
    }

    /// Whether images of the format hold stencil indices beside their depth
    /// (`TexImage::stencil_values`).
    pub fn has_stencil(&self) -> bool {
        self.stencil > 0
    }

    /// GL_TEXTURE_INTERNAL_FORMAT of an image made with `given` (Mesa: the S3TC name
    /// of a compressed image, the base format for a generic compressed format stored
    /// uncompressed, else the format as given).
    pub fn reported(self, given: GLenum) -> GLenum {
        if let Some(c) = self.compression {
            return c.gl();
        }
        match given {
            GL_COMPRESSED_ALPHA
            | GL_COMPRESSED_LUMINANCE
            | GL_COMPRESSED_LUMINANCE_ALPHA
            | GL_COMPRESSED_INTENSITY
            | GL_COMPRESSED_RGB
            | GL_COMPRESSED_RGBA => match self.base {
                Base::Alpha => GL_ALPHA,
                Base::Luminance => GL_LUMINANCE,
                Base::LuminanceAlpha => GL_LUMINANCE_ALPHA,
                Base::Intensity => GL_INTENSITY,
                Base::Rgb => GL_RGB,
                Base::Rgba => GL_RGBA,
                Base::Depth => GL_DEPTH_COMPONENT,
            },
            _ => given,
        }
    }

    /// The bits of each component of a stored texel (R, G, B, A as the sampler reads
    /// them: luminance in R, G and B, intensity in all four); 8 for a constant one.
    pub fn stored_bits(&self) -> [u8; 4] {
        let [br, bg, bb, ba, bl, bi] = self.bits;
        match self.base {
            Base::Alpha => [8, 8, 8, ba],
            Base::Luminance => [bl, bl, bl, 8],
            Base::LuminanceAlpha => [bl, bl, bl, ba],
            Base::Intensity => [bi; 4],
            Base::Rgb | Base::Depth => [br, bg, bb, 8],
            Base::Rgba => [br, bg, bb, ba],
        }
        .map(|b| if b == 0 { 8 } else { b })
    }

    /// An RGBA colour in [0, 1] as the texel the format stores, in the form the sampler
    /// reads: luminance in R, G and B (alpha 1), intensity in all four, alpha alone with
    /// black, missing alpha 1. Components of fewer than 8 bits are narrowed.
    #[inline]
    pub fn texel(&self, rgba: [u8; 4]) -> [u8; 4] {
        let compressed = self.compression.is_some();
        let q = |v: u8, bits: u8| -> u8 {
            if bits == 0 || bits >= 8 || compressed {
                v
            } else {
                let max = (1u32 << bits) - 1;
                // Mesa's _mesa_unorm_to_unorm narrowing: rounded.
                let n = (u32::from(v) * max + 127) / 255;
                unorm_to_unorm8(n, bits.into())
            }
        };
        let [r, g, b, a] = rgba;
        let [br, bg, bb, ba, bl, bi] = self.bits;
        match self.base {
            Base::Alpha => [0, 0, 0, q(a, ba)],
            Base::Luminance => {
                let l = q(r, bl);
                [l, l, l, 255]
            }
            Base::LuminanceAlpha => {
                let l = q(r, bl);
                [l, l, l, q(a, ba)]
            }
            Base::Intensity => {
                let i = q(r, bi);
                [i, i, i, i]
            }
            Base::Rgb => [q(r, br), q(g, bg), q(b, bb), 255],
            Base::Rgba => [q(r, br), q(g, bg), q(b, bb), q(a, ba)],
            // Depth images keep no colour texels (`TexImage::depth_values`).
            Base::Depth => [0, 0, 0, 255],
        }
    }
}

/// A depth texture's `depth` bits for 32-bit floats, as a depth buffer's
/// ([`crate::framebuffer::FLOAT_DEPTH`]).
pub const FLOAT_DEPTH: u8 = crate::framebuffer::FLOAT_DEPTH as u8;

/// The largest stored value of a depth texel of `bits` bits (16, 24 or 32).
pub fn depth_max(bits: u8) -> u32 {
    u32::MAX >> (32 - u32::from(bits.clamp(1, 32)))
}

/// A depth in [0, 1] (after clamping) as a texel of `bits` bits, as Mesa's
/// `_mesa_unpack_depth_span` stores it: times 2^bits − 1 in f32 and truncated, in f64
/// for 32 bits (saturated at the top).
pub fn store_depth(d: f32, bits: u8) -> u32 {
    let d = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
    if bits == FLOAT_DEPTH {
        return crate::framebuffer::float_depth_key(d);
    }
    let max = depth_max(bits);
    if bits < 32 {
        (d * max as f32) as u32
    } else {
        let z = f64::from(d) * f64::from(max);
        if z >= f64::from(max) {
            max
        } else {
            z as u32
        }
    }
}

/// A depth texel of `bits` bits as llvmpipe's sampler reads it
/// (`lp_build_unsigned_norm_to_float`): up to 24 bits `z · f32(1/(2^bits − 1))`; 32
/// bits from the top 23 as a mantissa, `(z >> 9)·2^-23 · f32(2^23/(2^23 − 1))`.
#[inline]
pub fn sample_depth(z: u32, bits: u8) -> f32 {
    if bits < 32 {
        z as f32 * (1.0 / f64::from(depth_max(bits))) as f32
    } else if bits == FLOAT_DEPTH {
        crate::framebuffer::float_depth(z)
    } else {
        let scale = (8_388_608.0f64 / 8_388_607.0) as f32;
        ((z >> 9) as f32 * (1.0 / 8_388_608.0)) * scale
    }
}

/// One mipmap level's image (border stripped).
#[derive(Clone, Debug)]
pub struct TexImage {
    pub width: usize,
    pub height: usize,
    /// 1 for 1D and 2D images.
    pub depth: usize,
    /// glTexImage's internalformat as given (what GL_TEXTURE_INTERNAL_FORMAT returns).
    pub internal_format: GLenum,
    pub format: InternalFormat,
    /// Texels row by row, bottom row first, slice by slice (a 3D image's), in the
    /// sampler's RGBA form.
    pub texels: Arc<Vec<[u8; 4]>>,
    /// The border a proxy image reports (real images have theirs stripped: 0).
    pub border: u8,
    /// A compressed image's blocks (`format.compression`'s), slice by slice, each
    /// slice's rows of blocks from the image's first row; `texels` holds them decoded.
    pub blocks: Option<Arc<Vec<u8>>>,
    /// A depth image's values as stored (`format.depth` bits each, as `texels` would
    /// be ordered; `texels` is then empty). Kept as integers beside the 8-bit colour
    /// texels rather than in them: Mesa's depth formats have 16 to 32 bits, and the
    /// colour path keeps its [u8; 4] texels and fixed-point sampler untouched.
    pub depth_values: Option<Arc<Vec<u32>>>,
    /// A depth-stencil image's stencil indices, beside `depth_values` in the same
    /// order (None for every other format).
    pub stencil_values: Option<Arc<Vec<u8>>>,
}

/// A texture object's parameters (glTexParameter).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexParams {
    pub min_filter: GLenum,
    pub mag_filter: GLenum,
    pub wrap_s: GLenum,
    pub wrap_t: GLenum,
    pub wrap_r: GLenum,
    pub border_color: [f32; 4],
    pub priority: f32,
    /// GL 1.2's level-of-detail controls: the range λ is clamped to, and the levels
    /// a mipmap uses (from the base level up to the maximum level, or the chain's end).
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    /// GL 1.4's GL_TEXTURE_LOD_BIAS of the object, added to the unit's.
    pub lod_bias: f32,
    /// GL 1.4's GL_GENERATE_MIPMAP (SGIS_generate_mipmap): a change to the base level
    /// computes the levels after it.
    pub generate_mipmap: bool,
    /// GL 1.4's GL_DEPTH_TEXTURE_MODE (ARB_depth_texture): GL_LUMINANCE, GL_INTENSITY,
    /// GL_ALPHA (or GL_RED, which Mesa's compatibility contexts take too).
    pub depth_mode: GLenum,
    /// GL 1.4's GL_TEXTURE_COMPARE_MODE (ARB_shadow): GL_NONE or
    /// GL_COMPARE_R_TO_TEXTURE.
    pub compare_mode: GLenum,
    /// GL_TEXTURE_COMPARE_FUNC: GL_LEQUAL, GL_GEQUAL (GL 1.4) or another of the eight
    /// (GL 1.5, EXT_shadow_funcs).
    pub compare_func: GLenum,
    /// GL_TEXTURE_SWIZZLE_R, _G, _B and _A (ARB/EXT_texture_swizzle): the component
    /// (GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA) or constant (GL_ZERO, GL_ONE) each
    /// component of a sampled texel takes.
    pub swizzle: [GLenum; 4],
}

impl TexParams {
    /// A new object's parameters for a texture of `dim`: a rectangle's wrap modes are
    /// GL_CLAMP_TO_EDGE and its minification filter GL_LINEAR (ARB_texture_rectangle;
    /// Mesa's `_mesa_initialize_texture_object`).
    pub fn initial(dim: Dim) -> Self {
        if dim.is_rect() {
            TexParams {
                min_filter: GL_LINEAR,
                wrap_s: GL_CLAMP_TO_EDGE,
                wrap_t: GL_CLAMP_TO_EDGE,
                wrap_r: GL_CLAMP_TO_EDGE,
                ..TexParams::default()
            }
        } else {
            TexParams::default()
        }
    }
}

impl Default for TexParams {
    fn default() -> Self {
        TexParams {
            min_filter: GL_NEAREST_MIPMAP_LINEAR,
            mag_filter: GL_LINEAR,
            wrap_s: GL_REPEAT,
            wrap_t: GL_REPEAT,
            wrap_r: GL_REPEAT,
            border_color: [0.0; 4],
            priority: 1.0,
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            generate_mipmap: false,
            depth_mode: GL_LUMINANCE,
            compare_mode: GL_NONE,
            compare_func: GL_LEQUAL,
            swizzle: [GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_formats_are_mesas_choices() {
        let bits = |f| InternalFormat::from_gl(f).map(|f| (f.base, f.depth));
        assert_eq!(bits(GL_DEPTH_COMPONENT), Some((Base::Depth, 24)));
        assert_eq!(bits(GL_DEPTH_COMPONENT16), Some((Base::Depth, 16)));
        assert_eq!(bits(GL_DEPTH_COMPONENT24), Some((Base::Depth, 24)));
        assert_eq!(bits(GL_DEPTH_COMPONENT32), Some((Base::Depth, 32)));
        assert_eq!(bits(GL_DEPTH24_STENCIL8), Some((Base::Depth, 24)));
        let packed = InternalFormat::from_gl(GL_DEPTH_STENCIL).map(|f| f.stencil);
        assert_eq!(packed, Some(8));
        assert_eq!(bits(GL_RGBA8).map(|b| b.1), Some(0));
    }

    #[test]
    fn depth_values_store_truncated_and_sample_as_llvmpipe() {
        assert_eq!(store_depth(0.5, 16), 32767);
        assert_eq!(store_depth(1.0, 24), 0xFF_FFFF);
        assert_eq!(store_depth(1.0, 32), u32::MAX);
        assert_eq!(store_depth(-3.0, 24), 0);
        assert_eq!(store_depth(f32::NAN, 16), 0);
        assert_eq!(sample_depth(65535, 16), 1.0);
        assert_eq!(sample_depth(0, 24), 0.0);
        // 32 bits: the top 23 bits, so the lowest 9 do not count.
        assert_eq!(sample_depth(0x1FF, 32), 0.0);
        assert_eq!(sample_depth(u32::MAX, 32), 1.0);
    }
}
