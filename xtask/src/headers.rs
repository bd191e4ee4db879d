//! Generates the committed C headers `include/GL/gl.h`, `include/GL/osmesa.h` and
//! `include/GL/glx.h` from the Rust exports. cbindgen reads the sources and renders the items (typedefs of the aliases
//! in `src/types.rs`, every `pub const`, every `#[no_mangle] extern "C"` function); this
//! module then lays its lines out the way Mesa's headers do, which cbindgen alone cannot:
//!
//! - prototypes read `GLAPI <ret> APIENTRY <name>(...);` (GLAPI and APIENTRY defined as
//!   Mesa's gl.h defines them: default visibility, empty calling convention on Linux);
//! - typedefs use Mesa's C types (`unsigned int`, `signed char`), not `<stdint.h>` ones,
//!   so a program that mixes softgl's and Mesa's headers sees the very same types;
//! - enum values keep the spelling of the Rust source, i.e. of the Khronos registry
//!   (`0x0004`, not cbindgen's `4`), so `<GL/glext.h>` redefines them identically;
//! - `GL_VERSION_1_x` is defined only when every command of GL 1.0 ..= 1.x is exported
//!   (programs test it to decide what they may call);
//! - only `GL_*` (gl.h), `OSMESA_*` (osmesa.h) and `GLX_*` (glx.h, from the `pub`
//!   constants of `libs/gl/src/glx/consts.rs`) constants are published;
//! - glx.h takes the Xlib types from `<X11/Xlib.h>` / `<X11/Xutil.h>` and, as Mesa's does,
//!   ends by including the system's `<GL/glxext.h>` (when present) for the extension
//!   constants and `PFNGLX...PROC` types.
//!
//! Sources are read from the work tree, except the generated ones (`src/enums.rs`,
//! `src/abi/immediate.rs`), whose fresh text is passed in so one `cargo xtask gen` is
//! enough. Any cbindgen output this module does not recognise is an error, not a guess.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

pub const GL_H: &str = "include/GL/gl.h";
pub const OSMESA_H: &str = "include/GL/osmesa.h";
pub const GLX_H: &str = "include/GL/glx.h";

/// Types glx.h takes from Xlib's headers, and Rust-side aliases that are not part of C.
const GLX_EXCLUDED_TYPES: &[&str] = &[
    "Display",
    "XVisualInfo",
    "Bool",
    "XID",
    "Window",
    "Pixmap",
    "Font",
    "Config",
    "GlxContext",
];

/// The typedefs Mesa's gl.h always declares; the other aliases of `src/types.rs`
/// (GLintptr, GLsizeiptr, ...) appear only when an exported function uses them, because
/// `<GL/glext.h>` declares those itself unless GL_VERSION_1_5 is defined.
const MESA_GL_H_TYPES: &[&str] = &[
    "GLenum",
    "GLboolean",
    "GLbitfield",
    "GLvoid",
    "GLbyte",
    "GLshort",
    "GLint",
    "GLubyte",
    "GLushort",
    "GLuint",
    "GLsizei",
    "GLfloat",
    "GLclampf",
    "GLdouble",
    "GLclampd",
];

/// The OSMesa API version of Mesa 22.3's `<GL/osmesa.h>`, whose signatures softgl keeps.
const OSMESA_VERSION: (u32, u32, u32) = (11, 2, 0);

/// GL versions whose `GL_VERSION_1_x` macro the header may define, oldest first.
const GL_VERSIONS: &[&str] = &[
    "GL_VERSION_1_0",
    "GL_VERSION_1_1",
    "GL_VERSION_1_2",
    "GL_VERSION_1_3",
    "GL_VERSION_1_4",
    "GL_VERSION_1_5",
];

