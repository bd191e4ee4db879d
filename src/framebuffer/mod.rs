//! The buffers a context draws into: RGBA8 colour (and, for an OSMesa buffer of another
//! precision, its values at that precision: [`Precision`]), an optional depth buffer of
//! 16, 24 or 32 bits, an optional 8-bit stencil buffer. Row 0 is the bottom row (GL
//! window coordinates). The window system (OSMesa, GLX) copies colour to its own memory
//! and format at presentation points; the core never sees foreign memory.

pub mod dump;
pub mod precision;

pub use crate::numeric::{float_depth, float_depth_key, FLOAT_DEPTH};

pub use precision::Precision;

use crate::memory::{self, OutOfMemory};
use std::borrow::Cow;

/// llvmpipe's y axis in the framebuffer drawn into, which its rasterizer's arithmetic
/// follows to the last bit: a window-system buffer runs y down (gallium's `Y_0_TOP`: its
/// y is H − GL y, its row r is GL row H − 1 − r, and it fills by `bottom_edge_rule`); a
/// framebuffer object runs y up as GL does (`Y_0_BOTTOM`: y and rows as GL's, the
/// top-left fill rule). In GL's terms both fill by the bottom-left rule, but the floats
/// of attribute planes, the 2×2 quads of the level of detail, line ends and point
/// squares are computed in llvmpipe's space, so they follow this.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct YAxis {
    /// The framebuffer's height.
    pub height: i32,
    /// Y runs down (a window-system buffer).
    pub down: bool,
}

impl YAxis {
    /// A window-system buffer's axis, `height` rows high.
    pub fn window(height: usize) -> Self {
        YAxis {
            height: height.min(i32::MAX as usize) as i32,
            down: true,
        }
    }

    /// A framebuffer object's axis.
    pub fn object(height: usize) -> Self {
        YAxis {
            down: false,
            ..YAxis::window(height)
        }
    }

    /// A GL window y in llvmpipe's space (and back: the map is its own inverse).
    #[inline]
    pub fn y(self, y: f32) -> f32 {
        if self.down {
            self.height as f32 - y
        } else {
            y
        }
    }

    /// A GL row in llvmpipe's rows (and back).
    #[inline]
    pub fn row(self, row: i64) -> i64 {
        if self.down {
            i64::from(self.height) - 1 - row
        } else {
            row
        }
    }

    /// The GL rows of the 2×2 quads holding GL row `row` (quads are aligned in
    /// llvmpipe's rows): the quads' first row there, then the next.
    #[inline]
    pub fn quad_rows(self, row: i64) -> [i64; 2] {
        let first = self.row(row) & !1;
        [self.row(first), self.row(first + 1)]
    }

    /// GL rows `y0..y1` as llvmpipe's rows, inclusive (lowest first).
    #[inline]
    pub fn rows(self, y0: i32, y1: i32) -> (i64, i64) {
        let (a, b) = (self.row(i64::from(y0)), self.row(i64::from(y1) - 1));
        (a.min(b), a.max(b))
    }
}

/// The depth buffer: one integer per pixel, `round(z * (2^bits - 1))`, or with `bits`
/// [`FLOAT_DEPTH`] each depth's [`float_depth_key`].
#[derive(Clone, Debug)]
pub struct DepthBuffer {
    pub bits: u32,
    pub values: Vec<u32>,
}

/// The depth bits the size queries report for a depth buffer's `bits`.
pub fn depth_size(bits: u32) -> u32 {
    bits.min(32)
}

/// A stored depth value of `bits` bits as a float in [0, 1] (a float buffer's as
/// stored): `z / (2^bits − 1)` in f64.
pub fn depth_value(z: u32, bits: u32) -> f64 {
    if bits == FLOAT_DEPTH {
        f64::from(float_depth(z))
    } else {
        f64::from(z) / f64::from(max_depth_value(bits))
    }
}

/// A new depth buffer's values: 0.0 in every format.
pub fn zero_depth(bits: u32) -> u32 {
    if bits == FLOAT_DEPTH {
        float_depth_key(0.0)
    } else {
        0
    }
}

pub fn max_depth_value(bits: u32) -> u32 {
    if bits >= 32 {
        u32::MAX
    } else {
        (1u32 << bits) - 1
    }
}

/// A fragment's depth as llvmpipe stores it: z clamped to [0, 1], multiplied by
/// 2^bits − 1 in f32 (not f64: the f32 product's rounding is part of the result), then
/// rounded to nearest-even. 32-bit depth goes through f64, where f32 would saturate.
/// A float buffer stores the clamped z as it is (llvmpipe clamps the interpolated z
/// after polygon offset, `lp_bld_interp.c`, for every format).
#[inline]
pub fn quantize_fragment_depth(z: f32, bits: u32) -> u32 {
    let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
    if bits >= 32 {
        if bits == FLOAT_DEPTH {
            return float_depth_key(z);
        }
        return quantize_depth_f64(z as f64, bits);
    }
    // Below 2^24, with no branch or saturating conversion (the per-pixel paths run
    // this for every sample).
    crate::numeric::round_half_even_i64((z * max_depth_value(bits) as f32) as f64) as u32
}

/// A glClearDepth value as stored: `round(clamp(z, 0, 1) * (2^bits - 1))`, ties to even
/// (gallium's `util_pack_z` uses lrint), in f64 so 24- and 32-bit values are exact.
/// Measured on Mesa: glClearDepth(0.5) stores 8388608.
pub fn quantize_depth_f64(z: f64, bits: u32) -> u32 {
    let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
    if bits == FLOAT_DEPTH {
        return float_depth_key(z as f32);
    }
    crate::numeric::round_half_even(z * max_depth_value(bits) as f64) as u32
}

