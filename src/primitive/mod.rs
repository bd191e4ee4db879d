//! Primitive assembly and the clip → divide → viewport → cull steps that feed the
//! rasterizer. Primitives decompose into points, segments and triangles the way Mesa's
//! draw module does (see [`Decomposition`]: quads split along their 0–2 diagonal on its
//! fast path and along 1–3 through its pipeline, measured against Mesa's colour
//! interpolation; quad strips along 2i–(2i+3); polygons and fans from vertex 0), each
//! carrying its provoking vertex for flat shading.

pub mod clip;
pub mod feedback;
pub mod stipple;
mod window_block;

use crate::enums::*;
use crate::fragment::fog::Fog;
use crate::fragment::texture::Texturing;
use crate::fragment::{Fragment, FragmentOps};
use crate::framebuffer::{Framebuffer, Target};
use crate::memory::{self, OutOfMemory};
use crate::raster::line::Shading;
use crate::raster::line::{fused_mul_add, rasterize_line_textured, Textured};
use crate::raster::point::rasterize_point_textured;
use crate::raster::triangle::{snapped_area, Extras, Shader, TexInputs, TriangleSetup, VARYINGS};
use crate::raster::{snap, ClipRect, RasterVertex};
use crate::types::GLenum;
use clip::{clip_line, clip_polygon, ClipVertex, LitColor};

/// The ten glBegin modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
}

impl Mode {
    pub fn from_gl(mode: GLenum) -> Option<Self> {
        Some(match mode {
            GL_POINTS => Mode::Points,
            GL_LINES => Mode::Lines,
            GL_LINE_LOOP => Mode::LineLoop,
            GL_LINE_STRIP => Mode::LineStrip,
            GL_TRIANGLES => Mode::Triangles,
            GL_TRIANGLE_STRIP => Mode::TriangleStrip,
            GL_TRIANGLE_FAN => Mode::TriangleFan,
            GL_QUADS => Mode::Quads,
            GL_QUAD_STRIP => Mode::QuadStrip,
            GL_POLYGON => Mode::Polygon,
            _ => return None,
        })
    }
}

/// Which faces glCullFace removes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CullFace {
    Front,
    Back,
    FrontAndBack,
}

/// The viewport transform: window = ndc · scale + translate (per axis, z into the depth range).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewportTransform {
    pub scale: [f32; 3],
    pub translate: [f32; 3],
}

impl ViewportTransform {
    pub fn new(x: i32, y: i32, width: i32, height: i32, near: f64, far: f64) -> Self {
        let (hw, hh) = (width as f32 * 0.5, height as f32 * 0.5);
        ViewportTransform {
            scale: [hw, hh, ((far - near) * 0.5) as f32],
            translate: [x as f32 + hw, y as f32 + hh, ((far + near) * 0.5) as f32],
        }
    }

    /// Perspective divide and viewport transform of one clipped vertex: window x, y, z
    /// and 1/w.
    fn window(&self, v: &ClipVertex) -> [f32; 4] {
        let inv_w = 1.0 / v.pos[3];
        let window = |i: usize| v.pos[i] * inv_w * self.scale[i] + self.translate[i];
        [window(0), window(1), window(2), inv_w]
    }

    /// Window x, y of a vertex in gallium's y-down window of height `fb_height`, as
    /// Mesa's draw module computes them: `fma(c·(1/w), scale, translate)` in its vertex
    /// shader for vertices it did not clip (`unclipped`), plain C arithmetic for the
    /// clipper's new vertices. Texture coordinates are set up from these.
    fn gallium(&self, v: &ClipVertex, fb_height: f32, unclipped: bool) -> [f32; 2] {
        let inv_w = 1.0 / v.pos[3];
        let (sy, ty) = (-self.scale[1], fb_height - self.translate[1]);
        let (x, y) = (v.pos[0] * inv_w, v.pos[1] * inv_w);
        if unclipped {
            [
                fused_mul_add(x, self.scale[0], self.translate[0]),
                fused_mul_add(y, sy, ty),
            ]
        } else {
            [x * self.scale[0] + self.translate[0], y * sy + ty]
        }
    }

    /// [`Self::window`] with the colour of `face` (0 front, 1 back).
    fn project(&self, v: &ClipVertex, face: usize) -> RasterVertex {
        RasterVertex {
            pos: self.window(v),
            color: v.colors[face],
        }
    }

    /// [`Self::project`] of the front face with the secondary colour summed in (points and
    /// lines; only triangles add it per fragment).
    fn project_summed(&self, v: &ClipVertex, face: usize, fog: Option<&Fog>) -> RasterVertex {
        let mut r = self.project(v, face);
        r.color = LitColor {
            primary: r.color,
            secondary: v.secondary[face],
        }
        .summed();
        if let Some(fog) = fog {
            r.color = fog.apply(r.color, v.fog);
        }
        r
    }
}

