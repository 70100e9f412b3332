// floor.wgsl: the chapter's textured floor, lit by one point light. Built with shading.wgsl
// prepended (see src/gpu/mod.rs), so it calls the same light_terms as the probe.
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

struct FloorUniforms {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    light: vec4<f32>,
    // x: half edge length, y: height of the plane, z: texture repeats per edge, w: unused.
    floor: vec4<f32>,
    ambient: f32,
    specular_strength: f32,
    phong_shininess: f32,
    blinn_phong_shininess: f32,
    // Read only by the run-time pipeline (SHADE = 3).
    model: u32,
    srgb: u32,
    normalized: u32,
    // |Phong - Blinn-Phong| (specular contribution) that maps to full colour in the heat map.
    difference_scale: f32,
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

fn specular_of(model: u32, world: vec3<f32>, normalized: bool) -> LightTerms {
    var shininess = u.phong_shininess;
    if (model == MODEL_BLINN_PHONG) {
        shininess = u.blinn_phong_shininess;
    }
    let n = vec3<f32>(0.0, 1.0, 0.0);
    let to_light = u.light.xyz - world;
    let to_view = u.eye.xyz - world;
    if (SPEC_FORM == 1u) {
        return naive_light_terms(n, to_light, to_view, model, shininess);
    }
    if (SPEC_FORM == 2u) {
        return schlick_light_terms(n, to_light, to_view, model, shininess);
    }
    return light_terms(n, to_light, to_view, model, shininess, normalized);
}

// The heat map of d in [-1, 1]: Phong's orange where Phong is brighter, Blinn-Phong's blue
// where Blinn-Phong is, black where they agree. The same map (and colours) as
// scene::model_colors::difference_color; a test holds the two together.
fn difference_color(d: f32) -> vec3<f32> {
    let t = clamp(d, -1.0, 1.0);
    let phong = vec3<f32>(235.0, 140.0, 45.0) / 255.0;
    let blinn = vec3<f32>(70.0, 150.0, 240.0) / 255.0;
    return select(blinn * -t, phong * t, t >= 0.0);
}

// The lit colour from albedo and the light terms, encoded as the colour mode asks.
fn combine(albedo: vec3<f32>, diffuse: f32, specular: f32, srgb: bool) -> vec4<f32> {
    if (SPECULAR_ONLY) {
        return vec4<f32>(vec3<f32>(u.specular_strength * specular), 1.0);
    }
    let color = (u.ambient + diffuse) * albedo + vec3<f32>(u.specular_strength * specular);
    if (srgb) {
        return vec4<f32>(linear_to_srgb(color), 1.0);
    }
    return vec4<f32>(color, 1.0);
}

fn shade(albedo: vec3<f32>, world: vec3<f32>) -> vec4<f32> {
    if (SHADE == 2u) {
        let phong = specular_of(MODEL_PHONG, world, NORMALIZED);
        let blinn = specular_of(MODEL_BLINN_PHONG, world, NORMALIZED);
        let d = u.specular_strength * (phong.specular - blinn.specular) / u.difference_scale;
        return vec4<f32>(difference_color(d), 1.0);
    }
    var model = SHADE;
    var normalized = NORMALIZED;
    var srgb = SRGB_OUTPUT;
    if (SHADE == 3u) {
        model = u.model;
        normalized = u.normalized != 0u;
        srgb = u.srgb != 0u;
    }
    let terms = specular_of(model, world, normalized);
    return combine(albedo, terms.diffuse, terms.specular, srgb);
}

// The fragment's point on the floor. Interpolating the constant height across the triangle
// rounds it in the last bit; with the light exactly on the floor that flips the sign of N.L and
// so the contract's answer. The plane's height is known exactly: use it.
fn on_floor(world: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(world.x, u.floor.y, world.z);
}

// A textured floor; an srgb scene's texture arrives decoded by the sampler.
@fragment
fn fs_textured(in: FloorVertex) -> @location(0) vec4<f32> {
    return shade(textureSample(albedo_texture, albedo_sampler, in.uv).rgb, on_floor(in.world));
}

// An untextured floor (albedo 1): this entry point binds no texture and no sampler.
@fragment
fn fs_plain(in: FloorVertex) -> @location(0) vec4<f32> {
    return shade(vec3<f32>(1.0), on_floor(in.world));
}

// The specular factor alone, unclamped and unencoded, into a float target (r; g = 1 marks the
// floor): one side of the difference of any two shading sources, composed by
// difference_compose.wgsl. SHADE picks the model (0 Phong, 1 Blinn-Phong).
@fragment
fn fs_specular_value(in: FloorVertex) -> @location(0) vec4<f32> {
    let terms = specular_of(SHADE, on_floor(in.world), NORMALIZED);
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
    let corner = CORNERS[index % 6u];
    let q = vec2<f32>(f32(quad % GOURAUD_QUADS), f32(quad / GOURAUD_QUADS));
    // Corner signs (-1 or 1) to the quad's corner in [0, 1] across the floor.
    let t = (q + 0.5 + 0.5 * corner) / f32(GOURAUD_QUADS);
    let xz = (2.0 * t - 1.0) * u.floor.x;
    let world = vec3<f32>(xz.x, u.floor.y, xz.y);
    let terms = specular_of(select(SHADE, u.model, SHADE == 3u), world, NORMALIZED);
    var out: GouraudVertex;
    out.clip = u.view_proj * vec4<f32>(world, 1.0);
    out.uv = vec2<f32>(t.x, 1.0 - t.y) * u.floor.z;
    out.terms = vec2<f32>(terms.diffuse, terms.specular);
    return out;
}

@fragment
fn fs_gouraud_textured(in: GouraudVertex) -> @location(0) vec4<f32> {
    let albedo = textureSample(albedo_texture, albedo_sampler, in.uv).rgb;
    return combine(albedo, in.terms.x, in.terms.y, SRGB_OUTPUT);
}

@fragment
fn fs_gouraud_plain(in: GouraudVertex) -> @location(0) vec4<f32> {
    return combine(vec3<f32>(1.0), in.terms.x, in.terms.y, SRGB_OUTPUT);
}
