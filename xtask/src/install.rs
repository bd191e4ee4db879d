//! `install [--prefix DIR] [--destdir DIR] [--libdir DIR] [--includedir DIR]
//! [--glvnd-libdir DIR]` and `uninstall` (the same options): softgl laid out as a C
//! library is, so that a C program, pkg-config, a build system or a package finds it.
//!
//! Under the prefix (default `/usr/local`): `<libdir>/libGL.so.1` and `libOSMesa.so.8`
//! with their link names, the EGL vendor library `libEGL_softgl.so.0` with its
//! libglvnd vendor file `softgl_egl.json` and the GLX vendor library
//! `libGLX_softgl.so.0`, stripped, their debug info in
//! `<libdir>/.debug/` (where GDB looks for a `.gnu_debuglink`); `include/GL/` the headers; `<libdir>/pkgconfig/` the
//! `gl`, `glx` and `osmesa` files that Mesa's serve, at softgl's version; `bin/softgl-run`;
//! `share/doc/softgl/` the licence, changelog, README and design notes; and
//! `share/softgl/installed-files`, the list `uninstall` removes. `--destdir` stages it
//! all below another root (as packagers do); the files still name the prefix.
//!
//! libglvnd's libGLX finds a GLX vendor by name on the loader path
//! (`__GLX_VENDOR_LIBRARY_NAME=softgl` loads `libGLX_softgl.so.0`), so the GLX vendor is
//! also linked from `<glvnd-libdir>/libGLX_softgl.so.0`: by default `<libdir>/glvnd/`, a
//! folder holding only it, for `LD_LIBRARY_PATH` (softgl's libGL.so.1 beside it would
//! replace glvnd's); `--glvnd-libdir /usr/lib/<triplet>` puts it beside glvnd's own
//! vendors (`libGLX_mesa.so.0`), where the loader finds it with no `LD_LIBRARY_PATH`.
//! `softgl-run --glvnd PROGRAM` runs a glvnd program on softgl's vendor libraries.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Where things go.
#[derive(Clone, Debug)]
pub struct Layout {
    pub prefix: PathBuf,
    pub libdir: PathBuf,
    /// Where `GL/` with the headers goes.
    pub includedir: PathBuf,
    /// Where the link to the GLX vendor library goes (see the module's note).
    pub glvnd_libdir: PathBuf,
    /// The staging root, if any.
    pub destdir: Option<PathBuf>,
}

impl Layout {
    /// From the command line's options.
    pub fn parse(args: &[String]) -> Result<Layout, String> {
        let mut prefix = PathBuf::from("/usr/local");
        let (mut libdir, mut includedir, mut destdir) = (None, None, None);
        let mut glvnd_libdir = None;
        let mut args = args.iter();
        while let Some(arg) = args.next() {
            let mut value = |name: &str| {
                args.next()
                    .map(PathBuf::from)
                    .ok_or_else(|| format!("{name} needs a folder"))
            };
            match arg.as_str() {
                "--prefix" => prefix = value("--prefix")?,
                "--libdir" => libdir = Some(value("--libdir")?),
                "--includedir" => includedir = Some(value("--includedir")?),
                "--destdir" => destdir = Some(value("--destdir")?),
                "--glvnd-libdir" => glvnd_libdir = Some(value("--glvnd-libdir")?),
                other => return Err(format!("install: unknown option {other:?}")),
            }
        }
        if !prefix.is_absolute() {
            prefix = std::env::current_dir()
                .map_err(|e| e.to_string())?
                .join(prefix);
        }
        // Relative folders are relative to the prefix.
        let under = |dir: Option<PathBuf>, default: &str| match dir {
            Some(dir) if dir.is_absolute() => dir,
            Some(dir) => prefix.join(dir),
            None => prefix.join(default),
        };
        let libdir = under(libdir, "lib");
        let glvnd_libdir = match glvnd_libdir {
            Some(dir) => under(Some(dir), ""),
            None => libdir.join("glvnd"),
        };
        Ok(Layout {
            glvnd_libdir,
            libdir,
            includedir: under(includedir, "include"),
            prefix,
            destdir,
        })
    }

    /// Where a file of the final path `path` is written.
    fn staged(&self, path: &Path) -> PathBuf {
        match &self.destdir {
            Some(root) => root.join(path.strip_prefix("/").unwrap_or(path)),
            None => path.to_path_buf(),
        }
    }

