//! EGL through libglvnd: the programs in `egl_tests/`, built as `cc prog.c -lEGL -lOpenGL`
//! against Debian's libglvnd, run once with softgl's vendor library
//! (`__EGL_VENDOR_LIBRARY_FILENAMES=<lib>/softgl_egl.json`, written by `cargo xtask
//! build`) and once with Mesa's (`/usr/share/glvnd/egl_vendor.d/50_mesa.json`,
//! `EGL_PLATFORM=surfaceless LIBGL_ALWAYS_SOFTWARE=1`: llvmpipe), and compared.
//!
//! - `pbuffer.c`, on the surfaceless and device platforms and eglGetDisplay's default
//!   display: an RGBA8 / depth 24 / stencil 8 pbuffer, a depth-tested smooth-shaded
//!   scene read back with glReadPixels, then the context surfaceless and a second context
//!   made current first without a surface. softgl's run must report softgl's
//!   GL_RENDERER; stdout (EGL and GL state) must equal Mesa's, and the images may have
//!   no pixel off (a channel differing by more than 1 of 255, as `tests/c_tests.rs`).
//! - `errors.c`, on both platforms: the error of each bad call, which must equal Mesa's
//!   (calls where Mesa's error is not the spec's print to stderr and are not compared).
//! - The `c_tests/` scenes that need no more of OSMesa than `ct_open` (all but
//!   `NOT_ON_EGL` and those whose source names OSMesa), each built with
//!   `egl_tests/osmesa_on_egl.c` (ct_open's OSMesa calls on an EGL pbuffer;
//!   `OSMESA_ON_EGL_PLATFORM` picks the surfaceless or the device platform) and run on
//!   softgl's EGL on both platforms. On each, the image, stdout and raw records must be
//!   byte for byte those of the same scene built and run on softgl's libOSMesa as
//!   `tests/c_tests.rs` does (any byte off fails, with the count of differing pixels and
//!   `<scene>_<platform>.vs_osmesa.{actual,expected,diff}.png` in the scratch folder);
//!   and on Mesa's EGL on both platforms, stdout must equal softgl's and the image have
//!   no more pixels off than the scene's OSMesa figure in
//!   `tests/reference/pixels_off.tsv`. Measured (Mesa 22.3): 126 scenes built; on each
//!   platform all 126 identical to softgl's OSMesa, all 126 as Mesa's EGL, 117 with 0
//!   pixels off and 9 at their OSMesa figures (none of the 126 writes raw records today).
//!   The one difference found was the default GL_DRAW_BUFFER / GL_READ_BUFFER (GL_BACK
//!   on an EGL pbuffer, which is always back-buffered, in Mesa's EGL too; GL_FRONT on an
//!   OSMesa buffer): the shim gives a context OSMesa's GL_FRONT the first time it is made
//!   current.
//!
//! - `x11_window.c`, under a private Xvfb, once with eglGetDisplay(Display *) and once
//!   with eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR): a window surface on an X window of
//!   the default visual, a scene shown with eglSwapBuffers, the window resized and drawn
//!   again, read back with XGetImage. softgl must report its GL_RENDERER and
//!   EGL_BAD_NATIVE_WINDOW for an XID that is no window (a call Mesa 22.3 crashes on, so
//!   run on softgl only); stdout must equal Mesa's and the images have no pixel off.
//!
//!   `default` makes the display with eglGetDisplay(EGL_DEFAULT_DISPLAY) ($DISPLAY).
//! - `x11_pixmap.c`, the same way: a pixmap surface (eglCreatePixmapSurface or
//!   eglCreatePlatformPixmapSurface) on an X pixmap of the default visual's depth, the
//!   scene drawn and finished (glFinish, eglWaitGL), read back with XGetImage; the
//!   spec's errors on stdout, and on softgl only those Mesa 22.3 does not check (a bad
//!   XID, on which it crashes; a window; a pixmap of another depth: EGL_BAD_MATCH).
//!   Its `copy` run (softgl only) draws into a pbuffer and copies it into the pixmap with
//!   eglCopyBuffers; the image must be Mesa's pixmap surface's.
//! - `default_display.c`: which platform EGL_DEFAULT_DISPLAY and a NULL X11 display
//!   give with and without $DISPLAY and EGL_PLATFORM, as Mesa's.
//!
//! - `glfw_scene.c`: a GLFW 3.3 window (libglfw3) drawn through GLFW's GLX backend and
//!   its EGL one, each compared with the same program on Mesa.
//!
//! - `multisample.c`: 4-sample configs (EGL_SAMPLE_BUFFERS 1, EGL_SAMPLES 4): an X11
//!   window under a private Xvfb, shown with eglSwapBuffers (resolved: each pixel its
//!   samples' mean) and read with glReadPixels (the first sample, as Mesa's), and a
//!   surfaceless pbuffer read with glReadPixels and glCopyTexImage2D (resolved); stdout
//!   (the sample counts) must equal Mesa's and the images have no pixel off.
//!
//! - `pyopengl_egl.py`: PyOpenGL 4 with `PYOPENGL_PLATFORM=egl`, a pbuffer scene and
//!   GL_KHR_debug (PyOpenGL's error checking through debug output, a program's own
//!   callback, labels); stdout must equal Mesa's and the image have no pixel off.
//!
//! Skipped with a note when libglvnd's EGL (libegl-dev, libopengl-dev) is missing; the
//! Mesa comparison when Mesa's EGL (libegl-mesa0) is; the X11 test when Xvfb or the
//! libX11 headers are; the GLFW test when libglfw3-dev is; the PyOpenGL test when
//! PyOpenGL 4 is.

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

