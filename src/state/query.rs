//! glGet{Boolean,Integer,Float,Double}v and glGetString. Each pname yields a
//! [`StateValue`] (its values and how they convert); the four getters convert per the
//! spec's state-table rules (§6.1.2), colour-like values to integers as Mesa does.

use super::{bad_enum, Context, GlResult, MatrixMode};
use crate::enums::*;
use crate::state::caps::Capabilities;
use crate::state::{
    MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH, MAX_TEXTURE_STACK_DEPTH,
    MAX_VIEWPORT_SIZE,
};
use crate::types::GLenum;

/// How a queried value converts between the getters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Boolean,
    /// Integers and enums: exact in every getter.
    Integer,
    Float,
    /// Colours, normals and depth values: to integers they map [-1, 1] onto the full range.
    Normalized,
}

/// The values of one pname.
#[derive(Clone, Debug, PartialEq)]
pub struct StateValue {
    pub kind: Kind,
    pub values: Vec<f64>,
}

impl StateValue {
    fn new(kind: Kind, values: impl IntoIterator<Item = f64>) -> Self {
        StateValue {
            kind,
            values: values.into_iter().collect(),
        }
    }

    pub fn as_booleans(&self) -> impl Iterator<Item = bool> + '_ {
        self.values.iter().map(|v| *v != 0.0)
    }

    pub fn as_integers(&self) -> impl Iterator<Item = i32> + '_ {
        self.values.iter().map(move |&v| match self.kind {
            // Mesa's FLOAT_TO_INT.
            Kind::Normalized => (v.clamp(-1.0, 1.0) * 2147483647.0) as i32,
            Kind::Float => v.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32,
            _ => v as i32,
        })
    }
}

const SMOOTH_RANGE: [f64; 2] = [1.0, 255.0];
const ALIASED_RANGE: [f64; 2] = [1.0, 255.0];

/// GL_RENDERER: softgl and its release.
const RENDERER: &std::ffi::CStr = cstr(concat!(
    "softgl ",
    env!("CARGO_PKG_VERSION"),
    " (software rasterizer)\0"
));

/// GL_VERSION: the GL version, then softgl's release, as the spec's "version number,
/// space, vendor-specific information" form asks.
const VERSION: &std::ffi::CStr = cstr(concat!("1.5 softgl ", env!("CARGO_PKG_VERSION"), "\0"));

