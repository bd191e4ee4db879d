//! `cargo xtask piglit [--update-baseline] [--lib DIR] [--timeout S] [--set NAME] [test...]`:
//! runs Mesa's piglit tests of GL 1.0–1.5 and of the era's extensions on softgl's
//! `libGL.so.1` under a private Xvfb, prints softgl's results beside Mesa 22.3 llvmpipe's
//! per group, and compares with softgl's own recorded results, `piglit/softgl-baseline.tsv`.
//!
//! - The tests are `piglit/tests.tsv`: each by its name in piglit's own profile
//!   (`spec@!opengl 1.1@read-front samples=2`; the group is the name up to its last `@`),
//!   with Mesa's results (`mesa_llvmpipe`; `mesa_as_gl1.5`, Mesa advertising only GL 1.5,
//!   where measured) and the named sets it belongs to (`gl1`: the 84 tests of GL 1.x
//!   behaviour this command ran first). How each runs is read at run time from the
//!   installed profile, `tests/opengl.xml.gz` in the piglit folder ([`profile`]), so the
//!   arguments are those of the installed piglit: `bin/<command> <args> -auto` in the
//!   piglit folder, with `PIGLIT_SOURCE_DIR` there, the test's own environment, `DISPLAY`,
//!   `PIGLIT_PLATFORM=glx`, `SOFTGL_DEBUG=1` and `LD_LIBRARY_PATH` at the library folder.
//!   No `-fbo`: every test draws to its window as Mesa's did.
//! - Every test in the list runs except the [`LEFT_OUT`] ones, unless a set (`--set NAME`)
//!   or tests are named: a test by its whole name or its last part (`read-front`), or a
//!   group by its name with or without `spec@` (`'!opengl 1.1'`).
//! - Tests the profile marks `run_concurrent` run [`JOBS`] at a time, the others alone
//!   after them, each in its own process group, killed after [`TIMEOUT`] (`--timeout S`)
//!   or once its stdout or stderr passes [`OUTPUT_LIMIT`]. A test that timed out where the
//!   baseline says pass (any, with `--update-baseline`) runs once more, alone, and that
//!   result counts: a timeout under load is not yet a regression.
//! - The result is the last line starting `PIGLIT: {"result": "..."}` on stdout, as piglit's
//!   runner reads it (subtest lines have no `"result"`; the exit code is 0 for a skip too).
//!   No such line: a crash, or a fail if the exit status is 0. A killed test is a timeout.
//! - A test that no longer passes (the baseline says `pass`) is a regression: the command
//!   fails. `--update-baseline` rewrites the baseline from this run instead (rows of tests
//!   not run are kept).
//! - For every test that does not pass it reports why, from the test's output: the GL
//!   entry point it could not resolve, the GL version or extension it requires, a wrong
//!   probe, a crash; and the GL errors softgl raised. Then, statically (`nm -D` of each test
//!   binary against the library's exports), every GL function such a test references that
//!   softgl does not export, ranked by the number of tests it holds back. Logs go to
//!   `target/softgl/piglit/`, with every test's row (result, seconds, peak resident memory)
//!   in `results.tsv` there.
//! - `--lib DIR` uses libraries already built in DIR instead of running `cargo xtask build`.
//!   `PIGLIT_DIR` overrides the piglit folder.

mod profile;

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fs::File;
use std::io::{BufRead, Read, Seek, SeekFrom};
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdout, Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use profile::ProfileTest;

/// Where Debian's `piglit` package puts its tests (`bin/`, `tests/opengl.xml.gz`).
const PIGLIT_DIR: &str = "/usr/lib/x86_64-linux-gnu/piglit";
/// The profile, in the piglit folder.
const PROFILE: &str = "tests/opengl.xml.gz";
/// The tests, with Mesa 22.3's results and the sets they belong to.
const TESTS: &str = "piglit/tests.tsv";
/// softgl's recorded results.
const BASELINE: &str = "piglit/softgl-baseline.tsv";
/// Left out unless named by their whole or last name, and why.
const LEFT_OUT: &[(&str, &str)] = &[(
    "spec@!opengl 1.0@gl-1.0-blend-func",
    "over 300 s on llvmpipe",
)];
/// A test running longer is killed and counts as a timeout (`--timeout` changes it). The
/// slowest test that finishes, streaming-texture-leak, takes 45 s alone and 55 s beside
/// another on a loaded 2-core machine.
const TIMEOUT: Duration = Duration::from_secs(120);
/// A test whose stdout or stderr grows past this is killed and counts as a timeout: one
/// that loops on a GL error fills the disk with `SOFTGL_DEBUG` lines (over 1 GiB a minute).
const OUTPUT_LIMIT: u64 = 64 << 20;
/// How much of a log's head and of its tail are read.
const LOG_READ: u64 = 1 << 20;
/// Tests run at once (CI has two cores).
const JOBS: usize = 2;
/// How softgl's `SOFTGL_DEBUG=1` error lines start.
const DEBUG_PREFIX: &str = "softgl: ";
const USAGE: &str = "usage: cargo xtask piglit [--update-baseline] [--lib DIR] [--timeout S] \
                     [--set NAME] [test...]";

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum Outcome {
    Pass,
    Fail,
    Skip,
    Warn,
    Crash,
    Timeout,
}

const OUTCOMES: [Outcome; 6] = [
    Outcome::Pass,
    Outcome::Fail,
    Outcome::Skip,
    Outcome::Warn,
    Outcome::Crash,
    Outcome::Timeout,
];

impl Outcome {
    fn name(self) -> &'static str {
        match self {
            Outcome::Pass => "pass",
            Outcome::Fail => "fail",
            Outcome::Skip => "skip",
            Outcome::Warn => "warn",
            Outcome::Crash => "crash",
            Outcome::Timeout => "timeout",
        }
    }

    fn parse(name: &str) -> Option<Outcome> {
        OUTCOMES.into_iter().find(|o| o.name() == name)
    }
}

/// Why a test did not pass, read from its output.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum Kind {
    /// `GetProcAddress failed for "glX"` (the version or an extension offers it, but
    /// softgl has no such function), or the dynamic linker's `undefined symbol: glX`.
    MissingFunction,
    /// `Function "glX" not supported on this implementation`: neither `GL_VERSION` nor
    /// `GL_EXTENSIONS` offers the function (whether softgl exports it or not).
    NotOffered,
    /// The test needs a newer GL (`GL_VERSION` is parsed by piglit).
    NeedsVersion,
    /// The test needs an extension (or GLSL).
    NeedsExtension,
    /// No GLX config has what the test asks for (multisampling, an accumulation buffer):
    /// waffle's `glXChooseFBConfig returned no matching configs`.
    NoConfig,
    /// A probe saw other pixels (or another value) than expected.
    WrongResult,
    Crash,
    Timeout,
    /// Killed for writing more than [`OUTPUT_LIMIT`] (the outcome is a timeout).
    TooMuchOutput,
    /// Anything else: the detail is the test's first line of output.
    Other,
}

impl Kind {
    fn title(self) -> &'static str {
        match self {
            Kind::MissingFunction => "missing GL entry point (the first one the test hit)",
            Kind::NotOffered => "function not offered by GL_VERSION / GL_EXTENSIONS",
            Kind::NeedsVersion => "needs a newer GL_VERSION",
            Kind::NeedsExtension => "needs an extension",
            Kind::NoConfig => "no GLX config with what the test asks for",
            Kind::WrongResult => "wrong result",
            Kind::Crash => "crash",
            Kind::Timeout => "timeout",
            Kind::TooMuchOutput => "killed for its output's size (counts as a timeout)",
            Kind::Other => "other",
        }
    }

    /// Whether tests of this kind are grouped by their detail (a function name, a
    /// version) rather than listed one per line with their own detail.
    fn grouped(self) -> bool {
        matches!(
            self,
            Kind::MissingFunction
                | Kind::NotOffered
                | Kind::NeedsVersion
                | Kind::NeedsExtension
                | Kind::NoConfig
        )
    }

    /// The short form written to the baseline's `why` column.
    fn short(self, detail: &str) -> String {
        let first: String = detail
            .split("; ")
            .next()
            .unwrap_or("")
            .chars()
            .take(70)
            .collect();
        match self {
            Kind::MissingFunction => format!("missing {detail}"),
            Kind::NotOffered => format!("{detail} not offered"),
            Kind::NeedsVersion => format!("needs GL {detail}"),
            Kind::NeedsExtension => format!("needs {detail}"),
            Kind::NoConfig => detail.to_string(),
            Kind::WrongResult => format!("wrong result: {first}"),
            Kind::Crash => format!("crash: {first}"),
            Kind::Timeout => "timeout".to_string(),
            Kind::TooMuchOutput => format!("output over {} MiB", OUTPUT_LIMIT >> 20),
            Kind::Other => first,
        }
    }
}

