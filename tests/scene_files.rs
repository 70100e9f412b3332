//! Scene files, scenes in PNGs and presets: round trips, the shipped preset files, and the
//! bad-input corpus in `tests/data/bad`.

// Round trips must be exact: floats are compared exactly on purpose.
#![allow(clippy::float_cmp)]

use std::path::{Path, PathBuf};

use glam::Vec3;
use rand_core::{Rng as _, SeedableRng as _};
use rand_xoshiro::SplitMix64;
use specular_lab::scene::presets::{self, PRESETS};
use specular_lab::scene::{ColorMode, Scene, ViewMode};
use specular_lab::scene_io::png_scene::{self, PngSceneError, SCENE_KEYWORD};
use specular_lab::scene_io::scene_file::{self, SceneFileError};
use specular_lab::scene_io::scene_source::{self, SceneSourceError};
use specular_lab::shading::Model;

fn manifest_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A small deterministic generator (`SplitMix64`) with the draws a random scene needs.
struct Rng(SplitMix64);

impl Rng {
    fn new(seed: u64) -> Self {
        Self(SplitMix64::seed_from_u64(seed))
    }

    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// Uniform in [0, 1) with 24 random bits: most values need 8 or 9 significant digits.
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }

    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        (lo + (hi - lo) * self.unit()).clamp(lo, hi)
    }

    /// Log-uniform in [lo, hi], lo > 0.
    fn log_range(&mut self, lo: f32, hi: f32) -> f32 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit())
            .exp()
            .clamp(lo, hi)
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[(self.next() % items.len() as u64) as usize]
    }

    fn flip(&mut self) -> bool {
        self.next() & 1 == 1
    }

    fn vec3(&mut self, extent: f32) -> Vec3 {
        Vec3::new(
            self.range(-extent, extent),
            self.range(-extent, extent),
            self.range(-extent, extent),
        )
    }
}

