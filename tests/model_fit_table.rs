//! Match over the floor pixels (`experiments::model_fit::fit_param_floor`) and the figures of
//! issue 13: the GGX and Beckmann roughness fitted to Blinn-Phong 8, 32 and 128 in the plane of
//! incidence and over the chapter's floor pixels, with residuals (printed: `--nocapture`).

use std::path::Path;

use specular_lab::analysis::matching::fit_angular;
use specular_lab::experiments::model_fit::{fit_param, fit_param_floor};
use specular_lab::model_file::{self, ModelFile};
use specular_lab::scene::Scene;
use specular_lab::shading::Model;

use crate::common::gpu;

const VIEW: (u32, u32) = (320, 240);
const TOLERANCE: f64 = 1e-3;

fn data(path: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn load(file: &str) -> ModelFile {
    model_file::load_model_file(&data("assets/models").join(file)).expect("loads")
}

#[test]
fn a_model_file_fitted_to_its_twin_over_the_floor_pixels_gives_back_the_exponent() {
    let scene = Scene::default();
    let fit = fit_param_floor(
        gpu(),
        &load("blinn-phong.wgsl"),
        0,
        Model::BlinnPhong,
        32.0,
        &scene,
        VIEW,
    )
    .expect("fits");
    assert!((fit.value / 32.0 - 1.0).abs() < 1e-3, "{fit:?}");
    assert!(fit.rms < 1e-5 && !fit.at_range_end, "{fit:?}");
    // A view that sees no floor is an error, not a fit.
    let mut away = Scene::default();
    away.camera.pitch_deg = 80.0;
    assert!(
        fit_param_floor(
            gpu(),
            &load("ggx.wgsl"),
            0,
            Model::BlinnPhong,
            32.0,
            &away,
            VIEW
        )
        .is_err()
    );
}

/// The model-file fit is the built-in fit where the two ask the same question: Blinn-Phong as a
/// file fitted to the chapter's Phong 8 over the floor pixels of its 160 × 120 view gives the
/// m = 5.54 that `analysis::matching` quotes for its own pixel fit (reproduced apart from this
/// code), and in the plane of incidence the exponent `matching::fit_angular` fits.
#[test]
fn blinn_phong_as_a_file_fitted_to_phong_8_gives_the_built_in_exponents() {
    let scene = Scene::default();
    assert!(
        (scene.material.phong_shininess - 8.0).abs() < f32::EPSILON,
        "the chapter's Phong 8"
    );
    let file = load("blinn-phong.wgsl");
    let floor =
        fit_param_floor(gpu(), &file, 0, Model::Phong, 8.0, &scene, (160, 120)).expect("fits");
    eprintln!("floor pixels: {floor:?}");
    // 5.54 is quoted to two decimals; the fits differ in their weights (peak-normalized here,
    // plain lobes there, both peaking at 1 at the mirror pixel), by far less than 0.01.
    assert!((floor.value - 5.54).abs() <= 0.01, "{floor:?}");
    assert!(!floor.at_range_end, "{floor:?}");
    for incidence in [0.0, 30.0, 60.0] {
        let plane = fit_param(gpu(), &file, 0, Model::Phong, 8.0, incidence).expect("fits");
        let built_in = fit_angular(8.0, incidence);
        eprintln!(
            "plane at {incidence}°: file {} built-in {}",
            plane.value, built_in.blinn_phong_shininess
        );
        // The file's sweep is 0.1° steps with equal weights, the built-in one graded panels:
        // the same least-squares exponent (1e-5 apart on lavapipe; 1e-3 leaves room for another
        // f32 GPU, while the fit moves by 6e-3 from 30° to 60°).
        assert!(
            (plane.value / built_in.blinn_phong_shininess - 1.0).abs() <= TOLERANCE,
            "{incidence}°: file {plane:?}, built-in {built_in:?}"
        );
    }
}

#[test]
fn ggx_and_beckmann_roughness_fitted_to_blinn_phong() {
    let scene = Scene::default();
    let mut table = vec![
        "| model | Blinn-Phong n | roughness, plane (30°) | rms | roughness, floor pixels | rms |"
            .to_owned(),
        "|---|---|---|---|---|---|".to_owned(),
    ];
    for file in ["ggx.wgsl", "beckmann.wgsl"] {
        let model = load(file);
        let mut previous = (f64::INFINITY, f64::INFINITY);
        for n in [8.0, 32.0, 128.0] {
            let plane = fit_param(gpu(), &model, 0, Model::BlinnPhong, n, 30.0).expect("fits");
            let floor = fit_param_floor(gpu(), &model, 0, Model::BlinnPhong, n, &scene, VIEW)
                .expect("fits");
            table.push(format!(
                "| {} | {n} | {:.4} | {:.2e} | {:.4} | {:.2e} |",
                model.header.name, plane.value, plane.rms, floor.value, floor.rms
            ));
            println!("{}", table[table.len() - 1]);
            // Broad lobes differ in shape (a microfacet lobe's 1 / (N.L N.V) rises toward
            // grazing): the residual is a figure to report, bounded loosely here.
            for fit in [&plane, &floor] {
                assert!(!fit.at_range_end && fit.rms < 0.25, "{file} {n}: {fit:?}");
            }
            // A sharper Blinn-Phong lobe asks for a smoother surface.
            assert!(
                plane.value < previous.0 && floor.value < previous.1,
                "{file} {n}"
            );
            previous = (plane.value, floor.value);
        }
    }
    println!(
        "chapter scene, floor pixels of a {}×{} view\n{}",
        VIEW.0,
        VIEW.1,
        table.join("\n")
    );
}

#[test]
fn model_fit_over_the_floor_pixels_from_the_command_line() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ggx = data("assets/models/ggx.wgsl");
    let ggx = ggx.to_str().expect("utf-8 path");
    let out = crate::common::cli_command(
        &[
            "model",
            "fit",
            ggx,
            "--to",
            "blinn-phong:32",
            "--over",
            "floor-pixels",
            "--width",
            "160",
            "--height",
            "120",
        ],
        dir.path(),
    )
    .output()
    .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains(
            "matches Blinn-Phong 32 over the floor pixels of the scene's camera at 160×120"
        ),
        "{stdout}"
    );
    assert!(
        stdout.contains("peak: a specular scale of ×") && stdout.contains("as Blinn-Phong 32"),
        "{stdout}"
    );
    let bad = crate::common::cli_command(
        &[
            "model",
            "fit",
            ggx,
            "--to",
            "blinn-phong:32",
            "--scene",
            "chapter",
        ],
        dir.path(),
    )
    .output()
    .expect("runs");
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&bad.stderr).contains("--scene: only with --over floor-pixels")
    );
}

#[test]
fn a_brdf_copy_of_blinn_phong_fits_back_its_exponent_with_a_peak_scale_of_one() {
    // blinn-phong.brdf returns the chapter's factor over N·L: lit by N·L on the floor it is the
    // built-in lobe, so over the plane (N·L fixed) and over the floor pixels (N·L varying) the
    // fit gives 32 back and nothing to scale.
    let dir = tempfile::tempdir().expect("tempdir");
    let file = data("assets/models/blinn-phong.brdf");
    let file = file.to_str().expect("utf-8 path");
    for over in [&["--incidence", "30"][..], &["--over", "floor-pixels"][..]] {
        let mut args = vec!["model", "fit", file, "--to", "blinn-phong:32"];
        args.extend_from_slice(over);
        let out = crate::common::cli_command(&args, dir.path())
            .output()
            .expect("runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(0), "{over:?}: {stdout}");
        assert!(
            stdout.contains("shininess = 32.0000 matches Blinn-Phong 32"),
            "{over:?}: {stdout}"
        );
        assert!(
            stdout.contains("a specular scale of ×1.0000"),
            "{over:?}: {stdout}"
        );
    }
}
