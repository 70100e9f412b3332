// @model Bad
// @param shininess 0.1..1000 = 8 log

float lobe(vec3 n, vec3 h, float shininess) {
    return pow(max(dot(n, h), 0.0), shininess);
}
