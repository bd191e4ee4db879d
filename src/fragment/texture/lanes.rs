//! The texture lookups and environments most textured triangles draw with, eight pixels
//! at a time in AVX2's lanes (`raster::triangle`'s lane blocks):
//!
//! - a 2D image of 8-bit texels filtered linearly (GL_LINEAR, or GL_LINEAR_MIPMAP_NEAREST
//!   / _LINEAR with GL_LINEAR magnification), wrapped by GL_REPEAT or GL_CLAMP_TO_EDGE,
//!   with no swizzle and no level-of-detail bias or limits;
//! - a 2D depth texture compared to r (a shadow map, as MuJoCo's), GL_NEAREST, clamped;
//!
//! through GL_MODULATE, GL_REPLACE or GL_DECAL.
//!
//! Every step is the scalar path's arithmetic lane by lane, so the bytes are the same:
//! a quad's levels are [`Texturing::levels_of`]'s and `levels_at`'s choice; the indices
//! and 8-bit weights are `linear8`'s (rounding half to even by `cvtps2dq`, saturating as
//! the scalar cast does), a shadow map's `nearestf`'s; the texels are gathered; the
//! lerps are [`Spread::lerp`]'s `(a·(256 − w) + b·w + 128) >> 8` in 16-bit lanes; depths
//! are `sample_depth`'s and compared as `DepthSampling::value` compares them; the
//! environment is [`Texturing::apply_env`]'s IEEE operations with `f32::clamp`'s NaN
//! rule.
//!
//! [`Spread::lerp`]: super::Spread

#![cfg(target_arch = "x86_64")]

use super::{Axis, Base, Filter, Level, LodAdjust, Mip, Texturing, Wrap};
use crate::enums::*;
use crate::fragment::lanes::passes;
use crate::fragment::CompareFunc;
use crate::framebuffer::YAxis;
use crate::numeric::FLOAT_DEPTH;
use crate::simd::avx2::{saturate, store_u32};
use std::arch::x86_64::*;

/// A texture [`Texturing::lanes`] found the lanes can sample.
#[derive(Clone, Copy)]
pub struct LaneTexture<'a>(&'a Texturing);

/// The levels each lane samples, as its 2×2 quad chose them: the first, the second (the
/// first again when there is none) and the second's 8-bit weight (0 when there is none).
#[derive(Clone, Copy)]
pub struct QuadLevels {
    level0: __m256i,
    level1: __m256i,
    weight: __m256i,
}

impl QuadLevels {
    /// One level a lane, `level`.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn single(level: __m256i) -> QuadLevels {
        QuadLevels {
            level0: level,
            level1: level,
            weight: _mm256_setzero_si256(),
        }
    }
}

impl Texturing {
    /// The texture as the lanes sample it, when they can (see the module).
    #[inline]
    pub fn lanes(&self) -> Option<LaneTexture<'_>> {
        self.in_lanes.then_some(LaneTexture(self))
    }

    /// Whether the lanes can sample the texture (see the module), for
    /// [`Texturing::new`].
    pub(super) fn lanes_can_sample(&self) -> bool {
        let env = self.env.combine.is_none()
            && matches!(self.env.mode, GL_MODULATE | GL_REPLACE | GL_DECAL);
        let plain = self.dims == 2 && !self.cube && self.swizzle.is_none();
        // Each level's texels can be gathered at any index the wraps give (below
        // width·height, which fits the gather's i32 index).
        let gatherable = |l: &Level, len: usize| {
            let texels = i64::from(l.width) * i64::from(l.height);
            l.width > 0 && texels < i64::from(i32::MAX) && len as i64 >= texels
        };
        let levels = &self.faces[0];
        let sampler = match self.depth {
            None => {
                self.fixed_point
                    && (self.min, self.mag) == (Filter::Linear, Filter::Linear)
                    && self.lod_adjust == LodAdjust::Off
                    && levels.iter().all(|l| gatherable(l, l.texels.len()))
            }
            Some(depth) => {
                let stored = |l: &Level| match &l.depth_values {
                    Some((values, bits)) => {
                        let bits = u32::from(*bits);
                        (bits < 32 || bits == FLOAT_DEPTH) && gatherable(l, values.len())
                    }
                    None => false,
                };
                depth.compare.is_some()
                    && (self.min, self.mag, self.mip)
                        == (Filter::Nearest, Filter::Nearest, Mip::None)
                    && self.wrap[..2]
                        .iter()
                        .all(|w| matches!(w, Wrap::Clamp | Wrap::Edge))
                    && stored(&levels[0])
            }
        };
        env && plain && sampler
    }
}

