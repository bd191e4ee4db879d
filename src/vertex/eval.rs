//! Evaluators' arithmetic (GL 1.5 §5.1): points and derivatives of Bézier curves and
//! patches, for glEvalCoord, glEvalPoint and glEvalMesh (`state::eval`), which turn the
//! enabled maps into vertices through the immediate-mode path.
//!
//! The arithmetic is Mesa's (`math/m_eval.c`, `vbo/vbo_exec_eval.c`), in f32 and in the
//! same order, so positions come out bit-identical: curves and plain surface points by
//! the Horner scheme, surface points with GL_AUTO_NORMAL by de Casteljau, which also
//! yields the partial derivatives whose cross product (normalised with `1/sqrt`) is the
//! normal.

/// GL_MAX_EVAL_ORDER, as in Mesa.
pub const MAX_EVAL_ORDER: i32 = 30;

const MAX_ORDER: usize = MAX_EVAL_ORDER as usize;

/// Mesa's `inv_tab`: 1/i in f32.
fn inv(i: usize) -> f32 {
    1.0 / i as f32
}

/// A point on the Bézier curve of `order` control points of `dim` values in `cp`
/// (Mesa's `_math_horner_bezier_curve`).
pub fn horner_curve(cp: &[f32], out: &mut [f32], t: f32, dim: usize, order: usize) {
    if order < 2 {
        out[..dim].copy_from_slice(&cp[..dim]);
        return;
    }
    let mut bincoeff = (order - 1) as f32;
    let s = 1.0 - t;
    for k in 0..dim {
        out[k] = s * cp[k] + bincoeff * t * cp[dim + k];
    }
    let mut powert = t * t;
    for i in 2..order {
        bincoeff *= (order - i) as f32;
        bincoeff *= inv(i);
        let p = &cp[i * dim..];
        for k in 0..dim {
            out[k] = s * out[k] + bincoeff * powert * p[k];
        }
        powert *= t;
    }
}

/// A point on a tensor-product Bézier surface (Mesa's `_math_horner_bezier_surf`).
pub fn horner_surf(cn: &[f32], out: &mut [f32], u: f32, v: f32, dim: usize, uo: usize, vo: usize) {
    let mut cp = [0.0f32; MAX_ORDER * 4];
    let uinc = vo * dim;
    if vo > uo {
        if uo < 2 {
            return horner_curve(cn, out, v, dim, vo);
        }
        // The control polygon of the curve in v at parameter u.
        for j in 0..vo {
            let mut bincoeff = (uo - 1) as f32;
            let s = 1.0 - u;
            let ucp = &cn[j * dim..];
            for k in 0..dim {
                cp[j * dim + k] = s * ucp[k] + bincoeff * u * ucp[uinc + k];
            }
            let mut poweru = u * u;
            for i in 2..uo {
                bincoeff *= (uo - i) as f32;
                bincoeff *= inv(i);
                let p = &ucp[i * uinc..];
                for k in 0..dim {
                    cp[j * dim + k] = s * cp[j * dim + k] + bincoeff * poweru * p[k];
                }
                poweru *= u;
            }
        }
        horner_curve(&cp, out, v, dim, vo);
    } else if vo > 1 {
        for i in 0..uo {
            horner_curve(&cn[i * uinc..], &mut cp[i * dim..], v, dim, vo);
        }
        horner_curve(&cp, out, u, dim, uo);
    } else {
        horner_curve(cn, out, u, dim, uo);
    }
}

