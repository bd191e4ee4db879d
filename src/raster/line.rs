//! Line segments, rasterized exactly as Mesa 22.3's llvmpipe does for non-antialiased,
//! unstippled lines (`lp_setup_line.c`, `try_setup_line`): the segment becomes a
//! parallelogram whose two ends are moved along the major axis so that GL's diamond-exit
//! rule holds, and its four edges are rasterized like triangle edges.
//!
//! What llvmpipe does, step by step (all of it is reproduced here):
//!
//! - It works in its own window space with y pointing **down**: OSMesa's framebuffer is a
//!   window-system buffer (`Y_0_TOP`), so the viewport flips y and the rasterizer runs with
//!   `bottom_edge_rule`. We mirror GL's y about the clip rectangle's top, `clip.y1`, which is
//!   the framebuffer height unless a scissor rectangle lowers it. Coverage does not depend on
//!   that choice (only integer shifts are involved), but llvmpipe's float arithmetic for
//!   colour and depth does, to the last bit: it is reproduced exactly when `clip.y1` is the
//!   framebuffer height and the caller's window y is exactly height − llvmpipe's y.
//! - Width: GL clamps it to [1, 255]; llvmpipe rounds it half away from zero to whole pixels
//!   (1.5 → 2) and spans ±width/2 across the *minor* axis (vertically for an x-major line),
//!   not perpendicular to the line.
//! - Diamond exit: for each end it decides, from where the end point lies relative to the
//!   diamond of its pixel, whether GL wants that pixel drawn, compares this with what the
//!   plain parallelogram would cover, and if they differ moves that end by the distance to
//!   the pixel-centre boundary along the major axis. Normally the start pixel is drawn and
//!   the end pixel is not, so the segments of a strip or loop join without gaps or double
//!   hits; a short segment that never leaves a diamond draws nothing.
//! - Snap: each corner is `util_iround(256·(coord − ½))`, which on x86-64 is
//!   `(int)(f + 0.5f)` for f ≥ 0 and `(int)(f − 0.5f)` otherwise: half away from zero, *not*
//!   the round-half-even that llvmpipe's triangle setup uses (`_mm_cvtps_epi32`). Replacing
//!   it by round-half-even breaks 442 of our 7512 hand-picked Mesa cases.
//! - Coverage: four edge functions in 8-bit fixed point, evaluated at pixel centres; a pixel
//!   is inside when all four are > 0, where left edges and horizontal bottom edges (GL's
//!   y-up terms) carry a +1 bias so that ties there are drawn — the triangle tie rule.
//! - Attributes: plane equations from the two end points with llvmpipe's "wide-lines"
//!   formula — the gradient runs along the major axis only (`dadx = Δa/Δx`, `dady = 0` for an
//!   x-major line), anchored at the first vertex. Colour is perspective-correct
//!   (`colour·(1/w)` and `1/w` are interpolated, then divided), depth linear. Values at pixel
//!   (x, y) are `fma(dady, y, fma(dadx, x, a0))`, as llvmpipe's JIT emits `llvm.fmuladd`,
//!   which is fused on FMA hardware: evaluating unfused instead loses exact depth on most
//!   lines (up to 16/2²⁴ off) and ~8% of colours.
//!
//! Agreement with Mesa 22.3.6 llvmpipe through OSMesa, 128×128 (the tests say how it was
//! measured): 36,512 lines whose window coordinates are exact in binary — 7,512 hand-picked
//! (every octant and axis direction from 144 sub-pixel start offsets including 1/256 and
//! 1/512 ties, lengths 0 to 7), 15,000 random, 6,000 of widths 0.5–7.7, 6,000 with smooth or
//! flat colour, depth and perspective 1/w, 2,000 strips and loops — are identical in pixels,
//! 8-bit colours and 24-bit depths. With arbitrary float vertices coverage stays identical
//! (18,000 lines), but about 1 line in 200 gets a colour or depth one unit off somewhere:
//! a GL y-up f32 cannot hold llvmpipe's y-down value exactly. Handing llvmpipe's own y
//! through instead made 15,000 of 15,000 such lines identical.

