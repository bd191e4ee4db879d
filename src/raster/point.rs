//! Non-antialiased points, rasterized exactly as Mesa 22.3's llvmpipe does for GL's legacy
//! (non-sprite) points (`lp_setup_point.c`, the `legacy_points` branch): an axis-aligned
//! square of whole pixels, *not* "pixel centres inside a square of side `size`".
//! With GL_POINT_SPRITE on llvmpipe takes its other branch: see [`super::sprite`].
//!
//! - The size (after GL's clamp to at most 255) becomes a whole number of pixels `n`,
//!   rounding halves **down** and never below 1: 1.5 draws 1×1, 1.51 draws 2×2, 0.3 draws
//!   1×1, 2.5 draws 2×2.
//! - The centre is snapped to 1/256 pixel (`util_iround(256·coord)`, half away from zero),
//!   without the half-pixel shift that lines and triangles use.
//! - Odd `n`: the square is centred on the pixel that contains the snapped centre.
//!   Even `n`: on the pixel corner nearest to it. A centre exactly on a pixel edge belongs
//!   to the pixel on its right (x) and above it (GL y up); exactly halfway between corners,
//!   an even square moves right and up too. In GL window coordinates, with `s` the snapped
//!   coordinate in 1/256 pixels, the first column is `floor(s/256) − (n−1)/2` for odd `n`
//!   and `floor((s+128)/256) − n/2` for even `n`; rows follow the same formula (llvmpipe
//!   computes them in its y-down space with a −1/256 bottom-left adjustment, which mirrors
//!   back to this, up to snapping ties at odd multiples of 1/512).
//! - Every pixel of the square inside the clip rectangle is drawn, with the vertex's depth
//!   and colour. Under `GL_SMOOTH` llvmpipe still runs the colour through its perspective
//!   path, `(colour·(1/w))·(1/(1/w))`, which can differ from the colour by an ulp; that is
//!   reproduced.
//!
//! Agreement with Mesa 22.3.6 llvmpipe through OSMesa: identical pixels, colours and depths
//! for 16,460 points (sizes 0.1–33 including 1.5/1.51 and 2.5/2.51, at pixel centres,
//! corners, edges and 1/512 off them, random positions, smooth and flat, perspective 1/w).

use super::fixed::snap_line;
use super::line::{clamp_unit, Shading, Textured, MAX_COORD, MAX_WIDTH};
use super::{ClipRect, RasterVertex};
use crate::fragment::{Fragment, FragmentSink};
use crate::framebuffer::YAxis;
use crate::texture::UNITS as TEX_UNITS;

/// Rasterizes a point of size `size` (GL_POINT_SIZE, non-antialiased) as llvmpipe does, with
/// smooth-shading colour handling. See [`rasterize_point_shaded`].
pub fn rasterize_point(
    v: &RasterVertex,
    size: f32,
    clip: &ClipRect,
    fragments: &mut impl FragmentSink,
) {
    rasterize_point_shaded(v, size, Shading::Smooth, clip, fragments);
}

/// Rasterizes a point as llvmpipe does, handing `fragments` each covered pixel inside `clip`.
/// Nothing is drawn for non-finite positions or coordinates beyond ±2²¹ pixels.
pub fn rasterize_point_shaded(
    v: &RasterVertex,
    size: f32,
    shading: Shading,
    clip: &ClipRect,
    fragments: &mut impl FragmentSink,
) {
    // A GL window position, in a window-system buffer as high as the clip rectangle's
    // top.
    let axis = YAxis::window(clip.y1.max(0) as usize);
    let mut v = *v;
    v.pos[1] = axis.y(v.pos[1]);
    rasterize_point_textured(&v, size, shading, axis, clip, None, fragments)
}

