//! Texturing, the first per-fragment stage (GL 1.5 §3.8): texture lookup (level of
//! detail, filtering, wrap) and the texture environment that combines the texel with the
//! fragment's colour. It sits in `fragment/` because it turns a fragment's interpolated
//! inputs into its colour, before colour sum, fog and the per-fragment tests.
//!
//! The arithmetic is llvmpipe's (gallivm `lp_bld_sample.c`, `lp_bld_sample_aos.c`,
//! `lp_bld_sample_soa.c`, Mesa 22.3 defaults: no brilinear, no rho approximation, one lod
//! per 2×2 quad):
//!
//! - level of detail per quad of pixels (aligned in gallium's y-down window): the
//!   differences of (s·w, t·h) between the quad's first pixel and its right and lower
//!   neighbours give ρ² = max(dx², dy²); GL_*_MIPMAP_NEAREST takes level
//!   ⌊(e + 1) / 2⌋ with e the exponent of ρ² (round(log2 ρ)), GL_*_MIPMAP_LINEAR uses
//!   λ = ½·fastlog2(ρ²) (exponent + mantissa − 1); minification when ρ² > 1 (λ > 0);
//! - 8-bit textures with GL_REPEAT / GL_CLAMP_TO_EDGE filter in fixed point (the "AoS"
//!   path): linear weights are 8 bits (`round(u·256) − 128`), each lerp is
//!   `a + ((w·(b − a) + 128) >> 8)`, and the mipmap blend weight is ⌊frac·256⌋;
//! - GL_MIRRORED_REPEAT maps s to |2·(s/2 − round(s/2))| (`lp_build_coord_mirror`),
//!   then clamps the texel indices to the image; it filters in float, as the clamps do;
//! - GL_CLAMP and GL_CLAMP_TO_BORDER filter in float (the "SoA" path) with the border
//!   colour for samples outside the image; there, with minification and magnification
//!   filters that differ, the choice is made per 8-pixel vector (two quads side by
//!   side): if any pixel needs the linear filter, the nearest ones are sampled by it
//!   with 0/1 weights (which shows the border outside the image under GL_CLAMP);
//! - depth textures take the float path, compared before filtering when they compare
//!   ([`DepthSampling`]);
//! - texels become floats as `x · (1/255)`; the environment then works in float per the
//!   GL 1.1 tables 3.18/3.19 (Mesa's derived combine modes; INTERPOLATE as
//!   `a + t·(b − a)`).

mod lanes;

#[cfg(target_arch = "x86_64")]
pub use lanes::{clamp_unit, LaneTexture, QuadLevels};

use crate::enums::*;
use crate::framebuffer::YAxis;
use crate::texture::{Base, Dim, TexImage, TexParams};
use crate::types::GLenum;
use std::sync::Arc;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Filter {
    Nearest,
    Linear,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mip {
    None,
    Nearest,
    Linear,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Wrap {
    Repeat,
    Clamp,
    Edge,
    Border,
    /// GL 1.4's GL_MIRRORED_REPEAT.
    Mirror,
}

impl Wrap {
    fn from_gl(mode: GLenum) -> Self {
        match mode {
            GL_CLAMP => Wrap::Clamp,
            GL_CLAMP_TO_EDGE => Wrap::Edge,
            GL_CLAMP_TO_BORDER => Wrap::Border,
            GL_MIRRORED_REPEAT => Wrap::Mirror,
            _ => Wrap::Repeat,
        }
    }
}

#[derive(Clone, Debug)]
struct Level {
    width: i32,
    height: i32,
    depth: i32,
    texels: Arc<Vec<[u8; 4]>>,
    /// A depth image's stored values (`TexImage::depth_values`) and their bits.
    depth_values: Option<(Arc<Vec<u32>>, u8)>,
    /// Width, height and depth as a lookup sees them, each with the factor that takes
    /// a coordinate to texels ([`Axis`]): fixed per draw, so chosen here once.
    axes: [Axis; 3],
}

/// A fragment's texture coordinates s, t, r (divided by q); 1D and 2D textures leave
/// the last ones unread.
pub type Coords = [f32; 3];

impl PartialEq for Level {
    /// The same image: texture storage is copied on write (`state::tex_image`), so a
    /// shared image never changes under a draw holding it.
    fn eq(&self, other: &Self) -> bool {
        let same_depth = match (&self.depth_values, &other.depth_values) {
            (Some((a, _)), Some((b, _))) => Arc::ptr_eq(a, b),
            (a, b) => a.is_none() && b.is_none(),
        };
        Arc::ptr_eq(&self.texels, &other.texels)
            && same_depth
            && (self.width, self.height, self.depth) == (other.width, other.height, other.depth)
            && self.axes == other.axes
    }
}

/// How a depth texture is sampled (GL 1.4's ARB_depth_texture and ARB_shadow, GL
/// 1.5's EXT_shadow_funcs), as llvmpipe does it (`lp_bld_sample_soa.c`): on the float
/// path, each texel's depth `z` read as [`crate::texture::sample_depth`]; with a compare
/// function every texel fetched (the border colour's red too, clamped to [0, 1]) is
/// compared first, `r FUNC z` giving 1 or 0 (r = r/q clamped to [0, 1]; t/q for 1D
/// textures and 1 for cube maps, as Mesa 22.3 does), and the
/// results are filtered as the values would be (percentage-closer filtering); the value
/// then goes where GL_DEPTH_TEXTURE_MODE puts it (Mesa's sampler-view swizzle:
/// luminance (v, v, v, 1), intensity (v, v, v, v), alpha (0, 0, 0, v), red (v, 0, 0, 1)).
#[derive(Clone, Copy, Debug, PartialEq)]
struct DepthSampling {
    mode: GLenum,
    /// The compare function under GL_COMPARE_R_TO_TEXTURE.
    compare: Option<GLenum>,
    /// The reference is clamped to [0, 1]: for every format but float depth
    /// (llvmpipe clamps it for the formats whose depth channel is no float).
    clamp_reference: bool,
}

impl DepthSampling {
    /// The environment's base format for the mode (Mesa's `update_tex_combine` takes
    /// GL_DEPTH_TEXTURE_MODE as the base format; red is as RGB there).
    fn base(self) -> Base {
        match self.mode {
            GL_INTENSITY => Base::Intensity,
            GL_ALPHA => Base::Alpha,
            GL_RED => Base::Rgb,
            _ => Base::Luminance,
        }
    }

    /// The texel of filtered value `v`.
    fn swizzle(self, v: f32) -> [f32; 4] {
        match self.mode {
            GL_INTENSITY => [v; 4],
            GL_ALPHA => [0.0, 0.0, 0.0, v],
            GL_RED => [v, 0.0, 0.0, 1.0],
            _ => [v, v, v, 1.0],
        }
    }

    /// The value sampled for depth `z` with reference `r` (clamped already).
    #[inline]
    fn value(self, r: f32, z: f32) -> f32 {
        let Some(func) = self.compare else {
            return z;
        };
        let pass = match func {
            GL_LEQUAL => r <= z,
            GL_GEQUAL => r >= z,
            GL_LESS => r < z,
            GL_GREATER => r > z,
            GL_EQUAL => r == z,
            GL_NOTEQUAL => r != z,
            GL_ALWAYS => true,
            _ => false,
        };
        if pass {
            1.0
        } else {
            0.0
        }
    }
}

/// The texture environment (glTexEnv) of a unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Env {
    pub mode: GLenum,
    pub color: [f32; 4],
    /// The unit's level-of-detail bias, added to the texture's.
    pub lod_bias: f32,
    /// GL_COMBINE's functions and arguments, when the mode is GL_COMBINE.
    pub combine: Option<super::combine::Combine>,
}

/// One unit's texturing for a draw: the complete texture's levels, its sampler state and
/// the environment. Built once per draw (the levels are shared, not copied). Two are
/// equal when they sample the same texels the same way: the same levels (the same
/// shared images, not equal copies: comparing texels would cost more than drawing)
/// with the same sampler state and environment.
#[derive(Clone, Debug, PartialEq)]
pub struct Texturing {
    /// The texture unit: its coordinate set is the vertices' `tex[unit]`.
    unit: usize,
    /// The levels of each face: one face, or a cube map's six.
    faces: Vec<Vec<Level>>,
    /// 1, 2 or 3: the coordinates an image is sampled by (2 for a cube map's faces).
    dims: usize,
    /// A cube map: (s, t, r) chooses the face and the coordinates on it.
    cube: bool,
    min: Filter,
    mip: Mip,
    mag: Filter,
    wrap: [Wrap; 3],
    /// The border colour as a texel of the base format (a depth texture's: its red
    /// clamped to [0, 1], in all four).
    border: [f32; 4],
    /// The base format the environment sees (a depth texture's by its mode).
    base: Base,
    /// A depth texture's sampling.
    depth: Option<DepthSampling>,
    /// The coordinates a lookup reads (see [`Self::coords_read`]).
    reads: usize,
    env: Env,
    /// 8-bit fixed-point filtering (llvmpipe's AoS sampler).
    fixed_point: bool,
    /// GL_TEXTURE_SWIZZLE_*: the component (0 to 3) or constant (4: zero, 5: one) each
    /// component of a sampled texel takes; None when it is the identity.
    swizzle: Option<[u8; 4]>,
    lod_adjust: LodAdjust,
    /// llvmpipe's y axis in the framebuffer: quads are aligned in its window.
    y_axis: YAxis,
    /// The lanes sample this texture (`lanes::Texturing::lanes`), decided once a draw.
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    in_lanes: bool,
}

/// GL_TEXTURE_LOD_BIAS, MIN_LOD and MAX_LOD as llvmpipe applies them, measured against
/// Mesa 22.3 (`c_tests/tex_lod.c`). Mesa's state tracker hands gallium the unit's and
/// the texture's biases summed and clamped to ±[`MAX_LOD_BIAS`], MIN_LOD no lower than
/// 0 and MAX_LOD as set (not swapped when it is the smaller: then the minimum wins).
/// llvmpipe adjusts λ only when it is computed at all, adds a bias that is not 0,
/// applies a minimum only above 0 and a maximum only below [`LLVMPIPE_LAST_LOD`], and
/// samples one level of detail everywhere (no bias) when the two limits are equal
/// (`lp_sampler_static_sampler_state`, `lp_build_lod_selector`).
#[derive(Clone, Copy, Debug, PartialEq)]
enum LodAdjust {
    /// Nothing to apply: λ takes llvmpipe's integer shortcuts.
    Off,
    /// The same λ for every pixel.
    Fixed(f32),
    /// λ computed in float, biased, then limited.
    Adjusted {
        bias: f32,
        min: Option<f32>,
        max: Option<f32>,
    },
}

/// GL_MAX_TEXTURE_LOD_BIAS, as llvmpipe reports it.
pub const MAX_LOD_BIAS: f32 = 16.0;

impl LodAdjust {
    /// `lod_needed`: a level of detail is computed at all (mipmaps, or minification and
    /// magnification filters that differ); `unit_bias`: the texture unit's bias.
    fn new(params: &TexParams, unit_bias: f32, lod_needed: bool) -> Self {
        let (min, max) = (params.min_lod.max(0.0), params.max_lod);
        let bias = (params.lod_bias + unit_bias).clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS);
        if !lod_needed {
            return LodAdjust::Off;
        }
        if min == max {
            return LodAdjust::Fixed(min);
        }
        let min = (min > 0.0).then_some(min);
        let max = (max < LLVMPIPE_LAST_LOD).then_some(max);
        if bias == 0.0 && min.is_none() && max.is_none() {
            LodAdjust::Off
        } else {
            LodAdjust::Adjusted { bias, min, max }
        }
    }
}

