//! The vertex stage: the vertices glVertex captures ([`Vertex`]), and their transform
//! and lighting ([`transform`], [`lighting`], [`texgen`]) into clip-space vertices for
//! the primitive stage; the evaluators' arithmetic ([`eval`]). The batches come from
//! immediate mode (`state::immediate`), drawn at once or queued by the renderer.

pub mod eval;
pub mod lighting;
pub mod texgen;
pub mod transform;

use crate::primitive::clip::ClipVertex;
use crate::texture::UNITS as TEX_UNITS;
use glam::{Mat3, Vec3};

/// One vertex as glVertex captured it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    pub position: [f32; 4],
    pub color: [f32; 4],
    pub normal: [f32; 3],
    /// Texture unit 0's coordinates.
    pub tex_coord: [f32; 4],
    pub edge_flag: bool,
    /// Index into the batch's materials (they may change between vertices).
    pub material: u32,
    /// Index into the batch's [`Extras`] (they change between vertices only in
    /// batches that set them: kept apart, they cost other batches nothing).
    pub extras: u32,
}

/// The attributes of a vertex that most programs never set, which a batch's vertices
/// index (`Vertex::extras`): a new entry only when one of them changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extras {
    /// The coordinates of texture units 1–7.
    pub tex: [[f32; 4]; TEX_UNITS - 1],
    /// glSecondaryColor's (r, g, b, a).
    pub secondary_color: [f32; 4],
    /// glFogCoord's.
    pub fog_coord: f32,
}

/// What a batch's vertices index besides themselves: its materials and its
/// [`Extras`].
#[derive(Clone, Copy, Debug)]
pub struct Tables<'a> {
    pub materials: &'a [[lighting::Material; 2]],
    pub extras: &'a [Extras],
}

/// Batches with more vertices than this transform and light on several threads.
const PARALLEL_VERTICES: usize = 16 * 1024;

/// `out` = `vertices` mapped by `f`, in order: `f(vs, os)` fills every field of each
/// `os[i]` from `vs[i]` (built in place: returned by value, each clip vertex cost a
/// memcpy), for slices of the batch. Big batches are cut into one chunk per
/// thread, each a multiple of [`lighting::LANES`] vertices. Each vertex's result depends
/// on that vertex only, so the output is the same for any thread count.
pub fn map_in_parallel(
    vertices: &[Vertex],
    threads: usize,
    f: impl Fn(&[Vertex], &mut [ClipVertex]) + Sync,
    out: &mut [ClipVertex],
) {
    if threads <= 1 || vertices.len() < PARALLEL_VERTICES {
        f(vertices, out);
        return;
    }
    let chunk = vertices
        .len()
        .div_ceil(threads)
        .next_multiple_of(lighting::LANES);
    let parts = vertices.chunks(chunk).zip(out.chunks_mut(chunk)).collect();
    crate::workers::run_parts(parts, |(input, output)| f(input, output));
}

/// The normal transform: the inverse transpose of the modelview's upper 3×3, and
/// GL_RESCALE_NORMAL's factor (from the inverse's third row, as the spec says).
fn normal_transform(modelview: &glam::Mat4) -> (Mat3, f32) {
    let inverse = Mat3::from_mat4(*modelview).inverse();
    let row = inverse.row(2);
    (inverse.transpose(), 1.0 / row.length())
}

/// A vertex normal in eye space: transformed, then normalised or rescaled as enabled.
fn eye_normal(matrix: &Mat3, rescale: f32, n: [f32; 3], normalize: bool, rescaling: bool) -> Vec3 {
    let normal = *matrix * Vec3::from_array(n);
    if normalize {
        normal.normalize_or_zero()
    } else if rescaling {
        normal * rescale
    } else {
        normal
    }
}
