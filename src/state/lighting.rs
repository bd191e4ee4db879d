//! The lighting commands: glLight, glMaterial, glLightModel, glColorMaterial and their
//! getters. Positions and spot directions are stored in eye coordinates, transformed by
//! the modelview matrix current at the call, as the spec says.

use super::{bad_enum, invalid_enum, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::types::GLenum;
use crate::vertex::lighting::{Material, MAX_LIGHTS};
use glam::Vec4;

/// Whether a parameter's integer form maps the integer range onto [-1, 1] (colours,
/// Mesa's INT_TO_FLOAT) rather than converting as a number.
pub fn is_color_param(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_AMBIENT
            | GL_DIFFUSE
            | GL_SPECULAR
            | GL_EMISSION
            | GL_AMBIENT_AND_DIFFUSE
            | GL_LIGHT_MODEL_AMBIENT
    )
}

/// The number of values of a glLight parameter, or None for an unknown one.
pub fn light_param_count(pname: GLenum) -> Option<usize> {
    Some(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => 4,
        GL_SPOT_DIRECTION => 3,
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => 1,
        _ => return None,
    })
}

/// The number of values of a glMaterial parameter.
pub fn material_param_count(pname: GLenum) -> Option<usize> {
    Some(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => 4,
        GL_SHININESS => 1,
        GL_COLOR_INDEXES => 3,
        _ => return None,
    })
}

/// The number of values of a glLightModel parameter.
pub fn light_model_param_count(pname: GLenum) -> Option<usize> {
    Some(match pname {
        GL_LIGHT_MODEL_AMBIENT => 4,
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => 1,
        _ => return None,
    })
}

fn light_index(light: GLenum) -> GlResult<usize> {
    let index = light.wrapping_sub(GL_LIGHT0) as usize;
    if index < MAX_LIGHTS {
        Ok(index)
    } else {
        Err(invalid_enum(format!(
            "light 0x{light:04X} must be GL_LIGHT0..GL_LIGHT7"
        )))
    }
}

/// Which faces (0 front, 1 back) a GL_FRONT / GL_BACK / GL_FRONT_AND_BACK argument names.
fn faces(face: GLenum) -> GlResult<&'static [usize]> {
    match face {
        GL_FRONT => Ok(&[0]),
        GL_BACK => Ok(&[1]),
        GL_FRONT_AND_BACK => Ok(&[0, 1]),
        _ => bad_enum("face", face),
    }
}

fn four(v: &[f32]) -> [f32; 4] {
    [v[0], v[1], v[2], v[3]]
}

/// The values of a parameter (`count` of them; None: an unknown parameter), padded to
/// four. A glLightf-style call (`scalar_call`) of a vector parameter sets it to
/// {param, 0, 0, 0}, as Mesa does: the spec says the scalar forms may only set
/// single-valued parameters but names no error, piglit's gl-1.0-beginend-coverage
/// expects none, and programs do write `glMaterialf(GL_FRONT, GL_AMBIENT, 0.1)`.
fn checked_values(
    count: Option<usize>,
    pname: GLenum,
    values: &[f32],
    scalar_call: bool,
) -> GlResult<[f32; 4]> {
    let count =
        count.ok_or_else(|| invalid_enum(format!("parameter 0x{pname:04X} is not accepted")))?;
    let given = if scalar_call { 1 } else { count };
    if values.len() < given.min(count) {
        return Err(invalid_value("too few values"));
    }
    let mut out = [0.0; 4];
    for (o, v) in out.iter_mut().zip(values.iter().take(given)) {
        *o = *v;
    }
    Ok(out)
}

