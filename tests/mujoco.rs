//! MuJoCo as a real client (#15): the scenes of `tests/mujoco/scenes.py` (a checker
//! textured floor, shadows, a reflective floor, transparent geoms, a skybox, the text
//! overlay, one scene at MuJoCo's default multisampling, and, where `gymnasium[mujoco]`
//! is installed, a gymnasium environment's own render(): HalfCheetah-v5's colour and
//! depth through its MujocoRenderer), rendered off-screen by
//! `tests/mujoco/render.py` with `MUJOCO_GL=osmesa`: mujoco.Renderer's colour, depth
//! and segmentation passes, and the low-level mjr_render / mjr_overlay / mjr_readPixels
//! API. Each scene runs in its own process four times:
//!
//! - Mesa llvmpipe: Debian's libOSMesa, `GALLIUM_DRIVER=llvmpipe` (the reference);
//! - Mesa softpipe: the same library, `GALLIUM_DRIVER=softpipe`;
//! - softgl: `LD_LIBRARY_PATH=<softgl lib dir>` (`support::lib_dir()`);
//! - softgl through EGL: `MUJOCO_GL=egl` with libglvnd's libEGL and softgl's vendor
//!   (`__EGL_VENDOR_LIBRARY_FILENAMES=<lib dir>/softgl_egl.json`, no LD_LIBRARY_PATH),
//!   as users who left OSMesa run it; compared with Mesa as the OSMesa run is.
//!
//! MuJoCo picks its rendering path by the extensions it finds: with Mesa's
//! GL_ARB_clip_control and GL_ARB_depth_buffer_float it renders with reversed float
//! depth (its shadow maps too), with GL_ARB_seamless_cube_map seamless cube maps.
//! softgl, a GL 1.5, has GL_ARB_depth_buffer_float but not the other two, so the Mesa
//! runs hide those (`MESA_EXTENSION_OVERRIDE`, [`MESA_HIDDEN`]) and all three draw the
//! same program path; without that the shadow scene alone differs (its shadow edges,
//! 197 pixels), by MuJoCo's choice and not by either renderer.
//!
//! PyOpenGL's osmesa platform loads libOSMesa by name with RTLD_GLOBAL, and MuJoCo
//! takes every gl* function from that library's OSMesaGetProcAddress (see render.py),
//! so LD_LIBRARY_PATH alone decides who renders. Each run prints the GetProcAddress
//! MuJoCo's loader finds and the GL libraries mapped into it, and GL_RENDERER read
//! through that function: the softgl run must report softgl's renderer with only
//! softgl's libraries loaded, the Mesa runs llvmpipe and softpipe.
//!
//! Distance between two images of a pass: the pixels off, as in `tests/c_tests.rs`
//! (colour: a channel differs by more than 1 of 255; segmentation: another object id
//! or type; depth, in float: differs by more than 1e-4 of its value), with the mean
//! absolute difference printed beside it (colour in 1/255, depth in its own unit). Why
//! that bound: Mesa's two rasterizers differ too (texture level of detail, shadow-map
//! and edge pixels), so softgl must be no further from llvmpipe than softpipe is, per
//! scene and pass, and no looser. One exception makes it tighter: softpipe cannot
//! multisample (GL_MAX_SAMPLES 1), so in a scene with offsamples > 0 its distance
//! from llvmpipe's multisampled image is wide; there softgl must also meet the C tests'
//! rule (at most 0.5% of the pixels off). A softgl image further off is written with the
//! llvmpipe one and a diff (off pixels red on a dimmed copy) into
//! `$CARGO_TARGET_TMPDIR/mujoco_failures/<scene>_<pass>_{actual,expected,diff}.png`.
//!
//! `mesa_llvmpipe_vs_softpipe` checks the Mesa side works (every image written, not
//! blank, distances printed); `softgl_vs_mesa` compares softgl with it
//! (`cargo test --release --test mujoco -- --nocapture` prints every figure).
//!
//! Skipped with "mujoco: SKIPPED: ..." when python3 cannot `import mujoco, OpenGL,
//! numpy` (`pip install mujoco PyOpenGL`) or Mesa's libOSMesa is not installed.

mod support;

use image::{Rgba, RgbaImage};
use std::fmt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::Duration;

