//! Golden-image tests: every C program in `c_tests/` rendered by softgl and by Mesa.
//!
//! Each `c_tests/X.c` is an OSMesa program that draws, writes one image (PAM) to the
//! path in `argv[1]` and may print lines to stdout. For each scene this test
//!
//! 1. builds it against softgl's headers (`include/`) and libraries and runs it with
//!    `LD_LIBRARY_PATH` set to softgl's library folder;
//! 2. when Mesa's OSMesa is installed (the system `<GL/osmesa.h>` and `-lOSMesa`
//!    link), builds it against the system headers and Mesa, runs it plainly (the live
//!    reference, "Mesa live"), and compares softgl with it; it also runs that
//!    Mesa-built binary with softgl's `LD_LIBRARY_PATH` (the drop-in check) and compares
//!    that with Mesa live too;
//! 3. compares softgl with the committed reference `tests/reference/X.png` (and
//!    `X.txt`, the expected stdout, present when it is not empty), made by Mesa 22.3
//!    llvmpipe, so the suite still means something where Mesa has no OSMesa.
//!
//! A pixel is off when any of R, G, B, A differs by more than 1 (of 255). A comparison
//! passes when at most 0.5% of the pixels are off, both images have the same size and
//! stdout is identical, and the scene has no more pixels off than the figure recorded
//! for it in `tests/reference/pixels_off.tsv` (0 when it is not listed). Each scene is
//! one test, named by its file stem (`cargo test --test c_tests lines` runs the scenes
//! whose names contain "lines"; `-- --exact lines` that one), and prints one line
//! (`scene X: N of M pixels off vs Mesa live (P%), K vs reference, D drop-in`, where D
//! counts the drop-in run's pixels off vs Mesa live). A failed comparison writes
//! `target/c_test_failures/X_{actual,expected,diff}.png` (vs Mesa live; `X_ref_*` vs
//! the reference, `X_dropin_*` for the drop-in run; the diff shows off pixels red on a
//! dimmed grey copy of the expected image) and, when stdout differs,
//! `X_*{actual,expected}.txt`.
//!
//! A scene may also write raw values (`ct_raw_write` in `c_tests/common.h`: an OSMesa
//! buffer of 16-bit or float channels, glReadPixels in GL_FLOAT) to the file the harness
//! names in `CT_RAW`; each record is compared bit for bit with Mesa's (and with the
//! committed `tests/reference/X.raw`), and passes when no more of its values differ
//! than `pixels_off.tsv` records under `X:record name` (0 when not listed). The scene's
//! line is then followed by one per record (`  raw R: N of M values not bit-equal (max
//! D)`, D in the record's units: codes or floats).
//!
//! Environment:
//! - `SOFTGL_LIB_DIR`: softgl's library folder (`libOSMesa.so.8`, `libOSMesa.so`, ...);
//!   default `target/softgl/lib`, made by `cargo xtask build`.
//! - `SOFTGL_CTEST=name[,name...]`: run only these scenes (file stems in `c_tests/`).
//! - `SOFTGL_BLESS=1`: regenerate `tests/reference/` from the Mesa-built binaries (never
//!   from softgl; refuses when Mesa's OSMesa is not installed). Needs no softgl.
//! - `SOFTGL_NO_MESA=1`: behave as if Mesa's OSMesa were not installed (compare with
//!   `tests/reference/` only), as on a machine without it.

mod support;

use image::RgbaImage;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;
use support::*;

/// A scene program that runs longer than this is killed.
const RUN_TIMEOUT: Duration = Duration::from_secs(120);

/// Where everything lives.
struct Paths {
    sources: PathBuf,
    reference: PathBuf,
    /// Scratch folder for binaries and images.
    work: PathBuf,
    failures: PathBuf,
    lib_dir: PathBuf,
}

impl Paths {
    fn new() -> Paths {
        let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        let target = target_dir();
        let lib_dir = support::lib_dir();
        Paths {
            sources: manifest.join("c_tests"),
            reference: manifest.join("tests/reference"),
            work: tmp.join("c_tests"),
            failures: target.join("c_test_failures"),
            lib_dir,
        }
    }
}

/// Failure-file tags of the three comparisons.
const LIVE_TAG: &str = "";
const REFERENCE_TAG: &str = "ref_";
const DROPIN_TAG: &str = "dropin_";

