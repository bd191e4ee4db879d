//! Generates `src/abi/suffixed.rs`: each advertised extension's entry points by their
//! suffixed names (`glBlendColorEXT`, `glActiveTextureARB`), exported beside the core
//! ones as Mesa's libGL and libOSMesa export them, so that a program linked against
//! those names (compiled with GL_GLEXT_PROTOTYPES) loads on softgl. Each calls its core
//! function. The names come from `state::extensions::EXTENSIONS` (read from its source)
//! and the signatures from the `pub extern "C" fn` of `src/abi/`.

use std::collections::BTreeMap;
use std::path::Path;

pub const OUTPUT: &str = "src/abi/suffixed.rs";
const EXTENSIONS: &str = "src/state/extensions.rs";
const ABI: &str = "src/abi";

/// Parameters whose type under the suffixed name differs from the core one's (the
/// registry's prototypes, which a program's glext.h declares): (name, parameter, type).
/// The value is cast to the core type.
const OTHER_TYPES: &[(&str, &str, &str)] = &[("glTexImage3DEXT", "internalformat", "GLenum")];

/// An exported function: its module in `abi`, whether it is `unsafe`, parameters
/// (name, type) and return type.
struct Signature {
    module: String,
    unsafe_: bool,
    params: Vec<(String, String)>,
    ret: Option<String>,
}

/// One entry of the extension table: its name, the suffix of its entry points ("" when
/// they have none) and their core names.
struct Entry {
    name: String,
    suffix: String,
    commands: Vec<String>,
}

/// The entries of `EXTENSIONS` (`ext("...")` and `Extension { ... }`), in table order,
/// from the source of `src/state/extensions.rs`.
fn table(source: &str) -> Vec<Entry> {
    let quoted = |text: &str| -> Vec<String> {
        text.split('"')
            .skip(1)
            .step_by(2)
            .map(str::to_string)
            .collect()
    };
    let start = source.find("pub const EXTENSIONS").expect("the table");
    let mut rest = &source[start..source[start..].find("\n];").expect("the table ends") + start];
    let mut out = Vec::new();
    loop {
        let (short, long) = (rest.find("ext(\""), rest.find("Extension {"));
        let at = match (short, long) {
            (Some(s), Some(l)) => s.min(l),
            (Some(at), None) | (None, Some(at)) => at,
            (None, None) => return out,
        };
        rest = &rest[at..];
        if short == Some(at) {
            let end = rest.find(')').expect("ext( closes");
            let name = quoted(&rest[..end]).remove(0);
            out.push(Entry {
                name,
                suffix: String::new(),
                commands: Vec::new(),
            });
            rest = &rest[end..];
            continue;
        }
        let end = rest.find("},").expect("an entry closes");
        let block = &rest[..end];
        let field = |key: &str| {
            let at = block.find(key).map_or(block.len(), |at| at + key.len());
            let line = &block[at..];
            quoted(&line[..line.find('\n').unwrap_or(line.len())])
                .into_iter()
                .next()
                .unwrap_or_default()
        };
        let commands = block.find("commands:").map_or(Vec::new(), |at| {
            let list = &block[at..];
            quoted(&list[..list.find(']').unwrap_or(list.len())])
        });
        out.push(Entry {
            name: field("name:"),
            suffix: field("suffix:"),
            commands,
        });
        rest = &rest[end..];
    }
}

/// The names the table advertises, from the project at `root`.
pub fn advertised(root: &Path) -> Vec<String> {
    let source = std::fs::read_to_string(root.join(EXTENSIONS)).expect("the extension table");
    table(&source).into_iter().map(|e| e.name).collect()
}

