//! Point sprites (ARB_point_sprite: GL_POINT_SPRITE on), rasterized as Mesa 22.3's llvmpipe
//! does (`lp_setup_point.c` without `legacy_points`, which the state tracker sets by
//! `point_quad_rasterization` whenever sprites are on; llvmpipe never hands points to the
//! draw module's wide-point stage). Unlike legacy points ([`super::point`]) the square
//! is not made of whole pixels:
//!
//! - Size: clamped to at most 255, then `w = max(256, util_iround(256·size))` in 1/256
//!   pixel (so 2.5 is 2.5 pixels wide, anything below 1 is 1); NaN is 1.
//! - Square: in llvmpipe's y-down window, `x0 = util_iround(256·(x − ½)) − w/2` (C's
//!   integer halving), `x1 = x0 + w`, and the same for y, from the centre as the draw
//!   module computes it (`ViewportTransform::gallium`).
//! - Coverage: four edges like a triangle's, at pixel centres: column c is in when
//!   `x0 ≤ 256·c < x1`, llvmpipe row r when `y0 < 256·r ≤ y1` (left and GL-bottom edges
//!   drawn, right and top not: the triangle tie rule).
//! - Clipping: to the scissor rectangle and the framebuffer, and with sizes per vertex
//!   (distance attenuation) to the viewport's pixels too (measured; the caller narrows
//!   `clip`), except that a sprite whose bottom such a rectangle cuts also draws the row
//!   just below it where llvmpipe's rasterizer looks ([`draws_row_below`]).
//! - Attributes: colour, depth, fog, the secondary colour and the coordinates of units
//!   without GL_COORD_REPLACE are the vertex's, as for legacy points. A unit with
//!   GL_COORD_REPLACE gets planes (`texcoord_coef`): `ds/dx = dt/dy = 256/w` (f32),
//!   `s0 = ½ − ds/dx·(x − ½)` and `t0 = ½ − dt/dy·(y − ½)` (the subtraction in double,
//!   stored as f32), r = 0, q = 1; all premultiplied by 1/w_clip as perspective inputs
//!   are, evaluated at the pixel as `fma(dady, row, fma(dadx, column, a0))`, divided by
//!   the interpolated w and then by q, as triangles' coordinates are. The origin is
//!   GL_UPPER_LEFT (OSMesa's buffers are y-down, so llvmpipe's `sprite_coord_mode` is
//!   upper-left and t grows downwards); GL 2.0's GL_POINT_SPRITE_COORD_ORIGIN does not
//!   exist below 2.0. The level of detail comes from the pixel's 2×2 quad, as for
//!   triangles.
//!
//! Agreement with Mesa 22.3.6 llvmpipe through OSMesa: identical pixels for the ~1,000
//! sprites of the scenes `point_sprite`, `point_sprite_more` and `point_sprite_scissor`
//! (sizes 0.25–300 at centres, edges, corners and random positions, every texture
//! environment, both filters, mipmaps, multitexture, perspective, scissor rectangles).

use super::fixed::snap_line;
use super::line::{clamp_unit, fused_mul_add, Shading, Textured, MAX_WIDTH};
use super::{ClipRect, RasterVertex};
use crate::fragment::texture::{Coords, Texturing};
use crate::fragment::{Fragment, FragmentSink};
use crate::framebuffer::YAxis;
use crate::texture::UNITS as TEX_UNITS;

/// What a sprite needs besides a legacy point's inputs.
#[derive(Clone, Copy, Debug)]
pub struct Sprite {
    /// The centre in llvmpipe's window (as the draw module computes it).
    pub centre: [f32; 2],
    /// llvmpipe's y axis in the framebuffer.
    pub axis: YAxis,
    /// The texture units with GL_COORD_REPLACE, one bit each.
    pub replace: u8,
}

