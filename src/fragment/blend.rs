//! Blending (glBlendFunc, glBlendFuncSeparate, glBlendEquation, glBlendColor), the alpha
//! test (glAlphaFunc) and logic ops (glLogicOp): the colour half of the per-fragment
//! operations. Blending runs in the colour buffer's arithmetic ([`Channel`]), as
//! llvmpipe's does: 8- and 16-bit fixed point, or float.

use super::CompareFunc;
use crate::enums::*;
use crate::types::GLenum;

/// glBlendFunc's factors for one side, checked.
pub fn is_blend_factor(factor: GLenum, destination: bool) -> bool {
    match factor {
        GL_ZERO
        | GL_ONE
        | GL_SRC_ALPHA
        | GL_ONE_MINUS_SRC_ALPHA
        | GL_DST_ALPHA
        | GL_ONE_MINUS_DST_ALPHA
        | GL_CONSTANT_COLOR
        | GL_ONE_MINUS_CONSTANT_COLOR
        | GL_CONSTANT_ALPHA
        | GL_ONE_MINUS_CONSTANT_ALPHA
        | GL_SRC_COLOR
        | GL_ONE_MINUS_SRC_COLOR
        | GL_DST_COLOR
        | GL_ONE_MINUS_DST_COLOR => true,
        // GL_SRC_ALPHA_SATURATE is a source factor only.
        GL_SRC_ALPHA_SATURATE => !destination,
        _ => false,
    }
}

pub fn is_blend_equation(mode: GLenum) -> bool {
    matches!(
        mode,
        GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX
    )
}

pub fn is_logic_op(op: GLenum) -> bool {
    (GL_CLEAR..=GL_SET).contains(&op)
}

/// The blend state of one draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blend {
    /// Source and destination factors for RGB and for alpha.
    pub src_rgb: GLenum,
    pub dst_rgb: GLenum,
    pub src_alpha: GLenum,
    pub dst_alpha: GLenum,
    pub equation_rgb: GLenum,
    pub equation_alpha: GLenum,
    pub constant: [f32; 4],
}

/// One channel of the arithmetic llvmpipe blends in, which is the colour buffer's:
/// unorm8 and unorm16 in fixed point (products rounded, sums saturating), floats in f32.
pub trait Channel: Copy + PartialOrd {
    const ZERO: Self;
    const ONE: Self;
    /// A fragment colour component as this arithmetic takes it.
    fn from_float(c: f32) -> Self;
    fn mul(self, other: Self) -> Self;
    fn add(self, other: Self) -> Self;
    /// self − other (saturating at 0 in fixed point).
    fn sub(self, other: Self) -> Self;
    fn min(self, other: Self) -> Self {
        if other < self {
            other
        } else {
            self
        }
    }
    fn max(self, other: Self) -> Self {
        if other > self {
            other
        } else {
            self
        }
    }
}

impl Channel for u8 {
    const ZERO: u8 = 0;
    const ONE: u8 = 255;
    #[inline]
    fn from_float(c: f32) -> u8 {
        super::to_unorm8(c)
    }
    /// a·b/255 rounded to nearest, exactly, in integers: llvmpipe's unorm8 multiply.
    #[inline]
    fn mul(self, b: u8) -> u8 {
        let t = self as u32 * b as u32 + 128;
        ((t + (t >> 8)) >> 8) as u8
    }
    #[inline]
    fn add(self, b: u8) -> u8 {
        self.saturating_add(b)
    }
    #[inline]
    fn sub(self, b: u8) -> u8 {
        self.saturating_sub(b)
    }
}

impl Channel for u16 {
    const ZERO: u16 = 0;
    const ONE: u16 = 65535;
    #[inline]
    fn from_float(c: f32) -> u16 {
        crate::framebuffer::precision::to_unorm(c, 16) as u16
    }
    /// a·b/65535 as llvmpipe's `lp_build_mul_norm` approximates it:
    /// (a·b + (a·b >> 16) + 2^15) >> 16.
    #[inline]
    fn mul(self, b: u16) -> u16 {
        let ab = self as u64 * b as u64;
        ((ab + (ab >> 16) + 0x8000) >> 16) as u16
    }
    #[inline]
    fn add(self, b: u16) -> u16 {
        self.saturating_add(b)
    }
    #[inline]
    fn sub(self, b: u16) -> u16 {
        self.saturating_sub(b)
    }
}

