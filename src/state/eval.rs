//! Evaluator state (GL 1.5 §5.1): the one- and two-dimensional maps of glMap1 / glMap2
//! and the grids of glMapGrid, with their errors and glGetMap queries; and glEvalCoord,
//! glEvalPoint and glEvalMesh, which evaluate the enabled maps (`vertex::eval`'s
//! arithmetic) into vertices through the immediate-mode path. As in Mesa, an evaluated
//! colour, normal or texture coordinate belongs to that vertex only: the current values
//! are restored afterwards. Index maps are ignored (an RGBA context has no use for
//! them; Mesa's vbo ignores them too). glEvalMesh steps its parameter by repeated
//! addition of the grid step, as Mesa's `vbo_exec_EvalMesh*`.
//!
//! The control points are stored as Mesa's `_mesa_copy_map_points1f/2f` store them: f32
//! (glMap*d converts), packed `[u][v][component]`, with the domain's `1 / (u2 − u1)`
//! precomputed in f32, so the evaluation in `vertex::eval` can follow Mesa's arithmetic
//! bit for bit. The maps are not part of any glPushAttrib group (the spec's "—"); the
//! grids and enables are (GL_EVAL_BIT), so the grids live in [`super::State`].

use super::{bad_enum, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::types::GLenum;
pub use crate::vertex::eval::MAX_EVAL_ORDER;
use crate::vertex::eval::{de_casteljau_surf, horner_curve, horner_surf, normal_of};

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

/// The enabled map of the first enabled target in `targets` (most preferred first).
fn enabled<'a>(c: &'a Context, targets: &[GLenum]) -> Option<&'a Map> {
    targets
        .iter()
        .find(|&&t| c.state.caps.on(t))
        .and_then(|&t| c.eval_maps.get(t))
}

/// The maps Mesa evaluates, per attribute: (colour, texture, normal, vertex).
fn active(c: &Context, two: bool) -> [Option<Map>; 4] {
    let t = |one: GLenum, two_d: GLenum| if two { two_d } else { one };
    [
        enabled(c, &[t(GL_MAP1_COLOR_4, GL_MAP2_COLOR_4)]),
        enabled(
            c,
            &[
                t(GL_MAP1_TEXTURE_COORD_4, GL_MAP2_TEXTURE_COORD_4),
                t(GL_MAP1_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_3),
                t(GL_MAP1_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_2),
                t(GL_MAP1_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_1),
            ],
        ),
        enabled(c, &[t(GL_MAP1_NORMAL, GL_MAP2_NORMAL)]),
        enabled(
            c,
            &[
                t(GL_MAP1_VERTEX_4, GL_MAP2_VERTEX_4),
                t(GL_MAP1_VERTEX_3, GL_MAP2_VERTEX_3),
            ],
        ),
    ]
    .map(|m| m.cloned())
}

impl Context {
    /// Sets the evaluated attributes of one vertex, emits it, and restores the current
    /// attributes. `eval(map, out)` evaluates a map at the parameters.
    fn emit_evaluated(
        &mut self,
        maps: [Option<Map>; 4],
        auto_normal: Option<[f32; 3]>,
        position: Option<[f32; 4]>,
        eval: impl Fn(&Map, &mut [f32; 4]),
    ) {
        let saved = self.state.current;
        let [color, tex, normal, _] = &maps;
        let value = |m: &Map| {
            let mut out = [0.0, 0.0, 0.0, 1.0];
            eval(m, &mut out);
            out
        };
        if let Some(m) = color {
            self.color(value(m));
        }
        if let Some(m) = tex {
            self.tex_coord(0, value(m));
        }
        if let Some(m) = normal {
            let n = value(m);
            self.normal([n[0], n[1], n[2]]);
        }
        if let Some(n) = auto_normal {
            self.normal(n);
        }
        if let Some(p) = position {
            self.vertex(p);
        }
        let color_changed = color.is_some();
        self.state.current = saved;
        if color_changed {
            self.color(saved.color);
        }
    }

    /// glEvalCoord1.
    pub fn eval_coord1(&mut self, u: f32) -> GlResult {
        let maps = active(self, false);
        let position = maps[3].as_ref().map(|m| {
            let mut p = [0.0, 0.0, 0.0, 1.0];
            horner_curve(&m.points, &mut p, (u - m.u[0]) * m.du, m.size, m.uorder);
            p
        });
        self.emit_evaluated(maps, None, position, |m, out| {
            horner_curve(&m.points, out, (u - m.u[0]) * m.du, m.size, m.uorder)
        });
        Ok(())
    }