struct Cause {
    kind: Kind,
    detail: String,
}

/// How every test runs.
struct Setup {
    /// The piglit folder: the tests' working directory and `PIGLIT_SOURCE_DIR`.
    dir: PathBuf,
    lib: PathBuf,
    display: u32,
    logs: PathBuf,
    timeout: Duration,
}

/// One line of `tests.tsv`.
struct Listed {
    /// The profile's name for the test.
    name: String,
    mesa: String,
    /// Empty where not measured.
    mesa_gl15: String,
    sets: Vec<String>,
}

impl Listed {
    fn group(&self) -> &str {
        group(&self.name)
    }
}

/// A test chosen to run: its line and how the profile runs it.
struct Test<'a> {
    listed: &'a Listed,
    profile: ProfileTest,
    /// The stem of its log files.
    log: String,
}

impl Test<'_> {
    fn name(&self) -> &str {
        &self.listed.name
    }

    /// The test binary.
    fn binary(&self, dir: &Path) -> PathBuf {
        dir.join("bin").join(&self.profile.command[0])
    }
}

struct Run {
    outcome: Outcome,
    /// None for a pass.
    cause: Option<Cause>,
    seconds: f64,
    /// The test process's peak resident memory.
    peak_mib: f64,
    /// Why it ran a second time (that run's result is this one), if it did.
    retried: Option<&'static str>,
    /// The distinct GL errors softgl reported (`SOFTGL_DEBUG=1` lines on stderr).
    gl_errors: Vec<String>,
}

fn left_out(name: &str) -> bool {
    LEFT_OUT.iter().any(|(t, _)| *t == name)
}

/// The group of a profile name: all before the last `@` (`spec@!opengl 1.1`).
fn group(name: &str) -> &str {
    name.rsplit_once('@').map_or("", |(group, _)| group)
}

/// A file name for a test's logs: the profile name with every character other than
/// letters, digits and `-_.=` made `_`.
fn log_stem(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.=".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

pub fn run(
    root: &Path,
    args: &[String],
    build: fn(&Path) -> Result<PathBuf, String>,
) -> Result<(), String> {
    let mut update = false;
    let mut lib = None;
    let mut timeout = TIMEOUT;
    let mut set = None;
    let mut named = Vec::new();
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--update-baseline" => update = true,
            "--lib" => {
                let dir = args.next().ok_or("--lib needs a folder")?;
                lib = Some(PathBuf::from(dir));
            }
            "--timeout" => {
                let seconds = args.next().and_then(|s| s.parse().ok());
                timeout = Duration::from_secs(seconds.ok_or("--timeout needs seconds")?);
            }
            "--set" => set = Some(args.next().ok_or("--set needs a name")?.clone()),
            option if option.starts_with('-') => {
                return Err(format!("piglit: unknown option {option}; {USAGE}"))
            }
            test => named.push(test.to_string()),
        }
    }

    let listed = read_list(&root.join(TESTS))?;
    let chosen = select(&listed, set.as_deref(), &named)?;
    if named.is_empty() {
        for (test, why) in LEFT_OUT {
            eprintln!("xtask: piglit: left out unless named: {test} ({why})");
        }
    }
    let baseline_path = root.join(BASELINE);
    let baseline = match std::fs::read_to_string(&baseline_path) {
        Ok(text) => parse_baseline(&text),
        Err(_) if update => BTreeMap::new(),
        Err(e) => {
            return Err(format!(
                "{}: {e} (record one with `cargo xtask piglit --update-baseline`)",
                baseline_path.display()
            ))
        }
    };

    // Fail before building when the tools are missing.
    let dir =
        std::env::var_os("PIGLIT_DIR").map_or_else(|| PathBuf::from(PIGLIT_DIR), PathBuf::from);
    let profile_path = dir.join(PROFILE);
    if !profile_path.is_file() {
        return Err(format!(
            "piglit is not installed: no {} (Debian/Ubuntu: apt-get install piglit)",
            profile_path.display()
        ));
    }
    let mut profile = profile::read(&profile_path)?;
    let mut tests = Vec::new();
    for listed in chosen {
        let profile = profile.remove(&listed.name).ok_or_else(|| {
            format!(
                "piglit: {} is not in {} (another piglit version?)",
                listed.name,
                profile_path.display()
            )
        })?;
        let log = log_stem(&listed.name);
        tests.push(Test {
            listed,
            profile,
            log,
        });
    }
    if !in_path("Xvfb") {
        return Err("Xvfb is not installed (Debian/Ubuntu: apt-get install xvfb)".to_string());
    }
    let lib = match lib {
        Some(dir) => dir,
        None => build(root)?,
    };
    if !lib.join("libGL.so.1").is_file() {
        return Err(format!("no libGL.so.1 in {}", lib.display()));
    }
    // Absolute: the tests run in the piglit folder.
    let lib = std::fs::canonicalize(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    let logs = crate::target_dir(root).join("softgl/piglit");
    std::fs::create_dir_all(&logs).map_err(|e| format!("{}: {e}", logs.display()))?;

    let started = Instant::now();
    let runs = {
        // Stopped (by its PID) when this block ends, also on an error.
        let xvfb = Xvfb::start(&logs.join("Xvfb.log"))?;
        let alone = tests.iter().filter(|t| !t.profile.concurrent).count();
        eprintln!(
            "xtask: piglit: {} tests on :{} ({} {JOBS} at a time, then {alone} alone), logs in {}",
            tests.len(),
            xvfb.display,
            tests.len() - alone,
            logs.display()
        );
        let setup = Setup {
            dir: dir.clone(),
            lib: lib.clone(),
            display: xvfb.display,
            logs: logs.clone(),
            timeout,
        };
        check_renderer(&setup)?;
        // A timeout is run again alone where it would be a regression, and for a new
        // baseline.
        let retry = |test: &Test| update || baseline.get(test.name()).is_some_and(|r| r == "pass");
        run_all(&tests, &setup, retry)
    };
    let elapsed = started.elapsed().as_secs_f64();

    print_table(&tests, &runs, &baseline, &logs);
    print_groups(&tests, &runs);
    print_totals(&tests, &runs);
    print_causes(&tests, &runs);
    print_gl_errors(&tests, &runs);
    print_missing(&tests, &runs, &dir, &lib, &logs);
    println!(
        "\n{} tests in {elapsed:.1} s ({:.1} min, {JOBS} at a time)",
        tests.len(),
        elapsed / 60.0
    );

    // Against the baseline.
    let mut regressions = Vec::new();
    let mut fixed = Vec::new();
    let mut changed = Vec::new();
    for (test, run) in tests.iter().zip(&runs) {
        let (name, now) = (test.name(), run.outcome.name());
        match baseline.get(name).map(String::as_str) {
            Some("pass") if now != "pass" => regressions.push(format!("{name} ({now})")),
            Some(old) if old != now && now == "pass" => fixed.push(name.to_string()),
            Some(old) if old != now => changed.push(format!("{name} ({old} -> {now})")),
            None if now == "pass" => fixed.push(name.to_string()),
            None => changed.push(format!("{name} (new: {now})")),
            _ => {}
        }
    }
    if !changed.is_empty() {
        println!("changed, still not passing: {}", changed.join(", "));
    }
    if !fixed.is_empty() {
        println!("newly passing: {}", fixed.join(", "));
    }
    if update {
        write_baseline(&baseline_path, &listed, &tests, &runs)?;
        if !regressions.is_empty() {
            println!("no longer passing (recorded): {}", regressions.join(", "));
        }
        println!("wrote {}", baseline_path.display());
        return Ok(());
    }
    if !fixed.is_empty() {
        println!("record them: cargo xtask piglit --update-baseline");
    }
    if regressions.is_empty() {
        println!("no regressions against {BASELINE}");
        Ok(())
    } else {
        Err(format!(
            "piglit: {} regression(s) against {BASELINE}: {}",
            regressions.len(),
            regressions.join(", ")
        ))
    }
}

