//! The renderer: what stands between the GL state and the pixels. It owns the draw
//! target (the window's or the OSMesa buffer's framebuffer), the deferred queue of
//! untransformed batches ([`deferred`]), the queue in flight on a worker thread
//! ([`flight`]) and the rasterizer thread count. Its inputs are plain data: a validated
//! `primitive::DrawState` with a batch of vertices to queue, or a request for the
//! framebuffer to draw into or read from directly.
//!
//! The framebuffer is private: [`Renderer::framebuffer`] is the only way to it, and it
//! draws everything queued first. So "draw what is queued before touching the pixels"
//! is not a convention kept by each command but what the type allows. Sizes and bit
//! depths, which queued draws do not change, are read without drawing through
//! [`Renderer::layout`].

pub mod deferred;
pub mod flight;

use crate::fragment::texture::Stages;
use crate::framebuffer::{ColorBuffer, Framebuffer};
use crate::memory::OutOfMemory;
use crate::primitive::Mode;

use crate::vertex::transform::{Queued, Transform};
use crate::vertex::{Tables, Vertex};
use deferred::Deferred;
pub use deferred::QueueKey;
use flight::Flight;
use std::sync::Arc;

/// The name errors of the deferred queue are reported under: they are found when the
/// queue is drawn, after the glEnd that queued its last draw.
const QUEUED_DRAWS: &str = "drawing queued glBegin/glEnd batches";

pub struct Renderer {
    framebuffer: Framebuffer,
    deferred: Deferred,
    /// The queued batches' vertices, before T&L.
    queued: Queued,
    /// The queue drawn ahead, if any, and buffers for the next.
    flight: Flight,
    /// Rasterizer (and T&L) threads; starts at [`crate::workers::default_threads`].
    threads: usize,
    /// Queued draws were lost for want of memory since the GL state last looked.
    lost: Option<OutOfMemory>,
    /// The last queued draw came from glBegin/glEnd, which a GL_QUADS draw after it may
    /// join (Mesa's vbo merges those, not vertex-array draws).
    last_merges: bool,
}

/// What a framebuffer is, without its pixels: read without drawing what is queued.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    pub width: usize,
    pub height: usize,
    pub depth_bits: u32,
    pub stencil_bits: u32,
    pub accum: bool,
    pub double_buffered: bool,
    /// GL_SAMPLES (0: single-sample).
    pub samples: usize,
    /// How the colour buffer stores its values.
    pub precision: crate::framebuffer::Precision,
}

impl Layout {
    pub fn of(fb: &Framebuffer) -> Layout {
        Layout {
            width: fb.width,
            height: fb.height,
            depth_bits: fb.depth_bits(),
            stencil_bits: fb.stencil_bits(),
            accum: fb.accum.is_some(),
            double_buffered: fb.double_buffered(),
            samples: fb.sample_count(),
            precision: fb.precision,
        }
    }
}

