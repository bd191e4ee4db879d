//! Which image pixel each window pixel shows in a zoomed glDrawPixels, the way Mesa 22.3
//! llvmpipe decides it. Mesa draws the image as a texture on a quad (`draw_textured_quad`
//! in `st_cb_drawpixels.c`, nearest filtering) and with factors like 0.5 or 1.5 many pixel
//! centres fall exactly on texel boundaries, where the spec's rule (the texel whose
//! zoomed rectangle holds the centre) and llvmpipe part ways according to the rounding
//! of every step. So this module redoes those steps in f32, in the same order:
//!
//! 1. the quad's corners in clip space (`x / fb_width * 2 - 1`) and window space
//!    (`fma(clip, width / 2, width / 2)`, y flipped: gallium's window y runs down), the
//!    texture coordinates (0..1, t = 0 at the image's first row);
//! 2. if no corner is outside the view volume, the triangle fan (0 1 2) (0 2 3) as is;
//!    otherwise the draw module's clipper on the triangles (0 1 2) (0 2 3): each plane
//!    in turn, new vertices by `out + t·(in − out)` and a C viewport transform (no fma),
//!    the clipped polygon emitted as triangles (i−1, i, 0);
//! 3. llvmpipe's triangle setup: vertices snapped to 1/256 for coverage (left and
//!    bottom edges included), a triangle of negative area reordered (1 0 2), and the
//!    plane coefficients of `lp_state_setup.c` (`dadx = da01·dy20/area − da20·dy01/area`,
//!    `a0 = a_0 − (dadx·(x_0 − ½) + dady·(y_0 − ½))`);
//! 4. per pixel `fma(dady, y, fma(dadx, x, a0))` at the pixel's integer coordinates, times
//!    the texture size, truncated and clamped to the texture.
//!
//! Measured: the texel chosen for every pixel matched Mesa in 330 scenes (framebuffers of
//! 64x64, 100x75 and 37x53; zooms from −5 to 5 including 0.5, 1.5, 1/3, −0.7; images
//! partly off screen), where the spec's rule missed in 60% of the scenes with a factor
//! other than ±1 or an integer.

use crate::raster::fixed::{snap, Edge};
use crate::raster::ClipRect;

#[derive(Clone, Copy, Debug)]
struct Vertex {
    clip: [f32; 4],
    /// Window position in gallium's convention (y down from the top row).
    win: [f32; 2],
    /// Texture coordinates s, t in [0, 1].
    st: [f32; 2],
}

/// The draw module's view-volume planes, in its order: x ≤ w, x ≥ −w, y ≤ w, y ≥ −w, then
/// near and far.
const PLANES: [[f32; 4]; 6] = [
    [-1.0, 0.0, 0.0, 1.0],
    [1.0, 0.0, 0.0, 1.0],
    [0.0, -1.0, 0.0, 1.0],
    [0.0, 1.0, 0.0, 1.0],
    [0.0, 0.0, 1.0, 1.0],
    [0.0, 0.0, -1.0, 1.0],
];

fn dot4(a: &[f32; 4], p: &[f32; 4]) -> f32 {
    a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + a[3] * p[3]
}

fn clip_mask(v: &Vertex) -> u32 {
    (0..PLANES.len()).fold(0, |mask, i| {
        if dot4(&v.clip, &PLANES[i]) < 0.0 {
            mask | 1 << i
        } else {
            mask
        }
    })
}

/// The viewport `cso_set_viewport_dims` sets for the quad (y inverted).
#[derive(Clone, Copy)]
struct Viewport {
    scale: [f32; 2],
    translate: [f32; 2],
}