/// Which implementation a scene binary is built against.
#[derive(Clone, Copy)]
enum Build {
    /// softgl's `include/` and library folder.
    Softgl,
    /// The system headers and Mesa's libOSMesa.
    Mesa,
}

/// What one run of a scene produced.
struct Output {
    image: RgbaImage,
    stdout: String,
    /// The raw records the scene wrote to `CT_RAW` (none for most scenes).
    raw: Vec<RawRecord>,
}

/// One raw record of a scene (`ct_raw_write`): a name, a kind (1 u8, 2 u16, 4 f32,
/// 5 u16 of packed 5-6-5) and its values' bytes.
struct RawRecord {
    name: String,
    kind: u32,
    data: Vec<u8>,
}

/// How far one raw record is from the expected one.
struct RawFigure {
    differ: u64,
    total: u64,
    max: f64,
}

/// Splits a `CT_RAW` file into its records.
fn parse_raw(bytes: &[u8]) -> Result<Vec<RawRecord>, String> {
    let mut records = Vec::new();
    let mut rest = bytes;
    while !rest.is_empty() {
        let (head, tail) = rest
            .split_at_checked(40)
            .ok_or("raw file: truncated record header")?;
        let word = |i: usize| u32::from_ne_bytes(head[i..i + 4].try_into().expect("4 bytes"));
        let (kind, count) = (word(32), word(36) as usize);
        let size = match kind {
            1 => 1,
            2 | 5 => 2,
            4 => 4,
            _ => return Err(format!("raw file: unknown kind {kind}")),
        };
        let (data, tail) = tail
            .split_at_checked(count * size)
            .ok_or("raw file: truncated record")?;
        let name = String::from_utf8_lossy(&head[..32]);
        records.push(RawRecord {
            name: name.trim_end_matches('\0').to_owned(),
            kind,
            data: data.to_vec(),
        });
        rest = tail;
    }
    Ok(records)
}

impl RawRecord {
    /// The record's values as numbers to subtract: 5-6-5 as its three codes.
    fn values(&self) -> Vec<f64> {
        let words = |n: usize| self.data.chunks_exact(n);
        match self.kind {
            1 => self.data.iter().map(|&b| f64::from(b)).collect(),
            2 => words(2)
                .map(|w| f64::from(u16::from_ne_bytes([w[0], w[1]])))
                .collect(),
            5 => words(2)
                .flat_map(|w| {
                    let v = u16::from_ne_bytes([w[0], w[1]]);
                    [v >> 11, (v >> 5) & 63, v & 31].map(f64::from)
                })
                .collect(),
            _ => words(4)
                .map(|w| f64::from(f32::from_ne_bytes([w[0], w[1], w[2], w[3]])))
                .collect(),
        }
    }

    /// The values of `self` that are not bit-equal to `expected`'s, and the largest
    /// difference; None when the two do not hold the same kind and count.
    fn figure(&self, expected: &RawRecord) -> Option<RawFigure> {
        if self.kind != expected.kind || self.data.len() != expected.data.len() {
            return None;
        }
        let size = match self.kind {
            1 => 1,
            4 => 4,
            _ => 2,
        };
        let (a, e) = (self.values(), expected.values());
        let differ = self
            .data
            .chunks_exact(size)
            .zip(expected.data.chunks_exact(size))
            .filter(|(a, e)| a != e)
            .count() as u64;
        let max = a
            .iter()
            .zip(&e)
            .map(|(a, e)| if a == e { 0.0 } else { (a - e).abs() })
            .fold(0.0, f64::max);
        Some(RawFigure {
            differ,
            total: (self.data.len() / size) as u64,
            max,
        })
    }
}

/// The outcome of comparing one output with an expected one.
struct Comparison {
    off: u64,
    total: u64,
    same_size: bool,
    /// Each expected raw record against the actual one (None: missing or unlike).
    raw: Vec<(String, Option<RawFigure>)>,
    /// First differing stdout line, if any.
    stdout_diff: Option<String>,
}

impl Comparison {
    fn passed(&self) -> bool {
        self.same_size
            && self.stdout_diff.is_none()
            && self.off as f64 <= self.total as f64 * MAX_OFF_FRACTION
    }

