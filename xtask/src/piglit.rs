//! `cargo xtask piglit [--update-baseline] [--lib DIR] [--timeout S] [test...]`: runs Mesa's
//! piglit tests of GL 1.x (the list and Mesa's results are `piglit/gl1-tests.tsv`) on
//! softgl's `libGL.so.1` under a private Xvfb, prints softgl's result beside Mesa's, and
//! compares with softgl's own recorded results, `piglit/softgl-baseline.tsv`.
//!
//! - Every test in the list runs except `gl-1.0-blend-func` (over 300 s on llvmpipe), unless
//!   tests are named. Each runs as `<test> -auto` with `DISPLAY`, `PIGLIT_PLATFORM=glx`,
//!   `SOFTGL_DEBUG=1` and `LD_LIBRARY_PATH` at the library folder, two at a time (CI has two
//!   cores), each in its own process group, killed after [`TIMEOUT`] (`--timeout S`). No
//!   `-fbo`: the list records none, and softgl has no framebuffer objects, so every test
//!   draws to its window as Mesa's did.
//! - The result is the last line starting `PIGLIT: {"result": "..."}` on stdout, as piglit's
//!   runner reads it (the exit code is 0 for a skip too). No such line: a crash, or a fail
//!   if the exit status is 0. A killed test is a timeout.
//! - A test that no longer passes (the baseline says `pass`) is a regression: the command
//!   fails. `--update-baseline` rewrites the baseline from this run instead (rows of tests
//!   not run are kept).
//! - For every test that does not pass it reports why, from the test's output: the GL
//!   entry point it could not resolve, the GL version or extension it requires, a wrong
//!   probe, a crash; and the GL errors softgl raised. Then, statically (`nm -D` of each test
//!   binary against the library's exports), every GL function such a test references that
//!   softgl does not export, ranked by the number of tests it holds back. Logs go to
//!   `target/softgl/piglit/`.
//! - `--lib DIR` uses libraries already built in DIR instead of running `cargo xtask build`.
//!   `PIGLIT_BIN_DIR` overrides where the test binaries are.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fs::File;
use std::os::unix::net::UnixStream;
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Where Debian's `piglit` package puts the test binaries.
const PIGLIT_BIN: &str = "/usr/lib/x86_64-linux-gnu/piglit/bin";
/// The tests, with Mesa 22.3's results (columns `mesa_llvmpipe`, `mesa_as_gl1.5`).
const TESTS: &str = "piglit/gl1-tests.tsv";
/// softgl's recorded results.
const BASELINE: &str = "piglit/softgl-baseline.tsv";
/// Left out unless named: over 300 s on llvmpipe.
const SLOW: &[&str] = &["gl-1.0-blend-func"];
/// A test running longer is killed and counts as a timeout (`--timeout` changes it).
const TIMEOUT: Duration = Duration::from_secs(60);
/// Tests run at once.
const JOBS: usize = 2;
/// How softgl's `SOFTGL_DEBUG=1` error lines start.
const DEBUG_PREFIX: &str = "softgl: ";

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
    /// A probe saw other pixels (or another value) than expected.
    WrongResult,
    Crash,
    Timeout,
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
            Kind::WrongResult => "wrong result",
            Kind::Crash => "crash",
            Kind::Timeout => "timeout",
            Kind::Other => "other",
        }
    }

    /// Whether tests of this kind are grouped by their detail (a function name, a
    /// version) rather than listed one per line with their own detail.
    fn grouped(self) -> bool {
        matches!(
            self,
            Kind::MissingFunction | Kind::NotOffered | Kind::NeedsVersion | Kind::NeedsExtension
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
            Kind::WrongResult => format!("wrong result: {first}"),
            Kind::Crash => format!("crash: {first}"),
            Kind::Timeout => "timeout".to_string(),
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
    bin: PathBuf,
    lib: PathBuf,
    display: u32,
    logs: PathBuf,
    timeout: Duration,
}

/// One line of `gl1-tests.tsv`.
struct Listed {
    name: String,
    mesa: String,
    mesa_gl15: String,
}

struct Run {
    outcome: Outcome,
    /// None for a pass.
    cause: Option<Cause>,
    seconds: f64,
    /// The X server refused the first attempt: it ran again.
    retried: bool,
    /// The distinct GL errors softgl reported (`SOFTGL_DEBUG=1` lines on stderr).
    gl_errors: Vec<String>,
}

pub fn run(
    root: &Path,
    args: &[String],
    build: fn(&Path) -> Result<PathBuf, String>,
) -> Result<(), String> {
    let mut update = false;
    let mut lib = None;
    let mut timeout = TIMEOUT;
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
            option if option.starts_with('-') => {
                return Err(format!(
                    "piglit: unknown option {option}; \
                     usage: cargo xtask piglit [--update-baseline] [--lib DIR] [--timeout S] [test...]"
                ))
            }
            test => named.push(test.to_string()),
        }
    }

    let listed = read_list(&root.join(TESTS))?;
    let tests: Vec<&Listed> = if named.is_empty() {
        listed
            .iter()
            .filter(|t| !SLOW.contains(&t.name.as_str()))
            .collect()
    } else {
        let mut chosen = Vec::new();
        for name in &named {
            let test = listed
                .iter()
                .find(|t| &t.name == name)
                .ok_or_else(|| format!("piglit: {name} is not in {TESTS}"))?;
            chosen.push(test);
        }
        chosen
    };
    if tests.is_empty() {
        return Err(format!("piglit: no tests in {TESTS}"));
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
    let bin =
        std::env::var_os("PIGLIT_BIN_DIR").map_or_else(|| PathBuf::from(PIGLIT_BIN), PathBuf::from);
    if !bin.join(&tests[0].name).is_file() {
        return Err(format!(
            "piglit is not installed: no {} (Debian/Ubuntu: apt-get install piglit)",
            bin.join(&tests[0].name).display()
        ));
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
    let logs = crate::target_dir(root).join("softgl/piglit");
    std::fs::create_dir_all(&logs).map_err(|e| format!("{}: {e}", logs.display()))?;

    let started = Instant::now();
    let runs = {
        // Stopped (by its PID) when this block ends, also on an error.
        let xvfb = Xvfb::start(&logs.join("Xvfb.log"))?;
        eprintln!(
            "xtask: piglit: {} tests on :{}, {JOBS} at a time, logs in {}",
            tests.len(),
            xvfb.display,
            logs.display()
        );
        let setup = Setup {
            bin: bin.clone(),
            lib: lib.clone(),
            display: xvfb.display,
            logs: logs.clone(),
            timeout,
        };
        check_renderer(&setup)?;
        run_all(&tests, &setup)
    };
    let elapsed = started.elapsed().as_secs_f64();

    print_table(&tests, &runs, &baseline);
    print_totals(&tests, &runs);
    print_causes(&tests, &runs);
    print_gl_errors(&tests, &runs);
    print_missing(&tests, &runs, &bin, &lib, &logs);
    println!("\n{} tests in {elapsed:.1} s", tests.len());

    // Against the baseline.
    let mut regressions = Vec::new();
    let mut fixed = Vec::new();
    let mut changed = Vec::new();
    for (test, run) in tests.iter().zip(&runs) {
        let now = run.outcome.name();
        match baseline.get(&test.name).map(String::as_str) {
            Some("pass") if now != "pass" => regressions.push(format!("{} ({now})", test.name)),
            Some(old) if old != now && now == "pass" => fixed.push(test.name.clone()),
            Some(old) if old != now => changed.push(format!("{} ({old} -> {now})", test.name)),
            None if now == "pass" => fixed.push(test.name.clone()),
            None => changed.push(format!("{} (new: {now})", test.name)),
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

fn read_list(path: &Path) -> Result<Vec<Listed>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut tests = Vec::new();
    for line in text.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let fields: Vec<&str> = line.split('\t').collect();
        match fields[..] {
            [name, mesa, mesa_gl15, ..] => tests.push(Listed {
                name: name.to_string(),
                mesa: mesa.to_string(),
                mesa_gl15: mesa_gl15.to_string(),
            }),
            _ => return Err(format!("{}: bad line {line:?}", path.display())),
        }
    }
    Ok(tests)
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
    tests: &[&Listed],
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
        match tests.iter().position(|t| t.name == test.name) {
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

/// A private X server; stopped by its PID when dropped.
struct Xvfb {
    child: Child,
    display: u32,
}

impl Xvfb {
    /// Starts `Xvfb :N` on the first display number with no lock file and no socket, and
    /// waits until its socket accepts connections. `-noreset`: by default the server
    /// resets when its last client leaves, and a test connecting during the reset gets
    /// "XOpenDisplay failed" (seen in about one run in two with two tests at a time).
    fn start(log: &Path) -> Result<Xvfb, String> {
        for display in 90..190 {
            let socket = PathBuf::from(format!("/tmp/.X11-unix/X{display}"));
            if Path::new(&format!("/tmp/.X{display}-lock")).exists() || socket.exists() {
                continue;
            }
            let log_file = File::create(log).map_err(|e| format!("{}: {e}", log.display()))?;
            let child = Command::new("Xvfb")
                .arg(format!(":{display}"))
                .args([
                    "-screen",
                    "0",
                    "1024x768x24",
                    "-nolisten",
                    "tcp",
                    "-noreset",
                ])
                .stdin(Stdio::null())
                .stdout(Stdio::null())
                .stderr(log_file)
                .spawn()
                .map_err(|e| format!("cannot start Xvfb: {e}"))?;
            let mut xvfb = Xvfb { child, display };
            let deadline = Instant::now() + Duration::from_secs(15);
            loop {
                if let Ok(Some(_)) = xvfb.child.try_wait() {
                    // Lost a race for this display number: try the next.
                    break;
                }
                if UnixStream::connect(&socket).is_ok() {
                    return Ok(xvfb);
                }
                if Instant::now() > deadline {
                    return Err(format!(
                        "Xvfb :{display} did not start in 15 s (see {})",
                        log.display()
                    ));
                }
                std::thread::sleep(Duration::from_millis(50));
            }
        }
        Err("no free X display number in :90..:189".to_string())
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            // SIGTERM lets it remove its lock file and socket.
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
    if !setup.bin.join(GLINFO).is_file() {
        return Ok(());
    }
    run_test(GLINFO, setup);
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

fn run_all(tests: &[&Listed], setup: &Setup) -> Vec<Run> {
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let runs: Mutex<Vec<Option<Run>>> = Mutex::new((0..tests.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..JOBS.min(tests.len()) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some(test) = tests.get(i) else { break };
                let mut run = run_test(&test.name, setup);
                if run.outcome != Outcome::Pass
                    && output(&setup.logs, &test.name).contains("XOpenDisplay failed")
                {
                    run = run_test(&test.name, setup);
                    run.retried = true;
                }
                let k = done.fetch_add(1, Ordering::SeqCst) + 1;
                eprintln!(
                    "[{k:2}/{}] {:<42} {:<7} {:6.2} s",
                    tests.len(),
                    test.name,
                    run.outcome.name(),
                    run.seconds
                );
                runs.lock().unwrap()[i] = Some(run);
            });
        }
    });
    runs.into_inner()
        .unwrap()
        .into_iter()
        .map(|r| r.expect("every test ran"))
        .collect()
}

fn log_paths(logs: &Path, test: &str) -> (PathBuf, PathBuf) {
    (
        logs.join(format!("{test}.stdout")),
        logs.join(format!("{test}.stderr")),
    )
}

/// A test's stdout and stderr, one after the other.
fn output(logs: &Path, test: &str) -> String {
    let (out, err) = log_paths(logs, test);
    read_lossy(&out) + &read_lossy(&err)
}

/// A log file as text (empty if unreadable).
fn read_lossy(path: &Path) -> String {
    String::from_utf8_lossy(&std::fs::read(path).unwrap_or_default()).into_owned()
}

fn run_test(test: &str, setup: &Setup) -> Run {
    let Setup {
        bin,
        lib,
        display,
        logs,
        timeout,
    } = setup;
    let (out_path, err_path) = log_paths(logs, test);
    let started = Instant::now();
    let files = File::create(&out_path).and_then(|out| Ok((out, File::create(&err_path)?)));
    let spawned = files.and_then(|(out, err)| {
        Command::new(bin.join(test))
            .arg("-auto")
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
    let mut child = match spawned {
        Ok(child) => child,
        Err(e) => {
            return Run {
                outcome: Outcome::Crash,
                cause: Some(Cause {
                    kind: Kind::Crash,
                    detail: format!("cannot start: {e}"),
                }),
                seconds: 0.0,
                retried: false,
                gl_errors: Vec::new(),
            }
        }
    };
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Some(status),
            Ok(None) if started.elapsed() < *timeout => {
                std::thread::sleep(Duration::from_millis(10))
            }
            _ => {
                // The whole process group: a test may have started helpers.
                unsafe { libc::kill(-(child.id() as libc::pid_t), libc::SIGKILL) };
                let _ = child.wait();
                break None;
            }
        }
    };
    let seconds = started.elapsed().as_secs_f64();
    let (stdout, stderr) = (read_lossy(&out_path), read_lossy(&err_path));
    let mut gl_errors: Vec<String> = Vec::new();
    for line in stderr.lines().filter(|l| l.starts_with(DEBUG_PREFIX)) {
        if !gl_errors.iter().any(|e| e == line) {
            gl_errors.push(line.to_string());
        }
    }
    let (outcome, cause) = judge(status.ok_or(*timeout), &stdout, &stderr);
    Run {
        outcome,
        cause,
        seconds,
        retried: false,
        gl_errors,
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

/// The outcome and, unless it passed, why. `status` is the exit status, or the time after
/// which the test was killed.
fn judge(
    status: Result<ExitStatus, Duration>,
    stdout: &str,
    stderr: &str,
) -> (Outcome, Option<Cause>) {
    let status = match status {
        Ok(status) => status,
        Err(timeout) => {
            let cause = Cause {
                kind: Kind::Timeout,
                detail: format!("killed after {} s", timeout.as_secs()),
            };
            return (Outcome::Timeout, Some(cause));
        }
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

fn print_table(tests: &[&Listed], runs: &[Run], baseline: &BTreeMap<String, String>) {
    let width = tests.iter().map(|t| t.name.len()).max().unwrap_or(4).max(4);
    println!(
        "{:<width$}  {:<7}  {:<13}  {:<13}  {:>6}  note",
        "test", "softgl", "mesa_llvmpipe", "mesa_as_gl1.5", "s"
    );
    for (test, run) in tests.iter().zip(runs) {
        let now = run.outcome.name();
        let mut note = match baseline.get(&test.name).map(String::as_str) {
            Some("pass") if now != "pass" => "REGRESSION (baseline: pass)".to_string(),
            Some(old) if old != now => format!("baseline: {old}"),
            Some(_) => String::new(),
            None => "not in baseline".to_string(),
        };
        if run.retried {
            note.push_str(" (ran twice: XOpenDisplay failed)");
        }
        println!(
            "{:<width$}  {:<7}  {:<13}  {:<13}  {:>6.2}  {}",
            test.name,
            now,
            test.mesa,
            test.mesa_gl15,
            run.seconds,
            note.trim()
        );
    }
}

fn print_totals(tests: &[&Listed], runs: &[Run]) {
    println!();
    print!("{:<14}", "totals");
    for outcome in OUTCOMES {
        print!(" {:>7}", outcome.name());
    }
    println!();
    let rows: [(&str, Vec<&str>); 3] = [
        ("softgl", runs.iter().map(|r| r.outcome.name()).collect()),
        (
            "mesa_llvmpipe",
            tests.iter().map(|t| t.mesa.as_str()).collect(),
        ),
        (
            "mesa_as_gl1.5",
            tests.iter().map(|t| t.mesa_gl15.as_str()).collect(),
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
}

fn print_causes(tests: &[&Listed], runs: &[Run]) {
    let mut by_kind: BTreeMap<Kind, Vec<(&str, &str, Outcome)>> = BTreeMap::new();
    for (test, run) in tests.iter().zip(runs) {
        if let Some(cause) = &run.cause {
            by_kind
                .entry(cause.kind)
                .or_default()
                .push((&test.name, &cause.detail, run.outcome));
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
fn print_gl_errors(tests: &[&Listed], runs: &[Run]) {
    let mut by_message: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (test, run) in tests.iter().zip(runs) {
        if run.outcome != Outcome::Pass {
            for error in &run.gl_errors {
                by_message.entry(error).or_default().push(&test.name);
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
fn print_missing(tests: &[&Listed], runs: &[Run], bin: &Path, lib: &Path, logs: &Path) {
    let Some(exported) = dynamic_symbols(&lib.join("libGL.so.1"), true) else {
        println!(
            "\n(`nm` not found: no static list of missing functions; apt-get install binutils)"
        );
        return;
    };
    let mut by_function: BTreeMap<String, (usize, usize, Vec<&str>)> = BTreeMap::new();
    let mut table = String::from("test\tsoftgl\tmissing functions the test references\n");
    for (test, run) in tests.iter().zip(runs) {
        if run.outcome == Outcome::Pass {
            continue;
        }
        let Some(used) = referenced(&bin.join(&test.name)) else {
            continue;
        };
        let missing: Vec<&String> = used.iter().filter(|f| !exported.contains(*f)).collect();
        table.push_str(&format!(
            "{}\t{}\t{}\n",
            test.name,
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
            entry.2.push(&test.name);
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
        let ok = Ok(ExitStatus::from_raw(0));
        let fail = "GetProcAddress failed for \"glPolygonMode\"\nPIGLIT: {\"result\": \"fail\" }\n";
        let (outcome, cause) = judge(Ok(ExitStatus::from_raw(256)), fail, "");
        let cause = cause.unwrap();
        assert_eq!(
            (outcome, cause.kind, cause.detail.as_str()),
            (Outcome::Fail, Kind::MissingFunction, "glPolygonMode")
        );

        let version = "piglit: error: Requested a OpenGL 1.3 Compatibility Context, but actual \
                       context version is 1.1\nPIGLIT: {\"result\": \"skip\" }\n";
        let cause = judge(ok, "", version).1.unwrap();
        assert_eq!(
            (cause.kind, cause.detail.as_str()),
            (Kind::NeedsVersion, "1.3")
        );

        let ext = "Test requires GL_ARB_provoking_vertex\nPIGLIT: {\"result\": \"skip\" }\n";
        let cause = judge(ok, ext, "").1.unwrap();
        assert_eq!(
            (cause.kind, cause.detail.as_str()),
            (Kind::NeedsExtension, "GL_ARB_provoking_vertex")
        );

        let offered = "Function \"glBlendEquation\" not supported on this implementation\n\
                       PIGLIT: {\"result\": \"skip\" }\n";
        let cause = judge(ok, offered, "").1.unwrap();
        assert_eq!(
            (cause.kind, cause.detail.as_str()),
            (Kind::NotOffered, "glBlendEquation")
        );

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
        let cause = judge(ok, probe, "").1.unwrap();
        assert_eq!(cause.kind, Kind::WrongResult);
        assert_eq!(
            cause.detail,
            "Probe color at (0,0); Expected: 0 1 0; Observed: 1 0 0"
        );

        let glued = "Extensions:\nGL_XPIGLIT: {\"result\": \"pass\" }\n";
        let (outcome, cause) = judge(ok, glued, "");
        assert_eq!((outcome, cause.unwrap().kind), (Outcome::Fail, Kind::Other));

        assert_eq!(judge(Err(TIMEOUT), "", "").0, Outcome::Timeout);
        assert!(judge(ok, "PIGLIT: {\"result\": \"pass\" }\n", "")
            .1
            .is_none());
    }

    #[test]
    fn the_list_and_the_baseline_agree() {
        let root = crate::project_root();
        let listed = read_list(&root.join(TESTS)).unwrap();
        let baseline = parse_baseline(&std::fs::read_to_string(root.join(BASELINE)).unwrap());
        for test in &listed {
            if !SLOW.contains(&test.name.as_str()) {
                let result = baseline.get(&test.name).map(String::as_str);
                assert!(
                    result.and_then(Outcome::parse).is_some(),
                    "{BASELINE}: no valid row for {}",
                    test.name
                );
            }
        }
    }
}