impl Channel for f32 {
    const ZERO: f32 = 0.0;
    const ONE: f32 = 1.0;
    #[inline]
    fn from_float(c: f32) -> f32 {
        c
    }
    #[inline]
    fn mul(self, b: f32) -> f32 {
        self * b
    }
    #[inline]
    fn add(self, b: f32) -> f32 {
        self + b
    }
    #[inline]
    fn sub(self, b: f32) -> f32 {
        self - b
    }
}

impl Blend {
    /// The blend into a colour buffer without alpha, as Mesa's state tracker sets it
    /// up (`fix_xrgb_alpha`): GL_DST_ALPHA reads as 1, so it is GL_ONE, and
    /// GL_ONE_MINUS_DST_ALPHA and GL_SRC_ALPHA_SATURATE are GL_ZERO, whatever the
    /// buffer holds in place of alpha (an intensity texture's texels hold I there).
    pub fn without_dst_alpha(self) -> Blend {
        let fix = |factor: GLenum| match factor {
            GL_DST_ALPHA => GL_ONE,
            GL_ONE_MINUS_DST_ALPHA | GL_SRC_ALPHA_SATURATE => GL_ZERO,
            f => f,
        };
        Blend {
            src_rgb: fix(self.src_rgb),
            dst_rgb: fix(self.dst_rgb),
            src_alpha: fix(self.src_alpha),
            dst_alpha: fix(self.dst_alpha),
            ..self
        }
    }

    /// One blend factor for `channel` (3 = alpha), `c` the constant colour.
    #[inline(always)]
    fn factor<C: Channel>(
        factor: GLenum,
        (src, dst, c): (&[C; 4], &[C; 4], &[C; 4]),
        channel: usize,
    ) -> C {
        let one = C::ONE;
        match factor {
            GL_ZERO => C::ZERO,
            GL_ONE => one,
            GL_SRC_COLOR => src[channel],
            GL_ONE_MINUS_SRC_COLOR => one.sub(src[channel]),
            GL_DST_COLOR => dst[channel],
            GL_ONE_MINUS_DST_COLOR => one.sub(dst[channel]),
            GL_SRC_ALPHA => src[3],
            GL_ONE_MINUS_SRC_ALPHA => one.sub(src[3]),
            GL_DST_ALPHA => dst[3],
            GL_ONE_MINUS_DST_ALPHA => one.sub(dst[3]),
            GL_CONSTANT_COLOR => c[channel],
            GL_ONE_MINUS_CONSTANT_COLOR => one.sub(c[channel]),
            GL_CONSTANT_ALPHA => c[3],
            GL_ONE_MINUS_CONSTANT_ALPHA => one.sub(c[3]),
            // GL_SRC_ALPHA_SATURATE: min(As, 1 - Ad) for RGB, 1 for alpha.
            _ if channel == 3 => one,
            _ => src[3].min(one.sub(dst[3])),
        }
    }

    /// The blended colour of source `src` (a fragment) over stored `dst`, in the
    /// buffer's arithmetic `C`: the source converts to it first (llvmpipe blends in
    /// the colour buffer's format).
    #[inline]
    pub fn apply_in<C: Channel>(&self, src: &[f32; 4], dst: [C; 4]) -> [C; 4] {
        let s = [
            C::from_float(src[0]),
            C::from_float(src[1]),
            C::from_float(src[2]),
            C::from_float(src[3]),
        ];
        if self.is_over() {
            // The "over" operator most programs blend with, without the factors' match.
            let (a, keep) = (s[3], C::ONE.sub(s[3]));
            let mut out = dst;
            for i in 0..4 {
                out[i] = s[i].mul(a).add(dst[i].mul(keep));
            }
            return out;
        }
        // The constant colour converts once per fragment, and only when a factor reads
        // it (converting it in every factor was a fifth of a blended textured fill).
        let constant = |f: GLenum| (GL_CONSTANT_COLOR..=GL_ONE_MINUS_CONSTANT_ALPHA).contains(&f);
        let c = if constant(self.src_rgb)
            || constant(self.dst_rgb)
            || constant(self.src_alpha)
            || constant(self.dst_alpha)
        {
            self.constant.map(C::from_float)
        } else {
            [C::ZERO; 4]
        };
        // A plain loop the compiler unrolls (`array::from_fn`'s closure stayed a call
        // per channel: callgrind counted 380 instructions a fragment here).
        let mut out = dst;
        for i in 0..4 {
            let (sf, df, eq) = if i == 3 {
                (self.src_alpha, self.dst_alpha, self.equation_alpha)
            } else {
                (self.src_rgb, self.dst_rgb, self.equation_rgb)
            };
            out[i] = match eq {
                GL_MIN => s[i].min(dst[i]),
                GL_MAX => s[i].max(dst[i]),
                _ => {
                    let a = s[i].mul(Self::factor(sf, (&s, &dst, &c), i));
                    let b = dst[i].mul(Self::factor(df, (&s, &dst, &c), i));
                    match eq {
                        GL_FUNC_SUBTRACT => a.sub(b),
                        GL_FUNC_REVERSE_SUBTRACT => b.sub(a),
                        _ => a.add(b),
                    }
                }
            };
        }
        out
    }

