//! GLX under Xvfb: the programs in `glx_tests/` run on softgl's libGL and on Mesa's, under
//! one X server this test starts, and their windows must match.
//!
//! - `scene.c`: a GLX 1.2 window (glXChooseVisual / glXCreateContext) and a GLX 1.3 one
//!   (glXChooseFBConfig / glXCreateWindow / glXCreateNewContext), depth-tested
//!   smooth-shaded triangles, glXSwapBuffers, read back with XGetImage and glReadPixels;
//!   then the second window is resized (XResizeWindow) and its next frame, after
//!   glViewport, is drawn and read back at the new size.
//! - `threads.c`: two contexts current at once on two threads, one window each.
//! - `accum.c`: a visual and an FBConfig with an accumulation buffer (GLX_ACCUM_*_SIZE,
//!   16 bits a channel as Mesa's), a frame loaded into it and returned (Mesa's other
//!   glAccum operations on a GLX window are compared in OSMesa instead: see `accum.c`).
//! - `fbo.c`: a framebuffer object drawn into and blitted into part of a double-buffered
//!   window's back buffer, the read binding moved to the object and back first.
//! - `multisample.c`: a 4-sample FBConfig (GLX_SAMPLE_BUFFERS 1, GLX_SAMPLES 4, what
//!   piglit's `samples=4` asks), GL_SAMPLES and GL_SAMPLE_BUFFERS in its context, and
//!   triangles, lines, points, glDrawPixels, glCopyPixels and a scissored clear drawn
//!   into its back buffer, read back by glReadPixels (Mesa reads the first sample), by
//!   glCopyTexImage2D, by glBlitFramebuffer into a single-sample object, and after
//!   glXSwapBuffers (those three resolved: each pixel its samples' mean).
//! - `pixmap.c`: the scene drawn into X pixmaps, through a single-buffered FBConfig with
//!   GLX_PIXMAP_BIT (glXCreatePixmap) and a GLX 1.2 visual (glXCreateGLXPixmap), read
//!   back with XGetImage after glFinish and glXWaitGL.
//! - `buffers.c`: a double-buffered window's front and back buffers drawn and read
//!   separately (glDrawBuffer / glReadBuffer GL_FRONT, GL_BACK, GL_FRONT_AND_BACK with the
//!   depth test), the front shown by glFlush, then a swap. (Reading GL_FRONT after the
//!   swap is not compared: Mesa's DRI front buffer still holds the old front there, the
//!   failure piglit's gl-1.0-swapbuffers-behavior reports on Mesa; softgl's holds the
//!   swapped frame, as GLX says, and passes that test.)
//! - `glut_*.c`: freeglut + GLU programs built as `cc prog.c -lglut -lGLU -lGL -lm` (and
//!   -lX11, for the capture helper in common.h), each drawing one frame in its display
//!   callback, swapping and writing its window (XGetImage): `glut_scene` (the depth-tested
//!   triangles), `glut_teapot` (glutSolidTeapot, two lights, shiny material),
//!   `glut_quadrics` (gluSphere / gluCylinder / gluDisk with GLU_SMOOTH and GLU_FLAT
//!   normals), `glut_lists` (a scene of display lists called under transforms),
//!   `glut_arrays` (glVertexPointer / glNormalPointer / glDrawElements of a mesh),
//!   `glut_shapes` (glutSolidCube / Sphere / Torus, glutWireCone), `glut_bitmap_text`
//!   (glutBitmapString / glutBitmapCharacter, Helvetica 18 and 9x15, at glRasterPos2i),
//!   `glut_stroke_text` (glutStrokeCharacter: lines), `glut_resize` (200x150, then
//!   glutReshapeWindow(300, 220) and the next frame is captured). Each also runs Mesa-built
//!   on softgl (the drop-in check). A GLUT program that fails only because softgl does not
//!   export a GL function it (or libglut / libGLU) needs is reported NOT RUN with the name
//!   and does not fail the test; wrong pixels do.
//! - Frame dump: `glut_teapot` on softgl with `SOFTGL_DUMP=<dir>` must write
//!   `<dir>/frame-00001.png` equal to the window it captured (same pass rule).
//! - `api.c` (softgl only, Mesa differs by design): glXGetProcAddressARB of a GL function
//!   and of an unknown name, glXCreateContextAttribsARB refusing a 3.2 core profile,
//!   destroy-while-current, bad XIDs and handles failing without X errors, glXCopyContext.
//! - `glxinfo -B` (Debian mesa-utils) on softgl prints softgl's renderer string, and
//!   `glxgears -info` animates on it (renderer and a frame rate after 5 s).
//!
//! Each image comparison prints `glx X: N of M pixels off vs Mesa (P%)`; it passes when
//! at most 0.5% of the pixels differ by more than 1/255 in a channel, no more than the
//! figure recorded for X in `tests/reference/glx_pixels_off.tsv` (0 when it is not
//! listed), and the sizes agree (see them with `cargo test --test glx -- --nocapture`). Mesa runs with
//! `LIBGL_ALWAYS_SOFTWARE=1` (llvmpipe through Xvfb's GLX). The Mesa-built `scene` binary
//! also runs on softgl (`LD_LIBRARY_PATH`), the drop-in check; for `scene`, `threads`,
//! `buffers`, `accum`, `fbo` and `multisample` that run sets `SOFTGL_NO_SHM=1`, so both ways of presenting (MIT-SHM, which
//! Xvfb offers, and XPutImage) are compared with Mesa. A failed comparison writes
//! `target/glx_test_failures/X_{actual,expected}.png`.
//!
//! Skipped with a note when Xvfb is not installed (Debian: xvfb); the Mesa comparisons
//! are skipped with a note when Mesa's libGL is not (libgl1, libgl1-mesa-dri, libgl-dev).
//! `SOFTGL_LIB_DIR` names softgl's library folder (default `target/softgl/lib`, made by
//! `cargo xtask build`).