    fn manifest(&self) -> PathBuf {
        self.prefix.join("share/softgl/installed-files")
    }
}

const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Installs the libraries built in `lib` (`target/softgl/lib`) and the project's files
/// from `root`. Returns the files written (final paths).
pub fn install(root: &Path, lib: &Path, layout: &Layout) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    let libdir = &layout.libdir;
    // The vendor libraries have no link name: programs link libglvnd's libraries.
    for (soname, link) in [
        ("libGL.so.1", Some("libGL.so")),
        ("libOSMesa.so.8", Some("libOSMesa.so")),
        (crate::EGL_VENDOR_LIBRARY, None),
        (crate::GLX_VENDOR_LIBRARY, None),
    ] {
        let target = libdir.join(soname);
        let debug = libdir.join(".debug").join(format!("{soname}.debug"));
        let (staged, staged_debug) = (layout.staged(&target), layout.staged(&debug));
        make_parent(&staged_debug)?;
        let built = lib.join(soname);
        objcopy(&["--only-keep-debug"], &built, &staged_debug)?;
        // The link names the debug file by its file name; GDB finds it in .debug/.
        let debuglink = format!("--add-gnu-debuglink={}", staged_debug.display());
        objcopy(
            &["--strip-debug", "--strip-unneeded", &debuglink],
            &built,
            &staged,
        )?;
        written.extend([target, debug]);
        if let Some(link) = link {
            let staged_link = layout.staged(&libdir.join(link));
            let _ = std::fs::remove_file(&staged_link);
            std::os::unix::fs::symlink(soname, &staged_link)
                .map_err(|e| format!("{}: {e}", staged_link.display()))?;
            written.push(libdir.join(link));
        }
    }
    // libglvnd's vendor file for the EGL library, naming its installed path
    // (`__EGL_VENDOR_LIBRARY_FILENAMES=<libdir>/softgl_egl.json`).
    let json = libdir.join(crate::EGL_VENDOR_JSON);
    let egl = libdir.join(crate::EGL_VENDOR_LIBRARY);
    write(&layout.staged(&json), &crate::egl_vendor_json(&egl))?;
    written.push(json);
    // Where libGLX looks the GLX vendor up (an absolute link: the folder may be anywhere).
    let vendor_link = layout.glvnd_libdir.join(crate::GLX_VENDOR_LIBRARY);
    if vendor_link != libdir.join(crate::GLX_VENDOR_LIBRARY) {
        let staged_link = layout.staged(&vendor_link);
        make_parent(&staged_link)?;
        let _ = std::fs::remove_file(&staged_link);
        std::os::unix::fs::symlink(libdir.join(crate::GLX_VENDOR_LIBRARY), &staged_link)
            .map_err(|e| format!("{}: {e}", staged_link.display()))?;
        written.push(vendor_link);
    }
    for header in ["gl.h", "glx.h", "osmesa.h"] {
        let to = layout.includedir.join("GL").join(header);
        copy(&root.join("include/GL").join(header), &layout.staged(&to))?;
        written.push(to);
    }
    for (name, text) in pkg_config_files(layout) {
        let to = libdir.join("pkgconfig").join(name);
        write(&layout.staged(&to), &text)?;
        written.push(to);
    }
    let launcher = layout.prefix.join("bin/softgl-run");
    write(
        &layout.staged(&launcher),
        &softgl_run(libdir, &layout.glvnd_libdir),
    )?;
    set_executable(&layout.staged(&launcher))?;
    written.push(launcher);
    for doc in ["LICENSE", "CHANGELOG.md", "README.md", "docs/DESIGN.md"] {
        let name = Path::new(doc).file_name().expect("a file");
        let to = layout.prefix.join("share/doc/softgl").join(name);
        copy(&root.join(doc), &layout.staged(&to))?;
        written.push(to);
    }
    let manifest = layout.manifest();
    written.push(manifest.clone());
    let list: String = written
        .iter()
        .map(|p| format!("{}\n", p.display()))
        .collect();
    write(&layout.staged(&manifest), &list)?;
    Ok(written)
}

