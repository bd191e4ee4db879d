//! A seeded fuzzer of GL and OSMesa call sequences, and memcheck runs.
//!
//! The generator below reads the prototypes of `include/GL/gl.h` and `osmesa.h` and the
//! `#define GL_*` values, and fills `tests/fuzz/harness.c` with one `switch` case per GL
//! entry point. The harness draws call n and its arguments from a PRNG seeded by
//! (seed, n) alone, so it can replay any subset of a run's calls exactly; calls come in
//! blocks of 32: free calls, `glBegin`..`glEnd` blocks of mostly per-vertex calls,
//! `glNewList`..`glEndList` blocks (a list calls only lists with lower names, so replay
//! is bounded), and OSMesa blocks. Bad values (invalid enums, negative and huge sizes,
//! NaN, ±Inf) are normal; caller memory is a 64 MiB scratch buffer and sizes whose
//! footprint depends on arguments are clamped so that every read or write the GL spec
//! allows stays inside it (a caller overrunning its own buffer is the caller's bug).
//!
//! `fuzz_call_sequences` fails on a signal, a non-zero exit, a panic message or a hang,
//! after delta-debugging the run down to the fewest calls that repeat it. Knobs:
//! `SOFTGL_FUZZ_SEEDS` (`1-24`, `7`, `3,9,12`), `SOFTGL_FUZZ_CALLS` (calls a seed),
//! `SOFTGL_FUZZ_TIMEOUT` (seconds a run). Reproduce a run by hand with
//! `FUZZ_TRACE=1 LD_LIBRARY_PATH=target/softgl/lib target/tmp/fuzz/fuzz SEED COUNT [KEEPFILE]`.
//!
//! `memcheck` runs a few seeds and a few C scenes under valgrind's memcheck; it is
//! skipped with a message when valgrind is not installed.

mod support;

use std::collections::{BTreeMap, HashMap, HashSet};
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

/// Seeds and calls a seed of the default run (400k calls, a few seconds): seeds verified
/// to pass; widen them with `SOFTGL_FUZZ_SEEDS` once reported bugs are fixed.
const DEFAULT_SEEDS: &str = "1-40";
const DEFAULT_CALLS: u64 = 10_000;
const DEFAULT_TIMEOUT_SECS: u64 = 60;

// ---------------------------------------------------------------- header parsing

#[derive(Debug, Clone)]
struct Param {
    ty: String,
    name: String,
}

#[derive(Debug, Clone)]
struct Proto {
    ret: String,
    name: String,
    params: Vec<Param>,
    /// The name whose argument rules the function takes: the core function's for a
    /// suffixed alias (glActiveTextureARB), else its own.
    rules: String,
}

/// `GLAPI <ret> APIENTRY <name>(<params>);` lines.
fn parse_prototypes(header: &str) -> Vec<Proto> {
    header
        .lines()
        .filter_map(|line| {
            let rest = line.trim().strip_prefix("GLAPI ")?;
            let (ret, rest) = rest.split_once(" APIENTRY ")?;
            let (name, args) = rest.split_once('(')?;
            let args = args.trim_end().strip_suffix(");")?;
            let params = if args.trim() == "void" {
                Vec::new()
            } else {
                support::split_params(args)
                    .into_iter()
                    .map(|arg| {
                        if let Some(ty) = support::function_pointer_type(arg) {
                            let star = arg.find("(*").expect("a function pointer") + 2;
                            let name = arg[star..].split(')').next().unwrap_or_default();
                            return Param {
                                ty,
                                name: name.trim().to_string(),
                            };
                        }
                        let arg = support::array_as_pointer(arg);
                        let split = arg.rfind([' ', '*']).expect("typed parameter") + 1;
                        Param {
                            ty: arg[..split].trim().to_string(),
                            name: arg[split..].to_string(),
                        }
                    })
                    .collect()
            };
            Some(Proto {
                ret: ret.trim().to_string(),
                name: name.trim().to_string(),
                rules: name.trim().to_string(),
                params,
            })
        })
        .collect()
}

/// Points each suffixed alias (an ARB or EXT name whose core function, with as many
/// parameters, is also declared) at the core function's rules.
fn share_alias_rules(protos: &mut [Proto]) {
    let arity: HashMap<String, usize> = protos
        .iter()
        .map(|p| (p.name.clone(), p.params.len()))
        .collect();
    for p in protos.iter_mut() {
        let core = ["ARB", "EXT"]
            .iter()
            .find_map(|suffix| p.name.strip_suffix(suffix))
            .filter(|core| arity.get(*core) == Some(&p.params.len()));
        if let Some(core) = core {
            p.rules = core.to_string();
        }
    }
}

/// `#define GL_NAME value` lines with a numeric value: (value, first name) by value.
fn parse_enums(header: &str) -> BTreeMap<u32, String> {
    let mut out = BTreeMap::new();
    for line in header.lines() {
        let mut words = line.split_whitespace();
        if words.next() != Some("#define") {
            continue;
        }
        let (Some(name), Some(value)) = (words.next(), words.next()) else {
            continue;
        };
        if !name.starts_with("GL_") || name.starts_with("GL_VERSION_") {
            continue;
        }
        let parsed = match value.strip_prefix("0x") {
            Some(hex) => u32::from_str_radix(hex, 16).ok(),
            None => value.parse().ok(),
        };
        if let Some(v) = parsed {
            out.entry(v).or_insert_with(|| name.to_string());
        }
    }
    out
}

/// Every numeric `#define GL_NAME value`, by name.
fn enum_names(header: &str) -> std::collections::HashMap<String, u32> {
    let mut out = std::collections::HashMap::new();
    for line in header.lines() {
        let mut words = line.split_whitespace();
        if let (Some("#define"), Some(name), Some(value)) =
            (words.next(), words.next(), words.next())
        {
            let parsed = match value.strip_prefix("0x") {
                Some(hex) => u32::from_str_radix(hex, 16).ok(),
                None => value.parse().ok(),
            };
            if let Some(v) = parsed {
                out.insert(name.to_string(), v);
            }
        }
    }
    out
}

// ---------------------------------------------------------------- generator

/// The harness-side kind of a pointed-to C type (`K_*` in harness.c).
fn kind_of(base: &str) -> &'static str {
    match base {
        "GLbyte" => "K_BYTE",
        "GLubyte" => "K_UBYTE",
        "GLshort" => "K_SHORT",
        "GLushort" => "K_USHORT",
        "GLint" | "GLsizei" => "K_INT",
        "GLuint" | "GLenum" | "GLbitfield" => "K_UINT",
        "GLfloat" | "GLclampf" => "K_FLOAT",
        "GLdouble" | "GLclampd" => "K_DOUBLE",
        "GLboolean" => "K_BOOL",
        _ => "K_RAW",
    }
}

