//! `cargo xtask demo [out.png]`: renders `c_tests/example_scene.c` on softgl (built
//! against softgl's headers and libraries) and saves it as a PNG, default
//! `target/softgl/example.png`.

use std::path::{Path, PathBuf};
use std::process::Command;

pub fn run(root: &Path, lib: &Path, out: Option<&str>) -> Result<PathBuf, String> {
    let work = crate::target_dir(root).join("softgl");
    let exe = work.join("example_scene");
    let pam = work.join("example.pam");
    crate::run(
        Command::new("cc")
            .args(["-std=c99", "-Wall", "-Werror", "-I"])
            .arg(root.join("include"))
            .arg(root.join("c_tests/example_scene.c"))
            .arg("-L")
            .arg(lib)
            .args(["-lOSMesa", "-lm", "-o"])
            .arg(&exe),
    )?;
    crate::run(Command::new(&exe).env("LD_LIBRARY_PATH", lib).arg(&pam))?;
    let png = out.map_or_else(|| work.join("example.png"), PathBuf::from);
    let image = read_pam(&pam)?;
    image
        .save(&png)
        .map_err(|e| format!("{}: {e}", png.display()))?;
    eprintln!("xtask: wrote {}", png.display());
    Ok(png)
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
