//! What a draw goes through and into: the state validated once per draw
//! ([`Context::draw_state`], a `primitive::DrawState`), the colour buffers of
//! glDrawBuffer, glDrawBuffers (GL_ARB_draw_buffers: fixed-function fragments write
//! their one colour to each) and glReadBuffer, and glClear.

use super::{accum, bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::fragment::{FragmentOps, SampleOps};
use crate::framebuffer::{ColorBuffer, YAxis};
use crate::primitive::clip::USER_PLANES;
use crate::primitive::{CullFace, DrawState, PolygonMode, ViewportTransform};
use crate::raster::ClipRect;
use crate::renderer::Layout;
use crate::types::{GLbitfield, GLenum};
use std::cell::RefCell;

/// GL_MAX_DRAW_BUFFERS: llvmpipe's (`PIPE_MAX_COLOR_BUFS`).
pub const MAX_DRAW_BUFFERS: usize = 8;

/// glDrawBuffers' setting: the colour buffer each fragment colour output goes to,
/// GL_NONE past those given (glDrawBuffer sets the first alone).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawBuffers(pub [GLenum; MAX_DRAW_BUFFERS]);

impl DrawBuffers {
    /// glDrawBuffer's setting: `buffer` as draw buffer 0, the others GL_NONE.
    pub fn one(buffer: GLenum) -> Self {
        let mut buffers = [GL_NONE; MAX_DRAW_BUFFERS];
        buffers[0] = buffer;
        DrawBuffers(buffers)
    }

    /// GL_DRAW_BUFFER (GL_DRAW_BUFFER0).
    pub fn first(&self) -> GLenum {
        self.0[0]
    }

    /// Whether no buffer is named: colour writes go nowhere.
    pub fn none(&self) -> bool {
        self.0.iter().all(|&b| b == GL_NONE)
    }

    /// The buffers named, in output order.
    pub fn named(&self) -> impl Iterator<Item = GLenum> + '_ {
        self.0.iter().copied().filter(|&b| b != GL_NONE)
    }

    /// The one buffer named, when exactly one is.
    pub fn only(&self) -> Option<GLenum> {
        let mut named = self.named();
        named.next().filter(|_| named.next().is_none())
    }
}

/// What is derived from the GL state and kept until it changes.
#[derive(Debug, Default)]
pub struct Derived {
    /// The draw state, with the state generation, layout and thread count it was built
    /// from.
    draw: RefCell<Option<(DrawKey, DrawState)>>,
    /// How many times the draw state was built: the cached one's number.
    builds: std::cell::Cell<u64>,
}

/// The state generation, layout, thread count, whether an occlusion query counts, and
/// the draw framebuffer object (its y axis).
type DrawKey = (u64, Layout, usize, bool, u32);

impl Context {
    /// Checks a glDrawBuffer / glReadBuffer argument against the visual's buffers.
    fn color_buffer(&self, buffer: GLenum, draw: bool) -> GlResult<GLenum> {
        self.outside_begin_end()?;
        let back = matches!(buffer, GL_BACK | GL_BACK_LEFT | GL_BACK_RIGHT);
        let stereo = matches!(buffer, GL_RIGHT | GL_FRONT_RIGHT | GL_BACK_RIGHT);
        let known =
            back || matches!(
                buffer,
                GL_FRONT | GL_FRONT_LEFT | GL_LEFT | GL_RIGHT | GL_FRONT_RIGHT
            ) || (draw && matches!(buffer, GL_FRONT_AND_BACK | GL_NONE))
                || matches!(buffer, GL_AUX0..=GL_AUX3);
        if !known {
            return bad_enum("colour buffer", buffer);
        }
        let aux = matches!(buffer, GL_AUX0..=GL_AUX3);
        let has_back = self.visual.double_buffered || self.visual.back_is_front;
        if (back && !has_back) || stereo || aux {
            return Err(invalid_operation(format!(
                "colour buffer 0x{buffer:04X} does not exist in this visual"
            )));
        }
        Ok(buffer)
    }

    pub fn draw_buffer(&mut self, buffer: GLenum) -> GlResult {
        let buffer = if self.fbos.drawing_to_object() {
            self.outside_begin_end()?;
            self.object_color_buffer(buffer)?
        } else {
            self.color_buffer(buffer, true)?
        };
        self.set_draw_buffers(DrawBuffers::one(buffer));
        Ok(())
    }