/// gallium's PIPE_MAX_TEXTURE_LEVELS − 1: a MAX_LOD from here on changes nothing.
const LLVMPIPE_LAST_LOD: f32 = 15.0;

/// Which level(s) to sample and how.
#[derive(Clone, Copy, Debug)]
pub struct Lod {
    filter: Filter,
    level0: usize,
    /// A pixel needing GL_NEAREST that the float path samples with its linear filter
    /// and 0/1 weights (see [`Texturing::sample_in_vector`]).
    emulated_nearest: bool,
    /// The second level and the blend weight, for GL_*_MIPMAP_LINEAR.
    level1: Option<(usize, f32)>,
}

/// x·(1/255) in f32, llvmpipe's unorm8-to-float.
#[inline]
fn unorm8(x: u8) -> f32 {
    f32::from(x) * (1.0 / 255.0)
}

/// The unbiased exponent of a float, plus `bias` (gallivm `lp_build_extract_exponent`).
fn exponent(x: f32, bias: i32) -> i32 {
    ((x.to_bits() >> 23) & 0xFF) as i32 - 127 + bias
}

/// gallivm's `lp_build_fast_log2`: exponent + mantissa − 1.
fn fast_log2(x: f32) -> f32 {
    let e = exponent(x, 0) as f32;
    let mantissa = f32::from_bits((x.to_bits() & 0x007F_FFFF) | 0x3F80_0000);
    e + (mantissa - 1.0)
}

/// `a + ((w·(b − a) + 128) >> 8)` per channel: llvmpipe's 8-bit lerp with 8-bit
/// weights (a rounding `pmulhrsw` of w and (b − a)·2⁷), w in 0..=255.
#[inline]
fn lerp8(w: i32, a: [u8; 4], b: [u8; 4]) -> [u8; 4] {
    Spread::of(a).lerp(w, Spread::of(b)).texel()
}

/// A texel's four 8-bit channels in the 16-bit lanes of a u64, so that a lerp runs on
/// all four at once in integer arithmetic. The per-channel loops here cost a call
/// per channel, or four times the work (36% of a trilinear frame in one profile).
#[derive(Clone, Copy)]
struct Spread(u64);

impl Spread {
    const LOW_BYTES: u64 = 0x00FF_00FF_00FF_00FF;

    #[inline(always)]
    fn of(texel: [u8; 4]) -> Spread {
        let v = u64::from(u32::from_le_bytes(texel));
        let v = (v | v << 16) & 0x0000_FFFF_0000_FFFF;
        Spread((v | v << 8) & Self::LOW_BYTES)
    }

    #[inline(always)]
    fn texel(self) -> [u8; 4] {
        let v = self.0;
        let v = (v | v >> 8) & 0x0000_FFFF_0000_FFFF;
        ((v | v >> 16) as u32).to_le_bytes()
    }

    /// [`lerp8`] towards `b`: `a + ((w·(b − a) + 128) >> 8)` is
    /// `(a·(256 − w) + b·w + 128) >> 8` (the shift floors either way), whose terms are
    /// never negative and stay below 2^16 in each lane.
    #[inline(always)]
    fn lerp(self, w: i32, b: Spread) -> Spread {
        let w = w as u64;
        let sum = self.0 * (256 - w) + b.0 * w + 0x0080_0080_0080_0080;
        Spread((sum >> 8) & Self::LOW_BYTES)
    }
}

/// The bilinear blend of texels `[row 0 left, row 0 right, row 1 left, row 1 right]`
/// with weights `ws` along the row and `wt` across: [`lerp8`] along s in both rows,
/// then along t, as llvmpipe's `lp_build_lerp_2d` (the same value as three
/// [`Spread::lerp`]s). On x86_64 the four texels' 16 channels go at once in SSE2's
/// 16-bit lanes ([`bilinear8_sse2`]).
#[inline(always)]
#[allow(unsafe_code)] // calls the SSE2 copy, which every x86_64 CPU runs
fn bilinear8(texels: [[u8; 4]; 4], ws: i32, wt: i32) -> [u8; 4] {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is part of the x86_64 baseline: every CPU this code runs on has it.
    return unsafe { bilinear8_sse2(texels, ws, wt) };
    #[cfg(not(target_arch = "x86_64"))]
    {
        let row = |a: [u8; 4], b: [u8; 4]| Spread::of(a).lerp(ws, Spread::of(b));
        let (row0, row1) = (row(texels[0], texels[1]), row(texels[2], texels[3]));
        row0.lerp(wt, row1).texel()
    }
}

