//! Window coordinates of a batch's vertices ([`WindowCoords`]): outcodes, window
//! positions, snapped positions and front colours, computed once per vertex (on all
//! threads for big batches), with per-row vertex counts for sharing bands out.

use super::bands::PARALLEL_BATCH;
use super::clip::ClipVertex;
use super::window_block;
use super::DrawState;
use super::Mode;
use super::ViewportTransform;
use crate::memory;
use crate::memory::OutOfMemory;
use crate::raster::fixed::{snap, ONE};

/// What is computed once per vertex of a batch: outcodes, and window positions (x, y,
/// z, 1/w) and their snapped fixed-point x, y for the vertices inside the view volume
/// (zero for the others). The buffers are kept from batch to batch.
#[derive(Debug, Default)]
pub struct WindowCoords {
    pub(super) outcodes: Vec<u16>,
    pub(super) window: Vec<[f32; 4]>,
    pub(super) snapped: Vec<(i64, i64)>,
    /// The front colour, copied while the clip vertex is in the cache: the band walk
    /// then reads these 16 bytes a vertex instead of a 164-byte clip vertex.
    pub(super) front: Vec<[f32; 4]>,
    /// For batches that may be drawn in balanced bands (at least [`PARALLEL_BATCH`]
    /// vertices): how many vertices inside the view volume lie in each [`ROW_BINS`] bin
    /// of rows, one set of bins per part (see [`Self::parts`]); empty otherwise.
    /// Counted in the window pass, which runs on all the threads, so that sharing the
    /// rows out between threads does not need a walk over the triangles on one.
    pub(super) rows: Vec<u32>,
    /// How many vertices the batch has (the buffers may be longer).
    pub(super) len: usize,
}

/// The bins of [`WindowCoords::rows`]: rows `ROWS_PER_BIN·k ..` go to bin k, the rows
/// past the last bin to the last.
pub(super) const ROW_BINS: usize = 1024;
pub(super) const ROWS_PER_BIN: usize = 4;

/// The [`WindowCoords`] of a run of a batch's vertices.
pub struct WindowPart<'a> {
    pub(super) outcodes: &'a mut [u16],
    pub(super) window: &'a mut [[f32; 4]],
    pub(super) snapped: &'a mut [(i64, i64)],
    pub(super) front: &'a mut [[f32; 4]],
    /// The part's row bins (see [`WindowCoords::rows`]), or empty.
    pub(super) rows: &'a mut [u32],
}

impl WindowCoords {
    /// Holds `n` vertices' values (not computed yet). The buffers only grow: their
    /// first `len` are the batch's (refilling a queue's worth of defaults after a
    /// shorter one was a serial memset of megabytes). Or [`OutOfMemory`], the buffers
    /// as they were.
    pub fn resize(&mut self, n: usize) -> Result<(), OutOfMemory> {
        if self.outcodes.len() < n {
            let more = n - self.outcodes.len();
            memory::reserve(&mut self.outcodes, more)?;
            memory::reserve(&mut self.window, more)?;
            memory::reserve(&mut self.snapped, more)?;
            memory::reserve(&mut self.front, more)?;
            self.outcodes.resize(n, 0);
            self.window.resize(n, [0.0; 4]);
            self.snapped.resize(n, (0, 0));
            self.front.resize(n, [0.0; 4]);
        }
        self.len = n;
        Ok(())
    }