/// [`rasterize_point_shaded`] with texturing: one texture coordinate for the whole
/// square (through llvmpipe's perspective path, then divided by q), magnified (its
/// derivatives are zero), through the texture environment. Unlike the plain forms it
/// takes `v` in llvmpipe's window along `axis`, and draws into GL's rows.
pub fn rasterize_point_textured(
    v: &RasterVertex,
    size: f32,
    shading: Shading,
    axis: YAxis,
    clip: &ClipRect,
    textured: Option<Textured<1>>,
    fragments: &mut impl FragmentSink,
) {
    if clip.x0 >= clip.x1 || clip.y0 >= clip.y1 {
        return;
    }
    let Some((x0, row0, n)) = square(v.pos[0], v.pos[1], size, axis.down) else {
        return;
    };
    // Clip in llvmpipe's rows.
    let (clip_y0, clip_y1) = axis.rows(clip.y0, clip.y1);
    let cx0 = x0.max(i64::from(clip.x0));
    let cx1 = (x0 + n - 1).min(i64::from(clip.x1) - 1);
    let cy0 = row0.max(clip_y0);
    let cy1 = (row0 + n - 1).min(clip_y1);
    if cx0 > cx1 || cy0 > cy1 {
        return;
    }
    let w = v.pos[3];
    let color = match shading {
        Shading::Smooth => {
            let one_over_w = 1.0 / w;
            v.color.map(|c| (c * w) * one_over_w)
        }
        Shading::Flat => v.color,
    };
    let z = clamp_unit(v.pos[2]);
    let color = match textured {
        Some(tx) => {
            let one_over_w = 1.0 / w;
            let mut texels = [[0.0; 4]; TEX_UNITS];
            for (texel, stage) in texels.iter_mut().zip(tx.texture.iter()) {
                let [s, t, r, q] = tx.coords[0][stage.unit()].map(|c| (c * w) * one_over_w);
                let rq = 1.0 / q;
                let st = [s * rq, t * rq, r * rq];
                *texel = stage.sample(st, Some(&[st; 3]));
            }
            let secondary = tx.secondary[0].map(|c| match shading {
                Shading::Smooth => (c * w) * one_over_w,
                Shading::Flat => c,
            });
            let fog = tx.fog.map_or(0.0, |(_, f)| (f[0] * w) * one_over_w);
            tx.shade(color, &texels[..tx.texture.len()], secondary, fog)
        }
        None => color,
    };
    for row in cy0..=cy1 {
        let y = axis.row(row) as i32;
        for x in cx0..=cx1 {
            fragments.fragment(&Fragment {
                x: x as i32,
                y,
                z,
                color,
            });
        }
    }
}

