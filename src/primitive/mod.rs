//! Primitive assembly and the clip → divide → viewport → cull steps that feed the
//! rasterizer. Primitives decompose into points, segments and triangles the way Mesa's
//! draw module does (see [`Decomposition`]: quads split along their 0–2 diagonal on its
//! fast path and along 1–3 through its pipeline, measured against Mesa's colour
//! interpolation; quad strips along 2i–(2i+3); polygons and fans from vertex 0), each
//! carrying its provoking vertex for flat shading.
//!
//! Here: the draw entry points and the triangle, segment and fan paths. Beside them:
//! [`DrawState`] and the viewport (`draw_state`), the window-coordinate pass
//! (`window`, `window_block`), the decompositions (`decompose`), unfilled polygons
//! (`unfilled`), the bands that share triangles out between threads (`bands`), and
//! clipping, feedback and line stipple.

mod bands;
pub mod clip;
mod decompose;
mod draw_state;
pub mod feedback;
pub mod stipple;
mod unfilled;
mod window;
mod window_block;

use crate::fragment::texture::Stages;
use crate::fragment::Fragments;
use crate::framebuffer::{Framebuffer, YAxis};
use crate::raster::fixed::{snap, ONE};
use crate::raster::line::{rasterize_line_textured, Textured};
use crate::raster::triangle::{snapped_area, Extras, Shader, TexInputs, TriangleSetup, VARYINGS};
use crate::raster::{ClipRect, RasterVertex};
use clip::{clip_line, clip_polygon, ClipVertex};

use bands::*;
pub(crate) use decompose::*;
pub use draw_state::*;
use unfilled::*;
pub use window::*;

/// What a draw is drawn with beside its vertices: the validated state, and the
/// per-fragment lighting (Phong) and texturing when on; and which triangle setup it
/// takes, chosen once for the draw.
#[derive(Clone, Copy)]
pub struct DrawInputs<'a> {
    pub state: &'a DrawState,
    pub lighting: Option<FragmentLighting<'a>>,
    pub texturing: Option<&'a Stages>,
    /// Filled triangles set up nothing but positions and primary colours: no fog,
    /// separate specular or stipple, and neither per-fragment lighting nor texturing
    /// (the common case, with its own path: `draw_plain`).
    plain: bool,
}

impl<'a> DrawInputs<'a> {
    /// The inputs of a draw; `lighting` applies under Phong shading only.
    pub fn new(
        state: &'a DrawState,
        lighting: Option<FragmentLighting<'a>>,
        texturing: Option<&'a Stages>,
    ) -> Self {
        let lighting = lighting.filter(|_| state.phong);
        let plain = lighting.is_none()
            && texturing.is_none()
            && state.fog.is_none()
            && !state.color_sum
            && !state.exact_color
            && state.polygon_stipple.is_none();
        DrawInputs {
            state,
            lighting,
            texturing,
            plain,
        }
    }
}

/// Draws (their starts counted in `vertices`), their clip-space vertices and their
/// [`WindowCoords`]: one glBegin/glEnd, or a segment of a deferred queue.
#[derive(Clone, Copy)]
pub struct Part<'a> {
    pub draws: &'a [QueuedDraw],
    pub vertices: &'a [ClipVertex],
    pub coords: &'a WindowCoords,
}

/// A [`Part`]'s draws and vertices with their [`WindowCoords`] values.
#[derive(Clone, Copy)]
struct Batch<'a> {
    draws: &'a [QueuedDraw],
    /// Per draw, the index in `chunks` of the chunk holding its first vertex (see
    /// [`clipped_chunks`]).
    firsts: &'a [usize],
    /// Whether each chunk of the runs holds a vertex outside the view volume.
    chunks: &'a [bool],
    vertices: &'a [ClipVertex],
    outcodes: &'a [u16],
    window: &'a [[f32; 4]],
    snapped: &'a [(i64, i64)],
    front: &'a [[f32; 4]],
    rows: &'a [u32],
}

