//! Display lists. A recordable GL command reaches the core as a closure over its (already
//! copied) arguments; while a list is being compiled the boundary stores that closure in
//! the list instead of (GL_COMPILE) or as well as (GL_COMPILE_AND_EXECUTE) running it.
//! glCallList runs the closures in order. Commands the spec keeps out of lists (queries,
//! glGenLists, pixel-store, client state, glFlush/glFinish, ...) never record.

use super::{bad_enum, invalid_operation, invalid_value, Context, Current, GlResult};
use crate::enums::*;
use crate::types::GLenum;
use crate::vertex::Vertex;
use std::collections::BTreeMap;
use std::sync::Arc;

/// One recorded command: its GL name (for SOFTGL_DEBUG) and the call.
#[derive(Clone)]
pub struct Command {
    pub name: &'static str,
    pub run: Arc<dyn Fn(&mut Context) -> GlResult + Send + Sync>,
    /// What the command is, where glEndList needs to know (see [`compile`]).
    pub call: Call,
}

/// The recorded commands glEndList looks at.
#[derive(Clone, Copy, Debug)]
pub enum Call {
    Other,
    /// glVertex, glNormal, glColor, glTexCoord, glMultiTexCoord, glSecondaryColor or
    /// glFogCoord.
    Attribute(Attribute),
    Begin(GLenum),
    End,
}

/// A vertex attribute call (its components as the entry point converted them).
#[derive(Clone, Copy, Debug)]
pub enum Attribute {
    Vertex(glam::Vec4),
    Color(glam::Vec4),
    /// x, y, z (w unused).
    Normal(glam::Vec4),
    /// Texture unit 0's (glTexCoord).
    TexCoord(glam::Vec4),
    /// A texture unit's (glMultiTexCoord).
    MultiTexCoord(usize, glam::Vec4),
    /// r, g, b (w unused).
    SecondaryColor(glam::Vec4),
    /// The coordinate in x.
    FogCoord(glam::Vec4),
}

impl Attribute {
    /// Makes the call. Attribute calls cannot fail.
    #[inline(always)]
    pub fn apply(self, ctx: &mut Context) {
        match self {
            Attribute::Vertex(v) => ctx.vertex(v.to_array()),
            Attribute::Color(c) => ctx.color(c.to_array()),
            Attribute::Normal(n) => ctx.normal(n.truncate().to_array()),
            Attribute::TexCoord(t) => ctx.tex_coord(0, t.to_array()),
            Attribute::MultiTexCoord(unit, t) => ctx.tex_coord(unit, t.to_array()),
            Attribute::SecondaryColor(c) => ctx.secondary_color(c.truncate().to_array()),
            Attribute::FogCoord(f) => ctx.fog_coord([f.x]),
        }
    }

    /// The command recording the call.
    pub fn command(self, name: &'static str) -> Command {
        Command {
            name,
            run: Arc::new(move |ctx| {
                self.apply(ctx);
                Ok(())
            }),
            call: Call::Attribute(self),
        }
    }
}

/// A run of attribute calls recorded in a list (the strips of a mesh between glBegin
/// and glEnd), replayed as one command: a loop over the calls instead of a call through
/// a pointer and an error check for each (spheres_list bench: two calls a vertex).
struct Attributes(Vec<Attribute>);

impl Attributes {
    /// `commands` with each run of at least two attribute commands merged into one.
    fn merge(commands: Vec<Command>) -> Vec<Command> {
        let mut out = Vec::with_capacity(commands.len());
        let mut run: Vec<Command> = Vec::new();
        let flush = |run: &mut Vec<Command>, out: &mut Vec<Command>| {
            if run.len() < 2 {
                out.append(run);
                return;
            }
            let calls = run.drain(..).filter_map(|c| match c.call {
                Call::Attribute(a) => Some(a),
                _ => None,
            });
            let calls: Vec<Attribute> = calls.collect();
            let calls = Attributes(calls);
            out.push(Command {
                name: "glVertex/glNormal/glColor/glTexCoord",
                run: Arc::new(move |ctx| {
                    calls.replay(ctx);
                    Ok(())
                }),
                call: Call::Other,
            });
        };
        for command in commands {
            if matches!(command.call, Call::Attribute(_)) {
                run.push(command);
            } else {
                flush(&mut run, &mut out);
                out.push(command);
            }
        }
        flush(&mut run, &mut out);
        out
    }

