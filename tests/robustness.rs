//! Bad input from C is normal input: `tests/robustness/abuse.c` throws NULL pointers,
//! NaN/Inf coordinates, overflowing sizes, a million-vertex primitive and garbage
//! context handles at softgl; the process must finish normally with the spec's errors.

mod support;

use std::path::PathBuf;
use std::process::Command;

#[test]
fn bad_input_never_crashes() {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib = support::lib_dir();
    assert!(
        lib.join("libOSMesa.so").exists(),
        "no softgl libraries in {}: run `cargo xtask build`",
        lib.display()
    );
    let exe = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("abuse");
    let built = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Werror", "-I"])
        .arg(manifest.join("include"))
        .arg(manifest.join("tests/robustness/abuse.c"))
        .arg("-L")
        .arg(&lib)
        .args(["-lOSMesa", "-lm", "-o"])
        .arg(&exe)
        .status()
        .expect("cc runs");
    assert!(built.success(), "abuse.c builds");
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
