//! Point parameters (GL 1.4, ARB/EXT_point_parameters): the size limits, the fade
//! threshold and the distance attenuation, with Mesa 22.3's errors, and the point size
//! a draw uses ([`Context::point_size_state`]). Point sprites (ARB_point_sprite): each
//! unit's GL_COORD_REPLACE lives here, as in Mesa (`gl_point_attrib::CoordReplace`), so
//! GL_POINT_BIT saves it; the enable is the capability GL_POINT_SPRITE.
//!
//! GL_POINT_SPRITE_COORD_ORIGIN is GL 2.0's: Mesa accepts it in glPointParameter only
//! in a context of version 2.0 or more (`main/points.c`), so softgl, which reports
//! GL 1.5, answers GL_INVALID_ENUM and keeps GL_UPPER_LEFT (which glGet still reports).
//!
//! Mesa fades nothing: the fade threshold only matters under multisampling, which
//! OSMesa has not, so it is kept and queried but changes no pixel (measured).

use super::{bad_enum, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::primitive::{Attenuation, PointSize};
use crate::types::GLenum;

/// glPointParameter's state (part of GL_POINT_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointParams {
    pub min: f32,
    pub max: f32,
    pub fade_threshold: f32,
    /// The constant, linear and quadratic coefficients of GL_POINT_DISTANCE_ATTENUATION.
    pub attenuation: [f32; 3],
    /// GL_COORD_REPLACE of each texture unit, one bit per unit.
    pub coord_replace: u8,
}

impl Default for PointParams {
    fn default() -> Self {
        PointParams {
            min: 0.0,
            // Mesa's GL_POINT_SIZE_MAX starts at llvmpipe's largest point.
            max: 255.0,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
            coord_replace: 0,
        }
    }
}

impl PointParams {
    /// Whether sizes depend on the eye distance (attenuation other than (1, 0, 0)).
    pub fn attenuated(&self) -> bool {
        self.attenuation != [1.0, 0.0, 0.0]
    }
}

impl Context {
    /// glPointParameter{f,i}[v]: `params` holds the value (and, for
    /// GL_POINT_DISTANCE_ATTENUATION, the other two; Mesa's scalar forms pass zeros).
    pub fn point_parameter(&mut self, pname: GLenum, params: [f32; 3]) -> GlResult {
        self.outside_begin_end()?;
        let value = params[0];
        let field = match pname {
            GL_POINT_DISTANCE_ATTENUATION => {
                self.state.point.attenuation = params;
                return Ok(());
            }
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE => {
                // NaN passes, as in Mesa.
                if value < 0.0 {
                    return Err(invalid_value(format!(
                        "point parameter {value} is negative"
                    )));
                }
                let point = &mut self.state.point;
                match pname {
                    GL_POINT_SIZE_MIN => &mut point.min,
                    GL_POINT_SIZE_MAX => &mut point.max,
                    _ => &mut point.fade_threshold,
                }
            }
            _ => return bad_enum("point parameter", pname),
        };
        *field = value;
        Ok(())
    }

    /// glTexEnv(GL_POINT_SPRITE, `pname`, `value`) for the active unit: GL_COORD_REPLACE
    /// takes GL_TRUE or GL_FALSE after C's conversion to an integer (Mesa's `iparam0`:
    /// 0.5 is GL_FALSE), anything else is GL_INVALID_VALUE.
    pub(super) fn set_coord_replace(&mut self, pname: GLenum, value: f32) -> GlResult {
        if pname != GL_COORD_REPLACE {
            return bad_enum("point sprite parameter", pname);
        }
        let bit = 1u8 << self.state.texture.active;
        let replace = &mut self.state.point.coord_replace;
        match value as i32 {
            1 => *replace |= bit,
            0 => *replace &= !bit,
            other => return Err(invalid_value(format!("GL_COORD_REPLACE {other}"))),
        }
        Ok(())
    }

