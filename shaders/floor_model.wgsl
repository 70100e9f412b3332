// floor_model.wgsl: the chapter's floor shaded by a user's model file. The model's source is
// placed before this file, then shared/vectors.wgsl, shared/srgb.wgsl, shared/floor_stage.wgsl
// (floor.wgsl's uniform block, bindings and vertex stage) and shared/model_params.wgsl
// (src/gpu/shader_source.rs) and the constant `specular_lab_RETURNS_BRDF` (what its header's
// `@returns` says); `/*FRAME*/` becomes the tangent frame (+x, +z: shared/vectors.wgsl) for a model whose
// function takes one, `/*PARAMS*/` its parameters, read from the uniform block
// of group 1 in the order its header declares them (as lobe_eval.wgsl does).
//
// Why not floor.wgsl: floor.wgsl is built with shading.wgsl, which declares globals with plain
// names (`light_terms`, `LightTerms`, ...). A model file may name its helpers anything but
// `specular_lab_...`, so the shader its code goes into has only `specular_lab_`-prefixed globals
// and no shading.wgsl: this file is floor.wgsl's fs_textured / fs_plain / fs_specular_value
// path for a model's function. Keep the two in step: ambient + diffuse, sRGB encoding and
// clamping.

// Encode the output to sRGB (the scene's "srgb" colour mode); floor.wgsl's SRGB_OUTPUT.
override specular_lab_SRGB_OUTPUT: bool = false;

@group(1) @binding(0) var<uniform> specular_lab_params: specular_lab_Params;

// The model's specular light at a floor point, in RGB (a model of one value is grey) and as one
// value (its own, or the luminance of its RGB): unit vectors by shading.wgsl's rule. A model
// whose header says `@returns brdf` returns a BRDF f, whose light is f · N·L (none below the
// surface); `specular_lab_RETURNS_BRDF`, `specular_lab_rgb` and `specular_lab_value` are
// written before this file by the composition.
struct specular_lab_Light {
    rgb: vec3<f32>,
    value: f32,
}

fn specular_lab_model_light(world: vec3<f32>) -> specular_lab_Light {
    let u = specular_lab_u;
    let n = vec3<f32>(0.0, 1.0, 0.0);
    let l = specular_lab_unit_or_zero(u.light.xyz - world);
    let v = specular_lab_unit_or_zero(u.eye.xyz - world);
    let h = specular_lab_unit_or_zero(l + v);
    let frame = specular_lab_tangent_frame(n);
    let raw = specular(n, l, v, h/*FRAME*//*PARAMS*/);
    // A factor's light is the factor itself: times 1, exactly.
    var lit = 1.0;
    if (specular_lab_RETURNS_BRDF) {
        lit = max(dot(n, l), 0.0);
    }
    return specular_lab_Light(specular_lab_rgb(raw) * lit, specular_lab_value(raw) * lit);
}

// floor.wgsl's shade and combine: the diffuse factor max(N.L, 0) (zero for L = 0), the model's
// specular factor as it returns it (below the surface too: that is the model's job).
fn specular_lab_shade(albedo: vec3<f32>, world: vec3<f32>) -> vec4<f32> {
    let u = specular_lab_u;
    let n = vec3<f32>(0.0, 1.0, 0.0);
    let l = specular_lab_unit_or_zero(u.light.xyz - world);
    let diffuse = max(dot(n, l), 0.0);
    // model_scale: the file's specular scale (a fit's "also match the peak"; 1 otherwise).
    let spec = u.model_scale * specular_lab_model_light(world).rgb;
    let color = (u.ambient + diffuse) * albedo + u.specular_strength * spec;
    if (specular_lab_SRGB_OUTPUT) {
        return vec4<f32>(specular_lab_linear_to_srgb(color), 1.0);
    }
    return vec4<f32>(color, 1.0);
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
    let world = specular_lab_on_floor(in.world);
    return vec4<f32>(specular_lab_u.model_scale * specular_lab_model_light(world).value, 1.0, 0.0, 0.0);
}
