//! The headless CLI as a user runs it: real process, real files.

use crate::common::{self, files_in, specular_lab, stderr};
use std::path::Path;
use std::process::{Command, Output};

#[test]
fn render_writes_an_image_of_the_requested_size_that_is_not_blank() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "render",
            "--out",
            "floor.png",
            "--width",
            "320",
            "--height",
            "200",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let image = image::open(dir.path().join("floor.png"))
        .expect("a PNG")
        .into_rgba8();
    assert_eq!(image.dimensions(), (320, 200));
    let distinct: std::collections::HashSet<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    assert!(
        distinct.len() > 200,
        "only {} distinct colours",
        distinct.len()
    );
    // Only the output is left: no temporary file.
    assert_eq!(files_in(dir.path()), ["floor.png"]);
}

#[test]
fn render_defaults_to_800_by_600() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(&["render", "--out", "a.png"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    let a = image::open(dir.path().join("a.png"))
        .expect("png")
        .into_rgba8();
    assert_eq!(a.dimensions(), (800, 600));
    // The chapter's scene: the same pixels as the chapter-default preset at that size.
    let out = specular_lab(
        &["render", "--scene", "chapter-default", "--out", "b.png"],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let b = image::open(dir.path().join("b.png"))
        .expect("png")
        .into_rgba8();
    assert!(a == b, "the default render is not the chapter's scene");
    // Above the horizon: the chapter's clear grey 0.1, 25.5 of 255.
    let corner = a.get_pixel(0, 0);
    assert!(
        corner[0].abs_diff(26) <= 1 && corner[0] == corner[2],
        "{corner:?}"
    );
}

// The flag tests below render onto a black floor texture (--texture black.png) without the
// light marker: the ambient and diffuse terms are then 0 and each pixel is the specular term
// alone, 0.3 · lobe, white, which a hand calculation gives per pixel.

const FW: u32 = 320;
const FH: u32 = 240;

/// A 4 × 4 black PNG in `dir`, the floor texture of the flag tests.
fn black_texture(dir: &Path) {
    image::RgbaImage::from_pixel(4, 4, image::Rgba([0, 0, 0, 255]))
        .save(dir.join("black.png"))
        .expect("write the texture");
}

/// `render` at `FW` × `FH` onto the black floor with `extra` flags, decoded.
fn render_flags(dir: &Path, name: &str, extra: &[&str]) -> image::RgbaImage {
    let size = [FW.to_string(), FH.to_string()];
    let mut args = vec![
        "render",
        "--out",
        name,
        "--texture",
        "black.png",
        "--no-marker",
        "--width",
        size[0].as_str(),
        "--height",
        size[1].as_str(),
    ];
    args.extend_from_slice(extra);
    let out = specular_lab(&args, dir);
    assert!(out.status.success(), "{extra:?}: {}", stderr(&out));
    image::open(dir.join(name)).expect("png").into_rgba8()
}

/// The chapter's view by hand: the floor point at pixel centre (px + 0.5, py + 0.5) of an
/// `FW` × `FH` image, for the eye at (0, 0, 3) looking along −z with a 45° vertical field of
/// view, on the 20 m floor square at y = −0.5.
fn hand_floor_point(px: u32, py: u32) -> Option<glam::DVec3> {
    let tan = 22.5f64.to_radians().tan();
    let ndc_x = 2.0 * (f64::from(px) + 0.5) / f64::from(FW) - 1.0;
    let ndc_y = 1.0 - 2.0 * (f64::from(py) + 0.5) / f64::from(FH);
    let dir = glam::DVec3::new(
        ndc_x * tan * f64::from(FW) / f64::from(FH),
        ndc_y * tan,
        -1.0,
    );
    let t = -0.5 / dir.y;
    let p = glam::DVec3::new(0.0, 0.0, 3.0) + t * dir;
    (t > 0.0 && p.x.abs() <= 10.0 && p.z.abs() <= 10.0).then_some(p)
}

/// The specular term 0.3 · lobe of every pixel by the chapter's formulas (Phong
/// max(V·R, 0)^n, R = 2(N·L)N − L; Blinn-Phong max(N·H, 0)^n, H = normalize(L + V)), None off
/// the floor.
fn hand_specular(light: [f64; 3], blinn_phong: bool, n: f64) -> Vec<Option<f64>> {
    let eye = glam::DVec3::new(0.0, 0.0, 3.0);
    let light = glam::DVec3::from(light);
    (0..FH)
        .flat_map(|py| (0..FW).map(move |px| (px, py)))
        .map(|(px, py)| {
            let p = hand_floor_point(px, py)?;
            let normal = glam::DVec3::Y;
            let l = (light - p).normalize();
            let v = (eye - p).normalize();
            let c = if blinn_phong {
                normal.dot((l + v).normalize())
            } else {
                v.dot(2.0 * normal.dot(l) * normal - l)
            };
            Some(0.3 * c.max(0.0).powf(n))
        })
        .collect()
}

/// The floor pixels whose red byte is within 1 of `expected` (a linear value, encoded first
/// when `srgb`), and the floor pixels.
fn matching(image: &image::RgbaImage, expected: &[Option<f64>], srgb: bool) -> (usize, usize) {
    let mut floor = 0usize;
    let mut within = 0usize;
    for (pixel, e) in image.pixels().zip(expected) {
        let Some(e) = e else { continue };
        let e = if srgb { common::encode_srgb(*e) } else { *e };
        floor += 1;
        within += usize::from((f64::from(pixel[0]) - 255.0 * e).abs() <= 1.5);
    }
    (within, floor)
}

/// The share of floor pixels [`matching`] `expected`.
fn share_matching(image: &image::RgbaImage, expected: &[Option<f64>], srgb: bool) -> f64 {
    let (within, floor) = matching(image, expected, srgb);
    within as f64 / floor as f64
}

// f32 shading and 8-bit rounding: as the GPU-against-reference tests, within 1 LSB of the
// rounded value (1.5 of the exact one) on at least 99.9 % of the floor.
const MATCHING: f64 = 0.999;

/// The mean position of the brightest pixels of the floor (the plateau of the highlight's
/// peak), in pixel coordinates of their centres.
fn highlight_peak(image: &image::RgbaImage) -> [f64; 2] {
    let max = image.pixels().map(|p| p[0]).max().expect("pixels");
    let peak: Vec<(u32, u32)> = image
        .enumerate_pixels()
        .filter(|(_, _, p)| p[0] == max)
        .map(|(x, y, _)| (x, y))
        .collect();
    let mean = |f: fn(&(u32, u32)) -> u32| {
        peak.iter().map(|q| f64::from(f(q)) + 0.5).sum::<f64>() / peak.len() as f64
    };
    [mean(|q| q.0), mean(|q| q.1)]
}

/// Where the light's mirror point on the floor appears, by hand: the point of y = −0.5 where
/// the line from the light to the eye's mirror image (0, −1, 3) crosses it, projected through
/// the chapter's camera.
fn hand_mirror_pixel(light: [f64; 3]) -> [f64; 2] {
    let light = glam::DVec3::from(light);
    let image_of_eye = glam::DVec3::new(0.0, -1.0, 3.0);
    let t = (light.y + 0.5) / (light.y - image_of_eye.y);
    let p = light + t * (image_of_eye - light);
    let d = p - glam::DVec3::new(0.0, 0.0, 3.0);
    let tan = 22.5f64.to_radians().tan();
    let ndc_x = d.x / -d.z / (tan * f64::from(FW) / f64::from(FH));
    let ndc_y = d.y / -d.z / tan;
    [
        0.5 * (ndc_x + 1.0) * f64::from(FW),
        0.5 * (1.0 - ndc_y) * f64::from(FH),
    ]
}

/// Pixels whose red byte is at least half the image's largest: the highlight's extent.
fn half_maximum_area(image: &image::RgbaImage) -> usize {
    let max = image.pixels().map(|p| p[0]).max().expect("pixels");
    image
        .pixels()
        .filter(|p| 2 * u32::from(p[0]) >= u32::from(max))
        .count()
}

#[test]
fn light_moves_the_highlight_to_the_new_mirror_point() {
    let dir = tempfile::tempdir().expect("tempdir");
    black_texture(dir.path());
    let default = render_flags(dir.path(), "a.png", &[]);
    let moved = render_flags(dir.path(), "b.png", &["--light", "1,0,0"]);
    for (image, light) in [(&default, [0.0, 0.0, 0.0]), (&moved, [1.0, 0.0, 0.0])] {
        let peak = highlight_peak(image);
        let expected = hand_mirror_pixel(light);
        eprintln!("light {light:?}: peak at {peak:?}, mirror point at {expected:?}");
        // The lobe peaks at the mirror point; the plateau of equal bytes around it is a few
        // pixels wide, so its centre lies within 2 pixels of the point.
        assert!(
            (peak[0] - expected[0]).abs() <= 2.0 && (peak[1] - expected[1]).abs() <= 2.0,
            "light {light:?}: peak {peak:?}, expected {expected:?}"
        );
        let share = share_matching(image, &hand_specular(light, false, 8.0), false);
        assert!(share >= MATCHING, "light {light:?}: {share}");
    }
    // Light at x = 1, eye at x = 0, both 0.5 above the floor: the mirror point is at x = 0.5,
    // well right of the centre column.
    assert!(hand_mirror_pixel([1.0, 0.0, 0.0])[0] > 0.7 * f64::from(FW));
}

#[test]
fn shininess_narrows_the_highlight() {
    let dir = tempfile::tempdir().expect("tempdir");
    black_texture(dir.path());
    let default = render_flags(dir.path(), "a.png", &[]);
    let sharp = render_flags(dir.path(), "b.png", &["--shininess", "32"]);
    let (wide, narrow) = (half_maximum_area(&default), half_maximum_area(&sharp));
    eprintln!("half-maximum area: n = 8 {wide} pixels, n = 32 {narrow} pixels");
    // A narrow lobe's half-width goes as 1/√n, its area as 1/n: a quarter at 4× the exponent;
    // the oblique view bends that a little, not up to a half.
    assert!(narrow * 2 < wide, "n = 32: {narrow}, n = 8: {wide}");
    let share = share_matching(&sharp, &hand_specular([0.0; 3], false, 32.0), false);
    assert!(share >= MATCHING, "{share}");
    // The peak itself stays 0.3 at the mirror point: 77 of 255.
    for image in [&default, &sharp] {
        let max = image.pixels().map(|p| p[0]).max().expect("pixels");
        assert!(max.abs_diff(77) <= 1, "{max}");
    }
}

#[test]
fn model_switches_to_blinn_phong_and_its_exponent() {
    let dir = tempfile::tempdir().expect("tempdir");
    black_texture(dir.path());
    let blinn = render_flags(dir.path(), "b.png", &["--model", "blinn-phong"]);
    // The chapter's Blinn-Phong exponent is 32.
    let as_blinn = share_matching(&blinn, &hand_specular([0.0; 3], true, 32.0), false);
    let (like_phong, floor) = matching(&blinn, &hand_specular([0.0; 3], false, 8.0), false);
    eprintln!(
        "--model blinn-phong: {as_blinn} like Blinn-Phong 32, {} of {floor} pixels unlike Phong 8",
        floor - like_phong
    );
    assert!(as_blinn >= MATCHING, "{as_blinn}");
    // The two lobes agree at the peak and far from it (both ≈ 0): they must still differ on
    // a visible part of the floor, or this test could not tell the models apart.
    assert!(floor - like_phong > 1000, "{like_phong} of {floor}");
}

#[test]
fn gamma_srgb_encodes_the_output() {
    let dir = tempfile::tempdir().expect("tempdir");
    black_texture(dir.path());
    let legacy = render_flags(dir.path(), "a.png", &[]);
    let srgb = render_flags(dir.path(), "b.png", &["--gamma", "srgb"]);
    let expected = hand_specular([0.0; 3], false, 8.0);
    let share = share_matching(&srgb, &expected, true);
    assert!(share >= MATCHING, "{share}");
    // The mean brightness rises as the encoding says: the mean of the encoded hand values
    // (the clear colour 0.1 off the floor), to half an LSB, as rounding averages out.
    let hand_mean = expected
        .iter()
        .map(|e| 255.0 * common::encode_srgb(e.unwrap_or(0.1)))
        .sum::<f64>()
        / expected.len() as f64;
    let mean = |image: &image::RgbaImage| {
        image.pixels().map(|p| f64::from(p[0])).sum::<f64>() / f64::from(FW * FH)
    };
    eprintln!(
        "mean red: legacy {:.2}, srgb {:.2}, by hand {hand_mean:.2}",
        mean(&legacy),
        mean(&srgb)
    );
    assert!((mean(&srgb) - hand_mean).abs() < 0.5, "{}", mean(&srgb));
    assert!(mean(&srgb) > 2.0 * mean(&legacy));
}

/// Each bad value: exit status 2, a one-line error naming the flag, and no file written.
#[test]
fn bad_values_exit_2_name_the_flag_and_write_nothing() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("existing.png"), b"keep me").expect("write");
    std::fs::write(dir.path().join("not-a-folder"), b"x").expect("write");
    let cases: &[(&[&str], &str)] = &[
        (&["--shininess", "nan"], "--shininess"),
        (&["--shininess", "-1"], "--shininess"),
        (&["--shininess", "inf"], "--shininess"),
        (&["--shininess", "2e7"], "--shininess"),
        (&["--width", "0"], "--width"),
        (&["--height", "0"], "--height"),
        (&["--width", "-5"], "--width"),
        (&["--light", "1,nan,2"], "--light"),
        (&["--light", "1,2"], "--light"),
        (&["--texture", "missing.png"], "--texture"),
        (&["--gamma", "linear"], "--gamma"),
        (&["--model", "cook-torrance"], "--model"),
    ];
    for (extra, flag) in cases {
        let mut args = vec!["render", "--out", "out.png"];
        args.extend_from_slice(extra);
        let out = specular_lab(&args, dir.path());
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {message}");
        assert_eq!(message.trim().lines().count(), 1, "{extra:?}: {message}");
        assert!(message.contains(flag), "{extra:?}: {message}");
        assert!(!message.contains("panicked"), "{message}");
    }
    // An existing output without --force, and unwritable destinations.
    for (out_path, expect) in [
        ("existing.png", "--out"),
        ("no-such-folder/out.png", "--out"),
        ("not-a-folder/out.png", "--out"),
    ] {
        let out = specular_lab(&["render", "--out", out_path], dir.path());
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{out_path}: {message}");
        assert!(message.contains(expect), "{message}");
        assert_eq!(message.trim().lines().count(), 1, "{message}");
    }
    assert_eq!(
        std::fs::read(dir.path().join("existing.png")).expect("read"),
        b"keep me"
    );
    assert_eq!(files_in(dir.path()), ["existing.png", "not-a-folder"]);
}

