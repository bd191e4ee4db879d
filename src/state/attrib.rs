//! glPushAttrib / glPopAttrib: a stack of saved server state. A push saves the whole
//! `State` (cheap next to a frame) with its mask; a pop copies back only the groups the
//! mask names, each group's enables included (GL 1.5 table 6.3–6.x "attribute" column).

use super::caps::UNIT_CAPABILITIES;
use super::{Context, GlError, GlResult, State};
use crate::enums::*;
use crate::types::GLbitfield;

/// GL_MAX_ATTRIB_STACK_DEPTH.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// Capabilities each attribute group saves besides GL_ENABLE_BIT.
const GROUP_CAPS: &[(GLbitfield, &[u32])] = &[
    (GL_POINT_BIT, &[GL_POINT_SMOOTH, GL_POINT_SPRITE]),
    (GL_LINE_BIT, &[GL_LINE_SMOOTH, GL_LINE_STIPPLE]),
    (
        GL_POLYGON_BIT,
        &[
            GL_CULL_FACE,
            GL_POLYGON_SMOOTH,
            GL_POLYGON_STIPPLE,
            GL_POLYGON_OFFSET_FILL,
            GL_POLYGON_OFFSET_LINE,
            GL_POLYGON_OFFSET_POINT,
        ],
    ),
    (
        GL_LIGHTING_BIT,
        &[
            GL_LIGHTING,
            GL_COLOR_MATERIAL,
            GL_LIGHT0,
            GL_LIGHT1,
            GL_LIGHT2,
            GL_LIGHT3,
            GL_LIGHT4,
            GL_LIGHT5,
            GL_LIGHT6,
            GL_LIGHT7,
        ],
    ),
    (GL_FOG_BIT, &[GL_FOG]),
    (GL_DEPTH_BUFFER_BIT, &[GL_DEPTH_TEST]),
    (GL_STENCIL_BUFFER_BIT, &[GL_STENCIL_TEST]),
    (
        GL_TRANSFORM_BIT,
        &[
            GL_NORMALIZE,
            GL_RESCALE_NORMAL,
            GL_CLIP_PLANE0,
            GL_CLIP_PLANE1,
            GL_CLIP_PLANE2,
            GL_CLIP_PLANE3,
            GL_CLIP_PLANE4,
            GL_CLIP_PLANE5,
            GL_CLIP_PLANE0 + 6,
            GL_CLIP_PLANE0 + 7,
        ],
    ),
    (
        GL_COLOR_BUFFER_BIT,
        &[
            GL_ALPHA_TEST,
            GL_BLEND,
            GL_DITHER,
            GL_COLOR_LOGIC_OP,
            GL_INDEX_LOGIC_OP,
        ],
    ),
    (GL_SCISSOR_BIT, &[GL_SCISSOR_TEST]),
    (
        GL_EVAL_BIT,
        &[
            GL_AUTO_NORMAL,
            GL_MAP1_COLOR_4,
            GL_MAP1_INDEX,
            GL_MAP1_NORMAL,
            GL_MAP1_TEXTURE_COORD_1,
            GL_MAP1_TEXTURE_COORD_2,
            GL_MAP1_TEXTURE_COORD_3,
            GL_MAP1_TEXTURE_COORD_4,
            GL_MAP1_VERTEX_3,
            GL_MAP1_VERTEX_4,
            GL_MAP2_COLOR_4,
            GL_MAP2_INDEX,
            GL_MAP2_NORMAL,
            GL_MAP2_TEXTURE_COORD_1,
            GL_MAP2_TEXTURE_COORD_2,
            GL_MAP2_TEXTURE_COORD_3,
            GL_MAP2_TEXTURE_COORD_4,
            GL_MAP2_VERTEX_3,
            GL_MAP2_VERTEX_4,
        ],
    ),
    // Every texture unit's enables, the cube map's among them.
    (GL_TEXTURE_BIT, &UNIT_CAPABILITIES),
    (
        GL_MULTISAMPLE_BIT,
        &[
            GL_MULTISAMPLE,
            GL_SAMPLE_ALPHA_TO_COVERAGE,
            GL_SAMPLE_ALPHA_TO_ONE,
            GL_SAMPLE_COVERAGE,
        ],
    ),
];

