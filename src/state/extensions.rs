//! The extensions softgl names in GL_EXTENSIONS. Each is listed only when all of it
//! works and a C scene checks it against Mesa (named beside it), with its entry points
//! by their core names: glXGetProcAddress and OSMesaGetProcAddress hand out the core
//! function for the suffixed name (`glBlendColorEXT` is `glBlendColor`), as Mesa's
//! dispatch does for the extensions GL 1.2–1.4 made core.

use std::ffi::CString;
use std::sync::OnceLock;

pub struct Extension {
    pub name: &'static str,
    /// The suffix of its entry points' names, after the core name.
    pub suffix: &'static str,
    /// Its entry points, by their core names.
    pub commands: &'static [&'static str],
}

const fn ext(name: &'static str) -> Extension {
    Extension {
        name,
        suffix: "",
        commands: &[],
    }
}

/// In GL_EXTENSIONS order (alphabetical, as Mesa lists them by vendor then name).
pub const EXTENSIONS: &[Extension] = &[
    // khr_debug (GL_KHR_debug's debug output under its older ARB names, as Mesa's, whose
    // two extensions share one implementation).
    Extension {
        name: "GL_ARB_debug_output",
        suffix: "ARB",
        commands: &[
            "glDebugMessageCallback",
            "glDebugMessageControl",
            "glDebugMessageInsert",
            "glGetDebugMessageLog",
        ],
    },
    // depth_float (its formats, pixel type and float depth; GL 3.0's names).
    ext("GL_ARB_depth_buffer_float"),
    // tex_depth.
    ext("GL_ARB_depth_texture"),
    // draw_buffers (several colour attachments and a window's buffers, one colour
    // written to each).
    Extension {
        name: "GL_ARB_draw_buffers",
        suffix: "ARB",
        commands: &["glDrawBuffers"],
    },
    // fbo_renderbuffers, fbo_textures, fbo_blit, fbo_multisample, fbo_orientation,
    // depth_stencil_packed (GL 3.0's names: no suffix).
    ext("GL_ARB_framebuffer_object"),
    // buffer_map_range (GL 3.0's names: no suffix).
    Extension {
        name: "GL_ARB_map_buffer_range",
        suffix: "",
        commands: &["glFlushMappedBufferRange", "glMapBufferRange"],
    },
    // multisample_state (a single-sample framebuffer), fbo_multisample (coverage, alpha
    // to coverage and to one in a 4-sample one); GLX_ARB_multisample gives the configs.
    Extension {
        name: "GL_ARB_multisample",
        suffix: "ARB",
        commands: &["glSampleCoverage"],
    },
    // multitexture, multitexture_pixels (a glBitmap textured by two units at once takes
    // coordinates in Mesa that vary by row, which the spec does not give: not matched).
    Extension {
        name: "GL_ARB_multitexture",
        suffix: "ARB",
        commands: &[
            "glActiveTexture",
            "glClientActiveTexture",
            "glMultiTexCoord1d",
            "glMultiTexCoord1dv",
            "glMultiTexCoord1f",
            "glMultiTexCoord1fv",
            "glMultiTexCoord1i",
            "glMultiTexCoord1iv",
            "glMultiTexCoord1s",
            "glMultiTexCoord1sv",
            "glMultiTexCoord2d",
            "glMultiTexCoord2dv",
            "glMultiTexCoord2f",
            "glMultiTexCoord2fv",
            "glMultiTexCoord2i",
            "glMultiTexCoord2iv",
            "glMultiTexCoord2s",
            "glMultiTexCoord2sv",
            "glMultiTexCoord3d",
            "glMultiTexCoord3dv",
            "glMultiTexCoord3f",
            "glMultiTexCoord3fv",
            "glMultiTexCoord3i",
            "glMultiTexCoord3iv",
            "glMultiTexCoord3s",
            "glMultiTexCoord3sv",
            "glMultiTexCoord4d",
            "glMultiTexCoord4dv",
            "glMultiTexCoord4f",
            "glMultiTexCoord4fv",
            "glMultiTexCoord4i",
            "glMultiTexCoord4iv",
            "glMultiTexCoord4s",
            "glMultiTexCoord4sv",
        ],
    },
    // occlusion_query.
    Extension {
        name: "GL_ARB_occlusion_query",
        suffix: "ARB",
        commands: &[
            "glBeginQuery",
            "glDeleteQueries",
            "glEndQuery",
            "glGenQueries",
            "glGetQueryObjectiv",
            "glGetQueryObjectuiv",
            "glGetQueryiv",
            "glIsQuery",
        ],
    },
    // pixel_buffers.
    ext("GL_ARB_pixel_buffer_object"),
    // point_parameters.
    Extension {
        name: "GL_ARB_point_parameters",
        suffix: "ARB",
        commands: &["glPointParameterf", "glPointParameterfv"],
    },
    // point_sprite (GL_NV_point_sprite: Mesa 22.3 does not advertise it on llvmpipe).
    ext("GL_ARB_point_sprite"),
    // provoking_first (GL 3.2's names: no suffix).
    Extension {
        name: "GL_ARB_provoking_vertex",
        suffix: "",
        commands: &["glProvokingVertex"],
    },
    // tex_shadow (a 1D texture compares t, a cube map 1, as Mesa's).
    ext("GL_ARB_shadow"),
    // tex_wrap.
    ext("GL_ARB_texture_border_clamp"),
    // tex_compressed.
    Extension {
        name: "GL_ARB_texture_compression",
        suffix: "ARB",
        commands: &[
            "glCompressedTexImage1D",
            "glCompressedTexImage2D",
            "glCompressedTexImage3D",
            "glCompressedTexSubImage1D",
            "glCompressedTexSubImage2D",
            "glCompressedTexSubImage3D",
            "glGetCompressedTexImage",
        ],
    },
    // tex_cube (mipmapped cube maps: a residue in the per-pixel level of detail, whose
    // derivatives are taken from the quad's first pixel; tests/reference/pixels_off.tsv).
    ext("GL_ARB_texture_cube_map"),
    // tex_env (GL_ADD).
    ext("GL_ARB_texture_env_add"),
    // tex_combine.
    ext("GL_ARB_texture_env_combine"),
    // tex_combine (GL_TEXTUREn sources).
    ext("GL_ARB_texture_env_crossbar"),
    // tex_combine.
    ext("GL_ARB_texture_env_dot3"),
    // tex_mirrored_repeat.
    ext("GL_ARB_texture_mirrored_repeat"),
    // tex_npot, tex_wrap, tex_mirrored_repeat.
    ext("GL_ARB_texture_non_power_of_two"),
    // tex_rectangle.
    ext("GL_ARB_texture_rectangle"),
    // tex_swizzle.
    ext("GL_ARB_texture_swizzle"),
    // transpose_matrix.
    Extension {
        name: "GL_ARB_transpose_matrix",
        suffix: "ARB",
        commands: &[
            "glLoadTransposeMatrixd",
            "glLoadTransposeMatrixf",
            "glMultTransposeMatrixd",
            "glMultTransposeMatrixf",
        ],
    },
    // buffer_objects.
    Extension {
        name: "GL_ARB_vertex_buffer_object",
        suffix: "ARB",
        commands: &[
            "glBindBuffer",
            "glBufferData",
            "glBufferSubData",
            "glDeleteBuffers",
            "glGenBuffers",
            "glGetBufferParameteriv",
            "glGetBufferPointerv",
            "glGetBufferSubData",
            "glIsBuffer",
            "glMapBuffer",
            "glUnmapBuffer",
        ],
    },
    // window_pos, drawpixels.
    Extension {
        name: "GL_ARB_window_pos",
        suffix: "ARB",
        commands: &[
            "glWindowPos2d",
            "glWindowPos2dv",
            "glWindowPos2f",
            "glWindowPos2fv",
            "glWindowPos2i",
            "glWindowPos2iv",
            "glWindowPos2s",
            "glWindowPos2sv",
            "glWindowPos3d",
            "glWindowPos3dv",
            "glWindowPos3f",
            "glWindowPos3fv",
            "glWindowPos3i",
            "glWindowPos3iv",
            "glWindowPos3s",
            "glWindowPos3sv",
        ],
    },
    // draw_buffers: GL_ARB_draw_buffers under its first name.
    Extension {
        name: "GL_ATI_draw_buffers",
        suffix: "ATI",
        commands: &["glDrawBuffers"],
    },
    // drawpixels, readpixels_formats, tex_queries.
    ext("GL_EXT_bgra"),
    // blend_equations, blend_alpha.
    Extension {
        name: "GL_EXT_blend_color",
        suffix: "EXT",
        commands: &["glBlendColor"],
    },
    Extension {
        name: "GL_EXT_blend_func_separate",
        suffix: "EXT",
        commands: &["glBlendFuncSeparate"],
    },
    Extension {
        name: "GL_EXT_blend_minmax",
        suffix: "EXT",
        commands: &["glBlendEquation"],
    },
    ext("GL_EXT_blend_subtract"),
    // vertex_arrays.
    Extension {
        name: "GL_EXT_draw_range_elements",
        suffix: "EXT",
        commands: &["glDrawRangeElements"],
    },
    // fog_coord.
    Extension {
        name: "GL_EXT_fog_coord",
        suffix: "EXT",
        commands: &[
            "glFogCoordPointer",
            "glFogCoordd",
            "glFogCoorddv",
            "glFogCoordf",
            "glFogCoordfv",
        ],
    },
    // fbo_blit.
    Extension {
        name: "GL_EXT_framebuffer_blit",
        suffix: "EXT",
        commands: &["glBlitFramebuffer"],
    },
    // fbo_multisample.
    Extension {
        name: "GL_EXT_framebuffer_multisample",
        suffix: "EXT",
        commands: &["glRenderbufferStorageMultisample"],
    },
    // fbo_renderbuffers, fbo_textures (its entry points are ARB_framebuffer_object's:
    // Mesa's EXT and ARB functions differ only in core profiles, which softgl has not).
    Extension {
        name: "GL_EXT_framebuffer_object",
        suffix: "EXT",
        commands: &[
            "glBindFramebuffer",
            "glBindRenderbuffer",
            "glCheckFramebufferStatus",
            "glDeleteFramebuffers",
            "glDeleteRenderbuffers",
            "glFramebufferRenderbuffer",
            "glFramebufferTexture1D",
            "glFramebufferTexture2D",
            "glFramebufferTexture3D",
            "glGenFramebuffers",
            "glGenRenderbuffers",
            "glGenerateMipmap",
            "glGetFramebufferAttachmentParameteriv",
            "glGetRenderbufferParameteriv",
            "glIsFramebuffer",
            "glIsRenderbuffer",
            "glRenderbufferStorage",
        ],
    },
    // multi_draw.
    Extension {
        name: "GL_EXT_multi_draw_arrays",
        suffix: "EXT",
        commands: &["glMultiDrawArrays", "glMultiDrawElements"],
    },
    // depth_stencil_packed.
    ext("GL_EXT_packed_depth_stencil"),
    // drawpixels.
    ext("GL_EXT_packed_pixels"),
    // pixel_buffers.
    ext("GL_EXT_pixel_buffer_object"),
    // point_parameters.
    Extension {
        name: "GL_EXT_point_parameters",
        suffix: "EXT",
        commands: &["glPointParameterf", "glPointParameterfv"],
    },
    // provoking_first.
    Extension {
        name: "GL_EXT_provoking_vertex",
        suffix: "EXT",
        commands: &["glProvokingVertex"],
    },
    // light_normalize, light_state.
    ext("GL_EXT_rescale_normal"),
    // secondary_color.
    Extension {
        name: "GL_EXT_secondary_color",
        suffix: "EXT",
        commands: &[
            "glSecondaryColor3b",
            "glSecondaryColor3bv",
            "glSecondaryColor3d",
            "glSecondaryColor3dv",
            "glSecondaryColor3f",
            "glSecondaryColor3fv",
            "glSecondaryColor3i",
            "glSecondaryColor3iv",
            "glSecondaryColor3s",
            "glSecondaryColor3sv",
            "glSecondaryColor3ub",
            "glSecondaryColor3ubv",
            "glSecondaryColor3ui",
            "glSecondaryColor3uiv",
            "glSecondaryColor3us",
            "glSecondaryColor3usv",
            "glSecondaryColorPointer",
        ],
    },
    // light_separate_specular, tex_fog_specular.
    ext("GL_EXT_separate_specular_color"),
    // tex_shadow (the eight functions).
    ext("GL_EXT_shadow_funcs"),
    // stencil_wrap.
    ext("GL_EXT_stencil_wrap"),
    // tex_3d.
    Extension {
        name: "GL_EXT_texture3D",
        suffix: "EXT",
        commands: &["glTexImage3D", "glTexSubImage3D"],
    },
    // tex_compressed.
    ext("GL_EXT_texture_compression_s3tc"),
    // tex_cube (as GL_ARB_texture_cube_map).
    ext("GL_EXT_texture_cube_map"),
    // tex_env.
    ext("GL_EXT_texture_env_add"),
    // tex_combine.
    ext("GL_EXT_texture_env_combine"),
    // tex_combine (GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT).
    ext("GL_EXT_texture_env_dot3"),
    // tex_lod.
    ext("GL_EXT_texture_lod_bias"),
    // tex_rectangle (as GL_ARB_texture_rectangle, which Mesa also names so).
    ext("GL_EXT_texture_rectangle"),
    // tex_swizzle.
    ext("GL_EXT_texture_swizzle"),
    // vertex_arrays_ext (its pointer commands are entry points of their own, with a
    // count; the others are the core ones).
    Extension {
        name: "GL_EXT_vertex_array",
        suffix: "EXT",
        commands: &["glArrayElement", "glDrawArrays", "glGetPointerv"],
    },
    // tex_mirrored_repeat.
    ext("GL_IBM_texture_mirrored_repeat"),
    // khr_debug (desktop GL's names are unsuffixed; the KHR ones are OpenGL ES's, given
    // too, as Mesa's dispatch does).
    Extension {
        name: "GL_KHR_debug",
        suffix: "KHR",
        commands: &[
            "glDebugMessageCallback",
            "glDebugMessageControl",
            "glDebugMessageInsert",
            "glGetDebugMessageLog",
            "glGetObjectLabel",
            "glGetObjectPtrLabel",
            "glGetPointerv",
            "glObjectLabel",
            "glObjectPtrLabel",
            "glPopDebugGroup",
            "glPushDebugGroup",
        ],
    },
    // tex_rectangle (as GL_ARB_texture_rectangle, which Mesa also names so).
    ext("GL_NV_texture_rectangle"),
    // tex_compressed (GL_RGB_S3TC, GL_RGBA_S3TC and their 4-bit forms).
    ext("GL_S3_s3tc"),
    // tex_generate_mipmap.
    ext("GL_SGIS_generate_mipmap"),
    // tex_wrap.
    ext("GL_SGIS_texture_edge_clamp"),
    // tex_lod.
    ext("GL_SGIS_texture_lod"),
    // tests/phong.rs.
    ext("GL_WIN_phong_shading"),
];

