//! Primitives in GL_FEEDBACK and GL_SELECT mode: processed like drawn ones up to and
//! including clipping, culling and polygon mode, then handed to a [`Sink`] in window
//! coordinates instead of the rasterizer.
//!
//! Mesa 22.3 runs these modes through its draw module with a feedback (or selection)
//! stage as the rasterizer (`state_tracker/st_draw_feedback.c`), so softgl follows that
//! pipeline: primitives decompose as in [`super::for_each_triangle`] with the draw
//! module's 1–3 quad split; a polygon is fed back as triangles (GL_POLYGON_TOKEN 3);
//! a clipped triangle is clipped in the draw module's plane order and fed back as the
//! fan (v[i−1], v[i], v[0]) of the clipped polygon; culling drops zero-area triangles
//! too, which otherwise count as back-facing; unfilled faces become their edges in the order 2→0, 0→1, 1→2
//! (points 0, 1, 2) with flat shading's colour copied from v[2], the first outline edge
//! of each primitive as GL_LINE_RESET_TOKEN (line primitives never reset: measured). Window y is computed as
//! Mesa computes it for a window-system framebuffer (y flipped by the viewport, flipped
//! back by the feedback stage), w is the clip w.

use super::clip::{clip_line, clip_polygon_in_order, ClipVertex, DRAW_MODULE_ORDER};
use super::{
    for_each_segment, for_each_triangle, CullFace, Decomposition, DrawState, Edges, Mode,
    PolygonMode,
};

/// One fed-back vertex: window x, y, z, clip w, its colour and texture unit 0's
/// coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedbackVertex {
    pub win: [f32; 4],
    pub color: [f32; 4],
    pub tex: [f32; 4],
}

/// Where feedback and selection primitives go.
pub trait Sink {
    /// The next line starts a new primitive (GL_LINE_RESET_TOKEN).
    fn reset_stipple(&mut self);
    fn point(&mut self, v: &FeedbackVertex);
    fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex);
    fn triangle(&mut self, v: [&FeedbackVertex; 3]);
}

/// Window coordinates of `v` as Mesa's draw module and feedback stage compute them, with
/// the colour of `face`. `height` is the framebuffer's.
fn window(v: &ClipVertex, state: &DrawState, height: f32, face: usize) -> FeedbackVertex {
    let vp = &state.viewport;
    let inv_w = 1.0 / v.pos[3];
    let x = v.pos[0] * inv_w * vp.scale[0] + vp.translate[0];
    let y_down = v.pos[1] * inv_w * -vp.scale[1] + (height - vp.translate[1]);
    let z = v.pos[2] * inv_w * vp.scale[2] + vp.translate[2];
    FeedbackVertex {
        win: [x, height - y_down, z, 1.0 / inv_w],
        color: v.colors[face],
        tex: v.tex[0],
    }
}

/// Feeds back the vertices of one glBegin/glEnd (clip coordinates) drawn with `mode`.
pub fn feedback(
    mode: Mode,
    vertices: &[ClipVertex],
    state: &DrawState,
    height: f32,
    sink: &mut dyn Sink,
) {
    let n = vertices.len();
    match mode {
        Mode::Points => {
            for v in vertices.iter().filter(|v| v.outcode() == 0) {
                sink.point(&window(v, state, height, 0));
            }
        }
        Mode::Lines | Mode::LineStrip | Mode::LineLoop => {
            // Mesa's draw module resets the line stipple only for polygon outlines,
            // so lines never feed back GL_LINE_RESET_TOKEN (measured).
            for_each_segment(mode, n, state.provoking_first, |a, b, _, _| {
                if let Some((a, b)) = clip_line(&vertices[a], &vertices[b]) {
                    let (a, b) = (window(&a, state, height, 0), window(&b, state, height, 0));
                    sink.line(&a, &b);
                }
            })
        }
        _ => {
            let (mut clipped, mut work) = (Vec::new(), Vec::new());
            let decomposition = Decomposition::pipeline_only(state.provoking_first);
            for_each_triangle(mode, n, decomposition, |v, _, edges, first| {
                let corners = v.map(|i| &vertices[i]);
                let codes = corners.map(ClipVertex::outcode);
                if codes[0] & codes[1] & codes[2] != 0 {
                    return;
                }
                if codes[0] | codes[1] | codes[2] == 0 {
                    triangle(corners, edges, first, state, height, sink);
                    return;
                }
                clip_polygon_in_order(
                    &corners.map(|c| *c),
                    &mut clipped,
                    &mut work,
                    &DRAW_MODULE_ORDER,
                );
                // The clipped polygon's edges: its new ones lie on the clip planes; the
                // draw module keeps edge flags of the original edges (approximated here
                // by treating every edge of the clipped polygon as a boundary edge).
                let all = Edges {
                    mask: 0b111,
                    flags: false,
                    reset: false,
                };
                for i in 2..clipped.len() {
                    let t = [&clipped[i - 1], &clipped[i], &clipped[0]];
                    triangle(t, all, i == 2, state, height, sink);
                }
            });
        }
    }
}

