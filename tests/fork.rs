//! A child process forked after softgl started its worker threads has none of them (a
//! fork copies only the calling thread): drawing there must not wait for them. The
//! child draws big batches (transformed ahead and rasterized in bands), reads a pixel
//! and reports by its exit status; a hang fails the test after a timeout. (Mesa's
//! llvmpipe hangs here.)

use softgl::abi::*;
use softgl::enums::*;
use softgl::winsys::{self, osmesa::ContextAttribs};
use std::time::{Duration, Instant};

const W: i32 = 200;
const H: i32 = 150;

/// Many small triangles over the window, in queues big enough to be drawn ahead and
/// rasterized by all threads; returns the colour read back at the centre.
fn draw(red: f32) -> [u8; 4] {
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(red, 0.5, 0.25);
    glBegin(GL_TRIANGLES);
    for i in 0..40_000 {
        let (x, y) = (
            (i % 200) as f32 / 100.0 - 1.0,
            (i / 200) as f32 / 100.0 - 1.0,
        );
        glVertex2f(x, y);
        glVertex2f(x + 0.03, y);
        glVertex2f(x, y + 0.03);
    }
    glEnd();
    let mut pixel = [0u8; 4];
    // SAFETY: one RGBA pixel.
    unsafe {
        glReadPixels(
            W / 2,
            H / 2,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            pixel.as_mut_ptr().cast(),
        )
    };
    pixel
}

#[test]
fn a_forked_child_draws_without_the_parent_s_workers() {
    let context = ContextAttribs::default().create().expect("context");
    let mut buffer = vec![0u8; (W * H * 4) as usize];
    context
        .bind(buffer.as_mut_ptr() as usize, GL_UNSIGNED_BYTE, W, H)
        .expect("bound");
    winsys::set_current(Some(context.context.clone()));
    winsys::with_current(|c| c.renderer.set_threads(2));
    assert_eq!(draw(1.0), [255, 128, 64, 255], "the parent draws");
    // SAFETY: the child only draws through softgl and leaves with _exit (no test
    // harness code, no destructors, no output).
    let child = unsafe { libc::fork() };
    assert!(child >= 0, "fork failed");
    if child == 0 {
        let ok = draw(0.0) == [0, 128, 64, 255] && draw(1.0) == [255, 128, 64, 255];
        // SAFETY: ends the child at once.
        unsafe { libc::_exit(if ok { 0 } else { 1 }) };
    }
    let start = Instant::now();
    let mut status = 0;
    loop {
        // SAFETY: waits for our own child, without blocking.
        let done = unsafe { libc::waitpid(child, &mut status, libc::WNOHANG) };
        if done == child {
            break;
        }
        if start.elapsed() > Duration::from_secs(30) {
            // SAFETY: our own child.
            unsafe { libc::kill(child, libc::SIGKILL) };
            panic!("the forked child hung drawing");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(
        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        "the child drew the wrong pixels (status {status})"
    );
    assert_eq!(draw(0.0), [0, 128, 64, 255], "the parent draws on");
    winsys::set_current(None);
}
