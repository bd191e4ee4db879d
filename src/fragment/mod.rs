//! Per-fragment operations in GL order (scissor is applied by the rasterizer's clip
//! rectangle): depth test, then the masked colour and depth writes. The state they need
//! is snapshot once per draw into [`FragmentOps`] so the per-pixel path does no lookups.

use crate::enums::*;
use crate::framebuffer::Framebuffer;
use crate::raster::Fragment;
use crate::types::GLenum;

/// A depth comparison, as glDepthFunc names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareFunc {
    Never,
    Less,
    Equal,
    LessOrEqual,
    Greater,
    NotEqual,
    GreaterOrEqual,
    Always,
}

impl CompareFunc {
    pub fn from_gl(func: GLenum) -> Option<Self> {
        Some(match func {
            GL_NEVER => CompareFunc::Never,
            GL_LESS => CompareFunc::Less,
            GL_EQUAL => CompareFunc::Equal,
            GL_LEQUAL => CompareFunc::LessOrEqual,
            GL_GREATER => CompareFunc::Greater,
            GL_NOTEQUAL => CompareFunc::NotEqual,
            GL_GEQUAL => CompareFunc::GreaterOrEqual,
            GL_ALWAYS => CompareFunc::Always,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> GLenum {
        match self {
            CompareFunc::Never => GL_NEVER,
            CompareFunc::Less => GL_LESS,
            CompareFunc::Equal => GL_EQUAL,
            CompareFunc::LessOrEqual => GL_LEQUAL,
            CompareFunc::Greater => GL_GREATER,
            CompareFunc::NotEqual => GL_NOTEQUAL,
            CompareFunc::GreaterOrEqual => GL_GEQUAL,
            CompareFunc::Always => GL_ALWAYS,
        }
    }

    /// Whether `incoming` passes against `stored`.
    #[inline]
    pub fn passes<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::LessOrEqual => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::NotEqual => incoming != stored,
            CompareFunc::GreaterOrEqual => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

/// Converts a colour component in [0,1] to 8 bits, rounding to nearest.
#[inline]
pub fn to_unorm8(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// The fragment state of one draw.
#[derive(Clone, Copy, Debug)]
pub struct FragmentOps {
    /// The depth comparison when GL_DEPTH_TEST is on and a depth buffer exists.
    pub depth_test: Option<CompareFunc>,
    pub depth_write: bool,
    pub color_mask: [bool; 4],
}

impl FragmentOps {
    /// Applies the operations to one fragment, writing what passes into `fb`. The
    /// fragment lies inside the framebuffer (the rasterizer clips to it).
    #[inline]
    pub fn process(&self, fb: &mut Framebuffer, f: &Fragment) {
        let index = fb.index(f.x as usize, f.y as usize);
        if let (Some(func), Some(depth)) = (self.depth_test, fb.depth.as_mut()) {
            let z = depth.quantize(f.z);
            if !func.passes(z, depth.values[index]) {
                return;
            }
            if self.depth_write {
                depth.values[index] = z;
            }
        }
        let pixel = &mut fb.color[index];
        for c in 0..4 {
            if self.color_mask[c] {
                pixel[c] = to_unorm8(f.color[c]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm8_rounds_to_nearest() {
        assert_eq!(to_unorm8(0.0), 0);
        assert_eq!(to_unorm8(1.0), 255);
        assert_eq!(to_unorm8(0.5), 128);
        assert_eq!(to_unorm8(2.0), 255);
        assert_eq!(to_unorm8(f32::NAN), 0);
    }

    #[test]
    fn depth_test_and_masks() {
        let mut fb = Framebuffer::new(2, 1, 24, 0).unwrap();
        fb.depth.as_mut().unwrap().values[0] = 1000;
        let ops = FragmentOps {
            depth_test: Some(CompareFunc::Less),
            depth_write: true,
            color_mask: [true, false, true, true],
        };
        let far = Fragment {
            x: 0,
            y: 0,
            z: 0.5,
            color: [1.0; 4],
        };
        ops.process(&mut fb, &far);
        assert_eq!(fb.color[0], [0, 0, 0, 0], "z=0.5 is behind 1000/2^24");
        let near = Fragment { z: 0.0, ..far };
        ops.process(&mut fb, &near);
        assert_eq!(fb.color[0], [255, 0, 255, 255]);
        assert_eq!(fb.depth.as_ref().unwrap().values[0], 0);
    }
}
