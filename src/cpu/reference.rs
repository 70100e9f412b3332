//! The CPU reference renderer: the same scene as the GPU floor, in f64, with the f64 shading
//! mirror and a trilinear sampler of the same mip chain. Tests and reports compare the GPU
//! against it; it draws no light marker.

use glam::{DMat4, DVec2, DVec3, DVec4};
use rayon::prelude::*;

use crate::scene::{ColorMode, Scene, floor_uv};
use crate::shading::{self, linear_to_srgb};
use crate::texture::{ColorSpace, MipChain};

/// A reference render: per pixel the output colour before quantization, the specular
/// contribution, and whether the floor covers the pixel centre.
pub struct ReferenceImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Output colour in [0, 1] as written to the target (encoded in srgb mode), row-major.
    pub color: Vec<[f64; 3]>,
    /// `specular_strength` × lobe at the pixel (linear, before encoding); 0 off the floor.
    pub specular: Vec<f64>,
    /// Whether the pixel centre lies on the floor.
    pub floor: Vec<bool>,
}

impl ReferenceImage {
    /// Quantizes to 8 bits per channel with round-to-nearest, as a unorm target stores it.
    #[must_use]
    pub fn to_rgba8(&self) -> image::RgbaImage {
        let mut out = image::RgbaImage::new(self.width, self.height);
        for (pixel, c) in out.pixels_mut().zip(&self.color) {
            *pixel = image::Rgba([quantize(c[0]), quantize(c[1]), quantize(c[2]), 255]);
        }
        out
    }

    /// Number of pixels covered by the floor.
    #[must_use]
    pub fn floor_pixels(&self) -> usize {
        self.floor.iter().filter(|&&f| f).count()
    }
}

/// Round-to-nearest unorm8 conversion of a value in [0, 1].
#[must_use]
pub fn quantize(v: f64) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// What one primary ray sees.
struct Hit {
    world: DVec3,
    uv: DVec2,
}

/// The camera's rays for a target of a given size, in f64.
pub struct Rays {
    inverse: DMat4,
    eye: DVec3,
    width: f64,
    height: f64,
    near_far: (f64, f64),
}

impl Rays {
    /// Rays of `scene`'s camera through a `width` × `height` target.
    #[must_use]
    pub fn new(scene: &Scene, width: u32, height: u32) -> Self {
        let aspect = f64::from(width) / f64::from(height);
        Self {
            inverse: scene.camera.view_projection_f64(aspect).inverse(),
            eye: scene.camera.position.as_dvec3(),
            width: f64::from(width),
            height: f64::from(height),
            near_far: (f64::from(scene.camera.near), f64::from(scene.camera.far)),
        }
    }

    /// The world point where the ray through pixel coordinate (x, y) (pixel centres at +0.5)
    /// meets the plane y = `plane_y`, with the ray parameter's sign checked; None if the ray
    /// runs parallel to or away from the plane.
    #[must_use]
    pub fn hit_plane(&self, x: f64, y: f64, plane_y: f64) -> Option<DVec3> {
        let ndc_x = 2.0 * x / self.width - 1.0;
        let ndc_y = 1.0 - 2.0 * y / self.height;
        let near = self.inverse * DVec4::new(ndc_x, ndc_y, 0.0, 1.0);
        let far = self.inverse * DVec4::new(ndc_x, ndc_y, 1.0, 1.0);
        let near = near.truncate() / near.w;
        let far = far.truncate() / far.w;
        let dir = far - near;
        if dir.y.abs() < f64::MIN_POSITIVE {
            return None;
        }
        let t = (plane_y - near.y) / dir.y;
        // Within the clip volume: between the near plane (t = 0) and the far plane (t = 1).
        // The point lies on the plane by construction: its height is set exactly, so that a
        // light exactly on the floor gives N·L = 0 exactly, as in floor.wgsl.
        (0.0..=1.0).contains(&t).then(|| {
            let p = near + t * dir;
            DVec3::new(p.x, plane_y, p.z)
        })
    }

    /// The eye position.
    #[must_use]
    pub fn eye(&self) -> DVec3 {
        self.eye
    }

    /// Near and far distances.
    #[must_use]
    pub fn near_far(&self) -> (f64, f64) {
        self.near_far
    }
}