/// A valid scene unlike the default in every field; every 7th draws edge values.
fn random_scene(rng: &mut Rng, index: usize) -> Scene {
    let mut s = Scene::default();
    s.camera.position = rng.vec3(50.0);
    s.camera.yaw_deg = rng.range(-720.0, 720.0);
    s.camera.pitch_deg = rng.range(-89.0, 89.0);
    s.camera.fov_y_deg = rng.range(1.0, 170.0);
    s.camera.near = rng.log_range(1e-3, 10.0);
    s.camera.far = s.camera.near + rng.log_range(0.1, 1e5);
    s.light.position = rng.vec3(20.0);
    s.floor.size = rng.log_range(0.1, 100.0);
    s.floor.height = rng.range(-5.0, 5.0);
    s.floor.texture_repeat = rng.log_range(0.01, 100.0);
    s.floor.textured = rng.flip();
    s.floor.texture_path = rng
        .pick(&[
            None,
            Some("textures/wood 2.png"),
            Some("/abs/Böden/холст.jpg"),
            Some(r#"odd "quoted" \ name.png"#),
        ])
        .map(PathBuf::from);
    s.material.ambient = rng.unit();
    s.material.specular_strength = rng.range(0.0, 100.0);
    s.material.phong_shininess = rng.log_range(1e-3, 1e7);
    s.material.blinn_phong_shininess = rng.log_range(1e-3, 1e7);
    s.material.normalized = rng.flip();
    s.material.link = rng.flip();
    s.material.link_ratio = rng.range(0.01, 100.0);
    s.model = rng.pick(&Model::ALL);
    s.color_mode = rng.pick(&ColorMode::ALL);
    s.show_light_marker = rng.flip();
    s.view.mode = rng.pick(&ViewMode::ALL);
    s.view.wipe_position = rng.unit();
    s.view.difference_scale = rng.log_range(1e-3, 100.0);
    if index.is_multiple_of(7) {
        // The ends of the ranges, the smallest floats, a negative zero.
        s.camera.position = Vec3::new(-1e4, 1e4, -0.0);
        s.camera.yaw_deg = f32::MIN_POSITIVE;
        s.camera.pitch_deg = -89.0;
        s.camera.fov_y_deg = 170.0;
        s.camera.near = 1e3;
        s.camera.far = 1e6;
        s.light.position = Vec3::new(1e-45, -1e-38, 9_999.999);
        s.floor.size = 2e4;
        s.material.phong_shininess = 1e7;
        s.material.blinn_phong_shininess = 0.0;
        s.material.link_ratio = 0.01;
        s.view.wipe_position = 1.0;
    }
    s.validate().expect("the generator makes valid scenes");
    s
}

fn random_scenes() -> Vec<Scene> {
    let mut rng = Rng::new(0x5eed_cafe);
    (0..300).map(|i| random_scene(&mut rng, i)).collect()
}

/// Every f32 of `s`, bit for bit, so that -0.0 and 0.0 count as different.
fn float_bits(s: &Scene) -> Vec<u32> {
    let c = &s.camera;
    let m = &s.material;
    let mut v: Vec<f32> = Vec::new();
    v.extend(c.position.to_array());
    v.extend([c.yaw_deg, c.pitch_deg, c.fov_y_deg, c.near, c.far]);
    v.extend(s.light.position.to_array());
    v.extend([s.floor.size, s.floor.height, s.floor.texture_repeat]);
    v.extend([
        m.ambient,
        m.specular_strength,
        m.phong_shininess,
        m.blinn_phong_shininess,
        m.link_ratio,
    ]);
    v.extend([s.view.wipe_position, s.view.difference_scale]);
    v.into_iter().map(f32::to_bits).collect()
}

#[test]
fn the_default_scene_round_trips() {
    let text = scene_file::to_toml(&Scene::default()).expect("valid");
    assert_eq!(
        scene_file::parse_scene(&text, "d.toml").expect("parses"),
        Scene::default()
    );
    // Numbers are written in their shortest form.
    assert!(text.contains("near = 0.1\n"), "{text}");
    assert!(text.contains("difference_scale = 0.3\n"), "{text}");
}

#[test]
fn random_scenes_round_trip_through_toml_exactly() {
    for (i, scene) in random_scenes().iter().enumerate() {
        let text = scene_file::to_toml(scene).expect("valid");
        let back = scene_file::parse_scene(&text, "r.toml")
            .unwrap_or_else(|e| panic!("scene {i}: {e}\n{text}"));
        assert_eq!(&back, scene, "scene {i}\n{text}");
        assert_eq!(float_bits(&back), float_bits(scene), "scene {i}\n{text}");
    }
}

#[test]
fn random_scenes_round_trip_through_png_with_their_pixels() {
    let image = image::RgbaImage::from_fn(23, 11, |x, y| {
        image::Rgba([
            (x * 11) as u8,
            (y * 23) as u8,
            (x ^ y) as u8,
            (255 - x) as u8,
        ])
    });
    for (i, scene) in random_scenes().iter().enumerate().step_by(10) {
        let bytes = png_scene::encode_png_with_scene(&image, scene).expect("encodes");
        let back = png_scene::read_scene_from_png(&bytes, "r.png")
            .unwrap_or_else(|e| panic!("scene {i}: {e}"));
        assert_eq!(&back, scene, "scene {i}");
        assert_eq!(float_bits(&back), float_bits(scene), "scene {i}");
        let decoded = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
            .expect("a PNG")
            .into_rgba8();
        assert_eq!(decoded, image, "scene {i}");
    }
}

#[test]
fn errors_name_file_line_column_and_field() {
    let text = "[light]\n# up\n    position = [0.0, nan, 0.0]\n";
    let e = scene_file::parse_scene(text, "scenes/a.toml").expect_err("NaN");
    assert_eq!(
        e.to_string(),
        "scenes/a.toml:3:22: light.position.y: expected a finite number in [-10000, 10000], \
         found NaN"
    );
    let at = e.location().expect("located");
    assert_eq!((at.line, at.column), (3, 22));
}

#[test]
fn empty_and_partial_files_take_the_defaults() {
    let dir = tempfile::tempdir().expect("temp dir");
    let empty = dir.path().join("empty.toml");
    std::fs::write(&empty, "").expect("write");
    assert_eq!(
        scene_file::load_scene(&empty).expect("valid"),
        Scene::default()
    );
    let partial = dir.path().join("partial.toml");
    std::fs::write(
        &partial,
        "model = \"blinn-phong\"\n[material]\nphong_shininess = 2\n",
    )
    .expect("write");
    let s = scene_file::load_scene(&partial).expect("valid");
    assert_eq!(s.model, Model::BlinnPhong);
    assert_eq!(s.material.phong_shininess, 2.0);
    assert_eq!(s.material.blinn_phong_shininess, 32.0);
    assert_eq!(s.camera, Scene::default().camera);
}

#[test]
fn a_missing_file_is_named_with_the_reason() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("nowhere.toml");
    let e = scene_file::load_scene(&path).expect_err("missing");
    let msg = e.to_string();
    assert!(matches!(e, SceneFileError::Read { .. }), "{msg}");
    assert!(msg.contains("nowhere.toml"), "{msg}");
    // The operating system's reason, whatever its wording: more than the file name.
    assert!(msg.len() > path.display().to_string().len() + 30, "{msg}");
    let e = scene_file::load_scene(dir.path()).expect_err("a folder");
    assert!(matches!(e, SceneFileError::Read { .. }), "{e}");
    let e = png_scene::load_scene_from_png(&dir.path().join("gone.png")).expect_err("missing");
    assert!(matches!(e, PngSceneError::Read { .. }), "{e}");
    assert!(e.to_string().contains("gone.png"), "{e}");
}

