//! Immediate mode (GL 1.5 §2.6): glBegin opens a batch, each glVertex appends the
//! position with the current attributes, and glEnd hands the batch on: transformed and
//! lit at once (`vertex::transform`) and drawn, or, for filled polygons lit per vertex,
//! queued by the renderer with its transform and drawn with the queue
//! (`renderer::deferred`).

use super::transform::{transform, TransformCache};
use super::{bad_enum, invalid_operation, Context, GlResult};
use crate::enums::*;
use crate::fragment::texture::Stages;
use crate::memory;
use crate::primitive::clip::ClipVertex;
use crate::primitive::{self, FragmentLighting, Mode};
use crate::raster::triangle::VARYINGS;
use crate::renderer::{Batch, QueueKey};
use crate::types::GLenum;
use crate::vertex::lighting::{LightSetup, Material};
use crate::vertex::{map_in_parallel, Extras, Tables, Vertex};
use glam::Vec3;
use std::sync::Arc;

/// The open glBegin/glEnd batch.
#[derive(Debug, Default)]
pub struct Immediate {
    mode: Option<Mode>,
    /// The vertex count at which the open batch is drawn before it ends (see
    /// [`BATCH_CHUNK`]; never for strips, fans, loops and polygons), set by glBegin.
    chunk_at: usize,
    vertices: Vec<Vertex>,
    /// Front and back materials in effect, one entry per change inside the batch.
    materials: Vec<[Material; 2]>,
    /// The [`Extras`] in effect, one entry per change inside the batch;
    /// `extras_changed`: a glMultiTexCoord of units 1–7, a glSecondaryColor or a
    /// glFogCoord since the last vertex.
    extras: Vec<Extras>,
    extras_changed: bool,
    clip: Vec<ClipVertex>,
    transforms: TransformCache,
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
pub const BATCH_CHUNK: usize = 48 * 1024;

impl Context {
    pub fn begin(&mut self, mode: GLenum) -> GlResult {
        if self.immediate.is_open() {
            return Err(invalid_operation("glBegin inside glBegin/glEnd"));
        }
        let Some(mode) = Mode::from_gl(mode) else {
            return bad_enum("primitive mode", mode);
        };
        self.check_draw_framebuffer("glBegin")?;
        self.immediate.mode = Some(mode);
        // Independent primitives draw in chunks of whole primitives.
        let per_primitive = match mode {
            Mode::Points => 1,
            Mode::Lines => 2,
            Mode::Triangles => 3,
            Mode::Quads => 4,
            _ => 0,
        };
        self.immediate.chunk_at = if per_primitive > 0 {
            BATCH_CHUNK.next_multiple_of(per_primitive)
        } else {
            usize::MAX
        };
        self.immediate.vertices.clear();
        self.immediate.materials.clear();
        self.immediate.materials.push(self.state.materials);
        self.immediate.extras.clear();
        self.immediate.extras.push(self.state.current.extras());
        self.immediate.extras_changed = false;
        Ok(())
    }

    pub fn end(&mut self) -> GlResult {
        let Some(mode) = self.immediate.mode.take() else {
            return Err(invalid_operation("glEnd without glBegin"));
        };
        self.draw_batch(mode, None)
    }

    /// glEnd of a batch whose vertices are `vertices` (a display list's, built when it
    /// was compiled: see `state::lists`), not the ones glVertex gave since glBegin
    /// (there are none).
    pub fn end_with(&mut self, vertices: &Arc<[Vertex]>) -> GlResult {
        let Some(mode) = self.immediate.mode.take() else {
            return Err(invalid_operation("glEnd without glBegin"));
        };
        self.draw_batch(mode, Some(vertices))
    }

