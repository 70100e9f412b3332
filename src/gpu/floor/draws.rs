//! What a frame draws: the pipeline each draw needs ([`PipelineKey`]) and where it goes, by the
//! scene's view mode and what shades each side ([`plan_draws`]). Pure data, no GPU calls: the
//! tests read it directly.

use super::sides::{SideModel, builtin_pair};
use crate::scene::{ColorMode, Scene, ViewMode, wipe_divider};
use crate::shading::{Model, SpecForm};

/// What a floor draw computes; the specialization constant `SHADE` of `floor.wgsl`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shade {
    /// Phong only.
    Phong,
    /// Blinn-Phong only.
    BlinnPhong,
    /// The signed heat map of Phong − Blinn-Phong (specular part).
    Difference,
    /// Every choice made at run time from uniforms: the unspecialized, all-features pipeline.
    Runtime,
}

impl Shade {
    /// The value of the `SHADE` constant.
    pub(super) fn constant(self) -> f64 {
        match self {
            Self::Phong => 0.0,
            Self::BlinnPhong => 1.0,
            Self::Difference => 2.0,
            Self::Runtime => 3.0,
        }
    }

    /// The shade of a single-model draw.
    #[must_use]
    pub fn of_model(model: Model) -> Self {
        match model {
            Model::Phong => Self::Phong,
            Model::BlinnPhong => Self::BlinnPhong,
        }
    }
}

/// A way of rendering the same scene, for the error-against-run-time report. The default is
/// what the app and the CLI render.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RenderVariant {
    /// How c^n is evaluated.
    pub form: SpecForm,
    /// Per-vertex (Gouraud) shading on a floor of this many quads per side; None: per pixel.
    pub gouraud_quads: Option<u32>,
    /// MSAA samples per pixel (the target must have as many).
    pub msaa: u32,
    /// Write the specular contribution only.
    pub specular_only: bool,
    /// Test and write depth (the target must have a depth buffer). One plane needs none; only
    /// `bench` draws with one, to measure what leaving it out saves.
    pub depth_buffer: bool,
}

impl Default for RenderVariant {
    fn default() -> Self {
        Self {
            form: SpecForm::Stable,
            gouraud_quads: None,
            msaa: 1,
            specular_only: false,
            depth_buffer: false,
        }
    }
}

/// Everything a floor pipeline is specialized on; pipelines are cached by it and built once.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PipelineKey {
    /// What the fragment shader computes.
    pub shade: Shade,
    /// Whether the pipeline samples the albedo texture (else it binds none).
    pub textured: bool,
    /// Whether the output is sRGB-encoded.
    pub srgb: bool,
    /// Whether the lobes are energy-normalized.
    pub normalized: bool,
    /// The report's variant (the default for everything the app shows).
    pub variant: RenderVariant,
    /// The content hash of the model file that shades this draw in place of the built-in
    /// model (`shaders/floor_model.wgsl`), None for the built-in shader.
    pub model: Option<u64>,
}

/// Where a draw's output goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawKind {
    /// The lit floor (or floor.wgsl's own heat map) into the target.
    Floor,
    /// One side's specular factor into a float image of its own, the two composed into the
    /// difference heat map after (`shaders/difference_compose.wgsl`): the difference of any
    /// pair but the built-in Phong | Blinn-Phong.
    DifferenceSide,
}

/// One draw of a frame: which uniforms slot, what it shades, and where (x, y, w, h in pixels).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Draw {
    /// Index of the uniforms slot: the side (0 left, 1 right) it shows.
    pub slot: usize,
    /// Where its output goes.
    pub kind: DrawKind,
    /// The pipeline key.
    pub key: PipelineKey,
    /// The built-in model its uniform block names (what the run-time pipeline shades).
    pub model: Model,
    /// Viewport rectangle: the camera's aspect is this rectangle's.
    pub viewport: [u32; 4],
    /// Scissor rectangle within the viewport.
    pub scissor: [u32; 4],
}

