#![allow(clippy::excessive_precision)] // measured inputs: exact binary fractions, in full
//! Expected pixels are Mesa's, measured, not derived: a throwaway C program linked
//! against Debian bookworm's libOSMesa (Mesa 22.3.6, llvmpipe) draws each primitive
//! alone into a cleared 128×128 `OSMESA_RGBA` buffer with a 24-bit depth buffer
//! (`glDepthFunc(GL_ALWAYS)`), `glViewport(0, 0, 128, 128)`,
//! `glOrtho(0, 128, 0, 128, -1, 1)` and `glVertex4f(x·w, y·w, z·w, w)`, then lists every
//! pixel whose colour or depth changed (`glReadPixels`, GL_RGBA/GL_UNSIGNED_BYTE and
//! GL_DEPTH_COMPONENT/GL_UNSIGNED_INT >> 8). The inputs are chosen so that window x, y
//! equal the object x, y exactly; window z is (1 − z)/2 and the last component 1/w. Our
//! colours are compared after llvmpipe's conversion (round half even of c·255 in f32),
//! depths after its Z24 conversion (round half even of z·(2²⁴ − 1)).
use super::*;
use crate::raster::point::rasterize_point_shaded;

/// The measurement's framebuffer (no scissor): the y flip is exact.
pub(crate) const CLIP: ClipRect = ClipRect {
    x0: 0,
    y0: 0,
    x1: 128,
    y1: 128,
};

/// How the measured vertices were submitted.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Prim {
    Lines,
    Strip,
    Loop,
    Points,
}
use Prim::*;

pub(crate) type CoverageCase = (Prim, f32, &'static [(f32, f32)], &'static [(i32, i32)]);
pub(crate) type ColourCase = (
    f32,
    Shading,
    &'static [RasterVertex],
    &'static [(i32, i32, [u8; 4], u32)],
);

pub(crate) const fn vtx(pos: [f32; 4], color: [f32; 4]) -> RasterVertex {
    RasterVertex { pos, color }
}

/// Calls `draw` with a point at each pair of hostile window coordinates (NaN, ±∞, huge,
/// -0, just inside [`CLIP`]) and each hostile size, its depth, colour and 1/w NaN or 0,
/// with a sink that fails for fragments outside [`CLIP`]: the point rasterizers'
/// neither-panic-nor-hang tests.
pub(crate) fn for_each_hostile_point(
    mut draw: impl FnMut(&RasterVertex, f32, &mut dyn FnMut(&Fragment)),
) {
    let odd = [
        f32::NAN,
        f32::INFINITY,
        -f32::MAX,
        1e30,
        3e6,
        -2e6,
        -0.0,
        127.9,
    ];
    let mut inside = |f: &Fragment| assert!(f.x >= 0 && f.x < 128 && f.y >= 0 && f.y < 128);
    for &x in &odd {
        for &y in &odd {
            for size in [f32::NAN, f32::INFINITY, -1.0, 0.0, 1e30, 3.0] {
                draw(
                    &vtx([x, y, f32::NAN, 0.0], [f32::NAN; 4]),
                    size,
                    &mut inside,
                );
            }
        }
    }
}

fn white(&(x, y): &(f32, f32)) -> RasterVertex {
    vtx([x, y, 0.5, 1.0], [1.0; 4])
}

