//! Runs the error-against-run-time report: every shading variant on the GPU, timed, against an
//! f64 reference with 8×8 supersampling at the same resolution.

use super::{Report, ReportError, Timing, VariantResult, full_image_error, specular_error};
use crate::cpu::reference::{ReferenceImage, render_reference};
use crate::gpu::floor::{RenderVariant, builtin_sides};
use crate::gpu::timing::{FrameSamples, sample_passes};
use crate::gpu::{FloorRenderer, GpuContext, RenderError, RenderTarget};
use crate::scene::{Scene, ViewMode};
use crate::shading::SpecForm;
use crate::texture::MipChain;

/// Settings of a report run.
#[derive(Clone, Copy, Debug)]
pub struct ReportOptions {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Frames timed per variant, after warm-up.
    pub frames: usize,
    /// Supersampling of the reference per axis (8 → 8×8 samples per pixel).
    pub reference_samples: u32,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            width: 1920,
            height: 1080,
            frames: 30,
            reference_samples: 8,
        }
    }
}

/// One way of rendering the scene, as the report lists it.
#[derive(Clone, Debug, PartialEq)]
pub struct VariantSpec {
    /// Its name in the table.
    pub name: String,
    /// How the renderer draws it.
    pub render: RenderVariant,
    /// Supersampling per axis (rendered k times larger, box-filtered down); 1 for none.
    pub supersample: u32,
    /// What the table's note says.
    pub note: &'static str,
}

impl VariantSpec {
    /// Whether this is the rendering the app and the CLI ship (per-pixel, the stable form, no
    /// supersampling): the viewport's own, named "(shipped)" in the table.
    #[must_use]
    pub fn is_shipped(&self) -> bool {
        self.render == RenderVariant::default() && self.supersample <= 1
    }
}

/// The variants the report measures, in table order.
#[must_use]
pub fn variants() -> Vec<VariantSpec> {
    let base = RenderVariant::default();
    let mut list = vec![VariantSpec {
        name: "per-pixel (shipped)".to_owned(),
        render: base,
        supersample: 1,
        note: "f32, stable exp(n·ln(1−x))",
    }];
    for quads in [1, 4, 16, 64, 256] {
        list.push(VariantSpec {
            name: format!("Gouraud {quads}×{quads}"),
            render: RenderVariant {
                gouraud_quads: Some(quads),
                ..base
            },
            supersample: 1,
            note: "lit per vertex, interpolated",
        });
    }
    for k in [2, 4] {
        list.push(VariantSpec {
            name: format!("supersampled {k}×{k}"),
            render: base,
            supersample: k,
            note: "rendered k× larger per axis, box-filtered (resolve on the CPU, not timed)",
        });
    }
    list.push(VariantSpec {
        name: "MSAA 4×".to_owned(),
        render: RenderVariant { msaa: 4, ..base },
        supersample: 1,
        note: "shades once per pixel: edges only",
    });
    list.push(VariantSpec {
        name: "naive pow".to_owned(),
        render: RenderVariant {
            form: SpecForm::NaivePow,
            ..base
        },
        supersample: 1,
        note: "the chapter's pow(max(c, 0), n)",
    });
    list.push(VariantSpec {
        name: "Schlick approx.".to_owned(),
        render: RenderVariant {
            form: SpecForm::Schlick,
            ..base
        },
        supersample: 1,
        note: "c / (n − n·c + c)",
    });
    list
}

/// Box-filters an image by `k` per axis (averaging the stored 8-bit values, as a resolve does),
/// rounding to 8 bits.
#[must_use]
pub fn downsample(image: &image::RgbaImage, k: u32) -> image::RgbaImage {
    if k <= 1 {
        return image.clone();
    }
    let (w, h) = (image.width() / k, image.height() / k);
    let count = f64::from(k * k);
    image::RgbaImage::from_fn(w, h, |x, y| {
        let mut sum = [0.0f64; 4];
        for dy in 0..k {
            for dx in 0..k {
                let p = image.get_pixel(x * k + dx, y * k + dy);
                for c in 0..4 {
                    sum[c] += f64::from(p[c]);
                }
            }
        }
        image::Rgba(sum.map(|s| (s / count).round() as u8))
    })
}

/// The scene as the report renders it: single view of its model, no light marker.
#[must_use]
pub fn report_scene(scene: &Scene) -> Scene {
    let mut s = scene.clone();
    s.view.mode = ViewMode::Single;
    s.show_light_marker = false;
    s
}