const RUN_TIMEOUT: Duration = Duration::from_secs(60);
const MESA_VENDOR: &str = "/usr/share/glvnd/egl_vendor.d/50_mesa.json";

struct Setup {
    work: PathBuf,
    softgl_vendor: PathBuf,
}

fn setup() -> Option<Setup> {
    if !Path::new("/usr/include/EGL/egl.h").exists() {
        eprintln!(
            "egl: SKIPPED: no <EGL/egl.h> (Debian: apt-get install libegl-dev libopengl-dev)"
        );
        return None;
    }
    let softgl_vendor = support::lib_dir().join("softgl_egl.json");
    assert!(
        softgl_vendor.exists(),
        "{} is missing: run `cargo xtask build` first (cargo xtask test does)",
        softgl_vendor.display()
    );
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("egl");
    std::fs::create_dir_all(&work).expect("scratch folder");
    Some(Setup {
        work,
        softgl_vendor,
    })
}

/// Builds `egl_tests/<program>.c` against libglvnd; None (with a note) when it cannot
/// be linked for want of libglvnd's libraries.
fn compile(setup: &Setup, program: &str) -> Option<PathBuf> {
    let source = manifest().join("egl_tests").join(format!("{program}.c"));
    build(setup, program, &[source], &[])
}

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Links `sources` (with `c_tests/` on the include path) into `name` against libglvnd.
fn build(setup: &Setup, name: &str, sources: &[PathBuf], libs: &[&str]) -> Option<PathBuf> {
    let exe = setup.work.join(name);
    let out = Command::new("cc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-D_DEFAULT_SOURCE",
        ])
        .arg(format!("-I{}", manifest().join("c_tests").display()))
        .arg(format!("-I{}", manifest().join("egl_tests").display()))
        .args(sources)
        .args(["-lEGL", "-lOpenGL"])
        .args(libs)
        .args(["-lpthread", "-lm", "-o"])
        .arg(&exe)
        .output()
        .expect("cc runs");
    if !out.status.success() {
        let stderr = String::from_utf8_lossy(&out.stderr);
        if stderr.contains("cannot find -lEGL") || stderr.contains("cannot find -lOpenGL") {
            eprintln!("egl: SKIPPED: libglvnd's libEGL / libOpenGL are missing (Debian: apt-get install libegl-dev libopengl-dev)");
            return None;
        }
        panic!("cc failed for {name}:\n{stderr}");
    }
    Some(exe)
}

#[derive(Clone, Copy, PartialEq)]
enum Vendor {
    Softgl,
    Mesa,
}

struct Run {
    stdout: String,
    stderr: String,
}

/// Runs `exe` with one vendor library; Err with its output when it fails.
fn run(setup: &Setup, exe: &Path, args: &[&str], vendor: Vendor) -> Result<Run, String> {
    run_on(setup, exe, args, vendor, None)
}

/// [`run`], on X display `display` when there is one (then Mesa is not told to use the
/// surfaceless platform).
fn run_on(
    setup: &Setup,
    exe: &Path,
    args: &[&str],
    vendor: Vendor,
    display: Option<&str>,
) -> Result<Run, String> {
    run_with(setup, exe, args, vendor, display, &[])
}

/// An environment variable to set (Some) or remove (None).
type Var<'a> = (&'a str, Option<&'a str>);