    /// Whether this is the "over" operator (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA for
    /// colour and alpha, GL_FUNC_ADD).
    #[inline]
    pub fn is_over(&self) -> bool {
        self.src_rgb == GL_SRC_ALPHA
            && self.dst_rgb == GL_ONE_MINUS_SRC_ALPHA
            && self.src_alpha == GL_SRC_ALPHA
            && self.dst_alpha == GL_ONE_MINUS_SRC_ALPHA
            && self.equation_rgb == GL_FUNC_ADD
            && self.equation_alpha == GL_FUNC_ADD
    }

    /// [`Self::apply_in`] for an 8-bit colour buffer. Measured: white at alpha 0.5
    /// over 26 gives 141, where float blending gives 140. The over operator runs in
    /// SSE2 on x86_64 ([`over8_sse2`]; `apply_in`'s lines for it are the reference).
    #[inline]
    #[allow(unsafe_code)] // calls the SSE2 copy, which every x86_64 CPU runs
    pub fn apply(&self, src: &[f32; 4], dst: [u8; 4]) -> [u8; 4] {
        #[cfg(target_arch = "x86_64")]
        if self.is_over() {
            // SAFETY: SSE2 is part of the x86_64 baseline: every CPU this code runs on
            // has it.
            return unsafe { over8_sse2(src, dst) };
        }
        self.apply_in(src, dst)
    }
}

/// [`Blend::apply_in`]'s over operator into 8 bits, one pixel's four channels in SSE2's
/// lanes: `to_unorm8` as a clamp to [0, 1] (NaN to 0: `maxps` returns its second
/// operand when the first is NaN) then the same `c·(255/256) + 32768` (two roundings,
/// as the scalar), the unorm8 multiply `t = a·b + 128, (t + (t >> 8)) >> 8` in 16-bit
/// lanes (t ≤ 65153 and t + (t >> 8) ≤ 65407 stay below 2^16) and the saturating add
/// by `packus` of sums ≤ 510.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
#[inline]
fn over8_sse2(src: &[f32; 4], dst: [u8; 4]) -> [u8; 4] {
    use std::arch::x86_64::*;
    let c = _mm_set_ps(src[3], src[2], src[1], src[0]);
    let clamped = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0));
    let magic = _mm_add_ps(
        _mm_mul_ps(clamped, _mm_set1_ps(255.0 / 256.0)),
        _mm_set1_ps(32768.0),
    );
    let s32 = _mm_and_si128(_mm_castps_si128(magic), _mm_set1_epi32(0xFF));
    // [s0, s1, s2, s3, d0, d1, d2, d3] in 16-bit lanes.
    let d = _mm_unpacklo_epi8(
        _mm_cvtsi32_si128(i32::from_le_bytes(dst)),
        _mm_setzero_si128(),
    );
    let s16 = _mm_packs_epi32(s32, s32);
    let x = _mm_unpacklo_epi64(s16, d);
    let a = _mm_extract_epi16::<3>(s16) as i16;
    let keep = 255 - a;
    let y = _mm_set_epi16(keep, keep, keep, keep, a, a, a, a);
    let t = _mm_add_epi16(_mm_mullo_epi16(x, y), _mm_set1_epi16(128));
    let m = _mm_srli_epi16::<8>(_mm_add_epi16(t, _mm_srli_epi16::<8>(t)));
    let sum = _mm_add_epi16(m, _mm_srli_si128::<8>(m));
    (_mm_cvtsi128_si32(_mm_packus_epi16(sum, sum)) as u32).to_le_bytes()
}

/// glLogicOp applied to one 8-bit component.
pub fn logic_op(op: GLenum, s: u8, d: u8) -> u8 {
    logic_op16(op, s.into(), d.into()) as u8
}

