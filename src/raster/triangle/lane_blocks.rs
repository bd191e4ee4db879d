//! Triangles 8 × 2 pixels at a time in AVX2's lanes: textured ones (the lanes' texture,
//! [`LaneTexture`]) into any colour buffer, and every triangle of the block path's kind
//! into a multisample buffer's samples. A block is four of llvmpipe's 2×2 quads side by
//! side, both rows of the quads together: the quads' levels are chosen once from the
//! lanes' coordinates, and each row's depth test (per sample), texels, colours and
//! environment run in eight lanes (`fragment::texture::lanes`), the colour once per
//! pixel for all its samples as llvmpipe shades it. It takes the draws whose fragment
//! operations the triangle blocks handle ([`TriangleSetup::lane_shading`]); the rest,
//! and CPUs without AVX2, keep the per-pixel paths (`textured_quads`,
//! `rasterize_samples`), whose bytes these are: the same planes, fused the same way,
//! and the same sampler arithmetic.

#![cfg(target_arch = "x86_64")]

use super::blocks::{lane_depth, Centres};
use super::{ClipRect, Plane, TexPlanes, TriangleSetup, LANES};
use crate::fragment::lanes::{passes, write_colors};
use crate::fragment::texture::{clamp_unit, LaneTexture, QuadLevels, Stages};
use crate::fragment::{CompareFunc, FragmentOps};
use crate::framebuffer::{Target, YAxis};
use crate::simd::avx2::{load, load_u32, plane, store_u32};
use std::arch::x86_64::*;

/// A plane at eight pixels of one row: `fma(dady, y, fma(dadx, x, a0))`, as
/// [`TexPlanes::at`] evaluates it.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn fused_plane(p: &Plane, x: __m256, y: __m256) -> __m256 {
    let along = _mm256_fmadd_ps(_mm256_set1_ps(p.dadx), x, _mm256_set1_ps(p.a0));
    _mm256_fmadd_ps(_mm256_set1_ps(p.dady), y, along)
}

/// `FragmentOps::alpha_passes` in lanes: `func.passes(alpha.clamp(0, 1), reference)`,
/// all bits set where it passes.
#[target_feature(enable = "avx2")]
#[inline]
fn alpha_passes(func: CompareFunc, alpha: __m256, reference: f32) -> __m256i {
    let reference = _mm256_set1_ps(reference);
    _mm256_castps_si256(passes(func, clamp_unit(alpha), reference))
}

impl TexPlanes {
    /// 1/w at eight pixels (x, y in llvmpipe's window), as [`Self::at`] and
    /// [`Self::color`] compute it.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn oow_lanes(&self, x: __m256, y: __m256) -> __m256 {
        _mm256_div_ps(_mm256_set1_ps(1.0), fused_plane(&self.shared[0], x, y))
    }

    /// Stage `stage`'s (0 or 1) s/q, t/q and (with `r`, else 0) r/q at eight pixels
    /// (x, y in llvmpipe's window) whose 1/w is `oow`: [`Self::at`]'s operations.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn coords_lanes(
        &self,
        stage: usize,
        (x, y): (__m256, __m256),
        oow: __m256,
        r: bool,
    ) -> [__m256; 3] {
        let one = _mm256_set1_ps(1.0);
        let [s, t, q, r_plane] = if stage == 0 {
            &self.first
        } else {
            &self.second
        };
        let s = _mm256_mul_ps(fused_plane(s, x, y), oow);
        let t = _mm256_mul_ps(fused_plane(t, x, y), oow);
        let q = _mm256_mul_ps(fused_plane(q, x, y), oow);
        let rq = _mm256_div_ps(one, q);
        let r = if r {
            _mm256_mul_ps(_mm256_mul_ps(fused_plane(r_plane, x, y), oow), rq)
        } else {
            _mm256_setzero_ps()
        };
        [_mm256_mul_ps(s, rq), _mm256_mul_ps(t, rq), r]
    }

    /// The primary colour at eight pixels whose 1/w is `oow`: [`Self::color`]'s
    /// operations.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn color_lanes(&self, x: __m256, y: __m256, oow: __m256) -> [__m256; 4] {
        let channel = |k: usize| clamp_unit(_mm256_mul_ps(fused_plane(&self.shared[k], x, y), oow));
        [channel(1), channel(2), channel(3), channel(4)]
    }
}

/// Where a block's colours come from.
#[derive(Clone, Copy)]
pub(super) enum Shading<'a> {
    /// The draw's one or two stages, whose textures the lanes sample, through their
    /// environments in turn.
    Textured(&'a TexPlanes, LaneTexture<'a>, Option<LaneTexture<'a>>),
    /// No texture: the flat colour, llvmpipe's colour planes, or the interpolated one.
    Plain,
}