#[test]
fn force_overwrites_atomically() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("out.png"), b"old").expect("write");
    let out = specular_lab(
        &[
            "render", "--out", "out.png", "--force", "--width", "64", "--height", "48",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let image = image::open(dir.path().join("out.png"))
        .expect("png")
        .into_rgba8();
    assert_eq!((image.width(), image.height()), (64, 48));
    assert_eq!(files_in(dir.path()), ["out.png"]);
    // The old bytes are gone and the new file is the whole render: the same pixels as a fresh
    // render of the same size into a new file.
    let out = specular_lab(
        &[
            "render",
            "--out",
            "fresh.png",
            "--width",
            "64",
            "--height",
            "48",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let fresh = image::open(dir.path().join("fresh.png"))
        .expect("png")
        .into_rgba8();
    assert!(image == fresh, "the overwritten file is not the render");
}

#[test]
fn a_corrupt_texture_is_a_named_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("bad.png"), b"\x89PNG\r\n\x1a\nbroken").expect("write");
    let out = specular_lab(
        &["render", "--out", "o.png", "--texture", "bad.png"],
        dir.path(),
    );
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{message}");
    assert!(
        message.contains("--texture") && message.contains("bad.png"),
        "{message}"
    );
    assert_eq!(files_in(dir.path()), ["bad.png"]);
}

#[test]
fn the_chapter_texture_renders_through_texture() {
    // The chapter's own texture is not shipped (it is only for comparisons): `.ci/run` names it
    // in SPECULAR_LAB_CHAPTER_TEXTURE, so a lone clone runs without it and CI never does: under
    // CI=true (set by hosted CI services) its absence is a failure, not a skip.
    let Some(chapter) = std::env::var_os("SPECULAR_LAB_CHAPTER_TEXTURE") else {
        assert!(
            !std::env::var("CI").is_ok_and(|ci| ci.eq_ignore_ascii_case("true") || ci == "1"),
            "CI is set but SPECULAR_LAB_CHAPTER_TEXTURE is not: the chapter's texture must be tried"
        );
        eprintln!("SPECULAR_LAB_CHAPTER_TEXTURE is not set: the chapter's texture is not tried");
        return;
    };
    let chapter = std::path::PathBuf::from(chapter);
    assert!(chapter.is_file(), "{} is missing", chapter.display());
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "render",
            "--out",
            "c.png",
            "--texture",
            chapter.to_str().expect("utf-8"),
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let out = specular_lab(&["render", "--out", "wood.png"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    // The floor shows the chapter's texture, not the embedded wood.
    let chapter_render = image::open(dir.path().join("c.png"))
        .expect("PNG")
        .into_rgba8();
    let wood_render = image::open(dir.path().join("wood.png"))
        .expect("PNG")
        .into_rgba8();
    let differing = chapter_render
        .pixels()
        .zip(wood_render.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        differing > chapter_render.pixels().len() / 4,
        "only {differing} pixels differ from the embedded wood's render"
    );
}

#[test]
fn an_unknown_backend_is_a_usage_error_and_no_adapter_names_the_fix() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(["render", "--out", "x.png"])
        .current_dir(dir.path())
        .env("WGPU_BACKEND", "no-such-backend")
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("WGPU_BACKEND"));
    // Metal exists on no Linux machine: the search finds no adapter.
    let out = Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(["render", "--out", "x.png"])
        .current_dir(dir.path())
        .env("WGPU_BACKEND", "metal")
        .output()
        .expect("runs");
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{message}");
    assert!(
        message.contains("mesa-vulkan-drivers") && message.contains("WGPU_BACKEND=gl"),
        "{message}"
    );
    assert_eq!(message.trim().lines().count(), 1, "{message}");
    assert!(!message.contains("panicked"));
    assert!(files_in(dir.path()).is_empty());
}

/// The bad-input corpus through the CLI: every file gives its named error and exit 2, one line,
/// no panic, and no file written.
#[test]
fn the_bad_input_corpus_exits_2_with_named_errors() {
    let corpus = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad");
    let table = std::fs::read_to_string(corpus.join("README.md")).expect("corpus table");
    let mut checked = 0;
    for line in table.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let file = cells[1].trim_matches('`');
        let dir = tempfile::tempdir().expect("tempdir");
        let path = corpus.join(file);
        let out = specular_lab(
            &[
                "render",
                "--scene",
                path.to_str().expect("utf-8"),
                "--out",
                "out.png",
            ],
            dir.path(),
        );
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{file}: {message}");
        if cells[2] == "texture" {
            // The scene loads; its texture file is the one named.
            assert!(message.contains("--scene: texture '"), "{file}: {message}");
        } else {
            assert!(
                message.contains(file),
                "{file}: the error names the file: {message}"
            );
        }
        assert_eq!(message.trim().lines().count(), 1, "{file}: {message}");
        assert!(!message.contains("panicked"), "{file}: {message}");
        assert!(
            files_in(dir.path()).is_empty(),
            "{file}: wrote {:?}",
            files_in(dir.path())
        );
        checked += 1;
    }
    eprintln!("{checked} corpus files refused with exit 2");
    assert!(checked >= 30, "only {checked} corpus entries");
}