/// [`run_on`], with the variables of `env` set or removed last.
fn run_with(
    setup: &Setup,
    exe: &Path,
    args: &[&str],
    vendor: Vendor,
    display: Option<&str>,
    env: &[Var],
) -> Result<Run, String> {
    let tag = match vendor {
        Vendor::Softgl => "softgl",
        Vendor::Mesa => "mesa",
    };
    let program = exe
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    // The first argument names the run: a platform, or the image's file name.
    let first = args.first().map(Path::new).and_then(Path::file_name);
    let stem = format!(
        "{program}_{}.{tag}",
        first.unwrap_or_default().to_string_lossy()
    );
    let stdout_path = setup.work.join(format!("{stem}.stdout"));
    let stderr_path = setup.work.join(format!("{stem}.stderr"));
    let mut command = Command::new(exe);
    command
        .args(args)
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("DISPLAY")
        .env_remove("__EGL_VENDOR_LIBRARY_DIRS")
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&stdout_path).map_err(|e| e.to_string())?)
        .stderr(std::fs::File::create(&stderr_path).map_err(|e| e.to_string())?);
    match vendor {
        Vendor::Softgl => command
            .env("__EGL_VENDOR_LIBRARY_FILENAMES", &setup.softgl_vendor)
            .env_remove("EGL_PLATFORM"),
        Vendor::Mesa => command
            .env("__EGL_VENDOR_LIBRARY_FILENAMES", MESA_VENDOR)
            .env("EGL_PLATFORM", "surfaceless")
            .env("LIBGL_ALWAYS_SOFTWARE", "1"),
    };
    if let Some(display) = display {
        command.env("DISPLAY", display).env_remove("EGL_PLATFORM");
    }
    for &(name, value) in env {
        match value {
            Some(v) => command.env(name, v),
            None => command.env_remove(name),
        };
    }
    let mut child = command
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    let status = support::wait_with_timeout(&mut child, RUN_TIMEOUT)
        .map_err(|e| format!("{} {args:?} on {tag} {e}", exe.display()))?;
    let result = Run {
        stdout: std::fs::read_to_string(&stdout_path).unwrap_or_default(),
        stderr: std::fs::read_to_string(&stderr_path).unwrap_or_default(),
    };
    if !status.success() {
        return Err(format!(
            "{} {args:?} on {tag} failed: {status}\nstdout:\n{}stderr:\n{}",
            exe.display(),
            result.stdout,
            result.stderr
        ));
    }
    Ok(result)
}

/// Runs `exe` on softgl's EGL (on X display `display` when there is one) and checks that
/// softgl rendered: the program prints `GL_RENDERER: ...` on stderr. Panics otherwise.
fn run_softgl(setup: &Setup, exe: &Path, args: &[&str], display: Option<&str>) -> Run {
    let run = run_on(setup, exe, args, Vendor::Softgl, display).unwrap_or_else(|e| panic!("{e}"));
    assert_renderer(&run, &format!("{} {args:?}", exe.display()));
    run
}

/// Checks that a run printed softgl's GL_RENDERER on stderr.
fn assert_renderer(run: &Run, what: &str) {
    assert!(
        run.stderr.contains("GL_RENDERER: softgl"),
        "{what}: softgl's vendor library did not render:\nstdout:\n{}stderr:\n{}",
        run.stdout,
        run.stderr
    );
}

/// Runs `exe` on Mesa's EGL; None, with a note, when Mesa fails there (the comparison
/// is skipped, not failed: it is Mesa's setup that is missing).
fn run_mesa(setup: &Setup, exe: &Path, args: &[&str]) -> Option<Run> {
    run(setup, exe, args, Vendor::Mesa)
        .map_err(|e| eprintln!("egl {args:?}: Mesa comparison SKIPPED: Mesa's EGL failed: {e}"))
        .ok()
}

/// Whether Mesa's EGL is there to compare with (a note when not).
fn mesa_available() -> bool {
    let there = Path::new(MESA_VENDOR).exists();
    if !there {
        eprintln!(
            "egl: Mesa comparison SKIPPED: no {MESA_VENDOR} (Debian: apt-get install libegl-mesa0)"
        );
    }
    there
}

/// The scratch folder, `egl_tests/<program>.c` built, and whether Mesa's EGL is there;
/// None (with a note) when libglvnd's EGL is missing.
fn prepare(program: &str) -> Option<(Setup, PathBuf, bool)> {
    let setup = setup()?;
    let exe = compile(&setup, program)?;
    Some((setup, exe, mesa_available()))
}

/// The first line where two outputs differ.
/// Compares a program's run on softgl with its run on Mesa (`runs`), their stdout and
/// the images they wrote (`images`): no line and no pixel may differ. A Mesa run that
/// did not use llvmpipe is no reference: the comparison is skipped with a note.
fn compare_with_mesa(
    setup: &Setup,
    (program, platform): (&str, &str),
    (softgl, expected): (&Run, &Run),
    (softgl_image, mesa_image): (&Path, &Path),
    failures: &mut Vec<String>,
) {
    if !expected.stderr.contains("llvmpipe") {
        eprintln!("egl {program} {platform}: Mesa comparison SKIPPED: Mesa did not use llvmpipe");
        return;
    }
    if let Some(d) = first_difference(&softgl.stdout, &expected.stdout) {
        failures.push(format!("{platform}: stdout differs at {d}"));
    }
    let a = support::read_image(softgl_image).expect("softgl's image");
    let e = support::read_image(mesa_image).expect("Mesa's image");
    let (off, total) = support::count_off(&a, &e);
    println!("egl {program} {platform}: {off} of {total} pixels off vs Mesa");
    if off != 0 || a.dimensions() != e.dimensions() {
        let diff = setup.work.join(format!("{program}_{platform}.diff.png"));
        let _ = support::diff_image(&a, &e).save(&diff);
        failures.push(format!(
            "{platform}: {off} of {total} pixels off vs Mesa (0 expected); see {}",
            diff.display()
        ));
    }
}