/// Draws `vertices` like glBegin(prim) .. glEnd, keeping the last fragment per pixel.
fn draw(
    prim: Prim,
    size: f32,
    shading: Shading,
    vertices: &[RasterVertex],
) -> Vec<(i32, i32, [u8; 4], u32)> {
    let mut out: Vec<(i32, i32, [u8; 4], u32)> = Vec::new();
    let mut emit = |f: &Fragment| {
        assert!(f.x >= CLIP.x0 && f.x < CLIP.x1 && f.y >= CLIP.y0 && f.y < CLIP.y1);
        let rgba = f
            .color
            .map(|c| (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8);
        let z = (f.z * 16_777_215.0).round_ties_even() as u32;
        out.retain(|p| (p.0, p.1) != (f.x, f.y));
        out.push((f.x, f.y, rgba, z));
    };
    let n = vertices.len();
    let segments: Vec<(usize, usize)> = match prim {
        Lines => (0..n / 2).map(|i| (2 * i, 2 * i + 1)).collect(),
        Strip => (1..n).map(|i| (i - 1, i)).collect(),
        Loop => (1..n).map(|i| (i - 1, i)).chain([(n - 1, 0)]).collect(),
        Points => {
            for v in vertices {
                rasterize_point_shaded(v, size, shading, &CLIP, &mut emit);
            }
            Vec::new()
        }
    };
    for (i, j) in segments {
        rasterize_line_shaded(&vertices[i], &vertices[j], size, shading, &CLIP, &mut emit);
    }
    out.sort_by_key(|p| (p.1, p.0));
    out
}

pub(crate) fn check_coverage(cases: &[CoverageCase]) {
    for &(prim, size, points, expected) in cases {
        let vertices: Vec<RasterVertex> = points.iter().map(white).collect();
        let got: Vec<(i32, i32)> = draw(prim, size, Shading::Smooth, &vertices)
            .iter()
            .map(|p| (p.0, p.1))
            .collect();
        let mut want = expected.to_vec();
        want.sort_by_key(|p| (p.1, p.0));
        assert_eq!(got, want, "{prim:?} size {size} through {points:?}");
    }
}

pub(crate) fn check_colour(cases: &[ColourCase]) {
    for &(size, shading, vertices, expected) in cases {
        let prim = if vertices.len() == 1 { Points } else { Lines };
        let mut want = expected.to_vec();
        want.sort_by_key(|p| (p.1, p.0));
        let got = draw(prim, size, shading, vertices);
        assert_eq!(got, want, "{shading:?} {vertices:?}");
    }
}

/// Mesa-measured coverage of white lines (see the module comment).
#[rustfmt::skip]
const LINE_COVERAGE: &[CoverageCase] = &[
(
    Lines,
    1.0,
    &[(10.5, 10.5), (20.5, 10.5)],
    &[
        (10, 10), (11, 10), (12, 10), (13, 10), (14, 10), (15, 10), (16, 10), (17, 10),
        (18, 10), (19, 10),
    ],
),
(
    Lines,
    1.0,
    &[(20.5, 10.5), (10.5, 10.5)],
    &[
        (11, 10), (12, 10), (13, 10), (14, 10), (15, 10), (16, 10), (17, 10), (18, 10),
        (19, 10), (20, 10),
    ],
),
(
    Lines,
    1.0,
    &[(10.5, 10.5), (10.5, 16.5)],
    &[
        (10, 10), (10, 11), (10, 12), (10, 13), (10, 14), (10, 15),
    ],
),
(
    Lines,
    1.0,
    &[(10.5, 16.5), (10.5, 10.5)],
    &[
        (10, 11), (10, 12), (10, 13), (10, 14), (10, 15), (10, 16),
    ],
),
(
    Lines,
    1.0,
    &[(10.0, 10.0), (16.0, 10.0)],
    &[
        (10, 9), (11, 9), (12, 9), (13, 9), (14, 9), (15, 9),
    ],
),
(
    Lines,
    1.0,
    &[(16.0, 10.0), (10.0, 10.0)],
    &[
        (10, 9), (11, 9), (12, 9), (13, 9), (14, 9), (15, 9),
    ],
),
(
    Lines,
    1.0,
    &[(10.0, 10.0), (10.0, 16.0)],
    &[
        (9, 10), (9, 11), (9, 12), (9, 13), (9, 14), (9, 15),
    ],
),
(
    Lines,
    1.0,
    &[(10.0, 16.0), (10.0, 10.0)],
    &[
        (9, 10), (9, 11), (9, 12), (9, 13), (9, 14), (9, 15),
    ],
),
(
    Lines,
    1.0,
    &[(10.0, 10.0), (15.0, 15.0)],
    &[
        (10, 10), (11, 11), (12, 12), (13, 13), (14, 14),
    ],
),
(
    Lines,
    1.0,
    &[(15.0, 15.0), (10.0, 10.0)],
    &[
        (10, 10), (11, 11), (12, 12), (13, 13), (14, 14),
    ],
),
(
    Lines,
    1.0,
    &[(10.0, 15.0), (15.0, 10.0)],
    &[
        (14, 10), (13, 11), (12, 12), (11, 13), (10, 14),
    ],
),
(
    Lines,
    1.0,
    &[(15.0, 10.0), (10.0, 15.0)],
    &[
        (14, 10), (13, 11), (12, 12), (11, 13), (10, 14),
    ],
),
(
    Lines,
    1.0,
    &[(10.5, 10.5), (15.5, 15.5)],
    &[
        (10, 10), (11, 11), (12, 12), (13, 13), (14, 14),
    ],
),
(
    Lines,
    1.0,
    &[(15.5, 15.5), (10.5, 10.5)],
    &[
        (11, 11), (12, 12), (13, 13), (14, 14), (15, 15),
    ],
),
(
    Lines,
    1.0,
    &[(10.25, 10.75), (17.75, 13.25)],
    &[
        (10, 10), (11, 11), (12, 11), (13, 11), (14, 12), (15, 12), (16, 12), (17, 13),
    ],
),
(
    Lines,
    1.0,
    &[(17.75, 13.25), (10.25, 10.75)],
    &[
        (10, 10), (11, 11), (12, 11), (13, 11), (14, 12), (15, 12), (16, 12), (17, 13),
    ],
),
(
    Lines,
    1.0,
    &[(10.25, 10.25), (12.75, 17.75)],
    &[
        (10, 10), (10, 11), (10, 12), (11, 13), (11, 14), (11, 15), (12, 16), (12, 17),
    ],
),
(
    Lines,
    1.0,
    &[(12.75, 17.75), (10.25, 10.25)],
    &[
        (10, 10), (10, 11), (10, 12), (11, 13), (11, 14), (11, 15), (12, 16), (12, 17),
    ],
),
(
    Lines,
    1.0,
    &[(20.5, 10.5), (13.5, 7.5)],
    &[
        (14, 7), (15, 8), (16, 8), (17, 9), (18, 9), (19, 10), (20, 10),
    ],
),
(
    Lines,
    1.0,
    &[(10.5, 20.5), (7.5, 13.5)],
    &[
        (7, 14), (8, 15), (8, 16), (9, 17), (9, 18), (10, 19), (10, 20),
    ],
),
(
    Lines,
    1.0,
    &[(10.5, 10.5), (11.5, 10.5)],
    &[
        (10, 10),
    ],
),
(
    Lines,
    1.0,
    &[(10.5, 10.5), (10.75, 10.5)],
    &[
    ],
),
(
    Lines,
    1.0,
    &[(10.25, 10.5), (10.75, 10.5)],
    &[
    ],
),
(
    Lines,
    1.0,
    &[(10.1, 10.1), (10.4, 10.3)],
    &[
    ],
),
(
    Lines,
    1.0,
    &[(10.0, 10.5), (11.0, 10.5)],
    &[
        (10, 10),
    ],
),
(
    Lines,
    1.0,
    &[(10.5, 10.5), (10.5, 10.5)],
    &[
    ],
),
(
    Lines,
    1.0,
    &[(10.001953125, 10.5), (14.501953125, 10.501953125)],
    &[
        (10, 10), (11, 10), (12, 10), (13, 10),
    ],
),
(
    Lines,
    1.0,
    &[(3.5, 60.5), (60.5, 3.5)],
    &[
        (59, 4), (58, 5), (57, 6), (56, 7), (55, 8), (54, 9), (53, 10), (52, 11), (51, 12),
        (50, 13), (49, 14), (48, 15), (47, 16), (46, 17), (45, 18), (44, 19), (43, 20),
        (42, 21), (41, 22), (40, 23), (39, 24), (38, 25), (37, 26), (36, 27), (35, 28),
        (34, 29), (33, 30), (32, 31), (31, 32), (30, 33), (29, 34), (28, 35), (27, 36),
        (26, 37), (25, 38), (24, 39), (23, 40), (22, 41), (21, 42), (20, 43), (19, 44),
        (18, 45), (17, 46), (16, 47), (15, 48), (14, 49), (13, 50), (12, 51), (11, 52),
        (10, 53), (9, 54), (8, 55), (7, 56), (6, 57), (5, 58), (4, 59), (3, 60),
    ],
),
(
    Lines,
    2.0,
    &[(10.5, 10.5), (18.5, 12.5)],
    &[
        (10, 10), (11, 10), (12, 10), (13, 10), (10, 11), (11, 11), (12, 11), (13, 11),
        (14, 11), (15, 11), (16, 11), (17, 11), (14, 12), (15, 12), (16, 12), (17, 12),
    ],
),
(
    Lines,
    3.0,
    &[(10.5, 10.5), (12.5, 16.5)],
    &[
        (9, 10), (10, 10), (11, 10), (9, 11), (10, 11), (11, 11), (10, 12), (11, 12),
        (12, 12), (10, 13), (11, 13), (12, 13), (10, 14), (11, 14), (12, 14), (11, 15),
        (12, 15), (13, 15),
    ],
),
(
    Lines,
    2.0,
    &[(10.0, 10.0), (16.0, 10.0)],
    &[
        (10, 9), (11, 9), (12, 9), (13, 9), (14, 9), (15, 9), (10, 10), (11, 10), (12, 10),
        (13, 10), (14, 10), (15, 10),
    ],
),
(
    Lines,
    1.5,
    &[(10.25, 10.25), (16.75, 12.25)],
    &[
        (10, 9), (10, 10), (11, 10), (12, 10), (13, 10), (11, 11), (12, 11), (13, 11),
        (14, 11), (15, 11), (16, 11), (14, 12), (15, 12), (16, 12),
    ],
),
(
    Lines,
    5.0,
    &[(20.0, 20.0), (26.0, 23.0)],
    &[
        (20, 18), (21, 18), (20, 19), (21, 19), (22, 19), (23, 19), (20, 20), (21, 20),
        (22, 20), (23, 20), (24, 20), (25, 20), (20, 21), (21, 21), (22, 21), (23, 21),
        (24, 21), (25, 21), (20, 22), (21, 22), (22, 22), (23, 22), (24, 22), (25, 22),
        (22, 23), (23, 23), (24, 23), (25, 23), (24, 24), (25, 24),
    ],
),
(
    Strip,
    1.0,
    &[(10.5, 10.5), (15.5, 10.5), (15.5, 15.5), (10.5, 15.5), (10.5, 10.5)],
    &[
        (10, 10), (11, 10), (12, 10), (13, 10), (14, 10), (15, 10), (10, 11), (15, 11),
        (10, 12), (15, 12), (10, 13), (15, 13), (10, 14), (15, 14), (10, 15), (11, 15),
        (12, 15), (13, 15), (14, 15), (15, 15),
    ],
),
(
    Strip,
    1.0,
    &[(10.0, 10.0), (14.0, 12.0), (11.0, 17.0), (16.25, 19.75)],
    &[
        (10, 10), (11, 10), (12, 11), (13, 11), (13, 12), (13, 13), (12, 14), (11, 15),
        (11, 16), (11, 17), (12, 17), (13, 18), (14, 18), (15, 19),
    ],
),
(
    Loop,
    1.0,
    &[(10.25, 10.25), (17.75, 11.5), (12.5, 16.75)],
    &[
        (10, 10), (11, 10), (12, 10), (13, 10), (14, 10), (10, 11), (15, 11), (16, 11),
        (17, 11), (11, 12), (16, 12), (11, 13), (15, 13), (11, 14), (14, 14), (12, 15),
        (13, 15), (12, 16),
    ],
),
(
    Loop,
    1.0,
    &[(10.0, 10.0), (15.0, 10.0), (15.0, 15.0), (10.0, 15.0)],
    &[
        (10, 9), (11, 9), (12, 9), (13, 9), (14, 9), (9, 10), (14, 10), (9, 11), (14, 11),
        (9, 12), (14, 12), (9, 13), (14, 13), (9, 14), (10, 14), (11, 14), (12, 14),
        (13, 14), (14, 14),
    ],
),
];

/// Mesa-measured colours and depths: smooth and flat, perspective 1/w. The fifth case
/// shows llvmpipe's perspective path turning a constant 0.5 into 127 on some pixels,
/// which flat shading (sixth) does not.
#[rustfmt::skip]
const LINE_COLOUR: &[ColourCase] = &[
(
    1.0,
    Shading::Smooth,
    &[
        vtx([10.5, 10.5, 0.25, 1.0], [1.0, 0.0, 0.0, 1.0]),
        vtx([18.5, 12.5, 0.75, 1.0], [0.0, 0.5, 1.0, 0.25]),
    ],
    &[
        (10, 10, [255, 0, 0, 255], 4194304), (11, 10, [223, 16, 32, 231], 5242880),
        (12, 11, [191, 32, 64, 207], 6291456), (13, 11, [159, 48, 96, 183], 7340032),
        (14, 11, [128, 64, 128, 159], 8388608), (15, 11, [96, 80, 159, 135], 9437183),
        (16, 12, [64, 96, 191, 112], 10485759), (17, 12, [32, 112, 223, 88], 11534335),
    ],
),
(
    1.0,
    Shading::Smooth,
    &[
        vtx([10.5, 10.5, 0.625, 2.0], [1.0, 0.0, 0.0, 1.0]),
        vtx([12.5, 18.5, 0.125, 0.25], [0.0, 0.5, 1.0, 0.5]),
    ],
    &[
        (10, 10, [255, 0, 0, 255], 10485759), (10, 11, [251, 2, 4, 253], 9437183),
        (10, 12, [245, 5, 10, 250], 8388608), (11, 13, [237, 9, 18, 246], 7340032),
        (11, 14, [227, 14, 28, 241], 6291456), (11, 15, [211, 22, 44, 233], 5242880),
        (11, 16, [185, 35, 70, 220], 4194304), (12, 17, [136, 60, 119, 196], 3145728),
    ],
),
(
    1.0,
    Shading::Smooth,
    &[
        vtx([10.5, 10.5, 0.5, 2.0], [0.5, 0.5, 0.5, 0.5]),
        vtx([18.5, 12.5, 0.5, 0.25], [0.5, 0.5, 0.5, 0.5]),
    ],
    &[
        (10, 10, [128, 128, 128, 128], 8388608), (11, 10, [128, 128, 128, 128], 8388608),
        (12, 11, [128, 128, 128, 128], 8388608), (13, 11, [128, 128, 128, 128], 8388608),
        (14, 11, [128, 128, 128, 128], 8388608), (15, 11, [128, 128, 128, 128], 8388608),
        (16, 12, [128, 128, 128, 128], 8388608), (17, 12, [128, 128, 128, 128], 8388608),
    ],
),
(
    1.0,
    Shading::Flat,
    &[
        vtx([10.5, 10.5, 0.5, 2.0], [1.0, 0.0, 0.0, 1.0]),
        vtx([18.5, 12.5, 0.5, 0.25], [0.0, 0.5, 1.0, 0.5]),
    ],
    &[
        (10, 10, [0, 128, 255, 128], 8388608), (11, 10, [0, 128, 255, 128], 8388608),
        (12, 11, [0, 128, 255, 128], 8388608), (13, 11, [0, 128, 255, 128], 8388608),
        (14, 11, [0, 128, 255, 128], 8388608), (15, 11, [0, 128, 255, 128], 8388608),
        (16, 12, [0, 128, 255, 128], 8388608), (17, 12, [0, 128, 255, 128], 8388608),
    ],
),
(
    1.0,
    Shading::Smooth,
    &[
        vtx([74.75, 61.5, 0.5, 0.125], [0.5, 0.5, 0.5, 0.5]),
        vtx([83.25, 66.25, 0.5, 0.25], [0.5, 0.5, 0.5, 0.5]),
    ],
    &[
        (74, 61, [128, 128, 128, 128], 8388608), (75, 61, [128, 128, 128, 128], 8388608),
        (76, 62, [128, 128, 128, 128], 8388608), (77, 63, [128, 128, 128, 128], 8388608),
        (78, 63, [128, 128, 128, 128], 8388608), (79, 64, [128, 128, 128, 128], 8388608),
        (80, 64, [127, 127, 127, 127], 8388608), (81, 65, [128, 128, 128, 128], 8388608),
        (82, 65, [127, 127, 127, 127], 8388608),
    ],
),
(
    1.0,
    Shading::Flat,
    &[
        vtx([74.75, 61.5, 0.5, 0.125], [0.5, 0.5, 0.5, 0.5]),
        vtx([83.25, 66.25, 0.5, 0.25], [0.5, 0.5, 0.5, 0.5]),
    ],
    &[
        (74, 61, [128, 128, 128, 128], 8388608), (75, 61, [128, 128, 128, 128], 8388608),
        (76, 62, [128, 128, 128, 128], 8388608), (77, 63, [128, 128, 128, 128], 8388608),
        (78, 63, [128, 128, 128, 128], 8388608), (79, 64, [128, 128, 128, 128], 8388608),
        (80, 64, [128, 128, 128, 128], 8388608), (81, 65, [128, 128, 128, 128], 8388608),
        (82, 65, [128, 128, 128, 128], 8388608),
    ],
),
];

#[test]
fn coverage_matches_mesa() {
    check_coverage(LINE_COVERAGE);
}

#[test]
fn colour_and_depth_match_mesa() {
    check_colour(LINE_COLOUR);
}

fn count(a: (f32, f32), b: (f32, f32), width: f32, clip: &ClipRect) -> usize {
    let mut n = 0;
    rasterize_line(&white(&a), &white(&b), width, clip, &mut |_: &Fragment| {
        n += 1
    });
    n
}

#[test]
fn fused_mul_add_is_correctly_rounded() {
    let mut seed = 0x2545_f491_u32;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed
    };
    let specials = [
        0.0,
        -0.0,
        1.0,
        0.5,
        1e-38,
        1e-45,
        3e38,
        f32::INFINITY,
        f32::NAN,
    ];
    for i in 0..200_000 {
        // Random bit patterns (all exponents), and small dyadic values that hit ties.
        let (a, b, c) = if i % 2 == 0 {
            let f = |x: u32| f32::from_bits(x);
            (f(next()), f(next()), f(next()))
        } else {
            let f = |x: u32| (x % 4096) as f32 / 64.0 - 32.0;
            (f(next()), f(next()) / 1024.0, f(next()) * 3.0)
        };
        let want = a.mul_add(b, c);
        let got = fused_mul_add(a, b, c);
        assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()));
    }
    for &a in &specials {
        for &b in &specials {
            for &c in &specials {
                let (want, got) = (a.mul_add(b, c), fused_mul_add(a, b, c));
                assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()));
            }
        }
    }
}