    fn replay(&self, ctx: &mut Context) {
        for call in &self.0 {
            call.apply(ctx);
        }
    }
}

/// What glEndList stores for the recorded `commands`: each glBegin/glEnd of nothing but
/// glVertex, glNormal and glTexCoord calls becomes one [`Prebuilt`] batch, and the other
/// runs of attribute calls are merged ([`Attributes`]). `assumed`: see [`Prebuilt`].
fn compile(commands: Vec<Command>, assumed: &Current) -> Vec<Command> {
    let mut out = Vec::with_capacity(commands.len());
    let mut i = 0;
    while i < commands.len() {
        if let Some((prebuilt, len)) = Prebuilt::at(&commands[i..], assumed) {
            out.push(prebuilt.command());
            i += len;
        } else {
            out.push(commands[i].clone());
            i += 1;
        }
    }
    Attributes::merge(out)
}

/// A glBegin/glEnd of a display list whose vertices were captured when the list was
/// compiled: glCallList queues them as they are (the deferred queue reads them where
/// they are, see `vertex::transform::Queued::push_shared`), with no call per vertex and
/// no copy (spheres_list bench: the replay and the copy were a tenth of the recording
/// thread's time). It holds only glVertex, glNormal and glTexCoord calls, so the colour
/// and edge flag of every vertex, and the normal and texture coordinates of those
/// before the first glNormal / glTexCoord, are the current ones at glCallList: the
/// vertices are built with the values current at glNewList (most often still current
/// when the list is called), and when the current values differ the batch's calls are
/// replayed one by one instead.
struct Prebuilt {
    mode: GLenum,
    vertices: Arc<[Vertex]>,
    /// The current values the vertices took: color and edge flag always, normal and
    /// texture coordinates when some vertex came before the batch set them.
    color: [f32; 4],
    edge_flag: bool,
    normal: Option<glam::Vec3A>,
    /// Texture unit 0's coordinates; the other units' are those current at glCallList
    /// (a batch that sets them is not built).
    tex_coord: Option<[f32; 4]>,
    /// The batch's last normal and texture coordinates, current after it.
    last_normal: Option<glam::Vec3A>,
    last_tex_coord: Option<[f32; 4]>,
    /// glBegin, the attribute calls and glEnd, as recorded.
    calls: Vec<Command>,
}

impl Prebuilt {
    /// The batch `commands` start with (glBegin ... glEnd), and how many commands it
    /// takes; None when they do not start with such a batch.
    fn at(commands: &[Command], assumed: &Current) -> Option<(Self, usize)> {
        let Call::Begin(mode) = commands.first()?.call else {
            return None;
        };
        crate::primitive::Mode::from_gl(mode)?;
        let mut prebuilt = Prebuilt {
            mode,
            vertices: Arc::new([]),
            color: assumed.color,
            edge_flag: assumed.edge_flag,
            normal: None,
            tex_coord: None,
            last_normal: None,
            last_tex_coord: None,
            calls: Vec::new(),
        };
        let (mut normal, mut tex_coord) = (assumed.normal, assumed.tex_coords[0]);
        let mut vertices = Vec::new();
        for (k, command) in commands.iter().enumerate().skip(1) {
            match command.call {
                Call::End => {
                    // Batches of independent primitives that long are drawn in chunks
                    // as they are recorded (see `state::immediate::BATCH_CHUNK`): not built.
                    if vertices.is_empty() || vertices.len() >= super::immediate::BATCH_CHUNK {
                        return None;
                    }
                    prebuilt.vertices = vertices.into();
                    prebuilt.calls = commands[..=k].to_vec();
                    return Some((prebuilt, k + 1));
                }
                Call::Attribute(Attribute::Vertex(v)) => {
                    if prebuilt.last_normal.is_none() {
                        prebuilt.normal = Some(normal);
                    }
                    if prebuilt.last_tex_coord.is_none() {
                        prebuilt.tex_coord = Some(tex_coord);
                    }
                    vertices.push(Vertex {
                        position: v.to_array(),
                        color: prebuilt.color,
                        normal: normal.to_array(),
                        tex_coord,
                        edge_flag: prebuilt.edge_flag,
                        material: 0,
                        extras: 0,
                    });
                }
                Call::Attribute(Attribute::Normal(n)) => {
                    normal = glam::Vec3A::from(n.truncate());
                    prebuilt.last_normal = Some(normal);
                }
                Call::Attribute(Attribute::TexCoord(t) | Attribute::MultiTexCoord(0, t)) => {
                    tex_coord = t.to_array();
                    prebuilt.last_tex_coord = Some(tex_coord);
                }
                Call::Attribute(
                    Attribute::Color(_)
                    | Attribute::MultiTexCoord(..)
                    | Attribute::SecondaryColor(_)
                    | Attribute::FogCoord(_),
                )
                | Call::Begin(_)
                | Call::Other => return None,
            }
        }
        None
    }

