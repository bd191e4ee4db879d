//! GL_KHR_debug: debug output (every GL error a context records becomes a message, its
//! text begun as Mesa's, "GL_INVALID_ENUM in glEnable(", with softgl's reason), the
//! message log, message control per debug group,
//! inserted messages, and object labels. Messages for the program's callback wait in
//! [`Debug::pending`] until the boundary has let go of the context, so a callback may
//! call GL again. Limits and defaults are Mesa's (checked by `c_tests/khr_debug.c`).

use super::{bad_enum, invalid_operation, invalid_value, Context, GlError, GlResult};
use crate::enums::*;
use crate::state::query::{Kind, StateValue};
use crate::types::*;
use std::collections::{HashMap, VecDeque};

/// GL_MAX_DEBUG_MESSAGE_LENGTH (Mesa's): a message's bytes with its NUL.
pub const MAX_MESSAGE_LENGTH: usize = 4096;
/// GL_MAX_DEBUG_LOGGED_MESSAGES (Mesa's).
pub const MAX_LOGGED_MESSAGES: usize = 10;
/// GL_MAX_DEBUG_GROUP_STACK_DEPTH (Mesa's).
pub const MAX_GROUP_STACK_DEPTH: usize = 64;
/// GL_MAX_LABEL_LENGTH (Mesa's): a label's bytes with its NUL.
pub const MAX_LABEL_LENGTH: usize = 256;

/// The ID of every GL error's message. Mesa gives all of them one ID, the first of the
/// IDs it hands out as messages first occur, so 1 in a program without shaders
/// (measured on Mesa 22.3: glEnable(0x1234) and glViewport(0, 0, -1, -1) both log ID 1).
pub const ERROR_ID: GLuint = 1;

/// GLDEBUGPROC.
pub type Callback = unsafe extern "C" fn(
    source: GLenum,
    kind: GLenum,
    id: GLuint,
    severity: GLenum,
    length: GLsizei,
    message: *const std::ffi::c_char,
    user_param: *const std::ffi::c_void,
);

const SOURCES: [GLenum; 6] = [
    GL_DEBUG_SOURCE_API,
    GL_DEBUG_SOURCE_WINDOW_SYSTEM,
    GL_DEBUG_SOURCE_SHADER_COMPILER,
    GL_DEBUG_SOURCE_THIRD_PARTY,
    GL_DEBUG_SOURCE_APPLICATION,
    GL_DEBUG_SOURCE_OTHER,
];
const TYPES: [GLenum; 9] = [
    GL_DEBUG_TYPE_ERROR,
    GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR,
    GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR,
    GL_DEBUG_TYPE_PORTABILITY,
    GL_DEBUG_TYPE_PERFORMANCE,
    GL_DEBUG_TYPE_OTHER,
    GL_DEBUG_TYPE_MARKER,
    GL_DEBUG_TYPE_PUSH_GROUP,
    GL_DEBUG_TYPE_POP_GROUP,
];
const SEVERITIES: [GLenum; 4] = [
    GL_DEBUG_SEVERITY_HIGH,
    GL_DEBUG_SEVERITY_MEDIUM,
    GL_DEBUG_SEVERITY_LOW,
    GL_DEBUG_SEVERITY_NOTIFICATION,
];
/// Every severity but GL_DEBUG_SEVERITY_LOW: the messages enabled at first.
const DEFAULT_SEVERITIES: u8 = 0b1011;
const ALL_SEVERITIES: u8 = 0b1111;

fn index_of(table: &[GLenum], value: GLenum) -> Option<usize> {
    table.iter().position(|&v| v == value)
}

/// One debug message: its text is stored with the NUL the C side reads.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Message {
    pub source: GLenum,
    pub kind: GLenum,
    pub id: GLuint,
    pub severity: GLenum,
    text: Vec<u8>,
}

impl Message {
    /// The bytes after a NUL inside `text` read as NULs, as Mesa copies a message
    /// with strncpy.
    pub fn new(source: GLenum, kind: GLenum, id: GLuint, severity: GLenum, text: &[u8]) -> Self {
        let mut bytes = Vec::with_capacity(text.len() + 1);
        bytes.extend_from_slice(text);
        if let Some(nul) = text.iter().position(|&b| b == 0) {
            bytes[nul..].fill(0);
        }
        bytes.push(0);
        Message {
            source,
            kind,
            id,
            severity,
            text: bytes,
        }
    }

    /// The text with its terminating NUL.
    pub fn text_with_nul(&self) -> &[u8] {
        &self.text
    }

