//! Blending (glBlendFunc, glBlendFuncSeparate, glBlendEquation, glBlendColor), the alpha
//! test (glAlphaFunc) and logic ops (glLogicOp): the colour half of the per-fragment
//! operations. Blending runs in float on the stored 8-bit colour; the result converts
//! with the same rounding as any fragment colour.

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

/// a·b/255 rounded to nearest, exactly, in integers: llvmpipe's unorm8 multiply.
#[inline(always)]
fn mul8(a: u8, b: u8) -> u8 {
    let t = a as u32 * b as u32 + 128;
    ((t + (t >> 8)) >> 8) as u8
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

    /// One blend factor in 8 bits for `channel` (3 = alpha), `c` the constant colour in
    /// 8 bits.
    #[inline(always)]
    fn factor(factor: GLenum, src: &[u8; 4], dst: &[u8; 4], c: &[u8; 4], channel: usize) -> u8 {
        match factor {
            GL_ZERO => 0,
            GL_ONE => 255,
            GL_SRC_COLOR => src[channel],
            GL_ONE_MINUS_SRC_COLOR => 255 - src[channel],
            GL_DST_COLOR => dst[channel],
            GL_ONE_MINUS_DST_COLOR => 255 - dst[channel],
            GL_SRC_ALPHA => src[3],
            GL_ONE_MINUS_SRC_ALPHA => 255 - src[3],
            GL_DST_ALPHA => dst[3],
            GL_ONE_MINUS_DST_ALPHA => 255 - dst[3],
            GL_CONSTANT_COLOR => c[channel],
            GL_ONE_MINUS_CONSTANT_COLOR => 255 - c[channel],
            GL_CONSTANT_ALPHA => c[3],
            GL_ONE_MINUS_CONSTANT_ALPHA => 255 - c[3],
            // GL_SRC_ALPHA_SATURATE: min(As, 1 - Ad) for RGB, 1 for alpha.
            _ if channel == 3 => 255,
            _ => src[3].min(255 - dst[3]),
        }
    }

    /// The blended colour of source `src` (a fragment, [0,1]) over stored `dst`. Like
    /// llvmpipe for 8-bit colour buffers, the source converts to 8 bits first and the
    /// blend runs in 8-bit fixed point (a·b/255 rounded, sums saturating). Measured:
    /// white at alpha 0.5 over 26 gives 141, where float blending gives 140.
    pub fn apply(&self, src: &[f32; 4], dst: [u8; 4]) -> [u8; 4] {
        let s = [
            super::to_unorm8(src[0]),
            super::to_unorm8(src[1]),
            super::to_unorm8(src[2]),
            super::to_unorm8(src[3]),
        ];
        if self.src_rgb == GL_SRC_ALPHA
            && self.dst_rgb == GL_ONE_MINUS_SRC_ALPHA
            && self.src_alpha == GL_SRC_ALPHA
            && self.dst_alpha == GL_ONE_MINUS_SRC_ALPHA
            && self.equation_rgb == GL_FUNC_ADD
            && self.equation_alpha == GL_FUNC_ADD
        {
            // The "over" operator most programs blend with, without the factors' match.
            let (a, keep) = (s[3], 255 - s[3]);
            return std::array::from_fn(|i| mul8(s[i], a).saturating_add(mul8(dst[i], keep)));
        }
        // The constant colour converts once per fragment, and only when a factor reads
        // it (converting it in every factor was a fifth of a blended textured fill).
        let constant = |f: GLenum| (GL_CONSTANT_COLOR..=GL_ONE_MINUS_CONSTANT_ALPHA).contains(&f);
        let c = if constant(self.src_rgb)
            || constant(self.dst_rgb)
            || constant(self.src_alpha)
            || constant(self.dst_alpha)
        {
            self.constant.map(super::to_unorm8)
        } else {
            [0; 4]
        };
        // A plain loop the compiler unrolls (`array::from_fn`'s closure stayed a call
        // per channel: callgrind counted 380 instructions a fragment here).
        let mut out = [0u8; 4];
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
                    let a = mul8(s[i], Self::factor(sf, &s, &dst, &c, i));
                    let b = mul8(dst[i], Self::factor(df, &s, &dst, &c, i));
                    match eq {
                        GL_FUNC_SUBTRACT => a.saturating_sub(b),
                        GL_FUNC_REVERSE_SUBTRACT => b.saturating_sub(a),
                        _ => a.saturating_add(b),
                    }
                }
            };
        }
        out
    }
}

/// glLogicOp applied to one 8-bit component.
pub fn logic_op(op: GLenum, s: u8, d: u8) -> u8 {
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
        _ => 0xFF, // GL_SET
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
                let mut out = [0u8; 4];
                for i in 0..4 {
                    let (sf, df) = (b.src_rgb, b.dst_rgb);
                    let s8 = src.map(super::super::to_unorm8);
                    let c = [0; 4];
                    let a = mul8(s8[i], Blend::factor(sf, &s8, &dst, &c, i));
                    let z = mul8(dst[i], Blend::factor(df, &s8, &dst, &c, i));
                    out[i] = a.saturating_add(z);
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