/// A scene run longer than this is killed (softpipe takes about a second).
const RUN_TIMEOUT: Duration = Duration::from_secs(300);
/// The extensions MuJoCo 4.2 looks for (`strings libmujoco.so`) that Mesa has and softgl
/// has not and that change what it draws, hidden from the Mesa runs so that MuJoCo takes
/// softgl's path on both. (GL_KHR_debug and GL_ARB_depth_buffer_float, which softgl has
/// too, stay; hiding GL_EXT_texture_sRGB makes Mesa's GL 2.0, where MuJoCo fails.)
const MESA_HIDDEN: &str = "-GL_ARB_clip_control -GL_ARB_seamless_cube_map";

/// A depth value is off when it differs by more than this fraction of itself.
const DEPTH_RELATIVE_TOLERANCE: f64 = 1e-4;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Backend {
    Llvmpipe,
    Softpipe,
    Softgl,
    /// softgl through libglvnd's libEGL with `MUJOCO_GL=egl`: softgl's EGL vendor
    /// (`__EGL_VENDOR_LIBRARY_FILENAMES=<lib>/softgl_egl.json`), surfaceless.
    SoftglEgl,
}

impl Backend {
    fn name(self) -> &'static str {
        match self {
            Backend::Llvmpipe => "llvmpipe",
            Backend::Softpipe => "softpipe",
            Backend::Softgl => "softgl",
            Backend::SoftglEgl => "softgl-egl",
        }
    }
}

/// libglvnd's libEGL, which the EGL run goes through.
const GLVND_EGL: &str = "/usr/lib/x86_64-linux-gnu/libEGL.so.1";

/// What an image file holds, which decides how it is compared.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    Color,
    Ids,
    Depth,
}

/// One image a scene's pass writes: its label ("color", "overlay_depth", ...) and file.
#[derive(Clone, Debug)]
struct Output {
    label: String,
    file: String,
    kind: Kind,
}

struct Scene {
    name: String,
    /// `<quality offsamples>`: MuJoCo's multisample count, clamped to GL_MAX_SAMPLES.
    samples: i64,
    outputs: Vec<Output>,
}

enum Image {
    Rgba(RgbaImage),
    Depth {
        width: u32,
        height: u32,
        /// Rows top first.
        values: Vec<f32>,
    },
}

struct Run {
    stdout: String,
    images: Vec<(Output, Image)>,
}

impl Run {
    /// The value of the first `key: value` line of its stdout.
    fn field(&self, key: &str) -> Option<&str> {
        field(&self.stdout, key)
    }

    fn image(&self, label: &str) -> Option<&Image> {
        self.images
            .iter()
            .find(|(o, _)| o.label == label)
            .map(|(_, i)| i)
    }
}

fn field<'a>(stdout: &'a str, key: &str) -> Option<&'a str> {
    stdout
        .lines()
        .find_map(|l| l.strip_prefix(key)?.strip_prefix(": "))
}

/// Pixels off of a total, and the mean absolute difference (colour, depth).
#[derive(Clone, Copy, Debug)]
struct Distance {
    off: u64,
    total: u64,
    mean: Option<f64>,
    same_size: bool,
}

impl Distance {
    /// Never further than `bound` (the comparison is by pixels off).
    fn within(&self, bound: &Distance) -> bool {
        self.same_size && self.total == bound.total && self.off <= bound.off
    }
}

impl fmt::Display for Distance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.same_size {
            return write!(f, "another size");
        }
        let percent = 100.0 * self.off as f64 / self.total.max(1) as f64;
        write!(f, "{} of {} px off ({percent:.2}%", self.off, self.total)?;
        match self.mean {
            Some(mean) => write!(f, ", mean {mean:.3e})"),
            None => write!(f, ")"),
        }
    }
}

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn scripts() -> PathBuf {
    manifest().join("tests/mujoco")
}