    /// The text's length without the NUL.
    pub fn length(&self) -> usize {
        self.text.len() - 1
    }
}

/// A message on its way to the callback, with the callback and user parameter set when
/// it was generated.
pub struct Pending {
    pub callback: Callback,
    pub user_param: usize,
    pub message: Message,
}

/// Which messages of one (source, type) pair are enabled: a bit per severity, for the
/// IDs named by glDebugMessageControl and for every other ID (Mesa's namespaces).
#[derive(Clone, Debug)]
struct Namespace {
    others: u8,
    ids: Vec<(GLuint, u8)>,
}

impl Namespace {
    fn enabled(&self, id: GLuint, severity: usize) -> bool {
        let bits = self
            .ids
            .iter()
            .find(|e| e.0 == id)
            .map_or(self.others, |e| e.1);
        bits & (1 << severity) != 0
    }

    fn set_id(&mut self, id: GLuint, on: bool) -> GlResult {
        let bits = if on { ALL_SEVERITIES } else { 0 };
        self.ids.retain(|e| e.0 != id);
        if bits != self.others {
            crate::memory::reserve(&mut self.ids, 1)?;
            self.ids.push((id, bits));
        }
        Ok(())
    }

    /// Sets `severities` (a mask) on or off for every ID.
    fn set_all(&mut self, severities: u8, on: bool) {
        let apply = |bits: u8| {
            if on {
                bits | severities
            } else {
                bits & !severities
            }
        };
        self.others = apply(self.others);
        for entry in &mut self.ids {
            entry.1 = apply(entry.1);
        }
        let others = self.others;
        self.ids.retain(|e| e.1 != others);
    }
}

/// One debug group: its message controls and the message glPushDebugGroup gave it.
#[derive(Clone, Debug)]
struct Group {
    namespaces: Vec<Namespace>,
    message: Option<Message>,
}

impl Group {
    fn namespace(&self, source: usize, kind: usize) -> &Namespace {
        &self.namespaces[source * TYPES.len() + kind]
    }
}

/// A context's debug output state (not glPushAttrib state).
pub struct Debug {
    /// Made as a debug context (GL_CONTEXT_FLAG_DEBUG_BIT).
    pub context: bool,
    /// GL_DEBUG_OUTPUT.
    pub output: bool,
    /// GL_DEBUG_OUTPUT_SYNCHRONOUS (softgl's output is always synchronous).
    pub synchronous: bool,
    callback: Option<Callback>,
    /// The user parameter's address (a number, so the context stays `Send`).
    user_param: usize,
    log: VecDeque<Message>,
    /// The group stack, the default group first.
    groups: Vec<Group>,
    /// Messages for the callback, delivered by the boundary once it has let go of the
    /// context.
    pending: Vec<Pending>,
    /// Object labels by (identifier, name).
    labels: HashMap<(GLenum, GLuint), Vec<u8>>,
}

impl Debug {
    /// The state of a new context: debug output on only in a debug context.
    pub fn new(debug_context: bool) -> Self {
        let namespace = Namespace {
            others: DEFAULT_SEVERITIES,
            ids: Vec::new(),
        };
        Debug {
            context: debug_context,
            output: debug_context,
            synchronous: false,
            callback: None,
            user_param: 0,
            log: VecDeque::new(),
            groups: vec![Group {
                namespaces: vec![namespace; SOURCES.len() * TYPES.len()],
                message: None,
            }],
            pending: Vec::new(),
            labels: HashMap::new(),
        }
    }

    fn top(&self) -> &Group {
        self.groups
            .last()
            .expect("the default group is never popped")
    }

    fn is_enabled(&self, message: &Message) -> bool {
        let (Some(s), Some(t), Some(v)) = (
            index_of(&SOURCES, message.source),
            index_of(&TYPES, message.kind),
            index_of(&SEVERITIES, message.severity),
        ) else {
            return false;
        };
        self.output && self.top().namespace(s, t).enabled(message.id, v)
    }

    /// Generates `message`: to the callback if there is one, else into the log while it
    /// has room; nothing when it is disabled.
    pub fn emit(&mut self, message: Message) {
        if !self.is_enabled(&message) {
            return;
        }
        match self.callback {
            Some(callback) => self.pending.push(Pending {
                callback,
                user_param: self.user_param,
                message,
            }),
            None if self.log.len() < MAX_LOGGED_MESSAGES => self.log.push_back(message),
            None => {}
        }
    }

