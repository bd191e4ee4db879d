//! The matrix stacks of glMatrixMode / glPushMatrix / glPopMatrix and the operations that
//! multiply the current matrix (glRotate, glFrustum, ...), computed in f32 as Mesa does.

use super::error::{invalid_value, GlError, GlResult};
use crate::enums::*;
use glam::{Mat4, Vec3};

/// A stack whose top is the current matrix. `depth` is the spec's maximum stack depth.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max_depth: usize,
}

impl MatrixStack {
    pub fn new(max_depth: usize) -> Self {
        MatrixStack {
            stack: vec![Mat4::IDENTITY],
            max_depth,
        }
    }

    pub fn top(&self) -> &Mat4 {
        self.stack.last().expect("a matrix stack is never empty")
    }

    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack
            .last_mut()
            .expect("a matrix stack is never empty")
    }

    pub fn depth(&self) -> usize {
        self.stack.len()
    }

    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    pub fn push(&mut self) -> GlResult {
        if self.stack.len() >= self.max_depth {
            return Err(GlError::new(
                GL_STACK_OVERFLOW,
                format!("the stack already holds its maximum of {}", self.max_depth),
            ));
        }
        let top = *self.top();
        self.stack.push(top);
        Ok(())
    }

    pub fn pop(&mut self) -> GlResult {
        if self.stack.len() <= 1 {
            return Err(GlError::new(
                GL_STACK_UNDERFLOW,
                "the stack holds only the current matrix",
            ));
        }
        self.stack.pop();
        Ok(())
    }

    /// Multiplies the current matrix on the right: M ← M · m.
    pub fn multiply(&mut self, m: &Mat4) {
        let top = self.top_mut();
        *top *= *m;
    }
}

/// A column-major matrix from 16 values as glLoadMatrix takes them.
pub fn from_column_major(values: &[f32; 16]) -> Mat4 {
    Mat4::from_cols_array(values)
}

/// glRotate's matrix: `angle` degrees about (x, y, z), which the spec normalises.
/// A zero axis gives the identity, as in Mesa.
pub fn rotation(angle_degrees: f32, x: f32, y: f32, z: f32) -> Mat4 {
    let axis = Vec3::new(x, y, z);
    let length = axis.length();
    if length == 0.0 || !length.is_finite() {
        return Mat4::IDENTITY;
    }
    let (s, c) = angle_degrees.to_radians().sin_cos();
    let a = axis / length;
    let t = 1.0 - c;
    Mat4::from_cols_array(&[
        a.x * a.x * t + c,
        a.y * a.x * t + a.z * s,
        a.x * a.z * t - a.y * s,
        0.0,
        a.x * a.y * t - a.z * s,
        a.y * a.y * t + c,
        a.y * a.z * t + a.x * s,
        0.0,
        a.x * a.z * t + a.y * s,
        a.y * a.z * t - a.x * s,
        a.z * a.z * t + c,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
    ])
}

/// glFrustum's matrix, or GL_INVALID_VALUE for the cases the spec names.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult<Mat4> {
    if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
        return Err(invalid_value(format!(
            "needs near > 0, far > 0, left != right, bottom != top, near != far \
             (got {l}, {r}, {b}, {t}, {n}, {f})"
        )));
    }
    let (x, y) = (2.0 * n / (r - l), 2.0 * n / (t - b));
    let (a, bb) = ((r + l) / (r - l), (t + b) / (t - b));
    let (c, d) = (-(f + n) / (f - n), -(2.0 * f * n) / (f - n));
    Ok(mat_from_rows_f64([
        [x, 0.0, a, 0.0],
        [0.0, y, bb, 0.0],
        [0.0, 0.0, c, d],
        [0.0, 0.0, -1.0, 0.0],
    ]))
}

/// glOrtho's matrix, or GL_INVALID_VALUE when a pair of planes coincides.
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult<Mat4> {
    if l == r || b == t || n == f {
        return Err(invalid_value(format!(
            "needs left != right, bottom != top, near != far (got {l}, {r}, {b}, {t}, {n}, {f})"
        )));
    }
    Ok(mat_from_rows_f64([
        [2.0 / (r - l), 0.0, 0.0, -(r + l) / (r - l)],
        [0.0, 2.0 / (t - b), 0.0, -(t + b) / (t - b)],
        [0.0, 0.0, -2.0 / (f - n), -(f + n) / (f - n)],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

fn mat_from_rows_f64(rows: [[f64; 4]; 4]) -> Mat4 {
    let mut cols = [0f32; 16];
    for (r, row) in rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            cols[c * 4 + r] = *v as f32;
        }
    }
    Mat4::from_cols_array(&cols)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_about_z_by_90_maps_x_to_y() {
        let m = rotation(90.0, 0.0, 0.0, 2.0);
        let v = m * glam::Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((v.x).abs() < 1e-6 && (v.y - 1.0).abs() < 1e-6);
    }

    #[test]
    fn ortho_maps_box_to_unit_cube() {
        let m = ortho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0).unwrap();
        let v = m * glam::Vec4::new(320.0, 240.0, 1.0, 1.0);
        assert_eq!((v.x, v.y, v.z), (1.0, 1.0, -1.0));
        assert!(ortho(1.0, 1.0, 0.0, 1.0, 0.0, 1.0).is_err());
    }

    #[test]
    fn frustum_rejects_bad_planes_and_projects_near_plane() {
        assert!(frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0).is_err());
        assert!(frustum(-1.0, 1.0, -1.0, 1.0, 1.0, -10.0).is_err());
        let m = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        let v = m * glam::Vec4::new(1.0, 1.0, -1.0, 1.0);
        let ndc = [v.x / v.w, v.y / v.w, v.z / v.w];
        assert!(ndc
            .iter()
            .zip([1.0, 1.0, -1.0])
            .all(|(a, b)| (a - b).abs() < 1e-6));
    }

    #[test]
    fn stack_limits() {
        let mut s = MatrixStack::new(2);
        assert!(s.pop().is_err());
        s.push().unwrap();
        assert_eq!(s.push().unwrap_err().code, GL_STACK_OVERFLOW);
        s.pop().unwrap();
        assert_eq!(s.depth(), 1);
    }
}