/// The buffers of one drawable. Sizes are fixed at creation; a resize makes a new one.
///
/// A double-buffered drawable has two colour buffers, a framebuffer object drawn with
/// several draw buffers (GL_ARB_draw_buffers) one per attachment drawn. `color` is
/// always the one drawing goes to (the selected one, see
/// [`Framebuffer::select_color`]); `parked` holds the others. Selecting swaps vectors,
/// so every drawing path keeps writing `color` and pays nothing for the choice.
#[derive(Clone, Debug)]
pub struct Framebuffer {
    pub width: usize,
    pub height: usize,
    pub color: Vec<[u8; 4]>,
    /// How the colour buffer stores its values; anything but [`Precision::Unorm8`]
    /// keeps them in `wide`, and `color` holds each in 8 bits for the readers that
    /// take 8 bits (copies into textures, the accumulation buffer, frame dumps).
    pub precision: Precision,
    /// The colour buffer's values at its precision (empty for 8 bits); only
    /// single-buffered, single-sample buffers (OSMesa's) have one.
    pub wide: Vec<[f32; 4]>,
    pub depth: Option<DepthBuffer>,
    pub stencil: Option<Vec<u8>>,
    /// Every colour buffer by its [`ColorBuffer`] index, the selected one's entry empty
    /// (its values are `color`'s); empty when there is only one colour buffer.
    parked: Vec<Parked>,
    /// The index of the colour buffer `color` holds.
    selected: usize,
    /// The two colour buffers are a window's front and back (swapped), not an object's.
    double: bool,
    /// By [`ColorBuffer`] index, the colour buffers that hold no alpha (an object's RGB
    /// attachments drawn beside others that do): their alpha stays as it is whatever
    /// the colour mask (empty: every buffer's alpha is written).
    pub keep_alpha: Vec<bool>,
    /// The accumulation buffer, when the visual has one: RGBA as signed 16-bit
    /// normalized values (Mesa's `MESA_FORMAT_RGBA_SNORM16`), see `state::accum`.
    pub accum: Option<Vec<[i16; 4]>>,
    /// Fragments that passed the fragment tests in draws that count them (an occlusion
    /// query is active), in all drawing so far: see [`Samples`].
    pub samples: Samples,
    /// A multisample buffer's samples after the first (whose values are `color`,
    /// `depth` and `stencil`); empty for a single-sample buffer. See [`Multisample`].
    pub more_samples: Vec<SamplePlane>,
    /// While [`Framebuffer::draw_into`] draws one sample of a multisample buffer:
    /// which (its position: [`Multisample::offset`]).
    pub sample: Option<usize>,
}

/// One colour buffer's pixels (or one sample of each).
pub type ColorPlane = Vec<[u8; 4]>;

/// A multisample colour buffer's samples after the first, one plane each.
pub type ColorSamples = Vec<ColorPlane>;

/// A colour buffer not selected: its values, and in a multisample buffer its samples
/// after the first (swapped with `more_samples`' colours as `color` is with `color`;
/// depth and stencil samples are the framebuffer's, shared).
#[derive(Clone, Debug, Default)]
struct Parked {
    color: ColorPlane,
    samples: ColorSamples,
}

/// One sample's depth and stencil values.
type SampleTests = (Option<DepthBuffer>, Option<Vec<u8>>);

/// Copies of depth and stencil values.
fn copied_tests(
    depth: Option<&DepthBuffer>,
    stencil: Option<&[u8]>,
) -> Result<SampleTests, OutOfMemory> {
    let depth = match depth {
        Some(d) => Some(DepthBuffer {
            bits: d.bits,
            values: memory::copied(&d.values)?,
        }),
        None => None,
    };
    Ok((depth, stencil.map(memory::copied).transpose()?))
}

/// One sample of every pixel of a multisample buffer.
#[derive(Clone, Debug)]
pub struct SamplePlane {
    pub color: Vec<[u8; 4]>,
    pub depth: Option<DepthBuffer>,
    pub stencil: Option<Vec<u8>>,
}

/// Multisampling as llvmpipe does it (4 samples, the only count it offers besides 1):
/// coverage, depth and stencil per sample at its standard positions; the colour computed
/// once per pixel at the pixel centre (no sample shading) and written to each sample
/// covered. softgl keeps sample k of every pixel in one plane. `draw_into` draws once per
/// plane (`Target::sample`); triangles (lines and points there are triangles) draw every
/// sample in sample 0's pass, whose band carries the other planes (`Target::more`), and
/// the passes of the others take the rest: pixel rectangles, textured lines and points,
/// sprites, clears.
pub struct Multisample;

impl Multisample {
    /// GL_MAX_SAMPLES, and the count a request of 1 to 4 samples gets (llvmpipe's).
    pub const SAMPLES: usize = 4;

    /// llvmpipe's 4× sample positions (`lp_sample_pos_4x`) in a pixel of its window,
    /// from the pixel's first corner: in an object, whose window is GL's, the lower left.
    pub const POSITIONS: [(f32, f32); 4] = [
        (0.375, 0.125),
        (0.875, 0.375),
        (0.125, 0.625),
        (0.625, 0.875),
    ];

    /// Sample `k`'s offset from the pixel centre in 1/256 pixel, GL's axes, in a
    /// buffer whose llvmpipe window runs y up (framebuffer objects) or, `down`, y down
    /// (a window: the positions are from the pixel's upper left there).
    pub fn offset(k: usize, down: bool) -> (i64, i64) {
        let (x, y) = Self::POSITIONS[k % Self::SAMPLES];
        let (dx, dy) = (((x - 0.5) * 256.0) as i64, ((y - 0.5) * 256.0) as i64);
        (dx, if down { -dy } else { dy })
    }
}

/// One of a framebuffer's colour buffers, by index: a window's front (0) and back (1),
/// or the k-th attachment a framebuffer object is drawn into (see `state::fbo`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ColorBuffer(pub usize);

impl ColorBuffer {
    pub const FRONT: ColorBuffer = ColorBuffer(0);
    pub const BACK: ColorBuffer = ColorBuffer(1);
    /// The first `k` colour buffers as a list, for a framebuffer object drawn into `k`.
    pub const FIRST: [ColorBuffer; 8] = [
        ColorBuffer(0),
        ColorBuffer(1),
        ColorBuffer(2),
        ColorBuffer(3),
        ColorBuffer(4),
        ColorBuffer(5),
        ColorBuffer(6),
        ColorBuffer(7),
    ];
}