    /// The message of GL error `error` of function `name`: source API, type ERROR,
    /// severity HIGH, ID [`ERROR_ID`], the text as Mesa's begins ("GL_INVALID_ENUM in
    /// glEnable(...)") with softgl's reason in the parentheses.
    pub fn error(&mut self, name: &str, error: &GlError) {
        if !self.output {
            return;
        }
        let text = format!("{} in {name}({})", error.code_name(), error.reason);
        let mut bytes = text.into_bytes();
        bytes.truncate(MAX_MESSAGE_LENGTH - 1);
        self.emit(Message::new(
            GL_DEBUG_SOURCE_API,
            GL_DEBUG_TYPE_ERROR,
            ERROR_ID,
            GL_DEBUG_SEVERITY_HIGH,
            &bytes,
        ));
    }

    /// Whether messages wait for the callback.
    pub fn has_pending(&self) -> bool {
        !self.pending.is_empty()
    }

    /// The messages waiting for the callback, if any (taken).
    #[inline(always)]
    pub fn take_pending(&mut self) -> Option<Vec<Pending>> {
        if self.pending.is_empty() {
            None
        } else {
            Some(std::mem::take(&mut self.pending))
        }
    }

    /// GL_DEBUG_CALLBACK_FUNCTION and GL_DEBUG_CALLBACK_USER_PARAM as addresses.
    pub fn pointer(&self, pname: GLenum) -> Option<usize> {
        match pname {
            GL_DEBUG_CALLBACK_FUNCTION => Some(self.callback.map_or(0, |f| f as usize)),
            GL_DEBUG_CALLBACK_USER_PARAM => Some(self.user_param),
            _ => None,
        }
    }

    /// Drops the labels of the display lists in `names` (deleted).
    pub fn forget_lists(&mut self, names: std::ops::Range<GLuint>) {
        if !self.labels.is_empty() {
            (self.labels)
                .retain(|&(kind, name), _| kind != GL_DISPLAY_LIST || !names.contains(&name));
        }
    }

    /// Drops the label of a deleted object.
    pub fn forget(&mut self, identifier: GLenum, name: GLuint) {
        if !self.labels.is_empty() {
            self.labels.remove(&(identifier, name));
        }
    }
}

/// INVALID_VALUE unless `text` (the program's `length`, or its NUL-terminated length
/// when negative) is shorter than `max`, as Mesa checks both.
fn check_length(text: &[u8], length: GLsizei, max: usize, what: &str) -> GlResult {
    if text.len() >= max || length >= max as GLsizei {
        return Err(invalid_value(format!(
            "the {what} is {} characters, not less than {max}",
            text.len().max(length.max(0) as usize)
        )));
    }
    Ok(())
}

/// INVALID_ENUM unless `source` is one a program's messages and groups may have.
fn program_source(source: GLenum) -> GlResult {
    match source {
        GL_DEBUG_SOURCE_APPLICATION | GL_DEBUG_SOURCE_THIRD_PARTY => Ok(()),
        _ => bad_enum("source", source),
    }
}

impl Context {
    /// The debug state queries of glGet*, or None for other pnames.
    pub fn query_debug(&self, pname: GLenum) -> Option<StateValue> {
        let d = &self.debug;
        let value = match pname {
            GL_DEBUG_OUTPUT => return Some(boolean(d.output)),
            GL_DEBUG_OUTPUT_SYNCHRONOUS => return Some(boolean(d.synchronous)),
            GL_MAX_DEBUG_MESSAGE_LENGTH => MAX_MESSAGE_LENGTH,
            GL_MAX_DEBUG_LOGGED_MESSAGES => MAX_LOGGED_MESSAGES,
            GL_DEBUG_LOGGED_MESSAGES => d.log.len(),
            GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH => d.log.front().map_or(0, |m| m.text.len()),
            GL_MAX_DEBUG_GROUP_STACK_DEPTH => MAX_GROUP_STACK_DEPTH,
            GL_DEBUG_GROUP_STACK_DEPTH => d.groups.len(),
            GL_MAX_LABEL_LENGTH => MAX_LABEL_LENGTH,
            GL_CONTEXT_FLAGS => {
                if d.context {
                    GL_CONTEXT_FLAG_DEBUG_BIT as usize
                } else {
                    0
                }
            }
            _ => return None,
        };
        Some(StateValue {
            kind: Kind::Integer,
            values: vec![value as f64],
        })
    }