impl Context {
    /// glLight*: `values` holds the parameter's values (the boundary reads as many as
    /// `light_param_count` says).
    pub fn light(
        &mut self,
        light: GLenum,
        pname: GLenum,
        values: &[f32],
        scalar_call: bool,
    ) -> GlResult {
        self.outside_begin_end()?;
        let index = light_index(light)?;
        let values = &checked_values(light_param_count(pname), pname, values, scalar_call)?[..];
        let modelview = *self.state.modelview.top();
        let l = &mut self.state.lights[index];
        let v = values[0];
        match pname {
            GL_AMBIENT => l.ambient = four(values),
            GL_DIFFUSE => l.diffuse = four(values),
            GL_SPECULAR => l.specular = four(values),
            GL_POSITION => l.position = (modelview * Vec4::from_array(four(values))).to_array(),
            GL_SPOT_DIRECTION => {
                let d = modelview * Vec4::new(values[0], values[1], values[2], 0.0);
                l.spot_direction = [d.x, d.y, d.z];
            }
            GL_SPOT_EXPONENT if (0.0..=128.0).contains(&v) => l.spot_exponent = v,
            GL_SPOT_CUTOFF if (0.0..=90.0).contains(&v) || v == 180.0 => l.spot_cutoff = v,
            GL_CONSTANT_ATTENUATION if v >= 0.0 => l.attenuation[0] = v,
            GL_LINEAR_ATTENUATION if v >= 0.0 => l.attenuation[1] = v,
            GL_QUADRATIC_ATTENUATION if v >= 0.0 => l.attenuation[2] = v,
            _ => return Err(invalid_value(format!("value {v} is out of range"))),
        }
        Ok(())
    }

    /// glGetLight*v: the values of one parameter (positions in eye coordinates).
    pub fn get_light(&self, light: GLenum, pname: GLenum) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        let l = &self.state.lights[light_index(light)?];
        Ok(match pname {
            GL_AMBIENT => l.ambient.to_vec(),
            GL_DIFFUSE => l.diffuse.to_vec(),
            GL_SPECULAR => l.specular.to_vec(),
            GL_POSITION => l.position.to_vec(),
            GL_SPOT_DIRECTION => l.spot_direction.to_vec(),
            GL_SPOT_EXPONENT => vec![l.spot_exponent],
            GL_SPOT_CUTOFF => vec![l.spot_cutoff],
            GL_CONSTANT_ATTENUATION => vec![l.attenuation[0]],
            GL_LINEAR_ATTENUATION => vec![l.attenuation[1]],
            GL_QUADRATIC_ATTENUATION => vec![l.attenuation[2]],
            _ => return bad_enum("light parameter", pname),
        })
    }

    /// glMaterial* (allowed between glBegin and glEnd, where it applies from the next
    /// vertex on). Parameters GL_COLOR_MATERIAL tracks stay with the current colour.
    pub fn material(
        &mut self,
        face: GLenum,
        pname: GLenum,
        values: &[f32],
        scalar_call: bool,
    ) -> GlResult {
        let faces = faces(face)?;
        let values = &checked_values(material_param_count(pname), pname, values, scalar_call)?[..];
        if pname == GL_SHININESS && !(0.0..=128.0).contains(&values[0]) {
            return Err(invalid_value(format!(
                "shininess {} is outside [0, 128]",
                values[0]
            )));
        }
        let tracked = self.tracked_by_color_material();
        for &f in faces {
            let m = &mut self.state.materials_mut()[f];
            let set = |param: GLenum, slot: &mut [f32; 4]| {
                if !tracked.clone().any(|t| t == (f, param)) {
                    *slot = four(values);
                }
            };
            match pname {
                GL_AMBIENT => set(GL_AMBIENT, &mut m.ambient),
                GL_DIFFUSE => set(GL_DIFFUSE, &mut m.diffuse),
                GL_SPECULAR => set(GL_SPECULAR, &mut m.specular),
                GL_EMISSION => set(GL_EMISSION, &mut m.emission),
                GL_AMBIENT_AND_DIFFUSE => {
                    set(GL_AMBIENT, &mut m.ambient);
                    set(GL_DIFFUSE, &mut m.diffuse);
                }
                GL_SHININESS => m.shininess = values[0],
                _ => m.color_indexes = [values[0], values[1], values[2]],
            }
        }
        self.immediate.material_changed(&self.state.materials);
        Ok(())
    }

    /// glGetMaterial*v of GL_FRONT or GL_BACK.
    pub fn get_material(&self, face: GLenum, pname: GLenum) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        let m: &Material = match face {
            GL_FRONT => &self.state.materials[0],
            GL_BACK => &self.state.materials[1],
            _ => return bad_enum("face", face),
        };
        Ok(match pname {
            GL_AMBIENT => m.ambient.to_vec(),
            GL_DIFFUSE => m.diffuse.to_vec(),
            GL_SPECULAR => m.specular.to_vec(),
            GL_EMISSION => m.emission.to_vec(),
            GL_SHININESS => vec![m.shininess],
            GL_COLOR_INDEXES => m.color_indexes.to_vec(),
            _ => return bad_enum("material parameter", pname),
        })
    }

    pub fn light_model(&mut self, pname: GLenum, values: &[f32], scalar_call: bool) -> GlResult {
        self.outside_begin_end()?;
        let values =
            &checked_values(light_model_param_count(pname), pname, values, scalar_call)?[..];
        let model = &mut self.state.light_model;
        match pname {
            GL_LIGHT_MODEL_AMBIENT => model.ambient = four(values),
            GL_LIGHT_MODEL_LOCAL_VIEWER => model.local_viewer = values[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => model.two_side = values[0] != 0.0,
            _ => {
                model.separate_specular = match values[0] as GLenum {
                    GL_SINGLE_COLOR => false,
                    GL_SEPARATE_SPECULAR_COLOR => true,
                    other => return bad_enum("colour control", other),
                }
            }
        }
        Ok(())
    }

    pub fn color_material(&mut self, face: GLenum, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        faces(face)?;
        if !matches!(
            mode,
            GL_EMISSION | GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE
        ) {
            return bad_enum("colour material mode", mode);
        }
        self.state.color_material = (face, mode);
        self.apply_color_material();
        Ok(())
    }

    /// The (face index, parameter) pairs GL_COLOR_MATERIAL is tracking now.
    /// (An iterator over static tables, not a Vec: glColor calls this for every vertex
    /// while GL_COLOR_MATERIAL is on.)
    fn tracked_by_color_material(&self) -> impl Iterator<Item = (usize, GLenum)> + Clone {
        let (face, mode) = self.state.color_material;
        let on = self.state.caps.on(GL_COLOR_MATERIAL);
        let params = tracked_params(mode);
        let faces = if on { faces(face).unwrap_or(&[]) } else { &[] };
        faces
            .iter()
            .flat_map(move |&f| params.iter().map(move |&p| (f, p)))
    }

    /// Copies the current colour into the tracked material parameters (when
    /// GL_COLOR_MATERIAL is on). Called when the colour, the mode or the enable changes.
    pub fn apply_color_material(&mut self) {
        // Straight loops rather than `tracked_by_color_material`'s iterator: this runs
        // at every glColor (quad_strips_color: about 190 instructions a call that way).
        let (face, mode) = self.state.color_material;
        if !self.state.caps.on(GL_COLOR_MATERIAL) {
            return;
        }
        let Ok(faces) = faces(face) else {
            return;
        };
        let color = self.state.current.color;
        let materials = self.state.materials_mut();
        for &f in faces {
            let m = &mut materials[f];
            for &param in tracked_params(mode) {
                *match param {
                    GL_AMBIENT => &mut m.ambient,
                    GL_DIFFUSE => &mut m.diffuse,
                    GL_SPECULAR => &mut m.specular,
                    _ => &mut m.emission,
                } = color;
            }
        }
        self.immediate.material_changed(&self.state.materials);
    }
}

