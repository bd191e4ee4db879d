//! The capabilities of glEnable / glDisable / glIsEnabled (GL 1.0–1.5), and their defaults.
//! The texture enables and texture-coordinate generation enables are each texture
//! unit's own (GL 1.5 §2.7): glEnable sets them in the active unit.

use super::texture::UNITS;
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
    // ARB_point_sprite.
    GL_POINT_SPRITE,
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
    // ARB_texture_rectangle.
    GL_TEXTURE_RECTANGLE,
];

/// The capabilities each texture unit has of its own, one bit each in
/// [`Capabilities::units`].
pub const UNIT_CAPABILITIES: [GLenum; 9] = [
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_RECTANGLE,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
];

/// Capabilities that start enabled.
pub const ENABLED_BY_DEFAULT: &[GLenum] = &[GL_DITHER, GL_MULTISAMPLE];

/// The set of enabled capabilities: one bit per entry of [`CAPABILITIES`] that is not a
/// unit's, and each texture unit's [`UNIT_CAPABILITIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    bits: u128,
    units: [u16; UNITS],
}

impl Default for Capabilities {
    fn default() -> Self {
        let mut caps = Capabilities {
            bits: 0,
            units: [0; UNITS],
        };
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
            .filter(|_| Self::unit_bit(cap).is_none())
            .map(|i| 1u128 << i)
    }

    fn unit_bit(cap: GLenum) -> Option<u16> {
        UNIT_CAPABILITIES
            .iter()
            .position(|&c| c == cap)
            .map(|i| 1u16 << i)
    }

    pub fn is_capability(cap: GLenum) -> bool {
        CAPABILITIES.contains(&cap)
    }

    /// Sets `cap`, in texture unit `unit` when it is a unit's; returns false when it is
    /// not a capability.
    pub fn set_in(&mut self, unit: usize, cap: GLenum, on: bool) -> bool {
        if let Some(bit) = Self::unit_bit(cap) {
            let bits = &mut self.units[unit];
            *bits = if on { *bits | bit } else { *bits & !bit };
            return true;
        }
        match Self::bit(cap) {
            Some(bit) if on => self.bits |= bit,
            Some(bit) => self.bits &= !bit,
            None => return false,
        }
        true
    }

    /// Whether `cap` is on (in texture unit `unit` when it is a unit's); None when it is
    /// not a capability.
    pub fn get_in(&self, unit: usize, cap: GLenum) -> Option<bool> {
        if let Some(bit) = Self::unit_bit(cap) {
            return Some(self.units[unit] & bit != 0);
        }
        Self::bit(cap).map(|bit| self.bits & bit != 0)
    }

    /// [`Self::set_in`] texture unit 0.
    pub fn set(&mut self, cap: GLenum, on: bool) -> bool {
        self.set_in(0, cap, on)
    }

    /// [`Self::get_in`] texture unit 0.
    pub fn get(&self, cap: GLenum) -> Option<bool> {
        self.get_in(0, cap)
    }

    /// The set as bits (for comparing sets): the shared ones, and each unit's.
    pub fn bits(&self) -> (u128, [u16; UNITS]) {
        (self.bits, self.units)
    }

    /// Whether `cap` (a known capability that is not a unit's) is on.
    pub fn on(&self, cap: GLenum) -> bool {
        self.get(cap).unwrap_or(false)
    }

    /// Whether `cap` (a known capability) is on in texture unit `unit`.
    pub fn on_in(&self, unit: usize, cap: GLenum) -> bool {
        self.get_in(unit, cap).unwrap_or(false)
    }

    /// Whether texture unit `unit` has any of its texture targets enabled.
    pub fn unit_textures(&self, unit: usize) -> bool {
        // The targets are the first five of UNIT_CAPABILITIES.
        const TARGETS: u16 = 0b1_1111;
        self.units[unit] & TARGETS != 0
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
