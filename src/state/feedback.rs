//! Render modes (GL 1.5 §5.2 selection, §5.3 feedback): glRenderMode, glFeedbackBuffer,
//! glSelectBuffer, the name stack and glPassThrough, with Mesa 22.3's errors and records
//! (`main/feedback.c`).
//!
//! The core never writes through a C pointer: feedback values and selection records are
//! gathered here (at most the buffer's size; the count runs on, to report overflow) and
//! the boundary copies them into the program's buffer when glRenderMode leaves the mode,
//! the point from which the spec defines the buffer's contents. Primitives reach
//! [`Recorder`] from `primitive::feedback` after clipping, culling and polygon mode, in
//! window coordinates, instead of the rasterizer (one check per draw in `vertex`).

use super::{bad_enum, invalid_operation, invalid_value, Context, GlError, GlResult};
use crate::enums::*;
use crate::primitive::feedback::{FeedbackVertex, Sink};
use crate::types::GLenum;

/// GL_MAX_NAME_STACK_DEPTH, as in Mesa.
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// glFeedbackBuffer's state and the values of the current feedback pass.
#[derive(Clone, Debug, Default)]
pub struct Feedback {
    /// The program's buffer (an address only; the boundary writes to it).
    pub address: usize,
    pub size: usize,
    pub ty: GLenum,
    /// Values per vertex after x, y: z, w, colour, texture coordinates.
    three_d: bool,
    four_d: bool,
    color: bool,
    texture: bool,
    /// Values written (or that would have been: more than `size` is an overflow).
    count: usize,
    values: Vec<f32>,
    /// The next line token is GL_LINE_RESET_TOKEN.
    reset: bool,
}

impl Feedback {
    fn token(&mut self, v: f32) {
        if self.count < self.size {
            self.values.push(v);
        }
        self.count += 1;
    }

    /// Mesa's `_mesa_feedback_vertex`.
    fn vertex(&mut self, win: [f32; 4], color: [f32; 4], tex: [f32; 4]) {
        self.token(win[0]);
        self.token(win[1]);
        if self.three_d {
            self.token(win[2]);
        }
        if self.four_d {
            self.token(win[3]);
        }
        if self.color {
            color.into_iter().for_each(|c| self.token(c));
        }
        if self.texture {
            tex.into_iter().for_each(|t| self.token(t));
        }
    }
}

/// glSelectBuffer's state, the name stack and the records of the current pass.
#[derive(Clone, Debug)]
pub struct Select {
    pub address: usize,
    pub size: usize,
    count: usize,
    values: Vec<u32>,
    hits: i32,
    hit: bool,
    min_z: f32,
    max_z: f32,
    pub names: Vec<u32>,
}

impl Default for Select {
    fn default() -> Self {
        Select {
            address: 0,
            size: 0,
            count: 0,
            values: Vec::new(),
            hits: 0,
            hit: false,
            min_z: 1.0,
            max_z: 0.0,
            names: Vec::new(),
        }
    }
}

impl Select {
    fn record(&mut self, v: u32) {
        if self.count < self.size {
            self.values.push(v);
        }
        self.count += 1;
    }

    /// Mesa's `_mesa_update_hitflag`.
    pub fn hit(&mut self, z: f32) {
        self.hit = true;
        self.min_z = self.min_z.min(z);
        self.max_z = self.max_z.max(z);
    }

    /// Mesa's `write_hit_record`: depths times 2³²−1 in f32 (which rounds to 2³²), then
    /// converted as C converts on x86-64 (through a 64-bit integer, so 1.0 gives 0).
    fn write_hit(&mut self) {
        let scale = u32::MAX as f32;
        let depth = |z: f32| ((scale * z) as i64) as u32;
        let (zmin, zmax) = (depth(self.min_z), depth(self.max_z));
        self.record(self.names.len() as u32);
        self.record(zmin);
        self.record(zmax);
        for i in 0..self.names.len() {
            self.record(self.names[i]);
        }
        self.hits += 1;
        self.hit = false;
        self.min_z = 1.0;
        self.max_z = -1.0;
    }

    fn flush_hit(&mut self) {
        if self.hit {
            self.write_hit();
        }
    }
}

/// The render mode and its buffers.
#[derive(Clone, Debug)]
pub struct RenderMode {
    pub mode: GLenum,
    pub feedback: Feedback,
    pub select: Select,
}