/// [`bilinear8`] in SSE2: `(x·(256 − w) + y·w + 128) >> 8` per 16-bit lane, whose
/// terms stay below 2^16 as in [`Spread::lerp`].
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
#[inline]
fn bilinear8_sse2(texels: [[u8; 4]; 4], ws: i32, wt: i32) -> [u8; 4] {
    use std::arch::x86_64::*;
    let pair = |a: [u8; 4], b: [u8; 4]| {
        (u64::from(u32::from_le_bytes(b)) << 32 | u64::from(u32::from_le_bytes(a))) as i64
    };
    let all = _mm_set_epi64x(pair(texels[2], texels[3]), pair(texels[0], texels[1]));
    let zero = _mm_setzero_si128();
    let round = _mm_set1_epi16(0x80);
    // The lerp of the low four lanes of `v` towards the high four.
    let lerp = |v: __m128i, w: i32| {
        let (w, v_w) = (w as i16, (256 - w) as i16);
        let weighted = _mm_mullo_epi16(v, _mm_set_epi16(w, w, w, w, v_w, v_w, v_w, v_w));
        let sum = _mm_add_epi16(weighted, _mm_srli_si128::<8>(weighted));
        _mm_srli_epi16::<8>(_mm_add_epi16(sum, round))
    };
    let row0 = lerp(_mm_unpacklo_epi8(all, zero), ws);
    let row1 = lerp(_mm_unpackhi_epi8(all, zero), ws);
    let blended = lerp(_mm_unpacklo_epi64(row0, row1), wt);
    (_mm_cvtsi128_si32(_mm_packus_epi16(blended, blended)) as u32).to_le_bytes()
}

#[inline]
fn lerpf(w: f32, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|c| a[c] + w * (b[c] - a[c]))
}

/// x clamped to [0, 1], NaN to 0 (gallivm's clamp by SSE max and min).
#[inline]
fn unit_clamp(x: f32) -> f32 {
    if x.is_nan() {
        0.0
    } else {
        x.clamp(0.0, 1.0)
    }
}

/// Below 2^23 in magnitude every f32 may have a fraction; from there on it is an integer.
const TWO_23: f32 = 8_388_608.0;

/// `x.floor()` without the libm call (no SSE4.1 in the baseline target): exact for
/// every f32, NaN stays NaN.
#[inline]
fn floor(x: f32) -> f32 {
    if x.abs() < TWO_23 {
        let t = (x as i32) as f32;
        if t > x {
            t - 1.0
        } else {
            t
        }
    } else {
        x
    }
}

/// `x.round_ties_even()` without the libm call: adding and subtracting 2^23 rounds
/// to nearest even in f32 arithmetic.
#[inline]
fn round_even(x: f32) -> f32 {
    if x.abs() < TWO_23 {
        let c = TWO_23.copysign(x);
        (x + c) - c
    } else {
        x
    }
}

/// `round_even(x) as i32`: below 2^22 in magnitude, x + 1.5·2^23 lies where the f32
/// step is 1, so the addition rounds x to an integer (ties to even) and the bits above
/// those of 1.5·2^23 are it; elsewhere (and NaN) the saturating cast.
#[inline(always)]
fn round_even_i32(x: f32) -> i32 {
    const MAGIC: f32 = 12_582_912.0;
    if x.abs() < 4_194_304.0 {
        (x + MAGIC).to_bits() as i32 - MAGIC.to_bits() as i32
    } else {
        round_even(x) as i32
    }
}

/// floor as i32 (saturating, NaN to 0).
#[inline]
fn ifloor(x: f32) -> i32 {
    floor(x) as i32
}

/// fract clamped below 1 (gallivm `lp_build_fract_safe`).
#[inline]
fn fract_safe(x: f32) -> f32 {
    (x - floor(x)).min(1.0 - f32::EPSILON / 2.0)
}

impl Texturing {
    /// The texturing of a draw, from the complete levels of each face of a texture of
    /// `dim` (one face but for cube maps).
    pub fn new(
        unit: usize,
        dim: Dim,
        faces: Vec<Vec<TexImage>>,
        params: &TexParams,
        env: Env,
        y_axis: YAxis,
    ) -> Option<Self> {
        let levels = faces.first()?;
        let base = levels.first()?.format.base;
        let depth = (base == Base::Depth).then(|| DepthSampling {
            mode: params.depth_mode,
            compare: (params.compare_mode == GL_COMPARE_R_TO_TEXTURE)
                .then_some(params.compare_func),
            clamp_reference: levels[0].format.depth != crate::texture::FLOAT_DEPTH,
        });
        let (min, mip) = match params.min_filter {
            GL_NEAREST => (Filter::Nearest, Mip::None),
            GL_LINEAR => (Filter::Linear, Mip::None),
            GL_NEAREST_MIPMAP_NEAREST => (Filter::Nearest, Mip::Nearest),
            GL_LINEAR_MIPMAP_NEAREST => (Filter::Linear, Mip::Nearest),
            GL_NEAREST_MIPMAP_LINEAR => (Filter::Nearest, Mip::Linear),
            _ => (Filter::Linear, Mip::Linear),
        };
        let mag = if params.mag_filter == GL_NEAREST {
            Filter::Nearest
        } else {
            Filter::Linear
        };
        let dims = dim.image_dims() as usize + 1;
        let wrap =
            [(params.wrap_s, 1), (params.wrap_t, 2), (params.wrap_r, 3)].map(|(wrap, reader)| {
                if dims < reader {
                    Wrap::Repeat
                } else if dim == Dim::Cube {
                    // llvmpipe samples every cube map face clamped to its edge, whatever
                    // the wrap modes (`lp_build_sample_soa_code`, seamless or not).
                    Wrap::Edge
                } else {
                    Wrap::from_gl(wrap)
                }
            });
        let lod_adjust = LodAdjust::new(params, env.lod_bias, mip != Mip::None || min != mag);
        let simple = |w: Wrap| matches!(w, Wrap::Repeat | Wrap::Edge);
        // Formats of more than 8 bits are stored with 8 here; llvmpipe filters them
        // in float, as it does the complex wrap modes.
        let eight_bit = levels[0].format.bits.iter().all(|&b| b <= 8);
        // Depth textures always take the float path.
        let fixed_point = eight_bit && depth.is_none() && wrap.iter().all(|&w| simple(w));
        let [r, g, b, a] = params.border_color;
        let border = match base {
            Base::Alpha => [0.0, 0.0, 0.0, a],
            Base::Luminance => [r, r, r, 1.0],
            Base::LuminanceAlpha => [r, r, r, a],
            Base::Intensity => [r, r, r, r],
            Base::Rgb => [r, g, b, 1.0],
            Base::Rgba => [r, g, b, a],
            Base::Depth => [unit_clamp(r); 4],
        };
        let base = depth.map_or(base, DepthSampling::base);
        let source = |e: GLenum| match e {
            GL_RED => 0,
            GL_GREEN => 1,
            GL_BLUE => 2,
            GL_ALPHA => 3,
            GL_ZERO => 4,
            _ => 5,
        };
        let swizzle = Some(params.swizzle.map(source)).filter(|&s| s != [0, 1, 2, 3]);
        Some(Texturing {
            unit,
            swizzle,
            faces: faces
                .into_iter()
                .map(|levels| {
                    (levels.into_iter())
                        .map(|l| Level {
                            width: l.width as i32,
                            height: l.height as i32,
                            depth: l.depth as i32,
                            texels: l.texels,
                            depth_values: l.depth_values.map(|z| (z, l.format.depth)),
                            axes: [l.width, l.height, l.depth].map(|len| {
                                let len = len as i32;
                                // A rectangle's coordinates are in texels already.
                                let scale = if dim.is_rect() { 1.0 } else { len as f32 };
                                Axis { len, scale }
                            }),
                        })
                        .collect()
                })
                .collect(),
            dims,
            cube: dim == Dim::Cube,
            min,
            mip,
            mag,
            wrap,
            border,
            base,
            depth,
            reads: if dim == Dim::Cube || depth.is_some_and(|d| d.compare.is_some()) {
                3
            } else {
                dims
            },
            env,
            fixed_point,
            lod_adjust,
            y_axis,
            in_lanes: false,
        })
        .map(|mut texturing| {
            #[cfg(target_arch = "x86_64")]
            {
                texturing.in_lanes = texturing.lanes_can_sample();
            }
            texturing
        })
    }

    /// The texture unit (and so the coordinate set) this is.
    pub fn unit(&self) -> usize {
        self.unit
    }

    /// llvmpipe's y axis in the framebuffer the draw renders into.
    pub fn y_axis(&self) -> YAxis {
        self.y_axis
    }

    /// The coordinates the texture reads: 1, 2 or 3 (s, t, r; a cube map all three,
    /// and a depth texture that compares r too).
    #[inline]
    pub fn coords_read(&self) -> usize {
        self.reads
    }

