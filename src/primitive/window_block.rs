//! The window-coordinate pass ([`super::WindowPart::fill`]) [`BLOCK`] vertices at a time,
//! for vertices with no user clip plane to test: outcodes of the view volume,
//! perspective divide and viewport, snapped fixed-point x and y, and the front colour.
//! Every lane runs the very operations the one-vertex path runs, in the same order, so
//! the values are bit for bit the same; the lanes run side by side on vector registers
//! (the AVX2 copy when the CPU has it, see `simd`).

use super::clip::ClipVertex;
use super::ViewportTransform;
use crate::raster::fixed::snap_near;

/// Vertices a block.
const BLOCK: usize = 8;

/// Fills the values of the whole blocks at the start of `vertices` (the outputs are at
/// least as long); returns how many vertices that was (the rest, fewer than a block,
/// are the caller's).
pub fn fill_blocks(
    vertices: &[ClipVertex],
    viewport: &ViewportTransform,
    outcodes: &mut [u16],
    window: &mut [[f32; 4]],
    snapped: &mut [(i64, i64)],
    front: &mut [[f32; 4]],
) -> usize {
    let blocks = vertices.len() / BLOCK;
    let outputs = outcodes
        .chunks_exact_mut(BLOCK)
        .zip(window.chunks_exact_mut(BLOCK))
        .zip(
            snapped
                .chunks_exact_mut(BLOCK)
                .zip(front.chunks_exact_mut(BLOCK)),
        );
    for (vs, ((codes, ws), (ss, fs))) in vertices.chunks_exact(BLOCK).zip(outputs) {
        let out = Out {
            codes: codes.try_into().expect("a block"),
            window: ws.try_into().expect("a block"),
            snapped: ss.try_into().expect("a block"),
            front: fs.try_into().expect("a block"),
        };
        fill_block(vs.try_into().expect("a block"), viewport, out);
    }
    blocks * BLOCK
}

/// One block's outputs.
struct Out<'a> {
    codes: &'a mut [u16; BLOCK],
    window: &'a mut [[f32; 4]; BLOCK],
    snapped: &'a mut [(i64, i64); BLOCK],
    front: &'a mut [[f32; 4]; BLOCK],
}

