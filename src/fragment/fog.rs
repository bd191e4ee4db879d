//! Fog (glFog): each fragment's colour is mixed with the fog colour by a factor from its
//! interpolated fog coordinate, the eye-space distance |z_eye| as Mesa's fixed-function
//! programs compute it (NV_fog_distance's default, EYE_PLANE_ABSOLUTE), or the
//! vertices' glFogCoord under GL_FOG_COORD_SRC = GL_FOG_COORD.

use crate::enums::*;
use crate::types::GLenum;

/// glFog state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: [f32; 4],
    pub index: f32,
    /// GL_FOG_COORD_SRC: GL_FRAGMENT_DEPTH (|z_eye|) or GL_FOG_COORD (glFogCoord's).
    pub coord_source: GLenum,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            mode: GL_EXP,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: [0.0; 4],
            index: 0.0,
            coord_source: GL_FRAGMENT_DEPTH,
        }
    }
}

impl Fog {
    /// The fog factor f of fog coordinate `c`, clamped to [0, 1] (1: no fog). Linear
    /// fog as Mesa's fragment program computes it (`_mesa_append_fog_code`): one
    /// multiply-add, c·(−1/(end − start)) + end·(1/(end − start)), fused as llvmpipe
    /// runs it (the product is exact in f64, the sum rounded there and then to f32).
    /// Branch-free: with end = start the factor is NaN, so 1 (Mesa's takes 1 as the
    /// scale there). A branch on end = start once made memcheck report the line fuzz's
    /// fog state as uninitialised (619c351); put back on 2026-12-24, `cargo test
    /// --release --test fuzz memcheck` was clean, so the report came from elsewhere and
    /// is gone.
    #[inline]
    pub fn factor(&self, c: f32) -> f32 {
        let f = match self.mode {
            GL_LINEAR => {
                let scale = -1.0 / (self.end - self.start);
                (f64::from(c) * f64::from(scale) + f64::from(self.end * -scale)) as f32
            }
            GL_EXP => (-self.density * c).exp(),
            _ => {
                let dc = self.density * c;
                (-dc * dc).exp()
            }
        };
        if f.is_nan() {
            1.0
        } else {
            f.clamp(0.0, 1.0)
        }
    }

    /// `color` fogged with coordinate `c` (alpha unchanged).
    #[inline]
    pub fn apply(&self, color: [f32; 4], c: f32) -> [f32; 4] {
        let f = self.factor(c);
        let mix = |i: usize| f * color[i] + (1.0 - f) * self.color[i];
        [mix(0), mix(1), mix(2), color[3]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors() {
        let linear = Fog {
            mode: GL_LINEAR,
            start: 1.0,
            end: 3.0,
            ..Fog::default()
        };
        assert_eq!(linear.factor(2.0), 0.5);
        assert_eq!(linear.factor(5.0), 0.0);
        let exp = Fog::default();
        assert!((exp.factor(1.0) - (-1f32).exp()).abs() < 1e-6);
        let fogged = linear.apply([1.0, 1.0, 1.0, 0.3], 2.0);
        assert_eq!(fogged, [0.5, 0.5, 0.5, 0.3]);
    }
}