use super::fixed::{iround, snap_line, ONE};
use super::{ClipRect, RasterVertex};
use crate::fragment::texture::Stages;
use crate::fragment::{Fragment, FragmentSink};
use crate::framebuffer::YAxis;
use crate::texture::UNITS as TEX_UNITS;

/// A textured primitive's texture units and its vertices' texture coordinates (each
/// unit's s, t, r, q), with what comes after the texture environments (GL 1.5 §3.9,
/// §3.10): the secondary colours to add and the fog with the vertices' fog coordinates.
/// The vertices' colours are then the primary colours alone, unfogged.
#[derive(Clone, Copy)]
pub struct Textured<'a, const N: usize> {
    pub texture: &'a Stages,
    pub coords: [[[f32; 4]; TEX_UNITS]; N],
    pub secondary: [[f32; 4]; N],
    pub fog: Option<(crate::fragment::fog::Fog, [f32; N])>,
}

impl<'a> Textured<'a, 2> {
    /// The part of a line's attributes from parameter `t0` to `t1` (0 at the first end,
    /// 1 at the second), each interpolated linearly: a piece of a stippled line.
    pub fn piece(&self, t0: f32, t1: f32) -> Textured<'a, 2> {
        let lerp4 = |v: &[[f32; 4]; 2], t: f32| -> [f32; 4] {
            let mut out = [0.0; 4];
            for k in 0..4 {
                out[k] = v[0][k] + t * (v[1][k] - v[0][k]);
            }
            out
        };
        let ends = |v: &[[f32; 4]; 2]| [lerp4(v, t0), lerp4(v, t1)];
        let units =
            |t: f32| std::array::from_fn(|u| lerp4(&[self.coords[0][u], self.coords[1][u]], t));
        Textured {
            texture: self.texture,
            coords: [units(t0), units(t1)],
            secondary: ends(&self.secondary),
            fog: self
                .fog
                .map(|(fog, [a, b])| (fog, [a + t0 * (b - a), a + t1 * (b - a)])),
        }
    }
}

impl<const N: usize> Textured<'_, N> {
    /// The fragment colour `primary` through the environments with `texels` (one per
    /// stage), then the secondary colour `secondary` added and fog with coordinate `fog`.
    #[inline]
    pub(super) fn shade(
        &self,
        primary: [f32; 4],
        texels: &[[f32; 4]],
        secondary: [f32; 4],
        fog: f32,
    ) -> [f32; 4] {
        let mut color = self.texture.apply_envs(primary, texels);
        for (c, s) in color.iter_mut().zip(&secondary).take(3) {
            *c += s;
        }
        // The sum is not clamped before fog (Mesa's fragment program adds, then
        // mixes in the fog colour); only the result is.
        if let Some((state, _)) = &self.fog {
            color = state.apply(color, fog);
        }
        color.map(clamp_unit)
    }
}

/// Coordinates beyond this many pixels from the origin are not drawn: the fixed-point edge
/// functions (which llvmpipe itself keeps in 32 bits) would overflow. Clipping keeps real
/// window coordinates within the viewport, far inside this bound.
pub(super) const MAX_COORD: f32 = (1 << 21) as f32;

/// GL's limits for line width and point size in llvmpipe (`PIPE_CAPF_MAX_LINE_WIDTH`,
/// `LP_MAX_POINT_WIDTH`; the minimum line width is 1).
pub(super) const MAX_WIDTH: f32 = 255.0;

/// How colour varies across a primitive, as llvmpipe's fragment shader interpolates it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Shading {
    /// `GL_SMOOTH` (the default): perspective-correct interpolation. llvmpipe interpolates
    /// `colour·(1/w)` and divides by the interpolated `1/w`, so even equal vertex colours
    /// can come out one ulp off under perspective; that is reproduced.
    #[default]
    Smooth,
    /// `GL_FLAT`: the colour of the second vertex (`b`), unchanged.
    Flat,
}