    /// Transforms, lights and draws the batch's vertices (`shared`, when given), then
    /// empties it. GL_OUT_OF_MEMORY: the batch is not drawn.
    fn draw_batch(&mut self, mode: Mode, shared: Option<&Arc<[Vertex]>>) -> GlResult {
        let texturing = self.texturing();
        let (phong, fill, stamp) = self.with_draw_state(|draw, stamp| {
            let fill = draw.polygon_mode == [primitive::PolygonMode::Fill; 2];
            (draw.phong, fill, stamp)
        });
        let buffers = self.draw_color_buffers();
        let lit_per_fragment = phong && self.state.caps.on(GL_LIGHTING);
        let filled_polygons = !matches!(
            mode,
            Mode::Points | Mode::Lines | Mode::LineStrip | Mode::LineLoop
        ) && fill;
        let deferred = self.render.mode == GL_RENDER && filled_polygons && !lit_per_fragment;
        if deferred {
            // Queued untransformed: the queue's batches are transformed and lit
            // together, on all threads, when it is drawn.
            let textured = texturing.as_ref().map_or(0, Stages::units);
            let transform = self.immediate.transforms.get(&self.state, textured);
            let n = shared.map_or(self.immediate.vertices.len(), |v| v.len());
            // A draw of the queue's own state (a strip after the one before) joins it
            // with no draw state copied and compared.
            let joins = self.renderer.joins(stamp, buffers, &texturing, n);
            let key = (!joins).then(|| QueueKey {
                state: self.draw_state(),
                stamp: Some(stamp),
                buffers,
                texturing,
            });
            let immediate = &mut self.immediate;
            let batch = match shared {
                Some(vertices) => Batch::Shared(vertices),
                None => Batch::Own(&mut immediate.vertices),
            };
            let tables = Tables {
                materials: &immediate.materials,
                extras: &immediate.extras,
            };
            let merges = !self.array_draw;
            (self.renderer).queue(mode, key, transform, batch, tables, merges);
            return Ok(());
        }
        let draw = self.draw_state();
        if let Some(vertices) = shared {
            self.immediate.vertices.extend_from_slice(vertices);
        }
        let textured = texturing.as_ref().map_or(0, Stages::units);
        let setup = match self.transform_and_light(textured) {
            Ok(setup) => setup,
            Err(out_of_memory) => {
                self.immediate.vertices.clear();
                return Err(out_of_memory.into());
            }
        };
        if self.render.mode != GL_RENDER {
            if textured & 1 == 0 {
                // Feedback reports unit 0's coordinates whether or not it textures:
                // Mesa's fixed-function vertex program writes them in feedback mode
                // (ffvertex_prog.c make_state_key), as given when the unit does not
                // texture (its texgen and matrix apply to texturing units only).
                let given = self.immediate.vertices.iter().map(|v| v.tex_coord);
                for (clip, tex) in self.immediate.clip.iter_mut().zip(given) {
                    clip.tex[0] = tex;
                }
            }
            self.feedback_batch(mode, &draw);
            self.immediate.vertices.clear();
            return Ok(());
        }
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
        let coords = match primitive::window_coords(mode, clip, &draw) {
            Ok(coords) => coords,
            Err(out_of_memory) => {
                self.immediate.vertices.clear();
                return Err(out_of_memory.into());
            }
        };
        let inputs = primitive::DrawInputs::new(&draw, phong, texturing.as_ref());
        let drawn = (self.renderer.framebuffer()).draw_into(buffers, |fb| {
            primitive::draw(mode, clip, &coords, inputs, fb)
        });
        self.immediate.vertices.clear();
        Ok(drawn?)
    }

    /// GL_FEEDBACK / GL_SELECT: the batch's primitives go to the render mode's buffers.
    fn feedback_batch(&mut self, mode: Mode, draw: &primitive::DrawState) {
        let mut recorder = crate::state::feedback::Recorder {
            render: &mut self.render,
        };
        let height = self.renderer.layout().height as f32;
        primitive::feedback::feedback(mode, &self.immediate.clip, draw, height, &mut recorder);
    }

