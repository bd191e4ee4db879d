//! Drawing a batch's triangles in bands of rows on all the threads: where the bands
//! start so that they share the work evenly, the binning that puts each triangle once
//! into the bands it draws in (so a thread's cost does not grow with the number of
//! threads), and the prefetch of the framebuffer rows a few triangles ahead. Every
//! pixel sees the same triangles in the same order as on one thread.

use super::draw_queued;
use super::draw_triangle;
use super::for_each_queued_triangle;
use super::shown_face;
use super::Batch;
use super::CullFace;
use super::DrawInputs;
use super::DrawState;
use super::Edges;
use super::Extent;
use super::Mode;
use super::Scratch;
use super::ROWS_PER_BIN;
use super::ROW_BINS;
use crate::framebuffer::Framebuffer;
use crate::framebuffer::Target;
use crate::raster::fixed::ONE;

/// How many vertices ahead of the triangle being drawn [`prefetch_pixels`] looks.
pub(super) const PREFETCH_AHEAD: usize = 24;

/// Prefetches the colour and depth of the pixel under vertex `v` of `batch`, and of the
/// pixel below, when they lie in one of `bands`: a triangle drawn a few triangles later
/// is likely there, and small scattered triangles otherwise wait on memory for
/// each row they touch.
#[inline]
pub(super) fn prefetch_pixels(batch: &Batch, v: usize, bands: &[Target]) {
    if batch.outcodes.get(v) != Some(&0) {
        return;
    }
    let (x, y) = batch.snapped[v];
    let (x, y) = ((x / ONE) as usize, (y / ONE) as usize);
    let Some(band) = bands
        .iter()
        .find(|b| y >= b.y0 && y < b.y0 + b.rows && x < b.width)
    else {
        return;
    };
    let at = band.index(x, y);
    crate::simd::prefetch(band.color, at);
    crate::simd::prefetch(band.color, at + band.width);
    if let Some((depth, _)) = &band.depth {
        crate::simd::prefetch(depth, at);
        crate::simd::prefetch(depth, at + band.width);
    }
}

/// Filled-triangle batches with at least this many vertices are drawn by all the
/// rasterizer threads at once, each into its own bands of rows (see
/// [`draw_triangles_in_bands`]); smaller ones are not worth starting threads for.
pub(super) const PARALLEL_BATCH: usize = 1024;

/// Where triangles are rasterized: the whole framebuffer, as one band (a big triangle
/// is then split across threads by [`rasterize_triangle`]), or one thread's bands of
/// rows.
pub(super) enum Sink<'f, 'b> {
    Whole(&'f mut Target<'b>),
    Bands(&'f mut [Target<'b>]),
}

impl Sink<'_, '_> {
    /// Whether a triangle with snapped vertices `p` may draw anything here.
    #[inline]
    pub(super) fn covers(&self, p: &[(i64, i64); 3]) -> bool {
        match self {
            Sink::Whole(_) => true,
            Sink::Bands(bands) => {
                let min_y = p[0].1.min(p[1].1).min(p[2].1);
                let max_y = p[0].1.max(p[1].1).max(p[2].1);
                bands.iter().any(|band| band_covers(band, min_y, max_y))
            }
        }
    }
}

/// Whether rows of fixed-point y in [min_y, max_y] (snapped, see [`crate::raster::snap`])
/// may touch `band`.
#[inline]
pub(super) fn band_covers(band: &Target, min_y: i64, max_y: i64) -> bool {
    let (y0, y1) = (band.y0 as i64, (band.y0 + band.rows) as i64);
    let (first, last) = rows_drawn(min_y, max_y, band.sample.is_some());
    last >= y0 && first < y1
}

/// The rows a triangle between snapped y `min` and `max` may draw, first and last:
/// those whose pixel centres (at whole fixed-point values, see `snap`) lie between, as
/// the rasterizer's `pixel_bounds` finds them; in a `multisample` buffer, those whose
/// samples may, up to half a pixel from the centre.
#[inline(always)]
fn rows_drawn(min: i64, max: i64, multisample: bool) -> (i64, i64) {
    if multisample {
        (
            (min - ONE / 2).div_euclid(ONE),
            (max + ONE / 2).div_euclid(ONE),
        )
    } else {
        ((min + ONE - 1).div_euclid(ONE), max.div_euclid(ONE))
    }
}

