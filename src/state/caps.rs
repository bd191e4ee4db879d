//! The capabilities of glEnable / glDisable / glIsEnabled (GL 1.0–1.5), and their defaults.

use crate::enums::*;
use crate::types::GLenum;

/// Every server-side capability of GL 1.5 (compatibility) that glEnable accepts.
pub const CAPABILITIES: &[GLenum] = &[
    GL_ALPHA_TEST,
    GL_AUTO_NORMAL,
    GL_BLEND,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE1,
    GL_CLIP_PLANE2,
    GL_CLIP_PLANE3,
    GL_CLIP_PLANE4,
    GL_CLIP_PLANE5,
    GL_CLIP_PLANE0 + 6,
    GL_CLIP_PLANE0 + 7,
    GL_COLOR_LOGIC_OP,
    GL_COLOR_MATERIAL,
    GL_COLOR_SUM,
    GL_CULL_FACE,
    GL_DEPTH_TEST,
    GL_DITHER,
    GL_FOG,
    GL_INDEX_LOGIC_OP,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT2,
    GL_LIGHT3,
    GL_LIGHT4,
    GL_LIGHT5,
    GL_LIGHT6,
    GL_LIGHT7,
    GL_LIGHTING,
    GL_LINE_SMOOTH,
    GL_LINE_STIPPLE,
    GL_MAP1_COLOR_4,
    GL_MAP1_INDEX,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_INDEX,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_MULTISAMPLE,
    GL_NORMALIZE,
    GL_POINT_SMOOTH,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT,
    GL_POLYGON_SMOOTH,
    GL_POLYGON_STIPPLE,
    GL_RESCALE_NORMAL,
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE,
    GL_SCISSOR_TEST,
    GL_STENCIL_TEST,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_Q,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
];

/// Capabilities that start enabled.
pub const ENABLED_BY_DEFAULT: &[GLenum] = &[GL_DITHER, GL_MULTISAMPLE];

/// The set of enabled capabilities, one bit per entry of [`CAPABILITIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities(u128);

impl Default for Capabilities {
    fn default() -> Self {
        let mut caps = Capabilities(0);
        for &cap in ENABLED_BY_DEFAULT {
            caps.set(cap, true);
        }
        caps
    }
}

impl Capabilities {
    fn bit(cap: GLenum) -> Option<u128> {
        CAPABILITIES
            .iter()
            .position(|&c| c == cap)
            .map(|i| 1u128 << i)
    }

    pub fn is_capability(cap: GLenum) -> bool {
        Self::bit(cap).is_some()
    }

    /// Sets `cap`; returns false when it is not a capability.
    pub fn set(&mut self, cap: GLenum, on: bool) -> bool {
        match Self::bit(cap) {
            Some(bit) if on => self.0 |= bit,
            Some(bit) => self.0 &= !bit,
            None => return false,
        }
        true
    }

    pub fn get(&self, cap: GLenum) -> Option<bool> {
        Self::bit(cap).map(|bit| self.0 & bit != 0)
    }

    /// The set as bits (for comparing sets).
    pub fn bits(&self) -> u128 {
        self.0
    }

    /// Whether `cap` (a known capability) is on.
    pub fn on(&self, cap: GLenum) -> bool {
        self.get(cap).unwrap_or(false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_toggles() {
        assert!(CAPABILITIES.len() <= 128);
        let mut caps = Capabilities::default();
        assert!(caps.on(GL_DITHER) && !caps.on(GL_DEPTH_TEST));
        assert!(caps.set(GL_DEPTH_TEST, true) && caps.on(GL_DEPTH_TEST));
        assert!(!caps.set(GL_TRIANGLES, true));
        assert_eq!(caps.get(GL_TRIANGLES), None);
    }
}