/// Where a triangle of a batch lies, from its vertices' outcodes and snapped positions.
enum Extent {
    /// Wholly outside one plane of the view volume: nothing to draw.
    Outside,
    /// Crossing the view volume: clipped when drawn, anywhere on the viewport.
    Clipped,
    /// Inside: its snapped fixed-point bounding box (min x, min y), (max x, max y).
    Inside((i64, i64), (i64, i64)),
}

impl<'a> Batch<'a> {
    /// The [`Extent`] of the triangle of vertices `v`.
    fn extent(&self, [a, b, c]: [usize; 3]) -> Extent {
        let codes = [self.outcodes[a], self.outcodes[b], self.outcodes[c]];
        if codes[0] & codes[1] & codes[2] != 0 {
            return Extent::Outside;
        }
        if codes[0] | codes[1] | codes[2] != 0 {
            return Extent::Clipped;
        }
        let p = [self.snapped[a], self.snapped[b], self.snapped[c]];
        Extent::Inside(
            (
                p[0].0.min(p[1].0).min(p[2].0),
                p[0].1.min(p[1].1).min(p[2].1),
            ),
            (
                p[0].0.max(p[1].0).max(p[2].0),
                p[0].1.max(p[1].1).max(p[2].1),
            ),
        )
    }

    /// How draw `i` decomposes under `state` ([`DrawState::pipeline_quads`] and
    /// [`DrawState::provoking_first`]).
    fn decomposition(&self, i: usize, state: &DrawState) -> Decomposition<'a> {
        Decomposition {
            everywhere: state.pipeline_quads,
            run: self.draws[i].run,
            chunks: self.chunks.get(self.firsts[i]..).unwrap_or(&[]),
            first_vertex: state.provoking_first,
        }
    }

    fn new(part: &Part<'a>, firsts: &'a [usize], chunks: &'a [bool]) -> Self {
        let Part {
            draws,
            vertices,
            coords,
        } = *part;
        Batch {
            draws,
            firsts,
            chunks,
            vertices,
            outcodes: &coords.outcodes[..coords.len],
            window: &coords.window[..coords.len],
            snapped: &coords.snapped[..coords.len],
            front: &coords.front[..coords.len],
            rows: &coords.rows,
        }
    }
}

/// Reusable buffers for one draw.
#[derive(Default)]
struct Scratch {
    polygon: Vec<ClipVertex>,
    clipped: Vec<ClipVertex>,
    work: Vec<ClipVertex>,
    /// The line stipple of polygon edges drawn in GL_LINE mode.
    stipple: Option<stipple::Stipple>,
}

/// Lights one fragment from its interpolated varyings: (face 0 front / 1 back, the
/// provoking vertex's material index, varyings) → colour. Used for Phong shading.
pub type FragmentLighting<'a> = &'a (dyn Fn(usize, u32, &[f32; VARYINGS]) -> [f32; 4] + Sync);

/// One glBegin/glEnd to draw: its mode and its vertices' range (in its batch, in the
/// renderer's deferred queue, or in a segment of it).
#[derive(Clone, Copy, Debug)]
pub struct QueuedDraw {
    pub mode: Mode,
    pub start: usize,
    pub len: usize,
    /// Where its first vertex lies in its run: what Mesa's vbo hands its draw module as
    /// one draw (GL_QUADS glBegin/glEnd pairs with nothing between them merge into one;
    /// see [`Decomposition`]). 0 when it starts a run.
    pub run: usize,
}

impl QueuedDraw {
    /// A draw of `len` vertices from `start` that starts its run.
    pub fn alone(mode: Mode, start: usize, len: usize) -> Self {
        QueuedDraw {
            mode,
            start,
            len,
            run: 0,
        }
    }
}