/// Both headers, freshly generated. `generated` holds (path, contents) of the generated
/// Rust sources, which take precedence over the copies in the work tree.
pub fn generate(root: &Path, generated: &[(&str, String)]) -> Vec<(&'static str, String)> {
    let sources = Sources { root, generated };
    vec![
        (GL_H, gl_h(&sources, super::enums::registry())),
        (OSMESA_H, osmesa_h(&sources)),
        (GLX_H, glx_h(&sources)),
    ]
}

/// Source files by path relative to the project root, read from `generated` first.
struct Sources<'a> {
    root: &'a Path,
    generated: &'a [(&'a str, String)],
}

impl Sources<'_> {
    fn read(&self, path: &str) -> String {
        if let Some((_, text)) = self.generated.iter().find(|(p, _)| *p == path) {
            return text.clone();
        }
        let full = self.root.join(path);
        std::fs::read_to_string(&full)
            .unwrap_or_else(|e| panic!("headers: cannot read {}: {e}", full.display()))
    }

    /// Every `.rs` file under folder `dir` (relative), sorted.
    fn rust_files_under(&self, dir: &str) -> Vec<String> {
        fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
            let full = root.join(dir);
            let entries = std::fs::read_dir(&full)
                .unwrap_or_else(|e| panic!("headers: cannot list {}: {e}", full.display()));
            for entry in entries.flatten() {
                let path = dir.join(entry.file_name());
                if entry.file_type().is_ok_and(|t| t.is_dir()) {
                    walk(root, &path, out);
                } else if path.extension().is_some_and(|e| e == "rs") {
                    out.push(path.to_string_lossy().into_owned());
                }
            }
        }
        let mut out = Vec::new();
        walk(self.root, Path::new(dir), &mut out);
        let prefix = format!("{dir}/");
        out.extend(
            self.generated
                .iter()
                .map(|(p, _)| p.to_string())
                .filter(|p| p.starts_with(&prefix)),
        );
        out.sort();
        out.dedup();
        out
    }

    /// Copies `files` into a fresh temporary tree (so cbindgen, which reads files, sees
    /// the generated sources' new text) and returns it with the files' new paths.
    fn stage(&self, files: &[String]) -> (tempfile::TempDir, Vec<PathBuf>) {
        let dir = tempfile::Builder::new()
            .prefix("softgl-headers")
            .tempdir()
            .expect("headers: cannot create a temporary folder");
        let mut paths = Vec::new();
        for file in files {
            let target = dir.path().join(file);
            std::fs::create_dir_all(target.parent().expect("a file has a folder"))
                .and_then(|_| std::fs::write(&target, self.read(file)))
                .unwrap_or_else(|e| panic!("headers: cannot stage {file}: {e}"));
            paths.push(target);
        }
        (dir, paths)
    }
}

/// What one header is made of and how its items are laid out.
struct Spec<'a> {
    /// Files whose items cbindgen renders; a `mod.rs` brings its submodules along.
    roots: Vec<String>,
    /// Further files that must exist for the roots' `mod` declarations.
    others: Vec<String>,
    /// Type aliases (name → Rust type) whose typedefs are written with Mesa's C types.
    aliases: Vec<(String, String)>,
    /// Typedefs to emit even when no function uses them.
    include_types: &'a [&'a str],
    /// Type names declared by another header (not emitted here).
    exclude_types: Vec<String>,
    /// Only constants with this prefix are published.
    constant_prefix: &'a str,
    /// Function-pointer typedefs written unprototyped, `(*T)()`, as Mesa does.
    unprototyped: &'a [&'a str],
}

/// The parts of one header, each line final.
#[derive(Debug, Default)]
struct Items {
    typedefs: Vec<String>,
    constants: Vec<(String, String)>,
    /// (name, full prototype line)
    functions: Vec<(String, String)>,
}

