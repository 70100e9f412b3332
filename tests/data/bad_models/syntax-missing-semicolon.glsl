// @model Bad
// @param shininess 0.1..1000 = 8 log

float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    float c = max(dot(n, h), 0.0)
    return pow(c, shininess);
}
