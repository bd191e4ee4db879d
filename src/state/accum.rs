//! The accumulation buffer: glClearAccum, glAccum and the accumulation part of glClear.
//!
//! Mesa 22.3 keeps the buffer as `MESA_FORMAT_RGBA_SNORM16` (st picks
//! `PIPE_FORMAT_R16G16B16A16_SNORM` whenever the visual asks for accumulation bits, so
//! GL_ACCUM_*_BITS are 16) and runs glAccum on the CPU (`main/accum.c`) with its own
//! arithmetic, reproduced here bit for bit:
//!
//! - clear: `FLOAT_TO_SHORT(c) = (trunc(65535·c) − 1) / 2` (C integer division);
//! - GL_LOAD / GL_ACCUM: `acc (+)= trunc(colour · (value·32767))` with the colour
//!   `byte / 255` and every product in f32; the sum wraps in 16 bits (C's `short +=`);
//! - GL_ADD: `acc += trunc(value·32767)`, wrapping; GL_MULT: `acc = trunc(acc·value)`,
//!   the float-to-short conversion of x86 (`cvttss2si` to 32 bits, low 16 kept);
//! - GL_RETURN: `acc · (value / 32767)` in f32, packed to 8 bits like any float colour,
//!   under the colour mask, bypassing every fragment operation; a colour buffer of
//!   another precision reads and takes its own values (`Precision::unpack`, `pack`).
//!
//! All operations cover the draw buffer's bounds, limited by the scissor box when the
//! scissor test is on. GL_ADD with 0, GL_MULT with 1 and GL_ACCUM with 0 do nothing, as
//! in Mesa.

use super::{bad_enum, invalid_operation, Context, GlResult};
use crate::enums::*;
use crate::fragment::to_unorm8;
use crate::types::GLenum;

/// Mesa's `FLOAT_TO_SHORT`: a clear value in [-1, 1] as the buffer stores it.
fn float_to_short(c: f32) -> i16 {
    (((65535.0f32 * c) as i32 - 1) / 2) as i16
}

/// The buffer's values for a glClearAccum colour.
pub fn clear_value(c: [f32; 4]) -> [i16; 4] {
    c.map(float_to_short)
}

/// C's `(short) f` as x86-64 compiles it: truncation to 32 bits (`cvttss2si`, which gives
/// `i32::MIN` for NaN and out-of-range values), then the low 16 bits.
fn float_to_i16_wrapping(f: f32) -> i16 {
    let i = if f > -2147483904.0 && f < 2147483648.0 {
        f as i32
    } else {
        i32::MIN
    };
    i as i16
}

/// One glAccum operation on an accumulation value and the colour-buffer value below it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Load(f32),
    Accum(f32),
    Add(i16),
    Mult(f32),
}

impl Op {
    /// Applies the operation, `color` the colour buffer's value as Mesa unpacks it
    /// (8-bit values times 1/255).
    #[inline]
    fn apply(self, acc: &mut [i16; 4], color: &[f32; 4]) {
        for k in 0..4 {
            let a = &mut acc[k];
            *a = match self {
                Op::Load(scale) => float_to_i16_wrapping(color[k] * scale),
                Op::Accum(scale) => a.wrapping_add(float_to_i16_wrapping(color[k] * scale)),
                Op::Add(incr) => a.wrapping_add(incr),
                Op::Mult(value) => float_to_i16_wrapping(f32::from(*a) * value),
            };
        }
    }
}

impl Context {
    /// glClearAccum.
    pub fn clear_accum(&mut self, c: [f32; 4]) -> GlResult {
        self.outside_begin_end()?;
        self.state.accum_clear = c.map(|v| v.clamp(-1.0, 1.0));
        Ok(())
    }