impl LaneTexture<'_> {
    /// Whether a lookup reads r (a shadow map's reference) besides s and t.
    pub fn reads_r(&self) -> bool {
        self.0.coords_read() == 3
    }

    /// llvmpipe's y axis in the framebuffer the draw renders into.
    pub fn y_axis(&self) -> YAxis {
        self.0.y_axis
    }

    /// The levels of the four quads of a 4×2 block whose rows have coordinates `top`
    /// (s, t of the quads' first row in llvmpipe's window) and `next`, lanes 2k and
    /// 2k + 1 quad k's: [`Texturing::levels_of`] and `levels_at` in lanes (a 2D
    /// texture's ρ², its fast log2, with no adjustment to λ).
    ///
    /// # Safety
    /// The CPU has AVX2 (`simd::avx2()`).
    #[target_feature(enable = "avx2")]
    pub fn quad_levels(&self, top: [__m256; 2], next: [__m256; 2]) -> QuadLevels {
        let texture = self.0;
        let zero = _mm256_setzero_si256();
        if !texture.needs_lod() {
            return QuadLevels::single(zero);
        }
        let levels = &texture.faces[0];
        let (w, h) = (levels[0].width as f32, levels[0].height as f32);
        let last = _mm256_set1_epi32(levels.len() as i32 - 1);
        // A quad's first pixel is its even lane, its right neighbour the odd one.
        let (s, t) = (_mm256_moveldup_ps(top[0]), _mm256_moveldup_ps(top[1]));
        let a = _mm256_mul_ps(
            _mm256_sub_ps(_mm256_movehdup_ps(top[0]), s),
            _mm256_set1_ps(w),
        );
        let b = _mm256_mul_ps(
            _mm256_sub_ps(_mm256_movehdup_ps(top[1]), t),
            _mm256_set1_ps(h),
        );
        let c = _mm256_mul_ps(
            _mm256_sub_ps(_mm256_moveldup_ps(next[0]), s),
            _mm256_set1_ps(w),
        );
        let d = _mm256_mul_ps(
            _mm256_sub_ps(_mm256_moveldup_ps(next[1]), t),
            _mm256_set1_ps(h),
        );
        let x = _mm256_add_ps(_mm256_mul_ps(a, a), _mm256_mul_ps(b, b));
        let y = _mm256_add_ps(_mm256_mul_ps(c, c), _mm256_mul_ps(d, d));
        // f32::max: the other operand where one is NaN (`maxps` returns its second).
        let larger = _mm256_max_ps(y, x);
        let rho2 = _mm256_blendv_ps(larger, y, _mm256_cmp_ps::<_CMP_UNORD_Q>(x, x));
        let bits = _mm256_castps_si256(rho2);
        let biased = _mm256_and_si256(_mm256_srli_epi32::<23>(bits), _mm256_set1_epi32(0xFF));
        if texture.mip != Mip::Linear {
            // ⌊(e + 1) / 2⌋, clamped to the levels.
            let ipart = _mm256_srai_epi32::<1>(_mm256_sub_epi32(biased, _mm256_set1_epi32(126)));
            return QuadLevels::single(_mm256_min_epi32(_mm256_max_epi32(ipart, zero), last));
        }
        // λ = ½·fast_log2(ρ²): exponent + mantissa − 1.
        let exponent = _mm256_cvtepi32_ps(_mm256_sub_epi32(biased, _mm256_set1_epi32(127)));
        let mantissa = _mm256_or_si256(
            _mm256_and_si256(bits, _mm256_set1_epi32(0x007F_FFFF)),
            _mm256_set1_epi32(0x3F80_0000),
        );
        let mantissa = _mm256_sub_ps(_mm256_castsi256_ps(mantissa), _mm256_set1_ps(1.0));
        let lod = _mm256_mul_ps(_mm256_add_ps(exponent, mantissa), _mm256_set1_ps(0.5));
        let ipart = _mm256_floor_ps(lod);
        let frac = _mm256_sub_ps(lod, ipart);
        // λ is within ±64: the integer part converts exactly.
        let ipart = _mm256_cvttps_epi32(ipart);
        let below = _mm256_cmpgt_epi32(zero, ipart);
        let beyond = _mm256_cmpgt_epi32(ipart, _mm256_sub_epi32(last, _mm256_set1_epi32(1)));
        let one_level = _mm256_or_si256(below, beyond);
        let level0 = _mm256_blendv_epi8(_mm256_andnot_si256(below, ipart), last, beyond);
        let level1 = _mm256_blendv_epi8(
            _mm256_add_epi32(ipart, _mm256_set1_epi32(1)),
            level0,
            one_level,
        );
        let w = _mm256_cvttps_epi32(_mm256_mul_ps(frac, _mm256_set1_ps(256.0)));
        let unweighted = _mm256_or_si256(one_level, _mm256_cmpgt_epi32(zero, w));
        let weight = _mm256_andnot_si256(unweighted, _mm256_and_si256(w, _mm256_set1_epi32(0xFF)));
        QuadLevels {
            level0,
            level1,
            weight,
        }
    }

    /// The texels (RGBA8, one a lane) at coordinates (`s`, `t`) of the levels `quads`
    /// chose.
    ///
    /// # Safety
    /// The CPU has AVX2 and FMA (`simd::avx2()`).
    #[target_feature(enable = "avx2,fma")]
    fn sample(&self, s: __m256, t: __m256, quads: &QuadLevels) -> __m256i {
        let QuadLevels {
            level0,
            level1,
            weight,
        } = *quads;
        let (mut lowest, mut highest) = ([0u32; 8], [0u32; 8]);
        store_u32(level0, &mut lowest);
        store_u32(level1, &mut highest);
        let first = lowest.into_iter().min().unwrap_or(0) as i32;
        let last = highest.into_iter().max().unwrap_or(0) as i32;
        let levels = &self.0.faces[0];
        let (mut c0, mut c1) = (_mm256_setzero_si256(), _mm256_setzero_si256());
        for k in first..=last {
            let Some(level) = levels.get(k as usize) else {
                break;
            };
            let k = _mm256_set1_epi32(k);
            let (at0, at1) = (_mm256_cmpeq_epi32(level0, k), _mm256_cmpeq_epi32(level1, k));
            let at = _mm256_or_si256(at0, at1);
            if _mm256_testz_si256(at, at) != 0 {
                continue;
            }
            let texels = self.bilinear(level, s, t);
            c0 = _mm256_blendv_epi8(c0, texels, at0);
            c1 = _mm256_blendv_epi8(c1, texels, at1);
        }
        lerp_texels(c0, c1, weight)
    }

    /// The bilinear texels of `level` at (`s`, `t`): `fetch8_in::<2>`'s four texels
    /// blended along s in both rows, then along t.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn bilinear(&self, level: &Level, s: __m256, t: __m256) -> __m256i {
        let (i0, i1, ws) = linear_lanes(s, level.axes[0], self.0.wrap[0]);
        let (j0, j1, wt) = linear_lanes(t, level.axes[1], self.0.wrap[1]);
        let width = _mm256_set1_epi32(level.width);
        let (row0, row1) = (_mm256_mullo_epi32(j0, width), _mm256_mullo_epi32(j1, width));
        let texels = &level.texels;
        let t00 = gather(texels, _mm256_add_epi32(row0, i0));
        let t10 = gather(texels, _mm256_add_epi32(row0, i1));
        let t01 = gather(texels, _mm256_add_epi32(row1, i0));
        let t11 = gather(texels, _mm256_add_epi32(row1, i1));
        lerp_texels(lerp_texels(t00, t10, ws), lerp_texels(t01, t11, ws), wt)
    }

    /// The texels (r, g, b, a lanes of floats) at coordinates `str` (s, t and, when
    /// the texture reads it, r) of the levels `quads` chose, as `sample_lod` gives them.
    ///
    /// # Safety
    /// The CPU has AVX2 and FMA (`simd::avx2()`).
    #[target_feature(enable = "avx2,fma")]
    pub fn texels(&self, [s, t, r]: [__m256; 3], quads: &QuadLevels) -> [__m256; 4] {
        if self.0.depth.is_some() {
            return self.shadow(s, t, r);
        }
        let texels = self.sample(s, t, quads);
        let byte = _mm256_set1_epi32(0xFF);
        let unorm = |v: __m256i| {
            _mm256_mul_ps(
                _mm256_cvtepi32_ps(_mm256_and_si256(v, byte)),
                _mm256_set1_ps(1.0 / 255.0),
            )
        };
        [
            unorm(texels),
            unorm(_mm256_srli_epi32::<8>(texels)),
            unorm(_mm256_srli_epi32::<16>(texels)),
            unorm(_mm256_srli_epi32::<24>(texels)),
        ]
    }

    /// A shadow map's texels: the nearest depth (`nearestf` clamped to the image)
    /// compared to the reference r (clamped to [0, 1] unless the texture is float),
    /// 1 or 0, where GL_DEPTH_TEXTURE_MODE puts it.
    #[target_feature(enable = "avx2,fma")]
    fn shadow(&self, s: __m256, t: __m256, r: __m256) -> [__m256; 4] {
        let texture = self.0;
        let level = &texture.faces[0][0];
        let (Some(depth), Some((values, bits))) = (texture.depth, &level.depth_values) else {
            return [_mm256_setzero_ps(); 4];
        };
        let r = if depth.clamp_reference {
            saturate(r)
        } else {
            r
        };
        let i = nearest_clamped(s, level.axes[0]);
        let j = nearest_clamped(t, level.axes[1]);
        let stored = gather(
            values,
            _mm256_add_epi32(_mm256_mullo_epi32(j, _mm256_set1_epi32(level.width)), i),
        );
        let z = if u32::from(*bits) == FLOAT_DEPTH {
            // `float_depth`: the key's low bits where its top bit is set, else its
            // complement.
            let top = _mm256_srai_epi32::<31>(stored);
            let positive = _mm256_and_si256(stored, _mm256_set1_epi32(i32::MAX));
            let negative = _mm256_xor_si256(stored, _mm256_set1_epi32(-1));
            _mm256_castsi256_ps(_mm256_blendv_epi8(negative, positive, top))
        } else {
            // Below 2^24: the conversion is exact, then `sample_depth`'s one product.
            let scale = crate::texture::sample_depth(1, *bits);
            _mm256_mul_ps(_mm256_cvtepi32_ps(stored), _mm256_set1_ps(scale))
        };
        // `DepthSampling::value`'s `r FUNC z` (any other enum: never).
        let func = depth.compare.and_then(CompareFunc::from_gl);
        let pass = passes(func.unwrap_or(CompareFunc::Never), r, z);
        let (zero, one) = (_mm256_setzero_ps(), _mm256_set1_ps(1.0));
        let v = _mm256_and_ps(pass, one);
        match depth.mode {
            GL_INTENSITY => [v; 4],
            GL_ALPHA => [zero, zero, zero, v],
            GL_RED => [v, zero, zero, one],
            _ => [v, v, v, one],
        }
    }

    /// The fragment colours `cf` (r, g, b, a lanes) through the environment with
    /// texels `t`: `apply_env`'s table for GL_MODULATE, GL_REPLACE and GL_DECAL,
    /// clamped.
    ///
    /// # Safety
    /// The CPU has AVX2 (`simd::avx2()`).
    #[target_feature(enable = "avx2")]
    pub fn environment(&self, cf: [__m256; 4], t: [__m256; 4]) -> [__m256; 4] {
        let rgb = |c: [__m256; 4]| [c[0], c[1], c[2]];
        let modulated = |k: usize| _mm256_mul_ps(cf[k], t[k]);
        let (c, a) = match (self.0.env.mode, self.0.base) {
            (GL_REPLACE, Base::Alpha) => (rgb(cf), t[3]),
            (GL_REPLACE, Base::Luminance | Base::Rgb) => (rgb(t), cf[3]),
            (GL_REPLACE, _) => (rgb(t), t[3]),
            (GL_DECAL, Base::Rgb) => (rgb(t), cf[3]),
            (GL_DECAL, Base::Rgba) => {
                let lerp = |k: usize| {
                    _mm256_add_ps(cf[k], _mm256_mul_ps(t[3], _mm256_sub_ps(t[k], cf[k])))
                };
                ([lerp(0), lerp(1), lerp(2)], cf[3])
            }
            (GL_DECAL, _) => (rgb(cf), cf[3]),
            (_, Base::Alpha) => (rgb(cf), modulated(3)),
            (_, Base::Luminance | Base::Rgb) => ([modulated(0), modulated(1), modulated(2)], cf[3]),
            (_, _) => ([modulated(0), modulated(1), modulated(2)], modulated(3)),
        };
        [
            clamp_unit(c[0]),
            clamp_unit(c[1]),
            clamp_unit(c[2]),
            clamp_unit(a),
        ]
    }
}

