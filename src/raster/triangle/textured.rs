//! Wide textured triangles 8 × 2 pixels at a time, with AVX2. A block is four of
//! llvmpipe's 2×2 quads side by side, both rows of the quads together: the quads'
//! levels are chosen once from the lanes' coordinates, and each row's depth test,
//! texels, colours and environment run in eight lanes (`fragment::texture::lanes`).
//! It takes the draws whose texture the lanes sample ([`LaneTexture`]) and whose
//! fragment operations the triangle blocks handle ([`TriangleSetup::lane_texturing`]);
//! the rest, and CPUs without AVX2, keep the quad walk (`textured_quads`), whose bytes
//! these are: the same planes, fused the same way, and the same sampler arithmetic.

#![cfg(target_arch = "x86_64")]

use super::blocks::Centres;
use super::{ClipRect, Plane, TexPlanes, TriangleSetup, LANES};
use crate::fragment::lanes::write_colors;
use crate::fragment::texture::{clamp_unit, LaneTexture, Stages};
use crate::fragment::FragmentOps;
use crate::framebuffer::{max_depth_value, Target};
use crate::simd::avx2::{load_u32, store};
use std::arch::x86_64::*;

/// A plane at eight pixels of one row: `fma(dady, y, fma(dadx, x, a0))`, as
/// [`TexPlanes::at`] evaluates it.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn fused_plane(p: &Plane, x: __m256, y: __m256) -> __m256 {
    let along = _mm256_fmadd_ps(_mm256_set1_ps(p.dadx), x, _mm256_set1_ps(p.a0));
    _mm256_fmadd_ps(_mm256_set1_ps(p.dady), y, along)
}

