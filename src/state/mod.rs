//! The Context: the GL state a program sets (as set), the framebuffer it draws into, and
//! the GL commands that change state. Each command returns a [`GlResult`]; the C boundary
//! records errors. Drawing commands live with their stage (`vertex/`), queries in `query`.

pub mod accum;
pub mod attrib;
pub mod blit;
pub mod buffers;
pub mod caps;
pub mod client;
pub mod debug;
mod draw;
pub mod error;
pub mod eval;
pub mod extensions;
pub mod fbo;
pub mod feedback;
pub mod immediate;
pub mod lighting;
pub mod lists;
pub mod matrix;
pub mod occlusion;
pub mod pixel_rect;
pub mod points;
pub mod query;
pub mod raster_pos;
mod readback;
pub mod tex_compressed;
pub mod tex_image;
pub mod texture;
pub mod transfer;
pub mod transform;

use crate::enums::*;
use crate::fragment::{CompareFunc, Stencil, StencilOp};
use crate::framebuffer::{Framebuffer, Precision};
use crate::pixels::PixelStore;
use crate::primitive::clip::USER_PLANES;
use crate::renderer::Renderer;
use crate::types::*;
use crate::vertex::lighting::{Light, LightModel, Material, MAX_LIGHTS};
use caps::Capabilities;
pub use draw::{DrawBuffers, MAX_DRAW_BUFFERS};
pub use error::{bad_enum, invalid_enum, invalid_operation, invalid_value, GlError, GlResult};
use glam::Mat4;
use immediate::Immediate;
use matrix::MatrixStack;

/// GL_MAX_VIEWPORT_DIMS, as in Mesa.
pub const MAX_VIEWPORT_SIZE: i32 = 16384;
pub const MAX_MODELVIEW_STACK_DEPTH: usize = 32;
pub const MAX_PROJECTION_STACK_DEPTH: usize = 32;
pub const MAX_TEXTURE_STACK_DEPTH: usize = 10;

/// The matrix stack glMatrixMode selects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixMode {
    Modelview,
    Projection,
    Texture,
}

/// Current vertex attributes (glColor, glNormal, glTexCoord, glEdgeFlag).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Current {
    pub color: [f32; 4],
    /// A SIMD value (padded to 16 bytes), written and read whole: glNormal's three
    /// 4-byte stores stalled glVertex's 8-byte load of them (perf, tiny bench).
    pub normal: glam::Vec3A,
    /// Each texture unit's (glTexCoord sets unit 0's, glMultiTexCoord any unit's).
    pub tex_coords: [[f32; 4]; texture::UNITS],
    pub edge_flag: bool,
    pub index: f32,
    /// glSecondaryColor's (alpha 1, which no command sets).
    pub secondary_color: [f32; 4],
    /// glFogCoord's.
    pub fog_coord: f32,
}

impl Default for Current {
    fn default() -> Self {
        Current {
            color: [1.0; 4],
            normal: glam::Vec3A::Z,
            tex_coords: [[0.0, 0.0, 0.0, 1.0]; texture::UNITS],
            edge_flag: true,
            index: 1.0,
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            fog_coord: 0.0,
        }
    }
}

impl Current {
    /// The attributes a vertex indexes in its batch's table (`vertex::Extras`).
    pub fn extras(&self) -> crate::vertex::Extras {
        crate::vertex::Extras {
            tex: std::array::from_fn(|u| self.tex_coords[u + 1]),
            secondary_color: self.secondary_color,
            fog_coord: self.fog_coord,
        }
    }
}

/// The hints of glHint, as GL_FASTEST / GL_NICEST / GL_DONT_CARE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hints {
    pub perspective_correction: GLenum,
    pub point_smooth: GLenum,
    pub line_smooth: GLenum,
    pub polygon_smooth: GLenum,
    pub fog: GLenum,
    pub generate_mipmap: GLenum,
    pub texture_compression: GLenum,
    /// GL_PHONG_HINT_WIN (GL_WIN_phong_shading).
    pub phong: GLenum,
}

impl Default for Hints {
    fn default() -> Self {
        Hints {
            perspective_correction: GL_DONT_CARE,
            point_smooth: GL_DONT_CARE,
            line_smooth: GL_DONT_CARE,
            polygon_smooth: GL_DONT_CARE,
            fog: GL_DONT_CARE,
            generate_mipmap: GL_DONT_CARE,
            texture_compression: GL_DONT_CARE,
            phong: GL_DONT_CARE,
        }
    }
}