/// The first rows of `threads` bands that share the batch's work about equally, the
/// work of a row counted as the number of vertices inside the view volume near it (the
/// batch's row bins, see [`WindowCoords::rows`]: in a mesh each vertex brings about one
/// triangle). Any bands give the same image; these only share the time.
pub(super) fn balanced_band_starts(batches: &[Batch], threads: usize, height: usize) -> Vec<usize> {
    let mut work = [0u64; ROW_BINS];
    for part in batches.iter().flat_map(|b| b.rows.chunks_exact(ROW_BINS)) {
        for (w, &count) in work.iter_mut().zip(part) {
            *w += u64::from(count);
        }
    }
    let total: u64 = work.iter().sum();
    let mut starts = vec![0];
    let mut sum = 0;
    for (bin, w) in work.iter().enumerate() {
        let y = bin * ROWS_PER_BIN;
        let share = starts.len() as u64;
        if share as usize == threads || y >= height {
            break;
        }
        if sum * threads as u64 >= total * share && y > *starts.last().unwrap_or(&0) {
            starts.push(y);
        }
        sum += w;
    }
    starts
}

/// About how many pixels the batch's triangles cover: their snapped bounding boxes
/// inside the viewport and scissor (a clipped triangle counts as the whole of it).
pub(super) fn covered_area(batches: &[Batch], state: &DrawState) -> i64 {
    let r = &state.triangle_rect;
    let whole = i64::from(r.x1 - r.x0).max(0) * i64::from(r.y1 - r.y0).max(0);
    let mut area = 0;
    for batch in batches {
        for (i, draw) in batch.draws.iter().enumerate() {
            let decomposition = batch.decomposition(i, state);
            for_each_queued_triangle(draw, decomposition, |v, _, _| {
                area += match batch.extent(v) {
                    Extent::Outside => 0,
                    Extent::Clipped => whole,
                    Extent::Inside(min, max) => ((max.0 - min.0) / ONE) * ((max.1 - min.1) / ONE),
                };
            });
        }
    }
    area
}

/// How [`draw_triangles_in_bands`] shares the rows between threads.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum BandLayout {
    /// One band per thread, the bands sharing the batch's work (many triangles: few
    /// then cross a band edge and are set up twice).
    Balanced,
    /// Thin bands dealt round-robin (few big triangles, whose rows vary in width: each
    /// thread gets rows from all over them).
    Interleaved,
}