/// How the draws of a frame are specialized: the renderer's settings, beside the scene's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PlanOptions {
    /// Every draw on the unspecialized all-features pipeline (for benchmarks).
    pub all_features: bool,
    /// The difference of the built-in pair, too, through the two side images and the compose
    /// pass (tests hold the two ways of drawing it together).
    pub compose_every_difference: bool,
    /// The report's variant, with the target's samples and depth buffer.
    pub variant: RenderVariant,
}

/// The draws that show `scene` in a `width` × `height` target with each side shaded by `sides`
/// (left, right; the single view draws `sides[0]`): one for single and for the difference of
/// the built-in pair, two otherwise (left and right halves, the two sides of the wipe divider,
/// or the two side images of any other difference).
///
/// A model file's draw is specialized on its content hash alone (the built-in forms of c^n and
/// normalization are not its business); the report's per-vertex variants shade the sides of
/// side by side and wipe with the built-in model of their place.
#[must_use]
pub fn plan_draws(
    scene: &Scene,
    sides: [SideModel<'_>; 2],
    width: u32,
    height: u32,
    options: PlanOptions,
) -> Vec<Draw> {
    let variant = options.variant;
    let places = match scene.view.mode {
        ViewMode::Single => [scene.model; 2],
        _ => Model::ALL,
    };
    let builtin_key = |shade: Shade| PipelineKey {
        shade: if options.all_features {
            Shade::Runtime
        } else {
            shade
        },
        // The heat map needs no albedo.
        textured: scene.floor.textured && shade != Shade::Difference,
        srgb: scene.color_mode == ColorMode::Srgb,
        normalized: scene.material.normalized,
        variant,
        model: None,
    };
    // The key and uniform model of the draw that shows side `slot`.
    let side = |slot: usize| {
        let place = places[slot];
        match sides[slot] {
            _ if variant.gouraud_quads.is_some() => (builtin_key(Shade::of_model(place)), place),
            SideModel::Builtin(model) => (builtin_key(Shade::of_model(model)), model),
            SideModel::Custom(c) => {
                let mut key = builtin_key(Shade::of_model(place));
                // Not the run-time shade of an all-features frame: a model pipeline has none.
                key.shade = Shade::of_model(place);
                key.normalized = false;
                key.variant.form = SpecForm::Stable;
                key.variant.specular_only = false;
                key.model = Some(c.file.content_hash);
                (key, place)
            }
        }
    };
    let draw = |slot: usize, viewport: [u32; 4], scissor: [u32; 4]| {
        let (key, model) = side(slot);
        Draw {
            slot,
            kind: DrawKind::Floor,
            key,
            model,
            viewport,
            scissor,
        }
    };
    let full = [0, 0, width, height];
    match scene.view.mode {
        ViewMode::Single => vec![draw(0, full, full)],
        ViewMode::SideBySide => {
            let left = width / 2;
            let right = [left, 0, width - left, height];
            let left = [0, 0, left, height];
            vec![draw(0, left, left), draw(1, right, right)]
        }
        ViewMode::Wipe => {
            let divider = wipe_divider(scene.view.wipe_position, width);
            let mut draws = Vec::with_capacity(2);
            if divider > 0 {
                draws.push(draw(0, full, [0, 0, divider, height]));
            }
            if divider < width {
                draws.push(draw(1, full, [divider, 0, width - divider, height]));
            }
            draws
        }
        ViewMode::Difference if builtin_pair(sides) && !options.compose_every_difference => {
            vec![Draw {
                slot: 0,
                kind: DrawKind::Floor,
                key: builtin_key(Shade::Difference),
                model: Model::Phong,
                viewport: full,
                scissor: full,
            }]
        }
        ViewMode::Difference => [0, 1]
            .map(|slot| Draw {
                kind: DrawKind::DifferenceSide,
                ..draw(slot, full, full)
            })
            .to_vec(),
    }
}