fn render(sources: &Sources, spec: &Spec) -> Items {
    let all: Vec<String> = spec.roots.iter().chain(&spec.others).cloned().collect();
    let (_dir, staged) = sources.stage(&all);
    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        style: cbindgen::Style::Tag,
        no_includes: true,
        cpp_compat: false,
        documentation: false,
        usize_is_size_t: true,
        ..Default::default()
    };
    config.function.prefix = Some("GLAPI".to_string());
    config.function.args = cbindgen::Layout::Horizontal;
    config.export.include = spec.include_types.iter().map(|s| s.to_string()).collect();
    config.export.exclude = spec.exclude_types.clone();
    let mut builder = cbindgen::Builder::new().with_config(config);
    for path in &staged[..spec.roots.len()] {
        builder = builder.with_src(path);
    }
    let bindings = builder
        .generate()
        .unwrap_or_else(|e| panic!("headers: cbindgen failed: {e}"));
    let mut raw = Vec::new();
    bindings.write(&mut raw);
    let raw = String::from_utf8(raw).expect("cbindgen writes UTF-8");

    let mut literals = HashMap::new();
    for file in &all {
        collect_literals(&syn_file(file, &sources.read(file)).items, &mut literals);
    }
    let aliases: HashMap<&str, &str> = spec
        .aliases
        .iter()
        .map(|(n, t)| (n.as_str(), t.as_str()))
        .collect();

    let mut items = Items::default();
    let mut alias_typedefs = HashMap::new();
    for line in raw.lines().map(str::trim_end).filter(|l| !l.is_empty()) {
        if let Some(rest) = line.strip_prefix("#define ") {
            let (name, value) = rest.split_once(' ').unwrap_or((rest, ""));
            if name.starts_with(spec.constant_prefix) {
                let value = literals.get(name).cloned().unwrap_or(value.to_string());
                items.constants.push((name.to_string(), value));
            }
        } else if line.starts_with("GLAPI ") && line.ends_with(");") {
            let name = function_name(line);
            let line = as_mesa_arrays(line, name);
            items
                .functions
                .push((name.to_string(), with_apientry(&line, name)));
        } else if let Some(body) = line.strip_prefix("typedef ") {
            let name = body.trim_end_matches(';').rsplit(' ').next().unwrap_or("");
            if let Some(mut rust) = aliases.get(name).copied() {
                // An alias of an alias (`GLclampf = GLfloat`) takes the final type.
                while let Some(next) = aliases.get(rust) {
                    rust = next;
                }
                let c = c_type(rust).unwrap_or_else(|| {
                    panic!("headers: no C type for `{rust}` (alias {name}); extend c_type()")
                });
                alias_typedefs.insert(name.to_string(), format!("typedef {c} {name};"));
            } else {
                items.typedefs.push(unprototype(line, spec.unprototyped));
            }
        } else if line.starts_with("struct ") && line.ends_with(';') {
            // Opaque struct: forward declaration before the typedef that points to it.
            items.typedefs.push(line.to_string());
        } else {
            panic!("headers: unexpected cbindgen output line {line:?}; extend headers.rs");
        }
    }
    // Aliases first, in the order of src/types.rs (they are primitives: no dependencies).
    let mut typedefs: Vec<String> = spec
        .aliases
        .iter()
        .filter_map(|(name, _)| alias_typedefs.remove(name))
        .collect();
    typedefs.append(&mut items.typedefs);
    items.typedefs = typedefs;
    check_portable(&items);
    items
}

fn syn_file(path: &str, text: &str) -> syn::File {
    syn::parse_file(text).unwrap_or_else(|e| panic!("headers: cannot parse {path}: {e}"))
}

/// `pub const` items whose value is a plain integer literal, with the literal as written.
fn collect_literals(items: &[syn::Item], out: &mut HashMap<String, String>) {
    for item in items {
        match item {
            syn::Item::Const(c) => {
                if let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Int(int),
                    ..
                }) = &*c.expr
                {
                    if int.suffix().is_empty() {
                        out.insert(c.ident.to_string(), int.to_string());
                    }
                }
            }
            syn::Item::Mod(m) => {
                if let Some((_, inner)) = &m.content {
                    collect_literals(inner, out);
                }
            }
            _ => {}
        }
    }
}

