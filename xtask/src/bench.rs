//! `cargo xtask bench [--quick] [--rounds N] [scene...]`: runs the C scenes in `bench/` on softgl,
//! Mesa llvmpipe and Mesa softpipe side by side and prints one table.
//!
//! Each `bench/X.c` is compiled twice, against softgl (`include/`, `-lOSMesa` from a
//! snapshot of `target/softgl/lib`, so a rebuild during the run cannot mix two builds in
//! one table) and against the system headers and Mesa's `-lOSMesa`. The softgl build runs
//! with `LD_LIBRARY_PATH` at that snapshot; the Mesa build runs with it unset (both
//! libraries have the soname `libOSMesa.so.8`), once with the default driver (llvmpipe,
//! `LP_NUM_THREADS` unset so it uses every core, as softgl does with `SOFTGL_THREADS`
//! unset) and once with `GALLIUM_DRIVER=softpipe` and fewer frames. Each run's `GL_RENDERER` is checked, so a run can never silently
//! measure the wrong library.
//!
//! Each frame scene runs `--rounds` times (3 by default) per renderer, the renderers
//! taking turns, and the fastest run is reported: other work on the machine only slows a
//! run down, and single runs moved by 10–20%. The rounds go over all the scenes and
//! sizes in turn (round 1 of everything, then round 2, ...): on a shared host a slow
//! phase lasted minutes, and it then slows one run of many rows, not every run of a few.
//!
//! Per run: the program's own `ms_per_frame` (frames after one warm-up frame), and the peak
//! RSS of the process from `wait4`. `startup` instead times whole processes (wall clock
//! from spawn to exit, the mean over several runs). The last frames of softgl and llvmpipe
//! are compared: at most 0.5% of pixels may differ by more than 1/255 in a channel, so
//! speed can never come from drawing less. On a mismatch both images are kept as PNGs in
//! `target/softgl/bench/`.
//!
//! The timings are informative only; no test depends on them.

use std::io::Read;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Pixel sizes of the frame scenes; `--quick` runs only the first.
const SIZES: [(u32, u32); 2] = [(1024, 768), (1920, 1080)];

/// Runs per renderer of each frame scene (`--rounds N`); the fastest is reported.
const DEFAULT_ROUNDS: u32 = 3;
/// The window of the startup scene.
const STARTUP_SIZE: (u32, u32) = (320, 240);
/// A pixel is off when a channel differs by more than this.
const CHANNEL_TOLERANCE: u8 = 1;
/// The largest fraction of off pixels that still passes.
const MAX_OFF_FRACTION: f64 = 0.005;
/// A run taking longer than this is killed (and reported).
const TIMEOUT: Duration = Duration::from_secs(300);

/// Frame counts include the untimed warm-up frame (so at least 2), `startup` counts
/// processes.
struct Scene {
    name: &'static str,
    what: &'static str,
    /// softgl and llvmpipe: (full, quick).
    frames: (u32, u32),
    /// softpipe: (full, quick).
    softpipe_frames: (u32, u32),
    /// A Python program in `bench/` (run by python3 with `MUJOCO_GL=osmesa`) instead of
    /// `bench/NAME.c`, and the sizes it runs at instead of [`SIZES`].
    python: Option<(&'static str, &'static [(u32, u32)])>,
}