    /// The first face's levels (their sizes give the level of detail).
    fn levels(&self) -> &[Level] {
        &self.faces[0]
    }

    /// Whether the lookup needs the quad's neighbours (a level of detail).
    pub fn needs_lod(&self) -> bool {
        self.mip != Mip::None || self.min != self.mag
    }

    /// The pixels of the 2×2 quad holding window pixel (x, y) whose differences give
    /// the level of detail: the quad's first pixel (its first row in llvmpipe's
    /// window), its right neighbour and the one in the quad's next row there.
    pub fn quad(&self, x: i64, y: i64) -> [(i64, i64); 3] {
        let [top, next] = self.y_axis.quad_rows(y);
        let x0 = x & !1;
        [(x0, top), (x0 + 1, top), (x0, next)]
    }

    /// Which levels and filter a quad with texture coordinates `q` (see [`Self::quad`])
    /// samples.
    fn lod(&self, st: Coords, q: Option<&[Coords; 3]>) -> Lod {
        let Some(q) = q.filter(|_| self.needs_lod()) else {
            return Lod {
                filter: self.min,
                emulated_nearest: false,
                level0: 0,
                level1: None,
            };
        };
        let (positive, level0, level1) = self.levels_of(st, q);
        if self.min == self.mag || positive {
            Lod {
                filter: self.min,
                emulated_nearest: false,
                level0,
                level1,
            }
        } else {
            Lod {
                filter: self.mag,
                emulated_nearest: false,
                level0,
                level1: None,
            }
        }
    }

    /// Whether the quad is minified, and the level(s) it samples when it is.
    #[allow(clippy::type_complexity)]
    fn levels_of(&self, st: Coords, q: &[Coords; 3]) -> (bool, usize, Option<(usize, f32)>) {
        let last = self.levels().len() - 1;
        let base = &self.levels()[0];
        let size = [base.width, base.height, base.depth].map(|n| n as f32);
        let (dsdx, dtdx) = (q[1][0] - q[0][0], q[1][1] - q[0][1]);
        let (dsdy, dtdy) = (q[2][0] - q[0][0], q[2][1] - q[0][1]);
        let (w, h) = (size[0], size[1]);
        // ρ² for 2D and 3D; ρ (not squared) for 1D, whose rho has no exact form.
        let (rho, squared) = if self.cube {
            // Mipmapped: a level of detail per pixel, at its own coordinates.
            let at = if self.mip == Mip::None { q[0] } else { st };
            (cube_rho(at, q, w), true)
        } else if self.dims == 3 {
            let d = size[2];
            let (drdx, drdy) = (q[1][2] - q[0][2], q[2][2] - q[0][2]);
            let [a, b, e] = [dsdx * w, dtdx * h, drdx * d];
            let [c, f, g] = [dsdy * w, dtdy * h, drdy * d];
            ((a * a + b * b + e * e).max(c * c + f * f + g * g), true)
        } else if self.dims == 2 {
            let (a, b) = (dsdx * w, dtdx * h);
            let (c, d) = (dsdy * w, dtdy * h);
            ((a * a + b * b).max(c * c + d * d), true)
        } else {
            (dsdx.abs().max(dsdy.abs()) * w, false)
        };
        let adjusted = match self.lod_adjust {
            LodAdjust::Off => None,
            LodAdjust::Fixed(lod) => Some(lod),
            LodAdjust::Adjusted { bias, min, max } => {
                let rho2 = if squared { rho } else { rho * rho };
                let mut lod = fast_log2(rho2) * 0.5;
                if bias != 0.0 {
                    lod += bias;
                }
                if let Some(max) = max {
                    lod = lod.min(max);
                }
                if let Some(min) = min {
                    lod = lod.max(min);
                }
                Some(lod)
            }
        };
        if let Some(lod) = adjusted {
            return self.levels_at(lod);
        }
        let (positive, level0, level1) = if self.mip != Mip::Linear {
            let ipart = if squared {
                exponent(rho, 1) >> 1
            } else {
                exponent(rho * std::f32::consts::SQRT_2, 0)
            };
            let level = if self.mip == Mip::None {
                0
            } else {
                ipart.clamp(0, last as i32) as usize
            };
            (rho > 1.0, level, None)
        } else {
            let rho2 = if squared { rho } else { rho * rho };
            return self.levels_at(fast_log2(rho2) * 0.5);
        };
        (positive, level0, level1)
    }

    /// [`Self::levels_of`] for a level of detail `lod` computed in float: rounded
    /// (half to even) for nearest mipmaps, floor and fraction for linear ones, clamped
    /// to the levels there are.
    #[allow(clippy::type_complexity)]
    fn levels_at(&self, lod: f32) -> (bool, usize, Option<(usize, f32)>) {
        let last = self.levels().len() - 1;
        let positive = lod > 0.0;
        match self.mip {
            Mip::None => (positive, 0, None),
            Mip::Nearest => {
                let level = (round_even(lod) as i32).clamp(0, last as i32) as usize;
                (positive, level, None)
            }
            Mip::Linear => {
                let ipart = floor(lod);
                let fpart = lod - ipart;
                let ipart = ipart as i32;
                if ipart < 0 {
                    (positive, 0, None)
                } else if ipart >= last as i32 {
                    (positive, last, None)
                } else {
                    let level = ipart as usize;
                    (positive, level, Some((level + 1, fpart)))
                }
            }
        }
    }

    /// Whether [`Self::sample_in_vector`] needs the neighbouring quad: the float path
    /// with minification and magnification filters that differ.
    pub fn needs_vector(&self) -> bool {
        !self.fixed_point && self.min != self.mag
    }

    /// [`Self::sample`] for a pixel whose 2×2 quad shares llvmpipe's 8-wide vector with
    /// the quad `partner` (the 4×2 pixels of one half of a 4×4 block). On the float
    /// path with differing filters llvmpipe decides per vector: if any pixel of it
    /// needs the linear filter, every pixel is sampled by the linear filter, those
    /// needing nearest with weights 0 or 1 (1 where the fraction exceeds ½), at the
    /// levels of their own quad (`lp_build_sample_mipmap_both`). Otherwise all take
    /// the nearest filter.
    pub fn sample_in_vector(
        &self,
        st: Coords,
        quad: &[Coords; 3],
        partner: &[Coords; 3],
    ) -> [f32; 4] {
        if !self.needs_vector() {
            return self.sample(st, Some(quad));
        }
        let linear = |positive: bool| {
            if self.min == Filter::Linear {
                positive
            } else {
                !positive
            }
        };
        let (positive, level0, level1) = self.levels_of(st, quad);
        let (partner_positive, _, _) = self.levels_of(partner[0], partner);
        let own_linear = linear(positive);
        let lod = if own_linear || linear(partner_positive) {
            Lod {
                filter: Filter::Linear,
                emulated_nearest: !own_linear,
                level0,
                level1,
            }
        } else if self.min == Filter::Linear {
            // All magnified: nearest at the first level.
            Lod {
                filter: Filter::Nearest,
                emulated_nearest: false,
                level0,
                level1: None,
            }
        } else {
            Lod {
                filter: Filter::Nearest,
                emulated_nearest: false,
                level0,
                level1,
            }
        };
        self.sample_lod(st, lod)
    }

    /// The texel colour at texture coordinates `st` of a fragment whose quad has
    /// coordinates `quad` (for the level of detail; None when not needed).
    pub fn sample(&self, st: Coords, quad: Option<&[Coords; 3]>) -> [f32; 4] {
        self.sample_lod(st, self.lod(st, quad))
    }

    /// The level of detail every pixel of a quad with coordinates `quad` shares, for
    /// [`Self::sample_lod`]; None where each pixel has its own (mipmapped cube maps).
    pub fn quad_lod(&self, quad: &[Coords; 3]) -> Option<Lod> {
        let own = self.cube && self.mip != Mip::None;
        (!own).then(|| self.lod(quad[0], Some(quad)))
    }

    /// The texel colour at texture coordinates `st` sampled as `lod` says, through the
    /// texture's swizzle (after filtering, as llvmpipe's sampler view applies it; the
    /// border colour too).
    pub fn sample_lod(&self, st: Coords, lod: Lod) -> [f32; 4] {
        let texel = self.sample_unswizzled(st, lod);
        match self.swizzle {
            None => texel,
            Some(swizzle) => swizzle.map(|k| match k {
                0..=3 => texel[k as usize],
                4 => 0.0,
                _ => 1.0,
            }),
        }
    }

