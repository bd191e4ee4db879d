//! Big triangles are rasterized by rows, big batches transformed and lit in chunks and
//! their triangles drawn into bands of rows on several threads, as are the queued
//! triangles of many small batches, and full queues are transformed ahead on a worker
//! thread while the next is recorded; the image must be
//! bit-identical for every thread count (smooth colour, depth, stencil, Phong, lighting,
//! mipmapped textures), and for the baseline and AVX2 copies of the vectorized loops
//! (`softgl::simd`).

use softgl::abi::*;
use softgl::enums::*;

#[path = "support/in_process.rs"]
mod in_process;
use in_process::Current;

const W: i32 = 333;
const H: i32 = 251;

fn render(threads: usize) -> Vec<u8> {
    let current = Current::new(W, H, (24, 8), Some(threads));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    // Overlapping full-window triangles at several depths, smooth colours.
    for i in 0..6 {
        let z = -2.0 - i as f32 * 1.7;
        glBegin(GL_TRIANGLES);
        glColor3f(1.0, 0.1 * i as f32, 0.0);
        glVertex3f(-9.0, -7.0, z);
        glColor3f(0.0, 1.0, 0.2 * i as f32);
        glVertex3f(9.0, -6.0, z - 3.0);
        glColor3f(0.3, 0.0, 1.0);
        glVertex3f(0.5, 8.0, z + 1.0);
        glEnd();
    }
    // A Phong-lit quad across the window.
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_PHONG_WIN);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
    // SAFETY: 4 floats.
    unsafe { glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0f32; 4].as_ptr()) };
    glBegin(GL_QUADS);
    glNormal3f(0.0, 0.0, 1.0);
    for (x, y) in [(-3.0, -2.0), (3.0, -2.0), (3.0, 2.0), (-3.0, 2.0)] {
        glVertex3f(x, y, -1.5);
    }
    glEnd();
    // A lit batch big enough to be transformed and lit on several threads.
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLE_STRIP);
    for i in 0..40_000 {
        let t = i as f32 / 40_000.0;
        let (x, y) = (-3.0 + 6.0 * t, if i % 2 == 0 { -1.9 } else { -1.6 });
        glNormal3f(t - 0.5, 0.3, 1.0);
        glVertex3f(x, y + (t * 40.0).sin() * 0.1, -1.6 - t);
    }
    glEnd();
    // Many small lit triangles in one batch, drawn by all threads at once, each into its
    // bands of rows: some cross the window edges and the near plane (clipped), lit
    // two-sided by a local viewer with a spotlight, the material changing inside the
    // batch (lit 8 vertices at a time where they share it, one at a time elsewhere).
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    // SAFETY: 4 and 3 floats.
    unsafe {
        glLightfv(GL_LIGHT1, GL_POSITION, [1.0f32, 1.0, 1.0, 1.0].as_ptr());
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, [-0.2f32, -0.2, -1.0].as_ptr());
    }
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40.0);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 6.0);
    let mut seed = 7u32;
    let mut next = move || {
        seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
        (seed >> 8) as f32 / 16_777_216.0
    };
    glBegin(GL_TRIANGLES);
    for i in 0..3000 {
        if i % 700 == 0 {
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 5.0 + i as f32 / 50.0);
        }
        let (x, y, z) = (next() * 9.0 - 4.5, next() * 7.0 - 3.5, -0.5 - next() * 6.0);
        glNormal3f(next() - 0.5, next() - 0.5, 1.0);
        glVertex3f(x, y, z);
        glVertex3f(x + 0.3 * next(), y + 0.05, z - 0.2);
        glVertex3f(x + 0.05, y + 0.3 * next(), z + 0.1);
    }
    glEnd();
    // Many short lit strips, one glBegin/glEnd each with the modelview and material
    // changing between them: deferred, queued together and drawn by all threads in
    // bands (renderer::deferred), over each other with the stencil counting.
    for strip in 0..400 {
        glPushMatrix();
        glTranslatef(
            (strip % 20) as f32 * 0.4 - 4.0,
            (strip / 20) as f32 * 0.33 - 3.3,
            0.0,
        );
        glRotatef(strip as f32 * 7.0, 0.2, 0.3, 1.0);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, (strip % 60) as f32);
        glBegin(if strip % 3 == 0 {
            GL_QUAD_STRIP
        } else {
            GL_TRIANGLE_STRIP
        });
        for i in 0..24 {
            let a = i as f32 * 0.3;
            glNormal3f(a.cos(), 0.4, a.sin());
            glVertex3f(a.cos() * 0.5, (i % 2) as f32 * 0.25, -2.5 - a.sin() * 0.5);
        }
        glEnd();
        glPopMatrix();
    }
    // Queues drawn ahead (`renderer::flight`): big queues of small triangles, each ended
    // by a depth-function change while the next is recorded, over the same pixels with
    // the stencil counting; one still in flight, and the last queued, when a scissored
    // clear must see both drawn first.
    for (k, func) in [GL_LEQUAL, GL_ALWAYS, GL_GREATER, GL_LESS]
        .into_iter()
        .enumerate()
    {
        glDepthFunc(func);
        glBegin(GL_TRIANGLES);
        for i in 0..7000 {
            let (x, y) = ((i % 100) as f32 * 0.09 - 4.5, (i / 100) as f32 * 0.1 - 3.5);
            let z = -1.2 - next() * 3.0 - k as f32 * 0.3;
            glNormal3f(next() - 0.5, next() - 0.5, 1.0);
            glVertex3f(x, y, z);
            glVertex3f(x + 0.2, y + 0.02 * k as f32, z);
            glVertex3f(x + 0.05, y + 0.22, z - 0.1);
        }
        glEnd();
    }
    glEnable(GL_SCISSOR_TEST);
    glScissor(60, 40, 90, 70);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glDepthFunc(GL_LESS);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glDisable(GL_LIGHT1);
    // Without stencil, lighting and Phong: the vectorized block path, smooth and flat,
    // depth-tested against what is there.
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_LIGHTING);
    for (i, model) in [GL_SMOOTH, GL_FLAT, GL_SMOOTH].into_iter().enumerate() {
        glShadeModel(model);
        let z = -1.4 - i as f32 * 2.9;
        glBegin(GL_TRIANGLES);
        glColor4f(0.9, 0.2, 0.1 * i as f32, 0.7);
        glVertex3f(-8.0, 6.0, z - 4.0);
        glColor4f(0.1, 0.8, 0.9, 0.2);
        glVertex3f(-7.5, -7.0, z + 1.0);
        glColor4f(0.6, 0.6, 0.0, 1.0);
        glVertex3f(9.0, 0.5, z);
        glEnd();
    }
    // Small triangles of the block path, at most 8 pixels wide (one masked block per
    // row), some tall and thin, some over the window's right and top edges.
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for i in 0..2000 {
        let (x, y) = ((i % 50) as f32 * 0.19 - 4.6, (i / 50) as f32 * 0.19 - 3.6);
        let tall = if i % 7 == 0 { 2.5 } else { 0.1 };
        glColor3f((i % 5) as f32 * 0.2, 0.5, (i % 3) as f32 * 0.3);
        glVertex3f(x * 0.5, y * 0.5, -1.1 - (i % 11) as f32 * 0.01);
        glColor3f(0.1, (i % 4) as f32 * 0.25, 0.9);
        glVertex3f(x * 0.5 + 0.03, y * 0.5 + 0.01, -1.15);
        glVertex3f(x * 0.5 + 0.01, y * 0.5 + tall * 0.5, -1.05);
    }
    glEnd();
    // Textured, mipmapped (LOD per 2x2 quad): one big triangle split by rows, and a big
    // batch of small triangles drawn by all threads in bands.
    let mut texels = vec![0u8; 32 * 32 * 4];
    for (i, t) in texels.chunks_exact_mut(4).enumerate() {
        let (x, y) = (i % 32, i / 32);
        let on = ((x / 4) + (y / 4)) % 2 == 0;
        t.copy_from_slice(&[if on { 230 } else { 20 }, (x * 8) as u8, (y * 8) as u8, 255]);
    }
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_LINEAR_MIPMAP_LINEAR as i32,
    );
    for level in 0..6 {
        let size = 32 >> level;
        // SAFETY: size×size RGBA bytes (level 0's texels, the first rows, serve as each
        // level's image).
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                level,
                GL_RGBA as i32,
                size,
                size,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                texels.as_ptr().cast(),
            )
        };
    }
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.0, 0.0);
    glVertex3f(-9.0, -7.0, -3.0);
    glTexCoord2f(9.0, 0.5);
    glVertex3f(9.0, -6.0, -12.0);
    glTexCoord2f(1.0, 7.0);
    glVertex3f(-1.0, 8.0, -4.0);
    glEnd();
    glBegin(GL_TRIANGLES);
    for i in 0..1200 {
        let (x, y) = ((i % 40) as f32 * 0.15 - 3.0, (i / 40) as f32 * 0.15 - 2.2);
        glTexCoord2f(x, y);
        glVertex3f(x, y, -2.0 - x * 0.3);
        glTexCoord2f(x + 0.7, y);
        glVertex3f(x + 0.14, y, -2.0);
        glTexCoord2f(x, y + 0.9);
        glVertex3f(x, y + 0.14, -2.1);
    }
    glEnd();
    glDisable(GL_TEXTURE_2D);
    let mut pixels = current.read(GL_RGBA, 4);
    pixels.extend(current.read(GL_STENCIL_INDEX, 1));
    pixels
}