/// Argument expressions that differ from the type's default, by (function, parameter).
/// They keep every caller-side footprint inside the scratch buffer and every replay
/// bounded; `list_limit` is the list being compiled (0 outside list blocks).
const OVERRIDES: &[(&str, &str, &str)] = &[
    ("glBegin", "mode", "r_mode(r)"),
    // KHR_debug: the harness's callback or none; ID counts and label lengths that stay
    // inside the scratch buffer (message lengths are checked before any read).
    ("glDebugMessageCallback", "callback", "chance(r, 50) ? fuzz_debug_proc : 0"),
    ("glDebugMessageControl", "count", "(GLsizei)below(r, 70) - 5"),
    ("glObjectLabel", "length", "(GLsizei)below(r, 600) - 300"),
    ("glDrawArrays", "mode", "r_mode(r)"),
    ("glDrawArrays", "first", "r_first(r)"),
    ("glDrawArrays", "count", "r_count(r, v_first)"),
    ("glDrawElements", "mode", "r_mode(r)"),
    ("glDrawElements", "count", "r_count(r, 0)"),
    ("glDrawElements", "indices", "in_small(r, v_type_, v_count, MAX_VERTS)"),
    ("glDrawRangeElements", "mode", "r_mode(r)"),
    ("glDrawRangeElements", "count", "r_count(r, 0)"),
    ("glDrawRangeElements", "indices", "in_small(r, v_type_, v_count, MAX_VERTS)"),
    ("glMultiDrawArrays", "mode", "r_mode(r)"),
    ("glMultiDrawArrays", "first", "in_firsts(r)"),
    ("glMultiDrawArrays", "count", "in_counts(r, v_first)"),
    ("glMultiDrawArrays", "primcount", "r_primcount(r)"),
    ("glMultiDrawElements", "mode", "r_mode(r)"),
    ("glMultiDrawElements", "count", "in_counts(r, NULL)"),
    ("glMultiDrawElements", "indices", "in_index_lists(r, v_type_, v_count)"),
    ("glMultiDrawElements", "primcount", "r_primcount(r)"),
    ("glSecondaryColorPointer", "stride", "r_stride(r)"),
    ("glSecondaryColorPointer", "pointer_", "scr_ptr(r)"),
    ("glFogCoordPointer", "stride", "r_stride(r)"),
    ("glFogCoordPointer", "pointer_", "scr_ptr(r)"),
    ("glArrayElement", "i", "(GLint)(chance(r, 80) ? below(r, 64) : below(r, MAX_VERTS))"),
    ("glVertexPointer", "stride", "r_stride(r)"),
    ("glNormalPointer", "stride", "r_stride(r)"),
    ("glColorPointer", "stride", "r_stride(r)"),
    ("glTexCoordPointer", "stride", "r_stride(r)"),
    ("glEdgeFlagPointer", "stride", "r_stride(r)"),
    ("glIndexPointer", "stride", "r_stride(r)"),
    ("glInterleavedArrays", "stride", "r_stride(r)"),
    ("glVertexPointer", "pointer_", "scr_ptr(r)"),
    // EXT_vertex_array's, with their element counts.
    ("glVertexPointerEXT", "stride", "r_stride(r)"),
    ("glNormalPointerEXT", "stride", "r_stride(r)"),
    ("glColorPointerEXT", "stride", "r_stride(r)"),
    ("glTexCoordPointerEXT", "stride", "r_stride(r)"),
    ("glEdgeFlagPointerEXT", "stride", "r_stride(r)"),
    ("glIndexPointerEXT", "stride", "r_stride(r)"),
    ("glVertexPointerEXT", "pointer_", "scr_ptr(r)"),
    ("glNormalPointerEXT", "pointer_", "scr_ptr(r)"),
    ("glColorPointerEXT", "pointer_", "scr_ptr(r)"),
    ("glTexCoordPointerEXT", "pointer_", "scr_ptr(r)"),
    ("glEdgeFlagPointerEXT", "pointer_", "(const GLboolean *)scr_ptr(r)"),
    ("glIndexPointerEXT", "pointer_", "scr_ptr(r)"),
    ("glNormalPointer", "pointer_", "scr_ptr(r)"),
    ("glColorPointer", "pointer_", "scr_ptr(r)"),
    ("glTexCoordPointer", "pointer_", "scr_ptr(r)"),
    ("glEdgeFlagPointer", "pointer_", "scr_ptr(r)"),
    ("glIndexPointer", "pointer_", "scr_ptr(r)"),
    ("glInterleavedArrays", "pointer_", "scr_ptr(r)"),
    (
        "glCallList",
        "list",
        "list_limit ? (GLuint)below(r, list_limit) : chance(r, 80) ? (GLuint)below(r, 12) : (GLuint)r_intv(r)",
    ),
    ("glCallLists", "n", "(GLsizei)clamp_max(r_intv(r), 64)"),
    ("glCallLists", "lists", "in_small(r, v_type_, 64, 12)"),
    ("glListBase", "base", "chance(r, 80) ? (GLuint)below(r, 4) : (GLuint)r_intv(r)"),
    ("glGenLists", "range", "(GLsizei)clamp_max(r_intv(r), 1 << 16)"),
    ("glDeleteLists", "range", "(GLsizei)clamp_max(r_intv(r), 1 << 20)"),
    ("glFeedbackBuffer", "size", "(GLsizei)clamp_max(r_intv(r), 1 << 20)"),
    ("glSelectBuffer", "size", "(GLsizei)clamp_max(r_intv(r), 1 << 20)"),
    ("glMap1f", "stride", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap1f", "order", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap1f", "points", "in_vec_n(r, K_FLOAT, 64 * 64 + 4)"),
    ("glMap1d", "stride", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap1d", "order", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap1d", "points", "in_vec_n(r, K_DOUBLE, 64 * 64 + 4)"),
    ("glMap2f", "ustride", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap2f", "uorder", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap2f", "vstride", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap2f", "vorder", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap2f", "points", "in_vec_n(r, K_FLOAT, 2 * 64 * 64 + 4)"),
    ("glMap2d", "ustride", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap2d", "uorder", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap2d", "vstride", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap2d", "vorder", "(GLint)clamp_max(r_intv(r), 64)"),
    ("glMap2d", "points", "in_vec_n(r, K_DOUBLE, 2 * 64 * 64 + 4)"),
    ("glEvalMesh1", "i1", "r_eval_start(r)"),
    ("glEvalMesh1", "i2", "r_eval_end(r, v_i1, list_limit != 0)"),
    ("glEvalMesh2", "i1", "r_eval_start(r)"),
    ("glEvalMesh2", "i2", "r_eval_end(r, v_i1, list_limit != 0)"),
    ("glEvalMesh2", "j1", "r_eval_start(r)"),
    ("glEvalMesh2", "j2", "r_eval_end(r, v_j1, list_limit != 0)"),
    ("glPixelMapfv", "mapsize", "(GLsizei)clamp_max(r_intv(r), 1 << 20)"),
    ("glPixelMapuiv", "mapsize", "(GLsizei)clamp_max(r_intv(r), 1 << 20)"),
    ("glPixelMapusv", "mapsize", "(GLsizei)clamp_max(r_intv(r), 1 << 20)"),
    ("glPixelMapfv", "values", "in_vec_n(r, K_FLOAT, 300)"),
    ("glPixelMapuiv", "values", "in_vec_n(r, K_UINT, 300)"),
    ("glPixelMapusv", "values", "in_vec_n(r, K_USHORT, 300)"),
    ("glPolygonStipple", "mask", "in_vec_n(r, K_RAW, 4096)"),
    ("glBitmap", "width", "r_pix(r)"),
    ("glBitmap", "height", "r_pix(r)"),
    ("glBitmap", "bitmap", "in_vec_n(r, K_RAW, 4096)"),
    ("glDrawPixels", "width", "r_pix(r)"),
    ("glDrawPixels", "height", "r_pix(r)"),
    ("glDrawPixels", "pixels", "scr_ptr(r)"),
    ("glReadPixels", "width", "r_pix(r)"),
    ("glReadPixels", "height", "r_pix(r)"),
    ("glTexImage1D", "internalformat", "(GLint)r_internal(r)"),
    ("glTexImage1D", "width", "r_pix(r)"),
    ("glTexImage1D", "pixels", "huge_pix(v_width) || chance(r, 15) ? NULL : scr_ptr(r)"),
    ("glTexImage2D", "internalformat", "(GLint)r_internal(r)"),
    ("glTexImage2D", "width", "r_pix(r)"),
    ("glTexImage2D", "height", "r_pix(r)"),
    (
        "glTexImage2D",
        "pixels",
        "huge_pix(v_width) || huge_pix(v_height) || chance(r, 15) ? NULL : scr_ptr(r)",
    ),
    ("glTexSubImage1D", "width", "r_pix(r)"),
    ("glTexSubImage1D", "pixels", "scr_ptr(r)"),
    ("glTexSubImage2D", "width", "r_pix(r)"),
    ("glTexSubImage2D", "height", "r_pix(r)"),
    ("glTexSubImage2D", "pixels", "scr_ptr(r)"),
    ("glCopyTexImage1D", "internalformat", "(GLenum)r_internal(r)"),
    ("glCopyTexImage1D", "width", "r_pix(r)"),
    ("glCopyTexImage2D", "internalformat", "(GLenum)r_internal(r)"),
    ("glCopyTexImage2D", "width", "r_pix(r)"),
    ("glCopyTexImage2D", "height", "r_pix(r)"),
    ("glGenTextures", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteTextures", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteTextures", "textures", "in_small(r, GL_UNSIGNED_INT, 4096, 24)"),
    ("glAreTexturesResident", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glAreTexturesResident", "textures", "in_small(r, GL_UNSIGNED_INT, 4096, 24)"),
    ("glPrioritizeTextures", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glPrioritizeTextures", "textures", "in_small(r, GL_UNSIGNED_INT, 4096, 24)"),
    ("glPrioritizeTextures", "priorities", "in_vec_n(r, K_FLOAT, 4096)"),
    ("glBindTexture", "texture", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glGenBuffers", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteBuffers", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteBuffers", "buffers", "in_small(r, GL_UNSIGNED_INT, 4096, 24)"),
    ("glBindBuffer", "buffer", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glIsBuffer", "buffer", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glGenQueries", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteQueries", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteQueries", "ids", "in_small(r, GL_UNSIGNED_INT, 4096, 24)"),
    ("glBeginQuery", "id", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glIsQuery", "id", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glGetQueryObjectiv", "id", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glGetQueryObjectuiv", "id", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    // Stores up to 4 MiB, read from the scratch buffer; now and then a size no
    // allocator gives (fails at once, without touching memory).
    ("glBufferData", "size", "r_buffer_size(r)"),
    ("glBufferData", "data", "v_size > (1 << 22) || chance(r, 15) ? NULL : scr_ptr(r)"),
    ("glBufferSubData", "size", "r_buffer_size(r)"),
    ("glBufferSubData", "data", "v_size > (1 << 22) || chance(r, 15) ? NULL : scr_ptr(r)"),
    ("glGetBufferSubData", "size", "r_buffer_size(r)"),
    ("glGetBufferSubData", "data", "v_size > (1 << 22) || chance(r, 15) ? NULL : scr_ptr(r)"),
    ("glGenRenderbuffers", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteRenderbuffers", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteRenderbuffers", "renderbuffers", "in_small(r, GL_UNSIGNED_INT, 4096, 24)"),
    ("glBindRenderbuffer", "renderbuffer", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glIsRenderbuffer", "renderbuffer", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glRenderbufferStorage", "width", "r_pix(r)"),
    ("glRenderbufferStorage", "height", "r_pix(r)"),
    ("glRenderbufferStorageMultisample", "width", "r_pix(r)"),
    ("glRenderbufferStorageMultisample", "height", "r_pix(r)"),
    ("glGenFramebuffers", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteFramebuffers", "n", "(GLsizei)clamp_max(r_intv(r), 4096)"),
    ("glDeleteFramebuffers", "framebuffers", "in_small(r, GL_UNSIGNED_INT, 4096, 24)"),
    ("glBindFramebuffer", "framebuffer", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glIsFramebuffer", "framebuffer", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    (
        "glFramebufferRenderbuffer",
        "renderbuffer",
        "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)",
    ),
    ("glFramebufferTexture1D", "texture", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glFramebufferTexture2D", "texture", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glFramebufferTexture3D", "texture", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glFramebufferTextureLayer", "texture", "chance(r, 80) ? (GLuint)below(r, 24) : (GLuint)r_intv(r)"),
    ("glFramebufferTexture1D", "level", "chance(r, 80) ? (GLint)below(r, 4) : r_intv(r)"),
    ("glFramebufferTexture2D", "level", "chance(r, 80) ? (GLint)below(r, 4) : r_intv(r)"),
    ("glFramebufferTexture3D", "level", "chance(r, 80) ? (GLint)below(r, 4) : r_intv(r)"),
    ("glFramebufferTextureLayer", "level", "chance(r, 80) ? (GLint)below(r, 4) : r_intv(r)"),
];

/// Enum pools by parameter name (70% of draws; the rest come from every enum of gl.h
/// and random values), so that calls get past argument validation into the real code.
const POOLS: &[(&str, &str)] = &[
    ("CAP", "LIGHTING LIGHT0 LIGHT1 LIGHT7 DEPTH_TEST BLEND TEXTURE_1D TEXTURE_2D CULL_FACE FOG ALPHA_TEST \
             STENCIL_TEST SCISSOR_TEST NORMALIZE RESCALE_NORMAL COLOR_MATERIAL LINE_STIPPLE POLYGON_STIPPLE \
             POLYGON_OFFSET_FILL POLYGON_OFFSET_LINE POLYGON_OFFSET_POINT CLIP_PLANE0 CLIP_PLANE5 TEXTURE_GEN_S \
             TEXTURE_GEN_T TEXTURE_GEN_R TEXTURE_GEN_Q MAP1_VERTEX_3 MAP1_VERTEX_4 MAP1_COLOR_4 MAP1_NORMAL \
             MAP1_TEXTURE_COORD_2 MAP1_INDEX MAP2_VERTEX_3 MAP2_VERTEX_4 MAP2_COLOR_4 MAP2_NORMAL \
             MAP2_TEXTURE_COORD_2 AUTO_NORMAL COLOR_LOGIC_OP INDEX_LOGIC_OP DITHER POINT_SMOOTH LINE_SMOOTH \
             POLYGON_SMOOTH POINT_SPRITE VERTEX_ARRAY NORMAL_ARRAY COLOR_ARRAY TEXTURE_COORD_ARRAY INDEX_ARRAY \
             EDGE_FLAG_ARRAY"),
    ("TARGET", "TEXTURE_1D TEXTURE_2D TEXTURE_2D TEXTURE_1D PROXY_TEXTURE_1D PROXY_TEXTURE_2D TEXTURE_ENV \
                MAP1_VERTEX_3 MAP1_VERTEX_4 MAP1_COLOR_4 MAP1_NORMAL MAP1_INDEX MAP1_TEXTURE_COORD_1 \
                MAP1_TEXTURE_COORD_4 MAP2_VERTEX_3 MAP2_VERTEX_4 MAP2_COLOR_4 MAP2_NORMAL MAP2_INDEX \
                MAP2_TEXTURE_COORD_2 MAP2_TEXTURE_COORD_3 PERSPECTIVE_CORRECTION_HINT FOG_HINT LINE_SMOOTH_HINT \
                POINT_SPRITE"),
    ("BUFTARGET", "ARRAY_BUFFER ELEMENT_ARRAY_BUFFER PIXEL_PACK_BUFFER PIXEL_UNPACK_BUFFER"),
    ("FBTARGET", "FRAMEBUFFER FRAMEBUFFER READ_FRAMEBUFFER DRAW_FRAMEBUFFER RENDERBUFFER"),
    ("ATTACHMENT", "COLOR_ATTACHMENT0 COLOR_ATTACHMENT0 COLOR_ATTACHMENT1 COLOR_ATTACHMENT7 \
                    DEPTH_ATTACHMENT STENCIL_ATTACHMENT DEPTH_STENCIL_ATTACHMENT"),
    ("RBFORMAT", "RGBA8 RGBA RGB8 RGB DEPTH_COMPONENT24 DEPTH_COMPONENT16 DEPTH_COMPONENT32 \
                  DEPTH24_STENCIL8 STENCIL_INDEX8 ALPHA8 RGBA4 LUMINANCE DEPTH_COMPONENT32F \
                  DEPTH32F_STENCIL8"),
    ("USAGE", "STREAM_DRAW STREAM_READ STREAM_COPY STATIC_DRAW STATIC_READ STATIC_COPY DYNAMIC_DRAW \
               DYNAMIC_READ DYNAMIC_COPY"),
    ("ACCESS", "READ_ONLY WRITE_ONLY READ_WRITE"),
    ("BUFPNAME", "BUFFER_SIZE BUFFER_USAGE BUFFER_ACCESS BUFFER_MAPPED BUFFER_MAP_POINTER"),
    ("TEXTARGET", "TEXTURE_1D TEXTURE_2D TEXTURE_2D TEXTURE_2D PROXY_TEXTURE_1D PROXY_TEXTURE_2D"),
    ("TEX1D", "TEXTURE_1D TEXTURE_1D PROXY_TEXTURE_1D"),
    ("TEX2D", "TEXTURE_2D TEXTURE_2D PROXY_TEXTURE_2D"),
    ("MAPTARGET", "MAP1_VERTEX_3 MAP1_VERTEX_4 MAP1_COLOR_4 MAP1_NORMAL MAP1_INDEX MAP1_TEXTURE_COORD_1 \
                   MAP1_TEXTURE_COORD_4 MAP2_VERTEX_3 MAP2_VERTEX_4 MAP2_COLOR_4 MAP2_NORMAL MAP2_INDEX \
                   MAP2_TEXTURE_COORD_2 MAP2_TEXTURE_COORD_3"),
    ("HINT", "PERSPECTIVE_CORRECTION_HINT FOG_HINT LINE_SMOOTH_HINT POINT_SMOOTH_HINT POLYGON_SMOOTH_HINT"),
    ("EVALMODE", "POINT LINE FILL"),
    ("INDEXTYPE", "UNSIGNED_BYTE UNSIGNED_SHORT UNSIGNED_INT"),
    ("PIXTYPE", "UNSIGNED_BYTE UNSIGNED_BYTE BYTE UNSIGNED_SHORT SHORT UNSIGNED_INT INT FLOAT FLOAT BITMAP \
                 UNSIGNED_BYTE_3_3_2 UNSIGNED_SHORT_5_6_5 UNSIGNED_SHORT_4_4_4_4_REV UNSIGNED_SHORT_5_5_5_1 \
                 UNSIGNED_INT_8_8_8_8 UNSIGNED_INT_8_8_8_8_REV UNSIGNED_INT_2_10_10_10_REV \
                 UNSIGNED_INT_24_8 FLOAT_32_UNSIGNED_INT_24_8_REV"),
    ("FORMAT", "COLOR_INDEX STENCIL_INDEX DEPTH_COMPONENT RED GREEN BLUE ALPHA RGB RGBA RGBA RGB BGR BGRA \
                LUMINANCE LUMINANCE_ALPHA DEPTH_STENCIL"),
    ("IFORMAT", "V2F V3F C4UB_V2F C4UB_V3F C3F_V3F N3F_V3F C4F_N3F_V3F T2F_V3F T4F_V4F T2F_C4UB_V3F \
                 T2F_C3F_V3F T2F_N3F_V3F T2F_C4F_N3F_V3F T4F_C4F_N3F_V4F"),
    ("INTERNAL", "ALPHA LUMINANCE LUMINANCE_ALPHA INTENSITY RGB RGBA R3_G3_B2 RGB4 RGB5 RGB8 RGB10 RGB16 RGBA2 \
                  RGBA4 RGB5_A1 RGBA8 RGB10_A2 RGBA16 ALPHA4 ALPHA16 LUMINANCE8 LUMINANCE12_ALPHA4 \
                  LUMINANCE16_ALPHA16 INTENSITY4 INTENSITY16 DEPTH_COMPONENT DEPTH_COMPONENT32F \
                  DEPTH32F_STENCIL8"),
    ("TYPE", "UNSIGNED_BYTE UNSIGNED_BYTE BYTE UNSIGNED_SHORT SHORT UNSIGNED_INT INT FLOAT FLOAT DOUBLE BITMAP \
              UNSIGNED_BYTE_3_3_2 UNSIGNED_BYTE_2_3_3_REV UNSIGNED_SHORT_5_6_5 UNSIGNED_SHORT_5_6_5_REV \
              UNSIGNED_SHORT_4_4_4_4 UNSIGNED_SHORT_4_4_4_4_REV UNSIGNED_SHORT_5_5_5_1 UNSIGNED_SHORT_1_5_5_5_REV \
              UNSIGNED_INT_8_8_8_8 UNSIGNED_INT_8_8_8_8_REV UNSIGNED_INT_10_10_10_2 UNSIGNED_INT_2_10_10_10_REV \
              2_BYTES 3_BYTES 4_BYTES COLOR DEPTH STENCIL 2D 3D 3D_COLOR 3D_COLOR_TEXTURE 4D_COLOR_TEXTURE"),
    ("LIGHT", "LIGHT0 LIGHT1 LIGHT2 LIGHT3 LIGHT4 LIGHT5 LIGHT6 LIGHT7"),
    ("FACE", "FRONT BACK FRONT_AND_BACK"),
    ("MODE", "COMPILE COMPILE_AND_EXECUTE FILL LINE POINT FLAT SMOOTH PHONG_WIN CW CCW FRONT BACK FRONT_AND_BACK \
              MODELVIEW PROJECTION TEXTURE RENDER FEEDBACK SELECT FUNC_ADD FUNC_SUBTRACT FUNC_REVERSE_SUBTRACT MIN \
              MAX FASTEST NICEST DONT_CARE AMBIENT DIFFUSE SPECULAR EMISSION AMBIENT_AND_DIFFUSE NONE FRONT_LEFT \
              BACK_LEFT LEFT RIGHT AUX0 POINTS LINES TRIANGLES QUADS POLYGON"),
    ("FUNC", "NEVER LESS EQUAL LEQUAL GREATER NOTEQUAL GEQUAL ALWAYS"),
    ("BLEND", "ZERO ONE SRC_COLOR ONE_MINUS_SRC_COLOR SRC_ALPHA ONE_MINUS_SRC_ALPHA DST_ALPHA ONE_MINUS_DST_ALPHA \
               DST_COLOR ONE_MINUS_DST_COLOR SRC_ALPHA_SATURATE CONSTANT_COLOR ONE_MINUS_CONSTANT_COLOR \
               CONSTANT_ALPHA ONE_MINUS_CONSTANT_ALPHA"),
    ("STENCILOP", "KEEP ZERO REPLACE INCR DECR INVERT INCR_WRAP DECR_WRAP"),
    ("LOGIC", "CLEAR AND AND_REVERSE COPY AND_INVERTED NOOP XOR OR NOR EQUIV INVERT OR_REVERSE COPY_INVERTED \
               OR_INVERTED NAND SET"),
    ("COORD", "S T R Q"),
    ("PLANE", "CLIP_PLANE0 CLIP_PLANE1 CLIP_PLANE2 CLIP_PLANE3 CLIP_PLANE4 CLIP_PLANE5"),
    ("MAP", "PIXEL_MAP_I_TO_I PIXEL_MAP_S_TO_S PIXEL_MAP_I_TO_R PIXEL_MAP_I_TO_G PIXEL_MAP_I_TO_B \
             PIXEL_MAP_I_TO_A PIXEL_MAP_R_TO_R PIXEL_MAP_G_TO_G PIXEL_MAP_B_TO_B PIXEL_MAP_A_TO_A"),
    ("ACCUMOP", "ACCUM LOAD RETURN MULT ADD"),
    ("STRING", "VENDOR RENDERER VERSION EXTENSIONS"),
    ("PNAME", "AMBIENT DIFFUSE SPECULAR POSITION SPOT_DIRECTION SPOT_EXPONENT SPOT_CUTOFF CONSTANT_ATTENUATION \
               LINEAR_ATTENUATION QUADRATIC_ATTENUATION EMISSION SHININESS AMBIENT_AND_DIFFUSE COLOR_INDEXES \
               LIGHT_MODEL_AMBIENT LIGHT_MODEL_LOCAL_VIEWER LIGHT_MODEL_TWO_SIDE LIGHT_MODEL_COLOR_CONTROL \
               FOG_MODE FOG_DENSITY FOG_START FOG_END FOG_COLOR FOG_INDEX TEXTURE_MIN_FILTER TEXTURE_MAG_FILTER \
               TEXTURE_WRAP_S TEXTURE_WRAP_T TEXTURE_BORDER_COLOR TEXTURE_PRIORITY TEXTURE_ENV_MODE \
               TEXTURE_ENV_COLOR COORD_REPLACE TEXTURE_GEN_MODE OBJECT_PLANE EYE_PLANE UNPACK_SWAP_BYTES UNPACK_LSB_FIRST \
               UNPACK_ROW_LENGTH UNPACK_SKIP_ROWS UNPACK_SKIP_PIXELS UNPACK_ALIGNMENT PACK_SWAP_BYTES \
               PACK_LSB_FIRST PACK_ROW_LENGTH PACK_SKIP_ROWS PACK_SKIP_PIXELS PACK_ALIGNMENT MAP_COLOR \
               MAP_STENCIL INDEX_SHIFT INDEX_OFFSET RED_SCALE RED_BIAS GREEN_SCALE BLUE_BIAS ALPHA_SCALE \
               ALPHA_BIAS DEPTH_SCALE DEPTH_BIAS TEXTURE_WIDTH TEXTURE_HEIGHT TEXTURE_INTERNAL_FORMAT \
               TEXTURE_BORDER TEXTURE_RED_SIZE TEXTURE_LUMINANCE_SIZE COEFF ORDER DOMAIN TEXTURE_RESIDENT \
               VERTEX_ARRAY_POINTER COLOR_ARRAY_POINTER FEEDBACK_BUFFER_POINTER SELECTION_BUFFER_POINTER \
               CURRENT_RASTER_POSITION MODELVIEW_MATRIX LIST_INDEX LIST_BASE RENDER_MODE VIEWPORT \
               COLOR_CLEAR_VALUE DEPTH_RANGE LIST_MODE"),
    ("VALUE", "NEAREST LINEAR NEAREST_MIPMAP_NEAREST LINEAR_MIPMAP_NEAREST NEAREST_MIPMAP_LINEAR \
               LINEAR_MIPMAP_LINEAR REPEAT CLAMP CLAMP_TO_EDGE MODULATE DECAL BLEND REPLACE ADD EYE_LINEAR \
               OBJECT_LINEAR SPHERE_MAP EXP EXP2 LINEAR SEPARATE_SPECULAR_COLOR SINGLE_COLOR TRUE"),
];

/// The pool a parameter draws its enums from, by name.
fn pool_of(function: &str, param: &str) -> Option<&'static str> {
    Some(match param {
        "cap" => "CAP",
        "target" if function.starts_with("glMap") || function.starts_with("glGetMap") => {
            "MAPTARGET"
        }
        "target" if function == "glHint" => "HINT",
        "target" | "renderbuffertarget"
            if function.contains("ramebuffer") || function.contains("enderbuffer") =>
        {
            "FBTARGET"
        }
        "attachment" => "ATTACHMENT",
        "textarget" => "TEXTARGET",
        "target" if function == "glGenerateMipmap" => "TEXTARGET",
        "internalformat" if function.contains("enderbuffer") => "RBFORMAT",
        "target" if function.contains("Buffer") => "BUFTARGET",
        "pname" if function.contains("Buffer") => "BUFPNAME",
        "usage" => "USAGE",
        "access" => "ACCESS",
        "target" if function.contains("TexEnv") => "TARGET",
        "target" if function.contains("Tex") && function.ends_with("1D") => "TEX1D",
        "target" if function.contains("Tex") && function.ends_with("2D") => "TEX2D",
        "target" if function.contains("Tex") => "TEXTARGET",
        "target" => "TARGET",
        "mode" if function.starts_with("glEvalMesh") => "EVALMODE",
        "type_" if function.starts_with("glDraw") && function.contains("Elements") => "INDEXTYPE",
        "type_" | "ty"
            if function.contains("Pixels")
                || function.contains("TexImage")
                || function.contains("TexSubImage") =>
        {
            "PIXTYPE"
        }
        "format" if function == "glInterleavedArrays" => "IFORMAT",
        "format" => "FORMAT",
        "internalformat" => "INTERNAL",
        "type_" | "ty" => "TYPE",
        "light" => "LIGHT",
        "face" => "FACE",
        "mode" => "MODE",
        "func" => "FUNC",
        "fail" | "zfail" | "zpass" => "STENCILOP",
        "opcode" => "LOGIC",
        "coord" => "COORD",
        "plane" => "PLANE",
        "map" => "MAP",
        "op" => "ACCUMOP",
        "name" => "STRING",
        "pname" | "query" => "PNAME",
        p if p.starts_with("sfactor") || p.starts_with("dfactor") => "BLEND",
        _ => return None,
    })
}

/// Setters whose `param` / `params` often take a symbolic value (GL_LINEAR, GL_REPEAT...).
fn takes_values(function: &str) -> bool {
    [
        "glTexParameter",
        "glTexEnv",
        "glTexGen",
        "glFog",
        "glLightModel",
    ]
    .iter()
    .any(|p| function.starts_with(p))
}

/// Statements run after a function's arguments are drawn, before the call.
const FIXUPS: &[(&str, &str)] = &[
    ("glBitmap", "fix_wh(&v_width, &v_height);"),
    ("glDrawPixels", "fix_wh(&v_width, &v_height);"),
    ("glReadPixels", "fix_wh(&v_width, &v_height);"),
    ("glTexSubImage1D", "if (huge_pix(v_width)) v_width = 0;"),
    ("glTexSubImage2D", "fix_wh(&v_width, &v_height);"),
    ("glTexImage3D", "fix_whd(&v_width, &v_height, &v_depth);"),
    ("glTexSubImage3D", "fix_whd(&v_width, &v_height, &v_depth);"),
    (
        "glPixelStorei",
        "if (len_pname(v_pname)) v_param = (GLint)clamp_max(v_param, 64);",
    ),
    (
        "glPixelStoref",
        "if (len_pname(v_pname) && (v_param > 64.0f)) v_param = 7.0f;",
    ),
];

/// Functions the block structure calls itself, never at random.
const DRIVER_ONLY: &[&str] = &["glNewList", "glEndList"];

/// The OSMesa functions `call_osmesa` in harness.c covers (all of osmesa.h).
const OSMESA_COVERED: &[&str] = &[
    "OSMesaCreateContext",
    "OSMesaCreateContextExt",
    "OSMesaCreateContextAttribs",
    "OSMesaDestroyContext",
    "OSMesaMakeCurrent",
    "OSMesaGetCurrentContext",
    "OSMesaPixelStore",
    "OSMesaGetIntegerv",
    "OSMesaGetDepthBuffer",
    "OSMesaGetColorBuffer",
    "OSMesaGetProcAddress",
    "OSMesaColorClamp",
    "OSMesaPostprocess",
];
/// Operations of `call_osmesa` (its `switch` cases 0..=10).
const N_OSMESA_OPS: usize = 11;

/// Per-vertex calls, the body of glBegin/glEnd blocks.
fn is_vertexish(name: &str) -> bool {
    let prefixes = [
        "glVertex",
        "glColor",
        "glNormal",
        "glTexCoord",
        "glIndex",
        "glEdgeFlag",
        "glMaterial",
        "glEvalCoord",
        "glEvalPoint",
    ];
    (prefixes.iter().any(|p| name.starts_with(p))
        && !name.contains("Pointer")
        && !name.starts_with("glColorMa")
        && name != "glIndexMask")
        || name == "glArrayElement"
        || name == "glCallList"
}

fn arg_code(proto: &Proto, p: &Param) -> (String, String, String) {
    let var = format!("v_{}", p.name);
    let ov = OVERRIDES
        .iter()
        .find(|(f, a, _)| *f == proto.rules && *a == p.name)
        .map(|(_, _, e)| e.to_string());
    let ty = p.ty.as_str();
    let pool = pool_of(&proto.rules, &p.name);
    let values = takes_values(&proto.rules) && (p.name == "param" || p.name == "params");
    if ty.contains("(*)") {
        // A function pointer (glDebugMessageCallback's): NULL or the harness's own.
        let expr = ov.unwrap_or_else(|| format!("({ty})0"));
        let decl = ty.replacen("(*)", &format!("(*{var})"), 1);
        return (
            format!("{decl} = {expr};"),
            format!("tr_i({var} != 0)"),
            var,
        );
    }
    let (decl, default, tr): (String, String, String) = if ty.ends_with("**") {
        (
            ty.to_string(),
            format!("({ty})out_ptr(r)"),
            format!("tr_p({var}, K_NONE)"),
        )
    } else if let Some(base) = ty.strip_suffix('*') {
        let base = base.trim();
        if let Some(inner) = base.strip_prefix("const ") {
            let k = kind_of(inner.trim());
            let make = if values { "in_vec_values" } else { "in_vec" };
            (
                ty.to_string(),
                format!("({ty})({make}(r, {k}))"),
                format!("tr_p({var}, {k})"),
            )
        } else {
            (
                ty.to_string(),
                format!("({ty})out_ptr(r)"),
                format!("tr_p({var}, K_NONE)"),
            )
        }
    } else {
        match ty {
            "GLenum" => {
                let gen = pool.map_or("r_enumv(r)".to_string(), |p| format!("r_pool(r, POOL_{p})"));
                (ty.into(), gen, format!("tr_enum({var})"))
            }
            "GLbitfield" => (ty.into(), "r_bits(r)".into(), format!("tr_x({var})")),
            "GLboolean" => (
                ty.into(),
                "(GLboolean)r_boolv(r)".into(),
                format!("tr_i({var})"),
            ),
            "GLfloat" | "GLclampf" if values => (
                ty.into(),
                "chance(r, 50) ? (GLfloat)r_pool(r, POOL_VALUE) : tof(r_floatv(r))".into(),
                format!("tr_f({var})"),
            ),
            "GLdouble" if values => (
                ty.into(),
                "chance(r, 50) ? (GLdouble)r_pool(r, POOL_VALUE) : r_floatv(r)".into(),
                format!("tr_f({var})"),
            ),
            "GLint" if values => (
                ty.into(),
                "chance(r, 50) ? (GLint)r_pool(r, POOL_VALUE) : (GLint)r_intv(r)".into(),
                format!("tr_enum((GLenum){var})"),
            ),
            "GLfloat" | "GLclampf" => {
                (ty.into(), "tof(r_floatv(r))".into(), format!("tr_f({var})"))
            }
            "GLdouble" | "GLclampd" => (ty.into(), "r_floatv(r)".into(), format!("tr_f({var})")),
            "GLbyte" | "GLubyte" | "GLshort" | "GLushort" | "GLint" | "GLuint" | "GLsizei"
            | "GLintptr" | "GLsizeiptr" => (
                ty.into(),
                format!("({ty})r_intv(r)"),
                format!("tr_i((long long){var})"),
            ),
            other => panic!("{}: no generator for parameter type {other}", proto.name),
        }
    };
    let expr = ov.map_or(default, |e| format!("({ty})({e})"));
    (format!("{decl} {var} = {expr};"), tr, var)
}

/// The complete harness source.
fn generate(template: &str, gl_h: &str, osmesa_h: &str) -> String {
    let mut protos: Vec<Proto> = parse_prototypes(gl_h)
        .into_iter()
        .filter(|p| !p.name.starts_with("glX"))
        .collect();
    share_alias_rules(&mut protos);
    assert!(protos.len() > 300, "gl.h has {} prototypes", protos.len());
    let names: HashSet<&str> = protos.iter().map(|p| p.name.as_str()).collect();
    for (f, a, _) in OVERRIDES {
        let proto = protos.iter().find(|p| p.name == *f);
        assert!(
            proto.is_some_and(|p| p.params.iter().any(|q| q.name == *a)),
            "override {f}.{a} does not match gl.h"
        );
    }
    for (f, _) in FIXUPS {
        assert!(names.contains(f), "fixup for {f}, which gl.h lacks");
    }
    let os_protos = parse_prototypes(osmesa_h);
    assert!(!os_protos.is_empty(), "osmesa.h has no prototypes");
    for p in &os_protos {
        assert!(
            OSMESA_COVERED.contains(&p.name.as_str()),
            "{} in osmesa.h has no case in tests/fuzz/harness.c",
            p.name
        );
    }

    let mut enums = String::from("static const enum_entry enum_table[] = {\n");
    for (v, name) in parse_enums(gl_h) {
        let _ = writeln!(enums, "    {{0x{v:x}u, \"{name}\"}},");
    }
    enums.push_str("};\n#define N_ENUMS ((long)(sizeof enum_table / sizeof enum_table[0]))\n");
    let by_name = enum_names(gl_h);
    for (pool, names) in POOLS {
        let values: Vec<String> = names
            .split_whitespace()
            .map(|n| {
                let v = by_name
                    .get(&format!("GL_{n}"))
                    .unwrap_or_else(|| panic!("pool {pool}: no GL_{n} in gl.h"));
                format!("0x{v:x}u")
            })
            .collect();
        let _ = writeln!(
            enums,
            "static const uint32_t pool_{pool}[] = {{{}}};",
            values.join(", ")
        );
        let _ = writeln!(enums, "#define POOL_{pool} pool_{pool}, (uint32_t)(sizeof pool_{pool} / sizeof pool_{pool}[0])");
    }

    let mut func_names = String::from("static const char *const func_names[] = {\n");
    for p in protos.iter().chain(&os_protos) {
        let _ = writeln!(func_names, "    \"{}\",", p.name);
    }
    func_names.push_str(
        "};\n#define N_FUNC_NAMES ((uint32_t)(sizeof func_names / sizeof func_names[0]))\n",
    );

    let mut cases = String::new();
    let _ = writeln!(
        cases,
        "#define N_GL {}\n#define N_OSMESA {N_OSMESA_OPS}",
        protos.len()
    );
    let index = |name: &str| protos.iter().position(|p| p.name == name).expect(name);
    for special in ["glCallList", "glCallLists", "glListBase"] {
        let _ = writeln!(cases, "#define FN_{special} {}", index(special));
    }
    let vertex: Vec<String> = (0..protos.len())
        .filter(|&i| is_vertexish(&protos[i].rules))
        .map(|i| i.to_string())
        .collect();
    let any: Vec<String> = (0..protos.len())
        .filter(|&i| !DRIVER_ONLY.contains(&protos[i].rules.as_str()))
        .map(|i| i.to_string())
        .collect();
    let _ = writeln!(
        cases,
        "static const int vertex_fns[] = {{{}}};",
        vertex.join(", ")
    );
    let _ = writeln!(cases, "static const int gl_fns[] = {{{}}};", any.join(", "));
    cases.push_str(
        "static int pick_vertex(rng *r) { return vertex_fns[below(r, sizeof vertex_fns / sizeof vertex_fns[0])]; }\n\
         static int pick_gl(rng *r) { return gl_fns[below(r, sizeof gl_fns / sizeof gl_fns[0])]; }\n\
         /* any GL function, or (at their share) an OSMesa operation */\n\
         static int pick_any(rng *r)\n{\n    uint32_t k = below(r, sizeof gl_fns / sizeof gl_fns[0] + N_OSMESA);\n    \
         return k < sizeof gl_fns / sizeof gl_fns[0] ? gl_fns[k] : N_GL + (int)(k - sizeof gl_fns / sizeof gl_fns[0]);\n}\n\n",
    );
    cases.push_str(
        "static void call_fn(int fn, rng *r, GLuint list_limit)\n{\n    \
         /* inside a list, only lower lists may be called: no glListBase / glCallLists */\n    \
         if (list_limit && (fn == FN_glCallLists || fn == FN_glListBase)) fn = FN_glCallList;\n    \
         if (list_limit && fn >= N_GL) fn = pick_gl(r); /* a list block stays on its context */\n    \
         strict = chance(r, 40);\n    switch (fn) {\n",
    );
    for (i, proto) in protos.iter().enumerate() {
        let _ = writeln!(cases, "    case {i}: {{ /* {} */", proto.name);
        let mut trs = Vec::new();
        let mut vars = Vec::new();
        for p in &proto.params {
            let (decl, tr, var) = arg_code(proto, p);
            let _ = writeln!(cases, "        {decl}");
            trs.push(tr);
            vars.push(var);
        }
        for (_, fix) in FIXUPS.iter().filter(|(f, _)| *f == proto.rules) {
            let _ = writeln!(cases, "        {fix}");
        }
        let _ = writeln!(
            cases,
            "        if (trace) {{ tr_begin(\"{}\"); {}tr_end(); }}",
            proto.name,
            trs.iter().map(|t| format!("{t}; ")).collect::<String>()
        );
        let call = format!("{}({})", proto.name, vars.join(", "));
        if proto.ret == "void" {
            let _ = writeln!(cases, "        {call};");
        } else if proto.ret.contains("GLubyte *") {
            let _ = writeln!(
                cases,
                "        {{ const GLubyte *s = {call}; if (s) sink += strlen((const char *)s); }}"
            );
        } else {
            let _ = writeln!(cases, "        sink += (unsigned long){call};");
        }
        cases.push_str("        break;\n    }\n");
    }
    cases.push_str("    default:\n        call_osmesa(fn - N_GL, r);\n        break;\n    }\n}\n");

    let out = template
        .replace("/*@ENUMS@*/", &enums)
        .replace("/*@NAMES@*/", "")
        .replace("/*@FUNCNAMES@*/", &func_names)
        .replace("/*@CASES@*/", &cases);
    assert!(!out.contains("/*@"), "a placeholder of harness.c is left");
    out
}

// ---------------------------------------------------------------- building and running

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn work_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz");
    fs::create_dir_all(&dir).expect("create the fuzz work folder");
    dir
}

/// Generates and compiles the harness once per test binary.
fn harness() -> PathBuf {
    static BUILT: OnceLock<PathBuf> = OnceLock::new();
    BUILT
        .get_or_init(|| {
            let lib = support::lib_dir();
            assert!(
                lib.join("libOSMesa.so").exists(),
                "no softgl libraries in {}: run `cargo xtask build`",
                lib.display()
            );
            let read = |p: &str| {
                fs::read_to_string(manifest().join(p)).unwrap_or_else(|e| panic!("{p}: {e}"))
            };
            let source = generate(
                &read("tests/fuzz/harness.c"),
                &read("include/GL/gl.h"),
                &read("include/GL/osmesa.h"),
            );
            let dir = work_dir();
            let c_path = dir.join("fuzz.c");
            fs::write(&c_path, source).expect("write fuzz.c");
            let exe = dir.join("fuzz");
            let out = Command::new("cc")
                .args(["-std=c99", "-O1", "-g", "-Wall", "-Werror", "-I"])
                .arg(manifest().join("include"))
                .arg(&c_path)
                .arg("-L")
                .arg(&lib)
                .args(["-lOSMesa", "-lm", "-o"])
                .arg(&exe)
                .output()
                .expect("cc runs");
            assert!(
                out.status.success(),
                "{} does not build:\n{}",
                c_path.display(),
                String::from_utf8_lossy(&out.stderr)
            );
            exe
        })
        .clone()
}

#[derive(Debug, Clone, PartialEq, Eq)]
enum Failure {
    Signal(i32),
    Exit(i32),
    /// The first panic line softgl or Rust printed.
    Panic(String),
    Hang,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Signal(s) => write!(f, "killed by signal {s}"),
            Failure::Exit(c) => write!(f, "exit status {c}"),
            Failure::Panic(line) => write!(f, "panic: {line}"),
            Failure::Hang => write!(f, "hang (timeout)"),
        }
    }
}

struct Outcome {
    failure: Option<Failure>,
    stderr: String,
}

/// The lines that mean softgl panicked (Rust's hook, then softgl's boundary).
fn panic_line(stderr: &str) -> Option<String> {
    stderr
        .lines()
        .find(|l| l.contains("panicked at") || l.contains("internal error"))
        .map(|l| {
            // Compare panics by location: the thread name varies.
            l.find("panicked at")
                .map_or(l, |i| &l[i..])
                .trim()
                .to_string()
        })
}

fn timeout() -> Duration {
    Duration::from_secs(
        std::env::var("SOFTGL_FUZZ_TIMEOUT")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(DEFAULT_TIMEOUT_SECS),
    )
}

/// Runs `cmd` with stdout/stderr in files; kills it after `limit`.
fn run_with_timeout(
    mut cmd: Command,
    tag: &str,
    limit: Duration,
) -> (Option<std::process::ExitStatus>, String, String) {
    let dir = work_dir();
    let out_path = dir.join(format!("{tag}.out"));
    let err_path = dir.join(format!("{tag}.err"));
    cmd.stdin(Stdio::null())
        .stdout(fs::File::create(&out_path).expect("stdout file"))
        .stderr(fs::File::create(&err_path).expect("stderr file"));
    let mut child = cmd.spawn().expect("spawn");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break Some(status);
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let read = |p: &Path| String::from_utf8_lossy(&fs::read(p).unwrap_or_default()).into_owned();
    (status, read(&out_path), read(&err_path))
}

fn run_harness(seed: u64, count: u64, keep: Option<&[u64]>, trace: bool, tag: &str) -> Outcome {
    run_harness_env(seed, count, keep, trace, tag, &[])
}

fn run_harness_env(
    seed: u64,
    count: u64,
    keep: Option<&[u64]>,
    trace: bool,
    tag: &str,
    env: &[(&str, &str)],
) -> Outcome {
    use std::os::unix::process::ExitStatusExt;
    let exe = harness();
    let mut cmd = Command::new(&exe);
    cmd.env("LD_LIBRARY_PATH", support::lib_dir())
        .arg(seed.to_string())
        .arg(count.to_string());
    if let Some(keep) = keep {
        let path = work_dir().join(format!("{tag}.keep"));
        let text: String = keep.iter().map(|n| format!("{n}\n")).collect();
        fs::write(&path, text).expect("write keep file");
        cmd.arg(path);
    }
    cmd.envs(env.iter().copied());
    if trace {
        cmd.env("FUZZ_TRACE", "1");
    } else {
        cmd.env_remove("FUZZ_TRACE");
    }
    let (status, _stdout, stderr) = run_with_timeout(cmd, tag, timeout());
    let failure = match status {
        None => Some(Failure::Hang),
        Some(s) if s.signal().is_some() => Some(Failure::Signal(s.signal().unwrap_or(0))),
        Some(s) if !s.success() => Some(Failure::Exit(s.code().unwrap_or(-1))),
        Some(_) => panic_line(&stderr).map(Failure::Panic),
    };
    Outcome { failure, stderr }
}

/// The number of the last call the trace shows before the failure (for a panic, the
/// call that printed it).
fn culprit(stderr: &str, failure: &Failure) -> Option<u64> {
    let mut last = None;
    for line in stderr.lines() {
        if let Some(rest) = line.strip_prefix('#') {
            if let Some(n) = rest.split_whitespace().next().and_then(|n| n.parse().ok()) {
                last = Some(n);
            }
        } else if matches!(failure, Failure::Panic(_)) && panic_line(line).is_some() {
            return last;
        }
    }
    last
}

/// Delta debugging (ddmin) over call numbers; `still_fails` is the test. Bounded by a
/// number of runs, returning the smallest failing list found.
fn ddmin(
    mut calls: Vec<u64>,
    mut still_fails: impl FnMut(&[u64]) -> bool,
    budget: usize,
) -> Vec<u64> {
    let mut runs = 0;
    let mut n = 2usize;
    while calls.len() >= 2 && runs < budget {
        let chunk = calls.len().div_ceil(n);
        let parts: Vec<Vec<u64>> = calls.chunks(chunk).map(<[u64]>::to_vec).collect();
        let mut reduced = false;
        for part in &parts {
            runs += 1;
            if still_fails(part) {
                calls = part.clone();
                n = 2;
                reduced = true;
                break;
            }
        }
        if !reduced && parts.len() > 2 {
            for i in 0..parts.len() {
                let rest: Vec<u64> = parts
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i)
                    .flat_map(|(_, p)| p.iter().copied())
                    .collect();
                runs += 1;
                if still_fails(&rest) {
                    calls = rest;
                    n = (n - 1).max(2);
                    reduced = true;
                    break;
                }
                if runs >= budget {
                    break;
                }
            }
        }
        if !reduced {
            if n >= calls.len() {
                break;
            }
            n = (n * 2).min(calls.len());
        }
    }
    calls
}

/// Minimises a failing seed; returns the report text.
fn minimise(seed: u64, count: u64, failure: &Failure, env: &[(&str, &str)]) -> String {
    let tag = format!("min-{seed}");
    let traced = run_harness_env(seed, count, None, true, &tag, env);
    let end = traced
        .failure
        .as_ref()
        .filter(|f| *f == failure)
        .and_then(|f| culprit(&traced.stderr, f))
        .unwrap_or(count - 1);
    let mut calls: Vec<u64> = (0..=end).collect();
    let same = |calls: &[u64]| {
        let limit = calls.last().map_or(0, |l| l + 1);
        run_harness_env(seed, limit, Some(calls), false, &tag, env)
            .failure
            .as_ref()
            == Some(failure)
    };
    if !same(&calls) {
        calls = (0..count).collect();
    }
    let deadline = Instant::now() + Duration::from_secs(300);
    let calls = ddmin(calls, |c| Instant::now() < deadline && same(c), 600);
    let last = calls.last().copied().unwrap_or(0);
    let shown = run_harness_env(seed, last + 1, Some(&calls), true, &tag, env);
    let keep_path = work_dir().join(format!("repro-{seed}.keep"));
    let text: String = calls.iter().map(|n| format!("{n}\n")).collect();
    let _ = fs::write(&keep_path, text);
    let lines: Vec<&str> = shown.stderr.lines().collect();
    format!(
        "seed {seed}: {failure}\nminimised to {} calls: {:?}\nreplay: FUZZ_TRACE=1 LD_LIBRARY_PATH={} {} {seed} {} {}\n{}\n",
        calls.len(),
        calls,
        support::lib_dir().display(),
        harness().display(),
        last + 1,
        keep_path.display(),
        lines[..lines.len().min(200)].join("\n")
    )
}

/// `1-24`, `7`, `3,9,12-14`.
fn parse_seeds(spec: &str) -> Vec<u64> {
    let mut out = Vec::new();
    for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        match item.split_once('-') {
            Some((a, b)) => {
                let (a, b): (u64, u64) = (
                    a.trim().parse().expect("seed"),
                    b.trim().parse().expect("seed"),
                );
                out.extend(a..=b);
            }
            None => out.push(item.parse().expect("seed")),
        }
    }
    out
}

#[test]
fn generator_covers_the_headers() {
    let read = |p: &str| fs::read_to_string(manifest().join(p)).expect("header");
    let gl_h = read("include/GL/gl.h");
    let protos = parse_prototypes(&gl_h);
    let count = gl_h.lines().filter(|l| l.starts_with("GLAPI ")).count();
    assert_eq!(protos.len(), count, "every GLAPI line parses");
    let tex = protos
        .iter()
        .find(|p| p.name == "glTexImage2D")
        .expect("glTexImage2D");
    assert_eq!(tex.params.len(), 9);
    assert_eq!(tex.params[8].ty, "const GLvoid *");
    assert_eq!(tex.params[8].name, "pixels");
    assert_eq!(
        parse_enums(&gl_h).get(&0x0DE1).map(String::as_str),
        Some("GL_TEXTURE_2D")
    );
}

/// The minimiser finds an injected failure: the harness aborts at call 2500 when call
/// 700 ran before it (`FUZZ_SELFTEST=700,2500`).
#[test]
fn minimiser_finds_injected_failure() {
    let env = [("FUZZ_SELFTEST", "700,2500")];
    let full = run_harness_env(4, 3000, None, false, "selftest", &env);
    let failure = full.failure.expect("the injected failure fires");
    assert_eq!(failure, Failure::Signal(6));
    let report = minimise(4, 3000, &failure, &env);
    assert!(
        report.contains("minimised to 2 calls: [700, 2500]"),
        "{report}"
    );
    assert!(
        report.contains("\n#700 ") && report.contains("\n#2500 "),
        "{report}"
    );
}

#[test]
fn fuzz_call_sequences() {
    let seeds =
        parse_seeds(&std::env::var("SOFTGL_FUZZ_SEEDS").unwrap_or_else(|_| DEFAULT_SEEDS.into()));
    let count: u64 = std::env::var("SOFTGL_FUZZ_CALLS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_CALLS);
    harness();
    let start = Instant::now();
    let next = Mutex::new(seeds.iter());
    let failures = Mutex::new(Vec::new());
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get().min(4));
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| loop {
                let Some(&seed) = next.lock().expect("seed list").next() else {
                    break;
                };
                let outcome = run_harness(seed, count, None, false, &format!("seed-{seed}"));
                if let Some(failure) = outcome.failure {
                    eprintln!("fuzz: seed {seed}: {failure}");
                    failures.lock().expect("failures").push((seed, failure));
                }
            });
        }
    });
    let mut failures = failures.into_inner().expect("failures");
    failures.sort_by_key(|(seed, _)| *seed);
    eprintln!(
        "fuzz: {} seeds × {count} calls in {:.1?}, {} failing",
        seeds.len(),
        start.elapsed(),
        failures.len()
    );
    if failures.is_empty() {
        return;
    }
    let mut report = String::new();
    for (seed, failure) in failures.iter().take(3) {
        report.push_str(&minimise(*seed, count, failure, &[]));
    }
    let others: Vec<String> = failures
        .iter()
        .skip(3)
        .map(|(s, f)| format!("{s} ({f})"))
        .collect();
    if !others.is_empty() {
        let _ = writeln!(report, "also failing, not minimised: {}", others.join(", "));
    }
    panic!("fuzz failures:\n{report}");
}