#[test]
fn an_oversized_file_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("big.toml");
    let big = "# padding\n".repeat((scene_file::MAX_SCENE_FILE_BYTES / 10 + 1) as usize);
    std::fs::write(&path, big).expect("write");
    let e = scene_file::load_scene(&path).expect_err("too large");
    assert!(e.to_string().contains("larger than"), "{e}");
}

#[test]
fn save_is_atomic_refuses_to_overwrite_and_round_trips() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("s.toml");
    let mut rng = Rng::new(7);
    let mut scene = random_scene(&mut rng, 1);
    scene.floor.texture_path = None;
    scene_file::save_scene(&path, &scene, false).expect("saved");
    assert_eq!(scene_file::load_scene(&path).expect("loads"), scene);
    let other = random_scene(&mut rng, 2);
    let e = scene_file::save_scene(&path, &other, false).expect_err("exists");
    assert!(matches!(e, SceneFileError::Save(_)), "{e}");
    assert!(e.to_string().contains("already exists"), "{e}");
    assert_eq!(scene_file::load_scene(&path).expect("loads"), scene);
    let mut other = other;
    other.floor.texture_path = None;
    scene_file::save_scene(&path, &other, true).expect("overwritten");
    assert_eq!(scene_file::load_scene(&path).expect("loads"), other);
    // Nothing else was left in the folder.
    assert_eq!(std::fs::read_dir(dir.path()).expect("listing").count(), 1);
    // An invalid scene is not written.
    let mut bad = Scene::default();
    bad.view.wipe_position = 2.0;
    let e = scene_file::save_scene(&dir.path().join("bad.toml"), &bad, false).expect_err("bad");
    assert!(e.to_string().contains("view.wipe_position"), "{e}");
    assert!(!dir.path().join("bad.toml").exists());
}