    /// [`Self::sample_lod`] before the swizzle.
    #[inline]
    fn sample_unswizzled(&self, st: Coords, lod: Lod) -> [f32; 4] {
        let (levels, st) = if self.cube {
            let (face, st) = cube_lookup(st, self.needs_lod());
            (&self.faces[face], st)
        } else {
            (&self.faces[0], st)
        };
        if self.fixed_point {
            let c0 = self.fetch8(&levels[lod.level0], lod.filter, st);
            let c = match lod.level1 {
                Some((l1, frac)) => {
                    let w = (frac * 256.0) as i32;
                    if w > 0 {
                        lerp8(w & 0xFF, c0, self.fetch8(&levels[l1], lod.filter, st))
                    } else {
                        c0
                    }
                }
                None => c0,
            };
            [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])]
        } else {
            self.sample_float(levels, lod, st)
        }
    }

    /// [`Self::sample_lod`] on the float path (kept out of line: the 8-bit path's code
    /// is the hot one).
    #[inline(never)]
    fn sample_float(&self, levels: &[Level], lod: Lod, st: Coords) -> [f32; 4] {
        let c0 = self.fetchf(&levels[lod.level0], lod, st);
        let c = match lod.level1 {
            Some((l1, frac)) if frac > 0.0 => lerpf(frac, c0, self.fetchf(&levels[l1], lod, st)),
            _ => c0,
        };
        match self.depth {
            Some(depth) => depth.swizzle(c[0]),
            None => c,
        }
    }

    /// Texel (i, j, k) of `level` on the float path; a depth texture's as its value
    /// (compared to `r` when it compares) in all four.
    #[inline]
    fn texelf(&self, level: &Level, r: f32, (i, j, k): (i32, i32, i32)) -> [f32; 4] {
        match (&level.depth_values, self.depth) {
            (Some((values, bits)), Some(depth)) => {
                let z = values[((k * level.height + j) * level.width + i) as usize];
                [depth.value(r, crate::texture::sample_depth(z, *bits)); 4]
            }
            _ => Self::texel(level, i, j, k).map(unorm8),
        }
    }

    #[inline]
    fn texel(level: &Level, i: i32, j: i32, k: i32) -> [u8; 4] {
        level.texels[((k * level.height + j) * level.width + i) as usize]
    }

    /// Fixed-point lookup of one level (REPEAT / CLAMP_TO_EDGE only): the lerps run
    /// along s, then t, then r, as llvmpipe's `lp_build_lerp_3d`.
    fn fetch8(&self, level: &Level, filter: Filter, st: Coords) -> [u8; 4] {
        match self.dims {
            1 => self.fetch8_in::<1>(level, filter, st),
            2 => self.fetch8_in::<2>(level, filter, st),
            _ => self.fetch8_in::<3>(level, filter, st),
        }
    }

    /// [`Self::fetch8`] of a texture of `DIMS` dimensions (compiled for each).
    #[inline(always)]
    fn fetch8_in<const DIMS: usize>(&self, level: &Level, filter: Filter, st: Coords) -> [u8; 4] {
        let sizes = &level.axes;
        let dims = DIMS;
        match filter {
            Filter::Nearest => {
                let index = |a: usize| {
                    if a < dims {
                        nearest8(st[a], sizes[a], self.wrap[a])
                    } else {
                        0
                    }
                };
                Self::texel(level, index(0), index(1), index(2))
            }
            Filter::Linear => {
                let (i0, i1, ws) = linear8(st[0], sizes[0], self.wrap[0]);
                let texel = |i, j, k| Spread::of(Self::texel(level, i, j, k));
                if dims == 1 {
                    return texel(i0, 0, 0).lerp(ws, texel(i1, 0, 0)).texel();
                }
                let (j0, j1, wt) = linear8(st[1], sizes[1], self.wrap[1]);
                let (k0, k1, wr) = if dims == 3 {
                    linear8(st[2], sizes[2], self.wrap[2])
                } else {
                    (0, 0, 0)
                };
                if dims == 2 {
                    let texel = |i, j| Self::texel(level, i, j, 0);
                    let texels = [texel(i0, j0), texel(i1, j0), texel(i0, j1), texel(i1, j1)];
                    return bilinear8(texels, ws, wt);
                }
                let slice = |k| {
                    let row = |j| texel(i0, j, k).lerp(ws, texel(i1, j, k));
                    row(j0).lerp(wt, row(j1))
                };
                slice(k0).lerp(wr, slice(k1)).texel()
            }
        }
    }

    /// Float lookup of one level (any wrap mode; the border colour outside the image).
    fn fetchf(&self, level: &Level, lod: Lod, st: Coords) -> [f32; 4] {
        match self.dims {
            1 => self.fetchf_in::<1>(level, lod, st),
            2 => self.fetchf_in::<2>(level, lod, st),
            _ => self.fetchf_in::<3>(level, lod, st),
        }
    }

    /// [`Self::fetchf`] of a texture of `DIMS` dimensions (compiled for each).
    #[inline(always)]
    fn fetchf_in<const DIMS: usize>(&self, level: &Level, lod: Lod, st: Coords) -> [f32; 4] {
        let sizes = &level.axes;
        let dims = DIMS;
        // A depth comparison's reference clamped to [0, 1] (NaN to 0, as SSE's max):
        // r, but a 1D texture's t, and 1 for a cube map (measured: Mesa's fixed-function
        // shader hands the sampler the second coordinate for a 1D shadow texture, and
        // q·(1/q) of the interpolated q for a cube map's: 1 where q is constant, one
        // ulp off at some pixels where it varies, which is not matched).
        let r = st[if DIMS == 1 { 1 } else { 2 }];
        let r = match self.depth {
            _ if self.cube => 1.0,
            Some(d) if !d.clamp_reference => r,
            _ => unit_clamp(r),
        };
        let border = match self.depth {
            Some(depth) => [depth.value(r, self.border[0]); 4],
            None => self.border,
        };
        let get = |i: Option<i32>, j: Option<i32>, k: Option<i32>| match (i, j, k) {
            (Some(i), Some(j), Some(k)) => self.texelf(level, r, (i, j, k)),
            _ => border,
        };
        // Nearest sampled by the linear filter: the heavier texel gets all the weight.
        let weight = |w: f32| {
            if !lod.emulated_nearest {
                w
            } else if w > 0.5 {
                1.0
            } else {
                0.0
            }
        };
        match lod.filter {
            Filter::Nearest => {
                let index = |a: usize| {
                    if a < dims {
                        nearestf(st[a], sizes[a], self.wrap[a])
                    } else {
                        Some(0)
                    }
                };
                get(index(0), index(1), index(2))
            }
            Filter::Linear => {
                let (i0, i1, ws) = linearf(st[0], sizes[0], self.wrap[0]);
                let ws = weight(ws);
                let axis = |a: usize| {
                    if a < dims {
                        let (lo, hi, w) = linearf(st[a], sizes[a], self.wrap[a]);
                        (lo, hi, weight(w))
                    } else {
                        (Some(0), Some(0), 0.0)
                    }
                };
                let (j0, j1, wt) = axis(1);
                let (k0, k1, wr) = axis(2);
                let row = |j, k| lerpf(ws, get(i0, j, k), get(i1, j, k));
                if dims == 1 {
                    return row(Some(0), Some(0));
                }
                let slice = |k| lerpf(wt, row(j0, k), row(j1, k));
                if dims == 2 {
                    return slice(Some(0));
                }
                lerpf(wr, slice(k0), slice(k1))
            }
        }
    }

    /// The texture environment: the fragment colour `cf` combined with texel `t`.
    pub fn apply_env(&self, cf: [f32; 4], t: [f32; 4]) -> [f32; 4] {
        let Env {
            mode, color: cc, ..
        } = self.env;
        let rgb = |f: &dyn Fn(usize) -> f32| [f(0), f(1), f(2)];
        let lerp = |a: f32, b: f32, w: f32| a + w * (b - a);
        let keep = (rgb(&|i| cf[i]), cf[3] * t[3]);
        let (c, a) = match (mode, self.base) {
            (GL_REPLACE, Base::Alpha) => (rgb(&|i| cf[i]), t[3]),
            (GL_REPLACE, Base::Luminance | Base::Rgb) => (rgb(&|i| t[i]), cf[3]),
            (GL_REPLACE, _) => (rgb(&|i| t[i]), t[3]),
            (GL_DECAL, Base::Rgb) => (rgb(&|i| t[i]), cf[3]),
            (GL_DECAL, Base::Rgba) => (rgb(&|i| lerp(cf[i], t[i], t[3])), cf[3]),
            // Undefined in the spec; Mesa keeps the fragment's colour.
            (GL_DECAL, _) => (rgb(&|i| cf[i]), cf[3]),
            (_, Base::Alpha) => keep,
            (GL_MODULATE, Base::Luminance | Base::Rgb) => (rgb(&|i| cf[i] * t[i]), cf[3]),
            (GL_MODULATE, _) => (rgb(&|i| cf[i] * t[i]), cf[3] * t[3]),
            (GL_BLEND, Base::Luminance | Base::Rgb) => (rgb(&|i| lerp(cf[i], cc[i], t[i])), cf[3]),
            (GL_BLEND, Base::Intensity) => {
                (rgb(&|i| lerp(cf[i], cc[i], t[i])), lerp(cf[3], cc[3], t[3]))
            }
            (GL_BLEND, _) => (rgb(&|i| lerp(cf[i], cc[i], t[i])), cf[3] * t[3]),
            (_, Base::Luminance | Base::Rgb) => (rgb(&|i| cf[i] + t[i]), cf[3]),
            (_, Base::Intensity) => (rgb(&|i| cf[i] + t[i]), cf[3] + t[3]),
            // GL_ADD with luminance-alpha or RGBA.
            (_, _) => (rgb(&|i| cf[i] + t[i]), cf[3] * t[3]),
        };
        let clamp = |v: f32| v.clamp(0.0, 1.0);
        [clamp(c[0]), clamp(c[1]), clamp(c[2]), clamp(a)]
    }
}