impl Default for RenderMode {
    fn default() -> Self {
        RenderMode {
            mode: GL_RENDER,
            feedback: Feedback {
                ty: GL_2D,
                ..Default::default()
            },
            select: Select::default(),
        }
    }
}

/// What glRenderMode hands the boundary to copy into the program's buffer.
#[derive(Debug, PartialEq)]
pub enum Written {
    Nothing,
    Feedback { address: usize, values: Vec<f32> },
    Select { address: usize, values: Vec<u32> },
}

/// Receives the primitives of one draw in feedback or selection mode.
pub struct Recorder<'a> {
    pub render: &'a mut RenderMode,
}

impl Sink for Recorder<'_> {
    fn reset_stipple(&mut self) {
        self.render.feedback.reset = true;
    }

    fn point(&mut self, v: &FeedbackVertex) {
        match self.render.mode {
            GL_FEEDBACK => {
                let f = &mut self.render.feedback;
                f.token(GL_POINT_TOKEN as f32);
                f.vertex(v.win, v.color, v.tex);
            }
            _ => self.render.select.hit(v.win[2]),
        }
    }

    fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex) {
        match self.render.mode {
            GL_FEEDBACK => {
                let f = &mut self.render.feedback;
                let token = if std::mem::take(&mut f.reset) {
                    GL_LINE_RESET_TOKEN
                } else {
                    GL_LINE_TOKEN
                };
                f.token(token as f32);
                f.vertex(a.win, a.color, a.tex);
                f.vertex(b.win, b.color, b.tex);
            }
            _ => {
                self.render.select.hit(a.win[2]);
                self.render.select.hit(b.win[2]);
            }
        }
    }

    fn triangle(&mut self, v: [&FeedbackVertex; 3]) {
        match self.render.mode {
            GL_FEEDBACK => {
                let f = &mut self.render.feedback;
                f.token(GL_POLYGON_TOKEN as f32);
                f.token(3.0);
                for v in v {
                    f.vertex(v.win, v.color, v.tex);
                }
            }
            _ => v.iter().for_each(|v| self.render.select.hit(v.win[2])),
        }
    }
}

impl Context {
    /// The current render mode (GL_RENDER, GL_FEEDBACK or GL_SELECT).
    pub fn render_mode_now(&self) -> GLenum {
        self.render.mode
    }

    /// glRenderMode: the previous mode's hit or value count (−1 on overflow), and what to
    /// copy into the program's buffer.
    pub fn render_mode(&mut self, mode: GLenum) -> GlResult<(i32, Written)> {
        self.outside_begin_end()?;
        if !matches!(mode, GL_RENDER | GL_SELECT | GL_FEEDBACK) {
            return bad_enum("render mode", mode);
        }
        let r = &mut self.render;
        let (result, written) = match r.mode {
            GL_SELECT => {
                let s = &mut r.select;
                s.flush_hit();
                let result = if s.count > s.size { -1 } else { s.hits };
                s.count = 0;
                s.hits = 0;
                s.names.clear();
                let values = std::mem::take(&mut s.values);
                (
                    result,
                    Written::Select {
                        address: s.address,
                        values,
                    },
                )
            }
            GL_FEEDBACK => {
                let f = &mut r.feedback;
                let result = if f.count > f.size { -1 } else { f.count as i32 };
                f.count = 0;
                let values = std::mem::take(&mut f.values);
                (
                    result,
                    Written::Feedback {
                        address: f.address,
                        values,
                    },
                )
            }
            _ => (0, Written::Nothing),
        };
        let missing = match mode {
            GL_SELECT => r.select.size == 0,
            GL_FEEDBACK => r.feedback.size == 0,
            _ => false,
        };
        r.mode = mode;
        if missing {
            // Mesa enters the mode anyway and reports the missing buffer.
            self.raise(
                "glRenderMode",
                invalid_operation("no buffer for this render mode"),
            );
        }
        Ok((result, written))
    }