/// The draw clipper's new vertex `t` of the way from `out` toward `inside`.
fn interp(t: f32, out: &Vertex, inside: &Vertex, vp: &Viewport) -> Vertex {
    let lerp = |o: f32, i: f32| o + t * (i - o);
    let clip: [f32; 4] = std::array::from_fn(|k| lerp(out.clip[k], inside.clip[k]));
    let oow = 1.0 / clip[3];
    Vertex {
        clip,
        win: [
            clip[0] * oow * vp.scale[0] + vp.translate[0],
            clip[1] * oow * vp.scale[1] + vp.translate[1],
        ],
        st: [lerp(out.st[0], inside.st[0]), lerp(out.st[1], inside.st[1])],
    }
}

/// `do_clip_tri`: the polygon left of `tri` after the planes of `mask`, or None when it
/// is gone (or a distance is not finite, which the draw module discards).
fn clip_triangle(tri: [Vertex; 3], mut mask: u32, vp: &Viewport) -> Option<Vec<Vertex>> {
    let mut list = tri.to_vec();
    while mask != 0 && list.len() >= 3 {
        let plane = &PLANES[mask.trailing_zeros() as usize];
        mask &= mask - 1;
        let n = list.len();
        list.push(list[0]);
        let mut out = Vec::with_capacity(n + 1);
        let mut prev = list[0];
        let mut dp_prev = dot4(&prev.clip, plane);
        if !dp_prev.is_finite() {
            return None;
        }
        for &v in &list[1..=n] {
            let dp = dot4(&v.clip, plane);
            if !dp.is_finite() {
                return None;
            }
            let crossing = if dp_prev >= 0.0 {
                out.push(prev);
                dp < 0.0
            } else {
                dp >= 0.0
            };
            if crossing {
                let denom = dp - dp_prev;
                let new = if dp < 0.0 {
                    if -dp < dp_prev {
                        interp(dp / denom, &v, &prev, vp)
                    } else {
                        interp(-dp_prev / denom, &prev, &v, vp)
                    }
                } else if -dp_prev < dp {
                    interp(-dp_prev / denom, &prev, &v, vp)
                } else {
                    interp(dp / denom, &v, &prev, vp)
                };
                out.push(new);
            }
            prev = v;
            dp_prev = dp;
        }
        list = out;
    }
    (list.len() >= 3).then_some(list)
}

/// One attribute plane of llvmpipe's setup: a0 at pixel (0, 0), and its slopes.
#[derive(Clone, Copy, Debug)]
struct Coef {
    a0: f32,
    dadx: f32,
    dady: f32,
}

/// One triangle of the quad, ready to rasterize.
#[derive(Clone, Debug)]
pub struct Triangle {
    edges: [Edge; 3],
    /// s and t.
    coefs: [Coef; 2],
    /// Inclusive pixel bounds in gallium coordinates: x0, y0, x1, y1.
    bounds: [i64; 4],
    /// The texture's rows run top-down (glCopyPixels' `invertTex`): t = 1 at the
    /// image's first row, and texel row r is image row `height − 1 − r`.
    flip_t: bool,
}

/// The coefficients `lp_state_setup.c` computes for attributes `st` of (v0, v1, v2).
fn coefficients(v: [&Vertex; 3]) -> [Coef; 2] {
    let [v0, v1, v2] = v;
    let x0_center = v0.win[0] - 0.5;
    let y0_center = v0.win[1] - 0.5;
    let dx01 = v0.win[0] - v1.win[0];
    let dy01 = v0.win[1] - v1.win[1];
    let dx20 = v2.win[0] - v0.win[0];
    let dy20 = v2.win[1] - v0.win[1];
    let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
    let (dx20_ooa, dy20_ooa) = (dx20 * ooa, dy20 * ooa);
    let (dx01_ooa, dy01_ooa) = (dx01 * ooa, dy01 * ooa);
    std::array::from_fn(|k| {
        let da01 = v0.st[k] - v1.st[k];
        let da20 = v2.st[k] - v0.st[k];
        let dadx = da01 * dy20_ooa - da20 * dy01_ooa;
        let dady = da20 * dx01_ooa - da01 * dx20_ooa;
        Coef {
            a0: v0.st[k] - (dadx * x0_center + dady * y0_center),
            dadx,
            dady,
        }
    })
}

