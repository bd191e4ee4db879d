//! The precision of a window colour buffer: what an OSMesa caller's buffer type makes
//! Mesa's colour buffer (`osmesa_choose_format`): 8 bits a channel for GL_UNSIGNED_BYTE,
//! B5G6R5 for GL_UNSIGNED_SHORT_5_6_5, R16G16B16A16_UNORM for GL_UNSIGNED_SHORT,
//! R32G32B32A32_FLOAT for GL_FLOAT. llvmpipe renders at that precision, so a buffer of
//! more or fewer than 8 bits keeps its values in a plane of its own
//! ([`super::Framebuffer::wide`]), beside the 8-bit plane every other reader uses.
//!
//! A wide value is what the buffer stores, as f32: the float itself, or the unorm code
//! (0..=65535; 0..=31, 0..=63, 0..=31 for 5-6-5, whose alpha is 1).

/// [`to_unorm`] to 8 bits (`fragment::to_unorm8`, which this layer cannot name).
#[inline]
fn to_unorm8(c: f32) -> u8 {
    to_unorm(c, 8) as u8
}

/// How a colour buffer stores a channel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Precision {
    /// 8-bit unorm (every buffer but OSMesa's wider and 5-6-5 ones): no wide plane.
    #[default]
    Unorm8,
    /// 5-bit red, 6-bit green, 5-bit blue, no alpha.
    Rgb565,
    /// 16-bit unorm.
    Unorm16,
    /// 32-bit float, unclamped (Mesa's GL_CLAMP_FRAGMENT_COLOR is GL_FIXED_ONLY).
    Float,
}

/// Converts `c` in [0, 1] to a `bits`-bit unorm code as llvmpipe does
/// (`lp_build_clamped_float_to_unsigned_norm`): c·(2ⁿ−1)/2ⁿ added to 2^(23−n) in f32,
/// the addition rounding it to nearest-even, the low n mantissa bits the code.
#[inline]
pub fn to_unorm(c: f32, bits: u32) -> u32 {
    let max = (1u32 << bits) - 1;
    if c.is_nan() || c <= 0.0 {
        0
    } else if c >= 1.0 {
        max
    } else {
        let scale = max as f32 / (1u32 << bits) as f32;
        let bias = (1u32 << (23 - bits)) as f32;
        (c * scale + bias).to_bits() & max
    }
}

impl Precision {
    /// GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS, GL_ALPHA_BITS.
    pub fn bits(self) -> [u32; 4] {
        match self {
            Precision::Unorm8 => [8; 4],
            Precision::Rgb565 => [5, 6, 5, 0],
            Precision::Unorm16 => [16; 4],
            Precision::Float => [32; 4],
        }
    }

    /// Whether the buffer keeps a wide plane.
    #[inline]
    pub fn is_wide(self) -> bool {
        self != Precision::Unorm8
    }

    /// The unorm code bits of each channel (none for floats).
    fn unorm_bits(self) -> Option<[u32; 4]> {
        match self {
            Precision::Rgb565 => Some([5, 6, 5, 1]),
            Precision::Unorm16 => Some([16; 4]),
            Precision::Unorm8 => Some([8; 4]),
            Precision::Float => None,
        }
    }

    /// A fragment colour as the buffer stores it: 16-bit codes by llvmpipe's
    /// conversion ([`to_unorm`]); 5-6-5 codes as llvmpipe makes them, the colour in 8
    /// bits, its low bits dropped (`scale_bits`; measured: 339 of 339 values).
    #[inline]
    pub fn store(self, c: &[f32; 4]) -> [f32; 4] {
        match self {
            Precision::Float => *c,
            Precision::Rgb565 => {
                let code = |c: f32, bits: u32| f32::from(to_unorm8(c) >> (8 - bits));
                [code(c[0], 5), code(c[1], 6), code(c[2], 5), 1.0]
            }
            _ => c.map(|c| to_unorm(c, 16) as f32),
        }
    }

    /// A stored value as a colour, as Mesa unpacks it: unorm codes times the
    /// reciprocal of their maximum, floats as they are.
    #[inline]
    pub fn unpack(self, v: &[f32; 4]) -> [f32; 4] {
        match self.unorm_bits() {
            None => *v,
            Some(bits) => std::array::from_fn(|i| v[i] * (1.0 / ((1u32 << bits[i]) - 1) as f32)),
        }
    }

    /// A stored value as glReadPixels reads it: [`Self::unpack`], floats clamped to
    /// [0, 1] (Mesa's GL_CLAMP_READ_COLOR).
    #[inline]
    pub fn to_float(self, v: &[f32; 4]) -> [f32; 4] {
        match self {
            Precision::Float => v.map(|c| c.clamp(0.0, 1.0)),
            _ => self.unpack(v),
        }
    }

