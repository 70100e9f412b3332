//! What a frame draws: the pipeline each draw needs ([`PipelineKey`]) and where it goes, by the
//! scene's view mode ([`plan_draws`]). Pure data, no GPU calls: the tests read it directly.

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

/// One draw of a frame: which uniforms slot, what it shades, and where (x, y, w, h in pixels).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Draw {
    /// Index of the uniforms slot.
    pub slot: usize,
    /// The pipeline key.
    pub key: PipelineKey,
    /// Viewport rectangle: the camera's aspect is this rectangle's.
    pub viewport: [u32; 4],
    /// Scissor rectangle within the viewport.
    pub scissor: [u32; 4],
}

/// The draws that show `scene` in a `width` × `height` target, by its view mode: one for single
/// and difference, two (left and right halves, or the two sides of the wipe divider) otherwise.
#[must_use]
pub fn plan_draws(
    scene: &Scene,
    width: u32,
    height: u32,
    all_features: bool,
    variant: RenderVariant,
) -> Vec<Draw> {
    let textured = scene.floor.textured;
    let key = |shade: Shade| PipelineKey {
        shade: if all_features { Shade::Runtime } else { shade },
        // The heat map needs no albedo.
        textured: textured && shade != Shade::Difference,
        srgb: scene.color_mode == ColorMode::Srgb,
        normalized: scene.material.normalized,
        variant,
        model: None,
    };
    let full = [0, 0, width, height];
    match scene.view.mode {
        ViewMode::Single => vec![Draw {
            slot: 0,
            key: key(Shade::of_model(scene.model)),
            viewport: full,
            scissor: full,
        }],
        ViewMode::SideBySide => {
            let left = width / 2;
            let right = [left, 0, width - left, height];
            let left = [0, 0, left, height];
            vec![
                Draw {
                    slot: 0,
                    key: key(Shade::Phong),
                    viewport: left,
                    scissor: left,
                },
                Draw {
                    slot: 1,
                    key: key(Shade::BlinnPhong),
                    viewport: right,
                    scissor: right,
                },
            ]
        }
        ViewMode::Wipe => {
            let divider = wipe_divider(scene.view.wipe_position, width);
            let mut draws = Vec::with_capacity(2);
            if divider > 0 {
                draws.push(Draw {
                    slot: 0,
                    key: key(Shade::Phong),
                    viewport: full,
                    scissor: [0, 0, divider, height],
                });
            }
            if divider < width {
                draws.push(Draw {
                    slot: 1,
                    key: key(Shade::BlinnPhong),
                    viewport: full,
                    scissor: [divider, 0, width - divider, height],
                });
            }
            draws
        }
        ViewMode::Difference => vec![Draw {
            slot: 0,
            key: key(Shade::Difference),
            viewport: full,
            scissor: full,
        }],
    }
}
