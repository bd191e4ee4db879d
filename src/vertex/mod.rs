//! Immediate mode: glBegin opens a batch, each glVertex appends the position with the
//! current attributes, glEnd transforms and lights the whole batch (object → eye → clip
//! coordinates, normals by the inverse transpose of the modelview, front and back
//! colours) and hands it to primitive assembly.

pub mod eval;
pub mod lighting;
pub mod texgen;

use crate::enums::*;
use crate::primitive::clip::{ClipVertex, USER_PLANES};
use crate::primitive::{self, FragmentLighting, Mode};
use crate::raster::triangle::VARYINGS;
use crate::state::{bad_enum, invalid_operation, Context, GlResult};
use crate::types::GLenum;
use glam::{Mat3, Vec3, Vec4};
use lighting::{LightSetup, LitColor, Material, LANES};

/// One vertex as glVertex captured it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    pub position: [f32; 4],
    pub color: [f32; 4],
    pub normal: [f32; 3],
    pub tex_coord: [f32; 4],
    pub edge_flag: bool,
    /// Index into the batch's materials (they may change between vertices).
    pub material: u32,
}

/// The open glBegin/glEnd batch.
#[derive(Clone, Debug, Default)]
pub struct Immediate {
    mode: Option<Mode>,
    vertices: Vec<Vertex>,
    /// Front and back materials in effect, one entry per change inside the batch.
    materials: Vec<[Material; 2]>,
    clip: Vec<ClipVertex>,
}

impl Immediate {
    pub fn is_open(&self) -> bool {
        self.mode.is_some()
    }

    /// Records a material change between glBegin and glEnd; later vertices use it.
    pub fn material_changed(&mut self, materials: &[Material; 2]) {
        if self.is_open() {
            if self.vertices.last().map(|v| v.material as usize) == Some(self.materials.len() - 1) {
                self.materials.push(*materials);
            } else if let Some(last) = self.materials.last_mut() {
                *last = *materials;
            }
        }
    }
}

/// Vertices of independent primitives (points, lines, triangles, quads) drawn at once.
const BATCH_CHUNK: usize = 48 * 1024;

/// Batches with more vertices than this transform and light on several threads.
const PARALLEL_VERTICES: usize = 16 * 1024;

/// `out` = `vertices` mapped by `f`, in order: `f(vs, os)` fills every field of each
/// `os[i]` from `vs[i]` (built in place: returned by value, the 176-byte vertex cost a
/// memcpy each), for slices of the batch. Big batches are cut into one chunk per
/// thread, each a multiple of [`lighting::LANES`] vertices. Each vertex's result depends
/// on that vertex only, so the output is the same for any thread count.
fn map_in_parallel(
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
    std::thread::scope(|scope| {
        for (input, output) in vertices.chunks(chunk).zip(out.chunks_mut(chunk)) {
            let f = &f;
            scope.spawn(move || f(input, output));
        }
    });
}

/// Where the batch's clip-space vertices go: the deferred queue's next slots
/// (`to_queue`) or the batch's own buffer. Both are reused from batch to batch and grow
/// only past their longest use; T&L overwrites every field of every vertex.
fn clip_slots<'a>(
    n: usize,
    clip: &'a mut Vec<ClipVertex>,
    deferred: &'a mut primitive::deferred::Deferred,
    to_queue: bool,
) -> &'a mut [ClipVertex] {
    if to_queue {
        return deferred.slots(n);
    }
    clip.resize(n, ClipVertex::unlit([0.0; 4], [0.0; 4]));
    clip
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

impl Context {
    pub fn begin(&mut self, mode: GLenum) -> GlResult {
        if self.immediate.is_open() {
            return Err(invalid_operation("glBegin inside glBegin/glEnd"));
        }
        let Some(mode) = Mode::from_gl(mode) else {
            return bad_enum("primitive mode", mode);
        };
        self.immediate.mode = Some(mode);
        self.immediate.vertices.clear();
        self.immediate.materials.clear();
        self.immediate.materials.push(self.state.materials);
        Ok(())
    }