#[test]
fn images_are_identical_for_every_thread_count() {
    let one = render(1);
    assert!(one.iter().any(|&b| b != 0), "something was drawn");
    for threads in [2, 3, 8] {
        assert!(render(threads) == one, "{threads} threads differ from 1");
    }
    // The baseline (SSE2) copies of the vectorized loops give the same bytes as the
    // AVX2 ones (when the CPU has AVX2; otherwise both runs are baseline).
    softgl::simd::force_baseline(true);
    let baseline = render(2);
    softgl::simd::force_baseline(false);
    assert!(baseline == one, "the baseline SIMD path differs");
}

/// A big batch of small triangles into a 4-sample framebuffer object, resolved by
/// glBlitFramebuffer and read back: the samples lie off the pixel centres, so a
/// triangle's bands are the rows it touches rather than those whose centres it holds.
fn render_multisampled(threads: usize) -> Vec<u8> {
    let current = Current::new(W, H, (24, 0), Some(threads));
    let (mut fbo, mut buffers) = (0, [0u32; 2]);
    // SAFETY: one and two names.
    unsafe {
        glGenFramebuffers(1, &mut fbo);
        glGenRenderbuffers(2, buffers.as_mut_ptr());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    for (buffer, (format, attachment)) in buffers.into_iter().zip([
        (GL_RGBA8, GL_COLOR_ATTACHMENT0),
        (GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT),
    ]) {
        glBindRenderbuffer(GL_RENDERBUFFER, buffer);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, format, W, H);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, buffer);
    }
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    glBegin(GL_TRIANGLES);
    // Slivers a few tenths of a pixel tall at every height, straddling rows and pixel
    // centres, many enough to be drawn in bands.
    for i in 0..2000 {
        let (x, y) = ((i * 37 % W) as f32, (i % (H * 4)) as f32 * 0.25 + 0.1);
        glColor3f((i % 5) as f32 * 0.2, 0.5, (i % 3) as f32 * 0.3);
        glVertex3f(x, y, (i % 7) as f32 * 0.1);
        glVertex3f(x + 9.5, y + 0.15, 0.0);
        glVertex3f(x + 4.0, y + 0.35, -0.2);
    }
    glEnd();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    current.read(GL_RGBA, 4)
}

#[test]
fn multisampled_images_are_identical_for_every_thread_count() {
    let one = render_multisampled(1);
    assert!(one.iter().any(|&b| b != 0), "something was drawn");
    for threads in [2, 5, 16] {
        assert!(
            render_multisampled(threads) == one,
            "{threads} threads differ from 1"
        );
    }
}