/// Removes what [`install`] wrote (its list), then the folders it leaves empty.
pub fn uninstall(layout: &Layout) -> Result<usize, String> {
    let manifest = layout.staged(&layout.manifest());
    let list = std::fs::read_to_string(&manifest)
        .map_err(|e| format!("{}: {e} (nothing installed there?)", manifest.display()))?;
    let files: Vec<PathBuf> = list.lines().map(|l| layout.staged(Path::new(l))).collect();
    for file in &files {
        match std::fs::remove_file(file) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                return Err(format!("{}: {e}", file.display()))
            }
            _ => {}
        }
    }
    // Parents, deepest first, while empty, below the prefix (a folder someone else uses
    // stays).
    let mut dirs: Vec<PathBuf> = files
        .iter()
        .filter_map(|f| f.parent())
        .map(Path::to_path_buf)
        .collect();
    dirs.sort_by_key(|d| std::cmp::Reverse(d.components().count()));
    dirs.dedup();
    for dir in dirs {
        let mut dir = dir.as_path();
        let prefix = layout.staged(&layout.prefix);
        while dir.starts_with(&prefix) && dir != prefix && std::fs::remove_dir(dir).is_ok() {
            match dir.parent() {
                Some(parent) => dir = parent,
                None => break,
            }
        }
    }
    Ok(files.len())
}

/// The pkg-config files: what Mesa's `gl.pc`, `glx.pc` (softgl's GLX is in libGL) and
/// `osmesa.pc` give, at softgl's version.
fn pkg_config_files(layout: &Layout) -> Vec<(&'static str, String)> {
    // Under the prefix, folders are named from it (the file moves with it).
    let named = |dir: &Path| match dir.strip_prefix(&layout.prefix) {
        Ok(below) => format!("${{prefix}}/{}", below.display()),
        Err(_) => dir.display().to_string(),
    };
    let head = format!(
        "prefix={}\nincludedir={}\nlibdir={}\n\n",
        layout.prefix.display(),
        named(&layout.includedir),
        named(&layout.libdir)
    );
    let file = |name: &str, description: &str, libs: &str, private: &str| {
        format!(
            "{head}Name: {name}\nDescription: {description}\nVersion: {VERSION}\n\
             Libs: -L${{libdir}} {libs}\n{private}Cflags: -I${{includedir}}\n"
        )
    };
    vec![
        (
            "gl.pc",
            file(
                "GL",
                "softgl: legacy OpenGL and GLX in software",
                "-lGL",
                "",
            ),
        ),
        (
            "glx.pc",
            file("GLX", "softgl: GLX (in softgl's libGL)", "-lGL", ""),
        ),
        (
            "osmesa.pc",
            file(
                "osmesa",
                "softgl: the OSMesa off-screen rendering API in software",
                "-lOSMesa",
                "Libs.private: -lpthread -pthread -lm -ldl\n",
            ),
        ),
    ]
}