/// Renders `scene` at `width` × `height` with `supersample`² samples per pixel (1 = pixel
/// centres only, as the GPU rasterizes). `albedo` is the floor's mip chain in the scene's colour
/// space; None for an untextured floor.
#[must_use]
pub fn render_reference(
    scene: &Scene,
    albedo: Option<&MipChain>,
    width: u32,
    height: u32,
    supersample: u32,
) -> ReferenceImage {
    let rays = Rays::new(scene, width, height);
    let samples = supersample.max(1);
    let n = (width * height) as usize;
    let mut color = vec![[0.0; 3]; n];
    let mut specular = vec![0.0; n];
    let mut floor = vec![false; n];
    let background = scene.color_mode.clear_value();
    color
        .par_chunks_mut(width as usize)
        .zip(specular.par_chunks_mut(width as usize))
        .zip(floor.par_chunks_mut(width as usize))
        .enumerate()
        .for_each(|(py, ((color_row, spec_row), floor_row))| {
            for px in 0..width as usize {
                // Coverage as the rasterizer decides it: at the pixel centre.
                floor_row[px] = floor_hit(scene, &rays, px as f64 + 0.5, py as f64 + 0.5).is_some();
                let mut sum = [0.0; 3];
                let mut spec_sum = 0.0;
                for sy in 0..samples {
                    for sx in 0..samples {
                        let ox = (f64::from(sx) + 0.5) / f64::from(samples);
                        let oy = (f64::from(sy) + 0.5) / f64::from(samples);
                        let x = px as f64 + ox;
                        let y = py as f64 + oy;
                        let sample = shade_sample(scene, albedo, &rays, x, y, samples);
                        let (c, s) = sample.unwrap_or(([background; 3], 0.0));
                        for k in 0..3 {
                            sum[k] += c[k];
                        }
                        spec_sum += s;
                    }
                }
                let count = f64::from(samples * samples);
                color_row[px] = sum.map(|v| v / count);
                spec_row[px] = spec_sum / count;
            }
        });
    ReferenceImage {
        width,
        height,
        color,
        specular,
        floor,
    }
}

/// The output colour and specular contribution of one sample at pixel coordinate (x, y), or None
/// where the floor does not cover it. `samples` scales the texture footprint.
fn shade_sample(
    scene: &Scene,
    albedo: Option<&MipChain>,
    rays: &Rays,
    x: f64,
    y: f64,
    samples: u32,
) -> Option<([f64; 3], f64)> {
    let hit = floor_hit(scene, rays, x, y)?;
    let texel = match albedo {
        Some(chain) if scene.floor.textured => {
            let lod = texture_lod(scene, chain, rays, x, y, samples);
            let t = chain.sample(
                hit.uv.x,
                hit.uv.y,
                lod,
                ColorSpace::of_mode(scene.color_mode),
            );
            [t[0], t[1], t[2]]
        }
        _ => [1.0; 3],
    };
    let terms = light_terms_at(scene, hit.world);
    let strength = f64::from(scene.material.specular_strength);
    let ambient = f64::from(scene.material.ambient);
    let spec = strength * terms.specular;
    let lit = texel.map(|a| (ambient + terms.diffuse) * a + spec);
    let out = match scene.color_mode {
        ColorMode::Legacy => lit.map(|v| v.clamp(0.0, 1.0)),
        ColorMode::Srgb => lit.map(linear_to_srgb),
    };
    Some((out, spec))
}

/// The f64 mirror's light terms at a floor point of `scene`, with its own shading model.
#[must_use]
pub fn light_terms_at(scene: &Scene, world: DVec3) -> shading::LightTerms {
    model_light_terms_at(scene, scene.model, world)
}

/// As [`light_terms_at`], for `model` at the scene's exponent for it, whatever model the scene
/// shows.
#[must_use]
pub fn model_light_terms_at(
    scene: &Scene,
    model: shading::Model,
    world: DVec3,
) -> shading::LightTerms {
    shading::light_terms(
        DVec3::Y,
        scene.light.position.as_dvec3() - world,
        scene.camera.position.as_dvec3() - world,
        model,
        f64::from(scene.material.shininess(model)),
        scene.material.normalized,
    )
}

fn floor_hit(scene: &Scene, rays: &Rays, x: f64, y: f64) -> Option<Hit> {
    let f = &scene.floor;
    let world = rays.hit_plane(x, y, f64::from(f.height))?;
    let half = 0.5 * f64::from(f.size);
    if world.x.abs() > half || world.z.abs() > half {
        return None;
    }
    let (u, v) = floor_uv(f, world.x, world.z);
    Some(Hit {
        world,
        uv: DVec2::new(u, v),
    })
}

