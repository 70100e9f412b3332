//! BRDF Explorer `.brdf` files: the shipped Lambert + GGX against its formula written out here
//! in f64, a colour and a bool reaching the shader, and the real binary checking, rendering and
//! refusing them (exit 2 with the place in the user's file). (phong.brdf and blinn-phong.brdf
//! are held to the built-in models in `model_floor`; the bad corpus is `model_files`'s table.)

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use glam::DVec3;
use specular_lab::gpu::lobe_eval::LobeEvaluator;
use specular_lab::model_file::{self, ModelLanguage, ParamKind, Returns};

use crate::common;

fn data(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Lambert + GGX by its file's comment: `diffuse_color` / π (when `diffuse`) + D G F / (4 N·L N·V),
/// α = roughness², Smith's separable G for GGX, Schlick's F; as luminance (Rec. 709).
fn lambert_ggx(l: DVec3, v: DVec3, rgb: [f64; 3], diffuse: bool, roughness: f64, f0: f64) -> f64 {
    let (nl, nv) = (l.z, v.z);
    let h = (l + v).normalize();
    let alpha2 = roughness.powi(4);
    let d = alpha2 / (PI * (h.z * h.z * (alpha2 - 1.0) + 1.0).powi(2));
    let g1 = |c: f64| 2.0 * c / (c + (alpha2 + (1.0 - alpha2) * c * c).sqrt());
    let f = f0 + (1.0 - f0) * (1.0 - l.dot(h).clamp(0.0, 1.0)).powi(5);
    let specular = d * g1(nl) * g1(nv) * f / (4.0 * nl * nv);
    let weights = [0.2126, 0.7152, 0.0722];
    let base: f64 = if diffuse {
        rgb.iter().zip(weights).map(|(c, w)| c / PI * w).sum()
    } else {
        0.0
    };
    base + specular
}

/// The shipped Lambert + GGX at 1000 random (L, V) pairs above the surface, with its colour
/// and bool at two settings each, within 1e-4 relative of the formula where it is above 1e-3.
#[test]
fn lambert_ggx_matches_its_formula_in_f64() {
    let file = model_file::load_model_file(&data("assets/models/lambert-ggx.brdf")).expect("loads");
    assert_eq!(file.language, ModelLanguage::Brdf);
    assert_eq!(file.header.returns, Returns::Brdf);
    let kinds: Vec<&ParamKind> = file.header.params.iter().map(|p| &p.kind).collect();
    assert!(
        matches!(kinds[0], ParamKind::Color { channel: 0, .. }),
        "{kinds:?}"
    );
    assert_eq!(kinds[3], &ParamKind::Bool);
    let evaluator = LobeEvaluator::new(common::gpu(), &file).expect("builds");
    let (pairs, cases) = common::random_pairs_above(1000);
    let mut compared = 0;
    for (rgb, diffuse, roughness, f0) in [
        ([0.8, 0.3, 0.2], true, 0.3, 0.04),
        ([0.1, 0.9, 0.5], false, 0.6, 0.5),
    ] {
        let params = [
            rgb[0],
            rgb[1],
            rgb[2],
            f64::from(u8::from(diffuse)),
            roughness,
            f0,
        ];
        let values: Vec<f32> = params.iter().map(|p| *p as f32).collect();
        let got = evaluator
            .evaluate(common::gpu(), &cases, &values)
            .expect("runs");
        for ([l, v], got) in pairs.iter().zip(got) {
            let want = lambert_ggx(*l, *v, rgb, diffuse, roughness, f0);
            if want > 1e-3 {
                let relative = (f64::from(got) - want).abs() / want;
                assert!(relative < 1e-4, "L {l} V {v} {params:?}: {got} vs {want}");
                compared += 1;
            }
        }
    }
    assert!(compared > 1500, "{compared} values compared");
}

/// The real binary: `model check` passes phong.brdf (exit 0) and says it returns a BRDF,
/// `render --model-file` renders the Lambert + GGX with a parameter set, and every bad .brdf
/// file of the corpus exits 2 with its own place (`file:line:col`).
#[test]
fn the_cli_checks_renders_and_refuses_brdf_files() {
    let dir = tempfile::tempdir().expect("tempdir");
    let phong = data("assets/models/phong.brdf");
    let check = common::specular_lab(
        &["model", "check", phong.to_str().expect("utf-8")],
        dir.path(),
    );
    let stdout = String::from_utf8_lossy(&check.stdout);
    assert_eq!(
        check.status.code(),
        Some(0),
        "{stdout}{}",
        common::stderr(&check)
    );
    assert!(stdout.contains("| default (shininess = 8) | "), "{stdout}");
    assert!(
        stdout.contains("Returns a BRDF (`@returns brdf`)"),
        "{stdout}"
    );

    let lambert = data("assets/models/lambert-ggx.brdf");
    let stdout =
        common::render_small_with_model(dir.path(), &lambert, "roughness=0.5", "lambert.png");
    assert!(stdout.contains("lambert-ggx.brdf"), "{stdout}");
    assert!(stdout.contains("roughness=0.5"), "{stdout}");

    let mut refused = 0;
    for entry in std::fs::read_dir(data("tests/data/bad_models")).expect("bad_models") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "brdf") {
            continue;
        }
        let out = common::specular_lab(
            &["model", "check", path.to_str().expect("utf-8")],
            dir.path(),
        );
        let stderr = common::stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{}: {stderr}", path.display());
        let lines = String::from_utf8_lossy(&std::fs::read(&path).expect("reads"))
            .lines()
            .count();
        let place = model_file::load_model_file(&path)
            .expect_err("refused")
            .place()
            .cloned()
            .expect("a place");
        assert!(
            place.line <= lines,
            "{}: line {} of {lines}",
            path.display(),
            place.line
        );
        assert!(
            stderr.contains(&place.to_string()),
            "{}: {stderr}",
            path.display()
        );
        refused += 1;
    }
    assert!(refused >= 10, "{refused} bad .brdf files");
}

/// A PNG's scene carries the .brdf file's source as written, and the lobe comes back from it
/// with the file gone: the same language, parameters and translation.
#[test]
fn a_png_carries_a_brdf_files_source() {
    use specular_lab::scene::{ModelFileRef, Scene};
    use specular_lab::scene_io::png_scene;
    let path = data("assets/models/lambert-ggx.brdf");
    let file = model_file::load_model_file(&path).expect("loads");
    let values = [0.1, 0.2, 0.3, 0.0, 0.5, 0.04];
    let carried = Scene {
        model_files: vec![model_file::scene_model_ref(&file, &path, &values)],
        ..Scene::default()
    };
    let png =
        png_scene::encode_png_with_scene(&image::RgbaImage::new(4, 4), &carried).expect("encodes");
    let back = png_scene::read_scene_from_png(&png, "x.png").expect("reads");
    let reference = back.model_files.first().cloned().expect("kept");
    assert_eq!(reference.source.as_deref(), Some(file.source.as_str()));
    let gone = ModelFileRef {
        path: PathBuf::from("/no/such/folder/lambert-ggx.brdf"),
        ..reference
    };
    let (again, restored) = model_file::resolve_scene_model(&gone, 0).expect("from the source");
    assert_eq!(again.language, ModelLanguage::Brdf);
    assert_eq!(again.wgsl, file.wgsl);
    assert_eq!(again.header.params, file.header.params);
    assert_eq!(restored, values.to_vec());
}
