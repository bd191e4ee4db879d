//! Pixel transfer operations (GL 1.5 §3.6.3 / §4.3.2): glPixelTransfer's scale, bias,
//! index shift and offset, and the glPixelMap tables, applied to rows of values on their
//! way between client memory (or the framebuffer) and the framebuffer.
//!
//! Two flavours, because Mesa 22.3 has two:
//!
//! - [`PixelTransfer::rgba`] is Mesa's CPU path (`_mesa_apply_rgba_transfer_ops`:
//!   `c·scale + bias` unfused, then the colour maps at `map[lroundeven(clamp(c)·(n−1))]`,
//!   then clamp to [0, 1]), used by glReadPixels and texture image specification;
//! - [`PixelTransfer::draw_rgba`] is what st/llvmpipe's glDrawPixels / glCopyPixels
//!   fragment shader does (`st_nir_lower_drawpixels.c`): `fma(c, scale, bias)`, then,
//!   with GL_MAP_COLOR, red and green looked up in a 256×256 RGBA8 texture with nearest
//!   filtering (texel `min(⌊c·256⌋, 255)`; entry k of a map of n holds `map[k·n / 256]`
//!   rounded to 8 bits — `st_atom_pixeltransfer.c`). Mesa's second lookup, meant for
//!   blue and alpha, names no texture and so samples texture 0, the image being drawn,
//!   at (s, t) = (blue, alpha): blue and alpha become the red and green of that image
//!   texel, and the B→B and A→A maps are never used. Measured on Mesa 22.3 (the
//!   `pixelmap_draw` scene); reproduced. Depth images drawn by glDrawPixels take the
//!   depth scale and bias; stencil images take no transfer at all in Mesa 22.3 (its
//!   texture upload turns it off), though glReadPixels of stencil does.
//!
//! Depth is `clamp(d·scale + bias, 0, 1)`; stencil and colour indices are shifted
//! (left for a positive shift, right otherwise), offset, and looked up in the S→S / I→I
//! map at `index & (n − 1)`, in 8 bits for stencil (`_mesa_apply_stencil_transfer_ops`).
//!
//! Callers skip all of it when [`PixelTransfer::color_is_identity`] /
//! `depth_is_identity` / `index_is_identity` say the state is the default, so the plain
//! paths stay exact and fast. For texture images call `rgba` on each unpacked row of
//! RGBA floats before storing it (and `index_to_rgba(.., true)` for GL_COLOR_INDEX
//! images).

use super::gl;

/// GL_MAX_PIXEL_MAP_TABLE, as in Mesa.
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

pub const PIXEL_MAP_I_TO_I: u32 = 0x0C70;
pub const PIXEL_MAP_S_TO_S: u32 = 0x0C71;
pub const PIXEL_MAP_I_TO_R: u32 = 0x0C72;
pub const PIXEL_MAP_I_TO_A: u32 = 0x0C75;
pub const PIXEL_MAP_R_TO_R: u32 = 0x0C76;
pub const PIXEL_MAP_A_TO_A: u32 = 0x0C79;

/// The glPixelMap tables, in enum order: I→I, S→S, I→R, I→G, I→B, I→A, R→R, G→G, B→B,
/// A→A. Each holds 1 to 256 values (default: one 0).
pub const MAP_COUNT: usize = 10;

/// glPixelTransfer and glPixelMap state (GL_PIXEL_MODE_BIT).
#[derive(Clone, Debug, PartialEq)]
pub struct PixelTransfer {
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    /// RGBA scale and bias.
    pub scale: [f32; 4],
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
    pub maps: [Vec<f32>; MAP_COUNT],
}