/// Clamps to [0, 1], NaN to 0.
#[inline]
pub(super) fn clamp_unit(v: f32) -> f32 {
    if v > 0.0 {
        v.min(1.0)
    } else {
        0.0
    }
}

/// `x >= 0`, llvmpipe's `sign()` helper (true for +0 and -0).
#[inline]
fn sign(x: f32) -> bool {
    x >= 0.0
}

/// A value that varies linearly along the line's major axis: `a0 + d·t`, with t the integer
/// pixel column (x-major) or row (y-major) in llvmpipe's space.
///
/// llvmpipe evaluates `fma(dady, y, fma(dadx, x, a0))` (its JIT emits `llvm.fmuladd`, fused
/// on FMA hardware), but for lines the minor-axis gradient is always ±0, which makes that
/// equal in value to the single `fma(d, t, a0)` used here.
#[derive(Clone, Copy, Debug)]
struct AttrPlane {
    a0: f32,
    d: f32,
}

impl AttrPlane {
    #[inline]
    fn at(&self, t: f32) -> f32 {
        fused_mul_add(self.d, t, self.a0)
    }
}

/// `a·b + c` with a single rounding, like `f32::mul_add`, but inline: without the `fma`
/// target feature `mul_add` is a libm call, which made line rasterization three times
/// slower. The product of two f32 is exact in f64 and the f64 sum is rounded once; rounding
/// that to f32 again is correct unless the f64 sum landed exactly halfway between two f32
/// (or is subnormal, huge or not finite as an f32), and only then is libm asked.
#[inline]
pub(crate) fn fused_mul_add(a: f32, b: f32, c: f32) -> f32 {
    let sum = f64::from(a) * f64::from(b) + f64::from(c);
    const HALF_F32_ULP: u64 = 1 << 28; // f64 has 29 more mantissa bits than f32
    let magnitude = sum.abs();
    let halfway = sum.to_bits() & ((HALF_F32_ULP << 1) - 1) == HALF_F32_ULP;
    if !halfway && magnitude >= f64::from(f32::MIN_POSITIVE) && magnitude <= f64::from(f32::MAX) {
        sum as f32
    } else {
        a.mul_add(b, c)
    }
}

/// The pieces of `setup_line_coefficients` shared by every attribute.
struct PlaneSetup {
    /// The gradient's direction after the wide-lines adjustment: (dx·(1 + (dy/dx)²), 0) for
    /// an x-major line, (0, dy·(1 + (dx/dy)²)) for a y-major one.
    dx: f32,
    dy: f32,
    x_major: bool,
    /// 1/(dx² + dy²) of the unadjusted segment.
    one_over_area: f32,
    /// The first vertex (before any swap), minus the half-pixel offset.
    x1: f32,
    y1: f32,
}

impl PlaneSetup {
    /// llvmpipe's `linear_coef` for values `a1` at the first vertex and `a2` at the second.
    fn plane(&self, a1: f32, a2: f32) -> AttrPlane {
        let da21 = a1 - a2;
        let dadx = da21 * self.dx * self.one_over_area;
        let dady = da21 * self.dy * self.one_over_area;
        AttrPlane {
            a0: a1 - (dadx * self.x1 + dady * self.y1),
            d: if self.x_major { dadx } else { dady },
        }
    }
}

/// One edge of the parallelogram: inside where `c - dcdx·X + dcdy·Y > 0` for pixel (X, Y).
#[derive(Clone, Copy, Debug)]
struct ParallelogramEdge {
    c: i64,
    dcdx: i64,
    dcdy: i64,
}

