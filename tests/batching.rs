//! A huge glBegin/glEnd of independent primitives is drawn in chunks; the image must be
//! the same as drawing each primitive in its own glBegin/glEnd.

use softgl::abi::*;
use softgl::enums::*;

#[path = "support/in_process.rs"]
mod in_process;
use in_process::Current;

const W: i32 = 200;
const H: i32 = 150;

fn render(one_batch: bool) -> Vec<u8> {
    let current = Current::new(W, H, (24, 0), None);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    let mut seed = 7u32;
    let mut next = || {
        seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
        (seed >> 8) as f32 / (1 << 24) as f32 * 2.0 - 1.0
    };
    // 70,000 triangles: more than one chunk of vertices.
    let triangles: Vec<[f32; 9]> = (0..70_000)
        .map(|_| std::array::from_fn(|_| next()))
        .collect();
    if one_batch {
        glBegin(GL_TRIANGLES);
    }
    for t in &triangles {
        if !one_batch {
            glBegin(GL_TRIANGLES);
        }
        for v in t.chunks(3) {
            glNormal3f(v[1], v[2], 1.0);
            glVertex3f(v[0], v[1], v[2] * 0.9);
        }
        if !one_batch {
            glEnd();
        }
    }
    if one_batch {
        glEnd();
    }
    current.read(GL_RGBA, 4)
}

#[test]
fn chunked_batches_draw_like_separate_primitives() {
    let one = render(true);
    assert!(one.iter().any(|&b| b != 0));
    assert!(
        one == render(false),
        "chunked batch differs from separate primitives"
    );
}
