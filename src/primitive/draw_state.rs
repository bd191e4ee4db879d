//! What a draw needs of the GL state, validated once before it is drawn: the mode, the
//! viewport transform, culling, polygon modes and the fragment operations
//! ([`DrawState`]).

use super::clip::ClipVertex;
use super::clip::LitColor;
use crate::enums::*;
use crate::fragment::fog::Fog;
use crate::fragment::texture::Stages;
use crate::fragment::{FragmentOps, Fragments};
use crate::framebuffer::YAxis;
use crate::raster::line::fused_mul_add;
use crate::raster::line::Shading;
use crate::raster::line::Textured;
use crate::raster::point::rasterize_point_textured;
use crate::raster::sprite::{rasterize_sprite, Sprite};
use crate::raster::ClipRect;
use crate::raster::RasterVertex;
use crate::types::GLenum;

/// The ten glBegin modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
}

impl Mode {
    pub fn from_gl(mode: GLenum) -> Option<Self> {
        Some(match mode {
            GL_POINTS => Mode::Points,
            GL_LINES => Mode::Lines,
            GL_LINE_LOOP => Mode::LineLoop,
            GL_LINE_STRIP => Mode::LineStrip,
            GL_TRIANGLES => Mode::Triangles,
            GL_TRIANGLE_STRIP => Mode::TriangleStrip,
            GL_TRIANGLE_FAN => Mode::TriangleFan,
            GL_QUADS => Mode::Quads,
            GL_QUAD_STRIP => Mode::QuadStrip,
            GL_POLYGON => Mode::Polygon,
            _ => return None,
        })
    }
}

/// Which faces glCullFace removes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CullFace {
    Front,
    Back,
    FrontAndBack,
}

/// The viewport transform: window = ndc · scale + translate (per axis, z into the depth range).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewportTransform {
    pub scale: [f32; 3],
    pub translate: [f32; 3],
    /// Window positions are `fma(c·(1/w), scale, translate)`, as Mesa's draw module
    /// computes them: set for framebuffer objects, whose llvmpipe window is GL's. (A
    /// window-system buffer's is mirrored, and the separate product and sum, measured
    /// against Mesa there, stay.)
    pub fused: bool,
}

impl ViewportTransform {
    pub fn new(x: i32, y: i32, width: i32, height: i32, near: f64, far: f64) -> Self {
        let (hw, hh) = (width as f32 * 0.5, height as f32 * 0.5);
        ViewportTransform {
            scale: [hw, hh, ((far - near) * 0.5) as f32],
            translate: [x as f32 + hw, y as f32 + hh, ((far + near) * 0.5) as f32],
            fused: false,
        }
    }

    /// The viewport as llvmpipe's setup rounds it into a rectangle of whole pixels
    /// (`lp_setup_set_viewports`' `vpwh`, inclusive: `(int)(x0 + 0.499)` to
    /// `(int)(x0 + width − 0.501)`, in its window along `axis`), as a GL clip rectangle.
    pub(super) fn pixel_rect(&self, axis: YAxis) -> ClipRect {
        let half_height = self.scale[1].abs();
        let x0 = self.translate[0] - self.scale[0];
        let y0 = axis.y(self.translate[1]) - half_height;
        let first = |x0: f32| (x0 + 0.499) as i32;
        let last = |x0: f32, size: f32| (size + x0 - 0.501) as i32;
        let (top, bottom) = (first(y0), last(y0, half_height * 2.0));
        let (y0, y1) = axis.rows(top, bottom.saturating_add(1));
        let gl = |row: i64| row.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32;
        ClipRect {
            x0: first(x0),
            x1: last(x0, self.scale[0] * 2.0).saturating_add(1),
            y0: gl(y0),
            y1: gl(y1).saturating_add(1),
        }
    }

    /// Perspective divide and viewport transform of one clipped vertex: window x, y, z
    /// and 1/w.
    pub(super) fn window(&self, v: &ClipVertex) -> [f32; 4] {
        let inv_w = 1.0 / v.pos[3];
        let window = |i: usize| self.transform(i, v.pos[i] * inv_w);
        [window(0), window(1), window(2), inv_w]
    }

