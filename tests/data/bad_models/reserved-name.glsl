// @model Bad
// @param shininess 0.1..1000 = 8 log

float specular_lab_helper(float x) {
    return x;
}

float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    return specular_lab_helper(pow(max(dot(n, h), 0.0), shininess));
}