/// Draws the vertices of one glBegin/glEnd (clip coordinates, and their
/// [`window_coords`]) with `mode`. Incomplete primitives (a lone vertex of GL_LINES,
/// ...) are dropped as the spec says. `lighting` lights triangle fragments when
/// `state.phong` is set; the triangles of a big enough batch are rasterized by all the
/// threads at once.
pub fn draw(
    mode: Mode,
    vertices: &[ClipVertex],
    coords: &WindowCoords,
    inputs: DrawInputs,
    fb: &mut Framebuffer,
) {
    let DrawInputs {
        state, texturing, ..
    } = inputs;
    let n = vertices.len();
    match mode {
        Mode::Points => {
            let mut target = fb.target();
            let mut fragments = Fragments::new(&state.ops, &mut target);
            for v in vertices {
                if v.outcode() == 0 {
                    let (p, textured) = state.project_point(v, 0, texturing, true);
                    state.rasterize_point(v, &p, textured, &mut fragments);
                }
            }
        }
        Mode::Lines | Mode::LineStrip | Mode::LineLoop => {
            let mut target = fb.target();
            let mut fragments = Fragments::new(&state.ops, &mut target);
            let mut stipple = state.line_stipple.map(|(f, p)| stipple::Stipple::new(f, p));
            let segment = |a: usize, b: usize, provoking: usize, reset: bool| {
                if let (Some(s), true) = (stipple.as_mut(), reset) {
                    s.reset();
                }
                draw_segment(
                    &vertices[a],
                    &vertices[b],
                    &vertices[provoking],
                    0,
                    inputs,
                    stipple.as_mut(),
                    &mut fragments,
                )
            };
            for_each_segment(mode, n, state.provoking_first, segment)
        }
        _ => {
            let part = Part {
                draws: &[QueuedDraw::alone(mode, 0, n)],
                vertices,
                coords,
            };
            draw_prepared(&[part], inputs, fb);
        }
    }
}

/// Draws the triangles of the draws of `parts` (polygon modes: one glBegin/glEnd, or a
/// queue of them, see [`deferred`]), in order, with their vertices' [`WindowCoords`]
/// already computed. Big enough batches of filled triangles are rasterized by all the
/// threads at once.
pub fn draw_prepared(parts: &[Part], inputs: DrawInputs, fb: &mut Framebuffer) {
    let DrawInputs { state, .. } = inputs;
    let (chunks, firsts) = clipped_chunks(parts);
    let mut at = 0;
    let batches: Vec<Batch> = (parts.iter())
        .map(|part| {
            let firsts = &firsts[at..at + part.draws.len()];
            at += part.draws.len();
            Batch::new(part, firsts, &chunks)
        })
        .collect();
    if state.threads > 1 && state.polygon_mode == [PolygonMode::Fill; 2] {
        let n: usize = parts.iter().map(|p| p.vertices.len()).sum();
        let layout = if counts_rows(n) {
            Some(BandLayout::Balanced)
        } else {
            (covered_area(&batches, state) >= PARALLEL_BATCH_AREA)
                .then_some(BandLayout::Interleaved)
        };
        if let Some(layout) = layout {
            draw_triangles_in_bands(&batches, layout, inputs, fb);
            return;
        }
    }
    let mut scratch = Scratch::default();
    let mut whole = fb.target();
    let mut sink = Sink::Whole(&mut whole);
    for batch in &batches {
        for (draw, first) in batch.draws.iter().zip(batch.firsts) {
            // Each draw starts the line stipple of its unfilled polygons afresh.
            scratch.stipple = state.line_stipple.map(|(f, p)| stipple::Stipple::new(f, p));
            let one = Batch {
                draws: std::slice::from_ref(draw),
                firsts: std::slice::from_ref(first),
                ..*batch
            };
            draw_queued(&one, inputs, &mut scratch, &mut sink);
        }
    }
}

/// Draws the triangles of the batch's draws into `sink`, in order.
fn draw_queued(batch: &Batch, inputs: DrawInputs, scratch: &mut Scratch, sink: &mut Sink) {
    let DrawInputs { state, .. } = inputs;
    for (i, draw) in batch.draws.iter().enumerate() {
        let decomposition = batch.decomposition(i, state);
        for_each_queued_triangle(draw, decomposition, |v, provoking, edges| {
            if let Sink::Bands(bands) = sink {
                prefetch_pixels(batch, v[0] + PREFETCH_AHEAD, bands);
            }
            draw_triangle(batch, v, provoking, edges, inputs, scratch, sink)
        });
    }
}

