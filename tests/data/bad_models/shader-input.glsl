// @model Bad
// @param shininess 0.1..1000 = 8 log

layout(location = 0) in vec3 normal;

float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    return pow(max(dot(normal, h), 0.0), shininess);
}
