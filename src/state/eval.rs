//! Evaluator state (GL 1.5 §5.1): the one- and two-dimensional maps of glMap1 / glMap2
//! and the grids of glMapGrid, with their errors and glGetMap queries.
//!
//! The control points are stored as Mesa's `_mesa_copy_map_points1f/2f` store them: f32
//! (glMap*d converts), packed `[u][v][component]`, with the domain's `1 / (u2 − u1)`
//! precomputed in f32, so the evaluation in `vertex::eval` can follow Mesa's arithmetic
//! bit for bit. The maps are not part of any glPushAttrib group (the spec's "—"); the
//! grids and enables are (GL_EVAL_BIT), so the grids live in [`super::State`].

use super::{bad_enum, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::types::GLenum;

/// GL_MAX_EVAL_ORDER, as in Mesa.
pub const MAX_EVAL_ORDER: i32 = 30;

/// The nine map targets of each dimension, in enum order from GL_MAP1_COLOR_4 /
/// GL_MAP2_COLOR_4: colour, index, normal, texture 1–4, vertex 3, vertex 4.
const TARGETS: usize = 9;

/// Components of each target, in [`TARGETS`] order.
const COMPONENTS: [usize; TARGETS] = [4, 1, 3, 1, 2, 3, 4, 3, 4];

/// The initial single control point of each target (GL 1.5 table 5.x).
const INITIAL: [[f32; 4]; TARGETS] = [
    [1.0, 1.0, 1.0, 1.0],
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// One evaluator map. A 1D map has `vorder` 1 and the v domain [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    pub uorder: usize,
    pub vorder: usize,
    pub u: [f32; 2],
    pub v: [f32; 2],
    /// `1 / (u2 − u1)` and `1 / (v2 − v1)` in f32, as Mesa keeps them.
    pub du: f32,
    pub dv: f32,
    /// Components per control point.
    pub size: usize,
    /// `uorder × vorder × size` values, `[u][v][component]`.
    pub points: Vec<f32>,
}

impl Map {
    fn initial(target: usize) -> Self {
        let size = COMPONENTS[target];
        Map {
            uorder: 1,
            vorder: 1,
            u: [0.0, 1.0],
            v: [0.0, 1.0],
            du: 1.0,
            dv: 1.0,
            size,
            points: INITIAL[target][..size].to_vec(),
        }
    }
}

/// Which map a GL_MAP1_* / GL_MAP2_* enum names: (2D?, index in [`TARGETS`] order).
pub fn map_target(target: GLenum) -> Option<(bool, usize)> {
    let index = |base: GLenum| {
        let i = target.wrapping_sub(base) as usize;
        (i < TARGETS).then_some(i)
    };
    index(GL_MAP1_COLOR_4)
        .map(|i| (false, i))
        .or_else(|| index(GL_MAP2_COLOR_4).map(|i| (true, i)))
}

/// Components of a map target's control points; None for other enums.
pub fn components(target: GLenum) -> Option<usize> {
    map_target(target).map(|(_, i)| COMPONENTS[i])
}

/// The evaluator maps of a context.
#[derive(Clone, Debug, PartialEq)]
pub struct Maps {
    pub map1: [Map; TARGETS],
    pub map2: [Map; TARGETS],
}

impl Default for Maps {
    fn default() -> Self {
        Maps {
            map1: std::array::from_fn(Map::initial),
            map2: std::array::from_fn(Map::initial),
        }
    }
}

impl Maps {
    /// The map a GL_MAP1_* / GL_MAP2_* enum names.
    pub fn get(&self, target: GLenum) -> Option<&Map> {
        let (two, i) = map_target(target)?;
        Some(if two { &self.map2[i] } else { &self.map1[i] })
    }
}

/// glMapGrid state (GL_EVAL_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grids {
    pub un1: i32,
    pub u1: [f32; 2],
    pub un2: i32,
    pub u2: [f32; 2],
    pub vn2: i32,
    pub v2: [f32; 2],
}

impl Default for Grids {
    fn default() -> Self {
        Grids {
            un1: 1,
            u1: [0.0, 1.0],
            un2: 1,
            u2: [0.0, 1.0],
            vn2: 1,
            v2: [0.0, 1.0],
        }
    }
}

impl Grids {
    /// Mesa's MapGrid1du / MapGrid2du / MapGrid2dv: `(end − start) / n` in f32.
    pub fn step(n: i32, range: [f32; 2]) -> f32 {
        (range[1] - range[0]) / n as f32
    }
}

/// The control points glMap1 / glMap2 read: `uorder` (× `vorder`) points of
/// `components(target)` values, `ustride` (`vstride`) values apart. The boundary copies
/// exactly these, packed, before the command runs or is recorded.
#[derive(Clone, Debug, PartialEq)]
pub struct MapPoints {
    pub target: GLenum,
    pub u: [f32; 2],
    pub uorder: i32,
    pub v: [f32; 2],
    pub vorder: i32,
    /// None: the C pointer was NULL.
    pub points: Option<Vec<f32>>,
}

