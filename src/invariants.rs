//! The properties every input must keep, whatever its bytes: what the fuzz targets (`fuzz/`)
//! assert on each input they make, and what `cargo test` asserts on each input of the committed
//! corpus (`fuzz/corpus/`), so that every input fuzzing ever found stays checked on stable Rust.
//!
//! Each check takes raw bytes, runs them through the very function the tool uses, and returns
//! `Err` with the broken property in words. "Does not panic" is only the floor: an accepted
//! scene must survive a round trip unchanged, a refusal must point inside the input. And what the
//! tool ships or writes ([`must_accept`]) must be accepted: a parser that refused everything
//! with a good place would keep every other property.

use std::path::Path;

use clap::Parser as _;

use crate::cli::{Cli, Command, Failure};
use crate::gpu::shader_source;
use crate::model_file;
use crate::scene::Scene;
use crate::scene_io::png_scene::{self, PngSceneError};
use crate::scene_io::scene_file::{self, Location, SceneFileError};
use crate::texture::{self, ColorSpace, MipChain};
use wgpu::naga;

/// The name the checks give their input in errors.
pub const ORIGIN: &str = "fuzz-input";

/// A property check: `Err` says which property the input broke.
pub type Check = fn(&[u8]) -> Result<(), String>;

/// The fuzz targets, by the name of their folder in `fuzz/corpus/` and `fuzz/fuzz_targets/`.
pub const TARGETS: [(&str, Check); 7] = [
    ("scene_toml", scene_toml),
    ("png_scene", png_scene),
    ("texture", texture),
    ("cli_args", cli_args),
    ("model_file", model_file),
    ("glsl_model_file", glsl_model_file),
    ("brdf_model_file", brdf_model_file),
];

/// The name the .brdf model-file check gives its input: a `.brdf` name, which is what reads a
/// model file as a BRDF Explorer file.
pub const BRDF_ORIGIN: &str = "fuzz-input.brdf";

/// The name the GLSL model-file check gives its input: a `.glsl` name, which is what sends a
/// model file through the GLSL path.
pub const GLSL_ORIGIN: &str = "fuzz-input.glsl";

/// A scene file's bytes: an accepted scene writes back to TOML that reads as the same scene
/// (and writes the same text again); a refused one is named at a line and column inside the
/// input.
///
/// # Errors
/// The broken property.
pub fn scene_toml(bytes: &[u8]) -> Result<(), String> {
    match scene_file::parse_scene_bytes(bytes, ORIGIN) {
        Ok(scene) => round_trips_through_toml(&scene),
        Err(e) => {
            let at = e
                .location()
                .ok_or_else(|| format!("a refusal without a location: {e}"))?;
            location_inside(at, ORIGIN, &String::from_utf8_lossy(bytes))?;
            let shown = e.to_string();
            let prefix = format!("{ORIGIN}:{}:{}", at.line, at.column);
            if shown.starts_with(&prefix) {
                Ok(())
            } else {
                Err(format!(
                    "the message does not start with '{prefix}': {shown}"
                ))
            }
        }
    }
}

/// A PNG's bytes, read for the scene it carries: an accepted scene, exported again, carries
/// the same scene in the same chunk text; a refusal names the file, and a scene chunk that does
/// not parse is named at a line and column of the chunk.
///
/// # Errors
/// The broken property.
pub fn png_scene(bytes: &[u8]) -> Result<(), String> {
    match png_scene::read_scene_from_png(bytes, ORIGIN) {
        Ok(scene) => {
            round_trips_through_toml(&scene)?;
            let image = image::RgbaImage::new(1, 1);
            let encoded = png_scene::encode_png_with_scene(&image, &scene)
                .map_err(|e| format!("an accepted scene does not export: {e}"))?;
            let again = png_scene::read_scene_from_png(&encoded, ORIGIN)
                .map_err(|e| format!("an exported scene does not read back: {e}"))?;
            if again != scene {
                return Err(format!(
                    "the scene changed through a PNG: {scene:?} became {again:?}"
                ));
            }
            let re_encoded = png_scene::encode_png_with_scene(&image, &again)
                .map_err(|e| format!("a read-back scene does not export: {e}"))?;
            if re_encoded == encoded {
                Ok(())
            } else {
                Err("exporting the read-back scene wrote a different PNG chunk".to_owned())
            }
        }
        Err(PngSceneError::Scene(e)) => {
            let at = e
                .location()
                .ok_or_else(|| format!("a scene-chunk refusal without a location: {e}"))?;
            let origin = format!("{ORIGIN}[{}]", png_scene::SCENE_KEYWORD);
            if at.origin != origin || at.line == 0 || at.column == 0 {
                return Err(format!(
                    "a scene-chunk refusal placed outside the chunk: {e}"
                ));
            }
            Ok(())
        }
        Err(e) => {
            let shown = e.to_string();
            if shown.starts_with(ORIGIN) {
                Ok(())
            } else {
                Err(format!("a refusal that does not name the file: {shown}"))
            }
        }
    }
}