/// [`for_each_triangle`] of a queued draw, with indices into the whole queue.
fn for_each_queued_triangle(
    draw: &QueuedDraw,
    decomposition: Decomposition,
    mut triangle: impl FnMut([usize; 3], usize, Edges),
) {
    let at = draw.start;
    for_each_triangle(
        draw.mode,
        draw.len,
        decomposition,
        |v, provoking, edges, _| triangle([v[0] + at, v[1] + at, v[2] + at], provoking + at, edges),
    );
}

/// Triangles with more pixels than this are split across the worker threads by rows.
const PARALLEL_AREA: i64 = 32 * 1024;

/// Batches of few vertices whose triangles cover at least this many pixels (their
/// bounding boxes) are drawn by all the threads in interleaved bands. At 32K, glxgears'
/// batches (a 300×300 window) paid more for waking a thread than it saved: 4× the
/// figure ran 10% more frames a second, and MuJoCo's loop no slower (bench/README.md).
const PARALLEL_BATCH_AREA: i64 = 4 * PARALLEL_AREA;

/// Rasterizes one set-up triangle: in bands of rows on `state.threads` threads when it
/// is big enough to pay for them. Each thread owns its rows, and a pixel's result does
/// not depend on which thread computed it, so the image is the same for any count.
fn rasterize_triangle(
    setup: &TriangleSetup,
    state: &DrawState,
    shader: Option<Shader>,
    texturing: Option<&Stages>,
    sink: &mut Sink,
) {
    let clip = &state.triangle_rect;
    let whole = match sink {
        Sink::Whole(whole) => whole,
        Sink::Bands(bands) => {
            let (min_y, max_y) = setup.y_range();
            for band in bands.iter_mut() {
                if band_covers(band, min_y, max_y) {
                    let mut fragments = Fragments::new(&state.ops, band);
                    setup.rasterize(clip, shader, texturing, &mut fragments);
                }
            }
            return;
        }
    };
    if state.threads <= 1 || setup.area_estimate(clip) < PARALLEL_AREA {
        setup.rasterize(
            clip,
            shader,
            texturing,
            &mut Fragments::new(&state.ops, whole),
        );
        return;
    }
    // Many thin bands dealt round-robin, so each thread gets rows from all over the
    // triangle (a triangle's rows vary in width: contiguous halves measured 25/75).
    let threads = state.threads;
    on_each_thread(whole.bands(threads * 8), threads, |bands| {
        for band in bands {
            setup.rasterize(
                clip,
                shader,
                texturing,
                &mut Fragments::new(&state.ops, band),
            );
        }
    });
}

/// `v` with the provoking vertex's colours when shading is flat.
fn shaded(v: &ClipVertex, provoking: &ClipVertex, flat: bool) -> ClipVertex {
    if flat {
        ClipVertex {
            colors: provoking.colors,
            secondary: provoking.secondary,
            ..*v
        }
    } else {
        *v
    }
}

/// Draws segment a→b (clipped) with the colours of `face`.
fn draw_segment(
    a: &ClipVertex,
    b: &ClipVertex,
    provoking: &ClipVertex,
    face: usize,
    inputs: DrawInputs,
    stipple: Option<&mut stipple::Stipple>,
    fragments: &mut Fragments,
) {
    let DrawInputs {
        state, texturing, ..
    } = inputs;
    // Fog applies per fragment, as llvmpipe's fragment shader does (an exponential fog
    // along a line is not a linear colour ramp, and flat shading leaves the fog
    // coordinate interpolated): an untextured fogged line takes the textured path with
    // no stages.
    let texturing = texturing.or(state.fog.map(|_| &crate::fragment::texture::NO_STAGES));
    let (a, b) = (
        shaded(a, provoking, state.flat),
        shaded(b, provoking, state.flat),
    );
    if let Some((ca, cb)) = clip_line(&a, &b) {
        // The clipper's new ends are computed as plain C (see `ViewportTransform::gallium`).
        let (pa, ta) = state.project_point(&ca, face, texturing, ca.pos == a.pos);
        let (pb, tb) = state.project_point(&cb, face, texturing, cb.pos == b.pos);
        let (clip, axis) = (&state.clip_rect, state.y_axis);
        let textured = ta.zip(tb).map(|(ta, tb)| Textured {
            texture: ta.texture,
            coords: [ta.coords[0], tb.coords[0]],
            secondary: [ta.secondary[0], tb.secondary[0]],
            fog: ta
                .fog
                .zip(tb.fog)
                .map(|((fog, fa), (_, fb))| (fog, [fa[0], fb[0]])),
        });
        let (width, shading) = (state.line_width, state.shading());
        if textured.is_none()
            && fragments.target.sample.is_some()
            && state.ops.multisample.is_some()
        {
            // Multisampled: a rectangle (see `multisample_line`).
            return multisample_line((&pa, &pb), width, (clip, axis), fragments);
        }
        match stipple {
            // The pieces' attributes are the line's, interpolated linearly in window
            // space as the draw module's stipple stage does.
            Some(stipple) => stipple.line(&pa, &pb, |a, b, t0, t1| {
                let piece = textured.as_ref().map(|t| t.piece(t0, t1));
                rasterize_line_textured(a, b, width, shading, axis, clip, piece, fragments)
            }),
            None => {
                rasterize_line_textured(&pa, &pb, width, shading, axis, clip, textured, fragments)
            }
        }
    }
}

