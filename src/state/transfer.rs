//! glPixelTransfer, glPixelMap, glGetPixelMap and glLineStipple: the commands, their
//! errors, and their glGet values. The arithmetic lives in `pixels::transfer` (pixel
//! transfer) and `primitive::stipple` (line stipple).

use super::query::{Kind, StateValue};
use super::{bad_enum, invalid_enum, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::pixels::transfer::{self, MapError, MAX_PIXEL_MAP_TABLE};
use crate::types::GLenum;

impl Context {
    /// glPixelTransferf (glPixelTransferi converts its integer to float first).
    pub fn pixel_transfer(&mut self, pname: GLenum, value: f32) -> GlResult {
        self.outside_begin_end()?;
        let t = &mut self.state.pixel_transfer;
        match pname {
            GL_MAP_COLOR => t.map_color = value != 0.0,
            GL_MAP_STENCIL => t.map_stencil = value != 0.0,
            GL_INDEX_SHIFT => t.index_shift = value as i32,
            GL_INDEX_OFFSET => t.index_offset = value as i32,
            GL_RED_SCALE => t.scale[0] = value,
            GL_GREEN_SCALE => t.scale[1] = value,
            GL_BLUE_SCALE => t.scale[2] = value,
            GL_ALPHA_SCALE => t.scale[3] = value,
            GL_RED_BIAS => t.bias[0] = value,
            GL_GREEN_BIAS => t.bias[1] = value,
            GL_BLUE_BIAS => t.bias[2] = value,
            GL_ALPHA_BIAS => t.bias[3] = value,
            GL_DEPTH_SCALE => t.depth_scale = value,
            GL_DEPTH_BIAS => t.depth_bias = value,
            _ => return bad_enum("pixel transfer parameter", pname),
        }
        Ok(())
    }

    /// glPixelMap*v with the table already converted to floats (colour maps: [0, 1];
    /// index maps: the index values).
    pub fn pixel_map(&mut self, map: GLenum, values: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        self.state
            .pixel_transfer
            .set_map(map, values)
            .map_err(|e| match e {
                MapError::InvalidEnum => invalid_enum(format!("pixel map 0x{map:04X}")),
                MapError::InvalidValue(why) => invalid_value(why),
            })
    }

    /// glGetPixelMap*v: the table of `map`.
    pub fn get_pixel_map(&self, map: GLenum) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        match self.state.pixel_transfer.map(map) {
            Some(values) => Ok(values.to_vec()),
            None => bad_enum("pixel map", map),
        }
    }

    /// glLineStipple: the factor is clamped to [1, 256].
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) -> GlResult {
        self.outside_begin_end()?;
        self.state.line_stipple = (factor.clamp(1, 256), pattern);
        Ok(())
    }

    /// The glGet values of pixel transfer, pixel maps and line stipple; None for other
    /// pnames.
    pub fn query_transfer(&self, pname: GLenum) -> Option<StateValue> {
        let t = &self.state.pixel_transfer;
        let value = |kind: Kind, v: f64| StateValue {
            kind,
            values: vec![v],
        };
        let float = |v: f32| value(Kind::Float, v.into());
        Some(match pname {
            GL_MAP_COLOR => value(Kind::Boolean, f64::from(u8::from(t.map_color))),
            GL_MAP_STENCIL => value(Kind::Boolean, f64::from(u8::from(t.map_stencil))),
            GL_INDEX_SHIFT => value(Kind::Integer, t.index_shift.into()),
            GL_INDEX_OFFSET => value(Kind::Integer, t.index_offset.into()),
            GL_RED_SCALE => float(t.scale[0]),
            GL_GREEN_SCALE => float(t.scale[1]),
            GL_BLUE_SCALE => float(t.scale[2]),
            GL_ALPHA_SCALE => float(t.scale[3]),
            GL_RED_BIAS => float(t.bias[0]),
            GL_GREEN_BIAS => float(t.bias[1]),
            GL_BLUE_BIAS => float(t.bias[2]),
            GL_ALPHA_BIAS => float(t.bias[3]),
            GL_DEPTH_SCALE => float(t.depth_scale),
            GL_DEPTH_BIAS => float(t.depth_bias),
            GL_MAX_PIXEL_MAP_TABLE => value(Kind::Integer, MAX_PIXEL_MAP_TABLE as f64),
            GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE => {
                let map = pname - GL_PIXEL_MAP_I_TO_I_SIZE + transfer::PIXEL_MAP_I_TO_I;
                value(Kind::Integer, t.map(map).map_or(0, <[f32]>::len) as f64)
            }
            GL_LINE_STIPPLE_PATTERN => value(Kind::Integer, self.state.line_stipple.1.into()),
            GL_LINE_STIPPLE_REPEAT => value(Kind::Integer, self.state.line_stipple.0.into()),
            GL_ACCUM_CLEAR_VALUE => StateValue {
                kind: Kind::Normalized,
                values: self.state.accum_clear.iter().map(|&v| v.into()).collect(),
            },
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    #[test]
    fn transfer_state_round_trips() {
        let mut c = Context::new(Visual::default());
        c.pixel_transfer(GL_RED_SCALE, 2.0).unwrap();
        c.pixel_transfer(GL_INDEX_SHIFT, -2.7).unwrap();
        assert_eq!(c.query_transfer(GL_RED_SCALE).unwrap().values, [2.0]);
        assert_eq!(c.query_transfer(GL_INDEX_SHIFT).unwrap().values, [-2.0]);
        assert_eq!(
            c.pixel_transfer(GL_LINE_WIDTH, 1.0).unwrap_err().code,
            GL_INVALID_ENUM
        );
        c.pixel_map(GL_PIXEL_MAP_G_TO_G, &[0.0, 1.0]).unwrap();
        assert_eq!(
            c.query_transfer(GL_PIXEL_MAP_G_TO_G_SIZE).unwrap().values,
            [2.0]
        );
        assert_eq!(
            c.pixel_map(GL_PIXEL_MAP_I_TO_R, &[0.0; 3])
                .unwrap_err()
                .code,
            GL_INVALID_VALUE
        );
        c.line_stipple(0, 0xF0F0).unwrap();
        assert_eq!(c.state.line_stipple, (1, 0xF0F0));
    }
}