/// `test<TAB>mesa_llvmpipe<TAB>mesa_as_gl1.5<TAB>sets` lines after the header; sets are
/// separated by commas.
fn read_list(path: &Path) -> Result<Vec<Listed>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse_list(&text).map_err(|e| format!("{}: {e}", path.display()))
}

fn parse_list(text: &str) -> Result<Vec<Listed>, String> {
    let mut tests = Vec::new();
    for line in text.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let fields: Vec<&str> = line.split('\t').collect();
        let [name, mesa, mesa_gl15, sets] = fields[..] else {
            return Err(format!("not 4 fields: {line:?}"));
        };
        for result in [mesa, mesa_gl15] {
            if !result.is_empty() && Outcome::parse(result).is_none() {
                return Err(format!("not a result: {result:?} in {line:?}"));
            }
        }
        tests.push(Listed {
            name: name.to_string(),
            mesa: mesa.to_string(),
            mesa_gl15: mesa_gl15.to_string(),
            sets: sets
                .split(',')
                .filter(|s| !s.is_empty())
                .map(str::to_string)
                .collect(),
        });
    }
    Ok(tests)
}

/// The tests to run, in the list's order: those named (a test by its whole name or its
/// last part, a group by its name with or without `spec@`), else the set's, else all;
/// [`LEFT_OUT`] tests only when named as tests.
fn select<'a>(
    listed: &'a [Listed],
    set: Option<&str>,
    named: &[String],
) -> Result<Vec<&'a Listed>, String> {
    let as_test = |t: &Listed, n: &str| t.name == n || t.name.rsplit('@').next() == Some(n);
    let as_group =
        |t: &Listed, n: &str| t.group() == n || t.group().strip_prefix("spec@") == Some(n);
    for n in named {
        if !listed.iter().any(|t| as_test(t, n) || as_group(t, n)) {
            return Err(format!("piglit: no test or group {n:?} in {TESTS}"));
        }
    }
    if let Some(set) = set {
        if !listed.iter().any(|t| t.sets.iter().any(|s| s == set)) {
            return Err(format!("piglit: no set {set:?} in {TESTS}"));
        }
    }
    let chosen: Vec<&Listed> = listed
        .iter()
        .filter(|t| {
            if !named.is_empty() {
                let out = left_out(&t.name);
                named
                    .iter()
                    .any(|n| as_test(t, n) || (!out && as_group(t, n)))
            } else {
                !left_out(&t.name) && set.is_none_or(|set| t.sets.iter().any(|s| s == set))
            }
        })
        .collect();
    if chosen.is_empty() {
        return Err(format!("piglit: no tests chosen from {TESTS}"));
    }
    Ok(chosen)
}

/// test -> result, from `test<TAB>softgl<TAB>why` lines after the header.
fn parse_baseline(text: &str) -> BTreeMap<String, String> {
    text.lines()
        .skip(1)
        .filter_map(|line| {
            let mut fields = line.split('\t');
            Some((fields.next()?.to_string(), fields.next()?.to_string()))
        })
        .collect()
}

/// Rows in the list's order: this run's result for the tests it ran, the old row for the
/// others.
fn write_baseline(
    path: &Path,
    listed: &[Listed],
    tests: &[Test],
    runs: &[Run],
) -> Result<(), String> {
    let old_text = std::fs::read_to_string(path).unwrap_or_default();
    let old_rows: HashMap<&str, &str> = old_text
        .lines()
        .skip(1)
        .filter_map(|line| Some((line.split('\t').next()?, line)))
        .collect();
    let mut text = String::from("test\tsoftgl\twhy\n");
    for test in listed {
        match tests.iter().position(|t| t.listed.name == test.name) {
            Some(i) => {
                let why = runs[i].cause.as_ref().map(|c| c.kind.short(&c.detail));
                let (name, result) = (&test.name, runs[i].outcome.name());
                text.push_str(&format!("{name}\t{result}\t{}\n", why.unwrap_or_default()));
            }
            None => {
                if let Some(line) = old_rows.get(test.name.as_str()) {
                    text.push_str(line);
                    text.push('\n');
                }
            }
        }
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

fn in_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|path| std::env::split_paths(&path).any(|dir| dir.join(program).is_file()))
}

/// Display numbers this command tries, in order: below the 140.. that `tests/glx.rs`
/// starts its own Xvfb at.
const DISPLAYS: std::ops::Range<u32> = 90..140;

/// A private X server; stopped by its PID when dropped.
struct Xvfb {
    child: Child,
    display: u32,
    /// Kept open: the server wrote its display number there and may write again.
    _ready: std::io::BufReader<ChildStdout>,
}

impl Xvfb {
    /// Starts `Xvfb :N` on the first display number with no lock file and no socket. Safe
    /// beside other servers starting at once: a server that finds its number taken (it
    /// cannot bind the socket) exits, and the next number is tried; a server that got its
    /// number says so itself, writing it to its stdout when it accepts connections
    /// (`-displayfd 1`), so another server's socket is never mistaken for this one's.
    /// `-noreset`: by default the server resets when its last client leaves, and a test
    /// connecting during the reset gets "XOpenDisplay failed" (seen in about one run in
    /// two with two tests at a time).
    fn start(log: &Path) -> Result<Xvfb, String> {
        for display in DISPLAYS {
            let socket = PathBuf::from(format!("/tmp/.X11-unix/X{display}"));
            if Path::new(&format!("/tmp/.X{display}-lock")).exists() || socket.exists() {
                continue;
            }
            let log_file = File::create(log).map_err(|e| format!("{}: {e}", log.display()))?;
            let mut child = Command::new("Xvfb")
                .arg(format!(":{display}"))
                .args(["-screen", "0", "1024x768x24", "-nolisten", "tcp"])
                .args(["-noreset", "-displayfd", "1"])
                .stdin(Stdio::null())
                .stdout(Stdio::piped())
                .stderr(log_file)
                .spawn()
                .map_err(|e| format!("cannot start Xvfb: {e}"))?;
            let stdout = child.stdout.take().expect("piped");
            let (tx, rx) = std::sync::mpsc::channel();
            std::thread::spawn(move || {
                let mut reader = std::io::BufReader::new(stdout);
                let mut line = String::new();
                let read = reader.read_line(&mut line);
                let _ = tx.send((read.map(|_| line), reader));
            });
            let xvfb = |child, reader| Xvfb {
                child,
                display,
                _ready: reader,
            };
            match rx.recv_timeout(Duration::from_secs(15)) {
                Ok((Ok(line), reader)) if line.trim() == display.to_string() => {
                    return Ok(xvfb(child, reader))
                }
                // Nothing written: it exited, having lost this number to another server.
                Ok((Ok(line), _)) if line.is_empty() => {
                    let _ = child.wait();
                }
                Ok((read, reader)) => {
                    drop(xvfb(child, reader));
                    return Err(format!(
                        "Xvfb :{display} said {read:?}, not its display number (see {})",
                        log.display()
                    ));
                }
                Err(_) => {
                    let _ = child.kill();
                    let _ = child.wait();
                    return Err(format!(
                        "Xvfb :{display} did not start in 15 s (see {})",
                        log.display()
                    ));
                }
            }
        }
        Err(format!(
            "no free X display number in :{}..:{}",
            DISPLAYS.start,
            DISPLAYS.end - 1
        ))
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            // SIGTERM lets it remove its socket.
            unsafe { libc::kill(self.child.id() as libc::pid_t, libc::SIGTERM) };
            let deadline = Instant::now() + Duration::from_secs(5);
            while let Ok(None) = self.child.try_wait() {
                if Instant::now() > deadline {
                    let _ = self.child.kill();
                    break;
                }
                std::thread::sleep(Duration::from_millis(20));
            }
        }
        let _ = self.child.wait();
    }
}