/// A line into one sample of a multisample buffer, as llvmpipe rasterizes it there
/// (`rectangular_lines`: GL 1.5 §3.4.4's rectangle, width w across the segment, corners
/// at the ends ± (−dy, dx)·w/2/length snapped to 1/256): two triangles through the
/// triangle rasterizer, which tests the sample's coverage. Positions and corners are in
/// llvmpipe's window (`axis`: GL's for an object, y down for a window), the corners
/// then taken to GL's for the triangles. Colour and depth
/// are interpolated along the segment as the triangles' planes give them, half a pixel
/// on in x and y: llvmpipe sets multisample lines' planes up from the pixel corner
/// (`pixel_offset` 0) and its shader still adds the half pixel (measured: a ramp along
/// a line reads as the value at x + 1 from the pixel's corner). Textured lines keep the
/// aliased path.
fn multisample_line(
    (a, b): (&RasterVertex, &RasterVertex),
    width: f32,
    (clip, axis): (&ClipRect, YAxis),
    fragments: &mut Fragments,
) {
    let (dx, dy) = (a.pos[0] - b.pos[0], a.pos[1] - b.pos[1]);
    let area = dx * dx + dy * dy;
    if area == 0.0 || !area.is_finite() {
        return;
    }
    let scale = (width.clamp(1.0, 255.0) * 0.5) / area.sqrt();
    let snap = |v: f32| {
        crate::raster::fixed::iround(crate::raster::fixed::ONE_F32 * v) as f32
            / crate::raster::fixed::ONE_F32
    };
    let (tx, ty) = (snap(-dy * scale), snap(dx * scale));
    // The corners half a pixel down and left for the planes; the coverage moves back.
    let corner = |v: &RasterVertex, sign: f32| RasterVertex {
        pos: [
            v.pos[0] + sign * tx - 0.5,
            axis.y(v.pos[1] + sign * ty - 0.5),
            v.pos[2],
            v.pos[3],
        ],
        color: v.color,
    };
    let quad = [
        corner(a, -1.0),
        corner(b, -1.0),
        corner(b, 1.0),
        corner(a, 1.0),
    ];
    for t in [[0, 1, 2], [0, 2, 3]] {
        let v = t.map(|i| &quad[i]);
        if let Some(mut setup) = TriangleSetup::new(v, &Extras::default()) {
            let up = if axis.down { -ONE / 2 } else { ONE / 2 };
            setup.move_coverage((ONE / 2, up));
            setup.rasterize(clip, None, None, fragments);
        }
    }
}

