//! Immediate mode: glBegin opens a batch, each glVertex appends the position with the
//! current attributes, glEnd transforms and lights the whole batch (object → eye → clip
//! coordinates, normals by the inverse transpose of the modelview, front and back
//! colours) and hands it to primitive assembly.

pub mod lighting;

use crate::enums::*;
use crate::primitive::clip::ClipVertex;
use crate::primitive::{self, FragmentLighting, Mode};
use crate::raster::triangle::VARYINGS;
use crate::state::{bad_enum, invalid_operation, Context, GlResult};
use crate::types::GLenum;
use glam::{Mat3, Vec3, Vec4};
use lighting::{LightSetup, Material};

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

/// The normal transform: the inverse transpose of the modelview's upper 3×3, and
/// GL_RESCALE_NORMAL's factor (from the inverse's third row, as the spec says).
fn normal_transform(modelview: &glam::Mat4) -> (Mat3, f32) {
    let inverse = Mat3::from_mat4(*modelview).inverse();
    let row = inverse.row(2);
    (inverse.transpose(), 1.0 / row.length())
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
        let setup = self.transform_and_light();
        let draw = self.draw_state();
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
        primitive::draw(
            mode,
            &self.immediate.clip,
            &draw,
            phong,
            &mut self.framebuffer,
        );
        self.immediate.vertices.clear();
        Ok(())
    }

    /// Fills the batch's clip-space vertices: positions, and colours either lit or the
    /// vertex colours clamped. Returns the lighting setup when lighting is on.
    fn transform_and_light(&mut self) -> Option<LightSetup> {
        let s = &self.state;
        let modelview = *s.modelview.top();
        let mvp = *s.projection.top() * modelview;
        let immediate = &mut self.immediate;
        immediate.clip.clear();
        if !s.caps.on(GL_LIGHTING) {
            immediate.clip.extend(immediate.vertices.iter().map(|v| {
                let color = v.color.map(|c| c.clamp(0.0, 1.0));
                ClipVertex {
                    edge: v.edge_flag,
                    ..ClipVertex::unlit((mvp * Vec4::from_array(v.position)).to_array(), color)
                }
            }));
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
        immediate.clip.extend(immediate.vertices.iter().map(|v| {
            let object = Vec4::from_array(v.position);
            let eye = (modelview * object).truncate();
            let mut normal = normal_matrix * Vec3::from_array(v.normal);
            if normalize {
                normal = normal.normalize_or_zero();
            } else if rescaling {
                normal *= rescale;
            }
            let materials = &immediate.materials[v.material as usize];
            let front = setup.shade(eye, normal, &materials[0]);
            let back = if two_side {
                setup.shade(eye, -normal, &materials[1])
            } else {
                front
            };
            ClipVertex {
                pos: (mvp * object).to_array(),
                colors: [front.primary, back.primary],
                secondary: [front.secondary, back.secondary],
                varyings: [eye.x, eye.y, eye.z, normal.x, normal.y, normal.z],
                material: v.material,
                edge: v.edge_flag,
            }
        }));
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
