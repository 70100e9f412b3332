// @model Phong (GLSL model file)
// @param shininess 0.1..100000 = 8 log
//
// The chapter's Phong term in GLSL, as the chapter's own shader writes it, keeping the tool's
// shading contract: no highlight with the light or the viewer at or below the surface, none
// where the reflection points away from the viewer (the hard cut-off at 90 degrees), and c^n
// otherwise.

float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) {
        return 0.0;
    }
    vec3 r = reflect(-l, n);
    float c = dot(r, v);
    if (c <= 0.0) {
        return 0.0;
    }
    return pow(min(c, 1.0), shininess);
}
