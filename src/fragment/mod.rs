//! Per-fragment operations in GL order (scissor is applied by the rasterizer's clip
//! rectangle): depth test, then the masked colour and depth writes. The state they need
//! is snapshot once per draw into [`FragmentOps`] so the per-pixel path does no lookups.

pub mod blend;
pub mod combine;
pub mod fog;
pub mod lanes;
pub mod texture;

use crate::enums::*;
use crate::framebuffer::{Precision, Target};
use crate::types::GLenum;

/// One fragment produced by rasterization, for the fragment operations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    pub x: i32,
    pub y: i32,
    /// Window depth in [0,1].
    pub z: f32,
    pub color: [f32; 4],
}

/// A depth comparison, as glDepthFunc names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareFunc {
    Never,
    Less,
    Equal,
    LessOrEqual,
    Greater,
    NotEqual,
    GreaterOrEqual,
    Always,
}

impl CompareFunc {
    pub fn from_gl(func: GLenum) -> Option<Self> {
        Some(match func {
            GL_NEVER => CompareFunc::Never,
            GL_LESS => CompareFunc::Less,
            GL_EQUAL => CompareFunc::Equal,
            GL_LEQUAL => CompareFunc::LessOrEqual,
            GL_GREATER => CompareFunc::Greater,
            GL_NOTEQUAL => CompareFunc::NotEqual,
            GL_GEQUAL => CompareFunc::GreaterOrEqual,
            GL_ALWAYS => CompareFunc::Always,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> GLenum {
        match self {
            CompareFunc::Never => GL_NEVER,
            CompareFunc::Less => GL_LESS,
            CompareFunc::Equal => GL_EQUAL,
            CompareFunc::LessOrEqual => GL_LEQUAL,
            CompareFunc::Greater => GL_GREATER,
            CompareFunc::NotEqual => GL_NOTEQUAL,
            CompareFunc::GreaterOrEqual => GL_GEQUAL,
            CompareFunc::Always => GL_ALWAYS,
        }
    }

    /// Whether `incoming` passes against `stored`.
    #[inline]
    pub fn passes<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::LessOrEqual => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::NotEqual => incoming != stored,
            CompareFunc::GreaterOrEqual => incoming >= stored,
            CompareFunc::Always => true,
        }
    }

    /// [`Self::passes`] of each lane as a mask (all ones: passes), with the comparison
    /// chosen once for all the lanes. Masks, not bools: the selects they feed vectorize.
    #[inline(always)]
    pub fn pass_masks<const N: usize>(self, incoming: &[u32; N], stored: &[u32; N]) -> [u32; N] {
        let mut mask = [0u32; N];
        let mut lanes = |passes: fn(u32, u32) -> bool| {
            for l in 0..N {
                mask[l] = if passes(incoming[l], stored[l]) {
                    !0
                } else {
                    0
                };
            }
        };
        match self {
            CompareFunc::Never => {}
            CompareFunc::Less => lanes(|a, b| CompareFunc::Less.passes(a, b)),
            CompareFunc::Equal => lanes(|a, b| CompareFunc::Equal.passes(a, b)),
            CompareFunc::LessOrEqual => lanes(|a, b| CompareFunc::LessOrEqual.passes(a, b)),
            CompareFunc::Greater => lanes(|a, b| CompareFunc::Greater.passes(a, b)),
            CompareFunc::NotEqual => lanes(|a, b| CompareFunc::NotEqual.passes(a, b)),
            CompareFunc::GreaterOrEqual => lanes(|a, b| CompareFunc::GreaterOrEqual.passes(a, b)),
            CompareFunc::Always => mask = [!0; N],
        }
        mask
    }
}

pub use crate::numeric::to_unorm8;

/// What glStencilOp does to a stencil value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StencilOp {
    Keep,
    Zero,
    Replace,
    Increment,
    Decrement,
    Invert,
    IncrementWrap,
    DecrementWrap,
}