impl Hints {
    fn slot(&mut self, target: GLenum) -> Option<&mut GLenum> {
        Some(match target {
            GL_PERSPECTIVE_CORRECTION_HINT => &mut self.perspective_correction,
            GL_POINT_SMOOTH_HINT => &mut self.point_smooth,
            GL_LINE_SMOOTH_HINT => &mut self.line_smooth,
            GL_POLYGON_SMOOTH_HINT => &mut self.polygon_smooth,
            GL_FOG_HINT => &mut self.fog,
            GL_GENERATE_MIPMAP_HINT => &mut self.generate_mipmap,
            GL_TEXTURE_COMPRESSION_HINT => &mut self.texture_compression,
            GL_PHONG_HINT_WIN => &mut self.phong,
            _ => return None,
        })
    }
}

/// State as the program set it.
#[derive(Clone, Debug)]
pub struct State {
    pub caps: Capabilities,
    pub clear_color: [f32; 4],
    pub clear_depth: f64,
    pub clear_stencil: i32,
    /// glClearIndex and glIndexMask (colour-index state; an RGBA context keeps it only
    /// for queries).
    pub clear_index: f32,
    pub index_mask: u32,
    pub color_mask: [bool; 4],
    pub depth_mask: bool,
    pub depth_func: CompareFunc,
    pub depth_range: [f64; 2],
    /// glStencilFunc / glStencilOp / glStencilMask, with the reference as set (unclamped).
    pub stencil: Stencil,
    pub stencil_reference: i32,
    pub viewport: [i32; 4],
    pub scissor: [i32; 4],
    pub cull_face: GLenum,
    pub front_face: GLenum,
    pub shade_model: GLenum,
    /// glProvokingVertex's convention (no glPushAttrib group keeps it, as on Mesa).
    pub provoking_vertex: GLenum,
    pub point_size: f32,
    /// glPointParameter's limits, fade threshold and attenuation.
    pub point: points::PointParams,
    pub line_width: f32,
    pub hints: Hints,
    pub matrix_mode: MatrixMode,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    /// Each texture unit's (glMatrixMode(GL_TEXTURE) addresses the active unit's).
    pub texture_matrices: [MatrixStack; texture::UNITS],
    pub current: Current,
    pub lights: [Light; MAX_LIGHTS],
    /// Front and back materials.
    pub materials: [Material; 2],
    pub light_model: LightModel,
    /// glColorMaterial's (face, mode).
    pub color_material: (GLenum, GLenum),
    pub pack: PixelStore,
    pub unpack: PixelStore,
    /// Raster position and pixel zoom (glRasterPos, glWindowPos, glPixelZoom).
    pub raster: raster_pos::RasterState,
    /// glFog.
    pub fog: crate::fragment::fog::Fog,
    /// glPolygonStipple: row j (from the bottom), bit 31 − i for column i.
    pub polygon_stipple: [u32; 32],
    /// glClipPlane equations, in eye coordinates.
    pub clip_planes: [[f64; 4]; USER_PLANES],
    /// glPolygonMode of front and back faces.
    pub polygon_mode: [GLenum; 2],
    /// glPolygonOffset's factor and units.
    pub polygon_offset: (f32, f32),
    /// glAlphaFunc, glBlend*, glLogicOp.
    pub color_ops: crate::fragment::blend::ColorState,
    /// glDrawBuffer(s) / glReadBuffer.
    pub draw_buffers: draw::DrawBuffers,
    pub read_buffer: GLenum,
    /// glMapGrid1 / glMapGrid2 (GL_EVAL_BIT; the maps themselves are in the Context).
    pub grids: eval::Grids,
    /// glClearAccum, clamped to [-1, 1].
    pub accum_clear: [f32; 4],
    /// glSampleCoverage's value (clamped to [0, 1]) and invert flag (kept and queried;
    /// a single-sample framebuffer performs no multisample operation).
    pub sample_coverage: (f32, bool),
    /// glLineStipple: (repeat factor 1..=256, pattern).
    pub line_stipple: (i32, u16),
    /// glPixelTransfer and glPixelMap state.
    pub pixel_transfer: crate::pixels::transfer::PixelTransfer,
    /// Texture units: bindings, environment, coordinate generation.
    pub texture: texture::TextureState,
}