    /// A colour as the buffer's format packs it, for glClear (gallium's pack) and
    /// glAccum's GL_RETURN (Mesa's `_mesa_pack_float_rgba_row`): unorm codes
    /// `c·(2ⁿ−1) + 0.5` truncated, in f32, `c` clamped to [0, 1] and NaN as 0, alpha 1
    /// for 5-6-5 (measured: 0.3 clears a 16-bit buffer to 19661, where llvmpipe's
    /// fragment conversion gives 19660); floats as they are.
    pub fn pack(self, c: &[f32; 4]) -> [f32; 4] {
        match self.unorm_bits() {
            None => *c,
            Some(bits) => std::array::from_fn(|i| match (self, i) {
                (Precision::Rgb565, 3) => 1.0,
                _ => {
                    let max = ((1u32 << bits[i]) - 1) as f32;
                    let v = if c[i].is_nan() {
                        0.0
                    } else {
                        c[i].clamp(0.0, 1.0)
                    };
                    (v * max + 0.5).trunc()
                }
            }),
        }
    }

    /// A stored value in 8 bits a channel: what the 8-bit plane holds beside it. 5-6-5
    /// codes widen by replicating their high bits (llvmpipe's `scale_bits`).
    #[inline]
    pub fn to_unorm8(self, v: &[f32; 4]) -> [u8; 4] {
        match self {
            Precision::Rgb565 => {
                let widen = |c: f32, bits: u32| {
                    let c = c as u32;
                    ((c << (8 - bits)) | (c >> (2 * bits - 8))) as u8
                };
                [widen(v[0], 5), widen(v[1], 6), widen(v[2], 5), 255]
            }
            _ => self.to_float(v).map(to_unorm8),
        }
    }

    /// Writes a stored value into a caller's buffer of this precision: `channels`
    /// (3 or 4) native-endian u16 or f32 values in R, G, B, A order, or one packed
    /// 5-6-5 u16.
    #[inline]
    pub fn encode(self, v: &[f32; 4], channels: usize, out: &mut [u8]) {
        match self {
            Precision::Float => {
                for (o, c) in out.chunks_exact_mut(4).zip(&v[..channels]) {
                    o.copy_from_slice(&c.to_ne_bytes());
                }
            }
            Precision::Rgb565 => {
                let packed = ((v[0] as u16) << 11) | ((v[1] as u16) << 5) | v[2] as u16;
                out.copy_from_slice(&packed.to_ne_bytes());
            }
            _ => {
                for (o, &c) in out.chunks_exact_mut(2).zip(&v[..channels]) {
                    o.copy_from_slice(&(c as u16).to_ne_bytes());
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm_codes_follow_llvmpipe() {
        for c in [0.0, 0.3, 0.5, 0.7, 1.0, 0.123, 2.0, -1.0, f32::NAN] {
            assert_eq!(to_unorm8(c), crate::fragment::to_unorm8(c), "{c}");
        }
        // Measured on Mesa: glClearColor 0.3, 0.6, 0.1, 0.7 stores these.
        let clear = [0.3, 0.6, 0.1, 0.7];
        assert_eq!(
            Precision::Unorm16.pack(&clear),
            [19661.0, 39321.0, 6554.0, 45875.0]
        );
        assert_eq!(Precision::Unorm16.store(&clear)[0], 19660.0);
        assert_eq!(Precision::Rgb565.pack(&clear), [9.0, 38.0, 3.0, 1.0]);
        // A fragment's 5-6-5 code drops the low bits of its 8-bit value (54 >> 3).
        assert_eq!(Precision::Rgb565.store(&[0.0, 0.0, 0.2119, 1.0])[2], 6.0);
        let out_of_range = [1.5, -0.25, 0.5, 2.0];
        assert_eq!(Precision::Float.pack(&out_of_range), out_of_range);
        assert_eq!(Precision::Float.store(&out_of_range), out_of_range);
    }

    #[test]
    fn wide_values_read_back() {
        assert_eq!(
            Precision::Float.to_float(&[1.5, -0.25, 0.5, 2.0]),
            [1.0, 0.0, 0.5, 1.0]
        );
        assert_eq!(
            Precision::Rgb565.to_unorm8(&[31.0, 0.0, 16.0, 1.0]),
            [255, 0, 132, 255]
        );
        let mut out = [0u8; 2];
        Precision::Rgb565.encode(&[31.0, 0.0, 31.0, 1.0], 1, &mut out);
        assert_eq!(u16::from_ne_bytes(out), 0xF81F);
        let mut out = [0u8; 6];
        Precision::Unorm16.encode(&[65535.0, 1.0, 0.0, 9.0], 3, &mut out);
        assert_eq!(out, [255, 255, 1, 0, 0, 0]);
    }
}