impl StencilOp {
    pub fn from_gl(op: GLenum) -> Option<Self> {
        Some(match op {
            GL_KEEP => StencilOp::Keep,
            GL_ZERO => StencilOp::Zero,
            GL_REPLACE => StencilOp::Replace,
            GL_INCR => StencilOp::Increment,
            GL_DECR => StencilOp::Decrement,
            GL_INVERT => StencilOp::Invert,
            GL_INCR_WRAP => StencilOp::IncrementWrap,
            GL_DECR_WRAP => StencilOp::DecrementWrap,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> GLenum {
        match self {
            StencilOp::Keep => GL_KEEP,
            StencilOp::Zero => GL_ZERO,
            StencilOp::Replace => GL_REPLACE,
            StencilOp::Increment => GL_INCR,
            StencilOp::Decrement => GL_DECR,
            StencilOp::Invert => GL_INVERT,
            StencilOp::IncrementWrap => GL_INCR_WRAP,
            StencilOp::DecrementWrap => GL_DECR_WRAP,
        }
    }

    fn apply(self, value: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => value,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Increment => value.saturating_add(1),
            StencilOp::Decrement => value.saturating_sub(1),
            StencilOp::Invert => !value,
            StencilOp::IncrementWrap => value.wrapping_add(1),
            StencilOp::DecrementWrap => value.wrapping_sub(1),
        }
    }
}

/// The stencil state of glStencilFunc / glStencilOp / glStencilMask, for 8-bit stencil.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stencil {
    pub func: CompareFunc,
    /// The reference value, clamped to the buffer's range.
    pub reference: u8,
    pub value_mask: u8,
    pub fail: StencilOp,
    pub depth_fail: StencilOp,
    pub depth_pass: StencilOp,
    pub write_mask: u8,
}

impl Stencil {
    /// Whether the stored value passes the test.
    #[inline]
    fn passes(&self, stored: u8) -> bool {
        self.func
            .passes(self.reference & self.value_mask, stored & self.value_mask)
    }

    /// Applies `op` to the stored value under the write mask.
    #[inline]
    fn update(&self, op: StencilOp, stored: &mut u8) {
        let new = op.apply(*stored, self.reference);
        *stored = (*stored & !self.write_mask) | (new & self.write_mask);
    }

    /// The stencil test of a fragment over `stored`, with the update a failure makes:
    /// whether it passes.
    #[inline]
    pub fn test(&self, stored: &mut u8) -> bool {
        if self.passes(*stored) {
            return true;
        }
        self.update(self.fail, stored);
        false
    }

    /// The update of `stored` by a fragment that passed the stencil test, after its
    /// depth test.
    #[inline]
    pub fn after_depth(&self, depth_passed: bool, stored: &mut u8) {
        let op = if depth_passed {
            self.depth_pass
        } else {
            self.depth_fail
        };
        self.update(op, stored);
    }
}

/// The fragment state of one draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentOps {
    /// The stencil state when GL_STENCIL_TEST is on and a stencil buffer exists.
    pub stencil: Option<Stencil>,
    /// The depth comparison when GL_DEPTH_TEST is on and a depth buffer exists.
    pub depth_test: Option<CompareFunc>,
    pub depth_write: bool,
    pub color_mask: [bool; 4],
    /// GL_ALPHA_TEST's function and reference, when enabled.
    pub alpha_test: Option<(CompareFunc, f32)>,
    /// GL_BLEND's state, when enabled (and no logic op replaces it).
    pub blend: Option<blend::Blend>,
    /// GL_COLOR_LOGIC_OP's operation, when enabled.
    pub logic_op: Option<GLenum>,
    /// An occlusion query is active: the fragments that pass every test are counted
    /// into the target's `samples` (whatever the masks let them write, as llvmpipe).
    pub count: bool,
    /// The multisample operations, drawing into a multisample buffer with
    /// GL_MULTISAMPLE on; None otherwise (a multisample buffer's samples then all take
    /// the fragment of the pixel's centre).
    pub multisample: Option<SampleOps>,
}

