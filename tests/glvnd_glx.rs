//! softgl behind libglvnd: programs linked with glvnd's `libGL.so.1`, or with
//! `libOpenGL.so.0` + `libGLX.so.0`, run with `__GLX_VENDOR_LIBRARY_NAME=softgl` under a
//! private Xvfb, Mesa left installed, the loader path holding only
//! `target/softgl/glvnd/` (the GLX vendor `libGLX_softgl.so.0`; softgl's own libGL.so.1
//! is not on it). Each run must report softgl's GL_RENDERER (the programs print it), print
//! nothing of softgl's under `SOFTGL_DEBUG=1`, and write the same images, pixel for pixel,
//! as the same program (built with `-lGL`) run on softgl's stand-alone libGL — which
//! `tests/glx.rs` compares with Mesa.
//!
//! - `glx_tests/{scene,threads,buffers,accum,fbo}.c` (GLX 1.2 and 1.3 windows, two
//!   threads, front and back buffers, accumulation buffer, a framebuffer object), built
//!   both ways.
//! - The freeglut + GLU programs `glx_tests/glut_*.c`, built both ways (freeglut and
//!   Debian's libGLU bring glvnd's libGL.so.1 and libOpenGL.so.0 themselves).
//! - `glx_tests/glvnd_api.c`: the GLX extension functions through glvnd's dispatch
//!   (glXCreateContextAttribsARB, glXSwapIntervalEXT, glXSwapIntervalMESA,
//!   glXGetSwapIntervalMESA), with and without a current context.
//! - `glxinfo -B` (mesa-utils) through glvnd: softgl's renderer string.
//! - PyOpenGL with freeglut and GLU (`glx_tests/pyopengl_glut.py`), compared with Mesa
//!   (llvmpipe) under the usual rule (`support::passes`). PyOpenGL 4 turns on
//!   GL_DEBUG_OUTPUT in every context whose `glDebugMessageCallback` entry point
//!   resolves and checks errors through its callback (softgl has GL_KHR_debug): the
//!   script must run with PyOpenGL's defaults, and again with
//!   `PYOPENGL_ERROR_DEBUG_OUTPUT=0` (errors checked with glGetError), the run compared
//!   with Mesa.
//!
//! Skipped with "SKIPPED: ..." when Xvfb, libglvnd (libOpenGL / libGLX), freeglut / GLU
//! or PyOpenGL is missing. `SOFTGL_LIB_DIR` names softgl's library folder (default
//! `target/softgl/lib`); the vendor folder is `glvnd/` beside it (`cargo xtask build`).

mod support;

use image::RgbaImage;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;
use support::{start_xvfb, tool_exists};

const RUN_TIMEOUT: Duration = Duration::from_secs(60);

/// How a program is linked: glvnd's libGL, or libOpenGL + libGLX.
#[derive(Clone, Copy, PartialEq)]
enum Link {
    Gl,
    OpenGlGlx,
}

impl Link {
    /// The linker options, as the report names the build.
    fn describe(self) -> String {
        self.libraries().join(" ")
    }

    fn tag(self) -> &'static str {
        match self {
            Link::Gl => "gl",
            Link::OpenGlGlx => "opengl_glx",
        }
    }

    fn libraries(self) -> &'static [&'static str] {
        match self {
            Link::Gl => &["-lGL"],
            Link::OpenGlGlx => &["-lOpenGL", "-lGLX"],
        }
    }
}

/// Where a program runs.
#[derive(Clone, Copy, PartialEq)]
enum On {
    /// glvnd's libraries, softgl's GLX vendor chosen.
    Glvnd,
    /// softgl's stand-alone libGL.so.1 (LD_LIBRARY_PATH), the reference.
    Standalone,
    /// Mesa (llvmpipe), for the PyOpenGL comparison.
    Mesa,
}

struct Paths {
    manifest: PathBuf,
    work: PathBuf,
    failures: PathBuf,
    lib_dir: PathBuf,
    vendor_dir: PathBuf,
}

struct Run {
    stdout: String,
    stderr: String,
}

