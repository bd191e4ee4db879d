//! The pixels module against Mesa 22.3: every case of `testdata/mesa_readpixels.txt`
//! (error codes, conversions of all 256 values per channel, layouts, byte swapping,
//! clipping), hand-written cases for what Mesa cannot show (GL_BITMAP) and a fuzz test
//! that no input panics.

use super::*;

const DATA: &str = include_str!("testdata/mesa_readpixels.txt");
const SIDE: usize = 16;
const MEMORY: usize = 1 << 16;

fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The framebuffer the Mesa cases were read from (see the data file's header).
struct Scene {
    color: Vec<[u8; 4]>,
    stencil: Vec<u8>,
    depth24: Vec<u32>,
    depth16: Vec<u32>,
}

impl Scene {
    fn load() -> Scene {
        let depth = |tag: &str| -> Vec<u32> {
            let line = DATA
                .lines()
                .find(|l| l.starts_with(tag))
                .expect("depth line");
            line.split_whitespace()
                .skip(1)
                .map(|v| v.parse().unwrap())
                .collect()
        };
        let i = 0..(SIDE * SIDE) as u32;
        Scene {
            color: i
                .clone()
                .map(|i| [i, 7 * i + 3, 97 * i + 50, 45 * i + 200].map(|c| c as u8))
                .collect(),
            stencil: i.map(|i| (53 * i + 1) as u8).collect(),
            depth24: depth("DEPTH24"),
            depth16: depth("DEPTH16"),
        }
    }

    fn source(&self, context: &str) -> ReadSource<'_> {
        match context {
            "nods" => ReadSource {
                width: 4,
                height: 4,
                color: &self.color[..16],
                depth: None,
                stencil: None,
                texture_depth: false,
            },
            "z16" => ReadSource {
                width: SIDE,
                height: SIDE,
                color: &self.color,
                depth: Some((&self.depth16, 16)),
                stencil: None,
                texture_depth: false,
            },
            _ => ReadSource {
                width: SIDE,
                height: SIDE,
                color: &self.color,
                depth: Some((&self.depth24, 24)),
                stencil: Some(&self.stencil),
                texture_depth: false,
            },
        }
    }
}

/// One glReadPixels call: arguments and pixel store.
#[derive(Clone, Copy, Debug)]
struct Call {
    format: u32,
    ty: u32,
    store: PixelStore,
    x: i32,
    y: i32,
    w: i32,
    h: i32,
}

/// Runs `call` like the C program did: twice, into memory filled with 0xA5 and with
/// 0x5A, and renders the result the same way ("__" for untouched bytes).
fn run(call: &Call, src: &ReadSource) -> (u32, String) {
    let pass = |fill: u8| {
        let mut mem = vec![fill; MEMORY];
        let r = pack(
            [call.x, call.y, call.w, call.h],
            (call.format, call.ty),
            &call.store,
            src,
            &mut mem,
        );
        (r, mem)
    };
    let (r1, m1) = pass(0xA5);
    let (r2, m2) = pass(0x5A);
    assert_eq!(r1, r2);
    let code = r1.err().map_or(0, |e| e.code());
    let Some(last) = (0..MEMORY).rev().find(|&i| m1[i] == m2[i]) else {
        return (code, String::new());
    };
    let text = (0..=last)
        .map(|i| {
            if m1[i] == m2[i] {
                format!("{:02x}", m1[i])
            } else {
                "__".to_string()
            }
        })
        .collect();
    (code, text)
}

fn parse_int(s: &str) -> i64 {
    match s.strip_prefix("0x") {
        Some(hex) => i64::from_str_radix(hex, 16).unwrap(),
        None => s.parse().unwrap(),
    }
}

