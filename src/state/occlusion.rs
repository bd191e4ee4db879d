//! Occlusion queries (GL 1.5, ARB_occlusion_query): query names, glBeginQuery /
//! glEndQuery of GL_SAMPLES_PASSED, and their results, with Mesa 22.3's errors.
//!
//! While a query is active every draw counts the fragments that pass its fragment
//! tests (`FragmentOps::count`, part of the draw state, so counted and uncounted draws
//! never share a queue) into the framebuffer's running total; a query's result is the
//! total's growth from its glBeginQuery to its glEndQuery. Draws are deferred, so at
//! glEndQuery some of its draws may not be drawn yet: the query is then *ended* (its
//! result not known) until GL_QUERY_RESULT draws them, GL_QUERY_RESULT_AVAILABLE finds
//! them drawn, or the next glBeginQuery (which needs the total of every counted draw
//! before it) draws them.

use super::{bad_enum, invalid_operation, invalid_value, Context, GlResult};
use crate::enums::*;
use crate::types::GLenum;
use std::collections::HashMap;

/// GL_QUERY_COUNTER_BITS of GL_SAMPLES_PASSED: llvmpipe's 64.
const COUNTER_BITS: i32 = 64;

#[derive(Debug, Default)]
struct Query {
    /// Begun at least once (before that, a generated name is no query for glIsQuery
    /// and the result getters, as in Mesa).
    ever_bound: bool,
    /// The result, once known.
    result: Option<u64>,
}

/// The context's query objects.
#[derive(Debug, Default)]
pub struct Queries {
    objects: HashMap<u32, Query>,
    /// The largest name generated or begun: glGenQueries continues after it.
    max_name: u32,
    /// The active query and the sample total when it began.
    active: Option<(u32, u64)>,
    /// The query ended last, if its result may wait for draws still queued: its name
    /// (None once deleted), the total when it began, and whether its availability was
    /// asked (the draws were then started).
    ended: Option<(Option<u32>, u64, bool)>,
}

impl Queries {
    /// Whether `name` was generated or begun and not deleted.
    pub fn has_name(&self, name: u32) -> bool {
        name != 0 && self.objects.contains_key(&name)
    }

    /// Whether draws count their samples now.
    pub fn counting(&self) -> bool {
        self.active.is_some()
    }
}

/// The query target's binding: GL_SAMPLES_PASSED is the only target of GL 1.5.
fn check_target(target: GLenum) -> GlResult {
    if target == GL_SAMPLES_PASSED {
        Ok(())
    } else {
        bad_enum("query target", target)
    }
}

impl Context {
    pub fn gen_queries(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        if n < 0 {
            return Err(invalid_value(format!("n = {n} is negative")));
        }
        let queries = &mut self.queries;
        let mut names = crate::memory::with_capacity(n as usize)?;
        crate::memory::reserve_map(&mut queries.objects, n as usize)?;
        for _ in 0..n {
            let Some(name) = super::buffers::free_name(&queries.objects, queries.max_name) else {
                return Err(crate::memory::OutOfMemory.into());
            };
            queries.objects.insert(name, Query::default());
            queries.max_name = queries.max_name.max(name);
            names.push(name);
        }
        Ok(names)
    }

    /// glDeleteQueries: an active query ends first (Mesa: no error).
    pub fn delete_queries(&mut self, n: i32, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        if n < 0 {
            return Err(invalid_value(format!("n = {n} is negative")));
        }
        for &name in names {
            if name == 0 || self.queries.objects.remove(&name).is_none() {
                continue;
            }
            self.debug.forget(GL_QUERY, name);
            if self
                .queries
                .active
                .is_some_and(|(active, _)| active == name)
            {
                self.end_active();
            }
            if let Some((ended, ..)) = self.queries.ended.as_mut() {
                if *ended == Some(name) {
                    *ended = None;
                }
            }
        }
        Ok(())
    }

    pub fn is_query(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(self
            .queries
            .objects
            .get(&name)
            .is_some_and(|q| q.ever_bound))
    }

    pub fn begin_query(&mut self, target: GLenum, name: u32) -> GlResult {
        self.outside_begin_end()?;
        check_target(target)?;
        if self.queries.active.is_some() {
            return Err(invalid_operation("a GL_SAMPLES_PASSED query is active"));
        }
        if name == 0 {
            return Err(invalid_operation("query name 0"));
        }
        // The total must include every counted draw before this one.
        self.resolve_ended();
        let queries = &mut self.queries;
        // GL 1.5 makes a query of a name not generated.
        crate::memory::reserve_map(&mut queries.objects, 1)?;
        let query = queries.objects.entry(name).or_default();
        query.ever_bound = true;
        query.result = None;
        queries.max_name = queries.max_name.max(name);
        queries.active = Some((name, self.renderer.samples_drawn()));
        Ok(())
    }

