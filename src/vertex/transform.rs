//! Transform and lighting of a batch: object → eye → clip coordinates, user clip
//! distances, fog and texture coordinates, normals by the inverse transpose of the
//! modelview, front and back colours. [`Transform`] holds what a batch's T&L reads from
//! the GL state, captured when the batch is drawn, so it can run later and on any
//! thread: at once for a batch drawn at once, or at the flush of the deferred queue
//! ([`Queued`]) for the batches waiting there.

use super::lighting::{
    normalize_lanes, Lanes, LightSetup, Material, MaterialLanes, PerLane, LANES,
};
use super::texgen::TexCoords;
use super::{eye_normal, normal_transform, Extras, Tables, Vertex};
use crate::primitive::clip::LitColor;
use crate::primitive::clip::{ClipVertex, USER_PLANES};
use crate::primitive::{ViewportTransform, WindowPart};
use crate::raster::triangle::VARYINGS;
use crate::texture::UNITS as TEX_UNITS;
use glam::{Mat3, Mat4, Vec3, Vec4};
use std::sync::Arc;

/// What the GL state says of a batch's T&L.
#[derive(Clone, Debug)]
pub struct TransformInputs {
    pub modelview: Mat4,
    pub projection: Mat4,
    /// Enabled user clip planes (eye space).
    pub planes: Vec<(usize, Vec4)>,
    /// The texture units whose coordinates are generated and transformed, each with
    /// its transform; the others' are left at (0, 0, 0, 1).
    pub tex: Vec<(usize, TexCoords)>,
    /// The fog coordinate, the eye distance |z_eye|, is needed: GL_FOG is on, or point
    /// sizes are attenuated by that distance.
    pub fog: bool,
    /// GL_FOG_COORD_SRC is GL_FOG_COORD: the fog coordinate is the vertex's own.
    pub fog_coord: bool,
    /// The vertices' secondary colours are summed in (GL_COLOR_SUM, lighting off).
    pub color_sum: bool,
    pub normalize: bool,
    pub rescaling: bool,
    /// The lighting setup and two-sidedness, when GL_LIGHTING is on.
    pub lighting: Option<(LightSetup, bool)>,
}

/// What T&L of one batch needs besides its vertices and materials.
#[derive(Clone, Debug)]
pub struct Transform {
    modelview: Mat4,
    mvp: Mat4,
    /// Enabled user clip planes (eye space); distances are plane · eye position.
    planes: Vec<(usize, Vec4)>,
    tex: Vec<(usize, TexCoords)>,
    /// The eye position is needed (clip planes, fog, texgen) though lighting is off.
    needs_eye: bool,
    /// The fog coordinate: none (fog off), |z_eye| or |the vertex's glFogCoord|.
    fog: FogSource,
    /// See [`TransformInputs::color_sum`].
    color_sum: bool,
    /// The normal matrix and GL_RESCALE_NORMAL's factor; unlit, only when texgen needs
    /// normals.
    normals: Option<(Mat3, f32)>,
    normalize: bool,
    rescaling: bool,
    /// The lighting setup and two-sidedness, when GL_LIGHTING is on.
    lighting: Option<(LightSetup, bool)>,
}

/// Where a vertex's fog coordinate comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FogSource {
    Off,
    EyeDistance,
    Given,
}

impl Transform {
    /// From what the GL state says of the batch (see `state::transform`).
    pub fn new(inputs: TransformInputs) -> Self {
        let TransformInputs {
            modelview,
            projection,
            planes,
            tex,
            fog,
            fog_coord,
            color_sum,
            normalize,
            rescaling,
            lighting,
        } = inputs;
        let fog = match (fog, fog_coord) {
            (false, _) => FogSource::Off,
            (true, false) => FogSource::EyeDistance,
            (true, true) => FogSource::Given,
        };
        let needs_eye = !planes.is_empty()
            || fog == FogSource::EyeDistance
            || tex.iter().any(|(_, t)| t.needs_eye());
        let normals = (lighting.is_some() || tex.iter().any(|(_, t)| t.needs_normal()))
            .then(|| normal_transform(&modelview));
        Transform {
            modelview,
            mvp: projection * modelview,
            planes,
            tex,
            needs_eye,
            fog,
            color_sum: color_sum && lighting.is_none(),
            normals,
            normalize,
            rescaling,
            lighting,
        }
    }

    /// The lighting setup, when lighting is on.
    pub fn light_setup(&self) -> Option<&LightSetup> {
        self.lighting.as_ref().map(|(setup, _)| setup)
    }