/// `nearestf` for GL_CLAMP and GL_CLAMP_TO_EDGE in lanes: ⌊s·scale⌋ saturated to i32
/// (`cvttps2dq` of the floor, i32::MAX above its range; NaN's i32::MIN clamps to 0 as
/// the scalar's 0 does), clamped to the image.
#[target_feature(enable = "avx2")]
#[inline]
fn nearest_clamped(s: __m256, Axis { len, scale }: Axis) -> __m256i {
    let u = _mm256_floor_ps(_mm256_mul_ps(s, _mm256_set1_ps(scale)));
    let i = saturated_above(_mm256_cvttps_epi32(u), u);
    _mm256_min_epi32(
        _mm256_max_epi32(i, _mm256_setzero_si256()),
        _mm256_set1_epi32(len - 1),
    )
}

/// `f32::clamp(x, 0.0, 1.0)` in lanes: NaN stays NaN.
///
/// # Safety
/// The CPU has AVX2 (`simd::avx2()`).
#[target_feature(enable = "avx2")]
#[inline]
pub fn clamp_unit(x: __m256) -> __m256 {
    let (zero, one) = (_mm256_setzero_ps(), _mm256_set1_ps(1.0));
    let low = _mm256_blendv_ps(x, zero, _mm256_cmp_ps::<_CMP_LT_OQ>(x, zero));
    _mm256_blendv_ps(low, one, _mm256_cmp_ps::<_CMP_GT_OQ>(low, one))
}

