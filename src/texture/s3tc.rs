//! S3TC blocks (EXT_texture_compression_s3tc: DXT1, DXT3, DXT5): the compressed
//! images glCompressedTexImage stores and glGetCompressedTexImage returns, decoded to
//! the 8-bit texels the sampler reads, and encoded from texels for glTexImage with an
//! S3TC internal format.
//!
//! Decoding is llvmpipe's (gallivm `lp_bld_format_s3tc.c`, the 4-pixel path Mesa 22.3
//! samples with, measured against it): RGB565 widened by bit replication; the third
//! and fourth colours of the 4-colour mode are `c0 + ⌊85·(c1 − c0)/256⌋` and
//! `c0 + ⌊170·(c1 − c0)/256⌋` (mod 256), the 3-colour mode's middle colour
//! `(c0 + c1 + 1) >> 1` (pavgb) and its fourth transparent black; DXT3 alpha is the
//! nibble replicated; DXT5's interpolated alphas are `a0 + ((a1 − a0)·w >> 8)` in 16
//! bits with `w = (⌊255·64/7⌋ or ⌊255·64/5⌋)·(code − 1) >> 6`. glGetTexImage of a
//! compressed image reads the same texels in Mesa.
//!
//! Encoding picks, per block, the two colours of the least and greatest weighted
//! luminance (4·r² + 16·g² + b², as Mesa's `encodedxtcolorblockfaster`), then each
//! texel's nearest of the four colours; DXT5 alpha spans the block's alpha range with
//! 8 alphas; DXT3 keeps the top nibble. Mesa refines the colours further
//! (`fancybasecolorsearch`), so its blocks can differ.

use crate::enums::*;
use crate::types::GLenum;

/// An S3TC format (the S3_s3tc names map onto these as Mesa maps them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Compression {
    Dxt1Rgb,
    Dxt1Rgba,
    Dxt3,
    Dxt5,
}

/// The weights of Mesa's colour distance (R, G, B).
const WEIGHTS: [i32; 3] = [4, 16, 1];

impl Compression {
    /// The format of a specific compressed internal format (glCompressedTexImage's).
    pub fn from_gl(format: GLenum) -> Option<Self> {
        Some(match format {
            GL_COMPRESSED_RGB_S3TC_DXT1_EXT | GL_RGB_S3TC | GL_RGB4_S3TC => Compression::Dxt1Rgb,
            GL_COMPRESSED_RGBA_S3TC_DXT1_EXT => Compression::Dxt1Rgba,
            GL_COMPRESSED_RGBA_S3TC_DXT3_EXT | GL_RGBA_S3TC | GL_RGBA4_S3TC => Compression::Dxt3,
            GL_COMPRESSED_RGBA_S3TC_DXT5_EXT => Compression::Dxt5,
            _ => return None,
        })
    }

    /// The format's EXT_texture_compression_s3tc name (GL_TEXTURE_INTERNAL_FORMAT).
    pub fn gl(self) -> GLenum {
        match self {
            Compression::Dxt1Rgb => GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
            Compression::Dxt1Rgba => GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
            Compression::Dxt3 => GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
            Compression::Dxt5 => GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
        }
    }

    /// Bytes of one 4×4 block.
    pub fn block_bytes(self) -> usize {
        match self {
            Compression::Dxt1Rgb | Compression::Dxt1Rgba => 8,
            _ => 16,
        }
    }

    /// Bytes of a w×h×d image (None when it overflows).
    pub fn image_size(self, w: usize, h: usize, d: usize) -> Option<usize> {
        w.div_ceil(4)
            .checked_mul(h.div_ceil(4))?
            .checked_mul(d)?
            .checked_mul(self.block_bytes())
    }

    /// The 16 texels of a block, row by row (rows from the image's first).
    pub fn decode_block(self, block: &[u8]) -> [[u8; 4]; 16] {
        let color = if self.block_bytes() == 16 {
            &block[8..16]
        } else {
            &block[..8]
        };
        let c0 = u16::from_le_bytes([color[0], color[1]]);
        let c1 = u16::from_le_bytes([color[2], color[3]]);
        let codes = u32::from_le_bytes([color[4], color[5], color[6], color[7]]);
        let palette = self.palette(c0, c1);
        let mut out = [[0u8; 4]; 16];
        for (n, texel) in out.iter_mut().enumerate() {
            *texel = palette[((codes >> (2 * n)) & 3) as usize];
        }
        match self {
            Compression::Dxt3 => {
                for (n, texel) in out.iter_mut().enumerate() {
                    let nibble = (block[n / 2] >> (4 * (n & 1))) & 0xF;
                    texel[3] = nibble | nibble << 4;
                }
            }
            Compression::Dxt5 => {
                let (a0, a1) = (block[0], block[1]);
                let bits = u64::from_le_bytes([
                    block[2], block[3], block[4], block[5], block[6], block[7], 0, 0,
                ]);
                for (n, texel) in out.iter_mut().enumerate() {
                    texel[3] = dxt5_alpha(a0, a1, ((bits >> (3 * n)) & 7) as u8);
                }
            }
            _ => {}
        }
        out
    }

