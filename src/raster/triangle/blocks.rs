//! A triangle's pixels 8 at a time ([`LANES`]): the rows of a triangle's spans in blocks
//! of lanes, or a small triangle's bounding box block by block, each block's coverage,
//! depth test, colour and writes computed side by side (the AVX2 copies when the CPU
//! has it, see `simd`), bit for bit what the one-pixel path gives.

use super::{Plane, TriangleSetup, LANES};
use crate::fragment::{CompareFunc, FragmentOps};
use crate::framebuffer::{max_depth_value, quantize_fragment_depth, Target, FLOAT_DEPTH};
use crate::raster::fixed::ONE;

/// `x` limited to [0, 1] with NaN going to 0 (`f32::clamp` keeps NaN). Written as two
/// selects (not `max`/`min`, whose NaN rules the compiler will not vectorize).
#[inline(always)]
pub(super) fn saturate(x: f32) -> f32 {
    let below_one = if x < 1.0 { x } else { 1.0 };
    if x > 0.0 {
        below_one
    } else {
        0.0
    }
}

/// `round_half_even(x) as u32` for x in [0, 2^24), with bit operations only, so it
/// vectorizes (a saturating `as` cast does not). Below 2^23, adding 2^23 rounds x to an
/// integer (ties to even, as f32 addition does) and leaves it in the mantissa; from 2^23
/// on x is already an integer whose mantissa, with the implicit bit, is its value.
#[inline(always)]
pub(super) fn unorm_below_2_24(x: f32) -> u32 {
    const TWO_23: f32 = 8_388_608.0;
    let small = (x + TWO_23).to_bits() - TWO_23.to_bits();
    let large = (x.to_bits() & 0x7F_FFFF) | 0x80_0000;
    if x < TWO_23 {
        small
    } else {
        large
    }
}

/// A plane at LANES pixel centres of one row: `a0 + dadx·cx + dady·cy`, in that order.
#[inline(always)]
pub(super) fn plane_lanes(p: &Plane, cx: &[f32; LANES], cy: f32, out: &mut [f32; LANES]) {
    for l in 0..LANES {
        out[l] = p.a0 + p.dadx * cx[l] + p.dady * cy;
    }
}

/// to_unorm8 of a saturated value: exactly the low byte of c·255/256 + 2^15.
#[inline(always)]
pub(super) fn unorm8_bits(c: f32) -> u32 {
    (c * (255.0 / 256.0) + 32768.0).to_bits() & 0xFF
}

/// Where a block's depth is evaluated: its pixel centres' offsets from the setup origin
/// (`cx`, `cy`) and its first pixel's integer window coordinates (`x`, `y`, for
/// llvmpipe's exact plane).
#[derive(Clone, Copy)]
pub(super) struct Centres<'a> {
    pub(super) cx: &'a [f32; LANES],
    pub(super) cy: f32,
    pub(super) x: f32,
    pub(super) y: f32,
    /// Where in the pixel llvmpipe's exact plane is evaluated, from its corner (see
    /// `TriangleSetup::exact_z_samples`): (0, 0) but for a sample of a multisample
    /// buffer.
    pub(super) offset: (f32, f32),
}

/// Triangles whose bounding box is at most this many pixels wide find their row spans
/// by testing each pixel centre (see `spans`).
pub(super) const NARROW_SPAN: i64 = 8;

/// A row's last pixels go through one masked block when there are at least this many;
/// one alone is cheaper on the per-pixel path.
pub(super) const TAIL_BLOCK: i64 = 2;

/// Whether [`TriangleSetup::depth_avx2`] takes a depth buffer of `bits`: unorm below 32
/// bits, or float ([`FLOAT_DEPTH`]).
#[inline]
pub(super) fn lane_depth(bits: u32) -> bool {
    bits < 32 || bits == FLOAT_DEPTH
}

