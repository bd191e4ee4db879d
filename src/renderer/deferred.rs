//! Deferred triangles. glEnd of a filled triangle batch does not draw at once: the
//! batch joins a queue of draws sharing one [`QueueKey`] (its vertices wait,
//! untransformed, in `vertex::transform::Queued`), drawn together at the next flush
//! point — a draw with other state, any other access to the framebuffer (clears, pixel
//! rectangles, readback, glFlush / glFinish, swaps, resizes), or a full queue. Then the
//! queue is cut into [`Segment`]s of whole primitives; the threads transform and light
//! the segments into the clip-space vertices and window coordinates each holds, and
//! rasterize them together in bands of rows ([`primitive::draw_prepared`]), so a frame's
//! many small batches (the strips of a sphere) use every thread; every pixel still sees
//! the same triangles in the same order, so the image is the one drawing each batch at
//! once gives. Segments are owned pieces so that a worker thread can transform a full
//! queue's while the next queue is recorded (`super::flight`).

use crate::fragment::texture::Stages;
use crate::framebuffer::{ColorBuffer, Framebuffer};
use crate::memory::{self, OutOfMemory};
use crate::primitive::clip::ClipVertex;
use crate::primitive::{self, DrawInputs, DrawState, Mode, Part, QueuedDraw, WindowCoords};

/// The queue holds up to about this many vertices (≈ 8 MB with their clip-space and
/// window values) before it is drawn: enough to share out between threads and to pay
/// for starting them, few enough that a frame's queues overlap one another's recording
/// (`super::flight`). (Measured against 64K and 16K: `bench/README.md`, "Tuning".)
const DEFERRED_VERTICES: usize = 32 * 1024;

/// A segment closes once it holds this many vertices (a draw that cannot be cut, a
/// strip or a fan, may make it longer): the unit of T&L work a thread claims.
const SEGMENT_VERTICES: usize = 4 * 1024;

/// What the draws of a queue share: the state they are drawn with, the colour buffers
/// they are drawn into and their texturing (textures are copied on write, so a queued
/// draw samples the texels it was drawn with whatever comes after it).
#[derive(Clone, Debug)]
pub struct QueueKey {
    pub state: DrawState,
    /// Where `state` came from, when known (`Context::draw_state_stamped`): two keys of
    /// one stamp have equal states, so a draw after another of the same state (a strip
    /// of a sphere after the one before) joins the queue without the states compared.
    pub stamp: Option<u64>,
    pub buffers: &'static [ColorBuffer],
    pub texturing: Option<Stages>,
}

impl PartialEq for QueueKey {
    fn eq(&self, other: &Self) -> bool {
        let same_state = match (self.stamp, other.stamp) {
            (Some(a), Some(b)) if a == b => true,
            _ => self.state == other.state,
        };
        same_state && self.buffers == other.buffers && self.texturing == other.texturing
    }
}

/// The queued draws and what they share.
#[derive(Debug, Default)]
pub struct Deferred {
    key: Option<QueueKey>,
    /// How many vertices the queued draws hold together.
    used: usize,
    draws: Vec<QueuedDraw>,
}

/// A run of whole primitives of a queue: the queue's vertices `start..start + len`,
/// their draws, and (once T&L has run) their clip-space vertices and window
/// coordinates. The buffers are kept from queue to queue and only grow.
#[derive(Debug, Default)]
pub struct Segment {
    pub start: usize,
    pub len: usize,
    /// The draws, their starts counted from the segment's first vertex.
    pub draws: Vec<QueuedDraw>,
    /// The clip-space vertices: the first `len` are the segment's.
    vertices: Vec<ClipVertex>,
    pub coords: WindowCoords,
}

impl Segment {
    /// Makes the buffers hold `len` vertices, or [`OutOfMemory`]: done when the queue
    /// is taken, on the recording thread, so that T&L (on any thread) allocates nothing.
    fn allocate(&mut self) -> Result<(), OutOfMemory> {
        let more = self.len.saturating_sub(self.vertices.len());
        memory::reserve(&mut self.vertices, more)?;
        self.coords.resize(self.len)?;
        if more > 0 {
            self.vertices
                .resize(self.len, ClipVertex::unlit([0.0; 4], [0.0; 4]));
        }
        Ok(())
    }

