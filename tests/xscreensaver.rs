//! xscreensaver's GL hacks (Debian's xscreensaver-gl 6.06) on softgl through libglvnd's
//! EGL: every hack makes its context with EGL on X11 (eglGetPlatformDisplay
//! (EGL_PLATFORM_X11_KHR, Display *), eglChooseConfig, eglCreatePlatformWindowSurface,
//! eglBindAPI(EGL_OPENGL_API), eglSwapBuffers) and links glvnd's libGL, so
//! `__EGL_VENDOR_LIBRARY_FILENAMES=<lib>/softgl_egl.json` alone puts it on softgl with
//! Mesa installed and untouched.
//!
//! Each hack runs under a private 320×240 Xvfb with `-root`, as the xscreensaver daemon
//! starts hacks, for a couple of seconds, with `SOFTGL_DUMP` set, two at a time. A hack
//! passes when it is still running at the end (no crash, no exit), its process has
//! softgl's EGL vendor library loaded and not Mesa's (the frames dumped are softgl's own:
//! only softgl writes them), it presented frames, and a frame it presented is not blank
//! (more than one colour: the last alone is not enough to look at, since some hacks fade
//! to black between their scenes).
//!
//! `HACKS` is the CI list (63 of the 80 hacks of xscreensaver-gl; see docs/DESIGN.md for
//! the others). `SOFTGL_XSCREENSAVER_ALL=1` runs every hack found instead (with
//! xscreensaver-gl-extra too) and only prints the results. Skipped with a note when Xvfb,
//! libglvnd's libEGL or the hacks are missing.

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::Duration;

/// How long each hack runs.
const RUN: Duration = Duration::from_secs(2);

/// How much longer a hack that has shown only blank frames after `RUN` may run, a
/// second at a time, before it is judged by the same rule: some open with dozens of
/// black frames (gltext's first 45, about 1.3 s on an idle machine, more than `RUN`
/// on a loaded one).
const GRACE: Duration = Duration::from_secs(6);

/// The CI list: hacks of xscreensaver-gl that draw a non-blank frame within `RUN` (and
/// `GRACE`).
const HACKS: [&str; 63] = [
    "antinspect",
    "antspotlight",
    "atunnel",
    "beats",
    "blinkbox",
    "bubble3d",
    "cityflow",
    "covid19",
    "crumbler",
    "cubestorm",
    "discoball",
    "dymaxionmap",
    "endgame",
    "engine",
    "etruscanvenus",
    "flipflop",
    "flipscreen3d",
    "flyingtoasters",
    "gears",
    "geodesic",
    "geodesicgears",
    "gflux",
    "gibson",
    "glblur",
    "glcells",
    "gleidescope",
    "glknots",
    "glschool",
    "glslideshow",
    "gltext",
    "headroom",
    "hydrostat",
    "hypertorus",
    "jigglypuff",
    "kaleidocycle",
    "lavalite",
    "lockward",
    "maze3d",
    "mirrorblob",
    "moebius",
    "moebiusgears",
    "molecule",
    "morph3d",
    "nakagin",
    "peepers",
    "pipes",
    "polyhedra",
    "polytopes",
    "projectiveplane",
    "pulsar",
    "queens",
    "raverhoop",
    "romanboy",
    "sierpinski3d",
    "sonar",
    "sphereeversion",
    "spheremonics",
    "splitflap",
    "splodesic",
    "squirtorus",
    "stonerview",
    "superquadrics",
    "topblock",
];

/// Files in the hack folder that are not GL hacks.
const NOT_HACKS: [&str; 2] = ["xscreensaver-gl-visual", "mapscroller.pl"];

fn hack_dir() -> Option<PathBuf> {
    ["/usr/libexec/xscreensaver", "/usr/lib/xscreensaver"]
        .iter()
        .map(PathBuf::from)
        .find(|d| d.join("gears").is_file())
}

/// What one run showed.
struct Outcome {
    hack: String,
    frames: usize,
    colours: usize,
    /// Why it failed, if it did.
    failure: Option<String>,
}

/// The most distinct colours (up to 65) in one of the frames that decode (the one being
/// written when the hack was stopped may be cut short), and the frame count.
fn frames(dir: &Path) -> (usize, usize) {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    files.sort();
    let colours = files.iter().rev().filter_map(|f| {
        let image = image::open(f).ok()?.to_rgb8();
        let mut seen = std::collections::HashSet::new();
        for p in image.pixels() {
            seen.insert(p.0);
            if seen.len() > 64 {
                break;
            }
        }
        Some(seen.len())
    });
    (files.len(), colours.max().unwrap_or(0))
}

