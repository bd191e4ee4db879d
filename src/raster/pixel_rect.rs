//! Pixel rectangles' rasterization (GL 1.5 §3.6.5, §3.7): which window pixels an image
//! at the raster position covers, at pixel zoom ±1 ([`Run`]) or any other factor (the
//! two triangles of llvmpipe's quad, [`quad`]), and the image rows they show
//! ([`RowCache`]). glBitmap, glDrawPixels and glCopyPixels themselves, and how Mesa
//! places them, are `state::pixel_rect`'s.

mod quad;

use crate::framebuffer::YAxis;
use crate::raster::ClipRect;

/// The raster z after Mesa's round trip through clip space and its quad's viewport.
pub fn quad_depth(z: f32) -> f32 {
    (z * 2.0 - 1.0) * 0.5 + 0.5
}

/// The window pixels along one axis that an image of `count` pixels at integer `origin`
/// covers at a factor of +1 or −1 (`mirror`), clipped to `lo..hi`: pixel p shows image
/// index `p − origin`, or `origin − 1 − p` mirrored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Run {
    first: i64,
    end: i64,
    origin: i64,
    mirror: bool,
}

impl Run {
    pub fn new(origin: i64, mirror: bool, count: usize, lo: i32, hi: i32) -> Run {
        let count = i64::try_from(count).unwrap_or(i64::MAX);
        let (a, b) = if mirror {
            (origin.saturating_sub(count), origin)
        } else {
            (origin, origin.saturating_add(count))
        };
        Run {
            first: a.max(lo.into()),
            end: b.min(hi.into()),
            origin,
            mirror,
        }
    }

    #[inline]
    fn index(&self, p: i64) -> usize {
        (if self.mirror {
            self.origin - 1 - p
        } else {
            p - self.origin
        }) as usize
    }

    pub fn pixels(&self) -> impl Iterator<Item = (i32, usize)> + '_ {
        (self.first..self.end).map(|p| (p as i32, self.index(p)))
    }
}

/// Where an image's pixels land in the window.
pub enum Coverage {
    /// Factors ±1: one run per axis.
    Grid { columns: Run, rows: Run },
    /// Other factors: llvmpipe's triangles, and whether their rows land mirrored (see
    /// [`Coverage::new`]) in a framebuffer that many rows high.
    Quad {
        triangles: Vec<quad::Triangle>,
        mirrored: Option<i32>,
    },
}

impl Coverage {
    /// The coverage of a `size` image at `origin` zoomed by `zoom` in a framebuffer
    /// `width` wide along `axis`. Mesa's `draw_textured_quad` places its quad in a
    /// y-down window whatever the buffer (its viewport is always inverted and its
    /// rasterizer always has `bottom_edge_rule`); into a y-up object it mirrors the
    /// position first (`y' = H − (int)(y + height·zoom_y)`) and the texture, so the
    /// quad is the window's for y' and its rows land mirrored.
    pub fn new(
        (width, axis): (usize, YAxis),
        origin: [i32; 2],
        zoom: [f32; 2],
        size: [usize; 2],
        z: f32,
        clip: &ClipRect,
        flip_t: bool,
    ) -> Self {
        if zoom[0].abs() == 1.0 && zoom[1].abs() == 1.0 {
            return Coverage::Grid {
                columns: Run::new(origin[0].into(), zoom[0] < 0.0, size[0], clip.x0, clip.x1),
                rows: Run::new(origin[1].into(), zoom[1] < 0.0, size[1], clip.y0, clip.y1),
            };
        }
        let height = axis.height;
        // `flip_t`: the texture's rows run top-down (glCopyPixels from a y-down buffer),
        // which is also Mesa's `invertTex` before the mirroring.
        let (origin_y, invert_t, mirrored) = if axis.down {
            (origin[1], flip_t, None)
        } else {
            let top = (origin[1] as f32 + size[1] as f32 * zoom[1]) as i32;
            (height.saturating_sub(top), !flip_t, Some(height))
        };
        let triangles = quad::triangles(
            (width, height.max(0) as usize),
            (origin[0], origin_y),
            zoom,
            (size[0], size[1]),
            z,
            (invert_t, flip_t),
        );
        Coverage::Quad {
            triangles,
            mirrored,
        }
    }