/// Whether python3 can import mujoco, PyOpenGL and numpy, and Mesa's libOSMesa is
/// there; a "mujoco: SKIPPED" note when not.
fn available() -> bool {
    static AVAILABLE: OnceLock<bool> = OnceLock::new();
    *AVAILABLE.get_or_init(|| {
        let python = |code: &str| {
            Command::new("python3")
                .args(["-c", code])
                .env_remove("LD_LIBRARY_PATH")
                .stdin(Stdio::null())
                .output()
        };
        match python("import mujoco, OpenGL, numpy") {
            Err(e) => {
                eprintln!("mujoco: SKIPPED: cannot run python3: {e}");
                return false;
            }
            Ok(out) if !out.status.success() => {
                let stderr = String::from_utf8_lossy(&out.stderr);
                let last = stderr.lines().last().unwrap_or_default();
                eprintln!(
                    "mujoco: SKIPPED: python3 cannot import mujoco, OpenGL and numpy \
                     ({last}); pip install mujoco PyOpenGL"
                );
                return false;
            }
            Ok(_) => {}
        }
        // ldconfig's cache, which does not look at LD_LIBRARY_PATH.
        let mesa = "import ctypes.util, sys; sys.exit(ctypes.util.find_library('OSMesa') is None)";
        if !python(mesa).is_ok_and(|o| o.status.success()) {
            eprintln!(
                "mujoco: SKIPPED: Mesa's libOSMesa is not installed (Debian: apt-get install \
                 libosmesa6)"
            );
            return false;
        }
        true
    })
}

/// The scenes and their passes, as `scenes.py` lists them.
fn scenes() -> Vec<Scene> {
    let out = Command::new("python3")
        .arg(scripts().join("scenes.py"))
        .stdin(Stdio::null())
        .output()
        .expect("python3 tests/mujoco/scenes.py");
    assert!(out.status.success(), "scenes.py failed: {out:?}");
    let output = |label: &str, file: &str, kind| Output {
        label: label.into(),
        file: file.into(),
        kind,
    };
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|line| {
            let mut words = line.split_whitespace();
            let name = words.next()?.to_string();
            let samples = words.next()?.parse().expect("scenes.py: offsamples");
            let outputs = words
                .flat_map(|pass| match pass {
                    "color" => vec![output("color", "color.png", Kind::Color)],
                    "depth" => vec![output("depth", "depth.pfm", Kind::Depth)],
                    "segmentation" => {
                        vec![output("segmentation", "segmentation.png", Kind::Ids)]
                    }
                    "overlay" => vec![
                        output("overlay", "overlay.png", Kind::Color),
                        output("overlay_depth", "overlay_depth.pfm", Kind::Depth),
                    ],
                    other => panic!("scenes.py: unknown pass {other}"),
                })
                .collect();
            Some(Scene {
                name,
                samples,
                outputs,
            })
        })
        .collect()
}

/// Renders `scene` on `backend` in a new process; Err with its output when it fails or
/// an image is missing.
fn run(scene: &Scene, backend: Backend) -> Result<Run, String> {
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("mujoco")
        .join(backend.name());
    let dir = work.join(&scene.name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let stdout_path = work.join(format!("{}.stdout", scene.name));
    let stderr_path = work.join(format!("{}.stderr", scene.name));
    let mut command = Command::new("python3");
    command
        .arg(scripts().join("render.py"))
        .arg(&scene.name)
        .arg(&dir)
        // MuJoCo writes MUJOCO_LOG.TXT into the working folder when it fails.
        .current_dir(&dir)
        .env("MUJOCO_GL", "osmesa")
        .env("PYOPENGL_PLATFORM", "osmesa")
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("LD_PRELOAD")
        .env_remove("GALLIUM_DRIVER")
        .env_remove("LIBGL_ALWAYS_SOFTWARE")
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&stdout_path).map_err(|e| e.to_string())?)
        .stderr(std::fs::File::create(&stderr_path).map_err(|e| e.to_string())?);
    match backend {
        Backend::Llvmpipe | Backend::Softpipe => command
            .env("GALLIUM_DRIVER", backend.name())
            .env("MESA_EXTENSION_OVERRIDE", MESA_HIDDEN),
        Backend::Softgl => command.env("LD_LIBRARY_PATH", support::lib_dir()),
        Backend::SoftglEgl => command
            .env("MUJOCO_GL", "egl")
            .env("PYOPENGL_PLATFORM", "egl")
            .env(
                "__EGL_VENDOR_LIBRARY_FILENAMES",
                support::lib_dir().join("softgl_egl.json"),
            ),
    };
    let mut child = command
        .spawn()
        .map_err(|e| format!("cannot run python3: {e}"))?;
    let status = support::wait_with_timeout(&mut child, RUN_TIMEOUT);
    let stdout = std::fs::read_to_string(&stdout_path).unwrap_or_default();
    let stderr = std::fs::read_to_string(&stderr_path).unwrap_or_default();
    let failed = |why: String| {
        // The end of a Python traceback says what went wrong.
        let tail: Vec<&str> = stderr.lines().rev().take(12).collect();
        let tail: Vec<&str> = tail.into_iter().rev().collect();
        format!(
            "{} on {}: {why}\n  stdout:\n    {}\n  stderr (end):\n    {}",
            scene.name,
            backend.name(),
            stdout.trim_end().replace('\n', "\n    "),
            tail.join("\n    ")
        )
    };
    match status {
        Ok(status) if status.success() => {}
        Ok(status) => return Err(failed(format!("render.py failed: {status}"))),
        Err(e) => return Err(failed(format!("render.py {e}"))),
    }
    let mut images = Vec::new();
    for output in &scene.outputs {
        let path = dir.join(&output.file);
        let image = match output.kind {
            Kind::Depth => read_pfm(&path),
            Kind::Color | Kind::Ids => support::read_image(&path).map(Image::Rgba),
        }
        .map_err(&failed)?;
        images.push((output.clone(), image));
    }
    Ok(Run { stdout, images })
}