/// Multisample fragment operations (GL 1.5 §4.1.3), as Mesa's state tracker hands them
/// to llvmpipe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleOps {
    /// The samples written (bit k: sample k): GL_SAMPLE_COVERAGE's value times the
    /// sample count, truncated, as that many first samples (inverted with
    /// GL_SAMPLE_COVERAGE_INVERT); all without it.
    pub mask: u8,
    /// GL_SAMPLE_ALPHA_TO_COVERAGE: sample k is kept where alpha > k/n.
    pub alpha_to_coverage: bool,
    /// GL_SAMPLE_ALPHA_TO_ONE: alpha is 1 after the coverage.
    pub alpha_to_one: bool,
    /// The buffer is a window's, whose llvmpipe y runs down: the sample positions and
    /// the corners of lines and points are placed in that y (see `YAxis`).
    pub y_down: bool,
}

/// Where rasterized fragments go, one at a time: lines, points, bitmaps and pixel
/// rectangles hand each of theirs to a [`Fragments`] (the tests, to a closure that
/// collects them).
pub trait FragmentSink {
    fn fragment(&mut self, f: &Fragment);
}

impl<F: FnMut(&Fragment)> FragmentSink for F {
    #[inline]
    fn fragment(&mut self, f: &Fragment) {
        self(f)
    }
}

/// A draw's fragment operations and the target (a framebuffer or a band of its rows)
/// they write into: where every rasterizer's fragments go. Lines, points, bitmaps and
/// pixel rectangles hand it one fragment at a time ([`FragmentSink`], [`Self::write`]);
/// triangles run [`Self::ops`] on [`Self::target`] themselves, 8 pixels at a time,
/// testing depth before computing colour.
pub struct Fragments<'a, 't> {
    pub ops: FragmentOps,
    pub target: &'a mut Target<'t>,
}

impl<'a, 't> Fragments<'a, 't> {
    /// The operations on the target; a target that keeps its alpha (an RGB attachment
    /// drawn beside others) takes them without alpha writes.
    pub fn new(ops: &FragmentOps, target: &'a mut Target<'t>) -> Self {
        let mut ops = *ops;
        if target.keep_alpha {
            ops.color_mask[3] = false;
        }
        Fragments { ops, target }
    }

    /// Applies the operations to the fragment at (x, y) with window depth `z`, writing
    /// what passes. The fragment lies inside the target (the rasterizer clips to it).
    #[inline]
    pub fn write(&mut self, x: i32, y: i32, z: f32, color: &[f32; 4]) {
        let ops = &self.ops;
        if !ops.alpha_passes(color) {
            return;
        }
        let index = self.target.index(x as usize, y as usize);
        if ops.depth_stencil(self.target, index, z) {
            self.target.samples += u64::from(ops.count);
            ops.write_color(self.target, index, color);
        }
    }

    /// [`Self::write`] of a fragment whose colour is already 8-bit, when the operations
    /// have no per-fragment colour operation ([`FragmentOps::plain_color`]): the depth
    /// and stencil tests, then the bytes stored under the colour mask.
    #[inline]
    pub fn write_bytes(&mut self, x: i32, y: i32, z: f32, color: &[u8; 4]) {
        let ops = &self.ops;
        debug_assert!(ops.plain_color());
        let index = self.target.index(x as usize, y as usize);
        if ops.depth_test_fast(self.target, index, z) {
            self.target.samples += u64::from(ops.count);
            let pixel = &mut self.target.color[index];
            if ops.color_mask == [true; 4] {
                *pixel = *color;
                return;
            }
            for ((out, &c), &write) in pixel.iter_mut().zip(color).zip(&ops.color_mask) {
                if write {
                    *out = c;
                }
            }
        }
    }
}

impl FragmentSink for Fragments<'_, '_> {
    #[inline]
    fn fragment(&mut self, f: &Fragment) {
        self.write(f.x, f.y, f.z, &f.color)
    }
}