#[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
fn fill_block(vs: &[ClipVertex; BLOCK], viewport: &ViewportTransform, out: Out) {
    #[cfg(target_arch = "x86_64")]
    if crate::simd::avx2() {
        // SAFETY: simd::avx2() found AVX2 on this CPU, all the copy enables.
        return unsafe { fill_block_avx2(vs, viewport, out) };
    }
    fill_block_here::<false>(vs, viewport, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn fill_block_avx2(vs: &[ClipVertex; BLOCK], viewport: &ViewportTransform, out: Out) {
    fill_block_here::<true>(vs, viewport, out)
}

/// Plain indexed loops over the lanes, so the compiler turns each into vector code.
/// (`!(d >= 0.0)`, not `d < 0.0`: a NaN distance is outside, as `ClipVertex::inside`
/// says.) `AVX2`: compiled inside [`fill_block_avx2`], so the outcodes may use
/// `simd::avx2`.
#[inline(always)]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
fn fill_block_here<const AVX2: bool>(
    vs: &[ClipVertex; BLOCK],
    viewport: &ViewportTransform,
    out: Out,
) {
    let mut pos = [[0.0f32; BLOCK]; 4];
    for (l, v) in vs.iter().enumerate() {
        for (lanes, &value) in pos.iter_mut().zip(&v.pos) {
            lanes[l] = value;
        }
    }
    let [x, y, z, w] = &pos;
    // ClipVertex::view_outcode. (The compiler vectorizes the plain loop across the
    // planes, not the lanes; the AVX2 copy runs the lanes side by side.)
    #[cfg(target_arch = "x86_64")]
    let codes = if AVX2 {
        // SAFETY: AVX2 is true only in the copy `fill_block_avx2` runs, which is called
        // after simd::avx2() found AVX2 on this CPU.
        unsafe { crate::simd::avx2::view_outcodes(x, y, z, w) }
    } else {
        view_outcodes(x, y, z, w)
    };
    #[cfg(not(target_arch = "x86_64"))]
    let codes = view_outcodes(x, y, z, w);
    // ViewportTransform::window for vertices inside the view volume, else zeros.
    let mut window = [[0.0f32; BLOCK]; 4];
    for l in 0..BLOCK {
        let inv_w = 1.0 / w[l];
        let inside = codes[l] == 0;
        for i in 0..3 {
            let value = viewport.transform(i, pos[i][l] * inv_w);
            window[i][l] = if inside { value } else { 0.0 };
        }
        window[3][l] = if inside { inv_w } else { 0.0 };
    }
    // raster::snap of x and y: these are window coordinates of vertices inside the view
    // volume (or 0), so snap_near's.
    let mut snapped = [[0i64; BLOCK]; 2];
    for (s, coord) in snapped.iter_mut().zip(&window) {
        for l in 0..BLOCK {
            s[l] = snap_near(coord[l]);
        }
    }
    for l in 0..BLOCK {
        out.codes[l] = codes[l];
        out.window[l] = [window[0][l], window[1][l], window[2][l], window[3][l]];
        out.snapped[l] = (snapped[0][l], snapped[1][l]);
        out.front[l] = vs[l].colors[0];
    }
}

/// `ClipVertex::view_outcode` of each lane: bit p set when the distance to plane p is
/// not ≥ 0 (NaN is outside).
#[inline(always)]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn view_outcodes(
    x: &[f32; BLOCK],
    y: &[f32; BLOCK],
    z: &[f32; BLOCK],
    w: &[f32; BLOCK],
) -> [u16; BLOCK] {
    let mut codes = [0u16; BLOCK];
    for l in 0..BLOCK {
        let distances = [
            w[l] + x[l],
            w[l] - x[l],
            w[l] + y[l],
            w[l] - y[l],
            w[l] + z[l],
            w[l] - z[l],
        ];
        let mut code = 0u16;
        for (plane, d) in distances.iter().enumerate() {
            code |= u16::from(!(*d >= 0.0)) << plane;
        }
        codes[l] = code;
    }
    codes
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fixed::snap;

    /// The blocks give what one vertex at a time gives, on both copies, for vertices
    /// inside, outside, on the planes and with NaN or infinite coordinates.
    #[test]
    fn blocks_match_one_vertex_at_a_time() {
        let viewport = ViewportTransform::new(3, -7, 1021, 765, 0.0, 1.0);
        let mut seed = 0x9e37_79b9u32;
        let mut next = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.6 - 1.3
        };
        let specials = [f32::NAN, f32::INFINITY, -1.0, 1.0, 0.0, -0.0];
        let vertices: Vec<ClipVertex> = (0..4000)
            .map(|i| {
                let mut p = [next(), next(), next(), 1.0 + next().abs()];
                if i % 13 == 0 {
                    p[i % 3] = specials[i % specials.len()] * p[3];
                }
                if i % 29 == 0 {
                    p[3] = specials[i % specials.len()];
                }
                ClipVertex::unlit(p, [next(), next(), next(), 1.0])
            })
            .collect();
        for baseline in [true, false] {
            crate::simd::force_baseline(baseline);
            let n = vertices.len();
            let (mut codes, mut window) = (vec![0u16; n], vec![[0.0f32; 4]; n]);
            let (mut snapped, mut front) = (vec![(0i64, 0i64); n], vec![[0.0f32; 4]; n]);
            let done = fill_blocks(
                &vertices,
                &viewport,
                &mut codes,
                &mut window,
                &mut snapped,
                &mut front,
            );
            assert_eq!(done, n / BLOCK * BLOCK);
            for (i, v) in vertices[..done].iter().enumerate() {
                let code = v.view_outcode();
                let w = if code == 0 {
                    viewport.window(v)
                } else {
                    [0.0; 4]
                };
                assert_eq!(codes[i], code, "vertex {i} {:?}", v.pos);
                assert_eq!(
                    window[i].map(f32::to_bits),
                    w.map(f32::to_bits),
                    "vertex {i}"
                );
                assert_eq!(snapped[i], (snap(w[0]), snap(w[1])), "vertex {i}");
                assert_eq!(front[i], v.colors[0]);
            }
        }
        crate::simd::force_baseline(false);
    }
}
