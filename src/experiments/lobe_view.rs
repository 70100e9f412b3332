//! The 3D lobe view's pieces that are not the window: the triangles of a lobe's surface
//! ([`lobe_mesh`]: each point at its direction times its value over the largest, coloured by
//! value in `slice_chart`'s colour map) with the arrows of N, L and the mirror direction R;
//! the orbit camera round it ([`LobeOrbit`]); a blocking render to an image (exports, the CLI's
//! pictures, tests); and the labelled PNG of one or two lobes side by side ([`lobe_chart`]).

use glam::{DVec3, Mat4, Vec3};
use plotters::prelude::*;

use super::plot_style::{BACKGROUND, FONT, TEXT, draw_header, render_png};
use super::slice_chart::ColourScale;
use crate::analysis::lobe_surface::{LobeSurface, mirror_direction};
use crate::gpu::GpuContext;
use crate::gpu::lobe_mesh::{LobeMesh, LobeMeshRenderer, LobeVertex};
use crate::gpu::target::ReadbackError;

/// The arrows' colours, sRGB bytes, as the caption names them: N white, L red, R cyan.
pub const ARROW_COLOURS: [[u8; 3]; 3] = [[235, 235, 235], [255, 90, 60], [40, 210, 255]];
/// The colours' and the arrows' legend, one line.
pub const ARROW_LEGEND: &str = "colour: the value, dark at 0 to yellow at the largest · arrows: N white, L red, R (mirror of L) cyan";
/// The arrows' length, in the surface's units (its largest radius is 1).
const ARROW_LENGTH: f64 = 1.25;
/// Half the width of an arrow's shaft and of its head's base, and the head's length.
const ARROW_SHAFT: f64 = 0.012;
const ARROW_HEAD: (f64, f64) = (0.04, 0.12);
/// The horizon ring's colour and half width.
const RING_COLOUR: [u8; 3] = [110, 110, 110];
const RING_HALF_WIDTH: f64 = 0.006;
/// Segments of the horizon ring.
const RING_SEGMENTS: u32 = 120;
/// Degrees of orbit per point of mouse drag.
pub const ORBIT_DEG_PER_POINT: f32 = 0.5;
/// The point the camera looks at (a little above the origin: the lobe rises from it).
const LOOK_AT: Vec3 = Vec3::new(0.0, 0.0, 0.35);
/// The camera's distance from it and its vertical field of view, degrees.
const DISTANCE: f32 = 3.8;
const FOV_Y_DEG: f32 = 40.0;

/// The camera round the lobe: yaw about the normal, pitch above the floor, degrees.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct LobeOrbit {
    /// The eye's azimuth about +Z, degrees, from +X.
    pub yaw_deg: f32,
    /// The eye's elevation above the floor plane, degrees, in [−5°, 89°].
    pub pitch_deg: f32,
}

impl Default for LobeOrbit {
    fn default() -> Self {
        // Nearly across the chapter's plane of incidence (y–z), a little from above: L, R and
        // the lobe between them are seen side on.
        Self {
            yaw_deg: 20.0,
            pitch_deg: 20.0,
        }
    }
}

impl LobeOrbit {
    /// The orbit after a drag of `delta` points: right turns the lobe right, down raises the eye.
    #[must_use]
    pub fn dragged(self, delta: [f32; 2]) -> Self {
        Self {
            yaw_deg: (self.yaw_deg - delta[0] * ORBIT_DEG_PER_POINT).rem_euclid(360.0),
            pitch_deg: (self.pitch_deg + delta[1] * ORBIT_DEG_PER_POINT).clamp(-5.0, 89.0),
        }
    }

    /// The eye's position.
    #[must_use]
    pub fn eye(&self) -> Vec3 {
        let (sin_y, cos_y) = self.yaw_deg.to_radians().sin_cos();
        let (sin_p, cos_p) = self.pitch_deg.clamp(-5.0, 89.0).to_radians().sin_cos();
        LOOK_AT + DISTANCE * Vec3::new(cos_p * cos_y, cos_p * sin_y, sin_p)
    }

    /// The view-projection matrix for a view of `aspect` (width over height), depth 0 to 1.
    #[must_use]
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        // wgpu's clip space: depth in [0, 1].
        let projection = glam::camera::rh::proj::directx::perspective(
            FOV_Y_DEG.to_radians(),
            aspect.max(1e-3),
            0.1,
            20.0,
        );
        projection * glam::camera::rh::view::look_at_mat4(self.eye(), LOOK_AT, Vec3::Z)
    }
}

/// The colour scale of a surface: linear from 0 to its largest value (to 1 when it is 0).
#[must_use]
pub fn surface_scale(surface: &LobeSurface) -> ColourScale {
    ColourScale {
        lo: 0.0,
        hi: if surface.max > 0.0 { surface.max } else { 1.0 },
        log: false,
        signed: false,
    }
}

fn vertex(p: DVec3, rgb: [u8; 3]) -> LobeVertex {
    LobeVertex::new(p.as_vec3().to_array(), rgb)
}