    /// Coordinate `i` (0 x, 1 y, 2 z) of normalized device coordinate `c` in the window.
    #[inline(always)]
    pub(super) fn transform(&self, i: usize, c: f32) -> f32 {
        if self.fused {
            fused_mul_add(c, self.scale[i], self.translate[i])
        } else {
            c * self.scale[i] + self.translate[i]
        }
    }

    /// Window x, y of a vertex in llvmpipe's window along `axis`, as Mesa's draw
    /// module computes them: `fma(c·(1/w), scale, translate)` in its vertex shader for
    /// vertices it did not clip (`unclipped`), plain C arithmetic for the clipper's new
    /// vertices (a y-down window's viewport has its y scale negated and its translation
    /// `H − t`). Texture coordinates are set up from these.
    pub(super) fn gallium(&self, v: &ClipVertex, axis: YAxis, unclipped: bool) -> [f32; 2] {
        let inv_w = 1.0 / v.pos[3];
        let (sy, ty) = if axis.down {
            (-self.scale[1], axis.y(self.translate[1]))
        } else {
            (self.scale[1], self.translate[1])
        };
        let (x, y) = (v.pos[0] * inv_w, v.pos[1] * inv_w);
        if unclipped {
            [
                fused_mul_add(x, self.scale[0], self.translate[0]),
                fused_mul_add(y, sy, ty),
            ]
        } else {
            [x * self.scale[0] + self.translate[0], y * sy + ty]
        }
    }

    /// [`Self::window`] with the colour of `face` (0 front, 1 back).
    pub(super) fn project(&self, v: &ClipVertex, face: usize) -> RasterVertex {
        RasterVertex {
            pos: self.window(v),
            color: v.colors[face],
        }
    }

    /// [`Self::project`] of the front face with the secondary colour summed in (points and
    /// lines; only triangles add it per fragment).
    pub(super) fn project_summed(
        &self,
        v: &ClipVertex,
        face: usize,
        fog: Option<&Fog>,
    ) -> RasterVertex {
        let mut r = self.project(v, face);
        r.color = LitColor {
            primary: r.color,
            secondary: v.secondary[face],
        }
        .summed();
        if let Some(fog) = fog {
            r.color = fog.apply(r.color, v.fog);
        }
        r
    }
}

/// Everything the primitive and later stages need for one draw, validated once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawState {
    pub viewport: ViewportTransform,
    /// Triangles take their colour from llvmpipe's own attribute planes (as textured
    /// ones always do): a colour buffer of more than 8 bits (16-bit, float) keeps the
    /// last bit of the interpolation.
    pub exact_color: bool,
    /// llvmpipe's y axis in the framebuffer drawn into.
    pub y_axis: YAxis,
    /// Pixels fragments may land on: framebuffer ∩ scissor.
    pub clip_rect: ClipRect,
    /// `clip_rect` ∩ viewport, for triangles (whose geometry is clipped to the viewport).
    pub triangle_rect: ClipRect,
    pub cull: Option<CullFace>,
    pub front_face_ccw: bool,
    pub flat: bool,
    /// GL_FIRST_VERTEX_CONVENTION (glProvokingVertex): see [`Decomposition::first_vertex`].
    pub provoking_first: bool,
    /// Two-sided lighting: back-facing polygons take the back colours.
    pub two_sided: bool,
    /// Add the secondary colour per fragment, after texturing: GL_SEPARATE_SPECULAR_COLOR
    /// under lighting, GL_COLOR_SUM without (GL 1.5 §3.9).
    pub color_sum: bool,
    /// GL_PHONG_WIN under lighting: triangles are lit per fragment.
    pub phong: bool,
    /// Rasterizer threads (SOFTGL_THREADS, default: the machine's cores).
    pub threads: usize,
    /// glPolygonMode of front and back faces.
    pub polygon_mode: [PolygonMode; 2],
    /// glPolygonOffset (factor, units) when GL_POLYGON_OFFSET_FILL is on.
    pub polygon_offset: Option<(f32, f32)>,
    /// The smallest depth step of the depth buffer, the unit of polygon offset; None
    /// for a float depth buffer, whose unit depends on the triangle
    /// ([`Self::offset_unit`]).
    pub depth_resolution: Option<f32>,
    /// Every quad goes through Mesa's draw pipeline (see [`Decomposition`]).
    pub pipeline_quads: bool,
    /// GL_FOG's state when enabled.
    pub fog: Option<crate::fragment::fog::Fog>,
    /// GL_POLYGON_STIPPLE's pattern when enabled.
    pub polygon_stipple: Option<[u32; 32]>,
    pub point_size: PointSize,
    /// GL_POINT_SPRITE: points are sprites (`raster::sprite`).
    pub point_sprite: bool,
    /// The texture units whose coordinates a sprite replaces (GL_COORD_REPLACE, one bit
    /// each). Kept with sprites off too: a change ends Mesa's vbo run as any point
    /// state does (see `primitive::Decomposition`).
    pub coord_replace: u8,
    pub line_width: f32,
    /// glLineStipple's (factor, pattern) when GL_LINE_STIPPLE is on.
    pub line_stipple: Option<(i32, u16)>,
    pub ops: FragmentOps,
}