impl Framebuffer {
    /// A framebuffer of `width`×`height` with the given depth and stencil bits (0 = none).
    /// Returns None when the size overflows memory arithmetic or memory runs out.
    pub fn new(width: usize, height: usize, depth_bits: u32, stencil_bits: u32) -> Option<Self> {
        let pixels = width.checked_mul(height)?;
        pixels.checked_mul(8)?;
        let depth = match depth_bits {
            0 => None,
            bits => Some(DepthBuffer {
                bits: bits.min(32),
                values: memory::filled(pixels, zero_depth(bits)).ok()?,
            }),
        };
        let stencil = match stencil_bits {
            0 => None,
            _ => Some(memory::filled(pixels, 0).ok()?),
        };
        let color = memory::filled(pixels, [0, 0, 0, 0]).ok()?;
        Some(Framebuffer::from_parts(
            width, height, color, depth, stencil,
        ))
    }

    /// A single-buffered framebuffer of the given buffers (each `width`×`height`): a
    /// framebuffer object's attachments, see `state::fbo`.
    pub fn from_parts(
        width: usize,
        height: usize,
        color: Vec<[u8; 4]>,
        depth: Option<DepthBuffer>,
        stencil: Option<Vec<u8>>,
    ) -> Self {
        Framebuffer {
            width,
            height,
            color,
            precision: Precision::Unorm8,
            wide: Vec::new(),
            depth,
            stencil,
            parked: Vec::new(),
            selected: 0,
            double: false,
            keep_alpha: Vec::new(),
            accum: None,
            samples: Samples::default(),
            more_samples: Vec::new(),
            sample: None,
        }
    }

    /// The framebuffer with [`Multisample::SAMPLES`] samples a pixel when `samples` is
    /// not 0 (a multisample window: GLX_SAMPLES 4), each sample starting as the pixel
    /// is now. None when memory runs out.
    pub fn with_samples(mut self, samples: usize) -> Option<Self> {
        if samples == 0 {
            return Some(self);
        }
        for _ in 1..Multisample::SAMPLES {
            let (depth, stencil) =
                copied_tests(self.depth.as_ref(), self.stencil.as_deref()).ok()?;
            self.more_samples.push(SamplePlane {
                color: memory::copied(&self.color).ok()?,
                depth,
                stencil,
            });
            for parked in self.parked.iter_mut().filter(|p| !p.color.is_empty()) {
                parked.samples.push(memory::copied(&parked.color).ok()?);
            }
        }
        Some(self)
    }

    /// The framebuffer with its colour kept at `precision` (cleared to 0, alpha 1
    /// without alpha). None when memory runs out.
    pub fn with_precision(mut self, precision: Precision, no_alpha: bool) -> Option<Self> {
        if precision.is_wide() {
            let zero = [0.0, 0.0, 0.0, if no_alpha { 1.0 } else { 0.0 }];
            let zero = precision.pack(&zero);
            self.wide = memory::filled(self.width * self.height, zero).ok()?;
            self.color.fill(precision.to_unorm8(&zero));
        }
        self.precision = precision;
        Some(self)
    }

    /// Whether the buffer is multisampled (GL_SAMPLE_BUFFERS 1).
    pub fn multisampled(&self) -> bool {
        !self.more_samples.is_empty()
    }

    /// GL_SAMPLES: 0 for a single-sample buffer.
    pub fn sample_count(&self) -> usize {
        match self.more_samples.len() {
            0 => 0,
            n => n + 1,
        }
    }

    /// Swaps sample `k`'s plane into `color`, `depth` and `stencil` (k ≥ 1; again to
    /// swap it back). Sample 0's values are always there between draws.
    fn swap_sample(&mut self, k: usize) {
        if let Some(plane) = k.checked_sub(1).and_then(|i| self.more_samples.get_mut(i)) {
            std::mem::swap(&mut self.color, &mut plane.color);
            std::mem::swap(&mut self.depth, &mut plane.depth);
            std::mem::swap(&mut self.stencil, &mut plane.stencil);
        }
    }

    /// The buffers [`Framebuffer::from_parts`] and [`Framebuffer::with_colors`] took:
    /// the colour buffers in index order, depth, stencil.
    pub fn into_parts(mut self) -> (Vec<ColorPlane>, Option<DepthBuffer>, Option<Vec<u8>>) {
        self.select_color(ColorBuffer::FRONT);
        let mut colors = vec![self.color];
        colors.extend(self.parked.into_iter().skip(1).map(|p| p.color));
        (colors, self.depth, self.stencil)
    }

    /// The colour buffers after the first of a framebuffer object drawn into several
    /// (each `width`×`height`, with its samples after the first when multisampled, as
    /// many as `more_samples` holds), indexed 1, 2, …; buffer 0 stays selected.
    pub fn with_colors(mut self, colors: Vec<(ColorPlane, ColorSamples)>) -> Self {
        if !colors.is_empty() {
            self.parked = std::iter::once(Parked::default())
                .chain(
                    colors
                        .into_iter()
                        .map(|(color, samples)| Parked { color, samples }),
                )
                .collect();
        }
        self
    }

    /// The samples after the first of the colour buffers after the first (of an object
    /// drawn into several, as [`Framebuffer::with_colors`] took them), taken out;
    /// buffer 0 is selected.
    pub fn take_color_samples(&mut self) -> Vec<ColorSamples> {
        self.select_color(ColorBuffer::FRONT);
        let parked = self.parked.iter_mut().skip(1);
        parked.map(|p| std::mem::take(&mut p.samples)).collect()
    }

    /// Adds a back buffer (a double-buffered drawable); the back buffer is selected.
    /// None when memory runs out.
    pub fn with_back_buffer(mut self) -> Option<Self> {
        let front = Parked {
            color: memory::copied(&self.color).ok()?,
            samples: Vec::new(),
        };
        self.parked = vec![front, Parked::default()];
        self.selected = ColorBuffer::BACK.0;
        self.double = true;
        Some(self)
    }

    pub fn double_buffered(&self) -> bool {
        self.double
    }

    /// How many colour buffers there are.
    pub fn color_buffers(&self) -> usize {
        self.parked.len().max(1)
    }

