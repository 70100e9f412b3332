// marker.wgsl: a small disc drawn where the light is, the same size at any resolution.

struct MarkerUniforms {
    view_proj: mat4x4<f32>,
    light: vec4<f32>,
    // x: radius as a fraction of the target height, y: width / height.
    shape: vec4<f32>,
}

@group(0) @binding(0) var<uniform> m: MarkerUniforms;

struct MarkerVertex {
    @builtin(position) clip: vec4<f32>,
    @location(0) local: vec2<f32>,
}

const QUAD = array<vec2<f32>, 6>(
    vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
    vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
);

@vertex
fn vs_marker(@builtin(vertex_index) index: u32) -> MarkerVertex {
    let corner = QUAD[index];
    var centre = m.view_proj * vec4<f32>(m.light.xyz, 1.0);
    var out: MarkerVertex;
    out.local = corner;
    if (centre.w <= 0.0) {
        // Behind the eye: put the quad outside the clip volume.
        out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        return out;
    }
    // Offsets in NDC are scaled by w so that the disc keeps its screen size.
    let radius_ndc = 2.0 * m.shape.x;
    let offset = corner * vec2<f32>(radius_ndc / m.shape.y, radius_ndc) * centre.w;
    out.clip = vec4<f32>(centre.xy + offset, centre.z, centre.w);
    return out;
}

@fragment
fn fs_marker(in: MarkerVertex) -> @location(0) vec4<f32> {
    let d = length(in.local);
    if (d > 1.0) {
        discard;
    }
    // A warm white core with a dark rim, readable on bright and dark floor alike.
    let core = vec3<f32>(1.0, 0.95, 0.6);
    let rim = vec3<f32>(0.1, 0.1, 0.1);
    return vec4<f32>(select(core, rim, d > 0.7), 1.0);
}