/// A texture file's bytes, decoded as the app and the CLI decode them: an accepted image has a
/// size within the stated bounds, RGBA8 pixels for every texel, and fits any adapter and a mip
/// chain down to 1×1; a refusal names the file and says why.
///
/// # Errors
/// The broken property.
pub fn texture(bytes: &[u8]) -> Result<(), String> {
    match texture::decode_texture(bytes, ORIGIN) {
        Ok(image) => {
            let (w, h) = image.dimensions();
            let side = 1..=texture::load::MAX_TEXTURE_SIDE;
            if !side.contains(&w) || !side.contains(&h) {
                return Err(format!("a decoded size of {w}×{h} outside the bounds"));
            }
            if image.as_raw().len() != (w as usize) * (h as usize) * 4 {
                return Err(format!("{} bytes for {w}×{h} RGBA8", image.as_raw().len()));
            }
            // As on an adapter whose largest texture is 64 px: downscaled, never empty.
            let (fitted, _) = texture::fit_to_limit(image, 64);
            let (fw, fh) = fitted.dimensions();
            if fw == 0 || fh == 0 || fw > 64 || fh > 64 {
                return Err(format!("{w}×{h} fitted to 64 px became {fw}×{fh}"));
            }
            let chain = MipChain::new(&fitted, ColorSpace::Srgb);
            let last = chain.levels.last().map(image::RgbaImage::dimensions);
            if last == Some((1, 1)) {
                Ok(())
            } else {
                Err(format!(
                    "the mip chain of {fw}×{fh} ends at {last:?}, not 1×1"
                ))
            }
        }
        Err(e) => {
            if e.path == ORIGIN && !e.reason.is_empty() {
                Ok(())
            } else {
                Err(format!("a refusal that does not name the file or why: {e}"))
            }
        }
    }
}

/// Arguments of `specular-lab render` (the bytes split at NUL into arguments), through the
/// same parsing and planning the command runs before any GPU work: what is accepted makes only
/// scenes the contract accepts; what is refused is refused by the flag's name.
///
/// # Errors
/// The broken property.
pub fn cli_args(bytes: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(bytes);
    let argv = ["specular-lab", "render"]
        .into_iter()
        .chain(text.split('\0'))
        .filter(|arg| !arg.is_empty());
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        Err(e) => {
            let shown = e.render().to_string();
            return if !e.use_stderr() || shown.starts_with("error:") {
                Ok(())
            } else {
                Err(format!(
                    "clap's refusal does not start with 'error:': {shown}"
                ))
            };
        }
    };
    let Some(Command::Render(args)) = cli.command else {
        return Err("`render ...` parsed as another command".to_owned());
    };
    match crate::cli::render::plan(&args) {
        Ok(jobs) => {
            for job in &jobs {
                job.scene
                    .validate()
                    .map_err(|e| format!("an accepted command makes an invalid scene: {e}"))?;
                round_trips_through_toml(&job.scene)?;
            }
            Ok(())
        }
        Err(Failure::Usage(message)) => {
            if message.starts_with("--") && message.contains(": ") {
                Ok(())
            } else {
                Err(format!(
                    "a refusal that does not start with its flag: {message}"
                ))
            }
        }
        Err(Failure::Runtime(e)) => Err(format!("planning failed at run time: {e:#}")),
    }
}

/// A model file's bytes: an accepted model, placed into the floor shader and the evaluator as
/// the tool places it, makes shaders that naga parses and validates (acceptance promises a
/// pipeline that builds); a refusal points at a line and column inside the input.
///
/// # Errors
/// The broken property.
pub fn model_file(bytes: &[u8]) -> Result<(), String> {
    model_file_named(bytes, ORIGIN)
}