/// A cube map lookup's major axis (0, 1, 2: x, y, z) for (s, t, r), and the coordinate
/// along it (gallivm `lp_build_cube_lookup`): x when |s| > |t|, else y; z instead when
/// |r| ≥ both (ties go to z, then y).
fn cube_axis(v: Coords) -> (usize, f32) {
    let [a_s, a_t, a_r] = v.map(f32::abs);
    let axis = if a_r >= a_s.max(a_t) {
        2
    } else if a_s > a_t {
        0
    } else {
        1
    };
    (axis, v[axis])
}

/// The face's (sc, tc) of a vector `v` (coordinates or their derivatives) on the face of
/// major `axis` whose coordinate has the sign of `negative` (GL 1.5 table 3.19, as
/// gallivm flips sign bits: +X (−r, −t), −X (r, −t), +Y (s, r), −Y (s, −r), +Z (s, −t),
/// −Z (−s, −t)).
fn cube_minor(v: Coords, axis: usize, negative: bool) -> (f32, f32) {
    let flip = |x: f32| if negative { -x } else { x };
    let [s, t, r] = v;
    match axis {
        0 => (flip(-r), -t),
        1 => (s, flip(r)),
        _ => (flip(s), -t),
    }
}

/// The face (0–5: +X, −X, +Y, −Y, +Z, −Z) and its coordinates, sc·½/|ma| + ½ and
/// tc·½/|ma| + ½, for cube map coordinates `v`. With `derivs` (a level of detail is
/// needed) llvmpipe forms ½/|ma| as |½·(1/ma)|; without, as 0 when ma is 0.
fn cube_lookup(v: Coords, derivs: bool) -> (usize, Coords) {
    let (axis, ma) = cube_axis(v);
    let negative = ma.is_sign_negative();
    let (sc, tc) = cube_minor(v, axis, negative);
    let half_ima = if derivs {
        (0.5 * (1.0 / ma)).abs()
    } else if ma.abs() > 0.0 {
        0.5 / ma.abs()
    } else {
        0.0
    };
    let face = axis * 2 + usize::from(negative);
    (face, [sc * half_ima + 0.5, tc * half_ima + 0.5, 0.0])
}

/// ρ² of a cube map quad with coordinates `q` (see [`Texturing::quad`]) on faces of
/// `size` texels, at coordinates `at`: the derivatives of the face coordinates by the
/// quotient rule, dx.s = ½·(dx.sc − sc·dx.ma/ma)/ma (`lp_build_cube_lookup`), then
/// max((size·dx.s)² + (size·dx.t)², (size·dy.s)² + (size·dy.t)²), 0 if not finite
/// (`lp_build_rho`, no approximation). llvmpipe takes `at` as the quad's first pixel
/// when there are no mipmaps, and each pixel's own coordinates with mipmaps (a level of
/// detail per pixel for cube maps); the derivatives are the quad's first pixel's here.
fn cube_rho(at: Coords, q: &[Coords; 3], size: f32) -> f32 {
    let (axis, ma) = cube_axis(at);
    let negative = ma.is_sign_negative();
    let ima = 1.0 / ma;
    let half_ima = 0.5 * ima;
    let (sc, tc) = cube_minor(at, axis, negative);
    let rho_along = |k: usize| {
        let d: Coords = std::array::from_fn(|c| q[k][c] - q[0][c]);
        let (dsc, dtc) = cube_minor(d, axis, negative);
        let dma_over_ma = d[axis] * ima;
        let ds = (dsc - dma_over_ma * sc) * half_ima;
        let dt = (dtc - dma_over_ma * tc) * half_ima;
        let (a, b) = (size * ds, size * dt);
        a * a + b * b
    };
    let rho = rho_along(1).max(rho_along(2));
    if rho.is_finite() {
        rho
    } else {
        0.0
    }
}

/// One axis of a level as a lookup sees it: its texels, and the factor that takes a
/// coordinate to texels: the size for normalized coordinates, 1 for a rectangle's,
/// which llvmpipe does not scale (`normalized_coords` off in `lp_bld_sample_aos.c` and
/// `lp_bld_sample_soa.c`: the same arithmetic after the scaling, 256 for the fixed
/// point's 8 fraction bits). The repeating wraps, which rectangles refuse, always scale
/// by the size.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Axis {
    len: i32,
    scale: f32,
}

impl Axis {
    #[cfg(test)]
    fn normalized(len: i32) -> Axis {
        Axis {
            len,
            scale: len as f32,
        }
    }
}

/// Nearest texel index along one axis on the fixed-point path.
fn nearest8(s: f32, Axis { len, scale }: Axis, wrap: Wrap) -> i32 {
    let pot = len & (len - 1) == 0;
    match wrap {
        Wrap::Repeat if pot => ifloor(s * len as f32) & (len - 1),
        Wrap::Repeat => ((fract_safe(s) * len as f32) as i32).min(len - 1),
        _ => ifloor(s * scale).clamp(0, len - 1),
    }
}

/// The two texel indices and the 8-bit weight along one axis on the fixed-point path.
/// (Inlined: as a call it was a tenth of a trilinear fragment, callgrind.)
#[inline(always)]
fn linear8(s: f32, Axis { len, scale }: Axis, wrap: Wrap) -> (i32, i32, i32) {
    let pot = len & (len - 1) == 0;
    if wrap == Wrap::Repeat && !pot {
        let f = s - floor(s);
        let c = round_even_i32((f * len as f32) * 256.0).wrapping_sub(128);
        let w = c & 0xFF;
        let mut i0 = c >> 8;
        if i0 < 0 {
            i0 = len - 1;
        }
        let i0 = i0.min(len - 1);
        let i1 = if i0 != len - 1 { i0 + 1 } else { 0 };
        return (i0, i1, w);
    }
    // Non-finite and huge coordinates saturate; the index arithmetic wraps like
    // llvmpipe's 32-bit integers instead of overflowing.
    // (len·256 as f32 is len as f32 times 256, exactly.)
    let c = round_even_i32(s * (scale * 256.0)).wrapping_sub(128);
    let (i, w) = (c >> 8, c & 0xFF);
    match wrap {
        Wrap::Repeat => (i & (len - 1), i.wrapping_add(1) & (len - 1), w),
        _ => (
            i.clamp(0, len - 1),
            i.saturating_add(1).clamp(0, len - 1),
            w,
        ),
    }
}

/// Nearest texel index along one axis on the float path (None: the border).
fn nearestf(s: f32, axis: Axis, wrap: Wrap) -> Option<i32> {
    let (len, u) = (axis.len, s * axis.scale);
    match wrap {
        Wrap::Repeat => Some(nearest8(s, axis, wrap)),
        Wrap::Clamp | Wrap::Edge => Some(ifloor(u).clamp(0, len - 1)),
        Wrap::Border => Some(ifloor(u)).filter(|i| (0..len).contains(i)),
        // m ≥ 0, so truncation is the floor.
        Wrap::Mirror => Some(((mirror(s) * len as f32) as i32).min(len - 1)),
    }
}

