//! Generates `src/enums.rs`: every enum of the GL 1.0–1.5 features (and the extensions
//! softgl implements) with the value the Khronos registry gives it. Values are never typed
//! by hand; `cargo xtask gen` rewrites the file and a test fails when it is stale.

use std::collections::{BTreeSet, HashMap};

/// Features whose enums softgl's headers carry.
const FEATURES: &[&str] = &[
    "GL_VERSION_1_0",
    "GL_VERSION_1_1",
    "GL_VERSION_1_2",
    "GL_VERSION_1_3",
    "GL_VERSION_1_4",
    "GL_VERSION_1_5",
];

/// Extension enums softgl implements beyond the core features.
const EXTENSION_ENUMS: &[&str] = &[
    "GL_PHONG_WIN",
    // ARB_texture_rectangle (GL 3.1's names and the ARB and NV ones, which Mesa's
    // glext.h carries).
    "GL_TEXTURE_RECTANGLE",
    "GL_TEXTURE_BINDING_RECTANGLE",
    "GL_PROXY_TEXTURE_RECTANGLE",
    "GL_MAX_RECTANGLE_TEXTURE_SIZE",
    "GL_TEXTURE_RECTANGLE_ARB",
    "GL_TEXTURE_BINDING_RECTANGLE_ARB",
    "GL_PROXY_TEXTURE_RECTANGLE_ARB",
    "GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB",
    "GL_TEXTURE_RECTANGLE_NV",
    "GL_TEXTURE_BINDING_RECTANGLE_NV",
    "GL_PROXY_TEXTURE_RECTANGLE_NV",
    "GL_MAX_RECTANGLE_TEXTURE_SIZE_NV",
    "GL_PHONG_HINT_WIN",
    "GL_COMPRESSED_RGB_S3TC_DXT1_EXT",
    "GL_COMPRESSED_RGBA_S3TC_DXT1_EXT",
    "GL_COMPRESSED_RGBA_S3TC_DXT3_EXT",
    "GL_COMPRESSED_RGBA_S3TC_DXT5_EXT",
    "GL_RGB_S3TC",
    "GL_RGB4_S3TC",
    "GL_RGBA_S3TC",
    "GL_RGBA4_S3TC",
    "GL_DOT3_RGB_EXT",
    "GL_DOT3_RGBA_EXT",
    // ARB_point_sprite, and GL 2.0's names for it; Mesa answers glGet of the coordinate
    // origin (always GL_UPPER_LEFT below GL 2.0) whatever the version.
    "GL_POINT_SPRITE",
    "GL_POINT_SPRITE_ARB",
    "GL_COORD_REPLACE",
    "GL_COORD_REPLACE_ARB",
    "GL_POINT_SPRITE_COORD_ORIGIN",
    "GL_LOWER_LEFT",
    "GL_UPPER_LEFT",
    // GL 3.0's compatibility profile; Mesa answers it for EXT_secondary_color.
    "GL_CURRENT_RASTER_SECONDARY_COLOR",
    // EXT_packed_depth_stencil's; Mesa answers glGetTexLevelParameter for it in any GL.
    "GL_TEXTURE_STENCIL_SIZE",
    // EXT_packed_depth_stencil's glCopyPixels type, which Mesa takes in any GL.
    "GL_DEPTH_STENCIL_EXT",
    // EXT_vertex_array's (the core names with EXT, and its element counts).
    "GL_VERTEX_ARRAY_EXT",
    "GL_NORMAL_ARRAY_EXT",
    "GL_COLOR_ARRAY_EXT",
    "GL_INDEX_ARRAY_EXT",
    "GL_TEXTURE_COORD_ARRAY_EXT",
    "GL_EDGE_FLAG_ARRAY_EXT",
    "GL_VERTEX_ARRAY_SIZE_EXT",
    "GL_VERTEX_ARRAY_TYPE_EXT",
    "GL_VERTEX_ARRAY_STRIDE_EXT",
    "GL_VERTEX_ARRAY_COUNT_EXT",
    "GL_NORMAL_ARRAY_TYPE_EXT",
    "GL_NORMAL_ARRAY_STRIDE_EXT",
    "GL_NORMAL_ARRAY_COUNT_EXT",
    "GL_COLOR_ARRAY_SIZE_EXT",
    "GL_COLOR_ARRAY_TYPE_EXT",
    "GL_COLOR_ARRAY_STRIDE_EXT",
    "GL_COLOR_ARRAY_COUNT_EXT",
    "GL_INDEX_ARRAY_TYPE_EXT",
    "GL_INDEX_ARRAY_STRIDE_EXT",
    "GL_INDEX_ARRAY_COUNT_EXT",
    "GL_TEXTURE_COORD_ARRAY_SIZE_EXT",
    "GL_TEXTURE_COORD_ARRAY_TYPE_EXT",
    "GL_TEXTURE_COORD_ARRAY_STRIDE_EXT",
    "GL_TEXTURE_COORD_ARRAY_COUNT_EXT",
    "GL_EDGE_FLAG_ARRAY_STRIDE_EXT",
    "GL_EDGE_FLAG_ARRAY_COUNT_EXT",
    "GL_VERTEX_ARRAY_POINTER_EXT",
    "GL_NORMAL_ARRAY_POINTER_EXT",
    "GL_COLOR_ARRAY_POINTER_EXT",
    "GL_INDEX_ARRAY_POINTER_EXT",
    "GL_TEXTURE_COORD_ARRAY_POINTER_EXT",
    "GL_EDGE_FLAG_ARRAY_POINTER_EXT",
    // ARB/EXT_provoking_vertex's (GL 3.2's names and the EXT ones), for
    // `primitive::decompose`.
    "GL_PROVOKING_VERTEX",
    "GL_FIRST_VERTEX_CONVENTION",
    "GL_LAST_VERTEX_CONVENTION",
    "GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION",
    "GL_PROVOKING_VERTEX_EXT",
    "GL_FIRST_VERTEX_CONVENTION_EXT",
    "GL_LAST_VERTEX_CONVENTION_EXT",
    "GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION_EXT",
    // ARB/EXT_pixel_buffer_object's (GL 2.1's names, and the ARB and EXT ones, which
    // Mesa's glext.h carries), for `state::buffers`.
    "GL_PIXEL_PACK_BUFFER",
    "GL_PIXEL_UNPACK_BUFFER",
    "GL_PIXEL_PACK_BUFFER_BINDING",
    "GL_PIXEL_UNPACK_BUFFER_BINDING",
    "GL_PIXEL_PACK_BUFFER_ARB",
    "GL_PIXEL_UNPACK_BUFFER_ARB",
    "GL_PIXEL_PACK_BUFFER_BINDING_ARB",
    "GL_PIXEL_UNPACK_BUFFER_BINDING_ARB",
    "GL_PIXEL_PACK_BUFFER_EXT",
    "GL_PIXEL_UNPACK_BUFFER_EXT",
    "GL_PIXEL_PACK_BUFFER_BINDING_EXT",
    "GL_PIXEL_UNPACK_BUFFER_BINDING_EXT",
    // ARB_map_buffer_range's (GL 3.0's names), for `state::buffers`.
    "GL_MAP_READ_BIT",
    "GL_MAP_WRITE_BIT",
    "GL_MAP_INVALIDATE_RANGE_BIT",
    "GL_MAP_INVALIDATE_BUFFER_BIT",
    "GL_MAP_FLUSH_EXPLICIT_BIT",
    "GL_MAP_UNSYNCHRONIZED_BIT",
    "GL_BUFFER_ACCESS_FLAGS",
    "GL_BUFFER_MAP_LENGTH",
    "GL_BUFFER_MAP_OFFSET",
    // ARB_framebuffer_object's (GL 3.0's), for the framebuffer objects of `state::fbo`.
    "GL_FRAMEBUFFER",
    "GL_READ_FRAMEBUFFER",
    "GL_DRAW_FRAMEBUFFER",
    "GL_RENDERBUFFER",
    "GL_FRAMEBUFFER_BINDING",
    "GL_DRAW_FRAMEBUFFER_BINDING",
    "GL_READ_FRAMEBUFFER_BINDING",
    "GL_RENDERBUFFER_BINDING",
    "GL_MAX_RENDERBUFFER_SIZE",
    "GL_MAX_COLOR_ATTACHMENTS",
    "GL_MAX_SAMPLES",
    "GL_COLOR_ATTACHMENT0",
    "GL_COLOR_ATTACHMENT1",
    "GL_COLOR_ATTACHMENT2",
    "GL_COLOR_ATTACHMENT3",
    "GL_COLOR_ATTACHMENT4",
    "GL_COLOR_ATTACHMENT5",
    "GL_COLOR_ATTACHMENT6",
    "GL_COLOR_ATTACHMENT7",
    "GL_DEPTH_ATTACHMENT",
    "GL_STENCIL_ATTACHMENT",
    "GL_DEPTH_STENCIL_ATTACHMENT",
    "GL_FRAMEBUFFER_COMPLETE",
    "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT",
    "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT",
    "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER",
    "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER",
    "GL_FRAMEBUFFER_UNSUPPORTED",
    "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE",
    "GL_FRAMEBUFFER_UNDEFINED",
    "GL_FRAMEBUFFER_DEFAULT",
    "GL_INVALID_FRAMEBUFFER_OPERATION",
    "GL_RENDERBUFFER_WIDTH",
    "GL_RENDERBUFFER_HEIGHT",
    "GL_RENDERBUFFER_INTERNAL_FORMAT",
    "GL_RENDERBUFFER_SAMPLES",
    "GL_RENDERBUFFER_RED_SIZE",
    "GL_RENDERBUFFER_GREEN_SIZE",
    "GL_RENDERBUFFER_BLUE_SIZE",
    "GL_RENDERBUFFER_ALPHA_SIZE",
    "GL_RENDERBUFFER_DEPTH_SIZE",
    "GL_RENDERBUFFER_STENCIL_SIZE",
    "GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE",
    "GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME",
    "GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL",
    "GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE",
    "GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER",
    "GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING",
    "GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE",
    "GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE",
    "GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE",
    "GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE",
    "GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE",
    "GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE",
    "GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE",
    "GL_UNSIGNED_NORMALIZED",
    "GL_INDEX",
    "GL_STENCIL_INDEX1",
    "GL_STENCIL_INDEX4",
    "GL_STENCIL_INDEX8",
    "GL_STENCIL_INDEX16",
    "GL_DEPTH_STENCIL",
    "GL_DEPTH24_STENCIL8",
    "GL_UNSIGNED_INT_24_8",
    // KHR_debug's (GL 4.3's names), for `state::debug`; GL_CONTEXT_FLAGS carries its
    // debug bit.
    "GL_DEBUG_OUTPUT",
    "GL_DEBUG_OUTPUT_SYNCHRONOUS",
    "GL_CONTEXT_FLAGS",
    "GL_CONTEXT_FLAG_DEBUG_BIT",
    "GL_MAX_DEBUG_MESSAGE_LENGTH",
    "GL_MAX_DEBUG_LOGGED_MESSAGES",
    "GL_DEBUG_LOGGED_MESSAGES",
    "GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH",
    "GL_MAX_DEBUG_GROUP_STACK_DEPTH",
    "GL_DEBUG_GROUP_STACK_DEPTH",
    "GL_MAX_LABEL_LENGTH",
    "GL_DEBUG_CALLBACK_FUNCTION",
    "GL_DEBUG_CALLBACK_USER_PARAM",
    "GL_DEBUG_SOURCE_API",
    "GL_DEBUG_SOURCE_WINDOW_SYSTEM",
    "GL_DEBUG_SOURCE_SHADER_COMPILER",
    "GL_DEBUG_SOURCE_THIRD_PARTY",
    "GL_DEBUG_SOURCE_APPLICATION",
    "GL_DEBUG_SOURCE_OTHER",
    "GL_DEBUG_TYPE_ERROR",
    "GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR",
    "GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR",
    "GL_DEBUG_TYPE_PORTABILITY",
    "GL_DEBUG_TYPE_PERFORMANCE",
    "GL_DEBUG_TYPE_OTHER",
    "GL_DEBUG_TYPE_MARKER",
    "GL_DEBUG_TYPE_PUSH_GROUP",
    "GL_DEBUG_TYPE_POP_GROUP",
    "GL_DEBUG_SEVERITY_HIGH",
    "GL_DEBUG_SEVERITY_MEDIUM",
    "GL_DEBUG_SEVERITY_LOW",
    "GL_DEBUG_SEVERITY_NOTIFICATION",
    "GL_BUFFER",
    "GL_SHADER",
    "GL_PROGRAM",
    "GL_VERTEX_ARRAY",
    "GL_QUERY",
    "GL_PROGRAM_PIPELINE",
    "GL_TRANSFORM_FEEDBACK",
    "GL_SAMPLER",
    "GL_DISPLAY_LIST",
];