/// glLogicOp applied to one component of up to 16 bits (the caller masks the result).
pub fn logic_op16(op: GLenum, s: u16, d: u16) -> u16 {
    match op {
        GL_CLEAR => 0,
        GL_AND => s & d,
        GL_AND_REVERSE => s & !d,
        GL_COPY => s,
        GL_AND_INVERTED => !s & d,
        GL_NOOP => d,
        GL_XOR => s ^ d,
        GL_OR => s | d,
        GL_NOR => !(s | d),
        GL_EQUIV => !(s ^ d),
        GL_INVERT => !d,
        GL_OR_REVERSE => s | !d,
        GL_COPY_INVERTED => !s,
        GL_OR_INVERTED => !s | d,
        GL_NAND => !(s & d),
        _ => 0xFFFF, // GL_SET
    }
}

/// The colour-buffer state glAlphaFunc, glBlend* and glLogicOp set (as set; the
/// enables live with the other capabilities).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorState {
    pub alpha_func: CompareFunc,
    /// The alpha reference, clamped to [0, 1].
    pub alpha_ref: f32,
    pub blend: Blend,
    pub logic_op: GLenum,
}

impl Default for ColorState {
    fn default() -> Self {
        ColorState {
            alpha_func: CompareFunc::Always,
            alpha_ref: 0.0,
            blend: Blend {
                src_rgb: GL_ONE,
                dst_rgb: GL_ZERO,
                src_alpha: GL_ONE,
                dst_alpha: GL_ZERO,
                equation_rgb: GL_FUNC_ADD,
                equation_alpha: GL_FUNC_ADD,
                constant: [0.0; 4],
            },
            logic_op: GL_COPY,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn over_operator_copy_equals_the_reference() {
        let over = Blend {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_alpha: GL_SRC_ALPHA,
            dst_alpha: GL_ONE_MINUS_SRC_ALPHA,
            ..ColorState::default().blend
        };
        let special = [-1.0, -0.0, 0.0, 1e-30, 0.5, 1.0 - f32::EPSILON, 1.0, 1.5];
        let steps = (0..=1024).map(|i| i as f32 / 1021.0);
        let values: Vec<f32> = special
            .into_iter()
            .chain([f32::NAN, f32::INFINITY, f32::NEG_INFINITY])
            .chain(steps)
            .collect();
        for (i, &c) in values.iter().enumerate() {
            for &a in values.iter().step_by(7) {
                let src = [c, a, 1.0 - c, a];
                for d in (0..=255u8).step_by(3) {
                    let dst = [d, 255 - d, d / 2, (i % 256) as u8];
                    assert_eq!(
                        over.apply(&src, dst),
                        over.apply_in(&src, dst),
                        "{src:?} {dst:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn over_operator_and_logic_ops() {
        let b = Blend {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_alpha: GL_SRC_ALPHA,
            dst_alpha: GL_ONE_MINUS_SRC_ALPHA,
            equation_rgb: GL_FUNC_ADD,
            equation_alpha: GL_FUNC_ADD,
            constant: [0.0; 4],
        };
        let out = b.apply(&[1.0, 0.0, 0.0, 0.5], [0, 0, 255, 255]);
        assert_eq!(out, [128, 0, 127, 191]);
        // Mesa's figure: white at alpha 0.5 over 26 blends to 141.
        assert_eq!(b.apply(&[1.0, 1.0, 1.0, 0.5], [26, 26, 26, 255])[0], 141);
        // The "over" shortcut gives what the general factors give.
        for s in (0..=255).step_by(5) {
            for d in (0..=255).step_by(7) {
                let src = [
                    s as f32 / 255.0,
                    0.5,
                    1.0 - s as f32 / 255.0,
                    s as f32 / 300.0,
                ];
                let dst = [d as u8, 255 - d as u8, 17, d as u8];
                let s8 = src.map(super::super::to_unorm8);
                let (c, mut out) = ([0u8; 4], [0u8; 4]);
                for i in 0..4 {
                    let a = s8[i].mul(Blend::factor(b.src_rgb, (&s8, &dst, &c), i));
                    let z = dst[i].mul(Blend::factor(b.dst_rgb, (&s8, &dst, &c), i));
                    out[i] = a.add(z);
                }
                assert_eq!(b.apply(&src, dst), out, "src {src:?} dst {dst:?}");
            }
        }
        assert_eq!(logic_op(GL_XOR, 0b1100, 0b1010), 0b0110);
        assert_eq!(logic_op(GL_SET, 0, 0), 255);
        assert!(is_blend_factor(GL_SRC_ALPHA_SATURATE, false));
        assert!(!is_blend_factor(GL_SRC_ALPHA_SATURATE, true));
    }
}
