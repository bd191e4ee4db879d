//! The current raster position (glRasterPos / glWindowPos, GL 1.5 §2.13) and pixel zoom
//! (glPixelZoom), used by glBitmap and glDrawPixels, and their queries.
//!
//! The arithmetic is Mesa 22.3's `_mesa_RasterPos` (the path its state tracker takes for
//! fixed-function vertex processing), in f32 and in the same order, so the window
//! coordinates read back bit for bit: the position goes through modelview and projection,
//! is tested against the view volume and the enabled glClipPlane planes (outside: the
//! position becomes invalid, nothing else changes), is divided by w (times 1/w) and mapped by the viewport, whose depth scale
//! and offset Mesa computes in double from the f32 depth range. Measured on Mesa:
//!
//! - the unlit raster colour is the current colour unclamped (glGet returns 2.0 after
//!   glColor4f(2, ...)); glWindowPos clamps it, lighting clamps its result;
//! - glWindowPos's z is `clamp(z) * (far - near) + near` in f32 (0.5 in [0.2, 0.6] reads
//!   back as 0.400000036), its raster distance 0 (the current fog coordinate under
//!   GL_FOG_COORD_SRC = GL_FOG_COORD, as for glRasterPos), its secondary colour the
//!   current one clamped (glRasterPos's unlit: unclamped);
//! - the raster texture coordinates are the current ones times the texture matrix.
//!
//! Lit raster colours follow Mesa's `shade_rastpos`, which is not the vertex pipeline's
//! lighting: it does not normalise the normal (even with GL_NORMALIZE), skips lights
//! whose attenuation is below 1e-3, lights a spot edge when the cosine equals the cutoff,
//! and measures positional lights from the *object* coordinates of the raster position.

use super::query::{Kind, StateValue};
use super::{Context, GlResult};
use crate::enums::*;
use crate::primitive::clip::USER_PLANES;
use crate::types::GLenum;

/// Raster-position state (GL 1.5 §2.13) and glPixelZoom factors.
#[derive(Clone, Debug, PartialEq)]
pub struct RasterState {
    /// Window coordinates x, y, z and the clip w of the current raster position.
    pub position: [f32; 4],
    pub valid: bool,
    /// The raster colour (unclamped when it is the current colour, as in Mesa).
    pub color: [f32; 4],
    /// The secondary raster colour (separate specular lighting, or unlit the current
    /// secondary colour).
    pub secondary_color: [f32; 4],
    /// Each texture unit's raster texture coordinates.
    pub tex_coords: [[f32; 4]; super::texture::UNITS],
    pub distance: f32,
    pub zoom: [f32; 2],
}

impl Default for RasterState {
    fn default() -> Self {
        RasterState {
            position: [0.0, 0.0, 0.0, 1.0],
            valid: true,
            color: [1.0; 4],
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            tex_coords: [[0.0, 0.0, 0.0, 1.0]; super::texture::UNITS],
            distance: 0.0,
            zoom: [1.0, 1.0],
        }
    }
}

impl RasterState {
    /// The raster colour as fragments carry it (clamped to [0, 1]).
    pub fn fragment_color(&self) -> [f32; 4] {
        self.color.map(|c| if c > 0.0 { c.min(1.0) } else { 0.0 })
    }
}

/// `m * p` for a column-major matrix, summed in Mesa's `TRANSFORM_POINT` order.
fn transform_point(m: &[f32; 16], p: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|r| m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r] * p[3])
}

fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Mesa's `NORMALIZE_3FV`: scaled by 1/sqrt(|v|²) unless zero.
fn normalize3(v: [f32; 3]) -> [f32; 3] {
    let len = dot3(v, v);
    if len == 0.0 {
        return v;
    }
    let inv = 1.0 / len.sqrt();
    v.map(|c| c * inv)
}