/// Copies the state of the groups in `mask` from `saved` into `state`.
fn restore(state: &mut State, saved: &State, mask: GLbitfield) {
    let on = |bit: GLbitfield| mask & bit != 0;
    if on(GL_ENABLE_BIT) {
        // Mesa 22.3 saves GL_COLOR_SUM with neither group: glPopAttrib leaves it as it
        // is (measured: GL_ENABLE_BIT and GL_FOG_BIT, on and off; secondary_color).
        let color_sum = state.caps.on(GL_COLOR_SUM);
        state.caps = saved.caps;
        state.caps.set_in(0, GL_COLOR_SUM, color_sum);
    }
    for (bit, caps) in GROUP_CAPS {
        if on(*bit) {
            for &cap in *caps {
                // A texture unit's capabilities are restored in every unit.
                let units = if UNIT_CAPABILITIES.contains(&cap) {
                    super::texture::UNITS
                } else {
                    1
                };
                for unit in 0..units {
                    state.caps.set_in(unit, cap, saved.caps.on_in(unit, cap));
                }
            }
        }
    }
    if on(GL_CURRENT_BIT) {
        // The raster position group; the zoom belongs to GL_PIXEL_MODE_BIT (below).
        let zoom = state.raster.zoom;
        state.current = saved.current;
        state.raster = saved.raster.clone();
        state.raster.zoom = zoom;
    }
    if on(GL_POINT_BIT) {
        state.point_size = saved.point_size;
        state.point = saved.point;
    }
    if on(GL_LINE_BIT) {
        state.line_width = saved.line_width;
        state.line_stipple = saved.line_stipple;
    }
    if on(GL_POLYGON_STIPPLE_BIT) {
        state.polygon_stipple = saved.polygon_stipple;
    }
    if on(GL_POLYGON_BIT) {
        state.cull_face = saved.cull_face;
        state.front_face = saved.front_face;
        state.polygon_mode = saved.polygon_mode;
        state.polygon_offset = saved.polygon_offset;
    }
    if on(GL_LIGHTING_BIT) {
        state.shade_model = saved.shade_model;
        state.lights = saved.lights;
        state.materials = saved.materials;
        state.light_model = saved.light_model;
        state.color_material = saved.color_material;
    }
    if on(GL_DEPTH_BUFFER_BIT) {
        state.depth_func = saved.depth_func;
        state.clear_depth = saved.clear_depth;
        state.depth_mask = saved.depth_mask;
    }
    if on(GL_STENCIL_BUFFER_BIT) {
        state.stencil = saved.stencil;
        state.stencil_reference = saved.stencil_reference;
        state.clear_stencil = saved.clear_stencil;
    }
    if on(GL_VIEWPORT_BIT) {
        state.viewport = saved.viewport;
        state.depth_range = saved.depth_range;
    }
    if on(GL_TRANSFORM_BIT) {
        state.matrix_mode = saved.matrix_mode;
        state.clip_planes = saved.clip_planes;
    }
    if on(GL_COLOR_BUFFER_BIT) {
        state.clear_color = saved.clear_color;
        state.color_mask = saved.color_mask;
        state.color_ops = saved.color_ops;
    }
    if on(GL_FOG_BIT) {
        // Mesa 22.3 does not restore GL_FOG_COORD_SRC (measured: fog_coord).
        let coord_source = state.fog.coord_source;
        state.fog = saved.fog;
        state.fog.coord_source = coord_source;
    }
    if on(GL_HINT_BIT) {
        state.hints = saved.hints;
    }
    if on(GL_SCISSOR_BIT) {
        state.scissor = saved.scissor;
    }
    if on(GL_EVAL_BIT) {
        state.grids = saved.grids;
    }
    if on(GL_PIXEL_MODE_BIT) {
        state.raster.zoom = saved.raster.zoom;
        state.read_buffer = saved.read_buffer;
        // The pixel maps are not part of the group (GL 1.5 table 6.17; Mesa keeps them
        // apart from ctx->Pixel too).
        let maps = std::mem::take(&mut state.pixel_transfer.maps);
        state.pixel_transfer = crate::pixels::transfer::PixelTransfer {
            maps,
            ..saved.pixel_transfer.clone()
        };
    }
    if on(GL_ACCUM_BUFFER_BIT) {
        state.accum_clear = saved.accum_clear;
    }
    if on(GL_MULTISAMPLE_BIT) {
        state.sample_coverage = saved.sample_coverage;
    }
}