impl TexPlanes {
    /// The first stage's s/q and t/q at eight pixels (x, y in llvmpipe's window), and
    /// 1/w there: [`Self::at`]'s operations.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn coords_lanes(&self, x: __m256, y: __m256) -> [__m256; 3] {
        let one = _mm256_set1_ps(1.0);
        let oow = _mm256_div_ps(one, fused_plane(&self.shared[0], x, y));
        let [s, t, q, _] = &self.first;
        let s = _mm256_mul_ps(fused_plane(s, x, y), oow);
        let t = _mm256_mul_ps(fused_plane(t, x, y), oow);
        let q = _mm256_mul_ps(fused_plane(q, x, y), oow);
        let rq = _mm256_div_ps(one, q);
        [_mm256_mul_ps(s, rq), _mm256_mul_ps(t, rq), oow]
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

impl TriangleSetup {
    /// The one stage's texture as the lanes sample it, when the textured blocks can
    /// draw this triangle with `ops` into `fb`: the CPU has AVX2, and there is no
    /// stencil, wide colour buffer, alpha test, logic op, secondary colour, fog,
    /// stipple or float depth buffer (the triangle blocks' conditions).
    pub(super) fn lane_texturing<'s>(
        &self,
        stages: &'s Stages,
        ops: &FragmentOps,
        fb: &Target,
    ) -> Option<LaneTexture<'s>> {
        let mut stages = stages.iter();
        let (Some(stage), None) = (stages.next(), stages.next()) else {
            return None;
        };
        let fits = crate::simd::avx2()
            && fb.width >= LANES
            && !fb.precision.is_wide()
            && fb.depth.as_ref().is_none_or(|(_, bits)| *bits < 32)
            && ops.stencil.is_none()
            && !ops.color_before_depth()
            && ops.logic_op.is_none()
            && self.tex.is_some()
            && self.secondary.is_none()
            && self.fog.is_none()
            && self.stipple.is_none();
        if fits {
            stage.lanes()
        } else {
            None
        }
    }

    /// Draws the triangle's pixels inside `band` in 8×2 blocks (see the module).
    ///
    /// # Safety
    /// The CPU has AVX2 and FMA (`simd::avx2()`, which [`Self::lane_texturing`] asked).
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn textured_blocks(
        &self,
        band: &ClipRect,
        (stages, texture): (&Stages, LaneTexture),
        ops: &FragmentOps,
        fb: &mut Target,
    ) {
        let Some(planes) = self.tex.as_ref() else {
            return;
        };
        let [x_start, y_start, x_end, y_end] = self.pixel_bounds(band);
        let axis = texture.y_axis();
        // A block at the right edge moves left to stay inside the row (quad-aligned).
        let last_start = (fb.width - LANES) as i64 & !1;
        let mut py = y_start;
        while py < y_end {
            // The window rows of py's quads: their first row in llvmpipe's window, then
            // the next; py and the row above it are drawn together when both are.
            let first = axis.row(py) & !1;
            let rows = [axis.row(first), axis.row(first + 1)];
            let pair = py == rows[0].min(rows[1]) && py + 1 < y_end;
            let spans = rows.map(|row| {
                let drawn = row == py || (pair && row == py + 1);
                drawn
                    .then(|| self.row_span(row, (x_start, x_end), false))
                    .flatten()
            });
            py += 1 + i64::from(pair);
            let covered = spans.iter().flatten();
            let (lo, hi) = covered.fold((i64::MAX, i64::MIN), |(a, b), s| (a.min(s.0), b.max(s.1)));
            let mut x0 = lo & !1;
            while x0 < hi {
                let start = x0.min(last_start);
                if start + (LANES as i64) <= x0 {
                    // The last column of a framebuffer of odd width, which no block of
                    // whole quads inside the row reaches: pixel by pixel.
                    self.quad_pixels(x0, rows, spans, stages, ops, fb);
                    break;
                }
                self.textured_block((start, x0), rows, spans, (planes, texture), ops, fb);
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

    /// One block of [`Self::textured_blocks`]: pixels `start..start + LANES` of the
    /// quads' window `rows`, those of each row's span from `from` on drawn.
    #[target_feature(enable = "avx2,fma")]
    #[allow(clippy::too_many_arguments)]
    fn textured_block(
        &self,
        (start, from): (i64, i64),
        rows: [i64; 2],
        spans: [Option<(i64, i64)>; 2],
        (planes, texture): (&TexPlanes, LaneTexture),
        ops: &FragmentOps,
        fb: &mut Target,
    ) {
        let lane_x = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
        let x = _mm256_add_ps(_mm256_set1_ps(start as f32), lane_x);
        let y = rows.map(|row| _mm256_set1_ps(planes.axis.row(row) as f32));
        let lanes = [planes.coords_lanes(x, y[0]), planes.coords_lanes(x, y[1])];
        // Lane l of row r is drawn when bit l of covered[r] is set.
        let covered = spans.map(|span| {
            let Some((lo, hi)) = span else { return 0u32 };
            let (lo, hi) = (lo.max(from) - start, hi - start);
            (0..LANES as i64).fold(0, |m, l| m | u32::from(l >= lo && l < hi) << l)
        });
        let [[s0, t0, _], [s1, t1, _]] = lanes;
        let levels = texture.quad_levels([s0, t0], [s1, t1]);
        for r in 0..2 {
            if covered[r] == 0 {
                continue;
            }
            let py = rows[r];
            let row = (py - fb.y0 as i64) as usize * fb.width + start as usize;
            let mut pass = [0u32; LANES];
            let mut cx = [0.0f32; LANES];
            for l in 0..LANES {
                pass[l] = if covered[r] & 1 << l != 0 { !0 } else { 0 };
                cx[l] = (start + l as i64) as f32 + 0.5 - self.origin.0;
            }
            if let (Some(func), Some((values, bits))) = (ops.depth_test, fb.depth.as_mut()) {
                let stored: &mut [u32; LANES] = (&mut values[row..row + LANES])
                    .try_into()
                    .expect("a block is LANES pixels");
                let at = Centres {
                    cx: &cx,
                    cy: py as f32 + 0.5 - self.origin.1,
                    x: start as f32,
                    y: py as f32,
                };
                let max = max_depth_value(*bits) as f32;
                if !self.depth_avx2(at, (func, max, ops.depth_write), stored, &mut pass) {
                    continue;
                }
            }
            if ops.count {
                fb.samples += pass.iter().map(|&m| u64::from(m & 1)).sum::<u64>();
            }
            let [s, t, oow] = lanes[r];
            let texels = texture.sample(s, t, &levels);
            let primary = match self.flat_color {
                Some([r, g, b, a]) => [r, g, b, a].map(|c| _mm256_set1_ps(c)),
                None => planes.color_lanes(x, y[r], oow),
            };
            let rgba = texture.environment(primary, texels);
            let pixels: &mut [[u8; 4]; LANES] = (&mut fb.color[row..row + LANES])
                .try_into()
                .expect("a block is LANES pixels");
            if write_colors(ops, pixels, rgba, load_u32(&pass)) {
                continue;
            }
            // Blending other than the over operator: lane by lane.
            let mut color = [[0.0f32; LANES]; 4];
            for (channel, lanes) in color.iter_mut().zip(rgba) {
                store(lanes, channel);
            }
            for l in 0..LANES {
                if pass[l] != 0 {
                    let c = [color[0][l], color[1][l], color[2][l], color[3][l]];
                    ops.write_color(fb, row + l, &c);
                }
            }
        }
    }
}
