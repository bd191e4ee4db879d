//! The GL version softgl reports must be honest: every command that version (and each
//! one below it) requires in the Khronos registry (`gl.xml`) is exported. The test reads
//! the version from `src/state/query.rs` and the exports from the generated
//! `include/GL/gl.h` (whose freshness another test checks).

#[cfg(test)]
mod tests {
    use crate::enums::registry;

    /// The commands each `<feature api="gl" number="X.Y">` requires, by version.
    fn required_commands(xml: &str) -> Vec<(f32, Vec<String>)> {
        let mut out = Vec::new();
        for feature in xml.split("<feature ").skip(1) {
            let head = &feature[..feature.find('>').unwrap_or(0)];
            if !head.contains("api=\"gl\"") {
                continue;
            }
            let number = head
                .split("number=\"")
                .nth(1)
                .and_then(|s| s.split('"').next())
                .and_then(|n| n.parse::<f32>().ok())
                .expect("a feature has a number");
            let body = &feature[..feature.find("</feature>").unwrap_or(feature.len())];
            let commands = body
                .split("<command name=\"")
                .skip(1)
                .filter_map(|s| s.split('"').next())
                .map(str::to_string)
                .collect();
            out.push((number, commands));
        }
        out
    }

    #[test]
    fn reported_version_has_all_its_commands() {
        let root = env!("CARGO_MANIFEST_DIR").to_string() + "/..";
        let query = std::fs::read_to_string(format!("{root}/src/state/query.rs")).unwrap();
        // `const VERSION: &CStr = cstr(concat!("X.Y softgl ", ...))`: the first literal.
        let version: f32 = query
            .split("const VERSION")
            .nth(1)
            .and_then(|s| s.split('"').nth(1))
            .and_then(|s| s.split(' ').next())
            .and_then(|v| v.parse().ok())
            .expect("query.rs reports GL_VERSION as const VERSION ... \"X.Y ...\"");
        let header = std::fs::read_to_string(format!("{root}/include/GL/gl.h")).unwrap();
        let features = required_commands(registry());
        assert!(features.iter().any(|(n, _)| *n == 1.0), "gl.xml has GL 1.0");
        let missing: Vec<String> = features
            .iter()
            .filter(|(number, _)| *number <= version)
            .flat_map(|(_, commands)| commands)
            .filter(|c| !header.contains(&format!(" APIENTRY {c}(")))
            .cloned()
            .collect();
        assert!(
            missing.is_empty(),
            "GL_VERSION {version} but these commands are not exported: {missing:?}"
        );
    }
}
