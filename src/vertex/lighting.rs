//! Fixed-function lighting, OpenGL 2.1 §2.14.1 in eye space, with Mesa's choices where the
//! spec is silent (DESIGN.md): a spotlight lights a point only when the cosine to its axis
//! is strictly above cos(cutoff); no specular term when n·L ≤ 0; the local viewer's half
//! vector is normalize(L̂ + normalize(−P)), the infinite viewer's normalize(L̂ + (0,0,1));
//! attenuation only for positional lights. Colours clamp to [0, 1] after the sum.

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

/// A lit colour: primary and (with separate specular) secondary, both clamped.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct LitColor {
    pub primary: [f32; 4],
    pub secondary: [f32; 4],
}

impl LitColor {
    /// Primary plus secondary colour, clamped: what a fragment shows when the
    /// secondary colour is added at once.
    pub fn summed(&self) -> [f32; 4] {
        let mut color = self.primary;
        for (c, s) in color.iter_mut().zip(&self.secondary).take(3) {
            *c = (*c + s).min(1.0);
        }
        color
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
}

fn v3(c: [f32; 4]) -> Vec3 {
    Vec3::new(c[0], c[1], c[2])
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
                PreparedLight {
                    light,
                    position: Vec4::from_array(light.position),
                    spot_axis: Vec3::from_array(light.spot_direction).normalize_or_zero(),
                    // In f64 and clamped at 0, as Mesa stores _CosCutoff: at a 90°
                    // cutoff a point exactly 90° off the axis stays dark (f32 gives
                    // -4.4e-8 and would light it).
                    cos_cutoff: ((light.spot_cutoff as f64).to_radians().cos() as f32).max(0.0),
                }
            })
            .collect();
        LightSetup { lights, model }
    }

    /// Lights one vertex at eye position `eye` with eye-space normal `normal` (already
    /// normalised or rescaled as the state asks) and `material`.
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
            let (to_light, attenuation) = if p.position.w == 0.0 {
                (p.position.truncate().normalize_or_zero(), 1.0)
            } else {
                let d = p.position.truncate() / p.position.w - eye;
                let distance = d.length();
                let [k0, k1, k2] = l.attenuation;
                (
                    d.normalize_or_zero(),
                    1.0 / (k0 + k1 * distance + k2 * distance * distance),
                )
            };
            let spot = if l.spot_cutoff == 180.0 {
                1.0
            } else {
                let cosine = (-to_light).dot(p.spot_axis);
                if cosine > p.cos_cutoff {
                    cosine.max(0.0).powf(l.spot_exponent)
                } else {
                    0.0
                }
            };
            let factor = attenuation * spot;
            if factor == 0.0 {
                continue;
            }
            // Mesa's fixed-function program, for shininess 0 under a spot or a
            // non-default attenuation, feeds n·L where n·H belongs and raises it to n·L
            // (ffvertex_prog.c, material_shininess_is_zero); measured on Mesa 22.3.
            let shininess_zero_quirk = m.shininess == 0.0
                && (l.spot_cutoff != 180.0
                    || (p.position.w != 0.0 && l.attenuation != [1.0, 0.0, 0.0]));
            let mut contribution = v3(m.ambient) * v3(l.ambient);
            let n_dot_l = normal.dot(to_light);
            if n_dot_l > 0.0 {
                contribution += v3(m.diffuse) * v3(l.diffuse) * n_dot_l;
                let half = (to_light + to_eye).normalize_or_zero();
                let n_dot_h = normal.dot(half);
                let s = if shininess_zero_quirk {
                    n_dot_l.powf(n_dot_l)
                } else if m.shininess == 0.0 {
                    1.0 // (max(n·h, 0))^0, as Mesa's LIT computes it
                } else if n_dot_h > 0.0 {
                    n_dot_h.powf(m.shininess)
                } else {
                    0.0
                };
                if s > 0.0 {
                    specular_sum += factor * s * v3(m.specular) * v3(l.specular);
                }
            }
            color += factor * contribution;
        }
        // NaN (e.g. 0·∞ from all-zero attenuation) saturates to 1, as llvmpipe writes it.
        let clamp01 = |c: f32| if c.is_nan() { 1.0 } else { c.clamp(0.0, 1.0) };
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
