//! A batch's transform and lighting as the GL state sets them (`vertex::transform`'s
//! [`Transform`], built from the matrices, user clip planes, lights and texture
//! coordinate generation), and the cache that hands out the same one again while the
//! state it reads is unchanged.

use super::{State, Tracked};
use crate::enums::*;
use crate::primitive::clip::USER_PLANES;
use crate::texture::UNITS as TEX_UNITS;
use crate::types::GLenum;
use crate::vertex::lighting::{LightSetup, MAX_LIGHTS};
use crate::vertex::texgen::TexCoords;
use crate::vertex::transform::{Transform, TransformInputs};
use glam::Vec4;
use std::sync::Arc;

/// The transform of a batch drawn now; `textured`: one bit per texture unit whose
/// coordinates are generated and transformed (the others are left at (0, 0, 0, 1)).
pub fn transform(s: &State, textured: u8) -> Transform {
    let planes = (0..USER_PLANES)
        .filter(|&i| s.caps.on(GL_CLIP_PLANE0 + i as GLenum))
        .map(|i| (i, Vec4::from_array(s.clip_planes[i].map(|c| c as f32))))
        .collect::<Vec<_>>();
    let tex = (0..TEX_UNITS)
        .filter(|u| textured & 1 << u != 0)
        .map(|u| (u, tex_coords(s, u)))
        .collect();
    let lighting = s.caps.on(GL_LIGHTING).then(|| {
        let setup = LightSetup::new(
            &s.lights,
            |i| s.caps.on(GL_LIGHT0 + i as GLenum),
            s.light_model,
        );
        (setup, s.light_model.two_side)
    });
    Transform::new(TransformInputs {
        modelview: *s.modelview.top(),
        projection: *s.projection.top(),
        planes,
        tex,
        // The fog coordinate slot also carries |z_eye| for attenuated points; under
        // GL_FOG_COORD it holds the fog coordinate, which such points then take as
        // their distance (a combination left unmatched).
        fog: s.caps.on(GL_FOG) || s.point.attenuated(),
        fog_coord: s.fog.coord_source == GL_FOG_COORD,
        color_sum: s.caps.on(GL_COLOR_SUM),
        normalize: s.caps.on(GL_NORMALIZE),
        rescaling: s.caps.on(GL_RESCALE_NORMAL),
        lighting,
    })
}

/// Texture unit `unit`'s coordinate generation and texture matrix.
pub fn tex_coords(s: &State, unit: usize) -> TexCoords {
    let gens = [
        GL_TEXTURE_GEN_S,
        GL_TEXTURE_GEN_T,
        GL_TEXTURE_GEN_R,
        GL_TEXTURE_GEN_Q,
    ];
    TexCoords::new(
        &s.texture.units[unit].gen,
        gens.map(|g| s.caps.on_in(unit, g)),
        s.texture_matrices[unit].top(),
    )
}

/// What [`transform`] reads of the state, bit for bit: equal keys give equal
/// transforms. The key leaves the texture words of units that do not texture zero.
#[derive(Clone, Debug, PartialEq, Eq)]
struct TransformKey([u32; KEY_WORDS]);

/// The matrices (32 floats), the capabilities (128 bits and 16 per texture unit), the
/// user clip planes (6 × 4 doubles), the lights (8 × 24 floats), the light model and
/// flags (5), the texturing units (1) and [`TEX_WORDS`] per unit.
const KEY_WORDS: usize =
    32 + 4 + 4 + USER_PLANES * 8 + MAX_LIGHTS * 24 + 5 + 1 + TEX_UNITS * TEX_WORDS;

/// Per texture unit that textures: its texture matrix (16 floats) and texgen of S, T,
/// R and Q (a mode and two planes of 4 doubles each).
const TEX_WORDS: usize = 16 + 4 * (1 + 16);