    pub fn end(&mut self) -> GlResult {
        let Some(mode) = self.immediate.mode.take() else {
            return Err(invalid_operation("glEnd without glBegin"));
        };
        self.draw_batch(mode);
        Ok(())
    }

    /// Transforms, lights and draws the batch's vertices, then empties it.
    fn draw_batch(&mut self, mode: Mode) {
        let texturing = self.texturing();
        let draw = self.draw_state();
        let buffers = self.draw_color_buffers();
        let lit_per_fragment = draw.phong && self.state.caps.on(GL_LIGHTING);
        let filled_polygons = !matches!(
            mode,
            Mode::Points | Mode::Lines | Mode::LineStrip | Mode::LineLoop
        ) && draw.polygon_mode == [primitive::PolygonMode::Fill; 2];
        let deferred = self.render.mode == GL_RENDER
            && filled_polygons
            && texturing.is_none()
            && !lit_per_fragment;
        if deferred {
            // Transformed and lit straight into the queue.
            if !self.deferred.accepts(&draw, buffers) {
                self.flush_deferred();
            }
            self.transform_and_light(false, true);
            let n = self.immediate.vertices.len();
            if self.deferred.queued(mode, n, &draw, buffers) {
                self.flush_deferred();
            }
            self.immediate.vertices.clear();
            return;
        }
        let setup = self.transform_and_light(texturing.is_some(), false);
        if self.render.mode != GL_RENDER {
            self.feedback_batch(mode, &draw);
            self.immediate.vertices.clear();
            return;
        }
        self.flush_deferred();
        let materials = &self.immediate.materials;
        let phong = setup.filter(|_| draw.phong).map(|setup| {
            move |face: usize, material: u32, v: &[f32; VARYINGS]| {
                let eye = Vec3::new(v[0], v[1], v[2]);
                let normal = Vec3::new(v[3], v[4], v[5]).normalize_or_zero();
                let normal = if face == 0 { normal } else { -normal };
                setup
                    .shade(eye, normal, &materials[material as usize][face])
                    .summed()
            }
        });
        let phong = phong.as_ref().map(|p| p as FragmentLighting);
        let clip = &self.immediate.clip;
        let texturing = texturing.as_ref();
        self.framebuffer.draw_into(buffers, |fb| {
            primitive::draw(mode, clip, &draw, phong, texturing, fb)
        });
        self.immediate.vertices.clear();
    }

    /// Draws the deferred triangles (see [`primitive::deferred`]). Everything that reads
    /// or writes the framebuffer other than queued draws calls this first.
    pub fn flush_deferred(&mut self) {
        let framebuffer = &mut self.framebuffer;
        self.deferred.drain(|pending| {
            framebuffer.draw_into(pending.buffers, |fb| {
                primitive::draw_many(
                    pending.draws,
                    pending.vertices,
                    &pending.state,
                    None,
                    None,
                    fb,
                )
            })
        });
    }

    /// GL_FEEDBACK / GL_SELECT: the batch's primitives go to the render mode's buffers.
    fn feedback_batch(&mut self, mode: Mode, draw: &primitive::DrawState) {
        let mut recorder = crate::state::feedback::Recorder {
            render: &mut self.render,
            tex_coord: self.state.current.tex_coord,
        };
        let height = self.framebuffer.height as f32;
        primitive::feedback::feedback(mode, &self.immediate.clip, draw, height, &mut recorder);
    }