/// llvmpipe's `triangle_both` for (a, b, c): None for zero area.
fn setup(a: &Vertex, b: &Vertex, c: &Vertex) -> Option<Triangle> {
    let fixed = |v: &Vertex| (snap(v.win[0]), snap(v.win[1]));
    let p = [fixed(a), fixed(b), fixed(c)];
    let area = (p[0].0 - p[1].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[0].1 - p[1].1);
    let coefs = match area {
        0 => return None,
        a_ if a_ > 0 => coefficients([a, b, c]),
        _ => coefficients([b, a, c]),
    };
    // Coverage in GL orientation, counter-clockwise.
    let mut q = p.map(|(x, y)| (x, -y));
    let ccw = (q[1].0 - q[0].0) * (q[2].1 - q[0].1) - (q[2].0 - q[0].0) * (q[1].1 - q[0].1);
    if ccw < 0 {
        q.swap(1, 2);
    }
    // Edges in GL orientation (y up: the snapped gallium y negated), with the fill rule's
    // bias.
    let edges = std::array::from_fn(|i| Edge::new(q[i], q[(i + 1) % 3]));
    let xs = p.map(|v| v.0);
    let ys = p.map(|v| v.1);
    let lo = |v: [i64; 3]| v.iter().min().copied().unwrap_or(0).div_euclid(256);
    let hi = |v: [i64; 3]| v.iter().max().copied().unwrap_or(0).div_euclid(256) + 1;
    Some(Triangle {
        edges,
        coefs,
        bounds: [lo(xs), lo(ys), hi(xs), hi(ys)],
        flip_t: false,
    })
}

/// The triangles llvmpipe draws for a `size` image at integer window position `origin`
/// (GL, y up) zoomed by `zoom`, in a `fb` = (width, height) framebuffer, at depth `z`;
/// `invert_t`: Mesa's `invertTex` (t = 1 at the image's first row), `top_down`: the
/// texture's rows run top-down (glCopyPixels from a y-down buffer).
pub fn triangles(
    fb: (usize, usize),
    origin: (i32, i32),
    zoom: [f32; 2],
    size: (usize, usize),
    z: f32,
    (invert_t, top_down): (bool, bool),
) -> Vec<Triangle> {
    let (fw, fh) = (fb.0 as f32, fb.1 as f32);
    let x0 = origin.0 as f32;
    let y0 = origin.1 as f32;
    let x1 = x0 + size.0 as f32 * zoom[0];
    let y1 = y0 + size.1 as f32 * zoom[1];
    if !(x1.is_finite() && y1.is_finite()) {
        return Vec::new();
    }
    let vp = Viewport {
        scale: [fw * 0.5, fh * -0.5],
        translate: [0.5 * fw, 0.5 * fh],
    };
    let cz = z * 2.0 - 1.0;
    let corner = |x: f32, y: f32, s: f32, t: f32| {
        let cx = x / fw * 2.0 - 1.0;
        let cy = y / fh * 2.0 - 1.0;
        Vertex {
            clip: [cx, cy, cz, 1.0],
            win: [
                cx.mul_add(vp.scale[0], vp.translate[0]),
                cy.mul_add(vp.scale[1], vp.translate[1]),
            ],
            st: [s, t],
        }
    };
    // st_draw_quad's corners: (x0, y1), (x1, y1), (x1, y0), (x0, y0); t is 1 at y1
    // (0 with `invertTex`).
    let (t0, t1) = if invert_t { (1.0, 0.0) } else { (0.0, 1.0) };
    let v = [
        corner(x0, y1, 0.0, t1),
        corner(x1, y1, 1.0, t1),
        corner(x1, y0, 1.0, t0),
        corner(x0, y0, 0.0, t0),
    ];
    let fan = [[v[0], v[1], v[2]], [v[0], v[2], v[3]]];
    let mut out = Vec::new();
    if v.iter().all(|v| clip_mask(v) == 0) {
        out.extend(fan.iter().filter_map(|t| setup(&t[0], &t[1], &t[2])));
        return flipped(out, top_down);
    }
    for tri in fan {
        let masks = tri.map(|v| clip_mask(&v));
        let any = masks[0] | masks[1] | masks[2];
        if any == 0 {
            out.extend(setup(&tri[0], &tri[1], &tri[2]));
        } else if masks[0] & masks[1] & masks[2] == 0 {
            if let Some(poly) = clip_triangle(tri, any, &vp) {
                for i in 2..poly.len() {
                    out.extend(setup(&poly[i - 1], &poly[i], &poly[0]));
                }
            }
        }
    }
    flipped(out, top_down)
}