    /// glFeedbackBuffer (`address` 0: NULL).
    pub fn feedback_buffer(&mut self, size: i32, ty: GLenum, address: usize) -> GlResult {
        self.outside_begin_end()?;
        let f = &mut self.render.feedback;
        if self.render.mode == GL_FEEDBACK {
            return Err(invalid_operation("glFeedbackBuffer in feedback mode"));
        }
        if size < 0 {
            return Err(invalid_value(format!("size {size} is negative")));
        }
        if address == 0 && size > 0 {
            f.size = 0;
            return Err(invalid_value("buffer is NULL"));
        }
        let (three_d, four_d, color, texture) = match ty {
            GL_2D => (false, false, false, false),
            GL_3D => (true, false, false, false),
            GL_3D_COLOR => (true, false, true, false),
            GL_3D_COLOR_TEXTURE => (true, false, true, true),
            GL_4D_COLOR_TEXTURE => (true, true, true, true),
            _ => return bad_enum("feedback type", ty),
        };
        *f = Feedback {
            address,
            size: size as usize,
            ty,
            three_d,
            four_d,
            color,
            texture,
            count: 0,
            values: Vec::new(),
            reset: f.reset,
        };
        Ok(())
    }

    /// glSelectBuffer (`address` 0: NULL).
    pub fn select_buffer(&mut self, size: i32, address: usize) -> GlResult {
        self.outside_begin_end()?;
        if size < 0 {
            return Err(invalid_value(format!("size {size} is negative")));
        }
        if self.render.mode == GL_SELECT {
            return Err(invalid_operation("glSelectBuffer in selection mode"));
        }
        let s = &mut self.render.select;
        s.address = address;
        // A NULL buffer records nothing (Mesa would write through it).
        s.size = if address == 0 { 0 } else { size as usize };
        s.count = 0;
        s.values.clear();
        s.hit = false;
        s.min_z = 1.0;
        s.max_z = 0.0;
        Ok(())
    }

    /// glPassThrough.
    pub fn pass_through(&mut self, token: f32) -> GlResult {
        self.outside_begin_end()?;
        if self.render.mode == GL_FEEDBACK {
            let f = &mut self.render.feedback;
            f.token(GL_PASS_THROUGH_TOKEN as f32);
            f.token(token);
        }
        Ok(())
    }

    /// glInitNames.
    pub fn init_names(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let s = &mut self.render.select;
        if self.render.mode == GL_SELECT {
            s.flush_hit();
        }
        s.names.clear();
        s.hit = false;
        s.min_z = 1.0;
        s.max_z = 0.0;
        Ok(())
    }

    /// glLoadName, glPushName (`push`), glPopName (`name` None): no effect outside
    /// selection mode, as in Mesa.
    pub fn name_stack(&mut self, name: Option<u32>, push: bool) -> GlResult {
        self.outside_begin_end()?;
        if self.render.mode != GL_SELECT {
            return Ok(());
        }
        let s = &mut self.render.select;
        if name.is_some() && !push && s.names.is_empty() {
            return Err(invalid_operation("glLoadName with an empty name stack"));
        }
        s.flush_hit();
        match (name, push) {
            (Some(_), true) if s.names.len() >= MAX_NAME_STACK_DEPTH => {
                return Err(GlError::new(GL_STACK_OVERFLOW, "name stack is full"))
            }
            (Some(name), true) => s.names.push(name),
            (Some(name), false) => *s.names.last_mut().expect("checked") = name,
            (None, _) if s.names.is_empty() => {
                return Err(GlError::new(GL_STACK_UNDERFLOW, "name stack is empty"))
            }
            (None, _) => {
                s.names.pop();
            }
        }
        Ok(())
    }

    /// In feedback or selection mode, what glBitmap (GL_BITMAP_TOKEN), glDrawPixels
    /// (GL_DRAW_PIXEL_TOKEN) and glCopyPixels (GL_COPY_PIXEL_TOKEN) do instead of
    /// drawing: feedback mode writes the token and the raster position's vertex (when
    /// the position is valid), selection mode nothing. Returns false in GL_RENDER mode:
    /// the caller draws. Call it after the command's own argument checks; glBitmap still
    /// moves the raster position afterwards.
    pub fn pixel_rect_feedback(&mut self, token: GLenum) -> bool {
        match self.render.mode {
            GL_RENDER => false,
            GL_FEEDBACK => {
                let r = &self.state.raster;
                if r.valid {
                    let (pos, color, tex) = (r.position, r.color, r.tex_coords[0]);
                    let f = &mut self.render.feedback;
                    f.token(token as f32);
                    f.vertex(pos, color, tex);
                }
                true
            }
            _ => true,
        }
    }

