//! GLSL model files (`.glsl`): the same model as a WGSL file once translated (fit, check,
//! render, PNGs that carry the GLSL source), and no error ever placed in the generated wrapper.
//! (The GLSL Phong and Blinn-Phong are held to the built-in models beside the WGSL ones, in
//! `model_floor`, `model_curves` and `model_files`; the bad corpus is `model_files`'s table.)

use std::path::{Path, PathBuf};

use specular_lab::model_file::{self, ModelLanguage};
use specular_lab::scene::{ModelFileRef, Scene};

fn data(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Each GLSL twin of a shipped WGSL model: its language, the same parameters, another hash,
/// and WGSL that defines `specular` once and no entry point.
#[test]
fn a_glsl_model_is_its_wgsl_twin_once_translated() {
    for name in ["phong", "blinn-phong"] {
        let glsl = model_file::load_model_file(&data(&format!("assets/models/{name}.glsl")))
            .expect("loads");
        let wgsl = model_file::load_model_file(&data(&format!("assets/models/{name}.wgsl")))
            .expect("loads");
        assert_eq!(glsl.language, ModelLanguage::Glsl);
        assert_eq!(wgsl.language, ModelLanguage::Wgsl);
        assert_eq!(glsl.header.params, wgsl.header.params, "{name}");
        assert_ne!(glsl.content_hash, wgsl.content_hash, "{name}");
        assert!(glsl.source.contains("float specular(vec3 n"), "{name}");
        assert_eq!(
            glsl.wgsl.matches("fn specular(").count(),
            1,
            "{}",
            glsl.wgsl
        );
        assert!(!glsl.wgsl.contains("@fragment"), "{}", glsl.wgsl);
        assert_eq!(wgsl.wgsl, wgsl.source);
    }
}

/// Every GLSL file of the bad corpus is refused at a line of its own (never one past its end,
/// where the generated wrapper begins), in one line.
#[test]
fn no_glsl_error_is_placed_in_the_wrapper() {
    let mut seen = 0;
    for entry in std::fs::read_dir(data("tests/data/bad_models")).expect("bad_models") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "glsl") {
            continue;
        }
        let bytes = std::fs::read(&path).expect("reads");
        let lines = String::from_utf8_lossy(&bytes).lines().count();
        let e = model_file::load_model_file(&path).expect_err("refused");
        let place = e.place().expect("a place");
        assert!(
            place.line <= lines && place.column >= 1,
            "{}: {e} (the file has {lines} lines)",
            path.display()
        );
        seen += 1;
    }
    assert!(seen >= 8, "{seen} bad GLSL files");
}

/// Match for a GLSL file: the GLSL Phong fitted to built-in Phong 8 gives back 8.
#[test]
fn a_glsl_model_fits_to_its_twin() {
    use specular_lab::experiments::model_fit::fit_param;
    use specular_lab::shading::Model;
    let phong = model_file::load_model_file(&data("assets/models/phong.glsl")).expect("loads");
    let twin = fit_param(crate::common::gpu(), &phong, 0, Model::Phong, 8.0, 30.0).expect("fits");
    assert!((twin.value - 8.0).abs() < 1e-3, "{twin:?}");
    assert!(twin.rms < 1e-5 && !twin.at_range_end, "{twin:?}");
}

/// A PNG's scene carries the GLSL source as written, and the lobe comes back from it with the
/// file gone: the same language, the same translation.
#[test]
fn a_png_carries_a_glsl_model_files_source() {
    use specular_lab::scene_io::png_scene;
    let path = data("assets/models/blinn-phong.glsl");
    let file = model_file::load_model_file(&path).expect("loads");
    let carried = Scene {
        model_files: vec![model_file::scene_model_ref(&file, &path, &[64.0])],
        ..Scene::default()
    };
    let png =
        png_scene::encode_png_with_scene(&image::RgbaImage::new(4, 4), &carried).expect("encodes");
    let back = png_scene::read_scene_from_png(&png, "x.png").expect("reads");
    assert_eq!(back, carried);
    let reference = back.model_files.first().cloned().expect("kept");
    assert_eq!(reference.source.as_deref(), Some(file.source.as_str()));
    let gone = ModelFileRef {
        path: PathBuf::from("/no/such/folder/blinn-phong.glsl"),
        ..reference
    };
    let (again, values) = model_file::resolve_scene_model(&gone, 0).expect("from the source");
    assert_eq!(again.language, ModelLanguage::Glsl);
    assert_eq!(again.content_hash, file.content_hash);
    assert_eq!(again.wgsl, file.wgsl);
    assert_eq!(values, vec![64.0]);
}

/// The real binary: `model check` passes the GLSL Phong (exit 0), `render --model-file` renders
/// the GLSL Blinn-Phong, and a bad GLSL file exits 2 with its place in the user's file.
#[test]
fn the_cli_checks_and_renders_glsl_model_files() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = |args: &[&str]| {
        crate::common::cli_command(args, dir.path())
            .output()
            .expect("runs")
    };
    let phong = data("assets/models/phong.glsl");
    let check = run(&["model", "check", phong.to_str().expect("utf-8")]);
    let stdout = String::from_utf8_lossy(&check.stdout);
    assert_eq!(
        check.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&check.stderr)
    );
    assert!(stdout.contains("| default (shininess = 8) | "), "{stdout}");

    let blinn = data("assets/models/blinn-phong.glsl");
    let stdout =
        crate::common::render_small_with_model(dir.path(), &blinn, "shininess=64", "blinn.png");
    assert!(
        stdout.contains("Blinn-Phong (GLSL model file) shininess=64"),
        "{stdout}"
    );

    let bad = data("tests/data/bad_models/unknown-identifier.glsl");
    let refused = run(&["model", "check", bad.to_str().expect("utf-8")]);
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("unknown-identifier.glsl:6:20: unknown identifier 'nh'"),
        "{stderr}"
    );
}