/// Appends the quad a, b, c, d (in order round it) as two triangles of `mesh`'s vertices.
fn quad(indices: &mut Vec<u32>, [a, b, c, d]: [u32; 4]) {
    indices.extend_from_slice(&[a, b, c, a, c, d]);
}

/// Appends an arrow from the origin along unit `d`, `ARROW_LENGTH` long: a square shaft and a
/// four-sided head.
fn push_arrow(mesh: &mut LobeMesh, d: DVec3, rgb: [u8; 3]) {
    let side = if d.z.abs() < 0.9 { DVec3::Z } else { DVec3::X };
    let u = d.cross(side).normalize();
    let v = d.cross(u);
    let square =
        |at: DVec3, half: f64| [u + v, v - u, -u - v, u - v].map(|corner| at + half * corner);
    let neck = d * (ARROW_LENGTH - ARROW_HEAD.1);
    let base = mesh.vertices.len() as u32;
    let rings = [
        square(DVec3::ZERO, ARROW_SHAFT),
        square(neck, ARROW_SHAFT),
        square(neck, ARROW_HEAD.0),
    ];
    for ring in rings {
        mesh.vertices.extend(ring.map(|p| vertex(p, rgb)));
    }
    mesh.vertices.push(vertex(d * ARROW_LENGTH, rgb));
    let tip = base + 12;
    for i in 0..4 {
        let j = (i + 1) % 4;
        quad(
            &mut mesh.indices,
            [base + i, base + j, base + 4 + j, base + 4 + i],
        );
        mesh.indices
            .extend_from_slice(&[base + 8 + i, base + 8 + j, tip]);
    }
    quad(
        &mut mesh.indices,
        [base + 8, base + 9, base + 10, base + 11],
    );
}

/// Appends the ring of the horizon (radius 1 in the floor plane).
fn push_ring(mesh: &mut LobeMesh) {
    let base = mesh.vertices.len() as u32;
    for i in 0..RING_SEGMENTS {
        let a = std::f64::consts::TAU * f64::from(i) / f64::from(RING_SEGMENTS);
        let d = DVec3::new(a.cos(), a.sin(), 0.0);
        mesh.vertices
            .push(vertex(d * (1.0 - RING_HALF_WIDTH), RING_COLOUR));
        mesh.vertices
            .push(vertex(d * (1.0 + RING_HALF_WIDTH), RING_COLOUR));
    }
    for i in 0..RING_SEGMENTS {
        let j = (i + 1) % RING_SEGMENTS;
        quad(
            &mut mesh.indices,
            [
                base + 2 * i,
                base + 2 * j,
                base + 2 * j + 1,
                base + 2 * i + 1,
            ],
        );
    }
}

/// The view's triangles for `surface`: its grid, each point at its direction times its radius
/// (value over the largest) and coloured by value, then the horizon ring and the arrows of N,
/// L and R.
#[must_use]
pub fn lobe_mesh(surface: &LobeSurface) -> LobeMesh {
    let rows = surface.theta_deg.len();
    let columns = surface.phi_deg.len();
    let scale = surface_scale(surface);
    let mut mesh = LobeMesh::default();
    for r in 0..rows {
        for c in 0..columns {
            mesh.vertices
                .push(vertex(surface.point(r, c), scale.rgb(surface.value(r, c))));
        }
    }
    let at = |r: usize, c: usize| (r * columns + c % columns) as u32;
    for r in 0..rows.saturating_sub(1) {
        for c in 0..columns {
            quad(
                &mut mesh.indices,
                [at(r, c), at(r, c + 1), at(r + 1, c + 1), at(r + 1, c)],
            );
        }
    }
    push_ring(&mut mesh);
    let l = surface.light;
    for (d, rgb) in [DVec3::Z, l, mirror_direction(l)]
        .into_iter()
        .zip(ARROW_COLOURS)
    {
        push_arrow(&mut mesh, d, rgb);
    }
    mesh
}

/// `mesh` seen through `orbit` as a `width` × `height` image, rendered and read back (waiting
/// for the GPU: for exports made off the UI thread, the CLI and tests).
///
/// # Errors
/// [`ReadbackError`] when the device fails.
pub fn render_lobe(
    gpu: &GpuContext,
    mesh: &LobeMesh,
    orbit: &LobeOrbit,
    width: u32,
    height: u32,
) -> Result<image::RgbaImage, ReadbackError> {
    let mut renderer = LobeMeshRenderer::new(gpu, width, height);
    renderer.update(gpu, mesh);
    let aspect = width as f32 / height.max(1) as f32;
    renderer.render(gpu, orbit.view_proj(aspect), orbit.eye());
    renderer.target().read_rgba(gpu)
}

/// A lobe chart that could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("lobe chart: {0}")]
pub struct LobeChartError(String);

/// What a lobe's radius 1 stands for: its largest value, in what its values are (`f (1/sr)`,
/// `specular factor`): `largest 0.9998 (specular factor)`.
#[must_use]
pub fn largest_note(surface: &LobeSurface, value_name: &str) -> String {
    format!("largest {:.4} ({value_name})", surface.max)
}