    /// Fills the batch's clip-space vertices (`immediate.clip`): positions, and colours
    /// either lit or the vertex colours clamped. Returns the lighting setup when
    /// lighting is on.
    fn transform_and_light(
        &mut self,
        textured: u8,
    ) -> Result<Option<LightSetup>, memory::OutOfMemory> {
        let transform = transform(&self.state, textured);
        let immediate = &mut self.immediate;
        // The buffer is reused from batch to batch: this only allocates past the longest
        // batch so far, and T&L overwrites every field of every vertex.
        let more = immediate
            .vertices
            .len()
            .saturating_sub(immediate.clip.len());
        memory::reserve(&mut immediate.clip, more)?;
        immediate.clip.resize(
            immediate.vertices.len(),
            ClipVertex::unlit([0.0; 4], [0.0; 4]),
        );
        let tables = Tables {
            materials: &immediate.materials,
            extras: &immediate.extras,
        };
        let to_clip = |vs: &[Vertex], outs: &mut [ClipVertex]| transform.apply(tables, vs, outs);
        map_in_parallel(
            &immediate.vertices,
            self.renderer.threads(),
            to_clip,
            &mut immediate.clip,
        );
        Ok(transform.light_setup().cloned())
    }

    /// glVertex: appends a vertex inside glBegin/glEnd; outside, the spec leaves the
    /// result undefined and softgl ignores it.
    pub fn vertex(&mut self, position: [f32; 4]) {
        if self.immediate.is_open() {
            if memory::reserve(&mut self.immediate.vertices, 1).is_err() {
                // The vertex is dropped; the batch so far is kept.
                return self.raise("glVertex", memory::OutOfMemory.into());
            }
            let c = &self.state.current;
            let immediate = &mut self.immediate;
            if immediate.extras_changed {
                immediate.extras_changed = false;
                if memory::reserve(&mut immediate.extras, 1).is_err() {
                    return self.raise("glVertex", memory::OutOfMemory.into());
                }
                immediate.extras.push(c.extras());
            }
            immediate.vertices.push(Vertex {
                position,
                color: c.color,
                normal: c.normal.to_array(),
                tex_coord: c.tex_coords[0],
                edge_flag: c.edge_flag,
                material: (immediate.materials.len() - 1) as u32,
                extras: (immediate.extras.len() - 1) as u32,
            });
            // Independent primitives draw in chunks, so a huge glBegin/glEnd needs no
            // huge buffers (measured: 250k triangles held 180 MB).
            if self.immediate.vertices.len() >= self.immediate.chunk_at {
                if let Some(mode) = self.immediate.mode {
                    if let Err(error) = self.draw_batch(mode, None) {
                        self.raise("glVertex", error);
                    }
                }
            }
        }
    }

    pub fn color(&mut self, color: [f32; 4]) {
        self.state.current_mut().color = color;
        if self.state.caps.on(GL_COLOR_MATERIAL) {
            self.apply_color_material();
        }
    }

    pub fn normal(&mut self, normal: [f32; 3]) {
        self.state.current_mut().normal = glam::Vec3A::from_array(normal);
    }

    /// glTexCoord (`unit` 0) and glMultiTexCoord.
    pub fn tex_coord(&mut self, unit: usize, tex_coord: [f32; 4]) {
        self.state.current_mut().tex_coords[unit] = tex_coord;
        self.immediate.extras_changed |= unit > 0;
    }

    /// glSecondaryColor (alpha stays 1).
    pub fn secondary_color(&mut self, [r, g, b]: [f32; 3]) {
        self.state.current_mut().secondary_color = [r, g, b, 1.0];
        self.immediate.extras_changed = true;
    }

    /// glFogCoord.
    pub fn fog_coord(&mut self, [c]: [f32; 1]) {
        self.state.current_mut().fog_coord = c;
        self.immediate.extras_changed = true;
    }

    /// glIndex: the current colour index (kept for queries; an RGBA context draws with
    /// colours, so it has no other effect).
    pub fn index(&mut self, [index]: [f32; 1]) {
        self.state.current_mut().index = index;
    }

    pub fn edge_flag(&mut self, flag: bool) {
        self.state.current_mut().edge_flag = flag;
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