impl FragmentOps {
    /// [`Self::depth_stencil`] with its common case (no stencil test) inlined: the
    /// per-pixel path of small triangles calls this for every fragment.
    #[inline(always)]
    pub fn depth_test_fast(&self, fb: &mut Target, index: usize, z: f32) -> bool {
        if self.stencil.is_some() {
            return self.depth_stencil(fb, index, z);
        }
        if let (Some(func), Some((values, bits))) = (self.depth_test, fb.depth.as_mut()) {
            let stored = &mut values[index];
            let z = crate::framebuffer::quantize_fragment_depth(z, *bits);
            if !func.passes(z, *stored) {
                return false;
            }
            if self.depth_write {
                *stored = z;
            }
        }
        true
    }

    /// The stencil and depth tests of the fragment at `index` with window depth `z`,
    /// with their buffer updates. Returns whether the fragment survives (then its colour
    /// is written with [`Self::write_color`]); the rasterizer runs this before computing
    /// the colour, so hidden fragments cost no colour interpolation.
    #[inline]
    pub fn depth_stencil(&self, fb: &mut Target, index: usize, z: f32) -> bool {
        let mut stencil = self
            .stencil
            .and_then(|st| fb.stencil.as_mut().map(|buffer| (st, &mut buffer[index])));
        if let Some((st, stored)) = stencil.as_mut() {
            if !st.test(stored) {
                return false;
            }
        }
        let mut passed = true;
        if let (Some(func), Some((values, bits))) = (self.depth_test, fb.depth.as_mut()) {
            let z = crate::framebuffer::quantize_fragment_depth(z, *bits);
            passed = func.passes(z, values[index]);
            if passed && self.depth_write {
                values[index] = z;
            }
        }
        if let Some((st, stored)) = stencil {
            st.after_depth(passed, stored);
        }
        passed
    }

    /// Whether every per-fragment colour operation is off (no alpha test, blend or
    /// logic op): then the depth test can run before the colour is computed.
    #[inline]
    pub fn plain_color(&self) -> bool {
        self.alpha_test.is_none()
            && self.blend.is_none()
            && self.logic_op.is_none()
            && self
                .multisample
                .is_none_or(|m| !m.alpha_to_coverage && !m.alpha_to_one)
    }

    /// Whether a fragment's colour must be known before its depth test: the alpha test
    /// and alpha to coverage decide whether it is written, alpha to one what (blending
    /// and logic ops need the colour only to write it, after the depth test).
    #[inline]
    pub fn color_before_depth(&self) -> bool {
        self.alpha_test.is_some()
            || self
                .multisample
                .is_some_and(|m| m.alpha_to_coverage || m.alpha_to_one)
    }

    /// The alpha test (passes when disabled).
    #[inline]
    pub fn alpha_passes(&self, color: &[f32; 4]) -> bool {
        self.alpha_test
            .is_none_or(|(func, reference)| func.passes(color[3].clamp(0.0, 1.0), reference))
    }

    /// Writes a surviving fragment's colour: logic op or blending with the stored
    /// colour, then the colour mask.
    #[inline]
    pub fn write_color(&self, fb: &mut Target, index: usize, color: &[f32; 4]) {
        if fb.precision.is_wide() {
            return self.write_wide(fb, index, color);
        }
        let pixel = &mut fb.color[index];
        let value = self.color_value(color, *pixel);
        self.store_masked(pixel, value);
    }

    /// [`Self::write_color`] for one of the samples of a pixel, which share `color`:
    /// `memo` keeps the last stored colour a destination gave, reused while the
    /// destination is the same (a pixel's samples mostly hold one colour, and blending
    /// each again was most of a multisampled blended pixel's cost).
    #[inline]
    pub fn write_sample_color(
        &self,
        fb: &mut Target,
        index: usize,
        color: &[f32; 4],
        memo: &mut Option<([u8; 4], [u8; 4])>,
    ) {
        if fb.precision.is_wide() {
            return self.write_wide(fb, index, color);
        }
        let pixel = &mut fb.color[index];
        let dst = *pixel;
        let value = match *memo {
            Some((seen, value)) if seen == dst => value,
            _ => {
                let value = self.color_value(color, dst);
                *memo = Some((dst, value));
                value
            }
        };
        self.store_masked(pixel, value);
    }