#[test]
fn texture_paths_are_relative_to_the_scene_file() {
    let dir = tempfile::tempdir().expect("temp dir");
    let sub = dir.path().join("scenes");
    std::fs::create_dir(&sub).expect("folder");
    std::fs::write(
        sub.join("s.toml"),
        "[floor]\ntexture_path = \"tex/wood.png\"\n",
    )
    .expect("write");
    let scene = scene_file::load_scene(&sub.join("s.toml")).expect("valid");
    assert_eq!(scene.floor.texture_path, Some(sub.join("tex/wood.png")));
    // Saved beside the texture's folder: written relative again, and read back the same.
    scene_file::save_scene(&sub.join("copy.toml"), &scene, false).expect("saved");
    let text = std::fs::read_to_string(sub.join("copy.toml")).expect("read");
    assert!(text.contains("texture_path = \"tex/wood.png\""), "{text}");
    let again = scene_file::load_scene(&sub.join("copy.toml")).expect("valid");
    assert_eq!(again, scene);
    // Saved elsewhere: written as a path that still finds the same file.
    scene_file::save_scene(&dir.path().join("up.toml"), &scene, false).expect("saved");
    let up = scene_file::load_scene(&dir.path().join("up.toml")).expect("valid");
    assert_eq!(up.floor.texture_path, Some(sub.join("tex/wood.png")));
    // The same holds for a PNG's scene.
    let png = png_scene::encode_png_with_scene(
        &image::RgbaImage::new(1, 1),
        &scene_file::parse_scene("[floor]\ntexture_path = \"t.png\"\n", "x").expect("valid"),
    )
    .expect("encodes");
    std::fs::write(sub.join("shot.png"), png).expect("write");
    let from_png = png_scene::load_scene_from_png(&sub.join("shot.png")).expect("valid");
    assert_eq!(from_png.floor.texture_path, Some(sub.join("t.png")));
}

#[test]
fn scene_args_resolve_to_files_then_presets() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut rng = Rng::new(11);
    let mut scene = random_scene(&mut rng, 3);
    scene.floor.texture_path = None;
    let toml_path = dir.path().join("a.toml");
    scene_file::save_scene(&toml_path, &scene, false).expect("saved");
    let arg = |p: &Path| p.to_str().expect("UTF-8 temp path").to_owned();
    assert_eq!(
        scene_source::resolve_scene_arg(&arg(&toml_path)).expect("loads"),
        scene
    );
    let png =
        png_scene::encode_png_with_scene(&image::RgbaImage::new(2, 2), &scene).expect("encodes");
    let png_path = dir.path().join("shot.png");
    std::fs::write(&png_path, &png).expect("write");
    assert_eq!(
        scene_source::resolve_scene_arg(&arg(&png_path)).expect("loads"),
        scene
    );
    // A PNG is known by its signature too, whatever its name.
    let renamed = dir.path().join("shot.bin");
    std::fs::write(&renamed, &png).expect("write");
    assert_eq!(
        scene_source::resolve_scene_arg(&arg(&renamed)).expect("loads"),
        scene
    );
    for p in PRESETS {
        assert_eq!(
            scene_source::resolve_scene_arg(p.name).expect("a preset"),
            presets::preset_scene(p.name).expect("a preset"),
            "{}",
            p.name
        );
    }
    let e = scene_source::resolve_scene_arg("cutof").expect_err("a typo");
    assert!(matches!(e, SceneSourceError::Unknown { .. }), "{e}");
    assert!(e.to_string().contains("chapter-default"), "{e}");
}

#[test]
fn shipped_preset_files_match_the_presets() {
    let folder = manifest_dir().join("assets/scenes");
    // SPECULAR_LAB_WRITE_PRESETS=1 rewrites the files from the code.
    let write = std::env::var_os("SPECULAR_LAB_WRITE_PRESETS").is_some();
    for p in PRESETS {
        let path = folder.join(format!("{}.toml", p.name));
        let text = scene_source::preset_file_text(p).expect("valid");
        if write {
            std::fs::create_dir_all(&folder).expect("folder");
            std::fs::write(&path, &text).expect("write");
        }
        let shipped =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(
            scene_file::load_scene(&path).expect("valid"),
            presets::preset_scene(p.name).expect("a preset"),
            "{} does not load to its preset",
            path.display()
        );
        assert_eq!(
            shipped,
            text,
            "{} is stale: run SPECULAR_LAB_WRITE_PRESETS=1 cargo test --test scene_files",
            path.display()
        );
    }
    let mut shipped: Vec<String> = std::fs::read_dir(&folder)
        .expect("assets/scenes")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    shipped.sort();
    let mut expected: Vec<String> = PRESETS.iter().map(|p| format!("{}.toml", p.name)).collect();
    expected.sort();
    assert_eq!(shipped, expected, "assets/scenes holds exactly the presets");
}