    /// The clip-space vertices and window coordinates for T&L to fill, `len` of each.
    pub fn outputs(&mut self) -> (&mut [ClipVertex], &mut WindowCoords) {
        (&mut self.vertices[..self.len], &mut self.coords)
    }

    fn part(&self) -> Part<'_> {
        Part {
            draws: &self.draws,
            vertices: &self.vertices[..self.len],
            coords: &self.coords,
        }
    }
}

/// A queue taken out of [`Deferred`] to be drawn: what its draws share, and its
/// segments (for T&L to fill, then [`draw_segments`]).
#[derive(Debug)]
pub struct Taken {
    pub key: QueueKey,
    /// How many vertices the segments hold together.
    pub len: usize,
    pub segments: Vec<Segment>,
}

/// Rasterizes a taken queue's `segments` (transformed), in order, as its `key` says
/// into `framebuffer` (see `Framebuffer::draw_into` for its error).
pub fn draw_segments<'a>(
    key: &QueueKey,
    segments: impl Iterator<Item = &'a Segment>,
    framebuffer: &mut Framebuffer,
) -> Result<(), OutOfMemory> {
    let parts: Vec<Part> = segments.map(Segment::part).collect();
    let inputs = DrawInputs::new(&key.state, None, key.texturing.as_ref());
    framebuffer.draw_into(key.buffers, |fb| {
        primitive::draw_prepared(&parts, inputs, fb)
    })
}

impl Deferred {
    /// Whether a draw with `key` can join the queue (empty, or holding draws with the
    /// same key).
    pub fn accepts(&self, key: &QueueKey) -> bool {
        self.key.as_ref().is_none_or(|queued| queued == key)
    }

    /// Whether draws are queued with the state of `stamp` (`QueueKey::stamp`), into
    /// `buffers`, with `texturing`.
    pub fn holds(
        &self,
        stamp: u64,
        buffers: &'static [ColorBuffer],
        texturing: &Option<Stages>,
    ) -> bool {
        self.key.as_ref().is_some_and(|queued| {
            queued.stamp == Some(stamp)
                && queued.buffers == buffers
                && queued.texturing == *texturing
        })
    }

    /// Whether `n` more vertices fit (an empty queue takes any number: a big batch is
    /// drawn alone rather than copied in behind others).
    pub fn has_room(&self, n: usize) -> bool {
        self.used == 0 || self.used + n <= DEFERRED_VERTICES
    }

    pub fn is_empty(&self) -> bool {
        self.key.is_none()
    }

    /// How many vertices the queued draws hold.
    pub fn len(&self) -> usize {
        self.used
    }

    /// Queues one draw of `n` vertices (the caller checked [`Self::accepts`] first; its
    /// vertices wait in `vertex::transform::Queued`). `follows`: nothing that ends a
    /// Mesa vbo draw (a matrix, light or material change) came since the draw before,
    /// so a GL_QUADS draw after whole GL_QUADS joins its run. Returns whether the queue
    /// is now full and should be drawn.
    pub fn queued(&mut self, mode: Mode, n: usize, key: Option<QueueKey>, follows: bool) -> bool {
        match key {
            Some(key) => {
                debug_assert!(self.accepts(&key));
                match self.key.as_mut() {
                    // An equal state of a newer stamp (a matrix changed between two
                    // spheres): the draws after it have that stamp.
                    Some(queued) => queued.stamp = key.stamp,
                    None => self.key = Some(key),
                }
            }
            None => debug_assert!(self.key.is_some(), "a draw joining an empty queue"),
        }
        // Mesa merges a GL_QUADS draw into one of whole quads before it.
        let run = match self.draws.last() {
            Some(last)
                if follows
                    && mode == Mode::Quads
                    && last.mode == Mode::Quads
                    && last.len % 4 == 0 =>
            {
                last.run + last.len
            }
            _ => 0,
        };
        self.draws.push(QueuedDraw {
            mode,
            start: self.used,
            len: n,
            run,
        });
        self.used += n;
        self.used >= DEFERRED_VERTICES
    }