/// Everything the primitive and later stages need for one draw, validated once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawState {
    pub viewport: ViewportTransform,
    /// Pixels fragments may land on: framebuffer ∩ scissor.
    pub clip_rect: ClipRect,
    /// `clip_rect` ∩ viewport, for triangles (whose geometry is clipped to the viewport).
    pub triangle_rect: ClipRect,
    pub cull: Option<CullFace>,
    pub front_face_ccw: bool,
    pub flat: bool,
    /// Two-sided lighting: back-facing polygons take the back colours.
    pub two_sided: bool,
    /// GL_SEPARATE_SPECULAR_COLOR under lighting: add the secondary colour per fragment.
    pub separate_specular: bool,
    /// GL_PHONG_WIN under lighting: triangles are lit per fragment.
    pub phong: bool,
    /// Rasterizer threads (SOFTGL_THREADS, default: the machine's cores).
    pub threads: usize,
    /// glPolygonMode of front and back faces.
    pub polygon_mode: [PolygonMode; 2],
    /// glPolygonOffset (factor, units) when GL_POLYGON_OFFSET_FILL is on.
    pub polygon_offset: Option<(f32, f32)>,
    /// The smallest depth step of the depth buffer, the unit of polygon offset.
    pub depth_resolution: f32,
    /// Every quad goes through Mesa's draw pipeline (see [`Decomposition`]).
    pub pipeline_quads: bool,
    /// GL_FOG's state when enabled.
    pub fog: Option<crate::fragment::fog::Fog>,
    /// GL_POLYGON_STIPPLE's pattern when enabled.
    pub polygon_stipple: Option<[u32; 32]>,
    pub point_size: f32,
    pub line_width: f32,
    /// glLineStipple's (factor, pattern) when GL_LINE_STIPPLE is on.
    pub line_stipple: Option<(i32, u16)>,
    pub ops: FragmentOps,
}

impl DrawState {
    /// A point or line vertex for the rasterizer with the colours of `face`. Untextured,
    /// the secondary colour and fog are applied to it at once; textured, they come after
    /// the texture environment, so the vertex keeps its primary colour and they travel
    /// with its texture coordinates.
    fn project_point<'a>(
        &self,
        v: &ClipVertex,
        face: usize,
        texturing: Option<&'a Texturing>,
    ) -> (RasterVertex, Option<Textured<'a, 1>>) {
        match texturing {
            None => (
                self.viewport.project_summed(v, face, self.fog.as_ref()),
                None,
            ),
            Some(texture) => (
                self.viewport.project(v, face),
                Some(Textured {
                    texture,
                    coords: [v.tex],
                    secondary: [v.secondary[face]],
                    fog: self.fog.map(|fog| (fog, [v.fog])),
                }),
            ),
        }
    }

    /// How lines and points interpolate colour.
    fn shading(&self) -> Shading {
        if self.flat {
            Shading::Flat
        } else {
            Shading::Smooth
        }
    }
}

/// What is computed once per vertex of a batch: outcodes, and window positions (x, y,
/// z, 1/w) and their snapped fixed-point x, y for the vertices inside the view volume
/// (zero for the others). The buffers are kept from batch to batch.
#[derive(Debug, Default)]
pub struct WindowCoords {
    outcodes: Vec<u16>,
    window: Vec<[f32; 4]>,
    snapped: Vec<(i64, i64)>,
    /// The front colour, copied while the clip vertex is in the cache: the band walk
    /// then reads these 16 bytes a vertex instead of a 164-byte clip vertex.
    front: Vec<[f32; 4]>,
    /// For batches that may be drawn in balanced bands (at least [`PARALLEL_BATCH`]
    /// vertices): how many vertices inside the view volume lie in each [`ROW_BINS`] bin
    /// of rows, one set of bins per part (see [`Self::parts`]); empty otherwise.
    /// Counted in the window pass, which runs on all the threads, so that sharing the
    /// rows out between threads does not need a walk over the triangles on one.
    rows: Vec<u32>,
    /// How many vertices the batch has (the buffers may be longer).
    len: usize,
}

/// The bins of [`WindowCoords::rows`]: rows `ROWS_PER_BIN·k ..` go to bin k, the rows
/// past the last bin to the last.
const ROW_BINS: usize = 1024;
const ROWS_PER_BIN: usize = 4;