/// A GLSL model file's bytes ([`GLSL_ORIGIN`]): the properties of [`model_file`], through naga's
/// GLSL front end and the tool's wrapper: an accepted model builds into the tool's shaders, and
/// a refusal points at a line and column inside the user's file (never the wrapper's).
///
/// # Errors
/// The broken property.
pub fn glsl_model_file(bytes: &[u8]) -> Result<(), String> {
    model_file_named(bytes, GLSL_ORIGIN)
}

/// A BRDF Explorer `.brdf` file's bytes ([`BRDF_ORIGIN`]): the properties of [`model_file`],
/// through the container's reader (its parameter block, its shader block) and the GLSL path: an
/// accepted file builds into the tool's shaders, and a refusal points inside the file.
///
/// # Errors
/// The broken property.
pub fn brdf_model_file(bytes: &[u8]) -> Result<(), String> {
    model_file_named(bytes, BRDF_ORIGIN)
}

/// The model-file properties for `bytes` read as a file named `origin`.
fn model_file_named(bytes: &[u8], origin: &str) -> Result<(), String> {
    match model_file::parse_model_bytes(bytes, origin) {
        Ok(model) => builds_into_the_tools_shaders(&model),
        Err(e) => {
            let place = e
                .place()
                .ok_or_else(|| format!("a refusal without a place: {e}"))?;
            let at = Location {
                origin: place.origin.clone(),
                line: place.line,
                column: place.column,
                field: String::new(),
            };
            location_inside(&at, origin, &String::from_utf8_lossy(bytes))?;
            let shown = e.to_string();
            if shown.starts_with(&format!("{origin}:{}:{}: ", place.line, place.column)) {
                Ok(())
            } else {
                Err(format!(
                    "the message does not start with its place: {shown}"
                ))
            }
        }
    }
}

/// `model`'s floor shader and evaluator ([`shader_source`]) parse and validate with naga.
fn builds_into_the_tools_shaders(model: &model_file::ModelFile) -> Result<(), String> {
    for (shader, source) in [
        ("floor", shader_source::floor_model(model)),
        ("evaluator", shader_source::lobe_eval(model)),
    ] {
        let module = naga::front::wgsl::parse_str(&source).map_err(|e| {
            format!(
                "an accepted model does not parse in the {shader} shader: {}",
                e.message()
            )
        })?;
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::default(),
        )
        .validate(&module)
        .map_err(|e| format!("an accepted model's {shader} shader does not validate: {e}"))?;
    }
    Ok(())
}

/// `scene` as TOML reads back as the same scene, and writes the same text again.
fn round_trips_through_toml(scene: &Scene) -> Result<(), String> {
    let text = scene_file::to_toml(scene).map_err(|e| refused_own(&e))?;
    let again = scene_file::parse_scene(&text, "round trip")
        .map_err(|e| format!("the tool's own TOML does not read back: {e}\n{text}"))?;
    if &again != scene {
        return Err(format!(
            "the scene changed through TOML: {scene:?} became {again:?}"
        ));
    }
    let text_again = scene_file::to_toml(&again).map_err(|e| refused_own(&e))?;
    if text_again == text {
        Ok(())
    } else {
        Err(format!(
            "TOML written twice differs:\n{text}\n---\n{text_again}"
        ))
    }
}

fn refused_own(e: &SceneFileError) -> String {
    format!("an accepted scene cannot be written as TOML: {e}")
}

/// `at` names `origin` and a line and column that exist in `text` (columns count characters,
/// one past the end of a line included: where a missing value would go).
fn location_inside(at: &Location, origin: &str, text: &str) -> Result<(), String> {
    if at.origin != origin {
        return Err(format!("the error names '{}', not '{origin}'", at.origin));
    }
    let line = at
        .line
        .checked_sub(1)
        .and_then(|i| text.split('\n').nth(i))
        .ok_or_else(|| format!("line {} is not in the input", at.line))?;
    let columns = line.trim_end_matches('\r').chars().count() + 1;
    // A line's own '\r' counts too: the locator may point at it.
    let columns = columns.max(line.chars().count() + 1);
    if at.column == 0 || at.column > columns {
        return Err(format!(
            "column {} is not on line {} ({} columns)",
            at.column,
            at.line,
            columns - 1
        ));
    }
    Ok(())
}