impl DrawState {
    /// glPolygonOffset's (factor, units) move of a triangle of window positions `pos`
    /// into a float depth buffer, as llvmpipe's setup computes it (`lp_do_offset_tri`):
    /// factor times the larger of |dz/dx| and |dz/dy| from its cross product, plus
    /// units times 2^(exponent(max |z|) − 23) (0 below 2^-104, as its integer
    /// subtraction clamped at 0 gives). None for the other buffers, whose move the
    /// setup's plane gives ([`Self::depth_resolution`]).
    pub fn float_depth_offset(
        &self,
        (factor, units): (f32, f32),
        pos: [[f32; 4]; 3],
    ) -> Option<f32> {
        if self.depth_resolution.is_some() {
            return None;
        }
        // In llvmpipe's order: vertices 0 and 1 swapped for a clockwise snapped area.
        let snap = |p: &[f32; 4]| {
            (
                crate::raster::fixed::snap(p[0]),
                crate::raster::fixed::snap(p[1]),
            )
        };
        let [f0, f1, f2] = [snap(&pos[0]), snap(&pos[1]), snap(&pos[2])];
        let area = (f0.0 - f1.0) * (f2.1 - f0.1) - (f2.0 - f0.0) * (f0.1 - f1.1);
        let [p0, p1, p2] = if area < 0 {
            [pos[1], pos[0], pos[2]]
        } else {
            pos
        };
        let d01 = [0, 1, 2].map(|k| p0[k] - p1[k]);
        let d20 = [0, 1, 2].map(|k| p2[k] - p0[k]);
        let inv_det = 1.0 / (d01[0] * d20[1] - d01[1] * d20[0]);
        let dzdx = ((d20[2] * d01[1] - d20[1] * d01[2]) * inv_det).abs();
        let dzdy = ((d20[0] * d01[2] - d20[2] * d01[0]) * inv_det).abs();
        // LLVM's unordered greater-than: NaN picks dz/dx.
        let slope = if dzdx > dzdy || dzdx.is_nan() || dzdy.is_nan() {
            dzdx
        } else {
            dzdy
        };
        let max = pos[0][2].abs().max(pos[1][2].abs()).max(pos[2][2].abs());
        let exponent = (max.to_bits() & 0x7F80_0000) as i32 - (23 << 23);
        let unit = f32::from_bits(exponent.max(0) as u32);
        Some(unit * units + slope * factor)
    }