/// The material parameters GL_COLOR_MATERIAL's `mode` makes follow the colour.
fn tracked_params(mode: GLenum) -> &'static [GLenum] {
    match mode {
        GL_AMBIENT_AND_DIFFUSE => &[GL_AMBIENT, GL_DIFFUSE],
        GL_AMBIENT => &[GL_AMBIENT],
        GL_DIFFUSE => &[GL_DIFFUSE],
        GL_SPECULAR => &[GL_SPECULAR],
        _ => &[GL_EMISSION],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    /// glLightf-style calls of vector parameters set {param, 0, 0, 0}, as Mesa 22.3 does
    /// (measured; the spec names no error).
    #[test]
    fn scalar_forms_set_vector_parameters_as_mesa_does() {
        let mut c = Context::new(Visual::default());
        c.light(GL_LIGHT0, GL_POSITION, &[1.0], true).unwrap();
        assert_eq!(c.state.lights[0].position, [1.0, 0.0, 0.0, 0.0]);
        c.light_model(GL_LIGHT_MODEL_AMBIENT, &[0.5], true).unwrap();
        assert_eq!(c.state.light_model.ambient, [0.5, 0.0, 0.0, 0.0]);
        c.material(GL_FRONT, GL_AMBIENT, &[0.25], true).unwrap();
        assert_eq!(c.state.materials[0].ambient, [0.25, 0.0, 0.0, 0.0]);
        c.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[45.0], true).unwrap();
        let err = c
            .light(GL_LIGHT0, GL_SPOT_CUTOFF, &[95.0], true)
            .unwrap_err();
        assert_eq!(err.code, GL_INVALID_VALUE);
    }
}