impl State {
    fn new(width: i32, height: i32, double_buffered: bool) -> Self {
        let buffer = if double_buffered { GL_BACK } else { GL_FRONT };
        State {
            caps: Capabilities::default(),
            clear_color: [0.0; 4],
            clear_depth: 1.0,
            clear_stencil: 0,
            clear_index: 0.0,
            index_mask: u32::MAX,
            color_mask: [true; 4],
            depth_mask: true,
            depth_func: CompareFunc::Less,
            depth_range: [0.0, 1.0],
            stencil: Stencil {
                func: CompareFunc::Always,
                reference: 0,
                value_mask: 0xFF,
                fail: StencilOp::Keep,
                depth_fail: StencilOp::Keep,
                depth_pass: StencilOp::Keep,
                write_mask: 0xFF,
            },
            stencil_reference: 0,
            viewport: [0, 0, width, height],
            scissor: [0, 0, width, height],
            cull_face: GL_BACK,
            front_face: GL_CCW,
            shade_model: GL_SMOOTH,
            provoking_vertex: GL_LAST_VERTEX_CONVENTION,
            point_size: 1.0,
            point: Default::default(),
            line_width: 1.0,
            hints: Hints::default(),
            matrix_mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MAX_MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_STACK_DEPTH),
            texture_matrices: std::array::from_fn(|_| MatrixStack::new(MAX_TEXTURE_STACK_DEPTH)),
            current: Current::default(),
            lights: std::array::from_fn(Light::default_for),
            materials: [Material::default(); 2],
            light_model: LightModel::default(),
            color_material: (GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE),
            pack: PixelStore::default(),
            unpack: PixelStore::default(),
            raster: raster_pos::RasterState::default(),
            color_ops: Default::default(),
            fog: Default::default(),
            polygon_stipple: [u32::MAX; 32],
            clip_planes: [[0.0; 4]; USER_PLANES],
            polygon_mode: [GL_FILL; 2],
            polygon_offset: (0.0, 0.0),
            draw_buffers: draw::DrawBuffers::one(buffer),
            read_buffer: buffer,
            grids: Default::default(),
            accum_clear: [0.0; 4],
            sample_coverage: (1.0, false),
            line_stipple: (1, 0xFFFF),
            pixel_transfer: Default::default(),
            texture: Default::default(),
        }
    }

    pub fn matrix_stack(&mut self) -> &mut MatrixStack {
        match self.matrix_mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture_matrices[self.texture.active],
        }
    }

    /// The active texture unit's texture matrix stack.
    pub fn texture_matrix(&self) -> &MatrixStack {
        &self.texture_matrices[self.texture.active]
    }
}

/// The visual a context renders with: bits of its depth, stencil and accumulation buffers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Visual {
    pub depth_bits: u32,
    pub stencil_bits: u32,
    pub accum_bits: u32,
    /// A back buffer exists (GLX double-buffered visuals): GL_BACK is the default
    /// draw and read buffer.
    pub double_buffered: bool,
    /// The colour buffer has no alpha channel (GLX configs with GLX_ALPHA_SIZE 0): alpha
    /// is never written and reads as 1, as the spec says for a buffer without alpha.
    pub no_alpha: bool,
    /// One colour buffer that GL_BACK names as well as GL_FRONT (EGL pbuffers, as
    /// Mesa's: GL_DRAW_BUFFER starts as GL_BACK and GL_READ_BUFFER as GL_FRONT, and a
    /// clear of either reads back through the other).
    pub back_is_front: bool,
    /// Samples a pixel (GLX_SAMPLES / EGL_SAMPLES): 0, or llvmpipe's 4 for a multisample
    /// window, whose default framebuffer is then drawn as a multisample renderbuffer's.
    pub samples: usize,
}

/// The GL state with a count of its changes: every mutable access through it counts as a
/// change, so what is derived from the state (the draw state, the transform) is rebuilt
/// only after one, and a change can never be missed. The current vertex attributes and
/// materials, which glVertex-rate calls set and nothing derived reads, are set through
/// [`Tracked::current_mut`] and [`Tracked::materials_mut`] without counting.
#[derive(Debug)]
pub struct Tracked {
    state: State,
    generation: u64,
}

impl Tracked {
    pub fn new(state: State) -> Self {
        Tracked {
            state,
            generation: 0,
        }
    }

    /// How many times the state may have changed: equal generations, equal state (but
    /// for the current attributes and materials).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The current vertex attributes (glColor, glNormal, glTexCoord, ...), set without
    /// counting a change: neither the draw state nor the transform reads them.
    pub fn current_mut(&mut self) -> &mut Current {
        &mut self.state.current
    }

    /// The front and back materials, set without counting a change: the transform reads
    /// a batch's materials from the batch.
    pub fn materials_mut(&mut self) -> &mut [Material; 2] {
        &mut self.state.materials
    }
}

impl std::ops::Deref for Tracked {
    type Target = State;
    fn deref(&self) -> &State {
        &self.state
    }
}