#[test]
fn loop_joints_hit_like_mesa() {
    // Measured in Mesa with additive blending (GL_ONE, GL_ONE) and colour 0.25: this
    // loop lights 80 pixels, each once except (40, 30), where the x-major segment ending
    // at (40.6, 30.1) and the y-major one leaving it both draw the joint pixel.
    let pts = [(20.3, 10.7), (40.6, 30.1), (21.2, 50.5), (3.9, 29.8)];
    let mut hits = std::collections::HashMap::new();
    for i in 0..pts.len() {
        let (a, b) = (white(&pts[i]), white(&pts[(i + 1) % pts.len()]));
        rasterize_line(&a, &b, 1.0, &CLIP, &mut |f: &Fragment| {
            *hits.entry((f.x, f.y)).or_insert(0) += 1;
        });
    }
    assert_eq!(hits.len(), 80);
    for (pixel, n) in hits {
        assert_eq!(n, if pixel == (40, 30) { 2 } else { 1 }, "{pixel:?}");
    }
}

#[test]
fn clip_rect_cuts_without_changing_pixels() {
    let (a, b) = ((5.3, 7.9), (120.2, 99.6));
    let mut full = Vec::new();
    rasterize_line(&white(&a), &white(&b), 3.0, &CLIP, &mut |f: &Fragment| {
        full.push((f.x, f.y))
    });
    let scissor = ClipRect {
        x0: 30,
        y0: 20,
        x1: 70,
        y1: 60,
    };
    let mut cut = Vec::new();
    rasterize_line(
        &white(&a),
        &white(&b),
        3.0,
        &scissor,
        &mut |f: &Fragment| cut.push((f.x, f.y)),
    );
    full.retain(|&(x, y)| (30..70).contains(&x) && (20..60).contains(&y));
    full.sort_unstable();
    cut.sort_unstable();
    assert!(!cut.is_empty());
    assert_eq!(full, cut);
}

