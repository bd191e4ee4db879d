//! Triangle setup and scan conversion. Coverage is decided exactly, in integer fixed point
//! (8 sub-pixel bits) with edge functions; attributes come from float plane equations.

mod blocks;
mod lane_blocks;

#[cfg(test)]
use blocks::unorm_below_2_24;
use blocks::NARROW_SPAN;

use super::fixed::{snap, Edge, ONE};
use super::line::fused_mul_add;
use super::{ClipRect, RasterVertex};
use crate::fragment::fog::Fog;
use crate::fragment::texture::{Coords, Lod, Stages, Texturing};
#[cfg(test)]
use crate::fragment::Fragment;
use crate::fragment::{FragmentOps, Fragments, SampleOps};
use crate::framebuffer::YAxis;
use crate::framebuffer::{Multisample, Target};
use crate::texture::UNITS as TEX_UNITS;

/// An attribute plane: value = a0 + dadx·(x − x0) + dady·(y − y0), at pixel centres.
#[derive(Clone, Copy, Debug)]
struct Plane {
    a0: f32,
    dadx: f32,
    dady: f32,
}

/// The plane of a constant 0.
const ZERO_PLANE: Plane = Plane {
    a0: 0.0,
    dadx: 0.0,
    dady: 0.0,
};

/// `lp_state_setup.c`'s setup of a triangle at positions `win` (x, y in llvmpipe's
/// window): the vertices reordered (1, 0, 2) for a negative snapped area, the edge
/// deltas divided by the area, and vertex 0's offset from the pixel centre.
#[derive(Clone, Copy)]
struct LlvmpipeSetup {
    order: [usize; 3],
    center: (f32, f32),
    /// dx20/area, dy20/area, dx01/area, dy01/area.
    ooa: [f32; 4],
}

impl LlvmpipeSetup {
    /// None for a triangle of no snapped area.
    fn new(win: [[f32; 2]; 3]) -> Option<Self> {
        let fixed = win.map(|w| (snap(w[0]), snap(w[1])));
        let area = (fixed[0].0 - fixed[1].0) * (fixed[2].1 - fixed[0].1)
            - (fixed[2].0 - fixed[0].0) * (fixed[0].1 - fixed[1].1);
        let order = match area {
            0 => return None,
            a if a > 0 => [0, 1, 2],
            _ => [1, 0, 2],
        };
        let [p0, p1, p2] = order.map(|i| win[i]);
        let (dx01, dy01) = (p0[0] - p1[0], p0[1] - p1[1]);
        let (dx20, dy20) = (p2[0] - p0[0], p2[1] - p0[1]);
        let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
        Some(LlvmpipeSetup {
            order,
            center: (p0[0] - 0.5, p0[1] - 0.5),
            ooa: [dx20 * ooa, dy20 * ooa, dx01 * ooa, dy01 * ooa],
        })
    }

    /// The plane of an attribute with values `a` at the vertices (already in `order`):
    /// `dadx = da01·(dy20/area) − da20·(dy01/area)` and the like, a0 at pixel (0, 0).
    #[inline(always)]
    fn plane(&self, [a0, a1, a2]: [f32; 3]) -> Plane {
        let [dx20_ooa, dy20_ooa, dx01_ooa, dy01_ooa] = self.ooa;
        let (da01, da20) = (a0 - a1, a2 - a0);
        let dadx = da01 * dy20_ooa - da20 * dy01_ooa;
        let dady = da20 * dx01_ooa - da01 * dx20_ooa;
        Plane {
            a0: a0 - (dadx * self.center.0 + dady * self.center.1),
            dadx,
            dady,
        }
    }
}

/// llvmpipe's depth plane of a triangle whose positions `v` are its window's, and the
/// plane's constant as its setup computes it for a multisample buffer (a0 at the pixel's
/// corner, not its centre: `pixel_center` 0 in `lp_state_setup.c`).
fn llvmpipe_depth(v: [&RasterVertex; 3]) -> Option<(Plane, f32)> {
    let mut setup = LlvmpipeSetup::new(v.map(|v| [v.pos[0], v.pos[1]]))?;
    let z = setup.order.map(|i| v[i].pos[2]);
    let plane = setup.plane(z);
    setup.center = (setup.center.0 + 0.5, setup.center.1 + 0.5);
    Some((plane, setup.plane(z).a0))
}

/// A fragment's colour for sample `k` through alpha to coverage (None: the sample is not
/// covered; llvmpipe keeps sample k of n where alpha > k/n) and alpha to one.
#[inline]
fn sample_alpha(k: usize, ops: SampleOps, mut color: [f32; 4]) -> Option<[f32; 4]> {
    let n = Multisample::SAMPLES as f32;
    if ops.alpha_to_coverage && color[3] <= k as f32 / n {
        return None;
    }
    if ops.alpha_to_one {
        color[3] = 1.0;
    }
    Some(color)
}

/// Twice the signed area of the triangle in snapped fixed-point window coordinates
/// (positive: counter-clockwise). Zero means degenerate: nothing is drawn. This decides
/// both facing and coverage, so the two always agree.
pub fn fixed_area(v: [&RasterVertex; 3]) -> i64 {
    snapped_area(&snap_positions([&v[0].pos, &v[1].pos, &v[2].pos]))
}

/// The snapped fixed-point (x, y) of three window positions (see [`snap`]).
#[inline]
pub fn snap_positions(pos: [&[f32; 4]; 3]) -> [(i64, i64); 3] {
    let mut p = [(0, 0); 3];
    for i in 0..3 {
        p[i] = (snap(pos[i][0]), snap(pos[i][1]));
    }
    p
}

/// [`fixed_area`] of already snapped positions.
#[inline]
pub fn snapped_area(p: &[(i64, i64); 3]) -> i64 {
    (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1)
}