/// GL_EXTENSIONS: the names, each followed by a space (as Mesa's list: programs append
/// to it or split on it).
pub fn names() -> &'static std::ffi::CStr {
    static NAMES: OnceLock<CString> = OnceLock::new();
    NAMES.get_or_init(|| {
        let list: String = EXTENSIONS.iter().map(|e| format!("{} ", e.name)).collect();
        CString::new(list).expect("no NUL in a name")
    })
}

/// The core entry point a suffixed extension name stands for, if an advertised
/// extension has it.
pub fn core_name(name: &str) -> Option<&'static str> {
    EXTENSIONS.iter().find_map(|e| {
        let stem = name
            .strip_suffix(e.suffix)
            .filter(|_| !e.suffix.is_empty())?;
        e.commands.iter().copied().find(|&c| c == stem)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suffixed_names_map_to_the_core_ones() {
        assert_eq!(core_name("glBlendColorEXT"), Some("glBlendColor"));
        assert_eq!(core_name("glWindowPos3fvARB"), Some("glWindowPos3fv"));
        assert_eq!(core_name("glBlendColor"), None, "core names are exported");
        assert_eq!(core_name("glWindowPos3fEXT"), None, "the wrong suffix");
        assert_eq!(core_name("glTexImage3DEXT"), Some("glTexImage3D"));
        assert_eq!(core_name("glMapBufferARB"), Some("glMapBuffer"));
        assert_eq!(
            core_name("glCompressedTexImage2DARB"),
            Some("glCompressedTexImage2D")
        );
        assert_eq!(core_name("glMultiTexCoord2fARB"), Some("glMultiTexCoord2f"));
        assert_eq!(core_name("glColorTableEXT"), None, "not advertised");
        assert_eq!(core_name("glBeginQueryARB"), Some("glBeginQuery"));
        assert_eq!(
            core_name("glPointParameterfvEXT"),
            Some("glPointParameterfv")
        );
        assert_eq!(core_name("glPointParameteriARB"), None, "GL 1.4 only");
        assert_eq!(
            core_name("glSecondaryColor3ubvEXT"),
            Some("glSecondaryColor3ubv")
        );
        assert_eq!(core_name("glFogCoordPointerEXT"), Some("glFogCoordPointer"));
        assert_eq!(
            core_name("glMultiDrawElementsEXT"),
            Some("glMultiDrawElements")
        );
        assert_eq!(
            core_name("glDebugMessageCallbackKHR"),
            Some("glDebugMessageCallback")
        );
        assert_eq!(
            core_name("glGetDebugMessageLogARB"),
            Some("glGetDebugMessageLog")
        );
        assert_eq!(
            core_name("glPushDebugGroupARB"),
            None,
            "not ARB_debug_output's"
        );
    }

    #[test]
    fn the_list_is_sorted_and_each_name_once() {
        let listed: Vec<&str> = EXTENSIONS.iter().map(|e| e.name).collect();
        let mut sorted = listed.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(listed, sorted);
        let text = names().to_str().unwrap();
        assert!(text.ends_with("GL_WIN_phong_shading "));
        assert_eq!(
            text.split(' ').filter(|n| !n.is_empty()).count(),
            EXTENSIONS.len()
        );
    }
}