#[test]
fn matches_mesa() {
    let scene = Scene::load();
    let mut checked = 0;
    let mut failures = Vec::new();
    for line in DATA.lines().filter(|l| l.starts_with("CASE ")) {
        let f: Vec<&str> = line.split_whitespace().collect();
        let n: Vec<i64> = f[2..15].iter().map(|s| parse_int(s)).collect();
        let call = Call {
            format: n[0] as u32,
            ty: n[1] as u32,
            store: PixelStore {
                swap_bytes: n[2] != 0,
                lsb_first: n[3] != 0,
                row_length: n[4] as i32,
                skip_rows: n[5] as i32,
                skip_pixels: n[6] as i32,
                alignment: n[7] as i32,
                ..PixelStore::default()
            },
            x: n[8] as i32,
            y: n[9] as i32,
            w: n[10] as i32,
            h: n[11] as i32,
        };
        let want_code = n[12] as u32;
        let src = scene.source(f[1]);
        let (code, text) = run(&call, &src);
        let ok = code == want_code
            && match f[15] {
                "-" => text.is_empty(),
                r if r.starts_with('#') => {
                    r == format!("#{}:{:016x}", text.len() / 2, fnv1a(&text))
                }
                r => r == text,
            };
        if !ok {
            failures.push(format!("{line}\n   softgl: {code:#x} {text}"));
        }
        // A region inside the framebuffer ends exactly at packed_size.
        let inside = call.x >= 0
            && call.y >= 0
            && i64::from(call.x + call.w) <= src.width as i64
            && i64::from(call.y + call.h) <= src.height as i64;
        if code == 0 && inside {
            let size = packed_size(call.w, call.h, call.format, call.ty, &call.store, &src);
            assert_eq!(size, Ok(text.len() / 2), "{line}");
        }
        checked += 1;
    }
    assert!(checked > 500, "only {checked} cases");
    assert!(
        failures.is_empty(),
        "{} of {checked} cases differ from Mesa:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

fn simple(w: usize, h: usize, color: &[[u8; 4]]) -> ReadSource<'_> {
    ReadSource {
        width: w,
        height: h,
        color,
        depth: None,
        stencil: None,
        texture_depth: false,
    }
}

#[test]
fn rgba_ubyte_is_a_copy_and_rows_are_bottom_first() {
    let color: Vec<[u8; 4]> = (0..6u8).map(|i| [i, i + 10, i + 20, i + 30]).collect();
    let src = simple(3, 2, &color);
    let store = PixelStore::default();
    let mut out = vec![0u8; 24];
    pack(
        [0, 0, 3, 2],
        (gl::RGBA, gl::UNSIGNED_BYTE),
        &store,
        &src,
        &mut out,
    )
    .unwrap();
    assert_eq!(out, color.as_flattened());
    // One row of 3 RGB pixels is 9 bytes, padded to 12 at alignment 4.
    assert_eq!(
        packed_size(3, 2, gl::RGB, gl::UNSIGNED_BYTE, &store, &src),
        Ok(21)
    );
}

/// Spot values of the rules Mesa's numbers confirmed (the full tables are in the data).
#[test]
fn conversion_spot_values() {
    let color = [[255, 128, 1, 0]];
    let src = simple(1, 1, &color);
    let store = PixelStore::default();
    let read = |format, ty, n| {
        let mut out = vec![0u8; n];
        pack([0, 0, 1, 1], (format, ty), &store, &src, &mut out).unwrap();
        out
    };
    assert_eq!(read(gl::RGBA, gl::BYTE, 4), [127, 64, 0, 0]);
    let short = read(gl::RGB, gl::SHORT, 6);
    assert_eq!(
        short,
        [32767i16, 16448, 128].map(i16::to_ne_bytes).as_flattened()
    );
    let uint = read(gl::RED, gl::UNSIGNED_INT, 4);
    assert_eq!(uint, u32::MAX.to_ne_bytes());
    // L = 255 + 128 + 1 saturates; at 32 bits Mesa's conversion wraps to 0.
    assert_eq!(read(gl::LUMINANCE, gl::UNSIGNED_BYTE, 1), [255]);
    assert_eq!(read(gl::LUMINANCE, gl::UNSIGNED_INT, 4), [0; 4]);
    assert_eq!(read(gl::LUMINANCE, gl::INT, 4), i32::MIN.to_ne_bytes());
    // 5_6_5: 255 -> 31, 128 -> 32 (of 63), 1 -> 0.
    let rgb565 = read(gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 2);
    assert_eq!(rgb565, (31u16 << 11 | 32 << 5).to_ne_bytes());

    let z = [8_388_608u32];
    let stencil = [160u8];
    let src = ReadSource {
        width: 1,
        height: 1,
        color: &color,
        depth: Some((&z, 24)),
        stencil: Some(&stencil),
        texture_depth: false,
    };
    let read = |format, ty, store: &PixelStore, n| {
        let mut out = vec![0u8; n];
        pack([0, 0, 1, 1], (format, ty), store, &src, &mut out).unwrap();
        out
    };
    let depth = |ty, n| read(gl::DEPTH_COMPONENT, ty, &store, n);
    assert_eq!(depth(gl::UNSIGNED_INT, 4), 0x8000_0080u32.to_ne_bytes());
    assert_eq!(depth(gl::UNSIGNED_SHORT, 2), 32768u16.to_ne_bytes());
    assert_eq!(depth(gl::UNSIGNED_BYTE, 1), [127]);
    assert_eq!(depth(gl::BYTE, 1), [63]);
    assert_eq!(depth(gl::INT, 4), 1_073_741_951i32.to_ne_bytes());
    let swapped = PixelStore {
        swap_bytes: true,
        ..store
    };
    let big_endian = read(gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, &swapped, 4);
    assert_eq!(big_endian, 2_147_483_903u32.to_be_bytes());
    assert_eq!(read(gl::STENCIL_INDEX, gl::BYTE, &store, 1), [32]);
}

#[test]
fn bitmap_follows_the_spec() {
    let color = [[0u8; 4]; 12];
    let stencil = [1, 0, 1, 1, 0, 0, 0, 9, 1, 0, 0, 1];
    let src = ReadSource {
        width: 12,
        height: 1,
        color: &color,
        depth: None,
        stencil: Some(&stencil),
        texture_depth: false,
    };
    let read = |x, w, store: &PixelStore, fill: u8| {
        let size = packed_size(w, 1, gl::STENCIL_INDEX, gl::BITMAP, store, &src).unwrap();
        let mut out = vec![fill; size];
        pack(
            [x, 0, w, 1],
            (gl::STENCIL_INDEX, gl::BITMAP),
            store,
            &src,
            &mut out,
        )
        .unwrap();
        out
    };
    let store = PixelStore::default();
    assert_eq!(read(0, 12, &store, 0), [0b1011_0001, 0b1001_0000]);
    // Bits past the image keep their value.
    assert_eq!(read(0, 12, &store, 0xff), [0b1011_0001, 0b1001_1111]);
    let lsb = PixelStore {
        lsb_first: true,
        ..store
    };
    assert_eq!(read(0, 12, &lsb, 0), [0b1000_1101, 0b0000_1001]);
    // skip_pixels = 3 starts at bit 3 (MSB first); 12 bits end in the second byte.
    let skip = PixelStore {
        skip_pixels: 3,
        ..store
    };
    assert_eq!(read(0, 12, &skip, 0), [0b0001_0110, 0b0011_0010]);
    // Left clipping: window pixels -2 and -1 are outside, bits 0 and 1 untouched.
    assert_eq!(read(-2, 6, &store, 0xff), [0b1110_1111]);
}

#[test]
fn errors_in_mesa_order() {
    let color = [[0u8; 4]];
    let src = simple(1, 1, &color);
    let store = PixelStore::default();
    let size = |w, h, f, t| packed_size(w, h, f, t, &store, &src).map_err(|e| e.code());
    assert_eq!(size(-1, 1, 0x1234, 0x4321), Err(gl::INVALID_VALUE));
    assert_eq!(
        size(1, 1, gl::DEPTH_COMPONENT, 0x4321),
        Err(gl::INVALID_OPERATION)
    );
    assert_eq!(
        size(1, 1, gl::STENCIL_INDEX, gl::FLOAT),
        Err(gl::INVALID_OPERATION)
    );
    assert_eq!(size(0, 0, gl::RGBA, gl::FLOAT), Ok(0));
    let mut small = [0u8; 3];
    let e = pack(
        [0, 0, 1, 1],
        (gl::RGBA, gl::UNSIGNED_BYTE),
        &store,
        &src,
        &mut small,
    );
    assert_eq!(e.map_err(|e| e.code()), Err(gl::INVALID_OPERATION));
    let short = simple(2, 2, &color);
    let mut out = [0u8; 16];
    let e = pack(
        [0, 0, 1, 1],
        (gl::RGBA, gl::UNSIGNED_BYTE),
        &store,
        &short,
        &mut out,
    );
    assert_eq!(e.map_err(|e| e.code()), Err(gl::INVALID_OPERATION));
}

/// xorshift64*: deterministic, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[(self.next() % items.len() as u64) as usize]
    }
    fn small(&mut self) -> i32 {
        (self.next() % 40) as i32 - 12
    }
}