/// The square llvmpipe draws for a point at (x, y) in its own window space: the first
/// column and row and the side in pixels, or None for unusable positions.
fn square(x: f32, y: f32, size: f32, bottom_edge_rule: bool) -> Option<(i64, i64, i64)> {
    if !(x.is_finite() && y.is_finite() && x.abs() <= MAX_COORD && y.abs() <= MAX_COORD) {
        return None;
    }
    // Clamp as GL does (NaN behaves like llvmpipe's INT_MIN snap: the minimum, 1 pixel).
    let size = if size.is_nan() {
        0.0
    } else {
        size.clamp(0.0, MAX_WIDTH)
    };
    let fixed = (snap_line(size) + 127) & !255;
    let n = (fixed >> 8).max(1);
    // No half-pixel shift here; the -1 is the bottom-left rule's adjustment in y-down space.
    let sx = snap_line(x);
    let sy = snap_line(y) - i64::from(bottom_edge_rule);
    let first = |s: i64| {
        if n % 2 == 1 {
            (s >> 8) - (n - 1) / 2
        } else {
            ((s + 128) >> 8) - n / 2
        }
    };
    Some((first(sx), first(sy), n))
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // measured inputs: exact binary fractions, in full
mod tests {
    //! Expected pixels were measured in Mesa 22.3.6 llvmpipe exactly as for lines (see
    //! `line::tests`): one point per cleared 128×128 OSMesa frame, glOrtho(0,128,0,128,-1,1),
    //! colour and depth read back with glReadPixels.
    use super::*;
    use crate::raster::line::tests::{
        check_colour, check_coverage, for_each_hostile_point, vtx, ColourCase, CoverageCase,
        Prim::Points, CLIP,
    };

    /// Mesa-measured squares: sizes 1, 2, 3, 1.5, 1.51, 2.5, 0.25, 4 at pixel centres,
    /// corners, edges and 1/512 off them.
    #[rustfmt::skip]
    const POINT_COVERAGE: &[CoverageCase] = &[
    (
        Points,
        1.0,
        &[(10.5, 10.5)],
        &[
            (10, 10),
        ],
    ),
    (
        Points,
        1.0,
        &[(10.0, 10.0)],
        &[
            (10, 10),
        ],
    ),
    (
        Points,
        1.0,
        &[(10.25, 10.75)],
        &[
            (10, 10),
        ],
    ),
    (
        Points,
        1.0,
        &[(10.001953125, 10.001953125)],
        &[
            (10, 10),
        ],
    ),
    (
        Points,
        2.0,
        &[(10.5, 10.5)],
        &[
            (10, 10), (11, 10), (10, 11), (11, 11),
        ],
    ),
    (
        Points,
        2.0,
        &[(10.0, 10.0)],
        &[
            (9, 9), (10, 9), (9, 10), (10, 10),
        ],
    ),
    (
        Points,
        2.0,
        &[(10.25, 10.75)],
        &[
            (9, 10), (10, 10), (9, 11), (10, 11),
        ],
    ),
    (
        Points,
        2.0,
        &[(10.498046875, 10.501953125)],
        &[
            (10, 10), (11, 10), (10, 11), (11, 11),
        ],
    ),
    (
        Points,
        3.0,
        &[(10.5, 10.5)],
        &[
            (9, 9), (10, 9), (11, 9), (9, 10), (10, 10), (11, 10), (9, 11), (10, 11), (11, 11),
        ],
    ),
    (
        Points,
        3.0,
        &[(10.0, 10.0)],
        &[
            (9, 9), (10, 9), (11, 9), (9, 10), (10, 10), (11, 10), (9, 11), (10, 11), (11, 11),
        ],
    ),
    (
        Points,
        3.0,
        &[(10.75, 10.25)],
        &[
            (9, 9), (10, 9), (11, 9), (9, 10), (10, 10), (11, 10), (9, 11), (10, 11), (11, 11),
        ],
    ),
    (
        Points,
        1.5,
        &[(10.5, 10.5)],
        &[
            (10, 10),
        ],
    ),
    (
        Points,
        1.51,
        &[(10.5, 10.5)],
        &[
            (10, 10), (11, 10), (10, 11), (11, 11),
        ],
    ),
    (
        Points,
        2.5,
        &[(10.0, 10.0)],
        &[
            (9, 9), (10, 9), (9, 10), (10, 10),
        ],
    ),
    (
        Points,
        0.25,
        &[(10.5, 10.5)],
        &[
            (10, 10),
        ],
    ),
    (
        Points,
        4.0,
        &[(10.25, 10.25)],
        &[
            (8, 8), (9, 8), (10, 8), (11, 8), (8, 9), (9, 9), (10, 9), (11, 9), (8, 10),
            (9, 10), (10, 10), (11, 10), (8, 11), (9, 11), (10, 11), (11, 11),
        ],
    ),
    ];

    /// Mesa-measured colour and depth of smooth-shaded points under perspective 1/w.
    #[rustfmt::skip]
    const POINT_COLOUR: &[ColourCase] = &[
    (
        1.0,
        Shading::Smooth,
        &[
            vtx([10.5, 10.5, 0.25, 0.25], [0.5, 0.25, 1.0, 0.5]),
        ],
        &[
            (10, 10, [128, 64, 255, 128], 4194304),
        ],
    ),
    (
        1.0,
        Shading::Smooth,
        &[
            vtx([10.5, 10.5, 0.75, 0.3333333333333333], [0.5, 0.2, 0.7, 0.1]),
        ],
        &[
            (10, 10, [128, 51, 178, 26], 12582911),
        ],
    ),
    ];

    #[test]
    fn coverage_matches_mesa() {
        check_coverage(POINT_COVERAGE);
    }

    #[test]
    fn colour_and_depth_match_mesa() {
        check_colour(POINT_COLOUR);
    }

    #[test]
    fn size_rounds_half_down_to_whole_pixels() {
        for (size, side) in [
            (0.1, 1),
            (1.5, 1),
            (1.51, 2),
            (2.5, 2),
            (2.51, 3),
            (1e9, 255),
        ] {
            let mut n = 0;
            let v = vtx([64.0, 64.0, 0.5, 1.0], [1.0; 4]);
            let big = ClipRect {
                x0: -200,
                y0: -200,
                x1: 400,
                y1: 400,
            };
            rasterize_point(&v, size, &big, &mut |_: &Fragment| n += 1);
            assert_eq!(n, side * side, "size {size}");
        }
    }

    #[test]
    fn hostile_input_neither_panics_nor_hangs() {
        for_each_hostile_point(|v, size, mut inside| rasterize_point(v, size, &CLIP, &mut inside));
    }
}