impl Context {
    pub fn push_attrib(&mut self, mask: GLbitfield) -> GlResult {
        self.outside_begin_end()?;
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GlError::new(GL_STACK_OVERFLOW, "attribute stack is full"));
        }
        let list_base = self.lists.base;
        let mut saved = Box::new(self.state.clone());
        if mask & GL_TEXTURE_BIT != 0 {
            // The bound objects' parameters belong to the group too, in every unit.
            for unit in 0..super::texture::UNITS {
                saved.texture.units[unit].saved_params = Some(self.bound_texture_params(unit));
            }
        }
        self.attrib_stack.push((mask, saved, list_base));
        Ok(())
    }

    pub fn pop_attrib(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some((mask, saved, list_base)) = self.attrib_stack.pop() else {
            return Err(GlError::new(GL_STACK_UNDERFLOW, "attribute stack is empty"));
        };
        restore(&mut self.state, &saved, mask);
        self.select_draw_buffer();
        if mask & GL_TEXTURE_BIT != 0 {
            self.restore_texture_state(&saved.texture);
        }
        if mask & GL_LIST_BIT != 0 {
            self.lists.base = list_base;
        }
        let popped = saved.draw_buffers;
        if mask & GL_COLOR_BUFFER_BIT != 0 && popped != self.state.draw_buffers {
            // Through the commands, as Mesa's: a buffer the framebuffer bound now lacks
            // (GL_FRONT pushed, popped with an object bound) is their error. glDrawBuffer
            // unless more than the first is named (GL_FRONT is not glDrawBuffers').
            return match popped.0[1..].iter().any(|&b| b != GL_NONE) {
                true => self.draw_buffers(popped.0.len() as i32, &popped.0),
                false => self.draw_buffer(popped.first()),
            };
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    #[test]
    fn pop_restores_only_the_pushed_groups() {
        let mut c = Context::new(Visual::default());
        c.push_attrib(GL_DEPTH_BUFFER_BIT | GL_VIEWPORT_BIT)
            .unwrap();
        c.enable(GL_DEPTH_TEST, true).unwrap();
        c.enable(GL_BLEND, true).unwrap();
        c.depth_func(GL_GREATER).unwrap();
        c.viewport(1, 2, 3, 4).unwrap();
        c.clear_color([1.0; 4]).unwrap();
        c.pop_attrib().unwrap();
        assert!(
            !c.state.caps.on(GL_DEPTH_TEST),
            "depth group restores its enable"
        );
        assert!(
            c.state.caps.on(GL_BLEND),
            "blend is not in the pushed groups"
        );
        assert_eq!(c.state.depth_func.to_gl(), GL_LESS);
        assert_eq!(c.state.viewport, [0, 0, 0, 0]);
        assert_eq!(c.state.clear_color, [1.0; 4]);
        assert_eq!(c.pop_attrib().unwrap_err().code, GL_STACK_UNDERFLOW);
    }
}
