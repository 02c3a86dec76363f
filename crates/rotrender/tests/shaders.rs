//! Every WGSL file in shaders/ parses and validates with naga as the web backends see it, and
//! translates to the GLSL ES 3.00 that WebGL2 compiles; a broken one fails with naga's own
//! readable message.
//!
//! Validation uses the capabilities of a device that requested no features on WebGL2, which
//! is what rotlab's web build gets: wgpu maps features and downlevel flags to naga
//! capabilities (`wgpu_naga_bridge::features_to_naga_capabilities`), and WebGL2 (GL ES 3.0)
//! has neither of the two downlevel ones (`MULTISAMPLED_SHADING`, `CUBE_ARRAY_TEXTURES`), so it
//! is `Capabilities::empty()`: no f64, no f16, no 64-bit integers, no immediates. Storage
//! buffers and storage textures need no capability but do not exist in GLSL ES 3.00: the GLSL
//! translation, done for every entry point with the options wgpu's GL backend uses, refuses
//! them.

use std::path::{Path, PathBuf};

use naga::back::glsl;

/// What the web backends allow (see the module comment).
const WEB_CAPABILITIES: naga::valid::Capabilities = naga::valid::Capabilities::empty();

/// Parses and validates WGSL with the web's capabilities; on failure returns naga's message
/// with the source location.
fn validate_wgsl(
    name: &str,
    source: &str,
) -> Result<(naga::Module, naga::valid::ModuleInfo), String> {
    let module = naga::front::wgsl::parse_str(source)
        .map_err(|e| e.emit_to_string_with_path(source, name))?;
    let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), WEB_CAPABILITIES)
        .validate(&module)
        .map_err(|e| e.emit_to_string_with_path(source, name))?;
    Ok((module, info))
}

/// Translates every entry point to GLSL ES 3.00 for WebGL2, as wgpu's GL backend does
/// (wgpu-hal `gles`: `ADJUST_COORDINATE_SPACE`, `FORCE_POINT_SIZE`; ES 3.00 has no explicit
/// bindings, so no binding map). Returns the GLSL of each entry point.
fn to_webgl2_glsl(
    name: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
) -> Result<Vec<String>, String> {
    let options = glsl::Options {
        version: glsl::Version::Embedded {
            version: 300,
            is_webgl: true,
        },
        writer_flags: glsl::WriterFlags::ADJUST_COORDINATE_SPACE
            | glsl::WriterFlags::FORCE_POINT_SIZE,
        binding_map: glsl::BindingMap::default(),
        zero_initialize_workgroup_memory: true,
    };
    let policies = naga::proc::BoundsCheckPolicies {
        index: naga::proc::BoundsCheckPolicy::Unchecked,
        buffer: naga::proc::BoundsCheckPolicy::Unchecked,
        image_load: naga::proc::BoundsCheckPolicy::Unchecked,
        binding_array: naga::proc::BoundsCheckPolicy::Unchecked,
    };
    let mut out = Vec::new();
    for ep in &module.entry_points {
        let pipeline = glsl::PipelineOptions {
            shader_stage: ep.stage,
            entry_point: ep.name.clone(),
            multiview: None,
        };
        let mut text = String::new();
        glsl::Writer::new(&mut text, module, info, &options, &pipeline, policies)
            .and_then(|mut w| w.write())
            .map_err(|e| {
                format!(
                    "{name}: entry point '{}' ({:?}) cannot be translated to GLSL ES 3.00 for \
                     WebGL2: {e}",
                    ep.name, ep.stage
                )
            })?;
        out.push(text);
    }
    Ok(out)
}

/// Everything the browser needs of a shader: it validates for the web and translates to
/// WebGL2's GLSL.
fn check_wgsl(name: &str, source: &str) -> Result<(), String> {
    let (module, info) = validate_wgsl(name, source)?;
    let glsl = to_webgl2_glsl(name, &module, &info)?;
    if glsl.is_empty() {
        return Err(format!("{name}: no entry points"));
    }
    Ok(())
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

#[test]
fn every_shader_translates_to_glsl_es_300_for_each_entry_point() {
    for (name, source) in rotrender::SHADERS {
        let (module, info) = validate_wgsl(name, source).unwrap();
        let glsl = to_webgl2_glsl(name, &module, &info).unwrap();
        assert_eq!(glsl.len(), module.entry_points.len());
        for text in glsl {
            assert!(text.starts_with("#version 300 es\n"), "{name}: {text}");
        }
    }
}

/// What WebGL2 cannot run must fail: f64 (a capability the web lacks, refused by validation;
/// the old `Capabilities::all()` accepted it) and a storage buffer (valid WGSL with any
/// capabilities, but GLSL ES 3.00 has no buffer blocks: refused by the translation).
#[test]
fn shaders_webgl2_cannot_run_fail() {
    let f64_shader = "@fragment\nfn main() -> @location(0) vec4<f32> {\n    \
                      let x: f64 = 1.0lf;\n    return vec4<f32>(f32(x));\n}\n";
    let all = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&naga::front::wgsl::parse_str(f64_shader).unwrap());
    assert!(all.is_ok(), "with every capability f64 is fine");
    let msg = check_wgsl("f64.wgsl", f64_shader).unwrap_err();
    assert!(msg.contains("f64.wgsl"), "names the file: {msg}");
    assert!(msg.contains("FLOAT64"), "names the capability: {msg}");

    let storage = "@group(0) @binding(0) var<storage, read> data: array<vec4<f32>>;\n\
                   @fragment\nfn main() -> @location(0) vec4<f32> {\n    return data[0];\n}\n";
    validate_wgsl("storage.wgsl", storage).expect("valid WGSL for the web's validator");
    let msg = check_wgsl("storage.wgsl", storage).unwrap_err();
    assert!(
        msg.contains("storage.wgsl") && msg.contains("GLSL ES 3.00"),
        "{msg}"
    );
    assert!(
        msg.contains("BUFFER_STORAGE"),
        "names what is missing: {msg}"
    );
}