    fn percent(&self) -> f64 {
        100.0 * self.off as f64 / self.total.max(1) as f64
    }
}

/// One scene's summary line and failure messages.
struct Report {
    line: String,
    failures: Vec<String>,
}

/// One test per scene (`cargo test --test c_tests lines` runs the scenes whose names
/// contain "lines"; libtest's usual options apply).
fn main() -> std::process::ExitCode {
    let paths = Paths::new();
    let scenes = select_scenes(&paths);
    fs::create_dir_all(&paths.work).expect("cannot create the scratch folder");
    let mesa = mesa_installed(&paths);
    let bless = env_is_one("SOFTGL_BLESS");

    if bless {
        assert!(
            mesa,
            "SOFTGL_BLESS=1 needs Mesa's OSMesa (system <GL/osmesa.h> and -lOSMesa): \
             references come from Mesa only, never from softgl"
        );
        fs::create_dir_all(&paths.reference).expect("cannot create tests/reference");
    } else {
        check_lib_dir(&paths.lib_dir);
        if !mesa {
            println!("Mesa's OSMesa is not installed: comparing with tests/reference only");
        }
    }

    let paths = std::sync::Arc::new(paths);
    let trials = scenes
        .into_iter()
        .map(|scene| {
            let paths = paths.clone();
            libtest_mimic::Trial::test(scene.clone(), move || {
                let report = if bless {
                    bless_scene(&paths, &scene)
                } else {
                    test_scene(&paths, &scene, mesa)
                };
                println!("{}", report.line);
                match report.failures.is_empty() {
                    true => Ok(()),
                    false => Err(report.failures.join("\n").into()),
                }
            })
        })
        .collect();
    libtest_mimic::run(&libtest_mimic::Arguments::from_args(), trials).exit_code()
}

fn env_is_one(name: &str) -> bool {
    std::env::var(name).is_ok_and(|v| v == "1")
}