/// A point into one sample of a multisample buffer, as llvmpipe rasterizes it there (not
/// its legacy points: `legacy_points` is off with multisampling): a square of side
/// `max(1, size)` snapped to 1/256 (the sprites' `fixed_width`) centred on the point,
/// two triangles through the triangle rasterizer, which tests the sample's coverage; its
/// colour and depth the vertex's. Corners are placed in llvmpipe's window, as lines'.
/// Textured points and sprites keep their own paths.
fn multisample_point(
    p: &RasterVertex,
    size: f32,
    (clip, axis): (&ClipRect, YAxis),
    fragments: &mut Fragments,
) {
    let size = if size.is_nan() { 0.0 } else { size.min(255.0) };
    let half = (crate::raster::fixed::snap_line(size).max(ONE) / 2) as f32 / ONE as f32;
    let corner = |dx: f32, dy: f32| RasterVertex {
        pos: [p.pos[0] + dx, axis.y(p.pos[1] + dy), p.pos[2], p.pos[3]],
        color: p.color,
    };
    let quad = [
        corner(-half, -half),
        corner(half, -half),
        corner(half, half),
        corner(-half, half),
    ];
    for t in [[0, 1, 2], [0, 2, 3]] {
        let v = t.map(|i| &quad[i]);
        if let Some(setup) = TriangleSetup::new(v, &Extras::default()) {
            setup.rasterize(clip, None, None, fragments);
        }
    }
}

/// Draws one triangle of the batch: vertices `v` (indices into `batch`), the provoking
/// vertex for flat shading. Triangles wholly inside the view volume skip clipping and use
/// the batch's cached window positions.
fn draw_triangle(
    batch: &Batch,
    v: [usize; 3],
    provoking: usize,
    edges: Edges,
    inputs: DrawInputs,
    scratch: &mut Scratch,
    sink: &mut Sink,
) {
    let DrawInputs { state, .. } = inputs;
    if state.cull == Some(CullFace::FrontAndBack) {
        return;
    }
    let [a, b, c] = v;
    let codes = [batch.outcodes[a], batch.outcodes[b], batch.outcodes[c]];
    if codes[0] & codes[1] & codes[2] != 0 {
        return;
    }
    let inside = codes[0] | codes[1] | codes[2] == 0;
    let snapped = [batch.snapped[a], batch.snapped[b], batch.snapped[c]];
    // Another thread's rows: skipped before anything else is read.
    if inside && !sink.covers(&snapped) {
        return;
    }
    let provoking = &batch.vertices[provoking];
    let corners = [&batch.vertices[a], &batch.vertices[b], &batch.vertices[c]];
    // (Batches with unfilled faces are drawn on one thread, into the whole framebuffer.)
    if let Sink::Whole(whole) = sink {
        if state.polygon_mode != [PolygonMode::Fill; 2]
            && draw_unfilled(
                corners,
                provoking,
                edges,
                inputs,
                scratch.stipple.as_mut(),
                whole,
            )
        {
            return;
        }
    }
    let flat = state.flat.then_some(provoking);
    if inside && inputs.plain {
        let colored = if state.flat { [provoking; 3] } else { corners };
        return draw_plain(batch, v, colored, snapped, state, sink);
    }
    if inside {
        let window = [batch.window[a], batch.window[b], batch.window[c]];
        let fan = Fan {
            polygon: &corners,
            window: &window,
            snapped: &snapped,
            flat,
            provoking,
            originals: corners,
        };
        rasterize_fan(&fan, inputs, sink);
        return;
    }
    scratch.polygon.clear();
    scratch
        .polygon
        .extend(corners.map(|v| shaded(v, provoking, state.flat)));
    clip_polygon(&scratch.polygon, &mut scratch.clipped, &mut scratch.work);
    scratch.clipped.retain(|v| v.pos[3] > 0.0);
    let polygon: Vec<&ClipVertex> = scratch.clipped.iter().collect();
    let originals = v.map(|i| &batch.vertices[i]);
    let window: Vec<[f32; 4]> = polygon.iter().map(|v| state.viewport.window(v)).collect();
    let snapped: Vec<(i64, i64)> = window.iter().map(|w| (snap(w[0]), snap(w[1]))).collect();
    let fan = Fan {
        polygon: &polygon,
        window: &window,
        snapped: &snapped,
        flat: None,
        provoking,
        originals,
    };
    rasterize_fan(&fan, inputs, sink);
}