    /// glEnable / glDisable of GL_DEBUG_OUTPUT(_SYNCHRONOUS); false for other caps.
    pub fn enable_debug(&mut self, cap: GLenum, on: bool) -> bool {
        match cap {
            GL_DEBUG_OUTPUT => self.debug.output = on,
            GL_DEBUG_OUTPUT_SYNCHRONOUS => self.debug.synchronous = on,
            _ => return false,
        }
        true
    }

    /// glDebugMessageCallback.
    pub fn debug_message_callback(
        &mut self,
        callback: Option<Callback>,
        user_param: usize,
    ) -> GlResult {
        self.outside_begin_end()?;
        self.debug.callback = callback;
        self.debug.user_param = user_param;
        Ok(())
    }

    /// glDebugMessageControl: `ids` reads the program's `count` IDs, called only once
    /// the arguments are valid (as Mesa reads them).
    pub fn debug_message_control(
        &mut self,
        source: GLenum,
        kind: GLenum,
        severity: GLenum,
        count: GLsizei,
        ids: impl FnOnce() -> GlResult<Vec<GLuint>>,
        enabled: bool,
    ) -> GlResult {
        self.outside_begin_end()?;
        if count < 0 {
            return Err(invalid_value(format!("count {count} is negative")));
        }
        let pick = |table: &[GLenum], value: GLenum, what| match value {
            GL_DONT_CARE => Ok(None),
            _ => index_of(table, value)
                .map(Some)
                .map_or_else(|| bad_enum(what, value), Ok),
        };
        let s = pick(&SOURCES, source, "source")?;
        let t = pick(&TYPES, kind, "type")?;
        let v = pick(&SEVERITIES, severity, "severity")?;
        if count > 0 && (s.is_none() || t.is_none() || v.is_some()) {
            return Err(invalid_operation(
                "with IDs, the source and type must be given and the severity GL_DONT_CARE",
            ));
        }
        let ids = if count > 0 { ids()? } else { Vec::new() };
        let group = self.debug.groups.last_mut().expect("the default group");
        for (si, ti) in (0..SOURCES.len()).flat_map(|si| (0..TYPES.len()).map(move |ti| (si, ti))) {
            if s.is_some_and(|s| s != si) || t.is_some_and(|t| t != ti) {
                continue;
            }
            let namespace = &mut group.namespaces[si * TYPES.len() + ti];
            if count > 0 {
                for &id in &ids {
                    namespace.set_id(id, enabled)?;
                }
            } else {
                namespace.set_all(v.map_or(ALL_SEVERITIES, |v| 1 << v), enabled);
            }
        }
        Ok(())
    }

    /// glDebugMessageInsert (discarded without error while debug output is off, as the
    /// spec says; Mesa checks the arguments all the same, and so does softgl).
    pub fn debug_message_insert(
        &mut self,
        source: GLenum,
        kind: GLenum,
        id: GLuint,
        severity: GLenum,
        length: GLsizei,
        text: &[u8],
    ) -> GlResult {
        self.outside_begin_end()?;
        program_source(source)?;
        if index_of(&TYPES, kind).is_none() {
            return bad_enum("type", kind);
        }
        if index_of(&SEVERITIES, severity).is_none() {
            return bad_enum("severity", severity);
        }
        check_length(text, length, MAX_MESSAGE_LENGTH, "message")?;
        self.debug
            .emit(Message::new(source, kind, id, severity, text));
        Ok(())
    }

    /// glGetDebugMessageLog: hands the oldest `count` messages (those whose text fits
    /// the buffer, when there is one) to `out`, removing them; returns how many.
    pub fn debug_message_log(
        &mut self,
        count: GLuint,
        buf_size: GLsizei,
        has_buffer: bool,
        mut out: impl FnMut(usize, &Message, usize),
    ) -> GlResult<GLuint> {
        self.outside_begin_end()?;
        let mut room = if has_buffer { buf_size } else { 0 };
        if room < 0 {
            return Err(invalid_value(format!("bufSize {buf_size} is negative")));
        }
        let mut taken = 0;
        let mut offset = 0;
        while taken < count {
            let Some(message) = self.debug.log.front() else {
                break;
            };
            let size = message.text.len();
            if has_buffer && (room as usize) < size {
                break;
            }
            out(taken as usize, message, offset);
            if has_buffer {
                offset += size;
                room -= size as GLsizei;
            }
            self.debug.log.pop_front();
            taken += 1;
        }
        Ok(taken)
    }

