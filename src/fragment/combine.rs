//! GL_COMBINE (GL 1.3: ARB_texture_env_combine, with ARB_texture_env_crossbar's
//! other units as sources and ARB/EXT_texture_env_dot3): a unit's colour from up to three
//! arguments, as Mesa's fixed-function fragment program computes it
//! (`ff_fragment_shader.cpp`, `emit_texenv`): in float; ADD, ADD_SIGNED, SUBTRACT and
//! DOT3 saturated unless a scale follows; a scale other than 1 multiplies and saturates
//! all four components. EXT_texture_env_dot3's functions ignore the scales (RGBA) or
//! the RGB scale (RGB).

use crate::enums::*;
use crate::types::GLenum;

/// A combine function (GL_COMBINE_RGB / GL_COMBINE_ALPHA).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    Dot3Rgb,
    Dot3Rgba,
    Dot3RgbExt,
    Dot3RgbaExt,
}

impl Function {
    /// The function `f` names for RGB, or for alpha (which takes no DOT3).
    pub fn from_gl(f: GLenum, alpha: bool) -> Option<Self> {
        Some(match f {
            GL_REPLACE => Function::Replace,
            GL_MODULATE => Function::Modulate,
            GL_ADD => Function::Add,
            GL_ADD_SIGNED => Function::AddSigned,
            GL_INTERPOLATE => Function::Interpolate,
            GL_SUBTRACT => Function::Subtract,
            GL_DOT3_RGB if !alpha => Function::Dot3Rgb,
            GL_DOT3_RGBA if !alpha => Function::Dot3Rgba,
            GL_DOT3_RGB_EXT if !alpha => Function::Dot3RgbExt,
            GL_DOT3_RGBA_EXT if !alpha => Function::Dot3RgbaExt,
            _ => return None,
        })
    }

    /// The GLenum it is named by (for glGetTexEnv).
    pub fn to_gl(self) -> GLenum {
        match self {
            Function::Replace => GL_REPLACE,
            Function::Modulate => GL_MODULATE,
            Function::Add => GL_ADD,
            Function::AddSigned => GL_ADD_SIGNED,
            Function::Interpolate => GL_INTERPOLATE,
            Function::Subtract => GL_SUBTRACT,
            Function::Dot3Rgb => GL_DOT3_RGB,
            Function::Dot3Rgba => GL_DOT3_RGBA,
            Function::Dot3RgbExt => GL_DOT3_RGB_EXT,
            Function::Dot3RgbaExt => GL_DOT3_RGBA_EXT,
        }
    }

    /// Whether its result can leave [0, 1] (Mesa's `need_saturate`).
    fn saturates(self) -> bool {
        !matches!(
            self,
            Function::Replace | Function::Modulate | Function::Interpolate
        )
    }

    fn dot3(self) -> bool {
        matches!(
            self,
            Function::Dot3Rgb | Function::Dot3Rgba | Function::Dot3RgbExt | Function::Dot3RgbaExt
        )
    }

    /// f(a0, a1, a2) of one component.
    #[inline]
    fn of(self, a: [f32; 3]) -> f32 {
        match self {
            Function::Replace => a[0],
            Function::Modulate => a[0] * a[1],
            Function::Add => a[0] + a[1],
            Function::AddSigned => a[0] + a[1] + -0.5,
            Function::Interpolate => a[0] * a[2] + a[1] * (1.0 - a[2]),
            Function::Subtract => a[0] - a[1],
            // Dot products are computed over the arguments whole (`dot3`).
            _ => a[0],
        }
    }
}

/// Where an argument comes from (GL_SOURCEn_RGB / GL_SOURCEn_ALPHA).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The unit's own texel.
    Texture,
    /// Another unit's texel (crossbar; zero when that unit does not texture).
    Unit(usize),
    /// GL_TEXTURE_ENV_COLOR.
    Constant,
    /// The fragment's primary colour.
    Primary,
    /// What the unit before made (the primary colour for the first).
    Previous,
    /// GL_ZERO and GL_ONE (NV_texture_env_combine4's, which Mesa accepts everywhere).
    Zero,
    One,
}

impl Source {
    /// The source `s` names among `units` texture units.
    pub fn from_gl(s: GLenum, units: usize) -> Option<Self> {
        Some(match s {
            GL_TEXTURE => Source::Texture,
            GL_CONSTANT => Source::Constant,
            GL_PRIMARY_COLOR => Source::Primary,
            GL_PREVIOUS => Source::Previous,
            GL_ZERO => Source::Zero,
            GL_ONE => Source::One,
            _ => match s.checked_sub(GL_TEXTURE0) {
                Some(u) if (u as usize) < units => Source::Unit(u as usize),
                _ => return None,
            },
        })
    }

    /// The GLenum it is named by (for glGetTexEnv).
    pub fn to_gl(self) -> GLenum {
        match self {
            Source::Texture => GL_TEXTURE,
            Source::Unit(u) => GL_TEXTURE0 + u as GLenum,
            Source::Constant => GL_CONSTANT,
            Source::Primary => GL_PRIMARY_COLOR,
            Source::Previous => GL_PREVIOUS,
            Source::Zero => GL_ZERO,
            Source::One => GL_ONE,
        }
    }
}