    /// Signed distances of an eye position to the user clip planes (1 for disabled).
    #[inline]
    fn user(&self, eye: Vec4) -> [f32; USER_PLANES] {
        let mut d = [1.0; USER_PLANES];
        for &(i, plane) in &self.planes {
            d[i] = plane.dot(eye);
        }
        d
    }

    /// The texture coordinates of each unit for vertex `v` at object position `object`,
    /// eye position `eye` and eye normal `normal`, into `out`. Only the texturing
    /// units' are written: the others' are never read.
    #[inline]
    fn tex_coords(
        &self,
        out: &mut [[f32; 4]; TEX_UNITS],
        v: &Vertex,
        extras: &[Extras],
        object: Vec4,
        eye: Vec4,
        normal: Vec3,
    ) {
        for &(unit, ref coords) in &self.tex {
            let given = match unit {
                0 => v.tex_coord,
                _ => extras[v.extras as usize].tex[unit - 1],
            };
            out[unit] = coords.apply(given, object, eye, normal);
        }
    }

    /// The fog coordinate of vertex `v` at eye position `eye` (when computed).
    #[inline]
    fn fog_coord(&self, v: &Vertex, extras: &[Extras], eye: Option<Vec4>) -> f32 {
        match self.fog {
            FogSource::Off => 0.0,
            FogSource::EyeDistance => eye.map_or(0.0, |e| e.z.abs()),
            // Mesa's fixed-function vertex program takes |c| (measured: -2 fogs as 2,
            // and -3, -3, 3 at a triangle's corners fog it all as 3).
            FogSource::Given => extras[v.extras as usize].fog_coord.abs(),
        }
    }

    /// Fills every field of each `outs[i]` from `vs[i]`; `tables` are the batch's
    /// (indexed by the vertices' `material` and `extras`).
    pub fn apply(&self, tables: Tables, vs: &[Vertex], outs: &mut [ClipVertex]) {
        let Some((setup, two_side)) = &self.lighting else {
            return self.apply_unlit(tables.extras, vs, outs);
        };
        let materials = tables.materials;
        // Positions and normals LANES vertices at a time (`transform_lanes`), then the
        // fields one vertex at a time; lighting LANES vertices at a time when they
        // share their material (bit for bit what one at a time gives).
        for (vs, outs) in vs.chunks(LANES).zip(outs.chunks_mut(LANES)) {
            let Transformed { eye, clip, normal } = self.transform_lanes(&Objects::gather(vs));
            for (l, (v, out)) in vs.iter().zip(outs.iter_mut()).enumerate() {
                let object = Vec4::from_array(v.position);
                let eye4 = Vec4::new(eye[0][l], eye[1][l], eye[2][l], eye[3][l]);
                let n = Vec3::new(normal[0][l], normal[1][l], normal[2][l]);
                // Every field named, so a new one cannot be forgotten here; the
                // colours are filled in once the chunk is lit.
                let ClipVertex {
                    pos,
                    colors,
                    secondary,
                    varyings,
                    material,
                    edge,
                    user,
                    fog,
                    tex,
                } = out;
                *pos = [clip[0][l], clip[1][l], clip[2][l], clip[3][l]];
                *colors = [[0.0; 4]; 2];
                *secondary = [[0.0; 4]; 2];
                *varyings = [eye4.x, eye4.y, eye4.z, n.x, n.y, n.z];
                *material = v.material;
                *edge = v.edge_flag;
                *user = self.user(eye4);
                *fog = self.fog_coord(v, tables.extras, Some(eye4));
                self.tex_coords(tex, v, tables.extras, object, eye4, n);
            }
            let (eye_lanes, normal_lanes) = ([eye[0], eye[1], eye[2]], normal);
            let lanes = (&eye_lanes, normal_lanes);
            // The lanes' materials (a short chunk's last lanes take its last vertex's):
            // one for all, or each lane's own colours (GL_COLOR_MATERIAL); the back's
            // only under two-sided lighting.
            let material = vs[0].material;
            let gathered = |face: usize| {
                let last = vs.last().map_or(material, |v| v.material);
                MaterialLanes::gather(std::array::from_fn(|l| {
                    &materials[vs.get(l).map_or(last, |v| v.material) as usize][face]
                }))
            };
            if vs.iter().all(|v| v.material == material) {
                let [front, back] = &materials[material as usize];
                let front = MaterialLanes::of(front);
                let back = if *two_side {
                    MaterialLanes::of(back)
                } else {
                    front
                };
                light_lanes(setup, lanes, [&front, &back], *two_side, outs);
            } else if let Some(front) = gathered(0) {
                match (*two_side).then(|| gathered(1)) {
                    Some(Some(back)) => light_lanes(setup, lanes, [&front, &back], true, outs),
                    None => light_lanes(setup, lanes, [&front, &front], false, outs),
                    Some(None) => light_one_at_a_time(setup, lanes, vs, materials, true, outs),
                }
            } else {
                light_one_at_a_time(setup, lanes, vs, materials, *two_side, outs);
            }
        }
    }