/// Reads a greyscale little-endian PFM (`Pf`, negative scale, rows bottom first) into
/// rows top first.
fn read_pfm(path: &Path) -> Result<Image, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let bad = || format!("{}: not a little-endian grey PFM", path.display());
    let mut lines = bytes.splitn(4, |&b| b == b'\n');
    let (magic, size, scale) = (lines.next(), lines.next(), lines.next());
    let data = lines.next().ok_or_else(bad)?;
    let text = |b: Option<&[u8]>| String::from_utf8_lossy(b.unwrap_or_default()).into_owned();
    if text(magic) != "Pf" || !text(scale).trim().starts_with('-') {
        return Err(bad());
    }
    let size = text(size);
    let mut dims = size.split_whitespace().map(str::parse::<u32>);
    let (Some(Ok(width)), Some(Ok(height))) = (dims.next(), dims.next()) else {
        return Err(bad());
    };
    let count = width as usize * height as usize;
    if data.len() < count * 4 {
        return Err(bad());
    }
    let bottom_first: Vec<f32> = data[..count * 4]
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    let values = bottom_first
        .chunks_exact(width as usize)
        .rev()
        .flatten()
        .copied()
        .collect();
    Ok(Image::Depth {
        width,
        height,
        values,
    })
}

/// The distance of `actual` from `expected`, and the off pixels (rows top first).
fn distance(kind: Kind, actual: &Image, expected: &Image) -> (Distance, Vec<bool>) {
    let mut total_difference = 0.0;
    let mask: Vec<bool> = match (actual, expected) {
        (Image::Rgba(a), Image::Rgba(e)) if a.dimensions() == e.dimensions() => a
            .pixels()
            .zip(e.pixels())
            .map(|(pa, pe)| {
                let diffs = || {
                    pa.0[..3]
                        .iter()
                        .zip(&pe.0[..3])
                        .map(|(x, y)| x.abs_diff(*y))
                };
                total_difference += diffs().map(f64::from).sum::<f64>() / 3.0;
                match kind {
                    Kind::Ids => pa != pe,
                    _ => diffs().any(|d| d > support::CHANNEL_TOLERANCE),
                }
            })
            .collect(),
        (
            Image::Depth {
                width: wa,
                height: ha,
                values: a,
            },
            Image::Depth {
                width: we,
                height: he,
                values: e,
            },
        ) if (wa, ha) == (we, he) => a
            .iter()
            .zip(e)
            .map(|(&x, &y)| {
                let (x, y) = (f64::from(x), f64::from(y));
                let difference = (x - y).abs();
                total_difference += if difference.is_finite() {
                    difference
                } else {
                    0.0
                };
                x != y
                    && (difference.is_nan()
                        || difference > DEPTH_RELATIVE_TOLERANCE * x.abs().max(y.abs()))
            })
            .collect(),
        _ => {
            let (w, h) = size(expected);
            let total = u64::from(w) * u64::from(h);
            let distance = Distance {
                off: total,
                total,
                mean: None,
                same_size: false,
            };
            return (distance, vec![true; total as usize]);
        }
    };
    let total = mask.len() as u64;
    let distance = Distance {
        off: mask.iter().filter(|&&m| m).count() as u64,
        total,
        mean: (kind != Kind::Ids).then(|| total_difference / total.max(1) as f64),
        same_size: true,
    };
    (distance, mask)
}

