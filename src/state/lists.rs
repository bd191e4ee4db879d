//! Display lists. A recordable GL command reaches the core as a closure over its (already
//! copied) arguments; while a list is being compiled the boundary stores that closure in
//! the list instead of (GL_COMPILE) or as well as (GL_COMPILE_AND_EXECUTE) running it.
//! glCallList runs the closures in order. Commands the spec keeps out of lists (queries,
//! glGenLists, pixel-store, client state, glFlush/glFinish, ...) never record.

use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::types::GLenum;
use std::collections::BTreeMap;
use std::sync::Arc;

/// One recorded command: its GL name (for SOFTGL_DEBUG) and the call.
#[derive(Clone)]
pub struct Command {
    pub name: &'static str,
    pub run: Arc<dyn Fn(&mut Context) -> GlResult + Send + Sync>,
    /// The vertex attribute the command sets, when it is glVertex, glNormal, glColor or
    /// glTexCoord: glEndList merges runs of them into one command (see [`Attributes`]).
    pub attribute: Option<Attribute>,
}

/// A vertex attribute call (its components as the entry point converted them).
#[derive(Clone, Copy, Debug)]
pub enum Attribute {
    Vertex(glam::Vec4),
    Color(glam::Vec4),
    /// x, y, z (w unused).
    Normal(glam::Vec4),
    TexCoord(glam::Vec4),
}

impl Attribute {
    /// Makes the call. Attribute calls cannot fail.
    #[inline(always)]
    pub fn apply(self, ctx: &mut Context) {
        match self {
            Attribute::Vertex(v) => ctx.vertex(v.to_array()),
            Attribute::Color(c) => ctx.color(c.to_array()),
            Attribute::Normal(n) => ctx.normal(n.truncate().to_array()),
            Attribute::TexCoord(t) => ctx.tex_coord(t.to_array()),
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
            attribute: Some(self),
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
            let calls: Vec<Attribute> = run.drain(..).filter_map(|c| c.attribute).collect();
            let calls = Attributes(calls);
            out.push(Command {
                name: "glVertex/glNormal/glColor/glTexCoord",
                run: Arc::new(move |ctx| {
                    calls.replay(ctx);
                    Ok(())
                }),
                attribute: None,
            });
        };
        for command in commands {
            if command.attribute.is_some() {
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

/// GL_MAX_LIST_NESTING.
pub const MAX_LIST_NESTING: u32 = 64;

/// The list being compiled.
struct Compiling {
    name: u32,
    execute: bool,
    commands: Vec<Command>,
}

/// A context's display lists.
#[derive(Default)]
pub struct DisplayLists {
    lists: BTreeMap<u32, Arc<Vec<Command>>>,
    compiling: Option<Compiling>,
    pub base: u32,
    depth: u32,
}

impl DisplayLists {
    /// While compiling: records `command` and says whether to execute it too.
    /// Not compiling: returns true (execute).
    pub fn record(&mut self, command: impl FnOnce() -> Command) -> bool {
        match self.compiling.as_mut() {
            Some(c) => {
                c.commands.push(command());
                c.execute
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
        self.compiling.as_ref().map_or((0, 0), |c| {
            let mode = if c.execute {
                GL_COMPILE_AND_EXECUTE
            } else {
                GL_COMPILE
            };
            (c.name, mode)
        })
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
        // The lowest run of `range` unused names (0 is never a list name).
        let mut start = 1u32;
        for (&name, _) in self.lists.lists.range(1..) {
            if name >= start.saturating_add(range) {
                break;
            }
            start = name + 1;
        }
        if start.checked_add(range).is_none() {
            return Ok(0);
        }
        for name in start..start + range {
            self.lists.lists.insert(name, Arc::new(Vec::new()));
        }
        Ok(start)
    }

    pub fn new_list(&mut self, name: u32, mode: GLenum) -> GlResult {
        self.outside_begin_end()?;
        if name == 0 {
            return Err(invalid_value("list name 0"));
        }
        let execute = match mode {
            GL_COMPILE => false,
            GL_COMPILE_AND_EXECUTE => true,
            _ => return bad_enum("list mode", mode),
        };
        if self.lists.compiling.is_some() {
            return Err(invalid_operation(
                "glNewList while a list is being compiled",
            ));
        }
        self.lists.compiling = Some(Compiling {
            name,
            execute,
            commands: Vec::new(),
        });
        Ok(())
    }

    pub fn end_list(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some(done) = self.lists.compiling.take() else {
            return Err(invalid_operation("glEndList without glNewList"));
        };
        let commands = Attributes::merge(done.commands);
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
        for command in list.iter() {
            if let Err(error) = (command.run)(self) {
                crate::abi::report(command.name, &error);
                self.record(error);
            }
        }
        self.lists.depth -= 1;
        Ok(())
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
        Ok(())
    }

    pub fn is_list(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(self.lists.lists.contains_key(&name))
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
            attribute: None,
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

    #[test]
    fn nesting_is_bounded() {
        let mut c = Context::new(Visual::default());
        c.new_list(1, GL_COMPILE).unwrap();
        c.lists.record(|| command(|c| c.call_list(1)));
        c.end_list().unwrap();
        c.call_list(1).unwrap(); // recursion stops at the nesting limit
    }
}
