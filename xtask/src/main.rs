//! Project chores, run as `cargo xtask <command>`:
//!
//! - `build`: release-builds the two C libraries and lays them out in `target/softgl/lib/`
//!   under their sonames (`libGL.so.1`, `libOSMesa.so.8`) with the link names
//!   (`libGL.so`, `libOSMesa.so`) beside them, the EGL vendor library
//!   `libEGL_softgl.so.0` with its libglvnd vendor file `softgl_egl.json`, and the GLX
//!   vendor library `libGLX_softgl.so.0`, linked from `target/softgl/glvnd/` too: a
//!   folder holding only it, for `LD_LIBRARY_PATH` (libGLX looks the vendor up by name on
//!   the loader path; softgl's own libGL.so.1 beside it would replace glvnd's).
//! - `gen`: regenerates `src/enums.rs` (from the Khronos registry's `gl.xml`),
//!   `src/abi/immediate.rs`, and the C headers `include/GL/gl.h` and `osmesa.h`.
//! - `demo [out.png]`: `build`, then renders `c_tests/example_scene.c` on softgl to a PNG.
//! - `test`: `build`, then `cargo test --workspace` against the built libraries.
//! - `install [--prefix DIR] [--destdir DIR] [--libdir DIR] [--glvnd-libdir DIR]`,
//!   `uninstall` (the same options): `build`, then softgl as a C library under the prefix
//!   (see `install`).
//! - `deb [--out DIR]`: `build`, then Debian packages `softgl` and `softgl-dbgsym` that
//!   install beside Mesa's (see `deb`), in `target/softgl/deb/` by default.
//! - `imports`: checks that the core's modules import one another along the data flow
//!   (`imports::FLOW`; also a test, so `test` checks it).
//! - `bench [--quick] [scene...]`: `build`, then times `bench/*.c` on softgl, Mesa llvmpipe
//!   and softpipe side by side (ms/frame, peak RSS, image check) and prints one table.
//! - `piglit [--update-baseline] [--lib DIR] [--timeout S] [--set NAME] [test...]`: `build`,
//!   then runs piglit's tests of GL 1.0–1.5 and the era's extensions (`piglit/tests.tsv`,
//!   each as piglit's profile runs it) on softgl under a private Xvfb, prints softgl's
//!   results beside Mesa's per group and why tests fail, and fails on a regression against
//!   `piglit/softgl-baseline.tsv`.

mod bench;
mod deb;
mod demo;
mod enums;
mod headers;
mod immediate;
mod imports;
mod install;
mod piglit;
mod suffixed;
mod version;

use std::path::{Path, PathBuf};
use std::process::{exit, Command};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = project_root();
    let result = match args.first().map(String::as_str) {
        Some("build") => build(&root).map(|_| ()),
        Some("gen") => generate(&root),
        Some("demo") => build(&root)
            .and_then(|lib| demo::run(&root, &lib, args.get(1).map(String::as_str)))
            .map(|_| ()),
        Some("test") => build(&root).and_then(|lib| test(&root, &lib, &args[1..])),
        Some("imports") => check_imports(&root),
        Some("install") => install::Layout::parse(&args[1..]).and_then(|layout| {
            let lib = build(&root)?;
            let written = install::install(&root, &lib, &layout)?;
            println!(
                "xtask: installed {} files under {} (libraries in {})",
                written.len(),
                layout.prefix.display(),
                layout.libdir.display()
            );
            let bin = layout.prefix.join("bin/softgl-run");
            println!(
                "xtask: run a program on softgl with {} PROGRAM; without it, the loader \
                 finds softgl only through LD_LIBRARY_PATH={} (or, for a folder in \
                 /etc/ld.so.conf such as /usr/local/lib, after `ldconfig`)",
                bin.display(),
                layout.libdir.display()
            );
            println!(
                "xtask: programs linked with libglvnd (glvnd's libGL, libOpenGL + libGLX) run \
                 on softgl's GLX vendor with {} --glvnd PROGRAM, or with \
                 __GLX_VENDOR_LIBRARY_NAME=softgl and {} on the loader path (install with \
                 --glvnd-libdir set to the folder of glvnd's libGLX_mesa.so.0 to need no \
                 LD_LIBRARY_PATH)",
                bin.display(),
                layout.glvnd_libdir.display()
            );
            Ok(())
        }),
        Some("deb") => {
            let out = match args.get(1).map(String::as_str) {
                Some("--out") => args.get(2).map(PathBuf::from).ok_or("--out needs a folder"),
                Some(_) => Err("deb: the one option is --out DIR"),
                None => Ok(target_dir(&root).join("softgl/deb")),
            };
            out.map_err(String::from).and_then(|out| {
                let lib = build(&root)?;
                for deb in deb::build(&root, &lib, &out)? {
                    println!("xtask: built {}", deb.display());
                }
                Ok(())
            })
        }
        Some("uninstall") => install::Layout::parse(&args[1..]).and_then(|layout| {
            let removed = install::uninstall(&layout)?;
            println!("xtask: removed {removed} files under {}", layout.prefix.display());
            Ok(())
        }),
        Some("bench") => bench::run(&root, &args[1..], build),
        Some("piglit") => piglit::run(&root, &args[1..], build),
        _ => Err(
            "usage: cargo xtask build | demo [out.png] | gen | test [cargo test args] | imports | install [--prefix DIR] [--destdir DIR] [--libdir DIR] [--glvnd-libdir DIR] | uninstall [...] | deb [--out DIR] \
             | bench [--quick] [scene...] \
             | piglit [--update-baseline] [--lib DIR] [--timeout S] [--set NAME] [test...]"
                .to_string(),
        ),
    };
    if let Err(message) = result {
        eprintln!("xtask: {message}");
        exit(1);
    }
}