/// The scene names (file stems of `c_tests/*.c`), filtered by `SOFTGL_CTEST`.
fn select_scenes(paths: &Paths) -> Vec<String> {
    let mut all: Vec<String> = fs::read_dir(&paths.sources)
        .expect("cannot read c_tests/")
        .filter_map(|entry| {
            let path = entry.ok()?.path();
            (path.extension()? == "c").then(|| path.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    all.sort();
    let Ok(filter) = std::env::var("SOFTGL_CTEST") else {
        return all;
    };
    let wanted: Vec<&str> = filter
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    for name in &wanted {
        assert!(
            all.iter().any(|s| s == name),
            "SOFTGL_CTEST: no scene {name:?}; scenes are: {}",
            all.join(", ")
        );
    }
    all.retain(|s| wanted.contains(&s.as_str()));
    all
}

/// Fails with a clear message when softgl's libraries have not been built.
fn check_lib_dir(lib_dir: &Path) {
    for lib in ["libOSMesa.so.8", "libOSMesa.so"] {
        assert!(
            lib_dir.join(lib).exists(),
            "softgl's {lib} is not in {}: run `cargo xtask build` first \
             (or point SOFTGL_LIB_DIR at softgl's library folder)",
            lib_dir.display()
        );
    }
}

/// True when a program using the system `<GL/osmesa.h>` links with `-lOSMesa`
/// (and `SOFTGL_NO_MESA=1` is not set).
fn mesa_installed(paths: &Paths) -> bool {
    if env_is_one("SOFTGL_NO_MESA") {
        return false;
    }
    let probe = paths.work.join("mesa_probe.c");
    let source = "#include <GL/osmesa.h>\n\
                  int main(void) { return OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, 0) != 0; }\n";
    if fs::write(&probe, source).is_err() {
        return false;
    }
    Command::new("cc")
        .arg(&probe)
        .args(["-lOSMesa", "-o"])
        .arg(paths.work.join("mesa_probe"))
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Regenerates `tests/reference/scene.{png,txt}` from the Mesa-built binary.
fn bless_scene(paths: &Paths, scene: &str) -> Report {
    let result =
        build(paths, scene, Build::Mesa).and_then(|exe| run(paths, scene, &exe, "bless", None));
    let out = match result {
        Ok(out) => out,
        Err(e) => {
            return Report {
                line: format!("scene {scene}: not blessed"),
                failures: vec![e],
            }
        }
    };
    let png = paths.reference.join(format!("{scene}.png"));
    let txt = paths.reference.join(format!("{scene}.txt"));
    let mut failures = Vec::new();
    if let Err(e) = out.image.save(&png) {
        failures.push(format!("cannot write {}: {e}", png.display()));
    }
    let written = if out.stdout.is_empty() {
        fs::remove_file(&txt).or_else(|e| {
            if e.kind() == std::io::ErrorKind::NotFound {
                Ok(())
            } else {
                Err(e)
            }
        })
    } else {
        fs::write(&txt, &out.stdout)
    };
    if let Err(e) = written {
        failures.push(format!("cannot update {}: {e}", txt.display()));
    }
    let raw = paths.reference.join(format!("{scene}.raw"));
    let written = match fs::read(paths.work.join(format!("{scene}_bless.raw"))) {
        Ok(bytes) => fs::write(&raw, bytes),
        Err(_) => fs::remove_file(&raw).or_else(|e| match e.kind() {
            std::io::ErrorKind::NotFound => Ok(()),
            _ => Err(e),
        }),
    };
    if let Err(e) = written {
        failures.push(format!("cannot update {}: {e}", raw.display()));
    }
    Report {
        line: format!(
            "scene {scene}: blessed from Mesa ({}x{}, {} stdout lines)",
            out.image.width(),
            out.image.height(),
            out.stdout.lines().count()
        ),
        failures,
    }
}

/// Builds and runs one scene on softgl and compares it with Mesa and the reference.
fn test_scene(paths: &Paths, scene: &str, mesa: bool) -> Report {
    remove_old_failures(paths, scene);
    let mut failures = Vec::new();
    // Each scene is held to its recorded figure, however far under MAX_OFF_FRACTION.
    let recorded = support::recorded_off(&paths.reference.join("pixels_off.tsv"), scene);
    let softgl = build(paths, scene, Build::Softgl)
        .and_then(|exe| run(paths, scene, &exe, "softgl", Some(&paths.lib_dir)))
        .map_err(|e| failures.push(format!("softgl: {e}")))
        .ok();

    // Mesa live, and the Mesa-built binary run on softgl (drop-in).
    let (mut live, mut dropin) = (None, None);
    if mesa {
        match build(paths, scene, Build::Mesa).and_then(|exe| {
            let mesa = run(paths, scene, &exe, "mesa", None)?;
            Ok((exe, mesa))
        }) {
            Ok((exe, mesa)) => {
                if let Some(softgl) = &softgl {
                    live = Some(compare_and_record(
                        (paths, scene, recorded),
                        LIVE_TAG,
                        "vs Mesa live",
                        softgl,
                        &mesa,
                        &mut failures,
                    ));
                }
                match run(paths, scene, &exe, "dropin", Some(&paths.lib_dir)) {
                    Ok(out) => {
                        dropin = Some(compare_and_record(
                            (paths, scene, recorded),
                            DROPIN_TAG,
                            "drop-in (Mesa-built binary on softgl) vs Mesa live",
                            &out,
                            &mesa,
                            &mut failures,
                        ))
                    }
                    Err(e) => failures.push(format!("drop-in (Mesa-built binary on softgl): {e}")),
                }
            }
            Err(e) => failures.push(format!("Mesa build/run: {e}")),
        }
    }

    let mut reference = None;
    match load_reference(paths, scene) {
        Ok(expected) => {
            if let Some(softgl) = &softgl {
                let tag = if mesa { REFERENCE_TAG } else { LIVE_TAG };
                reference = Some(compare_and_record(
                    (paths, scene, recorded),
                    tag,
                    "vs reference",
                    softgl,
                    &expected,
                    &mut failures,
                ));
            }
        }
        Err(e) => failures.push(e),
    }

    let mut line = format!("scene {scene}:");
    if softgl.is_none() {
        line.push_str(" softgl run failed,");
    }
    match &live {
        Some(c) => {
            let _ = write!(
                line,
                " {} of {} pixels off vs Mesa live ({:.3}%),",
                c.off,
                c.total,
                c.percent()
            );
        }
        None if !mesa => line.push_str(" Mesa not installed,"),
        None => {}
    }
    if let Some(c) = &reference {
        let _ = write!(line, " {} vs reference,", c.off);
    }
    if let Some(c) = &dropin {
        let _ = write!(line, " {} drop-in,", c.off);
    }
    let mut line = line.trim_end_matches(',').to_owned();
    if !failures.is_empty() {
        line.push_str("  FAILED");
    }
    let (raw_vs, what) = match &live {
        Some(c) => (Some(c), "vs Mesa live"),
        None => (reference.as_ref(), "vs reference"),
    };
    for (name, figure) in raw_vs.map_or(&[][..], |c| &c.raw[..]) {
        let _ = match figure {
            Some(f) => write!(
                line,
                "\n  raw {name}: {} of {} values not bit-equal {what} (max {:.3e})",
                f.differ, f.total, f.max
            ),
            None => write!(line, "\n  raw {name}: missing {what}"),
        };
    }
    Report { line, failures }
}

/// Compiles `c_tests/scene.c` for one implementation; returns the executable.
fn build(paths: &Paths, scene: &str, flavour: Build) -> Result<PathBuf, String> {
    let (suffix, softgl_lib) = match flavour {
        Build::Softgl => ("softgl", Some(paths.lib_dir.as_path())),
        Build::Mesa => ("mesa", None),
    };
    let exe = paths.work.join(format!("{scene}_{suffix}"));
    let source = paths.sources.join(format!("{scene}.c"));
    build_scene(&source, &exe, softgl_lib)?;
    Ok(exe)
}

/// Runs a scene binary; `lib_dir` becomes `LD_LIBRARY_PATH` (none: unset it).
fn run(
    paths: &Paths,
    scene: &str,
    exe: &Path,
    tag: &str,
    lib_dir: Option<&Path>,
) -> Result<Output, String> {
    let stem = paths.work.join(format!("{scene}_{tag}"));
    let files = run_scene(exe, &stem, lib_dir, RUN_TIMEOUT)
        .map_err(|e| format!("{} ({tag}) {e}", exe.display()))?;
    let image = read_image(&files.image)?;
    let raw = match fs::read(&files.raw) {
        Ok(bytes) => parse_raw(&bytes).map_err(|e| format!("{} ({tag}): {e}", exe.display()))?,
        Err(_) => Vec::new(),
    };
    Ok(Output {
        image,
        stdout: files.stdout,
        raw,
    })
}

/// The committed reference: `scene.png` and `scene.txt` (missing = empty stdout).
fn load_reference(paths: &Paths, scene: &str) -> Result<Output, String> {
    let png = paths.reference.join(format!("{scene}.png"));
    if !png.exists() {
        return Err(format!(
            "no reference {}: run `SOFTGL_BLESS=1 cargo test --test c_tests` where Mesa's OSMesa is installed",
            png.display()
        ));
    }
    let image = read_image(&png)?;
    let stdout =
        fs::read_to_string(paths.reference.join(format!("{scene}.txt"))).unwrap_or_default();
    let raw = match fs::read(paths.reference.join(format!("{scene}.raw"))) {
        Ok(bytes) => parse_raw(&bytes).map_err(|e| format!("tests/reference/{scene}.raw: {e}"))?,
        Err(_) => Vec::new(),
    };
    Ok(Output { image, stdout, raw })
}

/// Compares `actual` with `expected`; on failure records why and writes the
/// failure files `scene_{tag}{actual,expected,diff}.png` (and `.txt` for stdout).
fn compare_and_record(
    (paths, scene, recorded): (&Paths, &str, u64),
    tag: &str,
    what: &str,
    actual: &Output,
    expected: &Output,
    failures: &mut Vec<String>,
) -> Comparison {
    let c = compare(actual, expected);
    let table = paths.reference.join("pixels_off.tsv");
    let raw_why: Vec<String> = c
        .raw
        .iter()
        .filter_map(|(name, figure)| {
            let allowed = support::recorded_off(&table, &format!("{scene}:{name}"));
            match figure {
                None => Some(format!(
                    "raw {name}: missing, or not of the expected kind and size"
                )),
                Some(f) if f.differ > allowed => Some(format!(
                    "raw {name}: {} values not bit-equal, more than the {allowed} recorded \
                     in tests/reference/pixels_off.tsv",
                    f.differ
                )),
                Some(_) => None,
            }
        })
        .collect();
    if c.passed() && c.off <= recorded && raw_why.is_empty() {
        return c;
    }
    let mut why = raw_why;
    if !c.same_size {
        why.push(format!(
            "image is {}x{}, expected {}x{}",
            actual.image.width(),
            actual.image.height(),
            expected.image.width(),
            expected.image.height()
        ));
    }
    if c.off as f64 > c.total as f64 * MAX_OFF_FRACTION {
        why.push(format!(
            "{} of {} pixels off ({:.3}%)",
            c.off,
            c.total,
            c.percent()
        ));
    } else if c.off > recorded {
        why.push(format!(
            "{} pixels off, more than the {recorded} recorded in \
             tests/reference/pixels_off.tsv: a regression",
            c.off
        ));
    }
    if let Some(diff) = &c.stdout_diff {
        why.push(format!("stdout differs: {diff}"));
    }
    let written = write_failure_files(paths, scene, tag, actual, expected, c.stdout_diff.is_some());
    let files = match written {
        Ok(prefix) => format!("see {prefix}{{actual,expected,diff}}.png"),
        Err(e) => format!("could not write failure images: {e}"),
    };
    failures.push(format!("{what}: {}; {files}", why.join("; ")));
    c
}

fn compare(actual: &Output, expected: &Output) -> Comparison {
    let (a, e) = (&actual.image, &expected.image);
    let (off, total) = count_off(a, e);
    Comparison {
        off,
        total,
        same_size: a.dimensions() == e.dimensions(),
        stdout_diff: stdout_diff(&actual.stdout, &expected.stdout),
        raw: expected
            .raw
            .iter()
            .map(|e| {
                let a = actual.raw.iter().find(|a| a.name == e.name);
                (e.name.clone(), a.and_then(|a| a.figure(e)))
            })
            .collect(),
    }
}

/// Describes the first differing line, or `None` when the texts are equal.
fn stdout_diff(actual: &str, expected: &str) -> Option<String> {
    if actual == expected {
        return None;
    }
    let (mut a, mut e) = (actual.lines(), expected.lines());
    let mut number = 0;
    loop {
        number += 1;
        match (a.next(), e.next()) {
            (Some(la), Some(le)) if la == le => {}
            (la, le) => {
                let show = |l: Option<&str>| {
                    l.map_or_else(|| "end of output".to_owned(), |l| format!("{l:?}"))
                };
                return Some(format!(
                    "line {number}: got {}, expected {}",
                    show(la),
                    show(le)
                ));
            }
        }
    }
}

/// Writes actual/expected/diff PNGs (and stdout texts); returns the path prefix.
fn write_failure_files(
    paths: &Paths,
    scene: &str,
    tag: &str,
    actual: &Output,
    expected: &Output,
    with_stdout: bool,
) -> Result<String, String> {
    fs::create_dir_all(&paths.failures).map_err(|e| e.to_string())?;
    let prefix = paths.failures.join(format!("{scene}_{tag}"));
    let prefix = prefix.to_string_lossy().into_owned();
    let save = |image: &RgbaImage, name: &str| {
        image
            .save(format!("{prefix}{name}.png"))
            .map_err(|e| e.to_string())
    };
    save(&actual.image, "actual")?;
    save(&expected.image, "expected")?;
    save(&diff_image(&actual.image, &expected.image), "diff")?;
    if with_stdout {
        fs::write(format!("{prefix}actual.txt"), &actual.stdout).map_err(|e| e.to_string())?;
        fs::write(format!("{prefix}expected.txt"), &expected.stdout).map_err(|e| e.to_string())?;
    }
    Ok(prefix)
}

/// Deletes failure files left by an earlier run of this scene.
fn remove_old_failures(paths: &Paths, scene: &str) {
    let Ok(entries) = fs::read_dir(&paths.failures) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        let Some(rest) = name.strip_prefix(scene).and_then(|r| r.strip_prefix('_')) else {
            continue;
        };
        let is_ours = [LIVE_TAG, REFERENCE_TAG, DROPIN_TAG].iter().any(|tag| {
            [
                "actual.png",
                "expected.png",
                "diff.png",
                "actual.txt",
                "expected.txt",
            ]
            .iter()
            .any(|file| rest == format!("{tag}{file}"))
        });
        if is_ours {
            let _ = fs::remove_file(entry.path());
        }
    }
}
