// floor.wgsl: the chapter's textured floor, lit by one point light, by the built-in models. Built
// after shared/vectors.wgsl, shared/srgb.wgsl, shared/floor_stage.wgsl (the uniform block, its
// bindings and the vertex stage specular_lab_vs_floor), shared/heat_map.wgsl and shading.wgsl
// (src/gpu/shader_source.rs), so it calls the same light_terms as the probe.
//
// Each pipeline is specialized by the override constants below, so a scene's pipeline holds only
// the code it uses (a Phong-only scene never evaluates Blinn-Phong, an untextured floor uses the
// entry point that binds no texture). SHADE = 3 keeps every choice at run time, from uniforms:
// the "all features" pipeline the benchmarks compare against.

// 0: Phong, 1: Blinn-Phong, 2: signed difference Phong - Blinn-Phong as a heat map, 3: run-time.
override SHADE: u32 = 0u;
// Encode the output to sRGB (the scene's "srgb" colour mode).
override SRGB_OUTPUT: bool = false;
// Multiply the lobes by their energy-normalization factors.
override NORMALIZED: bool = false;
// The form of c^n: 0 the stable exp(n ln(1 - x)), 1 the chapter's pow(max(c, 0), n),
// 2 Schlick's rational approximation. Only the report uses 1 and 2.
override SPEC_FORM: u32 = 0u;
// Write only the specular contribution (unencoded), for the report's specular-only error.
override SPECULAR_ONLY: bool = false;

fn specular_of(model: u32, world: vec3<f32>, normalized: bool) -> LightTerms {
    var shininess = specular_lab_u.phong_shininess;
    if (model == MODEL_BLINN_PHONG) {
        shininess = specular_lab_u.blinn_phong_shininess;
    }
    let n = vec3<f32>(0.0, 1.0, 0.0);
    let to_light = specular_lab_u.light.xyz - world;
    let to_view = specular_lab_u.eye.xyz - world;
    if (SPEC_FORM == 1u) {
        return naive_light_terms(n, to_light, to_view, model, shininess);
    }
    if (SPEC_FORM == 2u) {
        return schlick_light_terms(n, to_light, to_view, model, shininess);
    }
    return light_terms(n, to_light, to_view, model, shininess, normalized);
}

// The lit colour from albedo and the light terms, encoded as the colour mode asks.
fn combine(albedo: vec3<f32>, diffuse: f32, specular: f32, srgb: bool) -> vec4<f32> {
    if (SPECULAR_ONLY) {
        return vec4<f32>(vec3<f32>(specular_lab_u.specular_strength * specular), 1.0);
    }
    let u = specular_lab_u;
    let color = (u.ambient + diffuse) * albedo + vec3<f32>(u.specular_strength * specular);
    if (srgb) {
        return vec4<f32>(specular_lab_linear_to_srgb(color), 1.0);
    }
    return vec4<f32>(color, 1.0);
}

fn shade(albedo: vec3<f32>, world: vec3<f32>) -> vec4<f32> {
    if (SHADE == 2u) {
        let phong = specular_of(MODEL_PHONG, world, NORMALIZED);
        let blinn = specular_of(MODEL_BLINN_PHONG, world, NORMALIZED);
        let u = specular_lab_u;
        let d = u.specular_strength * (phong.specular - blinn.specular) / u.difference_scale;
        return vec4<f32>(specular_lab_difference_color(d), 1.0);
    }
    var model = SHADE;
    var normalized = NORMALIZED;
    var srgb = SRGB_OUTPUT;
    if (SHADE == 3u) {
        model = specular_lab_u.model;
        normalized = specular_lab_u.normalized != 0u;
        srgb = specular_lab_u.srgb != 0u;
    }
    let terms = specular_of(model, world, normalized);
    return combine(albedo, terms.diffuse, terms.specular, srgb);
}

// A textured floor; an srgb scene's texture arrives decoded by the sampler.
@fragment
fn fs_textured(in: specular_lab_FloorVertex) -> @location(0) vec4<f32> {
    let albedo = textureSample(specular_lab_albedo_texture, specular_lab_albedo_sampler, in.uv);
    return shade(albedo.rgb, specular_lab_on_floor(in.world));
}

// An untextured floor (albedo 1): this entry point binds no texture and no sampler.
@fragment
fn fs_plain(in: specular_lab_FloorVertex) -> @location(0) vec4<f32> {
    return shade(vec3<f32>(1.0), specular_lab_on_floor(in.world));
}

// The specular factor alone, unclamped and unencoded, into a float target (r; g = 1 marks the
// floor): one side of the difference of any two sides, composed by
// difference_compose.wgsl. SHADE picks the model (0 Phong, 1 Blinn-Phong).
@fragment
fn fs_specular_value(in: specular_lab_FloorVertex) -> @location(0) vec4<f32> {
    let terms = specular_of(SHADE, specular_lab_on_floor(in.world), NORMALIZED);
    return vec4<f32>(terms.specular, 1.0, 0.0, 0.0);
}

// Gouraud (per-vertex) shading, the classic cheap alternative, for the report: the floor is
// tessellated into GOURAUD_QUADS × GOURAUD_QUADS quads and lit at the vertices only.
override GOURAUD_QUADS: u32 = 1u;

struct GouraudVertex {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) terms: vec2<f32>,
}

@vertex
fn vs_gouraud(@builtin(vertex_index) index: u32) -> GouraudVertex {
    let quad = index / 6u;
    let corner = specular_lab_CORNERS[index % 6u];
    let q = vec2<f32>(f32(quad % GOURAUD_QUADS), f32(quad / GOURAUD_QUADS));
    // Corner signs (-1 or 1) to the quad's corner in [0, 1] across the floor.
    let t = (q + 0.5 + 0.5 * corner) / f32(GOURAUD_QUADS);
    let xz = (2.0 * t - 1.0) * specular_lab_u.floor.x;
    let world = vec3<f32>(xz.x, specular_lab_u.floor.y, xz.y);
    let terms = specular_of(select(SHADE, specular_lab_u.model, SHADE == 3u), world, NORMALIZED);
    var out: GouraudVertex;
    out.clip = specular_lab_u.view_proj * vec4<f32>(world, 1.0);
    out.uv = vec2<f32>(t.x, 1.0 - t.y) * specular_lab_u.floor.z;
    out.terms = vec2<f32>(terms.diffuse, terms.specular);
    return out;
}

@fragment
fn fs_gouraud_textured(in: GouraudVertex) -> @location(0) vec4<f32> {
    let albedo = textureSample(specular_lab_albedo_texture, specular_lab_albedo_sampler, in.uv);
    return combine(albedo.rgb, in.terms.x, in.terms.y, SRGB_OUTPUT);
}

@fragment
fn fs_gouraud_plain(in: GouraudVertex) -> @location(0) vec4<f32> {
    return combine(vec3<f32>(1.0), in.terms.x, in.terms.y, SRGB_OUTPUT);
}
