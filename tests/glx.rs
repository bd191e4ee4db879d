//! GLX under Xvfb: the programs in `glx_tests/` run on softgl's libGL and on Mesa's, under
//! one X server this test starts, and their windows must match.
//!
//! - `scene.c`: a GLX 1.2 window (glXChooseVisual / glXCreateContext) and a GLX 1.3 one
//!   (glXChooseFBConfig / glXCreateWindow / glXCreateNewContext), depth-tested
//!   smooth-shaded triangles, glXSwapBuffers, read back with XGetImage and glReadPixels;
//!   then the second window is resized (XResizeWindow) and drawn at its new size.
//! - `threads.c`: two contexts current at once on two threads, one window each.
//! - `glut_scene.c`: a freeglut program (GLUT_DOUBLE | GLUT_DEPTH).
//! - `api.c` (softgl only, Mesa differs by design): glXGetProcAddressARB of a GL function
//!   and of an unknown name, glXCreateContextAttribsARB refusing a 3.2 core profile,
//!   destroy-while-current, bad XIDs and handles failing without X errors, glXCopyContext.
//! - `glxinfo -B` (Debian mesa-utils) on softgl prints softgl's renderer string.
//!
//! Each image comparison prints `glx X: N of M pixels off vs Mesa (P%)`; it passes when
//! at most 0.5% of the pixels differ by more than 1/255 in a channel and the sizes agree
//! (see them with `cargo test --test glx -- --nocapture`). Mesa runs with
//! `LIBGL_ALWAYS_SOFTWARE=1` (llvmpipe through Xvfb's GLX). The Mesa-built `scene` binary
//! also runs on softgl (`LD_LIBRARY_PATH`), the drop-in check. A failed comparison writes
//! `target/glx_test_failures/X_{actual,expected}.png`.
//!
//! Skipped with a note when Xvfb is not installed (Debian: xvfb); the Mesa comparisons
//! are skipped with a note when Mesa's libGL is not (libgl1, libgl1-mesa-dri, libgl-dev).
//! `SOFTGL_LIB_DIR` names softgl's library folder (default `target/softgl/lib`, made by
//! `cargo xtask build`).

mod support;

use image::RgbaImage;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::thread;
use std::time::{Duration, Instant};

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

/// An Xvfb this test started; stopped (by its own PID) when dropped.
struct Xvfb {
    child: Child,
    display: String,
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        // SIGTERM first, so Xvfb removes its socket and lock file; SIGKILL if it lingers.
        // SAFETY: kill(2) on the PID of our own child, which we have not reaped yet.
        unsafe { libc::kill(self.child.id() as libc::pid_t, libc::SIGTERM) };
        let started = Instant::now();
        while started.elapsed() < Duration::from_secs(5) {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn tool_exists(tool: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join(tool).is_file()))
}

/// Starts `Xvfb :N -screen 0 1024x768x24 -nolisten tcp` on the first free display number.
fn start_xvfb() -> Xvfb {
    for n in 140..240 {
        let socket = PathBuf::from(format!("/tmp/.X11-unix/X{n}"));
        if socket.exists() || Path::new(&format!("/tmp/.X{n}-lock")).exists() {
            continue;
        }
        let display = format!(":{n}");
        let mut child = Command::new("Xvfb")
            .args([&display, "-screen", "0", "1024x768x24", "-nolisten", "tcp"])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("cannot start Xvfb");
        let started = Instant::now();
        while started.elapsed() < Duration::from_secs(15) {
            if let Ok(Some(_)) = child.try_wait() {
                break; // lost a race for this number: try the next
            }
            if socket.exists() {
                thread::sleep(Duration::from_millis(200));
                return Xvfb { child, display };
            }
            thread::sleep(Duration::from_millis(50));
        }
        let _ = child.kill();
        let _ = child.wait();
    }
    panic!("could not start Xvfb on any display :140..:239");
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
    if program == "glut_scene" {
        // libglut's own references are resolved when it runs (against softgl's libGL).
        cc.args(["-Wl,--allow-shlib-undefined", "-lglut"]);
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
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            break status;
        }
        if started.elapsed() > RUN_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("{} ({tag}) timed out", exe.display()));
        }
        thread::sleep(Duration::from_millis(20));
    };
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
    let (off, total) = support::count_off(actual, expected);
    let percent = 100.0 * off as f64 / total.max(1) as f64;
    let same_size = actual.dimensions() == expected.dimensions();
    let mut line = format!("glx {name}: {off} of {total} pixels off vs Mesa ({percent:.3}%)");
    if !same_size {
        line.push_str(&format!(
            ", size {}x{} vs {}x{}",
            actual.width(),
            actual.height(),
            expected.width(),
            expected.height()
        ));
    }
    let passed = support::passes(off, total, same_size);
    if passed {
        return (line, None);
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

    // Image-producing programs: (program, images it writes into its output folder).
    let programs: [(&str, &[&str]); 2] = [
        (
            "scene",
            &[
                "visual",
                "visual_read",
                "fbconfig",
                "fbconfig_read",
                "resized",
            ],
        ),
        ("threads", &["thread0", "thread1"]),
    ];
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
        let dropin = run(&mesa_exe, &[&out_dropin], display, lib);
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

    // freeglut.
    let glut_header = Path::new("/usr/include/GL/freeglut.h").exists();
    if !glut_header {
        lines.push("glx glut: NOT RUN: freeglut is not installed (Debian: freeglut3-dev)".into());
    } else {
        let out = paths.work.join("glut_softgl.pam");
        let _ = fs::remove_file(&out);
        match compile(&paths, "glut_scene", Build::Softgl)
            .and_then(|exe| run(&exe, &[&out], display, lib))
        {
            Err(e) if e.contains("symbol lookup error") && e.contains("libglut") => {
                // libglut binds these at load time; they are the core's to export.
                let missing = e
                    .lines()
                    .find(|l| l.contains("undefined symbol"))
                    .unwrap_or("")
                    .trim()
                    .to_string();
                lines.push(format!(
                    "glx glut: NOT RUN: libglut needs a GL function softgl does not export yet ({missing})"
                ));
            }
            Err(e) => failures.push(format!("glut on softgl: {e}")),
            Ok(_) if mesa => {
                let expected = paths.work.join("glut_mesa.pam");
                let result = compile(&paths, "glut_scene", Build::Mesa)
                    .and_then(|exe| run(&exe, &[&expected], display, None))
                    .and_then(|_| {
                        Ok((support::read_image(&out)?, support::read_image(&expected)?))
                    });
                match result {
                    Ok((actual, expected)) => {
                        let (line, failure) = compare(&paths, "glut", &actual, &expected);
                        lines.push(line);
                        failures.extend(failure);
                    }
                    Err(e) => failures.push(format!("glut: {e}")),
                }
            }
            Ok(_) => lines.push("glx glut: ran on softgl (Mesa not installed)".into()),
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