fn first_difference(actual: &str, expected: &str) -> Option<String> {
    let (a, e): (Vec<&str>, Vec<&str>) = (actual.lines().collect(), expected.lines().collect());
    (0..a.len().max(e.len())).find_map(|i| {
        let (x, y) = (a.get(i).copied(), e.get(i).copied());
        (x != y).then(|| format!("line {}: softgl {x:?}, Mesa {y:?}", i + 1))
    })
}

#[test]
fn pbuffer_scene_matches_mesa() {
    let Some((setup, exe, mesa)) = prepare("pbuffer") else {
        return;
    };
    let mut failures = Vec::new();
    for platform in ["surfaceless", "device", "default"] {
        let image = |tag: &str| setup.work.join(format!("pbuffer_{platform}.{tag}.pam"));
        let softgl_image = image("softgl");
        let path = softgl_image.to_str().expect("UTF-8 path");
        let softgl = run_softgl(&setup, &exe, &[platform, path], None);
        if !mesa {
            continue;
        }
        let mesa_image = image("mesa");
        let mesa_args = [platform, mesa_image.to_str().expect("UTF-8 path")];
        let Some(expected) = run_mesa(&setup, &exe, &mesa_args) else {
            continue;
        };
        let runs = (&softgl, &expected);
        let images = (softgl_image.as_path(), mesa_image.as_path());
        compare_with_mesa(&setup, ("pbuffer", platform), runs, images, &mut failures);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn errors_match_mesa() {
    let Some((setup, exe, mesa)) = prepare("errors") else {
        return;
    };
    for platform in ["surfaceless", "device"] {
        let softgl =
            run(&setup, &exe, &[platform], Vendor::Softgl).unwrap_or_else(|e| panic!("{e}"));
        assert!(softgl.stdout.contains("display ok"), "{}", softgl.stdout);
        if !mesa {
            continue;
        }
        let Some(expected) = run_mesa(&setup, &exe, &[platform]) else {
            continue;
        };
        let lines = expected.stdout.lines().count();
        if let Some(d) = first_difference(&softgl.stdout, &expected.stdout) {
            panic!("egl errors {platform}: {d}");
        }
        println!("egl errors {platform}: {lines} lines, all as Mesa's");
    }
}

/// Scenes that do not link with libglvnd's libOpenGL, on Mesa either: suffixed_names
/// calls the extensions' suffixed entry points, which libGL and libOSMesa export and
/// libOpenGL does not.
const NOT_ON_EGL: &[&str] = &["suffixed_names"];

/// The headless platforms `egl_tests/osmesa_on_egl.c` opens its display on (its
/// `OSMESA_ON_EGL_PLATFORM`).
const SCENE_PLATFORMS: [&str; 2] = ["surfaceless", "device"];

/// Every c_tests scene (but [`NOT_ON_EGL`]) that needs no more of OSMesa than
/// `c_tests/common.h`'s ct_open (RGBA, read back with glReadPixels), built with
/// `egl_tests/osmesa_on_egl.c` (those OSMesa calls on an EGL pbuffer) and run on softgl's
/// EGL on the surfaceless and the device platform. Each run must give what the same
/// scene gives through softgl's libOSMesa (built and run as `tests/c_tests.rs` does):
/// byte for byte the same image, stdout and raw records. Each is also run on Mesa's EGL
/// on both platforms: the same stdout, and no more pixels off than the scene has through
/// OSMesa (`tests/reference/pixels_off.tsv`).
#[test]
fn c_scenes_on_egl_match_osmesa_and_mesa() {
    let Some(setup) = setup() else { return };
    let mesa = mesa_available();
    let lib = support::lib_dir();
    let table = manifest().join("tests/reference/pixels_off.tsv");
    let shim = manifest().join("egl_tests/osmesa_on_egl.c");
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(manifest().join("c_tests"))
        .expect("c_tests/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .filter(|p| {
            let text = std::fs::read_to_string(p).unwrap_or_default();
            let stem = p.file_stem().unwrap_or_default().to_string_lossy();
            !text.contains("OSMesa") && !text.contains("OSMESA") && !NOT_ON_EGL.contains(&&*stem)
        })
        .collect();
    scenes.sort();
    // Per platform: scenes identical to OSMesa's, compared with Mesa, with 0 pixels off.
    let (mut identical, mut compared, mut exact) = ([0; 2], [0; 2], [0; 2]);
    let mut failures = Vec::new();
    for source in &scenes {
        let scene = source
            .file_stem()
            .expect("a name")
            .to_string_lossy()
            .into_owned();
        let name = format!("scene_{scene}");
        let Some(exe) = build(&setup, &name, &[source.clone(), shim.clone()], &[]) else {
            return;
        };
        let osmesa_exe = setup.work.join(format!("{name}_osmesa"));
        let osmesa = support::build_scene(source, &osmesa_exe, Some(&lib)).and_then(|()| {
            support::run_scene(&osmesa_exe, &osmesa_exe, Some(&lib), RUN_TIMEOUT)
                .map_err(|e| format!("on softgl's OSMesa {e}"))
        });
        let osmesa = match osmesa {
            Ok(files) => files,
            Err(e) => {
                failures.push(format!("{scene}: {e}"));
                continue;
            }
        };
        let mut line = format!("egl scene {scene}:");
        for (i, platform) in SCENE_PLATFORMS.into_iter().enumerate() {
            let image = |tag: &str| setup.work.join(format!("{name}_{platform}.{tag}.pam"));
            let (softgl_image, mesa_image) = (image("softgl"), image("mesa"));
            let raw = setup.work.join(format!("{name}_{platform}.softgl.raw"));
            let _ = std::fs::remove_file(&raw);
            let env = [
                ("OSMESA_ON_EGL_PLATFORM", Some(platform)),
                ("CT_RAW", Some(raw.to_str().expect("UTF-8"))),
            ];
            let args = [softgl_image.to_str().expect("UTF-8")];
            let softgl = match run_with(&setup, &exe, &args, Vendor::Softgl, None, &env) {
                Ok(run) => run,
                Err(e) => {
                    failures.push(format!("{scene} {platform}: {e}"));
                    continue;
                }
            };
            let egl = (&softgl, softgl_image.as_path(), raw.as_path());
            match identical_to_osmesa(&setup, (&name, platform), egl, &osmesa) {
                Ok(()) => {
                    identical[i] += 1;
                    line.push_str(&format!(" {platform} identical to OSMesa,"));
                }
                Err(e) => {
                    line.push_str(&format!(" {platform} NOT identical to OSMesa,"));
                    failures.push(format!("{scene} {platform}: {e}"));
                }
            }
            if !mesa {
                continue;
            }
            let env = [("OSMESA_ON_EGL_PLATFORM", Some(platform))];
            let args = [mesa_image.to_str().expect("UTF-8")];
            let expected = match run_with(&setup, &exe, &args, Vendor::Mesa, None, &env) {
                Ok(run) => run,
                Err(e) => {
                    eprintln!("egl scene {scene} {platform}: Mesa comparison SKIPPED: Mesa's EGL failed: {e}");
                    continue;
                }
            };
            compared[i] += 1;
            if let Some(d) = first_difference(&softgl.stdout, &expected.stdout) {
                failures.push(format!(
                    "{scene} {platform}: stdout differs from Mesa's at {d}"
                ));
            }
            let (a, e) = match (
                support::read_image(&softgl_image),
                support::read_image(&mesa_image),
            ) {
                (Ok(a), Ok(e)) => (a, e),
                (a, e) => {
                    failures.push(format!(
                        "{scene} {platform}: no image: {:?} {:?}",
                        a.err(),
                        e.err()
                    ));
                    continue;
                }
            };
            let (off, total) = support::count_off(&a, &e);
            let allowed = support::recorded_off(&table, &scene);
            line.push_str(&format!(" {off} of {total} pixels off vs Mesa,"));
            exact[i] += usize::from(off == 0);
            if off > allowed || a.dimensions() != e.dimensions() {
                failures.push(format!(
                    "{scene} {platform}: {off} of {total} pixels off vs Mesa, {allowed} recorded"
                ));
            }
        }
        let allowed = support::recorded_off(&table, &scene);
        println!("{} (OSMesa's figure {allowed})", line.trim_end_matches(','));
    }
    println!("egl scenes: {} built", scenes.len());
    for (i, platform) in SCENE_PLATFORMS.into_iter().enumerate() {
        println!(
            "egl scenes {platform}: {} identical to softgl's OSMesa, {} compared with Mesa's EGL, {} with 0 pixels off",
            identical[i], compared[i], exact[i]
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Whether a scene's run on softgl's EGL (its stdout, image and raw records) is byte
/// for byte its run on softgl's OSMesa; Err says how not, with the count of differing
/// pixels, and writes `<name>_<platform>.vs_osmesa.{actual,expected,diff}.png` (diff: the
/// differing pixels red) into the scratch folder, where an earlier run's are removed.
fn identical_to_osmesa(
    setup: &Setup,
    (name, platform): (&str, &str),
    (run, image, raw): (&Run, &Path, &Path),
    osmesa: &support::SceneFiles,
) -> Result<(), String> {
    let file = |what: &str| {
        setup
            .work
            .join(format!("{name}_{platform}.vs_osmesa.{what}.png"))
    };
    for what in ["actual", "expected", "diff"] {
        let _ = std::fs::remove_file(file(what)); // an earlier run's
    }
    let mut why = Vec::new();
    if let Some(d) = first_difference(&run.stdout, &osmesa.stdout) {
        why.push(format!(
            "stdout differs at {d} (softgl: EGL, Mesa: softgl's OSMesa)"
        ));
    }
    if std::fs::read(raw).ok() != std::fs::read(&osmesa.raw).ok() {
        why.push("raw records differ".to_string());
    }
    let a = support::read_image(image)?;
    let e = support::read_image(&osmesa.image)?;
    let (differ, total) = support::count_off_by(&a, &e, 0);
    if differ != 0 || a.dimensions() != e.dimensions() {
        let _ = a.save(file("actual"));
        let _ = e.save(file("expected"));
        let _ = support::diff_image_by(&a, &e, 0).save(file("diff"));
        why.push(format!(
            "{differ} of {total} pixels differ from softgl's OSMesa ({}x{} vs {}x{}); see {}",
            a.width(),
            a.height(),
            e.width(),
            e.height(),
            file("{actual,expected,diff}").display()
        ));
    }
    match why.is_empty() {
        true => Ok(()),
        false => Err(why.join("; ")),
    }
}

/// What an X11 program's test needs: `egl_tests/<program>.c` built with `libs` and
/// libX11, whether
/// Mesa's EGL is there, and a private Xvfb. None, with a note, without Xvfb, the libX11
/// headers or libglvnd's EGL.
fn prepare_x11(program: &str, libs: &[&str]) -> Option<(Setup, PathBuf, bool, support::Xvfb)> {
    if !support::tool_exists("Xvfb") || !Path::new("/usr/include/X11/Xlib.h").exists() {
        eprintln!("egl {program}: SKIPPED: no Xvfb or no <X11/Xlib.h> (Debian: apt-get install xvfb libx11-dev)");
        return None;
    }
    let setup = setup()?;
    let source = manifest().join(format!("egl_tests/{program}.c"));
    let libs: Vec<&str> = libs.iter().copied().chain(["-lX11"]).collect();
    let exe = build(&setup, program, &[source], &libs)?;
    let mesa = mesa_available();
    Some((setup, exe, mesa, support::start_xvfb()))
}

/// Runs X11 program `program` under a private Xvfb in each of `modes` (its first
/// argument; the second is the image it writes) on softgl, which also gets `extra` (the
/// bad calls Mesa 22.3 crashes on), and on Mesa, and compares them; then `more` runs
/// on the same server (its display) and adds its failures.
fn x11_program_matches_mesa(
    program: &str,
    modes: &[&str],
    extra: &str,
    more: impl FnOnce(&Setup, &Path, &str, &mut Vec<String>),
) {
    let Some((setup, exe, mesa, xvfb)) = prepare_x11(program, &[]) else {
        return;
    };
    let display = Some(xvfb.display.as_str());
    let mut failures = Vec::new();
    for &mode in modes {
        let image = |tag: &str| setup.work.join(format!("{program}_{mode}.{tag}.pam"));
        let softgl_image = image("softgl");
        let path = softgl_image.to_str().expect("UTF-8 path");
        let softgl = run_softgl(&setup, &exe, &[mode, path, extra], display);
        if !mesa {
            continue;
        }
        let mesa_image = image("mesa");
        let mesa_args = [mode, mesa_image.to_str().expect("UTF-8 path")];
        let expected = match run_on(&setup, &exe, &mesa_args, Vendor::Mesa, display) {
            Ok(run) => run,
            Err(e) => {
                eprintln!("egl {program} {mode}: Mesa comparison SKIPPED: {e}");
                continue;
            }
        };
        let runs = (&softgl, &expected);
        let images = (softgl_image.as_path(), mesa_image.as_path());
        compare_with_mesa(&setup, (program, mode), runs, images, &mut failures);
    }
    more(&setup, &exe, &xvfb.display, &mut failures);
    drop(xvfb);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn x11_window_matches_mesa() {
    let modes = ["get_display", "platform", "default"];
    x11_program_matches_mesa("x11_window", &modes, "bad_xid", |_, _, _, _| {});
}

/// x11_pixmap.c's pixmap surfaces, then its `copy` mode on softgl: the scene drawn into
/// a pbuffer and put into the pixmap by eglCopyBuffers, whose image must be Mesa's
/// `pixmap` one (Mesa's own eglCopyBuffers copies nothing).
#[test]
fn x11_pixmap_matches_mesa() {
    let modes = ["pixmap", "platform"];
    x11_program_matches_mesa("x11_pixmap", &modes, "bad_pixmaps", copy_matches_mesa);
}

/// x11_pixmap.c's `copy` run on softgl beside Mesa's `pixmap` image (see above).
fn copy_matches_mesa(setup: &Setup, exe: &Path, display: &str, failures: &mut Vec<String>) {
    let copied = setup.work.join("x11_pixmap_copy.softgl.pam");
    let path = copied.to_str().expect("UTF-8 path");
    run_softgl(setup, exe, &["copy", path], Some(display));
    let Ok(expected) = support::read_image(&setup.work.join("x11_pixmap_pixmap.mesa.pam")) else {
        eprintln!("egl x11_pixmap copy: Mesa comparison SKIPPED: no Mesa image");
        return;
    };
    let actual = support::read_image(&copied).expect("softgl's image");
    let (off, total) = support::count_off(&actual, &expected);
    println!("egl x11_pixmap copy: {off} of {total} pixels off vs Mesa's pixmap surface");
    if off != 0 || actual.dimensions() != expected.dimensions() {
        failures.push(format!(
            "copy: {off} of {total} pixels off vs Mesa (0 expected)"
        ));
    }
}

#[test]
fn multisample_configs_match_mesa() {
    let Some((setup, exe, mesa, xvfb)) = prepare_x11("multisample", &[]) else {
        return;
    };
    let mut failures = Vec::new();
    for mode in ["window", "read", "pbuffer_read", "pbuffer_copy"] {
        // The pbuffers are the surfaceless platform's: no display for them.
        let display = (!mode.starts_with("pbuffer")).then_some(xvfb.display.as_str());
        let images = ["softgl", "mesa"].map(|tag| setup.work.join(format!("ms_{mode}.{tag}.pam")));
        let mut runs = Vec::new();
        for (vendor, image) in [(Vendor::Softgl, &images[0]), (Vendor::Mesa, &images[1])] {
            if vendor == Vendor::Mesa && !mesa {
                break;
            }
            let args = [mode, image.to_str().expect("UTF-8 path")];
            match run_on(&setup, &exe, &args, vendor, display) {
                Ok(run) => runs.push(run),
                Err(e) if vendor == Vendor::Softgl => panic!("{e}"),
                Err(e) => eprintln!("egl multisample {mode}: Mesa comparison SKIPPED: {e}"),
            }
        }
        assert_renderer(&runs[0], &format!("multisample {mode}"));
        assert!(
            runs[0].stdout.contains("SAMPLES 4"),
            "{mode}: softgl did not render with 4 samples:\n{}",
            runs[0].stdout
        );
        if let [softgl, expected] = &runs[..] {
            let images = (images[0].as_path(), images[1].as_path());
            let names = ("multisample", mode);
            compare_with_mesa(&setup, names, (softgl, expected), images, &mut failures);
        }
    }
    drop(xvfb);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// eglGetDisplay(EGL_DEFAULT_DISPLAY) and eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR,
/// NULL) with and without $DISPLAY and EGL_PLATFORM (`egl_tests/default_display.c`):
/// the platform each gives (whether its configs have windows) and eglInitialize's
/// result must be Mesa's, but for EGL_DEFAULT_DISPLAY with neither, where Mesa's
/// eglInitialize fails (its X11 platform finds no server) and softgl's display is the
/// surfaceless one (pbuffers only).
#[test]
fn default_display_picks_the_platform_as_mesa() {
    let Some((setup, exe, mesa, xvfb)) = prepare_x11("default_display", &[]) else {
        return;
    };
    let on_x = Some(xvfb.display.as_str());
    let cases: [(&str, Option<&str>, Option<&str>); 7] = [
        ("default", on_x, None),
        ("default", on_x, Some("surfaceless")),
        ("default", None, Some("x11")),
        ("default", None, Some("device")),
        ("x11_null", on_x, None),
        ("x11_null", None, None),
        ("default", None, None),
    ];
    let mut failures = Vec::new();
    for (mode, display, platform) in cases {
        let env = [("EGL_PLATFORM", platform)];
        let name = format!("{mode} DISPLAY={display:?} EGL_PLATFORM={platform:?}");
        let softgl = run_with(&setup, &exe, &[mode], Vendor::Softgl, display, &env)
            .unwrap_or_else(|e| panic!("{e}"));
        if (mode, display, platform) == ("default", None, None) {
            // softgl's fallback: the surfaceless display.
            let want = "eglInitialize: 1, error 0x3000\nconfigs: window 0, pixmap 0, pbuffer 1";
            assert!(softgl.stdout.contains(want), "{name}:\n{}", softgl.stdout);
            continue;
        }
        if !mesa {
            continue;
        }
        let expected = match run_with(&setup, &exe, &[mode], Vendor::Mesa, display, &env) {
            Ok(run) => run,
            Err(e) => {
                eprintln!("egl default_display {name}: Mesa comparison SKIPPED: {e}");
                continue;
            }
        };
        match first_difference(&softgl.stdout, &expected.stdout) {
            Some(d) => failures.push(format!("{name}: {d}")),
            None => println!("egl default_display {name}: as Mesa's ({})", {
                softgl.stdout.lines().collect::<Vec<_>>().join("; ")
            }),
        }
    }
    drop(xvfb);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A real GLFW program (`egl_tests/glfw_scene.c`, GLFW 3.3 from Debian's libglfw3) under
/// a private Xvfb, with each of GLFW's context backends on X11: GLX (its default:
/// glvnd's libGL.so.1 with `__GLX_VENDOR_LIBRARY_NAME=softgl` and softgl's GLX vendor
/// library on the loader path) and EGL (`GLFW_CONTEXT_CREATION_API` EGL, softgl's EGL
/// vendor). Each run must report softgl's GL_RENDERER, and its stdout and window image
/// (XGetImage after glfwSwapBuffers) must be the same program's on Mesa (llvmpipe,
/// through the same glvnd libraries). Skipped where libglfw3-dev is missing.
#[test]
fn glfw_matches_mesa() {
    if !Path::new("/usr/include/GLFW/glfw3.h").exists() {
        eprintln!("egl glfw: SKIPPED: no <GLFW/glfw3.h> (Debian: apt-get install libglfw3-dev)");
        return;
    }
    let Some((setup, exe, mesa, xvfb)) = prepare_x11("glfw_scene", &["-lglfw"]) else {
        return;
    };
    let display = Some(xvfb.display.as_str());
    let lib = support::lib_dir();
    let glvnd_dir = lib.parent().expect("lib's parent").join("glvnd");
    let glvnd_dir = glvnd_dir.to_str().expect("UTF-8 path");
    let mut failures = Vec::new();
    for backend in ["glx", "egl"] {
        let (softgl_env, mesa_env): (&[Var], &[Var]) = match backend {
            "glx" => (
                &[
                    ("LD_LIBRARY_PATH", Some(glvnd_dir)),
                    ("__GLX_VENDOR_LIBRARY_NAME", Some("softgl")),
                ],
                &[("__GLX_VENDOR_LIBRARY_NAME", Some("mesa"))],
            ),
            _ => (&[], &[]),
        };
        let image = |tag: &str| setup.work.join(format!("glfw_{backend}.{tag}.pam"));
        let (softgl_image, mesa_image) = (image("softgl"), image("mesa"));
        let args = [backend, softgl_image.to_str().expect("UTF-8 path")];
        let softgl = run_with(&setup, &exe, &args, Vendor::Softgl, display, softgl_env)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_renderer(&softgl, &format!("glfw {backend}"));
        if !mesa {
            continue;
        }
        let args = [backend, mesa_image.to_str().expect("UTF-8 path")];
        let expected = match run_with(&setup, &exe, &args, Vendor::Mesa, display, mesa_env) {
            Ok(run) => run,
            Err(e) => {
                eprintln!("egl glfw {backend}: Mesa comparison SKIPPED: {e}");
                continue;
            }
        };
        let runs = (&softgl, &expected);
        let images = (softgl_image.as_path(), mesa_image.as_path());
        compare_with_mesa(&setup, ("glfw", backend), runs, images, &mut failures);
    }
    drop(xvfb);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// PyOpenGL 4 with `PYOPENGL_PLATFORM=egl` (`egl_tests/pyopengl_egl.py`): a pbuffer on
/// the default display, a triangle read back, then GL_KHR_debug as PyOpenGL uses it
/// (it checks errors through debug output where a context offers GL_KHR_debug: enables
/// GL_DEBUG_OUTPUT and its synchronous form, installs its callback and raises GLError
/// from it) and as a program does with a callback of its own. softgl's run must report
/// its GL_RENDERER and PyOpenGL's debug-output checking with the errors raised; its
/// stdout must equal Mesa's (`EGL_PLATFORM=surfaceless`, llvmpipe) and its image have no
/// pixel off. Skipped where python3 lacks PyOpenGL 4 (`OpenGL.dispatch`).
#[test]
fn pyopengl_egl_matches_mesa() {
    let probe = Command::new("python3")
        .args(["-c", "import OpenGL.EGL, OpenGL.GL, OpenGL.dispatch"])
        .env("PYOPENGL_PLATFORM", "egl")
        .env("__EGL_VENDOR_LIBRARY_FILENAMES", MESA_VENDOR)
        .stdin(Stdio::null())
        .output();
    if !probe.is_ok_and(|o| o.status.success()) {
        eprintln!("egl pyopengl: SKIPPED: python3 with PyOpenGL 4 (OpenGL.EGL, OpenGL.dispatch) is not installed");
        return;
    }
    let Some(setup) = setup() else {
        return;
    };
    let script = manifest().join("egl_tests/pyopengl_egl.py");
    let script = script.to_str().expect("UTF-8 path");
    let image = |tag: &str| setup.work.join(format!("pyopengl_egl.{tag}.pam"));
    let (softgl_image, mesa_image) = (image("softgl"), image("mesa"));
    let env = [("PYOPENGL_PLATFORM", Some("egl"))];
    let python = Path::new("python3");
    let args = [script, softgl_image.to_str().expect("UTF-8 path")];
    let softgl = run_with(&setup, python, &args, Vendor::Softgl, None, &env)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_renderer(&softgl, "pyopengl_egl.py");
    for line in [
        "PyOpenGL error checking: debug-output",
        "glEnable(0x1234): GLError 1280",
    ] {
        assert!(
            softgl.stdout.lines().any(|l| l == line),
            "pyopengl_egl.py on softgl did not print {line:?}:\n{}",
            softgl.stdout
        );
    }
    if !mesa_available() {
        return;
    }
    let args = [script, mesa_image.to_str().expect("UTF-8 path")];
    let expected = match run_with(&setup, python, &args, Vendor::Mesa, None, &env) {
        Ok(run) => run,
        Err(e) => {
            eprintln!("egl pyopengl: Mesa comparison SKIPPED: {e}");
            return;
        }
    };
    let mut failures = Vec::new();
    let runs = (&softgl, &expected);
    let images = (softgl_image.as_path(), mesa_image.as_path());
    compare_with_mesa(
        &setup,
        ("pyopengl_egl", "default"),
        runs,
        images,
        &mut failures,
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
