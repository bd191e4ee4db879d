//! Blending (glBlendFunc, glBlendFuncSeparate, glBlendEquation, glBlendColor), the alpha
//! test (glAlphaFunc) and logic ops (glLogicOp): the colour half of the per-fragment
//! operations. Blending runs in float on the stored 8-bit colour; the result converts
//! with the same rounding as any fragment colour.

#[cfg(test)]
use super::to_unorm8;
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

impl Blend {
    fn factor(&self, factor: GLenum, src: &[f32; 4], dst: &[f32; 4], channel: usize) -> f32 {
        let c = &self.constant;
        match factor {
            GL_ZERO => 0.0,
            GL_ONE => 1.0,
            GL_SRC_COLOR => src[channel],
            GL_ONE_MINUS_SRC_COLOR => 1.0 - src[channel],
            GL_DST_COLOR => dst[channel],
            GL_ONE_MINUS_DST_COLOR => 1.0 - dst[channel],
            GL_SRC_ALPHA => src[3],
            GL_ONE_MINUS_SRC_ALPHA => 1.0 - src[3],
            GL_DST_ALPHA => dst[3],
            GL_ONE_MINUS_DST_ALPHA => 1.0 - dst[3],
            GL_CONSTANT_COLOR => c[channel],
            GL_ONE_MINUS_CONSTANT_COLOR => 1.0 - c[channel],
            GL_CONSTANT_ALPHA => c[3],
            GL_ONE_MINUS_CONSTANT_ALPHA => 1.0 - c[3],
            // GL_SRC_ALPHA_SATURATE: min(As, 1 - Ad) for RGB, 1 for alpha.
            _ if channel == 3 => 1.0,
            _ => src[3].min(1.0 - dst[3]),
        }
    }

    /// The blended colour of source `src` (a fragment, [0,1]) over stored `dst`.
    pub fn apply(&self, src: &[f32; 4], dst: [u8; 4]) -> [f32; 4] {
        let d = dst.map(|v| v as f32 / 255.0);
        std::array::from_fn(|i| {
            let (sf, df, eq) = if i == 3 {
                (self.src_alpha, self.dst_alpha, self.equation_alpha)
            } else {
                (self.src_rgb, self.dst_rgb, self.equation_rgb)
            };
            let (s, t) = (
                src[i] * self.factor(sf, src, &d, i),
                d[i] * self.factor(df, src, &d, i),
            );
            let v = match eq {
                GL_FUNC_SUBTRACT => s - t,
                GL_FUNC_REVERSE_SUBTRACT => t - s,
                GL_MIN => src[i].min(d[i]),
                GL_MAX => src[i].max(d[i]),
                _ => s + t,
            };
            v.clamp(0.0, 1.0)
        })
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
        assert_eq!(out.map(to_unorm8), [128, 0, 128, 191]);
        assert_eq!(logic_op(GL_XOR, 0b1100, 0b1010), 0b0110);
        assert_eq!(logic_op(GL_SET, 0, 0), 255);
        assert!(is_blend_factor(GL_SRC_ALPHA_SATURATE, false));
        assert!(!is_blend_factor(GL_SRC_ALPHA_SATURATE, true));
    }
}
