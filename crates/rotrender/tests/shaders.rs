//! Every WGSL file in shaders/ parses and validates with naga, and a broken one fails with
//! naga's own readable message.

use std::path::{Path, PathBuf};

/// Parses and validates WGSL; on failure returns naga's message with the source location.
fn check_wgsl(name: &str, source: &str) -> Result<(), String> {
    let module = naga::front::wgsl::parse_str(source)
        .map_err(|e| e.emit_to_string_with_path(source, name))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&module)
    .map(|_| ())
    .map_err(|e| e.emit_to_string_with_path(source, name))
}

fn shader_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders")
}

#[test]
fn every_wgsl_file_in_shaders_validates() {
    let mut files: Vec<PathBuf> = std::fs::read_dir(shader_dir())
        .expect("shaders/ exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "wgsl"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no .wgsl files found in shaders/");
    let mut failures = Vec::new();
    for file in &files {
        let source = std::fs::read_to_string(file).unwrap();
        if let Err(msg) = check_wgsl(&file.display().to_string(), &source) {
            failures.push(msg);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_renderer_includes_every_shader_file() {
    let on_disk: std::collections::BTreeSet<String> = std::fs::read_dir(shader_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".wgsl"))
        .collect();
    let included: std::collections::BTreeSet<String> = rotrender::SHADERS
        .iter()
        .map(|(n, _)| n.to_string())
        .collect();
    assert_eq!(
        on_disk, included,
        "shaders/ and rotrender::SHADERS disagree"
    );
    for (name, source) in rotrender::SHADERS {
        let disk = std::fs::read_to_string(shader_dir().join(name)).unwrap();
        assert_eq!(
            disk, source,
            "{name} is included at compile time and must match the file"
        );
    }
}

#[test]
fn a_broken_shader_fails_with_a_readable_message() {
    let broken = "@vertex\nfn main() -> @builtin(position) vec4<f32> {\n    return vec4<f32>(1.0, 2.0);\n}\n";
    let msg = check_wgsl("broken.wgsl", broken).unwrap_err();
    assert!(msg.contains("broken.wgsl"), "names the file: {msg}");
    assert!(msg.contains(":3:"), "points at line 3: {msg}");
    let type_error = "fn f() -> f32 { return true; }\n";
    let msg = check_wgsl("types.wgsl", type_error).unwrap_err();
    assert!(
        msg.to_lowercase().contains("return") || msg.contains("type"),
        "{msg}"
    );
}