/// `converted`, the i32 conversion of `x` by `cvtps2dq` or `cvttps2dq` (i32::MIN out of
/// range), with i32::MAX where x ≥ 2^31, as Rust's saturating cast gives.
#[target_feature(enable = "avx2")]
#[inline]
fn saturated_above(converted: __m256i, x: __m256) -> __m256i {
    let above = _mm256_cmp_ps::<_CMP_GE_OQ>(x, _mm256_set1_ps(2_147_483_648.0));
    _mm256_blendv_epi8(
        converted,
        _mm256_set1_epi32(i32::MAX),
        _mm256_castps_si256(above),
    )
}

/// `round_even_i32` in lanes: `cvtps2dq` rounds half to even (the default rounding
/// mode) and gives i32::MIN out of range; the scalar cast saturates above and takes NaN
/// to 0.
#[target_feature(enable = "avx2")]
#[inline]
fn round_even_i32(x: __m256) -> __m256i {
    let rounded = saturated_above(_mm256_cvtps_epi32(x), x);
    _mm256_and_si256(
        rounded,
        _mm256_castps_si256(_mm256_cmp_ps::<_CMP_ORD_Q>(x, x)),
    )
}

/// `linear8` in lanes: the two texel indices and the 8-bit weight along one axis.
#[target_feature(enable = "avx2")]
#[inline]
fn linear_lanes(s: __m256, Axis { len, scale }: Axis, wrap: Wrap) -> (__m256i, __m256i, __m256i) {
    let pot = len & (len - 1) == 0;
    let (zero, one) = (_mm256_setzero_si256(), _mm256_set1_epi32(1));
    let last = _mm256_set1_epi32(len - 1);
    let (byte, half) = (_mm256_set1_epi32(0xFF), _mm256_set1_epi32(128));
    if wrap == Wrap::Repeat && !pot {
        let f = _mm256_sub_ps(s, _mm256_floor_ps(s));
        let scaled = _mm256_mul_ps(
            _mm256_mul_ps(f, _mm256_set1_ps(len as f32)),
            _mm256_set1_ps(256.0),
        );
        let c = _mm256_sub_epi32(round_even_i32(scaled), half);
        let i0 = _mm256_srai_epi32::<8>(c);
        let i0 = _mm256_blendv_epi8(i0, last, _mm256_cmpgt_epi32(zero, i0));
        let i0 = _mm256_min_epi32(i0, last);
        let i1 = _mm256_andnot_si256(_mm256_cmpeq_epi32(i0, last), _mm256_add_epi32(i0, one));
        return (i0, i1, _mm256_and_si256(c, byte));
    }
    let c = round_even_i32(_mm256_mul_ps(s, _mm256_set1_ps(scale * 256.0)));
    let c = _mm256_sub_epi32(c, half);
    let (i, w) = (_mm256_srai_epi32::<8>(c), _mm256_and_si256(c, byte));
    if wrap == Wrap::Repeat {
        return (
            _mm256_and_si256(i, last),
            _mm256_and_si256(_mm256_add_epi32(i, one), last),
            w,
        );
    }
    // Clamped to the edge: i.clamp(0, len − 1), and i.saturating_add(1) clamped, which
    // is i.clamp(−1, len − 2) + 1.
    let i0 = _mm256_min_epi32(_mm256_max_epi32(i, zero), last);
    let below_last = _mm256_set1_epi32(len - 2);
    let i1 = _mm256_min_epi32(_mm256_max_epi32(i, _mm256_set1_epi32(-1)), below_last);
    (i0, _mm256_add_epi32(i1, one), w)
}