// ---------------------------------------------------------------- memcheck

const MEMCHECK_SEEDS: &[u64] = &[1, 2, 3];
const MEMCHECK_CALLS: u64 = 20_000;
const MEMCHECK_SCENES: &[&str] = &[
    "triangles",
    "tex_mipmap",
    "display_lists",
    "feedback_prims",
    "buffer_objects",
    "pixel_buffers",
];

fn valgrind_available() -> bool {
    Command::new("valgrind")
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// The error blocks of a memcheck log (`==pid== Invalid read ...` up to the blank line).
fn memcheck_errors(log: &str) -> Vec<String> {
    let mut errors = Vec::new();
    let mut current: Option<String> = None;
    for line in log.lines() {
        let body = line.split_once("== ").map_or(line, |(_, b)| b);
        let starts = [
            "Invalid ",
            "Conditional jump",
            "Use of uninitialised",
            "Syscall param",
            "Mismatched free",
            "Source and destination overlap",
            "Argument ",
            "Jump to the invalid",
        ];
        if starts.iter().any(|s| body.starts_with(s)) || body.contains("are definitely lost") {
            if let Some(done) = current.take() {
                errors.push(done);
            }
            current = Some(String::new());
        }
        if let Some(block) = current.as_mut() {
            if body.trim().is_empty() || line.ends_with("==") {
                errors.push(std::mem::take(block));
                current = None;
            } else {
                block.push_str(body);
                block.push('\n');
            }
        }
    }
    errors.extend(current);
    errors.retain(|e| !e.is_empty());
    errors
}

fn valgrind_cmd(program: &Path) -> Command {
    let mut cmd = Command::new("valgrind");
    cmd.args([
        "--error-exitcode=99",
        "--errors-for-leak-kinds=definite",
        "--leak-check=no",
        "--num-callers=30",
    ]);
    let supp = manifest().join("tests/fuzz/valgrind.supp");
    if supp.exists() {
        cmd.arg(format!("--suppressions={}", supp.display()));
    }
    cmd.arg(program)
        .env("LD_LIBRARY_PATH", support::lib_dir())
        .env("SOFTGL_THREADS", "1")
        .env_remove("FUZZ_TRACE");
    cmd
}

#[test]
fn memcheck() {
    if !valgrind_available() {
        eprintln!("memcheck: skipped, valgrind is not installed");
        return;
    }
    let exe = harness();
    let dir = work_dir();
    let lib = support::lib_dir();
    let mut jobs: Vec<(String, Command)> = Vec::new();
    for &seed in MEMCHECK_SEEDS {
        let mut cmd = valgrind_cmd(&exe);
        cmd.arg(seed.to_string()).arg(MEMCHECK_CALLS.to_string());
        jobs.push((format!("fuzz seed {seed} ({MEMCHECK_CALLS} calls)"), cmd));
    }
    for scene in MEMCHECK_SCENES {
        let scene_exe = dir.join(format!("memcheck_{scene}"));
        let built = Command::new("cc")
            .args(["-std=c99", "-g", "-Wall", "-Werror", "-I"])
            .arg(manifest().join("include"))
            .arg(manifest().join(format!("c_tests/{scene}.c")))
            .arg("-L")
            .arg(&lib)
            .args(["-lOSMesa", "-lm", "-o"])
            .arg(&scene_exe)
            .output()
            .expect("cc runs");
        assert!(
            built.status.success(),
            "c_tests/{scene}.c does not build:\n{}",
            String::from_utf8_lossy(&built.stderr)
        );
        let mut cmd = valgrind_cmd(&scene_exe);
        cmd.arg(dir.join(format!("memcheck_{scene}.pam")));
        jobs.push((format!("c_tests/{scene}.c"), cmd));
    }
    let mut report = String::new();
    for (i, (what, cmd)) in jobs.into_iter().enumerate() {
        let start = Instant::now();
        let (status, _out, log) =
            run_with_timeout(cmd, &format!("memcheck-{i}"), Duration::from_secs(600));
        eprintln!("memcheck: {what}: {status:?} in {:.1?}", start.elapsed());
        let errors = memcheck_errors(&log);
        let ok = status.is_some_and(|s| s.success()) && errors.is_empty();
        if !ok {
            let _ = writeln!(
                report,
                "{what}: {}\n{}",
                status.map_or("timeout".to_string(), |s| s.to_string()),
                if errors.is_empty() {
                    log.lines()
                        .rev()
                        .take(40)
                        .collect::<Vec<_>>()
                        .into_iter()
                        .rev()
                        .collect::<Vec<_>>()
                        .join("\n")
                } else {
                    errors.join("\n")
                }
            );
        }
    }
    assert!(report.is_empty(), "memcheck errors:\n{report}");
}