/// The vertices of a batch to queue.
pub enum Batch<'a> {
    /// glVertex's (taken: the vector is left empty).
    Own(&'a mut Vec<Vertex>),
    /// A display list's, which stay where they are.
    Shared(&'a Arc<[Vertex]>),
}

impl Batch<'_> {
    pub fn len(&self) -> usize {
        match self {
            Batch::Own(vertices) => vertices.len(),
            Batch::Shared(vertices) => vertices.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Renderer {
    pub fn new(framebuffer: Framebuffer) -> Self {
        Renderer {
            framebuffer,
            deferred: Deferred::default(),
            queued: Queued::default(),
            last_merges: false,
            flight: Flight::default(),
            threads: crate::workers::default_threads(),
            lost: None,
        }
    }

    /// The framebuffer, with everything queued drawn into it first.
    pub fn framebuffer(&mut self) -> &mut Framebuffer {
        self.finish();
        &mut self.framebuffer
    }

    /// Draws what is queued, then puts `framebuffer` in place of the one drawn into
    /// (a drawable of another size).
    pub fn replace_framebuffer(&mut self, framebuffer: Framebuffer) {
        self.finish();
        let samples = self.framebuffer.samples.get();
        self.framebuffer = framebuffer;
        self.framebuffer.samples.set(samples);
    }

    /// Draws what is queued, then puts `framebuffer` in place of the one drawn into and
    /// returns that one (a framebuffer object bound or unbound, see `state::fbo`).
    pub fn swap_framebuffer(&mut self, framebuffer: Framebuffer) -> Framebuffer {
        self.finish();
        let samples = self.framebuffer.samples.get();
        let old = std::mem::replace(&mut self.framebuffer, framebuffer);
        self.framebuffer.samples.set(samples);
        old
    }

    /// [`Renderer::swap_framebuffer`] with an empty framebuffer: the one drawn into,
    /// taken out.
    pub fn take_framebuffer(&mut self) -> Framebuffer {
        self.swap_framebuffer(Framebuffer::from_parts(0, 0, Vec::new(), None, None))
    }

    /// The samples counted in the draws drawn so far (see `Framebuffer::samples`),
    /// without drawing what is queued.
    pub fn samples_drawn(&self) -> u64 {
        self.framebuffer.samples.get()
    }

    /// Whether every draw sent is drawn (nothing queued, nothing in flight).
    pub fn is_idle(&self) -> bool {
        self.deferred.is_empty() && self.flight.is_empty()
    }

    /// Sends what is queued on to be drawn (on a worker, when it is big enough), without
    /// waiting for it: a query whose result is asked for but not yet drawn starts it.
    pub fn start(&mut self) {
        if !self.deferred.is_empty() {
            self.draw_ahead();
        }
    }

    pub fn layout(&self) -> Layout {
        Layout::of(&self.framebuffer)
    }

    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Sets the thread count (at least one); images do not depend on it.
    pub fn set_threads(&mut self, threads: usize) {
        self.threads = threads.max(1);
    }

    /// Queues a batch of filled polygons (see [`deferred`]) drawn as `key` says, its
    /// T&L by `transform` with the batch's `tables`; `merges`: it comes from
    /// glBegin/glEnd (not a vertex-array draw: those Mesa keeps apart, each cutting its
    /// quads by its own vertices, multi-draws' sub-draws included). A queue with another
    /// key, or too full, is sent on to be drawn first.
    pub fn queue(
        &mut self,
        mode: Mode,
        key: Option<QueueKey>,
        transform: Arc<Transform>,
        batch: Batch,
        tables: Tables,
        merges: bool,
    ) {
        let n = batch.len();
        let fits = |d: &Deferred, key: &QueueKey| d.accepts(key) && d.has_room(n);
        if key.as_ref().is_some_and(|key| !fits(&self.deferred, key)) {
            self.draw_ahead();
        }
        let follows = merges && self.last_merges && self.queued.ends_with(&transform);
        self.last_merges = merges;
        match batch {
            Batch::Own(vertices) => self.queued.push(transform, vertices, tables),
            Batch::Shared(vertices) => self.queued.push_shared(transform, vertices, tables),
        }
        if self.deferred.queued(mode, n, key, follows) {
            self.draw_ahead();
        }
    }

    /// Whether a draw of `n` vertices whose state has `stamp` (see
    /// `Context::with_draw_state`), into `buffers` with `texturing`, joins the queued
    /// draws as it is: [`Self::queue`] then takes no key.
    pub fn joins(
        &self,
        stamp: u64,
        buffers: &'static [ColorBuffer],
        texturing: &Option<Stages>,
        n: usize,
    ) -> bool {
        self.deferred.holds(stamp, buffers, texturing) && self.deferred.has_room(n)
    }

    /// Draws the queue in flight, then the queued draws.
    fn finish(&mut self) {
        let drawn = self.flight.draw_now(
            &mut self.deferred,
            &mut self.queued,
            self.threads,
            &mut self.framebuffer,
        );
        self.note(drawn);
    }

    /// Sends the queued draws on to be drawn (see [`flight`]) when more draws follow:
    /// their T&L starts on a worker thread while the next queue is recorded.
    fn draw_ahead(&mut self) {
        let launched = self.flight.launch(
            &mut self.deferred,
            &mut self.queued,
            self.threads,
            &mut self.framebuffer,
        );
        self.note(launched);
    }

    /// Keeps queued draws that could not be drawn for want of memory for
    /// [`Self::take_lost`].
    fn note(&mut self, drawn: Result<(), OutOfMemory>) {
        if let Err(out_of_memory) = drawn {
            self.lost.get_or_insert(out_of_memory);
        }
    }

    /// Whether queued draws were lost for want of memory since the last call, and the
    /// name to report it under: the GL state records GL_OUT_OF_MEMORY then (the spec
    /// lets a GL record it at any command after the one that ran out).
    pub fn take_lost(&mut self) -> Option<(&'static str, OutOfMemory)> {
        self.lost.take().map(|lost| (QUEUED_DRAWS, lost))
    }
}