/// A point on a Bézier surface and its partial derivative directions (unscaled), by
/// de Casteljau (Mesa's `_math_de_casteljau_surf`, case by case). `shape`: the values
/// per control point and the u and v orders.
pub fn de_casteljau_surf(
    cn: &[f32],
    out: &mut [f32; 4],
    du: &mut [f32; 4],
    dv: &mut [f32; 4],
    u: f32,
    v: f32,
    [dim, uo, vo]: [usize; 3],
) {
    // Mesa's scratch net, indexed [i][j] with row length vorder (its rows alias as
    // Mesa's do), with room for the widest index any case below uses.
    let mut dcn = vec![0.0f32; uo * vo + 3 * vo + 3];
    let (us, vs) = (1.0 - u, 1.0 - v);
    let minorder = uo.min(vo);
    let uinc = vo * dim;
    // An order-1 direction has no second row or column; Mesa reads past its control
    // points there, softgl reads 0.
    let cn_at = |i: usize, j: usize, k: usize| {
        if i < uo && j < vo {
            cn[i * uinc + j * dim + k]
        } else {
            0.0
        }
    };
    let dc = vo;
    macro_rules! d {
        ($i:expr, $j:expr) => {
            dcn[($i) * dc + ($j)]
        };
    }
    if minorder < 3 {
        if uo == vo {
            for k in 0..dim {
                du[k] =
                    vs * (cn_at(1, 0, k) - cn_at(0, 0, k)) + v * (cn_at(1, 1, k) - cn_at(0, 1, k));
                dv[k] =
                    us * (cn_at(0, 1, k) - cn_at(0, 0, k)) + u * (cn_at(1, 1, k) - cn_at(1, 0, k));
                out[k] = us * (vs * cn_at(0, 0, k) + v * cn_at(0, 1, k))
                    + u * (vs * cn_at(1, 0, k) + v * cn_at(1, 1, k));
            }
        } else if minorder == uo {
            for k in 0..dim {
                d!(1, 0) = cn_at(1, 0, k) - cn_at(0, 0, k);
                d!(0, 0) = us * cn_at(0, 0, k) + u * cn_at(1, 0, k);
                for j in 0..vo - 1 {
                    d!(1, j + 1) = cn_at(1, j + 1, k) - cn_at(0, j + 1, k);
                    d!(1, j) = vs * d!(1, j) + v * d!(1, j + 1);
                    d!(0, j + 1) = us * cn_at(0, j + 1, k) + u * cn_at(1, j + 1, k);
                    d!(0, j) = vs * d!(0, j) + v * d!(0, j + 1);
                }
                for h in minorder..vo - 1 {
                    for j in 0..vo - h {
                        d!(1, j) = vs * d!(1, j) + v * d!(1, j + 1);
                        d!(0, j) = vs * d!(0, j) + v * d!(0, j + 1);
                    }
                }
                dv[k] = d!(0, 1) - d!(0, 0);
                du[k] = vs * d!(1, 0) + v * d!(1, 1);
                out[k] = vs * d!(0, 0) + v * d!(0, 1);
            }
        } else {
            for k in 0..dim {
                d!(0, 1) = cn_at(0, 1, k) - cn_at(0, 0, k);
                d!(0, 0) = vs * cn_at(0, 0, k) + v * cn_at(0, 1, k);
                for i in 0..uo - 1 {
                    d!(i + 1, 1) = cn_at(i + 1, 1, k) - cn_at(i + 1, 0, k);
                    d!(i, 1) = us * d!(i, 1) + u * d!(i + 1, 1);
                    d!(i + 1, 0) = vs * cn_at(i + 1, 0, k) + v * cn_at(i + 1, 1, k);
                    d!(i, 0) = us * d!(i, 0) + u * d!(i + 1, 0);
                }
                for h in minorder..uo - 1 {
                    for i in 0..uo - h {
                        d!(i, 1) = us * d!(i, 1) + u * d!(i + 1, 1);
                        d!(i, 0) = us * d!(i, 0) + u * d!(i + 1, 0);
                    }
                }
                du[k] = d!(1, 0) - d!(0, 0);
                dv[k] = us * d!(0, 1) + u * d!(1, 1);
                out[k] = us * d!(0, 0) + u * d!(1, 0);
            }
        }
        return;
    }
    for k in 0..dim {
        // The first bilinear step, then the others up to the second last.
        for i in 0..uo - 1 {
            d!(i, 0) = us * cn_at(i, 0, k) + u * cn_at(i + 1, 0, k);
            for j in 0..vo - 1 {
                d!(i, j + 1) = us * cn_at(i, j + 1, k) + u * cn_at(i + 1, j + 1, k);
                d!(i, j) = vs * d!(i, j) + v * d!(i, j + 1);
            }
        }
        for h in 2..minorder - 1 {
            for i in 0..uo - h {
                d!(i, 0) = us * d!(i, 0) + u * d!(i + 1, 0);
                for j in 0..vo - h {
                    d!(i, j + 1) = us * d!(i, j + 1) + u * d!(i + 1, j + 1);
                    d!(i, j) = vs * d!(i, j) + v * d!(i, j + 1);
                }
            }
        }
        if uo == vo {
            du[k] = vs * (d!(1, 0) - d!(0, 0)) + v * (d!(1, 1) - d!(0, 1));
            dv[k] = us * (d!(0, 1) - d!(0, 0)) + u * (d!(1, 1) - d!(1, 0));
            out[k] = us * (vs * d!(0, 0) + v * d!(0, 1)) + u * (vs * d!(1, 0) + v * d!(1, 1));
        } else if minorder == uo {
            d!(2, 0) = d!(1, 0) - d!(0, 0);
            d!(0, 0) = us * d!(0, 0) + u * d!(1, 0);
            for j in 0..vo - 1 {
                d!(2, j + 1) = d!(1, j + 1) - d!(0, j + 1);
                d!(2, j) = vs * d!(2, j) + v * d!(2, j + 1);
                d!(0, j + 1) = us * d!(0, j + 1) + u * d!(1, j + 1);
                d!(0, j) = vs * d!(0, j) + v * d!(0, j + 1);
            }
            for h in minorder..vo - 1 {
                for j in 0..vo - h {
                    d!(2, j) = vs * d!(2, j) + v * d!(2, j + 1);
                    d!(0, j) = vs * d!(0, j) + v * d!(0, j + 1);
                }
            }
            dv[k] = d!(0, 1) - d!(0, 0);
            du[k] = vs * d!(2, 0) + v * d!(2, 1);
            out[k] = vs * d!(0, 0) + v * d!(0, 1);
        } else {
            d!(0, 2) = d!(0, 1) - d!(0, 0);
            d!(0, 0) = vs * d!(0, 0) + v * d!(0, 1);
            for i in 0..uo - 1 {
                d!(i + 1, 2) = d!(i + 1, 1) - d!(i + 1, 0);
                d!(i, 2) = us * d!(i, 2) + u * d!(i + 1, 2);
                d!(i + 1, 0) = vs * d!(i + 1, 0) + v * d!(i + 1, 1);
                d!(i, 0) = us * d!(i, 0) + u * d!(i + 1, 0);
            }
            for h in minorder..uo - 1 {
                for i in 0..uo - h {
                    d!(i, 2) = us * d!(i, 2) + u * d!(i + 1, 2);
                    d!(i, 0) = us * d!(i, 0) + u * d!(i + 1, 0);
                }
            }
            du[k] = d!(1, 0) - d!(0, 0);
            dv[k] = us * d!(0, 2) + u * d!(1, 2);
            out[k] = us * d!(0, 0) + u * d!(1, 0);
        }
    }
}