const SCENES: &[Scene] = &[
    Scene {
        name: "spheres",
        what: "vertex-bound: 48 lit smooth spheres, 98k triangles in strips",
        frames: (21, 6),
        softpipe_frames: (4, 2),
        python: None,
    },
    Scene {
        name: "spheres_list",
        what: "the spheres, each a glCallList of one compiled display list",
        frames: (21, 6),
        softpipe_frames: (4, 2),
        python: None,
    },
    Scene {
        name: "spheres_array",
        what: "the spheres from vertex arrays, glDrawArrays per strip",
        frames: (21, 6),
        softpipe_frames: (4, 2),
        python: None,
    },
    Scene {
        name: "spheres_textured",
        what: "the spheres textured: trilinear mipmaps, sphere-map texgen",
        frames: (21, 6),
        softpipe_frames: (4, 2),
        python: None,
    },
    Scene {
        name: "spheres_vbo",
        what: "the spheres from one buffer object, glDrawArrays per strip",
        frames: (21, 6),
        softpipe_frames: (4, 2),
        python: None,
    },
    Scene {
        name: "spheres_multitexture",
        what: "the textured spheres with a second unit: object-linear stripes, GL_COMBINE",
        frames: (21, 6),
        softpipe_frames: (4, 2),
        python: None,
    },
    Scene {
        name: "fill",
        what: "fill-bound: 16 full-screen smooth quads, depth tested",
        frames: (11, 4),
        softpipe_frames: (3, 2),
        python: None,
    },
    Scene {
        name: "floor",
        what: "fill-bound, textured: 8 slanted floor quads, trilinear 512² RGBA, blended",
        frames: (11, 4),
        softpipe_frames: (3, 2),
        python: None,
    },
    Scene {
        name: "tiny",
        what: "setup-bound: 250k lit triangles of 1-3 pixels",
        frames: (11, 4),
        softpipe_frames: (2, 2),
        python: None,
    },
    Scene {
        name: "flat_colormat",
        what: "spheres with GL_FLAT and GL_COLOR_MATERIAL",
        frames: (21, 6),
        softpipe_frames: (4, 2),
        python: None,
    },
    Scene {
        name: "quad_strips",
        what: "2400 lit GL_QUAD_STRIPs of 100 vertices, frames back to back (no glFinish)",
        frames: (11, 4),
        softpipe_frames: (2, 2),
        python: None,
    },
    Scene {
        name: "quad_strips_color",
        what: "quad_strips with glColor per vertex, GL_FLAT, GL_COLOR_MATERIAL",
        frames: (11, 4),
        softpipe_frames: (2, 2),
        python: None,
    },
    Scene {
        name: "quad_strips_read",
        what: "quad_strips with each frame read back (glReadPixels)",
        frames: (11, 4),
        softpipe_frames: (2, 2),
        python: None,
    },
    Scene {
        name: "startup",
        what: "whole process: context, one lit sphere at 320x240, readback, exit",
        frames: (20, 10),
        softpipe_frames: (20, 10),
        python: None,
    },
    Scene {
        name: "mujoco",
        what: "MuJoCo's mujoco.Renderer loop: a step and a read-back frame, 4 samples, shadows",
        frames: (11, 4),
        softpipe_frames: (2, 2),
        python: Some(("mujoco_loop.py", &[(640, 480)])),
    },
];

#[derive(Clone, Copy, PartialEq)]
enum Renderer {
    Softgl,
    Llvmpipe,
    Softpipe,
}

const RENDERERS: [Renderer; 3] = [Renderer::Softgl, Renderer::Llvmpipe, Renderer::Softpipe];

impl Renderer {
    fn name(self) -> &'static str {
        match self {
            Renderer::Softgl => "softgl",
            Renderer::Llvmpipe => "llvmpipe",
            Renderer::Softpipe => "softpipe",
        }
    }
}

/// One renderer's result for one row.
struct Measured {
    /// ms per frame, or for `startup` mean wall ms per process.
    ms: f64,
    /// Peak resident set, KiB (for `startup` the largest of the runs).
    rss_kib: i64,
    renderer: String,
    version: String,
}

struct Row {
    scene: &'static str,
    size: (u32, u32),
    runs: Vec<Result<Measured, String>>,
    /// Fraction of pixels off between softgl and llvmpipe.
    image: Result<f64, String>,
}

/// One finished process.
struct Process {
    wall: Duration,
    rss_kib: i64,
    stdout: String,
}

