//! Model files (a user's lobe in WGSL, GLSL or a .brdf file): every shipped example loads, and every bad file gets
//! its own named error at its place in the file, never a panic.

use std::path::{Path, PathBuf};

use specular_lab::gpu::lobe_eval::LobeCase;
use specular_lab::model_file::{self, ModelFileError};

/// The evaluator's cases for normal `n`, light `l` and each of `views`, in f32.
fn lobe_cases(n: glam::DVec3, l: glam::DVec3, views: &[glam::DVec3]) -> Vec<LobeCase> {
    let f32s = |v: glam::DVec3| v.as_vec3().to_array();
    views
        .iter()
        .map(|&v| LobeCase::new(f32s(n), f32s(l), f32s(v)))
        .collect()
}

fn data(folder: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(folder)
}

#[test]
fn every_shipped_model_loads_with_its_parameters() {
    let mut names = Vec::new();
    for entry in std::fs::read_dir(data("assets/models")).expect("assets/models") {
        let path = entry.expect("entry").path();
        let model = model_file::load_model_file(&path)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        // Lambert + GGX: a colour (three channels), a bool and two floats; anisotropic Ward
        // two roughnesses; the others one.
        let wanted = if path.ends_with("lambert-ggx.brdf") {
            6
        } else if path.ends_with("anisotropic-ward.wgsl") {
            2
        } else {
            1
        };
        assert_eq!(model.header.params.len(), wanted, "{}", path.display());
        names.push(model.header.name);
    }
    names.sort();
    // Eight in WGSL, three in GLSL, three .brdf files.
    assert_eq!(names.len(), 14, "{names:?}");
}