    fn command(self) -> Command {
        Command {
            name: "glBegin/glEnd (compiled)",
            run: Arc::new(move |ctx| self.replay(ctx)),
            call: Call::Other,
        }
    }

    /// Whether the vertices as built are the ones the calls would give now.
    fn holds(&self, ctx: &Context) -> bool {
        let current = &ctx.state.current;
        !ctx.immediate.is_open()
            && current.color == self.color
            && current.edge_flag == self.edge_flag
            && self.normal.is_none_or(|n| current.normal == n)
            && self.tex_coord.is_none_or(|t| current.tex_coords[0] == t)
    }

    fn replay(&self, ctx: &mut Context) -> GlResult {
        if !self.holds(ctx) {
            ctx.run_commands(&self.calls);
            return Ok(());
        }
        ctx.begin(self.mode)?;
        // The current values are the batch's last, drawn or not (out of memory).
        let drawn = ctx.end_with(&self.vertices);
        if let Some(normal) = self.last_normal {
            ctx.state.current_mut().normal = normal;
        }
        if let Some(tex_coord) = self.last_tex_coord {
            ctx.state.current_mut().tex_coords[0] = tex_coord;
        }
        drawn
    }
}

/// GL_MAX_LIST_NESTING.
pub const MAX_LIST_NESTING: u32 = 64;

/// The list being compiled.
struct Compiling {
    name: u32,
    /// GL_COMPILE or GL_COMPILE_AND_EXECUTE. Kept as the enum, not a bool: reading the
    /// mode outside glNewList must not branch on the bytes of a `None` (memcheck saw
    /// a conditional move on a bool `execute` in `compiling_state`).
    mode: GLenum,
    commands: Vec<Command>,
}

/// A context's display lists.
#[derive(Default)]
pub struct DisplayLists {
    lists: BTreeMap<u32, Arc<Vec<Command>>>,
    /// Names glGenLists reserved that hold no list yet, as disjoint ranges (first →
    /// past the last): glGenLists(INT_MAX) costs one entry, not two billion.
    reserved: BTreeMap<u32, u32>,
    compiling: Option<Compiling>,
    pub base: u32,
    depth: u32,
    /// The current attributes when the list being compiled was started: what its
    /// prebuilt batches take for the attributes they do not set (see [`Prebuilt`]).
    assumed: Current,
}

impl DisplayLists {
    /// While compiling: records `command` and says whether to execute it too.
    /// Not compiling: returns true (execute).
    pub fn record(&mut self, command: impl FnOnce() -> Command) -> bool {
        match self.compiling.as_mut() {
            Some(c) => {
                c.commands.push(command());
                c.mode == GL_COMPILE_AND_EXECUTE
            }
            None => true,
        }
    }

    /// Whether a glCallList is running (Mesa replays lists as indexed draws).
    pub fn is_replaying(&self) -> bool {
        self.depth > 0
    }

    pub fn is_compiling(&self) -> bool {
        self.compiling.is_some()
    }

    /// GL_LIST_INDEX and GL_LIST_MODE.
    pub fn compiling_state(&self) -> (u32, GLenum) {
        match &self.compiling {
            Some(c) => (c.name, c.mode),
            None => (0, 0),
        }
    }
}

