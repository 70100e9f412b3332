//! The two models' colours, one definition for the plots, the legends, the panel and the
//! difference heat map: the shaders' heat map (`shaders/shared/heat_map.wgsl`) gets them as
//! constants generated from these (`gpu::shader_source::heat_map_colors`).

use super::MAX_MODEL_FILES;
use crate::shading::Model;

/// Phong's colour (orange), sRGB bytes.
pub const PHONG_RGB: [u8; 3] = [235, 140, 45];

/// Blinn-Phong's colour (blue), sRGB bytes.
pub const BLINN_PHONG_RGB: [u8; 3] = [70, 150, 240];

/// The colour of `model`, sRGB bytes.
#[must_use]
pub fn model_rgb(model: Model) -> [u8; 3] {
    match model {
        Model::Phong => PHONG_RGB,
        Model::BlinnPhong => BLINN_PHONG_RGB,
    }
}

/// The colours of model files' labels, by their index in the scene (after Phong orange and
/// Blinn-Phong blue: green, purple, teal, pink).
const FILE_RGB: [[u8; 3]; MAX_MODEL_FILES] = [
    [60, 180, 75],
    [170, 110, 220],
    [0, 175, 175],
    [230, 100, 160],
];

/// The colour of the model file at `index` in the scene (its labels, sliders, curves), sRGB
/// bytes.
#[must_use]
pub fn file_rgb(index: usize) -> [u8; 3] {
    FILE_RGB[index % MAX_MODEL_FILES]
}

/// The heat-map colour of a normalized difference d (clamped to [−1, 1]), as
/// `shared/heat_map.wgsl`'s `specular_lab_difference_color`: Phong's orange where Phong is brighter, Blinn-Phong's blue otherwise.
#[must_use]
pub fn difference_color(d: f64) -> [f64; 3] {
    let t = d.clamp(-1.0, 1.0);
    let phong = PHONG_RGB.map(|c| f64::from(c) / 255.0);
    let blinn = BLINN_PHONG_RGB.map(|c| f64::from(c) / 255.0);
    if t >= 0.0 {
        phong.map(|c| c * t)
    } else {
        blinn.map(|c| -c * t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn difference_colour_is_each_models_colour_at_full_scale() {
        let to_bytes = |c: [f64; 3]| c.map(|v| (v * 255.0).round() as u8);
        assert_eq!(to_bytes(difference_color(1.0)), PHONG_RGB);
        assert_eq!(to_bytes(difference_color(-1.0)), BLINN_PHONG_RGB);
        assert_eq!(to_bytes(difference_color(0.0)), [0; 3]);
        assert_eq!(to_bytes(difference_color(7.0)), PHONG_RGB);
    }
}
