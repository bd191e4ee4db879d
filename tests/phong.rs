//! GL_WIN_phong_shading: `glShadeModel(GL_PHONG_WIN)` lights every fragment from the
//! interpolated eye-space normal and position. Mesa has no Phong shading, so these tests
//! check it against softgl's own per-vertex lighting, where the two must agree (a finely
//! tessellated mesh), and against the analytic lighting equation where Gouraud cannot
//! (a highlight in the middle of one big quad).

use softgl::abi::*;
use softgl::enums::*;
use softgl::winsys::{self, osmesa::ContextAttribs};

const W: i32 = 96;
const H: i32 = 96;

/// Renders `draw` into a fresh 96×96 context and returns its RGBA pixels (bottom row first).
fn render(draw: impl FnOnce()) -> Vec<u8> {
    let attribs = ContextAttribs {
        depth_bits: 24,
        ..Default::default()
    };
    let context = attribs.create().expect("context");
    let mut buffer = vec![0u8; (W * H * 4) as usize];
    context
        .bind(buffer.as_mut_ptr() as usize, GL_UNSIGNED_BYTE, W, H)
        .expect("bound");
    winsys::set_current(Some(context.context.clone()));
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    draw();
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut pixels = vec![0u8; (W * H * 4) as usize];
    // SAFETY: `pixels` holds W×H RGBA bytes, what this read writes with alignment 4.
    unsafe {
        glReadPixels(
            0,
            0,
            W,
            H,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            pixels.as_mut_ptr().cast(),
        )
    };
    winsys::set_current(None);
    pixels
}

/// A white light and a red-ish shiny material at the origin-facing side of a mesh.
fn light_scene(light_position: [f32; 4]) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    // SAFETY: each pointer is to 4 floats, what these parameters read.
    unsafe {
        glLightfv(GL_LIGHT0, GL_POSITION, light_position.as_ptr());
        glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8f32, 0.3, 0.2, 1.0].as_ptr());
        glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0f32, 1.0, 1.0, 1.0].as_ptr());
    }
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
}

/// A sphere of radius 1.5 at z = -5 from `n` × `n` quads, with unit normals.
fn sphere(n: usize) {
    let point = |i: usize, j: usize| {
        let (theta, phi) = (
            std::f32::consts::PI * i as f32 / n as f32,
            2.0 * std::f32::consts::PI * j as f32 / n as f32,
        );
        [
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        ]
    };
    glBegin(GL_QUADS);
    for i in 0..n {
        for j in 0..n {
            for (a, b) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                let p = point(a, b);
                glNormal3f(p[0], p[1], p[2]);
                glVertex3f(1.5 * p[0], 1.5 * p[1], 1.5 * p[2] - 5.0);
            }
        }
    }
    glEnd();
}

/// One quad at z = -3 filling the view, normals all +z.
fn big_quad() {
    glBegin(GL_QUADS);
    glNormal3f(0.0, 0.0, 1.0);
    for (x, y) in [(-2.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)] {
        glVertex3f(x, y, -3.0);
    }
    glEnd();
}

fn pixel(p: &[u8], x: i32, y: i32) -> [u8; 4] {
    let i = ((y * W + x) * 4) as usize;
    [p[i], p[i + 1], p[i + 2], p[i + 3]]
}

/// Pixels whose channels differ by more than `tolerance`.
fn pixels_off(a: &[u8], b: &[u8], tolerance: u8) -> usize {
    a.chunks(4)
        .zip(b.chunks(4))
        .filter(|(p, q)| {
            p.iter()
                .zip(q.iter())
                .any(|(x, y)| x.abs_diff(*y) > tolerance)
        })
        .count()
}

#[test]
fn phong_converges_to_gouraud_on_a_fine_mesh() {
    let shaded = |model| {
        render(|| {
            light_scene([2.0, 2.0, 0.0, 1.0]);
            glShadeModel(model);
            sphere(160);
        })
    };
    let (gouraud, phong) = (shaded(GL_SMOOTH), shaded(GL_PHONG_WIN));
    let lit = gouraud.chunks(4).filter(|p| p[0] > 0).count();
    assert!(lit > 2000, "the sphere covers the view ({lit} lit pixels)");
    let off = pixels_off(&gouraud, &phong, 2);
    assert!(
        off * 200 <= lit,
        "{off} of {lit} pixels differ by more than 2/255"
    );
}

#[test]
fn phong_shows_the_highlight_gouraud_misses() {
    // A positional light 1 unit in front of the quad's centre.
    let shaded = |model| {
        render(|| {
            light_scene([0.0, 0.0, -2.0, 1.0]);
            glShadeModel(model);
            big_quad();
        })
    };
    let (gouraud, phong) = (shaded(GL_SMOOTH), shaded(GL_PHONG_WIN));
    let (g, p) = (pixel(&gouraud, W / 2, H / 2), pixel(&phong, W / 2, H / 2));
    // At the centre n·L = n·H = 1: diffuse 0.8 + specular 1 saturates red; green
    // 0.3 + 1 also saturates (ambient 0.2·0.2 adds on top).
    assert_eq!(p[0], 255, "Phong centre {p:?}");
    assert_eq!(p[1], 255, "Phong centre {p:?}");
    // The corners see the light at a grazing angle, so Gouraud's centre stays dim.
    assert!(g[1] < 128, "Gouraud centre {g:?} should miss the highlight");
}

#[test]
fn phong_without_lighting_is_smooth_shading() {
    let shaded = |model| {
        render(|| {
            glShadeModel(model);
            glBegin(GL_TRIANGLES);
            glColor3f(1.0, 0.0, 0.0);
            glVertex2f(-0.9, -0.9);
            glColor3f(0.0, 1.0, 0.0);
            glVertex2f(0.9, -0.7);
            glColor3f(0.0, 0.0, 1.0);
            glVertex2f(0.1, 0.9);
            glEnd();
        })
    };
    assert_eq!(shaded(GL_SMOOTH), shaded(GL_PHONG_WIN));
}

#[test]
fn phong_state_is_queryable_and_advertised() {
    render(|| {
        glShadeModel(GL_PHONG_WIN);
        glHint(GL_PHONG_HINT_WIN, GL_NICEST);
        let mut values = [0i32; 2];
        // SAFETY: each query writes one GLint.
        unsafe {
            glGetIntegerv(GL_SHADE_MODEL, values.as_mut_ptr());
            glGetIntegerv(GL_PHONG_HINT_WIN, values.as_mut_ptr().add(1));
        }
        assert_eq!(values, [GL_PHONG_WIN as i32, GL_NICEST as i32]);
        // SAFETY: glGetString returns NULL or a static NUL-terminated string.
        let extensions = unsafe { std::ffi::CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
        assert!(extensions
            .to_str()
            .unwrap()
            .contains("GL_WIN_phong_shading"));
    });
}
