//! llvmpipe's sub-pixel fixed point, in one place: window coordinates snap to 1/256
//! pixel relative to pixel centres, and coverage is decided by edge functions on the
//! snapped integers, so it is exact and the same on every thread and CPU.
//!
//! Triangles and pixel-rectangle quads snap by rounding half to even ([`snap`], as
//! llvmpipe's triangle setup's `_mm_cvtps_epi32`); lines by rounding half away from zero
//! ([`snap_line`], llvmpipe's line setup's `util_iround`): the two differ on ties, and
//! each matches its own Mesa path.

/// Sub-pixel precision of vertex positions (GL_SUBPIXEL_BITS).
pub const SUBPIXEL_BITS: u32 = 8;

/// One pixel in fixed point.
pub const ONE: i64 = 1 << SUBPIXEL_BITS;

/// [`ONE`] as the float scale coordinates are multiplied by before snapping.
pub const ONE_F32: f32 = ONE as f32;

/// A window coordinate in fixed point, relative to pixel centres (llvmpipe subtracts the
/// half-pixel offset before snapping, so pixel (i, j) samples at fixed (i·256, j·256)).
/// Rounds half to even like `lrintf`. Out-of-range values saturate; clipping keeps real
/// coordinates far inside the range.
#[inline]
pub fn snap(coord: f32) -> i64 {
    crate::numeric::round_half_even(((coord - 0.5) * ONE_F32) as f64) as i64
}

/// [`snap`] of a coordinate well inside the range (|coord| < 2^42: the window
/// coordinates of a vertex inside the view volume), without a branch or a conversion
/// instruction, so it vectorizes.
#[inline(always)]
pub fn snap_near(coord: f32) -> i64 {
    crate::numeric::round_half_even_i64(((coord - 0.5) * ONE_F32) as f64)
}

/// Mesa's `util_iround` as built for x86-64: add ±0.5 in f32, then truncate (saturating
/// here; NaN gives 0).
#[inline]
pub fn iround(f: f32) -> i32 {
    (if f >= 0.0 { f + 0.5 } else { f - 0.5 }) as i32
}

/// llvmpipe's line setup's `subpixel_snap`: a coordinate (already relative to pixel
/// centres) to fixed point, rounded half away from zero.
#[inline]
pub fn snap_line(coord: f32) -> i64 {
    i64::from(iround(ONE_F32 * coord))
}

/// One edge function E(p) = dx·(py − ay) − dy·(px − ax) of a triangle in fixed point, in
/// GL orientation (y up, counter-clockwise); a pixel is inside when E + bias > 0, the
/// bias of 1 drawing centres exactly on left and bottom edges.
#[derive(Clone, Copy, Debug)]
pub struct Edge {
    pub dx: i64,
    pub dy: i64,
    pub ax: i64,
    pub ay: i64,
    pub bias: i64,
}

impl Edge {
    /// The edge from `a` to `b` of a counter-clockwise triangle.
    pub fn new(a: (i64, i64), b: (i64, i64)) -> Self {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        // Counter-clockwise winding: left edges run downward, bottom edges run rightward.
        let inclusive = dy < 0 || (dy == 0 && dx > 0);
        Edge {
            dx,
            dy,
            ax: a.0,
            ay: a.1,
            bias: i64::from(inclusive),
        }
    }

    /// E + bias at x = 0 of the row at fixed-point y `fy`; each pixel to the right
    /// subtracts `dy·ONE`.
    #[inline]
    pub fn row_start(&self, fy: i64) -> i64 {
        self.dx * (fy - self.ay) + self.dy * self.ax + self.bias
    }

    /// E + bias at fixed-point point (px, py).
    pub fn at(&self, px: i64, py: i64) -> i64 {
        self.dx * (py - self.ay) - self.dy * (px - self.ax) + self.bias
    }
}
