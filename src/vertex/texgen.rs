//! Per-vertex texture coordinates (GL 1.5 §2.10.4, §2.11): glTexGen's generated
//! coordinates (object linear, eye linear, sphere map) replace the vertex's own, then
//! the texture matrix transforms them. Computed only for draws that texture.
//!
//! The sphere map follows Mesa's fixed-function vertex program (`ffvertex_prog.c`):
//! u = normalize(eye position), r = u − 2(n·u)n, m⁻¹ = ½·rsqrt(rx² + ry² + (rz + 1)²),
//! (s, t) = r·m⁻¹ + ½, with the eye normal as lighting uses it. GL 1.3's cube map modes
//! are the same program's: GL_NORMAL_MAP is that eye normal, GL_REFLECTION_MAP that r
//! (of the normalised eye position).

use crate::enums::*;
use crate::types::GLenum;
use glam::{Mat4, Vec3, Vec4};

/// glTexGen state of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    pub mode: GLenum,
    pub object_plane: [f64; 4],
    /// The eye plane as stored: the plane given times the inverse modelview at the call.
    pub eye_plane: [f64; 4],
}

impl TexGen {
    /// The initial state of S, T, R and Q: eye linear, the S and T planes x and y, the
    /// R and Q planes zero.
    pub fn initial() -> [TexGen; 4] {
        let plane = |i: usize| std::array::from_fn(|k| f64::from(u8::from(k == i)));
        std::array::from_fn(|i| {
            let p = if i < 2 { plane(i) } else { [0.0; 4] };
            TexGen {
                mode: GL_EYE_LINEAR,
                object_plane: p,
                eye_plane: p,
            }
        })
    }
}

/// How one coordinate is generated.
#[derive(Clone, Copy, Debug)]
enum Gen {
    Object(Vec4),
    Eye(Vec4),
    Sphere,
    Normal,
    Reflection,
}

/// A draw's texture-coordinate transform.
#[derive(Clone, Copy, Debug)]
pub struct TexCoords {
    gen: [Option<Gen>; 4],
    /// The texture matrix, unless it is the identity.
    matrix: Option<Mat4>,
}

impl TexCoords {
    /// From a unit's texgen state of S, T, R, Q, their enables and the texture matrix.
    pub fn new(gens: &[TexGen; 4], enabled: [bool; 4], matrix: &Mat4) -> Self {
        let plane = |p: [f64; 4]| Vec4::from_array(p.map(|c| c as f32));
        TexCoords {
            gen: std::array::from_fn(|i| {
                let g = &gens[i];
                enabled[i].then(|| match g.mode {
                    GL_OBJECT_LINEAR => Gen::Object(plane(g.object_plane)),
                    GL_EYE_LINEAR => Gen::Eye(plane(g.eye_plane)),
                    GL_NORMAL_MAP => Gen::Normal,
                    GL_REFLECTION_MAP => Gen::Reflection,
                    _ => Gen::Sphere,
                })
            }),
            matrix: (*matrix != Mat4::IDENTITY).then_some(*matrix),
        }
    }

    /// Whether generation needs the eye-space position.
    pub fn needs_eye(&self) -> bool {
        self.gen
            .iter()
            .any(|g| matches!(g, Some(Gen::Eye(_) | Gen::Sphere | Gen::Reflection)))
    }

    /// Whether generation needs the eye-space normal.
    pub fn needs_normal(&self) -> bool {
        (self.gen.iter()).any(|g| matches!(g, Some(Gen::Sphere | Gen::Normal | Gen::Reflection)))
    }

    /// Whether generation needs the reflection vector (sphere and reflection maps).
    fn needs_reflection(&self) -> bool {
        (self.gen.iter()).any(|g| matches!(g, Some(Gen::Sphere | Gen::Reflection)))
    }

    /// The coordinates of a vertex with texture coordinate `tc`, object position
    /// `object`, eye position `eye` and eye normal `normal` (the latter two only read
    /// when [`Self::needs_eye`] / [`Self::needs_normal`]).
    pub fn apply(&self, tc: [f32; 4], object: Vec4, eye: Vec4, normal: Vec3) -> [f32; 4] {
        let mut out = tc;
        let reflection = self.needs_reflection().then(|| {
            let u = eye.truncate().normalize_or_zero();
            let two_nu = 2.0 * normal.dot(u);
            u - two_nu * normal
        });
        let sphere = reflection.map(|r| {
            let m = Vec3::new(r.x, r.y, r.z + 1.0);
            let inv_m = 0.5 / m.dot(m).sqrt();
            [r.x * inv_m + 0.5, r.y * inv_m + 0.5]
        });
        for (i, g) in self.gen.iter().enumerate() {
            match g {
                Some(Gen::Object(p)) => out[i] = p.dot(object),
                Some(Gen::Eye(p)) => out[i] = p.dot(eye),
                Some(Gen::Sphere) => out[i] = sphere.map_or(0.0, |s| s[i.min(1)]),
                Some(Gen::Normal) => out[i] = normal[i.min(2)],
                Some(Gen::Reflection) => out[i] = reflection.map_or(0.0, |r| r[i.min(2)]),
                None => {}
            }
        }
        match self.matrix {
            Some(m) => (m * Vec4::from_array(out)).to_array(),
            None => out,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generation_then_the_texture_matrix() {
        let mut gens = TexGen::initial();
        gens[0].mode = GL_OBJECT_LINEAR;
        gens[0].object_plane = [2.0, 0.0, 0.0, 1.0];
        gens[1].mode = GL_SPHERE_MAP;
        let matrix = Mat4::from_translation(glam::Vec3::new(0.25, 0.0, 0.0));
        let coords = TexCoords::new(&gens, [true, true, false, false], &matrix);
        assert!(coords.needs_eye() && coords.needs_normal());
        let object = Vec4::new(1.0, 5.0, 0.0, 1.0);
        // A normal facing the viewer, straight ahead: the sphere map's centre.
        let eye = Vec4::new(0.0, 0.0, -3.0, 1.0);
        let tc = coords.apply([9.0, 9.0, 7.0, 1.0], object, eye, Vec3::Z);
        assert_eq!(tc, [3.0 + 0.25, 0.5, 7.0, 1.0]);
    }
}