fn flipped(mut triangles: Vec<Triangle>, flip_t: bool) -> Vec<Triangle> {
    for t in &mut triangles {
        t.flip_t = flip_t;
    }
    triangles
}

/// One row of a triangle's pixels: window row `y` (GL), pixels `x0..=x1`, and what the
/// texel of each is: `columns[x − x0]` when it depends on x alone (the usual exact zero
/// slope), `row` likewise for the image row.
pub struct Span<'a> {
    pub y: i32,
    pub x0: i32,
    pub x1: i32,
    pub columns: Option<&'a [usize]>,
    pub row: Option<usize>,
    triangle: &'a Triangle,
    py: i64,
}

impl Span<'_> {
    /// The texel (i, j) of window pixel x of the span.
    #[inline]
    pub fn texel(&self, x: i32, size: (usize, usize)) -> (usize, usize) {
        let i = match self.columns {
            Some(c) => c[(x - self.x0) as usize],
            None => self.triangle.texel(0, x.into(), self.py, size.0),
        };
        let j = match self.row {
            Some(j) => j,
            None => self.triangle.texel(1, x.into(), self.py, size.1),
        };
        (i, j)
    }
}

impl Triangle {
    /// Texture coordinate `k` (0: s, 1: t) at gallium pixel (px, py) as a texel index
    /// of a texture `n` texels wide: llvmpipe's interpolation, scaling and truncation.
    #[inline]
    fn texel(&self, k: usize, px: i64, py: i64, n: usize) -> usize {
        let c = &self.coefs[k];
        let a = c.dady.mul_add(py as f32, c.dadx.mul_add(px as f32, c.a0));
        let texel = ((a * n as f32) as i64).clamp(0, n as i64 - 1) as usize;
        if k == 1 && self.flip_t {
            n - 1 - texel
        } else {
            texel
        }
    }

    /// Calls `span` for each row of covered window pixels (GL coordinates) inside `clip`,
    /// for a `size` texture; `height` is the framebuffer's.
    pub fn for_each_span(
        &self,
        clip: &ClipRect,
        height: usize,
        size: (usize, usize),
        mut span: impl FnMut(&Span),
    ) {
        let h = height as i64;
        // GL rows y0..y1 are gallium rows h - y1 ..= h - 1 - y0.
        let x_lo = self.bounds[0].max(i64::from(clip.x0));
        let x_hi = self.bounds[2].min(i64::from(clip.x1) - 1);
        let y_lo = self.bounds[1].max(h - i64::from(clip.y1));
        let y_hi = self.bounds[3].min(h - 1 - i64::from(clip.y0));
        if x_lo > x_hi {
            return;
        }
        // fma(0, y, v) is v: with an exactly zero slope the texel is one of x (or y) alone.
        let columns: Option<Vec<usize>> = (self.coefs[0].dady == 0.0).then(|| {
            (x_lo..=x_hi)
                .map(|px| self.texel(0, px, 0, size.0))
                .collect()
        });
        for py in y_lo..=y_hi {
            let fy = -py * 256;
            // Each edge is E = c + k·px > 0 along the row: solve it for the span.
            let (mut lo, mut hi) = (x_lo, x_hi);
            for e in &self.edges {
                let c = e.row_start(fy);
                let k = -e.dy * 256;
                match k.signum() {
                    0 if c <= 0 => hi = lo - 1,
                    1 => lo = lo.max((-c).div_euclid(k) + 1),
                    -1 => hi = hi.min(-((-c).div_euclid(-k)) - 1),
                    _ => {}
                }
            }
            if lo > hi {
                continue;
            }
            span(&Span {
                y: (h - 1 - py) as i32,
                x0: lo as i32,
                x1: hi as i32,
                columns: columns.as_deref().map(|c| &c[(lo - x_lo) as usize..]),
                row: (self.coefs[1].dadx == 0.0).then(|| self.texel(1, 0, py, size.1)),
                triangle: self,
                py,
            });
        }
    }