impl TransformKey {
    fn of(s: &State, textured: u8) -> Self {
        let mut key = KeyWriter {
            words: [0; KEY_WORDS],
            at: 0,
        };
        key.floats(&s.modelview.top().to_cols_array());
        key.floats(&s.projection.top().to_cols_array());
        // Every capability: a superset of those read (clip planes, lights, lighting,
        // fog, normalizing), and cheaper to take whole than one by one.
        let (caps, units) = s.caps.bits();
        for word in 0..4 {
            key.push((caps >> (32 * word)) as u32);
        }
        for pair in units.chunks_exact(2) {
            key.push(u32::from(pair[0]) | u32::from(pair[1]) << 16);
        }
        for plane in &s.clip_planes {
            for c in plane {
                let bits = c.to_bits();
                key.push(bits as u32);
                key.push((bits >> 32) as u32);
            }
        }
        for light in &s.lights {
            key.floats(&light.ambient);
            key.floats(&light.diffuse);
            key.floats(&light.specular);
            key.floats(&light.position);
            key.floats(&light.spot_direction);
            key.floats(&[light.spot_exponent, light.spot_cutoff]);
            key.floats(&light.attenuation);
        }
        let model = &s.light_model;
        key.floats(&model.ambient);
        let flags = [
            model.local_viewer,
            model.two_side,
            model.separate_specular,
            s.fog.coord_source == GL_FOG_COORD,
            // Not a capability, but the fog coordinate is computed for it.
            s.point.attenuated(),
        ];
        key.push(
            flags
                .iter()
                .rev()
                .fold(0, |bits, &f| bits << 1 | u32::from(f)),
        );
        key.push(textured.into());
        for unit in 0..TEX_UNITS {
            if textured & 1 << unit == 0 {
                key.at += TEX_WORDS;
                continue;
            }
            key.floats(&s.texture_matrices[unit].top().to_cols_array());
            for gen in &s.texture.units[unit].gen {
                key.push(gen.mode);
                for c in gen.object_plane.iter().chain(&gen.eye_plane) {
                    let bits = c.to_bits();
                    key.push(bits as u32);
                    key.push((bits >> 32) as u32);
                }
            }
        }
        debug_assert_eq!(key.at, KEY_WORDS);
        TransformKey(key.words)
    }
}

/// Fills a [`TransformKey`].
struct KeyWriter {
    words: [u32; KEY_WORDS],
    at: usize,
}

impl KeyWriter {
    #[inline(always)]
    fn push(&mut self, bits: u32) {
        self.words[self.at] = bits;
        self.at += 1;
    }

    #[inline(always)]
    fn floats(&mut self, values: &[f32]) {
        for v in values {
            self.push(v.to_bits());
        }
    }
}

/// The last transform built for untextured and for textured batches, used again while
/// the state it was built from is unchanged: the strips of one mesh share it (building
/// one for each strip was a visible cost on the recording thread), and so a queue sees
/// that nothing came between them that ends a Mesa vbo draw.
#[derive(Clone, Debug, Default)]
pub struct TransformCache([Option<Cached>; 2]);

/// A transform, the key of the state it was built from, and the state's generation
/// when that key was last checked.
#[derive(Clone, Debug)]
struct Cached {
    key: Box<TransformKey>,
    generation: u64,
    transform: Arc<Transform>,
}