    /// The eye and clip positions and eye normals of a chunk's vertices, LANES at a
    /// time: per lane exactly glam's operations in glam's order (`Mat4 * Vec4`,
    /// `Mat3 * Vec3`, `normalize_or_zero`), as [`eye_normal`] and the matrices give
    /// them one vertex at a time, side by side on vector registers (the AVX2 copy when
    /// the CPU has it, see `simd`). Every vertex's normal is transformed: the lanes
    /// cost less than testing for a repeated normal (tiny bench).
    #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
    fn transform_lanes(&self, objects: &Objects) -> Transformed {
        #[cfg(target_arch = "x86_64")]
        if crate::simd::avx2() {
            // SAFETY: simd::avx2() found AVX2 on this CPU, all the copy enables.
            return unsafe { self.transform_lanes_avx2(objects) };
        }
        self.transform_lanes_here(objects)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn transform_lanes_avx2(&self, objects: &Objects) -> Transformed {
        self.transform_lanes_here(objects)
    }

    #[inline(always)]
    fn transform_lanes_here(&self, objects: &Objects) -> Transformed {
        let (matrix, rescale) = self.normals.unwrap_or((Mat3::IDENTITY, 1.0));
        let m = matrix.to_cols_array_2d();
        let n = &objects.normal;
        let mut normal = [[0.0; LANES]; 3];
        for (k, out) in normal.iter_mut().enumerate() {
            for l in 0..LANES {
                out[l] = (m[0][k] * n[0][l] + m[1][k] * n[1][l]) + m[2][k] * n[2][l];
            }
        }
        if self.normalize {
            normal = normalize_lanes(&normal);
        } else if self.rescaling {
            for c in &mut normal {
                for x in c.iter_mut() {
                    *x *= rescale;
                }
            }
        }
        Transformed {
            eye: mat4_lanes(&self.modelview, &objects.position),
            clip: mat4_lanes(&self.mvp, &objects.position),
            normal,
        }
    }

    /// [`Self::apply`] without lighting: the vertex colours, clamped.
    fn apply_unlit(&self, extras: &[Extras], vs: &[Vertex], outs: &mut [ClipVertex]) {
        let (modelview, mvp) = (self.modelview, self.mvp);
        let (normalize, rescaling) = (self.normalize, self.rescaling);
        for (v, out) in vs.iter().zip(outs) {
            let color = v.color.map(|c| c.clamp(0.0, 1.0));
            let object = Vec4::from_array(v.position);
            let eye = self.needs_eye.then(|| modelview * object);
            let user = eye.map_or([1.0; USER_PLANES], |e| self.user(e));
            let normal = self.normals.map_or(Vec3::ZERO, |(matrix, rescale)| {
                eye_normal(&matrix, rescale, v.normal, normalize, rescaling)
            });
            let ClipVertex {
                pos,
                colors,
                secondary,
                varyings,
                material,
                edge,
                user: out_user,
                fog,
                tex,
            } = out;
            *pos = (mvp * object).to_array();
            *colors = [color; 2];
            *secondary = if self.color_sum {
                let given = extras[v.extras as usize].secondary_color;
                [given.map(|c| c.clamp(0.0, 1.0)); 2]
            } else {
                [[0.0; 4]; 2]
            };
            *varyings = [0.0; VARYINGS];
            *material = 0;
            *edge = v.edge_flag;
            *out_user = user;
            *fog = self.fog_coord(v, extras, eye);
            self.tex_coords(tex, v, extras, object, eye.unwrap_or(Vec4::ZERO), normal);
        }
    }
}

/// A chunk's eye positions and eye normals as lanes.
type EyeLanes<'a> = (&'a [Lanes; 3], [Lanes; 3]);