/// A replaced coordinate's plane in llvmpipe's window: `a0 + dadx·column + dady·row`,
/// premultiplied by 1/w_clip.
#[derive(Clone, Copy, Debug)]
struct Plane {
    a0: f32,
    dadx: f32,
    dady: f32,
}

impl Plane {
    #[inline]
    fn at(&self, column: f32, row: f32) -> f32 {
        fused_mul_add(self.dady, row, fused_mul_add(self.dadx, column, self.a0))
    }
}

/// The s and t planes of a replaced unit and what divides them.
#[derive(Clone, Copy, Debug)]
struct SpriteCoords {
    s: Plane,
    t: Plane,
    /// 1/w (the interpolated position w is the vertex's).
    oow: f32,
    /// 1/q, q being w·(1/w).
    rq: f32,
}

impl SpriteCoords {
    /// `texcoord_coef` for a sprite `fixed_width`/256 pixels wide centred at `centre`
    /// (llvmpipe's window), with `w` the vertex's 1/w_clip. GL's upper-left origin is
    /// llvmpipe's `sprite_coord_mode` upper left in a y-down window; in a y-up object
    /// the state tracker makes it lower left, which negates t's slope.
    fn new(centre: [f32; 2], fixed_width: i64, w: f32, axis: YAxis) -> Self {
        let d = 256.0 / fixed_width as f32;
        let dt = if axis.down { d } else { -d };
        let (x0, y0) = (centre[0] - 0.5, centre[1] - 0.5);
        // `0.5 - (dadx * x0 + dady * y0)`: f32 products and sum, a double subtraction.
        let a0 = |sum: f32| (0.5 - f64::from(sum)) as f32;
        let s = Plane {
            a0: a0(d * x0 + 0.0 * y0) * w,
            dadx: d * w,
            dady: 0.0 * w,
        };
        let t = Plane {
            a0: a0(0.0 * x0 + dt * y0) * w,
            dadx: 0.0 * w,
            dady: dt * w,
        };
        let oow = 1.0 / w;
        SpriteCoords {
            s,
            t,
            oow,
            rq: 1.0 / (w * oow),
        }
    }

    /// (s, t, r) at llvmpipe's pixel (column, row).
    #[inline]
    fn at(&self, column: i64, row: i64) -> Coords {
        let (x, y) = (column as f32, row as f32);
        let s = self.s.at(x, y) * self.oow;
        let t = self.t.at(x, y) * self.oow;
        [s * self.rq, t * self.rq, 0.0]
    }
}

/// The sprite's side in 1/256 pixel (`fixed_width`).
fn fixed_width(size: f32) -> i64 {
    let size = if size.is_nan() {
        0.0
    } else {
        size.min(MAX_WIDTH)
    };
    snap_line(size).max(256)
}

/// The pixels of a sprite before clipping, in llvmpipe's window.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Square {
    /// The first and last column and row (inclusive) whose centres the edges take.
    columns: [i64; 2],
    rows: [i64; 2],
    /// llvmpipe's bounding box (x0, y0, x1, y1, inclusive), which bins the sprite and
    /// may start a column or row earlier than the edges.
    bbox: [i64; 4],
}