/// Rasterizes one line segment a→b of width `width` (GL_LINE_WIDTH) as llvmpipe does,
/// with smooth (perspective-correct) colour. See [`rasterize_line_shaded`].
pub fn rasterize_line(
    a: &RasterVertex,
    b: &RasterVertex,
    width: f32,
    clip: &ClipRect,
    fragments: &mut impl FragmentSink,
) {
    rasterize_line_shaded(a, b, width, Shading::Smooth, clip, fragments);
}

/// Rasterizes one line segment a→b as llvmpipe does, handing `fragments` each covered pixel
/// inside `clip`, in no particular order. Segments of a strip or loop are drawn one by one;
/// the diamond-exit rule keeps them from overlapping at shared vertices (normally the start
/// pixel is drawn and the end pixel is not). Nothing is drawn for a zero-length segment,
/// for non-finite positions, or for coordinates beyond ±2²¹ pixels.
pub fn rasterize_line_shaded(
    a: &RasterVertex,
    b: &RasterVertex,
    width: f32,
    shading: Shading,
    clip: &ClipRect,
    fragments: &mut impl FragmentSink,
) {
    // GL window positions, in a window-system buffer as high as the clip rectangle's
    // top.
    let axis = YAxis::window(clip.y1.max(0) as usize);
    let flipped = |v: &RasterVertex| {
        let mut v = *v;
        v.pos[1] = axis.y(v.pos[1]);
        v
    };
    let (a, b) = (flipped(a), flipped(b));
    rasterize_line_textured(&a, &b, width, shading, axis, clip, None, fragments)
}