    /// glEvalCoord2.
    pub fn eval_coord2(&mut self, u: f32, v: f32) -> GlResult {
        let maps = active(self, true);
        let params = |m: &Map| ((u - m.u[0]) * m.du, (v - m.v[0]) * m.dv);
        let mut auto_normal = None;
        let position = maps[3].as_ref().map(|m| {
            let (uu, vv) = params(m);
            let mut p = [0.0, 0.0, 0.0, 1.0];
            if self.state.caps.on(GL_AUTO_NORMAL) {
                let (mut du, mut dv) = ([0.0; 4], [0.0; 4]);
                de_casteljau_surf(
                    &m.points,
                    &mut p,
                    &mut du,
                    &mut dv,
                    uu,
                    vv,
                    [m.size, m.uorder, m.vorder],
                );
                if m.size == 4 {
                    for k in 0..3 {
                        du[k] = du[k] * p[3] - du[3] * p[k];
                        dv[k] = dv[k] * p[3] - dv[3] * p[k];
                    }
                }
                auto_normal = Some(normal_of(&du, &dv));
            } else {
                horner_surf(&m.points, &mut p, uu, vv, m.size, m.uorder, m.vorder);
            }
            p
        });
        self.emit_evaluated(maps, auto_normal, position, |m, out| {
            let (uu, vv) = params(m);
            horner_surf(&m.points, out, uu, vv, m.size, m.uorder, m.vorder)
        });
        Ok(())
    }

    /// glEvalPoint1: the grid's i-th parameter, `i · du + u1`.
    pub fn eval_point1(&mut self, i: i32) -> GlResult {
        let g = self.state.grids;
        let du = Grids::step(g.un1, g.u1);
        self.eval_coord1(i as f32 * du + g.u1[0])
    }

    /// glEvalPoint2.
    pub fn eval_point2(&mut self, i: i32, j: i32) -> GlResult {
        let g = self.state.grids;
        let du = Grids::step(g.un2, g.u2);
        let dv = Grids::step(g.vn2, g.v2);
        self.eval_coord2(i as f32 * du + g.u2[0], j as f32 * dv + g.v2[0])
    }

    /// glEvalMesh1: GL_POINTS or one GL_LINE_STRIP over grid points i1..=i2.
    pub fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) -> GlResult {
        self.outside_begin_end()?;
        let prim = match mode {
            GL_POINT => GL_POINTS,
            GL_LINE => GL_LINE_STRIP,
            _ => return bad_enum("mesh mode", mode),
        };
        if !self.state.caps.on(GL_MAP1_VERTEX_4) && !self.state.caps.on(GL_MAP1_VERTEX_3) {
            return Ok(());
        }
        let g = self.state.grids;
        let du = Grids::step(g.un1, g.u1);
        let mut u = g.u1[0] + i1 as f32 * du;
        self.begin(prim)?;
        for _ in i1..=i2 {
            self.eval_coord1(u)?;
            u += du;
        }
        self.end()
    }

    /// glEvalMesh2: points, the grid's lines (rows of constant v, then columns), or one
    /// triangle strip per row, in Mesa's order.
    pub fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) -> GlResult {
        self.outside_begin_end()?;
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return bad_enum("mesh mode", mode);
        }
        if !self.state.caps.on(GL_MAP2_VERTEX_4) && !self.state.caps.on(GL_MAP2_VERTEX_3) {
            return Ok(());
        }
        let g = self.state.grids;
        let du = Grids::step(g.un2, g.u2);
        let dv = Grids::step(g.vn2, g.v2);
        let v1 = g.v2[0] + j1 as f32 * dv;
        let u1 = g.u2[0] + i1 as f32 * du;
        match mode {
            GL_POINT => {
                self.begin(GL_POINTS)?;
                let mut v = v1;
                for _ in j1..=j2 {
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v)?;
                        u += du;
                    }
                    v += dv;
                }
                self.end()?;
            }
            GL_LINE => {
                let mut v = v1;
                for _ in j1..=j2 {
                    self.begin(GL_LINE_STRIP)?;
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v)?;
                        u += du;
                    }
                    self.end()?;
                    v += dv;
                }
                let mut u = u1;
                for _ in i1..=i2 {
                    self.begin(GL_LINE_STRIP)?;
                    let mut v = v1;
                    for _ in j1..=j2 {
                        self.eval_coord2(u, v)?;
                        v += dv;
                    }
                    self.end()?;
                    u += du;
                }
            }
            _ => {
                let mut v = v1;
                for _ in j1..j2 {
                    self.begin(GL_TRIANGLE_STRIP)?;
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v)?;
                        self.eval_coord2(u, v + dv)?;
                        u += du;
                    }
                    self.end()?;
                    v += dv;
                }
            }
        }
        Ok(())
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
