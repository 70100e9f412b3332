// difference_compose.wgsl: the signed difference heat map of any two sides (built-in Phong,
// built-in Blinn-Phong, a model file with its values), composed from two float images. Built
// after shared/heat_map.wgsl (src/gpu/shader_source.rs), the map floor.wgsl's SHADE = 2 uses.
//
// Why two images and a third pass: floor.wgsl's difference (SHADE = 2) evaluates both built-in
// lobes in one fragment, but two model files both define `fn specular` (and may share helper
// names), so they cannot live in one shader. Each side is drawn on its own by its own pipeline
// (floor.wgsl's fs_specular_value, or floor_model.wgsl's specular_lab_fs_specular_value), its
// unclamped specular factor into an Rg32Float target (r: the factor, g: 1 on the floor, 0 on the
// background), and this full-screen pass reads both at the same pixel and maps
// strength · (a − b) / difference_scale through the very map and arithmetic of floor.wgsl's
// SHADE = 2, so that built-in Phong − Blinn-Phong composed here matches that image. f32 targets
// keep the factors as the fragment computed them (16-bit floats would round a factor of 0.3 by
// 1e-4, far from 1 LSB of the map but needlessly). Background pixels are discarded: the pass has
// cleared them to the chapter's grey, as the built-in difference view does.

struct ComposeUniforms {
    specular_strength: f32,
    difference_scale: f32,
    pad0: f32,
    pad1: f32,
}

@group(0) @binding(0) var side_a: texture_2d<f32>;
@group(0) @binding(1) var side_b: texture_2d<f32>;
@group(0) @binding(2) var<uniform> cu: ComposeUniforms;

// One triangle covering the viewport.
@vertex
fn vs_compose(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let x = f32(i32(index & 1u) * 4 - 1);
    let y = f32(i32(index >> 1u) * 4 - 1);
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs_compose(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let p = vec2<i32>(floor(frag.xy));
    let a = textureLoad(side_a, p, 0);
    let b = textureLoad(side_b, p, 0);
    if (a.g <= 0.0) {
        discard;
    }
    let d = cu.specular_strength * (a.r - b.r) / cu.difference_scale;
    return vec4<f32>(specular_lab_difference_color(d), 1.0);
}