    /// The colour a fragment of colour `color` leaves over stored `dst`, before the
    /// colour mask.
    #[inline]
    fn color_value(&self, color: &[f32; 4], dst: [u8; 4]) -> [u8; 4] {
        match (self.logic_op, &self.blend) {
            (Some(op), _) => {
                let src = color.map(to_unorm8);
                std::array::from_fn(|i| blend::logic_op(op, src[i], dst[i]))
            }
            (None, Some(b)) => b.apply(color, dst),
            (None, None) => color.map(to_unorm8),
        }
    }

    /// Stores `value` into `pixel` (8-bit or wide) under the colour mask.
    #[inline]
    fn store_masked<T: Copy>(&self, pixel: &mut [T; 4], value: [T; 4]) {
        if self.color_mask == [true; 4] {
            *pixel = value;
            return;
        }
        for ((out, v), &write) in pixel.iter_mut().zip(value).zip(&self.color_mask) {
            if write {
                *out = v;
            }
        }
    }
}

impl FragmentOps {
    /// [`Self::write_color`] into a colour buffer of another precision than 8 bits
    /// (`Target::wide`), in its arithmetic: floats as they are, unorm codes from
    /// llvmpipe's conversion, blending in that format (5-6-5 in 8 bits, then its low
    /// bits dropped); logic ops on the codes (none on floats, as in llvmpipe). The
    /// 8-bit plane takes the result in 8 bits.
    #[cold]
    fn write_wide(&self, fb: &mut Target, index: usize, color: &[f32; 4]) {
        let precision = fb.precision;
        let stored = fb.wide[index];
        let value = match (self.logic_op, &self.blend, precision) {
            (Some(_), _, Precision::Float) | (None, None, _) => precision.store(color),
            (Some(op), _, _) => {
                let src = precision.store(color);
                std::array::from_fn(|i| {
                    let (s, d) = (src[i] as u16, stored[i] as u16);
                    let bits = precision.bits()[i].max(1);
                    let mask = ((1u32 << bits) - 1) as u16;
                    f32::from(blend::logic_op16(op, s, d) & mask)
                })
            }
            (None, Some(b), Precision::Float) => b.apply_in(color, stored),
            (None, Some(b), Precision::Unorm16) => {
                b.apply_in(color, stored.map(|c| c as u16)).map(f32::from)
            }
            (None, Some(b), _) => {
                let blended = b.apply(color, fb.color[index]);
                precision.store(&blended.map(|c| f32::from(c) / 255.0))
            }
        };
        let wide = &mut fb.wide[index];
        self.store_masked(wide, value);
        fb.color[index] = precision.to_unorm8(wide);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;

    /// One fragment through `ops` into `fb`.
    pub(super) fn process(ops: &FragmentOps, fb: &mut Framebuffer, f: &Fragment) {
        Fragments::new(ops, &mut fb.target()).fragment(f);
    }

    #[test]
    fn unorm8_rounds_to_nearest() {
        assert_eq!(to_unorm8(0.0), 0);
        assert_eq!(to_unorm8(1.0), 255);
        assert_eq!(to_unorm8(0.5), 128);
        assert_eq!(to_unorm8(0.3), 76, "Mesa's rounding of 76.5000003");
        assert_eq!(to_unorm8(2.0), 255);
        assert_eq!(to_unorm8(f32::NAN), 0);
    }

    #[test]
    fn depth_test_and_masks() {
        let mut fb = Framebuffer::new(2, 1, 24, 0).unwrap();
        fb.depth.as_mut().unwrap().values[0] = 1000;
        let ops = FragmentOps {
            stencil: None,
            depth_test: Some(CompareFunc::Less),
            depth_write: true,
            color_mask: [true, false, true, true],
            alpha_test: None,
            blend: None,
            logic_op: None,
            count: false,
            multisample: None,
        };
        let far = Fragment {
            x: 0,
            y: 0,
            z: 0.5,
            color: [1.0; 4],
        };
        process(&ops, &mut fb, &far);
        assert_eq!(fb.color[0], [0, 0, 0, 0], "z=0.5 is behind 1000/2^24");
        let near = Fragment { z: 0.0, ..far };
        process(&ops, &mut fb, &near);
        assert_eq!(fb.color[0], [255, 0, 255, 255]);
        assert_eq!(fb.depth.as_ref().unwrap().values[0], 0);
    }
}

#[cfg(test)]
mod wide_tests {
    use super::tests::process;
    use super::*;
    use crate::framebuffer::Framebuffer;

