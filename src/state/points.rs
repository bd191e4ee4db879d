//! Point parameters (GL 1.4, ARB/EXT_point_parameters): the size limits, the fade
//! threshold and the distance attenuation, with Mesa 22.3's errors, and the point size
//! a draw uses ([`Context::point_size_state`]).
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
}

impl Default for PointParams {
    fn default() -> Self {
        PointParams {
            min: 0.0,
            // Mesa's GL_POINT_SIZE_MAX starts at llvmpipe's largest point.
            max: 255.0,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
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
