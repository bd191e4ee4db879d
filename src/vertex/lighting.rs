//! Fixed-function lighting, OpenGL 2.1 §2.14.1 in eye space, with Mesa's choices where the
//! spec is silent (DESIGN.md): a spotlight lights a point only when the cosine to its axis
//! is strictly above cos(cutoff); no specular term when n·L ≤ 0; the local viewer's half
//! vector is normalize(L̂ + normalize(−P)), the infinite viewer's normalize(L̂ + (0,0,1));
//! attenuation only for positional lights. Colours clamp to [0, 1] after the sum.

use crate::numeric::{powf, powf_lanes};
use crate::primitive::clip::LitColor;
use glam::{Vec3, Vec4};

pub const MAX_LIGHTS: usize = 8;

/// One light source, with position and spot direction already in eye coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub position: [f32; 4],
    pub spot_direction: [f32; 3],
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    /// Constant, linear and quadratic attenuation.
    pub attenuation: [f32; 3],
}

impl Light {
    /// The spec's defaults; GL_LIGHT0 is white where the others are black.
    pub fn default_for(index: usize) -> Self {
        let white_for_light0 = if index == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        Light {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: white_for_light0,
            specular: white_for_light0,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// One face's material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}

/// glLightModel state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: [f32; 4],
    pub local_viewer: bool,
    pub two_side: bool,
    /// GL_SEPARATE_SPECULAR_COLOR: specular goes to the secondary colour.
    pub separate_specular: bool,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            separate_specular: false,
        }
    }
}

/// What lighting one batch needs: the enabled lights, precomputed once.
#[derive(Clone, Debug)]
pub struct LightSetup {
    lights: Vec<PreparedLight>,
    pub model: LightModel,
}

#[derive(Clone, Copy, Debug)]
struct PreparedLight {
    light: Light,
    position: Vec4,
    spot_axis: Vec3,
    cos_cutoff: f32,
    /// What does not depend on the vertex for a directional light (w = 0).
    directional: Option<Directional>,
    /// Whether the attenuation is not the default (1, 0, 0) for a positional light.
    attenuated: bool,
}

/// A directional light's direction, spot factor and (for the infinite viewer) half
/// vector: the same for every vertex, so computed once, with the very operations
/// [`LightSetup::shade`] would do per vertex.
#[derive(Clone, Copy, Debug)]
struct Directional {
    to_light: Vec3,
    /// attenuation (1) × spot.
    factor: f32,
    /// normalize(L̂ + (0, 0, 1)), when the viewer is infinite.
    half: Option<Vec3>,
}

fn v3(c: [f32; 4]) -> Vec3 {
    Vec3::new(c[0], c[1], c[2])
}

impl PreparedLight {
    /// The spot factor for direction `to_light` (1 without a spot cutoff).
    #[inline]
    fn spot(&self, to_light: Vec3) -> f32 {
        let l = &self.light;
        if l.spot_cutoff == 180.0 {
            1.0
        } else {
            let cosine = (-to_light).dot(self.spot_axis);
            if cosine > self.cos_cutoff {
                powf(cosine.max(0.0), l.spot_exponent)
            } else {
                0.0
            }
        }
    }
}

impl LightSetup {
    pub fn new(
        lights: &[Light; MAX_LIGHTS],
        enabled: impl Fn(usize) -> bool,
        model: LightModel,
    ) -> Self {
        let lights = (0..MAX_LIGHTS)
            .filter(|&i| enabled(i))
            .map(|i| {
                let light = lights[i];
                let position = Vec4::from_array(light.position);
                let mut prepared = PreparedLight {
                    light,
                    position,
                    spot_axis: Vec3::from_array(light.spot_direction).normalize_or_zero(),
                    // In f64 and clamped at 0, as Mesa stores _CosCutoff: at a 90°
                    // cutoff a point exactly 90° off the axis stays dark (f32 gives
                    // -4.4e-8 and would light it).
                    cos_cutoff: ((light.spot_cutoff as f64).to_radians().cos() as f32).max(0.0),
                    directional: None,
                    attenuated: position.w != 0.0 && light.attenuation != [1.0, 0.0, 0.0],
                };
                if position.w == 0.0 {
                    let to_light = position.truncate().normalize_or_zero();
                    let attenuation = 1.0;
                    prepared.directional = Some(Directional {
                        to_light,
                        factor: attenuation * prepared.spot(to_light),
                        half: (!model.local_viewer)
                            .then(|| (to_light + Vec3::Z).normalize_or_zero()),
                    });
                }
                prepared
            })
            .collect();
        LightSetup { lights, model }
    }