    /// Makes `buffer` the one `color` holds. A buffer that does not exist (the back
    /// buffer of a single-buffered drawable: the state layer refuses GL_BACK there)
    /// changes nothing.
    pub fn select_color(&mut self, buffer: ColorBuffer) {
        let (old, new) = (self.selected, buffer.0);
        if new == old || new >= self.parked.len() {
            return;
        }
        let mut chosen = std::mem::take(&mut self.parked[new]);
        std::mem::swap(&mut self.color, &mut chosen.color);
        for (plane, sample) in self.more_samples.iter_mut().zip(&mut chosen.samples) {
            std::mem::swap(&mut plane.color, sample);
        }
        self.parked[old] = chosen;
        self.selected = new;
    }

    /// Whether the selected colour buffer keeps its alpha ([`Framebuffer::keep_alpha`]).
    pub fn keeps_alpha(&self) -> bool {
        self.keep_alpha.get(self.selected).copied().unwrap_or(false)
    }

    /// Whether drawing currently goes to the front buffer.
    pub fn drawing_to_front(&self) -> bool {
        self.selected == ColorBuffer::FRONT.0
    }

    /// The colour buffer `color` holds.
    fn selected(&self) -> ColorBuffer {
        ColorBuffer(self.selected)
    }

    /// The buffer `buffer` names when it is not the selected one.
    fn parked(&self, buffer: ColorBuffer) -> Option<&Parked> {
        self.parked
            .get(buffer.0)
            .filter(|_| buffer.0 != self.selected)
    }

    /// The pixels of one colour buffer (the selected one's for a buffer that does not
    /// exist: the front buffer when single-buffered).
    pub fn color_buffer(&self, buffer: ColorBuffer) -> &[[u8; 4]] {
        match self.parked(buffer) {
            Some(parked) => &parked.color,
            None => &self.color,
        }
    }

    /// What the window shows: the front buffer.
    pub fn front(&self) -> &[[u8; 4]] {
        self.color_buffer(ColorBuffer::FRONT)
    }