    #[test]
    fn wide_buffers_blend_and_combine_at_their_precision() {
        let ops = |blend, logic_op| FragmentOps {
            stencil: None,
            depth_test: None,
            depth_write: false,
            color_mask: [true; 4],
            alpha_test: None,
            blend,
            logic_op,
            count: false,
            multisample: None,
        };
        let fragment = Fragment {
            x: 0,
            y: 0,
            z: 0.0,
            color: [0.55, 0.45, 0.7, 0.6],
        };
        let additive = blend::Blend {
            src_rgb: GL_ONE,
            dst_rgb: GL_ONE,
            src_alpha: GL_ONE,
            dst_alpha: GL_ONE,
            equation_rgb: GL_FUNC_ADD,
            equation_alpha: GL_FUNC_ADD,
            constant: [0.0; 4],
        };
        let float = Framebuffer::new(1, 1, 0, 0).unwrap();
        let mut float = float.with_precision(Precision::Float, false).unwrap();
        float.wide[0] = [0.3, 0.6, 0.1, 0.7];
        process(&ops(Some(additive), None), &mut float, &fragment);
        // Past 1, unclamped (measured on Mesa: 0.85, 1.05, 0.8, 1.3).
        assert_eq!(
            float.wide[0],
            [0.3 + 0.55, 0.6 + 0.45, 0.1 + 0.7, 0.7 + 0.6]
        );
        assert_eq!(float.color[0], [217, 255, 204, 255]);
        let short = Framebuffer::new(1, 1, 0, 0).unwrap();
        let mut short = short.with_precision(Precision::Unorm16, false).unwrap();
        short.wide[0] = [65535.0, 1.0, 0.0, 0.5];
        process(&ops(None, Some(GL_XOR)), &mut short, &fragment);
        let src = Precision::Unorm16.store(&fragment.color).map(|c| c as u16);
        let expected = [src[0] ^ 65535, src[1] ^ 1, src[2], src[3]];
        assert_eq!(short.wide[0], expected.map(f32::from));
    }
}

#[cfg(test)]
mod stencil_tests {
    use super::tests::process;
    use super::*;
    use crate::framebuffer::Framebuffer;

    #[test]
    fn stencil_counts_hits_and_masks_writes() {
        let mut fb = Framebuffer::new(1, 1, 0, 8).unwrap();
        let ops = FragmentOps {
            stencil: Some(Stencil {
                func: CompareFunc::Equal,
                reference: 0,
                value_mask: 0xFF,
                fail: StencilOp::Increment,
                depth_fail: StencilOp::Keep,
                depth_pass: StencilOp::Increment,
                write_mask: 0x0F,
            }),
            depth_test: None,
            depth_write: true,
            color_mask: [true; 4],
            alpha_test: None,
            blend: None,
            logic_op: None,
            count: false,
            multisample: None,
        };
        let f = Fragment {
            x: 0,
            y: 0,
            z: 0.0,
            color: [1.0; 4],
        };
        process(&ops, &mut fb, &f);
        assert_eq!(fb.stencil.as_ref().unwrap()[0], 1);
        assert_eq!(fb.color[0], [255; 4]);
        fb.color[0] = [0; 4];
        process(&ops, &mut fb, &f);
        assert_eq!(fb.stencil.as_ref().unwrap()[0], 2, "failed test increments");
        assert_eq!(fb.color[0], [0; 4], "failed test writes no colour");
    }
}