    /// Hands `emit(x, y, value)` each covered window pixel inside `clip` (a framebuffer
    /// `height` rows high) with the value of the image pixel it shows, `fill(j, row)`
    /// unpacking image rows on demand.
    pub fn draw<T: Clone + Default>(
        &self,
        clip: &ClipRect,
        height: usize,
        size: [usize; 2],
        mut fill: impl FnMut(usize, &mut [T]),
        mut emit: impl FnMut(i32, i32, &T),
    ) {
        match self {
            Coverage::Grid { columns, rows } => {
                let mut row = vec![T::default(); size[0]];
                for (y, j) in rows.pixels() {
                    fill(j, &mut row);
                    for (x, i) in columns.pixels() {
                        emit(x, y, &row[i]);
                    }
                }
            }
            Coverage::Quad {
                triangles,
                mirrored,
            } => {
                let mut cache = RowCache::new(size[0]);
                let dims = (size[0], size[1]);
                // The window rows the triangles are computed in, and back.
                let row = |y: i32| match mirrored {
                    Some(h) => h - 1 - y,
                    None => y,
                };
                let clip = match mirrored {
                    Some(h) => ClipRect {
                        y0: h - clip.y1,
                        y1: h - clip.y0,
                        ..*clip
                    },
                    None => *clip,
                };
                for t in triangles {
                    t.for_each_span(&clip, height, dims, |span| {
                        let y = row(span.y);
                        if let (Some(columns), Some(j)) = (span.columns, span.row) {
                            let pixels = cache.get(j, &mut fill);
                            for (x, &i) in (span.x0..=span.x1).zip(columns) {
                                emit(x, y, &pixels[i]);
                            }
                        } else {
                            for x in span.x0..=span.x1 {
                                let (i, j) = span.texel(x, dims);
                                emit(x, y, &cache.get(j, &mut fill)[i]);
                            }
                        }
                    });
                }
            }
        }
    }
}

/// The last two image rows unpacked: zoomed images visit rows in runs, and a window row
/// may alternate between two image rows where llvmpipe's triangles meet.
pub struct RowCache<T> {
    rows: [(Option<usize>, Vec<T>); 2],
    next: usize,
}

impl<T: Clone + Default> RowCache<T> {
    pub fn new(width: usize) -> Self {
        RowCache {
            rows: std::array::from_fn(|_| (None, vec![T::default(); width])),
            next: 0,
        }
    }

    pub fn get(&mut self, j: usize, fill: &mut impl FnMut(usize, &mut [T])) -> &[T] {
        let slot = match self.rows.iter().position(|(row, _)| *row == Some(j)) {
            Some(slot) => slot,
            None => {
                let slot = self.next;
                self.next ^= 1;
                fill(j, &mut self.rows[slot].1);
                self.rows[slot].0 = Some(j);
                slot
            }
        };
        &self.rows[slot].1
    }
}

/// A stored depth value as the float llvmpipe samples from Mesa's depth texture:
/// `z · (1/(2^bits − 1))` in f32 (a product with the rounded reciprocal, not a
/// quotient: it differs from `z / (2^bits − 1)` for some 24-bit values); a float
/// buffer's float as stored.
pub fn depth_texel(z: u32, bits: u32) -> f32 {
    if bits == crate::framebuffer::FLOAT_DEPTH {
        return crate::framebuffer::float_depth(z);
    }
    let max = crate::framebuffer::max_depth_value(bits);
    z as f32 * (1.0 / max as f32)
}

/// The rectangle (x, y, w, h) clipped to `bounds`; None when nothing is left.
pub fn clip_rect(x: i32, y: i32, w: i32, h: i32, bounds: &ClipRect) -> Option<ClipRect> {
    let r = ClipRect {
        x0: x,
        y0: y,
        x1: x.saturating_add(w),
        y1: y.saturating_add(h),
    }
    .intersect(*bounds);
    (!r.is_empty()).then_some(r)
}

/// `r` moved by (dx, dy), saturating at the i32 range.
pub fn shift(r: &ClipRect, dx: i64, dy: i64) -> ClipRect {
    let s = |v: i32, d: i64| (i64::from(v) + d).clamp(i32::MIN.into(), i32::MAX.into()) as i32;
    ClipRect {
        x0: s(r.x0, dx),
        y0: s(r.y0, dy),
        x1: s(r.x1, dx),
        y1: s(r.y1, dy),
    }
}

/// `_mesa_regions_overlap` for two non-empty rectangles.
pub fn overlap(a: &ClipRect, b: &ClipRect) -> bool {
    a.x0.max(b.x0) < a.x1.min(b.x1) && a.y0.max(b.y0) < a.y1.min(b.y1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(origin: i64, mirror: bool, count: usize, lo: i32, hi: i32) -> Vec<(i32, usize)> {
        Run::new(origin, mirror, count, lo, hi).pixels().collect()
    }

    #[test]
    fn runs_clip_and_mirror() {
        assert_eq!(run(3, false, 3, 0, 100), [(3, 0), (4, 1), (5, 2)]);
        assert_eq!(run(-1, false, 3, 0, 100), [(0, 1), (1, 2)]);
        assert!(run(5, false, 3, 0, 5).is_empty());
        assert_eq!(run(10, true, 2, 0, 100), [(8, 1), (9, 0)]);
        assert_eq!(run(1, true, 3, 0, 100), [(0, 0)]);
        assert!(run(i64::MAX, false, usize::MAX, 0, 10).is_empty());
    }

    #[test]
    fn raster_depth_round_trip() {
        assert_eq!(quad_depth(0.5), 0.5);
        assert_eq!(quad_depth(1.0), 1.0);
        assert_eq!(quad_depth(0.0), 0.0);
    }
}
