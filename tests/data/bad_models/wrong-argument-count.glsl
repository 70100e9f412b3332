// @model Bad
// @param shininess 0.1..1000 = 8 log

float specular(vec3 n, vec3 l, vec3 v, vec3 h) {
    return pow(max(dot(n, h), 0.0), 8.0);
}
