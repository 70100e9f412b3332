// floor.wgsl: the chapter's textured floor, lit by one point light. Built with shading.wgsl
// prepended (see src/gpu/mod.rs), so it calls the same light_terms as the probe.

struct FloorUniforms {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    light: vec4<f32>,
    // x: half edge length, y: height of the plane, z: texture repeats per edge, w: unused.
    floor: vec4<f32>,
    ambient: f32,
    specular_strength: f32,
    shininess: f32,
    model: u32,
    // 0: legacy (write lit texel values unencoded), 1: srgb (encode the output).
    color_mode: u32,
    normalized: u32,
    textured: u32,
    _pad: u32,
}

@group(0) @binding(0) var<uniform> u: FloorUniforms;
@group(0) @binding(1) var albedo_texture: texture_2d<f32>;
@group(0) @binding(2) var albedo_sampler: sampler;

struct FloorVertex {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) uv: vec2<f32>,
}

// The chapter's six vertices as (x, z) signs, in its order (clockwise seen from above: the
// pipeline does not cull).
const CORNERS = array<vec2<f32>, 6>(
    vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0), vec2<f32>(-1.0, -1.0),
    vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0),
);

@vertex
fn vs_floor(@builtin(vertex_index) index: u32) -> FloorVertex {
    let corner = CORNERS[index];
    let world = vec3<f32>(corner.x * u.floor.x, u.floor.y, corner.y * u.floor.x);
    var out: FloorVertex;
    out.clip = u.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    // u grows with +x, v grows toward -z; the first image row is at v = 0.
    out.uv = vec2<f32>(0.5 + 0.5 * corner.x, 0.5 - 0.5 * corner.y) * u.floor.z;
    return out;
}

// IEC 61966-2-1 encoding, the same function as shading::linear_to_srgb.
fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let x = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    let low = 12.92 * x;
    let high = 1.055 * pow(x, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, x <= vec3<f32>(0.0031308));
}

@fragment
fn fs_floor(in: FloorVertex) -> @location(0) vec4<f32> {
    // Sampled unconditionally to stay in uniform control flow; an srgb texture arrives decoded.
    let texel = textureSample(albedo_texture, albedo_sampler, in.uv).rgb;
    let albedo = select(vec3<f32>(1.0), texel, u.textured != 0u);
    let terms = light_terms(
        vec3<f32>(0.0, 1.0, 0.0),
        u.light.xyz - in.world,
        u.eye.xyz - in.world,
        u.model,
        u.shininess,
        u.normalized != 0u,
    );
    let color = (u.ambient + terms.diffuse) * albedo + vec3<f32>(u.specular_strength * terms.specular);
    if (u.color_mode == 1u) {
        return vec4<f32>(linear_to_srgb(color), 1.0);
    }
    return vec4<f32>(color, 1.0);
}