/// `pub type NAME = TYPE;` aliases of a file, in order, with TYPE's last path segment.
fn type_aliases(path: &str, text: &str) -> Vec<(String, String)> {
    syn_file(path, text)
        .items
        .iter()
        .filter_map(|item| match item {
            syn::Item::Type(t) => match &*t.ty {
                syn::Type::Path(p) => {
                    let last = p.path.segments.last()?;
                    Some((t.ident.to_string(), last.ident.to_string()))
                }
                _ => None,
            },
            _ => None,
        })
        .collect()
}

/// Mesa's C type for a Rust primitive (Linux, LP64 and ILP32 alike).
fn c_type(rust: &str) -> Option<&'static str> {
    Some(match rust {
        "u8" | "c_uchar" => "unsigned char",
        "i8" | "c_schar" => "signed char",
        "c_char" => "char",
        "u16" | "c_ushort" => "unsigned short",
        "i16" | "c_short" => "short",
        "u32" | "c_uint" => "unsigned int",
        "i32" | "c_int" => "int",
        "f32" | "c_float" => "float",
        "f64" | "c_double" => "double",
        "c_void" => "void",
        // GLintptr and GLsizeiptr: khrplatform.h's signed long int, as in glext.h.
        "isize" => "long",
        "usize" => "size_t",
        _ => return None,
    })
}

/// The function name of a one-line prototype: the identifier before the first '('.
fn function_name(line: &str) -> &str {
    let open = line.find('(').expect("a prototype has a parameter list");
    let start = line[..open]
        .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .map_or(0, |i| i + 1);
    &line[start..open]
}

/// Parameters Mesa's gl.h declares as arrays (`const GLfloat m[16]`), where a Rust
/// pointer gives `const GLfloat *m`: the same type, but GCC warns when a redeclaration
/// differs (-Warray-parameter), so softgl's header says it as Mesa's does.
const ARRAY_PARAMETERS: &[(&str, &str, &str)] = &[
    (
        "glLoadTransposeMatrixf",
        "const GLfloat *m",
        "const GLfloat m[16]",
    ),
    (
        "glLoadTransposeMatrixd",
        "const GLdouble *m",
        "const GLdouble m[16]",
    ),
    (
        "glMultTransposeMatrixf",
        "const GLfloat *m",
        "const GLfloat m[16]",
    ),
    (
        "glMultTransposeMatrixd",
        "const GLdouble *m",
        "const GLdouble m[16]",
    ),
];

fn as_mesa_arrays(line: &str, name: &str) -> String {
    ARRAY_PARAMETERS
        .iter()
        .filter(|(function, ..)| *function == name)
        .fold(line.to_string(), |line, (_, pointer, array)| {
            line.replace(pointer, array)
        })
}

/// `GLAPI const GLubyte *glGetString(...)` → `GLAPI const GLubyte * APIENTRY glGetString(...)`.
fn with_apientry(line: &str, name: &str) -> String {
    let at = line
        .find(&format!("{name}("))
        .expect("name precedes its parameters");
    let head = line[..at].trim_end();
    format!("{head} APIENTRY {}", &line[at..])
}

/// `typedef void (*T)(void);` → `typedef void (*T)();` for the names in `names`.
fn unprototype(line: &str, names: &[&str]) -> String {
    for name in names {
        let prototyped = format!("(*{name})(void);");
        if line.ends_with(&prototyped) {
            return line.replace(&prototyped, &format!("(*{name})();"));
        }
    }
    line.to_string()
}

/// The headers include no `<stdint.h>` / `<stdbool.h>`: a Rust signature that uses a
/// fixed-width primitive instead of a GL alias is a bug to fix in the Rust source.
fn check_portable(items: &Items) {
    let lines = items
        .typedefs
        .iter()
        .chain(items.functions.iter().map(|(_, l)| l));
    for line in lines {
        for word in line.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')) {
            let fixed =
                (word.starts_with("int") || word.starts_with("uint")) && word.ends_with("_t");
            if fixed || word == "bool" {
                panic!("headers: `{word}` in {line:?}: use a GL type alias (src/types.rs) or a core::ffi type in the Rust signature");
            }
        }
    }
}

