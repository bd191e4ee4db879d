//! Deferred triangles. glEnd of a filled, untextured triangle batch does not draw at
//! once: the batch joins a queue of draws sharing one [`DrawState`] (its vertices wait,
//! untransformed, in `vertex::transform::Queued`), drawn together at the next flush
//! point — a draw with other state, any other access to the framebuffer (clears, pixel
//! rectangles, readback, glFlush / glFinish, swaps, resizes), or a full queue. Then all
//! the threads transform and light the queue into the clip-space vertices and window
//! coordinates held here, and rasterize it together in bands of rows
//! ([`super::draw_prepared`]), so a frame's many small batches (the strips of a
//! sphere) use every thread; every pixel still sees the same triangles in the same
//! order, so the image is the one drawing each batch at once gives.

use super::clip::ClipVertex;
use super::{DrawState, Mode, ViewportTransform, WindowCoords};
use crate::framebuffer::ColorBuffer;

/// The queue holds up to about this many vertices (≈ 17 MB with their clip-space and
/// window values) before it is drawn: enough to share out between threads and to pay
/// for starting them (8K–24K measured slower on the sphere and tiny benches, 128K no
/// faster).
const DEFERRED_VERTICES: usize = 64 * 1024;

/// One queued glBegin/glEnd: its mode and its vertices' range in the queue.
#[derive(Clone, Copy, Debug)]
pub struct QueuedDraw {
    pub mode: Mode,
    pub start: usize,
    pub len: usize,
}

/// The queued draws, their vertices and the state and colour buffers they share.
#[derive(Debug, Default)]
pub struct Deferred {
    key: Option<(DrawState, &'static [ColorBuffer])>,
    /// The queued draws' clip-space vertices, in order: the first `used` (the buffer
    /// is kept from queue to queue, and grows only past its longest use).
    vertices: Vec<ClipVertex>,
    used: usize,
    /// The window coordinates of `vertices[..used]`.
    coords: WindowCoords,
    draws: Vec<QueuedDraw>,
}

/// What [`Deferred::drain`] hands over to be drawn.
pub struct Pending<'a> {
    pub state: DrawState,
    pub buffers: &'static [ColorBuffer],
    pub vertices: &'a [ClipVertex],
    pub coords: &'a WindowCoords,
    pub draws: &'a [QueuedDraw],
}

impl Deferred {
    /// Whether a draw with `state` into `buffers` can join the queue (empty, or
    /// holding draws with the same state and buffers).
    pub fn accepts(&self, state: &DrawState, buffers: &[ColorBuffer]) -> bool {
        match &self.key {
            None => true,
            Some((queued, queued_buffers)) => queued == state && *queued_buffers == buffers,
        }
    }

    /// Whether `n` more vertices fit (an empty queue takes any number: a big batch is
    /// drawn alone rather than copied in behind others).
    pub fn has_room(&self, n: usize) -> bool {
        self.used == 0 || self.used + n <= DEFERRED_VERTICES
    }

    pub fn is_empty(&self) -> bool {
        self.key.is_none()
    }

    /// The queued draws' clip-space vertices and their window coordinates, for T&L to
    /// fill before [`Self::drain`], and the viewport of the queued draws.
    pub fn buffers(&mut self) -> (&mut [ClipVertex], &mut WindowCoords, ViewportTransform) {
        if self.vertices.len() < self.used {
            self.vertices
                .resize(self.used, ClipVertex::unlit([0.0; 4], [0.0; 4]));
        }
        self.coords.resize(self.used);
        let viewport = self.key.as_ref().map(|(state, _)| state.viewport);
        (
            &mut self.vertices[..self.used],
            &mut self.coords,
            viewport.unwrap_or(ViewportTransform::new(0, 0, 0, 0, 0.0, 1.0)),
        )
    }

    /// Queues one draw of `n` vertices (the caller checked [`Self::accepts`] first, and
    /// fills their clip-space values through [`Self::buffers`] before the queue
    /// is drawn). Returns whether the queue is now full and should be drawn.
    pub fn queued(
        &mut self,
        mode: Mode,
        n: usize,
        state: &DrawState,
        buffers: &'static [ColorBuffer],
    ) -> bool {
        debug_assert!(self.accepts(state, buffers));
        self.key.get_or_insert((*state, buffers));
        self.draws.push(QueuedDraw {
            mode,
            start: self.used,
            len: n,
        });
        self.used += n;
        self.used >= DEFERRED_VERTICES
    }

    /// Hands the queued draws to `draw` (nothing when there are none) and empties the
    /// queue.
    pub fn drain(&mut self, draw: impl FnOnce(Pending)) {
        let Some((state, buffers)) = self.key.take() else {
            return;
        };
        draw(Pending {
            state,
            buffers,
            vertices: &self.vertices[..self.used],
            coords: &self.coords,
            draws: &self.draws,
        });
        self.used = 0;
        self.draws.clear();
    }
}