    /// glAccum.
    pub fn accum(&mut self, op: GLenum, value: f32) -> GlResult {
        self.outside_begin_end()?;
        if !matches!(op, GL_ACCUM | GL_LOAD | GL_RETURN | GL_MULT | GL_ADD) {
            return bad_enum("accumulation operation", op);
        }
        self.check_pixel_framebuffer("glAccum")?;
        if !self.renderer.layout().accum {
            return Err(invalid_operation("there is no accumulation buffer"));
        }
        let rect = self.draw_state().clip_rect;
        if rect.is_empty() {
            return Ok(());
        }
        let (x0, y0, x1, y1) = (
            rect.x0 as usize,
            rect.y0 as usize,
            rect.x1 as usize,
            rect.y1 as usize,
        );
        let read = self.read_color_buffer();
        let buffers = self.draw_color_buffers();
        let channels = self.written_channels();
        let s = &self.state;
        let fb = self.renderer.framebuffer();
        let width = fb.width;
        let Some(mut accum) = fb.accum.take() else {
            return Ok(());
        };
        let rows = (y0..y1).map(|y| y * width + x0..y * width + x1);
        let op = match op {
            GL_ADD if value != 0.0 => Op::Add((value * 32767.0) as i16),
            GL_MULT if value != 1.0 => Op::Mult(value),
            GL_ACCUM if value != 0.0 => Op::Accum(value * 32767.0),
            GL_LOAD => Op::Load(value * 32767.0),
            GL_RETURN => {
                // No colour buffer to draw to: nothing to do.
                if s.draw_buffers.none() {
                    return Ok(());
                }
                let scale = value / 32767.0;
                let mask = channels;
                let returned = fb.draw_into(buffers, |fb| {
                    let precision = fb.precision;
                    let mut mask = mask;
                    mask[3] &= !fb.keeps_alpha();
                    for row in rows.clone() {
                        let pixels = fb.color[row.clone()].iter_mut();
                        for (i, (pixel, acc)) in row.clone().zip(pixels.zip(&accum[row])) {
                            let value = acc.map(|a| f32::from(a) * scale);
                            if precision.is_wide() {
                                let wide = &mut fb.wide[i];
                                let packed = precision.pack(&value);
                                for k in (0..4).filter(|&k| mask[k]) {
                                    wide[k] = packed[k];
                                }
                                *pixel = precision.to_unorm8(wide);
                                continue;
                            }
                            for k in (0..4).filter(|&k| mask[k]) {
                                pixel[k] = to_unorm8(value[k]);
                            }
                        }
                    }
                });
                fb.accum = Some(accum);
                return Ok(returned?);
            }
            _ => {
                fb.accum = Some(accum);
                return Ok(());
            }
        };
        // GL_LOAD and GL_ACCUM read the read buffer; without one they do nothing.
        if !(matches!(op, Op::Load(_) | Op::Accum(_)) && s.read_buffer == GL_NONE) {
            let (color, precision) = (fb.color_buffer(read), fb.precision);
            let wide = precision.is_wide() && !fb.double_buffered();
            for row in rows {
                for (i, acc) in row.clone().zip(&mut accum[row]) {
                    let value = match wide {
                        true => precision.unpack(&fb.wide[i]),
                        false => color[i].map(|c| f32::from(c) * (1.0 / 255.0)),
                    };
                    op.apply(acc, &value);
                }
            }
        }
        fb.accum = Some(accum);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    #[test]
    fn clear_values_match_mesa() {
        // Measured on Mesa: a clear of 0.0001 returned ×1000 reads 16 (2 in the buffer).
        assert_eq!(float_to_short(0.0001), 2);
        assert_eq!(float_to_short(0.5), 16383);
        assert_eq!(float_to_short(1.0), 32767);
        assert_eq!(float_to_short(-1.0), -32768);
        assert_eq!(float_to_short(-0.2), -6554);
    }

    #[test]
    fn conversions_wrap_like_c_on_x86() {
        assert_eq!(float_to_i16_wrapping(40000.0), -25536);
        assert_eq!(float_to_i16_wrapping(-1.9), -1);
        assert_eq!(float_to_i16_wrapping(f32::NAN), 0);
        assert_eq!(float_to_i16_wrapping(1e20), 0);
    }

    #[test]
    fn accumulate_and_return() {
        let mut c = Context::new(Visual {
            accum_bits: 64,
            ..Visual::default()
        });
        assert!(c.resize(2, 1));
        c.renderer.framebuffer().color = vec![[255, 128, 0, 255], [10, 20, 30, 40]];
        c.accum(GL_LOAD, 0.5).unwrap();
        c.accum(GL_ACCUM, 0.5).unwrap();
        c.accum(GL_RETURN, 1.0).unwrap();
        assert_eq!(c.renderer.framebuffer().color[0], [255, 128, 0, 255]);
        assert_eq!(c.accum(0x1234, 1.0).unwrap_err().code, GL_INVALID_ENUM);
        let mut none = Context::new(Visual::default());
        assert_eq!(
            none.accum(GL_LOAD, 1.0).unwrap_err().code,
            GL_INVALID_OPERATION
        );
    }
}