/// `softgl-run PROGRAM [ARGS...]`: runs a program with softgl's libraries first on the
/// loader path and says which libGL / libOSMesa it links (`SOFTGL_RUN_QUIET=1`: not).
fn softgl_run(libdir: &Path, glvnd_libdir: &Path) -> String {
    format!(
        r#"#!/bin/sh
# softgl-run {VERSION}: runs PROGRAM on softgl (libGL.so.1 and libOSMesa.so.8 from
# {libdir}) without knowing about loader paths, and says which libGL and libOSMesa
# the program links (SOFTGL_RUN_QUIET=1: it does not). With --glvnd, PROGRAM keeps
# libglvnd's libGL / libOpenGL / libGLX / libEGL, which choose softgl's vendor
# libraries (libGLX_softgl.so.0 from {glvnd_libdir}, libEGL_softgl.so.0).
libdir='{libdir}'
glvnd_libdir='{glvnd_libdir}'
if [ $# -eq 0 ] || [ "$1" = "--help" ] || [ "$1" = "-h" ]; then
    echo "usage: softgl-run [--glvnd] PROGRAM [ARGS...]   (runs PROGRAM on softgl from $libdir)"
    [ $# -eq 0 ] && exit 2
    exit 0
fi
if [ "$1" = "--glvnd" ]; then
    shift
    [ $# -eq 0 ] && {{ echo "usage: softgl-run --glvnd PROGRAM [ARGS...]" >&2; exit 2; }}
    __GLX_VENDOR_LIBRARY_NAME=softgl
    __EGL_VENDOR_LIBRARY_FILENAMES="$libdir/softgl_egl.json"
    export __GLX_VENDOR_LIBRARY_NAME __EGL_VENDOR_LIBRARY_FILENAMES
    if [ "$glvnd_libdir" != "$libdir" ]; then
        LD_LIBRARY_PATH="$glvnd_libdir${{LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}}"
        export LD_LIBRARY_PATH
    fi
    exec "$@"
fi
LD_LIBRARY_PATH="$libdir${{LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}}"
export LD_LIBRARY_PATH
if [ "${{SOFTGL_RUN_QUIET:-0}}" != 1 ]; then
    program=$(command -v "$1" 2>/dev/null)
    links=""
    if [ -n "$program" ] && command -v ldd >/dev/null 2>&1; then
        links=$(ldd "$program" 2>/dev/null | grep -E 'lib(GL|OSMesa)\.so')
    fi
    if [ -n "$links" ]; then
        echo "$links" | sed 's/^[[:space:]]*/softgl-run: /;s/ (0x[0-9a-f]*)$//' >&2
        case "$links" in
            *"$libdir"/*) ;;
            *) echo "softgl-run: warning: $1 does not get softgl's libraries" >&2 ;;
        esac
    else
        echo "softgl-run: $1 links no libGL or libOSMesa; what it loads at run time comes from $libdir first" >&2
    fi
fi
exec "$@"
"#,
        libdir = libdir.display(),
        glvnd_libdir = glvnd_libdir.display()
    )
}

fn objcopy(flags: &[&str], from: &Path, to: &Path) -> Result<(), String> {
    make_parent(to)?;
    crate::run(Command::new("objcopy").args(flags).arg(from).arg(to))
}

fn make_parent(path: &Path) -> Result<(), String> {
    let parent = path.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))
}

fn copy(from: &Path, to: &Path) -> Result<(), String> {
    make_parent(to)?;
    std::fs::copy(from, to)
        .map(|_| ())
        .map_err(|e| format!("{} -> {}: {e}", from.display(), to.display()))
}

fn write(to: &Path, text: &str) -> Result<(), String> {
    make_parent(to)?;
    std::fs::write(to, text).map_err(|e| format!("{}: {e}", to.display()))
}

fn set_executable(path: &Path) -> Result<(), String> {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755))
        .map_err(|e| format!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A C program that says which GL it runs on.
    const PROBE: &str = r#"
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
static unsigned char buffer[16 * 16 * 4];
int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16))
        return 1;
    printf("%s\n", (const char *)glGetString(GL_RENDERER));
    OSMesaDestroyContext(ctx);
    return 0;
}
"#;

    /// Installs the built libraries into a temporary prefix, builds an OSMesa program
    /// against it with pkg-config, CMake and meson and a GLUT program with pkg-config
    /// and CMake, runs each with `softgl-run` (the GLUT ones under Xvfb) and checks that
    /// it ran on softgl, and uninstalls.
    #[test]
    fn installs_then_a_pkg_config_build_runs_on_softgl() {
        let (root, lib) = crate::tests::built_libraries();
        let tmp = tempfile::tempdir().expect("a temporary folder");
        let prefix = tmp.path().join("prefix");
        let layout = Layout::parse(&["--prefix".into(), prefix.display().to_string()]).unwrap();
        let written = install(&root, &lib, &layout).expect("install");
        for soname in ["libGL.so.1", "libOSMesa.so.8"] {
            let size = std::fs::metadata(prefix.join("lib").join(soname))
                .unwrap()
                .len();
            // Stripped they are about 3 MB (more with each feature), unstripped about 20:
            // the bound tells the two apart.
            assert!(size <= 4 << 20, "{soname} is {size} bytes, stripped");
        }
        let pkg = |args: &[&str]| {
            let out = Command::new("pkg-config")
                .args(args)
                .env("PKG_CONFIG_PATH", prefix.join("lib/pkgconfig"))
                .output()
                .expect("pkg-config runs");
            assert!(out.status.success(), "pkg-config {args:?}");
            String::from_utf8_lossy(&out.stdout).trim().to_string()
        };
        assert_eq!(pkg(&["--modversion", "osmesa"]), VERSION);
        let flags = pkg(&["--cflags", "--libs", "osmesa"]);
        let source = tmp.path().join("probe.c");
        std::fs::write(&source, PROBE).unwrap();
        let exe = tmp.path().join("probe");
        let status = Command::new("cc")
            .arg(&source)
            .args(flags.split_whitespace())
            .arg("-o")
            .arg(&exe)
            .status()
            .expect("cc runs");
        assert!(status.success(), "the probe builds with {flags}");
        let installed = prefix.join("lib/libOSMesa.so.8").display().to_string();
        let runs_on_softgl = |exe: &Path, how: &str, library: &str, display: Option<&str>| {
            let mut run = Command::new(prefix.join("bin/softgl-run"));
            run.arg(exe).env_remove("LD_LIBRARY_PATH");
            if let Some(display) = display {
                run.env("DISPLAY", display);
            }
            let out = run.output().expect("softgl-run runs");
            let (stdout, stderr) = (
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr),
            );
            assert!(out.status.success(), "{how}: {stdout}\n{stderr}");
            assert!(
                stdout.starts_with(&format!("softgl {VERSION}")),
                "{how}: {stdout}"
            );
            assert!(
                stderr.contains(library),
                "{how}: softgl-run names {library}: {stderr}"
            );
        };
        runs_on_softgl(&exe, "pkg-config", &installed, None);
        let cmake = cmake_build(tmp.path(), "osmesa", &source, CMAKE_OSMESA, &prefix);
        runs_on_softgl(&cmake, "CMake", &installed, None);
        runs_on_softgl(
            &meson_build(tmp.path(), &source, &prefix),
            "meson",
            &installed,
            None,
        );
        // A GLUT program, under an X server: with pkg-config gl, and with CMake's
        // find_package(OpenGL) and find_package(GLUT).
        let xvfb = start_xvfb().expect("Xvfb starts (apt-get install xvfb)");
        let display = Some(xvfb.display.as_str());
        let libgl = prefix.join("lib/libGL.so.1").display().to_string();
        let glut = tmp.path().join("glut_probe.c");
        std::fs::write(&glut, GLUT_PROBE).unwrap();
        let glut_exe = tmp.path().join("glut_probe");
        let gl_flags = pkg(&["--cflags", "--libs", "gl"]);
        let status = Command::new("cc")
            .arg(&glut)
            .args(gl_flags.split_whitespace())
            .args(["-lglut", "-o"])
            .arg(&glut_exe)
            .status()
            .expect("cc runs");
        assert!(
            status.success(),
            "the GLUT probe builds with {gl_flags} -lglut"
        );
        runs_on_softgl(&glut_exe, "GLUT, pkg-config gl", &libgl, display);
        let cmake = cmake_build(tmp.path(), "glut", &glut, CMAKE_GLUT, &prefix);
        runs_on_softgl(&cmake, "GLUT, CMake find_package(OpenGL)", &libgl, display);
        assert_eq!(uninstall(&layout).expect("uninstall"), written.len());
        let left: Vec<_> = std::fs::read_dir(&prefix).unwrap().collect();
        assert!(left.is_empty(), "uninstall leaves nothing: {left:?}");
    }

    /// An OSMesa program's CMakeLists: pkg-config's osmesa.
    const CMAKE_OSMESA: &str = "find_package(PkgConfig REQUIRED)\n\
        pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)\n\
        add_executable(probe probe.c)\n\
        target_link_libraries(probe PkgConfig::OSMESA)\n";

    /// A GLUT program's CMakeLists: CMake's own FindOpenGL (the libGL it finds, not
    /// glvnd's libOpenGL) and FindGLUT.
    const CMAKE_GLUT: &str = "set(OpenGL_GL_PREFERENCE LEGACY)\n\
        find_package(OpenGL REQUIRED)\n\
        find_package(GLUT REQUIRED)\n\
        add_executable(probe probe.c)\n\
        target_link_libraries(probe GLUT::GLUT OpenGL::GL)\n";

    /// A GLUT program that says which GL it runs on, from its first frame.
    const GLUT_PROBE: &str = r#"
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("%s\n", (const char *)glGetString(GL_RENDERER));
    exit(0);
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("probe");
    glutDisplayFunc(display);
    glutMainLoop();
    return 1;
}
"#;

    /// An Xvfb on a free display, stopped when dropped.
    struct Xvfb {
        child: std::process::Child,
        display: String,
    }

    impl Drop for Xvfb {
        fn drop(&mut self) {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }

    fn start_xvfb() -> Option<Xvfb> {
        use std::io::BufRead;
        let mut child = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                "320x240x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .ok()?;
        let mut line = String::new();
        std::io::BufReader::new(child.stdout.take()?)
            .read_line(&mut line)
            .ok()?;
        let display = format!(":{}", line.trim());
        Some(Xvfb { child, display })
    }

    /// `source` built by CMake with `lists` (after the project line), the prefix on
    /// CMAKE_PREFIX_PATH, in `tmp/<name>`.
    fn cmake_build(tmp: &Path, name: &str, source: &Path, lists: &str, prefix: &Path) -> PathBuf {
        let project = tmp.join(format!("cmake_{name}"));
        std::fs::create_dir_all(&project).unwrap();
        std::fs::copy(source, project.join("probe.c")).unwrap();
        std::fs::write(
            project.join("CMakeLists.txt"),
            format!("cmake_minimum_required(VERSION 3.16)\nproject(probe C)\n{lists}"),
        )
        .unwrap();
        let build = project.join("build");
        let configure = Command::new("cmake")
            .arg("-S")
            .arg(&project)
            .arg("-B")
            .arg(&build)
            .arg(format!("-DCMAKE_PREFIX_PATH={}", prefix.display()))
            .env_remove("PKG_CONFIG_PATH")
            .output()
            .expect("cmake runs (apt-get install cmake)");
        assert!(configure.status.success(), "{configure:?}");
        let made = Command::new("cmake")
            .arg("--build")
            .arg(&build)
            .output()
            .unwrap();
        assert!(made.status.success(), "{made:?}");
        build.join("probe")
    }

    /// The probe built by meson with `dependency('osmesa')`, the prefix's pkg-config
    /// folder on PKG_CONFIG_PATH.
    fn meson_build(tmp: &Path, source: &Path, prefix: &Path) -> PathBuf {
        let project = tmp.join("meson");
        std::fs::create_dir_all(&project).unwrap();
        std::fs::copy(source, project.join("probe.c")).unwrap();
        std::fs::write(
            project.join("meson.build"),
            "project('probe', 'c')\n\
             executable('probe', 'probe.c', dependencies: dependency('osmesa'))\n",
        )
        .unwrap();
        let build = project.join("build");
        let setup = Command::new("meson")
            .arg("setup")
            .arg(&build)
            .arg(&project)
            .env("PKG_CONFIG_PATH", prefix.join("lib/pkgconfig"))
            .output()
            .expect("meson runs (apt-get install meson ninja-build)");
        assert!(setup.status.success(), "{setup:?}");
        let made = Command::new("meson")
            .arg("compile")
            .arg("-C")
            .arg(&build)
            .output()
            .unwrap();
        assert!(made.status.success(), "{made:?}");
        build.join("probe")
    }

    #[test]
    fn destdir_stages_files_that_name_the_prefix() {
        let layout = Layout::parse(
            &[
                "--prefix",
                "/opt/softgl",
                "--destdir",
                "/tmp/stage",
                "--libdir",
                "lib64",
            ]
            .map(String::from),
        )
        .unwrap();
        assert_eq!(layout.libdir, Path::new("/opt/softgl/lib64"));
        assert_eq!(
            layout.staged(&layout.libdir.join("libGL.so.1")),
            Path::new("/tmp/stage/opt/softgl/lib64/libGL.so.1")
        );
        let (_, osmesa) = &pkg_config_files(&layout)[2];
        assert!(osmesa.contains("libdir=${prefix}/lib64\n"), "{osmesa}");
        assert!(osmesa.contains("prefix=/opt/softgl\n"), "{osmesa}");
        let launcher = softgl_run(&layout.libdir, &layout.glvnd_libdir);
        assert!(
            launcher.contains("libdir='/opt/softgl/lib64'"),
            "{launcher}"
        );
        assert!(
            launcher.contains("glvnd_libdir='/opt/softgl/lib64/glvnd'"),
            "{launcher}"
        );
        let beside_glvnd = Layout::parse(&["--glvnd-libdir", "/usr/lib/x"].map(String::from));
        assert_eq!(beside_glvnd.unwrap().glvnd_libdir, Path::new("/usr/lib/x"));
        assert!(Layout::parse(&["--bogus".into()]).is_err());
    }
}