#[test]
fn hostile_input_neither_panics_nor_hangs() {
    let odd = [
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::MAX,
        -f32::MAX,
        1e30,
        3e6,
        -2e6,
        0.0,
        -0.0,
        64.5,
    ];
    let clips = [
        CLIP,
        ClipRect {
            x0: i32::MIN,
            y0: i32::MIN,
            x1: i32::MAX,
            y1: i32::MAX,
        },
        ClipRect {
            x0: 5,
            y0: 5,
            x1: 5,
            y1: 9,
        },
    ];
    for clip in &clips {
        for &p in &odd {
            for &q in &odd {
                for width in [1.0, 0.0, -3.0, 1e9, f32::NAN, f32::INFINITY] {
                    let mut n = 0usize;
                    let mut emit = |f: &Fragment| {
                        assert!(f.x >= clip.x0 && f.x < clip.x1);
                        assert!(f.y >= clip.y0 && f.y < clip.y1);
                        n += 1;
                    };
                    let (a, b) = (white(&(p, 64.5)), white(&(10.0, q)));
                    rasterize_line(&a, &b, width, clip, &mut emit);
                    rasterize_line(&white(&(p, q)), &white(&(q, p)), width, clip, &mut emit);
                    assert!(n <= 2 * 128 * 256);
                }
            }
        }
    }
    // Far beyond ±2^21 pixels nothing is drawn; within it, long lines are clipped to the
    // rectangle row by row (not pixel by pixel over their bounding box).
    assert_eq!(count((-3e6, -1e6), (3e6, 1e6), 1.0, &CLIP), 0);
    assert_eq!(count((-2e6, -2e6), (2e6, 2e6), 1.0, &CLIP), 128);
    assert_eq!(count((-2e6, 64.5), (2e6, 64.5), 255.0, &CLIP), 128 * 128);
}