/// Replays every input kept under `corpus` (one folder per target, as in [`TARGETS`]) through
/// its check. Returns the number of inputs replayed per target, or every broken property with
/// the file that broke it.
///
/// # Errors
/// A list of `file: property` lines, or why the folder could not be read.
pub fn replay_corpus(corpus: &Path) -> Result<Vec<(&'static str, usize)>, String> {
    let mut counts = Vec::new();
    let mut broken = Vec::new();
    for (name, check) in TARGETS {
        let folder = corpus.join(name);
        let entries = std::fs::read_dir(&folder)
            .map_err(|e| format!("{}: cannot list the corpus: {e}", folder.display()))?;
        let mut files: Vec<_> = entries
            .filter_map(Result::ok)
            .map(|entry| entry.path())
            .filter(|path| path.is_file())
            .collect();
        files.sort();
        for file in &files {
            let bytes = std::fs::read(file).map_err(|e| format!("{}: {e}", file.display()))?;
            if let Err(property) = check(&bytes) {
                broken.push(format!("{}: {property}", file.display()));
            }
        }
        counts.push((name, files.len()));
    }
    if broken.is_empty() {
        Ok(counts)
    } else {
        Err(broken.join("\n"))
    }
}

/// An input that its target must accept: something the tool ships or writes itself.
#[derive(Clone, Debug)]
pub struct Seed {
    /// The target, by its name in [`TARGETS`].
    pub target: &'static str,
    /// Where the input comes from, for messages.
    pub name: String,
    /// The input.
    pub bytes: Vec<u8>,
}

/// Every input that must be accepted, from the checkout at `root`: each shipped scene
/// (`assets/scenes/`) and each preset's file text for `scene_toml`; each exported PNG in
/// `docs/presets/` and each preset exported here for `png_scene`; the embedded wood and those
/// PNGs for `texture`; `--scene` with each preset's name and each shipped scene's path for
/// `cli_args`; each shipped WGSL model (`assets/models/`) for `model_file`, each GLSL one for
/// `glsl_model_file` and each .brdf one for `brdf_model_file`. A property that holds
/// because everything is refused fails on these.
///
/// # Errors
/// Why a folder or a file could not be read, or a preset not written.
pub fn must_accept(root: &Path) -> Result<Vec<Seed>, String> {
    let files = |folder: &str, extension: &str| -> Result<Vec<std::path::PathBuf>, String> {
        let folder = root.join(folder);
        let mut paths: Vec<_> = std::fs::read_dir(&folder)
            .map_err(|e| format!("{}: {e}", folder.display()))?
            .filter_map(Result::ok)
            .map(|entry| entry.path())
            .filter(|path| path.extension().is_some_and(|e| e == extension))
            .collect();
        paths.sort();
        Ok(paths)
    };
    let read = |path: &Path| std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()));
    let seed = |target: &'static str, name: String, bytes: Vec<u8>| Seed {
        target,
        name,
        bytes,
    };
    let mut seeds = Vec::new();
    for path in files("assets/scenes", "toml")? {
        seeds.push(seed("scene_toml", path.display().to_string(), read(&path)?));
        let args = format!(
            "--scene\0{}\0--out\0must-accept.png\0--force",
            path.display()
        );
        seeds.push(seed(
            "cli_args",
            path.display().to_string(),
            args.into_bytes(),
        ));
    }
    for preset in crate::scene::presets::PRESETS {
        let name = format!("preset {}", preset.name);
        let text = crate::scene_io::scene_source::preset_file_text(preset)
            .map_err(|e| format!("{name}: {e}"))?;
        seeds.push(seed("scene_toml", name.clone(), text.into_bytes()));
        let scene = crate::scene::presets::preset_scene(preset.name)
            .ok_or_else(|| format!("{name}: no scene"))?;
        let png = png_scene::encode_png_with_scene(&image::RgbaImage::new(2, 2), &scene)
            .map_err(|e| format!("{name}: {e}"))?;
        seeds.push(seed("png_scene", format!("{name}, exported"), png));
        let args = format!("--scene\0{}\0--out\0must-accept.png\0--force", preset.name);
        seeds.push(seed("cli_args", name, args.into_bytes()));
    }
    for path in files("docs/presets", "png")? {
        let bytes = read(&path)?;
        seeds.push(seed("png_scene", path.display().to_string(), bytes.clone()));
        seeds.push(seed("texture", path.display().to_string(), bytes));
    }
    seeds.push(seed(
        "texture",
        "the embedded wood".to_owned(),
        texture::load::WOOD_PNG.to_vec(),
    ));
    for path in files("assets/models", "wgsl")? {
        seeds.push(seed("model_file", path.display().to_string(), read(&path)?));
    }
    for path in files("assets/models", "glsl")? {
        seeds.push(seed(
            "glsl_model_file",
            path.display().to_string(),
            read(&path)?,
        ));
    }
    for path in files("assets/models", "brdf")? {
        seeds.push(seed(
            "brdf_model_file",
            path.display().to_string(),
            read(&path)?,
        ));
    }
    Ok(seeds)
}