    /// Lights one vertex at eye position `eye` with eye-space normal `normal` (already
    /// normalised or rescaled as the state asks) and `material`.
    ///
    /// What does not depend on the vertex (a directional light's direction, spot and
    /// half vector) comes from [`LightSetup::new`], computed there by the same float
    /// operations in the same order, so the result is bit for bit the per-vertex one.
    pub fn shade(&self, eye: Vec3, normal: Vec3, material: &Material) -> LitColor {
        let m = material;
        let mut color = v3(m.emission) + v3(m.ambient) * v3(self.model.ambient);
        let mut specular_sum = Vec3::ZERO;
        let to_eye = if self.model.local_viewer {
            (-eye).normalize_or_zero()
        } else {
            Vec3::Z
        };
        for p in &self.lights {
            let l = &p.light;
            let (to_light, factor) = match &p.directional {
                Some(d) => (d.to_light, d.factor),
                None => {
                    let d = p.position.truncate() / p.position.w - eye;
                    let distance = d.length();
                    let [k0, k1, k2] = l.attenuation;
                    let to_light = d.normalize_or_zero();
                    let attenuation = 1.0 / (k0 + k1 * distance + k2 * distance * distance);
                    (to_light, attenuation * p.spot(to_light))
                }
            };
            if factor == 0.0 {
                continue;
            }
            // Mesa's fixed-function program, for shininess 0 under a spot or a
            // non-default attenuation, feeds n·L where n·H belongs and raises it to n·L
            // (ffvertex_prog.c, material_shininess_is_zero); measured on Mesa 22.3.
            let shininess_zero_quirk =
                m.shininess == 0.0 && (l.spot_cutoff != 180.0 || p.attenuated);
            let mut contribution = v3(m.ambient) * v3(l.ambient);
            let n_dot_l = normal.dot(to_light);
            if n_dot_l > 0.0 {
                contribution += v3(m.diffuse) * v3(l.diffuse) * n_dot_l;
                let s = if shininess_zero_quirk {
                    powf(n_dot_l, n_dot_l)
                } else if m.shininess == 0.0 {
                    1.0 // (max(n·h, 0))^0, as Mesa's LIT computes it
                } else {
                    let half = match p.directional.and_then(|d| d.half) {
                        Some(half) => half,
                        None => (to_light + to_eye).normalize_or_zero(),
                    };
                    let n_dot_h = normal.dot(half);
                    if n_dot_h > 0.0 {
                        powf(n_dot_h, m.shininess)
                    } else {
                        0.0
                    }
                };
                if s > 0.0 {
                    specular_sum += factor * s * v3(m.specular) * v3(l.specular);
                }
            }
            color += factor * contribution;
        }
        let clamp = |v: Vec3, a: f32| [clamp01(v.x), clamp01(v.y), clamp01(v.z), clamp01(a)];
        let alpha = m.diffuse[3];
        if self.model.separate_specular {
            LitColor {
                primary: clamp(color, alpha),
                secondary: clamp(specular_sum, 0.0),
            }
        } else {
            LitColor {
                primary: clamp(color + specular_sum, alpha),
                secondary: [0.0; 4],
            }
        }
    }
}

/// Vertices lit at once by [`LightSetup::shade_lanes`].
pub const LANES: usize = 8;

/// One value per lane.
pub type Lanes = [f32; LANES];

/// A value the same in every lane (`f32`) or one per lane ([`Lanes`]).
pub trait PerLane: Copy {
    /// Lane `ln`'s value.
    fn lane(&self, ln: usize) -> f32;
}

impl PerLane for f32 {
    #[inline(always)]
    fn lane(&self, _: usize) -> f32 {
        *self
    }
}

impl PerLane for Lanes {
    #[inline(always)]
    fn lane(&self, ln: usize) -> f32 {
        self[ln]
    }
}