/// Draws a batch of filled triangles on `state.threads` threads at once. The framebuffer
/// is cut into bands of rows, each thread owning some (see [`BandLayout`]). Balanced
/// bands take the triangles binned to them once, in order ([`bin_triangles`]);
/// interleaved ones (a few big triangles) have every thread walk all the triangles and
/// rasterize the rows of its own bands. Each pixel is then written by one thread, by the
/// same triangles in the same order as on one thread, so the image is the same for any
/// count.
pub(super) fn draw_triangles_in_bands(
    batches: &[Batch],
    layout: BandLayout,
    inputs: DrawInputs,
    fb: &mut Framebuffer,
) {
    let DrawInputs { state, .. } = inputs;
    let threads = state.threads;
    let walk_all = |bands: Vec<Target>| {
        on_each_thread(bands, threads, |bands| {
            let mut scratch = Scratch::default();
            let mut sink = Sink::Bands(bands);
            for batch in batches {
                draw_queued(batch, inputs, &mut scratch, &mut sink);
            }
        })
    };
    if layout == BandLayout::Interleaved {
        return walk_all(fb.bands(threads * 8));
    }
    let starts = balanced_band_starts(batches, threads, fb.height);
    let mut bins = BINS.with_borrow_mut(std::mem::take);
    if !bin_triangles(
        batches,
        state,
        &starts,
        (fb.height, fb.sample.is_some()),
        &mut bins,
    ) {
        // Too many vertices to name in a bin.
        return walk_all(fb.bands_from(&starts));
    }
    let bands: Vec<_> = fb.bands_from(&starts).into_iter().zip(&bins).collect();
    on_each_thread(bands, threads, |bands| {
        let mut scratch = Scratch::default();
        for (band, bin) in bands {
            let mut sink = Sink::Bands(std::slice::from_mut(band));
            for (i, &binned) in bin.iter().enumerate() {
                if let (Some(ahead), Sink::Bands(bands)) = (bin.get(i + PREFETCH_BINNED), &sink) {
                    let (batch, first) = ahead.first_vertex(batches);
                    prefetch_pixels(batch, first, bands);
                }
                match binned {
                    Binned::Triangle {
                        v,
                        provoking,
                        batch,
                        edges,
                    } => {
                        let v = v.map(|i| i as usize);
                        let batch = &batches[batch as usize];
                        let provoking = provoking as usize;
                        draw_triangle(batch, v, provoking, edges, inputs, &mut scratch, &mut sink);
                    }
                    Binned::Draw { batch, draw } => {
                        let (batch, i) = (&batches[batch as usize], draw as usize);
                        let decomposition = batch.decomposition(i, state);
                        let draw = &batch.draws[i];
                        for_each_queued_triangle(draw, decomposition, |v, provoking, edges| {
                            draw_triangle(
                                batch,
                                v,
                                provoking,
                                edges,
                                inputs,
                                &mut scratch,
                                &mut sink,
                            )
                        });
                    }
                }
            }
        }
    });
    bins.iter_mut().for_each(Vec::clear);
    BINS.with_borrow_mut(|kept| *kept = bins);
}

/// How many binned triangles ahead of the one being drawn [`prefetch_pixels`] looks.
const PREFETCH_BINNED: usize = 8;

/// A draw inside the view volume that spans at most this many bands goes whole to each
/// (its thread skips the triangles outside its rows, as cheaply as binning them).
const WHOLE_DRAW_BANDS: usize = 3;

/// Draws of at most this many vertices may go whole to their bands.
const WHOLE_DRAW_VERTICES: usize = 1024;

/// What [`bin_triangles`] puts in a band: one triangle of a batch, or a whole draw.
#[derive(Clone, Copy)]
pub(super) enum Binned {
    /// A triangle: its batch, its vertices and provoking vertex (indices into the
    /// batch), its polygon edges.
    Triangle {
        v: [u32; 3],
        provoking: u32,
        batch: u32,
        edges: Edges,
    },
    /// The triangles of draw `draw` of batch `batch` that lie in this band (a strip of a
    /// mesh, mostly, binned whole without a look at each triangle).
    Draw { batch: u32, draw: u32 },
}

impl Binned {
    /// The batch and the first vertex of what this draws.
    #[inline]
    fn first_vertex<'b, 'a>(&self, batches: &'b [Batch<'a>]) -> (&'b Batch<'a>, usize) {
        match *self {
            Binned::Triangle { v, batch, .. } => (&batches[batch as usize], v[0] as usize),
            Binned::Draw { batch, draw } => {
                let batch = &batches[batch as usize];
                (batch, batch.draws[draw as usize].start)
            }
        }
    }
}