/// The [`WindowCoords`] of a run of a batch's vertices.
pub struct WindowPart<'a> {
    outcodes: &'a mut [u16],
    window: &'a mut [[f32; 4]],
    snapped: &'a mut [(i64, i64)],
    front: &'a mut [[f32; 4]],
    /// The part's row bins (see [`WindowCoords::rows`]), or empty.
    rows: &'a mut [u32],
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
    fn parts(&mut self, chunk: usize) -> impl Iterator<Item = WindowPart<'_>> {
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
    fn compute(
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
    /// volume's planes alone were a seventh fewer instructions a tiny frame, callgrind).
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
fn count_rows(outcodes: &[u16], snapped: &[(i64, i64)], bins: &mut [u32]) {
    const ONE: i64 = crate::raster::FIXED_ONE as i64;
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

    /// How the quads of draw `i` decompose (`everywhere`: [`DrawState::pipeline_quads`]).
    fn decomposition(&self, i: usize, everywhere: bool) -> Decomposition<'a> {
        Decomposition {
            everywhere,
            run: self.draws[i].run,
            chunks: self.chunks.get(self.firsts[i]..).unwrap_or(&[]),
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

/// Batches with at least this many vertices compute their window positions on several
/// threads (about 100 instructions a vertex: fewer do not pay for starting threads).
const PARALLEL_WINDOW: usize = 16 * 1024;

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

/// Draws the vertices of one glBegin/glEnd (clip coordinates, and their
/// [`window_coords`]) with `mode`. Incomplete primitives (a lone vertex of GL_LINES,
/// ...) are dropped as the spec says. `lighting` lights triangle fragments when
/// `state.phong` is set; the triangles of a big enough batch are rasterized by all the
/// threads at once.
pub fn draw(
    mode: Mode,
    vertices: &[ClipVertex],
    coords: &WindowCoords,
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
    fb: &mut Framebuffer,
) {
    let n = vertices.len();
    let mut emit = |f: &Fragment| state.ops.process(fb, f);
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
            state,
            stipple.as_mut(),
            texturing,
            &mut emit,
        )
    };
    match mode {
        Mode::Points => {
            for v in vertices {
                if v.outcode() == 0 {
                    let (p, textured) = state.project_point(v, 0, texturing);
                    let clip = &state.clip_rect;
                    let size = state.point_size;
                    rasterize_point_textured(&p, size, state.shading(), clip, textured, &mut |f| {
                        state.ops.process(fb, f)
                    });
                }
            }
        }
        Mode::Lines | Mode::LineStrip | Mode::LineLoop => for_each_segment(mode, n, segment),
        _ => {
            let part = Part {
                draws: &[QueuedDraw::alone(mode, 0, n)],
                vertices,
                coords,
            };
            draw_prepared(&[part], state, lighting, texturing, fb);
        }
    }
}

/// Draws the triangles of the draws of `parts` (polygon modes: one glBegin/glEnd, or a
/// queue of them, see [`deferred`]), in order, with their vertices' [`WindowCoords`]
/// already computed. Big enough batches of filled triangles are rasterized by all the
/// threads at once.
pub fn draw_prepared(
    parts: &[Part],
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
    fb: &mut Framebuffer,
) {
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
            (covered_area(&batches, state) >= PARALLEL_AREA).then_some(BandLayout::Interleaved)
        };
        if let Some(layout) = layout {
            draw_triangles_in_bands(&batches, layout, state, lighting, texturing, fb);
            return;
        }
    }
    let mut scratch = Scratch::default();
    let mut sink = Sink::Whole(fb);
    for batch in &batches {
        for (draw, first) in batch.draws.iter().zip(batch.firsts) {
            // Each draw starts the line stipple of its unfilled polygons afresh.
            scratch.stipple = state.line_stipple.map(|(f, p)| stipple::Stipple::new(f, p));
            let one = Batch {
                draws: std::slice::from_ref(draw),
                firsts: std::slice::from_ref(first),
                ..*batch
            };
            draw_queued(&one, state, lighting, texturing, &mut scratch, &mut sink);
        }
    }
}

/// Draws the triangles of the batch's draws into `sink`, in order.
fn draw_queued(
    batch: &Batch,
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
    scratch: &mut Scratch,
    sink: &mut Sink,
) {
    for (i, draw) in batch.draws.iter().enumerate() {
        let walked = matches!(draw.mode, Mode::Triangles | Mode::TriangleStrip);
        if let (true, Sink::Bands([band])) = (walked, &sink) {
            let rows = (band.y0 as i64, (band.y0 + band.rows) as i64);
            draw_triangles_in_band(draw, rows, batch, state, lighting, texturing, scratch, sink);
            continue;
        }
        let decomposition = batch.decomposition(i, state.pipeline_quads);
        for_each_queued_triangle(draw, decomposition, |v, provoking, edges| {
            if let Sink::Bands(bands) = sink {
                prefetch_pixels(batch, v[0] + PREFETCH_AHEAD, bands);
            }
            draw_triangle(
                batch, v, provoking, edges, state, lighting, texturing, scratch, sink,
            )
        });
    }
}