/// Parses the arguments, then builds softgl with `build` and runs the scenes.
pub fn run(
    root: &Path,
    args: &[String],
    build: fn(&Path) -> Result<PathBuf, String>,
) -> Result<(), String> {
    let mut quick = false;
    let mut rounds = DEFAULT_ROUNDS;
    let mut selected = Vec::new();
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--quick" => quick = true,
            "--rounds" => {
                rounds = args
                    .next()
                    .and_then(|n| n.parse().ok())
                    .filter(|&n: &u32| n >= 1)
                    .ok_or("--rounds takes a count of at least 1")?;
            }
            name => match SCENES.iter().find(|s| s.name == name) {
                Some(scene) => selected.push(scene),
                None => {
                    let names: Vec<_> = SCENES.iter().map(|s| s.name).collect();
                    return Err(format!(
                        "unknown scene {name:?}; usage: cargo xtask bench [--quick] [--rounds N] [{}]",
                        names.join(" | ")
                    ));
                }
            },
        }
    }
    if selected.is_empty() {
        selected = SCENES.iter().collect();
    }

    // Other work on the machine skews the timings; the table says how busy it was.
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    let load = load.split_whitespace().next().unwrap_or("?").to_string();
    let work = crate::target_dir(root).join("softgl/bench");
    std::fs::create_dir_all(&work).map_err(|e| format!("{}: {e}", work.display()))?;
    let lib = snapshot(&build(root)?, &work.join("lib"))?;
    let mut benches = Vec::new();
    for &scene in &selected {
        if scene.python.is_some() && !mujoco_installed() {
            eprintln!(
                "bench: {} SKIPPED: python3 cannot import mujoco (pip install mujoco PyOpenGL)",
                scene.name
            );
            continue;
        }
        benches.push((scene, Bench::compile(root, &lib, &work, scene)?));
    }
    // Round by round over every frame scene and size, so that a slow minute on the
    // machine falls on one run of each row rather than on all the runs of a few.
    let sizes = if quick { &SIZES[..1] } else { &SIZES[..] };
    let mut rows: Vec<Row> = Vec::new();
    let mut frame_rows = Vec::new();
    for (scene, bench) in &benches {
        if scene.name == "startup" {
            continue;
        }
        let sizes = scene.python.map_or(sizes, |(_, own)| own);
        for &size in sizes {
            frame_rows.push((rows.len(), *scene, bench));
            rows.push(Row {
                scene: scene.name,
                size,
                runs: Vec::new(),
                image: Err("not compared".to_string()),
            });
        }
    }
    let mut best: Vec<Vec<Option<Result<Measured, String>>>> = frame_rows
        .iter()
        .map(|_| RENDERERS.iter().map(|_| None).collect())
        .collect();
    for round in 0..rounds {
        for (&(row, scene, bench), runs) in frame_rows.iter().zip(&mut best) {
            bench.frames_round(scene, rows[row].size, quick, runs);
            if round + 1 == rounds {
                let runs = runs
                    .iter_mut()
                    .map(|run| run.take().unwrap_or_else(|| Err("not run".to_string())))
                    .collect();
                rows[row].runs = runs;
                rows[row].image = bench.compare(&rows[row].runs, rows[row].size);
            }
        }
    }
    for (scene, bench) in &benches {
        if scene.name == "startup" {
            rows.push(bench.startup(scene, quick));
        }
        bench.remove_binaries();
    }
    print_table(&rows, quick, rounds, &load);
    let _ = std::fs::remove_dir_all(&lib);
    Ok(())
}

/// Copies softgl's `libOSMesa.so.8` (with its link name) into `into`, so that every run
/// measures the same build even when the libraries are rebuilt meanwhile.
fn snapshot(lib: &Path, into: &Path) -> Result<PathBuf, String> {
    let soname = "libOSMesa.so.8";
    std::fs::create_dir_all(into).map_err(|e| format!("{}: {e}", into.display()))?;
    let copy = into.join(soname);
    std::fs::copy(lib.join(soname), &copy).map_err(|e| format!("{}: {e}", copy.display()))?;
    let link = into.join("libOSMesa.so");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(soname, &link).map_err(|e| format!("{}: {e}", link.display()))?;
    Ok(into.to_path_buf())
}

/// One scene's two executables.
struct Bench<'a> {
    lib: &'a Path,
    work: &'a Path,
    name: &'static str,
    softgl: PathBuf,
    mesa: PathBuf,
    /// A Python scene's program (both renderers run it).
    python: Option<PathBuf>,
}