/// The names of the commands each GL version adds, from gl.xml.
fn version_commands(xml: &str, version: &str) -> Vec<String> {
    let marker = format!("<feature api=\"gl\" name=\"{version}\"");
    let start = xml.find(&marker).expect("feature present in gl.xml");
    let body = &xml[start..];
    let body = &body[..body.find("</feature>").expect("feature closes")];
    body.split("<command name=\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .map(str::to_string)
        .collect()
}

/// What the header says about the GL versions it fully provides.
struct Versions {
    /// `#define GL_VERSION_1_x 1` lines, and a comment on the first version left out.
    macros: String,
    /// `PFNGL...PROC` typedefs of the commands of the defined versions from 1.2 on:
    /// `<GL/glext.h>` skips its whole `#ifndef GL_VERSION_1_x` block once we define the
    /// macro, and those typedefs are in it (Mesa's gl.h declares them for 1.2 and 1.3).
    pointer_types: Vec<String>,
}

/// Versions are cumulative: GL_VERSION_1_x is defined only when every command of
/// GL 1.0 ..= 1.x is exported. `functions` maps each exported name to its prototype.
fn versions(xml: &str, functions: &[(String, String)]) -> Versions {
    let exported: HashMap<&str, &str> = functions
        .iter()
        .map(|(n, l)| (n.as_str(), l.as_str()))
        .collect();
    let mut out = Versions {
        macros: String::new(),
        pointer_types: Vec::new(),
    };
    for version in GL_VERSIONS {
        let commands = version_commands(xml, version);
        let missing = commands
            .iter()
            .filter(|c| !exported.contains_key(c.as_str()))
            .count();
        if missing > 0 {
            out.macros.push_str(&format!(
                "/* {version} and later are not defined: {missing} of the {} commands \
                 {version} adds are not exported yet. */\n",
                commands.len()
            ));
            break;
        }
        out.macros.push_str(&format!("#define {version} 1\n"));
        if !matches!(*version, "GL_VERSION_1_0" | "GL_VERSION_1_1") {
            for command in &commands {
                out.pointer_types
                    .push(pointer_type(command, exported[command.as_str()]));
            }
        }
    }
    out
}

/// `GLAPI void APIENTRY glFoo(GLenum a);` → `typedef void (APIENTRYP PFNGLFOOPROC)(GLenum a);`
fn pointer_type(name: &str, prototype: &str) -> String {
    let at = prototype
        .find(&format!(" APIENTRY {name}("))
        .expect("prototypes are laid out by with_apientry");
    let ret = prototype[..at].trim_start_matches("GLAPI ");
    let params = &prototype[at + " APIENTRY ".len() + name.len()..];
    let params = params.trim_end_matches(';');
    format!(
        "typedef {ret} (APIENTRYP PFN{}PROC){params};",
        name.to_ascii_uppercase()
    )
}

const BANNER: &str = "\
/*
 * softgl: fixed-function OpenGL 1.x in software.
 *
 * Generated by `cargo xtask gen` (xtask/src/headers.rs, with cbindgen) from the Rust
 * exports. Do not edit by hand: a test fails when this file is stale.
 *
 * Layout, types and values follow Mesa's header of the same name, so programs written
 * for Mesa compile unchanged; only what softgl exports is declared.
 *
 * Copyright (c) the softgl authors. SPDX-License-Identifier: MIT (see LICENSE).
 */
";

fn gl_h(sources: &Sources, xml: &str) -> String {
    let types = "src/types.rs";
    let abi = sources.rust_files_under("src/abi");
    let spec = Spec {
        roots: vec![
            types.to_string(),
            "src/enums.rs".to_string(),
            "src/abi/mod.rs".to_string(),
        ],
        others: abi.into_iter().filter(|f| f != "src/abi/mod.rs").collect(),
        aliases: type_aliases(types, &sources.read(types)),
        include_types: MESA_GL_H_TYPES,
        exclude_types: Vec::new(),
        constant_prefix: "GL_",
        unprototyped: &[],
    };
    let items = render(sources, &spec);
    let versions = versions(xml, &items.functions);

    let mut out = String::from(BANNER);
    out.push_str(
        "
#if !defined(__gl_h_) && !defined(__GL_H__)
#define __gl_h_
#define __GL_H__

/* As Mesa's gl.h: default visibility, and no calling convention on Linux. */
#if (defined(__GNUC__) && __GNUC__ >= 4) || (defined(__SUNPRO_C) && (__SUNPRO_C >= 0x590))
#  define GLAPI __attribute__((visibility(\"default\")))
#  define GLAPIENTRY
#endif

#ifndef GLAPI
#define GLAPI extern
#endif

#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif

#ifndef APIENTRY
#define APIENTRY GLAPIENTRY
#endif

#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif

#ifndef GLAPIENTRYP
#define GLAPIENTRYP GLAPIENTRY *
#endif
",
    );
    let body = body(&items);
    if body.contains("ptrdiff_t") || body.contains("size_t") {
        out.push_str("\n#include <stddef.h>\n");
    }
    out.push_str("\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n");
    out.push_str(&versions.macros);
    out.push_str(&body);
    if !versions.pointer_types.is_empty() {
        out.push('\n');
        for line in &versions.pointer_types {
            out.push_str(line);
            out.push('\n');
        }
    }
    out.push_str("\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* __gl_h_ */\n");
    out
}

fn osmesa_h(sources: &Sources) -> String {
    let types = "src/types.rs";
    let spec = Spec {
        roots: vec![
            "src/winsys/osmesa.rs".to_string(),
            "libs/osmesa/src/lib.rs".to_string(),
        ],
        others: Vec::new(),
        aliases: Vec::new(),
        include_types: &[],
        // The GL types come from <GL/gl.h>.
        exclude_types: type_aliases(types, &sources.read(types))
            .into_iter()
            .map(|(name, _)| name)
            .collect(),
        constant_prefix: "OSMESA_",
        unprototyped: &["OSMESAproc"],
    };
    let items = render(sources, &spec);
    let (major, minor, patch) = OSMESA_VERSION;
    let mut out = String::from(BANNER);
    out.push_str(&format!(
        "
#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern \"C\" {{
#endif

#define OSMESA_MAJOR_VERSION {major}
#define OSMESA_MINOR_VERSION {minor}
#define OSMESA_PATCH_VERSION {patch}
"
    ));
    out.push_str(&body(&items));
    out.push_str("\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* OSMESA_H */\n");
    out
}

fn glx_h(sources: &Sources) -> String {
    let types = "src/types.rs";
    let root = "libs/gl/src/glx/mod.rs";
    let mut exclude_types: Vec<String> = type_aliases(types, &sources.read(types))
        .into_iter()
        .map(|(name, _)| name)
        .collect();
    exclude_types.extend(GLX_EXCLUDED_TYPES.iter().map(|s| s.to_string()));
    let spec = Spec {
        roots: vec![root.to_string()],
        others: sources
            .rust_files_under("libs/gl/src/glx")
            .into_iter()
            .filter(|f| f != root)
            .collect(),
        aliases: Vec::new(),
        // Declared by Mesa's glx.h though no function uses them.
        include_types: &["GLXFBConfigID", "GLXContextID"],
        exclude_types,
        constant_prefix: "GLX_",
        unprototyped: &[],
    };
    let mut items = render(sources, &spec);
    // Constants come from consts.rs only (the crate-private extension ones are glxext.h's).
    let published: Vec<String> = syn_file("consts.rs", &sources.read("libs/gl/src/glx/consts.rs"))
        .items
        .iter()
        .filter_map(|item| match item {
            syn::Item::Const(c) if matches!(c.vis, syn::Visibility::Public(_)) => {
                Some(c.ident.to_string())
            }
            _ => None,
        })
        .collect();
    items.constants.retain(|(name, _)| published.contains(name));
    let mut out = String::from(BANNER);
    out.push_str(
        "
#ifndef GLX_H
#define GLX_H

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <GL/gl.h>

#ifdef __cplusplus
extern \"C\" {
#endif

#define GLX_VERSION_1_1 1
#define GLX_VERSION_1_2 1
#define GLX_VERSION_1_3 1
#define GLX_VERSION_1_4 1

#define GLX_EXTENSION_NAME \"GLX\"

/* glXGetProcAddressARB is declared below; <GL/glxext.h> then skips its own block. */
#define GLX_ARB_get_proc_address 1
",
    );
    out.push_str(&body(&items));
    out.push_str(
        "
#ifdef __cplusplus
}
#endif

/* As Mesa's glx.h: the extension constants and PFNGLX...PROC types come from the system's
 * glxext.h, which needs GLintptr / GLsizeiptr from glext.h. */
#if !defined(GLX_GLXEXT_LEGACY) && defined(__has_include)
#if __has_include(<GL/glxext.h>)
#include <GL/glext.h>
#include <GL/glxext.h>
#endif
#endif

#endif /* GLX_H */
",
    );
    out
}