/// The face a triangle with snapped vertices `p` shows, as the index of the colours it
/// takes (1: a back face under two-sided lighting, else 0); None when it has no area
/// after snapping or is culled.
#[inline(always)]
fn shown_face(p: &[(i64, i64); 3], state: &DrawState) -> Option<usize> {
    let area = snapped_area(p);
    if area == 0 {
        return None;
    }
    let front = (area > 0) == state.front_face_ccw;
    let culled = match state.cull {
        Some(CullFace::Front) => front,
        Some(CullFace::Back) => !front,
        _ => false,
    };
    (!culled).then_some(usize::from(state.two_sided && !front))
}

/// [`rasterize_fan`] of one filled triangle inside the view volume with a
/// `DrawInputs::plain`:
/// the same facing, culling, colours (those of `colored`: the corners, or the provoking
/// vertex thrice for flat shading) and setup, straight from the batch (the general
/// path's polygon slices and extras are a large part of a small triangle's setup).
#[inline(always)]
fn draw_plain(
    batch: &Batch,
    [a, b, c]: [usize; 3],
    colored: [&ClipVertex; 3],
    p: [(i64, i64); 3],
    state: &DrawState,
    sink: &mut Sink,
) {
    let Some(face) = shown_face(&p, state) else {
        return;
    };
    // Smooth front faces take the colours copied beside the window coordinates.
    let own = face == 0 && !state.flat;
    let mut vertices = [RasterVertex::default(); 3];
    for ((out, i), v) in vertices.iter_mut().zip([a, b, c]).zip(colored) {
        *out = RasterVertex {
            pos: batch.window[i],
            color: if own { batch.front[i] } else { v.colors[face] },
        };
    }
    let extras = Extras {
        flat: state.flat,
        llvmpipe_depth: !state.y_axis.down,
        centres_only: state.ops.multisample.is_none(),
        ..Extras::default()
    };
    let mut setup =
        TriangleSetup::new_snapped([&vertices[0], &vertices[1], &vertices[2]], &p, &extras);
    let Some(setup) = setup.as_mut() else {
        return;
    };
    if let Some(offset) = state.polygon_offset {
        offset_triangle(setup, state, offset, [0, 1, 2].map(|i| vertices[i].pos));
    }
    rasterize_triangle(setup, state, None, None, sink);
}

/// glPolygonOffset's `offset` (factor, units) on the setup of a triangle of window
/// positions `pos`: llvmpipe's own arithmetic in a float depth buffer, the plane's
/// slope and the buffer's resolution in the others.
fn offset_triangle(
    setup: &mut TriangleSetup,
    state: &DrawState,
    offset: (f32, f32),
    pos: [[f32; 4]; 3],
) {
    match (
        state.float_depth_offset(offset, pos),
        state.depth_resolution,
    ) {
        (Some(moved), _) => setup.offset_pixels(moved),
        (None, Some(mrd)) => setup.offset_depth(offset.0, offset.1, mrd),
        (None, None) => {}
    }
}

/// A convex polygon to draw as the fan (0, i, i+1): its vertices, their window
/// positions and the snapped fixed-point x, y of each, the vertex whose colours flat
/// shading shows (if any), the provoking vertex, and the triangle's vertices before
/// clipping (which tell the clipped corners apart).
struct Fan<'a> {
    polygon: &'a [&'a ClipVertex],
    window: &'a [[f32; 4]],
    snapped: &'a [(i64, i64)],
    flat: Option<&'a ClipVertex>,
    provoking: &'a ClipVertex,
    originals: [&'a ClipVertex; 3],
}