/// Mesa's CROSS3 then NORMALIZE_3FV (`v * (1 / sqrt(|v|²))`, unchanged when zero).
pub fn normal_of(du: &[f32; 4], dv: &[f32; 4]) -> [f32; 3] {
    let n = [
        du[1] * dv[2] - du[2] * dv[1],
        du[2] * dv[0] - du[0] * dv[2],
        du[0] * dv[1] - du[1] * dv[0],
    ];
    let len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if len == 0.0 {
        return n;
    }
    let inv = 1.0 / len.sqrt();
    n.map(|x| x * inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curves_interpolate_their_end_points() {
        let cp = [0.0, 0.0, 1.0, 2.0, 3.0, 0.0, 4.0, 4.0];
        let mut out = [0.0; 2];
        horner_curve(&cp, &mut out, 0.0, 2, 4);
        assert_eq!(out, [0.0, 0.0]);
        horner_curve(&cp, &mut out, 1.0, 2, 4);
        assert_eq!(out, [4.0, 4.0]);
        // A cubic at t = 1/2: (b0 + 3 b1 + 3 b2 + b3) / 8.
        horner_curve(&cp, &mut out, 0.5, 2, 4);
        assert_eq!(out, [2.0, 1.25]);
    }

    #[test]
    fn a_flat_patch_has_the_plane_normal() {
        // A bicubic patch in z = 0 spanning [0, 3]²: the normal is +z, the point (u, v)·3.
        let mut cn = Vec::new();
        for i in 0..4 {
            for j in 0..4 {
                cn.extend([i as f32, j as f32, 0.0]);
            }
        }
        let (mut p, mut du, mut dv) = ([0.0, 0.0, 0.0, 1.0], [0.0; 4], [0.0; 4]);
        de_casteljau_surf(&cn, &mut p, &mut du, &mut dv, 0.5, 0.25, [3, 4, 4]);
        assert_eq!(&p[..3], &[1.5, 0.75, 0.0]);
        assert_eq!(normal_of(&du, &dv), [0.0, 0.0, 1.0]);
        let mut q = [0.0, 0.0, 0.0, 1.0];
        horner_surf(&cn, &mut q, 0.5, 0.25, 3, 4, 4);
        assert_eq!(q, p);
        // Unequal orders take the other branches.
        let cn2: Vec<f32> = (0..2)
            .flat_map(|i| (0..4).flat_map(move |j| [i as f32, j as f32, 0.0]))
            .collect();
        de_casteljau_surf(&cn2, &mut p, &mut du, &mut dv, 0.5, 0.5, [3, 2, 4]);
        assert_eq!(&p[..3], &[0.5, 1.5, 0.0]);
        assert_eq!(normal_of(&du, &dv), [0.0, 0.0, 1.0]);
    }
}
