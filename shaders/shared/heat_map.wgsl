// shared/heat_map.wgsl: the difference view's heat map, for floor.wgsl's built-in difference and
// difference_compose.wgsl. Its two colours, specular_lab_PHONG_RGB and specular_lab_BLINN_PHONG_RGB,
// are generated from src/scene/model_colors.rs and placed before this file (src/gpu/shader_source.rs).

// The heat map of d in [-1, 1]: Phong's orange where the left (Phong) is brighter, Blinn-Phong's
// blue where the right is, black where they agree. The same map as
// scene::model_colors::difference_color.
fn specular_lab_difference_color(d: f32) -> vec3<f32> {
    let t = clamp(d, -1.0, 1.0);
    let phong = specular_lab_PHONG_RGB / 255.0;
    let blinn = specular_lab_BLINN_PHONG_RGB / 255.0;
    return select(blinn * -t, phong * t, t >= 0.0);
}
