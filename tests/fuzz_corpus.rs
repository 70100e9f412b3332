//! The fuzzing corpus replayed on stable Rust: every input the fuzz targets keep (seeds, and
//! each crash or hang they found, fixed since) must still keep the target's properties
//! (`specular_lab::invariants`), so CI guards them without a nightly toolchain.

use std::path::Path;

#[test]
fn every_kept_fuzz_input_still_keeps_its_target_properties() {
    let corpus = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus");
    let counts = specular_lab::invariants::replay_corpus(&corpus)
        .unwrap_or_else(|broken| panic!("inputs that break their target's properties:\n{broken}"));
    // A folder that lost its files would pass vacuously: each target has its seeds at least.
    for (target, inputs) in counts {
        assert!(
            inputs >= 5,
            "fuzz/corpus/{target} holds only {inputs} inputs"
        );
    }
}

/// What the tool ships and writes must be accepted, not only kept consistent: a parser that
/// refused everything at 1:1 would keep every property above. Each shipped scene, preset and
/// model, each exported PNG and the embedded texture is accepted by its target and keeps its
/// properties.
#[test]
fn every_shipped_scene_preset_model_and_exported_png_is_accepted() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let counts = specular_lab::invariants::replay_must_accept(root)
        .unwrap_or_else(|broken| panic!("inputs the tool must accept:\n{broken}"));
    let presets = specular_lab::scene::presets::PRESETS.len();
    let count = |target: &str| {
        counts
            .iter()
            .find(|(t, _)| *t == target)
            .map_or(0, |(_, n)| *n)
    };
    // Every target has seeds: the four shipped scenes and the presets (files, exports, names),
    // the eight WGSL models, the docs' preset renders and the wood.
    assert!(count("scene_toml") >= 4 + presets, "{counts:?}");
    assert!(count("png_scene") >= presets, "{counts:?}");
    assert!(count("cli_args") >= 4 + presets, "{counts:?}");
    assert!(count("texture") >= 1, "{counts:?}");
    assert_eq!(count("model_file"), 8, "{counts:?}");
    let shipped = |extension: &str| {
        std::fs::read_dir(root.join("assets/models"))
            .expect("assets/models")
            .filter_map(Result::ok)
            .filter(|e| e.path().extension().is_some_and(|x| x == extension))
            .count()
    };
    let (glsl, brdf) = (shipped("glsl"), shipped("brdf"));
    assert!(
        glsl >= 2 && brdf >= 3,
        "{glsl} GLSL and {brdf} .brdf models shipped"
    );
    assert_eq!(count("glsl_model_file"), glsl, "{counts:?}");
    assert_eq!(count("brdf_model_file"), brdf, "{counts:?}");
}