    /// glDrawBuffers: the colour buffer of each of the `n` outputs (GL 2.0 §4.2.1, with
    /// Mesa's errors and their order: a GL_BACK alone is taken, as Mesa's GL 4.5
    /// context takes it).
    pub fn draw_buffers(&mut self, n: i32, buffers: &[GLenum]) -> GlResult {
        self.outside_begin_end()?;
        if n < 0 || n as usize > MAX_DRAW_BUFFERS {
            return Err(invalid_value(format!(
                "glDrawBuffers: n = {n} is not in 0..={MAX_DRAW_BUFFERS}"
            )));
        }
        if buffers.len() < n as usize {
            return Err(invalid_value("glDrawBuffers: bufs is NULL"));
        }
        let object = self.fbos.drawing_to_object();
        let mut set = [GL_NONE; MAX_DRAW_BUFFERS];
        let mut used = Vec::new();
        for (i, &buffer) in buffers[..n as usize].iter().enumerate() {
            if buffer == GL_BACK && !object && n != 1 {
                return Err(invalid_operation(
                    "glDrawBuffers: GL_BACK with n other than 1",
                ));
            }
            let several = matches!(buffer, GL_FRONT | GL_LEFT | GL_RIGHT | GL_FRONT_AND_BACK)
                || (buffer == GL_BACK && object);
            let attachment = (GL_COLOR_ATTACHMENT0..=GL_COLOR_ATTACHMENT0 + 31).contains(&buffer);
            let single = matches!(
                buffer,
                GL_NONE | GL_BACK | GL_FRONT_LEFT | GL_FRONT_RIGHT | GL_BACK_LEFT | GL_BACK_RIGHT
            ) || matches!(buffer, GL_AUX0..=GL_AUX3)
                || attachment;
            if several || !single {
                return bad_enum("glDrawBuffers buffer", buffer);
            }
            if buffer == GL_NONE {
                continue;
            }
            // The buffer it names: an attachment point, or the window's colour buffer
            // (GL_BACK and GL_BACK_LEFT are one).
            let point = buffer.wrapping_sub(GL_COLOR_ATTACHMENT0) as usize;
            let named = match object {
                true if attachment && point >= MAX_DRAW_BUFFERS => {
                    return Err(invalid_operation(format!(
                        "glDrawBuffers: buffers[{i}] is past GL_MAX_DRAW_BUFFERS"
                    )))
                }
                true => attachment.then_some(point),
                false => self.window_draw_buffer(buffer).map(|b| b.0),
            };
            let Some(named) = named else {
                return Err(invalid_operation(format!(
                    "glDrawBuffers: colour buffer 0x{buffer:04X} does not exist in this framebuffer"
                )));
            };
            if used.contains(&named) {
                return Err(invalid_operation(format!(
                    "glDrawBuffers: colour buffer 0x{buffer:04X} named twice"
                )));
            }
            used.push(named);
            set[i] = buffer;
        }
        self.set_draw_buffers(DrawBuffers(set));
        Ok(())
    }

    /// The window's colour buffer a single glDrawBuffers name stands for (GL_BACK and
    /// GL_BACK_LEFT are the front when there is no back buffer, as Mesa's
    /// `_mesa_back_to_front_if_single_buffered`); None for a buffer the window lacks.
    fn window_draw_buffer(&self, buffer: GLenum) -> Option<ColorBuffer> {
        let double = self.visual.double_buffered;
        match buffer {
            GL_FRONT_LEFT => Some(ColorBuffer::FRONT),
            GL_BACK | GL_BACK_LEFT if double => Some(ColorBuffer::BACK),
            GL_BACK | GL_BACK_LEFT => Some(ColorBuffer::FRONT),
            _ => None,
        }
    }

    /// Makes `buffers` the draw buffers: an object's lent storage follows them.
    pub(super) fn set_draw_buffers(&mut self, buffers: DrawBuffers) {
        let old = std::mem::replace(&mut self.state.draw_buffers, buffers);
        if self.fbos.drawing_to_object() {
            self.object_draw_buffer_changed(old);
        } else {
            self.select_draw_buffer();
        }
    }

    /// The colour channels drawing writes: glColorMask's, without alpha when the draw
    /// framebuffer has none.
    pub fn written_channels(&self) -> [bool; 4] {
        let [r, g, b, a] = self.state.color_mask;
        [r, g, b, a && self.draw_has_alpha()]
    }