/// Enums whose C type is GLboolean rather than GLenum.
const BOOLEAN_ENUMS: &[&str] = &["GL_TRUE", "GL_FALSE"];

pub const OUTPUT: &str = "src/enums.rs";

/// The value of `name="..."`-style attribute `key` in one XML tag.
fn attribute<'a>(tag: &'a str, key: &str) -> Option<&'a str> {
    let needle = format!("{key}=\"");
    let start = tag
        .match_indices(&needle)
        .find(|(at, _)| *at == 0 || tag.as_bytes()[at - 1].is_ascii_whitespace())?
        .0
        + needle.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// Every `<enum .../>` tag inside `text`, in order.
fn enum_tags(text: &str) -> impl Iterator<Item = &str> {
    text.split("<enum ")
        .skip(1)
        .filter_map(|rest| rest.find('>').map(|end| &rest[..end]))
}

/// The file: the enums of [`FEATURES`], those of each extension in `extensions` (the
/// advertised ones, whose enums programs name by their suffixed names: GL_TEXTURE1_ARB,
/// GL_FUNC_ADD_EXT, as Mesa's headers give them), then [`EXTENSION_ENUMS`].
pub fn generate(xml: &str, extensions: &[String]) -> String {
    let mut values: HashMap<&str, &str> = HashMap::new();
    for block in xml.split("<enums ").skip(1) {
        let block = &block[..block.find("</enums>").unwrap_or(block.len())];
        for tag in enum_tags(block) {
            let api_is_gl = attribute(tag, "api").is_none_or(|api| api == "gl");
            if let (Some(name), Some(value), true) =
                (attribute(tag, "name"), attribute(tag, "value"), api_is_gl)
            {
                values.entry(name).or_insert(value);
            }
        }
    }
    let mut names: Vec<&str> = Vec::new();
    let mut seen = BTreeSet::new();
    for feature in FEATURES {
        let marker = format!("<feature api=\"gl\" name=\"{feature}\"");
        let start = xml.find(&marker).expect("feature present in gl.xml");
        let body = &xml[start..];
        let body = &body[..body.find("</feature>").expect("feature closes")];
        for tag in enum_tags(body) {
            if let Some(name) = attribute(tag, "name") {
                if seen.insert(name) {
                    names.push(name);
                }
            }
        }
    }
    for extension in extensions {
        let marker = format!("<extension name=\"{extension}\"");
        let Some(start) = xml.find(&marker) else {
            continue; // softgl's own (GL_WIN_phong_shading's are in EXTENSION_ENUMS)
        };
        let body = &xml[start..];
        let body = &body[..body.find("</extension>").expect("extension closes")];
        for require in body.split("<require").skip(1) {
            let head = &require[..require.find('>').unwrap_or(require.len())];
            // Blocks for OpenGL ES only.
            if attribute(&format!("<require{head}"), "api").is_some_and(|api| api != "gl") {
                continue;
            }
            for tag in enum_tags(require) {
                if let Some(name) = attribute(tag, "name") {
                    if seen.insert(name) {
                        names.push(name);
                    }
                }
            }
        }
    }
    names.extend(EXTENSION_ENUMS.iter().filter(|n| seen.insert(n)));
    let mut out = String::from(
        "//! GL enum values, generated by `cargo xtask gen` from the Khronos registry\n\
         //! (`gl.xml` of the `khronos_api` crate). Do not edit by hand.\n\n\
         use crate::types::{GLboolean, GLenum};\n\n",
    );
    for name in names {
        let value = values
            .get(name)
            .unwrap_or_else(|| panic!("{name} has no value in gl.xml"));
        let ty = if BOOLEAN_ENUMS.contains(&name) {
            "GLboolean"
        } else {
            "GLenum"
        };
        out.push_str(&format!("pub const {name}: {ty} = {value};\n"));
    }
    out
}

pub fn registry() -> &'static str {
    std::str::from_utf8(khronos_api::GL_XML).expect("gl.xml is UTF-8")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        let text = generate(registry(), &["GL_ARB_multitexture".to_string()]);
        assert!(text.contains("pub const GL_TRIANGLES: GLenum = 0x0004;"));
        assert!(text.contains("pub const GL_TEXTURE1_ARB: GLenum = 0x84C1;"));
        assert!(text.contains("pub const GL_TRUE: GLboolean = 1;"));
        assert!(text.contains("pub const GL_PHONG_WIN: GLenum = 0x80EA;"));
    }
}