    /// Fills the batch's clip-space vertices: positions, and colours either lit or the
    /// vertex colours clamped; into `immediate.clip`, or appended to the deferred queue
    /// (`to_queue`). Returns the lighting setup when lighting is on.
    fn transform_and_light(&mut self, textured: bool, to_queue: bool) -> Option<LightSetup> {
        let s = &self.state;
        let modelview = *s.modelview.top();
        let mvp = *s.projection.top() * modelview;
        let immediate = &mut self.immediate;
        // Enabled user clip planes (eye space); distances are plane · eye position.
        let planes: Vec<(usize, Vec4)> = (0..USER_PLANES)
            .filter(|&i| s.caps.on(GL_CLIP_PLANE0 + i as GLenum))
            .map(|i| (i, Vec4::from_array(s.clip_planes[i].map(|c| c as f32))))
            .collect();
        let user = |eye: Vec4| {
            let mut d = [1.0; USER_PLANES];
            for &(i, plane) in &planes {
                d[i] = plane.dot(eye);
            }
            d
        };
        let tex = textured.then(|| {
            let unit = &s.texture.units[s.texture.active];
            let gens = [
                GL_TEXTURE_GEN_S,
                GL_TEXTURE_GEN_T,
                GL_TEXTURE_GEN_R,
                GL_TEXTURE_GEN_Q,
            ];
            texgen::TexCoords::new(unit, gens.map(|g| s.caps.on(g)), s.texture_matrix.top())
        });
        let tex = tex.as_ref();
        let needs_eye =
            !planes.is_empty() || s.caps.on(GL_FOG) || tex.is_some_and(|t| t.needs_eye());
        let threads = self.threads;
        if !s.caps.on(GL_LIGHTING) {
            let normals = tex
                .is_some_and(|t| t.needs_normal())
                .then(|| normal_transform(&modelview));
            let (normalize, rescaling) = (s.caps.on(GL_NORMALIZE), s.caps.on(GL_RESCALE_NORMAL));
            let to_clip = |vs: &[Vertex], outs: &mut [ClipVertex]| {
                for (v, out) in vs.iter().zip(outs) {
                    let color = v.color.map(|c| c.clamp(0.0, 1.0));
                    let object = Vec4::from_array(v.position);
                    let eye = (needs_eye).then(|| modelview * object);
                    let user = eye.map_or([1.0; USER_PLANES], user);
                    let normal = normals.map_or(Vec3::ZERO, |(matrix, rescale)| {
                        eye_normal(&matrix, rescale, v.normal, normalize, rescaling)
                    });
                    *out = ClipVertex {
                        edge: v.edge_flag,
                        user,
                        fog: eye.map_or(0.0, |e| e.z.abs()),
                        tex: tex.map_or([0.0, 0.0, 0.0, 1.0], |t| {
                            t.apply(v.tex_coord, object, eye.unwrap_or(Vec4::ZERO), normal)
                        }),
                        ..ClipVertex::unlit((mvp * object).to_array(), color)
                    };
                }
            };
            let out = clip_slots(
                immediate.vertices.len(),
                &mut immediate.clip,
                &mut self.deferred,
                to_queue,
            );
            map_in_parallel(&immediate.vertices, threads, to_clip, out);
            return None;
        }
        let setup = LightSetup::new(
            &s.lights,
            |i| s.caps.on(GL_LIGHT0 + i as GLenum),
            s.light_model,
        );
        let (normal_matrix, rescale) = normal_transform(&modelview);
        let (normalize, rescaling) = (s.caps.on(GL_NORMALIZE), s.caps.on(GL_RESCALE_NORMAL));
        let two_side = s.light_model.two_side;
        let materials = &immediate.materials;
        // Positions and normals one vertex at a time; lighting LANES vertices at a time
        // when they share their material (bit for bit what one at a time gives).
        let to_clip = |vs: &[Vertex], outs: &mut [ClipVertex]| {
            for (vs, outs) in vs.chunks(LANES).zip(outs.chunks_mut(LANES)) {
                let mut eye_lanes = [[0.0; LANES]; 3];
                let mut normal_lanes = [[0.0; LANES]; 3];
                for (l, (v, out)) in vs.iter().zip(outs.iter_mut()).enumerate() {
                    let object = Vec4::from_array(v.position);
                    let eye4 = modelview * object;
                    let eye = eye4.truncate();
                    let normal =
                        eye_normal(&normal_matrix, rescale, v.normal, normalize, rescaling);
                    (eye_lanes[0][l], eye_lanes[1][l], eye_lanes[2][l]) = (eye.x, eye.y, eye.z);
                    (normal_lanes[0][l], normal_lanes[1][l], normal_lanes[2][l]) =
                        (normal.x, normal.y, normal.z);
                    // A struct literal, so a new field cannot be forgotten here; the
                    // colours are filled in once the chunk is lit.
                    *out = ClipVertex {
                        pos: (mvp * object).to_array(),
                        colors: [[0.0; 4]; 2],
                        secondary: [[0.0; 4]; 2],
                        varyings: [eye.x, eye.y, eye.z, normal.x, normal.y, normal.z],
                        material: v.material,
                        edge: v.edge_flag,
                        user: user(eye4),
                        fog: eye4.z.abs(),
                        tex: tex.map_or([0.0, 0.0, 0.0, 1.0], |t| {
                            t.apply(v.tex_coord, object, eye4, normal)
                        }),
                    };
                }
                let material = vs[0].material;
                if vs.len() == LANES && vs.iter().all(|v| v.material == material) {
                    let materials = &materials[material as usize];
                    let mut front = [LitColor::default(); LANES];
                    setup.shade_lanes(&eye_lanes, &normal_lanes, &materials[0], &mut front);
                    let mut back = front;
                    if two_side {
                        for c in &mut normal_lanes {
                            for n in c.iter_mut() {
                                *n = -*n;
                            }
                        }
                        setup.shade_lanes(&eye_lanes, &normal_lanes, &materials[1], &mut back);
                    }
                    for ((out, front), back) in outs.iter_mut().zip(&front).zip(&back) {
                        out.colors = [front.primary, back.primary];
                        out.secondary = [front.secondary, back.secondary];
                    }
                } else {
                    for (l, (v, out)) in vs.iter().zip(outs.iter_mut()).enumerate() {
                        let eye = Vec3::new(eye_lanes[0][l], eye_lanes[1][l], eye_lanes[2][l]);
                        let normal =
                            Vec3::new(normal_lanes[0][l], normal_lanes[1][l], normal_lanes[2][l]);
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
            }
        };
        let out = clip_slots(
            immediate.vertices.len(),
            &mut immediate.clip,
            &mut self.deferred,
            to_queue,
        );
        map_in_parallel(&immediate.vertices, threads, to_clip, out);
        Some(setup)
    }

    /// glVertex: appends a vertex inside glBegin/glEnd; outside, the spec leaves the
    /// result undefined and softgl ignores it.
    pub fn vertex(&mut self, position: [f32; 4]) {
        if self.immediate.is_open() {
            let c = &self.state.current;
            self.immediate.vertices.push(Vertex {
                position,
                color: c.color,
                normal: c.normal,
                tex_coord: c.tex_coord,
                edge_flag: c.edge_flag,
                material: (self.immediate.materials.len() - 1) as u32,
            });
            // Independent primitives draw in chunks, so a huge glBegin/glEnd needs no
            // huge buffers (measured: 250k triangles held 180 MB).
            let n = self.immediate.vertices.len();
            if let Some(mode) = self.immediate.mode {
                let per_primitive = match mode {
                    Mode::Points => 1,
                    Mode::Lines => 2,
                    Mode::Triangles => 3,
                    Mode::Quads => 4,
                    _ => 0,
                };
                if per_primitive > 0 && n >= BATCH_CHUNK && n.is_multiple_of(per_primitive) {
                    self.draw_batch(mode);
                }
            }
        }
    }

    pub fn color(&mut self, color: [f32; 4]) {
        self.state.current.color = color;
        if self.state.caps.on(GL_COLOR_MATERIAL) {
            self.apply_color_material();
        }
    }

    pub fn normal(&mut self, normal: [f32; 3]) {
        self.state.current.normal = normal;
    }

    pub fn tex_coord(&mut self, tex_coord: [f32; 4]) {
        self.state.current.tex_coord = tex_coord;
    }

    /// glIndex: the current colour index (kept for queries; an RGBA context draws with
    /// colours, so it has no other effect).
    pub fn index(&mut self, [index]: [f32; 1]) {
        self.state.current.index = index;
    }

    pub fn edge_flag(&mut self, flag: bool) {
        self.state.current.edge_flag = flag;
    }

    /// glRect: a GL_POLYGON of the four corners, counter-clockwise from (x1, y1).
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) -> GlResult {
        self.outside_begin_end()?;
        self.begin(GL_POLYGON)?;
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex([x, y, 0.0, 1.0]);
        }
        self.end()
    }
}