impl std::ops::DerefMut for Tracked {
    fn deref_mut(&mut self) -> &mut State {
        self.generation = self.generation.wrapping_add(1);
        &mut self.state
    }
}

/// One GL context.
pub struct Context {
    /// The GL state; what is derived from it is rebuilt when it has changed (see
    /// [`Tracked`]).
    pub state: Tracked,
    pub visual: Visual,
    /// The framebuffer and the draws queued for it (see [`crate::renderer`]).
    pub renderer: Renderer,
    /// The open glBegin/glEnd, if any.
    pub immediate: Immediate,
    /// The first error not yet read by glGetError.
    pub error: Option<GlError>,
    pub lists: lists::DisplayLists,
    pub client: client::ClientState,
    /// glPushAttrib's saved (mask, state, list base).
    pub attrib_stack: Vec<(GLbitfield, Box<State>, u32)>,
    /// Whether the viewport and scissor were initialised from the first drawable.
    sized: bool,
    /// Set while glDrawElements / glDrawRangeElements draw: Mesa splits their quads
    /// along the other diagonal (see `primitive::draw`).
    pub indexed_draw: bool,
    /// Set while a vertex-array draw draws: its quads join no glBegin/glEnd run.
    pub array_draw: bool,
    /// Where glFlush / glFinish deliver the framebuffer (the window system's buffer).
    pub presenter: Option<Box<dyn crate::framebuffer::Presenter>>,
    /// glMap1 / glMap2 evaluator maps.
    pub eval_maps: eval::Maps,
    /// glRenderMode and the feedback / selection buffers.
    pub render: feedback::RenderMode,
    /// Texture objects (shared by the units; not part of glPushAttrib's state).
    pub textures: texture::TextureObjects,
    /// Buffer objects (glBindBuffer's bindings are client state: `client.arrays`).
    pub buffers: buffers::Buffers,
    /// Occlusion query objects and the active query.
    pub queries: occlusion::Queries,
    /// Framebuffer and renderbuffer objects and their bindings.
    pub fbos: fbo::Objects,
    /// GL_KHR_debug's debug output, log, groups and labels.
    pub debug: debug::Debug,
    /// The draw state last validated (see [`Context::draw_state`]).
    derived: draw::Derived,
}

impl Context {
    pub fn new(visual: Visual) -> Self {
        let mut state = State::new(0, 0, visual.double_buffered);
        if visual.back_is_front {
            state.draw_buffers = draw::DrawBuffers::one(GL_BACK);
        }
        Context {
            state: Tracked::new(state),
            derived: Default::default(),
            visual,
            renderer: Renderer::new(
                Framebuffer::new(0, 0, visual.depth_bits, visual.stencil_bits)
                    .and_then(|fb| fb.with_accum(visual.accum_bits > 0))
                    .expect("an empty framebuffer fits"),
            ),
            immediate: Immediate::default(),
            error: None,
            lists: lists::DisplayLists::default(),
            client: client::ClientState::default(),
            attrib_stack: Vec::new(),
            sized: false,
            presenter: None,
            indexed_draw: false,
            array_draw: false,
            eval_maps: Default::default(),
            render: Default::default(),
            textures: Default::default(),
            buffers: Default::default(),
            queries: Default::default(),
            fbos: Default::default(),
            debug: debug::Debug::new(false),
        }
    }

    /// Makes this a debug context (GLX_CONTEXT_DEBUG_BIT_ARB, EGL_CONTEXT_OPENGL_DEBUG):
    /// GL_CONTEXT_FLAG_DEBUG_BIT set and debug output on, as Mesa makes one.
    pub fn make_debug_context(&mut self) {
        self.debug = debug::Debug::new(true);
    }

    /// Attaches a framebuffer of the given size (made current on a drawable). Keeps the
    /// contents when the size is unchanged. The first time, viewport and scissor become
    /// the whole drawable, as the spec says.
    pub fn resize(&mut self, width: usize, height: usize) -> bool {
        let precision = self.window_framebuffer().precision;
        self.resize_at(width, height, precision)
    }