/// Runs piglit's `glinfo` once: a wrong `LD_LIBRARY_PATH` would quietly test the system's
/// libGL instead.
fn check_renderer(setup: &Setup) -> Result<(), String> {
    const GLINFO: &str = "glinfo";
    if !setup.dir.join("bin").join(GLINFO).is_file() {
        return Ok(());
    }
    let glinfo = ProfileTest {
        command: vec![GLINFO.to_string()],
        concurrent: false,
        env: Vec::new(),
    };
    run_test(GLINFO, &glinfo, setup);
    let output = output(&setup.logs, GLINFO);
    let renderer = output.lines().find(|l| l.starts_with("GL_RENDERER"));
    match renderer {
        Some(line) if line.contains("softgl") => Ok(()),
        _ => Err(format!(
            "piglit's glinfo did not run on softgl ({}); see {}",
            renderer.unwrap_or("no GL_RENDERER line"),
            setup.logs.join("glinfo.stdout").display()
        )),
    }
}

/// Runs every test: the concurrent ones [`JOBS`] at a time, then the others one at a time,
/// then once more, alone, each that timed out and is to be retried.
fn run_all(tests: &[Test], setup: &Setup, retry: impl Fn(&Test) -> bool) -> Vec<Run> {
    let runs: Mutex<Vec<Option<Run>>> = Mutex::new((0..tests.len()).map(|_| None).collect());
    let done = AtomicUsize::new(0);
    let (concurrent, alone): (Vec<usize>, Vec<usize>) =
        (0..tests.len()).partition(|&i| tests[i].profile.concurrent);
    let pool = |chosen: &[usize], jobs: usize, again: Option<&'static str>| {
        let next = AtomicUsize::new(0);
        std::thread::scope(|scope| {
            for _ in 0..jobs.min(chosen.len()) {
                scope.spawn(|| {
                    while let Some(&i) = chosen.get(next.fetch_add(1, Ordering::SeqCst)) {
                        let mut run = run_once_more_if_no_display(&tests[i], setup);
                        run.retried = again.or(run.retried);
                        let k = done.fetch_add(1, Ordering::SeqCst) + 1;
                        eprintln!(
                            "[{k:3}/{}] {:<60} {:<7} {:6.2} s{}",
                            tests.len(),
                            tests[i].name(),
                            run.outcome.name(),
                            run.seconds,
                            again.map_or("", |_| " (again, alone)")
                        );
                        runs.lock().unwrap()[i] = Some(run);
                    }
                });
            }
        });
    };
    pool(&concurrent, JOBS, None);
    pool(&alone, 1, None);
    let timed_out: Vec<usize> = runs
        .lock()
        .unwrap()
        .iter()
        .enumerate()
        .filter(|&(i, r)| {
            r.as_ref().is_some_and(|r| r.outcome == Outcome::Timeout) && retry(&tests[i])
        })
        .map(|(i, _)| i)
        .collect();
    if !timed_out.is_empty() {
        eprintln!(
            "xtask: piglit: {} timed out; running them again, alone",
            timed_out.len()
        );
        done.fetch_sub(timed_out.len(), Ordering::SeqCst);
        pool(&timed_out, 1, Some("timed out: ran again alone"));
    }
    runs.into_inner()
        .unwrap()
        .into_iter()
        .map(|r| r.expect("every test ran"))
        .collect()
}

/// Runs a test, and once more if it could not connect to the X server.
fn run_once_more_if_no_display(test: &Test, setup: &Setup) -> Run {
    let run = run_test(&test.log, &test.profile, setup);
    if run.outcome == Outcome::Pass
        || !output(&setup.logs, &test.log).contains("XOpenDisplay failed")
    {
        return run;
    }
    Run {
        retried: Some("XOpenDisplay failed"),
        ..run_test(&test.log, &test.profile, setup)
    }
}

fn log_paths(logs: &Path, log: &str) -> (PathBuf, PathBuf) {
    (
        logs.join(format!("{log}.stdout")),
        logs.join(format!("{log}.stderr")),
    )
}

/// A test's stdout and stderr, one after the other.
fn output(logs: &Path, log: &str) -> String {
    let (out, err) = log_paths(logs, log);
    read_lossy(&out) + &read_lossy(&err)
}

/// A log file as text (empty if unreadable); of a log over twice [`LOG_READ`], only its
/// first and last [`LOG_READ`] bytes (the result line is at the end). Reading less keeps
/// this process small, which the tests' memory figures depend on (see [`reap`]).
fn read_lossy(path: &Path) -> String {
    let Ok(mut file) = File::open(path) else {
        return String::new();
    };
    let len = file.metadata().map_or(0, |m| m.len());
    let mut read = |from: u64, n: u64| {
        let mut bytes = Vec::new();
        let _ = file.seek(SeekFrom::Start(from));
        let _ = (&mut file).take(n).read_to_end(&mut bytes);
        String::from_utf8_lossy(&bytes).into_owned()
    };
    if len <= 2 * LOG_READ {
        return read(0, len);
    }
    let head = read(0, LOG_READ);
    let tail = read(len - LOG_READ, LOG_READ);
    format!("{head}\n[{} bytes not read]\n{tail}", len - 2 * LOG_READ)
}

/// Runs `bin/<command> <args> -auto` in the piglit folder, its output in `<log>.stdout`
/// and `<log>.stderr`.
fn run_test(log: &str, test: &ProfileTest, setup: &Setup) -> Run {
    let Setup {
        dir,
        lib,
        display,
        logs,
        timeout,
    } = setup;
    let (out_path, err_path) = log_paths(logs, log);
    let started = Instant::now();
    let files = File::create(&out_path).and_then(|out| Ok((out, File::create(&err_path)?)));
    let spawned = files.and_then(|(out, err)| {
        Command::new(dir.join("bin").join(&test.command[0]))
            .args(&test.command[1..])
            .arg("-auto")
            .current_dir(dir)
            .env("PIGLIT_SOURCE_DIR", dir)
            .envs(test.env.iter().map(|(k, v)| (k, v)))
            .env("DISPLAY", format!(":{display}"))
            .env("PIGLIT_PLATFORM", "glx")
            .env("SOFTGL_DEBUG", "1")
            .env("LD_LIBRARY_PATH", lib)
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err)
            .process_group(0)
            .spawn()
    });
    let child = match spawned {
        Ok(child) => child,
        Err(e) => {
            return Run {
                outcome: Outcome::Crash,
                cause: Some(Cause {
                    kind: Kind::Crash,
                    detail: format!("cannot start bin/{}: {e}", test.command[0]),
                }),
                seconds: 0.0,
                peak_mib: 0.0,
                retried: None,
                gl_errors: Vec::new(),
            }
        }
    };
    let too_much = || {
        [&out_path, &err_path]
            .into_iter()
            .find(|p| std::fs::metadata(p).is_ok_and(|m| m.len() > OUTPUT_LIMIT))
    };
    let pid = child.id() as libc::pid_t;
    let mut peak_kib = 0;
    let status = loop {
        let (kind, detail) = match reap(pid, false) {
            Ok(Some((status, peak))) => {
                peak_kib = peak;
                break Ok(status);
            }
            Ok(None) if started.elapsed() >= *timeout => (
                Kind::Timeout,
                format!("killed after {} s", timeout.as_secs()),
            ),
            Ok(None) => match too_much() {
                Some(path) => (
                    Kind::TooMuchOutput,
                    format!(
                        "killed after {:.1} s: over {} MiB in {}",
                        started.elapsed().as_secs_f64(),
                        OUTPUT_LIMIT >> 20,
                        path.display()
                    ),
                ),
                None => {
                    std::thread::sleep(Duration::from_millis(10));
                    continue;
                }
            },
            Err(e) => (Kind::Timeout, format!("killed: cannot wait for it: {e}")),
        };
        // The whole process group: a test may have started helpers.
        // SAFETY: kill takes no pointers; -pid is the test's own process group.
        unsafe { libc::kill(-pid, libc::SIGKILL) };
        if let Ok(Some((_, peak))) = reap(pid, true) {
            peak_kib = peak;
        }
        break Err(Cause { kind, detail });
    };
    let seconds = started.elapsed().as_secs_f64();
    let (stdout, stderr) = (read_lossy(&out_path), read_lossy(&err_path));
    let mut gl_errors: Vec<String> = Vec::new();
    for line in stderr.lines().filter(|l| l.starts_with(DEBUG_PREFIX)) {
        if !gl_errors.iter().any(|e| e == line) {
            gl_errors.push(line.to_string());
        }
    }
    let (outcome, cause) = judge(status, &stdout, &stderr);
    Run {
        outcome,
        cause,
        seconds,
        peak_mib: peak_kib as f64 / 1024.0,
        retried: None,
        gl_errors,
    }
}