/// One row of `tests/data/bad/README.md`.
struct BadInput {
    file: String,
    kind: String,
    fragment: String,
}

fn corpus() -> Vec<BadInput> {
    let readme = std::fs::read_to_string(manifest_dir().join("tests/data/bad/README.md"))
        .expect("tests/data/bad/README.md");
    readme
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|line| {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            let unquote = |cell: &str| {
                cell.trim_start_matches('`')
                    .trim_end_matches('`')
                    .trim()
                    .to_owned()
            };
            assert_eq!(cells.len(), 6, "{line}");
            BadInput {
                file: unquote(cells[1]),
                kind: cells[2].to_owned(),
                fragment: unquote(cells[4]),
            }
        })
        .collect()
}

#[test]
fn the_corpus_is_listed_in_full() {
    let rows = corpus();
    let mut listed: Vec<&str> = rows.iter().map(|r| r.file.as_str()).collect();
    listed.sort_unstable();
    let mut present: Vec<String> = std::fs::read_dir(manifest_dir().join("tests/data/bad"))
        .expect("tests/data/bad")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n != "README.md")
        .collect();
    present.sort();
    assert_eq!(listed, present);
    assert!(rows.len() >= 30);
}

#[test]
fn every_bad_input_is_refused_with_its_message() {
    let folder = manifest_dir().join("tests/data/bad");
    for row in corpus() {
        let path = folder.join(&row.file);
        let arg = path.to_str().expect("UTF-8 path");
        let result = scene_source::resolve_scene_arg(arg);
        match row.kind.as_str() {
            "error" => {
                let msg = result
                    .map(|_| ())
                    .expect_err(&format!("{} must be refused", row.file))
                    .to_string();
                assert!(msg.contains(&row.file), "{}: {msg}", row.file);
                assert!(
                    msg.contains(&row.fragment),
                    "{}: {msg}\nexpected to contain: {}",
                    row.file,
                    row.fragment
                );
                // The loader for the file's kind says the same.
                let direct = if path.extension().is_some_and(|e| e == "png") {
                    png_scene::load_scene_from_png(&path)
                        .map(|_| ())
                        .map_err(|e| e.to_string())
                } else {
                    scene_file::load_scene(&path)
                        .map(|_| ())
                        .map_err(|e| e.to_string())
                };
                assert_eq!(direct, Err(msg), "{}", row.file);
            }
            "texture" => {
                let scene = result.unwrap_or_else(|e| panic!("{}: {e}", row.file));
                let texture = scene.floor.texture_path.expect("names a texture");
                assert_eq!(texture.parent(), Some(folder.as_path()), "{}", row.file);
                let msg = specular_lab::texture::load_texture_file(&texture)
                    .map(|_| ())
                    .expect_err(&format!("the texture of {} must fail", row.file))
                    .to_string();
                assert!(msg.contains(&row.fragment), "{}: {msg}", row.file);
            }
            other => panic!("{}: unknown kind '{other}'", row.file),
        }
    }
}

#[test]
fn a_png_scene_error_points_into_the_chunk() {
    let path = manifest_dir().join("tests/data/bad/scene-chunk-nan.png");
    let e = png_scene::load_scene_from_png(&path).expect_err("NaN");
    let msg = e.to_string();
    assert!(
        msg.contains(&format!(
            "scene-chunk-nan.png[{SCENE_KEYWORD}]:3:8: camera.near"
        )),
        "{msg}"
    );
    let PngSceneError::Scene(inner) = e else {
        panic!("a scene error: {msg}");
    };
    assert_eq!(inner.location().map(|l| l.line), Some(3));
}