/// Writes every generated source file.
fn generate(root: &Path) -> Result<(), String> {
    for (path, text) in generated_files() {
        let path = root.join(path);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}

/// Each generated file with its freshly generated contents.
fn generated_files() -> Vec<(&'static str, String)> {
    let mut files = vec![
        (
            enums::OUTPUT,
            enums::generate(enums::registry(), &suffixed::advertised(&project_root())),
        ),
        (immediate::OUTPUT, immediate::generate()),
    ];
    let suffixed = suffixed::generate(&project_root(), &files);
    files.push((suffixed::OUTPUT, suffixed));
    // The headers are read from the Rust sources, including the ones generated above.
    files.extend(headers::generate(&project_root(), &files));
    files
}

fn project_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives one level below the project root")
        .to_path_buf()
}

pub(crate) fn run(command: &mut Command) -> Result<(), String> {
    let status = command
        .status()
        .map_err(|e| format!("cannot run {command:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{command:?} failed: {status}"))
    }
}

/// Cargo's target folder (CARGO_TARGET_DIR, else `target/` in the project).
pub(crate) fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from)
}

/// Builds the libraries and returns the folder holding them.
fn build(root: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    run(Command::new(&cargo).current_dir(root).args([
        "build",
        "--release",
        "--package",
        "softgl-gl",
        "--package",
        "softgl-osmesa",
        "--package",
        "softgl-egl",
        "--package",
        "softgl-glx",
    ]))?;
    let target = target_dir(root);
    let release = target.join("release");
    let lib = target.join("softgl/lib");
    std::fs::create_dir_all(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    // The vendor libraries have no link name (programs link libglvnd's libEGL.so.1 or
    // libGL.so.1 / libGLX.so.0, which load them).
    for (built, soname, link) in [
        ("libGL.so", "libGL.so.1", Some("libGL.so")),
        ("libOSMesa.so", "libOSMesa.so.8", Some("libOSMesa.so")),
        ("libEGL_softgl.so", EGL_VENDOR_LIBRARY, None),
        ("libGLX_softgl.so", GLX_VENDOR_LIBRARY, None),
    ] {
        let target = lib.join(soname);
        // Copy through a temporary name so running programs keep their mapping intact.
        let temporary = lib.join(format!(".{soname}.new"));
        std::fs::copy(release.join(built), &temporary)
            .and_then(|_| std::fs::rename(&temporary, &target))
            .map_err(|e| format!("{}: {e}", target.display()))?;
        let Some(link) = link else { continue };
        let link_path = lib.join(link);
        let _ = std::fs::remove_file(&link_path);
        std::os::unix::fs::symlink(soname, &link_path)
            .map_err(|e| format!("{}: {e}", link_path.display()))?;
    }
    let egl = lib.join(EGL_VENDOR_LIBRARY);
    let json = lib.join(EGL_VENDOR_JSON);
    let absolute = std::fs::canonicalize(&egl).unwrap_or_else(|_| egl.clone());
    std::fs::write(&json, egl_vendor_json(&absolute))
        .map_err(|e| format!("{}: {e}", json.display()))?;
    let glvnd = target.join(GLX_VENDOR_DIR);
    std::fs::create_dir_all(&glvnd).map_err(|e| format!("{}: {e}", glvnd.display()))?;
    let vendor_link = glvnd.join(GLX_VENDOR_LIBRARY);
    let _ = std::fs::remove_file(&vendor_link);
    std::os::unix::fs::symlink(Path::new("../lib").join(GLX_VENDOR_LIBRARY), &vendor_link)
        .map_err(|e| format!("{}: {e}", vendor_link.display()))?;
    eprintln!("xtask: libraries are in {}", lib.display());
    Ok(lib)
}

/// softgl's libglvnd GLX vendor library (`__GLX_VENDOR_LIBRARY_NAME=softgl`), and the
/// folder below the target folder that holds only it (a link to `softgl/lib`'s).
pub(crate) const GLX_VENDOR_LIBRARY: &str = "libGLX_softgl.so.0";
pub(crate) const GLX_VENDOR_DIR: &str = "softgl/glvnd";

/// softgl's libglvnd EGL vendor library, and the vendor file naming it
/// (`__EGL_VENDOR_LIBRARY_FILENAMES=<lib>/softgl_egl.json`).
pub(crate) const EGL_VENDOR_LIBRARY: &str = "libEGL_softgl.so.0";
pub(crate) const EGL_VENDOR_JSON: &str = "softgl_egl.json";

/// libglvnd's EGL vendor file (format 1.0.0) for the library at `library`. The path is
/// absolute, so the file works from any folder.
pub(crate) fn egl_vendor_json(library: &Path) -> String {
    let path = library.display().to_string();
    let escaped = path.replace('\\', "\\\\").replace('"', "\\\"");
    format!(
        "{{\n    \"file_format_version\" : \"1.0.0\",\n    \"ICD\" : {{\n        \"library_path\" : \"{escaped}\"\n    }}\n}}\n"
    )
}

/// The workspace's tests (or, with `extra` arguments, `cargo test --workspace` with
/// them): softgl's packages first, then xtask's. One run of the whole workspace would
/// unify xtask's dependencies' features with the libraries' (tempfile's rustix turns on
/// bitflags' `std`, which png uses), and so build softgl a second time instead of
/// reusing the build `build` just made.
fn test(root: &Path, lib: &Path, extra: &[String]) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let runs: &[&[&str]] = if extra.is_empty() {
        &[
            &["--workspace", "--exclude", "xtask"],
            &["--package", "xtask"],
        ]
    } else {
        &[&["--workspace"]]
    };
    for &packages in runs {
        run(Command::new(&cargo)
            .current_dir(root)
            .env("SOFTGL_LIB_DIR", lib)
            .args(["test", "--release"])
            .args(packages)
            .args(extra))?;
    }
    Ok(())
}

/// `imports`: prints every import against the data flow; fails when there is one.
fn check_imports(root: &Path) -> Result<(), String> {
    let found = imports::violations(root)?;
    for line in &found {
        println!("{line}");
    }
    if !found.is_empty() {
        return Err(format!("{} imports against the data flow", found.len()));
    }
    println!("xtask: imports follow the data flow");
    Ok(())
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    /// The project root and the folder `cargo xtask build` puts the libraries in, for
    /// the tests that install or package them (`cargo xtask test` builds them first).
    pub(crate) fn built_libraries() -> (PathBuf, PathBuf) {
        let root = super::project_root();
        let lib = super::target_dir(&root).join("softgl/lib");
        assert!(
            lib.join("libOSMesa.so.8").exists(),
            "run `cargo xtask build` first (cargo xtask test does)"
        );
        (root, lib)
    }

    #[test]
    fn generated_files_are_fresh() {
        let root = super::project_root();
        for (path, text) in super::generated_files() {
            let committed = std::fs::read_to_string(root.join(path)).unwrap_or_default();
            assert!(committed == text, "{path} is stale: run `cargo xtask gen`");
        }
    }
}