std::thread_local! {
    /// The bins of the last batch drawn in balanced bands, kept for their capacity.
    static BINS: std::cell::RefCell<Vec<Vec<Binned>>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Puts each filled triangle of `batches` into the bins of the bands (of rows from
/// `starts`, up to `height`; of a `multisample` buffer or not) it may draw in, in
/// order: once, where every thread would otherwise walk them all. A short draw inside
/// the view volume that lies in few bands goes whole to each ([`Binned::Draw`]).
/// Triangles that draw nothing are left out: wholly outside the view volume, or inside
/// it and culled, without area or between two rows of pixel centres (the tests
/// [`draw_triangle`] and the rasterizer make); those crossing it go to every band.
/// False (and nothing binned) when a batch has more vertices, or there are more
/// batches, than a bin names.
pub(super) fn bin_triangles(
    batches: &[Batch],
    state: &DrawState,
    starts: &[usize],
    (height, multisample): (usize, bool),
    bins: &mut Vec<Vec<Binned>>,
) -> bool {
    let too_many = |n: usize| u32::try_from(n).is_err();
    if too_many(batches.len()) || batches.iter().any(|b| too_many(b.vertices.len())) {
        return false;
    }
    bins.resize_with(starts.len(), Vec::new);
    bins.iter_mut().for_each(Vec::clear);
    if state.cull == Some(CullFace::FrontAndBack) || height == 0 {
        return true;
    }
    // The band of each row.
    let mut band_of_row = vec![0u32; height];
    for (band, &y0) in starts.iter().enumerate().skip(1) {
        band_of_row[y0.min(height)..].fill(band as u32);
    }
    let last_row = height as i64 - 1;
    // (max/min: `clamp` was left a call here.)
    let band_of = |y: i64| band_of_row[y.max(0).min(last_row) as usize] as usize;
    // The first and last band that snapped y from `min` to `max` draws in; None when it
    // draws no row of the buffer.
    let bands_between = |min: i64, max: i64| {
        let (y0, y1) = rows_drawn(min, max, multisample);
        (y1 >= y0.max(0) && y0 <= last_row).then(|| (band_of(y0), band_of(y1)))
    };
    let every_band = bins.len() - 1;
    for (b, batch) in batches.iter().enumerate() {
        let put = |bins: &mut [Vec<Binned>], v: [usize; 3], provoking: usize, edges: Edges| {
            let [a, b2, c] = v;
            let codes = [batch.outcodes[a], batch.outcodes[b2], batch.outcodes[c]];
            if codes[0] & codes[1] & codes[2] != 0 {
                return;
            }
            let (first, last) = if codes[0] | codes[1] | codes[2] != 0 {
                (0, every_band)
            } else {
                let p = [batch.snapped[a], batch.snapped[b2], batch.snapped[c]];
                let bands = bands_between(
                    p[0].1.min(p[1].1).min(p[2].1),
                    p[0].1.max(p[1].1).max(p[2].1),
                );
                match bands {
                    Some(bands) if shown_face(&p, state).is_some() => bands,
                    _ => return,
                }
            };
            let binned = Binned::Triangle {
                v: v.map(|i| i as u32),
                provoking: provoking as u32,
                batch: b as u32,
                edges,
            };
            if first == last {
                bins[first].push(binned);
            } else {
                for bin in &mut bins[first..last + 1] {
                    bin.push(binned);
                }
            }
        };
        for (i, draw) in batch.draws.iter().enumerate() {
            // A short draw inside the view volume whose rows lie in few bands goes whole
            // to each (a long one is binned by triangle without a look at all its
            // vertices first: it seldom lies in so few).
            let range = draw.start..draw.start + draw.len;
            let short = (3..=WHOLE_DRAW_VERTICES).contains(&draw.len);
            if short && batch.outcodes[range.clone()].iter().all(|&c| c == 0) {
                let snapped = &batch.snapped[range];
                let min = snapped.iter().fold(i64::MAX, |m, p| m.min(p.1));
                let max = snapped.iter().fold(i64::MIN, |m, p| m.max(p.1));
                let Some((first, last)) = bands_between(min, max) else {
                    continue;
                };
                if last - first < WHOLE_DRAW_BANDS {
                    let (batch, draw) = (b as u32, i as u32);
                    for bin in &mut bins[first..last + 1] {
                        bin.push(Binned::Draw { batch, draw });
                    }
                    continue;
                }
            }
            let strip = draw.mode == Mode::TriangleStrip;
            if (!strip && draw.mode != Mode::Triangles) || state.provoking_first {
                let decomposition = batch.decomposition(i, state);
                for_each_queued_triangle(draw, decomposition, |v, provoking, edges| {
                    put(bins, v, provoking, edges)
                });
                continue;
            }
            // What `for_each_triangle` gives for these, without its generality: a
            // strip's odd triangles swap their first two vertices.
            let edges = Edges {
                mask: 0b111,
                flags: !strip,
                reset: true,
            };
            let step = if strip { 1 } else { 3 };
            let count = if draw.len < 3 {
                0
            } else {
                (draw.len - 3) / step + 1
            };
            for t in 0..count {
                let a = draw.start + step * t;
                let v = if strip && t % 2 == 1 {
                    [a + 1, a, a + 2]
                } else {
                    [a, a + 1, a + 2]
                };
                put(bins, v, a + 2, edges);
            }
        }
    }
    true
}

/// Deals `items` (bands, with what each draws) round-robin to `threads` threads and
/// runs `work` on each thread's share at once (the first share on this thread).
pub(super) fn on_each_thread<T: Send>(
    items: Vec<T>,
    threads: usize,
    work: impl Fn(&mut [T]) + Sync,
) {
    let mut per_thread: Vec<Vec<T>> = (0..threads.max(1)).map(|_| Vec::new()).collect();
    let count = per_thread.len();
    for (i, item) in items.into_iter().enumerate() {
        per_thread[i % count].push(item);
    }
    crate::workers::run_parts(per_thread, |mut items| work(&mut items));
}

#[cfg(test)]
mod tests {
    use super::super::{Part, ViewportTransform, WindowCoords};
    use super::*;
    use crate::primitive::clip::ClipVertex;

    /// Vertices at window y `ys` (x in the middle), inside the view volume.
    pub(super) fn vertices_at(ys: &[f32], height: f32) -> Vec<ClipVertex> {
        ys.iter()
            .map(|y| ClipVertex::unlit([0.0, y / height * 2.0 - 1.0, 0.0, 1.0], [1.0; 4]))
            .collect()
    }

    #[test]
    pub(super) fn bands_share_the_vertices_out_by_row() {
        let height = 400;
        let viewport = ViewportTransform::new(0, 0, 400, height, 0.0, 1.0);
        // Three quarters of the vertices on row 10, the rest on row 300; one outside
        // the view volume, which counts nowhere. Enough for two parts on two threads.
        let mut ys = vec![10.5; 12 * 1024];
        ys.extend([300.5; 4 * 1024]);
        let mut vertices = vertices_at(&ys, height as f32);
        vertices.push(ClipVertex::unlit([0.0, 3.0, 0.0, 1.0], [1.0; 4]));
        for threads in [1, 2] {
            let mut coords = WindowCoords::default();
            coords
                .compute(&vertices, &viewport, threads)
                .expect("memory");
            let part = Part {
                draws: &[],
                vertices: &vertices,
                coords: &coords,
            };
            let batch = [Batch::new(&part, &[], &[])];
            let rows = batch[0].rows;
            let mut bins = [0u32; ROW_BINS];
            for part in rows.chunks_exact(ROW_BINS) {
                bins.iter_mut().zip(part).for_each(|(b, c)| *b += c);
            }
            assert_eq!(rows.len(), threads * ROW_BINS);
            assert_eq!(bins[10 / ROWS_PER_BIN], 12 * 1024);
            assert_eq!(bins[300 / ROWS_PER_BIN], 4 * 1024);
            assert_eq!(bins.iter().sum::<u32>(), 16 * 1024);
            // The second band starts in the bin after row 10's: each band then has
            // at least half of the work before its start or after it.
            let split = (10 / ROWS_PER_BIN + 1) * ROWS_PER_BIN;
            assert_eq!(balanced_band_starts(&batch, 2, height as usize), [0, split]);
            assert_eq!(balanced_band_starts(&batch, 1, height as usize), [0]);
        }
    }

    #[test]
    pub(super) fn small_batches_count_no_rows() {
        let viewport = ViewportTransform::new(0, 0, 64, 64, 0.0, 1.0);
        let vertices = vertices_at(&[3.5; 16], 64.0);
        let mut coords = WindowCoords::default();
        coords.compute(&vertices, &viewport, 2).expect("memory");
        assert!(coords.rows.is_empty());
    }
}