    /// The four colours of a colour block with endpoints `c0` and `c1`.
    fn palette(self, c0: u16, c1: u16) -> [[u8; 4]; 4] {
        let (a, b) = (widen565(c0), widen565(c1));
        let third = |w: i32| {
            std::array::from_fn::<u8, 3, _>(|k| {
                let (x, y) = (i32::from(a[k]), i32::from(b[k]));
                (x + (w * (y - x)).div_euclid(256)) as u8
            })
        };
        let dxt1 = matches!(self, Compression::Dxt1Rgb | Compression::Dxt1Rgba);
        let rgb_alpha = if self == Compression::Dxt1Rgba {
            0
        } else {
            255
        };
        if !dxt1 || c0 > c1 {
            let (c2, c3) = (third(85), third(170));
            [rgba(a, 255), rgba(b, 255), rgba(c2, 255), rgba(c3, 255)]
        } else {
            let mid = std::array::from_fn(|k| ((u16::from(a[k]) + u16::from(b[k]) + 1) >> 1) as u8);
            [
                rgba(a, 255),
                rgba(b, 255),
                rgba(mid, 255),
                [0, 0, 0, rgb_alpha],
            ]
        }
    }

    /// Encodes the `nx`×`ny` texels at the top left of `texels` (a block's rows) into
    /// `out` (`block_bytes` long).
    pub fn encode_block(self, texels: &[[u8; 4]; 16], nx: usize, ny: usize, out: &mut [u8]) {
        let used = |n: usize| n % 4 < nx && n / 4 < ny;
        let (alpha, color) = out.split_at_mut(out.len() - 8);
        match self {
            Compression::Dxt3 => {
                for (k, byte) in alpha.iter_mut().enumerate() {
                    *byte = (texels[2 * k][3] >> 4) | (texels[2 * k + 1][3] & 0xF0);
                }
            }
            Compression::Dxt5 => encode_dxt5_alpha(texels, &used, alpha),
            _ => {}
        }
        // Texels a DXT1 RGBA block makes transparent do not choose the colours.
        let transparent = |t: &[u8; 4]| self == Compression::Dxt1Rgba && t[3] <= 127;
        let luminance = |t: &[u8; 4]| -> i32 {
            (0..3)
                .map(|k| i32::from(t[k]) * i32::from(t[k]) * WEIGHTS[k])
                .sum()
        };
        let (mut low, mut high) = (texels[0], texels[0]);
        let (mut low_l, mut high_l) = (luminance(&texels[0]), luminance(&texels[0]));
        let mut any_transparent = false;
        for (_, t) in texels.iter().enumerate().filter(|&(n, _)| used(n)) {
            if transparent(t) {
                any_transparent = true;
                continue;
            }
            let l = luminance(t);
            if l > high_l {
                (high, high_l) = (*t, l);
            } else if l < low_l {
                (low, low_l) = (*t, l);
            }
        }
        let pack = |c: &[u8; 4]| -> u16 {
            (u16::from(c[0]) & 0xF8) << 8 | (u16::from(c[1]) & 0xFC) << 3 | u16::from(c[2]) >> 3
        };
        let (mut c0, mut c1) = (pack(&high), pack(&low));
        // The 4-colour mode needs c0 > c1; DXT1 with transparent texels the 3-colour one.
        if any_transparent {
            if c0 > c1 {
                std::mem::swap(&mut c0, &mut c1);
            }
        } else if c0 < c1 {
            std::mem::swap(&mut c0, &mut c1);
        }
        let mut block = [0u8; 8];
        block[..2].copy_from_slice(&c0.to_le_bytes());
        block[2..4].copy_from_slice(&c1.to_le_bytes());
        let palette = self.palette(c0, c1);
        let four = c0 > c1;
        let mut codes = 0u32;
        for (n, t) in texels.iter().enumerate().filter(|&(n, _)| used(n)) {
            let code = if transparent(t) {
                3
            } else {
                let candidates = if four { 4 } else { 3 };
                (0..candidates)
                    .min_by_key(|&i| distance(t, &palette[i]))
                    .unwrap_or(0)
            };
            codes |= (code as u32) << (2 * n);
        }
        block[4..].copy_from_slice(&codes.to_le_bytes());
        color.copy_from_slice(&block);
    }
}