    /// [`Context::resize`] to a colour buffer of `precision` (an OSMesa buffer's type):
    /// a new framebuffer when the size or the precision changes, as Mesa makes a new
    /// buffer for another pipe format.
    pub fn resize_at(&mut self, width: usize, height: usize, precision: Precision) -> bool {
        let window = self.window_framebuffer();
        let layout = crate::renderer::Layout::of(window);
        if layout.width != width || layout.height != height || window.precision != precision {
            let visual = &self.visual;
            let made = Framebuffer::new(width, height, visual.depth_bits, visual.stencil_bits)
                .map(|mut fb| {
                    if visual.no_alpha {
                        fb.color.fill([0, 0, 0, 255]);
                    }
                    fb
                })
                .and_then(|fb| fb.with_precision(precision, visual.no_alpha))
                .and_then(|fb| fb.with_accum(visual.accum_bits > 0))
                .and_then(|fb| match visual.double_buffered {
                    true => fb.with_back_buffer(),
                    false => Some(fb),
                })
                .and_then(|fb| fb.with_samples(visual.samples));
            // Out of memory: the drawable keeps the framebuffer it had.
            let Some(fb) = made else {
                return false;
            };
            self.replace_window_framebuffer(fb);
            if self.visual.double_buffered {
                self.select_draw_buffer();
            }
        }
        // A 0×0 drawable (an EGL context made current with no surface) leaves them for
        // the first real one, as Mesa's _mesa_check_init_viewport does.
        if !self.sized && width > 0 && height > 0 {
            let (w, h) = (width as i32, height as i32);
            self.state.viewport = [0, 0, w.min(MAX_VIEWPORT_SIZE), h.min(MAX_VIEWPORT_SIZE)];
            self.state.scissor = [0, 0, w, h];
            self.sized = true;
        }
        true
    }

    /// Records an error of GL function `name` that does not end the command (it goes
    /// on, or the error is found after the boundary returned), printed as the
    /// boundary prints its own under SOFTGL_DEBUG.
    pub fn raise(&mut self, name: &str, error: GlError) {
        error::report(name, &error);
        self.record(name, error);
    }

    /// Records `error` of GL function `name` unless an earlier one is still unread; it
    /// is a debug message all the same (GL_KHR_debug).
    pub fn record(&mut self, name: &str, error: GlError) {
        self.record_lost_draws();
        self.debug.error(name, &error);
        self.error.get_or_insert(error);
    }

    /// Records GL_OUT_OF_MEMORY when the renderer lost queued draws for want of
    /// memory: before any error recorded after, so that glGetError sees them in order.
    fn record_lost_draws(&mut self) {
        if let Some((name, lost)) = self.renderer.take_lost() {
            let error = lost.into();
            error::report(name, &error);
            self.debug.error(name, &error);
            self.error.get_or_insert(error);
        }
    }

    /// glGetError: the first recorded error, cleared.
    pub fn take_error(&mut self) -> GLenum {
        self.record_lost_draws();
        self.error.take().map_or(GL_NO_ERROR, |e| e.code)
    }

    /// GL_INVALID_OPERATION between glBegin and glEnd, where most commands are not allowed.
    pub fn outside_begin_end(&self) -> GlResult {
        if self.immediate.is_open() {
            Err(invalid_operation("not allowed between glBegin and glEnd"))
        } else {
            Ok(())
        }
    }

    pub fn enable(&mut self, cap: GLenum, on: bool) -> GlResult {
        self.outside_begin_end()?;
        if self.enable_debug(cap, on) {
            return Ok(());
        }
        // Mesa accepts the client arrays here too (piglit relies on it).
        if client::ArrayKind::from_capability(cap).is_some() {
            return self.enable_client_state(cap, on);
        }
        let unit = self.state.texture.active;
        if self.state.caps.set_in(unit, cap, on) {
            if cap == GL_COLOR_MATERIAL {
                self.apply_color_material();
            }
            Ok(())
        } else {
            bad_enum("capability", cap)
        }
    }

    pub fn is_enabled(&self, cap: GLenum) -> GlResult<bool> {
        self.outside_begin_end()?;
        match cap {
            GL_DEBUG_OUTPUT => return Ok(self.debug.output),
            GL_DEBUG_OUTPUT_SYNCHRONOUS => return Ok(self.debug.synchronous),
            _ => {}
        }
        if let Some(kind) = client::ArrayKind::from_capability(cap) {
            return Ok(self.client.arrays.get(kind).enabled);
        }
        match self.state.caps.get_in(self.state.texture.active, cap) {
            Some(on) => Ok(on),
            None => bad_enum("capability", cap),
        }
    }

    pub fn sample_coverage(&mut self, value: f32, invert: bool) -> GlResult {
        self.outside_begin_end()?;
        self.state.sample_coverage = (value.clamp(0.0, 1.0), invert);
        Ok(())
    }

    pub fn clear_color(&mut self, c: [f32; 4]) -> GlResult {
        self.outside_begin_end()?;
        // Kept unclamped, as Mesa keeps it: a float colour buffer clears to it.
        self.state.clear_color = c;
        Ok(())
    }

