// @model Blinn-Phong with a gold Fresnel (RGB)
// @param shininess 1..1000 = 64 log
//
// An RGB lobe: the chapter's Blinn-Phong factor (N.H)^n times Schlick's Fresnel term
// F = F0 + (1 - F0) (1 - L.H)^5 with gold's reflectance at normal incidence per channel,
// F0 = (1.00, 0.71, 0.29). It returns a vec3: the floor shows the highlight golden, turning white
// at grazing angles; the plots, the fit and the check use its luminance (Rec. 709).

const vec3 GOLD_F0 = vec3(1.0, 0.71, 0.29);

vec3 specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    if (dot(n, l) <= 0.0 || dot(n, v) <= 0.0) {
        return vec3(0.0);
    }
    float c = dot(n, h);
    if (c <= 0.0) {
        return vec3(0.0);
    }
    float fresnel = pow(1.0 - clamp(dot(l, h), 0.0, 1.0), 5.0);
    return (GOLD_F0 + (vec3(1.0) - GOLD_F0) * fresnel) * pow(min(c, 1.0), shininess);
}