    /// The colour buffers the draw buffers name, in drawing order (none for GL_NONE,
    /// whose colour writes the colour mask already drops): a window's front and back,
    /// an object's attachments drawn into (`Context::drawn_attachments`).
    pub fn draw_color_buffers(&self) -> &'static [ColorBuffer] {
        if self.fbos.drawing_to_object() {
            return match self.drawn_attachments() {
                0 => &[],
                k => &ColorBuffer::FIRST[..k],
            };
        }
        let double = self.renderer.layout().double_buffered;
        let (mut front, mut back) = (false, false);
        for buffer in self.state.draw_buffers.named() {
            // Without a back buffer of its own, GL_BACK is the front (`back_is_front`).
            match buffer {
                GL_BACK | GL_BACK_LEFT if double => back = true,
                GL_LEFT | GL_FRONT_AND_BACK if double => (front, back) = (true, true),
                _ => front = true,
            }
        }
        match (front, back) {
            (false, false) => &[],
            (true, false) => &[ColorBuffer::FRONT],
            (false, true) => &[ColorBuffer::BACK],
            (true, true) => &[ColorBuffer::BACK, ColorBuffer::FRONT],
        }
    }

    /// Keeps the framebuffer's selected colour buffer that of glDrawBuffer (the first
    /// of two), so every drawing path writes the right one.
    pub fn select_draw_buffer(&mut self) {
        if let Some(&first) = self.draw_color_buffers().first() {
            self.renderer.framebuffer().select_color(first);
        }
    }

    /// The colour buffer glReadBuffer names, in the framebuffer read: an object's is
    /// its first unless it is the one lent for drawing (`Context::lent_read_color`).
    pub fn read_color_buffer(&self) -> ColorBuffer {
        if self.fbos.read != 0 {
            return self.lent_read_color().unwrap_or(ColorBuffer::FRONT);
        }
        match self.state.read_buffer {
            GL_BACK | GL_BACK_LEFT if self.visual.double_buffered => ColorBuffer::BACK,
            _ => ColorBuffer::FRONT,
        }
    }

    pub fn read_buffer(&mut self, buffer: GLenum) -> GlResult {
        if self.fbos.read != 0 {
            self.outside_begin_end()?;
            self.state.read_buffer = self.object_color_buffer(buffer)?;
            self.object_read_buffer_changed();
            return Ok(());
        }
        self.state.read_buffer = self.color_buffer(buffer, false)?;
        Ok(())
    }

    /// The state one draw needs: validated again only when the GL state, the
    /// framebuffer's layout or the thread count changed since the last draw.
    pub fn draw_state(&self) -> DrawState {
        self.with_draw_state(|state, _| *state)
    }

    /// Runs `f` on [`Self::draw_state`] (not copied) and its stamp: equal stamps, equal
    /// states (the cached state's build number, twice, and whether the draw pipelines
    /// quads).
    pub fn with_draw_state<R>(&self, f: impl FnOnce(&DrawState, u64) -> R) -> R {
        let (layout, threads) = (self.renderer.layout(), self.renderer.threads());
        let key = (
            self.state.generation(),
            layout,
            threads,
            self.queries.counting(),
            self.fbos.draw,
        );
        let mut cached = self.derived.draw.borrow_mut();
        if cached.as_ref().is_none_or(|(k, _)| *k != key) {
            *cached = Some((key, self.validate_draw_state(layout, threads)));
            self.derived.builds.set(self.derived.builds.get() + 1);
        }
        let (_, state) = cached.as_mut().expect("built above");
        // What may change from one draw to the next without a state change.
        let pipelined = self.indexed_draw || self.lists.is_replaying();
        let cached_quads = state.pipeline_quads;
        state.pipeline_quads |= pipelined;
        let stamp = self.derived.builds.get() * 2 + u64::from(pipelined);
        let result = f(state, stamp);
        state.pipeline_quads = cached_quads;
        result
    }

    /// [`Self::draw_state`] built from the GL state, for a framebuffer of layout `fb`
    /// drawn on `threads` threads.
    fn validate_draw_state(&self, fb: Layout, threads: usize) -> DrawState {
        let s = &self.state;
        let fb_rect = ClipRect {
            x0: 0,
            y0: 0,
            x1: fb.width as i32,
            y1: fb.height as i32,
        };
        let clip_rect = if s.caps.on(GL_SCISSOR_TEST) {
            fb_rect.intersect(rect_of(s.scissor))
        } else {
            fb_rect
        };
        let [vx, vy, vw, vh] = s.viewport;
        let cull = s.caps.on(GL_CULL_FACE).then_some(match s.cull_face {
            GL_FRONT => CullFace::Front,
            GL_BACK => CullFace::Back,
            _ => CullFace::FrontAndBack,
        });
        DrawState {
            viewport: ViewportTransform {
                fused: self.fbos.draw != 0,
                ..ViewportTransform::new(vx, vy, vw, vh, s.depth_range[0], s.depth_range[1])
            },
            y_axis: self.y_axis(),
            exact_color: fb.precision.is_wide(),
            clip_rect,
            triangle_rect: clip_rect.intersect(rect_of(s.viewport)),
            cull,
            front_face_ccw: s.front_face == GL_CCW,
            flat: s.shade_model == GL_FLAT,
            provoking_first: s.provoking_vertex == GL_FIRST_VERTEX_CONVENTION,
            two_sided: s.caps.on(GL_LIGHTING) && s.light_model.two_side,
            color_sum: if s.caps.on(GL_LIGHTING) {
                s.light_model.separate_specular
            } else {
                s.caps.on(GL_COLOR_SUM)
            },
            phong: s.caps.on(GL_LIGHTING) && s.shade_model == GL_PHONG_WIN,
            threads,
            polygon_mode: s.polygon_mode.map(|m| match m {
                GL_POINT => PolygonMode::Point,
                GL_LINE => PolygonMode::Line,
                _ => PolygonMode::Fill,
            }),
            polygon_offset: s
                .caps
                .on(GL_POLYGON_OFFSET_FILL)
                .then_some(s.polygon_offset),
            fog: s.caps.on(GL_FOG).then_some(s.fog),
            polygon_stipple: s.caps.on(GL_POLYGON_STIPPLE).then_some(s.polygon_stipple),
            // Flat quads are cut along 1–3 with the provoking vertex in both halves, as
            // the pipeline cuts them (measured with fog coordinates: fog_coord).
            pipeline_quads: s.polygon_mode != [GL_FILL; 2]
                || s.shade_model == GL_FLAT
                || (0..USER_PLANES as GLenum).any(|i| s.caps.on(GL_CLIP_PLANE0 + i)),
            // Mesa moves the depth by two steps per unit of glPolygonOffset (measured on
            // 22.3 with 16- and 24-bit depth: units 1 → +2, 0.5 → +1, 3 → +6).
            depth_resolution: (fb.depth_bits != crate::framebuffer::FLOAT_DEPTH).then(|| {
                2.0 / crate::framebuffer::max_depth_value(fb.depth_bits.clamp(16, 24)) as f32
            }),
            point_size: self.point_size_state(),
            point_sprite: s.caps.on(GL_POINT_SPRITE),
            coord_replace: s.point.coord_replace,
            line_width: s.line_width,
            line_stipple: s.caps.on(GL_LINE_STIPPLE).then_some(s.line_stipple),
            ops: FragmentOps {
                stencil: (s.caps.on(GL_STENCIL_TEST) && fb.stencil_bits > 0).then_some(s.stencil),
                depth_test: (s.caps.on(GL_DEPTH_TEST) && fb.depth_bits > 0).then_some(s.depth_func),
                depth_write: s.depth_mask,
                // GL_NONE draws no colour.
                color_mask: if s.draw_buffers.none() {
                    [false; 4]
                } else {
                    self.written_channels()
                },
                alpha_test: s
                    .caps
                    .on(GL_ALPHA_TEST)
                    .then_some((s.color_ops.alpha_func, s.color_ops.alpha_ref)),
                blend: s.caps.on(GL_BLEND).then(|| {
                    let blend = s.color_ops.blend;
                    if self.draw_has_alpha() {
                        blend
                    } else {
                        blend.without_dst_alpha()
                    }
                }),
                logic_op: s.caps.on(GL_COLOR_LOGIC_OP).then_some(s.color_ops.logic_op),
                count: self.queries.counting(),
                multisample: (fb.samples > 0 && s.caps.on(GL_MULTISAMPLE)).then(|| {
                    let n = fb.samples as u32;
                    let all = (1u32 << n) - 1;
                    let mask = if s.caps.on(GL_SAMPLE_COVERAGE) {
                        let (value, invert) = s.sample_coverage;
                        let bits = (1u32 << ((value * n as f32) as u32).min(n)) - 1;
                        if invert {
                            !bits & all
                        } else {
                            bits
                        }
                    } else {
                        all
                    };
                    SampleOps {
                        mask: mask as u8,
                        alpha_to_coverage: s.caps.on(GL_SAMPLE_ALPHA_TO_COVERAGE),
                        alpha_to_one: s.caps.on(GL_SAMPLE_ALPHA_TO_ONE),
                        y_down: self.fbos.draw == 0,
                    }
                }),
            },
        }
    }
}