#[test]
fn exported_pngs_carry_their_scene_and_rerender_identically() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = specular_lab(
        &[
            "render",
            "--scene",
            "phong8-vs-blinn32",
            "--light",
            "0.5,0.3,-1",
            "--out",
            "a.png",
            "--width",
            "320",
            "--height",
            "200",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    // The PNG is a scene: render it again and get the same pixels.
    let out = specular_lab(
        &[
            "render", "--scene", "a.png", "--out", "b.png", "--width", "320", "--height", "200",
        ],
        dir.path(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let a = image::open(dir.path().join("a.png"))
        .expect("a")
        .into_rgba8();
    let b = image::open(dir.path().join("b.png"))
        .expect("b")
        .into_rgba8();
    assert_eq!(a, b);
    let scene = specular_lab::scene_io::png_scene::load_scene_from_png(&dir.path().join("b.png"))
        .expect("a scene chunk");
    assert_eq!(scene.light.position, glam::Vec3::new(0.5, 0.3, -1.0));
}

#[test]
fn a_batch_renders_each_scene_into_the_folder() {
    let dir = tempfile::tempdir().expect("tempdir");
    let batch = [
        "render",
        "--scene",
        "chapter-default",
        "--scene",
        "cutoff",
        "--scene",
        "shininess-0.5",
        "--out-dir",
        "shots",
        "--width",
        "160",
        "--height",
        "100",
    ];
    // The folder must exist first: a batch into a missing folder is refused, nothing written.
    let out = specular_lab(&batch, dir.path());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(files_in(dir.path()).is_empty());
    std::fs::create_dir(dir.path().join("shots")).expect("mkdir");
    let out = specular_lab(&batch, dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(
        files_in(&dir.path().join("shots")),
        ["chapter-default.png", "cutoff.png", "shininess-0.5.png"]
    );
    // Each file is its own scene's render at the batch's size: the same pixels as a single
    // render of that preset, and the scene it carries is the preset.
    for name in ["chapter-default", "cutoff", "shininess-0.5"] {
        let single = format!("{name}-single.png");
        let out = specular_lab(
            &[
                "render", "--scene", name, "--out", &single, "--width", "160", "--height", "100",
            ],
            dir.path(),
        );
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        let batch_path = dir.path().join("shots").join(format!("{name}.png"));
        let batch = image::open(&batch_path).expect("png").into_rgba8();
        let alone = image::open(dir.path().join(&single))
            .expect("png")
            .into_rgba8();
        assert_eq!(batch.dimensions(), (160, 100), "{name}");
        assert!(batch == alone, "{name}: the batch render differs");
        let carried = specular_lab::scene_io::png_scene::load_scene_from_png(&batch_path)
            .expect("a scene chunk");
        let preset = specular_lab::scene::presets::preset_scene(name).expect("a preset");
        assert_eq!(carried, preset, "{name}");
    }
}

#[test]
fn scene_check_prints_the_resolved_scene_and_names_errors() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(
        dir.path().join("s.toml"),
        "[light]\nposition = [1.0, 2.0, 3.0]\n",
    )
    .expect("w");
    let out = specular_lab(&["scene", "check", "s.toml"], dir.path());
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.starts_with("# s.toml: valid\n"), "{text}");
    // The printed scene is the resolved one, every default filled in: it parses back to the
    // chapter's scene with the file's one change.
    let printed =
        specular_lab::scene_io::scene_file::parse_scene(&text, "stdout").expect("parses back");
    let mut expected = specular_lab::scene::Scene::default();
    expected.light.position = glam::Vec3::new(1.0, 2.0, 3.0);
    assert_eq!(printed, expected, "{text}");
    for section in ["[camera]", "[light]", "[floor]", "[material]", "[view]"] {
        assert!(text.contains(section), "{section}: {text}");
    }
    std::fs::write(
        dir.path().join("bad.toml"),
        "[light]\nposition = [1.0, nan, 3.0]\n",
    )
    .expect("w");
    let out = specular_lab(&["scene", "check", "bad.toml"], dir.path());
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{message}");
    assert!(
        message.contains("bad.toml:2:") && message.contains("light.position.y"),
        "{message}"
    );
}

/// A write that fails after the data is written (here the rename onto a folder) leaves no
/// partial file and no temporary file behind.
#[test]
fn a_failed_export_leaves_nothing_behind() {
    let dir = tempfile::tempdir().expect("tempdir");
    let target = dir.path().join("taken.png");
    std::fs::create_dir(&target).expect("a folder where the file should go");
    let result = specular_lab::export::write_atomic(&target, b"bytes", true);
    assert!(result.is_err(), "renaming onto a folder fails");
    assert_eq!(files_in(dir.path()), ["taken.png"]);
    assert!(target.is_dir(), "the folder is untouched");
    // Through the CLI: the same failure is reported and nothing is left.
    let out = specular_lab(
        &[
            "render",
            "--out",
            "taken.png",
            "--force",
            "--width",
            "32",
            "--height",
            "24",
        ],
        dir.path(),
    );
    // The README: "a directory ... at the target is refused by name with or without it
    // [--force]", and a refusal exits with status 2 in one line. A panic (101) is not that.
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{message}");
    assert!(message.contains("taken.png"), "{message}");
    assert_eq!(message.trim().lines().count(), 1, "{message}");
    assert_eq!(files_in(dir.path()), ["taken.png"]);
}

#[test]
fn the_readme_preset_renders_come_out_byte_identical() {
    // docs/presets/ holds the README's renders, each made by this very command. A refactor that
    // changes a pixel, the embedded scene or the PNG encoding shows here. The renders are
    // exact on the software rasterizers this suite runs on (lavapipe, llvmpipe): no tolerance.
    let dir = tempfile::tempdir().expect("tempdir");
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/presets");
    for name in [
        "chapter-default",
        "cutoff",
        "shininess-0.5",
        "phong8-vs-blinn32",
    ] {
        let out_name = format!("{name}.png");
        let out = specular_lab(
            &[
                "render", "--scene", name, "--out", &out_name, "--width", "800", "--height", "500",
            ],
            dir.path(),
        );
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        let ours = std::fs::read(dir.path().join(&out_name)).expect("the render");
        let shipped = std::fs::read(docs.join(&out_name)).expect("the shipped render");
        if ours != shipped {
            let a = image::load_from_memory(&ours).expect("PNG").into_rgba8();
            let b = image::load_from_memory(&shipped).expect("PNG").into_rgba8();
            let differing = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
            panic!("{name}: differs from docs/presets ({differing} pixels differ)");
        }
    }
}

/// `specular-lab ARGS` in `dir` with the CLI's GPU fault hook set to `fault`.
fn specular_lab_with_fault(args: &[&str], dir: &Path, fault: &str) -> Output {
    Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(args)
        .current_dir(dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env("SPECULAR_LAB_TEST_GPU_FAULT", fault)
        .output()
        .expect("the binary runs")
}

#[test]
fn a_lost_device_or_a_validation_error_is_one_line_and_exit_1() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (fault, expected) in [
        ("lose-device", "error: the GPU device was lost (destroyed)"),
        ("validation-error", "error: GPU validation error: "),
    ] {
        let out = specular_lab_with_fault(
            &[
                "render", "--out", "x.png", "--width", "64", "--height", "64",
            ],
            dir.path(),
            fault,
        );
        let message = stderr(&out);
        assert_eq!(out.status.code(), Some(1), "{fault}: {message}");
        assert_eq!(message.lines().count(), 1, "{fault}: {message}");
        assert!(message.starts_with(expected), "{fault}: {message}");
        assert!(!message.contains("panicked"), "{fault}: {message}");
        // Nothing is written from a device that failed.
        assert!(
            files_in(dir.path()).is_empty(),
            "{fault}: {:?}",
            files_in(dir.path())
        );
    }
}

/// The permission bits of the file a render writes when run under `umask`.
#[cfg(unix)]
fn written_mode(umask: u32, dir: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt as _;
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!("umask {umask:03o} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_specular-lab"))
        .args(["render", "--out", "m.png", "--width", "8", "--height", "8"])
        .args(["--force"])
        .current_dir(dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("sh runs");
    assert!(out.status.success(), "{}", stderr(&out));
    let mode = std::fs::metadata(dir.join("m.png"))
        .expect("written")
        .permissions()
        .mode();
    mode & 0o777
}

#[cfg(unix)]
#[test]
fn written_files_follow_the_users_umask() {
    let dir = tempfile::tempdir().expect("tempdir");
    // As any file the user creates: 0o666 less the umask, not the temporary file's 0o600.
    assert_eq!(written_mode(0o022, dir.path()), 0o644);
    assert_eq!(written_mode(0o027, dir.path()), 0o640);
    assert_eq!(written_mode(0o077, dir.path()), 0o600);
}

#[cfg(unix)]
#[test]
fn an_export_killed_mid_write_leaves_the_previous_file_untouched() {
    use std::time::{Duration, Instant};
    let dir = tempfile::tempdir().expect("tempdir");
    let target = dir.path().join("big.png");
    let previous = b"the previous export, which must survive".to_vec();
    std::fs::write(&target, &previous).expect("write");
    let mut child = Command::new(env!("CARGO_BIN_EXE_specular-lab"))
        .args(["render", "--out", "big.png", "--force"])
        .args(["--width", "8192", "--height", "8192"])
        .current_dir(dir.path())
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("the binary runs");
    // Kill it the moment its temporary file appears: the write is under way, the rename not.
    let is_temporary = |name: &str| {
        name.starts_with(".specular-lab-")
            && Path::new(name).extension().is_some_and(|e| e == "tmp")
    };
    let start = Instant::now();
    let temporary = loop {
        if let Some(name) = files_in(dir.path()).into_iter().find(|n| is_temporary(n)) {
            break name;
        }
        let exited = child.try_wait().expect("try_wait");
        assert!(
            exited.is_none(),
            "the export ended before it was killed: {exited:?}"
        );
        assert!(
            start.elapsed() < Duration::from_mins(2),
            "no temporary file appeared"
        );
        std::thread::sleep(Duration::from_millis(1));
    };
    child.kill().expect("SIGKILL");
    let status = child.wait().expect("wait");
    assert_eq!(
        std::os::unix::process::ExitStatusExt::signal(&status),
        Some(9),
        "killed by SIGKILL"
    );
    assert_eq!(std::fs::read(&target).expect("target"), previous);
    // Whatever is left besides the target is the clearly named temporary file.
    let left: Vec<String> = files_in(dir.path())
        .into_iter()
        .filter(|n| n != "big.png")
        .collect();
    assert!(left.iter().all(|n| is_temporary(n)), "{left:?}");
    eprintln!(
        "killed after {:.2} s while writing {temporary}; left {left:?}",
        start.elapsed().as_secs_f64()
    );
}

/// `stability` through the CLI: exit 0 with PASS, and its CSV read back holds every stable row
/// within the contract's 1/1024 and free of NaN/Inf.
#[test]
fn stability_passes_through_the_cli_and_its_csv_reads_back() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = crate::common::cli_command(&["stability", "--csv", "stability.csv"], dir.path())
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("PASS"), "{stdout}");
    let mut reader = csv::Reader::from_path(dir.path().join("stability.csv")).expect("csv");
    let header = reader.headers().expect("header").clone();
    let column = |name: &str| header.iter().position(|h| h == name).expect(name);
    let (form, well, err, nan) = (
        column("form"),
        column("well_conditioned"),
        column("max_abs_err"),
        column("nan_inf"),
    );
    let mut stable_rows = 0;
    for record in reader.records() {
        let record = record.expect("row");
        if &record[form] != "stable" {
            continue;
        }
        stable_rows += 1;
        assert_eq!(&record[nan], "0", "{record:?}");
        if record[well].parse::<u64>().expect("count") > 0 {
            let e: f64 = record[err].parse().expect("error");
            assert!(e <= 1.0 / 1024.0, "{record:?}");
        }
    }
    assert!(stable_rows >= 20, "{stable_rows} stable rows");
}
