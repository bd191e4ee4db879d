//! Immediate mode: glBegin opens a batch, each glVertex appends the position with the
//! current attributes, glEnd transforms the whole batch (object → clip coordinates,
//! colour clamp) and hands it to primitive assembly.

use crate::enums::*;
use crate::primitive::clip::ClipVertex;
use crate::primitive::{self, Mode};
use crate::state::{bad_enum, invalid_operation, Context, GlResult};
use crate::types::GLenum;

/// One vertex as glVertex captured it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    pub position: [f32; 4],
    pub color: [f32; 4],
    pub normal: [f32; 3],
    pub tex_coord: [f32; 4],
    pub edge_flag: bool,
}

/// The open glBegin/glEnd batch.
#[derive(Clone, Debug, Default)]
pub struct Immediate {
    mode: Option<Mode>,
    vertices: Vec<Vertex>,
    clip: Vec<ClipVertex>,
}

impl Immediate {
    pub fn is_open(&self) -> bool {
        self.mode.is_some()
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
        Ok(())
    }

    pub fn end(&mut self) -> GlResult {
        let Some(mode) = self.immediate.mode.take() else {
            return Err(invalid_operation("glEnd without glBegin"));
        };
        let mvp = *self.state.projection.top() * *self.state.modelview.top();
        let immediate = &mut self.immediate;
        immediate.clip.clear();
        immediate
            .clip
            .extend(immediate.vertices.iter().map(|v| ClipVertex {
                pos: (mvp * glam::Vec4::from_array(v.position)).to_array(),
                color: v.color.map(|c| c.clamp(0.0, 1.0)),
            }));
        let draw = self.draw_state();
        primitive::draw(mode, &self.immediate.clip, &draw, &mut self.framebuffer);
        self.immediate.vertices.clear();
        Ok(())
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
            });
        }
    }

    pub fn color(&mut self, color: [f32; 4]) {
        self.state.current.color = color;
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