/// llvmpipe's mirror function (`lp_build_coord_mirror`): 2·(x − round(x)) for x = s/2,
/// rounded half to even, made positive; NaN becomes 0.
#[inline]
fn mirror(s: f32) -> f32 {
    let half = s * 0.5;
    let f = half - round_even(half);
    let m = (f + f).abs();
    if m.is_nan() {
        0.0
    } else {
        m
    }
}

/// The two texel indices (None: the border) and the weight along one axis on the float
/// path.
fn linearf(s: f32, Axis { len, scale }: Axis, wrap: Wrap) -> (Option<i32>, Option<i32>, f32) {
    let lenf = len as f32;
    let inside = |i: i32| Some(i).filter(|i| (0..len).contains(i));
    let split = |u: f32| (ifloor(u), u - floor(u));
    match wrap {
        Wrap::Repeat => {
            let pot = len & (len - 1) == 0;
            if pot {
                let (i, w) = split(s * lenf - 0.5);
                (Some(i & (len - 1)), Some(i.wrapping_add(1) & (len - 1)), w)
            } else {
                let (mut i, w) = split((s - floor(s)) * lenf - 0.5);
                if i < 0 {
                    i = len - 1;
                }
                let i = i.min(len - 1);
                let i1 = if i + 1 >= len { 0 } else { i + 1 };
                (Some(i), Some(i1), w)
            }
        }
        Wrap::Clamp => {
            let (i, w) = split((s * scale).clamp(0.0, lenf) - 0.5);
            (inside(i), inside(i.saturating_add(1)), w)
        }
        Wrap::Edge => {
            let (i, w) = split(((s * scale).min(lenf) - 0.5).max(0.0));
            (
                Some(i.min(len - 1)),
                Some(i.saturating_add(1).min(len - 1)),
                w,
            )
        }
        Wrap::Border => {
            let (i, w) = split((s * scale).clamp(-0.5, lenf + 0.5) - 0.5);
            (inside(i), inside(i.saturating_add(1)), w)
        }
        Wrap::Mirror => {
            let (i, w) = split(mirror(s) * lenf - 0.5);
            (Some(i.max(0)), Some((i + 1).min(len - 1)), w)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_faces_by_the_major_axis_ties_to_z_then_y() {
        // +X at its centre; −Z's (−s, −t) mirrored; a tie of |s| and |r| goes to z.
        assert_eq!(cube_lookup([2.0, 0.0, 0.0], false), (0, [0.5, 0.5, 0.0]));
        assert_eq!(
            cube_lookup([0.5, -0.5, -1.0], false),
            (5, [0.25, 0.75, 0.0])
        );
        assert_eq!(cube_lookup([1.0, 0.0, 1.0], false).0, 4);
        assert_eq!(cube_lookup([1.0, 1.0, 0.0], false).0, 2);
        // ma = 0: the lookup without derivatives gives the centre.
        assert_eq!(cube_lookup([0.0; 3], false), (4, [0.5, 0.5, 0.0]));
    }

    #[test]
    fn lerp8_rounds_like_llvmpipe() {
        assert_eq!(lerp8(128, [0; 4], [255; 4]), [128; 4]);
        assert_eq!(lerp8(128, [255; 4], [0; 4]), [128; 4]);
        assert_eq!(lerp8(64, [0; 4], [2; 4]), [1; 4]);
        assert_eq!(lerp8(0, [9; 4], [200; 4]), [9; 4]);
        // The four channels at once equal llvmpipe's formula per channel, for every
        // weight and pair of values (each lane beside neighbours that differ).
        for w in 0..256 {
            for a in 0..256 {
                for b in (0..256).step_by(3) {
                    let one = |a: i32, b: i32| (a + ((w * (b - a) + 128) >> 8)) as u8;
                    let (a8, b8) = (a as u8, b as u8);
                    let texel_a = [a8, 255 - a8, b8, a8 / 2];
                    let texel_b = [b8, 255 - b8, a8, b8 / 3];
                    let expected =
                        std::array::from_fn(|c| one(i32::from(texel_a[c]), i32::from(texel_b[c])));
                    assert_eq!(lerp8(w, texel_a, texel_b), expected, "w {w} a {a} b {b}");
                }
            }
        }
    }

    #[test]
    fn bilinear_blends_as_three_lerps() {
        // Pseudo-random texels (a fixed LCG) for every pair of weights.
        let mut seed = 12345u32;
        let mut texel = || {
            seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12345);
            seed.to_le_bytes()
        };
        for ws in 0..256 {
            for wt in 0..256 {
                let t = [texel(), texel(), texel(), texel()];
                let expected = lerp8(wt, lerp8(ws, t[0], t[1]), lerp8(ws, t[2], t[3]));
                assert_eq!(bilinear8(t, ws, wt), expected, "ws {ws} wt {wt} {t:?}");
            }
        }
        let extremes = [[0; 4], [255; 4], [255, 0, 255, 0], [0, 255, 0, 255]];
        for ws in [0, 1, 127, 128, 255] {
            for wt in [0, 1, 128, 255] {
                let t = extremes;
                let expected = lerp8(wt, lerp8(ws, t[0], t[1]), lerp8(ws, t[2], t[3]));
                assert_eq!(bilinear8(t, ws, wt), expected);
            }
        }
    }

    #[test]
    fn rectangle_coordinates_are_in_texels() {
        // Scaled by 1, not the size: s = 1.5 is texel 1's centre of 4.
        let rect = Axis { len: 4, scale: 1.0 };
        assert_eq!(linear8(1.5, rect, Wrap::Edge), (1, 2, 0));
        assert_eq!(nearest8(3.99, rect, Wrap::Edge), 3);
        assert_eq!(nearest8(-7.0, rect, Wrap::Edge), 0);
        assert_eq!(nearestf(4.0, rect, Wrap::Border), None);
        assert_eq!(linearf(2.25, rect, Wrap::Clamp), (Some(1), Some(2), 0.75));
        // The same lookups in normalized coordinates.
        let normalized = Axis::normalized(4);
        assert_eq!(linear8(1.5 / 4.0, normalized, Wrap::Edge), (1, 2, 0));
        assert_eq!(
            linearf(2.25 / 4.0, normalized, Wrap::Clamp),
            (Some(1), Some(2), 0.75)
        );
    }

    #[test]
    fn fixed_point_linear_weights() {
        // Texel centre 1 of 4: s = 1.5/4 gives index 1, weight 0.
        assert_eq!(
            linear8(1.5 / 4.0, Axis::normalized(4), Wrap::Repeat),
            (1, 2, 0)
        );
        assert_eq!(linear8(0.0, Axis::normalized(4), Wrap::Repeat), (3, 0, 128));
        assert_eq!(linear8(0.0, Axis::normalized(4), Wrap::Edge), (0, 0, 128));
    }

    /// A `width`×`height` image of `internal_format` with `texels`.
    pub(super) fn tex_image(
        internal_format: GLenum,
        (width, height): (usize, usize),
        texels: Vec<[u8; 4]>,
    ) -> TexImage {
        TexImage {
            width,
            height,
            depth: 1,
            internal_format,
            format: crate::texture::InternalFormat::from_gl(internal_format).unwrap(),
            texels: Arc::new(texels),
            border: 0,
            blocks: None,
            depth_values: None,
            stencil_values: None,
        }
    }

    /// A one-row 2D texture of `internal_format` with colour `texels` or depth `values`
    /// sampled with `params` under environment `mode`.
    fn row_texturing(
        internal_format: GLenum,
        (texels, values): (Vec<[u8; 4]>, Option<Vec<u32>>),
        params: &TexParams,
        mode: GLenum,
    ) -> Texturing {
        let width = texels.len().max(values.as_ref().map_or(0, Vec::len));
        let mut image = tex_image(internal_format, (width, 1), texels);
        image.depth_values = values.map(Arc::new);
        let env = Env {
            mode,
            color: [1.0, 0.0, 0.0, 0.5],
            lod_bias: 0.0,
            combine: None,
        };
        Texturing::new(
            0,
            Dim::Two,
            vec![vec![image]],
            params,
            env,
            YAxis::window(1),
        )
        .unwrap()
    }

    fn texturing(base_format: GLenum, mode: GLenum) -> Texturing {
        let format = crate::texture::InternalFormat::from_gl(base_format).unwrap();
        let params = TexParams {
            min_filter: GL_NEAREST,
            ..TexParams::default()
        };
        let texel = format.texel([51, 102, 153, 204]);
        row_texturing(base_format, (vec![texel], None), &params, mode)
    }

    /// A 2×1 depth texture of 16 bits (0.25 and 0.75) sampled with `params`.
    fn depth_texturing(params: TexParams) -> Texturing {
        let values = (Vec::new(), Some(vec![16384, 49151]));
        row_texturing(GL_DEPTH_COMPONENT16, values, &params, GL_REPLACE)
    }

    #[test]
    fn shadow_comparison_filters_the_results() {
        let linear = TexParams {
            min_filter: GL_LINEAR,
            mag_filter: GL_LINEAR,
            wrap_s: GL_CLAMP_TO_EDGE,
            compare_mode: GL_COMPARE_R_TO_TEXTURE,
            compare_func: GL_LEQUAL,
            ..TexParams::default()
        };
        let t = depth_texturing(linear);
        assert_eq!(t.coords_read(), 3, "r is read");
        // Between the two texel centres: only the second passes r <= z.
        let v = t.sample([0.5, 0.5, 0.5], None);
        assert_eq!(v, [0.5, 0.5, 0.5, 1.0]);
        // r is clamped to [0, 1]: -1 passes both, 2 neither.
        assert_eq!(t.sample([0.5, 0.5, -1.0], None)[0], 1.0);
        assert_eq!(t.sample([0.5, 0.5, 2.0], None)[0], 0.0);
        let alpha = depth_texturing(TexParams {
            depth_mode: GL_ALPHA,
            compare_func: GL_GREATER,
            min_filter: GL_NEAREST,
            mag_filter: GL_NEAREST,
            ..linear
        });
        assert_eq!(alpha.sample([0.25, 0.5, 0.5], None), [0.0, 0.0, 0.0, 1.0]);
        // Without comparison the depth itself, as luminance.
        let plain = depth_texturing(TexParams {
            compare_mode: GL_NONE,
            min_filter: GL_NEAREST,
            mag_filter: GL_NEAREST,
            ..linear
        });
        let z = 16384.0 * (1.0 / 65535.0f64) as f32;
        assert_eq!(plain.sample([0.25, 0.5, 0.0], None), [z, z, z, 1.0]);
    }

    #[test]
    fn environment_follows_the_base_format_tables() {
        let cf = [0.5, 0.5, 0.5, 0.5];
        let t = |f, m| {
            let tx = texturing(f, m);
            tx.apply_env(cf, tx.sample([0.5, 0.5, 0.0], None))
        };
        let (r, a) = (51.0 * (1.0 / 255.0), 204.0 * (1.0 / 255.0));
        assert_eq!(
            t(GL_RGB, GL_REPLACE)[3],
            0.5,
            "RGB keeps the fragment alpha"
        );
        assert_eq!(t(GL_ALPHA, GL_REPLACE), [0.5, 0.5, 0.5, a]);
        assert_eq!(
            t(GL_LUMINANCE, GL_MODULATE),
            [0.5 * r, 0.5 * r, 0.5 * r, 0.5]
        );
        assert_eq!(t(GL_INTENSITY, GL_ADD)[3], 0.5 + r);
        // DECAL with RGBA: lerp by the texel alpha, fragment alpha kept.
        let d = t(GL_RGBA, GL_DECAL);
        assert_eq!(d[0], 0.5 + a * (r - 0.5));
        assert_eq!(d[3], 0.5);
        // BLEND with intensity blends alpha towards the environment alpha.
        assert_eq!(t(GL_INTENSITY, GL_BLEND)[3], 0.5 + r * (0.5 - 0.5));
    }

    #[test]
    fn rounding_to_integers_matches_the_library() {
        let mut x = -5_000_000.0f32;
        while x < 5_000_000.0 {
            for v in [x, x + 0.5, x + 0.25, x - 0.5, x + 0.75] {
                assert_eq!(round_even_i32(v), v.round_ties_even() as i32, "{v}");
            }
            x += 997.125;
        }
        for v in [
            f32::NAN,
            f32::INFINITY,
            -1e30,
            4_194_303.5,
            -4_194_304.5,
            -0.5,
            0.5,
            1.5,
        ] {
            assert_eq!(round_even_i32(v), v.round_ties_even() as i32, "{v}");
        }
    }

    #[test]
    fn floor_and_round_match_the_library() {
        for x in [
            -3.5f32, -2.5, -0.5, -0.0, 0.0, 0.49999997, 0.5, 1.5, 2.5, 8388607.5, -8388607.5, 1e30,
            -1e30, 123.75, -123.25,
        ] {
            assert_eq!(floor(x), x.floor(), "{x}");
            assert_eq!(round_even(x), x.round_ties_even(), "{x}");
        }
        assert!(floor(f32::NAN).is_nan());
    }

    #[test]
    fn mirrored_repeat_reflects_every_other_period() {
        assert_eq!(mirror(0.25), 0.25);
        assert_eq!(mirror(1.25), 0.75);
        assert_eq!(mirror(-0.25), 0.25);
        assert_eq!(mirror(2.25), 0.25);
        assert_eq!(mirror(f32::NAN), 0.0);
        assert_eq!(nearestf(1.1, Axis::normalized(4), Wrap::Mirror), Some(3));
        assert_eq!(nearestf(1.0, Axis::normalized(4), Wrap::Mirror), Some(3));
        assert_eq!(
            linearf(0.0, Axis::normalized(4), Wrap::Mirror),
            (Some(0), Some(0), 0.5)
        );
    }

    #[test]
    fn fast_log2_is_piecewise_linear() {
        assert_eq!(fast_log2(4.0), 2.0);
        assert_eq!(fast_log2(3.0), 1.5);
        assert_eq!(exponent(3.9, 1) >> 1, 1);
    }
}

/// A draw's texturing: the texture units that texture (enabled, with a complete
/// texture), in unit order; each unit's environment takes the colour the unit before it
/// made, the first the fragment's primary colour (GL 1.5 §3.8.16).
#[derive(Clone, Debug, PartialEq)]
pub struct Stages(Vec<Texturing>);

/// No stages: what an untextured line that fogs per fragment goes through (see
/// `primitive::draw_segment`).
pub static NO_STAGES: Stages = Stages(Vec::new());

impl Stages {
    /// The stages of `units`, or None when no unit textures.
    pub fn new(units: Vec<Texturing>) -> Option<Self> {
        (!units.is_empty()).then_some(Stages(units))
    }

    pub fn iter(&self) -> std::slice::Iter<'_, Texturing> {
        self.0.iter()
    }

    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Only for [`NO_STAGES`]: a draw without texturing has no stages.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// One bit per texture unit that textures.
    pub fn units(&self) -> u8 {
        self.0.iter().fold(0, |m, t| m | 1 << t.unit)
    }

    /// Whether a stage samples a 3D texture (its r coordinate is interpolated).
    pub fn any_3d(&self) -> bool {
        self.0.iter().any(|t| t.coords_read() == 3)
    }

    /// The colour `primary` through each stage's environment with its texel, `texels`
    /// in stage order.
    #[inline]
    pub fn apply_envs(&self, primary: [f32; 4], texels: &[[f32; 4]]) -> [f32; 4] {
        if let ([stage], [texel]) = (self.0.as_slice(), texels) {
            if stage.env.combine.is_none() {
                // The common case: one unit, a classic environment.
                return stage.apply_env(primary, *texel);
            }
        }
        let mut color = primary;
        for (stage, &texel) in self.0.iter().zip(texels) {
            color = match &stage.env.combine {
                None => stage.apply_env(color, texel),
                Some(combine) => {
                    let inputs = super::combine::Inputs {
                        texel,
                        primary,
                        previous: color,
                        constant: stage.env.color,
                    };
                    // Another unit's texel, zero when it does not texture (Mesa's).
                    let unit_texel = |u: usize| {
                        self.0
                            .iter()
                            .position(|t| t.unit == u)
                            .map_or([0.0; 4], |k| texels[k])
                    };
                    combine.apply(&inputs, unit_texel)
                }
            };
        }
        color
    }
}