#[test]
fn fuzz_never_panics_and_stays_in_bounds() {
    const FORMATS: [u32; 14] = [
        gl::RGBA,
        gl::RGB,
        gl::BGRA,
        gl::BGR,
        gl::RED,
        gl::GREEN,
        gl::BLUE,
        gl::ALPHA,
        gl::LUMINANCE,
        gl::LUMINANCE_ALPHA,
        gl::DEPTH_COMPONENT,
        gl::STENCIL_INDEX,
        gl::COLOR_INDEX,
        0,
    ];
    const TYPES: [u32; 21] = [
        gl::UNSIGNED_BYTE,
        gl::BYTE,
        gl::UNSIGNED_SHORT,
        gl::SHORT,
        gl::UNSIGNED_INT,
        gl::INT,
        gl::FLOAT,
        gl::BITMAP,
        gl::UNSIGNED_BYTE_3_3_2,
        gl::UNSIGNED_BYTE_2_3_3_REV,
        gl::UNSIGNED_SHORT_5_6_5,
        gl::UNSIGNED_SHORT_5_6_5_REV,
        gl::UNSIGNED_SHORT_4_4_4_4,
        gl::UNSIGNED_SHORT_4_4_4_4_REV,
        gl::UNSIGNED_SHORT_5_5_5_1,
        gl::UNSIGNED_SHORT_1_5_5_5_REV,
        gl::UNSIGNED_INT_8_8_8_8,
        gl::UNSIGNED_INT_8_8_8_8_REV,
        gl::UNSIGNED_INT_10_10_10_2,
        gl::UNSIGNED_INT_2_10_10_10_REV,
        0xffff_ffff,
    ];
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let color: Vec<[u8; 4]> = (0..64)
        .map(|_| rng.next().to_ne_bytes()[..4].try_into().unwrap())
        .collect();
    let depth: Vec<u32> = (0..64).map(|_| rng.next() as u32).collect();
    let stencil: Vec<u8> = (0..64).map(|_| rng.next() as u8).collect();
    let extremes = [i32::MIN, -1, 0, 1, i32::MAX];
    for round in 0..20_000 {
        let (w, h) = (rng.pick(&[0, 1, 3, 8]), rng.pick(&[0, 1, 5, 8]));
        let bits = rng.pick(&[0, 1, 16, 24, 32, 33]);
        let src = ReadSource {
            width: w,
            height: h,
            color: &color[..rng.pick(&[0, w * h, 64])],
            depth: rng.pick(&[true, false]).then_some((&depth[..w * h], bits)),
            stencil: rng.pick(&[true, false]).then_some(&stencil[..w * h]),
            texture_depth: false,
        };
        let weird = round % 10 == 0;
        let param = |rng: &mut Rng| {
            if weird {
                rng.pick(&extremes)
            } else {
                rng.small().max(0)
            }
        };
        let store = PixelStore {
            swap_bytes: rng.pick(&[true, false]),
            lsb_first: rng.pick(&[true, false]),
            row_length: param(&mut rng),
            skip_rows: param(&mut rng),
            skip_pixels: param(&mut rng),
            alignment: if weird {
                param(&mut rng)
            } else {
                rng.pick(&[1, 2, 4, 8])
            },
            image_height: 0,
            skip_images: 0,
        };
        let (x, y) = (rng.small(), rng.small());
        let (rw, rh) = if weird {
            (rng.pick(&extremes), rng.pick(&extremes))
        } else {
            (rng.small(), rng.small())
        };
        let (format, ty) = (rng.pick(&FORMATS), rng.pick(&TYPES));
        let size = packed_size(rw, rh, format, ty, &store, &src);
        let len = match size {
            Ok(s) if s <= 1 << 20 => s + (rng.next() % 3) as usize,
            _ => 64,
        };
        let mut mem = vec![0xA5u8; len + 16];
        let r = pack([x, y, rw, rh], (format, ty), &store, &src, &mut mem[..len]);
        if r.is_ok() {
            assert!(size.is_ok_and(|s| s <= len));
        }
        assert!(
            mem[len..].iter().all(|&b| b == 0xA5),
            "wrote past the slice"
        );
    }
}

