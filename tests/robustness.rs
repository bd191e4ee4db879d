//! Bad input from C is normal input: `tests/robustness/abuse.c` throws NULL pointers,
//! NaN/Inf coordinates, overflowing sizes, a million-vertex primitive and garbage
//! context handles at softgl; the process must finish normally with the spec's errors.

mod support;

use std::path::PathBuf;
use std::process::Command;

/// Builds `tests/robustness/<name>.c` against softgl; returns the program and softgl's
/// library folder.
fn build(name: &str) -> (PathBuf, PathBuf) {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib = support::lib_dir();
    assert!(
        lib.join("libOSMesa.so").exists(),
        "no softgl libraries in {}: run `cargo xtask build`",
        lib.display()
    );
    let exe = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let built = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Werror", "-I"])
        .arg(manifest.join("include"))
        .arg(manifest.join(format!("tests/robustness/{name}.c")))
        .arg("-L")
        .arg(&lib)
        .args(["-lOSMesa", "-lm", "-o"])
        .arg(&exe)
        .status()
        .expect("cc runs");
    assert!(built.success(), "{name}.c builds");
    (exe, lib)
}

#[test]
fn bad_input_never_crashes() {
    let (exe, lib) = build("abuse");
    let out = Command::new(&exe)
        .env("LD_LIBRARY_PATH", &lib)
        .output()
        .expect("abuse runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "exit {:?}\n{stdout}", out.status);
    // No context: calls are no-ops, getters return 0 / NULL.
    assert!(stdout.contains("no ctx error 0 string (nil)"), "{stdout}");
    // width × height × 16 bytes overflows: GL_INVALID_VALUE, nothing written.
    assert!(stdout.contains("huge read 501"), "{stdout}");
    assert!(stdout.contains("survived"), "{stdout}");
    // Evaluator and feedback abuse: an 8-value feedback buffer overflows.
    assert!(stdout.contains("feedback overflow -1"), "{stdout}");
    // Bad input is handled, never a panic caught at the boundary.
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("internal error"), "{stderr}");
}

/// `tests/robustness/out_of_memory.c` under a 1 GB address-space limit (`ulimit -v`):
/// a 1 GiB texture, a 1 GiB texture copy, a 1 GiB glCopyPixels, a 1.5 GiB buffer
/// object store, an 8192² drawable with depth, stencil and accumulation, and the buffers to draw a 4-million-vertex
/// triangle strip (queued or textured) fail with GL_OUT_OF_MEMORY (GL_FALSE from
/// OSMesaMakeCurrent) instead of aborting, the state stays as it was, and drawing goes
/// on; two billion list names cost nothing.
#[test]
fn out_of_memory_is_an_error_not_an_abort() {
    let (exe, lib) = build("out_of_memory");
    let out = Command::new("sh")
        .args(["-c", "ulimit -v 1000000 && exec \"$0\""])
        .arg(&exe)
        .env("LD_LIBRARY_PATH", &lib)
        .env("SOFTGL_DEBUG", "1")
        .output()
        .expect("out_of_memory runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "exit {:?}\n{stdout}\n{stderr}",
        out.status
    );
    for line in [
        "start: draws 0 255 0, error 0x0",
        "huge texture: error 0x505",
        "huge copied texture: error 0x505",
        "after textures: draws 0 255 0, error 0x0",
        "huge copy: error 0x505",
        "after copy: draws 0 255 0, error 0x0",
        "lists: first 1, error 0x0, is list 1 1",
        "lists deleted: is list 0",
        "huge buffer: error 0x505",
        "buffer kept: size 16",
        "huge drawable: made 0",
        "after drawable: draws 0 255 0, error 0x0",
        "huge strip: error 0x505",
        "huge textured strip: error 0x505",
        "huge outlined strip: error 0x505",
        "after strips: draws 0 255 0, error 0x0",
        "select without a buffer: error 0x502",
        "survived",
    ] {
        assert!(stdout.contains(line), "missing {line:?} in\n{stdout}");
    }
    assert_eq!(
        stdout.matches("texture kept: width 4").count(),
        2,
        "{stdout}"
    );
    // Each error says why under SOFTGL_DEBUG.
    for line in [
        "glTexImage2D: GL_OUT_OF_MEMORY",
        "drawing queued glBegin/glEnd batches: GL_OUT_OF_MEMORY",
        "glDrawArrays: GL_OUT_OF_MEMORY",
        "glRenderMode: GL_INVALID_OPERATION: no buffer for this render mode",
    ] {
        assert!(stderr.contains(line), "missing {line:?} in\n{stderr}");
    }
}