fn size(image: &Image) -> (u32, u32) {
    match image {
        Image::Rgba(i) => i.dimensions(),
        Image::Depth { width, height, .. } => (*width, *height),
    }
}

/// Why an image looks blank (one colour, or no finite depth variation), if it does.
fn blank(image: &Image) -> Option<String> {
    match image {
        Image::Rgba(i) => {
            let first = i.get_pixel(0, 0);
            i.pixels()
                .all(|p| p.0[..3] == first.0[..3])
                .then(|| format!("every pixel is {:?}", first.0))
        }
        Image::Depth { values, .. } => {
            let finite: Vec<f32> = values.iter().copied().filter(|v| v.is_finite()).collect();
            let (lo, hi) = finite
                .iter()
                .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), &v| {
                    (lo.min(v), hi.max(v))
                });
            (finite.len() < values.len() / 2 || lo >= hi)
                .then(|| format!("depth has no variation ({lo}..{hi})"))
        }
    }
}

/// A viewable copy: colour as it is, depth as grey (near bright), ids spread out.
fn viewable(kind: Kind, image: &Image, range: (f32, f32)) -> RgbaImage {
    match image {
        Image::Rgba(i) if kind == Kind::Ids => RgbaImage::from_fn(i.width(), i.height(), |x, y| {
            let [r, g, b, _] = i.get_pixel(x, y).0;
            let id = u32::from(r) | (u32::from(g) << 8);
            let spread =
                |k: u32| ((id.wrapping_mul(k) & 0xFF) as u8) | if id == 0 { 0 } else { 64 };
            Rgba([spread(97), spread(57), spread(31).wrapping_add(b), 255])
        }),
        Image::Rgba(i) => i.clone(),
        Image::Depth {
            width,
            height,
            values,
        } => RgbaImage::from_fn(*width, *height, |x, y| {
            let v = values[(y * width + x) as usize];
            let t = if range.1 > range.0 {
                (v - range.0) / (range.1 - range.0)
            } else {
                0.0
            };
            let grey = (255.0 * (1.0 - t.clamp(0.0, 1.0))) as u8;
            Rgba([grey, grey, grey, 255])
        }),
    }
}

fn finite_range(images: &[&Image]) -> (f32, f32) {
    let mut range = (f32::INFINITY, f32::NEG_INFINITY);
    for image in images {
        if let Image::Depth { values, .. } = image {
            for &v in values.iter().filter(|v| v.is_finite()) {
                range = (range.0.min(v), range.1.max(v));
            }
        }
    }
    range
}

/// Writes `<scene>_<label>_{actual,expected,diff}.png`; returns where.
fn write_failure(
    scene: &str,
    output: &Output,
    actual: &Image,
    expected: &Image,
    mask: &[bool],
) -> String {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("mujoco_failures");
    let _ = std::fs::create_dir_all(&dir);
    let prefix = dir.join(format!("{scene}_{}", output.label));
    let range = finite_range(&[actual, expected]);
    let expected_view = viewable(output.kind, expected, range);
    let diff = RgbaImage::from_fn(expected_view.width(), expected_view.height(), |x, y| {
        if mask
            .get((y * expected_view.width() + x) as usize)
            .copied()
            .unwrap_or(true)
        {
            return Rgba([255, 0, 0, 255]);
        }
        let [r, g, b, _] = expected_view.get_pixel(x, y).0;
        let luma = (u32::from(r) * 299 + u32::from(g) * 587 + u32::from(b) * 114) / 3000;
        Rgba([luma as u8, luma as u8, luma as u8, 255])
    });
    for (name, image) in [
        ("actual", viewable(output.kind, actual, range)),
        ("expected", expected_view),
        ("diff", diff),
    ] {
        let path = format!("{}_{name}.png", prefix.display());
        if let Err(e) = image.save(&path) {
            eprintln!("mujoco: cannot write {path}: {e}");
        }
    }
    format!("{}_{{actual,expected,diff}}.png", prefix.display())
}