/// How an argument reads its source (GL_OPERANDn_RGB / GL_OPERANDn_ALPHA).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operand {
    Color,
    OneMinusColor,
    Alpha,
    OneMinusAlpha,
}

impl Operand {
    /// The operand `o` names for RGB, or for alpha (which takes alpha operands only).
    pub fn from_gl(o: GLenum, alpha: bool) -> Option<Self> {
        Some(match o {
            GL_SRC_COLOR if !alpha => Operand::Color,
            GL_ONE_MINUS_SRC_COLOR if !alpha => Operand::OneMinusColor,
            GL_SRC_ALPHA => Operand::Alpha,
            GL_ONE_MINUS_SRC_ALPHA => Operand::OneMinusAlpha,
            _ => return None,
        })
    }

    /// The GLenum it is named by (for glGetTexEnv).
    pub fn to_gl(self) -> GLenum {
        match self {
            Operand::Color => GL_SRC_COLOR,
            Operand::OneMinusColor => GL_ONE_MINUS_SRC_COLOR,
            Operand::Alpha => GL_SRC_ALPHA,
            Operand::OneMinusAlpha => GL_ONE_MINUS_SRC_ALPHA,
        }
    }

    #[inline]
    fn read(self, s: [f32; 4]) -> [f32; 4] {
        match self {
            Operand::Color => s,
            Operand::OneMinusColor => s.map(|c| 1.0 - c),
            Operand::Alpha => [s[3]; 4],
            Operand::OneMinusAlpha => [1.0 - s[3]; 4],
        }
    }
}

/// A unit's GL_COMBINE state (glTexEnv keeps it whatever the mode; a draw uses it under
/// GL_COMBINE).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combine {
    pub rgb: Function,
    pub alpha: Function,
    pub rgb_args: [(Source, Operand); 3],
    pub alpha_args: [(Source, Operand); 3],
    /// GL_RGB_SCALE and GL_ALPHA_SCALE: 1, 2 or 4.
    pub scales: [f32; 2],
}

impl Default for Combine {
    /// ARB_texture_env_combine's initial state.
    fn default() -> Self {
        use {Operand::*, Source::*};
        Combine {
            rgb: Function::Modulate,
            alpha: Function::Modulate,
            rgb_args: [(Texture, Color), (Previous, Color), (Constant, Alpha)],
            alpha_args: [(Texture, Alpha), (Previous, Alpha), (Constant, Alpha)],
            scales: [1.0; 2],
        }
    }
}

/// What a unit's arguments read besides the other units' texels.
pub struct Inputs {
    pub texel: [f32; 4],
    pub primary: [f32; 4],
    pub previous: [f32; 4],
    pub constant: [f32; 4],
}

impl Combine {
    /// The unit's colour; `unit_texel(u)` is texture unit u's texel (zero when it does
    /// not texture).
    pub fn apply(&self, inputs: &Inputs, unit_texel: impl Fn(usize) -> [f32; 4]) -> [f32; 4] {
        let source = |s: Source| match s {
            Source::Texture => inputs.texel,
            Source::Unit(u) => unit_texel(u),
            Source::Constant => inputs.constant,
            Source::Primary => inputs.primary,
            Source::Previous => inputs.previous,
            Source::Zero => [0.0; 4],
            Source::One => [1.0; 4],
        };
        let args = |args: &[(Source, Operand); 3]| args.map(|(s, o)| o.read(source(s)));
        let rgb_args = args(&self.rgb_args);
        let (rgb_scale, alpha_scale) = match self.rgb {
            Function::Dot3RgbExt => (1.0, self.scales[1]),
            Function::Dot3RgbaExt => (1.0, 1.0),
            _ => (self.scales[0], self.scales[1]),
        };
        let rgb_saturate = rgb_scale == 1.0 && self.rgb.saturates();
        let saturate = |v: f32, on: bool| if on { v.clamp(0.0, 1.0) } else { v };
        let mut out = [0.0; 4];
        if self.rgb.dot3() {
            let [a0, a1, _] = rgb_args;
            let b = |x: f32| x * 2.0 + -1.0;
            let d = b(a0[0]) * b(a1[0]) + b(a0[1]) * b(a1[1]) + b(a0[2]) * b(a1[2]);
            out[..3].fill(saturate(d, rgb_saturate));
            out[3] = saturate(d, rgb_saturate);
        } else {
            for (k, c) in out.iter_mut().enumerate().take(3) {
                let v = self
                    .rgb
                    .of([rgb_args[0][k], rgb_args[1][k], rgb_args[2][k]]);
                *c = saturate(v, rgb_saturate);
            }
        }
        if !matches!(self.rgb, Function::Dot3Rgba | Function::Dot3RgbaExt) {
            let a = args(&self.alpha_args);
            let alpha_saturate = alpha_scale == 1.0 && self.alpha.saturates();
            out[3] = saturate(self.alpha.of([a[0][3], a[1][3], a[2][3]]), alpha_saturate);
        }
        if rgb_scale != 1.0 || alpha_scale != 1.0 {
            let scales = [rgb_scale, rgb_scale, rgb_scale, alpha_scale];
            for (c, s) in out.iter_mut().zip(scales) {
                *c = (*c * s).clamp(0.0, 1.0);
            }
        }
        out
    }
}