/// Lights a chunk's vertices (eye positions and normals `lanes`, materials by face
/// `[front, back]`, the back lit only when `two_side`) into `outs`' colours, LANES at a
/// time.
#[inline(always)]
fn light_lanes<C: PerLane>(
    setup: &LightSetup,
    (eye, mut normal): EyeLanes,
    [front_material, back_material]: [&MaterialLanes<C>; 2],
    two_side: bool,
    outs: &mut [ClipVertex],
) {
    let mut front = [LitColor::default(); LANES];
    setup.shade_lanes(eye, &normal, front_material, &mut front);
    if two_side {
        let mut back = [LitColor::default(); LANES];
        for c in &mut normal {
            for n in c.iter_mut() {
                *n = -*n;
            }
        }
        setup.shade_lanes(eye, &normal, back_material, &mut back);
        for ((out, front), back) in outs.iter_mut().zip(&front).zip(&back) {
            out.colors = [front.primary, back.primary];
            out.secondary = [front.secondary, back.secondary];
        }
    } else {
        for (out, front) in outs.iter_mut().zip(&front) {
            out.colors = [front.primary; 2];
            out.secondary = [front.secondary; 2];
        }
    }
}

/// [`light_lanes`] one vertex at a time, each with its own `materials` entry (their
/// shininesses differ).
fn light_one_at_a_time(
    setup: &LightSetup,
    (eye_lanes, normal_lanes): EyeLanes,
    vs: &[Vertex],
    materials: &[[Material; 2]],
    two_side: bool,
    outs: &mut [ClipVertex],
) {
    for (l, (v, out)) in vs.iter().zip(outs.iter_mut()).enumerate() {
        let eye = Vec3::new(eye_lanes[0][l], eye_lanes[1][l], eye_lanes[2][l]);
        let normal = Vec3::new(normal_lanes[0][l], normal_lanes[1][l], normal_lanes[2][l]);
        let materials = &materials[v.material as usize];
        let front = setup.shade(eye, normal, &materials[0]);
        let back = if two_side {
            setup.shade(eye, -normal, &materials[1])
        } else {
            front
        };
        out.colors = [front.primary, back.primary];
        out.secondary = [front.secondary, back.secondary];
    }
}

/// A chunk of at most LANES vertices' object positions and normals as structure of
/// arrays (`position[0]` the x of each vertex...); a short chunk (the end of a batch: a
/// strip of a few vertices) fills its unused lanes with its last vertex, whose results
/// are dropped.
struct Objects {
    position: [Lanes; 4],
    normal: [Lanes; 3],
}

impl Objects {
    /// The lanes of `vs` (1 to LANES vertices).
    #[inline(always)]
    fn gather(vs: &[Vertex]) -> Self {
        let mut objects = Objects {
            position: [[0.0; LANES]; 4],
            normal: [[0.0; LANES]; 3],
        };
        let Some(last) = vs.last() else {
            return objects;
        };
        for l in 0..LANES {
            let v = vs.get(l).unwrap_or(last);
            for c in 0..4 {
                objects.position[c][l] = v.position[c];
            }
            for c in 0..3 {
                objects.normal[c][l] = v.normal[c];
            }
        }
        objects
    }
}

/// What [`Transform::transform_lanes`] gives for [`Objects`]: eye and clip positions,
/// eye normals, lane by lane.
struct Transformed {
    eye: [Lanes; 4],
    clip: [Lanes; 4],
    normal: [Lanes; 3],
}

/// `matrix * p` per lane, in glam's order: ((c0·x + c1·y) + c2·z) + c3·w.
#[inline(always)]
fn mat4_lanes(matrix: &Mat4, p: &[Lanes; 4]) -> [Lanes; 4] {
    let m = matrix.to_cols_array_2d();
    let mut out = [[0.0; LANES]; 4];
    for (k, out) in out.iter_mut().enumerate() {
        for l in 0..LANES {
            out[l] =
                ((m[0][k] * p[0][l] + m[1][k] * p[1][l]) + m[2][k] * p[2][l]) + m[3][k] * p[3][l];
        }
    }
    out
}

/// The batches of the deferred queue before T&L: their vertices as glVertex captured
/// them, each batch's transform and materials. They are transformed segment by segment
/// on all the threads when the queue is drawn, or drawn ahead (see `super::flight`).
#[derive(Clone, Debug, Default)]
pub struct Queued {
    /// The vertices of the batches glVertex filled, in order.
    vertices: Vec<Vertex>,
    materials: Vec<[Material; 2]>,
    extras: Vec<Extras>,
    batches: Vec<QueuedBatch>,
    /// How many vertices the batches hold together.
    len: usize,
}

/// One queued batch.
#[derive(Clone, Debug)]
struct QueuedBatch {
    transform: Arc<Transform>,
    /// Its first vertex's index in the queue (counting every batch's vertices).
    start: usize,
    /// Its first material in `Queued::materials`, its first set in `Queued::extras`.
    material: usize,
    extras: usize,
    vertices: Source,
}