impl Default for PixelTransfer {
    fn default() -> Self {
        PixelTransfer {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

/// Why a glPixelMap call is refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapError {
    InvalidEnum,
    InvalidValue(&'static str),
}

/// The slot of a GL_PIXEL_MAP_* enum.
pub fn map_slot(map: u32) -> Option<usize> {
    (PIXEL_MAP_I_TO_I..=PIXEL_MAP_A_TO_A)
        .contains(&map)
        .then(|| (map - PIXEL_MAP_I_TO_I) as usize)
}

/// Whether a map holds indices (I→I, S→S) rather than colours.
pub fn is_index_map(map: u32) -> bool {
    map == PIXEL_MAP_I_TO_I || map == PIXEL_MAP_S_TO_S
}

/// Mesa's `IROUND`: half away from zero.
fn iround(f: f32) -> f32 {
    (if f >= 0.0 { f + 0.5 } else { f - 0.5 }) as i32 as f32
}

/// `lroundevenf`.
fn round_even(f: f32) -> i64 {
    let r = f.round();
    if (f - f.trunc()).abs() == 0.5 {
        (2.0 * (f / 2.0).round()) as i64
    } else {
        r as i64
    }
}

/// A float colour component to 8 bits as gallium's `float_to_ubyte` packs it.
fn float_to_ubyte(f: f32) -> u8 {
    if f.is_nan() || f <= 0.0 {
        0
    } else if f >= 1.0 {
        255
    } else {
        ((f * (255.0 / 256.0) + 32768.0).to_bits() & 0xFF) as u8
    }
}

impl PixelTransfer {
    /// Checks and stores a glPixelMap table (values already converted to floats), in
    /// Mesa's order of checks: size, then power of two for the I→x and S→S maps (Mesa
    /// does not check I→I), then the map name.
    pub fn set_map(&mut self, map: u32, values: &[f32]) -> Result<(), MapError> {
        let size = values.len();
        if !(1..=MAX_PIXEL_MAP_TABLE).contains(&size) {
            return Err(MapError::InvalidValue("map size must be 1..=256"));
        }
        if (PIXEL_MAP_S_TO_S..=PIXEL_MAP_I_TO_A).contains(&map) && !size.is_power_of_two() {
            return Err(MapError::InvalidValue(
                "index map size must be a power of two",
            ));
        }
        let slot = map_slot(map).ok_or(MapError::InvalidEnum)?;
        self.maps[slot] = match map {
            PIXEL_MAP_S_TO_S => values.iter().map(|&v| iround(v)).collect(),
            PIXEL_MAP_I_TO_I => values.to_vec(),
            _ => values.iter().map(|v| v.clamp(0.0, 1.0)).collect(),
        };
        Ok(())
    }

    /// The table of `map`, or None for an unknown map.
    pub fn map(&self, map: u32) -> Option<&[f32]> {
        map_slot(map).map(|s| &self.maps[s][..])
    }

    /// Whether colour transfer does nothing (default scale, bias, no colour maps).
    pub fn color_is_identity(&self) -> bool {
        !self.map_color && self.scale == [1.0; 4] && self.bias == [0.0; 4]
    }

    /// GL_DEPTH_SCALE and GL_DEPTH_BIAS.
    pub fn depth_scale_bias(&self) -> (f32, f32) {
        (self.depth_scale, self.depth_bias)
    }

    pub fn depth_is_identity(&self) -> bool {
        self.depth_scale == 1.0 && self.depth_bias == 0.0
    }

    /// Whether stencil / colour-index transfer does nothing.
    pub fn index_is_identity(&self, stencil: bool) -> bool {
        let map = if stencil {
            self.map_stencil
        } else {
            self.map_color
        };
        self.index_shift == 0 && self.index_offset == 0 && !map
    }

    /// Mesa's CPU colour transfer (glReadPixels, texture images): scale and bias, then
    /// the colour maps. Values are not clamped (the client type's conversion does it).
    pub fn rgba(&self, row: &mut [[f32; 4]]) {
        for k in 0..4 {
            if self.scale[k] != 1.0 || self.bias[k] != 0.0 {
                for c in row.iter_mut() {
                    c[k] = c[k] * self.scale[k] + self.bias[k];
                }
            }
        }
        if self.map_color {
            for k in 0..4 {
                let map = &self.maps[6 + k];
                let scale = (map.len() - 1) as f32;
                for c in row.iter_mut() {
                    let v = c[k].clamp(0.0, 1.0);
                    let i = round_even(v * scale).clamp(0, map.len() as i64 - 1) as usize;
                    c[k] = map[i];
                }
            }
        }
    }

    /// The 256-entry, 8-bit tables st's pixel-map texture holds for R, G, B, A.
    fn texture_maps(&self) -> [[f32; 256]; 4] {
        std::array::from_fn(|k| {
            let map = &self.maps[6 + k];
            std::array::from_fn(|j| f32::from(float_to_ubyte(map[j * map.len() / 256])) / 255.0)
        })
    }

    /// The colour transfer of st's glDrawPixels / glCopyPixels shader (see the module
    /// docs) on a row of `image`, the whole image as RGBA floats, `width` pixels a row
    /// (needed for the blue and alpha lookups when the colour maps are on), as the
    /// shader samples it (see [`unorm8_texel`]); `top_down` when Mesa's texture holds
    /// the image's rows from the top (glCopyPixels). The result goes on to the fragment
    /// operations unclamped.
    pub fn draw_rgba(
        &self,
        row: &mut [[f32; 4]],
        image: &[[f32; 4]],
        width: usize,
        top_down: bool,
    ) {
        if self.scale != [1.0; 4] || self.bias != [0.0; 4] {
            for c in row.iter_mut() {
                *c = std::array::from_fn(|k| c[k].mul_add(self.scale[k], self.bias[k]));
            }
        }
        if self.map_color {
            let tables = self.texture_maps();
            let height = image.len() / width.max(1);
            // Nearest texel of a texture `size` texels wide at normalised coordinate v.
            let texel = |v: f32, size: usize| {
                let v = if v.is_nan() { 0.0 } else { v };
                (v * size as f32).floor().clamp(0.0, size as f32 - 1.0) as usize
            };
            for c in row.iter_mut() {
                let (r, g) = (tables[0][texel(c[0], 256)], tables[1][texel(c[1], 256)]);
                // Mesa's second lookup samples the image itself (see the module docs).
                let (b, a) = match (width, height) {
                    (0, _) | (_, 0) => (0.0, 0.0),
                    _ => {
                        let mut j = texel(c[3], height);
                        if top_down {
                            j = height - 1 - j;
                        }
                        let t = image[j * width + texel(c[2], width)];
                        (t[0], t[1])
                    }
                };
                *c = [r, g, b, a];
            }
        }
    }

    /// Depth scale and bias, clamped to [0, 1].
    pub fn depth(&self, row: &mut [f32]) {
        for d in row.iter_mut() {
            *d = (*d * self.depth_scale + self.depth_bias).clamp(0.0, 1.0);
        }
    }

    fn shift_offset(&self, i: u32) -> u32 {
        let shifted = match self.index_shift {
            s if s > 0 => i.checked_shl(s as u32).unwrap_or(0),
            s if s < 0 => i.checked_shr(s.unsigned_abs()).unwrap_or(0),
            _ => i,
        };
        shifted.wrapping_add(self.index_offset as u32)
    }

    /// Stencil shift, offset and the S→S map, in 8 bits.
    pub fn stencil(&self, row: &mut [u8]) {
        if self.index_shift != 0 || self.index_offset != 0 {
            for s in row.iter_mut() {
                *s = self.shift_offset(u32::from(*s)) as u8;
            }
        }
        if self.map_stencil {
            let map = &self.maps[1];
            let mask = map.len() - 1;
            for s in row.iter_mut() {
                *s = map[usize::from(*s) & mask] as u32 as u8;
            }
        }
    }

    /// Colour indices to RGBA through the I→R, I→G, I→B, I→A maps, after shift and
    /// offset when `shift` (`_mesa_shift_and_offset_ci`, `_mesa_map_ci_to_rgba`; Mesa
    /// 22.3's glDrawPixels skips the shift and offset, measured).
    pub fn index_to_rgba(&self, indices: &[u32], out: &mut [[f32; 4]], shift: bool) {
        for (i, c) in indices.iter().zip(out.iter_mut()) {
            let i = if shift { self.shift_offset(*i) } else { *i } as usize;
            *c = std::array::from_fn(|k| {
                let map = &self.maps[2 + k];
                map[i & (map.len() - 1)]
            });
        }
    }
}

/// An 8-bit texel as llvmpipe's sampler returns it: `u · f32(1/255)`, a product, not
/// the quotient `u / 255` (they differ in the last bit for some u, which scale and
/// bias can carry over a rounding boundary: measured on the `pixelmap_draw` scene).
pub fn unorm8_texel(u: u8) -> f32 {
    f32::from(u) * (1.0 / 255.0)
}

/// Whether glReadPixels' `format` takes the colour transfer (not depth, stencil, index).
pub fn is_color_format(format: u32) -> bool {
    !matches!(
        format,
        gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | gl::COLOR_INDEX
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texels_are_products() {
        assert_eq!(unorm8_texel(255), 1.0);
        assert_ne!(unorm8_texel(49), 49.0 / 255.0);
    }

    #[test]
    fn map_checks_follow_mesa() {
        let mut t = PixelTransfer::default();
        assert_eq!(
            t.set_map(PIXEL_MAP_R_TO_R, &[]),
            Err(MapError::InvalidValue("map size must be 1..=256"))
        );
        assert!(matches!(
            t.set_map(PIXEL_MAP_S_TO_S, &[0.0; 3]),
            Err(MapError::InvalidValue(_))
        ));
        assert!(t.set_map(PIXEL_MAP_I_TO_I, &[0.0; 3]).is_ok());
        assert!(t.set_map(PIXEL_MAP_R_TO_R, &[0.5, 2.0, -1.0]).is_ok());
        assert_eq!(t.map(PIXEL_MAP_R_TO_R), Some(&[0.5, 1.0, 0.0][..]));
        assert_eq!(t.set_map(0x1234, &[0.0]), Err(MapError::InvalidEnum));
        assert!(t.set_map(PIXEL_MAP_S_TO_S, &[1.4, 2.5]).is_ok());
        assert_eq!(t.map(PIXEL_MAP_S_TO_S), Some(&[1.0, 3.0][..]));
    }

    #[test]
    fn colour_maps_and_scale() {
        let mut t = PixelTransfer {
            map_color: true,
            ..Default::default()
        };
        t.set_map(PIXEL_MAP_R_TO_R, &[0.0, 0.25, 0.5, 1.0]).unwrap();
        let mut row = [[0.5, 1.0, 0.0, 0.0]];
        t.rgba(&mut row);
        // 0.5 · 3 = 1.5 rounds to even: entry 2.
        assert_eq!(row[0][0], 0.5);
        assert_eq!(row[0][1], 0.0);
        let image = [[0.25, 0.75, 0.0, 0.0], [1.0, 0.5, 0.0, 0.0]];
        let mut row = [[0.5, 0.0, 0.6, 0.0]];
        t.draw_rgba(&mut row, &image, 2, false);
        // Texel 128 of 256 holds map[128·4/256] = map[2].
        assert_eq!(row[0][0], 128.0 / 255.0);
        // Blue and alpha: red and green of image texel (⌊0.6·2⌋, 0).
        assert_eq!((row[0][2], row[0][3]), (1.0, 0.5));
        let mut s = [3u8, 200];
        let t = PixelTransfer {
            index_shift: 1,
            index_offset: 1,
            ..Default::default()
        };
        t.stencil(&mut s);
        assert_eq!(s, [7, 145]);
        assert!(PixelTransfer::default().color_is_identity());
        assert_eq!(round_even(2.5), 2);
        assert_eq!(round_even(3.5), 4);
    }
}
