//! SOFTGL_DUMP: each glFinish under OSMesa writes the next numbered PNG, top row first.

use softgl::abi::*;
use softgl::enums::*;
use softgl::winsys::{self, osmesa::ContextAttribs};

#[test]
fn each_finish_writes_a_numbered_png() {
    let dir = std::env::temp_dir().join(format!("softgl-dump-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // Set before the first frame: the folder is read once per process.
    std::env::set_var("SOFTGL_DUMP", &dir);
    let context = ContextAttribs::default().create().expect("context");
    let mut buffer = vec![0u8; 8 * 4 * 4];
    context
        .bind(buffer.as_mut_ptr() as usize, GL_UNSIGNED_BYTE, 8, 4)
        .expect("bound");
    winsys::set_current(Some(context.context.clone()));
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    // A green bottom row: in the PNG it must be the last row.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 8, 1);
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    glFlush(); // not a presentation for dumps
    glFinish();
    winsys::set_current(None);
    let first = image::open(dir.join("frame-00001.png"))
        .expect("frame 1")
        .to_rgba8();
    assert!(dir.join("frame-00002.png").exists());
    assert!(!dir.join("frame-00003.png").exists());
    assert_eq!(first.dimensions(), (8, 4));
    assert_eq!(first.get_pixel(0, 0).0, [255, 0, 0, 255]);
    assert_eq!(first.get_pixel(0, 3).0, [0, 255, 0, 255]);
    let _ = std::fs::remove_dir_all(&dir);
}