    /// The front buffer as presented: a multisample window's resolved (see
    /// [`Framebuffer::resolved`]). None when memory runs out.
    pub fn shown(&self) -> Option<Cow<'_, [[u8; 4]]>> {
        self.resolved(ColorBuffer::FRONT).ok()
    }

    /// The pixels one colour buffer resolves to: each its samples' mean, as llvmpipe's
    /// resolve blit computes it (the samples' texels summed in float, times 1/n, stored
    /// as a fragment's colour); what a single-sample buffer holds. What glXSwapBuffers
    /// shows, glCopyPixels, glCopyTexImage and glBlitFramebuffer read of a multisample
    /// window (glReadPixels reads its first sample, as Mesa's does: measured).
    pub fn resolved(&self, buffer: ColorBuffer) -> Result<Cow<'_, [[u8; 4]]>, OutOfMemory> {
        let first = self.color_buffer(buffer);
        if !self.multisampled() {
            return Ok(Cow::Borrowed(first));
        }
        let others: Vec<&[[u8; 4]]> = match self.parked(buffer) {
            Some(parked) => parked.samples.iter().map(|c| &c[..]).collect(),
            None => self.more_samples.iter().map(|p| &p.color[..]).collect(),
        };
        let n = (1 + others.len()) as f32;
        let texel = crate::pixels::transfer::unorm8_texel;
        let mut out = memory::with_capacity(first.len())?;
        for (i, first) in first.iter().enumerate() {
            let mut sum = first.map(texel);
            for plane in &others {
                for (s, &c) in sum.iter_mut().zip(&plane[i]) {
                    *s += texel(c);
                }
            }
            out.push(sum.map(|s| crate::numeric::to_unorm8(s * (1.0 / n))));
        }
        Ok(Cow::Owned(out))
    }

    /// Runs `draw` once for each colour buffer of `buffers`, with it selected (none: once,
    /// into the selected buffer). With two, depth and stencil are put back between the
    /// passes, so both test against the same values: one set of fragments, written to
    /// each buffer (GL_FRONT_AND_BACK). [`OutOfMemory`]: no room to keep depth and
    /// stencil, and nothing is drawn.
    pub fn draw_into(
        &mut self,
        buffers: &[ColorBuffer],
        mut draw: impl FnMut(&mut Framebuffer),
    ) -> Result<(), OutOfMemory> {
        if self.multisampled() {
            // Once per sample, into each colour buffer (an object's one, a window's
            // selected ones); with two, the second tests against the depth and stencil
            // samples the first did, and the fragments are counted once, as below.
            let selected = [self.selected()];
            let chosen = if buffers.is_empty() {
                &selected
            } else {
                buffers
            };
            let counted = self.samples.get();
            let mut before = match chosen.len() > 1 {
                true => Some(self.copied_sample_tests()?),
                false => None,
            };
            for (i, &buffer) in chosen.iter().enumerate() {
                if i > 0 {
                    self.samples.set(counted);
                    if let Some(tests) = before.take() {
                        self.restore_sample_tests(tests);
                    }
                }
                self.select_color(buffer);
                for k in 0..self.sample_count() {
                    self.swap_sample(k);
                    self.sample = Some(k);
                    draw(self);
                    self.sample = None;
                    self.swap_sample(k);
                }
            }
            return Ok(());
        }
        let Some((&last, first)) = buffers.split_last() else {
            draw(self);
            return Ok(());
        };
        // The passes write one set of fragments: they are counted once, in the last.
        // Each pass tests against the depth and stencil values the first saw; the
        // first pass's results are what is left.
        let counted = self.samples.get();
        let before = match first.is_empty() {
            true => None,
            false => Some(copied_tests(self.depth.as_ref(), self.stencil.as_deref())?),
        };
        let mut after = None;
        for (i, &buffer) in first.iter().enumerate() {
            if i > 0 {
                if let Some((depth, stencil)) = &before {
                    let again = copied_tests(depth.as_ref(), stencil.as_deref())?;
                    (self.depth, self.stencil) = again;
                }
            }
            self.select_color(buffer);
            draw(self);
            self.samples.set(counted);
            if i == 0 {
                after = Some((self.depth.take(), self.stencil.take()));
            }
        }
        if let Some((depth, stencil)) = before {
            (self.depth, self.stencil) = (depth, stencil);
        }
        self.select_color(last);
        draw(self);
        if let Some((depth, stencil)) = after {
            (self.depth, self.stencil) = (depth, stencil);
        }
        Ok(())
    }

    /// Copies of every sample's depth and stencil values, sample 0's first.
    fn copied_sample_tests(&self) -> Result<Vec<SampleTests>, OutOfMemory> {
        let mut out = vec![copied_tests(self.depth.as_ref(), self.stencil.as_deref())?];
        for plane in &self.more_samples {
            out.push(copied_tests(
                plane.depth.as_ref(),
                plane.stencil.as_deref(),
            )?);
        }
        Ok(out)
    }

    /// Puts [`Framebuffer::copied_sample_tests`]' values back.
    fn restore_sample_tests(&mut self, tests: Vec<SampleTests>) {
        let mut tests = tests.into_iter();
        if let Some((depth, stencil)) = tests.next() {
            (self.depth, self.stencil) = (depth, stencil);
        }
        for (plane, (depth, stencil)) in self.more_samples.iter_mut().zip(tests) {
            (plane.depth, plane.stencil) = (depth, stencil);
        }
    }

    /// Swap buffers: the back buffer's pixels become the front's, whichever is
    /// selected. The back buffer keeps its contents (a back-to-front copy, which GLX
    /// allows: the back buffer is undefined after a swap).
    pub fn swap_buffers(&mut self) {
        if !self.double {
            return;
        }
        let planes = self.more_samples.iter_mut().map(|p| &mut p.color);
        if self.selected == ColorBuffer::BACK.0 {
            let front = &mut self.parked[ColorBuffer::FRONT.0];
            front.color.copy_from_slice(&self.color);
            for (to, from) in front.samples.iter_mut().zip(planes) {
                to.copy_from_slice(from);
            }
        } else {
            let back = &self.parked[ColorBuffer::BACK.0];
            self.color.copy_from_slice(&back.color);
            for (from, to) in back.samples.iter().zip(planes) {
                to.copy_from_slice(from);
            }
        }
    }

    /// The framebuffer with an accumulation buffer (cleared to 0) when `accum` is set.
    /// None when memory runs out.
    pub fn with_accum(mut self, accum: bool) -> Option<Self> {
        if accum {
            self.accum = Some(memory::filled(self.width * self.height, [0; 4]).ok()?);
        }
        Some(self)
    }

    pub fn depth_bits(&self) -> u32 {
        self.depth.as_ref().map_or(0, |d| d.bits)
    }

    pub fn stencil_bits(&self) -> u32 {
        if self.stencil.is_some() {
            8
        } else {
            0
        }
    }

    /// Index of pixel (x, y); callers guarantee 0 <= x < width, 0 <= y < height.
    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        y * self.width + x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_depth_keys_order_as_the_floats() {
        let values = [-2.5f32, -1e-30, -0.0, 0.0, 1e-40, 0.25, 0.5, 1.0, 3.0e30];
        for w in values.windows(2) {
            let (a, b) = (float_depth_key(w[0]), float_depth_key(w[1]));
            assert!(a < b || (w[0] == w[1] && a == b), "{} {}", w[0], w[1]);
        }
        for &z in &values {
            assert_eq!(float_depth(float_depth_key(z)), z + 0.0);
        }
        assert_eq!(float_depth_key(-0.0), float_depth_key(0.0));
        assert_eq!(float_depth_key(f32::NAN), float_depth_key(0.0));
        // Fragments and clears are clamped to [0, 1] first.
        assert_eq!(
            quantize_fragment_depth(-0.5, FLOAT_DEPTH),
            float_depth_key(0.0)
        );
        assert_eq!(
            quantize_fragment_depth(0.3, FLOAT_DEPTH),
            float_depth_key(0.3)
        );
        assert_eq!(quantize_depth_f64(2.0, FLOAT_DEPTH), float_depth_key(1.0));
        assert_eq!(depth_value(float_depth_key(0.75), FLOAT_DEPTH), 0.75);
        assert_eq!(depth_size(FLOAT_DEPTH), 32);
    }

    #[test]
    fn depth_quantization() {
        assert_eq!(quantize_fragment_depth(1.0, 24), 0xFF_FFFF);
        assert_eq!(quantize_fragment_depth(0.5, 16), 32768);
        // The branch-free rounding is the library's, ties to even, at every depth size.
        for bits in [16, 24] {
            let max = max_depth_value(bits) as f32;
            for i in 0..=200_000u32 {
                let z = i as f32 / 200_000.0;
                let expected = ((z * max) as f64).round_ties_even() as u32;
                assert_eq!(quantize_fragment_depth(z, bits), expected, "{z} at {bits}");
                let tie = ((i as f32 + 0.5) / max).min(1.0);
                let expected = ((tie * max) as f64).round_ties_even() as u32;
                assert_eq!(
                    quantize_fragment_depth(tie, bits),
                    expected,
                    "{tie} at {bits}"
                );
            }
        }
        assert_eq!(quantize_fragment_depth(f32::NAN, 24), 0);
        assert_eq!(quantize_fragment_depth(-3.0, 24), 0);
        assert_eq!(quantize_fragment_depth(7.0, 16), 65535);
        assert_eq!(quantize_fragment_depth(-3.0, 24), 0);
        assert_eq!(quantize_fragment_depth(f32::NAN, 24), 0);
        assert_eq!(quantize_depth_f64(0.5, 24), 8_388_608);
        assert_eq!(quantize_fragment_depth(1.0, 32), u32::MAX);
    }

    #[test]
    fn clears_on_several_threads_write_what_one_writes() {
        let (width, height) = (1280, 1024);
        let all = (0, 0, width, height);
        let cases = [
            (all, Some(([9, 8, 7, 6], [true; 4])), Some(0.25)),
            (
                all,
                Some(([9, 8, 7, 6], [true, false, true, true])),
                Some(0.75),
            ),
            (all, None, Some(1.0)),
            (all, Some(([1, 2, 3, 4], [true; 4])), None),
            (
                (0, 20, width, 1010),
                Some(([5, 5, 5, 5], [true; 4])),
                Some(0.5),
            ),
            (
                (3, 0, width, height),
                Some(([5, 5, 5, 5], [true; 4])),
                Some(0.5),
            ),
        ];
        for (rect, color, depth) in cases {
            let values = ClearValues {
                color,
                wide: [0.0; 4],
                depth,
                stencil: Some((3, 0xFF)),
                accum: None,
            };
            let cleared = |threads| {
                let mut fb = Framebuffer::new(width, height, 24, 8).unwrap();
                fb.color
                    .iter_mut()
                    .enumerate()
                    .for_each(|(i, p)| *p = [i as u8; 4]);
                fb.clear(rect, &values, threads);
                (fb.color, fb.depth.map(|d| d.values), fb.stencil)
            };
            let one = cleared(1);
            assert_eq!(cleared(2), one, "{rect:?} {values:?}");
            assert_eq!(cleared(3), one, "{rect:?} {values:?}");
        }
    }

    #[test]
    fn front_and_back_buffers_are_separate() {
        let mut fb = Framebuffer::new(1, 1, 0, 0)
            .unwrap()
            .with_back_buffer()
            .unwrap();
        fb.color[0] = [1, 2, 3, 4];
        fb.select_color(ColorBuffer::FRONT);
        assert_eq!(fb.color[0], [0; 4]);
        fb.color[0] = [9; 4];
        assert_eq!(fb.color_buffer(ColorBuffer::BACK), &[[1, 2, 3, 4]]);
        fb.select_color(ColorBuffer::BACK);
        assert_eq!(fb.front(), &[[9; 4]]);
        fb.swap_buffers();
        assert_eq!(fb.front(), &[[1, 2, 3, 4]]);
        assert_eq!(fb.color[0], [1, 2, 3, 4]);
        // Drawing to the front: a swap still shows the back buffer.
        fb.color[0] = [5; 4];
        fb.select_color(ColorBuffer::FRONT);
        fb.color[0] = [7; 4];
        fb.swap_buffers();
        assert_eq!(fb.front(), &[[5; 4]]);
        assert_eq!(fb.color_buffer(ColorBuffer::BACK), &[[5; 4]]);
    }

    #[test]
    fn multisample_windows_resolve_each_colour_buffer() {
        let mut fb = Framebuffer::new(1, 1, 16, 0)
            .and_then(Framebuffer::with_back_buffer)
            .and_then(|fb| fb.with_samples(4))
            .unwrap();
        assert_eq!(fb.sample_count(), 4);
        // Both buffers drawn with the depth test: each sample k of each buffer takes
        // 40·k where its depth passes, the second buffer against the same depths.
        fb.depth.as_mut().unwrap().values[0] = 9;
        for plane in &mut fb.more_samples {
            plane.depth.as_mut().unwrap().values[0] = 9;
        }
        let both = [ColorBuffer::FRONT, ColorBuffer::BACK];
        fb.draw_into(&both, |fb| {
            let k = fb.sample.unwrap() as u8;
            let depth = &mut fb.depth.as_mut().unwrap().values[0];
            if *depth > 5 {
                *depth = 5;
                fb.color[0] = [40 * k, 255, 0, 255];
            }
        })
        .unwrap();
        // The mean of 0, 40, 80, 120 is 60.
        for buffer in both {
            assert_eq!(&fb.resolved(buffer).unwrap()[..], &[[60, 255, 0, 255]]);
        }
        fb.select_color(ColorBuffer::BACK);
        fb.draw_into(&[ColorBuffer::BACK], |fb| fb.color[0][2] = 200)
            .unwrap();
        assert_eq!(
            fb.resolved(ColorBuffer::FRONT).unwrap()[0],
            [60, 255, 0, 255]
        );
        fb.swap_buffers();
        assert_eq!(fb.shown().unwrap()[..], [[60, 255, 200, 255]]);
        assert_eq!(fb.color_buffer(ColorBuffer::FRONT), &[[0, 255, 200, 255]]);
    }

    #[test]
    fn huge_sizes_are_refused() {
        assert!(Framebuffer::new(usize::MAX, 2, 24, 8).is_none());
    }
}