/// The [`Square`] of a sprite `fixed_width`/256 pixels wide at `centre`, or None for
/// unusable centres; `bottom_edge_rule` in a y-down window, the top-left rule else.
fn square(centre: [f32; 2], fixed_width: i64, bottom_edge_rule: bool) -> Option<Square> {
    if !centre
        .iter()
        .all(|c| c.is_finite() && c.abs() <= super::line::MAX_COORD)
    {
        return None;
    }
    let x0 = snap_line(centre[0] - 0.5) - fixed_width / 2;
    let y0 = snap_line(centre[1] - 0.5) - fixed_width / 2;
    let (x1, y1) = (x0 + fixed_width, y0 + fixed_width);
    if !bottom_edge_rule {
        // x0 ≤ 256·c < x1 and y0 ≤ 256·r < y1.
        let columns = [(x0 + 255) >> 8, ((x1 + 255) >> 8) - 1];
        let rows = [(y0 + 255) >> 8, ((y1 + 255) >> 8) - 1];
        return Some(Square {
            columns,
            rows,
            bbox: [x0 >> 8, y0 >> 8, columns[1], rows[1]],
        });
    }
    // x0 ≤ 256·c < x1; y0 < 256·r ≤ y1 (the bottom-left rule's +1 on the last rows).
    Some(Square {
        columns: [(x0 + 255) >> 8, ((x1 + 255) >> 8) - 1],
        rows: [(y0 >> 8) + 1, y1 >> 8],
        bbox: [
            x0 >> 8,
            (y0 + 1) >> 8,
            ((x1 + 255) >> 8) - 1,
            ((y1 + 256) >> 8) - 1,
        ],
    })
}

/// The largest power of two not above `n` (0 for 0), as llvmpipe's `floor_pot`.
fn floor_pot(n: i64) -> i64 {
    if n <= 0 {
        0
    } else {
        1 << (63 - n.leading_zeros())
    }
}

/// Whether llvmpipe also draws the row below `bbox` (its bounding box clipped to the
/// scissor rectangle and framebuffer, in its window), which it does when that clip cut
/// the sprite's bottom: `lp_setup_point.c` moves the bottom edge to the clip and then
/// adds the bottom-left rule's +1, so the row just outside passes the edge test. It is
/// drawn where the rasterizer looks: in the 64×64 tile of the box's last row, and for a
/// box binned as one 16×16 block (`lp_setup_bin_triangle`: one tile, an extent below 16
/// from its 4-aligned corner) only inside that block.
fn draws_row_below(bbox: [i64; 4]) -> bool {
    let [x0, y0, x1, y1] = bbox;
    let below = y1 + 1;
    if below >> 6 != y1 >> 6 {
        return false;
    }
    let one_tile = floor_pot((x0 ^ x1) | (y0 ^ y1)) < 64;
    let block = floor_pot((x1 - (x0 & !3)) | (y1 - (y0 & !3))) < 16;
    if one_tile && block {
        let top = (y0 & 63 & !3).min(48);
        return (below & 63) < top + 16;
    }
    true
}

/// The texel of `texture` at GL window pixel (x, y), `at(column, row)` giving the
/// coordinates at llvmpipe's pixels; the level of detail from the pixel's 2×2 quad.
fn sprite_texel(texture: &Texturing, x: i64, y: i64, at: impl Fn(i64, i64) -> Coords) -> [f32; 4] {
    let axis = texture.y_axis();
    let coords = |(x, y): (i64, i64)| at(x, axis.row(y));
    let st = coords((x, y));
    if !texture.needs_lod() {
        return texture.sample(st, None);
    }
    let corners = texture.quad(x, y);
    let quad = corners.map(coords);
    if texture.needs_vector() {
        // The quad beside it in llvmpipe's 4×2 vector.
        let partner = corners.map(|(x, y)| coords((x ^ 2, y)));
        return texture.sample_in_vector(st, &quad, &partner);
    }
    texture.sample(st, Some(&quad))
}