    /// All the values as one part, to be filled by [`WindowPart::fill`]; with row bins
    /// (starting at zero) when `count_rows`, for a segment of a queue that may be drawn
    /// in balanced bands (see [`counts_rows`]).
    pub fn whole(&mut self, count_rows: bool) -> WindowPart<'_> {
        let n = self.len;
        self.rows.clear();
        self.rows.resize(if count_rows { ROW_BINS } else { 0 }, 0);
        WindowPart {
            outcodes: &mut self.outcodes[..n],
            window: &mut self.window[..n],
            snapped: &mut self.snapped[..n],
            front: &mut self.front[..n],
            rows: &mut self.rows,
        }
    }

    /// The values in parts of `chunk` vertices (the last shorter), in order. Their row
    /// bins start at zero.
    pub(super) fn parts(&mut self, chunk: usize) -> impl Iterator<Item = WindowPart<'_>> {
        let chunk = chunk.max(1);
        let n = self.len;
        let bins = if counts_rows(n) { ROW_BINS } else { 0 };
        self.rows.clear();
        self.rows.resize(n.div_ceil(chunk) * bins, 0);
        let rows = self.rows.chunks_mut(bins.max(1));
        self.outcodes[..n]
            .chunks_mut(chunk)
            .zip(self.window[..n].chunks_mut(chunk))
            .zip(self.snapped[..n].chunks_mut(chunk))
            .zip(self.front[..n].chunks_mut(chunk))
            .zip(rows.chain(std::iter::repeat_with(|| &mut [][..])))
            .map(
                |((((outcodes, window), snapped), front), rows)| WindowPart {
                    outcodes,
                    window,
                    snapped,
                    front,
                    rows,
                },
            )
    }

    /// The values of `vertices`, computed in chunks on `threads` threads for batches of
    /// at least [`PARALLEL_WINDOW`] vertices (each vertex's values depend on it alone).
    pub(super) fn compute(
        &mut self,
        vertices: &[ClipVertex],
        viewport: &ViewportTransform,
        threads: usize,
    ) -> Result<(), OutOfMemory> {
        let n = vertices.len();
        self.resize(n)?;
        if threads <= 1 || n < PARALLEL_WINDOW {
            if let Some(mut part) = self.parts(n).next() {
                part.fill(vertices, viewport, true);
            }
            return Ok(());
        }
        let chunk = n.div_ceil(threads);
        let parts = vertices.chunks(chunk).zip(self.parts(chunk)).collect();
        crate::workers::run_parts(parts, |(vertices, mut part)| {
            part.fill(vertices, viewport, true)
        });
        Ok(())
    }
}

impl WindowPart<'_> {
    /// The values of vertices `from..from + len` of the part.
    pub fn slice(&mut self, from: usize, len: usize) -> WindowPart<'_> {
        let range = from..from + len;
        WindowPart {
            outcodes: &mut self.outcodes[range.clone()],
            window: &mut self.window[range.clone()],
            snapped: &mut self.snapped[range.clone()],
            front: &mut self.front[range],
            rows: self.rows,
        }
    }

    /// Computes the values of `vertices` (as many as the part holds); their user clip
    /// distances are tested only when `user_planes` (else they all hold 1: the view
    /// volume's planes alone are much cheaper).
    pub fn fill(
        &mut self,
        vertices: &[ClipVertex],
        viewport: &ViewportTransform,
        user_planes: bool,
    ) {
        // Blocks of vertices at a time where no user plane needs testing.
        let done = if user_planes {
            0
        } else {
            window_block::fill_blocks(
                vertices,
                viewport,
                self.outcodes,
                self.window,
                self.snapped,
                self.front,
            )
        };
        let parts = self.outcodes[done..]
            .iter_mut()
            .zip(self.window[done..].iter_mut());
        let parts = parts
            .zip(self.snapped[done..].iter_mut())
            .zip(self.front[done..].iter_mut());
        for (v, (((code, w), s), f)) in vertices[done..].iter().zip(parts) {
            *code = if user_planes {
                v.outcode()
            } else {
                v.view_outcode()
            };
            *w = if *code == 0 {
                viewport.window(v)
            } else {
                [0.0; 4]
            };
            *s = (snap(w[0]), snap(w[1]));
            *f = v.colors[0];
        }
        if !self.rows.is_empty() {
            count_rows(self.outcodes, self.snapped, self.rows);
        }
    }
}

/// Adds the vertices inside the view volume to the row `bins` of their snapped y.
pub(super) fn count_rows(outcodes: &[u16], snapped: &[(i64, i64)], bins: &mut [u32]) {
    let last = bins.len() - 1;
    for (code, s) in outcodes.iter().zip(snapped) {
        if *code == 0 {
            let row = s.1.div_euclid(ONE).max(0) as usize;
            bins[(row / ROWS_PER_BIN).min(last)] += 1;
        }
    }
}

/// Whether a batch (or queue) of `n` vertices may be drawn in balanced bands, and so
/// needs the row bins of [`WindowCoords::rows`].
pub fn counts_rows(n: usize) -> bool {
    n >= PARALLEL_BATCH
}

/// Batches with at least this many vertices compute their window positions on several
/// threads (fewer do not pay for handing work to them).
pub(super) const PARALLEL_WINDOW: usize = 16 * 1024;

/// The window coordinates [`draw`] needs for a glBegin/glEnd of `mode` (none for
/// points and lines), or [`OutOfMemory`]. Computed once, before the batch is drawn
/// into each of its colour buffers.
pub fn window_coords(
    mode: Mode,
    vertices: &[ClipVertex],
    state: &DrawState,
) -> Result<WindowCoords, OutOfMemory> {
    let mut coords = WindowCoords::default();
    if !matches!(
        mode,
        Mode::Points | Mode::Lines | Mode::LineStrip | Mode::LineLoop
    ) {
        coords.compute(vertices, &state.viewport, state.threads)?;
    }
    Ok(coords)
}
