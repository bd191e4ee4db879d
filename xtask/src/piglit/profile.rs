//! Piglit's own test profile, `tests/opengl.xml.gz` in the piglit folder: every test's
//! command line, whether it may run beside another, and its environment, as piglit's
//! runner reads them.
//!
//! The profile is gzip'd XML:
//!
//! ```xml
//! <PiglitTestList count="7755" name="opengl">
//!   <Test type="gl" name="spec@!opengl 1.1@read-front samples=2">
//!     <option name="command" value="['read-front', '-samples=2']" />
//!     <option name="run_concurrent" value="False" />
//!     <environment><env name="vblank_mode" value="0" /></environment>
//!   </Test>
//! ```
//!
//! The command is a Python list literal of strings (piglit writes it with `repr`), read by
//! [`parse_str_list`]; the XML parser has already turned `&apos;` and `&quot;` back into
//! quotes.

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

/// One `<Test>` of the profile.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ProfileTest {
    /// The binary (in the piglit folder's `bin/`) and its arguments.
    pub command: Vec<String>,
    /// `run_concurrent`: False means the test must run alone (it reads the front buffer,
    /// times itself, or uses much memory).
    pub concurrent: bool,
    /// Variables set for this test (`<environment>`).
    pub env: Vec<(String, String)>,
}

/// Reads and parses a gzip'd profile.
pub fn read(path: &Path) -> Result<HashMap<String, ProfileTest>, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut xml = String::new();
    flate2::read::GzDecoder::new(file)
        .read_to_string(&mut xml)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    parse(&xml).map_err(|e| format!("{}: {e}", path.display()))
}

/// Test name -> test, from the profile's XML text.
pub fn parse(xml: &str) -> Result<HashMap<String, ProfileTest>, String> {
    let document = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let mut tests = HashMap::new();
    for node in document
        .root_element()
        .children()
        .filter(|n| n.has_tag_name("Test"))
    {
        let name = node.attribute("name").ok_or("a <Test> without a name")?;
        let mut command = None;
        let mut concurrent = false;
        let mut env = Vec::new();
        for child in node.children().filter(|n| n.is_element()) {
            match child.tag_name().name() {
                "option" => {
                    let value = child.attribute("value").unwrap_or("");
                    match child.attribute("name") {
                        Some("command") => {
                            command = Some(
                                parse_str_list(value)
                                    .map_err(|e| format!("{name}: command {value:?}: {e}"))?,
                            )
                        }
                        Some("run_concurrent") => concurrent = value == "True",
                        _ => {}
                    }
                }
                "environment" => {
                    for var in child.children().filter(|n| n.has_tag_name("env")) {
                        if let (Some(k), Some(v)) = (var.attribute("name"), var.attribute("value"))
                        {
                            env.push((k.to_string(), v.to_string()));
                        }
                    }
                }
                _ => {}
            }
        }
        let command = command
            .filter(|c| !c.is_empty())
            .ok_or_else(|| format!("{name}: no command"))?;
        let test = ProfileTest {
            command,
            concurrent,
            env,
        };
        tests.insert(name.to_string(), test);
    }
    Ok(tests)
}

/// A Python list of string literals, as `repr` writes it: `['a', "b'c", 'd\\e']`.
/// Single- or double-quoted strings with backslash escapes, separated by commas (a
/// trailing comma allowed); anything else is an error.
pub fn parse_str_list(text: &str) -> Result<Vec<String>, String> {
    let mut chars = text.trim().chars().peekable();
    if chars.next() != Some('[') {
        return Err("does not start with [".to_string());
    }
    let mut items = Vec::new();
    loop {
        while chars.next_if(|c| c.is_whitespace()).is_some() {}
        match chars.next() {
            Some(']') => break,
            Some(quote @ ('\'' | '"')) => {
                let mut item = String::new();
                loop {
                    match chars.next() {
                        None => return Err("a string is not closed".to_string()),
                        Some(c) if c == quote => break,
                        Some('\\') => item.push(match chars.next() {
                            Some('n') => '\n',
                            Some('t') => '\t',
                            Some(c @ ('\\' | '\'' | '"')) => c,
                            Some(c) => return Err(format!("unsupported escape \\{c}")),
                            None => return Err("a string is not closed".to_string()),
                        }),
                        Some(c) => item.push(c),
                    }
                }
                items.push(item);
                while chars.next_if(|c| c.is_whitespace()).is_some() {}
                match chars.next() {
                    Some(',') => {}
                    Some(']') => break,
                    other => return Err(format!("expected , or ] after a string, not {other:?}")),
                }
            }
            other => return Err(format!("expected a string, not {other:?}")),
        }
    }
    if chars.any(|c| !c.is_whitespace()) {
        return Err("text after ]".to_string());
    }
    Ok(items)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_python_string_lists() {
        let ok = |text: &str| parse_str_list(text).unwrap();
        assert_eq!(ok("['glinfo']"), ["glinfo"]);
        assert_eq!(
            ok("['fbo-depthstencil', 'clear', 'default_fb', '']"),
            ["fbo-depthstencil", "clear", "default_fb", ""]
        );
        assert_eq!(ok("[]"), Vec::<String>::new());
        assert_eq!(ok(" [ 'a' ,\"b\", ] "), ["a", "b"]);
        assert_eq!(
            ok(r#"["it's", 'say "x"', 'a\\b', 'q\'s']"#),
            ["it's", "say \"x\"", "a\\b", "q's"]
        );
        for bad in ["'a'", "['a'", "['a' 'b']", "[a]", "['a'] x", r"['\x41']"] {
            assert!(parse_str_list(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn parses_the_profile() {
        let xml = r#"<?xml version='1.0' encoding='utf-8'?>
<PiglitTestList count="3" name="opengl"><Test type="gl" name="spec@!opengl 1.1@read-front samples=2"><option name="command" value="['read-front', '-samples=2']" /><option name="run_concurrent" value="False" /></Test><Test type="gl" name="glx@glx-buffer-age vblank_mode=0"><option name="require_platforms" value="['glx', 'mixed_glx_egl']" /><option name="command" value="['glx-buffer-age']" /><option name="run_concurrent" value="True" /><environment><env name="vblank_mode" value="0" /></environment></Test><Test type="gl" name="q"><option name="command" value="[&apos;a&quot;b&apos;, &quot;c&apos;&quot;]" /></Test></PiglitTestList>"#;
        let tests = parse(xml).unwrap();
        assert_eq!(tests.len(), 3);
        assert_eq!(
            tests["spec@!opengl 1.1@read-front samples=2"],
            ProfileTest {
                command: vec!["read-front".into(), "-samples=2".into()],
                concurrent: false,
                env: vec![],
            }
        );
        let age = &tests["glx@glx-buffer-age vblank_mode=0"];
        assert!(age.concurrent);
        assert_eq!(age.env, [("vblank_mode".to_string(), "0".to_string())]);
        assert_eq!(tests["q"].command, ["a\"b", "c'"]);

        let no_command = r#"<PiglitTestList><Test name="x"><option name="run_concurrent" value="True" /></Test></PiglitTestList>"#;
        assert!(parse(no_command).unwrap_err().contains("x: no command"));
    }
}