/// What [`LightSetup::shade_lanes`] reads of LANES vertices' materials: the red, green
/// and blue of their colours and their diffuse alpha, one [`Material`]'s for every
/// lane (`C` = `f32`, [`Self::of`]) or each lane's own (`C` = [`Lanes`], as
/// GL_COLOR_MATERIAL gives each vertex, [`Self::gather`]); and the shininess they
/// share (it picks the specular term's branch for all lanes).
#[derive(Clone, Copy, Debug)]
pub struct MaterialLanes<C> {
    ambient: [C; 3],
    diffuse: [C; 3],
    specular: [C; 3],
    emission: [C; 3],
    alpha: C,
    shininess: f32,
}

impl MaterialLanes<f32> {
    /// `material` in every lane.
    #[inline(always)]
    pub fn of(material: &Material) -> Self {
        let c = |v: [f32; 4]| [v[0], v[1], v[2]];
        MaterialLanes {
            ambient: c(material.ambient),
            diffuse: c(material.diffuse),
            specular: c(material.specular),
            emission: c(material.emission),
            alpha: material.diffuse[3],
            shininess: material.shininess,
        }
    }
}

impl MaterialLanes<Lanes> {
    /// Lane `l` with `materials[l]`; None when their shininesses differ.
    pub fn gather(materials: [&Material; LANES]) -> Option<Self> {
        let shininess = materials[0].shininess;
        if materials
            .iter()
            .any(|m| m.shininess.to_bits() != shininess.to_bits())
        {
            return None;
        }
        let mut lanes = MaterialLanes {
            ambient: [[0.0; LANES]; 3],
            diffuse: [[0.0; LANES]; 3],
            specular: [[0.0; LANES]; 3],
            emission: [[0.0; LANES]; 3],
            alpha: [0.0; LANES],
            shininess,
        };
        for (l, m) in materials.iter().enumerate() {
            for c in 0..3 {
                lanes.ambient[c][l] = m.ambient[c];
                lanes.diffuse[c][l] = m.diffuse[c];
                lanes.specular[c][l] = m.specular[c];
                lanes.emission[c][l] = m.emission[c];
            }
            lanes.alpha[l] = m.diffuse[3];
        }
        Some(lanes)
    }
}

/// `v` normalized per lane as glam's `normalize_or_zero` does it: v · (1 / √((x² + y²) +
/// z²)), or zero when that factor is not a finite positive number.
#[inline(always)]
pub(super) fn normalize_lanes(v: &[Lanes; 3]) -> [Lanes; 3] {
    scale_or_zero(v, &dot_lanes(v, v).map(f32::sqrt))
}

/// `v · (1 / length)` per lane, or zero where 1 / length is not a finite positive
/// number (glam's `normalize_or_zero` once the length is known).
#[inline(always)]
fn scale_or_zero(v: &[Lanes; 3], length: &Lanes) -> [Lanes; 3] {
    let mut rcp = [0.0f32; LANES];
    for l in 0..LANES {
        rcp[l] = 1.0 / length[l];
    }
    let mut out = [[0.0; LANES]; 3];
    for c in 0..3 {
        for l in 0..LANES {
            // Finite and positive: the bits of the positive floats below infinity,
            // tested as integers (as float compares the test came out scalar).
            let ok = rcp[l].to_bits().wrapping_sub(1) < f32::INFINITY.to_bits() - 1;
            out[c][l] = if ok { v[c][l] * rcp[l] } else { 0.0 };
        }
    }
    out
}

/// `powf(base[l], exponent[l])` (as [`LightSetup::shade`] calls it) where `mask[l]`,
/// else 0.
#[inline(always)]
fn powf_where(mask: &[bool; LANES], base: &Lanes, exponent: &Lanes) -> Lanes {
    powf_lanes(mask, base, exponent)
}

/// `a · b` per lane, in glam's order: (x·x' + y·y') + z·z'.
#[inline(always)]
fn dot_lanes(a: &[Lanes; 3], b: &[Lanes; 3]) -> Lanes {
    let mut out = [0.0; LANES];
    for l in 0..LANES {
        out[l] = (a[0][l] * b[0][l] + a[1][l] * b[1][l]) + a[2][l] * b[2][l];
    }
    out
}