    /// glBitmap in feedback or selection mode (None in GL_RENDER mode: draw it): Mesa's
    /// argument checks, the token, and the raster position moves as when drawing.
    pub fn bitmap_feedback(&mut self, width: i32, height: i32, step: [f32; 2]) -> Option<GlResult> {
        if self.render.mode == GL_RENDER {
            return None;
        }
        Some(self.outside_begin_end().and_then(|()| {
            if width < 0 || height < 0 {
                return Err(invalid_value(format!("negative size {width}x{height}")));
            }
            self.pixel_rect_feedback(GL_BITMAP_TOKEN);
            self.advance_raster(step[0], step[1]);
            Ok(())
        }))
    }

    /// glDrawPixels in feedback or selection mode (None in GL_RENDER mode: draw it).
    pub fn draw_pixels_feedback(
        &mut self,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
    ) -> Option<GlResult> {
        if self.render.mode == GL_RENDER {
            return None;
        }
        Some(self.outside_begin_end().and_then(|()| {
            if width < 0 || height < 0 {
                return Err(invalid_value(format!("negative size {width}x{height}")));
            }
            crate::pixels::unpack::parse(format, ty).map_err(super::readback::pack_error)?;
            self.pixel_rect_feedback(GL_DRAW_PIXEL_TOKEN);
            Ok(())
        }))
    }

    /// For glCopyPixels: [`Context::pixel_rect_feedback`] with GL_COPY_PIXEL_TOKEN.
    pub fn copy_pixel_token(&mut self) -> bool {
        self.pixel_rect_feedback(GL_COPY_PIXEL_TOKEN)
    }

    /// glRasterPos / glWindowPos in selection mode: a valid position is a hit at its z.
    pub fn raster_pos_hit(&mut self) {
        if self.render.mode == GL_SELECT && self.state.raster.valid {
            let z = self.state.raster.position[2];
            self.render.select.hit(z);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    #[test]
    fn selection_records_hits_with_mesas_depths() {
        let mut c = Context::new(Visual::default());
        c.select_buffer(8, 0x1000).unwrap();
        assert_eq!(c.render_mode(GL_SELECT).unwrap().0, 0);
        c.init_names().unwrap();
        c.name_stack(Some(7), true).unwrap();
        c.render.select.hit(0.5);
        c.render.select.hit(0.25);
        c.name_stack(Some(9), false).unwrap();
        c.render.select.hit(1.0);
        let (hits, written) = c.render_mode(GL_RENDER).unwrap();
        assert_eq!(hits, 2, "two records of four values fill eight");
        let Written::Select { address, values } = written else {
            panic!("selection values")
        };
        assert_eq!(address, 0x1000);
        assert_eq!(values, [1, 1 << 30, 1 << 31, 7, 1, 0, 0, 9]);
    }

    #[test]
    fn name_and_buffer_errors() {
        let mut c = Context::new(Visual::default());
        assert_eq!(
            c.name_stack(None, false),
            Ok(()),
            "no effect outside GL_SELECT"
        );
        assert_eq!(
            c.feedback_buffer(-1, GL_2D, 1).unwrap_err().code,
            GL_INVALID_VALUE
        );
        assert_eq!(
            c.feedback_buffer(4, GL_RGB, 1).unwrap_err().code,
            GL_INVALID_ENUM
        );
        c.render_mode(GL_FEEDBACK).unwrap();
        assert_eq!(c.take_error(), GL_INVALID_OPERATION, "no feedback buffer");
        assert_eq!(c.render_mode_now(), GL_FEEDBACK);
        assert_eq!(
            c.feedback_buffer(4, GL_2D, 1).unwrap_err().code,
            GL_INVALID_OPERATION
        );
        c.pass_through(5.0).unwrap();
        assert_eq!(c.render_mode(GL_RENDER).unwrap().0, -1);
        c.select_buffer(4, 1).unwrap();
        c.render_mode(GL_SELECT).unwrap();
        assert_eq!(
            c.name_stack(None, false).unwrap_err().code,
            GL_STACK_UNDERFLOW
        );
        assert_eq!(
            c.name_stack(Some(1), false).unwrap_err().code,
            GL_INVALID_OPERATION
        );
        for i in 0..64 {
            c.name_stack(Some(i), true).unwrap();
        }
        assert_eq!(
            c.name_stack(Some(1), true).unwrap_err().code,
            GL_STACK_OVERFLOW
        );
    }
}
