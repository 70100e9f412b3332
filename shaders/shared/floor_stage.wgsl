// shared/floor_stage.wgsl: the floor's uniform block, its bindings and its vertex stage, shared
// by floor.wgsl (the built-in models) and floor_model.wgsl (a model file). Every name starts with
// `specular_lab_`, which model files may not use.

struct specular_lab_FloorUniforms {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    light: vec4<f32>,
    // x: half edge length, y: height of the plane, z: texture repeats per edge, w: unused.
    floor: vec4<f32>,
    ambient: f32,
    specular_strength: f32,
    phong_shininess: f32,
    blinn_phong_shininess: f32,
    // Read only by the run-time pipeline (floor.wgsl's SHADE = 3).
    model: u32,
    srgb: u32,
    normalized: u32,
    // |Phong - Blinn-Phong| (specular contribution) that maps to full colour in the heat map.
    difference_scale: f32,
    // What floor_model.wgsl multiplies a model file's specular value by (the scene's
    // specular_scale of that file); floor.wgsl does not read it.
    model_scale: f32,
}

@group(0) @binding(0) var<uniform> specular_lab_u: specular_lab_FloorUniforms;
@group(0) @binding(1) var specular_lab_albedo_texture: texture_2d<f32>;
@group(0) @binding(2) var specular_lab_albedo_sampler: sampler;

struct specular_lab_FloorVertex {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) uv: vec2<f32>,
}

// The chapter's six vertices as (x, z) signs, in its order (clockwise seen from above: the
// pipeline does not cull).
const specular_lab_CORNERS = array<vec2<f32>, 6>(
    vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0), vec2<f32>(-1.0, -1.0),
    vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0),
);

@vertex
fn specular_lab_vs_floor(@builtin(vertex_index) index: u32) -> specular_lab_FloorVertex {
    let corner = specular_lab_CORNERS[index];
    let u = specular_lab_u;
    let world = vec3<f32>(corner.x * u.floor.x, u.floor.y, corner.y * u.floor.x);
    var out: specular_lab_FloorVertex;
    out.clip = u.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    // u grows with +x, v grows toward -z; the first image row is at v = 0.
    out.uv = vec2<f32>(0.5 + 0.5 * corner.x, 0.5 - 0.5 * corner.y) * u.floor.z;
    return out;
}

// The fragment's point on the floor. Interpolating the constant height across the triangle
// rounds it in the last bit; with the light exactly on the floor that flips the sign of N.L and
// so the contract's answer. The plane's height is known exactly: use it.
fn specular_lab_on_floor(world: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(world.x, specular_lab_u.floor.y, world.z);
}