/// Whether `target`'s parser (the function its check runs first) accepts `bytes`; false for a
/// target not in [`TARGETS`].
#[must_use]
pub fn accepts(target: &str, bytes: &[u8]) -> bool {
    match target {
        "scene_toml" => scene_file::parse_scene_bytes(bytes, ORIGIN).is_ok(),
        "png_scene" => png_scene::read_scene_from_png(bytes, ORIGIN).is_ok(),
        "texture" => texture::decode_texture(bytes, ORIGIN).is_ok(),
        "cli_args" => {
            let text = String::from_utf8_lossy(bytes);
            let argv = ["specular-lab", "render"]
                .into_iter()
                .chain(text.split('\0'))
                .filter(|arg| !arg.is_empty());
            match Cli::try_parse_from(argv).map(|cli| cli.command) {
                Ok(Some(Command::Render(args))) => crate::cli::render::plan(&args).is_ok(),
                _ => false,
            }
        }
        "model_file" => model_file::parse_model_bytes(bytes, ORIGIN).is_ok(),
        "glsl_model_file" => model_file::parse_model_bytes(bytes, GLSL_ORIGIN).is_ok(),
        "brdf_model_file" => model_file::parse_model_bytes(bytes, BRDF_ORIGIN).is_ok(),
        _ => false,
    }
}

/// Replays the seeds of [`must_accept`]: each must be accepted by its target and keep the
/// target's properties. Returns the number of seeds per target.
///
/// # Errors
/// A list of `seed: what went wrong` lines, or why the seeds could not be read.
pub fn replay_must_accept(root: &Path) -> Result<Vec<(&'static str, usize)>, String> {
    let seeds = must_accept(root)?;
    let mut broken = Vec::new();
    let mut counts = Vec::new();
    for (target, check) in TARGETS {
        let mine: Vec<&Seed> = seeds.iter().filter(|s| s.target == target).collect();
        for seed in &mine {
            if !accepts(target, &seed.bytes) {
                broken.push(format!("{} ({target}): refused", seed.name));
            } else if let Err(property) = check(&seed.bytes) {
                broken.push(format!("{} ({target}): {property}", seed.name));
            }
        }
        counts.push((target, mine.len()));
    }
    if broken.is_empty() {
        Ok(counts)
    } else {
        Err(broken.join("\n"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_valid_scene_and_a_refused_one_keep_their_properties() {
        assert_eq!(scene_toml(b"model = \"phong\"\n"), Ok(()));
        assert_eq!(scene_toml(b"[light]\nposition = [0, 1, 'x']\n"), Ok(()));
        assert_eq!(scene_toml(b"\xff"), Ok(()));
    }

    #[test]
    fn a_location_outside_the_input_is_caught() {
        let at = |line, column| Location {
            origin: ORIGIN.to_owned(),
            line,
            column,
            field: String::new(),
        };
        let text = "ab\ncd";
        assert!(location_inside(&at(1, 3), ORIGIN, text).is_ok());
        assert!(location_inside(&at(2, 4), ORIGIN, text).is_err());
        assert!(location_inside(&at(3, 1), ORIGIN, text).is_err());
        assert!(location_inside(&at(0, 1), ORIGIN, text).is_err());
    }

    #[test]
    fn render_arguments_are_refused_by_their_flag() {
        assert_eq!(cli_args(b"--shininess\0-1\0--out\0x.png"), Ok(()));
        assert_eq!(cli_args(b"--light\x001,2\0--out\0x.png"), Ok(()));
        assert_eq!(cli_args(b"--out\0/nonexistent-folder/x.png"), Ok(()));
    }
}