fn run_hack(dir: &Path, hack: &str, display: &str, vendor: &Path, work: &Path) -> Outcome {
    let dump = work.join(hack);
    let _ = std::fs::remove_dir_all(&dump);
    let stderr_path = work.join(format!("{hack}.stderr"));
    let fail = |why: String| Outcome {
        hack: hack.to_string(),
        frames: 0,
        colours: 0,
        failure: Some(why),
    };
    let stderr = match std::fs::File::create(&stderr_path) {
        Ok(f) => f,
        Err(e) => return fail(format!("cannot write {}: {e}", stderr_path.display())),
    };
    let child = Command::new(dir.join(hack))
        .arg("-root")
        .env("DISPLAY", display)
        .env("__EGL_VENDOR_LIBRARY_FILENAMES", vendor)
        .env("SOFTGL_DUMP", &dump)
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("EGL_PLATFORM")
        .env_remove("__EGL_VENDOR_LIBRARY_DIRS")
        .env_remove("XSCREENSAVER_WINDOW")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn();
    let mut child = match child {
        Ok(c) => c,
        Err(e) => return fail(format!("cannot start: {e}")),
    };
    std::thread::sleep(RUN);
    let mut waited = Duration::ZERO;
    while waited < GRACE && matches!(child.try_wait(), Ok(None)) && frames(&dump).1 < 2 {
        std::thread::sleep(Duration::from_secs(1));
        waited += Duration::from_secs(1);
    }
    let early = child.try_wait().ok().flatten();
    let maps = std::fs::read_to_string(format!("/proc/{}/maps", child.id())).unwrap_or_default();
    if early.is_none() {
        // SAFETY: kill(2) on the PID of our own child, not yet reaped.
        unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) };
    }
    let _ = support::wait_with_timeout(&mut child, Duration::from_secs(5));
    let (frames, colours) = frames(&dump);
    let tail = |path: &Path| {
        let text = std::fs::read_to_string(path).unwrap_or_default();
        let lines: Vec<&str> = text.lines().collect();
        lines[lines.len().saturating_sub(3)..].join(" | ")
    };
    let failure = if let Some(status) = early {
        Some(format!(
            "stopped by itself ({status}): {}",
            tail(&stderr_path)
        ))
    } else if !maps.contains("libEGL_softgl.so") || maps.contains("libEGL_mesa.so") {
        Some("softgl's EGL vendor library is not the one loaded".to_string())
    } else if frames == 0 {
        Some(format!("no frame presented: {}", tail(&stderr_path)))
    } else if colours < 2 {
        Some(format!("every frame blank (one colour) of {frames}"))
    } else {
        None
    };
    Outcome {
        hack: hack.to_string(),
        frames,
        colours,
        failure,
    }
}

#[test]
fn xscreensaver_gl_hacks_draw_on_softgl() {
    let Some(dir) = hack_dir() else {
        eprintln!("xscreensaver: SKIPPED: no xscreensaver GL hacks (Debian: apt-get install xscreensaver-gl)");
        return;
    };
    if !support::tool_exists("Xvfb") {
        eprintln!("xscreensaver: SKIPPED: no Xvfb (Debian: apt-get install xvfb)");
        return;
    }
    let glvnd = [
        "/usr/lib/x86_64-linux-gnu",
        "/usr/lib/aarch64-linux-gnu",
        "/usr/lib",
    ]
    .iter()
    .any(|d| Path::new(d).join("libEGL.so.1").exists());
    if !glvnd {
        eprintln!(
            "xscreensaver: SKIPPED: no libglvnd libEGL.so.1 (Debian: apt-get install libegl1)"
        );
        return;
    }
    let vendor = support::lib_dir().join("softgl_egl.json");
    assert!(
        vendor.exists(),
        "{} is missing: run `cargo xtask build` first (cargo xtask test does)",
        vendor.display()
    );
    let all = std::env::var("SOFTGL_XSCREENSAVER_ALL").is_ok_and(|v| !v.is_empty() && v != "0");
    let hacks: Vec<String> = if all {
        let mut found: Vec<String> = std::fs::read_dir(&dir)
            .expect("the hack folder")
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| !NOT_HACKS.contains(&n.as_str()))
            .collect();
        found.sort();
        found
    } else {
        let missing: Vec<&str> = HACKS
            .iter()
            .copied()
            .filter(|h| !dir.join(h).is_file())
            .collect();
        assert!(
            missing.is_empty(),
            "hacks of the CI list missing from {}: {missing:?}",
            dir.display()
        );
        HACKS.iter().map(|h| h.to_string()).collect()
    };
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("xscreensaver");
    std::fs::create_dir_all(&work).expect("scratch folder");
    let xvfb = support::start_xvfb_sized("320x240x24");
    // Two at a time (each draws its own frames onto the same root window).
    let queue = Mutex::new(hacks.clone());
    let results = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let Some(hack) = queue.lock().unwrap().pop() else {
                    return;
                };
                let outcome = run_hack(&dir, &hack, &xvfb.display, &vendor, &work);
                results.lock().unwrap().push(outcome);
            });
        }
    });
    drop(xvfb);
    let mut results = results.into_inner().unwrap();
    results.sort_by(|a, b| a.hack.cmp(&b.hack));
    let passed: Vec<&Outcome> = results.iter().filter(|o| o.failure.is_none()).collect();
    for o in &results {
        match &o.failure {
            None => println!(
                "xscreensaver {}: ok, {} frames, up to {}{} colours in one",
                o.hack,
                o.frames,
                o.colours.min(64),
                if o.colours > 64 { "+" } else { "" }
            ),
            Some(why) => println!("xscreensaver {}: FAILED: {why}", o.hack),
        }
    }
    println!(
        "xscreensaver: {} of {} hacks draw on softgl",
        passed.len(),
        results.len()
    );
    if all {
        return;
    }
    let failed: Vec<String> = results
        .iter()
        .filter_map(|o| o.failure.as_ref().map(|f| format!("{}: {f}", o.hack)))
        .collect();
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}