    /// glGetTexEnv(GL_POINT_SPRITE, `pname`) for the active unit: 1 or 0.
    pub(super) fn coord_replace(&self, pname: GLenum) -> GlResult<f32> {
        if pname != GL_COORD_REPLACE {
            return bad_enum("point sprite parameter", pname);
        }
        let on = self.state.point.coord_replace & 1 << self.state.texture.active != 0;
        Ok(if on { 1.0 } else { 0.0 })
    }

    /// The point size of a draw: without attenuation glPointSize clamped to
    /// GL_POINT_SIZE_MIN / MAX as Mesa's rasterizer state does (C's CLAMP: below the
    /// minimum first); with it, what Mesa's fixed-function vertex program gets
    /// (`build_pointsize`): glPointSize as set (measured: size 1000 attenuated to a
    /// quarter draws 250 pixels wide) and the two limits, met per vertex (the
    /// rasterizer then keeps sizes within 1 and 255 pixels).
    pub(super) fn point_size_state(&self) -> PointSize {
        let s = &self.state;
        let p = &s.point;
        if p.attenuated() {
            return PointSize {
                size: s.point_size,
                attenuation: Some(Attenuation {
                    coefficients: p.attenuation,
                    min: p.min,
                    max: p.max,
                }),
            };
        }
        let size = if s.point_size < p.min {
            p.min
        } else if s.point_size > p.max {
            p.max
        } else {
            s.point_size
        };
        PointSize {
            size,
            attenuation: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    #[test]
    fn coord_replace_is_each_units_and_takes_only_true_or_false() {
        let mut c = Context::new(Visual::default());
        c.active_texture(GL_TEXTURE1).unwrap();
        // C's conversion of the float: 1.75 is GL_TRUE.
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[1.75])
            .unwrap();
        assert_eq!(c.state.point.coord_replace, 0b10);
        let (v, _) = c.get_tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE).unwrap();
        assert_eq!(v, [1.0]);
        for bad in [2.0, -1.0] {
            let e = c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[bad]);
            assert_eq!(e.unwrap_err().code, GL_INVALID_VALUE);
        }
        let e = c.tex_env(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32]);
        assert_eq!(e.unwrap_err().code, GL_INVALID_ENUM);
        let e = c.tex_env(GL_TEXTURE_ENV, GL_COORD_REPLACE, &[1.0]);
        assert_eq!(e.unwrap_err().code, GL_INVALID_ENUM);
        c.active_texture(GL_TEXTURE0).unwrap();
        let (v, _) = c.get_tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE).unwrap();
        assert_eq!(v, [0.0]);
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[0.5])
            .unwrap();
        assert_eq!(c.state.point.coord_replace, 0b10, "0.5 is GL_FALSE");
    }

    #[test]
    fn the_coordinate_origin_is_not_a_parameter_below_gl_2() {
        let mut c = Context::new(Visual::default());
        let e = c.point_parameter(
            GL_POINT_SPRITE_COORD_ORIGIN,
            [GL_LOWER_LEFT as f32, 0.0, 0.0],
        );
        assert_eq!(e.unwrap_err().code, GL_INVALID_ENUM);
    }

    #[test]
    fn the_point_bit_keeps_the_sprite_state_and_the_texture_bit_does_not() {
        let mut c = Context::new(Visual::default());
        c.enable(GL_POINT_SPRITE, true).unwrap();
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[1.0])
            .unwrap();
        c.push_attrib(GL_POINT_BIT).unwrap();
        c.enable(GL_POINT_SPRITE, false).unwrap();
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[0.0])
            .unwrap();
        c.pop_attrib().unwrap();
        assert!(c.state.caps.on(GL_POINT_SPRITE));
        assert_eq!(c.state.point.coord_replace, 1);
        c.push_attrib(GL_TEXTURE_BIT | GL_ENABLE_BIT).unwrap();
        c.enable(GL_POINT_SPRITE, false).unwrap();
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[0.0])
            .unwrap();
        c.pop_attrib().unwrap();
        assert!(
            c.state.caps.on(GL_POINT_SPRITE),
            "GL_ENABLE_BIT has the enable"
        );
        assert_eq!(c.state.point.coord_replace, 0, "no group but points has it");
    }
}