/// Whether python3 has MuJoCo and PyOpenGL (the Python scene's needs).
fn mujoco_installed() -> bool {
    Command::new("python3")
        .args(["-c", "import mujoco, OpenGL"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

impl<'a> Bench<'a> {
    fn compile(
        root: &Path,
        lib: &'a Path,
        work: &'a Path,
        scene: &Scene,
    ) -> Result<Bench<'a>, String> {
        let name = scene.name;
        let source = root.join("bench").join(format!("{name}.c"));
        let softgl = work.join(format!("{name}-softgl"));
        let mesa = work.join(format!("{name}-mesa"));
        if let Some((program, _)) = scene.python {
            return Ok(Bench {
                lib,
                work,
                name,
                softgl,
                mesa,
                python: Some(root.join("bench").join(program)),
            });
        }
        let cc = || {
            let mut command = Command::new("cc");
            command.args(["-std=c99", "-Wall", "-Werror", "-O2"]);
            command
        };
        let mut command = cc();
        command
            .arg("-I")
            .arg(root.join("include"))
            .arg(&source)
            .arg("-L")
            .arg(lib)
            .args(["-lOSMesa", "-lm", "-o"])
            .arg(&softgl);
        crate::run(&mut command)?;
        let mut command = cc();
        command
            .arg(&source)
            .args(["-lOSMesa", "-lm", "-o"])
            .arg(&mesa);
        crate::run(&mut command).map_err(|e| {
            format!("{e}\n(benchmarks need Mesa's OSMesa: Debian package libosmesa6-dev)")
        })?;
        Ok(Bench {
            lib,
            work,
            name,
            softgl,
            mesa,
            python: None,
        })
    }

    fn remove_binaries(&self) {
        let _ = std::fs::remove_file(&self.softgl);
        let _ = std::fs::remove_file(&self.mesa);
    }

    fn image_path(&self, renderer: Renderer) -> PathBuf {
        self.work
            .join(format!("{}-{}.pam", self.name, renderer.name()))
    }

    /// The command that runs this scene on `renderer`.
    fn command(&self, renderer: Renderer, size: (u32, u32), frames: u32) -> Command {
        let mut command = match (&self.python, renderer) {
            (Some(program), _) => {
                let mut command = Command::new("python3");
                command
                    .arg(program)
                    .env("MUJOCO_GL", "osmesa")
                    .env("PYOPENGL_PLATFORM", "osmesa");
                command
            }
            (None, Renderer::Softgl) => Command::new(&self.softgl),
            (None, _) => Command::new(&self.mesa),
        };
        command
            .arg(size.0.to_string())
            .arg(size.1.to_string())
            .arg(frames.to_string())
            .arg(self.image_path(renderer))
            .env_remove("LP_NUM_THREADS")
            .env_remove("SOFTGL_THREADS")
            .env_remove("GALLIUM_DRIVER");
        match renderer {
            Renderer::Softgl => command.env("LD_LIBRARY_PATH", self.lib),
            Renderer::Llvmpipe => command.env_remove("LD_LIBRARY_PATH"),
            Renderer::Softpipe => command
                .env_remove("LD_LIBRARY_PATH")
                .env("GALLIUM_DRIVER", "softpipe"),
        };
        command
    }

    /// Runs once, checking that it exits cleanly on the expected renderer.
    fn run_once(
        &self,
        renderer: Renderer,
        size: (u32, u32),
        frames: u32,
    ) -> Result<(Process, Measured), String> {
        let process = measure(self.command(renderer, size, frames))?;
        let field = |key: &str| {
            process.stdout.lines().find_map(|line| {
                line.strip_prefix(key)
                    .and_then(|rest| rest.strip_prefix('='))
                    .map(str::to_string)
            })
        };
        let name = field("renderer").unwrap_or_default();
        if !name.contains(renderer.name()) {
            return Err(format!(
                "GL_RENDERER is {name:?}, expected {}",
                renderer.name()
            ));
        }
        if let Some(error) = field("gl_error") {
            return Err(format!("glGetError returned {error}"));
        }
        let ms = field(if frames >= 2 {
            "ms_per_frame"
        } else {
            "first_frame_ms"
        })
        .and_then(|v| v.parse().ok())
        .ok_or_else(|| format!("no timing in the output: {:?}", process.stdout))?;
        let measured = Measured {
            ms,
            rss_kib: process.rss_kib,
            renderer: name,
            version: field("version").unwrap_or_default(),
        };
        Ok((process, measured))
    }

    /// One round of a frame scene at one size: a run on each renderer in turn, each
    /// kept in `runs` when it is the fastest so far (other work on the machine only
    /// ever slows a run down). A renderer that failed is not run again.
    fn frames_round(
        &self,
        scene: &Scene,
        size: (u32, u32),
        quick: bool,
        runs: &mut [Option<Result<Measured, String>>],
    ) {
        let pick = |(full, short): (u32, u32)| if quick { short } else { full };
        for (run, &renderer) in runs.iter_mut().zip(RENDERERS.iter()) {
            if matches!(run, Some(Err(_))) {
                continue;
            }
            let frames = match renderer {
                Renderer::Softpipe => pick(scene.softpipe_frames),
                _ => pick(scene.frames),
            };
            eprint!(
                "bench: {} {}x{} {} ({frames} frames)... ",
                scene.name,
                size.0,
                size.1,
                renderer.name()
            );
            let result = self.run_once(renderer, size, frames).map(|(_, m)| m);
            match &result {
                Ok(m) => eprintln!("{:.2} ms/frame", m.ms),
                Err(e) => eprintln!("FAILED: {e}"),
            }
            *run = Some(match (run.take(), result) {
                (Some(Ok(best)), Ok(m)) => Ok(Measured {
                    rss_kib: best.rss_kib.max(m.rss_kib),
                    ..if m.ms < best.ms { m } else { best }
                }),
                (_, result) => result,
            });
        }
    }

    /// `startup`: whole processes, alternating the renderers, after one untimed run each
    /// (which brings the libraries into the page cache).
    fn startup(&self, scene: &Scene, quick: bool) -> Row {
        let count = if quick {
            scene.frames.1
        } else {
            scene.frames.0
        };
        let size = STARTUP_SIZE;
        eprintln!(
            "bench: startup {}x{}: {count} processes per renderer...",
            size.0, size.1
        );
        let mut totals: Vec<Result<Measured, String>> = RENDERERS
            .iter()
            .map(|&renderer| {
                self.run_once(renderer, size, 1).map(|(_, m)| Measured {
                    ms: 0.0,
                    rss_kib: 0,
                    ..m
                })
            })
            .collect();
        for _ in 0..count {
            for (i, &renderer) in RENDERERS.iter().enumerate() {
                if let Ok(total) = &mut totals[i] {
                    match self.run_once(renderer, size, 1) {
                        Ok((process, _)) => {
                            total.ms += process.wall.as_secs_f64() * 1e3;
                            total.rss_kib = total.rss_kib.max(process.rss_kib);
                        }
                        Err(e) => totals[i] = Err(e),
                    }
                }
            }
        }
        for total in totals.iter_mut().flatten() {
            total.ms /= f64::from(count.max(1));
        }
        let image = self.compare(&totals, size);
        Row {
            scene: scene.name,
            size,
            runs: totals,
            image,
        }
    }

    /// Compares softgl's last frame with llvmpipe's, keeps PNGs of both on a mismatch and
    /// removes the PAMs.
    fn compare(&self, runs: &[Result<Measured, String>], size: (u32, u32)) -> Result<f64, String> {
        let result = (|| {
            if runs[0].is_err() || runs[1].is_err() {
                return Err("not compared".to_string());
            }
            let softgl = read_pam(&self.image_path(Renderer::Softgl))?;
            let llvmpipe = read_pam(&self.image_path(Renderer::Llvmpipe))?;
            let off = off_fraction(&softgl, &llvmpipe)?;
            if off > MAX_OFF_FRACTION {
                for (renderer, image) in
                    [(Renderer::Softgl, softgl), (Renderer::Llvmpipe, llvmpipe)]
                {
                    let png = self.work.join(format!(
                        "{}-{}x{}-{}.png",
                        self.name,
                        size.0,
                        size.1,
                        renderer.name()
                    ));
                    image
                        .save(&png)
                        .map_err(|e| format!("{}: {e}", png.display()))?;
                    eprintln!("bench: MISMATCH, kept {}", png.display());
                }
            }
            Ok(off)
        })();
        for renderer in RENDERERS {
            let _ = std::fs::remove_file(self.image_path(renderer));
        }
        result
    }
}

/// Runs a command to its end with stdin closed and stdout captured, and returns its wall
/// time (spawn to exit) and peak RSS (`wait4`). Fails on a non-zero exit, a signal or
/// [`TIMEOUT`], with the tail of its stderr.
fn measure(mut command: Command) -> Result<Process, String> {
    command
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    // At exec, Linux folds the peak RSS of the address space being replaced into the
    // child's ru_maxrss. std spawns through posix_spawn (vfork), where that address space
    // is this process's, whose peak includes the images it compared; any pre_exec hook
    // makes std fork instead, and a forked copy's peak is only our current RSS (a few
    // MB, below any GL program's).
    // SAFETY: the hook does nothing, which is async-signal-safe.
    unsafe { command.pre_exec(|| Ok(())) };
    let start = Instant::now();
    let mut child = command
        .spawn()
        .map_err(|e| format!("cannot run {command:?}: {e}"))?;
    let pid = child.id() as libc::pid_t;
    let readers = [
        child
            .stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
        child
            .stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    ]
    .map(|pipe| {
        std::thread::spawn(move || {
            let mut text = String::new();
            if let Some(mut pipe) = pipe {
                let _ = pipe.read_to_string(&mut text);
            }
            text
        })
    });

    // The watchdog kills the child after TIMEOUT. The main thread first waits with
    // WNOWAIT, which leaves the child a zombie, so its pid cannot be reused before the
    // watchdog has stopped; only then does wait4 reap it and read its rusage.
    let (done, stop) = mpsc::channel::<()>();
    let watchdog = std::thread::spawn(move || {
        let timed_out = stop.recv_timeout(TIMEOUT) == Err(mpsc::RecvTimeoutError::Timeout);
        if timed_out {
            // SAFETY: the child is at worst a zombie here (not yet reaped), so `pid` is
            // still ours.
            unsafe { libc::kill(pid, libc::SIGKILL) };
        }
        timed_out
    });
    loop {
        // SAFETY: an all-zero siginfo_t is a valid value for waitid to fill.
        let mut info: libc::siginfo_t = unsafe { std::mem::zeroed() };
        // SAFETY: `info` is a valid, writable siginfo_t.
        let r = unsafe {
            libc::waitid(
                libc::P_PID,
                pid as libc::id_t,
                &mut info,
                libc::WEXITED | libc::WNOWAIT,
            )
        };
        if r == 0 {
            break;
        }
        let error = std::io::Error::last_os_error();
        if error.kind() != std::io::ErrorKind::Interrupted {
            return Err(format!("waitid: {error}"));
        }
    }
    let wall = start.elapsed();
    let _ = done.send(());
    let timed_out = watchdog.join().unwrap_or(false);
    let mut status = 0;
    // SAFETY: an all-zero rusage is a valid value for wait4 to fill.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: `status` and `usage` are valid and writable; the child is a zombie of ours.
    if unsafe { libc::wait4(pid, &mut status, 0, &mut usage) } != pid {
        return Err(format!("wait4: {}", std::io::Error::last_os_error()));
    }
    drop(child);
    let [stdout, stderr] = readers.map(|r| r.join().unwrap_or_default());

    let failure = if timed_out {
        Some(format!("killed after {} s", TIMEOUT.as_secs()))
    } else if libc::WIFSIGNALED(status) {
        Some(format!("crashed (signal {})", libc::WTERMSIG(status)))
    } else if libc::WEXITSTATUS(status) != 0 {
        Some(format!("exit status {}", libc::WEXITSTATUS(status)))
    } else {
        None
    };
    match failure {
        Some(failure) => {
            let tail: Vec<&str> = stderr.lines().rev().take(5).collect();
            let tail: Vec<&str> = tail.into_iter().rev().collect();
            Err(format!("{failure}; stderr: {}", tail.join(" / ")))
        }
        None => Ok(Process {
            wall,
            rss_kib: usage.ru_maxrss,
            stdout,
        }),
    }
}

/// Reads the RGBA PAM (P7, RGB_ALPHA, top row first) the benchmarks write.
fn read_pam(path: &Path) -> Result<image::RgbaImage, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let end = bytes
        .windows(7)
        .position(|w| w == b"ENDHDR\n")
        .ok_or_else(|| format!("{}: PAM header has no ENDHDR", path.display()))?;
    let header = String::from_utf8_lossy(&bytes[..end]);
    let field = |key: &str| -> Result<u32, String> {
        header
            .lines()
            .find_map(|l| l.strip_prefix(key)?.trim().parse().ok())
            .ok_or_else(|| format!("{}: PAM header lacks {key}", path.display()))
    };
    let (w, h) = (field("WIDTH")?, field("HEIGHT")?);
    if field("DEPTH")? != 4 {
        return Err(format!("{}: PAM is not RGBA", path.display()));
    }
    image::RgbaImage::from_raw(w, h, bytes[end + 7..].to_vec())
        .ok_or_else(|| format!("{}: PAM data is short", path.display()))
}

/// The fraction of pixels with a channel off by more than [`CHANNEL_TOLERANCE`].
fn off_fraction(a: &image::RgbaImage, b: &image::RgbaImage) -> Result<f64, String> {
    if a.dimensions() != b.dimensions() {
        return Err(format!(
            "sizes differ: {:?} vs {:?}",
            a.dimensions(),
            b.dimensions()
        ));
    }
    let off = a
        .pixels()
        .zip(b.pixels())
        .filter(|(p, q)| {
            p.0.iter()
                .zip(q.0.iter())
                .any(|(x, y)| x.abs_diff(*y) > CHANNEL_TOLERANCE)
        })
        .count();
    Ok(off as f64 / f64::from((a.width() * a.height()).max(1)))
}

fn print_table(rows: &[Row], quick: bool, rounds: u32, load: &str) {
    let header = [
        "scene",
        "size",
        "softgl ms",
        "llvmpipe ms",
        "softpipe ms",
        "softgl/llvmpipe",
        "softpipe/softgl",
        "RSS softgl MB",
        "RSS llvmpipe MB",
        "image vs llvmpipe",
    ];
    let mut lines = vec![header.map(str::to_string).to_vec()];
    let mut notes = Vec::new();
    for row in rows {
        let ms = |i: usize| row.runs[i].as_ref().ok().map(|m| m.ms);
        let rss = |i: usize| {
            row.runs[i].as_ref().map_or("-".to_string(), |m| {
                format!("{:.1}", m.rss_kib as f64 / 1024.0)
            })
        };
        let ratio = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) if b > 0.0 => format!("{:.2}x", a / b),
            _ => "-".to_string(),
        };
        let image = match &row.image {
            Ok(off) if *off <= MAX_OFF_FRACTION => format!("ok ({:.3}% off)", off * 100.0),
            Ok(off) => format!("MISMATCH ({:.3}% off)", off * 100.0),
            Err(e) => format!("- ({e})"),
        };
        lines.push(vec![
            row.scene.to_string(),
            format!("{}x{}", row.size.0, row.size.1),
            ms(0).map_or("FAILED".into(), |v| format!("{v:.2}")),
            ms(1).map_or("FAILED".into(), |v| format!("{v:.2}")),
            ms(2).map_or("FAILED".into(), |v| format!("{v:.2}")),
            ratio(ms(0), ms(1)),
            ratio(ms(2), ms(0)),
            rss(0),
            rss(1),
            image,
        ]);
        for (renderer, run) in RENDERERS.iter().zip(&row.runs) {
            if let Err(e) = run {
                notes.push(format!(
                    "{} {}x{} on {}: {e}",
                    row.scene,
                    row.size.0,
                    row.size.1,
                    renderer.name()
                ));
            }
        }
    }
    let widths: Vec<usize> = (0..header.len())
        .map(|c| lines.iter().map(|l| l[c].len()).max().unwrap_or(0))
        .collect();
    println!();
    for (n, line) in lines.iter().enumerate() {
        let cells: Vec<String> = line
            .iter()
            .zip(&widths)
            .enumerate()
            .map(|(c, (cell, &w))| {
                if c < 2 || c + 1 == line.len() {
                    format!("{cell:<w$}")
                } else {
                    format!("{cell:>w$}")
                }
            })
            .collect();
        println!("{}", cells.join("  ").trim_end());
        if n == 0 {
            println!(
                "{}",
                "-".repeat(widths.iter().sum::<usize>() + 2 * (widths.len() - 1))
            );
        }
    }

    println!();
    println!(
        "ms: per frame after one warm-up frame, the fastest of {rounds} run(s) per renderer \
         (renderers taking turns, each round over every scene); startup: mean wall time \
         per process. \
         RSS: peak resident set (wait4). image: pixels with a channel off by > {CHANNEL_TOLERANCE}/255, \
         ok up to {}%.{}",
        MAX_OFF_FRACTION * 100.0,
        if quick { " (--quick: fewer frames)" } else { "" }
    );
    for scene in SCENES {
        if rows.iter().any(|r| r.scene == scene.name) {
            println!("  {:<14} {}", scene.name, scene.what);
        }
    }
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines().find_map(|l| {
                Some(
                    l.strip_prefix("model name")?
                        .trim_start_matches([' ', '\t', ':'])
                        .to_string(),
                )
            })
        })
        .unwrap_or_else(|| "unknown CPU".to_string());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    println!("machine: {cores} CPUs, {cpu}; 1-minute load average before the run: {load}");
    for (i, renderer) in RENDERERS.iter().enumerate() {
        if let Some(m) = rows.iter().find_map(|r| r.runs[i].as_ref().ok()) {
            println!("{:<9} {} / {}", renderer.name(), m.renderer, m.version);
        }
    }
    for note in notes {
        println!("FAILED: {note}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sh(script: &str) -> Command {
        let mut command = Command::new("sh");
        command.args(["-c", script]);
        command
    }

    #[test]
    fn measure_reports_output_and_rss() {
        let process = measure(sh("echo ms_per_frame=1.5; echo noise >&2")).unwrap();
        assert_eq!(process.stdout, "ms_per_frame=1.5\n");
        assert!(process.rss_kib > 0);
    }

    /// The kernel folds the pre-exec address space's peak RSS into the child's
    /// `ru_maxrss`; spawned through vfork that would be this process's peak.
    #[test]
    fn measured_rss_is_the_child_s_own() {
        let mut big = vec![1u8; 256 << 20];
        big.iter_mut().step_by(4096).for_each(|b| *b = 2);
        assert!(std::hint::black_box(&big)[4096] == 2);
        drop(big);
        let process = measure(sh("true")).unwrap();
        assert!(process.rss_kib < 64 << 10, "{} KiB", process.rss_kib);
    }

    #[test]
    fn measure_reports_crashes_and_exit_codes() {
        let crash = measure(sh("echo dying >&2; kill -SEGV $$")).err().unwrap();
        assert!(crash.starts_with("crashed (signal 11)"), "{crash}");
        assert!(crash.contains("dying"), "{crash}");
        let exit = measure(sh("exit 3")).err().unwrap();
        assert!(exit.starts_with("exit status 3"), "{exit}");
    }

    #[test]
    fn off_fraction_counts_pixels_beyond_one_step() {
        let a = image::RgbaImage::from_raw(2, 2, vec![10; 16]).unwrap();
        let mut b = a.clone();
        b.get_pixel_mut(0, 0).0[1] = 11; // within 1/255
        b.get_pixel_mut(1, 1).0[3] = 12; // off
        assert_eq!(off_fraction(&a, &b).unwrap(), 0.25);
    }
}
