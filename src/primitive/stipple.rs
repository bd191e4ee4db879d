//! Line stipple as llvmpipe does it: Mesa 22.3's draw module (`draw_pipe_stipple.c`)
//! cuts each stippled line, after clipping and the viewport transform, into the pieces
//! the pattern draws, and the rasterizer then draws every piece as an ordinary line
//! (with the diamond-exit rule and width of `raster::line`).
//!
//! For each segment: the length is `max(|dx|, |dy|)` in window coordinates (non-smooth
//! lines are not "rectangular"), `n = ⌈length⌉`; pixel step i (0 ≤ i < n) is on when bit
//! `((counter + i) / factor) & 15` of the pattern is set. Each run of "on" steps from i0
//! to i1 becomes a line from `t0 = i0 / length` to `t1 = i1 / length` (t1 = 1 for a run
//! reaching the end), its end points interpolated linearly in f32 in llvmpipe's y-down
//! window space — position, depth, 1/w and colour alike (`screen_interp`); an end with
//! t0 = 0 or t1 = 1 keeps the original vertex. Then `counter += n`: whole steps, so a
//! strip's fractional lengths do not carry over (measured: carrying the float length, as
//! later Mesa versions do, put 110 of the `linestipple_patterns` pixels off Mesa 22.3;
//! `n` puts none). The counter restarts at every independent
//! segment of GL_LINES and at the start of each strip or loop (the loop's closing segment
//! continues it), and at each polygon drawn in GL_LINE mode.

use crate::raster::RasterVertex;

/// The stipple state of one primitive being drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stipple {
    factor: i32,
    pattern: u16,
    counter: i32,
}

impl Stipple {
    /// glLineStipple's factor (1..=256) and pattern.
    pub fn new(factor: i32, pattern: u16) -> Self {
        Stipple {
            factor: factor.max(1),
            pattern,
            counter: 0,
        }
    }

    pub fn reset(&mut self) {
        self.counter = 0;
    }

    fn on(&self, step: i32) -> bool {
        let bit = (step.wrapping_div(self.factor)) & 0xF;
        self.pattern & (1 << bit) != 0
    }

    /// Cuts segment a→b (positions in llvmpipe's window, as `raster::line` takes them)
    /// and hands each piece to `draw`.
    pub fn line(
        &mut self,
        a: &RasterVertex,
        b: &RasterVertex,
        mut draw: impl FnMut(&RasterVertex, &RasterVertex, f32, f32),
    ) {
        let (ya, yb) = (a.pos[1], b.pos[1]);
        let length = (a.pos[0] - b.pos[0]).abs().max((ya - yb).abs());
        let steps = if length.is_finite() {
            length.ceil() as i32
        } else {
            0
        };
        let base = self.counter;
        let interp = |t: f32| {
            let lerp = |p: f32, q: f32| p + t * (q - p);
            let y = lerp(ya, yb);
            RasterVertex {
                pos: [
                    lerp(a.pos[0], b.pos[0]),
                    y,
                    lerp(a.pos[2], b.pos[2]),
                    lerp(a.pos[3], b.pos[3]),
                ],
                color: std::array::from_fn(|k| lerp(a.color[k], b.color[k])),
            }
        };
        let mut emit = |t0: f32, t1: f32| {
            let v0 = if t0 > 0.0 { interp(t0) } else { *a };
            let v1 = if t1 < 1.0 { interp(t1) } else { *b };
            draw(&v0, &v1, t0.max(0.0), t1.min(1.0));
        };
        let mut state = false;
        let mut start = 0.0f32;
        for i in 0..steps {
            let on = self.on(base.wrapping_add(i));
            if on != state {
                if state {
                    emit(start / length, i as f32 / length);
                } else {
                    start = i as f32;
                }
                state = on;
            }
        }
        if state && start < length {
            emit(start / length, 1.0);
        }
        self.counter = self.counter.wrapping_add(steps);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vtx(x: f32, y: f32) -> RasterVertex {
        RasterVertex {
            pos: [x, y, 0.5, 1.0],
            color: [1.0, 0.0, 0.0, 1.0],
        }
    }

    fn pieces(stipple: &mut Stipple, a: (f32, f32), b: (f32, f32)) -> Vec<(f32, f32)> {
        let mut out = Vec::new();
        stipple.line(&vtx(a.0, a.1), &vtx(b.0, b.1), |p, q, _, _| {
            out.push((p.pos[0], q.pos[0]))
        });
        out
    }

    #[test]
    fn runs_of_the_pattern_become_pieces() {
        let mut s = Stipple::new(1, 0x0F0F);
        assert_eq!(
            pieces(&mut s, (0.5, 10.5), (16.5, 10.5)),
            [(0.5, 4.5), (8.5, 12.5)]
        );
        // The counter carries on along a strip.
        let mut s = Stipple::new(2, 0x00FF);
        assert_eq!(pieces(&mut s, (0.5, 0.5), (10.5, 0.5)), [(0.5, 10.5)]);
        assert_eq!(pieces(&mut s, (10.5, 0.5), (20.5, 0.5)), [(10.5, 16.5)]);
        s.reset();
        assert_eq!(pieces(&mut s, (0.5, 0.5), (3.5, 0.5)), [(0.5, 3.5)]);
        assert!(pieces(&mut Stipple::new(1, 0), (0.0, 0.0), (9.0, 0.0)).is_empty());
        assert!(pieces(&mut Stipple::new(1, 0xFFFF), (0.0, 0.0), (f32::NAN, 0.0)).is_empty());
    }
}