/// The 4-byte items at `indices` (each below `items.len()`: they are clamped there).
#[target_feature(enable = "avx2")]
#[inline]
#[allow(unsafe_code)] // the gather reads through a pointer
fn gather<T: Copy>(items: &[T], indices: __m256i) -> __m256i {
    const { assert!(std::mem::size_of::<T>() == 4) };
    let last = _mm256_set1_epi32(items.len().saturating_sub(1).min(i32::MAX as usize) as i32);
    let indices = _mm256_min_epu32(indices, last);
    // SAFETY: every index is at most items.len() − 1 (unsigned minimum above; `lanes`
    // admits only non-empty levels), so each 4-byte read is inside `items`.
    unsafe { _mm256_i32gather_epi32::<4>(items.as_ptr().cast(), indices) }
}

/// `Spread::lerp` of eight texels towards eight others by weights 0–255 (one a lane):
/// `(a·(256 − w) + b·w + 128) >> 8` per channel in 16-bit lanes, whose terms stay below
/// 2^16.
#[target_feature(enable = "avx2")]
#[inline]
fn lerp_texels(a: __m256i, b: __m256i, w: __m256i) -> __m256i {
    let zero = _mm256_setzero_si256();
    let w16 = _mm256_or_si256(w, _mm256_slli_epi32::<16>(w));
    let (w_low, w_high) = (
        _mm256_unpacklo_epi32(w16, w16),
        _mm256_unpackhi_epi32(w16, w16),
    );
    let low = lerp16(
        _mm256_unpacklo_epi8(a, zero),
        _mm256_unpacklo_epi8(b, zero),
        w_low,
    );
    let high = lerp16(
        _mm256_unpackhi_epi8(a, zero),
        _mm256_unpackhi_epi8(b, zero),
        w_high,
    );
    _mm256_packus_epi16(low, high)
}