impl Context {
    /// llvmpipe's y axis in the draw framebuffer: down in the window's, up in an
    /// object's.
    pub fn y_axis(&self) -> YAxis {
        let height = self.renderer.layout().height;
        if self.fbos.draw == 0 {
            YAxis::window(height)
        } else {
            YAxis::object(height)
        }
    }
}

/// The rectangle (x, y, w, h) as a half-open ClipRect, saturating.
fn rect_of([x, y, w, h]: [i32; 4]) -> ClipRect {
    ClipRect {
        x0: x,
        y0: y,
        x1: x.saturating_add(w),
        y1: y.saturating_add(h),
    }
}

impl Context {
    pub fn clear(&mut self, mask: GLbitfield) -> GlResult {
        self.outside_begin_end()?;
        let known =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return Err(invalid_value(format!("mask 0x{mask:X} has unknown bits")));
        }
        self.check_draw_framebuffer("glClear")?;
        let s = &self.state;
        let rect = self.draw_state().clip_rect;
        if rect.is_empty() {
            return Ok(());
        }
        let values = crate::framebuffer::ClearValues {
            color: (mask & GL_COLOR_BUFFER_BIT != 0).then(|| {
                (
                    s.clear_color.map(crate::fragment::to_unorm8),
                    self.written_channels(),
                )
            }),
            wide: s.clear_color,
            depth: (mask & GL_DEPTH_BUFFER_BIT != 0 && s.depth_mask).then_some(s.clear_depth),
            stencil: (mask & GL_STENCIL_BUFFER_BIT != 0)
                .then_some((s.clear_stencil as u8, s.stencil.write_mask)),
            accum: (mask & GL_ACCUM_BUFFER_BIT != 0).then(|| accum::clear_value(s.accum_clear)),
        };
        let r = (
            rect.x0 as usize,
            rect.y0 as usize,
            rect.x1 as usize,
            rect.y1 as usize,
        );
        let buffers = self.draw_color_buffers();
        let threads = self.renderer.threads();
        self.renderer
            .framebuffer()
            .draw_into(buffers, |fb| fb.clear(r, &values, threads))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    /// The draw state is kept while nothing it reads changed, and rebuilt after any
    /// change through the state, the framebuffer or the thread count.
    #[test]
    fn the_draw_state_follows_every_change() {
        let mut c = Context::new(Visual {
            depth_bits: 24,
            ..Visual::default()
        });
        assert!(c.resize(8, 8));
        let first = c.draw_state();
        let generation = c.state.generation();
        c.color([0.5; 4]);
        c.normal([0.0, 1.0, 0.0]);
        assert_eq!(
            c.state.generation(),
            generation,
            "vertex attributes are not changes"
        );
        assert_eq!(c.draw_state(), first);
        c.enable(GL_DEPTH_TEST, true).unwrap();
        assert!(c.draw_state().ops.depth_test.is_some());
        c.scissor(1, 1, 2, 2).unwrap();
        c.enable(GL_SCISSOR_TEST, true).unwrap();
        assert_eq!(c.draw_state().clip_rect.x1, 3);
        assert!(c.resize(4, 4));
        assert_eq!(
            c.draw_state().viewport,
            first.viewport,
            "the viewport stays"
        );
        c.enable(GL_SCISSOR_TEST, false).unwrap();
        assert_eq!(c.draw_state().clip_rect.x1, 4, "the new size");
        c.renderer.set_threads(3);
        assert_eq!(c.draw_state().threads, 3);
        c.indexed_draw = true;
        assert!(c.draw_state().pipeline_quads, "per draw, not cached");
        c.indexed_draw = false;
        assert!(!c.draw_state().pipeline_quads);
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[1.0])
            .unwrap();
        assert_eq!(c.draw_state().coord_replace, 1, "with sprites off too");
        c.enable(GL_POINT_SPRITE, true).unwrap();
        assert!(c.draw_state().point_sprite);
    }
}