/// Reaps the child `pid` if it has exited (waits for it with `block`): its exit status
/// and its peak resident memory in KiB (`ru_maxrss`), which std's `Child::wait` does
/// not give. Linux counts a forked child's peak from its parent's at the fork, so a
/// figure below this process's own peak (about 16 MiB) reads as that.
fn reap(pid: libc::pid_t, block: bool) -> std::io::Result<Option<(ExitStatus, u64)>> {
    let mut raw = 0;
    // SAFETY: rusage is a plain C struct of integers, for which all zeros is valid.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let flags = if block { 0 } else { libc::WNOHANG };
    // SAFETY: raw and usage are valid for writes for the call's duration.
    let got = unsafe { libc::wait4(pid, &mut raw, flags, &mut usage) };
    match got {
        0 => Ok(None),
        _ if got == pid => {
            let peak = u64::try_from(usage.ru_maxrss).unwrap_or(0);
            Ok(Some((ExitStatus::from_raw(raw), peak)))
        }
        _ => Err(std::io::Error::last_os_error()),
    }
}

/// The result line's value: `PIGLIT: {"result": "pass" }`. Subtest lines have no
/// `"result"` key.
fn result_line(stdout: &str) -> Option<Outcome> {
    stdout.lines().rev().find_map(|line| {
        let rest = line.strip_prefix("PIGLIT:")?;
        let after = &rest[rest.find("\"result\"")? + "\"result\"".len()..];
        let start = after.find('"')? + 1;
        let end = start + after[start..].find('"')?;
        Outcome::parse(&after[start..end])
    })
}

/// The outcome and, unless it passed, why. `status` is the exit status, or why the test
/// was killed (a timeout).
fn judge(
    status: Result<ExitStatus, Cause>,
    stdout: &str,
    stderr: &str,
) -> (Outcome, Option<Cause>) {
    let status = match status {
        Ok(status) => status,
        Err(killed) => return (Outcome::Timeout, Some(killed)),
    };
    // piglit's own runner also reads only lines that start with `PIGLIT:`.
    let outcome = match result_line(stdout) {
        Some(outcome) => outcome,
        None if status.success() => Outcome::Fail,
        None => Outcome::Crash,
    };
    if outcome == Outcome::Pass {
        return (outcome, None);
    }
    let stderr: String = stderr
        .lines()
        .filter(|l| !l.starts_with(DEBUG_PREFIX))
        .map(|l| format!("{l}\n"))
        .collect();
    let text = format!("{stdout}\n{stderr}");
    let cause = |kind, detail: &str| {
        Some(Cause {
            kind,
            detail: detail.to_string(),
        })
    };
    // Between the first two double quotes after `prefix`, or the word after it.
    let quoted = |prefix: &str| -> Option<String> {
        let rest = &text[text.find(prefix)? + prefix.len()..];
        let word = match rest.strip_prefix('"') {
            Some(rest) => &rest[..rest.find('"')?],
            None => rest.split(|c: char| c.is_whitespace() || c == ',').next()?,
        };
        Some(word.to_string())
    };
    let found = if let Some(f) = quoted("undefined symbol: ") {
        cause(Kind::MissingFunction, &f)
    } else if let Some(f) = quoted("GetProcAddress failed for ") {
        cause(Kind::MissingFunction, &f)
    } else if let Some(f) = between(&text, "Function \"", "\" not supported") {
        cause(Kind::NotOffered, f)
    } else if let Some(v) =
        quoted("Requested a OpenGL ").or_else(|| quoted("Test requires GL version "))
    {
        cause(Kind::NeedsVersion, &v)
    } else if let Some(e) = quoted("Test requires ") {
        cause(Kind::NeedsExtension, &e)
    } else if text.contains("GLSL not supported") {
        cause(Kind::NeedsExtension, "GLSL")
    } else if text.contains("glXChooseFBConfig returned no matching configs") {
        cause(Kind::NoConfig, "glXChooseFBConfig: no matching config")
    } else {
        None
    };
    if found.is_some() {
        return (outcome, found);
    }
    if outcome == Outcome::Fail && result_line(stdout).is_none() {
        let glued = stdout
            .lines()
            .find(|l| l.contains("PIGLIT: {\"result\"") && !l.starts_with("PIGLIT:"));
        let detail = match glued {
            Some(line) => format!("exit 0, result glued to earlier output: {line}"),
            None => "exit 0 without a result line".to_string(),
        };
        return (outcome, cause(Kind::Other, &detail));
    }
    if outcome == Outcome::Crash {
        let how = match status.signal() {
            Some(signal) => format!("killed by {}", signal_name(signal)),
            None => format!(
                "exit status {} without a result",
                status.code().unwrap_or(-1)
            ),
        };
        let last = stderr
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .unwrap_or("");
        let detail = if last.is_empty() {
            how
        } else {
            format!("{how}: {last}")
        };
        return (outcome, cause(Kind::Crash, &detail));
    }
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("PIGLIT:"))
        .collect();
    if let Some(i) = lines
        .iter()
        .position(|l| l.starts_with("Probe") || l.starts_with("Expected"))
    {
        let detail = lines[i..lines.len().min(i + 3)].join("; ");
        return (outcome, cause(Kind::WrongResult, &detail));
    }
    let first = lines
        .iter()
        .find(|l| !l.starts_with("piglit: info"))
        .copied();
    (outcome, cause(Kind::Other, first.unwrap_or("no output")))
}

/// The text between `start` and the next `end` (on one line).
fn between<'a>(text: &'a str, start: &str, end: &str) -> Option<&'a str> {
    let rest = &text[text.find(start)? + start.len()..];
    let found = &rest[..rest.find(end)?];
    (!found.contains('\n')).then_some(found)
}

fn signal_name(signal: i32) -> String {
    let name = match signal {
        libc::SIGABRT => "SIGABRT",
        libc::SIGBUS => "SIGBUS",
        libc::SIGFPE => "SIGFPE",
        libc::SIGILL => "SIGILL",
        libc::SIGKILL => "SIGKILL",
        libc::SIGSEGV => "SIGSEGV",
        _ => return format!("signal {signal}"),
    };
    name.to_string()
}

