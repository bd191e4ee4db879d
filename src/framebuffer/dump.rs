//! Frame dumps: with `SOFTGL_DUMP=<folder>`, every presented frame (glFinish under OSMesa,
//! glXSwapBuffers under GLX) is written as `<folder>/frame-NNNNN.png`, numbered from 1 in
//! presentation order across the process — so a grader can run a program headless and
//! read its frames without a screenshot tool.

use super::Framebuffer;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::OnceLock;

/// The dump folder, read once from the environment (created on first use).
fn folder() -> Option<&'static PathBuf> {
    static FOLDER: OnceLock<Option<PathBuf>> = OnceLock::new();
    FOLDER
        .get_or_init(|| {
            let dir = PathBuf::from(std::env::var_os("SOFTGL_DUMP").filter(|v| !v.is_empty())?);
            match std::fs::create_dir_all(&dir) {
                Ok(()) => Some(dir),
                Err(e) => {
                    eprintln!("softgl: SOFTGL_DUMP: cannot create {}: {e}", dir.display());
                    None
                }
            }
        })
        .as_ref()
}

/// Writes `fb` as the next numbered PNG when SOFTGL_DUMP is set.
pub fn dump_frame(fb: &Framebuffer) {
    static NEXT: AtomicU32 = AtomicU32::new(1);
    let Some(dir) = folder() else { return };
    if fb.width == 0 || fb.height == 0 {
        return;
    }
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let path = dir.join(format!("frame-{n:05}.png"));
    // A multisample window's front buffer resolved, as it is shown.
    let Some(front) = fb.shown() else { return };
    let mut rgba = Vec::with_capacity(fb.width * fb.height * 4);
    for row in front.chunks_exact(fb.width).rev() {
        rgba.extend(row.iter().flatten());
    }
    let saved = image::RgbaImage::from_raw(fb.width as u32, fb.height as u32, rgba)
        .map(|image| image.save(&path));
    if let Some(Err(e)) = saved {
        eprintln!("softgl: SOFTGL_DUMP: cannot write {}: {e}", path.display());
    }
}