/// The lighting colour clamp: NaN (e.g. 0·∞ from all-zero attenuation) saturates to 1,
/// as llvmpipe writes it; the rest clamps to [0, 1]. Spelled out as `f32::clamp` does it
/// (two compares), which vectorizes where `clamp` itself did not.
#[inline(always)]
#[allow(clippy::manual_clamp)]
fn clamp01(c: f32) -> f32 {
    let mut x = c;
    if x < 0.0 {
        x = 0.0;
    }
    if x > 1.0 {
        x = 1.0;
    }
    if c.is_nan() {
        1.0
    } else {
        x
    }
}

impl LightSetup {
    /// [`Self::shade`] of LANES vertices at once: eye positions and normals as structure
    /// of arrays (`eye[0]` the x of each vertex...), and their materials' colours. Every lane runs
    /// exactly the float operations `shade` runs, in the same order (and [`powf`]
    /// where it calls it), so each result is bit for bit `shade`'s; the operations run
    /// side by side on vector registers (the AVX2 copy when the CPU has it, see `simd`).
    #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
    pub fn shade_lanes<C: PerLane>(
        &self,
        eye: &[Lanes; 3],
        normal: &[Lanes; 3],
        material: &MaterialLanes<C>,
        out: &mut [LitColor; LANES],
    ) {
        #[cfg(target_arch = "x86_64")]
        if crate::simd::avx2() {
            // SAFETY: simd::avx2() found AVX2 on this CPU, all the copy enables.
            return unsafe { self.shade_lanes_avx2(eye, normal, material, out) };
        }
        self.shade_lanes_here(eye, normal, material, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn shade_lanes_avx2<C: PerLane>(
        &self,
        eye: &[Lanes; 3],
        normal: &[Lanes; 3],
        material: &MaterialLanes<C>,
        out: &mut [LitColor; LANES],
    ) {
        self.shade_lanes_here(eye, normal, material, out)
    }

    #[inline(always)]
    fn shade_lanes_here<C: PerLane>(
        &self,
        eye: &[Lanes; 3],
        normal: &[Lanes; 3],
        material: &MaterialLanes<C>,
        out: &mut [LitColor; LANES],
    ) {
        let m = material;
        let model = self.model.ambient;
        let mut color = [[0.0f32; LANES]; 3];
        for (c, color) in color.iter_mut().enumerate() {
            for (ln, color) in color.iter_mut().enumerate() {
                *color = m.emission[c].lane(ln) + m.ambient[c].lane(ln) * model[c];
            }
        }
        let mut specular_sum = [[0.0f32; LANES]; 3];
        let to_eye = if self.model.local_viewer {
            let mut minus_eye = [[0.0; LANES]; 3];
            for c in 0..3 {
                for l in 0..LANES {
                    minus_eye[c][l] = -eye[c][l];
                }
            }
            normalize_lanes(&minus_eye)
        } else {
            [[0.0; LANES], [0.0; LANES], [1.0; LANES]]
        };
        for p in &self.lights {
            let l = &p.light;
            let to_light: [Lanes; 3];
            let mut factor = [0.0f32; LANES];
            match &p.directional {
                Some(d) => {
                    if d.factor == 0.0 {
                        continue;
                    }
                    to_light = [
                        [d.to_light.x; LANES],
                        [d.to_light.y; LANES],
                        [d.to_light.z; LANES],
                    ];
                    factor = [d.factor; LANES];
                }
                None => {
                    let at = p.position.truncate() / p.position.w;
                    let at = [at.x, at.y, at.z];
                    let mut d = [[0.0f32; LANES]; 3];
                    for c in 0..3 {
                        for ln in 0..LANES {
                            d[c][ln] = at[c] - eye[c][ln];
                        }
                    }
                    let [k0, k1, k2] = l.attenuation;
                    // |d| and normalize(d), as glam computes them: both from √(d·d).
                    let distance = dot_lanes(&d, &d).map(f32::sqrt);
                    to_light = scale_or_zero(&d, &distance);
                    for ln in 0..LANES {
                        factor[ln] =
                            1.0 / (k0 + k1 * distance[ln] + k2 * distance[ln] * distance[ln]);
                    }
                    if l.spot_cutoff != 180.0 {
                        let mut cosine = [0.0f32; LANES];
                        let mut base = [0.0f32; LANES];
                        let mut inside = [false; LANES];
                        for ln in 0..LANES {
                            cosine[ln] = ((-to_light[0][ln]) * p.spot_axis.x
                                + (-to_light[1][ln]) * p.spot_axis.y)
                                + (-to_light[2][ln]) * p.spot_axis.z;
                            inside[ln] = cosine[ln] > p.cos_cutoff;
                            base[ln] = cosine[ln].max(0.0);
                        }
                        let spot = powf_where(&inside, &base, &[l.spot_exponent; LANES]);
                        for ln in 0..LANES {
                            factor[ln] *= spot[ln];
                        }
                    }
                }
            }
            let shininess_zero_quirk =
                m.shininess == 0.0 && (l.spot_cutoff != 180.0 || p.attenuated);
            let mut ambient = [[0.0f32; LANES]; 3];
            let mut diffuse = [[0.0f32; LANES]; 3];
            for c in 0..3 {
                for ln in 0..LANES {
                    ambient[c][ln] = m.ambient[c].lane(ln) * l.ambient[c];
                    diffuse[c][ln] = m.diffuse[c].lane(ln) * l.diffuse[c];
                }
            }
            let n_dot_l = dot_lanes(normal, &to_light);
            // The specular power per lane: 0 where there is none.
            let mut facing = [false; LANES];
            for ln in 0..LANES {
                facing[ln] = n_dot_l[ln] > 0.0;
            }
            let mut s = [0.0f32; LANES];
            if shininess_zero_quirk {
                s = powf_where(&facing, &n_dot_l, &n_dot_l);
            } else if m.shininess == 0.0 {
                for ln in 0..LANES {
                    s[ln] = if facing[ln] { 1.0 } else { 0.0 };
                }
            } else {
                let half = match p.directional.and_then(|d| d.half) {
                    Some(h) => [[h.x; LANES], [h.y; LANES], [h.z; LANES]],
                    None => {
                        let mut sum = [[0.0f32; LANES]; 3];
                        for c in 0..3 {
                            for ln in 0..LANES {
                                sum[c][ln] = to_light[c][ln] + to_eye[c][ln];
                            }
                        }
                        normalize_lanes(&sum)
                    }
                };
                let n_dot_h = dot_lanes(normal, &half);
                let mut powered = [false; LANES];
                for ln in 0..LANES {
                    powered[ln] = facing[ln] & (n_dot_h[ln] > 0.0);
                }
                s = powf_where(&powered, &n_dot_h, &[m.shininess; LANES]);
            }
            // Branch-free selects (`&`, not `&&`), so the loops vectorize.
            let mut lit = [false; LANES];
            let mut specular = [false; LANES];
            let mut fs = [0.0f32; LANES];
            for ln in 0..LANES {
                lit[ln] = factor[ln] != 0.0;
                specular[ln] = lit[ln] & facing[ln] & (s[ln] > 0.0);
                fs[ln] = factor[ln] * s[ln];
            }
            for c in 0..3 {
                let (ambient, diffuse) = (&ambient[c], &diffuse[c]);
                let ls = l.specular[c];
                let color = &mut color[c];
                let specular_sum = &mut specular_sum[c];
                // Every lane's diffuse term first, then selects: computed under the
                // select, it made LLVM branch per lane.
                let mut lit_contribution = [0.0f32; LANES];
                for ln in 0..LANES {
                    lit_contribution[ln] = ambient[ln] + diffuse[ln] * n_dot_l[ln];
                }
                for ln in 0..LANES {
                    let contribution = if facing[ln] {
                        lit_contribution[ln]
                    } else {
                        ambient[ln]
                    };
                    let with = color[ln] + factor[ln] * contribution;
                    color[ln] = if lit[ln] { with } else { color[ln] };
                    let spec = specular_sum[ln] + (fs[ln] * m.specular[c].lane(ln)) * ls;
                    specular_sum[ln] = if specular[ln] { spec } else { specular_sum[ln] };
                }
            }
        }
        // Clamped as structure of arrays, then written out per vertex.
        let separate = self.model.separate_specular;
        let mut primary = [[0.0f32; LANES]; 3];
        let mut secondary = [[0.0f32; LANES]; 3];
        for c in 0..3 {
            for ln in 0..LANES {
                if separate {
                    primary[c][ln] = clamp01(color[c][ln]);
                    secondary[c][ln] = clamp01(specular_sum[c][ln]);
                } else {
                    primary[c][ln] = clamp01(color[c][ln] + specular_sum[c][ln]);
                }
            }
        }
        let secondary_alpha = if separate { clamp01(0.0) } else { 0.0 };
        for (ln, o) in out.iter_mut().enumerate() {
            let alpha = clamp01(m.alpha.lane(ln));
            o.primary = [primary[0][ln], primary[1][ln], primary[2][ln], alpha];
            o.secondary = [
                secondary[0][ln],
                secondary[1][ln],
                secondary[2][ln],
                secondary_alpha,
            ];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn setup(light: Light, model: LightModel) -> LightSetup {
        let mut lights = [Light::default_for(1); MAX_LIGHTS];
        lights[0] = light;
        LightSetup::new(&lights, |i| i == 0, model)
    }

    fn close(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
    }

    /// `shade_lanes` (both copies) gives bit for bit what `shade` gives per vertex, for
    /// one material in every lane and for each lane's own colours,
    /// directional, positional, spot and attenuated lights, local and infinite viewers,
    /// separate specular, shininess 0 (and its quirk), and odd inputs (zero normals,
    /// the eye at the light).
    #[test]
    #[allow(unsafe_code)] // calls AVX2 code once its run-time check passed
    fn lanes_are_bit_identical_to_one_at_a_time() {
        let mut seed = 987654321u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) as f32 / (1u64 << 31) as f32) * 4.0 - 2.0
        };
        let mut lights = [Light::default_for(1); MAX_LIGHTS];
        lights[0].position = [-0.4, 0.6, 0.7, 0.0];
        lights[0].specular = [0.6, 0.6, 0.6, 1.0];
        lights[1].position = [3.0, 3.0, -4.0, 1.0];
        lights[1].spot_direction = [-3.0, -3.0, -8.0];
        lights[1].spot_cutoff = 30.0;
        lights[1].spot_exponent = 10.0;
        lights[1].diffuse = [0.9, 0.8, 0.5, 1.0];
        lights[1].specular = [1.0, 1.0, 0.8, 1.0];
        lights[2].position = [0.0, 0.0, 2.0, 1.0];
        lights[2].attenuation = [1.0, 0.5, 0.25];
        lights[2].ambient = [0.1, 0.2, 0.3, 1.0];
        lights[2].diffuse = [0.5; 4];
        lights[3].position = [0.2, -0.3, 0.1, 0.0];
        lights[3].spot_cutoff = 80.0;
        lights[3].spot_direction = [0.0, 0.0, 1.0];
        lights[3].diffuse = [0.3; 4];
        let shiny = Material {
            specular: [0.6, 0.5, 0.4, 1.0],
            emission: [0.05, 0.0, 0.02, 1.0],
            shininess: 30.0,
            ..Default::default()
        };
        let matte = Material {
            specular: [1.0; 4],
            diffuse: [0.9, 0.1, 0.3, 0.5],
            ..Default::default()
        };
        let bits = |c: &LitColor| {
            c.primary
                .iter()
                .chain(&c.secondary)
                .map(|v| v.to_bits())
                .collect::<Vec<_>>()
        };
        for local_viewer in [false, true] {
            for separate_specular in [false, true] {
                for enabled in [0b0011u32, 0b0100, 0b1111] {
                    let model = LightModel {
                        local_viewer,
                        separate_specular,
                        ..Default::default()
                    };
                    let s = LightSetup::new(&lights, |i| enabled & (1 << i) != 0, model);
                    for material in [&shiny, &matte] {
                        for round in 0..20 {
                            let mut eye = [[0.0; LANES]; 3];
                            let mut normal = [[0.0; LANES]; 3];
                            for l in 0..LANES {
                                for c in 0..3 {
                                    eye[c][l] = next();
                                    normal[c][l] = next();
                                }
                                let n = Vec3::new(normal[0][l], normal[1][l], normal[2][l])
                                    .normalize_or_zero();
                                (normal[0][l], normal[1][l], normal[2][l]) = (n.x, n.y, n.z);
                            }
                            if round == 0 {
                                // A zero normal, and an eye position on a light.
                                (normal[0][1], normal[1][1], normal[2][1]) = (0.0, 0.0, 0.0);
                                (eye[0][2], eye[1][2], eye[2][2]) = (3.0, 3.0, -4.0);
                                (eye[0][3], eye[1][3], eye[2][3]) = (0.0, 0.0, 2.0);
                            }
                            // Odd rounds give each lane its own colours (as
                            // GL_COLOR_MATERIAL does), gathered.
                            let mut colour = || [next().abs(), next().abs(), next().abs(), 0.5];
                            let own: [Material; LANES] = std::array::from_fn(|_| Material {
                                ambient: colour(),
                                diffuse: colour(),
                                specular: colour(),
                                emission: colour(),
                                ..*material
                            });
                            let gathered =
                                MaterialLanes::gather(std::array::from_fn(|l| &own[l])).unwrap();
                            let one = MaterialLanes::of(material);
                            let materials: [&Material; LANES] = if round % 2 == 1 {
                                std::array::from_fn(|l| &own[l])
                            } else {
                                [material; LANES]
                            };
                            // Both kinds through both copies.
                            let run = |out: &mut [LitColor; LANES], avx2: bool| {
                                let _ = avx2;
                                #[cfg(target_arch = "x86_64")]
                                if avx2 {
                                    // SAFETY: the caller asked the CPU: it has AVX2.
                                    return unsafe {
                                        if round % 2 == 1 {
                                            s.shade_lanes_avx2(&eye, &normal, &gathered, out)
                                        } else {
                                            s.shade_lanes_avx2(&eye, &normal, &one, out)
                                        }
                                    };
                                }
                                if round % 2 == 1 {
                                    s.shade_lanes_here(&eye, &normal, &gathered, out)
                                } else {
                                    s.shade_lanes_here(&eye, &normal, &one, out)
                                }
                            };
                            let mut lanes = [LitColor::default(); LANES];
                            run(&mut lanes, false);
                            #[cfg(target_arch = "x86_64")]
                            let avx2 = std::arch::is_x86_feature_detected!("avx2").then(|| {
                                let mut out = [LitColor::default(); LANES];
                                run(&mut out, true);
                                out
                            });
                            for l in 0..LANES {
                                let one = s.shade(
                                    Vec3::new(eye[0][l], eye[1][l], eye[2][l]),
                                    Vec3::new(normal[0][l], normal[1][l], normal[2][l]),
                                    materials[l],
                                );
                                assert_eq!(
                                    bits(&lanes[l]),
                                    bits(&one),
                                    "lane {l}: {:?} vs {one:?}",
                                    lanes[l]
                                );
                                #[cfg(target_arch = "x86_64")]
                                if let Some(avx2) = &avx2 {
                                    assert_eq!(bits(&avx2[l]), bits(&one), "AVX2 lane {l}");
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn lambert_with_default_light0() {
        // Directional light along +z onto a normal tilted 60°: n·L = 0.5.
        let s = setup(
            Light::default_for(0),
            LightModel {
                ambient: [0.0; 4],
                ..Default::default()
            },
        );
        let n = Vec3::new(3f32.sqrt() / 2.0, 0.0, 0.5);
        let m = Material::default();
        // 0.8 · 0.5 = 0.4 diffuse; specular material is black.
        let c = s.shade(Vec3::new(0.0, 0.0, -5.0), n, &m);
        assert!(close(c.primary, [0.4, 0.4, 0.4, 1.0]), "{:?}", c.primary);
    }

    #[test]
    fn ambient_emission_and_specular_by_hand() {
        let mut light = Light::default_for(0);
        light.ambient = [0.1, 0.2, 0.3, 1.0];
        let s = setup(light, LightModel::default());
        let m = Material {
            specular: [1.0, 1.0, 1.0, 1.0],
            emission: [0.05, 0.0, 0.0, 1.0],
            shininess: 10.0,
            ..Default::default()
        };
        // Normal along the half vector (0,0,1): n·L = 1, n·h = 1.
        let c = s.shade(Vec3::new(0.0, 0.0, -1.0), Vec3::Z, &m);
        // r = 0.05 + 0.2·0.2 + (0.2·0.1 + 0.8·1 + 1) clamps to 1.
        assert_eq!(c.primary, [1.0, 1.0, 1.0, 1.0]);
        let dim = Material {
            diffuse: [0.1, 0.1, 0.1, 0.5],
            specular: [0.2, 0.0, 0.0, 1.0],
            ..m
        };
        let c = s.shade(Vec3::new(0.0, 0.0, -1.0), Vec3::Z, &dim);
        // r = 0.05 + 0.04 + 0.02 + 0.1 + 0.2 = 0.41; g = 0.04 + 0.04 + 0.1 = 0.18;
        // b = 0.04 + 0.06 + 0.1 = 0.2.
        assert!(close(c.primary, [0.41, 0.18, 0.2, 0.5]), "{:?}", c.primary);
    }

    #[test]
    fn attenuation_applies_to_positional_lights_only() {
        let mut light = Light::default_for(0);
        light.position = [0.0, 0.0, 2.0, 1.0];
        light.attenuation = [1.0, 0.5, 0.25];
        let model = LightModel {
            ambient: [0.0; 4],
            ..Default::default()
        };
        let m = Material {
            diffuse: [1.0; 4],
            ..Default::default()
        };
        // Distance 2: 1 / (1 + 1 + 1) = 1/3.
        let c = setup(light, model).shade(Vec3::ZERO, Vec3::Z, &m);
        assert!(
            close(c.primary, [1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 1.0]),
            "{:?}",
            c.primary
        );
        light.position[3] = 0.0;
        let c = setup(light, model).shade(Vec3::ZERO, Vec3::Z, &m);
        assert!(close(c.primary, [1.0, 1.0, 1.0, 1.0]));
    }

    #[test]
    fn spot_cutoff_is_strict_and_exponent_applies() {
        let mut light = Light::default_for(0);
        light.position = [0.0, 0.0, 1.0, 1.0];
        light.spot_direction = [0.0, 0.0, -1.0];
        light.spot_cutoff = 45.0;
        light.spot_exponent = 2.0;
        let model = LightModel {
            ambient: [0.0; 4],
            ..Default::default()
        };
        let m = Material {
            diffuse: [1.0; 4],
            ..Default::default()
        };
        let s = setup(light, model);
        // On the axis: full; at 60° off axis: outside the 45° cone.
        assert!(close(
            s.shade(Vec3::ZERO, Vec3::Z, &m).primary,
            [1.0, 1.0, 1.0, 1.0]
        ));
        let off = Vec3::new(3f32.sqrt(), 0.0, 0.0);
        assert_eq!(s.shade(off, Vec3::Z, &m).primary, [0.0, 0.0, 0.0, 1.0]);
        // At 30°: cos² = 0.75 spot, n·L = cos 30° for a +z normal.
        let p = Vec3::new(1.0 / 3f32.sqrt(), 0.0, 0.0);
        let expected = 0.75 * (3f32.sqrt() / 2.0);
        let c = s.shade(p, Vec3::Z, &m).primary;
        assert!((c[0] - expected).abs() < 1e-5, "{c:?} vs {expected}");
    }

    #[test]
    fn no_specular_when_facing_away_and_separate_specular() {
        let s = setup(
            Light::default_for(0),
            LightModel {
                ambient: [0.0; 4],
                separate_specular: true,
                ..Default::default()
            },
        );
        let m = Material {
            specular: [1.0; 4],
            shininess: 1.0,
            ..Default::default()
        };
        let away = s.shade(Vec3::ZERO, -Vec3::Z, &m);
        assert_eq!(away.secondary, [0.0; 4]);
        let facing = s.shade(Vec3::ZERO, Vec3::Z, &m);
        assert_eq!(facing.secondary, [1.0, 1.0, 1.0, 0.0]);
        assert!(close(facing.primary, [0.8, 0.8, 0.8, 1.0]));
    }
}
