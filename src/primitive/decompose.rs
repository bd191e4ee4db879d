//! How draws decompose into triangles and segments, as Mesa does (DESIGN.md, and the
//! clipped-quad rule in [`Decomposition`]): quads, quad strips, polygons and fans,
//! with their provoking vertices and edge flags.

use super::Mode;
use super::Part;

/// The vertices of a run (see [`QueuedDraw::run`]) that Mesa's draw module takes
/// through its vertex stage at once, and so decides for together whether they need its
/// pipeline: measured on Mesa 22.3, the quads of one glBegin/glEnd or of merged ones
/// split 1–3 in blocks of 4096 vertices from the run's first, whatever the vertex size.
pub(super) const RUN_CHUNK: usize = 4096;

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
    /// GL_FIRST_VERTEX_CONVENTION: the first vertex of each triangle provokes (quads
    /// and quad strips keep their last, as Mesa's llvmpipe does), and each triangle
    /// lists it first.
    pub first_vertex: bool,
}

impl Decomposition<'_> {
    /// Every primitive through the pipeline (feedback and selection take that path),
    /// with the provoking vertex convention `first_vertex`.
    pub const fn pipeline_only(first_vertex: bool) -> Decomposition<'static> {
        Decomposition {
            everywhere: true,
            run: 0,
            chunks: &[],
            first_vertex,
        }
    }

    /// Whether the primitive starting at the draw's vertex `at` goes through the
    /// pipeline.
    pub(super) fn pipeline(&self, at: usize) -> bool {
        let chunk = (self.run + at) / RUN_CHUNK - self.run / RUN_CHUNK;
        self.everywhere || self.chunks.get(chunk).copied().unwrap_or(false)
    }
}

/// For [`Decomposition::chunks`]: whether each chunk of each run of the quads and quad
/// strips of `parts` holds a vertex outside the view volume, all runs' chunks in one
/// list, and for every draw of every part in turn the index of the chunk holding its
/// first vertex (past the list for other modes). Runs continue from part to part (a
/// queue's segments cut its draws).
pub(super) fn clipped_chunks(parts: &[Part]) -> (Vec<bool>, Vec<usize>) {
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

/// The segments of `n` vertices in a line mode: (start, end, provoking vertex, whether
/// the segment starts its primitive — where Mesa resets the line stipple). The
/// provoking vertex is the end, or the start with `first_vertex`.
pub(crate) fn for_each_segment(
    mode: Mode,
    n: usize,
    first_vertex: bool,
    mut f: impl FnMut(usize, usize, usize, bool),
) {
    let mut segment = |a: usize, b: usize, reset: bool| {
        let provoking = if first_vertex { a } else { b };
        f(a, b, provoking, reset)
    };
    match mode {
        Mode::Lines => (0..n / 2).for_each(|i| segment(2 * i, 2 * i + 1, true)),
        Mode::LineStrip | Mode::LineLoop if n >= 2 => {
            (0..n - 1).for_each(|i| segment(i, i + 1, i == 0));
            if mode == Mode::LineLoop {
                segment(n - 1, 0, false);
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
    if decomposition.first_vertex {
        return first_vertex_triangles(mode, n, decomposition, tri);
    }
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

/// [`for_each_triangle`]'s triangles under GL_FIRST_VERTEX_CONVENTION, in Mesa's order
/// (its draw module's, `draw_decompose_tmp.h`, and llvmpipe's `lp_setup_vbuf.c`): each
/// triangle lists its provoking vertex first, a strip's odd triangles swap their last
/// two vertices, and quads and quad strips keep their last vertex as the provoking one.
fn first_vertex_triangles(
    mode: Mode,
    n: usize,
    decomposition: Decomposition,
    mut tri: impl FnMut(usize, usize, usize, usize, u8, bool),
) {
    match mode {
        Mode::Triangles => (0..n / 3).for_each(|i| {
            tri(3 * i, 3 * i + 1, 3 * i + 2, 3 * i, 0b111, true);
        }),
        Mode::TriangleStrip => (0..n.saturating_sub(2)).for_each(|i| {
            if i % 2 == 0 {
                tri(i, i + 1, i + 2, i, 0b111, true)
            } else {
                tri(i, i + 2, i + 1, i, 0b111, true)
            }
        }),
        Mode::TriangleFan => {
            (0..n.saturating_sub(2)).for_each(|i| tri(i + 1, i + 2, 0, i + 1, 0b111, true))
        }
        Mode::Quads => (0..n / 4).for_each(|i| {
            let q = 4 * i;
            tri(q + 3, q, q + 1, q + 3, 0b011, true);
            tri(q + 3, q + 1, q + 2, q + 3, 0b110, false);
        }),
        Mode::QuadStrip => (0..n.saturating_sub(2) / 2).for_each(|i| {
            let q = 2 * i;
            if decomposition.pipeline(q) {
                tri(q + 3, q + 2, q, q + 3, 0b011, true);
                tri(q + 3, q, q + 1, q + 3, 0b110, false);
            } else {
                tri(q, q + 1, q + 3, q + 3, 0b011, true);
                tri(q + 2, q, q + 3, q + 3, 0b101, false);
            }
        }),
        Mode::Polygon => (0..n.saturating_sub(2)).for_each(|i| {
            let first = u8::from(i == 0);
            let last = u8::from(i + 2 == n - 1) << 2;
            tri(0, i + 1, i + 2, 0, 0b010 | first | last, i == 0)
        }),
        _ => {}
    }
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