/// A band of rows of a framebuffer, borrowed mutably: what one rasterizer thread
/// writes. Index arithmetic is relative to the band's first row `y0`.
pub struct Target<'a> {
    pub width: usize,
    pub y0: usize,
    pub rows: usize,
    pub color: &'a mut [[u8; 4]],
    /// The band's values at the buffer's precision (empty for 8 bits).
    pub wide: &'a mut [[f32; 4]],
    pub precision: Precision,
    pub depth: Option<(&'a mut [u32], u32)>,
    pub stencil: Option<&'a mut [u8]>,
    /// The fragments this band passed in counted draws (`FragmentOps::count`), added to
    /// the framebuffer's [`Samples`] when the band is dropped.
    pub samples: u64,
    /// The colour buffer keeps its alpha ([`Framebuffer::keep_alpha`]): fragments
    /// written here leave it (`fragment::Fragments::new`).
    pub keep_alpha: bool,
    /// The sample of a multisample buffer being drawn (see [`Framebuffer::sample`]);
    /// None for a single-sample buffer.
    pub sample: Option<usize>,
    /// While sample 0 of a multisample buffer is drawn: the same band of the other
    /// samples' planes, so that a triangle shades each pixel once for all its samples.
    pub more: Vec<Target<'a>>,
    total: &'a Samples,
}

impl Drop for Target<'_> {
    fn drop(&mut self) {
        if self.samples != 0 {
            self.total.add(self.samples);
        }
    }
}

/// The framebuffer's count of samples passed (one per fragment: no multisampling),
/// what occlusion queries read. Bands on several threads add to it as they finish,
/// so it is atomic; the sum does not depend on the thread count.
#[derive(Debug, Default)]
pub struct Samples(std::sync::atomic::AtomicU64);

impl Samples {
    pub fn get(&self) -> u64 {
        self.0.load(std::sync::atomic::Ordering::Relaxed)
    }

    pub fn set(&self, value: u64) {
        self.0.store(value, std::sync::atomic::Ordering::Relaxed)
    }

    fn add(&self, n: u64) {
        self.0.fetch_add(n, std::sync::atomic::Ordering::Relaxed);
    }
}

impl Clone for Samples {
    fn clone(&self) -> Self {
        Samples(self.get().into())
    }
}

impl Target<'_> {
    /// Index of pixel (x, y) in window coordinates; y lies in the band.
    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        (y - self.y0) * self.width + x
    }
}