/// Checks a run's stdout names the GL it should have used.
fn check_gl(run: &Run, backend: Backend) -> Result<(), String> {
    let renderer = run.field("GL_RENDERER").unwrap_or("(none printed)");
    let source = run.field("getprocaddress").unwrap_or("(none printed)");
    let libraries: Vec<&str> = run
        .stdout
        .lines()
        .filter_map(|l| l.strip_prefix("gl_library: "))
        .collect();
    let lib_dir = support::lib_dir()
        .canonicalize()
        .unwrap_or_else(|_| support::lib_dir());
    let in_softgl = |path: &str| Path::new(path).starts_with(&lib_dir);
    let good = match backend {
        Backend::Softgl => {
            renderer.contains("softgl")
                && source.split_whitespace().nth(1).is_some_and(in_softgl)
                && libraries.iter().all(|l| in_softgl(l))
        }
        // glvnd's libEGL and libOpenGL dispatch to softgl's vendor; no Mesa library
        // (by file name: a folder of softgl's may have "mesa" in its path).
        Backend::SoftglEgl => {
            let file = |l: &&str| {
                Path::new(l)
                    .file_name()
                    .map(|f| f.to_string_lossy().into_owned())
            };
            renderer.contains("softgl")
                && libraries.iter().any(|l| in_softgl(l))
                && !libraries
                    .iter()
                    .filter_map(file)
                    .any(|f| f.contains("mesa") || f.contains("gallium"))
        }
        mesa => {
            renderer.contains(mesa.name())
                && !source.split_whitespace().nth(1).is_some_and(in_softgl)
        }
    };
    match good {
        true => Ok(()),
        false => Err(format!(
            "the {} run used the wrong GL: GL_RENDERER {renderer:?}, MuJoCo's loader \
             {source:?}, libraries {libraries:?}",
            backend.name()
        )),
    }
}

struct MesaScene {
    scene: Scene,
    llvmpipe: Run,
    /// llvmpipe ↔ softpipe, per output, in `scene.outputs` order.
    distances: Vec<Distance>,
    /// How far softgl may be from llvmpipe, per output.
    bounds: Vec<Distance>,
}

/// GL_MAX_SAMPLES as a run printed it (0 when not printed).
fn max_samples(run: &Run) -> i64 {
    run.field("GL_MAX_SAMPLES")
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

/// softgl's bound: Mesa's own distance, except where softpipe cannot multisample as
/// llvmpipe does (its GL_MAX_SAMPLES is 1, so MuJoCo renders the scene with fewer
/// samples there): then also no more than the C tests' pass rule (0.5% of the pixels
/// off), so a softgl without multisampling does not pass under softpipe's wide distance.
fn bound(scene: &Scene, llvmpipe: &Run, softpipe: &Run, distance: Distance) -> Distance {
    let samples = |run| scene.samples.min(max_samples(run));
    if samples(softpipe) >= samples(llvmpipe) {
        return distance;
    }
    let rule = (distance.total as f64 * support::MAX_OFF_FRACTION) as u64;
    Distance {
        off: distance.off.min(rule),
        ..distance
    }
}

/// Every scene on llvmpipe and softpipe, once per test binary; None when skipped.
fn mesa() -> Option<&'static Vec<MesaScene>> {
    static MESA: OnceLock<Option<Vec<MesaScene>>> = OnceLock::new();
    MESA.get_or_init(|| {
        if !available() {
            return None;
        }
        let mut problems = Vec::new();
        let mut done = Vec::new();
        for scene in scenes() {
            let runs = [Backend::Llvmpipe, Backend::Softpipe]
                .map(|b| run(&scene, b).and_then(|r| check_gl(&r, b).map(|()| r)));
            let [llvmpipe, softpipe] = runs;
            let (llvmpipe, softpipe) = match (llvmpipe, softpipe) {
                (Ok(l), Ok(s)) => (l, s),
                (l, s) => {
                    problems.extend(l.err());
                    problems.extend(s.err());
                    continue;
                }
            };
            let (mut distances, mut bounds) = (Vec::new(), Vec::new());
            for output in &scene.outputs {
                let (l, s) = (llvmpipe.image(&output.label), softpipe.image(&output.label));
                let (Some(l), Some(s)) = (l, s) else {
                    unreachable!("run() reads every output")
                };
                for (backend, image) in [("llvmpipe", l), ("softpipe", s)] {
                    if let Some(why) = blank(image) {
                        problems.push(format!(
                            "{} {} on {backend} is blank: {why}",
                            scene.name, output.label
                        ));
                    }
                }
                let d = distance(output.kind, s, l).0;
                distances.push(d);
                bounds.push(bound(&scene, &llvmpipe, &softpipe, d));
            }
            done.push(MesaScene {
                scene,
                llvmpipe,
                distances,
                bounds,
            });
        }
        assert!(
            problems.is_empty(),
            "Mesa's runs failed:\n{}",
            problems.join("\n")
        );
        Some(done)
    })
    .as_ref()
}

