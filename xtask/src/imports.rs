//! The import check: the core's top-level modules use one another only along the data
//! flow, from the C boundary down to the framebuffer and the leaf helpers ([`FLOW`]).
//! A stage never names the stage that feeds it, and nothing below `abi` names `abi`.
//! Test code (`#[cfg(test)]`) may use anything. Run by `cargo xtask test` (the test at
//! the end), so an import against the flow fails CI.

use std::path::Path;
use syn::visit::Visit;

/// The core's top-level modules (`src/<name>.rs` or `src/<name>/`) in data-flow order:
/// a module may use the modules of later rows only (its own row too for the leaves).
/// A new module must be given its place here.
pub const FLOW: &[&[&str]] = &[
    &["abi"],
    &["winsys"],
    &["state"],
    &["renderer"],
    &["vertex"],
    &["primitive"],
    &["raster"],
    &["fragment"],
    &["texture"],
    &["framebuffer"],
    &["pixels"],
    &["memory", "numeric", "simd", "workers"],
    &["enums"],
    &["types"],
];

/// The row of `module` in [`FLOW`].
fn row(module: &str) -> Option<usize> {
    FLOW.iter().position(|row| row.contains(&module))
}

/// Whether `from` may use `to`.
fn allowed(from: usize, to: usize) -> bool {
    to > from || (to == from && FLOW[from].len() > 1)
}

/// The top-level modules `source` names through `crate::` outside test code.
pub fn uses_of(source: &str) -> Result<Vec<String>, String> {
    let file = syn::parse_file(source).map_err(|e| e.to_string())?;
    let mut uses = Uses(Vec::new());
    uses.visit_file(&file);
    uses.0.sort();
    uses.0.dedup();
    Ok(uses.0)
}

struct Uses(Vec<String>);

fn is_test(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|a| {
        a.path().is_ident("cfg")
            && a.parse_args::<syn::Ident>()
                .is_ok_and(|ident| ident == "test")
    })
}

impl<'ast> Visit<'ast> for Uses {
    fn visit_item_mod(&mut self, item: &'ast syn::ItemMod) {
        if !is_test(&item.attrs) {
            syn::visit::visit_item_mod(self, item);
        }
    }

    fn visit_item_fn(&mut self, item: &'ast syn::ItemFn) {
        if !is_test(&item.attrs) {
            syn::visit::visit_item_fn(self, item);
        }
    }

    fn visit_item_use(&mut self, item: &'ast syn::ItemUse) {
        if is_test(&item.attrs) {
            return;
        }
        if let syn::UseTree::Path(path) = &item.tree {
            if path.ident == "crate" {
                self.use_tree(&path.tree);
            }
        }
    }

    fn visit_path(&mut self, path: &'ast syn::Path) {
        let mut segments = path.segments.iter();
        if let (Some(first), Some(second)) = (segments.next(), segments.next()) {
            if first.ident == "crate" {
                self.0.push(second.ident.to_string());
            }
        }
        syn::visit::visit_path(self, path);
    }
}

impl Uses {
    /// The first segments of a `use crate::…` tree.
    fn use_tree(&mut self, tree: &syn::UseTree) {
        match tree {
            syn::UseTree::Path(p) => self.0.push(p.ident.to_string()),
            syn::UseTree::Name(n) => self.0.push(n.ident.to_string()),
            syn::UseTree::Rename(r) => self.0.push(r.ident.to_string()),
            syn::UseTree::Group(g) => g.items.iter().for_each(|t| self.use_tree(t)),
            syn::UseTree::Glob(_) => {}
        }
    }
}

/// Every use against the flow in the core's `src/`, as "file: module uses target".
pub fn violations(root: &Path) -> Result<Vec<String>, String> {
    let src = root.join("src");
    let mut found = Vec::new();
    let mut files = Vec::new();
    collect_rs(&src, &mut files)?;
    files.sort();
    for file in files {
        let relative = file.strip_prefix(&src).map_err(|e| e.to_string())?;
        let mut parts = relative.iter();
        let first = parts.next().and_then(|p| p.to_str()).unwrap_or_default();
        let module = first.trim_end_matches(".rs");
        if module == "lib" {
            continue;
        }
        let Some(from) = row(module) else {
            found.push(format!("src/{first}: module {module} has no place in FLOW"));
            continue;
        };
        let source = std::fs::read_to_string(&file).map_err(|e| e.to_string())?;
        let uses = uses_of(&source).map_err(|e| format!("{}: {e}", file.display()))?;
        for target in uses.iter().filter(|t| t.as_str() != module) {
            match row(target) {
                Some(to) if allowed(from, to) => {}
                Some(_) => found.push(format!(
                    "src/{}: {module} uses {target}, against the data flow",
                    relative.display()
                )),
                None => {}
            }
        }
    }
    Ok(found)
}

fn collect_rs(dir: &Path, out: &mut Vec<std::path::PathBuf>) -> Result<(), String> {
    for entry in std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))? {
        let path = entry.map_err(|e| e.to_string())?.path();
        if path.is_dir() {
            collect_rs(&path, out)?;
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn imports_follow_the_data_flow() {
        let found = violations(&crate::project_root()).expect("the sources parse");
        assert!(found.is_empty(), "{}", found.join("\n"));
    }

    #[test]
    fn uses_are_found_in_use_trees_and_paths_but_not_in_tests() {
        let source = "use crate::{state::Context, vertex::{self, Vertex}};\n\
                      use crate::enums::*;\n\
                      fn f() { crate::abi::gl(); let _ = crate::memory::filled(1, 0); }\n\
                      #[cfg(test)] mod tests { use crate::winsys; }\n";
        let uses = uses_of(source).unwrap();
        assert_eq!(uses, ["abi", "enums", "memory", "state", "vertex"]);
        let (state, vertex) = (row("state").unwrap(), row("vertex").unwrap());
        assert!(allowed(state, vertex) && !allowed(vertex, state));
        let (memory, numeric) = (row("memory").unwrap(), row("numeric").unwrap());
        assert!(allowed(memory, numeric), "leaves of one row");
    }
}