fn mul3(a: [f32; 4], b: [f32; 4]) -> [f32; 3] {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

/// `acc += s * v`, Mesa's `ACC_SCALE_SCALAR_3V`.
fn acc_scale(acc: &mut [f32; 3], s: f32, v: [f32; 3]) {
    for (a, c) in acc.iter_mut().zip(v) {
        *a += s * c;
    }
}

impl Context {
    /// glRasterPos: `object` is (x, y, z, w) in object coordinates.
    pub fn raster_pos(&mut self, object: [f32; 4]) -> GlResult {
        self.outside_begin_end()?;
        let s = &self.state;
        let modelview = *s.modelview.top();
        let eye = transform_point(&modelview.to_cols_array(), object);
        let clip = transform_point(&s.projection.top().to_cols_array(), eye);
        let [cx, cy, cz, cw] = clip;
        // Mesa tests near, far, then x and y; NaN passes its `>` / `<` tests.
        if cz < -cw
            || cz > cw
            || cx > cw
            || cx < -cw
            || cy > cw
            || cy < -cw
            || !self.inside_user_planes(&clip)
        {
            self.state.raster.valid = false;
            return Ok(());
        }
        let d = if cw == 0.0 { 1.0 } else { 1.0 / cw };
        let ndc = [cx * d, cy * d, cz * d];
        let (scale, translate) = self.raster_viewport();
        let position = [
            ndc[0] * scale[0] + translate[0],
            ndc[1] * scale[1] + translate[1],
            ndc[2] * scale[2] + translate[2],
            cw,
        ];
        let distance = if s.fog.coord_source == GL_FOG_COORD {
            s.current.fog_coord
        } else {
            (eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]).sqrt()
        };
        let (color, secondary) = if s.caps.on(GL_LIGHTING) {
            let inverse = modelview.inverse().to_cols_array();
            let n = s.current.normal.to_array();
            let normal: [f32; 3] = std::array::from_fn(|r| {
                n[0] * inverse[4 * r] + n[1] * inverse[4 * r + 1] + n[2] * inverse[4 * r + 2]
            });
            self.shade_raster([object[0], object[1], object[2]], normal)
        } else {
            (s.current.color, s.current.secondary_color)
        };
        // Each unit's texture coordinates: generated as for a vertex, then the unit's
        // texture matrix.
        let gens = [
            GL_TEXTURE_GEN_S,
            GL_TEXTURE_GEN_T,
            GL_TEXTURE_GEN_R,
            GL_TEXTURE_GEN_Q,
        ];
        let tex_coords = std::array::from_fn(|unit| {
            let current = s.current.tex_coords[unit];
            let matrix = s.texture_matrices[unit].top();
            if !gens.iter().any(|&g| s.caps.on_in(unit, g)) {
                return transform_point(&matrix.to_cols_array(), current);
            }
            let coords = super::transform::tex_coords(s, unit);
            let mut normal = glam::Mat3::from_mat4(modelview).inverse().transpose()
                * glam::Vec3::from(s.current.normal);
            if s.caps.on(GL_NORMALIZE) {
                normal = normal.normalize_or_zero();
            }
            coords.apply(
                current,
                glam::Vec4::from_array(object),
                glam::Vec4::from_array(eye),
                normal,
            )
        });
        let zoom = s.raster.zoom;
        self.state.raster = RasterState {
            position,
            valid: true,
            color,
            secondary_color: secondary,
            tex_coords,
            distance,
            zoom,
        };
        Ok(())
    }

    /// Mesa's `userclip_point`: each enabled glClipPlane, carried to clip space by the
    /// inverse projection (`_ClipUserPlane`, in f32), must not have `clip` below it.
    fn inside_user_planes(&self, clip: &[f32; 4]) -> bool {
        let s = &self.state;
        let enabled = |i: usize| s.caps.on(GL_CLIP_PLANE0 + i as GLenum);
        if !(0..USER_PLANES).any(enabled) {
            return true;
        }
        let inverse = s.projection.top().inverse().to_cols_array();
        (0..USER_PLANES).filter(|&i| enabled(i)).all(|i| {
            let p = s.clip_planes[i].map(|v| v as f32);
            let plane: [f32; 4] = std::array::from_fn(|c| {
                let m = &inverse[4 * c..4 * c + 4];
                p[0] * m[0] + p[1] * m[1] + p[2] * m[2] + p[3] * m[3]
            });
            let dot =
                clip[0] * plane[0] + clip[1] * plane[1] + clip[2] * plane[2] + clip[3] * plane[3];
            dot >= 0.0
        })
    }

    /// The viewport transform as Mesa's `_mesa_get_viewport_xform` computes it: x and y
    /// in f32, depth in double from the f32 depth range.
    fn raster_viewport(&self) -> ([f32; 3], [f32; 3]) {
        let [x, y, w, h] = self.state.viewport.map(|v| v as f32);
        let (half_w, half_h) = (0.5 * w, 0.5 * h);
        let [n, f] = self.depth_range_f32().map(f64::from);
        (
            [half_w, half_h, (0.5 * (f - n)) as f32],
            [half_w + x, half_h + y, (0.5 * (n + f)) as f32],
        )
    }

    /// The depth range as Mesa stores it (f32).
    fn depth_range_f32(&self) -> [f32; 2] {
        self.state.depth_range.map(|v| v as f32)
    }

    /// glWindowPos (GL 1.4): the raster position in window coordinates, always valid.
    pub fn window_pos(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        self.outside_begin_end()?;
        let [n, f] = self.depth_range_f32();
        let z = z.clamp(0.0, 1.0) * (f - n) + n;
        let s = &self.state;
        let zoom = s.raster.zoom;
        self.state.raster = RasterState {
            position: [x, y, z, 1.0],
            valid: true,
            color: s.current.color.map(|c| c.clamp(0.0, 1.0)),
            secondary_color: s.current.secondary_color.map(|c| c.clamp(0.0, 1.0)),
            tex_coords: s.current.tex_coords,
            distance: if s.fog.coord_source == GL_FOG_COORD {
                s.current.fog_coord
            } else {
                0.0
            },
            zoom,
        };
        Ok(())
    }

    /// glPixelZoom.
    pub fn pixel_zoom(&mut self, x: f32, y: f32) -> GlResult {
        self.outside_begin_end()?;
        self.state.raster.zoom = [x, y];
        Ok(())
    }

    /// glBitmap's move of a valid raster position.
    pub fn advance_raster(&mut self, dx: f32, dy: f32) {
        let r = &mut self.state.raster;
        if r.valid {
            r.position[0] += dx;
            r.position[1] += dy;
        }
    }

    /// Mesa's `shade_rastpos`: the front colour (and secondary colour) of a point at
    /// `vertex` (object coordinates, see the module notes) with eye-space `normal`.
    fn shade_raster(&self, vertex: [f32; 3], normal: [f32; 3]) -> ([f32; 4], [f32; 4]) {
        let s = &self.state;
        let m = &s.materials[0];
        let model = &s.light_model;
        let mut diffuse: [f32; 3] =
            std::array::from_fn(|c| m.emission[c] + model.ambient[c] * m.ambient[c]);
        let mut specular = [0.0f32; 3];
        for (i, light) in s.lights.iter().enumerate() {
            if !s.caps.on(GL_LIGHT0 + i as GLenum) {
                continue;
            }
            let position = light.position;
            let positional = position[3] != 0.0;
            let spot = light.spot_cutoff != 180.0;
            let spot_axis = normalize3(light.spot_direction);
            let cos_cutoff = ((f64::from(light.spot_cutoff) * std::f64::consts::PI / 180.0) as f32)
                .cos()
                .max(0.0);
            let mut vp;
            let mut attenuation;
            if !positional {
                vp = normalize3([position[0], position[1], position[2]]);
                attenuation = 1.0;
                if spot {
                    let cosine = -dot3(vp, spot_axis);
                    attenuation = if cosine > cos_cutoff {
                        cosine.powf(light.spot_exponent)
                    } else {
                        0.0
                    };
                }
            } else {
                let w_inv = 1.0 / position[3];
                let p = [
                    position[0] * w_inv,
                    position[1] * w_inv,
                    position[2] * w_inv,
                ];
                vp = [p[0] - vertex[0], p[1] - vertex[1], p[2] - vertex[2]];
                let d = dot3(vp, vp).sqrt();
                if d > 1.0e-6 {
                    let inv = 1.0 / d;
                    vp = vp.map(|c| c * inv);
                }
                let [k0, k1, k2] = light.attenuation;
                attenuation = 1.0 / (k0 + d * (k1 + d * k2));
                if spot {
                    let cosine = -dot3(vp, spot_axis);
                    if cosine < cos_cutoff {
                        continue;
                    }
                    attenuation *= cosine.powf(light.spot_exponent);
                }
            }
            if attenuation < 1.0e-3 {
                continue;
            }
            let ambient = mul3(light.ambient, m.ambient);
            let n_dot_vp = dot3(normal, vp);
            if n_dot_vp < 0.0 {
                acc_scale(&mut diffuse, attenuation, ambient);
                continue;
            }
            let mut contribution = ambient;
            acc_scale(&mut contribution, n_dot_vp, mul3(light.diffuse, m.diffuse));
            let mut specular_contribution = [0.0f32; 3];
            // Directional lights use Mesa's precomputed half vector: the same sum.
            let half = if model.local_viewer {
                let v = normalize3(vertex);
                normalize3([vp[0] - v[0], vp[1] - v[1], vp[2] - v[2]])
            } else {
                normalize3([vp[0], vp[1], vp[2] + 1.0])
            };
            let n_dot_h = dot3(normal, half);
            if n_dot_h > 0.0 {
                let coefficient = n_dot_h.powf(m.shininess);
                if coefficient > 1.0e-10 {
                    let target = if model.separate_specular {
                        &mut specular_contribution
                    } else {
                        &mut contribution
                    };
                    acc_scale(target, coefficient, mul3(light.specular, m.specular));
                }
            }
            acc_scale(&mut diffuse, attenuation, contribution);
            acc_scale(&mut specular, attenuation, specular_contribution);
        }
        let clamp = |c: f32| c.clamp(0.0, 1.0);
        (
            [
                clamp(diffuse[0]),
                clamp(diffuse[1]),
                clamp(diffuse[2]),
                clamp(m.diffuse[3]),
            ],
            [
                clamp(specular[0]),
                clamp(specular[1]),
                clamp(specular[2]),
                1.0,
            ],
        )
    }

    /// The glGet values of the raster state, None for other pnames.
    pub fn query_raster(&self, pname: GLenum) -> Option<StateValue> {
        let r = &self.state.raster;
        let value = |kind: Kind, v: &[f32]| StateValue {
            kind,
            values: v.iter().map(|&x| f64::from(x)).collect(),
        };
        Some(match pname {
            GL_CURRENT_RASTER_POSITION => value(Kind::Float, &r.position),
            GL_CURRENT_RASTER_POSITION_VALID => {
                value(Kind::Boolean, &[f32::from(u8::from(r.valid))])
            }
            GL_CURRENT_RASTER_COLOR => value(Kind::Normalized, &r.color),
            GL_CURRENT_RASTER_SECONDARY_COLOR => value(Kind::Normalized, &r.secondary_color),
            GL_CURRENT_RASTER_DISTANCE => value(Kind::Float, &[r.distance]),
            GL_CURRENT_RASTER_TEXTURE_COORDS => {
                value(Kind::Float, &r.tex_coords[self.state.texture.active])
            }
            GL_CURRENT_RASTER_INDEX => value(Kind::Float, &[1.0]),
            GL_ZOOM_X => value(Kind::Float, &[r.zoom[0]]),
            GL_ZOOM_Y => value(Kind::Float, &[r.zoom[1]]),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    fn context(w: usize, h: usize) -> Context {
        let mut c = Context::new(Visual {
            depth_bits: 24,
            stencil_bits: 8,
            ..Visual::default()
        });
        assert!(c.resize(w, h));
        c
    }

    #[test]
    fn raster_pos_transforms_like_mesa() {
        let mut c = context(64, 64);
        c.color([2.0, -1.0, 0.5, 1.0]);
        c.raster_pos([0.25, 0.5, 0.0, 1.0]).unwrap();
        let r = &c.state.raster;
        assert_eq!(r.position, [40.0, 48.0, 0.5, 1.0]);
        assert!(r.valid);
        assert_eq!(
            r.color,
            [2.0, -1.0, 0.5, 1.0],
            "unlit colour is not clamped"
        );
        assert_eq!(r.distance, 0.559_017);
        c.raster_pos([1.5, 0.0, 0.0, 1.0]).unwrap();
        assert!(!c.state.raster.valid);
        assert_eq!(
            c.state.raster.position[0], 40.0,
            "an invalid position keeps the old one"
        );
        c.raster_pos([1.0, 1.0, 0.0, 1.0]).unwrap();
        assert!(c.state.raster.valid, "the view volume's boundary is inside");
        c.raster_pos([1.0, 1.0, 0.0, 2.0]).unwrap();
        assert_eq!(c.state.raster.position, [48.0, 48.0, 0.5, 2.0]);
    }

    #[test]
    fn depth_range_arithmetic_is_mesas() {
        let mut c = context(64, 64);
        c.depth_range(0.2, 0.6).unwrap();
        c.window_pos(1.0, 2.0, 0.5).unwrap();
        // 0.400000036: one ulp above 0.4f (f32 arithmetic), as Mesa reads back.
        assert_eq!(c.state.raster.position[2].to_bits(), 0.4f32.to_bits() + 1);
        c.window_pos(1.0, 2.0, 2.0).unwrap();
        assert_eq!(c.state.raster.position[2], 0.6);
        c.raster_pos([0.0, 0.0, 0.0, 1.0]).unwrap();
        assert_eq!(c.state.raster.position[2], 0.4);
    }

    #[test]
    fn window_pos_clamps_the_colour_and_moves() {
        let mut c = context(16, 16);
        c.color([2.0, -1.0, 0.5, 1.0]);
        c.window_pos(3.5, 4.25, 0.0).unwrap();
        assert_eq!(c.state.raster.color, [1.0, 0.0, 0.5, 1.0]);
        c.advance_raster(1.5, 2.25);
        assert_eq!(&c.state.raster.position[..2], &[5.0, 6.5]);
        c.raster_pos([5.0, 5.0, 0.0, 1.0]).unwrap();
        c.advance_raster(1.0, 1.0);
        assert_eq!(
            &c.state.raster.position[..2],
            &[5.0, 6.5],
            "invalid: no move"
        );
    }

    #[test]
    fn lit_raster_colour() {
        let mut c = context(16, 16);
        c.enable(GL_LIGHTING, true).unwrap();
        c.enable(GL_LIGHT0, true).unwrap();
        c.raster_pos([0.0, 0.0, 0.0, 1.0]).unwrap();
        // Default light 0 along +z, normal +z: 0.2·0.2 ambient + 0.8 diffuse.
        let color = c.state.raster.color;
        assert!((color[0] - 0.84).abs() < 1e-6, "{color:?}");
        assert_eq!(color[3], 1.0);
    }

    #[test]
    fn queries() {
        let mut c = context(16, 16);
        c.pixel_zoom(2.0, -3.0).unwrap();
        assert_eq!(c.query_raster(GL_ZOOM_Y).unwrap().values, [-3.0]);
        let valid = c.query_raster(GL_CURRENT_RASTER_POSITION_VALID).unwrap();
        assert_eq!(valid.kind, Kind::Boolean);
        assert!(c.query_raster(GL_VIEWPORT).is_none());
    }
}