#[target_feature(enable = "avx2")]
#[inline]
fn lerp16(a: __m256i, b: __m256i, w: __m256i) -> __m256i {
    let keep = _mm256_sub_epi16(_mm256_set1_epi16(256), w);
    let sum = _mm256_add_epi16(_mm256_mullo_epi16(a, keep), _mm256_mullo_epi16(b, w));
    _mm256_srli_epi16::<8>(_mm256_add_epi16(sum, _mm256_set1_epi16(0x80)))
}

#[cfg(test)]
mod tests {
    use super::super::tests::tex_image;
    use super::super::{Dim, Env};
    use super::*;
    use crate::texture::{InternalFormat, TexParams};
    use crate::types::GLenum;
    use std::sync::Arc;

    /// A mipmapped `width`×`height` texture of `internal_format` with pseudo-random
    /// texels, sampled with `params` under environment `mode`.
    fn mipmapped(
        (width, height): (usize, usize),
        internal_format: GLenum,
        params: &TexParams,
        mode: GLenum,
    ) -> Texturing {
        let format = InternalFormat::from_gl(internal_format).unwrap();
        let mut seed = 7u32;
        let mut levels = Vec::new();
        let (mut w, mut h) = (width, height);
        loop {
            let texels = (0..w * h)
                .map(|_| {
                    seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                    format.texel(seed.to_le_bytes())
                })
                .collect();
            levels.push(tex_image(internal_format, (w, h), texels));
            if (w, h) == (1, 1) {
                break;
            }
            (w, h) = ((w / 2).max(1), (h / 2).max(1));
        }
        let env = Env {
            mode,
            color: [0.0; 4],
            lod_bias: 0.0,
            combine: None,
        };
        let axis = YAxis::window(8);
        Texturing::new(0, Dim::Two, vec![levels], params, env, axis).unwrap()
    }