/// Rasterizes a [`Fan`]: facing and culling per triangle from its snapped area, colours
/// of the face it shows (those of `flat` for flat shading).
///
/// Plain arrays rather than `array::map`: callgrind showed those closures left uninlined
/// here, several calls per triangle on the tiny-triangle bench.
fn rasterize_fan(fan: &Fan, inputs: DrawInputs, sink: &mut Sink) {
    let Fan {
        polygon,
        window,
        snapped,
        flat,
        provoking,
        ..
    } = *fan;
    let DrawInputs {
        state,
        lighting,
        texturing,
        plain,
    } = inputs;
    for i in 1..polygon.len().saturating_sub(1) {
        let (j, k) = (i, i + 1);
        let p = [snapped[0], snapped[j], snapped[k]];
        if !sink.covers(&p) {
            continue;
        }
        let Some(face) = shown_face(&p, state) else {
            continue;
        };
        let corners = [
            flat.unwrap_or(polygon[0]),
            flat.unwrap_or(polygon[j]),
            flat.unwrap_or(polygon[k]),
        ];
        let raster = |n: usize, w: usize| RasterVertex {
            pos: window[w],
            color: corners[n].colors[face],
        };
        let vertices = [raster(0, 0), raster(1, j), raster(2, k)];
        let flat_shaded = flat.is_some() || state.flat;
        // Used in place: moved out of the Option, the setup cost a 552-byte memcpy.
        let mut setup = if plain {
            // No extras: the constant `Extras` lets the setup skip their planes.
            let extras = Extras {
                flat: flat_shaded,
                llvmpipe_depth: !state.y_axis.down,
                ..Extras::default()
            };
            TriangleSetup::new_snapped([&vertices[0], &vertices[1], &vertices[2]], &p, &extras)
        } else {
            let extras = fan_extras(fan, [0, j, k], face, flat_shaded, corners, inputs);
            TriangleSetup::new_snapped([&vertices[0], &vertices[1], &vertices[2]], &p, &extras)
        };
        let Some(setup) = setup.as_mut() else {
            continue;
        };
        if let Some(offset) = state.polygon_offset {
            offset_triangle(setup, state, offset, [window[0], window[j], window[k]]);
        }
        let material = provoking.material;
        let shader = lighting.map(|light| move |v: &[f32; VARYINGS]| light(face, material, v));
        let shader = shader.as_ref().map(|s| s as Shader);
        rasterize_triangle(setup, state, shader, texturing, sink);
    }
}

/// What a triangle (0, j, k) of a fan carries besides positions and primary colours,
/// with the colours of `face` (`corners`: its vertices, the provoking one's for flat
/// shading).
fn fan_extras<'a>(
    fan: &Fan<'a>,
    [_, j, k]: [usize; 3],
    face: usize,
    flat: bool,
    corners: [&ClipVertex; 3],
    inputs: DrawInputs,
) -> Extras<'a> {
    let (polygon, originals) = (fan.polygon, fan.originals);
    let DrawInputs {
        state,
        lighting,
        texturing,
        ..
    } = inputs;
    // A Phong shader adds the specular itself.
    let secondary = (state.color_sum && lighting.is_none()).then(|| {
        [
            corners[0].secondary[face],
            corners[1].secondary[face],
            corners[2].secondary[face],
        ]
    });
    let mut extras = Extras {
        flat,
        llvmpipe_depth: !state.y_axis.down,
        centres_only: state.ops.multisample.is_none(),
        secondary,
        varyings: lighting.map(|_| {
            [
                polygon[0].varyings,
                polygon[j].varyings,
                polygon[k].varyings,
            ]
        }),
        fog: state
            .fog
            .map(|fog| ([polygon[0].fog, polygon[j].fog, polygon[k].fog], fog)),
        // Copied only when set (as a struct field it cost a 132-byte memcpy each).
        stipple: None,
        tex: (texturing.is_some() || state.exact_color).then(|| {
            let fan = [0, j, k];
            let unclipped = |v: &ClipVertex| originals.iter().any(|o| o.pos == v.pos);
            TexInputs {
                coords: [polygon[0], polygon[j], polygon[k]].map(|v| &v.tex),
                units: texturing.map_or(0, |t| t.units()),
                gallium: fan.map(|k| {
                    let v = polygon[k];
                    state.viewport.gallium(v, state.y_axis, unclipped(v))
                }),
                axis: state.y_axis,
                three_d: texturing.is_some_and(|t| t.any_3d()),
                fog: state
                    .fog
                    .filter(|_| state.exact_color)
                    .map(|_| fan.map(|k| polygon[k].fog)),
            }
        }),
    };
    if let Some(stipple) = &state.polygon_stipple {
        extras.stipple = Some(*stipple);
    }
    extras
}