    pub fn end_query(&mut self, target: GLenum) -> GlResult {
        self.outside_begin_end()?;
        check_target(target)?;
        if self.queries.active.is_none() {
            return Err(invalid_operation("no GL_SAMPLES_PASSED query is active"));
        }
        self.end_active();
        Ok(())
    }

    /// Ends the active query: its result is known now if every draw is drawn.
    fn end_active(&mut self) {
        if let Some((name, begun)) = self.queries.active.take() {
            self.queries.ended = Some((Some(name), begun, false));
            if self.renderer.is_idle() {
                self.resolve_ended();
            }
        }
    }

    /// Draws what is queued if a query ended with draws still queued, and sets its
    /// result.
    fn resolve_ended(&mut self) {
        if let Some((name, begun, _)) = self.queries.ended.take() {
            let total = self.renderer.framebuffer().samples.get();
            if let Some(query) = name.and_then(|n| self.queries.objects.get_mut(&n)) {
                query.result = Some(total.wrapping_sub(begun));
            }
        }
    }

    /// glGetQueryiv.
    pub fn get_query(&self, target: GLenum, pname: GLenum) -> GlResult<i32> {
        self.outside_begin_end()?;
        check_target(target)?;
        match pname {
            GL_QUERY_COUNTER_BITS => Ok(COUNTER_BITS),
            GL_CURRENT_QUERY => Ok(self.queries.active.map_or(0, |(name, _)| name as i32)),
            _ => bad_enum("glGetQueryiv pname", pname),
        }
    }

    /// glGetQueryObject[u]iv: GL_QUERY_RESULT (drawing what the query's result waits
    /// for) or GL_QUERY_RESULT_AVAILABLE (0 or 1), as a 64-bit value.
    pub fn get_query_object(&mut self, name: u32, pname: GLenum) -> GlResult<u64> {
        self.outside_begin_end()?;
        let known = self
            .queries
            .objects
            .get(&name)
            .is_some_and(|q| q.ever_bound);
        let active = self
            .queries
            .active
            .is_some_and(|(active, _)| active == name);
        if !known || active {
            return Err(invalid_operation(format!(
                "query {name} is not a query or is active"
            )));
        }
        let ended = matches!(self.queries.ended, Some((Some(n), ..)) if n == name);
        match pname {
            GL_QUERY_RESULT => {
                if ended {
                    self.resolve_ended();
                }
            }
            GL_QUERY_RESULT_AVAILABLE => {
                if ended {
                    // Not drawn yet: the first look starts the draws (small queues are
                    // drawn at once) and says no unless they are done, the next draws
                    // the rest, so that waiting on it always ends.
                    match self.queries.ended.as_mut() {
                        Some((_, _, asked)) if !*asked && !self.renderer.is_idle() => {
                            *asked = true;
                            self.renderer.start();
                            if !self.renderer.is_idle() {
                                return Ok(0);
                            }
                            self.resolve_ended();
                        }
                        _ => self.resolve_ended(),
                    }
                }
                return Ok(1);
            }
            _ => return bad_enum("glGetQueryObject pname", pname),
        }
        Ok(self.queries.objects[&name].result.unwrap_or(0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    /// A 16x16 quad drawn through the deferred queue.
    fn quad(c: &mut Context) {
        c.begin(GL_QUADS).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            c.vertex([x, y, 0.0, 1.0]);
        }
        c.end().unwrap();
    }

    #[test]
    fn results_wait_for_queued_draws_and_restart_at_each_begin() {
        let mut c = Context::new(Visual::default());
        assert!(c.resize(16, 16));
        let names = c.gen_queries(2).unwrap();
        c.begin_query(GL_SAMPLES_PASSED, names[0]).unwrap();
        assert!(c.draw_state().ops.count);
        quad(&mut c);
        c.end_query(GL_SAMPLES_PASSED).unwrap();
        assert!(!c.draw_state().ops.count);
        quad(&mut c);
        c.begin_query(GL_SAMPLES_PASSED, names[1]).unwrap();
        c.end_query(GL_SAMPLES_PASSED).unwrap();
        assert_eq!(c.get_query_object(names[0], GL_QUERY_RESULT), Ok(256));
        assert_eq!(
            c.get_query_object(names[1], GL_QUERY_RESULT_AVAILABLE),
            Ok(1)
        );
        assert_eq!(c.get_query_object(names[1], GL_QUERY_RESULT), Ok(0));
    }
}