    /// Calls `pixel(x, y, i, j)` for each covered window pixel (GL coordinates) inside
    /// `clip` with the texel (i, j) of a `size` texture it shows.
    #[cfg(test)]
    pub fn for_each(
        &self,
        clip: &ClipRect,
        height: usize,
        size: (usize, usize),
        mut pixel: impl FnMut(i32, i32, usize, usize),
    ) {
        self.for_each_span(clip, height, size, |span| {
            for x in span.x0..=span.x1 {
                let (i, j) = span.texel(x, size);
                pixel(x, span.y, i, j);
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn covered(
        fb: (usize, usize),
        origin: (i32, i32),
        zoom: [f32; 2],
        size: (usize, usize),
    ) -> Vec<(i32, i32, usize, usize)> {
        let clip = ClipRect {
            x0: 0,
            y0: 0,
            x1: fb.0 as i32,
            y1: fb.1 as i32,
        };
        let mut out = Vec::new();
        for t in triangles(fb, origin, zoom, size, 0.5, (false, false)) {
            t.for_each(&clip, fb.1, size, |x, y, i, j| out.push((x, y, i, j)));
        }
        out.sort_unstable();
        out
    }

    #[test]
    fn unit_zoom_copies_and_each_pixel_once() {
        let got = covered((16, 16), (2, 3), [1.0, 1.0], (3, 2));
        let want: Vec<_> = (0..2)
            .flat_map(|j| (0..3).map(move |i| (2 + i as i32, 3 + j as i32, i, j)))
            .collect();
        let mut want = want;
        want.sort_unstable();
        assert_eq!(got, want);
    }

    #[test]
    fn boundaries_fall_as_on_mesa() {
        // Mesa 22.3, 64x64, image 13x11 at (3, 2), zoom 0.5 x 0.5: pixel (4, 6) shows
        // texel (3, 8); the spec's rule would give (3, 9).
        let got = covered((64, 64), (3, 2), [0.5, 0.5], (13, 11));
        assert!(got.contains(&(4, 6, 3, 8)), "{got:?}");
        // Zoom 1.5 x 3: the centre 4.5 sits on texel 1's left edge; Mesa shows texel 0.
        let got = covered((64, 64), (3, 2), [1.5, 3.0], (13, 11));
        assert!(got.contains(&(4, 2, 0, 0)));
    }

    #[test]
    fn clipped_quads_and_bad_input() {
        let got = covered((64, 64), (-1, 53), [1.0, 0.3], (9, 12));
        assert!(got.contains(&(4, 54, 5, 4)), "Mesa's texel after clipping");
        assert!(got
            .iter()
            .all(|&(x, y, ..)| (0..64).contains(&x) && (0..64).contains(&y)));
        assert!(covered((64, 64), (0, 0), [f32::NAN, 1.0], (4, 4)).is_empty());
        assert!(covered((64, 64), (0, 0), [0.0, 1.0], (4, 4)).is_empty());
        assert!(covered((64, 64), (0, 0), [f32::INFINITY, 1.0], (4, 4)).is_empty());
        assert!(covered((64, 64), (100, 0), [2.0, 2.0], (4, 4)).is_empty());
    }
}