    /// Coordinates for the lanes: ordinary ones at several scales (every level of
    /// detail), and huge, infinite and NaN ones.
    fn coordinate(seed: &mut u32) -> f32 {
        *seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
        let unit = (*seed >> 8) as f32 / (1 << 24) as f32;
        match *seed % 23 {
            0 => f32::NAN,
            1 => f32::INFINITY,
            2 => -1.0e9,
            3 => 3.0e7 * unit,
            _ => (unit - 0.5) * [0.01, 0.1, 1.0, 4.0, 40.0][(*seed % 5) as usize],
        }
    }

    #[test]
    #[allow(unsafe_code)] // calls the AVX2 code once its run-time check passed
    fn lanes_sample_what_the_scalar_path_samples() {
        if !crate::simd::avx2() {
            return;
        }
        let filters = [GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR];
        let wraps = [GL_REPEAT, GL_CLAMP_TO_EDGE];
        let mut seed = 1u32;
        let mut sampled = 0;
        for size in [(16, 8), (12, 6), (1, 5)] {
            for (filter, wrap) in filters.iter().flat_map(|f| wraps.map(|w| (*f, w))) {
                for (format, mode) in [
                    (GL_RGBA8, GL_MODULATE),
                    (GL_RGB8, GL_REPLACE),
                    (GL_RGBA8, GL_DECAL),
                ] {
                    let params = TexParams {
                        min_filter: filter,
                        mag_filter: GL_LINEAR,
                        wrap_s: wrap,
                        wrap_t: GL_REPEAT,
                        ..TexParams::default()
                    };
                    let texture = mipmapped(size, format, &params, mode);
                    let lanes = texture.lanes().expect("the lanes sample it");
                    for _ in 0..40 {
                        let mut rows = [[[0.0f32; 8]; 2]; 2];
                        for v in rows.iter_mut().flatten().flatten() {
                            *v = coordinate(&mut seed);
                        }
                        let cf = [0.25, 0.5, 1.0, 0.75];
                        // SAFETY: simd::avx2() found AVX2 and FMA.
                        let colors = unsafe { lane_colors(lanes, &rows, cf) };
                        for (l, color) in colors.iter().enumerate() {
                            let at = |r: usize, l: usize| [rows[r][0][l], rows[r][1][l], 0.0];
                            let k = l & !1;
                            let quad = [at(0, k), at(0, k + 1), at(1, k)];
                            let texel = texture.sample(at(0, l), Some(&quad));
                            let expected = texture.apply_env(cf, texel);
                            assert_eq!(
                                color.map(f32::to_bits),
                                expected.map(f32::to_bits),
                                "{size:?} {filter:#x} {wrap:#x} {mode:#x} lane {l}, quad {quad:?}"
                            );
                            sampled += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(sampled, 3 * 6 * 3 * 40 * 8);
    }

    #[test]
    #[allow(unsafe_code)] // calls the AVX2 code once its run-time check passed
    fn lanes_compare_shadow_maps_as_the_scalar_path() {
        if !crate::simd::avx2() {
            return;
        }
        let funcs = [
            GL_LEQUAL,
            GL_GEQUAL,
            GL_LESS,
            GL_GREATER,
            GL_EQUAL,
            GL_NOTEQUAL,
            GL_ALWAYS,
            GL_NEVER,
        ];
        let modes = [GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_RED];
        let envs = [GL_MODULATE, GL_REPLACE, GL_DECAL];
        let mut seed = 3u32;
        let mut sampled = 0;
        for format in [
            GL_DEPTH_COMPONENT24,
            GL_DEPTH_COMPONENT32F,
            GL_DEPTH_COMPONENT16,
        ] {
            for (k, &compare_func) in funcs.iter().enumerate() {
                let (w, h) = (7, 5);
                let mut image = tex_image(format, (w, h), vec![[0; 4]; w * h]);
                let bits = image.format.depth;
                let values = (0..w * h)
                    .map(|n| {
                        let z = n as f32 / (w * h) as f32;
                        if u32::from(bits) == FLOAT_DEPTH {
                            crate::numeric::float_depth_key(z)
                        } else {
                            (z * crate::texture::depth_max(bits) as f32) as u32
                        }
                    })
                    .collect();
                image.depth_values = Some(Arc::new(values));
                let params = TexParams {
                    min_filter: GL_NEAREST,
                    mag_filter: GL_NEAREST,
                    wrap_s: [GL_CLAMP_TO_EDGE, GL_CLAMP][k % 2],
                    wrap_t: GL_CLAMP_TO_EDGE,
                    compare_mode: GL_COMPARE_R_TO_TEXTURE,
                    compare_func,
                    depth_mode: modes[k % 4],
                    ..TexParams::default()
                };
                let env = Env {
                    mode: envs[k % 3],
                    color: [0.0; 4],
                    lod_bias: 0.0,
                    combine: None,
                };
                let axis = YAxis::window(8);
                let texture =
                    Texturing::new(0, Dim::Two, vec![vec![image]], &params, env, axis).unwrap();
                let lanes = texture.lanes().expect("the lanes sample it");
                for _ in 0..40 {
                    let mut str = [[0.0f32; 8]; 3];
                    for v in str.iter_mut().flatten() {
                        *v = coordinate(&mut seed) + 0.5;
                    }
                    let cf = [0.25, 0.5, 1.0, 0.75];
                    // SAFETY: simd::avx2() found AVX2 and FMA.
                    let colors = unsafe { shadow_colors(lanes, &str, cf) };
                    for (l, color) in colors.iter().enumerate() {
                        let at = [str[0][l], str[1][l], str[2][l]];
                        let expected = texture.apply_env(cf, texture.sample(at, None));
                        assert_eq!(
                            color.map(f32::to_bits),
                            expected.map(f32::to_bits),
                            "{format:#x} {compare_func:#x} lane {l} at {at:?}"
                        );
                        sampled += 1;
                    }
                }
            }
        }
        assert_eq!(sampled, 3 * 8 * 40 * 8);
    }

    /// The lanes' colours of a shadow map at coordinates `str`.
    #[target_feature(enable = "avx2,fma")]
    fn shadow_colors(lanes: LaneTexture, str: &[[f32; 8]; 3], cf: [f32; 4]) -> [[f32; 4]; 8] {
        use crate::simd::avx2::{load, store};
        let zero = _mm256_setzero_ps();
        let none = lanes.quad_levels([zero; 2], [zero; 2]);
        let texels = lanes.texels(str.map(|c| load(&c)), &none);
        let rgba = lanes.environment(cf.map(|c| _mm256_set1_ps(c)), texels);
        let mut channels = [[0.0f32; 8]; 4];
        for (channel, v) in channels.iter_mut().zip(rgba) {
            store(v, channel);
        }
        std::array::from_fn(|l| [0, 1, 2, 3].map(|c| channels[c][l]))
    }

    /// The lanes' colours of row 0 of a block with rows of coordinates `rows`.
    #[target_feature(enable = "avx2,fma")]
    fn lane_colors(lanes: LaneTexture, rows: &[[[f32; 8]; 2]; 2], cf: [f32; 4]) -> [[f32; 4]; 8] {
        use crate::simd::avx2::{load, store};
        let [top, next] = rows.map(|[s, t]| [load(&s), load(&t)]);
        let levels = lanes.quad_levels(top, next);
        let texels = lanes.texels([top[0], top[1], _mm256_setzero_ps()], &levels);
        let rgba = lanes.environment(cf.map(|c| _mm256_set1_ps(c)), texels);
        let mut channels = [[0.0f32; 8]; 4];
        for (channel, v) in channels.iter_mut().zip(rgba) {
            store(v, channel);
        }
        std::array::from_fn(|l| [0, 1, 2, 3].map(|c| channels[c][l]))
    }
}