impl Context {
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(invalid_value(format!("range {range} is negative")));
        }
        if range == 0 {
            return Ok(0);
        }
        let range = range as u32;
        // The lowest run of `range` unused names (0 is never a list name): walk the
        // lists and the reserved ranges together, in order.
        let mut start = 1u32;
        let mut lists = (self.lists.lists.keys())
            .map(|&n| (n, n.saturating_add(1)))
            .peekable();
        let mut reserved = (self.lists.reserved.iter())
            .map(|(&a, &b)| (a, b))
            .peekable();
        loop {
            let lists_first = match (lists.peek(), reserved.peek()) {
                (Some(l), Some(r)) => l.0 <= r.0,
                (l, _) => l.is_some(),
            };
            let next = if lists_first {
                lists.next()
            } else {
                reserved.next()
            };
            let Some((first, end)) = next else {
                break;
            };
            if first >= start.saturating_add(range) {
                break;
            }
            start = start.max(end);
        }
        if start.checked_add(range).is_none() {
            return Ok(0);
        }
        self.lists.reserved.insert(start, start + range);
        Ok(start)
    }

    pub fn new_list(&mut self, name: u32, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if name == 0 {
            return Err(invalid_value("list name 0"));
        }
        if !matches!(mode, GL_COMPILE | GL_COMPILE_AND_EXECUTE) {
            return bad_enum("list mode", mode);
        }
        if self.lists.compiling.is_some() {
            return Err(invalid_operation(
                "glNewList while a list is being compiled",
            ));
        }
        self.lists.assumed = self.state.current;
        self.lists.compiling = Some(Compiling {
            name,
            mode,
            commands: Vec::new(),
        });
        Ok(())
    }

    pub fn end_list(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some(done) = self.lists.compiling.take() else {
            return Err(invalid_operation("glEndList without glNewList"));
        };
        let commands = compile(done.commands, &self.lists.assumed);
        self.lists.lists.insert(done.name, Arc::new(commands));
        Ok(())
    }

    /// glCallList: runs list `name` (nothing when it does not exist), nesting at most
    /// GL_MAX_LIST_NESTING deep. Errors of the commands are recorded as they run.
    pub fn call_list(&mut self, name: u32) -> GlResult {
        let Some(list) = self.lists.lists.get(&name).cloned() else {
            return Ok(());
        };
        if self.lists.depth >= MAX_LIST_NESTING {
            return Ok(());
        }
        self.lists.depth += 1;
        self.run_commands(&list);
        self.lists.depth -= 1;
        Ok(())
    }

    /// Runs recorded `commands` in order, recording the errors they raise as they run.
    fn run_commands(&mut self, commands: &[Command]) {
        for command in commands {
            if let Err(error) = (command.run)(self) {
                self.raise(command.name, error);
            }
        }
    }

    /// glCallLists with the names already converted; the list base applies now.
    pub fn call_lists(&mut self, names: &[u32]) -> GlResult {
        let base = self.lists.base;
        for &n in names {
            self.call_list(base.wrapping_add(n))?;
        }
        Ok(())
    }

    pub fn list_base(&mut self, base: u32) -> GlResult {
        self.outside_begin_end()?;
        self.lists.base = base;
        Ok(())
    }

    pub fn delete_lists(&mut self, first: u32, range: i32) -> GlResult {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(invalid_value(format!("range {range} is negative")));
        }
        let last = first.saturating_add(range as u32);
        let doomed: Vec<u32> = self
            .lists
            .lists
            .range(first..last)
            .map(|(&n, _)| n)
            .collect();
        for n in doomed {
            self.lists.lists.remove(&n);
        }
        self.debug.forget_lists(first..last);
        // Reserved ranges lose what falls in first..last, keeping the parts outside.
        let cut: Vec<(u32, u32)> = (self.lists.reserved.iter())
            .filter(|(&a, &b)| a < last && b > first)
            .map(|(&a, &b)| (a, b))
            .collect();
        for (a, b) in cut {
            self.lists.reserved.remove(&a);
            if a < first {
                self.lists.reserved.insert(a, first);
            }
            if b > last {
                self.lists.reserved.insert(last, b);
            }
        }
        Ok(())
    }

    pub fn is_list(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        let reserved =
            (self.lists.reserved.range(..=name).next_back()).is_some_and(|(_, &end)| name < end);
        Ok(reserved || self.lists.lists.contains_key(&name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    fn command(run: impl Fn(&mut Context) -> GlResult + Send + Sync + 'static) -> Command {
        Command {
            name: "test",
            run: Arc::new(run),
            call: Call::Other,
        }
    }

    #[test]
    fn compile_and_call() {
        let mut c = Context::new(Visual::default());
        let base = c.gen_lists(3).unwrap();
        assert_eq!(base, 1);
        assert!(c.is_list(2).unwrap());
        c.new_list(2, GL_COMPILE).unwrap();
        let execute = c
            .lists
            .record(|| command(|c| c.clear_color([1.0, 0.0, 0.0, 1.0])));
        assert!(!execute, "GL_COMPILE only records");
        c.end_list().unwrap();
        assert_eq!(c.state.clear_color, [0.0; 4]);
        c.call_list(2).unwrap();
        assert_eq!(c.state.clear_color, [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(c.end_list().unwrap_err().code, GL_INVALID_OPERATION);
        c.delete_lists(1, 3).unwrap();
        assert!(!c.is_list(2).unwrap());
        assert_eq!(
            c.gen_lists(2).unwrap(),
            1,
            "names are reused after deletion"
        );
    }

    #[test]
    fn attribute_runs_merge_and_replay_in_order() {
        let mut c = Context::new(Visual::default());
        c.new_list(1, GL_COMPILE).unwrap();
        let color = |r: f32| Attribute::Color(glam::Vec4::new(r, 0.0, 0.0, 1.0));
        for r in [0.1, 0.2, 0.3] {
            c.lists.record(|| color(r).command("glColor4f"));
        }
        c.lists
            .record(|| command(|c| c.clear_color([0.0, 1.0, 0.0, 1.0])));
        let normal = Attribute::Normal(glam::Vec4::new(0.0, 1.0, 0.0, 0.0));
        c.lists.record(|| normal.command("glNormal3f"));
        c.end_list().unwrap();
        let list = c.lists.lists[&1].clone();
        let names: Vec<&str> = list.iter().map(|c| c.name).collect();
        assert_eq!(
            names,
            ["glVertex/glNormal/glColor/glTexCoord", "test", "glNormal3f"],
            "three colours merged, the lone normal left as it is"
        );
        c.call_list(1).unwrap();
        assert_eq!(
            c.state.current.color,
            [0.3, 0.0, 0.0, 1.0],
            "the last colour"
        );
        assert_eq!(c.state.current.normal.to_array(), [0.0, 1.0, 0.0]);
        assert_eq!(c.state.clear_color, [0.0, 1.0, 0.0, 1.0]);
    }

    /// The commands of a lit triangle strip as the entry points record them: glBegin,
    /// a glNormal before each glVertex (the first glVertex before any when
    /// `normal_first` is false), glEnd.
    fn strip_calls(normal_first: bool) -> Vec<Command> {
        let v = glam::Vec4::new;
        let mut calls = vec![Command {
            name: "glBegin",
            run: Arc::new(|c| c.begin(GL_TRIANGLE_STRIP)),
            call: Call::Begin(GL_TRIANGLE_STRIP),
        }];
        let corners = [(-0.9, -0.9), (0.9, -0.8), (-0.7, 0.9), (0.8, 0.7)];
        for (i, (x, y)) in corners.into_iter().enumerate() {
            let normal = Attribute::Normal(v(x * 0.5, y * 0.5, 0.7, 0.0)).command("glNormal3f");
            if normal_first || i > 0 {
                calls.push(normal);
            }
            calls.push(Attribute::Vertex(v(x, y, 0.0, 1.0)).command("glVertex3f"));
        }
        calls.push(Command {
            name: "glEnd",
            run: Arc::new(|c| c.end()),
            call: Call::End,
        });
        calls
    }

    /// A 16×16 context, `lit` or not, with its current colour set to `color`.
    fn strip_context(lit: bool, color: [f32; 4]) -> Context {
        let mut c = Context::new(Visual::default());
        assert!(c.resize(16, 16));
        c.enable(GL_LIGHTING, lit).unwrap();
        c.enable(GL_LIGHT0, true).unwrap();
        c.enable(GL_COLOR_MATERIAL, true).unwrap();
        c.color(color);
        c
    }

    /// The context after drawing the strip through a list compiled with the current
    /// colour `compiled_with` and called with `called_with`, or, without colours, by
    /// calling the commands directly.
    fn draw_strip(lit: bool, colors: Option<([f32; 4], [f32; 4])>, normal_first: bool) -> Context {
        let (compiled_with, called_with) = colors.unwrap_or(([1.0; 4], [0.2, 0.9, 0.4, 1.0]));
        let mut c = strip_context(lit, compiled_with);
        if colors.is_some() {
            c.new_list(1, GL_COMPILE).unwrap();
            for call in strip_calls(normal_first) {
                c.lists.record(|| call);
            }
            c.end_list().unwrap();
            let names: Vec<&str> = c.lists.lists[&1].iter().map(|c| c.name).collect();
            assert_eq!(names, ["glBegin/glEnd (compiled)"]);
            c.color(called_with);
            c.call_list(1).unwrap();
        } else {
            c.color(called_with);
            for call in strip_calls(normal_first) {
                (call.run)(&mut c).unwrap();
            }
        }
        c
    }

    #[test]
    fn prebuilt_batches_draw_what_their_calls_draw() {
        let green = [0.2, 0.9, 0.4, 1.0];
        for (lit, normal_first) in [(true, true), (true, false), (false, true)] {
            let mut direct = draw_strip(lit, None, normal_first);
            let drawn = direct.renderer.framebuffer().color.clone();
            assert!(drawn.iter().any(|p| p[1] > 100), "something drawn");
            // Compiled with the colour it is called with: the vertices as built. Called
            // with another colour: the calls one by one. Both draw what the calls draw.
            for compiled_with in [green, [1.0; 4]] {
                let mut listed = draw_strip(lit, Some((compiled_with, green)), normal_first);
                assert_eq!(listed.renderer.framebuffer().color, drawn);
                assert_eq!(listed.state.current.normal, direct.state.current.normal);
                assert_eq!(listed.state.current.color, green);
            }
        }
    }

    #[test]
    fn nesting_is_bounded() {
        let mut c = Context::new(Visual::default());
        c.new_list(1, GL_COMPILE).unwrap();
        c.lists.record(|| command(|c| c.call_list(1)));
        c.end_list().unwrap();
        c.call_list(1).unwrap(); // recursion stops at the nesting limit
    }

    #[test]
    fn reserved_names_are_ranges() {
        let mut c = Context::new(Visual::default());
        // Two billion names reserved at once, in one entry.
        assert_eq!(c.gen_lists(i32::MAX).unwrap(), 1);
        assert!(c.is_list(1).unwrap() && c.is_list(i32::MAX as u32).unwrap());
        assert!(!c.is_list(i32::MAX as u32 + 1).unwrap());
        // The rest of the names: all but u32::MAX fit.
        assert_eq!(c.gen_lists(i32::MAX).unwrap(), i32::MAX as u32 + 1);
        assert_eq!(c.gen_lists(2).unwrap(), 0, "no run of two names is left");
        // Deleting from the middle frees exactly those names, in the lowest place.
        c.delete_lists(10, 5).unwrap();
        assert!(c.is_list(9).unwrap() && !c.is_list(10).unwrap() && !c.is_list(14).unwrap());
        assert!(c.is_list(15).unwrap());
        assert_eq!(c.gen_lists(3).unwrap(), 10);
        assert_eq!(c.gen_lists(3).unwrap(), 0, "only two names are free now");
        assert_eq!(c.gen_lists(2).unwrap(), 13);
        // A compiled list inside a reserved range stays a list when the range goes.
        c.new_list(20, GL_COMPILE).unwrap();
        c.end_list().unwrap();
        c.delete_lists(16, 3).unwrap();
        assert!(c.is_list(20).unwrap() && !c.is_list(17).unwrap());
        c.delete_lists(20, 1).unwrap();
        assert!(!c.is_list(20).unwrap() && c.is_list(21).unwrap());
    }
}