/// [`draw_queued`] of one draw of independent triangles or a triangle strip into one
/// band of rows (`rows`, the first and past the last): as each thread walks every
/// triangle, those that cannot touch the band, wholly outside the view volume or
/// inside it but above or below the band, are skipped in a tight loop before anything
/// else of [`draw_triangle`] runs (it makes the same tests: the triangles drawn are the
/// same, in the order and with the vertices [`for_each_triangle`] gives).
#[allow(clippy::too_many_arguments)]
fn draw_triangles_in_band(
    draw: &QueuedDraw,
    (y0, y1): (i64, i64),
    batch: &Batch,
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
    scratch: &mut Scratch,
    sink: &mut Sink,
) {
    const ONE: i64 = crate::raster::FIXED_ONE as i64;
    let strip = draw.mode == Mode::TriangleStrip;
    let (at, n) = (draw.start, draw.len);
    let codes = batch.outcodes[at..at + n].windows(3);
    let snapped = batch.snapped[at..at + n].windows(3);
    let edges = Edges {
        mask: 0b111,
        flags: !strip,
        reset: true,
    };
    let step = if strip { 1 } else { 3 };
    for (t, (c, p)) in codes.zip(snapped).step_by(step).enumerate() {
        let a = at + step * t;
        if let Sink::Bands(bands) = sink {
            prefetch_pixels(batch, a + PREFETCH_AHEAD, bands);
        }
        if c[0] & c[1] & c[2] != 0 {
            continue;
        }
        if c[0] | c[1] | c[2] == 0 {
            let min_y = p[0].1.min(p[1].1).min(p[2].1);
            let max_y = p[0].1.max(p[1].1).max(p[2].1);
            if max_y.div_euclid(ONE) < y0 || min_y.div_euclid(ONE) >= y1 {
                continue;
            }
        }
        // A strip's odd triangles swap their first two vertices.
        let v = if strip && t % 2 == 1 {
            [a + 1, a, a + 2]
        } else {
            [a, a + 1, a + 2]
        };
        draw_triangle(
            batch,
            v,
            a + 2,
            edges,
            state,
            lighting,
            texturing,
            scratch,
            sink,
        );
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

/// The vertices of a run (see [`QueuedDraw::run`]) that Mesa's draw module takes
/// through its vertex stage at once, and so decides for together whether they need its
/// pipeline: measured on Mesa 22.3, the quads of one glBegin/glEnd or of merged ones
/// split 1–3 in blocks of 4096 vertices from the run's first, whatever the vertex size.
const RUN_CHUNK: usize = 4096;

/// How Mesa decomposes a draw's quads and quad strips: on its draw module's fast path
/// (quads split 0–2, a quad strip's (2i, 2i+1, 2i+3) first) unless the draw goes
/// through its pipeline (quads split 1–3, a quad strip's (2i+2, 2i, 2i+3) first), as
/// it does for every draw of indexed arrays, display-list replay, unfilled polygons and
/// user clip planes (`everywhere`), and for each [`RUN_CHUNK`] of a run with a vertex
/// outside the view volume.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Decomposition<'a> {
    pub everywhere: bool,
    /// The draw's first vertex's place in its run.
    pub run: usize,
    /// From the chunk holding the draw's first vertex: whether each chunk of the run
    /// holds a vertex outside the view volume.
    pub chunks: &'a [bool],
}

impl Decomposition<'_> {
    /// Every primitive through the pipeline (feedback and selection take that path).
    pub const PIPELINE: Decomposition<'static> = Decomposition {
        everywhere: true,
        run: 0,
        chunks: &[],
    };

    /// Whether the primitive starting at the draw's vertex `at` goes through the
    /// pipeline.
    fn pipeline(&self, at: usize) -> bool {
        let chunk = (self.run + at) / RUN_CHUNK - self.run / RUN_CHUNK;
        self.everywhere || self.chunks.get(chunk).copied().unwrap_or(false)
    }
}

/// For [`Decomposition::chunks`]: whether each chunk of each run of the quads and quad
/// strips of `parts` holds a vertex outside the view volume, all runs' chunks in one
/// list, and for every draw of every part in turn the index of the chunk holding its
/// first vertex (past the list for other modes). Runs continue from part to part (a
/// queue's segments cut its draws).
fn clipped_chunks(parts: &[Part]) -> (Vec<bool>, Vec<usize>) {
    let mut chunks = Vec::new();
    let mut firsts = Vec::with_capacity(parts.iter().map(|p| p.draws.len()).sum());
    // The index in `chunks` of the current run's first chunk.
    let mut run_base = 0;
    for part in parts {
        let outcodes = &part.coords.outcodes[..part.coords.len];
        for draw in part.draws {
            if !matches!(draw.mode, Mode::Quads | Mode::QuadStrip) || draw.len == 0 {
                firsts.push(usize::MAX);
                continue;
            }
            if draw.run == 0 {
                run_base = chunks.len();
            }
            let last = run_base + (draw.run + draw.len - 1) / RUN_CHUNK;
            chunks.resize(chunks.len().max(last + 1), false);
            let codes = &outcodes[draw.start..draw.start + draw.len];
            for (i, &code) in codes.iter().enumerate() {
                if code != 0 {
                    chunks[run_base + (draw.run + i) / RUN_CHUNK] = true;
                }
            }
            firsts.push(run_base + draw.run / RUN_CHUNK);
        }
    }
    (chunks, firsts)
}

/// How many vertices ahead of the triangle being drawn [`prefetch_pixels`] looks.
const PREFETCH_AHEAD: usize = 24;