/// Each bad file, the place its error points at and what the message must say.
const BAD_MODELS: [(&str, &str, &str); 53] = [
    (
        "bad-number.brdf",
        "4:21",
        "'roughness': expected a finite number, found '0.3x'",
    ),
    (
        "bool-bad-default.brdf",
        "3:16",
        "'isotropic': a bool's default is 0 or 1, found 'yes'",
    ),
    // naga places a parameter's use at its `#define`: the error goes to the nearest use.
    (
        "bool-used-as-float.brdf",
        "8:25",
        "can't work with float and bool (a `bool` parameter is a bool, not a number: write \
         `bright ? 1.0 : 0.0`); placed at the use of `bright` nearest the expression naga names",
    ),
    (
        "bool-used-as-float-beside-a-float.brdf",
        "11:17",
        "can't work with bool and float (a `bool` parameter is a bool, not a number: write \
         `bright ? 1.0 : 0.0`); placed at the use of `bright` nearest",
    ),
    (
        "color-missing-channel.brdf",
        "3:1",
        "expected `color NAME R G B`, found 'color tint 1 0.5'",
    ),
    (
        "loop.brdf",
        "9:5",
        "a loop in 'BRDF': model files may not loop",
    ),
    (
        "missing-end-parameters.brdf",
        "4:1",
        "'::begin shader': the parameter block opened at line 2 is still open",
    ),
    (
        "missing-end-shader.brdf",
        "5:1",
        "'::begin shader' has no '::end shader'",
    ),
    (
        "no-brdf-function.brdf",
        "6:1",
        "no function 'BRDF' in the shader block",
    ),
    (
        "not-analytic.brdf",
        "1:1",
        "not an analytic .brdf file: the first line is 'measured', not 'analytic'; supported: BRDF Explorer's analytic .brdf files",
    ),
    ("not-utf8.brdf", "3:23", "not UTF-8 text (byte 0xe9)"),
    (
        "syntax-error.brdf",
        "9:5",
        "Expected Comma or Semicolon, found Return",
    ),
    ("unknown-identifier.brdf", "8:32", "unknown identifier 'H'"),
    (
        "unknown-parameter-type.brdf",
        "4:1",
        "unknown parameter type 'int' (known: float, bool, color)",
    ),
    (
        "wrong-signature.brdf",
        "7:1",
        "'BRDF' takes 3 arguments, not 5; expected `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`",
    ),
    (
        "binding.wgsl",
        "4:23",
        "global 'strength': a model file may not declare resources or bindings",
    ),
    (
        "entry-point.wgsl",
        "8:1",
        "entry point 'main': a model file holds functions only",
    ),
    (
        "header-default-outside-range.wgsl",
        "2:4",
        "'shininess': default 5000 lies outside 0.1..1000",
    ),
    (
        "header-duplicate-parameter.wgsl",
        "3:4",
        "parameter 'shininess' is declared twice",
    ),
    (
        "header-min-above-max.wgsl",
        "2:4",
        "'shininess': min 1000 is not below max 0.1",
    ),
    (
        "header-missing-model.wgsl",
        "1:1",
        "no `// @model NAME` line",
    ),
    (
        "header-unknown-line.wgsl",
        "2:4",
        "unknown header line '@parameter'",
    ),
    (
        "header-unknown-scale.wgsl",
        "2:4",
        "unknown scale 'cubic' of 'shininess': expected linear or log",
    ),
    (
        "loop-for.wgsl",
        "6:5",
        "a loop in 'specular': model files may not loop",
    ),
    (
        "loop-while-in-helper.wgsl",
        "7:9",
        "a loop in 'helper': model files may not loop",
    ),
    (
        "no-specular-function.wgsl",
        "1:1",
        "no function 'specular': define `fn specular(n: vec3<f32>",
    ),
    ("not-utf8.wgsl", "3:7", "not UTF-8 text (byte 0xe9)"),
    (
        "override.wgsl",
        "4:1",
        "override 'strength': a model's settings are `@param` lines",
    ),
    (
        "parameter-name-mismatch.wgsl",
        "4:1",
        "argument 5 is 'exponent', but the header's parameter 1 is 'shininess'",
    ),
    (
        "recursion.wgsl",
        "4:4",
        "declaration of `halve` is recursive",
    ),
    (
        "reserved-name.wgsl",
        "4:4",
        "names starting with 'specular_lab_' are the tool's own",
    ),
    (
        "syntax-missing-semicolon.wgsl",
        "6:5",
        "expected `;`, found \"return\"",
    ),
    (
        "type-mismatch.wgsl",
        "6:12",
        "in 'specular': Operation Multiply can't work with f32 and i32",
    ),
    (
        "unclosed-brace.wgsl",
        "6:1",
        "expected statement, found the end of the file",
    ),
    ("unknown-identifier.wgsl", "6:20", "unknown identifier 'nh'"),
    (
        "wrong-argument-count.wgsl",
        "4:1",
        "'specular' takes 4 arguments, not 5; expected `fn specular(",
    ),
    (
        "wrong-return-type.wgsl",
        "4:1",
        "'specular' does not return an f32 (or a vec3<f32>: RGB)",
    ),
    // GLSL: every place in the user's file, never in the generated wrapper.
    (
        "header-unknown-line.glsl",
        "2:4",
        "unknown header line '@parameter'",
    ),
    (
        "int-return.glsl",
        "6:16",
        "in 'specular': The `return` expression does not match the declared return type",
    ),
    (
        "loop-for.glsl",
        "6:5",
        "a loop in 'specular': model files may not loop",
    ),
    (
        "loop-while-in-helper.glsl",
        "6:5",
        "a loop in 'halve': model files may not loop",
    ),
    (
        "main.glsl",
        "10:1",
        "entry point 'main': a model file holds functions only",
    ),
    (
        "no-specular-function.glsl",
        "1:1",
        "no function 'specular': define `float specular(vec3 n, vec3 l, vec3 v, vec3 h, float \
         shininess)`",
    ),
    ("not-utf8.glsl", "3:7", "not UTF-8 text (byte 0xe9)"),
    (
        "reserved-name.glsl",
        "4:7",
        "names starting with 'specular_lab_' are the tool's own",
    ),
    (
        "shader-input.glsl",
        "4:30",
        "'normal' is a shader input or output: a model file may not declare or read them",
    ),
    (
        "syntax-missing-semicolon.glsl",
        "6:5",
        "Expected Comma or Semicolon, found Return",
    ),
    (
        "unclosed-brace.glsl",
        "5:47",
        "the file ends before the declaration does",
    ),
    (
        "uniform-block.glsl",
        "4:29",
        "global 'Strength': a model file may not declare resources or bindings",
    ),
    ("unknown-identifier.glsl", "6:20", "unknown identifier 'nh'"),
    (
        "version-line.glsl",
        "4:1",
        "a model file has no `#version` line",
    ),
    (
        "wrong-argument-count.glsl",
        "4:1",
        "'specular' takes 4 arguments, not 5; expected `float specular(vec3 n, vec3 l, vec3 v, \
         vec3 h, float shininess)`",
    ),
    (
        "wrong-argument-type.glsl",
        "4:1",
        "argument 5 ('shininess') is not a float",
    ),
];

#[test]
fn every_bad_model_file_is_named_at_its_place() {
    let folder = data("tests/data/bad_models");
    let on_disk = std::fs::read_dir(&folder).expect("bad_models").count();
    assert_eq!(
        on_disk,
        BAD_MODELS.len(),
        "every file of the corpus has its row"
    );
    for (file, place, wanted) in BAD_MODELS {
        let path = folder.join(file);
        let e = model_file::load_model_file(&path).expect_err(file);
        let shown = e.to_string();
        let prefix = format!("{}:{place}: ", path.display());
        assert!(shown.starts_with(&prefix), "{file}: {shown}");
        assert!(shown.contains(wanted), "{file}: {shown}");
        assert!(!shown.contains('\n'), "{file}: one line: {shown}");
    }
}