/// The mip level a GPU would pick: from the change of uv between neighbouring pixels of the
/// same 2×2 quad (fine derivatives), on the infinite floor plane.
fn texture_lod(scene: &Scene, chain: &MipChain, rays: &Rays, x: f64, y: f64, samples: u32) -> f64 {
    let step = 1.0 / f64::from(samples);
    let plane = f64::from(scene.floor.height);
    let uv_at = |x: f64, y: f64| {
        rays.hit_plane(x, y, plane).map(|w| {
            let (u, v) = floor_uv(&scene.floor, w.x, w.z);
            DVec2::new(u, v)
        })
    };
    // Quad-aligned neighbours, as the GPU's derivative of the 2×2 quad the sample lies in.
    let qx = (x / step / 2.0).floor() * 2.0 * step + 0.5 * step;
    let qy = (y / step / 2.0).floor() * 2.0 * step + 0.5 * step;
    let (Some(a), Some(bx), Some(by)) = (
        uv_at(qx, y),
        uv_at(qx + step, y),
        uv_at(x, qy).zip(uv_at(x, qy + step)).map(|(p, q)| q - p),
    ) else {
        // A neighbour beyond the horizon: the footprint is huge, take the coarsest level.
        return (chain.levels.len() - 1) as f64;
    };
    let ddx = bx - a;
    chain.lod_from_derivatives(ddx.x, ddx.y, by.x, by.y)
}

/// The figures of the difference view: the specular contribution of Phong minus Blinn-Phong at
/// every floor pixel centre, from the f64 mirror.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DifferenceStats {
    /// max |Phong − Blinn-Phong| over the floor pixels.
    pub max_abs: f64,
    /// The pixel (x, y) where it occurs.
    pub at: [u32; 2],
    /// Largest Phong − Blinn-Phong (Phong brighter).
    pub max_phong_brighter: f64,
    /// Largest Blinn-Phong − Phong (Blinn-Phong brighter).
    pub max_blinn_phong_brighter: f64,
    /// Root mean square of the difference over the floor pixels.
    pub rms: f64,
    /// Floor pixels evaluated.
    pub pixels: usize,
}

/// Phong − Blinn-Phong (specular contribution, `specular_strength` × lobe) at the pixel centre
/// (x, y), or None off the floor.
#[must_use]
pub fn specular_difference_at(scene: &Scene, rays: &Rays, x: f64, y: f64) -> Option<f64> {
    let hit = floor_hit(scene, rays, x, y)?;
    let strength = f64::from(scene.material.specular_strength);
    let mut spec = [0.0; 2];
    for (value, model) in spec.iter_mut().zip(shading::Model::ALL) {
        *value = strength * model_light_terms_at(scene, model, hit.world).specular;
    }
    Some(spec[0] - spec[1])
}

/// The difference view's figures for a `width` × `height` view of `scene`.
#[must_use]
pub fn specular_difference(scene: &Scene, width: u32, height: u32) -> DifferenceStats {
    let rays = Rays::new(scene, width, height);
    let rows: Vec<DifferenceStats> = (0..height)
        .into_par_iter()
        .map(|py| {
            let mut row = DifferenceStats::default();
            let mut sum_sq = 0.0;
            for px in 0..width {
                let Some(d) =
                    specular_difference_at(scene, &rays, f64::from(px) + 0.5, f64::from(py) + 0.5)
                else {
                    continue;
                };
                row.pixels += 1;
                sum_sq += d * d;
                if d.abs() > row.max_abs {
                    row.max_abs = d.abs();
                    row.at = [px, py];
                }
                row.max_phong_brighter = row.max_phong_brighter.max(d);
                row.max_blinn_phong_brighter = row.max_blinn_phong_brighter.max(-d);
            }
            // Carry the sum of squares in `rms` until the rows are merged.
            row.rms = sum_sq;
            row
        })
        .collect();
    let mut total = DifferenceStats::default();
    let mut sum_sq = 0.0;
    for row in rows {
        if row.max_abs > total.max_abs {
            total.max_abs = row.max_abs;
            total.at = row.at;
        }
        total.max_phong_brighter = total.max_phong_brighter.max(row.max_phong_brighter);
        total.max_blinn_phong_brighter = total
            .max_blinn_phong_brighter
            .max(row.max_blinn_phong_brighter);
        total.pixels += row.pixels;
        sum_sq += row.rms;
    }
    total.rms = if total.pixels > 0 {
        (sum_sq / total.pixels as f64).sqrt()
    } else {
        0.0
    };
    total
}