/// Typedefs, constants and prototypes, each group after a blank line.
fn body(items: &Items) -> String {
    let mut out = String::new();
    if !items.typedefs.is_empty() {
        out.push('\n');
        for line in &items.typedefs {
            out.push_str(line);
            out.push('\n');
        }
    }
    if !items.constants.is_empty() {
        out.push('\n');
        for (name, value) in &items.constants {
            out.push_str(&format!("#define {name} {value}\n"));
        }
    }
    if !items.functions.is_empty() {
        out.push('\n');
        for (_, line) in &items.functions {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn headers() -> Vec<(&'static str, String)> {
        generate(&crate::project_root(), &[])
    }

    #[test]
    fn gl_h_has_mesa_layout() {
        let gl = &headers()[0].1;
        for line in [
            "#define __gl_h_",
            "typedef unsigned int GLenum;",
            "typedef unsigned char GLboolean;",
            "typedef signed char GLbyte;",
            "typedef void GLvoid;",
            "typedef double GLclampd;",
            "#define GL_TRIANGLES 0x0004",
            "#define GL_TRUE 1",
            "#define GL_DEPTH_BUFFER_BIT 0x00000100",
            "GLAPI void APIENTRY glBegin(GLenum mode);",
            "GLAPI void APIENTRY glEnd(void);",
            "GLAPI void APIENTRY glVertex3fv(const GLfloat *v);",
            "GLAPI const GLubyte * APIENTRY glGetString(GLenum name);",
        ] {
            assert!(gl.lines().any(|l| l == line), "gl.h lacks {line:?}");
        }
        assert!(!gl.contains("int32_t") && !gl.contains("uint8_t"));
    }

    #[test]
    fn osmesa_h_has_mesa_layout() {
        let osmesa = &headers()[1].1;
        for line in [
            "#include <GL/gl.h>",
            "#define OSMESA_MAJOR_VERSION 11",
            "#define OSMESA_RGBA GL_RGBA",
            "#define OSMESA_ROW_LENGTH 0x10",
            "typedef struct osmesa_context *OSMesaContext;",
            "typedef void (*OSMESAproc)();",
            "GLAPI OSMESAproc APIENTRY OSMesaGetProcAddress(const char *funcName);",
        ] {
            assert!(osmesa.lines().any(|l| l == line), "osmesa.h lacks {line:?}");
        }
        assert!(
            !osmesa.contains("MAX_SIZE"),
            "only OSMESA_* constants are published"
        );
        assert!(!osmesa.contains("typedef unsigned int GLenum;"));
    }

    #[test]
    fn glx_h_has_mesa_layout() {
        let glx = &headers()[2].1;
        for line in [
            "#include <X11/Xlib.h>",
            "#define GLX_RGBA 4",
            "#define GLX_DONT_CARE 0xFFFFFFFF",
            "#define GLX_FBCONFIG_ID 0x8013",
            "typedef struct __GLXcontextRec *GLXContext;",
            "typedef struct __GLXFBConfigRec *GLXFBConfig;",
            "typedef XID GLXDrawable;",
            "typedef void (*__GLXextFuncPtr)(void);",
            "GLAPI XVisualInfo * APIENTRY glXChooseVisual(Display *dpy, int screen, int *attribList);",
            "GLAPI void APIENTRY glXSwapBuffers(Display *dpy, GLXDrawable drawable);",
            "GLAPI __GLXextFuncPtr APIENTRY glXGetProcAddressARB(const GLubyte *procName);",
        ] {
            assert!(glx.lines().any(|l| l == line), "glx.h lacks {line:?}");
        }
        assert!(
            !glx.contains("GLX_CONTEXT_MAJOR_VERSION_ARB"),
            "extension constants come from glxext.h"
        );
        assert!(!glx.contains("typedef unsigned int GLenum;"));
    }

    #[test]
    fn generated_sources_take_precedence() {
        let fake = "#[no_mangle]\npub extern \"C\" fn glFakeForTest(x: GLint) {}\n";
        let gl = &generate(
            &crate::project_root(),
            &[("src/abi/immediate.rs", fake.to_string())],
        )[0]
        .1;
        assert!(gl.contains("GLAPI void APIENTRY glFakeForTest(GLint x);"));
        assert!(!gl.contains("glVertex3f("));
    }

    #[test]
    fn layout_helpers() {
        let line = "GLAPI const GLubyte *glGetString(GLenum name);";
        assert_eq!(function_name(line), "glGetString");
        assert_eq!(
            with_apientry(line, "glGetString"),
            "GLAPI const GLubyte * APIENTRY glGetString(GLenum name);"
        );
        assert_eq!(
            with_apientry("GLAPI void glEnd(void);", "glEnd"),
            "GLAPI void APIENTRY glEnd(void);"
        );
        assert_eq!(
            pointer_type(
                "glGetString",
                "GLAPI const GLubyte * APIENTRY glGetString(GLenum name);"
            ),
            "typedef const GLubyte * (APIENTRYP PFNGLGETSTRINGPROC)(GLenum name);"
        );
    }

    #[test]
    fn version_macros_need_every_command() {
        let xml = crate::enums::registry();
        let none = versions(xml, &[]);
        assert!(none
            .macros
            .contains("GL_VERSION_1_0 and later are not defined"));
        assert!(none.pointer_types.is_empty());
        // Pretend every command of GL 1.0 ..= 1.2 is exported.
        let functions: Vec<(String, String)> = GL_VERSIONS[..3]
            .iter()
            .flat_map(|v| version_commands(xml, v))
            .map(|n| {
                let line = format!("GLAPI void APIENTRY {n}(void);");
                (n, line)
            })
            .collect();
        let some = versions(xml, &functions);
        assert!(some.macros.contains("#define GL_VERSION_1_0 1\n"));
        assert!(some.macros.contains("#define GL_VERSION_1_2 1\n"));
        assert!(some
            .macros
            .contains("GL_VERSION_1_3 and later are not defined"));
        assert!(some
            .pointer_types
            .contains(&"typedef void (APIENTRYP PFNGLDRAWRANGEELEMENTSPROC)(void);".to_string()));
        assert_eq!(
            some.pointer_types.len(),
            4,
            "only GL 1.2's commands get pointer types"
        );
    }
}
