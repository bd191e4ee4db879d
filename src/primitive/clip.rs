//! Clipping in homogeneous clip space against the six planes of the view volume
//! (−w ≤ x, y, z ≤ w). Polygons use Sutherland–Hodgman, lines Liang–Barsky, points are
//! kept or dropped whole. A new vertex on an edge is always computed from the edge's
//! inside end toward its outside end, so two polygons sharing an edge get bit-identical
//! new vertices and no crack opens between them.

use crate::raster::triangle::VARYINGS;
use crate::texture::UNITS as TEX_UNITS;

/// A lit colour: primary and (with separate specular) secondary, both clamped.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct LitColor {
    pub primary: [f32; 4],
    pub secondary: [f32; 4],
}

impl LitColor {
    /// Primary plus secondary colour, clamped: what a fragment shows when the
    /// secondary colour is added at once.
    pub fn summed(&self) -> [f32; 4] {
        let mut color = self.primary;
        for (c, s) in color.iter_mut().zip(&self.secondary).take(3) {
            *c = (*c + s).min(1.0);
        }
        color
    }
}

/// A vertex in clip space with the attributes that are interpolated at new vertices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex {
    pub pos: [f32; 4],
    /// Front and back primary colours (the same unless two-sided lighting is on).
    pub colors: [[f32; 4]; 2],
    /// Front and back secondary colours (separate specular; zero otherwise).
    pub secondary: [[f32; 4]; 2],
    /// Per-fragment shader inputs: eye-space position and normal (Phong shading).
    pub varyings: [f32; VARYINGS],
    /// The vertex's material (an index into its batch's materials; not interpolated).
    pub material: u32,
    /// glEdgeFlag: whether the polygon edge starting here is a boundary edge.
    pub edge: bool,
    /// Signed distances to the six user clip planes (glClipPlane), in eye space;
    /// disabled planes hold 1 (inside).
    pub user: [f32; USER_PLANES],
    /// The fog coordinate, |z_eye| (set when fog is on or point sizes are attenuated).
    pub fog: f32,
    /// Each texture unit's coordinates (s, t, r, q) after generation and the unit's
    /// texture matrix (set for the units that texture).
    pub tex: [[f32; 4]; TEX_UNITS],
}

/// GL_MAX_CLIP_PLANES: 8, as Mesa's llvmpipe offers (GL 1.x requires 6).
pub const USER_PLANES: usize = 8;
/// The view volume's six planes and the user planes after them.
pub const PLANES: usize = 6 + USER_PLANES;

impl ClipVertex {
    /// A vertex with one colour for both faces and no secondary colour.
    pub fn unlit(pos: [f32; 4], color: [f32; 4]) -> Self {
        ClipVertex {
            pos,
            colors: [color; 2],
            secondary: [[0.0; 4]; 2],
            varyings: [0.0; VARYINGS],
            material: 0,
            edge: true,
            user: [1.0; USER_PLANES],
            fog: 0.0,
            tex: [[0.0, 0.0, 0.0, 1.0]; TEX_UNITS],
        }
    }

    /// The vertex `t` of the way from `self` to `other`.
    fn lerp(&self, other: &ClipVertex, t: f32) -> ClipVertex {
        let mix = |a: [f32; 4], b: [f32; 4]| [0, 1, 2, 3].map(|i| a[i] + (b[i] - a[i]) * t);
        let mix2 = |a: [[f32; 4]; 2], b: [[f32; 4]; 2]| [mix(a[0], b[0]), mix(a[1], b[1])];
        ClipVertex {
            pos: mix(self.pos, other.pos),
            colors: mix2(self.colors, other.colors),
            secondary: mix2(self.secondary, other.secondary),
            varyings: std::array::from_fn(|i| {
                self.varyings[i] + (other.varyings[i] - self.varyings[i]) * t
            }),
            material: self.material,
            edge: self.edge,
            user: std::array::from_fn(|i| self.user[i] + (other.user[i] - self.user[i]) * t),
            fog: self.fog + (other.fog - self.fog) * t,
            tex: std::array::from_fn(|u| mix(self.tex[u], other.tex[u])),
        }
    }