impl Framebuffer {
    /// The whole framebuffer as one band (no allocation unless multisampled: a
    /// triangle drawn alone asks for it each time).
    pub fn target(&mut self) -> Target<'_> {
        let (width, height) = (self.width, self.height);
        let total = &self.samples;
        let sample = self.sample;
        let keep_alpha = self.keeps_alpha();
        let mut whole = Target::whole(
            (
                &mut self.color,
                self.depth.as_mut(),
                self.stencil.as_deref_mut(),
            ),
            (width, height),
            (sample, total),
        );
        if self.precision.is_wide() {
            whole.precision = self.precision;
            whole.wide = &mut self.wide[..];
        }
        whole.keep_alpha = keep_alpha;
        // Sample 0 of a multisample buffer carries the other planes' same rows.
        if sample == Some(0) {
            whole.more = (self.more_samples.iter_mut())
                .map(|plane| {
                    Target::whole(
                        (
                            &mut plane.color,
                            plane.depth.as_mut(),
                            plane.stencil.as_deref_mut(),
                        ),
                        (width, height),
                        (sample, total),
                    )
                })
                .collect();
        }
        whole
    }

    /// The framebuffer cut into `bands` bands of whole rows, bottom first (fewer when
    /// there are fewer rows), so threads can write disjoint rows at once.
    pub fn bands(&mut self, bands: usize) -> Vec<Target<'_>> {
        let starts = even_starts(self.height, bands);
        self.target().into_bands(&starts)
    }

    /// The framebuffer cut into bands of whole rows starting at rows `starts` (rising,
    /// the first 0; each band ends where the next starts, the last at the top row).
    pub fn bands_from(&mut self, starts: &[usize]) -> Vec<Target<'_>> {
        self.target().into_bands(starts)
    }
}

impl<'a> Target<'a> {
    /// One set of buffers (colour, depth, stencil of `width`×`height`) as one band, at
    /// 8 bits.
    fn whole(
        (color, depth, stencil): (
            &'a mut [[u8; 4]],
            Option<&'a mut DepthBuffer>,
            Option<&'a mut [u8]>,
        ),
        (width, height): (usize, usize),
        (sample, total): (Option<usize>, &'a Samples),
    ) -> Self {
        Target {
            width,
            y0: 0,
            rows: height,
            color,
            wide: &mut [],
            precision: Precision::Unorm8,
            depth: depth.map(|d| (&mut d.values[..], d.bits)),
            stencil,
            samples: 0,
            keep_alpha: false,
            sample,
            more: Vec::new(),
            total,
        }
    }

    /// This band, borrowed again (for a while: [`Target::bands`]).
    pub fn reborrow(&mut self) -> Target<'_> {
        Target {
            width: self.width,
            y0: self.y0,
            rows: self.rows,
            color: &mut *self.color,
            wide: &mut *self.wide,
            precision: self.precision,
            depth: self
                .depth
                .as_mut()
                .map(|(values, bits)| (&mut **values, *bits)),
            stencil: self.stencil.as_deref_mut(),
            samples: 0,
            keep_alpha: self.keep_alpha,
            sample: self.sample,
            more: self.more.iter_mut().map(Target::reborrow).collect(),
            total: self.total,
        }
    }

    /// This band cut into `bands` bands of whole rows, bottom first, as
    /// [`Framebuffer::bands`].
    pub fn bands(&mut self, bands: usize) -> Vec<Target<'_>> {
        let starts = even_starts(self.rows, bands);
        let y0 = self.y0;
        let starts: Vec<usize> = starts.into_iter().map(|s| s + y0).collect();
        self.reborrow().into_bands(&starts)
    }

    /// This band cut into bands of whole rows starting at window rows `starts` (rising,
    /// the first this band's first; each band ends where the next starts, the last at
    /// this band's end), each with its rows of every plane.
    pub fn into_bands(mut self, starts: &[usize]) -> Vec<Target<'a>> {
        let end = self.y0 + self.rows;
        let width = self.width;
        let mut color = std::mem::take(&mut self.color);
        let mut wide = std::mem::take(&mut self.wide);
        let mut depth = self.depth.take();
        let mut stencil = self.stencil.take();
        let mut more: Vec<_> = (std::mem::take(&mut self.more).into_iter())
            .map(|plane| plane.into_bands(starts).into_iter())
            .collect();
        let mut out = Vec::with_capacity(starts.len());
        for (i, &y0) in starts.iter().enumerate() {
            let next = starts.get(i + 1).map_or(end, |&e| e.min(end));
            let rows = next.saturating_sub(y0);
            let len = rows * width;
            let band_color;
            (band_color, color) = std::mem::take(&mut color).split_at_mut(len);
            let wide_len = len.min(wide.len());
            let band_wide;
            (band_wide, wide) = std::mem::take(&mut wide).split_at_mut(wide_len);
            let band_depth = depth.as_mut().map(|(values, bits)| {
                let band;
                (band, *values) = std::mem::take(values).split_at_mut(len);
                (band, *bits)
            });
            let band_stencil = stencil.as_mut().map(|values| {
                let band;
                (band, *values) = std::mem::take(values).split_at_mut(len);
                band
            });
            out.push(Target {
                width,
                y0,
                rows,
                color: band_color,
                wide: band_wide,
                precision: self.precision,
                depth: band_depth,
                stencil: band_stencil,
                samples: 0,
                keep_alpha: self.keep_alpha,
                sample: self.sample,
                more: more.iter_mut().filter_map(|bands| bands.next()).collect(),
                total: self.total,
            });
        }
        out
    }
}

/// The first rows of `bands` bands of about equal height over `rows` rows (fewer when
/// there are fewer rows).
fn even_starts(rows: usize, bands: usize) -> Vec<usize> {
    let per_band = rows.div_ceil(bands.max(1)).max(1);
    (0..rows).step_by(per_band).collect()
}

/// Clears of at least this many pixels are shared between threads/// Clears of at least this many pixels are shared between threads: a serial clear of a
/// big frame is a visible part of the calling thread's time (`bench/README.md`,
/// "Tuning").
const PARALLEL_CLEAR: usize = 256 * 1024;