/// Where a queued batch's vertices are.
#[derive(Clone, Debug)]
enum Source {
    /// In `Queued::vertices`, from this index.
    Own(usize),
    /// A display list's (built when the list was compiled): not copied.
    Shared(Arc<[Vertex]>),
}

/// Vertices transformed before their window coordinates are computed (≈ 80 KB of clip
/// vertices, a multiple of the lighting's lanes).
const CACHE_SLICE: usize = 512;

impl Queued {
    /// Queues one batch, taking its vertices (`vertices` is left empty: into an empty
    /// queue the two buffers are swapped, not copied).
    pub fn push(&mut self, transform: Arc<Transform>, vertices: &mut Vec<Vertex>, tables: Tables) {
        let n = vertices.len();
        let own = Source::Own(self.vertices.len());
        self.queue(transform, own, n, tables);
        if self.vertices.is_empty() {
            std::mem::swap(&mut self.vertices, vertices);
        } else {
            self.vertices.append(vertices);
        }
    }

    /// Whether the last queued batch has `transform` (the same one: no matrix, light
    /// or material change came between them).
    pub fn ends_with(&self, transform: &Arc<Transform>) -> bool {
        self.batches
            .last()
            .is_some_and(|b| Arc::ptr_eq(&b.transform, transform))
    }

    /// Queues one batch of a display list's `vertices`, which stay where they are.
    pub fn push_shared(
        &mut self,
        transform: Arc<Transform>,
        vertices: &Arc<[Vertex]>,
        tables: Tables,
    ) {
        let shared = Source::Shared(vertices.clone());
        self.queue(transform, shared, vertices.len(), tables);
    }

    fn queue(&mut self, transform: Arc<Transform>, vertices: Source, n: usize, tables: Tables) {
        self.batches.push(QueuedBatch {
            transform,
            start: self.len,
            material: self.materials.len(),
            extras: self.extras.len(),
            vertices,
        });
        self.len += n;
        self.materials.extend_from_slice(tables.materials);
        self.extras.extend_from_slice(tables.extras);
    }

    /// Transforms and lights the queued vertices `start..start + out.len()` into `out`
    /// and computes their window coordinates under `viewport` into `window` (as long),
    /// testing user clip distances only when `user_planes`. Each vertex's result depends
    /// on its batch and itself only, so any cut of the queue gives the same values.
    pub fn transform_segment(
        &self,
        start: usize,
        out: &mut [ClipVertex],
        mut window: WindowPart,
        viewport: &ViewportTransform,
        user_planes: bool,
    ) {
        // In slices small enough that the window pass finds the clip vertices T&L just
        // wrote still in the cache (a whole part did not stay there: perf, tiny bench).
        for (k, out) in out.chunks_mut(CACHE_SLICE).enumerate() {
            let from = k * CACHE_SLICE;
            self.transform_range(start + from, out);
            window
                .slice(from, out.len())
                .fill(out, viewport, user_planes);
        }
    }

    /// Whether a queued batch clips against user planes.
    pub fn has_user_planes(&self) -> bool {
        self.batches.iter().any(|b| !b.transform.planes.is_empty())
    }

    /// Empties the queue (keeping its buffers).
    pub fn clear(&mut self) {
        self.vertices.clear();
        self.materials.clear();
        self.extras.clear();
        self.batches.clear();
        self.len = 0;
    }

    /// T&L of the queued vertices `start..start + out.len()`, batch by batch.
    fn transform_range(&self, start: usize, out: &mut [ClipVertex]) {
        let end = start + out.len();
        // The batch holding `start`: the last one starting at or before it.
        let first = self
            .batches
            .partition_point(|b| b.start <= start)
            .saturating_sub(1);
        for (k, batch) in self.batches.iter().enumerate().skip(first) {
            if batch.start >= end {
                break;
            }
            let next = self.batches.get(k + 1);
            let to = next.map_or(self.len, |b| b.start);
            let material_end = next.map_or(self.materials.len(), |b| b.material);
            let extras_end = next.map_or(self.extras.len(), |b| b.extras);
            let (lo, hi) = (batch.start.max(start), to.min(end));
            if lo < hi {
                let range = lo - batch.start..hi - batch.start;
                let vertices = match &batch.vertices {
                    Source::Own(at) => &self.vertices[at + range.start..at + range.end],
                    Source::Shared(vertices) => &vertices[range],
                };
                let tables = Tables {
                    materials: &self.materials[batch.material..material_end],
                    extras: &self.extras[batch.extras..extras_end],
                };
                batch
                    .transform
                    .apply(tables, vertices, &mut out[lo - start..hi - start]);
            }
        }
    }
}