/// Prefetches the colour and depth of the pixel under vertex `v` of `batch`, and of the
/// pixel below, when they lie in one of `bands`: a triangle drawn a few triangles later
/// is likely there, and small scattered triangles otherwise wait on memory for
/// each row they touch.
#[inline]
fn prefetch_pixels(batch: &Batch, v: usize, bands: &[Target]) {
    if batch.outcodes.get(v) != Some(&0) {
        return;
    }
    const ONE: i64 = crate::raster::FIXED_ONE as i64;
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
const PARALLEL_BATCH: usize = 1024;

/// Where triangles are rasterized: the whole framebuffer (a big triangle is then split
/// across threads by [`rasterize_triangle`]), or one thread's bands of rows.
enum Sink<'f, 'b> {
    Whole(&'f mut Framebuffer),
    Bands(&'f mut [Target<'b>]),
}

impl Sink<'_, '_> {
    /// Whether a triangle with snapped vertices `p` may draw anything here.
    #[inline]
    fn covers(&self, p: &[(i64, i64); 3]) -> bool {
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
fn band_covers(band: &Target, min_y: i64, max_y: i64) -> bool {
    const ONE: i64 = crate::raster::FIXED_ONE as i64;
    let (y0, y1) = (band.y0 as i64, (band.y0 + band.rows) as i64);
    max_y.div_euclid(ONE) >= y0 && min_y.div_euclid(ONE) < y1
}

/// The first rows of `threads` bands that share the batch's work about equally, the
/// work of a row counted as the number of vertices inside the view volume near it (the
/// batch's row bins, see [`WindowCoords::rows`]: in a mesh each vertex brings about one
/// triangle). Any bands give the same image; these only share the time.
fn balanced_band_starts(batches: &[Batch], threads: usize, height: usize) -> Vec<usize> {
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
fn covered_area(batches: &[Batch], state: &DrawState) -> i64 {
    const ONE: i64 = crate::raster::FIXED_ONE as i64;
    let r = &state.triangle_rect;
    let whole = i64::from(r.x1 - r.x0).max(0) * i64::from(r.y1 - r.y0).max(0);
    let mut area = 0;
    for batch in batches {
        for (i, draw) in batch.draws.iter().enumerate() {
            let decomposition = batch.decomposition(i, state.pipeline_quads);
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
enum BandLayout {
    /// One band per thread, the bands sharing the batch's work (many triangles: few
    /// then cross a band edge and are set up twice).
    Balanced,
    /// Thin bands dealt round-robin (few big triangles, whose rows vary in width: each
    /// thread gets rows from all over them).
    Interleaved,
}

/// Draws a batch of filled triangles on `state.threads` threads at once. The framebuffer
/// is cut into bands of rows, each thread owning some (see [`BandLayout`]); every thread
/// walks all the triangles in order and rasterizes only the rows of its own bands. Each
/// pixel is then written by one thread, by the same triangles in the same order as on
/// one thread, so the image is the same for any count.
#[allow(clippy::too_many_arguments)]
fn draw_triangles_in_bands(
    batches: &[Batch],
    layout: BandLayout,
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
    fb: &mut Framebuffer,
) {
    let threads = state.threads;
    let bands = match layout {
        BandLayout::Balanced => {
            let starts = balanced_band_starts(batches, threads, fb.height);
            fb.bands_from(&starts)
        }
        BandLayout::Interleaved => fb.bands(threads * 8),
    };
    on_each_thread(bands, threads, |bands| {
        let mut scratch = Scratch::default();
        let mut sink = Sink::Bands(bands);
        for batch in batches {
            draw_queued(batch, state, lighting, texturing, &mut scratch, &mut sink);
        }
    });
}

/// Deals `bands` round-robin to `threads` threads and runs `work` on each thread's
/// bands at once (the first share on this thread).
fn on_each_thread<'b>(
    bands: Vec<Target<'b>>,
    threads: usize,
    work: impl Fn(&mut [Target<'b>]) + Sync,
) {
    let mut per_thread: Vec<Vec<Target>> = (0..threads.max(1)).map(|_| Vec::new()).collect();
    let count = per_thread.len();
    for (i, band) in bands.into_iter().enumerate() {
        per_thread[i % count].push(band);
    }
    crate::workers::run_parts(per_thread, |mut bands| work(&mut bands));
}

/// The segments of `n` vertices in a line mode: (start, end, provoking vertex, whether
/// the segment starts its primitive — where Mesa resets the line stipple).
pub(crate) fn for_each_segment(mode: Mode, n: usize, mut f: impl FnMut(usize, usize, usize, bool)) {
    match mode {
        Mode::Lines => (0..n / 2).for_each(|i| f(2 * i, 2 * i + 1, 2 * i + 1, true)),
        Mode::LineStrip | Mode::LineLoop if n >= 2 => {
            (0..n - 1).for_each(|i| f(i, i + 1, i + 1, i == 0));
            if mode == Mode::LineLoop {
                f(n - 1, 0, 0, false);
            }
        }
        _ => {}
    }
}

/// The triangles of `n` vertices in a polygon mode, in Mesa's order: (vertices,
/// provoking vertex, polygon edges, whether the triangle starts a primitive — where
/// Mesa's draw module resets the line stipple), quads and quad strips as
/// `decomposition` says.
pub(crate) fn for_each_triangle(
    mode: Mode,
    n: usize,
    decomposition: Decomposition,
    mut triangle: impl FnMut([usize; 3], usize, Edges, bool),
) {
    // Which edges of each triangle are edges of the original polygon (bit k: vertex k
    // to k+1), for GL_LINE / GL_POINT polygon modes; edge flags apply to independent
    // triangles, quads and polygons only.
    let flags = matches!(mode, Mode::Triangles | Mode::Quads | Mode::Polygon);
    let mut tri = |a: usize, b: usize, c: usize, provoking: usize, mask: u8, first: bool| {
        let edges = Edges {
            mask,
            flags,
            reset: first,
        };
        triangle([a, b, c], provoking, edges, first)
    };
    match mode {
        Mode::Triangles => (0..n / 3).for_each(|i| {
            tri(3 * i, 3 * i + 1, 3 * i + 2, 3 * i + 2, 0b111, true);
        }),
        Mode::TriangleStrip => (0..n.saturating_sub(2)).for_each(|i| {
            if i % 2 == 0 {
                tri(i, i + 1, i + 2, i + 2, 0b111, true)
            } else {
                tri(i + 1, i, i + 2, i + 2, 0b111, true)
            }
        }),
        Mode::TriangleFan => {
            (0..n.saturating_sub(2)).for_each(|i| tri(0, i + 1, i + 2, i + 2, 0b111, true))
        }
        // Measured on each of Mesa's paths (see `Decomposition`).
        Mode::Quads => (0..n / 4).for_each(|i| {
            let q = 4 * i;
            if decomposition.pipeline(q) {
                tri(q, q + 1, q + 3, q + 3, 0b101, true);
                tri(q + 1, q + 2, q + 3, q + 3, 0b011, false);
            } else {
                tri(q, q + 1, q + 2, q + 3, 0b011, true);
                tri(q, q + 2, q + 3, q + 3, 0b110, false);
            }
        }),
        Mode::QuadStrip => (0..n.saturating_sub(2) / 2).for_each(|i| {
            let q = 2 * i;
            if decomposition.pipeline(q) {
                tri(q + 2, q, q + 3, q + 3, 0b101, true);
                tri(q, q + 1, q + 3, q + 3, 0b011, false);
            } else {
                tri(q, q + 1, q + 3, q + 3, 0b011, true);
                tri(q + 2, q, q + 3, q + 3, 0b101, false);
            }
        }),
        Mode::Polygon => (0..n.saturating_sub(2)).for_each(|i| {
            let last = u8::from(i + 2 == n - 1) << 1;
            let first = u8::from(i == 0) << 2;
            tri(i + 1, i + 2, 0, 0, 0b001 | last | first, i == 0)
        }),
        _ => {}
    }
}

/// glPolygonMode for one face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonMode {
    Point,
    Line,
    Fill,
}

/// A triangle's polygon edges: `mask` bit k marks edge k→k+1 as an edge of the original
/// polygon (not a diagonal of its decomposition); with `flags`, the starting vertex's
/// edge flag must also be set for the edge to be drawn.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Edges {
    pub mask: u8,
    pub flags: bool,
    /// The line stipple restarts at this triangle.
    pub reset: bool,
}

/// GL_LINE / GL_POINT polygon modes: the triangle's polygon edges as segments, or its
/// polygon vertices as points, with the colours of the face it shows. Facing comes from
/// the clip-space orientation, culling applies first. Returns false when the face shown
/// is filled (the caller rasterizes it).
fn draw_unfilled(
    v: [&ClipVertex; 3],
    provoking: &ClipVertex,
    edges: Edges,
    state: &DrawState,
    mut stipple: Option<&mut stipple::Stipple>,
    texturing: Option<&Texturing>,
    fb: &mut Framebuffer,
) -> bool {
    // det[x y w] of the clip-space vertices: the window-space orientation when all w > 0.
    let [a, b, c] = v.map(|v| [v.pos[0] as f64, v.pos[1] as f64, v.pos[3] as f64]);
    let det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0]);
    if det == 0.0 || !det.is_finite() {
        return true;
    }
    let front = (det > 0.0) == state.front_face_ccw;
    let culled = match state.cull {
        Some(CullFace::Front) => front,
        Some(CullFace::Back) => !front,
        Some(CullFace::FrontAndBack) => true,
        None => false,
    };
    if culled {
        return true;
    }
    let mode = state.polygon_mode[usize::from(!front)];
    if let (Some(s), true) = (stipple.as_deref_mut(), edges.reset) {
        s.reset();
    }
    if mode == PolygonMode::Fill {
        // A filled triangle restarts the stipple too (`stipple_reset_tri`).
        if let Some(s) = stipple {
            s.reset();
        }
        return false;
    }
    let face = usize::from(state.two_sided && !front);
    let mut emit = |f: &Fragment| state.ops.process(fb, f);
    // The draw module's order: edge 2 (v2→v0) first, then 0 and 1 (`draw_pipe_unfilled.c`).
    for k in [2, 0, 1] {
        let drawn = edges.mask & (1 << k) != 0 && (!edges.flags || v[k].edge);
        if !drawn {
            continue;
        }
        if mode == PolygonMode::Line {
            let stipple = stipple.as_deref_mut();
            draw_segment(
                v[k],
                v[(k + 1) % 3],
                provoking,
                face,
                state,
                stipple,
                texturing,
                &mut emit,
            );
        } else if v[k].outcode() == 0 {
            let (p, textured) =
                state.project_point(&shaded(v[k], provoking, state.flat), face, texturing);
            let clip = &state.clip_rect;
            let size = state.point_size;
            rasterize_point_textured(&p, size, state.shading(), clip, textured, &mut emit);
        }
    }
    true
}

/// Triangles with more pixels than this are split across the worker threads by rows.
const PARALLEL_AREA: i64 = 32 * 1024;

/// Rasterizes one set-up triangle: in bands of rows on `state.threads` threads when it
/// is big enough to pay for them. Each thread owns its rows, and a pixel's result does
/// not depend on which thread computed it, so the image is the same for any count.
fn rasterize_triangle(
    setup: &TriangleSetup,
    state: &DrawState,
    shader: Option<Shader>,
    texturing: Option<&Texturing>,
    sink: &mut Sink,
) {
    let clip = &state.triangle_rect;
    let fb = match sink {
        Sink::Whole(fb) => fb,
        Sink::Bands(bands) => {
            let (min_y, max_y) = setup.y_range();
            for band in bands.iter_mut() {
                if band_covers(band, min_y, max_y) {
                    setup.rasterize(clip, shader, texturing, &state.ops, band);
                }
            }
            return;
        }
    };
    if state.threads <= 1 || setup.area_estimate(clip) < PARALLEL_AREA {
        setup.rasterize(clip, shader, texturing, &state.ops, &mut fb.target());
        return;
    }
    // Many thin bands dealt round-robin, so each thread gets rows from all over the
    // triangle (a triangle's rows vary in width: contiguous halves measured 25/75).
    let threads = state.threads;
    on_each_thread(fb.bands(threads * 8), threads, |bands| {
        for band in bands {
            setup.rasterize(clip, shader, texturing, &state.ops, band);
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
#[allow(clippy::too_many_arguments)]
fn draw_segment(
    a: &ClipVertex,
    b: &ClipVertex,
    provoking: &ClipVertex,
    face: usize,
    state: &DrawState,
    stipple: Option<&mut stipple::Stipple>,
    texturing: Option<&Texturing>,
    emit: &mut dyn FnMut(&Fragment),
) {
    let (a, b) = (
        shaded(a, provoking, state.flat),
        shaded(b, provoking, state.flat),
    );
    if let Some((a, b)) = clip_line(&a, &b) {
        let (pa, ta) = state.project_point(&a, face, texturing);
        let (pb, tb) = state.project_point(&b, face, texturing);
        let clip = &state.clip_rect;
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
        match stipple {
            // The pieces' attributes are the line's, interpolated linearly in window
            // space as the draw module's stipple stage does.
            Some(stipple) => stipple.line(&pa, &pb, clip.y1, |a, b, t0, t1| {
                let piece = textured.as_ref().map(|t| t.piece(t0, t1));
                rasterize_line_textured(a, b, width, shading, clip, piece, emit)
            }),
            None => rasterize_line_textured(&pa, &pb, width, shading, clip, textured, emit),
        }
    }
}

/// Draws one triangle of the batch: vertices `v` (indices into `batch`), the provoking
/// vertex for flat shading. Triangles wholly inside the view volume skip clipping and use
/// the batch's cached window positions.
#[allow(clippy::too_many_arguments)]
fn draw_triangle(
    batch: &Batch,
    v: [usize; 3],
    provoking: usize,
    edges: Edges,
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
    scratch: &mut Scratch,
    sink: &mut Sink,
) {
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
    if let Sink::Whole(fb) = sink {
        if state.polygon_mode != [PolygonMode::Fill; 2]
            && draw_unfilled(
                corners,
                provoking,
                edges,
                state,
                scratch.stipple.as_mut(),
                texturing,
                fb,
            )
        {
            return;
        }
    }
    let flat = state.flat.then_some(provoking);
    if inside && plain_setup(state, lighting, texturing) {
        let colored = if state.flat { [provoking; 3] } else { corners };
        return draw_plain(batch, v, colored, snapped, state, sink);
    }
    if inside {
        let window = [batch.window[a], batch.window[b], batch.window[c]];
        rasterize_fan(
            &corners, &window, &snapped, flat, provoking, state, lighting, texturing, corners, sink,
        );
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
    rasterize_fan(
        &polygon, &window, &snapped, None, provoking, state, lighting, texturing, originals, sink,
    );
}

/// Whether a filled triangle sets up nothing but positions and primary colours: no fog,
/// separate specular or stipple, and neither per-fragment `lighting` nor `texturing`.
#[inline]
fn plain_setup(
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
) -> bool {
    lighting.is_none()
        && texturing.is_none()
        && state.fog.is_none()
        && !state.separate_specular
        && state.polygon_stipple.is_none()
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
/// [`plain_setup`]:
/// the same facing, culling, colours (those of `colored`: the corners, or the provoking
/// vertex thrice for flat shading) and setup, straight from the batch (the general
/// path's polygon slices and extras cost about a fifth of the setup: callgrind, tiny
/// bench).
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
        ..Extras::default()
    };
    let mut setup =
        TriangleSetup::new_snapped([&vertices[0], &vertices[1], &vertices[2]], &p, &extras);
    let Some(setup) = setup.as_mut() else {
        return;
    };
    if let Some((factor, units)) = state.polygon_offset {
        setup.offset_depth(factor, units, state.depth_resolution);
    }
    rasterize_triangle(setup, state, None, None, sink);
}

/// Rasterizes the fan (0, i, i+1) of a convex polygon: facing and culling per triangle
/// from its snapped area, colours of the face it shows (those of `flat` for flat shading).
/// `snapped` holds the snapped fixed-point x, y of each `window` position.
///
/// Plain arrays rather than `array::map`: callgrind showed those closures left uninlined
/// here, several calls per triangle on the tiny-triangle bench.
#[allow(clippy::too_many_arguments)]
fn rasterize_fan(
    polygon: &[&ClipVertex],
    window: &[[f32; 4]],
    snapped: &[(i64, i64)],
    flat: Option<&ClipVertex>,
    provoking: &ClipVertex,
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
    originals: [&ClipVertex; 3],
    sink: &mut Sink,
) {
    let lighting = lighting.filter(|_| state.phong);
    // Nothing but positions and primary colours to set up (the common case).
    let plain = plain_setup(state, lighting, texturing);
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
                ..Extras::default()
            };
            TriangleSetup::new_snapped([&vertices[0], &vertices[1], &vertices[2]], &p, &extras)
        } else {
            let extras = fan_extras(
                polygon,
                [0, j, k],
                face,
                flat_shaded,
                corners,
                state,
                lighting,
                texturing,
                originals,
            );
            TriangleSetup::new_snapped([&vertices[0], &vertices[1], &vertices[2]], &p, &extras)
        };
        let Some(setup) = setup.as_mut() else {
            continue;
        };
        if let Some((factor, units)) = state.polygon_offset {
            setup.offset_depth(factor, units, state.depth_resolution);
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
#[allow(clippy::too_many_arguments)]
fn fan_extras(
    polygon: &[&ClipVertex],
    [_, j, k]: [usize; 3],
    face: usize,
    flat: bool,
    corners: [&ClipVertex; 3],
    state: &DrawState,
    lighting: Option<FragmentLighting>,
    texturing: Option<&Texturing>,
    originals: [&ClipVertex; 3],
) -> Extras {
    // A Phong shader adds the specular itself.
    let secondary = (state.separate_specular && lighting.is_none()).then(|| {
        [
            corners[0].secondary[face],
            corners[1].secondary[face],
            corners[2].secondary[face],
        ]
    });
    let mut extras = Extras {
        flat,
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
        tex: texturing.map(|t| {
            let fan = [0, j, k];
            let unclipped = |v: &ClipVertex| originals.iter().any(|o| o.pos == v.pos);
            TexInputs {
                coords: fan.map(|k| polygon[k].tex),
                gallium: fan.map(|k| {
                    let v = polygon[k];
                    state.viewport.gallium(v, t.fb_height(), unclipped(v))
                }),
                height: t.fb_height(),
            }
        }),
    };
    if let Some(stipple) = &state.polygon_stipple {
        extras.stipple = Some(*stipple);
    }
    extras
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Vertices at window y `ys` (x in the middle), inside the view volume.
    fn vertices_at(ys: &[f32], height: f32) -> Vec<ClipVertex> {
        ys.iter()
            .map(|y| ClipVertex::unlit([0.0, y / height * 2.0 - 1.0, 0.0, 1.0], [1.0; 4]))
            .collect()
    }

    #[test]
    fn bands_share_the_vertices_out_by_row() {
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
    fn small_batches_count_no_rows() {
        let viewport = ViewportTransform::new(0, 0, 64, 64, 0.0, 1.0);
        let vertices = vertices_at(&[3.5; 16], 64.0);
        let mut coords = WindowCoords::default();
        coords.compute(&vertices, &viewport, 2).expect("memory");
        assert!(coords.rows.is_empty());
    }
}