/// [`rasterize_line_shaded`] with texturing: the texture coordinates are interpolated
/// like the colour (perspective-correct, along the major axis), divided by q, and the
/// texel goes through the texture environment with the fragment's colour. The level of
/// detail comes from each 2×2 quad as for triangles (across the minor axis nothing
/// varies). Unlike the plain forms it takes `a` and `b` in llvmpipe's window along
/// `axis` (as the draw module computes them there), and draws into GL's rows.
#[allow(clippy::too_many_arguments)]
pub fn rasterize_line_textured(
    a: &RasterVertex,
    b: &RasterVertex,
    width: f32,
    shading: Shading,
    axis: YAxis,
    clip: &ClipRect,
    textured: Option<Textured<2>>,
    fragments: &mut impl FragmentSink,
) {
    if clip.x0 >= clip.x1 || clip.y0 >= clip.y1 {
        return;
    }
    let (x1, y1) = (a.pos[0], a.pos[1]);
    let (x2, y2) = (b.pos[0], b.pos[1]);
    if ![x1, y1, x2, y2]
        .iter()
        .all(|c| c.is_finite() && c.abs() <= MAX_COORD)
    {
        return;
    }
    let dx = x1 - x2;
    let dy = y1 - y2;
    let area = dx * dx + dy * dy;
    if area == 0.0 {
        return;
    }
    // GL clamps the width to [1, 255]; llvmpipe rounds it to whole pixels.
    let width = if width.is_nan() {
        1.0
    } else {
        width.clamp(1.0, MAX_WIDTH)
    };
    let half_width = i64::from(iround(width)) * ONE / 2;

    let (corner_x, corner_y, (grad_dx, grad_dy)) = parallelogram((x1, y1), (x2, y2), half_width);

    // Bounding box in pixels, inclusive, rounded as the fill rule says: the bottom-left
    // rule in a y-down window, the top-left rule in a y-up object.
    let min_x = corner_x.iter().copied().min().unwrap_or(0);
    let max_x = corner_x.iter().copied().max().unwrap_or(0);
    let min_y = corner_y.iter().copied().min().unwrap_or(0);
    let max_y = corner_y.iter().copied().max().unwrap_or(0);
    let bx0 = (min_x + ONE - 1) >> 8;
    let bx1 = ((max_x + ONE - 1) >> 8) - 1;
    let y_round = if axis.down { ONE } else { ONE - 1 };
    let by0 = (min_y + y_round) >> 8;
    let by1 = ((max_y + y_round) >> 8) - 1;

    // The clip rectangle in llvmpipe's rows.
    let (clip_y0, clip_y1) = axis.rows(clip.y0, clip.y1);
    let cx0 = bx0.max(i64::from(clip.x0));
    let cx1 = bx1.min(i64::from(clip.x1) - 1);
    let cy0 = by0.max(clip_y0);
    let cy1 = by1.min(clip_y1);
    if cx0 > cx1 || cy0 > cy1 {
        return;
    }

    let edges: [ParallelogramEdge; 4] = std::array::from_fn(|i| {
        let j = (i + 1) % 4;
        let dcdy = corner_x[i] - corner_x[j];
        let dcdx = corner_y[i] - corner_y[j];
        let mut c = dcdx * corner_x[i] - dcdy * corner_y[i];
        // The tie rule: left edges (dcdx < 0) and horizontal bottom edges include pixel
        // centres on them, bottom in GL's terms: in a y-down window those running
        // rightwards (dcdy < 0, `bottom_edge_rule`), in a y-up object those running
        // leftwards (the top-left rule in llvmpipe's space).
        let horizontal_tie = if axis.down { dcdy < 0 } else { dcdy > 0 };
        if dcdx < 0 || (dcdx == 0 && horizontal_tie) {
            c += 1;
        }
        ParallelogramEdge {
            c,
            dcdx: dcdx * ONE,
            dcdy: dcdy * ONE,
        }
    });

    // Attribute planes (llvmpipe: setup_line_coefficients, pixel_offset 0.5).
    let setup = PlaneSetup {
        dx: grad_dx,
        dy: grad_dy,
        x_major: dx.abs() >= dy.abs(),
        one_over_area: 1.0 / area,
        x1: x1 - 0.5,
        y1: y1 - 0.5,
    };
    let z_plane = setup.plane(a.pos[2], b.pos[2]);
    let w_plane = setup.plane(a.pos[3], b.pos[3]);
    let color_planes: [AttrPlane; 4] =
        std::array::from_fn(|i| setup.plane(a.color[i] * a.pos[3], b.color[i] * b.pos[3]));
    // Depth and colour at column or row t.
    let attributes = |t: f32| {
        let z = clamp_unit(z_plane.at(t));
        let color = match shading {
            Shading::Smooth => {
                let one_over_w = 1.0 / w_plane.at(t);
                color_planes.map(|p| p.at(t) * one_over_w)
            }
            Shading::Flat => b.color,
        };
        (z, color)
    };

    // Texture coordinates (s, t, r, q), secondary colour and fog coordinate, all
    // perspective-correct, at column or row t.
    let mut stage_planes = [[setup.plane(0.0, 0.0); 4]; TEX_UNITS];
    if let Some(tx) = textured {
        let [ta, tb] = tx.coords;
        for (out, stage) in stage_planes.iter_mut().zip(tx.texture.iter()) {
            let (ta, tb) = (ta[stage.unit()], tb[stage.unit()]);
            *out = [0, 1, 2, 3].map(|k| setup.plane(ta[k] * a.pos[3], tb[k] * b.pos[3]));
        }
    }
    let after_planes = textured.map(|tx| {
        let [sa, sb] = tx.secondary;
        let [fa, fb] = tx.fog.map_or([0.0; 2], |(_, f)| f);
        [
            setup.plane(sa[0] * a.pos[3], sb[0] * b.pos[3]),
            setup.plane(sa[1] * a.pos[3], sb[1] * b.pos[3]),
            setup.plane(sa[2] * a.pos[3], sb[2] * b.pos[3]),
            setup.plane(fa * a.pos[3], fb * b.pos[3]),
        ]
    });
    let st_at = |planes: &[AttrPlane; 4], t: f32| {
        let one_over_w = 1.0 / w_plane.at(t);
        let [s, tt, r, q] = planes.map(|p| p.at(t) * one_over_w);
        let rq = 1.0 / q;
        [s * rq, tt * rq, r * rq]
    };
    for row in cy0..=cy1 {
        let Some((span0, span1)) = row_span(&edges, row, cx0, cx1) else {
            continue;
        };
        let y = axis.row(row) as i32;
        // A y-major line's attributes are constant along a row.
        let row_attributes = (!setup.x_major).then(|| attributes(row as f32));
        for col in span0..=span1 {
            let (z, mut color) = row_attributes.unwrap_or_else(|| attributes(col as f32));
            if let Some(tx) = textured {
                // The attribute's parameter at GL pixel (px, py).
                let param = |px: i64, py: i64| {
                    if setup.x_major {
                        px as f32
                    } else {
                        axis.row(py) as f32
                    }
                };
                let mut texels = [[0.0; 4]; TEX_UNITS];
                for ((texel, stage), planes) in
                    texels.iter_mut().zip(tx.texture.iter()).zip(&stage_planes)
                {
                    let st = st_at(planes, param(col, i64::from(y)));
                    let quad = stage.needs_lod().then(|| {
                        stage
                            .quad(col, i64::from(y))
                            .map(|(qx, qy)| st_at(planes, param(qx, qy)))
                    });
                    *texel = stage.sample(st, quad.as_ref());
                }
                let texels = &texels[..tx.texture.len()];
                let t = param(col, i64::from(y));
                let one_over_w = 1.0 / w_plane.at(t);
                let [s0, s1, s2, f] = after_planes
                    .as_ref()
                    .map_or([0.0; 4], |p| p.map(|p| p.at(t) * one_over_w));
                let secondary = match shading {
                    Shading::Smooth => [s0, s1, s2, 0.0],
                    Shading::Flat => tx.secondary[1],
                };
                color = tx.shade(color, texels, secondary.map(clamp_unit), f);
            }
            fragments.fragment(&Fragment {
                x: col as i32,
                y,
                z,
                color,
            });
        }
    }
}