    /// glPushDebugGroup: a group inheriting the controls, and its message.
    pub fn push_debug_group(
        &mut self,
        source: GLenum,
        id: GLuint,
        length: GLsizei,
        text: &[u8],
    ) -> GlResult {
        self.outside_begin_end()?;
        program_source(source)?;
        check_length(text, length, MAX_MESSAGE_LENGTH, "message")?;
        if self.debug.groups.len() >= MAX_GROUP_STACK_DEPTH {
            return Err(GlError::new(
                GL_STACK_OVERFLOW,
                format!("the debug group stack is full ({MAX_GROUP_STACK_DEPTH} deep)"),
            ));
        }
        let message = Message::new(
            source,
            GL_DEBUG_TYPE_PUSH_GROUP,
            id,
            GL_DEBUG_SEVERITY_NOTIFICATION,
            text,
        );
        let mut group = self.debug.top().clone();
        group.message = Some(message.clone());
        crate::memory::reserve(&mut self.debug.groups, 1)?;
        self.debug.groups.push(group);
        self.debug.emit(message);
        Ok(())
    }

    /// glPopDebugGroup: back to the parent's controls, then the pop message.
    pub fn pop_debug_group(&mut self) -> GlResult {
        self.outside_begin_end()?;
        if self.debug.groups.len() <= 1 {
            return Err(GlError::new(
                GL_STACK_UNDERFLOW,
                "only the default debug group is on the stack",
            ));
        }
        let group = self.debug.groups.pop().expect("more than one group");
        if let Some(mut message) = group.message {
            message.kind = GL_DEBUG_TYPE_POP_GROUP;
            self.debug.emit(message);
        }
        Ok(())
    }

    /// Whether `name` is an object of kind `identifier` that can carry a label (Mesa's:
    /// a texture once bound, a buffer, query, renderbuffer or framebuffer once
    /// generated, a display list once generated or defined). Not copied: Mesa keeps the
    /// label of a buffer, renderbuffer or framebuffer generated but never bound on one
    /// placeholder object all such names share, and loses it at the first bind; softgl
    /// keeps each name's own.
    fn labelled_object(&self, identifier: GLenum, name: GLuint) -> GlResult<bool> {
        Ok(match identifier {
            GL_TEXTURE => self.is_texture(name)?,
            GL_BUFFER => self.buffers.has_name(name),
            GL_QUERY => self.queries.has_name(name),
            GL_RENDERBUFFER => self.fbos.has_renderbuffer_name(name),
            GL_FRAMEBUFFER => self.fbos.has_framebuffer_name(name),
            GL_DISPLAY_LIST => name != 0 && self.is_list(name)?,
            // Object kinds softgl has none of: every name is invalid.
            GL_SHADER
            | GL_PROGRAM
            | GL_VERTEX_ARRAY
            | GL_PROGRAM_PIPELINE
            | GL_TRANSFORM_FEEDBACK
            | GL_SAMPLER => false,
            _ => return bad_enum("identifier", identifier),
        })
    }

    fn label_key(&self, identifier: GLenum, name: GLuint) -> GlResult<(GLenum, GLuint)> {
        if self.labelled_object(identifier, name)? {
            Ok((identifier, name))
        } else {
            Err(invalid_value(format!(
                "{name} is not the name of an object of kind 0x{identifier:04X}"
            )))
        }
    }

    /// glObjectLabel: `label` None removes the label. As Mesa's, the old label goes
    /// first, a label ends at its first NUL, and one too long is kept whole with the
    /// error (measured on Mesa 22.3: a 300-character label reads back whole after
    /// GL_INVALID_VALUE).
    /// `label` reads the program's label, called only once the object is known (as
    /// Mesa reads it).
    pub fn object_label<'t>(
        &mut self,
        identifier: GLenum,
        name: GLuint,
        length: GLsizei,
        label: Option<impl FnOnce() -> &'t [u8]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        let key = self.label_key(identifier, name)?;
        self.debug.forget(identifier, name);
        let Some(read) = label else {
            return Ok(());
        };
        let text = read();
        let end = text.iter().position(|&b| b == 0).unwrap_or(text.len());
        let copy = crate::memory::copied(&text[..end])?;
        crate::memory::reserve_map(&mut self.debug.labels, 1)?;
        self.debug.labels.insert(key, copy);
        check_length(text, length, MAX_LABEL_LENGTH, "label")
    }

    /// glGetObjectLabel: the label of an object (empty when it has none).
    pub fn object_label_of(
        &self,
        identifier: GLenum,
        name: GLuint,
        buf_size: GLsizei,
    ) -> GlResult<&[u8]> {
        self.outside_begin_end()?;
        if buf_size < 0 {
            return Err(invalid_value(format!("bufSize {buf_size} is negative")));
        }
        let key = self.label_key(identifier, name)?;
        Ok(self
            .debug
            .labels
            .get(&key)
            .map_or(&[][..], |l| l.as_slice()))
    }

    /// glObjectPtrLabel / glGetObjectPtrLabel: softgl has no GL sync objects, so no
    /// pointer names one.
    pub fn sync_label(&self, buf_size: Option<GLsizei>) -> GlResult {
        self.outside_begin_end()?;
        if let Some(size) = buf_size.filter(|&s| s < 0) {
            return Err(invalid_value(format!("bufSize {size} is negative")));
        }
        Err(invalid_value(
            "the pointer is not a sync object (softgl has none)",
        ))
    }
}

