// shading.wgsl: the one GPU source of the specular-lighting contract.
//
// Every pipeline that shades (floor.wgsl, stability.wgsl) is built with this file and
// shared/vectors.wgsl (its unit vectors, specular_lab_unit_or_zero) before it, so the floor the
// user sees and the numbers the stability report prints come from the same functions.
// `src/shading/mod.rs` is the f64 mirror of this file and `src/shading/twin.rs` its f32 twin;
// the tests hold all three against each other. Keep the three in step.
//
// Contract (see README "Shading contract"):
// - light exactly at the point (L = 0): no contribution from that light;
// - light at or below the surface (N.L <= 0): diffuse = 0 and specular = 0, for both models;
// - viewer at or below the surface (N.V <= 0), or V = 0: specular = 0;
// - relevant cosine c (Phong V.R, Blinn-Phong N.H) <= 0: specular = 0;
// - shininess n = 0 and c > 0: specular = 1;
// - c never exceeds 1 (it is computed as 1 - x with x >= 0).

const MODEL_PHONG: u32 = 0u;
const MODEL_BLINN_PHONG: u32 = 1u;
const SHADING_PI: f32 = 3.141592653589793;

// Diffuse factor max(N.L, 0) and specular factor of one light at one point.
struct LightTerms {
    diffuse: f32,
    specular: f32,
}

// ln(1 - x) for x in [0, 1). GPU `log` only promises an absolute error of 2^-21 near 1, which is
// useless when ln(1 - x) is itself ~1e-7, so small x uses ln(1 - x) = -2 atanh(x / (2 - x)) by its
// series; for x >= 0.5, 1 - x is exact (Sterbenz) and lies outside [0.5, 2], where `log` has a
// relative bound.
fn log_one_minus(x: f32) -> f32 {
    if (x < 0.5) {
        let z = x / (2.0 - x);
        let z2 = z * z;
        // |z| <= 1/3: the terms after z^15/15 are below f32 resolution.
        let series = 1.0 + z2 * (1.0 / 3.0 + z2 * (1.0 / 5.0 + z2 * (1.0 / 7.0 + z2 * (1.0 / 9.0
            + z2 * (1.0 / 11.0 + z2 * (1.0 / 13.0 + z2 * (1.0 / 15.0)))))));
        return -2.0 * z * series;
    }
    return log(1.0 - x);
}

// c^n given x = 1 - c, with the contract's edge cases: c <= 0 gives 0, n = 0 gives 1.
// exp(n ln(1 - x)) keeps full relative precision where pow(c, n) loses 1 - c to rounding.
fn pow_one_minus(x: f32, n: f32) -> f32 {
    if (x >= 1.0) {
        return 0.0;
    }
    if (n == 0.0) {
        return 1.0;
    }
    return exp(n * log_one_minus(x));
}

// Energy normalization of the lobe at normal incidence (see src/shading/mod.rs for the derivation).
fn normalization_factor(model: u32, n: f32) -> f32 {
    if (model == MODEL_PHONG) {
        return (n + 2.0) / (2.0 * SHADING_PI);
    }
    return (n + 2.0) * (n + 4.0) / (8.0 * SHADING_PI * (exp2(-0.5 * n) + n));
}

// The unit vectors at a point and what the contract says of them: `lit` when the light is above
// the surface (N.L > 0; L = 0 and N = 0 give N.L = 0, no contribution), `seen` when the viewer
// is too (N.V > 0). Every form of the specular term starts here.
struct LightFrame {
    n: vec3<f32>,
    l: vec3<f32>,
    v: vec3<f32>,
    n_dot_l: f32,
    lit: bool,
    seen: bool,
}

fn light_frame(normal: vec3<f32>, to_light: vec3<f32>, to_view: vec3<f32>) -> LightFrame {
    let n = specular_lab_unit_or_zero(normal);
    let l = specular_lab_unit_or_zero(to_light);
    let v = specular_lab_unit_or_zero(to_view);
    let n_dot_l = dot(n, l);
    return LightFrame(n, l, v, n_dot_l, n_dot_l > 0.0, dot(n, v) > 0.0);
}

// Diffuse and specular factors of a light, stable for every shininess in [0, 1e7].
// `normal`, `to_light` (light position - point) and `to_view` (eye - point) need not be unit.
fn light_terms(
    normal: vec3<f32>,
    to_light: vec3<f32>,
    to_view: vec3<f32>,
    model: u32,
    shininess: f32,
    normalized: bool,
) -> LightTerms {
    var terms = LightTerms(0.0, 0.0);
    let f = light_frame(normal, to_light, to_view);
    if (!f.lit) {
        return terms;
    }
    terms.diffuse = f.n_dot_l;
    if (!f.seen) {
        return terms;
    }
    let n = f.n;
    let l = f.l;
    let v = f.v;
    let n_dot_l = f.n_dot_l;
    // 1 - c as half the squared distance of two unit vectors: exact where c itself rounds to 1.
    var d: vec3<f32>;
    if (model == MODEL_PHONG) {
        // V - R with R = 2 (N.L) N - L, the mirror direction of L.
        d = v + l - 2.0 * n_dot_l * n;
    } else {
        d = n - specular_lab_unit_or_zero(l + v);
    }
    let x = 0.5 * dot(d, d);
    var spec = pow_one_minus(x, shininess);
    if (normalized) {
        spec = spec * normalization_factor(model, shininess);
    }
    terms.specular = spec;
    return terms;
}

// The chapter's form, pow(max(c, 0), n), kept only so that reports can show what the stable form
// gains. Not used for rendering.
fn naive_light_terms(
    normal: vec3<f32>,
    to_light: vec3<f32>,
    to_view: vec3<f32>,
    model: u32,
    shininess: f32,
) -> LightTerms {
    let n = normalize(normal);
    let l = normalize(to_light);
    let v = normalize(to_view);
    var c: f32;
    if (model == MODEL_PHONG) {
        c = dot(v, reflect(-l, n));
    } else {
        c = dot(n, normalize(l + v));
    }
    return LightTerms(max(dot(n, l), 0.0), pow(max(c, 0.0), shininess));
}

// Schlick's rational approximation of c^n, c / (n - n c + c) (Schlick 1994): cheap, exact at
// c = 0 and c = 1, too wide in between. For the error-against-run-time report only.
fn schlick_light_terms(
    normal: vec3<f32>,
    to_light: vec3<f32>,
    to_view: vec3<f32>,
    model: u32,
    shininess: f32,
) -> LightTerms {
    var terms = LightTerms(0.0, 0.0);
    let f = light_frame(normal, to_light, to_view);
    if (!f.lit) {
        return terms;
    }
    terms.diffuse = f.n_dot_l;
    if (!f.seen) {
        return terms;
    }
    var c: f32;
    if (model == MODEL_PHONG) {
        c = dot(f.v, 2.0 * f.n_dot_l * f.n - f.l);
    } else {
        c = dot(f.n, specular_lab_unit_or_zero(f.l + f.v));
    }
    c = clamp(c, 0.0, 1.0);
    terms.specular = c / max(shininess - shininess * c + c, 1e-30);
    return terms;
}
