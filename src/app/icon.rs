//! The window icon, drawn here rather than shipped: a wood-brown ball with a Blinn-Phong
//! highlight, the tool's subject in 64 × 64 pixels.

use eframe::egui;
use glam::DVec3;

/// Edge of the icon in pixels (a multiple of 4, as winit wants).
const SIZE: u32 = 64;

/// The app's icon.
#[must_use]
pub fn app_icon() -> egui::IconData {
    let to_light = DVec3::new(-0.5, 0.6, 1.0).normalize();
    let to_view = DVec3::Z;
    let halfway = (to_light + to_view).normalize();
    let wood = DVec3::new(0.55, 0.35, 0.2);
    let mut rgba = Vec::with_capacity((SIZE * SIZE * 4) as usize);
    for row in 0..SIZE {
        for column in 0..SIZE {
            // Pixel centre in [-1, 1], y up.
            let x = (f64::from(column) + 0.5) / f64::from(SIZE) * 2.0 - 1.0;
            let y = 1.0 - (f64::from(row) + 0.5) / f64::from(SIZE) * 2.0;
            let r2 = x * x + y * y;
            // One pixel of soft edge.
            let coverage = ((1.0 - r2.sqrt()) * f64::from(SIZE) / 2.0).clamp(0.0, 1.0);
            let normal = DVec3::new(x, y, (1.0 - r2.min(1.0)).sqrt());
            let diffuse = normal.dot(to_light).max(0.0);
            let specular = normal.dot(halfway).max(0.0).powi(32);
            let colour = wood * (0.15 + 0.85 * diffuse) + DVec3::splat(0.9 * specular);
            let byte = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
            rgba.extend_from_slice(&[
                byte(colour.x),
                byte(colour.y),
                byte(colour.z),
                byte(coverage),
            ]);
        }
    }
    egui::IconData {
        rgba,
        width: SIZE,
        height: SIZE,
    }
}

#[cfg(test)]
mod tests {
    use super::app_icon;

    #[test]
    fn the_icon_is_a_lit_ball_on_transparency() {
        let icon = app_icon();
        assert_eq!(icon.rgba.len(), (icon.width * icon.height * 4) as usize);
        let pixel = |x: u32, y: u32| {
            let i = ((y * icon.width + x) * 4) as usize;
            [
                icon.rgba[i],
                icon.rgba[i + 1],
                icon.rgba[i + 2],
                icon.rgba[i + 3],
            ]
        };
        // Corners are transparent, the centre opaque.
        assert_eq!(pixel(0, 0)[3], 0);
        assert_eq!(pixel(32, 32)[3], 255);
        // The highlight lies towards the light (upper left) and is brighter than the far side.
        let lit = pixel(26, 24);
        let dark = pixel(52, 44);
        assert!(lit[0] > 200 && lit[2] > 150, "highlight {lit:?}");
        assert!(dark[0] < lit[0] / 2, "shadow side {dark:?}");
    }
}