/// A texel's weighted squared distance to a colour.
fn distance(t: &[u8; 4], c: &[u8; 4]) -> i32 {
    (0..3)
        .map(|k| {
            let d = i32::from(t[k]) - i32::from(c[k]);
            d * d * WEIGHTS[k]
        })
        .sum()
}

fn rgba(c: [u8; 3], a: u8) -> [u8; 4] {
    [c[0], c[1], c[2], a]
}

/// RGB565 to 8 bits a channel by bit replication.
fn widen565(c: u16) -> [u8; 3] {
    let r = ((c >> 8) & 0xF8) | ((c >> 13) & 7);
    let g = ((c >> 3) & 0xFC) | ((c >> 9) & 3);
    let b = ((c << 3) & 0xF8) | ((c >> 2) & 7);
    [r as u8, g as u8, b as u8]
}

/// A DXT5 alpha as llvmpipe interpolates it (16-bit arithmetic, see the module docs).
fn dxt5_alpha(a0: u8, a1: u8, code: u8) -> u8 {
    match code {
        0 => a0,
        1 => a1,
        6 if a0 <= a1 => 0,
        7 if a0 <= a1 => 255,
        _ => {
            let step: u16 = if a0 > a1 { 255 * 64 / 7 } else { 255 * 64 / 5 };
            let w = step.wrapping_mul(u16::from(code) - 1) >> 6;
            let delta = u16::from(a1).wrapping_sub(u16::from(a0));
            let interp = delta.wrapping_mul(w) >> 8;
            a0.wrapping_add(interp as u8)
        }
    }
}

/// DXT5 alpha: the block's least and greatest alpha as a0 > a1 (8 alphas), each texel
/// the nearest of them; a flat block is a0 = a1.
fn encode_dxt5_alpha(texels: &[[u8; 4]; 16], used: &dyn Fn(usize) -> bool, out: &mut [u8]) {
    let alphas = || {
        texels
            .iter()
            .enumerate()
            .filter(|&(n, _)| used(n))
            .map(|(_, t)| t[3])
    };
    let hi = alphas().max().unwrap_or(255);
    let lo = alphas().min().unwrap_or(255);
    let mut bits = 0u64;
    for (n, t) in texels.iter().enumerate().filter(|&(n, _)| used(n)) {
        let code = (0..8u8)
            .min_by_key(|&c| (i32::from(dxt5_alpha(hi, lo, c)) - i32::from(t[3])).abs())
            .unwrap_or(0);
        bits |= u64::from(code) << (3 * n);
    }
    out[0] = hi;
    out[1] = lo;
    out[2..8].copy_from_slice(&bits.to_le_bytes()[..6]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decoding_rounds_like_llvmpipe() {
        // c0 = pure red 0xF800, c1 = 0x001F blue, all codes 2 (4-colour mode).
        let block = [0x00, 0xF8, 0x1F, 0x00, 0xAA, 0xAA, 0xAA, 0xAA];
        let t = Compression::Dxt1Rgb.decode_block(&block);
        // 255 + ⌊85·(0 − 255)/256⌋ = 255 − 85 = 170; 0 + ⌊85·255/256⌋ = 84.
        assert_eq!(t[0], [170, 0, 84, 255]);
        // 3-colour mode (c0 ≤ c1): the average rounds up, code 3 is transparent.
        let block = [0x1F, 0x00, 0x00, 0xF8, 0xAA, 0xAA, 0xFF, 0xFF];
        let t = Compression::Dxt1Rgba.decode_block(&block);
        assert_eq!(t[0], [128, 0, 128, 255]);
        assert_eq!(t[15], [0, 0, 0, 0]);
        assert_eq!(dxt5_alpha(255, 0, 2), 219);
        assert_eq!(dxt5_alpha(0, 255, 7), 255);
    }

    #[test]
    fn encoding_round_trips_two_colours() {
        let mut texels = [[200, 40, 16, 255]; 16];
        texels[5] = [8, 252, 0, 255];
        for format in [Compression::Dxt1Rgb, Compression::Dxt3, Compression::Dxt5] {
            let mut out = [0u8; 16];
            format.encode_block(&texels, 4, 4, &mut out[..format.block_bytes()]);
            let back = format.decode_block(&out);
            assert_eq!(back[5], [8, 255, 0, 255], "{format:?}");
            assert_eq!(back[0], [206, 40, 16, 255], "{format:?}");
        }
        assert_eq!(Compression::Dxt1Rgb.image_size(5, 3, 1), Some(16));
    }
}