impl TransformCache {
    /// `transform(s, textured)`, built again only when `s` changed what it reads: not
    /// at all while the state has not changed, else when its key differs.
    pub fn get(&mut self, s: &Tracked, textured: u8) -> Arc<Transform> {
        let slot = &mut self.0[usize::from(textured != 0)];
        if let Some(cached) = slot {
            if cached.generation == s.generation() {
                return cached.transform.clone();
            }
        }
        let key = TransformKey::of(s, textured);
        if let Some(cached) = slot {
            if *cached.key == key {
                cached.generation = s.generation();
                return cached.transform.clone();
            }
        }
        let transform = Arc::new(transform(s, textured));
        *slot = Some(Cached {
            key: Box::new(key),
            generation: s.generation(),
            transform: transform.clone(),
        });
        transform
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::primitive::clip::ClipVertex;
    use crate::state::{Context, Visual};
    use crate::vertex::Vertex;

    #[test]
    fn repeated_normals_light_as_each_vertex_alone() {
        let mut s = Context::new(Visual::default()).state;
        s.caps.set(GL_LIGHTING, true);
        s.caps.set(GL_LIGHT0, true);
        s.modelview.top_mut().x_axis.y = 0.3;
        let transform = transform(&s, 0);
        let materials = [s.materials];
        // Runs of one normal, changes in one component, and -0.0 against 0.0 (without
        // GL_NORMALIZE, as the bits go on into lighting), across the 8-vertex lanes.
        let normals = [
            [0.0, 0.6, 0.8],
            [0.0, 0.6, 0.8],
            [0.0, 0.6, 0.8],
            [-0.0, 0.6, 0.8],
            [-0.0, 0.6, 0.8],
            [0.0, 0.6, 0.8],
            [0.5, -0.2, 0.9],
            [0.5, -0.2, 0.9],
            [0.5, -0.2, 0.91],
            [0.5, -0.2, 0.91],
            [0.0, 0.6, 0.8],
        ];
        let vertices: Vec<Vertex> = normals
            .iter()
            .enumerate()
            .map(|(i, &normal)| Vertex {
                position: [i as f32 * 0.1, 0.2, -1.0, 1.0],
                color: [1.0; 4],
                normal,
                tex_coord: [0.0, 0.0, 0.0, 1.0],
                edge_flag: true,
                material: 0,
                extras: 0,
            })
            .collect();
        let blank = ClipVertex::unlit([0.0; 4], [0.0; 4]);
        let mut together = vec![blank; vertices.len()];
        let tables = crate::vertex::Tables {
            materials: &materials,
            extras: &[],
        };
        transform.apply(tables, &vertices, &mut together);
        for (i, v) in vertices.iter().enumerate() {
            let mut alone = [blank];
            transform.apply(tables, std::slice::from_ref(v), &mut alone);
            let bits = |c: &ClipVertex| c.varyings.map(f32::to_bits);
            assert_eq!(
                bits(&together[i]),
                bits(&alone[0]),
                "vertex {i}: eye normal"
            );
            assert_eq!(together[i], alone[0], "vertex {i}");
        }
    }

    #[test]
    fn the_cached_transform_is_built_again_when_what_it_reads_changes() {
        let mut s = Context::new(Visual::default()).state;
        let mut cache = TransformCache::default();
        for textured in [0, 1] {
            let first = cache.get(&s, textured);
            assert!(
                Arc::ptr_eq(&first, &cache.get(&s, textured)),
                "unchanged: the same"
            );
        }
        assert!(
            !Arc::ptr_eq(&cache.get(&s, 0), &cache.get(&s, 1)),
            "textured and untextured transforms differ"
        );
        type Change = (&'static str, bool, fn(&mut State));
        let changes: [Change; 12] = [
            ("modelview", false, |s| s.modelview.top_mut().w_axis.x = 2.0),
            ("negative zero", false, |s| {
                s.modelview.top_mut().x_axis.y = -0.0
            }),
            ("projection", false, |s| {
                s.projection.top_mut().x_axis.x = 0.5
            }),
            ("lighting", false, |s| {
                s.caps.set(GL_LIGHTING, true);
            }),
            ("a light's place", false, |s| s.lights[3].position[1] = 7.0),
            ("a clip plane", false, |s| s.clip_planes[5][3] = 1e-300),
            ("two-sided lighting", false, |s| {
                s.light_model.two_side = true
            }),
            ("normalizing", false, |s| {
                s.caps.set(GL_NORMALIZE, true);
            }),
            ("point size attenuation", false, |s| {
                s.point.attenuation = [1.0, 0.5, 0.0]
            }),
            ("the texture matrix", true, |s| {
                s.texture_matrices[0].top_mut().y_axis.y = 3.0
            }),
            ("a texgen mode", true, |s| {
                s.texture.units[0].gen[1].mode = GL_SPHERE_MAP
            }),
            ("a texgen plane", true, |s| {
                s.texture.units[0].gen[3].eye_plane[2] = 0.25
            }),
        ];
        for (what, textured, change) in changes {
            let textured = u8::from(textured);
            let before = cache.get(&s, textured);
            change(&mut s);
            let after = cache.get(&s, textured);
            assert!(!Arc::ptr_eq(&before, &after), "{what} changed: built again");
            assert!(
                Arc::ptr_eq(&after, &cache.get(&s, textured)),
                "{what}: then kept"
            );
        }
    }
}