/// Splits a parameter list at its top-level commas.
fn split_params(list: &str) -> Vec<&str> {
    let (mut depth, mut start, mut parts) = (0i32, 0, Vec::new());
    for (i, ch) in list.char_indices() {
        match ch {
            '(' | '<' | '[' => depth += 1,
            // The `>` of a function pointer's `->` closes nothing.
            '>' if list[..i].ends_with('-') => {}
            ')' | '>' | ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(list[start..i].trim());
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(list[start..].trim());
    parts.into_iter().filter(|p| !p.is_empty()).collect()
}

/// Every `pub extern "C" fn` and `pub unsafe extern "C" fn` of a module's source, by
/// name.
fn signatures(module: &str, source: &str, out: &mut BTreeMap<String, Signature>) {
    const START: &str = "extern \"C\" fn ";
    for (at, _) in source.match_indices(START) {
        let before = &source[..at];
        let unsafe_ = before.ends_with("pub unsafe ");
        if !unsafe_ && !before.ends_with("pub ") {
            continue;
        }
        let rest = &source[at + START.len()..];
        let Some(open) = rest.find('(') else { continue };
        let name = rest[..open].trim().to_string();
        let mut depth = 0;
        let close = rest[open..]
            .char_indices()
            .find(|&(_, c)| {
                match c {
                    '(' => depth += 1,
                    ')' => depth -= 1,
                    _ => {}
                }
                depth == 0
            })
            .map(|(i, _)| open + i)
            .expect("a parameter list closes");
        // Line comments inside the list go first.
        let list: String = rest[open + 1..close]
            .lines()
            .map(|line| line.split("//").next().unwrap_or(""))
            .collect::<Vec<_>>()
            .join("\n");
        let params = split_params(&list)
            .into_iter()
            .map(|p| {
                let (name, ty) = p.split_once(':').expect("a parameter has a type");
                (name.trim().to_string(), ty.trim().to_string())
            })
            .collect();
        let tail = &rest[close + 1..rest[close..].find('{').map_or(rest.len(), |i| close + i)];
        let ret = tail.trim().strip_prefix("->").map(|t| t.trim().to_string());
        out.insert(
            name,
            Signature {
                module: module.to_string(),
                unsafe_,
                params,
                ret,
            },
        );
    }
}

/// The file, from the project at `root`; `generated` holds files generated before it
/// (their fresh text stands for what is on disk).
pub fn generate(root: &Path, generated: &[(&str, String)]) -> String {
    let read = |path: &str| -> String {
        generated
            .iter()
            .find(|(p, _)| *p == path)
            .map(|(_, text)| text.clone())
            .unwrap_or_else(|| {
                std::fs::read_to_string(root.join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
            })
    };
    let mut modules: Vec<String> = std::fs::read_dir(root.join(ABI))
        .expect("src/abi is readable")
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|f| f.strip_suffix(".rs").map(str::to_string))
        .filter(|m| m != "mod" && format!("{ABI}/{m}.rs") != OUTPUT)
        .collect();
    modules.sort();
    let mut functions = BTreeMap::new();
    for module in &modules {
        signatures(module, &read(&format!("{ABI}/{module}.rs")), &mut functions);
    }
    let mut text = String::from(
        "//! Generated by `cargo xtask gen` (xtask/src/suffixed.rs): the suffixed names of\n\
         //! the advertised extensions' entry points, each calling its core function, as\n\
         //! Mesa's libGL and libOSMesa export them. Do not edit.\n\n\
         use crate::types::*;\n",
    );
    let mut written = std::collections::BTreeSet::new();
    for Entry {
        suffix, commands, ..
    } in table(&read(EXTENSIONS))
    {
        if suffix.is_empty() {
            continue;
        }
        // KHR names are OpenGL ES's: Mesa's desktop libraries do not export them (they
        // are only handed out by GetProcAddress).
        if suffix == "KHR" {
            continue;
        }
        for core in commands {
            let name = format!("{core}{suffix}");
            // A name with an entry point of its own, or listed twice, is left alone.
            if functions.contains_key(&name) || !written.insert(name.clone()) {
                continue;
            }
            let f = functions
                .get(&core)
                .unwrap_or_else(|| panic!("{core} is listed in {EXTENSIONS} but not exported"));
            let other = |param: &str| {
                OTHER_TYPES
                    .iter()
                    .find(|&&(f, p, _)| f == name && p == param)
                    .map(|&(_, _, ty)| ty)
            };
            let params: Vec<String> = (f.params.iter())
                .map(|(n, t)| format!("{n}: {}", other(n).unwrap_or(t)))
                .collect();
            let args: Vec<String> = (f.params.iter())
                .map(|(n, t)| match other(n) {
                    Some(_) => format!("{n} as {t}"),
                    None => n.clone(),
                })
                .collect();
            let ret = f.ret.as_ref().map_or(String::new(), |r| format!(" -> {r}"));
            let call = format!("super::{}::{core}({})", f.module, args.join(", "));
            let params = params.join(", ");
            text.push_str(&if f.unsafe_ {
                format!(
                    "\n/// # Safety\n/// As for [`super::{m}::{core}`].\n#[no_mangle]\n\
                     pub unsafe extern \"C\" fn {name}({params}){ret} {{\n    \
                     // SAFETY: the caller keeps {core}'s contract: the same arguments.\n    \
                     unsafe {{ {call} }}\n}}\n",
                    m = f.module
                )
            } else {
                format!("\n#[no_mangle]\npub extern \"C\" fn {name}({params}){ret} {{\n    {call}\n}}\n")
            });
        }
    }
    // The C types the signatures name beside the GL ones.
    let ffi: Vec<&str> = ["c_char", "c_void"]
        .into_iter()
        .filter(|t| text.contains(&format!("const {t}")) || text.contains(&format!("mut {t}")))
        .collect();
    if !ffi.is_empty() {
        let at = text.find("use crate::types::*;").expect("the types import");
        text.insert_str(at, &format!("use std::ffi::{{{}}};\n", ffi.join(", ")));
    }
    text
}