/// Fills `color` and `depth` (each a slice and its value) in `threads` parts at once.
fn fill_on_threads(
    color: Option<(&mut [[u8; 4]], [u8; 4])>,
    depth: Option<(&mut [u32], u32)>,
    threads: usize,
) {
    let chunk = |len: usize| len.div_ceil(threads).max(1);
    let mut color = color.map(|(slice, value)| (slice.chunks_mut(chunk(slice.len())), value));
    let mut depth = depth.map(|(slice, value)| (slice.chunks_mut(chunk(slice.len())), value));
    let parts: Vec<_> = (0..threads)
        .map(|_| {
            let c = color
                .as_mut()
                .and_then(|(parts, v)| Some((parts.next()?, *v)));
            let d = depth
                .as_mut()
                .and_then(|(parts, v)| Some((parts.next()?, *v)));
            (c, d)
        })
        .collect();
    crate::workers::run_parts(parts, |(c, d)| {
        if let Some((slice, value)) = c {
            slice.fill(value);
        }
        if let Some((slice, value)) = d {
            slice.fill(value);
        }
    });
}

/// What glClear writes, with the masks that limit it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClearValues {
    pub color: Option<([u8; 4], [bool; 4])>,
    /// The clear colour as glClearColor set it (unclamped), for a wide colour buffer.
    pub wide: [f32; 4],
    pub depth: Option<f64>,
    pub stencil: Option<(u8, u8)>,
    /// The accumulation clear value, already converted to the buffer's 16-bit values.
    pub accum: Option<[i16; 4]>,
}

impl Framebuffer {
    /// Clears the pixels x0..x1 × y0..y1 (already clipped to the framebuffer).
    ///
    /// Whole rows of colour (under no colour mask) and depth are cleared on up to
    /// `threads` threads when there are enough of them.
    pub fn clear(
        &mut self,
        (x0, y0, x1, y1): (usize, usize, usize, usize),
        values: &ClearValues,
        threads: usize,
    ) {
        let width = self.width;
        let whole_rows = x0 == 0 && x1 == width;
        let pixels = (y1 - y0) * width;
        let mut values = *values;
        if let Some((_, mask)) = values.color.as_mut() {
            mask[3] &= !self.keeps_alpha();
        }
        if let (Some((_, mask)), true) = (values.color, self.precision.is_wide()) {
            values.color = None;
            self.clear_wide((x0, y0, x1, y1), &values.wide, mask);
        }
        if whole_rows && threads > 1 && pixels >= PARALLEL_CLEAR {
            let color = match values.color {
                Some((color, [true, true, true, true])) => {
                    values.color = None;
                    Some((&mut self.color[y0 * width..y1 * width], color))
                }
                _ => None,
            };
            let depth = match (values.depth, self.depth.as_mut()) {
                (Some(z), Some(depth)) => {
                    values.depth = None;
                    let value = quantize_depth_f64(z, depth.bits);
                    Some((&mut depth.values[y0 * width..y1 * width], value))
                }
                _ => None,
            };
            fill_on_threads(color, depth, threads);
        }
        let rows = || (y0..y1).map(move |y| y * width + x0..y * width + x1);
        if let Some((color, mask)) = values.color {
            // The written channels' bytes of a pixel as one word (a window without alpha
            // keeps its alpha: a loop per channel there took an eighth of glxgears'
            // frame).
            let kept = u32::from_le_bytes(mask.map(|on| if on { 0 } else { 0xFF }));
            let value = u32::from_le_bytes(color) & !kept;
            for row in rows() {
                if kept == 0 {
                    self.color[row].fill(color);
                } else {
                    for pixel in &mut self.color[row] {
                        *pixel = (u32::from_le_bytes(*pixel) & kept | value).to_le_bytes();
                    }
                }
            }
        }
        if let (Some(z), Some(depth)) = (values.depth, self.depth.as_mut()) {
            let value = quantize_depth_f64(z, depth.bits);
            for row in rows() {
                depth.values[row].fill(value);
            }
        }
        if let (Some((value, mask)), Some(stencil)) = (values.stencil, self.stencil.as_mut()) {
            for row in rows() {
                for s in &mut stencil[row] {
                    *s = (*s & !mask) | (value & mask);
                }
            }
        }
        if let (Some(value), Some(accum)) = (values.accum, self.accum.as_mut()) {
            for row in rows() {
                accum[row].fill(value);
            }
        }
    }
}

impl Framebuffer {
    /// Takes the 8-bit values of the pixels x0..x1 × y0..y1 into the wide plane (no-op
    /// without one), after a writer that writes bytes only (glBlitFramebuffer).
    pub fn widen_rect(&mut self, (x0, x1, y0, y1): (usize, usize, usize, usize)) {
        if !self.precision.is_wide() {
            return;
        }
        for y in y0..y1.min(self.height) {
            let row = y * self.width + x0..y * self.width + x1.min(self.width);
            for (wide, pixel) in self.wide[row.clone()].iter_mut().zip(&self.color[row]) {
                *wide = self.precision.pack(&pixel.map(|c| f32::from(c) / 255.0));
            }
        }
    }

    /// The colour part of [`Framebuffer::clear`] for a wide colour buffer: `color`
    /// stored at its precision, and in 8 bits, under `mask`.
    fn clear_wide(
        &mut self,
        (x0, y0, x1, y1): (usize, usize, usize, usize),
        color: &[f32; 4],
        mask: [bool; 4],
    ) {
        let stored = self.precision.pack(color);
        for y in y0..y1 {
            let row = y * self.width + x0..y * self.width + x1;
            for (wide, pixel) in self.wide[row.clone()].iter_mut().zip(&mut self.color[row]) {
                for c in 0..4 {
                    if mask[c] {
                        wide[c] = stored[c];
                    }
                }
                *pixel = self.precision.to_unorm8(wide);
            }
        }
    }
}

/// A window system's destination for finished frames: glFlush / glFinish (and the window
/// system's own flush points) hand it the framebuffer.
pub trait Presenter: Send {
    fn present(&mut self, fb: &Framebuffer);

    /// The drawable's size now, when the window system can tell. glViewport asks, as
    /// Mesa's drivers do, so a program that resizes its window and sets the viewport
    /// draws its next frame into buffers of the new size.
    fn drawable_size(&mut self) -> Option<(usize, usize)> {
        None
    }
}