    /// Empties the queue into segments (reusing the buffers of `spare`), or None when
    /// it holds no draws. When the segments' buffers cannot be had, the queue is
    /// emptied all the same and its draws are lost: [`OutOfMemory`].
    pub fn take(&mut self, spare: &mut Vec<Segment>) -> Result<Option<Taken>, OutOfMemory> {
        let Some(key) = self.key.take() else {
            return Ok(None);
        };
        let mut segments = Vec::new();
        let mut open: Option<Segment> = None;
        for draw in &self.draws {
            // Independent primitives may be cut between any two of them.
            let per_primitive = match draw.mode {
                Mode::Triangles => 3,
                Mode::Quads => 4,
                _ => draw.len,
            };
            let mut at = 0;
            while at < draw.len {
                let segment = open.get_or_insert_with(|| {
                    let mut s = spare.pop().unwrap_or_default();
                    s.start = draw.start + at;
                    s.len = 0;
                    s.draws.clear();
                    s
                });
                let (left, room) = (draw.len - at, SEGMENT_VERTICES - segment.len);
                let take = if left <= room {
                    left
                } else {
                    (room / per_primitive * per_primitive)
                        .max(per_primitive)
                        .min(left)
                };
                segment.draws.push(QueuedDraw {
                    mode: draw.mode,
                    start: segment.len,
                    len: take,
                    run: draw.run + at,
                });
                segment.len += take;
                at += take;
                if segment.len >= SEGMENT_VERTICES {
                    segments.extend(open.take());
                }
            }
        }
        segments.extend(open);
        let len = self.used;
        self.used = 0;
        self.draws.clear();
        if let Err(out_of_memory) = segments.iter_mut().try_for_each(Segment::allocate) {
            spare.append(&mut segments);
            return Err(out_of_memory);
        }
        Ok(Some(Taken { key, len, segments }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn queue(draws: &[(Mode, usize)]) -> Taken {
        let mut deferred = Deferred::default();
        let state = crate::state::Context::new(crate::state::Visual::default()).draw_state();
        for &(mode, n) in draws {
            let key = QueueKey {
                state,
                stamp: None,
                buffers: &[],
                texturing: None,
            };
            deferred.queued(mode, n, Some(key), true);
        }
        deferred
            .take(&mut Vec::new())
            .expect("memory")
            .expect("draws were queued")
    }

    /// The segments' draws, mapped back to queue indices.
    fn spans(taken: &Taken) -> Vec<(Mode, usize, usize)> {
        taken
            .segments
            .iter()
            .flat_map(|s| s.draws.iter().map(|d| (d.mode, s.start + d.start, d.len)))
            .collect()
    }

    #[test]
    fn segments_cut_independent_triangles_between_primitives_only() {
        let taken = queue(&[(Mode::Triangles, 10_000), (Mode::TriangleStrip, 9_000)]);
        let mut next = 0;
        for segment in &taken.segments {
            assert_eq!(segment.start, next, "segments follow each other");
            assert_eq!(segment.len, segment.draws.iter().map(|d| d.len).sum());
            next += segment.len;
        }
        assert_eq!(next, 19_000);
        assert_eq!(taken.len, 19_000);
        // The strip stays whole, in one segment.
        assert!(spans(&taken).contains(&(Mode::TriangleStrip, 10_000, 9_000)));
        assert!(taken.segments.len() >= 3);
        // The triangles' draw starts at 0: each piece starts on a triangle.
        for (mode, start, _) in spans(&taken) {
            if mode == Mode::Triangles {
                assert_eq!(start % 3, 0, "a triangle is never cut");
            }
        }
        let triangles: usize = spans(&taken)
            .iter()
            .filter(|s| s.0 == Mode::Triangles)
            .map(|s| s.2)
            .sum();
        assert_eq!(triangles, 10_000);
    }

    #[test]
    fn small_draws_share_a_segment_and_empty_ones_are_left_out() {
        let taken = queue(&[(Mode::Quads, 8), (Mode::Polygon, 0), (Mode::TriangleFan, 5)]);
        assert_eq!(taken.segments.len(), 1);
        assert_eq!(
            spans(&taken),
            [(Mode::Quads, 0, 8), (Mode::TriangleFan, 8, 5)]
        );
    }
}