/// The environment of a run on `on`, `display` set.
fn command(paths: &Paths, program: &Path, display: &str, on: On) -> Command {
    let mut command = Command::new(program);
    command
        .env("DISPLAY", display)
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("LIBGL_ALWAYS_SOFTWARE")
        .env_remove("__GLX_VENDOR_LIBRARY_NAME")
        .env_remove("SOFTGL_DEBUG")
        .stdin(Stdio::null());
    match on {
        On::Glvnd => command
            .env("LD_LIBRARY_PATH", &paths.vendor_dir)
            .env("__GLX_VENDOR_LIBRARY_NAME", "softgl")
            .env("SOFTGL_DEBUG", "1"),
        On::Standalone => command.env("LD_LIBRARY_PATH", &paths.lib_dir),
        On::Mesa => command.env("LIBGL_ALWAYS_SOFTWARE", "1"),
    };
    command
}

/// Runs `command` (output to files named after `log`), at most RUN_TIMEOUT.
fn run(mut command: Command, log: &Path) -> Result<Run, String> {
    let out = log.with_extension("stdout");
    let err = log.with_extension("stderr");
    command
        .stdout(fs::File::create(&out).map_err(|e| e.to_string())?)
        .stderr(fs::File::create(&err).map_err(|e| e.to_string())?);
    let mut child = command
        .spawn()
        .map_err(|e| format!("cannot run {command:?}: {e}"))?;
    let status = support::wait_with_timeout(&mut child, RUN_TIMEOUT)?;
    let run = Run {
        stdout: fs::read_to_string(&out).unwrap_or_default(),
        stderr: fs::read_to_string(&err).unwrap_or_default(),
    };
    if !status.success() {
        return Err(format!(
            "{status}\nstdout:\n{}stderr:\n{}",
            run.stdout, run.stderr
        ));
    }
    Ok(run)
}

