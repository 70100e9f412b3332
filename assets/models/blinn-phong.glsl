// @model Blinn-Phong (GLSL model file)
// @param shininess 0.1..100000 = 32 log
//
// The chapter's Blinn-Phong term in GLSL: the halfway vector h = normalize(l + v) against the
// normal, with the tool's contract (nothing with the light or the viewer at or below the
// surface).

float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) {
        return 0.0;
    }
    float c = dot(n, h);
    if (c <= 0.0) {
        return 0.0;
    }
    return pow(min(c, 1.0), shininess);
}