/// llvmpipe's plane `p` at integer pixel (x, y): `fma(dady, y, fma(dadx, x, a0))`, by
/// the FMA copy when the CPU has it (see `simd`).
#[inline]
#[allow(unsafe_code)] // calls the FMA copy once its run-time check passed
fn exact_plane(p: &Plane, x: f32, y: f32) -> f32 {
    #[cfg(target_arch = "x86_64")]
    if crate::simd::avx2() {
        // SAFETY: simd::avx2() found FMA on this CPU, all the copy enables.
        return unsafe { exact_plane_fma(p, x, y) };
    }
    fused_mul_add(p.dady, y, fused_mul_add(p.dadx, x, p.a0))
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
fn exact_plane_fma(p: &Plane, x: f32, y: f32) -> f32 {
    p.dady.mul_add(y, p.dadx.mul_add(x, p.a0))
}

/// A triangle ready to rasterize; built only for triangles of non-zero fixed-point area.
#[derive(Clone, Debug)]
pub struct TriangleSetup {
    edges: [Edge; 3],
    min: (i64, i64),
    max: (i64, i64),
    origin: (f32, f32),
    z: Plane,
    inv_w: Plane,
    /// colour·(1/w) planes, for perspective-correct colour.
    color: [Plane; 4],
    /// The constant colour of a flat-shaded triangle.
    flat_color: Option<[f32; 4]>,
    /// Secondary colour·(1/w) planes (separate specular), added per fragment.
    secondary: Option<[Plane; 3]>,
    /// The polygon stipple pattern, when enabled.
    stipple: Option<[u32; 32]>,
    /// Fog coordinate·(1/w) plane and the fog state.
    fog: Option<(Plane, Fog)>,
    /// Extra per-fragment inputs·(1/w) (eye position and normal for Phong shading).
    varyings: Option<[Plane; VARYINGS]>,
    /// Texture coordinates s, t, q (·1/w) and 1/w, set up as llvmpipe does.
    tex: Option<TexPlanes>,
    /// Depth as llvmpipe computes it, where the positions are its window's
    /// ([`Extras::llvmpipe_depth`]): `lp_state_setup.c`'s plane (a0 at pixel (0, 0)),
    /// evaluated as `fma(dady, y, fma(dadx, x, a0))` at the pixel's integer coordinates.
    exact_z: Option<Plane>,
    /// [`Self::exact_z`]'s constant for a multisample buffer, and the point in the pixel
    /// (from its corner) where the plane is evaluated: (0, 0) for a single-sample
    /// buffer, the sample's position for a sample's copy ([`Self::at_sample`]).
    exact_z_samples: (f32, (f32, f32)),
    /// Polygon offset added to each pixel's interpolated depth (llvmpipe's
    /// `lp_bld_interp.c`), where the plane's constant does not take it: in a float
    /// depth buffer, whose values show the difference (see [`Self::offset_pixels`]).
    z_offset: f32,
}

/// A textured fragment's stages, their texels (one per stage) and its primary colour.
type StageTexels<'a> = (&'a Stages, &'a [[f32; 4]], [f32; 4]);

/// The texture coordinates of the last 2×2 quad a row's pixels used, by its first pixel,
/// and its level of detail where the quad's pixels share one.
type QuadCache = std::cell::Cell<Option<((i64, i64), [Coords; 3], Option<Lod>)>>;

/// Texture-coordinate planes as llvmpipe's setup computes them (`lp_state_setup.c`,
/// see `pixel_rect::quad`): in gallium's y-down window, a0 at pixel (0, 0), evaluated as
/// `fma(dady, y, fma(dadx, x, a0))` at integer pixel coordinates. Texel boundaries fall
/// on pixel centres often enough that the last bit of a coordinate shows.
#[derive(Clone, Debug)]
struct TexPlanes {
    /// 1/w, and the primary colour's r, g, b, a (premultiplied by 1/w: a textured
    /// fragment's colour is interpolated the same way, so that it is llvmpipe's to the
    /// last bit before the environment).
    shared: [Plane; 5],
    /// The first stage's s, t, q and r (premultiplied by 1/w; r set up for 3D textures
    /// only), the second's (zero without one: two units are common, and allocating
    /// them was 3% of spheres_multitexture's instructions) and the further stages'
    /// (allocated per triangle).
    first: [Plane; 4],
    second: [Plane; 4],
    more: Vec<[Plane; 4]>,
    /// The fog coordinate (premultiplied by 1/w), for [`TexInputs::fog`].
    fog: Option<Plane>,
    /// llvmpipe's y axis, in which the planes are evaluated.
    axis: YAxis,
}

impl TexPlanes {
    fn new(v: [&RasterVertex; 3], tex: &TexInputs<'_>) -> Option<Self> {
        let TexInputs {
            coords: tex,
            gallium: win,
            axis,
            units,
            three_d,
            fog,
        } = *tex;
        let setup = LlvmpipeSetup::new(win)?;
        let order = setup.order;
        let oow = [v[order[0]].pos[3], v[order[1]].pos[3], v[order[2]].pos[3]];
        // The plane of an attribute given per vertex (`a`, in `order`), times 1/w.
        let plane = |a: [f32; 3]| setup.plane([a[0] * oow[0], a[1] * oow[1], a[2] * oow[2]]);
        let [i0, i1, i2] = order;
        let color = |c: usize| plane([v[i0].color[c], v[i1].color[c], v[i2].color[c]]);
        let shared = [plane([1.0; 3]), color(0), color(1), color(2), color(3)];
        // (Spelled out: as nested closures the compiler left a call a coordinate.)
        let stage = |unit: usize| {
            let (t0, t1, t2) = (&tex[i0][unit], &tex[i1][unit], &tex[i2][unit]);
            let s = plane([t0[0], t1[0], t2[0]]);
            let t = plane([t0[1], t1[1], t2[1]]);
            let q = plane([t0[3], t1[3], t2[3]]);
            let r = if three_d {
                plane([t0[2], t1[2], t2[2]])
            } else {
                ZERO_PLANE
            };
            [s, t, q, r]
        };
        let mut stages = (0..TEX_UNITS).filter(|u| units & 1 << u != 0);
        let first = stage(stages.next().unwrap_or(0));
        let second = stages.next().map_or([ZERO_PLANE; 4], stage);
        Some(TexPlanes {
            shared,
            first,
            second,
            more: stages.map(stage).collect(),
            fog: fog.map(|f| plane([f[i0], f[i1], f[i2]])),
            axis,
        })
    }

    /// The fog coordinate at window pixel (px, py), when set up.
    #[inline]
    fn fog(&self, px: i64, py: i64) -> Option<f32> {
        let (x, y) = (px as f32, self.axis.row(py) as f32);
        let fog = exact_plane(self.fog.as_ref()?, x, y);
        Some(fog * (1.0 / exact_plane(&self.shared[0], x, y)))
    }

    /// Stage `stage`'s (s/q, t/q, and with `three_d` r/q, else 0) at window pixel
    /// (px, py). Runs the FMA copy when the CPU has it (see `simd`).
    #[inline]
    #[allow(unsafe_code)] // calls the FMA copy once its run-time check passed
    fn at(&self, stage: usize, px: i64, py: i64, three_d: bool) -> Coords {
        #[cfg(target_arch = "x86_64")]
        if crate::simd::avx2() {
            // SAFETY: simd::avx2() found FMA on this CPU, all the copy enables.
            return unsafe { self.at_fma(stage, px, py, three_d) };
        }
        self.at_with(fused_mul_add, stage, px, py, three_d)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma")]
    fn at_fma(&self, stage: usize, px: i64, py: i64, three_d: bool) -> Coords {
        self.at_with(f32::mul_add, stage, px, py, three_d)
    }

    /// [`Self::at`] with `fma` the fused multiply-add (one rounding either way).
    #[inline(always)]
    fn at_with(
        &self,
        fma: impl Fn(f32, f32, f32) -> f32,
        stage: usize,
        px: i64,
        py: i64,
        three_d: bool,
    ) -> Coords {
        let (x, y) = (px as f32, self.axis.row(py) as f32);
        let eval = |p: &Plane| fma(p.dady, y, fma(p.dadx, x, p.a0));
        let [s, t, q, r] = match stage {
            0 => &self.first,
            1 => &self.second,
            k => &self.more[k - 2],
        };
        let oow = 1.0 / eval(&self.shared[0]);
        let (s, t, q) = (eval(s) * oow, eval(t) * oow, eval(q) * oow);
        let rq = 1.0 / q;
        let r = if three_d { eval(r) * oow * rq } else { 0.0 };
        [s * rq, t * rq, r]
    }

    /// The primary colour at window pixel (px, py). Runs the FMA copy when the CPU has
    /// it (see `simd`).
    #[inline]
    #[allow(unsafe_code)] // calls the FMA copy once its run-time check passed
    fn color(&self, px: i64, py: i64) -> [f32; 4] {
        #[cfg(target_arch = "x86_64")]
        if crate::simd::avx2() {
            // SAFETY: simd::avx2() found FMA on this CPU, all the copy enables.
            return unsafe { self.color_fma(px, py) };
        }
        self.color_with(fused_mul_add, px, py)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma")]
    fn color_fma(&self, px: i64, py: i64) -> [f32; 4] {
        self.color_with(f32::mul_add, px, py)
    }

    /// [`Self::color`] with `fma` the fused multiply-add.
    #[inline(always)]
    fn color_with(&self, fma: impl Fn(f32, f32, f32) -> f32, px: i64, py: i64) -> [f32; 4] {
        let (x, y) = (px as f32, self.axis.row(py) as f32);
        let eval = |p: &Plane| fma(p.dady, y, fma(p.dadx, x, p.a0));
        let oow = 1.0 / eval(&self.shared[0]);
        let c = |k: usize| (eval(&self.shared[k]) * oow).clamp(0.0, 1.0);
        [c(1), c(2), c(3), c(4)]
    }
}

/// What a triangle carries besides positions and primary colours.
#[derive(Clone, Copy, Debug, Default)]
pub struct Extras<'a> {
    /// GL_FLAT: the colour is constant (llvmpipe then skips the perspective divide,
    /// which can otherwise move a constant colour by one unit).
    pub flat: bool,
    /// The positions are llvmpipe's window's (a framebuffer object's, drawn y up): depth
    /// comes from llvmpipe's own plane (`TriangleSetup::exact_z`).
    pub llvmpipe_depth: bool,
    /// Coverage is tested at pixel centres only (no multisample rasterization): a
    /// triangle whose bounding box holds no centre covers nothing and is not set up
    /// (in quad_strips, the slivers between rows of centres).
    pub centres_only: bool,
    /// Per-vertex secondary colours, added to the primary colour at each fragment
    /// (GL_SEPARATE_SPECULAR_COLOR).
    pub secondary: Option<[[f32; 4]; 3]>,
    /// Per-vertex inputs of a fragment [`Shader`], interpolated perspective-correctly.
    pub varyings: Option<[[f32; VARYINGS]; 3]>,
    /// Per-vertex fog coordinates and the fog applied per fragment.
    pub fog: Option<([f32; 3], Fog)>,
    /// GL_POLYGON_STIPPLE's 32×32 pattern (row y % 32, bit x % 32 from the left).
    pub stipple: Option<[u32; 32]>,
    /// Per-vertex texture coordinates and positions, when the draw textures or
    /// [`crate::primitive::DrawState::exact_color`] asks for llvmpipe's colour planes
    /// (then with no unit).
    pub tex: Option<TexInputs<'a>>,
}

/// What a textured triangle's texture-coordinate setup needs per vertex.
#[derive(Clone, Copy, Debug)]
pub struct TexInputs<'a> {
    /// Each texture unit's s, t, r, q (the vertices' own: copied, they cost a memcpy
    /// per triangle).
    pub coords: [&'a [[f32; 4]; TEX_UNITS]; 3],
    /// One bit per texture unit that textures.
    pub units: u8,
    /// Window x, y in llvmpipe's space (along `axis`), rounded as Mesa's draw module
    /// rounds them (see `primitive::ViewportTransform::gallium`).
    pub gallium: [[f32; 2]; 3],
    /// llvmpipe's y axis in the framebuffer drawn into.
    pub axis: YAxis,
    /// A unit samples a 3D texture: r is interpolated too.
    pub three_d: bool,
    /// The vertices' fog coordinates, set up with llvmpipe's planes too (only for
    /// [`crate::primitive::DrawState::exact_color`]).
    pub fog: Option<[f32; 3]>,
}

/// Pixels per block of the vectorized span loop.
const LANES: usize = 8;

/// How many extra values [`TriangleSetup`] can interpolate for a fragment shader.
pub const VARYINGS: usize = 6;

/// Computes a fragment's colour from its interpolated varyings (Phong shading).
pub type Shader<'a> = &'a (dyn Fn(&[f32; VARYINGS]) -> [f32; 4] + Sync);

impl TriangleSetup {
    /// Sets up the triangle, or None when it is degenerate (zero area after snapping) or a
    /// coordinate is not finite.
    pub fn new(v: [&RasterVertex; 3], extras: &Extras) -> Option<Self> {
        let p = snap_positions([&v[0].pos, &v[1].pos, &v[2].pos]);
        Self::new_snapped(v, &p, extras)
    }

    /// [`Self::new`] with the vertices' snapped positions `p` (from [`snap_positions`])
    /// already computed.
    ///
    /// Plain loops rather than `array::map` / `array::from_fn`: callgrind showed their
    /// closures left uninlined here (tiny bench: a call per plane and per coordinate).
    #[inline(always)]
    pub fn new_snapped(
        v: [&RasterVertex; 3],
        p: &[(i64, i64); 3],
        extras: &Extras,
    ) -> Option<Self> {
        let min = (
            p[0].0.min(p[1].0).min(p[2].0),
            p[0].1.min(p[1].1).min(p[2].1),
        );
        let max = (
            p[0].0.max(p[1].0).max(p[2].0),
            p[0].1.max(p[1].1).max(p[2].1),
        );
        // Pixel i samples at fixed i·ONE (see `snap`): no centre in [lo, hi] when the
        // largest multiple of ONE at or below hi is below lo (`pixel_bounds` is empty).
        // First, as it needs the snapped positions only (a triangle failing the checks
        // below is dropped too).
        let no_centre = |lo: i64, hi: i64| hi.div_euclid(ONE) * ONE < lo;
        if extras.centres_only && (no_centre(min.0, max.0) || no_centre(min.1, max.1)) {
            return None;
        }
        for v in &v {
            if !(v.pos[0].is_finite()
                & v.pos[1].is_finite()
                & v.pos[2].is_finite()
                & v.pos[3].is_finite())
            {
                return None;
            }
        }
        let area = snapped_area(p);
        if area == 0 {
            return None;
        }
        let (p0, p1, p2) = if area > 0 {
            (p[0], p[1], p[2])
        } else {
            (p[0], p[2], p[1])
        };
        let edges = [Edge::new(p0, p1), Edge::new(p1, p2), Edge::new(p2, p0)];

        // Attribute planes from the float positions, relative to vertex 0.
        let (x0, y0) = (v[0].pos[0], v[0].pos[1]);
        let (dx1, dy1) = (v[1].pos[0] - x0, v[1].pos[1] - y0);
        let (dx2, dy2) = (v[2].pos[0] - x0, v[2].pos[1] - y0);
        let det = dx1 * dy2 - dx2 * dy1;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let inv_det = 1.0 / det;
        let plane = |a0: f32, a1: f32, a2: f32| {
            let (da1, da2) = (a1 - a0, a2 - a0);
            Plane {
                a0,
                dadx: (da1 * dy2 - da2 * dy1) * inv_det,
                dady: (da2 * dx1 - da1 * dx2) * inv_det,
            }
        };
        let inv_w = [v[0].pos[3], v[1].pos[3], v[2].pos[3]];
        // An attribute given per vertex, times 1/w: its perspective-correct plane.
        let plane_w = |a: [f32; 3]| plane(a[0] * inv_w[0], a[1] * inv_w[1], a[2] * inv_w[2]);
        let zero = Plane {
            a0: 0.0,
            dadx: 0.0,
            dady: 0.0,
        };
        // A flat triangle's colour is `flat_color`: its planes would never be read.
        let mut color = [zero; 4];
        if !extras.flat {
            for (c, out) in color.iter_mut().enumerate() {
                *out = plane_w([v[0].color[c], v[1].color[c], v[2].color[c]]);
            }
        }
        let flat_color = extras.flat.then_some(v[0].color);
        let secondary = extras.secondary.as_ref().map(|s| {
            let mut planes = [zero; 3];
            for (c, out) in planes.iter_mut().enumerate() {
                *out = plane_w([s[0][c], s[1][c], s[2][c]]);
            }
            planes
        });
        let varyings = extras.varyings.as_ref().map(|s| {
            let mut planes = [zero; VARYINGS];
            for (c, out) in planes.iter_mut().enumerate() {
                *out = plane_w([s[0][c], s[1][c], s[2][c]]);
            }
            planes
        });
        let fog = extras.fog.map(|(c, state)| (plane_w(c), state));
        let tex = match &extras.tex {
            Some(t) => Some(TexPlanes::new(v, t)?),
            None => None,
        };
        // Built in the Option it is returned in, and the stipple copied only when set:
        // moving the setup or its 132-byte stipple field cost a memcpy per triangle.
        let (exact_z, corner_a0) = match extras.llvmpipe_depth.then(|| llvmpipe_depth(v)).flatten()
        {
            Some((plane, corner)) => (Some(plane), corner),
            None => (None, 0.0),
        };
        let mut setup = Some(TriangleSetup {
            tex,
            stipple: None,
            fog,
            flat_color,
            secondary,
            varyings,
            edges,
            min,
            max,
            origin: (x0, y0),
            z: plane(v[0].pos[2], v[1].pos[2], v[2].pos[2]),
            inv_w: plane(inv_w[0], inv_w[1], inv_w[2]),
            color,
            exact_z,
            exact_z_samples: (corner_a0, (0.0, 0.0)),
            z_offset: 0.0,
        });
        if let (Some(setup), Some(stipple)) = (&mut setup, &extras.stipple) {
            setup.stipple = Some(*stipple);
        }
        setup
    }

    /// glPolygonOffset: moves the depth plane by factor·max(|dz/dx|, |dz/dy|) plus
    /// `units` times the depth buffer's resolution (`mrd`, 1/(2^bits − 1)).
    pub fn offset_depth(&mut self, factor: f32, units: f32, mrd: f32) {
        let slope = self.z.dadx.abs().max(self.z.dady.abs());
        self.shift_depth(factor * slope + units * mrd);
    }

    /// Moves the depth plane by `offset`.
    fn shift_depth(&mut self, offset: f32) {
        self.z.a0 += offset;
        if let Some(z) = self.exact_z.as_mut() {
            z.a0 += offset;
        }
    }

    /// Adds `offset` to each pixel's depth after it is interpolated, as llvmpipe does
    /// (the sum rounds differently from a moved plane's: a float depth buffer keeps
    /// the last bit).
    pub fn offset_pixels(&mut self, offset: f32) {
        self.z_offset = offset;
    }

    /// The depth at pixel (px, py) ([`Self::exact_z`], else the plane at the centre
    /// (cx, cy) from the origin).
    #[inline(always)]
    fn depth_at(&self, px: i64, py: i64, (cx, cy): (f32, f32)) -> f32 {
        let z = match &self.exact_z {
            Some(p) => {
                let (sx, sy) = self.exact_z_samples.1;
                exact_plane(p, px as f32 + sx, py as f32 + sy)
            }
            None => self.z.a0 + self.z.dadx * cx + self.z.dady * cy,
        };
        z + self.z_offset
    }

    /// Calls `pixel(px, py)` for each covered pixel inside `clip`, bottom row first, left
    /// to right (for the tests).
    #[cfg(test)]
    fn scan(&self, clip: &ClipRect, mut pixel: impl FnMut(i64, i64)) {
        self.spans(clip, |py, lo, hi| (lo..hi).for_each(|px| pixel(px, py)));
    }

    /// The pixels [x_start, x_end) × [y_start, y_end) whose centres the bounding box
    /// holds, inside `clip`.
    #[inline(always)]
    fn pixel_bounds(&self, clip: &ClipRect) -> [i64; 4] {
        // Pixel i samples at fixed i·256 (see `snap`); cover [min, max].
        let y_start = self.min.1.div_euclid(ONE) + i64::from(self.min.1.rem_euclid(ONE) != 0);
        let x_start = self.min.0.div_euclid(ONE) + i64::from(self.min.0.rem_euclid(ONE) != 0);
        [
            x_start.max(clip.x0 as i64),
            y_start.max(clip.y0 as i64),
            (self.max.0.div_euclid(ONE) + 1).min(clip.x1 as i64),
            (self.max.1.div_euclid(ONE) + 1).min(clip.y1 as i64),
        ]
    }

    /// Calls `span(py, lo, hi)` for each row's covered pixels lo..hi inside `clip`, bottom
    /// row first. Each span comes from solving the three edge inequalities exactly in
    /// integers, so coverage is the same as testing every pixel centre.
    #[inline(always)]
    fn spans(&self, clip: &ClipRect, mut span: impl FnMut(i64, i64, i64)) {
        let [x_start, y_start, x_end, y_end] = self.pixel_bounds(clip);
        // Narrow triangles test each pixel centre of their rows with the edge functions
        // stepped along x: the same inequalities without the three 64-bit divisions a
        // row costs otherwise (perf showed them as most of a small triangle's time).
        let narrow = x_end - x_start <= NARROW_SPAN;
        for py in y_start..y_end {
            if let Some((lo, hi)) = self.row_span(py, (x_start, x_end), narrow) {
                span(py, lo, hi);
            }
        }
    }

    /// Row `py`'s covered pixels lo..hi (lo < hi) within x_start..x_end, if any: the
    /// three edge inequalities solved exactly in integers, by stepping along x when
    /// `narrow` (see [`Self::spans`]).
    #[inline(always)]
    fn row_span(&self, py: i64, (x_start, x_end): (i64, i64), narrow: bool) -> Option<(i64, i64)> {
        let fy = py * ONE;
        let (mut lo, mut hi) = (x_start, x_end);
        if narrow {
            let mut value = [0i64; 3];
            let mut step = [0i64; 3];
            for (i, e) in self.edges.iter().enumerate() {
                step[i] = -e.dy * ONE;
                value[i] = e.row_start(fy) + step[i] * x_start;
            }
            // Covered pixels of a row are contiguous (the triangle is convex).
            lo = x_end;
            for px in x_start..x_end {
                if (value[0] > 0) & (value[1] > 0) & (value[2] > 0) {
                    lo = lo.min(px);
                    hi = px + 1;
                } else if lo < x_end {
                    break;
                }
                for i in 0..3 {
                    value[i] += step[i];
                }
            }
            return (lo < hi).then_some((lo, hi));
        }
        for e in &self.edges {
            // E(px) = c + k·px must be > 0.
            let c = e.row_start(fy);
            let k = -e.dy * ONE;
            match k.signum() {
                0 if c <= 0 => hi = lo,
                1 => lo = lo.max((-c).div_euclid(k) + 1),
                -1 => hi = hi.min(-((-c).div_euclid(-k))),
                _ => {}
            }
        }
        (lo < hi).then_some((lo, hi))
    }

    /// The texel of `texture` (the draw's stage `stage`) at window pixel (px, py), the
    /// level of detail from the pixel's 2×2 quad.
    /// `last_quad` keeps the coordinates of the quad last used (both pixels of a quad's
    /// row share them).
    fn texel_at(
        &self,
        texture: &Texturing,
        stage: usize,
        px: i64,
        py: i64,
        last_quad: &QuadCache,
    ) -> Option<[f32; 4]> {
        let planes = self.tex.as_ref()?;
        let three_d = texture.coords_read() == 3;
        let vector = texture.needs_vector();
        if !texture.needs_lod() {
            return Some(texture.sample(planes.at(stage, px, py, three_d), None));
        }
        let corners = texture.quad(px, py);
        let (quad, lod) = match last_quad.get() {
            Some((key, coords, lod)) if key == corners[0] => (coords, lod),
            _ => {
                let at = |k: usize| planes.at(stage, corners[k].0, corners[k].1, three_d);
                let coords = [at(0), at(1), at(2)];
                let lod = if vector {
                    None
                } else {
                    texture.quad_lod(&coords)
                };
                last_quad.set(Some((corners[0], coords, lod)));
                (coords, lod)
            }
        };
        // Three of a quad's four pixels are its reference pixels: the same values.
        // (Compared one by one: the iterator's search was 80 instructions a pixel.)
        let st = if (px, py) == corners[0] {
            quad[0]
        } else if (px, py) == corners[1] {
            quad[1]
        } else if (px, py) == corners[2] {
            quad[2]
        } else {
            planes.at(stage, px, py, three_d)
        };
        if vector {
            // The quad beside it in llvmpipe's 4×2 vector.
            let partner = corners.map(|(x, y)| planes.at(stage, x ^ 2, y, three_d));
            return Some(texture.sample_in_vector(st, &quad, &partner));
        }
        Some(match lod {
            Some(lod) => texture.sample_lod(st, lod),
            None => texture.sample(st, Some(&quad)),
        })
    }

    /// The fragment colour at window pixel (px, py), centre offset `centre` from the
    /// setup origin: the texels of the draw's stages, then [`Self::color_at`].
    #[inline]
    fn shade(
        &self,
        px: i64,
        py: i64,
        centre: (f32, f32),
        shader: Option<Shader>,
        texture: Option<&Stages>,
        last_quads: &[QuadCache; TEX_UNITS],
    ) -> [f32; 4] {
        let (cx, cy) = centre;
        let mut texels = [[0.0; 4]; TEX_UNITS];
        let texel = texture.and_then(|stages| {
            for (k, stage) in stages.iter().enumerate() {
                texels[k] = self.texel_at(stage, k, px, py, &last_quads[k])?;
            }
            let primary = self.tex.as_ref()?.color(px, py);
            Some((stages, &texels[..stages.len()], primary))
        });
        // llvmpipe's planes set up without texturing ([`Extras::exact_color`]).
        let exact = match texel {
            None => self.tex.as_ref().map(|t| t.color(px, py)),
            Some(_) => None,
        };
        let fog = self.tex.as_ref().and_then(|t| t.fog(px, py));
        self.color_at(cx, cy, shader, (texel, exact, fog))
    }

    /// The colour at pixel centre offset (cx, cy) from the setup origin, with `texel`
    /// through the texture environment when texturing; `exact`, the colour from
    /// llvmpipe's planes, and `fog`, the fog coordinate from them, replace the
    /// interpolated ones when given.
    #[inline]
    fn color_at(
        &self,
        cx: f32,
        cy: f32,
        shader: Option<Shader>,
        (texel, exact, fog): (Option<StageTexels>, Option<[f32; 4]>, Option<f32>),
    ) -> [f32; 4] {
        let eval = |p: &Plane| p.a0 + p.dadx * cx + p.dady * cy;
        // w (from the 1/w plane) for what is interpolated here; a textured, flat or
        // exact (llvmpipe-plane) colour does without (its division was a tenth of the
        // per-pixel colour's time), and NaN marks it unread.
        let own_color = texel.is_some() || exact.is_some() || self.flat_color.is_some();
        let needs_w =
            !own_color || shader.is_some() || self.secondary.is_some() || self.fog.is_some();
        let w = if needs_w {
            1.0 / eval(&self.inv_w)
        } else {
            f32::NAN
        };
        let mut color = match (shader, &self.varyings) {
            (Some(shade), Some(planes)) => shade(&planes.map(|p| eval(&p) * w)),
            _ => match (self.flat_color, texel) {
                (Some(c), _) => c,
                // A textured fragment's colour, from llvmpipe's planes.
                (None, Some((_, _, primary))) => primary,
                (None, None) => {
                    exact.unwrap_or_else(|| self.color.map(|p| (eval(&p) * w).clamp(0.0, 1.0)))
                }
            },
        };
        if let Some((stages, texels, _)) = texel {
            color = stages.apply_envs(color, texels);
        }
        if let Some(secondary) = &self.secondary {
            // With fog, the sum is not clamped before the fog colour is mixed in (as
            // Mesa's fragment program does); only the result is.
            let clamp = self.fog.is_none();
            for (c, plane) in color.iter_mut().zip(secondary) {
                *c += (eval(plane) * w).clamp(0.0, 1.0);
                if clamp {
                    *c = c.min(1.0);
                }
            }
        }
        if let Some((plane, state)) = &self.fog {
            color = state.apply(color, fog.unwrap_or_else(|| eval(plane) * w));
            if self.secondary.is_some() {
                color = color.map(|c| c.clamp(0.0, 1.0));
            }
        }
        color
    }

    /// Rasterizes into the band `fb` through the fragment operations `ops`, inside
    /// `clip`. The stencil and depth tests run before the colour is computed. With a
    /// `shader` (and varyings set up), the shader's colour replaces the interpolated one.
    pub fn rasterize(
        &self,
        clip: &ClipRect,
        shader: Option<Shader>,
        texture: Option<&Stages>,
        fragments: &mut Fragments,
    ) {
        match (fragments.target.sample, fragments.ops.multisample) {
            (Some(0), Some(ops)) if !fragments.target.more.is_empty() => {
                self.rasterize_samples(clip, shader, texture, fragments, ops)
            }
            // Drawn with sample 0, every sample at once.
            (Some(_), Some(_)) => {}
            // Single-sample, or GL_MULTISAMPLE off: every sample takes the centre's.
            _ => self.rasterize_pixels(clip, shader, texture, fragments),
        }
    }

    /// [`Self::rasterize`] into every sample of a multisample buffer at once (the band's
    /// `more` planes beside sample 0's): coverage, depth and stencil per sample (the
    /// copies [`Self::at_sample`] makes), the colour computed once per pixel at its
    /// centre and written to each sample that takes it, as llvmpipe shades a pixel once
    /// for all its samples.
    fn rasterize_samples(
        &self,
        clip: &ClipRect,
        shader: Option<Shader>,
        texture: Option<&Stages>,
        fragments: &mut Fragments,
        ms: SampleOps,
    ) {
        let (ops, fb) = (&fragments.ops, &mut *fragments.target);
        let mut more = std::mem::take(&mut fb.more);
        let n = 1 + more.len();
        let copies: Vec<Self> = (0..n).map(|k| self.at_sample(k, ms.y_down)).collect();
        let texture = texture.filter(|_| self.tex.is_some());
        let band = ClipRect {
            y0: clip.y0.max(fb.y0 as i32),
            y1: clip.y1.min((fb.y0 + fb.rows) as i32),
            ..*clip
        };
        #[cfg(target_arch = "x86_64")]
        #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
        if let Some(shading) = self
            .lane_shading(texture, ops, fb)
            .filter(|_| shader.is_none() && fb.width % 2 == 0)
        {
            let samples = (copies.as_slice(), ms.mask);
            // SAFETY: lane_shading found AVX2 and FMA (simd::avx2()).
            unsafe { self.lane_blocks(&band, shading, samples, None, ops, (fb, &mut more)) };
            fb.more = more;
            return;
        }
        let (width, y0) = (fb.width, fb.y0 as i64);
        // Each sample's spans, row by row (bottom first).
        let spans: Vec<Vec<(i64, i64, i64)>> = copies
            .iter()
            .map(|c| {
                let mut rows = Vec::new();
                c.spans(&band, |py, lo, hi| rows.push((py, lo, hi)));
                rows
            })
            .collect();
        let rows = spans.iter().flat_map(|s| s.first().zip(s.last()));
        let (first, last) = rows.fold((i64::MAX, i64::MIN), |(a, b), (f, l)| {
            (a.min(f.0), b.max(l.0))
        });
        let color_first = ops.color_before_depth();
        let mut next = vec![0usize; n];
        let mut row_spans = vec![None; n];
        for py in first..=last {
            for k in 0..n {
                row_spans[k] = None;
                if let Some(&(row, lo, hi)) = spans[k].get(next[k]).filter(|s| s.0 == py) {
                    debug_assert_eq!(row, py);
                    row_spans[k] = Some((lo, hi));
                    next[k] += 1;
                }
            }
            let covered = row_spans.iter().flatten();
            let (lo, hi) =
                covered.fold((i64::MAX, i64::MIN), |(a, b), &(l, h)| (a.min(l), b.max(h)));
            if lo >= hi {
                continue;
            }
            let cy = py as f32 + 0.5 - self.origin.1;
            let row = (py - y0) as usize * width;
            let pattern = self.stipple.map(|rows| rows[py.rem_euclid(32) as usize]);
            let last_quads: [QuadCache; TEX_UNITS] = Default::default();
            for px in lo..hi {
                if pattern.is_some_and(|row| row & (1 << (31 - px.rem_euclid(32))) == 0) {
                    continue;
                }
                let cx = px as f32 + 0.5 - self.origin.0;
                let index = row + px as usize;
                let mut shaded: Option<[f32; 4]> = None;
                let mut memo = None;
                let mut color = || {
                    *shaded.get_or_insert_with(|| {
                        self.shade(px, py, (cx, cy), shader, texture, &last_quads)
                    })
                };
                for (k, copy) in copies.iter().enumerate() {
                    let inside = row_spans[k].is_some_and(|(l, h)| px >= l && px < h);
                    if !inside || ms.mask & (1 << k) == 0 {
                        continue;
                    }
                    let target: &mut Target = if k == 0 { &mut *fb } else { &mut more[k - 1] };
                    let z = copy.depth_at(px, py, (cx, cy));
                    if color_first {
                        // The alpha test needs the colour before the depth test.
                        let Some(c) = sample_alpha(k, ms, color()) else {
                            continue;
                        };
                        if ops.alpha_passes(&c) && ops.depth_test_fast(target, index, z) {
                            target.samples += u64::from(ops.count);
                            ops.write_color(target, index, &c);
                        }
                    } else if ops.depth_test_fast(target, index, z) {
                        target.samples += u64::from(ops.count);
                        ops.write_sample_color(target, index, &color(), &mut memo);
                    }
                }
            }
        }
        fb.more = more;
    }

    /// The triangle as sample `k` of a multisample buffer sees it: coverage and depth
    /// at the sample's point (1/256 pixel from each pixel centre), the colour and the
    /// other attributes still at the centre (llvmpipe shades once per pixel). The
    /// triangle moves by −offset for coverage; the depth plane's constant takes the step
    /// to the sample. `down`: the buffer is a window's (see [`Multisample::offset`]).
    fn at_sample(&self, k: usize, down: bool) -> Self {
        let (ox, oy) = Multisample::offset(k, down);
        let mut at = self.clone();
        at.move_coverage((-ox, -oy));
        let (dx, dy) = (ox as f32 / ONE as f32, oy as f32 / ONE as f32);
        at.z.a0 += self.z.dadx * dx + self.z.dady * dy;
        // llvmpipe's multisample plane, evaluated at the sample's point in the pixel.
        if let Some(z) = at.exact_z.as_mut() {
            z.a0 = self.exact_z_samples.0;
            at.exact_z_samples.1 = (0.5 + dx, 0.5 + dy);
        }
        at
    }

    /// Moves the pixels the triangle covers by (dx, dy) (1/256 pixel), its attribute
    /// planes staying where they are.
    pub fn move_coverage(&mut self, (dx, dy): (i64, i64)) {
        for e in &mut self.edges {
            e.ax += dx;
            e.ay += dy;
        }
        self.min = (self.min.0 + dx, self.min.1 + dy);
        self.max = (self.max.0 + dx, self.max.1 + dy);
    }

    /// [`Self::rasterize`] at pixel centres.
    fn rasterize_pixels(
        &self,
        clip: &ClipRect,
        shader: Option<Shader>,
        texture: Option<&Stages>,
        fragments: &mut Fragments,
    ) {
        let (ops, fb) = (&fragments.ops, &mut *fragments.target);
        let texture = texture.filter(|_| self.tex.is_some());
        let band = ClipRect {
            y0: clip.y0.max(fb.y0 as i32),
            y1: clip.y1.min((fb.y0 + fb.rows) as i32),
            ..*clip
        };
        let width = fb.width;
        let y0 = fb.y0 as i64;
        // The common case runs in blocks of LANES pixels the compiler vectorizes:
        // no stencil, an 8-bit colour buffer, no shader, no secondary colour, no logic
        // op, nothing that needs the colour before the depth test (blending is done
        // lane by lane). It computes exactly what the general per-pixel path computes.
        let blocks = ops.stencil.is_none()
            && !fb.precision.is_wide()
            && !ops.color_before_depth()
            && ops.logic_op.is_none()
            && shader.is_none()
            && self.secondary.is_none()
            && self.fog.is_none()
            && self.stipple.is_none()
            && texture.is_none();
        if blocks && width >= LANES && self.fits_small_blocks() {
            let bounds = self.pixel_bounds(&band);
            if bounds[2] - bounds[0] <= LANES as i64 {
                return self.small_blocks(bounds, ops, fb);
            }
        }
        // Narrow triangles (the small ones of tessellated models) have few quads to a
        // row and go row by row: the quad walk's rows cost more than it saves there
        // (callgrind, spheres_textured at 320×240: 860 M instructions row by row, 891 M
        // in quads).
        let wide = self.max.0 - self.min.0 > NARROW_SPAN * ONE;
        if let Some(stages) = texture.filter(|s| !s.is_empty()) {
            #[cfg(target_arch = "x86_64")]
            #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
            if let Some(shading @ lane_blocks::Shading::Textured(..)) = self
                .lane_shading(Some(stages), ops, fb)
                .filter(|_| shader.is_none())
            {
                let single = (std::slice::from_ref(self), 1);
                // SAFETY: lane_shading found AVX2 and FMA (simd::avx2()).
                return unsafe {
                    self.lane_blocks(&band, shading, single, Some(stages), ops, (fb, &mut []))
                };
            }
            if wide {
                return self.textured_quads(&band, shader, stages, ops, fb);
            }
        }
        let color_first = ops.color_before_depth();
        self.spans(&band, |py, lo, hi| {
            let cy = py as f32 + 0.5 - self.origin.1;
            let row = (py - y0) as usize * width;
            let mut px = lo;
            if blocks {
                px = self.row_blocks(px, hi, cy, row, ops, fb);
            }
            let pattern = self.stipple.map(|rows| rows[py.rem_euclid(32) as usize]);
            let last_quads: [QuadCache; TEX_UNITS] = Default::default();
            for px in px..hi {
                let at = ((px, py), (cy, row, pattern));
                self.pixel(at, shader, texture, &last_quads, (ops, color_first), fb);
            }
        });
    }

    /// One pixel (px, py) of [`Self::rasterize_pixels`]'s per-pixel paths: the stipple
    /// (`pattern`, the row's), the depth test (after the alpha test when `color_first`)
    /// and the colour written. `cy`: the centre's y from the origin; `row`: the row's
    /// first index in the target.
    #[inline(always)]
    #[allow(clippy::type_complexity)]
    fn pixel(
        &self,
        ((px, py), (cy, row, pattern)): ((i64, i64), (f32, usize, Option<u32>)),
        shader: Option<Shader>,
        texture: Option<&Stages>,
        last_quads: &[QuadCache; TEX_UNITS],
        (ops, color_first): (&FragmentOps, bool),
        fb: &mut Target,
    ) {
        if pattern.is_some_and(|row| row & (1 << (31 - px.rem_euclid(32))) == 0) {
            return;
        }
        let cx = px as f32 + 0.5 - self.origin.0;
        let index = row + px as usize;
        let z = self.depth_at(px, py, (cx, cy));
        let color = || self.shade(px, py, (cx, cy), shader, texture, last_quads);
        if color_first {
            // The alpha test needs the colour before the depth test.
            let c = color();
            if ops.alpha_passes(&c) && ops.depth_test_fast(fb, index, z) {
                fb.samples += u64::from(ops.count);
                ops.write_color(fb, index, &c);
            }
        } else if ops.depth_test_fast(fb, index, z) {
            fb.samples += u64::from(ops.count);
            ops.write_color(fb, index, &color());
        }
    }

    /// [`Self::rasterize_pixels`] of a textured triangle, 2×2 quad by 2×2 quad
    /// (llvmpipe's quads, aligned in its y axis): the two rows of a quad are walked
    /// together, so that its four pixels run one after another and share the quad's
    /// reference coordinates and level of detail ([`Self::texel_at`]'s cache), where a
    /// walk row by row computed them once for each row of the quad. Each pixel's
    /// fragment is the one the row walk makes (a triangle writes each pixel once, so
    /// the order within it changes nothing).
    fn textured_quads(
        &self,
        band: &ClipRect,
        shader: Option<Shader>,
        stages: &Stages,
        ops: &FragmentOps,
        fb: &mut Target,
    ) {
        let [x_start, y_start, x_end, y_end] = self.pixel_bounds(band);
        let Some(axis) = stages.iter().next().map(Texturing::y_axis) else {
            return;
        };
        let (width, y0) = (fb.width, fb.y0 as i64);
        let color_first = ops.color_before_depth();
        let mut py = y_start;
        while py < y_end {
            // py's quads' two rows are drawn together when py is the lower of them.
            let [top, next] = axis.quad_rows(py);
            let pair = py == top.min(next) && py + 1 < y_end;
            let row = |py| self.quad_row(py, (x_start, x_end), (y0, width));
            let rows = [row(py), if pair { row(py + 1) } else { None }];
            py += 1 + i64::from(pair);
            let covered = rows.iter().flatten();
            let (lo, hi) = covered.fold((i64::MAX, i64::MIN), |(a, b), r| (a.min(r.1), b.max(r.2)));
            if lo >= hi {
                continue;
            }
            let last_quads: [QuadCache; TEX_UNITS] = Default::default();
            let mut x0 = lo & !1;
            while x0 < hi {
                for &(py, l, h, cy, row, pattern) in rows.iter().flatten() {
                    for px in x0.max(l)..(x0 + 2).min(h) {
                        let at = ((px, py), (cy, row, pattern));
                        let texture = Some(stages);
                        self.pixel(at, shader, texture, &last_quads, (ops, color_first), fb);
                    }
                }
                x0 += 2;
            }
        }
    }

    /// Row `py`'s part in [`Self::textured_quads`]: py, its covered pixels lo..hi
    /// within `x_range`, the centre's y from the origin, the row's first index in the
    /// target (`y0` its first row, `width` its width) and its stipple row.
    #[inline(always)]
    #[allow(clippy::type_complexity)]
    fn quad_row(
        &self,
        py: i64,
        (x_start, x_end): (i64, i64),
        (y0, width): (i64, usize),
    ) -> Option<(i64, i64, i64, f32, usize, Option<u32>)> {
        let (l, h) = self.row_span(py, (x_start, x_end), false)?;
        let cy = py as f32 + 0.5 - self.origin.1;
        let pattern = self.stipple.map(|rows| rows[py.rem_euclid(32) as usize]);
        Some((py, l, h, cy, (py - y0) as usize * width, pattern))
    }

    /// The lowest and highest snapped fixed-point y of the triangle's vertices.
    pub fn y_range(&self) -> (i64, i64) {
        (self.min.1, self.max.1)
    }

    /// The number of pixels of the triangle's bounding box inside `clip` (a cost
    /// estimate: whether splitting it across threads pays).
    pub fn area_estimate(&self, clip: &ClipRect) -> i64 {
        let w = (self.max.0 / ONE).min(clip.x1 as i64) - (self.min.0 / ONE).max(clip.x0 as i64);
        let h = (self.max.1 / ONE).min(clip.y1 as i64) - (self.min.1 / ONE).max(clip.y0 as i64);
        w.max(0) * h.max(0)
    }

    /// The fragments the triangle produces inside `clip` (for the tests).
    #[cfg(test)]
    fn fragments(&self, clip: &ClipRect, emit: &mut dyn FnMut(&Fragment)) {
        self.scan(clip, |px, py| {
            let (cx, cy) = (
                px as f32 + 0.5 - self.origin.0,
                py as f32 + 0.5 - self.origin.1,
            );
            emit(&Fragment {
                x: px as i32,
                y: py as i32,
                z: self.z.a0 + self.z.dadx * cx + self.z.dady * cy,
                color: self.shade(px, py, (cx, cy), None, None, &Default::default()),
            });
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fragment::FragmentOps;

    fn vertex(x: f32, y: f32) -> RasterVertex {
        RasterVertex {
            pos: [x, y, 0.5, 1.0],
            color: [1.0, 0.5, 0.25, 1.0],
        }
    }

    fn covered(v: [RasterVertex; 3]) -> Vec<(i32, i32)> {
        let mut out = Vec::new();
        if let Some(t) = TriangleSetup::new([&v[0], &v[1], &v[2]], &Extras::default()) {
            let clip = ClipRect {
                x0: -100,
                y0: -100,
                x1: 100,
                y1: 100,
            };
            t.fragments(&clip, &mut |f| out.push((f.x, f.y)));
        }
        out.sort();
        out
    }

    /// A triangle whose bounding box holds no pixel centre covers nothing, and with
    /// `centres_only` is not set up; one with a centre on its box's corner is.
    #[test]
    fn triangles_between_pixel_centres_are_dropped() {
        let centres_only = Extras {
            centres_only: true,
            ..Extras::default()
        };
        let setup = |v: [RasterVertex; 3], extras: &Extras| {
            TriangleSetup::new([&v[0], &v[1], &v[2]], extras).is_some()
        };
        let between = [vertex(0.6, 0.6), vertex(1.4, 0.6), vertex(0.6, 3.0)];
        assert!(covered(between).is_empty());
        assert!(setup(between, &Extras::default()));
        assert!(!setup(between, &centres_only));
        // A centre (1.5, 1.5) at the box's lower left corner: drawn by the tie rule.
        let corner = [vertex(1.5, 1.5), vertex(2.4, 1.5), vertex(1.5, 2.4)];
        assert_eq!(covered(corner), vec![(1, 1)]);
        assert!(setup(corner, &centres_only));
    }

    #[test]
    fn tie_rule_draws_left_and_bottom_edges() {
        // Right triangle with its legs through pixel centres of column 0 and row 0.
        let px = covered([vertex(0.5, 0.5), vertex(4.5, 0.5), vertex(0.5, 4.5)]);
        assert!(
            px.contains(&(0, 0)),
            "bottom-left corner on both inclusive edges"
        );
        assert!(px.contains(&(3, 0)), "bottom edge drawn");
        assert!(
            !px.contains(&(4, 0)),
            "corner on the hypotenuse (a right edge)"
        );
        assert!(px.contains(&(0, 3)));
    }

    #[test]
    fn shared_edge_covers_each_pixel_once() {
        let (a, b, c, d) = (
            vertex(0.3, 0.1),
            vertex(9.7, 1.2),
            vertex(8.1, 9.9),
            vertex(0.2, 7.7),
        );
        let mut all = covered([a, b, c]);
        all.extend(covered([a, c, d]));
        let n = all.len();
        all.sort();
        all.dedup();
        assert_eq!(n, all.len(), "a pixel was hit twice");
        // Winding does not change coverage.
        assert_eq!(covered([a, b, c]), covered([a, c, b]));
    }

    #[test]
    fn row_spans_equal_testing_every_pixel_centre() {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) as f32 / (1u64 << 31) as f32) * 40.0 - 5.0
        };
        // Big triangles (spans solved by division) and, from 500 on, small ones (spans
        // found pixel by pixel, NARROW_SPAN), some of them cut by the clip rectangle.
        for i in 0..1500 {
            let mut v = [0, 1, 2].map(|_| vertex(next(), next()));
            if i >= 500 {
                let (x, y) = (next(), next());
                for v in &mut v {
                    v.pos[0] = x + (v.pos[0] + 5.0) * 0.15;
                    v.pos[1] = y + (v.pos[1] + 5.0) * 0.15;
                }
            }
            let Some(t) = TriangleSetup::new([&v[0], &v[1], &v[2]], &Extras::default()) else {
                continue;
            };
            let clip = ClipRect {
                x0: -10,
                y0: -10,
                x1: 40,
                y1: 40,
            };
            let mut spans = Vec::new();
            t.scan(&clip, |x, y| spans.push((x, y)));
            let mut brute = Vec::new();
            for y in clip.y0 as i64..clip.y1 as i64 {
                for x in clip.x0 as i64..clip.x1 as i64 {
                    if t.edges.iter().all(|e| e.at(x * 256, y * 256) > 0) {
                        brute.push((x, y));
                    }
                }
            }
            assert_eq!(spans, brute, "triangle {v:?}");
        }
    }

    #[test]
    fn small_triangle_blocks_cover_each_pixel_centre_inside() {
        // Triangles up to 16 pixels wide and 256 tall (drawn a block per row, their
        // edge functions in i32) against testing every pixel centre in i64, some over
        // the framebuffer's right edge (the block moves left) and cut by the clip.
        let (w, h) = (40usize, 300usize);
        let ops = FragmentOps {
            stencil: None,
            depth_test: None,
            depth_write: false,
            color_mask: [true; 4],
            alpha_test: None,
            blend: None,
            logic_op: None,
            count: false,
            multisample: None,
        };
        let clip = ClipRect {
            x0: 2,
            y0: 3,
            x1: w as i32 - 3,
            y1: h as i32 - 5,
        };
        let mut seed = 99u64;
        let mut next = |range: f32| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as f32 / (1u64 << 31) as f32 * range
        };
        for i in 0..3000 {
            let (x, y) = (next(w as f32 + 4.0) - 2.0, next(h as f32));
            let (wide, tall) = (next(16.0), if i % 4 == 0 { next(255.0) } else { next(8.0) });
            let mut v = [
                vertex(x, y),
                vertex(x + wide, y + next(tall)),
                vertex(x + next(wide), y + tall),
            ];
            if i % 3 == 0 {
                // On pixel centres: edges through centres test the tie rule.
                for v in &mut v {
                    v.pos[0] = v.pos[0].floor() + 0.5;
                    v.pos[1] = v.pos[1].floor() + 0.5;
                }
            }
            let Some(t) = TriangleSetup::new([&v[0], &v[1], &v[2]], &Extras::default()) else {
                continue;
            };
            let mut fb = crate::framebuffer::Framebuffer::new(w, h, 0, 0).expect("fb");
            t.rasterize(
                &clip,
                None,
                None,
                &mut Fragments::new(&ops, &mut fb.target()),
            );
            for y in 0..h as i64 {
                for x in 0..w as i64 {
                    let inside = x >= clip.x0 as i64
                        && x < clip.x1 as i64
                        && y >= clip.y0 as i64
                        && y < clip.y1 as i64
                        && t.edges.iter().all(|e| e.at(x * 256, y * 256) > 0);
                    let drawn = fb.color[y as usize * w + x as usize] != [0; 4];
                    assert_eq!(drawn, inside, "pixel ({x}, {y}) of triangle {i}: {v:?}");
                }
            }
        }
    }

    #[test]
    fn unorm_conversion_is_round_half_even() {
        let mut samples = vec![
            0.0f32,
            0.5,
            1.5,
            2.5,
            8_388_607.5,
            8_388_608.0,
            16_777_215.0,
        ];
        let mut x = 0.3f32;
        while x < 16_777_215.0 {
            samples.push(x);
            x = x * 1.37 + 0.25;
        }
        for x in samples {
            let expected = crate::numeric::round_half_even(x as f64) as u32;
            assert_eq!(unorm_below_2_24(x), expected, "{x}");
        }
    }

    #[test]
    fn degenerate_and_non_finite_triangles_are_dropped() {
        assert!(covered([vertex(0.0, 0.0), vertex(1.0, 1.0), vertex(2.0, 2.0)]).is_empty());
        assert!(covered([vertex(f32::NAN, 0.0), vertex(1.0, 9.0), vertex(9.0, 2.0)]).is_empty());
    }
}