/// Rasterizes a point sprite of size `size` centred at `v` (its depth, colour and 1/w;
/// the position is `sprite.centre`), handing `fragments` each covered pixel inside `clip`.
/// Nothing is drawn for non-finite centres or centres beyond ±2²¹ pixels.
pub fn rasterize_sprite(
    v: &RasterVertex,
    size: f32,
    shading: Shading,
    sprite: &Sprite,
    clip: &ClipRect,
    textured: Option<Textured<1>>,
    fragments: &mut impl FragmentSink,
) {
    if clip.x0 >= clip.x1 || clip.y0 >= clip.y1 {
        return;
    }
    let fixed_width = fixed_width(size);
    let axis = sprite.axis;
    let Some(square) = square(sprite.centre, fixed_width, axis.down) else {
        return;
    };
    // The clip rectangle in llvmpipe's window (inclusive).
    let (clip_y0, clip_y1) = axis.rows(clip.y0, clip.y1);
    let region = [i64::from(clip.x0), clip_y0, i64::from(clip.x1) - 1, clip_y1];
    let [bx0, by0, bx1, by1] = square.bbox;
    let bbox = [
        bx0.max(region[0]),
        by0.max(region[1]),
        bx1.min(region[2]),
        by1.min(region[3]),
    ];
    if bbox[0] > bbox[2] || bbox[1] > bbox[3] {
        return;
    }
    let [cx0, cx1] = [
        square.columns[0].max(bbox[0]),
        square.columns[1].min(bbox[2]),
    ];
    let cy0 = square.rows[0].max(bbox[1]);
    let mut cy1 = square.rows[1].min(bbox[3]);
    // (Measured in y-down windows only: objects draw the square as the edges say.)
    let last_row = i64::from(axis.height) - 1;
    if axis.down && square.rows[1] > bbox[3] && region[3] < last_row && draws_row_below(bbox) {
        cy1 += 1;
    }
    if cx0 > cx1 || cy0 > cy1 {
        return;
    }
    let w = v.pos[3];
    let one_over_w = 1.0 / w;
    let perspective = |c: f32| (c * w) * one_over_w;
    let color = match shading {
        Shading::Smooth => v.color.map(perspective),
        Shading::Flat => v.color,
    };
    let z = clamp_unit(v.pos[2]);
    let fragment = |x: i64, row: i64, color: [f32; 4]| Fragment {
        x: x as i32,
        y: axis.row(row) as i32,
        z,
        color,
    };
    let Some(tx) = textured else {
        for row in cy0..=cy1 {
            for x in cx0..=cx1 {
                fragments.fragment(&fragment(x, row, color));
            }
        }
        return;
    };
    let replaced = SpriteCoords::new(sprite.centre, fixed_width, w, axis);
    // The other units' coordinates are the vertex's, constant over the square.
    let constant: [Coords; TEX_UNITS] = std::array::from_fn(|unit| {
        let [s, t, r, q] = tx.coords[0][unit].map(perspective);
        let rq = 1.0 / q;
        [s * rq, t * rq, r * rq]
    });
    let secondary = tx.secondary[0].map(|c| match shading {
        Shading::Smooth => perspective(c),
        Shading::Flat => c,
    });
    let fog = tx.fog.map_or(0.0, |(_, f)| perspective(f[0]));
    let stages = tx.texture.len();
    for row in cy0..=cy1 {
        let y = axis.row(row);
        for x in cx0..=cx1 {
            let mut texels = [[0.0; 4]; TEX_UNITS];
            for (texel, stage) in texels.iter_mut().zip(tx.texture.iter()) {
                let unit = stage.unit();
                *texel = if sprite.replace & 1 << unit != 0 {
                    sprite_texel(stage, x, y, |c, r| replaced.at(c, r))
                } else {
                    let st = constant[unit];
                    stage.sample(st, Some(&[st; 3]))
                };
            }
            let shaded = tx.shade(color, &texels[..stages], secondary, fog);
            fragments.fragment(&fragment(x, row, shaded));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::line::tests::{for_each_hostile_point, CLIP};

    /// The covered (column, llvmpipe row) ranges of a sprite.
    fn cover(x: f32, y: f32, size: f32) -> ([i64; 2], [i64; 2]) {
        let s = square([x, y], fixed_width(size), true).unwrap();
        (s.columns, s.rows)
    }

    #[test]
    fn in_an_object_ties_go_to_the_smaller_row() {
        // The top-left rule in llvmpipe's y-up window of an object: a size-2 sprite at a
        // centre draws rows 19 and 20 (a window's bottom-left rule: 20 and 21).
        let s = square([10.5, 20.5], fixed_width(2.0), false).unwrap();
        assert_eq!((s.columns, s.rows), ([9, 10], [19, 20]));
        let t = SpriteCoords::new([10.0, 20.0], 1024, 1.0, YAxis::object(64));
        // t runs down the screen: GL's upper-left origin, llvmpipe's lower left there.
        assert_eq!(t.at(8, 21), [0.125, 0.125, 0.0]);
    }

    #[test]
    fn whole_pixel_sprites_cover_the_centres_inside() {
        // Size 1 at a pixel centre: that pixel alone.
        assert_eq!(cover(10.5, 20.5, 1.0), ([10, 10], [20, 20]));
        // Size 2 centred on a corner: the four pixels around it.
        assert_eq!(cover(10.0, 20.0, 2.0), ([9, 10], [19, 20]));
        // Size 2 at a centre: the centres 1 away lie on the edges; left and (in GL)
        // bottom ones, i.e. llvmpipe's larger row, are drawn.
        assert_eq!(cover(10.5, 20.5, 2.0), ([9, 10], [20, 21]));
        // Size 3 at a centre: 3×3.
        assert_eq!(cover(10.5, 20.5, 3.0), ([9, 11], [19, 21]));
    }

    #[test]
    fn fractional_sizes_are_not_rounded() {
        // 2.5 wide at a centre: x0 = 2560 − 320, x1 = 2560 + 320: columns 9..=11.
        assert_eq!(cover(10.5, 20.5, 2.5), ([9, 11], [19, 21]));
        // Below one pixel: one pixel wide.
        assert_eq!(cover(10.5, 20.5, 0.25), ([10, 10], [20, 20]));
        assert_eq!(fixed_width(f32::NAN), 256);
        assert_eq!(fixed_width(1e9), 255 * 256);
        assert_eq!(fixed_width(1.5), 384);
    }

    #[test]
    fn a_scissor_cutting_the_bottom_lets_one_more_row_through_where_llvmpipe_looks() {
        // Measured (point_sprite_more): a 255-pixel sprite cut by a scissor rectangle's
        // bottom edge in the middle of a tile draws the row below it too.
        assert!(draws_row_below([103, 0, 357, 89]));
        // Not when that row starts the next tile.
        assert!(!draws_row_below([103, 0, 357, 63]));
        // A box binned as one 16×16 block: only inside the block.
        assert!(draws_row_below([20, 4, 30, 14]));
        assert!(!draws_row_below([20, 4, 30, 19]));
        assert!(!draws_row_below([20, 8, 22, 23]));
        assert_eq!(floor_pot(0), 0);
        assert_eq!(floor_pot(17), 16);
    }

    #[test]
    fn replaced_coordinates_span_the_square() {
        // A 4-pixel sprite at (10, 20): s at column 8 (centre 8.5) is 1/8, at 11 7/8.
        let c = SpriteCoords::new([10.0, 20.0], 1024, 1.0, YAxis::window(64));
        assert_eq!(c.at(8, 18), [0.125, 0.125, 0.0]);
        assert_eq!(c.at(11, 21), [0.875, 0.875, 0.0]);
        // Perspective: premultiplied by 1/w and divided again.
        let p = SpriteCoords::new([10.0, 20.0], 1024, 0.5, YAxis::window(64));
        assert_eq!(p.at(9, 19), [0.375, 0.375, 0.0]);
    }

    #[test]
    fn hostile_input_neither_panics_nor_hangs() {
        for_each_hostile_point(|v, size, mut inside| {
            let sprite = Sprite {
                centre: [v.pos[0], v.pos[1]],
                axis: YAxis::window(CLIP.y1 as usize),
                replace: 1,
            };
            rasterize_sprite(v, size, Shading::Smooth, &sprite, &CLIP, None, &mut inside);
        });
    }
}