/// One row for every test: `results.tsv` in the log folder; on stdout only those where
/// softgl and Mesa differ and softgl did not skip (skips are listed by reason after), and
/// those that have a note (the baseline differs, it ran twice).
fn print_table(tests: &[Test], runs: &[Run], baseline: &BTreeMap<String, String>, logs: &Path) {
    const HEADER: [&str; 7] = [
        "test",
        "softgl",
        "mesa_llvmpipe",
        "mesa_as_gl1.5",
        "s",
        "MiB",
        "note",
    ];
    let mut rows = Vec::new();
    for (test, run) in tests.iter().zip(runs) {
        let now = run.outcome.name();
        let mut note = match baseline.get(test.name()).map(String::as_str) {
            Some("pass") if now != "pass" => "REGRESSION (baseline: pass)".to_string(),
            Some(old) if old != now => format!("baseline: {old}"),
            Some(_) => String::new(),
            None => "not in baseline".to_string(),
        };
        if let Some(why) = run.retried {
            note.push_str(&format!(" (ran twice: {why})"));
        }
        let listed = test.listed;
        let gl15 = if listed.mesa_gl15.is_empty() {
            "-"
        } else {
            &listed.mesa_gl15
        };
        let seconds = format!("{:.2}", run.seconds);
        let mib = format!("{:.0}", run.peak_mib);
        let row = [
            test.name(),
            now,
            &listed.mesa,
            gl15,
            &seconds,
            &mib,
            note.trim(),
        ];
        rows.push(row.map(str::to_string));
    }
    let mut tsv = HEADER.join("\t") + "\n";
    for row in &rows {
        tsv.push_str(&(row.join("\t") + "\n"));
    }
    let path = logs.join("results.tsv");
    let _ = std::fs::write(&path, tsv);
    let differ = |row: &&[String; 7]| row[1] != row[2];
    let skip = Outcome::Skip.name();
    let shown: Vec<_> = rows
        .iter()
        .filter(|row| (differ(row) && row[1] != skip) || !row[6].is_empty())
        .collect();
    let skipped = rows.iter().filter(|r| differ(r) && r[1] == skip).count();
    println!(
        "softgl's result is not Mesa's in {} of {} tests; the {} where softgl did not skip, \
         and any with a note (all: {}):",
        rows.iter().filter(differ).count(),
        rows.len(),
        rows.iter().filter(differ).count() - skipped,
        path.display()
    );
    // Longer names push their row's columns out.
    let width = shown
        .iter()
        .map(|r| r[0].len())
        .max()
        .unwrap_or(4)
        .clamp(4, 64);
    for [test, softgl, mesa, gl15, s, mib, note] in [HEADER.map(str::to_string)].iter().chain(shown)
    {
        println!("{test:<width$}  {softgl:<7}  {mesa:<13}  {gl15:<13}  {s:>6}  {mib:>5}  {note}");
    }
    let mut heaviest: Vec<(&Test, &Run)> = tests.iter().zip(runs).collect();
    heaviest.sort_by(|a, b| b.1.peak_mib.total_cmp(&a.1.peak_mib));
    let named: Vec<String> = heaviest
        .iter()
        .take(5)
        .map(|(t, r)| format!("{} ({:.0} MiB)", t.name(), r.peak_mib))
        .collect();
    println!("most memory (peak resident): {}", named.join(", "));
}

/// A group's counts: its tests, softgl's and Mesa's passes, and softgl's passes among
/// Mesa's.
#[derive(Debug, PartialEq, Eq, Default)]
struct GroupCount<'a> {
    group: &'a str,
    tests: usize,
    softgl: usize,
    mesa: usize,
    both: usize,
}

impl GroupCount<'_> {
    fn add(&mut self, softgl: bool, mesa: bool) {
        self.tests += 1;
        self.softgl += usize::from(softgl);
        self.mesa += usize::from(mesa);
        self.both += usize::from(softgl && mesa);
    }
}

/// Counts by group, in the order groups first appear, and the totals. Each test is
/// `(name, softgl passes, Mesa passes)`.
fn count_groups<'a>(
    tests: impl IntoIterator<Item = (&'a str, bool, bool)>,
) -> (Vec<GroupCount<'a>>, GroupCount<'a>) {
    let mut groups: Vec<GroupCount> = Vec::new();
    let mut total = GroupCount {
        group: "total",
        ..GroupCount::default()
    };
    for (name, softgl, mesa) in tests {
        let name = group(name);
        let i = match groups.iter().position(|g| g.group == name) {
            Some(i) => i,
            None => {
                groups.push(GroupCount {
                    group: name,
                    ..GroupCount::default()
                });
                groups.len() - 1
            }
        };
        groups[i].add(softgl, mesa);
        total.add(softgl, mesa);
    }
    (groups, total)
}

fn print_groups(tests: &[Test], runs: &[Run]) {
    let passes = tests.iter().zip(runs).map(|(test, run)| {
        let mesa = test.listed.mesa == Outcome::Pass.name();
        (test.name(), run.outcome == Outcome::Pass, mesa)
    });
    let (groups, total) = count_groups(passes);
    let width = groups
        .iter()
        .map(|g| g.group.len())
        .max()
        .unwrap_or(5)
        .max(5);
    println!(
        "\npasses by group (\"softgl of Mesa's\": softgl passes where Mesa passes):\n\
         {:<width$}  {:>5}  {:>6}  {:>4}  softgl of Mesa's",
        "group", "tests", "softgl", "Mesa"
    );
    for g in groups.iter().chain([&total]) {
        let share = if g.mesa == 0 {
            String::new()
        } else {
            format!(" ({:.0}%)", 100.0 * g.both as f64 / g.mesa as f64)
        };
        println!(
            "{:<width$}  {:>5}  {:>6}  {:>4}  {:>3} of {}{share}",
            g.group, g.tests, g.softgl, g.mesa, g.both, g.mesa
        );
    }
}

fn print_totals(tests: &[Test], runs: &[Run]) {
    println!();
    print!("{:<14}", "totals");
    for outcome in OUTCOMES {
        print!(" {:>7}", outcome.name());
    }
    println!();
    let measured = tests
        .iter()
        .filter(|t| !t.listed.mesa_gl15.is_empty())
        .count();
    let rows: [(&str, Vec<&str>); 3] = [
        ("softgl", runs.iter().map(|r| r.outcome.name()).collect()),
        (
            "mesa_llvmpipe",
            tests.iter().map(|t| t.listed.mesa.as_str()).collect(),
        ),
        (
            "mesa_as_gl1.5",
            tests.iter().map(|t| t.listed.mesa_gl15.as_str()).collect(),
        ),
    ];
    for (who, results) in rows {
        print!("{who:<14}");
        for outcome in OUTCOMES {
            let n = results.iter().filter(|r| **r == outcome.name()).count();
            print!(" {n:>7}");
        }
        println!();
    }
    println!(
        "(mesa_as_gl1.5: Mesa advertising only GL 1.5, measured for {measured} of these {} tests)",
        tests.len()
    );
}

fn print_causes(tests: &[Test], runs: &[Run]) {
    let mut by_kind: BTreeMap<Kind, Vec<(&str, &str, Outcome)>> = BTreeMap::new();
    for (test, run) in tests.iter().zip(runs) {
        if let Some(cause) = &run.cause {
            by_kind
                .entry(cause.kind)
                .or_default()
                .push((test.name(), &cause.detail, run.outcome));
        }
    }
    if by_kind.is_empty() {
        return;
    }
    println!("\nwhy softgl does not pass (from each test's output):");
    for (kind, entries) in by_kind {
        println!("  {} ({} tests)", kind.title(), entries.len());
        if kind.grouped() {
            let mut groups: BTreeMap<&str, Vec<String>> = BTreeMap::new();
            for (test, detail, outcome) in &entries {
                groups
                    .entry(detail)
                    .or_default()
                    .push(format!("{test} ({})", outcome.name()));
            }
            let mut groups: Vec<_> = groups.into_iter().collect();
            groups.sort_by_key(|(detail, tests)| (std::cmp::Reverse(tests.len()), *detail));
            for (detail, tests) in groups {
                println!("    {detail} ({}): {}", tests.len(), tests.join(", "));
            }
        } else {
            for (test, detail, outcome) in entries {
                let detail: String = detail.chars().take(160).collect();
                println!("    {test} ({}): {detail}", outcome.name());
            }
        }
    }
}