#[test]
fn float_colour_source_converts_per_type() {
    use super::pack::pack_float_color;
    let color = [[0u8; 4]; 2];
    let floats = [[-0.25, 0.5, 1.7, 0.2], [0.998, 0.0, 0.5, 1.0]];
    let src = simple(2, 1, &color);
    let store = PixelStore::default();
    let mut f = [0u8; 32];
    pack_float_color(
        [0, 0, 2, 1],
        (gl::RGBA, gl::FLOAT),
        &store,
        &src,
        &floats,
        &mut f,
    )
    .unwrap();
    let read: Vec<f32> = f
        .chunks_exact(4)
        .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    // GL_FLOAT keeps the values as they are, out of [0, 1] too.
    assert_eq!(read, [-0.25, 0.5, 1.7, 0.2, 0.998, 0.0, 0.5, 1.0]);
    let mut b = [0u8; 8];
    pack_float_color(
        [0, 0, 2, 1],
        (gl::RGBA, gl::UNSIGNED_BYTE),
        &store,
        &src,
        &floats,
        &mut b,
    )
    .unwrap();
    // Clamped, then rounded half to even (0.5 · 255 = 127.5 → 128).
    assert_eq!(b, [0, 128, 255, 51, 254, 0, 128, 255]);
    let mut l = [0u8; 2];
    let lum = PixelStore {
        alignment: 1,
        ..PixelStore::default()
    };
    pack_float_color(
        [0, 0, 2, 1],
        (gl::LUMINANCE, gl::UNSIGNED_BYTE),
        &lum,
        &src,
        &floats,
        &mut l,
    )
    .unwrap();
    assert_eq!(l, [255, 255]);
    assert!(pack_float_color(
        [0, 0, 2, 1],
        (gl::RGBA, gl::FLOAT),
        &store,
        &src,
        &floats[..1],
        &mut f
    )
    .is_err());
}