/// One triangle after clipping: the cull stage, two-sided colour, polygon mode.
fn triangle(
    v: [&ClipVertex; 3],
    edges: Edges,
    first: bool,
    state: &DrawState,
    height: f32,
    sink: &mut dyn Sink,
) {
    let front_win = v.map(|v| window(v, state, height, 0));
    let [a, b, c] = front_win.map(|w| w.win);
    let (ex, ey, fx, fy) = (a[0] - c[0], a[1] - c[1], b[0] - c[0], b[1] - c[1]);
    let det = ex * fy - ey * fx;
    let front = (det > 0.0) == state.front_face_ccw;
    // Zero-area triangles count as back-facing; only culling drops them (measured).
    let culled = match state.cull {
        Some(CullFace::Front) => front || det == 0.0,
        Some(CullFace::Back) => !front || det == 0.0,
        Some(CullFace::FrontAndBack) => true,
        None => false,
    };
    if culled {
        return;
    }
    let face = usize::from(state.two_sided && !front);
    let mut w = if face == 0 {
        front_win
    } else {
        v.map(|v| window(v, state, height, face))
    };
    match state.polygon_mode[usize::from(!front)] {
        PolygonMode::Fill => sink.triangle([&w[0], &w[1], &w[2]]),
        mode => {
            if state.flat {
                // The pipeline's triangles list their provoking vertex last, or first
                // under GL_FIRST_VERTEX_CONVENTION.
                let provoking = w[if state.provoking_first { 0 } else { 2 }].color;
                w.iter_mut().for_each(|v| v.color = provoking);
            }
            let drawn = |k: usize| edges.mask & (1 << k) != 0 && (!edges.flags || v[k].edge);
            if mode == PolygonMode::Line {
                if first {
                    sink.reset_stipple();
                }
                for k in [2, 0, 1] {
                    if drawn(k) {
                        sink.line(&w[k], &w[(k + 1) % 3]);
                    }
                }
            } else {
                for (k, p) in w.iter().enumerate() {
                    if drawn(k) {
                        sink.point(p);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{Context, Visual};

    #[derive(Default)]
    struct Log(Vec<String>);

    impl Sink for Log {
        fn reset_stipple(&mut self) {
            self.0.push("reset".into());
        }
        fn point(&mut self, v: &FeedbackVertex) {
            self.0.push(format!("point {:?}", &v.win[..2]));
        }
        fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex) {
            self.0
                .push(format!("line {:?} {:?}", &a.win[..2], &b.win[..2]));
        }
        fn triangle(&mut self, v: [&FeedbackVertex; 3]) {
            let xy: Vec<_> = v.iter().map(|v| (v.win[0], v.win[1])).collect();
            self.0.push(format!("tri {xy:?}"));
        }
    }

    #[test]
    fn polygons_feed_back_as_triangles_and_clip_in_the_draw_modules_order() {
        let mut c = Context::new(Visual::default());
        c.resize(100, 100);
        let state = c.draw_state();
        let v = |x: f32, y: f32| ClipVertex::unlit([x, y, 0.0, 1.0], [1.0; 4]);
        let mut log = Log::default();
        let quad = [v(-0.5, -0.5), v(0.5, -0.5), v(0.5, 0.5), v(-0.5, 0.5)];
        feedback(Mode::Polygon, &quad, &state, 100.0, &mut log);
        assert_eq!(
            log.0,
            [
                "tri [(75.0, 25.0), (75.0, 75.0), (25.0, 25.0)]",
                "tri [(75.0, 75.0), (25.0, 75.0), (25.0, 25.0)]"
            ]
        );
        // A triangle over the right edge: the polygon (a, a–b on x = 1, b–c on x = 1, c)
        // as the fan (v[i−1], v[i], v[0]).
        let mut log = Log::default();
        let tri = [v(0.0, -0.5), v(2.0, -0.5), v(0.0, 0.5)];
        feedback(Mode::Triangles, &tri, &state, 100.0, &mut log);
        assert_eq!(
            log.0,
            [
                "tri [(100.0, 25.0), (100.0, 50.0), (50.0, 25.0)]",
                "tri [(100.0, 50.0), (50.0, 75.0), (50.0, 25.0)]"
            ]
        );
    }
}