/// The GL errors softgl reported in the tests that do not pass, by message.
fn print_gl_errors(tests: &[Test], runs: &[Run]) {
    let mut by_message: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (test, run) in tests.iter().zip(runs) {
        if run.outcome != Outcome::Pass {
            for error in &run.gl_errors {
                by_message.entry(error).or_default().push(test.name());
            }
        }
    }
    if by_message.is_empty() {
        return;
    }
    let mut ranked: Vec<_> = by_message.into_iter().collect();
    ranked.sort_by_key(|(message, tests)| (std::cmp::Reverse(tests.len()), *message));
    println!("\nGL errors softgl reported in those tests (SOFTGL_DEBUG=1), by message:");
    const SHOWN: usize = 20;
    for (message, tests) in ranked.iter().take(SHOWN) {
        let message: String = message.chars().take(120).collect();
        println!("  {message} ({}): {}", tests.len(), tests.join(", "));
    }
    if ranked.len() > SHOWN {
        println!("  ... and {} more messages", ranked.len() - SHOWN);
    }
}

/// The GL functions a binary references through piglit's dispatch table
/// (`piglit_dispatch_glX` copy-relocated into the test), or None without `nm`.
fn referenced(binary: &Path) -> Option<BTreeSet<String>> {
    let symbols = dynamic_symbols(binary, false)?;
    Some(
        symbols
            .iter()
            .filter_map(|s| s.strip_prefix("piglit_dispatch_"))
            .filter(|s| s.starts_with("gl"))
            .map(str::to_string)
            .collect(),
    )
}

fn dynamic_symbols(binary: &Path, defined_only: bool) -> Option<BTreeSet<String>> {
    let mut nm = Command::new("nm");
    nm.arg("-D");
    if defined_only {
        nm.arg("--defined-only");
    }
    let output = nm.arg(binary).stderr(Stdio::null()).output().ok()?;
    if !output.status.success() {
        return None;
    }
    let text = String::from_utf8_lossy(&output.stdout);
    Some(
        text.lines()
            .filter_map(|l| l.split_whitespace().last())
            .map(|s| s.split('@').next().unwrap_or(s).to_string())
            .collect(),
    )
}