#[test]
fn a_huge_file_a_folder_and_a_device_are_refused_unread() {
    let dir = tempfile::tempdir().expect("tempdir");
    let huge = dir.path().join("huge.wgsl");
    let line = "// padding padding padding padding padding padding padding padding padding\n";
    std::fs::write(&huge, line.repeat(4000)).expect("write");
    let e = model_file::load_model_file(&huge).expect_err("huge");
    assert!(matches!(e, ModelFileError::Read { .. }), "{e}");
    assert!(e.to_string().contains("larger than 262144 bytes"), "{e}");
    // A 60 MB .brdf file (sparse: no 60 MB written) is refused by its size, never read.
    let huge_brdf = dir.path().join("huge.brdf");
    std::fs::File::create(&huge_brdf)
        .and_then(|f| f.set_len(60 << 20))
        .expect("a sparse file");
    let e = model_file::load_model_file(&huge_brdf).expect_err("60 MB");
    assert!(matches!(e, ModelFileError::Read { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("larger than 262144 bytes (62914560 bytes)"),
        "{e}"
    );
    let e = model_file::load_model_file(dir.path()).expect_err("a folder");
    assert!(
        e.to_string().ends_with("not a regular file (a directory)"),
        "{e}"
    );
    let e = model_file::load_model_file(Path::new("/dev/zero")).expect_err("a device");
    assert!(
        e.to_string()
            .ends_with("not a regular file (a character device)"),
        "{e}"
    );
}

/// The custom path is honest: the chapter's Phong and Blinn-Phong written as model files and
/// run on the GPU lie within 1/1024 of the f64 mirror of the built-in models, over the plane of
/// incidence at the chapter's exponents and beyond (1/1024 is the stability contract's own
/// tolerance for the built-in shader).
#[test]
fn the_chapters_models_as_files_match_the_f64_mirror_on_the_gpu() {
    use specular_lab::gpu::lobe_eval::LobeEvaluator;
    use specular_lab::shading::{self, Model};
    let gpu = crate::common::gpu();
    for (file, model) in [
        ("phong.wgsl", Model::Phong),
        ("blinn-phong.wgsl", Model::BlinnPhong),
        ("phong.glsl", Model::Phong),
        ("blinn-phong.glsl", Model::BlinnPhong),
    ] {
        let path = data("assets/models").join(file);
        let model_file = model_file::load_model_file(&path).expect("loads");
        let evaluator = LobeEvaluator::new(gpu, &model_file).expect("pipeline");
        // Light 30° from the normal; the viewer swept through the plane of incidence.
        let n = glam::DVec3::Z;
        let l = glam::DVec3::new(0.5, 0.0, 0.75_f64.sqrt());
        let views: Vec<glam::DVec3> = (0..=1800)
            .map(|i| {
                let theta = (f64::from(i) / 10.0 - 90.0).to_radians();
                glam::DVec3::new(-theta.sin(), 0.0, theta.cos())
            })
            .collect();
        let cases = lobe_cases(n, l, &views);
        for exponent in [1.0, 8.0, 32.0, 128.0, 1000.0] {
            let gpu_values = evaluator
                .evaluate(gpu, &cases, &[exponent as f32])
                .expect("evaluates");
            let mut worst = 0.0_f64;
            for (v, value) in views.iter().zip(&gpu_values) {
                let mirror = shading::light_terms(n, l, *v, model, exponent, false).specular;
                worst = worst.max((f64::from(*value) - mirror).abs());
            }
            assert!(
                worst <= 1.0 / 1024.0,
                "{file} at {exponent}: {worst:e} from the mirror"
            );
        }
    }
}

/// `model check` through the CLI: a safe model exits 0 with its table, the unsafe example
/// exits 1 naming inputs that break it, a bad file exits 2 with its place.
#[test]
fn model_check_exits_by_what_it_finds() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = |file: &Path| {
        let path = file.to_str().expect("utf-8 path");
        crate::common::cli_command(&["model", "check", path], dir.path())
            .output()
            .expect("runs")
    };
    let safe = run(&data("assets/models/blinn-phong-normalized.wgsl"));
    let stdout = String::from_utf8_lossy(&safe.stdout);
    assert_eq!(safe.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("| default (shininess = 32) | "), "{stdout}");
    assert!(stdout.contains("Verdict: clean"), "{stdout}");
    // Normalized Blinn-Phong keeps its energy at normal incidence: the albedo column's first
    // figure, to the quadrature's accuracy.
    let row = stdout
        .lines()
        .find(|l| l.starts_with("| default"))
        .expect("the default row");
    let albedo_0: f64 = row
        .split('|')
        .nth(7)
        .and_then(|c| c.split('/').next())
        .and_then(|a| a.trim().parse().ok())
        .expect("albedo");
    assert!(
        (albedo_0 - 1.0).abs() < 0.02,
        "albedo at normal incidence {albedo_0}"
    );

    let unsafe_model = run(&data("assets/models/unsafe-phong.wgsl"));
    let stdout = String::from_utf8_lossy(&unsafe_model.stdout);
    assert_eq!(unsafe_model.status.code(), Some(1), "{stdout}");
    assert!(
        stdout.contains("V at 180° (azimuth 0°) gives NaN"),
        "{stdout}"
    );
    assert!(String::from_utf8_lossy(&unsafe_model.stderr).contains("NaN/Inf or negative values"));

    let bad = run(&data("tests/data/bad_models/unknown-identifier.wgsl"));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(bad.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("unknown-identifier.wgsl:6:20: unknown identifier 'nh'"),
        "{stderr}"
    );
}

/// The generalised Match against two oracles: a model file fitted to its own built-in twin
/// gives back the exponent (residual at f32 noise), and Blinn-Phong as a file fitted to Phong 16
/// lands within 1 % of the built-in exponent fit (`analysis::matching`, f64 with its own
/// weighting of the sweep).
#[test]
fn fitting_a_model_file_finds_its_twin_and_agrees_with_the_exponent_fit() {
    use specular_lab::experiments::model_fit::fit_param;
    use specular_lab::shading::Model;
    let gpu = crate::common::gpu();
    let load =
        |file: &str| model_file::load_model_file(&data("assets/models").join(file)).expect("loads");
    let twin = fit_param(gpu, &load("phong.wgsl"), 0, Model::Phong, 8.0, 30.0).expect("fits");
    assert!((twin.value - 8.0).abs() < 1e-3, "{twin:?}");
    assert!(twin.rms < 1e-5 && !twin.at_range_end, "{twin:?}");
    let fit = fit_param(gpu, &load("blinn-phong.wgsl"), 0, Model::Phong, 16.0, 30.0).expect("fits");
    let reference = specular_lab::analysis::matching::fit_angular(16.0, 30.0).blinn_phong_shininess;
    assert!(
        (fit.value / reference - 1.0).abs() < 0.01,
        "model-file fit {} against the exponent fit {reference}",
        fit.value
    );
}

/// Every shipped model passes its own check (no NaN/Inf, no negative value at any setting), and
/// the unsafe example fails it: the check finds what it is for, and the examples are sane.
#[test]
fn every_shipped_model_checks_clean_but_the_unsafe_one() {
    let gpu = crate::common::gpu();
    for entry in std::fs::read_dir(data("assets/models")).expect("assets/models") {
        let path = entry.expect("entry").path();
        let model = model_file::load_model_file(&path).expect("loads");
        let check = specular_lab::experiments::model_check::check_model(gpu, &model)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let unsafe_example = path.ends_with("unsafe-phong.wgsl");
        assert_eq!(
            check.broken(),
            unsafe_example,
            "{}:\n{}",
            path.display(),
            check.to_markdown()
        );
    }
}

/// The evaluator hands a lobe L as L and V as V: a lobe of L alone gives cos 30° for every
/// viewer, one of V alone the viewer's own cosine. The chapter's lobes are symmetric in L and V,
/// so only such a lobe tells a swap.
#[test]
fn a_lobe_of_l_alone_or_v_alone_evaluates_its_own_direction_on_the_gpu() {
    use specular_lab::gpu::lobe_eval::LobeEvaluator;
    let gpu = crate::common::gpu();
    let n = glam::DVec3::Z;
    let l = glam::DVec3::new(0.5, 0.0, 0.75_f64.sqrt());
    let thetas: Vec<f64> = (0..=170).map(|i| f64::from(i) - 85.0).collect();
    let views: Vec<glam::DVec3> = thetas
        .iter()
        .map(|t| glam::DVec3::new(-t.to_radians().sin(), 0.0, t.to_radians().cos()))
        .collect();
    let cases = lobe_cases(n, l, &views);
    for direction in ['l', 'v'] {
        let file = crate::common::one_direction_model(direction);
        let evaluator = LobeEvaluator::new(gpu, &file).expect("pipeline");
        let values = evaluator.evaluate(gpu, &cases, &[]).expect("evaluates");
        for (theta, value) in thetas.iter().zip(&values) {
            let want = match direction {
                'l' => 30.0_f64.to_radians().cos(),
                _ => theta.to_radians().cos(),
            };
            // f32 on the GPU against f64 here: the stability contract's 1/1024.
            assert!(
                (f64::from(*value) - want).abs() <= 1.0 / 1024.0,
                "N·{direction} with V at {theta}°: {value}, by hand {want}"
            );
        }
    }
}
