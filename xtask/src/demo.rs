//! `cargo xtask demo [out.png]`: renders `c_tests/example_scene.c` on softgl (built
//! against softgl's headers and libraries) and saves it as a PNG, default
//! `target/softgl/example.png`; then renders every `examples/*.c` beside it
//! (`target/softgl/<name>.png`), e.g. the lecture's flat / Gouraud / Phong panels. Each
//! line it prints says what it rendered and where; what the programs print (their
//! `glGetError` at the end) follows, indented.

use std::path::{Path, PathBuf};
use std::process::Command;

pub fn run(root: &Path, lib: &Path, out: Option<&str>) -> Result<(), String> {
    let work = crate::target_dir(root).join("softgl");
    let example = out.map_or_else(|| work.join("example.png"), PathBuf::from);
    render(root, lib, &root.join("c_tests/example_scene.c"), &example)?;
    let examples = std::fs::read_dir(root.join("examples")).map_err(|e| e.to_string())?;
    let mut sources: Vec<PathBuf> = examples
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    sources.sort();
    for source in sources {
        let stem = source.file_stem().unwrap_or_default().to_string_lossy();
        render(root, lib, &source, &work.join(format!("{stem}.png")))?;
    }
    Ok(())
}

/// Builds one OSMesa program against softgl, runs it and converts its PAM to `png`;
/// the program and its PAM are made in a scratch folder and removed, so only the PNGs
/// are left beside one another. Says what was rendered, and what the program printed.
fn render(root: &Path, lib: &Path, source: &Path, png: &Path) -> Result<(), String> {
    let scratch = crate::target_dir(root).join("softgl/demo-build");
    std::fs::create_dir_all(&scratch).map_err(|e| format!("{}: {e}", scratch.display()))?;
    let stem = source.file_stem().unwrap_or_default().to_string_lossy();
    let (exe, pam) = (scratch.join(&*stem), scratch.join(format!("{stem}.pam")));
    crate::run(
        Command::new("cc")
            .args(["-std=c99", "-Wall", "-Werror", "-I"])
            .arg(root.join("include"))
            .arg(source)
            .arg("-L")
            .arg(lib)
            .args(["-lOSMesa", "-lm", "-o"])
            .arg(&exe),
    )?;
    let out = Command::new(&exe)
        .env("LD_LIBRARY_PATH", lib)
        .arg(&pam)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} failed ({}): {}",
            exe.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    read_pam(&pam)?
        .save(png)
        .map_err(|e| format!("{}: {e}", png.display()))?;
    let _ = (std::fs::remove_file(&pam), std::fs::remove_file(&exe));
    let relative = source.strip_prefix(root).unwrap_or(source);
    eprintln!(
        "xtask: rendered {} on softgl: {}",
        relative.display(),
        png.display()
    );
    // The programs end by printing their glGetError (GL_NO_ERROR: all went well).
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        eprintln!("    it printed: {line}");
    }
    Ok(())
}

/// Reads the RGBA PAM (top row first) the C test programs write.
fn read_pam(path: &Path) -> Result<image::RgbaImage, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let end = bytes
        .windows(7)
        .position(|w| w == b"ENDHDR\n")
        .ok_or("PAM header has no ENDHDR")?;
    let header = std::str::from_utf8(&bytes[..end]).map_err(|e| e.to_string())?;
    let field = |key: &str| -> Result<u32, String> {
        header
            .lines()
            .find_map(|l| l.strip_prefix(key)?.trim().parse().ok())
            .ok_or(format!("PAM header lacks {key}"))
    };
    let (w, h) = (field("WIDTH")?, field("HEIGHT")?);
    let data = bytes[end + 7..].to_vec();
    image::RgbaImage::from_raw(w, h, data).ok_or_else(|| "PAM data is short".to_string())
}