/// Ranks the GL functions softgl does not export by how many non-passing tests reference
/// them, and writes each such test's list to `missing.tsv` in the log folder.
fn print_missing(tests: &[Test], runs: &[Run], dir: &Path, lib: &Path, logs: &Path) {
    let Some(exported) = dynamic_symbols(&lib.join("libGL.so.1"), true) else {
        println!(
            "\n(`nm` not found: no static list of missing functions; apt-get install binutils)"
        );
        return;
    };
    let mut by_function: BTreeMap<String, (usize, usize, Vec<&str>)> = BTreeMap::new();
    let mut by_binary: HashMap<PathBuf, Option<BTreeSet<String>>> = HashMap::new();
    let mut table = String::from("test\tsoftgl\tmissing functions the test references\n");
    for (test, run) in tests.iter().zip(runs) {
        if run.outcome == Outcome::Pass {
            continue;
        }
        // Many tests share a binary (one per argument list): `nm` each once.
        let binary = test.binary(dir);
        let used = by_binary
            .entry(binary.clone())
            .or_insert_with(|| referenced(&binary));
        let Some(used) = used else {
            continue;
        };
        let missing: Vec<&String> = used.iter().filter(|f| !exported.contains(*f)).collect();
        table.push_str(&format!(
            "{}\t{}\t{}\n",
            test.name(),
            run.outcome.name(),
            missing
                .iter()
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
                .join(" ")
        ));
        for function in &missing {
            let entry = by_function.entry(function.to_string()).or_default();
            entry.0 += 1;
            if missing.len() == 1 {
                entry.1 += 1;
            }
            entry.2.push(test.name());
        }
    }
    let _ = std::fs::write(logs.join("missing.tsv"), table);
    if by_function.is_empty() {
        return;
    }
    let mut ranked: Vec<_> = by_function.into_iter().collect();
    ranked.sort_by_key(|(name, (n, alone, _))| (std::cmp::Reverse((*n, *alone)), name.clone()));
    println!(
        "\nGL functions softgl does not export, by the non-passing tests whose binary references \
         them\n(nm -D; a reference is not always a call; \"alone\": the only one that test lacks; \
         per test: {}):",
        logs.join("missing.tsv").display()
    );
    const SHOWN: usize = 30;
    let width = ranked
        .iter()
        .take(SHOWN)
        .map(|(n, _)| n.len())
        .max()
        .unwrap_or(0);
    for (name, (n, alone, tests)) in ranked.iter().take(SHOWN) {
        let mut names = tests.iter().take(6).copied().collect::<Vec<_>>().join(", ");
        if tests.len() > 6 {
            names.push_str(&format!(", +{}", tests.len() - 6));
        }
        println!("  {name:<width$} {n:>3} tests, {alone} alone: {names}");
    }
    if ranked.len() > SHOWN {
        println!(
            "  ... and {} more referenced by fewer tests",
            ranked.len() - SHOWN
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_result_line() {
        let out = "PIGLIT: {\"enumerate subtests\": [\"a\"]}\n\
                   PIGLIT: {\"subtest\": {\"a\" : \"pass\"}}\n\
                   PIGLIT: {\"result\": \"fail\" }\n";
        assert_eq!(result_line(out), Some(Outcome::Fail));
        assert_eq!(
            result_line("PIGLIT: {\"subtest\": {\"a\" : \"pass\"}}\n"),
            None
        );
    }

    #[test]
    fn finds_causes() {
        let ok = || Ok(ExitStatus::from_raw(0));
        let fail = "GetProcAddress failed for \"glPolygonMode\"\nPIGLIT: {\"result\": \"fail\" }\n";
        let (outcome, cause) = judge(Ok(ExitStatus::from_raw(256)), fail, "");
        let cause = cause.unwrap();
        assert_eq!(
            (outcome, cause.kind, cause.detail.as_str()),
            (Outcome::Fail, Kind::MissingFunction, "glPolygonMode")
        );

        let version = "piglit: error: Requested a OpenGL 1.3 Compatibility Context, but actual \
                       context version is 1.1\nPIGLIT: {\"result\": \"skip\" }\n";
        let cause = judge(ok(), "", version).1.unwrap();
        assert_eq!(
            (cause.kind, cause.detail.as_str()),
            (Kind::NeedsVersion, "1.3")
        );

        let ext = "Test requires GL_ARB_provoking_vertex\nPIGLIT: {\"result\": \"skip\" }\n";
        let cause = judge(ok(), ext, "").1.unwrap();
        assert_eq!(
            (cause.kind, cause.detail.as_str()),
            (Kind::NeedsExtension, "GL_ARB_provoking_vertex")
        );

        let offered = "Function \"glBlendEquation\" not supported on this implementation\n\
                       PIGLIT: {\"result\": \"skip\" }\n";
        let cause = judge(ok(), offered, "").1.unwrap();
        assert_eq!(
            (cause.kind, cause.detail.as_str()),
            (Kind::NotOffered, "glBlendEquation")
        );

        let config = "piglit: error: waffle_config_choose failed due to WAFFLE_ERROR_UNKNOWN: \
                      glXChooseFBConfig returned no matching configs\n\
                      PIGLIT: {\"result\": \"skip\" }\n";
        let cause = judge(ok(), config, "").1.unwrap();
        assert_eq!(cause.kind, Kind::NoConfig);

        let ld = "prog: symbol lookup error: prog: undefined symbol: glFoo\n";
        let (outcome, cause) = judge(Ok(ExitStatus::from_raw(127 << 8)), "", ld);
        assert_eq!(
            (outcome, cause.unwrap().detail.as_str()),
            (Outcome::Crash, "glFoo")
        );

        let (outcome, cause) = judge(Ok(ExitStatus::from_raw(libc::SIGSEGV)), "", "");
        assert_eq!(
            (outcome, cause.unwrap().detail.as_str()),
            (Outcome::Crash, "killed by SIGSEGV")
        );

        let probe = "Probe color at (0,0)\n  Expected: 0 1 0\n  Observed: 1 0 0\nPIGLIT: {\"result\": \"fail\" }\n";
        let cause = judge(ok(), probe, "").1.unwrap();
        assert_eq!(cause.kind, Kind::WrongResult);
        assert_eq!(
            cause.detail,
            "Probe color at (0,0); Expected: 0 1 0; Observed: 1 0 0"
        );

        let glued = "Extensions:\nGL_XPIGLIT: {\"result\": \"pass\" }\n";
        let (outcome, cause) = judge(ok(), glued, "");
        assert_eq!((outcome, cause.unwrap().kind), (Outcome::Fail, Kind::Other));

        let killed = Cause {
            kind: Kind::TooMuchOutput,
            detail: "killed after 3.2 s: over 64 MiB in x.stderr".to_string(),
        };
        let (outcome, cause) = judge(Err(killed), "", "");
        let cause = cause.unwrap();
        assert_eq!(
            (outcome, cause.kind),
            (Outcome::Timeout, Kind::TooMuchOutput)
        );
        assert_eq!(cause.kind.short(&cause.detail), "output over 64 MiB");
        assert!(judge(ok(), "PIGLIT: {\"result\": \"pass\" }\n", "")
            .1
            .is_none());
    }

    fn listed(name: &str, mesa: &str, sets: &[&str]) -> Listed {
        Listed {
            name: name.to_string(),
            mesa: mesa.to_string(),
            mesa_gl15: String::new(),
            sets: sets.iter().map(|s| s.to_string()).collect(),
        }
    }

    #[test]
    fn reads_the_list() {
        let text = "test\tmesa_llvmpipe\tmesa_as_gl1.5\tsets\n\
                    spec@!opengl 1.1@read-front samples=2\tskip\t\t\n\
                    spec@!opengl 1.1@polygon-mode\tpass\tpass\tgl1,ci\n";
        let tests = parse_list(text).unwrap();
        assert_eq!(tests.len(), 2);
        assert_eq!(tests[0].group(), "spec@!opengl 1.1");
        assert_eq!((tests[0].mesa_gl15.as_str(), tests[0].sets.len()), ("", 0));
        assert_eq!(tests[1].sets, ["gl1", "ci"]);
        assert!(parse_list("h\nx\tpass\n").is_err());
        assert!(parse_list("h\nx\tpassed\t\t\n").is_err());
    }

    #[test]
    fn groups_and_names() {
        assert_eq!(
            group("spec@arb_depth_texture@depth-level-clamp"),
            "spec@arb_depth_texture"
        );
        assert_eq!(group("no-group"), "");
        assert_eq!(
            log_stem("spec@!opengl 1.1@read-front samples=2"),
            "spec__opengl_1.1_read-front_samples=2"
        );

        let list = [
            listed("spec@!opengl 1.0@gl-1.0-blend-func", "pass", &[]),
            listed("spec@!opengl 1.0@gl-1.0-edgeflag", "pass", &["ci"]),
            listed("spec@!opengl 1.1@read-front", "pass", &[]),
            listed("spec@!opengl 1.1@read-front samples=2", "skip", &["ci"]),
            listed("spec@ext_fog_coord@ext_fog_coord-modes", "fail", &[]),
        ];
        let names = |set: Option<&str>, named: &[&str]| -> Vec<&str> {
            let named: Vec<String> = named.iter().map(|s| s.to_string()).collect();
            select(&list, set, &named)
                .unwrap()
                .iter()
                .map(|t| t.name.as_str())
                .collect()
        };
        assert_eq!(names(None, &[]).len(), 4, "all but the slow one");
        assert_eq!(
            names(Some("ci"), &[]),
            [
                "spec@!opengl 1.0@gl-1.0-edgeflag",
                "spec@!opengl 1.1@read-front samples=2"
            ]
        );
        assert_eq!(
            names(None, &["read-front"]),
            ["spec@!opengl 1.1@read-front"]
        );
        assert_eq!(
            names(None, &["!opengl 1.0"]),
            ["spec@!opengl 1.0@gl-1.0-edgeflag"]
        );
        assert_eq!(names(None, &["spec@!opengl 1.1"]).len(), 2);
        assert_eq!(
            names(None, &["gl-1.0-blend-func"]),
            ["spec@!opengl 1.0@gl-1.0-blend-func"]
        );
        let none = |set: Option<&str>, named: &[&str]| {
            let named: Vec<String> = named.iter().map(|s| s.to_string()).collect();
            select(&list, set, &named).is_err()
        };
        assert!(none(None, &["read"]));
        assert!(none(Some("nightly"), &[]));

        let (groups, total) = count_groups([
            ("spec@a@x", true, true),
            ("spec@b@y", false, true),
            ("spec@a@z", true, false),
            ("spec@a@w", false, false),
        ]);
        let count = |group, tests, softgl, mesa, both| GroupCount {
            group,
            tests,
            softgl,
            mesa,
            both,
        };
        assert_eq!(
            groups,
            [count("spec@a", 3, 2, 1, 1), count("spec@b", 1, 0, 1, 0)]
        );
        assert_eq!(total, count("total", 4, 2, 2, 1));
    }

    #[test]
    fn the_list_and_the_baseline_agree() {
        let root = crate::project_root();
        let listed = read_list(&root.join(TESTS)).unwrap();
        let baseline = parse_baseline(&std::fs::read_to_string(root.join(BASELINE)).unwrap());
        let mut stems = BTreeSet::new();
        for test in &listed {
            assert!(
                stems.insert(log_stem(&test.name)),
                "{TESTS}: {} shares its log files with another test",
                test.name
            );
            if !left_out(&test.name) {
                let result = baseline.get(&test.name).map(String::as_str);
                assert!(
                    result.and_then(Outcome::parse).is_some(),
                    "{BASELINE}: no valid row for {}",
                    test.name
                );
            }
        }
        assert!(baseline
            .keys()
            .all(|name| listed.iter().any(|t| &t.name == name)));
    }

    #[test]
    fn reads_the_ends_of_a_long_log() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.stdout");
        let line = "softgl: glTexImage2D: GL_INVALID_ENUM\n";
        let n = 3 * LOG_READ as usize / line.len();
        let text = format!(
            "first\n{}PIGLIT: {{\"result\": \"fail\" }}\n",
            line.repeat(n)
        );
        std::fs::write(&path, &text).unwrap();
        let read = read_lossy(&path);
        assert!(read.len() < text.len() && read.len() as u64 > 2 * LOG_READ);
        assert!(read.starts_with("first\n") && read.contains(" bytes not read]\n"));
        assert_eq!(result_line(&read), Some(Outcome::Fail));
        std::fs::write(&path, "short").unwrap();
        assert_eq!(read_lossy(&path), "short");
        assert_eq!(read_lossy(&dir.path().join("none")), "");
    }

    /// Every listed test is in the installed profile (when piglit is installed).
    #[test]
    fn the_list_is_in_the_profile() {
        let path = Path::new(PIGLIT_DIR).join(PROFILE);
        if !path.is_file() {
            eprintln!("no {}: not checked", path.display());
            return;
        }
        let profile = profile::read(&path).unwrap();
        let listed = read_list(&crate::project_root().join(TESTS)).unwrap();
        for test in &listed {
            assert!(
                profile.contains_key(&test.name),
                "{} is not in the profile",
                test.name
            );
        }
        let read_front = &profile["spec@!opengl 1.1@read-front samples=2"];
        assert_eq!(read_front.command, ["read-front", "-samples=2"]);
        assert!(!read_front.concurrent);
    }
}