    pub fn clear_depth(&mut self, depth: f64) -> GlResult {
        self.outside_begin_end()?;
        self.state.clear_depth = depth.clamp(0.0, 1.0);
        Ok(())
    }

    pub fn clear_stencil(&mut self, s: i32) -> GlResult {
        self.outside_begin_end()?;
        self.state.clear_stencil = s;
        Ok(())
    }

    pub fn clear_index(&mut self, index: f32) -> GlResult {
        self.outside_begin_end()?;
        self.state.clear_index = index;
        Ok(())
    }

    pub fn index_mask(&mut self, mask: u32) -> GlResult {
        self.outside_begin_end()?;
        self.state.index_mask = mask;
        Ok(())
    }

    pub fn color_mask(&mut self, mask: [bool; 4]) -> GlResult {
        self.outside_begin_end()?;
        self.state.color_mask = mask;
        Ok(())
    }

    pub fn depth_mask(&mut self, on: bool) -> GlResult {
        self.outside_begin_end()?;
        self.state.depth_mask = on;
        Ok(())
    }

    pub fn depth_func(&mut self, func: GLenum) -> GlResult {
        self.outside_begin_end()?;
        self.state.depth_func = CompareFunc::from_gl(func)
            .ok_or_else(|| invalid_enum(format!("depth func 0x{func:04X}")))?;
        Ok(())
    }

    pub fn depth_range(&mut self, near: f64, far: f64) -> GlResult {
        self.outside_begin_end()?;
        self.state.depth_range = [near.clamp(0.0, 1.0), far.clamp(0.0, 1.0)];
        Ok(())
    }

    pub fn stencil_func(&mut self, func: GLenum, reference: i32, mask: GLuint) -> GlResult {
        self.outside_begin_end()?;
        let func = CompareFunc::from_gl(func)
            .ok_or_else(|| invalid_enum(format!("stencil func 0x{func:04X}")))?;
        self.state.stencil.func = func;
        self.state.stencil_reference = reference;
        self.state.stencil.reference = reference.clamp(0, 255) as u8;
        self.state.stencil.value_mask = mask as u8;
        Ok(())
    }

    pub fn stencil_op(&mut self, fail: GLenum, depth_fail: GLenum, depth_pass: GLenum) -> GlResult {
        self.outside_begin_end()?;
        let op = |op: GLenum| {
            StencilOp::from_gl(op).ok_or_else(|| invalid_enum(format!("stencil op 0x{op:04X}")))
        };
        let ops = (op(fail)?, op(depth_fail)?, op(depth_pass)?);
        let st = &mut self.state.stencil;
        (st.fail, st.depth_fail, st.depth_pass) = ops;
        Ok(())
    }

    pub fn stencil_mask(&mut self, mask: GLuint) -> GlResult {
        self.outside_begin_end()?;
        self.state.stencil.write_mask = mask as u8;
        Ok(())
    }

