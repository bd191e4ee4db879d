//! Unfilled polygons (glPolygonMode GL_LINE / GL_POINT): the edges and vertices of
//! each triangle of a polygon, drawn as lines and points with the edge flags.

use super::clip::ClipVertex;
use super::draw_segment;
use super::shaded;
use super::stipple;
use super::CullFace;
use super::DrawInputs;
use super::Edges;
use super::PolygonMode;
use crate::fragment::Fragments;
use crate::framebuffer::Target;

/// GL_LINE / GL_POINT polygon modes: the triangle's polygon edges as segments, or its
/// polygon vertices as points, with the colours of the face it shows. Facing comes from
/// the clip-space orientation, culling applies first. Returns false when the face shown
/// is filled (the caller rasterizes it).
pub(super) fn draw_unfilled(
    v: [&ClipVertex; 3],
    provoking: &ClipVertex,
    edges: Edges,
    inputs: DrawInputs,
    mut stipple: Option<&mut stipple::Stipple>,
    target: &mut Target,
) -> bool {
    let DrawInputs {
        state, texturing, ..
    } = inputs;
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
    let mut fragments = Fragments::new(&state.ops, target);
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
                inputs,
                stipple,
                &mut fragments,
            );
        } else if v[k].outcode() == 0 {
            let (p, textured) =
                state.project_point(&shaded(v[k], provoking, state.flat), face, texturing, true);
            state.rasterize_point(v[k], &p, textured, &mut fragments);
        }
    }
    true
}