impl TriangleSetup {
    /// The blocks of LANES pixels of one row from `px` up to `hi`; returns where the
    /// pixels left over start. Runs the AVX2 copy when the CPU has it (see `simd`).
    #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
    pub(super) fn row_blocks(
        &self,
        px: i64,
        hi: i64,
        cy: f32,
        row: usize,
        ops: &FragmentOps,
        fb: &mut Target,
    ) -> i64 {
        #[cfg(target_arch = "x86_64")]
        if crate::simd::avx2() {
            // SAFETY: simd::avx2() found AVX2 on this CPU, all the copy enables.
            return unsafe { self.row_blocks_avx2(px, hi, cy, row, ops, fb) };
        }
        self.row_blocks_here::<false>(px, hi, cy, row, ops, fb)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(super) fn row_blocks_avx2(
        &self,
        px: i64,
        hi: i64,
        cy: f32,
        row: usize,
        ops: &FragmentOps,
        fb: &mut Target,
    ) -> i64 {
        self.row_blocks_here::<true>(px, hi, cy, row, ops, fb)
    }

    /// `AVX2`: compiled inside [`Self::row_blocks_avx2`], so the block may use the AVX2
    /// arithmetic of `simd::avx2`.
    #[inline(always)]
    pub(super) fn row_blocks_here<const AVX2: bool>(
        &self,
        mut px: i64,
        hi: i64,
        cy: f32,
        row: usize,
        ops: &FragmentOps,
        fb: &mut Target,
    ) -> i64 {
        let lanes = LANES as i64;
        while px + lanes <= hi {
            self.block::<AVX2>(px, [!0; LANES], cy, row, ops, fb);
            px += lanes;
        }
        // The last pixels of the row (most of a small triangle's rows) as one block whose
        // lanes outside px..hi are masked off; at the right edge of the framebuffer the
        // block moves left to stay inside the row.
        let width = fb.width as i64;
        if hi - px >= TAIL_BLOCK && width >= lanes {
            let start = px.min(width - lanes);
            let mut covered = [0u32; LANES];
            for (l, c) in covered.iter_mut().enumerate() {
                let x = start + l as i64;
                *c = if x >= px && x < hi { !0 } else { 0 };
            }
            self.block::<AVX2>(start, covered, cy, row, ops, fb);
            px = hi;
        }
        px
    }

    /// Whether [`Self::small_blocks`] may draw the triangle: at most 16 pixels wide and
    /// 256 tall (its edge functions then fit in i32 at any pixel of a block).
    #[inline]
    pub(super) fn fits_small_blocks(&self) -> bool {
        self.max.0 - self.min.0 <= 16 * ONE && self.max.1 - self.min.1 <= 256 * ONE
    }

    /// A triangle of the block path at most LANES pixels wide (within `bounds`, from
    /// [`Self::pixel_bounds`]): each row is one block, its coverage mask the edge
    /// functions at the block's lanes — the inequalities `spans` solves, without its
    /// search along the row or per-pixel leftovers. Runs the AVX2 copy when the CPU has
    /// it (see `simd`).
    #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
    pub(super) fn small_blocks(&self, bounds: [i64; 4], ops: &FragmentOps, fb: &mut Target) {
        #[cfg(target_arch = "x86_64")]
        if crate::simd::avx2() {
            // SAFETY: simd::avx2() found AVX2 on this CPU, all the copy enables.
            return unsafe { self.small_blocks_avx2(bounds, ops, fb) };
        }
        self.small_blocks_here::<false>(bounds, ops, fb)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(super) fn small_blocks_avx2(&self, bounds: [i64; 4], ops: &FragmentOps, fb: &mut Target) {
        self.small_blocks_here::<true>(bounds, ops, fb)
    }

    /// `AVX2`: compiled inside [`Self::small_blocks_avx2`] (see `row_blocks_here`).
    #[inline(always)]
    pub(super) fn small_blocks_here<const AVX2: bool>(
        &self,
        [x_start, y_start, x_end, y_end]: [i64; 4],
        ops: &FragmentOps,
        fb: &mut Target,
    ) {
        let width = fb.width;
        // The block stays inside the row at the framebuffer's right edge.
        let start = x_start.min((width - LANES) as i64);
        let mut inside = [0u32; LANES];
        // E(px, py) = dx·(py·one − ay) + bias − dy·(px·one − ax): the first two terms per
        // row, the last per lane. Exact in i32 for the triangles `fits_small_blocks`
        // admits: every term is below 2^29.
        let mut along = [[0i32; LANES]; 3];
        for l in 0..LANES {
            let x = start + l as i64;
            inside[l] = if x >= x_start && x < x_end { !0 } else { 0 };
            for (i, e) in self.edges.iter().enumerate() {
                along[i][l] = (-e.dy * (x * ONE - e.ax)) as i32;
            }
        }
        for py in y_start..y_end {
            let fy = py * ONE;
            let mut covered = inside;
            for (i, e) in self.edges.iter().enumerate() {
                let base = (e.dx * (fy - e.ay) + e.bias) as i32;
                for l in 0..LANES {
                    covered[l] &= if base + along[i][l] > 0 { !0 } else { 0 };
                }
            }
            if covered.iter().fold(0, |any, &m| any | m) == 0 {
                continue;
            }
            let cy = py as f32 + 0.5 - self.origin.1;
            let row = (py - fb.y0 as i64) as usize * width;
            self.block::<AVX2>(start, covered, cy, row, ops, fb);
        }
    }

    /// The pixels `px..px + LANES` of one row; lanes whose `covered` mask is 0 are left
    /// as they are (depth, stencil and colour). Each step is a branch-free loop over all
    /// lanes so the compiler turns it into SIMD; computes exactly what the per-pixel path
    /// computes.
    ///
    /// Plain indexed loops, not `array::from_fn` / `array::map`: callgrind showed those
    /// closures left uninlined here (a call per lane, 25% of the fill bench).
    #[inline(always)]
    #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
    pub(super) fn block<const AVX2: bool>(
        &self,
        px: i64,
        covered: [u32; LANES],
        cy: f32,
        row: usize,
        ops: &FragmentOps,
        fb: &mut Target,
    ) {
        let cx0 = px as f32 + 0.5 - self.origin.0;
        let mut cx = [0.0f32; LANES];
        for (l, x) in cx.iter_mut().enumerate() {
            *x = cx0 + l as f32;
        }
        let start = row + px as usize;
        let mut pass = covered;
        if let (Some(func), Some((values, bits))) = (ops.depth_test, fb.depth.as_mut()) {
            let stored: &mut [u32; LANES] = (&mut values[start..start + LANES])
                .try_into()
                .expect("a block is LANES pixels");
            // The row's integer window y, for llvmpipe's exact plane.
            let y = (row / fb.width.max(1) + fb.y0) as f32;
            #[cfg(target_arch = "x86_64")]
            if AVX2 && lane_depth(*bits) {
                let at = Centres {
                    cx: &cx,
                    cy,
                    x: px as f32,
                    y,
                    offset: (0.0, 0.0),
                };
                // SAFETY: AVX2 is true only in the copy `row_blocks_avx2` runs, which is
                // called after simd::avx2() found AVX2 and FMA on this CPU.
                let any = unsafe {
                    self.depth_avx2(at, (func, *bits, ops.depth_write), stored, &mut pass)
                };
                if !any {
                    return;
                }
                return self.shade_block::<AVX2>(&cx, cy, start, pass, ops, fb);
            }
            let mut z = [0.0f32; LANES];
            match &self.exact_z {
                Some(p) => {
                    // llvmpipe's plane at the pixels' integer coordinates (see
                    // `TriangleSetup::depth_at`).
                    for (l, z) in z.iter_mut().enumerate() {
                        *z = super::exact_plane(p, (px + l as i64) as f32, y);
                    }
                }
                None => plane_lanes(&self.z, &cx, cy, &mut z),
            }
            let mut q = [0u32; LANES];
            if *bits >= 32 {
                // Polygon offset into a float buffer: after interpolation.
                for l in 0..LANES {
                    q[l] = quantize_fragment_depth(z[l] + self.z_offset, *bits);
                }
            } else {
                let max = max_depth_value(*bits) as f32;
                for l in 0..LANES {
                    q[l] = unorm_below_2_24(saturate(z[l]) * max);
                }
            }
            let compared = func.pass_masks(&q, stored);
            for l in 0..LANES {
                pass[l] &= compared[l];
            }
            if ops.depth_write {
                for l in 0..LANES {
                    stored[l] = (q[l] & pass[l]) | (stored[l] & !pass[l]);
                }
            }
        }
        if pass.iter().fold(0, |any, &m| any | m) == 0 {
            return;
        }
        self.shade_block::<AVX2>(&cx, cy, start, pass, ops, fb)
    }

    /// The colour half of [`Self::block`]: the lanes of `pass` get the interpolated
    /// colour, blended when the draw blends (under the colour mask), and are counted
    /// when the draw counts samples.
    #[inline(always)]
    #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
    pub(super) fn shade_block<const AVX2: bool>(
        &self,
        cx: &[f32; LANES],
        cy: f32,
        start: usize,
        pass: [u32; LANES],
        ops: &FragmentOps,
        fb: &mut Target,
    ) {
        if ops.count {
            fb.samples += pass.iter().map(|&m| u64::from(m & 1)).sum::<u64>();
        }
        let cx = *cx;
        let mut color = [[0.0f32; LANES]; 4];
        match self.flat_color {
            Some(c) => {
                for (channel, value) in color.iter_mut().zip(c) {
                    *channel = [value; LANES];
                }
            }
            #[cfg(target_arch = "x86_64")]
            None if AVX2 => {
                // SAFETY: AVX2 is true only in the copy `row_blocks_avx2` runs, which is
                // called after simd::avx2() found AVX2 on this CPU.
                unsafe { self.colors_avx2(&cx, cy, &mut color) }
            }
            None => {
                let mut w = [0.0f32; LANES];
                plane_lanes(&self.inv_w, &cx, cy, &mut w);
                for v in &mut w {
                    *v = 1.0 / *v;
                }
                for (channel, p) in color.iter_mut().zip(&self.color) {
                    plane_lanes(p, &cx, cy, channel);
                    for l in 0..LANES {
                        channel[l] = saturate(channel[l] * w[l]);
                    }
                }
            }
        }
        let keep = u32::from_le_bytes(ops.color_mask.map(|m| if m { 0 } else { 0xFF }));
        let pixels: &mut [[u8; 4]; LANES] = (&mut fb.color[start..start + LANES])
            .try_into()
            .expect("a block is LANES pixels");
        #[cfg(target_arch = "x86_64")]
        if AVX2 && ops.blend.is_some() {
            use crate::simd::avx2::{load, load_u32};
            // SAFETY: AVX2 is true only in the copies `row_blocks_avx2` and
            // `small_blocks_avx2` run, called after simd::avx2() found AVX2.
            unsafe {
                let lanes = color.map(|c| load(&c));
                crate::fragment::lanes::write_colors(ops, pixels, lanes, load_u32(&pass));
            }
            return;
        }
        if let Some(blend) = &ops.blend {
            // Blended lane by lane, as `FragmentOps::write_color` blends a fragment.
            for l in 0..LANES {
                if pass[l] == 0 {
                    continue;
                }
                let c = [color[0][l], color[1][l], color[2][l], color[3][l]];
                let new = u32::from_le_bytes(blend.apply(&c, pixels[l]));
                let old = u32::from_le_bytes(pixels[l]);
                pixels[l] = ((new & !keep) | (old & keep)).to_le_bytes();
            }
            return;
        }
        for l in 0..LANES {
            let new = unorm8_bits(color[0][l])
                | unorm8_bits(color[1][l]) << 8
                | unorm8_bits(color[2][l]) << 16
                | unorm8_bits(color[3][l]) << 24;
            let old = u32::from_le_bytes(pixels[l]);
            let write = !keep & pass[l];
            pixels[l] = ((new & write) | (old & !write)).to_le_bytes();
        }
    }

    /// The depth half of [`Self::block`] with `simd::avx2` for the depth buffers of
    /// [`lane_depth`]: the same plane, quantisation and comparison as the plain loops
    /// (llvmpipe's exact plane with FMA). Narrows `pass` to the lanes that pass, writes
    /// their depth when `write`; false when none passes.
    ///
    /// # Safety
    /// The CPU has AVX2 and FMA (`simd::avx2()`).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn depth_avx2(
        &self,
        at: Centres,
        (func, bits, write): (CompareFunc, u32, bool),
        stored: &mut [u32; LANES],
        pass: &mut [u32; LANES],
    ) -> bool {
        use crate::simd::avx2;
        use std::arch::x86_64::*;
        let z = match &self.exact_z {
            None => {
                let p = &self.z;
                avx2::plane(p.a0, p.dadx, p.dady, avx2::load(at.cx), at.cy)
            }
            Some(p) => {
                // fma(dady, y, fma(dadx, x, a0)) at the lanes' integer x (exact in f32).
                // (The offset's addition is that of `depth_at`; adding 0 to a pixel
                // coordinate, never −0, changes nothing.)
                let lanes = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
                let x = _mm256_add_ps(_mm256_set1_ps(at.x), lanes);
                let x = _mm256_add_ps(x, _mm256_set1_ps(at.offset.0));
                let y = _mm256_set1_ps(at.y + at.offset.1);
                let along = _mm256_fmadd_ps(_mm256_set1_ps(p.dadx), x, _mm256_set1_ps(p.a0));
                _mm256_fmadd_ps(_mm256_set1_ps(p.dady), y, along)
            }
        };
        // Keys compare as unsigned integers: as signed ones with the top bit flipped.
        let flip = _mm256_set1_epi32(i32::MIN);
        let q = if bits == FLOAT_DEPTH {
            // `float_depth_key` of the clamped z after polygon offset (NaN to 0, −0 to
            // +0: what saturate gives), a float in [0, 1] with the sign bit set.
            let z = avx2::saturate(_mm256_add_ps(z, _mm256_set1_ps(self.z_offset)));
            _mm256_or_si256(_mm256_castps_si256(z), flip)
        } else {
            let max = _mm256_set1_ps(max_depth_value(bits) as f32);
            avx2::unorm_below_2_24(_mm256_mul_ps(avx2::saturate(z), max))
        };
        let old = avx2::load_u32(stored);
        let (q, old) = (_mm256_xor_si256(q, flip), _mm256_xor_si256(old, flip));
        let ones = _mm256_set1_epi32(-1);
        let compared = match func {
            CompareFunc::Never => _mm256_setzero_si256(),
            CompareFunc::Less => _mm256_cmpgt_epi32(old, q),
            CompareFunc::Equal => _mm256_cmpeq_epi32(q, old),
            CompareFunc::LessOrEqual => _mm256_xor_si256(_mm256_cmpgt_epi32(q, old), ones),
            CompareFunc::Greater => _mm256_cmpgt_epi32(q, old),
            CompareFunc::NotEqual => _mm256_xor_si256(_mm256_cmpeq_epi32(q, old), ones),
            CompareFunc::GreaterOrEqual => _mm256_xor_si256(_mm256_cmpgt_epi32(old, q), ones),
            CompareFunc::Always => ones,
        };
        let passing = _mm256_and_si256(compared, avx2::load_u32(pass));
        avx2::store_u32(passing, pass);
        if write {
            let merged = _mm256_or_si256(
                _mm256_and_si256(passing, q),
                _mm256_andnot_si256(passing, old),
            );
            avx2::store_u32(_mm256_xor_si256(merged, flip), stored);
        }
        _mm256_testz_si256(passing, passing) == 0
    }

    /// The block's smooth colours with `simd::avx2`: the same operations as the plain
    /// loop of `block` (1/w, then each channel's plane times w, saturated).
    ///
    /// # Safety
    /// The CPU has AVX2 (`simd::avx2()`).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(super) fn colors_avx2(&self, cx: &[f32; LANES], cy: f32, color: &mut [[f32; LANES]; 4]) {
        use crate::simd::avx2;
        use std::arch::x86_64::*;
        let cx = avx2::load(cx);
        let p = &self.inv_w;
        if p.a0 == 1.0 && p.dadx == 0.0 && p.dady == 0.0 {
            // 1/w is 1 at every pixel (w = 1 at all three vertices, as under glOrtho):
            // the plane times w is the plane itself, without the division.
            for (channel, p) in color.iter_mut().zip(&self.color) {
                let v = avx2::plane(p.a0, p.dadx, p.dady, cx, cy);
                avx2::store(avx2::saturate(v), channel);
            }
            return;
        }
        let w = _mm256_div_ps(
            _mm256_set1_ps(1.0),
            avx2::plane(p.a0, p.dadx, p.dady, cx, cy),
        );
        for (channel, p) in color.iter_mut().zip(&self.color) {
            let v = avx2::plane(p.a0, p.dadx, p.dady, cx, cy);
            avx2::store(avx2::saturate(_mm256_mul_ps(v, w)), channel);
        }
    }
}