/// Builds `glx_tests/<program>.c` against the system's headers, linked `link`'s way.
fn compile(paths: &Paths, program: &str, link: Link) -> Result<PathBuf, String> {
    let exe = paths.work.join(format!("{program}_{}", link.tag()));
    let mut cc = Command::new("cc");
    cc.args(["-std=c99", "-Wall", "-Werror", "-D_DEFAULT_SOURCE"])
        .arg(paths.manifest.join(format!("glx_tests/{program}.c")));
    if program.starts_with("glut_") {
        cc.args(["-lglut", "-lGLU"]);
    }
    cc.args(link.libraries())
        .args(["-lX11", "-lpthread", "-lm", "-o"])
        .arg(&exe);
    let out = cc.output().map_err(|e| format!("cannot run cc: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cc failed for {program} ({}):\n{}",
            link.tag(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(exe)
}

/// The renderers a run printed ("GL_RENDERER: ..." lines).
fn renderers(stdout: &str) -> Vec<&str> {
    stdout
        .lines()
        .filter_map(|l| l.strip_prefix("GL_RENDERER: "))
        .collect()
}

/// What is wrong with a run through glvnd: not softgl's renderer, or softgl's
/// SOFTGL_DEBUG notes.
fn glvnd_run_problem(run: &Run) -> Option<String> {
    let found = renderers(&run.stdout);
    if found.is_empty() || !found.iter().all(|r| r.starts_with("softgl")) {
        return Some(format!(
            "the renderer was not softgl's: {found:?}\n{}",
            run.stderr
        ));
    }
    run.stderr
        .contains("softgl:")
        .then(|| format!("softgl printed under SOFTGL_DEBUG:\n{}", run.stderr))
}

/// Compares an image with its reference; `exact`: no pixel may differ at all (else the
/// usual rule). Returns the report line and a failure, if any.
fn compare(
    paths: &Paths,
    name: &str,
    actual: &RgbaImage,
    expected: &RgbaImage,
    reference: &str,
    exact: bool,
) -> (String, Option<String>) {
    let (off, total) = support::count_off(actual, expected);
    let same_size = actual.dimensions() == expected.dimensions();
    let identical = same_size && actual.as_raw() == expected.as_raw();
    let mut line = format!(
        "glvnd {name}: {off} of {total} pixels off vs {reference}{}",
        if identical { " (identical)" } else { "" }
    );
    let passed = if exact {
        identical
    } else {
        support::passes(off, total, same_size)
    };
    if passed {
        return (line, None);
    }
    if !same_size {
        line.push_str(&format!(
            ", size {}x{} vs {}x{}",
            actual.width(),
            actual.height(),
            expected.width(),
            expected.height()
        ));
    }
    line.push_str("  FAILED");
    let _ = fs::create_dir_all(&paths.failures);
    let file = name.replace([' ', '(', ')'], "_");
    let a = paths.failures.join(format!("{file}_actual.png"));
    let e = paths.failures.join(format!("{file}_expected.png"));
    let _ = actual.save(&a);
    let _ = expected.save(&e);
    let message = format!("{line}; see {} and {}", a.display(), e.display());
    (line, Some(message))
}

/// The freeglut + GLU programs (one image each).
const GLUT_PROGRAMS: [&str; 9] = [
    "glut_scene",
    "glut_teapot",
    "glut_quadrics",
    "glut_lists",
    "glut_arrays",
    "glut_shapes",
    "glut_bitmap_text",
    "glut_stroke_text",
    "glut_resize",
];

/// One program: the `-lGL` build on the stand-alone libGL (reference), then each build
/// through glvnd; a GLUT program writes one file (`images` empty), a GLX program a
/// folder of them.
fn program(
    paths: &Paths,
    display: &str,
    name: &str,
    images: &[&str],
    links: &[Link],
    lines: &mut Vec<String>,
    failures: &mut Vec<String>,
) {
    let output = |tag: &str| match images.is_empty() {
        true => paths.work.join(format!("{name}_{tag}.pam")),
        false => {
            let dir = paths.work.join(format!("{name}_{tag}_out"));
            let _ = fs::remove_dir_all(&dir);
            let _ = fs::create_dir_all(&dir);
            dir
        }
    };
    let image_path = |out: &Path, image: &str| match images.is_empty() {
        true => out.to_path_buf(),
        false => out.join(format!("{image}.pam")),
    };
    let names: Vec<&str> = match images.is_empty() {
        true => vec![""],
        false => images.to_vec(),
    };
    let reference = output("standalone");
    let built = compile(paths, name, Link::Gl).and_then(|exe| {
        let mut command = command(paths, &exe, display, On::Standalone);
        command.arg(&reference);
        run(command, &paths.work.join(format!("{name}_standalone")))
    });
    if let Err(e) = built {
        failures.push(format!("{name} on softgl's stand-alone libGL: {e}"));
        return;
    }
    for &link in links {
        let tag = link.tag();
        let out = output(tag);
        let ran = compile(paths, name, link).and_then(|exe| {
            let mut command = command(paths, &exe, display, On::Glvnd);
            command.arg(&out);
            run(command, &paths.work.join(format!("{name}_{tag}_glvnd")))
        });
        match ran.map(|r| glvnd_run_problem(&r)) {
            Ok(None) => {}
            Ok(Some(problem)) => {
                failures.push(format!(
                    "{name} ({}) through glvnd: {problem}",
                    link.describe()
                ));
                continue;
            }
            Err(e) => {
                failures.push(format!("{name} ({}) through glvnd: {e}", link.describe()));
                continue;
            }
        }
        for image in &names {
            let label = match image.is_empty() {
                true => format!("{name} ({})", link.describe()),
                false => format!("{name} {image} ({})", link.describe()),
            };
            let pair = support::read_image(&image_path(&out, image)).and_then(|actual| {
                Ok((actual, support::read_image(&image_path(&reference, image))?))
            });
            match pair {
                Ok((actual, expected)) => {
                    let (line, failure) =
                        compare(paths, &label, &actual, &expected, "stand-alone", true);
                    lines.push(line);
                    failures.extend(failure);
                }
                Err(e) => failures.push(format!("{label}: {e}")),
            }
        }
    }
}

/// The groups of checks `glvnd_api.c` prints ("ok ...").
const API_GROUPS: usize = 4;

/// `glvnd_api.c` through glvnd: the GLX extension functions' dispatch. (Its refused
/// context is explained under SOFTGL_DEBUG, so stderr is not checked.)
fn api(
    paths: &Paths,
    display: &str,
    link: Link,
    lines: &mut Vec<String>,
    failures: &mut Vec<String>,
) {
    let ran = compile(paths, "glvnd_api", link).and_then(|exe| {
        let log = paths.work.join(format!("glvnd_api_{}", link.tag()));
        run(command(paths, &exe, display, On::Glvnd), &log)
    });
    let what = format!("glvnd_api ({})", link.describe());
    match ran {
        Ok(r) => {
            let groups = r.stdout.lines().filter(|l| l.starts_with("ok ")).count();
            let softgl = renderers(&r.stdout).iter().all(|r| r.starts_with("softgl"));
            lines.push(format!(
                "glvnd {what}: {groups} of {API_GROUPS} groups of checks passed"
            ));
            if groups != API_GROUPS || !softgl || renderers(&r.stdout).is_empty() {
                failures.push(format!("{what}:\n{}{}", r.stdout, r.stderr));
            }
        }
        Err(e) => failures.push(format!("{what}: {e}")),
    }
}

/// PyOpenGL + freeglut through glvnd, compared with Mesa.
fn pyopengl(paths: &Paths, display: &str, lines: &mut Vec<String>, failures: &mut Vec<String>) {
    let probe = Command::new("python3")
        .args([
            "-c",
            "import OpenGL, OpenGL.GLUT; print(OpenGL.__version__)",
        ])
        .env("DISPLAY", display)
        .output();
    let version = match probe {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout).trim().to_string(),
        _ => {
            lines.push(
                "glvnd pyopengl_glut: SKIPPED: python3 with PyOpenGL is not installed \
                 (Debian: python3-opengl)"
                    .into(),
            );
            return;
        }
    };
    let script = paths.manifest.join("glx_tests/pyopengl_glut.py");
    let python = |on: On, out: &Path, env: &[(&str, &str)], log: &str| {
        let mut command = command(paths, Path::new("python3"), display, on);
        command.arg(&script).arg(out).envs(env.iter().copied());
        run(command, &paths.work.join(log))
    };
    let out = paths.work.join("pyopengl_glvnd.ppm");
    match python(On::Glvnd, &out, &[], "pyopengl_glvnd_default") {
        Ok(r) => match glvnd_run_problem(&r) {
            None => lines.push(format!(
                "glvnd pyopengl_glut: PyOpenGL {version} ran on softgl with its defaults"
            )),
            Some(problem) => failures.push(format!("pyopengl_glut through glvnd: {problem}")),
        },
        Err(e) => failures.push(format!("pyopengl_glut through glvnd: {e}")),
    }
    let off = [("PYOPENGL_ERROR_DEBUG_OUTPUT", "0")];
    let ran = python(On::Glvnd, &out, &off, "pyopengl_glvnd");
    match ran.map(|r| glvnd_run_problem(&r)) {
        Ok(None) => {}
        Ok(Some(problem)) => {
            failures.push(format!("pyopengl_glut through glvnd: {problem}"));
            return;
        }
        Err(e) => {
            failures.push(format!("pyopengl_glut through glvnd: {e}"));
            return;
        }
    }
    let mesa_out = paths.work.join("pyopengl_mesa.ppm");
    let mesa = python(On::Mesa, &mesa_out, &off, "pyopengl_mesa")
        .and_then(|r| match renderers(&r.stdout).first() {
            Some(r) if r.starts_with("llvmpipe") => Ok(()),
            other => Err(format!("Mesa did not use llvmpipe: {other:?}")),
        })
        .and_then(|()| support::read_image(&mesa_out));
    let expected = match mesa {
        Ok(image) => image,
        Err(e) => {
            lines.push(format!(
                "glvnd pyopengl_glut: ran on softgl; Mesa comparison SKIPPED: {e}"
            ));
            return;
        }
    };
    match support::read_image(&out) {
        Ok(actual) => {
            let (line, failure) =
                compare(paths, "pyopengl_glut", &actual, &expected, "Mesa", false);
            lines.push(line);
            failures.extend(failure);
        }
        Err(e) => failures.push(format!("pyopengl_glut: {e}")),
    }
}

/// Whether a program linked `link`'s way gets libglvnd (its libGLdispatch).
fn links_glvnd(paths: &Paths, link: Link) -> bool {
    let probe = paths.work.join(format!("probe_{}.c", link.tag()));
    let exe = paths.work.join(format!("probe_{}", link.tag()));
    let source = "#include <GL/glx.h>\nint main(void) { return glXGetCurrentContext() != 0 \
                  && glGetString(GL_RENDERER) != 0; }\n";
    let built = fs::write(&probe, source).is_ok()
        && Command::new("cc")
            .arg(&probe)
            .args(link.libraries())
            .arg("-o")
            .arg(&exe)
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
    built
        && Command::new("ldd")
            .arg(&exe)
            .env_remove("LD_LIBRARY_PATH")
            .output()
            .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("libGLdispatch.so.0"))
}

#[test]
fn glvnd_programs_run_on_softgl() {
    if !tool_exists("Xvfb") {
        println!("glvnd_glx: SKIPPED: Xvfb is not installed (Debian: xvfb)");
        return;
    }
    let lib_dir = support::lib_dir();
    let paths = Paths {
        manifest: PathBuf::from(env!("CARGO_MANIFEST_DIR")),
        work: PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("glvnd_glx"),
        failures: support::target_dir().join("glvnd_glx_test_failures"),
        vendor_dir: lib_dir.parent().unwrap_or(&lib_dir).join("glvnd"),
        lib_dir,
    };
    assert!(
        paths.vendor_dir.join("libGLX_softgl.so.0").exists()
            && paths.lib_dir.join("libGL.so.1").exists(),
        "softgl's GLX vendor library is not in {}: run `cargo xtask build` first",
        paths.vendor_dir.display()
    );
    fs::create_dir_all(&paths.work).unwrap();
    let links: Vec<Link> = [Link::Gl, Link::OpenGlGlx]
        .into_iter()
        .filter(|&l| links_glvnd(&paths, l))
        .collect();
    if !links.contains(&Link::OpenGlGlx) {
        println!(
            "glvnd_glx: SKIPPED: libglvnd's libOpenGL / libGLX are missing \
             (Debian: libopengl-dev libglx-dev)"
        );
        return;
    }
    let mut lines = Vec::new();
    if !links.contains(&Link::Gl) {
        lines.push("glvnd: -lGL builds NOT RUN: the system's libGL.so is not libglvnd's".into());
    }
    let xvfb = start_xvfb();
    let display = xvfb.display.as_str();
    let mut failures = Vec::new();
    for (name, images) in support::GLX_PROGRAMS {
        program(
            &paths,
            display,
            name,
            images,
            &links,
            &mut lines,
            &mut failures,
        );
    }
    for &link in &links {
        api(&paths, display, link, &mut lines, &mut failures);
    }
    let glut = ["/usr/include/GL/freeglut.h", "/usr/include/GL/glu.h"];
    if glut.iter().all(|h| Path::new(h).exists()) {
        for name in GLUT_PROGRAMS {
            program(
                &paths,
                display,
                name,
                &[],
                &links,
                &mut lines,
                &mut failures,
            );
        }
        pyopengl(&paths, display, &mut lines, &mut failures);
    } else {
        lines.push(
            "glvnd glut: SKIPPED: freeglut or GLU is not installed \
             (Debian: freeglut3-dev, libglu1-mesa-dev)"
                .into(),
        );
    }
    if tool_exists("glxinfo") {
        let mut info = command(&paths, Path::new("glxinfo"), display, On::Glvnd);
        info.arg("-B");
        match run(info, &paths.work.join("glxinfo")) {
            Ok(r) => {
                let renderer = r
                    .stdout
                    .lines()
                    .find(|l| l.starts_with("OpenGL renderer string:"))
                    .unwrap_or("(no renderer line)")
                    .to_string();
                lines.push(format!("glvnd glxinfo -B: {renderer}"));
                if !renderer.contains("softgl") {
                    failures.push(format!("glxinfo -B through glvnd:\n{}", r.stdout));
                }
            }
            Err(e) => failures.push(format!("glxinfo -B through glvnd: {e}")),
        }
    } else {
        lines.push("glvnd glxinfo: SKIPPED: glxinfo is not installed (Debian: mesa-utils)".into());
    }
    drop(xvfb);
    for line in &lines {
        println!("{line}");
    }
    assert!(
        failures.is_empty(),
        "glvnd tests failed:\n{}",
        failures.join("\n")
    );
}