/// The reference image of `scene` at `width` × `height` with `samples`² samples per pixel.
///
/// # Errors
/// When the floor's texture cannot be loaded.
pub fn reference_image(
    scene: &Scene,
    width: u32,
    height: u32,
    samples: u32,
) -> Result<ReferenceImage, crate::texture::TextureError> {
    let chain = if scene.floor.textured {
        let image = crate::texture::load_albedo(&scene.floor)?;
        Some(MipChain::new(
            &image,
            crate::texture::ColorSpace::of_mode(scene.color_mode),
        ))
    } else {
        None
    };
    Ok(render_reference(
        scene,
        chain.as_ref(),
        width,
        height,
        samples,
    ))
}

/// Rounds the variants' frames are timed in, interleaved: every variant in every round, so that
/// a slow spell of the machine (another process, a clock change) falls on all of them alike
/// instead of on whichever variant was being timed; the tie rule reads the pooled frames'
/// quartiles ([`super::time_tie`]).
pub const TIMING_ROUNDS: usize = 5;

/// The order the variants are timed in, per round: each variant once per round, the order
/// rotated by one each round, so that no variant always follows the same one (a pipeline switch
/// or a cooling GPU after a heavy variant lands on each in turn).
#[must_use]
pub fn timing_schedule(variants: usize, rounds: usize) -> Vec<Vec<usize>> {
    (0..rounds)
        .map(|round| (0..variants).map(|i| (i + round) % variants).collect())
        .collect()
}

/// Frames of round `round` when `frames` are split over `rounds` (the first rounds take the
/// remainder, one each).
#[must_use]
pub fn round_frames(frames: usize, rounds: usize, round: usize) -> usize {
    frames / rounds.max(1) + usize::from(round < frames % rounds.max(1))
}

/// A target for `spec` at the report's size, with the renderer set to draw it.
fn variant_target(
    gpu: &GpuContext,
    renderer: &mut FloorRenderer,
    spec: &VariantSpec,
    options: &ReportOptions,
    specular_only: bool,
) -> Result<RenderTarget, ReportError> {
    let k = spec.supersample.max(1);
    let (w, h) = (options.width * k, options.height * k);
    let max = gpu.max_texture_size();
    if w > max || h > max {
        return Err(ReportError::TooLarge(format!(
            "{}: {w}×{h} exceeds this adapter's largest texture ({max} px)",
            spec.name
        )));
    }
    renderer.variant = RenderVariant {
        specular_only,
        ..spec.render
    };
    Ok(RenderTarget::with_samples(
        &gpu.device,
        w,
        h,
        spec.render.msaa,
    ))
}

/// The image of `spec` (or of its specular contribution alone), box-filtered to the report's
/// size.
fn variant_image(
    gpu: &GpuContext,
    renderer: &mut FloorRenderer,
    scene: &Scene,
    spec: &VariantSpec,
    options: &ReportOptions,
    specular_only: bool,
) -> Result<image::RgbaImage, ReportError> {
    let target = variant_target(gpu, renderer, spec, options, specular_only)?;
    renderer.render(gpu, scene, builtin_sides(scene), &target, None)?;
    let image = downsample(
        &target.read_rgba(gpu).map_err(RenderError::from)?,
        spec.supersample.max(1),
    );
    renderer.variant = RenderVariant::default();
    Ok(image)
}

/// One round's frames of `spec`.
fn time_variant(
    gpu: &GpuContext,
    renderer: &mut FloorRenderer,
    scene: &Scene,
    spec: &VariantSpec,
    options: &ReportOptions,
    frames: usize,
) -> Result<FrameSamples, ReportError> {
    let target = variant_target(gpu, renderer, spec, options, false)?;
    // The first frame on a new target prepares its uniforms: outside the timing.
    renderer.render(gpu, scene, builtin_sides(scene), &target, None)?;
    let samples = sample_passes(gpu, 1, frames, |encoder, timestamps| {
        // The uniforms and pipelines were prepared by the render above; each timed frame
        // records the same pass again.
        renderer.record(encoder, scene, &target, timestamps);
    });
    renderer.variant = RenderVariant::default();
    Ok(samples)
}

/// `more` appended to `pooled`: the GPU figure stands only while every round has one.
fn pool(pooled: &mut Option<FrameSamples>, more: FrameSamples) {
    match pooled {
        None => *pooled = Some(more),
        Some(p) => {
            p.gpu = match (p.gpu.take(), more.gpu) {
                (Some(mut a), Some(b)) => {
                    a.extend(b);
                    Some(a)
                }
                _ => None,
            };
            p.wall.extend(more.wall);
            p.batch = p.batch.max(more.batch);
        }
    }
}