#[test]
fn mesa_llvmpipe_vs_softpipe() {
    let Some(mesa) = mesa() else { return };
    for m in mesa {
        let bounds = m.distances.iter().zip(&m.bounds);
        for (output, (distance, bound)) in m.scene.outputs.iter().zip(bounds) {
            let tighter = match bound.off < distance.off {
                true => format!(
                    " (softgl's bound {} px: softpipe cannot multisample)",
                    bound.off
                ),
                false => String::new(),
            };
            println!(
                "mujoco {} {}: llvmpipe-softpipe {distance}{tighter}",
                m.scene.name, output.label
            );
        }
    }
    let renderer = |m: &MesaScene| m.llvmpipe.field("GL_RENDERER").unwrap_or("").to_string();
    println!("mujoco: reference {}", renderer(&mesa[0]));
}

#[test]
fn softgl_vs_mesa() {
    let Some(mesa) = mesa() else { return };
    let library = support::lib_dir().join("libOSMesa.so.8");
    assert!(
        library.exists(),
        "{} is missing: run `cargo xtask build` first (cargo xtask test does)",
        library.display()
    );
    let mut failures = Vec::new();
    let mut backends = vec![Backend::Softgl];
    if Path::new(GLVND_EGL).exists() {
        backends.push(Backend::SoftglEgl);
    } else {
        eprintln!(
            "mujoco: MUJOCO_GL=egl SKIPPED: no {GLVND_EGL} (Debian: apt-get install libegl1)"
        );
    }
    for (m, backend) in mesa
        .iter()
        .flat_map(|m| backends.iter().map(move |&b| (m, b)))
    {
        let who = backend.name();
        let softgl = match run(&m.scene, backend) {
            Ok(r) => r,
            Err(e) => {
                println!("mujoco {}: {who} FAILED", m.scene.name);
                failures.push(e);
                continue;
            }
        };
        if let Err(e) = check_gl(&softgl, backend) {
            failures.push(format!("{}: {e}", m.scene.name));
        }
        for line in softgl.stdout.lines().filter(|l| l.starts_with("gl_error")) {
            println!("mujoco {} {who} {line}", m.scene.name);
        }
        let bounds = m.distances.iter().zip(&m.bounds);
        for (output, (mesa, bound)) in m.scene.outputs.iter().zip(bounds) {
            let (Some(actual), Some(expected)) =
                (softgl.image(&output.label), m.llvmpipe.image(&output.label))
            else {
                unreachable!("run() reads every output")
            };
            let (distance, mask) = distance(output.kind, actual, expected);
            let within = distance.within(bound);
            let tighter = match bound.off < mesa.off {
                true => format!(" (bound {} px: softpipe cannot multisample)", bound.off),
                false => String::new(),
            };
            println!(
                "mujoco {} {}: {who}-llvmpipe {distance}; llvmpipe-softpipe {mesa}{tighter}{}",
                m.scene.name,
                output.label,
                if within { "" } else { "  FAILED" }
            );
            if !within {
                let files = write_failure(&m.scene.name, output, actual, expected, mask.as_slice());
                failures.push(format!(
                    "{} {}: {who} is further from llvmpipe ({distance}) than allowed \
                     ({} px; softpipe {mesa}); {files}",
                    m.scene.name, output.label, bound.off
                ));
            }
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}