    /// Signed distance to plane `plane` (0..6: −x, +x, −y, +y, −z, +z; 6..12: the user
    /// planes); inside when ≥ 0. NaN compares as outside.
    #[inline]
    fn distance(&self, plane: usize) -> f32 {
        let [x, y, z, w] = self.pos;
        match plane {
            0 => w + x,
            1 => w - x,
            2 => w + y,
            3 => w - y,
            4 => w + z,
            5 => w - z,
            user => self.user[user - 6],
        }
    }

    /// Whether the vertex is inside `plane` (NaN is outside).
    #[inline]
    fn inside(&self, plane: usize) -> bool {
        self.distance(plane) >= 0.0
    }

    /// [`Self::outcode`] of the view volume's six planes only.
    #[inline]
    pub fn view_outcode(&self) -> u16 {
        (0..6).fold(0, |code, plane| {
            code | (u16::from(!self.inside(plane)) << plane)
        })
    }

    /// One bit per plane the vertex is outside of.
    #[inline]
    pub fn outcode(&self) -> u16 {
        (0..PLANES).fold(0, |code, plane| {
            code | (u16::from(!self.inside(plane)) << plane)
        })
    }
}

/// The point on edge (inside, outside) where it crosses `plane`.
fn intersect(inside: &ClipVertex, outside: &ClipVertex, plane: usize) -> ClipVertex {
    let (di, do_) = (inside.distance(plane), outside.distance(plane));
    inside.lerp(outside, di / (di - do_))
}

/// Clips a convex polygon (dropped whole if a coordinate is not finite); `out` receives the clipped polygon (empty when nothing is left).
/// `scratch` is reused working storage.
pub fn clip_polygon(
    polygon: &[ClipVertex],
    out: &mut Vec<ClipVertex>,
    scratch: &mut Vec<ClipVertex>,
) {
    clip_polygon_in_order(polygon, out, scratch, &DEFAULT_ORDER)
}

/// The planes in the order [`clip_polygon`] clips against them.
const DEFAULT_ORDER: [usize; PLANES] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13];

/// The order of Mesa's draw module (right, left, top, bottom, near, far, then the user
/// planes), which decides where a clipped polygon's vertex list starts; feedback mode
/// reports that list.
pub const DRAW_MODULE_ORDER: [usize; PLANES] = [1, 0, 3, 2, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13];

/// [`clip_polygon`] against the planes in `order` (a permutation of 0..14).
pub fn clip_polygon_in_order(
    polygon: &[ClipVertex],
    out: &mut Vec<ClipVertex>,
    scratch: &mut Vec<ClipVertex>,
    order: &[usize; PLANES],
) {
    out.clear();
    if polygon.iter().any(|v| v.pos.iter().any(|c| !c.is_finite())) {
        return;
    }
    out.extend_from_slice(polygon);
    let union = polygon.iter().fold(0, |c, v| c | v.outcode());
    for &plane in order.iter().filter(|&&p| union & (1 << p) != 0) {
        std::mem::swap(out, scratch);
        out.clear();
        let n = scratch.len();
        for i in 0..n {
            let (cur, next) = (&scratch[i], &scratch[(i + 1) % n]);
            let (cur_in, next_in) = (cur.inside(plane), next.inside(plane));
            if cur_in {
                out.push(*cur);
            }
            match (cur_in, next_in) {
                (true, false) => out.push(intersect(cur, next, plane)),
                (false, true) => out.push(intersect(next, cur, plane)),
                _ => {}
            }
        }
        if out.len() < 3 {
            out.clear();
            return;
        }
    }
}