fn boolean(on: bool) -> StateValue {
    StateValue {
        kind: Kind::Boolean,
        values: vec![f64::from(u8::from(on))],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::Visual;

    fn context() -> Context {
        let mut c = Context::new(Visual::default());
        c.debug.output = true;
        c
    }

    fn logged(c: &mut Context) -> Vec<(GLenum, GLuint, Vec<u8>)> {
        let mut out = Vec::new();
        c.debug_message_log(100, 0, false, |_, m, _| {
            out.push((m.kind, m.id, m.text_with_nul().to_vec()))
        })
        .unwrap();
        out
    }

    #[test]
    fn errors_are_logged_with_their_reason() {
        let mut c = context();
        c.raise(
            "glEnable",
            crate::state::invalid_enum("capability 0x1234 is not accepted"),
        );
        let log = logged(&mut c);
        assert_eq!(log.len(), 1);
        assert_eq!(log[0].0, GL_DEBUG_TYPE_ERROR);
        assert_eq!(
            log[0].2,
            b"GL_INVALID_ENUM in glEnable(capability 0x1234 is not accepted)\0"
        );
    }

    #[test]
    fn low_severity_is_off_at_first_and_controls_follow_groups() {
        let mut c = context();
        let insert = |c: &mut Context, severity, id| {
            c.debug_message_insert(
                GL_DEBUG_SOURCE_APPLICATION,
                GL_DEBUG_TYPE_OTHER,
                id,
                severity,
                -1,
                b"m",
            )
            .unwrap()
        };
        insert(&mut c, GL_DEBUG_SEVERITY_LOW, 1);
        assert!(logged(&mut c).is_empty());
        c.push_debug_group(GL_DEBUG_SOURCE_APPLICATION, 7, -1, b"g")
            .unwrap();
        c.debug_message_control(
            GL_DEBUG_SOURCE_APPLICATION,
            GL_DEBUG_TYPE_OTHER,
            GL_DONT_CARE,
            1,
            || Ok(vec![2]),
            false,
        )
        .unwrap();
        insert(&mut c, GL_DEBUG_SEVERITY_HIGH, 2);
        insert(&mut c, GL_DEBUG_SEVERITY_HIGH, 3);
        c.pop_debug_group().unwrap();
        insert(&mut c, GL_DEBUG_SEVERITY_HIGH, 2);
        let kinds: Vec<(GLenum, GLuint)> = logged(&mut c).iter().map(|m| (m.0, m.1)).collect();
        assert_eq!(
            kinds,
            [
                (GL_DEBUG_TYPE_PUSH_GROUP, 7),
                (GL_DEBUG_TYPE_OTHER, 3),
                (GL_DEBUG_TYPE_POP_GROUP, 7),
                (GL_DEBUG_TYPE_OTHER, 2)
            ]
        );
        assert_eq!(c.pop_debug_group().unwrap_err().code, GL_STACK_UNDERFLOW);
    }

    #[test]
    fn the_log_keeps_the_first_messages_and_the_buffer_limits_a_fetch() {
        let mut c = context();
        for id in 0..12 {
            c.debug_message_insert(
                GL_DEBUG_SOURCE_APPLICATION,
                GL_DEBUG_TYPE_MARKER,
                id,
                GL_DEBUG_SEVERITY_HIGH,
                3,
                b"abc",
            )
            .unwrap();
        }
        assert_eq!(c.debug.log.len(), MAX_LOGGED_MESSAGES);
        let mut ids = Vec::new();
        let taken = c
            .debug_message_log(5, 9, true, |_, m, _| ids.push(m.id))
            .unwrap();
        assert_eq!((taken, ids), (2, vec![0, 1]));
    }
}
