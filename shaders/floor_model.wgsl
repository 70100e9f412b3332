// floor_model.wgsl: the chapter's floor shaded by a user's model file. The model's source is
// placed before this file; `/*PARAMS*/` becomes its parameters, read from the uniform block of
// group 1 in the order its header declares them (as lobe_eval.wgsl does).
//
// Why not floor.wgsl: floor.wgsl is built after shading.wgsl, and the two declare globals with
// plain names (`u`, `shade`, `combine`, `light_terms`, `CORNERS`, ...). A model file may name
// its helpers anything but `specular_lab_...`, so the shader its code goes into has only
// `specular_lab_`-prefixed globals: this file is floor.wgsl's vs_floor / fs_textured / fs_plain
// path, renamed, with no shading.wgsl. Keep the two in step: the same uniform block (a test holds
// both against FloorUniforms), the same vertices, texture coordinates, on-floor point, unit
// vectors (shading.wgsl's unit_or_zero), ambient + diffuse, sRGB encoding and clamping.

// Encode the output to sRGB (the scene's "srgb" colour mode); floor.wgsl's SRGB_OUTPUT.
override specular_lab_SRGB_OUTPUT: bool = false;

// floor.wgsl's FloorUniforms, member for member.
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
    model: u32,
    srgb: u32,
    normalized: u32,
    difference_scale: f32,
}

// The model's parameter values, in header order (at most 8).
struct specular_lab_Params {
    values: array<vec4<f32>, 2>,
}

@group(0) @binding(0) var<uniform> specular_lab_u: specular_lab_FloorUniforms;
@group(0) @binding(1) var specular_lab_albedo_texture: texture_2d<f32>;
@group(0) @binding(2) var specular_lab_albedo_sampler: sampler;
@group(1) @binding(0) var<uniform> specular_lab_params: specular_lab_Params;

struct specular_lab_FloorVertex {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) uv: vec2<f32>,
}

// floor.wgsl's CORNERS.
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
    out.uv = vec2<f32>(0.5 + 0.5 * corner.x, 0.5 - 0.5 * corner.y) * u.floor.z;
    return out;
}

// shading.wgsl's unit_or_zero.
fn specular_lab_unit(v: vec3<f32>) -> vec3<f32> {
    let m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    if (!(m > 0.0)) {
        return vec3<f32>(0.0);
    }
    let s = v / m;
    return s / sqrt(dot(s, s));
}

// floor.wgsl's linear_to_srgb.
fn specular_lab_linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let x = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    let low = 12.92 * x;
    let high = 1.055 * pow(x, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, x <= vec3<f32>(0.0031308));
}

fn specular_lab_param(i: u32) -> f32 {
    return specular_lab_params.values[i / 4u][i % 4u];
}

// floor.wgsl's shade and combine: the diffuse factor max(N.L, 0) (zero for L = 0), the model's
// specular factor as it returns it (below the surface too: that is the model's job).
fn specular_lab_shade(albedo: vec3<f32>, world: vec3<f32>) -> vec4<f32> {
    let u = specular_lab_u;
    let n = vec3<f32>(0.0, 1.0, 0.0);
    let l = specular_lab_unit(u.light.xyz - world);
    let v = specular_lab_unit(u.eye.xyz - world);
    let h = specular_lab_unit(l + v);
    let diffuse = max(dot(n, l), 0.0);
    let spec = specular(n, l, v, h/*PARAMS*/);
    let color = (u.ambient + diffuse) * albedo + vec3<f32>(u.specular_strength * spec);
    if (specular_lab_SRGB_OUTPUT) {
        return vec4<f32>(specular_lab_linear_to_srgb(color), 1.0);
    }
    return vec4<f32>(color, 1.0);
}

// floor.wgsl's on_floor: the plane's exact height.
fn specular_lab_on_floor(world: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(world.x, specular_lab_u.floor.y, world.z);
}

@fragment
fn specular_lab_fs_textured(in: specular_lab_FloorVertex) -> @location(0) vec4<f32> {
    let albedo = textureSample(specular_lab_albedo_texture, specular_lab_albedo_sampler, in.uv);
    return specular_lab_shade(albedo.rgb, specular_lab_on_floor(in.world));
}

@fragment
fn specular_lab_fs_plain(in: specular_lab_FloorVertex) -> @location(0) vec4<f32> {
    return specular_lab_shade(vec3<f32>(1.0), specular_lab_on_floor(in.world));
}

// floor.wgsl's fs_specular_value: the model's value alone into a float target (r; g = 1 marks
// the floor), one side of a difference composed by difference_compose.wgsl.
@fragment
fn specular_lab_fs_specular_value(in: specular_lab_FloorVertex) -> @location(0) vec4<f32> {
    let u = specular_lab_u;
    let world = specular_lab_on_floor(in.world);
    let n = vec3<f32>(0.0, 1.0, 0.0);
    let l = specular_lab_unit(u.light.xyz - world);
    let v = specular_lab_unit(u.eye.xyz - world);
    let h = specular_lab_unit(l + v);
    return vec4<f32>(specular(n, l, v, h/*PARAMS*/), 1.0, 0.0, 0.0);
}