/// Checks glMap1/glMap2's arguments in Mesa's order; returns the map's components.
/// `v` is None for glMap1.
pub fn check_map(
    target: GLenum,
    u: [f32; 2],
    ustride: i32,
    uorder: i32,
    v: Option<([f32; 2], i32, i32)>,
    has_points: bool,
) -> GlResult<usize> {
    if u[0] == u[1] {
        return Err(invalid_value("u1 equals u2"));
    }
    if let Some((v, _, _)) = v {
        if v[0] == v[1] {
            return Err(invalid_value("v1 equals v2"));
        }
    }
    let order_ok = |o: i32| (1..=MAX_EVAL_ORDER).contains(&o);
    if !order_ok(uorder) {
        return Err(invalid_value(format!(
            "order {uorder} is not in 1..={MAX_EVAL_ORDER}"
        )));
    }
    if let Some((_, _, vorder)) = v {
        if !order_ok(vorder) {
            return Err(invalid_value(format!(
                "v order {vorder} is not in 1..={MAX_EVAL_ORDER}"
            )));
        }
    }
    if !has_points {
        return Err(invalid_value("points is NULL"));
    }
    let Some(k) = map_target(target)
        .filter(|&(two, _)| two == v.is_some())
        .map(|(_, i)| COMPONENTS[i])
    else {
        return bad_enum("map target", target);
    };
    if ustride < k as i32 {
        return Err(invalid_value(format!("stride {ustride} is below {k}")));
    }
    if let Some((_, vstride, _)) = v {
        if vstride < k as i32 {
            return Err(invalid_value(format!("v stride {vstride} is below {k}")));
        }
    }
    Ok(k)
}

impl Context {
    /// glMap1 / glMap2 with the control points already copied (see [`MapPoints`]).
    pub fn map(&mut self, m: &MapPoints) -> GlResult {
        self.outside_begin_end()?;
        let two = m.vorder > 0;
        let k = check_map(
            m.target,
            m.u,
            i32::MAX,
            m.uorder,
            two.then_some((m.v, i32::MAX, m.vorder)),
            m.points.is_some(),
        )?;
        let Some(points) = m.points.clone() else {
            return Err(invalid_value("points is NULL"));
        };
        let (_, i) = map_target(m.target).expect("checked");
        let vorder = if two { m.vorder as usize } else { 1 };
        let map = Map {
            uorder: m.uorder as usize,
            vorder,
            u: m.u,
            v: if two { m.v } else { [0.0, 1.0] },
            du: 1.0 / (m.u[1] - m.u[0]),
            dv: if two { 1.0 / (m.v[1] - m.v[0]) } else { 1.0 },
            size: k,
            points,
        };
        if two {
            self.eval_maps.map2[i] = map;
        } else {
            self.eval_maps.map1[i] = map;
        }
        Ok(())
    }

    /// glMapGrid1 (`v` None) / glMapGrid2.
    pub fn map_grid(&mut self, un: i32, u: [f32; 2], v: Option<(i32, [f32; 2])>) -> GlResult {
        self.outside_begin_end()?;
        if un < 1 {
            return Err(invalid_value(format!("un {un} is below 1")));
        }
        let g = &mut self.state.grids;
        match v {
            None => (g.un1, g.u1) = (un, u),
            Some((vn, v)) => {
                if vn < 1 {
                    return Err(invalid_value(format!("vn {vn} is below 1")));
                }
                (g.un2, g.u2, g.vn2, g.v2) = (un, u, vn, v);
            }
        }
        Ok(())
    }

    /// glGetMap*: the values of `query` (GL_COEFF, GL_ORDER, GL_DOMAIN) of map `target`.
    pub fn get_map(&self, target: GLenum, query: GLenum) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        let Some(map) = self.eval_maps.get(target) else {
            return bad_enum("map target", target);
        };
        let two = map_target(target).is_some_and(|(two, _)| two);
        Ok(match (query, two) {
            (GL_COEFF, _) => map.points.clone(),
            (GL_ORDER, false) => vec![map.uorder as f32],
            (GL_ORDER, true) => vec![map.uorder as f32, map.vorder as f32],
            (GL_DOMAIN, false) => map.u.to_vec(),
            (GL_DOMAIN, true) => vec![map.u[0], map.u[1], map.v[0], map.v[1]],
            _ => return bad_enum("map query", query),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    #[test]
    fn map_errors_follow_mesa() {
        let mut c = Context::new(Visual::default());
        let m = |target, u: [f32; 2], uorder, points: Option<Vec<f32>>| MapPoints {
            target,
            u,
            uorder,
            v: [0.0, 1.0],
            vorder: 0,
            points,
        };
        let pts = Some(vec![0.0; 6]);
        let e = |c: &mut Context, m: MapPoints| c.map(&m).unwrap_err().code;
        assert_eq!(
            e(&mut c, m(GL_MAP1_VERTEX_3, [1.0, 1.0], 2, pts.clone())),
            GL_INVALID_VALUE
        );
        assert_eq!(
            e(&mut c, m(GL_MAP1_VERTEX_3, [0.0, 1.0], 31, pts.clone())),
            GL_INVALID_VALUE
        );
        assert_eq!(
            e(&mut c, m(GL_MAP1_VERTEX_3, [0.0, 1.0], 2, None)),
            GL_INVALID_VALUE
        );
        assert_eq!(
            e(&mut c, m(GL_MAP2_VERTEX_3, [0.0, 1.0], 2, pts.clone())),
            GL_INVALID_ENUM
        );
        c.map(&m(GL_MAP1_VERTEX_3, [0.0, 2.0], 2, pts)).unwrap();
        assert_eq!(
            c.get_map(GL_MAP1_VERTEX_3, GL_DOMAIN).unwrap(),
            vec![0.0, 2.0]
        );
        assert_eq!(c.get_map(GL_MAP1_VERTEX_3, GL_ORDER).unwrap(), vec![2.0]);
        assert_eq!(c.get_map(GL_MAP2_COLOR_4, GL_COEFF).unwrap(), vec![1.0; 4]);
        assert_eq!(
            c.get_map(GL_MAP2_COLOR_4, GL_ORDER).unwrap(),
            vec![1.0, 1.0]
        );
        assert_eq!(
            c.get_map(GL_MAP2_COLOR_4, GL_TRIANGLES).unwrap_err().code,
            GL_INVALID_ENUM
        );
    }
}