/// A NUL-terminated literal as a C string, checked when compiled.
const fn cstr(s: &'static str) -> &'static std::ffi::CStr {
    match std::ffi::CStr::from_bytes_with_nul(s.as_bytes()) {
        Ok(c) => c,
        Err(_) => panic!("a C string literal ends with its only NUL"),
    }
}

impl Context {
    /// The value of `pname` for the glGet* family.
    pub fn query(&self, pname: GLenum) -> GlResult<StateValue> {
        if let Some(v) = self.query_raster(pname) {
            return Ok(v);
        }
        if let Some(v) = self.query_transfer(pname) {
            return Ok(v);
        }
        if let Some(v) = self.query_debug(pname) {
            return Ok(v);
        }
        use Kind::*;
        let s = &self.state;
        let b = |on: bool| StateValue::new(Boolean, [f64::from(u8::from(on))]);
        let int = |v: i64| StateValue::new(Integer, [v as f64]);
        let ints = |v: &[i32]| StateValue::new(Integer, v.iter().map(|&x| x as f64));
        let floats = |v: &[f32]| StateValue::new(Float, v.iter().map(|&x| x as f64));
        let norm = |v: &[f32]| StateValue::new(Normalized, v.iter().map(|&x| x as f64));
        let matrix = |m: &glam::Mat4| floats(&m.to_cols_array());
        if Capabilities::is_capability(pname) {
            return Ok(b(s.caps.on_in(s.texture.active, pname)));
        }
        if let Some(kind) = crate::state::client::ArrayKind::from_capability(pname) {
            return Ok(b(self.client.arrays.get(kind).enabled));
        }
        let arrays = &self.client.arrays;
        let store = |st: &crate::pixels::PixelStore, which: GLenum| -> StateValue {
            match which {
                0 => b(st.swap_bytes),
                1 => b(st.lsb_first),
                2 => int(st.row_length.into()),
                3 => int(st.skip_rows.into()),
                4 => int(st.skip_pixels.into()),
                5 => int(st.alignment.into()),
                6 => int(st.skip_images.into()),
                _ => int(st.image_height.into()),
            }
        };
        let buffer = |id| int(self.buffers.name(id).into());
        let color_bits = self.renderer.layout().precision.bits();
        Ok(match pname {
            GL_CURRENT_COLOR => norm(&s.current.color),
            GL_CURRENT_NORMAL => norm(&s.current.normal.to_array()),
            GL_CURRENT_TEXTURE_COORDS => floats(&s.current.tex_coords[s.texture.active]),
            GL_CURRENT_INDEX => floats(&[s.current.index]),
            GL_CURRENT_SECONDARY_COLOR => norm(&s.current.secondary_color),
            GL_CURRENT_FOG_COORD => floats(&[s.current.fog_coord]),
            GL_EDGE_FLAG => b(s.current.edge_flag),
            GL_COLOR_CLEAR_VALUE => norm(&s.clear_color.map(|v| v.clamp(0.0, 1.0))),
            GL_DEPTH_CLEAR_VALUE => StateValue::new(Normalized, [s.clear_depth]),
            GL_INDEX_CLEAR_VALUE => floats(&[s.clear_index]),
            GL_INDEX_WRITEMASK => int(s.index_mask as i64),
            GL_STENCIL_CLEAR_VALUE => int(s.clear_stencil.into()),
            GL_COLOR_WRITEMASK => {
                StateValue::new(Boolean, s.color_mask.map(|m| f64::from(u8::from(m))))
            }
            GL_DEPTH_WRITEMASK => b(s.depth_mask),
            GL_DEPTH_FUNC => int(s.depth_func.to_gl().into()),
            GL_DEPTH_RANGE => StateValue::new(Normalized, s.depth_range),
            GL_STENCIL_FUNC => int(s.stencil.func.to_gl().into()),
            GL_STENCIL_REF => int(s.stencil_reference.into()),
            GL_STENCIL_VALUE_MASK => int(if self.renderer.layout().stencil_bits > 0 {
                s.stencil.value_mask.into()
            } else {
                0xFF
            }),
            GL_STENCIL_WRITEMASK => int(s.stencil.write_mask.into()),
            GL_STENCIL_FAIL => int(s.stencil.fail.to_gl().into()),
            GL_STENCIL_PASS_DEPTH_FAIL => int(s.stencil.depth_fail.to_gl().into()),
            GL_STENCIL_PASS_DEPTH_PASS => int(s.stencil.depth_pass.to_gl().into()),
            GL_FOG_MODE => int(s.fog.mode.into()),
            GL_FOG_DENSITY => floats(&[s.fog.density]),
            GL_FOG_START => floats(&[s.fog.start]),
            GL_FOG_END => floats(&[s.fog.end]),
            GL_FOG_INDEX => floats(&[s.fog.index]),
            GL_FOG_COLOR => norm(&s.fog.color),
            GL_FOG_COORD_SRC => int(s.fog.coord_source.into()),
            GL_POLYGON_MODE => ints(&s.polygon_mode.map(|m| m as i32)),
            GL_POLYGON_OFFSET_FACTOR => floats(&[s.polygon_offset.0]),
            GL_POLYGON_OFFSET_UNITS => floats(&[s.polygon_offset.1]),
            GL_SAMPLE_COVERAGE_VALUE => floats(&[s.sample_coverage.0]),
            GL_SAMPLE_COVERAGE_INVERT => b(s.sample_coverage.1),
            // The draw framebuffer's (a multisample renderbuffer's objects: 4 samples).
            GL_SAMPLE_BUFFERS => int(i64::from(self.renderer.layout().samples > 0)),
            GL_SAMPLES => int(self.renderer.layout().samples as i64),
            GL_ALPHA_TEST_FUNC => int(s.color_ops.alpha_func.to_gl().into()),
            GL_ALPHA_TEST_REF => StateValue::new(Normalized, [s.color_ops.alpha_ref as f64]),
            GL_BLEND_SRC | GL_BLEND_SRC_RGB => int(s.color_ops.blend.src_rgb.into()),
            GL_BLEND_DST | GL_BLEND_DST_RGB => int(s.color_ops.blend.dst_rgb.into()),
            GL_BLEND_SRC_ALPHA => int(s.color_ops.blend.src_alpha.into()),
            GL_BLEND_DST_ALPHA => int(s.color_ops.blend.dst_alpha.into()),
            GL_BLEND_EQUATION => int(s.color_ops.blend.equation_rgb.into()),
            GL_BLEND_COLOR => norm(&s.color_ops.blend.constant),
            GL_LOGIC_OP_MODE => int(s.color_ops.logic_op.into()),
            GL_VIEWPORT => ints(&s.viewport),
            GL_SCISSOR_BOX => ints(&s.scissor),
            GL_CULL_FACE_MODE => int(s.cull_face.into()),
            GL_FRONT_FACE => int(s.front_face.into()),
            GL_SHADE_MODEL => int(s.shade_model.into()),
            GL_PROVOKING_VERTEX => int(s.provoking_vertex.into()),
            // llvmpipe's quads keep their last vertex (PIPE_CAP_QUADS_FOLLOW_PROVOKING_
            // VERTEX_CONVENTION is 0).
            GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION => b(false),
            GL_PERSPECTIVE_CORRECTION_HINT => int(s.hints.perspective_correction.into()),
            GL_POINT_SMOOTH_HINT => int(s.hints.point_smooth.into()),
            GL_LINE_SMOOTH_HINT => int(s.hints.line_smooth.into()),
            GL_POLYGON_SMOOTH_HINT => int(s.hints.polygon_smooth.into()),
            GL_FOG_HINT => int(s.hints.fog.into()),
            GL_GENERATE_MIPMAP_HINT => int(s.hints.generate_mipmap.into()),
            GL_TEXTURE_COMPRESSION_HINT => int(s.hints.texture_compression.into()),
            GL_PHONG_HINT_WIN => int(s.hints.phong.into()),
            GL_MATRIX_MODE => int(match s.matrix_mode {
                MatrixMode::Modelview => GL_MODELVIEW,
                MatrixMode::Projection => GL_PROJECTION,
                MatrixMode::Texture => GL_TEXTURE,
            }
            .into()),
            GL_MODELVIEW_MATRIX => matrix(s.modelview.top()),
            GL_PROJECTION_MATRIX => matrix(s.projection.top()),
            GL_TEXTURE_MATRIX => matrix(s.texture_matrix().top()),
            GL_TRANSPOSE_MODELVIEW_MATRIX => matrix(&s.modelview.top().transpose()),
            GL_TRANSPOSE_PROJECTION_MATRIX => matrix(&s.projection.top().transpose()),
            GL_TRANSPOSE_TEXTURE_MATRIX => matrix(&s.texture_matrix().top().transpose()),
            GL_MODELVIEW_STACK_DEPTH => int(s.modelview.depth() as i64),
            GL_PROJECTION_STACK_DEPTH => int(s.projection.depth() as i64),
            GL_TEXTURE_STACK_DEPTH => int(s.texture_matrix().depth() as i64),
            GL_MAX_MODELVIEW_STACK_DEPTH => int(MAX_MODELVIEW_STACK_DEPTH as i64),
            GL_MAX_PROJECTION_STACK_DEPTH => int(MAX_PROJECTION_STACK_DEPTH as i64),
            GL_MAX_TEXTURE_STACK_DEPTH => int(MAX_TEXTURE_STACK_DEPTH as i64),
            GL_MAX_VIEWPORT_DIMS => ints(&[MAX_VIEWPORT_SIZE, MAX_VIEWPORT_SIZE]),
            GL_MAX_LIST_NESTING => int(crate::state::lists::MAX_LIST_NESTING.into()),
            GL_LIST_BASE => int(self.lists.base.into()),
            GL_LIST_INDEX => int(self.lists.compiling_state().0.into()),
            GL_LIST_MODE => int(self.lists.compiling_state().1.into()),
            GL_VERTEX_ARRAY_SIZE => int(arrays.vertex.size.into()),
            GL_VERTEX_ARRAY_TYPE => int(arrays.vertex.ty.into()),
            GL_VERTEX_ARRAY_STRIDE => int(arrays.vertex.stride.into()),
            GL_NORMAL_ARRAY_TYPE => int(arrays.normal.ty.into()),
            GL_NORMAL_ARRAY_STRIDE => int(arrays.normal.stride.into()),
            GL_COLOR_ARRAY_SIZE => int(arrays.color.size.into()),
            GL_COLOR_ARRAY_TYPE => int(arrays.color.ty.into()),
            GL_COLOR_ARRAY_STRIDE => int(arrays.color.stride.into()),
            GL_TEXTURE_COORD_ARRAY_SIZE => int(arrays.tex_coords[arrays.client_active].size.into()),
            GL_TEXTURE_COORD_ARRAY_TYPE => int(arrays.tex_coords[arrays.client_active].ty.into()),
            GL_TEXTURE_COORD_ARRAY_STRIDE => {
                int(arrays.tex_coords[arrays.client_active].stride.into())
            }
            GL_EDGE_FLAG_ARRAY_STRIDE => int(arrays.edge_flag.stride.into()),
            GL_VERTEX_ARRAY_COUNT_EXT => int(arrays.vertex.count.into()),
            GL_NORMAL_ARRAY_COUNT_EXT => int(arrays.normal.count.into()),
            GL_COLOR_ARRAY_COUNT_EXT => int(arrays.color.count.into()),
            GL_INDEX_ARRAY_COUNT_EXT => int(arrays.index.count.into()),
            GL_TEXTURE_COORD_ARRAY_COUNT_EXT => {
                int(arrays.tex_coords[arrays.client_active].count.into())
            }
            GL_EDGE_FLAG_ARRAY_COUNT_EXT => int(arrays.edge_flag.count.into()),
            GL_SECONDARY_COLOR_ARRAY_SIZE => int(arrays.secondary_color.size.into()),
            GL_SECONDARY_COLOR_ARRAY_TYPE => int(arrays.secondary_color.ty.into()),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => int(arrays.secondary_color.stride.into()),
            GL_FOG_COORD_ARRAY_TYPE => int(arrays.fog_coord.ty.into()),
            GL_FOG_COORD_ARRAY_STRIDE => int(arrays.fog_coord.stride.into()),
            GL_INDEX_ARRAY_TYPE => int(arrays.index.ty.into()),
            GL_INDEX_ARRAY_STRIDE => int(arrays.index.stride.into()),
            GL_ARRAY_BUFFER_BINDING => buffer(arrays.array_buffer),
            GL_ELEMENT_ARRAY_BUFFER_BINDING => buffer(arrays.element_buffer),
            GL_PIXEL_PACK_BUFFER_BINDING => buffer(self.client.pixel_buffers.pack),
            GL_PIXEL_UNPACK_BUFFER_BINDING => buffer(self.client.pixel_buffers.unpack),
            GL_VERTEX_ARRAY_BUFFER_BINDING => buffer(arrays.vertex.buffer),
            GL_NORMAL_ARRAY_BUFFER_BINDING => buffer(arrays.normal.buffer),
            GL_COLOR_ARRAY_BUFFER_BINDING => buffer(arrays.color.buffer),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => {
                buffer(arrays.tex_coords[arrays.client_active].buffer)
            }
            GL_INDEX_ARRAY_BUFFER_BINDING => buffer(arrays.index.buffer),
            GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => buffer(arrays.edge_flag.buffer),
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => buffer(arrays.secondary_color.buffer),
            GL_FOG_COORD_ARRAY_BUFFER_BINDING => buffer(arrays.fog_coord.buffer),
            GL_ATTRIB_STACK_DEPTH => int(self.attrib_stack.len() as i64),
            GL_MAX_ATTRIB_STACK_DEPTH => int(crate::state::attrib::MAX_ATTRIB_STACK_DEPTH as i64),
            GL_CLIENT_ATTRIB_STACK_DEPTH => int(self.client_attrib_depth() as i64),
            GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => {
                int(crate::state::client::MAX_CLIENT_ATTRIB_STACK_DEPTH as i64)
            }
            GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => int(3000),
            GL_MAX_TEXTURE_SIZE => int(crate::state::texture::MAX_TEXTURE_SIZE.into()),
            GL_MAX_TEXTURE_UNITS => int(crate::state::texture::UNITS as i64),
            GL_ACTIVE_TEXTURE => int(i64::from(GL_TEXTURE0) + s.texture.active as i64),
            GL_CLIENT_ACTIVE_TEXTURE => {
                int(i64::from(GL_TEXTURE0) + self.client.arrays.client_active as i64)
            }
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => int(COMPRESSED_FORMATS.len() as i64),
            GL_COMPRESSED_TEXTURE_FORMATS => ints(&COMPRESSED_FORMATS.map(|f| f as i32)),
            GL_MAX_TEXTURE_LOD_BIAS => floats(&[crate::fragment::texture::MAX_LOD_BIAS]),
            GL_TEXTURE_BINDING_1D => {
                int(self.texture_binding(crate::state::texture::Dim::One).into())
            }
            GL_TEXTURE_BINDING_2D => {
                int(self.texture_binding(crate::state::texture::Dim::Two).into())
            }
            GL_TEXTURE_BINDING_3D => int(self
                .texture_binding(crate::state::texture::Dim::Three)
                .into()),
            GL_MAX_3D_TEXTURE_SIZE => int(crate::state::texture::MAX_3D_TEXTURE_SIZE.into()),
            GL_TEXTURE_BINDING_CUBE_MAP => int(self
                .texture_binding(crate::state::texture::Dim::Cube)
                .into()),
            GL_MAX_CUBE_MAP_TEXTURE_SIZE => {
                int(crate::state::texture::MAX_CUBE_MAP_TEXTURE_SIZE.into())
            }
            GL_TEXTURE_BINDING_RECTANGLE => int(self
                .texture_binding(crate::state::texture::Dim::Rect)
                .into()),
            GL_MAX_RECTANGLE_TEXTURE_SIZE => int(crate::texture::MAX_RECTANGLE_TEXTURE_SIZE.into()),
            GL_MAX_LIGHTS => int(crate::vertex::lighting::MAX_LIGHTS as i64),
            GL_LIGHT_MODEL_AMBIENT => norm(&s.light_model.ambient),
            GL_LIGHT_MODEL_LOCAL_VIEWER => b(s.light_model.local_viewer),
            GL_LIGHT_MODEL_TWO_SIDE => b(s.light_model.two_side),
            GL_LIGHT_MODEL_COLOR_CONTROL => int(if s.light_model.separate_specular {
                GL_SEPARATE_SPECULAR_COLOR
            } else {
                GL_SINGLE_COLOR
            }
            .into()),
            GL_COLOR_MATERIAL_FACE => int(s.color_material.0.into()),
            GL_COLOR_MATERIAL_PARAMETER => int(s.color_material.1.into()),
            GL_MAX_CLIP_PLANES => int(crate::primitive::clip::USER_PLANES as i64),
            GL_SUBPIXEL_BITS => int(crate::raster::fixed::SUBPIXEL_BITS.into()),
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS
                if self.fbos.drawing_to_object() =>
            {
                let bits = self.draw_color_bits();
                int(bits[(pname - GL_RED_BITS) as usize].into())
            }
            GL_ALPHA_BITS if self.visual.no_alpha => int(0),
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => {
                int(color_bits[(pname - GL_RED_BITS) as usize].into())
            }
            GL_INDEX_BITS => int(0),
            GL_DEPTH_BITS => {
                int(crate::framebuffer::depth_size(self.renderer.layout().depth_bits).into())
            }
            GL_STENCIL_BITS => int(self.renderer.layout().stencil_bits.into()),
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                int(match self.fbos.drawing_to_object() {
                    true => 0,
                    false => (self.visual.accum_bits / 4).into(),
                })
            }
            GL_RGBA_MODE => b(true),
            GL_DOUBLEBUFFER => b(self.visual.double_buffered && !self.fbos.drawing_to_object()),
            GL_FRAMEBUFFER_BINDING => int(self.fbos.draw.into()),
            GL_READ_FRAMEBUFFER_BINDING => int(self.fbos.read.into()),
            GL_RENDERBUFFER_BINDING => int(self.fbos.renderbuffer.into()),
            GL_MAX_RENDERBUFFER_SIZE => int(super::fbo::MAX_RENDERBUFFER_SIZE.into()),
            GL_MAX_COLOR_ATTACHMENTS => int(super::fbo::MAX_COLOR_ATTACHMENTS as i64),
            GL_MAX_SAMPLES => int(crate::framebuffer::Multisample::SAMPLES as i64),
            GL_INDEX_MODE | GL_STEREO => b(false),
            GL_DRAW_BUFFER => int(s.draw_buffers.first().into()),
            GL_MAX_DRAW_BUFFERS_ARB => int(super::draw::MAX_DRAW_BUFFERS as i64),
            GL_DRAW_BUFFER0_ARB..=GL_DRAW_BUFFER15_ARB => {
                let i = (pname - GL_DRAW_BUFFER0_ARB) as usize;
                match s.draw_buffers.0.get(i) {
                    Some(&b) => int(b.into()),
                    None => return bad_enum("glGet pname", pname),
                }
            }
            GL_READ_BUFFER => int(s.read_buffer.into()),
            GL_AUX_BUFFERS => int(0),
            GL_POINT_SIZE => floats(&[s.point_size]),
            GL_POINT_SIZE_MIN => floats(&[s.point.min]),
            GL_POINT_SIZE_MAX => floats(&[s.point.max]),
            GL_POINT_FADE_THRESHOLD_SIZE => floats(&[s.point.fade_threshold]),
            GL_POINT_DISTANCE_ATTENUATION => floats(&s.point.attenuation),
            // GL 2.0's, answered by Mesa whatever the version (`get_hash_params.py`:
            // NO_EXTRA); below 2.0 it cannot change.
            GL_POINT_SPRITE_COORD_ORIGIN => int(GL_UPPER_LEFT.into()),
            GL_LINE_WIDTH => floats(&[s.line_width]),
            GL_POINT_SIZE_RANGE | GL_LINE_WIDTH_RANGE => StateValue::new(Float, SMOOTH_RANGE),
            GL_ALIASED_POINT_SIZE_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => {
                StateValue::new(Float, ALIASED_RANGE)
            }
            GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => floats(&[0.125]),
            GL_PACK_SWAP_BYTES => store(&s.pack, 0),
            GL_PACK_LSB_FIRST => store(&s.pack, 1),
            GL_PACK_ROW_LENGTH => store(&s.pack, 2),
            GL_PACK_SKIP_ROWS => store(&s.pack, 3),
            GL_PACK_SKIP_PIXELS => store(&s.pack, 4),
            GL_PACK_ALIGNMENT => store(&s.pack, 5),
            GL_PACK_SKIP_IMAGES => store(&s.pack, 6),
            GL_PACK_IMAGE_HEIGHT => store(&s.pack, 7),
            GL_UNPACK_SWAP_BYTES => store(&s.unpack, 0),
            GL_UNPACK_LSB_FIRST => store(&s.unpack, 1),
            GL_UNPACK_ROW_LENGTH => store(&s.unpack, 2),
            GL_UNPACK_SKIP_ROWS => store(&s.unpack, 3),
            GL_UNPACK_SKIP_PIXELS => store(&s.unpack, 4),
            GL_UNPACK_ALIGNMENT => store(&s.unpack, 5),
            GL_UNPACK_SKIP_IMAGES => store(&s.unpack, 6),
            GL_UNPACK_IMAGE_HEIGHT => store(&s.unpack, 7),
            GL_MAX_EVAL_ORDER => int(crate::state::eval::MAX_EVAL_ORDER.into()),
            GL_MAP1_GRID_DOMAIN => floats(&s.grids.u1),
            GL_MAP1_GRID_SEGMENTS => int(s.grids.un1.into()),
            GL_MAP2_GRID_DOMAIN => {
                floats(&[s.grids.u2[0], s.grids.u2[1], s.grids.v2[0], s.grids.v2[1]])
            }
            GL_MAP2_GRID_SEGMENTS => ints(&[s.grids.un2, s.grids.vn2]),
            GL_RENDER_MODE => int(self.render.mode.into()),
            GL_NAME_STACK_DEPTH => int(self.render.select.names.len() as i64),
            GL_MAX_NAME_STACK_DEPTH => int(crate::state::feedback::MAX_NAME_STACK_DEPTH as i64),
            GL_FEEDBACK_BUFFER_SIZE => int(self.render.feedback.size as i64),
            GL_FEEDBACK_BUFFER_TYPE => int(self.render.feedback.ty.into()),
            GL_SELECTION_BUFFER_SIZE => int(self.render.select.size as i64),
            _ => return bad_enum("state", pname),
        })
    }

    /// glGetString's answer, or GL_INVALID_ENUM. GL_RENDERER and GL_VERSION carry
    /// softgl's release (the crate's version), as Mesa's carry theirs.
    pub fn string(&self, name: GLenum) -> GlResult<&'static std::ffi::CStr> {
        self.outside_begin_end()?;
        Ok(match name {
            GL_VENDOR => c"softgl",
            GL_RENDERER => RENDERER,
            GL_VERSION => VERSION,
            GL_EXTENSIONS => crate::state::extensions::names(),
            _ => return bad_enum("string name", name),
        })
    }
}

/// GL_COMPRESSED_TEXTURE_FORMATS: the S3TC formats, in Mesa's order and, as Mesa, without
/// GL_COMPRESSED_RGBA_S3TC_DXT1_EXT (its alpha makes it no general-purpose format).
const COMPRESSED_FORMATS: [GLenum; 3] = [
    GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
    GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
    GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
];