/// One panel of a lobe chart: the rendered view and its lobe's name, in its colour.
pub struct LobePanel<'a> {
    /// The rendered view.
    pub image: &'a image::RgbaImage,
    /// The lobe's name and source.
    pub title: &'a str,
    /// The line under it: its largest value ([`largest_note`]).
    pub note: &'a str,
    /// The title's colour, sRGB bytes.
    pub colour: [u8; 3],
}

/// The narrowest lobe chart: its caption's line fits.
const MIN_CHART_WIDTH: u32 = 860;
/// The height of a panel's two title lines.
const PANEL_TITLE: u32 = 44;

/// The panels side by side under the chart's header (`title`, `caption`) and over the arrows'
/// legend, as one PNG image.
///
/// # Errors
/// [`LobeChartError`] when plotters fails or the panels do not fit.
pub fn lobe_chart(
    panels: &[LobePanel<'_>],
    title: &str,
    caption: &str,
) -> Result<image::RgbaImage, LobeChartError> {
    let views = panels.iter().map(|p| p.image.width()).sum::<u32>();
    // Wide enough for the caption's line whatever the views' width; the views centred.
    let width = (views + 28).max(MIN_CHART_WIDTH);
    let tallest = panels.iter().map(|p| p.image.height()).max().unwrap_or(0);
    let height = (52 + PANEL_TITLE + tallest + 30).max(320);
    render_png(width, height, |root| {
        root.fill(&BACKGROUND)?;
        let body = draw_header(root, title, caption)?;
        let mut x = ((width - views) / 2) as i32;
        for panel in panels {
            let [r, g, b] = panel.colour;
            body.draw(&Text::new(
                panel.title.to_owned(),
                (x, 4),
                (FONT, 15).into_font().color(&RGBColor(r, g, b)),
            ))?;
            body.draw(&Text::new(
                panel.note.to_owned(),
                (x, 22),
                (FONT, 13).into_font().color(&TEXT),
            ))?;
            let rgb: Vec<u8> = panel
                .image
                .pixels()
                .flat_map(|p| [p[0], p[1], p[2]])
                .collect();
            if let Some(element) = BitMapElement::with_owned_buffer(
                (x, PANEL_TITLE as i32),
                (panel.image.width(), panel.image.height()),
                rgb,
            ) {
                body.draw(&element)?;
            }
            x += panel.image.width() as i32;
        }
        body.draw(&Text::new(
            ARROW_LEGEND,
            (14, (PANEL_TITLE + tallest + 6) as i32),
            (FONT, 14).into_font().color(&TEXT),
        ))?;
        Ok(())
    })
    .map_err(LobeChartError)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::lobe_surface::{finite_max, phi_axis, theta_axis};

    /// A surface over the grid with `value` at every direction but the first three, which hold
    /// NaN, +∞ and −1 (what a broken model file may return).
    fn broken_surface(value: f64) -> LobeSurface {
        let (theta_deg, phi_deg) = (theta_axis(), phi_axis());
        let mut values = vec![value; theta_deg.len() * phi_deg.len()];
        values[..3].copy_from_slice(&[f64::NAN, f64::INFINITY, -1.0]);
        let max = finite_max(&values);
        LobeSurface {
            light: DVec3::Z,
            theta_deg,
            phi_deg,
            values,
            max,
        }
    }

    #[test]
    fn a_broken_lobe_still_gives_finite_triangles_inside_the_unit_radius() {
        let mesh = lobe_mesh(&broken_surface(0.5));
        assert!(!mesh.indices.is_empty());
        let count = mesh.vertices.len() as u32;
        assert!(mesh.indices.iter().all(|i| *i < count));
        for v in &mesh.vertices {
            assert!(v.position.iter().all(|c| c.is_finite()), "{v:?}");
            assert!(v.colour.iter().all(|c| (0.0..=1.0).contains(c)), "{v:?}");
        }
        let surface = broken_surface(0.5);
        let radii: Vec<f64> = (0..3).map(|c| surface.radius(0, c)).collect();
        // NaN and −1 at the centre, +∞ as far out as the surface goes.
        assert_eq!(radii, [0.0, 1.0, 0.0]);
        assert!(
            (surface.radius(1, 0) - 1.0).abs() < 1e-12,
            "0.5 is the largest finite value"
        );
    }

    #[test]
    fn an_orbit_stays_in_range_and_keeps_the_eye_at_its_distance() {
        let orbit = LobeOrbit::default().dragged([1000.0, 1000.0]);
        assert!((0.0..360.0).contains(&orbit.yaw_deg), "{orbit:?}");
        assert!((orbit.pitch_deg - 89.0).abs() < f32::EPSILON, "{orbit:?}");
        let orbit = orbit.dragged([0.0, -10_000.0]);
        assert!((orbit.pitch_deg + 5.0).abs() < f32::EPSILON, "{orbit:?}");
        assert!(((orbit.eye() - LOOK_AT).length() - DISTANCE).abs() < 1e-4);
    }
}