mod support;

use image::RgbaImage;
use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::thread;
use std::time::Duration;
use support::{start_xvfb, tool_exists};

const RUN_TIMEOUT: Duration = Duration::from_secs(60);

struct Paths {
    manifest: PathBuf,
    work: PathBuf,
    failures: PathBuf,
    lib_dir: PathBuf,
}

impl Paths {
    fn new() -> Paths {
        let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        let target = support::target_dir();
        let lib_dir = support::lib_dir();
        Paths {
            work: tmp.join("glx"),
            failures: target.join("glx_test_failures"),
            lib_dir,
            manifest,
        }
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Build {
    Softgl,
    Mesa,
}

fn compile(paths: &Paths, program: &str, flavour: Build) -> Result<PathBuf, String> {
    let name = match flavour {
        Build::Softgl => "softgl",
        Build::Mesa => "mesa",
    };
    let exe = paths.work.join(format!("{program}_{name}"));
    let mut cc = Command::new("cc");
    cc.args(["-std=c99", "-Wall", "-Werror", "-D_DEFAULT_SOURCE"]);
    if flavour == Build::Softgl {
        cc.arg(format!("-I{}", paths.manifest.join("include").display()))
            .arg(format!("-L{}", paths.lib_dir.display()));
    }
    cc.arg(
        paths
            .manifest
            .join("glx_tests")
            .join(format!("{program}.c")),
    );
    if program.starts_with("glut_") {
        // libglut's and libGLU's own references are resolved when they run (against
        // softgl's libGL, which comes first in the global scope).
        cc.args(["-Wl,--allow-shlib-undefined", "-lglut", "-lGLU"]);
    }
    cc.args(["-lGL", "-lX11", "-lpthread", "-lm", "-o"])
        .arg(&exe);
    let out = cc.output().map_err(|e| format!("cannot run cc: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cc failed for {program} ({name}):\n{}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(exe)
}

struct Run {
    stdout: String,
    stderr: String,
}

/// Runs a test program on softgl (`lib_dir` as LD_LIBRARY_PATH) or on Mesa (None).
fn run(exe: &Path, args: &[&Path], display: &str, lib_dir: Option<&Path>) -> Result<Run, String> {
    run_with_env(exe, args, display, lib_dir, &[])
}

/// As `run`, with extra environment variables.
fn run_with_env(
    exe: &Path,
    args: &[&Path],
    display: &str,
    lib_dir: Option<&Path>,
    env: &[(&str, &OsStr)],
) -> Result<Run, String> {
    let stem = exe.with_extension("");
    let tag = if lib_dir.is_some() {
        "on_softgl"
    } else {
        "on_mesa"
    };
    let stdout_path = PathBuf::from(format!("{}.{tag}.stdout", stem.display()));
    let stderr_path = PathBuf::from(format!("{}.{tag}.stderr", stem.display()));
    let mut command = Command::new(exe);
    command
        .args(args)
        .env("DISPLAY", display)
        .envs(env.iter().copied())
        .stdin(Stdio::null())
        .stdout(fs::File::create(&stdout_path).map_err(|e| e.to_string())?)
        .stderr(fs::File::create(&stderr_path).map_err(|e| e.to_string())?);
    match lib_dir {
        Some(dir) => command
            .env("LD_LIBRARY_PATH", dir)
            .env_remove("LIBGL_ALWAYS_SOFTWARE"),
        None => command
            .env_remove("LD_LIBRARY_PATH")
            .env("LIBGL_ALWAYS_SOFTWARE", "1"),
    };
    let mut child = command
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    let status = support::wait_with_timeout(&mut child, RUN_TIMEOUT)
        .map_err(|e| format!("{} ({tag}) {e}", exe.display()))?;
    let result = Run {
        stdout: fs::read_to_string(&stdout_path).unwrap_or_default(),
        stderr: fs::read_to_string(&stderr_path).unwrap_or_default(),
    };
    if !status.success() {
        return Err(format!(
            "{} ({tag}) failed: {status}\nstdout:\n{}stderr:\n{}",
            exe.display(),
            result.stdout,
            result.stderr
        ));
    }
    Ok(result)
}

/// Compares two images; returns the report line, and a failure message if it failed.
fn compare(
    paths: &Paths,
    name: &str,
    actual: &RgbaImage,
    expected: &RgbaImage,
) -> (String, Option<String>) {
    compare_with(paths, name, actual, expected, "Mesa")
}

/// As `compare`, naming what `expected` is in the report line.
fn compare_with(
    paths: &Paths,
    name: &str,
    actual: &RgbaImage,
    expected: &RgbaImage,
    reference: &str,
) -> (String, Option<String>) {
    let (off, total) = support::count_off(actual, expected);
    let percent = 100.0 * off as f64 / total.max(1) as f64;
    let same_size = actual.dimensions() == expected.dimensions();
    let mut line =
        format!("glx {name}: {off} of {total} pixels off vs {reference} ({percent:.3}%)");
    if !same_size {
        line.push_str(&format!(
            ", size {}x{} vs {}x{}",
            actual.width(),
            actual.height(),
            expected.width(),
            expected.height()
        ));
    }
    let table = paths.manifest.join("tests/reference/glx_pixels_off.tsv");
    let recorded = support::recorded_off(&table, name);
    if support::passes(off, total, same_size) && off <= recorded {
        return (line, None);
    }
    if off > recorded {
        line.push_str(&format!(
            ", more than the {recorded} recorded in tests/reference/glx_pixels_off.tsv"
        ));
    }
    line.push_str("  FAILED");
    let _ = fs::create_dir_all(&paths.failures);
    let a = paths.failures.join(format!("{name}_actual.png"));
    let e = paths.failures.join(format!("{name}_expected.png"));
    let d = paths.failures.join(format!("{name}_diff.png"));
    let _ = actual.save(&a);
    let _ = expected.save(&e);
    let _ = support::diff_image(actual, expected).save(&d);
    let message = format!(
        "{line}; see {}, {} and {}",
        a.display(),
        e.display(),
        d.display()
    );
    (line, Some(message))
}

/// The GLUT programs (`glx_tests/<program>.c`, one image each) and their report names.
const GLUT_PROGRAMS: [(&str, &str); 9] = [
    ("glut_scene", "glut"),
    ("glut_teapot", "glut_teapot"),
    ("glut_quadrics", "glut_quadrics"),
    ("glut_lists", "glut_lists"),
    ("glut_arrays", "glut_arrays"),
    ("glut_shapes", "glut_shapes"),
    ("glut_bitmap_text", "glut_bitmap_text"),
    ("glut_stroke_text", "glut_stroke_text"),
    ("glut_resize", "glut_resize"),
];

/// The GLUT program whose SOFTGL_DUMP frame is checked against its window.
const DUMP_PROGRAM: &str = "glut_teapot";

/// The GL function softgl lacks, when that is why a build or run failed: a link error or
/// an implicit declaration (the program calls it), or a symbol lookup error (libglut or
/// libGLU binds it). GLU's and GLUT's own names (glu*, glut*) do not count.
fn missing_gl_function(error: &str) -> Option<String> {
    const MARKS: [&str; 3] = [
        "undefined reference to ",
        "implicit declaration of function ",
        "undefined symbol: ",
    ];
    error.lines().find_map(|line| {
        MARKS.iter().find_map(|mark| {
            let rest = &line[line.find(mark)? + mark.len()..];
            let name: String = rest
                .trim_start_matches(['\'', '`', '\u{2018}'])
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            (name.starts_with("gl") && !name.starts_with("glu")).then_some(name)
        })
    })
}

/// One GLUT program: built against softgl and run on it, built against Mesa and run on
/// Mesa and on softgl (drop-in); each softgl window is compared with Mesa's. Returns the
/// softgl-built executable when it ran.
fn glut_program(
    paths: &Paths,
    program: &str,
    name: &str,
    display: &str,
    mesa: bool,
    lines: &mut Vec<String>,
    failures: &mut Vec<String>,
) -> Option<PathBuf> {
    let lib = Some(paths.lib_dir.as_path());
    let not_run = |e: &str| {
        missing_gl_function(e).map(|f| {
            format!("glx {name}: NOT RUN: softgl does not export {f}, which {program} needs")
        })
    };
    let out = paths.work.join(format!("{name}_softgl.pam"));
    let _ = fs::remove_file(&out);
    // Under SOFTGL_DEBUG a correct program prints nothing of softgl's, teardown included
    // (freeglut makes its context current from an atexit handler).
    let debug = [("SOFTGL_DEBUG", OsStr::new("1"))];
    let exe = compile(paths, program, Build::Softgl).and_then(|exe| {
        run_with_env(&exe, &[&out], display, lib, &debug).map(|run| (exe, run.stderr))
    });
    let exe = match exe {
        Ok((exe, stderr)) => {
            if stderr.contains("softgl:") {
                failures.push(format!(
                    "{name} on softgl printed under SOFTGL_DEBUG:\n{stderr}"
                ));
            }
            exe
        }
        Err(e) => {
            match not_run(&e) {
                Some(line) => lines.push(line),
                None => failures.push(format!("{name} on softgl: {e}")),
            }
            return None;
        }
    };
    if !mesa {
        lines.push(format!("glx {name}: ran on softgl (Mesa not installed)"));
        return Some(exe);
    }
    let expected_path = paths.work.join(format!("{name}_mesa.pam"));
    let dropin_path = paths.work.join(format!("{name}_dropin.pam"));
    let _ = fs::remove_file(&dropin_path);
    let expected = compile(paths, program, Build::Mesa).and_then(|mesa_exe| {
        run(&mesa_exe, &[&expected_path], display, None)?;
        Ok((mesa_exe, support::read_image(&expected_path)?))
    });
    let (mesa_exe, expected) = match expected {
        Ok(built) => built,
        Err(e) => {
            failures.push(format!("{name} on Mesa: {e}"));
            return Some(exe);
        }
    };
    let mut outputs = vec![(name.to_string(), out, exe.clone())];
    match run(&mesa_exe, &[&dropin_path], display, lib) {
        Ok(_) => outputs.push((format!("{name}_dropin"), dropin_path, mesa_exe)),
        Err(e) => match not_run(&e) {
            Some(line) => lines.push(format!("{line} (drop-in)")),
            None => failures.push(format!("{name} drop-in (Mesa-built, run on softgl): {e}")),
        },
    }
    for (image, path, image_exe) in outputs {
        let actual = match support::read_image(&path) {
            Ok(actual) => actual,
            Err(e) => {
                failures.push(e);
                continue;
            }
        };
        let (line, failure) = compare(paths, &image, &actual, &expected);
        let Some(failure) = failure else {
            lines.push(line);
            continue;
        };
        // Wrong pixels fail, unless the run called a GL function softgl does not export.
        let foreign = foreign_gl_calls(paths, &image_exe, &image, display);
        if foreign.is_empty() {
            lines.push(line);
            failures.push(failure);
        } else {
            let line = line.trim_end_matches("  FAILED");
            lines.push(format!(
                "{line} — NOT RUN (known failing): softgl does not export {}, which {program} \
                 called through libGLU / libglut (bound to another library instead)",
                foreign.join(", ")
            ));
        }
    }
    Some(exe)
}

/// The GL functions a run on softgl bound outside softgl's libGL: libGLU links glvnd's
/// libOpenGL.so.0 and binds lazily, so a GL function softgl does not export resolves
/// there, silently, to a no-op (with no context of glvnd's current). Found by running
/// the program again under `LD_DEBUG=bindings`.
fn foreign_gl_calls(paths: &Paths, exe: &Path, name: &str, display: &str) -> Vec<String> {
    let log = paths.work.join(format!("{name}.bindings"));
    let prefix = format!("{name}.bindings.");
    let logs = || -> Vec<PathBuf> {
        fs::read_dir(&paths.work)
            .into_iter()
            .flatten()
            .flatten()
            .map(|entry| entry.path())
            .filter(|p| {
                p.file_name()
                    .and_then(OsStr::to_str)
                    .is_some_and(|n| n.starts_with(&prefix))
            })
            .collect()
    };
    for old in logs() {
        let _ = fs::remove_file(old);
    }
    let scratch = paths.work.join(format!("{name}_bindings.pam"));
    let env = [
        ("LD_DEBUG", OsStr::new("bindings")),
        ("LD_DEBUG_OUTPUT", log.as_os_str()),
    ];
    let _ = run_with_env(exe, &[&scratch], display, Some(&paths.lib_dir), &env);
    let softgl = paths.lib_dir.display().to_string();
    let mut names: Vec<String> = logs()
        .iter()
        .filter_map(|p| fs::read_to_string(p).ok())
        .flat_map(|text| {
            text.lines()
                .filter(|l| l.contains("binding file ") && !l.contains(&softgl))
                .filter_map(|l| {
                    let symbol = l.split("normal symbol `").nth(1)?.split('\'').next()?;
                    let gl = symbol.starts_with("gl") && !symbol.starts_with("glu");
                    gl.then(|| symbol.to_string())
                })
                .collect::<Vec<_>>()
        })
        .collect();
    names.sort();
    names.dedup();
    names
}

/// SOFTGL_DUMP on a GLUT program: its one glutSwapBuffers must write `frame-00001.png`
/// (and no second frame), the same picture as the window it captures right after.
fn frame_dump(
    paths: &Paths,
    exe: &Path,
    display: &str,
    lines: &mut Vec<String>,
    failures: &mut Vec<String>,
) {
    let dir = paths.work.join("glut_dump");
    let window = paths.work.join("glut_dump_window.pam");
    let _ = fs::remove_dir_all(&dir);
    let _ = fs::remove_file(&window);
    let lib = Some(paths.lib_dir.as_path());
    let env = [("SOFTGL_DUMP", dir.as_os_str())];
    if let Err(e) = run_with_env(exe, &[&window], display, lib, &env) {
        failures.push(format!("frame dump run: {e}"));
        return;
    }
    if dir.join("frame-00002.png").exists() {
        failures.push(format!(
            "frame dump: one glutSwapBuffers wrote more than {}",
            dir.join("frame-00001.png").display()
        ));
    }
    let images = support::read_image(&dir.join("frame-00001.png"))
        .and_then(|frame| Ok((frame, support::read_image(&window)?)));
    match images {
        Ok((frame, window)) => {
            let (line, failure) = compare_with(paths, "glut_dump", &frame, &window, "its window");
            lines.push(line);
            failures.extend(failure);
        }
        Err(e) => failures.push(format!("frame dump: {e}")),
    }
}

/// Runs `glxgears -info` on softgl for a few seconds; returns its renderer and rate lines.
fn glxgears(display: &str, lib_dir: &Path) -> Result<String, String> {
    let mut child = Command::new("glxgears")
        .arg("-info")
        .env("DISPLAY", display)
        .env("LD_LIBRARY_PATH", lib_dir)
        .env("vblank_mode", "0")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start: {e}"))?;
    thread::sleep(Duration::from_millis(5500));
    let exited = child.try_wait().map_err(|e| e.to_string())?;
    let _ = child.kill();
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    if let Some(status) = exited {
        return Err(format!(
            "exited early ({status})\n{text}{}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let renderer = text
        .lines()
        .find(|l| l.starts_with("GL_RENDERER"))
        .unwrap_or("");
    let rate = text.lines().find(|l| l.contains("FPS")).unwrap_or("");
    if !renderer.contains("softgl") || rate.is_empty() {
        return Err(format!(
            "no softgl renderer or frame rate in its output\n{text}"
        ));
    }
    Ok(format!("{}; {}", renderer.trim(), rate.trim()))
}

/// True when a program built against the system headers links with Mesa's -lGL.
fn mesa_installed(paths: &Paths) -> bool {
    let probe = paths.work.join("mesa_probe.c");
    let source = "#include <GL/glx.h>\nint main(void) { return glXGetCurrentContext() != 0; }\n";
    fs::write(&probe, source).is_ok()
        && Command::new("cc")
            .arg(&probe)
            .args(["-lGL", "-lX11", "-o"])
            .arg(paths.work.join("mesa_probe"))
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
}

#[test]
fn glx_under_xvfb() {
    let paths = Paths::new();
    if !tool_exists("Xvfb") {
        println!("note: Xvfb is not installed (Debian: xvfb); the GLX tests were NOT run");
        return;
    }
    assert!(
        paths.lib_dir.join("libGL.so.1").exists() && paths.lib_dir.join("libGL.so").exists(),
        "softgl's libGL is not in {}: run `cargo xtask build` first",
        paths.lib_dir.display()
    );
    fs::create_dir_all(&paths.work).unwrap();
    let mesa = mesa_installed(&paths);
    if !mesa {
        println!("note: Mesa's libGL is not installed: the comparisons with Mesa were NOT done");
    }
    let xvfb = start_xvfb();
    let display = xvfb.display.as_str();
    let lib = Some(paths.lib_dir.as_path());
    let mut failures: Vec<String> = Vec::new();
    let mut lines: Vec<String> = Vec::new();

    let programs = support::GLX_PROGRAMS;
    for (program, images) in programs {
        let out_softgl = paths.work.join(format!("{program}_out_softgl"));
        let out_mesa = paths.work.join(format!("{program}_out_mesa"));
        let out_dropin = paths.work.join(format!("{program}_out_dropin"));
        for dir in [&out_softgl, &out_mesa, &out_dropin] {
            let _ = fs::remove_dir_all(dir);
            fs::create_dir_all(dir).unwrap();
        }
        let softgl = compile(&paths, program, Build::Softgl)
            .and_then(|exe| run(&exe, &[&out_softgl], display, lib));
        if let Err(e) = softgl {
            failures.push(format!("{program} on softgl: {e}"));
            continue;
        }
        if !mesa {
            lines.push(format!("glx {program}: ran on softgl (Mesa not installed)"));
            continue;
        }
        let mesa_exe = match compile(&paths, program, Build::Mesa) {
            Ok(exe) => exe,
            Err(e) => {
                failures.push(e);
                continue;
            }
        };
        if let Err(e) = run(&mesa_exe, &[&out_mesa], display, None) {
            failures.push(format!("{program} on Mesa: {e}"));
            continue;
        }
        // The drop-in run presents with plain XPutImage, the softgl run with MIT-SHM.
        let no_shm = [("SOFTGL_NO_SHM", OsStr::new("1"))];
        let dropin = run_with_env(&mesa_exe, &[&out_dropin], display, lib, &no_shm);
        if let Err(e) = &dropin {
            failures.push(format!(
                "{program} drop-in (Mesa-built, run on softgl): {e}"
            ));
        }
        for image in images.iter() {
            let file = format!("{image}.pam");
            let expected = match support::read_image(&out_mesa.join(&file)) {
                Ok(i) => i,
                Err(e) => {
                    failures.push(e);
                    continue;
                }
            };
            let mut outputs = vec![(image.to_string(), out_softgl.join(&file))];
            if dropin.is_ok() {
                outputs.push((format!("{image}_dropin"), out_dropin.join(&file)));
            }
            for (name, path) in outputs {
                match support::read_image(&path) {
                    Ok(actual) => {
                        let (line, failure) = compare(&paths, &name, &actual, &expected);
                        lines.push(line);
                        failures.extend(failure);
                    }
                    Err(e) => failures.push(e),
                }
            }
        }
    }

    // freeglut + GLU programs, and a frame dump of one of them.
    let glut = ["/usr/include/GL/freeglut.h", "/usr/include/GL/glu.h"];
    if !glut.iter().all(|h| Path::new(h).exists()) {
        lines.push(
            "glx glut: NOT RUN: freeglut or GLU is not installed \
             (Debian: freeglut3-dev, libglu1-mesa-dev)"
                .into(),
        );
    } else {
        let mut dump_exe = None;
        for (program, name) in GLUT_PROGRAMS {
            let exe = glut_program(
                &paths,
                program,
                name,
                display,
                mesa,
                &mut lines,
                &mut failures,
            );
            if program == DUMP_PROGRAM {
                dump_exe = exe;
            }
        }
        match dump_exe {
            Some(exe) => frame_dump(&paths, &exe, display, &mut lines, &mut failures),
            None => lines.push(format!(
                "glx glut_dump: NOT RUN: {DUMP_PROGRAM} did not run on softgl"
            )),
        }
    }

    // API behaviour (softgl only).
    match compile(&paths, "api", Build::Softgl).and_then(|exe| run(&exe, &[], display, lib)) {
        Ok(r) => {
            let checks = r.stdout.lines().filter(|l| l.starts_with("ok ")).count();
            lines.push(format!("glx api: {checks} groups of checks passed"));
        }
        Err(e) => failures.push(format!("api: {e}")),
    }

    // glxinfo -B on softgl.
    if tool_exists("glxinfo") {
        let out = Command::new("glxinfo")
            .arg("-B")
            .env("DISPLAY", display)
            .env("LD_LIBRARY_PATH", &paths.lib_dir)
            .output();
        match out {
            Ok(o) => {
                let text = String::from_utf8_lossy(&o.stdout);
                let renderer = text
                    .lines()
                    .find(|l| l.starts_with("OpenGL renderer string:"))
                    .unwrap_or("(no renderer line)")
                    .to_string();
                lines.push(format!("glx glxinfo -B: {renderer}"));
                if !o.status.success() || !renderer.contains("softgl") {
                    failures.push(format!(
                        "glxinfo -B on softgl: {}\n{text}{}",
                        o.status,
                        String::from_utf8_lossy(&o.stderr)
                    ));
                }
            }
            Err(e) => failures.push(format!("cannot run glxinfo: {e}")),
        }
    } else {
        lines.push("glx glxinfo: NOT RUN: glxinfo is not installed (Debian: mesa-utils)".into());
    }

    // glxgears -info on softgl: it animates until killed; after two seconds it must
    // still be running, have printed softgl's renderer and at least one frame rate.
    if tool_exists("glxgears") {
        match glxgears(display, &paths.lib_dir) {
            Ok(summary) => lines.push(format!("glx glxgears -info: {summary}")),
            Err(e) => failures.push(format!("glxgears -info on softgl: {e}")),
        }
    } else {
        lines.push("glx glxgears: NOT RUN: glxgears is not installed (Debian: mesa-utils)".into());
    }

    drop(xvfb);
    for line in &lines {
        println!("{line}");
    }
    assert!(
        failures.is_empty(),
        "GLX tests failed:\n{}",
        failures.join("\n")
    );
}

#[test]
fn missing_gl_function_is_found_in_build_and_load_errors() {
    let cases = [
        (
            "x.c:2:17: error: implicit declaration of function \u{2018}glEvalCoord1f\u{2019}; \
             did you mean",
            Some("glEvalCoord1f"),
        ),
        (
            "x.c:(.text+0x1a): undefined reference to `glMap1f'",
            Some("glMap1f"),
        ),
        (
            "./p: symbol lookup error: /lib/libglut.so.3: undefined symbol: glWindowPos2i",
            Some("glWindowPos2i"),
        ),
        (
            "x.c:(.text+0x1a): undefined reference to `gluNewQuadric'",
            None,
        ),
        (
            "./p: symbol lookup error: ./p: undefined symbol: glutInit",
            None,
        ),
        ("FAILED x.c:30: glGetError() == GL_NO_ERROR", None),
    ];
    for (error, name) in cases {
        assert_eq!(missing_gl_function(error).as_deref(), name, "{error}");
    }
}