    /// A point or line vertex for the rasterizer with the colours of `face`, its x and y
    /// in llvmpipe's window (`unclipped`: not made by the clipper, see
    /// [`ViewportTransform::gallium`]). Untextured, the secondary colour and fog are
    /// applied to it at once; textured, they come after the texture environment, so the
    /// vertex keeps its primary colour and they travel with its texture coordinates.
    pub(super) fn project_point<'a>(
        &self,
        v: &ClipVertex,
        face: usize,
        texturing: Option<&'a Stages>,
        unclipped: bool,
    ) -> (RasterVertex, Option<Textured<'a, 1>>) {
        let mut r = match texturing {
            None => self.viewport.project_summed(v, face, self.fog.as_ref()),
            Some(_) => self.viewport.project(v, face),
        };
        // Points and lines are rasterized in llvmpipe's window: the position as the
        // draw module computes it there.
        let [x, y] = self.viewport.gallium(v, self.y_axis, unclipped);
        r.pos[0] = x;
        r.pos[1] = y;
        match texturing {
            None => (r, None),
            Some(texture) => (
                r,
                Some(Textured {
                    texture,
                    coords: [v.tex],
                    secondary: [v.secondary[face]],
                    fog: self.fog.map(|fog| (fog, [v.fog])),
                }),
            ),
        }
    }

    /// Rasterizes the point at `v`, projected to `p` (with `textured`, see
    /// [`Self::project_point`]): a sprite with GL_POINT_SPRITE on, else a legacy
    /// point.
    pub(super) fn rasterize_point(
        &self,
        v: &ClipVertex,
        p: &RasterVertex,
        textured: Option<Textured<1>>,
        fragments: &mut Fragments,
    ) {
        let axis = self.y_axis;
        let size = self.point_size.at(v);
        let shading = self.shading();
        // With sizes per vertex llvmpipe also clips points, legacy and sprites, to the
        // viewport's pixels; a fixed size only to the scissor rectangle and the buffer
        // (measured: sprites in a 90×100 viewport of a 256×256 buffer, legacy points
        // in viewports of 33×35 to 140×20 in a 160×120 one, points_viewport).
        let clip = match self.point_size.attenuation {
            Some(_) => self.clip_rect.intersect(self.viewport.pixel_rect(axis)),
            None => self.clip_rect,
        };
        if textured.is_none()
            && !self.point_sprite
            && fragments.target.sample.is_some()
            && self.ops.multisample.is_some()
        {
            // Multisampled: a square (see `multisample_point`).
            return super::multisample_point(p, size, (&clip, axis), fragments);
        }
        if !self.point_sprite {
            rasterize_point_textured(p, size, shading, axis, &clip, textured, fragments);
            return;
        }
        let sprite = Sprite {
            centre: self.viewport.gallium(v, axis, true),
            axis,
            replace: self.coord_replace,
        };
        rasterize_sprite(p, size, shading, &sprite, &clip, textured, fragments);
    }

    /// How lines and points interpolate colour.
    pub(super) fn shading(&self) -> Shading {
        if self.flat {
            Shading::Flat
        } else {
            Shading::Smooth
        }
    }
}

/// glPolygonMode for one face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonMode {
    Point,
    Line,
    Fill,
}

/// The size of a draw's points: glPointSize clamped to GL_POINT_SIZE_MIN / MAX, and
/// GL_POINT_DISTANCE_ATTENUATION when it is not (1, 0, 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointSize {
    pub size: f32,
    pub attenuation: Option<Attenuation>,
}

/// Distance attenuation (GL 1.4 §3.3): the size at eye distance d is
/// size·√(1 / (a + b·d + c·d²)), clamped to [min, max].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attenuation {
    /// a, b, c.
    pub coefficients: [f32; 3],
    pub min: f32,
    pub max: f32,
}

impl PointSize {
    /// The size of the point at `v`. With attenuation, as Mesa's fixed-function vertex
    /// program computes it (`build_pointsize`), in f32: d is |z_eye| (the fog
    /// coordinate, which the transform fills then), the polynomial two multiply-adds
    /// (a + d·(b + d·c)), then RSQ of its absolute value as 1/√, times the size, MAX
    /// with the minimum, MIN with the maximum.
    #[inline]
    pub fn at(&self, v: &ClipVertex) -> f32 {
        let Some(att) = &self.attenuation else {
            return self.size;
        };
        let [a, b, c] = att.coefficients;
        let d = v.fog;
        let factor = d * (d * c + b) + a;
        let size = 1.0 / factor.abs().sqrt() * self.size;
        size.max(att.min).min(att.max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_viewport_rounds_to_llvmpipes_pixel_rectangle() {
        let rect = |x, y, w, h| {
            ViewportTransform::new(x, y, w, h, 0.0, 1.0).pixel_rect(YAxis::window(256))
        };
        let expect = |x0, y0, x1, y1| ClipRect { x0, y0, x1, y1 };
        assert_eq!(rect(60, 60, 90, 100), expect(60, 60, 150, 160));
        assert_eq!(rect(0, 0, 256, 256), expect(0, 0, 256, 256));
        // C's conversion truncates towards zero: a viewport from x = -5 starts at -4.
        assert_eq!(rect(-5, 10, 20, 30).x0, -4);
    }
}