/// The row's timing from its pooled frames.
fn timing(samples: Option<&FrameSamples>) -> Timing {
    let times = samples.map_or_else(|| FrameSamples::default().stats(), FrameSamples::stats);
    let best = times.best();
    Timing {
        median_ms: best.median_ms,
        q1_ms: best.q1_ms,
        q3_ms: best.q3_ms,
        min_ms: best.min_ms,
        max_ms: best.max_ms,
        frames: best.frames,
        method: times.method().name().to_owned(),
        wall_median_ms: times.wall.median_ms,
    }
}

/// Runs every variant of [`variants`] on `scene` and measures it against the reference.
/// `progress` gets a fraction in [0, 1] and what is being done.
///
/// # Errors
/// [`ReportError`] when a render fails or a size exceeds the adapter.
pub fn run_report(
    gpu: &GpuContext,
    scene: &Scene,
    options: &ReportOptions,
    mut progress: impl FnMut(f32, &str),
) -> Result<Report, ReportError> {
    let scene = report_scene(scene);
    let specs = variants();
    progress(0.0, "reference (f64, supersampled)");
    let reference = reference_image(
        &scene,
        options.width,
        options.height,
        options.reference_samples,
    )?;
    let steps = (specs.len() * (1 + TIMING_ROUNDS)) as f32 + 1.0;
    let mut step = 1.0;
    let mut renderers = Vec::with_capacity(specs.len());
    let mut results = Vec::with_capacity(specs.len());
    for spec in &specs {
        progress(step / steps, &spec.name);
        step += 1.0;
        // A renderer per variant, kept for its timing rounds (its pipelines), and the GPU idle
        // after each image: each variant's large targets are freed before the next allocates
        // its own.
        let mut renderer = FloorRenderer::new(gpu);
        let image = variant_image(gpu, &mut renderer, &scene, spec, options, false)?;
        gpu.wait_idle();
        let spec_image = variant_image(gpu, &mut renderer, &scene, spec, options, true)?;
        gpu.wait_idle();
        let specular: Vec<f64> = spec_image
            .pixels()
            .map(|p| f64::from(p[0]) / 255.0)
            .collect();
        results.push(VariantResult {
            name: spec.name.clone(),
            timing: Timing::default(),
            full: full_image_error(&image, &reference),
            specular: specular_error(&specular, &reference),
            note: spec.note.to_owned(),
        });
        renderers.push(renderer);
    }
    let mut pooled: Vec<Option<FrameSamples>> = vec![None; specs.len()];
    for (round, order) in timing_schedule(specs.len(), TIMING_ROUNDS)
        .into_iter()
        .enumerate()
    {
        let frames = round_frames(options.frames, TIMING_ROUNDS, round);
        for i in order {
            progress(
                step / steps,
                &format!(
                    "timing round {}/{TIMING_ROUNDS}: {}",
                    round + 1,
                    specs[i].name
                ),
            );
            step += 1.0;
            if frames == 0 {
                continue;
            }
            let samples = time_variant(gpu, &mut renderers[i], &scene, &specs[i], options, frames)?;
            gpu.wait_idle();
            pool(&mut pooled[i], samples);
        }
    }
    for (result, samples) in results.iter_mut().zip(&pooled) {
        result.timing = timing(samples.as_ref());
    }
    progress(1.0, "done");
    let m = &scene.material;
    Ok(Report {
        title: "specular-lab: error against run time".to_owned(),
        scene_description: format!(
            "{} at shininess {}, light at ({}, {}, {}), camera at ({}, {}, {}), {} colour, \
             {} floor, ambient {}, specular strength {}",
            scene.model.name(),
            scene.shininess(),
            scene.light.position.x,
            scene.light.position.y,
            scene.light.position.z,
            scene.camera.position.x,
            scene.camera.position.y,
            scene.camera.position.z,
            scene.color_mode.name(),
            if scene.floor.textured {
                "textured"
            } else {
                "untextured"
            },
            m.ambient,
            m.specular_strength,
        ),
        adapter: gpu.adapter_summary(),
        width: options.width,
        height: options.height,
        reference: format!(
            "f64 CPU reference, {0}×{0} supersampled per pixel",
            options.reference_samples
        ),
        variants: results,
    })
}