/// What a textured block knows of its quads: each row's llvmpipe y and 1/w, and each
/// stage's coordinates of the rows and the quads' levels.
struct Quads {
    y: [__m256; 2],
    oow: [__m256; 2],
    stages: [Option<([[__m256; 3]; 2], QuadLevels)>; 2],
}

impl TriangleSetup {
    /// How the lane blocks shade this triangle, drawn with `texture` (the draw's
    /// stages, None or empty for none) and `ops` into `fb`, when they can: the CPU has
    /// AVX2, there is no wide colour buffer, alpha to coverage or to one, logic
    /// op, secondary colour, fog, stipple or 32-bit unorm depth buffer, and there are one
    /// or two textures, which the lanes sample, or none.
    pub(super) fn lane_shading<'s>(
        &'s self,
        texture: Option<&'s Stages>,
        ops: &FragmentOps,
        fb: &Target,
    ) -> Option<Shading<'s>> {
        let fits = crate::simd::avx2()
            && fb.width >= LANES
            && !fb.precision.is_wide()
            && fb.depth.as_ref().is_none_or(|(_, bits)| lane_depth(*bits))
            && ops
                .multisample
                .is_none_or(|m| !m.alpha_to_coverage && !m.alpha_to_one)
            && ops.logic_op.is_none()
            && self.secondary.is_none()
            && self.fog.is_none()
            && self.stipple.is_none();
        if !fits {
            return None;
        }
        let Some(stages) = texture.filter(|s| !s.is_empty()) else {
            return Some(Shading::Plain);
        };
        let mut stages = stages.iter();
        let (Some(first), second, None) = (stages.next(), stages.next(), stages.next()) else {
            return None;
        };
        let second = match second {
            Some(stage) => Some(stage.lanes()?),
            None => None,
        };
        Some(Shading::Textured(
            self.tex.as_ref()?,
            first.lanes()?,
            second,
        ))
    }

    /// Draws the triangle's pixels inside `band` in 8×2 blocks (see the module), into
    /// `fb` alone (`copies` is `[self]`), or into every sample of a multisample buffer:
    /// sample k (`fb` for 0, then `more[k − 1]`) where `copies[k]` covers it
    /// ([`Self::at_sample`]) and `mask` has bit k. `stages`: the draw's, for the last
    /// column of a single-sample buffer of odd width, which goes pixel by pixel (a
    /// multisample buffer's width must be even).
    ///
    /// # Safety
    /// The CPU has AVX2 and FMA (`simd::avx2()`, which [`Self::lane_shading`] asked).
    #[target_feature(enable = "avx2,fma")]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn lane_blocks<'t>(
        &self,
        band: &ClipRect,
        shading: Shading,
        (copies, mask): (&[TriangleSetup], u8),
        stages: Option<&Stages>,
        ops: &FragmentOps,
        (fb, more): (&mut Target<'t>, &mut [Target<'t>]),
    ) {
        let bounds = copies.iter().map(|c| c.pixel_bounds(band));
        let [x_start, y_start, x_end, y_end] = bounds.fold(
            [i64::MAX, i64::MAX, i64::MIN, i64::MIN],
            |[a, b, c, d], [x0, y0, x1, y1]| [a.min(x0), b.min(y0), c.max(x1), d.max(y1)],
        );
        // Quads are llvmpipe's for a texture's levels; without one, any pairs of rows.
        let axis = match shading {
            Shading::Textured(_, texture, _) => texture.y_axis(),
            Shading::Plain => YAxis::object(0),
        };
        // A block at the right edge moves left to stay inside the row (quad-aligned).
        let last_start = (fb.width - LANES) as i64 & !1;
        let mut spans = vec![[None; 2]; copies.len()];
        let mut py = y_start;
        while py < y_end {
            // The window rows of py's quads: their first row in llvmpipe's window, then
            // the next; py and the row above it are drawn together when both are.
            let rows = axis.quad_rows(py);
            let pair = py == rows[0].min(rows[1]) && py + 1 < y_end;
            let (mut lo, mut hi) = (i64::MAX, i64::MIN);
            for (copy, spans) in copies.iter().zip(spans.iter_mut()) {
                *spans = rows.map(|row| {
                    let drawn = row == py || (pair && row == py + 1);
                    let span = drawn.then(|| copy.row_span(row, (x_start, x_end), false));
                    span.flatten()
                });
                for &(l, h) in spans.iter().flatten() {
                    (lo, hi) = (lo.min(l), hi.max(h));
                }
            }
            py += 1 + i64::from(pair);
            let mut x0 = lo & !1;
            while x0 < hi {
                let start = x0.min(last_start);
                if start + (LANES as i64) <= x0 {
                    // The last column of a framebuffer of odd width, which no block of
                    // whole quads inside the row reaches: pixel by pixel.
                    if let Some(stages) = stages.filter(|_| copies.len() == 1) {
                        self.quad_pixels(x0, rows, spans[0], stages, ops, fb);
                    }
                    break;
                }
                let block = ((start, x0), rows);
                self.lane_block(block, (copies, &spans, mask), shading, ops, (fb, more));
                x0 = start + LANES as i64;
            }
        }
    }

    /// The pixels from column `from` on of the quads' window `rows` (each row's span)
    /// through the per-pixel path.
    fn quad_pixels(
        &self,
        from: i64,
        rows: [i64; 2],
        spans: [Option<(i64, i64)>; 2],
        stages: &Stages,
        ops: &FragmentOps,
        fb: &mut Target,
    ) {
        let last_quads = Default::default();
        for (py, span) in rows.into_iter().zip(spans) {
            let Some((lo, hi)) = span else { continue };
            let cy = py as f32 + 0.5 - self.origin.1;
            let row = (py - fb.y0 as i64) as usize * fb.width;
            for px in lo.max(from)..hi {
                let at = ((px, py), (cy, row, None));
                self.pixel(at, None, Some(stages), &last_quads, (ops, false), fb);
            }
        }
    }

    /// One block of [`Self::lane_blocks`]: pixels `start..start + LANES` of the quads'
    /// window `rows`, those of each sample's spans (`spans[k]`, a row each) from `from`
    /// on drawn. The colours are computed when a sample of the row first passes.
    #[target_feature(enable = "avx2,fma")]
    #[allow(clippy::type_complexity)]
    fn lane_block<'t>(
        &self,
        ((start, from), rows): ((i64, i64), [i64; 2]),
        (copies, spans, mask): (&[TriangleSetup], &[[Option<(i64, i64)>; 2]], u8),
        shading: Shading,
        ops: &FragmentOps,
        (fb, more): (&mut Target<'t>, &mut [Target<'t>]),
    ) {
        let lane_x = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
        let x = _mm256_add_ps(_mm256_set1_ps(start as f32), lane_x);
        let mut quads = None;
        for (r, &py) in rows.iter().enumerate() {
            let mut cx = [0.0f32; LANES];
            for (l, cx) in cx.iter_mut().enumerate() {
                *cx = (start + l as i64) as f32 + 0.5 - self.origin.0;
            }
            let cy = py as f32 + 0.5 - self.origin.1;
            let mut color = None;
            // The alpha test decides before the depth test: the colours first.
            let mut alpha = [!0u32; LANES];
            if let Some((func, reference)) = ops.alpha_test {
                let drawn = |(k, spans): (usize, &[Option<(i64, i64)>; 2])| {
                    mask & 1 << k != 0 && spans[r].is_some_and(|(lo, hi)| lo.max(from) < hi)
                };
                if !spans.iter().enumerate().any(drawn) {
                    continue;
                }
                let rgba =
                    *color.insert(self.lane_colors(shading, &mut quads, (x, rows, r), (&cx, cy)));
                store_u32(alpha_passes(func, rgba[3], reference), &mut alpha);
            }
            for (k, (copy, spans)) in copies.iter().zip(spans).enumerate() {
                // Lane l is drawn when bit l of `covered` is set.
                let Some((lo, hi)) = spans[r].filter(|_| mask & 1 << k != 0) else {
                    continue;
                };
                let (lo, hi) = (lo.max(from) - start, hi - start);
                let mut pass = [0u32; LANES];
                for (l, pass) in pass.iter_mut().enumerate() {
                    let l = l as i64;
                    *pass = if l >= lo && l < hi {
                        alpha[l as usize]
                    } else {
                        0
                    };
                }
                let target: &mut Target = if k == 0 { &mut *fb } else { &mut more[k - 1] };
                let row = (py - target.y0 as i64) as usize * target.width + start as usize;
                // The stencil test lane by lane (a failure's update made), then the
                // depth test in lanes, then the updates of the lanes that passed the
                // stencil test, as `FragmentOps::depth_stencil` orders them per pixel.
                let stencil = ops.stencil.zip(target.stencil.as_deref_mut());
                let stencil = stencil.map(|(st, buffer)| {
                    let stored = &mut buffer[row..row + LANES];
                    for (pass, stored) in pass.iter_mut().zip(stored.iter_mut()) {
                        if *pass != 0 && !st.test(stored) {
                            *pass = 0;
                        }
                    }
                    (st, pass)
                });
                let mut any = true;
                if let (Some(func), Some((values, bits))) = (ops.depth_test, target.depth.as_mut())
                {
                    let stored: &mut [u32; LANES] = (&mut values[row..row + LANES])
                        .try_into()
                        .expect("a block is LANES pixels");
                    let at = Centres {
                        cx: &cx,
                        cy,
                        x: start as f32,
                        y: py as f32,
                        offset: copy.exact_z_samples.1,
                    };
                    any = copy.depth_avx2(at, (func, *bits, ops.depth_write), stored, &mut pass);
                }
                if let (Some((st, tested)), Some(buffer)) = (stencil, target.stencil.as_deref_mut())
                {
                    let stored = &mut buffer[row..row + LANES];
                    for l in 0..LANES {
                        if tested[l] != 0 {
                            st.after_depth(pass[l] != 0, &mut stored[l]);
                        }
                    }
                }
                if !any {
                    continue;
                }
                if ops.count {
                    target.samples += pass.iter().map(|&m| u64::from(m & 1)).sum::<u64>();
                }
                let rgba = match color {
                    Some(rgba) => rgba,
                    None => *color.insert(self.lane_colors(
                        shading,
                        &mut quads,
                        (x, rows, r),
                        (&cx, cy),
                    )),
                };
                let pixels: &mut [[u8; 4]; LANES] = (&mut target.color[row..row + LANES])
                    .try_into()
                    .expect("a block is LANES pixels");
                write_colors(ops, pixels, rgba, load_u32(&pass));
            }
        }
    }

    /// The colours of row `r` of a block at lanes' x `x` (pixel centres `cx`, `cy` from
    /// the origin), as `shade` computes them: the quads' coordinates and levels are
    /// computed once a block, into `quads`.
    #[target_feature(enable = "avx2,fma")]
    fn lane_colors(
        &self,
        shading: Shading,
        quads: &mut Option<Quads>,
        (x, rows, r): (__m256, [i64; 2], usize),
        (cx, cy): (&[f32; LANES], f32),
    ) -> [__m256; 4] {
        let flat = self
            .flat_color
            .map(|[r, g, b, a]| [r, g, b, a].map(|c| _mm256_set1_ps(c)));
        let (planes, units) = match shading {
            Shading::Textured(planes, first, second) => (planes, [Some(first), second]),
            Shading::Plain => {
                if let Some(flat) = flat {
                    return flat;
                }
                if let Some(planes) = &self.tex {
                    // llvmpipe's colour planes ([`Extras::exact_color`]).
                    let y = _mm256_set1_ps(planes.axis.row(rows[r]) as f32);
                    return planes.color_lanes(x, y, planes.oow_lanes(x, y));
                }
                let cx = load(cx);
                let p = &self.inv_w;
                let w = _mm256_div_ps(_mm256_set1_ps(1.0), plane(p.a0, p.dadx, p.dady, cx, cy));
                let channel =
                    |p: &Plane| clamp_unit(_mm256_mul_ps(plane(p.a0, p.dadx, p.dady, cx, cy), w));
                let [red, green, blue, alpha] = &self.color;
                return [channel(red), channel(green), channel(blue), channel(alpha)];
            }
        };
        let quads = match quads {
            Some(quads) => quads,
            None => {
                let y = rows.map(|row| _mm256_set1_ps(planes.axis.row(row) as f32));
                let oow = y.map(|y| planes.oow_lanes(x, y));
                let stages = [0, 1].map(|stage| {
                    let texture = units[stage]?;
                    let with_r = texture.reads_r();
                    let coords =
                        [0, 1].map(|k| planes.coords_lanes(stage, (x, y[k]), oow[k], with_r));
                    let [[s0, t0, _], [s1, t1, _]] = coords;
                    Some((coords, texture.quad_levels([s0, t0], [s1, t1])))
                });
                quads.insert(Quads { y, oow, stages })
            }
        };
        let mut color = match flat {
            Some(flat) => flat,
            None => planes.color_lanes(x, quads.y[r], quads.oow[r]),
        };
        for (texture, stage) in units.iter().zip(&quads.stages) {
            if let (Some(texture), Some((coords, levels))) = (texture, stage) {
                color = texture.environment(color, texture.texels(coords[r], levels));
            }
        }
        color
    }
}