/// `try_setup_line`'s non-rectangular branch for the segment (x1, y1)→(x2, y2) in llvmpipe
/// space: the four corners in fixed point (pixel centres at integer multiples of 256) and
/// the adjusted direction for attribute gradients (one component is 0).
fn parallelogram(
    (x1, y1): (f32, f32),
    (x2, y2): (f32, f32),
    half_width: i64,
) -> ([i64; 4], [i64; 4], (f32, f32)) {
    let dx = x1 - x2;
    let dy = y1 - y2;
    let x1diff = x1 - x1.floor() - 0.5;
    let y1diff = y1 - y1.floor() - 0.5;
    let mut x2diff = x2 - x2.floor() - 0.5;
    let mut y2diff = y2 - y2.floor() - 0.5;
    // Offsets along the line added to the start and end points.
    let (mut off, mut off_end) = ((0.0f32, 0.0f32), (0.0f32, 0.0f32));

    if dx.abs() >= dy.abs() {
        // X-major.
        let dydx = dy / dx;
        if y2diff == -0.5 && dy < 0.0 {
            y2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(x1diff) == sign(-dx) {
            false
        } else if sign(-y1diff) != sign(dy) {
            true
        } else {
            let yintersect = (y1 - y1.floor()) + x1diff * dydx;
            yintersect < 1.0 && yintersect > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(x2diff) != sign(-dx) {
            false
        } else if sign(-y2diff) == sign(dy) {
            true
        } else {
            let yintersect = (y2 - y2.floor()) + x2diff * dydx;
            yintersect < 1.0 && yintersect > 0.0
        };
        let will_draw_start = sign(-x1diff) != sign(dx);
        let will_draw_end = sign(x2diff) == sign(-dx) || x2diff == 0.0;
        let grad_dx = dx * (1.0 + dydx * dydx);

        // The right-hand end point comes first in the parallelogram.
        let (p, q) = if dx < 0.0 {
            if will_draw_start != draw_start {
                off_end.0 = -x1diff - 0.5;
                off_end.1 = off_end.0 * dydx;
            }
            if will_draw_end != draw_end {
                off.0 = -x2diff - 0.5;
                off.1 = off.0 * dydx;
            }
            ((x2, y2), (x1, y1))
        } else {
            if will_draw_start != draw_start {
                off.0 = -x1diff + 0.5;
                off.1 = off.0 * dydx;
            }
            if will_draw_end != draw_end {
                off_end.0 = -x2diff + 0.5;
                off_end.1 = off_end.0 * dydx;
            }
            ((x1, y1), (x2, y2))
        };
        let (px, py) = (snap_line(p.0 + off.0 - 0.5), snap_line(p.1 + off.1 - 0.5));
        let (qx, qy) = (
            snap_line(q.0 + off_end.0 - 0.5),
            snap_line(q.1 + off_end.1 - 0.5),
        );
        (
            [px, qx, qx, px],
            [
                py - half_width,
                qy - half_width,
                qy + half_width,
                py + half_width,
            ],
            (grad_dx, 0.0),
        )
    } else {
        // Y-major.
        let dxdy = dx / dy;
        if x2diff == -0.5 && dx < 0.0 {
            x2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(-y1diff) == sign(dy) {
            false
        } else if sign(x1diff) != sign(-dx) {
            true
        } else {
            let xintersect = (x1 - x1.floor()) + y1diff * dxdy;
            xintersect < 1.0 && xintersect > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(-y2diff) != sign(dy) {
            false
        } else if sign(x2diff) == sign(-dx) {
            true
        } else {
            let xintersect = (x2 - x2.floor()) + y2diff * dxdy;
            (0.0..1.0).contains(&xintersect)
        };
        let will_draw_start = sign(y1diff) == sign(dy);
        let will_draw_end = sign(-y2diff) == sign(dy) || y2diff == 0.0;
        let grad_dy = dy * (1.0 + dxdy * dxdy);

        // The upper end point (smaller llvmpipe y) comes first.
        let (p, q) = if dy > 0.0 {
            if will_draw_start != draw_start {
                off_end.1 = -y1diff + 0.5;
                off_end.0 = off_end.1 * dxdy;
            }
            if will_draw_end != draw_end {
                off.1 = -y2diff + 0.5;
                off.0 = off.1 * dxdy;
            }
            ((x2, y2), (x1, y1))
        } else {
            if will_draw_start != draw_start {
                off.1 = -y1diff - 0.5;
                off.0 = off.1 * dxdy;
            }
            if will_draw_end != draw_end {
                off_end.1 = -y2diff - 0.5;
                off_end.0 = off_end.1 * dxdy;
            }
            ((x1, y1), (x2, y2))
        };
        let (px, py) = (snap_line(p.0 + off.0 - 0.5), snap_line(p.1 + off.1 - 0.5));
        let (qx, qy) = (
            snap_line(q.0 + off_end.0 - 0.5),
            snap_line(q.1 + off_end.1 - 0.5),
        );
        (
            [
                px - half_width,
                qx - half_width,
                qx + half_width,
                px + half_width,
            ],
            [py, qy, qy, py],
            (0.0, grad_dy),
        )
    }
}

/// The columns of `row` inside all edges, within `[lo, hi]`, or None when there are none.
/// Solves each edge function for x exactly in integers, so the cost is per row, not per
/// pixel of the bounding box.
fn row_span(
    edges: &[ParallelogramEdge; 4],
    row: i64,
    mut lo: i64,
    mut hi: i64,
) -> Option<(i64, i64)> {
    for e in edges {
        // Inside: base - dcdx·x > 0.
        let base = e.c + e.dcdy * row;
        match e.dcdx {
            0 if base <= 0 => return None,
            0 => {}
            d if d > 0 => hi = hi.min((base - 1).div_euclid(d)),
            d => lo = lo.max(-((base - 1).div_euclid(-d))),
        }
    }
    (lo <= hi).then_some((lo, hi))
}

#[cfg(test)]
pub(crate) mod tests;