    pub fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(invalid_value(format!("negative size {w}x{h}")));
        }
        self.state.viewport = [x, y, w.min(MAX_VIEWPORT_SIZE), h.min(MAX_VIEWPORT_SIZE)];
        if let Some((width, height)) = self.presenter.as_mut().and_then(|p| p.drawable_size()) {
            // A size the buffers cannot be made for keeps the old ones.
            self.resize(width, height);
        }
        Ok(())
    }

    pub fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(invalid_value(format!("negative size {w}x{h}")));
        }
        self.state.scissor = [x, y, w, h];
        Ok(())
    }

    /// glClipPlane: the plane is stored in eye coordinates, transformed by the inverse
    /// of the modelview matrix current at the call.
    pub fn clip_plane(&mut self, plane: GLenum, equation: [f64; 4]) -> GlResult {
        self.outside_begin_end()?;
        let index = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if index >= USER_PLANES {
            return bad_enum("clip plane", plane);
        }
        self.state.clip_planes[index] = self.eye_plane(equation);
        Ok(())
    }

    /// A plane given in object coordinates (glClipPlane, GL_EYE_PLANE) in eye
    /// coordinates under the current modelview: the plane is a row vector, p_eye = p · M⁻¹.
    pub fn eye_plane(&self, plane: [f64; 4]) -> [f64; 4] {
        let inverse = self.state.modelview.top().as_dmat4().inverse();
        (inverse.transpose() * glam::DVec4::from_array(plane)).to_array()
    }

    pub fn get_clip_plane(&self, plane: GLenum) -> GlResult<[f64; 4]> {
        self.outside_begin_end()?;
        let index = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if index >= USER_PLANES {
            return bad_enum("clip plane", plane);
        }
        Ok(self.state.clip_planes[index])
    }

    /// glFog*: `values` holds the parameter's values (4 for GL_FOG_COLOR).
    pub fn fog(&mut self, pname: GLenum, values: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let Some(&v) = values.first() else {
            return Err(invalid_value("no value"));
        };
        let fog = &mut self.state.fog;
        match pname {
            GL_FOG_MODE => match v as GLenum {
                mode @ (GL_LINEAR | GL_EXP | GL_EXP2) => fog.mode = mode,
                other => return bad_enum("fog mode", other),
            },
            GL_FOG_DENSITY if v < 0.0 => {
                return Err(invalid_value(format!("fog density {v} is negative")))
            }
            GL_FOG_DENSITY => fog.density = v,
            GL_FOG_START => fog.start = v,
            GL_FOG_END => fog.end = v,
            GL_FOG_INDEX => fog.index = v,
            GL_FOG_COLOR if values.len() >= 4 => {
                fog.color = [values[0], values[1], values[2], values[3]].map(|c| c.clamp(0.0, 1.0))
            }
            GL_FOG_COORD_SRC => match v as GLenum {
                source @ (GL_FRAGMENT_DEPTH | GL_FOG_COORD) => fog.coord_source = source,
                other => return bad_enum("fog coordinate source", other),
            },
            _ => return bad_enum("fog parameter", pname),
        }
        Ok(())
    }

    pub fn polygon_stipple(&mut self, rows: [u32; 32]) -> GlResult {
        self.outside_begin_end()?;
        self.state.polygon_stipple = rows;
        Ok(())
    }

    pub fn polygon_mode(&mut self, face: GLenum, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        let faces: &[usize] = match face {
            GL_FRONT => &[0],
            GL_BACK => &[1],
            GL_FRONT_AND_BACK => &[0, 1],
            _ => return bad_enum("face", face),
        };
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return bad_enum("polygon mode", mode);
        }
        for &f in faces {
            self.state.polygon_mode[f] = mode;
        }
        Ok(())
    }

    pub fn polygon_offset(&mut self, factor: f32, units: f32) -> GlResult {
        self.outside_begin_end()?;
        self.state.polygon_offset = (factor, units);
        Ok(())
    }

    pub fn alpha_func(&mut self, func: GLenum, reference: f32) -> GlResult {
        self.outside_begin_end()?;
        let c = &mut self.state.color_ops;
        c.alpha_func = CompareFunc::from_gl(func)
            .ok_or_else(|| invalid_enum(format!("alpha func 0x{func:04X}")))?;
        c.alpha_ref = reference.clamp(0.0, 1.0);
        Ok(())
    }

    /// glBlendFuncSeparate (glBlendFunc passes its pair twice).
    pub fn blend_func(
        &mut self,
        src_rgb: GLenum,
        dst_rgb: GLenum,
        src_a: GLenum,
        dst_a: GLenum,
    ) -> GlResult {
        self.outside_begin_end()?;
        use crate::fragment::blend::is_blend_factor;
        for (factor, dst) in [
            (src_rgb, false),
            (dst_rgb, true),
            (src_a, false),
            (dst_a, true),
        ] {
            if !is_blend_factor(factor, dst) {
                return bad_enum("blend factor", factor);
            }
        }
        let b = &mut self.state.color_ops.blend;
        (b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha) = (src_rgb, dst_rgb, src_a, dst_a);
        Ok(())
    }

    pub fn blend_equation(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !crate::fragment::blend::is_blend_equation(mode) {
            return bad_enum("blend equation", mode);
        }
        let b = &mut self.state.color_ops.blend;
        (b.equation_rgb, b.equation_alpha) = (mode, mode);
        Ok(())
    }

    pub fn blend_color(&mut self, color: [f32; 4]) -> GlResult {
        self.outside_begin_end()?;
        self.state.color_ops.blend.constant = color.map(|c| c.clamp(0.0, 1.0));
        Ok(())
    }

    pub fn logic_op(&mut self, op: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !crate::fragment::blend::is_logic_op(op) {
            return bad_enum("logic op", op);
        }
        self.state.color_ops.logic_op = op;
        Ok(())
    }

    pub fn cull_face(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        match mode {
            GL_FRONT | GL_BACK | GL_FRONT_AND_BACK => self.state.cull_face = mode,
            _ => return bad_enum("cull face mode", mode),
        }
        Ok(())
    }

    pub fn front_face(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        match mode {
            GL_CW | GL_CCW => self.state.front_face = mode,
            _ => return bad_enum("front face mode", mode),
        }
        Ok(())
    }

    pub fn shade_model(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        match mode {
            GL_FLAT | GL_SMOOTH | GL_PHONG_WIN => self.state.shade_model = mode,
            _ => return bad_enum("shade model", mode),
        }
        Ok(())
    }

    pub fn provoking_vertex(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        match mode {
            GL_FIRST_VERTEX_CONVENTION | GL_LAST_VERTEX_CONVENTION => {
                self.state.provoking_vertex = mode
            }
            _ => return bad_enum("provoking vertex convention", mode),
        }
        Ok(())
    }

    pub fn point_size(&mut self, size: f32) -> GlResult {
        self.outside_begin_end()?;
        if size.is_nan() || size <= 0.0 {
            return Err(invalid_value(format!("point size {size} is not positive")));
        }
        self.state.point_size = size;
        Ok(())
    }

    pub fn line_width(&mut self, width: f32) -> GlResult {
        self.outside_begin_end()?;
        if width.is_nan() || width <= 0.0 {
            return Err(invalid_value(format!("line width {width} is not positive")));
        }
        self.state.line_width = width;
        Ok(())
    }

    pub fn hint(&mut self, target: GLenum, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if !matches!(mode, GL_FASTEST | GL_NICEST | GL_DONT_CARE) {
            return bad_enum("hint mode", mode);
        }
        match self.state.hints.slot(target) {
            Some(slot) => *slot = mode,
            None => return bad_enum("hint target", target),
        }
        Ok(())
    }

    pub fn matrix_mode(&mut self, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        self.state.matrix_mode = match mode {
            GL_MODELVIEW => MatrixMode::Modelview,
            GL_PROJECTION => MatrixMode::Projection,
            GL_TEXTURE => MatrixMode::Texture,
            _ => return bad_enum("matrix mode", mode),
        };
        Ok(())
    }

    pub fn push_matrix(&mut self) -> GlResult {
        self.outside_begin_end()?;
        self.state.matrix_stack().push()
    }

    pub fn pop_matrix(&mut self) -> GlResult {
        self.outside_begin_end()?;
        self.state.matrix_stack().pop()
    }

    pub fn load_matrix(&mut self, m: Mat4) -> GlResult {
        self.outside_begin_end()?;
        *self.state.matrix_stack().top_mut() = m;
        Ok(())
    }

    pub fn mult_matrix(&mut self, m: Mat4) -> GlResult {
        self.outside_begin_end()?;
        self.state.matrix_stack().multiply(&m);
        Ok(())
    }

    /// Multiplies by a matrix that may be invalid (glOrtho, glFrustum).
    pub fn mult_checked(&mut self, m: GlResult<Mat4>) -> GlResult {
        self.outside_begin_end()?;
        self.state.matrix_stack().multiply(&m?);
        Ok(())
    }

    pub fn pixel_store(&mut self, pname: GLenum, value: f64) -> GlResult {
        self.outside_begin_end()?;
        let int = value.round() as i32;
        let is_pack = matches!(
            pname,
            GL_PACK_SWAP_BYTES
                | GL_PACK_LSB_FIRST
                | GL_PACK_ROW_LENGTH
                | GL_PACK_SKIP_ROWS
                | GL_PACK_SKIP_PIXELS
                | GL_PACK_ALIGNMENT
                | GL_PACK_SKIP_IMAGES
                | GL_PACK_IMAGE_HEIGHT
        );
        let store = if is_pack {
            &mut self.state.pack
        } else {
            &mut self.state.unpack
        };
        let non_negative = || {
            if int < 0 {
                Err(invalid_value(format!("value {int} is negative")))
            } else {
                Ok(int)
            }
        };
        match pname {
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => store.swap_bytes = value != 0.0,
            GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => store.lsb_first = value != 0.0,
            GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => store.row_length = non_negative()?,
            GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => store.skip_rows = non_negative()?,
            GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => store.skip_pixels = non_negative()?,
            GL_PACK_SKIP_IMAGES | GL_UNPACK_SKIP_IMAGES => store.skip_images = non_negative()?,
            GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT => store.image_height = non_negative()?,
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => {
                if !matches!(int, 1 | 2 | 4 | 8) {
                    return Err(invalid_value(format!(
                        "alignment {int} is not 1, 2, 4 or 8"
                    )));
                }
                store.alignment = int
            }
            _ => return bad_enum("pixel store parameter", pname),
        }
        Ok(())
    }
}