/// Clips a segment; None when it lies wholly outside.
pub fn clip_line(a: &ClipVertex, b: &ClipVertex) -> Option<(ClipVertex, ClipVertex)> {
    let (ca, cb) = (a.outcode(), b.outcode());
    if ca & cb != 0 {
        return None;
    }
    if ca | cb == 0 {
        return Some((*a, *b));
    }
    let (mut t_in, mut t_out) = (0.0f32, 1.0f32);
    for plane in 0..PLANES {
        let (da, db) = (a.distance(plane), b.distance(plane));
        match (a.inside(plane), b.inside(plane)) {
            (false, false) => return None,
            (false, true) => t_in = t_in.max(da / (da - db)),
            (true, false) => t_out = t_out.min(da / (da - db)),
            (true, true) => {}
        }
    }
    if t_in.is_nan() || t_out.is_nan() || t_in > t_out {
        return None;
    }
    // Each new end is computed from the original inside-or-not end nearest to it.
    let start = if ca == 0 { *a } else { a.lerp(b, t_in) };
    let end = if cb == 0 { *b } else { a.lerp(b, t_out) };
    Some((start, end))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32) -> ClipVertex {
        ClipVertex::unlit([x, y, z, w], [x, y, 0.0, 1.0])
    }

    fn clip(poly: &[ClipVertex]) -> Vec<ClipVertex> {
        let (mut out, mut scratch) = (Vec::new(), Vec::new());
        clip_polygon(poly, &mut out, &mut scratch);
        out
    }

    #[test]
    fn inside_triangle_is_untouched() {
        let t = [
            v(0.0, 0.0, 0.0, 1.0),
            v(0.5, 0.0, 0.0, 1.0),
            v(0.0, 0.5, 0.0, 1.0),
        ];
        assert_eq!(clip(&t), t.to_vec());
    }

    #[test]
    fn triangle_crossing_right_plane_gets_interpolated_vertices() {
        let t = [
            v(0.0, 0.0, 0.0, 1.0),
            v(3.0, 0.0, 0.0, 1.0),
            v(0.0, 0.5, 0.0, 1.0),
        ];
        let out = clip(&t);
        assert_eq!(out.len(), 4);
        assert!(out.iter().all(|p| p.pos[0] <= 1.0 + 1e-6));
        let on_plane: Vec<_> = out
            .iter()
            .filter(|p| (p.pos[0] - 1.0).abs() < 1e-6)
            .collect();
        assert_eq!(on_plane.len(), 2);
        // colour.r tracks x, interpolated along with it.
        assert!(on_plane.iter().all(|p| (p.colors[0][0] - 1.0).abs() < 1e-6));
    }

    #[test]
    fn behind_the_eye_and_nan_are_removed() {
        let t = [
            v(0.0, 0.0, 0.0, -1.0),
            v(0.1, 0.0, 0.0, -1.0),
            v(0.0, 0.1, 0.0, -1.0),
        ];
        assert!(clip(&t).is_empty());
        let n = [
            v(f32::NAN, 0.0, 0.0, 1.0),
            v(0.1, 0.0, 0.0, 1.0),
            v(0.0, 0.1, 0.0, 1.0),
        ];
        assert!(clip(&n).is_empty());
    }

    #[test]
    fn shared_edge_new_vertices_are_identical() {
        let (a, b) = (v(0.2, 0.3, 0.0, 1.0), v(4.0, -0.7, 0.0, 1.0));
        let one = clip(&[a, b, v(0.0, 1.0, 0.0, 1.0)]);
        let other = clip(&[b, a, v(0.5, -3.0, 0.0, 1.0)]);
        let on_right = |p: &Vec<ClipVertex>| {
            p.iter()
                .filter(|q| (q.pos[0] - 1.0).abs() < 1e-5 && (-0.6..0.3).contains(&q.pos[1]))
                .map(|q| q.pos)
                .collect::<Vec<_>>()
        };
        assert_eq!(on_right(&one), on_right(&other));
    }

    #[test]
    fn lines() {
        let (a, b) = (v(-2.0, 0.0, 0.0, 1.0), v(2.0, 0.0, 0.0, 1.0));
        let (s, e) = clip_line(&a, &b).unwrap();
        assert_eq!((s.pos[0], e.pos[0]), (-1.0, 1.0));
        assert!(clip_line(&v(2.0, 0.0, 0.0, 1.0), &v(3.0, 0.0, 0.0, 1.0)).is_none());
    }
}
