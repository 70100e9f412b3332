//! Labels on exported images: the model names and the divider the viewport draws over side by
//! side and wipe, burnt into the exported pixels (an export option, on by default for those two
//! modes), so that an image shown outside the app still says which half is which.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::experiments::plot_style::{FONT, register_font};
use crate::scene::{Scene, ViewMode, wipe_divider};

/// Whether an export of `mode` can carry labels: side by side and wipe show two models in one
/// image; single and difference name themselves in the scene the PNG carries.
#[must_use]
pub fn has_labels(mode: ViewMode) -> bool {
    matches!(mode, ViewMode::SideBySide | ViewMode::Wipe)
}

/// Draws the model names and the divider of `scene`'s view mode over `image`, scaled with its
/// height, where the viewport's overlay puts them: side by side a black line between the halves
/// and each half's name at its top left; wipe a white line at the divider, Phong's name top left
/// and Blinn-Phong's top right. Other modes are left as they are.
///
/// # Errors
/// plotters' message when the text cannot be drawn.
pub fn label_export(
    image: &mut image::RgbaImage,
    scene: &Scene,
    names: [(String, [u8; 3]); 2],
) -> Result<(), String> {
    let (w, h) = image.dimensions();
    if !has_labels(scene.view.mode) || w < 2 || h < 2 {
        return Ok(());
    }
    let (divider, line, colour) = match scene.view.mode {
        ViewMode::SideBySide => (w / 2, (h / 540).max(1), [0, 0, 0]),
        _ => (
            wipe_divider(scene.view.wipe_position, w),
            (h / 360).max(2),
            [255; 3],
        ),
    };
    let first = divider.saturating_sub(line / 2);
    for x in first..(first + line).min(w) {
        for y in 0..h {
            image.put_pixel(x, y, image::Rgba([colour[0], colour[1], colour[2], 255]));
        }
    }
    let size = (f64::from(h) / 24.0).clamp(12.0, 96.0);
    let pad = (size / 2.0) as i32;
    let right = match scene.view.mode {
        ViewMode::SideBySide => (divider as i32 + pad, HPos::Left),
        _ => (w as i32 - pad, HPos::Right),
    };
    let [left_name, right_name] = names;
    let labels = [(left_name, (pad, HPos::Left)), (right_name, right)];
    register_font();
    let mut rgb: Vec<u8> = image.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect();
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        // A dark shadow under each name keeps it legible on the bright floor.
        let shadow = (size / 14.0).max(1.0) as i32;
        for ((name, [r, g, b]), (x, anchor)) in labels {
            for (dx, colour) in [(shadow, RGBColor(0, 0, 0)), (0, RGBColor(r, g, b))] {
                let style = (FONT, size)
                    .into_font()
                    .color(&colour)
                    .pos(Pos::new(anchor, VPos::Top));
                root.draw(&Text::new(name.as_str(), (x + dx, pad + dx), style))
                    .map_err(|e| e.to_string())?;
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    for (p, c) in image.pixels_mut().zip(rgb.chunks_exact(3)) {
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
    }
    Ok(())
}