/// Rewrites the binary PNGs of the corpus; run by hand when the corpus changes:
/// `cargo test --test scene_files -- --ignored write_png_corpus`.
#[test]
#[ignore = "writes into tests/data/bad"]
fn write_png_corpus() {
    fn png(text: Option<&str>) -> Vec<u8> {
        let image = image::RgbaImage::from_fn(8, 8, |x, y| {
            image::Rgba([(x * 30) as u8, (y * 30) as u8, 128, 255])
        });
        let mut bytes = Vec::new();
        let mut encoder = png::Encoder::new(&mut bytes, 8, 8);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        match text {
            Some(t) => encoder.add_itxt_chunk(SCENE_KEYWORD.to_owned(), t.to_owned()),
            None => encoder.add_text_chunk("Software".to_owned(), "not specular-lab".to_owned()),
        }
        .expect("chunk");
        let mut writer = encoder.write_header().expect("header");
        writer.write_image_data(image.as_raw()).expect("pixels");
        writer.finish().expect("finished");
        bytes
    }
    let idat = |bytes: &[u8]| {
        bytes
            .windows(4)
            .position(|w| w == b"IDAT")
            .expect("an IDAT chunk")
    };
    let dir = manifest_dir().join("tests/data/bad");
    let write = |name: &str, bytes: &[u8]| std::fs::write(dir.join(name), bytes).expect(name);
    write("no-scene-chunk.png", &png(None));
    let full = png(Some(
        &scene_file::to_toml(&Scene::default()).expect("valid"),
    ));
    // Cut inside the image data, after the scene chunk.
    write("truncated.png", &full[..idat(&full) + 10]);
    write(
        "scene-chunk-bad-toml.png",
        &png(Some(
            "# Scene written by hand.\n[light\nposition = [0.0, 1.0, 0.0]\n",
        )),
    );
    write(
        "scene-chunk-nan.png",
        &png(Some("[camera]\nfov_y_deg = 45.0\nnear = nan\n")),
    );
    // One byte of the image data flipped: the data no longer inflates.
    let mut corrupt = png(None);
    let at = idat(&corrupt) + 6;
    corrupt[at] ^= 0xff;
    write("corrupt-texture.png", &corrupt);
}

#[test]
fn a_model_files_specular_scale_round_trips_and_a_bad_one_names_its_field() {
    let toml = "[[model_files]]\npath = \"ggx.wgsl\"\nspecular_scale = 0.125\n";
    let scene = scene_file::parse_scene(toml, "scaled.toml").expect("parses");
    assert_eq!(scene.model_files[0].specular_scale, 0.125);
    let written = scene_file::to_toml(&scene).expect("writes");
    assert!(written.contains("specular_scale = 0.125"), "{written}");
    assert_eq!(
        scene_file::parse_scene(&written, "again.toml").expect("parses"),
        scene
    );
    // Left out, it is 1, and a scale of 1 is not written.
    let plain = scene_file::parse_scene("[[model_files]]\npath = \"ggx.wgsl\"\n", "plain.toml")
        .expect("parses");
    assert_eq!(plain.model_files[0].specular_scale, 1.0);
    assert!(
        !scene_file::to_toml(&plain)
            .expect("writes")
            .contains("specular_scale")
    );
    for bad in ["0", "-2", "nan", "inf"] {
        let text = format!("[[model_files]]\npath = \"ggx.wgsl\"\nspecular_scale = {bad}\n");
        let e = scene_file::parse_scene(&text, "bad.toml").expect_err(bad);
        let said = e.to_string();
        assert!(
            said.contains("model_files[0].specular_scale") && said.contains("above 0"),
            "{bad}: {said}"
        );
    }
}
