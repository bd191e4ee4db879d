//! What the image-comparing test harnesses share: the pass rule, reading the images the
//! C programs write (PAM / PPM, or committed PNGs), counting off pixels, diff images,
//! where softgl's libraries and the failure files are, and a private Xvfb.

#![allow(dead_code)] // each harness uses its own subset

use image::{Rgba, RgbaImage};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::thread;
use std::time::{Duration, Instant};

/// A channel may differ by this much (of 255) before the pixel counts as off.
pub const CHANNEL_TOLERANCE: u8 = 1;
/// At most this fraction of the pixels may be off.
pub const MAX_OFF_FRACTION: f64 = 0.005;

/// softgl's library folder: `SOFTGL_LIB_DIR`, else `target/softgl/lib` (`cargo xtask build`).
pub fn lib_dir() -> PathBuf {
    std::env::var_os("SOFTGL_LIB_DIR").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/softgl/lib"),
        PathBuf::from,
    )
}

/// Cargo's target folder (the parent of this test's scratch folder).
pub fn target_dir() -> PathBuf {
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    tmp.parent().map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target"),
        Path::to_path_buf,
    )
}

/// Waits for `child` to exit, at most `timeout`: past it, kills it and returns
/// Err("timed out after ...").
pub fn wait_with_timeout(
    child: &mut std::process::Child,
    timeout: std::time::Duration,
) -> Result<std::process::ExitStatus, String> {
    let started = std::time::Instant::now();
    loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            return Ok(status);
        }
        if started.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("timed out after {timeout:?}"));
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// Compiles the OSMesa program `source` (a `c_tests/` scene) into `exe` as
/// `tests/c_tests.rs` does: `cc -std=c99 -Wall -Werror source -lOSMesa -lm`, against
/// softgl's `include/` and the libOSMesa in `softgl_lib` (Some), or against the system
/// headers and Mesa's libOSMesa (None).
pub fn build_scene(source: &Path, exe: &Path, softgl_lib: Option<&Path>) -> Result<(), String> {
    let mut command = Command::new("cc");
    command.args(["-std=c99", "-Wall", "-Werror"]);
    if let Some(lib) = softgl_lib {
        let include = Path::new(env!("CARGO_MANIFEST_DIR")).join("include");
        command
            .arg(format!("-I{}", include.display()))
            .arg(format!("-L{}", lib.display()));
    }
    let output = command
        .arg(source)
        .args(["-lOSMesa", "-lm", "-o"])
        .arg(exe)
        .output()
        .map_err(|e| format!("cannot run cc: {e}"))?;
    if !output.status.success() {
        let build = if softgl_lib.is_some() {
            "softgl"
        } else {
            "mesa"
        };
        return Err(format!(
            "cc failed for {} ({build} build):\n{}",
            source.display(),
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    Ok(())
}

/// What a scene's run left: its stdout, and the paths of the image and the raw records
/// it was told to write (the raw file exists only when it wrote one).
pub struct SceneFiles {
    pub stdout: String,
    pub image: PathBuf,
    pub raw: PathBuf,
}

/// Runs scene program `exe` as `tests/c_tests.rs` does: the image to `<stem>.pam`
/// (`argv[1]`), raw records to `<stem>.raw` (`CT_RAW`), stdout and stderr to
/// `<stem>.stdout` and `<stem>.stderr`, `LD_LIBRARY_PATH` set to `lib_dir` (None: unset),
/// killed after `timeout`. Err, with its stderr, when it fails.
pub fn run_scene(
    exe: &Path,
    stem: &Path,
    lib_dir: Option<&Path>,
    timeout: Duration,
) -> Result<SceneFiles, String> {
    let [image, raw, stdout_path, stderr_path] =
        ["pam", "raw", "stdout", "stderr"].map(|e| stem.with_extension(e));
    let _ = fs::remove_file(&image);
    let _ = fs::remove_file(&raw);
    let create =
        |p: &Path| fs::File::create(p).map_err(|e| format!("cannot create {}: {e}", p.display()));
    let mut command = Command::new(exe);
    command
        .arg(&image)
        .env("CT_RAW", &raw)
        .stdin(Stdio::null())
        .stdout(create(&stdout_path)?)
        .stderr(create(&stderr_path)?);
    match lib_dir {
        Some(dir) => command.env("LD_LIBRARY_PATH", dir),
        None => command.env_remove("LD_LIBRARY_PATH"),
    };
    let mut child = command
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    let status = wait_with_timeout(&mut child, timeout)?;
    if !status.success() {
        let stderr = fs::read_to_string(&stderr_path).unwrap_or_default();
        return Err(format!("failed: {status}\nstderr:\n{stderr}"));
    }
    let stdout = fs::read_to_string(&stdout_path).unwrap_or_default();
    Ok(SceneFiles { stdout, image, raw })
}

/// Off pixels and the pixel count of the union of both images' areas.
pub fn count_off(a: &RgbaImage, e: &RgbaImage) -> (u64, u64) {
    count_off_by(a, e, CHANNEL_TOLERANCE)
}

/// [`count_off`] with a channel allowed to differ by `tolerance` (0: any byte differing
/// makes the pixel off).
pub fn count_off_by(a: &RgbaImage, e: &RgbaImage, tolerance: u8) -> (u64, u64) {
    let (width, height) = (a.width().max(e.width()), a.height().max(e.height()));
    let mut off = 0;
    for y in 0..height {
        for x in 0..width {
            off += u64::from(pixel_off_by(a, e, x, y, tolerance));
        }
    }
    (off, u64::from(width) * u64::from(height))
}

/// The pass rule: same size and at most MAX_OFF_FRACTION of the pixels off.
pub fn passes(off: u64, total: u64, same_size: bool) -> bool {
    same_size && off as f64 <= total as f64 * MAX_OFF_FRACTION
}

/// The pixels comparison `name` is known to have off against Mesa: its line in
/// `table` (`name<TAB>count`), 0 when it has none. A comparison with more fails, so no
/// change can make a figure worse unnoticed, however far under [`MAX_OFF_FRACTION`];
/// when one gets better, lower its line.
#[allow(dead_code)] // each test binary compiles this module and uses what it needs
pub fn recorded_off(table: &Path, name: &str) -> u64 {
    let table = std::fs::read_to_string(table).unwrap_or_default();
    table
        .lines()
        .filter_map(|line| line.split_once('\t'))
        .find(|(entry, _)| entry.trim() == name)
        .and_then(|(_, count)| count.trim().parse().ok())
        .unwrap_or(0)
}

/// Reads a PNG (references) or the binary PAM / PPM a scene program writes.
pub fn read_image(path: &Path) -> Result<RgbaImage, String> {
    let context = |e: String| format!("{}: {e}", path.display());
    if path.extension().is_some_and(|e| e == "png") {
        return image::open(path)
            .map(|i| i.to_rgba8())
            .map_err(|e| context(e.to_string()));
    }
    let bytes = fs::read(path).map_err(|e| context(format!("no image: {e}")))?;
    parse_netpbm(&bytes).map_err(context)
}

/// Parses binary PAM (`P7`, `DEPTH` 3 or 4) or PPM (`P6`) with `MAXVAL` 255.
pub fn parse_netpbm(bytes: &[u8]) -> Result<RgbaImage, String> {
    let (width, height, depth, data) = if bytes.starts_with(b"P7\n") {
        let end = bytes
            .windows(7)
            .position(|w| w == b"ENDHDR\n")
            .ok_or("PAM header without ENDHDR")?;
        let header = String::from_utf8_lossy(&bytes[3..end]);
        let field = |key: &str| -> Result<u32, String> {
            header
                .lines()
                .find_map(|l| l.strip_prefix(key)?.trim().parse().ok())
                .ok_or(format!("PAM header without {key}"))
        };
        if field("MAXVAL")? != 255 {
            return Err("PAM MAXVAL is not 255".into());
        }
        (
            field("WIDTH")?,
            field("HEIGHT")?,
            field("DEPTH")?,
            &bytes[end + 7..],
        )
    } else if bytes.starts_with(b"P6") {
        let mut fields = Vec::new();
        let mut pos = 2;
        while fields.len() < 3 {
            while bytes.get(pos).is_some_and(u8::is_ascii_whitespace) {
                pos += 1;
            }
            let digits = bytes[pos..]
                .iter()
                .take_while(|b| b.is_ascii_digit())
                .count();
            let text = std::str::from_utf8(&bytes[pos..pos + digits]).unwrap_or("");
            fields.push(text.parse::<u32>().map_err(|_| "bad PPM header")?);
            pos += digits;
        }
        if fields[2] != 255 {
            return Err("PPM maxval is not 255".into());
        }
        (
            fields[0],
            fields[1],
            3,
            bytes.get(pos + 1..).unwrap_or_default(),
        )
    } else {
        return Err("not a binary PAM (P7) or PPM (P6) file".into());
    };
    if depth != 3 && depth != 4 {
        return Err(format!("unsupported depth {depth}"));
    }
    let depth = depth as usize;
    let needed = width as usize * height as usize * depth;
    if data.len() < needed {
        return Err(format!(
            "image data is {} bytes, expected {needed}",
            data.len()
        ));
    }
    Ok(RgbaImage::from_fn(width, height, |x, y| {
        let i = (y as usize * width as usize + x as usize) * depth;
        let p = &data[i..i + depth];
        Rgba([p[0], p[1], p[2], if depth == 4 { p[3] } else { 255 }])
    }))
}

/// True when the pixel differs by more than the tolerance, or exists in only one image.
pub fn pixel_off(a: &RgbaImage, e: &RgbaImage, x: u32, y: u32) -> bool {
    pixel_off_by(a, e, x, y, CHANNEL_TOLERANCE)
}

/// [`pixel_off`] with a channel allowed to differ by `tolerance`.
pub fn pixel_off_by(a: &RgbaImage, e: &RgbaImage, x: u32, y: u32, tolerance: u8) -> bool {
    match (a.get_pixel_checked(x, y), e.get_pixel_checked(x, y)) {
        (Some(pa), Some(pe)) => {
            pa.0.iter()
                .zip(pe.0)
                .any(|(&ca, ce)| ca.abs_diff(ce) > tolerance)
        }
        _ => true,
    }
}

/// Off pixels in red over a dimmed grey copy of the expected image.
pub fn diff_image(actual: &RgbaImage, expected: &RgbaImage) -> RgbaImage {
    diff_image_by(actual, expected, CHANNEL_TOLERANCE)
}

/// [`diff_image`] with a channel allowed to differ by `tolerance`.
pub fn diff_image_by(actual: &RgbaImage, expected: &RgbaImage, tolerance: u8) -> RgbaImage {
    let width = actual.width().max(expected.width());
    let height = actual.height().max(expected.height());
    RgbaImage::from_fn(width, height, |x, y| {
        if pixel_off_by(actual, expected, x, y, tolerance) {
            return Rgba([255, 0, 0, 255]);
        }
        let [r, g, b, _] = expected.get_pixel(x, y).0;
        let luma = (u32::from(r) * 299 + u32::from(g) * 587 + u32::from(b) * 114) / 1000;
        let grey = (luma / 3) as u8;
        Rgba([grey, grey, grey, 255])
    })
}

/// A prototype's parameter with an array declarator written as the pointer it is:
/// `const GLfloat m[16]` (as Mesa's gl.h and softgl's declare the transpose matrices)
/// is `const GLfloat *m`.
pub fn array_as_pointer(param: &str) -> String {
    let param = param.trim();
    match (param.find('['), param.ends_with(']')) {
        (Some(open), true) => {
            let decl = param[..open].trim_end();
            let split = decl.rfind([' ', '*']).map_or(0, |i| i + 1);
            format!("{} *{}", decl[..split].trim_end(), &decl[split..])
        }
        _ => param.to_string(),
    }
}

/// A parameter list split at its top-level commas (a function-pointer parameter, such
/// as glDebugMessageCallback's, has commas of its own).
pub fn split_params(params: &str) -> Vec<&str> {
    let (mut out, mut depth, mut start) = (Vec::new(), 0, 0);
    for (i, c) in params.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&params[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&params[start..]);
    out
}

/// A function-pointer parameter (`void (*callback)(GLenum, ...)`) without its name,
/// as a cast spells it; None for other parameters.
pub fn function_pointer_type(param: &str) -> Option<String> {
    let star = param.find("(*")?;
    let close = star + param[star..].find(')')?;
    Some(
        format!("{}(*){}", &param[..star], &param[close + 1..])
            .trim()
            .to_string(),
    )
}

/// An Xvfb this test started; stopped (by its own PID) when dropped.
pub struct Xvfb {
    child: Child,
    pub display: String,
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

pub fn tool_exists(tool: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join(tool).is_file()))
}

/// Starts `Xvfb :N -screen 0 1024x768x24 -nolisten tcp` on the first free display number.
pub fn start_xvfb() -> Xvfb {
    start_xvfb_sized("1024x768x24")
}

/// [`start_xvfb`] with a screen of `geometry` (`WxHxDEPTH`).
pub fn start_xvfb_sized(geometry: &str) -> Xvfb {
    for n in 140..240 {
        let socket = PathBuf::from(format!("/tmp/.X11-unix/X{n}"));
        if socket.exists() || Path::new(&format!("/tmp/.X{n}-lock")).exists() {
            continue;
        }
        let display = format!(":{n}");
        let mut child = Command::new("Xvfb")
            .args([&display, "-screen", "0", geometry, "-nolisten", "tcp"])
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

/// The image-writing GLX programs of `glx_tests/` (tests/glx.rs, tests/glvnd_glx.rs),
/// with the images each writes into its output folder.
pub const GLX_PROGRAMS: [(&str, &[&str]); 7] = [
    (
        "scene",
        &[
            "visual",
            "visual_read",
            "fbconfig",
            "fbconfig_read",
            "resized",
            "resized_read",
        ],
    ),
    ("threads", &["thread0", "thread1"]),
    (
        "buffers",
        &[
            "back",
            "front",
            "front_window",
            "both_back",
            "both_front",
            "swapped_window",
        ],
    ),
    ("accum", &["returned", "returned_read"]),
    ("fbo", &["blitted", "blitted_read"]),
    (
        "multisample",
        &["ms_window", "ms_read", "ms_copytex", "ms_blit"],
    ),
    ("pixmap", &["pixmap", "glx_pixmap"]),
];
